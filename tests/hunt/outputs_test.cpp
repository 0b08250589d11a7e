// The outputs: JSON and CSV layout, the gnuplot script and data, and run_hunt end to end
// (exit statuses, files, diagnostics naming the file and JSON path).
#include "hunt/outputs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hunt/hunt.hpp"
#include "hunt/plot.hpp"

namespace {

using namespace dynalist::hunt;
namespace fs = std::filesystem;

// A small hand-made result: one oscillatory mode crossing zero, one real root.
HuntResult tiny() {
  HuntResult r;
  r.vehicle_name = "test car";
  r.truck_modes_kept = 12;
  r.speeds = {100, 200, 300};
  Track osc, real;
  for (int k = 0; k < 3; ++k) {
    osc.points.push_back({k, {{-0.2 + 0.2 * k, 6.0}, {{1, 0}}, 0}});
    real.points.push_back({k, {{-5.0 - k, 0.0}, {{1, 0}}, 8}});
  }
  r.tracks = {osc, real};
  r.labels = {"front truck, front wheelset, lateral", "body, lateral"};
  Crossing c;
  c.speed = 200;
  c.lambda = {0, 6};
  c.frequency_hz = 6 / (2 * 3.141592653589793);
  c.track = 0;
  r.crossings = {c};
  return r;
}

TEST(Outputs, JsonHasTheDocumentedFields) {
  auto j = nlohmann::json::parse(hunt_to_json(tiny()));
  EXPECT_EQ(j["speeds"], nlohmann::json({100.0, 200.0, 300.0}));
  ASSERT_EQ(j["modes"].size(), 2u);
  const auto& p = j["modes"][0]["points"][0];
  EXPECT_EQ(j["modes"][0]["label"], "front truck, front wheelset, lateral");
  EXPECT_EQ(p["speed"], 100.0);
  EXPECT_DOUBLE_EQ(p["real"].get<double>(), -0.2);
  EXPECT_DOUBLE_EQ(p["imag"].get<double>(), 6.0);
  EXPECT_NEAR(p["frequency_hz"].get<double>(), 0.954929658551372, 1e-15);
  EXPECT_DOUBLE_EQ(p["damping_ratio_report"].get<double>(), -0.2 / 6.0);
  EXPECT_GT(p["damping_ratio"].get<double>(), 0);  // modern convention: positive = stable
  EXPECT_TRUE(j["modes"][1]["points"][0]["damping_ratio_report"].is_null());
  ASSERT_EQ(j["critical_speeds"].size(), 1u);
  EXPECT_EQ(j["critical_speeds"][0]["speed"], 200.0);
  EXPECT_EQ(j["critical_speeds"][0]["mode"], "front truck, front wheelset, lateral");
  EXPECT_EQ(j["critical_speeds"][0]["direction"], "destabilizing");
  EXPECT_EQ(j["critical_speed"]["speed"], 200.0);
}

TEST(Outputs, CsvOneRowPerSpeedAndMode) {
  const std::string csv = hunt_to_csv(tiny());
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "speed,mode,label,real,imag,frequency_hz,damping_ratio_report,damping_ratio");
  std::getline(in, line);
  EXPECT_EQ(line.rfind("100,1,\"front truck, front wheelset, lateral\",-0.2,6,", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line, "100,2,\"body, lateral\",-5,0,0,,1");  // a real root has no sigma/|omega|
  int rows = 2;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 6);
}

TEST(Plot, ScriptAndDataForFigure8) {
  const PlotFiles p = make_plot(tiny(), "/tmp/out/hunt.png");
  EXPECT_EQ(p.script_path, "/tmp/out/hunt.gp");
  EXPECT_EQ(p.data_path, "/tmp/out/hunt.dat");
  EXPECT_NE(p.script.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(p.script.find("set output \"hunt.png\""), std::string::npos);
  EXPECT_NE(p.script.find("\"hunt.dat\" index 0 using 1:2"), std::string::npos);  // damping
  EXPECT_NE(p.script.find("\"hunt.dat\" index 0 using 1:3"), std::string::npos);  // frequency
  EXPECT_EQ(p.script.find("index 1 using"), std::string::npos);  // the real root is not drawn
  EXPECT_NE(p.script.find("speed (ft/s)"), std::string::npos);
  EXPECT_NE(p.script.find("speed (mph)"), std::string::npos);
  EXPECT_NE(p.script.find("critical speed 200.0 ft/s (136.4 mph)\\nfront truck"),
            std::string::npos);
  EXPECT_NE(p.script.find("first 0 to graph 1, first 0 nohead"), std::string::npos);  // zero
  EXPECT_NE(p.data.find("# mode 1: front truck, front wheelset, lateral\n100 -0.0333"),
            std::string::npos);
  EXPECT_NE(p.data.find("100 NaN NaN"), std::string::npos);
  EXPECT_NE(make_plot(tiny(), "x.svg").script.find("set terminal svg"), std::string::npos);
  EXPECT_THROW(make_plot(tiny(), "x.pdf"), std::invalid_argument);
}

std::string vehicle() {
  return std::string(DYNALIST_SOURCE_DIR) + "/legacy/tvs14-vehicle.json";
}

fs::path scratch(const char* name) {
  fs::path d = fs::temp_directory_path() / ("dynalist-hunt-" + std::string(name));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RunHunt, WritesEveryOutputAndTheSummary) {
  const fs::path d = scratch("run");
  HuntOptions o;
  o.vehicle_path = vehicle();
  o.from = 600;
  o.to = 800;
  o.step = 50;
  o.json_out = (d / "h.json").string();
  o.csv_out = (d / "h.csv").string();
  o.plot_out = (d / "h.png").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("critical speed: 707.27 ft/s"), std::string::npos) << out.str();
  auto j = nlohmann::json::parse(std::ifstream(d / "h.json"));
  EXPECT_EQ(j["speeds"].size(), 5u);
  EXPECT_NEAR(j["critical_speed"]["speed"].get<double>(), 707.27, 0.01);
  EXPECT_TRUE(fs::exists(d / "h.csv"));
  EXPECT_TRUE(fs::exists(d / "h.gp"));
  EXPECT_TRUE(fs::exists(d / "h.dat"));
  EXPECT_GT(fs::file_size(d / "h.png"), 10000u);  // gnuplot is installed with the project
  EXPECT_EQ(err.str(), "");                       // not a terminal: no progress bar
}

TEST(RunHunt, InputErrorsReturn2AndNameThePlace) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "car.json") << R"({"format": "dynalist-vehicle", "version": 1,
    "parameters": {"wheelset_mass": {"value": 60, "unit": "kg"}}})";
  HuntOptions o;
  o.vehicle_path = (d / "car.json").string();
  o.from = 100;
  o.to = 200;
  o.step = 10;
  std::ostringstream out, err;
  EXPECT_EQ(run_hunt(o, out, err), 2);
  EXPECT_NE(err.str().find("car.json:/parameters/wheelset_mass/unit: error:"), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("car.json:/parameters/truck_mass: error: missing parameter"),
            std::string::npos);

  HuntOptions bad_speeds;
  bad_speeds.vehicle_path = vehicle();
  bad_speeds.from = 0;
  bad_speeds.to = 100;
  bad_speeds.step = -1;
  std::ostringstream e2;
  EXPECT_EQ(run_hunt(bad_speeds, out, e2), 2);
  EXPECT_NE(e2.str().find("FROM must be a positive speed"), std::string::npos) << e2.str();
  EXPECT_NE(e2.str().find("STEP must be > 0"), std::string::npos);

  HuntOptions bad_keep = bad_speeds;
  bad_keep.from = 100;
  bad_keep.step = 10;
  bad_keep.keep = 13;
  std::ostringstream e3;
  EXPECT_EQ(run_hunt(bad_keep, out, e3), 2);
  EXPECT_NE(e3.str().find("--keep"), std::string::npos);
}

TEST(DeckFromVehicle, WritesADeckTheReaderAccepts) {
  const fs::path d = scratch("deck");
  DeckFromVehicleOptions o;
  o.vehicle_path = vehicle();
  o.speed = 450;
  o.out = (d / "car.deck").string();
  std::ostringstream err;
  ASSERT_EQ(run_deck_from_vehicle(o, err), 0) << err.str();
  std::ifstream in(o.out);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find(" TVS 14 DOF CAR AT V = 450.00 FT/S"), std::string::npos);
  EXPECT_NE(text.find("$SYN"), std::string::npos);
  EXPECT_NE(text.find("NMODE2(1)=6,0,"), std::string::npos) << text;
  o.speed = -3;
  EXPECT_EQ(run_deck_from_vehicle(o, err), 2);
}

}  // namespace
