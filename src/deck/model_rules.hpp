// The model rules that hold however a job was read: sizes within deck/limits.hpp, counts
// that agree, IARANG a permutation. The deck builder and the JSON reader both check here;
// each fault names its variable and element, and each reader places it (card and column,
// or JSON pointer). Rules about how a value is written (types, subscripts) stay in the readers.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dynalist::deck::rules {

// How a message names a variable: as the deck punches it ("NFREE", "IARANG(10)=9") or by
// its key in a model file ("nfree", "value 9", "iarang/8").
enum class Spelling { deck, json };

struct Fault {
  std::string variable;  // FORTRAN name ("NCORCN"); empty: the group (or component) itself
  int index = 0;         // 1-based element of a vector; 0: the variable as a whole
  std::string message;
};
using Faults = std::vector<Fault>;

// The key of a FORTRAN variable in a model file ("NCORCN" -> "free_coordinates").
std::string json_key(const std::string& variable);

// `variable` (element `index`, or 0 for a scalar) holding `value` must be in lo..hi;
// `why` (if any) follows the range. True if it is.
bool in_range(const std::string& variable, int index, long long value, long long lo, long long hi,
              const std::string& why, Spelling spelling, Faults& faults);

// NJ 1..kMaxNJ, NCON, NRIGS, NFREE 0..kMaxOrdered, their sum at most kMaxOrdered and not 0,
// NFREE at most NJ. True if AMASS, DAMP, STIFF and PHI can be sized from them (never without
// NJ, whose absence the reader reports).
bool check_component_sizes(std::optional<long long> nj, long long ncon, long long nrigs,
                           long long nfree, Spelling spelling, Faults& faults);

// NCORCN: each a coordinate 1..NJ, none twice. A 0 is skipped when `skip_zero` (a value the
// reader already reported as missing).
void check_free_coordinates(const std::vector<int>& ncorcn, int nj, bool skip_zero,
                            Spelling spelling, Faults& faults);

// `listed` has `count` `noun`s (values, names) where `counter`=`expected` says how many;
// the fault is `at` either variable.
void count_mismatch(const std::string& listed, long long count, const std::string& noun,
                    const std::string& counter, long long expected, const std::string& at,
                    Spelling spelling, Faults& faults);

// NMODE2: at most kMaxComponents elements (reported at `at`), each 0..kMaxModes. A value out
// of range is set to 0 so that MODES can still be sized.
bool check_mode_counts_length(long long n, const std::string& at, Spelling spelling,
                              Faults& faults);
void check_mode_counts(std::vector<int>& nmode2, Spelling spelling, Faults& faults);

// G: at most kMaxColumnsG columns (fault at `at`); NROWG x columns at most kMaxElementsG.
bool check_g_columns(long long cols, const std::string& at, Faults& faults);
bool check_g_elements(long long nrowg, long long cols, const std::string& at, Faults& faults);

// IARANG: a permutation of 1..(its length). A 0 is skipped when `skip_zero` (not read).
void check_permutation(const std::vector<int>& iarang, bool skip_zero, Spelling spelling,
                       Faults& faults);

}  // namespace dynalist::deck::rules
