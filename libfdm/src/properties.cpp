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

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
         c == '+' || c == ':';
}

}  // namespace

const char* to_string(CoreProperty p) {
  const auto i = static_cast<std::size_t>(p);
  return i < std::size(kCoreNames) ? kCoreNames[i] : "(invalid core property)";
}

std::string canonical_property_name(std::string_view name) {
  std::size_t begin = 0;
  std::size_t end = name.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(name[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(name[end - 1]))) --end;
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
  const std::string c = canonical_property_name(name);
  if (c.empty()) return false;
  std::size_t i = 0;
  while (i < c.size()) {
    // One segment: name characters, then an optional [N].
    const std::size_t start = i;
    while (i < c.size() && is_name_char(c[i])) ++i;
    if (i == start) return false;
    if (i < c.size() && c[i] == '[') {
      ++i;
      const std::size_t digits = i;
      while (i < c.size() && std::isdigit(static_cast<unsigned char>(c[i]))) ++i;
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

PropertyCatalog::PropertyCatalog() {
  const auto n = static_cast<std::size_t>(CoreProperty::Count);
  names_.reserve(n + 256);
  defaults_.reserve(n + 256);
  for (std::size_t i = 0; i < n; ++i) intern(kCoreNames[i]);
  referenced_.assign(n, 0);
}

PropertyIndex PropertyCatalog::intern(std::string_view name, double default_value) {
  std::string c = canonical_property_name(name);
  if (auto it = index_.find(c); it != index_.end()) {
    const auto i = static_cast<std::size_t>(it->second);
    if (i < referenced_.size()) referenced_[i] = 1;
    return it->second;
  }
  if (!is_valid_property_name(c)) {
    throw Error("invalid property name '" + std::string(name) + "'");
  }
  const auto i = static_cast<PropertyIndex>(names_.size());
  index_.emplace(c, i);
  names_.push_back(std::move(c));
  defaults_.push_back(default_value);
  return i;
}

PropertyIndex PropertyCatalog::find(std::string_view name) const {
  auto it = index_.find(canonical_property_name(name));
  return it == index_.end() ? kNoProperty : it->second;
}

}  // namespace fdm
