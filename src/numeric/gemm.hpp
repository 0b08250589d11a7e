// C = A * B through BLAS (dgemm / zgemm): segment 3's eigenvector products (residuals,
// rebuild) are as large as the eigenproblem itself, and BLAS's tuned kernels keep them a small
// fraction of the QZ time. Small products elsewhere are Eigen's own (no BLAS call, no lock).
#pragma once

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

MatrixXd product(const MatrixXd& a, const MatrixXd& b);
MatrixXcd product(const MatrixXcd& a, const MatrixXcd& b);

// BLAS dgemm itself, for blocks of column-major storage (an Eigen block's data() and
// outerStride()): C = alpha op(A) op(B) + beta C, op = 'N' or 'T', C m x n.
void dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
           const double* b, int ldb, double beta, double* c, int ldc);

// Asks the BLAS (OpenBLAS, when it is the one linked) for one thread per caller: solves from
// several threads of our own (the sweep) only lose time to its thread pool.
void use_single_threaded_blas();
// The same unless the user chose OpenBLAS's threads (OPENBLAS_NUM_THREADS, or the
// GOTO_NUM_THREADS / OMP_NUM_THREADS it also reads): `dynalist run`'s default.
void use_single_threaded_blas_unless_chosen();

}  // namespace dynalist::numeric
