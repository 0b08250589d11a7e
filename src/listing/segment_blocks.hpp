// What each segment did (one or two lines after its work), the segment-3 header lines,
// and the IFOUT=1 intermediate output. Wording is the project's; the conventions and
// edit descriptors are LISTING.md's.
#pragma once

#include <vector>

#include "deck/model.hpp"
#include "listing/printer.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"

namespace dynalist::listing {

// Segment 1: the modes written to the component data file (new or appended) and the
// infinite roots dropped.
void print_segment1_summary(Printer& p, const numeric::ComponentData& data, bool new_file);

// Segment 2: per component, the number of modes kept and which (segment-1 numbers).
void print_segment2_summary(Printer& p, const std::vector<numeric::ComponentData>& edited);

// Segment 3: system size, real or complex form, roots found, infinite roots dropped.
void print_segment3_summary(Printer& p, const numeric::SynthesisResult& r);

// Segment 3's own header lines (before Table 7): NCOMP, NROWG, PRENAM.
void print_synthesis_header(Printer& p, const deck::Segment3& s);

// IFOUT=1 after segment 1: ordered matrices Mo, Co, Ko (PHI^T M PHI ...), then the
// component's roots and their modal vectors psi (the lower half of each eigenvector).
void print_component_intermediate(Printer& p, const deck::Component& c,
                                  const numeric::ComponentData& data);

// IFOUT=1 after segment 3: the reduced matrices A_s and B_s (real or complex form), the
// condition estimate of G_d, and the residual of every root.
void print_synthesis_intermediate(Printer& p, const numeric::SynthesisResult& r);

}  // namespace dynalist::listing
