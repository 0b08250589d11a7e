// The line printer: one text line per printed line, ASA carriage control in column 1
// ('1' new page, '0' skip a line, ' ' single space, '+' overprint), at most 136 print
// positions after it, trailing blanks removed, LF endings, ASCII only
// (../shared/spec/LISTING.md "File conventions"). A line that breaks these rules is a bug
// in the caller: the printer throws std::logic_error rather than print it.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

namespace dynalist::listing {

inline constexpr std::size_t kPrintPositions = 136;  // columns 2-137
inline constexpr std::size_t kMaxLineLength = kPrintPositions + 1;

class Printer {
 public:
  Printer();                            // collects the listing; read it with text()
  explicit Printer(std::ostream& out);  // streams the listing to out

  // One record: control character, then the print positions.
  void line(char control, std::string_view body = {});
  void new_page(std::string_view body) { line('1', body); }
  void skip(std::string_view body) { line('0', body); }
  void single(std::string_view body) { line(' ', body); }

  // What was printed so far (collecting printer only; empty for a streaming one).
  std::string text() const;
  // The same without a copy, valid until the next line (a listing can be tens of MB).
  std::string_view view() const;
  // True for a printer made with the ostream constructor.
  bool streaming() const { return out_ != &collected_; }
  long long lines_printed() const { return lines_; }
  long long pages() const { return pages_; }

 private:
  std::ostringstream collected_;
  std::ostream* out_;
  long long lines_ = 0;
  long long pages_ = 0;
};

// True when the line obeys the file conventions (used by the printer and by tests).
bool is_valid_listing_line(std::string_view line);

}  // namespace dynalist::listing
