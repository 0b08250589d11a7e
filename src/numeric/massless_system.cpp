// Segment 3 without the massless velocities: see massless_system.hpp.
#include "numeric/massless_system.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "numeric/massless.hpp"

namespace dynalist::numeric {

namespace {

// "coordinate 3 of instance 2 (PRENAM 1.00) and ..." for the spatial coordinates (all
// instances, PRENAM order) that a vector moves.
std::string system_coordinates(const Coupling& cp, const VectorXd& moved) {
  const double big = moved.size() ? moved.maxCoeff() : 0.0;
  std::string out;
  int count = 0;
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    for (int j = 0; j < inst.data->nj; ++j) {
      if (!(moved(inst.spatial_offset + j) > 1e-6 * big)) continue;
      char buf[96];
      std::snprintf(buf, sizeof buf, "coordinate %d of instance %zu (PRENAM %.2f)", j + 1, k + 1,
                    inst.data->name);
      out += (count++ ? ", " : "") + std::string(buf);
    }
  }
  return out.empty() ? std::string("no coordinate") : out;
}

// The spatial halves (upper: METHOD.md's velocity half, the displacement of the 1974 form's
// eigenvectors; lower: its velocity) of pencil vectors w given in equilibrated coordinates.
template <class S>
void spatial_of(const Coupling& cp, const Assembled<S>& sys, const VectorXd& scale,
                const EigenMatrix<S>& w, EigenMatrix<S>& upper, EigenMatrix<S>& lower) {
  spatial_halves(cp, sys, EigenMatrix<S>(scale.asDiagonal() * w), upper, lower);
}

InputFault undetermined(const Coupling& cp, const VectorXd& moved, bool singular) {
  const std::string where = system_coordinates(cp, moved);
  return fault("NCOMP", 1, 1,
               singular ? "segment 3: the synthesized system is singular: " + where +
                              " can move with no mass, no damping and no stiffness after the "
                              "constraints, so that motion is undetermined"
                        : "segment 3: the massless, undamped motion of " + where +
                              " is not determined by its stiffness after the constraints "
                              "(its roots at infinity are not simple)");
}

}  // namespace

template <class S>
SystemEigensolution<S> solve_without_massless_velocities(const Coupling& cp,
                                                         const Assembled<S>& sys, EigenMatrix<S> a,
                                                         EigenMatrix<S> b, const VectorXd& scale,
                                                         MasslessReport& report,
                                                         InputFaults& faults) {
  const Eigen::Index n = a.rows();
  const CommonNullSpace<S> null = common_null_space(a, b);
  const Eigen::Index d = null.right.cols();
  report.order = static_cast<int>(n);
  report.rank = static_cast<int>(n - d);
  EigenMatrix<S> upper, lower;
  if (d != null.left.cols()) {  // no square pencil is left: singular whatever is taken out
    spatial_of(cp, sys, scale, null.right.cols() ? null.right : null.left, upper, lower);
    faults.push_back(undetermined(
        cp, upper.cwiseAbs().rowwise().maxCoeff() + lower.cwiseAbs().rowwise().maxCoeff(), true));
    return {};
  }
  if (d > 0) {
    // Massless velocities are [0 ; n]: their upper (displacement) half is zero. A common
    // null vector with a displacement is a coordinate with nothing on it at all.
    spatial_of(cp, sys, scale, null.right, upper, lower);
    for (Eigen::Index j = 0; j < d; ++j) {
      const double norm = std::sqrt(upper.col(j).squaredNorm() + lower.col(j).squaredNorm());
      if (norm > 0.0) upper.col(j) /= norm, lower.col(j) /= norm;
    }
    const auto svd = Eigen::JacobiSVD<EigenMatrix<S>>(upper, Eigen::ComputeThinU);
    if (svd.singularValues().size() > 0 && svd.singularValues()(0) > 1e-8) {
      faults.push_back(undetermined(cp, svd.matrixU().col(0).cwiseAbs(), true));
      return {};
    }
    MatrixXd directions(lower.rows(), 2 * d);
    directions.leftCols(d) = lower.real();
    if constexpr (std::is_same_v<S, double>) {
      directions.rightCols(d).setZero();
    } else {
      directions.rightCols(d) = lower.imag();
    }
    report.directions = to_dense(echelon_basis(directions));
    a = null.left_rest.transpose() * a * null.right_rest;
    b = null.left_rest.transpose() * b * null.right_rest;
  }
  const PencilStructure<S> structure = pencil_structure(a, b);
  if (structure.status != PencilStructure<S>::Status::regular) {
    const EigenMatrix<S> fault =
        d > 0 ? EigenMatrix<S>(null.right_rest * structure.fault) : EigenMatrix<S>(structure.fault);
    spatial_of(cp, sys, scale, fault, upper, lower);
    faults.push_back(undetermined(cp, upper.cwiseAbs().rowwise().maxCoeff(),
                                  structure.status == PencilStructure<S>::Status::singular));
    return {};
  }
  typename std::conditional<std::is_same_v<S, double>, RealGeneralizedEigenSolver,
                            ComplexGeneralizedEigenSolver>::type solver;
  // (lambda A + B) w = 0 is LAPACK's B w = lambda (-A) w.
  const EigenStatus st = solver.compute(std::move(b), EigenMatrix<S>(-a), true);
  const auto simple = static_cast<int>(structure.infinite.cols());
  if (st != EigenStatus::ok || solver.infinite_count() != simple ||
      solver.indeterminate_count() > 0) {
    faults.push_back(fault(
        "NCOMP", 1, 1,
        "segment 3: the eigensolution of the synthesized system (singular mass) " +
            (st != EigenStatus::ok
                 ? std::string("failed: ") + to_string(st)
                 : "is numerically ill-determined: " + std::to_string(solver.infinite_count()) +
                       " roots at infinity where the structure has " + std::to_string(simple))));
    return {};
  }
  SystemEigensolution<S> out = take_solution(solver);
  if (d > 0) out.vectors = null.right_rest * out.vectors;  // real: the packing is kept
  out.massless = static_cast<int>(d);
  report.infinite_roots = static_cast<int>(d) + simple;
  return out;
}

bool may_have_massless_directions(const Coupling& cp, const std::vector<MatrixXd>& nonfree_maps) {
  // The system's mass in its independent coordinates is singular exactly when its Schur
  // complement on the non-free ones is, S = sum_k E_k^T (Mo_k / M_ff,k) E_k, for free masses
  // M_ff,k that are not singular themselves (where one is, segment 1 found massless free
  // coordinates: always the careful path). S has the order of the independent non-free
  // coordinates, a few per car, so this costs next to nothing beside the solve.
  const auto ni = static_cast<Eigen::Index>(cp.independent_nonfree.size());
  MatrixXd s = MatrixXd::Zero(ni, ni);
  const ComponentData* last = nullptr;
  MatrixXd schur;
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    if (inst.data != last) {
      last = inst.data;
      const auto phi = view(inst.data->phi);
      const MatrixXd mo = phi.transpose() * view(inst.data->mass) * phi;
      const Eigen::Index nn = inst.nonfree, nf = inst.ordered - inst.nonfree;
      schur = mo.topLeftCorner(nn, nn);
      if (nf > 0) {
        const MatrixXd mff = mo.bottomRightCorner(nf, nf);
        if (mass_rank(mff).singular()) return true;
        schur -= mo.topRightCorner(nn, nf) *
                 Eigen::PartialPivLU<MatrixXd>(mff).solve(mo.bottomLeftCorner(nf, nn));
      }
    }
    const MatrixXd& e = nonfree_maps[k];
    s += e.transpose() * schur * e;
  }
  return ni > 0 && mass_rank(s).singular();
}

template SystemEigensolution<double> solve_without_massless_velocities(
    const Coupling&, const Assembled<double>&, MatrixXd, MatrixXd, const VectorXd&, MasslessReport&,
    InputFaults&);
template SystemEigensolution<cdouble> solve_without_massless_velocities(
    const Coupling&, const Assembled<cdouble>&, MatrixXcd, MatrixXcd, const VectorXd&,
    MasslessReport&, InputFaults&);

}  // namespace dynalist::numeric
