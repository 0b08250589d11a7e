// The smaller commands: convert, tape dump, and the hunting commands (deck, hunt).
#pragma once

#include <iosfwd>
#include <string>

#include "card/reader.hpp"

namespace CLI {
class App;
}

namespace dynalist::cli {

struct ConvertOptions {
  std::string input, output, to;  // to: "json", "deck" or empty (from output's extension)
  card::ReadOptions read;
  bool verbose = false;
};
int run_convert(const ConvertOptions& options, std::ostream& err);

struct TapeDumpOptions {
  std::string file;
  std::string output = "-";  // standard output unless -o
  bool json = false;
};
int run_tape_dump(const TapeDumpOptions& options, std::ostream& err);

// `dynalist deck VEHICLE.json --speed V -o DECK` and `dynalist hunt VEHICLE.json ...`.
void add_hunting_commands(CLI::App& app, int& status);

}  // namespace dynalist::cli
