// Segment 3: the forms, normalisation invariance, zero roots, and every input error with
// the card and column it names.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

using testing::e_format;

std::vector<ComponentData> tvs_file() {
  return {compute_component_modes(testing::truck()).value(),
          compute_component_modes(testing::body()).value()};
}

std::vector<ComponentData> table9_edited() {
  return edit_modes(tvs_file(), testing::table9_edit()).value();
}

diag::SourceRef at(int card, int column) {
  return {"syn.deck", card, column, ""};
}

// NCOMP, NROWG on card 20; PRENAM(k) card 21 column 10k; G(r, j) card 30 + j column 10r;
// IARANG(j) card 50 column 4j.
deck::Origins syn_origins() {
  deck::Origins o;
  o.set("NCOMP", 1, 1, at(20, 7));
  o.set("NROWG", 1, 1, at(20, 17));
  for (int k = 1; k <= 3; ++k) o.set("PRENAM", k, 1, at(21, 10 * k));
  for (int j = 1; j <= 18; ++j) {
    for (int r = 1; r <= 4; ++r) o.set("G", r, j, at(30 + j, 10 * r));
    o.set("IARANG", j, 1, at(50, 4 * j));
  }
  return o;
}

std::vector<std::string> printed(const SynthesisResult& r) {
  std::vector<std::string> out;
  for (const auto& root : r.roots) {
    out.push_back(e_format(root.lambda.real(), 6) + e_format(root.lambda.imag(), 6));
  }
  return out;
}

TEST(Segment3, FillsTheResult) {
  const SynthesisResult r = synthesize(table9_edited(), testing::table7()).value();
  EXPECT_EQ(r.instance_names, (std::vector<double>{1.0, 2.0, 1.0}));
  EXPECT_EQ(r.instance_nj, (std::vector<int>{8, 2, 8}));
  EXPECT_EQ(r.a_real.rows, 16);
  EXPECT_EQ(r.b_real.cols, 16);
  EXPECT_TRUE(r.a_complex.empty());
  EXPECT_GE(r.g_dependent_condition, 1.0);
  EXPECT_LT(r.g_dependent_condition, 1e4);
  for (const auto& root : r.roots) {
    ASSERT_EQ(root.eigenvector.size(), 18u);
    EXPECT_EQ(root.eigenvector[static_cast<std::size_t>(root.dominant)], cdouble(1.0, 0.0));
    for (const auto& x : root.eigenvector) EXPECT_LE(std::abs(x), 1.0 + 1e-15);
  }
}

TEST(Segment3, ModeNormalisationDoesNotMatter) {
  // Scale every kept truck mode by a random complex factor (the conjugate for its
  // partner, so that the real form still applies; then arbitrary factors, complex form).
  const auto edited = table9_edited();
  const SynthesisResult reference = synthesize(edited, testing::table7()).value();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (bool keep_pairs : {true, false}) {
    auto scaled = edited;
    ComplexMatrix& v = scaled[0].eigenvectors;
    for (int j = 0; j < v.cols; j += 2) {
      const cdouble f(u(rng), u(rng));
      const cdouble g = keep_pairs ? std::conj(f) : cdouble(u(rng), u(rng));
      for (int i = 0; i < v.rows; ++i) v(i, j) *= f, v(i, j + 1) *= g;
    }
    const SynthesisResult r = synthesize(scaled, testing::table7()).value();
    EXPECT_EQ(r.real_form, keep_pairs);
    EXPECT_EQ(printed(r), printed(reference));
    for (std::size_t k = 0; k < r.roots.size(); ++k) {
      for (std::size_t i = 0; i < 18; ++i) {
        EXPECT_LT(std::abs(r.roots[k].eigenvector[i] - reference.roots[k].eigenvector[i]), 1e-9);
      }
    }
  }
}

TEST(Segment3, ASplitPairStaysComplex) {
  const auto edited = edit_modes(tvs_file(), deck::Segment2{{5, 0}, {{1, 2, 3, 4, 5}, {}}}).value();
  EXPECT_FALSE(pairs_whole(edited[0]));
  const SynthesisResult r = synthesize(edited, testing::table7()).value();
  EXPECT_FALSE(r.real_form);
  EXPECT_EQ(r.system_size, 2 * 2 + 5 + 5);
  EXPECT_EQ(r.roots.size(), 14u);
  EXPECT_FALSE(r.a_complex.empty());
  for (const auto& root : r.roots) EXPECT_LT(root.residual, 1e-12);
  SynthesisOptions real;
  real.form = SynthesisOptions::Form::real_only;
  EXPECT_THROW(synthesize(edited, testing::table7(), real).value(), std::invalid_argument);
}

TEST(Segment3, AFreeRigidBodyHasZeroRootsWithFiniteNormalisedVectors) {
  const std::vector<ComponentData> file = {tvs_file()[1]};
  deck::Segment3 s;
  s.ncomp = 1;
  s.prenam = {2.0};
  s.nrowg = 0;
  s.g = deck::Matrix(0, 2);
  s.iarang = {1, 2};
  const SynthesisResult r = synthesize(file, s).value();
  EXPECT_EQ(r.system_size, 4);
  ASSERT_EQ(r.roots.size(), 4u);
  for (const auto& root : r.roots) {
    EXPECT_LT(std::abs(root.lambda), 1e-8);
    for (const auto& x : root.eigenvector) EXPECT_TRUE(std::isfinite(std::abs(x)));
    EXPECT_EQ(root.eigenvector[static_cast<std::size_t>(root.dominant)], cdouble(1.0, 0.0));
  }
}

TEST(Segment3, PrenamNamesAreComparedToTwoDecimals) {
  deck::Segment3 s = testing::table7();
  s.prenam = {1.004, 1.996, 0.999};
  EXPECT_EQ(synthesize(table9_edited(), s).value().roots.size(), 16u);
}

// Runs a faulty step, expects InputError and returns the (only) error.
diag::Diagnostic the_error(const deck::Segment3& s) {
  diag::Sink sink;
  EXPECT_THROW(deck::report_faults(synthesize(table9_edited(), s).faults(), syn_origins(), sink),
               diag::InputError);
  EXPECT_EQ(sink.error_count(), 1u);
  return sink.all().empty() ? diag::Diagnostic{} : sink.all()[0];
}

TEST(Segment3Errors, UnknownPrenam) {
  deck::Segment3 s = testing::table7();
  s.prenam[2] = 9.0;
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 21);
  EXPECT_EQ(e.where.column, 30);
  EXPECT_NE(e.message.find("9.00"), std::string::npos);
  EXPECT_NE(e.message.find("1.00, 2.00"), std::string::npos);
}

TEST(Segment3Errors, NcompDisagreesWithPrenam) {
  deck::Segment3 s = testing::table7();
  s.ncomp = 2;
  EXPECT_EQ(the_error(s).where.card, 20);
}

TEST(Segment3Errors, GColumnsMustCoverTheInstances) {
  deck::Segment3 s = testing::table7();
  s.g = deck::Matrix(4, 16);
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 31);  // G's first assignment
  EXPECT_NE(e.message.find("18"), std::string::npos);
}

TEST(Segment3Errors, IarangOutOfRange) {
  deck::Segment3 s = testing::table7();
  s.iarang[4] = 19;
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 50);
  EXPECT_EQ(e.where.column, 20);
}

TEST(Segment3Errors, IarangRepeated) {
  deck::Segment3 s = testing::table7();
  s.iarang[5] = s.iarang[4];
  const auto e = the_error(s);
  EXPECT_EQ(e.where.column, 24);
  EXPECT_NE(e.message.find("permutation"), std::string::npos);
}

// The fault as numeric returns it, before any card is named: its variable and subscripts, and
// no value to read.
TEST(Segment3Errors, AFaultIsAValueNamingVariableAndSubscripts) {
  deck::Segment3 s = testing::table7();
  s.g(2, 12) = 0.5;
  const Outcome<SynthesisResult> r = synthesize(table9_edited(), s);
  EXPECT_EQ(r.info(), Status::input_error);
  ASSERT_EQ(r.faults().size(), 1u);
  EXPECT_EQ(r.faults()[0].variable, "G");
  EXPECT_EQ(r.faults()[0].i, 3);
  EXPECT_EQ(r.faults()[0].j, 13);
  EXPECT_EQ(r.faults()[0].message.rfind("G(3,13) involves free coordinate ", 0), 0u);
  EXPECT_THROW((void)r.value(), std::logic_error);
  EXPECT_EQ(synthesize(table9_edited(), testing::table7()).info(), Status::ok);
}

TEST(Segment3Errors, GMustNotTouchAFreeCoordinate) {
  deck::Segment3 s = testing::table7();
  s.g(2, 12) = 0.5;  // G(3,13): the second truck's spatial 3, its free coordinate 1
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 43);
  EXPECT_EQ(e.where.column, 30);
  EXPECT_NE(e.message.find("free coordinate"), std::string::npos);
}

TEST(Segment3Errors, SingularDependentBlockGivesItsRank) {
  deck::Segment3 s = testing::table7();
  for (int j = 0; j < 18; ++j) s.g(3, j) = s.g(1, j);  // rows 2 and 4 alike
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 50);
  EXPECT_NE(e.message.find("singular: rank 3 of 4"), std::string::npos) << e.message;
}

TEST(Segment3Errors, NrowgBeyondTheNonFreeCoordinates) {
  deck::Segment3 s = testing::table7();
  s.nrowg = 7;
  s.g = deck::Matrix(7, 18);
  const auto e = the_error(s);
  EXPECT_EQ(e.where.card, 20);
  EXPECT_EQ(e.where.column, 17);
}

}  // namespace
}  // namespace dynalist::numeric
