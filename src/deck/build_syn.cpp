// $SYN -> Segment3: PRENAM (NCOMP names), G NROWG x (length of IARANG, or the highest
// column given when IARANG is absent), IARANG a permutation of 1..(columns of G).
#include <array>

#include "deck/build_groups.hpp"
#include "deck/group_values.hpp"
#include "deck/limits.hpp"

namespace dynalist::deck::detail {

namespace {
constexpr std::array<VarSpec, 6> kSynVars = {{
    {"IFOUT", VarType::integer, 0},
    {"NCOMP", VarType::integer, 0},
    {"NROWG", VarType::integer, 0},
    {"PRENAM", VarType::real, 1},
    {"G", VarType::real, 2},
    {"IARANG", VarType::integer, 1},
}};
}  // namespace

Segment3 build_synthesis(const namelist::Group& syn, card::Reporter& report, Origins& origins,
                         const std::optional<JobCard>& job_card) {
  GroupValues v(syn, kSynVars, report, origins);
  Segment3 s;
  s.ifout = v.integer("IFOUT").value_or(0);
  const std::optional<int> ncomp = v.integer("NCOMP");
  const std::optional<int> nrowg = v.integer("NROWG");
  bool ok = true;
  if (!ncomp) {
    report.error(syn.where, "$SYN without NCOMP (the number of component instances)");
    ok = false;
  } else if (*ncomp < 1 || *ncomp > limits::kMaxComponents) {
    report.error(v.where("NCOMP"), "NCOMP=" + std::to_string(*ncomp) + " is out of range 1.." +
                                       std::to_string(limits::kMaxComponents));
    ok = false;
  }
  if (!nrowg) {
    report.error(syn.where, "$SYN without NROWG (the number of rows of G)");
    ok = false;
  } else if (*nrowg < 1 || *nrowg > limits::kMaxRowsG) {
    report.error(v.where("NROWG"), "NROWG=" + std::to_string(*nrowg) + " is out of range 1.." +
                                       std::to_string(limits::kMaxRowsG));
    ok = false;
  }

  if (ok) {
    s.ncomp = *ncomp;
    s.prenam.assign(static_cast<std::size_t>(s.ncomp), 0.0);
    if (!v.given("PRENAM")) {
      report.error(v.where("NCOMP"), "NCOMP=" + std::to_string(s.ncomp) +
                                         " but PRENAM (the component names) is not given");
    } else {
      const long long given = v.vector_extent("PRENAM");
      const long long distinct =
          v.fill_vector("PRENAM", s.prenam, {s.ncomp, "NCOMP=" + std::to_string(s.ncomp)});
      if (given <= s.ncomp && distinct != s.ncomp)
        report.error(v.where("PRENAM"), "PRENAM has " + std::to_string(distinct) +
                                            " names but NCOMP=" + std::to_string(s.ncomp));
    }
  }

  // Columns of G: IARANG's length when given, else the highest column assigned.
  long long cols = 0;
  std::string cols_why;
  if (v.given("IARANG")) {
    cols = v.vector_extent("IARANG");
    cols_why = "IARANG has " + std::to_string(cols) + " elements";
  } else {
    cols = v.matrix_max_column("G");
    cols_why = "the highest column of G given (IARANG is not given)";
    report.error(syn.where, "$SYN without IARANG (the order of G's columns)");
  }
  if (cols > limits::kMaxColumnsG) {
    report.error(v.given("IARANG") ? v.where("IARANG") : v.where("G"),
                 "G would have " + std::to_string(cols) + " columns; at most " +
                     std::to_string(limits::kMaxColumnsG));
    return s;
  }
  if (v.given("IARANG")) {
    s.iarang.assign(static_cast<std::size_t>(cols), 0);
    v.fill_vector("IARANG", s.iarang, {cols, "the number of values given", true});
    std::vector<int> where_seen(static_cast<std::size_t>(cols), 0);
    for (std::size_t k = 0; k < s.iarang.size(); ++k) {
      const int value = s.iarang[k];
      const diag::SourceRef at = origins.of("IARANG", static_cast<int>(k) + 1);
      const std::string el = "IARANG(" + std::to_string(k + 1) + ")=" + std::to_string(value);
      if (value < 1 || value > cols) {
        report.error(at, el + " is out of range 1.." + std::to_string(cols) +
                             ": IARANG must be a permutation of 1.." + std::to_string(cols));
      } else if (where_seen[static_cast<std::size_t>(value - 1)]) {
        report.error(at, el + " repeats IARANG(" +
                             std::to_string(where_seen[static_cast<std::size_t>(value - 1)]) +
                             "): IARANG must be a permutation of 1.." + std::to_string(cols));
      } else {
        where_seen[static_cast<std::size_t>(value - 1)] = static_cast<int>(k) + 1;
      }
    }
  }
  if (!ok) return s;
  s.nrowg = *nrowg;
  if (cols < s.nrowg) {
    report.error(v.where("NROWG"), "NROWG=" + std::to_string(s.nrowg) + " but G has only " +
                                       std::to_string(cols) + " columns (" + cols_why +
                                       "); G needs at least NROWG columns");
    return s;
  }
  if (static_cast<long long>(s.nrowg) * cols > limits::kMaxElementsG) {
    report.error(v.where("NROWG"), "G would have " + std::to_string(s.nrowg * cols) +
                                       " elements; at most " +
                                       std::to_string(limits::kMaxElementsG));
    return s;
  }
  if (!fits_field_length(
          static_cast<long long>(s.nrowg) * cols,
          "G (NROWG=" + std::to_string(s.nrowg) + " x " + std::to_string(cols) + " columns)",
          v.where("NROWG"), job_card, report))
    return s;
  if (!v.given("G")) {
    report.error(syn.where, "$SYN without G (the constraint matrix)");
    return s;
  }
  s.g = Matrix(s.nrowg, static_cast<int>(cols));
  v.fill_matrix("G", s.g, {s.nrowg, "NROWG=" + std::to_string(s.nrowg)}, {cols, cols_why});
  return s;
}

}  // namespace dynalist::deck::detail
