/// @file
/// vsm::VehicleInterface: everything a VSM needs from one vehicle, and nothing more. A real
/// autopilot, the simulator (libavsim glue) and vsm::SimpleVehicle implement it.
///
/// Contract:
/// - The VSM calls it only from the thread that drives the Vsm (Vsm::handle_datagram(),
///   Vsm::poll()), never concurrently. Calls must not block for long: the VSM is polled.
/// - Status getters return snapshots in the neutral message types (SI units, radians; see
///   "vsm/messages/vehicle_status.hpp" for frames). The VSM fills the message header (time,
///   IDs) itself.
/// - Commands reach the vehicle only from a CUCS that holds control at the needed level of
///   interoperability: the VSM has checked authorisation and value ranges (named enumerations,
///   finite numbers) before calling. Each command returns a CommandResult: Unsupported for a
///   command or mode the vehicle lacks, Rejected for a value it refuses; the VSM counts both.
/// - Missions: the VSM assembles uploads in its own incoming buffer and calls load_mission()
///   only with a complete, validated plan. The vehicle either takes the whole plan or refuses
///   it and keeps flying the current one.
///
///     class MyVehicle : public vsm::VehicleInterface { ... };
///     MyVehicle v; vsm::Vsm vsm{config, transport}; vsm.add_vehicle(v, vehicle_config);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vsm/messages/message.hpp"
#include "vsm/mission.hpp"

namespace vsm {

/// Outcome of a command given to a vehicle.
enum class CommandResult : std::uint8_t {
  Accepted,     ///< Done or in progress.
  Unsupported,  ///< The vehicle has no such command, mode, engine or station.
  Rejected      ///< The vehicle refuses the value in its current state.
};
/// @return the enumerator name.
const char* to_string(CommandResult r);

/// Identity of a vehicle, reported in Vehicle ID (#20) and the authorisation response (#21).
struct VehicleIdentity {
  std::uint32_t vehicle_id{0};       ///< Vehicle ID (most significant byte = Owning ID).
  std::uint16_t vehicle_type{0};     ///< Vehicle Type (Ed 2 list).
  std::uint16_t vehicle_subtype{0};  ///< Vehicle Subtype.
  std::string tail_number;           ///< Tail number (at most 15 characters on the wire).
  std::string mission_id;            ///< Mission ID (at most 19).
  std::string atc_call_sign;         ///< ATC call sign (at most 31).
  std::uint16_t configuration_checksum{0};  ///< Configuration checksum.
};

/// One payload station of a vehicle. The VSM answers #300 for every station (vsm_id,
/// stations_available and station filled by the VSM), #301 for the EO/IR ones (payload type
/// Eo, Ir, EoIr or FixedCamera), sends #302 for those periodically and #308 for the stations
/// whose configuration says StationDoor::Yes. Commands (#200, #201, #206) to a station not in
/// this list are refused (RefusalReason::NoSuchStation) before the vehicle sees them.
struct PayloadStation {
  int station{1};                          ///< Station number 1..32.
  PayloadConfiguration configuration;      ///< #300 content (station fields filled by the VSM).
  EoIrConfiguration eo_ir;                 ///< #301 content (station field filled by the VSM).
  /// @return whether this station reports #301/#302 (an EO, IR, EO/IR or fixed camera payload).
  [[nodiscard]] bool is_eo_ir() const;
  /// @return whether it is a dispensable (Payload Type 7) station: #203 / #304.
  [[nodiscard]] bool is_dispensable() const {
    return configuration.payload_type == PayloadType::Dispensable;
  }
  /// @return whether it has a payload bay door (#206/#308).
  [[nodiscard]] bool has_door() const { return configuration.station_door == StationDoor::Yes; }
};

/// What a vehicle can do.
struct VehicleCapabilities {
  /// Flight path control modes it accepts in a Vehicle Operating Mode Command (#42).
  std::vector<FlightPathControlMode> modes;
  /// Levels of interoperability it offers (2..5). LOI 3 needs a payload, LOI 5 launch/recovery.
  LoiSet levels;
  std::vector<PayloadStation> payloads;  ///< Payload stations.
  int engine_count{1};                   ///< Engines, numbered 0..engine_count-1 in #45/#105.
  /// Loiter types it can fly (#41 Loiter Configuration, #803 Loiter Waypoint). Empty: every
  /// named type (the behaviour before this field existed). A fixed-wing vehicle leaves Hover out.
  std::vector<LoiterType> loiter_types;
  /// @param mode a mode. @return whether it is in modes.
  [[nodiscard]] bool supports(FlightPathControlMode mode) const;
  /// @param type a loiter type. @return whether loiter_types is empty or holds it.
  [[nodiscard]] bool supports(LoiterType type) const;
  /// @param station 1..32. @return the station, or null when absent (valid while *this lives).
  [[nodiscard]] const PayloadStation* find_station(int station) const;
};

/// Why a CUCS lost contact, passed to VehicleInterface::on_link_loss().
struct LinkLossEvent {
  std::uint32_t cucs_id{0};          ///< The CUCS that went silent.
  double last_heard_s{0.0};          ///< When it was last heard, Unix seconds [s].
  double detected_s{0.0};            ///< When the VSM declared the loss, Unix seconds [s].
  bool had_vehicle_control{false};   ///< It held LOI 4/5 control of this vehicle.
  StationSet stations_lost;          ///< Payload stations it controlled.
};

/// The VSM's view of a vehicle (see file comment for the contract).
class VehicleInterface {
 public:
  VehicleInterface() = default;
  virtual ~VehicleInterface() = default;
  VehicleInterface(const VehicleInterface&) = delete;
  VehicleInterface& operator=(const VehicleInterface&) = delete;
  VehicleInterface(VehicleInterface&&) = delete;
  VehicleInterface& operator=(VehicleInterface&&) = delete;

  // ---- identity and capabilities ----------------------------------------------------------
  /// @return the identity (constant while the vehicle is registered with a VSM).
  [[nodiscard]] virtual VehicleIdentity identity() const = 0;
  /// @return the capabilities (constant while the vehicle is registered with a VSM).
  [[nodiscard]] virtual VehicleCapabilities capabilities() const = 0;

  // ---- status snapshots -------------------------------------------------------------------
  /// @return Inertial States (#101): WGS-84 position, NED velocity [m/s], Euler angles [rad].
  [[nodiscard]] virtual InertialStates inertial_states() const = 0;
  /// @return Air and Ground Relative States (#102).
  [[nodiscard]] virtual AirAndGroundRelativeStates air_and_ground_relative_states() const = 0;
  /// @return Body-Relative Sensed States (#103): body-axis accelerations and rates.
  [[nodiscard]] virtual BodyRelativeSensedStates body_relative_sensed_states() const = 0;
  /// @return Vehicle Operating States (#104): commanded values and energy.
  [[nodiscard]] virtual VehicleOperatingStates operating_states() const = 0;
  /// @return Engine Operating States (#105), one per engine.
  [[nodiscard]] virtual std::vector<EngineOperatingStates> engine_states() const = 0;
  /// @return Vehicle Operating Mode Report (#106): the active mode.
  [[nodiscard]] virtual VehicleOperatingModeReport operating_mode() const = 0;
  /// @return Vehicle Lights State (#107).
  [[nodiscard]] virtual VehicleLightsState lights_state() const = 0;
  /// @return Flight Termination Mode Report (#108).
  [[nodiscard]] virtual FlightTerminationModeReport flight_termination_report() const = 0;
  /// @return Mode Preference Report (#109). Default: all zero.
  [[nodiscard]] virtual ModePreferenceReport mode_preference_report() const { return {}; }
  /// @return From-To-Next Waypoint States (#110).
  [[nodiscard]] virtual FromToNextWaypointStates waypoint_states() const = 0;
  /// @return Vehicle Configuration (#100) (vsm_id is filled by the VSM).
  [[nodiscard]] virtual VehicleConfiguration vehicle_configuration() const = 0;
  /// @return the state of every subsystem (#1101).
  [[nodiscard]] virtual std::vector<SubsystemStatusReport> subsystem_reports() const = 0;
  /// Move the subsystem alerts raised since the last call (#1100; from the vehicle's own
  /// subsystems or injected failures) into out. The VSM sends each to every CUCS monitoring.
  /// @param out appended to.
  virtual void take_subsystem_alerts(std::vector<SubsystemStatusAlert>& out) = 0;
  /// @param station a station from capabilities() (an EO/IR one, PayloadStation::is_eo_ir()).
  /// @return its EO/IR/Laser Operating State (#302) (station field filled by the VSM): actual
  ///         angles and FOV, image centre with Image Position valid/not valid, laser range.
  [[nodiscard]] virtual EoIrLaserOperatingState payload_state(int station) const = 0;
  /// @param station a station from capabilities() with a door (PayloadStation::has_door()).
  /// @return its Payload Bay Status (#308) (station field filled by the VSM). Default: Closed.
  [[nodiscard]] virtual PayloadBayStatus payload_bay_state(int station) const;
  /// @param station a dispensable station from capabilities() (PayloadStation::is_dispensable()).
  /// @return its Stores Management System Status (#304 [U layout]) (station filled by the
  ///         VSM). Default: Empty.
  [[nodiscard]] virtual StoresManagementStatus stores_state(int station) const;

  // ---- commands (authorised and range-checked by the VSM) ---------------------------------
  /// Select a flight path control mode (#42). Modes outside capabilities().modes never arrive:
  /// the VSM refuses them first.
  [[nodiscard]] virtual CommandResult set_operating_mode(FlightPathControlMode mode) = 0;
  /// Steering (#43), whatever its altitude/heading/speed command types.
  [[nodiscard]] virtual CommandResult steer(const VehicleSteeringCommand& command) = 0;
  /// Loiter configuration (#41).
  [[nodiscard]] virtual CommandResult configure_loiter(const LoiterConfiguration& command) = 0;
  /// Engine command (#45).
  [[nodiscard]] virtual CommandResult command_engine(const EngineCommand& command) = 0;
  /// Lights (#44).
  [[nodiscard]] virtual CommandResult set_lights(const VehicleLightsCommand& command) = 0;
  /// Flight termination (#46).
  [[nodiscard]] virtual CommandResult command_flight_termination(
      const FlightTerminationCommand& command) = 0;
  /// Vehicle configuration (#40).
  [[nodiscard]] virtual CommandResult configure_vehicle(
      const VehicleConfigurationCommand& command) = 0;
  /// Mode preference (#48). Default: Unsupported.
  [[nodiscard]] virtual CommandResult set_mode_preference(const ModePreferenceCommand& command);
  /// Payload steering (#200) for the stations in command.station: every one exists in
  /// capabilities().payloads and is controlled (LOI 3) by the sending CUCS; the numbers are
  /// finite and the enumerations named. What it means depends on the pointing mode last set by
  /// #201 (angles, slew rates, stare point). Default: Unsupported.
  [[nodiscard]] virtual CommandResult steer_payload(const PayloadSteeringCommand& command);
  /// EO/IR/laser command (#201) for the stations in command.station (checked as for #200).
  /// Default: Unsupported.
  [[nodiscard]] virtual CommandResult command_eo_ir(const EoIrLaserPayloadCommand& command);
  /// Payload bay doors (#206) for the stations in command.station (checked as for #200; each
  /// has a door). Default: Unsupported.
  [[nodiscard]] virtual CommandResult command_payload_bay(const PayloadBayCommand& command);
  /// Stores Management System Command (#203 [U layout]) for the stations in command.station
  /// (checked as for #200; each is dispensable). Default: Unsupported.
  [[nodiscard]] virtual CommandResult command_stores(const StoresManagementCommand& command);
  /// Target Designation Command (#2101, VSM specific) for the stations in command.station
  /// (checked as for #200): the player target-slaved pointing tracks. Default: Unsupported.
  [[nodiscard]] virtual CommandResult designate_target(const TargetDesignationCommand& command);
  /// Follow-the-Lead Command (#2100, VSM specific): leader and offset (LOI 4 control, finite
  /// numbers checked by the VSM). Default: Unsupported.
  [[nodiscard]] virtual CommandResult command_follow(const FollowTheLeadCommand& command);

  // ---- mission ----------------------------------------------------------------------------
  /// Replace the current mission with a complete, validated plan (the VSM's incoming buffer).
  /// On anything but Accepted the vehicle keeps its current mission unchanged.
  [[nodiscard]] virtual CommandResult load_mission(const Mission& mission) = 0;
  /// @return the mission the vehicle flies (what a download sends back).
  [[nodiscard]] virtual Mission current_mission() const = 0;
  /// Clear the current mission.
  [[nodiscard]] virtual CommandResult clear_mission() = 0;
  /// @param waypoint_number a position waypoint number.
  /// @return the items of that waypoint in the current mission (default: from current_mission()).
  [[nodiscard]] virtual std::vector<MissionItem> mission_waypoint(
      std::uint16_t waypoint_number) const;

  // ---- link ---------------------------------------------------------------------------------
  /// A CUCS went silent past the VSM's timeout and lost what it controlled. The vehicle applies
  /// its own link-loss behaviour (e.g. loiter, return home).
  virtual void on_link_loss(const LinkLossEvent& event) = 0;
};

}  // namespace vsm
