// Figure 8 as a gnuplot script and its data file, and running gnuplot on them.
#include "hunt/plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hunt/modes.hpp"
#include "io/checked_file.hpp"

namespace dynalist::hunt {

namespace fs = std::filesystem;

namespace {

std::string num(double x, const char* fmt = "%.10g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// gnuplot double-quoted string: escape backslash and quote.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A nice step of about span/n: 1, 2 or 5 times a power of ten.
double nice_step(double span, int n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

// The damping ratio range: the modes near the stability boundary are what the plot is for,
// so heavily damped modes are clipped at the bottom (they leave the panel downwards) while
// every positive value stays visible.
std::pair<double, double> damping_range(const HuntResult& r) {
  double lo = 0, hi = 0;
  for (const auto& p : r.plot) {
    for (std::size_t m = 0; m < p.lead.size(); ++m) {
      if (!p.oscillatory[m]) continue;
      const double z = *damping_ratio_report(p.lead[m]);
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  lo = std::max(lo, -0.5);
  hi = std::max(hi, 0.1 * std::abs(lo));
  const double step = nice_step(hi - lo, 8);
  return {std::floor(lo / step) * step, std::ceil(hi / step + 0.3) * step};
}

// The label without its family: how the trucks move ("rear truck 20 deg ahead").
std::string relation_of(const HuntResult& r, std::size_t m) {
  const std::string& label = r.names.labels[m];
  const std::string& family = r.names.families[static_cast<std::size_t>(r.names.family[m])];
  if (label.size() > family.size() + 2 && label.compare(0, family.size(), family) == 0) {
    return label.substr(family.size() + 2);
  }
  return {};
}

}  // namespace

PlotFiles make_plot(const HuntResult& r, const std::string& image_path) {
  const fs::path image(image_path);
  const std::string ext = image.extension().string();
  if (ext != ".png" && ext != ".svg") {
    throw std::invalid_argument("the plot must be a .png or an .svg file: " + image_path);
  }
  PlotFiles p;
  p.image_path = image_path;
  p.script_path = image_path + ".gp";
  p.data_path = image_path + ".dat";
  const std::string image_name = image.filename().string();
  const std::string data_name = fs::path(p.data_path).filename().string();
  const std::size_t modes = r.modes.size();

  // ---- data: one block per mode (gnuplot `index`), NaN where the mode does not oscillate ----
  std::ostringstream d;
  d << "# Hunting analysis of " << r.vehicle_name << ", written by dynalist hunt\n"
    << "# columns: speed_ft_s damping_ratio_report(sigma/|omega|) frequency_hz speed_mph\n"
    << "# one block per mode (two blank lines apart), at " << r.plot.size() << " of the "
    << r.speed_count << " speeds; NaN: real roots (no frequency)\n";
  for (std::size_t m = 0; m < modes; ++m) {
    if (m) d << "\n\n";
    d << "# mode " << m + 1 << ": " << r.names.labels[m] << "\n";
    for (const auto& pt : r.plot) {
      const bool osc = m < pt.lead.size() && pt.oscillatory[m];
      d << num(pt.speed) << ' ' << (osc ? num(*damping_ratio_report(pt.lead[m])) : "NaN") << ' '
        << (osc ? num(frequency_hz(pt.lead[m])) : "NaN") << ' ' << num(pt.speed * mph_per_ft_per_s)
        << '\n';
    }
  }
  p.data = d.str();

  // ---- script ----
  // Only oscillating modes are drawn: real roots have no frequency and no ratio sigma/|omega|.
  std::vector<std::size_t> drawn;
  double fmax = 0;
  std::vector<double> flo(modes, 1e300), fhi(modes, 0);
  for (const auto& pt : r.plot) {
    for (std::size_t m = 0; m < pt.lead.size(); ++m) {
      if (!pt.oscillatory[m]) continue;
      const double f = frequency_hz(pt.lead[m]);
      flo[m] = std::min(flo[m], f);
      fhi[m] = std::max(fhi[m], f);
      fmax = std::max(fmax, f);
    }
  }
  for (std::size_t m = 0; m < modes; ++m) {
    if (fhi[m] > 0) drawn.push_back(m);
  }
  const double v0 = r.first_speed;
  const double v1 = std::max(r.last_speed, v0 + 1e-6);
  const auto [zlo, zhi] = damping_range(r);
  const double fstep = nice_step(std::max(fmax, 1e-3), 6);
  const double ftop = (std::floor(fmax / fstep) + 1) * fstep;
  const auto& crit = r.critical;
  const double mph0 = v0 * mph_per_ft_per_s, mph1 = v1 * mph_per_ft_per_s;

  std::ostringstream s;
  s << "# Figure 8 of the DYNALIST report (hunting plot), written by dynalist hunt.\n"
    << "# Render: gnuplot " << fs::path(p.script_path).filename().string()
    << "   (in this directory)\n";
  // Plain text throughout (noenhanced): no font beyond the terminal's own is needed.
  if (ext == ".png") {
    s << "set terminal pngcairo size 1600,1100 noenhanced font 'sans-serif,12' linewidth 1.5\n";
  } else {
    s << "set terminal svg size 1600,1100 dynamic noenhanced font 'sans-serif,12' linewidth 1.5\n";
  }
  s << "set output " << quoted(image_name) << "\n"
    << "set encoding utf8\n"
    << "set multiplot title "
    << quoted("Hunting plot: " + r.vehicle_name + " (" + std::to_string(r.truck_modes_kept) +
              " modes kept per truck)")
    << " font 'sans-serif,15'\n"
    << "set lmargin at screen 0.07\n"
    << "set rmargin at screen 0.60\n"
    << "set grid xtics ytics lc rgb '#d0d0d0' lw 0.7\n"
    << "set xrange [" << num(v0) << ":" << num(v1) << "]\n"
    << "set xtics " << num(nice_step(v1 - v0, 10)) << "\n"
    << "set key at screen 0.615, screen 0.905 left top vertical Left reverse spacing 1.1 "
       "samplen 3.5 box opaque font 'sans-serif,10.5' title 'mode, physical mode (frequencies), "
       "trucks; dashed: its twin' width 1\n";
  // One colour per physical mode (family), solid for the first of twins, dashed for the other.
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                           "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#404040"};
  std::vector<int> colour_of_family(r.names.families.size(), -1);
  int colours_used = 0;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const std::size_t m = drawn[k];
    int& c = colour_of_family[static_cast<std::size_t>(r.names.family[m])];
    const bool second_twin = c >= 0;
    if (c < 0) c = colours_used++;
    s << "set linetype " << k + 1 << " lc rgb '" << colours[c % 10] << "' lw 2 dt "
      << (second_twin ? 2 : (c / 10 % 2 ? 4 : 1)) << "\n";
  }
  // top panel: damping ratio
  s << "# --- top: the damping ratio as the report defines it, sigma/|omega| ---\n"
    << "set tmargin at screen 0.90\nset bmargin at screen 0.52\n"
    << "set ylabel 'damping ratio sigma/|omega| (report, Figure 8)'\n"
    << "set yrange [" << num(zlo) << ":" << num(zhi) << "]\n"
    << "set format x ''\nunset xlabel\n"
    << "set x2range [" << num(mph0) << ":" << num(mph1) << "]\n"
    << "set x2tics " << num(nice_step(mph1 - mph0, 10)) << " nomirror\n"
    << "set xtics nomirror\n"
    << "set x2label 'speed (mph)'\n"
    << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb 'black' lw 1.5\n"
    << "set label 1 'unstable (hunting)' at graph 0.01, first 0 offset 0,0.7 left "
       "font 'sans-serif,10' tc rgb '#505050'\n"
    << "set label 2 'stable (decaying)' at graph 0.01, first 0 offset 0,-0.7 left "
       "font 'sans-serif,10' tc rgb '#505050'\n";
  if (crit) {
    const std::string head =
        crit->below_range ? "unstable from below the range (" + num(crit->speed, "%.1f") + " ft/s)"
                          : "critical speed " + num(crit->speed, "%.1f") + " ft/s (" +
                                num(crit->speed * mph_per_ft_per_s, "%.1f") + " mph)";
    const std::string text =
        head + "\n" + r.label(crit->mode) + ", " + num(frequency_hz(crit->lambda), "%.2f") + " Hz";
    const double z = damping_ratio_report(crit->lambda).value_or(0);
    // the text goes left of the marker when the critical speed is in the right half
    const bool right_half = crit->speed > 0.5 * (v0 + v1);
    s << "set arrow 2 from first " << num(crit->speed) << ", graph 0 to first " << num(crit->speed)
      << ", graph 1 nohead dt 2 lc rgb 'black' lw 1.2\n"
      << "set object 1 circle at first " << num(crit->speed) << ", first " << num(z)
      << " size screen 0.005 fs solid fc rgb 'black' front\n"
      << "set style textbox opaque border lc rgb '#808080'\n"
      << "set label 3 " << quoted(text) << " at first " << num(crit->speed) << ", graph 0.92 "
      << (right_half ? "offset -1,0 right" : "offset 1,0 left")
      << " front font 'sans-serif,11' boxed\n";
  }
  s << "plot ";
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const std::size_t m = drawn[k];
    const int twin = r.names.twin[m];
    const bool second_twin =
        twin >= 0 && static_cast<std::size_t>(twin) < m && fhi[static_cast<std::size_t>(twin)] > 0;
    const std::string relation = relation_of(r, m);
    std::string title;
    if (second_twin) {
      title = std::to_string(m + 1) + "  dashed: " + relation;
    } else {
      // A family told apart by its frequency already says it; the others get their range.
      const std::string& family = r.names.families[static_cast<std::size_t>(r.names.family[m])];
      const std::string range = family.back() == ')'
                                    ? std::string()
                                    : " (" + num(flo[m], flo[m] < 10 ? "%.1f" : "%.0f") + "-" +
                                          num(fhi[m], fhi[m] < 10 ? "%.1f" : "%.0f") + " Hz)";
      title =
          std::to_string(m + 1) + "  " + family + range + (relation.empty() ? "" : ", " + relation);
    }
    if (k) s << ", \\\n     ";
    s << quoted(data_name) << " index " << m << " using 1:2 with lines lt " << k + 1 << " title "
      << quoted(title);
  }
  if (drawn.empty()) s << "NaN notitle";
  s << "\n";
  // bottom panel: frequency
  s << "# --- bottom: frequency ---\n"
    << "unset x2tics\nunset x2label\nset xtics mirror\nunset label 1\nunset label 2\n"
    << "unset label 3\nunset arrow 1\nunset object 1\nunset key\n"
    << "set tmargin at screen 0.48\nset bmargin at screen 0.08\n"
    << "set format x '%g'\nset xlabel 'speed (ft/s)'\n"
    << "set ylabel 'frequency (Hz)'\n"
    << "set yrange [0:" << num(ftop) << "]\n";
  if (crit) {
    s << "set object 2 circle at first " << num(crit->speed) << ", first "
      << num(frequency_hz(crit->lambda)) << " size screen 0.005 fs solid fc rgb 'black' front\n";
  }
  s << "plot ";
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    if (k) s << ", \\\n     ";
    s << quoted(data_name) << " index " << drawn[k] << " using 1:3 with lines lt " << k + 1
      << " notitle";
  }
  if (drawn.empty()) s << "NaN notitle";
  s << "\nunset multiplot\n";
  p.script = s.str();
  return p;
}

void write_plot_files(const PlotFiles& p) {
  io::write_file(p.script_path, p.script);
  io::write_file(p.data_path, p.data);
}

RenderStatus render_plot(const PlotFiles& p, std::string& why) {
  fs::path dir = fs::path(p.script_path).parent_path();
  if (dir.empty()) dir = ".";
  const std::string script = fs::path(p.script_path).filename().string();
  const pid_t pid = fork();
  if (pid < 0) {
    why = std::string("cannot start gnuplot: ") + std::strerror(errno);
    return RenderStatus::gnuplot_failed;
  }
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);  // exec failed: no gnuplot on PATH
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      why = "lost the gnuplot process";
      return RenderStatus::gnuplot_failed;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return RenderStatus::rendered;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    why = "gnuplot is not installed (not on PATH)";
    return RenderStatus::gnuplot_missing;
  }
  why = "gnuplot failed on " + p.script_path;
  return RenderStatus::gnuplot_failed;
}

}  // namespace dynalist::hunt
