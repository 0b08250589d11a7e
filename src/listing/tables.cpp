// Tables 2-7 and 9. Each FORMAT statement the 1974 program would have used is quoted
// next to the line that prints it.
#include "listing/tables.hpp"

#include <vector>

#include "listing/edit.hpp"
#include "listing/records.hpp"
#include "listing/segment_blocks.hpp"

namespace dynalist::listing {
namespace {

constexpr const char* kPhiTitle =
    "THE MATRIX RELATING THE RIGID BODY, CONSTRAINED, AND FREE COORDINATES "
    "TO THE ORIGINAL COMPONENT COORDINATES (MATRIX PHI).";

void print_component_header(Printer& p, const deck::Component& c) {
  // (1H1,42HTHE FOLLOWING INFORMATION IS FOR COMPONENT,F6.2)
  p.new_page("THE FOLLOWING INFORMATION IS FOR COMPONENT" + format_f(c.comnam, 6, 2));
  // (1H0,38HTHE TOTAL NUMBER OF COORDINATES (NJ) =,I5)
  p.skip("THE TOTAL NUMBER OF COORDINATES (NJ) =" + format_i(c.nj, 5));
  // (1H ,48HTHE NUMBER OF CONSTRAINED COORDINATES (NCON ) =,I5)
  p.single("THE NUMBER OF CONSTRAINED COORDINATES (NCON ) =" + format_i(c.ncon, 5));
  // (1H ,47HTHE NUMBER OF RIGID BODY COORDINATES (NRIGS) =,I5)
  p.single("THE NUMBER OF RIGID BODY COORDINATES (NRIGS) =" + format_i(c.nrigs, 5));
  // (1H ,41HTHE NUMBER OF FREE COORDINATES (NFREE) =,I5)
  p.single("THE NUMBER OF FREE COORDINATES (NFREE) =" + format_i(c.nfree, 5));
}

void print_eigenvector(Printer& p, const numeric::Root& root) {
  // (1H0,32HTRANSFORMED EIGENVECTOR FOR ROOT,1P2E15.7)
  p.skip("TRANSFORMED EIGENVECTOR FOR ROOT" + format_e(root.lambda.real(), 15, 7) +
         format_e(root.lambda.imag(), 15, 7));
  // (1H0,11X,4HREAL,6X,9HIMAGINARY)
  p.skip(std::string(11, ' ') + "REAL" + std::string(6, ' ') + "IMAGINARY");
  for (const numeric::cdouble& v : root.eigenvector) {
    p.single(format_e(v.real(), 15, 7) + format_e(v.imag(), 15, 7));  // (1X,1P2E15.7)
  }
}

}  // namespace

void print_component(Printer& p, const deck::Component& c) {
  print_component_header(p, c);
  write_matrix_by_rows(p, "THE MASS MATRIX (AMASS) LISTED BY ROWS.", c.amass);
  write_matrix_by_rows(p, "THE DAMPING MATRIX (DAMP) LISTED BY ROWS.", c.damp);
  write_matrix_by_rows(p, "THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.", c.stiff);
  write_matrix_by_rows(p, kPhiTitle, c.phi);
  p.skip("THE FREE COORDINATES ARE.");  // (1H0,25HTHE FREE COORDINATES ARE.)
  write_i_records(p, c.ncorcn, 12, 5);  // (1X,12I5), nothing when NFREE = 0
}

void print_synthesis_input(Printer& p, const deck::Segment3& s) {
  print_synthesis_header(p, s);
  print_constraint_block(p, s);
}

void print_constraint_block(Printer& p, const deck::Segment3& s) {
  p.skip(
      "THE MATRIX OF CONSTRAINTS (MATRIX G).");  // (1H0,37HTHE MATRIX OF CONSTRAINTS (MATRIX G).)
  for (int j = 0; j < s.g.cols; ++j) {
    p.skip("COLUMN" + format_i(j + 1, 5));             // (1H0,6HCOLUMN,I5)
    write_e_records(p, column_of(s.g, j), 10, 12, 5);  // (1X,1P10E12.5)
  }
  // (1H0,61HTHE COORDINATES ARE TO BE REARRANGED TO THE FOLLOWING ORDER.)
  p.skip("THE COORDINATES ARE TO BE REARRANGED TO THE FOLLOWING ORDER.");
  write_i_records(p, s.iarang, 12, 5);  // (1X,12I5)
}

void print_results(Printer& p, const numeric::SynthesisResult& r) {
  p.new_page("EIGENVALUES");  // (1H1,11HEIGENVALUES)
  for (const numeric::Root& root : r.roots) {
    p.single(format_e(root.lambda.real(), 14, 6) +
             format_e(root.lambda.imag(), 14, 6));  // (1X,1P2E14.6)
  }
  for (const numeric::Root& root : r.roots) print_eigenvector(p, root);
}

}  // namespace dynalist::listing
