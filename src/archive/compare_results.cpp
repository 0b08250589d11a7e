// The results (Table 9): roots and eigenvectors matched by value. Roots pair up nearest
// first (a greedy assignment over all archive-rerun distances), so the order inside a
// conjugate pair, or of the pairs, does not matter; vectors likewise, by how far their
// headings' roots are and how many entries agree, so that a vector whose heading has a
// typo still goes to its root.
#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

#include "archive/comparer.hpp"

namespace dynalist::archive::detail {

namespace {

using Complex = std::complex<double>;

Complex z(const Pair& p) {
  return {p.real.value, p.imag.value};
}

double distance(Complex a, Complex b) {
  const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
  const double d = std::abs(a - b) / scale;
  return std::isfinite(d) ? d : 1e300;
}

std::string text_of(const Pair& p) {
  return p.real.text + " " + p.imag.text;
}

// Greedy nearest-first assignment of archive items to rerun items; -1 for none.
std::vector<int> assign(const std::vector<Complex>& a, const std::vector<Complex>& r) {
  struct Candidate {
    double d;
    std::size_t i, j;
  };
  std::vector<Candidate> all;
  all.reserve(a.size() * r.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < r.size(); ++j) all.push_back({distance(a[i], r[j]), i, j});
  std::stable_sort(all.begin(), all.end(),
                   [](const Candidate& x, const Candidate& y) { return x.d < y.d; });
  std::vector<int> to(a.size(), -1);
  std::vector<bool> taken(r.size(), false);
  for (const Candidate& c : all) {
    if (to[c.i] >= 0 || taken[c.j]) continue;
    to[c.i] = static_cast<int>(c.j);
    taken[c.j] = true;
  }
  return to;
}

// The archive's conjugate pairs (one root printed twice with the imaginary sign turned):
// their real parts must be the same, their imaginary parts opposite.
void conjugate_twins(Comparer& c, const std::vector<Pair>& roots) {
  for (std::size_t i = 0; i < roots.size(); ++i) {
    std::optional<std::size_t> best;
    double best_d = 1e-3;
    for (std::size_t j = 0; j < roots.size(); ++j) {
      if (j == i || roots[i].imag.value * roots[j].imag.value >= 0.0) continue;
      const double d = distance(z(roots[i]), std::conj(z(roots[j])));
      if (d <= best_d) {
        best_d = d;
        best = j;
      }
    }
    if (best && *best > i) {
      c.twins(roots[i].real, roots[*best].real, +1);
      c.twins(roots[i].imag, roots[*best].imag, -1);
    }
  }
}

int entries_agreeing(const Eigenvector& a, const Eigenvector& r, double rtol) {
  int n = 0;
  for (std::size_t k = 0; k < a.entries.size() && k < r.entries.size(); ++k) {
    n += classify(a.entries[k].real, r.entries[k].real, rtol, nullptr) != Verdict::different;
    n += classify(a.entries[k].imag, r.entries[k].imag, rtol, nullptr) != Verdict::different;
  }
  return n;
}

class ResultsComparer {
 public:
  ResultsComparer(Comparer& c, const ResultsBlock& a, const ResultsBlock& r, std::string suffix)
      : c_(c), a_(a), r_(r), suffix_(std::move(suffix)) {}

  void run() {
    eigenvalues();
    vectors();
  }

 private:
  void eigenvalues() {
    const std::string block = "EIGENVALUES" + suffix_;
    if (a_.eigenvalues.empty()) {
      if (!r_.eigenvalues.empty())
        c_.missing(block + ": all " + std::to_string(r_.eigenvalues.size()) + " roots");
      return;
    }
    std::vector<Complex> a, r;
    for (const Pair& p : a_.eigenvalues) a.push_back(z(p));
    for (const Pair& p : r_.eigenvalues) r.push_back(z(p));
    root_of_ = assign(a, r);
    for (std::size_t i = 0; i < a_.eigenvalues.size(); ++i) {
      const Pair& p = a_.eigenvalues[i];
      const std::string where = "root " + std::to_string(i + 1);
      const Pair* q =
          root_of_[i] >= 0 ? &r_.eigenvalues[static_cast<std::size_t>(root_of_[i])] : nullptr;
      const std::string absent = q ? "" : " (the rerun has no root left to match it)";
      c_.number(block, where + ", real part" + absent, p.real, q ? &q->real : nullptr);
      c_.number(block, where + ", imaginary part" + absent, p.imag, q ? &q->imag : nullptr);
    }
    conjugate_twins(c_, a_.eigenvalues);
    std::vector<bool> seen(r_.eigenvalues.size(), false);
    for (int j : root_of_)
      if (j >= 0) seen[static_cast<std::size_t>(j)] = true;
    std::string list;
    int lacking = 0;
    for (std::size_t j = 0; j < seen.size(); ++j) {
      if (seen[j]) continue;
      ++lacking;
      list += (list.empty() ? "" : ", ") + text_of(r_.eigenvalues[j]);
    }
    if (lacking > 0)
      c_.missing(block + ": " + std::to_string(lacking) + " of " +
                 std::to_string(r_.eigenvalues.size()) + " roots (" + list + ")");
  }

  // What pairing archive vector a with rerun vector r costs: how far apart their
  // headings' roots are (at most 1) and the share of entries that disagree. The exact pairs
  // cost nothing and go first; a heading with a typo still finds its root, through its
  // entries, and never the conjugate's (whose imaginary parts all disagree).
  double cost(const Eigenvector& a, const Eigenvector& r) const {
    double c = a.root && r.root ? std::min(1.0, distance(z(*a.root), z(*r.root))) : 1.0;
    const std::size_t n = std::max(a.entries.size(), r.entries.size());
    if (n > 0) c += 1.0 - entries_agreeing(a, r, c_.rtol()) / (2.0 * static_cast<double>(n));
    return c;
  }

  // Archive vector -> rerun vector, cheapest pairs first; each archive vector is costed
  // against the rerun vectors of the few roots nearest its heading (all, without one).
  std::vector<std::optional<std::size_t>> match_vectors() const {
    constexpr std::size_t kCandidates = 6;
    struct Candidate {
      double cost;
      std::size_t a, r;
    };
    std::vector<Candidate> all;
    for (std::size_t i = 0; i < a_.vectors.size(); ++i) {
      const Eigenvector& a = a_.vectors[i];
      std::vector<std::pair<double, std::size_t>> near;
      for (std::size_t j = 0; j < r_.vectors.size(); ++j)
        near.emplace_back(
            a.root && r_.vectors[j].root ? distance(z(*a.root), z(*r_.vectors[j].root)) : 0.0, j);
      std::stable_sort(near.begin(), near.end());
      if (a.root && near.size() > kCandidates) {  // the nearest few, and all as near as the last
        std::size_t keep = kCandidates;
        while (keep < near.size() && near[keep].first <= near[kCandidates - 1].first) ++keep;
        near.resize(keep);
      }
      for (const auto& [d, j] : near) all.push_back({cost(a, r_.vectors[j]), i, j});
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
    std::vector<std::optional<std::size_t>> to(a_.vectors.size());
    std::vector<bool> taken(r_.vectors.size(), false);
    for (const Candidate& c : all) {
      if (to[c.a] || taken[c.r]) continue;
      to[c.a] = c.r;
      taken[c.r] = true;
    }
    return to;
  }

  void vectors() {
    std::vector<bool> used(r_.vectors.size(), false);
    const std::vector<std::optional<std::size_t>> matched = match_vectors();
    for (std::size_t i = 0; i < a_.vectors.size(); ++i) {
      const Eigenvector& a = a_.vectors[i];
      const std::optional<std::size_t> j = matched[i];
      if (j) used[*j] = true;
      const Eigenvector* r = j ? &r_.vectors[*j] : nullptr;
      const std::string block = "eigenvector of root " +
                                (a.root         ? text_of(*a.root)
                                 : r && r->root ? text_of(*r->root)
                                                : std::string("?")) +
                                suffix_;
      const std::string absent = r ? "" : " (the rerun has no such vector)";
      if (a.root) {
        c_.number(block, block + ", its root, real part" + absent, a.root->real,
                  r && r->root ? &r->root->real : nullptr);
        c_.number(block, block + ", its root, imaginary part" + absent, a.root->imag,
                  r && r->root ? &r->root->imag : nullptr);
        list_twins(*a.root, r);
      }
      entries(block, a, r);
    }
    conjugate_vector_twins(matched);
    std::string list;
    int lacking = 0;
    for (std::size_t j = 0; j < r_.vectors.size(); ++j) {
      if (used[j]) continue;
      ++lacking;
      if (r_.vectors[j].root) list += (list.empty() ? "" : ", ") + text_of(*r_.vectors[j].root);
    }
    if (lacking > 0)
      c_.missing("eigenvectors" + suffix_ + ": " + std::to_string(lacking) + " of the " +
                 std::to_string(r_.vectors.size()) + " printed by the rerun, of the roots " + list);
  }

  void entries(const std::string& block, const Eigenvector& a, const Eigenvector* r) {
    std::vector<Number> are, rre;
    for (const Pair& p : a.entries) are.push_back(p.real);
    std::vector<std::pair<int, int>> pairs;
    if (r) {
      for (const Pair& p : r->entries) rre.push_back(p.real);
      if (are.size() == rre.size())
        for (std::size_t k = 0; k < are.size(); ++k)
          pairs.emplace_back(static_cast<int>(k), static_cast<int>(k));
      else
        pairs = align(are, rre, c_.rtol());
    } else {
      for (std::size_t k = 0; k < are.size(); ++k) pairs.emplace_back(static_cast<int>(k), -1);
    }
    int lacking = 0;
    for (const auto& [i, j] : pairs) {
      if (i < 0) {
        ++lacking;
        continue;
      }
      const Pair& p = a.entries[static_cast<std::size_t>(i)];
      const Pair* q = j >= 0 ? &r->entries[static_cast<std::size_t>(j)] : nullptr;
      const std::string where = block + ", entry " + std::to_string(j >= 0 ? j + 1 : i + 1) +
                                (q   ? ""
                                 : r ? " (the rerun has no such entry)"
                                     : " (the rerun has no such vector)");
      c_.number(block, where + ", real part", p.real, q ? &q->real : nullptr);
      c_.number(block, where + ", imaginary part", p.imag, q ? &q->imag : nullptr);
    }
    if (lacking > 0 && r)
      c_.missing(block + ": " + std::to_string(lacking) + " of its " +
                 std::to_string(r->entries.size()) + " entries");
  }

  // A vector's heading prints its root again: it must agree with the same root in the list.
  void list_twins(const Pair& heading, const Eigenvector* r) {
    if (!r || !r->root) return;
    for (std::size_t i = 0; i < a_.eigenvalues.size() && i < root_of_.size(); ++i) {
      if (root_of_[i] < 0) continue;
      const Pair& listed = r_.eigenvalues[static_cast<std::size_t>(root_of_[i])];
      if (distance(z(listed), z(*r->root)) > 1e-6) continue;
      c_.twins(heading.real, a_.eigenvalues[i].real, +1);
      c_.twins(heading.imag, a_.eigenvalues[i].imag, +1);
      return;
    }
  }

  // Two archive vectors of conjugate roots: their entries are conjugates.
  void conjugate_vector_twins(const std::vector<std::optional<std::size_t>>& matched) {
    for (std::size_t p = 0; p < matched.size(); ++p)
      for (std::size_t q = p + 1; q < matched.size(); ++q) {
        if (!matched[p] || !matched[q]) continue;
        const Eigenvector& rp = r_.vectors[*matched[p]];
        const Eigenvector& rq = r_.vectors[*matched[q]];
        if (!rp.root || !rq.root || distance(z(*rp.root), std::conj(z(*rq.root))) > 1e-6) continue;
        const Eigenvector& ap = a_.vectors[p];
        const Eigenvector& aq = a_.vectors[q];
        if (ap.root && aq.root) {
          c_.twins(ap.root->real, aq.root->real, +1);
          c_.twins(ap.root->imag, aq.root->imag, -1);
        }
        if (ap.entries.size() != aq.entries.size()) continue;
        for (std::size_t k = 0; k < ap.entries.size(); ++k) {
          c_.twins(ap.entries[k].real, aq.entries[k].real, +1);
          c_.twins(ap.entries[k].imag, aq.entries[k].imag, -1);
        }
      }
  }

  Comparer& c_;
  const ResultsBlock& a_;
  const ResultsBlock& r_;
  std::string suffix_;
  std::vector<int> root_of_;  // archive root -> rerun root
};

// How well a rerun block explains an archive block: archive roots and vector headings
// with a rerun root within 1e-4.
int score(const ResultsBlock& a, const ResultsBlock& r) {
  int n = 0;
  auto near = [&](const Pair& p) {
    for (const Pair& q : r.eigenvalues)
      if (distance(z(p), z(q)) <= 1e-4) return true;
    for (const Eigenvector& v : r.vectors)
      if (v.root && distance(z(p), z(*v.root)) <= 1e-4) return true;
    return false;
  };
  for (const Pair& p : a.eigenvalues) n += near(p);
  for (const Eigenvector& v : a.vectors) n += v.root && near(*v.root);
  return n;
}

}  // namespace

void compare_results(Comparer& c, const Listing& archive, const Listing& rerun) {
  static const ResultsBlock none;
  const bool several = archive.results.size() > 1 || rerun.results.size() > 1;
  std::vector<bool> used(rerun.results.size(), false);
  for (std::size_t k = 0; k < archive.results.size(); ++k) {
    const ResultsBlock& a = archive.results[k];
    const std::optional<std::size_t> best =
        best_unused(used, [&](std::size_t j) { return score(a, rerun.results[j]); });
    const std::string suffix =
        several ? " (results " + std::to_string(best ? *best + 1 : k + 1) + ")" : "";
    ResultsComparer(c, a, best ? rerun.results[*best] : none, suffix).run();
  }
  for (std::size_t j = 0; j < rerun.results.size(); ++j)
    if (!used[j])
      c.missing("the results" + (several ? " " + std::to_string(j + 1) : std::string()) +
                ": EIGENVALUES and the eigenvectors");
}

}  // namespace dynalist::archive::detail
