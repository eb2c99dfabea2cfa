// avsim-vsm's running simulation as the control channel sees it: the world, its vehicles' VSM
// adapters, the pacing (pause, step, speed) and the recording, with one method that carries out
// a control line and returns its reply line (docs/avsim-vsm.md, "Control channel").
//
// Example (the main loop):
//   avsim_vsm_app::SimulationControl sim{parts, speed, wall_s};
//   while (...) {
//     sim.advance(wall_s);                            // steps the world unless paused
//     reply = sim.handle_line("pause", wall_s, now);  // "ok paused at t=12.00 s frame=600"
//   }
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "avsim/flightgear.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "control_protocol.hpp"
#include "vsm/pcap.hpp"
#include "vsm/vsm.hpp"

namespace avsim_vsm_app {

/// What the control channel acts on; all references outlive the SimulationControl.
struct SimulationParts {
  avsim::World* world{nullptr};
  vsm::Vsm* core{nullptr};
  vsm::RecordingTransport* recorder{nullptr};
  /// Configuration of every vehicle put behind the VSM (fields, status rates).
  vsm::VehicleConfig vehicle_config;
  /// STANAG Vehicle ID of the world's first vehicle; the others follow.
  std::uint32_t vehicle_id_base{0x07000101u};
  /// Unix time [s] of simulation time 0 (waypoint times).
  double epoch_unix_s{0.0};
  /// Static monitors every vehicle gets: (CUCS ID, "a.b.c.d:port").
  std::vector<std::pair<std::uint32_t, std::string>> static_monitors;
  /// Root of aircraft/ and vehicles/ for `add`.
  std::string data_dir;
};

/// The simulation under control. Not copyable (holds the adapters the VSM points at).
class SimulationControl {
 public:
  /// Puts every vehicle of the world behind the VSM (IDs vehicle_id_base + index).
  /// @param parts the world, VSM and recorder.
  /// @param speed simulated seconds per wall-clock second (> 0).
  /// @param wall_s wall-clock time [s] of simulated time world->time_s().
  /// @param unix_s Unix time now [s] (static monitors start then).
  /// @throws vsm::Error / avsim::Error from the VSM or the adapters.
  SimulationControl(SimulationParts parts, double speed, double wall_s, double unix_s);
  ~SimulationControl();
  SimulationControl(const SimulationControl&) = delete;
  SimulationControl& operator=(const SimulationControl&) = delete;
  SimulationControl(SimulationControl&&) = delete;
  SimulationControl& operator=(SimulationControl&&) = delete;

  /// Steps the world towards the paced target time (at most max_steps frames); nothing while
  /// paused or once time_s() >= end_s (end_s 0: no end).
  /// @return frames stepped.
  int advance(double wall_s, double end_s, int max_steps = 2000);
  /// @return the wall-clock time [s] at which the next frame is due (+inf while paused).
  [[nodiscard]] double next_step_wall_s() const;

  /// Parses and carries out one line.
  /// @param line the command text.
  /// @param wall_s wall-clock time now [s] (steady, the clock given to advance()).
  /// @param unix_s Unix time now [s] (time stamps frozen on pause).
  /// @return the reply: "ok ..." or "error ..." (one line, no newline); empty for a blank or
  ///         comment line.
  std::string handle_line(std::string_view line, double wall_s, double unix_s);

  /// Starts recording to `path` (ends a recording in progress first).
  /// @throws vsm::Error if the file cannot be written.
  void start_recording(const std::string& path);
  /// Ends the recording in progress.
  /// @return "N datagrams (in=A out=B) to PATH", or empty when none was running.
  std::string stop_recording();
  /// @return the recording in progress, or nullptr.
  [[nodiscard]] const vsm::PcapWriter* recording() const { return pcap_.get(); }

  /// Sends a vehicle to FlightGear (native-fdm over UDP) from now on, after every frame at the
  /// options' rate; a vehicle moved or removed and added again keeps being sent.
  /// @param options where to.
  /// @param vehicle scenario id of the vehicle; empty: the first vehicle.
  /// @throws avsim::Error for an unknown vehicle or a host that does not resolve.
  void add_flightgear(const avsim::FlightGearOptions& options, std::string vehicle);
  /// @return the packets sent to FlightGear target `i` (in add_flightgear() order).
  [[nodiscard]] std::uint64_t flightgear_packets(std::size_t i) const;

  /// @return true once a `stop` command came.
  [[nodiscard]] bool stop_requested() const { return stop_requested_; }
  /// @return true while paused.
  [[nodiscard]] bool paused() const { return paused_; }
  /// @return the speed factor in force.
  [[nodiscard]] double speed() const { return speed_; }
  /// @return the VSM adapter of world vehicle `i`.
  [[nodiscard]] const avsim_vsm::SimulatedVehicleAdapter& adapter(std::size_t i) const {
    return *adapters_[i];
  }
  /// @return the status reply's JSON object (one line).
  [[nodiscard]] std::string status_json() const;

 private:
  std::string execute(const ControlCommand& c, double wall_s, double unix_s);
  void attach(std::size_t index, std::uint32_t vehicle_id, double unix_s);
  void detach(std::size_t index);
  std::size_t index_of(const std::string& id) const;
  void apply_wind(avsim::SimulatedVehicle& v) const;
  void step_frames(std::uint64_t n);
  void rebase(double wall_s);

  struct FlightGearTarget {
    avsim::FlightGearOptions options;
    std::string vehicle;
    std::unique_ptr<avsim::FlightGearOutput> output;  // null while the vehicle is absent
    std::uint64_t sent_before{0};                     // packets of earlier outputs
  };
  SimulationParts parts_;
  std::vector<FlightGearTarget> flightgear_;
  std::vector<std::unique_ptr<avsim_vsm::SimulatedVehicleAdapter>> adapters_;
  std::unique_ptr<vsm::PcapWriter> pcap_;
  std::uint64_t recorded_in0_{0}, recorded_out0_{0};  // recorder counts when pcap_ began
  std::uint32_t next_vehicle_id_{0};
  double speed_{1.0};
  bool paused_{false};
  bool stop_requested_{false};
  double base_wall_s_{0.0};  // pacing: simulated base_sim_s_ was due at wall base_wall_s_
  double base_sim_s_{0.0};
  double wind_from_rad_{0.0};
  double wind_speed_m_s_{0.0};
};

}  // namespace avsim_vsm_app
