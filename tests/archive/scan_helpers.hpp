// What the archive tests do to a listing to make it look scanned: take off the carriage
// control, collapse or tab the spacing, add page furniture, misread characters, and the
// one digit changed; and the file reads they all start from.
#pragma once

#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "archive/listing_reader.hpp"
#include "archive/number_text.hpp"

namespace dynalist::archive::testing {

inline std::string repo_file(const std::string& relative) {
  std::ifstream in(std::string(DYNALIST_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The same, read once for the whole test program.
inline const std::string& cached_repo_file(const std::string& relative) {
  static std::map<std::string, std::string> files;
  auto it = files.find(relative);
  if (it == files.end()) it = files.emplace(relative, repo_file(relative)).first;
  return it->second;
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

inline std::string strip_carriage_control(const std::string& text) {
  std::vector<std::string> lines = split_lines(text);
  for (auto& l : lines)
    if (!l.empty()) l.erase(0, 1);
  return join_lines(lines);
}

// Every run of blanks becomes `with` (one blank, a tab).
inline std::string respace(const std::string& text, const std::string& with) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == ' ') {
      while (i < text.size() && text[i] == ' ') ++i;
      out += with;
    } else {
      out.push_back(text[i++]);
    }
  }
  return out;
}

// A page number, a running header and a blank line every `every` lines.
inline std::string with_page_furniture(const std::string& text, std::size_t every) {
  std::vector<std::string> out;
  int page = 1;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (k > 0 && k % every == 0) {
      out.push_back("");
      out.push_back("- " + std::to_string(++page) + " -");
      out.push_back("Table 9 (Continued)");
      out.push_back("");
    }
    out.push_back(lines[k]);
  }
  return join_lines(out);
}

// A number of a line: its token and where in the token it starts.
struct NumberPlace {
  std::size_t line = 0;   // 0-based
  std::size_t begin = 0;  // byte offset in the line
  std::string text;
};

// The numbers of a line, in order (tokens split at whitespace, run-together fields apart).
inline std::vector<NumberPlace> numbers_on(const std::string& line, std::size_t index) {
  std::vector<NumberPlace> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) {
      if (auto numbers = read_numbers(std::string_view(line).substr(i, j - i))) {
        std::size_t at = i;
        for (const NumberText& n : *numbers) {
          out.push_back({index, at, n.text});
          at += n.text.size();
        }
      }
    }
    i = j;
  }
  return out;
}

// The number with its first digit changed (9 -> 1, else d -> d+1): never within tolerance.
inline std::string first_digit_changed(const std::string& text) {
  std::string t = text;
  for (char& c : t)
    if (c >= '0' && c <= '9') {
      c = c == '9' ? '1' : static_cast<char>(c + 1);
      break;
    }
  return t;
}

}  // namespace dynalist::archive::testing
