// `dynalist tape dump`: a simulated tape in the listing's style, or as JSON.
#include <ostream>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/files.hpp"
#include "tape/tape.hpp"

namespace dynalist::cli {

int run_tape_dump(const TapeDumpOptions& options, std::ostream& err) {
  diag::Sink sink;
  const CommandFiles files{"dynalist tape dump", {options.file}, {{"-o", options.output}}, {}};
  if (!check_files(files, sink)) {
    diag::print(err, sink.all());
    return exit_input;
  }
  try {
    const tape::Tape t = tape::read_committed_tape(options.file);
    io::write_file(options.output, options.json ? tape::dump_json(t) : tape::dump_listing(t));
    return exit_ok;
  } catch (const tape::TapeError& e) {
    // The tape is the file at fault: `TAPE: error: record 2: ...`.
    const std::string record =
        e.record() == 0 ? std::string("header record") : "record " + std::to_string(e.record());
    diag::print(
        err,
        {{diag::Severity::error, {e.path().string(), 0, 0, {}}, record + ": " + e.message(), {}}});
  } catch (const io::FileError& e) {
    diag::print(err, {write_error(files.command, e)});
  }
  return exit_input;
}

}  // namespace dynalist::cli
