// VehicleModel: segments 1-3 of the TVS car at one speed, and its roots as hunting modes.
#include "hunt/vehicle_model.hpp"

#include <cmath>

#include "numeric/segments.hpp"

namespace dynalist::hunt {

VehicleModel::VehicleModel(Vehicle vehicle, int keep)
    : vehicle_(std::move(vehicle)),
      keep_(keep < 0 ? truck_modes(vehicle_) : keep),
      edit_(build_edit(keep, truck_modes(vehicle_))),
      synthesis_(build_synthesis(vehicle_)) {
  body_ = solved(numeric::compute_component_modes(build_body(vehicle_)));
}

numeric::SynthesisResult VehicleModel::synthesize(double speed) const {
  std::vector<numeric::ComponentData> file;
  file.reserve(2);
  file.push_back(solved(numeric::compute_component_modes(build_truck(vehicle_, speed))));
  file.push_back(body_);
  return solved(numeric::synthesize(solved(numeric::edit_modes(file, edit_)), synthesis_));
}

namespace {

// The real form gives exact conjugates and exactly real roots; the complex one leaves
// rounding-level imaginary parts on real roots: those count as real.
bool counts_as_real(cdouble lambda) {
  return std::abs(lambda.imag()) <= 1e-12 * std::abs(lambda);
}

}  // namespace

bool is_hunting_mode(cdouble lambda) {
  return lambda.imag() >= 0 || counts_as_real(lambda);
}

std::vector<ModeSample> hunting_modes(const std::vector<numeric::Root>& roots) {
  std::vector<ModeSample> out;
  for (const auto& root : roots) {
    if (!is_hunting_mode(root.lambda)) continue;
    ModeSample m;
    m.lambda = counts_as_real(root.lambda) ? cdouble(root.lambda.real(), 0.0) : root.lambda;
    m.shape = root.eigenvector;
    m.dominant = root.dominant;
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<ModeSample> VehicleModel::solve(double speed) const {
  return hunting_modes(synthesize(speed).roots);
}

}  // namespace dynalist::hunt
