// The headings as scans hold them: exact, OCR'd, collapsed, broken over lines; and the
// program's other headings (IFOUT output) that must not be taken for them.
#include "archive/headings.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace dynalist::archive {
namespace {

std::optional<HeadingMatch> match(const std::string& text, bool line_start = true) {
  static std::vector<std::string> storage;
  storage.clear();
  std::istringstream in(text);
  for (std::string w; in >> w;) storage.push_back(w);
  std::vector<std::string_view> words(storage.begin(), storage.end());
  return match_heading(words, line_start);
}

struct Case {
  const char* text;
  std::optional<Heading> kind;
  std::size_t words = 0;  // how many it covers
};

TEST(Headings, TableOfHeadings) {
  const std::vector<Case> cases = {
      {"THE FOLLOWING INFORMATION IS FOR COMPONENT 1.00", Heading::component, 6},
      {"THE TOTAL NUMBER OF COORDINATES (NJ) = 8", Heading::nj, 6},
      {"THE NUMBER OF CONSTRAINED COORDINATES (NCON ) = 2", Heading::ncon, 6},
      {"THE NUMBER OF RIGID BODY COORDINATES (NRIGS) = 0", Heading::nrigs, 7},
      {"THE NUMBER OF FREE COORDINATES (NFREE) = 6", Heading::nfree, 6},
      {"THE MASS MATRIX (AMASS) LISTED BY ROWS.", Heading::amass, 7},
      {"THE DAMPING MATRIX (DAMP) LISTED BY ROWS.", Heading::damp, 7},
      {"THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.", Heading::stiff, 7},
      {"THE MATRIX RELATING THE RIGID BODY, CONSTRAINED, AND FREE COORDINATES TO THE ORIGINAL "
       "COMPONENT COORDINATES (MATRIX PHI).",
       Heading::phi, 17},
      {"THE FREE COORDINATES ARE. 1 2 3", Heading::free_coordinates, 4},
      {"THE FOLLOWING INFORMATION IS FOR THE SYNTHESIS (SEGMENT 3)", Heading::synthesis, 8},
      {"THE NUMBER OF COMPONENTS IN THE SYSTEM (NCOMP) = 3", Heading::ncomp, 8},
      {"THE NUMBER OF CONSTRAINT EQUATIONS (NROWG) = 4", Heading::nrowg, 6},
      {"THE COMPONENTS ARE (PRENAM).", Heading::prenam, 4},
      {"THE MATRIX OF CONSTRAINTS (MATRIX G).", Heading::g, 6},
      {"THE COORDINATES ARE TO BE REARRANGED TO THE FOLLOWING ORDER.", Heading::iarang, 10},
      {"EIGENVALUES", Heading::eigenvalues, 1},
      {"TRANSFORMED EIGENVECTOR FOR ROOT -5.2579332E+01 -6.8707127E+01", Heading::eigenvector, 4},
      {"DAYFILE", Heading::other, 1},
      // As scans hold them: letters misread, blanks lost or added, punctuation gone.
      {"THE STIFFNES MATRlX (STIFF) LISTED BY R0WS.", Heading::stiff, 7},
      {"THEMASS MATRIX(AMASS)LISTED BY ROWS", Heading::amass, 4},
      {"TRANSFORMED EIGENVECT0R FOR R00T -5.2579332E+01", Heading::eigenvector, 4},
      {"THE TOTAL NUMBER OF COORDINATES (NJ)= 8", Heading::nj, 6},
      {"EIGENVALUFS", Heading::eigenvalues, 1},
      // The program's other headings: not these.
      {"THE ORDERED MASS MATRIX (MO = PHI-T M PHI) LISTED BY ROWS.", std::nullopt},
      {"THE COMPONENT ROOTS (FREE COORDINATES), ASCENDING MODULUS.", std::nullopt},
      {"THE SYSTEM MATRIX AS (REAL FORM) LISTED BY ROWS.", std::nullopt},
      {"SEGMENT 1 COMPLETE. COMPONENT 1.00: 12 MODES", std::nullopt},
      {"TWO TRUCK AND SINGLE BODY VEHICLE TEST", std::nullopt},
      {"REAL IMAGINARY", std::nullopt},
      {"THE", std::nullopt},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const auto m = match(c.text);
    ASSERT_EQ(m.has_value(), c.kind.has_value());
    if (!m) continue;
    EXPECT_EQ(m->kind, *c.kind);
    EXPECT_EQ(m->tokens, c.words);
  }
}

TEST(Headings, OneWordHeadingsOnlyStartALine) {
  EXPECT_TRUE(match("EIGENVALUES", true));
  EXPECT_FALSE(match("EIGENVALUES", false));  // "TEST OF EIGENVALUES" in a title card
  EXPECT_TRUE(match("THE MASS MATRIX (AMASS) LISTED BY ROWS.", false));
}

TEST(Headings, PrefixDistance) {
  EXPECT_EQ(prefix_distance("ROW", "ROWS", 1), 0);
  EXPECT_EQ(prefix_distance("ROW", "R0W", 1), 1);
  EXPECT_FALSE(prefix_distance("COLUMN", "CO", 1));
  std::size_t end = 0;
  EXPECT_EQ(prefix_distance("EIGENVALUES", "EIGENVALUESX", 1, &end), 0);
  EXPECT_EQ(end, 11u);
  EXPECT_EQ(heading_letters("(NCON"), "NCON");
  EXPECT_EQ(heading_letters("C0LUMN"), "COLUMN");
}

}  // namespace
}  // namespace dynalist::archive
