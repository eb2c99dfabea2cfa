// avsim::Player and avsim::PlayerSet: other players driving or flying their routes.
#include "avsim/players.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "avsim/vehicle_config.hpp"  // avsim::Error
#include "fdm/earth.hpp"

namespace avsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Horizontal offset (north, east) [m] of `b` from `a` along the rhumb line between them (what
// the linear latitude/longitude interpolation of place() drives along), on the radii of
// curvature at the middle latitude.
Eigen::Vector2d north_east_m(const RoutePoint& a, const RoutePoint& b) {
  const double mid = 0.5 * (a.latitude_rad + b.latitude_rad);
  double dlon = b.longitude_rad - a.longitude_rad;
  if (dlon > kPi) dlon -= 2.0 * kPi;
  if (dlon < -kPi) dlon += 2.0 * kPi;
  return {(b.latitude_rad - a.latitude_rad) * fdm::meridian_radius_m(mid),
          dlon * fdm::prime_vertical_radius_m(mid) * std::cos(mid)};
}

bool is_ground(PlayerKind k) { return k != PlayerKind::Aircraft; }

}  // namespace

const char* to_string(Side s) {
  switch (s) {
    case Side::Friend: return "Friend";
    case Side::Hostile: return "Hostile";
    case Side::Neutral: return "Neutral";
    case Side::Unknown: return "Unknown";
  }
  return "?";
}

const char* to_string(PlayerKind k) {
  switch (k) {
    case PlayerKind::GroundVehicle: return "GroundVehicle";
    case PlayerKind::StationaryTarget: return "StationaryTarget";
    case PlayerKind::Aircraft: return "Aircraft";
  }
  return "?";
}

std::string PlayerSetup::validate() const {
  std::ostringstream e;
  const std::string who = "player '" + id + "': ";
  if (id.empty()) return "player: id must not be empty";
  if (route.empty()) return who + "route: needs at least one point";
  for (std::size_t i = 0; i < route.size(); ++i) {
    const RoutePoint& p = route[i];
    if (!(std::abs(p.latitude_rad) <= kPi / 2)) {
      e << who << "route[" << i << "].latitude_rad = " << p.latitude_rad << " (must be in [-pi/2, pi/2])";
      return e.str();
    }
    if (!(std::abs(p.longitude_rad) <= kPi)) {
      e << who << "route[" << i << "].longitude_rad = " << p.longitude_rad << " (must be in [-pi, pi])";
      return e.str();
    }
    if (!(p.altitude_m >= -500.0 && p.altitude_m <= 30000.0)) {
      e << who << "route[" << i << "].altitude_m = " << p.altitude_m << " (must be in [-500, 30000] m)";
      return e.str();
    }
    if (i > 0 && north_east_m(route[i - 1], p).norm() > 500e3) {
      e << who << "route[" << i << "]: leg longer than 500 km";
      return e.str();
    }
  }
  if (!(speed_m_s >= 0.0 && speed_m_s <= 400.0)) {
    e << who << "speed_m_s = " << speed_m_s << " (must be in [0, 400] m/s)";
    return e.str();
  }
  if (!(start_s >= 0.0) || !std::isfinite(start_s)) {
    e << who << "start_s = " << start_s << " (must be finite and >= 0)";
    return e.str();
  }
  if (!(turn_radius_m >= 0.0 && turn_radius_m <= 10000.0)) {
    e << who << "turn_radius_m = " << turn_radius_m << " (must be in [0, 10000] m)";
    return e.str();
  }
  if (!(height_agl_m >= 0.0 && height_agl_m <= 1000.0)) {
    e << who << "height_agl_m = " << height_agl_m << " (must be in [0, 1000] m)";
    return e.str();
  }
  return {};
}

Player::Player(const PlayerSetup& setup, const Terrain* terrain) : setup_(setup) {
  if (const std::string err = setup_.validate(); !err.empty()) throw Error(err);
  for (std::size_t i = 0; i + 1 < setup_.route.size(); ++i) {
    const Eigen::Vector2d ne = north_east_m(setup_.route[i], setup_.route[i + 1]);
    leg_length_m_.push_back(ne.norm());
    double h = std::atan2(ne.y(), ne.x());
    if (h < 0.0) h += 2.0 * kPi;
    leg_heading_rad_.push_back(h);
  }
  if (setup_.kind == PlayerKind::StationaryTarget || leg_length_m_.empty()) {
    state_.finished = true;
  }
  if (!leg_heading_rad_.empty()) state_.heading_rad = leg_heading_rad_[0];
  place(terrain);
}

void Player::place(const Terrain* terrain) {
  const auto& r = setup_.route;
  const std::size_t i = static_cast<std::size_t>(state_.leg);
  const RoutePoint& a = r[i];
  const RoutePoint& b = i + 1 < r.size() ? r[i + 1] : r[i];
  const double len = i < leg_length_m_.size() ? leg_length_m_[i] : 0.0;
  const double f = len > 0.0 ? std::clamp(along_m_ / len, 0.0, 1.0) : 0.0;
  state_.latitude_rad = a.latitude_rad + f * (b.latitude_rad - a.latitude_rad);
  double dlon = b.longitude_rad - a.longitude_rad;
  if (dlon > kPi) dlon -= 2.0 * kPi;
  if (dlon < -kPi) dlon += 2.0 * kPi;
  double lon = a.longitude_rad + f * dlon;
  if (lon > kPi) lon -= 2.0 * kPi;
  if (lon < -kPi) lon += 2.0 * kPi;
  state_.longitude_rad = lon;
  round_corner();
  if (is_ground(setup_.kind) && terrain != nullptr) {
    state_.altitude_m = terrain->elevation_m(state_.latitude_rad, lon) + setup_.height_agl_m;
  } else {
    state_.altitude_m = a.altitude_m + f * (b.altitude_m - a.altitude_m) +
                        (is_ground(setup_.kind) ? setup_.height_agl_m : 0.0);
  }
}

// Within the arc of a rounded corner (turn_radius_m): the point of the arc tangent to both legs
// at the same fraction of the way through the corner, and its heading.
void Player::round_corner() {
  const double radius = setup_.turn_radius_m;
  const std::size_t legs = leg_length_m_.size();
  if (!(radius > 0.0) || legs < 2) return;
  const std::size_t i = static_cast<std::size_t>(state_.leg);
  if (i >= legs) return;
  // The corner this position is near: the end of leg i, or its start (corner k = point k,
  // between legs k-1 and k).
  auto reach = [&](std::size_t k) {  // distance from corner k where its arc starts
    const double turn = std::remainder(leg_heading_rad_[k] - leg_heading_rad_[k - 1], 2.0 * kPi);
    if (std::abs(turn) < 1e-6 || std::abs(turn) > kPi - 1e-3) return std::pair{0.0, 0.0};
    const double d = std::min({radius * std::tan(0.5 * std::abs(turn)), 0.5 * leg_length_m_[k - 1],
                               0.5 * leg_length_m_[k]});
    return std::pair{d, turn};
  };
  std::size_t k = 0;
  double x = 0.0;  // signed distance from the corner along the path (negative: before it)
  if (i + 1 < legs && (setup_.loop || i + 1 < legs) && leg_length_m_[i] - along_m_ < reach(i + 1).first) {
    k = i + 1;
    x = along_m_ - leg_length_m_[i];
  } else if (i > 0 && along_m_ < reach(i).first) {
    k = i;
    x = along_m_;
  } else {
    return;
  }
  const auto [d, turn] = reach(k);
  if (!(d > 0.0)) return;
  const double h_in = leg_heading_rad_[k - 1];
  const double sigma = std::clamp((x + d) / (2.0 * d), 0.0, 1.0);
  const double r = d / std::tan(0.5 * std::abs(turn));
  const double side = turn > 0.0 ? 1.0 : -1.0;  // right turn: centre to the right
  // In north/east metres from the corner: tangent point on the incoming leg, arc centre.
  const Eigen::Vector2d u_in(std::cos(h_in), std::sin(h_in));
  const Eigen::Vector2d n_in = side * Eigen::Vector2d(-u_in.y(), u_in.x());
  const Eigen::Vector2d centre = -d * u_in + r * n_in;
  const double a = sigma * turn;  // rotation of the radius vector, clockwise positive
  const Eigen::Vector2d from_centre = -r * n_in;
  const Eigen::Vector2d rotated(from_centre.x() * std::cos(a) - from_centre.y() * std::sin(a),
                                from_centre.x() * std::sin(a) + from_centre.y() * std::cos(a));
  const Eigen::Vector2d p = centre + rotated;
  const RoutePoint& c = setup_.route[k];
  state_.latitude_rad = c.latitude_rad + p.x() / fdm::meridian_radius_m(c.latitude_rad);
  state_.longitude_rad = c.longitude_rad + p.y() / (fdm::prime_vertical_radius_m(c.latitude_rad) *
                                                    std::cos(c.latitude_rad));
  double h = h_in + a;
  h = std::fmod(h, 2.0 * kPi);
  if (h < 0.0) h += 2.0 * kPi;
  state_.heading_rad = h;
}

void Player::step(double dt_s, const Terrain* terrain) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  const double t0 = state_.time_s;
  state_.time_s += dt_s;
  const bool moving = !state_.finished && state_.time_s > setup_.start_s && setup_.speed_m_s > 0.0;
  if (moving) {
    along_m_ += setup_.speed_m_s * (state_.time_s - std::max(t0, setup_.start_s));
    const std::size_t legs = leg_length_m_.size();
    while (along_m_ >= leg_length_m_[static_cast<std::size_t>(state_.leg)]) {
      along_m_ -= leg_length_m_[static_cast<std::size_t>(state_.leg)];
      ++state_.leg;
      if (static_cast<std::size_t>(state_.leg) >= legs) {
        if (setup_.loop) {
          state_.leg = 0;
        } else {
          state_.leg = static_cast<int>(legs) - 1;
          along_m_ = leg_length_m_.back();
          state_.finished = true;
          break;
        }
      }
    }
    state_.heading_rad = leg_heading_rad_[static_cast<std::size_t>(state_.leg)];
  }
  const double alt0 = state_.altitude_m;
  place(terrain);
  const double v = (moving && !state_.finished) ? setup_.speed_m_s : 0.0;
  state_.speed_m_s = v;
  state_.velocity_ned_m_s = {v * std::cos(state_.heading_rad), v * std::sin(state_.heading_rad),
                             -(state_.altitude_m - alt0) / dt_s};
  if (v == 0.0) state_.velocity_ned_m_s.z() = 0.0;
}

std::size_t PlayerSet::add(const PlayerSetup& setup) {
  if (find(setup.id) != nullptr) {
    throw Error("player '" + setup.id + "': the id is already used in this world");
  }
  players_.emplace_back(setup, terrain_.get());
  return players_.size() - 1;
}

bool PlayerSet::remove(std::string_view id) {
  auto it = std::find_if(players_.begin(), players_.end(),
                         [&](const Player& p) { return p.setup().id == id; });
  if (it == players_.end()) return false;
  players_.erase(it);
  return true;
}

void PlayerSet::step(double dt_s) {
  for (auto& p : players_) p.step(dt_s, terrain_.get());
}

const Player* PlayerSet::find(std::string_view id) const {
  for (const auto& p : players_) {
    if (p.setup().id == id) return &p;
  }
  return nullptr;
}

}  // namespace avsim
