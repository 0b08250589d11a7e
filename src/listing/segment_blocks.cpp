// Segment summaries and IFOUT=1 output. Each record's FORMAT is quoted beside it.
#include "listing/segment_blocks.hpp"

#include <span>
#include <string>

#include "listing/edit.hpp"
#include "listing/records.hpp"

namespace dynalist::listing {
namespace {

// PHI^T X PHI: the ordered form of a spatial matrix (METHOD.md). Plain loops: the listing
// must not depend on Eigen, and a component has a handful of coordinates.
deck::Matrix ordered(const deck::Matrix& x, const deck::Matrix& phi) {
  if (x.rows != phi.rows || x.cols != phi.rows) return {};
  deck::Matrix xphi(x.rows, phi.cols);
  for (int i = 0; i < x.rows; ++i)
    for (int j = 0; j < phi.cols; ++j)
      for (int k = 0; k < x.cols; ++k) xphi(i, j) += x(i, k) * phi(k, j);
  deck::Matrix out(phi.cols, phi.cols);
  for (int i = 0; i < phi.cols; ++i)
    for (int j = 0; j < phi.cols; ++j)
      for (int k = 0; k < phi.rows; ++k) out(i, j) += phi(k, i) * xphi(k, j);
  return out;
}

// Complex values as (real, imaginary) pairs: (1X,1P10E12.5), five values a line.
void write_complex_records(Printer& p, std::span<const numeric::cdouble> zs) {
  std::vector<double> parts;
  parts.reserve(2 * zs.size());
  for (const numeric::cdouble& z : zs) {
    parts.push_back(z.real());
    parts.push_back(z.imag());
  }
  write_e_records(p, parts, 10, 12, 5);
}

void write_complex_matrix_by_rows(Printer& p, std::string_view title,
                                  const numeric::ComplexMatrix& m) {
  p.skip(title);
  for (int i = 0; i < m.rows; ++i) {
    p.skip("ROW" + format_i(i + 1, 5));  // (1H0,3HROW,I5)
    std::vector<numeric::cdouble> row;
    for (int j = 0; j < m.cols; ++j) row.push_back(m(i, j));
    write_complex_records(p, row);
  }
}

int mode_number(const numeric::ComponentData& d, int k) {
  const auto at = static_cast<std::size_t>(k);
  return at < d.original_mode_numbers.size() ? d.original_mode_numbers[at] : k + 1;
}

void print_component_roots(Printer& p, const numeric::ComponentData& d) {
  p.skip("THE COMPONENT ROOTS (FREE COORDINATES), ASCENDING MODULUS.");
  p.skip(" MODE" + std::string(11, ' ') + "REAL" + std::string(6, ' ') +
         "IMAGINARY");  // (1H0,4HMODE,11X,4HREAL,6X,9HIMAGINARY)
  for (int k = 0; k < d.mode_count(); ++k) {
    const numeric::cdouble z = d.eigenvalues[static_cast<std::size_t>(k)];
    p.single(format_i(mode_number(d, k), 5) + format_e(z.real(), 15, 7) +
             format_e(z.imag(), 15, 7));  // (1X,I5,1P2E15.7)
  }
}

// psi: the lower half (rows NFREE..2*NFREE-1) of each state eigenvector [lambda psi ; psi].
void print_modal_vectors(Printer& p, const numeric::ComponentData& d) {
  const int half = d.eigenvectors.rows / 2;
  if (half == 0) return;
  p.skip("THE MODAL VECTORS (PSI) OF THE FREE COORDINATES.");
  for (int k = 0; k < d.eigenvectors.cols && k < d.mode_count(); ++k) {
    p.skip("MODE" + format_i(mode_number(d, k), 5));  // (1H0,4HMODE,I5)
    for (int i = half; i < 2 * half; ++i) {
      const numeric::cdouble v = d.eigenvectors(i, k);
      p.single(format_e(v.real(), 15, 7) + format_e(v.imag(), 15, 7));  // (1X,1P2E15.7)
    }
  }
}

// One massless direction as its non-zero terms, "coefficient U(j)", wrapped to the print
// line; `term` names coordinate i (0-based) of the stacked spatial coordinates.
template <class Term>
void print_direction(Printer& p, int number, const deck::Matrix& d, int j, Term term) {
  std::string line = "DIRECTION" + format_i(number, 5) + ":";
  const std::string indent(line.size(), ' ');
  bool any = false;
  for (int i = 0; i < d.rows; ++i) {
    if (d(i, j) == 0.0) continue;
    const std::string t = format_e(d(i, j), 13, 5) + " " + term(i);
    if (any && line.size() + t.size() > 130) {
      p.single(line);
      line = indent;
    }
    line += t;
    any = true;
  }
  p.single(line);
}

// The roots at infinity of a massless part: "n ROOT(S) AT INFINITY NOT SOLVED FOR."
std::string infinite_roots_words(int n) {
  return format_i(n, 5) + " ROOT(S) AT INFINITY (NOT SOLVED FOR).";
}

}  // namespace

void print_segment1_summary(Printer& p, const numeric::ComponentData& data, bool new_file) {
  // (1H0,30HSEGMENT 1 COMPLETE. COMPONENT ,F6.2,2H: ,I5,...)
  p.skip("SEGMENT 1 COMPLETE. COMPONENT" + format_f(data.name, 6, 2) + ":" +
         format_i(data.mode_count(), 5) + " MODES WRITTEN TO " +
         (new_file ? "A NEW COMPONENT DATA FILE." : "THE END OF THE COMPONENT DATA FILE."));
  // (1H ,25HINFINITE ROOTS DROPPED = ,I5)
  p.single("INFINITE ROOTS DROPPED (SINGULAR FREE MASS) =" + format_i(data.dropped_infinite, 5));
  const numeric::MasslessReport& m = data.massless;
  if (!m.singular()) return;
  // (1H0,...,I5,...,I5,...,I5,...)  METHOD.md, "Singular mass (beyond 1974)"
  p.skip("THE FREE MASS MATRIX IS SINGULAR: RANK" + format_i(m.rank, 5) + " OF" +
         format_i(m.order, 5) + "." + format_i(m.directions.cols, 5) +
         " MASSLESS DIRECTION(S) IN THE COMPONENT COORDINATES U:");
  for (int j = 0; j < m.directions.cols; ++j) {
    print_direction(p, j + 1, m.directions, j,
                    [](int i) { return "U(" + std::to_string(i + 1) + ")"; });
  }
  p.single("THEIR VELOCITIES ARE NOT STATES:" + format_i(data.mode_count(), 5) + " FINITE MODES," +
           infinite_roots_words(m.infinite_roots));
  if (data.static_vectors.cols > 0) {
    p.single(format_i(data.static_vectors.cols, 5) +
             " STATIC VECTOR(S) OF THE MASSLESS, UNDAMPED COORDINATES GO WITH THE MODES TO "
             "SEGMENT 3.");
  }
}

void print_segment2_summary(Printer& p, const std::vector<numeric::ComponentData>& edited) {
  p.new_page("SEGMENT 2 COMPLETE. MODES KEPT ON THE EDITED COMPONENT DATA FILE.");  // (1H1,...)
  for (const numeric::ComponentData& d : edited) {
    // (1H0,9HCOMPONENT,F6.2,6H KEPT ,I5,7H MODES.)
    p.skip("COMPONENT" + format_f(d.name, 6, 2) + " KEPT" + format_i(d.mode_count(), 5) +
           " MODES.");
    write_i_records(p, d.original_mode_numbers, 12, 5);  // (1X,12I5), segment-1 mode numbers
  }
}

void print_segment3_summary(Printer& p, const numeric::SynthesisResult& r) {
  // (1H0,34HSEGMENT 3 COMPLETE. SYSTEM ORDER =,I5,...)
  p.skip("SEGMENT 3 COMPLETE. SYSTEM ORDER =" + format_i(r.system_size, 5) +
         " (INDEPENDENT NON-FREE COORDINATES =" + format_i(r.independent_nonfree, 5) + ")");
  p.single(std::string(r.real_form ? "REAL" : "COMPLEX") +
           " FORM SOLVED. ROOTS =" + format_i(static_cast<long long>(r.roots.size()), 5) +
           "   INFINITE ROOTS DROPPED =" + format_i(r.dropped_infinite, 5));
  const numeric::MasslessReport& m = r.massless;
  if (!m.singular()) return;
  p.skip("THE SYSTEM MASS IS SINGULAR:" + format_i(m.directions.cols, 5) +
         " MASSLESS DIRECTION(S) IN THE COORDINATES U OF THE INSTANCES (PRENAM ORDER):");
  for (int j = 0; j < m.directions.cols; ++j) {
    print_direction(p, j + 1, m.directions, j, [&r](int i) {
      std::size_t k = 0;
      while (k + 1 < r.instance_nj.size() && i >= r.instance_nj[k]) i -= r.instance_nj[k++];
      return "U(" + std::to_string(i + 1) + ") OF INSTANCE " + std::to_string(k + 1);
    });
  }
  p.single("THEIR VELOCITIES ARE NOT STATES:" + infinite_roots_words(m.infinite_roots));
}

void print_synthesis_header(Printer& p, const deck::Segment3& s) {
  p.new_page("THE FOLLOWING INFORMATION IS FOR THE SYNTHESIS (SEGMENT 3)");           // (1H1,...)
  p.skip("THE NUMBER OF COMPONENTS IN THE SYSTEM (NCOMP) =" + format_i(s.ncomp, 5));  // ...,I5)
  p.single("THE NUMBER OF CONSTRAINT EQUATIONS (NROWG) =" + format_i(s.nrowg, 5));
  p.skip("THE COMPONENTS ARE (PRENAM).");  // (1H0,28HTHE COMPONENTS ARE (PRENAM).)
  for (std::size_t k = 0; k < s.prenam.size(); k += 12) {
    std::string line;
    for (std::size_t i = k; i < s.prenam.size() && i < k + 12; ++i)
      line += format_f(s.prenam[i], 8, 2);
    p.single(line);  // (1X,12F8.2)
  }
}

void print_component_intermediate(Printer& p, const deck::Component& c,
                                  const numeric::ComponentData& data) {
  p.new_page("INTERMEDIATE OUTPUT (IFOUT=1) FOR COMPONENT" + format_f(c.comnam, 6, 2));
  const char* note = "(ORDERED COORDINATES: CONSTRAINED, RIGID BODY, FREE)";
  write_matrix_by_rows(
      p, std::string("THE ORDERED MASS MATRIX (MO = PHI-T M PHI) LISTED BY ROWS. ") + note,
      ordered(c.amass, c.phi));
  write_matrix_by_rows(p,
                       std::string("THE ORDERED DAMPING MATRIX (CO = PHI-T C PHI) LISTED BY ROWS."),
                       ordered(c.damp, c.phi));
  write_matrix_by_rows(
      p, std::string("THE ORDERED STIFFNESS MATRIX (KO = PHI-T K PHI) LISTED BY ROWS."),
      ordered(c.stiff, c.phi));
  print_component_roots(p, data);
  print_modal_vectors(p, data);
}

void print_synthesis_intermediate(Printer& p, const numeric::SynthesisResult& r) {
  p.new_page("INTERMEDIATE OUTPUT (IFOUT=1) FOR THE SYNTHESIS");
  // (1H0,40HCONDITION ESTIMATE OF G(DEPENDENT) (1) =,1PE12.5)
  p.skip("CONDITION ESTIMATE OF G(DEPENDENT), 1-NORM =" + format_e(r.g_dependent_condition, 12, 5));
  if (r.real_form) {
    write_matrix_by_rows(p, "THE SYSTEM MATRIX AS (REAL FORM) LISTED BY ROWS.", r.a_real);
    write_matrix_by_rows(p, "THE SYSTEM MATRIX BS (REAL FORM) LISTED BY ROWS.", r.b_real);
  } else {
    write_complex_matrix_by_rows(
        p, "THE SYSTEM MATRIX AS (COMPLEX FORM, REAL AND IMAGINARY PARTS IN PAIRS) LISTED BY ROWS.",
        r.a_complex);
    write_complex_matrix_by_rows(
        p, "THE SYSTEM MATRIX BS (COMPLEX FORM, REAL AND IMAGINARY PARTS IN PAIRS) LISTED BY ROWS.",
        r.b_complex);
  }
  p.skip("THE RESIDUAL OF EACH ROOT, ((LAMBDA AS + BS) W) RELATIVE.");
  p.skip(" ROOT" + std::string(11, ' ') + "REAL" + std::string(6, ' ') + "IMAGINARY" +
         std::string(4, ' ') + "RESIDUAL");
  int number = 0;
  for (const numeric::Root& root : r.roots) {
    // (1X,I5,1P2E15.7,1PE12.3)
    p.single(format_i(++number, 5) + format_e(root.lambda.real(), 15, 7) +
             format_e(root.lambda.imag(), 15, 7) + format_e(root.residual, 12, 3));
  }
}

}  // namespace dynalist::listing
