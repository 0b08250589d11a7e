// Segment 3's eigensolution of the synthesized pencil as the rest of the segment reads it,
// whichever way it was solved: directly (segment3.cpp) or without the massless velocities
// (massless_system.hpp). The solver's eigenvectors stay in its own storage: dggev keeps a
// complex pair as two real columns (Re, Im), zggev is complex.
#pragma once

#include <utility>
#include <vector>

#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"

namespace dynalist::numeric {

template <class S>
struct SystemEigensolution {
  VectorXcd values;  // alpha/beta, +inf where infinite
  std::vector<bool> infinite;
  std::vector<int> member;  // per column: 0 real, +1 first of a pair, -1 second (dggev)
  EigenMatrix<S> vectors;   // right eigenvectors in the coordinates of the pencil solved
  int indeterminate = 0;    // 0/0 pairs (GeneralizedEigenResult::indeterminate_count)
  int massless = 0;         // massless velocity directions left out before solving
};

// Moves the eigenvalues, flags and vectors out of a solver that has computed with vectors.
inline SystemEigensolution<double> take_solution(RealGeneralizedEigenSolver& s) {
  SystemEigensolution<double> out;
  out.values = s.eigenvalues();
  out.infinite = s.infinite();
  for (int j = 0; j < s.size(); ++j) out.member.push_back(s.pair_member(j));
  out.indeterminate = s.indeterminate_count();
  out.vectors = s.take_packed_eigenvectors();
  return out;
}
inline SystemEigensolution<cdouble> take_solution(ComplexGeneralizedEigenSolver& s) {
  SystemEigensolution<cdouble> out;
  out.values = s.eigenvalues();
  out.infinite = s.infinite();
  out.member.assign(static_cast<std::size_t>(s.size()), 0);
  out.indeterminate = s.indeterminate_count();
  out.vectors = s.take_eigenvectors();
  return out;
}

}  // namespace dynalist::numeric
