// `dynalist compare` and `dynalist fix`: the command glue around src/archive/ (the listing
// reader and the comparison, the deck repairs), registered in app.cpp.
#pragma once

#include <iosfwd>
#include <string>

#include "card/reader.hpp"

namespace dynalist::cli {

struct CompareCommand {
  std::string archive;   // the archived listing (the program's own, or a printout's scan)
  std::string rerun;     // a listing, or a deck or JSON model that compare runs
  std::string json_out;  // empty: no JSON
  double rtol = 1e-6;
  card::ReadOptions read;  // for a deck rerun
};
// 0 nothing differs beyond rtol, 4 something does, 2 no block recognised or a file unreadable.
int run_compare(const CompareCommand& options, std::ostream& out, std::ostream& err);

struct FixCommand {
  std::string input, output;
  card::ReadOptions read;
};
// 0 the repaired deck reads without error (and is written); 2 errors remain (not written).
int run_fix(const FixCommand& options, std::ostream& err);

}  // namespace dynalist::cli
