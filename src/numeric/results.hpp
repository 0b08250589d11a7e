// What segment 3 computes: the system's roots and their transformed eigenvectors.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "model/matrix.hpp"
#include "numeric/component_data.hpp"

namespace dynalist::numeric {

struct Root {
  cdouble lambda;
  // Spatial coordinates of every instance, instance after instance (18 for Table 9),
  // normalised on the component of largest modulus (that one is exactly 1 + 0i).
  std::vector<cdouble> eigenvector;
  int dominant = 0;       // 0-based index of the normalising component
  double residual = 0.0;  // ||(lambda A_s + B_s) w|| / (|lambda| ||A_s|| + ||B_s||) / ||w||
};

struct SynthesisResult {
  std::vector<Root> roots;  // print order of METHOD.md (descending modulus, -imag first)
  bool real_form = false;   // the real (dggev) form was used
  int system_size = 0;      // 2*(independent non-free) + all kept modes
  int independent_nonfree = 0;
  int dropped_infinite = 0;  // system_size - roots: the massless velocities and QZ's infinite
  // The system's massless directions (velocities left out before solving), if any.
  MasslessReport massless;
  std::vector<double> instance_names;  // PRENAM
  std::vector<int> instance_nj;
  // Intermediate output for IFOUT=1.
  model::Matrix a_real, b_real;        // filled when real_form
  ComplexMatrix a_complex, b_complex;  // filled otherwise
  double g_dependent_condition = 0.0;  // 1-norm condition estimate of G_d
};

}  // namespace dynalist::numeric
