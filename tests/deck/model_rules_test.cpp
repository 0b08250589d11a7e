// The model rules shared by the deck builder and the JSON reader: each rule's faults in both
// spellings, with the variable and element each reader places them at.
#include "deck/model_rules.hpp"

#include <gtest/gtest.h>

#include "deck/limits.hpp"

namespace dynalist::deck::rules {
namespace {

struct Expected {
  std::string variable;
  int index;
  std::string message;
};

void expect_faults(const Faults& got, const std::vector<Expected>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].variable, want[k].variable) << k;
    EXPECT_EQ(got[k].index, want[k].index) << k;
    EXPECT_EQ(got[k].message, want[k].message) << k;
  }
}

TEST(ModelRules, ComponentSizesInBothSpellings) {
  struct Case {
    std::optional<long long> nj;
    long long ncon, nrigs, nfree;
    bool sized;
    std::vector<Expected> deck, json;
  };
  const std::vector<Case> cases = {
      {4, 2, 0, 2, true, {}, {}},
      {2000000000,
       0,
       0,
       1,
       false,
       {{"NJ", 0, "NJ=2000000000 is out of range 1..5000 (limit of this program)"}},
       {{"NJ", 0, "nj=2000000000 is out of range 1..5000 (limit of this program)"}}},
      {4,
       -1,
       0,
       6000,
       false,
       {{"NCON", 0, "NCON=-1 is out of range 0..5000"},
        {"NFREE", 0, "NFREE=6000 is out of range 0..5000"}},
       {{"NCON", 0, "ncon=-1 is out of range 0..5000"},
        {"NFREE", 0, "nfree=6000 is out of range 0..5000"}}},
      {4,
       3000,
       3000,
       0,
       false,
       {{"NFREE", 0, "NCON+NRIGS+NFREE=6000 is more than 5000"}},
       {{"NFREE", 0, "ncon+nrigs+nfree=6000 is more than 5000"}}},
      {4,
       0,
       0,
       5,
       true,
       {{"NFREE", 0, "NFREE=5 is more than NJ=4"}},
       {{"NFREE", 0, "nfree=5 is more than nj=4"}}},
      {4,
       0,
       0,
       0,
       true,
       {{"", 0, "NCON+NRIGS+NFREE is 0: the component has no coordinates to keep"}},
       {{"", 0, "ncon+nrigs+nfree is 0: the component has no coordinates to keep"}}},
      {std::nullopt, 0, 0, 1, false, {}, {}},  // the reader reports a missing NJ
  };
  for (const Case& c : cases) {
    Faults deck, json;
    EXPECT_EQ(check_component_sizes(c.nj, c.ncon, c.nrigs, c.nfree, Spelling::deck, deck), c.sized);
    EXPECT_EQ(check_component_sizes(c.nj, c.ncon, c.nrigs, c.nfree, Spelling::json, json), c.sized);
    expect_faults(deck, c.deck);
    expect_faults(json, c.json);
  }
}

TEST(ModelRules, FreeCoordinatesAreDistinctCoordinates) {
  Faults deck, json;
  check_free_coordinates({1, 5, 1, 0}, 4, false, Spelling::deck, deck);
  check_free_coordinates({1, 5, 1, 0}, 4, false, Spelling::json, json);
  expect_faults(deck, {{"NCORCN", 2, "NCORCN(2)=5 is not a coordinate 1..4 (NJ)"},
                       {"NCORCN", 3, "NCORCN(3)=1 repeats a free coordinate"},
                       {"NCORCN", 4, "NCORCN(4)=0 is not a coordinate 1..4 (NJ)"}});
  expect_faults(json, {{"NCORCN", 2, "value 5 is not a coordinate 1..4 (nj)"},
                       {"NCORCN", 3, "value 1 repeats a free coordinate"},
                       {"NCORCN", 4, "value 0 is not a coordinate 1..4 (nj)"}});
  Faults skipped;
  check_free_coordinates({0, 2}, 4, true, Spelling::deck, skipped);  // 0: reported as missing
  EXPECT_TRUE(skipped.empty());
}

TEST(ModelRules, IarangIsAPermutation) {
  Faults deck, json;
  check_permutation({2, 3, 2, 4}, false, Spelling::deck, deck);
  check_permutation({2, 3, 2, 4}, false, Spelling::json, json);
  expect_faults(
      deck, {{"IARANG", 3, "IARANG(3)=2 repeats IARANG(1): IARANG must be a permutation of 1..4"}});
  expect_faults(json,
                {{"IARANG", 3, "value 2 repeats iarang/0: iarang must be a permutation of 1..4"}});
  Faults range;
  check_permutation({0, 1, 4}, false, Spelling::deck, range);
  expect_faults(
      range,
      {{"IARANG", 1, "IARANG(1)=0 is out of range 1..3: IARANG must be a permutation of 1..3"},
       {"IARANG", 3, "IARANG(3)=4 is out of range 1..3: IARANG must be a permutation of 1..3"}});
  range.clear();
  check_permutation({0, 1}, true, Spelling::json, range);  // 0: not read, already reported
  EXPECT_TRUE(range.empty());
}

TEST(ModelRules, CountsAndLimits) {
  Faults f;
  count_mismatch("NCORCN", 3, "values", "NFREE", 2, "NCORCN", Spelling::deck, f);
  count_mismatch("NCORCN", 3, "values", "NFREE", 2, "NCORCN", Spelling::json, f);
  count_mismatch("PRENAM", 3, "names", "NCOMP", 2, "NCOMP", Spelling::json, f);
  count_mismatch("PRENAM", 2, "names", "NCOMP", 2, "NCOMP", Spelling::json, f);  // agree
  expect_faults(f, {{"NCORCN", 0, "NCORCN has 3 values but NFREE=2"},
                    {"NCORCN", 0, "free_coordinates has 3 values but nfree=2"},
                    {"NCOMP", 0, "prenam has 3 names but ncomp=2"}});
  f.clear();
  EXPECT_TRUE(check_mode_counts_length(limits::kMaxComponents, "NMODE2", Spelling::deck, f));
  EXPECT_FALSE(check_mode_counts_length(limits::kMaxComponents + 1, "MODES", Spelling::json, f));
  std::vector<int> nmode2 = {4, -1, static_cast<int>(limits::kMaxModes) + 1};
  check_mode_counts(nmode2, Spelling::deck, f);
  EXPECT_EQ(nmode2, (std::vector<int>{4, 0, 0}));  // so that MODES can still be sized
  EXPECT_TRUE(check_g_columns(limits::kMaxColumnsG, "IARANG", f));
  EXPECT_FALSE(check_g_columns(limits::kMaxColumnsG + 1, "IARANG", f));
  EXPECT_TRUE(check_g_elements(200, limits::kMaxElementsG / 200, "NROWG", f));
  EXPECT_FALSE(check_g_elements(200, limits::kMaxElementsG / 200 + 1, "G", f));
  expect_faults(f, {{"MODES", 0, "modes has 1001 elements; at most 1000 components"},
                    {"NMODE2", 2, "NMODE2(2)=-1 is out of range 0..10000"},
                    {"NMODE2", 3, "NMODE2(3)=10001 is out of range 0..10000"},
                    {"IARANG", 0, "G would have 100001 columns; at most 100000"},
                    {"G", 0, "G would have 20000200 elements; at most 20000000"}});
}

TEST(ModelRules, JsonKeysOfTheVariables) {
  EXPECT_EQ(json_key("NCORCN"), "free_coordinates");
  EXPECT_EQ(json_key("G"), "constraints");
  EXPECT_EQ(json_key("NMODE2"), "nmode2");
  EXPECT_EQ(json_key("NJ"), "nj");
}

}  // namespace
}  // namespace dynalist::deck::rules
