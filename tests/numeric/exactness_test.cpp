// METHOD.md's exactness check: with every mode kept, T is square and the synthesis must
// give the roots of the directly coupled system.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "direct.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "random_system.hpp"
#include "root_match.hpp"
#include "synthesis_helpers.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

using reference::keep_modes;
using reference::lambdas;

void expect_exact(const std::vector<ComponentData>& file, const deck::Segment3& syn,
                  SynthesisOptions::Form form) {
  const auto edited = edit_modes(file, keep_modes(file)).value();
  SynthesisOptions options;
  options.form = form;
  const SynthesisResult r = synthesize(edited, syn, options).value();
  int dropped = -1;
  const std::vector<cdouble> direct = reference::direct_coupled_roots(file, syn, &dropped);
  EXPECT_EQ(dropped, 0);
  ASSERT_EQ(r.roots.size(), direct.size());
  EXPECT_LT(reference::worst_match(lambdas(r), direct), 1e-9);
  EXPECT_LT(reference::worst_match(direct, lambdas(r)), 1e-9);
  for (const auto& root : r.roots) EXPECT_LT(root.residual, 1e-10) << root.lambda;
}

TEST(Exactness, TvsCarWithAllTwelveTruckModes) {
  const std::vector<ComponentData> file = {compute_component_modes(testing::truck()).value(),
                                           compute_component_modes(testing::body()).value()};
  expect_exact(file, testing::table7(), SynthesisOptions::Form::real_only);
  expect_exact(file, testing::table7(), SynthesisOptions::Form::complex_only);
}

TEST(Exactness, RandomDampedNonSymmetricComponents) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const auto body = testing::random_component(rng, 7.0, 0, 3, 2);
    const auto truck = testing::random_component(rng, 3.25, 2, 0, 4);
    const deck::Segment3 syn = testing::random_constraints(rng, body, truck);
    const std::vector<ComponentData> file = {compute_component_modes(truck.component).value(),
                                             compute_component_modes(body.component).value()};
    expect_exact(file, syn, SynthesisOptions::Form::automatic);
    expect_exact(file, syn, SynthesisOptions::Form::complex_only);
  }
}

TEST(Exactness, TruncationChangesTheRootsButKeepsThemAccurate) {
  // Six of twelve truck modes: not the direct roots any more (that is the point of
  // Table 9), yet every root solves its own synthesized problem.
  const std::vector<ComponentData> file = {compute_component_modes(testing::truck()).value(),
                                           compute_component_modes(testing::body()).value()};
  const auto edited = edit_modes(file, testing::table9_edit()).value();
  const SynthesisResult r = synthesize(edited, testing::table7()).value();
  const auto direct = reference::direct_coupled_roots(file, testing::table7());
  EXPECT_EQ(direct.size(), 28u);
  EXPECT_EQ(r.roots.size(), 16u);
  EXPECT_GT(reference::worst_match(lambdas(r), direct), 1e-6);
}

}  // namespace
}  // namespace dynalist::numeric
