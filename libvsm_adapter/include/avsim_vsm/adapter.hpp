/// @file
/// The vehicle adapter joining libavsim and libvsm (target avsim::vsm_adapter, used by
/// avsim-vsm, avsim-cucs and the C ABI; the two libraries themselves stay independent of each
/// other).
///
/// avsim_vsm::SimulatedVehicleAdapter implements vsm::VehicleInterface on top of one
/// avsim::SimulatedVehicle (an avsim::Vehicle plus its subsystems): status snapshots come from
/// the vehicle's navigation solution (what its sensors report), truth (accelerations, mass),
/// autopilot demands, navigation progress and subsystem health; commands are mapped onto the
/// Vehicle's commands (SI on both sides; STANAG enumerations are translated one by one); missions
/// are converted both ways (to_avsim_mission(), to_vsm_mission()).
///
/// Failure injection (a test-panel extension of this VSM): a Flight Termination Command (#46)
/// with state Reset and the VSM-specific Flight Termination Mode 100 + k begins a failure of
/// avsim::FailureKind k (enumerator order: 0 EngineStop, 1 EngineDerate, 2 GpsLoss,
/// 3 InsFailure, 4 AirDataFailure, 5 LinkLoss, 6 ElectricalFailure, 7 SubsystemFault); mode
/// 200 + k ends failures of kind k. It needs LOI 4 control like every #46.
///
///     avsim::World world = avsim::build_world(scenario);
///     avsim_vsm::SimulatedVehicleAdapter v{world.vehicle(0), 0x07000101, epoch_unix_s};
///     vsm.add_vehicle(v, vsm::VehicleConfig{});
///     world.step(); v.update();   // in the loop
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "avsim/mission.hpp"
#include "avsim/world.hpp"
#include "vsm/vehicle_interface.hpp"

namespace avsim_vsm {

/// First Flight Termination Mode that injects a failure (mode = kInjectFailureMode + kind).
inline constexpr std::uint8_t kInjectFailureMode = 100;
/// First Flight Termination Mode that ends a failure (mode = kRecoverFailureMode + kind).
inline constexpr std::uint8_t kRecoverFailureMode = 200;
/// Number of avsim::FailureKind values.
inline constexpr int kFailureKindCount = 8;

/// Select Flight Path Control Mode (#42 / #106) of follow the lead: a vehicle-specific value
/// (the public Ed 2.5 list names 0-22; 23-31 are reserved there). Offered once a World is
/// attached with attach_world(World*); the leader and the offset come from a Follow-the-Lead
/// Command (#2100) or the scenario's `follow`. See docs/avsim-vsm.md.
inline constexpr auto kFollowTheLeadMode = static_cast<vsm::FlightPathControlMode>(32);
/// #1100 Warning ID of a refused follow-the-lead command (unknown leader, offset out of range,
/// no leader set).
inline constexpr std::int32_t kFollowRefusedWarningId = 1002;
/// #1100 Warning ID of a refused store release or target designation: 2100 + station.
inline constexpr std::int32_t kStoreRefusedWarningId = 2100;

/// AV State (Ed 3 #3002) values of this VSM for the in-flight phases, in the VSM-specific range
/// 10-255 (the public list names only 0 unknown, 1 power up, 2 pre-start, 3 pre-launch and
/// 4 launch abort). See avsim::VehiclePhase.
inline constexpr auto kAvStateFlight = static_cast<vsm::VehicleState>(10);       ///< airborne
inline constexpr auto kAvStateContingency = static_cast<vsm::VehicleState>(11);  ///< engine-out glide / link-loss return
inline constexpr auto kAvStateTerminated = static_cast<vsm::VehicleState>(12);   ///< termination executed
inline constexpr auto kAvStateLanded = static_cast<vsm::VehicleState>(13);       ///< on the ground after flight
inline constexpr auto kAvStateLanding = static_cast<vsm::VehicleState>(20);      ///< approach, final, flare, go-around (Landing mode)
inline constexpr auto kAvStateRollout = static_cast<vsm::VehicleState>(21);      ///< on the wheels after touchdown, braking

/// Convert a vsm mission to an avsim one.
/// Routes: each AV Route (#801) becomes a route that starts at its initial waypoint and follows
/// next_waypoint until 0 or a waypoint already placed; position waypoints no route reaches form
/// a last route "unrouted" (in upload order). Without any AV Route, one route "main" holds every
/// position waypoint in upload order. Relative positions are north (relative_y_m) / east
/// (relative_x_m) of (origin_latitude_rad, origin_longitude_rad). Loiter waypoints become loiter
/// actions, payload/airframe/vehicle-specific waypoints the matching actions.
/// @param mission the plan (validated by the VSM).
/// @param origin_latitude_rad, origin_longitude_rad origin of relative positions [rad].
/// @param error receives why it cannot be converted (may be null).
/// @return the avsim mission, or nullopt (error set) when it fails avsim's validation.
std::optional<avsim::Mission> to_avsim_mission(const vsm::Mission& mission,
                                               double origin_latitude_rad,
                                               double origin_longitude_rad, std::string* error);

/// Convert an avsim mission to a vsm one: per route an AV Route (route ID = name, type Flight),
/// then per waypoint a Position Waypoint (next_waypoint made explicit; 0 after the last) and one
/// item per action.
/// @param mission the avsim mission.
/// @param mission_id the Mission ID.
/// @return the plan.
vsm::Mission to_vsm_mission(const avsim::Mission& mission, const std::string& mission_id);

/// @return the Flight Path Control Mode reported for an avsim mode (Manual: NoMode).
vsm::FlightPathControlMode to_vsm_mode(avsim::FlightMode mode);

/// vsm::VehicleInterface over one avsim::SimulatedVehicle (see file comment).
/// #104 (Ed 2) Landing Gear State as this VSM reports it (the public list gives no values):
/// 0 the aircraft has no gear, 1 down, 2 up, 3 in transit (gear/gear-pos-norm).
inline constexpr std::uint8_t kLandingGearNone = 0;
inline constexpr std::uint8_t kLandingGearDown = 1;
inline constexpr std::uint8_t kLandingGearUp = 2;
inline constexpr std::uint8_t kLandingGearInTransit = 3;

class SimulatedVehicleAdapter final : public vsm::VehicleInterface {
 public:
  /// @param vehicle the simulated vehicle; must outlive the adapter.
  /// @param vehicle_id STANAG Vehicle ID (not 0 or broadcast).
  /// @param epoch_unix_s Unix time [s] of simulation time 0 (for waypoint times).
  SimulatedVehicleAdapter(avsim::SimulatedVehicle& vehicle, std::uint32_t vehicle_id,
                          double epoch_unix_s);

  /// Compare subsystem health with the last call and queue an alert (#1100) per change. Call
  /// after each world step (or less often).
  void update();
  /// Lets update() report what the world keeps for this vehicle: a formation that cannot be
  /// flown (LeaderTooFast / LeaderTooSlow / LeaderLost: a Caution #1100 on VsmStatus, warning
  /// ID 1001, cleared when back on station) and the impact point of each store it released (a
  /// #1100 on Payload, DisplayForFixedTime, warning ID 2000 + station). See docs/avsim-vsm.md.
  /// @param world the world holding the vehicle (must outlive the adapter), or null.
  void attach_world(const avsim::World* world) {
    world_ = world;
    command_world_ = nullptr;
  }
  /// Same, and lets the CUCS command the world for this vehicle: follow the lead (the #42
  /// vehicle-specific mode kFollowTheLeadMode, #2100), store releases (#203, #804 on a
  /// dispensable station) and target designation by id (#2101). Call before the VSM's
  /// add_vehicle() (the capabilities include the follow mode only then).
  /// @param world the world holding the vehicle (must outlive the adapter), or null.
  void attach_world(avsim::World* world) {
    world_ = world;
    command_world_ = world;
  }
  /// @return the vehicle adapted.
  [[nodiscard]] const avsim::SimulatedVehicle& vehicle() const { return vehicle_; }
  /// @return the ID.
  [[nodiscard]] std::uint32_t vehicle_id() const { return vehicle_id_; }

  [[nodiscard]] vsm::VehicleIdentity identity() const override;
  [[nodiscard]] vsm::VehicleCapabilities capabilities() const override;
  [[nodiscard]] vsm::InertialStates inertial_states() const override;
  [[nodiscard]] vsm::AirAndGroundRelativeStates air_and_ground_relative_states() const override;
  [[nodiscard]] vsm::BodyRelativeSensedStates body_relative_sensed_states() const override;
  [[nodiscard]] vsm::VehicleOperatingStates operating_states() const override;
  [[nodiscard]] std::vector<vsm::EngineOperatingStates> engine_states() const override;
  [[nodiscard]] vsm::VehicleOperatingModeReport operating_mode() const override;
  [[nodiscard]] vsm::VehicleLightsState lights_state() const override;
  [[nodiscard]] vsm::FlightTerminationModeReport flight_termination_report() const override;
  [[nodiscard]] vsm::FromToNextWaypointStates waypoint_states() const override;
  [[nodiscard]] vsm::VehicleConfiguration vehicle_configuration() const override;
  [[nodiscard]] std::vector<vsm::SubsystemStatusReport> subsystem_reports() const override;
  void take_subsystem_alerts(std::vector<vsm::SubsystemStatusAlert>& out) override;
  /// #302 of a payload station: the avsim gimbal's actual angles, FOV, image centre (Image
  /// Position valid only when avsim says so: not beyond the field of regard, not obstructed,
  /// on the terrain), pointing mode, rangefinder range.
  [[nodiscard]] vsm::EoIrLaserOperatingState payload_state(int station) const override;
  /// #304 of a store station (VehicleSetup::stores): stores remaining, the last release's state
  /// (Loaded / Falling / Impacted / Empty) and its impact point.
  [[nodiscard]] vsm::StoresManagementStatus stores_state(int station) const override;

  [[nodiscard]] vsm::CommandResult set_operating_mode(vsm::FlightPathControlMode mode) override;
  [[nodiscard]] vsm::CommandResult steer(const vsm::VehicleSteeringCommand& command) override;
  [[nodiscard]] vsm::CommandResult configure_loiter(
      const vsm::LoiterConfiguration& command) override;
  [[nodiscard]] vsm::CommandResult command_engine(const vsm::EngineCommand& command) override;
  [[nodiscard]] vsm::CommandResult set_lights(const vsm::VehicleLightsCommand& command) override;
  [[nodiscard]] vsm::CommandResult command_flight_termination(
      const vsm::FlightTerminationCommand& command) override;
  [[nodiscard]] vsm::CommandResult configure_vehicle(
      const vsm::VehicleConfigurationCommand& command) override;
  /// #200: kept per station; its values feed the pointing mode in force (angles, slew rates, the
  /// stare point; target slaved: the player nearest to its stare point, within 500 m); zoom:
  /// UseFov sets the output camera's horizontal FOV, ZoomIn/ZoomOut drive it to the narrowest /
  /// widest at the camera's zoom rate. A refused value (outside the field of regard or the zoom
  /// range, no target there) answers Rejected and changes nothing (last_payload_refusal()).
  [[nodiscard]] vsm::CommandResult steer_payload(const vsm::PayloadSteeringCommand& command) override;
  /// #201: System Operating Mode, Image Output, the pointing mode (with the station's last #200
  /// values: without a #200, angles keep the present ones and a stare/track uses the present
  /// image centre), the laser rangefinder (Addressed Sensor with the laser bit: Fire Laser != 0
  /// fires, 0 stops).
  [[nodiscard]] vsm::CommandResult command_eo_ir(const vsm::EoIrLaserPayloadCommand& command) override;
  /// #203: releases one store from each addressed station (World::release_store). Without a
  /// commanding world: Unsupported; a station with no store left: Rejected with a #1100
  /// (warning ID 2100 + station).
  [[nodiscard]] vsm::CommandResult command_stores(const vsm::StoresManagementCommand& command) override;
  /// #2101: the player or vehicle (by avsim id) that target-slaved pointing of the stations
  /// tracks from now on (applied at once to a station in TargetSlaved); an empty id restores
  /// the nearest-to-the-#200-point rule. Unknown id or a station without a gimbal: Rejected
  /// with a #1100 (warning ID 2100 + station), nothing changed.
  [[nodiscard]] vsm::CommandResult designate_target(const vsm::TargetDesignationCommand& command) override;
  /// #2100: sets the leader (a world vehicle or player, by avsim id) and the offset; applied at
  /// once while the vehicle follows. Unknown leader, itself, or an offset out of range
  /// (FormationOffset::validate()): Rejected with a #1100 (warning ID 1002), nothing changed.
  [[nodiscard]] vsm::CommandResult command_follow(const vsm::FollowTheLeadCommand& command) override;
  /// @return why the last payload command was refused (empty if none).
  [[nodiscard]] const std::string& last_payload_refusal() const { return last_payload_refusal_; }

  [[nodiscard]] vsm::CommandResult load_mission(const vsm::Mission& mission) override;
  [[nodiscard]] vsm::Mission current_mission() const override;
  [[nodiscard]] vsm::CommandResult clear_mission() override;
  /// The controlling CUCS went silent: begins avsim's LinkLoss failure (return home when the
  /// scenario says so); the next mode, steering or mission command ends it.
  void on_link_loss(const vsm::LinkLossEvent& event) override;

 private:
  avsim::LoiterPattern loiter_pattern_here() const;
  /// The runway an Autoland Engage lands on: the last leg of the mission's approach route
  /// (#801 Route Type 1; the threshold at its last waypoint, the heading of that leg), matched
  /// to a runway of the vehicle's terrain within 200 m when one is there (its length, width and
  /// elevation), else the terrain's runway nearest to the vehicle. nullopt (and `why`) if none.
  std::optional<avsim::Runway> landing_runway(std::string* why) const;
  void refuse_with_alert(const std::string& text);
  vsm::CommandResult launch();  // #42 Launch (launch.cpp's take-off or catapult)
  void refusal_alert(const std::string& text);
  void note_contact();

  vsm::CommandResult payload_result(avsim::PayloadCommandResult r, int station);
  std::optional<avsim::PayloadCommand> pointing_command(int station, avsim::PointingMode p) const;

  avsim::SimulatedVehicle& vehicle_;
  std::map<int, vsm::PayloadSteeringCommand> steering_;  // last #200 per station
  std::string last_payload_refusal_;
  std::uint32_t vehicle_id_;
  double epoch_unix_s_;
  vsm::Mission mission_;  // what was uploaded (downloads send it back identical)
  vsm::LoiterConfiguration loiter_{};
  bool loiter_configured_{false};
  std::optional<avsim::FlightDirectorCommand> pending_fd_;
  int pending_waypoint_{0};
  std::uint8_t last_termination_mode_{0};
  std::vector<avsim::HealthState> last_health_;
  std::vector<vsm::SubsystemStatusAlert> alerts_;
  bool link_loss_injected_{false};
  const avsim::World* world_{nullptr};
  avsim::World* command_world_{nullptr};   // set by attach_world(World*)
  std::map<int, std::string> designated_;  // #2101 target per station
  std::optional<std::string> follow_leader_;  // #2100 (or the scenario's follow)
  avsim::FormationOffset follow_offset_{};
  bool following() const;
  vsm::CommandResult start_follow();
  void follow_refusal(const std::string& text);
  void store_refusal(int station, const std::string& text);
  bool is_store_station(int station) const;
  avsim::FormationState last_formation_{avsim::FormationState::Inactive};
  std::size_t impacts_seen_{0};
  void report_world();
};

}  // namespace avsim_vsm
