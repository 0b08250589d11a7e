#include "hunt/continued_solver.hpp"

#include <cmath>
#include <optional>

#include "numeric/assembly.hpp"
#include "numeric/assembly_plan.hpp"
#include "numeric/component_modes.hpp"
#include "numeric/coupling.hpp"
#include "numeric/equilibrate.hpp"
#include "numeric/gemm.hpp"
#include "numeric/pencil_continuation.hpp"
#include "numeric/root_order.hpp"
#include "numeric/segments.hpp"
#include "numeric/small_solve.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::hunt {

using numeric::ContinuationStatus;
using numeric::MatrixXd;
using numeric::VectorXcd;
using numeric::VectorXd;

namespace {

// Column j of a packed real eigenvector block as the complex vector it stands for (member as
// RealGeneralizedEigenSolver::pair_member; j the pair's first column for a pair).
cdouble packed_entry(const MatrixXd& x, Eigen::Index r, Eigen::Index j, int member) {
  return member == 0 ? cdouble(x(r, j), 0.0) : cdouble(x(r, j), x(r, j + 1));
}

// Whether root j's velocity half is zero (a root at zero): its shape is then read off the
// displacement half.
bool upper_is_zero(const MatrixXd& upper, Eigen::Index j, int member) {
  bool zero = true;
  for (Eigen::Index r = 0; r < upper.rows() && zero; ++r)
    zero = packed_entry(upper, r, j, member) == cdouble(0.0);
  return zero;
}

// A root's shape on the spatial coordinates, as segment 3 rebuilds and normalises it
// (numeric::rebuild, numeric::normalised): the velocity half's rows, or the displacement
// half's where those are zero, scaled to 1 on the first component of largest modulus. The
// rebuild's division by lambda is left out, since the normalisation cancels it, and the
// scaling is one reciprocal of the pivot: a complex division per component was a few per cent
// of the sweep. Equal to the segments' shape to rounding (the sweep-against-QZ tests).
// `lower` is read only where upper_is_zero().
std::vector<cdouble> mode_shape(const MatrixXd& upper, const MatrixXd& lower, Eigen::Index j,
                                int member, int& dominant) {
  const Eigen::Index n = upper.rows();
  const MatrixXd& half = upper_is_zero(upper, j, member) ? lower : upper;
  std::vector<cdouble> out(static_cast<std::size_t>(n));
  for (Eigen::Index r = 0; r < n; ++r)
    out[static_cast<std::size_t>(r)] = packed_entry(half, r, j, member);
  const Eigen::Index at = numeric::dominant_component(out.data(), n);
  dominant = at < 0 ? 0 : static_cast<int>(at);
  if (at >= 0) {
    const auto d = static_cast<std::size_t>(at);
    const cdouble inverse = 1.0 / out[d];
    for (auto& x : out) x *= inverse;
    out[d] = cdouble(1.0, 0.0);
  }
  return out;
}

}  // namespace

struct ContinuedSolver::State {
  // The truck's modes are not only roots: with --keep N they are the very basis of the
  // synthesis, so their errors reach the system's roots undamped. Its pencil is not
  // equilibrated, and a normwise residual of 1e-12 there left modes 1e-7 off QZ's (measured:
  // the keep-6 sweep's roots 6e-7 off once a parabola's prediction let Newton stop at its first
  // acceptable step). QZ's own are at 1e-16; Newton reaches 1e-14 at no extra restart.
  explicit State(const VehicleModel& m) : model(m) {
    truck.set_residual_tolerance(truck_residual_tolerance);
  }
  static constexpr double truck_residual_tolerance = 1e-14;

  const VehicleModel& model;
  std::vector<numeric::ComponentData> file;    // the truck at the last speed, the body
  std::vector<numeric::ComponentData> edited;  // never resized: the coupling points into it
  std::optional<numeric::Coupling> coupling;
  std::optional<numeric::AssemblyPlan> plan;  // the coupling's assembly, the truck refreshed
  numeric::PencilContinuation truck, system;
  bool truck_started = false, system_started = false;
  VectorXd scale;             // the system pencil's equilibration at the last QZ start
  VectorXd inverse_scale;     // 1 / scale over one instance's rows
  std::vector<MatrixXd> psi;  // each instance's real mode basis at the last speed
  MatrixXd truck_a, truck_b, sys_a, sys_b, v, upper, lower, scaled_carry;
  double last_speed = NAN, previous_speed = NAN, earlier_speed = NAN;
  double secant = 0.0;   // (V - V_last) / (V_last - V_previous): the predictor's step ratio
  double earlier = 0.0;  // (V_previous - V_earlier) / (V_last - V_previous), for its parabola
  int qz_starts = 0, newton_iterations = 0;

  // A fresh start: the standard eigenproblem of -A^-1 B (dgeev, half QZ's cost), or QZ on
  // (a, b) where that cannot seed or its polish does not converge, then one polishing Newton
  // pass; false if the continuation cannot take it.
  bool start(numeric::PencilContinuation& c, const MatrixXd& a, const MatrixXd& b) {
    ++qz_starts;
    if (c.start(a, b)) {
      const bool ok = c.compute(a, b) == ContinuationStatus::converged;
      newton_iterations += c.iterations();
      if (ok) return true;
    }
    numeric::RealGeneralizedEigenSolver qz;
    if (numeric::solve_pencil(qz, a, b, true) != numeric::EigenStatus::ok) return false;
    if (!c.start(qz, a)) return false;
    const bool ok = c.compute(a, b) == ContinuationStatus::converged;
    newton_iterations += c.iterations();
    return ok;
  }
  bool continue_from_last(numeric::PencilContinuation& c, const MatrixXd& a, const MatrixXd& b) {
    const bool ok = c.compute(a, b, secant, earlier) == ContinuationStatus::converged;
    newton_iterations += c.iterations();
    return ok;
  }

  std::optional<std::vector<ModeSample>> solve(double speed);
  // sys_a, sys_b <- diag(s) sys diag(s), in place.
  void scale_pencil(const VectorXd& s) {
    for (MatrixXd* m : {&sys_a, &sys_b}) {
      for (Eigen::Index j = 0; j < m->cols(); ++j)
        for (Eigen::Index i = 0; i < m->rows(); ++i) (*m)(i, j) *= s(i) * s(j);
    }
  }
  // Segment 1's truck into `d`; false when the continuation could not take it and segment 1
  // ran as it is (d then a whole new ComponentData).
  bool truck_modes(double speed, numeric::ComponentData& d);
  // Segment 2 keeps every truck mode in segment 1's order (the default): the truck's modes
  // are then stored straight into `edited` once a first edit has set its mode numbers.
  bool truck_kept_whole = false, edited_once = false;
  numeric::FreeStateCache truck_cache;  // M and K do not change with the speed
};

// Segment 1 for the truck at this speed, its pencil continued; the modes stored as segment 1
// stores them (normalised, in mode order), so that segment 2 keeps the same ones.
bool ContinuedSolver::State::truck_modes(double speed, numeric::ComponentData& d) {
  const deck::Component t = build_truck(model.vehicle(), speed);
  numeric::free_state_pencil(t, truck_a, truck_b, truck_cache);
  if (!(truck_started && continue_from_last(truck, truck_a, truck_b))) {
    truck_started = start(truck, truck_a, truck_b);
  }
  if (truck_started) {
    numeric::store_input(d, t);
    numeric::store_modes(d, truck.eigenvalues(), truck.eigenvectors(), truck.pair_members(),
                         std::vector<bool>(static_cast<std::size_t>(truck.size()), false));
    return true;
  }
  // the continuation cannot hold this truck: segment 1 as it is
  diag::Sink sink;
  d = numeric::compute_component_modes(t, deck::Origins{}, sink);
  return false;
}

std::optional<std::vector<ModeSample>> ContinuedSolver::State::solve(double speed) {
  const double step = last_speed - previous_speed;
  secant = std::isfinite(step) && step != 0.0 ? (speed - last_speed) / step : 0.0;
  if (!(std::abs(secant) <= 4.0)) secant = 0.0;  // far off the grid: no prediction
  earlier = secant != 0.0 ? (previous_speed - earlier_speed) / step : 0.0;
  if (!(earlier >= 0.25 && earlier <= 4.0)) earlier = 0.0;  // not monotone, or far off: a secant
  earlier_speed = previous_speed;
  previous_speed = last_speed;
  last_speed = speed;
  diag::Sink sink;
  const deck::Origins none;
  const bool direct = truck_kept_whole && edited_once;
  const bool continued = truck_modes(speed, direct ? edited[0] : file[0]);
  if (direct && !continued) file[0] = edited[0];  // segment 1's own result, through segment 2
  if (!direct || !continued) {
    auto kept = numeric::edit_modes(file, model.edit_step(), none, sink);
    for (std::size_t i = 0; i < kept.size(); ++i) edited[i] = std::move(kept[i]);
    const auto& s2 = model.edit_step();
    truck_kept_whole = s2.nmode2[0] == file[0].mode_count() && !s2.modes.empty();
    for (int k = 0; truck_kept_whole && k < s2.nmode2[0]; ++k)
      truck_kept_whole = s2.modes[0][static_cast<std::size_t>(k)] == k + 1;
    edited_once = true;
  }
  if (!coupling) coupling = numeric::couple(edited, model.synthesis_step(), none, sink);
  if (!plan) {
    plan.emplace(*coupling);
  } else {
    plan->refresh(&edited[0]);
  }
  if (!plan->ok()) return std::nullopt;  // a split pair: only the complex form can take it
  plan->assemble(sys_a, sys_b);

  bool ok = false;
  if (system_started && system.size() == sys_a.rows() && psi.size() == plan->instances()) {
    // The previous solution in this speed's coordinates: eta_new = Psi_new^+ Psi_old eta_old,
    // scaled as the pencil is. The instances of one component share their modes: one carry.
    const numeric::ComponentData* held = nullptr;  // the component whose carry is held
    MatrixXd carry;
    for (std::size_t k = 0; k < plan->instances(); ++k) {
      const MatrixXd& basis = plan->modes(k);
      const Eigen::Index m = basis.cols();
      if (m == 0) continue;
      if (plan->component(k) != held) {
        // Square when every mode is kept (an LU does); a least-squares fit otherwise.
        carry = psi[k];
        if (basis.rows() != m || !numeric::small_solve(basis, carry))
          carry = basis.colPivHouseholderQr().solve(psi[k]);
        held = plan->component(k);
      }
      const Eigen::Index at = plan->eta_offset(k);
      // D^-1 carry D with D the pencil's scaling of these rows. Its entries are powers of two
      // (numeric::equilibrate), so multiplying by their reciprocals is exact: the same bits as
      // a division per entry, which was a few per cent of a continued speed.
      scaled_carry.resize(m, m);
      inverse_scale = scale.segment(at, m).cwiseInverse();
      for (Eigen::Index j = 0; j < m; ++j)
        for (Eigen::Index i = 0; i < m; ++i)
          scaled_carry(i, j) = carry(i, j) * scale(at + j) * inverse_scale(i);
      system.change_coordinates(at, scaled_carry);
    }
    scale_pencil(scale);
    ok = continue_from_last(system, sys_a, sys_b);
    if (!ok) scale_pencil(scale.cwiseInverse());  // back to the unscaled pencil for a fresh start
  }
  if (!ok) {
    scale = numeric::equilibrate(sys_a, sys_b);
    ok = system_started = start(system, sys_a, sys_b);
  }
  psi.resize(plan->instances());
  for (std::size_t k = 0; k < plan->instances(); ++k) psi[k] = plan->modes(k);
  if (!ok) return std::nullopt;

  // The eigenvectors back in unscaled system coordinates, then on the spatial coordinates as
  // segment 3 rebuilds them (numeric/assembly.hpp), through the plan's maps.
  v = scale.asDiagonal() * system.packed_eigenvectors();
  numeric::multiply_into(plan->upper_map(), v, upper);
  // The displacement half only where some output mode has no velocity half (none on the
  // TVS car: one product of two per speed).
  bool need_lower = false;
  for (int j = 0; j < system.size() && !need_lower; ++j) {
    const int member = system.pair_member(j);
    need_lower = member >= 0 && upper_is_zero(upper, j, member);
  }
  if (need_lower) numeric::multiply_into(plan->lower_map(), v, lower);
  const VectorXcd& values = system.eigenvalues();
  std::vector<ModeSample> modes;
  std::vector<cdouble> lambdas;
  modes.reserve(static_cast<std::size_t>(system.size()));  // no regrowth per speed
  lambdas.reserve(static_cast<std::size_t>(system.size()));
  for (int j = 0; j < system.size(); ++j) {
    const int member = system.pair_member(j);
    if (member < 0) continue;
    ModeSample m;
    m.lambda = member == 0 ? cdouble(values(j).real(), 0.0) : values(j);
    m.shape = mode_shape(upper, lower, j, member, m.dominant);
    lambdas.push_back(m.lambda);
    modes.push_back(std::move(m));
  }
  // The order VehicleModel::solve gives: segment 3's print order.
  std::vector<ModeSample> ordered;
  ordered.reserve(modes.size());
  for (const int i : numeric::print_order(lambdas)) {
    ordered.push_back(std::move(modes[static_cast<std::size_t>(i)]));
  }
  return ordered;
}

ContinuedSolver::ContinuedSolver(const VehicleModel& model)
    : state_(std::make_unique<State>(model)) {
  state_->file.resize(2);
  state_->file[1] = model.body_modes();
  state_->edited.resize(2);
}

ContinuedSolver::~ContinuedSolver() = default;

std::vector<ModeSample> ContinuedSolver::solve(double speed) {
  if (auto modes = state_->solve(speed)) return std::move(*modes);
  // Neither continuation nor its QZ start can hold this speed: solve it as the 1974 program
  // did, and start afresh at the next one.
  restart();
  return state_->model.solve(speed);
}

void ContinuedSolver::restart() {
  state_->truck_started = state_->system_started = false;
  state_->last_speed = state_->previous_speed = state_->earlier_speed = NAN;
}

int ContinuedSolver::qz_starts() const {
  return state_->qz_starts;
}
int ContinuedSolver::newton_iterations() const {
  return state_->newton_iterations;
}

}  // namespace dynalist::hunt
