// run_steps: the segments of each step (JobRunner), the time limit around each step
// (TimeLimit), and the one place where a step's failure becomes the job's exit status.
#include "cli/step_runner.hpp"

#include <cstdio>
#include <new>
#include <optional>

#include "cli/time_limit.hpp"
#include "listing/blocks.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "tape/tape.hpp"

namespace dynalist::cli {

void print_job_end(listing::Printer& printer, const LoadedJob& job, const diag::SourceRef* stop,
                   const std::string& why, double cpu_seconds, const std::string& status) {
  if (stop) {
    const auto form =
        job.kind == InputKind::json ? listing::InputForm::json : listing::InputForm::deck;
    listing::print_error_block(printer, form, *stop, why);
  }
  const deck::JobDeck& cards = job.run.job;
  const long long cm = (cards.job && cards.job->cm_words) ? *cards.job->cm_words : 0;
  listing::print_dayfile(printer, cards, cpu_seconds, cm, status);
}

namespace {

// The stderr line of a job stopped by its T, at the step's card (or JSON value).
diag::Diagnostic time_limit_error(diag::SourceRef step, long long seconds) {
  step.column = 0;  // the step as a whole
  return {diag::Severity::error,
          std::move(step),
          "TIME LIMIT: the job card's T (" + std::to_string(seconds) +
              " CPU seconds) was exceeded in the step of this card; the job is stopped",
          {}};
}

// The job card's T around the steps: armed for the job's lifetime, checked before each step,
// and the handler's fallback published for each step (the listing committed up to the step's
// start, the TIME LIMIT block and dayfile, what standard error would have carried, the
// temporary tapes to remove). A tape a step stages is in the next step's fallback.
class TimeLimit {
 public:
  // listing_fd: the listing's file (io::CheckedStream::file()), where the handler writes.
  TimeLimit(const RunOptions& options, const LoadedJob& job, int listing_fd, const diag::Sink& sink,
            const tape::TapeDirectory& tapes)
      : options_(options), job_(job), listing_fd_(listing_fd), sink_(sink), tapes_(tapes) {
    const auto& card = job.run.job.job;
    if (card && card->time_limit_seconds) seconds_ = *card->time_limit_seconds;
    if (seconds_) time_limit::arm(*seconds_);
  }
  ~TimeLimit() {
    if (seconds_) time_limit::disarm();
  }
  TimeLimit(const TimeLimit&) = delete;
  TimeLimit& operator=(const TimeLimit&) = delete;

  // Before a step, the listing committed up to its start (io::CheckedStream::commit()'s
  // offset): false when T is used up already (the job stops at this step).
  bool enter(const deck::Step& step, long long listing_size) {
    if (!seconds_) return true;
    if (time_limit::cpu_seconds() > static_cast<double>(*seconds_)) return false;
    publish(step.where, listing_size);
    return true;
  }

  long long seconds() const { return seconds_.value_or(0); }

 private:
  void publish(const diag::SourceRef& step, long long listing_size) {
    time_limit::Fallback f;
    f.listing_keep = listing_size;
    f.listing_fd = listing_fd_;
    listing::Printer tail;
    print_job_end(tail, job_, &step, kTimeLimitReason,
                  options_.reproducible ? 0.0 : static_cast<double>(*seconds_), "TIME LIMIT");
    f.listing_tail = tail.text();
    // Every diagnostic so far, then the TIME LIMIT line: what standard error would have
    // carried had the job ended normally.
    std::vector<diag::Diagnostic> so_far = with_card_images(sink_, options_.input, job_);
    so_far.push_back(time_limit_error(step, *seconds_));
    for (const auto& d : so_far) f.message += diag::format(d);
    for (const auto& t : tapes_.temporaries()) f.remove_files.push_back(t.string());
    if (tapes_.created_directory()) f.remove_directory = tapes_.directory().string();
    time_limit::publish(std::move(f));
  }

  const RunOptions& options_;
  const LoadedJob& job_;
  int listing_fd_;
  const diag::Sink& sink_;
  const tape::TapeDirectory& tapes_;
  std::optional<long long> seconds_;
};

// The segments of one step each: print, compute, stage the tape.
class JobRunner {
 public:
  JobRunner(const RunOptions& options, listing::Printer& printer, diag::Sink& sink,
            tape::TapeDirectory& tapes)
      : options_(options), p_(printer), sink_(sink), tapes_(tapes) {}

  void run(deck::Step& step) {
    current_where_ = step.where;
    if (auto* s1 = std::get_if<deck::Segment1>(&step.body)) segment1(step, *s1);
    if (auto* s2 = std::get_if<deck::Segment2>(&step.body)) segment2(step, *s2);
    if (auto* s3 = std::get_if<deck::Segment3>(&step.body)) segment3(step, *s3);
  }

  // The segment 3 results, kept only when --json asks for them (a 50-car train's roots are
  // 20 MB); moved out, the runner's own are gone.
  std::vector<numeric::SynthesisResult> take_results() { return std::move(results_); }
  // The step running (its $START card), for errors that arise outside the deck (tapes).
  const diag::SourceRef& current_where() const { return current_where_; }

 private:
  void segment1(const deck::Step& step, const deck::Segment1& s) {
    listing::print_component(p_, s.component);
    numeric::ComponentData data = checked(numeric::compute_component_modes(s.component), step);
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

  // A segment's result, or its faults reported at the step's cards (and InputError thrown).
  template <class T>
  T checked(numeric::Outcome<T> outcome, const deck::Step& step) {
    deck::report_faults(outcome.faults(), step.origins, sink_);
    return std::move(outcome).value();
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
    auto edited = checked(numeric::edit_modes(file->components, s), step);
    listing::print_segment2_summary(p_, edited);
    tapes_.stage_edited_file(tape::Tape{tape::Kind::edited, std::move(edited)});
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
    numeric::Coupling coupling = checked(numeric::couple(file->components, s), step);
    s.g = deck::Matrix();
    auto result = checked(numeric::synthesize(std::move(coupling), options), step);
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
  listing::Printer& p_;
  diag::Sink& sink_;
  tape::TapeDirectory& tapes_;
  std::vector<numeric::SynthesisResult> results_;
  diag::SourceRef current_where_;
};

}  // namespace

StepsOutcome run_steps(const RunOptions& options, LoadedJob& job, listing::Printer& printer,
                       io::CheckedStream& listing, diag::Sink& sink, std::ostream& err) {
  StepsOutcome outcome;
  // The job waits for a tape directory another job holds, saying so on standard error at
  // once, or with --no-wait stops at the step that wanted it (a TapeError).
  const tape::LockOptions lock{!options.no_wait, [&err](const std::string& m) {
                                 err << "dynalist run: " << m << std::endl;
                               }};
  tape::TapeDirectory tapes(
      options.tape_dir.empty() ? default_tape_dir(options.input) : options.tape_dir, lock);
  JobRunner runner(options, printer, sink, tapes);
  try {
    {
      TimeLimit limit(options, job, listing.file().fd(), sink, tapes);
      for (deck::Step& step : job.run.steps) {
        // What the earlier steps printed reaches the listing's file (a pipe gets each step
        // whole, see io::CheckedStream).
        const long long listing_size = listing.commit();
        if (!limit.enter(step, listing_size)) {
          outcome.status = diag::exit_time_limit;
          outcome.stopped_at = step.where;
          const diag::Diagnostic d = time_limit_error(step.where, limit.seconds());
          sink.error(d.where, d.message);
          return outcome;
        }
        if (std::holds_alternative<deck::Stop>(step.body)) break;
        runner.run(step);
      }
    }  // the steps are done: the limit is disarmed before the tapes are committed
    tapes.commit();
    outcome.results = runner.take_results();
  } catch (const diag::InputError&) {
    outcome.status = diag::exit_input;  // the step's errors are in the sink
  } catch (const tape::TapeError& e) {
    // Named twice: the step whose tape it is (the error block's card), and the tape and
    // record in the message.
    sink.error(runner.current_where(), e.what());
    outcome.status = diag::exit_input;
  } catch (const std::bad_alloc&) {
    sink.error(runner.current_where(), out_of_memory("in the step of this card"));
    outcome.status = diag::exit_input;
  }
  return outcome;
}

}  // namespace dynalist::cli
