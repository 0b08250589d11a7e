// Massless coordinates (METHOD.md, "Singular mass (beyond 1974)"): the numerical rank of a
// mass matrix, the regular state form in which the massless velocities are not states, the
// check that a pencil is regular with simple infinite roots, and the common null space that
// makes a synthesized pencil singular.
//
// Why: with M n = 0 the 1974 state form (state_form.hpp) is a singular pencil (z = [0 ; n]
// is in the null space of A and B), so det(lambda A + B) vanishes for every lambda and QZ
// returns 0/0 pairs from which any "finite root" is noise.
#pragma once

#include <vector>

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

// The rounding level of rank decisions for an n x n problem, relative to the largest singular
// value: 64 n machine epsilon, the level at which an eigenvalue counts as infinite
// (default_infinite_tolerance, generalized_eigen.hpp).
double rank_tolerance(Eigen::Index n);

// M = U S V^T with the singular values in descending order: the first `rank` columns of U and
// V are the massive directions, the rest the massless ones (M V_0 = 0, U_0^T M = 0).
struct MassRank {
  int order = 0, rank = 0;
  MatrixXd u, v;
  VectorXd sigma;
  bool singular() const { return rank < order; }
  // The massless directions (right null space), order x (order - rank).
  MatrixXd null_space() const { return v.rightCols(order - rank); }
};
MassRank mass_rank(const MatrixXd& m);

// The state form of M y'' + C y' + K y = 0 whose states are y and the velocities of the
// massive directions only, s = V_r^T y' (n + r states):
//
//     A = | C            U_r S_r |     B = | K   0    |
//         | S_r V_r^T    0       |         | 0   -S_r |
//
// It is W_L^T A W_R of the 1974 form with W = blockdiag(I, U_r) on the left and
// blockdiag(I, V_r) on the right: the rows and columns of the massless velocities, the ones
// that make the 1974 pencil singular, are left out. An eigenvector is [y ; lambda V_r^T y],
// and det(lambda A + B) is det(lambda^2 M + lambda C + K) up to a constant, so the pencil is
// regular whenever the model is.
void reduced_state_form(const MatrixXd& c, const MatrixXd& k, const MassRank& m, MatrixXd& a,
                        MatrixXd& b);

// Whether lambda A + B is regular with every infinite root simple (of index one): A is
// non-singular, or L^T B R is, where R and L span the right and left null spaces of A. Then
// the infinite roots are exactly null(A)'s dimension and their eigenvectors span null(A).
template <class S>
struct PencilStructure {
  enum class Status {
    regular,       // regular, infinite roots (if any) simple
    singular,      // a vector z with A z = 0 and B z = 0: det(lambda A + B) = 0 for every lambda
    higher_index,  // regular or not, infinite roots that are not simple
  };
  Status status = Status::regular;
  EigenMatrix<S> infinite;  // regular: null(A), orthonormal, the infinite roots' eigenvectors
  Eigen::Matrix<S, Eigen::Dynamic, 1> fault;  // otherwise: a state vector of the fault
};
template <class S>
PencilStructure<S> pencil_structure(const EigenMatrix<S>& a, const EigenMatrix<S>& b);

// The common null spaces of a pencil: R with A R = B R = 0 and L with L^T A = L^T B = 0, each
// judged with A and B scaled to norm 1; and complements W_R, W_L (orthonormal columns), so
// that W_L^T (lambda A + B) W_R is the pencil without them.
template <class S>
struct CommonNullSpace {
  EigenMatrix<S> right, left;            // m x d each (d may differ: then singular)
  EigenMatrix<S> right_rest, left_rest;  // m x (m - d)
  bool empty() const { return right.cols() == 0 && left.cols() == 0; }
};
template <class S>
CommonNullSpace<S> common_null_space(const EigenMatrix<S>& a, const EigenMatrix<S>& b);

// A basis of the span of `directions` (columns) in reduced echelon form, entries below 1e-12
// of a column's largest set to 0: a massless coordinate shows as a unit vector, a massless
// combination as its coefficients, the same whatever basis a decomposition returned.
MatrixXd echelon_basis(const MatrixXd& directions);

}  // namespace dynalist::numeric
