// Diagnostics: every message the reader, the grammar, the model builder or a segment
// gives about the user's input, with the place it names (file, card, column).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dynalist::diag {

// A place in the input. card and column are 1-based; 0 means "not known / whole file".
// For JSON input, json_path holds the JSON pointer of the offending value instead.
struct SourceRef {
  std::string file;
  int card = 0;
  int column = 0;
  std::string json_path;
};

enum class Severity { note, warning, error };

// The one sensible repair of a card that a hint offers (clang's fix-it): old_text, which
// starts at where.column of card where.card, becomes new_text. An empty old_text inserts
// new_text before that column. `dynalist fix` applies these; `run` only shows them.
struct FixIt {
  SourceRef where;
  std::string old_text;
  std::string new_text;
};

struct Diagnostic {
  Severity severity = Severity::error;
  SourceRef where;
  std::string message;
  std::string card_image;  // the card as read (80 columns, trailing blanks trimmed), may be empty
  std::string hint{};      // "did you mean NTYPE?", printed after the message
  std::optional<FixIt> fixit{};  // the repair the hint proposes, when there is exactly one
};

// Thrown when a job must stop because of its input (exit status 2). The diagnostics
// themselves are in the Sink; this only unwinds.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Collects diagnostics in order, within limits, so that a hopeless deck does not print thousands
// of lines:
// - after `limit` errors the sink is full: it says so in a note ("stopping after 50 errors")
//   and from then on keeps nothing more (it still counts the errors). Readers may go on;
//   whoever decides whether the job runs checks has_errors() or limit_reached().
// - at most kWarningsOfAKind warnings of one kind (the same message but for its numbers) and
//   `limit` warnings in all are kept; a note after the last one kept says how many more like
//   it there were.
// - a remark (routine information: the character set the auto-detection chose for an 029 deck)
//   is a note kept only when the sink is not quiet (the command line's --verbose).
class Sink {
 public:
  static constexpr std::size_t kWarningsOfAKind = 10;

  explicit Sink(std::size_t limit = 50) : limit_(limit) {}

  void report(Severity s, SourceRef where, std::string message, std::string card_image = {});
  // A diagnostic with its hint (and fix-it) already attached.
  void report(Diagnostic d);
  void error(SourceRef where, std::string message, std::string card_image = {}) {
    report(Severity::error, std::move(where), std::move(message), std::move(card_image));
  }
  void warning(SourceRef where, std::string message, std::string card_image = {}) {
    report(Severity::warning, std::move(where), std::move(message), std::move(card_image));
  }
  void note(SourceRef where, std::string message, std::string card_image = {}) {
    report(Severity::note, std::move(where), std::move(message), std::move(card_image));
  }
  void remark(SourceRef where, std::string message, std::string card_image = {}) {
    if (!quiet_) note(std::move(where), std::move(message), std::move(card_image));
  }

  // Gives the diagnostic at `index` of all() a hint (replacing any it had): a later layer
  // that knows more (the variable's type, its dimensions) than the one that found the error.
  void set_hint(std::size_t index, std::string hint, std::optional<FixIt> fixit);

  std::size_t size() const { return items_.size(); }
  // The index in all() of the diagnostic reported last, SIZE_MAX when the limits dropped it.
  // (A later "and N more like this" note inserted before it moves it on by one.)
  std::size_t last_index() const { return last_index_; }

  // Quiet: remarks are dropped (the default keeps them).
  void set_quiet(bool quiet) { quiet_ = quiet; }
  bool quiet() const { return quiet_; }

  // Every error reported, kept or not.
  std::size_t error_count() const { return errors_; }
  bool has_errors() const { return errors_ > 0; }
  // The error limit was reached: nothing more is kept.
  bool limit_reached() const { return errors_ >= limit_; }
  const std::vector<Diagnostic>& all() const;
  // Throws InputError if any error was reported.
  void throw_if_errors() const;

 private:
  // The warnings of one kind: how many were kept, and the note counting those that were not.
  struct WarningKind {
    std::size_t kept = 0;
    std::size_t last_kept = 0;  // index in items_
    std::size_t hidden = 0;
    std::size_t note = SIZE_MAX;  // index in items_ of the "and N more" note
  };
  void hide_warning(WarningKind& kind);
  void insert_item(std::size_t at, Diagnostic d);

  std::size_t limit_;
  std::size_t errors_ = 0;
  std::size_t warnings_kept_ = 0;
  std::size_t warnings_hidden_ = 0;     // beyond `limit` warnings in all
  std::size_t hidden_note_ = SIZE_MAX;  // index in items_ of their note
  bool quiet_ = false;
  std::size_t last_index_ = SIZE_MAX;
  std::map<std::string, WarningKind> warning_kinds_;
  // The "and N more" notes' counts are written into them when all() is read.
  mutable std::vector<Diagnostic> items_;
  mutable bool notes_stale_ = false;
};

// "FILE:CARD:COLUMN: error: message; hint", then the card image, a caret under the column
// and, for a fix-it on that card, the repaired text under the caret (clang style).
std::string format(const Diagnostic& d);
void print(std::ostream& os, const std::vector<Diagnostic>& all);

}  // namespace dynalist::diag
