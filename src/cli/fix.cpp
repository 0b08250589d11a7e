// `dynalist fix DECK -o FIXED`: every unambiguous repair the deck's errors carry, applied
// (archive/deck_fix.hpp), one stderr line each; FIXED is written only if it then reads
// without error, so that nothing half-repaired passes for a good deck.
#include <ostream>

#include "archive/deck_fix.hpp"
#include "cli/app.hpp"
#include "cli/archive_commands.hpp"
#include "cli/files.hpp"
#include "cli/input.hpp"
#include "io/checked_file.hpp"

namespace dynalist::cli {

int run_fix(const FixCommand& options, std::ostream& err) {
  const CommandFiles files{"dynalist fix", {options.input}, {{"-o", options.output}}, {}};
  std::string bytes;
  diag::Sink sink;
  try {
    if (!check_files(files, sink)) sink.throw_if_errors();
    if (!read_file_bytes(options.input, sink, bytes)) sink.throw_if_errors();
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return exit_input;
  }
  if (detect_input_kind(options.input, bytes) == InputKind::json) {
    diag::print(err, {{diag::Severity::error,
                       {options.input, 0, 0, {}},
                       "a JSON model has no cards to repair (fix reads decks)",
                       {}}});
    return exit_input;
  }
  const archive::FixResult r = archive::fix_deck(options.input, std::move(bytes), options.read);
  for (const diag::FixIt& f : r.applied)
    err << f.where.file << ":" << f.where.card << ":" << f.where.column << ": fix: '" << f.old_text
        << "' -> '" << f.new_text << "'\n";
  diag::print(err, r.diagnostics);
  if (!r.clean) {
    std::size_t errors = 0;
    for (const auto& d : r.diagnostics) errors += d.severity == diag::Severity::error;
    err << "dynalist fix: error: " << errors << " error(s) remain after " << r.applied.size()
        << " repair(s); " << options.output << " is not written\n";
    return exit_input;
  }
  try {
    io::write_file(options.output, r.bytes);
  } catch (const io::FileError& e) {
    diag::print(err, {write_error(files.command, e)});
    return exit_input;
  }
  err << "dynalist fix: " << r.applied.size() << " repair(s); " << options.output
      << " reads without error\n";
  return exit_ok;
}

}  // namespace dynalist::cli
