// The first-order (state) form of METHOD.md and its eigenproblem.
//
//     A = | C  M |      B = | K   0 |      (lambda A + B) z = 0
//         | M  0 |          | 0  -M |
//
// Note on the halves: for these matrices an eigenvector is z = [y ; lambda y] (the second
// block row reads lambda M y1 - M y2 = 0). METHOD.md names the upper half of the state
// "velocities" and the lower half "displacements"; the synthesis keeps that layout (it does
// not change any eigenvalue: only the column space of T matters) and the eigenvector rebuild
// of segment 3 picks the half that reproduces the report (see segment3.cpp).
#pragma once

#include <vector>

#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"

namespace dynalist::numeric {

template <class S>
void build_state_form(const EigenMatrix<S>& m, const EigenMatrix<S>& c, const EigenMatrix<S>& k,
                      EigenMatrix<S>& a, EigenMatrix<S>& b) {
  const Eigen::Index n = m.rows();
  a.setZero(2 * n, 2 * n);
  b.setZero(2 * n, 2 * n);
  a.topLeftCorner(n, n) = c;
  a.topRightCorner(n, n) = m;
  a.bottomLeftCorner(n, n) = m;
  b.topLeftCorner(n, n) = k;
  b.bottomRightCorner(n, n) = -m;
}

// Solves (lambda A + B) z = 0 as LAPACK's B z = lambda (-A) z.
inline EigenStatus solve_pencil(RealGeneralizedEigenSolver& solver, const MatrixXd& a,
                                const MatrixXd& b, bool vectors) {
  return solver.compute(b, -a, vectors);
}
inline EigenStatus solve_pencil(ComplexGeneralizedEigenSolver& solver, const MatrixXcd& a,
                                const MatrixXcd& b, bool vectors) {
  return solver.compute(b, -a, vectors);
}

}  // namespace dynalist::numeric
