#include <functional>

#include "deck/model.hpp"

namespace dynalist::deck {

std::size_t Origins::KeyHash::operator()(const Key& k) const noexcept {
  std::size_t h = std::hash<std::string>{}(k.name);
  h ^= std::hash<int>{}(k.i) + 0x9e3779b9u + (h << 6) + (h >> 2);
  h ^= std::hash<int>{}(k.j) + 0x9e3779b9u + (h << 6) + (h >> 2);
  return h;
}

void Origins::set(const std::string& name, int i, int j, SourceRef where) {
  first_.try_emplace(name, where);
  elements_[Key{name, i, j}] = std::move(where);
}

SourceRef Origins::of(const std::string& name, int i, int j) const {
  if (auto it = elements_.find(Key{name, i, j}); it != elements_.end()) return it->second;
  if (auto it = first_.find(name); it != first_.end()) return it->second;
  return {};
}

bool Origins::has(const std::string& name, int i, int j) const {
  return elements_.count(Key{name, i, j}) != 0;
}

}  // namespace dynalist::deck
