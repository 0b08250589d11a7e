// Reporter: diagnostics about a card, with the card image attached.
#include "card/reporter.hpp"

namespace dynalist::card {

void Reporter::report(diag::Severity s, diag::SourceRef where, std::string message) {
  std::string image;
  if (deck_ && where.card > 0) image = deck_->image_of(where.card);
  sink_.report(s, std::move(where), std::move(message), std::move(image));
}

void Reporter::error(diag::SourceRef where, std::string message, std::string hint,
                     std::optional<diag::FixIt> fixit) {
  diag::Diagnostic d{diag::Severity::error, std::move(where), std::move(message), {}};
  if (deck_ && d.where.card > 0) d.card_image = deck_->image_of(d.where.card);
  d.hint = std::move(hint);
  d.fixit = std::move(fixit);
  sink_.report(std::move(d));
}

}  // namespace dynalist::card
