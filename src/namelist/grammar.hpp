// The NAMELIST grammar's rules (declared here, defined in grammar_def.hpp, instantiated
// once in grammar.cpp), as in X3's rexpr example. The parse driver (parse.cpp) runs
// them one item at a time so that it can recover after an error and report them all.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/annotate_on_success.hpp>
#include <boost/spirit/home/x3/support/utility/error_reporting.hpp>
#include <functional>
#include <string>

#include "namelist/ast.hpp"
#include "namelist/error_handler.hpp"

namespace dynalist::namelist {

namespace x3 = boost::spirit::x3;

namespace grammar {
struct name_class;
struct item_class;
struct item_start_class;

// NAME: a letter, then letters and digits.
using name_type = x3::rule<name_class, std::string>;
// NAME[(i[,j])]=c,c,...: one item with its whole value list.
using item_type = x3::rule<item_class, ast::Item>;
// Whether an item begins here: NAME followed by '=' or '('.
using item_start_type = x3::rule<item_start_class, x3::unused_type>;

BOOST_SPIRIT_DECLARE(name_type, item_type, item_start_type)
}  // namespace grammar

grammar::name_type const& name();
grammar::item_type const& item();
grammar::item_start_type const& item_start();

// Blanks between tokens are ignored; a value list may continue on the next card.
using skipper_type = x3::ascii::space_type;
using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type =
    x3::context<x3::error_handler_tag, std::reference_wrapper<ErrorHandler>, phrase_context_type>;

}  // namespace dynalist::namelist
