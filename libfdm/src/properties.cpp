#include "fdm/properties.hpp"

#include <cctype>

#include "fdm/error.hpp"

namespace fdm {

namespace {

constexpr const char* kCoreNames[] = {
#define FDM_CORE_NAME(e, n) n,
    FDM_CORE_PROPERTIES(FDM_CORE_NAME)
#undef FDM_CORE_NAME
};

// Characters allowed in one segment of a property name (JSBSim's: letters, digits, _ - . + :).
struct NameChars {
  bool ok[256] = {};
  constexpr NameChars() {
    for (int c = 'a'; c <= 'z'; ++c) ok[c] = true;
    for (int c = 'A'; c <= 'Z'; ++c) ok[c] = true;
    for (int c = '0'; c <= '9'; ++c) ok[c] = true;
    ok[static_cast<unsigned char>('_')] = ok[static_cast<unsigned char>('-')] = ok[static_cast<unsigned char>('.')] = true;
    ok[static_cast<unsigned char>('+')] = ok[static_cast<unsigned char>(':')] = true;
  }
};
constexpr NameChars kNameChars{};

bool is_name_char(char c) { return kNameChars.ok[static_cast<unsigned char>(c)]; }

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// The canonical form of `name` as a view of it when no copy is needed (no "[0]" to drop): white
// space around trimmed, one leading '/' dropped. False when canonical_property_name must copy.
bool canonical_view(std::string_view name, std::string_view& out) {
  std::size_t begin = 0;
  std::size_t end = name.size();
  while (begin < end && is_space(name[begin])) ++begin;
  while (end > begin && is_space(name[end - 1])) --end;
  if (begin < end && name[begin] == '/') ++begin;
  for (std::size_t i = begin; i + 2 < end; ++i) {
    if (name[i] == '[' && name[i + 1] == '0' && name[i + 2] == ']') return false;
  }
  out = name.substr(begin, end - begin);
  return true;
}

// Whether an already canonical name is made of valid segments (name characters, an optional
// [N], separated by single '/').
bool is_valid_canonical(std::string_view c) {
  if (c.empty()) return false;
  std::size_t i = 0;
  while (i < c.size()) {
    const std::size_t start = i;
    while (i < c.size() && is_name_char(c[i])) ++i;
    if (i == start) return false;
    if (i < c.size() && c[i] == '[') {
      ++i;
      const std::size_t digits = i;
      while (i < c.size() && c[i] >= '0' && c[i] <= '9') ++i;
      if (i == digits || i >= c.size() || c[i] != ']') return false;
      ++i;
    }
    if (i < c.size()) {
      if (c[i] != '/') return false;
      ++i;
      if (i == c.size()) return false;
    }
  }
  return true;
}

// FNV-1a, 32 bits.
std::uint32_t hash_name(std::string_view s) {
  std::uint32_t h = 2166136261u;
  for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return h;
}

}  // namespace

const char* to_string(CoreProperty p) {
  const auto i = static_cast<std::size_t>(p);
  return i < std::size(kCoreNames) ? kCoreNames[i] : "(invalid core property)";
}

std::string canonical_property_name(std::string_view name) {
  std::string_view view;
  if (canonical_view(name, view)) return std::string(view);
  std::size_t begin = 0;
  std::size_t end = name.size();
  while (begin < end && is_space(name[begin])) ++begin;
  while (end > begin && is_space(name[end - 1])) --end;
  if (begin < end && name[begin] == '/') ++begin;
  std::string out;
  out.reserve(end - begin);
  for (std::size_t i = begin; i < end; ++i) {
    if (name[i] == '[' && i + 2 < end && name[i + 1] == '0' && name[i + 2] == ']') {
      i += 2;
      continue;
    }
    out.push_back(name[i]);
  }
  return out;
}

bool is_valid_property_name(std::string_view name) {
  std::string_view view;
  if (canonical_view(name, view)) return is_valid_canonical(view);
  return is_valid_canonical(canonical_property_name(name));
}

PropertyCatalog::PropertyCatalog() {
  const auto n = static_cast<std::size_t>(CoreProperty::Count);
  names_.reserve(n + 256);
  defaults_.reserve(n + 256);
  hashes_.reserve(n + 256);
  slots_.assign(1024, kNoProperty);
  // The core names are canonical and valid (properties_test checks them): inserted directly.
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view name = kCoreNames[i];
    insert(name, hash_name(name), 0.0);
  }
  referenced_.assign(n, 0);
}

PropertyIndex PropertyCatalog::lookup(std::string_view name, std::uint32_t hash) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    const PropertyIndex i = slots_[s];
    if (i == kNoProperty) return kNoProperty;
    const auto k = static_cast<std::size_t>(i);
    if (hashes_[k] == hash && names_[k] == name) return i;
  }
}

PropertyIndex PropertyCatalog::insert(std::string_view name, std::uint32_t hash, double default_value) {
  const auto i = static_cast<PropertyIndex>(names_.size());
  names_.emplace_back(name);
  defaults_.push_back(default_value);
  hashes_.push_back(hash);
  if (2 * names_.size() > slots_.size()) {
    // Keep the table at most half full: double it and re-place every name.
    slots_.assign(slots_.size() * 2, kNoProperty);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t k = 0; k < names_.size(); ++k) {
      std::size_t s = hashes_[k] & mask;
      while (slots_[s] != kNoProperty) s = (s + 1) & mask;
      slots_[s] = static_cast<PropertyIndex>(k);
    }
  } else {
    const std::size_t mask = slots_.size() - 1;
    std::size_t s = hash & mask;
    while (slots_[s] != kNoProperty) s = (s + 1) & mask;
    slots_[s] = i;
  }
  return i;
}

PropertyIndex PropertyCatalog::intern(std::string_view name, double default_value) {
  std::string copy;
  std::string_view c;
  if (!canonical_view(name, c)) {
    copy = canonical_property_name(name);
    c = copy;
  }
  const std::uint32_t hash = hash_name(c);
  if (const PropertyIndex found = lookup(c, hash); found != kNoProperty) {
    const auto i = static_cast<std::size_t>(found);
    if (i < referenced_.size()) referenced_[i] = 1;
    return found;
  }
  if (!is_valid_canonical(c)) {
    throw Error("invalid property name '" + std::string(name) + "'");
  }
  return insert(c, hash, default_value);
}

PropertyIndex PropertyCatalog::find(std::string_view name) const {
  std::string copy;
  std::string_view c;
  if (!canonical_view(name, c)) {
    copy = canonical_property_name(name);
    c = copy;
  }
  return lookup(c, hash_name(c));
}

}  // namespace fdm
