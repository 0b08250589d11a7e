// The builder against the report's Tables 2-7 (tvs14.json), element by element.
#include "hunt/vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "diag/diagnostic.hpp"
#include "hunt/vehicle_file.hpp"

namespace {

using dynalist::deck::Matrix;
using namespace dynalist::hunt;
using dynalist::deck::Component;
using dynalist::deck::Segment2;
using dynalist::deck::Segment3;

nlohmann::json reference() {
  // A verbatim copy of the project's transcription of the report (shared/reference).
  std::ifstream in(std::string(DYNALIST_SOURCE_DIR) + "/tests/data/reference/tvs14.json");
  return nlohmann::json::parse(in);
}

// The table values the report prints rounded to three significant digits: the builder's
// exact value must round to them. Keyed "table:row:col" (1-based).
bool printed_rounded(double built, double printed) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", built);
  return std::stod(buf) == printed;
}

// Compare a row-major table to a column-major matrix. `rounded` lists the (row, col)
// entries that the report printed rounded; every other entry must be exactly equal.
void expect_table(const Matrix& m, const nlohmann::json& rows, const char* what,
                  std::vector<std::pair<int, int>> rounded = {}) {
  ASSERT_EQ(static_cast<int>(rows.size()), m.rows) << what;
  for (int i = 0; i < m.rows; ++i) {
    ASSERT_EQ(static_cast<int>(rows[i].size()), m.cols) << what;
    for (int j = 0; j < m.cols; ++j) {
      const double table = rows[i][j].get<double>();
      bool is_rounded = false;
      for (auto [r, c] : rounded) is_rounded |= (r == i + 1 && c == j + 1);
      if (is_rounded) {
        EXPECT_TRUE(printed_rounded(m(i, j), table))
            << what << "(" << i + 1 << "," << j + 1 << ") built " << m(i, j) << " printed "
            << table;
        EXPECT_NE(m(i, j), table) << what << ": expected the exact, unrounded formula";
      } else {
        EXPECT_EQ(m(i, j), table) << what << "(" << i + 1 << "," << j + 1 << ")";
      }
    }
  }
}

TEST(Builder, TruckMatchesTables2To5At450) {
  auto ref = reference()["truck_component"];
  Component truck = build_truck(tvs14_vehicle(), 450.0);
  EXPECT_EQ(truck.comnam, ref["comnam"].get<double>());
  EXPECT_EQ(truck.nj, ref["nj"].get<int>());
  EXPECT_EQ(truck.ncon, ref["ncon"].get<int>());
  EXPECT_EQ(truck.nrigs, ref["nrigs"].get<int>());
  EXPECT_EQ(truck.nfree, ref["nfree"].get<int>());
  EXPECT_EQ(truck.ncorcn, ref["free_coordinates"].get<std::vector<int>>());
  expect_table(truck.amass, ref["table2_mass"], "AMASS");
  expect_table(truck.damp, ref["table3_damping"], "DAMP", {{1, 1}, {2, 2}, {5, 5}, {6, 6}});
  expect_table(truck.stiff, ref["table4_stiffness"], "STIFF", {{2, 1}, {6, 5}});
  expect_table(truck.phi, ref["table5_phi"], "PHI");
}

TEST(Builder, CreepTermsAreTheExactFormulas) {
  Component truck = build_truck(tvs14_vehicle(), 450.0);
  // 2f/V, 2 f a^2 / V, 2 f a lambda / r0, -2f with f = 3e6, a = 2.5, lambda = 0.025, r0 = 1.33
  EXPECT_DOUBLE_EQ(truck.damp(0, 0), 2 * 3e6 / 450);
  EXPECT_NEAR(truck.damp(0, 0), 13333.3, 0.05);
  EXPECT_NEAR(truck.damp(1, 1), 83333.3, 0.05);
  EXPECT_NEAR(truck.stiff(1, 0), 281954.9, 0.05);
  EXPECT_EQ(truck.stiff(0, 1), -6e6);
  EXPECT_EQ(truck.stiff(0, 3), -2e6);
  EXPECT_EQ(truck.stiff(3, 3), 8.1e7);
  // Only the creep damping depends on the speed.
  Component slow = build_truck(tvs14_vehicle(), 225.0);
  EXPECT_DOUBLE_EQ(slow.damp(0, 0), 2 * truck.damp(0, 0));
  EXPECT_DOUBLE_EQ(slow.damp(5, 5), 2 * truck.damp(5, 5));
  EXPECT_EQ(slow.stiff, truck.stiff);
  EXPECT_EQ(slow.damp(2, 2), truck.damp(2, 2));
}

TEST(Builder, SuspensionDampersEnterLikeTheSprings) {
  // Table 1 has C1 = C2 = C4 = 0; with non-zero dampers DAMP must have STIFF's pattern.
  Vehicle v = tvs14_vehicle();
  v.primary_lateral_damping = 10;
  v.primary_yaw_damping = 20;
  v.secondary_yaw_damping = 30;
  Component t = build_truck(v, 450.0);
  EXPECT_DOUBLE_EQ(t.damp(0, 0), 2 * 3e6 / 450 + 10);
  EXPECT_EQ(t.damp(0, 3), -10 * 4.0);
  EXPECT_EQ(t.damp(4, 3), 10 * 4.0);
  EXPECT_EQ(t.damp(3, 3), 2 * 20 + 2 * 10 * 16.0 + 30);
  EXPECT_EQ(t.damp(3, 7), -30);
  EXPECT_EQ(t.damp(1, 3), -20);
}

TEST(Builder, BodyMatchesTable6) {
  auto ref = reference()["body_component"];
  Component body = build_body(tvs14_vehicle());
  EXPECT_EQ(body.comnam, ref["comnam"].get<double>());
  EXPECT_EQ(body.nj, 2);
  EXPECT_EQ(body.ncon, 0);
  EXPECT_EQ(body.nrigs, 2);
  EXPECT_EQ(body.nfree, 0);
  EXPECT_TRUE(body.ncorcn.empty());
  expect_table(body.amass, ref["table6_mass"], "AMASS");
  expect_table(body.damp, ref["damping"], "DAMP");
  expect_table(body.stiff, ref["stiffness"], "STIFF");
  expect_table(body.phi, ref["phi"], "PHI");
}

TEST(Builder, SynthesisMatchesTable7) {
  auto ref = reference()["table7"];
  Segment3 s = build_synthesis(tvs14_vehicle());
  EXPECT_EQ(s.prenam, ref["prenam"].get<std::vector<double>>());
  EXPECT_EQ(s.nrowg, ref["nrowg"].get<int>());
  EXPECT_EQ(s.ncomp, 3);
  expect_table(s.g, ref["G"], "G");
  EXPECT_EQ(s.iarang, ref["iarang"].get<std::vector<int>>());
}

TEST(Builder, EditKeepsTheLowestModes) {
  auto ref = reference()["segment2_for_table9"];
  Segment2 six = build_edit(6);
  EXPECT_EQ(six.nmode2, ref["nmode2"].get<std::vector<int>>());
  EXPECT_EQ(six.modes.at(0), ref["modes_component_1"].get<std::vector<int>>());
  EXPECT_TRUE(six.modes.at(1).empty());
  Segment2 all = build_edit(-1);
  EXPECT_EQ(all.nmode2, (std::vector<int>{12, 0}));
  EXPECT_EQ(all.modes.at(0).back(), 12);
  EXPECT_THROW(build_edit(13), std::invalid_argument);
}

TEST(Builder, RunHasTheFiveStepsOfTheReport) {
  dynalist::deck::Run run = build_run(tvs14_vehicle(), 450.0, 6, "tvs14-vehicle.json");
  ASSERT_EQ(run.steps.size(), 5u);
  EXPECT_EQ(run.steps[0].ntype(), 1);
  EXPECT_EQ(std::get<dynalist::deck::Segment1>(run.steps[0].body).newtap, 0);
  EXPECT_EQ(run.steps[1].ntype(), 1);
  EXPECT_EQ(std::get<dynalist::deck::Segment1>(run.steps[1].body).newtap, 1);
  EXPECT_EQ(run.steps[2].ntype(), 2);
  EXPECT_EQ(run.steps[3].ntype(), 3);
  EXPECT_EQ(run.steps[4].ntype(), 4);
  EXPECT_EQ(run.title, "TVS 14 DOF CAR AT V = 450.00 FT/S");
  EXPECT_LE(run.title.size(), 79u);
  EXPECT_THROW(build_run(tvs14_vehicle(), 0.0, 6, "x"), std::invalid_argument);
}

// ---- the vehicle file ----------------------------------------------------------------

TEST(VehicleFile, LegacyFileIsTable1) {
  dynalist::diag::Sink sink;
  Vehicle v =
      read_vehicle_file(std::string(DYNALIST_SOURCE_DIR) + "/legacy/tvs14-vehicle.json", sink);
  Vehicle t = tvs14_vehicle();
  EXPECT_EQ(v.name, "TVS 14 DOF car");
  // Same builder output means every parameter was read into the right field.
  EXPECT_EQ(build_truck(v, 450).stiff, build_truck(t, 450).stiff);
  EXPECT_EQ(build_truck(v, 450).damp, build_truck(t, 450).damp);
  EXPECT_EQ(build_truck(v, 450).amass, build_truck(t, 450).amass);
  EXPECT_EQ(build_body(v).amass, build_body(t).amass);
  EXPECT_EQ(build_synthesis(v).g, build_synthesis(t).g);
  // ... and against Table 1 directly.
  auto t1 = reference()["table1"];
  EXPECT_EQ(v.creep_coefficient, t1["creep_coefficient"].get<double>());
  EXPECT_EQ(v.half_truck_center_distance, t1["half_distance_between_truck_centers"].get<double>());
  EXPECT_EQ(v.body_yaw_inertia, t1["body_yaw_inertia"].get<double>());
  EXPECT_EQ(v.secondary_lateral_damping, t1["secondary_lateral_damping_C3"].get<double>());
  EXPECT_EQ(v.cone_angle, t1["mean_wheel_cone_angle"].get<double>());
  EXPECT_EQ(v.wheel_radius, t1["wheel_radius"].get<double>());
  EXPECT_FALSE(sink.has_errors());
}

std::string first_error(const std::string& text) {
  dynalist::diag::Sink sink;
  try {
    parse_vehicle(text, "car.json", sink);
  } catch (const dynalist::diag::InputError&) {
    return dynalist::diag::format(sink.all().at(0));
  }
  return "no error";
}

std::string legacy_text() {
  std::ifstream in(std::string(DYNALIST_SOURCE_DIR) + "/legacy/tvs14-vehicle.json");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VehicleFile, ErrorsNameTheJsonPath) {
  auto doc = nlohmann::json::parse(legacy_text());
  auto with = [&](auto edit) {
    auto d = doc;
    edit(d);
    return first_error(d.dump());
  };
  EXPECT_EQ(with([](auto& d) { d["parameters"].erase("truck_mass"); }),
            "car.json:/parameters/truck_mass: error: missing parameter \"truck_mass\" (unit "
            "slug)\n");
  EXPECT_EQ(with([](auto& d) { d["parameters"]["wheel_radius"]["value"] = -1; }),
            "car.json:/parameters/wheel_radius/value: error: must be positive\n");
  EXPECT_EQ(with([](auto& d) { d["parameters"]["wheel_radius"]["value"] = "big"; }),
            "car.json:/parameters/wheel_radius/value: error: missing or not a number\n");
  EXPECT_EQ(with([](auto& d) { d["parameters"]["truck_mass"]["unit"] = "kg"; }),
            "car.json:/parameters/truck_mass/unit: error: unit \"kg\" is not supported: give "
            "truck_mass in slug\n");
  EXPECT_EQ(with([](auto& d) { d["parameters"]["truck_mas"] = d["parameters"]["truck_mass"]; }),
            "car.json:/parameters/truck_mas: error: unknown parameter \"truck_mas\"\n");
  EXPECT_EQ(with([](auto& d) { d["format"] = "other"; }),
            "car.json:/format: error: expected \"format\": \"dynalist-vehicle\"\n");
  EXPECT_NE(first_error("{\"format\": ").find("car.json: error: not valid JSON"),
            std::string::npos);
  EXPECT_EQ(first_error(legacy_text()), "no error");
}

// A number beyond double is the file's fault (status 2), not an internal error (the fuzzer
// found it in the JSON model reader; the vehicle reader had the same gap).
TEST(VehicleFile, NumberBeyondDoubleIsAnInputError) {
  dynalist::diag::Sink sink;
  EXPECT_THROW(parse_vehicle("{\"name\": \"x\", \"wheelset_mass\": 1E999}", "car.json", sink),
               dynalist::diag::InputError);
  ASSERT_EQ(sink.all().size(), 1u);
  EXPECT_EQ(sink.all()[0].where.file, "car.json");
}

TEST(VehicleFile, MissingFileIsAnInputError) {
  dynalist::diag::Sink sink;
  EXPECT_THROW(read_vehicle_file("/nonexistent/car.json", sink), dynalist::diag::InputError);
  ASSERT_EQ(sink.all().size(), 1u);
  EXPECT_EQ(sink.all()[0].where.file, "/nonexistent/car.json");
}

}  // namespace
