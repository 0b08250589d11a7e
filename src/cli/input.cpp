// load_job: the bytes read once, then the card reader and grammar (deck::read_deck_into) or the
// JSON reader; what could be built is kept for the listing of a job that does not run.
#include "cli/input.hpp"

#include <algorithm>
#include <fstream>
#include <new>
#include <sstream>

#include "card/card.hpp"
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

bool read_file_bytes(const std::string& path, diag::Sink& sink, std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in.bad()) {
      bytes = std::move(ss).str();
      return true;
    }
  }
  sink.error({path, 0, 0, {}}, "cannot read the file");
  return false;
}

namespace {

std::vector<std::string> split_lines(const std::string& bytes) {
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

}  // namespace

LoadedJob load_job(const std::string& path, const card::ReadOptions& options, diag::Sink& sink) {
  LoadedJob job;
  try {
    std::string bytes;
    if (!read_file_bytes(path, sink, bytes)) return job;
    job.kind = detect_input_kind(path, bytes);
    if (job.kind == InputKind::json) {
      try {
        job.run = json::run_from_json(path, bytes, sink);
      } catch (const diag::InputError&) {
        job.run = deck::Run();  // the JSON reader stops at its first layer with errors
      }
    } else {
      job.card_images = split_lines(bytes);
      deck::read_deck_into(job.run, path, bytes, options, sink);
    }
  } catch (const std::bad_alloc&) {
    // A model within the fixed limits (deck/limits.hpp) may still not fit this machine.
    sink.error({path, 0, 0, {}}, out_of_memory("while reading the input"));
  }
  return job;
}

std::string out_of_memory(const std::string& when) {
  return "out of memory " + when +
         ": the model is too large for this machine (limits: docs/errors.md)";
}

std::vector<diag::Diagnostic> with_card_images(const diag::Sink& sink, const std::string& file,
                                               const LoadedJob& job) {
  std::vector<diag::Diagnostic> all = sink.all();
  const auto& images = job.card_images;
  for (auto& d : all) {
    if (!d.card_image.empty() || d.where.file != file || d.where.card < 1) continue;
    if (static_cast<std::size_t>(d.where.card) > images.size()) continue;
    std::string image = images[static_cast<std::size_t>(d.where.card - 1)];
    image = std::string(card::trim_right(image.substr(0, std::min<std::size_t>(image.size(), 80))));
    bool printable = true;
    for (char c : image) printable = printable && c >= 0x20 && c <= 0x7E;
    if (printable) d.card_image = std::move(image);
  }
  return all;
}

}  // namespace dynalist::cli
