// The vehicle file reader: nlohmann::json stays inside this file.
#include "hunt/vehicle_file.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace dynalist::hunt {

namespace {

enum class Sign { positive, non_negative };

struct ParameterSpec {
  const char* name;
  const char* unit;
  double Vehicle::*field;
  Sign sign;
  bool optional = false;  // beyond Table 1: absent means the 1974 model
};

// Table 1's parameters are required: a forgotten one would silently be zero otherwise. The
// dampers' series stiffnesses (Maxwell elements, vehicle.hpp) are optional, 0 when absent.
constexpr ParameterSpec specs[] = {
    {"wheelset_mass", "slug", &Vehicle::wheelset_mass, Sign::positive},
    {"wheelset_yaw_inertia", "slug*ft^2", &Vehicle::wheelset_yaw_inertia, Sign::positive},
    {"truck_mass", "slug", &Vehicle::truck_mass, Sign::positive},
    {"truck_yaw_inertia", "slug*ft^2", &Vehicle::truck_yaw_inertia, Sign::positive},
    {"body_mass", "slug", &Vehicle::body_mass, Sign::positive},
    {"body_yaw_inertia", "slug*ft^2", &Vehicle::body_yaw_inertia, Sign::positive},
    {"primary_lateral_damping", "lb*s/ft", &Vehicle::primary_lateral_damping, Sign::non_negative},
    {"primary_lateral_stiffness", "lb/ft", &Vehicle::primary_lateral_stiffness, Sign::non_negative},
    {"primary_yaw_damping", "ft*lb*s/rad", &Vehicle::primary_yaw_damping, Sign::non_negative},
    {"primary_yaw_stiffness", "ft*lb/rad", &Vehicle::primary_yaw_stiffness, Sign::non_negative},
    {"secondary_lateral_damping", "lb*s/ft", &Vehicle::secondary_lateral_damping,
     Sign::non_negative},
    {"secondary_lateral_stiffness", "lb/ft", &Vehicle::secondary_lateral_stiffness,
     Sign::non_negative},
    {"secondary_yaw_damping", "ft*lb*s/rad", &Vehicle::secondary_yaw_damping, Sign::non_negative},
    {"secondary_yaw_stiffness", "ft*lb/rad", &Vehicle::secondary_yaw_stiffness, Sign::non_negative},
    {"half_truck_center_distance", "ft", &Vehicle::half_truck_center_distance, Sign::positive},
    {"half_track_gauge", "ft", &Vehicle::half_track_gauge, Sign::positive},
    {"truck_wheelbase", "ft", &Vehicle::truck_wheelbase, Sign::positive},
    {"cone_angle", "rad", &Vehicle::cone_angle, Sign::non_negative},
    {"wheel_radius", "ft", &Vehicle::wheel_radius, Sign::positive},
    {"creep_coefficient", "lb", &Vehicle::creep_coefficient, Sign::positive},
    {"primary_lateral_series_stiffness", "lb/ft", &Vehicle::primary_lateral_series_stiffness,
     Sign::non_negative, true},
    {"primary_yaw_series_stiffness", "ft*lb/rad", &Vehicle::primary_yaw_series_stiffness,
     Sign::non_negative, true},
    {"secondary_lateral_series_stiffness", "lb/ft", &Vehicle::secondary_lateral_series_stiffness,
     Sign::non_negative, true},
    {"secondary_yaw_series_stiffness", "ft*lb/rad", &Vehicle::secondary_yaw_series_stiffness,
     Sign::non_negative, true},
};

class Reader {
 public:
  Reader(std::string file, diag::Sink& sink) : file_(std::move(file)), sink_(sink) {}

  void error(const std::string& path, const std::string& message) {
    sink_.error(diag::SourceRef{file_, 0, 0, path.empty() ? std::string("/") : path}, message);
  }

  Vehicle read(const nlohmann::json& doc) {
    Vehicle v;
    if (!doc.is_object()) {
      error("", "a vehicle file is a JSON object");
      return v;
    }
    check_header(doc);
    if (auto it = doc.find("name"); it != doc.end()) {
      if (it->is_string()) {
        v.name = it->get<std::string>();
      } else {
        error("/name", "the name must be a string");
      }
    }
    auto params = doc.find("parameters");
    if (params == doc.end() || !params->is_object()) {
      error("/parameters", "missing object \"parameters\" (Table 1's values by name)");
      return v;
    }
    std::set<std::string> known;
    for (const auto& s : specs) {
      known.insert(s.name);
      read_parameter(*params, s, v);
    }
    for (const auto& [key, value] : params->items()) {
      if (!known.count(key)) {
        error("/parameters/" + key, "unknown parameter \"" + key + "\"");
      }
    }
    return v;
  }

 private:
  void check_header(const nlohmann::json& doc) {
    auto fmt = doc.find("format");
    if (fmt == doc.end() || !fmt->is_string() || *fmt != "dynalist-vehicle") {
      error("/format", "expected \"format\": \"dynalist-vehicle\"");
    }
    auto ver = doc.find("version");
    if (ver == doc.end() || !ver->is_number_integer() || *ver != 1) {
      error("/version", "expected \"version\": 1 (the only version there is)");
    }
  }

  void read_parameter(const nlohmann::json& params, const ParameterSpec& s, Vehicle& v) {
    const std::string path = std::string("/parameters/") + s.name;
    auto it = params.find(s.name);
    if (it == params.end() && s.optional) return;
    if (it == params.end()) {
      error(path, std::string("missing parameter \"") + s.name + "\" (unit " + s.unit + ")");
      return;
    }
    if (!it->is_object()) {
      error(path, "expected {\"value\": number, \"unit\": \"" + std::string(s.unit) + "\"}");
      return;
    }
    auto value = it->find("value");
    if (value == it->end() || !value->is_number()) {
      error(path + "/value", "missing or not a number");
      return;
    }
    auto unit = it->find("unit");
    if (unit == it->end() || !unit->is_string()) {
      error(path + "/unit", std::string("missing unit (expected \"") + s.unit + "\")");
      return;
    }
    if (unit->get<std::string>() != s.unit) {
      error(path + "/unit", "unit \"" + unit->get<std::string>() + "\" is not supported: give " +
                                s.name + " in " + s.unit);
      return;
    }
    const double x = value->get<double>();
    if (!std::isfinite(x)) {
      error(path + "/value", "not a finite number");
    } else if (s.sign == Sign::positive && !(x > 0)) {
      error(path + "/value", "must be positive");
    } else if (s.sign == Sign::non_negative && x < 0) {
      error(path + "/value", "must not be negative");
    }
    v.*(s.field) = x;
  }

  std::string file_;
  diag::Sink& sink_;
};

}  // namespace

Vehicle parse_vehicle(const std::string& text, const std::string& file, diag::Sink& sink) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (1E999): the file's fault
    sink.error(diag::SourceRef{file, 0, 0, {}}, std::string("not valid JSON: ") + e.what());
    sink.throw_if_errors();
  }
  Reader reader(file, sink);
  Vehicle v = reader.read(doc);
  sink.throw_if_errors();
  return v;
}

Vehicle read_vehicle_file(const std::string& path, diag::Sink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.error(diag::SourceRef{path, 0, 0, {}}, "cannot open the vehicle file");
    sink.throw_if_errors();
  }
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_vehicle(text, path, sink);
}

}  // namespace dynalist::hunt
