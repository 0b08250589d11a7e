// fix_deck: every single OCR misread of the kinds docs/archive.md lists, made at random
// places of the restored Table 8 deck, is repaired back to the deck byte for byte; and the
// file keeps what the card reader reads through (CRLF, a byte-order mark, lower case, the
// 026 characters), no repair moves text past column 80, and nothing ambiguous is guessed.
#include "archive/deck_fix.hpp"

#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <set>

#include "scan_helpers.hpp"

namespace dynalist::archive {
namespace {

using namespace testing;

const std::string& table8() {
  return cached_repo_file("legacy/table8-two-axle.deck");
}

FixResult fix(const std::string& bytes, card::ReadOptions o = {}) {
  return fix_deck("t.deck", bytes, o);
}

// Where the DYNALIST cards start (after the 7/8/9 card).
std::size_t dynalist_input(const std::string& text) {
  return text.find("7/8/9\n") + 6;
}

struct Kind {
  const char* what;
  std::regex where;  // group 1: the character(s) misread
  std::vector<std::string> misread_as;
};

TEST(DeckFix, EverySingleMisreadOfTheListedKindsIsRepaired) {
  const std::vector<Kind> kinds = {
      {"'$' read as 'S' where a group opens or closes",
       std::regex(R"(\n (\$)(?:END|START|COMPO|EDITT|SYN))"),
       {"S"}},
      {"',' read as '.' or '+' inside a subscript", std::regex(R"(\(\d+(,)\d+\))"), {".", "+"}},
      {"',' read as '.' or '+' before the next NAME=",
       std::regex(R"([0-9.](,)\s*[A-Z]+[=(])"),
       {".", "+"}},
      // A '0' of a constant with another digit ("60." -> "6O.", "10" -> "1O").
      {"'O' for '0' inside a number", std::regex(R"([=,](?=[0-9.]*[1-9])[0-9.]*?(0))"), {"O"}},
  };
  std::mt19937 rng(1974);
  const std::size_t first = dynalist_input(table8());
  int tried = 0;
  for (const Kind& k : kinds) {
    SCOPED_TRACE(k.what);
    std::vector<std::size_t> at;
    for (auto it = std::sregex_iterator(table8().begin(), table8().end(), k.where);
         it != std::sregex_iterator(); ++it)
      for (std::size_t g = 1; g < it->size(); ++g)
        if ((*it)[g].matched && static_cast<std::size_t>(it->position(g)) >= first)
          at.push_back(static_cast<std::size_t>(it->position(g)));
    ASSERT_FALSE(at.empty());
    std::shuffle(at.begin(), at.end(), rng);
    if (at.size() > 12) at.resize(12);
    for (std::size_t p : at)
      for (const std::string& as : k.misread_as) {
        std::string damaged = table8();
        damaged.replace(p, 1, as);
        SCOPED_TRACE(damaged.substr(damaged.rfind('\n', p) + 1,
                                    damaged.find('\n', p) - damaged.rfind('\n', p) - 1));
        const FixResult r = fix(damaged);
        EXPECT_TRUE(r.clean);
        EXPECT_EQ(r.bytes, table8());
        EXPECT_EQ(r.applied.size(), 1u);
        ++tried;
      }
  }
  EXPECT_GT(tried, 40);
}

TEST(DeckFix, EverySingleMisreadLetterOfANameIsRepaired) {
  // A name with one letter changed so that it is one edit from exactly its own name.
  const std::vector<std::string> names = {
      "NTYPE", "NEWTAP", "COMNAM", "IFOUT",  "NCON",  "NRIGS", "NFREE", "ISYMC",  "AMASS",
      "DAMP",  "STIFF",  "NCORCN", "NMODE2", "MODES", "NCOMP", "NROWG", "PRENAM", "IARANG"};
  const std::set<std::string> every_name = {"NTYPE", "NEWTAP", "COMNAM", "NJ",     "IFOUT", "NCON",
                                            "NRIGS", "NFREE",  "ISYMC",  "ISYMK",  "AMASS", "DAMP",
                                            "STIFF", "NCORCN", "PHI",    "NMODE2", "MODES", "NCOMP",
                                            "NROWG", "PRENAM", "G",      "IARANG"};
  std::mt19937 rng(8);
  int tried = 0;
  for (const std::string& name : names) {
    const std::size_t p = table8().find(name + (name == "AMASS" || name == "DAMP" ? "(" : ""),
                                        dynalist_input(table8()));
    ASSERT_NE(p, std::string::npos) << name;
    for (int attempt = 0; attempt < 3; ++attempt) {
      std::string damaged = table8();
      const std::size_t letter =
          p + std::uniform_int_distribution<std::size_t>(0, name.size() - 1)(rng);
      char c = static_cast<char>('A' + std::uniform_int_distribution<int>(0, 25)(rng));
      if (c == damaged[letter]) c = c == 'Z' ? 'Y' : static_cast<char>(c + 1);
      damaged[letter] = c;
      if (every_name.count(damaged.substr(p, name.size()))) continue;  // ISYMC -> ISYMK: no error
      const FixResult r = fix(damaged);
      // ISYMK/ISYMC-like collisions make some damages ambiguous: then nothing is guessed.
      if (!r.clean) {
        EXPECT_TRUE(r.applied.empty()) << damaged.substr(p, 10);
        continue;
      }
      EXPECT_EQ(r.bytes, table8()) << damaged.substr(p, 10);
      ++tried;
    }
  }
  EXPECT_GT(tried, 30);
}

TEST(DeckFix, TheFileKeepsItsLineEndsMarkAndCase) {
  const std::string deck = "\xEF\xBB\xBF tvs\r\n $start ntype=4,\r\n send\r\n";
  const FixResult r = fix(deck);
  EXPECT_TRUE(r.clean);
  EXPECT_EQ(r.bytes, "\xEF\xBB\xBF tvs\r\n $start ntype=4,\r\n $end\r\n");
  ASSERT_EQ(r.applied.size(), 1u);
  EXPECT_EQ(r.applied[0].where.card, 3);
  EXPECT_EQ(r.applied[0].where.column, 2);
}

TEST(DeckFix, An026DeckKeepsItsCharacters) {
  // Punched on an 026, read as 029 text: '#' is '=', '%' is '(' and '<' is ')'.
  const std::string deck = " T\n $COMPO AMASS%1.1<#60.,$\n $START NTYPE#4,$END\n";
  card::ReadOptions o;
  o.charset = card::Charset::c026;
  const FixResult r = fix(deck, o);
  EXPECT_EQ(r.bytes, " T\n $COMPO AMASS%1,1<#60.,$\n $START NTYPE#4,$END\n");
}

TEST(DeckFix, NoRepairMovesTextPastColumn80) {
  std::string full = " START NTYPE=4,$END";
  full.resize(79, ' ');
  full += "X";  // column 80: after the '$' the card is not read, but it is punched
  FixResult r = fix(" T\n" + full + "\n");
  EXPECT_FALSE(r.clean);
  EXPECT_TRUE(r.applied.empty());
  // With a blank before the group's name, the '$' takes its place: nothing moves.
  std::string room = "  START NTYPE=4,$END";
  room.resize(79, ' ');
  room += "X";
  r = fix(" T\n" + room + "\n");
  EXPECT_TRUE(r.clean);
  std::string expected = " $START NTYPE=4,$END";
  expected.resize(79, ' ');
  EXPECT_EQ(r.bytes, " T\n" + expected + "X\n");
}

TEST(DeckFix, AmbiguousNamesAreNotGuessed) {
  const FixResult r =
      fix(" T\n $START NTYPE=1,NEWTAP=0,$\n $COMPO COMNAM=1.,NJ=1,ISYMX=1,"
          "AMASS(1,1)=1.,NRIGS=1,PHI(1,1)=1,$\n $START NTYPE=4,$END\n");
  EXPECT_FALSE(r.clean);
  EXPECT_TRUE(r.applied.empty());
  bool named_both = false;
  for (const auto& d : r.diagnostics)
    named_both = named_both || d.hint == "did you mean ISYMC or ISYMK?";
  EXPECT_TRUE(named_both);
}

TEST(DeckFix, ARepairThatInsertsMovesOnlyTheRestOfItsCard) {
  // NCN is one letter short of NCON; $COMPOS one letter long of $COMPO.
  const FixResult r =
      fix(" T\n $START NTYPE=1,NEWTAP=0,$\n $COMPOS\n COMNAM=1.,NJ=1,NCN=0,NRIGS=1,"
          "AMASS(1,1)=1.,PHI(1,1)=1,$\n $START NTYPE=4,$END\n");
  EXPECT_TRUE(r.clean);
  EXPECT_EQ(r.bytes,
            " T\n $START NTYPE=1,NEWTAP=0,$\n $COMPO\n COMNAM=1.,NJ=1,NCON=0,NRIGS=1,"
            "AMASS(1,1)=1.,PHI(1,1)=1,$\n $START NTYPE=4,$END\n");
  ASSERT_EQ(r.applied.size(), 2u);
  EXPECT_EQ(r.applied[0].old_text, "COMPOS");
  EXPECT_EQ(r.applied[1].new_text, "NCON");
}

TEST(DeckFix, ACleanDeckIsLeftAsItIs) {
  const FixResult r = fix(table8());
  EXPECT_TRUE(r.clean);
  EXPECT_TRUE(r.applied.empty());
  EXPECT_EQ(r.bytes, table8());
}

}  // namespace
}  // namespace dynalist::archive
