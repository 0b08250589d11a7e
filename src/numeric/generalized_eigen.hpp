// Dense generalized eigensolvers on LAPACK's QZ (dggev / zggev), in the style of
// Spectra's solver classes: compute() returns a status, accessors give the results.
//
// They solve the LAPACK problem  A x = lambda B x  (lambda = alpha / beta). DYNALIST's
// pencil is (lambda A + B) z = 0; state_form.hpp turns one into the other.
// Only right eigenvectors are computed (jobvl = 'N'). The workspace size is queried once
// per matrix order and reused, so repeated solves of one size (speed sweeps) do not
// allocate. A large pencil can instead be handed over by move: QZ then works in the caller's
// storage (no copy of the pencil), and the eigenvectors can be taken out the same way, so a
// synthesis of n states holds the pencil once, not three times. Misuse (non-square, mismatched
// sizes, results before compute) throws std::invalid_argument / std::logic_error; numerical failure
// is a status.
#pragma once

#include <complex>
#include <vector>

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

enum class EigenStatus {
  not_computed,   // compute() not called yet
  ok,             // converged
  not_converged,  // QZ failed to converge (LAPACK info in 1..n)
  failed,         // another LAPACK failure (info > n)
};

const char* to_string(EigenStatus s);

// An eigenvalue alpha/beta is "infinite" when |beta| / ||B|| <= tolerance * |alpha| / ||A||
// (norms are Frobenius norms of the input): beta is then at rounding level relative to the
// size of the pencil. Default tolerance: 64 * n * machine epsilon.
double default_infinite_tolerance(int n);

// What both solvers hold after compute(): the status, the eigenvalues with their infinite
// flags, and the LAPACK workspace bookkeeping. Accessors throw std::logic_error before compute().
class GeneralizedEigenResult {
 public:
  EigenStatus status() const { return status_; }
  int size() const { return n_; }
  const VectorXcd& eigenvalues() const;  // alpha/beta, +inf where infinite(j)
  const std::vector<bool>& infinite() const;
  int infinite_count() const;
  // Pairs with alpha and beta both at rounding level of their matrices: 0/0, the mark of a
  // singular pencil (massless.hpp), for which no root can be trusted.
  int indeterminate_count() const;
  void set_infinite_tolerance(double t) { tolerance_ = t; }

 protected:
  void check_computed() const;
  void check_vectors() const;
  int n_ = 0;
  int lwork_n_ = -1;  // the order lwork_ was queried for
  int lwork_ = 0;
  bool have_vectors_ = false;
  bool vectors_taken_ = false;  // moved out by take_eigenvectors()
  double tolerance_ = -1.0;     // < 0: default
  EigenStatus status_ = EigenStatus::not_computed;
  VectorXcd eigenvalues_;
  std::vector<bool> infinite_;
  int indeterminate_ = 0;
};

class RealGeneralizedEigenSolver : public GeneralizedEigenResult {
 public:
  // Solves A x = lambda B x. a and b are copied (LAPACK overwrites its input).
  EigenStatus compute(const MatrixXd& a, const MatrixXd& b, bool vectors = true);
  // The same on the caller's matrices, moved in: QZ overwrites them in place and they are
  // freed before return (no copy). Same eigenvalues and vectors, bit for bit.
  EigenStatus compute(MatrixXd&& a, MatrixXd&& b, bool vectors = true);

  // Eigenvalues: alpha/beta; an infinite one is +inf (real) and infinite(j) is true.
  // Right eigenvectors as complex columns: LAPACK's packing of a complex pair
  // (columns j, j+1 = Re, Im) is unpacked, so column j+1 is exactly conj(column j).
  // Each column has max |re|+|im| = 1 (LAPACK's scaling).
  MatrixXcd eigenvectors() const;
  // j is the first member of a complex pair (alphai(j) > 0, partner j + 1).
  bool pair_start(int j) const;
  // LAPACK's own real storage of the right eigenvectors: a complex pair j, j+1 is kept as
  // columns (Re, Im); eigenvector j+1 is the conjugate. Products with it are half the work
  // of products with eigenvectors().
  const MatrixXd& packed_eigenvectors() const;
  // 0: real eigenvalue; +1: first member of a pair; -1: second member.
  int pair_member(int j) const;
  // Moves packed_eigenvectors() out (no copy); the eigenvector accessors throw afterwards,
  // eigenvalues and pair_member() stay.
  MatrixXd take_packed_eigenvectors();

 private:
  EigenStatus solve(bool vectors);  // on a_, b_
  MatrixXd a_, b_, vr_;
  VectorXd alphar_, alphai_, beta_;
  std::vector<double> work_;
};

class ComplexGeneralizedEigenSolver : public GeneralizedEigenResult {
 public:
  // Solves A x = lambda B x.
  EigenStatus compute(const MatrixXcd& a, const MatrixXcd& b, bool vectors = true);
  // In place on the caller's matrices, moved in and freed before return (see the real one).
  EigenStatus compute(MatrixXcd&& a, MatrixXcd&& b, bool vectors = true);

  const MatrixXcd& eigenvectors() const;  // max |re|+|im| = 1 per column (LAPACK's scaling)
  // Moves eigenvectors() out (no copy); the accessor throws afterwards.
  MatrixXcd take_eigenvectors();

 private:
  EigenStatus solve(bool vectors);  // on a_, b_
  MatrixXcd a_, b_, vr_;
  VectorXcd alpha_, beta_;
  std::vector<std::complex<double>> work_;
  std::vector<double> rwork_;
};

}  // namespace dynalist::numeric
