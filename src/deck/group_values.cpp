// GroupValues: a NAMELIST group's assignments folded by variable, FORTRAN storage order.
#include "deck/group_values.hpp"

#include <climits>
#include <cmath>
#include <limits>

#include "namelist/repair.hpp"

namespace dynalist::deck {

std::string names_of(std::span<const VarSpec> vars) {
  std::string out;
  for (const auto& v : vars) {
    if (!out.empty()) out += ", ";
    out += v.name;
  }
  return out;
}

namespace {
const char* rank_word(int rank) {
  return rank == 0 ? "a scalar" : rank == 1 ? "a vector" : "a matrix";
}
std::string element(const std::string& name, long long i, long long j, int rank) {
  if (rank == 1) return name + "(" + std::to_string(i) + ")";
  return name + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
}
}  // namespace

GroupValues::GroupValues(const namelist::Group& group, std::span<const VarSpec> vars,
                         card::Reporter& report, Origins& origins)
    : group_(group), vars_(vars), report_(report), origins_(origins) {
  for (const auto& item : group.items) {
    const VarSpec* s = spec(item.name);
    if (!s) {
      // A misread letter (NIYPE for NTYPE): the hint names the one name a letter away, or
      // all of them when there are several (ISYMX: ISYMC or ISYMK), and then guesses none.
      std::vector<std::string_view> names;
      for (const auto& v : vars) names.emplace_back(v.name);
      const std::vector<std::string> near = namelist::repair::one_edit_from(item.name, names);
      std::optional<diag::FixIt> fix;
      if (near.size() == 1) fix = diag::FixIt{item.where, item.name, near[0]};
      report_.error(item.where,
                    "unknown name " + item.name + " in $" + group.name + " (its names are " +
                        names_of(vars) + ")",
                    namelist::repair::did_you_mean(near), std::move(fix));
      continue;
    }
    if (!item.valid || !subscripts_ok(item, *s)) continue;
    items_[item.name].push_back(&item);
  }
}

const VarSpec* GroupValues::spec(const std::string& name) const {
  for (const auto& v : vars_)
    if (name == v.name) return &v;
  return nullptr;
}

bool GroupValues::subscripts_ok(const namelist::Item& item, const VarSpec& s) {
  const std::size_t n = item.subscripts.size();
  const bool ok = n == 0 || (s.rank == 1 && n == 1) || (s.rank == 2 && n == 2);
  if (!ok) {
    report_.error(item.where, item.name + " is " + rank_word(s.rank) + ": " +
                                  (s.rank == 0 ? std::string("no subscript allowed")
                                               : "give " + std::to_string(s.rank) + " subscript" +
                                                     (s.rank == 2 ? "s" : "") + " or none") +
                                  ", not " + std::to_string(n));
  }
  return ok;
}

diag::SourceRef GroupValues::where(const std::string& name) const {
  auto it = items_.find(name);
  if (it == items_.end() || it->second.empty()) return group_.where;
  return it->second.back()->where;
}

std::optional<std::string> GroupValues::repaired(const namelist::Value& v, const VarSpec& s,
                                                 long long room) const {
  if (v.repeat != 1) return std::nullopt;  // r*c: c stands for r values already
  namelist::repair::ValueRules rules;
  rules.integer_only = s.type == VarType::integer;
  rules.room = room;
  rules.may_end_in_comma = !v.followed_by_comma;
  return namelist::repair::value_list(v.text, rules);
}

template <class T>
bool GroupValues::convert(const namelist::Value& v, const VarSpec& s, T& out, long long room) {
  if (!v.literal.valid()) {
    // Reported by the grammar, with a hint from the text alone; this layer knows the type
    // and the room, so its hint stands instead (none if the text's does not fit them).
    if (v.diagnostic != namelist::Value::kNoDiagnostic) {
      const auto fixed = repaired(v, s, room);
      report_.sink().set_hint(
          v.diagnostic, fixed ? namelist::repair::did_you_mean_text(*fixed) : "",
          fixed ? namelist::repair::fixit(v.where, v.text, *fixed) : std::nullopt);
    }
    return false;
  }
  if (s.type == VarType::integer) {
    if (!v.literal.is_integer()) {
      const std::string message = std::string(s.name) + " is INTEGER: the real constant '" +
                                  v.text + "' is not allowed (write an integer constant)";
      if (const auto fixed = repaired(v, s, room))  // NJ=4. for NJ=4, NMODE2(1)=4.0 for 4,0
        report_.error(v.where, message, namelist::repair::did_you_mean_text(*fixed),
                      namelist::repair::fixit(v.where, v.text, *fixed));
      else
        report_.error(v.where, message);
      return false;
    }
    if (v.literal.integer > INT_MAX || v.literal.integer < INT_MIN) {
      report_.error(v.where, std::string(s.name) + ": " + v.text + " is out of the integer range");
      return false;
    }
    out = static_cast<T>(v.literal.integer);
    return true;
  }
  out = static_cast<T>(v.literal.real);  // an integer constant in a REAL variable: converted
  return true;
}

template <class T>
std::optional<T> GroupValues::scalar(const std::string& name) {
  auto it = items_.find(name);
  if (it == items_.end()) return std::nullopt;
  const VarSpec& s = *spec(name);
  std::optional<T> result;
  const namelist::Item* previous = nullptr;
  for (const namelist::Item* item : it->second) {
    if (item->count() != 1) {
      report_.error(item->values.size() > 1 ? item->values[1].where : item->where,
                    name + " is a scalar: give one value, not " + std::to_string(item->count()));
      continue;
    }
    if (previous) {
      report_.warning(item->where, name + " is given again (first on card " +
                                       std::to_string(previous->where.card) +
                                       "); the later value stands");
    }
    previous = item;
    T v{};
    if (convert(item->values[0], s, v, 1)) {
      result = v;
      origins_.set(name, 1, 1, item->values[0].where);
    }
  }
  return result;
}

std::optional<int> GroupValues::integer(const std::string& name) {
  return scalar<int>(name);
}

std::optional<double> GroupValues::real(const std::string& name) {
  return scalar<double>(name);
}

long long GroupValues::vector_extent(const std::string& name) const {
  auto it = items_.find(name);
  if (it == items_.end()) return 0;
  long long extent = 0;
  for (const namelist::Item* item : it->second) {
    const long long first = item->subscripts.empty() ? 1 : item->subscripts[0].value;
    extent = std::max(extent, first + item->count() - 1);
  }
  return extent;
}

long long GroupValues::matrix_max_column(const std::string& name) const {
  auto it = items_.find(name);
  if (it == items_.end()) return 0;
  long long extent = 0;
  for (const namelist::Item* item : it->second)
    extent = std::max(extent, item->subscripts.empty() ? 1 : item->subscripts[1].value);
  return extent;
}

template <class T>
long long GroupValues::fill_vector(const std::string& name, std::vector<T>& out,
                                   const Extent& length) {
  auto it = items_.find(name);
  if (it == items_.end()) return 0;
  const VarSpec& s = *spec(name);
  const long long n = static_cast<long long>(out.size());
  std::vector<char> seen(out.size(), 0);
  long long distinct = 0;
  for (const namelist::Item* item : it->second) {
    long long k = item->subscripts.empty() ? 1 : item->subscripts[0].value;
    if (k > n) {
      report_.error(item->subscripts.empty() ? item->where : item->subscripts[0].where,
                    element(name, k, 1, 1) + ": subscript out of range 1.." + std::to_string(n) +
                        " (" + length.why + ")");
      continue;
    }
    bool warned = false;
    for (const auto& v : item->values) {
      if (k + v.repeat - 1 > n) {
        report_.error(v.where, name + ": the list runs past the end of " + name + " at element " +
                                   std::to_string(std::max(k, n + 1)) + " (" + name + " has " +
                                   std::to_string(n) + " elements: " + length.why + ")");
        break;
      }
      T value{};
      const long long room = length.from_values ? std::numeric_limits<long long>::max() : n - k + 1;
      const bool ok = convert(v, s, value, room);
      for (long long r = 0; r < v.repeat; ++r, ++k) {
        const auto idx = static_cast<std::size_t>(k - 1);
        if (seen[idx] && !warned) {
          warned = true;
          report_.warning(v.where,
                          element(name, k, 1, 1) + " is given twice; the later value stands");
        }
        if (!seen[idx]) ++distinct;
        seen[idx] = 1;
        if (ok) out[idx] = value;
        origins_.set(name, static_cast<int>(k), 1, v.where);
      }
    }
  }
  return distinct;
}

template <class T>
long long GroupValues::fill_matrix(const std::string& name, Dense<T>& out, const Extent& rows,
                                   const Extent& cols, bool upper_triangle_only,
                                   const char* symmetry_flag) {
  auto it = items_.find(name);
  if (it == items_.end()) return 0;
  const VarSpec& s = *spec(name);
  std::vector<char> seen(out.data.size(), 0);
  long long distinct = 0;
  for (const namelist::Item* item : it->second) {
    const bool sub = !item->subscripts.empty();
    long long i = sub ? item->subscripts[0].value : 1;
    const long long j = sub ? item->subscripts[1].value : 1;
    if (i > out.rows) {
      report_.error(sub ? item->subscripts[0].where : item->where,
                    element(name, i, j, 2) + ": row subscript out of range 1.." +
                        std::to_string(out.rows) + " (" + rows.why + ")");
      continue;
    }
    if (j > out.cols) {
      report_.error(sub ? item->subscripts[1].where : item->where,
                    element(name, i, j, 2) + ": column subscript out of range 1.." +
                        std::to_string(out.cols) + " (" + cols.why + ")");
      continue;
    }
    bool warned = false;
    for (const auto& v : item->values) {
      if (i + v.repeat - 1 > out.rows) {
        report_.error(v.where, name + ": the list runs past row " + std::to_string(out.rows) +
                                   " of column " + std::to_string(j) + " (" + rows.why +
                                   "); a list fills one column only, the rest would go into "
                                   "storage the program never reads");
        break;
      }
      T value{};
      const bool ok = convert(v, s, value, out.rows - i + 1);
      for (long long r = 0; r < v.repeat; ++r, ++i) {
        if (upper_triangle_only && i > j) {
          report_.error(v.where, element(name, i, j, 2) + " is below the diagonal but " +
                                     symmetry_flag +
                                     "=0: give only the upper triangle (it is "
                                     "mirrored)");
          break;
        }
        const std::size_t idx = out.index(static_cast<int>(i - 1), static_cast<int>(j - 1));
        if (seen[idx] && !warned) {
          warned = true;
          report_.warning(v.where,
                          element(name, i, j, 2) + " is given twice; the later value stands");
        }
        if (!seen[idx]) ++distinct;
        seen[idx] = 1;
        if (ok) out.data[idx] = value;
        origins_.set(name, static_cast<int>(i), static_cast<int>(j), v.where);
      }
    }
  }
  return distinct;
}

template long long GroupValues::fill_vector<int>(const std::string&, std::vector<int>&,
                                                 const Extent&);
template long long GroupValues::fill_vector<double>(const std::string&, std::vector<double>&,
                                                    const Extent&);
template long long GroupValues::fill_matrix<int>(const std::string&, Dense<int>&, const Extent&,
                                                 const Extent&, bool, const char*);
template long long GroupValues::fill_matrix<double>(const std::string&, Dense<double>&,
                                                    const Extent&, const Extent&, bool,
                                                    const char*);

}  // namespace dynalist::deck
