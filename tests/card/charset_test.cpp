// The 026-read-as-029 translation: all 17 hole patterns of DECK.md's table, the
// characters both keypunches share, and the per-deck automatic choice.
#include "card/charset.hpp"

#include <gtest/gtest.h>

#include <set>

#include "card/reader.hpp"

namespace dynalist::card {
namespace {

TEST(Charset, TheSeventeenPairsOfTheTable) {
  struct Pair {
    const char* holes;
    char c026, c029;
  };
  const Pair expected[] = {
      {"3-8", '=', '#'},    {"4-8", '"', '@'},     {"5-8", '@', '\''},    {"6-8", '%', '='},
      {"7-8", '[', '"'},    {"0-2-8", ']', '\\'},  {"0-4-8", '(', '%'},   {"0-6-8", '#', '>'},
      {"0-7-8", '&', '?'},  {"11-5-8", '\'', ')'}, {"11-6-8", '?', ';'},  {"11-7-8", '>', '^'},
      {"12", '+', '&'},     {"12-4-8", ')', '<'},  {"12-5-8", '\\', '('}, {"12-6-8", '^', '+'},
      {"12-7-8", ';', '!'},
  };
  ASSERT_EQ(kDifferingPunches.size(), 17u);
  for (std::size_t k = 0; k < 17; ++k) {
    SCOPED_TRACE(expected[k].holes);
    EXPECT_EQ(kDifferingPunches[k].holes, expected[k].holes);
    EXPECT_EQ(kDifferingPunches[k].c026, expected[k].c026);
    EXPECT_EQ(kDifferingPunches[k].c029, expected[k].c029);
    // Read as 029, the holes show c029; the 026 keypunch had printed c026.
    EXPECT_EQ(from_026_read_as_029(expected[k].c029), expected[k].c026);
  }
}

TEST(Charset, SharedCharactersAreUnchanged) {
  const std::string same = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 $*,-./:_";
  for (char c : same) EXPECT_EQ(from_026_read_as_029(c), c) << c;
}

TEST(Charset, TableIsUsableAtCompileTime) {
  static_assert(from_026_read_as_029('#') == '=');
  static_assert(from_026_read_as_029('%') == '(');
  static_assert(from_026_read_as_029('<') == ')');
  static_assert(from_026_read_as_029('A') == 'A');
  std::set<std::string_view> holes;
  for (const auto& p : kDifferingPunches) holes.insert(p.holes);
  EXPECT_EQ(holes.size(), 17u);  // every hole pattern once
}

TEST(Charset, AutoDetection) {
  EXPECT_EQ(detect_charset(0, 0), Charset::c029);
  EXPECT_EQ(detect_charset(3, 0), Charset::c026);
  EXPECT_EQ(detect_charset(3, 1), Charset::c029);  // never mixes: one '=' means 029
  EXPECT_EQ(detect_charset(0, 5), Charset::c029);
}

const char* k026Deck =
    "ATTACH%LGO,CASB<\n"
    "7/8/9\n"
    " TITLE\n"
    " $START NTYPE#1,$\n"
    " $COMPO NJ#2,STIFF%1,1<#5E5,&1.0,$\n";

TEST(Charset, AutoChoosesThe026ForADeckWithHashAndNoEquals) {
  diag::Sink sink;
  CardDeck deck = read_cards("d", k026Deck, {}, sink);
  EXPECT_EQ(deck.charset, Charset::c026);
  EXPECT_EQ(trim_right(deck.cards[0].image), "ATTACH(LGO,CASB)");  // control cards too
  EXPECT_EQ(trim_right(deck.cards[3].image), " $START NTYPE=1,$");
  EXPECT_EQ(trim_right(deck.cards[4].image), " $COMPO NJ=2,STIFF(1,1)=5E5,+1.0,$");
  EXPECT_EQ(deck.cards[1].image, "7/8/9");
  ASSERT_FALSE(sink.all().empty());
  bool said = false;
  for (const auto& d : sink.all())
    if (d.severity == diag::Severity::note && d.message.find("026") != std::string::npos)
      said = true;
  EXPECT_TRUE(said);
}

TEST(Charset, AutoKeeps029AndSaysSo) {
  diag::Sink sink;
  CardDeck deck = read_cards("d", " T\n $START NTYPE=1,$\n", {}, sink);
  EXPECT_EQ(deck.charset, Charset::c029);
  bool said = false;
  for (const auto& d : sink.all())
    if (d.severity == diag::Severity::note && d.message.find("029") != std::string::npos)
      said = true;
  EXPECT_TRUE(said);
}

TEST(Charset, Explicit026TranslatesEvenWithoutHash) {
  diag::Sink sink;
  ReadOptions o;
  o.charset = Charset::c026;
  CardDeck deck = read_cards("d", " A%1<&\n", o, sink);
  EXPECT_EQ(trim_right(deck.cards[0].image), " A(1)+");
  for (const auto& d : sink.all()) EXPECT_EQ(d.message.find("character set"), std::string::npos);
}

TEST(Charset, Explicit029KeepsTheCharactersAndWarnsWhenItLooksLike026) {
  diag::Sink sink;
  ReadOptions o;
  o.charset = Charset::c029;
  CardDeck deck = read_cards("d", " $START NTYPE#1,$\n", o, sink);
  EXPECT_EQ(trim_right(deck.cards[0].image), " $START NTYPE#1,$");
  ASSERT_EQ(sink.all().size(), 2u);  // the warning, the implied 6/7/8/9
  EXPECT_EQ(sink.all()[1].severity, diag::Severity::warning);
}

TEST(Charset, NeverMixes) {
  diag::Sink sink;
  CardDeck deck = read_cards("d", " A#1\n B=2\n", {}, sink);
  EXPECT_EQ(deck.charset, Charset::c029);
  EXPECT_EQ(deck.cards[0].column(3), '#');
  EXPECT_EQ(deck.cards[1].column(3), '=');
}

}  // namespace
}  // namespace dynalist::card
