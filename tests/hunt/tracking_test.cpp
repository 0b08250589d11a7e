// Mode tracking, the assignment, root finding and crossing refinement on synthetic data.
#include "hunt/tracking.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hunt/assignment.hpp"
#include "hunt/critical.hpp"
#include "hunt/labels.hpp"
#include "hunt/modes.hpp"
#include "hunt/root_finding.hpp"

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
  EXPECT_DOUBLE_EQ(damping_ratio_modern(l), 1.331225 / std::abs(l));
  EXPECT_FALSE(damping_ratio_report(cdouble(-3, 0)).has_value());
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
  std::vector<double> s_values;
  for (int k = 0; k <= 20; ++k) {
    const double s = 0.1 * k;
    sweep.push_back({s, crossing_pair(s)});
    s_values.push_back(s);
  }
  // Sort order does swap them (so the test can fail).
  ASSERT_LT(sweep[0].modes[0].lambda.imag(), 1.5);
  ASSERT_GT(sweep[20].modes[0].lambda.real(), -0.15);  // index 0 is then mode b
  auto tracks = track_modes(sweep);
  ASSERT_EQ(tracks.size(), 2u);
  for (const auto& t : tracks) ASSERT_EQ(t.points.size(), 21u);
  // Track 0 starts at the lower frequency: mode a all the way.
  for (std::size_t k = 0; k < 21; ++k) {
    const double s = s_values[k];
    EXPECT_NEAR(tracks[0].points[k].sample.lambda.imag(), 1.0 + s, 1e-12) << "s=" << s;
    EXPECT_NEAR(tracks[0].points[k].sample.lambda.real(), -0.1 - 0.05 * s, 1e-12);
    EXPECT_NEAR(tracks[1].points[k].sample.lambda.imag(), 3.0 - s, 1e-12);
    EXPECT_EQ(tracks[0].points[k].speed_index, static_cast<int>(k));
  }
}

TEST(Tracking, ModesThatAppearStartNewTracks) {
  ModeSample a{{-1, 2}, {{1, 0}, {0, 0}}, 0};
  ModeSample b{{-2, 0}, {{0, 0}, {1, 0}}, 1};
  std::vector<SpeedModes> sweep = {{1, {a}}, {2, {a, b}}, {3, {b}}};
  auto tracks = track_modes(sweep);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].points.size(), 2u);  // a at speeds 0, 1
  EXPECT_EQ(tracks[1].points.front().speed_index, 1);
  EXPECT_EQ(tracks[1].points.size(), 2u);  // b at 1, 2
}

TEST(RootFinding, BrentOnSmoothAndSteepFunctions) {
  auto f = [](double x) { return std::cos(x) - x; };
  auto r = brent_zero(f, 0, 1, f(0), f(1), 1e-12);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 0.7390851332151607, 1e-11);
  EXPECT_LT(r.evaluations, 12);
  auto g = [](double x) { return std::pow(x - 0.3, 3); };  // flat near the root
  auto q = brent_zero(g, -2, 5, g(-2), g(5), 1e-9);
  EXPECT_NEAR(q.x, 0.3, 1e-6);
  EXPECT_THROW(brent_zero(f, 2, 3, f(2), f(3), 1e-9), std::invalid_argument);
  EXPECT_EQ(brent_zero(f, 0, 2, 0.0, f(2), 1e-9).x, 0.0);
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

TEST(Critical, RefinesEveryCrossingOnTheFollowedMode) {
  std::vector<double> speeds;
  std::vector<SpeedModes> sweep;
  for (double v = 50; v <= 600; v += 25) {
    speeds.push_back(v);
    sweep.push_back({v, synthetic_vehicle(v)});
  }
  auto tracks = track_modes(sweep);
  int solves = 0;
  auto crossings = find_crossings(tracks, speeds, [&](double v) {
    ++solves;
    return synthetic_vehicle(v);
  });
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_NEAR(crossings[0].speed, 123.456, 1e-3);
  EXPECT_TRUE(crossings[0].destabilizing);
  EXPECT_NEAR(crossings[0].frequency_hz, (10.0 + 1.23456) / (2 * std::numbers::pi), 1e-4);
  EXPECT_NEAR(crossings[1].speed, 400.5, 1e-3);
  EXPECT_FALSE(crossings[1].destabilizing);
  EXPECT_EQ(crossings[0].track, crossings[1].track);
  EXPECT_LT(solves, 60);
  const Crossing* c = critical_speed(crossings);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->speed, crossings[0].speed);
}

TEST(Labels, FromTheDominantCoordinate) {
  EXPECT_EQ(coordinate_label(0), "front truck, front wheelset, lateral");
  EXPECT_EQ(coordinate_label(10), "rear truck, front wheelset, lateral");
  EXPECT_EQ(coordinate_label(13), "rear truck, truck frame, yaw");
  EXPECT_EQ(coordinate_label(8), "body, lateral");
  EXPECT_EQ(coordinate_label(9), "body, yaw");
  EXPECT_EQ(coordinate_label(17), "body, yaw");
  Track t1{{{0, {{-1, 1}, {}, 4}}, {1, {{-1, 1}, {}, 14}}, {2, {{-1, 1}, {}, 14}}}};
  Track t2{{{0, {{-1, 1}, {}, 14}}}};
  auto labels = track_labels({t1, t2});  // shapes empty: named by the dominant coordinate
  EXPECT_EQ(labels[0], "rear truck, rear wheelset, lateral");
  EXPECT_EQ(labels[1], "rear truck, rear wheelset, lateral #2");
}

TEST(Labels, PairsOfTruckModesMoveBothTrucks) {
  std::vector<cdouble> shape(18, cdouble(0.01, 0));
  shape[12] = 1;          // rear truck frame lateral dominates
  shape[2] = {0.9, 0.1};  // the front truck's frame nearly as much, in phase
  EXPECT_EQ(mode_label({{-1, 30}, shape, 12}), "both trucks, truck frame, lateral");
  shape[2] = {-0.8, 0.2};
  EXPECT_EQ(mode_label({{-1, 30}, shape, 12}), "both trucks, truck frame, lateral");
  shape[2] = {0.3, 0};  // mostly the rear truck
  EXPECT_EQ(mode_label({{-1, 30}, shape, 12}), "rear truck, truck frame, lateral");
  shape[8] = 2;  // body lateral dominates: no pairing
  EXPECT_EQ(mode_label({{-1, 30}, shape, 8}), "body, lateral");
}

}  // namespace
