#include "numeric/gemm.hpp"

#include <complex>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

// Small products by a kernel of our own. OpenBLAS serialises concurrent calls from threads
// of ours (measured here: 200,000 28 x 28 products took as long on two threads as on one),
// and the sweep makes a dozen such products per speed on each of its threads. The kernel is
// a plain column-by-column one, four rows to an AVX2 register with FMA (eight to an AVX-512
// one where the CPU has them); it sums in another order than BLAS (to rounding
// the same: tests/numeric/gemm_test.cpp). Used where no printed digit depends on the order:
// multiply_into, multiply_transposed_into and small_dgemm (the sweep's continuation and
// assembly plan), never product() or dgemm(). OpenBLAS's lock is then out of the sweep
// altogether but for QZ restarts.
constexpr int small_limit = 64;

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// C(i0 : i0 + 4R, j0 : j0 + NC) with R registers of four rows (the last one masked to the
// rows that exist) and NC columns: R x NC independent sums, enough to keep the FMA units
// busy, and each load of A used NC times. Column-major, leading dimensions lda, ldb, ldc.
struct Operands {
  int k;
  double alpha;
  const double* a;
  int lda;
  const double* b;
  int ldb;
  double beta;
  double* c;
  int ldc;
};

template <int R, int NC>
__attribute__((target("avx2,fma"))) inline void block(const Operands& o, int i0, int j0,
                                                      __m256i last) {
  __m256d s[R][NC];
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r) {
#pragma GCC unroll 8
    for (int q = 0; q < NC; ++q) s[r][q] = _mm256_setzero_pd();
  }
  for (int l = 0; l < o.k; ++l) {
    const double* al = o.a + static_cast<std::ptrdiff_t>(l) * o.lda + i0;
    __m256d x[NC];
#pragma GCC unroll 8
    for (int q = 0; q < NC; ++q)
      x[q] = _mm256_set1_pd(o.b[static_cast<std::ptrdiff_t>(j0 + q) * o.ldb + l]);
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      const __m256d v =
          r == R - 1 ? _mm256_maskload_pd(al + 4 * r, last) : _mm256_loadu_pd(al + 4 * r);
#pragma GCC unroll 8
      for (int q = 0; q < NC; ++q) s[r][q] = _mm256_fmadd_pd(v, x[q], s[r][q]);
    }
  }
  const __m256d va = _mm256_set1_pd(o.alpha), vb = _mm256_set1_pd(o.beta);
#pragma GCC unroll 8
  for (int q = 0; q < NC; ++q) {
    double* cq = o.c + static_cast<std::ptrdiff_t>(j0 + q) * o.ldc + i0;
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      __m256d v = _mm256_mul_pd(va, s[r][q]);
      if (r == R - 1) {
        if (o.beta != 0.0) v = _mm256_fmadd_pd(vb, _mm256_maskload_pd(cq + 4 * r, last), v);
        _mm256_maskstore_pd(cq + 4 * r, last, v);
      } else {
        if (o.beta != 0.0) v = _mm256_fmadd_pd(vb, _mm256_loadu_pd(cq + 4 * r), v);
        _mm256_storeu_pd(cq + 4 * r, v);
      }
    }
  }
}

// Three columns at a time: at most 4 x 3 sums and 3 broadcasts, within the 16 registers
// (wider blocks spill: measured slower). The unroll pragmas on the register loops keep GCC 12
// from storing the sums to the stack at every l (it did: 1.6 us for a 28 x 28 product
// against 1.2 with them, 0.54 for the AVX-512 kernel).
template <int R>
__attribute__((target("avx2,fma"))) void columns(const Operands& o, int n, int i0, __m256i last) {
  int j = 0;
  for (; j + 3 <= n; j += 3) block<R, 3>(o, i0, j, last);
  for (; j < n; ++j) block<R, 1>(o, i0, j, last);
}

__attribute__((target("avx2,fma"))) void small_kernel(int m, int n, const Operands& o) {
  const __m256i all = _mm256_set1_epi64x(-1);
  int i0 = 0;
  for (; m - i0 > 16; i0 += 16) columns<4>(o, n, i0, all);
  const int rows = m - i0;  // 1..16: ceil(rows / 4) registers, the last one masked
  const int tail = rows % 4 == 0 ? 4 : rows % 4;
  const __m256i last =
      _mm256_setr_epi64x(-1, tail > 1 ? -1 : 0, tail > 2 ? -1 : 0, tail > 3 ? -1 : 0);
  switch ((rows + 3) / 4) {
    case 1:
      columns<1>(o, n, i0, last);
      break;
    case 2:
      columns<2>(o, n, i0, last);
      break;
    case 3:
      columns<3>(o, n, i0, last);
      break;
    default:
      columns<4>(o, n, i0, last);
      break;
  }
}

// The same kernel with AVX-512 registers of eight rows, chosen at run time where the CPU has
// them (this machine's Zen 5 executes 512-bit FMAs at full width: twice the AVX2 kernel's
// work per cycle, measured). Every element is summed exactly as the AVX2 kernel sums it, one
// FMA per l in increasing l from zero, then alpha times the sum plus beta C by one FMA, so the
// two give the same bits (tested): which CPU a sweep runs on changes no digit. 32 registers:
// 4 x 6 sums, 4 rows of A and one broadcast.
template <int R, int NC>
__attribute__((target("avx512f"))) inline void block512(const Operands& o, int i0, int j0,
                                                        __mmask8 last) {
  __m512d s[R][NC];
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r) {
#pragma GCC unroll 8
    for (int q = 0; q < NC; ++q) s[r][q] = _mm512_setzero_pd();
  }
  for (int l = 0; l < o.k; ++l) {
    const double* al = o.a + static_cast<std::ptrdiff_t>(l) * o.lda + i0;
    __m512d v[R];
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r)
      v[r] = r == R - 1 ? _mm512_maskz_loadu_pd(last, al + 8 * r) : _mm512_loadu_pd(al + 8 * r);
#pragma GCC unroll 8
    for (int q = 0; q < NC; ++q) {
      const __m512d x = _mm512_set1_pd(o.b[static_cast<std::ptrdiff_t>(j0 + q) * o.ldb + l]);
#pragma GCC unroll 8
      for (int r = 0; r < R; ++r) s[r][q] = _mm512_fmadd_pd(v[r], x, s[r][q]);
    }
  }
  const __m512d va = _mm512_set1_pd(o.alpha), vb = _mm512_set1_pd(o.beta);
#pragma GCC unroll 8
  for (int q = 0; q < NC; ++q) {
    double* cq = o.c + static_cast<std::ptrdiff_t>(j0 + q) * o.ldc + i0;
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      const __mmask8 mask = r == R - 1 ? last : __mmask8(0xff);
      __m512d v = _mm512_mul_pd(va, s[r][q]);
      if (o.beta != 0.0) v = _mm512_fmadd_pd(vb, _mm512_maskz_loadu_pd(mask, cq + 8 * r), v);
      _mm512_mask_storeu_pd(cq + 8 * r, mask, v);
    }
  }
}

template <int R>
__attribute__((target("avx512f"))) void columns512(const Operands& o, int n, int i0,
                                                   __mmask8 last) {
  int j = 0;
  for (; j + 6 <= n; j += 6) block512<R, 6>(o, i0, j, last);
  switch (n - j) {
    case 5:
      block512<R, 5>(o, i0, j, last);
      break;
    case 4:
      block512<R, 4>(o, i0, j, last);
      break;
    case 3:
      block512<R, 3>(o, i0, j, last);
      break;
    case 2:
      block512<R, 2>(o, i0, j, last);
      break;
    case 1:
      block512<R, 1>(o, i0, j, last);
      break;
    default:
      break;
  }
}

__attribute__((target("avx512f"))) void small_kernel512(int m, int n, const Operands& o) {
  int i0 = 0;
  for (; m - i0 > 32; i0 += 32) columns512<4>(o, n, i0, 0xff);
  const int rows = m - i0;  // 1..32: ceil(rows / 8) registers, the last one masked
  const int tail = rows % 8 == 0 ? 8 : rows % 8;
  const auto last = static_cast<__mmask8>((1u << tail) - 1u);
  switch ((rows + 7) / 8) {
    case 1:
      columns512<1>(o, n, i0, last);
      break;
    case 2:
      columns512<2>(o, n, i0, last);
      break;
    case 3:
      columns512<3>(o, n, i0, last);
      break;
    default:
      columns512<4>(o, n, i0, last);
      break;
  }
}

// x^T (rows x cols, leading dimension ld) into t, cols x rows and dense.
const double* transposed(const double* x, int rows, int cols, int ld, std::vector<double>& t) {
  t.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      t[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
        static_cast<std::size_t>(j)] = x[static_cast<std::ptrdiff_t>(j) * ld + i];
  return t.data();
}

// C = alpha op(A) op(B) + beta C by the kernel when every dimension is small (a transposed
// operand copied out first: the kernel reads A by columns and B by rows of its columns);
// false when it cannot (no AVX2/FMA, or too large), C untouched.
bool small_product(char op_a, char op_b, int m, int n, int k, double alpha, const double* a,
                   int lda, const double* b, int ldb, double beta, double* c, int ldc,
                   SmallKernel kernel = best_small_kernel()) {
  if (!small_kernel_available(kernel) || m > small_limit || n > small_limit || k > small_limit)
    return false;
  thread_local std::vector<double> ta, tb;
  if (op_a == 'T') {
    a = transposed(a, k, m, lda, ta);
    lda = m;
  }
  if (op_b == 'T') {
    b = transposed(b, n, k, ldb, tb);
    ldb = k;
  }
  const Operands o{k, alpha, a, lda, b, ldb, beta, c, ldc};
  if (kernel == SmallKernel::avx512) {
    small_kernel512(m, n, o);
  } else {
    small_kernel(m, n, o);
  }
  return true;
}
#else
bool small_product(char, char, int, int, int, double, const double*, int, const double*, int,
                   double, double*, int, SmallKernel = SmallKernel::none) {
  return false;
}
#endif

}  // namespace

bool small_kernel_available(SmallKernel kernel) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f");
  switch (kernel) {
    case SmallKernel::avx2:
      return avx2;
    case SmallKernel::avx512:
      return avx512;
    case SmallKernel::none:
      return false;
  }
#endif
  (void)kernel;
  return false;
}

SmallKernel best_small_kernel() {
  static const SmallKernel best = small_kernel_available(SmallKernel::avx512) ? SmallKernel::avx512
                                  : small_kernel_available(SmallKernel::avx2) ? SmallKernel::avx2
                                                                              : SmallKernel::none;
  return best;
}

bool small_dgemm_by(SmallKernel kernel, char op_a, char op_b, int m, int n, int k, double alpha,
                    const double* a, int lda, const double* b, int ldb, double beta, double* c,
                    int ldc) {
  if (m == 0 || n == 0) return true;
  return small_product(op_a, op_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc, kernel);
}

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

void use_single_threaded_blas() {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
}

void use_single_threaded_blas_unless_chosen() {
  for (const char* chosen : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"})
    if (std::getenv(chosen) != nullptr) return;
  use_single_threaded_blas();
}

namespace {

// c sized rows x cols (its storage kept when it is already); false when there is nothing to
// multiply, c then being beta c.
bool prepare_output(MatrixXd& c, Eigen::Index rows, Eigen::Index cols, Eigen::Index inner,
                    double beta) {
  if (c.rows() != rows || c.cols() != cols) c.setZero(rows, cols);
  if (c.size() == 0 || inner == 0) {
    c *= beta;
    return false;
  }
  return true;
}

}  // namespace

void multiply_into(const MatrixXd& a, const MatrixXd& b, MatrixXd& c, double alpha, double beta) {
  check(a, b);
  if (!prepare_output(c, a.rows(), b.cols(), a.cols(), beta)) return;
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(b.cols()),
            k = static_cast<int>(a.cols());
  small_dgemm('N', 'N', m, n, k, alpha, a.data(), m, b.data(), k, beta, c.data(), m);
}

void dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
           const double* b, int ldb, double beta, double* c, int ldc) {
  if (m == 0 || n == 0) return;
  dgemm_(&op_a, &op_b, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

void small_dgemm(char op_a, char op_b, int m, int n, int k, double alpha, const double* a, int lda,
                 const double* b, int ldb, double beta, double* c, int ldc) {
  if (m == 0 || n == 0) return;
  // k = 0 needs no case of its own: the kernel's sums are then zero, so C = beta C (C not read
  // when beta = 0), as BLAS leaves it.
  if (small_product(op_a, op_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc)) return;
  dgemm_(&op_a, &op_b, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

void multiply_transposed_into(const MatrixXd& a, const MatrixXd& b, MatrixXd& c, double alpha,
                              double beta) {
  if (a.rows() != b.rows()) throw std::invalid_argument("product: inner dimensions differ");
  if (!prepare_output(c, a.cols(), b.cols(), a.rows(), beta)) return;
  const int m = static_cast<int>(a.cols()), n = static_cast<int>(b.cols()),
            k = static_cast<int>(a.rows());
  small_dgemm('T', 'N', m, n, k, alpha, a.data(), k, b.data(), k, beta, c.data(), m);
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

}  // namespace dynalist::numeric
