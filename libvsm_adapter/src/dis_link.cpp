// DIS for a World: options from JSON, flight-model state to DIS kinematics, the link.
#include "avsim_vsm/dis_link.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "avsim/json_text.hpp"
#include "json_fields.hpp"
#include "dis/geodesy.hpp"

namespace avsim_vsm {
namespace {

using json_fields::fail;
using json_fields::get_bool;
using json_fields::Json;

double get_positive(const Json& j, const std::string& where) {
  const double v = json_fields::get_number(j, where);
  if (!(v > 0.0) || !std::isfinite(v)) fail(where, j.dump() + " is not a number > 0");
  return v;
}

long get_int(const Json& j, const std::string& where, long lo, long hi) {
  if (!j.is_number_integer()) fail(where, "not an integer");
  const long v = j.get<long>();
  if (v < lo || v > hi)
    fail(where, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string get_text(const Json& j, const std::string& where) {
  if (!j.is_string()) fail(where, "not a string");
  return j.get<std::string>();
}

dis::EntityType get_type(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 7)
    fail(where, "not an array of 7 integers [kind, domain, country, category, subcategory, specific, extra]");
  auto b = [&](std::size_t i, long hi) {
    return get_int(j[i], where + "[" + std::to_string(i) + "]", 0, hi);
  };
  dis::EntityType t;
  t.kind = static_cast<std::uint8_t>(b(0, 255));
  t.domain = static_cast<std::uint8_t>(b(1, 255));
  t.country = static_cast<std::uint16_t>(b(2, 65535));
  t.category = static_cast<std::uint8_t>(b(3, 255));
  t.subcategory = static_cast<std::uint8_t>(b(4, 255));
  t.specific = static_cast<std::uint8_t>(b(5, 255));
  t.extra = static_cast<std::uint8_t>(b(6, 255));
  return t;
}

dis::ForceId get_force(const Json& j, const std::string& where) {
  const std::string f = get_text(j, where);
  if (f == "Other") return dis::ForceId::Other;
  if (f == "Friendly") return dis::ForceId::Friendly;
  if (f == "Opposing") return dis::ForceId::Opposing;
  if (f == "Neutral") return dis::ForceId::Neutral;
  fail(where, "'" + f + "' is not Friendly, Opposing, Neutral or Other");
}

dis::DrAlgorithm get_algorithm(const Json& j, const std::string& where) {
  if (j.is_number_integer()) return static_cast<dis::DrAlgorithm>(get_int(j, where, 1, 9));
  const std::string a = get_text(j, where);
  static const std::map<std::string, dis::DrAlgorithm> names = {
      {"Static", dis::DrAlgorithm::Static}, {"FPW", dis::DrAlgorithm::FPW},
      {"RPW", dis::DrAlgorithm::RPW},       {"RVW", dis::DrAlgorithm::RVW},
      {"FVW", dis::DrAlgorithm::FVW},       {"FPB", dis::DrAlgorithm::FPB},
      {"RPB", dis::DrAlgorithm::RPB},       {"RVB", dis::DrAlgorithm::RVB},
      {"FVB", dis::DrAlgorithm::FVB}};
  const auto it = names.find(a);
  if (it == names.end()) fail(where, "'" + a + "' is not a dead-reckoning algorithm (FPW, RPW, RVW, FVW, FPB, RPB, RVB, FVB, Static or 1..9)");
  return it->second;
}

constexpr double kGravity_m_s2 = 9.80665;

}  // namespace

DisOptions parse_dis_options(const std::string& json_text, const std::string& origin,
                             const DisOptions& base) {
  avsim::check_json_text(json_text, origin);
  Json root;
  try {
    root = Json::parse(json_text, nullptr, true, true);
  } catch (const std::exception& e) {
    fail(origin, std::string("JSON parse error: ") + e.what());
  }
  if (!root.is_object()) fail(origin, "not a JSON object");
  DisOptions o = base;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string& k = it.key();
    const std::string where = origin + "." + k;
    const Json& x = it.value();
    if (k == "address") {
      try {
        o.address = dis::Endpoint::parse(get_text(x, where));
      } catch (const std::invalid_argument& e) {
        fail(where, e.what());
      }
    } else if (k == "broadcast") {
      o.broadcast = get_bool(x, where);
    } else if (k == "exercise_id") {
      o.exercise_id = static_cast<std::uint8_t>(get_int(x, where, 1, 255));
    } else if (k == "site") {
      o.site = static_cast<std::uint16_t>(get_int(x, where, 1, 65534));
    } else if (k == "application") {
      o.application = static_cast<std::uint16_t>(get_int(x, where, 1, 65534));
    } else if (k == "algorithm") {
      o.algorithm = get_algorithm(x, where);
    } else if (k == "position_threshold_m") {
      o.thresholds.position_m = get_positive(x, where);
    } else if (k == "orientation_threshold_deg") {
      o.thresholds.orientation_deg = get_positive(x, where);
    } else if (k == "heartbeat_s") {
      o.thresholds.heartbeat_s = get_positive(x, where);
    } else if (k == "entity_type") {
      o.entity_type = get_type(x, where);
    } else if (k == "force") {
      o.force = get_force(x, where);
    } else if (k == "listen") {
      o.listen = get_bool(x, where);
    } else if (k == "listen_address") {
      o.listen_address = get_text(x, where);
      if (o.listen_address.empty()) fail(where, "empty address");
    } else if (k == "listen_port") {
      o.listen_port = static_cast<int>(get_int(x, where, 0, 65535));
    } else if (k == "players") {
      o.players = get_bool(x, where);
    } else if (k == "fire_detonation") {
      o.fire_detonation = get_bool(x, where);
    } else if (k == "munition_type") {
      o.munition.munition = get_type(x, where);
    } else if (k == "warhead") {
      o.munition.warhead = static_cast<std::uint16_t>(get_int(x, where, 0, 65535));
    } else if (k == "fuse") {
      o.munition.fuse = static_cast<std::uint16_t>(get_int(x, where, 0, 65535));
    } else if (k == "timeout_s") {
      o.timeout_s = get_positive(x, where);
    } else if (k == "vehicles") {
      if (!x.is_object()) fail(where, "not an object of vehicle id -> {entity, entity_type, marking, force}");
      for (auto v = x.begin(); v != x.end(); ++v) {
        const std::string vw = where + "." + v.key();
        if (!v.value().is_object()) fail(vw, "not an object");
        DisVehicleEntity e;
        e.vehicle_id = v.key();
        for (auto f = v.value().begin(); f != v.value().end(); ++f) {
          const std::string fw = vw + "." + f.key();
          if (f.key() == "entity") {
            e.entity = static_cast<int>(get_int(f.value(), fw, 1, 65534));
          } else if (f.key() == "entity_type") {
            e.type = get_type(f.value(), fw);
          } else if (f.key() == "marking") {
            e.marking = get_text(f.value(), fw);
            if (e.marking->size() > 11) fail(fw, "'" + *e.marking + "' is longer than 11 characters");
          } else if (f.key() == "force") {
            e.force = get_force(f.value(), fw);
          } else {
            fail(fw, "unknown key");
          }
        }
        o.vehicles.push_back(e);
      }
    } else {
      fail(where, "unknown key");
    }
  }
  return o;
}

dis::KinematicState dis_kinematics(const fdm::ModelState& s) {
  const double lat = s.latitude_geod_rad, lon = s.longitude_rad;
  dis::KinematicState k;
  k.position_m = dis::geodetic_to_ecef({lat, lon, s.altitude_msl_m});
  k.velocity_m_s = dis::ned_to_ecef(
      lat, lon, {s.velocity_ned_m_s.x(), s.velocity_ned_m_s.y(), s.velocity_ned_m_s.z()});
  const Eigen::Vector3d a_ned =
      s.q_ned_from_body * s.accel_body_m_s2 + Eigen::Vector3d(0.0, 0.0, kGravity_m_s2);
  k.acceleration_m_s2 = dis::ned_to_ecef(lat, lon, {a_ned.x(), a_ned.y(), a_ned.z()});
  k.orientation_rad = dis::dis_orientation_from_ned(lat, lon, {s.psi_rad, s.theta_rad, s.phi_rad});
  k.angular_velocity_rad_s = {s.body_rates_rad_s.x(), s.body_rates_rad_s.y(), s.body_rates_rad_s.z()};
  return k;
}

DisLink::DisLink(const DisOptions& o, avsim::World& world) : world_(world) {
  dis::Publisher::Config pc;
  pc.to = o.address;
  pc.broadcast = o.broadcast;
  pc.exercise_id = o.exercise_id;
  pc.site = o.site;
  pc.application = o.application;
  pc.algorithm = o.algorithm;
  pc.thresholds = o.thresholds;
  publisher_ = std::make_unique<dis::Publisher>(pc);
  std::set<int> used;
  for (const auto& e : o.vehicles) {
    bool found = false;
    for (std::size_t i = 0; i < world.size(); ++i) found = found || world.vehicle(i).id() == e.vehicle_id;
    if (!found) throw std::runtime_error("dis.vehicles." + e.vehicle_id + ": no vehicle with this id");
  }
  for (std::size_t i = 0; i < world.size(); ++i) {
    const std::string& id = world.vehicle(i).id();
    DisVehicleEntity e;
    for (const auto& c : o.vehicles)
      if (c.vehicle_id == id) e = c;
    int number = e.entity > 0 ? e.entity : static_cast<int>(i) + 1;
    if (used.count(number) != 0)
      throw std::runtime_error("dis.vehicles." + id + ": entity number " + std::to_string(number) +
                               " used twice");
    used.insert(number);
    publisher_->add_entity(static_cast<std::uint16_t>(number), e.type.value_or(o.entity_type),
                           e.marking.value_or(id.substr(0, 11)), e.force.value_or(o.force));
  }
  if (o.listen) {
    dis::Listener::Config lc;
    lc.port = static_cast<std::uint16_t>(o.listen_port >= 0 ? o.listen_port : o.address.port);
    lc.bind_address = o.listen_address;
    lc.exercise_id = o.exercise_id;
    lc.own_site = o.site;
    lc.own_application = o.application;
    lc.timeout_s = o.timeout_s;
    listener_ = std::make_unique<dis::Listener>(lc);
    players_enabled_ = o.players;
  }
  if (o.fire_detonation) {
    munition_ = o.munition;
    for (std::size_t i = 0; i < world.size(); ++i)
      for (const avsim::StoreStation& st : world.vehicle(i).setup().stores)
        racks_.push_back({i, st.station, world.stores_remaining(world.vehicle(i).id(), st.station), {}});
    impacts_seen_ = world.store_impacts().size();
  }
}

void DisLink::update_stores() {
  const double t = world_.time_s();
  // a station with fewer stores than last time has released them: a Fire PDU each, from the
  // carrier's state now (the release was within the last step)
  for (Rack& r : racks_) {
    const auto& v = world_.vehicle(r.vehicle);
    const int now = world_.stores_remaining(v.id(), r.station);
    for (; r.remaining > now; --r.remaining) {
      const dis::KinematicState k = dis_kinematics(v.vehicle().truth());
      dis::FirePdu f;
      f.location_m = k.position_m;
      f.velocity_m_s = {static_cast<float>(k.velocity_m_s.x), static_cast<float>(k.velocity_m_s.y),
                        static_cast<float>(k.velocity_m_s.z)};
      f.descriptor = munition_;
      r.events.push_back(publisher_->fire(r.vehicle, t, f));
    }
    r.remaining = now;
  }
  // each new impact: a Detonation PDU with its release's event, at the impact point, with the
  // impact velocity along the ground track from the release point
  const auto& impacts = world_.store_impacts();
  for (; impacts_seen_ < impacts.size(); ++impacts_seen_) {
    const avsim::StoreImpact& imp = impacts[impacts_seen_];
    auto rack = std::find_if(racks_.begin(), racks_.end(), [&](const Rack& r) {
      return world_.vehicle(r.vehicle).id() == imp.vehicle && r.station == imp.station;
    });
    if (rack == racks_.end()) continue;
    dis::DetonationPdu d;
    if (!rack->events.empty()) {
      d.event = rack->events.front();
      rack->events.pop_front();
    }
    d.location_m = dis::geodetic_to_ecef({imp.latitude_rad, imp.longitude_rad, imp.altitude_msl_m});
    const dis::Vec3d release_m = dis::geodetic_to_ecef(
        {imp.release_latitude_rad, imp.release_longitude_rad, imp.release_altitude_msl_m});
    const dis::Vec3d track = dis::ecef_to_ned(imp.latitude_rad, imp.longitude_rad,
                                              {d.location_m.x - release_m.x, d.location_m.y - release_m.y,
                                               d.location_m.z - release_m.z});
    const double course = std::atan2(track.y, track.x);
    const double horizontal = imp.impact_speed_m_s * std::cos(imp.impact_angle_rad);
    const dis::Vec3d v = dis::ned_to_ecef(imp.latitude_rad, imp.longitude_rad,
                                          {horizontal * std::cos(course), horizontal * std::sin(course),
                                           imp.impact_speed_m_s * std::sin(imp.impact_angle_rad)});
    d.velocity_m_s = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
    d.descriptor = munition_;
    d.result = dis::DetonationResult::GroundImpact;
    publisher_->detonate(rack->vehicle, imp.impact_time_s, d);
  }
}

void DisLink::update() {
  const double t = world_.time_s();
  const std::size_t n = std::min(world_.size(), publisher_->entity_count());
  for (std::size_t i = 0; i < n; ++i) {
    const fdm::ModelState& s = world_.vehicle(i).vehicle().truth();
    if (!std::isfinite(s.latitude_geod_rad) || !std::isfinite(s.altitude_msl_m)) continue;
    publisher_->publish(i, t, dis_kinematics(s));
  }
  if (!racks_.empty()) update_stores();
  if (listener_) listener_->poll(t);
  if (players_enabled_) update_players();
}

void DisLink::update_players() {
  const auto remote = remote_players();
  std::set<dis::EntityId> alive;
  for (const DisRemotePlayer& p : remote) {
    alive.insert(p.entity.id);
    auto it = players_.find(p.entity.id);
    if (it != players_.end() && it->second.pdus == p.entity.pdus) continue;  // no new PDU
    const avsim::PlayerSetup setup = player_setup(p);
    if (it != players_.end()) world_.remove_player(it->second.id);
    if (!setup.validate().empty() || world_.find(setup.id) != nullptr) {
      ++refused_players_;  // e.g. below -500 m or above 30 km: not a player of ours
      if (it != players_.end()) players_.erase(it);
      continue;
    }
    world_.add_player(setup);
    players_[p.entity.id] = Placed{setup.id, p.entity.pdus};
  }
  for (auto it = players_.begin(); it != players_.end();) {
    if (alive.count(it->first) == 0) {
      world_.remove_player(it->second.id);
      it = players_.erase(it);
    } else {
      ++it;
    }
  }
}

std::string player_id(const dis::EntityId& id) {
  return "dis:" + std::to_string(id.site) + "." + std::to_string(id.application) + "." +
         std::to_string(id.entity);
}

avsim::PlayerSetup player_setup(const DisRemotePlayer& p) {
  constexpr double kAhead_s = 60.0;
  constexpr double kEarthRadius_m = 6371000.0;
  avsim::PlayerSetup s;
  s.id = player_id(p.entity.id);
  const dis::EntityType& t = p.entity.type;
  s.identity = !p.entity.marking.empty()
                   ? p.entity.marking
                   : "DIS " + std::to_string(t.kind) + ":" + std::to_string(t.domain) + ":" +
                         std::to_string(t.country) + ":" + std::to_string(t.category) + ":" +
                         std::to_string(t.subcategory) + ":" + std::to_string(t.specific) + ":" +
                         std::to_string(t.extra);
  switch (p.entity.force_id) {
    case dis::ForceId::Friendly: s.side = avsim::Side::Friend; break;
    case dis::ForceId::Opposing: s.side = avsim::Side::Hostile; break;
    case dis::ForceId::Neutral: s.side = avsim::Side::Neutral; break;
    default: s.side = avsim::Side::Unknown; break;
  }
  const bool land = t.kind == 1 && t.domain == 1;
  s.kind = land ? avsim::PlayerKind::GroundVehicle : avsim::PlayerKind::Aircraft;
  const avsim::RoutePoint here{p.latitude_rad, p.longitude_rad, p.altitude_m};
  s.route.push_back(here);
  const double vn = p.velocity_ned_m_s[0], ve = p.velocity_ned_m_s[1], vd = p.velocity_ned_m_s[2];
  const double speed = std::min(std::hypot(vn, ve), 400.0);
  if (speed > 0.05) {
    const double r = kEarthRadius_m + p.altitude_m;
    const double scale = speed / std::hypot(vn, ve);
    avsim::RoutePoint ahead = here;
    ahead.latitude_rad += vn * scale * kAhead_s / r;
    ahead.longitude_rad += ve * scale * kAhead_s / (r * std::max(std::cos(p.latitude_rad), 1e-6));
    ahead.altitude_m = std::clamp(p.altitude_m - vd * kAhead_s, -500.0, 30000.0);
    ahead.latitude_rad = std::clamp(ahead.latitude_rad, -M_PI / 2.0, M_PI / 2.0);
    if (ahead.longitude_rad > M_PI) ahead.longitude_rad -= 2.0 * M_PI;
    if (ahead.longitude_rad < -M_PI) ahead.longitude_rad += 2.0 * M_PI;
    s.route.push_back(ahead);
    s.speed_m_s = speed;
  }
  return s;
}

DisRemotePlayer to_local(const dis::RemoteEntity& e) {
  DisRemotePlayer p;
  const dis::Geodetic g = dis::ecef_to_geodetic(e.state.position_m);
  p.latitude_rad = g.latitude_rad;
  p.longitude_rad = g.longitude_rad;
  p.altitude_m = g.height_m;
  const dis::Vec3d v = dis::ecef_to_ned(g.latitude_rad, g.longitude_rad, e.state.velocity_m_s);
  p.velocity_ned_m_s[0] = v.x;
  p.velocity_ned_m_s[1] = v.y;
  p.velocity_ned_m_s[2] = v.z;
  const dis::NedEuler a =
      dis::ned_from_dis_orientation(g.latitude_rad, g.longitude_rad, e.state.orientation_rad);
  p.heading_rad = a.heading_rad;
  p.pitch_rad = a.pitch_rad;
  p.roll_rad = a.roll_rad;
  p.entity = e;
  return p;
}

std::vector<DisRemotePlayer> DisLink::remote_players() {
  std::vector<DisRemotePlayer> out;
  if (!listener_) return out;
  for (const auto& e : listener_->entities_at(world_.time_s())) out.push_back(to_local(e));
  return out;
}

}  // namespace avsim_vsm
