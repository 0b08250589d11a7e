// The comparison engine behind compare() (internal to the archive module): it records each
// archive number against its rerun counterpart, the counts of each block, the repairs,
// what the archive lacks, and the pairs of archive numbers that must agree with each other
// (a conjugate pair's real parts, a root printed in the list and over its vector), from
// which a difference is judged a likely transcription error at the end.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "archive/compare.hpp"

namespace dynalist::archive::detail {

class Comparer {
 public:
  explicit Comparer(double rtol) { out_.rtol = rtol; }

  // One archive number against its rerun counterpart (null: the rerun has none there).
  void number(const std::string& block, const std::string& where, const Number& archive,
              const Number* rerun);
  // Two sequences (a matrix row, a column of G, a list): position by position when they
  // are as long, else aligned so that a number lost or added by the scan shifts nothing.
  // `where_of(k)` names the k-th (1-based) place of the rerun's sequence.
  template <class WhereOf>
  void sequence(const std::string& block, const std::vector<Number>& archive,
                const std::vector<Number>* rerun, const std::string& missing_prefix,
                WhereOf where_of);
  // Every number of an archive block the rerun does not have.
  void extra(const std::string& block, const std::string& where, const Number& archive) {
    number(block, where, archive, nullptr);
  }
  void missing(std::string what) { out_.missing.push_back(std::move(what)); }
  void note(std::string what) { out_.notes.push_back(std::move(what)); }
  // a and sign*b print the same quantity (a conjugate's real part: sign +1; its imaginary
  // part: sign -1).
  void twins(const Number& a, const Number& b, int sign);

  bool agree(double a, double b, double slack) const;
  double rtol() const { return out_.rtol; }

  Comparison finish();

 private:
  struct Twin {
    const Number* other;
    int sign;
  };
  BlockCounts& counts(const std::string& block);
  void judge_transcription_errors();

  Comparison out_;
  std::map<const Number*, std::vector<Twin>> twins_;
  std::map<const Number*, std::string> where_;  // every archive number compared
  std::vector<const Number*> different_;        // out_.differences' archive numbers
};

// The unused candidate (0..n-1) with the highest score, the first on a tie, marked used;
// nothing if none is left.
template <class Score>
std::optional<std::size_t> best_unused(std::vector<bool>& used, Score score) {
  std::optional<std::size_t> best;
  int best_score = -1;
  for (std::size_t q = 0; q < used.size(); ++q) {
    if (used[q]) continue;
    const int s = score(q);
    if (s > best_score) {
      best_score = s;
      best = q;
    }
  }
  if (best) used[*best] = true;
  return best;
}

// Indices of an alignment of two sequences: (i, j), (i, -1) archive only, (-1, j) rerun only.
std::vector<std::pair<int, int>> align(const std::vector<Number>& a, const std::vector<Number>& b,
                                       double rtol);

// The blocks of the two listings: components, synthesis, results (compare_results.cpp).
void compare_components(Comparer& c, const Listing& archive, const Listing& rerun);
void compare_syntheses(Comparer& c, const Listing& archive, const Listing& rerun);
void compare_results(Comparer& c, const Listing& archive, const Listing& rerun);

template <class WhereOf>
void Comparer::sequence(const std::string& block, const std::vector<Number>& archive,
                        const std::vector<Number>* rerun, const std::string& missing_prefix,
                        WhereOf where_of) {
  if (!rerun) {
    for (std::size_t k = 0; k < archive.size(); ++k)
      extra(block, where_of(static_cast<int>(k) + 1), archive[k]);
    return;
  }
  std::vector<std::pair<int, int>> pairs;
  if (archive.size() == rerun->size()) {
    for (std::size_t k = 0; k < archive.size(); ++k)
      pairs.emplace_back(static_cast<int>(k), static_cast<int>(k));
  } else {
    pairs = align(archive, *rerun, out_.rtol);
  }
  int lacking = 0;
  for (const auto& [i, j] : pairs) {
    if (i < 0) {
      ++lacking;
      continue;
    }
    const auto ui = static_cast<std::size_t>(i);
    if (j < 0)
      extra(block, where_of(static_cast<int>(ui) + 1) + " (the rerun has no such value)",
            archive[ui]);
    else
      number(block, where_of(j + 1), archive[ui], &(*rerun)[static_cast<std::size_t>(j)]);
  }
  if (lacking > 0)
    missing(missing_prefix + ": " + std::to_string(lacking) + " of " +
            std::to_string(rerun->size()) + " values");
}

}  // namespace dynalist::archive::detail
