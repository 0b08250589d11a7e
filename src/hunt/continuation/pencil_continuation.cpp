// Newton continuation of a real pencil's eigendecomposition: see pencil_continuation.hpp.
//
// The Sylvester equations of one Newton step, D_i F_ij - F_ij D_j = -E_ij, are solved in the
// complex eigenbasis of the blocks: D = S diag(lambda, conj lambda) S^-1 with S = [[1, 1],
// [i, -i]] for a pair's block (S = 1 for a real root's), so G = S_i^-1 F_ij S_j has the entries
// G_ab = -(S_i^-1 E_ij S_j)_ab / (lambda_a - lambda_b). F is real: its columns of block j are
// the real and imaginary parts of F_ij S_j's column for lambda_j, S_i G_ij's column.
#include "hunt/continuation/pencil_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dynalist::hunt {

namespace {

constexpr cdouble imaginary_unit(0.0, 1.0);

// Column s of m as the complex vector it stands for: u + i v for a pair (columns s, s + 1),
// u for a real root.
VectorXcd complex_column(const MatrixXd& m, Eigen::Index s, bool pair) {
  VectorXcd c = m.col(s).cast<cdouble>();
  if (pair) c.imag() = m.col(s + 1);
  return c;
}

// A root's block of E in canonical form: lambda, or [[alpha, beta], [-beta, alpha]].
MatrixXd canonical_block(cdouble lambda, bool pair) {
  if (!pair) return MatrixXd::Constant(1, 1, lambda.real());
  MatrixXd d(2, 2);
  d << lambda.real(), lambda.imag(), -lambda.imag(), lambda.real();
  return d;
}

// The real eigendecomposition m T = T D in LAPACK's packing (Eigen's pseudo-eigenvectors):
// T's columns, each root's eigenvalue (a pair's positive member first) and the packing.
template <class M>
struct RealEigen {
  M vectors;
  typename Eigen::EigenSolver<M>::EigenvalueType values;
  std::vector<int> member;
};

template <class M>
bool real_eigen(const M& m, RealEigen<M>& out) {
  const Eigen::EigenSolver<M> es(m);
  if (es.info() != Eigen::Success) return false;
  out.vectors = es.pseudoEigenvectors();
  out.values = es.eigenvalues();
  out.member.assign(static_cast<std::size_t>(out.values.size()), 0);
  for (Eigen::Index j = 0; j + 1 < out.values.size(); ++j) {
    if (out.values(j).imag() == 0.0) continue;
    out.member[j] = 1;
    out.member[j + 1] = -1;
    ++j;
  }
  return out.vectors.allFinite() && out.values.allFinite();
}

// 1 / d without the library's complex division (__divdc3, which recovers infinities): a
// zero d gives infinities, which the caller's finiteness check catches.
cdouble reciprocal(cdouble d) {
  return std::conj(d) / std::norm(d);
}

bool within(cdouble a, cdouble b, double gap) {
  return std::norm(a - b) <= gap * gap * std::max(std::norm(a), std::norm(b));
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

bool PencilContinuation::start(const MatrixXd& a, const MatrixXd& b) {
  status_ = ContinuationStatus::not_started;
  if (a.rows() != a.cols() || b.rows() != a.rows() || b.cols() != a.rows()) {
    throw std::invalid_argument("PencilContinuation::start: A and B differ in order");
  }
  if (a.rows() == 0) return false;
  lu_.compute(a);
  if (!(lu_.rcond() > 1e-13)) return false;
  RealEigen<MatrixXd> seed_solution;  // (lambda A + B) x = 0  <=>  -A^-1 B x = lambda x
  if (!real_eigen(MatrixXd(-lu_.solve(b)), seed_solution)) return false;
  x_ = std::move(seed_solution.vectors);
  values_ = std::move(seed_solution.values);
  member_ = std::move(seed_solution.member);
  return seed();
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
  groups_.clear();
  have_previous_ = have_earlier_ = false;
  seeded_ = true;
  iterations_ = 0;
  residual_ = 0.0;
  status_ = ContinuationStatus::converged;
  return true;
}

std::vector<PencilContinuation::Block> PencilContinuation::blocks() const {
  std::vector<Block> out;
  for (std::size_t j = 0; j < member_.size(); ++j) {
    if (member_[j] >= 0) out.push_back({static_cast<Eigen::Index>(j), member_[j] == 1});
  }
  return out;
}

std::vector<Eigen::Index> PencilContinuation::columns(const std::vector<Block>& group) {
  std::vector<Eigen::Index> cols;
  for (const Block& b : group) {
    for (Eigen::Index c = 0; c < b.width(); ++c) cols.push_back(b.column + c);
  }
  return cols;
}

// The groups' changes of basis, m(:, cols) <- m(:, cols) t and m(rows, :) <- t m(rows, :),
// through a copy of the few columns (rows) in the work space: no allocation per group.
Eigen::Map<MatrixXd> PencilContinuation::work(Eigen::Index rows, Eigen::Index cols,
                                              std::size_t slot) {
  const auto size = static_cast<std::size_t>(std::max(x_.rows(), rows) * max_group);
  if (work_.size() < 2 * size) work_.resize(2 * size);
  return Eigen::Map<MatrixXd>(work_.data() + slot * size, rows, cols);
}

Eigen::Map<MatrixXd> PencilContinuation::gathered(const MatrixXd& m,
                                                  const std::vector<Eigen::Index>& cols,
                                                  std::size_t slot) {
  auto out = work(m.rows(), static_cast<Eigen::Index>(cols.size()), slot);
  for (Eigen::Index i = 0; i < out.cols(); ++i) out.col(i) = m.col(cols[i]);
  return out;
}

void PencilContinuation::transform_columns(MatrixXd& m, const std::vector<Eigen::Index>& cols,
                                           const GroupMatrix<double>& t) {
  const auto old = gathered(m, cols);
  for (Eigen::Index i = 0; i < old.cols(); ++i) m.col(cols[i]).noalias() = old * t.col(i);
}

void PencilContinuation::transform_rows(MatrixXd& m, const std::vector<Eigen::Index>& rows,
                                        const GroupMatrix<double>& t) {
  const auto k = static_cast<Eigen::Index>(rows.size());
  auto old = work(k, m.cols(), 0);
  for (Eigen::Index i = 0; i < k; ++i) old.row(i) = m.row(rows[i]);
  for (Eigen::Index i = 0; i < k; ++i) m.row(rows[i]).noalias() = t.row(i) * old;
}

MatrixXcd PencilContinuation::eigenvectors() const {
  MatrixXcd out(x_.rows(), x_.cols());
  for (const Block& b : blocks()) {
    out.col(b.column) = complex_column(x_, b.column, b.pair);
    if (b.pair) out.col(b.column + 1) = out.col(b.column).conjugate();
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
  x_.middleRows(first, m) = s * x_.middleRows(first, m);
  if (have_previous_) x_previous_.middleRows(first, m) = s * x_previous_.middleRows(first, m);
  if (have_earlier_) x_earlier_.middleRows(first, m) = s * x_earlier_.middleRows(first, m);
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
  MatrixXd x_last = x_;
  const VectorXcd values_last = values_;
  const std::vector<int> member_last = member_;
  auto back_to_last = [&] {
    x_ = x_last;
    values_ = values_last;
    member_ = member_last;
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
  x_previous_ = std::move(x_last);
  have_previous_ = keep_history;
  status_ = ContinuationStatus::converged;
  return status_;
}

// A group of several roots has columns that are a basis of its invariant subspace, chosen anew
// by diagonalise() at every step (for near-double roots, any basis of their plane), so a prediction
// through the solutions would extrapolate that choice rather than the subspace's motion. Each older
// solution's group columns are therefore first fitted to the last solution's by least squares,
// old R ~ last, whose error is second order in the step. Pairs mix as complex numbers do
// (R complex on the columns u + i v): a general real R would add a coupling between a pair and
// its partner's conjugate that Newton would then have to remove.
void PencilContinuation::align(MatrixXd& older) {
  for (const auto& group : groups_) {
    const bool pairs = group.front().pair;
    const bool same_kind =
        std::all_of(group.begin(), group.end(), [&](const Block& b) { return b.pair == pairs; });
    if (!same_kind || group.size() == 1) continue;  // a single root keeps its own scale
    const std::vector<Eigen::Index> cols = columns(group);
    const auto old = gathered(older, cols, 0), last = gathered(x_, cols, 1);
    // The normal equations in complex form, from the real inner products of the columns:
    // conj(u_a + i v_a) (u_b + i v_b) = u_a u_b + v_a v_b + i (u_a v_b - v_a u_b).
    const GroupMatrix<double> oo = old.transpose().lazyProduct(old);
    const GroupMatrix<double> ol = old.transpose().lazyProduct(last);
    const auto m = static_cast<Eigen::Index>(group.size());
    const Eigen::Index w = pairs ? 2 : 1;
    auto complex_gram = [&](const GroupMatrix<double>& g) {
      GroupMatrix<cdouble> c(m, m);
      for (Eigen::Index b = 0; b < m; ++b) {
        for (Eigen::Index a = 0; a < m; ++a) {
          const Eigen::Index u = w * a, v = w * b;
          c(a, b) = pairs ? cdouble(g(u, v) + g(u + 1, v + 1), g(u, v + 1) - g(u + 1, v))
                          : cdouble(g(u, v), 0.0);
        }
      }
      return c;
    };
    const GroupMatrix<cdouble> r = complex_gram(oo).partialPivLu().solve(complex_gram(ol));
    if (!r.allFinite()) continue;
    // R acting on the columns (u, v) as complex numbers do: blocks [[Re, Im], [-Im, Re]].
    GroupMatrix<double> t(w * m, w * m);
    for (Eigen::Index b = 0; b < m; ++b) {
      for (Eigen::Index a = 0; a < m; ++a) {
        const cdouble z = r(a, b);
        if (pairs) {
          t.block(2 * a, 2 * b, 2, 2) << z.real(), z.imag(), -z.imag(), z.real();
        } else {
          t(a, b) = z.real();
        }
      }
    }
    for (Eigen::Index i = 0; i < t.cols(); ++i) older.col(cols[i]).noalias() = old * t.col(i);
  }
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
    for (const auto& group : groups_) {
      if (!diagonalise(group)) return false;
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
    x_ += x_ * f_;
  }
  return false;
}

// Roots of one kind (pairs with pairs, real roots with real roots) whose values are within the
// kind's gap of each other, directly or through others, form a group.
void PencilContinuation::form_groups() {
  const std::vector<Block> all = blocks();
  std::vector<std::size_t> label(all.size());
  std::iota(label.begin(), label.end(), std::size_t{0});
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].pair != all[j].pair || label[i] == label[j]) continue;
      const double gap = all[i].pair ? cluster_gap : real_cluster_gap;
      if (!within(values_(all[i].column), values_(all[j].column), gap)) continue;
      std::replace(label.begin(), label.end(), label[j], label[i]);
    }
  }
  groups_.clear();
  group_of_.assign(member_.size(), -1);
  std::vector<int> group_of_label(all.size(), -1);
  for (std::size_t i = 0; i < all.size(); ++i) {
    int& g = group_of_label[label[i]];
    if (g < 0) {
      g = static_cast<int>(groups_.size());
      groups_.emplace_back();
    }
    groups_[g].push_back(all[i]);
    for (Eigen::Index c = 0; c < all[i].width(); ++c) {
      group_of_[all[i].column + c] = g;
    }
  }
}

// The group's block H of E diagonalised by its real eigendecomposition H T = T D: X and E
// change by T in the group's columns (E <- T^-1 E T). The roots go into the group's columns
// in the solver's order, a pair into two adjacent ones. A change of packing (a pair become two
// real roots, or real roots a pair) waits until the steps are small, unless a pair lies within
// 1e-7 of the real axis (a real double root that rounding presents as a pair): before, it may
// be the iterate's error, not the pencil's.
bool PencilContinuation::diagonalise(const std::vector<Block>& group) {
  std::vector<Eigen::Index> cols;
  std::vector<std::size_t> owner;  // per column of the group: its root in `group`
  bool near_axis = false;
  double scale = 0.0;
  for (std::size_t g = 0; g < group.size(); ++g) {
    const Block& b = group[g];
    const cdouble l = values_(b.column);
    scale = std::max(scale, std::abs(l));
    for (Eigen::Index c = 0; c < b.width(); ++c) {
      cols.push_back(b.column + c);
      owner.push_back(g);
    }
    near_axis = near_axis || (b.pair && std::abs(l.imag()) <= 1e-7 * std::abs(l));
  }
  const std::size_t k = cols.size();
  if (k == 1) {
    values_(cols[0]) = cdouble(e_(cols[0], cols[0]), 0.0);
    return true;
  }
  if (k > max_group) return false;  // not expected of a vehicle: the caller's QZ decides
  GroupMatrix<double> h(k, k);
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t i = 0; i < k; ++i) h(i, j) = e_(cols[i], cols[j]);
  // A double root (two identical trucks) is diagonal to rounding: any basis of its space is
  // an eigenbasis, and rounding alone may make its roots complex. Then each root on its own.
  if (group.size() > 1) {
    const double mean = h.trace() / static_cast<double>(k);
    double coupling = 0.0, spread = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      spread = std::max(spread, std::abs(h(j, j) - mean));
      for (std::size_t i = 0; i < k; ++i) {
        if (owner[i] != owner[j]) coupling = std::max(coupling, std::abs(h(i, j)));
      }
    }
    if (std::max(spread, coupling) <= 1e-10 * scale && coupling <= 1e-13 * scale) {
      return std::all_of(group.begin(), group.end(),
                         [&](const Block& b) { return diagonalise({b}); });
    }
  }
  RealEigen<GroupMatrix<double>> d;
  if (!real_eigen(h, d)) return false;
  bool changed = false;
  for (std::size_t i = 0; i < k; ++i) {
    changed = changed || d.member[i] != member_[cols[i]];
    if (d.member[i] == 1 && cols[i + 1] != cols[i] + 1) return false;  // not adjacent columns
  }
  if (changed && !(steps_small_ || near_axis)) {
    deferred_ = true;
    return true;
  }
  structure_changed_ = structure_changed_ || changed;
  // Each root's vector v scaled so that its components at its own columns are the identity's
  // (e^H v = e^H e, e = e_i or e_i + i e_i+1): then T = I for a block that is canonical
  // already, and a root's columns change continuously from step to step and speed to speed.
  // Where those components are small against v (a cluster's basis turned), to unit norm.
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(k); ++i) {
    const bool pair = d.member[i] == 1;
    auto root = d.vectors.middleCols(i, pair ? 2 : 1);
    const double norm2 = root.squaredNorm(), e2 = pair ? 2.0 : 1.0;
    const cdouble own = pair ? cdouble(root(i, 0) + root(i + 1, 1), root(i, 1) - root(i + 1, 0))
                             : cdouble(root(i, 0), 0.0);
    if (!(norm2 > 0.0)) return false;
    const bool same_packing = d.member[i] == member_[cols[i]];
    if (same_packing && std::norm(own) >= 0.5 * e2 * norm2) {
      const cdouble c = e2 * reciprocal(own);
      if (pair) {
        const Eigen::Matrix2d by_c{{c.real(), c.imag()}, {-c.imag(), c.real()}};
        root = (root * by_c).eval();
      } else {
        root *= c.real();
      }
    } else {
      root /= std::sqrt(norm2);
    }
    if (pair) ++i;
  }
  const GroupMatrix<double> inverse = d.vectors.inverse();
  auto norm1 = [](const GroupMatrix<double>& t) { return t.cwiseAbs().colwise().sum().maxCoeff(); };
  if (!(1.0 / (norm1(d.vectors) * norm1(inverse)) > 1e-12)) return false;  // 1-norm rcond
  transform_columns(x_, cols, d.vectors);
  transform_columns(e_, cols, d.vectors);
  transform_rows(e_, cols, inverse);
  for (std::size_t i = 0; i < k; ++i) {
    member_[cols[i]] = d.member[i];
    values_(cols[i]) = d.values(static_cast<Eigen::Index>(i));
  }
  return true;
}

double PencilContinuation::correction() {
  const std::vector<Block> all = blocks();
  f_.resize(x_.rows(), x_.cols());
  for (const Block& bj : all) {
    const Eigen::Index sj = bj.column;
    const cdouble lj = values_(sj);
    // Row r of E's column for lambda_j's eigenvector, E(r, sj) + i E(r, sj + 1).
    auto e = [&](Eigen::Index r) { return cdouble(e_(r, sj), bj.pair ? e_(r, sj + 1) : 0.0); };
    for (const Block& bi : all) {
      const Eigen::Index si = bi.column;
      if (group_of_[si] == group_of_[sj]) {  // within a group diagonalise() removed the coupling
        f_.block(si, sj, bi.width(), bj.width()).setZero();
        continue;
      }
      const cdouble li = values_(si);
      cdouble f0, f1;  // rows si and si + 1 of F_ij's column for lambda_j
      if (bi.pair) {   // S_i^-1 gives ((e0 - i e1) / 2, (e0 + i e1) / 2), S_i takes G back
        const cdouble e0 = e(si), e1 = e(si + 1);
        const cdouble plus = -0.5 * (e0 - imaginary_unit * e1) * reciprocal(li - lj);
        const cdouble minus = -0.5 * (e0 + imaginary_unit * e1) * reciprocal(std::conj(li) - lj);
        f0 = plus + minus;
        f1 = imaginary_unit * (plus - minus);
      } else {
        f0 = -e(si) * reciprocal(li - lj);
      }
      f_(si, sj) = f0.real();
      if (bj.pair) f_(si, sj + 1) = f0.imag();
      if (bi.pair) {
        f_(si + 1, sj) = f1.real();
        if (bj.pair) f_(si + 1, sj + 1) = f1.imag();
      }
    }
  }
  return f_.allFinite() ? f_.cwiseAbs().maxCoeff() : INFINITY;
}

// With P = A X and Q = B X current: per root ||P_b D_b + Q_b|| with D_b its canonical block,
// which is ||(lambda A + B) x|| for x = u + i v, over (|lambda| ||A|| + ||B||) ||x||.
void PencilContinuation::measure_residual(double norm_a, double norm_b) {
  residual_ = 0.0;
  for (const Block& b : blocks()) {
    const cdouble l = values_(b.column);
    const double r = (p_.middleCols(b.column, b.width()) * canonical_block(l, b.pair) +
                      q_.middleCols(b.column, b.width()))
                         .norm();
    const double denom =
        (std::abs(l) * norm_a + norm_b) * x_.middleCols(b.column, b.width()).norm();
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
