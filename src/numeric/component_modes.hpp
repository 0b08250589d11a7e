// Segment 1's two halves, for callers that solve the free-coordinate pencil their own way (the
// hunting sweep continues it from speed to speed instead of running QZ each time):
// the pencil of a component, and the modes of its solution stored as segment 1 stores them.
#pragma once

#include <vector>

#include "model/steps.hpp"
#include "numeric/component_data.hpp"
#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

// The component's input as its ComponentData holds it (name, sizes, M, C, K, PHI), no modes.
void store_input(ComponentData& out, const model::Component& c);

// The 2*NFREE state pencil (lambda A + B) z = 0 of the component's free coordinates:
// PHI_f^T (M, C, K) PHI_f in the state form of state_form.hpp.
void free_state_pencil(const model::Component& c, MatrixXd& a, MatrixXd& b);

// The same for a component called again with the PHI, M and K of the last call (a speed
// sweep's truck, whose speed changes C alone): PHI_f^T M PHI_f and PHI_f^T K PHI_f are kept
// in the cache and formed again only when PHI, M or K differ. Every product is the one above,
// so the pencil has its bits.
struct FreeStateCache {
  MatrixXd phi, mass, stiffness;  // the inputs of the kept products
  int first_free = -1;
  MatrixXd phi_f, mff, kff;
};
void free_state_pencil(const model::Component& c, MatrixXd& a, MatrixXd& b, FreeStateCache& cache);

// Stores a solution of that pencil into `out` as segment 1 does: every mode normalised so
// that its lower half's component of largest modulus is exactly 1, each conjugate pair's
// second member set to the exact conjugate of the first, infinite roots dropped (counted),
// the rest in mode order. member[j]: 0 real, +1 first of a pair (its partner is j + 1),
// -1 second; vectors: complex columns (as RealGeneralizedEigenSolver::eigenvectors()).
void store_modes(ComponentData& out, const VectorXcd& values, MatrixXcd vectors,
                 const std::vector<int>& member, const std::vector<bool>& infinite);

}  // namespace dynalist::numeric
