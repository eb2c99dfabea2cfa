// Private: avsim payloads <-> STANAG 4586 Ed 2.5 payload messages (#200, #201, #300, #301,
// #302, #804), used by the adapter (adapter.cpp, payload_adapter.cpp).
#pragma once

#include <optional>
#include <vector>

#include "avsim/payload.hpp"
#include "vsm/messages/mission.hpp"
#include "vsm/messages/payload.hpp"
#include "vsm/vehicle_interface.hpp"

namespace avsim_vsm::internal {

/// #300/#301 content of each gimbal (LOI 3 stations).
std::vector<vsm::PayloadStation> payload_stations(const avsim::PayloadSet& payloads);

/// A #804 Payload Action Waypoint as the command it gives when the waypoint is reached:
/// Sensor 1 Mode = System Operating Mode (#201 values; above 6: none), Sensor Output = Image
/// Output (above 3: none), Sensor Pointing Mode (#201 values), stare point (Wgs84, Baro and
/// Pressure altitudes taken as WGS-84; Agl: on the terrain), Payload Az/El. Target slaved: the
/// player nearest to the stare point when the waypoint is reached.
avsim::PayloadCommand payload_command_of(const vsm::PayloadActionWaypoint& item, int station);

/// The #804 fields of a command (the inverse of payload_command_of()).
void fill_payload_action(vsm::PayloadActionWaypoint& item, const avsim::PayloadCommand& command);

}  // namespace avsim_vsm::internal
