// The NAMELIST syntax tree, as the X3 grammar builds it: plain structs, every node that
// diagnostics must point at derives from x3::position_tagged (its place in the grammar
// text is in the ErrorHandler's position cache). Numbers stay as their punched text here;
// literal.hpp turns them into integer or real constants, with the diagnostics that needs.
#pragma once

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <string>
#include <vector>

namespace dynalist::namelist::ast {

namespace x3 = boost::spirit::x3;

// One entry of a value list: c or r*c.
struct Value : x3::position_tagged {
  boost::optional<std::string> repeat;  // the r of r*c, digits as punched
  std::string text;                     // the constant as punched (blanks excluded)
};

// One subscript of NAME(i) / NAME(i,j), as punched.
struct Subscript : x3::position_tagged {
  std::string text;
};

// NAME=list, NAME(i)=list, NAME(i,j)=list.
struct Item : x3::position_tagged {
  std::string name;
  std::vector<Subscript> subscripts;
  std::vector<Value> values;
};

}  // namespace dynalist::namelist::ast
