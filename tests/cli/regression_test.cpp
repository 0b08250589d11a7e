// Full-run regression goldens: the whole listing of legacy/tvs14.deck and
// legacy/table8-two-axle.deck with --reproducible (fixed date, CPU 0.000). These are the
// program's own listings, saved after the report's blocks (golden/*.lst) matched; a change
// to one is a commit that explains itself (golden/regression/README.md).
#include <gtest/gtest.h>

#include "process.hpp"

namespace dynalist::testing {
namespace {

void expect_listing_matches(const std::string& deck) {
  TempDir dir("regression-" + deck);
  auto r = run_dynalist("run --reproducible --tape-dir '" + (dir.path / "tapes").string() + "' '" +
                            (source_dir() / "legacy" / (deck + ".deck")).string() + "'",
                        dir.path);
  ASSERT_EQ(r.status, 0) << r.err;
  auto golden = read_text(source_dir() / "golden" / "regression" / (deck + ".lst"));
  ASSERT_FALSE(golden.empty());
  EXPECT_EQ(r.out, golden);
}

TEST(Regression, Tvs14FullListing) { expect_listing_matches("tvs14"); }
TEST(Regression, Table8FullListing) { expect_listing_matches("table8-two-axle"); }

}  // namespace
}  // namespace dynalist::testing
