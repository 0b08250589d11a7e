// compare() on the report's scanned Table 9 and on scans simulated from the program's own
// listing: each kind of damage a scan does, and each kind of difference, at its place.
#include "archive/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scan_helpers.hpp"

namespace dynalist::archive {
namespace {

using namespace testing;

// The rerun: the program's listing of legacy/tvs14.deck (golden/regression, byte for byte
// what `dynalist run --reproducible` prints, the regression tests check).
const std::string& tvs14() {
  return cached_repo_file("golden/regression/tvs14.lst");
}
const Listing& rerun() {
  static const Listing l = read_listing(tvs14());
  return l;
}

Comparison against_rerun(const std::string& archive_text) {
  return compare(read_listing(archive_text), rerun(), {});
}

// The line of `text` (1-based) that holds `needle`, the k-th such line.
int line_of(const std::string& text, const std::string& needle, int k = 1) {
  const auto lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find(needle) != std::string::npos && --k == 0) return static_cast<int>(i) + 1;
  return 0;
}

std::string with_line_ends(const std::string& text, const std::string& end) {
  std::string t;
  for (const auto& l : split_lines(text)) t += l + end;
  return t;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(Compare, TheReportsScannedTable9AgainstTheRerun) {
  const Comparison c = against_rerun(repo_file("tests/data/archive/table9-scan.txt"));
  const BlockCounts t = c.total();
  // Every number of the scan: 16 roots, the vector's root and its 18 entries.
  EXPECT_EQ(t.compared, 16 * 2 + 2 + 18 * 2);
  EXPECT_EQ(t.repaired, 2);
  ASSERT_EQ(c.repairs.size(), 2u);
  EXPECT_EQ(c.repairs[0].archive.text, "-2,9197367E-01");
  EXPECT_EQ(c.repairs[0].archive.read_as, "-2.9197367E-01");
  EXPECT_EQ(c.repairs[1].archive.text, "1.000000CE+00");
  EXPECT_EQ(c.repairs[1].archive.read_as, "1.0000000E+00");
  ASSERT_EQ(c.differences.size(), 1u);
  const Finding& d = c.differences[0];
  EXPECT_EQ(d.archive.text, "-2.549456E+01");
  ASSERT_TRUE(d.rerun);
  EXPECT_EQ(d.rerun->text, "-2.549450E+01");
  EXPECT_EQ(d.archive.line, 8);
  EXPECT_EQ(d.block, "EIGENVALUES");
  EXPECT_EQ(d.where, "root 6, real part");
  EXPECT_TRUE(d.likely_transcription_error);
  EXPECT_NE(d.note.find("root 5, real part (line 7) prints -2.549450E+01"), std::string::npos)
      << d.note;
  // Entry 6's real part, -4.7715276E-02 against -4.7715270E-02: the report's last-digit noise.
  ASSERT_EQ(c.within_tolerance.size(), 1u);
  EXPECT_EQ(c.within_tolerance[0].archive.text, "-4.7715276E-02");
  // The scan holds Table 9 only.
  const std::string missing = [&] {
    std::string all;
    for (const auto& m : c.missing) all += m + "\n";
    return all;
  }();
  EXPECT_NE(missing.find("component 1.00"), std::string::npos) << missing;
  EXPECT_NE(missing.find("component 2.00"), std::string::npos) << missing;
  EXPECT_NE(missing.find("G, IARANG"), std::string::npos) << missing;
  EXPECT_NE(missing.find("15 of the 16"), std::string::npos) << missing;
}

TEST(Compare, TheListingAgainstItself) {
  const Comparison c = against_rerun(tvs14());
  const BlockCounts t = c.total();
  EXPECT_EQ(t.compared, t.identical);
  EXPECT_EQ(t.different, 0);
  EXPECT_TRUE(c.missing.empty());
  // 2 components (5 + 4*64 + 6, 5 + 4*4), NCOMP NROWG PRENAM, G 4x18, IARANG, 16 roots, 16
  // vectors of a root and 18 entries.
  EXPECT_EQ(t.compared, (5 + 4 * 64 + 6) + (5 + 4 * 4) + (2 + 3 + 72 + 18) + 32 + 16 * (2 + 36));
}

// Found by fuzz_archive: a damaged listing that repeats component blocks and matrix rows
// (component 2.00 twice, STIFF rows 3 and 4 again in a resumed block). Compared with itself,
// each block and each repeated row must pair with itself: the k-th row of a number with the
// k-th, a block with the one at its own place when the agreement ties.
TEST(Compare, ADamagedListingWithRepeatedBlocksAgainstItself) {
  const Listing l = read_listing(cached_repo_file("tests/data/archive/fuzz-repeated-blocks.lst"));
  const BlockCounts t = compare(l, l, {}).total();
  EXPECT_GT(t.compared, 400);
  EXPECT_EQ(t.different, 0);
  EXPECT_EQ(t.compared, t.identical);
}

// Each of a scan's harmless kinds of damage on its own: no difference, every number read.
TEST(Compare, SimulatedScansOfTheListingReadAsIt) {
  const int all = against_rerun(tvs14()).total().compared;
  const std::vector<std::pair<std::string, std::string>> scans = {
      {"carriage control stripped", strip_carriage_control(tvs14())},
      {"spacing collapsed", respace(tvs14(), " ")},
      {"tabs", respace(tvs14(), "\t")},
      {"page headers", with_page_furniture(tvs14(), 37)},
      {"all at once", with_page_furniture(respace(strip_carriage_control(tvs14()), "\t"), 23)},
      {"CRLF", with_line_ends(tvs14(), "\r\n")},
      {"CR", with_line_ends(tvs14(), "\r")},
  };
  for (const auto& [what, text] : scans) {
    SCOPED_TRACE(what);
    const Comparison c = against_rerun(text);
    EXPECT_EQ(c.total().compared, all);
    EXPECT_EQ(c.total().different, 0);
    EXPECT_EQ(c.total().repaired, 0);
    EXPECT_TRUE(c.missing.empty());
  }
}

TEST(Compare, OcrConfusionsAreRepairsNotDifferences) {
  std::string text = tvs14();
  text = replaced(text, "  5.00000E+05-6.00000E+06", "  5,00000E+05-6.0OOOOE+06");  // STIFF row 1
  text = replaced(text, "   7.3566261E-01 -2.9197367E-01", "   7.3566261E-Ol -2.9l97367E-01");
  text = replaced(text, "  -5.257744E+01 -6.867808E+01", "  -5.257744E+01 -6.867808E+C1");
  const Comparison c = against_rerun(text);
  EXPECT_EQ(c.total().different, 0);
  EXPECT_EQ(c.total().repaired, 5);
  ASSERT_EQ(c.repairs.size(), 5u);
  EXPECT_EQ(c.repairs[0].archive.text, "5,00000E+05");
  EXPECT_EQ(c.repairs[0].where, "STIFF of component 1.00, row 1, column 1");
  EXPECT_EQ(c.repairs[1].archive.read_as, "-6.00000E+06");
  EXPECT_EQ(c.repairs[2].where, "root 3, imaginary part");
}

struct OneChange {
  const char* what;
  const char* from;  // unique in the listing
  const char* to;
  const char* where;
  bool likely;         // the archive prints the same quantity right elsewhere
  const char* needle;  // what the changed line holds
};

TEST(Compare, AChangedDigitIsOneDifferenceAtItsPlace) {
  const std::vector<OneChange> changes = {
      {"a matrix", "  2.82000E+05 3.00000E+07          0.-3.00000E+07",
       "  2.82000E+05 3.00000E+07          0.-3.10000E+07",
       "STIFF of component 1.00, row 2, column 4", false, "-3.10000E+07"},
      {"a root", "  -2.549450E+01  7.881063E+01", "  -2.549460E+01  7.881063E+01",
       "root 6, real part", true, "-2.549460E+01"},
      {"a vector", "  -4.7715270E-02 -1.1757323E-02", "  -4.7715270E-02 -1.1857323E-02",
       "eigenvector of root -5.2579332E+01 -6.8707127E+01, entry 6, imaginary part", true,
       "-1.1857323E-02"},
      {"a root heading", "ROOT -5.2579332E+01 -6.8707127E+01", "ROOT -5.2579332E+01 -6.9707127E+01",
       "eigenvector of root -5.2579332E+01 -6.9707127E+01, its root, imaginary part", true,
       "-6.9707127E+01"},
      {"G", "0COLUMN   10\n -4.15000E+01", "0COLUMN   10\n -4.25000E+01", "G, column 10, row 1",
       false, "-4.25000E+01"},
      {"IARANG", "    13   14   15   16   17   18", "    13   14   15   16   71   18",
       "IARANG, entry 17", false, "   71"},
      {"NJ", "(NJ) =    8", "(NJ) =    9", "NJ of component 1.00", false, "(NJ) =    9"},
  };
  for (const OneChange& ch : changes) {
    SCOPED_TRACE(ch.what);
    const std::string text = replaced(tvs14(), ch.from, ch.to);
    const Comparison c = against_rerun(text);
    ASSERT_EQ(c.differences.size(), 1u);
    const Finding& d = c.differences[0];
    EXPECT_EQ(d.where, ch.where);
    EXPECT_EQ(d.likely_transcription_error, ch.likely) << d.note;
    EXPECT_EQ(d.archive.line, line_of(text, ch.needle));
    EXPECT_EQ(c.total().compared, against_rerun(tvs14()).total().compared);
  }
}

TEST(Compare, ConjugateOrderAndVectorOrderCarryNoMeaning) {
  // Swap the two lines of every conjugate pair in the list, and the first two vectors.
  std::vector<std::string> lines = split_lines(tvs14());
  const auto first = std::find(lines.begin(), lines.end(), "1EIGENVALUES");
  ASSERT_NE(first, lines.end());
  for (auto it = first + 1; it + 1 < first + 17; it += 2) std::iter_swap(it, it + 1);
  const auto v1 = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.starts_with("0TRANSFORMED EIGENVECTOR");
  });
  std::rotate(v1, v1 + 20, v1 + 40);  // each vector block is 20 lines
  const Comparison c = against_rerun(join_lines(lines));
  EXPECT_EQ(c.total().different, 0);
  EXPECT_EQ(c.total().compared, against_rerun(tvs14()).total().compared);
}

TEST(Compare, APartialArchiveSaysWhatItLacks) {
  // Only the body's segment-1 block (Table 6), and of it only AMASS and DAMP.
  const std::vector<std::string> lines = split_lines(tvs14());
  const auto from =
      std::find(lines.begin(), lines.end(), "1THE FOLLOWING INFORMATION IS FOR COMPONENT  2.00");
  ASSERT_NE(from, lines.end());
  const auto to = std::find(from, lines.end(), "0THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.");
  const Comparison c = against_rerun(join_lines({from, to}));
  EXPECT_EQ(c.total().different, 0);
  EXPECT_EQ(c.total().compared, 5 + 2 * 4);
  std::string missing;
  for (const auto& m : c.missing) missing += m + "\n";
  EXPECT_NE(missing.find("component 1.00: its whole segment-1 block"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("STIFF of component 2.00"), std::string::npos) << missing;
  EXPECT_NE(missing.find("PHI of component 2.00"), std::string::npos) << missing;
  EXPECT_NE(missing.find("EIGENVALUES"), std::string::npos) << missing;
}

TEST(Compare, ALostValueIsMissingNotAShift) {
  // STIFF row 3 of the truck with its third value (1.01750E+06) lost.
  const std::string text =
      replaced(tvs14(), " -5.00000E+05          0. 1.01750E+06", " -5.00000E+05          0.");
  const Comparison c = against_rerun(text);
  EXPECT_EQ(c.total().different, 0);
  ASSERT_FALSE(c.missing.empty());
  EXPECT_EQ(c.missing[0], "STIFF of component 1.00, row 3: 1 of 8 values");
}

TEST(Compare, AValueAddedIsADifferenceNotAShift) {
  // STIFF row 2 with a value put in after its fourth: the rows after it stay in place.
  const std::string text = replaced(tvs14(), "          0.-3.00000E+07          0.",
                                    "          0.-3.00000E+07 9.90000E+00          0.");
  const Comparison c = against_rerun(text);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].archive.text, "9.90000E+00");
  EXPECT_FALSE(c.differences[0].rerun);
  EXPECT_EQ(c.differences[0].where,
            "STIFF of component 1.00, row 2, column 5 (the rerun has no such value)");
}

TEST(Compare, RowsWhoseRowLinesWereLostAreCutByNj) {
  // The truck's AMASS without its ROW lines 3-8: rows 2-8 run together.
  std::vector<std::string> lines = split_lines(tvs14());
  const auto from =
      std::find(lines.begin(), lines.end(), "0THE MASS MATRIX (AMASS) LISTED BY ROWS.");
  ASSERT_NE(from, lines.end());
  for (int row = 3; row <= 8; ++row) {
    const auto it = std::find(from, lines.end(), "0ROW    " + std::to_string(row));
    ASSERT_NE(it, lines.end());
    lines.erase(it);
  }
  const Comparison c = against_rerun(join_lines(lines));
  EXPECT_EQ(c.total().different, 0);
  EXPECT_TRUE(c.missing.empty());
}

TEST(Compare, ToleranceIsRelative) {
  Number a{"1.0000000E+00", "1.0000000E+00", 1.0, 1};
  Number b{"1.0000009E+00", "1.0000009E+00", 1.0000009, 1};
  Number c{"1.0000011E+00", "1.0000011E+00", 1.0000011, 1};
  double rel = 0;
  EXPECT_EQ(classify(a, a, 1e-6, &rel), Verdict::identical);
  EXPECT_EQ(classify(a, b, 1e-6, &rel), Verdict::within_tolerance);
  EXPECT_NEAR(rel, 9e-7 / 1.0000009, 1e-12);
  EXPECT_EQ(classify(a, c, 1e-6, &rel), Verdict::different);
  EXPECT_EQ(classify(a, c, 2e-6, &rel), Verdict::within_tolerance);
  Number zero{"0.", "0.", 0.0, 1}, zero2{"0.0000000E+00", "0.0000000E+00", 0.0, 1};
  EXPECT_EQ(classify(zero, zero2, 0.0, &rel), Verdict::within_tolerance);
  Number nan{"I", "I", std::nan(""), 1};
  EXPECT_EQ(classify(nan, nan, 1e-6, &rel), Verdict::identical);
  EXPECT_EQ(classify(nan, a, 1e-6, &rel), Verdict::different);
}

}  // namespace
}  // namespace dynalist::archive
