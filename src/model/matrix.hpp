// A dense column-major matrix: the storage order of FORTRAN and of the NAMELIST lists
// that fill it. Plain data so the model stays free of Eigen; numeric maps it with
// Eigen::Map. It sits below the deck and the numerics, which both hold it.
#pragma once

#include <cstddef>
#include <vector>

namespace dynalist::model {

template <class T>
struct Dense {
  int rows = 0;
  int cols = 0;
  std::vector<T> data;  // column-major, rows*cols

  Dense() = default;
  Dense(int r, int c)
      : rows(r), cols(c), data(static_cast<std::size_t>(r) * static_cast<std::size_t>(c), T{}) {}

  // 0-based element access.
  T& operator()(int i, int j) { return data[index(i, j)]; }
  const T& operator()(int i, int j) const { return data[index(i, j)]; }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(rows) +
           static_cast<std::size_t>(i);
  }
  bool empty() const { return data.empty(); }
  friend bool operator==(const Dense&, const Dense&) = default;
};

using Matrix = Dense<double>;
using IntMatrix = Dense<int>;

}  // namespace dynalist::model
