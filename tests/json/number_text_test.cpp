#include "json/number_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <random>

namespace dynalist::json {
namespace {

TEST(FortranReal, ReportStyleSpellings) {
  EXPECT_EQ(fortran_real(60.0), "60.");
  EXPECT_EQ(fortran_real(290.0), "290.");
  EXPECT_EQ(fortran_real(5E5), "5E5");
  EXPECT_EQ(fortran_real(-5E5), "-5E5");
  EXPECT_EQ(fortran_real(2.82E5), "2.82E5");
  EXPECT_EQ(fortran_real(-6E6), "-6E6");
  EXPECT_EQ(fortran_real(13300.0), "13300.");  // tie with 1.33E4: the fixed form
  EXPECT_EQ(fortran_real(1.0), "1.");
  EXPECT_EQ(fortran_real(0.5), "0.5");
  EXPECT_EQ(fortran_real(1E-5), "1E-5");
  EXPECT_EQ(fortran_real(-1.25E-7), "-1.25E-7");
  EXPECT_EQ(fortran_real(0.0), "0.");
  EXPECT_EQ(fortran_real(123.456), "123.456");
}

TEST(FortranReal, EverySpellingIsARealConstant) {
  for (double v : {60.0, 5E5, 0.5, 1E-300, 1.7976931348623157E308, 4.9E-324}) {
    const std::string s = fortran_real(v);
    EXPECT_TRUE(s.find('.') != std::string::npos || s.find('E') != std::string::npos) << s;
  }
}

TEST(FortranReal, ReadsBackToTheSameDouble) {
  std::mt19937_64 rng(42);
  for (int k = 0; k < 20000; ++k) {
    double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const std::string s = fortran_real(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  for (int k = 0; k < 20000; ++k) {
    const double v = std::uniform_real_distribution<double>(-1E7, 1E7)(rng);
    const std::string s = fortran_real(v);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
}

TEST(FortranReal, NonFiniteIsRefused) {
  EXPECT_THROW(fortran_real(INFINITY), std::invalid_argument);
  EXPECT_THROW(fortran_real(NAN), std::invalid_argument);
}

TEST(NameText, FormatAndParse) {
  EXPECT_EQ(name_text(1.0), "1.00");
  EXPECT_EQ(name_text(12.5), "12.50");
  EXPECT_EQ(name_text(1.005), "1.005");  // F6.2 would lose it
  EXPECT_EQ(parse_name("1.00"), 1.0);
  EXPECT_EQ(parse_name("2"), 2.0);
  EXPECT_EQ(parse_name("1.005"), 1.005);
  EXPECT_FALSE(parse_name("truck").has_value());
  EXPECT_FALSE(parse_name("").has_value());
  EXPECT_FALSE(parse_name("1.0x").has_value());
}

}  // namespace
}  // namespace dynalist::json
