// The values one NAMELIST group assigns, by variable, with FORTRAN NAMELIST semantics:
// the later value of a scalar stands; an array list fills consecutive storage in
// column-major order from its subscript and must not run past the last row of its column.
// Arrays are filled only once the group's scalars are known (FORTRAN declares them with
// their maximum dimensions, so NJ may follow AMASS in the group). Every error names the
// card and column of the item or value that carries the bad value.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "card/reporter.hpp"
#include "deck/model.hpp"
#include "namelist/input.hpp"

namespace dynalist::deck {

enum class VarType { integer, real };

struct VarSpec {
  const char* name;
  VarType type;
  int rank;  // 0 scalar, 1 vector, 2 matrix
};

// How an array's dimension came about, for the messages ("NJ=4").
struct Extent {
  long long size = 0;
  std::string why;     // e.g. "NJ=4", "NCON+NRIGS+NFREE=4", "the values given"
  bool from_values{};  // the values given set the size (then any number of them fits)
};

class GroupValues {
 public:
  GroupValues(const namelist::Group& group, std::span<const VarSpec> vars, card::Reporter& report,
              Origins& origins);

  bool given(const std::string& name) const { return items_.count(name) != 0; }
  // Where the variable was (last) assigned; the group head if never.
  diag::SourceRef where(const std::string& name) const;

  // Scalars; the later assignment stands. Integer scalars must fit an int.
  std::optional<int> integer(const std::string& name);
  std::optional<double> real(const std::string& name);

  // Highest 1-based element a vector's lists reach (its length when that is "the number
  // of values given"); for a matrix the highest column.
  long long vector_extent(const std::string& name) const;
  long long matrix_max_column(const std::string& name) const;

  // Fill from the lists; out is already sized. Count of distinct elements assigned.
  template <class T>
  long long fill_vector(const std::string& name, std::vector<T>& out, const Extent& length);
  template <class T>
  long long fill_matrix(const std::string& name, Dense<T>& out, const Extent& rows,
                        const Extent& cols, bool upper_triangle_only = false,
                        const char* symmetry_flag = nullptr);

  const VarSpec* spec(const std::string& name) const;
  card::Reporter& report() { return report_; }
  const namelist::Group& group() const { return group_; }

 private:
  // room: how many values fit from v on (repair hints only).
  template <class T>
  bool convert(const namelist::Value& v, const VarSpec& s, T& out, long long room);
  // The repair of v's text as a list of values of s's type, at most room of them.
  std::optional<std::string> repaired(const namelist::Value& v, const VarSpec& s,
                                      long long room) const;
  template <class T>
  std::optional<T> scalar(const std::string& name);
  bool subscripts_ok(const namelist::Item& item, const VarSpec& s);

  const namelist::Group& group_;
  std::span<const VarSpec> vars_;
  card::Reporter& report_;
  Origins& origins_;
  std::map<std::string, std::vector<const namelist::Item*>> items_;
};

// "$COMPO: COMNAM, NJ, ..." for unknown-name messages.
std::string names_of(std::span<const VarSpec> vars);

}  // namespace dynalist::deck
