// Private: the "payloads" array of a vehicle data file (and a mission action's "payload"
// object) read into GimbalConfig / PayloadCommand. Errors name the source and the JSON path.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "avsim/payload.hpp"

namespace avsim::internal {

/// @throws avsim::Error "SOURCE: key 'PATH': what".
std::vector<GimbalConfig> gimbal_configs_from_json(const nlohmann::json& array,
                                                   const std::string& source,
                                                   const std::string& path);

/// A waypoint's payload command: { "station": 1, "mode": "active", "pointing": "stare",
/// "stare": {...position...}, "altitude_m": 400, "azimuth_deg": 0, "elevation_deg": -45,
/// "azimuth_rate_deg_s": 0, "elevation_rate_deg_s": 0, "target": "truck-1",
/// "image_output": "eo", "eo_hfov_deg": 5, "ir_hfov_deg": 10, "laser": true }.
/// `position` turns a position object (latitude_deg/longitude_deg or north_m/east_m) into radians.
/// @throws avsim::Error as above.
PayloadCommand payload_command_from_json(
    const nlohmann::json& object, const std::string& source, const std::string& path,
    const std::function<void(const nlohmann::json&, const std::string&, double&, double&)>& position);

/// @return the JSON object of a command (the inverse of payload_command_from_json(), with
///         positions as latitude_deg/longitude_deg).
nlohmann::json payload_command_to_json(const PayloadCommand& command);

}  // namespace avsim::internal
