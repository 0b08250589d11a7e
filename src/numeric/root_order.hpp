// The two orders of METHOD.md.
//  - mode order (segment 1, what MODES counts): ascending modulus, moduli equal within a
//    relative 1e-10 count as equal (so a conjugate pair is one modulus); within equal
//    modulus the negative imaginary part first.
//  - print order (segment 3 and the direct roots): descending modulus, moduli compared
//    rounded to 10 significant digits; then the negative imaginary part first.
// Remaining ties (distinct roots of one modulus and one sign) go by real part, then by
// imaginary part, ascending, so both orders are total and deterministic.
#pragma once

#include <vector>

#include "numeric/component_data.hpp"

namespace dynalist::numeric {

// Permutations: result[k] is the index of the k-th root in that order.
std::vector<int> mode_order(const std::vector<cdouble>& roots);
std::vector<int> print_order(const std::vector<cdouble>& roots);

// Sorts in place into print order.
void sort_print_order(std::vector<cdouble>& roots);

// |z| rounded to 10 significant digits (the print-order key): the double strtod gives for
// |z| printed "%.9e", which formatted_modulus_key computes so; modulus_key without formatting
// wherever the rounding is certain (the two agree on every double: tested).
double modulus_key(cdouble z);
double formatted_modulus_key(cdouble z);

}  // namespace dynalist::numeric
