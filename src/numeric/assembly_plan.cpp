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
    p.data = inst.data;
    p.n = inst.ordered;
    p.nonfree = inst.nonfree;
    p.modes = inst.data->mode_count();
    p.spatial_offset = inst.spatial_offset;
    p.eta_offset = size_;
    size_ += p.modes;
    p.e = cp.nonfree_map(inst);
    const int local = 2 * independent_ + p.modes;
    p.global.resize(static_cast<std::size_t>(local));
    for (int l = 0; l < local; ++l) {
      p.global[static_cast<std::size_t>(l)] =
          l < 2 * independent_ ? l : p.eta_offset + (l - 2 * independent_);
    }
    parts_.push_back(std::move(p));
  }
  upper_.setZero(spatial_total_, size_);
  lower_.setZero(spatial_total_, size_);
  for (Part& p : parts_) ok_ = read(p) && ok_;
}

bool AssemblyPlan::refresh(const ComponentData* data) {
  ok_ = true;
  for (Part& p : parts_) {
    if (p.data == data) ok_ = read(p) && ok_;
  }
  return ok_;
}

// Z_k (assembly.hpp), the instance's share Z_k^T A_k Z_k and its rows of U and L.
bool AssemblyPlan::read(Part& p) {
  const ComponentData& c = *p.data;
  auto basis = real_mode_basis(c);
  if (!basis || basis->cols() != p.modes) return false;
  p.psi = std::move(*basis);
  const int ni = independent_, n = p.n, nn = p.nonfree, nf = n - nn, m = p.modes;
  const int local = 2 * ni + m;
  p.z.setZero(2 * n, local);
  p.z.block(0, 0, nn, ni) = p.e;
  p.z.block(n, ni, nn, ni) = p.e;
  if (m > 0) {
    p.z.block(nn, 2 * ni, nf, m) = p.psi.topRows(nf);
    p.z.block(n + nn, 2 * ni, nf, m) = p.psi.bottomRows(nf);
  }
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
    *out = p.phi.transpose() * *kept * p.phi;
  }
  build_state_form(p.mo, p.co, p.ko, p.ak, p.bk);
  multiply_into(p.ak, p.z, p.tmp);
  multiply_transposed_into(p.z, p.tmp, p.a_local);
  multiply_into(p.bk, p.z, p.tmp);
  multiply_transposed_into(p.z, p.tmp, p.b_local);

  // Phi times each half of Z_k: the instance's rows of U and L.
  const MatrixXd up = p.phi * p.z.topRows(n);
  const MatrixXd low = p.phi * p.z.bottomRows(n);
  for (int l = 0; l < local; ++l) {
    const int g = p.global[static_cast<std::size_t>(l)];
    upper_.col(g).segment(p.spatial_offset, c.nj) = up.col(l);
    lower_.col(g).segment(p.spatial_offset, c.nj) = low.col(l);
  }
  return true;
}

void AssemblyPlan::assemble(MatrixXd& a, MatrixXd& b) {
  a.setZero(size_, size_);
  b.setZero(size_, size_);
  for (const Part& p : parts_) {
    const auto local = static_cast<Eigen::Index>(p.global.size());
    for (Eigen::Index col = 0; col < local; ++col) {
      const int gc = p.global[static_cast<std::size_t>(col)];
      for (Eigen::Index row = 0; row < local; ++row) {
        const int gr = p.global[static_cast<std::size_t>(row)];
        a(gr, gc) += p.a_local(row, col);
        b(gr, gc) += p.b_local(row, col);
      }
    }
  }
}

}  // namespace dynalist::numeric
