// Fusion adaptation of the syntax tree, kept apart from ast.hpp (as in X3's rexpr example)
// so that users of the tree need not see Fusion.
#pragma once

#include <boost/fusion/include/adapt_struct.hpp>

#include "namelist/ast.hpp"

BOOST_FUSION_ADAPT_STRUCT(dynalist::namelist::ast::Value, repeat, text)
BOOST_FUSION_ADAPT_STRUCT(dynalist::namelist::ast::Subscript, text)
BOOST_FUSION_ADAPT_STRUCT(dynalist::namelist::ast::Item, name, subscripts, values)
