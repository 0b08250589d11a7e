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

#include <cmath>
#include <stdexcept>

namespace dynalist::numeric {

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
  block_.clear();
  for (int j = 0; j < n; ++j) {
    member_[static_cast<std::size_t>(j)] = qz.pair_member(j);
    if (qz.pair_member(j) >= 0) block_.push_back(j);
  }
  p_.noalias() = a * x_;
  Eigen::PartialPivLU<MatrixXd> lu(p_);
  w_ = lu.inverse();
  if (!w_.allFinite()) return false;
  q_.setZero(n, n);
  normalise_columns();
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
  tmp_.noalias() = s * x_.middleRows(first, m);
  x_.middleRows(first, m) = tmp_;
  tmp_.noalias() = w_.middleCols(first, m) * s.transpose();
  w_.middleCols(first, m) = tmp_;
}

// Brings every diagonal block of E back to canonical form by a change of the block's
// columns (T: X <- X T, W <- T^-1 W, E <- T^-1 E T) and reads the eigenvalues off.
bool PencilContinuation::canonical_blocks() {
  const Eigen::Index n = x_.cols();
  values_.resize(n);
  for (const Eigen::Index s : block_) {
    if (member_[static_cast<std::size_t>(s)] == 0) {
      values_(s) = cdouble(e_(s, s), 0.0);
      continue;
    }
    const double g00 = e_(s, s), g01 = e_(s, s + 1), g10 = e_(s + 1, s), g11 = e_(s + 1, s + 1);
    const double alpha = 0.5 * (g00 + g11), d = 0.5 * (g00 - g11);
    const double beta2 = -(d * d + g01 * g10);
    if (!(beta2 > 0.0)) return false;  // the pair has become two real roots
    const cdouble lambda(alpha, std::sqrt(beta2));
    // An eigenvector g of the block for lambda, scaled so that (1, i)^H g = 2: then T = I
    // for a block that is canonical already.
    cdouble g0 = g01, g1 = lambda - g00;
    const cdouble h0 = lambda - g11, h1 = g10;
    if (std::norm(h0) + std::norm(h1) > std::norm(g0) + std::norm(g1)) g0 = h0, g1 = h1;
    const cdouble c = g0 - cdouble(0.0, 1.0) * g1;
    if (!(std::abs(c) > 0.0)) return false;
    g0 *= 2.0 / c;
    g1 *= 2.0 / c;
    Eigen::Matrix2d t;
    t << g0.real(), g0.imag(), g1.real(), g1.imag();
    const double det = t.determinant();
    if (!(std::abs(det) > 1e-8)) return false;
    const Eigen::Matrix2d ti = t.inverse();
    x_.middleCols(s, 2) = (x_.middleCols(s, 2) * t).eval();
    p_.middleCols(s, 2) = (p_.middleCols(s, 2) * t).eval();
    q_.middleCols(s, 2) = (q_.middleCols(s, 2) * t).eval();
    e_.middleCols(s, 2) = (e_.middleCols(s, 2) * t).eval();
    w_.middleRows(s, 2) = (ti * w_.middleRows(s, 2)).eval();
    e_.middleRows(s, 2) = (ti * e_.middleRows(s, 2)).eval();
    e_(s, s) = e_(s + 1, s + 1) = lambda.real();
    e_(s, s + 1) = lambda.imag();
    e_(s + 1, s) = -lambda.imag();
    values_(s) = lambda;
    values_(s + 1) = std::conj(lambda);
  }
  return true;
}

// F from the off-diagonal blocks of E (see the top of this file); returns max |F|.
double PencilContinuation::newton_correction() {
  const Eigen::Index n = x_.cols();
  f_.setZero(n, n);
  double largest = 0.0;
  for (const Eigen::Index si : block_) {
    const bool pi = member_[static_cast<std::size_t>(si)] != 0;
    const cdouble li = values_(si);
    for (const Eigen::Index sj : block_) {
      if (si == sj) continue;
      const bool pj = member_[static_cast<std::size_t>(sj)] != 0;
      const cdouble lj = values_(sj);
      if (!pi && !pj) {
        f_(si, sj) = -e_(si, sj) / (li.real() - lj.real());
      } else if (pi && !pj) {
        const double a = li.real() - lj.real(), b = li.imag(), inv = 1.0 / (a * a + b * b);
        const double n0 = e_(si, sj), n1 = e_(si + 1, sj);
        f_(si, sj) = -inv * (a * n0 - b * n1);
        f_(si + 1, sj) = -inv * (b * n0 + a * n1);
      } else if (!pi && pj) {
        const double a = li.real() - lj.real(), b = lj.imag(), inv = 1.0 / (a * a + b * b);
        const double n0 = e_(si, sj), n1 = e_(si, sj + 1);
        f_(si, sj) = -inv * (n0 * a - n1 * b);
        f_(si, sj + 1) = -inv * (n0 * b + n1 * a);
      } else {
        const double n00 = e_(si, sj), n01 = e_(si, sj + 1), n10 = e_(si + 1, sj),
                     n11 = e_(si + 1, sj + 1);
        const cdouble plus = -0.5 * cdouble(n00 + n11, n01 - n10) / (li - lj);
        const cdouble minus = -0.5 * cdouble(n00 - n11, n01 + n10) / (std::conj(li) - lj);
        f_(si, sj) = plus.real() + minus.real();
        f_(si, sj + 1) = plus.imag() + minus.imag();
        f_(si + 1, sj) = -plus.imag() + minus.imag();
        f_(si + 1, sj + 1) = plus.real() - minus.real();
      }
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double v = std::abs(f_(i, j));
      if (!(v <= largest)) largest = v;  // NaN propagates as "largest"
    }
  }
  return largest;
}

// Each block's columns scaled to unit Frobenius norm (a real scalar keeps the canonical form).
void PencilContinuation::normalise_columns() {
  for (const Eigen::Index s : block_) {
    const Eigen::Index m = member_[static_cast<std::size_t>(s)] == 0 ? 1 : 2;
    const double norm = x_.middleCols(s, m).norm();
    if (!(norm > 0.0)) continue;
    x_.middleCols(s, m) /= norm;
    p_.middleCols(s, m) /= norm;
    q_.middleCols(s, m) /= norm;
    w_.middleRows(s, m) *= norm;
  }
}

// With P = A X and Q = B X current: R = P D + Q per block.
void PencilContinuation::measure_residual(const MatrixXd& a, const MatrixXd& b) {
  const double na = a.norm(), nb = b.norm();
  residual_ = 0.0;
  for (const Eigen::Index s : block_) {
    const cdouble l = values_(s);
    double r = 0.0;
    if (member_[static_cast<std::size_t>(s)] == 0) {
      r = (p_.col(s) * l.real() + q_.col(s)).norm();
    } else {
      Eigen::Matrix2d d;
      d << l.real(), l.imag(), -l.imag(), l.real();
      r = (p_.middleCols(s, 2) * d + q_.middleCols(s, 2)).norm();
    }
    const Eigen::Index m = member_[static_cast<std::size_t>(s)] == 0 ? 1 : 2;
    const double denom = (std::abs(l) * na + nb) * x_.middleCols(s, m).norm();
    const double rel = denom > 0.0 ? r / denom : r;
    if (!(rel <= residual_)) residual_ = rel;
  }
}

ContinuationStatus PencilContinuation::compute(const MatrixXd& a, const MatrixXd& b) {
  if (status_ == ContinuationStatus::not_started) {
    throw std::logic_error("PencilContinuation::compute before start()");
  }
  const Eigen::Index n = x_.cols();
  if (a.rows() != n || a.cols() != n || b.rows() != n || b.cols() != n) {
    throw std::invalid_argument("PencilContinuation::compute: pencil of another order");
  }
  status_ = ContinuationStatus::not_converged;
  double previous = INFINITY;
  bool done = false;
  for (iterations_ = 1; iterations_ <= max_iterations_; ++iterations_) {
    p_.noalias() = a * x_;
    q_.noalias() = b * x_;
    tmp_.noalias() = -p_ * w_;
    tmp_.diagonal().array() += 1.0;
    const double off_inverse = tmp_.cwiseAbs().maxCoeff();
    if (!(off_inverse < 0.5)) return status_;
    e_.noalias() = w_ * tmp_;
    w_ += e_;
    e_.noalias() = -w_ * q_;
    if (!canonical_blocks()) return status_;
    const double step = newton_correction();
    if (!(step < 0.5)) return status_;
    // Converged: the correction is at rounding level, or it stopped shrinking there.
    if ((step < 1e-13 && off_inverse < 1e-13) || (step < 1e-10 && step > 0.1 * previous)) {
      done = true;
      break;
    }
    previous = step;
    tmp_.noalias() = x_ * f_;
    x_ += tmp_;
    tmp_.noalias() = f_ * w_;
    w_ -= tmp_;
  }
  if (!done) return status_;
  normalise_columns();
  measure_residual(a, b);
  if (!(residual_ <= residual_tolerance_)) return status_;
  status_ = ContinuationStatus::converged;
  return status_;
}

}  // namespace dynalist::numeric
