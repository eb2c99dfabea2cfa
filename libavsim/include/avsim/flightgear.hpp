/// @file
/// A 3D view of one vehicle in FlightGear: its flight model's state sent as FlightGear's
/// native-fdm packets (FGNetFDM version 24, 408 bytes) over UDP. The packets are built by
/// libfdm's FLIGHTGEAR output (fdm/output.hpp), the same encoder an aircraft's or script's
/// `<output type="FLIGHTGEAR">` uses. FlightGear started with
/// `fgfs --native-fdm=socket,in,30,,5500,udp --fdm=external` shows the vehicle.
///
/// Example:
/// @code
///   avsim::World world = avsim::build_world(avsim::load_scenario("data/scenarios/default.json"));
///   avsim::FlightGearOutput fg{world.vehicle(0), avsim::parse_flightgear_address("localhost:5500")};
///   for (int i = 0; i < 500; ++i) { world.step(); fg.update(); }  // 30 packets per simulated second
/// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "avsim/world.hpp"

namespace fdm {
class OutputRun;
}

namespace avsim {

/// Where and how often. Slots:
/// | name    | type   | unit | default     | valid                                  |
/// |---------|--------|------|-------------|----------------------------------------|
/// | host    | string | -    | "127.0.0.1" | an IPv4 address or a host name          |
/// | port    | int    | -    | 5500        | 1 .. 65535 (UDP)                        |
/// | rate_hz | double | Hz   | 30          | (0, 1000]: packets per simulated second (at most one per world step) |
struct FlightGearOptions {
  std::string host{"127.0.0.1"};
  int port{5500};
  double rate_hz{30.0};

  /// @return empty when valid, else a message naming the slot and value.
  [[nodiscard]] std::string validate() const;
};

/// @return options for "HOST:PORT" (rate 30 Hz).
/// @throws avsim::Error naming the text when it is not HOST:PORT with a port 1..65535.
FlightGearOptions parse_flightgear_address(std::string_view text);

/// Sends one vehicle's state to FlightGear. Holds a reference to the vehicle, which must outlive
/// it (rebuild it for a vehicle that was removed and added again). Not copyable; movable.
class FlightGearOutput {
 public:
  /// Resolves the host and opens the UDP socket.
  /// @throws avsim::Error for invalid options or a host that cannot be resolved (naming it).
  FlightGearOutput(const SimulatedVehicle& vehicle, const FlightGearOptions& options);
  ~FlightGearOutput();
  FlightGearOutput(const FlightGearOutput&) = delete;
  FlightGearOutput& operator=(const FlightGearOutput&) = delete;
  FlightGearOutput(FlightGearOutput&&) noexcept;
  FlightGearOutput& operator=(FlightGearOutput&&) noexcept;

  /// Sends a packet when the vehicle's time has reached the next one due (the first at once).
  /// Call it after each world step. Never throws.
  /// @return true when a packet was sent.
  bool update();
  /// Sends a packet now, whatever the rate. Never throws.
  void send_now();
  /// @return packets sent so far.
  [[nodiscard]] std::uint64_t packets_sent() const { return packets_; }
  /// @return the vehicle's id.
  [[nodiscard]] const std::string& vehicle_id() const { return vehicle_->id(); }
  /// @return the options in use.
  [[nodiscard]] const FlightGearOptions& options() const { return options_; }

 private:
  const SimulatedVehicle* vehicle_;
  FlightGearOptions options_;
  std::unique_ptr<fdm::OutputRun> run_;
  double next_s_{0.0};
  std::uint64_t packets_{0};
};

}  // namespace avsim
