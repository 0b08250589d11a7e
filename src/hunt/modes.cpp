// The conventions of modes.hpp.
#include "hunt/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dynalist::hunt {

double frequency_hz(cdouble lambda) {
  return std::abs(lambda.imag()) / (2 * std::numbers::pi);
}

std::optional<double> damping_ratio_report(cdouble lambda) {
  if (lambda.imag() == 0) return std::nullopt;
  return lambda.real() / std::abs(lambda.imag());
}

double damping_ratio(cdouble lambda) {
  const double m = std::abs(lambda);
  return m == 0 ? 0.0 : -lambda.real() / m;
}

std::optional<double> time_constant(cdouble lambda) {
  if (lambda.real() == 0) return std::nullopt;
  return -1.0 / lambda.real();
}

double mac(const std::vector<cdouble>& a, const std::vector<cdouble>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("mac: vectors of different lengths");
  cdouble ab = 0;
  double aa = 0, bb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ab += std::conj(a[k]) * b[k];
    aa += std::norm(a[k]);
    bb += std::norm(b[k]);
  }
  if (aa == 0 || bb == 0) return 0.0;
  return std::norm(ab) / (aa * bb);
}

double noise_level(const std::vector<ModeSample>& modes) {
  double scale = 0;
  for (const auto& m : modes) scale = std::max(scale, std::abs(m.lambda));
  return root_noise * scale;
}

int ModeState::stability_sign() const {
  const double s = sigma();
  if (s > noise) return 1;
  if (s < -noise) return -1;
  return 0;
}

}  // namespace dynalist::hunt
