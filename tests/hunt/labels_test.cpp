// Mode labels from synthetic shapes (coordinates as Table 9 lists them: front truck 1-8,
// body 9-10, rear truck 11-18): one table of shapes and the labels a dynamicist would give.
#include "hunt/labels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace dynalist::hunt;

// A truck's free coordinates (y1, psi1, yT, psiT, y2, psi2) in both trucks, the rear one
// `ratio` times the front one, and the body's lateral at the two truck centres.
std::vector<cdouble> shape(std::array<cdouble, 6> truck, cdouble ratio, cdouble body_front = 0,
                           cdouble body_rear = 0) {
  std::vector<cdouble> x(18, 0);
  for (std::size_t k = 0; k < 6; ++k) {
    x[k] = truck[k];
    x[10 + k] = ratio * truck[k];
  }
  x[6] = body_front;
  x[16] = body_rear;
  x[8] = (body_front + body_rear) / 2.0;
  x[7] = x[9] = x[17] = (body_front - body_rear) / (2.0 * 41.5);
  return x;
}

ModeState state(cdouble lambda, std::vector<cdouble> x) {
  ModeState s;
  s.count = 1;
  s.roots[0] = {lambda, std::move(x), 0};
  return s;
}

cdouble polar_deg(double r, double deg) {
  return std::polar(r, deg * std::numbers::pi / 180);
}

TEST(Labels, OneShapeEach) {
  const std::array<cdouble, 6> frame = {0.8, 0.03, 1.0, 0.04, 0.8, 0.03};
  const std::array<cdouble, 6> wheelsets_in = {1.0, 0.04, 0.3, 0.02, 0.9, 0.04};
  const std::array<cdouble, 6> wheelsets_anti = {1.0, 0.9, 0.0, 0.0, -0.86, 0.8};
  const std::array<cdouble, 6> yaw = {-0.8, 1.0, 0.03, 0.2, 0.9, 0.99};
  const std::array<cdouble, 6> front_wheelset = {1.0, 0.1, 0.2, 0.0, 0.3, 0.0};
  const struct {
    std::vector<cdouble> x;
    const char* label;
  } table[] = {
      {shape(frame, 0.01, 0.02, 0.02), "truck frame lateral, front truck"},
      {shape(frame, 5.0), "truck frame lateral, rear truck"},
      {shape(frame, polar_deg(1.1, 3)), "truck frame lateral, trucks in phase"},
      {shape(frame, polar_deg(0.9, -176)), "truck frame lateral, trucks in antiphase"},
      {shape(frame, polar_deg(1.2, 20)), "truck frame lateral, rear truck 20 deg ahead"},
      {shape(frame, polar_deg(1.2, -25)), "truck frame lateral, rear truck 25 deg behind"},
      {shape(wheelsets_in, 1.0), "wheelsets lateral in phase, trucks in phase"},
      {shape(wheelsets_anti, -1.0), "wheelsets lateral in antiphase, trucks in antiphase"},
      {shape(yaw, 1.0), "wheelsets yaw in phase, trucks in phase"},
      {shape(front_wheelset, 0.0), "front wheelset lateral, front truck"},
      // The body moves most: lateral when it moves alike at both truck centres, else yaw.
      {shape(frame, 0.1, 3.0, 2.8), "body lateral"},
      {shape(frame, 0.1, 3.0, -2.9), "body yaw"},
      // Everything moves alike: the free lateral translation (zero conicity).
      {shape({1, 0, 1, 0, 1, 0}, 1.0, 1.0, 1.0), "whole car lateral"},
  };
  for (const auto& row : table) {
    const ModeNames n = name_modes({state({-1, 30}, row.x)});
    EXPECT_EQ(n.labels.at(0), row.label);
  }
}

TEST(Labels, TwinsShareAFamilyAndOtherFamiliesOfOneNameTheirFrequency) {
  const std::array<cdouble, 6> frame = {0.8, 0.03, 1.0, 0.04, 0.8, 0.03};
  const std::array<cdouble, 6> wheelsets = {1.0, 0.04, 0.3, 0.02, 0.9, 0.04};
  const std::vector<ModeState> modes = {
      state({-0.1, 29.80}, shape(frame, polar_deg(1.17, 20))),
      state({-0.2, 29.72}, shape(frame, polar_deg(1.22, -25))),
      state({-20, 91.0}, shape(wheelsets, polar_deg(1.0, 15))),
      state({-20, 91.1}, shape(wheelsets, polar_deg(1.0, -11))),
      state({-80, 35.0}, shape(wheelsets, polar_deg(1.0, 2))),
      state({-80, 35.01}, shape(wheelsets, polar_deg(1.0, -4))),
  };
  const ModeNames n = name_modes(modes);
  EXPECT_EQ(n.twin, (std::vector<int>{1, 0, 3, 2, 5, 4}));
  EXPECT_EQ(n.family, (std::vector<int>{0, 0, 1, 1, 2, 2}));
  ASSERT_EQ(n.families.size(), 3u);
  EXPECT_EQ(n.families[0], "truck frame lateral");
  EXPECT_EQ(n.families[1], "wheelsets lateral in phase (14.5 Hz)");
  EXPECT_EQ(n.families[2], "wheelsets lateral in phase (5.57 Hz)");
  EXPECT_EQ(n.labels[0], "truck frame lateral, rear truck 20 deg ahead");
  EXPECT_EQ(n.labels[1], "truck frame lateral, rear truck 25 deg behind");
  // Twins both within 10 deg of in phase are told apart by their phases.
  EXPECT_EQ(n.labels[4], "wheelsets lateral in phase (5.57 Hz), rear truck 2 deg ahead");
  EXPECT_EQ(n.labels[5], "wheelsets lateral in phase (5.57 Hz), rear truck 4 deg behind");
}

TEST(Labels, RealRootsAndMissingModes) {
  ModeState overdamped = state({-40, 0}, shape({1.0, 0.1, 0.2, 0, 0.9, 0.1}, 1.0));
  overdamped.count = 2;
  overdamped.roots[1] = {{-700, 0}, overdamped.roots[0].shape, 0};
  const ModeNames n = name_modes({overdamped, ModeState{}});
  EXPECT_EQ(n.labels[0], "wheelsets lateral in phase, trucks in phase");
  EXPECT_EQ(n.labels[1], "mode 2 (no root at the reference speed)");
  EXPECT_EQ(coordinate_label(0), "front truck, front wheelset lateral");
  EXPECT_EQ(coordinate_label(12), "rear truck, truck frame lateral");
  EXPECT_EQ(coordinate_label(8), "body lateral");
  EXPECT_EQ(coordinate_label(9), "body yaw");
}

}  // namespace
