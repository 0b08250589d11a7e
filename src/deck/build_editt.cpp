// $EDITT -> Segment2: NMODE2 (one per component on the file: its length is the number
// of values given; the file check is segment 2's), MODES (max NMODE2) x len(NMODE2).
#include <algorithm>
#include <array>

#include "deck/build_groups.hpp"

namespace dynalist::deck::detail {

namespace {
constexpr std::array<VarSpec, 2> kEdittVars = {{
    {"NMODE2", VarType::integer, 1},
    {"MODES", VarType::integer, 2},
}};
}  // namespace

Segment2 build_edit(const namelist::Group& editt, card::Reporter& report, Origins& origins) {
  GroupValues v(editt, kEdittVars, report, origins);
  Segment2 s;
  if (!v.given("NMODE2")) {
    report.error(editt.where, "$EDITT without NMODE2 (the number of modes kept of each component)");
    return s;
  }
  const long long n = v.vector_extent("NMODE2");
  rules::Faults faults;
  if (!rules::check_mode_counts_length(n, "NMODE2", rules::Spelling::deck, faults)) {
    report_faults(faults, v, origins, report);
    return s;
  }
  s.nmode2.assign(static_cast<std::size_t>(n), 0);
  v.fill_vector("NMODE2", s.nmode2, {n, "the number of values given", true});
  rules::check_mode_counts(s.nmode2, rules::Spelling::deck, faults);
  report_faults(faults, v, origins, report);
  const int max_modes = s.nmode2.empty() ? 0 : *std::max_element(s.nmode2.begin(), s.nmode2.end());
  IntMatrix modes(max_modes, static_cast<int>(n));
  v.fill_matrix("MODES", modes, {max_modes, "the largest NMODE2 is " + std::to_string(max_modes)},
                {n, "NMODE2 has " + std::to_string(n) + " elements"});
  s.modes.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const int kept = s.nmode2[static_cast<std::size_t>(i)];
    for (int k = 0; k < kept; ++k) {
      const int mode = modes(k, i);
      if (mode < 1) {
        const diag::SourceRef at = origins.has("MODES", k + 1, i + 1)
                                       ? origins.of("MODES", k + 1, i + 1)
                                       : origins.of("NMODE2", i + 1);
        report.error(at, "MODES(" + std::to_string(k + 1) + "," + std::to_string(i + 1) + ")" +
                             (mode == 0 ? " is not given"
                                        : std::string("=").append(std::to_string(mode)) +
                                              " is not a mode number") +
                             ": NMODE2(" + std::to_string(i + 1) + ")=" + std::to_string(kept) +
                             " modes are kept of component " + std::to_string(i + 1));
      }
      s.modes[static_cast<std::size_t>(i)].push_back(mode);
    }
    for (int k = kept; k < max_modes; ++k)
      if (origins.has("MODES", k + 1, i + 1))
        report.warning(origins.of("MODES", k + 1, i + 1),
                       "MODES(" + std::to_string(k + 1) + "," + std::to_string(i + 1) +
                           ") is beyond NMODE2(" + std::to_string(i + 1) +
                           ")=" + std::to_string(kept) + "; ignored");
  }
  return s;
}

}  // namespace dynalist::deck::detail
