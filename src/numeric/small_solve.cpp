#include "numeric/small_solve.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace dynalist::numeric {

namespace {

// The elimination's loops on raw columns, cloned for the wider registers (its row loops are
// contiguous and independent, which GCC vectorises).
__attribute__((target_clones("avx512f", "avx2", "default"))) bool eliminate(double* a,
                                                                            Eigen::Index n,
                                                                            double* b,
                                                                            Eigen::Index k) {
  auto at = [n](double* m, Eigen::Index r, Eigen::Index c) -> double& { return m[c * n + r]; };
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(at(a, r, c)) > std::abs(at(a, p, c))) p = r;
    const double pivot = at(a, p, c);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    if (p != c) {
      for (Eigen::Index j = c; j < n; ++j) std::swap(at(a, c, j), at(a, p, j));
      for (Eigen::Index j = 0; j < k; ++j) std::swap(at(b, c, j), at(b, p, j));
    }
    const double inv = 1.0 / pivot;
    double* l = a + c * n;  // column c: below the pivot, the multipliers (column c of L)
    for (Eigen::Index r = c + 1; r < n; ++r) l[r] *= inv;
    for (Eigen::Index j = c + 1; j < n; ++j) {
      double* col = a + j * n;
      const double u = col[c];
      for (Eigen::Index r = c + 1; r < n; ++r) col[r] -= l[r] * u;
    }
    for (Eigen::Index j = 0; j < k; ++j) {
      double* col = b + j * n;
      const double u = col[c];
      for (Eigen::Index r = c + 1; r < n; ++r) col[r] -= l[r] * u;
    }
  }
  // Back substitution, U x = y, a row of U at a time for every right-hand side: each
  // right-hand side sees the same operations in the same order as one solved after another
  // (the same bits), but the k chains of dependent divisions and updates run side by side
  // instead of one after the other (measured: the solve took a few per cent of a continued
  // speed, most of it waiting on the divisions).
  for (Eigen::Index c = n - 1; c >= 0; --c) {
    const double d = at(a, c, c);
    const double* u = a + c * n;
    for (Eigen::Index j = 0; j < k; ++j) {
      double* col = b + j * n;
      const double v = col[c] / d;
      col[c] = v;
      for (Eigen::Index r = 0; r < c; ++r) col[r] -= u[r] * v;
    }
  }
  return true;
}

}  // namespace

bool small_solve(MatrixXd a, MatrixXd& b) {
  const Eigen::Index n = a.rows(), k = b.cols();
  if (a.cols() != n || b.rows() != n) throw std::invalid_argument("small_solve: shapes differ");
  return eliminate(a.data(), n, b.data(), k);
}

}  // namespace dynalist::numeric
