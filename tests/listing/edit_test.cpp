// Dense tables of edit-descriptor cases (input -> exact field), in the style of {fmt}'s
// tests, plus a round-trip property: an E field read back is within half a unit of its
// last digit of the value printed.
#include "listing/edit.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace dynalist::listing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct ECase {
  double x;
  int w, d;
  const char* expected;
};

const ECase kECases[] = {
    // the report's own fields
    {60.0, 12, 5, " 6.00000E+01"},
    {-1550.0, 12, 5, "-1.55000E+03"},
    {1017500.0, 12, 5, " 1.01750E+06"},
    {-30000000.0, 12, 5, "-3.00000E+07"},
    {-41.5, 12, 5, "-4.15000E+01"},
    {-52.57933, 14, 6, " -5.257933E+01"},
    {68.70713, 14, 6, "  6.870713E+01"},
    {-0.8636231, 14, 6, " -8.636231E-01"},
    {-52.579332, 15, 7, " -5.2579332E+01"},
    {2.503649e-05, 15, 7, "  2.5036490E-05"},
    {-0.0095760037, 15, 7, " -9.5760037E-03"},
    {1.0, 15, 7, "  1.0000000E+00"},
    // exact zero, either sign
    {0.0, 12, 5, "          0."},
    {-0.0, 12, 5, "          0."},
    {0.0, 15, 7, "             0."},
    {0.0, 2, 5, "0."},
    {0.0, 1, 5, "*"},
    // exponents at and beyond two digits
    {1e99, 12, 5, " 1.00000E+99"},
    {1e-99, 12, 5, " 1.00000E-99"},
    {1e100, 11, 5, "1.00000+100"},
    {1e100, 12, 5, " 1.00000+100"},
    {1e-100, 12, 5, " 1.00000-100"},
    {-1e100, 12, 5, "-1.00000+100"},
    {-1e-100, 12, 5, "-1.00000-100"},
    {9.9999996e99, 12, 5, " 1.00000+100"},  // rounding carries into a third digit
    {1.7976931348623157e308, 12, 5, " 1.79769+308"},
    {5e-324, 12, 5, " 4.94066-324"},
    {2.2250738585072014e-308, 12, 5, " 2.22507-308"},
    {1e-5, 12, 5, " 1.00000E-05"},
    {1.0, 12, 5, " 1.00000E+00"},
    {-1.0, 12, 5, "-1.00000E+00"},
    // rounding, including the carry into the exponent
    {9.999995, 12, 5, " 1.00000E+01"},
    {-9.999995, 12, 5, "-1.00000E+01"},
    {9.999994, 12, 5, " 9.99999E+00"},
    {0.125, 12, 1, "     1.2E-01"},  // exact tie, glibc rounds to even like printf
    {0.135, 12, 1, "     1.4E-01"},
    {999999.5, 12, 5, " 1.00000E+06"},
    // d = 0 keeps the point
    {5.0, 6, 0, "5.E+00"},
    {-5.0, 7, 0, "-5.E+00"},
    {2.5, 7, 0, " 2.E+00"},
    // the specials
    {kNaN, 12, 5, "           I"},
    {-kNaN, 12, 5, "           I"},
    {kInf, 12, 5, "           R"},
    {-kInf, 12, 5, "          -R"},
    {kInf, 1, 5, "R"},
    {-kInf, 1, 5, "*"},
    {kNaN, 1, 5, "I"},
    // too wide for the field
    {-1550.0, 11, 5, "***********"},
    {1550.0, 11, 5, "1.55000E+03"},
    {1550.0, 10, 5, "**********"},
    {1e100, 10, 5, "**********"},
    {1.0, 1, 5, "*"},
};

TEST(FormatE, Table) {
  for (const ECase& c : kECases) {
    EXPECT_EQ(format_e(c.x, c.w, c.d), c.expected) << "x=" << c.x << " w=" << c.w << " d=" << c.d;
  }
}

TEST(FormatE, EveryFieldHasWidthW) {
  for (const ECase& c : kECases)
    EXPECT_EQ(format_e(c.x, c.w, c.d).size(), static_cast<std::size_t>(c.w));
}

TEST(FormatE, RejectsNonsenseDescriptors) {
  EXPECT_THROW(format_e(1.0, 0, 5), std::invalid_argument);
  EXPECT_THROW(format_e(1.0, -3, 5), std::invalid_argument);
  EXPECT_THROW(format_e(1.0, 12, -1), std::invalid_argument);
}

struct ICase {
  long long v;
  int w;
  const char* expected;
};

const ICase kICases[] = {
    {8, 5, "    8"},
    {0, 5, "    0"},
    {12, 5, "   12"},
    {-12, 5, "  -12"},
    {99999, 5, "99999"},
    {-9999, 5, "-9999"},
    {100000, 5, "*****"},
    {-10000, 5, "*****"},
    {7, 1, "7"},
    {-7, 1, "*"},
    {10, 1, "*"},
    {LLONG_MAX, 19, "9223372036854775807"},
    {LLONG_MIN, 20, "-9223372036854775808"},
    {LLONG_MIN, 19, "*******************"},
};

TEST(FormatI, Table) {
  for (const ICase& c : kICases) EXPECT_EQ(format_i(c.v, c.w), c.expected) << c.v << " I" << c.w;
  EXPECT_THROW(format_i(1, 0), std::invalid_argument);
}

const ECase kFCases[] = {
    {1.0, 6, 2, "  1.00"},       {2.0, 6, 2, "  2.00"},
    {0.0, 6, 2, "  0.00"},       {-0.0, 6, 2, "  0.00"},
    {-0.001, 6, 2, "  0.00"},  // prints as zero: no minus
    {-0.005001, 6, 2, " -0.01"}, {-1.5, 6, 2, " -1.50"},
    {12.345, 6, 2, " 12.35"},                                // 12.345 is a hair above in binary
    {999.99, 6, 2, "999.99"},    {999.995, 6, 2, "******"},  // rounds to 1000.00
    {-99.99, 6, 2, "-99.99"},    {-100.0, 6, 2, "******"},
    {3.0, 4, 0, "  3."},         {kNaN, 6, 2, "     I"},
    {kInf, 6, 2, "     R"},      {-kInf, 6, 2, "    -R"},
    {1e300, 6, 2, "******"},
};

TEST(FormatF, Table) {
  for (const ECase& c : kFCases) {
    EXPECT_EQ(format_f(c.x, c.w, c.d), c.expected) << "x=" << c.x << " F" << c.w << "." << c.d;
  }
  EXPECT_THROW(format_f(1.0, 0, 2), std::invalid_argument);
}

TEST(FieldLists, AreConcatenatedWithoutSeparators) {
  const std::vector<double> row = {0.0, 0.0, -1550.0, 0.0};
  EXPECT_EQ(format_e_list(row, 12, 5), "          0.          0.-1.55000E+03          0.");
  EXPECT_EQ(format_e_list(std::vector<double>{0.0, -1550.0}, 12, 5), "          0.-1.55000E+03");
  const std::vector<int> order = {1, 2, 7, 8};
  EXPECT_EQ(format_i_list(order, 5), "    1    2    7    8");
  EXPECT_EQ(format_e_list(std::vector<double>{}, 12, 5), "");
}

// Reads a field back: the three-digit exponent form has no E, so put it back for strtod.
double read_back(const std::string& field) {
  std::string text = field.substr(field.find_first_not_of(' '));
  if (text.find('E') == std::string::npos) {
    const std::size_t sign = text.find_last_of("+-");
    text.insert(sign, "E");
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << field;
  return v;
}

int printed_exponent(const std::string& field) {
  const std::size_t sign = field.find_last_of("+-");
  return std::atoi(field.c_str() + sign);
}

TEST(FormatE, RoundTripIsWithinHalfAUnitOfTheLastDigit) {
  std::mt19937_64 rng(19740101);  // fixed seed: the test is reproducible
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-305, 305);
  std::uniform_int_distribution<int> digits(1, 9);
  for (int k = 0; k < 20000; ++k) {
    const double x = (k % 2 ? -1.0 : 1.0) * mantissa(rng) * std::pow(10.0, exponent(rng));
    if (!std::isfinite(x) || x == 0.0) continue;
    const int d = digits(rng);
    const std::string field = format_e(x, d + 8, d);
    ASSERT_EQ(field.find('*'), std::string::npos) << field;
    const double back = read_back(field);
    const double half_unit = 0.5 * std::pow(10.0, printed_exponent(field) - d);
    EXPECT_LE(std::fabs(back - x), half_unit * (1.0 + 1e-12)) << x << " -> " << field;
  }
}

}  // namespace
}  // namespace dynalist::listing
