// The fault table (tests/faults/expectations.tsv): for each fault deck of tests/faults/decks,
// what `dynalist run` must answer. One expectation per line, tab separated:
//
//   deck    kind     where    text
//
//   status   where = the exit status
//   error    a diagnostic `DECK:CARD:COLUMN: error: ...` whose message contains text;
//   warning  where = CARD:COLUMN, CARD (any column) or - (no card: the file as a whole);
//   note     for a JSON model (decks/*.json) where = the JSON pointer (`MODEL:/steps/0/nj:`)
//   errors   where = how many error lines standard error holds, exactly
//   stop     where = the card the listing's error block names (JOB STOPPED AT CARD n), or -;
//            for a JSON model the pointer (JOB STOPPED AT JSON VALUE /...) or - (the whole file)
//   listing  text must appear in the listing
//
// Blank lines and lines starting with # are comments.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace dynalist::testing {

struct Expectation {
  std::string kind;
  std::string where;
  std::string text;
  int line = 0;  // in the table, for messages
};

using FaultTable = std::map<std::string, std::vector<Expectation>>;

inline FaultTable read_fault_table(const std::filesystem::path& path) {
  FaultTable table;
  std::ifstream in(path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, '\t');)
      if (!f.empty()) fields.push_back(f);  // several tabs align the columns
    if (fields.size() < 3) continue;
    table[fields[0]].push_back({fields[1], fields[2], fields.size() > 3 ? fields[3] : "", number});
  }
  return table;
}

// One diagnostic line of standard error, with the card image and caret lines under it.
struct DiagnosticLine {
  std::string severity;
  std::optional<int> card, column;
  std::string json_path;  // a JSON model's diagnostics name a JSON pointer instead
  std::string message;
  std::vector<std::string> below;  // the "  ..." lines that follow it
};

// Parses `FILE[:CARD[:COLUMN]]: severity: message` lines about `file`.
inline std::vector<DiagnosticLine> parse_diagnostics(const std::string& err,
                                                     const std::string& file) {
  std::vector<DiagnosticLine> out;
  std::stringstream ss(err);
  const std::regex head("^(?::([0-9]+))?(?::([0-9]+))?: (error|warning|note): (.*)$");
  const std::regex json_head("^:(/[^ ]*): (error|warning|note): (.*)$");
  for (std::string line; std::getline(ss, line);) {
    if (line.rfind("  ", 0) == 0 && !out.empty()) {
      out.back().below.push_back(line);
      continue;
    }
    if (line.rfind(file, 0) != 0) continue;
    std::smatch m;
    const std::string rest = line.substr(file.size());
    DiagnosticLine d;
    if (std::regex_match(rest, m, json_head)) {
      d.json_path = m[1];
      d.severity = m[2];
      d.message = m[3];
      out.push_back(std::move(d));
      continue;
    }
    if (!std::regex_match(rest, m, head)) continue;
    if (m[1].matched) d.card = std::stoi(m[1]);
    if (m[2].matched) d.column = std::stoi(m[2]);
    d.severity = m[3];
    d.message = m[4];
    out.push_back(std::move(d));
  }
  return out;
}

// Does diagnostic d sit where `where` (CARD:COLUMN, CARD or -) says?
inline bool at_place(const DiagnosticLine& d, const std::string& where) {
  if (where == "-") return !d.card.has_value() && d.json_path.empty();
  if (where.front() == '/') return d.json_path == where;
  const auto colon = where.find(':');
  const int card = std::stoi(where.substr(0, colon));
  if (!d.card || *d.card != card) return false;
  if (colon == std::string::npos) return true;
  return d.column && *d.column == std::stoi(where.substr(colon + 1));
}

}  // namespace dynalist::testing
