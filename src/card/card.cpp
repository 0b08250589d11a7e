// Card: the kinds of card the reader tells apart, and each card's image as read.
#include "card/card.hpp"

namespace dynalist::card {

std::string_view trim_right(std::string_view s) {
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

const Card* CardDeck::find(int number) const {
  // Card numbers are line numbers, so card n is at index n-1.
  if (number < 1 || static_cast<std::size_t>(number) > cards.size()) return nullptr;
  const Card& c = cards[static_cast<std::size_t>(number - 1)];
  return c.number == number ? &c : nullptr;
}

std::string CardDeck::image_of(int number) const {
  const Card* c = find(number);
  return c ? std::string(trim_right(c->image)) : std::string();
}

std::vector<const Card*> CardDeck::data_cards() const {
  std::vector<const Card*> out;
  for (const auto& c : cards)
    if (c.kind == CardKind::data) out.push_back(&c);
  return out;
}

std::vector<const Card*> CardDeck::control_cards() const {
  std::vector<const Card*> out;
  for (const auto& c : cards)
    if (c.kind == CardKind::control) out.push_back(&c);
  return out;
}

}  // namespace dynalist::card
