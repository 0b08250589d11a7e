// run_to_deck: the model as a 1974 card deck, in the layout of the report's Table 8.
#include <sstream>
#include <stdexcept>

#include "json/card_packer.hpp"
#include "json/model_json.hpp"
#include "json/number_text.hpp"

namespace dynalist::json {

namespace {

std::string octal(long long v) {
  std::ostringstream s;
  s << std::oct << v;
  return s.str();
}

// A job card from its fields, for a model that has them but no control card text.
std::string job_card_text(const deck::JobCard& j) {
  std::string t = j.name.empty() ? "JOB" : j.name;
  if (j.cm_words) t += ",CM" + octal(*j.cm_words);
  if (j.time_limit_seconds) t += ",T" + octal(*j.time_limit_seconds);
  if (j.priority) t += ",P" + std::to_string(*j.priority);
  return t + ".";
}

std::string item(const std::string& name, int value) {
  return name + "=" + std::to_string(value) + ",";
}

// The subscripted head of a list item: "STIFF(1,2)=".
std::string head(const std::string& name, int i, int j) {
  return name + "(" + std::to_string(i) + "," + std::to_string(j) + ")=";
}
std::string head(const std::string& name, int i) {
  return name + "(" + std::to_string(i) + ")=";
}

// Punches the non-zero elements of a matrix, column by column, as list items that start
// at the first non-zero of a run. A run of zeros inside a column is punched ("0,") when
// that is shorter than starting a new item, otherwise the item ends there. Lists never
// run past the last row of their column. upper_only: only rows 0..j (ISYM=0).
// Layout as in the report's Table 8: single-value items share cards
// (AMASS(1,1)=60.,AMASS(2,2)=290.,), an item with a list gets cards of its own.
void punch_matrix(CardPacker& out, const std::string& name, const deck::Matrix& m,
                  bool upper_only) {
  out.new_line();
  for (int j = 0; j < m.cols; ++j) {
    const int last_row = upper_only ? std::min(j, m.rows - 1) : m.rows - 1;
    int i = 0;
    while (i <= last_row) {
      if (m(i, j) == 0.0) {
        ++i;
        continue;
      }
      std::vector<std::string> run{head(name, i + 1, j + 1) + fortran_real(m(i, j)) + ","};
      ++i;
      while (i <= last_row) {
        if (m(i, j) != 0.0) {
          run.push_back(fortran_real(m(i, j)) + ",");
          ++i;
          continue;
        }
        int next = i;
        while (next <= last_row && m(next, j) == 0.0) ++next;
        if (next > last_row) break;  // only zeros to the end of the column
        const std::size_t gap_cost = 2 * static_cast<std::size_t>(next - i);
        if (gap_cost >= head(name, next + 1, j + 1).size()) break;  // a new item is shorter
        for (; i < next; ++i) run.push_back("0,");
      }
      if (run.size() > 1) out.new_line();
      for (const auto& piece : run) out.piece(piece);
      if (run.size() > 1) out.new_line();
    }
  }
}

template <class T, class Format>
void punch_list(CardPacker& out, const std::string& first, const std::vector<T>& values,
                Format format) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    out.piece((k == 0 ? first : std::string()) + format(values[k]) + ",");
  }
}

std::string int_text(int v) {
  return std::to_string(v);
}

void write_component(CardPacker& out, const deck::Component& c) {
  out.card(" $COMPO");
  out.new_line();
  out.piece("COMNAM=" + name_text(c.comnam) + ",");
  out.piece(item("NJ", c.nj));
  out.new_line();
  out.piece(item("IFOUT", c.ifout));
  out.new_line();
  out.piece(item("NCON", c.ncon));
  out.piece(item("NRIGS", c.nrigs));
  out.new_line();
  out.piece(item("ISYMC", c.isymc));
  out.piece(item("ISYMK", c.isymk));
  punch_matrix(out, "AMASS", c.amass, false);
  punch_matrix(out, "DAMP", c.damp, c.isymc == 0);
  punch_matrix(out, "STIFF", c.stiff, c.isymk == 0);
  out.new_line();
  out.piece(item("NFREE", c.nfree));
  punch_list(out, head("NCORCN", 1), c.ncorcn, int_text);
  punch_matrix(out, "PHI", c.phi, false);
  out.card(" $END");
}

void write_edit(CardPacker& out, const deck::Segment2& s) {
  out.card(" $EDITT");
  out.new_line();
  // Every NMODE2 value, zeros too: its length is the number of components on the file.
  punch_list(out, head("NMODE2", 1), s.nmode2, int_text);
  for (std::size_t i = 0; i < s.modes.size(); ++i) {
    if (s.modes[i].empty()) continue;
    out.new_line();
    punch_list(out, head("MODES", 1, static_cast<int>(i) + 1), s.modes[i], int_text);
  }
  out.card(" $END");
}

void write_synthesis(CardPacker& out, const deck::Segment3& s) {
  out.card(" $SYN");
  out.new_line();
  out.piece(item("IFOUT", s.ifout));
  out.piece(item("NCOMP", s.ncomp));
  out.piece(item("NROWG", s.nrowg));
  out.new_line();
  punch_list(out, head("PRENAM", 1), s.prenam, name_text);
  punch_matrix(out, "G", s.g, false);
  out.new_line();
  punch_list(out, head("IARANG", 1), s.iarang, int_text);
  out.card(" $END");
}

bool has_control_section(const deck::Run& run) {
  return run.job.had_separators || !run.job.control_cards.empty() || run.job.job.has_value();
}

}  // namespace

std::string run_to_deck(const deck::Run& run) {
  CardPacker out;
  const bool separators = has_control_section(run);
  if (separators) {
    for (const auto& c : run.job.control_cards) out.card(c.text);
    if (run.job.control_cards.empty() && run.job.job) out.card(job_card_text(*run.job.job));
    out.card("7/8/9");
  }
  if (run.title.size() > 79) {
    throw std::invalid_argument("the title has " + std::to_string(run.title.size()) +
                                " characters; a title card holds 79");
  }
  out.card(" " + run.title);
  for (const auto& step : run.steps) {
    if (const auto* s1 = std::get_if<deck::Segment1>(&step.body)) {
      out.card(" $START NTYPE=1,NEWTAP=" + std::to_string(s1->newtap) + ",");
      out.card(" $END");
      write_component(out, s1->component);
    } else if (const auto* s2 = std::get_if<deck::Segment2>(&step.body)) {
      out.card(" $START NTYPE=2,");
      out.card(" $END");
      write_edit(out, *s2);
    } else if (const auto* s3 = std::get_if<deck::Segment3>(&step.body)) {
      out.card(" $START NTYPE=3,");
      out.card(" $END");
      write_synthesis(out, *s3);
    } else {
      out.card(" $START NTYPE=4,$END");
    }
  }
  // A deck read without 6/7/8/9 had one implied; keep it that way so the model reads back.
  if (run.job.had_end_of_information) out.card("6/7/8/9");
  return out.text();
}

}  // namespace dynalist::json
