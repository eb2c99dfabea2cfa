/// @file
/// One program's part in a DIS exercise: a Publisher that sends an Entity State PDU for each of
/// its entities when dead reckoning says one is due, and a Listener that receives the others'
/// PDUs, refuses bad datagrams (counting them by reason) and keeps the remote entity table.
///
/// Example:
///   dis::Publisher::Config c;  c.to = dis::Endpoint::parse("127.0.0.1:3000");
///   dis::Publisher pub(c);
///   auto i = pub.add_entity(1, dis::EntityType{1, 2, 225, 50, 1, 0, 0}, "UAV1");
///   pub.publish(i, t_s, state);            // each simulation step
///   dis::Listener lis({.port = 3000});
///   lis.poll(t_s);  for (auto& e : lis.entities_at(t_s)) ...
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dis/dead_reckoning.hpp"
#include "dis/entity_state.hpp"
#include "dis/udp.hpp"
#include "dis/warfare.hpp"

namespace dis {

/// Sends the Entity State PDUs of local entities.
class Publisher {
 public:
  struct Config {
    Endpoint to;                     ///< unicast or broadcast address, port (3000)
    bool broadcast{false};           ///< set SO_BROADCAST (also set for .255 addresses)
    std::uint8_t exercise_id{1};     ///< 1..255
    std::uint16_t site{1};
    std::uint16_t application{1};
    DrAlgorithm algorithm{DrAlgorithm::RVW};
    DeadReckoningThresholds thresholds;
  };
  /// @throws SocketError when the socket cannot be opened; std::invalid_argument for exercise 0.
  explicit Publisher(const Config& config);

  /// Adds a local entity (entity number 1..65534, unique). @return its index for publish().
  /// @throws std::invalid_argument for a bad or duplicate number.
  std::size_t add_entity(std::uint16_t entity_number, const EntityType& type,
                         const std::string& marking, ForceId force = ForceId::Friendly);
  /// Checks entity `index`'s true state at simulation time `time_s`; sends a PDU when one is due.
  /// @return true when a PDU was sent.
  bool publish(std::size_t index, double time_s, const KinematicState& state);
  /// Sends a Fire PDU: local entity `index` fires (or releases) a munition at `time_s`. The
  /// exercise, timestamp, firing entity and event ID (our site and application, the next event
  /// number) are filled in; the rest comes from `pdu`.
  /// @return the event ID given to the shot (to pass to detonate()).
  EventId fire(std::size_t index, double time_s, FirePdu pdu);
  /// Sends a Detonation PDU for a munition of local entity `index` at `time_s` (exercise,
  /// timestamp and firing entity filled in; `pdu.event` should be the Fire PDU's).
  void detonate(std::size_t index, double time_s, DetonationPdu pdu);
  /// Fire and Detonation PDUs sent.
  [[nodiscard]] std::size_t warfare_sent() const { return warfare_sent_; }
  /// The PDU template of entity `index` (appearance, capabilities, alternate type may be set).
  EntityStatePdu& pdu(std::size_t index) { return entities_.at(index).pdu; }
  [[nodiscard]] std::size_t entity_count() const { return entities_.size(); }
  /// PDUs sent (and refused by the system) over all entities.
  [[nodiscard]] std::size_t sent() const { return sent_; }
  [[nodiscard]] std::size_t send_failures() const { return socket_.send_failures(); }
  /// The dead-reckoning model of entity `index` (its counts by reason).
  [[nodiscard]] const DeadReckoningSender& model(std::size_t index) const {
    return entities_.at(index).model;
  }

 private:
  struct Local {
    EntityStatePdu pdu;
    DeadReckoningSender model;
  };
  Config config_;
  UdpSocket socket_;
  std::vector<Local> entities_;
  std::vector<std::uint8_t> buffer_;
  std::size_t sent_{0};
  std::size_t warfare_sent_{0};
  std::uint16_t next_event_{1};
};

/// Receives Entity State PDUs.
class Listener {
 public:
  struct Config {
    std::uint16_t port{kDefaultPort};
    std::string bind_address{"0.0.0.0"};
    int exercise_id{-1};        ///< accept only this exercise (1..255); -1: every exercise
    int own_site{-1};           ///< with own_application: ignore PDUs of our own entities
    int own_application{-1};
    double timeout_s{kDefaultEntityTimeout_s};
  };
  /// Counts of datagrams, by fate.
  struct Counts {
    std::size_t datagrams{0};
    std::size_t accepted{0};
    std::size_t short_{0};
    std::size_t wrong_version{0};
    std::size_t other_pdu_type{0};
    std::size_t bad_length{0};
    std::size_t not_finite{0};
    std::size_t other_exercise{0};
    std::size_t own{0};
    /// @return refused datagrams (bad ones: short, wrong version, bad length, not finite).
    [[nodiscard]] std::size_t refused() const {
      return short_ + wrong_version + bad_length + not_finite;
    }
  };
  /// @throws SocketError when the port cannot be bound.
  explicit Listener(const Config& config);
  /// Handles every waiting datagram as received at `time_s`. @return datagrams handled.
  std::size_t poll(double time_s);
  /// Handles one datagram received at `time_s` (also for tests without a socket).
  /// @return true when it was accepted.
  bool handle(std::span<const std::uint8_t> datagram, double time_s);
  /// Waits up to `timeout_ms` for a datagram. @return true when one is waiting.
  bool wait(int timeout_ms) { return socket_.wait(timeout_ms); }
  /// @return the remote entities extrapolated to `time_s` (stale ones dropped).
  std::vector<RemoteEntity> entities_at(double time_s) { return table_.entities_at(time_s); }
  [[nodiscard]] const Counts& counts() const { return counts_; }
  /// @return the port listened on (the system's choice when Config::port was 0).
  [[nodiscard]] std::uint16_t port() const { return socket_.local_port(); }

 private:
  Config config_;
  UdpSocket socket_;
  RemoteEntityTable table_;
  Counts counts_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace dis
