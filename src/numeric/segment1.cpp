// Segment 1: a component's free-coordinate complex modes (METHOD.md, "Segment 1").
//
// Mo, Co, Ko = PHI^T (M, C, K) PHI; keep the last NFREE ordered coordinates; solve the
// 2*NFREE real state problem with dggev; drop infinite roots; order the rest. A singular free
// mass takes the reduced state form of massless.hpp instead (METHOD.md, "Singular mass"):
// NFREE + rank states, every finite root found, none from 0/0.
//
// Normalisation (our choice; segment 3's printed results do not depend on it, see the
// tests): each mode phi = [y ; lambda y] (state_form.hpp) is scaled so that the component of
// largest modulus of its lower half is exactly 1 + 0i. Complex pairs are normalised once
// and the partner set to the exact conjugate, so pairs stay exact conjugates.
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "numeric/assembly.hpp"
#include "numeric/component_modes.hpp"
#include "numeric/eigen_bridge.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/massless.hpp"
#include "numeric/root_order.hpp"
#include "numeric/segments.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::numeric {

namespace {

void check_square(const model::Matrix& m, int nj, const char* name, InputFaults& faults) {
  if (m.rows != nj || m.cols != nj) {
    faults.push_back(fault(name, 1, 1,
                           std::string(name) + " is " + std::to_string(m.rows) + " x " +
                               std::to_string(m.cols) + ", NJ = " + std::to_string(nj) + " needs " +
                               std::to_string(nj) + " x " + std::to_string(nj)));
  }
}

void check_component(const model::Component& c, InputFaults& faults) {
  if (c.nj <= 0)
    faults.push_back(fault("NJ", 1, 1, "NJ must be positive, is " + std::to_string(c.nj)));
  if (c.ncon < 0 || c.nrigs < 0 || c.nfree < 0) {
    faults.push_back(fault(c.ncon < 0    ? "NCON"
                           : c.nrigs < 0 ? "NRIGS"
                                         : "NFREE",
                           1, 1, "NCON, NRIGS and NFREE must not be negative"));
  }
  check_square(c.amass, c.nj, "AMASS", faults);
  check_square(c.damp, c.nj, "DAMP", faults);
  check_square(c.stiff, c.nj, "STIFF", faults);
  const int ordered = c.ncon + c.nrigs + c.nfree;
  if (c.phi.rows != c.nj || c.phi.cols != ordered) {
    faults.push_back(fault("PHI", 1, 1,
                           "PHI is " + std::to_string(c.phi.rows) + " x " +
                               std::to_string(c.phi.cols) + ", needs NJ x (NCON+NRIGS+NFREE) = " +
                               std::to_string(c.nj) + " x " + std::to_string(ordered)));
  }
}

// Scales v so that its lower half's component of largest modulus is exactly 1.
// The component is chosen as a hypot of each would choose it (dominant_component: hypots only
// of the near-largest squares), since the sweep normalises the truck's modes at every speed.
void normalise_mode(Eigen::Ref<VectorXcd> v) {
  const Eigen::Index half = v.size() / 2;
  const Eigen::Index found = dominant_component(v.data() + half, v.size() - half);
  if (found < 0) return;
  const Eigen::Index at = half + found;
  const cdouble pivot = v(at);
  v /= pivot;
  v(at) = cdouble(1.0, 0.0);
}

}  // namespace

void store_input(ComponentData& out, const model::Component& c) {
  out.name = c.comnam;
  out.nj = c.nj;
  out.ncon = c.ncon;
  out.nrigs = c.nrigs;
  out.nfree = c.nfree;
  out.mass = c.amass;
  out.damping = c.damp;
  out.stiffness = c.stiff;
  out.phi = c.phi;
}

namespace {

MatrixXd free_columns(const model::Component& c) {
  return view(c.phi).middleCols(c.ncon + c.nrigs, c.nfree);
}

MatrixXd free_part(const MatrixXd& phi_f, const model::Matrix& x) {
  return phi_f.transpose() * view(x) * phi_f;
}

bool same(const MatrixXd& kept, const model::Matrix& x) {
  const auto v = view(x);
  return kept.rows() == v.rows() && kept.cols() == v.cols() && kept == v;
}

}  // namespace

void free_state_pencil(const model::Component& c, MatrixXd& a, MatrixXd& b) {
  const MatrixXd phi_f = free_columns(c);
  build_state_form(free_part(phi_f, c.amass), free_part(phi_f, c.damp), free_part(phi_f, c.stiff),
                   a, b);
}

void free_state_pencil(const model::Component& c, MatrixXd& a, MatrixXd& b, FreeStateCache& cache) {
  if (!(same(cache.phi, c.phi) && same(cache.mass, c.amass) && same(cache.stiffness, c.stiff) &&
        cache.first_free == c.ncon + c.nrigs && cache.phi_f.cols() == c.nfree)) {
    cache.phi = view(c.phi);
    cache.first_free = c.ncon + c.nrigs;
    cache.mass = view(c.amass);
    cache.stiffness = view(c.stiff);
    cache.phi_f = free_columns(c);
    cache.mff = free_part(cache.phi_f, c.amass);
    cache.kff = free_part(cache.phi_f, c.stiff);
  }
  build_state_form(cache.mff, free_part(cache.phi_f, c.damp), cache.kff, a, b);
}

void store_modes(ComponentData& out, const VectorXcd& values, MatrixXcd vectors,
                 const std::vector<int>& member, const std::vector<bool>& infinite) {
  const auto n = static_cast<int>(values.size());
  for (int j = 0; j < n; ++j) {
    normalise_mode(vectors.col(j));
    if (member[static_cast<std::size_t>(j)] == 1) {
      vectors.col(j + 1) = vectors.col(j).conjugate();
      ++j;
    }
  }
  std::vector<cdouble> finite;
  std::vector<int> column;
  finite.reserve(static_cast<std::size_t>(n));  // one allocation each (the sweep stores the
  column.reserve(static_cast<std::size_t>(n));  // truck's modes at every speed)
  out.dropped_infinite = 0;
  for (int j = 0; j < n; ++j) {
    if (infinite[static_cast<std::size_t>(j)]) {
      ++out.dropped_infinite;
    } else {
      finite.push_back(values(j));
      column.push_back(j);
    }
  }
  const std::vector<int> order = mode_order(finite);
  out.eigenvalues.clear();
  out.eigenvalues.reserve(order.size());
  MatrixXcd sorted(vectors.rows(), static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto src = static_cast<std::size_t>(order[k]);
    out.eigenvalues.push_back(finite[src]);
    sorted.col(static_cast<Eigen::Index>(k)) = vectors.col(column[src]);
  }
  out.eigenvectors = to_dense(sorted);
}

namespace {

std::string component_name(double comnam) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", comnam);
  return buf;
}

// The spatial coordinates (1-based) that directions of the free coordinates (columns) move,
// as "coordinate 3" or "coordinates 3 and 5" for a message.
std::string moved_coordinates(const MatrixXd& phi_f, const MatrixXd& free_directions) {
  const VectorXd u = (phi_f * free_directions).cwiseAbs().rowwise().maxCoeff();
  const double big = u.size() ? u.maxCoeff() : 0.0;
  std::vector<int> moved;
  for (Eigen::Index i = 0; i < u.size(); ++i)
    if (u(i) > 1e-6 * big) moved.push_back(static_cast<int>(i) + 1);
  std::string out = moved.size() == 1 ? "coordinate " : "coordinates ";
  for (std::size_t k = 0; k < moved.size(); ++k) {
    if (k > 0) out += k + 1 == moved.size() ? " and " : ", ";
    out += std::to_string(moved[k]);
  }
  return out;
}

// Orthonormal columns spanning x's, each with its entry of largest modulus positive, so that
// the basis does not depend on how a decomposition chose its signs.
MatrixXd orthonormal_columns(const MatrixXd& x) {
  if (x.cols() == 0) return x;
  MatrixXd q =
      Eigen::HouseholderQR<MatrixXd>(x).householderQ() * MatrixXd::Identity(x.rows(), x.cols());
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    Eigen::Index at = 0;
    q.col(j).cwiseAbs().maxCoeff(&at);
    if (q(at, j) < 0.0) q.col(j) = -q.col(j);
  }
  return q;
}

// The free coordinates' modes when their mass is singular: the reduced state form (NFREE +
// rank states), equilibrated; its structure checked (regular, infinite roots simple) before
// QZ, so that no root is drawn from a singular pencil; its eigenvectors [y ; s] stored as
// [y ; lambda y], and the infinite roots' eigenvectors as the component's static vectors.
void massless_modes(const model::Component& c, const MatrixXd& phi_f, const MatrixXd& cff,
                    const MatrixXd& kff, const MassRank& mass, ComponentData& out,
                    InputFaults& faults) {
  const Eigen::Index n = mass.order, r = mass.rank;
  MatrixXd a, b;
  reduced_state_form(cff, kff, mass, a, b);
  const VectorXd scale = equilibrate(a, b);
  const PencilStructure<double> structure = pencil_structure(a, b);
  // At AMASS, or at COMNAM when the input has no AMASS (a model that gives no mass).
  auto at = [](std::string message) {
    InputFault f = fault("AMASS", 1, 1, std::move(message));
    f.fallback = "COMNAM";
    return f;
  };
  const std::string name = "segment 1: component " + component_name(c.comnam);
  if (structure.status != PencilStructure<double>::Status::regular) {
    const MatrixXd y = scale.head(n).asDiagonal() * structure.fault.topRows(n);
    const std::string coords = moved_coordinates(phi_f, y);
    if (structure.status == PencilStructure<double>::Status::singular) {
      faults.push_back(at(name + ": " + coords +
                          " can move with no mass, no damping and no stiffness: that motion is "
                          "undetermined (the pencil is singular); give it a spring, a damper or "
                          "a mass"));
    } else {
      faults.push_back(at(name + ": the massless, undamped motion of " + coords +
                          " is not determined by its stiffness (its roots at infinity are not "
                          "simple); give it a spring of its own or a damper"));
    }
    return;
  }
  RealGeneralizedEigenSolver solver;
  const EigenStatus st = solve_pencil(solver, a, b, true);
  const auto k = static_cast<int>(structure.infinite.cols());
  if (st != EigenStatus::ok || solver.infinite_count() != k) {
    faults.push_back(
        at(name + ": the eigensolution of the free coordinates (singular free mass) " +
           (st != EigenStatus::ok
                ? std::string("failed: ") + to_string(st)
                : "is numerically ill-determined: " + std::to_string(solver.infinite_count()) +
                      " roots at infinity where the structure has " + std::to_string(k))));
    return;
  }
  const MatrixXcd reduced = scale.asDiagonal() * solver.eigenvectors();
  MatrixXcd lifted(2 * n, reduced.cols());
  for (Eigen::Index j = 0; j < reduced.cols(); ++j) {
    lifted.col(j).head(n) = reduced.col(j).head(n);
    lifted.col(j).tail(n) = solver.eigenvalues()(j) * reduced.col(j).head(n);
  }
  std::vector<int> member;
  for (int j = 0; j < solver.size(); ++j) member.push_back(solver.pair_member(j));
  std::vector<bool> infinite = solver.infinite();
  store_modes(out, solver.eigenvalues(), std::move(lifted), member, infinite);

  const MatrixXd statics = scale.asDiagonal() * structure.infinite;
  MatrixXd static_states(2 * n, k);
  static_states.topRows(n) = statics.topRows(n);
  static_states.bottomRows(n) = mass.v.leftCols(r) * statics.bottomRows(r);
  out.static_vectors = to_dense(orthonormal_columns(static_states));

  out.dropped_infinite = static_cast<int>(n - r) + k;
  out.massless.order = static_cast<int>(n);
  out.massless.rank = static_cast<int>(r);
  out.massless.directions = to_dense(echelon_basis(phi_f * mass.null_space()));
  out.massless.infinite_roots = out.dropped_infinite;
}

}  // namespace

Outcome<ComponentData> compute_component_modes(const model::Component& c) {
  InputFaults faults;
  check_component(c, faults);
  if (!faults.empty()) return Outcome<ComponentData>(std::move(faults));
  ComponentData out;
  store_input(out, c);
  out.eigenvectors = ComplexMatrix(2 * c.nfree, 0);
  if (c.nfree == 0) return out;

  const MatrixXd phi_f = free_columns(c);
  const MassRank mass = mass_rank(free_part(phi_f, c.amass));
  if (mass.singular()) {
    massless_modes(c, phi_f, free_part(phi_f, c.damp), free_part(phi_f, c.stiff), mass, out,
                   faults);
    if (!faults.empty()) return Outcome<ComponentData>(std::move(faults));
    return out;
  }
  MatrixXd a, b;
  free_state_pencil(c, a, b);
  RealGeneralizedEigenSolver solver;
  const EigenStatus st = solve_pencil(solver, a, b, true);
  if (st != EigenStatus::ok || solver.indeterminate_count() > 0) {
    // 0/0 roots from a mass of full numerical rank: a mass so nearly singular that the 1974
    // form is numerically singular. No root of it can be trusted.
    faults.push_back(
        fault("COMNAM", 1, 1,
              std::string("segment 1: the eigensolution of component ") + component_name(c.comnam) +
                  " failed: " +
                  (st != EigenStatus::ok ? to_string(st)
                                         : "the pencil is numerically singular (0/0 roots): "
                                           "its free mass is nearly singular")));
    return Outcome<ComponentData>(std::move(faults));
  }
  std::vector<int> member;
  for (int j = 0; j < solver.size(); ++j) member.push_back(solver.pair_member(j));
  store_modes(out, solver.eigenvalues(), solver.eigenvectors(), member, solver.infinite());
  return out;
}

}  // namespace dynalist::numeric
