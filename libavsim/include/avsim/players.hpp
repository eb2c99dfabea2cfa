/// @file
/// Other players of a World: ground vehicles driving a route at a speed (a road convoy, a moving
/// target), stationary targets and scripted aircraft, each with a side (friend, hostile, neutral)
/// and an identity. They are truth only (no sensors, no flight model): a payload can track them
/// (avsim/payload.hpp, PointingMode::TargetSlaved) and avsim-run writes their positions.
///
/// Motion: a player starts at its first route point at start_s and moves along the legs between
/// consecutive points at speed_m_s (along the rhumb line between two points, latitude and
/// longitude interpolated linearly: legs are meant to be some km, at most 500 km), turning at each point at once (a road vehicle at a
/// crossroads), or on an arc of turn_radius_m tangent to both legs. At the last point it stops (or starts again at the first point when `loop`).
/// Ground players (GroundVehicle, StationaryTarget) sit on the terrain (+ height_agl_m) when a
/// Terrain is given, else at each point's altitude_m; aircraft fly at the points' altitudes,
/// interpolated along each leg. A player with one point is stationary.
///
/// Example:
/// @code
///   avsim::PlayerSetup truck;
///   truck.id = "convoy-1";
///   truck.kind = avsim::PlayerKind::GroundVehicle;
///   truck.side = avsim::Side::Hostile;
///   truck.identity = "truck";
///   truck.route = {{lat0_rad, lon0_rad, 420.0}, {lat1_rad, lon1_rad, 420.0}};
///   truck.speed_m_s = 15.0;
///   avsim::PlayerSet players;
///   players.add(truck);
///   players.step(0.02);
///   double lat_rad = players.find("convoy-1")->state().latitude_rad;
/// @endcode
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "avsim/terrain.hpp"

namespace avsim {

/// Allegiance of a player.
enum class Side { Friend, Hostile, Neutral, Unknown };
/// @return the enumerator name, e.g. "Hostile".
const char* to_string(Side s);

/// What a player is.
enum class PlayerKind {
  GroundVehicle,     ///< drives its route on the terrain
  StationaryTarget,  ///< does not move (its first route point)
  Aircraft,          ///< flies its route at the points' altitudes (scripted path)
};
/// @return the enumerator name, e.g. "GroundVehicle".
const char* to_string(PlayerKind k);

/// One point of a player's route.
struct RoutePoint {
  double latitude_rad{0.0};   ///< geodetic [rad]
  double longitude_rad{0.0};  ///< [rad]
  double altitude_m{0.0};     ///< WGS-84 [m]; ground players on a Terrain use the terrain instead
};

/// Definition of a player. Slots:
/// | name         | type         | unit | default        | valid                               |
/// |--------------|--------------|------|----------------|-------------------------------------|
/// | id           | string       | -    | ""             | not empty, unique in the world (also against vehicle ids) |
/// | identity     | string       | -    | ""             | free text, e.g. "truck", "SA-8"     |
/// | side         | Side         | -    | Unknown        | any                                 |
/// | kind         | PlayerKind   | -    | GroundVehicle  | any                                 |
/// | route        | RoutePoint[] | -    | none           | at least one point; lat [-pi/2, pi/2], lon [-pi, pi], alt [-500, 30000] m; legs shorter than 500 km |
/// | speed_m_s    | double       | m/s  | 0              | [0, 400]; ignored for StationaryTarget |
/// | start_s      | double       | s    | 0              | [0, inf): waits at the first point until then |
/// | loop         | bool         | -    | false          | at the last point start again from the first |
/// | height_agl_m | double       | m    | 0              | [0, 1000]: ground players: height above the terrain (where the sensor looks: e.g. 1.5 for a truck) |
/// | turn_radius_m | double      | m    | 0              | [0, 10000]: 0 turns at once at each route point; else the corner is rounded by an arc of this radius tangent to both legs (smaller where a leg is too short: the arc starts at most half a leg before the point), so position and heading are continuous |
struct PlayerSetup {
  std::string id;
  std::string identity;
  Side side{Side::Unknown};
  PlayerKind kind{PlayerKind::GroundVehicle};
  std::vector<RoutePoint> route;
  double speed_m_s{0.0};
  double start_s{0.0};
  bool loop{false};
  double height_agl_m{0.0};
  double turn_radius_m{0.0};

  /// @return empty when valid, else a message naming the player, the slot and its value.
  [[nodiscard]] std::string validate() const;
};

/// Where a player is (truth).
struct PlayerState {
  double time_s{0.0};          ///< player clock [s]
  double latitude_rad{0.0};    ///< geodetic [rad]
  double longitude_rad{0.0};   ///< [rad]
  double altitude_m{0.0};      ///< WGS-84 [m]
  double heading_rad{0.0};     ///< direction of motion (true), [0, 2 pi) [rad]
  double speed_m_s{0.0};       ///< ground speed [m/s]
  Eigen::Vector3d velocity_ned_m_s{Eigen::Vector3d::Zero()};  ///< [m/s]
  int leg{0};                  ///< index of the route point it drives from
  bool finished{false};        ///< reached the last point (not looping)
};

/// One player (see the file comment). Copyable.
class Player {
 public:
  /// @param terrain ground elevation for ground players (null: the route points' altitudes).
  /// @throws avsim::Error when `setup` is invalid (the message of PlayerSetup::validate()).
  explicit Player(const PlayerSetup& setup, const Terrain* terrain = nullptr);

  /// Advances by `dt_s` (> 0; otherwise nothing happens). Never throws.
  /// @param terrain ground elevation for ground players (null: the route points' altitudes).
  void step(double dt_s, const Terrain* terrain);

  /// @return the definition.
  [[nodiscard]] const PlayerSetup& setup() const { return setup_; }
  /// @return the present state.
  [[nodiscard]] const PlayerState& state() const { return state_; }

 private:
  void place(const Terrain* terrain);
  void round_corner();

  PlayerSetup setup_;
  std::vector<double> leg_length_m_;   // leg i: point i -> i+1
  std::vector<double> leg_heading_rad_;
  double along_m_{0.0};                // distance along the present leg
  PlayerState state_;
};

/// The players of a world, stepped together. Thread-compatible.
class PlayerSet {
 public:
  /// Adds a player (its clock starts at the set's present time).
  /// @return its index.
  /// @throws avsim::Error for an invalid setup or an id already in use (nothing is changed).
  std::size_t add(const PlayerSetup& setup);
  /// Removes the player called `id`.
  /// @return false (and nothing changed) when there is none.
  bool remove(std::string_view id);
  /// Steps every player by `dt_s` on terrain(). Never throws.
  void step(double dt_s);
  /// @return the number of players.
  [[nodiscard]] std::size_t size() const { return players_.size(); }
  /// @return player `i` (i < size()).
  [[nodiscard]] const Player& at(std::size_t i) const { return players_.at(i); }
  /// @return the player called `id`, or nullptr (valid until the set changes).
  [[nodiscard]] const Player* find(std::string_view id) const;
  /// @return the terrain the players drive on (may be null).
  [[nodiscard]] const std::shared_ptr<const Terrain>& terrain() const { return terrain_; }
  /// Sets the terrain the ground players drive on (null: their route altitudes).
  void set_terrain(std::shared_ptr<const Terrain> terrain) { terrain_ = std::move(terrain); }

 private:
  std::vector<Player> players_;
  std::shared_ptr<const Terrain> terrain_;
};

}  // namespace avsim
