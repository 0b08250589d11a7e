// Massless coordinates: see massless.hpp. Every rank decision is a singular value against
// rank_tolerance() of the largest, from Eigen's JacobiSVD (the matrices here are a
// component's or a massless system's: small, and JacobiSVD is the most accurate).
#include "numeric/massless.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynalist::numeric {

namespace {

template <class S>
using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

template <class S>
Eigen::JacobiSVD<EigenMatrix<S>> full_svd(const EigenMatrix<S>& m,
                                          unsigned int flags = Eigen::ComputeFullU |
                                                               Eigen::ComputeFullV) {
  return Eigen::JacobiSVD<EigenMatrix<S>>(m, flags);
}

// How many singular values are above the rounding level of the largest.
int numerical_rank(const VectorXd& sigma, Eigen::Index n) {
  if (sigma.size() == 0 || !(sigma(0) > 0.0)) return 0;
  const double tol = rank_tolerance(n) * sigma(0);
  int r = 0;
  while (r < sigma.size() && sigma(r) > tol) ++r;
  return r;
}

// The right null space of `stacked` (its rows: both matrices of a pencil) and its complement.
template <class S>
void null_and_rest(const EigenMatrix<S>& stacked, Eigen::Index m, EigenMatrix<S>& null,
                   EigenMatrix<S>& rest) {
  const auto svd = full_svd(stacked, Eigen::ComputeFullV);
  const int r = numerical_rank(svd.singularValues(), m);
  null = svd.matrixV().rightCols(m - r);
  rest = svd.matrixV().leftCols(r);
}

template <class S>
EigenMatrix<S> scaled(const EigenMatrix<S>& x) {
  const double n = x.norm();
  return n > 0.0 ? EigenMatrix<S>(x / n) : x;
}

}  // namespace

double rank_tolerance(Eigen::Index n) {
  return 64.0 * static_cast<double>(std::max<Eigen::Index>(n, 1)) *
         std::numeric_limits<double>::epsilon();
}

MassRank mass_rank(const MatrixXd& m) {
  MassRank out;
  out.order = static_cast<int>(m.rows());
  if (m.rows() == 0) return out;
  const auto svd = full_svd<double>(m);
  out.u = svd.matrixU();
  out.v = svd.matrixV();
  out.sigma = svd.singularValues();
  out.rank = numerical_rank(out.sigma, m.rows());
  return out;
}

void reduced_state_form(const MatrixXd& c, const MatrixXd& k, const MassRank& m, MatrixXd& a,
                        MatrixXd& b) {
  const Eigen::Index n = m.order, r = m.rank;
  const auto s = m.sigma.head(r).asDiagonal();
  a.setZero(n + r, n + r);
  b.setZero(n + r, n + r);
  a.topLeftCorner(n, n) = c;
  a.topRightCorner(n, r) = m.u.leftCols(r) * s;
  a.bottomLeftCorner(r, n) = s * m.v.leftCols(r).transpose();
  b.topLeftCorner(n, n) = k;
  b.bottomRightCorner(r, r) = -MatrixXd(s);
}

template <class S>
PencilStructure<S> pencil_structure(const EigenMatrix<S>& a, const EigenMatrix<S>& b) {
  PencilStructure<S> out;
  const Eigen::Index m = a.rows();
  out.infinite = EigenMatrix<S>(m, 0);
  if (m == 0) return out;
  const auto svd = full_svd(a);
  const int r = numerical_rank(svd.singularValues(), m);
  if (r == m) return out;
  // R spans null(A); U_0^H A = 0, so L = conj(U_0) spans the plain-transpose left null space
  // and L^T B R = U_0^H B R.
  const EigenMatrix<S> right = svd.matrixV().rightCols(m - r);
  const EigenMatrix<S> g = svd.matrixU().rightCols(m - r).adjoint() * b * right;
  const auto gsvd = full_svd(g, Eigen::ComputeFullV);
  const double tol = rank_tolerance(m) * b.norm();
  Eigen::Index rank = 0;
  while (rank < g.cols() && gsvd.singularValues()(rank) > tol) ++rank;
  if (rank == g.cols()) {
    out.infinite = right;
    return out;
  }
  // The faulty part of null(A); within it, what B maps to zero makes the pencil singular.
  const EigenMatrix<S> fault = right * gsvd.matrixV().rightCols(g.cols() - rank);
  const EigenMatrix<S> bf = b * fault;
  const auto bsvd = full_svd(bf, Eigen::ComputeFullV);
  Eigen::Index brank = 0;
  while (brank < bf.cols() && bsvd.singularValues()(brank) > tol) ++brank;
  if (brank < bf.cols()) {
    out.status = PencilStructure<S>::Status::singular;
    out.fault = fault * bsvd.matrixV().rightCols(bf.cols() - brank);
  } else {
    out.status = PencilStructure<S>::Status::higher_index;
    out.fault = fault;
  }
  return out;
}

template <class S>
CommonNullSpace<S> common_null_space(const EigenMatrix<S>& a, const EigenMatrix<S>& b) {
  const Eigen::Index m = a.rows();
  CommonNullSpace<S> out;
  EigenMatrix<S> stacked(2 * m, m);
  stacked << scaled(a), scaled(b);
  null_and_rest(stacked, m, out.right, out.right_rest);
  stacked << scaled<S>(a.transpose()), scaled<S>(b.transpose());
  null_and_rest(stacked, m, out.left, out.left_rest);
  return out;
}

MatrixXd echelon_basis(const MatrixXd& directions) {
  MatrixXd e = directions.transpose();  // one direction a row: row reduction
  const Eigen::Index rows = e.rows(), cols = e.cols();
  const double scale = e.cwiseAbs().maxCoeff();
  const double zero = 1e-10 * scale;
  Eigen::Index pivot_row = 0;
  for (Eigen::Index col = 0; col < cols && pivot_row < rows; ++col) {
    Eigen::Index best = pivot_row;
    for (Eigen::Index i = pivot_row; i < rows; ++i)
      if (std::abs(e(i, col)) > std::abs(e(best, col))) best = i;
    if (!(std::abs(e(best, col)) > zero)) continue;
    e.row(pivot_row).swap(e.row(best));
    e.row(pivot_row) /= e(pivot_row, col);
    for (Eigen::Index i = 0; i < rows; ++i)
      if (i != pivot_row) e.row(i) -= e(i, col) * e.row(pivot_row);
    ++pivot_row;
  }
  MatrixXd out = e.topRows(pivot_row).transpose();
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const double big = out.col(j).cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < out.rows(); ++i)
      if (std::abs(out(i, j)) <= 1e-12 * big) out(i, j) = 0.0;
  }
  return out;
}

template PencilStructure<double> pencil_structure(const MatrixXd&, const MatrixXd&);
template PencilStructure<cdouble> pencil_structure(const MatrixXcd&, const MatrixXcd&);
template CommonNullSpace<double> common_null_space(const MatrixXd&, const MatrixXd&);
template CommonNullSpace<cdouble> common_null_space(const MatrixXcd&, const MatrixXcd&);

}  // namespace dynalist::numeric
