// Device: segment 3's real-form assembly (assembly.hpp) repeated for pencils that differ only
// in the data of some components, as in the hunting sweep, where the truck's modes and creep
// damping change from speed to speed and the body, the constraint maps E_k and the layout do
// not. What does not change is computed once; a refreshed component costs its state form and
// four small products per instance of it.
//
// The plan also holds the spatial maps: U and L, the rows Phi_k [Z_k's upper half] and
// Phi_k [Z_k's lower half] of every instance placed in the system's columns, so that the
// spatial halves of all eigenvectors (spatial_halves() in assembly.hpp) are two products,
// upper = U v and lower = L v.
//
// The pencil equals assemble()'s up to rounding (BLAS sums the products in another order), as
// do the halves: tests/numeric/assembly_plan_test.cpp. Segment 3 itself keeps assemble(), whose
// sums the golden listings were checked with.
#pragma once

#include <vector>

#include "numeric/coupling.hpp"
#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

class AssemblyPlan {
 public:
  // Reads every instance's component data (it must outlive the plan). ok() is false when some
  // component's conjugate pairs are not whole: only the complex form can take it.
  explicit AssemblyPlan(const Coupling& cp);

  // The component data at `data` changed (new modes or matrices, the same numbers of
  // coordinates and kept modes): every instance of it is read again. False as for ok().
  bool refresh(const ComponentData* data);

  bool ok() const { return ok_; }
  int size() const { return size_; }
  std::size_t instances() const { return parts_.size(); }
  int eta_offset(std::size_t k) const { return parts_[k].eta_offset; }
  // Instance k's component data (instances of one component share their modes).
  const ComponentData* component(std::size_t k) const { return parts_[k].instance.data; }
  // Instance k's kept modes as the real basis the pencil is written in (2 NFREE x m_k).
  const MatrixXd& modes(std::size_t k) const { return parts_[k].psi; }

  // The synthesized pencil (lambda A + B) w = 0 of the current data.
  void assemble(MatrixXd& a, MatrixXd& b);
  // The spatial maps (spatial_total x size()) of the current data.
  const MatrixXd& upper_map() const { return upper_; }
  const MatrixXd& lower_map() const { return lower_; }

 private:
  struct Part {
    Instance instance;
    int eta_offset = 0, modes = 0;
    MatrixXd e, psi, z, zt, ak, bk, akz, bkz, a_local, b_local, tmp, up, low;  // akz = A_k Z_k
    MatrixXd phi, mass, damping, stiffness, mo, co, ko;  // the inputs last read, PHI^T X PHI
    std::vector<int> global;                             // local coordinate -> system coordinate
  };
  void read_all(const ComponentData* data);
  bool read(Part& p, const Part* first);
  static void read_state_form(Part& p, const ComponentData& c);

  std::vector<Part> parts_;
  int size_ = 0, independent_ = 0, spatial_total_ = 0;
  bool ok_ = true;
  MatrixXd upper_, lower_;
};

}  // namespace dynalist::numeric
