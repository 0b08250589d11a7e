// Device: C = A * B through BLAS (dgemm / zgemm of OpenBLAS). The eigenvector products
// of segment 3 (residuals, rebuild) are as large as the eigenproblem itself; BLAS's tuned
// kernels keep them a small fraction of the QZ time, where Eigen's portable ones would not.
#pragma once

#include "numeric/eigen_bridge.hpp"

namespace dynalist::numeric {

MatrixXd product(const MatrixXd& a, const MatrixXd& b);
MatrixXcd product(const MatrixXcd& a, const MatrixXcd& b);

}  // namespace dynalist::numeric
