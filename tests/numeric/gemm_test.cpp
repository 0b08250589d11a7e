// multiply_into (its own small kernel up to 64, BLAS beyond) and multiply_transposed_into
// against Eigen's products: every shape from 1 to 37 and a few beyond the kernel's limit,
// alpha and beta cases, and beta = 0 not reading C (as BLAS does not); small_dgemm's
// transposes and leading dimensions; the AVX2 and AVX-512 kernels bit for bit alike.
#include "numeric/gemm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace dynalist::numeric {
namespace {

MatrixXd random_matrix(std::mt19937& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> g;
  return MatrixXd::NullaryExpr(r, c, [&] { return g(rng); });
}

void expect_close(const MatrixXd& got, const MatrixXd& want, const char* what, int m, int n,
                  int k) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-14 * scale * k)
      << what << " m=" << m << " n=" << n << " k=" << k;
}

TEST(Gemm, MultiplyIntoEveryShape) {
  std::mt19937 rng(5);
  std::vector<int> sizes;
  for (int s = 1; s <= 37; ++s) sizes.push_back(s);
  for (int s : {63, 64, 65, 100}) sizes.push_back(s);
  for (int m : sizes) {
    for (int n : {1, 3, 4, 12, 28, 33, 64, 65}) {
      for (int k : {1, 2, 5, 12, 16, 28, 64, 70}) {
        const MatrixXd a = random_matrix(rng, m, k), b = random_matrix(rng, k, n);
        MatrixXd c = random_matrix(rng, m, n);
        const MatrixXd c0 = c;
        multiply_into(a, b, c);
        expect_close(c, a * b, "C = AB", m, n, k);
        c = c0;
        multiply_into(a, b, c, -0.5, 2.0);
        expect_close(c, -0.5 * a * b + 2.0 * c0, "C = -AB/2 + 2C", m, n, k);
      }
    }
  }
}

TEST(Gemm, BetaZeroDoesNotReadC) {
  std::mt19937 rng(6);
  for (int m : {3, 8, 28, 70}) {
    const MatrixXd a = random_matrix(rng, m, m), b = random_matrix(rng, m, m);
    MatrixXd c = MatrixXd::Constant(m, m, std::numeric_limits<double>::quiet_NaN());
    multiply_into(a, b, c);
    EXPECT_TRUE(c.allFinite()) << m;
    expect_close(c, a * b, "C = AB over NaN", m, m, m);
  }
}

TEST(Gemm, TransposedAndStrided) {
  std::mt19937 rng(7);
  for (int m : {1, 5, 12, 28}) {
    for (int k : {1, 7, 16}) {
      const MatrixXd a = random_matrix(rng, k, m), b = random_matrix(rng, k, 9);
      MatrixXd c;
      multiply_transposed_into(a, b, c);
      expect_close(c, a.transpose() * b, "C = A^T B", m, 9, k);
    }
  }
  // dgemm on blocks: rows 3..7 of a 10 x 6 matrix times a 5 x 5.
  const MatrixXd x = random_matrix(rng, 10, 6), s = random_matrix(rng, 5, 5);
  MatrixXd out(5, 6);
  dgemm('N', 'N', 5, 6, 5, 1.0, s.data(), 5, x.data() + 3, 10, 0.0, out.data(), 5);
  expect_close(out, s * x.middleRows(3, 5), "S X(3:8, :)", 5, 6, 5);
}

// small_dgemm against Eigen on blocks inside larger storage, for each op pair: C is a block
// of a bigger matrix whose other entries must stay as they were, A and B blocks with their
// own leading dimensions; then k = 0 (C = beta C) and sizes past the kernel's limit (BLAS).
TEST(Gemm, SmallDgemmEveryOpOnBlocks) {
  std::mt19937 rng(8);
  for (const char op_a : {'N', 'T'}) {
    for (const char op_b : {'N', 'T'}) {
      for (int m : {1, 4, 5, 12, 17, 28, 64, 70}) {
        for (int n : {1, 3, 13, 28}) {
          for (int k : {1, 6, 28, 66}) {
            // op(A) is m x k: A itself k x m when transposed, stored in a block with 3 more rows.
            const int ar = op_a == 'N' ? m : k, ac = op_a == 'N' ? k : m;
            const int br = op_b == 'N' ? k : n, bc = op_b == 'N' ? n : k;
            const MatrixXd sa = random_matrix(rng, ar + 3, ac), sb = random_matrix(rng, br + 2, bc);
            MatrixXd sc = random_matrix(rng, m + 4, n);
            const MatrixXd sc0 = sc;
            const MatrixXd a = sa.middleRows(1, ar), b = sb.middleRows(2, br);
            const MatrixXd opa = op_a == 'N' ? a : MatrixXd(a.transpose());
            const MatrixXd opb = op_b == 'N' ? b : MatrixXd(b.transpose());
            small_dgemm(op_a, op_b, m, n, k, -0.5, sa.data() + 1, ar + 3, sb.data() + 2, br + 2,
                        2.0, sc.data() + 1, m + 4);
            const MatrixXd want = -0.5 * opa * opb + 2.0 * sc0.middleRows(1, m);
            expect_close(sc.middleRows(1, m), want, "C = -op(A) op(B) / 2 + 2 C", m, n, k);
            EXPECT_EQ(sc.row(0), sc0.row(0)) << op_a << op_b << " m=" << m;
            EXPECT_EQ(sc.bottomRows(3), sc0.bottomRows(3)) << op_a << op_b << " m=" << m;
          }
        }
      }
    }
  }
  MatrixXd c = MatrixXd::Constant(4, 4, 3.0);
  small_dgemm('N', 'N', 4, 4, 0, 1.0, nullptr, 4, nullptr, 1, 0.5, c.data(), 4);
  EXPECT_EQ(c, MatrixXd::Constant(4, 4, 1.5));
  small_dgemm('N', 'N', 4, 4, 0, 1.0, nullptr, 4, nullptr, 1, 0.0, c.data(), 4);
  EXPECT_EQ(c, MatrixXd::Zero(4, 4));
}

// The two kernels sum every element in one order, so the CPU a sweep runs on changes no bit:
// every shape up to the limit in rows (each register tail and panel boundary), the column
// remainders of both kernels, blocks in larger storage (the rows around C untouched), beta 0
// over NaN and beta != 0. Needs a CPU with AVX-512 (this team's machine has it).
TEST(Gemm, Avx512KernelGivesTheAvx2KernelsBits) {
  if (!small_kernel_available(SmallKernel::avx512) || !small_kernel_available(SmallKernel::avx2)) {
    GTEST_SKIP() << "this CPU lacks AVX-512 or AVX2";
  }
  std::mt19937 rng(9);
  auto same_bits = [](const MatrixXd& x, const MatrixXd& y) {
    return x.size() == y.size() &&
           std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
               0;
  };
  for (int m = 1; m <= 64; ++m) {
    for (int n : {1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 28, 64}) {
      for (int k : {0, 1, 3, 12, 28, 64}) {
        for (const double beta : {0.0, 0.75}) {
          const MatrixXd a = random_matrix(rng, m + 3, k), b = random_matrix(rng, k + 1, n);
          MatrixXd c0 = random_matrix(rng, m + 2, n);
          if (beta == 0.0)
            c0.middleRows(1, m).setConstant(std::numeric_limits<double>::quiet_NaN());
          MatrixXd c2 = c0, c5 = c0;
          ASSERT_TRUE(small_dgemm_by(SmallKernel::avx2, 'N', 'N', m, n, k, -1.25, a.data() + 2,
                                     m + 3, b.data() + 1, k + 1, beta, c2.data() + 1, m + 2));
          ASSERT_TRUE(small_dgemm_by(SmallKernel::avx512, 'N', 'N', m, n, k, -1.25, a.data() + 2,
                                     m + 3, b.data() + 1, k + 1, beta, c5.data() + 1, m + 2));
          EXPECT_TRUE(same_bits(c2, c5))
              << "m=" << m << " n=" << n << " k=" << k << " beta=" << beta;
          EXPECT_TRUE(c5.middleRows(1, m).allFinite()) << "m=" << m << " n=" << n << " k=" << k;
          EXPECT_TRUE(same_bits(MatrixXd(c5.row(0)), MatrixXd(c0.row(0))));
          EXPECT_TRUE(same_bits(MatrixXd(c5.bottomRows(1)), MatrixXd(c0.bottomRows(1))));
        }
      }
    }
  }
  EXPECT_FALSE(small_dgemm_by(SmallKernel::avx512, 'N', 'N', 65, 1, 1, 1.0, nullptr, 65, nullptr, 1,
                              0.0, nullptr, 65));
}

}  // namespace
}  // namespace dynalist::numeric
