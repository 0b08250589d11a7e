// JSON and CSV writers: nlohmann::json stays inside this file.
#include "hunt/outputs.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hunt/modes.hpp"

namespace dynalist::hunt {

std::string shortest(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

namespace {

nlohmann::json point_json(double speed, const ModeSample& s) {
  nlohmann::json p;
  p["speed"] = speed;
  p["real"] = s.lambda.real();
  p["imag"] = s.lambda.imag();
  p["frequency_hz"] = frequency_hz(s.lambda);
  if (auto z = damping_ratio_report(s.lambda)) {
    p["damping_ratio_report"] = *z;
  } else {
    p["damping_ratio_report"] = nullptr;
  }
  p["damping_ratio"] = damping_ratio_modern(s.lambda);
  return p;
}

nlohmann::json crossing_json(const HuntResult& r, const Crossing& c) {
  nlohmann::json j;
  j["speed"] = c.speed;
  j["frequency_hz"] = c.frequency_hz;
  j["mode"] = r.labels.at(static_cast<std::size_t>(c.track));
  j["mode_index"] = c.track + 1;
  j["direction"] = c.destabilizing ? "destabilizing" : "restabilizing";
  j["real"] = c.lambda.real();
  j["imag"] = c.lambda.imag();
  return j;
}

}  // namespace

std::string hunt_to_json(const HuntResult& r) {
  nlohmann::json doc;
  doc["vehicle"] = r.vehicle_name;
  doc["truck_modes_kept"] = r.truck_modes_kept;
  doc["units"] = {{"speed", "ft/s"}, {"real", "1/s"}, {"imag", "rad/s"}, {"frequency", "Hz"}};
  doc["speeds"] = r.speeds;
  doc["modes"] = nlohmann::json::array();
  for (std::size_t t = 0; t < r.tracks.size(); ++t) {
    nlohmann::json m;
    m["mode"] = t + 1;
    m["label"] = r.labels.at(t);
    m["points"] = nlohmann::json::array();
    for (const auto& p : r.tracks[t].points) {
      m["points"].push_back(
          point_json(r.speeds.at(static_cast<std::size_t>(p.speed_index)), p.sample));
    }
    doc["modes"].push_back(std::move(m));
  }
  doc["critical_speeds"] = nlohmann::json::array();
  for (const auto& c : r.crossings) doc["critical_speeds"].push_back(crossing_json(r, c));
  const Crossing* crit = critical_speed(r.crossings);
  doc["critical_speed"] = crit ? crossing_json(r, *crit) : nlohmann::json(nullptr);
  return doc.dump(2) + "\n";
}

std::string hunt_to_csv(const HuntResult& r) {
  struct Row {
    int speed_index;
    std::size_t track;
    const ModeSample* sample;
  };
  std::vector<Row> rows;
  for (std::size_t t = 0; t < r.tracks.size(); ++t) {
    for (const auto& p : r.tracks[t].points) rows.push_back({p.speed_index, t, &p.sample});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.speed_index != b.speed_index ? a.speed_index < b.speed_index : a.track < b.track;
  });
  std::string out = "speed,mode,label,real,imag,frequency_hz,damping_ratio_report,damping_ratio\n";
  for (const auto& row : rows) {
    const cdouble l = row.sample->lambda;
    const auto z = damping_ratio_report(l);
    out += shortest(r.speeds.at(static_cast<std::size_t>(row.speed_index)));
    out += "," + std::to_string(row.track + 1);
    out += ",\"" + r.labels.at(row.track) + "\"";  // labels contain commas
    out += "," + shortest(l.real()) + "," + shortest(l.imag());
    out += "," + shortest(frequency_hz(l));
    out += "," + (z ? shortest(*z) : std::string());
    out += "," + shortest(damping_ratio_modern(l));
    out += "\n";
  }
  return out;
}

std::string hunt_summary(const HuntResult& r) {
  std::ostringstream os;
  char buf[256];
  const double v0 = r.speeds.empty() ? 0 : r.speeds.front();
  const double v1 = r.speeds.empty() ? 0 : r.speeds.back();
  std::snprintf(buf, sizeof buf, "%s: %zu speeds from %g to %g ft/s, %d modes kept per truck\n",
                r.vehicle_name.c_str(), r.speeds.size(), v0, v1, r.truck_modes_kept);
  os << buf;
  os << r.tracks.size() << " tracked modes\n";
  os << "  mode  label                                           f(Hz) first  zeta first"
        "   zeta last\n";
  for (std::size_t t = 0; t < r.tracks.size(); ++t) {
    const auto& a = r.tracks[t].points.front().sample.lambda;
    const auto& b = r.tracks[t].points.back().sample.lambda;
    auto z = [](cdouble l) {
      auto v = damping_ratio_report(l);
      char s[32];
      if (v) {
        std::snprintf(s, sizeof s, "%11.5f", *v);
      } else {
        std::snprintf(s, sizeof s, "%11s", "(real)");
      }
      return std::string(s);
    };
    std::snprintf(buf, sizeof buf, "  %4zu  %-46s %11.4f %11s %11s\n", t + 1, r.labels[t].c_str(),
                  frequency_hz(a), z(a).c_str(), z(b).c_str());
    os << buf;
  }
  for (std::size_t t = 0; t < r.tracks.size(); ++t) {
    const auto& first = r.tracks[t].points.front();
    if (first.speed_index == 0 && first.sample.lambda.real() >= 0) {
      std::snprintf(buf, sizeof buf, "mode %zu \"%s\" is unstable already at %g ft/s\n", t + 1,
                    r.labels[t].c_str(), v0);
      os << buf;
    }
  }
  if (r.crossings.empty()) {
    os << "no damping ratio crosses zero in the range\n";
  }
  for (const auto& c : r.crossings) {
    std::snprintf(
        buf, sizeof buf, "zero crossing (%s): %.2f ft/s (%.2f mph), mode %d \"%s\", %.4f Hz\n",
        c.destabilizing ? "destabilizing" : "restabilizing", c.speed, c.speed * mph_per_ft_per_s,
        c.track + 1, r.labels[static_cast<std::size_t>(c.track)].c_str(), c.frequency_hz);
    os << buf;
  }
  if (const Crossing* c = critical_speed(r.crossings)) {
    std::snprintf(buf, sizeof buf, "critical speed: %.2f ft/s (%.2f mph), mode \"%s\", %.4f Hz\n",
                  c->speed, c->speed * mph_per_ft_per_s,
                  r.labels[static_cast<std::size_t>(c->track)].c_str(), c->frequency_hz);
    os << buf;
  } else {
    os << "critical speed: none in the range (no mode becomes unstable)\n";
  }
  return os.str();
}

}  // namespace dynalist::hunt
