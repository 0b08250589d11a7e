// The three numeric segments of DYNALIST, as ../shared/spec/METHOD.md describes them.
// Input errors found here (an index out of range, a singular dependent block of G, ...)
// are reported into the Sink, naming the card and column through the step's Origins,
// and then InputError is thrown. Misuse of the API throws std::invalid_argument.
#pragma once

#include <vector>

#include "deck/model.hpp"
#include "diag/diagnostic.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"

namespace dynalist::numeric {

// Segment 1: the free-coordinate complex modes of one component.
ComponentData compute_component_modes(const deck::Component& c, const deck::Origins& origins,
                                      diag::Sink& sink);

// Segment 2: keep MODES(1..NMODE2(i), i) of component i of the file.
std::vector<ComponentData> edit_modes(const std::vector<ComponentData>& file,
                                      const deck::Segment2& s, const deck::Origins& origins,
                                      diag::Sink& sink);

// Segment 3: couple the instances named by PRENAM (looked up on the edited file).
SynthesisResult synthesize(const std::vector<ComponentData>& edited, const deck::Segment3& s,
                           const deck::Origins& origins, diag::Sink& sink);

}  // namespace dynalist::numeric
