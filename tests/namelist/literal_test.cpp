// NAMELIST constants: integer vs real, every form of DECK.md, and the malformed ones.
#include "namelist/literal.hpp"

#include <gtest/gtest.h>

#include <cfloat>

namespace dynalist::namelist {
namespace {

using P = LiteralResult::Problem;

TEST(Literal, Integers) {
  for (auto [text, value] : {std::pair{"0", 0LL},
                             {"4", 4LL},
                             {"-3", -3LL},
                             {"+12", 12LL},
                             {"250000", 250000LL},
                             {"007", 7LL}}) {
    const LiteralResult r = parse_literal(text);
    EXPECT_EQ(r.problem, P::none) << text;
    EXPECT_TRUE(r.literal.is_integer()) << text;
    EXPECT_EQ(r.literal.integer, value) << text;
  }
}

TEST(Literal, RealsInEveryForm) {
  const std::pair<const char*, double> cases[] = {
      {"1.33E4", 1.33e4}, {"-5E5", -5e5}, {"2.82E+05", 2.82e5}, {"60.", 60.0},
      {".5", 0.5},        {"1.E3", 1e3},  {"-.25", -0.25},      {"3E-2", 3e-2},
      {"1.0D2", 100.0},   {"+4.5", 4.5},  {"0.", 0.0},          {"1.00", 1.0},
  };
  for (auto [text, value] : cases) {
    const LiteralResult r = parse_literal(text);
    EXPECT_EQ(r.problem, P::none) << text;
    EXPECT_TRUE(r.literal.is_real()) << text;
    EXPECT_DOUBLE_EQ(r.literal.real, value) << text;
  }
}

TEST(Literal, MalformedNumbers) {
  for (const char* text : {"6O.", "1.2.3", "1E", "1E+", "-", ".", "+.", "5E5X", "1,0", "2-3"}) {
    const LiteralResult r = parse_literal(text);
    EXPECT_EQ(r.problem, P::malformed) << text;
    EXPECT_FALSE(r.literal.valid()) << text;
    EXPECT_NE(r.message.find("malformed number"), std::string::npos) << r.message;
  }
}

TEST(Literal, NanAndInfAreNamesNotNumbers) {
  for (const char* text : {"NAN", "INF", "-INF", "INFINITY", "E5", "X"}) {
    const LiteralResult r = parse_literal(text);
    EXPECT_EQ(r.problem, P::name_not_number) << text;
    EXPECT_NE(r.message.find("is a name, not a number"), std::string::npos) << r.message;
  }
}

TEST(Literal, OverflowIsAnError) {
  LiteralResult r = parse_literal("1E999");
  EXPECT_EQ(r.problem, P::overflow);
  EXPECT_FALSE(r.literal.valid());
  r = parse_literal("-1.0E400");
  EXPECT_EQ(r.problem, P::overflow);
  r = parse_literal("99999999999999999999");
  EXPECT_EQ(r.problem, P::overflow);
  EXPECT_NE(r.message.find("too large"), std::string::npos);
}

TEST(Literal, UnderflowOfANonzeroConstantIsFlagged) {
  LiteralResult r = parse_literal("1E-999");
  EXPECT_EQ(r.problem, P::underflow);
  EXPECT_TRUE(r.literal.is_real());
  EXPECT_EQ(r.literal.real, 0.0);
  r = parse_literal("0.0E-999");  // zero written small is just zero
  EXPECT_EQ(r.problem, P::none);
  r = parse_literal("1E-300");  // small but representable
  EXPECT_EQ(r.problem, P::none);
  EXPECT_GT(r.literal.real, 0.0);
}

}  // namespace
}  // namespace dynalist::namelist
