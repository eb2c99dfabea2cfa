/// @file
/// Stores: dispensable payloads (STANAG 4586 Payload Type 7) carried on numbered stations,
/// released on command (World::release_store) or at a waypoint (a Payload action of the
/// mission with text "release_store" and target_id = the station), and their ballistic fall.
///
/// The fall is flown by libfdm on the store's own JSBSim-format aircraft file (e.g.
/// data/aircraft/practice_bomb: mass, inertia, a drag coefficient table against Mach on a
/// reference area). The store starts with the carrier's position, velocity relative to the
/// Earth, attitude and body rates and the carrier's wind, and falls until it reaches the
/// terrain (the carrier's Terrain, else the flat ground of the carrier's initial conditions);
/// the impact point, time and velocity are then reported (StoreImpact).
///
/// Example:
/// @code
///   avsim::StoreStation s;
///   s.station = 1;
///   s.store = fdm::AircraftDefinition::load("data", "practice_bomb");
///   setup.stores.push_back(s);
///   world.add_vehicle(setup);
///   avsim::CommandResult r = world.release_store("uav-1", 1);
///   world.run_batch(120.0);
///   for (const avsim::StoreImpact& i : world.store_impacts()) { ... }
/// @endcode
#pragma once

#include <memory>
#include <string>

#include "fdm/model.hpp"

namespace avsim {

class Terrain;

/// One store station of a vehicle. Slots:
/// | name     | type               | default | valid                          |
/// |----------|--------------------|---------|--------------------------------|
/// | station  | int                | 1       | 1 .. 255, unique on the vehicle |
/// | store    | AircraftDefinition | null    | required: the store's file     |
/// | count    | int                | 1       | 0 .. 1000: stores on the station |
struct StoreStation {
  int station{1};
  std::shared_ptr<const fdm::AircraftDefinition> store;
  int count{1};
  /// @return empty when valid, else a message naming the slot and its value.
  [[nodiscard]] std::string validate() const;
};

/// Where a store came down. SI.
struct StoreImpact {
  std::string vehicle;         ///< carrier id
  int station{0};
  std::string store;           ///< store aircraft name
  double release_time_s{0.0};  ///< world time of the release
  double impact_time_s{0.0};   ///< world time of the impact
  double release_latitude_rad{0.0}, release_longitude_rad{0.0}, release_altitude_msl_m{0.0};
  double latitude_rad{0.0};    ///< impact point (geodetic)
  double longitude_rad{0.0};
  double altitude_msl_m{0.0};  ///< terrain elevation there
  double ground_range_m{0.0};  ///< horizontal distance from the release point
  double impact_speed_m_s{0.0};
  double impact_angle_rad{0.0};  ///< below the horizontal
};

/// One store falling. Not copyable (owns a flight model instance).
class FallingStore {
 public:
  /// Starts the fall at the carrier's state.
  /// @param store the store's aircraft (not null).
  /// @param carrier the carrier's true state at the release.
  /// @param terrain ground elevation (null: flat at `flat_elevation_m`).
  /// @throws fdm::Error from the flight model.
  FallingStore(std::shared_ptr<const fdm::AircraftDefinition> store,
               const fdm::ModelState& carrier, std::shared_ptr<const Terrain> terrain,
               double flat_elevation_m);

  /// Advances the fall by `dt_s` (whole FDM steps, the remainder carried). Stops at the terrain
  /// (the impact point is interpolated within the last step).
  /// @return true once it has come down.
  bool step(double dt_s);
  /// @return true once it has come down.
  bool impacted() const { return impacted_; }
  /// @return the store's flight model (its state while falling).
  const fdm::Model& model() const { return model_; }
  /// @return the impact (valid once impacted()): latitude, longitude, altitude, speed, angle,
  ///         time since release in impact_time_s, ground range.
  const StoreImpact& impact() const { return impact_; }

 private:
  fdm::Model model_;
  std::shared_ptr<const Terrain> terrain_;
  double flat_elevation_m_{0.0};
  double carry_s_{0.0};
  bool impacted_{false};
  StoreImpact impact_{};
};

}  // namespace avsim
