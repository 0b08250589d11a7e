// One speed's modes as the hunting analysis sees them, and the conventions of section 5 of
// the report: lambda = sigma + i omega, frequency |omega| / 2 pi, damping ratio -sigma/|lambda|
// (the one engineers read: positive = decaying) and the report's sigma/|omega| (Figure 8).
#pragma once

#include <array>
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
// sigma / |omega|, the report's damping ratio (negative = decaying); empty for a real root.
std::optional<double> damping_ratio_report(cdouble lambda);
// -sigma / |lambda| (positive = decaying; 0 for a zero root).
double damping_ratio(cdouble lambda);
// -1 / sigma, seconds: the time in which the motion of a real root falls by e (negative: grows
// by e); empty for sigma = 0.
std::optional<double> time_constant(cdouble lambda);

// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2), 0 when either vector is zero.
double mac(const std::vector<cdouble>& a, const std::vector<cdouble>& b);

// The rounding level of a computed root, relative to the pencil's scale (the largest root
// modulus at that speed). The continuation stops at a residual of 1e-12 relative; a double
// root (the two identical trucks make many near-double ones, zero conicity a double root at
// zero) moves by the square root of that (docs/errors.md reasons the same way for rigid-body
// zero roots). A real part this close to zero is neutral, not a sign; an imaginary part
// this small is a double real root that rounding split into a pair.
inline constexpr double root_noise = 1e-6;

// root_noise times the largest root modulus among `modes`.
double noise_level(const std::vector<ModeSample>& modes);

// One physical mode at one speed: a complex root (its conjugate implied), or where the mode
// is overdamped its two real roots, the less stable one first. count 0: not found there.
struct ModeState {
  int count = 0;
  std::array<ModeSample, 2> roots;
  double noise = 0;  // noise_level() of the speed

  const ModeSample& lead() const { return roots[0]; }  // the least stable root
  double sigma() const { return roots[0].lambda.real(); }
  bool oscillatory() const { return count == 1 && roots[0].lambda.imag() != 0; }
  // -1, 0 (neutral: within the noise of zero) or +1.
  int stability_sign() const;
};

}  // namespace dynalist::hunt
