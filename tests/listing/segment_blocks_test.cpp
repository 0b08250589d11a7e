// Segment summaries, the segment-3 header and the IFOUT=1 blocks.
#include "listing/segment_blocks.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "listing/printer.hpp"
#include "listing/tables.hpp"
#include "report_fixture.hpp"

namespace dynalist::listing {
namespace {

numeric::ComponentData two_modes() {
  numeric::ComponentData d;
  d.name = 1.0;
  d.nj = 2;
  d.nfree = 1;
  d.eigenvalues = {{-1.5, -2.0}, {-1.5, 2.0}};
  d.eigenvectors = numeric::ComplexMatrix(2, 2);
  d.eigenvectors(0, 0) = {-1.5, -2.0};  // lambda psi
  d.eigenvectors(1, 0) = {1.0, 0.0};    // psi
  d.eigenvectors(0, 1) = {-1.5, 2.0};
  d.eigenvectors(1, 1) = {1.0, 0.0};
  d.dropped_infinite = 1;
  return d;
}

TEST(Summaries, Segment1) {
  Printer p;
  print_segment1_summary(p, two_modes(), true);
  print_segment1_summary(p, two_modes(), false);
  EXPECT_EQ(
      p.text(),
      "0SEGMENT 1 COMPLETE. COMPONENT  1.00:    2 MODES WRITTEN TO A NEW COMPONENT DATA FILE.\n"
      " INFINITE ROOTS DROPPED (SINGULAR FREE MASS) =    1\n"
      "0SEGMENT 1 COMPLETE. COMPONENT  1.00:    2 MODES WRITTEN TO THE END OF THE COMPONENT DATA "
      "FILE.\n"
      " INFINITE ROOTS DROPPED (SINGULAR FREE MASS) =    1\n");
}

TEST(Summaries, Segment2) {
  numeric::ComponentData truck = two_modes();
  truck.original_mode_numbers = {1, 2};
  numeric::ComponentData body;
  body.name = 2.0;
  Printer p;
  print_segment2_summary(p, {truck, body});
  EXPECT_EQ(p.text(),
            "1SEGMENT 2 COMPLETE. MODES KEPT ON THE EDITED COMPONENT DATA FILE.\n"
            "0COMPONENT  1.00 KEPT    2 MODES.\n"
            "     1    2\n"
            "0COMPONENT  2.00 KEPT    0 MODES.\n");
}

TEST(Summaries, Segment3) {
  numeric::SynthesisResult r = testing::table9_result();
  r.real_form = true;
  r.independent_nonfree = 2;
  Printer p;
  print_segment3_summary(p, r);
  EXPECT_EQ(p.text(),
            "0SEGMENT 3 COMPLETE. SYSTEM ORDER =   16 (INDEPENDENT NON-FREE COORDINATES =    2)\n"
            " REAL FORM SOLVED. ROOTS =   16   INFINITE ROOTS DROPPED =    0\n");
}

TEST(SynthesisHeader, NcompNrowgPrenam) {
  Printer p;
  print_synthesis_header(p, testing::table7_segment3());
  EXPECT_EQ(p.text(),
            "1THE FOLLOWING INFORMATION IS FOR THE SYNTHESIS (SEGMENT 3)\n"
            "0THE NUMBER OF COMPONENTS IN THE SYSTEM (NCOMP) =    3\n"
            " THE NUMBER OF CONSTRAINT EQUATIONS (NROWG) =    4\n"
            "0THE COMPONENTS ARE (PRENAM).\n"
            "     1.00    2.00    1.00\n");
}

TEST(Intermediate, OrderedMatricesOfTheTruckArePhiTransposeMPhi) {
  const deck::Component truck = testing::truck_component();
  Printer p;
  print_component_intermediate(p, truck, two_modes());
  const std::string text = p.text();
  // Ordered coordinates are (u7, u8, u1..u6): Mo = diag(0, 0, 60, 290, 250, 2800, 60, 290).
  EXPECT_NE(text.find("0ROW    3\n           0.          0. 6.00000E+01          0."),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find(
          "0ROW    6\n           0.          0.          0.          0.          0. 2.80000E+03"),
      std::string::npos);
  // Ko row 1 is STIFF row 7 reordered: K(7,7) = 17500 first, K(7,3) = -17500 at u3 (column 5).
  const std::size_t ko = text.find("(KO = PHI-T K PHI)");
  ASSERT_NE(ko, std::string::npos);
  EXPECT_NE(text.find("0ROW    1\n  1.75000E+04", ko), std::string::npos) << text.substr(ko, 400);
  EXPECT_NE(text.find("0 MODE           REAL      IMAGINARY\n"
                      "     1 -1.5000000E+00 -2.0000000E+00\n"
                      "     2 -1.5000000E+00  2.0000000E+00\n"),
            std::string::npos);
  EXPECT_NE(text.find("0MODE    2\n   1.0000000E+00             0.\n"), std::string::npos);
}

TEST(Intermediate, SynthesisRealAndComplexForms) {
  numeric::SynthesisResult r;
  r.real_form = true;
  r.a_real = deck::Matrix(1, 1);
  r.a_real(0, 0) = 2.0;
  r.b_real = deck::Matrix(1, 1);
  r.b_real(0, 0) = -3.0;
  r.g_dependent_condition = 1.0;
  numeric::Root root;
  root.lambda = {1.5, 0.0};
  root.residual = 1.25e-15;
  r.roots = {root};
  Printer p;
  print_synthesis_intermediate(p, r);
  EXPECT_EQ(p.text(),
            "1INTERMEDIATE OUTPUT (IFOUT=1) FOR THE SYNTHESIS\n"
            "0CONDITION ESTIMATE OF G(DEPENDENT), 1-NORM = 1.00000E+00\n"
            "0THE SYSTEM MATRIX AS (REAL FORM) LISTED BY ROWS.\n"
            "0ROW    1\n"
            "  2.00000E+00\n"
            "0THE SYSTEM MATRIX BS (REAL FORM) LISTED BY ROWS.\n"
            "0ROW    1\n"
            " -3.00000E+00\n"
            "0THE RESIDUAL OF EACH ROOT, ((LAMBDA AS + BS) W) RELATIVE.\n"
            "0 ROOT           REAL      IMAGINARY    RESIDUAL\n"
            "     1  1.5000000E+00             0.   1.250E-15\n");

  r.real_form = false;
  r.a_complex = numeric::ComplexMatrix(1, 6);
  for (int j = 0; j < 6; ++j) r.a_complex(0, j) = {1.0 + j, -1.0};
  r.b_complex = numeric::ComplexMatrix(0, 0);
  Printer q;
  print_synthesis_intermediate(q, r);
  EXPECT_NE(q.text().find("0ROW    1\n  1.00000E+00-1.00000E+00 2.00000E+00-1.00000E+00 3.00000E+00"
                          "-1.00000E+00 4.00000E+00-1.00000E+00 5.00000E+00-1.00000E+00\n"
                          "  6.00000E+00-1.00000E+00\n"),
            std::string::npos)
      << q.text();
}

}  // namespace
}  // namespace dynalist::listing
