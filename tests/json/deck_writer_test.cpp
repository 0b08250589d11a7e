// run_to_deck: the card rules, the report's layout, and lists long enough to span cards.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "json/model_json.hpp"
#include "model_fixtures.hpp"

namespace dynalist::json {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool is_separator(const std::string& line) {
  return line == "7/8/9" || line == "6/7/8/9";
}

// Every DYNALIST card (after the 7/8/9) starts in column 2, and no card exceeds 80 columns;
// lists are broken after a comma, so every data card (not the title, not a $ card) ends in ','.
void expect_card_rules(const std::string& deck_text, bool has_control_cards) {
  bool in_dynalist = !has_control_cards;
  bool title_seen = false;
  for (const auto& line : lines_of(deck_text)) {
    EXPECT_LE(line.size(), 80u) << line;
    for (char c : line) EXPECT_TRUE(c >= ' ' && c <= '~') << line;
    if (is_separator(line)) {
      in_dynalist = line == "7/8/9";
      continue;
    }
    if (!in_dynalist) continue;
    ASSERT_FALSE(line.empty());
    EXPECT_EQ(line[0], ' ') << line;
    if (!title_seen) {
      title_seen = true;
      continue;
    }
    if (line.find('$') == std::string::npos) {
      EXPECT_EQ(line.back(), ',') << line;
    }
  }
  EXPECT_TRUE(title_seen);
}

TEST(RunToDeck, Table8LayoutOfTheReport) {
  const std::string text = run_to_deck(testing::table8_run());
  expect_card_rules(text, true);
  const std::string expected =
      "$SEQUENCE,CAS.\n"
      "$CHARGE,57901R3-001.\n"
      "JOB,CM250000,T300,P6.\n"
      "ATTACH(LGO,CASB)\n"
      "SET(0)\n"
      "LOAD(LGO)\n"
      "NOGO.\n"
      "TEMP.\n"
      "7/8/9\n"
      " TWO TRUCK AND SINGLE BODY VEHICLE TEST *** RUN BY J.J. LANZA\n"
      " $START NTYPE=1,NEWTAP=0,\n"
      " $END\n"
      " $COMPO\n"
      " COMNAM=1.00,NJ=4,\n"
      " IFOUT=0,\n"
      " NCON=2,NRIGS=0,\n"
      " ISYMC=1,ISYMK=1,\n"
      " AMASS(1,1)=60.,AMASS(2,2)=290.,\n"
      " DAMP(1,1)=13300.,DAMP(2,2)=83300.,\n"
      " STIFF(1,1)=5E5,2.82E5,-5E5,\n"
      " STIFF(1,2)=-6E6,3E7,0,-3E7,\n"
      " STIFF(1,3)=-5E5,0,5E5,\n"
      " STIFF(2,4)=-3E7,0,3E7,\n"
      " NFREE=2,NCORCN(1)=1,2,\n"
      " PHI(3,1)=1.,PHI(4,2)=1.,PHI(1,3)=1.,PHI(2,4)=1.,\n"
      " $END\n"
      " $START NTYPE=1,NEWTAP=1,\n"
      " $END\n"
      " $COMPO\n"
      " COMNAM=2.00,NJ=2,\n"
      " IFOUT=0,\n"
      " NCON=0,NRIGS=2,\n"
      " ISYMC=1,ISYMK=1,\n"
      " AMASS(1,1)=250.,AMASS(2,2)=2800.,\n"
      " NFREE=0,\n"
      " PHI(1,1)=1.,PHI(2,2)=1.,\n"
      " $END\n"
      " $START NTYPE=2,\n"
      " $END\n"
      " $EDITT\n"
      " NMODE2(1)=4,0,\n"
      " MODES(1,1)=1,2,3,4,\n"
      " $END\n"
      " $START NTYPE=3,\n"
      " $END\n"
      " $SYN\n"
      " IFOUT=0,NCOMP=3,NROWG=4,\n"
      " PRENAM(1)=1.00,2.00,1.00,\n"
      " G(1,3)=1.,G(2,4)=1.,\n"
      " G(1,5)=-1.,0,-1.,\n"
      " G(1,6)=-4.,-1.,4.,-1.,\n"
      " G(3,9)=1.,G(4,10)=1.,\n"
      " IARANG(1)=1,2,7,8,5,6,3,4,9,10,\n"
      " $END\n"
      " $START NTYPE=4,$END\n"
      "6/7/8/9\n";
  EXPECT_EQ(text, expected);
}

TEST(RunToDeck, UpperTriangleOnlyWhenIsym0) {
  deck::Run run = testing::table8_run();
  auto& c = std::get<deck::Segment1>(run.steps[1].body).component;
  c.isymk = 0;
  c.stiff(0, 1) = c.stiff(1, 0) = -7.5;
  c.stiff(0, 0) = 2.0;
  const std::string text = run_to_deck(run);
  EXPECT_NE(text.find(" STIFF(1,1)=2.,STIFF(1,2)=-7.5,\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("STIFF(2,1)"), std::string::npos);
}

TEST(RunToDeck, LongZeroGapsStartANewItem) {
  deck::Run run = testing::table8_run();
  auto& c = std::get<deck::Segment1>(run.steps[0].body).component;
  c.nj = 12;
  c.amass = deck::Matrix(12, 12);
  c.amass(0, 0) = 1.0;
  c.amass(11, 0) = 2.0;  // 10 zeros between: "0," x 10 is longer than "AMASS(12,1)="
  c.amass(0, 1) = 3.0;
  c.amass(2, 1) = 4.0;  // 1 zero between: punched
  const std::string text = run_to_deck(run);
  EXPECT_NE(text.find(" AMASS(1,1)=1.,AMASS(12,1)=2.,\n AMASS(1,2)=3.,0,4.,\n"), std::string::npos)
      << text;
}

TEST(RunToDeck, LongListsAreBrokenAfterACommaWithinEightyColumns) {
  deck::Run run = testing::table8_run();
  auto& c = std::get<deck::Segment1>(run.steps[0].body).component;
  std::mt19937_64 rng(5);
  c.nj = 30;
  for (auto* m : {&c.amass, &c.damp, &c.stiff}) {
    *m = deck::Matrix(30, 30);
    for (auto& v : m->data) v = std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
  }
  c.phi = deck::Matrix(30, 4);
  const std::string text = run_to_deck(run);
  expect_card_rules(text, true);
  EXPECT_GT(lines_of(text).size(), 100u);
}

TEST(RunToDeck, NoSeparatorsWhenTheSourceHadNone) {
  deck::Run run = testing::table8_run();
  run.job = deck::JobDeck{};
  const std::string text = run_to_deck(run);
  EXPECT_EQ(lines_of(text).front(),
            " TWO TRUCK AND SINGLE BODY VEHICLE TEST *** RUN BY J.J. LANZA");
  EXPECT_EQ(text.find("7/8/9"), std::string::npos);
  expect_card_rules(text, false);
}

TEST(RunToDeck, TitleTooLongIsRefused) {
  deck::Run run = testing::table8_run();
  run.title = std::string(80, 'X');
  EXPECT_THROW(run_to_deck(run), std::invalid_argument);
}

}  // namespace
}  // namespace dynalist::json
