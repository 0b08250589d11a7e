// The typed model of one DYNALIST job, independent of how it was read (card deck or
// JSON). The deck builder fills it from the NAMELIST AST; the JSON reader from a model
// file; the segments run it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "deck/matrix.hpp"
#include "diag/diagnostic.hpp"
#include "model/input_fault.hpp"
#include "model/steps.hpp"

namespace dynalist::deck {

using diag::SourceRef;

// ---- the job deck (control cards ahead of the first 7/8/9) -------------------------

struct ControlCard {
  int card = 0;      // card number in the deck file
  std::string text;  // as punched, trailing blanks trimmed
};

// JOB,CM250000,T300,P2.  CM and T are octal on the card; stored here converted.
struct JobCard {
  std::string name;                             // "JOB"
  std::optional<long long> cm_words;            // field length in words (card: octal)
  std::optional<long long> time_limit_seconds;  // CPU seconds (card: octal)
  std::optional<int> priority;
  int card = 0;
};

struct JobDeck {
  std::vector<ControlCard> control_cards;  // every control card, in order, job card included
  std::optional<JobCard> job;
  bool had_separators = false;          // the deck had 7/8/9 (or was pure DYNALIST input if false)
  bool had_end_of_information = false;  // a 6/7/8/9 was punched (else it was implied)
};

// ---- where each value came from -------------------------------------------------------

// Source positions of assigned elements, so that errors found later (at run time, against
// the tape) can still name the card and column of the value. Keyed by variable and 1-based
// subscripts (j = 1 for vectors, i = j = 1 for scalars).
class Origins {
 public:
  void set(const std::string& name, int i, int j, SourceRef where);
  // The element's origin, or the variable's first assignment, or an empty ref.
  SourceRef of(const std::string& name, int i = 1, int j = 1) const;
  bool has(const std::string& name, int i = 1, int j = 1) const;

 private:
  // A deck assigns hundreds of thousands of elements: each is kept as 16 bytes keyed by
  // one 64-bit word (variable, i, j); file names and JSON paths are stored once each.
  struct Compact {
    std::uint32_t file = 0;  // index into files_
    std::int32_t card = 0;
    std::int32_t column = 0;
    std::int32_t json = -1;  // index into json_paths_, or -1
  };
  std::uint64_t key(std::size_t variable, int i, int j) const;
  std::size_t variable_id(const std::string& name);
  std::optional<std::size_t> find_variable(const std::string& name) const;
  Compact compact(SourceRef&& where);
  SourceRef expand(const Compact& c) const;

  std::vector<std::string> variables_;
  std::vector<Compact> first_;  // per variable
  std::vector<std::string> files_;
  std::vector<std::string> json_paths_;
  std::unordered_map<std::uint64_t, Compact> elements_;
};

// Reports each fault a numeric segment returned as an error at its value's card and column
// (or at its fallback's, when the input has no origin for the value), then throws
// InputError if there was any.
void report_faults(const model::InputFaults& faults, const Origins& origins, diag::Sink& sink);

// ---- the steps -------------------------------------------------------------------------

using model::Component;

struct Segment1 {  // $START NTYPE=1  + $COMPO
  int newtap = 0;  // 0: new component data file; otherwise append
  Component component;
};

using model::Segment2;  // $START NTYPE=2  + $EDITT
using model::Segment3;  // $START NTYPE=3  + $SYN

struct Stop {};  // $START NTYPE=4

struct Step {
  std::variant<Segment1, Segment2, Segment3, Stop> body;
  int ntype() const { return static_cast<int>(body.index()) + 1; }
  std::vector<int> cards;  // the card numbers this step was read from
  SourceRef where;         // its $START
  Origins origins;         // every assigned value's position
};

// A whole job.
struct Run {
  std::string source_file;  // deck or JSON file it was read from
  JobDeck job;
  std::string title;  // the title card, columns 2-80, trailing blanks trimmed
  int title_card = 0;
  std::vector<Step> steps;
};

}  // namespace dynalist::deck
