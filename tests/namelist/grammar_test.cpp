// The NAMELIST grammar: groups, items, subscripts, value lists over several cards,
// repeats, the title card, and every syntax error with its card and column; recovery so
// that all the errors of a deck are reported.
#include <gtest/gtest.h>

#include "parsed.hpp"

namespace dynalist::namelist {
namespace {

using testing::Parsed;

void expect_at(const diag::Diagnostic& d, int card, int column, const std::string& text) {
  EXPECT_EQ(d.where.card, card) << d.message;
  EXPECT_EQ(d.where.column, column) << d.message;
  EXPECT_NE(d.message.find(text), std::string::npos) << d.message;
}

TEST(Grammar, TitleCardThenGroups) {
  Parsed p({" MY TITLE  ", " $START NTYPE=1,NEWTAP=0,", " $END", " $COMPO", " NJ=4,", " $END"});
  EXPECT_TRUE(p.errors().empty());
  EXPECT_EQ(p.input.title, "MY TITLE");
  EXPECT_EQ(p.input.title_card, 1);
  ASSERT_EQ(p.input.groups.size(), 2u);
  const Group& start = p.input.groups[0];
  EXPECT_EQ(start.name, "START");
  EXPECT_TRUE(start.closed);
  EXPECT_EQ(start.first_card, 2);
  EXPECT_EQ(start.last_card, 3);
  EXPECT_EQ(start.where.column, 2);
  ASSERT_EQ(start.items.size(), 2u);
  EXPECT_EQ(start.items[0].name, "NTYPE");
  EXPECT_EQ(start.items[0].where.card, 2);
  EXPECT_EQ(start.items[0].where.column, 9);
  EXPECT_EQ(start.items[1].name, "NEWTAP");
  EXPECT_EQ(start.items[1].values[0].literal.integer, 0);
  EXPECT_EQ(start.items[1].values[0].where.column, 24);
  EXPECT_EQ(p.input.groups[1].name, "COMPO");
}

TEST(Grammar, DollarEndsTheGroupAndTheRestOfTheCardIsIgnored) {
  Parsed p({" T", " $START NTYPE=4,$END", " $START NTYPE=2,$ ANYTHING AT ALL = (", " $EDITT",
            " NMODE2=1,$"});
  EXPECT_TRUE(p.errors().empty());
  ASSERT_EQ(p.input.groups.size(), 3u);
  EXPECT_EQ(p.input.groups[0].items.size(), 1u);
  EXPECT_EQ(p.input.groups[0].first_card, 2);
  EXPECT_EQ(p.input.groups[0].last_card, 2);
  EXPECT_EQ(p.input.groups[1].items.size(), 1u);
}

TEST(Grammar, ItemsWithSubscriptsAndValueListsOverSeveralCards) {
  Parsed p({" T", " $COMPO", " STIFF(1,2)=-6E6,3E7,", "   0,-3E7,",
            " AMASS(2,2)=290.,NCORCN(1)=1,2", " $END"});
  EXPECT_TRUE(p.errors().empty()) << diag::format(p.errors()[0]);
  const auto& items = p.input.groups.at(0).items;
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].name, "STIFF");
  ASSERT_EQ(items[0].subscripts.size(), 2u);
  EXPECT_EQ(items[0].subscripts[0].value, 1);
  EXPECT_EQ(items[0].subscripts[1].value, 2);
  EXPECT_EQ(items[0].subscripts[1].where.column, 10);
  ASSERT_EQ(items[0].values.size(), 4u);
  EXPECT_TRUE(items[0].values[0].literal.is_real());
  EXPECT_EQ(items[0].values[0].literal.real, -6e6);
  EXPECT_TRUE(items[0].values[2].literal.is_integer());
  EXPECT_EQ(items[0].values[2].where.card, 4);
  EXPECT_EQ(items[0].values[2].where.column, 4);
  EXPECT_EQ(items[0].values[3].where.column, 6);
  EXPECT_EQ(items[1].values[0].literal.real, 290.0);
  EXPECT_EQ(items[2].values.size(), 2u);
  EXPECT_EQ(items[2].count(), 2);
}

TEST(Grammar, BlanksBetweenTokensAreIgnored) {
  Parsed p({" T", " $COMPO  NJ = 4 , STIFF ( 1 , 2 ) = 1.5 , 2 , $"});
  EXPECT_TRUE(p.errors().empty());
  const auto& items = p.input.groups.at(0).items;
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].values[0].literal.integer, 4);
  EXPECT_EQ(items[1].subscripts[1].value, 2);
  EXPECT_EQ(items[1].values.size(), 2u);
}

TEST(Grammar, RepeatCounts) {
  Parsed p({" T", " $SYN G(1,1)=3*0.5,2*1,-1,$"});
  EXPECT_TRUE(p.errors().empty());
  const auto& v = p.input.groups.at(0).items.at(0).values;
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].repeat, 3);
  EXPECT_EQ(v[0].literal.real, 0.5);
  EXPECT_EQ(v[0].text, "3*0.5");
  EXPECT_EQ(v[1].repeat, 2);
  EXPECT_EQ(v[2].repeat, 1);
  EXPECT_EQ(p.input.groups[0].items[0].count(), 6);
}

TEST(Grammar, RepeatCountMustBePositive) {
  Parsed p({" T", " $SYN G(1,1)=0*5,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 14, "repeat count");
}

TEST(Grammar, MalformedNumberNamesCardAndColumn) {
  Parsed p({" T", " $COMPO", " AMASS(1,1)=6O.,NJ=4,", " $END"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 3, 13, "malformed number '6O.'");
  // The item goes on: NJ is still read.
  ASSERT_EQ(p.input.groups.at(0).items.size(), 2u);
  EXPECT_EQ(p.input.groups[0].items[1].name, "NJ");
}

TEST(Grammar, NanAndInfAreErrors) {
  Parsed p({" T", " $COMPO AMASS(1,1)=NAN,INF,$"});
  ASSERT_EQ(p.errors().size(), 2u);
  expect_at(p.errors()[0], 2, 20, "'NAN' is a name, not a number");
  expect_at(p.errors()[1], 2, 24, "'INF' is a name, not a number");
}

TEST(Grammar, OverflowAndUnderflow) {
  Parsed p({" T", " $COMPO AMASS(1,1)=1E999,1E-999,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 20, "overflows");
  ASSERT_EQ(p.warnings().size(), 1u);
  expect_at(p.warnings()[0], 2, 26, "underflows to zero");
}

TEST(Grammar, UnknownGroupIsAnErrorNamingIt) {
  Parsed p({" T", " $COMPOS NJ=4,$", " $START NTYPE=4,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 2, "unknown NAMELIST group $COMPOS");
  ASSERT_EQ(p.input.groups.size(), 1u);  // its items are skipped, the next group is read
  EXPECT_EQ(p.input.groups[0].name, "START");
}

TEST(Grammar, GroupNotClosedBeforeTheNextGroup) {
  Parsed p({" T", " $START NTYPE=1,", " $COMPO NJ=4,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 3, 2, "group $START (card 2) is not closed before $COMPO");
  ASSERT_EQ(p.input.groups.size(), 2u);
  EXPECT_FALSE(p.input.groups[0].closed);
  EXPECT_TRUE(p.input.groups[1].closed);
  EXPECT_EQ(p.input.groups[1].items.size(), 1u);
}

TEST(Grammar, GroupNotClosedAtTheEndOfTheDeck) {
  Parsed p({" T", " $START NTYPE=4,"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 2, "not closed before the end of the deck");
}

TEST(Grammar, TrailingGarbageToken) {
  Parsed p({" T", " $START NTYPE=4 5,NEWTAP=0,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 17, "expected ',' or '$' after the values of NTYPE, found '5'");
  ASSERT_EQ(p.input.groups[0].items.size(), 2u);  // recovered at NEWTAP
}

TEST(Grammar, MissingValueAfterEquals) {
  Parsed p({" T", " $START NTYPE=,NEWTAP=1,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 15, "expected a value");
  ASSERT_EQ(p.input.groups[0].items.size(), 1u);
  EXPECT_EQ(p.input.groups[0].items[0].name, "NEWTAP");
}

TEST(Grammar, UnclosedSubscript) {
  Parsed p({" T", " $COMPO AMASS(1,1=5.,NJ=2,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 18, "expected ')'");
  ASSERT_EQ(p.input.groups[0].items.size(), 1u);
  EXPECT_EQ(p.input.groups[0].items[0].name, "NJ");
}

TEST(Grammar, BadSubscript) {
  Parsed p({" T", " $COMPO AMASS(0,1.5)=5.,$"});
  ASSERT_EQ(p.errors().size(), 2u);
  expect_at(p.errors()[0], 2, 15, "subscript '0' of AMASS is not a positive integer");
  expect_at(p.errors()[1], 2, 17, "subscript '1.5'");
  EXPECT_FALSE(p.input.groups[0].items[0].valid);
}

TEST(Grammar, NotAnItem) {
  Parsed p({" T", " $START =4,NTYPE=4,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 9, "expected NAME=value");
  ASSERT_EQ(p.input.groups[0].items.size(), 1u);
}

TEST(Grammar, TextOutsideAGroup) {
  Parsed p({" T", " NJ=4,", " $START NTYPE=4,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 2, 2, "'NJ' outside a NAMELIST group");
  ASSERT_EQ(p.input.groups.size(), 1u);
}

TEST(Grammar, StrayEndIsAWarning) {
  Parsed p({" T", " $START NTYPE=4,$", " $END"});
  EXPECT_TRUE(p.errors().empty());
  ASSERT_EQ(p.warnings().size(), 1u);
  expect_at(p.warnings()[0], 3, 2, "$END outside a group");
}

TEST(Grammar, NoTitleCard) {
  Parsed p({" $START NTYPE=4,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  expect_at(p.errors()[0], 1, 2, "no title card");
  EXPECT_EQ(p.input.groups.size(), 1u);  // still read, to find more errors
}

TEST(Grammar, EmptyDeck) {
  Parsed p({});
  ASSERT_EQ(p.errors().size(), 1u);
  EXPECT_NE(p.errors()[0].message.find("no DYNALIST cards"), std::string::npos);
}

TEST(Grammar, AllErrorsOfADeckAreReported) {
  Parsed p({" T", " $START NTYPE=1 X,$", " $COMPO", " NJ=4O,AMASS(1,1=1,", " DAMP(1,1)=,",
            " STIFF(1,1)=1E999,PHI(1,1)=1,", " $END", " $BOGUS", " $START NTYPE=4,"});
  const auto e = p.errors();
  ASSERT_EQ(e.size(), 7u);
  expect_at(e[0], 2, 17, "expected ','");
  expect_at(e[1], 4, 5, "malformed number '4O'");
  expect_at(e[2], 4, 17, "expected ')'");
  expect_at(e[3], 5, 12, "expected a value");
  expect_at(e[4], 6, 13, "overflows");
  expect_at(e[5], 8, 2, "unknown NAMELIST group $BOGUS");
  expect_at(e[6], 9, 2, "not closed before the end of the deck");
  // Error diagnostics carry the card image for the caret.
  EXPECT_EQ(e[1].card_image, " NJ=4O,AMASS(1,1=1,");
}

TEST(Grammar, AnyDollarInsideAGroupEndsIt) {
  // As $END does: '$' ends the group and the rest of the card is not read.
  Parsed p({" T", " $COMPO NJ=4,", " $BOGUS", " $START NTYPE=4,$"});
  EXPECT_TRUE(p.errors().empty());
  ASSERT_EQ(p.input.groups.size(), 2u);
  EXPECT_TRUE(p.input.groups[0].closed);
  EXPECT_EQ(p.input.groups[0].last_card, 3);
}

// The error limit is the sink's state, not an exception: the parse goes on to the end of the
// deck, the sink keeps the first 50 errors and the note that it stopped, and counts the rest.
TEST(Grammar, ErrorLimitStopsKeepingNotParsing) {
  std::vector<std::string> cards{" T", " $COMPO"};
  for (int k = 0; k < 80; ++k) cards.push_back(" NJ=4O,");
  diag::Sink sink(50);
  std::string bytes;
  for (const auto& c : cards) bytes += c + "\n";
  card::CardDeck deck = card::read_cards("g", bytes, {}, sink);
  card::Reporter report(sink, &deck);
  EXPECT_NO_THROW(parse(deck, report));
  EXPECT_TRUE(sink.limit_reached());
  EXPECT_GE(sink.error_count(), 80u);  // every malformed NJ counted, kept or not
  std::size_t kept = 0;
  for (const auto& d : sink.all()) kept += d.severity == diag::Severity::error;
  EXPECT_EQ(kept, 50u);
  ASSERT_FALSE(sink.all().empty());
  EXPECT_EQ(sink.all().back().message, "stopping after 50 errors");
}

}  // namespace
}  // namespace dynalist::namelist
