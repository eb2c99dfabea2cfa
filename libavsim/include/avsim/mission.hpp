/// @file
/// Missions: routes of position waypoints with actions, as STANAG 4586 describes them (Mission
/// Upload Command, AV Route, AV Position Waypoint, AV Loiter Waypoint, Payload Action Waypoint,
/// Airframe Action Waypoint, Vehicle Specific Waypoint).
///
/// A Mission holds Routes; a Route holds Waypoints. Waypoint numbers are unique across the
/// whole mission (as STANAG waypoint numbers are), so commanding a waypoint number names one
/// route and one place in it. Each waypoint says which waypoint follows it (next_waypoint; 0 =
/// the next one in the route's list, and after the last one the route ends and the vehicle
/// loiters at the last waypoint), and may name two contingency waypoints, flown automatically:
///  - contingency_waypoint_a: the link-loss route. When the command link is lost and the
///    vehicle is set to return (SimulatedVehicle, LinkLossAction::ReturnHome) while it flies to
///    (or loiters at the end of a route after) a waypoint naming A, it flies the route from A
///    instead of going home; when the link returns it resumes the waypoint it was flying to.
///  - contingency_waypoint_b: the engine-out route. When the engines stop (or are derated below
///    level flight) in Waypoint mode, the Vehicle glides (EngineOutOptions in vehicle_config.hpp)
///    along the route from B instead of to its engine-out target point.
/// 0 means none: the vehicle then flies home (A) or to the engine-out target / home (B).
///
/// Positions are absolute (latitude, longitude) or relative (north and east of the mission's
/// origin, in metres). Altitudes carry their reference; speeds their type. A speed of 0 keeps the
/// speed the vehicle is flying.
///
/// Turns (STANAG 4586 #802 Turn Type 0 short turn, 1 flyover). A turn onto the next leg is
/// flown as a ground-track reference path of radius R = (V + W)^2 / (g tan(0.8 phi_max)) (V the
/// faster of the present and the next leg's true airspeed, W the wind speed, phi_max the bank
/// limit: the path is flyable with the wind from any side), followed with the L1 law plus the
/// arc's curvature as feed-forward (lateral acceleration Vg^2 / R at the ground speed Vg):
///  - ShortTurn (fly-by): the arc tangent to both legs. It begins R tan(A / 2) before the
///    waypoint (A the change of track) and passes R (1 / cos(A / 2) - 1) inside it; the
///    waypoint counts as reached when the turn begins. Fly-by holds for A up to 120 degrees;
///    a sharper turn is flown as a flyover (the arc would begin more than 1.7 R before the
///    waypoint and pass more than R inside it).
///  - FlyOver: the vehicle passes over the waypoint (reached when abeam), then flies the
///    shortest path (arc, line, arc) back onto the next leg, meeting it at 45 degrees at most
///    and from the side away from the turn: no overshoot of the next leg. A reversal (180
///    degrees) is a teardrop.
///  - Legs shorter than the turn needs: a fly-by turn begins at most half the next leg before
///    the waypoint (and not before the present leg's straight part). When the tangent arc does
///    not fit, the turn flies the shortest path from there; when even that would join the next
///    leg only in its second half, the turn has no reference path and the L1 law captures the
///    next leg from where the turn began (a rounded corner of about the turn radius). Every
///    waypoint is still reached in order.
/// A waypoint with a loiter action, and the last waypoint of a route, are flown to (reached
/// within acceptance_radius_m or abeam), with no turn anticipation. NavigationStatus::turn
/// reports each turn as planned (radius, anticipation, predicted passage distance).
///
/// Example:
/// @code
///   avsim::Mission m;
///   m.origin_latitude_rad = 47.0 * fdm::units::kDegToRad;
///   m.origin_longitude_rad = 8.0 * fdm::units::kDegToRad;
///   avsim::Route& r = m.routes.emplace_back();
///   r.name = "survey";
///   avsim::Waypoint w;
///   w.number = 1; w.position_type = avsim::PositionType::Relative;
///   w.north_m = 3000.0; w.east_m = 0.0; w.altitude_m = 1000.0; w.speed_m_s = 42.0;
///   r.waypoints.push_back(w);
///   vehicle.set_mission(m);
///   vehicle.command_waypoint(1);
/// @endcode
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "avsim/commands.hpp"
#include "avsim/loiter.hpp"
#include "avsim/payload.hpp"

namespace avsim {

/// How a waypoint's position is given.
enum class PositionType {
  Absolute,  ///< latitude_rad, longitude_rad
  Relative,  ///< north_m, east_m from the mission origin
};
/// @return the enumerator name.
const char* to_string(PositionType t);

/// How the vehicle turns at a waypoint.
enum class TurnType {
  ShortTurn,  ///< fly-by: the tangent arc cuts the corner onto the next leg (up to 120 deg)
  FlyOver,    ///< pass over the waypoint, then turn back onto the next leg
};
/// @return the enumerator name.
const char* to_string(TurnType t);

/// What a waypoint action does.
enum class WaypointActionType {
  Loiter,           ///< loiter at the waypoint for a time or a number of turns
  Payload,          ///< a payload command (reported as an ActionEvent)
  Airframe,         ///< an airframe command, e.g. lights (reported as an ActionEvent)
  VehicleSpecific,  ///< a vehicle-specific command (reported as an ActionEvent)
};
/// @return the enumerator name.
const char* to_string(WaypointActionType t);

/// An action carried out when a waypoint is reached. Slots:
/// | name            | type               | unit | default  | used by                          |
/// |-----------------|--------------------|------|----------|----------------------------------|
/// | type            | WaypointActionType | -    | Loiter   | always                           |
/// | loiter          | LoiterPattern      | -    | circular | Loiter; centre = the waypoint, altitude/speed NaN/None = the waypoint's |
/// | loiter_time_s   | double             | s    | 0        | Loiter: > 0 loiter this long     |
/// | loiter_turns    | double             | -    | 0        | Loiter: > 0 this many turns (2 pi of heading each); both 0: loiter until commanded |
/// | target_id       | int                | -    | 0        | Payload: payload station; Airframe: function id; VehicleSpecific: code |
/// | command         | int                | -    | 0        | Payload/Airframe/VehicleSpecific command value |
/// | value           | double             | -    | 0        | free parameter passed through    |
/// | text            | string             | -    | ""       | free text passed through         |
/// | payload         | optional<PayloadCommand> | - | none   | Payload: the command a SimulatedVehicle gives its payload at the waypoint (sensor mode, pointing, stare point; avsim/payload.hpp); station = payload->station |
struct WaypointAction {
  WaypointActionType type{WaypointActionType::Loiter};
  LoiterPattern loiter{};
  double loiter_time_s{0.0};
  double loiter_turns{0.0};
  int target_id{0};
  int command{0};
  double value{0.0};
  std::string text;
  std::optional<PayloadCommand> payload;
};

/// One position waypoint. Slots:
/// | name                  | type              | unit | default   | valid                      |
/// |-----------------------|-------------------|------|-----------|----------------------------|
/// | number                | int               | -    | 0         | 1 .. 65535, unique in the mission |
/// | position_type         | PositionType      | -    | Absolute  | any                        |
/// | latitude_rad          | double            | rad  | 0         | Absolute: [-pi/2, pi/2]    |
/// | longitude_rad         | double            | rad  | 0         | Absolute: [-pi, pi]        |
/// | north_m, east_m       | double            | m    | 0         | Relative: finite, < 1000 km|
/// | altitude_reference    | AltitudeReference | -    | Wgs84     | any                        |
/// | altitude_m            | double            | m    | NaN       | finite; NaN = keep current |
/// | altimeter_setting_pa  | double            | Pa   | 101325    | Baro                       |
/// | speed_type            | SpeedType         | -    | TrueAirspeed | any (None = keep)       |
/// | speed_m_s             | double            | m/s  | 0         | >= 0 (0 = keep current)    |
/// | turn_type             | TurnType          | -    | ShortTurn | any                        |
/// | acceptance_radius_m   | double            | m    | 0         | >= 0 (0 = vehicle default) |
/// | next_waypoint         | int               | -    | 0         | 0 = next in list, or a number in the same route |
/// | contingency_waypoint_a, _b | int          | -    | 0         | 0 = none, or any number in the mission; A: link loss, B: engine failure (see above) |
/// | actions               | WaypointAction[]  | -    | none      | at most one Loiter         |
struct Waypoint {
  int number{0};
  PositionType position_type{PositionType::Absolute};
  double latitude_rad{0.0};
  double longitude_rad{0.0};
  double north_m{0.0};
  double east_m{0.0};
  AltitudeReference altitude_reference{AltitudeReference::Wgs84};
  double altitude_m{std::numeric_limits<double>::quiet_NaN()};
  double altimeter_setting_pa{101325.0};
  SpeedType speed_type{SpeedType::TrueAirspeed};
  double speed_m_s{0.0};
  TurnType turn_type{TurnType::ShortTurn};
  double acceptance_radius_m{0.0};
  int next_waypoint{0};
  int contingency_waypoint_a{0};
  int contingency_waypoint_b{0};
  std::vector<WaypointAction> actions;
};

/// A named route: an ordered list of waypoints.
struct Route {
  std::string name;                 ///< free text, unique in the mission
  std::vector<Waypoint> waypoints;  ///< flown in order unless next_waypoint says otherwise
};

/// Where a waypoint sits in a mission.
struct WaypointLocation {
  int route_index{-1};     ///< index into Mission::routes
  int waypoint_index{-1};  ///< index into Route::waypoints
};

/// A mission: routes plus the origin of relative positions.
struct Mission {
  double origin_latitude_rad{0.0};   ///< origin of Relative positions [rad]
  double origin_longitude_rad{0.0};  ///< origin of Relative positions [rad]
  std::vector<Route> routes;

  /// @return where waypoint `number` is, or nullopt if no route holds it.
  [[nodiscard]] std::optional<WaypointLocation> find(int number) const;
  /// @return the waypoint `number`, or nullptr (pointer valid while the mission is unchanged).
  [[nodiscard]] const Waypoint* waypoint(int number) const;
  /// Checks every slot of every waypoint and that numbers are unique, next waypoints are in the
  /// same route and contingency waypoints exist.
  /// @return empty when valid, else a message naming route, waypoint number, slot and value.
  [[nodiscard]] std::string validate() const;
};

}  // namespace avsim
