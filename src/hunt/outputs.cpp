// The streamed JSON and CSV writers: each row is formatted as its speed arrives and written
// in blocks of about a megabyte, so neither the file's size nor the grid's decides memory.
#include "hunt/outputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/checked_file.hpp"

namespace dynalist::hunt {

std::string shortest(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

namespace {

// A CheckedFile written in blocks.
class BlockFile {
 public:
  explicit BlockFile(const std::string& path) : file_(path) { text_.reserve(block + 4096); }
  std::string& text() { return text_; }
  void flush_if_full() {
    if (text_.size() < block) return;
    file_.write(text_);
    text_.clear();
  }
  void finish() {
    file_.write(text_);
    text_.clear();
    file_.finish();
  }

 private:
  static constexpr std::size_t block = 1 << 20;
  io::CheckedFile file_;
  std::string text_;
};

// Shortest round-trip digits; `none` for a missing or non-finite value.
void append_number(std::string& out, std::optional<double> x, const char* none) {
  if (!x || !std::isfinite(*x)) {
    out += none;
    return;
  }
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, *x);
  out.append(buf, res.ptr);
}

// The values of one mode at one speed, named as both outputs name them, in their order.
template <class Field>
void for_each_value(const ModeState& s, Field field) {
  const cdouble l = s.lead().lambda;
  field("real", l.real());
  field("imag", l.imag());
  field("frequency_hz", frequency_hz(l));
  field("damping_ratio", damping_ratio(l));
  field("damping_ratio_report", damping_ratio_report(l));
  field("time_constant_s", l.imag() == 0 ? time_constant(l) : std::nullopt);
  field("second_real", s.count == 2 ? std::optional(s.roots[1].lambda.real()) : std::nullopt);
}

class JsonWriter : public RowWriter {
 public:
  explicit JsonWriter(const std::string& path) : file_(path) {}

  void start(const HuntResult& h) override {
    nlohmann::ordered_json head;
    head["format"] = "dynalist-hunt";
    head["version"] = 2;
    head["vehicle"] = h.vehicle_name;
    head["truck_modes_kept"] = h.truck_modes_kept;
    head["speeds_given_in"] = h.unit == SpeedUnit::mph ? "mph" : "ft/s";
    head["units"] = {{"speed", "ft/s"},     {"speed_mph", "mph"},   {"real", "1/s"},
                     {"imag", "rad/s"},     {"frequency_hz", "Hz"}, {"time_constant_s", "s"},
                     {"second_real", "1/s"}};
    std::string text = head.dump(2);
    text.resize(text.size() - 2);  // without the closing "\n}": the points follow
    file_.text() += text + ",\n  \"points\": [";
  }

  void row(double speed, double mph, const std::vector<ModeState>& modes) override {
    std::string& o = file_.text();
    o += rows_ == 0 ? "\n" : ",\n";
    ++rows_;
    o += "    {\"speed\": ";
    append_number(o, speed, "null");
    o += ", \"speed_mph\": ";
    append_number(o, mph, "null");
    o += ", \"modes\": [";
    bool first = true;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      if (modes[m].count == 0) continue;
      o += first ? "\n      {\"mode\": " : ",\n      {\"mode\": ";
      first = false;
      o += std::to_string(m + 1);
      for_each_value(modes[m], [&](const char* name, std::optional<double> x) {
        ((o += ", \"") += name) += "\": ";
        append_number(o, x, "null");
      });
      o += "}";
    }
    o += "]}";
    file_.flush_if_full();
  }

  void finish(const HuntResult& r) override {
    nlohmann::ordered_json tail;
    tail["neutral_tolerance"] = root_noise;
    tail["label_reference"] = {{"speed", r.reference_speed},
                               {"speed_mph", r.reference_speed * mph_per_ft_per_s},
                               {"kind", reference_name(r.reference_kind)}};
    tail["modes"] = nlohmann::ordered_json::array();
    for (std::size_t m = 0; m < r.modes.size(); ++m) tail["modes"].push_back(mode_json(r, m));
    tail["crossings"] = nlohmann::ordered_json::array();
    for (const auto& c : r.crossings) tail["crossings"].push_back(crossing_json(r, c));
    tail["critical_speed"] = critical_json(r);
    // The tail's members go after "points", at the same depth.
    const std::string text = tail.dump(2);
    std::string& o = file_.text();
    o += "\n  ],\n";
    o.append(text, 2, text.size() - 2);  // without the opening "{\n"
    o += "\n";
    file_.finish();
  }

 private:
  static nlohmann::ordered_json number(std::optional<double> x) {
    return x && std::isfinite(*x) ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr);
  }

  static nlohmann::ordered_json frequency(const ModeRoots& r) {
    return r.count ? number(frequency_hz(r.roots[0])) : nlohmann::ordered_json(nullptr);
  }

  static nlohmann::ordered_json mode_json(const HuntResult& r, std::size_t m) {
    const ModeSummary& s = r.modes[m];
    nlohmann::ordered_json j;
    j["mode"] = m + 1;
    j["label"] = r.names.labels.at(m);
    j["family"] = r.names.families.at(static_cast<std::size_t>(r.names.family.at(m)));
    const int twin = r.names.twin.at(m);
    j["twin"] = twin >= 0 ? nlohmann::ordered_json(twin + 1) : nlohmann::ordered_json(nullptr);
    j["first_speed"] = s.first_speed;
    j["last_speed"] = s.last_speed;
    j["frequency_hz_first"] = frequency(s.first);
    const bool at_critical = r.reference_kind != ReferenceKind::mid_range;
    j["frequency_hz_critical"] = at_critical && r.at_reference.at(m).count
                                     ? number(frequency_hz(r.at_reference[m].lead().lambda))
                                     : nlohmann::ordered_json(nullptr);
    j["frequency_hz_last"] = frequency(s.last);
    j["least_damping_ratio"] = s.oscillates ? number(s.least_damping) : number(std::nullopt);
    j["least_damping_speed"] = s.oscillates ? number(s.least_damping_speed) : number(std::nullopt);
    j["neutral"] = std::find(r.neutral_modes.begin(), r.neutral_modes.end(), static_cast<int>(m)) !=
                   r.neutral_modes.end();
    return j;
  }

  static nlohmann::ordered_json crossing_json(const HuntResult& r, const Crossing& c) {
    nlohmann::ordered_json j;
    j["speed"] = c.speed;
    j["speed_mph"] = c.speed * mph_per_ft_per_s;
    j["direction"] = c.destabilizing ? "destabilizing" : "restabilizing";
    j["mode"] = c.mode + 1;
    j["label"] = r.label(c.mode);
    j["frequency_hz"] = c.frequency_hz;
    j["real"] = c.lambda.real();
    j["imag"] = c.lambda.imag();
    return j;
  }

  static nlohmann::ordered_json critical_json(const HuntResult& r) {
    if (!r.critical) return nullptr;
    const CriticalSpeed& c = *r.critical;
    nlohmann::ordered_json j;
    j["speed"] = c.speed;
    j["speed_mph"] = c.speed * mph_per_ft_per_s;
    j["below_range"] = c.below_range;
    j["mode"] = c.mode + 1;
    j["label"] = r.label(c.mode);
    j["frequency_hz"] = frequency_hz(c.lambda);
    j["real"] = c.lambda.real();
    j["imag"] = c.lambda.imag();
    j["shape"] = nlohmann::ordered_json::array();
    const int nodes = std::max(0, nodes_per_truck(c.shape.size()));
    for (std::size_t k = 0; k < c.shape.size(); ++k) {
      j["shape"].push_back({{"coordinate", coordinate_label(static_cast<int>(k), nodes)},
                            {"real", c.shape[k].real()},
                            {"imag", c.shape[k].imag()}});
    }
    return j;
  }

  BlockFile file_;
  std::size_t rows_ = 0;
};

class CsvWriter : public RowWriter {
 public:
  explicit CsvWriter(const std::string& path) : file_(path) {}

  void start(const HuntResult&) override {
    std::string& o = file_.text();
    o += "speed_ft_s,speed_mph,mode";
    for_each_value(ModeState{1, {}, 0},
                   [&](const char* name, std::optional<double>) { (o += ',') += name; });
    o += '\n';
  }

  void row(double speed, double mph, const std::vector<ModeState>& modes) override {
    std::string& o = file_.text();
    for (std::size_t m = 0; m < modes.size(); ++m) {
      if (modes[m].count == 0) continue;
      append_number(o, speed, "");
      o += ',';
      append_number(o, mph, "");
      o += ',';
      o += std::to_string(m + 1);
      for_each_value(modes[m], [&](const char*, std::optional<double> x) {
        o += ',';
        append_number(o, x, "");
      });
      o += '\n';
    }
    file_.flush_if_full();
  }

  void finish(const HuntResult&) override { file_.finish(); }

 private:
  BlockFile file_;
};

}  // namespace

std::unique_ptr<RowWriter> json_writer(const std::string& path) {
  return std::make_unique<JsonWriter>(path);
}

std::unique_ptr<RowWriter> csv_writer(const std::string& path) {
  return std::make_unique<CsvWriter>(path);
}

}  // namespace dynalist::hunt
