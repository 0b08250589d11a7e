// Segment 2: the edit and every error it names by card and column.
#include <gtest/gtest.h>

#include "numeric/segments.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

std::vector<ComponentData> tvs_file() {
  return {compute_component_modes(testing::truck()).value(),
          compute_component_modes(testing::body()).value()};
}

diag::SourceRef at(int card, int column) {
  return {"edit.deck", card, column, ""};
}

// NMODE2 on card 10, MODES(k, i) on card 11 + i, column 5 k.
deck::Origins edit_origins() {
  deck::Origins o;
  o.set("NMODE2", 1, 1, at(10, 8));
  o.set("NMODE2", 2, 1, at(10, 10));
  for (int i = 1; i <= 2; ++i)
    for (int k = 1; k <= 12; ++k) o.set("MODES", k, i, at(11 + i, 5 * k));
  return o;
}

TEST(Segment2, KeepsTheListedModesInOrderWithTheirNumbers) {
  const auto file = tvs_file();
  deck::Segment2 s{{3, 0}, {{7, 3, 5}, {}}};
  diag::Sink sink;
  const auto edited = edit_modes(file, s).value();
  ASSERT_EQ(edited.size(), 2u);
  EXPECT_EQ(edited[0].original_mode_numbers, (std::vector<int>{7, 3, 5}));
  EXPECT_EQ(edited[0].eigenvalues[0], file[0].eigenvalues[6]);
  EXPECT_EQ(edited[0].eigenvectors.cols, 3);
  EXPECT_EQ(edited[0].eigenvectors(4, 1), file[0].eigenvectors(4, 2));
  EXPECT_EQ(edited[1].mode_count(), 0);
  // Editing the edited file keeps the segment-1 numbers.
  const auto again = edit_modes(edited, deck::Segment2{{1, 0}, {{3}, {}}}).value();
  EXPECT_EQ(again[0].original_mode_numbers, (std::vector<int>{5}));
  EXPECT_EQ(sink.error_count(), 0u);
}

TEST(Segment2, NeedsOneNmode2PerComponent) {
  diag::Sink sink;
  EXPECT_THROW(deck::report_faults(
                   edit_modes(tvs_file(), deck::Segment2{{6}, {{1, 2, 3, 4, 5, 6}}}).faults(),
                   edit_origins(), sink),
               diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_EQ(sink.all()[0].where.card, 10);
  EXPECT_EQ(sink.all()[0].where.column, 8);
  EXPECT_NE(sink.all()[0].message.find("NMODE2"), std::string::npos);
}

TEST(Segment2, Nmode2BeyondTheModesOfItsComponent) {
  diag::Sink sink;
  EXPECT_THROW(
      deck::report_faults(
          edit_modes(tvs_file(), deck::Segment2{{6, 1}, {{1, 2, 3, 4, 5, 6}, {1}}}).faults(),
          edit_origins(), sink),
      diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_EQ(sink.all()[0].where.column, 10);  // NMODE2(2): the body has no modes
  EXPECT_NE(sink.all()[0].message.find("NMODE2(2)"), std::string::npos);
}

TEST(Segment2, BadAndRepeatedModesAreAllReported) {
  diag::Sink sink;
  deck::Segment2 s{{4, 0}, {{1, 13, 2, 1}, {}}};
  EXPECT_THROW(deck::report_faults(edit_modes(tvs_file(), s).faults(), edit_origins(), sink),
               diag::InputError);
  ASSERT_EQ(sink.error_count(), 2u);
  EXPECT_EQ(sink.all()[0].where.card, 12);  // MODES(2,1) = 13 of 12 modes
  EXPECT_EQ(sink.all()[0].where.column, 10);
  EXPECT_NE(sink.all()[0].message.find("MODES(2,1) = 13"), std::string::npos);
  EXPECT_EQ(sink.all()[1].where.column, 20);  // MODES(4,1) repeats mode 1
  EXPECT_NE(sink.all()[1].message.find("repeated"), std::string::npos);
}

TEST(Segment2, ZeroIsNotAMode) {
  diag::Sink sink;
  EXPECT_THROW(
      deck::report_faults(edit_modes(tvs_file(), deck::Segment2{{1, 0}, {{0}, {}}}).faults(),
                          edit_origins(), sink),
      diag::InputError);
  EXPECT_EQ(sink.all().at(0).where.column, 5);
}

TEST(Segment2, TooFewModesForNmode2) {
  diag::Sink sink;
  EXPECT_THROW(
      deck::report_faults(edit_modes(tvs_file(), deck::Segment2{{3, 0}, {{1, 2}, {}}}).faults(),
                          edit_origins(), sink),
      diag::InputError);
  EXPECT_EQ(sink.all().at(0).where.column, 8);
}

}  // namespace
}  // namespace dynalist::numeric
