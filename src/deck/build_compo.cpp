// $COMPO -> Component: NJ x NJ AMASS/DAMP/STIFF (mirrored when ISYMC/ISYMK=0),
// PHI NJ x (NCON+NRIGS+NFREE), NCORCN the NFREE free coordinates.
#include <array>

#include "deck/build_groups.hpp"
#include "deck/limits.hpp"

namespace dynalist::deck::detail {

namespace {

constexpr std::array<VarSpec, 13> kCompoVars = {{
    {"COMNAM", VarType::real, 0},
    {"NJ", VarType::integer, 0},
    {"IFOUT", VarType::integer, 0},
    {"NCON", VarType::integer, 0},
    {"NRIGS", VarType::integer, 0},
    {"NFREE", VarType::integer, 0},
    {"ISYMC", VarType::integer, 0},
    {"ISYMK", VarType::integer, 0},
    {"AMASS", VarType::real, 2},
    {"DAMP", VarType::real, 2},
    {"STIFF", VarType::real, 2},
    {"NCORCN", VarType::integer, 1},
    {"PHI", VarType::real, 2},
}};

void mirror_upper(Matrix& m, Origins& origins, const std::string& name) {
  for (int j = 0; j < m.cols; ++j)
    for (int i = 0; i < j; ++i) {
      m(j, i) = m(i, j);
      if (origins.has(name, i + 1, j + 1))
        origins.set(name, j + 1, i + 1, origins.of(name, i + 1, j + 1));
    }
}

}  // namespace

Component build_component(const namelist::Group& compo, card::Reporter& report, Origins& origins,
                          const std::optional<JobCard>& job_card) {
  GroupValues v(compo, kCompoVars, report, origins);
  Component c;
  c.comnam = v.real("COMNAM").value_or(0.0);
  const std::optional<int> nj = v.integer("NJ");
  c.ifout = v.integer("IFOUT").value_or(0);
  c.ncon = v.integer("NCON").value_or(0);
  c.nrigs = v.integer("NRIGS").value_or(0);
  c.nfree = v.integer("NFREE").value_or(0);
  c.isymc = v.integer("ISYMC").value_or(1);
  c.isymk = v.integer("ISYMK").value_or(1);

  if (!nj)
    report.error(compo.where, "$COMPO without NJ (the number of coordinates of the component)");
  rules::Faults faults;
  const bool sizes_ok =
      rules::check_component_sizes(nj, c.ncon, c.nrigs, c.nfree, rules::Spelling::deck, faults);
  report_faults(faults, v, origins, report);
  if (nj && *nj >= 1 && *nj <= limits::kMaxNJ) c.nj = *nj;
  const long long ordered = static_cast<long long>(c.ncon) + c.nrigs + c.nfree;
  if (!sizes_ok) return c;  // nothing can be sized
  if (!fits_field_length(limits::component_words(c.nj, ordered),
                         "NJ=" + std::to_string(c.nj) + ", NCON+NRIGS+NFREE=" +
                             std::to_string(ordered) + ": AMASS, DAMP, STIFF and PHI",
                         v.where("NJ"), job_card, report))
    return c;  // refused before the matrices are allocated

  const Extent nj_extent{c.nj, "NJ=" + std::to_string(c.nj)};
  const Extent ordered_extent{ordered, "NCON+NRIGS+NFREE=" + std::to_string(ordered)};
  c.amass = Matrix(c.nj, c.nj);
  c.damp = Matrix(c.nj, c.nj);
  c.stiff = Matrix(c.nj, c.nj);
  c.phi = Matrix(c.nj, static_cast<int>(ordered));
  v.fill_matrix("AMASS", c.amass, nj_extent, nj_extent);
  v.fill_matrix("DAMP", c.damp, nj_extent, nj_extent, c.isymc == 0, "ISYMC");
  v.fill_matrix("STIFF", c.stiff, nj_extent, nj_extent, c.isymk == 0, "ISYMK");
  if (c.isymc == 0) mirror_upper(c.damp, origins, "DAMP");
  if (c.isymk == 0) mirror_upper(c.stiff, origins, "STIFF");
  if (!v.given("AMASS")) report.warning(compo.where, "AMASS not given: the component has no mass");

  if (v.given("PHI")) {
    v.fill_matrix("PHI", c.phi, nj_extent, ordered_extent);
    for (int j = 0; j < c.phi.cols; ++j) {
      bool any = false;
      for (int i = 0; i < c.phi.rows && !any; ++i) any = c.phi(i, j) != 0.0;
      if (!any)
        report.warning(v.where("PHI"), "PHI column " + std::to_string(j + 1) + " is all zero (" +
                                           ordered_extent.why + " columns expected)");
    }
  } else {
    report.error(compo.where, "PHI not given: it maps the " + ordered_extent.why +
                                  " ordered coordinates to the NJ spatial ones");
  }

  c.ncorcn.assign(static_cast<std::size_t>(c.nfree), 0);
  if (c.nfree > 0 && !v.given("NCORCN")) {
    report.error(v.where("NFREE"), "NFREE=" + std::to_string(c.nfree) +
                                       " but NCORCN (the free coordinates) is not given");
  } else if (v.given("NCORCN")) {
    rules::Faults ncorcn;
    const long long given = v.vector_extent("NCORCN");
    if (given > c.nfree) {
      rules::count_mismatch("NCORCN", given, "values", "NFREE", c.nfree, "NCORCN",
                            rules::Spelling::deck, ncorcn);
    } else {
      const long long distinct =
          v.fill_vector("NCORCN", c.ncorcn, {c.nfree, "NFREE=" + std::to_string(c.nfree)});
      rules::count_mismatch("NCORCN", distinct, "values", "NFREE", c.nfree, "NCORCN",
                            rules::Spelling::deck, ncorcn);
      rules::check_free_coordinates(c.ncorcn, c.nj, distinct != c.nfree, rules::Spelling::deck,
                                    ncorcn);
    }
    report_faults(ncorcn, v, origins, report);
  }
  return c;
}

}  // namespace dynalist::deck::detail
