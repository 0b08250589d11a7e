// Repairs of OCR'd NAMELIST text. The value-list repair is a small dynamic programme over
// the token's '.' and '+' characters (each kept, or read as a ','): it counts, for each
// number of commas, the ways of cutting the token into well-formed constants, so that a
// token of any length is decided without trying every subset.
#include "namelist/repair.hpp"

#include <algorithm>

#include "namelist/input.hpp"
#include "namelist/literal.hpp"

namespace dynalist::namelist::repair {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_separator(char c) {
  return c == '.' || c == '+';
}

bool has_digit(std::string_view s) {
  return std::any_of(s.begin(), s.end(), is_digit);
}

// 'O' read for '0': only inside a token that has a digit (an "O" alone is a name).
std::string with_zeros(std::string_view token) {
  std::string text(token);
  if (has_digit(text)) std::replace(text.begin(), text.end(), 'O', '0');
  return text;
}

bool well_formed(std::string_view piece, bool integer_only) {
  if (piece.empty()) return false;
  const LiteralResult r = parse_literal(piece);
  return r.literal.valid() && (!integer_only || r.literal.is_integer());
}

// Is `a` one edit from `b` (and not equal)?
bool one_edit(std::string_view a, std::string_view b) {
  if (a == b) return false;
  if (a.size() == b.size()) {
    std::size_t diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) diff += a[i] != b[i];
    return diff == 1;
  }
  if (a.size() + 1 == b.size()) std::swap(a, b);
  if (a.size() != b.size() + 1) return false;
  std::size_t i = 0;
  while (i < b.size() && a[i] == b[i]) ++i;
  return a.substr(i + 1) == b.substr(i);  // a has one letter more, at i
}

}  // namespace

std::vector<std::string> one_edit_from(std::string_view word,
                                       const std::vector<std::string_view>& names) {
  std::vector<std::string> out;
  for (std::string_view n : names)
    if (one_edit(word, n)) out.emplace_back(n);
  return out;
}

std::string did_you_mean(const std::vector<std::string>& names) {
  if (names.empty()) return {};
  std::string out = "did you mean ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out + "?";
}

std::string did_you_mean_text(std::string_view repaired) {
  return "did you mean " + quoted(repaired) + "?";
}

std::optional<std::string> value_list(std::string_view token, const ValueRules& rules) {
  if (token.empty() || token.size() > 2 * 80) return std::nullopt;
  const std::string text = with_zeros(token);
  std::vector<std::size_t> seps;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (is_separator(text[i])) seps.push_back(i);
  // Nodes: 0 is the token's start, k (1..m) a comma at seps[k-1], m+1 its end.
  const std::size_t m = seps.size();
  auto begin_of = [&](std::size_t node) { return node == 0 ? 0 : seps[node - 1] + 1; };
  auto end_of = [&](std::size_t node) { return node == m + 1 ? text.size() : seps[node - 1]; };
  auto piece = [&](std::size_t a, std::size_t b) {
    return std::string_view(text).substr(begin_of(a), end_of(b) - begin_of(a));
  };
  // ways[node][commas]: cuttings of the text before `node` into constants (capped at 2);
  // from[node][commas]: the node before it on one such cutting.
  std::vector<std::vector<int>> ways(m + 2, std::vector<int>(m + 1, 0));
  std::vector<std::vector<std::size_t>> from(m + 2, std::vector<std::size_t>(m + 1, 0));
  ways[0][0] = 1;
  for (std::size_t b = 1; b <= m; ++b)
    for (std::size_t a = 0; a < b; ++a) {
      if (!well_formed(piece(a, b), rules.integer_only)) continue;
      for (std::size_t c = 0; c < m; ++c) {
        if (ways[a][c] == 0) continue;
        ways[b][c + 1] = std::min(2, ways[b][c + 1] + ways[a][c]);
        from[b][c + 1] = a;
      }
    }
  // Each total number of commas: how many cuttings end well, and the last node of one.
  std::vector<int> total(m + 1, 0);
  std::vector<std::size_t> last(m + 1, 0);
  for (std::size_t a = 0; a <= m; ++a) {
    const std::string_view tail = piece(a, m + 1);
    const bool empty_tail_ok = tail.empty() && a > 0 && rules.may_end_in_comma;
    if (!empty_tail_ok && !well_formed(tail, rules.integer_only)) continue;
    for (std::size_t c = 0; c <= m; ++c) {
      if (ways[a][c] == 0) continue;
      const long long values = static_cast<long long>(c) + (tail.empty() ? 0 : 1);
      if (values > rules.room) continue;
      total[c] = std::min(2, total[c] + ways[a][c]);
      last[c] = a;
    }
  }
  for (std::size_t c = 0; c <= m; ++c) {
    if (total[c] == 0) continue;
    if (total[c] > 1) return std::nullopt;  // the fewest commas do not decide
    std::string repaired = text;
    for (std::size_t node = last[c], k = c; node > 0; node = from[node][k--])
      repaired[seps[node - 1]] = ',';
    if (repaired == token) return std::nullopt;
    return repaired;
  }
  return std::nullopt;
}

std::optional<std::string> subscripts(std::string_view token, long long room) {
  std::string text = with_zeros(token);
  long long count = 1;
  for (char& c : text)
    if (is_separator(c)) {
      c = ',';
      ++count;
    }
  if (text == token || count > room) return std::nullopt;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const LiteralResult r = parse_literal(std::string_view(text).substr(start, end - start));
    if (!r.literal.is_integer() || r.literal.integer < 1) return std::nullopt;
    start = end + 1;
  }
  return text;
}

std::optional<std::string> misread_dollar(std::string_view word) {
  if (word.size() < 2 || word[0] != 'S') return std::nullopt;
  const std::string_view rest = word.substr(1);
  if (rest == "END" || is_group_name(rest)) return std::string(rest);
  return std::nullopt;
}

std::optional<diag::FixIt> fixit(const diag::SourceRef& where, std::string_view old_text,
                                 std::string_view new_text) {
  std::size_t prefix = 0;
  while (prefix < old_text.size() && prefix < new_text.size() &&
         old_text[prefix] == new_text[prefix])
    ++prefix;
  std::size_t suffix = 0;
  while (suffix < old_text.size() - prefix && suffix < new_text.size() - prefix &&
         old_text[old_text.size() - 1 - suffix] == new_text[new_text.size() - 1 - suffix])
    ++suffix;
  if (prefix == old_text.size() && prefix == new_text.size()) return std::nullopt;
  diag::FixIt f;
  f.where = where;
  if (f.where.column > 0) f.where.column += static_cast<int>(prefix);
  f.old_text = std::string(old_text.substr(prefix, old_text.size() - prefix - suffix));
  f.new_text = std::string(new_text.substr(prefix, new_text.size() - prefix - suffix));
  return f;
}

}  // namespace dynalist::namelist::repair
