// The printer's file conventions: ASA control, no trailing blanks, ASCII, <= 137 columns.
#include "listing/printer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "listing/blocks.hpp"
#include "report_fixture.hpp"

namespace dynalist::listing {
namespace {

TEST(Printer, TrimsTrailingBlanksAndEndsLinesWithLf) {
  Printer p;
  p.line('0', "ROW    1   ");
  p.line(' ', "   ");
  p.line('1', "");
  EXPECT_EQ(p.text(), "0ROW    1\n\n1\n");
  EXPECT_EQ(p.lines_printed(), 3);
  EXPECT_EQ(p.pages(), 1);
}

TEST(Printer, StreamsToAnOstream) {
  std::ostringstream out;
  Printer p(out);
  p.single("A");
  p.skip("B");
  p.new_page("C");
  p.line('+', "D");
  EXPECT_EQ(out.str(), " A\n0B\n1C\n+D\n");
  EXPECT_EQ(p.text(), "");
}

TEST(Printer, Accepts136PrintPositionsAndRejects137) {
  Printer p;
  EXPECT_NO_THROW(p.single(std::string(136, 'X')));
  EXPECT_THROW(p.single(std::string(137, 'X')), std::logic_error);
  // trailing blanks do not count: they are removed first
  EXPECT_NO_THROW(p.single(std::string(136, 'X') + "    "));
}

TEST(Printer, RejectsNonAsciiControlAndBadCarriageControl) {
  Printer p;
  EXPECT_THROW(p.single("TAB\tHERE"), std::logic_error);
  EXPECT_THROW(p.single("NEW\nLINE"), std::logic_error);
  EXPECT_THROW(p.single("\xc3\xa9"), std::logic_error);
  EXPECT_THROW(p.line('2', "X"), std::logic_error);
  EXPECT_THROW(p.line('\0', "X"), std::logic_error);
  EXPECT_EQ(p.lines_printed(), 0);
}

TEST(Printer, ValidLineRule) {
  EXPECT_TRUE(is_valid_listing_line(""));
  EXPECT_TRUE(is_valid_listing_line("1"));
  EXPECT_TRUE(is_valid_listing_line(" X"));
  EXPECT_FALSE(is_valid_listing_line(" X "));
  EXPECT_FALSE(is_valid_listing_line("X"));
  EXPECT_FALSE(is_valid_listing_line(" " + std::string(137, 'X')));
}

// Every line of every block obeys the conventions.
TEST(Printer, EveryBlockLineIsValid) {
  Printer p;
  print_banner(p, std::string(200, 'T'), "dynalist 0.1.0", "74/08/01");
  print_deck_echo(p, {"JOB,CM250000,T300,P2.", std::string(120, 'X'), "\tTAB\r"});
  const deck::Component truck = testing::truck_component();
  print_component(p, truck);
  numeric::ComponentData data;
  data.name = truck.comnam;
  data.eigenvalues = {{-1.0, -2.0}, {-1.0, 2.0}};
  data.eigenvectors = numeric::ComplexMatrix(12, 2);
  print_component_intermediate(p, truck, data);
  print_segment1_summary(p, data, true);
  print_component(p, testing::body_component());
  print_segment2_summary(p, {data});
  print_synthesis_input(p, testing::table7_segment3());
  numeric::SynthesisResult result = testing::table9_result();
  result.a_complex = numeric::ComplexMatrix(16, 16);
  result.b_complex = numeric::ComplexMatrix(16, 16);
  print_segment3_summary(p, result);
  print_synthesis_intermediate(p, result);
  print_results(p, result);
  print_error_block(p, 99999, std::string(500, 'E'));
  print_dayfile(p, deck::JobDeck{}, 1e9, 1LL << 40, std::string(300, 'S') + "\nTIME LIMIT");
  std::istringstream in(p.text());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    EXPECT_TRUE(is_valid_listing_line(line)) << '"' << line << '"';
    ++n;
  }
  EXPECT_EQ(n, p.lines_printed());
  EXPECT_EQ(p.text().back(), '\n');
  EXPECT_EQ(p.text().find('\r'), std::string::npos);
}

}  // namespace
}  // namespace dynalist::listing
