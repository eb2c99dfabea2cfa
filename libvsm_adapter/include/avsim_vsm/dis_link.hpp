/// @file
/// DIS for an avsim World (joins libavsim and libdis, which stay independent of each other):
/// every vehicle of the world is published as an Entity State PDU (dead reckoning decides when),
/// and the entities other simulators publish are received and kept (position, velocity, type,
/// marking, age), extrapolated to the world's time, and become players of the World
/// (avsim/players.hpp) that the vehicles' payloads can track: a player per entity, called
/// "dis:SITE.APPLICATION.ENTITY", re-placed at each new PDU on a straight route along its velocity
/// (the receiver's first-order extrapolation; the world moves it between PDUs) and removed when
/// the entity times out.
///
/// Options from JSON (the scenario's "dis" object, avsim-vsm --dis); every key optional:
/// | key                       | JSON type        | meaning (default) |
/// |---------------------------|------------------|-------------------|
/// | address                   | string           | "HOST[:PORT]" PDUs go to, unicast or broadcast ("127.0.0.1:3000") |
/// | broadcast                 | bool             | set SO_BROADCAST (false; set anyway for .255 addresses) |
/// | exercise_id               | integer          | 1..255 (1) |
/// | site, application         | integer          | 1..65534 (1, 1) |
/// | algorithm                 | string or integer| dead-reckoning algorithm "FPW", "RPW", "RVW", "FVW", "FPB", "RPB", "RVB", "FVB", "Static" or 1..9 ("RVW") |
/// | position_threshold_m      | number           | > 0 (1) |
/// | orientation_threshold_deg | number           | > 0 (3) |
/// | heartbeat_s               | number           | > 0 (5) |
/// | entity_type               | array of 7 ints  | kind, domain, country, category, subcategory, specific, extra of every vehicle ([1, 2, 0, 50, 0, 0, 0]: an unmanned air platform) |
/// | force                     | string           | "Friendly", "Opposing", "Neutral", "Other" ("Friendly") |
/// | vehicles                  | object           | per vehicle id: {"entity": 1..65534, "entity_type": [...], "marking": "...", "force": "..."} (entity: index + 1; marking: the id) |
/// | listen                    | bool             | receive other entities (true) |
/// | listen_address, listen_port | string, integer | where to receive ("0.0.0.0", the address's port) |
/// | timeout_s                 | number           | a remote entity not heard for this long is dropped (12) |
/// | players                   | bool             | each remote entity is also a player of the World (id "dis:SITE.APP.ENTITY"), which payloads can track (true) |
/// | fire_detonation           | bool             | a Fire PDU when a vehicle releases a store (World::release_store), a Detonation PDU (ground impact, the same event ID) where it comes down (true) |
/// | munition_type             | array of 7 ints  | the stores' munition type in those PDUs ([2, 9, 0, 0, 0, 0, 0]: a munition, domain "other") |
/// | warhead, fuse             | integer          | 0..65535, SISO-REF-010 warhead and fuse codes (0, 0: other) |
///
///     avsim_vsm::DisOptions o = avsim_vsm::parse_dis_options(R"({"exercise_id": 3})", "--dis");
///     avsim_vsm::DisLink link(o, world);
///     world.step(); link.update();   // each step
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avsim/players.hpp"
#include "avsim/world.hpp"
#include "dis/exercise.hpp"
#include "fdm/model.hpp"

namespace avsim_vsm {

/// How one vehicle appears in the exercise.
struct DisVehicleEntity {
  std::string vehicle_id;
  int entity{0};                          ///< 0: the vehicle's index + 1
  std::optional<dis::EntityType> type;    ///< none: DisOptions::entity_type
  std::optional<std::string> marking;     ///< none: the vehicle id (first 11 characters)
  std::optional<dis::ForceId> force;      ///< none: DisOptions::force
};

/// DIS options of a World (see the file comment for the JSON form).
struct DisOptions {
  dis::Endpoint address;
  bool broadcast{false};
  std::uint8_t exercise_id{1};
  std::uint16_t site{1};
  std::uint16_t application{1};
  dis::DrAlgorithm algorithm{dis::DrAlgorithm::RVW};
  dis::DeadReckoningThresholds thresholds;
  dis::EntityType entity_type{1, 2, 0, 50, 0, 0, 0};
  dis::ForceId force{dis::ForceId::Friendly};
  std::vector<DisVehicleEntity> vehicles;
  bool listen{true};
  std::string listen_address{"0.0.0.0"};
  int listen_port{-1};  ///< -1: address.port
  double timeout_s{dis::kDefaultEntityTimeout_s};
  bool players{true};  ///< remote entities become World players (needs listen)
  bool fire_detonation{true};  ///< Fire / Detonation PDUs for store releases and impacts
  dis::MunitionDescriptor munition;  ///< their munition descriptor (quantity 1, rate 0)
};

/// Reads DIS options.
/// @param json_text a JSON object (see the file comment).
/// @param origin where it comes from, for error messages (e.g. "scenario.json: dis").
/// @param base the values of keys not given.
/// @throws std::runtime_error naming origin and the key for a bad key, type or value.
DisOptions parse_dis_options(const std::string& json_text, const std::string& origin,
                             const DisOptions& base = DisOptions{});

/// @return the DIS world-frame kinematics of a flight-model state: geocentric position,
///         velocity, acceleration (specific force plus gravity, rotated to the world frame),
///         psi/theta/phi and the body rates relative to the Earth.
dis::KinematicState dis_kinematics(const fdm::ModelState& s);

/// A remote entity in local terms (geodetic position, NED velocity and Euler angles).
struct DisRemotePlayer {
  dis::RemoteEntity entity;
  double latitude_rad{0.0};
  double longitude_rad{0.0};
  double altitude_m{0.0};  ///< above the WGS-84 ellipsoid
  double velocity_ned_m_s[3]{0.0, 0.0, 0.0};
  double heading_rad{0.0};
  double pitch_rad{0.0};
  double roll_rad{0.0};
};

/// @return `e` in local terms (geodetic position, NED velocity and Euler angles).
DisRemotePlayer to_local(const dis::RemoteEntity& e);

/// @return the World player id of a remote entity: "dis:SITE.APPLICATION.ENTITY".
std::string player_id(const dis::EntityId& id);

/// @return the player setup of a remote entity: its identity the marking (or the entity type
///         when there is none), its side from the force ID, a ground vehicle for the land domain
///         (1) and an aircraft otherwise, on a route from where it is now along its velocity
///         (60 s ahead; one point when it stands still).
avsim::PlayerSetup player_setup(const DisRemotePlayer& p);

/// Publishes a World's vehicles and receives the other entities.
class DisLink {
 public:
  /// @throws std::runtime_error for options naming an unknown vehicle or a duplicate entity
  ///         number; dis::SocketError when a socket cannot be opened.
  DisLink(const DisOptions& options, avsim::World& world);
  /// After each world step: publishes the vehicles whose PDU is due, receives what arrived.
  /// The vehicles published are those of the world when the link was made (by index).
  void update();
  /// @return the remote entities, extrapolated to the world's time, in local terms.
  std::vector<DisRemotePlayer> remote_players();
  [[nodiscard]] const dis::Publisher& publisher() const { return *publisher_; }
  /// @return the listener (null when options.listen is false).
  [[nodiscard]] const dis::Listener* listener() const { return listener_.get(); }
  /// @return remote entities that are players of the World now.
  [[nodiscard]] std::size_t player_count() const { return players_.size(); }

 private:
  void update_players();
  void update_stores();
  struct Rack {  // a store station of a published vehicle
    std::size_t vehicle;
    int station;
    int remaining;
    std::deque<dis::EventId> events;  // Fire PDUs sent whose Detonation is still to come
  };
  struct Placed {
    std::string id;
    std::size_t pdus{0};
  };
  avsim::World& world_;
  bool players_enabled_{false};
  std::map<dis::EntityId, Placed> players_;
  std::size_t refused_players_{0};
  std::unique_ptr<dis::Publisher> publisher_;
  std::unique_ptr<dis::Listener> listener_;
  std::vector<Rack> racks_;  // empty: no stores (or fire_detonation off), nothing per step
  std::size_t impacts_seen_{0};
  dis::MunitionDescriptor munition_;
};

}  // namespace avsim_vsm
