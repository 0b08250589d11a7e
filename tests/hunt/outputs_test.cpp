// The outputs: JSON and CSV as streamed, the gnuplot script and data, the summary, and
// run_hunt / run_deck_from_vehicle end to end (exit statuses, files, diagnostics naming the
// file and JSON path, the option checks), and the deck at the critical speed run by the
// built program.
#include "hunt/outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "../cli/process.hpp"
#include "hunt/hunt.hpp"
#include "hunt/plot.hpp"

namespace {

using namespace dynalist::hunt;
namespace fs = std::filesystem;

std::string vehicle() {
  return std::string(DYNALIST_SOURCE_DIR) + "/legacy/tvs14-vehicle.json";
}

fs::path scratch(const char* name) {
  fs::path d = fs::temp_directory_path() / ("dynalist-hunt-" + std::string(name));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

HuntOptions options(double from, double to, double step) {
  HuntOptions o;
  o.vehicle_path = vehicle();
  o.speeds = {from, to, step, SpeedUnit::ft_per_s};
  return o;
}

TEST(RunHunt, WritesEveryOutputAndTheSummary) {
  const fs::path d = scratch("run");
  HuntOptions o = options(600, 800, 50);
  o.json_out = (d / "h.json").string();
  o.csv_out = (d / "h.csv").string();
  o.plot_out = (d / "h.png").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("critical speed: 707.27 ft/s (482.23 mph)"), std::string::npos)
      << out.str();
  EXPECT_EQ(err.str(), "");                       // not a terminal: no progress
  EXPECT_GT(fs::file_size(d / "h.png"), 10000u);  // gnuplot is installed with the project
  EXPECT_TRUE(fs::exists(d / "h.png.gp"));
  EXPECT_TRUE(fs::exists(d / "h.png.dat"));

  const auto j = nlohmann::json::parse(read(d / "h.json"));
  EXPECT_EQ(j["format"], "dynalist-hunt");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["vehicle"], "TVS 14 DOF car");
  EXPECT_EQ(j["truck_modes_kept"], 12);
  ASSERT_EQ(j["points"].size(), 5u);
  EXPECT_EQ(j["points"][1]["speed"], 650.0);
  EXPECT_DOUBLE_EQ(j["points"][1]["speed_mph"].get<double>(), 650.0 * 15 / 22);
  ASSERT_EQ(j["points"][0]["modes"].size(), 14u);
  for (const auto& p : j["points"]) {
    for (const auto& m : p["modes"]) {
      const double re = m["real"], im = m["imag"];
      const double z = m["damping_ratio"];
      EXPECT_NEAR(z, -re / std::hypot(re, im), 1e-15);
      if (im != 0) {
        EXPECT_DOUBLE_EQ(m["damping_ratio_report"].get<double>(), re / im);
      }
      EXPECT_TRUE(m["time_constant_s"].is_null());  // every mode oscillates at these speeds
    }
  }
  ASSERT_EQ(j["modes"].size(), 14u);
  const auto& crit = j["critical_speed"];
  EXPECT_NEAR(crit["speed"].get<double>(), 707.27, 0.01);
  EXPECT_EQ(crit["below_range"], false);
  EXPECT_EQ(crit["label"], "truck frame lateral, rear truck 20 deg ahead");
  ASSERT_EQ(crit["shape"].size(), 18u);
  EXPECT_EQ(crit["shape"][2]["coordinate"], "front truck, truck frame lateral");
  const auto& mode = j["modes"][crit["mode"].get<int>() - 1];
  EXPECT_EQ(mode["label"], crit["label"]);
  EXPECT_EQ(mode["family"], "truck frame lateral");
  EXPECT_NEAR(mode["frequency_hz_critical"].get<double>(), crit["frequency_hz"].get<double>(),
              1e-9);
  EXPECT_EQ(j["modes"][mode["twin"].get<int>() - 1]["twin"], crit["mode"]);
  EXPECT_EQ(j["label_reference"]["kind"], "critical speed");
  ASSERT_EQ(j["crossings"].size(), 2u);
  EXPECT_EQ(j["crossings"][0]["direction"], "destabilizing");

  std::istringstream csv(read(d / "h.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "speed_ft_s,speed_mph,mode,real,imag,frequency_hz,damping_ratio,damping_ratio_report,"
            "time_constant_s,second_real");
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("600,", 0), 0u) << line;
  int rows = 1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 5 * 14);
}

TEST(RunHunt, OverdampedModesAreRealRootsNotRatios) {
  const fs::path d = scratch("real");
  HuntOptions o = options(100, 200, 50);
  o.json_out = (d / "h.json").string();
  o.csv_out = (d / "h.csv").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  const auto j = nlohmann::json::parse(read(d / "h.json"));
  int overdamped = 0;
  for (const auto& m : j["points"][0]["modes"]) {
    if (m["imag"] != 0.0) continue;
    ++overdamped;
    EXPECT_TRUE(m["damping_ratio_report"].is_null());
    EXPECT_DOUBLE_EQ(m["time_constant_s"].get<double>(), -1 / m["real"].get<double>());
    EXPECT_LE(m["second_real"].get<double>(), m["real"].get<double>());  // less stable first
  }
  EXPECT_GE(overdamped, 4);  // at 100 ft/s the creep damping 2f/V overdamps the wheelsets
  // The summary has one damping convention and no huge ratios.
  const std::regex row(R"(^ +\d+ +\S+ +(\S+) +\S+ +\S+ +(\S+) )");
  std::istringstream text(out.str());
  std::string line;
  int modes = 0;
  while (std::getline(text, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row) || m[2] == "zeta") continue;
    ++modes;
    const std::string least = m[2];
    if (least == "tau" || least == "neutral" || least == "grows,") continue;
    EXPECT_LE(std::abs(std::stod(least)), 1.0) << line;
    EXPECT_GT(std::stod(least), 0) << line;  // stable below the critical speed: positive
  }
  EXPECT_EQ(modes, 14) << out.str();
  EXPECT_NE(out.str().find("(real)"), std::string::npos);
}

TEST(RunHunt, UnstableFromBelowTheRangeInTheJson) {
  const fs::path d = scratch("below");
  HuntOptions o = options(800, 1500, 100);
  o.json_out = (d / "h.json").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  const auto j = nlohmann::json::parse(read(d / "h.json"));
  EXPECT_EQ(j["critical_speed"]["below_range"], true);
  EXPECT_EQ(j["critical_speed"]["speed"], 800.0);
  EXPECT_GT(j["critical_speed"]["real"].get<double>(), 0);
  EXPECT_EQ(j["label_reference"]["kind"], "first speed");
  EXPECT_NE(out.str().find("unstable from below the range (800.00 ft/s, 545.45 mph)"),
            std::string::npos)
      << out.str();
}

TEST(RunHunt, SpeedsInMph) {
  const fs::path d = scratch("mph");
  HuntOptions o = options(60, 120, 30);
  o.speeds.unit = SpeedUnit::mph;
  o.json_out = (d / "h.json").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("from 88.00 to 176.00 ft/s (60.00 to 120.00 mph), step 30 mph"),
            std::string::npos)
      << out.str();
  const auto j = nlohmann::json::parse(read(d / "h.json"));
  EXPECT_EQ(j["speeds_given_in"], "mph");
  EXPECT_EQ(j["points"][0]["speed"], 88.0);  // 60 mph exactly
  EXPECT_EQ(j["points"][1]["speed_mph"], 90.0);
  const auto r = parse_speed_range("mph:60:120:30");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->unit, SpeedUnit::mph);
  EXPECT_EQ(make_speed_grid(*r).ft_s, (std::vector<double>{88, 132, 176}));
  EXPECT_EQ(parse_speed_range("100:200:10")->unit, SpeedUnit::ft_per_s);
  for (const char* bad : {"100:200", "mph:100:200", "100:200:10:5", "1OO:200:10", "km:1:2:3", ""}) {
    EXPECT_FALSE(parse_speed_range(bad).has_value()) << bad;
  }
}

TEST(RunHunt, PlotFilesAreNamedAfterTheWholePictureName) {
  const fs::path d = scratch("names");
  for (const char* name : {"h.png", "h.svg"}) {
    HuntOptions o = options(690, 720, 10);
    o.plot_out = (d / name).string();
    std::ostringstream out, err;
    ASSERT_EQ(run_hunt(o, out, err), 0) << err.str();
  }
  for (const char* name : {"h.png", "h.png.gp", "h.png.dat", "h.svg", "h.svg.gp", "h.svg.dat"}) {
    EXPECT_TRUE(fs::exists(d / name)) << name;
  }
  EXPECT_NE(read(d / "h.png.gp").find("set output \"h.png\""), std::string::npos);
  EXPECT_NE(read(d / "h.svg.gp").find("set output \"h.svg\""), std::string::npos);
}

TEST(Plot, OneColourPerPhysicalModeTwinsDashedAndNamedOnce) {
  const HuntResult r = analyze(VehicleModel(tvs14_vehicle(), -1), speed_grid(300, 1500, 20), 2);
  const PlotFiles p = make_plot(r, "/tmp/out/hunt.png");
  EXPECT_EQ(p.script_path, "/tmp/out/hunt.png.gp");
  EXPECT_EQ(p.data_path, "/tmp/out/hunt.png.dat");
  EXPECT_NE(p.script.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(p.script.find("noenhanced"), std::string::npos);  // plain text: no font needed
  EXPECT_EQ(p.script.find("{/Symbol"), std::string::npos);
  EXPECT_NE(p.script.find("damping ratio sigma/|omega| (report, Figure 8)"), std::string::npos);
  EXPECT_NE(p.script.find("speed (ft/s)"), std::string::npos);
  EXPECT_NE(p.script.find("speed (mph)"), std::string::npos);
  EXPECT_NE(p.script.find("critical speed 707.3 ft/s (482.2 mph)\\ntruck frame lateral"),
            std::string::npos);
  // Line types: as many colours as physical modes, a dashed line for each twin.
  const std::regex linetype(R"(set linetype \d+ lc rgb '(#[0-9a-f]+)' lw 2 dt (\d))");
  std::set<std::string> colours;
  int dashed = 0, lines = 0;
  for (auto it = std::sregex_iterator(p.script.begin(), p.script.end(), linetype);
       it != std::sregex_iterator(); ++it) {
    colours.insert((*it)[1]);
    dashed += (*it)[2] == "2";
    ++lines;
  }
  EXPECT_EQ(lines, 14);
  int twins = 0;
  for (int t : r.names.twin) twins += t >= 0;
  EXPECT_EQ(dashed, twins / 2);
  EXPECT_EQ(colours.size(), r.names.families.size());
  // Each physical mode is named once in the legend.
  for (const auto& family : r.names.families) {
    std::size_t count = 0;
    for (std::size_t at = p.script.find("  " + family); at != std::string::npos;
         at = p.script.find("  " + family, at + 1)) {
      ++count;
    }
    EXPECT_EQ(count, 1u) << family;
  }
  EXPECT_NE(p.data.find("# mode 1: "), std::string::npos);
  EXPECT_NE(make_plot(r, "x.svg").script.find("set terminal svg"), std::string::npos);
  EXPECT_THROW(make_plot(r, "x.pdf"), std::invalid_argument);
}

TEST(RunHunt, InputErrorsReturn2AndNameThePlace) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "car.json") << R"({"format": "dynalist-vehicle", "version": 1,
    "parameters": {"wheelset_mass": {"value": 60, "unit": "kg"}}})";
  HuntOptions o = options(100, 200, 10);
  o.vehicle_path = (d / "car.json").string();
  std::ostringstream out, err;
  EXPECT_EQ(run_hunt(o, out, err), 2);
  EXPECT_NE(err.str().find("car.json:/parameters/wheelset_mass/unit: error:"), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("car.json:/parameters/truck_mass: error: missing parameter"),
            std::string::npos);

  // Each option error: exit 2, the message in gcc's form with the command as the place.
  struct Case {
    const char* what;
    std::function<void(HuntOptions&)> set;
    const char* message;
  };
  const Case cases[] = {
      {"FROM <= 0", [](HuntOptions& h) { h.speeds.from = 0; }, "--speeds: FROM must be a positive"},
      {"STEP <= 0", [](HuntOptions& h) { h.speeds.step = -1; }, "--speeds: STEP must be > 0"},
      {"TO < FROM", [](HuntOptions& h) { h.speeds.to = 50; }, "--speeds: TO (50) must be at least"},
      {"step wider", [](HuntOptions& h) { h.speeds.step = 500; },
       "--speeds: STEP 500 is wider than the range 100 to 200"},
      {"keep 0", [](HuntOptions& h) { h.keep = 0; }, "--keep 0: a truck has 12 modes"},
      {"keep 13", [](HuntOptions& h) { h.keep = 13; }, "--keep 13: a truck has 12 modes"},
      {"threads 0", [](HuntOptions& h) { h.threads = 0; }, "--threads 0: give at least 1"},
      {"threads -2", [](HuntOptions& h) { h.threads = -2; }, "--threads -2: give at least 1"},
  };
  for (const auto& c : cases) {
    HuntOptions h = options(100, 200, 10);
    c.set(h);
    std::ostringstream e;
    EXPECT_EQ(run_hunt(h, out, e), 2) << c.what;
    EXPECT_NE(e.str().find(std::string("dynalist hunt: error: ") + c.message), std::string::npos)
        << c.what << ": " << e.str();
  }
  HuntOptions one = options(450, 450, 10);  // FROM = TO: one speed, any step
  std::ostringstream o1, e1;
  EXPECT_EQ(run_hunt(one, o1, e1), 0) << e1.str();
  EXPECT_NE(o1.str().find("1 speed from 450.00"), std::string::npos) << o1.str();
}

TEST(DeckFromVehicle, WritesADeckTheReaderAccepts) {
  const fs::path d = scratch("deck");
  DeckFromVehicleOptions o;
  o.vehicle_path = vehicle();
  o.speed = 450;
  o.out = (d / "car.deck").string();
  std::ostringstream err;
  ASSERT_EQ(run_deck_from_vehicle(o, err), 0) << err.str();
  const std::string text = read(o.out);
  EXPECT_NE(text.find(" TVS 14 DOF CAR AT V = 450.00 FT/S"), std::string::npos);
  EXPECT_NE(text.find("$SYN"), std::string::npos);
  EXPECT_NE(text.find("NMODE2(1)=12,0,"), std::string::npos) << text;  // hunt's default too
  EXPECT_EQ(HuntOptions{}.keep, o.keep);
  o.keep = 6;  // the report's Table 9
  ASSERT_EQ(run_deck_from_vehicle(o, err), 0) << err.str();
  EXPECT_NE(read(o.out).find("NMODE2(1)=6,0,"), std::string::npos);
  o.speed = -3;
  EXPECT_EQ(run_deck_from_vehicle(o, err), 2);
  o.speed = 450;
  o.keep = 0;
  std::ostringstream e2;
  EXPECT_EQ(run_deck_from_vehicle(o, e2), 2);
  EXPECT_NE(e2.str().find("dynalist deck: error: --keep 0: a truck has 12 modes"),
            std::string::npos)
      << e2.str();
}

// What docs/hunting.md tells an engineer to do: hunt, then punch the deck at the critical
// speed it printed and run it. The deck's least stable root is then at the stability
// boundary (and one ft/s away it is not).
TEST(DeckFromVehicle, TheCriticalSpeedsDeckReproducesTheCrossing) {
  using dynalist::testing::run_dynalist;
  const dynalist::testing::TempDir dir("hunt-deck");
  const auto hunt = run_dynalist("hunt '" + vehicle() + "' --speeds 650:750:10", dir.path);
  ASSERT_EQ(hunt.status, 0) << hunt.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(hunt.out, m, std::regex(R"(critical speed: ([0-9.]+) ft/s)")))
      << hunt.out;
  const double critical = std::stod(m[1]);
  auto largest_real_part = [&](double speed) {
    const fs::path deck = dir.path / "car.deck", results = dir.path / "r.json";
    const auto d = run_dynalist(
        "deck '" + vehicle() + "' --speed " + shortest(speed) + " -o '" + deck.string() + "'",
        dir.path);
    EXPECT_EQ(d.status, 0) << d.err;
    const auto r = run_dynalist(
        "run '" + deck.string() + "' -o /dev/null --json '" + results.string() + "'", dir.path);
    EXPECT_EQ(r.status, 0) << r.err;
    double top = -1e300;
    const auto j = nlohmann::json::parse(read(results));
    for (const auto& root : j["syntheses"][0]["roots"]) {
      top = std::max(top, root["real"].get<double>());
    }
    return top;
  };
  EXPECT_LT(std::abs(largest_real_part(critical)), 1e-3);
  EXPECT_GT(std::abs(largest_real_part(critical + 1)), 1e-2);
}

}  // namespace
