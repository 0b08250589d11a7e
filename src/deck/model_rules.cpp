// The model rules shared by the deck builder and the JSON reader (model_rules.hpp).
#include "deck/model_rules.hpp"

#include <map>
#include <utility>

#include "deck/limits.hpp"

namespace dynalist::deck::rules {

std::string json_key(const std::string& variable) {
  // The keys that are not the FORTRAN name in lower case.
  static const std::map<std::string, std::string> kKeys = {{"NCORCN", "free_coordinates"},
                                                           {"G", "constraints"}};
  if (auto it = kKeys.find(variable); it != kKeys.end()) return it->second;
  std::string key = variable;
  for (char& ch : key)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return key;
}

namespace {

std::string name(const std::string& variable, Spelling spelling) {
  return spelling == Spelling::deck ? variable : json_key(variable);
}

// A value as the message states it: "NJ=4", "IARANG(10)=9" on a deck; "nj=4", "value 9" in
// a model file (whose JSON pointer names the element).
std::string stated(const std::string& variable, int index, long long value, Spelling spelling) {
  if (index == 0) return name(variable, spelling) + "=" + std::to_string(value);
  if (spelling == Spelling::json) return "value " + std::to_string(value);
  return variable + "(" + std::to_string(index) + ")=" + std::to_string(value);
}

// Another element, named in a message: "IARANG(9)" or "iarang/8".
std::string element(const std::string& variable, int index, Spelling spelling) {
  if (spelling == Spelling::json) return json_key(variable) + "/" + std::to_string(index - 1);
  return variable + "(" + std::to_string(index) + ")";
}

}  // namespace

bool in_range(const std::string& variable, int index, long long value, long long lo, long long hi,
              const std::string& why, Spelling spelling, Faults& faults) {
  if (value >= lo && value <= hi) return true;
  faults.push_back({variable, index,
                    stated(variable, index, value, spelling) + " is out of range " +
                        std::to_string(lo) + ".." + std::to_string(hi) + why});
  return false;
}

bool check_component_sizes(std::optional<long long> nj, long long ncon, long long nrigs,
                           long long nfree, Spelling spelling, Faults& faults) {
  bool ok = nj.has_value();
  if (nj &&
      !in_range("NJ", 0, *nj, 1, limits::kMaxNJ, " (limit of this program)", spelling, faults))
    ok = false;
  const std::pair<const char*, long long> counts[] = {
      {"NCON", ncon}, {"NRIGS", nrigs}, {"NFREE", nfree}};
  for (const auto& [variable, value] : counts)
    if (!in_range(variable, 0, value, 0, limits::kMaxOrdered, "", spelling, faults)) ok = false;
  if (!ok) return false;
  const long long ordered = ncon + nrigs + nfree;
  const std::string sum =
      name("NCON", spelling) + "+" + name("NRIGS", spelling) + "+" + name("NFREE", spelling);
  if (ordered > limits::kMaxOrdered) {
    faults.push_back({"NFREE", 0,
                      sum + "=" + std::to_string(ordered) + " is more than " +
                          std::to_string(limits::kMaxOrdered)});
    return false;
  }
  if (nfree > *nj)
    faults.push_back(
        {"NFREE", 0,
         stated("NFREE", 0, nfree, spelling) + " is more than " + stated("NJ", 0, *nj, spelling)});
  if (ordered == 0)
    faults.push_back({"", 0, sum + " is 0: the component has no coordinates to keep"});
  return true;
}

void check_free_coordinates(const std::vector<int>& ncorcn, int nj, bool skip_zero,
                            Spelling spelling, Faults& faults) {
  std::vector<char> seen(static_cast<std::size_t>(nj) + 1, 0);
  for (std::size_t k = 0; k < ncorcn.size(); ++k) {
    const int value = ncorcn[k];
    const int index = static_cast<int>(k) + 1;
    if (value == 0 && skip_zero) continue;
    if (value < 1 || value > nj)
      faults.push_back({"NCORCN", index,
                        stated("NCORCN", index, value, spelling) + " is not a coordinate 1.." +
                            std::to_string(nj) + " (" + name("NJ", spelling) + ")"});
    else if (seen[static_cast<std::size_t>(value)]++)
      faults.push_back({"NCORCN", index,
                        stated("NCORCN", index, value, spelling) + " repeats a free coordinate"});
  }
}

void count_mismatch(const std::string& listed, long long count, const std::string& noun,
                    const std::string& counter, long long expected, const std::string& at,
                    Spelling spelling, Faults& faults) {
  if (count == expected) return;
  faults.push_back({at, 0,
                    name(listed, spelling) + " has " + std::to_string(count) + " " + noun +
                        " but " + stated(counter, 0, expected, spelling)});
}

bool check_mode_counts_length(long long n, const std::string& at, Spelling spelling,
                              Faults& faults) {
  if (n <= limits::kMaxComponents) return true;
  faults.push_back({at, 0,
                    name(at, spelling) + " has " + std::to_string(n) + " elements; at most " +
                        std::to_string(limits::kMaxComponents) + " components"});
  return false;
}

void check_mode_counts(std::vector<int>& nmode2, Spelling spelling, Faults& faults) {
  for (std::size_t i = 0; i < nmode2.size(); ++i)
    if (!in_range("NMODE2", static_cast<int>(i) + 1, nmode2[i], 0, limits::kMaxModes, "", spelling,
                  faults))
      nmode2[i] = 0;
}

bool check_g_columns(long long cols, const std::string& at, Faults& faults) {
  if (cols <= limits::kMaxColumnsG) return true;
  faults.push_back({at, 0,
                    "G would have " + std::to_string(cols) + " columns; at most " +
                        std::to_string(limits::kMaxColumnsG)});
  return false;
}

bool check_g_elements(long long nrowg, long long cols, const std::string& at, Faults& faults) {
  if (nrowg * cols <= limits::kMaxElementsG) return true;
  faults.push_back({at, 0,
                    "G would have " + std::to_string(nrowg * cols) + " elements; at most " +
                        std::to_string(limits::kMaxElementsG)});
  return false;
}

void check_permutation(const std::vector<int>& iarang, bool skip_zero, Spelling spelling,
                       Faults& faults) {
  const long long n = static_cast<long long>(iarang.size());
  const std::string rule =
      ": " + name("IARANG", spelling) + " must be a permutation of 1.." + std::to_string(n);
  std::vector<int> first(iarang.size() + 1, 0);  // 1-based element holding each value
  for (std::size_t k = 0; k < iarang.size(); ++k) {
    const int value = iarang[k];
    const int index = static_cast<int>(k) + 1;
    if (value == 0 && skip_zero) continue;
    if (!in_range("IARANG", index, value, 1, n, rule, spelling, faults)) continue;
    int& holder = first[static_cast<std::size_t>(value)];
    if (holder)
      faults.push_back({"IARANG", index,
                        stated("IARANG", index, value, spelling) + " repeats " +
                            element("IARANG", holder, spelling) + rule});
    else
      holder = index;
  }
}

}  // namespace dynalist::deck::rules
