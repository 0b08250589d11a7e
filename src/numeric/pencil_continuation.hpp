// Device: the complete eigendecomposition of a real pencil (lambda A + B) x = 0 carried over
// to a nearby pencil by Newton's method, in place of a new QZ. A speed sweep changes its
// pencil a little from one speed to the next; QZ (dggev) costs some 60 n^3 flops of
// rotations at any distance, while each Newton step here is seven n x n matrix products, and
// from a prediction through the last solutions (a parabola through three on a sweep's grid)
// one or two steps reach rounding level.
//
// What it holds: X (right eigenvectors, LAPACK's real packing: a conjugate pair lambda =
// alpha + i beta, beta > 0, as columns (u, v) with x = u + i v; the pair's second member is
// the conjugate) and W = (A X)^-1, so that E = -W B X is block diagonal with a 1 x 1 block
// lambda per real root and a 2 x 2 block [[alpha, beta], [-beta, alpha]] per pair.
//
// One step for a new pencil: P = A X, Q = B X; W += W (I - P W) (Newton-Schulz); E = -W Q;
// each diagonal block brought back to that canonical form by a 2 x 2 change of the pair's
// columns; then X <- X (I + F), W <- (I - F) W, where F solves the block Sylvester equations
// D_i F_ij - F_ij D_j = -E_ij (closed forms, see the .cpp). Quadratic convergence while the
// perturbation is small against the gaps between eigenvalues; roots closer than that (the
// near-double roots of two identical trucks) form clusters that Newton converges as a whole and
// that are then separated by a small eigenproblem of their own. A pair whose block comes to
// have real eigenvalues is split into two real roots, and two adjacent real roots whose
// cluster block has complex ones are merged into a pair, once the steps are small. It
// reports not_converged rather than guess when it is not (a root moving too far, two roots
// too close, a pair right at its split point, a singular A): the caller then starts afresh.
#pragma once

#include <vector>

#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"

namespace dynalist::numeric {

enum class ContinuationStatus {
  not_started,    // start() not called (or it refused: infinite roots)
  converged,      // every root's residual at rounding level
  not_converged,  // the starting point was too far; the held decomposition is stale
};

const char* to_string(ContinuationStatus s);

// Older solutions that one cluster alignment moves alike: the first one's least-squares fit to
// the last solution decides the change for all of them.
struct AlignTargets {
  MatrixXd* x[2] = {};
  MatrixXd* w[2] = {};
  int count = 0;
  void add(MatrixXd& xi, MatrixXd& wi) {
    x[count] = &xi;
    w[count] = &wi;
    ++count;
  }
};

class PencilContinuation {
 public:
  // Seeds from a QZ solution of the pencil (a, b): `qz` solved solve_pencil(qz, a, b, true).
  // Returns false when QZ found infinite roots (the continuation needs A non-singular).
  bool start(const RealGeneralizedEigenSolver& qz, const MatrixXd& a);
  // Seeds from the standard eigenproblem of -A^-1 B instead (LAPACK dgeev), about half QZ's
  // cost; false when A is singular or nearly (rcond below 1e-13) or dgeev fails. Like QZ's,
  // the seed is polished by the next compute().
  bool start(const MatrixXd& a, const MatrixXd& b);

  // Refines the held decomposition for the pencil (a, b), of the order start() was given.
  // extrapolate != 0: first a prediction from the last converged solutions, extrapolate being
  // the ratio of this parameter step to the last one (1 on a uniform grid): a secant through
  // the last two, X += extrapolate (X - X_previous), or with earlier_step > 0 (the ratio of
  // the step before the last to the last) and three solutions held, a parabola through all
  // three. If Newton fails from the prediction it starts again from the last solution. On
  // failure the last converged solution is kept.
  ContinuationStatus compute(const MatrixXd& a, const MatrixXd& b, double extrapolate = 0.0,
                             double earlier_step = 0.0);

  ContinuationStatus status() const { return status_; }
  int size() const { return static_cast<int>(x_.cols()); }
  // lambda_j; a pair as (lambda, conj lambda), the member with positive imaginary part first.
  const VectorXcd& eigenvalues() const { return values_; }
  // 0 real root, +1 first member of a pair, -1 second (as RealGeneralizedEigenSolver).
  int pair_member(int j) const { return member_[static_cast<std::size_t>(j)]; }
  const std::vector<int>& pair_members() const { return member_; }
  // X in the packing described above, and the complex columns it stands for.
  const MatrixXd& packed_eigenvectors() const { return x_; }
  MatrixXcd eigenvectors() const;

  // A change of coordinates x_new = S x_old of the pencil between two compute() calls:
  // rows [first, first + s.rows()) of X become S times themselves (S square), and W follows.
  void change_coordinates(Eigen::Index first, const MatrixXd& s);

  int iterations() const { return iterations_; }  // Newton steps of the last compute()
  // Largest ||(lambda A + B) x|| / ((|lambda| ||A|| + ||B||) ||x||) of the last compute().
  double residual() const { return residual_; }

  // Pairs closer than this (relative) are separated as a cluster, not by Newton steps.
  static constexpr double cluster_gap = 0.05;
  // Real roots: only near-doubles (real clusters are diagonalised by a general solver, and a
  // wide one may hold two near-doubles whose rounding makes its roots complex).
  static constexpr double real_cluster_gap = 1e-4;

  // A root is accepted when its residual() is at most this (set_residual_tolerance).
  static constexpr double residual_tolerance_default = 1e-12;

  void set_max_iterations(int n) { max_iterations_ = n; }
  void set_residual_tolerance(double t) { residual_tolerance_ = t; }

 private:
  bool seed(const MatrixXd& a);
  // false if a pair's block cannot be brought to canonical form or split; clustered_only:
  // the clusters' blocks only
  bool canonical_blocks(bool clustered_only = false);
  bool canonical_pair(Eigen::Index s);
  bool split_pair(Eigen::Index s);
  bool merge_reals(Eigen::Index s);
  void find_clusters();
  void align_previous_clusters();
  void align_clusters(const AlignTargets& older);
  void predict(double r, double q);
  bool diagonalise_clusters();
  bool diagonalise_pair_of_pairs(Eigen::Index s0, Eigen::Index s1, const Eigen::Matrix2cd& h);
  bool diagonalise_real_cluster(const std::vector<Eigen::Index>& members);
  bool diagonalise_real_pair(Eigen::Index s0, Eigen::Index s1);
  bool newton(const MatrixXd& a, const MatrixXd& b);
  double newton_correction();
  void normalise_columns(bool measured);  // measured: by measure_residual()'s norms
  void measure_residual(double norm_a, double norm_b);

  MatrixXd x_, w_, p_, q_, e_, f_, tmp_, st_;
  MatrixXd gather_, gram_;                              // align_clusters' work space
  MatrixXd x_last_, w_last_, x_previous_, w_previous_;  // for the prediction
  MatrixXd x_earlier_, w_earlier_;                      // the solution before x_previous_
  bool have_previous_ = false, have_earlier_ = false;
  bool unseparated_ = false;  // a real cluster left for a later step
  Eigen::PartialPivLU<MatrixXd> lu_;
  std::vector<int> member_, member_last_;
  std::vector<Eigen::Index> block_, block_last_;  // first column of each block (1 or 2 columns)
  std::vector<Eigen::Index> scratch_blocks_;
  std::vector<Eigen::Index> scratch_cols_;  // align_clusters' columns of one cluster
  std::vector<double> block_norms_;         // ||X_b|| per block at the last measure_residual()
  VectorXd row_scale_;                      // normalise_columns' factor per row of W
  VectorXcd values_last_;
  bool structure_changed_ = false;  // a pair split or two real roots merged in this compute()
  bool steps_small_ = false;        // the last Newton step was small: the blocks are the pencil's
  std::vector<int> cluster_;        // per column: the cluster of its pair, -1 if none
  std::vector<std::vector<Eigen::Index>> clusters_;
  std::vector<std::vector<Eigen::Index>> aligned_clusters_;  // clusters_ at the last alignment
  bool earlier_in_previous_basis_ = false;  // x_earlier_ aligned to x_previous_ (last compute)
  VectorXcd values_;
  int iterations_ = 0;
  int max_iterations_ = 8;
  double residual_ = 0.0;
  double residual_tolerance_ = residual_tolerance_default;
  ContinuationStatus status_ = ContinuationStatus::not_started;
};

}  // namespace dynalist::numeric
