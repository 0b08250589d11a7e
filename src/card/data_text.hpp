// The text the NAMELIST grammar reads, and the way back from a position in it to the card
// and column it came from. The text is columns 2-80 of every DYNALIST card after the
// title card, each card followed by a '\n' (so a value list may continue on the next
// card, and "the rest of the card" ends at the '\n'). Every card contributes exactly
// 80 characters, so offset -> (card, column) is a division, O(1) and linear to build.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "card/card.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::card {

class DataText {
 public:
  static constexpr std::size_t kPerCard = kCardColumns;  // 79 columns + '\n'

  DataText() = default;
  // The given cards in order (normally CardDeck::data_cards() without the title card).
  DataText(std::string file, const std::vector<const Card*>& cards);

  std::string_view text() const { return text_; }
  // Card and column of the character at offset (offset == size(): after the last card).
  // The '\n' after a card maps to its column 81.
  diag::SourceRef locate(std::size_t offset) const;
  int card_number_at(std::size_t offset) const;
  std::size_t offset_of_card(std::size_t index) const { return index * kPerCard; }
  std::size_t card_count() const { return numbers_.size(); }

 private:
  std::string file_;
  std::string text_;
  std::vector<int> numbers_;  // card number of each 80-character slice
};

}  // namespace dynalist::card
