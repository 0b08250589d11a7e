// Card reader. Two passes: first every line becomes a card image (length, tab, byte and
// case rules; separators recognised on the raw text); then the cards are classified
// (control cards, the DYNALIST record, what follows) and the character set is applied
// to the whole deck at once, so the two sets are never mixed.
// What modern files add around the cards is taken off first, each with a note: a UTF-8
// byte-order mark before the first card, a DOS end-of-file byte (0x1A) after the last one,
// and blanks past column 80 (no holes: the card is read; anything else there is an error).
#include "card/reader.hpp"

#include <cstdio>

#include "card/charset.hpp"
#include "card/reporter.hpp"

namespace dynalist::card {

namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'a' && x <= 'z') x = static_cast<char>(x - 'a' + 'A');
    if (y >= 'a' && y <= 'z') y = static_cast<char>(y - 'a' + 'A');
    if (x != y) return false;
  }
  return true;
}

std::string hex_byte(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(b));
  return buf;
}

// Tabs to the next column stop at a multiple of 8 (columns 9, 17, 25, ...).
std::string expand_tabs(std::string_view line) {
  std::string out;
  out.reserve(line.size() + 16);
  for (char c : line) {
    if (c == '\t') {
      do out.push_back(' ');
      while (out.size() % 8 != 0);
    } else {
      out.push_back(c);
    }
  }
  return out;
}

class Reader {
 public:
  Reader(const std::string& file, const ReadOptions& options, diag::Sink& sink)
      : options_(options), report_(sink, &deck_) {
    deck_.file = file;
  }

  CardDeck run(std::string_view bytes) {
    split_into_cards(bytes);
    classify();
    choose_charset();
    check_column_one();
    return std::move(deck_);
  }

 private:
  diag::SourceRef at(int card, int column = 0) const { return {deck_.file, card, column, {}}; }

  void split_into_cards(std::string_view bytes) {
    const bool bom = bytes.substr(0, kUtf8Bom.size()) == kUtf8Bom;
    if (bom) bytes.remove_prefix(kUtf8Bom.size());
    const bool dos_eof = strip_dos_end_of_file(bytes);
    int number = 0;
    std::size_t pos = 0;
    while (pos < bytes.size()) {
      std::size_t end = bytes.find('\n', pos);
      std::string_view line =
          bytes.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
      pos = end == std::string_view::npos ? bytes.size() : end + 1;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
      add_card(++number, line);
    }
    if (bom)
      report_.note(at(1),
                   "a UTF-8 byte-order mark before the first card is skipped (it is "
                   "no card data)");
    if (dos_eof)
      report_.note(at(number), "a DOS end-of-file byte (0x1A) after the last card is ignored");
  }

  static constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

  // A 0x1A as the file's last byte (a line end may follow it): DOS text files end so.
  static bool strip_dos_end_of_file(std::string_view& bytes) {
    std::string_view rest = bytes;
    while (!rest.empty() && (rest.back() == '\n' || rest.back() == '\r')) rest.remove_suffix(1);
    if (rest.empty() || rest.back() != '\x1A') return false;
    rest.remove_suffix(1);
    bytes = rest;
    return true;
  }

  struct Pending {
    diag::Severity severity;
    int column;
    std::string message;
  };

  // The card goes into the deck first, so that its diagnostics can show its image.
  void add_card(int number, std::string_view raw) {
    std::vector<Pending> pending;
    deck_.cards.push_back(make_card(number, raw, pending));
    for (auto& p : pending) report_.report(p.severity, at(number, p.column), std::move(p.message));
  }

  Card make_card(int number, std::string_view raw, std::vector<Pending>& pending) {
    Card card;
    card.number = number;
    card.kind = separator_kind(trim_right(raw));
    if (card.kind != CardKind::data) {
      card.image = std::string(trim_right(raw));
      return card;
    }
    std::string text = options_.expand_tabs ? expand_tabs(raw) : std::string(raw);
    int bad_bytes = 0;
    std::size_t bad_index = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto b = static_cast<unsigned char>(text[i]);
      const int column = static_cast<int>(i) + 1;
      if (b == '\t') {
        pending.push_back({diag::Severity::error, column,
                           "tab character in column " + std::to_string(column) +
                               "; cards have no tabs (--expand-tabs expands them to "
                               "multiple-of-8 column stops)"});
        text[i] = ' ';
      } else if (b < 0x20 || b > 0x7E) {
        // One error per card: a UTF-8 or binary line would otherwise give dozens.
        if (bad_bytes++ == 0) {
          bad_index = pending.size();
          pending.push_back({diag::Severity::error, column,
                             "byte " + hex_byte(b) + " in column " + std::to_string(column) +
                                 " is not printable ASCII"});
        }
        text[i] = ' ';
      } else if (b >= 'a' && b <= 'z') {
        if (!warned_lower_case_) {
          warned_lower_case_ = true;
          pending.push_back({diag::Severity::warning, column,
                             "lower case letters folded to upper case (the 026 keypunch and "
                             "CDC display code have none); said once per deck"});
        }
        text[i] = static_cast<char>(b - 'a' + 'A');
      }
    }
    if (bad_bytes > 1) {
      pending[bad_index].message +=
          " (and " + std::to_string(bad_bytes - 1) + " more on this card)";
    }
    if (text.size() > static_cast<std::size_t>(kCardColumns)) {
      const std::size_t punched = trim_right(text).size();
      if (punched <= static_cast<std::size_t>(kCardColumns)) {
        if (!noted_blanks_past_80_) {
          noted_blanks_past_80_ = true;
          pending.push_back({diag::Severity::note, kCardColumns + 1,
                             "blanks past column 80 ignored (a card has 80 columns, and a blank "
                             "is no hole); said once per deck"});
        }
      } else {
        pending.push_back({diag::Severity::error, kCardColumns + 1,
                           "card " + std::to_string(number) + " is " + std::to_string(punched) +
                               " columns long; a card has 80 columns (nothing is dropped "
                               "silently)"});
      }
      text.resize(kCardColumns);
    }
    text.resize(kCardColumns, ' ');
    card.image = std::move(text);
    return card;
  }

  // Control cards until the first 7/8/9; then the DYNALIST record until the next
  // separator; anything after that record (or after 6/7/8/9) is read but ignored.
  void classify() {
    bool has_control_cards = false;
    for (const auto& c : deck_.cards) {
      if (c.kind == CardKind::end_of_record) {
        has_control_cards = true;
        break;
      }
      if (c.kind == CardKind::end_of_information || c.kind == CardKind::end_of_file) break;
    }
    deck_.had_separators = has_control_cards;
    enum class Phase {
      control,
      record,
      after_record,
      done
    } phase = has_control_cards ? Phase::control : Phase::record;
    bool warned_after_record = false, warned_after_end = false;
    for (auto& c : deck_.cards) {
      switch (phase) {
        case Phase::control:
          if (c.kind == CardKind::end_of_record)
            phase = Phase::record;
          else if (c.kind == CardKind::data)
            c.kind = CardKind::control;
          break;
        case Phase::record:
          if (c.kind == CardKind::end_of_record || c.kind == CardKind::end_of_file)
            phase = Phase::after_record;
          else if (c.kind == CardKind::end_of_information) {
            phase = Phase::done;
            deck_.had_end_of_information = true;
          }
          break;
        case Phase::after_record:
          if (c.kind == CardKind::end_of_information) {
            phase = Phase::done;
            deck_.had_end_of_information = true;
          } else if (c.kind == CardKind::data) {
            c.kind = CardKind::ignored;
            if (!warned_after_record) {
              warned_after_record = true;
              report_.warning(at(c.number),
                              "cards after the end of the DYNALIST input record "
                              "are not read by DYNALIST; ignored");
            }
          }
          break;
        case Phase::done:
          if (!warned_after_end) {
            warned_after_end = true;
            report_.warning(at(c.number),
                            "cards after the 6/7/8/9 (end of information) card "
                            "are ignored");
          }
          c.kind = CardKind::ignored;
          break;
      }
    }
    if (!deck_.had_end_of_information) {
      const int last = deck_.cards.empty() ? 0 : deck_.cards.back().number;
      report_.note(at(last),
                   "the deck has no 6/7/8/9 card; end of information implied after "
                   "its last card, as a card reader would");
    }
  }

  void choose_charset() {
    std::size_t hashes = 0, equals = 0;
    for (const auto& c : deck_.cards) {
      if (c.kind != CardKind::data) continue;
      for (char ch : c.image) {
        hashes += ch == '#';
        equals += ch == '=';
      }
    }
    Charset chosen = options_.charset;
    if (chosen == Charset::auto_detect) {
      chosen = detect_charset(hashes, equals);
      if (chosen == Charset::c026) {
        report_.note(at(0), std::string("character set: ") + charset_name(chosen) +
                                " (auto: the DYNALIST cards have '#' and no '=', an 026 deck "
                                "read as 029 text)");
      } else {  // the usual case: said only when asked (--verbose)
        report_.remark(at(0), std::string("character set: ") + charset_name(chosen) +
                                  " (auto: the DYNALIST cards read as 029 text)");
      }
    } else if (chosen == Charset::c029 && detect_charset(hashes, equals) == Charset::c026) {
      report_.warning(at(0),
                      "the DYNALIST cards have '#' and no '=': the deck looks punched on "
                      "an 026 keypunch (try --charset 026)");
    }
    deck_.charset = chosen;
    if (chosen != Charset::c026) return;
    for (auto& c : deck_.cards) {
      if (c.kind != CardKind::control && c.kind != CardKind::data) continue;
      for (char& ch : c.image) ch = from_026_read_as_029(ch);
    }
  }

  void check_column_one() {
    // A deck whose every DYNALIST card has column 1 punched was keyed one column to the
    // left: one error says so, rather than one message per card.
    std::size_t data = 0, punched = 0;
    int first_punched = 0;
    for (const auto& c : deck_.cards) {
      if (c.kind != CardKind::data) continue;
      ++data;
      if (c.column(1) != ' ') {
        ++punched;
        if (first_punched == 0) first_punched = c.number;
      }
    }
    if (data >= 2 && punched == data) {
      report_.error(at(first_punched, 1),
                    "all " + std::to_string(data) +
                        " DYNALIST cards start in column 1: the deck is shifted "
                        "one column to the left; DYNALIST cards start in column 2 "
                        "and column 1 is not read");
      return;
    }
    for (const auto& c : deck_.cards) {
      if (c.kind != CardKind::data) continue;
      const char first = c.column(1);
      if (first == '$') {
        report_.error(at(c.number, 1), "card " + std::to_string(c.number) +
                                           ": '$' in column 1; DYNALIST cards start in column 2");
      } else if (first != ' ') {
        report_.warning(at(c.number, 1),
                        "card " + std::to_string(c.number) + ": column 1 is not blank ('" +
                            std::string(1, first) +
                            "'); DYNALIST cards start in column 2 and column 1 is not read");
      }
    }
  }

  const ReadOptions& options_;
  CardDeck deck_;
  Reporter report_;
  bool warned_lower_case_ = false;
  bool noted_blanks_past_80_ = false;
};

}  // namespace

CardKind separator_kind(std::string_view line) {
  if (line == "7/8/9" || line == "~" || iequals(line, "~eor")) return CardKind::end_of_record;
  if (line == "6/7/9" || iequals(line, "~eof")) return CardKind::end_of_file;
  if (line == "6/7/8/9" || line == "}" || iequals(line, "~eoi"))
    return CardKind::end_of_information;
  return CardKind::data;
}

Charset detect_charset(std::size_t hashes, std::size_t equals) {
  return hashes > 0 && equals == 0 ? Charset::c026 : Charset::c029;
}

const char* charset_name(Charset c) {
  switch (c) {
    case Charset::auto_detect:
      return "auto";
    case Charset::c026:
      return "026";
    case Charset::c029:
      return "029";
  }
  return "029";
}

CardDeck read_cards(const std::string& file, std::string_view bytes, const ReadOptions& options,
                    diag::Sink& sink) {
  return Reader(file, options, sink).run(bytes);
}

}  // namespace dynalist::card
