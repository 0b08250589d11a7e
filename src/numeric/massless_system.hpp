// Segment 3 when the synthesized system may have massless directions (METHOD.md, "Singular
// mass (beyond 1974)"): a massless combination of the system's coordinates n makes the
// synthesized 1974 pencil singular (its velocity [0 ; n] is in the null space of A_s and B_s).
// Those velocity directions are left out (the pencil's common null spaces, massless.hpp), the
// rest is checked regular with simple infinite roots, and only then solved.
#pragma once

#include "model/steps.hpp"
#include "numeric/assembly.hpp"
#include "numeric/component_data.hpp"
#include "numeric/status.hpp"
#include "numeric/system_eigensolution.hpp"

namespace dynalist::numeric {

// a, b: the assembled pencil after equilibrate() with `scale` (sys holds the bases it was
// assembled from). The eigenvectors returned are in a's coordinates, as a direct solve's. A
// combination of coordinates that is also undamped and unsprung, or a massless part whose
// roots at infinity are not simple, is an input fault naming the coordinates (added to
// `faults`; the solution returned is then empty).
template <class S>
SystemEigensolution<S> solve_without_massless_velocities(const Coupling& cp,
                                                         const Assembled<S>& sys, EigenMatrix<S> a,
                                                         EigenMatrix<S> b, const VectorXd& scale,
                                                         MasslessReport& report,
                                                         InputFaults& faults);

// True when the directly coupled system's mass is singular (judged by its Schur complement on
// the independent non-free coordinates) or some component has massless free coordinates:
// only then can the synthesized pencil have massless directions. Where this misses one (a
// truncated basis that happens to contain one), the 0/0 roots it gives are caught
// (GeneralizedEigenResult::indeterminate_count) and the pencil solved the careful way.
// `nonfree_maps` are the instances' E_k (Assembled::nonfree_map): the coupling's elimination
// is released once the pencil is assembled.
bool may_have_massless_directions(const Coupling& cp, const std::vector<MatrixXd>& nonfree_maps);

}  // namespace dynalist::numeric
