// The dggev / zggev solver classes and the two root orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstring>
#include <random>
#include <stdexcept>

#include "numeric/generalized_eigen.hpp"
#include "numeric/root_order.hpp"

namespace dynalist::numeric {
namespace {

TEST(RealSolver, DiagonalPencil) {
  RealGeneralizedEigenSolver s;
  MatrixXd a = VectorXd::LinSpaced(3, 1.0, 3.0).asDiagonal();
  ASSERT_EQ(s.compute(a, MatrixXd::Identity(3, 3)), EigenStatus::ok);
  std::vector<double> re;
  for (int j = 0; j < 3; ++j) re.push_back(s.eigenvalues()(j).real());
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], 1.0, 1e-15);
  EXPECT_NEAR(re[2], 3.0, 1e-15);
  EXPECT_EQ(s.infinite_count(), 0);
}

TEST(RealSolver, ComplexPairIsUnpackedIntoExactConjugates) {
  RealGeneralizedEigenSolver s;
  MatrixXd a(2, 2);
  a << 1.0, 2.0, -3.0, 1.0;
  ASSERT_EQ(s.compute(a, MatrixXd::Identity(2, 2)), EigenStatus::ok);
  ASSERT_TRUE(s.pair_start(0));
  EXPECT_EQ(s.eigenvalues()(1), std::conj(s.eigenvalues()(0)));
  EXPECT_NEAR(std::abs(s.eigenvalues()(0).imag()), std::sqrt(6.0), 1e-14);
  const MatrixXcd v = s.eigenvectors();
  EXPECT_EQ(v.col(1), v.col(0).conjugate());
  for (int j = 0; j < 2; ++j) {
    const VectorXcd r = a.cast<cdouble>() * v.col(j) - s.eigenvalues()(j) * v.col(j);
    EXPECT_LT(r.norm(), 1e-14);
  }
}

TEST(RealSolver, SingularBGivesAnInfiniteEigenvalue) {
  RealGeneralizedEigenSolver s;
  MatrixXd b = MatrixXd::Identity(3, 3);
  b(2, 2) = 0.0;
  MatrixXd a = MatrixXd::Identity(3, 3);
  a(0, 1) = 0.5;
  ASSERT_EQ(s.compute(a, b, false), EigenStatus::ok);
  EXPECT_EQ(s.infinite_count(), 1);
  EXPECT_TRUE(s.infinite()[2] || s.infinite()[1] || s.infinite()[0]);
  EXPECT_THROW((void)s.eigenvectors(), std::logic_error);  // not requested
}

TEST(RealSolver, Misuse) {
  RealGeneralizedEigenSolver s;
  EXPECT_THROW((void)s.eigenvalues(), std::logic_error);
  EXPECT_THROW(s.compute(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 3)), std::invalid_argument);
  EXPECT_THROW(s.compute(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 3)), std::invalid_argument);
}

TEST(ComplexSolver, RandomPencilResiduals) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  const int n = 9;
  MatrixXcd a(n, n), b(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = {n01(rng), n01(rng)}, b(i, j) = {n01(rng), n01(rng)};
  ComplexGeneralizedEigenSolver s;
  for (int repeat = 0; repeat < 2; ++repeat) {  // the second solve reuses the workspace
    ASSERT_EQ(s.compute(a, b), EigenStatus::ok);
    EXPECT_EQ(s.infinite_count(), 0);
    for (int j = 0; j < n; ++j) {
      const auto v = s.eigenvectors().col(j);
      const VectorXcd r = a * v - s.eigenvalues()(j) * (b * v);
      EXPECT_LT(r.norm() / (a.norm() + std::abs(s.eigenvalues()(j)) * b.norm()), 1e-13);
    }
  }
  EXPECT_THROW(s.compute(MatrixXcd::Zero(2, 3), MatrixXcd::Zero(2, 3)), std::invalid_argument);
}

TEST(RootOrder, ModeOrderAscendingNegativeImaginaryFirst) {
  const std::vector<cdouble> roots = {{-1, 5}, {-1, -5}, {-0.5, 0}, {-3, 4}, {-3, -4}, {2, 0}};
  // moduli: 5.099, 5.099, 0.5, 5, 5, 2
  const std::vector<int> order = mode_order(roots);
  EXPECT_EQ(order, (std::vector<int>{2, 5, 4, 3, 1, 0}));
}

TEST(RootOrder, ModeOrderTreatsNearlyEqualModuliAsEqual) {
  const std::vector<cdouble> roots = {{-1, 5 * (1 + 1e-13)}, {-1, -5}};
  EXPECT_EQ(mode_order(roots), (std::vector<int>{1, 0}));
}

TEST(RootOrder, PrintOrderDescendingByTenDigitModulus) {
  // The last two differ in |z| beyond the 10th digit: equal, so negative imaginary first.
  const std::vector<cdouble> roots = {{-1, 2}, {-30, 40}, {-3, -4}, {-3, 4.0000000000001}};
  EXPECT_EQ(print_order(roots), (std::vector<int>{1, 2, 3, 0}));
  EXPECT_EQ(modulus_key({3, 4}), 5.0);
  std::vector<cdouble> sorted = roots;
  sort_print_order(sorted);
  EXPECT_EQ(sorted[0], cdouble(-30, 40));
  EXPECT_EQ(sorted[1], cdouble(-3, -4));
}

// modulus_key without formatting against the formatted key: random moduli over the whole
// exponent range, every power of ten and its neighbours, and ten-digit decimals at and a few
// ulps around their rounding halves (where the fast key must defer to the formatted one).
TEST(RootOrder, ModulusKeyEqualsTheFormattedKey) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-20.0, 35.0), angle(-3.14159, 3.14159);
  std::uniform_int_distribution<long long> digits(1000000000LL, 9999999999LL);
  std::uniform_int_distribution<int> ulps(-4, 4);
  auto check = [](double m, double phase) {
    const cdouble z = std::polar(m, phase);
    const double fast = modulus_key(z), formatted = formatted_modulus_key(z);
    ASSERT_EQ(std::memcmp(&fast, &formatted, sizeof fast), 0)
        << std::hexfloat << m << " fast " << fast << " formatted " << formatted;
  };
  for (int i = 0; i < 200000; ++i) check(std::pow(10.0, exponent(rng)), angle(rng));
  for (int p = -16; p <= 33; ++p) {
    const double t = std::pow(10.0, p);
    for (double m = t, d = 0; d < 5; ++d) {
      check(m, 0.0);
      m = std::nextafter(m, 0.0);
    }
    for (double m = t, d = 0; d < 5; ++d) {
      check(m, 1.0);
      m = std::nextafter(m, INFINITY);
    }
  }
  for (int i = 0; i < 100000; ++i) {
    // K.5 x 10^p: a decimal half at the eleventh digit, then a few ulps either side.
    const int p = static_cast<int>(exponent(rng) * 0.5);
    double m = (static_cast<double>(digits(rng)) + 0.5) * std::pow(10.0, p - 9);
    for (int u = ulps(rng); u != 0; u += u > 0 ? -1 : 1)
      m = std::nextafter(m, u > 0 ? INFINITY : 0.0);
    check(m, 0.0);
  }
}

// print_order formats keys only for runs of close moduli: it must give the order of a plain
// sort by key, ties included, also where moduli straddle a rounding boundary of the tenth digit.
TEST(RootOrder, PrintOrderEqualsTheSortByKeyOnNearTies) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> phase(-3.14159, 3.14159);
  std::uniform_int_distribution<int> pick(0, 5);
  const double bases[] = {1.2345678905, 9.9999999995, 1.0, 4.4444444444, 7.0e-3, 3.0e5};
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<cdouble> roots;
    for (int k = 0; k < 24; ++k) {
      const double m = bases[pick(rng)] * (1.0 + 1e-10 * (pick(rng) - 2.5));
      roots.push_back(k % 7 == 0 ? cdouble(-m, 0.0) : std::polar(m, phase(rng)));
      if (k % 5 == 0) roots.push_back(std::conj(roots.back()));
    }
    std::vector<int> expected(roots.size());
    for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<int>(i);
    std::sort(expected.begin(), expected.end(), [&](int a, int b) {
      const cdouble x = roots[static_cast<std::size_t>(a)], y = roots[static_cast<std::size_t>(b)];
      const double kx = modulus_key(x), ky = modulus_key(y);
      if (kx != ky) return kx > ky;
      if ((x.imag() < 0.0) != (y.imag() < 0.0)) return x.imag() < 0.0;
      if (x.real() != y.real()) return x.real() < y.real();
      return x.imag() < y.imag();
    });
    // Compared as values: identical roots (the generator makes some) have no order.
    const std::vector<int> got = print_order(roots);
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(roots[static_cast<std::size_t>(got[i])],
                roots[static_cast<std::size_t>(expected[i])])
          << "trial " << trial << " position " << i;
    }
  }
}

}  // namespace
}  // namespace dynalist::numeric
