// ContinuedSolver: VehicleModel's segments 1-3 from speed to speed with both eigenproblems
// continued (see continued_solver.hpp); assembly and rebuild are segment 3's own.
#include "hunt/continued_solver.hpp"

#include <cmath>
#include <optional>

#include "hunt/continuation/pencil_continuation.hpp"
#include "numeric/assembly.hpp"
#include "numeric/component_modes.hpp"
#include "numeric/coupling.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/root_order.hpp"
#include "numeric/segments.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::hunt {

namespace {

// The truck's modes are not only roots: with --keep N they are the very basis of the
// synthesis, so their errors reach the system's roots undamped. Its pencil is not
// equilibrated, and a normwise residual of 1e-12 there left modes 1e-7 off QZ's; QZ's own are
// at 1e-16, and Newton reaches 1e-14 at no extra restart.
constexpr double truck_residual_tolerance = 1e-14;

}  // namespace

struct ContinuedSolver::State {
  explicit State(const VehicleModel& m) : model(m), file(2), edited(2) {
    file[1] = model.body_modes();
    truck.set_residual_tolerance(truck_residual_tolerance);
  }

  const VehicleModel& model;
  std::vector<numeric::ComponentData> file;    // segment 1: the truck at the last speed, the body
  std::vector<numeric::ComponentData> edited;  // segment 2; never resized: the coupling points in
  std::optional<numeric::Coupling> coupling;
  numeric::FreeStateCache truck_cache;  // the truck's M and K do not change with the speed
  PencilContinuation truck, system;
  bool truck_started = false, system_started = false;
  MatrixXd truck_a, truck_b;
  MatrixXd sys_a, sys_b;      // the system pencil, equilibrated
  MatrixXd v, upper, lower;   // modes()'s eigenvectors and their spatial halves
  VectorXd scale;             // the system pencil's equilibration at its last fresh start
  std::vector<MatrixXd> psi;  // each instance's real mode basis at the last speed
  double last_speed = NAN, previous_speed = NAN, earlier_speed = NAN;
  double secant = 0.0;   // (V - V_last) / (V_last - V_previous): the prediction's step ratio
  double earlier = 0.0;  // (V_previous - V_earlier) / (V_last - V_previous), for its parabola
  int fresh_starts = 0, newton_iterations = 0;

  void set_steps(double speed);
  bool start(PencilContinuation& c, const MatrixXd& a, const MatrixXd& b);
  bool continue_from_last(PencilContinuation& c, const MatrixXd& a, const MatrixXd& b);
  void truck_modes(double speed);
  bool carry_modes(const numeric::Assembled<double>& sys);
  std::optional<std::vector<ModeSample>> solve(double speed);
  std::vector<ModeSample> modes(const numeric::Assembled<double>& sys);
};

void ContinuedSolver::State::set_steps(double speed) {
  const double step = last_speed - previous_speed;
  secant = std::isfinite(step) && step != 0.0 ? (speed - last_speed) / step : 0.0;
  if (!(std::abs(secant) <= 4.0)) secant = 0.0;  // far off the grid: no prediction
  earlier = secant != 0.0 ? (previous_speed - earlier_speed) / step : 0.0;
  if (!(earlier >= 0.25 && earlier <= 4.0)) earlier = 0.0;  // not monotone, or far off: a secant
  earlier_speed = previous_speed;
  previous_speed = last_speed;
  last_speed = speed;
}

// A fresh start: the standard eigenproblem of -A^-1 B, or QZ on (a, b) where that cannot seed
// or its polish does not converge; false if the continuation cannot take it.
bool ContinuedSolver::State::start(PencilContinuation& c, const MatrixXd& a, const MatrixXd& b) {
  ++fresh_starts;
  if (c.start(a, b)) {
    const bool ok = c.compute(a, b) == ContinuationStatus::converged;
    newton_iterations += c.iterations();
    if (ok) return true;
  }
  numeric::RealGeneralizedEigenSolver qz;
  if (numeric::solve_pencil(qz, a, b, true) != numeric::EigenStatus::ok || !c.start(qz)) {
    return false;
  }
  const bool ok = c.compute(a, b) == ContinuationStatus::converged;
  newton_iterations += c.iterations();
  return ok;
}

bool ContinuedSolver::State::continue_from_last(PencilContinuation& c, const MatrixXd& a,
                                                const MatrixXd& b) {
  const bool ok = c.compute(a, b, secant, earlier) == ContinuationStatus::converged;
  newton_iterations += c.iterations();
  return ok;
}

// Segment 1 for the truck at this speed, its pencil continued, the modes stored as segment 1
// stores them (normalised, in mode order) so that segment 2 keeps the same ones; segment 1 as
// it is where the continuation cannot hold the truck.
void ContinuedSolver::State::truck_modes(double speed) {
  const deck::Component t = build_truck(model.vehicle(), speed);
  numeric::free_state_pencil(t, truck_a, truck_b, truck_cache);
  if (!(truck_started && continue_from_last(truck, truck_a, truck_b))) {
    truck_started = start(truck, truck_a, truck_b);
  }
  if (!truck_started) {
    file[0] = solved(numeric::compute_component_modes(t));
    return;
  }
  numeric::store_input(file[0], t);
  numeric::store_modes(file[0], truck.eigenvalues(), truck.eigenvectors(), truck.pair_members(),
                       std::vector<bool>(truck.pair_members().size(), false));
}

// The last solution in this speed's coordinates: eta_new = Psi_new^+ Psi_old eta_old per
// instance (one carry per component: its instances share their modes), as D^-1 C D in the
// pencil's equilibrated coordinates. D's entries are powers of two, so that is exact.
bool ContinuedSolver::State::carry_modes(const numeric::Assembled<double>& sys) {
  const numeric::ComponentData* held = nullptr;  // the component whose carry is in `carry`
  MatrixXd carry;
  for (std::size_t k = 0; k < psi.size(); ++k) {
    const MatrixXd& basis = sys.modes[k];
    const Eigen::Index m = basis.cols();
    if (m == 0) continue;
    if (coupling->instances[k].data != held) {
      // Square when every mode is kept; a least-squares fit otherwise.
      carry = basis.rows() == m ? MatrixXd(basis.partialPivLu().solve(psi[k]))
                                : MatrixXd(basis.colPivHouseholderQr().solve(psi[k]));
      if (!carry.allFinite()) return false;
      held = coupling->instances[k].data;
    }
    const auto d = scale.segment(sys.eta_offset[k], m);
    system.change_coordinates(sys.eta_offset[k],
                              d.cwiseInverse().asDiagonal() * carry * d.asDiagonal());
  }
  return true;
}

std::optional<std::vector<ModeSample>> ContinuedSolver::State::solve(double speed) {
  set_steps(speed);
  truck_modes(speed);
  auto kept = solved(numeric::edit_modes(file, model.edit_step()));
  for (std::size_t i = 0; i < kept.size(); ++i) edited[i] = std::move(kept[i]);
  if (!coupling) coupling = solved(numeric::couple(edited, model.synthesis_step()));
  std::vector<MatrixXd> basis;
  for (const numeric::Instance& inst : coupling->instances) {
    auto b = numeric::real_mode_basis(*inst.data);
    if (!b) return std::nullopt;  // a split pair: only the complex form can take it
    basis.push_back(std::move(*b));
  }
  const numeric::Assembled<double> sys = numeric::assemble(*coupling, basis);

  bool ok = false;
  if (system_started && system.size() == sys.a.rows() && psi.size() == basis.size() &&
      carry_modes(sys)) {
    sys_a.noalias() = scale.asDiagonal() * sys.a * scale.asDiagonal();
    sys_b.noalias() = scale.asDiagonal() * sys.b * scale.asDiagonal();
    ok = continue_from_last(system, sys_a, sys_b);
  }
  if (!ok) {
    sys_a = sys.a;
    sys_b = sys.b;
    scale = numeric::equilibrate(sys_a, sys_b);
    ok = system_started = start(system, sys_a, sys_b);
  }
  psi = std::move(basis);
  if (!ok) return std::nullopt;
  return modes(sys);
}

// The roots with their eigenvectors rebuilt on the spatial coordinates as segment 3 rebuilds
// them (numeric/assembly.hpp), in its print order, as VehicleModel::solve gives them.
std::vector<ModeSample> ContinuedSolver::State::modes(const numeric::Assembled<double>& sys) {
  v.noalias() = scale.asDiagonal() * system.packed_eigenvectors();
  numeric::spatial_halves(*coupling, sys, v, upper, lower);
  const VectorXcd& values = system.eigenvalues();
  const std::vector<int>& member = system.pair_members();
  const double largest = values.cwiseAbs().maxCoeff();
  std::vector<numeric::Root> roots;
  for (const int j : numeric::print_order({values.data(), values.data() + values.size()})) {
    if (!is_hunting_mode(values(j))) continue;  // a conjugate the modes leave out
    numeric::Root& r = roots.emplace_back();
    r.lambda = values(j);
    const bool zero = std::abs(r.lambda) <= 1e-10 * largest;  // a rigid-body root: see rebuild()
    r.eigenvector = numeric::normalised(
        numeric::rebuild(numeric::packed_column(upper, j, member[static_cast<std::size_t>(j)]),
                         numeric::packed_column(lower, j, member[static_cast<std::size_t>(j)]),
                         r.lambda, zero, true),
        r.dominant);
  }
  return hunting_modes(roots);
}

ContinuedSolver::ContinuedSolver(const VehicleModel& model)
    : state_(std::make_unique<State>(model)) {}

ContinuedSolver::~ContinuedSolver() = default;

std::vector<ModeSample> ContinuedSolver::solve(double speed) {
  if (auto modes = state_->solve(speed)) return std::move(*modes);
  // Neither the continuation nor its fresh start can hold this speed: solve it as the 1974
  // program did, and start afresh at the next one.
  restart();
  return state_->model.solve(speed);
}

void ContinuedSolver::restart() {
  state_->truck_started = state_->system_started = false;
  state_->last_speed = state_->previous_speed = state_->earlier_speed = NAN;
}

int ContinuedSolver::qz_starts() const {
  return state_->fresh_starts;
}
int ContinuedSolver::newton_iterations() const {
  return state_->newton_iterations;
}

}  // namespace dynalist::hunt
