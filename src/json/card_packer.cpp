// CardPacker: NAMELIST text broken into 80-column cards after commas.
#include "json/card_packer.hpp"

#include <stdexcept>

namespace dynalist::json {

void CardPacker::card(std::string text) {
  if (text.size() > kColumns) throw std::invalid_argument("card longer than 80 columns: " + text);
  cards_.push_back(std::move(text));
  open_ = false;
}

void CardPacker::new_line() {
  open_ = false;
}

void CardPacker::piece(const std::string& text) {
  if (text.size() + 1 > kColumns) throw std::invalid_argument("item too long for a card: " + text);
  if (!open_ || cards_.back().size() + text.size() > kColumns) {
    cards_.push_back(" ");  // column 1 stays blank: DYNALIST cards start in column 2
    open_ = true;
  }
  cards_.back() += text;
}

std::string CardPacker::text() const {
  std::string out;
  for (const auto& c : cards_) out += c + "\n";
  return out;
}

}  // namespace dynalist::json
