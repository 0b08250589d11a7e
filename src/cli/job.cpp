// run_job: the files checked, the job read once (with whatever it holds after errors), its
// steps run (cli/step_runner.hpp), the listing's end rendered, the diagnostics printed.
#include "cli/job.hpp"

#include <ctime>
#include <filesystem>
#include <optional>
#include <ostream>

#include "cli/app.hpp"
#include "cli/files.hpp"
#include "cli/input.hpp"
#include "cli/step_runner.hpp"
#include "cli/time_limit.hpp"
#include "deck/limits.hpp"
#include "io/checked_stream.hpp"
#include "json/results_json.hpp"
#include "listing/blocks.hpp"
#include "numeric/gemm.hpp"

namespace dynalist::cli {

namespace fs = std::filesystem;

std::string default_tape_dir(const std::string& input) {
  fs::path p(input);
  return (p.parent_path() / (p.stem().string() + ".tapes")).string();
}

namespace {

std::string today() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%y/%m/%d", std::localtime(&t));
  return buf;
}

// The CM rule of deck/limits.hpp for a JSON model (a deck is checked as it is read, before
// its matrices are allocated; a JSON model's matrices are in the file already).
void check_json_field_length(const deck::Run& run, diag::Sink& sink) {
  const auto& jc = run.job.job;
  if (!jc || !jc->cm_words) return;
  for (const auto& step : run.steps) {
    long long words = 0;
    std::string what, var;
    if (const auto* s1 = std::get_if<deck::Segment1>(&step.body)) {
      const auto& c = s1->component;
      words =
          deck::limits::component_words(c.nj, static_cast<long long>(c.ncon) + c.nrigs + c.nfree);
      what = "NJ=" + std::to_string(c.nj) + ": AMASS, DAMP, STIFF and PHI";
      var = "NJ";
    } else if (const auto* s3 = std::get_if<deck::Segment3>(&step.body)) {
      words = static_cast<long long>(s3->g.rows) * s3->g.cols;
      what = "G (" + std::to_string(s3->g.rows) + " x " + std::to_string(s3->g.cols) + ")";
      var = "G";
    }
    if (words > *jc->cm_words) {
      const diag::SourceRef at = step.origins.has(var) ? step.origins.of(var) : step.where;
      sink.error(at, what + " take " + std::to_string(words) +
                         " 60-bit words, more than the job card's field length CM (" +
                         std::to_string(*jc->cm_words) + " words)");
    }
  }
}

// The listing's end: the error block of a job that did not complete, and the dayfile.
void print_end(listing::Printer& printer, const RunOptions& options, const LoadedJob& job,
               const StepsOutcome& outcome, const diag::Sink& sink) {
  const double cpu = options.reproducible ? 0.0 : time_limit::cpu_seconds();
  if (outcome.status == exit_time_limit) {
    print_job_end(printer, job, &outcome.stopped_at, kTimeLimitReason, cpu, "TIME LIMIT");
  } else if (outcome.status == exit_input) {
    // The block names the first error (the file as a whole if none names a place).
    diag::SourceRef where{options.input, 0, 0, {}};
    std::string why = "INPUT ERROR";
    for (const auto& d : sink.all()) {
      if (d.severity != diag::Severity::error) continue;
      where = d.where;
      why = d.message;
      break;
    }
    print_job_end(printer, job, &where, why, cpu, "JOB STOPPED: INPUT ERROR");
  } else {
    print_job_end(printer, job, nullptr, {}, cpu, "JOB COMPLETED");
  }
}

// Everything after the files were checked: read, run, render; the listing and the results
// written. io::FileError from either is the caller's.
int read_run_render(const RunOptions& options, const std::string& listing_path, LoadedJob& job,
                    diag::Sink& sink, std::ostream& err) {
  io::CheckedStream listing(listing_path);
  job = load_job(options.input, options.read, sink);
  if (job.kind == InputKind::json && !sink.has_errors()) check_json_field_length(job.run, sink);

  // The listing is written as the job goes (a 50-car train prints 1.26 million lines). A
  // deck that did not read still gets its title, card echo and dayfile, so that the card the
  // error block names can be seen there.
  listing::Printer printer(listing);
  listing::print_banner(printer, job.run.title, "DYNALIST " DYNALIST_VERSION_STRING,
                        options.reproducible ? std::string("74/08/01") : today());
  if (!job.card_images.empty()) listing::print_deck_echo(printer, job.card_images);
  StepsOutcome outcome;
  if (sink.has_errors())
    outcome.status = exit_input;
  else
    outcome = run_steps(options, job, printer, listing, sink, err);
  print_end(printer, options, job, outcome, sink);
  listing.finish();

  if (outcome.status == exit_ok && !options.results_json.empty())
    io::write_file(options.results_json, json::results_to_json(outcome.results));
  return outcome.status;
}

}  // namespace

int run_job(const RunOptions& options, std::ostream& err) {
  // One BLAS thread unless the user asked OpenBLAS for more: on the trains a second thread
  // gained no time (N = 20, 50 keep 6 and 50 keep 12: the same wall time to the run-to-run
  // spread) but cost its 1.2 MB work buffer at segment 3's peak, and near-double roots'
  // eigenvectors (identical cars) came out in other digits on a machine with another number of
  // cores (docs/performance.md, section 5).
  numeric::use_single_threaded_blas_unless_chosen();
  diag::Sink sink;
  sink.set_quiet(!options.verbose);
  const std::string listing_path =
      options.listing_out.empty() ? std::string(io::kStandardOutput) : options.listing_out;
  // A listing or results file that could not be written at the end would fail a job whose
  // tapes were already committed: find out first.
  const CommandFiles files{"dynalist run",
                           {options.input},
                           {{"the listing (-o)", listing_path}, {"--json", options.results_json}},
                           "the job was not run"};
  if (!check_files(files, sink)) {
    diag::print(err, sink.all());
    return exit_input;
  }
  LoadedJob job;
  int status = exit_ok;
  std::optional<diag::Diagnostic> write_failure;  // printed even when the sink is full
  try {
    status = read_run_render(options, listing_path, job, sink, err);
  } catch (const io::FileError& e) {
    write_failure = write_error(files.command, e);
    status = exit_input;
  }
  diag::print(err, with_card_images(sink, options.input, job));
  if (write_failure) diag::print(err, {*write_failure});
  return status;
}

}  // namespace dynalist::cli
