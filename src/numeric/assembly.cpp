// Segment 3's assembly and eigenvector rebuild: see assembly.hpp.
#include "numeric/assembly.hpp"

#include <algorithm>
#include <cmath>

#include "numeric/gemm.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::numeric {

// The kept modes as a real basis, or nothing if some conjugate pair is not whole.
std::optional<MatrixXd> real_mode_basis(const ComponentData& c) {
  const auto psi = view(c.eigenvectors);
  const int m = c.mode_count();
  MatrixXd basis(psi.rows(), m);
  std::vector<bool> done(static_cast<std::size_t>(m), false);
  for (int j = 0; j < m; ++j) {
    if (done[static_cast<std::size_t>(j)]) continue;
    const cdouble lj = c.eigenvalues[static_cast<std::size_t>(j)];
    // Squared moduli: the same tests without a hypot per component (the sweep reads every
    // truck basis through here at every speed).
    const double scale2 = psi.col(j).cwiseAbs2().maxCoeff();
    if (lj.imag() == 0.0) {
      if (psi.col(j).imag().cwiseAbs2().maxCoeff() > 1e-28 * scale2) return std::nullopt;
      basis.col(j) = psi.col(j).real();
      done[static_cast<std::size_t>(j)] = true;
      continue;
    }
    int partner = -1;
    for (int p = j + 1; p < m && partner < 0; ++p) {
      if (done[static_cast<std::size_t>(p)] ||
          c.eigenvalues[static_cast<std::size_t>(p)] != std::conj(lj)) {
        continue;
      }
      if ((psi.col(p) - psi.col(j).conjugate()).cwiseAbs2().maxCoeff() <= 1e-26 * scale2) {
        partner = p;
      }
    }
    if (partner < 0) return std::nullopt;
    basis.col(j) = psi.col(j).real();
    basis.col(partner) = psi.col(j).imag();
    done[static_cast<std::size_t>(j)] = done[static_cast<std::size_t>(partner)] = true;
  }
  if (c.static_vectors.cols > 0) {
    basis.conservativeResize(Eigen::NoChange, m + c.static_vectors.cols);
    basis.rightCols(c.static_vectors.cols) = view(c.static_vectors);
  }
  return basis;
}

MatrixXcd mode_columns(const ComponentData& c) {
  MatrixXcd out(c.eigenvectors.rows, c.eigenvectors.cols + c.static_vectors.cols);
  out.leftCols(c.eigenvectors.cols) = view(c.eigenvectors);
  if (c.static_vectors.cols > 0)
    out.rightCols(c.static_vectors.cols) = view(c.static_vectors).cast<cdouble>();
  return out;
}

template <class S>
EigenMatrix<S> instance_basis(const Instance& inst, const MatrixXd& e, const EigenMatrix<S>& psi,
                              int ni) {
  const int n = inst.ordered, nn = inst.nonfree, nf = n - nn;
  const int m = static_cast<int>(psi.cols());
  EigenMatrix<S> z = EigenMatrix<S>::Zero(2 * n, 2 * ni + m);
  z.block(0, 0, nn, ni) = e.cast<S>();
  z.block(n, ni, nn, ni) = e.cast<S>();
  if (m > 0) {
    z.block(nn, 2 * ni, nf, m) = psi.topRows(nf);
    z.block(n + nn, 2 * ni, nf, m) = psi.bottomRows(nf);
  }
  return z;
}

std::vector<int> system_indices(int ni, int eta_offset, int modes) {
  std::vector<int> global(static_cast<std::size_t>(2 * ni + modes));
  for (int l = 0; l < 2 * ni + modes; ++l) {
    global[static_cast<std::size_t>(l)] = l < 2 * ni ? l : eta_offset + (l - 2 * ni);
  }
  return global;
}

template <class S>
void add_share(const std::vector<int>& global, const EigenMatrix<S>& a_local,
               const EigenMatrix<S>& b_local, EigenMatrix<S>& a, EigenMatrix<S>& b) {
  const auto local = static_cast<int>(global.size());
  for (int col = 0; col < local; ++col) {
    const int gc = global[static_cast<std::size_t>(col)];
    for (int row = 0; row < local; ++row) {
      const int gr = global[static_cast<std::size_t>(row)];
      a(gr, gc) += a_local(row, col);
      b(gr, gc) += b_local(row, col);
    }
  }
}

namespace {

// Sum over the instances of Z_k^T A_k Z_k (and B), each Z_k written out for its instance
// only.
template <class S>
void add_instances(const Coupling& cp, const Assembled<S>& sys, EigenMatrix<S>& a,
                   EigenMatrix<S>& b) {
  const int ni = sys.independent;
  int size = 2 * ni;
  for (const auto& p : sys.modes) size += static_cast<int>(p.cols());
  a.setZero(size, size);
  b.setZero(size, size);
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const ComponentData& c = *inst.data;
    const int m = static_cast<int>(sys.modes[k].cols());
    const EigenMatrix<S> z = instance_basis(inst, sys.nonfree_map[k], sys.modes[k], ni);

    const auto phi = view(c.phi);
    const MatrixXd mo = phi.transpose() * view(c.mass) * phi;
    const MatrixXd co = phi.transpose() * view(c.damping) * phi;
    const MatrixXd ko = phi.transpose() * view(c.stiffness) * phi;
    MatrixXd ak, bk;
    build_state_form(mo, co, ko, ak, bk);
    const EigenMatrix<S> a_loc = z.transpose() * (ak.cast<S>() * z);
    const EigenMatrix<S> b_loc = z.transpose() * (bk.cast<S>() * z);
    add_share(system_indices(ni, sys.eta_offset[k], m), a_loc, b_loc, a, b);
  }
}

}  // namespace

template <class S>
Assembled<S> assemble(const Coupling& cp, const std::vector<EigenMatrix<S>>& psi) {
  Assembled<S> out;
  const int ni = static_cast<int>(cp.independent_nonfree.size());
  out.independent = ni;
  int size = 2 * ni;
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    out.eta_offset.push_back(size);
    size += static_cast<int>(psi[k].cols());
    out.nonfree_map.push_back(cp.nonfree_map(cp.instances[k]));
    out.modes.push_back(psi[k]);
  }
  add_instances(cp, out, out.a, out.b);
  return out;
}

template <class S>
void assemble_again(const Coupling& cp, const Assembled<S>& sys, EigenMatrix<S>& a,
                    EigenMatrix<S>& b) {
  add_instances(cp, sys, a, b);
}

template <class S>
EigenMatrix<S> local_basis(const Coupling& cp, const Assembled<S>& sys, std::size_t k) {
  return instance_basis(cp.instances[k], sys.nonfree_map[k], sys.modes[k], sys.independent);
}

template <class S>
void spatial_halves(const Coupling& cp, const Assembled<S>& sys, const EigenMatrix<S>& v,
                    EigenMatrix<S>& upper, EigenMatrix<S>& lower) {
  const int ni = sys.independent;
  upper.resize(cp.spatial_total, v.cols());
  lower.resize(cp.spatial_total, v.cols());
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const EigenMatrix<S> z = local_basis(cp, sys, k);
    const Eigen::Index m = z.cols() - 2 * ni;
    EigenMatrix<S> vl(z.cols(), v.cols());
    vl.topRows(2 * ni) = v.topRows(2 * ni);
    vl.bottomRows(m) = v.middleRows(sys.eta_offset[k], m);
    const EigenMatrix<S> state = product(z, vl);
    const EigenMatrix<S> phi = view(inst.data->phi).template cast<S>();
    upper.middleRows(inst.spatial_offset, inst.data->nj) =
        product(phi, EigenMatrix<S>(state.topRows(inst.ordered)));
    lower.middleRows(inst.spatial_offset, inst.data->nj) =
        product(phi, EigenMatrix<S>(state.bottomRows(inst.ordered)));
  }
}

// One root's spatial eigenvector: u = PHI [v_nf ; Psi_v eta] / lambda (the upper,
// "velocity" half of the state), or with Rebuild::displacement u = PHI [x_nf ; Psi_x eta]
// (the lower half).
//
// Zero roots. METHOD.md says to use the displacement half there, but with its matrices an
// eigenvector is z = [y ; lambda y] (state_form.hpp): at lambda = 0 the lower half is zero
// and the upper half carries the shape. Since the vector is normalised afterwards, the
// division by lambda only scales it; so a zero root simply skips the division (the upper
// half undivided is the limit of the velocity rebuild as lambda -> 0). Where the chosen
// half is identically zero, the other half is used.
VectorXcd rebuild(const VectorXcd& upper, const VectorXcd& lower, cdouble lambda, bool zero,
                  bool velocity_half) {
  const bool use_upper = velocity_half ? upper.squaredNorm() > 0.0 : !(lower.squaredNorm() > 0.0);
  if (!use_upper) return lower;
  return zero ? upper : VectorXcd(upper / lambda);
}

// Normalised on the component of largest modulus (the first such), set to exactly 1.
// The modulus (hypot) is taken only of components whose squared modulus is within 1e-12 of
// the largest: the first largest modulus is among them (both are accurate to a few ulps), so
// the choice is the one a hypot of every component makes, at a fraction of the cost (the sweep
// normalises every mode at every speed). Squares that underflow or overflow take every hypot.
Eigen::Index dominant_component(const cdouble* u, Eigen::Index n) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) largest = std::max(largest, std::norm(u[i]));
  const bool squares_exact = largest > 1e-290 && largest < 1e290;
  Eigen::Index at = 0;
  double best = -1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (squares_exact && !(std::norm(u[i]) >= largest * (1.0 - 1e-12))) continue;
    if (std::abs(u[i]) > best) best = std::abs(u[i]), at = i;
  }
  return best > 0.0 ? at : -1;
}

std::vector<cdouble> normalised(const VectorXcd& u, int& dominant) {
  const Eigen::Index found = dominant_component(u.data(), u.size());
  const Eigen::Index at = found < 0 ? 0 : found;
  std::vector<cdouble> out(u.data(), u.data() + u.size());
  dominant = static_cast<int>(at);
  if (found >= 0) {
    const cdouble pivot = u(at);
    for (auto& x : out) x /= pivot;
    out[static_cast<std::size_t>(at)] = cdouble(1.0, 0.0);
  }
  return out;
}

VectorXcd packed_column(const MatrixXd& x, Eigen::Index j, int member) {
  switch (member) {
    case 1:
      return x.col(j).cast<cdouble>() + cdouble(0.0, 1.0) * x.col(j + 1).cast<cdouble>();
    case -1:
      return x.col(j - 1).cast<cdouble>() - cdouble(0.0, 1.0) * x.col(j).cast<cdouble>();
    default:
      return x.col(j).cast<cdouble>();
  }
}

template Assembled<double> assemble(const Coupling&, const std::vector<MatrixXd>&);
template Assembled<cdouble> assemble(const Coupling&, const std::vector<MatrixXcd>&);
template MatrixXd instance_basis(const Instance&, const MatrixXd&, const MatrixXd&, int);
template MatrixXcd instance_basis(const Instance&, const MatrixXd&, const MatrixXcd&, int);
template void add_share(const std::vector<int>&, const MatrixXd&, const MatrixXd&, MatrixXd&,
                        MatrixXd&);
template void add_share(const std::vector<int>&, const MatrixXcd&, const MatrixXcd&, MatrixXcd&,
                        MatrixXcd&);
template void assemble_again(const Coupling&, const Assembled<double>&, MatrixXd&, MatrixXd&);
template void assemble_again(const Coupling&, const Assembled<cdouble>&, MatrixXcd&, MatrixXcd&);
template MatrixXd local_basis(const Coupling&, const Assembled<double>&, std::size_t);
template MatrixXcd local_basis(const Coupling&, const Assembled<cdouble>&, std::size_t);
template void spatial_halves(const Coupling&, const Assembled<double>&, const MatrixXd&, MatrixXd&,
                             MatrixXd&);
template void spatial_halves(const Coupling&, const Assembled<cdouble>&, const MatrixXcd&,
                             MatrixXcd&, MatrixXcd&);

}  // namespace dynalist::numeric
