// Segment 2: the mode edit. Component i of the file keeps MODES(1..NMODE2(i), i), in the
// order listed. Every fault is returned (naming the NMODE2 or MODES element), so one run
// shows them all.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "numeric/segments.hpp"

namespace dynalist::numeric {

namespace {

std::string component_label(const ComponentData& c, std::size_t i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "component %zu (COMNAM %.2f)", i + 1, c.name);
  return buf;
}

}  // namespace

Outcome<std::vector<ComponentData>> edit_modes(const std::vector<ComponentData>& file,
                                               const model::Segment2& s) {
  using Edited = Outcome<std::vector<ComponentData>>;
  InputFaults faults;
  if (s.nmode2.size() != file.size()) {
    faults.push_back(fault("NMODE2", 1, 1,
                           "NMODE2 has " + std::to_string(s.nmode2.size()) +
                               " value(s); the component data file has " +
                               std::to_string(file.size()) + " component(s)"));
    return Edited(std::move(faults));
  }
  for (std::size_t i = 0; i < file.size(); ++i) {
    const int keep = s.nmode2[i], have = file[i].mode_count();
    const int col = static_cast<int>(i) + 1;
    if (keep < 0 || keep > have) {
      faults.push_back(fault("NMODE2", col, 1,
                             "NMODE2(" + std::to_string(col) + ") = " + std::to_string(keep) +
                                 ": " + component_label(file[i], i) + " has " +
                                 std::to_string(have) + " mode(s)"));
      continue;
    }
    const std::vector<int> none;
    const std::vector<int>& modes = i < s.modes.size() ? s.modes[i] : none;
    if (static_cast<int>(modes.size()) < keep) {
      faults.push_back(fault("NMODE2", col, 1,
                             "NMODE2(" + std::to_string(col) + ") = " + std::to_string(keep) +
                                 " but only " + std::to_string(modes.size()) +
                                 " MODES value(s) given for " + component_label(file[i], i)));
      continue;
    }
    std::vector<bool> seen(static_cast<std::size_t>(have) + 1, false);
    for (int k = 0; k < keep; ++k) {
      const int m = modes[static_cast<std::size_t>(k)];
      // Formatted only for an error: a speed sweep edits the truck's modes at every speed.
      auto what = [&] {
        return "MODES(" + std::to_string(k + 1) + "," + std::to_string(col) +
               ") = " + std::to_string(m);
      };
      if (m < 1 || m > have) {
        faults.push_back(fault("MODES", k + 1, col,
                               what() + ": " + component_label(file[i], i) + " has modes 1 to " +
                                   std::to_string(have)));
      } else if (seen[static_cast<std::size_t>(m)]) {
        faults.push_back(fault("MODES", k + 1, col, what() + ": mode repeated"));
      } else {
        seen[static_cast<std::size_t>(m)] = true;
      }
    }
  }
  if (!faults.empty()) return Edited(std::move(faults));

  std::vector<ComponentData> edited;
  edited.reserve(file.size());
  for (std::size_t i = 0; i < file.size(); ++i) {
    const ComponentData& c = file[i];
    ComponentData e = c;
    const int keep = s.nmode2[i];
    const int rows = c.eigenvectors.rows;
    e.eigenvalues.clear();
    e.original_mode_numbers.clear();
    e.eigenvectors = ComplexMatrix(rows, keep);
    for (int k = 0; k < keep; ++k) {
      const int m = s.modes[i][static_cast<std::size_t>(k)];
      const auto src = static_cast<std::size_t>(m - 1);
      e.eigenvalues.push_back(c.eigenvalues[src]);
      // Editing an edited file keeps the segment-1 numbers.
      e.original_mode_numbers.push_back(c.original_mode_numbers.size() == c.eigenvalues.size()
                                            ? c.original_mode_numbers[src]
                                            : m);
      for (int r = 0; r < rows; ++r) e.eigenvectors(r, k) = c.eigenvectors(r, m - 1);
    }
    edited.push_back(std::move(e));
  }
  return edited;
}

}  // namespace dynalist::numeric
