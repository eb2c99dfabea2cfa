// SimulatedVehicleAdapter and the mission conversions (see avsim_vsm_glue.hpp).
#include "avsim_vsm/adapter.hpp"
#include "payload_conversion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "fdm/earth.hpp"

namespace avsim_vsm {
namespace {

constexpr double kEarthRadius_m = 6378137.0;
constexpr double kGravity_m_s2 = 9.80665;

avsim::AltitudeReference to_avsim(vsm::AltitudeType t) {
  switch (t) {
    case vsm::AltitudeType::Pressure: return avsim::AltitudeReference::Pressure;
    case vsm::AltitudeType::Baro: return avsim::AltitudeReference::Baro;
    case vsm::AltitudeType::Agl: return avsim::AltitudeReference::Agl;
    case vsm::AltitudeType::Wgs84: break;
  }
  return avsim::AltitudeReference::Wgs84;
}

vsm::AltitudeType to_vsm(avsim::AltitudeReference r) {
  switch (r) {
    case avsim::AltitudeReference::Pressure: return vsm::AltitudeType::Pressure;
    case avsim::AltitudeReference::Baro: return vsm::AltitudeType::Baro;
    case avsim::AltitudeReference::Agl: return vsm::AltitudeType::Agl;
    case avsim::AltitudeReference::Wgs84: break;
  }
  return vsm::AltitudeType::Wgs84;
}

avsim::SpeedType to_avsim(vsm::SpeedType t) {
  switch (t) {
    case vsm::SpeedType::Indicated: return avsim::SpeedType::IndicatedAirspeed;
    case vsm::SpeedType::True: return avsim::SpeedType::TrueAirspeed;
    case vsm::SpeedType::Ground: return avsim::SpeedType::GroundSpeed;
    case vsm::SpeedType::Thrust: break;  // no thrust-referenced speed in avsim
  }
  return avsim::SpeedType::None;
}

avsim::LoiterType to_avsim(vsm::LoiterType t) {
  switch (t) {
    case vsm::LoiterType::Racetrack: return avsim::LoiterType::Racetrack;
    case vsm::LoiterType::FigureEight: return avsim::LoiterType::Figure8;
    case vsm::LoiterType::Hover: return avsim::LoiterType::Hover;
    case vsm::LoiterType::Unspecified:
    case vsm::LoiterType::Circular: break;
  }
  return avsim::LoiterType::Circular;
}

vsm::LoiterType to_vsm(avsim::LoiterType t) {
  switch (t) {
    case avsim::LoiterType::Racetrack: return vsm::LoiterType::Racetrack;
    case avsim::LoiterType::Figure8: return vsm::LoiterType::FigureEight;
    case avsim::LoiterType::Hover: return vsm::LoiterType::Hover;
    case avsim::LoiterType::Circular: break;
  }
  return vsm::LoiterType::Circular;
}

avsim::LoiterDirection to_avsim(vsm::LoiterDirection d) {
  switch (d) {
    case vsm::LoiterDirection::Clockwise: return avsim::LoiterDirection::Clockwise;
    case vsm::LoiterDirection::CounterClockwise: return avsim::LoiterDirection::CounterClockwise;
    case vsm::LoiterDirection::IntoTheWind: return avsim::LoiterDirection::IntoWind;
    case vsm::LoiterDirection::VehicleDependent: break;
  }
  return avsim::LoiterDirection::VehicleChosen;
}

vsm::LoiterDirection to_vsm(avsim::LoiterDirection d) {
  switch (d) {
    case avsim::LoiterDirection::Clockwise: return vsm::LoiterDirection::Clockwise;
    case avsim::LoiterDirection::CounterClockwise: return vsm::LoiterDirection::CounterClockwise;
    case avsim::LoiterDirection::IntoWind: return vsm::LoiterDirection::IntoTheWind;
    case avsim::LoiterDirection::VehicleChosen: break;
  }
  return vsm::LoiterDirection::VehicleDependent;
}

vsm::CommandResult to_vsm(avsim::CommandResult r) {
  switch (r) {
    case avsim::CommandResult::Accepted:
    case avsim::CommandResult::LimitedByEnvelope: return vsm::CommandResult::Accepted;
    case avsim::CommandResult::Unsupported: return vsm::CommandResult::Unsupported;
    case avsim::CommandResult::Invalid:
    case avsim::CommandResult::UnknownWaypoint:
    case avsim::CommandResult::NoMission: break;
  }
  return vsm::CommandResult::Rejected;
}

vsm::AltitudeCommandType to_vsm(avsim::AltitudeCommandType t) {
  switch (t) {
    case avsim::AltitudeCommandType::None: return vsm::AltitudeCommandType::None;
    case avsim::AltitudeCommandType::Altitude: return vsm::AltitudeCommandType::Altitude;
    case avsim::AltitudeCommandType::VerticalSpeed: return vsm::AltitudeCommandType::VerticalSpeed;
    case avsim::AltitudeCommandType::RateLimitedAltitude:
      return vsm::AltitudeCommandType::RateLimitedAltitude;
  }
  return vsm::AltitudeCommandType::None;
}

vsm::HeadingCommandType to_vsm(avsim::HeadingCommandType t) {
  switch (t) {
    case avsim::HeadingCommandType::None: return vsm::HeadingCommandType::None;
    case avsim::HeadingCommandType::Heading: return vsm::HeadingCommandType::Heading;
    case avsim::HeadingCommandType::Course: return vsm::HeadingCommandType::Course;
    case avsim::HeadingCommandType::HeadingAndCourse: return vsm::HeadingCommandType::HeadingAndCourse;
    case avsim::HeadingCommandType::Roll: return vsm::HeadingCommandType::Roll;
    case avsim::HeadingCommandType::TurnRate: return vsm::HeadingCommandType::HeadingRate;
  }
  return vsm::HeadingCommandType::None;
}

vsm::VehicleState to_vsm(avsim::VehiclePhase p) {
  switch (p) {
    case avsim::VehiclePhase::PowerUp: return vsm::VehicleState::PowerUp;
    case avsim::VehiclePhase::PreStart: return vsm::VehicleState::PreStart;
    case avsim::VehiclePhase::PreLaunch: return vsm::VehicleState::PreLaunch;
    case avsim::VehiclePhase::LaunchAbort: return vsm::VehicleState::LaunchAbort;
    case avsim::VehiclePhase::Flight: return kAvStateFlight;
    case avsim::VehiclePhase::Contingency: return kAvStateContingency;
    case avsim::VehiclePhase::Terminated: return kAvStateTerminated;
    case avsim::VehiclePhase::Landed: return kAvStateLanded;
    case avsim::VehiclePhase::Landing: return kAvStateLanding;
    case avsim::VehiclePhase::Rollout: return kAvStateRollout;
  }
  return vsm::VehicleState::Unknown;
}

vsm::SubsystemState to_vsm(avsim::HealthState h) {
  switch (h) {
    case avsim::HealthState::Nominal: return vsm::SubsystemState::Nominal;
    case avsim::HealthState::Caution: return vsm::SubsystemState::Caution;
    case avsim::HealthState::Warning: return vsm::SubsystemState::Warning;
    case avsim::HealthState::Emergency: return vsm::SubsystemState::Emergency;
    case avsim::HealthState::Failed: break;
  }
  return vsm::SubsystemState::Failed;
}

// Flat-earth offset (adequate for mission-sized distances) from an origin.
void offset_position(double lat0_rad, double lon0_rad, double north_m, double east_m,
                     double& lat_rad, double& lon_rad) {
  lat_rad = lat0_rad + north_m / kEarthRadius_m;
  lon_rad = lon0_rad + east_m / (kEarthRadius_m * std::cos(lat0_rad));
}

avsim::Waypoint to_avsim_waypoint(const vsm::PositionWaypoint& p) {
  avsim::Waypoint w;
  w.number = p.waypoint_number;
  if (p.location_type == vsm::LocationType::Relative) {
    w.position_type = avsim::PositionType::Relative;
    w.north_m = p.relative_y_m;
    w.east_m = p.relative_x_m;
  } else {
    w.position_type = avsim::PositionType::Absolute;
    w.latitude_rad = p.latitude_rad;
    w.longitude_rad = p.longitude_rad;
  }
  w.altitude_reference = to_avsim(p.altitude_type);
  w.altitude_m = p.altitude_m;
  switch (p.speed_type) {
    case vsm::WaypointSpeedType::Indicated: w.speed_type = avsim::SpeedType::IndicatedAirspeed; break;
    case vsm::WaypointSpeedType::True: w.speed_type = avsim::SpeedType::TrueAirspeed; break;
    case vsm::WaypointSpeedType::Ground: w.speed_type = avsim::SpeedType::GroundSpeed; break;
    case vsm::WaypointSpeedType::ArrivalTime: w.speed_type = avsim::SpeedType::None; break;
  }
  w.speed_m_s = p.speed_type == vsm::WaypointSpeedType::ArrivalTime ? 0.0 : p.speed_m_s;
  w.turn_type = p.turn_type == vsm::TurnType::Flyover ? avsim::TurnType::FlyOver
                                                      : avsim::TurnType::ShortTurn;
  w.next_waypoint = p.next_waypoint;
  w.contingency_waypoint_a = p.contingency_waypoint_a;
  w.contingency_waypoint_b = p.contingency_waypoint_b;
  return w;
}

// Euler angle rates from body rates (p, q, r).
void euler_rates(double phi, double theta, const Eigen::Vector3d& pqr, double& phi_dot,
                 double& theta_dot, double& psi_dot) {
  const double c_theta = std::max(std::abs(std::cos(theta)), 1e-6);
  const double s_phi = std::sin(phi), c_phi = std::cos(phi);
  phi_dot = pqr.x() + (pqr.y() * s_phi + pqr.z() * c_phi) * std::tan(theta);
  theta_dot = pqr.y() * c_phi - pqr.z() * s_phi;
  psi_dot = (pqr.y() * s_phi + pqr.z() * c_phi) / c_theta;
}

}  // namespace

vsm::FlightPathControlMode to_vsm_mode(avsim::FlightMode mode) {
  switch (mode) {
    case avsim::FlightMode::FlightDirector: return vsm::FlightPathControlMode::FlightDirector;
    case avsim::FlightMode::Waypoint: return vsm::FlightPathControlMode::Waypoint;
    case avsim::FlightMode::Loiter: return vsm::FlightPathControlMode::Loiter;
    case avsim::FlightMode::Launch: return vsm::FlightPathControlMode::Launch;
    case avsim::FlightMode::Landing: return vsm::FlightPathControlMode::AutolandEngage;
    case avsim::FlightMode::Manual: break;
  }
  return vsm::FlightPathControlMode::NoMode;
}

std::optional<avsim::Mission> to_avsim_mission(const vsm::Mission& mission,
                                               double origin_latitude_rad,
                                               double origin_longitude_rad, std::string* error) {
  avsim::Mission out;
  out.origin_latitude_rad = origin_latitude_rad;
  out.origin_longitude_rad = origin_longitude_rad;
  std::map<std::uint16_t, avsim::Waypoint> points;
  std::vector<std::uint16_t> order;
  std::vector<const vsm::AvRoute*> routes;
  for (const auto& item : mission.items) {
    if (const auto* p = std::get_if<vsm::PositionWaypoint>(&item)) {
      if (points.emplace(p->waypoint_number, to_avsim_waypoint(*p)).second) {
        order.push_back(p->waypoint_number);
      }
    } else if (const auto* r = std::get_if<vsm::AvRoute>(&item)) {
      routes.push_back(r);
    }
  }
  // Actions, in upload order.
  for (const auto& item : mission.items) {
    const std::uint16_t n = vsm::waypoint_number_of(item);
    auto it = points.find(n);
    if (it == points.end()) continue;
    avsim::WaypointAction a;
    if (const auto* l = std::get_if<vsm::LoiterWaypoint>(&item)) {
      a.type = avsim::WaypointActionType::Loiter;
      a.loiter.type = to_avsim(l->loiter_type);
      a.loiter.radius_m = l->radius_m;
      a.loiter.length_m = l->length_m;
      a.loiter.bearing_rad = l->bearing_rad;
      a.loiter.direction = to_avsim(l->direction);
      a.loiter_time_s = l->loiter_time_s;
    } else if (const auto* pa = std::get_if<vsm::PayloadActionWaypoint>(&item)) {
      a.type = avsim::WaypointActionType::Payload;
      for (int s = 1; s <= 32; ++s) {
        if (pa->station.has(s)) {
          a.target_id = s;
          break;
        }
      }
      a.command = pa->sensor_1_mode;
      a.payload = internal::payload_command_of(*pa, a.target_id);
    } else if (const auto* af = std::get_if<vsm::AirframeActionWaypoint>(&item)) {
      a.type = avsim::WaypointActionType::Airframe;
      a.target_id = af->function;
      a.command = af->enumerated_state;
    } else if (const auto* vs = std::get_if<vsm::VehicleSpecificWaypoint>(&item)) {
      a.type = avsim::WaypointActionType::VehicleSpecific;
      a.target_id = vs->tag_type;
      a.text = std::string(vs->data.view());
    } else {
      continue;
    }
    it->second.actions.push_back(a);
  }
  std::set<std::uint16_t> placed;
  auto fix_next = [&](avsim::Route& r) {
    std::set<int> in_route;
    for (const auto& w : r.waypoints) in_route.insert(w.number);
    for (auto& w : r.waypoints) {
      if (w.next_waypoint != 0 && !in_route.count(w.next_waypoint)) w.next_waypoint = 0;
    }
  };
  for (const auto* r : routes) {
    avsim::Route route;
    route.name = std::string(r->route_id.view());
    if (route.name.empty()) route.name = "route-" + std::to_string(r->initial_waypoint_number);
    std::uint16_t n = r->initial_waypoint_number;
    while (n != 0 && points.count(n) && !placed.count(n)) {
      placed.insert(n);
      route.waypoints.push_back(points[n]);
      n = points[n].next_waypoint;
    }
    if (route.waypoints.empty()) continue;
    fix_next(route);
    out.routes.push_back(std::move(route));
  }
  avsim::Route rest;
  rest.name = routes.empty() ? "main" : "unrouted";
  for (std::uint16_t n : order) {
    if (!placed.count(n)) rest.waypoints.push_back(points[n]);
  }
  if (!rest.waypoints.empty()) {
    fix_next(rest);
    out.routes.push_back(std::move(rest));
  }
  const std::string why = out.validate();
  if (!why.empty()) {
    if (error) *error = why;
    return std::nullopt;
  }
  return out;
}

vsm::Mission to_vsm_mission(const avsim::Mission& mission, const std::string& mission_id) {
  vsm::Mission out;
  out.mission_id.assign(mission_id);
  for (const auto& route : mission.routes) {
    if (route.waypoints.empty()) continue;
    vsm::AvRoute r;
    r.initial_waypoint_number = static_cast<std::uint16_t>(route.waypoints.front().number);
    r.route_id.assign(route.name);
    r.route_type = vsm::RouteType::Flight;
    out.items.push_back(r);
    for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
      const auto& w = route.waypoints[i];
      vsm::PositionWaypoint p;
      p.waypoint_number = static_cast<std::uint16_t>(w.number);
      if (w.position_type == avsim::PositionType::Relative) {
        p.location_type = vsm::LocationType::Relative;
        p.relative_y_m = w.north_m;
        p.relative_x_m = w.east_m;
      } else {
        p.latitude_rad = w.latitude_rad;
        p.longitude_rad = w.longitude_rad;
      }
      p.altitude_m = std::isfinite(w.altitude_m) ? w.altitude_m : 0.0;
      p.altitude_type = to_vsm(w.altitude_reference);
      p.speed_m_s = w.speed_m_s;
      switch (w.speed_type) {
        case avsim::SpeedType::IndicatedAirspeed: p.speed_type = vsm::WaypointSpeedType::Indicated; break;
        case avsim::SpeedType::GroundSpeed: p.speed_type = vsm::WaypointSpeedType::Ground; break;
        default: p.speed_type = vsm::WaypointSpeedType::True; break;
      }
      int next = w.next_waypoint;
      if (next == 0 && i + 1 < route.waypoints.size()) next = route.waypoints[i + 1].number;
      p.next_waypoint = static_cast<std::uint16_t>(next);
      p.contingency_waypoint_a = static_cast<std::uint16_t>(w.contingency_waypoint_a);
      p.contingency_waypoint_b = static_cast<std::uint16_t>(w.contingency_waypoint_b);
      p.turn_type = w.turn_type == avsim::TurnType::FlyOver ? vsm::TurnType::Flyover
                                                            : vsm::TurnType::ShortTurn;
      out.items.push_back(p);
      for (const auto& a : w.actions) {
        switch (a.type) {
          case avsim::WaypointActionType::Loiter: {
            vsm::LoiterWaypoint l;
            l.waypoint_number = p.waypoint_number;
            l.loiter_time_s = a.loiter_time_s;
            l.loiter_type = to_vsm(a.loiter.type);
            l.radius_m = a.loiter.radius_m;
            l.length_m = a.loiter.length_m;
            l.bearing_rad = a.loiter.bearing_rad;
            l.direction = to_vsm(a.loiter.direction);
            out.items.push_back(l);
            break;
          }
          case avsim::WaypointActionType::Payload: {
            vsm::PayloadActionWaypoint pa;
            pa.waypoint_number = p.waypoint_number;
            pa.station.add(a.target_id);
            pa.sensor_1_mode = static_cast<std::uint8_t>(a.command);
            if (a.payload) internal::fill_payload_action(pa, *a.payload);
            out.items.push_back(pa);
            break;
          }
          case avsim::WaypointActionType::Airframe: {
            vsm::AirframeActionWaypoint af;
            af.waypoint_number = p.waypoint_number;
            af.function = static_cast<std::uint8_t>(a.target_id);
            af.enumerated_state = static_cast<std::uint8_t>(a.command);
            out.items.push_back(af);
            break;
          }
          case avsim::WaypointActionType::VehicleSpecific: {
            vsm::VehicleSpecificWaypoint vs;
            vs.waypoint_number = p.waypoint_number;
            vs.tag_type = static_cast<std::uint8_t>(a.target_id);
            vs.data.assign(a.text);
            out.items.push_back(vs);
            break;
          }
        }
      }
    }
  }
  return out;
}

// ---- adapter ----------------------------------------------------------------------------------

SimulatedVehicleAdapter::SimulatedVehicleAdapter(avsim::SimulatedVehicle& vehicle,
                                                 std::uint32_t vehicle_id, double epoch_unix_s)
    : vehicle_(vehicle), vehicle_id_(vehicle_id), epoch_unix_s_(epoch_unix_s) {
  mission_ = to_vsm_mission(vehicle_.vehicle().mission(), vehicle_.id());
  for (const auto& e : vehicle_.health().entries()) last_health_.push_back(e.state);
  loiter_.radius_m = 0.0;
}

void SimulatedVehicleAdapter::update() {
  const auto& entries = vehicle_.health().entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].state == last_health_[i]) continue;
    last_health_[i] = entries[i].state;
    vsm::SubsystemStatusAlert a;
    a.priority = to_vsm(entries[i].state);
    a.subsystem_id = static_cast<vsm::SubsystemId>(i);
    a.report_reference = static_cast<std::int32_t>(i);
    a.warning_id = static_cast<std::int32_t>(i + 1);
    a.type = entries[i].state == avsim::HealthState::Nominal ? vsm::AlertType::Clear
                                                              : vsm::AlertType::ClearableByOperator;
    std::string text = entries[i].text.empty()
                           ? std::string(avsim::to_string(static_cast<avsim::Subsystem>(i))) +
                                 " " + avsim::to_string(entries[i].state)
                           : entries[i].text;
    a.text.assign(text);
    a.persistence_s = -1;
    alerts_.push_back(a);
  }
  if (world_ != nullptr) report_world();
}

void SimulatedVehicleAdapter::report_world() {
  if (const avsim::FormationStatus* f = world_->formation_status(vehicle_.id());
      f != nullptr && f->state != last_formation_) {
    const bool bad = f->state == avsim::FormationState::LeaderTooFast ||
                     f->state == avsim::FormationState::LeaderTooSlow ||
                     f->state == avsim::FormationState::LeaderLost;
    const bool was_bad = last_formation_ == avsim::FormationState::LeaderTooFast ||
                         last_formation_ == avsim::FormationState::LeaderTooSlow ||
                         last_formation_ == avsim::FormationState::LeaderLost;
    last_formation_ = f->state;
    if (bad || was_bad) {
      vsm::SubsystemStatusAlert a;
      a.priority = bad ? vsm::SubsystemState::Caution : vsm::SubsystemState::Nominal;
      a.subsystem_id = vsm::SubsystemId::VsmStatus;
      a.report_reference = 1001;
      a.warning_id = 1001;
      a.type = bad ? vsm::AlertType::ClearableByOperator : vsm::AlertType::Clear;
      char text[96];
      std::snprintf(text, sizeof text, "follow %s: %s, needs %.1f m/s TAS, %.0f m off station",
                    f->leader.c_str(), avsim::to_string(f->state), f->required_airspeed_m_s,
                    f->error_m);
      a.text.assign(text);
      a.persistence_s = -1;
      alerts_.push_back(a);
    }
  }
  const auto& impacts = world_->store_impacts();
  for (; impacts_seen_ < impacts.size(); ++impacts_seen_) {
    const avsim::StoreImpact& i = impacts[impacts_seen_];
    if (i.vehicle != vehicle_.id()) continue;
    vsm::SubsystemStatusAlert a;
    a.priority = vsm::SubsystemState::Nominal;
    a.subsystem_id = vsm::SubsystemId::Payload;
    a.report_reference = 2000 + i.station;
    a.warning_id = 2000 + i.station;
    a.type = vsm::AlertType::DisplayForFixedTime;
    char text[96];
    std::snprintf(text, sizeof text, "store %d impact %.6f %.6f %.0f m, %.0f m from release",
                  i.station, i.latitude_rad * 180.0 / 3.14159265358979323846,
                  i.longitude_rad * 180.0 / 3.14159265358979323846, i.altitude_msl_m,
                  i.ground_range_m);
    a.text.assign(text);
    a.persistence_s = 30;
    alerts_.push_back(a);
  }
}

vsm::VehicleIdentity SimulatedVehicleAdapter::identity() const {
  vsm::VehicleIdentity id;
  id.vehicle_id = vehicle_id_;
  id.vehicle_type = 60;
  id.vehicle_subtype = 1;
  id.tail_number = vehicle_.id().substr(0, 15);
  id.mission_id = std::string(mission_.mission_id.view());
  id.atc_call_sign = "AVSIM-" + vehicle_.id();
  if (id.atc_call_sign.size() > 31) id.atc_call_sign.resize(31);
  return id;
}

vsm::VehicleCapabilities SimulatedVehicleAdapter::capabilities() const {
  vsm::VehicleCapabilities c;
  c.modes = {vsm::FlightPathControlMode::FlightDirector, vsm::FlightPathControlMode::Waypoint,
             vsm::FlightPathControlMode::Loiter, vsm::FlightPathControlMode::Launch};
  c.levels.add(2);
  c.levels.add(4);
  c.levels.add(5);  // launch (and recovery): the Launch mode is authorised only with LOI 5
  // Recovery (Autoland Engage / Wave-off, also LOI 5) for an aircraft with landing gear.
  if (vehicle_.vehicle().gear_height_m() > 0.0) {
    c.modes.push_back(vsm::FlightPathControlMode::AutolandEngage);
    c.modes.push_back(vsm::FlightPathControlMode::AutolandWaveOff);
  }
  // A fixed-wing vehicle cannot hover: the VSM refuses Hover clearly (ModeNotSupported + alert).
  c.loiter_types = {vsm::LoiterType::Unspecified, vsm::LoiterType::Circular,
                    vsm::LoiterType::Racetrack, vsm::LoiterType::FigureEight};
  c.engine_count = std::max(1, vehicle_.vehicle().model().definition().engine_count());
  c.payloads = internal::payload_stations(vehicle_.payloads());
  // Store stations (Payload Type 7, #203/#304), unless a gimbal has the same number.
  for (const avsim::StoreStation& st : vehicle_.setup().stores) {
    if (st.station < 1 || st.station > 32 || !is_store_station(st.station)) continue;
    vsm::PayloadStation p;
    p.station = st.station;
    p.configuration.payload_type = vsm::PayloadType::Dispensable;
    c.payloads.push_back(p);
  }
  if (!c.payloads.empty()) c.levels.add(3);  // LOI 3: payload control
  if (command_world_ != nullptr) c.modes.push_back(kFollowTheLeadMode);  // vehicle specific
  return c;
}

vsm::InertialStates SimulatedVehicleAdapter::inertial_states() const {
  const auto& nav = vehicle_.vehicle().navigation();
  const auto& truth = vehicle_.vehicle().truth();
  vsm::InertialStates s;
  s.latitude_rad = nav.latitude_rad;
  s.longitude_rad = nav.longitude_rad;
  s.altitude_m = nav.altitude_msl_m;
  s.altitude_type = vsm::AltitudeType::Wgs84;
  s.u_speed_m_s = nav.velocity_ned_m_s.x();
  s.v_speed_m_s = nav.velocity_ned_m_s.y();
  s.w_speed_m_s = nav.velocity_ned_m_s.z();
  // Kinematic acceleration in NED: rotated specific force plus gravity (down positive).
  const Eigen::Vector3d a_ned =
      truth.q_ned_from_body * nav.specific_force_body_m_s2 + Eigen::Vector3d(0, 0, kGravity_m_s2);
  s.u_accel_m_s2 = a_ned.x();
  s.v_accel_m_s2 = a_ned.y();
  s.w_accel_m_s2 = a_ned.z();
  s.roll_rad = nav.phi_rad;
  s.pitch_rad = nav.theta_rad;
  s.heading_rad = nav.psi_rad;
  euler_rates(nav.phi_rad, nav.theta_rad, nav.body_rates_rad_s, s.roll_rate_rad_s,
              s.pitch_rate_rad_s, s.turn_rate_rad_s);
  return s;
}

vsm::AirAndGroundRelativeStates SimulatedVehicleAdapter::air_and_ground_relative_states() const {
  const auto& nav = vehicle_.vehicle().navigation();
  vsm::AirAndGroundRelativeStates s;
  s.angle_of_attack_rad = nav.alpha_rad;
  s.sideslip_rad = nav.beta_rad;
  s.true_airspeed_m_s = nav.true_airspeed_m_s;
  s.indicated_airspeed_m_s = nav.indicated_airspeed_m_s;
  // ISA troposphere temperature at the pressure altitude (the sensors give no OAT).
  s.outside_air_temperature_k = 288.15 - 0.0065 * std::min(nav.pressure_altitude_m, 11000.0);
  s.u_wind_m_s = nav.wind_ned_m_s.x();
  s.v_wind_m_s = nav.wind_ned_m_s.y();
  s.altimeter_setting_pa = 101325.0;
  s.barometric_altitude_m = nav.pressure_altitude_m;
  s.barometric_altitude_rate_m_s = -nav.velocity_ned_m_s.z();
  s.pressure_altitude_m = nav.pressure_altitude_m;
  s.agl_altitude_m = nav.altitude_agl_m;
  s.wgs84_altitude_m = nav.altitude_msl_m;
  s.u_ground_m_s = nav.velocity_ned_m_s.x();
  s.v_ground_m_s = nav.velocity_ned_m_s.y();
  return s;
}

vsm::BodyRelativeSensedStates SimulatedVehicleAdapter::body_relative_sensed_states() const {
  const auto& nav = vehicle_.vehicle().navigation();
  vsm::BodyRelativeSensedStates s;
  s.x_body_accel_m_s2 = nav.specific_force_body_m_s2.x();
  s.y_body_accel_m_s2 = nav.specific_force_body_m_s2.y();
  s.z_body_accel_m_s2 = nav.specific_force_body_m_s2.z();
  s.roll_rate_rad_s = nav.body_rates_rad_s.x();
  s.pitch_rate_rad_s = nav.body_rates_rad_s.y();
  s.yaw_rate_rad_s = nav.body_rates_rad_s.z();
  return s;
}

vsm::VehicleOperatingStates SimulatedVehicleAdapter::operating_states() const {
  const auto& v = vehicle_.vehicle();
  const auto& ap = v.autopilot_status();
  const auto& sys = vehicle_.systems();
  const bool manual = v.mode() == avsim::FlightMode::Manual;
  vsm::VehicleOperatingStates s;
  s.commanded_altitude_m = ap.altitude_final_msl_m;
  s.altitude_type = vsm::AltitudeType::Wgs84;
  s.altitude_command_type = manual ? vsm::AltitudeCommandType::None : to_vsm(ap.altitude_command_type);
  // What the lateral guidance holds (a waypoint leg or loiter pattern is a course: the ground
  // track steered to; the heading is the one that makes it good in the wind).
  const double hdg = std::isfinite(ap.heading_target_rad) ? ap.heading_target_rad : 0.0;
  s.commanded_heading_rad = hdg;
  s.commanded_course_rad = std::isfinite(ap.course_target_rad) ? ap.course_target_rad : hdg;
  s.commanded_turn_rate_rad_s = ap.turn_rate_demand_rad_s;
  s.commanded_roll_rad = ap.roll_demand_rad;
  s.heading_command_type = manual ? vsm::HeadingCommandType::None : to_vsm(ap.heading_command_type);
  s.commanded_speed_m_s = ap.airspeed_target_tas_m_s;
  s.speed_type = vsm::SpeedType::True;
  // The throttle the engines get (also in Manual mode, where the autopilot commands nothing).
  const fdm::Model& model = v.model();
  const fdm::PropertyIndex thr = model.find_property(v.effective_config().controls.throttle);
  const double throttle = thr != fdm::kNoProperty ? model.property(thr) : ap.throttle_cmd_norm;
  s.power_level_percent = 100.0 * throttle;
  s.current_propulsion_energy_percent = 100.0 * sys.energy_fraction;
  s.energy_usage_rate_percent_s = 100.0 * sys.energy_usage_rate_per_s;
  s.vehicle_state = to_vsm(sys.phase);
  // Thrust: the engines' present thrust as a share of their full-throttle thrust.
  s.thrust_percent = sys.available_thrust_n > 0.0
                         ? std::clamp(100.0 * sys.thrust_n / sys.available_thrust_n, 0.0, 100.0)
                         : 0.0;
  s.thrust_direction_rad = 0.0;  // along the body x axis
  // Ed 2 only: flaps, speed brake and landing gear, where the aircraft's files have them
  // (JSBSim's fcs/flap-pos-deg, fcs/speedbrake-pos-rad, gear/gear-pos-norm).
  const auto prop = [&model](const char* name, double fallback) {
    const fdm::PropertyIndex i = model.find_property(name);
    return i != fdm::kNoProperty ? model.property(i) : fallback;
  };
  s.flap_deployment_rad = prop("fcs/flap-pos-deg", 0.0) * (std::numbers::pi / 180.0);
  s.speed_brake_rad = prop("fcs/speedbrake-pos-rad", 0.0);
  s.landing_gear_state = kLandingGearNone;
  if (model.find_property("gear/unit[0]/WOW") != fdm::kNoProperty) {  // has landing gear
    const double gear = prop("gear/gear-pos-norm", 1.0);
    s.landing_gear_state = gear >= 0.99   ? kLandingGearDown
                           : gear <= 0.01 ? kLandingGearUp
                                          : kLandingGearInTransit;
  }
  return s;
}

std::vector<vsm::EngineOperatingStates> SimulatedVehicleAdapter::engine_states() const {
  const auto& sys = vehicle_.systems();
  const double throttle = vehicle_.vehicle().autopilot_status().throttle_cmd_norm;
  std::vector<vsm::EngineOperatingStates> out;
  const int n = capabilities().engine_count;
  for (int i = 0; i < n; ++i) {
    vsm::EngineOperatingStates e;
    e.engine_number = i;
    e.engine_status = sys.engine_running ? vsm::EngineStatus::Running : vsm::EngineStatus::Stopped;
    e.reported_engine_command =
        sys.engine_running ? vsm::EngineCommandType::Start : vsm::EngineCommandType::Stop;
    e.engine_power_setting_percent = sys.engine_running ? 100.0 * throttle : 0.0;
    out.push_back(e);
  }
  return out;
}

vsm::VehicleOperatingModeReport SimulatedVehicleAdapter::operating_mode() const {
  if (following()) return {kFollowTheLeadMode};
  return {to_vsm_mode(vehicle_.vehicle().mode())};
}

vsm::VehicleLightsState SimulatedVehicleAdapter::lights_state() const {
  // This VSM's bitmap: bit 0 navigation, bit 1 infrared, bit 2 strobe, bit 5 landing.
  const auto& l = vehicle_.systems().lights;
  std::uint16_t bits = 0;
  if (l.navigation) bits |= 1u << 0;
  if (l.infrared) bits |= 1u << 1;
  if (l.strobe) bits |= 1u << 2;
  if (l.landing) bits |= 1u << 5;
  return {bits};
}

vsm::FlightTerminationModeReport SimulatedVehicleAdapter::flight_termination_report() const {
  vsm::FlightTerminationModeReport r;
  switch (vehicle_.systems().termination) {
    case avsim::TerminationState::Safe: r.state = vsm::FlightTerminationState::Reset; break;
    case avsim::TerminationState::Armed: r.state = vsm::FlightTerminationState::Arm; break;
    case avsim::TerminationState::Executed: r.state = vsm::FlightTerminationState::Execute; break;
  }
  r.mode = last_termination_mode_;
  return r;
}

vsm::FromToNextWaypointStates SimulatedVehicleAdapter::waypoint_states() const {
  const auto& v = vehicle_.vehicle();
  const auto& ns = v.navigation_status();
  const avsim::Mission& m = v.mission();
  vsm::FromToNextWaypointStates s;
  s.altitude_type = vsm::AltitudeType::Wgs84;
  s.speed_type = vsm::SpeedType::True;
  auto fill = [&](int number, vsm::WaypointState& out) {
    out.waypoint_number = static_cast<std::uint16_t>(std::max(0, number));
    const avsim::Waypoint* w = number > 0 ? m.waypoint(number) : nullptr;
    if (!w) return;
    if (w->position_type == avsim::PositionType::Relative) {
      offset_position(m.origin_latitude_rad, m.origin_longitude_rad, w->north_m, w->east_m,
                      out.latitude_rad, out.longitude_rad);
    } else {
      out.latitude_rad = w->latitude_rad;
      out.longitude_rad = w->longitude_rad;
    }
    out.altitude_m = std::isfinite(w->altitude_m) ? w->altitude_m : 0.0;
    out.speed_m_s = w->speed_m_s;
  };
  if (v.mode() == avsim::FlightMode::Waypoint) {
    fill(ns.from_waypoint, s.from);
    fill(ns.to_waypoint, s.to);
    fill(ns.next_waypoint, s.next);
    const double tas = std::max(1.0, v.navigation().true_airspeed_m_s);
    s.to.time_s = epoch_unix_s_ + v.time_s() + ns.distance_to_go_m / tas;
  } else {
    fill(ns.last_reached_waypoint, s.from);
  }
  return s;
}

vsm::VehicleConfiguration SimulatedVehicleAdapter::vehicle_configuration() const {
  const auto& v = vehicle_.vehicle();
  vsm::VehicleConfiguration c;
  c.configuration_id = 1;
  c.propulsion_fuel_capacity_kg = vehicle_.systems().fuel_initial_kg;
  c.propulsion_battery_capacity_j = vehicle_.systems().battery_capacity_j;
  c.max_indicated_airspeed_m_s = v.autopilot_status().max_speed_tas_m_s;
  c.optimum_cruise_indicated_airspeed_m_s = v.trim_airspeed_m_s();
  c.optimum_endurance_indicated_airspeed_m_s = 1.3 * v.stall_speed_eas_m_s();
  c.max_load_factor_g = v.effective_config().envelope.max_load_factor;
  c.gross_weight_kg = v.truth().mass_kg;
  c.number_of_engines = static_cast<std::uint8_t>(capabilities().engine_count);
  return c;
}

std::vector<vsm::SubsystemStatusReport> SimulatedVehicleAdapter::subsystem_reports() const {
  std::vector<vsm::SubsystemStatusReport> out;
  const auto& entries = vehicle_.health().entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    vsm::SubsystemStatusReport r;
    r.subsystem_id = static_cast<vsm::SubsystemId>(i);
    r.state = to_vsm(entries[i].state);
    r.report_reference = static_cast<std::int32_t>(i);
    out.push_back(r);
  }
  return out;
}

void SimulatedVehicleAdapter::take_subsystem_alerts(std::vector<vsm::SubsystemStatusAlert>& out) {
  out.insert(out.end(), alerts_.begin(), alerts_.end());
  alerts_.clear();
}


avsim::LoiterPattern SimulatedVehicleAdapter::loiter_pattern_here() const {
  const auto& nav = vehicle_.vehicle().navigation();
  avsim::LoiterPattern p;
  p.latitude_rad = nav.latitude_rad;
  p.longitude_rad = nav.longitude_rad;
  if (loiter_configured_) {
    p.type = to_avsim(loiter_.loiter_type);
    p.radius_m = loiter_.radius_m;
    p.length_m = loiter_.length_m;
    p.bearing_rad = loiter_.bearing_rad;
    p.direction = to_avsim(loiter_.direction);
    if (loiter_.altitude_m > 0.0) {
      p.altitude_reference = to_avsim(loiter_.altitude_type);
      p.altitude_m = loiter_.altitude_m;
    }
    if (loiter_.speed_m_s > 0.0) {
      p.speed_type = to_avsim(loiter_.speed_type);
      p.speed_m_s = loiter_.speed_m_s;
    }
  }
  return p;
}

void SimulatedVehicleAdapter::refusal_alert(const std::string& text) {
  vsm::SubsystemStatusAlert a;
  a.priority = to_vsm(avsim::HealthState::Caution);
  a.subsystem_id = static_cast<vsm::SubsystemId>(avsim::Subsystem::Vsm);
  a.report_reference = static_cast<std::int32_t>(avsim::Subsystem::Vsm);
  a.warning_id = 1000 + static_cast<std::int32_t>(avsim::Subsystem::Vsm);
  a.type = vsm::AlertType::ClearableByOperator;
  a.text.assign(text.substr(0, 80));
  a.persistence_s = -1;
  alerts_.push_back(a);
}

vsm::CommandResult SimulatedVehicleAdapter::launch() {
  auto& v = vehicle_.vehicle();
  if (v.mode() == avsim::FlightMode::Launch) return vsm::CommandResult::Accepted;  // launching
  // The runway under the vehicle (lined up on it, in its first half), if the terrain has one.
  const avsim::Runway* runway = nullptr;
  if (const auto& terrain = vehicle_.setup().terrain) {
    const auto& nav = v.navigation();
    for (const avsim::Runway& r : terrain->runways()) {
      const double m_lat = 6.371e6, m_lon = 6.371e6 * std::cos(r.threshold_latitude_rad);
      const double dn = (nav.latitude_rad - r.threshold_latitude_rad) * m_lat;
      const double de = (nav.longitude_rad - r.threshold_longitude_rad) * m_lon;
      const double along = dn * std::cos(r.heading_rad) + de * std::sin(r.heading_rad);
      const double cross = -dn * std::sin(r.heading_rad) + de * std::cos(r.heading_rad);
      if (std::abs(cross) <= 0.5 * r.width_m && along >= -20.0 && along <= 0.5 * r.length_m) {
        runway = &r;
        break;
      }
    }
  }
  // Then the launch route (#801 Route Type 0): its first waypoint; none: a Flight Director hold.
  int next = 0;
  for (const auto& item : mission_.items) {
    if (const auto* r = std::get_if<vsm::AvRoute>(&item)) {
      if (r->route_type == vsm::RouteType::Launch && v.mission().waypoint(r->initial_waypoint_number)) {
        next = r->initial_waypoint_number;
        break;
      }
    }
  }
  if (runway == nullptr &&
      v.effective_config().launch.method == avsim::LaunchMethod::Runway) {
    refusal_alert("launch refused: the vehicle is on no runway of its terrain");
    return vsm::CommandResult::Rejected;
  }
  const avsim::CommandResult r = v.command_launch(runway, next);
  if (r != avsim::CommandResult::Accepted) refusal_alert("launch refused: " + v.last_command_error());
  return to_vsm(r);
}

vsm::CommandResult SimulatedVehicleAdapter::set_operating_mode(vsm::FlightPathControlMode mode) {
  note_contact();
  auto& v = vehicle_.vehicle();
  // Another mode during the ground roll aborts the take-off (after rotation it continues).
  if (mode != vsm::FlightPathControlMode::Launch && v.mode() == avsim::FlightMode::Launch &&
      v.launch_status().phase == avsim::LaunchPhase::GroundRoll) {
    return to_vsm(v.abort_launch());
  }
  if (mode == kFollowTheLeadMode) return start_follow();
  // Any other mode ends a formation (the follower then flies that mode).
  if (command_world_ != nullptr && following()) (void)command_world_->stop_follow(vehicle_.id());
  switch (mode) {
    case vsm::FlightPathControlMode::Launch: return launch();
    case vsm::FlightPathControlMode::FlightDirector: {
      if (pending_fd_) {
        const auto r = v.command_flight_director(*pending_fd_);
        pending_fd_.reset();
        return to_vsm(r);
      }
      return to_vsm(v.command_mode(avsim::FlightMode::FlightDirector));
    }
    case vsm::FlightPathControlMode::Waypoint: {
      if (pending_waypoint_ > 0) {
        const int n = pending_waypoint_;
        pending_waypoint_ = 0;
        return to_vsm(v.command_waypoint(n));
      }
      auto r = v.command_mode(avsim::FlightMode::Waypoint);
      // A mission loaded but not started yet: begin at the first waypoint of the first route.
      if (r == avsim::CommandResult::NoMission && !v.mission().routes.empty() &&
          !v.mission().routes.front().waypoints.empty()) {
        r = v.command_waypoint(v.mission().routes.front().waypoints.front().number);
      }
      return to_vsm(r);
    }
    case vsm::FlightPathControlMode::Loiter: return to_vsm(v.command_loiter(loiter_pattern_here()));
    case vsm::FlightPathControlMode::AutolandEngage: {
      std::string why;
      const auto runway = landing_runway(&why);
      if (!runway) {
        refuse_with_alert("Autoland Engage refused: " + why);
        return vsm::CommandResult::Rejected;
      }
      const auto r = v.command_landing(*runway);
      if (r != avsim::CommandResult::Accepted) {
        refuse_with_alert("Autoland Engage refused: " + v.last_command_error());
      }
      return to_vsm(r);
    }
    case vsm::FlightPathControlMode::AutolandWaveOff: {
      const auto r = v.command_wave_off();
      if (r != avsim::CommandResult::Accepted) {
        refuse_with_alert("Autoland Wave-off refused: " + v.last_command_error());
      }
      return to_vsm(r);
    }
    default: break;
  }
  return vsm::CommandResult::Unsupported;
}

void SimulatedVehicleAdapter::refuse_with_alert(const std::string& text) {
  vsm::SubsystemStatusAlert a;
  a.priority = vsm::SubsystemState::Caution;
  a.subsystem_id = static_cast<vsm::SubsystemId>(avsim::Subsystem::Recovery);
  a.report_reference = static_cast<std::int32_t>(avsim::Subsystem::Recovery);
  a.warning_id = 4700;  // recovery command refused
  a.type = vsm::AlertType::ClearableByOperator;
  a.text.assign(text.substr(0, 80));
  a.persistence_s = -1;
  alerts_.push_back(a);
}

std::optional<avsim::Runway> SimulatedVehicleAdapter::landing_runway(std::string* why) const {
  const auto& v = vehicle_.vehicle();
  const avsim::Terrain* terrain = vehicle_.setup().terrain.get();
  const std::vector<avsim::Runway> none;
  const std::vector<avsim::Runway>& runways = terrain ? terrain->runways() : none;
  auto distance_m = [](double lat1, double lon1, double lat2, double lon2) {
    const double m_lat = fdm::meridian_radius_m(lat1);
    const double m_lon = fdm::prime_vertical_radius_m(lat1) * std::cos(lat1);
    return std::hypot((lat2 - lat1) * m_lat, (lon2 - lon1) * m_lon);
  };
  // The approach route's last leg.
  const avsim::Mission& m = v.mission();
  for (const auto& item : mission_.items) {
    const auto* r = std::get_if<vsm::AvRoute>(&item);
    if (r == nullptr || r->route_type != vsm::RouteType::Approach) continue;
    std::string name(r->route_id.view());
    if (name.empty()) name = "route-" + std::to_string(r->initial_waypoint_number);
    const avsim::Route* route = nullptr;
    for (const auto& candidate : m.routes) {
      if (candidate.name == name) route = &candidate;
    }
    if (route == nullptr || route->waypoints.size() < 2) {
      if (why) *why = "approach route '" + name + "' needs at least two waypoints";
      return std::nullopt;
    }
    double lat[2], lon[2];
    for (int k = 0; k < 2; ++k) {
      const avsim::Waypoint& w = route->waypoints[route->waypoints.size() - 2 + k];
      if (w.position_type == avsim::PositionType::Absolute) {
        lat[k] = w.latitude_rad;
        lon[k] = w.longitude_rad;
      } else {
        const double lat0 = m.origin_latitude_rad;
        lat[k] = lat0 + w.north_m / fdm::meridian_radius_m(lat0);
        lon[k] = m.origin_longitude_rad +
                 w.east_m / (fdm::prime_vertical_radius_m(lat0) * std::cos(lat0));
      }
    }
    avsim::Runway rw;
    rw.name = name;
    rw.threshold_latitude_rad = lat[1];
    rw.threshold_longitude_rad = lon[1];
    const double dn = (lat[1] - lat[0]) * fdm::meridian_radius_m(lat[1]);
    const double de = (lon[1] - lon[0]) * fdm::prime_vertical_radius_m(lat[1]) * std::cos(lat[1]);
    rw.heading_rad = std::fmod(std::atan2(de, dn) + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
    rw.length_m = 800.0;
    rw.width_m = 20.0;
    // The flight model's ground where the wheels touch.
    rw.elevation_m = terrain ? terrain->elevation_m(lat[1], lon[1])
                             : v.truth().altitude_msl_m - v.truth().altitude_agl_m;
    for (const auto& known : runways) {
      if (distance_m(lat[1], lon[1], known.threshold_latitude_rad, known.threshold_longitude_rad) < 200.0) {
        rw = known;  // the runway the route leads to
        break;
      }
    }
    return rw;
  }
  // No approach route: the terrain's runway nearest to the vehicle.
  const avsim::Runway* best = nullptr;
  double best_m = 1e300;
  for (const auto& known : runways) {
    const double d = distance_m(v.truth().latitude_geod_rad, v.truth().longitude_rad,
                                known.threshold_latitude_rad, known.threshold_longitude_rad);
    if (d < best_m) {
      best_m = d;
      best = &known;
    }
  }
  if (best == nullptr) {
    if (why) *why = "no approach route (#801 Route Type 1) and no runway in the terrain";
    return std::nullopt;
  }
  return *best;
}

vsm::CommandResult SimulatedVehicleAdapter::steer(const vsm::VehicleSteeringCommand& c) {
  note_contact();
  auto& v = vehicle_.vehicle();
  // Waypoint selection: flown now in Waypoint mode, kept for the next switch otherwise.
  if (c.commanded_waypoint_number != 0) {
    if (!v.mission().waypoint(c.commanded_waypoint_number)) return vsm::CommandResult::Rejected;
    if (v.mode() == avsim::FlightMode::Waypoint) {
      return to_vsm(v.command_waypoint(c.commanded_waypoint_number));
    }
    pending_waypoint_ = c.commanded_waypoint_number;
  }
  avsim::FlightDirectorCommand fd;
  switch (c.altitude_command_type) {
    case vsm::AltitudeCommandType::None: fd.altitude_type = avsim::AltitudeCommandType::None; break;
    case vsm::AltitudeCommandType::Altitude: fd.altitude_type = avsim::AltitudeCommandType::Altitude; break;
    case vsm::AltitudeCommandType::VerticalSpeed: fd.altitude_type = avsim::AltitudeCommandType::VerticalSpeed; break;
    case vsm::AltitudeCommandType::RateLimitedAltitude: fd.altitude_type = avsim::AltitudeCommandType::RateLimitedAltitude; break;
  }
  fd.altitude_reference = to_avsim(c.altitude_type);
  fd.altitude_m = c.commanded_altitude_m;
  if (c.altimeter_setting_pa > 0.0) fd.altimeter_setting_pa = c.altimeter_setting_pa;
  fd.vertical_speed_m_s = c.commanded_vertical_speed_m_s;
  switch (c.heading_command_type) {
    case vsm::HeadingCommandType::None: fd.heading_type = avsim::HeadingCommandType::None; break;
    case vsm::HeadingCommandType::Heading: fd.heading_type = avsim::HeadingCommandType::Heading; break;
    case vsm::HeadingCommandType::Course: fd.heading_type = avsim::HeadingCommandType::Course; break;
    case vsm::HeadingCommandType::HeadingAndCourse: fd.heading_type = avsim::HeadingCommandType::HeadingAndCourse; break;
    case vsm::HeadingCommandType::Roll: fd.heading_type = avsim::HeadingCommandType::Roll; break;
    case vsm::HeadingCommandType::HeadingRate: fd.heading_type = avsim::HeadingCommandType::TurnRate; break;
  }
  fd.heading_rad = c.commanded_heading_rad;
  fd.course_rad = c.commanded_course_rad;
  fd.roll_rad = c.commanded_roll_rad;
  fd.roll_rate_rad_s = std::abs(c.commanded_roll_rate_rad_s);
  fd.turn_rate_rad_s = c.commanded_turn_rate_rad_s;
  if (c.commanded_speed_m_s > 0.0) {
    fd.speed_type = to_avsim(c.speed_type);
    fd.speed_m_s = c.commanded_speed_m_s;
  }
  const bool has_fd = fd.altitude_type != avsim::AltitudeCommandType::None ||
                      fd.heading_type != avsim::HeadingCommandType::None ||
                      fd.speed_type != avsim::SpeedType::None;
  if (has_fd && !fd.validate().empty()) return vsm::CommandResult::Rejected;
  // Loiter position: re-centres the loiter in Loiter mode.
  const bool has_loiter_point = c.loiter_latitude_rad != 0.0 || c.loiter_longitude_rad != 0.0;
  if (v.mode() == avsim::FlightMode::Loiter && has_loiter_point) {
    avsim::LoiterPattern p = loiter_pattern_here();
    p.latitude_rad = c.loiter_latitude_rad;
    p.longitude_rad = c.loiter_longitude_rad;
    return to_vsm(v.command_loiter(p));
  }
  if (!has_fd) return vsm::CommandResult::Accepted;
  if (v.mode() == avsim::FlightMode::FlightDirector) return to_vsm(v.command_flight_director(fd));
  pending_fd_ = fd;  // applied when Flight Director mode is selected
  return vsm::CommandResult::Accepted;
}

vsm::CommandResult SimulatedVehicleAdapter::configure_loiter(const vsm::LoiterConfiguration& c) {
  if (c.loiter_type == vsm::LoiterType::Hover) return vsm::CommandResult::Unsupported;
  if (c.radius_m < 0.0 || c.length_m < 0.0) return vsm::CommandResult::Rejected;
  const auto saved = loiter_;
  const bool saved_configured = loiter_configured_;
  loiter_ = c;
  loiter_configured_ = true;
  if (!loiter_pattern_here().validate().empty()) {
    loiter_ = saved;
    loiter_configured_ = saved_configured;
    return vsm::CommandResult::Rejected;
  }
  auto& v = vehicle_.vehicle();
  if (v.mode() == avsim::FlightMode::Loiter) {
    avsim::LoiterPattern p = loiter_pattern_here();
    p.latitude_rad = v.navigation_status().loiter.latitude_rad;
    p.longitude_rad = v.navigation_status().loiter.longitude_rad;
    return to_vsm(v.command_loiter(p));
  }
  return vsm::CommandResult::Accepted;
}

vsm::CommandResult SimulatedVehicleAdapter::command_engine(const vsm::EngineCommand& c) {
  const int n = capabilities().engine_count;
  if (c.engine_number < 0 || c.engine_number >= n) return vsm::CommandResult::Unsupported;
  switch (c.command) {
    case vsm::EngineCommandType::Stop:
      vehicle_.vehicle().model().set_engine_running(c.engine_number, false);
      return vsm::CommandResult::Accepted;
    case vsm::EngineCommandType::Start:
      if (vehicle_.systems().engine_failed) return vsm::CommandResult::Rejected;
      vehicle_.vehicle().model().set_engine_running(c.engine_number, true);
      return vsm::CommandResult::Accepted;
    case vsm::EngineCommandType::Enable: return vsm::CommandResult::Accepted;
  }
  return vsm::CommandResult::Unsupported;
}

vsm::CommandResult SimulatedVehicleAdapter::set_lights(const vsm::VehicleLightsCommand& c) {
  avsim::LightsState l;
  l.navigation = (c.lights & (1u << 0)) != 0;
  l.infrared = (c.lights & (1u << 1)) != 0;
  l.strobe = (c.lights & (1u << 2)) != 0;
  l.landing = (c.lights & (1u << 5)) != 0;
  vehicle_.set_lights(l);
  return vsm::CommandResult::Accepted;
}

vsm::CommandResult SimulatedVehicleAdapter::command_flight_termination(
    const vsm::FlightTerminationCommand& c) {
  switch (c.state) {
    case vsm::FlightTerminationState::Reset: {
      if (c.mode >= kInjectFailureMode && c.mode < kInjectFailureMode + kFailureKindCount) {
        avsim::ScheduledFailure f;
        f.kind = static_cast<avsim::FailureKind>(c.mode - kInjectFailureMode);
        f.start_s = vehicle_.vehicle().time_s();
        f.text = std::string("injected by CUCS: ") + avsim::to_string(f.kind);
        try {
          vehicle_.inject(f);
        } catch (const std::exception&) {
          return vsm::CommandResult::Rejected;
        }
        return vsm::CommandResult::Accepted;
      }
      if (c.mode >= kRecoverFailureMode && c.mode < kRecoverFailureMode + kFailureKindCount) {
        vehicle_.recover(static_cast<avsim::FailureKind>(c.mode - kRecoverFailureMode));
        return vsm::CommandResult::Accepted;
      }
      last_termination_mode_ = c.mode;
      return to_vsm(vehicle_.disarm_termination());
    }
    case vsm::FlightTerminationState::Arm:
      last_termination_mode_ = c.mode;
      vehicle_.arm_termination();
      return vsm::CommandResult::Accepted;
    case vsm::FlightTerminationState::Execute:
      last_termination_mode_ = c.mode;
      return to_vsm(vehicle_.execute_termination());
  }
  return vsm::CommandResult::Unsupported;
}

vsm::CommandResult SimulatedVehicleAdapter::configure_vehicle(
    const vsm::VehicleConfigurationCommand&) {
  // The simulated vehicle's fuel load is fixed by its aircraft file.
  return vsm::CommandResult::Unsupported;
}

vsm::CommandResult SimulatedVehicleAdapter::load_mission(const vsm::Mission& mission) {
  note_contact();
  auto& v = vehicle_.vehicle();
  double lat0 = v.mission().origin_latitude_rad, lon0 = v.mission().origin_longitude_rad;
  if (v.mission().routes.empty()) {
    lat0 = v.navigation().latitude_rad;
    lon0 = v.navigation().longitude_rad;
  }
  std::string why;
  auto m = to_avsim_mission(mission, lat0, lon0, &why);
  if (!m) return vsm::CommandResult::Rejected;
  // #804 on a dispensable station: release one store there when the waypoint is reached.
  for (avsim::Route& route : m->routes) {
    for (avsim::Waypoint& w : route.waypoints) {
      for (avsim::WaypointAction& a : w.actions) {
        if (a.type == avsim::WaypointActionType::Payload && is_store_station(a.target_id)) {
          a.text = "release_store";
          a.payload.reset();
        }
      }
    }
  }
  const bool was_flying_waypoints = v.mode() == avsim::FlightMode::Waypoint;
  const auto r = v.set_mission(*m);
  if (to_vsm(r) != vsm::CommandResult::Accepted) return to_vsm(r);
  mission_ = mission;
  pending_waypoint_ = 0;
  // avsim holds the present state after a new mission; a vehicle that was flying waypoints
  // flies the new plan from its first waypoint.
  if (was_flying_waypoints) (void)set_operating_mode(vsm::FlightPathControlMode::Waypoint);
  return vsm::CommandResult::Accepted;
}

vsm::Mission SimulatedVehicleAdapter::current_mission() const { return mission_; }

vsm::CommandResult SimulatedVehicleAdapter::clear_mission() {
  auto& v = vehicle_.vehicle();
  if (v.mode() == avsim::FlightMode::Waypoint) (void)v.command_loiter(loiter_pattern_here());
  avsim::Mission empty;
  empty.origin_latitude_rad = v.mission().origin_latitude_rad;
  empty.origin_longitude_rad = v.mission().origin_longitude_rad;
  const auto r = v.set_mission(empty);
  if (to_vsm(r) != vsm::CommandResult::Accepted) return to_vsm(r);
  mission_ = vsm::Mission{};
  return vsm::CommandResult::Accepted;
}

void SimulatedVehicleAdapter::note_contact() {
  // A command from a controlling CUCS after a VSM-detected link loss: the link is back.
  if (!link_loss_injected_) return;
  link_loss_injected_ = false;
  vehicle_.recover(avsim::FailureKind::LinkLoss);
}

void SimulatedVehicleAdapter::on_link_loss(const vsm::LinkLossEvent& event) {
  // The controlling CUCS went silent: the vehicle applies its own link-loss behaviour
  // (avsim's LinkLoss failure: return home when the scenario says so).
  if (!event.had_vehicle_control || link_loss_injected_) return;
  avsim::ScheduledFailure f;
  f.kind = avsim::FailureKind::LinkLoss;
  f.start_s = vehicle_.vehicle().time_s();
  f.text = "command link lost (CUCS silent)";
  try {
    vehicle_.inject(f);
    link_loss_injected_ = true;
  } catch (const std::exception&) {
  }
}

}  // namespace avsim_vsm
