// One speed's modes as the hunting analysis sees them, and the conventions of section 5 of
// the report: lambda = sigma + i omega, frequency |omega| / 2 pi, damping ratio sigma/|omega|
// (the report's; negative = decaying) and -sigma/|lambda| (the modern one).
#pragma once

#include <complex>
#include <optional>
#include <vector>

namespace dynalist::hunt {

using cdouble = std::complex<double>;

// One root of one member of a conjugate pair (the one with imag >= 0), or a real root.
struct ModeSample {
  cdouble lambda;
  std::vector<cdouble> shape;  // transformed eigenvector, 18 spatial coordinates
  int dominant = 0;            // 0-based index of its largest component
};

struct SpeedModes {
  double speed = 0;
  std::vector<ModeSample> modes;
};

double frequency_hz(cdouble lambda);
// sigma / |omega|; empty for a real root (no oscillation, no ratio).
std::optional<double> damping_ratio_report(cdouble lambda);
// -sigma / |lambda| (0 for a zero root).
double damping_ratio_modern(cdouble lambda);

// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2), 0 when either vector is zero.
double mac(const std::vector<cdouble>& a, const std::vector<cdouble>& b);

}  // namespace dynalist::hunt
