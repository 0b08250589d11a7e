// Segment 3's results as JSON for programs (`dynalist run --results-json`): every root
// with its frequency, both damping-ratio conventions, its dominant coordinate and its
// transformed eigenvector. Schema in docs/json.md.
#pragma once

#include <string>
#include <vector>

#include "numeric/results.hpp"

namespace dynalist::json {

std::string results_to_json(const std::vector<numeric::SynthesisResult>& results);

}  // namespace dynalist::json
