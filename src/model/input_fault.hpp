// An input value that a numeric segment rejects, named by its variable and subscripts
// only: whoever knows where the value came from (deck::Origins) names its card and column.
#pragma once

#include <string>
#include <vector>

namespace dynalist::model {

struct InputFault {
  std::string variable;  // "IARANG", "G", ...
  int i = 1, j = 1;      // 1-based subscripts (1 for scalars and vectors' second)
  std::string message;   // the complete text of the error
  // Named instead when the input has no origin for variable(i, j) (a model without AMASS).
  std::string fallback;
};

using InputFaults = std::vector<InputFault>;

}  // namespace dynalist::model
