// HuntAnalysis: see analysis.hpp.
#include "hunt/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dynalist::hunt {

HuntAnalysis::HuntAnalysis(const VehicleModel& model, const SpeedGrid& grid,
                           std::vector<RowWriter*> writers)
    : model_(model), grid_(grid), writers_(std::move(writers)) {
  result_.vehicle_name = model.vehicle().name;
  result_.truck_modes_kept = model.keep();
  result_.truck_modes = truck_modes(model.vehicle());
  result_.zero_conicity = model.vehicle().cone_angle == 0;
  result_.unit = grid.unit;
  const auto& v = grid.ft_s;
  const std::size_t n = v.size();
  result_.speed_count = n;
  if (n == 0) {
    for (RowWriter* w : writers_) w->start(result_);
    return;
  }
  result_.first_speed = v.front();
  result_.last_speed = v.back();
  result_.step = n > 1 ? (v.back() - v.front()) / static_cast<double>(n - 1) : 0;
  mid_speed_ = 0.5 * (v.front() + v.back());
  mid_index_ = static_cast<std::size_t>(std::min_element(v.begin(), v.end(),
                                                         [&](double a, double b) {
                                                           return std::abs(a - mid_speed_) <
                                                                  std::abs(b - mid_speed_);
                                                         }) -
                                        v.begin());
  plot_stride_ = std::max<std::size_t>(1, (n - 1 + plot_speeds_max - 2) / (plot_speeds_max - 1));
  for (RowWriter* w : writers_) w->start(result_);
}

void HuntAnalysis::add(std::size_t index, SpeedModes speed) {
  const double v = speed.speed;
  const std::vector<ModeState>& states = tracker_.add(std::move(speed.modes));
  const std::size_t brackets_before = detector_.brackets().size();
  detector_.add(index, v, states);
  if (result_.modes.size() < states.size()) result_.modes.resize(states.size());
  for (std::size_t m = 0; m < states.size(); ++m) {
    const ModeState& s = states[m];
    if (s.count == 0) continue;
    ModeSummary& sum = result_.modes[m];
    if (!sum.seen) {
      sum.seen = true;
      sum.first_speed = v;
      sum.first = ModeRoots::of(s);
    }
    sum.last_speed = v;
    sum.last = ModeRoots::of(s);
    if (s.oscillatory()) {
      const double z = damping_ratio(s.lead().lambda);
      if (!sum.oscillates || z < sum.least_damping) {
        sum.least_damping = z;
        sum.least_damping_speed = v;
      }
      sum.oscillates = true;
    } else if (sum.first_speed == v || s.sigma() > sum.least_stable_real) {
      sum.least_stable_real = s.sigma();
      sum.least_stable_real_speed = v;
    }
  }
  if (index == 0) at_first_ = tracker_;
  if (index == mid_index_) at_mid_ = tracker_;
  snapshot_for_brackets(brackets_before);
  if (index % plot_stride_ == 0 || index + 1 == grid_.ft_s.size()) {
    PlotSample p;
    p.speed = v;
    for (const auto& s : states) {
      p.lead.push_back(s.count ? s.lead().lambda : cdouble(std::nan(""), 0));
      p.oscillatory.push_back(s.oscillatory() ? 1 : 0);
    }
    result_.plot.push_back(std::move(p));
  }
  for (RowWriter* w : writers_) w->row(v, grid_.mph.at(index), states);
}

void HuntAnalysis::snapshot_for_brackets(std::size_t before) {
  const auto& brackets = detector_.brackets();
  for (std::size_t i = before; i < brackets.size(); ++i) {
    if (!brackets[i].destabilizing) continue;
    // A bracket whose lower end is above another's upper end cannot hold the lowest crossing.
    double lowest_top = brackets[i].b;
    for (const auto& [k, t] : bracket_snapshots_) lowest_top = std::min(lowest_top, brackets[k].b);
    if (brackets[i].a <= lowest_top) bracket_snapshots_.emplace_back(i, tracker_);
    std::erase_if(bracket_snapshots_,
                  [&](const auto& kt) { return brackets[kt.first].a > lowest_top; });
  }
}

HuntResult HuntAnalysis::finish(double xtol, const StepProgress& progress) {
  const ModeSolver solve = [&](double v) { return model_.solve(v); };
  const auto& brackets = detector_.brackets();
  std::vector<Crossing> crossings;
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    crossings.push_back(refine_crossing(brackets[i], solve, xtol));
    if (progress) progress("crossings", i + 1, brackets.size());
  }
  std::vector<std::size_t> order(crossings.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return crossings[a].speed < crossings[b].speed;
  });
  for (std::size_t i : order) result_.crossings.push_back(crossings[i]);
  result_.neutral_modes = detector_.neutral_modes();
  if (result_.speed_count == 0) {
    for (RowWriter* w : writers_) w->finish(result_);
    return std::move(result_);
  }
  result_.critical =
      critical_speed(result_.crossings, detector_.unstable_starts(), result_.first_speed);

  // The reference speed: its modes are tracked one step from the nearest snapshot.
  const ModeTracker* from = nullptr;
  const auto& crit = result_.critical;
  if (crit && crit->below_range) {
    result_.reference_kind = ReferenceKind::first_speed;
    result_.reference_speed = result_.first_speed;
    result_.at_reference = at_first_.states();
  } else {
    if (crit) {
      for (std::size_t i : order) {
        if (crossings[i].destabilizing && crossings[i].speed == crit->speed) {
          for (const auto& [k, t] : bracket_snapshots_) {
            if (k == i) from = &t;
          }
          break;
        }
      }
    }
    ModeTracker t = from ? *from : at_mid_;
    result_.reference_kind = from ? ReferenceKind::critical_speed : ReferenceKind::mid_range;
    result_.reference_speed = from ? crit->speed : mid_speed_;
    result_.at_reference = t.add(solve(result_.reference_speed));
  }
  result_.at_reference.resize(std::max(result_.at_reference.size(), result_.modes.size()));
  result_.names = name_modes(result_.at_reference);
  if (progress && !writers_.empty()) progress("outputs", 0, 0);
  for (RowWriter* w : writers_) w->finish(result_);
  return std::move(result_);
}

HuntResult analyze(const VehicleModel& model, const SpeedGrid& grid, const AnalysisOptions& options,
                   const std::vector<RowWriter*>& writers) {
  HuntAnalysis analysis(model, grid, writers);
  run_sweep(
      model, grid.ft_s,
      [&](SweepChunk& chunk) {
        for (std::size_t k = 0; k < chunk.speeds.size(); ++k) {
          analysis.add(chunk.first + k, std::move(chunk.speeds[k]));
        }
      },
      SweepOptions{options.threads, options.solver, options.sweep_progress, nullptr});
  return analysis.finish(options.xtol, options.crossing_progress);
}

HuntResult analyze(const VehicleModel& model, const std::vector<double>& speeds, int threads,
                   const SweepProgress& progress, double xtol, SweepSolver solver) {
  const SpeedGrid grid = speed_grid_ft_s(speeds);
  AnalysisOptions o;
  o.threads = threads;
  o.solver = solver;
  o.xtol = xtol;
  o.sweep_progress = progress;
  return analyze(model, grid, o);
}

}  // namespace dynalist::hunt
