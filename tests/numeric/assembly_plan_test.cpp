// AssemblyPlan against segment 3's own assembly: the same pencil and the same spatial halves
// (to rounding: BLAS sums in another order), before and after a component changes, and the
// refusal of a split pair.
#include "numeric/assembly_plan.hpp"

#include <gtest/gtest.h>

#include <random>

#include "numeric/assembly.hpp"
#include "numeric/segments.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

std::vector<ComponentData> tvs_edited(const deck::Component& truck, const deck::Segment2& edit) {
  deck::Origins none;
  diag::Sink sink;
  const std::vector<ComponentData> file = {compute_component_modes(truck, none, sink),
                                           compute_component_modes(testing::body(), none, sink)};
  return edit_modes(file, edit, none, sink);
}

const deck::Segment2 all_modes{{12, 0}, {{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, {}}};

double relative(const MatrixXd& x, const MatrixXd& y) {
  return (x - y).norm() / y.norm();
}

// The plan's pencil and halves against assemble() and spatial_halves() on the same data.
void expect_same_as_segment3(AssemblyPlan& plan, const Coupling& cp) {
  ASSERT_TRUE(plan.ok());
  std::vector<MatrixXd> bases;
  for (const Instance& inst : cp.instances) bases.push_back(*real_mode_basis(*inst.data));
  const Assembled<double> sys = assemble(cp, bases);
  MatrixXd a, b;
  plan.assemble(a, b);
  ASSERT_EQ(a.rows(), sys.a.rows());
  ASSERT_EQ(plan.size(), sys.a.rows());
  EXPECT_LT(relative(a, sys.a), 1e-14);
  EXPECT_LT(relative(b, sys.b), 1e-14);
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    EXPECT_EQ(plan.eta_offset(k), sys.eta_offset[k]);
    EXPECT_EQ(plan.modes(k), bases[k]);
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  const MatrixXd v = MatrixXd::NullaryExpr(a.rows(), 7, [&] { return g(rng); });
  MatrixXd upper, lower;
  spatial_halves(cp, sys, v, upper, lower);
  EXPECT_LT(relative(plan.upper_map() * v, upper), 1e-14);
  EXPECT_LT(relative(plan.lower_map() * v, lower), 1e-14);
}

TEST(AssemblyPlan, GivesSegment3sPencilAndHalves) {
  const auto edited = tvs_edited(testing::truck(), all_modes);
  deck::Origins none;
  diag::Sink sink;
  const Coupling cp = couple(edited, testing::table7(), none, sink);
  AssemblyPlan plan(cp);
  expect_same_as_segment3(plan, cp);
}

// A changed component (other damping: other modes and another state form) is read again
// on refresh(), and only then.
TEST(AssemblyPlan, RefreshReadsTheChangedComponent) {
  auto edited = tvs_edited(testing::truck(), all_modes);
  deck::Origins none;
  diag::Sink sink;
  const Coupling cp = couple(edited, testing::table7(), none, sink);
  AssemblyPlan plan(cp);
  MatrixXd a0, b0;
  plan.assemble(a0, b0);

  deck::Component slower = testing::truck();
  slower.damp(0, 0) *= 1.7;
  slower.damp(4, 4) *= 1.7;
  edited[0] = tvs_edited(slower, all_modes)[0];
  MatrixXd a1, b1;
  plan.assemble(a1, b1);
  EXPECT_EQ(a1, a0);  // not read yet
  ASSERT_TRUE(plan.refresh(&edited[0]));
  plan.assemble(a1, b1);
  EXPECT_GT(relative(a1, a0), 1e-6);
  expect_same_as_segment3(plan, cp);
}

TEST(AssemblyPlan, ASplitPairIsRefused) {
  const auto edited = tvs_edited(testing::truck(), deck::Segment2{{5, 0}, {{1, 2, 3, 4, 5}, {}}});
  deck::Origins none;
  diag::Sink sink;
  const Coupling cp = couple(edited, testing::table7(), none, sink);
  ASSERT_FALSE(real_mode_basis(edited[0]).has_value());
  const AssemblyPlan plan(cp);
  EXPECT_FALSE(plan.ok());
}

}  // namespace
}  // namespace dynalist::numeric
