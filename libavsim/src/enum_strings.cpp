// to_string() of every public enum, and the validate() functions of the command structs.
#include <cmath>
#include <set>
#include <sstream>

#include "avsim/commands.hpp"
#include "avsim/loiter.hpp"
#include "avsim/mission.hpp"
#include "avsim/vehicle.hpp"

namespace avsim {

const char* to_string(AltitudeCommandType t) {
  switch (t) {
    case AltitudeCommandType::None: return "None";
    case AltitudeCommandType::Altitude: return "Altitude";
    case AltitudeCommandType::VerticalSpeed: return "VerticalSpeed";
    case AltitudeCommandType::RateLimitedAltitude: return "RateLimitedAltitude";
  }
  return "?";
}

const char* to_string(AltitudeReference r) {
  switch (r) {
    case AltitudeReference::Pressure: return "Pressure";
    case AltitudeReference::Baro: return "Baro";
    case AltitudeReference::Agl: return "Agl";
    case AltitudeReference::Wgs84: return "Wgs84";
  }
  return "?";
}

const char* to_string(HeadingCommandType t) {
  switch (t) {
    case HeadingCommandType::None: return "None";
    case HeadingCommandType::Heading: return "Heading";
    case HeadingCommandType::Course: return "Course";
    case HeadingCommandType::HeadingAndCourse: return "HeadingAndCourse";
    case HeadingCommandType::Roll: return "Roll";
    case HeadingCommandType::TurnRate: return "TurnRate";
  }
  return "?";
}

const char* to_string(SpeedType t) {
  switch (t) {
    case SpeedType::None: return "None";
    case SpeedType::IndicatedAirspeed: return "IndicatedAirspeed";
    case SpeedType::TrueAirspeed: return "TrueAirspeed";
    case SpeedType::GroundSpeed: return "GroundSpeed";
  }
  return "?";
}

const char* to_string(CommandResult r) {
  switch (r) {
    case CommandResult::Accepted: return "Accepted";
    case CommandResult::Invalid: return "Invalid";
    case CommandResult::Unsupported: return "Unsupported";
    case CommandResult::UnknownWaypoint: return "UnknownWaypoint";
    case CommandResult::NoMission: return "NoMission";
    case CommandResult::LimitedByEnvelope: return "LimitedByEnvelope";
  }
  return "?";
}

const char* to_string(LoiterType t) {
  switch (t) {
    case LoiterType::Circular: return "Circular";
    case LoiterType::Racetrack: return "Racetrack";
    case LoiterType::Figure8: return "Figure8";
    case LoiterType::Hover: return "Hover";
  }
  return "?";
}

const char* to_string(LoiterDirection d) {
  switch (d) {
    case LoiterDirection::Clockwise: return "Clockwise";
    case LoiterDirection::CounterClockwise: return "CounterClockwise";
    case LoiterDirection::IntoWind: return "IntoWind";
    case LoiterDirection::VehicleChosen: return "VehicleChosen";
  }
  return "?";
}

const char* to_string(PositionType t) {
  switch (t) {
    case PositionType::Absolute: return "Absolute";
    case PositionType::Relative: return "Relative";
  }
  return "?";
}

const char* to_string(TurnType t) {
  switch (t) {
    case TurnType::ShortTurn: return "ShortTurn";
    case TurnType::FlyOver: return "FlyOver";
  }
  return "?";
}

const char* to_string(WaypointActionType t) {
  switch (t) {
    case WaypointActionType::Loiter: return "Loiter";
    case WaypointActionType::Payload: return "Payload";
    case WaypointActionType::Airframe: return "Airframe";
    case WaypointActionType::VehicleSpecific: return "VehicleSpecific";
  }
  return "?";
}

const char* to_string(FlightMode m) {
  switch (m) {
    case FlightMode::FlightDirector: return "FlightDirector";
    case FlightMode::Waypoint: return "Waypoint";
    case FlightMode::Loiter: return "Loiter";
    case FlightMode::Manual: return "Manual";
    case FlightMode::Launch: return "Launch";
    case FlightMode::Landing: return "Landing";
  }
  return "?";
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Appends "slot = value (must be range)" when the check fails; returns whether it passed.
bool check(std::ostringstream& out, bool ok, const char* slot, double value, const char* range) {
  if (!ok && out.tellp() == 0) {
    out << slot << " = " << value << " (must be " << range << ")";
  }
  return ok;
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string FlightDirectorCommand::validate() const {
  std::ostringstream e;
  if (altitude_type == AltitudeCommandType::Altitude ||
      altitude_type == AltitudeCommandType::RateLimitedAltitude) {
    check(e, finite(altitude_m) && altitude_m > -1000.0 && altitude_m < 30000.0, "altitude_m",
          altitude_m, "finite, in (-1000, 30000) m");
  }
  if (altitude_type == AltitudeCommandType::VerticalSpeed) {
    check(e, finite(vertical_speed_m_s) && std::abs(vertical_speed_m_s) <= 100.0,
          "vertical_speed_m_s", vertical_speed_m_s, "finite, within +-100 m/s");
  }
  if (altitude_type == AltitudeCommandType::RateLimitedAltitude) {
    check(e, finite(vertical_speed_m_s) && vertical_speed_m_s != 0.0 &&
                 std::abs(vertical_speed_m_s) <= 100.0,
          "vertical_speed_m_s", vertical_speed_m_s, "non-zero, within +-100 m/s (the rate limit)");
  }
  if (altitude_type != AltitudeCommandType::None && altitude_reference == AltitudeReference::Baro) {
    check(e, finite(altimeter_setting_pa) && altimeter_setting_pa >= 80000.0 &&
                 altimeter_setting_pa <= 110000.0,
          "altimeter_setting_pa", altimeter_setting_pa, "in [80000, 110000] Pa");
  }
  switch (heading_type) {
    case HeadingCommandType::Heading:
      check(e, finite(heading_rad), "heading_rad", heading_rad, "finite");
      break;
    case HeadingCommandType::Course:
      check(e, finite(course_rad), "course_rad", course_rad, "finite");
      break;
    case HeadingCommandType::HeadingAndCourse:
      check(e, finite(heading_rad), "heading_rad", heading_rad, "finite");
      check(e, finite(course_rad), "course_rad", course_rad, "finite");
      break;
    case HeadingCommandType::Roll:
      check(e, finite(roll_rad) && std::abs(roll_rad) < kPi / 2, "roll_rad", roll_rad,
            "within +-pi/2 rad");
      check(e, finite(roll_rate_rad_s) && roll_rate_rad_s >= 0.0 && roll_rate_rad_s <= 10.0,
            "roll_rate_rad_s", roll_rate_rad_s, "in [0, 10] rad/s");
      break;
    case HeadingCommandType::TurnRate:
      check(e, finite(turn_rate_rad_s) && std::abs(turn_rate_rad_s) <= 1.0, "turn_rate_rad_s",
            turn_rate_rad_s, "within +-1 rad/s");
      break;
    case HeadingCommandType::None: break;
  }
  if (speed_type != SpeedType::None) {
    check(e, finite(speed_m_s) && speed_m_s > 0.0 && speed_m_s < 400.0, "speed_m_s", speed_m_s,
          "in (0, 400) m/s");
  }
  return e.str();
}

std::string LoiterPattern::validate() const {
  std::ostringstream e;
  check(e, finite(latitude_rad) && std::abs(latitude_rad) <= kPi / 2, "latitude_rad",
        latitude_rad, "in [-pi/2, pi/2]");
  check(e, finite(longitude_rad) && std::abs(longitude_rad) <= kPi, "longitude_rad",
        longitude_rad, "in [-pi, pi]");
  check(e, finite(radius_m) && radius_m >= 0.0 && radius_m < 1.0e5, "radius_m", radius_m,
        "in [0, 100000) m");
  check(e, finite(length_m) && length_m >= 0.0 && length_m < 1.0e6, "length_m", length_m,
        "in [0, 1000000) m");
  check(e, finite(bearing_rad), "bearing_rad", bearing_rad, "finite");
  check(e, std::isnan(altitude_m) || (altitude_m > -1000.0 && altitude_m < 30000.0), "altitude_m",
        altitude_m, "NaN (keep) or in (-1000, 30000) m");
  if (altitude_reference == AltitudeReference::Baro) {
    check(e, finite(altimeter_setting_pa) && altimeter_setting_pa >= 80000.0 &&
                 altimeter_setting_pa <= 110000.0,
          "altimeter_setting_pa", altimeter_setting_pa, "in [80000, 110000] Pa");
  }
  if (speed_type != SpeedType::None) {
    check(e, finite(speed_m_s) && speed_m_s > 0.0 && speed_m_s < 400.0, "speed_m_s", speed_m_s,
          "in (0, 400) m/s");
  }
  return e.str();
}

std::optional<WaypointLocation> Mission::find(int number) const {
  for (std::size_t r = 0; r < routes.size(); ++r) {
    const auto& wps = routes[r].waypoints;
    for (std::size_t w = 0; w < wps.size(); ++w) {
      if (wps[w].number == number) {
        return WaypointLocation{static_cast<int>(r), static_cast<int>(w)};
      }
    }
  }
  return std::nullopt;
}

const Waypoint* Mission::waypoint(int number) const {
  auto loc = find(number);
  if (!loc) return nullptr;
  return &routes[static_cast<std::size_t>(loc->route_index)]
              .waypoints[static_cast<std::size_t>(loc->waypoint_index)];
}

std::string Mission::validate() const {
  std::ostringstream e;
  if (!finite(origin_latitude_rad) || std::abs(origin_latitude_rad) > kPi / 2) {
    e << "mission origin_latitude_rad = " << origin_latitude_rad << " (must be in [-pi/2, pi/2])";
    return e.str();
  }
  if (!finite(origin_longitude_rad) || std::abs(origin_longitude_rad) > kPi) {
    e << "mission origin_longitude_rad = " << origin_longitude_rad << " (must be in [-pi, pi])";
    return e.str();
  }
  std::set<int> numbers;
  for (const Route& r : routes) {
    for (const Waypoint& w : r.waypoints) {
      if (w.number < 1 || w.number > 65535) {
        e << "route '" << r.name << "': waypoint number " << w.number << " (must be 1..65535)";
        return e.str();
      }
      if (!numbers.insert(w.number).second) {
        e << "route '" << r.name << "': waypoint number " << w.number
          << " appears more than once in the mission";
        return e.str();
      }
    }
  }
  for (const Route& r : routes) {
    for (const Waypoint& w : r.waypoints) {
      std::ostringstream s;
      if (w.position_type == PositionType::Absolute) {
        check(s, finite(w.latitude_rad) && std::abs(w.latitude_rad) <= kPi / 2, "latitude_rad",
              w.latitude_rad, "in [-pi/2, pi/2]");
        check(s, finite(w.longitude_rad) && std::abs(w.longitude_rad) <= kPi, "longitude_rad",
              w.longitude_rad, "in [-pi, pi]");
      } else {
        check(s, finite(w.north_m) && std::abs(w.north_m) < 1.0e6, "north_m", w.north_m,
              "finite, within +-1000 km");
        check(s, finite(w.east_m) && std::abs(w.east_m) < 1.0e6, "east_m", w.east_m,
              "finite, within +-1000 km");
      }
      check(s, std::isnan(w.altitude_m) || (w.altitude_m > -1000.0 && w.altitude_m < 30000.0),
            "altitude_m", w.altitude_m, "NaN (keep) or in (-1000, 30000) m");
      if (w.altitude_reference == AltitudeReference::Baro) {
        check(s, finite(w.altimeter_setting_pa) && w.altimeter_setting_pa >= 80000.0 &&
                     w.altimeter_setting_pa <= 110000.0,
              "altimeter_setting_pa", w.altimeter_setting_pa, "in [80000, 110000] Pa");
      }
      check(s, finite(w.speed_m_s) && w.speed_m_s >= 0.0 && w.speed_m_s < 400.0, "speed_m_s",
            w.speed_m_s, "in [0, 400) m/s");
      check(s, finite(w.acceptance_radius_m) && w.acceptance_radius_m >= 0.0,
            "acceptance_radius_m", w.acceptance_radius_m, ">= 0 m");
      bool next_ok = w.next_waypoint == 0;
      for (const Waypoint& o : r.waypoints) next_ok = next_ok || o.number == w.next_waypoint;
      check(s, next_ok, "next_waypoint", w.next_waypoint, "0 or a waypoint of the same route");
      check(s, w.contingency_waypoint_a == 0 || numbers.count(w.contingency_waypoint_a) != 0,
            "contingency_waypoint_a", w.contingency_waypoint_a, "0 or a waypoint of the mission");
      check(s, w.contingency_waypoint_b == 0 || numbers.count(w.contingency_waypoint_b) != 0,
            "contingency_waypoint_b", w.contingency_waypoint_b, "0 or a waypoint of the mission");
      int loiters = 0;
      for (const WaypointAction& a : w.actions) {
        if (a.type != WaypointActionType::Loiter) continue;
        ++loiters;
        check(s, finite(a.loiter_time_s) && a.loiter_time_s >= 0.0, "actions.loiter_time_s",
              a.loiter_time_s, ">= 0 s");
        check(s, finite(a.loiter_turns) && a.loiter_turns >= 0.0, "actions.loiter_turns",
              a.loiter_turns, ">= 0");
        LoiterPattern p = a.loiter;
        p.latitude_rad = 0.0;  // the centre is the waypoint
        p.longitude_rad = 0.0;
        std::string pe = p.validate();
        if (!pe.empty() && s.tellp() == 0) s << "actions.loiter." << pe;
      }
      check(s, loiters <= 1, "actions (Loiter count)", loiters, "at most 1");
      if (s.tellp() != 0) {
        e << "route '" << r.name << "', waypoint " << w.number << ": " << s.str();
        return e.str();
      }
    }
  }
  return {};
}

}  // namespace avsim
