// Mission files (see mission_file.hpp and docs/avsim-vsm.md).
#include "avsim_vsm/mission_file.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "avsim/json_text.hpp"

namespace avsim_vsm {
namespace {

using Json = nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

// Enumeration from its to_string() name (any case).
template <class E>
E enum_from(const std::string& name, int max_value, const std::string& where) {
  std::string names;
  for (int v = 0; v <= max_value; ++v) {
    const char* n = vsm::to_string(static_cast<E>(v));
    if (std::string_view(n) == "unnamed") continue;
    if (iequal(n, name)) return static_cast<E>(v);
    names += names.empty() ? n : std::string(", ") + n;
  }
  throw MissionFileError(where + ": unknown value '" + name + "' (one of: " + names + ")");
}

// What a mission item can mean (and every edition's wire format carries: Ed 3 altitudes are
// I3 in 0.02 m, +-167 km; Ed 2.5 values are F4).
constexpr double kMinAltitudeM = -1000.0, kMaxAltitudeM = 100000.0;
constexpr double kMaxSpeedMS = 1000.0;
constexpr double kMaxRelativeM = 2.0e7;  // half the Earth's circumference
constexpr double kMaxLoiterSizeM = 1.0e6;
constexpr double kMaxArrivalTimeS = 1.0e10;

class Item {
 public:
  Item(const Json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw MissionFileError(where_ + ": not an object");
  }
  double number(const char* key, double fallback, bool required = false) {
    used_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) {
      if (required) throw MissionFileError(where_ + "." + key + ": missing");
      return fallback;
    }
    if (!it->is_number() || !std::isfinite(it->get<double>())) {
      throw MissionFileError(where_ + "." + key + ": not a finite number");
    }
    return it->get<double>();
  }
  // A finite number in [lo, hi] (the values a mission can mean and its wire formats can carry).
  double number_in(const char* key, double fallback, double lo, double hi, bool required = false) {
    const double v = number(key, fallback, required);
    if (v < lo || v > hi) {
      std::ostringstream m;
      m << where_ << "." << key << ": " << v << " is outside [" << lo << ", " << hi << "]";
      throw MissionFileError(m.str());
    }
    return v;
  }
  int integer(const char* key, int fallback, int lo, int hi, bool required = false) {
    const double v = number(key, fallback, required);
    if (v != std::floor(v) || v < lo || v > hi) {
      throw MissionFileError(where_ + "." + key + ": " + std::to_string(v) +
                             " is not an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]");
    }
    return static_cast<int>(v);
  }
  std::string text(const char* key, const std::string& fallback) {
    used_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) return fallback;
    if (!it->is_string()) throw MissionFileError(where_ + "." + key + ": not a string");
    return it->get<std::string>();
  }
  bool has(const char* key) const { return j_.contains(key); }
  void mark(const char* key) { used_.insert(key); }
  template <class E>
  E enumeration(const char* key, E fallback, int max_value) {
    if (!has(key)) {
      used_.insert(key);
      return fallback;
    }
    return enum_from<E>(text(key, ""), max_value, where_ + "." + key);
  }
  void finish() {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) throw MissionFileError(where_ + "." + it.key() + ": unknown key");
    }
  }
  const std::string& where() const { return where_; }

 private:
  const Json& j_;
  std::string where_;
  std::set<std::string> used_;
};

std::uint16_t waypoint(Item& it, const char* key, bool required) {
  return static_cast<std::uint16_t>(it.integer(key, 0, required ? 1 : 0, 65535, required));
}

}  // namespace

vsm::Mission parse_mission_json(std::string_view text, const std::string& origin) {
  Json root;
  try {
    avsim::check_json_text(text, origin);  // duplicate keys, binary files, numbers out of range
    root = Json::parse(text, nullptr, true, true);
  } catch (const avsim::Error& e) {
    throw MissionFileError(e.what());
  } catch (const std::exception& e) {
    throw MissionFileError(origin + ": JSON parse error: " + e.what());
  }
  Item top(root, origin);
  vsm::Mission m;
  const std::string id = top.text("mission_id", "");
  if (id.size() > 19) throw MissionFileError(origin + ".mission_id: longer than 19 characters");
  m.mission_id.assign(id);
  if (!root.contains("items") || !root["items"].is_array()) {
    throw MissionFileError(origin + ".items: missing or not an array");
  }
  top.mark("items");
  const Json& items = root["items"];
  for (std::size_t i = 0; i < items.size(); ++i) {
    Item it(items[i], origin + ": items[" + std::to_string(i) + "]");
    const std::string type = it.text("type", "");
    if (type == "route") {
      vsm::AvRoute r;
      r.initial_waypoint_number = waypoint(it, "initial_waypoint", true);
      const std::string route_id = it.text("route_id", "");
      if (!r.route_id.assign(route_id)) {
        throw MissionFileError(it.where() + ".route_id: " + std::to_string(route_id.size()) + " characters, more than " +
                               std::to_string(r.route_id.capacity()) + " (and the default #801 wire width C33 holds 32)");
      }
      r.route_type = it.enumeration("route_type", vsm::RouteType::Flight, 4);
      m.items.push_back(r);
    } else if (type == "position") {
      vsm::PositionWaypoint p;
      p.waypoint_number = waypoint(it, "number", true);
      if (it.has("north_m") || it.has("east_m")) {
        p.location_type = vsm::LocationType::Relative;
        p.relative_y_m = it.number_in("north_m", 0.0, -kMaxRelativeM, kMaxRelativeM);
        p.relative_x_m = it.number_in("east_m", 0.0, -kMaxRelativeM, kMaxRelativeM);
      } else {
        p.latitude_rad = it.number_in("latitude_deg", 0.0, -90.0, 90.0, true) * kDeg;
        p.longitude_rad = it.number_in("longitude_deg", 0.0, -180.0, 180.0, true) * kDeg;
      }
      p.altitude_m = it.number_in("altitude_m", 0.0, kMinAltitudeM, kMaxAltitudeM, true);
      p.altitude_type = it.enumeration("altitude_type", vsm::AltitudeType::Wgs84, 3);
      p.speed_m_s = it.number_in("speed_m_s", 0.0, 0.0, kMaxSpeedMS);
      p.speed_type = it.enumeration("speed_type", vsm::WaypointSpeedType::True, 3);
      p.next_waypoint = waypoint(it, "next", false);
      p.contingency_waypoint_a = waypoint(it, "contingency_a", false);
      p.contingency_waypoint_b = waypoint(it, "contingency_b", false);
      p.arrival_time_s = it.number_in("arrival_time_s", 0.0, 0.0, kMaxArrivalTimeS);
      p.turn_type = it.enumeration("turn", vsm::TurnType::ShortTurn, 1);
      m.items.push_back(p);
    } else if (type == "loiter") {
      vsm::LoiterWaypoint l;
      l.waypoint_number = waypoint(it, "number", true);
      l.loiter_time_s = it.integer("time_s", 0, 0, 65535);
      l.loiter_type = it.enumeration("loiter_type", vsm::LoiterType::Circular, 4);
      l.radius_m = it.number_in("radius_m", 0.0, 0.0, kMaxLoiterSizeM);
      l.length_m = it.number_in("length_m", 0.0, 0.0, kMaxLoiterSizeM);
      l.bearing_rad = it.number_in("bearing_deg", 0.0, -360.0, 360.0) * kDeg;
      l.direction = it.enumeration("direction", vsm::LoiterDirection::VehicleDependent, 3);
      m.items.push_back(l);
    } else if (type == "payload") {
      vsm::PayloadActionWaypoint pa;
      pa.waypoint_number = waypoint(it, "number", true);
      const int station = static_cast<int>(it.integer("station", 1, 1, 32));
      pa.station.add(station);
      pa.sensor_1_mode = static_cast<std::uint8_t>(it.integer("sensor_1_mode", 255, 0, 255));
      pa.sensor_2_mode = static_cast<std::uint8_t>(it.integer("sensor_2_mode", 0, 0, 255));
      pa.sensor_output = static_cast<std::uint8_t>(it.integer("sensor_output", 255, 0, 255));
      pa.sensor_pointing_mode = static_cast<std::uint8_t>(it.integer("pointing_mode", 0, 0, 255));
      pa.starepoint_latitude_rad = it.number_in("starepoint_latitude_deg", 0.0, -90.0, 90.0) * kDeg;
      pa.starepoint_longitude_rad = it.number_in("starepoint_longitude_deg", 0.0, -180.0, 180.0) * kDeg;
      pa.starepoint_altitude_m = it.number_in("starepoint_altitude_m", 0.0, kMinAltitudeM, kMaxAltitudeM);
      pa.starepoint_altitude_type = it.enumeration("altitude_type", vsm::AltitudeType::Wgs84, 3);
      pa.payload_azimuth_rad = it.number_in("azimuth_deg", 0.0, -360.0, 360.0) * kDeg;
      pa.payload_elevation_rad = it.number_in("elevation_deg", 0.0, -90.0, 90.0) * kDeg;
      pa.sensor_rotation_rad = it.number_in("sensor_rotation_deg", 0.0, -360.0, 360.0) * kDeg;
      m.items.push_back(pa);
    } else if (type == "airframe") {
      vsm::AirframeActionWaypoint a;
      a.waypoint_number = waypoint(it, "number", true);
      a.function = static_cast<std::uint8_t>(it.integer("function", 0, 0, 255));
      a.enumerated_state = static_cast<std::uint8_t>(it.integer("state", 0, 0, 255));
      m.items.push_back(a);
    } else if (type == "vehicle_specific") {
      vsm::VehicleSpecificWaypoint v;
      v.waypoint_number = waypoint(it, "number", true);
      v.tag_type = static_cast<std::uint8_t>(it.integer("tag_type", 0, 0, 255));
      const std::string d = it.text("data", "");
      if (d.size() > 15) throw MissionFileError(it.where() + ".data: longer than 15 characters");
      v.data.assign(d);
      m.items.push_back(v);
    } else {
      throw MissionFileError(it.where() + ".type: '" + type +
                             "' is not route, position, loiter, payload, airframe or vehicle_specific");
    }
    it.finish();
  }
  top.finish();
  std::string why;
  if (!m.validate(&why)) throw MissionFileError(origin + ": invalid mission: " + why);
  return m;
}

vsm::Mission load_mission_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MissionFileError(path + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_mission_json(ss.str(), path);
}

std::string mission_to_json(const vsm::Mission& m) {
  Json items = Json::array();
  for (const auto& item : m.items) {
    Json j;
    if (const auto* r = std::get_if<vsm::AvRoute>(&item)) {
      j = {{"type", "route"}, {"initial_waypoint", r->initial_waypoint_number},
           {"route_id", std::string(r->route_id.view())}, {"route_type", vsm::to_string(r->route_type)}};
    } else if (const auto* p = std::get_if<vsm::PositionWaypoint>(&item)) {
      j = {{"type", "position"}, {"number", p->waypoint_number}};
      if (p->location_type == vsm::LocationType::Relative) {
        j["north_m"] = p->relative_y_m;
        j["east_m"] = p->relative_x_m;
      } else {
        j["latitude_deg"] = p->latitude_rad / kDeg;
        j["longitude_deg"] = p->longitude_rad / kDeg;
      }
      j["altitude_m"] = p->altitude_m;
      j["altitude_type"] = vsm::to_string(p->altitude_type);
      j["speed_m_s"] = p->speed_m_s;
      j["speed_type"] = vsm::to_string(p->speed_type);
      j["next"] = p->next_waypoint;
      j["contingency_a"] = p->contingency_waypoint_a;
      j["contingency_b"] = p->contingency_waypoint_b;
      j["arrival_time_s"] = p->arrival_time_s;
      j["turn"] = vsm::to_string(p->turn_type);
    } else if (const auto* l = std::get_if<vsm::LoiterWaypoint>(&item)) {
      j = {{"type", "loiter"}, {"number", l->waypoint_number}, {"time_s", l->loiter_time_s},
           {"loiter_type", vsm::to_string(l->loiter_type)}, {"radius_m", l->radius_m},
           {"length_m", l->length_m}, {"bearing_deg", l->bearing_rad / kDeg},
           {"direction", vsm::to_string(l->direction)}};
    } else if (const auto* pa = std::get_if<vsm::PayloadActionWaypoint>(&item)) {
      int station = 1;
      for (int k = 1; k <= 32; ++k) {
        if (pa->station.has(k)) {
          station = k;  // the file form names one station
          break;
        }
      }
      j = {{"type", "payload"}, {"number", pa->waypoint_number}, {"station", station},
           {"sensor_1_mode", pa->sensor_1_mode}, {"sensor_2_mode", pa->sensor_2_mode},
           {"sensor_output", pa->sensor_output}, {"pointing_mode", pa->sensor_pointing_mode},
           {"starepoint_latitude_deg", pa->starepoint_latitude_rad / kDeg},
           {"starepoint_longitude_deg", pa->starepoint_longitude_rad / kDeg},
           {"starepoint_altitude_m", pa->starepoint_altitude_m},
           {"altitude_type", vsm::to_string(pa->starepoint_altitude_type)},
           {"azimuth_deg", pa->payload_azimuth_rad / kDeg},
           {"elevation_deg", pa->payload_elevation_rad / kDeg},
           {"sensor_rotation_deg", pa->sensor_rotation_rad / kDeg}};
    } else if (const auto* a = std::get_if<vsm::AirframeActionWaypoint>(&item)) {
      j = {{"type", "airframe"}, {"number", a->waypoint_number}, {"function", a->function},
           {"state", a->enumerated_state}};
    } else if (const auto* v = std::get_if<vsm::VehicleSpecificWaypoint>(&item)) {
      j = {{"type", "vehicle_specific"}, {"number", v->waypoint_number}, {"tag_type", v->tag_type},
           {"data", std::string(v->data.view())}};
    } else {
      continue;
    }
    items.push_back(j);
  }
  Json root = {{"mission_id", std::string(m.mission_id.view())}, {"items", items}};
  return root.dump(2) + "\n";
}

void save_mission_file(const vsm::Mission& mission, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw MissionFileError(path + ": cannot be written");
  out << mission_to_json(mission);
  if (!out) throw MissionFileError(path + ": write failed");
}

}  // namespace avsim_vsm
