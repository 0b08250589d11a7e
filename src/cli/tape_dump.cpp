#include <iostream>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "tape/tape.hpp"

namespace dynalist::cli {

int run_tape_dump(const TapeDumpOptions& options, std::ostream& out, std::ostream& err) {
  try {
    tape::Tape t = tape::read_committed_tape(options.file);
    out << (options.json ? tape::dump_json(t) : tape::dump_listing(t));
    return exit_ok;
  } catch (const tape::TapeError& e) {
    err << e.what() << '\n';
    return exit_input;
  }
}

}  // namespace dynalist::cli
