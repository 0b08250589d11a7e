// The instances of a $SYN step and their constraint elimination, shared by the
// synthesis (segment3.cpp) and the tests' directly coupled reference (tests/support/direct.cpp).
//
// PRENAM names the instances (looked up on the component file, names compared to 0.01);
// G (NROWG x sum NJ) is taken to ordered coordinates, G_o = G * blockdiag(PHI_k); column j
// of G_o goes to column IARANG(j) ("vector A" -> "vector B"); G_B = [G_d | G_i] and
// q_d = -G_d^-1 G_i q_i. Every input fault is returned naming the element at fault.
#pragma once

#include <vector>

#include "model/steps.hpp"
#include "numeric/component_data.hpp"
#include "numeric/eigen_bridge.hpp"
#include "numeric/status.hpp"

namespace dynalist::numeric {

struct Instance {
  const ComponentData* data = nullptr;
  int spatial_offset = 0;  // first column of G (0-based)
  int ordered_offset = 0;  // first vector-A index
  int ordered = 0;         // NCON + NRIGS + NFREE
  int nonfree = 0;         // NCON + NRIGS
};

struct Coupling {
  std::vector<Instance> instances;
  int spatial_total = 0;
  int ordered_total = 0;
  int nrowg = 0;
  std::vector<int> position_in_b;  // vector-A index -> vector-B index (0-based)
  std::vector<int> a_of_b;         // its inverse
  // -G_d^-1 G_i: NROWG x (ordered_total - NROWG), columns = vector B from NROWG on.
  MatrixXd elimination;
  // Vector-B indices (>= NROWG) of the independent non-free coordinates, in B order: the
  // system's v_i and x_i.
  std::vector<int> independent_nonfree;
  double g_dependent_condition = 1.0;

  // An instance's non-free ordered coordinates in terms of the independent non-free ones
  // (instance.nonfree x independent_nonfree.size()).
  MatrixXd nonfree_map(const Instance& inst) const;
  // Every ordered coordinate (vector A order) in terms of all independent ones
  // (vector B from NROWG on): ordered_total x (ordered_total - NROWG).
  MatrixXd full_map() const;
};

// Validates the step against the file and builds the elimination; or the step's faults.
Outcome<Coupling> couple(const std::vector<ComponentData>& file, const model::Segment3& s);

}  // namespace dynalist::numeric
