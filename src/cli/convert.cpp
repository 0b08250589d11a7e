// `dynalist convert`: a card deck to a JSON model or back, the direction from --to, else from
// the output's extension; to standard output (-o -) a deck becomes JSON and JSON a deck.
#include <optional>
#include <ostream>
#include <stdexcept>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/files.hpp"
#include "cli/input.hpp"
#include "json/model_json.hpp"

namespace dynalist::cli {

namespace {

InputKind target_kind(const ConvertOptions& options, InputKind input) {
  if (!options.to.empty()) return options.to == "json" ? InputKind::json : InputKind::deck;
  if (io::is_standard_output(options.output))
    return input == InputKind::json ? InputKind::deck : InputKind::json;
  return detect_input_kind(options.output, "");
}

}  // namespace

int run_convert(const ConvertOptions& options, std::ostream& err) {
  diag::Sink sink;
  sink.set_quiet(!options.verbose);
  const CommandFiles files{"dynalist convert", {options.input}, {{"-o", options.output}}, {}};
  if (!check_files(files, sink)) {
    diag::print(err, sink.all());
    return exit_input;
  }
  const LoadedJob job = load_job(options.input, options.read, sink);
  std::optional<diag::Diagnostic> failure;  // printed even when the sink is full
  if (!sink.has_errors()) {
    try {
      const bool to_json = target_kind(options, job.kind) == InputKind::json;
      io::write_file(options.output,
                     to_json ? json::run_to_json(job.run) : json::run_to_deck(job.run));
    } catch (const std::invalid_argument& e) {  // a model no deck can express
      failure = diag::Diagnostic{diag::Severity::error,
                                 {options.input, 0, 0, {}},
                                 std::string("cannot be written as a deck: ") + e.what(),
                                 {}};
    } catch (const io::FileError& e) {
      failure = write_error(files.command, e);
    }
  }
  diag::print(err, with_card_images(sink, options.input, job));
  if (failure) diag::print(err, {*failure});
  return sink.has_errors() || failure ? exit_input : exit_ok;
}

}  // namespace dynalist::cli
