// Documented size limits of a deck: sizes are checked against these before anything is
// allocated, so that NJ=2000000000 is an error, not an out-of-memory crash. The 1974
// program had fixed array dimensions well below these; they are generous, not historical.
#pragma once

namespace dynalist::deck::limits {

inline constexpr long long kMaxNJ = 5000;             // coordinates of one component
inline constexpr long long kMaxOrdered = 5000;        // NCON+NRIGS+NFREE (columns of PHI)
inline constexpr long long kMaxRowsG = 20000;         // NROWG
inline constexpr long long kMaxColumnsG = 100000;     // columns of G (= length of IARANG)
inline constexpr long long kMaxElementsG = 20000000;  // NROWG x columns of G (160 MB)
inline constexpr long long kMaxComponents = 1000;     // NCOMP, length of NMODE2
inline constexpr long long kMaxModes = 2 * kMaxNJ;    // NMODE2(i), MODES(k,i)

// The job card's field length (CM, octal words on the card). Where a deck has a job card,
// its CM is also a limit, as on the 6600 whose core held a component's AMASS, DAMP, STIFF
// and PHI at once: one 60-bit word per element, so a component needs
//   3 NJ^2 + NJ (NCON+NRIGS+NFREE)  words   (4 NJ^2 in the usual NCON+NRIGS+NFREE = NJ case)
// and the constraint matrix NROWG x (columns of G) words. A component or G that needs more
// than CM is refused before anything is allocated. (The program's own code and the
// segments' work arrays are not counted: the rule is a floor, not the 1974 overlay map.)
// Without a job card, only the fixed limits above apply.
inline constexpr long long component_words(long long nj, long long ordered) {
  return 3 * nj * nj + nj * ordered;
}

}  // namespace dynalist::deck::limits
