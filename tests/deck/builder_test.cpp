// The deck builder's semantic rules (DECK.md, NAMELIST input), each diagnostic with the
// card and column of the item or value that carries the bad value.
#include <gtest/gtest.h>

#include <variant>

#include "deck/limits.hpp"
#include "deck/read.hpp"

namespace dynalist::deck {
namespace {

struct Result {
  diag::Sink sink{1000};
  std::optional<deck::Run> run;
  bool threw = false;

  explicit Result(const std::vector<std::string>& cards) {
    std::string bytes;
    for (const auto& c : cards) bytes += c + "\n";
    try {
      run = read_deck("b.deck", bytes, {}, sink);
    } catch (const diag::InputError&) {
      threw = true;
    }
  }
  std::vector<diag::Diagnostic> of(diag::Severity s) const {
    std::vector<diag::Diagnostic> out;
    for (const auto& d : sink.all())
      if (d.severity == s) out.push_back(d);
    return out;
  }
  std::vector<diag::Diagnostic> errors() const { return of(diag::Severity::error); }
  std::vector<diag::Diagnostic> warnings() const { return of(diag::Severity::warning); }
};

void expect_at(const diag::Diagnostic& d, int card, int column, const std::string& text) {
  EXPECT_EQ(d.where.card, card) << d.message;
  EXPECT_EQ(d.where.column, column) << d.message;
  EXPECT_NE(d.message.find(text), std::string::npos) << d.message;
}

// Title, $START NTYPE=1, $COMPO with the given cards, then NTYPE=4.
std::vector<std::string> compo(std::vector<std::string> body) {
  std::vector<std::string> cards{" T", " $START NTYPE=1,$", " $COMPO"};  // cards 1-3
  for (auto& b : body) cards.push_back(std::move(b));                    // from card 4
  cards.push_back(" $END");
  cards.push_back(" $START NTYPE=4,$END");
  return cards;
}

const Component& component_of(const Result& r) {
  return std::get<Segment1>(r.run->steps.at(0).body).component;
}

TEST(Builder, MinimalComponent) {
  Result r(compo({" NJ=2,NCON=0,NRIGS=2,NFREE=0,AMASS(1,1)=1,2,PHI(1,1)=1,PHI(2,2)=1,"}));
  ASSERT_FALSE(r.threw) << diag::format(r.errors().at(0));
  const Component& c = component_of(r);
  EXPECT_EQ(c.amass(1, 0), 2.0);  // an integer constant in a REAL variable is converted
  EXPECT_EQ(c.damp, Matrix(2, 2));
  ASSERT_EQ(r.run->steps.size(), 2u);
  EXPECT_EQ(r.run->steps[0].cards, (std::vector<int>{2, 3, 4, 5}));
}

TEST(Builder, ScalarsMayFollowTheArraysTheySize) {
  Result r(compo({" AMASS(2,2)=5.,PHI(1,1)=1,PHI(2,2)=1,", " NJ=2,NRIGS=2,"}));
  ASSERT_FALSE(r.threw) << diag::format(r.errors().at(0));
  EXPECT_EQ(component_of(r).amass(1, 1), 5.0);
}

TEST(Builder, UnknownNameListsTheGroupsNames) {
  Result r(compo({" NJ=1,NRIGS=1,PHI=1,AMAS(1,1)=1.,"}));
  ASSERT_TRUE(r.threw);
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 4, 21, "unknown name AMAS in $COMPO");
  EXPECT_NE(r.errors()[0].message.find("COMNAM, NJ, IFOUT, NCON, NRIGS, NFREE, ISYMC, ISYMK, "
                                       "AMASS, DAMP, STIFF, NCORCN, PHI"),
            std::string::npos);
}

TEST(Builder, RealConstantForAnIntegerVariableIsAnError) {
  Result r(compo({" NJ=8.5,"}));
  ASSERT_TRUE(r.threw);
  expect_at(r.errors().at(0), 4, 5, "NJ is INTEGER: the real constant '8.5' is not allowed");
}

TEST(Builder, SameElementTwiceWarnsAndTheLaterValueStands) {
  Result r(compo({" NJ=1,NRIGS=1,PHI=1,AMASS(1,1)=1.,", " AMASS(1,1)=2.,NJ=1,"}));
  ASSERT_FALSE(r.threw);
  EXPECT_EQ(component_of(r).amass(0, 0), 2.0);
  const auto w = r.warnings();
  ASSERT_EQ(w.size(), 2u);
  expect_at(w[0], 5, 16, "NJ is given again (first on card 4)");
  expect_at(w[1], 5, 13, "AMASS(1,1) is given twice; the later value stands");
}

TEST(Builder, WrongNumberOfSubscripts) {
  Result r(compo({" NJ(1)=1,AMASS(1)=1.,NCORCN(1,1)=1,"}));
  const auto e = r.errors();
  ASSERT_GE(e.size(), 3u);
  expect_at(e[0], 4, 2, "NJ is a scalar: no subscript allowed");
  expect_at(e[1], 4, 10, "AMASS is a matrix: give 2 subscripts or none, not 1");
  expect_at(e[2], 4, 22, "NCORCN is a vector: give 1 subscript or none, not 2");
}

TEST(Builder, SubscriptOutOfRange) {
  Result r(compo({" NJ=2,NRIGS=2,PHI(1,1)=1,1,", " AMASS(3,1)=1.,STIFF(1,3)=1.,"}));
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 2u);
  expect_at(e[0], 5, 8, "AMASS(3,1): row subscript out of range 1..2 (NJ=2)");
  expect_at(e[1], 5, 24, "STIFF(1,3): column subscript out of range 1..2 (NJ=2)");
}

TEST(Builder, ListRunningPastTheLastRowOfItsColumn) {
  Result r(compo({" NJ=2,NRIGS=2,PHI(1,1)=1,PHI(2,2)=1,", " STIFF(1,1)=1.,2.,", "   3.,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 6, 4, "STIFF: the list runs past row 2 of column 1 (NJ=2)");
}

TEST(Builder, RepeatRunningPastTheEnd) {
  Result r(compo({" NJ=2,NRIGS=2,PHI(1,1)=1,PHI(2,2)=1,AMASS=1000000*1.,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 4, 43, "the list runs past row 2");
}

TEST(Builder, SymmetricInputMirrorsTheUpperTriangle) {
  Result r(compo({" NJ=2,NRIGS=2,PHI(1,1)=1,PHI(2,2)=1,ISYMC=0,ISYMK=0,",
                  " DAMP(1,1)=1.,DAMP(1,2)=2.,3.,STIFF(1,2)=7.,"}));
  ASSERT_FALSE(r.threw);
  const Component& c = component_of(r);
  EXPECT_EQ(c.damp(0, 1), 2.0);
  EXPECT_EQ(c.damp(1, 0), 2.0);
  EXPECT_EQ(c.damp(1, 1), 3.0);
  EXPECT_EQ(c.stiff(1, 0), 7.0);
  // The mirrored element remembers where its value was punched.
  EXPECT_EQ(r.run->steps[0].origins.of("DAMP", 2, 1).column, 25);
}

TEST(Builder, BelowTheDiagonalWithIsymcZeroIsAnError) {
  Result r(compo({" NJ=2,NRIGS=2,PHI(1,1)=1,PHI(2,2)=1,ISYMC=0,", " DAMP(1,1)=1.,2.,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 5, 15, "DAMP(2,1) is below the diagonal but ISYMC=0");
}

TEST(Builder, PhiColumnBeyondTheOrderedCoordinates) {
  Result r(compo({" NJ=2,NCON=1,NRIGS=0,NFREE=1,NCORCN=1,", " PHI(1,1)=1,PHI(2,3)=1,"}));
  ASSERT_GE(r.errors().size(), 1u);
  expect_at(r.errors()[0], 5, 19,
            "PHI(2,3): column subscript out of range 1..2 "
            "(NCON+NRIGS+NFREE=2)");
}

TEST(Builder, NcorcnMustHaveNfreeDistinctCoordinates) {
  Result a(compo({" NJ=3,NFREE=3,PHI(1,1)=1,1,1,NCORCN=1,2,"}));
  ASSERT_EQ(a.errors().size(), 1u);
  expect_at(a.errors()[0], 4, 30, "NCORCN has 2 values but NFREE=3");
  Result b(compo({" NJ=3,NFREE=3,PHI(1,1)=1,1,1,NCORCN=1,2,2,"}));
  ASSERT_EQ(b.errors().size(), 1u);
  expect_at(b.errors()[0], 4, 41, "NCORCN(3)=2 repeats a free coordinate");
  Result c(compo({" NJ=3,NFREE=2,PHI(1,1)=1,1,NCORCN=1,5,"}));
  ASSERT_EQ(c.errors().size(), 1u);
  expect_at(c.errors()[0], 4, 37, "NCORCN(2)=5 is not a coordinate 1..3");
  Result d(compo({" NJ=3,NFREE=2,PHI(1,1)=1,1,"}));
  ASSERT_EQ(d.errors().size(), 1u);
  expect_at(d.errors()[0], 4, 7, "NFREE=2 but NCORCN (the free coordinates) is not given");
  Result e(compo({" NJ=3,NFREE=2,PHI(1,1)=1,1,NCORCN=1,2,3,"}));
  ASSERT_EQ(e.errors().size(), 1u);
  expect_at(e.errors()[0], 4, 28, "NCORCN has 3 values but NFREE=2");
}

TEST(Builder, HugeSizesAreRefusedBeforeAnythingIsAllocated) {
  Result r(compo({" NJ=2000000000,NRIGS=1,AMASS(1,1)=1.,"}));
  ASSERT_TRUE(r.threw);
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 4, 2,
            "NJ=2000000000 is out of range 1.." + std::to_string(limits::kMaxNJ));
}

TEST(Builder, StepsFollowTheirStart) {
  Result a({" T", " $START NTYPE=1,$", " $SYN NCOMP=1,$", " $START NTYPE=4,$"});
  expect_at(a.errors().at(0), 3, 2, "$START NTYPE=1 must be followed by $COMPO, not $SYN");
  Result b({" T", " $COMPO NJ=1,$", " $START NTYPE=4,$"});
  expect_at(b.errors().at(0), 2, 2, "$COMPO without a $START ahead of it");
  Result c({" T", " $START NEWTAP=1,$", " $START NTYPE=4,$"});
  expect_at(c.errors().at(0), 2, 2, "$START without NTYPE");
  Result d({" T", " $START NTYPE=7,$"});
  expect_at(d.errors().at(0), 2, 15, "NTYPE=7: must be 1, 2, 3 or 4");
}

TEST(Builder, CardsAfterNtype4AreAWarning) {
  Result r({" T", " $START NTYPE=4,$END", " $START NTYPE=2,$"});
  ASSERT_FALSE(r.threw);
  ASSERT_EQ(r.run->steps.size(), 1u);
  EXPECT_EQ(r.run->steps[0].ntype(), 4);
  ASSERT_EQ(r.warnings().size(), 1u);
  expect_at(r.warnings()[0], 3, 2, "after $START NTYPE=4");
}

TEST(Builder, MissingNtype4IsAWarning) {
  Result r({" T", " $START NTYPE=2,$", " $EDITT NMODE2=0,$"});
  ASSERT_FALSE(r.threw);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].message.find("no $START NTYPE=4"), std::string::npos);
}

std::vector<std::string> editt(std::string body) {
  return {" T", " $START NTYPE=2,$", " $EDITT", body, " $END", " $START NTYPE=4,$"};
}

TEST(Builder, EditLengthsFromTheValuesGiven) {
  Result r(editt(" NMODE2(1)=2,0,3,MODES(1,3)=5,6,7,MODES(1,1)=1,2,"));
  ASSERT_FALSE(r.threw) << diag::format(r.errors().at(0));
  const Segment2& s = std::get<Segment2>(r.run->steps[0].body);
  EXPECT_EQ(s.nmode2, (std::vector<int>{2, 0, 3}));
  EXPECT_EQ(s.modes[0], (std::vector<int>{1, 2}));
  EXPECT_TRUE(s.modes[1].empty());
  EXPECT_EQ(s.modes[2], (std::vector<int>{5, 6, 7}));
}

TEST(Builder, EditModesMissingOrOutOfRange) {
  Result a(editt(" NMODE2(1)=3,MODES(1,1)=1,2,"));
  ASSERT_EQ(a.errors().size(), 1u);
  EXPECT_NE(a.errors()[0].message.find("MODES(3,1) is not given"), std::string::npos);
  Result b(editt(" NMODE2(1)=1,MODES(1,2)=1,"));
  ASSERT_EQ(b.errors().size(), 2u);  // and then MODES(1,1) is not given
  expect_at(b.errors()[0], 4, 22, "MODES(1,2): column subscript out of range 1..1");
  Result c(editt(" NMODE2(1)=1,MODES(1,1)=1.5,"));
  expect_at(c.errors().at(0), 4, 25, "MODES is INTEGER");
}

std::vector<std::string> syn(std::vector<std::string> body) {
  std::vector<std::string> cards{" T", " $START NTYPE=3,$", " $SYN"};
  for (auto& b : body) cards.push_back(std::move(b));
  cards.push_back(" $END");
  cards.push_back(" $START NTYPE=4,$");
  return cards;
}

TEST(Builder, SynthesisShapes) {
  Result r(syn({" NCOMP=2,NROWG=1,PRENAM=1.,2.,G(1,2)=1,G(1,3)=-1,IARANG=1,3,2,"}));
  ASSERT_FALSE(r.threw) << diag::format(r.errors().at(0));
  const Segment3& s = std::get<Segment3>(r.run->steps[0].body);
  EXPECT_EQ(s.g.rows, 1);
  EXPECT_EQ(s.g.cols, 3);
  EXPECT_EQ(s.prenam, (std::vector<double>{1.0, 2.0}));
}

TEST(Builder, GColumnBeyondIarang) {
  Result r(syn({" NCOMP=1,NROWG=1,PRENAM=1.,IARANG=1,2,", " G(1,1)=1,G(1,3)=-1,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 5, 15, "G(1,3): column subscript out of range 1..2 (IARANG has 2");
}

TEST(Builder, GRowBeyondNrowg) {
  Result r(syn({" NCOMP=1,NROWG=1,PRENAM=1.,IARANG=1,2,", " G(1,1)=1,-1,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 5, 11, "G: the list runs past row 1 of column 1 (NROWG=1)");
}

TEST(Builder, IarangMustBeAPermutation) {
  Result r(syn({" NCOMP=1,NROWG=1,PRENAM=1.,G=1,IARANG=1,1,4,"}));
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 2u);
  expect_at(e[0], 4, 41, "IARANG(2)=1 repeats IARANG(1)");
  expect_at(e[1], 4, 43, "IARANG(3)=4 is out of range 1..3");
}

TEST(Builder, PrenamLengthMustBeNcomp) {
  Result a(syn({" NCOMP=3,NROWG=1,PRENAM=1.,2.,G=1,IARANG=1,2,"}));
  ASSERT_EQ(a.errors().size(), 1u);
  expect_at(a.errors()[0], 4, 18, "PRENAM has 2 names but NCOMP=3");
  Result b(syn({" NCOMP=1,NROWG=1,PRENAM=1.,2.,G=1,IARANG=1,2,"}));
  ASSERT_EQ(b.errors().size(), 1u);
  expect_at(b.errors()[0], 4, 28, "PRENAM: the list runs past the end");
}

TEST(Builder, NrowgMoreThanTheColumnsOfG) {
  Result r(syn({" NCOMP=1,NROWG=3,PRENAM=1.,G=1,IARANG=1,2,"}));
  ASSERT_EQ(r.errors().size(), 1u);
  expect_at(r.errors()[0], 4, 10, "NROWG=3 but G has only 2 columns");
}

TEST(Builder, HugeGIsRefused) {
  Result r(syn({" NCOMP=1,NROWG=20000,PRENAM=1.,G(1,99999)=1,"}));
  ASSERT_TRUE(r.threw);
  bool refused = false;
  for (const auto& e : r.errors())
    if (e.message.find("elements; at most") != std::string::npos) refused = true;
  EXPECT_TRUE(refused);
}

TEST(Builder, ErrorsInSeveralStepsAreAllReported) {
  std::vector<std::string> cards{" T",
                                 " $START NTYPE=1,$",
                                 " $COMPO NJ=1.5,$",
                                 " $START NTYPE=2,$",
                                 " $EDITT NMODE2=1,MODES=0,$",
                                 " $START NTYPE=3,$",
                                 " $SYN NCOMP=1,NROWG=1,PRENAM=1.,G=1,IARANG=2,$",
                                 " $START NTYPE=4,$"};
  Result r(cards);
  ASSERT_TRUE(r.threw);
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].where.card, 3);
  EXPECT_EQ(e[1].where.card, 3);  // NJ missing after the bad value
  EXPECT_EQ(e[2].where.card, 5);
  EXPECT_EQ(e[3].where.card, 7);
}

TEST(ReadDeck, MissingFileIsAnError) {
  diag::Sink sink;
  EXPECT_THROW(read_deck_file("/nonexistent/deck", {}, sink), diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.all()[0].message.find("cannot open"), std::string::npos);
}

TEST(ReadDeck, NotesSayTheCharsetAndTheImpliedEndOfInformation) {
  diag::Sink sink;
  read_deck("n.deck", " T\n $START NTYPE=4,$\n", {}, sink);
  int notes = 0;
  for (const auto& d : sink.all()) notes += d.severity == diag::Severity::note;
  EXPECT_EQ(notes, 2);
  EXPECT_EQ(sink.error_count(), 0u);
}

TEST(JobCard, OctalFieldsAndUnknownControlCards) {
  diag::Sink sink;
  deck::Run run = read_deck(
      "j.deck", "JOB1,CM70000,T100,P2.\nFOO,X.\nREWIND(TAPE1)\n7/8/9\n T\n $START NTYPE=4,$\n", {},
      sink);
  ASSERT_TRUE(run.job.job);
  EXPECT_EQ(run.job.job->name, "JOB1");
  EXPECT_EQ(run.job.job->cm_words, 070000);
  EXPECT_EQ(run.job.job->time_limit_seconds, 64);
  EXPECT_EQ(run.job.job->priority, 2);
  EXPECT_EQ(run.job.control_cards.size(), 3u);
  int warnings = 0;
  for (const auto& d : sink.all())
    if (d.severity == diag::Severity::warning) {
      ++warnings;
      EXPECT_EQ(d.where.card, 2);
      EXPECT_NE(d.message.find("unknown control card 'FOO'"), std::string::npos);
    }
  EXPECT_EQ(warnings, 1);
}

TEST(JobCard, NonOctalDigitIsAnError) {
  diag::Sink sink;
  EXPECT_THROW(read_deck("j.deck", "JOB,CM250009,T300.\n7/8/9\n T\n $START NTYPE=4,$\n", {}, sink),
               diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  for (const auto& d : sink.all())
    if (d.severity == diag::Severity::error) {
      EXPECT_EQ(d.where.card, 1);
      EXPECT_EQ(d.where.column, 5);
    }
}

}  // namespace
}  // namespace dynalist::deck
