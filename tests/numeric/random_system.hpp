// Test data: random damped, non-symmetric components and a random valid constraint set,
// shaped like the TVS car (a body with rigid-body coordinates, trucks constrained to it)
// but with dense, permuted PHI so that nothing relies on PHI = a permutation.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "deck/model.hpp"
#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric::testing {

struct RandomComponent {
  deck::Component component;
  std::vector<int> interface;  // spatial coordinates (0-based) PHI maps from non-free only
};

// nj = ncon + nrigs + nfree. M SPD; C = PSD + non-symmetric part; K = SPD + non-symmetric
// part (creep-like), unless `grounded` is false (then C = K = 0: a free rigid body).
inline RandomComponent random_component(std::mt19937& rng, double name, int ncon, int nrigs,
                                        int nfree, bool grounded = true) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const int nn = ncon + nrigs, nj = nn + nfree;
  auto random = [&](int r, int c) {
    MatrixXd m(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) m(i, j) = n01(rng);
    return m;
  };
  const MatrixXd rm = random(nj, nj), rc = random(nj, nj), rk = random(nj, nj);
  MatrixXd m = rm.transpose() * rm + nj * MatrixXd::Identity(nj, nj);
  MatrixXd c = 0.3 * rc.transpose() * rc + 0.2 * random(nj, nj);
  MatrixXd k = 10.0 * (rk.transpose() * rk + MatrixXd::Identity(nj, nj)) + 2.0 * random(nj, nj);
  if (!grounded) c.setZero(), k.setZero();

  // PHI before permutation: interface rows see only the non-free ordered coordinates.
  MatrixXd phi = MatrixXd::Zero(nj, nj);
  phi.topLeftCorner(nn, nn) = random(nn, nn) + 3.0 * MatrixXd::Identity(nn, nn);
  phi.bottomLeftCorner(nfree, nn) = 0.5 * random(nfree, nn);
  phi.bottomRightCorner(nfree, nfree) =
      random(nfree, nfree) + 3.0 * MatrixXd::Identity(nfree, nfree);
  std::vector<int> perm(static_cast<std::size_t>(nj));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  MatrixXd permuted(nj, nj);
  for (int i = 0; i < nj; ++i) permuted.row(perm[static_cast<std::size_t>(i)]) = phi.row(i);

  RandomComponent out;
  out.component.comnam = name;
  out.component.nj = nj;
  out.component.ncon = ncon;
  out.component.nrigs = nrigs;
  out.component.nfree = nfree;
  out.component.amass = to_dense(m);
  out.component.damp = to_dense(c);
  out.component.stiff = to_dense(k);
  out.component.phi = to_dense(permuted);
  for (int f = 0; f < nfree; ++f) out.component.ncorcn.push_back(f + 1);
  for (int i = 0; i < nn; ++i) out.interface.push_back(perm[static_cast<std::size_t>(i)]);
  return out;
}

// PRENAM body, truck, truck: each truck's NCON constraint coordinates depend on its own
// interface and the body's; G_d (the trucks' constraint coordinates, shuffled) is dense.
inline deck::Segment3 random_constraints(std::mt19937& rng, const RandomComponent& body,
                                         const RandomComponent& truck) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const int nb = body.component.nj, nt = truck.component.nj, ncon = truck.component.ncon;
  deck::Segment3 s;
  s.prenam = {body.component.comnam, truck.component.comnam, truck.component.comnam};
  s.ncomp = 3;
  s.nrowg = 2 * ncon;
  s.g = deck::Matrix(s.nrowg, nb + 2 * nt);
  for (int t = 0; t < 2; ++t) {
    for (int r = t * ncon; r < (t + 1) * ncon; ++r) {
      for (int i : truck.interface)
        s.g(r, nb + t * nt + i) =
            n01(rng) + (i == truck.interface[static_cast<std::size_t>(r - t * ncon)] ? 3.0 : 0.0);
      for (int i : body.interface) s.g(r, i) = n01(rng);
    }
  }
  // Vector A: body ordered, truck 1 ordered, truck 2 ordered. Dependent: the trucks'
  // constraint coordinates (the first NCON of each truck), in shuffled order first.
  const int ob = body.component.ncon + body.component.nrigs + body.component.nfree;
  const int ot = truck.component.ncon + truck.component.nrigs + truck.component.nfree;
  std::vector<int> dependent, rest;
  for (int a = 0; a < ob + 2 * ot; ++a) {
    const bool dep = a >= ob && (a - ob) % ot < ncon;
    (dep ? dependent : rest).push_back(a);
  }
  std::shuffle(dependent.begin(), dependent.end(), rng);
  std::shuffle(rest.begin(), rest.end(), rng);
  dependent.insert(dependent.end(), rest.begin(), rest.end());
  s.iarang.assign(dependent.size(), 0);
  for (std::size_t b = 0; b < dependent.size(); ++b) {
    s.iarang[static_cast<std::size_t>(dependent[b])] = static_cast<int>(b) + 1;
  }
  return s;
}

}  // namespace dynalist::numeric::testing
