// Device: A X = B for a small square A (the sweep's carry between two speeds' truck modes,
// 12 x 12 with 12 right-hand sides, at every speed) by Gaussian elimination with partial
// pivoting in plain loops. Eigen's PartialPivLU takes its blocked path and packs its
// triangular solves like a large product at these sizes (measured: a few per cent of a
// continued speed); LAPACK's dgesv would go through OpenBLAS's lock, which the sweep's
// threads avoid (gemm.cpp). Rounding as any partial-pivoting LU, not Eigen's bits.
#pragma once

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

// Overwrites b with A^-1 b (a is taken by value: it is eliminated in place). False, b then
// unspecified, when a pivot is zero or not finite (A singular to working precision).
bool small_solve(MatrixXd a, MatrixXd& b);

}  // namespace dynalist::numeric
