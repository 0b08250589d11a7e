// The vehicle as the sweep solves it at one speed, by QZ as DYNALIST would: segment 1 for the
// truck at that speed (the body's modes do not depend on it and are computed once), segment 2
// keeping the chosen truck modes, segment 3 coupling front truck, body and rear truck.
#pragma once

#include <utility>
#include <vector>

#include "diag/diagnostic.hpp"
#include "hunt/modes.hpp"
#include "hunt/vehicle.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"
#include "numeric/status.hpp"

namespace dynalist::hunt {

class VehicleModel {
 public:
  // keep: truck modes kept (1..truck_modes(vehicle)), < 0 for all of them.
  VehicleModel(Vehicle vehicle, int keep);

  // Segments 1-3 at one speed (thread-safe: const, no shared mutable state).
  numeric::SynthesisResult synthesize(double speed) const;
  // The roots as hunting modes: one member of each conjugate pair (imag >= 0), real roots.
  std::vector<ModeSample> solve(double speed) const;

  const Vehicle& vehicle() const { return vehicle_; }
  int keep() const { return keep_; }
  const numeric::ComponentData& body_modes() const { return body_; }
  const deck::Segment2& edit_step() const { return edit_; }
  const deck::Segment3& synthesis_step() const { return synthesis_; }

 private:
  Vehicle vehicle_;
  int keep_;
  numeric::ComponentData body_;  // the body has no speed-dependent terms: segment 1 once
  deck::Segment2 edit_;
  deck::Segment3 synthesis_;
};

// A segment's result for the sweep. The vehicle file was checked before the sweep, so a fault
// here has no card to name: it throws diag::InputError with its message.
template <class T>
T solved(numeric::Outcome<T> outcome) {
  if (!outcome.ok()) throw diag::InputError(outcome.faults().front().message);
  return std::move(outcome).value();
}

// A synthesis's roots (in print order) as hunting modes (see VehicleModel::solve): those for
// which is_hunting_mode() holds, a root whose imaginary part is at rounding level as real.
std::vector<ModeSample> hunting_modes(const std::vector<numeric::Root>& roots);
bool is_hunting_mode(cdouble lambda);

}  // namespace dynalist::hunt
