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

}  // namespace dynalist::deck::limits
