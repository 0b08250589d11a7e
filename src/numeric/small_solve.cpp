#include "numeric/small_solve.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace dynalist::numeric {

bool small_solve(MatrixXd a, MatrixXd& b) {
  const Eigen::Index n = a.rows(), k = b.cols();
  if (a.cols() != n || b.rows() != n) throw std::invalid_argument("small_solve: shapes differ");
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(a(r, c)) > std::abs(a(p, c))) p = r;
    const double pivot = a(p, c);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    if (p != c) {
      for (Eigen::Index j = c; j < n; ++j) std::swap(a(c, j), a(p, j));
      for (Eigen::Index j = 0; j < k; ++j) std::swap(b(c, j), b(p, j));
    }
    const double inv = 1.0 / pivot;
    for (Eigen::Index r = c + 1; r < n; ++r) a(r, c) *= inv;  // the multipliers, column c of L
    for (Eigen::Index j = c + 1; j < n; ++j) {
      const double u = a(c, j);
      for (Eigen::Index r = c + 1; r < n; ++r) a(r, j) -= a(r, c) * u;
    }
    for (Eigen::Index j = 0; j < k; ++j) {
      const double u = b(c, j);
      for (Eigen::Index r = c + 1; r < n; ++r) b(r, j) -= a(r, c) * u;
    }
  }
  for (Eigen::Index j = 0; j < k; ++j) {  // back substitution, U x = y
    for (Eigen::Index c = n - 1; c >= 0; --c) {
      const double v = b(c, j) / a(c, c);
      b(c, j) = v;
      for (Eigen::Index r = 0; r < c; ++r) b(r, j) -= a(r, c) * v;
    }
  }
  return true;
}

}  // namespace dynalist::numeric
