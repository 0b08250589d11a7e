// What `dynalist compare` prints (a text report: the counts of each block, then every
// repair, difference and number within tolerance with its line, then what the archive
// lacks) and writes with --json.
#pragma once

#include <string>

#include "archive/compare.hpp"

namespace dynalist::archive {

struct ReportSources {
  std::string archive;    // the archive's file name
  std::string rerun;      // the rerun's file name
  std::string rerun_how;  // "a listing", "a deck, run in a temporary tape directory", ...
};

std::string text_report(const Comparison& c, const Listing& archive, const ReportSources& s);
std::string json_report(const Comparison& c, const Listing& archive, const ReportSources& s);

}  // namespace dynalist::archive
