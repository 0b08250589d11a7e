// The comparison's core: classifying a number, the counts, the repairs, the alignment of
// two sequences, and the transcription-error judgement once every number is compared.
#include "archive/compare.hpp"

#include <algorithm>
#include <cmath>

#include "archive/comparer.hpp"
#include "archive/number_text.hpp"

namespace dynalist::archive {

Verdict classify(const Number& archive, const Number& rerun, double rtol, double* relative) {
  if (relative) *relative = 0.0;
  if (archive.read_as == rerun.read_as) return Verdict::identical;
  const double a = archive.value, b = rerun.value;
  if (!std::isfinite(a) || !std::isfinite(b)) return Verdict::different;
  const double diff = std::fabs(a - b), scale = std::max(std::fabs(a), std::fabs(b));
  if (relative) *relative = scale > 0.0 ? diff / scale : 0.0;
  return diff <= rtol * scale ? Verdict::within_tolerance : Verdict::different;
}

BlockCounts Comparison::total() const {
  BlockCounts t;
  t.block = "total";
  for (const BlockCounts& b : blocks) {
    t.compared += b.compared;
    t.identical += b.identical;
    t.within_tolerance += b.within_tolerance;
    t.different += b.different;
    t.repaired += b.repaired;
  }
  return t;
}

Comparison compare(const Listing& archive, const Listing& rerun, const CompareOptions& options) {
  detail::Comparer c(options.rtol);
  detail::compare_components(c, archive, rerun);
  detail::compare_syntheses(c, archive, rerun);
  detail::compare_results(c, archive, rerun);
  for (const Unpaired& u : archive.unpaired)
    c.note("line " + std::to_string(u.number.line) + ": '" + u.number.text + "' in " + u.block +
           " has no partner on its line (a real or imaginary part lost?); not compared");
  return c.finish();
}

namespace detail {

BlockCounts& Comparer::counts(const std::string& block) {
  for (BlockCounts& b : out_.blocks)
    if (b.block == block) return b;
  out_.blocks.push_back({});
  out_.blocks.back().block = block;
  return out_.blocks.back();
}

void Comparer::number(const std::string& block, const std::string& where, const Number& archive,
                      const Number* rerun) {
  BlockCounts& b = counts(block);
  ++b.compared;
  if (archive.repaired()) {
    ++b.repaired;
    out_.repairs.push_back({archive, where});
  }
  Finding f;
  f.block = block;
  f.where = where;
  f.archive = archive;
  if (rerun) {
    f.rerun = *rerun;
    f.verdict = classify(archive, *rerun, out_.rtol, &f.relative);
    where_[&archive] = where;
  }
  switch (f.verdict) {
    case Verdict::identical:
      ++b.identical;
      break;
    case Verdict::within_tolerance:
      ++b.within_tolerance;
      out_.within_tolerance.push_back(std::move(f));
      break;
    case Verdict::different:
      ++b.different;
      out_.differences.push_back(std::move(f));
      different_.push_back(&archive);
      break;
  }
}

void Comparer::twins(const Number& a, const Number& b, int sign) {
  twins_[&a].push_back({&b, sign});
  twins_[&b].push_back({&a, sign});
}

bool Comparer::agree(double a, double b, double slack) const {
  return std::fabs(a - b) <= out_.rtol * std::max(std::fabs(a), std::fabs(b)) + slack;
}

// A difference is a likely transcription error when the archive prints the same quantity
// elsewhere (a twin) with another value, and the rerun agrees with that other print.
void Comparer::judge_transcription_errors() {
  for (std::size_t k = 0; k < out_.differences.size(); ++k) {
    Finding& f = out_.differences[k];
    const Number* self = different_[k];
    if (!f.rerun) continue;
    const auto it = twins_.find(self);
    if (it == twins_.end()) continue;
    for (const Twin& t : it->second) {
      const double other = t.sign * t.other->value;
      const double slack = half_unit(self->read_as) + half_unit(t.other->read_as);
      const double slack_rerun = half_unit(f.rerun->read_as) + half_unit(t.other->read_as);
      if (agree(self->value, other, slack) || !agree(f.rerun->value, other, slack_rerun)) continue;
      f.likely_transcription_error = true;
      const auto w = where_.find(t.other);
      f.note = "the archive disagrees with itself: " +
               (w != where_.end() ? w->second : std::string("its other print")) + " (line " +
               std::to_string(t.other->line) + ") prints " + t.other->text +
               (t.sign < 0 ? " (its sign turned)" : "") + ", as the rerun does";
      break;
    }
  }
}

Comparison Comparer::finish() {
  judge_transcription_errors();
  return std::move(out_);
}

// Needleman-Wunsch with unit costs: a pair that agrees costs nothing, one that does not
// costs 1, a number on one side only costs 1. Ties keep pairs over gaps, so that a
// changed digit stays a difference at its place.
std::vector<std::pair<int, int>> align(const std::vector<Number>& a, const std::vector<Number>& b,
                                       double rtol) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> cost(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) cost[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) cost[0][j] = static_cast<int>(j);
  auto mismatch = [&](std::size_t i, std::size_t j) {
    return classify(a[i], b[j], rtol, nullptr) == Verdict::different ? 1 : 0;
  };
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j)
      cost[i][j] = std::min(
          {cost[i - 1][j - 1] + mismatch(i - 1, j - 1), cost[i - 1][j] + 1, cost[i][j - 1] + 1});
  std::vector<std::pair<int, int>> out;
  std::size_t i = n, j = m;
  while (i > 0 || j > 0) {
    if (i > 0 && j > 0 && cost[i][j] == cost[i - 1][j - 1] + mismatch(i - 1, j - 1)) {
      out.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1));
      --i;
      --j;
    } else if (i > 0 && cost[i][j] == cost[i - 1][j] + 1) {
      out.emplace_back(static_cast<int>(i - 1), -1);
      --i;
    } else {
      out.emplace_back(-1, static_cast<int>(j - 1));
      --j;
    }
  }
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace detail
}  // namespace dynalist::archive
