// Symmetric diagonal equilibration of a pencil (lambda A + B).
// D A D and D B D have the same eigenvalues; eigenvectors map back as w = D w'. A plain
// (not conjugate) diagonal congruence keeps the structure of T^T A T. Ruiz's iteration:
// scale row and column i by 1/sqrt(max(|A_i.|, |B_i.|)) a few times, with the scales rounded
// to powers of two so that the scaling itself adds no rounding error.
// The pencil is scaled in place (no copy of an n x n matrix).
// Why: the TVS car mixes 60-slug wheelsets with a 1.85E6 slug-ft^2 body; unequilibrated
// QZ loses about four digits on the worst-conditioned roots, equilibrated it keeps the
// real and complex forms within 1e-12 of each other.
// Why not LAPACK's balancing (dggbal, dggevx with BALANC='S'): Ward's scaling is two-sided
// (D_l A D_r), not a congruence, and on the 1e-12..1e12 hostile deck it leaves residuals of
// 1.5e-5 where this one leaves under 1e-8; it also changes the printed digits of the
// rigid-body roots of legacy/fig1 and fig3.
#pragma once

#include <cmath>

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

template <class S>
VectorXd equilibrate(EigenMatrix<S>& a, EigenMatrix<S>& b, int sweeps = 4) {
  const Eigen::Index n = a.rows();
  VectorXd d = VectorXd::Ones(n);
  VectorXd row_max(n), col_max(n);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    // max(|A_i.|, |A_.i|, |B_i.|, |B_.i|) for every i in one column-major pass over each
    // matrix (a row's maximum read along the row strides through the whole matrix).
    row_max.setZero();
    col_max.setZero();
    for (const EigenMatrix<S>* m : {&a, &b}) {
      for (Eigen::Index j = 0; j < n; ++j) {
        double column = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
          const double x = std::abs((*m)(i, j));
          column = std::max(column, x);
          row_max(i) = std::max(row_max(i), x);
        }
        col_max(j) = std::max(col_max(j), column);
      }
    }
    VectorXd s(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double m = std::max(row_max(i), col_max(i));
      s(i) = m > 0.0 ? std::exp2(std::round(-0.5 * std::log2(m))) : 1.0;
    }
    if ((s.array() == 1.0).all()) break;
    // In place, row scale then column scale (the order of the former s A s): powers of two.
    for (EigenMatrix<S>* m : {&a, &b}) {
      for (Eigen::Index j = 0; j < n; ++j) {
        for (Eigen::Index i = 0; i < n; ++i) (*m)(i, j) = ((*m)(i, j) * s(i)) * s(j);
      }
    }
    d = d.cwiseProduct(s);
  }
  return d;
}

}  // namespace dynalist::numeric
