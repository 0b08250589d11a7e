// Device: symmetric diagonal equilibration of a pencil (lambda A + B).
// D A D and D B D have the same eigenvalues; eigenvectors map back as w = D w'. A plain
// (not conjugate) diagonal congruence keeps the structure of T^T A T. Ruiz's iteration:
// scale row and column i by 1/sqrt(max(|A_i.|, |B_i.|)) a few times, with the scales rounded
// to powers of two so that the scaling itself adds no rounding error.
// Why: the TVS car mixes 60-slug wheelsets with a 1.85E6 slug-ft^2 body; unequilibrated
// QZ loses about four digits on the worst-conditioned roots, equilibrated it keeps the
// real and complex forms within 1e-12 of each other.
#pragma once

#include <cmath>

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

template <class S>
VectorXd equilibrate(EigenMatrix<S>& a, EigenMatrix<S>& b, int sweeps = 4) {
  const Eigen::Index n = a.rows();
  VectorXd d = VectorXd::Ones(n);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    VectorXd s(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double m = std::max({a.row(i).cwiseAbs().maxCoeff(), a.col(i).cwiseAbs().maxCoeff(),
                                 b.row(i).cwiseAbs().maxCoeff(), b.col(i).cwiseAbs().maxCoeff()});
      s(i) = m > 0.0 ? std::exp2(std::round(-0.5 * std::log2(m))) : 1.0;
    }
    if ((s.array() == 1.0).all()) break;
    a = s.asDiagonal() * a * s.asDiagonal();
    b = s.asDiagonal() * b * s.asDiagonal();
    d = d.cwiseProduct(s);
  }
  return d;
}

}  // namespace dynalist::numeric
