/// @file
/// Messages this VSM adds where the public Ed 2.5 tables have none (**[U]**: layouts and
/// numbers are this project's documented choice, docs/avsim-vsm.md "Follow the lead and stores
/// on the wire"). Edition 2.5 only. Every body starts with the 16-byte header like the others.
///
/// | #    | name                              | dir  | fields after the header                                  | bytes |
/// |------|-----------------------------------|------|----------------------------------------------------------|-------|
/// | 203  | Stores Management System Command  | C->V | Station U4, Release U1 (0 no action, 1 release one store) | 21 |
/// | 304  | Stores Management System Status   | V->C | Station U4, Stores Remaining U2, Store State U1, Impact Latitude D8, Impact Longitude D8 (rad), Impact Altitude F4 (m WGS-84), Impact Ground Range F4 (m from release) | 47 |
/// | 2100 | Follow-the-Lead Command           | C->V | Leader ID C16 (avsim id of a vehicle or player), Behind F4, Right F4, Above F4 (m, in the leader's heading frame) | 44 |
/// | 2101 | Target Designation Command        | C->V | Station U4, Target ID C16 (avsim id; empty: the nearest-to-the-#200-point rule) | 36 |
///
/// #203/#304 take the Ed 2.5 numbers the standard gives its Stores Management System command
/// and status; their layouts are not in ../shared/spec/stanag4586.md, so these are ours.
/// #2100/#2101 are in the VSM-specific range. Units: SI, radians.
///
///     vsm::FollowTheLeadCommand f;
///     (void)f.leader_id.assign("lead"); f.behind_m = 60.0; f.right_m = -40.0;
#pragma once

#include <cstdint>

#include "vsm/fixed_string.hpp"
#include "vsm/messages/common.hpp"

namespace vsm {

/// What a Stores Management System Command (#203) asks for.
enum class StoreRelease : std::uint8_t { NoAction = 0, ReleaseOne = 1 };

/// Where the stores of a station are (#304 Store State).
enum class StoreState : std::uint8_t {
  Loaded = 0,    ///< stores on the station, none released yet
  Falling = 1,   ///< the last store released is falling
  Impacted = 2,  ///< the last store released came down (impact fields valid)
  Empty = 3      ///< no store left and none released
};
/// @return the enumerator name, or "unnamed" for a value without one.
const char* to_string(StoreRelease v);
/// @return the enumerator name, or "unnamed" for a value without one.
const char* to_string(StoreState v);

/// Stores Management System Command (#203 [U layout]): 21 bytes. Needs LOI 3 control of every
/// addressed station, each a Payload Type 7 (dispensable) one.
struct StoresManagementCommand {
  StationSet station;                            ///< Stations addressed (bitmap).
  StoreRelease release{StoreRelease::NoAction};  ///< Release one store from each.
  friend bool operator==(const StoresManagementCommand&, const StoresManagementCommand&) = default;
};

/// Stores Management System Status (#304 [U layout]): 47 bytes. One message per dispensable
/// station.
struct StoresManagementStatus {
  StationSet station;                     ///< Station reported (VSM fills).
  std::uint16_t stores_remaining{0};      ///< Stores still on the station.
  StoreState state{StoreState::Loaded};   ///< State of the last store released.
  double impact_latitude_rad{0.0};        ///< Impact point of the last store, WGS-84 [rad].
  double impact_longitude_rad{0.0};       ///< [rad]
  double impact_altitude_m{0.0};          ///< Terrain there, WGS-84 [m].
  double impact_ground_range_m{0.0};      ///< Horizontal distance from the release point [m].
  friend bool operator==(const StoresManagementStatus&, const StoresManagementStatus&) = default;
};

/// Follow-the-Lead Command (#2100, VSM specific): 44 bytes. Needs LOI 4 control. Sets the
/// leader and the offset; a vehicle in the follow-the-lead flight path control mode (a
/// vehicle-specific #42 value, see the adapter) applies it at once.
struct FollowTheLeadCommand {
  FixedString<15> leader_id;  ///< Leader ID, wire C16 (15 characters + NUL).
  double behind_m{0.0};       ///< Station behind the leader [m] (negative: ahead).
  double right_m{0.0};        ///< Station right of the leader [m] (negative: left).
  double above_m{0.0};        ///< Station above the leader [m] (negative: below).
  friend bool operator==(const FollowTheLeadCommand&, const FollowTheLeadCommand&) = default;
};

/// Target Designation Command (#2101, VSM specific): 36 bytes. Needs LOI 3 control of every
/// addressed station. Names the player (or vehicle) that target-slaved pointing tracks.
struct TargetDesignationCommand {
  StationSet station;         ///< Stations addressed (bitmap).
  FixedString<15> target_id;  ///< Target ID, wire C16; empty: back to the nearest-point rule.
  friend bool operator==(const TargetDesignationCommand&, const TargetDesignationCommand&) = default;
};

}  // namespace vsm
