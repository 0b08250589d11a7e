// Format reversion and the "listed by rows" layout shared by Tables 2-7.
#include "listing/records.hpp"

#include <algorithm>
#include <vector>

#include "listing/edit.hpp"

namespace dynalist::listing {

void write_e_records(Printer& p, std::span<const double> xs, int per_line, int w, int d) {
  const auto step = static_cast<std::size_t>(per_line);
  for (std::size_t k = 0; k < xs.size(); k += step) {
    p.single(format_e_list(xs.subspan(k, std::min(step, xs.size() - k)), w, d));
  }
}

void write_i_records(Printer& p, std::span<const int> vs, int per_line, int w) {
  const auto step = static_cast<std::size_t>(per_line);
  for (std::size_t k = 0; k < vs.size(); k += step) {
    p.single(format_i_list(vs.subspan(k, std::min(step, vs.size() - k)), w));
  }
}

std::span<const double> column_of(const deck::Matrix& m, int j) {
  return std::span<const double>(m.data).subspan(m.index(0, j), static_cast<std::size_t>(m.rows));
}

std::vector<double> row_of(const deck::Matrix& m, int i) {
  std::vector<double> row;
  row.reserve(static_cast<std::size_t>(m.cols));
  for (int j = 0; j < m.cols; ++j) row.push_back(m(i, j));
  return row;
}

void write_matrix_by_rows(Printer& p, std::string_view title, const deck::Matrix& m) {
  p.skip(title);  // (1H0,title)
  for (int i = 0; i < m.rows; ++i) {
    p.skip("ROW" + format_i(i + 1, 5));           // (1H0,3HROW,I5)
    write_e_records(p, row_of(m, i), 10, 12, 5);  // (1X,1P10E12.5)
  }
}

}  // namespace dynalist::listing
