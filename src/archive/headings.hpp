// The headings of LISTING.md's blocks, found in OCR'd text: a heading is compared by its
// letters alone (blanks, punctuation and line breaks are what scans lose first), with an
// edit distance of about one letter in eight allowed, so that "THE STIFFNES MATRlX (STIFF)
// LISTED BY R0WS." is still the STIFF heading and "THE ORDERED MASS MATRIX" is not AMASS's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::archive {

enum class Heading {
  component,         // THE FOLLOWING INFORMATION IS FOR COMPONENT
  nj,                // THE TOTAL NUMBER OF COORDINATES (NJ) =
  ncon,              // THE NUMBER OF CONSTRAINED COORDINATES (NCON ) =
  nrigs,             // THE NUMBER OF RIGID BODY COORDINATES (NRIGS) =
  nfree,             // THE NUMBER OF FREE COORDINATES (NFREE) =
  amass,             // THE MASS MATRIX (AMASS) LISTED BY ROWS.
  damp,              // THE DAMPING MATRIX (DAMP) LISTED BY ROWS.
  stiff,             // THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.
  phi,               // THE MATRIX RELATING ... (MATRIX PHI).
  free_coordinates,  // THE FREE COORDINATES ARE.
  synthesis,         // THE FOLLOWING INFORMATION IS FOR THE SYNTHESIS (SEGMENT 3)
  ncomp,             // THE NUMBER OF COMPONENTS IN THE SYSTEM (NCOMP) =
  nrowg,             // THE NUMBER OF CONSTRAINT EQUATIONS (NROWG) =
  prenam,            // THE COMPONENTS ARE (PRENAM).
  g,                 // THE MATRIX OF CONSTRAINTS (MATRIX G).
  iarang,            // THE COORDINATES ARE TO BE REARRANGED TO THE FOLLOWING ORDER.
  eigenvalues,       // EIGENVALUES (first on its line)
  eigenvector,       // TRANSFORMED EIGENVECTOR FOR ROOT
  other,             // DAYFILE, CARD IMAGES OF THE INPUT DECK: the end of any block
};

struct HeadingMatch {
  Heading kind;
  std::size_t tokens = 0;  // how many of the words given it covers
};

// The heading that the words (from one token on, as the file has them) begin with, if
// any. `line_start`: the first word starts its line (single-word headings need that).
std::optional<HeadingMatch> match_heading(const std::vector<std::string_view>& words,
                                          bool line_start);

// Edit distance between `pattern` and the best prefix of `text`, if at most max_distance;
// `end` (if given) receives that prefix's length.
std::optional<int> prefix_distance(std::string_view pattern, std::string_view text,
                                   int max_distance, std::size_t* end = nullptr);

// The letters of a word as a heading is compared: upper case, and '0' / '1' read as the
// letters O / I (a scan's C0LUMN).
std::string heading_letters(std::string_view word);

}  // namespace dynalist::archive
