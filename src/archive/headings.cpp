// The heading table and its matcher: a banded edit distance (Ukkonen's cut-off) between a
// heading's letters and the letters of the words that follow, which gives up as soon as
// the band exceeds the allowed distance, so that trying every word of a long listing is
// cheap.
#include "archive/headings.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>

namespace dynalist::archive {

namespace {

struct Known {
  Heading kind;
  std::string_view letters;
  bool line_start_only;
};

constexpr std::array<Known, 21> kHeadings = {{
    {Heading::component, "THEFOLLOWINGINFORMATIONISFORCOMPONENT", false},
    {Heading::synthesis, "THEFOLLOWINGINFORMATIONISFORTHESYNTHESISSEGMENT", false},
    {Heading::nj, "THETOTALNUMBEROFCOORDINATESNJ", false},
    {Heading::ncon, "THENUMBEROFCONSTRAINEDCOORDINATESNCON", false},
    {Heading::nrigs, "THENUMBEROFRIGIDBODYCOORDINATESNRIGS", false},
    {Heading::nfree, "THENUMBEROFFREECOORDINATESNFREE", false},
    {Heading::amass, "THEMASSMATRIXAMASSLISTEDBYROWS", false},
    {Heading::damp, "THEDAMPINGMATRIXDAMPLISTEDBYROWS", false},
    {Heading::stiff, "THESTIFFNESSMATRIXSTIFFLISTEDBYROWS", false},
    {Heading::phi,
     "THEMATRIXRELATINGTHERIGIDBODYCONSTRAINEDANDFREECOORDINATESTOTHEORIGINALCOMPONENT"
     "COORDINATESMATRIXPHI",
     false},
    {Heading::free_coordinates, "THEFREECOORDINATESARE", false},
    {Heading::ncomp, "THENUMBEROFCOMPONENTSINTHESYSTEMNCOMP", false},
    {Heading::nrowg, "THENUMBEROFCONSTRAINTEQUATIONSNROWG", false},
    {Heading::prenam, "THECOMPONENTSAREPRENAM", false},
    {Heading::g, "THEMATRIXOFCONSTRAINTSMATRIXG", false},
    {Heading::iarang, "THECOORDINATESARETOBEREARRANGEDTOTHEFOLLOWINGORDER", false},
    {Heading::eigenvalues, "EIGENVALUES", true},
    {Heading::eigenvector, "TRANSFORMEDEIGENVECTORFORROOT", false},
    {Heading::other, "DAYFILE", true},
    {Heading::other, "CARDIMAGESOFTHEINPUTDECK", false},
    {Heading::other, "INTERMEDIATEOUTPUTIFOUT", false},
}};

int allowed_distance(std::size_t letters) {
  return std::max(1, static_cast<int>(letters / 8));
}

bool word_ends_letters(std::string_view word) {
  // A word that reads as a number (or starts one) ends a heading: "(NJ) =    8".
  return !word.empty() && (std::isdigit(static_cast<unsigned char>(word[0])) ||
                           ((word[0] == '-' || word[0] == '.') && word.size() > 1 &&
                            std::isdigit(static_cast<unsigned char>(word[1]))));
}

}  // namespace

std::string heading_letters(std::string_view word) {
  std::string out;
  for (char c : word) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c == '0') c = 'O';
    if (c == '1') c = 'I';
    if (c >= 'A' && c <= 'Z') out.push_back(c);
  }
  return out;
}

std::optional<int> prefix_distance(std::string_view pattern, std::string_view text,
                                   int max_distance, std::size_t* end) {
  const int n = static_cast<int>(pattern.size());
  const int m = static_cast<int>(text.size());
  const int big = std::numeric_limits<int>::max() / 2;
  std::vector<int> prev(static_cast<std::size_t>(m + 1), big), cur(prev.size(), big);
  for (int j = 0; j <= std::min(m, max_distance); ++j) prev[static_cast<std::size_t>(j)] = j;
  for (int i = 1; i <= n; ++i) {
    std::fill(cur.begin(), cur.end(), big);
    const int lo = std::max(0, i - max_distance), hi = std::min(m, i + max_distance);
    int row_min = big;
    for (int j = lo; j <= hi; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      int best = j == 0 ? i : big;
      if (j > 0) {
        best =
            std::min(best, prev[uj - 1] +
                               (pattern[static_cast<std::size_t>(i - 1)] == text[uj - 1] ? 0 : 1));
        best = std::min(best, cur[uj - 1] + 1);
      }
      best = std::min(best, prev[uj] + 1);
      cur[uj] = best;
      row_min = std::min(row_min, best);
    }
    if (row_min > max_distance) return std::nullopt;
    std::swap(prev, cur);
  }
  int best = big, best_end = 0;
  for (int j = std::max(0, n - max_distance); j <= std::min(m, n + max_distance); ++j)
    if (prev[static_cast<std::size_t>(j)] < best) {
      best = prev[static_cast<std::size_t>(j)];
      best_end = j;
    }
  if (best > max_distance) return std::nullopt;
  if (end) *end = static_cast<std::size_t>(best_end);
  return best;
}

std::optional<HeadingMatch> match_heading(const std::vector<std::string_view>& words,
                                          bool line_start) {
  // The letters of the words that follow, up to the longest heading and its slack, and
  // the word each letter came from.
  std::size_t longest = 0;
  for (const Known& k : kHeadings) longest = std::max(longest, k.letters.size());
  const std::size_t wanted = longest + static_cast<std::size_t>(allowed_distance(longest));
  std::string letters;
  std::vector<std::size_t> word_of;
  for (std::size_t w = 0; w < words.size() && letters.size() < wanted; ++w) {
    if (w > 0 && word_ends_letters(words[w])) break;
    const std::string l = heading_letters(words[w]);
    if (w == 0 && l.empty()) return std::nullopt;
    letters += l;
    word_of.insert(word_of.end(), l.size(), w);
  }
  std::optional<HeadingMatch> best;
  double best_ratio = 2.0;
  for (const Known& k : kHeadings) {
    if (k.line_start_only && !line_start) continue;
    const int allowed = allowed_distance(k.letters.size());
    std::size_t used = 0;
    const auto d = prefix_distance(k.letters, letters, allowed, &used);
    if (!d) continue;
    const double ratio = static_cast<double>(*d) / static_cast<double>(k.letters.size());
    if (ratio >= best_ratio) continue;
    best_ratio = ratio;
    // The words it covers: those that hold the letters it matched (the last one whole).
    best = HeadingMatch{k.kind, used == 0 ? 1 : word_of[used - 1] + 1};
  }
  return best;
}

}  // namespace dynalist::archive
