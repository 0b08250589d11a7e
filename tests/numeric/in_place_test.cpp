// The memory-lean paths of issue 6: the solvers' in-place compute (pencil moved in,
// eigenvectors moved out) against the copying one, bit for bit; and a synthesis large enough
// for segment 3's blocked residuals and rebuild (>= 256 states: the pencil handed to the
// solver and assembled again, products in column blocks) against the complex form, against
// the bare dggev on its own matrices, and with and without A_s, B_s kept in the result.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include "numeric/assembly.hpp"
#include "numeric/column_blocks.hpp"
#include "numeric/coupling.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "random_system.hpp"

namespace dynalist::numeric {
namespace {

template <class M>
M random_matrix(std::mt19937& rng, Eigen::Index n) {
  std::normal_distribution<double> n01(0.0, 1.0);
  M m(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<typename M::Scalar, double>)
        m(i, j) = n01(rng);
      else
        m(i, j) = {n01(rng), n01(rng)};
    }
  return m;
}

TEST(RealSolverInPlace, SameBitsAsTheCopyingCompute) {
  std::mt19937 rng(11);
  const MatrixXd a = random_matrix<MatrixXd>(rng, 40), b = random_matrix<MatrixXd>(rng, 40);
  RealGeneralizedEigenSolver copying, in_place;
  ASSERT_EQ(copying.compute(a, b), EigenStatus::ok);
  // A solver that has solved before (its own matrices allocated): the moved-in matrices must
  // not come back holding the solver's old storage.
  ASSERT_EQ(in_place.compute(b, a), EigenStatus::ok);
  MatrixXd a_moved = a, b_moved = b;
  ASSERT_EQ(in_place.compute(std::move(a_moved), std::move(b_moved)), EigenStatus::ok);
  EXPECT_EQ(a_moved.size(), 0);
  EXPECT_EQ(b_moved.size(), 0);
  EXPECT_EQ(in_place.eigenvalues(), copying.eigenvalues());
  EXPECT_EQ(in_place.infinite(), copying.infinite());
  EXPECT_EQ(in_place.packed_eigenvectors(), copying.packed_eigenvectors());
  int pairs = 0;
  for (int j = 0; j < 40; ++j) {
    EXPECT_EQ(in_place.pair_member(j), copying.pair_member(j));
    pairs += in_place.pair_member(j) == 1;
  }
  EXPECT_GT(pairs, 0) << "the test pencil should have complex pairs";

  const MatrixXd taken = in_place.take_packed_eigenvectors();
  EXPECT_EQ(taken, copying.packed_eigenvectors());
  EXPECT_THROW((void)in_place.packed_eigenvectors(), std::logic_error);
  EXPECT_THROW((void)in_place.eigenvectors(), std::logic_error);
  EXPECT_EQ(in_place.eigenvalues(), copying.eigenvalues()) << "eigenvalues stay after the take";
  // The next compute gives vectors again.
  ASSERT_EQ(in_place.compute(a, b), EigenStatus::ok);
  EXPECT_EQ(in_place.packed_eigenvectors(), copying.packed_eigenvectors());
}

TEST(ComplexSolverInPlace, SameBitsAsTheCopyingCompute) {
  std::mt19937 rng(12);
  const MatrixXcd a = random_matrix<MatrixXcd>(rng, 30), b = random_matrix<MatrixXcd>(rng, 30);
  ComplexGeneralizedEigenSolver copying, in_place;
  ASSERT_EQ(copying.compute(a, b), EigenStatus::ok);
  MatrixXcd a_moved = a, b_moved = b;
  ASSERT_EQ(in_place.compute(std::move(a_moved), std::move(b_moved)), EigenStatus::ok);
  EXPECT_EQ(a_moved.size(), 0);
  EXPECT_EQ(in_place.eigenvalues(), copying.eigenvalues());
  EXPECT_EQ(in_place.eigenvectors(), copying.eigenvectors());
  const MatrixXcd taken = in_place.take_eigenvectors();
  EXPECT_EQ(taken, copying.eigenvectors());
  EXPECT_THROW((void)in_place.eigenvectors(), std::logic_error);
}

TEST(SolverInPlace, MisuseStillThrows) {
  RealGeneralizedEigenSolver s;
  EXPECT_THROW(s.compute(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 3)), std::invalid_argument);
  EXPECT_THROW((void)s.take_packed_eigenvectors(), std::logic_error);
  MatrixXd a = MatrixXd::Identity(3, 3), b = MatrixXd::Identity(3, 3);
  ASSERT_EQ(s.compute(std::move(a), std::move(b), false), EigenStatus::ok);
  EXPECT_THROW((void)s.take_packed_eigenvectors(), std::logic_error);  // not requested
}

std::vector<std::pair<Eigen::Index, Eigen::Index>> expected(
    std::initializer_list<std::pair<Eigen::Index, Eigen::Index>> b) {
  return b;
}

TEST(ColumnBlocks, WholeBelowTheThresholdEvenAboveWithPairsKeptTogether) {
  EXPECT_TRUE(column_blocks({}, 0).empty());
  EXPECT_EQ(column_blocks(std::vector<int>(255, 0), 255), expected({{0, 255}}));
  static_assert(kBlock == 64, "the cases below are written for blocks of 64 columns");
  // 304 real roots: 64 at a time until fewer than 96 are left (48), which go in one.
  EXPECT_EQ(column_blocks(std::vector<int>(304, 0), 304),
            expected({{0, 64}, {64, 128}, {128, 192}, {192, 256}, {256, 304}}));
  // 520: no block narrower than 32 (the last 72 in one).
  EXPECT_EQ(column_blocks(std::vector<int>(520, 0), 520), expected({{0, 64},
                                                                    {64, 128},
                                                                    {128, 192},
                                                                    {192, 256},
                                                                    {256, 320},
                                                                    {320, 384},
                                                                    {384, 448},
                                                                    {448, 520}}));
  // A pair at columns 63, 64 stays in the first block.
  std::vector<int> member(400, 0);
  member[63] = 1, member[64] = -1;
  EXPECT_EQ(column_blocks(member, 400),
            expected({{0, 65}, {65, 129}, {129, 193}, {193, 257}, {257, 321}, {321, 400}}));
  // Every block of a pencil of pairs starts on a pair's first column.
  // One real root first and one last, pairs between: every pair starts at an odd column.
  std::vector<int> pairs(1400, 0);
  for (std::size_t j = 1; j + 1 < pairs.size(); j += 2) pairs[j] = 1, pairs[j + 1] = -1;
  Eigen::Index covered = 0;
  for (const auto& [first, last] : column_blocks(pairs, 1400)) {
    EXPECT_EQ(first, covered);
    EXPECT_NE(pairs[static_cast<std::size_t>(first)], -1) << first;
    EXPECT_GE(last - first, kBlock / 2);
    covered = last;
  }
  EXPECT_EQ(covered, 1400);
}

TEST(ColumnBlocks, TheResidualsTakeNarrowerBlocksByTheSameRules) {
  static_assert(kResidualBlock == 32, "the cases below are written for blocks of 32 columns");
  // 532 real roots (19 cars): 32 at a time; the last 20, at least half a block, on their own.
  std::vector<std::pair<Eigen::Index, Eigen::Index>> nineteen;
  for (Eigen::Index first = 0; first < 512; first += 32) nineteen.emplace_back(first, first + 32);
  nineteen.emplace_back(512, 532);
  EXPECT_EQ(column_blocks(std::vector<int>(532, 0), 532, kResidualBlock), nineteen);
  // A pair at columns 31, 32 stays in the first block, and the blocks after it shift by one.
  std::vector<int> member(300, 0);
  member[31] = 1, member[32] = -1;
  const auto blocks = column_blocks(member, 300, kResidualBlock);
  ASSERT_GE(blocks.size(), 2u);
  EXPECT_EQ(blocks[0], std::make_pair(Eigen::Index{0}, Eigen::Index{33}));
  EXPECT_EQ(blocks[1], std::make_pair(Eigen::Index{33}, Eigen::Index{65}));
  EXPECT_EQ(blocks.back().second, 300);
  // Below the threshold the residuals too are one block.
  EXPECT_EQ(column_blocks(std::vector<int>(255, 0), 255, kResidualBlock), expected({{0, 255}}));
}

// Body (4 rigid + 20 free) and two trucks (2 constraint + 64 free), every mode kept:
// 2*4 + 40 + 2*128 = 304 states, above segment 3's threshold for the blocked paths.
struct Large {
  std::vector<ComponentData> edited;
  deck::Segment3 syn;
};

const Large& large() {
  static const Large l = [] {
    std::mt19937 rng(5);
    const auto body = testing::random_component(rng, 2.0, 0, 4, 20);
    const auto truck = testing::random_component(rng, 1.0, 2, 0, 64);
    Large out;
    out.syn = testing::random_constraints(rng, body, truck);
    std::vector<ComponentData> file = {compute_component_modes(truck.component).value(),
                                       compute_component_modes(body.component).value()};
    deck::Segment2 all;
    for (const auto& c : file) {
      all.nmode2.push_back(c.mode_count());
      std::vector<int> modes(static_cast<std::size_t>(c.mode_count()));
      std::iota(modes.begin(), modes.end(), 1);
      all.modes.push_back(modes);
    }
    out.edited = edit_modes(file, all).value();
    return out;
  }();
  return l;
}

SynthesisResult synthesize_large(SynthesisOptions options) {
  return synthesize(large().edited, large().syn, options).value();
}

TEST(LargeSynthesis, BlockedResidualsAreThoseOfEachRoot) {
  const SynthesisResult r = synthesize_large({});
  ASSERT_TRUE(r.real_form);
  ASSERT_EQ(r.system_size, 304);
  ASSERT_EQ(r.roots.size(), 304u);
  ASSERT_EQ(r.a_real.rows, 304);
  // A residual taken with another root's vector or eigenvalue (a block or pair mix-up) is
  // of order one; each root's own is at rounding level.
  double worst = 0.0, sum = 0.0;
  for (const Root& root : r.roots) {
    worst = std::max(worst, root.residual);
    sum += root.residual;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(sum, 0.0);

  // The eigenvalues are those of the bare dggev on the result's own A_s, B_s.
  RealGeneralizedEigenSolver bare;
  ASSERT_EQ(bare.compute(view(r.b_real), MatrixXd(-view(r.a_real)), false), EigenStatus::ok);
  double largest = 0.0;
  for (const Root& root : r.roots) largest = std::max(largest, std::abs(root.lambda));
  for (const Root& root : r.roots) {
    double nearest = 1e300;
    for (Eigen::Index j = 0; j < bare.eigenvalues().size(); ++j)
      nearest = std::min(nearest, std::abs(bare.eigenvalues()(j) - root.lambda));
    EXPECT_LT(nearest, 1e-9 * largest) << root.lambda;
  }
}

TEST(LargeSynthesis, RealFormAgreesWithTheComplexForm) {
  SynthesisOptions complex;
  complex.form = SynthesisOptions::Form::complex_only;
  const SynthesisResult r = synthesize_large({});
  const SynthesisResult c = synthesize_large(complex);
  ASSERT_FALSE(c.real_form);
  ASSERT_EQ(r.roots.size(), c.roots.size());
  double largest = 0.0;
  for (const Root& root : r.roots) largest = std::max(largest, std::abs(root.lambda));
  for (std::size_t k = 0; k < r.roots.size(); ++k) {
    ASSERT_LT(std::abs(r.roots[k].lambda - c.roots[k].lambda), 1e-9 * largest) << k;
    EXPECT_LT(c.roots[k].residual, 1e-12);
    // Normalised on the same dominant component, the rebuilt vectors agree (a pair's Re/Im
    // columns read from the wrong block would not).
    if (r.roots[k].dominant != c.roots[k].dominant) continue;  // a near tie of moduli
    double diff = 0.0;
    for (std::size_t i = 0; i < r.roots[k].eigenvector.size(); ++i)
      diff = std::max(diff, std::abs(r.roots[k].eigenvector[i] - c.roots[k].eigenvector[i]));
    EXPECT_LT(diff, 1e-6) << "root " << k;
  }
}

TEST(LargeSynthesis, WithoutTheSystemMatricesTheRootsAreTheSame) {
  SynthesisOptions lean;
  lean.keep_system_matrices = false;
  const SynthesisResult kept = synthesize_large({});
  const SynthesisResult r = synthesize_large(lean);
  EXPECT_TRUE(r.a_real.empty());
  EXPECT_TRUE(r.b_real.empty());
  ASSERT_EQ(r.roots.size(), kept.roots.size());
  for (std::size_t k = 0; k < r.roots.size(); ++k) {
    EXPECT_EQ(r.roots[k].lambda, kept.roots[k].lambda);
    EXPECT_EQ(r.roots[k].residual, kept.roots[k].residual);
    EXPECT_EQ(r.roots[k].eigenvector, kept.roots[k].eigenvector);
  }
}

// Segment 3 holds no dense Z_k: the pencil assembled again from the parts kept in Assembled
// (E_k, Psi_k), with the coupling's elimination released, has the bits of the first assembly;
// each Z_k written out by local_basis() is E_k and Psi_k in their blocks and zero elsewhere;
// and the spatial halves formed with it are PHI_k times Z_k's halves times v, taken here
// without local_basis.
TEST(LargeSynthesis, BasesFromTheirPartsGiveTheFirstAssemblyAndTheSpatialHalves) {
  Coupling cp = couple(large().edited, large().syn).value();
  std::vector<MatrixXd> psi;
  for (const auto& inst : cp.instances) psi.push_back(*real_mode_basis(*inst.data));
  const Assembled<double> sys = assemble(cp, psi);
  std::vector<MatrixXd> e;
  for (const auto& inst : cp.instances) e.push_back(cp.nonfree_map(inst));
  cp.elimination = MatrixXd();  // as synthesize() releases it

  MatrixXd a, b;
  assemble_again(cp, sys, a, b);
  ASSERT_EQ(a.rows(), 304);
  EXPECT_TRUE(a == sys.a);
  EXPECT_TRUE(b == sys.b);

  const int ni = sys.independent;
  std::mt19937 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  MatrixXd v(a.rows(), 7);
  for (Eigen::Index j = 0; j < v.cols(); ++j)
    for (Eigen::Index i = 0; i < v.rows(); ++i) v(i, j) = n01(rng);
  MatrixXd upper, lower;
  spatial_halves(cp, sys, v, upper, lower);
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const int n = inst.ordered, nn = inst.nonfree, nf = n - nn;
    const auto m = psi[k].cols();
    const MatrixXd z = local_basis(cp, sys, k);
    ASSERT_EQ(z.rows(), 2 * n);
    ASSERT_EQ(z.cols(), 2 * ni + m);
    MatrixXd rest = z;
    EXPECT_TRUE(MatrixXd(z.block(0, 0, nn, ni)) == e[k]);
    EXPECT_TRUE(MatrixXd(z.block(n, ni, nn, ni)) == e[k]);
    EXPECT_TRUE(MatrixXd(z.block(nn, 2 * ni, nf, m)) == psi[k].topRows(nf));
    EXPECT_TRUE(MatrixXd(z.block(n + nn, 2 * ni, nf, m)) == psi[k].bottomRows(nf));
    rest.block(0, 0, nn, ni).setZero();
    rest.block(n, ni, nn, ni).setZero();
    rest.block(nn, 2 * ni, nf, m).setZero();
    rest.block(n + nn, 2 * ni, nf, m).setZero();
    EXPECT_EQ(rest.cwiseAbs().maxCoeff(), 0.0) << "instance " << k;

    // The halves from the parts: [E_k v_top ; Psi_v eta], [E_k v_bottom ; Psi_x eta].
    const MatrixXd eta = v.middleRows(sys.eta_offset[k], m);
    MatrixXd up(n, v.cols()), low(n, v.cols());
    up.topRows(nn) = e[k] * v.topRows(ni);
    up.bottomRows(nf) = psi[k].topRows(nf) * eta;
    low.topRows(nn) = e[k] * v.middleRows(ni, ni);
    low.bottomRows(nf) = psi[k].bottomRows(nf) * eta;
    const MatrixXd phi = view(inst.data->phi);
    const MatrixXd want_up = phi * up, want_low = phi * low;
    const double scale = std::max(want_up.cwiseAbs().maxCoeff(), want_low.cwiseAbs().maxCoeff());
    EXPECT_LT(
        (upper.middleRows(inst.spatial_offset, inst.data->nj) - want_up).cwiseAbs().maxCoeff(),
        1e-12 * scale)
        << "instance " << k;
    EXPECT_LT(
        (lower.middleRows(inst.spatial_offset, inst.data->nj) - want_low).cwiseAbs().maxCoeff(),
        1e-12 * scale)
        << "instance " << k;
  }
}

// What run calls (the coupling formed first, so that the deck's G can go) gives the bits of
// the one-call synthesize().
TEST(LargeSynthesis, OnAFormedCouplingTheSameRoots) {
  const SynthesisResult whole = synthesize_large({});
  const SynthesisResult r = synthesize(couple(large().edited, large().syn).value(), {}).value();
  ASSERT_EQ(r.roots.size(), whole.roots.size());
  EXPECT_TRUE(r.a_real == whole.a_real);
  for (std::size_t k = 0; k < r.roots.size(); ++k) {
    EXPECT_EQ(r.roots[k].lambda, whole.roots[k].lambda);
    EXPECT_EQ(r.roots[k].residual, whole.roots[k].residual);
    EXPECT_EQ(r.roots[k].eigenvector, whole.roots[k].eigenvector);
  }
}

}  // namespace
}  // namespace dynalist::numeric
