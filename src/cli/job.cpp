#include "cli/job.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>

#include "cli/app.hpp"
#include "cli/input.hpp"
#include "cli/time_limit.hpp"
#include "deck/limits.hpp"
#include "json/results_json.hpp"
#include "listing/blocks.hpp"
#include "listing/printer.hpp"
#include "numeric/gemm.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "tape/tape.hpp"

namespace dynalist::cli {

namespace fs = std::filesystem;

std::string default_tape_dir(const std::string& input) {
  fs::path p(input);
  return (p.parent_path() / (p.stem().string() + ".tapes")).string();
}

namespace {

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

std::string today() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%y/%m/%d", std::localtime(&t));
  return buf;
}

// The job's time limit was passed: the CDC stopped the job with TIME LIMIT in the dayfile.
struct TimeLimit {
  diag::SourceRef where;  // the step's $START card, or its JSON value
};

void attach_card_images(std::vector<diag::Diagnostic>& all, const std::string& file,
                        const std::vector<std::string>& images);

listing::InputForm input_form(const LoadedJob& job) {
  return job.kind == InputKind::json ? listing::InputForm::json : listing::InputForm::deck;
}

// The stderr line of a job stopped by its T, at the step's card (or JSON value).
diag::Diagnostic time_limit_error(diag::SourceRef step, long long seconds) {
  step.column = 0;  // the step as a whole
  return {diag::Severity::error,
          std::move(step),
          "TIME LIMIT: the job card's T (" + std::to_string(seconds) +
              " CPU seconds) was exceeded in the step of this card; the job is stopped",
          {}};
}

// The job waits for a tape directory another job holds, saying so on standard error at once,
// or with --no-wait stops at the step that wanted it.
tape::LockOptions tape_lock_options(const RunOptions& options, std::ostream& err) {
  return {!options.no_wait,
          [&err](const std::string& m) { err << "dynalist run: " << m << std::endl; }};
}

// Runs the steps of one job, printing as it goes.
class JobRunner {
 public:
  // `stream` is the listing file a streaming printer writes to (null for a collecting one).
  JobRunner(const RunOptions& options, LoadedJob& job, listing::Printer& printer,
            std::ostream* stream, diag::Sink& sink, std::ostream& err)
      : options_(options),
        job_(job),
        p_(printer),
        stream_(stream),
        sink_(sink),
        tapes_(options.tape_dir.empty() ? default_tape_dir(options.input) : options.tape_dir,
               tape_lock_options(options, err)) {
    const auto& jc = job_.run.job.job;
    if (jc && jc->time_limit_seconds) time_limit::arm(*jc->time_limit_seconds);
  }

  void run_all() {
    for (auto& step : job_.run.steps) {
      check_time(step);
      current_card_ = step.where.card;
      current_where_ = step.where;
      publish_time_limit_fallback();
      if (std::holds_alternative<deck::Stop>(step.body)) break;
      if (auto* s1 = std::get_if<deck::Segment1>(&step.body)) segment1(step, *s1);
      if (auto* s2 = std::get_if<deck::Segment2>(&step.body)) segment2(step, *s2);
      if (auto* s3 = std::get_if<deck::Segment3>(&step.body)) segment3(step, *s3);
    }
    // Every step is done: the time limit is over, and its handler must not remove the
    // temporaries that the commit is putting in place.
    time_limit::disarm();
    tapes_.commit();
  }

  // The segment 3 results, kept only when --json asks for them (a 50-car train's roots are
  // 20 MB); moved out, the runner's own are gone.
  std::vector<numeric::SynthesisResult> take_results() { return std::move(results_); }
  int current_card() const { return current_card_; }
  // The step running (its $START card), for errors that arise outside the deck (tapes).
  const diag::SourceRef& current_where() const { return current_where_; }

 private:
  // If the job card has a T, what the SIGXCPU handler prints should the limit strike inside
  // this step: the listing so far, the TIME LIMIT block naming the step's card, the dayfile.
  void publish_time_limit_fallback() {
    const auto& jc = job_.run.job.job;
    if (!jc || !jc->time_limit_seconds) return;
    listing::Printer tail;
    listing::print_error_block(tail, input_form(job_), current_where_,
                               "TIME LIMIT: THE JOB CARD'S T WAS EXCEEDED");
    listing::print_dayfile(
        tail, job_.run.job,
        options_.reproducible ? 0.0 : static_cast<double>(*jc->time_limit_seconds),
        jc->cm_words.value_or(0), "TIME LIMIT");
    time_limit::Fallback f;
    f.listing_path = options_.listing_out;
    if (p_.streaming() && stream_) {
      // The listing file already holds everything up to here: the handler keeps that much.
      stream_->flush();
      const auto at = static_cast<long long>(stream_->tellp());
      f.listing = tail.text();
      f.listing_offset = at >= 0 ? at : 0;
    } else {
      f.listing = p_.text() + tail.text();
    }
    // Every diagnostic so far (the deck's, the earlier steps', this step's up to here), then
    // the TIME LIMIT line: what standard error would have carried had the job ended normally.
    std::vector<diag::Diagnostic> so_far = sink_.all();
    so_far.push_back(time_limit_error(current_where_, *jc->time_limit_seconds));
    attach_card_images(so_far, options_.input, job_.card_images);
    for (const auto& d : so_far) f.message += diag::format(d);
    for (const auto& t : tapes_.temporaries()) f.remove_files.push_back(t.string());
    if (tapes_.created_directory()) f.remove_directory = tapes_.directory().string();
    time_limit::publish(std::move(f));
  }

  void check_time(const deck::Step& step) {
    const auto& jc = job_.run.job.job;
    if (jc && jc->time_limit_seconds &&
        cpu_seconds() > static_cast<double>(*jc->time_limit_seconds)) {
      throw TimeLimit{step.where};
    }
  }

  void segment1(const deck::Step& step, const deck::Segment1& s) {
    listing::print_component(p_, s.component);
    numeric::ComponentData data =
        numeric::compute_component_modes(s.component, step.origins, sink_);
    note_infinite_roots(step, s, data);
    if (s.component.ifout != 0) listing::print_component_intermediate(p_, s.component, data);
    tape::Tape file{tape::Kind::component_data, {}};
    bool new_file = s.newtap == 0;
    if (!new_file) {
      if (auto existing = tapes_.component_file()) {
        file = std::move(*existing);
      } else {
        sink_.warning(
            step.origins.of("NEWTAP"),
            "NEWTAP asks to append, but there is no component data file yet; a new one is started");
        new_file = true;
      }
    }
    if (auto earlier = tape::first_record_named(file, data.name)) {
      sink_.warning(step.origins.has("COMNAM") ? step.origins.of("COMNAM") : step.where,
                    "COMNAM=" + listing_name(data.name) +
                        " is already on the component data file as record " +
                        std::to_string(*earlier) + "; this one is appended as record " +
                        std::to_string(file.components.size() + 1) +
                        ", and PRENAM=" + listing_name(data.name) + " finds record " +
                        std::to_string(*earlier) + ", the first (docs/tape.md)");
    }
    file.components.push_back(data);
    tapes_.stage_component_file(std::move(file));
    publish_time_limit_fallback();  // the new temporary tape is the handler's to remove
    listing::print_segment1_summary(p_, data, new_file);
  }

  // A singular free mass: segment 1 solves without the massless velocities (METHOD.md,
  // "Singular mass") and the listing says which directions are massless; the user hears of it
  // here too, and louder when no finite mode is left.
  void note_infinite_roots(const deck::Step& step, const deck::Segment1& s,
                           const numeric::ComponentData& data) {
    if (!data.massless.singular()) return;
    const diag::SourceRef at = step.origins.has("AMASS") ? step.origins.of("AMASS") : step.where;
    const std::string what = "component COMNAM=" + listing_name(s.component.comnam) + " has " +
                             std::to_string(data.massless.directions.cols) +
                             " massless direction(s): its free mass PHI_f'*AMASS*PHI_f has rank " +
                             std::to_string(data.massless.rank) + " of " +
                             std::to_string(data.massless.order) +
                             "; solved without their velocities, " +
                             std::to_string(data.dropped_infinite) + " root(s) at infinity";
    if (data.eigenvalues.empty())
      sink_.warning(at, what + "; no finite mode is left (is AMASS given?)");
    else
      sink_.note(at, what + ", " + std::to_string(data.eigenvalues.size()) + " finite mode(s)");
  }

  static std::string listing_name(double name) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", name);
    return buf;
  }

  void segment2(const deck::Step& step, const deck::Segment2& s) {
    auto file = tapes_.component_file();
    if (!file) {
      sink_.error(step.where,
                  "segment 2 needs a component data file, and the tape directory has none");
      throw diag::InputError("no component data file");
    }
    auto edited = numeric::edit_modes(file->components, s, step.origins, sink_);
    listing::print_segment2_summary(p_, edited);
    tapes_.stage_edited_file(tape::Tape{tape::Kind::edited, std::move(edited)});
    publish_time_limit_fallback();
  }

  // The step's G is released once the coupling is formed from it (printed before; nothing
  // after reads it): a 50-car train's G is 3.5 MB, a third of the pencil with 6 truck modes.
  void segment3(const deck::Step& step, deck::Segment3& s) {
    auto file = tapes_.edited_file();
    if (!file) {
      sink_.error(step.where,
                  "segment 3 needs an edited component data file, and the tape directory has none");
      throw diag::InputError("no edited component data file");
    }
    listing::print_synthesis_input(p_, s);
    numeric::SynthesisOptions options;
    options.keep_system_matrices = s.ifout != 0;  // only IFOUT=1 prints A_s and B_s
    numeric::Coupling coupling = numeric::couple(file->components, s, step.origins, sink_);
    s.g = deck::Matrix();
    auto result = numeric::synthesize(std::move(coupling), step.origins, sink_, options);
    listing::print_segment3_summary(p_, result);
    if (result.massless.singular()) {
      sink_.note(step.where, "the synthesized system has " +
                                 std::to_string(result.massless.directions.cols) +
                                 " massless direction(s) (see the listing): solved without their "
                                 "velocities, " +
                                 std::to_string(result.dropped_infinite) + " root(s) at infinity");
    }
    if (s.ifout != 0) listing::print_synthesis_intermediate(p_, result);
    listing::print_results(p_, result);
    if (!options_.results_json.empty()) results_.push_back(std::move(result));
  }

  const RunOptions& options_;
  LoadedJob& job_;
  listing::Printer& p_;
  std::ostream* stream_;
  diag::Sink& sink_;
  tape::TapeDirectory tapes_;
  std::vector<numeric::SynthesisResult> results_;
  int current_card_ = 0;
  diag::SourceRef current_where_;
};

// Diagnostics raised after the deck was read (segments, tapes) name a card through the
// step's origins but carry no image: give them the card as punched, so that every error
// shows its card and caret.
void attach_card_images(std::vector<diag::Diagnostic>& all, const std::string& file,
                        const std::vector<std::string>& images) {
  for (auto& d : all) {
    if (!d.card_image.empty() || d.where.file != file || d.where.card < 1) continue;
    if (static_cast<std::size_t>(d.where.card) > images.size()) continue;
    std::string image = images[static_cast<std::size_t>(d.where.card - 1)];
    image = std::string(card::trim_right(image.substr(0, std::min<std::size_t>(image.size(), 80))));
    bool printable = true;
    for (char c : image) printable = printable && c >= 0x20 && c <= 0x7E;
    if (printable) d.card_image = std::move(image);
  }
}

std::string first_error_message(const diag::Sink& sink, diag::SourceRef* where) {
  for (const auto& d : sink.all()) {
    if (d.severity == diag::Severity::error) {
      *where = d.where;
      return d.message;
    }
  }
  return {};
}

bool write_text(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    err << path << ": error: cannot write the file\n";
    return false;
  }
  return true;
}

// A model within the fixed limits (deck/limits.hpp) may still not fit this machine's memory
// (NJ=5000 needs 800 MB for its matrices alone): a clear error, status 2, not a crash.
void report_out_of_memory(diag::Sink& sink, diag::SourceRef where, const std::string& when) {
  try {
    sink.error(std::move(where),
               "out of memory " + when +
                   ": the model is too large for this machine (limits: docs/errors.md)");
  } catch (const diag::InputError&) {
    // the error limit was reached just now; the error is still recorded
  }
}

// Why `path` cannot be written, or empty: its directory missing or not writable, or a
// directory in its place. An empty path (standard output) and /dev/null are fine.
std::string unwritable(const std::string& path) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return "it is a directory";
  if (fs::exists(p, ec))
    return ::access(path.c_str(), W_OK) == 0 ? std::string() : "permission denied";
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) return "the directory " + parent.string() + " does not exist";
  if (::access(parent.c_str(), W_OK) != 0)
    return "the directory " + parent.string() + " is not writable";
  return {};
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

}  // namespace

int run_job(const RunOptions& options, std::ostream& err) {
  // One BLAS thread unless the user asked OpenBLAS for more: on the trains a second thread
  // gained no time (N = 20, 50 keep 6 and 50 keep 12: the same wall time to the run-to-run
  // spread) but cost its 1.2 MB work buffer at segment 3's peak, and near-double roots'
  // eigenvectors (identical cars) came out in other digits on a machine with another number of
  // cores (docs/performance.md, section 5).
  numeric::use_single_threaded_blas_unless_chosen();
  diag::Sink sink;
  int status = exit_ok;
  std::optional<LoadedJob> job;
  std::string dayfile_status = "JOB COMPLETED";
  // A listing or results file that could not be written at the end would fail a job whose
  // tapes were already committed: find out first.
  for (const std::string* out : {&options.listing_out, &options.results_json}) {
    if (const std::string why = unwritable(*out); !why.empty()) {
      err << *out << ": error: cannot write the file: " << why << " (the job was not run)\n";
      return exit_input;
    }
  }
  // A listing file is written as the job goes (a 50-car train prints 1.26 million lines: held
  // in memory they would be the job's largest object); standard output gets the collected
  // listing at the end, after the diagnostics, as before.
  std::ofstream listing_file;
  if (!options.listing_out.empty()) {
    listing_file.open(options.listing_out, std::ios::binary | std::ios::trunc);
    if (!listing_file) {
      err << options.listing_out << ": error: cannot write the file (the job was not run)\n";
      return exit_input;
    }
  }
  const auto printer_storage = options.listing_out.empty()
                                   ? std::make_unique<listing::Printer>()
                                   : std::make_unique<listing::Printer>(listing_file);
  listing::Printer& printer = *printer_storage;
  try {
    job = load_job(options.input, options.read, sink);
    if (job->kind == InputKind::json) check_json_field_length(job->run, sink);
    sink.throw_if_errors();
  } catch (const diag::InputError&) {
    status = exit_input;
  } catch (const std::bad_alloc&) {
    job.reset();
    report_out_of_memory(sink, {options.input, 0, 0, {}}, "while reading the input");
    status = exit_input;
  }

  // A deck that did not read still gets its title, card echo and dayfile in the listing, so
  // that the card the error block names can be seen there.
  const LoadedJob shown_storage = job ? LoadedJob{} : salvage_job(options.input, options.read);
  const LoadedJob& shown = job ? *job : shown_storage;
  const std::string title = shown.run.title;
  listing::print_banner(printer, title, "DYNALIST " DYNALIST_VERSION_STRING,
                        options.reproducible ? std::string("74/08/01") : today());
  if (!shown.card_images.empty()) listing::print_deck_echo(printer, shown.card_images);

  std::vector<numeric::SynthesisResult> results;
  if (status == exit_ok) {
    JobRunner runner(options, *job, printer, printer.streaming() ? &listing_file : nullptr, sink,
                     err);
    try {
      runner.run_all();
      results = runner.take_results();
    } catch (const diag::InputError&) {
      status = exit_input;
    } catch (const tape::TapeError& e) {
      // Named twice: the step whose tape it is (the error block's card), and the tape and
      // record in the message.
      try {
        sink.error(runner.current_where(), e.what());
      } catch (const diag::InputError&) {
        // the error limit was reached just now; the error is still recorded
      }
      status = exit_input;
    } catch (const std::bad_alloc&) {
      report_out_of_memory(sink, runner.current_where(), "in the step of this card");
      status = exit_input;
    } catch (const TimeLimit& t) {
      status = exit_time_limit;
      dayfile_status = "TIME LIMIT";
      listing::print_error_block(printer, input_form(*job), t.where,
                                 "TIME LIMIT: THE JOB CARD'S T WAS EXCEEDED");
      const auto& jc = job->run.job.job;
      const diag::Diagnostic d =
          time_limit_error(t.where, jc ? jc->time_limit_seconds.value_or(0) : 0);
      try {
        sink.error(d.where, d.message);
      } catch (const diag::InputError&) {
        // cannot happen (a job with errors does not run), and the block is printed regardless
      }
    }
  }
  if (status == exit_input) {
    diag::SourceRef where{options.input, 0, 0, {}};
    std::string why = first_error_message(sink, &where);
    listing::print_error_block(printer, input_form(shown), where,
                               why.empty() ? "INPUT ERROR" : why);
    dayfile_status = "JOB STOPPED: INPUT ERROR";
  }

  time_limit::disarm();  // from here on the job ends on its own
  deck::JobDeck jobdeck = shown.run.job;
  long long cm = (jobdeck.job && jobdeck.job->cm_words) ? *jobdeck.job->cm_words : 0;
  listing::print_dayfile(printer, jobdeck, options.reproducible ? 0.0 : cpu_seconds(), cm,
                         dayfile_status);

  std::vector<diag::Diagnostic> all = sink.all();
  attach_card_images(all, options.input, shown.card_images);
  diag::print(err, all);
  if (options.listing_out.empty()) {
    std::cout << printer.view();
    std::cout.flush();
  } else {
    listing_file.close();
    if (!listing_file) {
      err << options.listing_out << ": error: cannot write the file\n";
      return exit_input;
    }
  }
  if (status == exit_ok && !options.results_json.empty()) {
    if (!write_text(options.results_json, json::results_to_json(results), err)) return exit_input;
  }
  return status;
}

}  // namespace dynalist::cli
