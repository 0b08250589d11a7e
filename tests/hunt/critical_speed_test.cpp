// The TVS car's critical speed from the sweep (component mode synthesis, tracking, TOMS 748)
// against an independent computation in this file: the 14-coordinate directly coupled
// system assembled from Table 1 by hand (no G, no component modes, no QZ), its largest real
// part bisected over speed. The sweep's results must not depend on the thread count; the
// modes, labels, neutral modes and the critical speed's two special cases on the real car.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include "hunt/analysis.hpp"
#include "hunt/labels.hpp"
#include "hunt/outputs.hpp"
#include "hunt/sweep.hpp"
#include "hunt/tracking.hpp"
#include "hunt/vehicle.hpp"

namespace {

using namespace dynalist::hunt;

// Coordinates: front truck 0-5 (front wheelset y, psi; truck y, psi; rear wheelset y, psi),
// rear truck 6-11, body 12 (y) and 13 (psi).
struct Direct {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(14, 14), c = m, k = m;
};

Direct assemble_directly(const Vehicle& v, double speed) {
  Direct d;
  const double b = v.truck_wheelbase / 2, l = v.half_truck_center_distance;
  const double f = v.creep_coefficient, a = v.half_track_gauge;
  auto element = [&](Eigen::MatrixXd& x, double value, const Eigen::VectorXd& g) {
    x += value * g * g.transpose();  // a spring (damper) stretched by g . q
  };
  auto e = [](int i) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(14);
    g(i) = 1;
    return g;
  };
  d.m(12, 12) = v.body_mass;
  d.m(13, 13) = v.body_yaw_inertia;
  for (int t = 0; t < 2; ++t) {
    const int o = 6 * t;
    const double at = t == 0 ? l : -l;  // truck centre's position along the body
    d.m(o + 2, o + 2) = v.truck_mass;
    d.m(o + 3, o + 3) = v.truck_yaw_inertia;
    for (int w = 0; w < 2; ++w) {
      const int y = o + 4 * w, psi = y + 1;
      const double xw = w == 0 ? b : -b;  // wheelset position along the truck
      d.m(y, y) = v.wheelset_mass;
      d.m(psi, psi) = v.wheelset_yaw_inertia;
      const Eigen::VectorXd lateral = e(y) - e(o + 2) - xw * e(o + 3);
      const Eigen::VectorXd yaw = e(psi) - e(o + 3);
      element(d.k, v.primary_lateral_stiffness, lateral);
      element(d.c, v.primary_lateral_damping, lateral);
      element(d.k, v.primary_yaw_stiffness, yaw);
      element(d.c, v.primary_yaw_damping, yaw);
      // linear creep: lateral force -2f (y'/V - psi), yaw moment -2f a^2 psi'/V - 2 f a lambda y/r0
      d.c(y, y) += 2 * f / speed;
      d.k(y, psi) += -2 * f;
      d.c(psi, psi) += 2 * f * a * a / speed;
      d.k(psi, y) += 2 * f * a * v.cone_angle / v.wheel_radius;
    }
    const Eigen::VectorXd sec_lat = e(o + 2) - e(12) - at * e(13);
    const Eigen::VectorXd sec_yaw = e(o + 3) - e(13);
    element(d.k, v.secondary_lateral_stiffness, sec_lat);
    element(d.c, v.secondary_lateral_damping, sec_lat);
    element(d.k, v.secondary_yaw_stiffness, sec_yaw);
    element(d.c, v.secondary_yaw_damping, sec_yaw);
  }
  return d;
}

// Largest real part of the roots of M q'' + C q' + K q = 0 (standard eigenproblem of the
// first-order matrix; M is diagonal and non-singular here).
double largest_real_part(const Vehicle& v, double speed) {
  const Direct d = assemble_directly(v, speed);
  const Eigen::MatrixXd minv = d.m.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(28, 28);
  a.topRightCorner(14, 14).setIdentity();
  a.bottomLeftCorner(14, 14) = -minv * d.k;
  a.bottomRightCorner(14, 14) = -minv * d.c;
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  return es.eigenvalues().real().maxCoeff();
}

double independent_critical_speed(const Vehicle& v, double lo, double hi, double step) {
  // scan for the first sign change, then bisect to 1e-5 ft/s
  double a = lo, fa = largest_real_part(v, a);
  EXPECT_LT(fa, 0) << "the car must be stable at the start of the scan";
  for (double x = lo + step; x <= hi + 1e-9; x += step) {
    const double fx = largest_real_part(v, x);
    if (fx >= 0) {
      double b = x;
      while (b - a > 1e-5) {
        const double mid = 0.5 * (a + b);
        (largest_real_part(v, mid) < 0 ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    a = x;
    fa = fx;
  }
  return std::nan("");
}

TEST(CriticalSpeed, TvsCarMatchesTheDirectlyCoupledSystem) {
  const Vehicle v = tvs14_vehicle();
  const double independent = independent_critical_speed(v, 50, 2000, 10);
  ASSERT_TRUE(std::isfinite(independent)) << "no instability below 2000 ft/s";

  const VehicleModel model(v, -1);
  const HuntResult r = analyze(model, speed_grid(50, 2000, 25), 0);
  ASSERT_TRUE(r.critical.has_value());
  const CriticalSpeed& c = *r.critical;
  EXPECT_FALSE(c.below_range);
  EXPECT_NEAR(c.speed, independent, 0.05);
  // The reported mode is the one that goes unstable: its real part is ~0 there and it is
  // a genuine oscillation; its shape is the eigenvector there.
  EXPECT_NEAR(c.lambda.real(), 0, 1e-4);
  EXPECT_GT(frequency_hz(c.lambda), 0.1);
  EXPECT_EQ(c.shape.size(), 18u);
  EXPECT_EQ(r.reference_kind, ReferenceKind::critical_speed);
  EXPECT_EQ(r.reference_speed, c.speed);
  std::printf("critical speed %.4f ft/s (independent %.4f), %s, %.4f Hz\n", c.speed, independent,
              r.label(c.mode).c_str(), frequency_hz(c.lambda));
}

TEST(CriticalSpeed, AllModesKeptEqualsTheDirectSystemAtEverySpeed) {
  // With every truck mode kept the synthesis is exact (METHOD.md, "Exactness check"): the
  // tracked modes' roots are the direct system's roots.
  const Vehicle v = tvs14_vehicle();
  const VehicleModel model(v, -1);
  for (double speed : {100.0, 450.0, 900.0}) {
    const auto modes = model.solve(speed);
    const Direct d = assemble_directly(v, speed);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(28, 28);
    a.topRightCorner(14, 14).setIdentity();
    a.bottomLeftCorner(14, 14) = -d.m.inverse() * d.k;
    a.bottomRightCorner(14, 14) = -d.m.inverse() * d.c;
    Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
    for (const auto& m : modes) {
      double best = 1e300;
      for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
        best = std::min(best, std::abs(es.eigenvalues()(k) - m.lambda));
      }
      EXPECT_LT(best, 1e-7 * std::max(1.0, std::abs(m.lambda))) << "speed " << speed;
    }
  }
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every row the analysis streams, as bits.
class Recorder : public RowWriter {
 public:
  void start(const HuntResult&) override {}
  void row(double speed, double, const std::vector<ModeState>& modes) override {
    bits.push_back(speed);
    for (const auto& m : modes) {
      bits.push_back(m.count);
      for (int k = 0; k < m.count; ++k) {
        const auto& root = m.roots[static_cast<std::size_t>(k)];
        bits.push_back(root.lambda.real());
        bits.push_back(root.lambda.imag());
        for (const auto& z : root.shape) {
          bits.push_back(z.real());
          bits.push_back(z.imag());
        }
      }
    }
  }
  void finish(const HuntResult&) override {}
  std::vector<double> bits;
};

TEST(Sweep, SerialAndParallelResultsAreBitIdentical) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const SpeedGrid grid = speed_grid_ft_s(speed_grid(100, 1200, 4));  // three chunks
  std::vector<Recorder> rec(3);
  std::vector<HuntResult> r;
  for (int k = 0; k < 3; ++k) {
    AnalysisOptions o;
    o.threads = std::array{1, 2, 5}[static_cast<std::size_t>(k)];
    r.push_back(analyze(model, grid, o, {&rec[static_cast<std::size_t>(k)]}));
  }
  for (int k = 1; k < 3; ++k) {
    const auto& a = rec[0].bits;
    const auto& b = rec[static_cast<std::size_t>(k)].bits;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), same_bits));
    EXPECT_EQ(r[0].names.labels, r[static_cast<std::size_t>(k)].names.labels);
    ASSERT_EQ(r[0].crossings.size(), r[static_cast<std::size_t>(k)].crossings.size());
    for (std::size_t i = 0; i < r[0].crossings.size(); ++i) {
      EXPECT_TRUE(
          same_bits(r[0].crossings[i].speed, r[static_cast<std::size_t>(k)].crossings[i].speed));
      EXPECT_EQ(r[0].crossings[i].mode, r[static_cast<std::size_t>(k)].crossings[i].mode);
    }
  }
}

TEST(Sweep, ChunksReachTheConsumerInOrderOfSpeed) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = speed_grid(300, 800, 1);  // 501 speeds: 6 chunks, the last short
  std::size_t next = 0;
  run_sweep(
      model, speeds,
      [&](SweepChunk& c) {
        EXPECT_EQ(c.first, next);
        EXPECT_LE(c.speeds.size(), sweep_chunk);
        for (std::size_t k = 0; k < c.speeds.size(); ++k) {
          EXPECT_EQ(c.speeds[k].speed, speeds[c.first + k]);
        }
        next += c.speeds.size();
      },
      SweepOptions{2, SweepSolver::continuation, {}, nullptr});
  EXPECT_EQ(next, speeds.size());
}

TEST(Sweep, AConsumerThatFailsStopsTheSweep) {
  const VehicleModel model(tvs14_vehicle(), -1);
  int chunks = 0;
  EXPECT_THROW(run_sweep(
                   model, speed_grid(300, 1300, 1),
                   [&](SweepChunk&) {
                     if (++chunks == 2) throw std::runtime_error("disk full");
                   },
                   SweepOptions{2, SweepSolver::continuation, {}, nullptr}),
               std::runtime_error);
  EXPECT_EQ(chunks, 2);
}

// Half as many modes as roots at every speed, on grids of every kind: the overdamped modes'
// real roots are folded into their mode, never counted as modes of their own.
TEST(Tracking, TheTvsCarHasFourteenModesOnEveryGrid) {
  const VehicleModel model(tvs14_vehicle(), -1);
  for (const auto& [from, to, step] :
       {std::tuple{50.0, 400.0, 0.5}, std::tuple{100.0, 1500.0, 10.0},
        std::tuple{60.0, 1400.0, 3.7}, std::tuple{600.0, 800.0, 5.0}}) {
    const auto sweep = run_sweep(model, speed_grid(from, to, step), 2);
    const auto states = track_modes(sweep);
    for (std::size_t k = 0; k < states.size(); ++k) {
      ASSERT_EQ(states[k].size(), 14u)
          << "grid " << from << ":" << to << ":" << step << " at " << sweep[k].speed;
      int roots = 0;
      for (const auto& s : states[k]) roots += s.oscillatory() ? 2 : s.count;
      EXPECT_EQ(roots, 28);
    }
  }
}

// The labels come from the shapes at the critical speed: the same on every grid that finds
// it, whatever the first speed (which decides the mode numbers).
TEST(Labels, TheSameOnEveryGrid) {
  const VehicleModel model(tvs14_vehicle(), -1);
  std::vector<std::string> first;
  for (const auto& [from, to, step] :
       {std::tuple{100.0, 1500.0, 10.0}, std::tuple{40.0, 3000.0, 7.0},
        std::tuple{600.0, 800.0, 5.0}}) {
    const HuntResult r = analyze(model, speed_grid(from, to, step), 2);
    auto labels = r.names.labels;
    std::sort(labels.begin(), labels.end());
    EXPECT_EQ(std::adjacent_find(labels.begin(), labels.end()), labels.end())
        << "two modes share a label";
    if (first.empty()) {
      first = labels;
    } else {
      EXPECT_EQ(labels, first) << "grid " << from << ":" << to << ":" << step;
    }
    EXPECT_EQ(r.label(r.critical->mode), "truck frame lateral, rear truck 20 deg ahead");
  }
  // What a dynamicist looks for is there: the body's two modes and the hunting mode's twin.
  EXPECT_NE(std::find(first.begin(), first.end(), "body lateral"), first.end());
  EXPECT_NE(std::find(first.begin(), first.end(), "body yaw"), first.end());
  EXPECT_NE(std::find(first.begin(), first.end(), "truck frame lateral, rear truck 25 deg behind"),
            first.end());
}

TEST(CriticalSpeed, ZeroConicityHasNoneAndANeutralLateralMotion) {
  Vehicle v = tvs14_vehicle();
  v.cone_angle = 0;
  const HuntResult r = analyze(VehicleModel(v, -1), speed_grid(100, 1500, 10), 2);
  EXPECT_TRUE(r.crossings.empty());  // the zero root's noise is no crossing
  EXPECT_FALSE(r.critical.has_value());
  ASSERT_EQ(r.neutral_modes.size(), 1u);
  EXPECT_EQ(r.label(r.neutral_modes[0]), "whole car lateral");
  const std::string text = hunt_summary(r);
  EXPECT_NE(text.find("the lateral motion is neutrally stable"), std::string::npos) << text;
  EXPECT_NE(text.find("critical speed: none in the range"), std::string::npos);
}

TEST(CriticalSpeed, UnstableAtTheFirstSpeedIsUnstableFromBelowTheRange) {
  const HuntResult r = analyze(VehicleModel(tvs14_vehicle(), -1), speed_grid(800, 1500, 10), 2);
  ASSERT_TRUE(r.critical.has_value());
  EXPECT_TRUE(r.critical->below_range);
  EXPECT_EQ(r.critical->speed, 800);
  EXPECT_GT(r.critical->lambda.real(), 0);
  EXPECT_EQ(r.reference_kind, ReferenceKind::first_speed);
  const std::string text = hunt_summary(r);
  EXPECT_NE(text.find("critical speed: unstable from below the range (800.00 ft/s"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("none in the range"), std::string::npos);
}

}  // namespace

namespace {

TEST(Sweep, Table9FromTheExactFormulasAt450) {
  // Table 9 was computed from the rounded Tables 2-7 (1.33E4 for 2f/V = 13333.3...): the
  // builder's exact values move its roots slightly, by well under 1 %.
  const double table9[][2] = {{-52.57933, 68.70713}, {-52.57744, 68.67808}, {-25.4945, 78.81063},
                              {-25.45806, 78.79966}, {-5.443178, 22.3771},  {-5.507921, 22.27486},
                              {-1.331225, 5.964313}, {-0.8636231, 4.418601}};
  const VehicleModel model(tvs14_vehicle(), 6);
  const auto modes = model.solve(450.0);
  ASSERT_EQ(modes.size(), 8u);  // 16 roots, one per conjugate pair
  double worst = 0;
  for (const auto& t : table9) {
    const std::complex<double> l(t[0], t[1]);
    double best = 1e300;
    for (const auto& m : modes) best = std::min(best, std::abs(m.lambda - l) / std::abs(l));
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 5e-3);
  EXPECT_GT(worst, 1e-7);  // not the rounded deck: the exact formulas do differ
  std::printf("Table 9 vs exact formulas: largest relative difference %.2e\n", worst);
}

}  // namespace
