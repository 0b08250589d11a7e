// Newton continuation of a real pencil's eigendecomposition: see pencil_continuation.hpp.
//
// The Sylvester equations D_i F - F D_j = -N of one Newton step, per pair of blocks, with
// lambda = alpha + i beta for a pair's block D = [[alpha, beta], [-beta, alpha]] = alpha I +
// beta J (J = [[0, 1], [-1, 0]], J^2 = -I) and mu for a real root's 1 x 1 block:
//  - real, real:  F = -N / (mu_i - mu_j);
//  - pair, real:  F = -(D_i - mu_j I)^-1 N;  real, pair: F = -N (mu_i I - D_j)^-1;
//  - pair, pair:  split a 2 x 2 matrix into the part that commutes with J, p I + q J
//    (the complex number p + i q), and the part that anticommutes with it, r K + s L with
//    K = [[1, 0], [0, -1]], L = [[0, 1], [1, 0]] (the number r + i s). Then
//    D_i F+ - F+ D_j is (lambda_i - lambda_j)(p + i q) and D_i F- - F- D_j is
//    (conj(lambda_i) - lambda_j)(r + i s): two complex divisions. The second divisor is never
//    smaller than beta_i + beta_j, so only roots close to each other limit the step.
#include "numeric/pencil_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "numeric/gemm.hpp"

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a,
                       const int* lda, double* wr, double* wi, double* vl, const int* ldvl,
                       double* vr, const int* ldvr, double* work, const int* lwork, int* info,
                       std::size_t, std::size_t);

namespace dynalist::numeric {

namespace {

// m(:, s:s+1) <- m(:, s:s+1) * t and m(s:s+1, :) <- t * m(s:s+1, :), in place: per pair
// block at every Newton step (canonical_pair), so cloned for the wider registers (the row
// loop vectorises; the column loop is two adjacent entries per column).
__attribute__((target_clones("avx512f", "avx2", "default"))) void transform_two_columns(
    double* c0, double* c1, Eigen::Index rows, double t00, double t01, double t10, double t11) {
  for (Eigen::Index r = 0; r < rows; ++r) {
    const double a = c0[r], b = c1[r];
    c0[r] = a * t00 + b * t10;
    c1[r] = a * t01 + b * t11;
  }
}
void transform_columns(MatrixXd& m, Eigen::Index s, const Eigen::Matrix2d& t) {
  transform_two_columns(m.col(s).data(), m.col(s + 1).data(), m.rows(), t(0, 0), t(0, 1), t(1, 0),
                        t(1, 1));
}
void transform_rows(MatrixXd& m, Eigen::Index s, const Eigen::Matrix2d& t) {
  typedef double v2d __attribute__((vector_size(16)));
  const v2d c0 = {t(0, 0), t(1, 0)}, c1 = {t(0, 1), t(1, 1)};
  double* p = m.data() + s;
  const Eigen::Index ld = m.rows();
  for (Eigen::Index c = 0; c < m.cols(); ++c, p += ld) {
    const v2d out = p[0] * c0 + p[1] * c1;
    p[0] = out[0];
    p[1] = out[1];
  }
}

// m(r0, :), m(r1, :) <- t (m(r0, :); m(r1, :)) for any two rows.
void transform_two_rows(MatrixXd& m, Eigen::Index r0, Eigen::Index r1, const Eigen::Matrix2d& t) {
  double* p = m.data();
  const Eigen::Index ld = m.rows();
  for (Eigen::Index c = 0; c < m.cols(); ++c, p += ld) {
    const double a = p[r0], b = p[r1];
    p[r0] = t(0, 0) * a + t(0, 1) * b;
    p[r1] = t(1, 0) * a + t(1, 1) * b;
  }
}

// The same for any set of columns (rows) and a square t of their number. Plain loops over
// the k columns (each contiguous) and a stack copy of the old ones: these run per cluster and
// per Newton step on 28 x 28 matrices, where Eigen's dynamic temporaries cost more than the
// arithmetic (measured).
constexpr Eigen::Index transform_stack = 16;

void transform_columns(MatrixXd& m, const std::vector<Eigen::Index>& cols, const MatrixXd& t) {
  const auto k = static_cast<Eigen::Index>(cols.size());
  const Eigen::Index rows = m.rows();
  if (k > transform_stack) {
    MatrixXd old(rows, k);
    for (Eigen::Index l = 0; l < k; ++l) old.col(l) = m.col(cols[static_cast<std::size_t>(l)]);
    const MatrixXd updated = old * t;
    for (Eigen::Index l = 0; l < k; ++l) m.col(cols[static_cast<std::size_t>(l)]) = updated.col(l);
    return;
  }
  const double* in[transform_stack];
  double* out[transform_stack];
  thread_local std::vector<double> copy;
  copy.resize(static_cast<std::size_t>(rows * k));
  for (Eigen::Index l = 0; l < k; ++l) {
    double* c = m.col(cols[static_cast<std::size_t>(l)]).data();
    std::copy(c, c + rows, copy.data() + l * rows);
    in[l] = copy.data() + l * rows;
    out[l] = c;
  }
  for (Eigen::Index j = 0; j < k; ++j) {
    double* o = out[j];
    const double t0 = t(0, j);
    for (Eigen::Index r = 0; r < rows; ++r) o[r] = in[0][r] * t0;
    for (Eigen::Index l = 1; l < k; ++l) {
      const double tl = t(l, j);
      const double* i = in[l];
      for (Eigen::Index r = 0; r < rows; ++r) o[r] += i[r] * tl;
    }
  }
}
void transform_rows(MatrixXd& m, const std::vector<Eigen::Index>& rows, const MatrixXd& t) {
  const auto k = static_cast<Eigen::Index>(rows.size());
  if (k > transform_stack) {
    MatrixXd old(k, m.cols());
    for (Eigen::Index l = 0; l < k; ++l) old.row(l) = m.row(rows[static_cast<std::size_t>(l)]);
    const MatrixXd updated = t * old;
    for (Eigen::Index l = 0; l < k; ++l) m.row(rows[static_cast<std::size_t>(l)]) = updated.row(l);
    return;
  }
  double g[transform_stack];
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    double* col = m.col(c).data();
    for (Eigen::Index l = 0; l < k; ++l) g[l] = col[rows[static_cast<std::size_t>(l)]];
    for (Eigen::Index l = 0; l < k; ++l) {
      double v = 0.0;
      for (Eigen::Index q = 0; q < k; ++q) v += t(l, q) * g[q];
      col[rows[static_cast<std::size_t>(l)]] = v;
    }
  }
}

// a / b without the inf/NaN recovery of the library's complex division (__divdc3): the
// callers check the result for finiteness themselves.
inline cdouble quotient(cdouble a, cdouble b) {
  const double d = 1.0 / (b.real() * b.real() + b.imag() * b.imag());
  return cdouble((a.real() * b.real() + a.imag() * b.imag()) * d,
                 (a.imag() * b.real() - a.real() * b.imag()) * d);
}

// A complex k x k matrix acting on pairs' columns (u, v) as complex numbers do, in its real
// form: blocks [[re, im], [-im, re]] (t sized 2k x 2k by the caller).
template <class Z, class T>
void write_real_form(const Z& z, T& t) {
  for (Eigen::Index i = 0; i < z.rows(); ++i) {
    for (Eigen::Index m = 0; m < z.cols(); ++m) {
      t(2 * i, 2 * m) = t(2 * i + 1, 2 * m + 1) = z(i, m).real();
      t(2 * i, 2 * m + 1) = z(i, m).imag();
      t(2 * i + 1, 2 * m) = -z(i, m).imag();
    }
  }
}

// The inverse of a complex 2 x 2 in closed form (no pivoting: the callers check the result).
Eigen::Matrix2cd inverse_2x2(const Eigen::Matrix2cd& h) {
  const cdouble det = h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0);
  Eigen::Matrix2cd out;
  out << quotient(h(1, 1), det), quotient(-h(0, 1), det), quotient(-h(1, 0), det),
      quotient(h(0, 0), det);
  return out;
}

// Four-wide vectors for the cluster loops (align_pair_of_pairs, diagonalise_pair_of_pairs):
// GCC's vector extensions, AVX-512 or AVX2 registers in the clones that target them, pairs of
// SSE2 registers otherwise. The clones are chosen once, at load time, by the CPU
// (target_clones); they may contract a product and a sum into one FMA, which changes rounding
// only.
typedef double v4d __attribute__((vector_size(32)));

// out[i][j] = sum_r col_i[r] col_j[r] for i < 4, j < 8: the old cluster columns (0-3) against
// themselves and against the last solution's (4-7). Each a dot product in four-wide pieces
// (a vector of one row's eight entries cost more to gather than the products it fed); the
// old columns' Gram matrix is symmetric, and its lower triangle is the upper one's very sums
// (the same products in the same order), so it is copied rather than summed again.
__attribute__((target_clones("avx512f", "avx2", "default"))) void cluster_gram(
    const double* const (&col)[8], Eigen::Index rows, double (&out)[4][8]) {
  const Eigen::Index whole = rows - rows % 4;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 8; ++j) {
      if (j < i) {
        out[i][j] = out[j][i];
        continue;
      }
      v4d acc = {};
      for (Eigen::Index r = 0; r < whole; r += 4) {
        v4d a, b;
        std::memcpy(&a, col[i] + r, sizeof a);
        std::memcpy(&b, col[j] + r, sizeof b);
        acc += a * b;
      }
      double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
      for (Eigen::Index r = whole; r < rows; ++r) sum += col[i][r] * col[j][r];
      out[i][j] = sum;
    }
  }
}

// x(:, c) <- x(:, c) t for four columns c, in place (t row-major: t[i] is row i).
__attribute__((target_clones("avx512f", "avx2", "default"))) void transform_four_columns(
    double* const (&xc)[4], Eigen::Index rows, const v4d (&t)[4]) {
  for (Eigen::Index r = 0; r < rows; ++r) {
    const v4d out = xc[0][r] * t[0] + xc[1][r] * t[1] + xc[2][r] * t[2] + xc[3][r] * t[3];
    for (int j = 0; j < 4; ++j) xc[j][r] = out[j];
  }
}

// w(c, :) <- t w(c, :) for four rows c, in place (tc[k] is column k of t).
__attribute__((target_clones("avx512f", "avx2", "default"))) void transform_four_rows(
    double* w, Eigen::Index ld, Eigen::Index cols, const Eigen::Index (&c)[4], const v4d (&tc)[4]) {
  for (Eigen::Index col = 0; col < cols; ++col) {
    double* wc = w + col * ld;
    const v4d out = wc[c[0]] * tc[0] + wc[c[1]] * tc[1] + wc[c[2]] * tc[2] + wc[c[3]] * tc[3];
    for (int i = 0; i < 4; ++i) wc[c[i]] = out[i];
  }
}

// A change of four columns c of X-like matrices (X <- X T) and of the same four rows of
// W-like ones (W <- T^-1 W), T and T^-1 held as the vectors the loops above take.
struct FourChange {
  v4d rows_of_t[4], cols_of_ti[4];
  FourChange(const Eigen::Matrix4d& t, const Eigen::Matrix4d& ti) {
    for (int i = 0; i < 4; ++i) {
      rows_of_t[i] = v4d{t(i, 0), t(i, 1), t(i, 2), t(i, 3)};
      cols_of_ti[i] = v4d{ti(0, i), ti(1, i), ti(2, i), ti(3, i)};
    }
  }
  void columns(MatrixXd& m, const Eigen::Index (&c)[4]) const {
    double* const mc[4] = {m.col(c[0]).data(), m.col(c[1]).data(), m.col(c[2]).data(),
                           m.col(c[3]).data()};
    transform_four_columns(mc, m.rows(), rows_of_t);
  }
  void rows(MatrixXd& m, const Eigen::Index (&c)[4]) const {
    transform_four_rows(m.data(), m.rows(), m.cols(), c, cols_of_ti);
  }
};

// A pair's 2 x 2 diagonal block of E at (s, s): its entries, the mean of its diagonal and
// the discriminant d^2 + g01 g10 (d half the diagonal's difference), negative exactly when
// the block's eigenvalues are complex, alpha +- i sqrt(-discriminant).
struct PairBlock {
  double g00, g01, g10, g11, alpha, discriminant;
  PairBlock(const MatrixXd& e, Eigen::Index s)
      : g00(e(s, s)),
        g01(e(s, s + 1)),
        g10(e(s + 1, s)),
        g11(e(s + 1, s + 1)),
        alpha(0.5 * (g00 + g11)) {
    const double d = 0.5 * (g00 - g11);
    discriminant = d * d + g01 * g10;
  }
};

// A unit eigenvector v of the real 2 x 2 [[g00, g01], [g10, g11]] for its real eigenvalue mu:
// (G - mu I) v = 0 gives v = (g01, mu - g00) or (mu - g11, g10), whichever is longer. False
// when both are zero.
bool unit_eigenvector(double g00, double g01, double g10, double g11, double mu,
                      Eigen::Vector2d& v) {
  const Eigen::Vector2d a(g01, mu - g00), b(mu - g11, g10);
  v = a.squaredNorm() >= b.squaredNorm() ? a : b;
  const double norm = v.norm();
  if (!(norm > 0.0)) return false;
  v /= norm;
  return true;
}

// A real cluster's block already diagonal to rounding (a double root of two identical
// trucks: any basis of its plane is an eigenbasis, and rounding alone may make the block's
// roots complex): its diagonal's largest distance from the mean and its largest off-diagonal
// entry against the mean.
bool diagonal_to_rounding(double spread, double coupling, double mean) {
  return std::max(spread, coupling) <= 1e-10 * std::abs(mean) && coupling <= 1e-13 * std::abs(mean);
}

}  // namespace

const char* to_string(ContinuationStatus s) {
  switch (s) {
    case ContinuationStatus::not_started:
      return "not started";
    case ContinuationStatus::converged:
      return "converged";
    case ContinuationStatus::not_converged:
      return "not converged";
  }
  return "?";
}

bool PencilContinuation::start(const RealGeneralizedEigenSolver& qz, const MatrixXd& a) {
  status_ = ContinuationStatus::not_started;
  if (qz.status() != EigenStatus::ok) throw std::logic_error("PencilContinuation: QZ not solved");
  if (qz.infinite_count() > 0) return false;
  const int n = qz.size();
  if (a.rows() != n || a.cols() != n) {
    throw std::invalid_argument("PencilContinuation::start: A does not match the QZ solution");
  }
  x_ = qz.packed_eigenvectors();
  values_ = qz.eigenvalues();
  member_.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) member_[static_cast<std::size_t>(j)] = qz.pair_member(j);
  return seed(a);
}

// The standard eigenproblem of -A^-1 B by LAPACK's dgeev: Hessenberg QR on one matrix costs
// about half of QZ on the pair (measured on the sweep's 28-state pencil), and its vectors are
// only a starting point here, polished by compute() to the residual tolerance like QZ's.
bool PencilContinuation::start(const MatrixXd& a, const MatrixXd& b) {
  status_ = ContinuationStatus::not_started;
  const int n = static_cast<int>(a.rows());
  if (a.cols() != n || b.rows() != n || b.cols() != n) {
    throw std::invalid_argument("PencilContinuation::start: A and B differ in order");
  }
  if (n == 0) return false;
  lu_.compute(a);
  if (!(std::abs(lu_.determinant()) > 0.0) || !(lu_.rcond() > 1e-13)) return false;
  MatrixXd m = -lu_.solve(b);  // (lambda A + B) x = 0  <=>  M x = lambda x
  if (!m.allFinite()) return false;
  VectorXd wr(n), wi(n);
  x_.resize(n, n);
  const char jobvl = 'N', jobvr = 'V';
  const int ldvl = 1;
  int info = 0, lwork = -1;
  double query = 0.0, dummy = 0.0;
  dgeev_(&jobvl, &jobvr, &n, m.data(), &n, wr.data(), wi.data(), &dummy, &ldvl, x_.data(), &n,
         &query, &lwork, &info, 1, 1);
  lwork = std::max(static_cast<int>(query), 4 * n);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgeev_(&jobvl, &jobvr, &n, m.data(), &n, wr.data(), wi.data(), &dummy, &ldvl, x_.data(), &n,
         work.data(), &lwork, &info, 1, 1);
  if (info != 0) return false;
  values_.resize(n);
  member_.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    values_(j) = cdouble(wr(j), wi(j));
    if (wi(j) > 0.0 && j + 1 < n) {  // LAPACK's packing: (Re, Im), the conjugate next
      member_[static_cast<std::size_t>(j)] = 1;
      member_[static_cast<std::size_t>(j + 1)] = -1;
      ++j;
      values_(j) = cdouble(wr(j), wi(j));
    }
  }
  return seed(a);
}

// From X, the eigenvalues and the pattern of pairs just set: the blocks, W = (A X)^-1.
bool PencilContinuation::seed(const MatrixXd& a) {
  const auto n = static_cast<int>(x_.cols());
  block_.clear();
  for (int j = 0; j < n; ++j) {
    if (member_[static_cast<std::size_t>(j)] >= 0) block_.push_back(j);
  }
  p_.noalias() = a * x_;
  Eigen::PartialPivLU<MatrixXd> lu(p_);
  w_ = lu.inverse();
  if (!w_.allFinite()) return false;
  q_.setZero(n, n);
  have_previous_ = have_earlier_ = false;
  normalise_columns(false);
  iterations_ = 0;
  residual_ = 0.0;
  status_ = ContinuationStatus::converged;
  return true;
}

MatrixXcd PencilContinuation::eigenvectors() const {
  const Eigen::Index n = x_.cols();
  MatrixXcd out(x_.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    switch (member_[static_cast<std::size_t>(j)]) {
      case 1:
        out.col(j) = x_.col(j).cast<cdouble>() + cdouble(0.0, 1.0) * x_.col(j + 1).cast<cdouble>();
        out.col(j + 1) = out.col(j).conjugate();
        ++j;
        break;
      default:
        out.col(j) = x_.col(j).cast<cdouble>();
    }
  }
  return out;
}

void PencilContinuation::change_coordinates(Eigen::Index first, const MatrixXd& s) {
  if (status_ == ContinuationStatus::not_started) {
    throw std::logic_error("PencilContinuation::change_coordinates before start()");
  }
  const Eigen::Index m = s.rows();
  if (s.cols() != m || first < 0 || first + m > x_.rows()) {
    throw std::invalid_argument("PencilContinuation::change_coordinates: bad block");
  }
  // x_new = S x_old; the pencil is then about S^-T A S^-1, so P = A X becomes S^-T P and
  // W = P^-1 becomes W S^T.
  const int mi = static_cast<int>(m), n = static_cast<int>(x_.cols());
  st_ = s.transpose();  // once for the three solutions (a transposed operand is copied per call)
  auto apply = [&](MatrixXd& x, MatrixXd& w) {
    tmp_.resize(m, n);  // S X(first.., :)
    small_dgemm('N', 'N', mi, n, mi, 1.0, s.data(), mi, x.data() + first,
                static_cast<int>(x.rows()), 0.0, tmp_.data(), mi);
    x.middleRows(first, m) = tmp_;
    tmp_.resize(n, m);  // W(:, first..) S^T
    small_dgemm('N', 'N', n, mi, mi, 1.0, w.col(first).data(), static_cast<int>(w.rows()),
                st_.data(), mi, 0.0, tmp_.data(), n);
    w.middleCols(first, m) = tmp_;
  };
  apply(x_, w_);
  if (have_previous_) apply(x_previous_, w_previous_);
  if (have_earlier_) apply(x_earlier_, w_earlier_);
}

// Brings every diagonal block of E back to canonical form by a change of the block's
// columns (T: X <- X T, W <- T^-1 W, E <- T^-1 E T) and reads the eigenvalues off. A pair
// whose block has come to have real eigenvalues is split into two real roots (split_pair).
bool PencilContinuation::canonical_blocks(bool clustered_only) {
  values_.resize(x_.cols());
  scratch_blocks_ = block_;  // split_pair() inserts into block_
  for (const Eigen::Index s : scratch_blocks_) {
    if (clustered_only && cluster_[static_cast<std::size_t>(s)] < 0) continue;
    if (member_[static_cast<std::size_t>(s)] == 0) {
      values_(s) = cdouble(e_(s, s), 0.0);
      continue;
    }
    if (!canonical_pair(s)) return false;
  }
  return true;
}

bool PencilContinuation::canonical_pair(Eigen::Index s) {
  const PairBlock g(e_, s);
  const double g00 = g.g00, g01 = g.g01, g10 = g.g10, g11 = g.g11, alpha = g.alpha;
  const double beta2 = -g.discriminant;
  if (!(beta2 > 0.0)) {  // the pair has become two real roots, or the iterate is still rough
    const bool near_double = member_last_.size() == member_.size() &&
                             member_last_[static_cast<std::size_t>(s)] == 1 &&
                             std::abs(values_last_(s).imag()) <= 1e-7 * std::abs(values_last_(s));
    return (steps_small_ || near_double) && split_pair(s);
  }
  const cdouble lambda(alpha, std::sqrt(beta2));
  // An eigenvector g of the block for lambda, scaled so that (1, i)^H g = 2: then T = I
  // for a block that is canonical already.
  cdouble g0 = g01, g1 = lambda - g00;
  const cdouble h0 = lambda - g11, h1 = g10;
  if (std::norm(h0) + std::norm(h1) > std::norm(g0) + std::norm(g1)) g0 = h0, g1 = h1;
  const cdouble c = g0 - cdouble(0.0, 1.0) * g1;
  if (!(std::norm(c) > 0.0)) return false;  // a squared modulus: no hypot per pair and step
  const cdouble to_two = quotient(cdouble(2.0, 0.0), c);  // not the library's __divdc3
  g0 *= to_two;
  g1 *= to_two;
  Eigen::Matrix2d t;
  t << g0.real(), g0.imag(), g1.real(), g1.imag();
  const double det = t.determinant();
  if (!(std::abs(det) > 1e-8)) return false;
  const Eigen::Matrix2d ti = t.inverse();
  for (MatrixXd* m : {&x_, &e_}) transform_columns(*m, s, t);
  for (MatrixXd* m : {&w_, &e_}) transform_rows(*m, s, ti);
  e_(s, s) = e_(s + 1, s + 1) = lambda.real();
  e_(s, s + 1) = lambda.imag();
  e_(s + 1, s) = -lambda.imag();
  values_(s) = lambda;
  values_(s + 1) = std::conj(lambda);
  return true;
}

// A pair's block with real eigenvalues mu+ > mu- (an overdamped mode's two roots after they
// meet on the real axis, or a near-double real root that rounding had made a pair): its two
// columns become the real eigenvectors t+-, each scaled to unit length, and the pair two real
// roots. False when they are nearly parallel (too close to the point where the roots meet,
// the step too long): the caller then starts afresh, as before.
bool PencilContinuation::split_pair(Eigen::Index s) {
  const PairBlock g(e_, s);
  const double g00 = g.g00, g01 = g.g01, g10 = g.g10, g11 = g.g11, alpha = g.alpha;
  const double root = std::sqrt(std::max(0.0, g.discriminant));
  Eigen::Matrix2d t;
  for (int l = 0; l < 2; ++l) {
    Eigen::Vector2d v;
    if (!unit_eigenvector(g00, g01, g10, g11, l == 0 ? alpha + root : alpha - root, v))
      return false;
    t.col(l) = v;
  }
  const double det = t.determinant();
  if (!(std::abs(det) > 1e-8)) return false;
  const Eigen::Matrix2d ti = t.inverse();
  for (MatrixXd* m : {&x_, &e_}) transform_columns(*m, s, t);
  for (MatrixXd* m : {&w_, &e_}) transform_rows(*m, s, ti);
  e_(s, s) = alpha + root;
  e_(s + 1, s + 1) = alpha - root;
  e_(s, s + 1) = e_(s + 1, s) = 0.0;
  member_[static_cast<std::size_t>(s)] = member_[static_cast<std::size_t>(s + 1)] = 0;
  block_.insert(std::upper_bound(block_.begin(), block_.end(), s), s + 1);
  if (cluster_.size() == member_.size()) cluster_[static_cast<std::size_t>(s + 1)] = -1;
  values_(s) = cdouble(alpha + root, 0.0);
  values_(s + 1) = cdouble(alpha - root, 0.0);
  structure_changed_ = true;
  return true;
}

// Two real roots in adjacent columns whose cluster block has complex eigenvalues (an
// overdamped mode's roots that have met and left the real axis): they become a pair, its block
// brought to canonical form.
bool PencilContinuation::merge_reals(Eigen::Index s) {
  member_[static_cast<std::size_t>(s)] = 1;
  member_[static_cast<std::size_t>(s + 1)] = -1;
  block_.erase(std::find(block_.begin(), block_.end(), s + 1));
  cluster_[static_cast<std::size_t>(s)] = cluster_[static_cast<std::size_t>(s + 1)] = -1;
  structure_changed_ = true;
  if (!(PairBlock(e_, s).discriminant < 0.0)) return false;  // not (or no longer) complex
  return canonical_pair(s);
}

// Pairs whose roots are within cluster_gap of each other (relative) form a cluster: two
// identical trucks give such pairs, their roots a hair apart. Newton cannot separate them
// (it would divide rounding by the gap); diagonalise_clusters() does, exactly.
void PencilContinuation::find_clusters() {
  const std::size_t n = member_.size();
  cluster_.assign(n, -1);
  // The inner vectors are kept (cleared, not freed): this runs at every Newton step, and
  // their allocations were a few per cent of the sweep (measured). Empty ones are skipped by
  // every reader, as merged-away clusters always were.
  for (auto& c : clusters_) c.clear();
  std::size_t used = 0;
  for (const Eigen::Index si : block_) {
    for (const Eigen::Index sj : block_) {
      // Pairs cluster with pairs, real roots with real roots.
      if (sj <= si ||
          member_[static_cast<std::size_t>(sj)] != member_[static_cast<std::size_t>(si)]) {
        continue;
      }
      const cdouble li = values_(si), lj = values_(sj);
      const double gap =
          member_[static_cast<std::size_t>(si)] == 0 ? real_cluster_gap : cluster_gap;
      if (std::norm(li - lj) > gap * gap * std::max(std::norm(li), std::norm(lj))) {
        continue;
      }
      int& ci = cluster_[static_cast<std::size_t>(si)];
      int& cj = cluster_[static_cast<std::size_t>(sj)];
      if (ci < 0 && cj < 0) {
        ci = cj = static_cast<int>(used);
        if (used == clusters_.size()) clusters_.emplace_back();
        clusters_[used++].assign({si, sj});
      } else if (ci < 0) {
        ci = cj;
        clusters_[static_cast<std::size_t>(cj)].push_back(si);
      } else if (cj < 0) {
        cj = ci;
        clusters_[static_cast<std::size_t>(ci)].push_back(sj);
      } else if (ci != cj) {  // merge cluster cj into ci
        const int from = cj;
        for (const Eigen::Index s : clusters_[static_cast<std::size_t>(from)]) {
          cluster_[static_cast<std::size_t>(s)] = ci;
          clusters_[static_cast<std::size_t>(ci)].push_back(s);
        }
        clusters_[static_cast<std::size_t>(from)].clear();
      }
    }
  }
}

// Within each cluster of k pairs the commuting parts of E's 2 x 2 blocks form a complex
// k x k matrix H (S x_j = sum_i x_i H_ij + terms in the conjugates); its eigenvectors C give
// the cluster's new columns x'_m = sum_i x_i C_im, i.e. the real transform whose 2 x 2 block
// (i, m) is [[Re C_im, Im C_im], [-Im C_im, Re C_im]].
bool PencilContinuation::diagonalise_clusters() {
  unseparated_ = false;
  for (const auto& members : clusters_) {
    const auto k = static_cast<Eigen::Index>(members.size());
    if (k < 2) continue;
    if (member_[static_cast<std::size_t>(members[0])] == 0) {
      if (!diagonalise_real_cluster(members)) return false;
      continue;
    }
    auto commuting_part = [&](Eigen::Index i, Eigen::Index j) {
      const Eigen::Index si = members[static_cast<std::size_t>(i)];
      const Eigen::Index sj = members[static_cast<std::size_t>(j)];
      return 0.5 * cdouble(e_(si, sj) + e_(si + 1, sj + 1), e_(si, sj + 1) - e_(si + 1, sj));
    };
    if (k == 2) {  // on the stack: this runs per cluster at every Newton step
      Eigen::Matrix2cd h2;
      for (Eigen::Index i = 0; i < 2; ++i)
        for (Eigen::Index j = 0; j < 2; ++j) h2(i, j) = commuting_part(i, j);
      if (!diagonalise_pair_of_pairs(members[0], members[1], h2)) return false;
      continue;
    }
    MatrixXcd h(k, k);
    for (Eigen::Index i = 0; i < k; ++i)
      for (Eigen::Index j = 0; j < k; ++j) h(i, j) = commuting_part(i, j);
    Eigen::ComplexEigenSolver<MatrixXcd> es(h);
    if (es.info() != Eigen::Success) return false;
    const MatrixXcd c = es.eigenvectors();
    Eigen::FullPivLU<MatrixXcd> lu(c);
    if (!lu.isInvertible() || !(lu.rcond() > 1e-12)) return false;
    const MatrixXcd ci = lu.inverse();
    MatrixXd t(2 * k, 2 * k), ti(2 * k, 2 * k);
    write_real_form(c, t);
    write_real_form(ci, ti);
    std::vector<Eigen::Index> cols;
    for (const Eigen::Index s : members) cols.insert(cols.end(), {s, s + 1});
    for (MatrixXd* m : {&x_, &e_}) transform_columns(*m, cols, t);
    for (MatrixXd* m : {&w_, &e_}) transform_rows(*m, cols, ti);
  }
  return true;
}

// The common cluster, two pairs (the same mode of two identical trucks): H is 2 x 2 and has
// closed forms for its eigenvectors and their inverse; the 4 x 4 real transform is applied in
// place.
bool PencilContinuation::diagonalise_pair_of_pairs(Eigen::Index s0, Eigen::Index s1,
                                                   const Eigen::Matrix2cd& h) {
  const cdouble half = 0.5 * (h(0, 0) - h(1, 1));
  cdouble root = std::sqrt(half * half + h(0, 1) * h(1, 0));
  if (std::real(std::conj(root) * half) < 0.0) root = -root;  // mu0 is the root nearer h00
  const cdouble mean = 0.5 * (h(0, 0) + h(1, 1));
  // (H - mu I) c = 0: c = (mu - h11, h10) or (h01, mu - h00), whichever is larger, scaled to
  // 1 in its own component so that C is near I when H is near diagonal.
  auto vector_for = [&](cdouble mu, int own) {
    Eigen::Vector2cd a(mu - h(1, 1), h(1, 0)), b(h(0, 1), mu - h(0, 0));
    Eigen::Vector2cd v = a.squaredNorm() >= b.squaredNorm() ? a : b;
    const cdouble pivot = v(own);
    if (std::norm(pivot) > 0.0) v = Eigen::Vector2cd(quotient(v(0), pivot), quotient(v(1), pivot));
    return v;
  };
  Eigen::Matrix2cd c;
  c.col(0) = vector_for(mean + root, 0);
  c.col(1) = vector_for(mean - root, 1);
  const cdouble det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  const double size = std::sqrt(c.squaredNorm());
  if (!(std::norm(det) > 1e-24 * size * size * size * size)) return false;
  Eigen::Matrix4d t, ti;
  write_real_form(c, t);
  write_real_form(inverse_2x2(c), ti);
  const Eigen::Index cols[4] = {s0, s0 + 1, s1, s1 + 1};
  const FourChange change(t, ti);
  for (MatrixXd* m : {&x_, &e_}) change.columns(*m, cols);
  for (MatrixXd* m : {&w_, &e_}) change.rows(*m, cols);
  return true;
}

// A cluster of real roots: E's entries among them form a real k x k matrix, diagonalised
// directly; false if its roots are not real (two real roots about to become a pair).
bool PencilContinuation::diagonalise_real_cluster(const std::vector<Eigen::Index>& members) {
  const auto k = static_cast<Eigen::Index>(members.size());
  if (k == 2) return diagonalise_real_pair(members[0], members[1]);
  MatrixXd h(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) {
      h(i, j) = e_(members[static_cast<std::size_t>(i)], members[static_cast<std::size_t>(j)]);
    }
  }
  double mean = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) mean += h(i, i);
  mean /= static_cast<double>(k);
  double spread = 0.0, coupling = 0.0;  // largest |h_ii - mean|, largest |h_ij|, i != j
  for (Eigen::Index j = 0; j < k; ++j) {
    for (Eigen::Index i = 0; i < k; ++i) {
      if (i == j) {
        spread = std::max(spread, std::abs(h(i, i) - mean));
      } else {
        coupling = std::max(coupling, std::abs(h(i, j)));
      }
    }
  }
  if (diagonal_to_rounding(spread, coupling, mean)) return true;
  // Roots a hair apart and a coupling still larger than that (early steps): the block's
  // roots may come out complex. Leave it for a later step; compute() does not accept a
  // solution until every cluster has been separated.
  Eigen::EigenSolver<MatrixXd> es(h);
  if (es.info() != Eigen::Success) return false;
  if (es.eigenvalues().imag().cwiseAbs().maxCoeff() != 0.0) {
    if (steps_small_ && k == 2 && members[1] == members[0] + 1) return merge_reals(members[0]);
    unseparated_ = true;
    return true;
  }
  MatrixXd c = es.eigenvectors().real();
  // Each eigenvector to the member it resembles most, scaled to 1 there (C near I).
  MatrixXd t(k, k);
  std::vector<bool> used(static_cast<std::size_t>(k), false);
  for (Eigen::Index i = 0; i < k; ++i) {
    Eigen::Index best = -1;
    for (Eigen::Index m = 0; m < k; ++m) {
      if (used[static_cast<std::size_t>(m)]) continue;
      if (best < 0 || std::abs(c(i, m)) > std::abs(c(i, best))) best = m;
    }
    used[static_cast<std::size_t>(best)] = true;
    if (!(std::abs(c(i, best)) > 0.0)) return false;
    t.col(i) = c.col(best) / c(i, best);
  }
  Eigen::FullPivLU<MatrixXd> lu(t);
  if (!lu.isInvertible() || !(lu.rcond() > 1e-12)) return false;
  const MatrixXd ti = lu.inverse();
  for (MatrixXd* m : {&x_, &e_}) transform_columns(*m, members, t);
  for (MatrixXd* m : {&w_, &e_}) transform_rows(*m, members, ti);
  for (Eigen::Index l = 0; l < k; ++l) {
    const Eigen::Index s = members[static_cast<std::size_t>(l)];
    values_(s) = cdouble(e_(s, s), 0.0);
  }
  return true;
}

// The common real cluster, two roots (a near-double of the twin trucks), as
// diagonalise_real_cluster() does it but in closed form on the stack: its general path, an
// EigenSolver and a FullPivLU, cost a dozen heap blocks per call at every Newton step
// (measured: 4 % of the sweep).
bool PencilContinuation::diagonalise_real_pair(Eigen::Index s0, Eigen::Index s1) {
  const double h00 = e_(s0, s0), h01 = e_(s0, s1), h10 = e_(s1, s0), h11 = e_(s1, s1);
  const double mean = 0.5 * (h00 + h11);
  const double spread = std::max(std::abs(h00 - mean), std::abs(h11 - mean));
  const double coupling = std::max(std::abs(h01), std::abs(h10));
  if (diagonal_to_rounding(spread, coupling, mean)) return true;
  const double half = 0.5 * (h00 - h11);
  const double discriminant = half * half + h01 * h10;
  if (!std::isfinite(discriminant)) return false;
  if (discriminant < 0.0) {  // complex roots: two real roots about to become a pair
    if (steps_small_ && s1 == s0 + 1) return merge_reals(s0);
    unseparated_ = true;
    return true;
  }
  const double root = std::sqrt(discriminant);
  // Each unit eigenvector to the member it resembles most, scaled to 1 there (T near I).
  Eigen::Vector2d v0, v1;
  if (!unit_eigenvector(h00, h01, h10, h11, mean + root, v0) ||
      !unit_eigenvector(h00, h01, h10, h11, mean - root, v1)) {
    return false;
  }
  if (std::abs(v1(0)) > std::abs(v0(0))) std::swap(v0, v1);
  if (!(std::abs(v0(0)) > 0.0) || !(std::abs(v1(1)) > 0.0)) return false;
  Eigen::Matrix2d t;
  t.col(0) = v0 / v0(0);
  t.col(1) = v1 / v1(1);
  const double det = t(0, 0) * t(1, 1) - t(0, 1) * t(1, 0);
  Eigen::Matrix2d ti;
  ti << t(1, 1) / det, -t(0, 1) / det, -t(1, 0) / det, t(0, 0) / det;
  // The reciprocal condition in the 1-norm (what FullPivLU's rcond() estimates).
  const double rcond =
      1.0 / (t.cwiseAbs().colwise().sum().maxCoeff() * ti.cwiseAbs().colwise().sum().maxCoeff());
  if (!ti.allFinite() || !(rcond > 1e-12)) return false;
  for (MatrixXd* m : {&x_, &e_}) {
    transform_two_columns(m->col(s0).data(), m->col(s1).data(), m->rows(), t(0, 0), t(0, 1),
                          t(1, 0), t(1, 1));
  }
  for (MatrixXd* m : {&w_, &e_}) transform_two_rows(*m, s0, s1, ti);
  values_(s0) = cdouble(e_(s0, s0), 0.0);
  values_(s1) = cdouble(e_(s1, s1), 0.0);
  return true;
}

// A cluster's columns are a basis of its invariant subspace that diagonalise_clusters()
// chooses anew at every parameter: from one solution to the next that basis turns within the
// subspace by as much as the roots' tiny gap lets it, so a prediction through the solutions
// would extrapolate the turn, not the subspace's motion (a first-order error; measured: first
// Newton steps of 1e-3 instead of 1e-5). Each older solution's cluster columns are therefore
// first expressed in the last one's basis, X_old,C R with R the least-squares coefficients of
// X_last,C in the columns of X_old,C, and W_old,C by R^-1. Least squares makes the error of R
// second order in the step (the subspaces differ to first order, and the projection is
// orthogonal to the difference); an oblique R = W_old A X_last, with this pencil's A rather
// than the old one, was first order wrong, which left the predictions' error second order
// whatever their degree (measured: a parabola's first steps 5.5e-6 against a secant's 1.5e-5).
void PencilContinuation::align_previous_clusters() {
  AlignTargets older;
  older.add(x_previous_, w_previous_);
  // The earlier solution was fitted to the previous one's basis by this very alignment at the
  // last parameter: while the clusters are the same, the previous one's R carries both into
  // the last one's basis (composed fits: a fit of the earlier one of its own differs only by
  // the subspaces' motion between the two older solutions, and costs a second Gram matrix per
  // cluster: measured, 2.3 % of the sweep's instructions for 27 fewer Newton steps, one more
  // fresh start).
  const bool carried =
      have_earlier_ && earlier_in_previous_basis_ && aligned_clusters_ == clusters_;
  if (carried) older.add(x_earlier_, w_earlier_);
  align_clusters(older);
  if (have_earlier_ && !carried) {
    AlignTargets earlier;
    earlier.add(x_earlier_, w_earlier_);
    align_clusters(earlier);
  }
  aligned_clusters_ = clusters_;
}

namespace {

// The common cluster, two near-double pairs (the same mode of two identical trucks), as
// align_clusters() does it but with every small matrix on the stack: its general path costs a
// dozen heap blocks per cluster, and this runs for six clusters and two older solutions at
// every speed (measured: a tenth of the sweep).
void align_pair_of_pairs(const AlignTargets& older, const MatrixXd& last,
                         const Eigen::Index (&c)[4]) {
  const MatrixXd& x = *older.x[0];
  const double* const col[8] = {x.col(c[0]).data(),    x.col(c[1]).data(),    x.col(c[2]).data(),
                                x.col(c[3]).data(),    last.col(c[0]).data(), last.col(c[1]).data(),
                                last.col(c[2]).data(), last.col(c[3]).data()};
  double gram[4][8];  // [old . old | old . last] over the cluster's four columns
  cluster_gram(col, x.rows(), gram);
  // The complex inner products of the pairs' columns (u, v), as in align_clusters().
  auto complex_product = [&](int a, int b) {
    return cdouble(gram[2 * a][b] + gram[2 * a + 1][b + 1],
                   gram[2 * a][b + 1] - gram[2 * a + 1][b]);
  };
  Eigen::Matrix2cd g, cr;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      g(a, b) = complex_product(a, 2 * b);
      cr(a, b) = complex_product(a, 4 + 2 * b);
    }
  }
  const Eigen::Matrix2cd rc = inverse_2x2(g) * cr;
  const Eigen::Matrix2cd rci = inverse_2x2(rc);
  if (!rc.allFinite() || !rci.allFinite()) return;
  Eigen::Matrix4d t, ti;
  write_real_form(rc, t);
  write_real_form(rci, ti);
  const FourChange change(t, ti);
  for (int k = 0; k < older.count; ++k) {
    change.columns(*older.x[k], c);  // X_old,C <- X_old,C R
    change.rows(*older.w[k], c);     // W_old,C <- R^-1 W_old,C
  }
}

// The common real cluster, two roots in columns c0 and c1, as align_clusters() does it, with
// its 2 x 2 least-squares fit in closed form on the stack.
void align_real_pair(const AlignTargets& older, const MatrixXd& last, Eigen::Index c0,
                     Eigen::Index c1) {
  const MatrixXd& x = *older.x[0];
  const Eigen::Index rows = x.rows();
  const double *o0 = x.col(c0).data(), *o1 = x.col(c1).data();
  const double *l0 = last.col(c0).data(), *l1 = last.col(c1).data();
  double g00 = 0.0, g01 = 0.0, g11 = 0.0, m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
  for (Eigen::Index r = 0; r < rows; ++r) {
    g00 += o0[r] * o0[r];
    g01 += o0[r] * o1[r];
    g11 += o1[r] * o1[r];
    m00 += o0[r] * l0[r];
    m01 += o0[r] * l1[r];
    m10 += o1[r] * l0[r];
    m11 += o1[r] * l1[r];
  }
  // R = G^-1 M with G = old^T old, M = old^T last; then X_old,C R and R^-1 W_old,C.
  const double gd = g00 * g11 - g01 * g01;
  Eigen::Matrix2d r;
  r << (g11 * m00 - g01 * m10) / gd, (g11 * m01 - g01 * m11) / gd, (g00 * m10 - g01 * m00) / gd,
      (g00 * m11 - g01 * m01) / gd;
  const double rd = r(0, 0) * r(1, 1) - r(0, 1) * r(1, 0);
  Eigen::Matrix2d ri;
  ri << r(1, 1) / rd, -r(0, 1) / rd, -r(1, 0) / rd, r(0, 0) / rd;
  if (!r.allFinite() || !ri.allFinite()) return;
  for (int k = 0; k < older.count; ++k) {
    transform_two_columns(older.x[k]->col(c0).data(), older.x[k]->col(c1).data(), rows, r(0, 0),
                          r(0, 1), r(1, 0), r(1, 1));
    transform_two_rows(*older.w[k], c0, c1, ri);
  }
}

}  // namespace

void PencilContinuation::align_clusters(const AlignTargets& older) {
  const MatrixXd& x = *older.x[0];
  const Eigen::Index rows = x.rows(), n = x.cols();
  std::vector<Eigen::Index>& cols = scratch_cols_;
  for (const auto& members : clusters_) {
    if (members.size() < 2) continue;
    cols.clear();
    for (const Eigen::Index s : members) {
      cols.push_back(s);
      if (member_[static_cast<std::size_t>(s)] != 0) cols.push_back(s + 1);
    }
    const auto k = static_cast<Eigen::Index>(cols.size());
    if (k == 4 && member_[static_cast<std::size_t>(cols[0])] != 0) {
      const Eigen::Index c[4] = {cols[0], cols[1], cols[2], cols[3]};
      align_pair_of_pairs(older, x_, c);
      continue;
    }
    if (k == 2 && member_[static_cast<std::size_t>(cols[0])] == 0) {
      align_real_pair(older, x_, cols[0], cols[1]);
      continue;
    }
    const int ki = static_cast<int>(k), ri_rows = static_cast<int>(rows);
    // The cluster's old and last columns side by side, then M = old^T [old last] (k x 2k) in
    // one small product: every inner product the least-squares fit needs.
    gather_.resize(rows, 2 * k);
    for (Eigen::Index l = 0; l < k; ++l) {
      gather_.col(l) = x.col(cols[static_cast<std::size_t>(l)]);
      gather_.col(k + l) = x_.col(cols[static_cast<std::size_t>(l)]);
    }
    gram_.resize(k, 2 * k);
    small_dgemm('T', 'N', ki, 2 * ki, ri_rows, 1.0, gather_.data(), ri_rows, gather_.data(),
                ri_rows, 0.0, gram_.data(), ki);
    MatrixXd r(k, k), ri(k, k);
    if (member_[static_cast<std::size_t>(cols[0])] != 0) {
      // Pairs mix as complex numbers do: R complex, in its real form blocks [[p, q], [-q, p]]
      // (a general real R would add the very coupling between a pair and its partner's
      // conjugate that Newton then has to remove: measured, first steps of 2.5e-4 inside the
      // clusters, 4e-7 without). The complex inner products from the real ones of the columns
      // (u, v): conj(u_a + i v_a) (u_b + i v_b) = u_a u_b + v_a v_b + i (u_a v_b - v_a u_b).
      const Eigen::Index m = k / 2;
      MatrixXcd g(m, m), c(m, m);
      for (Eigen::Index a = 0; a < m; ++a) {
        for (Eigen::Index b = 0; b < m; ++b) {
          for (auto [out, off] : {std::pair{&g, Eigen::Index{0}}, std::pair{&c, k}}) {
            const Eigen::Index ua = 2 * a, va = 2 * a + 1, ub = off + 2 * b, vb = off + 2 * b + 1;
            (*out)(a, b) = cdouble(gram_(ua, ub) + gram_(va, vb), gram_(ua, vb) - gram_(va, ub));
          }
        }
      }
      MatrixXcd rc, rci;
      if (m == 2) {  // the common cluster, two near-double pairs: 2 x 2 inverses in closed form
        rc = inverse_2x2(g) * c;
        rci = inverse_2x2(rc);
      } else {
        rc = Eigen::PartialPivLU<MatrixXcd>(g).solve(c);
        rci = Eigen::PartialPivLU<MatrixXcd>(rc).inverse();
      }
      if (!rc.allFinite() || !rci.allFinite()) continue;
      write_real_form(rc, r);
      write_real_form(rci, ri);
    } else {
      r = Eigen::PartialPivLU<MatrixXd>(MatrixXd(gram_.leftCols(k)))
              .solve(MatrixXd(gram_.rightCols(k)));
      ri = Eigen::PartialPivLU<MatrixXd>(r).inverse();
      if (!r.allFinite() || !ri.allFinite()) continue;
    }
    // X_old,C <- X_old,C R from a gathered copy of its columns; W_old,C <- R^-1 W_old,C
    // through a copy of its rows.
    for (int t = 0; t < older.count; ++t) {
      MatrixXd& xt = *older.x[t];
      MatrixXd& wt = *older.w[t];
      gather_.resize(rows, 2 * k);
      for (Eigen::Index l = 0; l < k; ++l)
        gather_.col(l) = xt.col(cols[static_cast<std::size_t>(l)]);
      small_dgemm('N', 'N', ri_rows, ki, ki, 1.0, gather_.data(), ri_rows, r.data(), ki, 0.0,
                  gather_.col(k).data(), ri_rows);
      for (Eigen::Index l = 0; l < k; ++l)
        xt.col(cols[static_cast<std::size_t>(l)]) = gather_.col(k + l);
      gram_.resize(k, n);
      for (Eigen::Index l = 0; l < k; ++l) gram_.row(l) = wt.row(cols[static_cast<std::size_t>(l)]);
      gather_.resize(k, n);
      small_dgemm('N', 'N', ki, static_cast<int>(n), ki, 1.0, ri.data(), ki, gram_.data(), ki, 0.0,
                  gather_.data(), ki);
      for (Eigen::Index l = 0; l < k; ++l)
        wt.row(cols[static_cast<std::size_t>(l)]) = gather_.row(l);
    }
  }
}

// F from the off-diagonal blocks of E (see the top of this file); returns max |F|. Blocks i
// and j share their divisors up to sign and conjugation (|lambda_i - lambda_j| and
// |conj(lambda_i) - lambda_j| are symmetric in i and j), so each unordered pair of blocks
// takes one real division for all of its (at most four) denominators: the divisions were most
// of this function's time.
double PencilContinuation::newton_correction() {
  const Eigen::Index n = x_.cols();
  f_.setZero(n, n);
  double largest = 0.0;  // of every entry written; the others are zero
  auto put = [&](Eigen::Index r, Eigen::Index c, double v) {
    f_(r, c) = v;
    if (!(std::abs(v) <= largest)) largest = std::abs(v);  // NaN propagates as "largest"
  };
  const std::size_t nb = block_.size();
  for (std::size_t bi = 0; bi < nb; ++bi) {
    const Eigen::Index si = block_[bi];
    const bool pi = member_[static_cast<std::size_t>(si)] != 0;
    const cdouble li = values_(si);
    const int ci = cluster_[static_cast<std::size_t>(si)];
    for (std::size_t bj = bi + 1; bj < nb; ++bj) {
      const Eigen::Index sj = block_[bj];
      const bool pj = member_[static_cast<std::size_t>(sj)] != 0;
      const cdouble lj = values_(sj);
      const bool same_cluster = ci >= 0 && ci == cluster_[static_cast<std::size_t>(sj)];
      if (!pi && !pj) {
        if (same_cluster) continue;
        const double inv = 1.0 / (li.real() - lj.real());
        put(si, sj, -e_(si, sj) * inv);
        put(sj, si, e_(sj, si) * inv);
      } else if (pi != pj) {
        // One pair (p, with its block) and one real root (r): the 1 x 2 and 2 x 1 blocks
        // between them share the divisor |lambda_p - mu_r|^2.
        const Eigen::Index sp = pi ? si : sj, sr = pi ? sj : si;
        const cdouble lp = pi ? li : lj;
        const double mu = pi ? lj.real() : li.real();
        const double a = lp.real() - mu, b = lp.imag(), inv = 1.0 / (a * a + b * b);
        // pair row block (sp, sr): F = -(D_p - mu I)^-1 N
        const double n0 = e_(sp, sr), n1 = e_(sp + 1, sr);
        put(sp, sr, -inv * (a * n0 - b * n1));
        put(sp + 1, sr, -inv * (b * n0 + a * n1));
        // real row block (sr, sp): F = -N (mu I - D_p)^-1, with mu - Re lambda_p = -a
        const double m0 = e_(sr, sp), m1 = e_(sr, sp + 1);
        put(sr, sp, inv * (m0 * a + m1 * b));
        put(sr, sp + 1, inv * (m1 * a - m0 * b));
      } else {
        // Two pairs: divisors lambda_i - lambda_j (the commuting parts; its negative for the
        // block (j, i)) and conj(lambda_i) - lambda_j (the anticommuting parts; for (j, i)
        // conj(lambda_j) - lambda_i = -conj of it).
        const cdouble plus_d = li - lj, minus_d = std::conj(li) - lj;
        const double np = std::norm(plus_d), nm = std::norm(minus_d);
        const double inv = 1.0 / (np * nm);
        const double ip = nm * inv, im = np * inv;  // 1 / |plus_d|^2, 1 / |minus_d|^2
        auto block = [&](Eigen::Index r, Eigen::Index c, cdouble pd, cdouble md) {
          const double n00 = e_(r, c), n01 = e_(r, c + 1), n10 = e_(r + 1, c),
                       n11 = e_(r + 1, c + 1);
          // Within a cluster the commuting part is left alone: diagonalise_clusters() has
          // made it zero up to rounding, and the gap would only amplify that rounding.
          const cdouble plus =
              same_cluster ? cdouble(0.0)
                           : cdouble(-0.5 * (n00 + n11), -0.5 * (n01 - n10)) * std::conj(pd) * ip;
          const cdouble minus =
              cdouble(-0.5 * (n00 - n11), -0.5 * (n01 + n10)) * std::conj(md) * im;
          put(r, c, plus.real() + minus.real());
          put(r, c + 1, plus.imag() + minus.imag());
          put(r + 1, c, -plus.imag() + minus.imag());
          put(r + 1, c + 1, plus.real() - minus.real());
        };
        block(si, sj, plus_d, minus_d);
        block(sj, si, -plus_d, -std::conj(minus_d));
      }
    }
  }
  return largest;
}

// Each block's columns scaled to unit Frobenius norm (a real scalar keeps the canonical form).
// W's rows are scaled in one pass down its columns rather than row by row (a row of a
// column-major matrix is a strided walk through all of it).
void PencilContinuation::normalise_columns(bool measured) {
  row_scale_.setOnes(x_.cols());
  for (std::size_t k = 0; k < block_.size(); ++k) {
    const Eigen::Index s = block_[k];
    const Eigen::Index m = member_[static_cast<std::size_t>(s)] == 0 ? 1 : 2;
    const double norm = measured ? block_norms_[k] : x_.middleCols(s, m).norm();
    if (!(norm > 0.0)) continue;
    x_.middleCols(s, m) /= norm;
    row_scale_.segment(s, m).setConstant(norm);
  }
  w_.array().colwise() *= row_scale_.array();
}

// With P = A X and Q = B X current: R = P D + Q per block (D the block's 1 x 1 or canonical
// 2 x 2, written out: no temporaries). Each block's ||X_b|| is kept for normalise_columns().
void PencilContinuation::measure_residual(double na, double nb) {
  residual_ = 0.0;
  block_norms_.resize(block_.size());
  const Eigen::Index rows = p_.rows();
  for (std::size_t k = 0; k < block_.size(); ++k) {
    const Eigen::Index s = block_[k];
    const cdouble l = values_(s);
    double r2 = 0.0, x2 = 0.0;
    if (member_[static_cast<std::size_t>(s)] == 0) {
      const double* p = p_.col(s).data();
      const double* q = q_.col(s).data();
      const double* x = x_.col(s).data();
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double v = p[i] * l.real() + q[i];
        r2 += v * v;
        x2 += x[i] * x[i];
      }
    } else {
      const double al = l.real(), be = l.imag();
      const double *p0 = p_.col(s).data(), *p1 = p_.col(s + 1).data();
      const double *q0 = q_.col(s).data(), *q1 = q_.col(s + 1).data();
      const double *x0 = x_.col(s).data(), *x1 = x_.col(s + 1).data();
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double v0 = al * p0[i] - be * p1[i] + q0[i];
        const double v1 = be * p0[i] + al * p1[i] + q1[i];
        r2 += v0 * v0 + v1 * v1;
        x2 += x0[i] * x0[i] + x1[i] * x1[i];
      }
    }
    const double xn = std::sqrt(x2);
    block_norms_[k] = xn;
    const double denom = (std::sqrt(std::norm(l)) * na + nb) * xn;  // |l| without a hypot
    const double r = std::sqrt(r2);
    const double rel = denom > 0.0 ? r / denom : r;
    if (!(rel <= residual_)) residual_ = rel;
  }
}

ContinuationStatus PencilContinuation::compute(const MatrixXd& a, const MatrixXd& b,
                                               double extrapolate, double earlier_step) {
  if (status_ == ContinuationStatus::not_started) {
    throw std::logic_error("PencilContinuation::compute before start()");
  }
  const Eigen::Index n = x_.cols();
  if (a.rows() != n || a.cols() != n || b.rows() != n || b.cols() != n) {
    throw std::invalid_argument("PencilContinuation::compute: pencil of another order");
  }
  // The solution held is the last converged one; with older ones too, a prediction.
  const bool resumed = status_ == ContinuationStatus::converged;
  status_ = ContinuationStatus::not_converged;
  bool ok = false;
  int steps = 0;
  // The last solution, with its pattern of pairs and real roots (a step may split a pair or
  // merge two real roots).
  x_last_ = x_;
  w_last_ = w_;
  member_last_ = member_;
  block_last_ = block_;
  values_last_ = values_;
  auto back_to_last = [&] {
    x_ = x_last_;
    w_ = w_last_;
    member_ = member_last_;
    block_ = block_last_;
    values_ = values_last_;
    structure_changed_ = false;
  };
  structure_changed_ = false;
  const bool aligned = resumed && extrapolate != 0.0 && have_previous_;
  if (aligned) {
    align_previous_clusters();
    predict(extrapolate, earlier_step);
    ok = newton(a, b);
    steps = iterations_;
    // Near a point where two roots meet the trajectory bends faster than a secant follows
    // (measured: most failures at low speed were the first step from the secant): the
    // last solution itself is the better start, and far cheaper than a new QZ.
    if (!ok) back_to_last();
  }
  if (!ok) {
    ok = newton(a, b);
    steps += iterations_;
  }
  iterations_ = steps;
  if (!ok) {
    back_to_last();  // the last good solution, for a restart decision by the caller
    return status_;
  }
  normalise_columns(true);  // newton() measured the residual of this very X last
  // Older solutions are only a prediction's points while their columns mean what this one's
  // do: after a pair split or a merge the sweep goes on from this solution alone.
  const bool keep_history = resumed && !structure_changed_;
  have_earlier_ = have_previous_ && keep_history;
  if (have_earlier_) {
    x_earlier_.swap(x_previous_);
    w_earlier_.swap(w_previous_);
  }
  earlier_in_previous_basis_ = have_earlier_ && aligned;
  x_previous_.swap(x_last_);  // x_last_ is written afresh by the next compute()
  w_previous_.swap(w_last_);
  have_previous_ = keep_history;
  status_ = ContinuationStatus::converged;
  return status_;
}

// X and W at parameter t = r (the last solution at 0, the previous one at -1, the earlier one
// at -1 - q) extrapolated through the last two solutions (a secant) or, with q > 0 and an
// earlier solution held, through all three (a parabola: Lagrange's weights), whose error is
// third order in the step against the secant's second.
void PencilContinuation::predict(double r, double q) {
  if (have_earlier_ && q > 0.0) {
    const double l0 = (r + 1.0) * (r + 1.0 + q) / (1.0 + q), l1 = -r * (r + 1.0 + q) / q,
                 l2 = r * (r + 1.0) / ((1.0 + q) * q);
    x_ = l0 * x_ + l1 * x_previous_ + l2 * x_earlier_;
    w_ = l0 * w_ + l1 * w_previous_ + l2 * w_earlier_;
  } else {
    x_ += r * (x_ - x_previous_);
    w_ += r * (w_ - w_previous_);
  }
}

// Newton steps from the held X and W (see the top of the header); true when every root's
// residual is at the tolerance. iterations_ counts the steps taken.
bool PencilContinuation::newton(const MatrixXd& a, const MatrixXd& b) {
  const double na = a.norm(), nb = b.norm();
  double previous = INFINITY, last_step = INFINITY;
  for (iterations_ = 1; iterations_ <= max_iterations_; ++iterations_) {
    multiply_into(a, x_, p_);
    multiply_into(b, x_, q_);
    // After a small step the remaining error is about its square: check the residual
    // before paying for another full step.
    if (last_step < 1e-4 && !unseparated_) {
      measure_residual(na, nb);
      if (residual_ <= residual_tolerance_) return true;
    }
    multiply_into(p_, w_, tmp_, -1.0);
    tmp_.diagonal().array() += 1.0;
    const double off_inverse = tmp_.cwiseAbs().maxCoeff();
    if (!std::isfinite(off_inverse)) return false;
    if (off_inverse < 0.25) {  // Newton-Schulz converges: W += W (I - P W)
      e_ = w_;
      multiply_into(e_, tmp_, w_, 1.0, 1.0);
    } else {  // too far for it (A's own scale can differ much from the pencil's): factor
      lu_.compute(p_);
      w_ = lu_.inverse();
      if (!w_.allFinite()) return false;
    }
    multiply_into(w_, q_, e_, -1.0);
    // A first iterate's errors can be larger than a pair's imaginary part or a near-double
    // real root's gap, and make the block's roots real, or complex, for a step: a pair splits
    // and two real roots merge only once the steps are small, so that the block is the
    // pencil's (a split on the first step from a prediction, of pairs 2e-6 off the real axis,
    // flip-flopped for eight steps per speed over 80-90 ft/s: measured), or for a pair that
    // was a real double root made complex by rounding (split_pair).
    steps_small_ = last_step < 1e-6;
    if (!canonical_blocks()) return false;
    find_clusters();
    if (!diagonalise_clusters() || !canonical_blocks(true)) return false;
    const double step = newton_correction();
    if (!(step < 0.5)) return false;
    // At rounding level, or no longer shrinking there: P and Q are those of X.
    if (!unseparated_ &&
        ((step < 1e-11 && off_inverse < 1e-11) || (step < 1e-9 && step > 0.1 * previous))) {
      multiply_into(a, x_, p_);  // the blocks' changes of basis moved X since P and Q
      multiply_into(b, x_, q_);
      measure_residual(na, nb);
      return residual_ <= residual_tolerance_;
    }
    previous = last_step = step;
    multiply_into(x_, f_, tmp_);  // X <- X (I + F), W <- (I - F) W
    x_ += tmp_;
    multiply_into(f_, w_, tmp_);
    w_ -= tmp_;
  }
  return false;
}

}  // namespace dynalist::numeric
