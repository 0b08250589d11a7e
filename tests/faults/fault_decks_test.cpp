// Every fault deck of tests/faults/decks through the built binary, against the table
// tests/faults/expectations.tsv (the format is in fault_table.hpp). Beyond each deck's own
// expectations, every deck must keep the general promises: an exit status of 0, 2 or 3 and
// never a crash or an internal error; on status 2 an error block and a dayfile saying the job
// stopped, no tape left behind, and every error that names a card and column printed with the
// card image and a caret under that column. A JSON model (decks/*.json) is run the same way;
// its errors and its error block name the JSON pointer of the value at fault and the file.
#include <gtest/gtest.h>

#include <set>

#include "../cli/process.hpp"
#include "fault_table.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

fs::path faults_dir() {
  return source_dir() / "tests" / "faults";
}

const FaultTable& table() {
  static const FaultTable t = read_fault_table(faults_dir() / "expectations.tsv");
  return t;
}

std::vector<std::string> table_decks() {
  std::vector<std::string> names;
  for (const auto& [name, rows] : table()) names.push_back(name);
  return names;
}

// Decks the table marks `used-by` are run by another test of this suite.
bool run_here(const std::vector<Expectation>& rows) {
  for (const auto& e : rows)
    if (e.kind == "used-by") return false;
  return true;
}

// A card with nothing printable on it (binary garbage) has no image to show under its error.
bool blank_card(const std::vector<std::string>& lines, int card) {
  if (card < 1 || static_cast<std::size_t>(card) > lines.size()) return false;
  for (char c : lines[static_cast<std::size_t>(card - 1)])
    if (c > 0x20 && c < 0x7F) return false;
  return true;
}

class FaultDeck : public ::testing::TestWithParam<std::string> {};

TEST_P(FaultDeck, AnswersAsTheTableSays) {
  const std::string name = GetParam();
  const auto& rows = table().at(name);
  if (!run_here(rows)) GTEST_SKIP() << name << " is run by " << rows.front().where;
  TempDir dir("fault");
  const fs::path deck = faults_dir() / "decks" / name;
  ASSERT_TRUE(fs::exists(deck)) << deck;
  const fs::path tapes = dir.path / "tapes";
  const fs::path listing = dir.path / "listing.txt";
  const auto r = run_dynalist("run '" + deck.string() + "' --tape-dir '" + tapes.string() +
                                  "' -o '" + listing.string() + "' --reproducible",
                              dir.path);
  const std::string out = read_text(listing);
  const auto diags = parse_diagnostics(r.err, deck.string());
  const auto deck_lines = lines_of(read_text(deck));
  SCOPED_TRACE(name + "\n--- stderr ---\n" + r.err);

  // The general promises.
  EXPECT_TRUE(r.status == 0 || r.status == 2 || r.status == 3) << "status " << r.status;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos);
  int errors = 0;
  for (const auto& d : diags) {
    if (d.severity != "error") continue;
    ++errors;
    if (d.card && d.column && !blank_card(deck_lines, *d.card)) {
      ASSERT_GE(d.below.size(), 2u) << "no card image and caret under: " << d.message;
      EXPECT_EQ(d.below[1], std::string(static_cast<std::size_t>(*d.column + 1), ' ') + "^")
          << d.message;
    }
  }
  if (r.status == 2) {
    EXPECT_GT(errors, 0) << "status 2 without an error naming the deck";
    EXPECT_NE(out.find("JOB STOPPED"), std::string::npos) << out;
    EXPECT_NE(out.find("JOB STOPPED: INPUT ERROR"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(tapes)) << "a failing job left a tape directory";
  }

  for (const auto& e : rows) {
    SCOPED_TRACE("expectations.tsv line " + std::to_string(e.line));
    if (e.kind == "status") {
      EXPECT_EQ(r.status, std::stoi(e.where));
    } else if (e.kind == "errors") {
      EXPECT_EQ(errors, std::stoi(e.where));
    } else if (e.kind == "stop") {
      const bool json = deck.extension() == ".json";
      std::string line;
      if (json)  // a JSON model has no cards: the block names the value and the model file
        line = (e.where == "-" ? std::string("JOB STOPPED IN THE JSON MODEL (NO VALUE NAMED)")
                               : " JOB STOPPED AT JSON VALUE " + e.where) +
               "\n MODEL   " + deck.string() + "\n";
      else
        line = e.where == "-"
                   ? std::string("JOB STOPPED (CARD NOT KNOWN)")
                   : "JOB STOPPED AT CARD" + std::string(6 - e.where.size(), ' ') + e.where;
      EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
      if (json) {
        EXPECT_EQ(out.find("CARD NOT KNOWN"), std::string::npos) << "a JSON model has no cards";
      }
    } else if (e.kind == "listing") {
      EXPECT_NE(out.find(e.text), std::string::npos) << e.text << "\n" << out;
    } else if (e.kind == "error" || e.kind == "warning" || e.kind == "note") {
      bool found = false;
      for (const auto& d : diags)
        found = found || (d.severity == e.kind && at_place(d, e.where) &&
                          d.message.find(e.text) != std::string::npos);
      EXPECT_TRUE(found) << "no " << e.kind << " at " << e.where << " saying '" << e.text << "'";
    } else {
      ADD_FAILURE() << "unknown kind " << e.kind;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Decks, FaultDeck, ::testing::ValuesIn(table_decks()),
                         [](const auto& param) { return param_name(param.param); });

// No deck without expectations, no expectations without a deck.
TEST(FaultTable, EveryDeckHasExpectationsAndEveryRowADeck) {
  std::set<std::string> on_disk, in_table;
  for (const auto& e : fs::directory_iterator(faults_dir() / "decks"))
    on_disk.insert(e.path().filename().string());
  for (const auto& [name, rows] : table()) {
    in_table.insert(name);
    bool has_status = false;
    for (const auto& r : rows) has_status = has_status || r.kind == "status" || r.kind == "used-by";
    EXPECT_TRUE(has_status) << name << " has no status row";
  }
  EXPECT_EQ(on_disk, in_table);
}

}  // namespace
}  // namespace dynalist::testing

namespace dynalist::testing {
namespace {

// ASan reserves terabytes of address space for its shadow memory: under `ulimit -v` a
// sanitized binary cannot even start, so these two tests run in the ordinary builds only.
bool sanitized_build() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  return false;
}

// "Refused before anything is allocated": NJ=5000 is within the fixed limits, but its four
// matrices (800 MB) do not fit the job card's CM250000; under a 400 MB address-space limit the
// job must still end with the CM error (status 2), not with a failed allocation.
TEST(Limits, FieldLengthIsCheckedBeforeTheMatricesAreAllocated) {
  if (sanitized_build()) GTEST_SKIP() << "no address-space limit under ASan";
  TempDir dir("limits");
  std::string text = read_text(source_dir() / "legacy" / "table8-two-axle.deck");
  const std::string from = " COMNAM=1.00,NJ=4,";
  text.replace(text.find(from), from.size(), " COMNAM=1.00,NJ=5000,");
  const fs::path deck = dir.path / "nj5000.deck";
  write_text(deck, text);
  const fs::path err = dir.path / "err.txt";
  const std::string cmd = "sh -c \"ulimit -v 400000; exec '" + std::string(DYNALIST_BINARY) +
                          "' run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() +
                          "' -o /dev/null\" 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << read_text(err);
  EXPECT_NE(
      read_text(err).find(deck.string() +
                          ":14:14: error: NJ=5000, NCON+NRIGS+NFREE=4: AMASS, DAMP, STIFF and PHI "
                          "take 75020000 60-bit words, more than the field length"),
      std::string::npos)
      << read_text(err);
}

}  // namespace
}  // namespace dynalist::testing

namespace dynalist::testing {
namespace {

// Without a job card only the fixed limits apply, and NJ=5000 is within them: under the same
// 400 MB limit the allocation fails, and that is a clear error with status 2, not a crash.
TEST(Limits, OutOfMemoryIsAnErrorNotACrash) {
  if (sanitized_build()) GTEST_SKIP() << "no address-space limit under ASan";
  TempDir dir("limits");
  const auto table8 = read_text(source_dir() / "legacy" / "table8-two-axle.deck");
  std::string text = table8.substr(table8.find("7/8/9\n") + 6);  // DYNALIST input only
  const std::string from = " COMNAM=1.00,NJ=4,";
  text.replace(text.find(from), from.size(), " COMNAM=1.00,NJ=5000,");
  const fs::path deck = dir.path / "nj5000.deck";
  write_text(deck, text);
  const fs::path err = dir.path / "err.txt";
  const std::string cmd = "sh -c \"ulimit -v 400000; exec '" + std::string(DYNALIST_BINARY) +
                          "' run '" + deck.string() + "' --tape-dir '" + (dir.path / "t").string() +
                          "' -o /dev/null\" 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << read_text(err);
  EXPECT_NE(read_text(err).find(deck.string() + ": error: out of memory"), std::string::npos)
      << read_text(err);
}

}  // namespace
}  // namespace dynalist::testing
