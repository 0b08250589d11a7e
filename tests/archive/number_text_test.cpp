// Numbers as listings print them and scans hold them: one dense table of tokens, what they
// read as, and the tokens that are no numbers at all.
#include "archive/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dynalist::archive {
namespace {

using F = NumberText::Form;

struct Case {
  const char* token;
  std::vector<std::string> read_as;  // empty: not numbers
  std::vector<std::string> text;     // the printed parts (empty: the same as read_as)
};

const std::vector<Case> kCases = {
    // The edit descriptors as printed.
    {"-5.257933E+01", {"-5.257933E+01"}, {}},
    {"6.870713E+01", {"6.870713E+01"}, {}},
    {"0.", {"0."}, {}},
    {"1.00", {"1.00"}, {}},
    {"8", {"8"}, {}},
    {"1.00000+100", {"1.00000+100"}, {}},
    {"-1.00000-100", {"-1.00000-100"}, {}},
    {"I", {"I"}, {}},
    {"R", {"R"}, {}},
    {"-R", {"-R"}, {}},
    {"************", {"************"}, {}},
    // Fixed fields run together: a negative value fills its field.
    {"0.-1.55000E+03", {"0.", "-1.55000E+03"}, {}},
    {"5.00000E+05-6.00000E+06-5.00000E+05", {"5.00000E+05", "-6.00000E+06", "-5.00000E+05"}, {}},
    {"-4.15000E+01-1.00000E+00", {"-4.15000E+01", "-1.00000E+00"}, {}},
    {"1.00000+100-2.00000E+00", {"1.00000+100", "-2.00000E+00"}, {}},
    // A blank lost between two positive values: the E exponent has two digits.
    {"5.00000E+052.82000E+05", {"5.00000E+05", "2.82000E+05"}, {}},
    // OCR confusions inside a number.
    {"-2,9197367E-01", {"-2.9197367E-01"}, {"-2,9197367E-01"}},
    {"1.000000CE+00", {"1.0000000E+00"}, {"1.000000CE+00"}},
    {"1.0OOOOOOE+00", {"1.0000000E+00"}, {"1.0OOOOOOE+00"}},
    {"l.0000000E+00", {"1.0000000E+00"}, {"l.0000000E+00"}},
    {"2.549I50E+01", {"2.549150E+01"}, {"2.549I50E+01"}},
    {"O.", {"0."}, {"O."}},
    {"C.", {"0."}, {"C."}},
    {"D.", {"0."}, {"D."}},
    {"\xCE\x9F.", {"0."}, {"\xCE\x9F."}},  // Greek capital omicron
    {"\xD0\xA1.", {"0."}, {"\xD0\xA1."}},  // Cyrillic capital Es
    {"\xE2\x88\x92"
     "5.2E+01",
     {"-5.2E+01"},
     {"\xE2\x88\x92"
      "5.2E+01"}},                            // minus sign
    {"1\xC3\x98.", {"10."}, {"1\xC3\x98."}},  // slashed zero
    // Not numbers.
    {"ROW", {}, {}},
    {"COLUMN", {}, {}},
    {"(NJ)", {}, {}},
    {"=", {}, {}},
    {"1.00:", {}, {}},
    {"00.00.00.JOB", {}, {}},
    {"CO", {}, {}},  // no digit: a word, even though C and O read as 0 inside numbers
    {"IO", {}, {}},
    {"1-2", {}, {}},  // an integer never touches a neighbour
    {"E+05", {}, {}},
    {".", {}, {}},
    {"-", {}, {}},
};

TEST(NumberText, TableOfTokens) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.token);
    const auto got = read_numbers(c.token);
    if (c.read_as.empty()) {
      EXPECT_FALSE(got.has_value());
      continue;
    }
    ASSERT_TRUE(got.has_value());
    ASSERT_EQ(got->size(), c.read_as.size());
    for (std::size_t k = 0; k < got->size(); ++k) {
      EXPECT_EQ((*got)[k].read_as, c.read_as[k]);
      EXPECT_EQ((*got)[k].text, c.text.empty() ? c.read_as[k] : c.text[k]);
    }
  }
}

TEST(NumberText, FormsAndValues) {
  auto one = [](const char* t) { return read_numbers(t).value().at(0); };
  EXPECT_EQ(one("-5.257933E+01").form, F::e_format);
  EXPECT_DOUBLE_EQ(one("-5.257933E+01").value, -52.57933);
  EXPECT_EQ(one("0.").form, F::zero);
  EXPECT_EQ(one("0.").value, 0.0);
  EXPECT_EQ(one("1.00").form, F::fixed);
  EXPECT_EQ(one("12").form, F::integer);
  EXPECT_DOUBLE_EQ(one("1.00000+100").value, 1e100);
  EXPECT_DOUBLE_EQ(one("-1.00000-100").value, -1e-100);
  EXPECT_TRUE(std::isnan(one("I").value));
  EXPECT_EQ(one("R").value, INFINITY);
  EXPECT_EQ(one("-R").value, -INFINITY);
  EXPECT_TRUE(std::isnan(one("***").value));
}

TEST(NumberText, HalfAUnitInTheLastDigit) {
  EXPECT_DOUBLE_EQ(half_unit("-2.549456E+01"), 0.5e-5);
  EXPECT_DOUBLE_EQ(half_unit("-5.2579332E+01"), 0.5e-6);
  EXPECT_DOUBLE_EQ(half_unit("1.00"), 0.005);
  EXPECT_EQ(half_unit("0."), 0.0);  // printed for an exact zero only
  EXPECT_EQ(half_unit("8"), 0.0);
}

TEST(NumberText, LookalikesMapToAsciiAndKeepTheirBytes) {
  std::vector<std::size_t> origin;
  const std::string a = ascii_lookalikes(
      "\xCE\x9F"
      "1\xE2\x80\x93x\xE2\x98\x83",
      &origin);
  EXPECT_EQ(a, "O1-x?");  // U+2603 (a snowman) is no look-alike: '?'
  ASSERT_EQ(origin.size(), a.size() + 1);
  EXPECT_EQ(origin[0], 0u);
  EXPECT_EQ(origin[1], 2u);
  EXPECT_EQ(origin[2], 3u);
  EXPECT_EQ(origin[3], 6u);
  EXPECT_EQ(origin[4], 7u);
  EXPECT_EQ(origin[5], 10u);
}

}  // namespace
}  // namespace dynalist::archive
