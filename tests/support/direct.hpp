// The tests' reference: the directly coupled system, no modes, no truncation. The instances'
// spatial M, C, K (block diagonal) are taken to ordered coordinates with PHI, q_d is eliminated
// with the same G / IARANG as segment 3, and the N = (ordered coordinates) - NROWG coordinates
// are solved in the 1974 state form when their mass is non-singular, and otherwise in a form
// of their own, independent of the program's: coordinates with neither mass nor damping
// condensed statically, then the linearization lambda [[M, 0], [0, I]] + [[C, K], [-I, 0]]
// on [x' ; x], which is regular for a singular M.
// With every mode kept, segment 3 must reproduce these roots (METHOD.md, "Exactness").
#pragma once

#include <vector>

#include "deck/matrix.hpp"
#include "deck/model.hpp"
#include "numeric/component_data.hpp"

namespace dynalist::reference {

using numeric::cdouble;
using numeric::ComponentData;

struct CoupledSystem {
  // In the independent coordinates q_i (vector B from NROWG + 1 on): N x N.
  deck::Matrix mass, damping, stiffness;
  // u = reduction * q_i: spatial coordinates of all instances (sum NJ) x N.
  deck::Matrix reduction;
};

// Couples like segment 3 (numeric::couple) and eliminates q_d; a faulty step is misuse here
// (std::logic_error).
CoupledSystem couple_directly(const std::vector<ComponentData>& components,
                              const deck::Segment3& s);

// L^T X L for a block-diagonal spatial matrix X given per instance (PRENAM order):
// what couple_directly does to M, C and K.
deck::Matrix reduce_spatial(const CoupledSystem& system, const std::vector<deck::Matrix>& blocks);

// The finite roots of M x'' + C x' + K x = 0 (see the top of this file), in print order;
// *infinite receives 2N minus their number. Throws std::runtime_error if a coordinate with
// neither mass nor damping has no stiffness of its own either (the system is singular).
std::vector<cdouble> system_roots(const deck::Matrix& mass, const deck::Matrix& damping,
                                  const deck::Matrix& stiffness, int* infinite = nullptr);

// couple_directly + system_roots.
std::vector<cdouble> direct_coupled_roots(const std::vector<ComponentData>& components,
                                          const deck::Segment3& s, int* infinite = nullptr);

}  // namespace dynalist::reference
