// The promises of `dynalist run` around failure: exit status 2 with FILE:CARD:COLUMN errors
// for a bad deck, an error block ending the listing, existing tapes left byte for byte as
// they were by a failing job, exit status 3 for the job card's time limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>

#include "process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

std::string tvs14_deck() { return read_text(source_dir() / "legacy" / "tvs14.deck"); }

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = read_text(e.path());
  return files;
}

TEST(RunErrors, DollarInColumnOneNamesCardAndColumn) {
  TempDir dir("run-errors");
  auto deck = dir.path / "bad.deck";
  write_text(deck, replace_once(tvs14_deck(), " $COMPO\n", "$COMPO\n"));
  auto r = run_dynalist("run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() + "'", dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(deck.string() + ":13:1: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("^"), std::string::npos);
  EXPECT_NE(r.out.find("JOB STOPPED"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir.path / "t" / "component-data.tape"));
}

TEST(RunErrors, MissingFileIsAnInputError) {
  TempDir dir("run-errors");
  auto r = run_dynalist("run '" + (dir.path / "nope.deck").string() + "'", dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.deck"), std::string::npos);
}

// A job that writes its component data file and then fails in segment 3 (PRENAM names a
// component that is not on the tape) leaves the earlier job's tapes untouched.
TEST(RunErrors, FailingJobLeavesEarlierTapesByteForByte) {
  TempDir dir("run-errors");
  auto tapes = dir.path / "tapes";
  auto good = run_dynalist("run '" + (source_dir() / "legacy" / "table8-two-axle.deck").string() +
                               "' --tape-dir '" + tapes.string() + "' -o /dev/null",
                           dir.path);
  ASSERT_EQ(good.status, 0) << good.err;
  auto before = snapshot(tapes);
  ASSERT_EQ(before.size(), 3u);  // the two tapes and tapes.lock

  auto deck = dir.path / "bad-prenam.deck";
  write_text(deck, replace_once(tvs14_deck(), "PRENAM(1)=1.00,2.00,1.00,", "PRENAM(1)=1.00,3.00,1.00,"));
  auto bad = run_dynalist("run '" + deck.string() + "' --tape-dir '" + tapes.string() + "'", dir.path);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find(deck.string() + ":50:"), std::string::npos) << bad.err;
  EXPECT_EQ(snapshot(tapes), before);
}

TEST(RunErrors, TimeLimitStopsTheJob) {
  TempDir dir("run-errors");
  auto deck = dir.path / "t0.deck";
  write_text(deck, replace_once(tvs14_deck(), "JOB,CM250000,T300,P6.", "JOB,CM250000,T0,P6."));
  auto r = run_dynalist("run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() + "'", dir.path);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.out.find("TIME LIMIT"), std::string::npos);
}

TEST(RunResults, JsonResultsHoldEveryRoot) {
  TempDir dir("run-results");
  auto out = dir.path / "roots.json";
  auto r = run_dynalist("run '" + (source_dir() / "legacy" / "tvs14.deck").string() + "' --tape-dir '" +
                            (dir.path / "t").string() + "' -o /dev/null --json '" + out.string() + "'",
                        dir.path);
  ASSERT_EQ(r.status, 0) << r.err;
  auto text = read_text(out);
  std::regex root("\"damping_ratio_report\"");
  auto n = std::distance(std::sregex_iterator(text.begin(), text.end(), root), std::sregex_iterator());
  EXPECT_EQ(n, 16);
  EXPECT_NE(text.find("\"syntheses\""), std::string::npos);
}

// The JSON model of a deck runs to the same roots as the deck.
TEST(RunJson, ConvertedModelGivesTheSameRoots) {
  TempDir dir("run-json");
  auto model = dir.path / "tvs14.json";
  auto deck = source_dir() / "legacy" / "tvs14.deck";
  auto c = run_dynalist("convert '" + deck.string() + "' -o '" + model.string() + "'", dir.path);
  ASSERT_EQ(c.status, 0) << c.err;
  auto from_deck = run_dynalist("run --reproducible '" + deck.string() + "' --tape-dir '" +
                                    (dir.path / "a").string() + "'",
                                dir.path);
  auto from_json = run_dynalist("run --reproducible '" + model.string() + "' --tape-dir '" +
                                    (dir.path / "b").string() + "'",
                                dir.path);
  ASSERT_EQ(from_deck.status, 0) << from_deck.err;
  ASSERT_EQ(from_json.status, 0) << from_json.err;
  auto eig = [](const std::string& listing) { return listing.substr(listing.find("1EIGENVALUES")); };
  EXPECT_EQ(eig(from_json.out), eig(from_deck.out));
}

// deck -> JSON -> deck -> JSON through the command line.
TEST(Convert, RoundTripThroughTheCommandLine) {
  TempDir dir("convert");
  for (const char* name : {"tvs14", "table8-two-axle", "fig1-two-mass", "fig3-three-body"}) {
    auto j1 = dir.path / (std::string(name) + "-1.json");
    auto d2 = dir.path / (std::string(name) + "-2.deck");
    auto j2 = dir.path / (std::string(name) + "-2.json");
    auto src = source_dir() / "legacy" / (std::string(name) + ".deck");
    ASSERT_EQ(run_dynalist("convert '" + src.string() + "' -o '" + j1.string() + "'", dir.path).status, 0);
    ASSERT_EQ(run_dynalist("convert '" + j1.string() + "' -o '" + d2.string() + "'", dir.path).status, 0);
    ASSERT_EQ(run_dynalist("convert '" + d2.string() + "' -o '" + j2.string() + "'", dir.path).status, 0);
    auto a = read_text(j1), b = read_text(j2);
    // The step card numbers are those of the deck each JSON came from; the written deck keeps
    // the original card layout only approximately, so compare everything but "cards".
    std::regex cards("\"cards\": \\[[^\\]]*\\]");
    EXPECT_EQ(std::regex_replace(a, cards, ""), std::regex_replace(b, cards, "")) << name;
  }
}

}  // namespace
}  // namespace dynalist::testing
