// The NAMELIST grammar, as FORTRAN NAMELIST input reads it (DECK.md):
//   item     = NAME [ '(' subscript {',' subscript} ')' ] '=' value {',' value}
//   value    = [ digits '*' ] constant      (r*c: c repeated r times)
// A value is any run of characters up to the next delimiter; literal.cpp decides whether
// it is a well-formed integer or real constant, so that "6O." is reported as a malformed
// number at its column rather than as a puzzling syntax error. A value may not be the
// start of the next item (NAME= or NAME(), which is how a list ends without a '$'.
// Group heads ($NAME) and group ends ($) are recognised by the driver.
#pragma once

#include "namelist/ast_adapted.hpp"
#include "namelist/grammar.hpp"

namespace dynalist::namelist::grammar {

// Reports an expectation failure to the ErrorHandler instead of throwing through the
// driver; the rule then fails and the driver recovers at the next item.
struct error_handler_base {
  template <class Iterator, class Exception, class Context>
  x3::error_handler_result on_error(Iterator&, Iterator const&, Exception const& x,
                                    Context const& context) {
    auto& handler = x3::get<x3::error_handler_tag>(context).get();
    handler.expectation_failed(x.where(), x.which());
    return x3::error_handler_result::fail;
  }
};

struct name_class {};
struct item_class : x3::annotate_on_success, error_handler_base {};
struct item_start_class {};
struct value_class : x3::annotate_on_success {};
struct subscript_class : x3::annotate_on_success {};
struct token_class {};
struct repeat_class {};
struct value_list_class {};

using x3::alnum;
using x3::alpha;
using x3::char_;
using x3::digit;
using x3::lexeme;
using x3::lit;

name_type const name = "name";
item_type const item = "item";
item_start_type const item_start = "item";
x3::rule<value_class, ast::Value> const value = "value";
x3::rule<subscript_class, ast::Subscript> const subscript = "a subscript";
x3::rule<token_class, std::string> const token = "constant";
x3::rule<repeat_class, std::string> const repeat = "repeat count";
x3::rule<value_list_class, std::vector<ast::Value>> const value_list = "a value";

// Delimiters end a token: blank, newline (end of card), ',', '$', '=', '(', ')', '*'.
auto const token_def = lexeme[+(char_ - char_(" \n,$=()*"))];
auto const name_def = lexeme[alpha >> *alnum];
auto const item_start_def = x3::omit[name >> (lit('=') | lit('('))];
auto const repeat_def = lexeme[+digit >> lit('*')];
auto const value_def = !item_start >> -repeat >> token;
auto const subscript_def = token;
auto const value_list_def = value % ',';
auto const item_def = name >> -(lit('(') > (subscript % ',') > lit(')')) >> lit('=') > value_list;

BOOST_SPIRIT_DEFINE(name, item, item_start, value, subscript, token, repeat, value_list)

}  // namespace dynalist::namelist::grammar
