// Segment 3's assembly of the synthesized pencil and the rebuild of its eigenvectors
// on the spatial coordinates (METHOD.md, "Segment 3" to "Transformed eigenvectors"), shared by
// synthesize() (segment3.cpp) and the hunting sweep's continuation (hunt/continued_sweep.cpp),
// which assembles the same pencil at every speed without going through the whole segment.
//
// Per instance k the local basis Z_k maps the instance's share of the system coordinates,
// [v_i ; x_i ; eta_k], to its ordered state z_k = [v_nf ; v_f ; x_nf ; x_f]:
//
//     Z_k = | E_k  0    0     |     E_k: the instance's non-free coordinates in terms of
//           | 0    0    Psi_v |          the independent non-free ones (coupling.hpp)
//           | 0    E_k  0     |
//           | 0    0    Psi_x |
//
// i.e. Z_k = T_k T_c,k of METHOD.md, and the instance adds Z_k^T A_k Z_k (plain transpose)
// to the system. In the real form Psi's conjugate column pairs (psi, conj psi) are replaced
// by (Re psi, Im psi): Z_k S with S non-singular, the same eigenvalues from a real pencil.
// The eigenvector rebuild goes through z_k = Z_k w, so it does not depend on the basis.
//
// Z_k is mostly zero (N_in columns for E_k where an instance has a few non-free coordinates;
// 3.6 MB for the 199 instances of a 50-car train with 6 truck modes kept), so it is not held:
// Assembled keeps its two dense parts, E_k and Psi_k (a few kB each), and local_basis()
// writes Z_k out for one instance when a product needs it, the same matrix as assemble()
// used, so the products give the same bits as with a stored Z_k.
#pragma once

#include <optional>
#include <vector>

#include "numeric/coupling.hpp"
#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

// The kept modes as a real basis (Re psi, Im psi for each conjugate pair, in the columns of
// the pair's two members), then the component's static vectors (component_data.hpp), or
// nothing if some conjugate pair is not whole.
std::optional<MatrixXd> real_mode_basis(const ComponentData& c);
// The kept modes and then the static vectors, complex: the columns Psi of the instance's basis.
MatrixXcd mode_columns(const ComponentData& c);

// The synthesized pencil (lambda A + B) w = 0 of METHOD.md and the parts of the bases Z_k
// that built it.
template <class S>
struct Assembled {
  EigenMatrix<S> a, b;
  std::vector<MatrixXd> nonfree_map;  // E_k (Coupling::nonfree_map)
  std::vector<EigenMatrix<S>> modes;  // Psi_k, as given to assemble()
  std::vector<int> eta_offset;        // first system index of eta_k
  int independent = 0;                // N_in
};

// psi[k]: instance k's kept modes (2*NFREE x m_k), real basis or complex modes.
template <class S>
Assembled<S> assemble(const Coupling& cp, const std::vector<EigenMatrix<S>>& psi);

// The pencil once more from sys's own E_k and Psi_k, bit for bit the one assemble() gave
// (segment 3 hands that one to the solver and needs the unscaled pencil again for the
// residuals); it does not read the coupling's elimination.
template <class S>
void assemble_again(const Coupling& cp, const Assembled<S>& sys, EigenMatrix<S>& a,
                    EigenMatrix<S>& b);

// Z_k of an instance from its E_k and Psi_k (N_in = ni), dense (2 * ordered x 2 N_in + m_k).
template <class S>
EigenMatrix<S> instance_basis(const Instance& inst, const MatrixXd& e, const EigenMatrix<S>& psi,
                              int ni);

// The system index of each local coordinate [v_i ; x_i ; eta_k] of an instance whose eta_k
// starts at eta_offset.
std::vector<int> system_indices(int ni, int eta_offset, int modes);

// Adds an instance's share Z_k^T A_k Z_k (and B's) at those indices.
template <class S>
void add_share(const std::vector<int>& global, const EigenMatrix<S>& a_local,
               const EigenMatrix<S>& b_local, EigenMatrix<S>& a, EigenMatrix<S>& b);

// Z_k of instance k, dense (2 * ordered x 2 N_in + m_k).
template <class S>
EigenMatrix<S> local_basis(const Coupling& cp, const Assembled<S>& sys, std::size_t k);

// The spatial coordinates of all instances from the upper and the lower half of the state,
// for every column of v (system coordinates): a few matrix products.
template <class S>
void spatial_halves(const Coupling& cp, const Assembled<S>& sys, const EigenMatrix<S>& v,
                    EigenMatrix<S>& upper, EigenMatrix<S>& lower);

// One root's spatial eigenvector from its two halves (see assembly.cpp for zero roots):
// u = upper / lambda (velocity_half, METHOD.md) or u = lower.
VectorXcd rebuild(const VectorXcd& upper, const VectorXcd& lower, cdouble lambda, bool zero,
                  bool velocity_half);

// Column j of a product X = M * V with V in LAPACK's real packing of eigenvectors (dggev):
// member 0 a real root, +1 the first of a pair (x = V(:,j) + i V(:,j+1)), -1 the second
// (its conjugate).
VectorXcd packed_column(const MatrixXd& x, Eigen::Index j, int member);

// Normalised on the component of largest modulus (the first such), set to exactly 1;
// `dominant` receives its index.
std::vector<cdouble> normalised(const VectorXcd& u, int& dominant);
// The index normalised() scales to 1: the first component of largest modulus, the hypot taken
// only of components whose square is within 1e-12 of the largest (see normalised()); -1 when
// every component is zero.
Eigen::Index dominant_component(const cdouble* u, Eigen::Index n);

}  // namespace dynalist::numeric
