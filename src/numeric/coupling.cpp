// couple(): the instances of a $SYN step, G to ordered coordinates, the G_d elimination.
#include "numeric/coupling.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "numeric/massless.hpp"

namespace dynalist::numeric {

namespace {

long long name_key(double name) {
  return std::llround(name * 100.0);
}

std::string f62(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string available_names(const std::vector<ComponentData>& file) {
  std::string out;
  for (const auto& c : file) out += (out.empty() ? "" : ", ") + f62(c.name);
  return out.empty() ? std::string("none") : out;
}

void find_instances(Coupling& cp, const std::vector<ComponentData>& file, const model::Segment3& s,
                    InputFaults& faults) {
  if (s.ncomp != static_cast<int>(s.prenam.size())) {
    faults.push_back(fault("NCOMP", 1, 1,
                           "NCOMP = " + std::to_string(s.ncomp) + " but PRENAM has " +
                               std::to_string(s.prenam.size()) + " name(s)"));
  }
  for (std::size_t k = 0; k < s.prenam.size(); ++k) {
    const ComponentData* found = nullptr;
    for (const auto& c : file) {
      if (name_key(c.name) == name_key(s.prenam[k])) {
        found = &c;
        break;
      }
    }
    if (!found) {
      faults.push_back(fault("PRENAM", static_cast<int>(k) + 1, 1,
                             "PRENAM(" + std::to_string(k + 1) + ") = " + f62(s.prenam[k]) +
                                 ": no such component on the component data file (it has " +
                                 available_names(file) + ")"));
      continue;
    }
    Instance inst;
    inst.data = found;
    inst.spatial_offset = cp.spatial_total;
    inst.ordered_offset = cp.ordered_total;
    inst.ordered = found->ncon + found->nrigs + found->nfree;
    inst.nonfree = found->ncon + found->nrigs;
    cp.spatial_total += found->nj;
    cp.ordered_total += inst.ordered;
    cp.instances.push_back(inst);
  }
}

void check_shapes(const Coupling& cp, const model::Segment3& s, InputFaults& faults) {
  if (s.g.rows != s.nrowg) {
    faults.push_back(fault("NROWG", 1, 1,
                           "NROWG = " + std::to_string(s.nrowg) + " but G has " +
                               std::to_string(s.g.rows) + " row(s)"));
  }
  if (s.g.cols != cp.spatial_total) {
    faults.push_back(fault("G", 1, 1,
                           "G has " + std::to_string(s.g.cols) + " column(s); the instances have " +
                               std::to_string(cp.spatial_total) +
                               " spatial coordinates (sum of NJ)"));
  }
  int nonfree_total = 0;
  for (const auto& inst : cp.instances) nonfree_total += inst.nonfree;
  if (s.nrowg < 0 || s.nrowg > nonfree_total) {
    faults.push_back(fault("NROWG", 1, 1,
                           "NROWG = " + std::to_string(s.nrowg) +
                               " must be between 0 and the number of non-free "
                               "coordinates of the instances (" +
                               std::to_string(nonfree_total) + ")"));
  }
}

void read_iarang(Coupling& cp, const model::Segment3& s, InputFaults& faults) {
  const int n = cp.ordered_total;
  if (static_cast<int>(s.iarang.size()) != n) {
    faults.push_back(fault("IARANG", 1, 1,
                           "IARANG has " + std::to_string(s.iarang.size()) +
                               " value(s); the instances have " + std::to_string(n) +
                               " ordered coordinates"));
    return;
  }
  cp.position_in_b.assign(static_cast<std::size_t>(n), -1);
  cp.a_of_b.assign(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const int b = s.iarang[static_cast<std::size_t>(j)];
    const std::string what = "IARANG(" + std::to_string(j + 1) + ") = " + std::to_string(b);
    if (b < 1 || b > n) {
      faults.push_back(fault("IARANG", j + 1, 1, what + " is outside 1.." + std::to_string(n)));
    } else if (cp.a_of_b[static_cast<std::size_t>(b - 1)] >= 0) {
      faults.push_back(fault("IARANG", j + 1, 1,
                             what + " repeats IARANG(" +
                                 std::to_string(cp.a_of_b[static_cast<std::size_t>(b - 1)] + 1) +
                                 "): IARANG must be a permutation"));
    } else {
      cp.a_of_b[static_cast<std::size_t>(b - 1)] = j;
      cp.position_in_b[static_cast<std::size_t>(j)] = b - 1;
    }
  }
}

MatrixXd ordered_g(const Coupling& cp, const model::Segment3& s) {
  const auto g = view(s.g);
  MatrixXd go(s.nrowg, cp.ordered_total);
  for (const auto& inst : cp.instances) {
    go.middleCols(inst.ordered_offset, inst.ordered) =
        g.middleCols(inst.spatial_offset, inst.data->nj) * view(inst.data->phi);
  }
  return go;
}

// G must not touch a free coordinate: report the G element that does.
void check_free_columns(const Coupling& cp, const model::Segment3& s, const MatrixXd& go,
                        InputFaults& faults) {
  const auto g = view(s.g);
  for (std::size_t k = 0; k < cp.instances.size(); ++k) {
    const Instance& inst = cp.instances[k];
    const auto phi = view(inst.data->phi);
    for (int f = inst.nonfree; f < inst.ordered; ++f) {
      const int a = inst.ordered_offset + f;
      for (int r = 0; r < s.nrowg; ++r) {
        const double scale =
            g.row(r).middleCols(inst.spatial_offset, inst.data->nj).cwiseAbs().maxCoeff() *
            phi.col(f).cwiseAbs().maxCoeff();
        if (std::abs(go(r, a)) <= 1e-12 * scale) continue;
        int column = inst.spatial_offset;  // the spatial G column responsible
        for (int j = 0; j < inst.data->nj; ++j) {
          if (g(r, inst.spatial_offset + j) != 0.0 && phi(j, f) != 0.0) {
            column = inst.spatial_offset + j;
            break;
          }
        }
        faults.push_back(
            fault("G", r + 1, column + 1,
                  "G(" + std::to_string(r + 1) + "," + std::to_string(column + 1) +
                      ") involves free coordinate " + std::to_string(f - inst.nonfree + 1) +
                      " of instance " + std::to_string(k + 1) + " (PRENAM " + f62(inst.data->name) +
                      "): constraints may act only on constraint and rigid-body coordinates"));
        break;
      }
    }
  }
}

void eliminate(Coupling& cp, const MatrixXd& go, InputFaults& faults) {
  const int n = cp.ordered_total, nd = cp.nrowg;
  MatrixXd gb(nd, n);
  for (int a = 0; a < n; ++a) gb.col(cp.position_in_b[static_cast<std::size_t>(a)]) = go.col(a);
  const MatrixXd gd = gb.leftCols(nd);
  if (nd == 0) {
    cp.elimination = MatrixXd::Zero(0, n);
    cp.g_dependent_condition = 1.0;
    return;
  }
  Eigen::FullPivLU<MatrixXd> lu(gd);
  const double rcond = lu.rcond();
  cp.g_dependent_condition = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  // Judged by its singular values: an LU's condition estimate of a rank-deficient G_d means
  // nothing (it read 8.000E+00 for one).
  const VectorXd sigma = Eigen::JacobiSVD<MatrixXd>(gd).singularValues();
  const double largest = sigma(0), smallest = sigma(nd - 1);
  int rank = 0;
  while (rank < nd && sigma(rank) > rank_tolerance(nd) * largest) ++rank;
  if (rank < nd || !(smallest > 1e-14 * largest)) {
    // The column FullPivLU pivots last is the most dependent one.
    const int p = static_cast<int>(lu.permutationQ().indices()(nd - 1));
    const int a = cp.a_of_b[static_cast<std::size_t>(p)];
    char how[96];
    if (rank < nd) {
      std::snprintf(how, sizeof how, "singular: rank %d of %d", rank, nd);
    } else {
      std::snprintf(how, sizeof how,
                    "numerically singular: smallest singular value %.3E, %.1E of the largest",
                    smallest, smallest / largest);
    }
    const std::string which =
        rank == 0 ? "; every column of it is zero"
                  : "; its column " + std::to_string(p + 1) + " (IARANG(" + std::to_string(a + 1) +
                        ") = " + std::to_string(p + 1) + ") depends on the others";
    faults.push_back(fault("IARANG", a + 1, 1,
                           "the dependent block G_d (the first NROWG = " + std::to_string(nd) +
                               " columns after IARANG) is " + how + which));
    return;
  }
  cp.elimination = -lu.solve(gb.rightCols(n - nd));
}

}  // namespace

MatrixXd Coupling::nonfree_map(const Instance& inst) const {
  const auto ni = static_cast<Eigen::Index>(independent_nonfree.size());
  MatrixXd e = MatrixXd::Zero(inst.nonfree, ni);
  for (int i = 0; i < inst.nonfree; ++i) {
    const int b = position_in_b[static_cast<std::size_t>(inst.ordered_offset + i)];
    for (Eigen::Index c = 0; c < ni; ++c) {
      const int bc = independent_nonfree[static_cast<std::size_t>(c)];
      if (b < nrowg) {
        e(i, c) = elimination(b, bc - nrowg);
      } else if (b == bc) {
        e(i, c) = 1.0;
      }
    }
  }
  return e;
}

MatrixXd Coupling::full_map() const {
  const int ni = ordered_total - nrowg;
  MatrixXd l = MatrixXd::Zero(ordered_total, ni);
  for (int a = 0; a < ordered_total; ++a) {
    const int b = position_in_b[static_cast<std::size_t>(a)];
    if (b < nrowg) {
      l.row(a) = elimination.row(b);
    } else {
      l(a, b - nrowg) = 1.0;
    }
  }
  return l;
}

Outcome<Coupling> couple(const std::vector<ComponentData>& file, const model::Segment3& s) {
  Coupling cp;
  cp.nrowg = s.nrowg;
  InputFaults faults;  // each check runs on what the ones before it passed
  find_instances(cp, file, s, faults);
  if (faults.empty()) check_shapes(cp, s, faults);
  if (faults.empty()) read_iarang(cp, s, faults);
  if (!faults.empty()) return Outcome<Coupling>(std::move(faults));
  const MatrixXd go = ordered_g(cp, s);
  check_free_columns(cp, s, go, faults);
  if (faults.empty()) eliminate(cp, go, faults);
  if (!faults.empty()) return Outcome<Coupling>(std::move(faults));
  for (int b = cp.nrowg; b < cp.ordered_total; ++b) {
    const int a = cp.a_of_b[static_cast<std::size_t>(b)];
    for (const auto& inst : cp.instances) {
      if (a >= inst.ordered_offset && a < inst.ordered_offset + inst.nonfree) {
        cp.independent_nonfree.push_back(b);
      }
    }
  }
  return cp;
}

}  // namespace dynalist::numeric
