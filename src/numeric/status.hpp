// What a numeric segment returns (Spectra's compute()/info() style): its result, or the
// input faults that stopped it, each naming a variable and its subscripts. The deck layer
// turns those into diagnostics at the values' cards (deck::report_faults). Exceptions are
// for misuse only: asking a failed outcome for its value throws std::logic_error.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/input_fault.hpp"

namespace dynalist::numeric {

using model::InputFault;
using model::InputFaults;

enum class Status { ok, input_error };

// The fault of variable(i, j) (1-based subscripts).
inline InputFault fault(std::string variable, int i, int j, std::string message) {
  InputFault f;
  f.variable = std::move(variable);
  f.i = i;
  f.j = j;
  f.message = std::move(message);
  return f;
}

template <class T>
class Outcome {
 public:
  Outcome(T value) : value_(std::move(value)) {}  // NOLINT: a result converts implicitly
  // Failed: `faults` is not empty.
  explicit Outcome(InputFaults faults) : faults_(std::move(faults)) {}

  Status info() const { return value_ ? Status::ok : Status::input_error; }
  bool ok() const { return value_.has_value(); }
  const InputFaults& faults() const { return faults_; }

  T& value() & { return checked(); }
  const T& value() const& { return const_cast<Outcome*>(this)->checked(); }
  T&& value() && { return std::move(checked()); }

 private:
  T& checked() {
    if (!value_) throw std::logic_error("numeric: the value of a computation that failed");
    return *value_;
  }
  std::optional<T> value_;
  InputFaults faults_;
};

}  // namespace dynalist::numeric
