// Segment 3: component mode synthesis (METHOD.md, "Segment 3" to "Transformed
// eigenvectors").
//
// The pencil is assembled by assembly.hpp; here it is equilibrated, solved (real form with
// dggev when every kept pair is whole, complex with zggev otherwise), and its finite roots are
// put in print order with their rebuilt, normalised eigenvectors and residuals.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "numeric/assembly.hpp"
#include "numeric/coupling.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/gemm.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/root_order.hpp"
#include "numeric/state_form.hpp"
#include "numeric/synthesis.hpp"

namespace dynalist::numeric {

namespace {

// The solver's eigenvectors in its own storage, and how to read root j out of any product
// X = M * V: dggev keeps a complex pair as two real columns (Re, Im), zggev is complex.
struct Packing {
  std::vector<int> member;  // per column: 0 real, +1 first of a pair, -1 second
};

VectorXcd unpack(const MatrixXd& x, Eigen::Index j, const Packing& p) {
  return packed_column(x, j, p.member[static_cast<std::size_t>(j)]);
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
