// The report's tables reproduced by running legacy/tvs14.deck through the whole program:
// the blocks of Tables 2-7 and 9 byte for byte against golden/ (written from the report's
// transcription), and Table 9's printed eigenvector within 1e-7.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

#include "process.hpp"

namespace dynalist::testing {
namespace {

class Tvs14Listing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("tvs14-listing");
    auto deck = source_dir() / "legacy" / "tvs14.deck";
    result_ = new ProcessResult(run_dynalist("run --reproducible --tape-dir '" +
                                                 (dir_->path / "tapes").string() + "' '" +
                                                 deck.string() + "'",
                                             dir_->path));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }

  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }

  // The listing's lines from the first line equal to `first`, as many as the golden has.
  static std::string block_like(const std::string& golden) {
    auto want = lines(golden);
    auto have = lines(result_->out);
    for (std::size_t i = 0; i < have.size(); ++i) {
      if (have[i] != want.front()) continue;
      std::string block;
      for (std::size_t k = 0; k < want.size() && i + k < have.size(); ++k) block += have[i + k] + "\n";
      return block;
    }
    return "(no line '" + want.front() + "' in the listing)\n";
  }

  static TempDir* dir_;
  static ProcessResult* result_;
};
TempDir* Tvs14Listing::dir_ = nullptr;
ProcessResult* Tvs14Listing::result_ = nullptr;

TEST_F(Tvs14Listing, RunsCleanly) {
  EXPECT_EQ(result_->status, 0) << result_->err;
}

TEST_F(Tvs14Listing, TruckBlockIsTables2To5) {
  auto golden = read_text(source_dir() / "golden" / "tvs14-component-1.lst");
  EXPECT_EQ(block_like(golden), golden);
}

TEST_F(Tvs14Listing, BodyBlockIsTable6) {
  auto golden = read_text(source_dir() / "golden" / "tvs14-component-2.lst");
  EXPECT_EQ(block_like(golden), golden);
}

TEST_F(Tvs14Listing, ConstraintBlockIsTable7) {
  auto golden = read_text(source_dir() / "golden" / "tvs14-table7.lst");
  EXPECT_EQ(block_like(golden), golden);
}

TEST_F(Tvs14Listing, EigenvaluesAreTable9) {
  auto golden = read_text(source_dir() / "golden" / "tvs14-table9-eigenvalues.lst");
  EXPECT_EQ(block_like(golden), golden);
}

// Table 9's eigenvector: parse the printed block and compare the normalised vector with the
// golden transcription within 1e-7 (METHOD.md: 32 of 36 numbers to the last digit, four in the
// nearly degenerate front truck to 6 units of the eighth).
TEST_F(Tvs14Listing, EigenvectorIsTable9WithinTolerance) {
  auto golden = lines(read_text(source_dir() / "golden" / "tvs14-table9-root1.lst"));
  auto have = lines(result_->out);
  ASSERT_GE(golden.size(), 3u);
  std::size_t start = have.size();
  for (std::size_t i = 0; i < have.size(); ++i) {
    if (have[i] == golden.front()) {
      start = i;
      break;
    }
  }
  ASSERT_LT(start, have.size()) << "no line '" << golden.front() << "'";
  ASSERT_LE(start + golden.size(), have.size());
  int compared = 0;
  for (std::size_t k = 2; k < golden.size(); ++k) {
    std::istringstream g(golden[k]), h(have[start + k]);
    double gr = 0, gi = 0, hr = 0, hi = 0;
    ASSERT_TRUE(g >> gr >> gi) << golden[k];
    ASSERT_TRUE(h >> hr >> hi) << have[start + k];
    EXPECT_NEAR(hr, gr, 1e-7) << "coordinate " << k - 1;
    EXPECT_NEAR(hi, gi, 1e-7) << "coordinate " << k - 1;
    ++compared;
  }
  EXPECT_EQ(compared, 18);
}

}  // namespace
}  // namespace dynalist::testing
