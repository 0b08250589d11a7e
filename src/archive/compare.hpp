// Comparing an archived listing with a rerun's, block by block (listing_model.hpp). Blocks
// match by heading and order (components also by name); matrix rows by their ROW number;
// roots and eigenvectors by value, since the order inside a conjugate pair carries no
// meaning and a vector whose root heading has a typo still belongs to the nearest root.
// Each archive number is identical (the same text once OCR repairs are made), within
// tolerance (|a-b| <= rtol max(|a|,|b|)) or different; a difference where the archive
// disagrees with itself and the rerun agrees with the other side is marked a likely
// transcription error. What the rerun has and the archive lacks is listed, not counted.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "archive/listing_model.hpp"

namespace dynalist::archive {

struct CompareOptions {
  double rtol = 1e-6;  // the report's own last-digit noise sits below it (METHOD.md)
};

enum class Verdict { identical, within_tolerance, different };

struct Finding {
  std::string block;  // "STIFF of component 1.00", "EIGENVALUES", ...
  std::string where;  // "STIFF of component 1.00, row 2, column 4", "root 6, real part"
  Number archive;
  std::optional<Number> rerun;  // none: the rerun has nothing there
  Verdict verdict = Verdict::different;
  double relative = 0.0;  // |a-b| / max(|a|,|b|)
  bool likely_transcription_error = false;
  std::string note;  // what makes it one: the other side of the archive, as printed
};

struct RepairFound {
  Number archive;  // text: as printed; read_as: the repair
  std::string where;
};

struct BlockCounts {
  std::string block;
  int compared = 0, identical = 0, within_tolerance = 0, different = 0, repaired = 0;
};

struct Comparison {
  double rtol = 1e-6;
  std::vector<BlockCounts> blocks;  // in the archive's order
  std::vector<Finding> differences;
  std::vector<Finding> within_tolerance;
  std::vector<RepairFound> repairs;
  std::vector<std::string> missing;  // what the rerun holds and the archive lacks
  std::vector<std::string> notes;    // numbers the archive holds that compare could not place
  BlockCounts total() const;
};

Comparison compare(const Listing& archive, const Listing& rerun, const CompareOptions& options);

// |a-b| <= rtol max(|a|,|b|) (and the same text, or both NaN, for the special prints).
Verdict classify(const Number& archive, const Number& rerun, double rtol, double* relative);

}  // namespace dynalist::archive
