#include "cli/app.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/archive_commands.hpp"
#include "cli/commands.hpp"
#include "cli/job.hpp"

namespace dynalist::cli {

namespace {

card::Charset parse_charset(const std::string& s) {
  if (s == "026") return card::Charset::c026;
  if (s == "029") return card::Charset::c029;
  return card::Charset::auto_detect;
}

void add_read_options(CLI::App& cmd, std::string& charset, bool& expand_tabs) {
  cmd.add_option("--charset", charset, "keypunch code of the deck: 026, 029 or auto")
      ->check(CLI::IsMember({"026", "029", "auto"}))
      ->capture_default_str();
  cmd.add_flag("--expand-tabs", expand_tabs, "expand tab characters to 8-column stops");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dynalist: the 1974 DYNALIST rail-vehicle dynamics program, card decks and all"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dynalist " DYNALIST_VERSION_STRING);

  int status = exit_ok;
  std::string charset = "auto";
  bool expand_tabs = false;

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a job (card deck or JSON model); listing to stdout");
  run_cmd->add_option("input", run.input, "deck or MODEL.json")->required();
  run_cmd->add_option("-o,--output", run.listing_out, "write the listing to this file");
  run_cmd->add_option("--json", run.results_json, "write the roots as JSON to this file");
  run_cmd->add_option("--tape-dir", run.tape_dir, "tape directory (default: DECK.tapes beside the deck)");
  run_cmd->add_flag("--reproducible", run.reproducible,
                    "fixed date and CPU time in the listing, for comparisons");
  run_cmd->add_flag("--no-wait", run.no_wait,
                    "stop with an error instead of waiting for a tape directory in use");
  add_read_options(*run_cmd, charset, expand_tabs);
  run_cmd->callback([&] {
    run.read = {parse_charset(charset), expand_tabs};
    status = run_job(run, std::cerr);
  });

  ConvertOptions conv;
  auto* conv_cmd = app.add_subcommand("convert", "convert a card deck to a JSON model or back");
  conv_cmd->add_option("input", conv.input, "deck or MODEL.json")->required();
  conv_cmd->add_option("-o,--output", conv.output, "output file (direction from its extension)")->required();
  conv_cmd->add_option("--to", conv.to, "json or deck (overrides the extension)")
      ->check(CLI::IsMember({"json", "deck"}));
  add_read_options(*conv_cmd, charset, expand_tabs);
  conv_cmd->callback([&] {
    conv.read = {parse_charset(charset), expand_tabs};
    status = run_convert(conv, std::cerr);
  });

  TapeDumpOptions dump;
  auto* tape_cmd = app.add_subcommand("tape", "inspect a simulated tape");
  tape_cmd->require_subcommand(1);
  auto* dump_cmd = tape_cmd->add_subcommand("dump", "list a tape file");
  dump_cmd->add_option("file", dump.file, "tape file")->required();
  dump_cmd->add_flag("--json", dump.json, "machine-readable JSON");
  dump_cmd->callback([&] { status = run_tape_dump(dump, std::cout, std::cerr); });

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
  add_read_options(*cmp_cmd, charset, expand_tabs);
  cmp_cmd->callback([&] {
    cmp.read = {parse_charset(charset), expand_tabs};
    status = run_compare(cmp, std::cout, std::cerr);
  });

  FixCommand fix;
  auto* fix_cmd = app.add_subcommand("fix", "repair an OCR'd deck: apply every unambiguous hint");
  fix_cmd->add_option("input", fix.input, "the deck")->required();
  fix_cmd->add_option("-o,--output", fix.output, "the repaired deck (written only if it reads)")
      ->required();
  add_read_options(*fix_cmd, charset, expand_tabs);
  fix_cmd->callback([&] {
    fix.read = {parse_charset(charset), expand_tabs};
    status = run_fix(fix, std::cerr);
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? exit_ok : exit_input;
  } catch (const std::exception& e) {
    std::cerr << "dynalist: internal error: " << e.what() << '\n';
    return exit_internal;
  }
  return status;
}

}  // namespace dynalist::cli
