#include <fstream>
#include <iostream>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/input.hpp"
#include "json/model_json.hpp"

namespace dynalist::cli {

int run_convert(const ConvertOptions& options, std::ostream& err) {
  diag::Sink sink;
  std::string to = options.to;
  if (to.empty()) {
    to = detect_input_kind(options.output, "") == InputKind::json ? "json" : "deck";
  }
  try {
    LoadedJob job = load_job(options.input, options.read, sink);
    sink.throw_if_errors();
    std::string text = to == "json" ? json::run_to_json(job.run) : json::run_to_deck(job.run);
    std::ofstream out(options.output, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      sink.error({options.output, 0, 0, {}}, "cannot write the file");
      diag::print(err, sink.all());
      return exit_input;
    }
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return exit_input;
  }
  diag::print(err, sink.all());
  return exit_ok;
}

}  // namespace dynalist::cli
