#include "cli/job.hpp"

#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/app.hpp"
#include "cli/input.hpp"
#include "json/results_json.hpp"
#include "listing/blocks.hpp"
#include "listing/printer.hpp"
#include "numeric/segments.hpp"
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
  int card;
};

// Runs the steps of one job, printing as it goes.
class JobRunner {
 public:
  JobRunner(const RunOptions& options, const LoadedJob& job, listing::Printer& printer,
            diag::Sink& sink)
      : options_(options),
        job_(job),
        p_(printer),
        sink_(sink),
        tapes_(options.tape_dir.empty() ? default_tape_dir(options.input) : options.tape_dir) {}

  void run_all() {
    for (const auto& step : job_.run.steps) {
      check_time(step);
      current_card_ = step.where.card;
      if (std::holds_alternative<deck::Stop>(step.body)) break;
      if (auto* s1 = std::get_if<deck::Segment1>(&step.body)) segment1(step, *s1);
      if (auto* s2 = std::get_if<deck::Segment2>(&step.body)) segment2(step, *s2);
      if (auto* s3 = std::get_if<deck::Segment3>(&step.body)) segment3(step, *s3);
    }
    tapes_.commit();
  }

  const std::vector<numeric::SynthesisResult>& results() const { return results_; }
  int current_card() const { return current_card_; }

 private:
  void check_time(const deck::Step& step) {
    const auto& jc = job_.run.job.job;
    if (jc && jc->time_limit_seconds && cpu_seconds() > static_cast<double>(*jc->time_limit_seconds)) {
      throw TimeLimit{step.where.card};
    }
  }

  void segment1(const deck::Step& step, const deck::Segment1& s) {
    listing::print_component(p_, s.component);
    numeric::ComponentData data = numeric::compute_component_modes(s.component, step.origins, sink_);
    if (s.component.ifout != 0) listing::print_component_intermediate(p_, s.component, data);
    tape::Tape file{tape::Kind::component_data, {}};
    bool new_file = s.newtap == 0;
    if (!new_file) {
      if (auto existing = tapes_.component_file()) {
        file = std::move(*existing);
      } else {
        sink_.warning(step.origins.of("NEWTAP"),
                      "NEWTAP asks to append, but there is no component data file yet; a new one is started");
        new_file = true;
      }
    }
    file.components.push_back(data);
    tapes_.stage_component_file(std::move(file));
    listing::print_segment1_summary(p_, data, new_file);
  }

  void segment2(const deck::Step& step, const deck::Segment2& s) {
    auto file = tapes_.component_file();
    if (!file) {
      sink_.error(step.where, "segment 2 needs a component data file, and the tape directory has none");
      throw diag::InputError("no component data file");
    }
    auto edited = numeric::edit_modes(file->components, s, step.origins, sink_);
    listing::print_segment2_summary(p_, edited);
    tapes_.stage_edited_file(tape::Tape{tape::Kind::edited, std::move(edited)});
  }

  void segment3(const deck::Step& step, const deck::Segment3& s) {
    auto file = tapes_.edited_file();
    if (!file) {
      sink_.error(step.where, "segment 3 needs an edited component data file, and the tape directory has none");
      throw diag::InputError("no edited component data file");
    }
    listing::print_synthesis_input(p_, s);
    auto result = numeric::synthesize(file->components, s, step.origins, sink_);
    listing::print_segment3_summary(p_, result);
    if (s.ifout != 0) listing::print_synthesis_intermediate(p_, result);
    listing::print_results(p_, result);
    results_.push_back(std::move(result));
  }

  const RunOptions& options_;
  const LoadedJob& job_;
  listing::Printer& p_;
  diag::Sink& sink_;
  tape::TapeDirectory tapes_;
  std::vector<numeric::SynthesisResult> results_;
  int current_card_ = 0;
};

std::string first_error_message(const diag::Sink& sink, int* card) {
  for (const auto& d : sink.all()) {
    if (d.severity == diag::Severity::error) {
      *card = d.where.card;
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

}  // namespace

int run_job(const RunOptions& options, std::ostream& err) {
  diag::Sink sink;
  listing::Printer printer;
  int status = exit_ok;
  std::optional<LoadedJob> job;
  std::string dayfile_status = "JOB COMPLETED";
  try {
    job = load_job(options.input, options.read, sink);
    sink.throw_if_errors();
  } catch (const diag::InputError&) {
    status = exit_input;
  }

  const std::string title = job ? job->run.title : std::string{};
  listing::print_banner(printer, title, "DYNALIST " DYNALIST_VERSION_STRING,
                        options.reproducible ? std::string("74/08/01") : today());
  if (job && !job->card_images.empty()) listing::print_deck_echo(printer, job->card_images);

  std::vector<numeric::SynthesisResult> results;
  if (status == exit_ok) {
    JobRunner runner(options, *job, printer, sink);
    try {
      runner.run_all();
      results = runner.results();
    } catch (const diag::InputError&) {
      status = exit_input;
    } catch (const tape::TapeError& e) {
      sink.error({e.path().string(), 0, 0, {}}, e.what());
      status = exit_input;
    } catch (const TimeLimit& t) {
      status = exit_time_limit;
      dayfile_status = "TIME LIMIT";
      listing::print_error_block(printer, t.card, "TIME LIMIT: THE JOB CARD'S T WAS EXCEEDED");
    }
  }
  if (status == exit_input) {
    int card = 0;
    std::string why = first_error_message(sink, &card);
    listing::print_error_block(printer, card, why.empty() ? "INPUT ERROR" : why);
    dayfile_status = "JOB STOPPED: INPUT ERROR";
  }

  deck::JobDeck jobdeck = job ? job->run.job : deck::JobDeck{};
  long long cm = (jobdeck.job && jobdeck.job->cm_words) ? *jobdeck.job->cm_words : 0;
  listing::print_dayfile(printer, jobdeck, options.reproducible ? 0.0 : cpu_seconds(), cm,
                         dayfile_status);

  diag::print(err, sink.all());
  if (options.listing_out.empty()) {
    std::cout << printer.text();
    std::cout.flush();
  } else if (!write_text(options.listing_out, printer.text(), err)) {
    return exit_input;
  }
  if (status == exit_ok && !options.results_json.empty()) {
    if (!write_text(options.results_json, json::results_to_json(results), err)) return exit_input;
  }
  return status;
}

}  // namespace dynalist::cli
