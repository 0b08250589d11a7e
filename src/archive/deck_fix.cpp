// Applying fix-its to a deck file. A fix-it names a card image's column; the file's line
// may differ from the image (a byte-order mark on the first line, tabs the reader expands,
// lower case it folds, 026 characters it translates), so each fix-it is mapped back to the
// line's bytes and applied only where those bytes read as the fix-it's old text.
#include "archive/deck_fix.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <tuple>

#include "card/charset.hpp"
#include "deck/read.hpp"

namespace dynalist::archive {

namespace {

constexpr int kMaxRounds = 16;
constexpr std::string_view kBom = "\xEF\xBB\xBF";

struct Line {
  std::string body;
  std::string end;  // "\n", "\r\n" or "" (the last line)
};

std::vector<Line> lines_of(const std::string& bytes) {
  std::vector<Line> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t nl = bytes.find('\n', pos);
    Line l;
    if (nl == std::string::npos) {
      l.body = bytes.substr(pos);
      pos = bytes.size();
    } else {
      l.body = bytes.substr(pos, nl - pos);
      l.end = "\n";
      pos = nl + 1;
    }
    if (!l.body.empty() && l.body.back() == '\r') {
      l.body.pop_back();
      l.end = "\r" + l.end;
    }
    out.push_back(std::move(l));
  }
  return out;
}

std::string joined(const std::vector<Line>& lines) {
  std::string out;
  for (const Line& l : lines) out += l.body + l.end;
  return out;
}

char folded(char c) {
  return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}

// The 029 character with the holes of the 026 character c (what an 026 deck's file holds).
char as_punched_on_026(char c) {
  for (const card::PunchPair& p : card::kDifferingPunches)
    if (p.c026 == c) return p.c029;
  return c;
}

class Editor {
 public:
  Editor(std::string bytes, const card::ReadOptions& options, card::Charset charset)
      : lines_(lines_of(bytes)), options_(options), charset_(charset) {}

  // Applies f if the line holds its old text where it says; false if not (or if the
  // card would then run past column 80).
  bool apply(const diag::FixIt& f) {
    if (f.where.card < 1 || static_cast<std::size_t>(f.where.card) > lines_.size()) return false;
    std::string& body = lines_[static_cast<std::size_t>(f.where.card - 1)].body;
    const std::size_t start = f.where.card == 1 && body.starts_with(kBom) ? kBom.size() : 0;
    const bool tabs = body.find('\t') != std::string::npos;
    if (tabs && (!options_.expand_tabs || f.old_text.size() != f.new_text.size())) return false;
    const auto at = byte_of(body, start, f.where.column);
    if (!at) return false;
    for (std::size_t k = 0; k < f.old_text.size(); ++k) {
      if (*at + k >= body.size()) {  // past the line's end the card is blank
        if (f.old_text[k] != ' ') return false;
        continue;
      }
      if (body[*at + k] == '\t' || image_char(body[*at + k]) != f.old_text[k]) return false;
    }
    std::string replacement = f.new_text;
    if (charset_ == card::Charset::c026)
      for (char& c : replacement) c = as_punched_on_026(c);
    std::string changed = body;
    if (changed.size() < *at + f.old_text.size()) changed.resize(*at + f.old_text.size(), ' ');
    changed.replace(*at, f.old_text.size(), replacement);
    std::size_t used = changed.size();
    while (used > start && changed[used - 1] == ' ') --used;
    if (!tabs && used - start > static_cast<std::size_t>(card::kCardColumns)) return false;
    body = std::move(changed);
    return true;
  }

  std::string bytes() const { return joined(lines_); }

 private:
  char image_char(char raw) const {
    const char c = folded(raw);
    return charset_ == card::Charset::c026 ? card::from_026_read_as_029(c) : c;
  }

  // The byte of a card column; with expanded tabs, as the reader expands them.
  std::optional<std::size_t> byte_of(const std::string& body, std::size_t start, int column) const {
    if (column < 1) return std::nullopt;
    if (!options_.expand_tabs) return start + static_cast<std::size_t>(column - 1);
    std::size_t width = 0;
    for (std::size_t i = start; i < body.size(); ++i) {
      if (static_cast<int>(width) + 1 == column) return i;
      if (body[i] == '\t') {
        do ++width;
        while (width % 8 != 0);
      } else {
        ++width;
      }
      if (static_cast<int>(width) + 1 > column) return std::nullopt;  // inside a tab
    }
    return body.size() + static_cast<std::size_t>(column - 1) - width;  // past the end: blanks
  }

  std::vector<Line> lines_;
  const card::ReadOptions& options_;
  card::Charset charset_;
};

using Key = std::tuple<int, int, std::string, std::string>;
Key key_of(const diag::FixIt& f) {
  return {f.where.card, f.where.column, f.old_text, f.new_text};
}

// The fix-its of a read, one of each; fix-its that overlap on a card and disagree are
// left out (neither is unambiguous then).
std::vector<diag::FixIt> fixits_of(const std::vector<diag::Diagnostic>& all,
                                   const std::string& path) {
  std::vector<diag::FixIt> out;
  std::set<Key> seen;
  for (const diag::Diagnostic& d : all) {
    if (d.severity != diag::Severity::error || !d.fixit || d.fixit->where.file != path) continue;
    if (seen.insert(key_of(*d.fixit)).second) out.push_back(*d.fixit);
  }
  std::sort(out.begin(), out.end(), [](const diag::FixIt& a, const diag::FixIt& b) {
    return std::tie(a.where.card, a.where.column) < std::tie(b.where.card, b.where.column);
  });
  std::vector<bool> drop(out.size(), false);
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    const diag::FixIt& a = out[i];
    const diag::FixIt& b = out[i + 1];
    const int a_end =
        a.where.column + static_cast<int>(std::max<std::size_t>(a.old_text.size(), 1));
    if (a.where.card == b.where.card && b.where.column < a_end) drop[i] = drop[i + 1] = true;
  }
  std::vector<diag::FixIt> kept;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!drop[i]) kept.push_back(out[i]);
  return kept;
}

std::vector<diag::Diagnostic> read_all(const std::string& path, const std::string& bytes,
                                       const card::ReadOptions& options, diag::Sink& sink) {
  try {
    deck::read_deck(path, bytes, options, sink);
  } catch (const diag::InputError&) {
    // the errors are in the sink
  }
  return sink.all();
}

}  // namespace

FixResult fix_deck(const std::string& path, std::string bytes, const card::ReadOptions& options) {
  FixResult result;
  std::set<Key> done;
  for (int round = 0; round < kMaxRounds; ++round) {
    diag::Sink sink(1000);  // a round collects the fix-its of more errors than run shows
    const std::vector<diag::Diagnostic> all = read_all(path, bytes, options, sink);
    diag::Sink scratch(SIZE_MAX);
    const card::Charset charset = card::read_cards(path, bytes, options, scratch).charset;
    Editor editor(bytes, options, charset);
    std::vector<diag::FixIt> fixits = fixits_of(all, path);
    // Right to left on each card, so that a repair that changes a card's length leaves the
    // columns of the others where their fix-its say.
    std::stable_sort(fixits.begin(), fixits.end(), [](const diag::FixIt& a, const diag::FixIt& b) {
      return std::tie(a.where.card, b.where.column) < std::tie(b.where.card, a.where.column);
    });
    std::vector<diag::FixIt> applied;
    for (const diag::FixIt& f : fixits) {
      const Key undo{f.where.card, f.where.column, f.new_text, f.old_text};
      if (done.count(undo) || done.count(key_of(f))) continue;
      if (!editor.apply(f)) continue;
      done.insert(key_of(f));
      applied.push_back(f);
    }
    if (applied.empty()) break;
    std::stable_sort(
        applied.begin(), applied.end(), [](const diag::FixIt& a, const diag::FixIt& b) {
          return std::tie(a.where.card, a.where.column) < std::tie(b.where.card, b.where.column);
        });  // card and column order, for the report
    result.applied.insert(result.applied.end(), applied.begin(), applied.end());
    bytes = editor.bytes();
  }
  diag::Sink sink;
  result.diagnostics = read_all(path, bytes, options, sink);
  result.clean = !sink.has_errors();
  result.bytes = std::move(bytes);
  return result;
}

}  // namespace dynalist::archive
