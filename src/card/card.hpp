// Card images: what the card reader makes of a deck file, one Card per line, each with
// its card number (1-based line number) and what kind of card it is.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynalist::card {

inline constexpr int kCardColumns = 80;

enum class CardKind {
  control,             // a control card (column 1 on), ahead of the first 7/8/9
  data,                // a DYNALIST card: title card and NAMELIST input (column 2 on)
  end_of_record,       // 7/8/9
  end_of_file,         // 6/7/9
  end_of_information,  // 6/7/8/9
  ignored,             // after the DYNALIST record or after 6/7/8/9: read, not used
};

enum class Charset { auto_detect, c026, c029 };

struct Card {
  int number = 0;  // line number in the deck file
  CardKind kind = CardKind::data;
  // Control and data cards: exactly 80 columns, blank filled, folded to upper case and
  // translated to the 026 characters when the deck was punched on an 026.
  // Separators: the text form as it was written (trailing blanks trimmed).
  std::string image;

  bool is_separator() const {
    return kind == CardKind::end_of_record || kind == CardKind::end_of_file ||
           kind == CardKind::end_of_information;
  }
  // Column c (1-based) of the image.
  char column(int c) const { return image[static_cast<std::size_t>(c - 1)]; }
};

struct CardDeck {
  std::string file;
  std::vector<Card> cards;
  Charset charset = Charset::c029;      // the character set the deck was read in (never auto)
  bool had_separators = false;          // a 7/8/9 ended the control cards
  bool had_end_of_information = false;  // a 6/7/8/9 was punched (else it was implied)

  // The card with that number, or nullptr.
  const Card* find(int number) const;
  // The card as the diagnostics print it: trailing blanks trimmed; empty if unknown.
  std::string image_of(int number) const;
  // The DYNALIST cards (title card first), in order.
  std::vector<const Card*> data_cards() const;
  std::vector<const Card*> control_cards() const;
};

// Trailing blanks removed.
std::string_view trim_right(std::string_view s);

}  // namespace dynalist::card
