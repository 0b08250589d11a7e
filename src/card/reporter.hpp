// Reporter: the diag::Sink with the deck at hand, so that every diagnostic about a card
// carries the card image (the printed form shows the card and a caret under the column).
#pragma once

#include <optional>
#include <string>

#include "card/card.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::card {

class Reporter {
 public:
  // deck may be null (tests of the grammar or the builder without a deck file).
  Reporter(diag::Sink& sink, const CardDeck* deck) : sink_(sink), deck_(deck) {}

  void report(diag::Severity s, diag::SourceRef where, std::string message);
  void error(diag::SourceRef where, std::string message) {
    report(diag::Severity::error, std::move(where), std::move(message));
  }
  void warning(diag::SourceRef where, std::string message) {
    report(diag::Severity::warning, std::move(where), std::move(message));
  }
  void note(diag::SourceRef where, std::string message) {
    report(diag::Severity::note, std::move(where), std::move(message));
  }
  // An error with a hint ("did you mean NTYPE?") and the repair it proposes, if any.
  void error(diag::SourceRef where, std::string message, std::string hint,
             std::optional<diag::FixIt> fixit);
  // The index in the sink of the diagnostic reported last (for a later set_hint).
  std::size_t last_index() const { return sink_.last_index(); }
  // Routine information, printed with --verbose only (diag::Sink::remark).
  void remark(diag::SourceRef where, std::string message) {
    if (!sink_.quiet()) note(std::move(where), std::move(message));
  }

  diag::Sink& sink() { return sink_; }
  const CardDeck* deck() const { return deck_; }
  std::string file() const { return deck_ ? deck_->file : std::string(); }

 private:
  diag::Sink& sink_;
  const CardDeck* deck_;
};

}  // namespace dynalist::card
