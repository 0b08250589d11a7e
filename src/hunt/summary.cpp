// The text summary `dynalist hunt` prints (hunt_summary in outputs.hpp): one damping
// convention, zeta = -sigma/|lambda| (positive when decaying), and overdamped modes shown as
// such, never as a ratio.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hunt/outputs.hpp"
#include "hunt/vehicle.hpp"

namespace dynalist::hunt {

namespace {

std::string printf_string(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// The time in which a real root's motion falls (or grows) by e.
std::string time_constant_text(double sigma) {
  if (sigma == 0) return "neutral";
  const double tau = std::abs(1.0 / sigma);
  const std::string t =
      tau < 1 ? printf_string("%.3g ms", 1e3 * tau) : printf_string("%.3g s", tau);
  return (sigma < 0 ? "tau " : "grows, tau ") + t;
}

std::string frequency_text(const ModeRoots& r) {
  if (r.count == 0) return "-";
  if (!r.oscillatory()) return "(real)";
  return printf_string("%.4f", frequency_hz(r.roots[0]));
}

}  // namespace

std::string hunt_summary(const HuntResult& r) {
  std::ostringstream os;
  const double mph = mph_per_ft_per_s;
  os << r.vehicle_name << ": " << r.speed_count << " speed" << (r.speed_count == 1 ? "" : "s")
     << printf_string(" from %.2f to %.2f ft/s (%.2f to %.2f mph)", r.first_speed, r.last_speed,
                      r.first_speed * mph, r.last_speed * mph);
  if (r.speed_count > 1) {
    os << (r.unit == SpeedUnit::mph ? printf_string(", step %g mph", r.step * mph)
                                    : printf_string(", step %g ft/s", r.step));
  }
  os << "; " << r.truck_modes_kept << " of " << r.truck_modes << " modes kept per truck\n";
  if (r.speed_count == 0) return os.str();
  os << r.modes.size() << " modes, labelled from their shapes at "
     << format_speed(r.reference_speed) << ", the " << reference_name(r.reference_kind)
     << (r.reference_kind == ReferenceKind::first_speed ? ", where the vehicle is already unstable"
                                                        : "")
     << "\n"
     << "zeta = -sigma/|lambda| (positive: decaying); (real): overdamped, two real roots\n";
  const bool crit = r.reference_kind != ReferenceKind::mid_range;
  os << " mode   speeds (ft/s)   f first   f crit.    f last   least zeta   at ft/s  label\n";
  for (std::size_t m = 0; m < r.modes.size(); ++m) {
    const ModeSummary& s = r.modes[m];
    std::string least, where;
    const bool neutral = std::find(r.neutral_modes.begin(), r.neutral_modes.end(),
                                   static_cast<int>(m)) != r.neutral_modes.end();
    if (neutral) {
      least = "neutral";
    } else if (s.oscillates) {
      least = printf_string("%.4f", s.least_damping);
      where = printf_string("%.2f", s.least_damping_speed);
    } else {
      least = time_constant_text(s.least_stable_real);
      where = printf_string("%.2f", s.least_stable_real_speed);
    }
    const std::string at_crit =
        crit ? frequency_text(ModeRoots::of(r.at_reference.at(m))) : std::string("-");
    os << printf_string("%5zu  %14s  %8s  %8s  %8s  %11s  %8s  %s\n", m + 1,
                        printf_string("%g-%g", s.first_speed, s.last_speed).c_str(),
                        frequency_text(s.first).c_str(), at_crit.c_str(),
                        frequency_text(s.last).c_str(), least.c_str(), where.c_str(),
                        r.label(static_cast<int>(m)).c_str());
  }
  for (int m : r.neutral_modes) {
    os << "neutral: mode " << m + 1 << " \"" << r.label(m)
       << "\" has a real part within the rounding noise of zero at every speed: the lateral "
          "motion is neutrally stable";
    if (r.zero_conicity) {
      os << " (cone_angle is 0: nothing steers the wheelsets back to the centre of the track, "
            "and nothing hunts)";
    }
    os << "\n";
  }
  if (r.crossings.empty()) {
    os << "no mode's real part changes sign in the range\n";
  } else {
    os << "crossings (a real part within " << root_noise
       << " of the largest root modulus counts as zero):\n";
    for (const auto& c : r.crossings) {
      os << "  " << format_speed(c.speed)
         << printf_string("  %-13s  mode %d  %.4f Hz  ",
                          c.destabilizing ? "destabilizing" : "restabilizing", c.mode + 1,
                          c.frequency_hz)
         << r.label(c.mode) << "\n";
    }
  }
  if (!r.critical) {
    os << "critical speed: none in the range (no mode becomes unstable)\n";
  } else if (r.critical->below_range) {
    const CriticalSpeed& c = *r.critical;
    os << printf_string("critical speed: unstable from below the range (%.2f ft/s, %.2f mph): ",
                        c.speed, c.speed * mph)
       << "mode " << c.mode + 1 << " \"" << r.label(c.mode) << "\" grows already at the first speed"
       << printf_string(" (sigma = %+.4g 1/s, %.4f Hz); start the sweep lower\n", c.lambda.real(),
                        frequency_hz(c.lambda));
  } else {
    const CriticalSpeed& c = *r.critical;
    os << "critical speed: " << format_speed(c.speed) << ", mode " << c.mode + 1 << " \""
       << r.label(c.mode) << "\"" << printf_string(", %.4f Hz\n", frequency_hz(c.lambda));
  }
  return os.str();
}

}  // namespace dynalist::hunt
