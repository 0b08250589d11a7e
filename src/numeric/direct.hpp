// The directly coupled system: no modes, no truncation. The instances' spatial M, C, K
// (block diagonal) are taken to ordered coordinates with PHI, q_d is eliminated with the
// same G / IARANG as segment 3 (same checks, same diagnostics), and the 2N state problem
// of the remaining N = (ordered coordinates) - NROWG coordinates is solved.
// With every mode kept, segment 3 must reproduce these roots (METHOD.md, "Exactness").
// The hunting analysis sweeps the speed with it: only DAMP changes with V, so
// CoupledSystem::reduction lets a sweep re-reduce C cheaply (reduce_spatial) and call
// system_roots.
#pragma once

#include <vector>

#include "deck/matrix.hpp"
#include "deck/model.hpp"
#include "diag/diagnostic.hpp"
#include "numeric/component_data.hpp"

namespace dynalist::numeric {

struct CoupledSystem {
  // In the independent coordinates q_i (vector B from NROWG + 1 on): N x N.
  deck::Matrix mass, damping, stiffness;
  // u = reduction * q_i: spatial coordinates of all instances (sum NJ) x N.
  deck::Matrix reduction;
  double g_dependent_condition = 1.0;
};

// Validates like segment 3 (PRENAM, G, IARANG) and eliminates q_d.
CoupledSystem couple_directly(const std::vector<ComponentData>& components, const deck::Segment3& s,
                              const deck::Origins& origins, diag::Sink& sink);

// L^T X L for a block-diagonal spatial matrix X given per instance (PRENAM order):
// what couple_directly does to M, C and K.
deck::Matrix reduce_spatial(const CoupledSystem& system, const std::vector<deck::Matrix>& blocks);

// Roots of M x'' + C x' + K x = 0 through the state form of METHOD.md (dggev, no
// eigenvectors), infinite ones dropped (counted in *dropped_infinite if given), in print
// order (descending modulus, negative imaginary part first).
std::vector<cdouble> system_roots(const deck::Matrix& mass, const deck::Matrix& damping,
                                  const deck::Matrix& stiffness, int* dropped_infinite = nullptr);

// couple_directly + system_roots.
std::vector<cdouble> direct_coupled_roots(const std::vector<ComponentData>& components,
                                          const deck::Segment3& s, const deck::Origins& origins,
                                          diag::Sink& sink, int* dropped_infinite = nullptr);

}  // namespace dynalist::numeric
