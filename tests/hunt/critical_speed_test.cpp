// The TVS car's critical speed from the sweep (component mode synthesis, tracking, Brent)
// against an independent computation in this file: the 14-coordinate directly coupled
// system assembled from Table 1 by hand (no G, no component modes, no QZ), its largest real
// part bisected over speed. And the sweep's results must not depend on the thread count.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>

#include "hunt/hunt.hpp"
#include "hunt/labels.hpp"
#include "hunt/sweep.hpp"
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
  const Crossing* c = critical_speed(r.crossings);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->speed, independent, 0.05);
  // The reported mode is the one that goes unstable: its real part is ~0 there and it is
  // a genuine oscillation.
  EXPECT_NEAR(c->lambda.real(), 0, 1e-4);
  EXPECT_GT(c->frequency_hz, 0.1);
  std::printf("critical speed %.4f ft/s (independent %.4f), %s, %.4f Hz\n", c->speed, independent,
              r.labels[static_cast<std::size_t>(c->track)].c_str(), c->frequency_hz);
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

TEST(Sweep, SerialAndParallelResultsAreBitIdentical) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = speed_grid(100, 1200, 20);
  const HuntResult serial = analyze(model, speeds, 1);
  const HuntResult parallel = analyze(model, speeds, 2);
  const HuntResult many = analyze(model, speeds, 5);
  for (const HuntResult* p : {&parallel, &many}) {
    ASSERT_EQ(serial.tracks.size(), p->tracks.size());
    EXPECT_EQ(serial.labels, p->labels);
    for (std::size_t t = 0; t < serial.tracks.size(); ++t) {
      const auto& a = serial.tracks[t].points;
      const auto& b = p->tracks[t].points;
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].speed_index, b[k].speed_index);
        EXPECT_TRUE(same_bits(a[k].sample.lambda.real(), b[k].sample.lambda.real()));
        EXPECT_TRUE(same_bits(a[k].sample.lambda.imag(), b[k].sample.lambda.imag()));
        ASSERT_EQ(a[k].sample.shape.size(), b[k].sample.shape.size());
        for (std::size_t j = 0; j < a[k].sample.shape.size(); ++j) {
          EXPECT_TRUE(same_bits(a[k].sample.shape[j].real(), b[k].sample.shape[j].real()));
          EXPECT_TRUE(same_bits(a[k].sample.shape[j].imag(), b[k].sample.shape[j].imag()));
        }
      }
    }
    ASSERT_EQ(serial.crossings.size(), p->crossings.size());
    for (std::size_t k = 0; k < serial.crossings.size(); ++k) {
      EXPECT_TRUE(same_bits(serial.crossings[k].speed, p->crossings[k].speed));
      EXPECT_EQ(serial.crossings[k].track, p->crossings[k].track);
    }
  }
}

TEST(Sweep, TracksCoverEverySpeedWhenAllModesAreKept) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const auto speeds = speed_grid(100, 1000, 50);
  const auto sweep = run_sweep(model, speeds, 2);
  std::size_t points = 0;
  for (const auto& s : sweep) points += s.modes.size();
  const auto tracks = track_modes(sweep);
  std::size_t tracked = 0;
  for (const auto& t : tracks) tracked += t.points.size();
  EXPECT_EQ(points, tracked);  // every mode at every speed is on exactly one track
  for (const auto& s : sweep) {
    EXPECT_GE(s.modes.size(), 14u);  // 28 roots: at least 14 pairs or real roots
  }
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
