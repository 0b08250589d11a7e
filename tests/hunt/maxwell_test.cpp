// Maxwell dampers (a damper with its bushing's series stiffness, vehicle.hpp): massless nodes in
// the truck. The sweep's roots at every speed against the directly coupled system solved in a
// form of its own (tests/support/direct.hpp), the vehicle file's optional fields, and the limit
// of a stiff bushing.
#include <gtest/gtest.h>

#include <algorithm>

#include "direct.hpp"
#include "hunt/analysis.hpp"
#include "hunt/labels.hpp"
#include "hunt/sweep.hpp"
#include "hunt/vehicle.hpp"
#include "hunt/vehicle_file.hpp"
#include "numeric/segments.hpp"
#include "root_match.hpp"

namespace dynalist::hunt {
namespace {

using numeric::cdouble;

Vehicle with_bushings() {
  Vehicle v = tvs14_vehicle();
  v.secondary_lateral_series_stiffness = 2e5;  // the lateral damper's bushing
  v.secondary_yaw_damping = 3e5;               // a yaw damper, with its bushing
  v.secondary_yaw_series_stiffness = 4e7;
  v.primary_yaw_damping = 2e4;  // primary yaw dampers, one node per wheelset
  v.primary_yaw_series_stiffness = 1e7;
  return v;
}

std::vector<cdouble> direct_roots(const Vehicle& v, double speed) {
  const std::vector<numeric::ComponentData> file = {
      numeric::compute_component_modes(build_truck(v, speed)).value(),
      numeric::compute_component_modes(build_body(v)).value()};
  return reference::direct_coupled_roots(file, build_synthesis(v));
}

TEST(Maxwell, EachDamperWithABushingAddsAMasslessNode) {
  const Vehicle v = with_bushings();
  EXPECT_EQ(truck_node_names(v).size(), 4u);  // two primary yaw, secondary lateral and yaw
  EXPECT_EQ(truck_modes(v), 16);
  const deck::Component t = build_truck(v, 450.0);
  EXPECT_EQ(t.nj, 12);
  EXPECT_EQ(t.nfree, 10);
  for (int node = 8; node < 12; ++node)
    for (int j = 0; j < 12; ++j) EXPECT_EQ(t.amass(node, j), 0.0);
  EXPECT_EQ(build_synthesis(v).g.cols, 2 * 12 + 2);
  // A series stiffness on a damper of zero (the 1974 car's primary lateral) adds nothing.
  Vehicle rigid = tvs14_vehicle();
  rigid.primary_lateral_series_stiffness = 1e6;
  EXPECT_TRUE(truck_node_names(rigid).empty());
}

TEST(Maxwell, TheSweepEqualsTheDirectlyCoupledSystemAtEverySpeed) {
  const Vehicle v = with_bushings();
  const VehicleModel model(v, -1);  // every truck mode: the synthesis is exact
  for (double speed : {60.0, 250.0, 450.0, 707.0, 950.0, 1400.0}) {
    SCOPED_TRACE("V = " + std::to_string(speed));
    const numeric::SynthesisResult r = model.synthesize(speed);
    std::vector<cdouble> roots;
    for (const auto& root : r.roots) roots.push_back(root.lambda);
    const auto direct = direct_roots(v, speed);
    ASSERT_EQ(roots.size(), direct.size());
    EXPECT_EQ(roots.size(), 2u * 2 + 2 * 16u);  // 2 * (independent non-free) + all modes
    EXPECT_LT(reference::worst_match(roots, direct, 1.0), 1e-8);
    EXPECT_LT(reference::worst_match(direct, roots, 1.0), 1e-8);
    // And as the sweep reads them: one member of each pair, real roots.
    const auto modes = model.solve(speed);
    for (const auto& m : modes) {
      double best = 1e300;
      for (cdouble d : direct) best = std::min(best, std::abs(m.lambda - d));
      EXPECT_LT(best, 1e-8 * std::max(std::abs(m.lambda), 1.0)) << m.lambda;
    }
  }
}

TEST(Maxwell, AStiffBushingApproachesTheRigidDamper) {
  Vehicle v = tvs14_vehicle();
  const auto rigid = direct_roots(v, 500.0);
  double previous = 1e300;
  for (double k : {1e6, 1e7, 1e8, 1e9}) {
    v.secondary_lateral_series_stiffness = k;
    const VehicleModel model(v, -1);
    std::vector<cdouble> roots;
    for (const auto& root : model.synthesize(500.0).roots) roots.push_back(root.lambda);
    // The node's own root, about -k / C3, leaves to -infinity; the others approach the 1974 car.
    std::sort(roots.begin(), roots.end(),
              [](cdouble a, cdouble b) { return std::abs(a) < std::abs(b); });
    ASSERT_EQ(roots.size(), rigid.size() + 2);
    const double gap = reference::worst_match(rigid, roots, 1.0);
    EXPECT_LT(gap, previous) << k;
    previous = gap;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(Maxwell, TheVehicleFileReadsTheOptionalSeriesStiffnesses) {
  const std::string text = R"({"format": "dynalist-vehicle", "version": 1, "parameters": {
    "wheelset_mass": {"value": 60, "unit": "slug"},
    "wheelset_yaw_inertia": {"value": 290, "unit": "slug*ft^2"},
    "truck_mass": {"value": 250, "unit": "slug"},
    "truck_yaw_inertia": {"value": 2800, "unit": "slug*ft^2"},
    "body_mass": {"value": 1700, "unit": "slug"},
    "body_yaw_inertia": {"value": 1.85e6, "unit": "slug*ft^2"},
    "primary_lateral_damping": {"value": 0, "unit": "lb*s/ft"},
    "primary_lateral_stiffness": {"value": 5e5, "unit": "lb/ft"},
    "primary_yaw_damping": {"value": 0, "unit": "ft*lb*s/rad"},
    "primary_yaw_stiffness": {"value": 3e7, "unit": "ft*lb/rad"},
    "secondary_lateral_damping": {"value": 1550, "unit": "lb*s/ft"},
    "secondary_lateral_stiffness": {"value": 17500, "unit": "lb/ft"},
    "secondary_yaw_damping": {"value": 0, "unit": "ft*lb*s/rad"},
    "secondary_yaw_stiffness": {"value": 5e6, "unit": "ft*lb/rad"},
    "half_truck_center_distance": {"value": 41.5, "unit": "ft"},
    "half_track_gauge": {"value": 2.5, "unit": "ft"},
    "truck_wheelbase": {"value": 8, "unit": "ft"},
    "cone_angle": {"value": 0.025, "unit": "rad"},
    "wheel_radius": {"value": 1.33, "unit": "ft"},
    "creep_coefficient": {"value": 3e6, "unit": "lb"},
    "secondary_lateral_series_stiffness": {"value": 2e5, "unit": "lb/ft"}}})";
  diag::Sink sink;
  const Vehicle v = parse_vehicle(text, "v.json", sink);
  EXPECT_EQ(v.secondary_lateral_series_stiffness, 2e5);
  EXPECT_EQ(v.secondary_yaw_series_stiffness, 0.0);  // absent: the rigid 1974 connection
  EXPECT_EQ(truck_node_names(v), std::vector<std::string>{"secondary lateral damper node"});
  diag::Sink bad;
  std::string negative = text;
  negative.replace(negative.find("2e5, \"unit\": \"lb/ft\"}}}"), 3, "-2e5");
  EXPECT_THROW(parse_vehicle(negative, "v.json", bad), diag::InputError);
  ASSERT_FALSE(bad.all().empty());
  EXPECT_EQ(bad.all()[0].where.json_path, "/parameters/secondary_lateral_series_stiffness/value");
}

}  // namespace
}  // namespace dynalist::hunt

namespace dynalist::hunt {
namespace {

// With damper nodes the shapes have two more entries per node: the labels read how the masses
// move (the nodes left out), and a shape's coordinates are named with the nodes in place.
TEST(Maxwell, LabelsReadTheMassesAndNameTheNodes) {
  EXPECT_EQ(coordinate_label(7, 1), "body yaw (front truck)");
  EXPECT_EQ(coordinate_label(8, 1), "front truck, damper node 1");
  EXPECT_EQ(coordinate_label(9, 1), "body lateral");
  EXPECT_EQ(coordinate_label(11, 1), "rear truck, front wheelset lateral");
  EXPECT_EQ(coordinate_label(19, 1), "rear truck, damper node 1");
  EXPECT_EQ(coordinate_label(9), "body yaw");

  Vehicle v = tvs14_vehicle();
  v.secondary_lateral_series_stiffness = 2e5;
  const VehicleModel model(v, -1);
  const HuntResult r = analyze(model, {650, 700, 750}, 1, {}, 1e-3, SweepSolver::qz);
  ASSERT_FALSE(r.names.labels.empty());
  for (const std::string& label : r.names.labels)
    EXPECT_NE(label.rfind("mode (", 0), 0u) << "a label from the shape, not a frequency: " << label;
  ASSERT_TRUE(r.critical.has_value());
  EXPECT_NE(r.label(r.critical->mode).find("truck frame lateral"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::hunt
