// The parse driver. The X3 grammar reads one item at a time; this loop recognises the
// group heads ($NAME) and ends ($, the rest of the card ignored), reports each error with
// its card and column and then recovers at the next item or group, so that all the
// errors of a deck are reported in one run (up to the Sink's limit).
#include "namelist/parse.hpp"

#include <charconv>

#include "namelist/grammar.hpp"

namespace dynalist::namelist {

bool is_group_name(std::string_view name) {
  for (const char* g : kGroupNames)
    if (name == g) return true;
  return false;
}

namespace {

bool is_letter(char c) {
  return c >= 'A' && c <= 'Z';
}
bool is_alnum(char c) {
  return is_letter(c) || (c >= '0' && c <= '9');
}

// Subscripts and repeat counts beyond this are refused here, so that no later arithmetic
// on them can overflow (the deck's real limits, deck/limits.hpp, are far smaller).
constexpr long long kMaxCount = 1000000000;

std::string group_list() {
  return "$START, $COMPO, $EDITT, $SYN";
}

class Driver {
 public:
  Driver(const card::DataText& text, card::Reporter& report)
      : dt_(text), text_(text.text()), handler_(text_.begin(), text_.end()), report_(report) {}

  std::vector<Group> run() {
    while (true) {
      skip_blanks();
      if (pos_ >= text_.size()) break;
      if (!open_ && !skipping_) {
        outside_group();
      } else if (text_[pos_] == '$') {
        group_end_or_next_head();
      } else if (skipping_) {
        skip_to_dollar();
      } else {
        one_item();
      }
    }
    if (open_) {
      report_.error(groups_.back().where, "group $" + groups_.back().name +
                                              " is not closed before the end of the deck "
                                              "(end it with '$' or $END)");
      groups_.back().last_card = dt_.card_number_at(text_.size());
    }
    return std::move(groups_);
  }

 private:
  diag::SourceRef at(std::size_t offset) const { return dt_.locate(offset); }

  void skip_blanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
  }
  void skip_rest_of_card() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  void skip_to_dollar() {
    const std::size_t d = text_.find('$', pos_);
    pos_ = d == std::string_view::npos ? text_.size() : d;
  }
  std::string_view name_at(std::size_t p) const {
    std::size_t q = p;
    if (q < text_.size() && is_letter(text_[q]))
      while (q < text_.size() && is_alnum(text_[q])) ++q;
    return text_.substr(p, q - p);
  }

  void outside_group() {
    const std::size_t start = pos_;
    if (text_[pos_] != '$') {
      report_.error(at(start), quoted(name_or_char(start)) +
                                   " outside a NAMELIST group (a group starts with " +
                                   group_list() + ")");
      skip_to_dollar();
      return;
    }
    const std::string_view nm = name_at(start + 1);
    if (nm.empty()) {
      report_.error(at(start), "'$' must be followed by a group name (" + group_list() + ")");
      skip_rest_of_card();
      return;
    }
    if (nm == "END") {
      report_.warning(at(start), "$END outside a group: no group to end; ignored");
      skip_rest_of_card();
      return;
    }
    pos_ = start + 1 + nm.size();
    if (!is_group_name(nm)) {
      report_.error(at(start), "unknown NAMELIST group $" + std::string(nm) + " (the groups are " +
                                   group_list() + ")");
      skipping_ = true;  // its items mean nothing: skip to its end
      return;
    }
    Group g;
    g.name = std::string(nm);
    g.where = at(start);
    g.first_card = g.where.card;
    groups_.push_back(std::move(g));
    open_ = true;
  }

  // At a '$' inside a group: the group's end, or (an error) the head of the next group.
  void group_end_or_next_head() {
    const std::string_view nm = name_at(pos_ + 1);
    if (is_group_name(nm)) {
      if (open_) {
        Group& g = groups_.back();
        report_.error(at(pos_), "group $" + g.name + " (card " + std::to_string(g.first_card) +
                                    ") is not closed before $" + std::string(nm) +
                                    " (end a group with '$' or $END)");
        g.last_card = dt_.card_number_at(pos_ == 0 ? 0 : pos_ - 1);
      }
      open_ = skipping_ = false;  // the '$' is read again as the next group's head
      return;
    }
    if (open_) {
      groups_.back().closed = true;
      groups_.back().last_card = dt_.card_number_at(pos_);
    }
    open_ = skipping_ = false;
    skip_rest_of_card();  // after the closing '$' the card is not read ($END works so)
  }

  std::string_view name_or_char(std::size_t p) const {
    std::string_view nm = name_at(p);
    return nm.empty() ? text_.substr(p, 1) : nm;
  }

  void one_item() {
    const std::size_t start = pos_;
    auto it = text_.begin() + static_cast<std::ptrdiff_t>(pos_);
    ast::Item parsed;
    const auto parser = x3::with<x3::error_handler_tag>(std::ref(handler_))[item()];
    const bool ok = x3::phrase_parse(it, text_.end(), parser, x3::ascii::space, parsed);
    if (!ok) {
      if (auto failure = handler_.take_failure()) {
        const std::size_t where = handler_.offset_of(failure->where);
        report_.error(at(where),
                      "syntax error: expected " + failure->expected + ", found " + describe(where));
      } else {
        report_.error(at(start),
                      "syntax error: expected NAME=value, NAME(i)=values or "
                      "NAME(i,j)=values, found " +
                          describe(start));
      }
      recover(start);
      return;
    }
    pos_ = static_cast<std::size_t>(it - text_.begin());
    groups_.back().items.push_back(convert(parsed, start));
    skip_blanks();
    if (pos_ < text_.size() && text_[pos_] == ',') {
      ++pos_;
    } else if (pos_ < text_.size() && text_[pos_] != '$') {
      report_.error(at(pos_), "expected ',' or '$' after the values of " + parsed.name +
                                  ", found " + describe(pos_));
      recover(pos_);
    }
  }

  std::string describe(std::size_t p) const {
    if (p >= text_.size()) return "the end of the deck";
    if (text_[p] == '\n') return "the end of the card";
    std::size_t q = p;
    while (q < text_.size() && q < p + 12 && text_[q] != ' ' && text_[q] != '\n' && text_[q] != ',')
      ++q;
    return quoted(text_.substr(p, std::max<std::size_t>(q - p, 1)));
  }

  // After an error: go on at the next item (a NAME= or NAME( after a delimiter) or at the
  // next '$' (the group's end or the next group), whichever comes first.
  void recover(std::size_t from) {
    std::size_t q = from + 1;
    for (; q < text_.size(); ++q) {
      const char c = text_[q];
      if (c == '$') break;
      const char before = text_[q - 1];
      if (is_letter(c) && (before == ',' || before == ' ' || before == '\n') && item_starts_at(q))
        break;
    }
    pos_ = q;
  }

  bool item_starts_at(std::size_t q) {
    auto it = text_.begin() + static_cast<std::ptrdiff_t>(q);
    const auto parser = x3::with<x3::error_handler_tag>(std::ref(handler_))[item_start()];
    return x3::phrase_parse(it, text_.end(), parser, x3::ascii::space);
  }

  Item convert(const ast::Item& parsed, std::size_t start) {
    Item out;
    out.name = parsed.name;
    out.where = at(start);
    for (const auto& s : parsed.subscripts) {
      Subscript sub;
      sub.where = at(handler_.offset_of(s));
      const LiteralResult r = parse_literal(s.text);
      if (r.literal.is_integer() && r.literal.integer >= 1 && r.literal.integer <= kMaxCount) {
        sub.value = r.literal.integer;
      } else {
        report_.error(sub.where, "subscript '" + s.text + "' of " + parsed.name +
                                     " is not a positive integer constant (at most " +
                                     std::to_string(kMaxCount) + ")");
        out.valid = false;
      }
      out.subscripts.push_back(sub);
    }
    out.values.reserve(parsed.values.size());
    for (const auto& v : parsed.values) out.values.push_back(convert(v));
    return out;
  }

  Value convert(const ast::Value& v) {
    Value out;
    out.text = v.text;
    out.where = at(handler_.offset_of(v));
    if (v.repeat) {
      const std::string& r = *v.repeat;
      long long n = 0;
      auto [ptr, ec] = std::from_chars(r.data(), r.data() + r.size(), n);
      if (ec != std::errc() || ptr != r.data() + r.size() || n < 1 || n > kMaxCount) {
        report_.error(out.where, "repeat count '" + r + "' in '" + r + "*" + v.text +
                                     "' must be a positive integer, at most " +
                                     std::to_string(kMaxCount));
        n = 1;
        out.literal = {};
        return out;
      }
      out.repeat = n;
      out.text = r + "*" + v.text;
    }
    const LiteralResult lit = parse_literal(v.text);
    out.literal = lit.literal;
    using P = LiteralResult::Problem;
    if (lit.problem == P::underflow)
      report_.warning(out.where, lit.message);
    else if (lit.problem != P::none)
      report_.error(out.where, lit.message);
    return out;
  }

  const card::DataText& dt_;
  std::string_view text_;
  ErrorHandler handler_;
  card::Reporter& report_;
  std::vector<Group> groups_;
  std::size_t pos_ = 0;
  bool open_ = false;      // groups_.back() is open
  bool skipping_ = false;  // inside an unknown group
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return card::trim_right(s);
}

}  // namespace

std::vector<Group> parse_groups(const card::DataText& text, card::Reporter& report) {
  return Driver(text, report).run();
}

Input parse(const card::CardDeck& deck, card::Reporter& report) {
  Input in;
  std::vector<const card::Card*> cards = deck.data_cards();
  if (cards.empty()) {
    report.error({deck.file, 0, 0, {}},
                 "the deck has no DYNALIST cards (a title card, then $START NTYPE=...)");
    return in;
  }
  const card::Card& title = *cards.front();
  const std::string_view title_text = trim(std::string_view(title.image).substr(1));
  bool title_is_data = false;
  if (!title_text.empty() && title_text.front() == '$') {
    std::size_t q = 1;
    while (q < title_text.size() && is_alnum(title_text[q])) ++q;
    if (is_group_name(title_text.substr(1, q - 1))) {
      title_is_data = true;
      report.error({deck.file, title.number, static_cast<int>(title.image.find('$', 1)) + 1, {}},
                   "the deck has no title card: the first DYNALIST card is the title, and the "
                   "1974 program would have read this " +
                       std::string(title_text.substr(0, q)) + " card as the title");
    }
  }
  if (!title_is_data) {
    in.title = std::string(card::trim_right(std::string_view(title.image).substr(1)));
    in.title_card = title.number;
    cards.erase(cards.begin());
  }
  const card::DataText text(deck.file, cards);
  in.groups = parse_groups(text, report);
  return in;
}

}  // namespace dynalist::namelist
