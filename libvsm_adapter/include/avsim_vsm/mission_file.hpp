/// @file
/// Mission files for avsim-cucs (JSON; format in docs/avsim-vsm.md): read into a vsm::Mission
/// and written back. Degrees in the file (`*_deg`), radians inside.
///
///     vsm::Mission m = avsim_vsm::load_mission_file("demo_mission.json");
///     avsim_vsm::save_mission_file(m, "downloaded.json");
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "vsm/mission.hpp"

namespace avsim_vsm {

/// A bad mission file (the message names the file, the item index and the key).
class MissionFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parse mission JSON text. @param origin name used in messages.
/// @throws MissionFileError naming origin, item and key.
vsm::Mission parse_mission_json(std::string_view text, const std::string& origin);
/// Read a mission file. @throws MissionFileError.
vsm::Mission load_mission_file(const std::string& path);
/// @return the mission as JSON text (the format parse_mission_json() reads).
std::string mission_to_json(const vsm::Mission& mission);
/// Write a mission file. @throws MissionFileError when it cannot be written.
void save_mission_file(const vsm::Mission& mission, const std::string& path);

}  // namespace avsim_vsm
