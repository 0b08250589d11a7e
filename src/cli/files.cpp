// check_files: see files.hpp; io/file_checks.hpp says why a file cannot be read or written.
#include "cli/files.hpp"

#include "io/file_checks.hpp"

namespace dynalist::cli {

bool check_files(const CommandFiles& files, diag::Sink& sink) {
  const std::size_t errors = sink.error_count();
  const std::string not_done = files.not_done.empty() ? "" : " (" + files.not_done + ")";
  for (const std::string& in : files.inputs) {
    if (const std::string why = io::why_unreadable(in); !why.empty())
      sink.error({in, 0, 0, {}}, "cannot read the file: " + why);
  }
  const OutputFile* on_standard_output = nullptr;
  for (const OutputFile& out : files.outputs) {
    if (out.path.empty()) continue;
    if (io::is_standard_output(out.path)) {
      if (!out.not_on_standard_output.empty()) {
        sink.error({files.command, 0, 0, {}},
                   out.option + " cannot go to standard output: " + out.not_on_standard_output);
      } else if (on_standard_output) {
        sink.error({files.command, 0, 0, {}}, on_standard_output->option + " and " + out.option +
                                                  " both go to standard output; give one of "
                                                  "them a file");
      }
      on_standard_output = &out;
      continue;
    }
    std::string why = io::why_unwritable(out.path);
    for (const std::string& in : files.inputs)
      if (why.empty() && io::same_file(in, out.path)) why = "it is the input file";
    if (!why.empty()) sink.error({out.path, 0, 0, {}}, "cannot write the file: " + why + not_done);
  }
  return sink.error_count() == errors;
}

diag::Diagnostic write_error(const std::string& command, const io::FileError& e) {
  if (io::is_standard_output(e.path()))
    return {diag::Severity::error,
            {command, 0, 0, {}},
            "cannot write to standard output: " + e.message(),
            {}};
  return {diag::Severity::error,
          {e.path().string(), 0, 0, {}},
          "cannot write the file: " + e.message(),
          {}};
}

}  // namespace dynalist::cli
