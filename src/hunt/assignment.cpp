// The Hungarian algorithm (Kuhn-Munkres with potentials) for rectangular score matrices.
#include "hunt/assignment.hpp"

#include <cstddef>
#include <limits>
#include <stdexcept>

namespace dynalist::hunt {

namespace {

// Minimum-cost assignment of n rows into m >= n columns, O(n^2 m): the shortest augmenting
// path form of the Hungarian algorithm. cost is 1-based internally (row/column 0 unused).
std::vector<int> min_cost_rows_into_cols(const std::vector<std::vector<double>>& cost, int n,
                                         int m) {
  const double inf = std::numeric_limits<double>::infinity();
  auto sz = [](int k) { return static_cast<std::size_t>(k); };
  std::vector<double> u(sz(n + 1)), v(sz(m + 1));
  std::vector<int> owner(sz(m + 1), 0), way(sz(m + 1), 0);  // owner[j]: the row in column j
  for (int i = 1; i <= n; ++i) {
    owner[0] = i;
    int j0 = 0;
    std::vector<double> minv(sz(m + 1), inf);
    std::vector<char> used(sz(m + 1), 0);
    do {
      used[sz(j0)] = 1;
      const int i0 = owner[sz(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[sz(j)]) continue;
        const double cur = cost[sz(i0 - 1)][sz(j - 1)] - u[sz(i0)] - v[sz(j)];
        if (cur < minv[sz(j)]) {
          minv[sz(j)] = cur;
          way[sz(j)] = j0;
        }
        if (minv[sz(j)] < delta) {
          delta = minv[sz(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[sz(j)]) {
          u[sz(owner[sz(j)])] += delta;
          v[sz(j)] -= delta;
        } else {
          minv[sz(j)] -= delta;
        }
      }
      j0 = j1;
    } while (owner[sz(j0)] != 0);
    do {
      const int j1 = way[sz(j0)];
      owner[sz(j0)] = owner[sz(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of_row(sz(n), -1);
  for (int j = 1; j <= m; ++j) {
    if (owner[sz(j)] != 0) col_of_row[sz(owner[sz(j)] - 1)] = j - 1;
  }
  return col_of_row;
}

}  // namespace

std::vector<int> max_score_assignment(const std::vector<std::vector<double>>& score) {
  const int rows = static_cast<int>(score.size());
  if (rows == 0) return {};
  const int cols = static_cast<int>(score[0].size());
  for (const auto& r : score) {
    if (static_cast<int>(r.size()) != cols) {
      throw std::invalid_argument("max_score_assignment: ragged score matrix");
    }
  }
  if (cols == 0) return std::vector<int>(static_cast<std::size_t>(rows), -1);
  if (rows <= cols) {
    std::vector<std::vector<double>> cost(score.size(), std::vector<double>(score[0].size()));
    for (std::size_t r = 0; r < score.size(); ++r) {
      for (std::size_t c = 0; c < score[r].size(); ++c) cost[r][c] = -score[r][c];
    }
    return min_cost_rows_into_cols(cost, rows, cols);
  }
  // More rows than columns: assign the columns into the rows, then invert.
  std::vector<std::vector<double>> cost(static_cast<std::size_t>(cols),
                                        std::vector<double>(static_cast<std::size_t>(rows)));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      cost[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)] =
          -score[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    }
  }
  std::vector<int> row_of_col = min_cost_rows_into_cols(cost, cols, rows);
  std::vector<int> col_of_row(static_cast<std::size_t>(rows), -1);
  for (int c = 0; c < cols; ++c) {
    col_of_row[static_cast<std::size_t>(row_of_col[static_cast<std::size_t>(c)])] = c;
  }
  return col_of_row;
}

}  // namespace dynalist::hunt
