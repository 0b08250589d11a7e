// A value read from a model file that turns out wrong at run time (against the tape) is
// reported with its JSON path: segment 2 asked for a mode the component does not have.
#include <gtest/gtest.h>

#include "json/model_json.hpp"
#include "numeric/segments.hpp"

namespace dynalist::json {
namespace {

TEST(RuntimeOrigins, SegmentTwoNamesTheJsonPathOfABadMode) {
  const std::string text = R"({"format": "dynalist-model", "version": 1, "title": "T",
    "steps": [{"ntype": 2, "modes": [[1, 2, 3, 9]]}]})";
  diag::Sink sink;
  const deck::Run run = run_from_json("edit.json", text, sink);
  const auto& step = run.steps.at(0);

  numeric::ComponentData c;  // a component with 4 modes on the file
  c.name = 1.0;
  c.nj = 2;
  c.nfree = 2;
  c.mass = c.damping = c.stiffness = deck::Matrix(2, 2);
  c.phi = deck::Matrix(2, 2);
  c.eigenvalues = {{-1, -2}, {-1, 2}, {-3, -4}, {-3, 4}};
  c.eigenvectors = numeric::ComplexMatrix(4, 4);
  c.original_mode_numbers = {1, 2, 3, 4};

  EXPECT_THROW(
      deck::report_faults(numeric::edit_modes({c}, std::get<deck::Segment2>(step.body)).faults(),
                          step.origins, sink),
      diag::InputError);
  bool named = false;
  for (const auto& d : sink.all()) {
    if (d.severity == diag::Severity::error && d.where.json_path == "/steps/0/modes/0/3") {
      named = true;
      EXPECT_EQ(d.where.file, "edit.json");
    }
  }
  EXPECT_TRUE(named) << (sink.all().empty() ? "no diagnostics" : diag::format(sink.all()[0]));
}

}  // namespace
}  // namespace dynalist::json
