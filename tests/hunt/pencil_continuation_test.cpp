// PencilContinuation: Newton continuation of a real pencil's eigendecomposition, checked
// against QZ on the new pencil (eigenvalues, residuals), and for its refusals.
#include "hunt/continuation/pencil_continuation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "numeric/state_form.hpp"

namespace dynalist::hunt {
namespace {

using numeric::build_state_form;
using numeric::EigenStatus;
using numeric::RealGeneralizedEigenSolver;
using numeric::solve_pencil;

MatrixXd random_matrix(int n, std::mt19937& rng) {
  std::normal_distribution<double> d;
  MatrixXd m(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m(i, j) = d(rng);
  return m;
}

// A damped, non-symmetric structure in the state form of METHOD.md (as segment 1 sees it).
void structure(int dof, std::mt19937& rng, MatrixXd& m, MatrixXd& c, MatrixXd& k) {
  const MatrixXd r = random_matrix(dof, rng);
  m = r * r.transpose() + dof * MatrixXd::Identity(dof, dof);
  const MatrixXd s = random_matrix(dof, rng);
  k = 10.0 * (s * s.transpose() + dof * MatrixXd::Identity(dof, dof)) + random_matrix(dof, rng);
  c = 0.05 * random_matrix(dof, rng).cwiseAbs();
}

// Largest distance from each root of `got` to the nearest root of `want`, relative to |want|.
double worst_root_error(const VectorXcd& got, const VectorXcd& want) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < want.size(); ++i) {
    double best = INFINITY;
    for (Eigen::Index j = 0; j < got.size(); ++j) best = std::min(best, std::abs(got(j) - want(i)));
    worst = std::max(worst, best / std::max(1.0, std::abs(want(i))));
  }
  return worst;
}

struct Pencil {
  MatrixXd a, b;
};

Pencil state_pencil(const MatrixXd& m, const MatrixXd& c, const MatrixXd& k) {
  Pencil p;
  build_state_form(m, c, k, p.a, p.b);
  return p;
}

PencilContinuation started(const Pencil& p) {
  RealGeneralizedEigenSolver qz;
  EXPECT_EQ(solve_pencil(qz, p.a, p.b, true), EigenStatus::ok);
  PencilContinuation cont;
  EXPECT_TRUE(cont.start(qz));
  return cont;
}

VectorXcd qz_roots(const Pencil& p) {
  RealGeneralizedEigenSolver qz;
  EXPECT_EQ(solve_pencil(qz, p.a, p.b, false), EigenStatus::ok);
  return qz.eigenvalues();
}

TEST(PencilContinuation, SamePencilConvergesAtOnce) {
  std::mt19937 rng(1);
  MatrixXd m, c, k;
  structure(10, rng, m, c, k);
  const Pencil p = state_pencil(m, c, k);
  PencilContinuation cont = started(p);
  ASSERT_EQ(cont.compute(p.a, p.b), ContinuationStatus::converged);
  EXPECT_LE(cont.iterations(), 2);
  EXPECT_LT(cont.residual(), 1e-13);
  EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-12);
}

// A sweep: the damping grows step by step; every step is continued from the last one and
// must give QZ's roots of the new pencil.
TEST(PencilContinuation, FollowsASweepOfDamping) {
  for (unsigned seed = 2; seed < 8; ++seed) {
    std::mt19937 rng(seed);
    MatrixXd m, c, k;
    structure(12, rng, m, c, k);
    const MatrixXd dc = 0.002 * random_matrix(12, rng);
    PencilContinuation cont = started(state_pencil(m, c, k));
    for (int step = 1; step <= 20; ++step) {
      const Pencil p = state_pencil(m, c + step * dc, k);
      ASSERT_EQ(cont.compute(p.a, p.b), ContinuationStatus::converged)
          << "seed " << seed << " step " << step;
      EXPECT_LT(cont.residual(), 1e-12);
      EXPECT_LE(cont.iterations(), 5);
      EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-10);
      // Every root of QZ is found once: the pair structure matches too.
      EXPECT_LT(worst_root_error(qz_roots(p), cont.eigenvalues()), 1e-10);
    }
  }
}

TEST(PencilContinuation, EigenvectorsSatisfyThePencil) {
  std::mt19937 rng(9);
  MatrixXd m, c, k;
  structure(8, rng, m, c, k);
  PencilContinuation cont = started(state_pencil(m, c, k));
  const Pencil p = state_pencil(m, 1.3 * c, k);
  ASSERT_EQ(cont.compute(p.a, p.b), ContinuationStatus::converged);
  const MatrixXcd x = cont.eigenvectors();
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const cdouble l = cont.eigenvalues()(j);
    const VectorXcd r = (l * p.a.cast<cdouble>() + p.b.cast<cdouble>()) * x.col(j);
    EXPECT_LT(r.norm() / ((std::abs(l) * p.a.norm() + p.b.norm()) * x.col(j).norm()), 1e-12);
    if (cont.pair_members()[static_cast<std::size_t>(j)] == 1) {
      EXPECT_GT(l.imag(), 0.0);
      EXPECT_EQ(cont.eigenvalues()(j + 1), std::conj(l));
    }
  }
}

// x twice on the diagonal: two identical structures, uncoupled until a test couples them.
MatrixXd twin(const MatrixXd& x) {
  MatrixXd y = MatrixXd::Zero(2 * x.rows(), 2 * x.cols());
  y.topLeftCorner(x.rows(), x.cols()) = x;
  y.bottomRightCorner(x.rows(), x.cols()) = x;
  return y;
}

// Two identical structures, coupled by a hair (two identical trucks under one body): every
// root is doubled to 1e-10. Newton alone would divide rounding by that gap; the clusters are
// separated exactly, and the roots are QZ's. With damping heavy enough for real roots too
// (overdamped, as the wheelsets at low speed), where pairs also split into real roots.
TEST(PencilContinuation, SeparatesNearDoubleRoots) {
  for (const double damping : {0.05, 4000.0}) {
    std::mt19937 rng(13);
    MatrixXd m1, c1, k1;
    structure(5, rng, m1, c1, k1);
    c1 *= damping;
    MatrixXd k = twin(k1);
    k(0, 5) = k(5, 0) = 1e-10 * k1(0, 0);
    const MatrixXd m = twin(m1), c = twin(c1), dc = 0.003 * twin(c1);
    PencilContinuation cont = started(state_pencil(m, c, k));
    int restarts = 0, converged = 0;
    for (int step = 1; step <= 15; ++step) {
      const Pencil p = state_pencil(m, c + step * dc, k);
      if (cont.compute(p.a, p.b, step > 1 ? 1.0 : 0.0) != ContinuationStatus::converged) {
        // Allowed where a pair splits into two real roots (no smooth continuation there):
        // the caller starts again from QZ, as the sweep does.
        // Even the polish of a QZ start may refuse (a pair at its split point): then the
        // caller keeps QZ's answer. Either way the continuation must not return wrong roots.
        ++restarts;
        cont = started(p);
        if (cont.compute(p.a, p.b) != ContinuationStatus::converged) continue;
      }
      ++converged;
      EXPECT_LT(cont.residual(), 1e-12);
      EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-9);
      EXPECT_LT(worst_root_error(qz_roots(p), cont.eigenvalues()), 1e-9);
    }
    EXPECT_LE(restarts, 3) << "damping " << damping;
    EXPECT_GE(converged, 12) << "damping " << damping;
  }
}

// The prediction's order, on the twin structure with every root doubled to 1e-12 (as the two
// trucks double theirs): each pair of roots is a cluster whose basis diagonalise_clusters()
// chooses anew at every step. A parabola through the last three solutions, the clusters
// aligned by least squares, leaves Newton so little to do that one step reaches the residual
// tolerance where the secant needs two. Without the alignment the parabola fails that.
TEST(PencilContinuation, AParabolaThroughThreeSolutionsSavesNewtonSteps) {
  std::mt19937 rng(14);
  MatrixXd m1, c1, k1;
  structure(5, rng, m1, c1, k1);
  MatrixXd k = twin(k1);
  k(0, 5) = k(5, 0) = 1e-12 * k1(0, 0);
  const MatrixXd m = twin(m1), c = twin(c1), dc = 0.001 * twin(c1);
  int steps[2] = {0, 0};
  for (const int parabola : {0, 1}) {
    PencilContinuation cont = started(state_pencil(m, c, k));
    for (int step = 1; step <= 30; ++step) {
      const Pencil p = state_pencil(m, c + step * dc, k);
      ASSERT_EQ(cont.compute(p.a, p.b, step > 1 ? 1.0 : 0.0, parabola ? 1.0 : 0.0),
                ContinuationStatus::converged)
          << "parabola " << parabola << " step " << step;
      EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-9);
      if (step > 3) steps[parabola] += cont.iterations();
      if (parabola && step > 3) {
        EXPECT_LE(cont.iterations(), 2) << "step " << step;
      }
    }
  }
  EXPECT_LT(steps[1], steps[0]);
  std::printf("Newton steps after the third: secant %d, parabola %d\n", steps[0], steps[1]);
  RecordProperty("secant_steps", steps[0]);
  RecordProperty("parabola_steps", steps[1]);
}

// The same for overdamped twins, whose doubled roots are real (the wheelsets' at low speed),
// coupled enough (1e-6) that each real cluster is separated anew at every step, in closed form
// (diagonalise_real_pair), and aligned by its own 2 x 2 least squares (align_real_pair). From
// the parabola one Newton step and a residual check suffice; roots and residuals as QZ's.
// Without the alignment the test fails (ten failures: two Newton steps or more).
TEST(PencilContinuation, AParabolaFollowsRealNearDoubleRoots) {
  std::mt19937 rng(14);
  MatrixXd m1, c1, k1;
  structure(5, rng, m1, c1, k1);
  c1 *= 4000.0;
  MatrixXd k = twin(k1);
  k(0, 5) = k(5, 0) = 1e-6 * k1(0, 0);
  const MatrixXd m = twin(m1), c = twin(c1), dc = 0.001 * twin(c1);
  PencilContinuation cont = started(state_pencil(m, c, k));
  int real_roots = 0;
  for (int j = 0; j < cont.size(); ++j)
    real_roots += cont.pair_members()[static_cast<std::size_t>(j)] == 0;
  ASSERT_GE(real_roots, 4) << "the structure must have real double roots";
  for (int step = 1; step <= 30; ++step) {
    const Pencil p = state_pencil(m, c + step * dc, k);
    ASSERT_EQ(cont.compute(p.a, p.b, step > 1 ? 1.0 : 0.0, 1.0), ContinuationStatus::converged)
        << "step " << step;
    EXPECT_LT(cont.residual(), 1e-12);
    EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-9);
    EXPECT_LT(worst_root_error(qz_roots(p), cont.eigenvalues()), 1e-9);
    if (step > 3) {
      EXPECT_LE(cont.iterations(), 2) << "step " << step;
    }
  }
}

// A change of coordinates between two pencils (what a new component basis does to the
// synthesized pencil): told about it, the continuation converges as if nothing happened.
TEST(PencilContinuation, FollowsAChangeOfCoordinates) {
  std::mt19937 rng(10);
  MatrixXd m, c, k;
  structure(9, rng, m, c, k);
  const Pencil p0 = state_pencil(m, c, k);
  PencilContinuation cont = started(p0);
  MatrixXd s = MatrixXd::Identity(18, 18);
  s.bottomRightCorner(10, 10) += 0.3 * random_matrix(10, rng);
  const MatrixXd si = s.inverse();
  const Pencil p1{si.transpose() * p0.a * si, si.transpose() * p0.b * si};
  cont.change_coordinates(8, s.bottomRightCorner(10, 10));
  ASSERT_EQ(cont.compute(p1.a, p1.b), ContinuationStatus::converged);
  EXPECT_LE(cont.iterations(), 3);
  EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p0)), 1e-10);
}

// Too far: a different pencil altogether. It must say so, not return some roots.
TEST(PencilContinuation, RefusesAPencilTooFarAway) {
  std::mt19937 rng(11);
  MatrixXd m, c, k;
  structure(10, rng, m, c, k);
  PencilContinuation cont = started(state_pencil(m, c, k));
  MatrixXd m2, c2, k2;
  structure(10, rng, m2, c2, k2);
  const Pencil far = state_pencil(m2, c2, k2);
  const ContinuationStatus st = cont.compute(far.a, far.b);
  if (st == ContinuationStatus::converged) {
    // Converging from far away is allowed only onto the right answer.
    EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(far)), 1e-10);
  } else {
    EXPECT_EQ(st, ContinuationStatus::not_converged);
  }
}

TEST(PencilContinuation, RefusesInfiniteRootsAndMisuse) {
  std::mt19937 rng(12);
  MatrixXd m, c, k;
  structure(4, rng, m, c, k);
  m.row(3).setZero();
  m.col(3).setZero();  // a massless coordinate: infinite roots
  const Pencil p = state_pencil(m, c, k);
  RealGeneralizedEigenSolver qz;
  ASSERT_EQ(solve_pencil(qz, p.a, p.b, true), EigenStatus::ok);
  PencilContinuation cont;
  EXPECT_FALSE(cont.start(qz));
  EXPECT_EQ(cont.status(), ContinuationStatus::not_started);
  EXPECT_THROW(cont.compute(p.a, p.b), std::logic_error);
}

// lambda I - M with M = [[-1, 1], [t, -1]]: roots -1 +- sqrt(t), a pair for t < 0, two real
// roots for t > 0, meeting at -1 for t = 0 (in the pencil form lambda A + B, A = I, B = -M).
Pencil meeting_roots(double t) {
  Pencil p;
  p.a = MatrixXd::Identity(2, 2);
  p.b.resize(2, 2);
  p.b << 1.0, -1.0, -t, 1.0;
  return p;
}

// Two real roots 2e-5 apart that become a pair as the pencil moves: they are merged into a
// pair within the continuation (no QZ), once Newton's steps are small.
TEST(PencilContinuation, MergesTwoRealRootsIntoAPair) {
  PencilContinuation cont = started(meeting_roots(1e-10));
  ASSERT_EQ(cont.pair_members()[0], 0);
  ASSERT_EQ(cont.pair_members()[1], 0);
  const Pencil next = meeting_roots(-1e-10);
  ASSERT_EQ(cont.compute(next.a, next.b), ContinuationStatus::converged);
  EXPECT_EQ(cont.pair_members()[0], 1);
  EXPECT_EQ(cont.pair_members()[1], -1);
  EXPECT_NEAR(cont.eigenvalues()(0).real(), -1.0, 1e-14);
  EXPECT_NEAR(cont.eigenvalues()(0).imag(), 1e-5, 1e-14);
  EXPECT_LE(cont.residual(), 1e-14);
}

// A pair 3e-8 off the real axis (relative), the way rounding presents a real double root,
// that has two real roots at the next parameter: split within the continuation.
TEST(PencilContinuation, SplitsANearRealPairIntoTwoRealRoots) {
  PencilContinuation cont = started(meeting_roots(-1e-15));
  ASSERT_EQ(cont.pair_members()[0], 1);
  const Pencil next = meeting_roots(1e-15);
  ASSERT_EQ(cont.compute(next.a, next.b), ContinuationStatus::converged);
  EXPECT_EQ(cont.pair_members()[0], 0);
  EXPECT_EQ(cont.pair_members()[1], 0);
  const double hi = std::max(cont.eigenvalues()(0).real(), cont.eigenvalues()(1).real());
  const double lo = std::min(cont.eigenvalues()(0).real(), cont.eigenvalues()(1).real());
  EXPECT_NEAR(hi, -1.0 + std::sqrt(1e-15), 1e-15);
  EXPECT_NEAR(lo, -1.0 - std::sqrt(1e-15), 1e-15);
  EXPECT_EQ(cont.eigenvalues()(0).imag(), 0.0);
  EXPECT_LE(cont.residual(), 1e-14);
  // The same at a pair's distance from the axis that is not rounding's (1e-5): the split
  // waits for a small Newton step (the first step's block is the iterate's, not yet the
  // pencil's), then gives the two real roots.
  PencilContinuation far = started(meeting_roots(-1e-10));
  const Pencil across = meeting_roots(1e-10);
  ASSERT_EQ(far.compute(across.a, across.b), ContinuationStatus::converged);
  EXPECT_GE(far.iterations(), 2);
  EXPECT_EQ(far.pair_members()[0], 0);
  EXPECT_EQ(far.pair_members()[1], 0);
  EXPECT_NEAR(std::max(far.eigenvalues()(0).real(), far.eigenvalues()(1).real()), -1.0 + 1e-5,
              1e-15);
  EXPECT_NEAR(std::min(far.eigenvalues()(0).real(), far.eigenvalues()(1).real()), -1.0 - 1e-5,
              1e-15);
}

// The cheaper seed, the standard eigenproblem of -A^-1 B (dgeev): once polished by compute()
// it gives QZ's roots with residuals at the tolerance, and it refuses a singular A.
TEST(PencilContinuation, StartsFromTheStandardEigenproblem) {
  std::mt19937 rng(31);
  MatrixXd m, c, k;
  structure(12, rng, m, c, k);
  const Pencil p = state_pencil(m, c, k);
  PencilContinuation cont;
  ASSERT_TRUE(cont.start(p.a, p.b));
  ASSERT_EQ(cont.compute(p.a, p.b), ContinuationStatus::converged);
  EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(p)), 1e-12);
  EXPECT_LE(cont.residual(), PencilContinuation::residual_tolerance_default);
  int pairs = 0;
  for (int j = 0; j < cont.size(); ++j)
    pairs += cont.pair_members()[static_cast<std::size_t>(j)] == 1;
  EXPECT_EQ(pairs, 12);  // lightly damped: every root in a pair
  // And it continues from there like a QZ seed.
  c *= 1.01;
  const Pencil next = state_pencil(m, c, k);
  ASSERT_EQ(cont.compute(next.a, next.b), ContinuationStatus::converged);
  EXPECT_LT(worst_root_error(cont.eigenvalues(), qz_roots(next)), 1e-12);

  MatrixXd singular = p.a;
  singular.row(3).setZero();
  singular.col(3).setZero();
  PencilContinuation refused;
  EXPECT_FALSE(refused.start(singular, p.b));
  EXPECT_EQ(refused.status(), ContinuationStatus::not_started);
}

}  // namespace
}  // namespace dynalist::hunt
