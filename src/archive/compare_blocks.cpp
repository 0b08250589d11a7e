// Segment 1's component blocks and segment 3's input (NCOMP, NROWG, PRENAM, G, IARANG):
// a component goes to the rerun component most of its numbers agree with (its name among
// them), the first one left on a tie; matrix rows and columns of G by their ROW / COLUMN
// number, else by order; segment 3's blocks by order.
#include <cmath>
#include <map>
#include <optional>

#include "archive/comparer.hpp"

namespace dynalist::archive::detail {

namespace {

std::string ranges(const std::vector<int>& numbers) {
  std::string out;
  for (std::size_t k = 0; k < numbers.size();) {
    std::size_t e = k;
    while (e + 1 < numbers.size() && numbers[e + 1] == numbers[e] + 1) ++e;
    if (!out.empty()) out += ", ";
    out += std::to_string(numbers[k]);
    if (e > k) out += "-" + std::to_string(numbers[e]);
    k = e + 1;
  }
  return out;
}

// A matrix listed by rows (or G by columns: row_word "column", entry_word "row").
void compare_matrix(Comparer& c, const Matrix& a, const Matrix& r, const std::string& block,
                    const char* row_word, const char* entry_word) {
  if (!a.present) {
    if (r.present) c.missing(block);
    return;
  }
  // A row number may repeat in a damaged listing: the k-th row of a number matches the k-th.
  std::map<int, std::vector<std::size_t>> by_number;
  for (std::size_t j = 0; j < r.rows.size(); ++j) by_number[r.rows[j].number].push_back(j);
  std::vector<bool> used(r.rows.size(), false);
  std::size_t next = 0;
  for (const Row& row : a.rows) {
    std::optional<std::size_t> j;
    if (auto it = by_number.find(row.number); it != by_number.end()) {
      for (std::size_t candidate : it->second) {
        if (!used[candidate]) {
          j = candidate;
          break;
        }
      }
    }
    while (!j && next < r.rows.size()) {
      if (!used[next]) j = next;
      ++next;
    }
    if (j) {
      used[*j] = true;
      next = std::max(next, *j + 1);
    }
    const int shown = j ? r.rows[*j].number : row.number;
    const std::string place = block + ", " + row_word + " " + std::to_string(shown);
    const std::string absent = j ? "" : " (the rerun has no such " + std::string(row_word) + ")";
    c.sequence(block, row.values, j ? &r.rows[*j].values : nullptr, place,
               [&](int k) { return place + ", " + entry_word + " " + std::to_string(k) + absent; });
  }
  std::vector<int> lacking;
  for (std::size_t j = 0; j < r.rows.size(); ++j)
    if (!used[j]) lacking.push_back(r.rows[j].number);
  if (!lacking.empty())
    c.missing(block + ": " + std::string(row_word) + (lacking.size() > 1 ? "s " : " ") +
              ranges(lacking));
}

void compare_list(Comparer& c, const std::optional<std::vector<Number>>& a,
                  const std::optional<std::vector<Number>>& r, const std::string& block) {
  if (!a) {
    if (r && !r->empty()) c.missing(block);
    return;
  }
  c.sequence(block, *a, r ? &*r : nullptr, block,
             [&](int k) { return block + ", entry " + std::to_string(k); });
}

void compare_count(Comparer& c, const std::optional<Number>& a, const std::optional<Number>& r,
                   const std::string& block, const std::string& what) {
  if (a)
    c.number(block, what, *a, r ? &*r : nullptr);
  else if (r)
    c.missing(what);
}

// How many of a's numbers agree with r's at the same place (names, counts, matrix rows
// by number, free coordinates): what pairs an archive component with a rerun one, so that
// a name misread (or a component printed out of order) still finds its block.
int agreement(const ComponentBlock& a, const ComponentBlock& r, double rtol) {
  int n = 0;
  auto one = [&](const std::optional<Number>& x, const std::optional<Number>& y) {
    n += x && y && classify(*x, *y, rtol, nullptr) != Verdict::different;
  };
  auto many = [&](const std::vector<Number>& x, const std::vector<Number>& y) {
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k)
      n += classify(x[k], y[k], rtol, nullptr) != Verdict::different;
  };
  // The k-th row of a number against the k-th of that number (a damaged listing may repeat one).
  auto matrix = [&](const Matrix& x, const Matrix& y) {
    std::map<int, int> seen;
    for (const Row& row : x.rows) {
      int k = seen[row.number]++;
      for (const Row& other : y.rows) {
        if (other.number == row.number && k-- == 0) {
          many(row.values, other.values);
          break;
        }
      }
    }
  };
  one(a.name, r.name);
  one(a.nj, r.nj);
  one(a.ncon, r.ncon);
  one(a.nrigs, r.nrigs);
  one(a.nfree, r.nfree);
  matrix(a.amass, r.amass);
  matrix(a.damp, r.damp);
  matrix(a.stiff, r.stiff);
  matrix(a.phi, r.phi);
  if (a.free_coordinates && r.free_coordinates) many(*a.free_coordinates, *r.free_coordinates);
  return n;
}

void compare_component(Comparer& c, const ComponentBlock& a, const ComponentBlock& r,
                       const std::string& name) {
  const std::string of = " of component " + name;
  const std::string head = "component " + name;
  compare_count(c, a.name, r.name, head, "the name" + of);
  compare_count(c, a.nj, r.nj, head, "NJ" + of);
  compare_count(c, a.ncon, r.ncon, head, "NCON" + of);
  compare_count(c, a.nrigs, r.nrigs, head, "NRIGS" + of);
  compare_count(c, a.nfree, r.nfree, head, "NFREE" + of);
  compare_matrix(c, a.amass, r.amass, "AMASS" + of, "row", "column");
  compare_matrix(c, a.damp, r.damp, "DAMP" + of, "row", "column");
  compare_matrix(c, a.stiff, r.stiff, "STIFF" + of, "row", "column");
  compare_matrix(c, a.phi, r.phi, "PHI" + of, "row", "column");
  compare_list(c, a.free_coordinates, r.free_coordinates, "the free coordinates" + of);
}

}  // namespace

void compare_components(Comparer& c, const Listing& archive, const Listing& rerun) {
  static const ComponentBlock none;
  std::vector<bool> used(rerun.components.size(), false);
  for (std::size_t k = 0; k < archive.components.size(); ++k) {
    const ComponentBlock& a = archive.components[k];
    // The rerun component that most of its numbers agree with; on a tie, the one at the same
    // place in order (so that a damaged listing compared with itself pairs each block with
    // itself), else the first one left.
    const std::optional<std::size_t> j = best_unused(used, [&](std::size_t q) {
      return 2 * agreement(a, rerun.components[q], c.rtol()) + (q == k ? 1 : 0);
    });
    const ComponentBlock& r = j ? rerun.components[*j] : none;
    const std::string name = a.name        ? a.name->read_as
                             : j && r.name ? r.name->read_as
                                           : "#" + std::to_string(k + 1);
    compare_component(c, a, r, name);
  }
  for (std::size_t q = 0; q < rerun.components.size(); ++q)
    if (!used[q])
      c.missing("component " +
                (rerun.components[q].name ? rerun.components[q].name->read_as
                                          : "#" + std::to_string(q + 1)) +
                ": its whole segment-1 block (NJ, NCON, NRIGS, NFREE, AMASS, DAMP, STIFF, PHI, "
                "the free coordinates)");
}

void compare_syntheses(Comparer& c, const Listing& archive, const Listing& rerun) {
  static const SynthesisBlock none;
  const bool several = archive.syntheses.size() > 1 || rerun.syntheses.size() > 1;
  for (std::size_t k = 0; k < archive.syntheses.size(); ++k) {
    const SynthesisBlock& a = archive.syntheses[k];
    const SynthesisBlock& r = k < rerun.syntheses.size() ? rerun.syntheses[k] : none;
    const std::string of = several ? " (synthesis " + std::to_string(k + 1) + ")" : "";
    compare_count(c, a.ncomp, r.ncomp, "NCOMP, NROWG" + of, "NCOMP" + of);
    compare_count(c, a.nrowg, r.nrowg, "NCOMP, NROWG" + of, "NROWG" + of);
    compare_list(c, a.prenam, r.prenam, "PRENAM" + of);
    compare_matrix(c, a.g, r.g, "G" + of, "column", "row");
    compare_list(c, a.iarang, r.iarang, "IARANG" + of);
  }
  for (std::size_t k = archive.syntheses.size(); k < rerun.syntheses.size(); ++k)
    c.missing("the synthesis (segment 3) input" +
              (several ? " " + std::to_string(k + 1) : std::string()) +
              ": NCOMP, NROWG, PRENAM, G, IARANG");
}

}  // namespace dynalist::archive::detail
