// Mode tracking, the assignment, crossing detection and refinement on synthetic data.
#include "hunt/tracking.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "hunt/assignment.hpp"
#include "hunt/critical.hpp"
#include "hunt/modes.hpp"

namespace {

using namespace dynalist::hunt;

TEST(Assignment, HungarianBeatsGreedy) {
  // Greedy-by-best takes 0.9 first and is left with 0.1 (total 1.0); the optimum is 1.65.
  std::vector<std::vector<double>> s = {{0.9, 0.8}, {0.85, 0.1}};
  EXPECT_EQ(max_score_assignment(s), (std::vector<int>{1, 0}));
}

TEST(Assignment, RectangularLeavesRowsOrColumnsOut) {
  std::vector<std::vector<double>> wide = {{0.1, 0.2, 0.9}, {0.8, 0.7, 0.95}};
  EXPECT_EQ(max_score_assignment(wide), (std::vector<int>{2, 0}));
  std::vector<std::vector<double>> tall = {{0.1}, {0.9}, {0.3}};
  EXPECT_EQ(max_score_assignment(tall), (std::vector<int>{-1, 0, -1}));
  EXPECT_TRUE(max_score_assignment({}).empty());
}

TEST(Assignment, MatchesBruteForceOnAPermutationProblem) {
  // 5 x 5 scores from a fixed pseudo-random sequence: compare with all 120 permutations.
  std::vector<std::vector<double>> s(5, std::vector<double>(5));
  unsigned x = 12345;
  for (auto& r : s) {
    for (auto& v : r) {
      x = x * 1103515245u + 12345u;
      v = static_cast<double>((x >> 8) % 1000) / 1000.0;
    }
  }
  std::vector<int> p = {0, 1, 2, 3, 4};
  double best = -1;
  do {
    double t = 0;
    for (std::size_t r = 0; r < 5; ++r) t += s[r][static_cast<std::size_t>(p[r])];
    best = std::max(best, t);
  } while (std::next_permutation(p.begin(), p.end()));
  auto a = max_score_assignment(s);
  double got = 0;
  for (std::size_t r = 0; r < 5; ++r) got += s[r][static_cast<std::size_t>(a[r])];
  EXPECT_NEAR(got, best, 1e-12);
}

TEST(Modes, Conventions) {
  const cdouble l(-1.331225, 5.964313);
  EXPECT_NEAR(frequency_hz(l), 5.964313 / (2 * std::numbers::pi), 1e-15);
  EXPECT_DOUBLE_EQ(*damping_ratio_report(l), -1.331225 / 5.964313);
  EXPECT_DOUBLE_EQ(damping_ratio(l), 1.331225 / std::abs(l));
  EXPECT_GT(damping_ratio(l), 0);                 // decaying: positive
  EXPECT_LT(damping_ratio(cdouble(0.1, 30)), 0);  // growing: negative
  EXPECT_FALSE(damping_ratio_report(cdouble(-3, 0)).has_value());
  EXPECT_DOUBLE_EQ(*time_constant(cdouble(-4, 0)), 0.25);
  EXPECT_FALSE(time_constant(cdouble(0, 0)).has_value());
  EXPECT_EQ(mac({{1, 0}, {0, 0}}, {{0, 0}, {1, 0}}), 0.0);
  EXPECT_NEAR(mac({{1, 0}, {0, 1}}, {{0, 2}, {-2, 0}}), 1.0, 1e-15);  // scaled by 2i
}

// Two modes whose frequencies cross at s = 1 while their shapes change slowly. The solver
// returns them sorted by frequency, as an eigensolver's order would: index 0 swaps at s = 1.
std::vector<ModeSample> crossing_pair(double s) {
  ModeSample a{{-0.1 - 0.05 * s, 1.0 + s}, {{1, 0}, {0.2 * s, 0}, {0, 0.1}}, 0};
  ModeSample b{{-0.3 + 0.1 * s, 3.0 - s}, {{0.1 * s, 0}, {1, 0}, {0.5, -0.2 * s}}, 1};
  std::vector<ModeSample> m = {a, b};
  std::sort(m.begin(), m.end(), [](const ModeSample& x, const ModeSample& y) {
    return x.lambda.imag() < y.lambda.imag();
  });
  return m;
}

TEST(Tracking, FollowsShapesThroughAFrequencyCrossing) {
  std::vector<SpeedModes> sweep;
  for (int k = 0; k <= 20; ++k) sweep.push_back({0.1 * k, crossing_pair(0.1 * k)});
  // Sort order does swap them (so the test can fail).
  ASSERT_LT(sweep[0].modes[0].lambda.imag(), 1.5);
  ASSERT_GT(sweep[20].modes[0].lambda.real(), -0.15);  // index 0 is then mode b
  const auto states = track_modes(sweep);
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double s = 0.1 * static_cast<double>(k);
    ASSERT_EQ(states[k].size(), 2u);
    // Mode 1 starts at the lower frequency: mode a all the way.
    EXPECT_NEAR(states[k][0].lead().lambda.imag(), 1.0 + s, 1e-12) << "s=" << s;
    EXPECT_NEAR(states[k][0].lead().lambda.real(), -0.1 - 0.05 * s, 1e-12);
    EXPECT_NEAR(states[k][1].lead().lambda.imag(), 3.0 - s, 1e-12);
  }
}

// An oscillator of one coordinate pair whose damping grows with s: a complex pair until
// s = 1, two real roots after (-c/2 +- sqrt(c^2/4 - 1)), beside a second, lightly damped
// mode. Real roots are listed as the solver lists them (both), the pair as one member.
std::vector<ModeSample> splitting_pair(double c) {
  std::vector<ModeSample> m;
  const std::vector<cdouble> shape = {{1, 0}, {0.3, 0}, {0.01, 0}};
  const double d = c * c / 4 - 1;
  if (d < 0) {
    m.push_back({{-c / 2, std::sqrt(-d)}, shape, 0});
  } else {
    m.push_back({{-c / 2 + std::sqrt(d), 0}, shape, 0});
    m.push_back({{-c / 2 - std::sqrt(d), 0}, {{1, 0}, {0.35, 0}, {0.02, 0}}, 0});
  }
  m.push_back({{-0.05, 7.0}, {{0.01, 0}, {0.1, 0}, {1, 0}}, 2});
  return m;
}

TEST(Tracking, APairThatSplitsIntoRealRootsAndMergesAgainStaysOneMode) {
  std::vector<SpeedModes> sweep;
  for (int k = 0; k <= 60; ++k) {
    const double c = 1.0 + 0.05 * k;  // split at c = 2 (k = 20)
    sweep.push_back({c, splitting_pair(c)});
  }
  for (int k = 59; k >= 0; --k) sweep.push_back({1.0 + 0.05 * k, splitting_pair(1.0 + 0.05 * k)});
  const auto states = track_modes(sweep);
  for (std::size_t k = 0; k < states.size(); ++k) {
    ASSERT_EQ(states[k].size(), 2u) << "speed " << k;  // no fragment ever starts
    const double c = sweep[k].speed;
    const ModeState& s = states[k][0];
    if (c < 2 - 1e-9) {
      EXPECT_TRUE(s.oscillatory());
    } else if (c > 2 + 1e-9) {
      ASSERT_EQ(s.count, 2);
      EXPECT_GT(s.roots[0].lambda.real(), s.roots[1].lambda.real());  // less stable first
    }
    EXPECT_NEAR(states[k][1].lead().lambda.imag(), 7.0, 0);
  }
}

TEST(Tracking, APairWithinTheNoiseOfTheAxisIsADoubleRealRoot) {
  // imag 1e-8 beside a root of modulus 100: below root_noise times the largest modulus.
  std::vector<ModeSample> m = {{{-40, 1e-8}, {{1, 0}, {0, 0}}, 0},
                               {{-1, 100}, {{0, 0}, {1, 0}}, 1}};
  ModeTracker t;
  const auto& s = t.add(m);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].count, 2);
  EXPECT_FALSE(s[0].oscillatory());
  EXPECT_EQ(s[0].roots[0].lambda, cdouble(-40, 0));
  EXPECT_EQ(s[0].roots[1].lambda, cdouble(-40, 0));
  // A genuine, slow oscillation is kept as such.
  m[0].lambda = {-40, 0.5};
  EXPECT_TRUE(ModeTracker().add(m)[0].oscillatory());
}

// Feeds the detector with one mode whose real part is sigma(v), frequency 10 rad/s, beside a
// mode of modulus 1000 (the pencil's scale: noise 1e-3).
CrossingDetector detect(const std::function<double(double)>& sigma, double from, double to,
                        double step) {
  CrossingDetector d;
  ModeTracker t;
  std::size_t k = 0;
  for (double v = from; v <= to + 1e-9; v += step, ++k) {
    std::vector<ModeSample> m = {{{sigma(v), 10.0}, {{1, 0}, {0, 0}}, 0},
                                 {{-50, 1000}, {{0, 0}, {1, 0}}, 1}};
    d.add(k, v, t.add(m));
  }
  return d;
}

TEST(Crossings, NoiseAroundZeroIsNeutralNotACrossing) {
  // Rounding-size real parts of changing sign (as at zero conicity): no crossing at all.
  const auto d = detect([](double v) { return 1e-4 * std::sin(7 * v); }, 100, 500, 1);
  EXPECT_TRUE(d.brackets().empty());
  EXPECT_TRUE(d.unstable_starts().empty());
  EXPECT_EQ(d.neutral_modes(), std::vector<int>{0});
  // The same shape ten times larger is a real sign change, many times over.
  EXPECT_GT(detect([](double v) { return 1e-2 * std::sin(7 * v); }, 100, 500, 1).brackets().size(),
            50u);
}

TEST(Crossings, ACrossingThroughNeutralSpeedsIsBracketedFromTheLastSign) {
  // Stable, then within the noise for 3 speeds, then unstable.
  const auto d = detect([](double v) { return 2e-4 * (v - 10); }, 0, 20, 1);
  ASSERT_EQ(d.brackets().size(), 1u);
  const Bracket& b = d.brackets()[0];
  EXPECT_TRUE(b.destabilizing);
  EXPECT_EQ(b.a, 4);  // sigma = -1.2e-3; at 5, -1e-3 is inside the noise (1.0012e-3)
  EXPECT_EQ(b.b, 16);
  EXPECT_EQ(b.target, 0);
}

TEST(Crossings, AModeUnstableAtTheFirstSpeedIsUnstableFromBelowTheRange) {
  const auto d = detect([](double v) { return 0.5 - 0.001 * v; }, 100, 1000, 50);
  ASSERT_EQ(d.unstable_starts().size(), 1u);
  EXPECT_EQ(d.unstable_starts()[0].speed, 100);
  ASSERT_EQ(d.brackets().size(), 1u);  // it restabilizes at 500
  EXPECT_FALSE(d.brackets()[0].destabilizing);
  const auto c = critical_speed({}, d.unstable_starts(), 100);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->below_range);
  EXPECT_EQ(c->speed, 100);
}

// A synthetic vehicle: mode h becomes unstable at 123.456 and stable again at 400.5;
// mode s stays stable; their frequencies cross. Solved in frequency order.
std::vector<ModeSample> synthetic_vehicle(double v) {
  const double sigma_h = 1e-4 * (v - 123.456) * (400.5 - v);
  ModeSample h{{sigma_h, 10.0 + 0.01 * v}, {{1, 0}, {0.3, 0.1}, {0, 0}}, 0};
  ModeSample s{{-0.5, 13.0 - 0.005 * v}, {{0, 0}, {0.2, 0}, {1, 0}}, 2};
  std::vector<ModeSample> m = {h, s};
  std::sort(m.begin(), m.end(), [](const ModeSample& x, const ModeSample& y) {
    return x.lambda.imag() < y.lambda.imag();
  });
  return m;
}

TEST(Crossings, RefinesEveryCrossingOnTheFollowedModeWithToms748) {
  CrossingDetector d;
  ModeTracker t;
  std::size_t k = 0;
  for (double v = 50; v <= 600; v += 25, ++k) d.add(k, v, t.add(synthetic_vehicle(v)));
  int solves = 0;
  const ModeSolver solve = [&](double v) {
    ++solves;
    return synthetic_vehicle(v);
  };
  ASSERT_EQ(d.brackets().size(), 2u);
  std::vector<Crossing> crossings;
  for (const auto& b : d.brackets()) crossings.push_back(refine_crossing(b, solve, 1e-3));
  EXPECT_NEAR(crossings[0].speed, 123.456, 1e-3);
  EXPECT_TRUE(crossings[0].destabilizing);
  EXPECT_NEAR(crossings[0].frequency_hz, (10.0 + 1.23456) / (2 * std::numbers::pi), 1e-4);
  EXPECT_NEAR(crossings[1].speed, 400.5, 1e-3);
  EXPECT_FALSE(crossings[1].destabilizing);
  EXPECT_EQ(crossings[0].mode, crossings[1].mode);
  EXPECT_EQ(crossings[0].shape.size(), 3u);
  EXPECT_LT(solves, 30);  // TOMS 748 on a smooth function: a handful per crossing
  const auto c = critical_speed(crossings, d.unstable_starts(), 50);
  ASSERT_TRUE(c.has_value());
  EXPECT_FALSE(c->below_range);
  EXPECT_EQ(c->speed, crossings[0].speed);
}

}  // namespace
