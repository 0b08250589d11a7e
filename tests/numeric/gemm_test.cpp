// product() and dgemm() (BLAS) against Eigen's products: shapes from empty to beyond BLAS's
// small-matrix paths, real and complex, an empty inner dimension, and dgemm on blocks of
// larger storage with transposes (the other entries of C untouched).
#include "numeric/gemm.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dynalist::numeric {
namespace {

template <class M>
M random_matrix(std::mt19937& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> g;
  if constexpr (std::is_same_v<typename M::Scalar, double>) {
    return M::NullaryExpr(r, c, [&] { return g(rng); });
  } else {
    return M::NullaryExpr(r, c, [&] { return cdouble(g(rng), g(rng)); });
  }
}

template <class M>
void expect_close(const M& got, const M& want, Eigen::Index k) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  if (want.size() == 0) return;
  const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-14 * scale * static_cast<double>(k + 1));
}

TEST(Gemm, ProductEveryShape) {
  std::mt19937 rng(5);
  for (int m : {0, 1, 3, 12, 28, 65, 130}) {
    for (int n : {0, 1, 4, 28, 97}) {
      for (int k : {0, 1, 5, 28, 70}) {
        const MatrixXd a = random_matrix<MatrixXd>(rng, m, k),
                       b = random_matrix<MatrixXd>(rng, k, n);
        expect_close(product(a, b), MatrixXd(a * b), k);
        const MatrixXcd ca = random_matrix<MatrixXcd>(rng, m, k),
                        cb = random_matrix<MatrixXcd>(rng, k, n);
        expect_close(product(ca, cb), MatrixXcd(ca * cb), k);
      }
    }
  }
  EXPECT_THROW(product(MatrixXd(2, 3), MatrixXd(2, 3)), std::invalid_argument);
}

TEST(Gemm, DgemmOnBlocksOfLargerStorage) {
  std::mt19937 rng(7);
  for (const char op_a : {'N', 'T'}) {
    for (const char op_b : {'N', 'T'}) {
      const int m = 5, n = 6, k = 7;
      const int ar = op_a == 'N' ? m : k, ac = op_a == 'N' ? k : m;
      const int br = op_b == 'N' ? k : n, bc = op_b == 'N' ? n : k;
      const MatrixXd sa = random_matrix<MatrixXd>(rng, ar + 3, ac),
                     sb = random_matrix<MatrixXd>(rng, br + 2, bc);
      MatrixXd sc = random_matrix<MatrixXd>(rng, m + 4, n);
      const MatrixXd sc0 = sc;
      const MatrixXd a = sa.middleRows(1, ar), b = sb.middleRows(2, br);
      const MatrixXd opa = op_a == 'N' ? a : MatrixXd(a.transpose());
      const MatrixXd opb = op_b == 'N' ? b : MatrixXd(b.transpose());
      dgemm(op_a, op_b, m, n, k, -0.5, sa.data() + 1, ar + 3, sb.data() + 2, br + 2, 2.0,
            sc.data() + 1, m + 4);
      expect_close(MatrixXd(sc.middleRows(1, m)),
                   MatrixXd(-0.5 * opa * opb + 2.0 * sc0.middleRows(1, m)), k);
      EXPECT_EQ(sc.row(0), sc0.row(0)) << op_a << op_b;
      EXPECT_EQ(sc.bottomRows(3), sc0.bottomRows(3)) << op_a << op_b;
    }
  }
}

}  // namespace
}  // namespace dynalist::numeric
