// Crossing detection on the grid and their refinement: see critical.hpp.
#include "hunt/critical.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>

#include "hunt/tracking.hpp"

namespace dynalist::hunt {

void CrossingDetector::add(std::size_t speed_index, double speed,
                           const std::vector<ModeState>& states) {
  if (last_.size() < states.size()) last_.resize(states.size());
  for (std::size_t m = 0; m < states.size(); ++m) {
    const ModeState& s = states[m];
    if (s.count == 0) continue;
    Last& last = last_[m];
    const int sign = s.stability_sign();
    const bool first = !last.seen;
    last.seen = true;
    if (sign == 0) {
      if (last.sign == 0) {  // neutral so far: remembered as the edge a growth may start from
        last.speed = speed;
        last.sigma = s.sigma();
        last.noise = s.noise;
        last.sample = s.lead();
      }
      continue;
    }
    last.all_neutral = false;
    const int mode = static_cast<int>(m);
    if (first && sign > 0) {
      unstable_starts_.push_back({mode, speed_index, speed, s.lead()});
    } else if (!first && sign != last.sign && (last.sign != 0 || sign > 0)) {
      Bracket b;
      b.mode = mode;
      b.destabilizing = sign > 0;
      b.a = last.speed;
      b.b = speed;
      b.sigma_a = last.sigma;
      b.sigma_b = s.sigma();
      // From neutral to growing: where the real part leaves the noise.
      b.target = last.sign == 0 ? s.noise : 0.0;
      b.at_a = last.sample;
      b.at_b = s.lead();
      brackets_.push_back(std::move(b));
    }
    last.sign = sign;
    last.speed = speed;
    last.sigma = s.sigma();
    last.noise = s.noise;
    last.sample = s.lead();
  }
}

std::vector<int> CrossingDetector::neutral_modes() const {
  std::vector<int> out;
  for (std::size_t m = 0; m < last_.size(); ++m) {
    if (last_[m].seen && last_[m].all_neutral) out.push_back(static_cast<int>(m));
  }
  return out;
}

namespace {

// Follows one mode through the refinement: each new speed is matched by MAC against the
// mode's sample at the nearest speed solved so far (the bracket's ends at first).
class ModeFollower {
 public:
  ModeFollower(const ModeSolver& solve, const Bracket& b) : solve_(solve) {
    known_[b.a] = b.at_a;
    known_[b.b] = b.at_b;
  }

  double sigma(double speed) {
    const ModeSample& ref = nearest(speed);
    std::vector<ModeSample> modes = solve_(speed);
    ++evaluations_;
    const int k = best_match(ref, modes);
    if (k < 0) return std::nan("");
    known_[speed] = modes[static_cast<std::size_t>(k)];
    return known_[speed].lambda.real();
  }

  const ModeSample& nearest(double speed) const {
    auto hi = known_.lower_bound(speed);
    if (hi == known_.end()) return std::prev(hi)->second;
    if (hi == known_.begin()) return hi->second;
    auto lo = std::prev(hi);
    return (speed - lo->first <= hi->first - speed) ? lo->second : hi->second;
  }

  int evaluations() const { return evaluations_; }

 private:
  const ModeSolver& solve_;
  std::map<double, ModeSample> known_;
  int evaluations_ = 0;
};

}  // namespace

Crossing refine_crossing(const Bracket& b, const ModeSolver& solve, double xtol) {
  ModeFollower follow(solve, b);
  auto f = [&](double v) { return follow.sigma(v) - b.target; };
  double lo = b.a, hi = b.b;
  const double fa = b.sigma_a - b.target, fb = b.sigma_b - b.target;
  if ((fa < 0) != (fb < 0)) {
    std::uintmax_t iterations = 200;
    const auto r = boost::math::tools::toms748_solve(
        f, b.a, b.b, fa, fb, [xtol](double x, double y) { return std::abs(y - x) <= xtol; },
        iterations);
    lo = r.first;
    hi = r.second;
  }
  // The end of the final bracket whose real part is nearer the target (both are solved).
  const ModeSample& at_lo = follow.nearest(lo);
  const ModeSample& at_hi = follow.nearest(hi);
  const bool take_lo =
      std::abs(at_lo.lambda.real() - b.target) <= std::abs(at_hi.lambda.real() - b.target);
  const ModeSample& at = take_lo ? at_lo : at_hi;
  Crossing c;
  c.speed = take_lo ? lo : hi;
  c.lambda = at.lambda;
  c.frequency_hz = frequency_hz(at.lambda);
  c.mode = b.mode;
  c.destabilizing = b.destabilizing;
  c.evaluations = follow.evaluations();
  c.shape = at.shape;
  return c;
}

std::optional<CriticalSpeed> critical_speed(const std::vector<Crossing>& crossings,
                                            const std::vector<UnstableStart>& starts,
                                            double first_speed) {
  std::optional<CriticalSpeed> best;
  for (const auto& c : crossings) {
    if (!c.destabilizing) continue;
    best = CriticalSpeed{false, c.speed, c.mode, c.lambda, c.shape};
    break;
  }
  for (const auto& s : starts) {
    // Several modes unstable from the start: the fastest growing one.
    const bool lower = !best || s.speed < best->speed ||
                       (s.speed == best->speed && s.sample.lambda.real() > best->lambda.real());
    if (lower) {
      best =
          CriticalSpeed{s.speed == first_speed, s.speed, s.mode, s.sample.lambda, s.sample.shape};
    }
  }
  return best;
}

}  // namespace dynalist::hunt
