#include "cli/input.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>

#include "card/reporter.hpp"
#include "deck/job_deck.hpp"
#include "deck/read.hpp"
#include "json/model_json.hpp"

namespace dynalist::cli {

InputKind detect_input_kind(const std::string& path, const std::string& bytes) {
  auto dot = path.rfind('.');
  if (dot != std::string::npos) {
    std::string ext = path.substr(dot);
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".json") return InputKind::json;
  }
  for (char c : bytes) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    return c == '{' ? InputKind::json : InputKind::deck;
  }
  return InputKind::deck;
}

std::string read_file_bytes(const std::string& path, diag::Sink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.error({path, 0, 0, {}}, "cannot open the file");
    throw diag::InputError("cannot open " + path);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

static std::vector<std::string> split_lines(const std::string& bytes) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < bytes.size()) {
    auto end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

LoadedJob load_job(const std::string& path, const card::ReadOptions& options, diag::Sink& sink) {
  std::string bytes = read_file_bytes(path, sink);
  LoadedJob job;
  job.kind = detect_input_kind(path, bytes);
  if (job.kind == InputKind::json) {
    job.run = json::run_from_json(path, bytes, sink);
  } else {
    job.run = deck::read_deck(path, bytes, options, sink);
    job.card_images = split_lines(bytes);
  }
  return job;
}

}  // namespace dynalist::cli

namespace dynalist::cli {

LoadedJob salvage_job(const std::string& path, const card::ReadOptions& options) {
  LoadedJob job;
  try {
    diag::Sink scratch(SIZE_MAX);  // the real diagnostics are already in the job's sink
    const std::string bytes = read_file_bytes(path, scratch);
    job.kind = detect_input_kind(path, bytes);
    if (job.kind == InputKind::json) return job;
    job.card_images = split_lines(bytes);
    const card::CardDeck cards = card::read_cards(path, bytes, options, scratch);
    card::Reporter report(scratch, &cards);
    job.run.job = deck::build_job_deck(cards, report);
    const std::vector<const card::Card*> data = cards.data_cards();
    if (!data.empty()) {
      const std::string_view title =
          card::trim_right(std::string_view(data.front()->image).substr(1));
      if (title.find_first_not_of(' ') == std::string_view::npos ||
          title[title.find_first_not_of(' ')] != '$') {
        job.run.title = std::string(title);
        job.run.title_card = data.front()->number;
      }
    }
  } catch (const std::exception&) {
    // Best effort only: the listing then shows less, the errors are reported regardless.
  }
  return job;
}

}  // namespace dynalist::cli
