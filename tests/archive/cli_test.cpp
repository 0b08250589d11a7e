// `dynalist compare` and `dynalist fix` through the built binary: the report's Table 9 scan
// against a rerun of legacy/tvs14.deck (exit 4, the JSON the issue names), the exit
// statuses, and the report's Table 8 as the scan holds it, repaired by fix into a deck that
// runs and matches the restored deck's listing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "../cli/process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}
fs::path data(const std::string& name) {
  return source_dir() / "tests" / "data" / "archive" / name;
}

TEST(CompareCommand, TheScannedTable9AgainstARerunOfTheTvs14Deck) {
  TempDir dir("compare-t9");
  // The deck in a directory of its own: compare must leave no tape beside it.
  fs::copy_file(source_dir() / "legacy" / "tvs14.deck", dir.path / "tvs14.deck");
  const fs::path json = dir.path / "t9.json";
  const auto r = run_dynalist("compare " + q(data("table9-scan.txt")) + " " +
                                  q(dir.path / "tvs14.deck") + " --json " + q(json),
                              dir.path);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("root 6, real part: archive '-2.549456E+01', rerun '-2.549450E+01'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("likely a transcription error"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path / "tvs14.tapes"));
  const auto j = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(j["numbers_compared"], 70);
  ASSERT_EQ(j["differences"].size(), 1u);
  const auto& d = j["differences"][0];
  EXPECT_EQ(d["archive"], "-2.549456E+01");
  EXPECT_EQ(d["rerun"], "-2.549450E+01");
  EXPECT_EQ(d["archive_line"], 8);
  EXPECT_EQ(d["block"], "EIGENVALUES");
  EXPECT_EQ(d["likely_transcription_error"], true);
  ASSERT_EQ(j["repairs"].size(), 2u);
  EXPECT_EQ(j["repairs"][0]["archive"], "-2,9197367E-01");
  EXPECT_EQ(j["repairs"][0]["read_as"], "-2.9197367E-01");
  EXPECT_EQ(j["repairs"][0]["archive_line"], 23);
  EXPECT_EQ(j["repairs"][1]["archive"], "1.000000CE+00");
  EXPECT_EQ(j["repairs"][1]["read_as"], "1.0000000E+00");
  EXPECT_FALSE(j["missing"].empty());
}

TEST(CompareCommand, ExitStatuses) {
  TempDir dir("compare-status");
  const fs::path tvs14_lst = source_dir() / "golden" / "regression" / "tvs14.lst";
  // The listing against a rerun of its own deck: nothing differs.
  auto r = run_dynalist("compare " + q(tvs14_lst) + " " + q(source_dir() / "legacy" / "tvs14.deck"),
                        dir.path);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  // A rerun that is a JSON model is run too.
  r = run_dynalist(
      "convert " + q(source_dir() / "legacy" / "tvs14.deck") + " -o " + q(dir.path / "tvs14.json"),
      dir.path);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_dynalist("compare " + q(tvs14_lst) + " " + q(dir.path / "tvs14.json"), dir.path);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("a JSON model, run in a temporary tape directory"), std::string::npos);
  // Against another vehicle's listing: everything differs.
  r = run_dynalist("compare " + q(tvs14_lst) + " " +
                       q(source_dir() / "golden" / "regression" / "table8-two-axle.lst"),
                   dir.path);
  EXPECT_EQ(r.status, 4);
  // An archive with no block compare recognizes.
  write_text(dir.path / "prose.txt", "Nothing here but words, and 1.0 or 2.5E+01.\n");
  r = run_dynalist("compare " + q(dir.path / "prose.txt") + " " + q(tvs14_lst), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no block that compare recognizes"), std::string::npos) << r.err;
  // A file that cannot be read.
  r = run_dynalist("compare " + q(dir.path / "none.txt") + " " + q(tvs14_lst), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("none.txt"), std::string::npos) << r.err;
  // A rerun deck that stops with an input error: its errors, and nothing compared.
  write_text(dir.path / "bad.deck", " TITLE\n $START NTYPE=1,NEWTAP=0,$\n $COMPO NJ=4.5,$\n");
  r = run_dynalist("compare " + q(tvs14_lst) + " " + q(dir.path / "bad.deck"), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("NJ is INTEGER"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing compared"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// The cards of a deck, by number.
std::vector<std::string> cards(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(FixCommand, Table8AsTheScanHoldsItKeepsTheErrorsNoRepairReaches) {
  TempDir dir("fix-t8");
  const fs::path fixed = dir.path / "fixed.deck";
  const auto r = run_dynalist("fix " + q(data("table8-scan.deck")) + " -o " + q(fixed), dir.path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(fixed));  // nothing half-repaired passes for a good deck
  EXPECT_NE(r.err.find("table8-scan.deck:11:9: fix: 'NIYPE' -> 'NTYPE'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("table8-scan.deck:12:2: fix: 'S' -> '$'"), std::string::npos);
  // The errors left are on the cards the scan garbled beyond the OCR confusions.
  std::set<int> error_cards;
  std::stringstream ss(r.err);
  for (std::string l; std::getline(ss, l);) {
    const auto e = l.find(": error: ");
    if (l.rfind("/", 0) == 0 && e != std::string::npos) {
      const auto c1 = l.find(".deck:") + 6;
      error_cards.insert(std::stoi(l.substr(c1, l.find(':', c1) - c1)));
    }
  }
  EXPECT_EQ(error_cards, (std::set<int>{19, 20, 21, 22, 23})) << r.err;
}

TEST(FixCommand, Table8WithTheGarbledCardsRetypedIsRepairedIntoADeckThatRuns) {
  TempDir dir("fix-t8r");
  const fs::path fixed = dir.path / "fixed.deck";
  auto r = run_dynalist("fix " + q(data("table8-scan-retyped.deck")) + " -o " + q(fixed), dir.path);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("reads without error"), std::string::npos) << r.err;
  // Against the restored deck: the control cards and the title as scanned (1-7, 10); the
  // places where the scan dropped a character (a '.' before a ',': 18, 34) or put a blank in
  // (32), or read ',' as '.' where a '.' is fine (35: PHI(2,2)=1. before $END); and two
  // group ends that are no errors ($FND, 38; $END., 52: after a group's '$' the card is not
  // read). Every value is the same: the listings below.
  const auto got = cards(read_text(fixed));
  const auto restored = cards(read_text(source_dir() / "legacy" / "table8-two-axle.deck"));
  ASSERT_EQ(got.size(), restored.size());
  std::set<int> differing;
  for (std::size_t k = 0; k < got.size(); ++k)
    if (got[k] != restored[k]) differing.insert(static_cast<int>(k) + 1);
  EXPECT_EQ(differing, (std::set<int>{1, 2, 3, 4, 5, 6, 7, 10, 18, 32, 34, 35, 38, 52})) << [&] {
    std::string all;
    for (int c : differing)
      all += std::to_string(c) + ": " + got[c - 1] + " | " + restored[c - 1] + "\n";
    return all;
  }();
  // It runs, and its listing's blocks are the restored deck's.
  r = run_dynalist("run --reproducible " + q(fixed) + " -o " + q(dir.path / "fixed.lst") +
                       " --tape-dir " + q(dir.path / "tapes"),
                   dir.path);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_dynalist("compare " + q(source_dir() / "golden" / "regression" / "table8-two-axle.lst") +
                       " " + q(dir.path / "fixed.lst"),
                   dir.path);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(" 0 different"), std::string::npos) << r.out;
}

TEST(FixCommand, RunNeverRepairsItShowsTheHints) {
  TempDir dir("run-t8");
  const std::string before = read_text(data("table8-scan-retyped.deck"));
  const auto r = run_dynalist("run " + q(data("table8-scan-retyped.deck")) + " --tape-dir " +
                                  q(dir.path / "tapes") + " -o " + q(dir.path / "out.lst"),
                              dir.path);
  EXPECT_EQ(r.status, 2);
  // The first 50 errors are the grammar's; each with its repair under its caret.
  EXPECT_NE(r.err.find(":12:2: error: expected ',' or '$' after the values of NEWTAP, found "
                       "'SEND'; did you mean $END?\n   SEND\n   ^\n   $\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("did you mean '1,1'?\n   AMASS(1.1)=60.AMASS(2.2)=290.\n         ^\n"
                       "          ,\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(data("table8-scan-retyped.deck")), before);
}

}  // namespace
}  // namespace dynalist::testing
