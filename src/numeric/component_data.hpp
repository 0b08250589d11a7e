// What segment 1 computes for one component and the component data file (the tape)
// keeps: the component's input and its complex modes. Plain data: the tape module
// serialises it, the listing prints it, segment 3 synthesises from it.
#pragma once

#include <complex>
#include <vector>

#include "model/matrix.hpp"

namespace dynalist::numeric {

using cdouble = std::complex<double>;
using ComplexMatrix = model::Dense<cdouble>;

// A singular mass found by segment 1 (a component's free mass) or segment 3 (the synthesized
// system's): which directions are massless and how many roots at infinity they imply.
struct MasslessReport {
  int order = 0;  // coordinates examined: NFREE, or the system's order
  int rank = 0;   // numerical rank of their mass (segment 1); order - massless (segment 3)
  // The massless directions in spatial coordinates (NJ, or the instances' sum of NJ, x count),
  // in reduced echelon form: a massless coordinate is a unit column.
  model::Matrix directions;
  int infinite_roots = 0;  // roots at infinity of the 1974 state form these imply
  bool singular() const { return directions.cols > 0; }
};

struct ComponentData {
  double name = 0.0;  // COMNAM
  int nj = 0, ncon = 0, nrigs = 0, nfree = 0;
  model::Matrix mass, damping, stiffness;  // NJ x NJ, spatial coordinates
  model::Matrix phi;                       // NJ x (NCON+NRIGS+NFREE)
  // Modes in METHOD.md order (ascending modulus, negative imaginary part first).
  std::vector<cdouble> eigenvalues;
  // 2*NFREE x modes: the right eigenvectors of (lambda A + B) z = 0 as they come out of
  // A = [[C, M], [M, 0]], B = [[K, 0], [0, -M]]: z = [y ; lambda y]. The upper half is
  // what METHOD.md calls the velocity half (Psi_v), the lower half the displacement half
  // (Psi_x). Normalised so that the lower half's largest component is exactly 1.
  ComplexMatrix eigenvectors;
  int dropped_infinite = 0;  // infinite eigenvalues dropped (singular free mass)
  // Only with massless free coordinates that have no damping either: the eigenvectors of the
  // reduced state form's infinite roots (massless.hpp), 2*NFREE x k real, lifted like the
  // modes. Segment 3 adds them to the kept modes of every instance, so that the synthesis
  // with every mode kept stays exact for the massless part; MODES does not count them.
  model::Matrix static_vectors;
  // Segment 1's report of a singular free mass (the listing's; not on the tape).
  MasslessReport massless;
  // After segment 2: the 1-based segment-1 mode number of each kept column.
  std::vector<int> original_mode_numbers;

  int mode_count() const { return static_cast<int>(eigenvalues.size()); }
};

}  // namespace dynalist::numeric
