// Segment 3's assembly for pencils that differ in a few components: see assembly_plan.hpp.
#include "numeric/assembly_plan.hpp"

#include <tuple>

#include "numeric/assembly.hpp"
#include "numeric/gemm.hpp"
#include "numeric/state_form.hpp"

namespace dynalist::numeric {

AssemblyPlan::AssemblyPlan(const Coupling& cp)
    : independent_(static_cast<int>(cp.independent_nonfree.size())),
      spatial_total_(cp.spatial_total) {
  size_ = 2 * independent_;
  for (const Instance& inst : cp.instances) {
    Part p;
    p.modes = inst.data->mode_count();
    p.eta_offset = size_;
    size_ += p.modes;
    p.instance = inst;
    p.e = cp.nonfree_map(inst);
    p.global = system_indices(independent_, p.eta_offset, p.modes);
    parts_.push_back(std::move(p));
  }
  upper_.setZero(spatial_total_, size_);
  lower_.setZero(spatial_total_, size_);
  read_all(nullptr);
}

bool AssemblyPlan::refresh(const ComponentData* data) {
  read_all(data);
  return ok_;
}

// The instances of `data` (of every component for nullptr). The first instance of a component
// forms its basis and state form; the others (the sweep's second truck) take them from it.
void AssemblyPlan::read_all(const ComponentData* data) {
  ok_ = true;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    Part& p = parts_[k];
    if (data != nullptr && p.instance.data != data) continue;
    const Part* first = nullptr;
    for (std::size_t j = 0; j < k && first == nullptr; ++j) {
      if (parts_[j].instance.data == p.instance.data) first = &parts_[j];
    }
    ok_ = read(p, first) && ok_;
  }
}

// Z_k (assembly.hpp), the instance's share Z_k^T A_k Z_k and its rows of U and L; the basis
// and the component's state form from `first`, another instance of the same component read
// just before, when there is one.
bool AssemblyPlan::read(Part& p, const Part* first) {
  const ComponentData& c = *p.instance.data;
  if (first != nullptr) {
    if (first->psi.cols() != p.modes) return false;
    p.psi = first->psi;
    p.phi = first->phi;
    p.ak = first->ak;
    p.bk = first->bk;
  } else {
    auto basis = real_mode_basis(c);
    if (!basis || basis->cols() != p.modes) return false;
    p.psi = std::move(*basis);
    read_state_form(p, c);
  }
  p.z = instance_basis(p.instance, p.e, p.psi, independent_);
  p.zt = p.z.transpose();  // once for both shares (a transposed operand is copied per call)
  const int n = p.instance.ordered, nj = static_cast<int>(p.phi.rows());
  const int zc = static_cast<int>(p.z.cols()), zr = static_cast<int>(p.z.rows());
  // Z_k = [Z_e | Z_psi]: the constraint columns (E_k's, per instance) and the mode columns
  // (Psi_k's, the same for every instance of the component). Another instance's products in
  // the mode columns are this one's: only the constraint columns and rows are formed anew.
  // Each element of a product is the same sum in the same order whichever columns are formed
  // with it, so the pencil has the bits of the whole products.
  const int ce = 2 * independent_;  // Z_e's columns
  const bool share = first != nullptr && first->z.rows() == zr && first->z.cols() == zc;
  const int cols = share ? ce : zc;  // the columns formed here: Z_e's first, then Z_psi's
  auto product_pair = [&](const MatrixXd& k, MatrixXd& kz, MatrixXd& local, const MatrixXd* kz0,
                          const MatrixXd* local0) {
    if (share) {
      kz = *kz0;
      local = *local0;
    } else {
      kz.resize(zr, zc);
      local.resize(zc, zc);
    }
    // K Z's first `cols` columns, then Z^T (K Z) in those columns (every row) and, when
    // sharing, in Z_e's rows of the mode columns.
    small_dgemm('N', 'N', zr, cols, zr, 1.0, k.data(), zr, p.z.data(), zr, 0.0, kz.data(), zr);
    small_dgemm('N', 'N', zc, cols, zr, 1.0, p.zt.data(), zc, kz.data(), zr, 0.0, local.data(), zc);
    if (share && zc > ce) {
      small_dgemm('N', 'N', ce, zc - ce, zr, 1.0, p.zt.data(), zc, kz.data() + ce * zr, zr, 0.0,
                  local.data() + ce * zc, zc);
    }
  };
  product_pair(p.ak, p.akz, p.a_local, share ? &first->akz : nullptr,
               share ? &first->a_local : nullptr);
  product_pair(p.bk, p.bkz, p.b_local, share ? &first->bkz : nullptr,
               share ? &first->b_local : nullptr);

  // Phi times each half of Z_k: the instance's rows of U and L (the mode columns shared too).
  if (share) {
    p.up = first->up;
    p.low = first->low;
  } else {
    p.up.resize(nj, zc);
    p.low.resize(nj, zc);
  }
  small_dgemm('N', 'N', nj, cols, n, 1.0, p.phi.data(), nj, p.z.data(), zr, 0.0, p.up.data(), nj);
  small_dgemm('N', 'N', nj, cols, n, 1.0, p.phi.data(), nj, p.z.data() + n, zr, 0.0, p.low.data(),
              nj);
  for (std::size_t l = 0; l < p.global.size(); ++l) {
    const int g = p.global[l];
    const auto col = static_cast<Eigen::Index>(l);
    upper_.col(g).segment(p.instance.spatial_offset, c.nj) = p.up.col(col);
    lower_.col(g).segment(p.instance.spatial_offset, c.nj) = p.low.col(col);
  }
  return true;
}

// The component's ordered state form A_k, B_k.
void AssemblyPlan::read_state_form(Part& p, const ComponentData& c) {
  // PHI^T M PHI and the others, each formed again only when its matrix or PHI changed (a
  // speed changes the truck's damping alone).
  const auto phi = view(c.phi);
  const bool same_phi = p.phi.rows() == phi.rows() && p.phi.cols() == phi.cols() && p.phi == phi;
  if (!same_phi) p.phi = phi;
  for (auto [in, kept, out] :
       {std::tuple{&c.mass, &p.mass, &p.mo}, std::tuple{&c.damping, &p.damping, &p.co},
        std::tuple{&c.stiffness, &p.stiffness, &p.ko}}) {
    const auto given = view(*in);
    if (same_phi && kept->rows() == given.rows() && kept->cols() == given.cols() &&
        *kept == given) {
      continue;
    }
    *kept = given;
    multiply_into(*kept, p.phi, p.tmp);  // by the small kernel, as every product here
    multiply_transposed_into(p.phi, p.tmp, *out);
  }
  build_state_form(p.mo, p.co, p.ko, p.ak, p.bk);
}

void AssemblyPlan::assemble(MatrixXd& a, MatrixXd& b) {
  a.setZero(size_, size_);
  b.setZero(size_, size_);
  for (const Part& p : parts_) add_share(p.global, p.a_local, p.b_local, a, b);
}

}  // namespace dynalist::numeric
