// Matching two sets of roots one to one, for tests that compare a synthesis with a reference.
#pragma once

#include <algorithm>
#include <complex>
#include <cstddef>
#include <vector>

namespace dynalist::reference {

// Largest distance from each root of `a` to its nearest unused root of `b`, relative to the
// root's modulus (or to `floor` where the modulus is smaller: zero roots, slow real roots).
// 1e300 when `b` runs out of roots.
inline double worst_match(const std::vector<std::complex<double>>& a,
                          const std::vector<std::complex<double>>& b, double floor = 0.0) {
  std::vector<bool> used(b.size(), false);
  double worst = 0.0;
  for (const std::complex<double> x : a) {
    std::size_t best = b.size();
    double dist = 1e300;
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (!used[j] && std::abs(x - b[j]) < dist) dist = std::abs(x - b[j]), best = j;
    }
    if (best == b.size()) return 1e300;
    used[best] = true;
    worst = std::max(worst, dist / std::max(std::abs(x), floor));
  }
  return worst;
}

}  // namespace dynalist::reference
