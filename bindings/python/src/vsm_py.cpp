// avsim.vsm: a Python CUCS speaking STANAG 4586 Edition 2.5 over UDP, on libvsm's CucsClient and
// UdpTransport, with the message types it needs: discovery, LOI/control requests, field
// configuration, mission upload/download, mode/steering/loiter/engine/lights/termination
// commands, and the live telemetry it tracks (inertial states, operating mode and states,
// from/to/next waypoints, subsystem alerts and reports).
//
// The client owns its UDP socket. Nothing runs in the background: poll() (or run_for /
// wait_for, which poll in a loop with the GIL released while waiting on the socket) receives
// and tracks what arrived and sends the keep-alive. Times default to the wall clock (Unix s).
#include <poll.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "sim_py.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/error.hpp"
#include "vsm/mission.hpp"
#include "vsm/udp_transport.hpp"

namespace py = pybind11;
using avsim_py::with_kwargs;

namespace {

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
double now_or(const std::optional<double>& t) { return t ? *t : unix_now_s(); }

template <class E>
py::enum_<E> add_enum(py::module_& m, const char* name, const char* doc,
                      std::initializer_list<std::pair<const char*, E>> values) {
  py::enum_<E> e(m, name, doc);
  for (const auto& [n, v] : values) e.value(n, v);
  e.def("__str__", [](E v) { return std::string(vsm::to_string(v)); }, "The enumerator name.");
  return e;
}

template <std::size_t N>
std::string str_of(const vsm::FixedString<N>& s) {
  return std::string(s.view());
}
template <std::size_t N>
void set_fixed(vsm::FixedString<N>& s, const std::string& v, const char* field) {
  if (!s.assign(v)) {
    throw py::value_error(std::string(field) + ": '" + v + "' is longer than " +
                          std::to_string(N) + " characters");
  }
}

std::vector<int> levels_of(vsm::LoiSet s) {
  std::vector<int> out;
  for (int l = 1; l <= 5; ++l) {
    if (s.has(l)) out.push_back(l);
  }
  return out;
}

py::dict outcome_dict(const vsm::TransferOutcome& o) {
  py::dict d;
  d["state"] = vsm::to_string(o.state);
  d["attempts"] = o.attempts;
  d["verified"] = o.verified;
  d["reason"] = o.reason;
  return d;
}

/// The CUCS: a UDP socket and a vsm::CucsClient on it.
struct PyCucs {
  std::unique_ptr<vsm::UdpTransport> udp;
  std::unique_ptr<vsm::CucsClient> client;

  PyCucs(const std::string& vsm_address, std::uint32_t cucs_id, const std::string& bind_address,
         std::uint16_t port, double keepalive_interval_s) {
    vsm::UdpOptions uo;
    uo.bind_address = bind_address;
    uo.port = port;
    udp = std::make_unique<vsm::UdpTransport>(uo);
    vsm::CucsClientConfig c;
    c.cucs_id = cucs_id;
    c.vsm = vsm::Endpoint::resolve(vsm_address);
    if (c.vsm.port == 0) c.vsm.port = 4586;
    c.keepalive_interval_s = keepalive_interval_s;
    client = std::make_unique<vsm::CucsClient>(c, *udp);
  }

  const vsm::VehicleView& view(std::uint32_t id, const char* fn) const {
    const vsm::VehicleView* v = client->vehicle(id);
    if (!v) {
      throw py::key_error(std::string("CucsClient.") + fn + ": no vehicle " + std::to_string(id) +
                          " has been heard from (discover() and poll() first)");
    }
    return *v;
  }
  template <class T>
  py::object last(std::uint32_t id) const {
    const vsm::VehicleView* v = client->vehicle(id);
    if (!v) return py::none();
    const T* p = v->template get<T>();
    return p ? py::cast(*p) : py::none();
  }
  static void check(const vsm::EncodeResult& r, const char* what) {
    if (!r.ok()) {
      throw py::value_error(std::string(what) + ": not sent: " + vsm::to_string(r.status) +
                            (r.field && *r.field ? std::string(" (field ") + r.field + ")" : ""));
    }
  }
  void send(std::uint32_t id, const vsm::Message& m, const std::optional<double>& t,
            const char* what) {
    check(client->send(id, m, now_or(t)), what);
  }
  /// Polls for `duration_s` of wall time (waiting on the socket between polls, GIL released).
  std::size_t run_for(double duration_s) {
    std::size_t n = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    py::gil_scoped_release release;
    do {
      n += client->poll(unix_now_s());
      pollfd fd{udp->native_handle(), POLLIN, 0};
      (void)::poll(&fd, 1, 5);
    } while (std::chrono::steady_clock::now() < end);
    n += client->poll(unix_now_s());
    return n;
  }
  /// Polls until condition() is true or timeout_s of wall time passed. @return condition().
  bool wait_for(const py::function& condition, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      client->poll(unix_now_s());
      if (py::bool_(condition())) return true;  // any truthy value
      if (std::chrono::steady_clock::now() >= end) return false;
      {
        py::gil_scoped_release release;
        pollfd fd{udp->native_handle(), POLLIN, 0};
        (void)::poll(&fd, 1, 5);
      }
    }
  }
};

/// A received field configuration message as a Python object (or a dict naming its kind).
py::object to_python(const vsm::Message& m) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, vsm::FieldConfigurationIntegerResponse> ||
                      std::is_same_v<T, vsm::FieldConfigurationDoubleResponse> ||
                      std::is_same_v<T, vsm::FieldConfigurationEnumeratedResponse> ||
                      std::is_same_v<T, vsm::FieldConfigurationCommand>) {
          return py::cast(x);
        } else {
          py::dict d;
          d["kind"] = vsm::to_string(vsm::kind_of(vsm::Message{x}));
          return d;
        }
      },
      m);
}

}  // namespace

void init_vsm(py::module_& m) {
  m.attr("__doc__") = R"pbdoc(STANAG 4586 (Edition 2.5) CUCS client over UDP: discover vehicles,
request levels of interoperability and control, request field configuration, upload and download
missions, command modes, steering, loiter, engines, lights and flight termination, and read the
telemetry the VSM sends. SI units and radians, as libvsm's message types.)pbdoc";
  py::register_exception<vsm::Error>(m, "Error", PyExc_RuntimeError).doc() =
      "Error raised by libvsm (bad option, socket error, malformed address).";
  m.attr("BROADCAST_ID") = vsm::kBroadcastId;

  // ---------------------------------------------------------------- enumerations
  using namespace vsm;
  add_enum<AltitudeType>(m, "AltitudeType", "Altitude reference.",
                         {{"Pressure", AltitudeType::Pressure}, {"Baro", AltitudeType::Baro},
                          {"Agl", AltitudeType::Agl}, {"Wgs84", AltitudeType::Wgs84}});
  add_enum<SpeedType>(m, "SpeedType", "Speed reference.",
                      {{"Indicated", SpeedType::Indicated}, {"True_", SpeedType::True},
                       {"Ground", SpeedType::Ground}});
  add_enum<WaypointSpeedType>(m, "WaypointSpeedType", "Waypoint speed reference (#802).",
                              {{"Indicated", WaypointSpeedType::Indicated},
                               {"True_", WaypointSpeedType::True},
                               {"Ground", WaypointSpeedType::Ground},
                               {"ArrivalTime", WaypointSpeedType::ArrivalTime}});
  add_enum<AltitudeCommandType>(m, "AltitudeCommandType", "Altitude command type (#43).",
                                {{"None_", AltitudeCommandType::None},
                                 {"Altitude", AltitudeCommandType::Altitude},
                                 {"VerticalSpeed", AltitudeCommandType::VerticalSpeed},
                                 {"RateLimitedAltitude", AltitudeCommandType::RateLimitedAltitude}});
  add_enum<HeadingCommandType>(m, "HeadingCommandType", "Heading command type (#43).",
                               {{"None_", HeadingCommandType::None},
                                {"Heading", HeadingCommandType::Heading},
                                {"Course", HeadingCommandType::Course},
                                {"HeadingAndCourse", HeadingCommandType::HeadingAndCourse},
                                {"Roll", HeadingCommandType::Roll},
                                {"HeadingRate", HeadingCommandType::HeadingRate}});
  add_enum<LoiterType>(m, "LoiterType", "Loiter pattern (#41, #803).",
                       {{"Circular", LoiterType::Circular}, {"Racetrack", LoiterType::Racetrack},
                        {"FigureEight", LoiterType::FigureEight}, {"Hover", LoiterType::Hover}});
  add_enum<LoiterDirection>(m, "LoiterDirection", "Loiter turn direction.",
                            {{"VehicleDependent", LoiterDirection::VehicleDependent},
                             {"Clockwise", LoiterDirection::Clockwise},
                             {"CounterClockwise", LoiterDirection::CounterClockwise},
                             {"IntoTheWind", LoiterDirection::IntoTheWind}});
  add_enum<FlightPathControlMode>(
      m, "FlightPathControlMode", "Flight path control mode (#42, #106).",
      {{"NoMode", FlightPathControlMode::NoMode},
       {"FlightDirector", FlightPathControlMode::FlightDirector},
       {"Waypoint", FlightPathControlMode::Waypoint}, {"Loiter", FlightPathControlMode::Loiter},
       {"Autopilot", FlightPathControlMode::Autopilot},
       {"TerrainAvoidance", FlightPathControlMode::TerrainAvoidance},
       {"NavAidSlaved", FlightPathControlMode::NavAidSlaved},
       {"AutolandEngage", FlightPathControlMode::AutolandEngage},
       {"AutolandWaveOff", FlightPathControlMode::AutolandWaveOff},
       {"Launch", FlightPathControlMode::Launch},
       {"SlaveToSensor", FlightPathControlMode::SlaveToSensor}});
  add_enum<MissionTransferStatus>(m, "MissionTransferStatus", "Mission transfer status (#900).",
                                  {{"InProgress", MissionTransferStatus::InProgress},
                                   {"Complete", MissionTransferStatus::Complete},
                                   {"Aborted", MissionTransferStatus::Aborted}});
  add_enum<TurnType>(m, "TurnType", "Waypoint turn type (#802).",
                     {{"ShortTurn", TurnType::ShortTurn}, {"Flyover", TurnType::Flyover}});
  add_enum<LocationType>(m, "LocationType", "Waypoint location type (#802).",
                         {{"Absolute", LocationType::Absolute}, {"Relative", LocationType::Relative}});
  add_enum<RouteType>(m, "RouteType", "Route type (#801).",
                      {{"Launch", RouteType::Launch}, {"Approach", RouteType::Approach},
                       {"Flight", RouteType::Flight}, {"ContingencyA", RouteType::ContingencyA},
                       {"ContingencyB", RouteType::ContingencyB}});
  add_enum<EngineCommandType>(m, "EngineCommandType", "Engine command (#45).",
                              {{"Stop", EngineCommandType::Stop}, {"Start", EngineCommandType::Start},
                               {"Enable", EngineCommandType::Enable}});
  add_enum<EngineStatus>(m, "EngineStatus", "Engine status (#105).",
                         {{"Stopped", EngineStatus::Stopped}, {"Started", EngineStatus::Started},
                          {"Running", EngineStatus::Running}});
  add_enum<FlightTerminationState>(m, "FlightTerminationState", "Flight termination (#46, #108).",
                                   {{"Reset", FlightTerminationState::Reset},
                                    {"Arm", FlightTerminationState::Arm},
                                    {"Execute", FlightTerminationState::Execute}});
  add_enum<ControlledStationMode>(m, "ControlledStationMode", "Request mode of #1.",
                                  {{"Relinquish", ControlledStationMode::Relinquish},
                                   {"RequestControl", ControlledStationMode::RequestControl},
                                   {"OverrideControl", ControlledStationMode::OverrideControl}});
  add_enum<SubsystemId>(m, "SubsystemId", "Subsystem (#1100, #1101).",
                        {{"Engine", SubsystemId::Engine}, {"Mechanical", SubsystemId::Mechanical},
                         {"Electrical", SubsystemId::Electrical}, {"Comms", SubsystemId::Comms},
                         {"PropulsionEnergy", SubsystemId::PropulsionEnergy},
                         {"Navigation", SubsystemId::Navigation}, {"Payload", SubsystemId::Payload},
                         {"Recovery", SubsystemId::Recovery},
                         {"EnvironmentalControl", SubsystemId::EnvironmentalControl},
                         {"VsmStatus", SubsystemId::VsmStatus},
                         {"AirDataTerminal", SubsystemId::AirDataTerminal},
                         {"GroundDataTerminal", SubsystemId::GroundDataTerminal}});
  add_enum<SubsystemState>(m, "SubsystemState", "Subsystem state / alert priority.",
                           {{"NoStatus", SubsystemState::NoStatus},
                            {"Nominal", SubsystemState::Nominal},
                            {"Caution", SubsystemState::Caution},
                            {"Warning", SubsystemState::Warning},
                            {"Emergency", SubsystemState::Emergency},
                            {"Failed", SubsystemState::Failed}});
  add_enum<AlertType>(m, "AlertType", "Alert type (#1100).",
                      {{"Clear", AlertType::Clear},
                       {"NotClearableByOperator", AlertType::NotClearableByOperator},
                       {"ClearableByOperator", AlertType::ClearableByOperator},
                       {"DisplayForFixedTime", AlertType::DisplayForFixedTime}});
  add_enum<FieldConfigurationRequestType>(
      m, "FieldConfigurationRequestType", "Field configuration request type (#1200).",
      {{"SingleField", FieldConfigurationRequestType::SingleField},
       {"Loi2", FieldConfigurationRequestType::Loi2}, {"Loi3", FieldConfigurationRequestType::Loi3},
       {"Loi4", FieldConfigurationRequestType::Loi4}, {"Loi5", FieldConfigurationRequestType::Loi5},
       {"DataLink", FieldConfigurationRequestType::DataLink},
       {"AbortConfiguration", FieldConfigurationRequestType::AbortConfiguration}});

  // ---------------------------------------------------------------- commands (C->V)
  using SC = VehicleSteeringCommand;
  py::class_<SC> sc(m, "VehicleSteeringCommand", R"pbdoc(Vehicle Steering Command (#43), SI:
altitude [m] in altitude_type, vertical speed up [m/s], true heading/course [rad], turn rate
[rad/s], roll [rad], speed [m/s] of speed_type, commanded waypoint, loiter position [rad].)pbdoc");
  with_kwargs(sc, {"altitude_command_type", "commanded_altitude_m", "heading_command_type",
                   "commanded_heading_rad", "commanded_speed_m_s", "speed_type",
                   "commanded_waypoint_number"});
  sc.def_readwrite("altitude_command_type", &SC::altitude_command_type, "AltitudeCommandType.")
      .def_readwrite("commanded_altitude_m", &SC::commanded_altitude_m, "[m].")
      .def_readwrite("commanded_vertical_speed_m_s", &SC::commanded_vertical_speed_m_s, "[m/s].")
      .def_readwrite("heading_command_type", &SC::heading_command_type, "HeadingCommandType.")
      .def_readwrite("commanded_heading_rad", &SC::commanded_heading_rad, "True heading [rad].")
      .def_readwrite("commanded_course_rad", &SC::commanded_course_rad, "True course [rad].")
      .def_readwrite("commanded_turn_rate_rad_s", &SC::commanded_turn_rate_rad_s, "[rad/s].")
      .def_readwrite("commanded_roll_rate_rad_s", &SC::commanded_roll_rate_rad_s, "[rad/s].")
      .def_readwrite("commanded_roll_rad", &SC::commanded_roll_rad, "[rad].")
      .def_readwrite("commanded_speed_m_s", &SC::commanded_speed_m_s, "[m/s] (0: keep).")
      .def_readwrite("speed_type", &SC::speed_type, "SpeedType (Indicated).")
      .def_readwrite("commanded_waypoint_number", &SC::commanded_waypoint_number,
                     "Waypoint to fly to (0: none).")
      .def_readwrite("altimeter_setting_pa", &SC::altimeter_setting_pa, "[Pa].")
      .def_readwrite("altitude_type", &SC::altitude_type, "AltitudeType (Baro).")
      .def_readwrite("loiter_latitude_rad", &SC::loiter_latitude_rad, "Loiter centre [rad].")
      .def_readwrite("loiter_longitude_rad", &SC::loiter_longitude_rad, "Loiter centre [rad].");

  using LC = LoiterConfiguration;
  py::class_<LC> lc(m, "LoiterConfiguration", R"pbdoc(Loiter Configuration (#41): pattern,
radius and length [m], bearing from true north [rad], direction, altitude [m] of altitude_type,
speed [m/s] of speed_type.)pbdoc");
  with_kwargs(lc, {"loiter_type", "radius_m", "length_m", "bearing_rad", "direction", "altitude_m",
                   "altitude_type", "speed_m_s", "speed_type"});
  lc.def_readwrite("loiter_type", &LC::loiter_type, "LoiterType.")
      .def_readwrite("radius_m", &LC::radius_m, "[m].")
      .def_readwrite("length_m", &LC::length_m, "[m].")
      .def_readwrite("bearing_rad", &LC::bearing_rad, "[rad].")
      .def_readwrite("direction", &LC::direction, "LoiterDirection.")
      .def_readwrite("altitude_m", &LC::altitude_m, "[m].")
      .def_readwrite("altitude_type", &LC::altitude_type, "AltitudeType (Baro).")
      .def_readwrite("speed_m_s", &LC::speed_m_s, "[m/s].")
      .def_readwrite("speed_type", &LC::speed_type, "SpeedType (Indicated).");

  // ---------------------------------------------------------------- mission items
  py::class_<AvRoute> route(m, "AvRoute", "AV Route (#801): initial waypoint, route ID, type.");
  with_kwargs(route, {"initial_waypoint_number", "route_id", "route_type"});
  route.def_readwrite("initial_waypoint_number", &AvRoute::initial_waypoint_number, "First waypoint.")
      .def_property(
          "route_id", [](const AvRoute& r) { return str_of(r.route_id); },
          [](AvRoute& r, const std::string& v) { set_fixed(r.route_id, v, "AvRoute.route_id"); },
          "Route ID (text).")
      .def_readwrite("route_type", &AvRoute::route_type, "RouteType.");

  using PW = PositionWaypoint;
  py::class_<PW> pw(m, "PositionWaypoint", R"pbdoc(AV Position Waypoint (#802): absolute
latitude/longitude [rad] or relative_y_m (north) / relative_x_m (east) [m], altitude [m] of
altitude_type, speed [m/s] of speed_type, next waypoint, turn type.)pbdoc");
  with_kwargs(pw, {"waypoint_number", "location_type", "latitude_rad", "longitude_rad",
                   "relative_y_m", "relative_x_m", "altitude_m", "altitude_type", "speed_m_s",
                   "speed_type", "next_waypoint", "turn_type"});
  pw.def_readwrite("waypoint_number", &PW::waypoint_number, "Waypoint number.")
      .def_readwrite("latitude_rad", &PW::latitude_rad, "[rad] (Absolute).")
      .def_readwrite("longitude_rad", &PW::longitude_rad, "[rad] (Absolute).")
      .def_readwrite("relative_y_m", &PW::relative_y_m, "North [m] (Relative).")
      .def_readwrite("relative_x_m", &PW::relative_x_m, "East [m] (Relative).")
      .def_readwrite("location_type", &PW::location_type, "LocationType.")
      .def_readwrite("altitude_m", &PW::altitude_m, "[m].")
      .def_readwrite("altitude_type", &PW::altitude_type, "AltitudeType (Baro).")
      .def_readwrite("speed_m_s", &PW::speed_m_s, "[m/s].")
      .def_readwrite("speed_type", &PW::speed_type, "WaypointSpeedType (Indicated).")
      .def_readwrite("next_waypoint", &PW::next_waypoint, "Next waypoint (0: none).")
      .def_readwrite("contingency_waypoint_a", &PW::contingency_waypoint_a, "Contingency A.")
      .def_readwrite("contingency_waypoint_b", &PW::contingency_waypoint_b, "Contingency B.")
      .def_readwrite("arrival_time_s", &PW::arrival_time_s, "Arrival time, Unix [s].")
      .def_readwrite("turn_type", &PW::turn_type, "TurnType.");

  using LW = LoiterWaypoint;
  py::class_<LW> lw(m, "LoiterWaypoint", "AV Loiter Waypoint (#803): loiter at a waypoint.");
  with_kwargs(lw, {"waypoint_number", "loiter_time_s", "loiter_type", "radius_m", "length_m",
                   "bearing_rad", "direction"});
  lw.def_readwrite("waypoint_number", &LW::waypoint_number, "Waypoint number.")
      .def_readwrite("loiter_time_s", &LW::loiter_time_s, "[s].")
      .def_readwrite("loiter_type", &LW::loiter_type, "LoiterType.")
      .def_readwrite("radius_m", &LW::radius_m, "[m].")
      .def_readwrite("length_m", &LW::length_m, "[m].")
      .def_readwrite("bearing_rad", &LW::bearing_rad, "[rad].")
      .def_readwrite("direction", &LW::direction, "LoiterDirection.");

  using PA = PayloadActionWaypoint;
  py::class_<PA> pa(m, "PayloadActionWaypoint", "Payload Action Waypoint (#804).");
  with_kwargs(pa, {"waypoint_number", "stations", "sensor_1_mode", "sensor_pointing_mode"});
  pa.def_readwrite("waypoint_number", &PA::waypoint_number, "Waypoint number.")
      .def_property(
          "stations",
          [](const PA& p) {
            std::vector<int> s;
            for (int i = 1; i <= 32; ++i) {
              if (p.station.has(i)) s.push_back(i);
            }
            return s;
          },
          [](PA& p, const std::vector<int>& s) {
            p.station = StationSet{};
            for (int i : s) p.station.add(i);
          },
          "Payload stations (list of 1..32).")
      .def_readwrite("sensor_1_mode", &PA::sensor_1_mode, "Raw code.")
      .def_readwrite("sensor_2_mode", &PA::sensor_2_mode, "Raw code.")
      .def_readwrite("sensor_output", &PA::sensor_output, "Raw code.")
      .def_readwrite("sensor_pointing_mode", &PA::sensor_pointing_mode, "Raw code.")
      .def_readwrite("starepoint_latitude_rad", &PA::starepoint_latitude_rad, "[rad].")
      .def_readwrite("starepoint_longitude_rad", &PA::starepoint_longitude_rad, "[rad].")
      .def_readwrite("starepoint_altitude_m", &PA::starepoint_altitude_m, "[m].")
      .def_readwrite("payload_azimuth_rad", &PA::payload_azimuth_rad, "[rad].")
      .def_readwrite("payload_elevation_rad", &PA::payload_elevation_rad, "[rad].");

  using AA = AirframeActionWaypoint;
  py::class_<AA> aa(m, "AirframeActionWaypoint", "Airframe Action Waypoint (#805).");
  with_kwargs(aa, {"waypoint_number", "function", "enumerated_state"});
  aa.def_readwrite("waypoint_number", &AA::waypoint_number, "Waypoint number.")
      .def_readwrite("function", &AA::function, "Airframe function (raw code).")
      .def_readwrite("enumerated_state", &AA::enumerated_state, "Requested state (raw code).");

  using VW = VehicleSpecificWaypoint;
  py::class_<VW> vw(m, "VehicleSpecificWaypoint", "Vehicle Specific Waypoint (#806).");
  with_kwargs(vw, {"waypoint_number", "tag_type", "data"});
  vw.def_readwrite("waypoint_number", &VW::waypoint_number, "Waypoint number.")
      .def_readwrite("tag_type", &VW::tag_type, "Tag type (raw code).")
      .def_property(
          "data", [](const VW& w) { return str_of(w.data); },
          [](VW& w, const std::string& v) { set_fixed(w.data, v, "VehicleSpecificWaypoint.data"); },
          "Vehicle specific data (text, at most 15 characters).");

  using MS = vsm::Mission;
  py::class_<MS> ms(m, "Mission", R"pbdoc(A STANAG mission plan: mission_id and items, a list of
AvRoute / PositionWaypoint / LoiterWaypoint / PayloadActionWaypoint / AirframeActionWaypoint /
VehicleSpecificWaypoint in upload order (a copy: assign a list).)pbdoc");
  ms.def(py::init([](const std::string& mission_id, const std::vector<MissionItem>& items) {
           MS x;
           set_fixed(x.mission_id, mission_id, "Mission.mission_id");
           x.items = items;
           return x;
         }),
         py::arg("mission_id") = std::string{}, py::arg("items") = std::vector<MissionItem>{},
         "A mission with its ID and items.")
      .def_property(
          "mission_id", [](const MS& x) { return str_of(x.mission_id); },
          [](MS& x, const std::string& v) { set_fixed(x.mission_id, v, "Mission.mission_id"); },
          "Mission ID (at most 19 characters).")
      .def_readwrite("items", &MS::items, "The items (a copy: assign a list).")
      .def(
          "validate",
          [](const MS& x) {
            std::string e;
            return x.validate(&e) ? std::string{} : e;
          },
          "Empty string when flyable, else the first problem.")
      .def("position_waypoint_count", &MS::position_waypoint_count, "Position waypoints.")
      .def("__len__", [](const MS& x) { return x.items.size(); }, "Number of items.")
      .def("__eq__", [](const MS& a, const MS& b) { return a == b; }, py::arg("other"),
           "Same ID and items, in order.");

  // ---------------------------------------------------------------- status (V->C)
  py::class_<VehicleId>(m, "VehicleId", "Vehicle ID (#20): a vehicle's identity.")
      .def_readonly("vsm_id", &VehicleId::vsm_id, "VSM ID.")
      .def_readonly("vehicle_id", &VehicleId::vehicle_id_update, "Vehicle ID.")
      .def_readonly("vehicle_type", &VehicleId::vehicle_type, "Vehicle type.")
      .def_readonly("vehicle_subtype", &VehicleId::vehicle_subtype, "Vehicle subtype.")
      .def_property_readonly(
          "tail_number", [](const VehicleId& v) { return str_of(v.tail_number); }, "Tail number.")
      .def_property_readonly(
          "mission_id", [](const VehicleId& v) { return str_of(v.mission_id); }, "Mission ID.")
      .def_property_readonly(
          "atc_call_sign", [](const VehicleId& v) { return str_of(v.atc_call_sign); }, "Call sign.");

  py::class_<VsmAuthorisationResponse>(m, "VsmAuthorisationResponse",
                                       "VSM Authorisation Response (#21).")
      .def_property_readonly(
          "loi_authorised",
          [](const VsmAuthorisationResponse& r) { return levels_of(r.loi_authorised); },
          "Levels this CUCS may be granted.")
      .def_property_readonly(
          "loi_granted", [](const VsmAuthorisationResponse& r) { return levels_of(r.loi_granted); },
          "Levels granted now.")
      .def_property_readonly(
          "in_control",
          [](const VsmAuthorisationResponse& r) {
            return r.controlled_station_mode == ControlStatus::InControl;
          },
          "True when this CUCS controls the vehicle.");

  using IS = InertialStates;
  py::class_<IS>(m, "InertialStates", "Inertial States (#101), SI: position, NED velocity and "
                                      "acceleration, Euler angles and rates.")
      .def_readonly("latitude_rad", &IS::latitude_rad, "WGS-84 latitude [rad].")
      .def_readonly("longitude_rad", &IS::longitude_rad, "Longitude [rad].")
      .def_readonly("altitude_m", &IS::altitude_m, "Altitude [m] of altitude_type.")
      .def_readonly("altitude_type", &IS::altitude_type, "AltitudeType.")
      .def_readonly("u_speed_m_s", &IS::u_speed_m_s, "North velocity [m/s].")
      .def_readonly("v_speed_m_s", &IS::v_speed_m_s, "East velocity [m/s].")
      .def_readonly("w_speed_m_s", &IS::w_speed_m_s, "Down velocity [m/s].")
      .def_readonly("u_accel_m_s2", &IS::u_accel_m_s2, "North acceleration [m/s^2].")
      .def_readonly("v_accel_m_s2", &IS::v_accel_m_s2, "East acceleration [m/s^2].")
      .def_readonly("w_accel_m_s2", &IS::w_accel_m_s2, "Down acceleration [m/s^2].")
      .def_readonly("roll_rad", &IS::roll_rad, "Roll [rad].")
      .def_readonly("pitch_rad", &IS::pitch_rad, "Pitch [rad].")
      .def_readonly("heading_rad", &IS::heading_rad, "True heading [rad].")
      .def_readonly("roll_rate_rad_s", &IS::roll_rate_rad_s, "[rad/s].")
      .def_readonly("pitch_rate_rad_s", &IS::pitch_rate_rad_s, "[rad/s].")
      .def_readonly("turn_rate_rad_s", &IS::turn_rate_rad_s, "[rad/s].");

  using AG = AirAndGroundRelativeStates;
  py::class_<AG>(m, "AirAndGroundRelativeStates", "Air and Ground Relative States (#102), SI.")
      .def_readonly("angle_of_attack_rad", &AG::angle_of_attack_rad, "[rad].")
      .def_readonly("sideslip_rad", &AG::sideslip_rad, "[rad].")
      .def_readonly("true_airspeed_m_s", &AG::true_airspeed_m_s, "[m/s].")
      .def_readonly("indicated_airspeed_m_s", &AG::indicated_airspeed_m_s, "[m/s].")
      .def_readonly("outside_air_temperature_k", &AG::outside_air_temperature_k, "[K].")
      .def_readonly("u_wind_m_s", &AG::u_wind_m_s, "Wind towards north [m/s].")
      .def_readonly("v_wind_m_s", &AG::v_wind_m_s, "Wind towards east [m/s].")
      .def_readonly("pressure_altitude_m", &AG::pressure_altitude_m, "[m].")
      .def_readonly("agl_altitude_m", &AG::agl_altitude_m, "[m].")
      .def_readonly("wgs84_altitude_m", &AG::wgs84_altitude_m, "[m].")
      .def_readonly("u_ground_m_s", &AG::u_ground_m_s, "[m/s].")
      .def_readonly("v_ground_m_s", &AG::v_ground_m_s, "[m/s].");

  using OS = VehicleOperatingStates;
  py::class_<OS>(m, "VehicleOperatingStates", "Vehicle Operating States (#104): autopilot targets "
                                              "and energy.")
      .def_readonly("commanded_altitude_m", &OS::commanded_altitude_m, "[m].")
      .def_readonly("altitude_type", &OS::altitude_type, "AltitudeType.")
      .def_readonly("commanded_heading_rad", &OS::commanded_heading_rad, "[rad].")
      .def_readonly("commanded_speed_m_s", &OS::commanded_speed_m_s, "[m/s].")
      .def_readonly("speed_type", &OS::speed_type, "SpeedType.")
      .def_readonly("power_level_percent", &OS::power_level_percent, "[%].")
      .def_readonly("current_propulsion_energy_percent", &OS::current_propulsion_energy_percent,
                    "[%].")
      .def_readonly("altitude_command_type", &OS::altitude_command_type, "AltitudeCommandType.")
      .def_readonly("heading_command_type", &OS::heading_command_type, "HeadingCommandType.");

  py::class_<EngineOperatingStates>(m, "EngineOperatingStates", "Engine Operating States (#105).")
      .def_readonly("engine_number", &EngineOperatingStates::engine_number, "Engine.")
      .def_readonly("engine_status", &EngineOperatingStates::engine_status, "EngineStatus.")
      .def_readonly("engine_power_setting_percent",
                    &EngineOperatingStates::engine_power_setting_percent, "[%].");

  py::class_<FlightTerminationModeReport>(m, "FlightTerminationModeReport",
                                          "Flight Termination Mode Report (#108).")
      .def_readonly("state", &FlightTerminationModeReport::state, "FlightTerminationState.")
      .def_readonly("mode", &FlightTerminationModeReport::mode, "Mode (VSM specific).");

  py::class_<WaypointState>(m, "WaypointState", "One waypoint of #110.")
      .def_readonly("waypoint_number", &WaypointState::waypoint_number, "Number.")
      .def_readonly("latitude_rad", &WaypointState::latitude_rad, "[rad].")
      .def_readonly("longitude_rad", &WaypointState::longitude_rad, "[rad].")
      .def_readonly("altitude_m", &WaypointState::altitude_m, "[m].")
      .def_readonly("speed_m_s", &WaypointState::speed_m_s, "[m/s].")
      .def_readonly("time_s", &WaypointState::time_s, "Unix [s].");
  py::class_<FromToNextWaypointStates>(m, "FromToNextWaypointStates",
                                       "From-To-Next Waypoint States (#110).")
      .def_readonly("altitude_type", &FromToNextWaypointStates::altitude_type, "AltitudeType.")
      .def_readonly("speed_type", &FromToNextWaypointStates::speed_type, "SpeedType.")
      .def_readonly("from_", &FromToNextWaypointStates::from, "From WaypointState.")
      .def_readonly("to", &FromToNextWaypointStates::to, "To WaypointState.")
      .def_readonly("next", &FromToNextWaypointStates::next, "Next WaypointState.");

  py::class_<SubsystemStatusAlert>(m, "SubsystemStatusAlert", "Subsystem Status Alert (#1100).")
      .def_readonly("priority", &SubsystemStatusAlert::priority, "SubsystemState.")
      .def_readonly("subsystem_id", &SubsystemStatusAlert::subsystem_id, "SubsystemId.")
      .def_readonly("type", &SubsystemStatusAlert::type, "AlertType.")
      .def_readonly("warning_id", &SubsystemStatusAlert::warning_id, "Warning ID.")
      .def_property_readonly(
          "text", [](const SubsystemStatusAlert& a) { return str_of(a.text); }, "Alert text.")
      .def("__repr__", [](const SubsystemStatusAlert& a) {
        return std::string("SubsystemStatusAlert(") + to_string(a.subsystem_id) + ", " +
               to_string(a.priority) + ", '" + str_of(a.text) + "')";
      });
  py::class_<SubsystemStatusReport>(m, "SubsystemStatusReport", "Subsystem Status Report (#1101).")
      .def_readonly("subsystem_id", &SubsystemStatusReport::subsystem_id, "SubsystemId.")
      .def_readonly("state", &SubsystemStatusReport::state, "SubsystemState.");

  py::class_<MissionUploadDownloadStatus>(m, "MissionUploadDownloadStatus",
                                          "Mission Upload/Download Status (#900).")
      .def_readonly("status", &MissionUploadDownloadStatus::status, "MissionTransferStatus.")
      .def_readonly("percent_complete", &MissionUploadDownloadStatus::percent_complete, "[%].");

  // Field configuration answers (#1300-#1303).
  auto bind_response = [&m]<class T>(const char* name, const char* doc, T*) {
    using R = FieldConfigurationResponse<T>;
    py::class_<R>(m, name, doc)
        .def_readonly("requested_message", &R::requested_message, "Ed 2 message number.")
        .def_readonly("requested_field", &R::requested_field, "Field number.")
        .def_readonly("field_supported", &R::field_supported, "Supported.")
        .def_property_readonly("min", [](const R& r) { return r.limits.min; }, "Minimum.")
        .def_property_readonly("max", [](const R& r) { return r.limits.max; }, "Maximum.")
        .def_property_readonly("low_caution", [](const R& r) { return r.limits.low_caution; },
                               "Low caution limit.")
        .def_property_readonly("high_caution", [](const R& r) { return r.limits.high_caution; },
                               "High caution limit.")
        .def_property_readonly("low_warning", [](const R& r) { return r.limits.low_warning; },
                               "Low warning limit.")
        .def_property_readonly("high_warning", [](const R& r) { return r.limits.high_warning; },
                               "High warning limit.")
        .def_property_readonly(
            "help_text", [](const R& r) { return str_of(r.help_text); }, "Help text.");
  };
  bind_response("FieldConfigurationIntegerResponse", "Field Configuration Integer Response (#1300).",
                static_cast<std::int32_t*>(nullptr));
  bind_response("FieldConfigurationDoubleResponse", "Field Configuration Double Response (#1301).",
                static_cast<double*>(nullptr));
  using FE = FieldConfigurationEnumeratedResponse;
  py::class_<FE>(m, "FieldConfigurationEnumeratedResponse",
                 "Field Configuration Enumerated Response (#1302): one enumeration of a field.")
      .def_readonly("requested_message", &FE::requested_message, "Ed 2 message number.")
      .def_readonly("requested_field", &FE::requested_field, "Field number.")
      .def_readonly("field_supported", &FE::field_supported, "Supported.")
      .def_readonly("enumeration_count", &FE::enumeration_count, "Enumerations.")
      .def_readonly("enumeration_index", &FE::enumeration_index, "This one's index.")
      .def_property_readonly(
          "enumeration_text", [](const FE& r) { return str_of(r.enumeration_text); }, "Text.");
  using FC = FieldConfigurationCommand;
  py::class_<FC>(m, "FieldConfigurationCommand", "Field Configuration Command (#1303).")
      .def_readonly("reported_message", &FC::reported_message, "Ed 2 message number.")
      .def_readonly("reported_field", &FC::reported_field, "Field number.")
      .def_readonly("field_available", &FC::field_available, "Available.");

  // ---------------------------------------------------------------- the client
  py::class_<PyCucs>(m, "CucsClient", R"pbdoc(A CUCS on its own UDP socket talking to a VSM.

Nothing happens in the background: call poll() often (or run_for/wait_for). Every method's now_s
is the message time stamp, Unix seconds; None (default) = the wall clock.

Example:
    cucs = vsm.CucsClient("127.0.0.1:4586")
    cucs.discover()
    cucs.wait_for(lambda: cucs.vehicle_ids(), 5.0)
    vid = cucs.vehicle_ids()[0]
    cucs.request_loi(vid, [2, 4])
    cucs.wait_for(lambda: cucs.in_control(vid), 5.0)
    cucs.set_mode(vid, vsm.FlightPathControlMode.Loiter))pbdoc")
      .def(py::init<const std::string&, std::uint32_t, const std::string&, std::uint16_t, double>(),
           py::arg("vsm") = "127.0.0.1:4586", py::arg("cucs_id") = 0x0700FF01u,
           py::arg("bind_address") = "0.0.0.0", py::arg("port") = 0,
           py::arg("keepalive_interval_s") = 1.0,
           "Open a UDP socket on bind_address:port (0: any free port) and talk to the VSM at "
           "`vsm` ('a.b.c.d:port'; requests go there until a vehicle answers). Raises vsm.Error "
           "for a bad address or a socket error.")
      .def_property_readonly(
          "local_port", [](const PyCucs& c) { return c.udp->local_endpoint().port; },
          "The UDP port this CUCS is bound to.")
      .def_property_readonly(
          "cucs_id", [](const PyCucs& c) { return c.client->config().cucs_id; }, "This CUCS's ID.")
      .def(
          "poll", [](PyCucs& c, std::optional<double> now_s) { return c.client->poll(now_or(now_s)); },
          py::arg("now_s") = py::none(),
          "Receive and track everything waiting, send keep-alives when due; returns the datagrams "
          "received.")
      .def("run_for", &PyCucs::run_for, py::arg("duration_s"),
           "Poll for duration_s [s] of wall time (GIL released while waiting); returns datagrams.")
      .def("wait_for", &PyCucs::wait_for, py::arg("condition"), py::arg("timeout_s"),
           "Poll until condition() is truthy or timeout_s [s] passed; returns whether it became so.")
      .def(
          "discover", [](PyCucs& c, std::optional<double> t) { c.client->discover(now_or(t)); },
          py::arg("now_s") = py::none(), "Broadcast discovery (#1); answers arrive as #20.")
      .def(
          "request_loi",
          [](PyCucs& c, std::uint32_t vehicle_id, const std::vector<int>& levels,
             ControlledStationMode mode, const std::vector<int>& stations,
             std::optional<double> t) {
            LoiSet l;
            for (int x : levels) {
              if (x < 1 || x > 5) {
                throw py::value_error("request_loi: level " + std::to_string(x) +
                                      " is not 1..5");
              }
              l.add(x);
            }
            StationSet s;
            for (int x : stations) s.add(x);
            c.client->request_loi(vehicle_id, l, mode, s, now_or(t));
          },
          py::arg("vehicle_id"), py::arg("levels") = std::vector<int>{2, 4},
          py::arg("mode") = ControlledStationMode::RequestControl,
          py::arg("stations") = std::vector<int>{}, py::arg("now_s") = py::none(),
          "Request levels of interoperability (#1), e.g. [2, 4] to monitor and control.")
      .def(
          "in_control", [](const PyCucs& c, std::uint32_t id) { return c.client->in_control(id); },
          py::arg("vehicle_id"), "True when the last #21 says we control the vehicle.")
      .def(
          "vehicle_ids",
          [](const PyCucs& c) {
            std::vector<std::uint32_t> ids;
            for (const auto& [id, v] : c.client->vehicles()) ids.push_back(id);
            return ids;
          },
          "IDs of the vehicles heard from.")
      .def(
          "identity",
          [](const PyCucs& c, std::uint32_t id) -> py::object {
            const VehicleView* v = c.client->vehicle(id);
            return v && v->identity ? py::cast(*v->identity) : py::none();
          },
          py::arg("vehicle_id"), "Last VehicleId (#20), or None.")
      .def("authorisation", &PyCucs::last<VsmAuthorisationResponse>, py::arg("vehicle_id"),
           "Last VsmAuthorisationResponse (#21), or None.")
      .def("inertial_states", &PyCucs::last<InertialStates>, py::arg("vehicle_id"),
           "Last InertialStates (#101), or None.")
      .def("air_and_ground_states", &PyCucs::last<AirAndGroundRelativeStates>,
           py::arg("vehicle_id"), "Last AirAndGroundRelativeStates (#102), or None.")
      .def("operating_states", &PyCucs::last<VehicleOperatingStates>, py::arg("vehicle_id"),
           "Last VehicleOperatingStates (#104), or None.")
      .def("engine_states", &PyCucs::last<EngineOperatingStates>, py::arg("vehicle_id"),
           "Last EngineOperatingStates (#105), or None.")
      .def(
          "operating_mode",
          [](const PyCucs& c, std::uint32_t id) -> py::object {
            const VehicleView* v = c.client->vehicle(id);
            const auto* r = v ? v->get<VehicleOperatingModeReport>() : nullptr;
            return r ? py::cast(r->mode) : py::none();
          },
          py::arg("vehicle_id"), "Last reported FlightPathControlMode (#106), or None.")
      .def(
          "lights",
          [](const PyCucs& c, std::uint32_t id) -> py::object {
            const VehicleView* v = c.client->vehicle(id);
            const auto* r = v ? v->get<VehicleLightsState>() : nullptr;
            return r ? py::cast(r->lights) : py::none();
          },
          py::arg("vehicle_id"), "Last lights bitmap (#107), or None.")
      .def("termination_report", &PyCucs::last<FlightTerminationModeReport>, py::arg("vehicle_id"),
           "Last FlightTerminationModeReport (#108), or None.")
      .def("waypoint_states", &PyCucs::last<FromToNextWaypointStates>, py::arg("vehicle_id"),
           "Last FromToNextWaypointStates (#110), or None.")
      .def("subsystem_report", &PyCucs::last<SubsystemStatusReport>, py::arg("vehicle_id"),
           "Last SubsystemStatusReport (#1101), or None.")
      .def(
          "alerts", [](const PyCucs& c, std::uint32_t id) { return c.view(id, "alerts").alerts; },
          py::arg("vehicle_id"), "Every SubsystemStatusAlert (#1100) received, oldest first.")
      .def(
          "message_count",
          [](const PyCucs& c, std::uint32_t id, std::uint32_t number) -> std::uint64_t {
            const auto k = kind_from_edition25_type(number);
            if (!k) {
              throw py::value_error("message_count: " + std::to_string(number) +
                                    " is not an Edition 2.5 message number of this library");
            }
            const VehicleView* v = c.client->vehicle(id);
            return v ? v->count(*k) : 0;
          },
          py::arg("vehicle_id"), py::arg("message"),
          "Messages of Ed 2.5 number `message` (e.g. 101) received from the vehicle.")
      .def(
          "clear_received", [](PyCucs& c, std::uint32_t id) { c.client->clear_received(id); },
          py::arg("vehicle_id"), "Forget alerts, counts, field configuration and acks received.")
      .def(
          "request_field_configuration",
          [](PyCucs& c, std::uint32_t id, FieldConfigurationRequestType type, std::uint32_t message,
             std::uint8_t field, std::optional<double> t) {
            PyCucs::check(c.client->request_field_configuration(id, type, now_or(t), message, field),
                          "request_field_configuration");
          },
          py::arg("vehicle_id"), py::arg("type") = FieldConfigurationRequestType::Loi4,
          py::arg("message") = 0, py::arg("field") = 0, py::arg("now_s") = py::none(),
          "Field Configuration Request (#1200); answers collect in field_configuration().")
      .def(
          "field_configuration",
          [](const PyCucs& c, std::uint32_t id) {
            py::list out;
            for (const Message& msg : c.view(id, "field_configuration").field_configuration) {
              out.append(to_python(msg));
            }
            return out;
          },
          py::arg("vehicle_id"),
          "The #1300-#1303 answers received, in order (FieldConfiguration*Response / Command).")
      .def(
          "upload_mission",
          [](PyCucs& c, std::uint32_t id, const MS& mission, std::optional<double> t) {
            std::string why;
            if (!mission.validate(&why)) throw py::value_error("upload_mission: " + why);
            PyCucs::check(c.client->upload_mission(id, mission, now_or(t)), "upload_mission");
          },
          py::arg("vehicle_id"), py::arg("mission"), py::arg("now_s") = py::none(),
          "Upload a Mission (items then #800 Load); upload_complete() says when #900 Complete "
          "came back. Raises ValueError for a plan that fails validation.")
      .def(
          "upload_complete",
          [](const PyCucs& c, std::uint32_t id) {
            const VehicleView* v = c.client->vehicle(id);
            return v != nullptr && v->upload_complete;
          },
          py::arg("vehicle_id"), "True when the last upload is complete: #900 Complete and, by "
          "default, downloaded back identical (see upload_outcome()).")
      .def(
          "upload_outcome",
          [](const PyCucs& c, std::uint32_t id) { return outcome_dict(c.view(id, "upload_outcome").upload_outcome); },
          py::arg("vehicle_id"),
          "How the last upload stands: {'state': 'None'|'InProgress'|'Complete'|'Failed', "
          "'attempts': int, 'verified': bool, 'reason': str} (reason says why it failed or was "
          "repeated; see vsm::TransferOutcome).")
      .def(
          "download_outcome",
          [](const PyCucs& c, std::uint32_t id) {
            return outcome_dict(c.view(id, "download_outcome").download_outcome);
          },
          py::arg("vehicle_id"),
          "How the last download stands, as upload_outcome(); downloaded() holds the mission "
          "only when this is Complete.")
      .def(
          "link_state",
          [](const PyCucs& c, std::uint32_t id, std::optional<double> t) {
            const VehicleView& v = c.view(id, "link_state");
            py::dict d;
            d["state"] = vsm::to_string(v.link);
            d["age_s"] = v.data_age_s(now_or(t));
            d["losses"] = v.link_losses;
            return d;
          },
          py::arg("vehicle_id"), py::arg("now_s") = py::none(),
          "The link to a vehicle as the client sees it: {'state': 'Unknown'|'Up'|'Lost', 'age_s': "
          "age of the last data [s], 'losses': int}. Lost after CucsClient's session timeout "
          "(the VSM's, 5 s): control is then over until the next request_loi().")
      .def(
          "mission_status",
          [](const PyCucs& c, std::uint32_t id) -> py::object {
            const VehicleView* v = c.client->vehicle(id);
            return v && v->mission_status ? py::cast(*v->mission_status) : py::none();
          },
          py::arg("vehicle_id"), "Last MissionUploadDownloadStatus (#900), or None.")
      .def(
          "download_mission",
          [](PyCucs& c, std::uint32_t id, std::optional<double> t) {
            PyCucs::check(c.client->download_mission(id, now_or(t)), "download_mission");
          },
          py::arg("vehicle_id"), py::arg("now_s") = py::none(),
          "Request the current mission (#800 Download); see download_complete()/downloaded().")
      .def(
          "download_complete",
          [](const PyCucs& c, std::uint32_t id) {
            const VehicleView* v = c.client->vehicle(id);
            return v != nullptr && v->download_complete;
          },
          py::arg("vehicle_id"), "True when the last download is whole (see download_outcome()).")
      .def(
          "downloaded",
          [](const PyCucs& c, std::uint32_t id) { return c.view(id, "downloaded").downloaded; },
          py::arg("vehicle_id"), "The Mission items received since the last download request.")
      .def(
          "set_mode",
          [](PyCucs& c, std::uint32_t id, FlightPathControlMode mode, std::optional<double> t) {
            c.send(id, VehicleOperatingModeCommand{mode}, t, "set_mode");
          },
          py::arg("vehicle_id"), py::arg("mode"), py::arg("now_s") = py::none(),
          "Vehicle Operating Mode Command (#42).")
      .def(
          "steer",
          [](PyCucs& c, std::uint32_t id, const SC& cmd, std::optional<double> t) {
            c.send(id, cmd, t, "steer");
          },
          py::arg("vehicle_id"), py::arg("command"), py::arg("now_s") = py::none(),
          "Vehicle Steering Command (#43).")
      .def(
          "configure_loiter",
          [](PyCucs& c, std::uint32_t id, const LC& cmd, std::optional<double> t) {
            c.send(id, cmd, t, "configure_loiter");
          },
          py::arg("vehicle_id"), py::arg("configuration"), py::arg("now_s") = py::none(),
          "Loiter Configuration (#41).")
      .def(
          "command_engine",
          [](PyCucs& c, std::uint32_t id, std::int32_t engine, EngineCommandType cmd,
             std::optional<double> t) { c.send(id, EngineCommand{engine, cmd}, t, "command_engine"); },
          py::arg("vehicle_id"), py::arg("engine_number"), py::arg("command"),
          py::arg("now_s") = py::none(), "Engine Command (#45).")
      .def(
          "set_lights",
          [](PyCucs& c, std::uint32_t id, std::uint16_t lights, std::optional<double> t) {
            c.send(id, VehicleLightsCommand{lights}, t, "set_lights");
          },
          py::arg("vehicle_id"), py::arg("lights"), py::arg("now_s") = py::none(),
          "Air Vehicle Lights command (#44): a bitmap (avsim-vsm: bit 0 navigation, 1 infrared, "
          "2 strobe, 5 landing).")
      .def(
          "flight_termination",
          [](PyCucs& c, std::uint32_t id, FlightTerminationState state, std::uint8_t mode,
             std::optional<double> t) {
            c.send(id, FlightTerminationCommand{state, mode}, t, "flight_termination");
          },
          py::arg("vehicle_id"), py::arg("state"), py::arg("mode") = 0,
          py::arg("now_s") = py::none(),
          "Flight Termination Command (#46); avsim-vsm: mode 100+k injects failure kind k.")
      .def_property_readonly(
          "frames_for_others", [](const PyCucs& c) { return c.client->frames_for_others(); },
          "Frames received that were addressed to another CUCS.");
}
