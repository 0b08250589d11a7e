// Packs NAMELIST text into cards: column 1 blank, at most 80 columns, a card broken only
// after a comma (between items or between the values of a list).
#pragma once

#include <string>
#include <vector>

namespace dynalist::json {

class CardPacker {
 public:
  static constexpr std::size_t kColumns = 80;

  // A card of its own, as given (control cards, separators, group openers).
  void card(std::string text);
  // Starts a new logical line: what follows goes on a fresh card.
  void new_line();
  // Appends one piece ending in a comma ("NJ=4," or "STIFF(1,2)=-6E6," or "3E7,"),
  // on the current card if it fits, else on the next.
  void piece(const std::string& text);

  std::string text() const;  // every card, LF-terminated

 private:
  std::vector<std::string> cards_;
  bool open_ = false;  // the last card accepts more pieces
};

}  // namespace dynalist::json
