// What segment 1 computes for one component and the component data file (the tape)
// keeps: the component's input and its complex modes. Plain data: the tape module
// serialises it, the listing prints it, segment 3 synthesises from it.
#pragma once

#include <complex>
#include <vector>

#include "deck/matrix.hpp"

namespace dynalist::numeric {

using cdouble = std::complex<double>;
using ComplexMatrix = deck::Dense<cdouble>;

struct ComponentData {
  double name = 0.0;  // COMNAM
  int nj = 0, ncon = 0, nrigs = 0, nfree = 0;
  deck::Matrix mass, damping, stiffness;  // NJ x NJ, spatial coordinates
  deck::Matrix phi;                       // NJ x (NCON+NRIGS+NFREE)
  // Modes in METHOD.md order (ascending modulus, negative imaginary part first).
  std::vector<cdouble> eigenvalues;
  // 2*NFREE x modes: the right eigenvectors of (lambda A + B) z = 0 as they come out of
  // A = [[C, M], [M, 0]], B = [[K, 0], [0, -M]]: z = [y ; lambda y]. The upper half is
  // what METHOD.md calls the velocity half (Psi_v), the lower half the displacement half
  // (Psi_x). Normalised so that the lower half's largest component is exactly 1.
  ComplexMatrix eigenvectors;
  int dropped_infinite = 0;  // infinite eigenvalues dropped (singular free mass)
  // After segment 2: the 1-based segment-1 mode number of each kept column.
  std::vector<int> original_mode_numbers;

  int mode_count() const { return static_cast<int>(eigenvalues.size()); }
};

}  // namespace dynalist::numeric
