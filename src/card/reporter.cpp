#include "card/reporter.hpp"

namespace dynalist::card {

void Reporter::report(diag::Severity s, diag::SourceRef where, std::string message) {
  std::string image;
  if (deck_ && where.card > 0) image = deck_->image_of(where.card);
  sink_.report(s, std::move(where), std::move(message), std::move(image));
}

}  // namespace dynalist::card
