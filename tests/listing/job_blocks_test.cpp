// Banner, card echo, error block and dayfile: exact lines for small inputs, and the
// determinism a regression-compared listing needs.
#include "listing/job_blocks.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

namespace dynalist::listing {
namespace {

std::string banner(const std::string& title) {
  Printer p;
  print_banner(p, title, "dynalist 0.1.0", "74/08/01");
  return p.text();
}

TEST(Banner, IsDeterministicAndCarriesItsInputs) {
  const std::string stars(100, '*');
  EXPECT_EQ(
      banner("TVS 14 DOF CAR, 450 FT/S"),
      "1" + stars + "\n" +
          " *  DYNALIST  -  COMPLEX MODES OF DAMPED LINEAR SYSTEMS BY COMPONENT MODE SYNTHESIS\n"
          " *  RAIL VEHICLE LATERAL DYNAMICS.  A RE-CREATION OF THE 1974 CDC 6600 PROGRAM.\n"
          " *  VERSION  DYNALIST 0.1.0\n"
          " *  DATE     74/08/01\n"
          " " +
          stars +
          "\n"
          "0TITLE  TVS 14 DOF CAR, 450 FT/S\n");
  EXPECT_EQ(banner("X"), banner("X"));
}

TEST(Banner, MissingTitleAndUnprintableCharacters) {
  EXPECT_NE(banner("").find("0TITLE  (NO TITLE CARD)\n"), std::string::npos);
  EXPECT_NE(banner("A\tB\xc3\xa9").find("0TITLE  A?B??\n"), std::string::npos);
}

TEST(DeckEcho, NumbersCardsAndShowsEightyColumns) {
  Printer p;
  const std::string long_card = std::string(80, 'A') + "BEYOND";
  print_deck_echo(p, {"JOB,CM250000,T300,P2.", "", " $START NTYPE=1 $", long_card, "TAB\tX"});
  const std::string expected =
      "1CARD IMAGES OF THE INPUT DECK\n"
      "0 CARD  ----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8\n"
      "     1  JOB,CM250000,T300,P2.\n"
      "     2\n"
      "     3   $START NTYPE=1 $\n"
      "     4  " +
      std::string(80, 'A') +
      "\n"
      "        (6 CHARACTERS BEYOND COLUMN 80 NOT ECHOED)\n"
      "     5  TAB?X\n"
      "0    5 CARDS READ.\n";
  EXPECT_EQ(p.text(), expected);
}

TEST(ErrorBlock, NamesTheCardAndTheReasonInCapitals) {
  Printer p;
  print_error_block(p, 12, "NJ must be positive");
  const std::string stars(100, '*');
  EXPECT_EQ(
      p.text(),
      "0" + stars + "\n JOB STOPPED AT CARD    12\n REASON  NJ MUST BE POSITIVE\n " + stars + "\n");
}

TEST(ErrorBlock, UnknownCardAndLongReasonsWrap) {
  Printer p;
  std::string why;
  for (int k = 0; k < 40; ++k) why += "word ";
  print_error_block(p, 0, why);
  const std::string text = p.text();
  EXPECT_NE(text.find(" JOB STOPPED (CARD NOT KNOWN)\n"), std::string::npos);
  EXPECT_NE(text.find("\n REASON  WORD WORD"), std::string::npos);
  EXPECT_NE(text.find("\n         WORD WORD"), std::string::npos);  // continuation indented
}

deck::JobDeck sample_job() {
  deck::JobDeck job;
  job.control_cards = {{1, "JOB,CM250000,T300,P2."}, {2, "FTN."}, {3, "LGO."}};
  deck::JobCard card;
  card.name = "JOB";
  card.cm_words = 0250000;
  card.time_limit_seconds = 0300;
  job.job = card;
  job.had_separators = true;
  return job;
}

TEST(Dayfile, ControlCardsStatusFieldLengthAndCpuLine) {
  Printer p;
  print_dayfile(p, sample_job(), 0.0, 0250000, "TIME LIMIT\njob stopped");
  EXPECT_EQ(p.text(),
            "1DAYFILE\n"
            "0\n"
            " 00.00.00.JOB,CM250000,T300,P2.\n"
            " 00.00.00.FTN.\n"
            " 00.00.00.LGO.\n"
            " 00.00.00.TIME LIMIT\n"
            " 00.00.00.JOB STOPPED\n"
            " 00.00.00.CM     86016 WORDS.\n"
            " 00.00.00.T        192 SECONDS ALLOWED.\n"
            " 00.00.00.CPU SECONDS       0.000\n");
}

TEST(Dayfile, TheCpuLineIsTheOnlyLineThatDependsOnCpuTime) {
  Printer a, b;
  print_dayfile(a, sample_job(), 0.0, 100, "JOB COMPLETED");
  print_dayfile(b, sample_job(), 12.3456, 100, "JOB COMPLETED");
  std::istringstream la(a.text()), lb(b.text());
  std::string x, y;
  int differing = 0;
  const std::regex cpu_line(R"(^ 00\.00\.00\.CPU SECONDS +[0-9]+\.[0-9]{3}$)");
  while (std::getline(la, x) && std::getline(lb, y)) {
    if (x != y) {
      ++differing;
      EXPECT_TRUE(std::regex_match(x, cpu_line)) << x;
      EXPECT_TRUE(std::regex_match(y, cpu_line)) << y;
    }
  }
  EXPECT_EQ(differing, 1);
  EXPECT_EQ(dayfile_cpu_line(12.3456), " 00.00.00.CPU SECONDS      12.346");
}

TEST(Dayfile, PureDynalistInputHasNoControlCards) {
  Printer p;
  print_dayfile(p, deck::JobDeck{}, 1.5, 0, "JOB COMPLETED");
  EXPECT_EQ(p.text(),
            "1DAYFILE\n"
            "0\n"
            " 00.00.00.DYNALIST INPUT ONLY, NO CONTROL CARDS.\n"
            " 00.00.00.JOB COMPLETED\n"
            " 00.00.00.CPU SECONDS       1.500\n");
}

}  // namespace
}  // namespace dynalist::listing
