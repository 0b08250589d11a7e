// The sweep's solver for consecutive speeds: the same segments 1-3 as VehicleModel::solve
// (the truck's modes at this speed, the chosen ones kept, the synthesis of Table 7), but the
// two eigenproblems, the truck's 12-state pencil and the synthesized one, are continued from
// the previous speed's solution (numeric::PencilContinuation) instead of solved by QZ anew.
// A fresh start (the standard eigenproblem of -A^-1 B by dgeev, QZ where that cannot seed)
// runs at the first speed and whenever the continuation does not converge.
//
// The synthesized pencil changes its coordinates from speed to speed, since it is written in
// the truck's modes at that speed: the previous solution is carried over by eta_new =
// Psi_new^+ Psi_old eta_old (exact when every mode is kept: Psi is then square), and the
// pencil is equilibrated with the scaling of the last fresh start so that nothing else moves.
//
// Not thread-safe: one ContinuedSolver per worker. Results agree with VehicleModel::solve to
// rounding level (tests/hunt/continued_solver_test.cpp), not bit for bit.
#pragma once

#include <memory>
#include <vector>

#include "hunt/modes.hpp"
#include "hunt/sweep.hpp"

namespace dynalist::hunt {

class ContinuedSolver {
 public:
  explicit ContinuedSolver(const VehicleModel& model);
  ~ContinuedSolver();
  ContinuedSolver(const ContinuedSolver&) = delete;
  ContinuedSolver& operator=(const ContinuedSolver&) = delete;

  // The hunting modes at `speed` (as VehicleModel::solve), continued from the last call.
  std::vector<ModeSample> solve(double speed);
  // The next solve() starts from QZ.
  void restart();

  // Fresh starts so far (a dgeev seed, or QZ's where that cannot seed; truck and system
  // count separately).
  int qz_starts() const;
  int newton_iterations() const;  // Newton steps so far, both problems

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dynalist::hunt
