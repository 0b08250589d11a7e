// The blocks of a listing (../shared/spec/LISTING.md) as compare reads them, from the
// program's own listing or from the scan of a 1974 printout: every number with its text as
// printed, what it was read as, and its line. A block the listing does not hold is absent
// (std::nullopt, or empty rows): a partial archive is normal.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dynalist::archive {

struct Number {
  std::string text;     // as printed (an OCR'd scan: as the scan holds it)
  std::string read_as;  // after the OCR repairs inside numbers (== text when none)
  double value = 0.0;   // NaN for I (indefinite) and '*' fields, +-infinity for R / -R
  int line = 0;         // 1-based line of the file
  bool repaired() const { return read_as != text; }
};

// One row of a matrix listed by rows (ROW n), or one column of G (COLUMN n).
struct Row {
  int number = 0;  // as the ROW/COLUMN line says, or counted when the scan lost that line
  int line = 0;
  std::vector<Number> values;
};

struct Matrix {
  bool present = false;  // its title was found
  int line = 0;
  std::vector<Row> rows;
};

struct ComponentBlock {
  int line = 0;
  std::optional<Number> name;  // COMNAM, F6.2
  std::optional<Number> nj, ncon, nrigs, nfree;
  Matrix amass, damp, stiff, phi;
  std::optional<std::vector<Number>> free_coordinates;  // NCORCN
};

// Segment 3's header lines (NCOMP, NROWG, PRENAM), G by columns and IARANG.
struct SynthesisBlock {
  int line = 0;
  std::optional<Number> ncomp, nrowg;
  std::optional<std::vector<Number>> prenam;
  Matrix g;  // rows are the columns of G
  std::optional<std::vector<Number>> iarang;
};

struct Pair {
  Number real, imag;
  int line = 0;
};

struct Eigenvector {
  int line = 0;
  std::optional<Pair> root;  // the root the heading names
  std::vector<Pair> entries;
};

struct ResultsBlock {
  int line = 0;
  bool has_eigenvalues = false;  // the EIGENVALUES heading was found
  std::vector<Pair> eigenvalues;
  std::vector<Eigenvector> vectors;
};

// A number the reader found where a pair (real, imaginary) was due, alone on its line.
struct Unpaired {
  Number number;
  std::string block;
};

struct Listing {
  std::vector<std::string> lines;  // the file's lines, for the report
  std::vector<ComponentBlock> components;
  std::vector<SynthesisBlock> syntheses;
  std::vector<ResultsBlock> results;
  std::vector<Unpaired> unpaired;
  bool empty() const { return components.empty() && syntheses.empty() && results.empty(); }
};

}  // namespace dynalist::archive
