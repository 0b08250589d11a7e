// The subcommands and their options (CLI11), and the one form of every message about the
// command line itself: `dynalist SUBCOMMAND: error: ...`, exit status 2.
#include "cli/app.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <initializer_list>
#include <iostream>

#include "cli/archive_commands.hpp"
#include "cli/commands.hpp"
#include "cli/job.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::cli {

namespace {

card::Charset parse_charset(const std::string& s) {
  if (s == "026") return card::Charset::c026;
  if (s == "029") return card::Charset::c029;
  return card::Charset::auto_detect;
}

// An option taking one of a few words, shown in the help as `A|B|C`.
CLI::Option* add_choice(CLI::App& cmd, const std::string& name, std::string& value,
                        std::initializer_list<std::string> choices, const std::string& help) {
  std::string shown;
  for (const std::string& c : choices) shown += (shown.empty() ? "" : "|") + c;
  return cmd.add_option(name, value, help)
      ->check(CLI::IsMember(std::vector<std::string>(choices)).description(""))
      ->type_name(shown);
}

void add_read_options(CLI::App& cmd, std::string& charset, bool& expand_tabs, bool& verbose) {
  add_choice(cmd, "--charset", charset, {"026", "029", "auto"},
             "keypunch code of the deck (auto: decided per deck; an 026 deck is said to be one)")
      ->capture_default_str();
  cmd.add_flag("--expand-tabs", expand_tabs, "expand tab characters to 8-column stops");
  cmd.add_flag("--verbose", verbose,
               "routine notes too (the character set chosen for an 029 deck)");
}

// "dynalist tape dump": the subcommands the parse reached, for messages no file is at fault for.
std::string command_name(const CLI::App& app) {
  std::string name = app.get_name();
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) {
    at = at->get_subcommands().front();
    name += " " + at->get_name();
  }
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dynalist: the 1974 DYNALIST rail-vehicle dynamics program, card decks and all",
               "dynalist"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dynalist " DYNALIST_VERSION_STRING);

  int status = exit_ok;
  std::string charset = "auto";
  bool expand_tabs = false;
  bool verbose = false;

  RunOptions run;
  auto* run_cmd = app.add_subcommand(
      "run", "run a job (card deck or JSON model); the listing goes to standard output unless -o");
  run_cmd->add_option("input", run.input, "DECK or MODEL.json")->required();
  run_cmd->add_option("-o,--output", run.listing_out,
                      "write the listing to this file (- for standard output, the default)");
  run_cmd->add_option("--json", run.results_json,
                      "write the roots as JSON to this file (- for standard output)");
  run_cmd->add_option("--tape-dir", run.tape_dir,
                      "tape directory (default: DECK.tapes beside the deck)");
  run_cmd->add_flag("--reproducible", run.reproducible,
                    "fixed date and CPU time in the listing, for comparisons");
  run_cmd->add_flag("--no-wait", run.no_wait,
                    "stop with an error instead of waiting for a tape directory in use");
  add_read_options(*run_cmd, charset, expand_tabs, verbose);
  run_cmd->callback([&] {
    run.read = {parse_charset(charset), expand_tabs};
    run.verbose = verbose;
    status = run_job(run, std::cerr);
  });

  ConvertOptions conv;
  auto* conv_cmd = app.add_subcommand("convert", "convert a card deck to a JSON model or back");
  conv_cmd->add_option("input", conv.input, "DECK or MODEL.json")->required();
  conv_cmd
      ->add_option("-o,--output", conv.output,
                   "output file, its extension giving the direction (.json: a JSON model, else a "
                   "deck); - for standard output (a deck becomes JSON, JSON a deck)")
      ->required();
  add_choice(*conv_cmd, "--to", conv.to, {"json", "deck"},
             "the output's form (overrides the extension)");
  add_read_options(*conv_cmd, charset, expand_tabs, verbose);
  conv_cmd->callback([&] {
    conv.read = {parse_charset(charset), expand_tabs};
    conv.verbose = verbose;
    status = run_convert(conv, std::cerr);
  });

  TapeDumpOptions dump;
  auto* tape_cmd = app.add_subcommand("tape", "inspect a simulated tape");
  tape_cmd->require_subcommand(1);
  auto* dump_cmd = tape_cmd->add_subcommand("dump", "list a tape file");
  dump_cmd->add_option("file", dump.file, "TAPE file")->required();
  dump_cmd->add_flag("--json", dump.json, "as JSON instead of the listing's style");
  dump_cmd->add_option("-o,--output", dump.output, "write to this file (default: standard output)");
  dump_cmd->callback([&] { status = run_tape_dump(dump, std::cerr); });

  add_hunting_commands(app, status);

  CompareCommand cmp;
  auto* cmp_cmd = app.add_subcommand(
      "compare", "compare a rerun with an archived listing (the program's, or a printout's scan)");
  cmp_cmd->add_option("archive", cmp.archive, "the archived listing")->required();
  cmp_cmd->add_option("rerun", cmp.rerun, "a listing, or a deck or MODEL.json to run")->required();
  cmp_cmd->add_option("--rtol", cmp.rtol, "relative tolerance: |a-b| <= R max(|a|,|b|)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmp_cmd->add_option("--json", cmp.json_out, "write the comparison as JSON to this file");
  add_read_options(*cmp_cmd, charset, expand_tabs, verbose);
  cmp_cmd->callback([&] {
    cmp.read = {parse_charset(charset), expand_tabs};
    status = run_compare(cmp, std::cout, std::cerr);
  });

  FixCommand fix;
  auto* fix_cmd = app.add_subcommand("fix", "repair an OCR'd deck: apply every unambiguous hint");
  fix_cmd->add_option("input", fix.input, "the deck")->required();
  fix_cmd->add_option("-o,--output", fix.output, "the repaired deck (written only if it reads)")
      ->required();
  add_read_options(*fix_cmd, charset, expand_tabs, verbose);
  fix_cmd->callback([&] {
    fix.read = {parse_charset(charset), expand_tabs};
    status = run_fix(fix, std::cerr);
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      return app.exit(e);  // --help, --version: printed on standard output
    }
    const std::string command = command_name(app);
    diag::print(std::cerr, {{diag::Severity::error, {command, 0, 0, {}}, e.what(), {}},
                            {diag::Severity::note,
                             {command, 0, 0, {}},
                             "'" + command + " --help' lists the options",
                             {}}});
    return exit_input;
  } catch (const std::exception& e) {
    std::cerr << command_name(app) << ": internal error: " << e.what()
              << " (a bug: please report it with the input)\n";
    return exit_internal;
  }
  return status;
}

}  // namespace dynalist::cli
