// deck::report_faults: a numeric segment's faults as errors at their values' cards.
#include <gtest/gtest.h>

#include "deck/model.hpp"

namespace dynalist::deck {
namespace {

model::InputFault fault(std::string variable, int i, int j, std::string message,
                        std::string fallback = {}) {
  model::InputFault f;
  f.variable = std::move(variable);
  f.i = i;
  f.j = j;
  f.message = std::move(message);
  f.fallback = std::move(fallback);
  return f;
}

TEST(ReportFaults, EachFaultIsAnErrorAtItsElementInOrderThenInputError) {
  Origins o;
  o.set("MODES", 2, 1, {"edit.deck", 12, 10, ""});
  o.set("MODES", 4, 1, {"edit.deck", 12, 20, ""});
  diag::Sink sink;
  EXPECT_THROW(
      report_faults({fault("MODES", 2, 1, "first"), fault("MODES", 4, 1, "second")}, o, sink),
      diag::InputError);
  ASSERT_EQ(sink.error_count(), 2u);
  EXPECT_EQ(sink.all()[0].where.column, 10);
  EXPECT_EQ(sink.all()[0].message, "first");
  EXPECT_EQ(sink.all()[1].where.column, 20);
  EXPECT_EQ(sink.all()[1].message, "second");
}

TEST(ReportFaults, TheFallbackIsNamedOnlyWhenTheValueHasNoOrigin) {
  Origins with_mass;
  with_mass.set("COMNAM", 1, 1, {"c.deck", 3, 8, ""});
  with_mass.set("AMASS", 1, 1, {"c.deck", 5, 9, ""});
  Origins without_mass;
  without_mass.set("COMNAM", 1, 1, {"c.deck", 3, 8, ""});
  for (const Origins* o : {&with_mass, &without_mass}) {
    diag::Sink sink;
    EXPECT_THROW(report_faults({fault("AMASS", 1, 1, "m", "COMNAM")}, *o, sink), diag::InputError);
    ASSERT_EQ(sink.error_count(), 1u);
    EXPECT_EQ(sink.all()[0].where.card, o == &with_mass ? 5 : 3);
  }
}

TEST(ReportFaults, NoFaultsReportNothingAndDoNotThrow) {
  diag::Sink sink;
  report_faults({}, Origins{}, sink);
  EXPECT_TRUE(sink.all().empty());
}

}  // namespace
}  // namespace dynalist::deck
