#include "numeric/direct.hpp"

#include <stdexcept>

#include "numeric/coupling.hpp"
#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/root_order.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::numeric {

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

CoupledSystem couple_directly(const std::vector<ComponentData>& components, const deck::Segment3& s,
                              const deck::Origins& origins, diag::Sink& sink) {
  const Coupling cp = couple(components, s, origins, sink);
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
  out.g_dependent_condition = cp.g_dependent_condition;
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

std::vector<cdouble> system_roots(const deck::Matrix& mass, const deck::Matrix& damping,
                                  const deck::Matrix& stiffness, int* dropped_infinite) {
  const int n = mass.rows;
  for (const deck::Matrix* x : {&mass, &damping, &stiffness}) {
    if (x->rows != n || x->cols != n) {
      throw std::invalid_argument("system_roots: M, C and K must be square, same order");
    }
  }
  MatrixXd a, b;
  build_state_form<double>(view(mass), view(damping), view(stiffness), a, b);
  thread_local RealGeneralizedEigenSolver solver;  // keeps its workspace across a sweep
  const EigenStatus st = solve_pencil(solver, a, b, false);
  if (st != EigenStatus::ok) {
    throw std::runtime_error(std::string("system_roots: ") + to_string(st));
  }
  std::vector<cdouble> roots;
  int dropped = 0;
  for (Eigen::Index j = 0; j < solver.eigenvalues().size(); ++j) {
    if (solver.infinite()[static_cast<std::size_t>(j)]) {
      ++dropped;
    } else {
      roots.push_back(solver.eigenvalues()(j));
    }
  }
  if (dropped_infinite) *dropped_infinite = dropped;
  sort_print_order(roots);
  return roots;
}

std::vector<cdouble> direct_coupled_roots(const std::vector<ComponentData>& components,
                                          const deck::Segment3& s, const deck::Origins& origins,
                                          diag::Sink& sink, int* dropped_infinite) {
  const CoupledSystem sys = couple_directly(components, s, origins, sink);
  return system_roots(sys.mass, sys.damping, sys.stiffness, dropped_infinite);
}

}  // namespace dynalist::numeric
