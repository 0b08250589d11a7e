// normalised(): the dominant component is the first of largest modulus, as a hypot of every
// component would choose, also on near ties, tiny and huge vectors and NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "numeric/assembly.hpp"

namespace dynalist::numeric {
namespace {

int first_largest_modulus(const VectorXcd& u) {
  int at = 0;
  double best = -1.0;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (std::abs(u(i)) > best) best = std::abs(u(i)), at = static_cast<int>(i);
  }
  return at;
}

void expect_as_hypot_chooses(const VectorXcd& u) {
  int dominant = -1;
  const std::vector<cdouble> out = normalised(u, dominant);
  const int want = first_largest_modulus(u);
  ASSERT_EQ(dominant, want) << u.transpose();
  if (std::abs(u(want)) > 0.0) {
    EXPECT_EQ(out[static_cast<std::size_t>(want)], cdouble(1.0, 0.0));
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      if (i != want) {
        EXPECT_EQ(out[static_cast<std::size_t>(i)], u(i) / u(want));
      }
    }
  }
}

TEST(Normalised, NearTiesChooseAsHypotDoes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> phase(-3.14159, 3.14159);
  std::uniform_int_distribution<int> ulps(-3, 3), pick(0, 3);
  for (double scale : {1.0, 1e-150, 1e-200, 1e150, 1e200, 3e-308}) {
    for (int trial = 0; trial < 2000; ++trial) {
      VectorXcd u(9);
      for (Eigen::Index i = 0; i < u.size(); ++i) {
        // Moduli a few ulps around 1 (ties) or well below, at random angles or on the axes.
        double m = pick(rng) == 0 ? 0.5 : 1.0;
        m = std::nextafter(m, ulps(rng) > 0 ? 2.0 : 0.0);
        for (int k = std::abs(ulps(rng)); k > 0; --k) m = std::nextafter(m, 2.0);
        const double a = pick(rng) == 1 ? 0.0 : phase(rng);
        u(i) = std::polar(m * scale, a);
      }
      expect_as_hypot_chooses(u);
    }
  }
}

TEST(Normalised, ZeroAndNaN) {
  VectorXcd zero = VectorXcd::Zero(4);
  expect_as_hypot_chooses(zero);
  VectorXcd nan(3);
  const double q = std::numeric_limits<double>::quiet_NaN();
  nan << cdouble(q, 0.0), cdouble(0.5, 0.0), cdouble(-2.0, 1.0);
  int dominant = -1;
  normalised(nan, dominant);
  EXPECT_EQ(dominant, first_largest_modulus(nan));
}

}  // namespace
}  // namespace dynalist::numeric
