// FORTRAN records: a WRITE with format (1X,1P10E12.5) and a list longer than ten values
// starts a new record every ten (format reversion), each with the same control character.
// These helpers keep the block functions as close as possible to their FORMAT statements.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "deck/matrix.hpp"
#include "listing/printer.hpp"

namespace dynalist::listing {

// (1X,1P<per_line>E<w>.<d>): per_line values a line. An empty list prints nothing.
void write_e_records(Printer& p, std::span<const double> xs, int per_line, int w, int d);

// (1X,<per_line>I<w>): per_line integers a line. An empty list prints nothing.
void write_i_records(Printer& p, std::span<const int> vs, int per_line, int w);

// A matrix "listed by rows": (1H0,title), then per row (1H0,3HROW,I5) and its values in
// (1X,1P10E12.5).
void write_matrix_by_rows(Printer& p, std::string_view title, const deck::Matrix& m);

// Column j (0-based) of a column-major matrix, and row i.
std::span<const double> column_of(const deck::Matrix& m, int j);
std::vector<double> row_of(const deck::Matrix& m, int i);

}  // namespace dynalist::listing
