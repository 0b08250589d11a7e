// Segment 3: component mode synthesis (METHOD.md, "Segment 3" to "Transformed
// eigenvectors").
//
// The pencil is assembled by assembly.hpp; here it is equilibrated, solved (real form with
// dggev when every kept pair is whole, complex with zggev otherwise), and its finite roots are
// put in print order with their rebuilt, normalised eigenvectors and residuals. Where the
// system may have massless directions it is solved without their velocities
// (massless_system.hpp), and so is any pencil whose direct solution shows 0/0 roots.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "numeric/assembly.hpp"
#include "numeric/column_blocks.hpp"
#include "numeric/coupling.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/gemm.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/massless_system.hpp"
#include "numeric/root_order.hpp"
#include "numeric/state_form.hpp"
#include "numeric/synthesis.hpp"
#include "numeric/system_eigensolution.hpp"

namespace dynalist::numeric {

namespace {

// Which columns of the solver's eigenvectors hold a pair (real form), as the products read it.
struct Packing {
  std::vector<int> member;  // per column: 0 real, +1 first of a pair, -1 second
};

// Root j of a product X = M * V[:, first..) computed for one block of columns of V.
template <class M>
VectorXcd unpack_in_block(const M& x, Eigen::Index j, Eigen::Index first, const Packing& p) {
  if constexpr (std::is_same_v<typename M::Scalar, double>) {
    return packed_column(x, j - first, p.member[static_cast<std::size_t>(j)]);
  } else {
    return x.col(j - first);
  }
}

// x = m * v[:, first..last). Real: dgemm reads the block in v's own storage (the same call as
// on a copy of it, whose leading dimension is v's too: OpenBLAS packs its operands, so the
// bits are the same), one n x 128 block less at segment 3's peak. Complex: a copy.
void block_product(const MatrixXd& m, const MatrixXd& v, Eigen::Index first, Eigen::Index last,
                   MatrixXd& x) {
  const auto cols = last - first;
  x.resize(m.rows(), cols);
  if (x.size() == 0) return;
  if (m.cols() == 0) {
    x.setZero();
    return;
  }
  dgemm('N', 'N', static_cast<int>(m.rows()), static_cast<int>(cols), static_cast<int>(m.cols()),
        1.0, m.data(), static_cast<int>(m.rows()), v.data() + first * v.rows(),
        static_cast<int>(v.rows()), 0.0, x.data(), static_cast<int>(x.rows()));
}
void block_product(const MatrixXcd& m, const MatrixXcd& v, Eigen::Index first, Eigen::Index last,
                   MatrixXcd& x) {
  x = product(m, MatrixXcd(v.middleCols(first, last - first)));
}

void store_pencil(SynthesisResult& r, MatrixXd& a, MatrixXd& b) {
  r.a_real = to_dense(a);
  a = MatrixXd();
  r.b_real = to_dense(b);
  b = MatrixXd();
}
void store_pencil(SynthesisResult& r, MatrixXcd& a, MatrixXcd& b) {
  r.a_complex = to_dense(a);
  a = MatrixXcd();
  r.b_complex = to_dense(b);
  b = MatrixXcd();
}

// The equilibrated pencil solved as it is, handed to the solver by move (no copy of it).
template <class S, class Solver>
SystemEigensolution<S> solve_directly(Assembled<S>& sys) {
  // (lambda A + B) w = 0 is LAPACK's B w = lambda (-A) w (state_form.hpp's solve_pencil).
  sys.a = -sys.a;
  Solver solver;
  const EigenStatus st = solver.compute(std::move(sys.b), std::move(sys.a), true);
  sys.a = EigenMatrix<S>();
  sys.b = EigenMatrix<S>();
  if (st != EigenStatus::ok) {
    SystemEigensolution<S> failed;
    failed.indeterminate = -1;
    return failed;
  }
  return take_solution(solver);
}

// Solves the assembled pencil and fills result.roots. Memory: the pencil is equilibrated and
// solved in place (the solver takes it by move), the solver's eigenvectors are taken out and
// scaled in place, residuals and spatial vectors are formed per block of columns; so at the
// peak segment 3 holds the pencil and the vectors once (1.5 times the pencil), then the
// vectors, the pencil again for the residuals, and the roots' spatial eigenvectors.
template <class S, class Solver>
void solve_and_fill(const Coupling& cp, Assembled<S>& sys, const SynthesisOptions& options,
                    InputFaults& faults, SynthesisResult& result) {
  const Eigen::Index n = sys.a.rows();
  const double norm_a = sys.a.norm(), norm_b = sys.b.norm();
  EigenMatrix<S> a_s, b_s;  // the unscaled pencil for the residuals (and for IFOUT=1)
  const bool reassemble = n >= kReassembleFrom;
  if (!reassemble) a_s = sys.a, b_s = sys.b;
  const VectorXd scale = equilibrate(sys.a, sys.b);
  const bool massless_possible = may_have_massless_directions(cp, sys.nonfree_map);
  SystemEigensolution<S> solution;
  if (!massless_possible) solution = solve_directly<S, Solver>(sys);
  if (solution.indeterminate < 0) {
    faults.push_back(
        fault("NCOMP", 1, 1,
              "segment 3: the eigensolution of the synthesized system failed: QZ iteration did "
              "not converge"));
    return;
  }
  if (massless_possible || solution.indeterminate > 0) {
    // 0/0 roots: the pencil is singular after all; solved again without its null space.
    if (!massless_possible) {
      assemble_again(cp, sys, sys.a, sys.b);  // the same bits as the first assembly
      equilibrate(sys.a, sys.b);              // the same scaling
    }
    solution = solve_without_massless_velocities(cp, sys, std::move(sys.a), std::move(sys.b), scale,
                                                 result.massless, faults);
    if (!faults.empty()) return;
  }
  sys.a = EigenMatrix<S>();
  sys.b = EigenMatrix<S>();
  const VectorXcd& values = solution.values;
  std::vector<cdouble> finite;
  std::vector<int> finite_of_column(static_cast<std::size_t>(values.size()), -1);
  double largest = 0.0;
  result.dropped_infinite = solution.massless;
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    if (solution.infinite[static_cast<std::size_t>(j)]) {
      ++result.dropped_infinite;
      continue;
    }
    finite_of_column[static_cast<std::size_t>(j)] = static_cast<int>(finite.size());
    finite.push_back(values(j));
    largest = std::max(largest, std::abs(values(j)));
  }
  // Back to unscaled coordinates, in place, still in the solver's storage.
  const Packing packing{std::move(solution.member)};
  EigenMatrix<S> v = std::move(solution.vectors);
  for (Eigen::Index j = 0; j < v.cols(); ++j)
    for (Eigen::Index i = 0; i < n; ++i) v(i, j) *= scale(i);

  // Residuals ||(lambda A_s + B_s) w|| / ((|lambda| ||A_s|| + ||B_s||) ||w||) per root.
  if (reassemble) assemble_again(cp, sys, a_s, b_s);  // the same bits as the first assembly
  std::vector<double> residual(finite.size(), 0.0);
  // The block products live only for the residuals: held on through the rebuild below they
  // were 2 x n x 128 numbers on top of its peak (heaptrack: 2.05 MB of the 50-car keep-6
  // train's 20.4 MB heap peak there). Here, beside the pencil and the vectors, they came on
  // top of the job's peak, hence their narrower blocks (column_blocks.hpp).
  EigenMatrix<S> aw, bw;
  for (const auto& [first, last] : column_blocks(packing.member, v.cols(), kResidualBlock)) {
    block_product(a_s, v, first, last, aw);
    block_product(b_s, v, first, last, bw);
    for (Eigen::Index col = first; col < last; ++col) {
      const int f = finite_of_column[static_cast<std::size_t>(col)];
      if (f < 0) continue;
      const cdouble lambda = finite[static_cast<std::size_t>(f)];
      const double res = (lambda * unpack_in_block(aw, col, first, packing) +
                          unpack_in_block(bw, col, first, packing))
                             .norm();
      const double denom =
          (std::abs(lambda) * norm_a + norm_b) * unpack_in_block(v, col, 0, packing).norm();
      residual[static_cast<std::size_t>(f)] = denom > 0.0 ? res / denom : res;
    }
  }
  aw = EigenMatrix<S>();
  bw = EigenMatrix<S>();
  if (options.keep_system_matrices) {
    store_pencil(result, a_s, b_s);
  } else {
    a_s = EigenMatrix<S>();
    b_s = EigenMatrix<S>();
  }

  // The roots in print order, their spatial eigenvectors rebuilt block by block from the
  // last block to the first, v shrinking behind them: the roots' vectors (sum NJ complex each,
  // more than n reals on a train) grow while v gives its columns back.
  const bool velocity_half = options.rebuild == SynthesisOptions::Rebuild::velocity;
  const std::vector<int> order = print_order(finite);
  std::vector<std::size_t> position(finite.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[static_cast<std::size_t>(order[k])] = k;
  result.roots.resize(order.size());
  EigenMatrix<S> upper, lower;
  const auto blocks = column_blocks(packing.member, v.cols());
  for (auto block = blocks.rbegin(); block != blocks.rend(); ++block) {
    const auto [first, last] = *block;
    spatial_halves(cp, sys, EigenMatrix<S>(v.middleCols(first, last - first)), upper, lower);
    v.conservativeResize(Eigen::NoChange, first);
    for (Eigen::Index col = first; col < last; ++col) {
      const int f = finite_of_column[static_cast<std::size_t>(col)];
      if (f < 0) continue;
      Root& r = result.roots[position[static_cast<std::size_t>(f)]];
      r.lambda = finite[static_cast<std::size_t>(f)];
      // A zero root (rigid body, at rounding level of the largest): see rebuild().
      const bool zero = std::abs(r.lambda) <= 1e-10 * largest;
      r.eigenvector = normalised(
          rebuild(unpack_in_block(upper, col, first, packing),
                  unpack_in_block(lower, col, first, packing), r.lambda, zero, velocity_half),
          r.dominant);
      r.residual = residual[static_cast<std::size_t>(f)];
    }
  }
}

}  // namespace

bool pairs_whole(const ComponentData& c) {
  return real_mode_basis(c).has_value();
}

Outcome<SynthesisResult> synthesize(Coupling cp, const SynthesisOptions& options) {
  InputFaults faults;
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
  // Once assembled, the pencil's parts (E_k, Psi_k) are in `sys`: the coupling's elimination
  // (NROWG x the independent coordinates, mostly zero: 2.2 MB for 50 cars) and the modes are
  // not needed again.
  if (real) {
    Assembled<double> sys = assemble(cp, real_psi);
    real_psi = std::vector<MatrixXd>();
    cp.elimination = MatrixXd();
    result.system_size = static_cast<int>(sys.a.rows());
    solve_and_fill<double, RealGeneralizedEigenSolver>(cp, sys, options, faults, result);
  } else {
    std::vector<MatrixXcd> psi;
    for (const auto& inst : cp.instances) psi.push_back(mode_columns(*inst.data));
    Assembled<cdouble> sys = assemble(cp, psi);
    psi = std::vector<MatrixXcd>();
    cp.elimination = MatrixXd();
    result.system_size = static_cast<int>(sys.a.rows());
    solve_and_fill<cdouble, ComplexGeneralizedEigenSolver>(cp, sys, options, faults, result);
  }
  return result;
}

Outcome<SynthesisResult> synthesize(const std::vector<ComponentData>& edited,
                                    const model::Segment3& s, const SynthesisOptions& options) {
  Outcome<Coupling> cp = couple(edited, s);
  if (!cp.ok()) return Outcome<SynthesisResult>(cp.faults());
  return synthesize(std::move(cp).value(), options);
}

Outcome<SynthesisResult> synthesize(const std::vector<ComponentData>& edited,
                                    const model::Segment3& s) {
  return synthesize(edited, s, SynthesisOptions{});
}

}  // namespace dynalist::numeric
