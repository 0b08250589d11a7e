// The report's Table 8 deck, read card by card into its model, element by element, with
// the card and column every value came from.
#include <gtest/gtest.h>

#include <variant>

#include "deck/read.hpp"

namespace dynalist::deck {
namespace {

const std::string kDeck = DYNALIST_SOURCE_DIR "/legacy/table8-two-axle.deck";

deck::Run read_table8(diag::Sink& sink) {
  return read_deck_file(kDeck, {}, sink);
}

TEST(Table8, ReadsWithoutErrorsOrWarnings) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  for (const auto& d : sink.all()) {
    EXPECT_EQ(d.severity, diag::Severity::note) << diag::format(d);
  }
  EXPECT_EQ(run.source_file, kDeck);
}

TEST(Table8, JobDeck) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  ASSERT_EQ(run.job.control_cards.size(), 8u);
  EXPECT_EQ(run.job.control_cards[0].text, "$SEQUENCE,CAS.");
  EXPECT_EQ(run.job.control_cards[0].card, 1);
  EXPECT_EQ(run.job.control_cards[7].text, "TEMP.");
  EXPECT_EQ(run.job.control_cards[7].card, 8);
  ASSERT_TRUE(run.job.job.has_value());
  EXPECT_EQ(run.job.job->name, "JOB");
  EXPECT_EQ(run.job.job->card, 3);
  EXPECT_EQ(run.job.job->cm_words, 0250000);  // octal on the card
  EXPECT_EQ(run.job.job->time_limit_seconds, 0300);
  EXPECT_EQ(run.job.job->priority, 6);
  EXPECT_TRUE(run.job.had_separators);
  EXPECT_TRUE(run.job.had_end_of_information);
}

TEST(Table8, Title) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  EXPECT_EQ(run.title, "TWO TRUCK AND SINGLE BODY VEHICLE TEST *** RUN BY J.J. LANZA");
  EXPECT_EQ(run.title_card, 10);
}

TEST(Table8, Steps) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  ASSERT_EQ(run.steps.size(), 5u);
  EXPECT_EQ(run.steps[0].ntype(), 1);
  EXPECT_EQ(run.steps[1].ntype(), 1);
  EXPECT_EQ(run.steps[2].ntype(), 2);
  EXPECT_EQ(run.steps[3].ntype(), 3);
  EXPECT_EQ(run.steps[4].ntype(), 4);
  EXPECT_EQ(run.steps[0].where.card, 11);
  EXPECT_EQ(run.steps[0].where.column, 2);
  EXPECT_EQ(run.steps[0].cards.front(), 11);
  EXPECT_EQ(run.steps[0].cards.back(), 26);
  EXPECT_EQ(run.steps[1].cards.front(), 27);
  EXPECT_EQ(run.steps[1].cards.back(), 36);
  EXPECT_EQ(run.steps[4].cards, std::vector<int>{53});
  EXPECT_EQ(std::get<Segment1>(run.steps[0].body).newtap, 0);
  EXPECT_EQ(std::get<Segment1>(run.steps[1].body).newtap, 1);
}

TEST(Table8, Component1) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  const Component& c = std::get<Segment1>(run.steps[0].body).component;
  EXPECT_EQ(c.comnam, 1.0);
  EXPECT_EQ(c.nj, 4);
  EXPECT_EQ(c.ifout, 0);
  EXPECT_EQ(c.ncon, 2);
  EXPECT_EQ(c.nrigs, 0);
  EXPECT_EQ(c.nfree, 2);
  EXPECT_EQ(c.isymc, 1);
  EXPECT_EQ(c.isymk, 1);
  Matrix amass(4, 4);
  amass(0, 0) = 60.0;
  amass(1, 1) = 290.0;
  EXPECT_EQ(c.amass, amass);
  Matrix damp(4, 4);
  damp(0, 0) = 1.33e4;
  damp(1, 1) = 8.33e4;
  EXPECT_EQ(c.damp, damp);
  const double stiff[4][4] = {
      {5e5, -6e6, -5e5, 0}, {2.82e5, 3e7, 0, -3e7}, {-5e5, 0, 5e5, 0}, {0, -3e7, 0, 3e7}};
  ASSERT_EQ(c.stiff.rows, 4);
  ASSERT_EQ(c.stiff.cols, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(c.stiff(i, j), stiff[i][j]) << i << "," << j;
  EXPECT_EQ(c.stiff(0, 1), -6e6);
  Matrix phi(4, 4);
  phi(0, 2) = phi(1, 3) = phi(2, 0) = phi(3, 1) = 1.0;
  EXPECT_EQ(c.phi, phi);
  EXPECT_EQ(c.ncorcn, (std::vector<int>{1, 2}));

  const Origins& o = run.steps[0].origins;
  const SourceRef s12 = o.of("STIFF", 1, 2);
  EXPECT_EQ(s12.card, 21);
  EXPECT_EQ(s12.column, 13);
  EXPECT_EQ(s12.file, kDeck);
  EXPECT_EQ(o.of("STIFF", 2, 1).card, 20);  // 2.82E5, second value of STIFF(1,1)=
  EXPECT_EQ(o.of("STIFF", 2, 1).column, 17);
  EXPECT_EQ(o.of("STIFF", 4, 4).card, 23);
  EXPECT_EQ(o.of("STIFF", 4, 4).column, 22);
  EXPECT_EQ(o.of("NJ").card, 14);
  EXPECT_EQ(o.of("NJ").column, 17);
  EXPECT_EQ(o.of("NTYPE").card, 11);
  EXPECT_EQ(o.of("NTYPE").column, 15);
  EXPECT_EQ(o.of("PHI", 4, 2).card, 25);
  EXPECT_EQ(o.of("PHI", 4, 2).column, 44);
  EXPECT_EQ(o.of("NCORCN", 2).column, 22);
  EXPECT_TRUE(o.has("AMASS", 2, 2));
  EXPECT_FALSE(o.has("AMASS", 1, 2));
}

TEST(Table8, Component2) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  const Component& c = std::get<Segment1>(run.steps[1].body).component;
  EXPECT_EQ(c.comnam, 2.0);
  EXPECT_EQ(c.nj, 2);
  EXPECT_EQ(c.ncon, 0);
  EXPECT_EQ(c.nrigs, 2);
  EXPECT_EQ(c.nfree, 0);
  Matrix amass(2, 2);
  amass(0, 0) = 250.0;
  amass(1, 1) = 2800.0;
  EXPECT_EQ(c.amass, amass);
  EXPECT_EQ(c.damp, Matrix(2, 2));
  EXPECT_EQ(c.stiff, Matrix(2, 2));
  Matrix phi(2, 2);
  phi(0, 0) = phi(1, 1) = 1.0;
  EXPECT_EQ(c.phi, phi);
  EXPECT_TRUE(c.ncorcn.empty());
}

TEST(Table8, Edit) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  const Segment2& s = std::get<Segment2>(run.steps[2].body);
  EXPECT_EQ(s.nmode2, (std::vector<int>{4, 0}));
  ASSERT_EQ(s.modes.size(), 2u);
  EXPECT_EQ(s.modes[0], (std::vector<int>{1, 2, 3, 4}));
  EXPECT_TRUE(s.modes[1].empty());
  EXPECT_EQ(run.steps[2].origins.of("MODES", 3, 1).card, 41);
  EXPECT_EQ(run.steps[2].origins.of("MODES", 3, 1).column, 17);
}

TEST(Table8, Synthesis) {
  diag::Sink sink;
  deck::Run run = read_table8(sink);
  const Segment3& s = std::get<Segment3>(run.steps[3].body);
  EXPECT_EQ(s.ifout, 0);
  EXPECT_EQ(s.ncomp, 3);
  EXPECT_EQ(s.nrowg, 4);
  EXPECT_EQ(s.prenam, (std::vector<double>{1.0, 2.0, 1.0}));
  // The G printed in section 4.2 of the report.
  const double g[4][10] = {{0, 0, 1, 0, -1, -4, 0, 0, 0, 0},
                           {0, 0, 0, 1, 0, -1, 0, 0, 0, 0},
                           {0, 0, 0, 0, -1, 4, 0, 0, 1, 0},
                           {0, 0, 0, 0, 0, -1, 0, 0, 0, 1}};
  ASSERT_EQ(s.g.rows, 4);
  ASSERT_EQ(s.g.cols, 10);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 10; ++j) EXPECT_EQ(s.g(i, j), g[i][j]) << i << "," << j;
  EXPECT_EQ(s.iarang, (std::vector<int>{1, 2, 7, 8, 5, 6, 3, 4, 9, 10}));
  EXPECT_EQ(run.steps[3].origins.of("G", 4, 10).card, 48);
  EXPECT_EQ(run.steps[3].origins.of("G", 4, 10).column, 37);
}

}  // namespace
}  // namespace dynalist::deck
