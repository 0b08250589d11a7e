// One consistent command line across the subcommands (issue 20): the files checked before any
// work, a directory given as input said to be one, `-` for standard output wherever a file is
// written, every message in the gcc form (CLI11's own and the tapes' too), the routine
// character-set note only with --verbose, warnings capped, a listing that cannot be written
// stopping the job.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}
fs::path legacy(const std::string& name) {
  return source_dir() / "legacy" / name;
}

// Every line of standard error is a diagnostic in the one form, or the card image and caret
// under one (indented by two).
void expect_gcc_form(const std::string& err) {
  static const std::regex form(
      R"(^(dynalist( [a-z]+)*|[^ :][^:]*(:[0-9]+(:[0-9]+)?|:/[^:]*)?): (error|warning|note): .+$)");
  for (const std::string& line : lines_of(err)) {
    if (line.rfind("  ", 0) == 0) continue;
    EXPECT_TRUE(std::regex_match(line, form)) << "not in the gcc form: " << line;
  }
}

// A tape for `tape dump`: table 8's component data file.
fs::path make_tape(const fs::path& dir) {
  const fs::path tapes = dir / "tapes";
  const auto r = run_dynalist(
      "run " + q(legacy("table8-two-axle.deck")) + " --tape-dir " + q(tapes) + " -o /dev/null",
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return tapes / "component-data.tape";
}

// For each subcommand, an output in a directory that does not exist: the error names the file
// and the reason, and nothing was done (no listing, no summary, no tape).
TEST(CommandLine, OutputPathsAreCheckedBeforeAnyWork) {
  TempDir dir("cl-outputs");
  const fs::path tape = make_tape(dir.path);
  const fs::path missing = dir.path / "missing";
  const std::string deck = q(legacy("tvs14.deck")), vehicle = q(legacy("tvs14-vehicle.json"));
  const std::string tapes = " --tape-dir " + q(dir.path / "t");
  const struct {
    std::string args, file;
  } cases[] = {
      {"run " + deck + tapes + " -o ", "l.lst"},
      {"run " + deck + tapes + " --json ", "r.json"},
      {"convert " + deck + " -o ", "m.json"},
      {"deck " + vehicle + " --speed 450 -o ", "d.deck"},
      {"hunt " + vehicle + " --speeds 100:1500:10 --csv ", "h.csv"},
      {"hunt " + vehicle + " --speeds 100:1500:10 --json ", "h.json"},
      {"hunt " + vehicle + " --speeds 100:1500:10 --plot ", "h.png"},
      {"tape dump " + q(tape) + " -o ", "t.txt"},
  };
  for (const auto& c : cases) {
    const fs::path out = missing / c.file;
    const auto r = run_dynalist(c.args + q(out), dir.path);
    SCOPED_TRACE(c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(out.string() + ": error: cannot write the file: the directory " +
                         missing.string() + " does not exist"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "") << "work was done before the check";
    expect_gcc_form(r.err);
  }
  EXPECT_FALSE(fs::exists(dir.path / "t")) << "the job ran";
}

TEST(CommandLine, ADirectoryGivenAsInputIsSaidToBeOne) {
  TempDir dir("cl-directory");
  const fs::path d = dir.path / "a-directory";
  fs::create_directories(d);
  for (const std::string& args :
       {"run " + q(d) + " -o " + q(dir.path / "l.lst"),
        "convert " + q(d) + " -o " + q(dir.path / "m.json"), "tape dump " + q(d),
        "deck " + q(d) + " --speed 450 -o " + q(dir.path / "d.deck"),
        "hunt " + q(d) + " --speeds 100:200:10"}) {
    SCOPED_TRACE(args);
    const auto r = run_dynalist(args, dir.path);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(d.string() + ": error: cannot read the file: it is a directory"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("6/7/8/9"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("magic"), std::string::npos) << r.err;
    expect_gcc_form(r.err);
  }
  EXPECT_FALSE(fs::exists(dir.path / "l.lst"));
}

TEST(CommandLine, AMissingDeckIsAnErrorBeforeAnyListing) {
  TempDir dir("cl-missing");
  const fs::path deck = dir.path / "nope.deck";
  auto r = run_dynalist("run " + q(deck), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, deck.string() + ": error: cannot read the file: it does not exist\n");
  r = run_dynalist("run " + q(deck) + " -o " + q(dir.path / "l.lst"), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir.path / "l.lst"));
}

TEST(CommandLine, AnOutputThatIsTheInputIsRefused) {
  TempDir dir("cl-same");
  const fs::path deck = dir.path / "tvs14.deck";
  fs::copy_file(legacy("tvs14.deck"), deck);
  const auto r =
      run_dynalist("run " + q(deck) + " -o " + q(dir.path / "." / "tvs14.deck"), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write the file: it is the input file"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(deck), read_text(legacy("tvs14.deck")));
}

// `-` wherever a file is written: the same bytes as the file, on standard output.
TEST(CommandLine, DashIsStandardOutputForEveryOutput) {
  TempDir dir("cl-dash");
  const fs::path tape = make_tape(dir.path);
  const std::string deck = q(legacy("tvs14.deck")), vehicle = q(legacy("tvs14-vehicle.json"));
  const auto file_and_dash = [&](const std::string& before, const std::string& after,
                                 const fs::path& file) {
    SCOPED_TRACE(before + " FILE|- " + after);
    const auto to_file = run_dynalist(before + q(file) + after, dir.path);
    const auto to_dash = run_dynalist(before + "-" + after, dir.path);
    EXPECT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_EQ(to_dash.status, 0) << to_dash.err;
    EXPECT_FALSE(read_text(file).empty());
    EXPECT_EQ(to_dash.out, read_text(file));
    EXPECT_FALSE(fs::exists(dir.path / "-"));
    return to_dash;
  };
  file_and_dash("convert " + deck + " -o ", "", dir.path / "m.json");
  file_and_dash("convert " + q(dir.path / "m.json") + " -o ", " --to deck", dir.path / "m.deck");
  // To standard output without --to, a deck becomes JSON and JSON a deck.
  EXPECT_EQ(run_dynalist("convert " + deck + " -o -", dir.path).out,
            read_text(dir.path / "m.json"));
  EXPECT_EQ(run_dynalist("convert " + q(dir.path / "m.json") + " -o -", dir.path).out,
            read_text(dir.path / "m.deck"));
  const std::string run = "run --reproducible " + deck + " --tape-dir " + q(dir.path / "t");
  file_and_dash(run + " -o ", "", dir.path / "l.lst");
  EXPECT_EQ(run_dynalist(run, dir.path).out, read_text(dir.path / "l.lst"))
      << "-o - is the default";
  file_and_dash(run + " -o " + q(dir.path / "l2.lst") + " --json ", "", dir.path / "r.json");
  file_and_dash("tape dump " + q(tape) + " -o ", "", dir.path / "t.txt");
  file_and_dash("tape dump --json " + q(tape) + " -o ", "", dir.path / "t.json");
  EXPECT_EQ(run_dynalist("tape dump " + q(tape), dir.path).out, read_text(dir.path / "t.txt"));
  file_and_dash("deck " + vehicle + " --speed 450 -o ", "", dir.path / "d.deck");
  // hunt: with the JSON or the CSV on standard output the summary goes to standard error.
  const std::string hunt = "hunt " + vehicle + " --speeds 600:800:50 --threads 1";
  const auto summary = run_dynalist(hunt, dir.path);
  ASSERT_EQ(summary.status, 0) << summary.err;
  for (const char* option : {" --json ", " --csv "}) {
    const auto r = file_and_dash(hunt + option, "", dir.path / (std::string("h") + option[3]));
    EXPECT_NE(r.err.find(summary.out), std::string::npos) << r.err;
  }
}

TEST(CommandLine, OneStandardOutputPerCommand) {
  TempDir dir("cl-two-dashes");
  const std::string vehicle = q(legacy("tvs14-vehicle.json"));
  const struct {
    std::string args, message;
  } cases[] = {
      {"run " + q(legacy("tvs14.deck")) + " --json -",
       "dynalist run: error: the listing (-o) and --json both go to standard output; give one of "
       "them a file"},
      {"hunt " + vehicle + " --speeds 100:200:10 --json - --csv -",
       "dynalist hunt: error: --json and --csv both go to standard output; give one of them a "
       "file"},
      {"hunt " + vehicle + " --speeds 100:200:10 --plot -",
       "dynalist hunt: error: --plot cannot go to standard output: the picture has its OUT.gp and "
       "OUT.dat beside it"},
  };
  for (const auto& c : cases) {
    const auto r = run_dynalist(c.args, dir.path);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

// CLI11's own errors in the one form, exit status 2.
TEST(CommandLine, CommandLineMistakesAreInTheOneForm) {
  TempDir dir("cl-mistakes");
  const std::string deck = q(legacy("tvs14.deck"));
  const struct {
    std::string args, first_line;
  } cases[] = {
      {"", "dynalist: error: A subcommand is required"},
      {"run", "dynalist run: error: input is required"},
      {"run " + deck + " --bogus",
       "dynalist run: error: The following argument was not expected: --bogus"},
      {"run " + deck + " --charset 027",
       "dynalist run: error: --charset: 027 not in {026,029,auto}"},
      {"tape", "dynalist tape: error: A subcommand is required"},
      {"tape dump", "dynalist tape dump: error: file is required"},
      {"hunt " + q(legacy("tvs14-vehicle.json")) + " --speeds 1:2:1 --solver newton",
       "dynalist hunt: error: --solver: "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = run_dynalist(c.args, dir.path);
    EXPECT_EQ(r.status, 2);
    ASSERT_FALSE(lines_of(r.err).empty());
    EXPECT_EQ(lines_of(r.err)[0].substr(0, c.first_line.size()), c.first_line) << r.err;
    expect_gcc_form(r.err);
  }
}

TEST(CommandLine, HelpShowsTheChoicesAsWords) {
  TempDir dir("cl-help");
  const auto hunt = run_dynalist("hunt --help", dir.path);
  EXPECT_EQ(hunt.status, 0);
  EXPECT_NE(hunt.out.find("--solver continuation|qz"), std::string::npos) << hunt.out;
  EXPECT_EQ(hunt.out.find("->"), std::string::npos) << hunt.out;
  const auto run = run_dynalist("run --help", dir.path);
  EXPECT_NE(run.out.find("--charset 026|029|auto"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Usage: dynalist run "), std::string::npos) << run.out;
  EXPECT_NE(run_dynalist("convert --help", dir.path).out.find("--to json|deck"), std::string::npos);
}

TEST(CommandLine, TapeMessagesNameTheTapeAsTheFileAtFault) {
  TempDir dir("cl-tape");
  const fs::path tape = make_tape(dir.path);
  const fs::path not_a_tape = legacy("tvs14.deck");
  auto r = run_dynalist("tape dump " + q(not_a_tape), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            not_a_tape.string() + ": error: header record: not a DYNALIST tape (wrong magic)\n");
  const fs::path cut = dir.path / "cut.tape";
  std::string bytes = read_text(tape);
  write_text(cut, bytes.substr(0, bytes.size() - 100));
  r = run_dynalist("tape dump " + q(cut), dir.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("^" + cut.string() + R"(: error: record [0-9]+: truncated)")))
      << r.err;
  expect_gcc_form(r.err);
}

// The routine note on an 029 deck only with --verbose; an 026 deck is always said to be one.
TEST(CommandLine, TheCharacterSetNoteIsVerboseForAn029Deck) {
  TempDir dir("cl-verbose");
  const fs::path d029 = dir.path / "a029.deck", d026 = dir.path / "a026.deck";
  write_text(d029, " T\n $START NTYPE=4,$\n");
  write_text(d026, " T\n $START NTYPE#4,$\n");
  for (const std::string command : {"run", "convert"}) {
    SCOPED_TRACE(command);
    const std::string out = command == "run" ? " -o /dev/null" : " -o /dev/null --to json";
    const auto quiet = run_dynalist(command + " " + q(d029) + out, dir.path);
    EXPECT_EQ(quiet.status, 0) << quiet.err;
    EXPECT_EQ(quiet.err.find("character set"), std::string::npos) << quiet.err;
    const auto verbose = run_dynalist(command + " --verbose " + q(d029) + out, dir.path);
    EXPECT_NE(verbose.err.find(d029.string() + ": note: character set: 029"), std::string::npos)
        << verbose.err;
    const auto c026 = run_dynalist(command + " " + q(d026) + out, dir.path);
    EXPECT_EQ(c026.status, 0) << c026.err;
    EXPECT_NE(c026.err.find(d026.string() + ": note: character set: 026"), std::string::npos)
        << c026.err;
  }
}

// One element given 100,000 times: ten warnings, one note for the rest, and the job runs.
TEST(CommandLine, AFloodOfWarningsIsCapped) {
  TempDir dir("cl-flood");
  std::string text = read_text(legacy("table8-two-axle.deck"));
  std::string repeats;
  for (int i = 0; i < 25000; ++i)
    repeats += " AMASS(1,1)=60.,AMASS(1,1)=60.,AMASS(1,1)=60.,AMASS(1,1)=60.,\n";
  const std::string at = " AMASS(1,1)=60.,AMASS(2,2)=290.,\n";
  ASSERT_NE(text.find(at), std::string::npos);
  text.insert(text.find(at), repeats);
  const fs::path deck = dir.path / "flood.deck";
  write_text(deck, text);
  const auto r = run_dynalist(
      "run " + q(deck) + " --tape-dir " + q(dir.path / "t") + " -o /dev/null", dir.path);
  EXPECT_EQ(r.status, 0) << r.err.substr(0, 2000);
  std::size_t warnings = 0;
  for (const std::string& line : lines_of(r.err))
    warnings += line.find(": warning: ") != std::string::npos;
  EXPECT_EQ(warnings, 10u) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find(deck.string() +
                       ": note: and 99990 more warnings like this one (at most 10 of a kind are "
                       "shown)"),
            std::string::npos)
      << r.err.substr(0, 3000);
  EXPECT_LT(r.err.size(), 4000u);
}

// A listing that fails while it is written (a file-size limit) stops the job: status 2, the
// error names the listing, no tape is committed and no short listing is left.
TEST(CommandLine, AListingThatCannotBeWrittenStopsTheJob) {
  TempDir dir("cl-listing-limit");
  const fs::path listing = dir.path / "l.lst", tapes = dir.path / "t";
  const fs::path err = dir.path / "err.txt";
  // The listing of tvs14 is 21 KB, its tapes 5 KB and 4 KB: a 16 KB limit stops the listing.
  const std::string cmd = "sh -c \"ulimit -f 16; exec '" + std::string(DYNALIST_BINARY) + "' run " +
                          q(legacy("tvs14.deck")) + " --tape-dir " + q(tapes) + " -o " +
                          q(listing) + "\" 2>" + q(err);
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << read_text(err);
  EXPECT_EQ(read_text(err),
            listing.string() + ": error: cannot write the file: write failed: File too large\n");
  EXPECT_FALSE(fs::exists(tapes));
  EXPECT_FALSE(fs::exists(listing));
}

}  // namespace
}  // namespace dynalist::testing
