// The tests' reference solution: see direct.hpp.
#include "direct.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

#include "numeric/coupling.hpp"
#include "numeric/eigen_bridge.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/root_order.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::reference {

using namespace numeric;

namespace {

// Spatial x independent: u = blockdiag(PHI) * full_map * q_i.
MatrixXd spatial_reduction(const Coupling& cp) {
  const MatrixXd l = cp.full_map();
  MatrixXd r(cp.spatial_total, l.cols());
  for (const auto& inst : cp.instances) {
    r.middleRows(inst.spatial_offset, inst.data->nj) =
        view(inst.data->phi) * l.middleRows(inst.ordered_offset, inst.ordered);
  }
  return r;
}

MatrixXd reduce(const MatrixXd& r, const std::vector<const deck::Matrix*>& blocks) {
  MatrixXd out = MatrixXd::Zero(r.cols(), r.cols());
  Eigen::Index offset = 0;
  for (const deck::Matrix* b : blocks) {
    const auto rows = r.middleRows(offset, b->rows);
    out.noalias() += rows.transpose() * view(*b) * rows;
    offset += b->rows;
  }
  return out;
}

}  // namespace

CoupledSystem couple_directly(const std::vector<ComponentData>& components,
                              const deck::Segment3& s) {
  const Coupling cp = couple(components, s).value();
  const MatrixXd r = spatial_reduction(cp);
  std::vector<const deck::Matrix*> m, c, k;
  for (const auto& inst : cp.instances) {
    m.push_back(&inst.data->mass);
    c.push_back(&inst.data->damping);
    k.push_back(&inst.data->stiffness);
  }
  CoupledSystem out;
  out.mass = to_dense(reduce(r, m));
  out.damping = to_dense(reduce(r, c));
  out.stiffness = to_dense(reduce(r, k));
  out.reduction = to_dense(r);
  return out;
}

deck::Matrix reduce_spatial(const CoupledSystem& system, const std::vector<deck::Matrix>& blocks) {
  std::vector<const deck::Matrix*> ptrs;
  int total = 0;
  for (const auto& b : blocks) {
    if (b.rows != b.cols) throw std::invalid_argument("reduce_spatial: blocks must be square");
    total += b.rows;
    ptrs.push_back(&b);
  }
  if (total != system.reduction.rows) {
    throw std::invalid_argument("reduce_spatial: blocks do not cover the spatial coordinates");
  }
  return to_dense(reduce(view(system.reduction), ptrs));
}

namespace {

// Orthonormal bases of the null space of x (columns) and of its complement, rank decided at
// 1e-12 of the largest singular value.
void null_and_rest(const MatrixXd& x, MatrixXd& null, MatrixXd& rest) {
  const Eigen::JacobiSVD<MatrixXd> svd(x, Eigen::ComputeFullV);
  const VectorXd& s = svd.singularValues();
  Eigen::Index r = 0;
  while (r < s.size() && s(r) > 1e-12 * s(0)) ++r;
  null = svd.matrixV().rightCols(x.cols() - r);
  rest = svd.matrixV().leftCols(r);
}

MatrixXd stacked(const MatrixXd& a, const MatrixXd& b) {
  MatrixXd s(a.rows() + b.rows(), a.cols());
  const double na = a.norm(), nb = b.norm();
  s << (na > 0 ? MatrixXd(a / na) : a), (nb > 0 ? MatrixXd(b / nb) : b);
  return s;
}

}  // namespace

std::vector<cdouble> system_roots(const deck::Matrix& mass, const deck::Matrix& damping,
                                  const deck::Matrix& stiffness, int* infinite) {
  const int n = mass.rows;
  for (const deck::Matrix* x : {&mass, &damping, &stiffness}) {
    if (x->rows != n || x->cols != n) {
      throw std::invalid_argument("system_roots: M, C and K must be square, same order");
    }
  }
  MatrixXd m = view(mass), c = view(damping), k = view(stiffness);
  thread_local RealGeneralizedEigenSolver solver;  // keeps its workspace across a sweep
  // The linearization's infinite roots are known from its structure, and dropped by count.
  Eigen::Index drop_largest = -1;
  if (Eigen::FullPivLU<MatrixXd>(m).isInvertible()) {
    // A non-singular mass: the 1974 state form (state_form.hpp), whose symmetric structure
    // keeps the most digits on badly scaled decks (tests/faults/hostile_decks_test.cpp).
    MatrixXd a, b;
    build_state_form<double>(m, c, k, a, b);
    if (solve_pencil(solver, a, b, false) != EigenStatus::ok) {
      throw std::runtime_error("system_roots: QZ failed");
    }
  } else {
    // Static condensation of the directions with neither mass nor damping: with X2, Y2 the
    // right and left null spaces of [M ; C], Y2^T K X2 x2 = -Y2^T K X1 x1 exactly.
    MatrixXd x2, x1, y2, y1;
    null_and_rest(stacked(m, c), x2, x1);
    null_and_rest(stacked(m.transpose(), c.transpose()), y2, y1);
    if (x2.cols() != y2.cols()) throw std::runtime_error("system_roots: the system is singular");
    if (x2.cols() > 0) {
      const Eigen::FullPivLU<MatrixXd> lu(y2.transpose() * k * x2);
      if (!lu.isInvertible()) throw std::runtime_error("system_roots: the system is singular");
      const MatrixXd kr =
          y1.transpose() * k * x1 - y1.transpose() * k * x2 * lu.solve(y2.transpose() * k * x1);
      m = y1.transpose() * m * x1;
      c = y1.transpose() * c * x1;
      k = kr;
    }
    const Eigen::Index r = m.rows();
    MatrixXd a = MatrixXd::Zero(2 * r, 2 * r), b = MatrixXd::Zero(2 * r, 2 * r);
    a.topLeftCorner(r, r) = m;
    a.bottomRightCorner(r, r).setIdentity();
    b.topLeftCorner(r, r) = c;
    b.topRightCorner(r, r) = k;
    b.bottomLeftCorner(r, r) = -MatrixXd::Identity(r, r);
    // What remains massless is damped: each such direction is one simple infinite root of the
    // linearization, dropped by count (its beta is at rounding level only relative to its
    // condition, which a light damper makes large).
    MatrixXd massless, massive;
    null_and_rest(m, massless, massive);
    drop_largest = massless.cols();
    equilibrate(a, b);  // the linearization mixes M's scale with I's: balance it first
    if (solver.compute(b, -a, false) != EigenStatus::ok) {  // (lambda A + B) z = 0
      throw std::runtime_error("system_roots: QZ failed");
    }
  }
  std::vector<cdouble> roots;
  for (Eigen::Index j = 0; j < solver.eigenvalues().size(); ++j) {
    if (drop_largest >= 0 || !solver.infinite()[static_cast<std::size_t>(j)]) {
      roots.push_back(solver.eigenvalues()(j));
    }
  }
  if (drop_largest > 0) {
    std::sort(roots.begin(), roots.end(),
              [](cdouble x, cdouble y) { return std::abs(x) > std::abs(y); });
    roots.erase(roots.begin(),
                roots.begin() + std::min<std::ptrdiff_t>(drop_largest, std::ssize(roots)));
  }
  if (infinite) *infinite = 2 * n - static_cast<int>(roots.size());
  sort_print_order(roots);
  return roots;
}

std::vector<cdouble> direct_coupled_roots(const std::vector<ComponentData>& components,
                                          const deck::Segment3& s, int* infinite) {
  const CoupledSystem sys = couple_directly(components, s);
  return system_roots(sys.mass, sys.damping, sys.stiffness, infinite);
}

}  // namespace dynalist::reference
