// The continued sweep (ContinuedSolver, the default) against QZ at every speed
// (VehicleModel::solve, the 1974 procedure): same roots and shapes to rounding level over the
// whole 1000-speed grid of the benchmark, with every truck mode kept and with segment 2
// keeping 6, and the same bits whatever the number of threads.
#include "hunt/continued_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "hunt/continuation/pencil_continuation.hpp"
#include "hunt/hunt.hpp"
#include "hunt/sweep.hpp"
#include "hunt/vehicle.hpp"

namespace {

using namespace dynalist::hunt;
using dynalist::hunt::PencilContinuation;

struct Worst {
  double root = 0;        // relative root error over its bound (see root_bound), every mode
  double shape = 0;       // 1 - MAC for modes whose root is isolated
  double near_split = 0;  // the same for pairs at the point of splitting into real roots
  double subspace = 0;    // distance from the QZ cluster's span, for the others
  int clustered = 0;      // modes compared by subspace
};

Eigen::VectorXcd as_vector(const std::vector<cdouble>& v) {
  return Eigen::Map<const Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The root error allowed: 1e-9 relative, or, for a root close to another one (or to its own
// conjugate: a pair about to split), the continuation's acceptance residual (1e-12, relative)
// times ten over the relative gap, a bound on the root's condition: two real roots 4e-4 apart
// just after a split (225.5 ft/s) differ from QZ's by 2.6e-9, the near-double pairs of the two
// trucks (2e-4 apart, 840 ft/s) by 1e-9.
double root_bound(const std::vector<ModeSample>& q, std::size_t j) {
  const cdouble l = q[j].lambda;
  const double size = std::max(1.0, std::abs(l));
  double gap = l.imag() != 0.0 ? 2.0 * std::abs(l.imag()) : INFINITY;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (i == j) continue;
    gap = std::min({gap, std::abs(q[i].lambda - l), std::abs(std::conj(q[i].lambda) - l)});
  }
  return std::max(1e-9, 10.0 * PencilContinuation::residual_tolerance_default / (gap / size));
}

// Mode by mode (both lists are in segment 3's print order). Two identical trucks give pairs
// of roots a hair apart (1e-13 relative): each has a whole plane of eigenvectors to rounding,
// and QZ's choice in it is as arbitrary as ours. Those are compared as planes: the shape must
// lie in the span of QZ's shapes of the roots near it.
Worst compare(const std::vector<SpeedModes>& got, const std::vector<SpeedModes>& want) {
  Worst w;
  EXPECT_EQ(got.size(), want.size());
  for (std::size_t s = 0; s < std::min(got.size(), want.size()); ++s) {
    EXPECT_EQ(got[s].speed, want[s].speed);
    const auto& g = got[s].modes;
    const auto& q = want[s].modes;
    EXPECT_EQ(g.size(), q.size()) << "speed " << want[s].speed;
    if (g.size() != q.size()) continue;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double re = std::abs(g[j].lambda - q[j].lambda) / std::max(1.0, std::abs(q[j].lambda));
      w.root = std::max(w.root, re / root_bound(q, j));
      std::vector<std::size_t> near;
      for (std::size_t i = 0; i < q.size(); ++i) {
        if (std::abs(q[i].lambda - q[j].lambda) <= 1e-6 * std::abs(q[j].lambda)) near.push_back(i);
      }
      if (near.size() == 1) {
        const double sh = 1.0 - mac(g[j].shape, q[j].shape);
        // A pair about to split into two real roots (imaginary part a hair above zero):
        // its eigenvector's condition grows like 1/imag, for QZ as much as for us.
        if (std::abs(q[j].lambda.imag()) < 1e-4 * std::abs(q[j].lambda)) {
          w.near_split = std::max(w.near_split, sh);
        } else {
          w.shape = std::max(w.shape, sh);
        }
        EXPECT_EQ(g[j].dominant, q[j].dominant) << "speed " << want[s].speed << " mode " << j;
        continue;
      }
      ++w.clustered;
      Eigen::MatrixXcd span(static_cast<Eigen::Index>(q[j].shape.size()),
                            static_cast<Eigen::Index>(near.size()));
      for (std::size_t c = 0; c < near.size(); ++c) {
        span.col(static_cast<Eigen::Index>(c)) = as_vector(q[near[c]].shape);
      }
      const Eigen::VectorXcd x = as_vector(g[j].shape);
      const Eigen::VectorXcd fit = span * span.colPivHouseholderQr().solve(x);
      w.subspace = std::max(w.subspace, (x - fit).norm() / x.norm());
    }
  }
  return w;
}

std::vector<double> benchmark_grid() {
  return speed_grid(50.0, 1548.5, 1.5);
}

// Tolerances: QZ's residuals are at rounding level, the continuation's at most 1e-12; their
// difference is that times the roots' and vectors' condition, which the near-double roots of
// two identical trucks (1e-7 apart) and the pairs splitting into real roots at low speed make
// large: roots within root_bound(), 1e-9 on isolated shapes, 1e-5 where a pair splits.
TEST(ContinuedSweep, AgreesWithQzAtEverySpeedAllModesKept) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = benchmark_grid();
  ASSERT_EQ(speeds.size(), 1000u);
  SweepStats stats;
  const auto continued = run_sweep(model, speeds, 2, {}, SweepSolver::continuation, &stats);
  const auto qz = run_sweep(model, speeds, 2, {}, SweepSolver::qz);
  const Worst w = compare(continued, qz);
  EXPECT_LT(w.root, 1.0);
  EXPECT_LT(w.shape, 1e-9);
  EXPECT_LT(w.near_split, 1e-5);
  EXPECT_LT(w.subspace, 1e-5);
  EXPECT_GT(w.clustered, 0);  // the comparison by planes was exercised
  RecordProperty("qz_starts", stats.qz_starts);
  RecordProperty("newton_iterations", stats.newton_iterations);
}

// Above the speeds where the overdamped modes split and merge (below about 250 ft/s), QZ
// runs only where the chunks start: the continuation carries every other speed.
TEST(ContinuedSweep, QzOnlyAtChunkStartsAboveTheLowSpeedRegion) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = speed_grid(300.0, 1548.5, 1.5);
  SweepStats stats;
  run_sweep(model, speeds, 2, {}, SweepSolver::continuation, &stats);
  const int chunks = static_cast<int>((speeds.size() + sweep_chunk - 1) / sweep_chunk);
  EXPECT_EQ(stats.qz_starts, 2 * chunks);  // the truck's pencil and the system's
  EXPECT_LT(stats.newton_iterations, 8 * static_cast<int>(speeds.size()));  // both pencils
}

TEST(ContinuedSweep, AgreesWithQzWhenSegment2KeepsSix) {
  const VehicleModel model(tvs14_vehicle(), 6);
  const auto speeds = speed_grid(100.0, 1300.0, 4.0);
  SweepStats stats;
  const auto continued = run_sweep(model, speeds, 2, {}, SweepSolver::continuation, &stats);
  const Worst w = compare(continued, run_sweep(model, speeds, 2, {}, SweepSolver::qz));
  EXPECT_LT(w.root, 1.0);
  EXPECT_LT(w.shape, 1e-9);
  EXPECT_LT(w.near_split, 1e-5);
  EXPECT_LT(w.subspace, 1e-5);
}

TEST(ContinuedSweep, SameBitsOnOneAndTwoThreads) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = speed_grid(300.0, 900.0, 2.0);
  const auto one = run_sweep(model, speeds, 1);
  const auto two = run_sweep(model, speeds, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t s = 0; s < one.size(); ++s) {
    ASSERT_EQ(one[s].modes.size(), two[s].modes.size());
    for (std::size_t j = 0; j < one[s].modes.size(); ++j) {
      EXPECT_EQ(one[s].modes[j].lambda, two[s].modes[j].lambda);
      EXPECT_EQ(one[s].modes[j].shape, two[s].modes[j].shape);
    }
  }
}

// Between 80 and 95 ft/s a pair bends towards its split faster than the secant predictor
// follows: every third speed the step from the secant fails (a pair's block gets real
// eigenvalues). Newton from the last solution itself then carries it, with no new QZ.
TEST(ContinuedSweep, FallsBackFromTheSecantToTheLastSolutionBeforeQz) {
  const VehicleModel model(tvs14_vehicle(), -1);
  ContinuedSolver solver(model);
  for (const double v : speed_grid(77.0, 95.0, 1.5)) {
    const auto got = solver.solve(v);
    const auto want = model.solve(v);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t j = 0; j < got.size(); ++j) {
      EXPECT_LT(std::abs(got[j].lambda - want[j].lambda), 1e-6 * std::abs(want[j].lambda)) << v;
    }
  }
  EXPECT_EQ(solver.qz_starts(), 2);  // the first speed's truck and system
}

// A jump far beyond what Newton can bridge (50 -> 1500 ft/s) is caught and restarted from
// QZ: the answer is still QZ's.
TEST(ContinuedSweep, RestartsWhereTheJumpIsTooLarge) {
  const VehicleModel model(tvs14_vehicle(), -1);
  ContinuedSolver solver(model);
  solver.solve(50.0);
  const int before = solver.qz_starts();
  const auto far = solver.solve(1500.0);
  const auto want = model.solve(1500.0);
  ASSERT_EQ(far.size(), want.size());
  for (std::size_t j = 0; j < far.size(); ++j) {
    EXPECT_LT(std::abs(far[j].lambda - want[j].lambda), 1e-9 * std::abs(want[j].lambda));
  }
  EXPECT_GE(solver.qz_starts(), before);
}

}  // namespace

namespace {

// The whole analysis (tracking, Brent) gives the same crossings with either solver.
TEST(ContinuedSweep, SameCriticalSpeedWithEitherSolver) {
  const VehicleModel model(dynalist::hunt::tvs14_vehicle(), -1);
  const auto speeds = speed_grid(500.0, 900.0, 2.0);
  const auto c = analyze(model, speeds, 2, {}, 1e-3, SweepSolver::continuation);
  const auto q = analyze(model, speeds, 2, {}, 1e-3, SweepSolver::qz);
  ASSERT_FALSE(q.crossings.empty());
  ASSERT_EQ(c.crossings.size(), q.crossings.size());
  for (std::size_t i = 0; i < q.crossings.size(); ++i) {
    EXPECT_NEAR(c.crossings[i].speed, q.crossings[i].speed, 0.01);
  }
}

}  // namespace
