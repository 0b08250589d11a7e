// The grammar's error handler: it keeps the position of every tagged node (through
// x3::annotate_on_success) and the first expectation failure of a parse, so the driver
// can report it with card and column (card::DataText::locate) and then recover.
#pragma once

#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::namelist {

namespace x3 = boost::spirit::x3;

using iterator_type = std::string_view::const_iterator;

class ErrorHandler {
 public:
  struct Failure {
    iterator_type where;
    std::string expected;  // what the grammar expected there ("')'", "value", ...)
  };

  ErrorHandler(iterator_type first, iterator_type last) : cache_(first, last) {}

  // Called by x3::annotate_on_success for every node of a rule tagged with it.
  template <class AST>
  void tag(AST& ast, iterator_type first, iterator_type last) {
    cache_.annotate(ast, first, last);
  }
  // Offset of a tagged node in the grammar text.
  std::size_t offset_of(const x3::position_tagged& node) const {
    return static_cast<std::size_t>(cache_.position_of(node).begin() - cache_.first());
  }
  std::size_t offset_of(iterator_type it) const {
    return static_cast<std::size_t>(it - cache_.first());
  }

  void expectation_failed(iterator_type where, std::string expected) {
    if (!failure_) failure_ = Failure{where, std::move(expected)};
  }
  std::optional<Failure> take_failure() {
    auto f = std::move(failure_);
    failure_.reset();
    return f;
  }

 private:
  x3::position_cache<std::vector<iterator_type>> cache_;
  std::optional<Failure> failure_;
};

}  // namespace dynalist::namelist
