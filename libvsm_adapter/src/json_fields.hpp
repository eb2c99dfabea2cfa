// Reading checked values from JSON options (codec options, DIS options): each failure is a
// std::runtime_error "WHERE: WHY", WHERE being the JSON path of the value.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace avsim_vsm::json_fields {

using Json = nlohmann::json;

/// Throws std::runtime_error("where: why").
[[noreturn]] inline void fail(const std::string& where, const std::string& why) {
  throw std::runtime_error(where + ": " + why);
}

/// @return the boolean at `where`, or throws.
inline bool get_bool(const Json& j, const std::string& where) {
  if (!j.is_boolean()) fail(where, "not true or false");
  return j.get<bool>();
}

/// @return the number at `where`, or throws.
inline double get_number(const Json& j, const std::string& where) {
  if (!j.is_number()) fail(where, "not a number");
  return j.get<double>();
}

}  // namespace avsim_vsm::json_fields
