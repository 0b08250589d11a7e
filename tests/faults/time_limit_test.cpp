// The job card's T (octal CPU seconds) through the built binary. Between steps the job runner
// checks it (tests/cli covers T0); inside a long step -- here the eigensolve of a 600-mass
// chain, minutes of CPU -- RLIMIT_CPU's SIGXCPU handler stops the job (cli/time_limit.hpp):
// exit status 3, the listing as it stood at the step's start ended by the TIME LIMIT block and
// dayfile, the temporary tape of the earlier step removed, the earlier job's tapes intact.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>

#include "../cli/process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = read_text(e.path());
  return files;
}

// Table 8's first component (cards 11-26, written to a tape), then a chain of n masses with
// its last coordinate the constraint (a long segment 1), on a job card with T1.
// Returns the deck and sets *long_step_card to the card of the chain's $START.
std::string long_job(int n, int* long_step_card) {
  const auto table8 = lines_of(read_text(source_dir() / "legacy" / "table8-two-axle.deck"));
  std::vector<std::string> cards = {
      "$SEQUENCE,CAS.", "JOB,CM7777777,T1,P6.", "7/8/9",
      " A LONG EIGENSOLVE UNDER T1: A CHAIN OF " + std::to_string(n) + " MASSES"};
  for (int c = 11; c <= 26; ++c) cards.push_back(table8[static_cast<std::size_t>(c - 1)]);
  cards.push_back(" $START NTYPE=1,NEWTAP=1,$END");
  *long_step_card = static_cast<int>(cards.size());
  cards.push_back(" $COMPO");
  cards.push_back(" COMNAM=3.00,NJ=" + std::to_string(n) +
                  ",NCON=1,NRIGS=0,NFREE=" + std::to_string(n - 1) + ",");
  for (int i = 1; i < n; ++i) {
    const std::string d = std::to_string(i), e = std::to_string(i + 1);
    cards.push_back(" AMASS(" + d + "," + d + ")=1.,DAMP(" + d + "," + d + ")=0.1,STIFF(" + d +
                    "," + d + ")=2E3,");
    cards.push_back(" STIFF(" + e + "," + d + ")=-1E3,STIFF(" + d + "," + e + ")=-1E3,");
    cards.push_back(" PHI(" + d + "," + e + ")=1,NCORCN(" + d + ")=" + d + ",");
  }
  cards.push_back(" PHI(" + std::to_string(n) + ",1)=1,");
  cards.push_back(" $END");
  cards.push_back(" $START NTYPE=4,$END");
  cards.push_back("6/7/8/9");
  std::string text;
  for (const auto& c : cards) text += c + "\n";
  return text;
}

TEST(TimeLimit, LongEigensolveIsStoppedAtT) {
  TempDir dir("time-limit");
  const fs::path tapes = dir.path / "tapes";
  ASSERT_EQ(run_dynalist("run '" + (source_dir() / "legacy" / "table8-two-axle.deck").string() +
                             "' --tape-dir '" + tapes.string() + "' -o /dev/null",
                         dir.path)
                .status,
            0);
  const auto before = snapshot(tapes);

  int card = 0;
  const fs::path deck = dir.path / "long.deck";
  write_text(deck, long_job(600, &card));
  const fs::path listing = dir.path / "listing.txt";
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_dynalist("run '" + deck.string() + "' --tape-dir '" + tapes.string() +
                                  "' -o '" + listing.string() + "'",
                              dir.path);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  EXPECT_EQ(r.status, 3) << r.err;  // not killed by the hard limit (status -1), not run to the end
  EXPECT_LT(wall, 60.0);
  EXPECT_NE(r.err.find(deck.string() + ":" + std::to_string(card) + ": error: TIME LIMIT"),
            std::string::npos)
      << r.err;
  const std::string out = read_text(listing);
  EXPECT_NE(out.find("CARD IMAGES OF THE INPUT DECK"), std::string::npos);
  EXPECT_NE(out.find("SEGMENT 1"), std::string::npos) << "the first component's output is kept";
  EXPECT_NE(out.find("JOB STOPPED AT CARD" + std::string(6 - std::to_string(card).size(), ' ') +
                     std::to_string(card)),
            std::string::npos)
      << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
  EXPECT_NE(out.find("REASON  TIME LIMIT"), std::string::npos);
  EXPECT_NE(out.find(".TIME LIMIT\n"), std::string::npos) << "the dayfile says TIME LIMIT";
  EXPECT_NE(out.find("T          1 SECONDS ALLOWED."), std::string::npos);
  EXPECT_EQ(snapshot(tapes), before)
      << "the temporary tape of the first step was left, or a tape changed";
}

// Without -o the listing the handler writes goes to standard output.
TEST(TimeLimit, LongEigensolveListingOnStandardOutput) {
  TempDir dir("time-limit");
  int card = 0;
  const fs::path deck = dir.path / "long.deck";
  write_text(deck, long_job(600, &card));
  const auto r = run_dynalist(
      "run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() + "'", dir.path);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.out.find("REASON  TIME LIMIT"), std::string::npos);
  EXPECT_NE(r.out.find("1DAYFILE"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path / "t")) << "the tape directory the job created is removed again";
}

// Through a pipe the listing cannot be cut back: what the interrupted step printed (its
// component's input) is held back until the step's end, so the handler's TIME LIMIT block
// follows the listing as it stood at the step's start, byte for byte the listing a file gets.
TEST(TimeLimit, LongEigensolveListingThroughAPipe) {
  TempDir dir("time-limit");
  int card = 0;
  const fs::path deck = dir.path / "long.deck";
  write_text(deck, long_job(600, &card));
  const std::string bin = "'" + std::string(DYNALIST_BINARY) + "' run --reproducible '" +
                          deck.string() + "' --tape-dir '" + (dir.path / "t").string() + "'";
  const fs::path piped = dir.path / "piped.txt", status = dir.path / "status.txt";
  const std::string cmd = "{ " + bin + " 2>/dev/null; echo $? >'" + status.string() +
                          "'; } | cat >'" + piped.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_text(status), "3\n");
  const fs::path file = dir.path / "file.txt";
  const auto r = run_dynalist("run --reproducible '" + deck.string() + "' --tape-dir '" +
                                  (dir.path / "t").string() + "' -o '" + file.string() + "'",
                              dir.path);
  EXPECT_EQ(r.status, 3) << r.err;
  const std::string listing = read_text(piped);
  EXPECT_NE(listing.find("REASON  TIME LIMIT"), std::string::npos);
  EXPECT_EQ(listing.find("INFORMATION IS FOR COMPONENT  3.00"), std::string::npos)
      << "the interrupted step's output";
  EXPECT_EQ(listing, read_text(file));
}

// What standard error would have carried had the job ended normally reaches it when the limit
// strikes inside a step too, ahead of the TIME LIMIT line: the deck's own warnings (here a
// value given twice in the interrupted step) and those of the steps already run (the first
// step's NEWTAP=1 with no component data file to append to, found at run time).
TEST(TimeLimit, WarningsBeforeTheLimitAreNotLost) {
  TempDir dir("time-limit");
  int card = 0;
  std::string text = long_job(600, &card);
  const auto card_at = [&text](std::size_t pos) {
    return static_cast<int>(
               std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) +
           1;
  };
  const std::string first_start = " $START NTYPE=1,NEWTAP=0,";  // table8's card 11
  ASSERT_EQ(card_at(text.find(first_start)), 5);
  text.replace(text.find(first_start), first_start.size(), " $START NTYPE=1,NEWTAP=1,");
  const std::string twice = " ISYMC=1,ISYMC=1,\n";
  text.insert(text.find(" PHI(600,1)=1,"), twice);
  const int twice_card = card_at(text.find(twice));
  const fs::path deck = dir.path / "long.deck";
  write_text(deck, text);
  const auto r =
      run_dynalist("run --verbose '" + deck.string() + "' --tape-dir '" +
                       (dir.path / "t").string() + "' -o '" + (dir.path / "l.txt").string() + "'",
                   dir.path);
  ASSERT_EQ(r.status, 3) << r.err;
  const std::string d = deck.string();
  const auto newtap = r.err.find(d + ":5:");
  const auto given_twice = r.err.find(d + ":" + std::to_string(twice_card) + ":");
  const auto limit = r.err.find(d + ":" + std::to_string(card) + ": error: TIME LIMIT");
  ASSERT_NE(limit, std::string::npos) << r.err;
  ASSERT_NE(newtap, std::string::npos) << "the first step's warning was lost:\n" << r.err;
  ASSERT_NE(given_twice, std::string::npos) << "the deck's warning was lost:\n" << r.err;
  EXPECT_NE(r.err.find("warning: NEWTAP asks to append", newtap), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  $START NTYPE=1,NEWTAP=1,", newtap), std::string::npos)
      << "the warning shows its card:\n"
      << r.err;
  const std::string twice_line =
      r.err.substr(given_twice, r.err.find('\n', given_twice) - given_twice);
  EXPECT_NE(twice_line.find(": warning: "), std::string::npos) << twice_line;
  EXPECT_NE(twice_line.find("ISYMC"), std::string::npos) << twice_line;
  EXPECT_LT(newtap, limit);
  EXPECT_LT(given_twice, limit);
  EXPECT_NE(r.err.find("note: character set"), std::string::npos)
      << "notes too (a routine one with --verbose):\n"
      << r.err;
}

// T is octal on the card: T10 is 8 seconds, and a job well inside it is not disturbed.
TEST(TimeLimit, TIsOctalAndAShortJobRunsToTheEnd) {
  TempDir dir("time-limit");
  std::string text = read_text(source_dir() / "legacy" / "tvs14.deck");
  const std::string from = "JOB,CM250000,T300,P6.";
  text.replace(text.find(from), from.size(), "JOB,CM250000,T10,P6.");
  const fs::path deck = dir.path / "t10.deck";
  write_text(deck, text);
  const auto r = run_dynalist(
      "run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() + "'", dir.path);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("T          8 SECONDS ALLOWED."), std::string::npos);
  EXPECT_NE(r.out.find("JOB COMPLETED"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::testing
