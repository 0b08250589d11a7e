// FORTRAN edit descriptors as the CDC 6600 printed them (../shared/spec/LISTING.md):
// 1PEw.d, Iw and Fw.d, each returning exactly w characters. The listing is assembled
// from these fields, so every number the program prints goes through this file.
#pragma once

#include <span>
#include <string>

namespace dynalist::listing {

// 1PEw.d: "-d.ddddE+ee" right-justified in w columns. The digits are printf("%.*E", d, x);
// the sign is printed only when negative; an exponent beyond +-99 drops the E and takes three
// digits ("1.00000+100"). Exact zero of either sign prints "0.", NaN "I" (indefinite),
// +inf "R", -inf "-R". A value that does not fit fills the field with '*'.
std::string format_e(double x, int w, int d);

// Iw: right-justified integer, '*' filled when too wide.
std::string format_i(long long v, int w);

// Fw.d: printf("%.*f", d, x) right-justified ("  1.00" for F6.2 of 1). Zero prints with
// its digits ("  0.00", no "0." special case); a value whose digits are all zero prints
// without a minus sign ("-0.001" in F6.2 is "  0.00"). NaN/inf as in format_e; too wide
// fills the field with '*'.
std::string format_f(double x, int w, int d);

// A field list: the values concatenated with no separator, as a FORTRAN WRITE does
// ("0.-1.55000E+03").
std::string format_e_list(std::span<const double> xs, int w, int d);
std::string format_i_list(std::span<const int> vs, int w);

}  // namespace dynalist::listing
