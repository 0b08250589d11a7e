// Origins: where each value of a step came from (card and column, or JSON pointer), so that
// a fault found after reading names its place; and the numeric segments' faults reported there.
#include <algorithm>

#include "deck/model.hpp"

namespace dynalist::deck {

// Subscripts are bounded by the deck limits (at most 100,000 columns of G), far inside the
// 28 bits each gets here; the variable index takes the top 8 bits.
std::uint64_t Origins::key(std::size_t variable, int i, int j) const {
  auto u = [](int v) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v) & 0x0FFFFFFFu);
  };
  return (static_cast<std::uint64_t>(variable) << 56) | (u(i) << 28) | u(j);
}

// A group has a dozen variables: a linear search beats hashing the name.
std::optional<std::size_t> Origins::find_variable(const std::string& name) const {
  for (std::size_t k = 0; k < variables_.size(); ++k) {
    if (variables_[k] == name) return k;
  }
  return std::nullopt;
}

std::size_t Origins::variable_id(const std::string& name) {
  if (auto k = find_variable(name)) return *k;
  variables_.push_back(name);
  first_.emplace_back();
  first_.back().card = -1;  // "not assigned yet"
  return variables_.size() - 1;
}

Origins::Compact Origins::compact(SourceRef&& where) {
  Compact c;
  // Files: a run has one; look at the last one first.
  auto f = std::find(files_.rbegin(), files_.rend(), where.file);
  if (f == files_.rend()) {
    files_.push_back(std::move(where.file));
    c.file = static_cast<std::uint32_t>(files_.size() - 1);
  } else {
    c.file = static_cast<std::uint32_t>(files_.rend() - f - 1);
  }
  c.card = where.card;
  c.column = where.column;
  if (!where.json_path.empty()) {
    json_paths_.push_back(std::move(where.json_path));
    c.json = static_cast<std::int32_t>(json_paths_.size() - 1);
  }
  return c;
}

SourceRef Origins::expand(const Compact& c) const {
  SourceRef r;
  if (c.file < files_.size()) r.file = files_[c.file];
  r.card = c.card;
  r.column = c.column;
  if (c.json >= 0) r.json_path = json_paths_[static_cast<std::size_t>(c.json)];
  return r;
}

void Origins::set(const std::string& name, int i, int j, SourceRef where) {
  std::size_t v = variable_id(name);
  Compact c = compact(std::move(where));
  if (first_[v].card < 0) first_[v] = c;
  elements_[key(v, i, j)] = c;
}

SourceRef Origins::of(const std::string& name, int i, int j) const {
  auto v = find_variable(name);
  if (!v) return {};
  if (auto it = elements_.find(key(*v, i, j)); it != elements_.end()) return expand(it->second);
  if (first_[*v].card >= 0) return expand(first_[*v]);
  return {};
}

bool Origins::has(const std::string& name, int i, int j) const {
  auto v = find_variable(name);
  return v && elements_.count(key(*v, i, j)) != 0;
}

void report_faults(const model::InputFaults& faults, const Origins& origins, diag::Sink& sink) {
  for (const model::InputFault& f : faults) {
    const bool fall_back = !f.fallback.empty() && !origins.has(f.variable, f.i, f.j);
    sink.error(fall_back ? origins.of(f.fallback) : origins.of(f.variable, f.i, f.j), f.message);
  }
  if (!faults.empty()) sink.throw_if_errors();
}

}  // namespace dynalist::deck
