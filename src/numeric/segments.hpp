// The three numeric segments of DYNALIST, as ../shared/spec/METHOD.md describes them.
// Each returns its result or the input faults found (an index out of range, a singular
// dependent block of G, ...), naming the variable and subscripts at fault (status.hpp); the
// deck layer names their cards. Misuse of the API throws std::invalid_argument.
#pragma once

#include <vector>

#include "model/steps.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"
#include "numeric/status.hpp"

namespace dynalist::numeric {

// Segment 1: the free-coordinate complex modes of one component.
Outcome<ComponentData> compute_component_modes(const model::Component& c);

// Segment 2: keep MODES(1..NMODE2(i), i) of component i of the file.
Outcome<std::vector<ComponentData>> edit_modes(const std::vector<ComponentData>& file,
                                               const model::Segment2& s);

// Segment 3: couple the instances named by PRENAM (looked up on the edited file).
Outcome<SynthesisResult> synthesize(const std::vector<ComponentData>& edited,
                                    const model::Segment3& s);

}  // namespace dynalist::numeric
