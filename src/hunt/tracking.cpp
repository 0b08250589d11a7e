// ModeTracker: see tracking.hpp.
#include "hunt/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>

#include "hunt/assignment.hpp"

namespace dynalist::hunt {

namespace {

double norm2(const std::vector<cdouble>& v) {
  double s = 0;
  for (const auto& z : v) s += std::norm(z);
  return s;
}

// MAC with the squared norms known (the tracker computes each root's once).
double mac_with(const std::vector<cdouble>& a, double na, const std::vector<cdouble>& b,
                double nb) {
  if (na == 0 || nb == 0 || a.size() != b.size()) return 0;
  double re = 0, im = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    re += a[k].real() * b[k].real() + a[k].imag() * b[k].imag();
    im += a[k].real() * b[k].imag() - a[k].imag() * b[k].real();
  }
  return (re * re + im * im) / (na * nb);
}

std::size_t sz(int k) {
  return static_cast<std::size_t>(k);
}

// Two real roots of one mode: the less stable first.
void order_roots(ModeState& s) {
  if (s.count == 2 && s.roots[1].lambda.real() > s.roots[0].lambda.real()) {
    std::swap(s.roots[0], s.roots[1]);
  }
}

// Row maxima that fall in distinct columns are the optimal assignment (they reach the
// bound sum of row maxima), found without the Hungarian algorithm: the usual case between
// two close speeds.
std::vector<int> assignment(const std::vector<std::vector<double>>& score) {
  std::vector<int> best(score.size(), -1);
  const std::size_t cols = score.empty() ? 0 : score[0].size();
  std::vector<char> used(cols, 0);
  bool distinct = score.size() <= cols;
  for (std::size_t r = 0; r < score.size() && distinct; ++r) {
    int b = -1;
    for (std::size_t c = 0; c < cols; ++c) {
      if (b < 0 || score[r][c] > score[r][sz(b)]) b = static_cast<int>(c);
    }
    if (b < 0 || used[sz(b)]) {
      distinct = false;
    } else {
      used[sz(b)] = 1;
      best[r] = b;
    }
  }
  return distinct ? best : max_score_assignment(score);
}

}  // namespace

std::vector<std::vector<double>> mac_matrix(const std::vector<ModeSample>& from,
                                            const std::vector<ModeSample>& to) {
  std::vector<std::vector<double>> m(from.size(), std::vector<double>(to.size()));
  for (std::size_t r = 0; r < from.size(); ++r) {
    for (std::size_t c = 0; c < to.size(); ++c) m[r][c] = mac(from[r].shape, to[c].shape);
  }
  return m;
}

int best_match(const ModeSample& reference, const std::vector<ModeSample>& candidates) {
  int best = -1;
  double best_mac = -1;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double m = mac(reference.shape, candidates[k].shape);
    if (m > best_mac) {
      best_mac = m;
      best = static_cast<int>(k);
    }
  }
  return best;
}

const std::vector<ModeState>& ModeTracker::add(std::vector<ModeSample> roots) {
  const double noise = noise_level(roots);
  std::vector<Entry> entries;
  entries.reserve(roots.size() + 4);
  for (auto& r : roots) {
    Entry e;
    e.norm2 = norm2(r.shape);
    if (r.lambda.imag() != 0 && std::abs(r.lambda.imag()) <= noise) {
      // A double real root that rounding presented as a pair: two real roots.
      r.lambda = cdouble(r.lambda.real(), 0);
      entries.push_back(Entry{r, true, e.norm2});
    }
    e.real = r.lambda.imag() == 0;
    e.sample = std::move(r);
    entries.push_back(std::move(e));
  }
  if (states_.empty()) {
    start(std::move(entries));
  } else {
    assign(std::move(entries));
  }
  for (std::size_t m = 0; m < states_.size(); ++m) {
    states_[m].noise = noise;
    if (m >= reference_.size()) {
      reference_.resize(m + 1);
      reference_norm2_.resize(m + 1);
    }
    if (states_[m].count > 0) {
      reference_[m] = states_[m];
      for (int j = 0; j < 2; ++j) {
        reference_norm2_[m][sz(j)] =
            norm2(states_[m].roots[sz(std::min(j, states_[m].count - 1))].shape);
      }
    }
  }
  return states_;
}

namespace {

// Modes out of roots that belong to none yet: each complex root is one; real roots are
// paired by largest MAC (the two roots of an overdamped mode have like shapes), an odd one
// left alone. Ordered by frequency, then the least stable first.
template <class Entry>
std::vector<ModeState> new_modes(std::vector<Entry*> entries) {
  std::vector<ModeState> out;
  std::vector<Entry*> reals;
  for (Entry* e : entries) {
    if (e->real) {
      reals.push_back(e);
    } else {
      ModeState s;
      s.count = 1;
      s.roots[0] = std::move(e->sample);
      out.push_back(std::move(s));
    }
  }
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < reals.size(); ++a) {
    for (std::size_t b = a + 1; b < reals.size(); ++b) {
      pairs.emplace_back(-mac_with(reals[a]->sample.shape, reals[a]->norm2, reals[b]->sample.shape,
                                   reals[b]->norm2),
                         a, b);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used(reals.size(), 0);
  for (const auto& [score, a, b] : pairs) {
    if (used[a] || used[b]) continue;
    used[a] = used[b] = 1;
    ModeState s;
    s.count = 2;
    s.roots[0] = std::move(reals[a]->sample);
    s.roots[1] = std::move(reals[b]->sample);
    order_roots(s);
    out.push_back(std::move(s));
  }
  for (std::size_t a = 0; a < reals.size(); ++a) {
    if (used[a]) continue;
    ModeState s;
    s.count = 1;
    s.roots[0] = std::move(reals[a]->sample);
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const ModeState& x, const ModeState& y) {
    const double fx = std::abs(x.lead().lambda.imag()), fy = std::abs(y.lead().lambda.imag());
    if (fx != fy) return fx < fy;
    return x.sigma() > y.sigma();
  });
  return out;
}

}  // namespace

void ModeTracker::start(std::vector<Entry> entries) {
  std::vector<Entry*> all;
  for (auto& e : entries) all.push_back(&e);
  states_ = new_modes(all);
}

void ModeTracker::assign(std::vector<Entry> entries) {
  const std::size_t modes = reference_.size();
  const std::size_t n = entries.size();
  // MAC of every root against each mode's two reference roots (equal for a complex mode).
  std::vector<std::vector<double>> macs(n, std::vector<double>(2 * modes));
  for (std::size_t e = 0; e < n; ++e) {
    for (std::size_t m = 0; m < modes; ++m) {
      const ModeState& r = reference_[m];
      const double m0 = mac_with(entries[e].sample.shape, entries[e].norm2, r.roots[0].shape,
                                 reference_norm2_[m][0]);
      macs[e][2 * m] = m0;
      macs[e][2 * m + 1] = r.count == 2 ? mac_with(entries[e].sample.shape, entries[e].norm2,
                                                   r.roots[1].shape, reference_norm2_[m][1])
                                        : m0;
    }
  }
  std::vector<ModeState> next(modes);

  // The usual case: complex roots only, one per complex mode.
  bool simple = n == modes &&
                std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return !e.real; });
  for (std::size_t m = 0; m < modes && simple; ++m) simple = reference_[m].oscillatory();
  if (simple) {
    std::vector<std::vector<double>> score(n, std::vector<double>(modes));
    for (std::size_t e = 0; e < n; ++e) {
      for (std::size_t m = 0; m < modes; ++m) score[e][m] = macs[e][2 * m];
    }
    const auto a = assignment(score);
    for (std::size_t e = 0; e < n && simple; ++e) {
      simple = a[e] >= 0 && score[e][sz(a[e])] >= options_.min_mac;
    }
    if (simple) {
      for (std::size_t e = 0; e < n; ++e) {
        ModeState& s = next[sz(a[e])];
        s.count = 1;
        s.roots[0] = std::move(entries[e].sample);
      }
      states_ = std::move(next);
      return;
    }
  }

  // The general case: each mode offers two places, a complex root takes two, a real one one.
  std::vector<std::size_t> unit_entry;
  for (std::size_t e = 0; e < n; ++e) {
    unit_entry.push_back(e);
    if (!entries[e].real) unit_entry.push_back(e);
  }
  std::vector<std::vector<double>> score(unit_entry.size(), std::vector<double>(2 * modes));
  for (std::size_t u = 0; u < unit_entry.size(); ++u) score[u] = macs[unit_entry[u]];
  const auto placed = modes == 0 ? std::vector<int>(unit_entry.size(), -1) : assignment(score);

  // Each root's mode: a complex root goes where its better place is.
  std::vector<int> mode_of(n, -1);
  std::vector<double> score_of(n, -1);
  for (std::size_t u = 0; u < unit_entry.size(); ++u) {
    const int p = placed[u];
    if (p < 0 || score[u][sz(p)] < options_.min_mac) continue;
    const std::size_t e = unit_entry[u];
    if (score[u][sz(p)] > score_of[e]) {
      score_of[e] = score[u][sz(p)];
      mode_of[e] = p / 2;
    }
  }
  // A mode keeps its best complex root alone, or up to two real roots.
  std::vector<int> complex_of(modes, -1);
  for (std::size_t e = 0; e < n; ++e) {
    if (mode_of[e] < 0 || entries[e].real) continue;
    int& c = complex_of[sz(mode_of[e])];
    if (c < 0 || score_of[e] > score_of[sz(c)]) c = static_cast<int>(e);
  }
  std::vector<char> done(n, 0);
  for (std::size_t m = 0; m < modes; ++m) {
    if (complex_of[m] < 0) continue;
    next[m].count = 1;
    next[m].roots[0] = std::move(entries[sz(complex_of[m])].sample);
    done[sz(complex_of[m])] = 1;
  }
  for (std::size_t e = 0; e < n; ++e) {
    if (done[e] || mode_of[e] < 0 || !entries[e].real) continue;
    ModeState& s = next[sz(mode_of[e])];
    if (complex_of[sz(mode_of[e])] >= 0 || s.count >= 2) continue;
    s.roots[sz(s.count++)] = std::move(entries[e].sample);
    done[e] = 1;
  }
  // The roots left over go, largest MAC first, where there is still room (the number of
  // roots is conserved, so there is room for all of them unless the count grew).
  std::vector<std::tuple<double, std::size_t, std::size_t>> options;
  for (std::size_t e = 0; e < n; ++e) {
    if (done[e]) continue;
    for (std::size_t m = 0; m < modes; ++m) {
      options.emplace_back(-std::max(macs[e][2 * m], macs[e][2 * m + 1]), e, m);
    }
  }
  std::sort(options.begin(), options.end());
  for (const auto& [s, e, m] : options) {
    if (done[e]) continue;
    ModeState& st = next[m];
    const bool fits =
        entries[e].real ? (st.count == 0 || (st.count == 1 && !st.oscillatory())) : st.count == 0;
    if (!fits) continue;
    st.roots[sz(st.count++)] = std::move(entries[e].sample);
    done[e] = 1;
  }
  // A complex root still left has no whole mode free when the two real roots it merged from
  // were in different modes: their partners, each alone now, become one mode, freeing the
  // other for it.
  for (std::size_t e = 0; e < n; ++e) {
    if (done[e] || entries[e].real) continue;
    std::vector<std::size_t> lone;
    for (std::size_t m = 0; m < modes; ++m) {
      if (next[m].count == 1 && !next[m].oscillatory()) lone.push_back(m);
    }
    if (lone.size() < 2) break;
    std::size_t best_a = 0, best_b = 1;
    double best = -1;
    for (std::size_t i = 0; i < lone.size(); ++i) {
      for (std::size_t j = i + 1; j < lone.size(); ++j) {
        const double v = mac(next[lone[i]].roots[0].shape, next[lone[j]].roots[0].shape);
        if (v > best) {
          best = v;
          best_a = i;
          best_b = j;
        }
      }
    }
    std::size_t keep = lone[best_a], freed = lone[best_b];
    if (std::max(macs[e][2 * keep], macs[e][2 * keep + 1]) >
        std::max(macs[e][2 * freed], macs[e][2 * freed + 1])) {
      std::swap(keep, freed);
    }
    next[keep].roots[1] = std::move(next[freed].roots[0]);
    next[keep].count = 2;
    next[freed].count = 1;
    next[freed].roots[0] = std::move(entries[e].sample);
    done[e] = 1;
  }
  for (auto& st : next) order_roots(st);
  std::vector<Entry*> rest;
  for (std::size_t e = 0; e < n; ++e) {
    if (!done[e]) rest.push_back(&entries[e]);
  }
  for (auto& s : new_modes(rest)) next.push_back(std::move(s));
  states_ = std::move(next);
}

std::vector<std::vector<ModeState>> track_modes(const std::vector<SpeedModes>& sweep,
                                                const TrackingOptions& options) {
  ModeTracker tracker(options);
  std::vector<std::vector<ModeState>> out;
  out.reserve(sweep.size());
  for (const auto& s : sweep) out.push_back(tracker.add(s.modes));
  return out;
}

}  // namespace dynalist::hunt
