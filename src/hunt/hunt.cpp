// `dynalist hunt`: options -> vehicle -> sweep -> tracks -> crossings -> outputs.
#include "hunt/hunt.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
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

// A one-line bar redrawn in place, only on a terminal and only once the sweep has taken
// more than a second (a quick sweep prints nothing).
class ProgressBar {
 public:
  ProgressBar(std::ostream& err, bool wanted)
      : err_(err), enabled_(wanted && isatty(STDERR_FILENO)), start_(clock::now()) {}

  void operator()(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    if (!drawn_ && clock::now() - start_ < std::chrono::seconds(1)) return;
    if (done >= total) {
      if (drawn_) err_ << "\r" << std::string(72, ' ') << "\r" << std::flush;
      return;
    }
    const int width = 40;
    const int filled = static_cast<int>(width * static_cast<double>(done) /
                                        static_cast<double>(total ? total : 1));
    err_ << "\rhunt: [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << "/"
         << total << " speeds" << std::flush;
    drawn_ = true;
  }

 private:
  using clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool enabled_;
  bool drawn_ = false;
  clock::time_point start_;
};

bool write_file(const std::string& path, const std::string& text, diag::Sink& sink) {
  try {
    io::write_file(path, text);  // "-": standard output
    return true;
  } catch (const io::FileError& e) {
    sink.error({path, 0, 0, {}}, "cannot write the file: " + e.message());
    return false;
  }
}

std::string options_file(const HuntOptions& o) {
  return o.vehicle_path;
}

// Option errors are reported against the vehicle file's name: the CLI has no cards.
bool check_options(const HuntOptions& o, diag::Sink& sink) {
  const diag::SourceRef where{"dynalist hunt", 0, 0, {}};
  if (!(o.from > 0) || !std::isfinite(o.from)) {
    sink.error(where,
               "--speeds: FROM must be a positive speed in ft/s (the creep damping is "
               "2f/V)");
  }
  if (!std::isfinite(o.to) || o.to < o.from) sink.error(where, "--speeds: TO must be >= FROM");
  if (!(o.step > 0) || !std::isfinite(o.step)) sink.error(where, "--speeds: STEP must be > 0");
  if (o.keep != -1 && (o.keep < 1 || o.keep > truck_free_modes)) {
    sink.error(where, "--keep: a truck has 12 modes: keep 1 to 12 of them");
  }
  if (std::isfinite(o.from) && std::isfinite(o.to) && o.step > 0 && o.to >= o.from &&
      (o.to - o.from) / o.step > 1e6) {
    sink.error(where, "--speeds: more than a million speeds; use a larger STEP");
  }
  if (!o.plot_out.empty()) {
    const auto dot = o.plot_out.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : o.plot_out.substr(dot);
    if (ext != ".png" && ext != ".svg") {
      sink.error({o.plot_out, 0, 0, {}}, "--plot: the picture must be OUT.png or OUT.svg");
    }
  }
  return !sink.has_errors();
}

}  // namespace

HuntResult analyze(const VehicleModel& model, const std::vector<double>& speeds, int threads,
                   const SweepProgress& progress, double xtol, SweepSolver solver) {
  HuntResult r;
  r.vehicle_name = model.vehicle().name;
  r.truck_modes_kept = model.keep();
  r.speeds = speeds;
  const auto sweep = run_sweep(model, speeds, threads, progress, solver);
  r.tracks = track_modes(sweep);
  r.labels = track_labels(r.tracks);
  r.crossings = find_crossings(
      r.tracks, speeds, [&](double v) { return model.solve(v); }, xtol);
  return r;
}

int run_hunt(const HuntOptions& o, std::ostream& out, std::ostream& err) {
  diag::Sink sink;
  try {
    const bool options_ok = check_options(o, sink);
    Vehicle v = read_vehicle_file(options_file(o), sink);
    if (!options_ok) sink.throw_if_errors();
    const VehicleModel model(v, o.keep);
    const auto speeds = speed_grid(o.from, o.to, o.step);
    ProgressBar bar(err, o.progress);
    const HuntResult r = analyze(model, speeds, o.threads, std::ref(bar), 1e-3, o.solver);

    bool ok = true;
    if (!o.json_out.empty()) ok &= write_file(o.json_out, hunt_to_json(r), sink);
    if (!o.csv_out.empty()) ok &= write_file(o.csv_out, hunt_to_csv(r), sink);
    out << hunt_summary(r);
    if (!o.plot_out.empty()) {
      const PlotFiles p = make_plot(r, o.plot_out);
      std::string why;
      if (!write_plot_files(p, why)) {
        sink.error({o.plot_out, 0, 0, {}}, why);
        ok = false;
      } else {
        switch (render_plot(p, why)) {
          case RenderStatus::rendered:
            out << "plot: " << p.image_path << " (script " << p.script_path << ", data "
                << p.data_path << ")\n";
            break;
          case RenderStatus::gnuplot_missing: {
            const std::filesystem::path script(p.script_path);
            const std::string dir =
                script.has_parent_path() ? script.parent_path().string() : std::string(".");
            sink.warning({p.image_path, 0, 0, {}}, why + "; wrote " + p.script_path + " and " +
                                                       p.data_path + ": render them with `cd " +
                                                       dir + " && gnuplot " +
                                                       script.filename().string() + "`");
          } break;
          case RenderStatus::gnuplot_failed:
            sink.error({p.image_path, 0, 0, {}}, why);
            ok = false;
            break;
        }
      }
    }
    diag::print(err, sink.all());
    return ok ? exit_ok : exit_input;
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return exit_input;
  } catch (const std::exception& e) {
    diag::print(err, sink.all());
    err << "dynalist hunt: internal error: " << e.what() << '\n';
    return exit_internal;
  }
}

}  // namespace dynalist::hunt
