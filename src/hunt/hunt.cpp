// `dynalist hunt`: options -> vehicle -> sweep (rows streamed to the JSON and CSV) ->
// crossings -> labels -> summary and plot.
#include "hunt/hunt.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <ostream>

#include "diag/diagnostic.hpp"
#include "diag/exit_status.hpp"
#include "hunt/labels.hpp"
#include "hunt/outputs.hpp"
#include "hunt/plot.hpp"
#include "hunt/vehicle_file.hpp"
#include "io/checked_file.hpp"

namespace dynalist::hunt {

namespace {

using enum diag::ExitStatus;

const diag::SourceRef command{"dynalist hunt", 0, 0, {}};

// One status line on a terminal, redrawn in place for each phase (the sweep, the crossings,
// the outputs, the plot), and only once the command has run for a second: a quick run
// prints nothing, and nothing is printed when standard error is not a terminal.
class Progress {
 public:
  Progress(std::ostream& err, bool wanted)
      : err_(err), enabled_(wanted && isatty(STDERR_FILENO)), start_(clock::now()) {}
  ~Progress() { clear(); }

  // total 0: a phase without a count.
  void show(const std::string& phase, std::size_t done, std::size_t total) {
    if (!enabled_ || clock::now() - start_ < std::chrono::seconds(1)) return;
    std::string line = "hunt: " + phase;
    if (total > 0) {
      const int width = 30;
      const int filled =
          static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
      line += " [" + std::string(static_cast<std::size_t>(filled), '#') +
              std::string(static_cast<std::size_t>(width - filled), '.') + "] " +
              std::to_string(done) + "/" + std::to_string(total);
    } else {
      line += " ...";
    }
    if (line.size() < width_) line += std::string(width_ - line.size(), ' ');
    width_ = line.size();
    err_ << "\r" << line << std::flush;
  }

  void clear() {
    if (width_ == 0) return;
    err_ << "\r" << std::string(width_, ' ') << "\r" << std::flush;
    width_ = 0;
  }

 private:
  using clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool enabled_;
  clock::time_point start_;
  std::size_t width_ = 0;
};

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

bool check_options(const HuntOptions& o, diag::Sink& sink) {
  const SpeedRange& s = o.speeds;
  const bool finite = std::isfinite(s.from) && std::isfinite(s.to) && std::isfinite(s.step);
  if (!(s.from > 0) || !std::isfinite(s.from)) {
    sink.error(command,
               "--speeds: FROM must be a positive speed (the creep damping is 2f/V), not " +
                   number_text(s.from));
  }
  if (!std::isfinite(s.to) || s.to < s.from) {
    sink.error(command, "--speeds: TO (" + number_text(s.to) + ") must be at least FROM (" +
                            number_text(s.from) + ")");
  }
  if (!(s.step > 0) || !std::isfinite(s.step)) {
    sink.error(command, "--speeds: STEP must be > 0, not " + number_text(s.step));
  }
  if (finite && s.step > 0 && s.to > s.from && s.step > s.to - s.from) {
    sink.error(command, "--speeds: STEP " + number_text(s.step) + " is wider than the range " +
                            number_text(s.from) + " to " + number_text(s.to) +
                            " (give FROM:FROM:1 for one speed)");
  }
  if (finite && s.step > 0 && s.to >= s.from && (s.to - s.from) / s.step > 1e6) {
    sink.error(command, "--speeds: more than a million speeds; use a larger STEP");
  }
  if (o.threads && *o.threads < 1) {
    sink.error(command, "--threads " + std::to_string(*o.threads) +
                            ": give at least 1 worker thread (without --threads: every core)");
  }
  if (!o.plot_out.empty()) {
    const std::string ext = std::filesystem::path(o.plot_out).extension().string();
    if (ext != ".png" && ext != ".svg") {
      sink.error({o.plot_out, 0, 0, {}}, "--plot: the picture must be OUT.png or OUT.svg");
    }
  }
  return !sink.has_errors();
}

// A grid this fine costs more than it tells: the crossings are refined to 0.001 ft/s at any
// step. Said before the work starts, with the sizes of the files asked for.
void note_fine_grid(const HuntOptions& o, std::size_t speeds, std::ostream& err) {
  constexpr std::size_t fine = 20000;
  if (speeds <= fine) return;
  // Bytes per mode and speed as the writers format them (measured on the TVS car).
  constexpr double json_bytes = 245, csv_bytes = 126;
  const double rows = static_cast<double>(speeds) * (o.keep + 2);
  std::string sizes;
  auto add = [&](const std::string& path, double bytes) {
    if (path.empty()) return;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s of about %.0f MB", sizes.empty() ? "; " : ", ",
                  path.c_str(), bytes * rows / 1e6);
    sizes += buf;
  };
  add(o.json_out, json_bytes);
  add(o.csv_out, csv_bytes);
  // A step of 1, 2 or 5 times a power of ten that gives about a thousand speeds.
  const double span = o.speeds.to - o.speeds.from;
  double coarse = std::pow(10.0, std::floor(std::log10(span / 1000)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * coarse * 1000 >= span) {
      coarse *= m;
      break;
    }
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%zu speeds is a fine grid: the crossings are refined to 0.001 ft/s whatever the "
                "step, so a step of %g %s (%zu speeds) finds the same critical speeds in a "
                "fraction of the time%s",
                speeds, coarse, o.speeds.unit == SpeedUnit::mph ? "mph" : "ft/s",
                static_cast<std::size_t>((o.speeds.to - o.speeds.from) / coarse) + 1,
                sizes.c_str());
  diag::Diagnostic d;
  d.severity = diag::Severity::note;
  d.where = command;
  d.message = buf;
  diag::print(err, {d});
}

void draw_plot(const HuntResult& r, const std::string& path, Progress& progress, std::ostream& out,
               diag::Sink& sink, bool& ok) {
  const PlotFiles p = make_plot(r, path);
  write_plot_files(p);
  progress.show("drawing " + p.image_path + " with gnuplot", 0, 0);
  std::string why;
  const RenderStatus status = render_plot(p, why);
  progress.clear();
  switch (status) {
    case RenderStatus::rendered:
      out << "plot: " << p.image_path << " (script " << p.script_path << ", data " << p.data_path
          << ")\n";
      break;
    case RenderStatus::gnuplot_missing: {
      const std::filesystem::path script(p.script_path);
      const std::string dir =
          script.has_parent_path() ? script.parent_path().string() : std::string(".");
      sink.warning({p.image_path, 0, 0, {}}, why + "; wrote " + p.script_path + " and " +
                                                 p.data_path + ": render them with `cd " + dir +
                                                 " && gnuplot " + script.filename().string() + "`");
    } break;
    case RenderStatus::gnuplot_failed:
      sink.error({p.image_path, 0, 0, {}}, why);
      ok = false;
      break;
  }
}

}  // namespace

int run_hunt(const HuntOptions& o, std::ostream& out, std::ostream& err) {
  diag::Sink sink;
  try {
    const bool options_ok = check_options(o, sink);
    const Vehicle v = read_vehicle_file(o.vehicle_path, sink);
    if (const std::string e = keep_error(o.keep, v); options_ok && !sink.has_errors() && !e.empty())
      sink.error(command, e);
    sink.throw_if_errors();
    const VehicleModel model(v, o.keep);
    const SpeedGrid grid = make_speed_grid(o.speeds);
    note_fine_grid(o, grid.ft_s.size(), err);
    Progress progress(err, o.progress);

    std::vector<std::unique_ptr<RowWriter>> files;
    if (!o.json_out.empty()) files.push_back(json_writer(o.json_out));
    if (!o.csv_out.empty()) files.push_back(csv_writer(o.csv_out));
    std::vector<RowWriter*> writers;
    for (auto& f : files) writers.push_back(f.get());
    const std::string streamed = o.json_out.empty() && o.csv_out.empty() ? ""
                                 : o.json_out.empty()                    ? " (writing the CSV)"
                                 : o.csv_out.empty()                     ? " (writing the JSON)"
                                                     : " (writing the JSON and CSV)";
    AnalysisOptions a;
    a.threads = o.threads.value_or(0);
    a.solver = o.solver;
    a.sweep_progress = [&](std::size_t done, std::size_t total) {
      progress.show("sweep" + streamed, done, total);
    };
    a.crossing_progress = [&](const char* phase, std::size_t done, std::size_t total) {
      progress.show(
          phase == std::string("outputs") ? "closing the output files" : "refining the crossings",
          done, total);
    };
    const HuntResult r = analyze(model, grid, a, writers);
    progress.clear();
    out << hunt_summary(r);
    bool ok = true;
    if (!o.plot_out.empty()) draw_plot(r, o.plot_out, progress, out, sink, ok);
    diag::print(err, sink.all());
    return ok ? exit_ok : exit_input;
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return exit_input;
  } catch (const io::FileError& e) {
    diag::Diagnostic d;
    d.where = {e.path().string(), 0, 0, {}};
    d.message = "cannot write the file: " + e.message();
    diag::print(err, sink.all());
    diag::print(err, {d});
    return exit_input;
  } catch (const std::exception& e) {
    diag::print(err, sink.all());
    err << "dynalist hunt: internal error: " << e.what() << '\n';
    return exit_internal;
  }
}

}  // namespace dynalist::hunt
