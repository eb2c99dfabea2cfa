/// @file
/// Strict reading of the JSON files avsim takes (scenarios, vehicle data, and the applications'
/// mission, codec and VSM settings): the checks nlohmann's parser does not make.
///
/// check_json_text() accepts exactly the JSON text the files are documented to hold (comments
/// allowed, as in every avsim JSON file) and refuses, naming the file, the byte offset and the
/// JSON path:
///  - text that is not text: a NUL or another control byte outside a string (a binary file
///    given by mistake), reported as such instead of as "unexpected end of input";
///  - a key given twice in one object (`"port": 1, "port": 2` would otherwise keep the last);
///  - a number that does not fit a double (`1e400`);
///  - any syntax error.
///
/// @code
///   avsim::check_json_text(text, "default.json");   // throws avsim::Error on any of the above
///   nlohmann::json doc = nlohmann::json::parse(text, nullptr, true, true);
/// @endcode
#pragma once

#include <string>
#include <string_view>

#include "avsim/vehicle_config.hpp"  // avsim::Error

namespace avsim {

/// Checks that `text` is one well-formed JSON value (comments allowed) with no duplicate key,
/// no number out of a double's range and no control byte outside strings.
/// @param source what to name in errors (usually the file's path).
/// @throws avsim::Error on the first problem found: "SOURCE: JSON parse error at byte N (in
///         PATH): what", "SOURCE: byte N: control byte 0x00: not a JSON text file", or
///         "SOURCE: key "K" is given twice in PATH".
void check_json_text(std::string_view text, const std::string& source);

}  // namespace avsim
