// small_solve: A X = B by partial pivoting, against the residual and against Eigen's LU,
// on random, badly scaled and permuted matrices; singular ones refused.
#include "numeric/small_solve.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

namespace dynalist::numeric {
namespace {

TEST(SmallSolve, SolvesRandomSystemsToRounding) {
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  for (int n = 1; n <= 16; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      MatrixXd a = MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
      if (trial % 2 == 1) {  // rows of very different scales: pivoting must choose well
        for (int r = 0; r < n; ++r) a.row(r) *= std::pow(10.0, exponent(rng));
      }
      const MatrixXd b = MatrixXd::NullaryExpr(n, n + 1, [&] { return g(rng); });
      MatrixXd x = b;
      ASSERT_TRUE(small_solve(a, x)) << n;
      const MatrixXd want = a.partialPivLu().solve(b);
      const double cond = a.norm() * a.inverse().norm();
      EXPECT_LE((x - want).norm(), 1e-13 * cond * want.norm()) << "n=" << n << " trial " << trial;
      EXPECT_LE((a * x - b).norm(), 1e-13 * a.norm() * x.norm()) << "n=" << n;
    }
  }
}

TEST(SmallSolve, NeedsPivotingAndRefusesSingularOrBadShapes) {
  MatrixXd a(2, 2), b(2, 1);
  a << 0.0, 1.0, 1.0, 0.0;  // no LU without a row exchange
  b << 2.0, 3.0;
  ASSERT_TRUE(small_solve(a, b));
  EXPECT_EQ(b(0), 3.0);
  EXPECT_EQ(b(1), 2.0);
  MatrixXd s(3, 3), c = MatrixXd::Ones(3, 1);
  s << 1, 2, 3, 2, 4, 6, 1, 0, 1;  // rank 2
  EXPECT_FALSE(small_solve(s, c));
  MatrixXd nan = MatrixXd::Identity(2, 2);
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  MatrixXd d = MatrixXd::Ones(2, 1);
  EXPECT_FALSE(small_solve(nan, d));
  MatrixXd wrong = MatrixXd::Ones(3, 1);
  EXPECT_THROW(small_solve(MatrixXd::Identity(2, 2), wrong), std::invalid_argument);
}

}  // namespace
}  // namespace dynalist::numeric
