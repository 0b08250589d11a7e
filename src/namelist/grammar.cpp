// The one translation unit that instantiates the grammar (X3 compile times are long).
#include "namelist/grammar_def.hpp"

namespace dynalist::namelist::grammar {
BOOST_SPIRIT_INSTANTIATE(name_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(item_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(item_start_type, iterator_type, context_type)
}  // namespace dynalist::namelist::grammar

namespace dynalist::namelist {
grammar::name_type const& name() {
  return grammar::name;
}
grammar::item_type const& item() {
  return grammar::item;
}
grammar::item_start_type const& item_start() {
  return grammar::item_start;
}
}  // namespace dynalist::namelist
