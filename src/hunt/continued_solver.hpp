// The sweep's solver for consecutive speeds: the segments 1-3 of VehicleModel::solve (the
// truck's modes at this speed, the chosen ones kept, segment 3's assembly and eigenvector
// rebuild), but its two eigenproblems, the truck's 12-state pencil and the synthesized one,
// continued from the previous speed's solution (hunt/continuation/) instead of solved by QZ.
// A fresh start (the standard eigenproblem of -A^-1 B, QZ where that cannot seed) runs at the
// first speed and wherever the continuation does not converge.
//
// The synthesized pencil is written in the truck's modes at each speed, so the previous
// solution is carried over by eta_new = Psi_new^+ Psi_old eta_old (exact when every mode is
// kept: Psi is then square), and the pencil is equilibrated with the scaling of the last fresh
// start so that nothing else moves.
//
// Not thread-safe: one ContinuedSolver per worker. Results agree with VehicleModel::solve to
// rounding level (tests/hunt/continued_solver_test.cpp), not bit for bit.
#pragma once

#include <memory>
#include <vector>

#include "hunt/modes.hpp"
#include "hunt/vehicle_model.hpp"

namespace dynalist::hunt {

class ContinuedSolver {
 public:
  explicit ContinuedSolver(const VehicleModel& model);
  ~ContinuedSolver();
  ContinuedSolver(const ContinuedSolver&) = delete;
  ContinuedSolver& operator=(const ContinuedSolver&) = delete;

  // The hunting modes at `speed` (as VehicleModel::solve), continued from the last call.
  std::vector<ModeSample> solve(double speed);
  // The next solve() starts afresh.
  void restart();

  // Fresh starts so far (truck and system count separately).
  int qz_starts() const;
  int newton_iterations() const;  // Newton steps so far, both problems

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dynalist::hunt
