// BLAS products and OpenBLAS's thread count: see gemm.hpp.
#include "numeric/gemm.hpp"

#include <complex>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>

extern "C" {
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
void zgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t, std::size_t);
// OpenBLAS only; weak, so that another BLAS links too.
void openblas_set_num_threads(int) __attribute__((weak));
}

namespace dynalist::numeric {

namespace {

template <class M>
void check(const M& a, const M& b) {
  if (a.cols() != b.rows()) throw std::invalid_argument("product: inner dimensions differ");
}

}  // namespace

MatrixXd product(const MatrixXd& a, const MatrixXd& b) {
  check(a, b);
  MatrixXd c(a.rows(), b.cols());
  if (c.size() == 0) return c;
  if (a.cols() == 0) return MatrixXd::Zero(a.rows(), b.cols());
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(b.cols()),
            k = static_cast<int>(a.cols());
  const double one = 1.0, zero = 0.0;
  dgemm_("N", "N", &m, &n, &k, &one, a.data(), &m, b.data(), &k, &zero, c.data(), &m, 1, 1);
  return c;
}

MatrixXcd product(const MatrixXcd& a, const MatrixXcd& b) {
  check(a, b);
  MatrixXcd c(a.rows(), b.cols());
  if (c.size() == 0) return c;
  if (a.cols() == 0) return MatrixXcd::Zero(a.rows(), b.cols());
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(b.cols()),
            k = static_cast<int>(a.cols());
  const std::complex<double> one = 1.0, zero = 0.0;
  zgemm_("N", "N", &m, &n, &k, &one, a.data(), &m, b.data(), &k, &zero, c.data(), &m, 1, 1);
  return c;
}

void dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
           const double* b, int ldb, double beta, double* c, int ldc) {
  if (m == 0 || n == 0) return;
  dgemm_(&op_a, &op_b, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

void use_single_threaded_blas() {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
}

void use_single_threaded_blas_unless_chosen() {
  for (const char* chosen : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"})
    if (std::getenv(chosen) != nullptr) return;
  use_single_threaded_blas();
}

}  // namespace dynalist::numeric
