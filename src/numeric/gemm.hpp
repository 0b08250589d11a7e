// Device: C = A * B through BLAS (dgemm / zgemm of OpenBLAS). The eigenvector products
// of segment 3 (residuals, rebuild) are as large as the eigenproblem itself; BLAS's tuned
// kernels keep them a small fraction of the QZ time, where Eigen's portable ones would not.
#pragma once

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

MatrixXd product(const MatrixXd& a, const MatrixXd& b);
MatrixXcd product(const MatrixXcd& a, const MatrixXcd& b);

// Asks the BLAS (OpenBLAS, when it is the one linked) for one thread per caller: many small
// products from several threads of our own (the sweep) only lose time to its thread pool.
void use_single_threaded_blas();
// The same unless the user chose OpenBLAS's threads (OPENBLAS_NUM_THREADS, or the
// GOTO_NUM_THREADS / OMP_NUM_THREADS it also reads): `dynalist run`'s default.
void use_single_threaded_blas_unless_chosen();

// c = alpha * a * b + beta * c into c's own storage (c resized only when its shape differs):
// for loops that multiply matrices of one size many times (the sweep's continuation).
void multiply_into(const MatrixXd& a, const MatrixXd& b, MatrixXd& c, double alpha = 1.0,
                   double beta = 0.0);
// BLAS dgemm itself, for blocks of column-major storage (an Eigen block's data() and
// outerStride()): C = alpha op(A) op(B) + beta C, op = 'N' or 'T', C m x n.
void dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
           const double* b, int ldb, double beta, double* c, int ldc);
// dgemm() by multiply_into's own kernel when every dimension is at most 64 (BLAS beyond):
// the sweep's changes of coordinates, from several threads at once (see gemm.cpp). It sums
// in another order than BLAS: never for a printed digit.
void small_dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
                 const double* b, int ldb, double beta, double* c, int ldc);
// The same with a transposed: c = alpha * a^T * b + beta * c (the kernel up to 64, as
// multiply_into).
void multiply_transposed_into(const MatrixXd& a, const MatrixXd& b, MatrixXd& c, double alpha = 1.0,
                              double beta = 0.0);

// The kernels behind small_dgemm: AVX2 + FMA, or AVX-512 where the CPU has it (the best one is
// chosen once, at the first product). Both sum every element in the same order, so they give
// the same bits; small_dgemm_by runs a named one (false, C untouched, when this CPU lacks it
// or a dimension is over 64), for the tests that hold them to that.
enum class SmallKernel { none, avx2, avx512 };
bool small_kernel_available(SmallKernel kernel);
SmallKernel best_small_kernel();
bool small_dgemm_by(SmallKernel kernel, char op_a, char op_b, int m, int n, int k, double alpha,
                    const double* a, int lda, const double* b, int ldb, double beta, double* c,
                    int ldc);

}  // namespace dynalist::numeric
