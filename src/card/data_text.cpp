// DataText: columns 2-80 of the DYNALIST cards as one text, and its positions back to card
// and column.
#include "card/data_text.hpp"

namespace dynalist::card {

DataText::DataText(std::string file, const std::vector<const Card*>& cards)
    : file_(std::move(file)) {
  text_.reserve(cards.size() * kPerCard);
  numbers_.reserve(cards.size());
  for (const Card* c : cards) {
    text_.append(c->image, 1, static_cast<std::size_t>(kCardColumns - 1));
    text_.push_back('\n');
    numbers_.push_back(c->number);
  }
}

diag::SourceRef DataText::locate(std::size_t offset) const {
  if (numbers_.empty()) return {file_, 0, 0, {}};
  std::size_t index = offset / kPerCard;
  std::size_t within = offset % kPerCard;
  if (index >= numbers_.size()) {  // the end of the text: after the last card
    index = numbers_.size() - 1;
    within = kPerCard - 1;
  }
  return {file_, numbers_[index], static_cast<int>(within) + 2, {}};
}

int DataText::card_number_at(std::size_t offset) const {
  if (numbers_.empty()) return 0;
  std::size_t index = offset / kPerCard;
  if (index >= numbers_.size()) index = numbers_.size() - 1;
  return numbers_[index];
}

}  // namespace dynalist::card
