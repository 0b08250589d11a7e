// $SYN -> Segment3: PRENAM (NCOMP names), G NROWG x (length of IARANG, or the highest
// column given when IARANG is absent), IARANG a permutation of 1..(columns of G).
#include <array>

#include "deck/build_groups.hpp"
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
  rules::Faults faults;
  bool ok = ncomp && nrowg;
  if (!ncomp)
    report.error(syn.where, "$SYN without NCOMP (the number of component instances)");
  else if (!rules::in_range("NCOMP", 0, *ncomp, 1, limits::kMaxComponents, "",
                            rules::Spelling::deck, faults))
    ok = false;
  report_faults(faults, v, origins, report);
  if (!nrowg)
    report.error(syn.where, "$SYN without NROWG (the number of rows of G)");
  else if (!rules::in_range("NROWG", 0, *nrowg, 1, limits::kMaxRowsG, "", rules::Spelling::deck,
                            faults))
    ok = false;
  report_faults(faults, v, origins, report);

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
      if (given <= s.ncomp)
        rules::count_mismatch("PRENAM", distinct, "names", "NCOMP", s.ncomp, "PRENAM",
                              rules::Spelling::deck, faults);
      report_faults(faults, v, origins, report);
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
  if (!rules::check_g_columns(cols, v.given("IARANG") ? "IARANG" : "G", faults)) {
    report_faults(faults, v, origins, report);
    return s;
  }
  if (v.given("IARANG")) {
    s.iarang.assign(static_cast<std::size_t>(cols), 0);
    v.fill_vector("IARANG", s.iarang, {cols, "the number of values given", true});
    rules::check_permutation(s.iarang, false, rules::Spelling::deck, faults);
  }
  report_faults(faults, v, origins, report);
  if (!ok) return s;
  s.nrowg = *nrowg;
  if (cols < s.nrowg) {
    report.error(v.where("NROWG"), "NROWG=" + std::to_string(s.nrowg) + " but G has only " +
                                       std::to_string(cols) + " columns (" + cols_why +
                                       "); G needs at least NROWG columns");
    return s;
  }
  if (!rules::check_g_elements(s.nrowg, cols, "NROWG", faults)) {
    report_faults(faults, v, origins, report);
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
