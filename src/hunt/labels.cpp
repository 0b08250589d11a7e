// Mode labels from the mode shapes: see labels.hpp.
#include "hunt/labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string_view>

namespace dynalist::hunt {

namespace {

// The truck's free coordinates (Tables 2-5) in the order of the shape.
constexpr std::array<std::string_view, 6> truck_coordinates = {
    "front wheelset lateral", "front wheelset yaw",    "truck frame lateral",
    "truck frame yaw",        "rear wheelset lateral", "rear wheelset yaw"};

constexpr int front = 0, rear = 10;                  // the trucks' first coordinates in the shape
constexpr int body_at_front = 6, body_at_rear = 16;  // the body's lateral at the truck centres
constexpr double degrees = 180 / std::numbers::pi;

std::size_t at(int k) {
  return static_cast<std::size_t>(k);
}

double block_norm2(const std::vector<cdouble>& x, int first) {
  double s = 0;
  for (int k = 0; k < 6; ++k) s += std::norm(x[at(first + k)]);
  return s;
}

// What a shape says: the family (what moves, and how) and how the two trucks move.
struct Reading {
  std::string family;
  std::string relation;  // empty for the body
  bool both_trucks = false;
  double phase = 0;  // degrees, the rear truck's motion against the front truck's
};

std::string phase_words(double phase, bool in_degrees) {
  const double p = std::abs(phase);
  if (!in_degrees && p <= 10) return "trucks in phase";
  if (!in_degrees && p >= 170) return "trucks in antiphase";
  char buf[64];
  std::snprintf(buf, sizeof buf, p >= 0.95 ? "rear truck %.0f deg %s" : "rear truck %.1g deg %s", p,
                phase >= 0 ? "ahead" : "behind");
  return buf;
}

// The shape without the massless damper nodes: what the labels read is how the masses move.
std::vector<cdouble> without_damper_nodes(const std::vector<cdouble>& x) {
  const int k = nodes_per_truck(x.size());
  if (k <= 0) return x;
  std::vector<cdouble> out;
  out.reserve(18);
  out.insert(out.end(), x.begin(), x.begin() + 8);                // front truck
  out.insert(out.end(), x.begin() + 8 + k, x.begin() + 10 + k);   // body
  out.insert(out.end(), x.begin() + 10 + k, x.begin() + 18 + k);  // rear truck
  return out;
}

Reading read_shape(const std::vector<cdouble>& shape) {
  Reading r;
  const std::vector<cdouble> x = without_damper_nodes(shape);
  if (x.size() != 18) {
    r.family = "mode";
    return r;
  }
  double truck = 0;
  for (int k = 0; k < 6; ++k) {
    truck = std::max({truck, std::abs(x[at(front + k)]), std::abs(x[at(rear + k)])});
  }
  const cdouble lateral = (x[at(body_at_front)] + x[at(body_at_rear)]) / 2.0;
  const cdouble yaw = (x[at(body_at_front)] - x[at(body_at_rear)]) / 2.0;
  // Body, frames and wheelsets all moving alike: a lateral translation of the whole car.
  bool rigid = std::abs(lateral) > 0;
  for (int k : {0, 2, 4, 10, 12, 14, body_at_front, body_at_rear}) {
    rigid = rigid && std::abs(x[at(k)] - lateral) <= 0.05 * std::abs(lateral);
  }
  if (rigid) {
    r.family = "whole car lateral";
    return r;
  }
  const double body = std::max(std::abs(x[at(body_at_front)]), std::abs(x[at(body_at_rear)]));
  if (body >= truck) {
    r.family = std::abs(lateral) >= std::abs(yaw) ? "body lateral" : "body yaw";
    return r;
  }
  const double nf = block_norm2(x, front), nr = block_norm2(x, rear);
  const int o = nr > nf ? rear : front;
  int j = 0;
  for (int k = 1; k < 6; ++k) {
    if (std::abs(x[at(o + k)]) > std::abs(x[at(o + j)])) j = k;
  }
  if (j == 2 || j == 3) {
    r.family = std::string(truck_coordinates[at(j)]);
  } else {
    const int other = j < 2 ? j + 4 : j - 4;
    const cdouble ratio = x[at(o + other)] / x[at(o + j)];
    const std::string motion = j % 2 == 0 ? "lateral" : "yaw";
    if (std::abs(ratio) < 0.5) {
      r.family = std::string(truck_coordinates[at(j)]);
    } else {
      const double p = std::abs(std::arg(ratio)) * degrees;
      r.family = "wheelsets " + motion + (p <= 45 ? " in phase" : p >= 135 ? " in antiphase" : "");
    }
  }
  cdouble cross = 0;
  for (int k = 0; k < 6; ++k) cross += std::conj(x[at(front + k)]) * x[at(rear + k)];
  const cdouble beta = nf == 0 ? cdouble(1e300) : cross / nf;  // rear = beta front
  if (std::abs(beta) < 0.5) {
    r.relation = "front truck";
  } else if (std::abs(beta) > 2) {
    r.relation = "rear truck";
  } else {
    r.both_trucks = true;
    r.phase = std::arg(beta) * degrees;
    r.relation = phase_words(r.phase, false);
  }
  return r;
}

// The frequency that tells families of one name apart, with `digits` significant digits.
std::string frequency_tag(const ModeState& s, int digits) {
  char buf[64];
  const cdouble l = s.lead().lambda;
  if (s.oscillatory()) {
    std::snprintf(buf, sizeof buf, " (%.*g Hz)", digits, frequency_hz(l));
  } else if (auto tau = time_constant(l)) {
    std::snprintf(buf, sizeof buf, " (real, tau %.*g s)", digits, *tau);
  } else {
    std::snprintf(buf, sizeof buf, " (real)");
  }
  return buf;
}

double relative_gap(cdouble a, cdouble b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0 ? 0 : std::abs(a - b) / scale;
}

}  // namespace

int nodes_per_truck(std::size_t entries) {
  return entries >= 18 && (entries - 18) % 2 == 0 ? static_cast<int>((entries - 18) / 2) : -1;
}

std::string coordinate_label(int index, int nodes) {
  // With damper nodes each truck's nodes follow its 8 coordinates.
  if (nodes > 0) {
    if (index >= 8 && index < 8 + nodes)
      return "front truck, damper node " + std::to_string(index - 7);
    if (index >= 18 + nodes) return "rear truck, damper node " + std::to_string(index - 17 - nodes);
    if (index >= 8 + nodes) index -= nodes;
  }
  if (index >= 0 && index < 6) return "front truck, " + std::string(truck_coordinates[at(index)]);
  if (index >= 10 && index < 16) {
    return "rear truck, " + std::string(truck_coordinates[at(index - 10)]);
  }
  switch (index) {
    case 6:
      return "body lateral at front truck";
    case 7:
      return "body yaw (front truck)";
    case 8:
      return "body lateral";
    case 9:
      return "body yaw";
    case 16:
      return "body lateral at rear truck";
    case 17:
      return "body yaw (rear truck)";
    default:
      return "coordinate " + std::to_string(index + 1);
  }
}

ModeNames name_modes(const std::vector<ModeState>& at_reference) {
  const std::size_t n = at_reference.size();
  std::vector<Reading> reading(n);
  for (std::size_t m = 0; m < n; ++m) {
    if (at_reference[m].count == 0) {
      reading[m].family = "mode " + std::to_string(m + 1) + " (no root at the reference speed)";
    } else {
      reading[m] = read_shape(at_reference[m].lead().shape);
    }
  }
  // Twins: of one family, each the other's nearest root.
  ModeNames out;
  out.twin.assign(n, -1);
  auto nearest = [&](std::size_t m) {
    int best = -1;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == m || at_reference[k].count == 0 || reading[k].family != reading[m].family) continue;
      const auto gap = [&](std::size_t i) {
        return relative_gap(at_reference[m].lead().lambda, at_reference[i].lead().lambda);
      };
      if (best < 0 || gap(k) < gap(at(best))) best = static_cast<int>(k);
    }
    return best;
  };
  for (std::size_t m = 0; m < n; ++m) {
    if (at_reference[m].count == 0) continue;
    const int k = nearest(m);
    if (k < 0 || nearest(at(k)) != static_cast<int>(m)) continue;
    if (relative_gap(at_reference[m].lead().lambda, at_reference[at(k)].lead().lambda) > 0.02) {
      continue;
    }
    out.twin[m] = k;
  }
  // Families: a mode with its twin, or alone; names told apart by frequency where needed.
  out.family.assign(n, -1);
  std::vector<std::size_t> first_member;
  for (std::size_t m = 0; m < n; ++m) {
    if (out.twin[m] >= 0 && out.twin[m] < static_cast<int>(m)) {
      out.family[m] = out.family[at(out.twin[m])];
      continue;
    }
    out.family[m] = static_cast<int>(out.families.size());
    out.families.push_back(reading[m].family);
    first_member.push_back(m);
  }
  std::map<std::string, int> uses;
  for (const auto& f : out.families) ++uses[f];
  for (int digits = 3; digits <= 8; ++digits) {
    std::map<std::string, int> tagged;
    std::vector<std::string> names = out.families;
    for (std::size_t f = 0; f < names.size(); ++f) {
      if (uses[out.families[f]] > 1 && at_reference[first_member[f]].count > 0) {
        names[f] += frequency_tag(at_reference[first_member[f]], digits);
      }
      ++tagged[names[f]];
    }
    const bool distinct =
        std::all_of(tagged.begin(), tagged.end(), [](const auto& kv) { return kv.second == 1; });
    if (distinct || digits == 8) {
      out.families = names;
      break;
    }
  }
  out.labels.resize(n);
  for (std::size_t m = 0; m < n; ++m) {
    std::string relation = reading[m].relation;
    const int t = out.twin[m];
    // Twins both in phase (or both opposed) are told apart by their phases.
    if (t >= 0 && reading[m].both_trucks && reading[at(t)].both_trucks &&
        reading[at(t)].relation == relation) {
      relation = phase_words(reading[m].phase, true);
    }
    out.labels[m] = out.families[at(out.family[m])] + (relation.empty() ? "" : ", " + relation);
  }
  return out;
}

}  // namespace dynalist::hunt
