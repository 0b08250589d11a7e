// Segment 3: component mode synthesis (METHOD.md, "Segment 3" to "Transformed
// eigenvectors").
//
// Per instance k the local basis Z_k maps the instance's share of the system coordinates,
// [v_i ; x_i ; eta_k], to its ordered state z_k = [v_nf ; v_f ; x_nf ; x_f]:
//
//     Z_k = | E_k  0    0     |     E_k: the instance's non-free coordinates in terms of
//           | 0    0    Psi_v |          the independent non-free ones (coupling.hpp)
//           | 0    E_k  0     |
//           | 0    0    Psi_x |
//
// i.e. Z_k = T_k T_c,k of METHOD.md, and the instance adds Z_k^T A_k Z_k (plain transpose)
// to the system. In the real form Psi's conjugate column pairs (psi, conj psi) are replaced
// by (Re psi, Im psi): Z_k S with S non-singular, the same eigenvalues from a real pencil.
// The eigenvector rebuild goes through z_k = Z_k w, so it does not depend on the basis.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "numeric/coupling.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/gemm.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/root_order.hpp"
#include "numeric/state_form.hpp"
#include "numeric/synthesis.hpp"

namespace dynalist::numeric {

namespace {

// The kept modes as a real basis, or nothing if some conjugate pair is not whole.
std::optional<MatrixXd> real_mode_basis(const ComponentData& c) {
  const auto psi = view(c.eigenvectors);
  const int m = c.mode_count();
  MatrixXd basis(psi.rows(), m);
  std::vector<bool> done(static_cast<std::size_t>(m), false);
  for (int j = 0; j < m; ++j) {
    if (done[static_cast<std::size_t>(j)]) continue;
    const cdouble lj = c.eigenvalues[static_cast<std::size_t>(j)];
    const double scale = psi.col(j).cwiseAbs().maxCoeff();
    if (lj.imag() == 0.0) {
      if (psi.col(j).imag().cwiseAbs().maxCoeff() > 1e-14 * scale) return std::nullopt;
      basis.col(j) = psi.col(j).real();
      done[static_cast<std::size_t>(j)] = true;
      continue;
    }
    int partner = -1;
    for (int p = j + 1; p < m && partner < 0; ++p) {
      if (done[static_cast<std::size_t>(p)] ||
          c.eigenvalues[static_cast<std::size_t>(p)] != std::conj(lj)) {
        continue;
      }
      if ((psi.col(p) - psi.col(j).conjugate()).cwiseAbs().maxCoeff() <= 1e-13 * scale) {
        partner = p;
      }
    }
    if (partner < 0) return std::nullopt;
    basis.col(j) = psi.col(j).real();
    basis.col(partner) = psi.col(j).imag();
    done[static_cast<std::size_t>(j)] = done[static_cast<std::size_t>(partner)] = true;
  }
  return basis;
}

template <class S>
struct Assembled {
  EigenMatrix<S> a, b;
  std::vector<EigenMatrix<S>> basis;  // Z_k
  std::vector<int> eta_offset;        // first system index of eta_k
  int independent = 0;                // N_in
};

template <class S>
Assembled<S> assemble(const Coupling& cp, const std::vector<EigenMatrix<S>>& psi) {
  Assembled<S> out;
  const int ni = static_cast<int>(cp.independent_nonfree.size());
  out.independent = ni;
  int size = 2 * ni;
  for (const auto& p : psi) {
    out.eta_offset.push_back(size);
    size += static_cast<int>(p.cols());
  }
  out.a.setZero(size, size);
  out.b.setZero(size, size);
  std::vector<int> global;
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const ComponentData& c = *inst.data;
    const int n = inst.ordered, nn = inst.nonfree, nf = n - nn;
    const int m = static_cast<int>(psi[k].cols());
    const int local = 2 * ni + m;
    const MatrixXd e = cp.nonfree_map(inst);
    EigenMatrix<S> z = EigenMatrix<S>::Zero(2 * n, local);
    z.block(0, 0, nn, ni) = e.cast<S>();
    z.block(n, ni, nn, ni) = e.cast<S>();
    if (m > 0) {
      z.block(nn, 2 * ni, nf, m) = psi[k].topRows(nf);
      z.block(n + nn, 2 * ni, nf, m) = psi[k].bottomRows(nf);
    }

    const auto phi = view(c.phi);
    const MatrixXd mo = phi.transpose() * view(c.mass) * phi;
    const MatrixXd co = phi.transpose() * view(c.damping) * phi;
    const MatrixXd ko = phi.transpose() * view(c.stiffness) * phi;
    MatrixXd ak, bk;
    build_state_form(mo, co, ko, ak, bk);
    const EigenMatrix<S> a_loc = z.transpose() * (ak.cast<S>() * z);
    const EigenMatrix<S> b_loc = z.transpose() * (bk.cast<S>() * z);

    global.resize(static_cast<std::size_t>(local));
    for (int l = 0; l < local; ++l) {
      global[static_cast<std::size_t>(l)] = l < 2 * ni ? l : out.eta_offset[k] + (l - 2 * ni);
    }
    for (int col = 0; col < local; ++col) {
      const int gc = global[static_cast<std::size_t>(col)];
      for (int row = 0; row < local; ++row) {
        const int gr = global[static_cast<std::size_t>(row)];
        out.a(gr, gc) += a_loc(row, col);
        out.b(gr, gc) += b_loc(row, col);
      }
    }
    out.basis.push_back(std::move(z));
  }
  return out;
}

// The solver's eigenvectors in its own storage, and how to read root j out of any product
// X = M * V: dggev keeps a complex pair as two real columns (Re, Im), zggev is complex.
struct Packing {
  std::vector<int> member;  // per column: 0 real, +1 first of a pair, -1 second
};

VectorXcd unpack(const MatrixXd& x, Eigen::Index j, const Packing& p) {
  switch (p.member[static_cast<std::size_t>(j)]) {
    case 1:
      return x.col(j).cast<cdouble>() + cdouble(0.0, 1.0) * x.col(j + 1).cast<cdouble>();
    case -1:
      return x.col(j - 1).cast<cdouble>() - cdouble(0.0, 1.0) * x.col(j).cast<cdouble>();
    default:
      return x.col(j).cast<cdouble>();
  }
}
VectorXcd unpack(const MatrixXcd& x, Eigen::Index j, const Packing&) {
  return x.col(j);
}

Packing packing_of(const RealGeneralizedEigenSolver& s) {
  Packing p;
  for (int j = 0; j < s.size(); ++j) p.member.push_back(s.pair_member(j));
  return p;
}
Packing packing_of(const ComplexGeneralizedEigenSolver& s) {
  return Packing{std::vector<int>(static_cast<std::size_t>(s.size()), 0)};
}
const MatrixXd& stored_vectors(const RealGeneralizedEigenSolver& s) {
  return s.packed_eigenvectors();
}
const MatrixXcd& stored_vectors(const ComplexGeneralizedEigenSolver& s) {
  return s.eigenvectors();
}

// The spatial coordinates of all instances from the upper and the lower half of the state,
// for every stored eigenvector column (all at once: a few matrix products).
template <class S>
void spatial_halves(const Coupling& cp, const Assembled<S>& sys, const EigenMatrix<S>& v,
                    EigenMatrix<S>& upper, EigenMatrix<S>& lower) {
  const int ni = sys.independent;
  upper.resize(cp.spatial_total, v.cols());
  lower.resize(cp.spatial_total, v.cols());
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const auto& z = sys.basis[k];
    const Eigen::Index m = z.cols() - 2 * ni;
    EigenMatrix<S> vl(z.cols(), v.cols());
    vl.topRows(2 * ni) = v.topRows(2 * ni);
    vl.bottomRows(m) = v.middleRows(sys.eta_offset[k], m);
    const EigenMatrix<S> state = product(z, vl);
    const EigenMatrix<S> phi = view(inst.data->phi).template cast<S>();
    upper.middleRows(inst.spatial_offset, inst.data->nj) =
        product(phi, EigenMatrix<S>(state.topRows(inst.ordered)));
    lower.middleRows(inst.spatial_offset, inst.data->nj) =
        product(phi, EigenMatrix<S>(state.bottomRows(inst.ordered)));
  }
}

// One root's spatial eigenvector: u = PHI [v_nf ; Psi_v eta] / lambda (the upper,
// "velocity" half of the state), or with Rebuild::displacement u = PHI [x_nf ; Psi_x eta]
// (the lower half).
//
// Zero roots. METHOD.md says to use the displacement half there, but with its matrices an
// eigenvector is z = [y ; lambda y] (state_form.hpp): at lambda = 0 the lower half is zero
// and the upper half carries the shape. Since the vector is normalised afterwards, the
// division by lambda only scales it; so a zero root simply skips the division (the upper
// half undivided is the limit of the velocity rebuild as lambda -> 0). Where the chosen
// half is identically zero, the other half is used.
VectorXcd rebuild(const VectorXcd& upper, const VectorXcd& lower, cdouble lambda, bool zero,
                  bool velocity_half) {
  const bool use_upper = velocity_half ? upper.squaredNorm() > 0.0 : !(lower.squaredNorm() > 0.0);
  if (!use_upper) return lower;
  return zero ? upper : VectorXcd(upper / lambda);
}

// Normalised on the component of largest modulus (the first such), set to exactly 1.
std::vector<cdouble> normalised(const VectorXcd& u, int& dominant) {
  Eigen::Index at = 0;
  double best = -1.0;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (std::abs(u(i)) > best) best = std::abs(u(i)), at = i;
  }
  std::vector<cdouble> out(u.data(), u.data() + u.size());
  dominant = static_cast<int>(at);
  if (best > 0.0) {
    const cdouble pivot = u(at);
    for (auto& x : out) x /= pivot;
    out[static_cast<std::size_t>(at)] = cdouble(1.0, 0.0);
  }
  return out;
}

template <class S, class Solver>
void solve_and_fill(const Coupling& cp, const Assembled<S>& sys, const SynthesisOptions& options,
                    const deck::Origins& origins, diag::Sink& sink, SynthesisResult& result) {
  Solver solver;
  EigenMatrix<S> a = sys.a, b = sys.b;
  const VectorXd scale = equilibrate(a, b);
  const EigenStatus st = solve_pencil(solver, a, b, true);
  if (st != EigenStatus::ok) {
    sink.error(origins.of("NCOMP"),
               std::string("segment 3: the eigensolution of the synthesized system failed: ") +
                   to_string(st));
    sink.throw_if_errors();
  }
  const VectorXcd& values = solver.eigenvalues();
  std::vector<cdouble> finite;
  std::vector<int> column;
  double largest = 0.0;
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    if (solver.infinite()[static_cast<std::size_t>(j)]) {
      ++result.dropped_infinite;
      continue;
    }
    finite.push_back(values(j));
    column.push_back(static_cast<int>(j));
    largest = std::max(largest, std::abs(values(j)));
  }
  // Back to unscaled coordinates, still in the solver's storage; then every product once.
  const Packing packing = packing_of(solver);
  const EigenMatrix<S> v = scale.asDiagonal() * stored_vectors(solver);
  const EigenMatrix<S> av = product(sys.a, v), bv = product(sys.b, v);
  EigenMatrix<S> upper, lower;
  spatial_halves(cp, sys, v, upper, lower);

  const double norm_a = sys.a.norm(), norm_b = sys.b.norm();
  const bool velocity_half = options.rebuild == SynthesisOptions::Rebuild::velocity;
  const std::vector<int> order = print_order(finite);
  result.roots.reserve(order.size());
  for (int idx : order) {
    const auto src = static_cast<std::size_t>(idx);
    const Eigen::Index col = column[src];
    Root r;
    r.lambda = finite[src];
    // A zero root (rigid body, at rounding level of the largest): see rebuild().
    const bool zero = std::abs(r.lambda) <= 1e-10 * largest;
    r.eigenvector = normalised(rebuild(unpack(upper, col, packing), unpack(lower, col, packing),
                                       r.lambda, zero, velocity_half),
                               r.dominant);
    const VectorXcd w = unpack(v, col, packing);
    const double res = (r.lambda * unpack(av, col, packing) + unpack(bv, col, packing)).norm();
    const double denom = (std::abs(r.lambda) * norm_a + norm_b) * w.norm();
    r.residual = denom > 0.0 ? res / denom : res;
    result.roots.push_back(std::move(r));
  }
}

}  // namespace

bool pairs_whole(const ComponentData& c) {
  return real_mode_basis(c).has_value();
}

SynthesisResult synthesize(const std::vector<ComponentData>& edited, const deck::Segment3& s,
                           const deck::Origins& origins, diag::Sink& sink,
                           const SynthesisOptions& options) {
  const Coupling cp = couple(edited, s, origins, sink);
  SynthesisResult result;
  result.independent_nonfree = static_cast<int>(cp.independent_nonfree.size());
  result.g_dependent_condition = cp.g_dependent_condition;
  for (const auto& inst : cp.instances) {
    result.instance_names.push_back(inst.data->name);
    result.instance_nj.push_back(inst.data->nj);
  }

  std::vector<MatrixXd> real_psi;
  bool real = options.form != SynthesisOptions::Form::complex_only;
  for (const auto& inst : cp.instances) {
    if (!real) break;
    auto basis = real_mode_basis(*inst.data);
    if (!basis) {
      real = false;
      break;
    }
    real_psi.push_back(std::move(*basis));
  }
  if (options.form == SynthesisOptions::Form::real_only && !real) {
    throw std::invalid_argument("synthesize: real form requested but a conjugate pair is split");
  }
  result.real_form = real;
  if (real) {
    Assembled<double> sys = assemble(cp, real_psi);
    result.system_size = static_cast<int>(sys.a.rows());
    solve_and_fill<double, RealGeneralizedEigenSolver>(cp, sys, options, origins, sink, result);
    result.a_real = to_dense(sys.a);
    result.b_real = to_dense(sys.b);
  } else {
    std::vector<MatrixXcd> psi;
    for (const auto& inst : cp.instances) psi.push_back(view(inst.data->eigenvectors));
    Assembled<cdouble> sys = assemble(cp, psi);
    result.system_size = static_cast<int>(sys.a.rows());
    solve_and_fill<cdouble, ComplexGeneralizedEigenSolver>(cp, sys, options, origins, sink, result);
    result.a_complex = to_dense(sys.a);
    result.b_complex = to_dense(sys.b);
  }
  return result;
}

SynthesisResult synthesize(const std::vector<ComponentData>& edited, const deck::Segment3& s,
                           const deck::Origins& origins, diag::Sink& sink) {
  return synthesize(edited, s, origins, sink, SynthesisOptions{});
}

}  // namespace dynalist::numeric
