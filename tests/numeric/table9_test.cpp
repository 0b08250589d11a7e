// Table 9 of the report, computed from Tables 2-7: every printed eigenvalue digit and the
// printed eigenvector, through segments 1, 2 and 3.
#include <gtest/gtest.h>

#include <cmath>

#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

using testing::e_format;

struct Table9 {
  std::vector<ComponentData> file, edited;
  deck::Segment3 syn = testing::table7();
};

Table9 run_segments_1_and_2() {
  Table9 t;
  t.file.push_back(compute_component_modes(testing::truck()).value());
  t.file.push_back(compute_component_modes(testing::body()).value());
  t.edited = edit_modes(t.file, testing::table9_edit()).value();
  return t;
}

// The report's roots, each conjugate pair put in our order (negative imaginary part first).
std::vector<cdouble> expected_roots() {
  auto roots =
      testing::pairs_to_complex(testing::tvs14_json()["table9"]["eigenvalues_in_printed_order"]);
  for (std::size_t k = 0; k + 1 < roots.size(); k += 2) {
    EXPECT_EQ(roots[k], std::conj(roots[k + 1])) << "not a pair at " << k;
    if (roots[k].imag() > 0) std::swap(roots[k], roots[k + 1]);
  }
  return roots;
}

const Root& table9_vector_root(const SynthesisResult& r) {
  for (const Root& root : r.roots) {
    if (e_format(root.lambda.real(), 7) == "-5.2579332E+01" &&
        e_format(root.lambda.imag(), 7) == "-6.8707127E+01") {
      return root;
    }
  }
  throw std::runtime_error("Table 9's eigenvector root not found");
}

TEST(Table9, SegmentOneGivesTheTruckTwelveModesAndTheBodyNone) {
  const Table9 t = run_segments_1_and_2();
  EXPECT_EQ(t.file[0].mode_count(), 12);
  EXPECT_EQ(t.file[0].dropped_infinite, 0);
  EXPECT_EQ(t.file[1].mode_count(), 0);
  EXPECT_EQ(t.edited[0].mode_count(), 6);
  EXPECT_EQ(t.edited[0].original_mode_numbers, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(Table9, EveryPrintedEigenvalueDigit) {
  const Table9 t = run_segments_1_and_2();
  const SynthesisResult r = synthesize(t.edited, t.syn).value();
  const std::vector<cdouble> expected = expected_roots();
  ASSERT_EQ(r.roots.size(), 16u);
  EXPECT_EQ(r.system_size, 16);
  EXPECT_EQ(r.independent_nonfree, 2);
  EXPECT_EQ(r.dropped_infinite, 0);
  EXPECT_TRUE(r.real_form);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(e_format(r.roots[k].lambda.real(), 6), e_format(expected[k].real(), 6))
        << "root " << k + 1;
    EXPECT_EQ(e_format(r.roots[k].lambda.imag(), 6), e_format(expected[k].imag(), 6))
        << "root " << k + 1;
    EXPECT_LT(r.roots[k].residual, 1e-12) << "root " << k + 1;
  }
}

TEST(Table9, ThePrintedEigenvector) {
  const Table9 t = run_segments_1_and_2();
  const SynthesisResult r = synthesize(t.edited, t.syn).value();
  const Root& root = table9_vector_root(r);
  const auto expected = testing::pairs_to_complex(testing::tvs14_json()["table9"]["eigenvector"]);
  ASSERT_EQ(root.eigenvector.size(), expected.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    worst = std::max(worst, std::abs(root.eigenvector[i] - expected[i]));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_EQ(root.dominant, 10);  // coordinate 11 of 18: the second truck's front wheelset lateral
  EXPECT_EQ(root.eigenvector[10], cdouble(1.0, 0.0));
  std::printf("Table 9 eigenvector: largest difference %.3g\n", worst);
}

TEST(Table9, TheDisplacementRebuildMissesTheReport) {
  const Table9 t = run_segments_1_and_2();
  SynthesisOptions options;
  options.rebuild = SynthesisOptions::Rebuild::displacement;
  const SynthesisResult r = synthesize(t.edited, t.syn, options).value();
  const Root& root = table9_vector_root(r);
  const auto expected = testing::pairs_to_complex(testing::tvs14_json()["table9"]["eigenvector"]);
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    worst = std::max(worst, std::abs(root.eigenvector[i] - expected[i]));
  }
  EXPECT_GT(worst, 1e-5);
  std::printf("displacement rebuild: largest difference %.3g\n", worst);
}

TEST(Table9, RealAndComplexFormsAgree) {
  const Table9 t = run_segments_1_and_2();
  SynthesisOptions real, complex;
  real.form = SynthesisOptions::Form::real_only;
  complex.form = SynthesisOptions::Form::complex_only;
  const SynthesisResult rr = synthesize(t.edited, t.syn, real).value();
  const SynthesisResult rc = synthesize(t.edited, t.syn, complex).value();
  EXPECT_TRUE(rr.real_form);
  EXPECT_FALSE(rc.real_form);
  EXPECT_FALSE(rr.a_real.empty());
  EXPECT_FALSE(rc.a_complex.empty());
  ASSERT_EQ(rr.roots.size(), rc.roots.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < rr.roots.size(); ++k) {
    worst = std::max(worst, testing::relative_difference(rr.roots[k].lambda, rc.roots[k].lambda));
    EXPECT_LT(testing::relative_difference(rr.roots[k].lambda, rc.roots[k].lambda), 1e-12) << k;
    EXPECT_EQ(e_format(rr.roots[k].lambda.real(), 6), e_format(rc.roots[k].lambda.real(), 6));
    EXPECT_EQ(e_format(rr.roots[k].lambda.imag(), 6), e_format(rc.roots[k].lambda.imag(), 6));
    ASSERT_EQ(rr.roots[k].eigenvector.size(), rc.roots[k].eigenvector.size());
    for (std::size_t i = 0; i < rr.roots[k].eigenvector.size(); ++i) {
      EXPECT_LT(std::abs(rr.roots[k].eigenvector[i] - rc.roots[k].eigenvector[i]), 1e-9);
    }
  }
  std::printf("real vs complex form: largest relative root difference %.3g\n", worst);
}

}  // namespace
}  // namespace dynalist::numeric
