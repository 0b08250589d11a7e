// Small helpers of the synthesis tests: an edit keeping the lowest modes, the roots' values.
#pragma once

#include <algorithm>
#include <complex>
#include <numeric>
#include <vector>

#include "deck/model.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"

namespace dynalist::reference {

// Segment 2 keeping every mode of each component but its `drop` highest.
inline deck::Segment2 keep_modes(const std::vector<numeric::ComponentData>& file, int drop = 0) {
  deck::Segment2 s;
  for (const auto& c : file) {
    const int keep = std::max(0, c.mode_count() - drop);
    s.nmode2.push_back(keep);
    std::vector<int> modes(static_cast<std::size_t>(keep));
    std::iota(modes.begin(), modes.end(), 1);
    s.modes.push_back(modes);
  }
  return s;
}

inline std::vector<std::complex<double>> lambdas(const numeric::SynthesisResult& r) {
  std::vector<std::complex<double>> out;
  for (const auto& root : r.roots) out.push_back(root.lambda);
  return out;
}

}  // namespace dynalist::reference
