/// @file
/// vsm::SimpleVehicle: a VehicleInterface that integrates nothing. It stores every command and
/// reports it back in its status (mode, lights, termination, engine command, commanded values,
/// loiter configuration, energy), keeps a mission, records link losses, and lets a test set any
/// status snapshot or inject subsystem alerts. Used by tests, benchmarks and demos.
///
///     vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(0x07000101)};
///     v.inject_alert(alert);                   // reaches every monitoring CUCS on the next poll
///     auto mode = v.operating_mode().mode;     // what the last #42 selected
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "vsm/vehicle_interface.hpp"

namespace vsm {

/// A vehicle that stores commands and reports them back (see file comment).
class SimpleVehicle final : public VehicleInterface {
 public:
  /// @param identity its identity.
  /// @param capabilities its capabilities (default_capabilities() when omitted).
  explicit SimpleVehicle(VehicleIdentity identity,
                         VehicleCapabilities capabilities = default_capabilities());

  /// @return an identity with the given ID, type 60, tail "AVSIM", call sign "AVSIM".
  static VehicleIdentity default_identity(std::uint32_t vehicle_id);
  /// @return modes Flight Director, Waypoint, Loiter, Autopilot; LOI 2-5; one EO/IR payload at
  ///         station 1; one engine.
  static VehicleCapabilities default_capabilities();

  // ---- test controls ----------------------------------------------------------------------
  void set_inertial_states(const InertialStates& s) { inertial_ = s; }  ///< Next #101.
  void set_air_and_ground_relative_states(const AirAndGroundRelativeStates& s) { air_ = s; }  ///< #102
  void set_body_relative_sensed_states(const BodyRelativeSensedStates& s) { body_ = s; }  ///< #103
  void set_waypoint_states(const FromToNextWaypointStates& s) { waypoints_ = s; }  ///< #110
  void set_vehicle_configuration(const VehicleConfiguration& c) { configuration_ = c; }  ///< #100
  /// Set a subsystem state (#1101); its report reference is incremented.
  void set_subsystem_state(SubsystemId id, SubsystemState state);
  /// Queue an alert (an injected failure) and set that subsystem to the alert priority; the
  /// VSM takes it on its next poll.
  void inject_alert(const SubsystemStatusAlert& alert);
  /// Make load_mission() refuse (Rejected) while true.
  void set_refuse_missions(bool refuse) { refuse_missions_ = refuse; }

  // ---- what was commanded -----------------------------------------------------------------
  /// @return the last steering command, if any.
  [[nodiscard]] const std::optional<VehicleSteeringCommand>& last_steering() const {
    return steering_;
  }
  /// @return the last loiter configuration, if any.
  [[nodiscard]] const std::optional<LoiterConfiguration>& last_loiter() const { return loiter_; }
  /// @return the last payload steering command, if any.
  [[nodiscard]] const std::optional<PayloadSteeringCommand>& last_payload_steering() const {
    return payload_steering_;
  }
  /// @return the last EO/IR command, if any.
  [[nodiscard]] const std::optional<EoIrLaserPayloadCommand>& last_eo_ir() const { return eo_ir_; }
  /// @return the last payload bay command, if any.
  [[nodiscard]] const std::optional<PayloadBayCommand>& last_payload_bay() const { return bay_; }
  /// @return the last vehicle configuration command, if any.
  [[nodiscard]] const std::optional<VehicleConfigurationCommand>& last_configuration_command()
      const {
    return configuration_command_;
  }
  /// @return link losses reported, oldest first.
  [[nodiscard]] const std::vector<LinkLossEvent>& link_losses() const { return link_losses_; }
  /// @return commands accepted (every kind, missions included).
  [[nodiscard]] std::size_t commands_accepted() const { return accepted_; }
  /// @return commands the VSM passed on, accepted or not.
  [[nodiscard]] std::size_t commands_received() const { return received_; }

  // ---- VehicleInterface -------------------------------------------------------------------
  [[nodiscard]] VehicleIdentity identity() const override { return identity_; }
  [[nodiscard]] VehicleCapabilities capabilities() const override { return capabilities_; }
  [[nodiscard]] InertialStates inertial_states() const override { return inertial_; }
  [[nodiscard]] AirAndGroundRelativeStates air_and_ground_relative_states() const override {
    return air_;
  }
  [[nodiscard]] BodyRelativeSensedStates body_relative_sensed_states() const override {
    return body_;
  }
  [[nodiscard]] VehicleOperatingStates operating_states() const override { return operating_; }
  [[nodiscard]] std::vector<EngineOperatingStates> engine_states() const override {
    return engines_;
  }
  [[nodiscard]] VehicleOperatingModeReport operating_mode() const override { return mode_; }
  [[nodiscard]] VehicleLightsState lights_state() const override { return lights_; }
  [[nodiscard]] FlightTerminationModeReport flight_termination_report() const override {
    return termination_;
  }
  [[nodiscard]] ModePreferenceReport mode_preference_report() const override {
    return preference_;
  }
  [[nodiscard]] FromToNextWaypointStates waypoint_states() const override { return waypoints_; }
  [[nodiscard]] VehicleConfiguration vehicle_configuration() const override {
    return configuration_;
  }
  [[nodiscard]] std::vector<SubsystemStatusReport> subsystem_reports() const override {
    return subsystems_;
  }
  void take_subsystem_alerts(std::vector<SubsystemStatusAlert>& out) override;
  [[nodiscard]] EoIrLaserOperatingState payload_state(int station) const override;
  [[nodiscard]] PayloadBayStatus payload_bay_state(int station) const override;

  [[nodiscard]] CommandResult set_operating_mode(FlightPathControlMode mode) override;
  [[nodiscard]] CommandResult steer(const VehicleSteeringCommand& command) override;
  [[nodiscard]] CommandResult configure_loiter(const LoiterConfiguration& command) override;
  [[nodiscard]] CommandResult command_engine(const EngineCommand& command) override;
  [[nodiscard]] CommandResult set_lights(const VehicleLightsCommand& command) override;
  [[nodiscard]] CommandResult command_flight_termination(
      const FlightTerminationCommand& command) override;
  [[nodiscard]] CommandResult configure_vehicle(
      const VehicleConfigurationCommand& command) override;
  [[nodiscard]] CommandResult set_mode_preference(const ModePreferenceCommand& command) override;
  [[nodiscard]] CommandResult steer_payload(const PayloadSteeringCommand& command) override;
  [[nodiscard]] CommandResult command_eo_ir(const EoIrLaserPayloadCommand& command) override;
  [[nodiscard]] CommandResult command_payload_bay(const PayloadBayCommand& command) override;

  [[nodiscard]] CommandResult load_mission(const Mission& mission) override;
  [[nodiscard]] Mission current_mission() const override { return mission_; }
  [[nodiscard]] CommandResult clear_mission() override;
  void on_link_loss(const LinkLossEvent& event) override { link_losses_.push_back(event); }

 private:
  CommandResult count(CommandResult r);
  VehicleIdentity identity_;
  VehicleCapabilities capabilities_;
  InertialStates inertial_;
  AirAndGroundRelativeStates air_;
  BodyRelativeSensedStates body_;
  VehicleOperatingStates operating_;
  std::vector<EngineOperatingStates> engines_;
  VehicleOperatingModeReport mode_;
  VehicleLightsState lights_;
  FlightTerminationModeReport termination_;
  ModePreferenceReport preference_;
  FromToNextWaypointStates waypoints_;
  VehicleConfiguration configuration_;
  std::vector<SubsystemStatusReport> subsystems_;
  std::vector<SubsystemStatusAlert> alerts_;
  std::vector<EoIrLaserOperatingState> payload_states_;
  std::vector<PayloadBayStatus> bay_states_;
  std::optional<VehicleSteeringCommand> steering_;
  std::optional<LoiterConfiguration> loiter_;
  std::optional<PayloadSteeringCommand> payload_steering_;
  std::optional<EoIrLaserPayloadCommand> eo_ir_;
  std::optional<PayloadBayCommand> bay_;
  std::optional<VehicleConfigurationCommand> configuration_command_;
  std::vector<LinkLossEvent> link_losses_;
  Mission mission_;
  bool refuse_missions_{false};
  std::size_t accepted_{0};
  std::size_t received_{0};
};

}  // namespace vsm
