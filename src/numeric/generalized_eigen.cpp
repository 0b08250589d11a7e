// The dggev / zggev wrappers. LAPACK is called through its Fortran ABI (trailing hidden
// string lengths included, as gfortran expects).
#include "numeric/generalized_eigen.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>

extern "C" {
void dggev_(const char* jobvl, const char* jobvr, const int* n, double* a, const int* lda,
            double* b, const int* ldb, double* alphar, double* alphai, double* beta, double* vl,
            const int* ldvl, double* vr, const int* ldvr, double* work, const int* lwork, int* info,
            std::size_t jobvl_len, std::size_t jobvr_len);
void zggev_(const char* jobvl, const char* jobvr, const int* n, std::complex<double>* a,
            const int* lda, std::complex<double>* b, const int* ldb, std::complex<double>* alpha,
            std::complex<double>* beta, std::complex<double>* vl, const int* ldvl,
            std::complex<double>* vr, const int* ldvr, std::complex<double>* work, const int* lwork,
            double* rwork, int* info, std::size_t jobvl_len, std::size_t jobvr_len);
}

namespace dynalist::numeric {

const char* to_string(EigenStatus s) {
  switch (s) {
    case EigenStatus::not_computed:
      return "not computed";
    case EigenStatus::ok:
      return "ok";
    case EigenStatus::not_converged:
      return "QZ iteration did not converge";
    case EigenStatus::failed:
      return "LAPACK failure";
  }
  return "unknown";
}

double default_infinite_tolerance(int n) {
  return 64.0 * std::max(n, 1) * std::numeric_limits<double>::epsilon();
}

namespace {

void check_pencil(Eigen::Index ar, Eigen::Index ac, Eigen::Index br, Eigen::Index bc) {
  if (ar != ac || br != bc || ar != br) {
    throw std::invalid_argument("generalized eigensolver: A and B must be square, same order");
  }
  if (ar > std::numeric_limits<int>::max() / 8) {
    throw std::invalid_argument("generalized eigensolver: matrix too large for LAPACK");
  }
}

EigenStatus status_of(int info, int n) {
  if (info == 0) return EigenStatus::ok;
  if (info < 0) throw std::logic_error("ggev: illegal argument " + std::to_string(-info));
  return info <= n ? EigenStatus::not_converged : EigenStatus::failed;
}

// Flags alpha/beta as infinite relative to the pencil's size (see the header).
bool is_infinite(double abs_alpha, double abs_beta, double norm_a, double norm_b, double tol) {
  if (abs_beta == 0.0) return true;
  const double a = norm_a > 0.0 ? abs_alpha / norm_a : abs_alpha;
  const double b = norm_b > 0.0 ? abs_beta / norm_b : abs_beta;
  return b <= tol * a;
}

// alpha/beta as 0/0: both at rounding level relative to the size of the pencil.
bool is_indeterminate(double abs_alpha, double abs_beta, double norm_a, double norm_b, double tol) {
  return abs_alpha <= tol * norm_a && abs_beta <= tol * norm_b;
}

}  // namespace

// ---- real ---------------------------------------------------------------------------

EigenStatus RealGeneralizedEigenSolver::compute(const MatrixXd& a, const MatrixXd& b,
                                                bool vectors) {
  check_pencil(a.rows(), a.cols(), b.rows(), b.cols());
  a_ = a;
  b_ = b;
  return solve(vectors);
}

EigenStatus RealGeneralizedEigenSolver::compute(MatrixXd&& a, MatrixXd&& b, bool vectors) {
  check_pencil(a.rows(), a.cols(), b.rows(), b.cols());
  a_ = MatrixXd();  // a move may swap: the caller's matrices must not come back holding ours
  b_ = MatrixXd();
  a_ = std::move(a);
  b_ = std::move(b);
  const EigenStatus st = solve(vectors);
  a_ = MatrixXd();  // LAPACK's Schur forms: nobody's
  b_ = MatrixXd();
  return st;
}

EigenStatus RealGeneralizedEigenSolver::solve(bool vectors) {
  n_ = static_cast<int>(a_.rows());
  vectors_taken_ = false;
  const double norm_a = a_.norm(), norm_b = b_.norm();
  alphar_.resize(n_);
  alphai_.resize(n_);
  beta_.resize(n_);
  vr_.resize(vectors ? n_ : 1, vectors ? n_ : 1);
  const char jobvl = 'N', jobvr = vectors ? 'V' : 'N';
  const int ld = std::max(n_, 1), ldvl = 1, ldvr = vectors ? ld : 1;
  int info = 0;
  if (lwork_n_ != n_ || vectors != have_vectors_) {  // workspace query, once per order
    double query = 0.0;
    const int minus_one = -1;
    double dummy = 0.0;
    dggev_(&jobvl, &jobvr, &n_, a_.data(), &ld, b_.data(), &ld, alphar_.data(), alphai_.data(),
           beta_.data(), &dummy, &ldvl, vr_.data(), &ldvr, &query, &minus_one, &info, 1, 1);
    lwork_ = std::max(static_cast<int>(query), std::max(1, 8 * n_));
    work_.resize(static_cast<std::size_t>(lwork_));
    lwork_n_ = n_;
  }
  have_vectors_ = vectors;
  double dummy = 0.0;
  dggev_(&jobvl, &jobvr, &n_, a_.data(), &ld, b_.data(), &ld, alphar_.data(), alphai_.data(),
         beta_.data(), &dummy, &ldvl, vr_.data(), &ldvr, work_.data(), &lwork_, &info, 1, 1);
  status_ = status_of(info, n_);
  const double tol = tolerance_ >= 0.0 ? tolerance_ : default_infinite_tolerance(n_);
  eigenvalues_.resize(n_);
  infinite_.assign(static_cast<std::size_t>(n_), false);
  indeterminate_ = 0;
  for (int j = 0; j < n_; ++j) {
    const double abs_alpha = std::hypot(alphar_(j), alphai_(j));
    indeterminate_ += is_indeterminate(abs_alpha, std::abs(beta_(j)), norm_a, norm_b, tol);
    const bool inf = is_infinite(abs_alpha, std::abs(beta_(j)), norm_a, norm_b, tol);
    infinite_[static_cast<std::size_t>(j)] = inf;
    eigenvalues_(j) = inf ? cdouble(std::numeric_limits<double>::infinity(), 0.0)
                          : cdouble(alphar_(j) / beta_(j), alphai_(j) / beta_(j));
  }
  // dhgeqz may scale the two members of a complex pair by different betas: make the
  // second member the exact conjugate of the first, flagged alike.
  for (int j = 0; j + 1 < n_; ++j) {
    if (alphai_(j) > 0.0) {
      eigenvalues_(j + 1) = std::conj(eigenvalues_(j));
      infinite_[static_cast<std::size_t>(j + 1)] = infinite_[static_cast<std::size_t>(j)];
      ++j;
    }
  }
  return status_;
}

bool RealGeneralizedEigenSolver::pair_start(int j) const {
  check_computed();
  return alphai_(j) > 0.0 && j + 1 < n_;
}

const MatrixXd& RealGeneralizedEigenSolver::packed_eigenvectors() const {
  check_vectors();
  return vr_;
}

MatrixXd RealGeneralizedEigenSolver::take_packed_eigenvectors() {
  check_vectors();
  vectors_taken_ = true;
  return std::move(vr_);
}

int RealGeneralizedEigenSolver::pair_member(int j) const {
  check_computed();
  return alphai_(j) > 0.0 ? 1 : alphai_(j) < 0.0 ? -1 : 0;
}

MatrixXcd RealGeneralizedEigenSolver::eigenvectors() const {
  check_vectors();
  MatrixXcd v(n_, n_);
  for (int j = 0; j < n_; ++j) {
    if (pair_start(j)) {
      for (int i = 0; i < n_; ++i) {
        v(i, j) = cdouble(vr_(i, j), vr_(i, j + 1));
        v(i, j + 1) = cdouble(vr_(i, j), -vr_(i, j + 1));
      }
      ++j;
    } else {
      v.col(j) = vr_.col(j).cast<cdouble>();
    }
  }
  return v;
}

// ---- complex ------------------------------------------------------------------------

EigenStatus ComplexGeneralizedEigenSolver::compute(const MatrixXcd& a, const MatrixXcd& b,
                                                   bool vectors) {
  check_pencil(a.rows(), a.cols(), b.rows(), b.cols());
  a_ = a;
  b_ = b;
  return solve(vectors);
}

EigenStatus ComplexGeneralizedEigenSolver::compute(MatrixXcd&& a, MatrixXcd&& b, bool vectors) {
  check_pencil(a.rows(), a.cols(), b.rows(), b.cols());
  a_ = MatrixXcd();  // a move may swap: the caller's matrices must not come back holding ours
  b_ = MatrixXcd();
  a_ = std::move(a);
  b_ = std::move(b);
  const EigenStatus st = solve(vectors);
  a_ = MatrixXcd();
  b_ = MatrixXcd();
  return st;
}

EigenStatus ComplexGeneralizedEigenSolver::solve(bool vectors) {
  n_ = static_cast<int>(a_.rows());
  vectors_taken_ = false;
  const double norm_a = a_.norm(), norm_b = b_.norm();
  alpha_.resize(n_);
  beta_.resize(n_);
  vr_.resize(vectors ? n_ : 1, vectors ? n_ : 1);
  rwork_.resize(static_cast<std::size_t>(std::max(1, 8 * n_)));
  const char jobvl = 'N', jobvr = vectors ? 'V' : 'N';
  const int ld = std::max(n_, 1), ldvl = 1, ldvr = vectors ? ld : 1;
  int info = 0;
  if (lwork_n_ != n_ || vectors != have_vectors_) {
    cdouble query = 0.0;
    const int minus_one = -1;
    cdouble dummy = 0.0;
    zggev_(&jobvl, &jobvr, &n_, a_.data(), &ld, b_.data(), &ld, alpha_.data(), beta_.data(), &dummy,
           &ldvl, vr_.data(), &ldvr, &query, &minus_one, rwork_.data(), &info, 1, 1);
    lwork_ = std::max(static_cast<int>(query.real()), std::max(1, 2 * n_));
    work_.resize(static_cast<std::size_t>(lwork_));
    lwork_n_ = n_;
  }
  have_vectors_ = vectors;
  cdouble dummy = 0.0;
  zggev_(&jobvl, &jobvr, &n_, a_.data(), &ld, b_.data(), &ld, alpha_.data(), beta_.data(), &dummy,
         &ldvl, vr_.data(), &ldvr, work_.data(), &lwork_, rwork_.data(), &info, 1, 1);
  status_ = status_of(info, n_);
  const double tol = tolerance_ >= 0.0 ? tolerance_ : default_infinite_tolerance(n_);
  eigenvalues_.resize(n_);
  infinite_.assign(static_cast<std::size_t>(n_), false);
  indeterminate_ = 0;
  for (int j = 0; j < n_; ++j) {
    indeterminate_ +=
        is_indeterminate(std::abs(alpha_(j)), std::abs(beta_(j)), norm_a, norm_b, tol);
    const bool inf = is_infinite(std::abs(alpha_(j)), std::abs(beta_(j)), norm_a, norm_b, tol);
    infinite_[static_cast<std::size_t>(j)] = inf;
    eigenvalues_(j) =
        inf ? cdouble(std::numeric_limits<double>::infinity(), 0.0) : alpha_(j) / beta_(j);
  }
  return status_;
}

const MatrixXcd& ComplexGeneralizedEigenSolver::eigenvectors() const {
  check_vectors();
  return vr_;
}

MatrixXcd ComplexGeneralizedEigenSolver::take_eigenvectors() {
  check_vectors();
  vectors_taken_ = true;
  return std::move(vr_);
}

// ---- what both solvers share --------------------------------------------------------

void GeneralizedEigenResult::check_computed() const {
  if (status_ == EigenStatus::not_computed) throw std::logic_error("eigensolver: not computed");
}

void GeneralizedEigenResult::check_vectors() const {
  check_computed();
  if (!have_vectors_) throw std::logic_error("eigensolver: eigenvectors were not requested");
  if (vectors_taken_) throw std::logic_error("eigensolver: eigenvectors were taken out");
}

const VectorXcd& GeneralizedEigenResult::eigenvalues() const {
  check_computed();
  return eigenvalues_;
}

const std::vector<bool>& GeneralizedEigenResult::infinite() const {
  check_computed();
  return infinite_;
}

int GeneralizedEigenResult::indeterminate_count() const {
  check_computed();
  return indeterminate_;
}

int GeneralizedEigenResult::infinite_count() const {
  check_computed();
  int count = 0;
  for (bool b : infinite_) count += b ? 1 : 0;
  return count;
}

}  // namespace dynalist::numeric
