// Reading the numbers of a token. The scanner follows the edit descriptors: a number with
// a point may be followed directly by the next one when that one is signed (a negative
// value fills its field); an E exponent has two digits, a 3-digit exponent drops the E;
// an integer (Iw) never touches a neighbour, so it must be the whole token.
#include "archive/number_text.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace dynalist::archive {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_sign(char c) {
  return c == '+' || c == '-';
}

struct Lookalike {
  std::string_view utf8;
  char ascii;
};

// What OCR and word processors put for the letters and signs of a printout.
constexpr std::array<Lookalike, 17> kLookalikes = {{
    {"\xCE\x9F", 'O'},      // Greek capital omicron
    {"\xCE\xBF", 'o'},      // Greek small omicron
    {"\xD0\x9E", 'O'},      // Cyrillic capital O
    {"\xD0\xBE", 'o'},      // Cyrillic small o
    {"\xD0\xA1", 'C'},      // Cyrillic capital Es
    {"\xD1\x81", 'c'},      // Cyrillic small es
    {"\xD0\x86", 'I'},      // Cyrillic capital byelorussian-ukrainian I
    {"\xC3\x98", '0'},      // slashed zero as line printers and terminals print it
    {"\xC3\xB8", '0'},      // small slashed zero
    {"\xE2\x88\x92", '-'},  // minus sign
    {"\xE2\x80\x90", '-'},  // hyphen
    {"\xE2\x80\x91", '-'},  // non-breaking hyphen
    {"\xE2\x80\x93", '-'},  // en dash
    {"\xE2\x80\x94", '-'},  // em dash
    {"\xC2\xB7", '.'},      // middle dot
    {"\xE2\x80\xA2", '.'},  // bullet
    {"\xE2\x88\x99", '.'},  // bullet operator
}};

struct Span {
  std::size_t begin = 0, end = 0;
  NumberText::Form form = NumberText::Form::e_format;
};

std::size_t digits_at(std::string_view s, std::size_t p) {
  std::size_t q = p;
  while (q < s.size() && is_digit(s[q])) ++q;
  return q - p;
}

// The numbers of s, run together as fixed fields print them; nothing if s is not that.
std::optional<std::vector<Span>> scan(std::string_view s) {
  using F = NumberText::Form;
  if (s == "I" || s == "R" || s == "-R" || s.find_first_not_of('*') == std::string_view::npos)
    return s.empty() ? std::nullopt : std::optional<std::vector<Span>>({{0, s.size(), F::special}});
  std::vector<Span> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    Span sp;
    sp.begin = pos;
    if (is_sign(s[pos])) ++pos;
    const std::size_t whole = digits_at(s, pos);
    pos += whole;
    if (pos >= s.size() || s[pos] != '.') {
      // An integer: alone in its token.
      if (sp.begin != 0 || pos != s.size() || whole == 0) return std::nullopt;
      out.push_back({0, pos, F::integer});
      return out;
    }
    ++pos;  // the point
    const std::size_t fraction = digits_at(s, pos);
    pos += fraction;
    if (whole + fraction == 0) return std::nullopt;
    sp.form = F::fixed;
    if (fraction == 0 &&
        s.substr(sp.begin, pos - sp.begin).find_first_not_of("+-0.") == std::string_view::npos)
      sp.form = F::zero;
    if (pos < s.size() && (s[pos] == 'E' || s[pos] == 'D' || s[pos] == 'e' || s[pos] == 'd')) {
      std::size_t p = pos + 1;
      if (p < s.size() && is_sign(s[p])) ++p;
      std::size_t e = digits_at(s, p);
      // Two exponent digits, unless a third belongs to nothing else: "E+052.82000E+05"
      // (OCR lost the blank) is E+05 and 2.82000E+05.
      if (e >= 3 && p + 3 < s.size() && s[p + 3] == '.') e = 2;
      if (e == 0 || e > 3) return std::nullopt;
      pos = p + e;
      sp.form = F::e_format;
    } else if (pos + 4 <= s.size() && is_sign(s[pos]) && digits_at(s, pos + 1) == 3 &&
               (pos + 4 == s.size() || is_sign(s[pos + 4]))) {
      pos += 4;  // 1.00000+100: an exponent beyond 99 drops the E
      sp.form = F::e_format;
    }
    sp.end = pos;
    out.push_back(sp);
    // What follows must be the next number: signed, or (after an exponent) a digit.
    if (pos < s.size() && !is_sign(s[pos]) && !(is_digit(s[pos]) && sp.form == F::e_format))
      return std::nullopt;
  }
  return out;
}

double value_of(std::string_view read_as, NumberText::Form form) {
  using F = NumberText::Form;
  if (form == F::special) {
    if (read_as == "R") return std::numeric_limits<double>::infinity();
    if (read_as == "-R") return -std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::string copy(read_as);
  for (char& c : copy)
    if (c == 'D' || c == 'd' || c == 'e') c = 'E';
  // 1.00000+100: strtod wants the E.
  const std::size_t sign = copy.find_first_of("+-", 1);
  if (sign != std::string::npos && copy.find('E') == std::string::npos) copy.insert(sign, "E");
  return std::strtod(copy.c_str(), nullptr);
}

// The OCR confusions inside a number: ',' for '.', 'O' or 'C' for '0', 'l' or 'I' for '1'.
char unconfused(char c) {
  switch (c) {
    case ',':
      return '.';
    case 'O':
    case 'o':
    case 'C':
    case 'c':
      return '0';
    case 'l':
    case 'I':
      return '1';
    default:
      return c;
  }
}

std::vector<NumberText> make(std::string_view token, const std::vector<std::size_t>& origin,
                             std::string_view read, const std::vector<Span>& spans) {
  std::vector<NumberText> out;
  for (const Span& sp : spans) {
    NumberText n;
    n.text = std::string(token.substr(origin[sp.begin], origin[sp.end] - origin[sp.begin]));
    n.read_as = std::string(read.substr(sp.begin, sp.end - sp.begin));
    n.form = sp.form;
    n.value = value_of(n.read_as, sp.form);
    out.push_back(std::move(n));
  }
  return out;
}

}  // namespace

std::string ascii_lookalikes(std::string_view token, std::vector<std::size_t>* origin) {
  std::string out;
  std::vector<std::size_t> from;
  std::size_t i = 0;
  while (i < token.size()) {
    from.push_back(i);
    const auto b = static_cast<unsigned char>(token[i]);
    if (b < 0x80) {
      out.push_back(token[i++]);
      continue;
    }
    bool found = false;
    for (const Lookalike& l : kLookalikes) {
      if (token.substr(i, l.utf8.size()) == l.utf8) {
        out.push_back(l.ascii);
        i += l.utf8.size();
        found = true;
        break;
      }
    }
    if (found) continue;
    // Another character: '?', the whole UTF-8 sequence (or one stray byte).
    std::size_t len = b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC0 ? 2 : 1;
    if (i + len > token.size()) len = 1;
    out.push_back('?');
    i += len;
  }
  from.push_back(token.size());
  if (origin) *origin = std::move(from);
  return out;
}

std::optional<std::vector<NumberText>> read_numbers(std::string_view token) {
  std::vector<std::size_t> origin;
  const std::string ascii = ascii_lookalikes(token, &origin);
  if (auto spans = scan(ascii)) return make(token, origin, ascii, *spans);
  // The repairs: only in a token with a real digit, or a zero printed as "O." or "C.".
  bool digit = false;
  for (char c : ascii) digit = digit || is_digit(c);
  std::string repaired = ascii;
  if (digit) {
    for (char& c : repaired) c = unconfused(c);
  } else {
    const std::string_view body = std::string_view(ascii).substr(ascii[0] == '-' ? 1 : 0);
    if (body.size() != 2 || body[1] != '.' ||
        std::string_view("OoCcDQ").find(body[0]) == std::string_view::npos)
      return std::nullopt;
    repaired[repaired.size() - 2] = '0';
  }
  if (auto spans = scan(repaired)) return make(token, origin, repaired, *spans);
  return std::nullopt;
}

double half_unit(std::string_view read_as) {
  const std::size_t point = read_as.find('.');
  if (point == std::string_view::npos) return 0.0;
  std::size_t q = point + 1;
  while (q < read_as.size() && is_digit(read_as[q])) ++q;
  const int decimals = static_cast<int>(q - point - 1);
  int exponent = 0;
  if (q < read_as.size()) {
    std::size_t e = q;
    if (read_as[e] == 'E' || read_as[e] == 'D') ++e;
    exponent = std::atoi(std::string(read_as.substr(e)).c_str());
  }
  if (decimals == 0 && read_as.find_first_not_of("+-0.") == std::string_view::npos)
    return 0.0;  // "0.": the program prints it for an exact zero only
  return 0.5 * std::pow(10.0, exponent - decimals);
}

}  // namespace dynalist::archive
