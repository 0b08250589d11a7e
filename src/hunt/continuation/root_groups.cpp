// The continuation's steps on groups of roots (pencil_continuation.hpp): forming the groups,
// diagonalising each group's block of E, the Newton correction between groups, and fitting
// the older solutions' groups to the last one's basis before a prediction.
//
// The correction's Sylvester equations D_i F_ij - F_ij D_j = -E_ij are solved in the complex
// eigenbasis of the blocks: D = S diag(lambda, conj lambda) S^-1 with S = [[1, 1], [i, -i]] for
// a pair's block (S = 1 for a real root's), so G = S_i^-1 F_ij S_j has the entries
// G_ab = -(S_i^-1 E_ij S_j)_ab / (lambda_a - lambda_b). F is real: its columns of block j are
// the real and imaginary parts of F_ij S_j's column for lambda_j, which is S_i G_ij's.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hunt/continuation/pencil_continuation.hpp"

namespace dynalist::hunt {

namespace {

constexpr cdouble imaginary_unit(0.0, 1.0);

// 1 / d without the library's complex division (__divdc3, which recovers infinities): a zero
// d gives infinities, which the callers' finiteness checks catch.
cdouble reciprocal(cdouble d) {
  return std::conj(d) / std::norm(d);
}

bool within(cdouble a, cdouble b, double gap) {
  return std::norm(a - b) <= gap * gap * std::max(std::norm(a), std::norm(b));
}

}  // namespace

const std::vector<PencilContinuation::Block>& PencilContinuation::blocks() {
  blocks_.clear();
  for (std::size_t j = 0; j < member_.size(); ++j) {
    if (member_[j] >= 0) blocks_.push_back({static_cast<Eigen::Index>(j), member_[j] == 1});
  }
  return blocks_;
}

PencilContinuation::Group PencilContinuation::group(std::size_t g) const {
  return Group(grouped_).subspan(group_start_[g], group_start_[g + 1] - group_start_[g]);
}

// Roots of one kind (pairs with pairs, real roots with real roots) whose values are within the
// kind's gap of each other, directly or through others, form a group.
void PencilContinuation::form_groups() {
  const std::vector<Block>& all = blocks();
  label_.resize(all.size());
  std::iota(label_.begin(), label_.end(), std::size_t{0});
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].pair != all[j].pair || label_[i] == label_[j]) continue;
      const double gap = all[i].pair ? cluster_gap : real_cluster_gap;
      if (!within(values_(all[i].column), values_(all[j].column), gap)) continue;
      std::replace(label_.begin(), label_.end(), label_[j], label_[i]);
    }
  }
  grouped_.clear();
  group_start_.clear();
  group_of_.assign(member_.size(), -1);
  for (std::size_t first = 0; first < all.size(); ++first) {
    if (group_of_[all[first].column] >= 0) continue;  // in an earlier block's group
    const auto g = static_cast<int>(group_start_.size());
    group_start_.push_back(grouped_.size());
    for (std::size_t i = first; i < all.size(); ++i) {
      if (label_[i] != label_[first]) continue;
      grouped_.push_back(all[i]);
      for (Eigen::Index c = 0; c < all[i].width(); ++c) group_of_[all[i].column + c] = g;
    }
  }
  group_start_.push_back(grouped_.size());
}

Eigen::Map<MatrixXd> PencilContinuation::work(Eigen::Index rows, Eigen::Index cols,
                                              std::size_t slot) {
  const auto size = static_cast<std::size_t>(std::max(x_.rows(), rows) * max_group);
  if (work_.size() < 2 * size) work_.resize(2 * size);
  return Eigen::Map<MatrixXd>(work_.data() + slot * size, rows, cols);
}

Eigen::Map<MatrixXd> PencilContinuation::gathered(const MatrixXd& m, const Columns& cols,
                                                  std::size_t slot) {
  auto out = work(m.rows(), static_cast<Eigen::Index>(cols.size()), slot);
  for (Eigen::Index i = 0; i < out.cols(); ++i) out.col(i) = m.col(cols[i]);
  return out;
}

// m(:, cols) <- m(:, cols) t and m(rows, :) <- t m(rows, :), through a copy of those columns
// (rows) in the work space: a group's change of basis, no allocation per group.
void PencilContinuation::transform_columns(MatrixXd& m, const Columns& cols,
                                           const GroupMatrix<double>& t) {
  const auto old = gathered(m, cols, 0);
  for (Eigen::Index i = 0; i < old.cols(); ++i) m.col(cols[i]) = old.lazyProduct(t.col(i));
}

void PencilContinuation::transform_rows(MatrixXd& m, const Columns& rows,
                                        const GroupMatrix<double>& t) {
  auto old = work(static_cast<Eigen::Index>(rows.size()), m.cols(), 0);
  for (Eigen::Index i = 0; i < old.rows(); ++i) old.row(i) = m.row(rows[i]);
  for (Eigen::Index i = 0; i < old.rows(); ++i) m.row(rows[i]) = t.row(i).lazyProduct(old);
}

// The group's block H of E diagonalised by its real eigendecomposition H T = T D (Eigen's
// pseudo-eigenvectors: LAPACK's packing, a pair's positive member first): X and E change by T
// in the group's columns (E <- T^-1 E T). The roots go into the group's columns in the
// solver's order, a pair into two adjacent ones. A change of packing (a pair become two real
// roots, or real roots a pair) waits until the steps are small, unless a pair lies within 1e-7
// of the real axis (a real double root that rounding presents as a pair): before, it may be
// the iterate's error, not the pencil's.
bool PencilContinuation::diagonalise(Group group) {
  Columns cols;
  boost::container::static_vector<std::size_t, max_group> owner;  // each column's root
  bool near_axis = false;
  double scale2 = 0.0;
  for (std::size_t r = 0; r < group.size(); ++r) {
    const Block& b = group[r];
    if (static_cast<Eigen::Index>(cols.size()) + b.width() > max_group) return false;
    const cdouble l = values_(b.column);
    scale2 = std::max(scale2, std::norm(l));
    for (Eigen::Index c = 0; c < b.width(); ++c) {
      cols.push_back(b.column + c);
      owner.push_back(r);
    }
    near_axis = near_axis || (b.pair && l.imag() * l.imag() <= 1e-14 * std::norm(l));
  }
  const auto k = static_cast<Eigen::Index>(cols.size());
  if (k == 1) {
    values_(cols[0]) = cdouble(e_(cols[0], cols[0]), 0.0);
    return true;
  }
  const auto h = GroupMatrix<double>::NullaryExpr(k, k, [&](Eigen::Index i, Eigen::Index j) {
                   return e_(cols[i], cols[j]);
                 }).eval();
  // A double root (two identical trucks) is diagonal to rounding: any basis of its space is
  // an eigenbasis, and rounding alone may make its roots complex. Then each root on its own.
  if (group.size() > 1) {
    const double mean = h.diagonal().mean(), scale = std::sqrt(scale2);
    double coupling = 0.0, spread = 0.0;
    for (Eigen::Index j = 0; j < k; ++j) {
      spread = std::max(spread, std::abs(h(j, j) - mean));
      for (Eigen::Index i = 0; i < k; ++i) {
        if (owner[i] != owner[j]) coupling = std::max(coupling, std::abs(h(i, j)));
      }
    }
    if (std::max(spread, coupling) <= 1e-10 * scale && coupling <= 1e-13 * scale) {
      for (std::size_t r = 0; r < group.size(); ++r) {
        if (!diagonalise(group.subspan(r, 1))) return false;
      }
      return true;
    }
  }
  const Eigen::EigenSolver<GroupMatrix<double>> solver(h);
  if (solver.info() != Eigen::Success) return false;
  GroupMatrix<double> t = solver.pseudoEigenvectors();
  const GroupVector<cdouble>& values = solver.eigenvalues();
  if (!t.allFinite() || !values.allFinite()) return false;
  boost::container::static_vector<int, max_group> member(static_cast<std::size_t>(k), 0);
  bool changed = false, adjacent = true;
  for (Eigen::Index i = 0; i < k; ++i) {
    if (values(i).imag() != 0.0 && i + 1 < k) {
      member[i] = 1;
      member[i + 1] = -1;
      adjacent = adjacent && cols[i + 1] == cols[i] + 1;
    }
    changed = changed || member[i] != member_[cols[i]];
    if (member[i] == 1) {
      changed = changed || member_[cols[i + 1]] != -1;
      ++i;
    }
  }
  if (changed && !(steps_small_ || near_axis)) {
    deferred_ = true;
    return true;
  }
  if (!adjacent) return false;  // a pair needs two adjacent columns: the caller's QZ decides
  structure_changed_ = structure_changed_ || changed;
  // Each root's vector v scaled so that its components at its own columns are the identity's
  // (e^H v = e^H e, e = e_i or e_i + i e_i+1): then T = I for a block that is canonical
  // already, and a root's columns change continuously from step to step and speed to speed.
  // Where those components are small against v (a cluster's basis turned), to unit norm.
  for (Eigen::Index i = 0; i < k; ++i) {
    const bool pair = member[i] == 1;
    auto root = t.middleCols(i, pair ? 2 : 1);
    const double norm2 = root.squaredNorm(), e2 = pair ? 2.0 : 1.0;
    const cdouble own = pair ? cdouble(root(i, 0) + root(i + 1, 1), root(i, 1) - root(i + 1, 0))
                             : cdouble(root(i, 0), 0.0);
    if (!(norm2 > 0.0)) return false;
    if (!changed && std::norm(own) >= 0.5 * e2 * norm2) {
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
  const GroupMatrix<double> inverse = Eigen::PartialPivLU<GroupMatrix<double>>(t).inverse();
  // The 1-norm reciprocal condition of T, exactly: the inverse is at hand.
  auto norm1 = [](const GroupMatrix<double>& m) { return m.cwiseAbs().colwise().sum().maxCoeff(); };
  if (!(1.0 / (norm1(t) * norm1(inverse)) > 1e-12)) return false;
  transform_columns(x_, cols, t);
  transform_columns(e_, cols, t);
  transform_rows(e_, cols, inverse);
  for (Eigen::Index i = 0; i < k; ++i) {
    member_[cols[i]] = member[i];
    values_(cols[i]) = values(i);
  }
  return true;
}

double PencilContinuation::correction() {
  const std::vector<Block>& all = blocks();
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

// A group of several roots has columns that are a basis of its invariant subspace, chosen anew
// by diagonalise() at every step (for near-double roots, any basis of their plane), so a
// prediction through the solutions would extrapolate that choice rather than the subspace's
// motion. Each older solution's group columns are therefore first fitted to the last
// solution's by least squares, old R ~ last, whose error is second order in the step. Pairs
// mix as complex numbers do (R complex on the columns u + i v): a general real R would add a
// coupling between a pair and its partner's conjugate that Newton would then have to remove.
void PencilContinuation::align(MatrixXd& older) {
  for (std::size_t g = 0; g < group_count(); ++g) {
    const Group roots = group(g);
    const bool pairs = roots.front().pair;
    if (roots.size() == 1 ||
        !std::all_of(roots.begin(), roots.end(), [&](const Block& b) { return b.pair == pairs; })) {
      continue;  // a single root keeps its own scale; a mixed group has just changed packing
    }
    Columns cols;
    for (const Block& b : roots) {
      for (Eigen::Index c = 0; c < b.width(); ++c) cols.push_back(b.column + c);
    }
    const auto old = gathered(older, cols, 0), last = gathered(x_, cols, 1);
    // The normal equations in complex form, from the real inner products of the columns:
    // conj(u_a + i v_a) (u_b + i v_b) = u_a u_b + v_a v_b + i (u_a v_b - v_a u_b).
    const GroupMatrix<double> oo = old.transpose().lazyProduct(old);
    const GroupMatrix<double> ol = old.transpose().lazyProduct(last);
    const auto m = static_cast<Eigen::Index>(roots.size());
    const Eigen::Index w = pairs ? 2 : 1;
    auto complex_gram = [&](const GroupMatrix<double>& real) {
      GroupMatrix<cdouble> c(m, m);
      for (Eigen::Index b = 0; b < m; ++b) {
        for (Eigen::Index a = 0; a < m; ++a) {
          const Eigen::Index u = w * a, v = w * b;
          c(a, b) = pairs
                        ? cdouble(real(u, v) + real(u + 1, v + 1), real(u, v + 1) - real(u + 1, v))
                        : cdouble(real(u, v), 0.0);
        }
      }
      return c;
    };
    const GroupMatrix<cdouble> gram = complex_gram(oo), cross = complex_gram(ol);
    const GroupMatrix<cdouble> r = Eigen::PartialPivLU<GroupMatrix<cdouble>>(gram).solve(cross);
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
    for (Eigen::Index i = 0; i < t.cols(); ++i) older.col(cols[i]) = old.lazyProduct(t.col(i));
  }
}

}  // namespace dynalist::hunt
