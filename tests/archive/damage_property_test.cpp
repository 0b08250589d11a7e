// The property behind compare: the program's own listing, damaged at random the harmless
// ways a scan damages a listing (carriage control lost on some lines, spacing collapsed or
// turned into tabs, page numbers, running headers and blank lines put in), compares with
// the listing with no difference and every number read; and with one digit of one number
// changed besides, with exactly that one difference, at that line and with that text.
// Seeded, so that a failure replays.
#include <gtest/gtest.h>

#include <set>

#include "archive/compare.hpp"
#include "scan_helpers.hpp"

namespace dynalist::archive {
namespace {

using namespace testing;

struct Source {
  const char* file;
};

class Damage : public ::testing::TestWithParam<Source> {
 protected:
  void SetUp() override {
    text_ = repo_file(GetParam().file);
    rerun_ = read_listing(text_);
    all_ = compare(rerun_, rerun_, {}).total().compared;
    ASSERT_GT(all_, 0);
  }

  // One harmless damage of each line, at random.
  std::string damaged(std::mt19937& rng) const {
    std::vector<std::string> out;
    std::uniform_int_distribution<int> pick(0, 99);
    int page = 1;
    for (std::string line : split_lines(text_)) {
      if (pick(rng) < 30 && !line.empty()) line.erase(0, 1);  // carriage control lost
      const int space = pick(rng);
      if (space < 25)
        line = respace(line, " ");
      else if (space < 45)
        line = respace(line, "\t");
      else if (space < 55)
        line = respace(line, "  \t ");
      if (pick(rng) < 4) {  // a page break: its number, a running header, blank lines
        out.push_back("");
        out.push_back("- " + std::to_string(++page) + " -");
        if (pick(rng) < 50) out.push_back("TABLE 7 (CONTINUED)");
        out.push_back("");
      }
      if (pick(rng) < 5) out.push_back("");
      out.push_back(line);
    }
    return join_lines(out);
  }

  std::string text_;
  Listing rerun_;
  int all_ = 0;
};

TEST_P(Damage, HarmlessDamageGivesNoDifference) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const Comparison c = compare(read_listing(damaged(rng)), rerun_, {});
    EXPECT_EQ(c.total().compared, all_);
    EXPECT_EQ(c.total().different, 0);
    EXPECT_TRUE(c.missing.empty());
  }
}

TEST_P(Damage, OneChangedDigitGivesExactlyThatDifference) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::vector<std::string> lines = split_lines(damaged(rng));
    // The numbers compare reads from that text: the lines they are on.
    const Listing archive = read_listing(join_lines(lines));
    const Comparison clean = compare(archive, rerun_, {});
    ASSERT_EQ(clean.total().different, 0);
    std::set<int> block_lines;
    auto add = [&](const Number& n) { block_lines.insert(n.line); };
    for (const ComponentBlock& cb : archive.components) {
      for (const Matrix* m : {&cb.amass, &cb.damp, &cb.stiff, &cb.phi})
        for (const Row& r : m->rows)
          for (const Number& n : r.values) add(n);
    }
    for (const SynthesisBlock& s : archive.syntheses)
      for (const Row& r : s.g.rows)
        for (const Number& n : r.values) add(n);
    for (const ResultsBlock& r : archive.results) {
      for (const Pair& p : r.eigenvalues) add(p.real);
      for (const Eigenvector& v : r.vectors) {
        if (v.root) add(v.root->real);
        for (const Pair& p : v.entries) add(p.real);
      }
    }
    ASSERT_FALSE(block_lines.empty());
    // One number of one of those lines (a matrix row, G, a root, a vector's heading or an
    // entry), its first digit changed.
    std::vector<int> choices(block_lines.begin(), block_lines.end());
    const int line =
        choices[std::uniform_int_distribution<std::size_t>(0, choices.size() - 1)(rng)];
    std::string& text = lines[static_cast<std::size_t>(line - 1)];
    const std::vector<NumberPlace> numbers = numbers_on(text, static_cast<std::size_t>(line - 1));
    ASSERT_FALSE(numbers.empty());
    const NumberPlace& n =
        numbers[std::uniform_int_distribution<std::size_t>(0, numbers.size() - 1)(rng)];
    const std::string changed = first_digit_changed(n.text);
    text.replace(n.begin, n.text.size(), changed);
    const Comparison c = compare(read_listing(join_lines(lines)), rerun_, {});
    ASSERT_EQ(c.differences.size(), 1u) << "line " << line << ": " << n.text << " -> " << changed;
    EXPECT_EQ(c.differences[0].archive.line, line);
    EXPECT_EQ(c.differences[0].archive.text, changed);
    EXPECT_EQ(c.total().compared, all_);
  }
}

std::string source_name(const ::testing::TestParamInfo<Source>& p) {
  return std::string(p.param.file).find("tvs14") != std::string::npos ? "tvs14" : "table8";
}

INSTANTIATE_TEST_SUITE_P(Listings, Damage,
                         ::testing::Values(Source{"golden/regression/tvs14.lst"},
                                           Source{"golden/regression/table8-two-axle.lst"}),
                         source_name);

}  // namespace
}  // namespace dynalist::archive
