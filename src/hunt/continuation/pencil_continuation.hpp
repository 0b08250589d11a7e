// The accelerator of the hunting sweep: the eigendecomposition of a real pencil
// (lambda A + B) x = 0 carried from one speed to the next by Newton's method instead of a new
// QZ (numeric/generalized_eigen.hpp, the reference it is tested against).
//
// What it holds: X, the right eigenvectors in LAPACK's real packing (a real root as one column;
// a pair lambda = alpha + i beta, beta > 0, as two columns (u, v) with x = u + i v, the
// conjugate implied), so that E = -(A X)^-1 B X is block diagonal: lambda for a real root,
// D = [[alpha, beta], [-beta, alpha]] for a pair.
//
// One Newton step for a new pencil: E from the current X; the roots are grouped (pairs within
// cluster_gap of each other, real roots within real_cluster_gap: the near-double roots of two
// identical trucks), and each group's block of E is diagonalised by a small real eigenproblem
// of its own, which changes only that group's columns of X; then X <- X (I + F), where F solves
// D_i F_ij - F_ij D_j = -E_ij between blocks of different groups (divisions by lambda_i -
// lambda_j in the blocks' complex eigenbasis). Quadratic convergence while the step is small
// against the gaps between groups. A group whose eigenvalues turn from complex to real or back
// (overdamped modes meeting on the real axis, or leaving it) changes its columns' packing with
// them, but only once the steps are small (a first iterate's error can exceed a pair's
// imaginary part). It reports not_converged rather than guess; the caller then starts afresh.
//
// pencil_continuation.cpp holds the iteration, root_groups.cpp the groups' steps.
#pragma once

#include <boost/container/static_vector.hpp>
#include <complex>
#include <span>
#include <vector>

#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"

namespace dynalist::hunt {

using cdouble = std::complex<double>;
using numeric::MatrixXcd;
using numeric::MatrixXd;
using numeric::VectorXcd;
using numeric::VectorXd;

enum class ContinuationStatus {
  not_started,    // start() not called (or it refused)
  converged,      // every root's residual within the tolerance
  not_converged,  // too far from the last solution, which is kept
};

const char* to_string(ContinuationStatus s);

class PencilContinuation {
 public:
  // Seeds from the standard eigenproblem of -A^-1 B (Eigen's EigenSolver); false when A is
  // singular or nearly (reciprocal condition below 1e-13). The seed is polished by compute().
  bool start(const MatrixXd& a, const MatrixXd& b);
  // Seeds from a QZ solution (solve_pencil with vectors); false when it has infinite roots.
  bool start(const numeric::RealGeneralizedEigenSolver& qz);

  // Refines the held decomposition for the pencil (a, b) of the order start() was given.
  // extrapolate != 0: first a prediction from the last converged solutions, extrapolate being
  // the ratio of this parameter step to the last one: a secant through the last two, or with
  // earlier_step > 0 (the ratio of the step before the last to the last) and three solutions
  // held, a parabola through all three. If Newton fails from the prediction it starts again
  // from the last solution. On failure the last converged solution is kept.
  ContinuationStatus compute(const MatrixXd& a, const MatrixXd& b, double extrapolate = 0.0,
                             double earlier_step = 0.0);

  // A change of coordinates x_new = S x_old between two compute() calls: rows
  // [first, first + s.rows()) of every held solution become S times themselves.
  void change_coordinates(Eigen::Index first, const MatrixXd& s);

  ContinuationStatus status() const { return status_; }
  int size() const { return static_cast<int>(x_.cols()); }
  // lambda_j; a pair as (lambda, conj lambda), the member with positive imaginary part first.
  const VectorXcd& eigenvalues() const { return values_; }
  // Per column: 0 real root, +1 first member of a pair, -1 second (as QZ's pair_member).
  const std::vector<int>& pair_members() const { return member_; }
  // X in the packing described above, and the complex columns it stands for.
  const MatrixXd& packed_eigenvectors() const { return x_; }
  MatrixXcd eigenvectors() const;

  int iterations() const { return iterations_; }  // Newton steps of the last compute()
  // Largest ||(lambda A + B) x|| / ((|lambda| ||A|| + ||B||) ||x||) of the last compute().
  double residual() const { return residual_; }

  static constexpr double cluster_gap = 0.05;
  // Real roots group only when nearly double: a wide real group may hold two near-doubles
  // whose rounding makes its roots complex.
  static constexpr double real_cluster_gap = 1e-4;
  static constexpr double residual_tolerance_default = 1e-12;
  // A group of more columns than this (not met on a vehicle) makes compute() give up.
  static constexpr int max_group = 16;

  void set_max_iterations(int n) { max_iterations_ = n; }
  void set_residual_tolerance(double t) { residual_tolerance_ = t; }

 private:
  // A root: its first column, and whether it is a pair (two columns).
  struct Block {
    Eigen::Index column;
    bool pair;
    Eigen::Index width() const { return pair ? 2 : 1; }
  };
  using Group = std::span<const Block>;
  // A group's columns and matrices live on the stack: they are formed for every group at
  // every Newton step.
  using Columns = boost::container::static_vector<Eigen::Index, max_group>;
  template <class S>
  using GroupMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, max_group, max_group>;
  template <class S>
  using GroupVector = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, max_group, 1>;

  // pencil_continuation.cpp
  bool seed();  // after X, the values and the packing are set
  bool newton(const MatrixXd& a, const MatrixXd& b);
  void predict(double r, double q);
  void measure_residual(double norm_a, double norm_b);
  void normalise_columns();

  // root_groups.cpp
  const std::vector<Block>& blocks();  // of the current packing
  void form_groups();
  std::size_t group_count() const { return group_start_.size() - 1; }
  Group group(std::size_t g) const;
  bool diagonalise(Group group);
  double correction();  // F, returns max |F_ij|
  void align(MatrixXd& older);
  // rows x cols of slot 0 or 1 of the work space; m's columns `cols` copied there.
  Eigen::Map<MatrixXd> work(Eigen::Index rows, Eigen::Index cols, std::size_t slot);
  Eigen::Map<MatrixXd> gathered(const MatrixXd& m, const Columns& cols, std::size_t slot);
  void transform_columns(MatrixXd& m, const Columns& cols, const GroupMatrix<double>& t);
  void transform_rows(MatrixXd& m, const Columns& rows, const GroupMatrix<double>& t);

  MatrixXd x_, p_, q_, e_, f_, product_, changed_rows_;
  VectorXcd values_;
  std::vector<int> member_;
  MatrixXd x_last_;  // the solution compute() started from, and its values and packing
  VectorXcd values_last_;
  std::vector<int> member_last_;
  MatrixXd x_previous_, x_earlier_;  // the solutions before it, for the prediction
  bool have_previous_ = false, have_earlier_ = false;
  Eigen::PartialPivLU<MatrixXd> lu_;
  std::vector<Block> blocks_;             // blocks()'s
  std::vector<Block> grouped_;            // every block, group after group (form_groups)
  std::vector<std::size_t> group_start_;  // group g: grouped_[group_start_[g], [g + 1])
  std::vector<std::size_t> label_;        // form_groups()'s work
  std::vector<int> group_of_;             // per column
  std::vector<double> work_;              // work()'s
  bool seeded_ = false;                   // the next compute() polishes a seed
  bool steps_small_ = false;        // the last Newton step was small: E's blocks are the pencil's
  bool deferred_ = false;           // a group's change of packing left for a later step
  bool structure_changed_ = false;  // a change of packing in this compute()
  int iterations_ = 0;
  int max_iterations_ = 8;
  double residual_ = 0.0;
  double residual_tolerance_ = residual_tolerance_default;
  ContinuationStatus status_ = ContinuationStatus::not_started;
};

}  // namespace dynalist::hunt
