// `dynalist compare ARCHIVE RERUN [--rtol R] [--json OUT]`: the archive and the rerun read
// into blocks (archive/listing_reader.hpp) and compared (archive/compare.hpp). A RERUN that
// is a deck or a JSON model is run first by the job runner (run_job), into a temporary
// tape directory that is removed afterwards, so that no tape of the user's is touched.
#include "archive/compare.hpp"

#include <unistd.h>

#include <filesystem>
#include <ostream>
#include <sstream>

#include "archive/listing_reader.hpp"
#include "archive/report.hpp"
#include "cli/app.hpp"
#include "cli/archive_commands.hpp"
#include "cli/files.hpp"
#include "cli/input.hpp"
#include "cli/job.hpp"
#include "io/checked_file.hpp"

namespace dynalist::cli {

namespace {

namespace fs = std::filesystem;

// A directory of our own under the system's temporary directory, removed at the end.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "dynalist-compare-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot create a temporary directory in " +
                               fs::temp_directory_path().string());
    path_ = pattern;
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct Rerun {
  archive::Listing listing;
  std::string how;
  int status = exit_ok;
};

// The rerun's listing: the file itself when it is one, else the listing of running it.
Rerun rerun_listing(const CompareCommand& o, const std::string& bytes, std::ostream& err) {
  Rerun r;
  const InputKind kind = detect_input_kind(o.rerun, bytes);
  if (kind == InputKind::deck) {
    r.listing = archive::read_listing(bytes);
    // A listing (with blocks, or the program's banner: a job that stopped) is not run.
    if (!r.listing.empty() || bytes.starts_with("1*****")) {
      r.how = "a listing";
      return r;
    }
  }
  TemporaryDirectory dir;
  RunOptions run;
  run.input = o.rerun;
  run.listing_out = (dir.path() / "rerun.lst").string();
  run.tape_dir = (dir.path() / "tapes").string();
  run.read = o.read;
  run.reproducible = true;
  std::ostringstream diagnostics;
  r.status = run_job(run, diagnostics);
  if (r.status != exit_ok) {
    err << diagnostics.str() << "dynalist compare: error: the rerun of " << o.rerun
        << " stopped (exit status " << r.status << "); nothing compared\n";
    return r;
  }
  diag::Sink sink;
  std::string listing;
  if (!read_file_bytes(run.listing_out, sink, listing)) {
    diag::print(err, sink.all());
    r.status = exit_input;
    return r;
  }
  r.listing = archive::read_listing(listing);
  r.how = std::string(kind == InputKind::json ? "a JSON model" : "a deck") +
          ", run in a temporary tape directory";
  return r;
}

}  // namespace

int run_compare(const CompareCommand& o, std::ostream& out, std::ostream& err) {
  const CommandFiles files{"dynalist compare", {o.archive, o.rerun}, {{"--json", o.json_out}}, {}};
  diag::Sink sink;
  const auto fail = [&](const std::string& file, const std::string& message) {
    diag::print(err, {{diag::Severity::error, {file, 0, 0, {}}, message, {}}});
    return exit_input;
  };
  std::string archive_bytes, rerun_bytes;
  try {
    if (!check_files(files, sink)) sink.throw_if_errors();
    if (!read_file_bytes(o.archive, sink, archive_bytes) ||
        !read_file_bytes(o.rerun, sink, rerun_bytes))
      sink.throw_if_errors();
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return exit_input;
  }
  const archive::Listing archived = archive::read_listing(archive_bytes);
  if (archived.empty()) {
    return fail(o.archive,
                "no block that compare recognizes (component blocks, G and IARANG, EIGENVALUES, "
                "TRANSFORMED EIGENVECTOR FOR ROOT; docs/archive.md)");
  }
  const Rerun rerun = rerun_listing(o, rerun_bytes, err);
  if (rerun.status != exit_ok) return rerun.status == exit_internal ? exit_internal : exit_input;
  if (rerun.listing.empty())
    return fail(o.rerun, "the rerun's listing holds no block to compare with");
  const archive::Comparison c = archive::compare(archived, rerun.listing, {o.rtol});
  const archive::ReportSources sources{o.archive, o.rerun, rerun.how};
  // With `--json -` the JSON is standard output's, and the report goes to standard error.
  (o.json_out == "-" ? err : out) << archive::text_report(c, archived, sources);
  if (!o.json_out.empty()) {
    try {
      io::write_file(o.json_out, archive::json_report(c, archived, sources));
    } catch (const io::FileError& e) {
      diag::print(err, {write_error(files.command, e)});
      return exit_input;
    }
  }
  return c.total().different > 0 ? exit_differs : exit_ok;
}

}  // namespace dynalist::cli
