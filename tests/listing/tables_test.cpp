// Tables 2-7 and 9 byte for byte against golden/ (written from tvs14.json by
// tools/golden-from-report, independently of this code).
#include "listing/tables.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "report_fixture.hpp"

namespace dynalist::listing {
namespace {

using namespace dynalist::listing::testing;

TEST(Tables, TruckComponentIsTables2To5) {
  Printer p;
  print_component(p, truck_component());
  EXPECT_EQ(p.text(), golden("tvs14-component-1.lst"));
}

TEST(Tables, BodyComponentIsTable6) {
  Printer p;
  print_component(p, body_component());
  EXPECT_EQ(p.text(), golden("tvs14-component-2.lst"));
}

TEST(Tables, FirstLinesAreThoseOfListingMd) {
  Printer p;
  print_component(p, truck_component());
  const std::string expected =
      "1THE FOLLOWING INFORMATION IS FOR COMPONENT  1.00\n"
      "0THE TOTAL NUMBER OF COORDINATES (NJ) =    8\n"
      " THE NUMBER OF CONSTRAINED COORDINATES (NCON ) =    2\n"
      " THE NUMBER OF RIGID BODY COORDINATES (NRIGS) =    0\n"
      " THE NUMBER OF FREE COORDINATES (NFREE) =    6\n"
      "0THE MASS MATRIX (AMASS) LISTED BY ROWS.\n"
      "0ROW    1\n"
      "  6.00000E+01          0.          0.          0.          0.          0.          0.       "
      "   0.\n";
  EXPECT_EQ(p.text().substr(0, expected.size()), expected);
}

TEST(Tables, NoFreeCoordinateLineWhenNfreeIsZero) {
  Printer p;
  print_component(p, body_component());
  const std::string text = p.text();
  const std::string last = "0THE FREE COORDINATES ARE.\n";
  ASSERT_GE(text.size(), last.size());
  EXPECT_EQ(text.substr(text.size() - last.size()), last);
}

TEST(Tables, LongRowsWrapTenValuesALine) {
  deck::Component c;
  c.comnam = 3.0;
  c.nj = 12;
  c.nfree = 13;
  c.amass = deck::Matrix(1, 12);
  for (int j = 0; j < 12; ++j) c.amass(0, j) = j + 1.0;
  c.ncorcn = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  Printer p;
  print_component(p, c);
  const std::string text = p.text();
  EXPECT_NE(text.find("0ROW    1\n"
                      "  1.00000E+00 2.00000E+00 3.00000E+00 4.00000E+00 5.00000E+00 6.00000E+00"
                      " 7.00000E+00 8.00000E+00 9.00000E+00 1.00000E+01\n"
                      "  1.10000E+01 1.20000E+01\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("0THE FREE COORDINATES ARE.\n"
                      "     1    2    3    4    5    6    7    8    9   10   11   12\n"
                      "    13\n"),
            std::string::npos)
      << text;
}

TEST(Tables, Table7GAndIarang) {
  Printer p;
  print_constraint_block(p, table7_segment3());
  EXPECT_EQ(p.text(), golden("tvs14-table7.lst"));
}

TEST(Tables, SynthesisInputIsTheHeaderLinesThenTable7) {
  Printer p;
  print_synthesis_input(p, table7_segment3());
  const std::string text = p.text();
  const std::string table7 = golden("tvs14-table7.lst");
  ASSERT_GT(text.size(), table7.size());
  EXPECT_EQ(text.substr(text.size() - table7.size()), table7);
  EXPECT_EQ(text.rfind("1THE FOLLOWING INFORMATION IS FOR THE SYNTHESIS", 0), 0u);
}

TEST(Tables, Table9EigenvaluesThenRootOne) {
  Printer p;
  const numeric::SynthesisResult r = table9_result();
  print_results(p, r);
  std::string expected = golden("tvs14-table9-eigenvalues.lst") + golden("tvs14-table9-root1.lst");
  const std::string text = p.text();
  ASSERT_GE(text.size(), expected.size());
  EXPECT_EQ(text.substr(0, expected.size()), expected);
  // What follows root 1's block: for each other root its two header lines, nothing else.
  std::istringstream rest(text.substr(expected.size()));
  std::string line;
  int headers = 0, columns = 0, other = 0;
  while (std::getline(rest, line)) {
    if (line.rfind("0TRANSFORMED EIGENVECTOR FOR ROOT", 0) == 0 && line.size() == 63)
      ++headers;
    else if (line == "0           REAL      IMAGINARY")
      ++columns;
    else
      ++other;
  }
  EXPECT_EQ(headers, 15);
  EXPECT_EQ(columns, 15);
  EXPECT_EQ(other, 0);
}

TEST(Tables, Table9PrintsTheConjugatePartnerAfterRootOne) {
  const numeric::SynthesisResult r = table9_result();
  Printer p;
  print_results(p, r);
  EXPECT_NE(p.text().find("0TRANSFORMED EIGENVECTOR FOR ROOT -5.2579330E+01  6.8707130E+01\n"),
            std::string::npos);
}

}  // namespace
}  // namespace dynalist::listing
