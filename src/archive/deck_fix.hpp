// `dynalist fix`'s engine: a deck read again and again, each time with every unambiguous
// repair its errors carry as a fix-it applied to the file's own lines (so the deck keeps
// its card order, its columns, its case, its line ends and its character set), until no
// new repair appears. Nothing else is changed, and no repair moves text past column 80.
#pragma once

#include <string>
#include <vector>

#include "card/reader.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::archive {

struct FixResult {
  std::string bytes;                          // the deck with every repair applied
  std::vector<diag::FixIt> applied;           // in the order applied
  std::vector<diag::Diagnostic> diagnostics;  // of reading the repaired deck
  bool clean = false;                         // it reads without error
};

FixResult fix_deck(const std::string& path, std::string bytes, const card::ReadOptions& options);

}  // namespace dynalist::archive
