// The reader in two steps: the lines become words (what a scan added around the listing is
// taken off: markup, page numbers and running headers, carriage control), then one pass
// over the words finds the headings and gives each block its numbers. Numbers are placed by
// what the block expects (a count from NJ, NFREE, NCOMP, NROWG when the archive printed it;
// a ROW or COLUMN line; one root or one vector entry a line), so that a lost line break or
// a lost ROW line does not shift what follows.
#include "archive/listing_reader.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "archive/headings.hpp"
#include "archive/number_text.hpp"

namespace dynalist::archive {

namespace {

struct Word {
  std::string text;
  int line = 0;
  bool first = false;  // first word of its line
};

bool has_letter(std::string_view s) {
  for (char c : s)
    if (std::isalpha(static_cast<unsigned char>(c))) return true;
  return false;
}

int letter_count(std::string_view s) {
  int n = 0;
  for (char c : s) n += std::isalpha(static_cast<unsigned char>(c)) ? 1 : 0;
  return n;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// What converters add: heading marks (####), HTML tags (<b>, <sup>), markdown escapes (\$).
std::string without_markup(std::string_view line) {
  std::string out;
  std::size_t i = 0;
  std::size_t lead = 0;
  while (lead < line.size() && line[lead] == ' ') ++lead;
  if (lead < line.size() && line[lead] == '#') {
    std::size_t q = lead;
    while (q < line.size() && line[q] == '#') ++q;
    if (q == line.size() || line[q] == ' ') i = q;
  }
  for (; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '<') {
      const std::size_t close = line.find('>', i);
      if (close != std::string_view::npos && close - i <= 40 &&
          (i + 1 < line.size() &&
           (std::isalpha(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '/'))) {
        out.push_back(' ');
        i = close;
        continue;
      }
    }
    if (c == '\\' && i + 1 < line.size() && std::ispunct(static_cast<unsigned char>(line[i + 1]))) {
      out.push_back(line[++i]);
      continue;
    }
    out.push_back(c == '\t' || c == '\f' || c == '\v' || c == '\r' ? ' ' : c);
  }
  return out;
}

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ') ++j;
    if (j > i) out.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// Page furniture off a line: a page number line ("- 12 -") goes whole; the words of a
// running header or a caption (TABLE 4, PAGE 12, (CONTINUED)) go, and what remains is read
// ("## Table 9. Eigenvalues" is the EIGENVALUES heading; "Table 4 (Continued)" nothing).
void drop_page_furniture(std::vector<std::string>& words) {
  if (words.size() == 3 && ascii_lookalikes(words[0]) == "-" && ascii_lookalikes(words[2]) == "-" &&
      std::all_of(words[1].begin(), words[1].end(),
                  [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    words.clear();
    return;
  }
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < words.size(); ++k) {
    std::string letters;
    for (char c : upper(words[k]))
      if (c >= 'A' && c <= 'Z') letters.push_back(c);
    if (letters == "CONTINUED") continue;
    if (letters == "TABLE" || letters == "PAGE") {
      // and its number: "9.", "4", "42:"
      if (k + 1 < words.size() && std::isdigit(static_cast<unsigned char>(words[k + 1][0])) &&
          words[k + 1].find_first_not_of("0123456789.:,") == std::string::npos)
        ++k;
      continue;
    }
    kept.push_back(std::move(words[k]));
  }
  words = std::move(kept);
}

// The words of the file, line by line, with the carriage control taken off: a '0', '1' or
// '+' before the first word of a heading ("0ROW", "1EIGENVALUES", "0  REAL"). Number lines
// carry a blank there, which the split drops anyway.
std::vector<Word> words_of(std::string_view text, std::vector<std::string>& lines) {
  std::vector<Word> out;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    // A line ends at LF, CRLF or a lone CR (the line end of old Macintosh text files).
    std::size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    ++number;
    lines.emplace_back(raw);
    std::vector<std::string> words = split_words(without_markup(raw));
    drop_page_furniture(words);
    if (words.empty()) continue;
    std::string& first = words[0];
    const bool control = first.size() == 1 && (first == "0" || first == "1" || first == "+");
    if (control && words.size() > 1 && has_letter(words[1]) && !read_numbers(words[1])) {
      words.erase(words.begin());
    } else if (first.size() > 1 && (first[0] == '0' || first[0] == '1' || first[0] == '+') &&
               std::isupper(static_cast<unsigned char>(first[1]))) {
      first.erase(0, 1);
    }
    for (std::size_t k = 0; k < words.size(); ++k)
      out.push_back({std::move(words[k]), number, k == 0});
  }
  return out;
}

enum class Part {
  none,
  component_name,
  count,  // NJ, NCON, NRIGS, NFREE, NCOMP, NROWG: one integer
  matrix,
  list,  // NCORCN, PRENAM, IARANG
  eigenvalues,
  vector_root,
  vector_entries,
};

class Reader {
  enum class Family { none, component, synthesis, results };

 public:
  explicit Reader(std::string_view text) { words_ = words_of(text, out_.lines); }

  Listing run() {
    for (std::size_t i = 0; i < words_.size(); ++i) {
      const Word& w = words_[i];
      if (w.line != pending_line_) flush_pairs(w.line);
      if (auto numbers = read_numbers(w.text)) {
        prose_ = 0;
        resume_after_prose(numbers->front(), i);
        for (NumberText& n : *numbers) number(std::move(n), w.line);
        continue;
      }
      if (!has_letter(w.text)) continue;  // punctuation, scan noise
      if (const std::size_t used = subheading(i)) {
        i += used - 1;
        prose_ = 0;
        continue;
      }
      std::vector<std::string_view> ahead;
      for (std::size_t k = i; k < words_.size() && k < i + 40; ++k) ahead.push_back(words_[k].text);
      if (auto h = match_heading(ahead, w.first)) {
        start(h->kind, w.line);
        i += h->tokens - 1;
        prose_ = 0;
        continue;
      }
      // A word: a list of integers ends at it; two in a row (prose, another program
      // heading) end any block.
      if (letter_count(w.text) >= 2) {
        if (part_ == Part::list || part_ == Part::count || part_ == Part::component_name) {
          end_part();
        } else if (++prose_ >= 2 && part_ != Part::none) {
          suspended_ = part_;
          suspended_line_ = w.line;
          end_part();
        }
      }
    }
    flush_pairs(0);
    split_rows();
    drop_empty();
    return std::move(out_);
  }

 private:
  ComponentBlock& component() { return out_.components.back(); }
  SynthesisBlock& synthesis() { return out_.syntheses.back(); }
  ResultsBlock& results() { return out_.results.back(); }

  void end_part() {
    flush_pairs(0);
    part_ = Part::none;
  }

  // Words end a block of numbers; but a running header the scan kept ("DYNALIST INTERIM
  // REPORT") is words too: when a line of the block's kind of numbers and nothing else
  // comes within a few lines, with no heading between, the block goes on.
  void resume_after_prose(const NumberText& n, std::size_t i) {
    if (suspended_ == Part::none) return;
    const int line = words_[i].line;
    bool numbers_only = n.form == NumberText::Form::e_format || n.form == NumberText::Form::zero;
    for (std::size_t k = i; numbers_only && k > 0 && words_[k - 1].line == line; --k)
      numbers_only = letter_count(words_[k - 1].text) < 2;
    for (std::size_t k = i; numbers_only && k < words_.size() && words_[k].line == line; ++k)
      numbers_only = letter_count(words_[k].text) < 2 || read_numbers(words_[k].text).has_value();
    if (part_ == Part::none && numbers_only && line - suspended_line_ <= 4) part_ = suspended_;
    suspended_ = Part::none;
  }

  // ROW n / COLUMN n in a matrix, REAL IMAGINARY in a vector: how many words it took.
  std::size_t subheading(std::size_t i) {
    const std::string l = heading_letters(words_[i].text);
    const bool next_is_integer = i + 1 < words_.size() && is_integer(words_[i + 1].text);
    // ROW (R0W, RDW) in a matrix listed by rows; COLUMN (C0LUMN, COLUMM) in G.
    const bool row = !matrix_is_g_ && l.size() == 3 && prefix_distance("ROW", l, 1);
    const bool column =
        matrix_is_g_ && l.size() >= 5 && l.size() <= 7 && prefix_distance("COLUMN", l, 1);
    if (part_ == Part::matrix && next_is_integer && (row || column)) {
      Row r;
      r.number = std::stoi(*integer_text(words_[i + 1].text));
      r.line = words_[i].line;
      matrix().rows.push_back(std::move(r));
      return 2;
    }
    if ((part_ == Part::vector_entries || part_ == Part::vector_root ||
         part_ == Part::eigenvalues) &&
        l == "REAL" && i + 1 < words_.size() &&
        prefix_distance("IMAGINARY", heading_letters(words_[i + 1].text), 2))
      return 2;
    return 0;
  }

  static std::optional<std::string> integer_text(std::string_view word) {
    auto n = read_numbers(word);
    if (!n || n->size() != 1 || (*n)[0].form != NumberText::Form::integer) return std::nullopt;
    return (*n)[0].read_as;
  }
  static bool is_integer(std::string_view word) {
    auto t = integer_text(word);
    return t && t->size() <= 6 && (*t)[0] != '-';
  }

  static Matrix& matrix_of(ComponentBlock& c, Heading kind) {
    switch (kind) {
      case Heading::amass:
        return c.amass;
      case Heading::damp:
        return c.damp;
      case Heading::stiff:
        return c.stiff;
      default:
        return c.phi;
    }
  }
  Matrix& matrix() { return matrix_is_g_ ? synthesis().g : matrix_of(component(), matrix_kind_); }

  // The block a heading's part goes into: the current one of its family, unless that one
  // has the part already (or another family's heading came since): then a new one.
  template <class Block, class HasPart>
  Block& block_for(std::vector<Block>& blocks, Family family, HasPart has_part, int line) {
    if (blocks.empty() || last_started_ != family || has_part(blocks.back())) blocks.push_back({});
    last_started_ = family;
    if (blocks.back().line == 0) blocks.back().line = line;
    return blocks.back();
  }
  static bool always(const auto&) { return true; }

  void start_list(std::optional<std::vector<Number>>& list, long long limit,
                  NumberText::Form form) {
    list.emplace();
    list_ = &*list;
    list_limit_ = limit;
    list_form_ = form;
    part_ = limit == 0 ? Part::none : Part::list;
  }

  void start(Heading kind, int line) {
    flush_pairs(0);
    part_ = Part::none;
    suspended_ = Part::none;
    count_ = nullptr;
    using F = NumberText::Form;
    switch (kind) {
      case Heading::component:
        block_for(out_.components, Family::component, always<ComponentBlock>, line);
        part_ = Part::component_name;
        break;
      case Heading::nj:
      case Heading::ncon:
      case Heading::nrigs:
      case Heading::nfree: {
        auto field = [kind](ComponentBlock& c) -> std::optional<Number>& {
          return kind == Heading::nj      ? c.nj
                 : kind == Heading::ncon  ? c.ncon
                 : kind == Heading::nrigs ? c.nrigs
                                          : c.nfree;
        };
        ComponentBlock& c = block_for(
            out_.components, Family::component,
            [&](ComponentBlock& b) { return field(b).has_value(); }, line);
        count_ = &field(c);
        part_ = Part::count;
        break;
      }
      case Heading::amass:
      case Heading::damp:
      case Heading::stiff:
      case Heading::phi: {
        matrix_is_g_ = false;
        matrix_kind_ = kind;
        Matrix& m =
            matrix_of(block_for(
                          out_.components, Family::component,
                          [&](ComponentBlock& b) { return matrix_of(b, kind).present; }, line),
                      kind);
        m.present = true;
        m.line = line;
        part_ = Part::matrix;
        break;
      }
      case Heading::free_coordinates: {
        ComponentBlock& c = block_for(
            out_.components, Family::component,
            [](ComponentBlock& b) { return b.free_coordinates.has_value(); }, line);
        start_list(c.free_coordinates, known(c.nfree), F::integer);
        break;
      }
      case Heading::synthesis:
        block_for(out_.syntheses, Family::synthesis, always<SynthesisBlock>, line);
        break;
      case Heading::ncomp:
      case Heading::nrowg: {
        const bool ncomp = kind == Heading::ncomp;
        SynthesisBlock& syn = block_for(
            out_.syntheses, Family::synthesis,
            [&](SynthesisBlock& b) { return (ncomp ? b.ncomp : b.nrowg).has_value(); }, line);
        count_ = ncomp ? &syn.ncomp : &syn.nrowg;
        part_ = Part::count;
        break;
      }
      case Heading::prenam: {
        SynthesisBlock& syn = block_for(
            out_.syntheses, Family::synthesis,
            [](SynthesisBlock& b) { return b.prenam.has_value(); }, line);
        start_list(syn.prenam, known(syn.ncomp), F::fixed);
        break;
      }
      case Heading::g: {
        matrix_is_g_ = true;
        SynthesisBlock& syn = block_for(
            out_.syntheses, Family::synthesis, [](SynthesisBlock& b) { return b.g.present; }, line);
        syn.g.present = true;
        syn.g.line = line;
        part_ = Part::matrix;
        break;
      }
      case Heading::iarang: {
        SynthesisBlock& syn = block_for(
            out_.syntheses, Family::synthesis,
            [](SynthesisBlock& b) { return b.iarang.has_value(); }, line);
        // As many as G has columns, when G was read (a scan of IARANG alone: any number).
        const auto columns = static_cast<long long>(syn.g.rows.size());
        start_list(syn.iarang, columns > 0 ? columns : -1, F::integer);
        break;
      }
      case Heading::eigenvalues: {
        ResultsBlock& r = block_for(out_.results, Family::results, always<ResultsBlock>, line);
        r.has_eigenvalues = true;
        part_ = Part::eigenvalues;
        break;
      }
      case Heading::eigenvector: {
        ResultsBlock& r = block_for(
            out_.results, Family::results, [](ResultsBlock&) { return false; }, line);
        r.vectors.push_back({});
        r.vectors.back().line = line;
        part_ = Part::vector_root;
        break;
      }
      case Heading::other:
        last_started_ = Family::none;
        break;
    }
  }

  // A count the archive printed (NFREE=6), or -1 when it did not.
  static long long known(const std::optional<Number>& n) {
    if (!n) return -1;
    return static_cast<long long>(n->value);
  }

  // How many values a row of the current matrix holds, if the archive says (-1 if not).
  // Rows whose ROW (COLUMN) lines the scan lost ran into the row before: a row of about
  // two rows' values or more, with no row after it numbered, is cut into rows of the length
  // the archive printed (NJ; NCON+NRIGS+NFREE for PHI; NROWG for G). A row with a value or
  // two too many and its successor there keeps them: the comparison aligns it.
  static void split_run_together_rows(Matrix& m, long long length) {
    if (length <= 0) return;
    std::set<int> numbers;
    for (const Row& r : m.rows) numbers.insert(r.number);
    std::vector<Row> out;
    for (Row& r : m.rows) {
      const auto size = static_cast<long long>(r.values.size());
      if (size <= length || size < length + (length + 1) / 2 || numbers.count(r.number + 1)) {
        out.push_back(std::move(r));
        continue;
      }
      int number = r.number;
      for (std::size_t k = 0; k < r.values.size();) {
        Row piece{number, r.values[k].line, {}};
        const bool last = numbers.count(number + 1) > 0;  // the rest stays with this one
        const std::size_t end =
            last ? r.values.size()
                 : std::min(r.values.size(), k + static_cast<std::size_t>(length));
        piece.values.assign(
            std::make_move_iterator(r.values.begin() + static_cast<std::ptrdiff_t>(k)),
            std::make_move_iterator(r.values.begin() + static_cast<std::ptrdiff_t>(end)));
        if (k == 0) piece.line = r.line;
        out.push_back(std::move(piece));
        k = end;
        numbers.insert(++number);
      }
    }
    m.rows = std::move(out);
  }

  void split_rows() {
    for (ComponentBlock& c : out_.components) {
      for (Matrix* m : {&c.amass, &c.damp, &c.stiff}) split_run_together_rows(*m, known(c.nj));
      if (c.ncon && c.nrigs && c.nfree)
        split_run_together_rows(c.phi, known(c.ncon) + known(c.nrigs) + known(c.nfree));
    }
    for (SynthesisBlock& syn : out_.syntheses) split_run_together_rows(syn.g, known(syn.nrowg));
  }

  static Number as_number(NumberText&& n, int line) {
    return {std::move(n.text), std::move(n.read_as), n.value, line};
  }

  void number(NumberText&& n, int line) {
    using F = NumberText::Form;
    switch (part_) {
      case Part::none:
        return;
      case Part::component_name:
        if (n.form == F::e_format || n.form == F::special) return;
        component().name = as_number(std::move(n), line);
        part_ = Part::none;
        return;
      case Part::count:
        if (n.form != F::integer) return;
        *count_ = as_number(std::move(n), line);
        part_ = Part::none;
        return;
      case Part::matrix: {
        if (n.form == F::integer) return;  // a page number, a lost ROW's number
        Matrix& m = matrix();
        if (m.rows.empty()) m.rows.push_back({1, line, {}});  // the scan lost ROW 1
        m.rows.back().values.push_back(as_number(std::move(n), line));
        return;
      }
      case Part::list: {
        const bool integer_list = list_form_ == F::integer;
        if (integer_list ? n.form != F::integer : (n.form == F::e_format || n.form == F::special))
          return;
        list_->push_back(as_number(std::move(n), line));
        if (list_limit_ >= 0 && static_cast<long long>(list_->size()) >= list_limit_)
          part_ = Part::none;
        return;
      }
      case Part::eigenvalues:
      case Part::vector_entries:
        if (n.form == F::integer) return;
        pending_.push_back(as_number(std::move(n), line));
        pending_line_ = line;
        return;
      case Part::vector_root: {
        if (n.form == F::integer) return;
        root_parts_.push_back(as_number(std::move(n), line));
        if (root_parts_.size() == 2) {
          Eigenvector& v = results().vectors.back();
          v.root = Pair{std::move(root_parts_[0]), std::move(root_parts_[1]), line};
          root_parts_.clear();
          part_ = Part::vector_entries;
        }
        return;
      }
    }
  }

  // The numbers of one line of a two-column block become pairs; an odd one out waits for
  // the next line only if that line is odd too (a pair broken over two lines), else it is
  // recorded as unpaired.
  // next_line 0: the block ends here.
  void flush_pairs(int next_line) {
    pending_line_ = next_line;
    if (pending_.empty() && (!carried_ || next_line != 0)) return;
    const char* block = part_ == Part::eigenvalues ? "EIGENVALUES" : "an eigenvector";
    std::vector<Pair>* into = part_ == Part::eigenvalues      ? &results().eigenvalues
                              : part_ == Part::vector_entries ? &results().vectors.back().entries
                                                              : nullptr;
    if (carried_) {
      if (pending_.size() % 2 == 1)
        pending_.insert(pending_.begin(), std::move(*carried_));
      else
        out_.unpaired.push_back({std::move(*carried_), block});
      carried_.reset();
    }
    for (std::size_t k = 0; k + 1 < pending_.size(); k += 2) {
      const int line = pending_[k].line;
      if (into) into->push_back({std::move(pending_[k]), std::move(pending_[k + 1]), line});
    }
    if (pending_.size() % 2 == 1) {
      if (next_line != 0 && into)
        carried_ = std::move(pending_.back());  // its other half may be on the next line
      else
        out_.unpaired.push_back({std::move(pending_.back()), block});
    }
    pending_.clear();
  }

  void drop_empty() {
    std::erase_if(out_.components, [](const ComponentBlock& c) {
      return !c.name && !c.nj && !c.ncon && !c.nrigs && !c.nfree && !c.amass.present &&
             !c.damp.present && !c.stiff.present && !c.phi.present && !c.free_coordinates;
    });
    std::erase_if(out_.syntheses, [](const SynthesisBlock& s) {
      return !s.ncomp && !s.nrowg && !s.prenam && !s.g.present && !s.iarang;
    });
    std::erase_if(out_.results,
                  [](const ResultsBlock& r) { return r.eigenvalues.empty() && r.vectors.empty(); });
  }

  std::vector<Word> words_;
  Listing out_;
  Part part_ = Part::none;
  Part suspended_ = Part::none;  // the block prose interrupted, for a few lines
  int suspended_line_ = 0;
  Family last_started_ = Family::none;
  int prose_ = 0;
  std::optional<Number>* count_ = nullptr;
  Heading matrix_kind_ = Heading::amass;
  bool matrix_is_g_ = false;
  std::vector<Number>* list_ = nullptr;
  long long list_limit_ = -1;
  NumberText::Form list_form_ = NumberText::Form::integer;
  std::vector<Number> pending_;
  std::optional<Number> carried_;
  int pending_line_ = 0;
  std::vector<Number> root_parts_;
};

}  // namespace

Listing read_listing(std::string_view text) {
  return Reader(text).run();
}

}  // namespace dynalist::archive
