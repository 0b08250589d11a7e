// The listing file of `dynalist run -o` is streamed as the job goes (issue 6: a 50-car train
// prints 1.26 million lines); it must be the very bytes standard output gets. And segment 3
// keeps A_s and B_s only for IFOUT=1, which still prints them with every root's residual.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

std::string run_listing(const fs::path& deck, const fs::path& dir, bool to_file) {
  const fs::path listing = dir / "listing.lst";
  auto r = run_dynalist("run --reproducible --tape-dir '" + (dir / "tapes").string() + "' '" +
                            deck.string() + "'" + (to_file ? " -o '" + listing.string() + "'" : ""),
                        dir);
  EXPECT_EQ(r.status, 0) << r.err;
  if (!to_file) return r.out;
  EXPECT_TRUE(r.out.empty());
  return read_text(listing);
}

TEST(StreamedListing, FileIsWhatStandardOutputGets) {
  for (const char* name : {"tvs14", "table8-two-axle"}) {
    TempDir dir(std::string("streamed-") + name);
    const fs::path deck = source_dir() / "legacy" / (std::string(name) + ".deck");
    const std::string golden =
        read_text(source_dir() / "golden" / "regression" / (std::string(name) + ".lst"));
    ASSERT_FALSE(golden.empty());
    EXPECT_EQ(run_listing(deck, dir.path, true), golden) << name;
    EXPECT_EQ(run_listing(deck, dir.path, false), golden) << name;
  }
}

// A deck that fails still gets its whole listing (card echo, error block, dayfile) in the file.
TEST(StreamedListing, FailedJobListingIsComplete) {
  TempDir dir("streamed-fail");
  std::string text = read_text(source_dir() / "legacy" / "tvs14.deck");
  const std::string from = "NCOMP=3";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "NCOMP=9");
  const fs::path deck = dir.path / "bad.deck";
  write_text(deck, text);
  const fs::path listing = dir.path / "bad.lst";
  auto r = run_dynalist("run --tape-dir '" + (dir.path / "t").string() + "' '" + deck.string() +
                            "' -o '" + listing.string() + "'",
                        dir.path);
  EXPECT_EQ(r.status, 2) << r.err;
  const std::string out = read_text(listing);
  EXPECT_NE(out.find("CARD IMAGES OF THE INPUT DECK"), std::string::npos);
  EXPECT_NE(out.find("JOB STOPPED AT CARD"), std::string::npos) << out;
  EXPECT_NE(out.find("1DAYFILE"), std::string::npos);
}

std::string with_synthesis_ifout(int ifout) {
  std::string text = read_text(source_dir() / "legacy" / "tvs14.deck");
  const std::string from = "IFOUT=0,NCOMP";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos)
    text.replace(at, from.size(), "IFOUT=" + std::to_string(ifout) + ",NCOMP");
  return text;
}

TEST(StreamedListing, IfoutOnePrintsTheSystemMatricesAndResiduals) {
  TempDir dir("ifout1");
  const fs::path deck = dir.path / "ifout1.deck";
  write_text(deck, with_synthesis_ifout(1));
  const std::string out = run_listing(deck, dir.path, true);
  EXPECT_NE(out.find("THE SYSTEM MATRIX AS (REAL FORM) LISTED BY ROWS."), std::string::npos);
  EXPECT_NE(out.find("THE SYSTEM MATRIX BS (REAL FORM) LISTED BY ROWS."), std::string::npos);
  const auto head = out.find("THE RESIDUAL OF EACH ROOT");
  ASSERT_NE(head, std::string::npos);
  // The 16 roots of Table 9, each with a residual at rounding level, not zero for all.
  std::istringstream lines(out.substr(head));
  std::string line;
  std::getline(lines, line);  // the title
  std::getline(lines, line);  // the column heads
  int roots = 0;
  double sum = 0.0;
  while (std::getline(lines, line) && roots < 16) {
    std::istringstream fields(line);
    int number = 0;
    double re = 0.0, im = 0.0, residual = -1.0;
    if (!(fields >> number >> re >> im >> residual)) break;
    ++roots;
    EXPECT_EQ(number, roots);
    EXPECT_GE(residual, 0.0) << line;
    EXPECT_LT(residual, 1e-12) << line;
    sum += residual;
  }
  EXPECT_EQ(roots, 16);
  EXPECT_GT(sum, 0.0);
}

TEST(StreamedListing, IfoutZeroPrintsNeither) {
  TempDir dir("ifout0");
  const fs::path deck = dir.path / "ifout0.deck";
  write_text(deck, with_synthesis_ifout(0));
  const std::string out = run_listing(deck, dir.path, true);
  EXPECT_EQ(out.find("THE SYSTEM MATRIX AS"), std::string::npos);
  EXPECT_EQ(out.find("THE RESIDUAL OF EACH ROOT"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::testing
