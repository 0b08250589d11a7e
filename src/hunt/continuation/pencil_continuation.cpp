// The continuation's iteration: seeds, predictions and Newton's steps (pencil_continuation.hpp);
// the steps on groups of roots are in root_groups.cpp.
#include "hunt/continuation/pencil_continuation.hpp"

#include <cmath>
#include <stdexcept>

namespace dynalist::hunt {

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

bool PencilContinuation::start(const MatrixXd& a, const MatrixXd& b) {
  status_ = ContinuationStatus::not_started;
  if (a.rows() != a.cols() || b.rows() != a.rows() || b.cols() != a.rows()) {
    throw std::invalid_argument("PencilContinuation::start: A and B differ in order");
  }
  if (a.rows() == 0) return false;
  lu_.compute(a);
  if (!(lu_.rcond() > 1e-13)) return false;
  // (lambda A + B) x = 0  <=>  -A^-1 B x = lambda x
  const Eigen::EigenSolver<MatrixXd> es(MatrixXd(-lu_.solve(b)));
  if (es.info() != Eigen::Success) return false;
  x_ = es.pseudoEigenvectors();  // LAPACK's packing, a pair's positive member first
  values_ = es.eigenvalues();
  member_.assign(static_cast<std::size_t>(values_.size()), 0);
  for (Eigen::Index j = 0; j + 1 < values_.size(); ++j) {
    if (values_(j).imag() == 0.0) continue;
    member_[j] = 1;
    member_[j + 1] = -1;
    ++j;
  }
  return values_.allFinite() && seed();
}

bool PencilContinuation::start(const numeric::RealGeneralizedEigenSolver& qz) {
  status_ = ContinuationStatus::not_started;
  if (qz.status() != numeric::EigenStatus::ok) {
    throw std::logic_error("PencilContinuation::start: QZ not solved");
  }
  if (qz.infinite_count() > 0) return false;
  x_ = qz.packed_eigenvectors();
  values_ = qz.eigenvalues();
  member_.clear();
  for (int j = 0; j < qz.size(); ++j) member_.push_back(qz.pair_member(j));
  return seed();
}

bool PencilContinuation::seed() {
  if (!x_.allFinite()) return false;
  normalise_columns();
  group_start_.assign(1, 0);  // no groups until the first Newton step
  grouped_.clear();
  have_previous_ = have_earlier_ = false;
  seeded_ = true;
  iterations_ = 0;
  residual_ = 0.0;
  status_ = ContinuationStatus::converged;
  return true;
}

MatrixXcd PencilContinuation::eigenvectors() const {
  MatrixXcd out(x_.rows(), x_.cols());
  for (Eigen::Index j = 0; j < x_.cols(); ++j) {
    if (member_[j] == 1) {
      out.col(j).real() = x_.col(j);
      out.col(j).imag() = x_.col(j + 1);
      out.col(j + 1) = out.col(j).conjugate();
      ++j;
    } else {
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
  for (MatrixXd* x : {&x_, &x_previous_, &x_earlier_}) {
    if ((x == &x_previous_ && !have_previous_) || (x == &x_earlier_ && !have_earlier_)) continue;
    changed_rows_.noalias() = s * x->middleRows(first, m);
    x->middleRows(first, m) = changed_rows_;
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
  const bool resumed = status_ == ContinuationStatus::converged;
  status_ = ContinuationStatus::not_converged;
  x_last_ = x_;
  values_last_ = values_;
  member_last_ = member_;
  auto back_to_last = [&] {
    x_ = x_last_;
    values_ = values_last_;
    member_ = member_last_;
    structure_changed_ = false;
  };
  structure_changed_ = false;
  bool ok = false;
  int steps = 0;
  if (resumed && extrapolate != 0.0 && have_previous_) {
    align(x_previous_);
    if (have_earlier_) align(x_earlier_);
    predict(extrapolate, earlier_step);
    ok = newton(a, b);
    steps = iterations_;
    // Near a point where two roots meet the path bends faster than a prediction follows:
    // the last solution itself is then the better start, and far cheaper than a new QZ.
    if (!ok) back_to_last();
  }
  if (!ok) {
    ok = newton(a, b);
    steps += iterations_;
  }
  iterations_ = steps;
  if (!ok) {
    back_to_last();
    return status_;
  }
  normalise_columns();
  // The older solutions serve the prediction only while their columns mean what this one's
  // do: not across a change of packing, and a seed is no point of the path.
  const bool keep_history = resumed && !seeded_ && !structure_changed_;
  seeded_ = false;
  have_earlier_ = keep_history && have_previous_;
  if (have_earlier_) x_earlier_.swap(x_previous_);
  x_previous_.swap(x_last_);
  have_previous_ = keep_history;
  status_ = ContinuationStatus::converged;
  return status_;
}

// X at parameter t = r (the last solution at 0, the previous one at -1, the earlier one at
// -1 - q): a secant through the last two solutions or, with q > 0 and an earlier solution
// held, a parabola through all three (Lagrange's weights), third order in the step.
void PencilContinuation::predict(double r, double q) {
  if (have_earlier_ && q > 0.0) {
    const double l0 = (r + 1.0) * (r + 1.0 + q) / (1.0 + q), l1 = -r * (r + 1.0 + q) / q,
                 l2 = r * (r + 1.0) / ((1.0 + q) * q);
    x_ = l0 * x_ + l1 * x_previous_ + l2 * x_earlier_;
  } else {
    x_ += r * (x_ - x_previous_);
  }
}

// Newton steps from the held X (see the header); true when every root's residual is at the
// tolerance. iterations_ counts the steps.
bool PencilContinuation::newton(const MatrixXd& a, const MatrixXd& b) {
  const double na = a.norm(), nb = b.norm();
  double previous = INFINITY, last_step = INFINITY;
  deferred_ = false;
  for (iterations_ = 1; iterations_ <= max_iterations_; ++iterations_) {
    p_.noalias() = a * x_;
    q_.noalias() = b * x_;
    // After a small step the remaining error is about its square: check the residual before
    // paying for another step.
    if (last_step < 1e-4 && !deferred_) {
      measure_residual(na, nb);
      if (residual_ <= residual_tolerance_) return true;
    }
    lu_.compute(p_);
    e_.noalias() = lu_.solve(q_);
    e_ = -e_;
    if (!e_.allFinite()) return false;
    steps_small_ = last_step < 1e-6;
    deferred_ = false;
    form_groups();
    for (std::size_t g = 0; g < group_count(); ++g) {
      if (!diagonalise(group(g))) return false;
    }
    const double step = correction();
    if (!(step < 0.5)) return false;
    // At rounding level, or no longer shrinking there.
    if (!deferred_ && (step < 1e-11 || (step < 1e-9 && step > 0.1 * previous))) {
      p_.noalias() = a * x_;  // the groups' changes of basis moved X since P and Q
      q_.noalias() = b * x_;
      measure_residual(na, nb);
      return residual_ <= residual_tolerance_;
    }
    previous = last_step = step;
    product_.noalias() = x_ * f_;
    x_ += product_;
  }
  return false;
}

// With P = A X and Q = B X current: per root ||P_b D_b + Q_b|| with D_b its canonical block,
// which is ||(lambda A + B) x|| for x = u + i v, over (|lambda| ||A|| + ||B||) ||x||.
void PencilContinuation::measure_residual(double norm_a, double norm_b) {
  residual_ = 0.0;
  for (const Block& b : blocks()) {
    const cdouble l = values_(b.column);
    const Eigen::Matrix2d d{{l.real(), l.imag()}, {-l.imag(), l.real()}};
    const Eigen::Index w = b.width();
    const double r =
        (p_.middleCols(b.column, w).lazyProduct(d.topLeftCorner(w, w)) + q_.middleCols(b.column, w))
            .norm();
    const double denom =
        (std::sqrt(std::norm(l)) * norm_a + norm_b) * x_.middleCols(b.column, w).norm();
    const double rel = denom > 0.0 ? r / denom : r;
    if (!(rel <= residual_)) residual_ = rel;  // NaN propagates
  }
}

// Each root's columns scaled to unit Frobenius norm (a real scale keeps the canonical block).
void PencilContinuation::normalise_columns() {
  for (const Block& b : blocks()) {
    auto columns = x_.middleCols(b.column, b.width());
    const double norm = columns.norm();
    if (norm > 0.0) columns /= norm;
  }
}

}  // namespace dynalist::hunt
