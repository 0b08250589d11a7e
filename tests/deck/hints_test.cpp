// The deck builder's repair hints: a name one letter from exactly one name of its group,
// never a guess between two; the ',' read as '.' that only the variable's type and room
// decide (NJ=4., NMODE2(1)=4.0, MODES(1,1)=1.2.3.4., PRENAM(1)=1.00.2.00.1.00.).
#include <gtest/gtest.h>

#include "deck/read.hpp"

namespace dynalist::deck {
namespace {

struct Read {
  diag::Sink sink{1000};
  explicit Read(const std::vector<std::string>& cards) {
    std::string bytes;
    for (const auto& c : cards) bytes += c + "\n";
    try {
      read_deck("h.deck", bytes, {}, sink);
    } catch (const diag::InputError&) {
    }
  }
  // The error at (card, column).
  const diag::Diagnostic* at(int card, int column) const {
    for (const auto& d : sink.all())
      if (d.severity == diag::Severity::error && d.where.card == card && d.where.column == column)
        return &d;
    return nullptr;
  }
};

std::vector<std::string> deck(const std::string& group, const std::vector<std::string>& body) {
  std::vector<std::string> cards{" T", " $START NTYPE=1,$", " " + group};  // cards 1-3
  cards.insert(cards.end(), body.begin(), body.end());                     // from card 4
  cards.push_back(" $END");
  cards.push_back(" $START NTYPE=4,$END");
  return cards;
}

void expect_fix(const diag::Diagnostic* d, const std::string& hint, int column,
                const std::string& old_text, const std::string& new_text) {
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->hint, hint) << d->message;
  ASSERT_TRUE(d->fixit) << d->message;
  EXPECT_EQ(d->fixit->where.column, column);
  EXPECT_EQ(d->fixit->old_text, old_text);
  EXPECT_EQ(d->fixit->new_text, new_text);
}

TEST(DeckHints, ANameOneLetterFromExactlyOneName) {
  const Read r({" T", " $START NIYPE=4,$END"});
  expect_fix(r.at(2, 9), "did you mean NTYPE?", 9, "NIYPE", "NTYPE");
  EXPECT_NE(r.at(2, 9)->message.find("unknown name NIYPE in $START"), std::string::npos);
  const Read c(deck("$COMPO", {" CCMNAM=1.,NJ=1,NPIGS=1,NFREF=0,PHI(1,1)=1,"}));
  expect_fix(c.at(4, 2), "did you mean COMNAM?", 2, "CCMNAM", "COMNAM");
  expect_fix(c.at(4, 17), "did you mean NRIGS?", 17, "NPIGS", "NRIGS");
  expect_fix(c.at(4, 25), "did you mean NFREE?", 25, "NFREF", "NFREE");
}

TEST(DeckHints, ANameOneLetterFromTwoNamesIsNotGuessed) {
  const Read r(deck("$COMPO", {" COMNAM=1.,NJ=1,NRIGS=1,ISYMX=1,PHI(1,1)=1,"}));
  const diag::Diagnostic* d = r.at(4, 25);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->hint, "did you mean ISYMC or ISYMK?");
  EXPECT_FALSE(d->fixit);
}

TEST(DeckHints, AnIntegerVariableSaysWhatItsListIs) {
  // NJ=4. with only '$' after it: the grammar cannot tell; NJ is INTEGER.
  const Read nj(deck("$COMPO", {" NJ=4.$"}));
  expect_fix(nj.at(4, 5), "did you mean '4,'?", 6, ".", ",");
  // NJ=8.5 is no list of one integer: the error stands alone.
  const Read real(deck("$COMPO", {" NJ=8.5,"}));
  ASSERT_NE(real.at(4, 5), nullptr);
  EXPECT_FALSE(real.at(4, 5)->fixit);
  // NMODE2's length is the number of values given: 4.0 may be two.
  const Read nmode2({" T", " $START NTYPE=2,$", " $EDITT NMODE2(1)=4.0,", " MODES(1,1)=1,2,3,4,",
                     " $END", " $START NTYPE=4,$END"});
  expect_fix(nmode2.at(3, 19), "did you mean '4,0'?", 20, ".", ",");
  // MODES is INTEGER, with room for NMODE2(1)=4 rows: the grammar's text alone cannot tell
  // 1,2,3,4, from 1.2,3.4, and the builder gives the hint.
  const Read modes({" T", " $START NTYPE=2,$", " $EDITT NMODE2(1)=4,0,", " MODES(1,1)=1.2.3.4.",
                    " $END", " $START NTYPE=4,$END"});
  expect_fix(modes.at(4, 13), "did you mean '1,2,3,4,'?", 14, ".2.3.4.", ",2,3,4,");
}

TEST(DeckHints, TheRoomOfAListDecidesItsRepair) {
  // PRENAM has NCOMP=3 names: of the ways to read the dots, one gives three.
  const Read r({" T", " $START NTYPE=3,$", " $SYN NCOMP=3,NROWG=1,", " PRENAM(1)=1.00.2.00.1.00.",
                " $END", " $START NTYPE=4,$END"});
  expect_fix(r.at(4, 12), "did you mean '1.00,2.00,1.00,'?", 16, ".2.00.1.00.", ",2.00,1.00,");
  // With room for fewer, no repair is sensible: the hint is withdrawn.
  const Read two({" T", " $START NTYPE=3,$", " $SYN NCOMP=2,NROWG=1,", " PRENAM(1)=1+2+3,", " $END",
                  " $START NTYPE=4,$END"});
  const diag::Diagnostic* d = two.at(4, 12);
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->hint.empty());
  EXPECT_FALSE(d->fixit);
}

}  // namespace
}  // namespace dynalist::deck
