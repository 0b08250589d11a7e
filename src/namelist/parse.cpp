// The parse driver. The X3 grammar reads one item at a time; this loop recognises the
// group heads ($NAME) and ends ($, the rest of the card ignored), reports each error with
// its card and column and then recovers at the next item or group, so that all the
// errors of a deck are reported in one run (up to the Sink's limit).
// Where an error is one of the OCR misreads of namelist/repair.hpp ('$' read as 'S', ','
// read as '.' or '+'), it carries its repair as a hint and the parse goes on as if the
// card were repaired, so that one misread does not hide the errors behind it.
#include "namelist/parse.hpp"

#include <algorithm>
#include <charconv>

#include "namelist/grammar.hpp"
#include "namelist/repair.hpp"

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
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_separator(char c) {  // what OCR reads for a ',' between values
  return c == '.' || c == '+';
}
bool is_name(std::string_view s) {
  if (s.empty() || !is_letter(s[0])) return false;
  for (char c : s)
    if (!is_alnum(c)) return false;
  return true;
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
      const std::string message = quoted(name_or_char(start)) +
                                  " outside a NAMELIST group (a group starts with " + group_list() +
                                  ")";
      if (misread_group_word(start, message, true)) return;
      report_.error(at(start), message);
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
      const std::string message =
          "unknown NAMELIST group $" + std::string(nm) + " (the groups are " + group_list() + ")";
      std::vector<std::string_view> names(std::begin(kGroupNames), std::end(kGroupNames));
      const std::vector<std::string> near = repair::one_edit_from(nm, names);
      if (near.size() == 1)
        report_.error(at(start), message, repair::did_you_mean({"$" + near[0]}),
                      diag::FixIt{at(start + 1), std::string(nm), near[0]});
      else
        report_.error(at(start), message, repair::did_you_mean(near), std::nullopt);
      skipping_ = true;  // its items mean nothing: skip to its end
      return;
    }
    open_group(start, nm);
  }

  void open_group(std::size_t start, std::string_view name) {
    Group g;
    g.name = std::string(name);
    g.where = at(start);
    g.first_card = g.where.card;
    groups_.push_back(std::move(g));
    open_ = true;
  }

  void report_not_closed(std::size_t pos, std::string_view next) {
    Group& g = groups_.back();
    report_.error(at(pos), "group $" + g.name + " (card " + std::to_string(g.first_card) +
                               ") is not closed before $" + std::string(next) +
                               " (end a group with '$' or $END)");
    g.last_card = dt_.card_number_at(pos == 0 ? 0 : pos - 1);
  }

  // What '$' + word at pos does (word ends at `end`): the head of a group, or the end of
  // the open one (the rest of the card is then not read).
  void group_word(std::size_t pos, std::string_view word, std::size_t end) {
    if (is_group_name(word)) {
      if (open_) report_not_closed(pos, word);
      open_ = skipping_ = false;
      open_group(pos, word);
      pos_ = end;
      return;
    }
    if (open_) {
      groups_.back().closed = true;
      groups_.back().last_card = dt_.card_number_at(pos);
    }
    open_ = skipping_ = false;
    pos_ = end;
    skip_rest_of_card();
  }

  // A group head or end at `start` whose '$' OCR read as 'S' (SEND, SSTART), or lost where
  // a group must open (a bare START): the error `message` with the repair, then the word
  // is read as what it stands for. False if the word is none of these.
  bool misread_group_word(std::size_t start, const std::string& message, bool outside) {
    const std::string_view word = name_at(start);
    if (item_mark_follows(start + word.size())) return false;  // NAME= or NAME(: an item
    if (auto g = repair::misread_dollar(word)) {
      report_.error(at(start), message, repair::did_you_mean({"$" + *g}),
                    diag::FixIt{at(start), "S", "$"});
      group_word(start, *g, start + word.size());
      return true;
    }
    if (outside && is_group_name(word)) {
      // The blank before the name takes the '$' if there is one on the card; else it goes
      // in, and the rest of the card moves one column right.
      const bool blank_before = start > 0 && text_[start - 1] == ' ' &&
                                dt_.card_number_at(start - 1) == dt_.card_number_at(start);
      diag::FixIt f =
          blank_before ? diag::FixIt{at(start - 1), " ", "$"} : diag::FixIt{at(start), "", "$"};
      report_.error(at(start), message, repair::did_you_mean({"$" + std::string(word)}),
                    std::move(f));
      group_word(start, word, start + word.size());
      return true;
    }
    return false;
  }

  std::size_t next_nonblank(std::size_t p) const {
    while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\n')) ++p;
    return p;
  }
  bool item_mark_follows(std::size_t p) const {
    p = next_nonblank(p);
    return p < text_.size() && (text_[p] == '=' || text_[p] == '(');
  }

  // At a '$' inside a group: the group's end, or (an error) the head of the next group.
  void group_end_or_next_head() {
    const std::string_view nm = name_at(pos_ + 1);
    if (is_group_name(nm)) {
      if (open_) report_not_closed(pos_, nm);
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
        const std::string message =
            "syntax error: expected NAME=value, NAME(i)=values or NAME(i,j)=values, found " +
            describe(start);
        if (misread_group_word(start, message, false)) return;
        report_.error(at(start), message);
      }
      recover(start);
      return;
    }
    pos_ = static_cast<std::size_t>(it - text_.begin());
    const Ending ending = list_ending(parsed);  // may take a misread end off the last value
    groups_.back().items.push_back(convert(parsed, start, ending.comma_follows));
    finish_list(parsed.name, ending);
  }

  // How an item's value list ends: at a ',' or '$' (fine), or, when OCR misread the card,
  // at one of the misreads a hint can repair.
  struct Ending {
    enum class Kind {
      fine,          // ',' or '$' (or the end of the deck) follows
      dollar_as_s,   // 4.SEND, or SEND after the list: '$' read as 'S'
      separator,     // 1+NEWTAP=, 1.00.NJ=, 0 .NRIGS=: ',' read as '+' or '.'
      lost_comma,    // 1 IFOUT=: no ',' before the next item
      syntax_error,  // none of these
    } kind = Kind::fine;
    std::size_t at = 0;      // the offset the repair is at
    std::size_t resume = 0;  // where the parse goes on
    std::string word;        // dollar_as_s: the group word (END, START, ...)
    bool comma_follows = false;
  };

  // Where the token of a value starts in the text (after its r*, if any).
  std::size_t token_offset(const ast::Value& v) const {
    const std::size_t value_at = handler_.offset_of(v);
    const std::size_t found = text_.find(v.text, value_at + (v.repeat ? v.repeat->size() + 1 : 0));
    return found == std::string_view::npos ? value_at : found;
  }

  Ending list_ending(ast::Item& parsed) {
    Ending e;
    // A value that is SEND or SSTART (the list went on after a ',' to the card that ends
    // the group), or a token that ends in one ("NTYPE=4.SEND"): '$' read as 'S'.
    for (std::size_t k = 0; k < parsed.values.size(); ++k) {
      const ast::Value& v = parsed.values[k];
      if (k > 0 && !v.repeat) {
        if (auto g = repair::misread_dollar(v.text)) {
          e.kind = Ending::Kind::dollar_as_s;
          e.at = token_offset(v);
          e.word = *g;
          parsed.values.resize(k);
          return e;
        }
      }
      const std::string& token = v.text;
      for (std::size_t p = 1; p < token.size(); ++p) {
        if (token[p] != 'S' || !(is_digit(token[p - 1]) || token[p - 1] == '.')) continue;
        if (auto g = repair::misread_dollar(std::string_view(token).substr(p))) {
          e.kind = Ending::Kind::dollar_as_s;
          e.at = token_offset(v) + p;
          e.word = *g;
          parsed.values.resize(k + 1);
          parsed.values.back().text.resize(p);
          return e;
        }
      }
    }
    const std::size_t q = next_nonblank(pos_);
    e.resume = q;
    if (q >= text_.size() || text_[q] == '$') return e;
    if (text_[q] == ',') {
      e.comma_follows = true;
      e.resume = q + 1;
      return e;
    }
    ast::Value& last = parsed.values.back();
    std::string& token = last.text;
    const std::size_t token_at = token_offset(last);
    if (auto g = repair::misread_dollar(name_at(q)); g && !item_mark_follows(q + 1 + g->size())) {
      e.kind = Ending::Kind::dollar_as_s;
      e.at = q;
      e.word = *g;
      return e;
    }
    e.comma_follows = true;
    e.kind = Ending::Kind::separator;
    // "1.00.NJ=": the token ran on into the next item's name.
    const std::size_t sep = token.find_last_of(".+");
    if ((text_[q] == '=' || text_[q] == '(') && sep != std::string::npos && sep > 0 &&
        is_name(std::string_view(token).substr(sep + 1)) &&
        std::any_of(token.begin(), token.begin() + static_cast<std::ptrdiff_t>(sep), is_digit)) {
      e.at = token_at + sep;
      e.resume = e.at + 1;
      token.resize(sep);
      return e;
    }
    // "0 .NRIGS=": the separator stands alone.
    if (is_separator(text_[q]) && item_starts_at(q + 1)) {
      e.at = q;
      e.resume = q + 1;
      return e;
    }
    if (is_letter(text_[q]) && item_starts_at(q)) {
      // "NJ=4." then "IFOUT=0." on the next card: the '.' that ends the list is the ','.
      if (token.size() >= 2 && is_separator(token.back()) &&
          (is_digit(token[token.size() - 2]) || token[token.size() - 2] == '.')) {
        e.at = token_at + token.size() - 1;
        token.pop_back();
        return e;
      }
      e.kind = Ending::Kind::lost_comma;
      e.at = token_at + token.size();
      return e;
    }
    e.kind = Ending::Kind::syntax_error;
    e.comma_follows = false;
    return e;
  }

  void finish_list(const std::string& name, const Ending& e) {
    using K = Ending::Kind;
    const std::string expected = "expected ',' or '$' after the values of " + name + ", found ";
    switch (e.kind) {
      case K::fine:
        pos_ = e.resume;
        return;
      case K::dollar_as_s:
        report_.error(at(e.at), expected + describe(e.at), repair::did_you_mean({"$" + e.word}),
                      diag::FixIt{at(e.at), "S", "$"});
        group_word(e.at, e.word, e.at + 1 + e.word.size());
        return;
      case K::separator:
        report_.error(at(e.at), expected + describe(e.at), "did you mean ','?",
                      diag::FixIt{at(e.at), std::string(1, text_[e.at]), ","});
        pos_ = e.resume;
        return;
      case K::lost_comma: {
        // The blank after the value takes the ','; a value that ends in column 80 has none.
        std::optional<diag::FixIt> f;
        if (e.at < text_.size() && text_[e.at] == ' ') f = diag::FixIt{at(e.at), " ", ","};
        report_.error(at(e.at), expected + describe(e.resume),
                      f ? "did you mean ','?" : "a ',' is missing here", std::move(f));
        pos_ = e.resume;
        return;
      }
      case K::syntax_error:
        report_.error(at(e.resume), expected + describe(e.resume));
        recover(e.resume);
        return;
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

  Item convert(const ast::Item& parsed, std::size_t start, bool comma_follows) {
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
        const std::string message = "subscript '" + s.text + "' of " + parsed.name +
                                    " is not a positive integer constant (at most " +
                                    std::to_string(kMaxCount) + ")";
        const auto others = static_cast<long long>(parsed.subscripts.size()) - 1;
        if (auto fixed = repair::subscripts(s.text, 2 - others))
          report_.error(sub.where, message, repair::did_you_mean_text(*fixed),
                        repair::fixit(sub.where, s.text, *fixed));
        else
          report_.error(sub.where, message);
        out.valid = false;
      }
      out.subscripts.push_back(sub);
    }
    out.values.reserve(parsed.values.size());
    for (std::size_t k = 0; k < parsed.values.size(); ++k)
      out.values.push_back(
          convert(parsed.values[k], k + 1 < parsed.values.size() || comma_follows));
    return out;
  }

  Value convert(const ast::Value& v, bool followed_by_comma) {
    Value out;
    out.text = v.text;
    out.where = at(handler_.offset_of(v));
    out.followed_by_comma = followed_by_comma;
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
    if (lit.problem == P::underflow) {
      report_.warning(out.where, lit.message);
    } else if (lit.problem != P::none) {
      // A hint from the text alone; the deck builder, which knows the variable's type and
      // dimensions, may replace it (namelist::Value::diagnostic).
      repair::ValueRules rules;
      rules.may_end_in_comma = !followed_by_comma;
      std::optional<std::string> fixed;
      if (!v.repeat) fixed = repair::value_list(v.text, rules);  // r*c: the r is not its text
      if (fixed)
        report_.error(out.where, lit.message, repair::did_you_mean_text(*fixed),
                      repair::fixit(out.where, v.text, *fixed));
      else
        report_.error(out.where, lit.message);
      out.diagnostic = report_.last_index();
    }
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
