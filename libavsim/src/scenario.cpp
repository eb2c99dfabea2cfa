// Scenario files (JSON, documented in data/scenarios/README.md).
#include "avsim/scenario.hpp"
#include "avsim/terrain.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "avsim/json_text.hpp"
#include "payload_json.hpp"
#include "fdm/units.hpp"

namespace avsim {
namespace {

using json = nlohmann::json;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kEarthRadius_m = 6371008.8;

// A JSON object being read: typed getters that name the path on error, and a check that every
// key was understood.
class Obj {
 public:
  Obj(const json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail("must be an object");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " + what);
  }
  [[noreturn]] void fail_key(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": " + sub(key) + ": " + what);
  }
  std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) {
    used_.insert(key);
    return j_.contains(key) && !j_.at(key).is_null();
  }
  const json& at(const std::string& key) {
    used_.insert(key);
    if (!j_.contains(key)) fail_key(key, "is required");  // not the json library's out_of_range
    return j_.at(key);
  }
  double num(const std::string& key, double def) {
    if (!has(key)) return def;
    const json& v = j_.at(key);
    if (!v.is_number()) fail_key(key, "must be a number, not " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail_key(key, "must be finite");
    return d;
  }
  double num_range(const std::string& key, double def, double lo, double hi) {
    const double d = num(key, def);
    if (has(key) && (d < lo || d > hi)) {
      std::ostringstream s;
      s << "= " << d << " is outside [" << lo << ", " << hi << "]";
      fail_key(key, s.str());
    }
    return d;
  }
  double required_num(const std::string& key, double lo, double hi) {
    if (!has(key)) fail_key(key, "is required");
    return num_range(key, 0.0, lo, hi);
  }
  long long integer(const std::string& key, long long def, long long lo, long long hi) {
    if (!has(key)) return def;
    const json& v = j_.at(key);
    if (!v.is_number_integer()) fail_key(key, "must be an integer, not " + v.dump());
    const long long i = v.get<long long>();
    if (i < lo || i > hi) {
      fail_key(key, "= " + std::to_string(i) + " is outside [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
    }
    return i;
  }
  std::uint64_t uint64(const std::string& key, std::uint64_t def) {
    if (!has(key)) return def;
    const json& v = j_.at(key);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0)) {
      fail_key(key, "must be a non-negative integer, not " + v.dump());
    }
    return v.get<std::uint64_t>();
  }
  std::string str(const std::string& key, const std::string& def) {
    if (!has(key)) return def;
    const json& v = j_.at(key);
    if (!v.is_string()) fail_key(key, "must be a string, not " + v.dump());
    return v.get<std::string>();
  }
  bool boolean(const std::string& key, bool def) {
    if (!has(key)) return def;
    const json& v = j_.at(key);
    if (!v.is_boolean()) fail_key(key, "must be true or false, not " + v.dump());
    return v.get<bool>();
  }
  Obj obj(const std::string& key) { return Obj(at(key), sub(key), source_); }
  const json& arr(const std::string& key) {
    const json& v = at(key);
    if (!v.is_array()) fail_key(key, "must be an array");
    return v;
  }
  /// Fails on the first key not read.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) fail_key(it.key(), "unknown key");
    }
  }
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

 private:
  const json& j_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

template <typename E>
E enum_value(Obj& o, const std::string& key, E def,
             std::initializer_list<std::pair<const char*, E>> names) {
  if (!o.has(key)) return def;
  const std::string s = o.str(key, "");
  for (const auto& [n, v] : names) {
    if (s == n) return v;
  }
  std::string valid;
  for (const auto& [n, v] : names) valid += (valid.empty() ? "" : ", ") + std::string(n);
  o.fail_key(key, "unknown value '" + s + "' (valid: " + valid + ")");
}

AltitudeReference altitude_reference(Obj& o) {
  return enum_value(o, "altitude_reference", AltitudeReference::Wgs84,
                    {{"wgs84", AltitudeReference::Wgs84},
                     {"msl", AltitudeReference::Wgs84},
                     {"agl", AltitudeReference::Agl},
                     {"pressure", AltitudeReference::Pressure},
                     {"baro", AltitudeReference::Baro}});
}

SpeedType speed_type(Obj& o, SpeedType def) {
  return enum_value(o, "speed_type", def,
                    {{"tas", SpeedType::TrueAirspeed},
                     {"ias", SpeedType::IndicatedAirspeed},
                     {"ground", SpeedType::GroundSpeed}});
}

// Where a relative position (north_m/east_m) is measured from.
struct Anchor {
  double lat_rad{0.0};
  double lon_rad{0.0};
};

void position(Obj& o, const Anchor& anchor, double& lat_rad, double& lon_rad, bool required) {
  const bool abs = o.has("latitude_deg") || o.has("longitude_deg");
  const bool rel = o.has("north_m") || o.has("east_m");
  if (abs && rel) o.fail("give latitude_deg/longitude_deg or north_m/east_m, not both");
  if (abs) {
    lat_rad = o.required_num("latitude_deg", -90.0, 90.0) * kDeg;
    lon_rad = o.required_num("longitude_deg", -180.0, 180.0) * kDeg;
  } else if (rel || !required) {
    const double n = o.num_range("north_m", 0.0, -1e6, 1e6);
    const double e = o.num_range("east_m", 0.0, -1e6, 1e6);
    lat_rad = anchor.lat_rad + n / kEarthRadius_m;
    lon_rad = anchor.lon_rad + e / (kEarthRadius_m * std::cos(anchor.lat_rad));
  } else {
    o.fail("needs latitude_deg/longitude_deg or north_m/east_m");
  }
}

LoiterPattern loiter_pattern(Obj o, const Anchor& anchor, bool centre_required) {
  LoiterPattern p;
  p.type = enum_value(o, "type", LoiterType::Circular,
                      {{"circular", LoiterType::Circular},
                       {"racetrack", LoiterType::Racetrack},
                       {"figure8", LoiterType::Figure8},
                       {"hover", LoiterType::Hover}});
  position(o, anchor, p.latitude_rad, p.longitude_rad, centre_required);
  p.radius_m = o.num_range("radius_m", 0.0, 0.0, 1e5);
  p.length_m = o.num_range("length_m", 0.0, 0.0, 1e6);
  p.bearing_rad = o.num("bearing_deg", 0.0) * kDeg;
  p.direction = enum_value(o, "direction", LoiterDirection::VehicleChosen,
                           {{"clockwise", LoiterDirection::Clockwise},
                            {"counter_clockwise", LoiterDirection::CounterClockwise},
                            {"into_wind", LoiterDirection::IntoWind},
                            {"vehicle_chosen", LoiterDirection::VehicleChosen}});
  p.altitude_reference = altitude_reference(o);
  p.altitude_m = o.num_range("altitude_m", std::numeric_limits<double>::quiet_NaN(), -500.0, 30000.0);
  p.speed_type = o.has("speed_m_s") ? speed_type(o, SpeedType::TrueAirspeed) : SpeedType::None;
  p.speed_m_s = o.num_range("speed_m_s", 0.0, 0.1, 500.0);
  o.finish();
  if (const std::string e = p.validate(); !e.empty()) o.fail(e);
  return p;
}

WaypointAction waypoint_action(Obj o, const Anchor& anchor) {
  WaypointAction a;
  a.type = enum_value(o, "type", WaypointActionType::Loiter,
                      {{"loiter", WaypointActionType::Loiter},
                       {"payload", WaypointActionType::Payload},
                       {"airframe", WaypointActionType::Airframe},
                       {"vehicle_specific", WaypointActionType::VehicleSpecific}});
  if (a.type == WaypointActionType::Loiter) {
    a.loiter_time_s = o.num_range("time_s", 0.0, 0.0, 1e6);
    a.loiter_turns = o.num_range("turns", 0.0, 0.0, 1e4);
    if (o.has("pattern")) a.loiter = loiter_pattern(o.obj("pattern"), anchor, false);
  } else {
    a.target_id = static_cast<int>(o.integer("target_id", 0, 0, 65535));
    a.command = static_cast<int>(o.integer("command", 0, -2147483647, 2147483647));
    a.value = o.num("value", 0.0);
    a.text = o.str("text", "");
    if (o.has("payload")) {
      if (a.type != WaypointActionType::Payload) o.fail_key("payload", "only for actions of type payload");
      auto pos = [&](const json& j, const std::string& path, double& lat, double& lon) {
        Obj p(j, path, o.source());
        position(p, anchor, lat, lon, true);
        p.finish();
      };
      a.payload = internal::payload_command_from_json(o.at("payload"), o.source(), o.sub("payload"), pos);
      a.target_id = a.payload->station;
    }
  }
  o.finish();
  return a;
}

// "players" entry: one player, or a convoy of `count` on the same route `interval_s` apart.
void players(Obj o, const Anchor& anchor, std::vector<PlayerSetup>& out) {
  PlayerSetup p;
  p.id = o.str("id", "");
  if (p.id.empty()) o.fail_key("id", "is required (a unique, non-empty string)");
  p.identity = o.str("identity", "");
  p.side = enum_value(o, "side", Side::Unknown,
                      {{"friend", Side::Friend}, {"hostile", Side::Hostile},
                       {"neutral", Side::Neutral}, {"unknown", Side::Unknown}});
  p.kind = enum_value(o, "kind", PlayerKind::GroundVehicle,
                      {{"ground_vehicle", PlayerKind::GroundVehicle},
                       {"stationary", PlayerKind::StationaryTarget},
                       {"aircraft", PlayerKind::Aircraft}});
  if (!o.has("route")) o.fail_key("route", "is required (at least one point)");
  const json& r = o.arr("route");
  if (r.empty()) o.fail_key("route", "must hold at least one point");
  for (std::size_t i = 0; i < r.size(); ++i) {
    Obj q(r[i], o.sub("route") + "[" + std::to_string(i) + "]", o.source());
    RoutePoint pt;
    position(q, anchor, pt.latitude_rad, pt.longitude_rad, true);
    pt.altitude_m = q.num_range("altitude_m", 0.0, -500.0, 30000.0);
    q.finish();
    p.route.push_back(pt);
  }
  p.speed_m_s = o.num_range("speed_m_s", 0.0, 0.0, 400.0);
  p.start_s = o.num_range("start_s", 0.0, 0.0, 1e7);
  p.loop = o.boolean("loop", false);
  p.height_agl_m = o.num_range("height_agl_m", 0.0, 0.0, 1000.0);
  p.turn_radius_m = o.num_range("turn_radius_m", 0.0, 0.0, 10000.0);
  const int count = static_cast<int>(o.integer("count", 1, 1, 1000));
  const double interval = o.num_range("interval_s", 0.0, 0.0, 1e5);
  o.finish();
  for (int k = 0; k < count; ++k) {
    PlayerSetup c = p;
    if (count > 1) c.id = p.id + "-" + std::to_string(k + 1);
    c.start_s = p.start_s + k * interval;
    if (const std::string e = c.validate(); !e.empty()) o.fail(e);
    out.push_back(std::move(c));
  }
}

Mission mission(Obj o, const Anchor& initial, int& start_waypoint) {
  Mission m;
  Anchor origin = initial;
  if (o.has("origin")) {
    Obj g = o.obj("origin");
    position(g, initial, origin.lat_rad, origin.lon_rad, true);
    g.finish();
  }
  m.origin_latitude_rad = origin.lat_rad;
  m.origin_longitude_rad = origin.lon_rad;
  start_waypoint = static_cast<int>(o.integer("start_waypoint", 0, 0, 65535));
  const json& routes = o.arr("routes");
  if (routes.empty()) o.fail_key("routes", "must hold at least one route");
  for (std::size_t r = 0; r < routes.size(); ++r) {
    Obj ro(routes[r], o.sub("routes") + "[" + std::to_string(r) + "]", o.source());
    Route route;
    route.name = ro.str("name", "route " + std::to_string(r + 1));
    const json& wps = ro.arr("waypoints");
    for (std::size_t i = 0; i < wps.size(); ++i) {
      Obj wo(wps[i], ro.sub("waypoints") + "[" + std::to_string(i) + "]", o.source());
      Waypoint w;
      w.number = static_cast<int>(wo.integer("number", 0, 1, 65535));
      if (!wo.has("number")) wo.fail_key("number", "is required");
      if (wo.has("latitude_deg") || wo.has("longitude_deg")) {
        w.position_type = PositionType::Absolute;
        w.latitude_rad = wo.required_num("latitude_deg", -90.0, 90.0) * kDeg;
        w.longitude_rad = wo.required_num("longitude_deg", -180.0, 180.0) * kDeg;
      } else {
        w.position_type = PositionType::Relative;
        w.north_m = wo.num_range("north_m", 0.0, -1e6, 1e6);
        w.east_m = wo.num_range("east_m", 0.0, -1e6, 1e6);
      }
      w.altitude_reference = altitude_reference(wo);
      w.altitude_m = wo.num_range("altitude_m", w.altitude_m, -500.0, 30000.0);
      w.altimeter_setting_pa = wo.num_range("altimeter_setting_pa", 101325.0, 80000.0, 110000.0);
      w.speed_type = speed_type(wo, SpeedType::TrueAirspeed);
      w.speed_m_s = wo.num_range("speed_m_s", 0.0, 0.0, 500.0);
      w.turn_type = enum_value(wo, "turn", TurnType::ShortTurn,
                               {{"short_turn", TurnType::ShortTurn}, {"fly_over", TurnType::FlyOver}});
      w.acceptance_radius_m = wo.num_range("acceptance_radius_m", 0.0, 0.0, 1e5);
      w.next_waypoint = static_cast<int>(wo.integer("next", 0, 0, 65535));
      w.contingency_waypoint_a = static_cast<int>(wo.integer("contingency_a", 0, 0, 65535));
      w.contingency_waypoint_b = static_cast<int>(wo.integer("contingency_b", 0, 0, 65535));
      if (wo.has("actions")) {
        const json& acts = wo.arr("actions");
        for (std::size_t k = 0; k < acts.size(); ++k) {
          w.actions.push_back(waypoint_action(
              Obj(acts[k], wo.sub("actions") + "[" + std::to_string(k) + "]", o.source()), origin));
        }
      }
      wo.finish();
      route.waypoints.push_back(std::move(w));
    }
    ro.finish();
    m.routes.push_back(std::move(route));
  }
  o.finish();
  if (const std::string e = m.validate(); !e.empty()) o.fail(e);
  return m;
}

ScheduledFailure failure(Obj o) {
  ScheduledFailure f;
  const std::string kind = o.str("kind", "");
  if (kind.empty()) o.fail_key("kind", "is required");
  const auto k = failure_kind_from_string(kind);
  if (!k) {
    o.fail_key("kind", "unknown failure kind '" + kind +
                           "' (valid: engine_stop, engine_derate, gps_loss, ins_failure, "
                           "air_data_failure, link_loss, electrical_failure, subsystem_fault)");
  }
  f.kind = *k;
  if (!o.has("at_s")) o.fail_key("at_s", "is required");
  f.start_s = o.num_range("at_s", 0.0, 0.0, 1e9);
  f.end_s = o.has("until_s") ? o.num_range("until_s", kPermanent, 0.0, 1e9) : kPermanent;
  f.engine = static_cast<int>(o.integer("engine", -1, -1, 64));
  if (o.has("subsystem")) {
    const std::string s = o.str("subsystem", "");
    const auto sub = subsystem_from_string(s);
    if (!sub) o.fail_key("subsystem", "unknown subsystem '" + s + "'");
    f.subsystem = *sub;
  }
  if (o.has("state")) {
    const std::string s = o.str("state", "");
    const auto st = health_state_from_string(s);
    if (!st) o.fail_key("state", "unknown health state '" + s + "'");
    f.state = *st;
  }
  f.text = o.str("text", "");
  if (o.has("throttle_limit")) f.throttle_limit = o.num_range("throttle_limit", 0.5, 0.0, 0.999);
  o.finish();
  if (const std::string e = f.validate(); !e.empty()) o.fail(e);
  return f;
}

RandomFailureOptions random_failures(Obj o) {
  RandomFailureOptions r;
  r.rate_per_hour = o.num_range("rate_per_hour", 0.0, 0.0, 3600.0);
  r.mean_duration_s = o.num_range("mean_duration_s", r.mean_duration_s, 0.001, 1e7);
  if (o.has("kinds")) {
    r.kinds.clear();
    const json& ks = o.arr("kinds");
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const auto k = ks[i].is_string() ? failure_kind_from_string(ks[i].get<std::string>())
                                       : std::nullopt;
      if (!k) o.fail_key("kinds[" + std::to_string(i) + "]", "unknown failure kind " + ks[i].dump());
      r.kinds.push_back(*k);
    }
  }
  o.finish();
  if (const std::string e = r.validate(); !e.empty()) o.fail(e);
  return r;
}

SensorOptions sensors(Obj o) {
  SensorOptions s;
  s.enabled = o.boolean("enabled", s.enabled);
#define AVSIM_SENSOR_SLOT(name) s.name = o.num(#name, s.name)
  AVSIM_SENSOR_SLOT(gps_position_noise_m);
  AVSIM_SENSOR_SLOT(gps_altitude_noise_m);
  AVSIM_SENSOR_SLOT(gps_bias_sigma_m);
  AVSIM_SENSOR_SLOT(gps_bias_time_constant_s);
  AVSIM_SENSOR_SLOT(gps_velocity_noise_m_s);
  AVSIM_SENSOR_SLOT(ins_accel_bias_m_s2);
  AVSIM_SENSOR_SLOT(ins_velocity_random_walk_m_s_sqrt_s);
  AVSIM_SENSOR_SLOT(attitude_noise_rad);
  AVSIM_SENSOR_SLOT(heading_bias_rad);
  AVSIM_SENSOR_SLOT(gyro_noise_rad_s);
  AVSIM_SENSOR_SLOT(gyro_bias_rad_s);
  AVSIM_SENSOR_SLOT(accel_noise_m_s2);
  AVSIM_SENSOR_SLOT(failed_ins_attitude_noise_rad);
  AVSIM_SENSOR_SLOT(failed_ins_rate_noise_rad_s);
  AVSIM_SENSOR_SLOT(airspeed_noise_m_s);
  AVSIM_SENSOR_SLOT(airspeed_bias_m_s);
  AVSIM_SENSOR_SLOT(baro_altitude_noise_m);
  AVSIM_SENSOR_SLOT(baro_altitude_bias_m);
#undef AVSIM_SENSOR_SLOT
  o.finish();
  if (const std::string e = s.validate(); !e.empty()) o.fail(e);
  return s;
}

// Shallow merge: keys of `over` replace those of `base`.
json merged(const json& base, const json& over) {
  json out = base;
  for (auto it = over.begin(); it != over.end(); ++it) out[it.key()] = it.value();
  return out;
}

struct Loader {
  std::string source;
  std::filesystem::path data_dir;
  std::map<std::string, std::shared_ptr<const fdm::AircraftDefinition>> aircraft;
  std::map<std::string, VehicleConfig> configs;
  std::shared_ptr<Terrain> terrain;  // the scenario's "terrain" (null: none given)

  std::shared_ptr<const fdm::AircraftDefinition> load_aircraft(const std::string& name) {
    auto it = aircraft.find(name);
    if (it != aircraft.end()) return it->second;
    fdm::LoadOptions lo;
    lo.warn_unknown_elements = false;
    auto def = fdm::AircraftDefinition::load(data_dir, name, lo);
    aircraft.emplace(name, def);
    return def;
  }
  VehicleConfig load_config(const std::filesystem::path& file) {
    const std::string key = file.string();
    auto it = configs.find(key);
    if (it != configs.end()) return it->second;
    VehicleConfig c = load_vehicle_config(file);
    configs.emplace(key, c);
    return c;
  }

  void vehicle(const json& j, const std::string& path, std::vector<VehicleSetup>& out) {
    Obj o(j, path, source);
    const std::string id = o.str("id", "");
    if (id.empty()) o.fail_key("id", "is required (a unique, non-empty string)");
    const int count = static_cast<int>(o.integer("count", 1, 1, 100000));
    double sp_n = 0.0, sp_e = 0.0, sp_h = 0.0;
    if (o.has("spacing")) {
      Obj s = o.obj("spacing");
      sp_n = s.num_range("north_m", 0.0, -1e5, 1e5);
      sp_e = s.num_range("east_m", 0.0, -1e5, 1e5);
      sp_h = s.num_range("altitude_m", 0.0, -1e4, 1e4);
      s.finish();
    }

    VehicleSetup base;
    const std::string ac = o.str("aircraft", "tactical_uav");
    // an aircraft is a folder name under <data>/aircraft: no path may leave the data root
    if (ac.empty() || ac.find_first_of("/\\") != std::string::npos || ac == "." || ac == "..") {
      o.fail_key("aircraft", "'" + ac + "' is not an aircraft name (a folder of " + (data_dir / "aircraft").string() +
                                 "; no path separators)");
    }
    try {
      base.aircraft = load_aircraft(ac);
    } catch (const std::exception& e) {
      o.fail_key("aircraft", "cannot load '" + ac + "' from " + data_dir.string() + ": " + e.what());
    }
    std::filesystem::path cfg_file = o.has("config")
                                         ? data_dir / o.str("config", "")
                                         : data_dir / "vehicles" / (ac + ".json");
    if (o.has("config") || std::filesystem::exists(cfg_file)) {
      try {
        base.config = load_config(cfg_file);
      } catch (const std::exception& e) {
        o.fail_key("config", e.what());
      }
    }
    base.config.name = id;
    base.config.envelope.max_sink_rate_m_s = o.num_range(
        "max_sink_rate_m_s", base.config.envelope.max_sink_rate_m_s, 0.5, 100.0);

    // Initial state.
    Anchor start;
    if (o.has("init_file")) {
      const std::string f = o.str("init_file", "");
      try {
        base.initial = fdm::load_initial_conditions(base.aircraft->aircraft_dir() / f);
      } catch (const std::exception& e) {
        o.fail_key("init_file", e.what());
      }
      // Vehicles are placed and spaced by latitude, longitude and altitude, which an ECEF position
      // or a radius (version-2 init files) would silently override.
      if (base.initial.position_ecef_m || base.initial.radius_m) {
        o.fail_key("init_file", "an init file with an x/y/z position or a radius is not supported for vehicles; give "
                                "latitude, longitude and an altitude");
      }
      if (o.has("initial")) o.fail("give init_file or initial, not both");
    } else if (o.has("initial") || !o.has("parked")) {
      if (!o.has("initial")) o.fail_key("initial", "is required (or init_file, or parked on a runway)");
      Obj in = o.obj("initial");
      base.initial.latitude_geod_rad = in.required_num("latitude_deg", -90.0, 90.0) * kDeg;
      base.initial.longitude_rad = in.required_num("longitude_deg", -180.0, 180.0) * kDeg;
      base.initial.altitude_msl_m = in.required_num("altitude_m", -500.0, 30000.0);
      base.initial.true_airspeed_m_s = o.has("parked") ? in.num_range("airspeed_m_s", 0.0, 0.0, 0.0)
                                                       : in.required_num("airspeed_m_s", 1.0, 500.0);
      base.initial.psi_rad = in.num_range("heading_deg", 0.0, -360.0, 360.0) * kDeg;
      base.initial.terrain_elevation_m = in.num_range("terrain_elevation_m", 0.0, -500.0, 9000.0);
      base.initial.gamma_rad = 0.0;
      base.initial.running_engines = {-1};
      in.finish();
    }
    if (o.has("parked")) {
      // On the ground: at a runway's threshold (heading along it, on its elevation), or where
      // "initial" puts it (its altitude is then the ground elevation).
      Obj pk = o.obj("parked");
      const double agl = pk.num_range("agl_m", 0.5, 0.0, 10.0);
      base.parked = true;
      base.power_up_s = pk.num_range("power_up_s", base.power_up_s, 0.0, 600.0);
      base.idle_throttle = pk.num_range("idle_throttle", base.idle_throttle, 0.0, 1.0);
      if (pk.has("engine_start_s")) base.engine_start_s = pk.num_range("engine_start_s", 0.0, 0.0, 1e6);
      if (pk.has("launch_s")) {
        base.launch_s = pk.num_range("launch_s", 0.0, 0.0, 1e6);
        if (!(base.launch_s > base.engine_start_s)) {
          pk.fail_key("launch_s", "must come after engine_start_s (the engine must run for a launch)");
        }
      }
      if (pk.has("launch_waypoint")) {
        base.launch_waypoint = static_cast<int>(pk.num_range("launch_waypoint", -1.0, -1.0, 65535.0));
      }
      double ground = base.initial.altitude_msl_m.value_or(base.initial.terrain_elevation_m);
      if (!pk.has("runway") && !o.has("initial") && !o.has("init_file")) {
        pk.fail_key("runway", "is required when the vehicle has no initial position");
      }
      if (pk.has("runway")) {
        const std::string name = pk.str("runway", "");
        const Runway* r = terrain ? terrain->find_runway(name) : nullptr;
        if (r == nullptr) {
          pk.fail_key("runway", "'" + name + "' is not a runway of the scenario's terrain.runways");
        }
        base.initial.latitude_geod_rad = r->threshold_latitude_rad;
        base.initial.longitude_rad = r->threshold_longitude_rad;
        base.initial.psi_rad = r->heading_rad;
        ground = r->elevation_m;
        base.launch_runway = name;
      }
      pk.finish();
      base.initial.terrain_elevation_m = ground;
      base.initial.altitude_msl_m.reset();
      base.initial.altitude_agl_m = agl;
      base.initial.true_airspeed_m_s.reset();
      base.initial.calibrated_airspeed_m_s.reset();
      base.initial.mach.reset();
      base.initial.velocity_body_m_s.reset();
      base.initial.velocity_ned_m_s = Eigen::Vector3d::Zero();
      base.initial.gamma_rad.reset();
      base.initial.alpha_rad.reset();
      base.initial.theta_rad = base.initial.phi_rad = 0.0;
      base.initial.running_engines.clear();
    }
    base.terrain = terrain;
    start.lat_rad = base.initial.latitude_geod_rad;
    start.lon_rad = base.initial.longitude_rad;

    const json* mission_j = o.has("mission") ? &o.at("mission") : nullptr;
    const json* loiter_j = o.has("loiter") ? &o.at("loiter") : nullptr;
    const json* fd_j = o.has("flight_director") ? &o.at("flight_director") : nullptr;
    if ((mission_j != nullptr) + (loiter_j != nullptr) + (fd_j != nullptr) > 1) {
      o.fail("give at most one of mission, loiter and flight_director");
    }
    if (o.has("failures")) {
      const json& fs = o.arr("failures");
      for (std::size_t i = 0; i < fs.size(); ++i) {
        base.failures.push_back(
            failure(Obj(fs[i], o.sub("failures") + "[" + std::to_string(i) + "]", source)));
        if (base.failures.back().engine >= base.aircraft->engine_count()) {
          o.fail_key("failures[" + std::to_string(i) + "].engine",
                     "engine " + std::to_string(base.failures.back().engine) +
                         " does not exist (the aircraft has " +
                         std::to_string(base.aircraft->engine_count()) + ")");
        }
      }
    }
    if (o.has("random_failures")) base.random_failures = random_failures(o.obj("random_failures"));
    if (o.has("sensors")) base.sensors = sensors(o.obj("sensors"));
    base.link_loss_action = enum_value(o, "link_loss", LinkLossAction::ReturnHome,
                                       {{"return_home", LinkLossAction::ReturnHome},
                                        {"continue", LinkLossAction::Continue}});
    if (o.has("land")) {
      // Landing on a runway of the terrain: at a time, or when the route ends.
      Obj ld = o.obj("land");
      const std::string name = ld.str("runway", "");
      if (terrain == nullptr || terrain->find_runway(name) == nullptr) {
        ld.fail_key("runway", "'" + name + "' is not a runway of the scenario's terrain.runways");
      }
      base.land_runway = name;
      base.land_at_s = ld.num_range("at_s", base.land_at_s, 0.0, 1e7);
      ld.finish();
    }
    base.glide_on_engine_failure = o.boolean("glide_on_engine_failure", true);
    base.best_glide_speed_eas_m_s =
        o.num_range("best_glide_speed_eas_m_s", base.best_glide_speed_eas_m_s, 1.0, 500.0);
    base.battery_capacity_wh = o.num_range("battery_capacity_wh", 0.0, 0.0, 1e7);
    base.battery_efficiency = o.num_range("battery_efficiency", 0.8, 0.01, 1.0);
    if (o.has("stores")) {
      const json& st = o.arr("stores");
      for (std::size_t i = 0; i < st.size(); ++i) {
        Obj so(st[i], o.sub("stores") + "[" + std::to_string(i) + "]", source);
        StoreStation station;
        station.station = static_cast<int>(so.integer("station", 1, 1, 255));
        station.count = static_cast<int>(so.integer("count", 1, 0, 1000));
        const std::string name = so.str("aircraft", "practice_bomb");
        if (name.empty() || name.find_first_of("/\\") != std::string::npos || name == "." || name == "..") {
          so.fail_key("aircraft", "'" + name + "' is not an aircraft name (no path separators)");
        }
        try {
          station.store = load_aircraft(name);
        } catch (const std::exception& e) {
          so.fail_key("aircraft", "cannot load '" + name + "' from " + data_dir.string() + ": " + e.what());
        }
        so.finish();
        base.stores.push_back(station);
      }
    }
    if (o.has("follow")) {
      Obj fo = o.obj("follow");
      FollowSetup f;
      f.leader = fo.str("leader", "");
      if (f.leader.empty()) fo.fail_key("leader", "is required (the id of the vehicle to follow)");
      f.offset.behind_m = fo.num_range("behind_m", f.offset.behind_m, -5000.0, 5000.0);
      f.offset.right_m = fo.num_range("right_m", f.offset.right_m, -5000.0, 5000.0);
      f.offset.above_m = fo.num_range("above_m", f.offset.above_m, -2000.0, 2000.0);
      if (const std::string e = f.offset.validate(); !e.empty()) fo.fail(e);
      fo.finish();
      base.follow = f;
    }
    bool home_given = false;
    Anchor home;
    if (o.has("home")) {
      Obj h = o.obj("home");
      position(h, start, home.lat_rad, home.lon_rad, true);
      h.finish();
      home_given = true;
    }

    for (int k = 0; k < count; ++k) {
      VehicleSetup v = base;
      v.id = count == 1 ? id : id + "-" + std::to_string(k + 1);
      v.config.name = v.id;
      // Offset of copy k: position, mission origin and loiter centre shift together.
      const double dn = k * sp_n, de = k * sp_e;
      Anchor a;
      a.lat_rad = start.lat_rad + dn / kEarthRadius_m;
      a.lon_rad = start.lon_rad + de / (kEarthRadius_m * std::cos(start.lat_rad));
      v.initial.latitude_geod_rad = a.lat_rad;
      v.initial.longitude_rad = a.lon_rad;
      if (v.initial.altitude_msl_m) *v.initial.altitude_msl_m += k * sp_h;
      if (mission_j) {
        v.mission = mission(Obj(*mission_j, o.sub("mission"), source), a, v.start_waypoint);
        for (auto& r : v.mission->routes) {
          for (auto& w : r.waypoints) {
            if (std::isfinite(w.altitude_m)) w.altitude_m += k * sp_h;
          }
        }
      } else if (loiter_j) {
        v.loiter = loiter_pattern(Obj(*loiter_j, o.sub("loiter"), source), a, false);
        if (std::isfinite(v.loiter->altitude_m)) v.loiter->altitude_m += k * sp_h;
      } else if (fd_j) {
        Obj f(*fd_j, o.sub("flight_director"), source);
        FlightDirectorCommand c;
        if (f.has("altitude_m")) {
          c.altitude_type = AltitudeCommandType::Altitude;
          c.altitude_reference = altitude_reference(f);
          c.altitude_m = f.num_range("altitude_m", 0.0, -500.0, 30000.0) + k * sp_h;
        }
        if (f.has("heading_deg")) {
          c.heading_type = HeadingCommandType::Heading;
          c.heading_rad = f.num("heading_deg", 0.0) * kDeg;
        } else if (f.has("course_deg")) {
          c.heading_type = HeadingCommandType::Course;
          c.course_rad = f.num("course_deg", 0.0) * kDeg;
        }
        if (f.has("speed_m_s")) {
          c.speed_type = speed_type(f, SpeedType::TrueAirspeed);
          c.speed_m_s = f.num_range("speed_m_s", 0.0, 0.1, 500.0);
        }
        f.finish();
        if (const std::string e = c.validate(); !e.empty()) f.fail(e);
        v.flight_director = c;
      }
      if (home_given) {
        v.home_latitude_rad = home.lat_rad + dn / kEarthRadius_m;
        v.home_longitude_rad = home.lon_rad + de / (kEarthRadius_m * std::cos(start.lat_rad));
      }
      out.push_back(std::move(v));
    }
    o.finish();
  }
};

Scenario parse_impl(const json& doc, const std::string& source, std::filesystem::path data_dir,
                    const std::filesystem::path& base_dir, bool data_dir_given) {
  Obj top(doc, "", source);
  Scenario s;
  s.name = top.str("name", s.name);
  s.description = top.str("description", "");
  const std::string dd = top.str("data_dir", "..");
  if (!data_dir_given) data_dir = base_dir / dd;
  s.data_dir = data_dir.lexically_normal();
  s.end_s = top.num_range("end_s", s.end_s, 0.0, 1e7);
  s.world.seed = top.uint64("seed", 1);
  s.world.step_s = top.num_range("step_s", s.world.step_s, 1e-4, 1.0);
  if (top.has("wind")) {
    Obj w = top.obj("wind");
    s.world.wind_from_rad = w.num_range("from_deg", 0.0, -360.0, 360.0) * kDeg;
    s.world.wind_speed_m_s = w.num_range("speed_m_s", 0.0, 0.0, 100.0);
    if (w.has("turbulence")) {
      s.world.turbulence = enum_value(w, "turbulence", fdm::TurbulenceSeverity::None,
                                      {{"none", fdm::TurbulenceSeverity::None},
                                       {"light", fdm::TurbulenceSeverity::Light},
                                       {"moderate", fdm::TurbulenceSeverity::Moderate},
                                       {"severe", fdm::TurbulenceSeverity::Severe}});
    }
    w.finish();
  }
  json defaults = json::object();
  if (top.has("defaults")) {
    defaults = top.at("defaults");
    if (!defaults.is_object()) top.fail_key("defaults", "must be an object");
  }
  if (!top.has("vehicles")) top.fail_key("vehicles", "is required");
  const json& vs = top.arr("vehicles");
  if (vs.empty()) top.fail_key("vehicles", "must hold at least one vehicle");
  Loader loader{source, s.data_dir, {}, {}, {}};
  if (top.has("terrain")) {
    Obj t = top.obj("terrain");
    TerrainOptions to;
    to.elevation_m = t.num_range("elevation_m", 0.0, -500.0, 9000.0);
    to.offset_m = t.num_range("offset_m", 0.0, -200.0, 200.0);
    if (t.has("file")) to.elevation_file = s.data_dir / t.str("file", "");
    try {
      loader.terrain = std::make_shared<Terrain>(Terrain::load(to));
    } catch (const std::exception& e) {
      t.fail_key(t.has("file") ? "file" : "elevation_m", e.what());
    }
    if (t.has("runways")) {
      try {
        for (const Runway& r : load_runways(s.data_dir / t.str("runways", ""))) {
          loader.terrain->add_runway(r);
        }
      } catch (const std::exception& e) {
        t.fail_key("runways", e.what());
      }
    }
    t.finish();
  }
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string path = "vehicles[" + std::to_string(i) + "]";
    if (!vs[i].is_object()) throw Error(source + ": " + path + ": must be an object");
    loader.vehicle(merged(defaults, vs[i]), path, s.vehicles);
  }
  s.terrain = loader.terrain;
  if (top.has("players")) {
    // Relative positions (north_m/east_m) are measured from the first vehicle's start.
    Anchor a{s.vehicles.front().initial.latitude_geod_rad, s.vehicles.front().initial.longitude_rad};
    const json& ps = top.arr("players");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      players(Obj(ps[i], "players[" + std::to_string(i) + "]", source), a, s.players);
    }
  }
  top.finish();
  std::set<std::string> ids;
  for (const auto& v : s.vehicles) {
    if (!ids.insert(v.id).second) throw Error(source + ": vehicle id '" + v.id + "' is used twice");
  }
  for (const auto& p : s.players) {
    if (!ids.insert(p.id).second) {
      throw Error(source + ": player id '" + p.id + "' is used twice (by a vehicle or a player)");
    }
  }
  return s;
}

json parse_json(std::string_view text, const std::string& source) {
  check_json_text(text, source);  // duplicate keys, binary files, numbers out of range
  try {
    return json::parse(text.begin(), text.end(), nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    throw Error(source + ": JSON parse error: " + e.what());
  }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const std::filesystem::path& data_dir) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open the scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string source = file.string();
  const json doc = parse_json(text, source);
  Scenario s = parse_impl(doc, source, data_dir, file.parent_path().empty() ? "." : file.parent_path(),
                          !data_dir.empty());
  if (s.name.empty()) s.name = file.stem().string();
  s.file = file;
  return s;
}

Scenario parse_scenario(std::string_view text, std::string_view source,
                        const std::filesystem::path& data_dir) {
  const std::string src(source);
  if (data_dir.empty()) throw Error(src + ": parse_scenario needs a data_dir");
  const json doc = parse_json(text, src);
  return parse_impl(doc, src, data_dir, data_dir, true);
}

World build_world(const Scenario& scenario) {
  World w(scenario.world);
  w.set_player_terrain(scenario.terrain);
  for (const auto& v : scenario.vehicles) w.add_vehicle(v);
  for (const auto& v : scenario.vehicles) {
    if (!v.follow) continue;
    if (w.command_follow(v.id, v.follow->leader, v.follow->offset) != CommandResult::Accepted)
      throw Error("scenario '" + scenario.name + "': vehicle '" + v.id + "': " + w.last_follow_error());
  }
  for (const auto& p : scenario.players) w.add_player(p);
  return w;
}

}  // namespace avsim
