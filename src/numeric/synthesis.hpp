// Options of segment 3 beyond the deck: which form of the synthesized problem to solve and
// which half of the state rebuilds the eigenvectors. The defaults are what DYNALIST does;
// the others exist so that tests can show they agree (form) or that they do not (half).
#pragma once

#include "numeric/coupling.hpp"
#include "numeric/segments.hpp"

namespace dynalist::numeric {

struct SynthesisOptions {
  enum class Form {
    automatic,     // real (dggev) when every kept conjugate pair is whole, else complex
    complex_only,  // always the complex basis (zggev)
    real_only,     // the real basis; std::invalid_argument if some pair is not whole
  };
  enum class Rebuild {
    velocity,  // u = PHI [v_nf ; Psi_v eta] / lambda (METHOD.md; see segment3.cpp for zero roots)
    displacement,  // u = PHI [x_nf ; Psi_x eta] (for comparison only)
  };
  Form form = Form::automatic;
  Rebuild rebuild = Rebuild::velocity;
  // Keep A_s, B_s in the result (a_real/b_real or a_complex/b_complex): IFOUT=1 prints them.
  // Without, the result is smaller by the whole pencil.
  bool keep_system_matrices = true;
};

Outcome<SynthesisResult> synthesize(const std::vector<ComponentData>& edited,
                                    const model::Segment3& s, const SynthesisOptions& options);

// The same on a coupling formed already (couple(), whose component data it points into must
// outlive the call): run forms the coupling first and then releases the deck's G, which
// segment 3 does not read again, before the pencil is assembled.
Outcome<SynthesisResult> synthesize(Coupling cp, const SynthesisOptions& options);

// True when every kept mode of every component is real or has its exact conjugate partner
// kept too (the real form is possible).
bool pairs_whole(const ComponentData& c);

}  // namespace dynalist::numeric
