// The bridge between the model's plain column-major Dense<T> and Eigen.
// Numeric code works on Eigen matrices; the model and the results stay Eigen-free.
// Only numeric (and hunt) include this header.
#pragma once

#include <Eigen/Dense>

#include "model/matrix.hpp"
#include "numeric/component_data.hpp"

namespace dynalist::numeric {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

template <class T>
using EigenMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// A read-only Eigen view of a Dense<T> (no copy).
template <class T>
Eigen::Map<const EigenMatrix<T>> view(const model::Dense<T>& m) {
  return Eigen::Map<const EigenMatrix<T>>(m.data.data(), m.rows, m.cols);
}

// A copy of an Eigen expression as a Dense<T>.
template <class Derived>
model::Dense<typename Derived::Scalar> to_dense(const Eigen::MatrixBase<Derived>& m) {
  model::Dense<typename Derived::Scalar> out(static_cast<int>(m.rows()),
                                             static_cast<int>(m.cols()));
  Eigen::Map<EigenMatrix<typename Derived::Scalar>>(out.data.data(), m.rows(), m.cols()) = m;
  return out;
}

}  // namespace dynalist::numeric
