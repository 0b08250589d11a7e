// The printer checks every record before it is written, so that no block can put a
// trailing blank, a control character or a 138th column into a regression-compared file.
#include "listing/printer.hpp"

#include <ostream>
#include <stdexcept>

namespace dynalist::listing {
namespace {

bool is_control(char c) {
  return c == '1' || c == '0' || c == ' ' || c == '+';
}
bool is_printable(char c) {
  return c >= ' ' && c <= '~';
}

}  // namespace

bool is_valid_listing_line(std::string_view line) {
  if (line.empty()) return true;  // a single-space line with nothing on it
  if (line.size() > kMaxLineLength || !is_control(line.front())) return false;
  for (char c : line) {
    if (!is_printable(c)) return false;
  }
  return line.size() == 1 || line.back() != ' ';
}

Printer::Printer() : out_(&collected_) {}
Printer::Printer(std::ostream& out) : out_(&out) {}

void Printer::line(char control, std::string_view body) {
  std::string record(1, control);
  record += body;
  while (record.size() > 1 && record.back() == ' ') record.pop_back();
  if (record == " ") record.clear();  // a blank single-space line is an empty line
  if (!(record.empty() || is_valid_listing_line(record))) {
    throw std::logic_error("listing: invalid printer line (control, ASCII or > 137 columns): " +
                           record.substr(0, 40));
  }
  *out_ << record << '\n';
  ++lines_;
  if (control == '1') ++pages_;
}

std::string Printer::text() const {
  return collected_.str();
}

std::string_view Printer::view() const {
  return collected_.view();
}

}  // namespace dynalist::listing
