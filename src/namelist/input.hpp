// The NAMELIST input of a deck, as the grammar read it: the title card and the groups in
// order, every item and every value with the card and column it was punched in, and
// every constant already typed (an integer literal vs a real one). This is what the deck
// builder (deck/build.hpp) turns into a deck::Run.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "namelist/literal.hpp"

namespace dynalist::namelist {

struct Value {
  long long repeat = 1;  // r of r*c (1 when not given)
  Literal literal;       // invalid when the constant was malformed (already reported)
  std::string text;      // as punched
  diag::SourceRef where;
  // For the deck builder's repair hints (namelist/repair.hpp): the index in the sink of
  // the grammar's error about this constant (kNoDiagnostic if none), and whether a ','
  // follows it on the card (else the list ends after it).
  std::size_t diagnostic = kNoDiagnostic;
  bool followed_by_comma = true;
  static constexpr std::size_t kNoDiagnostic = static_cast<std::size_t>(-1);
};

struct Subscript {
  long long value = 0;  // 0 when malformed (already reported)
  diag::SourceRef where;
};

struct Item {
  std::string name;
  std::vector<Subscript> subscripts;
  std::vector<Value> values;
  diag::SourceRef where;  // the name
  bool valid = true;      // false when a subscript was malformed (already reported)
  // Number of values the list stands for, repeats counted.
  long long count() const {
    long long n = 0;
    for (const auto& v : values) n += v.repeat;
    return n;
  }
};

struct Group {
  std::string name;       // START, COMPO, EDITT, SYN
  diag::SourceRef where;  // the '$' of $NAME
  std::vector<Item> items;
  int first_card = 0;
  int last_card = 0;  // the card of its closing '$'
  bool closed = false;
};

struct Input {
  std::string title;  // columns 2-80 of the title card, trailing blanks trimmed
  int title_card = 0;
  std::vector<Group> groups;
};

inline constexpr const char* kGroupNames[] = {"START", "COMPO", "EDITT", "SYN"};
bool is_group_name(std::string_view name);

}  // namespace dynalist::namelist
