// diag::Sink: the error limit is a state (nothing thrown), warnings are capped per kind and
// in all with a note saying how many more, remarks are dropped by a quiet sink.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <regex>
#include <string>

#include "diag/diagnostic.hpp"

namespace dynalist::diag {
namespace {

std::size_t count(const Sink& sink, Severity s) {
  std::size_t n = 0;
  for (const auto& d : sink.all()) n += d.severity == s;
  return n;
}

TEST(Sink, ErrorLimitIsAStateNotAThrow) {
  Sink sink(50);
  for (int i = 1; i <= 60; ++i) EXPECT_NO_THROW(sink.error({"d", i, 2, {}}, "bad value"));
  EXPECT_TRUE(sink.limit_reached());
  EXPECT_EQ(sink.error_count(), 60u);
  EXPECT_EQ(count(sink, Severity::error), 50u);
  ASSERT_EQ(sink.all().size(), 51u);
  EXPECT_EQ(sink.all().back().severity, Severity::note);
  EXPECT_EQ(sink.all().back().message, "stopping after 50 errors");
  EXPECT_EQ(sink.all().back().where.card, 50);
  EXPECT_THROW(sink.throw_if_errors(), InputError);
}

TEST(Sink, NothingIsKeptOnceTheLimitIsReached) {
  Sink sink(3);
  for (int i = 0; i < 3; ++i) sink.error({"d", 1, 1, {}}, "e");
  const std::size_t kept = sink.all().size();
  sink.warning({"d", 2, 1, {}}, "w");
  sink.note({"d", 3, 1, {}}, "n");
  sink.error({"d", 4, 1, {}}, "e");
  EXPECT_EQ(sink.all().size(), kept);
  EXPECT_EQ(sink.error_count(), 4u);
}

TEST(Sink, BelowTheLimitEverythingIsKept) {
  Sink sink;
  sink.error({"d", 1, 1, {}}, "e");
  sink.warning({"d", 2, 1, {}}, "w");
  sink.note({"d", 3, 1, {}}, "n");
  EXPECT_FALSE(sink.limit_reached());
  EXPECT_EQ(sink.all().size(), 3u);
}

// A deck giving one element a million times: ten warnings and one note for the rest.
TEST(Sink, AMillionWarningsOfOneKindAreTenAndANote) {
  Sink sink;
  for (int i = 1; i <= 1000000; ++i)
    sink.warning({"d", 13 + i, 2, {}}, "STIFF(1," + std::to_string(i % 7 + 1) +
                                           ") is given twice; the later value stands");
  ASSERT_EQ(sink.all().size(), Sink::kWarningsOfAKind + 1);
  EXPECT_EQ(count(sink, Severity::warning), Sink::kWarningsOfAKind);
  const Diagnostic& note = sink.all().back();
  EXPECT_EQ(note.severity, Severity::note);
  EXPECT_EQ(note.where.file, "d");
  EXPECT_EQ(note.where.card, 0);
  EXPECT_EQ(note.message,
            "and 999990 more warnings like this one (at most 10 of a kind are shown)");
}

TEST(Sink, ATotalOfFiftyWarningsThenOneNote) {
  Sink sink;
  const std::string letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  for (int i = 0; i < 60; ++i)  // sixty kinds: no digits in common
    sink.warning({"d", i + 1, 1, {}}, std::string("name ") + letters[i % 26] + letters[i / 26]);
  EXPECT_EQ(count(sink, Severity::warning), 50u);
  ASSERT_EQ(sink.all().size(), 51u);
  EXPECT_EQ(sink.all().back().message, "and 10 more warnings (at most 50 are shown)");
}

// Property: warnings of a few kinds interleaved at random with errors and notes. The kept
// warnings are the first ten of each kind in the order reported; each kind's note follows the
// last kept one directly and counts exactly the rest; errors and notes are all kept in order.
TEST(Sink, WarningCapsKeepOrderAndCountTheRest) {
  std::mt19937 rng(20240601);
  for (int round = 0; round < 50; ++round) {
    Sink sink(1000);
    std::map<std::string, std::size_t> reported;
    std::vector<std::string> expected_order;  // the kept items' messages, notes aside
    std::map<std::string, std::size_t> kept_of_kind;
    const int n = std::uniform_int_distribution<int>(1, 400)(rng);
    for (int i = 0; i < n; ++i) {
      const int what = std::uniform_int_distribution<int>(0, 9)(rng);
      const std::string number = std::to_string(std::uniform_int_distribution<int>(0, 99999)(rng));
      if (what == 0) {
        sink.error({"d", i + 1, 1, {}}, "error " + number);
        expected_order.push_back("error " + number);
      } else if (what == 1) {
        sink.note({"d", i + 1, 1, {}}, "note " + number);
        expected_order.push_back("note " + number);
      } else {
        const std::string kind = std::string("kind ") + static_cast<char>('a' + what % 4);
        const std::string message = kind + " at " + number;
        sink.warning({"d", i + 1, 1, {}}, message);
        ++reported[kind];
        if (kept_of_kind[kind]++ < Sink::kWarningsOfAKind) expected_order.push_back(message);
      }
    }
    std::vector<std::string> order;
    std::map<std::string, std::string> last_kept;  // kind -> the message kept last
    const std::regex note_text(R"(and (\d+) more warnings? like this one .*)");
    for (std::size_t i = 0; i < sink.all().size(); ++i) {
      const Diagnostic& d = sink.all()[i];
      std::smatch m;
      if (d.severity == Severity::note && std::regex_match(d.message, m, note_text)) {
        ASSERT_GT(i, 0u);
        const Diagnostic& before = sink.all()[i - 1];
        ASSERT_EQ(before.severity, Severity::warning) << "the note follows a kept warning";
        const std::string kind = before.message.substr(0, 6);
        EXPECT_EQ(reported[kind], Sink::kWarningsOfAKind + std::stoul(m[1])) << kind;
        reported.erase(kind);
        continue;
      }
      order.push_back(d.message);
    }
    EXPECT_EQ(order, expected_order);
    for (const auto& [kind, n_reported] : reported)
      EXPECT_LE(n_reported, Sink::kWarningsOfAKind) << kind << " has no note";
  }
}

TEST(Sink, RemarksAreDroppedByAQuietSink) {
  Sink loud;
  loud.remark({"d", 0, 0, {}}, "character set: 029");
  ASSERT_EQ(loud.all().size(), 1u);
  EXPECT_EQ(loud.all()[0].severity, Severity::note);
  Sink quiet;
  quiet.set_quiet(true);
  quiet.remark({"d", 0, 0, {}}, "character set: 029");
  quiet.note({"d", 0, 0, {}}, "6/7/8/9 implied");
  ASSERT_EQ(quiet.all().size(), 1u);
  EXPECT_EQ(quiet.all()[0].message, "6/7/8/9 implied");
}

}  // namespace
}  // namespace dynalist::diag
