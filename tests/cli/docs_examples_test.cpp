// The user documentation's examples run as written (issue 20). Every `dynalist ...` or
// `tools/dynalist ...` command line of README.md and docs/*.md is found and checked:
// - a command line in a code block (fenced, or indented four spaces; `$ ` before it and `\`
//   continuations allowed) is run, and so is an inline `dynalist ...` span in the prose whose
//   arguments are all real (no placeholder): through /bin/sh, in a scratch directory holding
//   a copy of legacy/, with `dynalist` and `tools/dynalist` the built executable, the commands
//   of one document in order (so an earlier one can make a later one's file); each must exit
//   with status 0;
// - an inline span with placeholders (DECK, MODEL.json, OUT.png, N, `[...]`, `a|b`) is a
//   synopsis: each option it names must be in the subcommand's --help;
// - `<!-- docs-example: not run: WHY -->` on the line before a block or paragraph exempts its
//   commands (WHY is required), `<!-- docs-example: status N -->` expects status N instead.
// The format is described for writers of the docs in README.md ("For developers").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <regex>
#include <sstream>

#include "process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

struct Example {
  int line = 0;         // where it starts in the document
  std::string command;  // as written (continuation lines joined with their newline)
  bool synopsis = false;
  std::optional<std::string> not_run;  // why, if marked so
  int status = 0;
};

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A command line, not a message of one (`dynalist run: error: ...`).
bool is_command(const std::string& text) {
  static const std::regex command(R"(^(tools/)?dynalist +[^ :]+( .*)?$)");
  return std::regex_match(text, command);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// DECK, MODEL.json, OUT.png, FROM:TO:STEP, N; and any `[`, `|` or `...`.
bool has_placeholder(const std::string& span) {
  if (span.find_first_of("[|") != std::string::npos || span.find("...") != std::string::npos)
    return true;
  static const std::regex placeholder(R"(^[A-Z][A-Z0-9_:]*(\.[a-z]+)?$)");
  for (const std::string& w : words(span))
    if (std::regex_match(w, placeholder)) return true;
  return false;
}

std::vector<Example> extract(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  static const std::regex marker(
      R"(^\s*<!-- docs-example: (not run: (.+)|status ([0-9]+)) -->\s*$)");
  std::vector<Example> out;
  Example pending;  // the marker's settings for the next block or paragraph
  bool marked = false, in_fence = false;
  const auto take_marker = [&](Example e) {
    if (marked) {
      e.not_run = pending.not_run;
      e.status = pending.status;
    }
    return e;
  };
  std::size_t i = 0;
  while (i < lines.size()) {
    const std::string& line = lines[i];
    std::smatch m;
    if (std::regex_match(line, m, marker)) {
      pending = Example{};
      if (m[2].matched) pending.not_run = m[2].str();
      if (m[3].matched) pending.status = std::stoi(m[3].str());
      marked = true;
      ++i;
      continue;
    }
    if (trim(line).rfind("```", 0) == 0) {
      in_fence = !in_fence;
      if (!in_fence) marked = false;  // the marker covered this block
      ++i;
      continue;
    }
    std::string code = line;
    const bool indented = line.rfind("    ", 0) == 0 || line.rfind("\t", 0) == 0;
    if (in_fence || indented) {
      code = trim(code);
      if (code.rfind("$ ", 0) == 0) code = code.substr(2);
      if (is_command(code)) {
        Example e = take_marker(Example{});
        e.line = static_cast<int>(i) + 1;
        e.command = code;
        while (!code.empty() && code.back() == '\\' && i + 1 < lines.size())
          e.command += "\n" + (code = lines[++i]);
        out.push_back(e);
      }
      if (!in_fence && (i + 1 >= lines.size() || trim(lines[i + 1]).empty())) marked = false;
      ++i;
      continue;
    }
    if (trim(line).empty()) {
      ++i;
      continue;
    }
    // A paragraph (or a table row, a heading): its inline spans.
    const std::size_t first = i;
    std::string para = line;
    const bool one_line = line.rfind("|", 0) == 0 || line.rfind("#", 0) == 0;
    const auto continues = [&](const std::string& next) {
      const std::string t = trim(next);
      return !t.empty() && next.rfind("    ", 0) != 0 && t.rfind("```", 0) != 0 &&
             t.rfind("|", 0) != 0 && t.rfind("#", 0) != 0 && !std::regex_match(next, marker);
    };
    while (!one_line && i + 1 < lines.size() && continues(lines[i + 1]))
      para += " " + trim(lines[++i]);
    ++i;
    for (std::size_t a = para.find('`'); a != std::string::npos; a = para.find('`', a)) {
      const std::size_t b = para.find('`', a + 1);
      if (b == std::string::npos) break;
      std::string span = para.substr(a + 1, b - a - 1);
      a = b + 1;
      for (std::size_t p; (p = span.find("\\|")) != std::string::npos;) span.replace(p, 2, "|");
      if (!is_command(span)) continue;
      const auto w = words(span);
      if (w.size() <= 2 || (w.size() == 3 && w[1] == "tape")) continue;  // a name, not a use
      Example e = take_marker(Example{});
      e.line = static_cast<int>(first) + 1;
      e.command = span;
      e.synopsis = has_placeholder(span);
      out.push_back(e);
    }
    marked = false;
  }
  return out;
}

std::vector<std::string> documents() {
  std::vector<std::string> docs = {"README.md"};
  std::vector<std::string> more;
  for (const auto& e : fs::directory_iterator(source_dir() / "docs"))
    if (e.path().extension() == ".md") more.push_back("docs/" + e.path().filename().string());
  std::sort(more.begin(), more.end());
  docs.insert(docs.end(), more.begin(), more.end());
  return docs;
}

// A scratch directory where the docs' relative paths hold: legacy/, golden/ and the archive
// examples of tests/data/archive/ (docs/archive.md compares with both), and the executable as `dynalist` (on PATH) and
// `tools/dynalist`.
struct Workspace {
  TempDir dir{"docs-examples"};
  Workspace() {
    fs::copy(source_dir() / "legacy", dir.path / "legacy", fs::copy_options::recursive);
    fs::copy(source_dir() / "golden", dir.path / "golden", fs::copy_options::recursive);
    fs::create_directories(dir.path / "tests" / "data");
    fs::copy(source_dir() / "tests" / "data" / "archive", dir.path / "tests" / "data" / "archive",
             fs::copy_options::recursive);
    fs::create_directories(dir.path / "bin");
    fs::create_directories(dir.path / "tools");
    fs::create_symlink(DYNALIST_BINARY, dir.path / "bin" / "dynalist");
    fs::create_symlink(DYNALIST_BINARY, dir.path / "tools" / "dynalist");
  }
  ProcessResult sh(const std::string& command) const {
    write_text(dir.path / "example.sh", command + "\n");
    const std::string cmd = "cd '" + dir.path.string() + "' && PATH='" +
                            (dir.path / "bin").string() + "':\"$PATH\" sh example.sh >out.txt " +
                            "2>err.txt </dev/null";
    const int raw = std::system(cmd.c_str());
    ProcessResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(dir.path / "out.txt");
    r.err = read_text(dir.path / "err.txt");
    return r;
  }
};

// Each option a synopsis names is one the subcommand's --help lists.
void check_synopsis(const Workspace& ws, const Example& e) {
  auto w = words(e.command);
  std::string sub = w.size() > 1 ? w[1] : "";
  if (sub == "tape" && w.size() > 2) sub += " " + w[2];
  if (has_placeholder(sub)) return;  // `tools/dynalist ARGS`: nothing to check
  const ProcessResult help = ws.sh("dynalist " + sub + " --help");
  ASSERT_EQ(help.status, 0) << "no subcommand '" << sub << "': " << help.err;
  for (std::string option : w) {
    option.erase(
        std::remove_if(option.begin(), option.end(), [](char c) { return c == '[' || c == ']'; }),
        option.end());
    if (option.size() < 2 || option[0] != '-') continue;
    if (const auto bar = option.find('|'); bar != std::string::npos) option.resize(bar);
    const std::regex listed("(^|[ ,])" + option + "([ ,=]|$)", std::regex::multiline);
    EXPECT_TRUE(std::regex_search(help.out, listed))
        << option << " is not an option of 'dynalist " << sub << "':\n"
        << help.out;
  }
}

class DocsExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsExamples, RunAsWritten) {
  const std::string doc = GetParam();
  const Workspace ws;
  for (const Example& e : extract(read_text(source_dir() / doc))) {
    SCOPED_TRACE(doc + ":" + std::to_string(e.line) + ": " + e.command);
    if (e.not_run) {
      EXPECT_FALSE(trim(*e.not_run).empty()) << "a command not run says why";
      continue;
    }
    if (e.synopsis) {
      check_synopsis(ws, e);
      continue;
    }
    const ProcessResult r = ws.sh(e.command);
    EXPECT_EQ(r.status, e.status) << "stdout:\n"
                                  << r.out.substr(0, 2000) << "\nstderr:\n"
                                  << r.err.substr(0, 2000);
  }
}

INSTANTIATE_TEST_SUITE_P(Docs, DocsExamples, ::testing::ValuesIn(documents()),
                         [](const auto& param) { return param_name(param.param); });

TEST(DocsExamplesExtractor, FindsBlocksSpansMarkersAndContinuations) {
  const std::string md =
      "Run it:\n"
      "\n"
      "    tools/dynalist run legacy/tvs14.deck\n"
      "    tools/test\n"
      "\n"
      "```sh\n"
      "$ dynalist hunt v.json --speeds 1:2:1 \\\n"
      "    --json h.json   # sweep\n"
      "```\n"
      "A use in prose, `dynalist convert a.deck\n"
      "-o a.json`, a name `dynalist run`, and a synopsis `dynalist run DECK [-o LISTING]`.\n"
      "| `dynalist hunt V --plot OUT.svg\\|OUT.png` | table |\n"
      "<!-- docs-example: not run: needs a 50-car deck -->\n"
      "    dynalist run train50.deck\n"
      "<!-- docs-example: status 2 -->\n"
      "    dynalist run nope.deck\n"
      "    dynalist run: error: a message, not a command\n"
      "\n"
      "    dynalist run after.deck\n";
  const auto e = extract(md);
  ASSERT_EQ(e.size(), 8u);
  EXPECT_EQ(e[0].command, "tools/dynalist run legacy/tvs14.deck");
  EXPECT_EQ(e[0].line, 3);
  EXPECT_EQ(e[1].command, "dynalist hunt v.json --speeds 1:2:1 \\\n    --json h.json   # sweep");
  EXPECT_EQ(e[2].command, "dynalist convert a.deck -o a.json");
  EXPECT_FALSE(e[2].synopsis);
  EXPECT_EQ(e[3].command, "dynalist run DECK [-o LISTING]");
  EXPECT_TRUE(e[3].synopsis);
  EXPECT_EQ(e[4].command, "dynalist hunt V --plot OUT.svg|OUT.png");
  EXPECT_TRUE(e[4].synopsis);
  EXPECT_EQ(e[5].not_run, std::optional<std::string>("needs a 50-car deck"));
  EXPECT_EQ(e[6].status, 2);
  EXPECT_FALSE(e[6].not_run);
  EXPECT_EQ(e[7].status, 0) << "a marker covers one block only";
}

// The extractor finds the examples the docs are known to hold: a test that found none would
// pass whatever the docs said.
TEST(DocsExamplesExtractor, FindsTheKnownExamples) {
  const auto readme = extract(read_text(source_dir() / "README.md"));
  const auto hunting = extract(read_text(source_dir() / "docs" / "hunting.md"));
  const auto has = [](const std::vector<Example>& all, const std::string& start, bool synopsis) {
    return std::any_of(all.begin(), all.end(), [&](const Example& e) {
      return e.command.rfind(start, 0) == 0 && e.synopsis == synopsis;
    });
  };
  EXPECT_TRUE(has(readme, "tools/dynalist run legacy/tvs14.deck", false));
  EXPECT_TRUE(has(readme, "dynalist run DECK|MODEL.json", true));
  EXPECT_TRUE(has(hunting, "dynalist deck legacy/tvs14-vehicle.json --speed 707.27", false));
  EXPECT_TRUE(has(hunting, "dynalist hunt legacy/tvs14-vehicle.json --speeds 100:1500:10", false));
}

}  // namespace
}  // namespace dynalist::testing
