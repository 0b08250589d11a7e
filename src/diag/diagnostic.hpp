// Diagnostics: every message the reader, the grammar, the model builder or a segment
// gives about the user's input, with the place it names (file, card, column).
#pragma once

#include <cstddef>
#include <iosfwd>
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

// Collects diagnostics in order. After `limit` errors it stops accepting errors and
// throws InputError so a hopeless deck does not print thousands of lines.
class Sink {
 public:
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

  // Gives the diagnostic at `index` of all() a hint (replacing any it had): a later layer
  // that knows more (the variable's type, its dimensions) than the one that found the error.
  void set_hint(std::size_t index, std::string hint, std::optional<FixIt> fixit);

  std::size_t size() const { return items_.size(); }
  std::size_t error_count() const { return errors_; }
  bool has_errors() const { return errors_ > 0; }
  const std::vector<Diagnostic>& all() const { return items_; }
  // Throws InputError if any error was reported.
  void throw_if_errors() const;

 private:
  std::size_t limit_;
  std::size_t errors_ = 0;
  std::vector<Diagnostic> items_;
};

// "FILE:CARD:COLUMN: error: message; hint", then the card image, a caret under the column
// and, for a fix-it on that card, the repaired text under the caret (clang style).
std::string format(const Diagnostic& d);
void print(std::ostream& os, const std::vector<Diagnostic>& all);

}  // namespace dynalist::diag
