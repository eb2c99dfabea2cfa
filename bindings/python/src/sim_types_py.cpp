// avsim.sim value types: the enumerations and plain structs of libavsim's commands, loiter
// patterns, missions, failures and vehicle systems, bound with def_readwrite. Every struct takes
// its fields as keyword arguments (Waypoint(number=1, north_m=500.0, ...)); an unknown keyword
// raises AttributeError naming it. Lists (Mission.routes, Route.waypoints, Waypoint.actions) are
// converted copies: assign a whole list, or use the add_* methods, which append in place.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "avsim/commands.hpp"
#include "avsim/failures.hpp"
#include "avsim/loiter.hpp"
#include "avsim/mission.hpp"
#include "avsim/subsystems.hpp"
#include "avsim/vehicle.hpp"
#include "avsim/world.hpp"
#include "sim_py.hpp"

namespace py = pybind11;
using avsim_py::with_kwargs;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class E>
void add_str(py::enum_<E>& e) {
  e.def("__str__", [](E v) { return std::string(avsim::to_string(v)); }, "The enumerator name.");
}

}  // namespace

void init_sim_types(py::module_& m) {
  // ---------------------------------------------------------------- enumerations
  py::enum_<avsim::FlightMode> flight_mode(m, "FlightMode", "Autopilot mode of a vehicle.");
  flight_mode
      .value("FlightDirector", avsim::FlightMode::FlightDirector, "Holding a FlightDirectorCommand.")
      .value("Waypoint", avsim::FlightMode::Waypoint, "Flying the mission's routes.")
      .value("Loiter", avsim::FlightMode::Loiter, "Flying a LoiterPattern.")
      .value("Manual", avsim::FlightMode::Manual, "Autopilot disengaged.");
  add_str(flight_mode);

  py::enum_<avsim::CommandResult> result(m, "CommandResult",
                                         "Result of a command given to a vehicle.");
  result.value("Accepted", avsim::CommandResult::Accepted, "Applied.")
      .value("Invalid", avsim::CommandResult::Invalid, "A value is out of range; nothing changed.")
      .value("Unsupported", avsim::CommandResult::Unsupported, "The vehicle cannot do this.")
      .value("UnknownWaypoint", avsim::CommandResult::UnknownWaypoint, "No such waypoint.")
      .value("NoMission", avsim::CommandResult::NoMission, "No mission loaded.")
      .value("LimitedByEnvelope", avsim::CommandResult::LimitedByEnvelope,
             "Applied, clipped to the flight envelope.");
  add_str(result);

  py::enum_<avsim::AltitudeCommandType> act(m, "AltitudeCommandType",
                                            "Altitude channel of a FlightDirectorCommand.");
  act.value("None_", avsim::AltitudeCommandType::None, "Keep the current altitude demand.")
      .value("Altitude", avsim::AltitudeCommandType::Altitude, "Go to altitude_m.")
      .value("VerticalSpeed", avsim::AltitudeCommandType::VerticalSpeed, "Hold vertical_speed_m_s.")
      .value("RateLimitedAltitude", avsim::AltitudeCommandType::RateLimitedAltitude,
             "Go to altitude_m at no more than |vertical_speed_m_s|.");
  add_str(act);

  py::enum_<avsim::AltitudeReference> aref(m, "AltitudeReference",
                                           "What an altitude is measured from.");
  aref.value("Pressure", avsim::AltitudeReference::Pressure, "Standard-atmosphere pressure altitude.")
      .value("Baro", avsim::AltitudeReference::Baro, "Barometric altitude with a QNH.")
      .value("Agl", avsim::AltitudeReference::Agl, "Height above the terrain.")
      .value("Wgs84", avsim::AltitudeReference::Wgs84, "Height above the WGS-84 ellipsoid.");
  add_str(aref);

  py::enum_<avsim::HeadingCommandType> hct(m, "HeadingCommandType",
                                           "Heading channel of a FlightDirectorCommand.");
  hct.value("None_", avsim::HeadingCommandType::None, "Keep the current heading demand.")
      .value("Heading", avsim::HeadingCommandType::Heading, "Hold true heading heading_rad.")
      .value("Course", avsim::HeadingCommandType::Course, "Hold true course course_rad.")
      .value("HeadingAndCourse", avsim::HeadingCommandType::HeadingAndCourse,
             "Fly the course line course_rad through the present position.")
      .value("Roll", avsim::HeadingCommandType::Roll, "Hold roll angle roll_rad.")
      .value("TurnRate", avsim::HeadingCommandType::TurnRate, "Hold turn_rate_rad_s.");
  add_str(hct);

  py::enum_<avsim::SpeedType> st(m, "SpeedType", "Which speed a speed value is.");
  st.value("None_", avsim::SpeedType::None, "Keep the current speed.")
      .value("IndicatedAirspeed", avsim::SpeedType::IndicatedAirspeed, "IAS.")
      .value("TrueAirspeed", avsim::SpeedType::TrueAirspeed, "TAS.")
      .value("GroundSpeed", avsim::SpeedType::GroundSpeed, "Speed over ground.");
  add_str(st);

  py::enum_<avsim::LoiterType> lt(m, "LoiterType", "Shape of a loiter pattern.");
  lt.value("Circular", avsim::LoiterType::Circular, "A circle about the centre.")
      .value("Racetrack", avsim::LoiterType::Racetrack, "Two half circles joined by straights.")
      .value("Figure8", avsim::LoiterType::Figure8, "Two circles crossing at the centre.")
      .value("Hover", avsim::LoiterType::Hover, "Rotorcraft only (refused by fixed-wing).");
  add_str(lt);

  py::enum_<avsim::LoiterDirection> ld(m, "LoiterDirection", "Turn direction of a loiter.");
  ld.value("Clockwise", avsim::LoiterDirection::Clockwise, "Right turns.")
      .value("CounterClockwise", avsim::LoiterDirection::CounterClockwise, "Left turns.")
      .value("IntoWind", avsim::LoiterDirection::IntoWind, "First straight leg into the wind.")
      .value("VehicleChosen", avsim::LoiterDirection::VehicleChosen, "Smallest heading change.");
  add_str(ld);

  py::enum_<avsim::PositionType> pt(m, "PositionType", "How a waypoint position is given.");
  pt.value("Absolute", avsim::PositionType::Absolute, "latitude_rad, longitude_rad.")
      .value("Relative", avsim::PositionType::Relative, "north_m, east_m of the mission origin.");
  add_str(pt);

  py::enum_<avsim::TurnType> tt(m, "TurnType", "How the vehicle turns at a waypoint.");
  tt.value("ShortTurn", avsim::TurnType::ShortTurn, "Turn anticipation: cut the corner.")
      .value("FlyOver", avsim::TurnType::FlyOver, "Pass over the waypoint, then turn.");
  add_str(tt);

  py::enum_<avsim::WaypointActionType> wat(m, "WaypointActionType", "What a waypoint action does.");
  wat.value("Loiter", avsim::WaypointActionType::Loiter, "Loiter for a time or a number of turns.")
      .value("Payload", avsim::WaypointActionType::Payload, "A payload command (an ActionEvent).")
      .value("Airframe", avsim::WaypointActionType::Airframe, "An airframe command (an ActionEvent).")
      .value("VehicleSpecific", avsim::WaypointActionType::VehicleSpecific,
             "A vehicle-specific command (an ActionEvent).");
  add_str(wat);

  py::enum_<avsim::FailureKind> fk(m, "FailureKind", "What fails.");
  fk.value("EngineStop", avsim::FailureKind::EngineStop, "Engine(s) stop.")
      .value("EngineDerate", avsim::FailureKind::EngineDerate, "One ignition circuit fails.")
      .value("GpsLoss", avsim::FailureKind::GpsLoss, "No GPS: INS only (recoverable).")
      .value("InsFailure", avsim::FailureKind::InsFailure, "Inertial sensors degrade (recoverable).")
      .value("AirDataFailure", avsim::FailureKind::AirDataFailure, "Air data frozen (recoverable).")
      .value("LinkLoss", avsim::FailureKind::LinkLoss, "Command link down (recoverable).")
      .value("ElectricalFailure", avsim::FailureKind::ElectricalFailure, "Generator lost.")
      .value("SubsystemFault", avsim::FailureKind::SubsystemFault,
             "Only sets a subsystem's health (recoverable).");
  add_str(fk);

  py::enum_<avsim::Subsystem> sub(m, "Subsystem", "The subsystems whose health is reported.");
  for (std::size_t i = 0; i < avsim::kSubsystemCount; ++i) {
    const auto s = static_cast<avsim::Subsystem>(i);
    sub.value(avsim::to_string(s), s);
  }
  add_str(sub);

  py::enum_<avsim::HealthState> hs(m, "HealthState", "Health of a subsystem, least to most severe.");
  for (int i = 0; i <= static_cast<int>(avsim::HealthState::Failed); ++i) {
    const auto h = static_cast<avsim::HealthState>(i);
    hs.value(avsim::to_string(h), h);
  }
  add_str(hs);

  py::enum_<avsim::TerminationState> ts(m, "TerminationState", "Flight termination system state.");
  ts.value("Safe", avsim::TerminationState::Safe, "Not armed.")
      .value("Armed", avsim::TerminationState::Armed, "Armed: execute terminates the flight.")
      .value("Executed", avsim::TerminationState::Executed, "Flight terminated.");
  add_str(ts);

  py::enum_<avsim::VehiclePhase> vp(m, "VehiclePhase", "Phase of a vehicle's life (AV State).");
  vp.value("PowerUp", avsim::VehiclePhase::PowerUp, "Parked, systems starting.")
      .value("PreStart", avsim::VehiclePhase::PreStart, "Parked, engines not running.")
      .value("PreLaunch", avsim::VehiclePhase::PreLaunch, "Parked, engines running.")
      .value("LaunchAbort", avsim::VehiclePhase::LaunchAbort, "A launch was aborted.")
      .value("Flight", avsim::VehiclePhase::Flight, "Airborne, flying its mode.")
      .value("Contingency", avsim::VehiclePhase::Contingency, "Engine-out glide or link-loss return.")
      .value("Terminated", avsim::VehiclePhase::Terminated, "Flight termination executed.")
      .value("Landed", avsim::VehiclePhase::Landed, "On the ground after a flight.");
  add_str(vp);

  py::enum_<avsim::LinkLossAction> lla(m, "LinkLossAction", "Reaction to a lost command link.");
  lla.value("Continue", avsim::LinkLossAction::Continue, "Carry on.")
      .value("ReturnHome", avsim::LinkLossAction::ReturnHome, "Fly home and circle there.");
  add_str(lla);

  // ---------------------------------------------------------------- commands
  using FD = avsim::FlightDirectorCommand;
  py::class_<FD> fd(m, "FlightDirectorCommand", R"pbdoc(A Flight Director (steering) command in SI:
three independent channels, altitude, heading and speed; a channel of type None_ keeps what it was
doing. Headings/courses are true [rad]; roll right wing down positive; vertical speed up positive.
Example: FlightDirectorCommand(heading_type=HeadingCommandType.Heading, heading_rad=1.57).)pbdoc");
  with_kwargs(fd, {"altitude_type", "altitude_reference", "altitude_m", "vertical_speed_m_s",
                   "heading_type", "heading_rad", "course_rad", "roll_rad", "turn_rate_rad_s",
                   "speed_type", "speed_m_s"});
  fd.def_readwrite("altitude_type", &FD::altitude_type, "AltitudeCommandType (default None_).")
      .def_readwrite("altitude_reference", &FD::altitude_reference, "AltitudeReference (Wgs84).")
      .def_readwrite("altitude_m", &FD::altitude_m, "Commanded altitude [m].")
      .def_readwrite("altimeter_setting_pa", &FD::altimeter_setting_pa, "QNH for Baro [Pa].")
      .def_readwrite("vertical_speed_m_s", &FD::vertical_speed_m_s, "Vertical speed, up [m/s].")
      .def_readwrite("heading_type", &FD::heading_type, "HeadingCommandType (default None_).")
      .def_readwrite("heading_rad", &FD::heading_rad, "True heading [rad].")
      .def_readwrite("course_rad", &FD::course_rad, "True course over ground [rad].")
      .def_readwrite("roll_rad", &FD::roll_rad, "Roll angle, right wing down [rad].")
      .def_readwrite("roll_rate_rad_s", &FD::roll_rate_rad_s, "Roll-rate limit [rad/s]; 0 default.")
      .def_readwrite("turn_rate_rad_s", &FD::turn_rate_rad_s, "Turn rate, right positive [rad/s].")
      .def_readwrite("speed_type", &FD::speed_type, "SpeedType (default None_).")
      .def_readwrite("speed_m_s", &FD::speed_m_s, "Commanded speed [m/s].")
      .def("validate", &FD::validate, "Empty string when valid, else why not.");

  using LP = avsim::LoiterPattern;
  py::class_<LP> lp(m, "LoiterPattern", R"pbdoc(A loiter pattern (circular, racetrack or figure-8)
about a centre (geodetic [rad]); radius and length [m]; bearing of the long axis true [rad].
altitude_m NaN keeps the present altitude; speed_type None_ keeps the present speed.)pbdoc");
  with_kwargs(lp, {"type", "latitude_rad", "longitude_rad", "radius_m", "length_m", "bearing_rad",
                   "direction", "altitude_m", "speed_type", "speed_m_s"});
  lp.def_readwrite("type", &LP::type, "LoiterType (Circular).")
      .def_readwrite("latitude_rad", &LP::latitude_rad, "Centre latitude [rad].")
      .def_readwrite("longitude_rad", &LP::longitude_rad, "Centre longitude [rad].")
      .def_readwrite("radius_m", &LP::radius_m, "Turn radius [m]; 0 = the vehicle's minimum.")
      .def_readwrite("length_m", &LP::length_m, "Distance between the turn centres [m].")
      .def_readwrite("bearing_rad", &LP::bearing_rad, "True direction of the long axis [rad].")
      .def_readwrite("direction", &LP::direction, "LoiterDirection (VehicleChosen).")
      .def_readwrite("altitude_reference", &LP::altitude_reference, "AltitudeReference (Wgs84).")
      .def_readwrite("altitude_m", &LP::altitude_m, "Loiter altitude [m]; NaN keeps the current.")
      .def_readwrite("altimeter_setting_pa", &LP::altimeter_setting_pa, "QNH for Baro [Pa].")
      .def_readwrite("speed_type", &LP::speed_type, "SpeedType (None_ keeps the current speed).")
      .def_readwrite("speed_m_s", &LP::speed_m_s, "Loiter speed [m/s].")
      .def("validate", &LP::validate, "Empty string when valid, else why not.");

  // ---------------------------------------------------------------- missions
  using WA = avsim::WaypointAction;
  py::class_<WA> wa(m, "WaypointAction", R"pbdoc(An action at a waypoint: a loiter (for loiter_time_s
[s] or loiter_turns turns; both 0 = until commanded) or a payload/airframe/vehicle-specific command
reported as an ActionEvent when the waypoint is reached.)pbdoc");
  with_kwargs(wa, {"type", "loiter", "loiter_time_s", "loiter_turns", "target_id", "command",
                   "value", "text", "payload"});
  wa.def_readwrite("type", &WA::type, "WaypointActionType.")
      .def_readwrite("loiter", &WA::loiter, "LoiterPattern (centre = the waypoint).")
      .def_readwrite("loiter_time_s", &WA::loiter_time_s, "Loiter this long [s].")
      .def_readwrite("loiter_turns", &WA::loiter_turns, "Loiter this many turns.")
      .def_readwrite("target_id", &WA::target_id, "Payload station / airframe function / code.")
      .def_readwrite("command", &WA::command, "Command value.")
      .def_readwrite("value", &WA::value, "Free parameter.")
      .def_readwrite("text", &WA::text, "Free text.")
      .def_readwrite("payload", &WA::payload,
                     "PayloadCommand given to the vehicle's payload when the waypoint is reached "
                     "(Payload type), or None.")
      .def_static(
          "make_loiter",
          [](double time_s, double turns, const LP& pattern) {
            WA a;
            a.type = avsim::WaypointActionType::Loiter;
            a.loiter = pattern;
            a.loiter_time_s = time_s;
            a.loiter_turns = turns;
            return a;
          },
          py::arg("time_s") = 0.0, py::arg("turns") = 0.0, py::arg("pattern") = LP{},
          "A loiter action: time_s [s] or turns (both 0: until commanded) of `pattern`.")
      .def_static(
          "make_command",
          [](avsim::WaypointActionType type, int target_id, int command, double value,
             const std::string& text) {
            WA a;
            a.type = type;
            a.target_id = target_id;
            a.command = command;
            a.value = value;
            a.text = text;
            return a;
          },
          py::arg("type"), py::arg("target_id") = 0, py::arg("command") = 0,
          py::arg("value") = 0.0, py::arg("text") = std::string{},
          "A Payload, Airframe or VehicleSpecific action.");

  using WP = avsim::Waypoint;
  py::class_<WP> wp(m, "Waypoint", R"pbdoc(A position waypoint: absolute (latitude_rad, longitude_rad)
or relative (north_m, east_m of the mission origin); altitude_m [m] in altitude_reference (NaN
keeps the current); speed_m_s [m/s] of speed_type (0 keeps the current); turn_type;
next_waypoint (0 = the next in the route); actions (list of WaypointAction, a copy).)pbdoc");
  with_kwargs(wp, {"number", "position_type", "latitude_rad", "longitude_rad", "north_m", "east_m",
                   "altitude_m", "speed_m_s", "turn_type", "next_waypoint", "actions"});
  wp.def_readwrite("number", &WP::number, "1..65535, unique in the mission.")
      .def_readwrite("position_type", &WP::position_type, "PositionType (Absolute).")
      .def_readwrite("latitude_rad", &WP::latitude_rad, "Geodetic latitude [rad] (Absolute).")
      .def_readwrite("longitude_rad", &WP::longitude_rad, "Longitude [rad] (Absolute).")
      .def_readwrite("north_m", &WP::north_m, "North of the mission origin [m] (Relative).")
      .def_readwrite("east_m", &WP::east_m, "East of the mission origin [m] (Relative).")
      .def_readwrite("altitude_reference", &WP::altitude_reference, "AltitudeReference (Wgs84).")
      .def_readwrite("altitude_m", &WP::altitude_m, "Altitude [m]; NaN keeps the current.")
      .def_readwrite("altimeter_setting_pa", &WP::altimeter_setting_pa, "QNH for Baro [Pa].")
      .def_readwrite("speed_type", &WP::speed_type, "SpeedType (TrueAirspeed).")
      .def_readwrite("speed_m_s", &WP::speed_m_s, "Speed [m/s]; 0 keeps the current.")
      .def_readwrite("turn_type", &WP::turn_type, "TurnType (ShortTurn).")
      .def_readwrite("acceptance_radius_m", &WP::acceptance_radius_m,
                     "Reached within this distance [m]; 0 = the vehicle default.")
      .def_readwrite("next_waypoint", &WP::next_waypoint, "Following waypoint; 0 = next in list.")
      .def_readwrite("contingency_waypoint_a", &WP::contingency_waypoint_a, "0 = none.")
      .def_readwrite("contingency_waypoint_b", &WP::contingency_waypoint_b, "0 = none.")
      .def_readwrite("actions", &WP::actions, "List of WaypointAction (a copy: assign a list).")
      .def(
          "add_action", [](WP& w, const WA& a) { w.actions.push_back(a); }, py::arg("action"),
          "Append an action (in place).")
      .def_static(
          "relative",
          [](int number, double north_m, double east_m, double altitude_m, double speed_m_s,
             avsim::TurnType turn_type) {
            WP w;
            w.number = number;
            w.position_type = avsim::PositionType::Relative;
            w.north_m = north_m;
            w.east_m = east_m;
            w.altitude_m = altitude_m;
            w.speed_m_s = speed_m_s;
            w.turn_type = turn_type;
            return w;
          },
          py::arg("number"), py::arg("north_m"), py::arg("east_m"), py::arg("altitude_m") = kNaN,
          py::arg("speed_m_s") = 0.0, py::arg("turn_type") = avsim::TurnType::ShortTurn,
          "A waypoint north_m/east_m [m] of the mission origin at altitude_m [m WGS-84], "
          "speed_m_s [m/s TAS].")
      .def_static(
          "absolute",
          [](int number, double latitude_rad, double longitude_rad, double altitude_m,
             double speed_m_s, avsim::TurnType turn_type) {
            WP w;
            w.number = number;
            w.position_type = avsim::PositionType::Absolute;
            w.latitude_rad = latitude_rad;
            w.longitude_rad = longitude_rad;
            w.altitude_m = altitude_m;
            w.speed_m_s = speed_m_s;
            w.turn_type = turn_type;
            return w;
          },
          py::arg("number"), py::arg("latitude_rad"), py::arg("longitude_rad"),
          py::arg("altitude_m") = kNaN, py::arg("speed_m_s") = 0.0,
          py::arg("turn_type") = avsim::TurnType::ShortTurn,
          "A waypoint at latitude_rad/longitude_rad [rad], altitude_m [m WGS-84], speed_m_s "
          "[m/s TAS].");

  using RT = avsim::Route;
  py::class_<RT> rt(m, "Route", "A named route: an ordered list of Waypoint (a copy).");
  with_kwargs(rt, {"name", "waypoints"});
  rt.def_readwrite("name", &RT::name, "Route name, unique in the mission.")
      .def_readwrite("waypoints", &RT::waypoints, "List of Waypoint (a copy: assign a list).")
      .def(
          "add_waypoint", [](RT& r, const WP& w) { r.waypoints.push_back(w); }, py::arg("waypoint"),
          "Append a waypoint (in place).");

  using MI = avsim::Mission;
  py::class_<MI> mi(m, "Mission", R"pbdoc(A mission: routes of waypoints plus the origin of relative
positions (origin_latitude_rad, origin_longitude_rad [rad]). Upload with Vehicle.set_mission.)pbdoc");
  with_kwargs(mi, {"origin_latitude_rad", "origin_longitude_rad", "routes"});
  mi.def_readwrite("origin_latitude_rad", &MI::origin_latitude_rad, "Origin latitude [rad].")
      .def_readwrite("origin_longitude_rad", &MI::origin_longitude_rad, "Origin longitude [rad].")
      .def_readwrite("routes", &MI::routes, "List of Route (a copy: assign a list).")
      .def(
          "add_route", [](MI& mm, const RT& r) { mm.routes.push_back(r); }, py::arg("route"),
          "Append a route (in place).")
      .def(
          "waypoint",
          [](const MI& mm, int number) -> py::object {
            const WP* w = mm.waypoint(number);
            return w ? py::cast(*w) : py::none();
          },
          py::arg("number"), "Copy of waypoint `number`, or None.")
      .def("validate", &MI::validate, "Empty string when valid, else the first problem.");

  // ---------------------------------------------------------------- failures and systems
  using SF = avsim::ScheduledFailure;
  py::class_<SF> sf(m, "ScheduledFailure", R"pbdoc(A failure from start_s to end_s [s of simulation
time] (end_s = inf: permanent); engine -1 = all; subsystem/state/text for SubsystemFault.)pbdoc");
  with_kwargs(sf, {"kind", "start_s", "end_s", "engine", "subsystem", "state", "text"});
  sf.def_readwrite("kind", &SF::kind, "FailureKind.")
      .def_readwrite("start_s", &SF::start_s, "Start time [s].")
      .def_readwrite("end_s", &SF::end_s, "End time [s] (inf: permanent).")
      .def_readwrite("engine", &SF::engine, "Engine index, -1 = all.")
      .def_readwrite("subsystem", &SF::subsystem, "Subsystem (SubsystemFault).")
      .def_readwrite("state", &SF::state, "HealthState (SubsystemFault).")
      .def_readwrite("text", &SF::text, "Free text.")
      .def("validate", &SF::validate, "Empty string when valid, else why not.");

  using FE = avsim::FailureEvent;
  py::class_<FE>(m, "FailureEvent", "A failure beginning or ending (SimulatedVehicle.failure_log).")
      .def_readonly("time_s", &FE::time_s, "When [s].")
      .def_readonly("begins", &FE::begins, "False: the failure ends.")
      .def_readonly("random", &FE::random, "Drawn by the random generator.")
      .def_readonly("failure", &FE::failure, "The ScheduledFailure.")
      .def("__repr__", [](const FE& e) {
        return std::string("FailureEvent(") + std::to_string(e.time_s) + " s, " +
               avsim::to_string(e.failure.kind) + (e.begins ? " begins)" : " ends)");
      });

  using LS = avsim::LightsState;
  py::class_<LS> ls(m, "LightsState", "Exterior lights.");
  with_kwargs(ls, {"navigation", "strobe", "landing", "infrared"});
  ls.def_readwrite("navigation", &LS::navigation, "Navigation lights.")
      .def_readwrite("strobe", &LS::strobe, "Strobe.")
      .def_readwrite("landing", &LS::landing, "Landing light.")
      .def_readwrite("infrared", &LS::infrared, "Infrared light.");

  using SYS = avsim::VehicleSystemsState;
  py::class_<SYS>(m, "VehicleSystemsState", "Engine, energy, lights and termination state (SI).")
      .def_readonly("engine_count", &SYS::engine_count, "Engines.")
      .def_readonly("engine_running", &SYS::engine_running, "Every engine running.")
      .def_readonly("engine_failed", &SYS::engine_failed, "An injected failure stopped an engine.")
      .def_readonly("engine_derated", &SYS::engine_derated, "An injected failure derates one.")
      .def_readonly("engine_power_w", &SYS::engine_power_w, "Shaft power, all engines [W].")
      .def_readonly("fuel_kg", &SYS::fuel_kg, "Fuel on board [kg].")
      .def_readonly("fuel_initial_kg", &SYS::fuel_initial_kg, "Fuel at the start [kg].")
      .def_readonly("battery_energy_j", &SYS::battery_energy_j, "Battery energy left [J].")
      .def_readonly("battery_capacity_j", &SYS::battery_capacity_j, "Battery capacity [J].")
      .def_readonly("energy_fraction", &SYS::energy_fraction, "Energy left, fraction [0, 1].")
      .def_readonly("lights", &SYS::lights, "LightsState.")
      .def_readonly("termination", &SYS::termination, "TerminationState.")
      .def_readonly("link_lost", &SYS::link_lost, "Command link down.")
      .def_readonly("gliding", &SYS::gliding, "Flying the engine-out glide.")
      .def_readonly("returning_home", &SYS::returning_home, "Flying home after a link loss.")
      .def_readonly("on_ground", &SYS::on_ground, "Reached the terrain (no longer stepped).")
      .def_readonly("energy_usage_rate_per_s", &SYS::energy_usage_rate_per_s,
                    "Rate the energy fraction falls [1/s].")
      .def_readonly("thrust_n", &SYS::thrust_n, "Propulsive force along body x [N].")
      .def_readonly("available_thrust_n", &SYS::available_thrust_n,
                    "Full-throttle thrust at the start condition [N].")
      .def_readonly("phase", &SYS::phase, "VehiclePhase.");

  using SH = avsim::SubsystemHealth;
  py::class_<SH>(m, "SubsystemHealth", "Health of one subsystem.")
      .def_readonly("state", &SH::state, "HealthState.")
      .def_readonly("text", &SH::text, "Reason (empty when Nominal).");

  // ---------------------------------------------------------------- autopilot and navigation
  using AS = avsim::AutopilotStatus;
  py::class_<AS>(m, "AutopilotStatus", "What the autopilot commands now (SI, after envelope limits).")
      .def_readonly("altitude_target_msl_m", &AS::altitude_target_msl_m, "Altitude demand [m].")
      .def_readonly("altitude_final_msl_m", &AS::altitude_final_msl_m, "Final altitude [m].")
      .def_readonly("climb_rate_demand_m_s", &AS::climb_rate_demand_m_s, "Climb demand [m/s].")
      .def_readonly("airspeed_target_tas_m_s", &AS::airspeed_target_tas_m_s, "TAS demand [m/s].")
      .def_readonly("heading_target_rad", &AS::heading_target_rad,
                    "Heading held, or the one making good the course held [rad].")
      .def_readonly("course_target_rad", &AS::course_target_rad, "Ground track held [rad].")
      .def_readonly("heading_command_type", &AS::heading_command_type,
                    "HeadingCommandType guidance holds.")
      .def_readonly("altitude_command_type", &AS::altitude_command_type,
                    "AltitudeCommandType held (None in the glide).")
      .def_readonly("roll_demand_rad", &AS::roll_demand_rad, "Roll demand [rad].")
      .def_readonly("pitch_demand_rad", &AS::pitch_demand_rad, "Pitch demand [rad].")
      .def_readonly("turn_rate_demand_rad_s", &AS::turn_rate_demand_rad_s, "[rad/s].")
      .def_readonly("elevator_cmd_norm", &AS::elevator_cmd_norm, "Elevator [-1, 1].")
      .def_readonly("aileron_cmd_norm", &AS::aileron_cmd_norm, "Aileron [-1, 1].")
      .def_readonly("rudder_cmd_norm", &AS::rudder_cmd_norm, "Rudder [-1, 1].")
      .def_readonly("throttle_cmd_norm", &AS::throttle_cmd_norm, "Throttle [0, 1].")
      .def_readonly("min_speed_tas_m_s", &AS::min_speed_tas_m_s, "Stall-margin speed [m/s].")
      .def_readonly("max_speed_tas_m_s", &AS::max_speed_tas_m_s, "Maximum speed [m/s].")
      .def_readonly("bank_limited", &AS::bank_limited, "Roll demand clipped.")
      .def_readonly("pitch_limited", &AS::pitch_limited, "Pitch demand clipped.")
      .def_readonly("speed_limited", &AS::speed_limited, "Speed demand clipped.")
      .def_readonly("underspeed", &AS::underspeed, "Below the minimum speed.")
      .def_readonly("engine_out", &AS::engine_out,
                    "Flying the engine-out glide (VehicleConfig engine_out).")
      .def_readonly("engine_out_derated", &AS::engine_out_derated,
                    "The glide was started by a derate (throttle at its limit).")
      .def_readonly("glide_speed_eas_m_s", &AS::glide_speed_eas_m_s,
                    "Best-glide speed flown in the glide, EAS [m/s] (0: none).")
      .def_readonly("throttle_limit_norm", &AS::throttle_limit_norm,
                    "Throttle limit in force (set_throttle_limit) [0, 1].");

  using TR = avsim::TurnReport;
  py::class_<TR>(m, "TurnReport", "A turn at a waypoint onto the next leg, as planned (SI).")
      .def_readonly("waypoint", &TR::waypoint, "Waypoint turned at (0: none yet).")
      .def_readonly("type", &TR::type, "The waypoint's TurnType.")
      .def_readonly("tangent_arc", &TR::tangent_arc, "Flown as the fly-by tangent arc.")
      .def_readonly("turn_angle_rad", &TR::turn_angle_rad, "Change of ground track [rad].")
      .def_readonly("radius_m", &TR::radius_m, "Turn radius [m].")
      .def_readonly("anticipation_m", &TR::anticipation_m, "Turn began this far before [m].")
      .def_readonly("passage_distance_m", &TR::passage_distance_m, "Predicted passage [m].")
      .def_readonly("join_distance_m", &TR::join_distance_m, "Joins the next leg this far on [m].")
      .def_readonly("path_length_m", &TR::path_length_m, "Length of the turn path [m].");

  using NST = avsim::NavigationStatus;
  py::class_<NST>(m, "NavigationStatus", "Waypoint and loiter progress (SI).")
      .def_readonly("route_index", &NST::route_index, "Route flown, -1 if none.")
      .def_readonly("route_name", &NST::route_name, "Its name.")
      .def_readonly("from_waypoint", &NST::from_waypoint, "0 = where the leg began.")
      .def_readonly("to_waypoint", &NST::to_waypoint, "Waypoint flown to (0: none).")
      .def_readonly("next_waypoint", &NST::next_waypoint, "The one after it (0: end).")
      .def_readonly("last_reached_waypoint", &NST::last_reached_waypoint, "Last reached.")
      .def_readonly("waypoints_reached", &NST::waypoints_reached, "Count since the mission loaded.")
      .def_readonly("distance_to_go_m", &NST::distance_to_go_m, "Horizontal distance to go [m].")
      .def_readonly("cross_track_m", &NST::cross_track_m, "Right of the leg positive [m].")
      .def_readonly("route_finished", &NST::route_finished, "End of route reached.")
      .def_readonly("in_waypoint_action", &NST::in_waypoint_action, "A loiter action runs.")
      .def_readonly("in_turn", &NST::in_turn, "Flying the turn path onto the leg.")
      .def_readonly("turn", &NST::turn, "TurnReport of the last turn begun.")
      .def_readonly("loiter", &NST::loiter, "LoiterPattern in use (after envelope limits).")
      .def_readonly("loiter_captured", &NST::loiter_captured, "Flying the pattern itself.")
      .def_readonly("loiter_turns_flown", &NST::loiter_turns_flown, "Turns since capture.")
      .def_readonly("loiter_time_s", &NST::loiter_time_s, "Time since capture [s].")
      .def_readonly("loiter_clockwise", &NST::loiter_clockwise, "Direction flown.");

  using AE = avsim::ActionEvent;
  py::class_<AE>(m, "ActionEvent", "A payload/airframe/vehicle-specific action that came due.")
      .def_readonly("time_s", &AE::time_s, "When [s].")
      .def_readonly("waypoint", &AE::waypoint, "At which waypoint.")
      .def_readonly("action", &AE::action, "The WaypointAction.");
}
