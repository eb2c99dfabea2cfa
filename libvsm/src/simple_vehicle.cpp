// SimpleVehicle: stores commands and reports them back.
#include "vsm/simple_vehicle.hpp"

#include <algorithm>
#include <utility>

namespace vsm {

const char* to_string(CommandResult r) {
  switch (r) {
    case CommandResult::Accepted: return "Accepted";
    case CommandResult::Unsupported: return "Unsupported";
    case CommandResult::Rejected: return "Rejected";
  }
  return "unnamed";
}

bool VehicleCapabilities::supports(FlightPathControlMode mode) const {
  return std::find(modes.begin(), modes.end(), mode) != modes.end();
}

bool VehicleCapabilities::supports(LoiterType type) const {
  return loiter_types.empty() ||
         std::find(loiter_types.begin(), loiter_types.end(), type) != loiter_types.end();
}

const PayloadStation* VehicleCapabilities::find_station(int station) const {
  for (const auto& p : payloads) {
    if (p.station == station) return &p;
  }
  return nullptr;
}

CommandResult VehicleInterface::set_mode_preference(const ModePreferenceCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::steer_payload(const PayloadSteeringCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::command_eo_ir(const EoIrLaserPayloadCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::command_payload_bay(const PayloadBayCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::command_stores(const StoresManagementCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::designate_target(const TargetDesignationCommand&) {
  return CommandResult::Unsupported;
}
CommandResult VehicleInterface::command_follow(const FollowTheLeadCommand&) {
  return CommandResult::Unsupported;
}
StoresManagementStatus VehicleInterface::stores_state(int station) const {
  StoresManagementStatus s;
  s.station.add(station);
  s.state = StoreState::Empty;
  return s;
}
PayloadBayStatus VehicleInterface::payload_bay_state(int station) const {
  PayloadBayStatus s;
  s.station.add(station);
  return s;
}
bool PayloadStation::is_eo_ir() const {
  const PayloadType t = configuration.payload_type;
  return t == PayloadType::Eo || t == PayloadType::Ir || t == PayloadType::EoIr ||
         t == PayloadType::FixedCamera;
}
std::vector<MissionItem> VehicleInterface::mission_waypoint(std::uint16_t waypoint_number) const {
  return current_mission().waypoint_items(waypoint_number);
}

SimpleVehicle::SimpleVehicle(VehicleIdentity identity, VehicleCapabilities capabilities)
    : identity_(std::move(identity)), capabilities_(std::move(capabilities)) {
  for (int e = 0; e < capabilities_.engine_count; ++e) {
    EngineOperatingStates s;
    s.engine_number = e;
    engines_.push_back(s);
  }
  for (const auto& p : capabilities_.payloads) {
    EoIrLaserOperatingState s;
    s.station.add(p.station);
    s.system_operating_mode = PayloadOperatingMode::Standby;
    s.horizontal_fov_rad = 0.5;
    s.vertical_fov_rad = 0.375;
    payload_states_.push_back(s);
    PayloadBayStatus b;
    b.station.add(p.station);
    bay_states_.push_back(b);
  }
  for (auto id : {SubsystemId::Engine, SubsystemId::Electrical, SubsystemId::Navigation,
                  SubsystemId::Payload}) {
    SubsystemStatusReport r;
    r.subsystem_id = id;
    r.state = SubsystemState::Nominal;
    subsystems_.push_back(r);
  }
  configuration_.number_of_engines = static_cast<std::uint8_t>(capabilities_.engine_count);
  operating_.current_propulsion_energy_percent = 100.0;
}

VehicleIdentity SimpleVehicle::default_identity(std::uint32_t vehicle_id) {
  VehicleIdentity id;
  id.vehicle_id = vehicle_id;
  id.vehicle_type = 60;
  id.vehicle_subtype = 1;
  id.tail_number = "AVSIM";
  id.atc_call_sign = "AVSIM";
  return id;
}

VehicleCapabilities SimpleVehicle::default_capabilities() {
  VehicleCapabilities c;
  c.modes = {FlightPathControlMode::FlightDirector, FlightPathControlMode::Waypoint,
             FlightPathControlMode::Loiter, FlightPathControlMode::Autopilot};
  for (int l = 2; l <= 5; ++l) c.levels.add(l);
  PayloadStation p;
  p.station = 1;
  p.configuration.payload_type = PayloadType::EoIr;
  p.eo_ir.eo_ir_type = "EOIR-SIM";
  p.eo_ir.eo_vertical_pixels = 1080;
  p.eo_ir.eo_horizontal_pixels = 1920;
  p.eo_ir.ir_vertical_pixels = 480;
  p.eo_ir.ir_horizontal_pixels = 640;
  p.eo_ir.field_of_regard_elevation_min_rad = -1.5708;
  p.eo_ir.field_of_regard_elevation_max_rad = 0.1745;
  p.eo_ir.field_of_regard_azimuth_min_rad = -3.1416;
  p.eo_ir.field_of_regard_azimuth_max_rad = 3.1416;
  c.payloads.push_back(p);
  c.engine_count = 1;
  return c;
}

void SimpleVehicle::set_subsystem_state(SubsystemId id, SubsystemState state) {
  auto it = std::find_if(subsystems_.begin(), subsystems_.end(),
                         [id](const SubsystemStatusReport& r) { return r.subsystem_id == id; });
  if (it == subsystems_.end()) {
    SubsystemStatusReport r;
    r.subsystem_id = id;
    subsystems_.push_back(r);
    it = subsystems_.end() - 1;
  }
  it->state = state;
  ++it->report_reference;
}

void SimpleVehicle::inject_alert(const SubsystemStatusAlert& alert) {
  alerts_.push_back(alert);
  set_subsystem_state(alert.subsystem_id, alert.priority);
}

void SimpleVehicle::take_subsystem_alerts(std::vector<SubsystemStatusAlert>& out) {
  out.insert(out.end(), alerts_.begin(), alerts_.end());
  alerts_.clear();
}

EoIrLaserOperatingState SimpleVehicle::payload_state(int station) const {
  for (const auto& s : payload_states_) {
    if (s.station.has(station)) return s;
  }
  return {};
}

PayloadBayStatus SimpleVehicle::payload_bay_state(int station) const {
  for (const auto& s : bay_states_) {
    if (s.station.has(station)) return s;
  }
  return VehicleInterface::payload_bay_state(station);
}

CommandResult SimpleVehicle::count(CommandResult r) {
  ++received_;
  if (r == CommandResult::Accepted) ++accepted_;
  return r;
}

CommandResult SimpleVehicle::set_operating_mode(FlightPathControlMode mode) {
  if (!capabilities_.supports(mode)) return count(CommandResult::Unsupported);
  mode_.mode = mode;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::steer(const VehicleSteeringCommand& c) {
  steering_ = c;
  operating_.altitude_command_type = c.altitude_command_type;
  operating_.heading_command_type = c.heading_command_type;
  operating_.commanded_altitude_m = c.commanded_altitude_m;
  operating_.altitude_type = c.altitude_type;
  operating_.commanded_heading_rad = c.commanded_heading_rad;
  operating_.commanded_course_rad = c.commanded_course_rad;
  operating_.commanded_turn_rate_rad_s = c.commanded_turn_rate_rad_s;
  operating_.commanded_roll_rate_rad_s = c.commanded_roll_rate_rad_s;
  operating_.commanded_roll_rad = c.commanded_roll_rad;
  operating_.commanded_speed_m_s = c.commanded_speed_m_s;
  operating_.speed_type = c.speed_type;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::configure_loiter(const LoiterConfiguration& c) {
  loiter_ = c;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::command_engine(const EngineCommand& c) {
  if (c.engine_number < 0 || c.engine_number >= static_cast<int>(engines_.size())) {
    return count(CommandResult::Unsupported);
  }
  auto& e = engines_[static_cast<std::size_t>(c.engine_number)];
  e.reported_engine_command = c.command;
  e.engine_status = c.command == EngineCommandType::Stop    ? EngineStatus::Stopped
                    : c.command == EngineCommandType::Start ? EngineStatus::Started
                                                            : EngineStatus::Running;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::set_lights(const VehicleLightsCommand& c) {
  lights_.lights = c.lights;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::command_flight_termination(const FlightTerminationCommand& c) {
  // Execute only from Arm, as a real termination system would.
  if (c.state == FlightTerminationState::Execute &&
      termination_.state == FlightTerminationState::Reset) {
    return count(CommandResult::Rejected);
  }
  termination_.state = c.state;
  termination_.mode = c.mode;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::configure_vehicle(const VehicleConfigurationCommand& c) {
  configuration_command_ = c;
  operating_.current_propulsion_energy_percent = c.initial_propulsion_energy_percent;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::set_mode_preference(const ModePreferenceCommand& c) {
  preference_.altitude_mode = c.altitude_mode;
  preference_.speed_mode = c.speed_mode;
  preference_.course_heading_mode = c.course_heading_mode;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::steer_payload(const PayloadSteeringCommand& c) {
  payload_steering_ = c;
  for (auto& s : payload_states_) {
    if ((s.station.bits() & c.station.bits()) == 0) continue;
    // Instant pointing, no gimbal dynamics: angles as commanded, FOV when zoom says UseFov,
    // the stare point as the image centre in lat/long slaved mode.
    s.centreline_azimuth_rad = c.centreline_azimuth_rad;
    s.centreline_elevation_rad = c.centreline_elevation_rad;
    if (c.zoom == ZoomCommand::UseFov) {
      s.horizontal_fov_rad = c.horizontal_fov_rad;
      s.vertical_fov_rad = c.vertical_fov_rad;
    }
    if (s.pointing_mode_state == PayloadPointingMode::LatLongSlaved) {
      s.image_position_valid = true;
      s.image_latitude_rad = c.latitude_rad;
      s.image_longitude_rad = c.longitude_rad;
      s.image_altitude_m = c.altitude_m;
    }
  }
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::command_eo_ir(const EoIrLaserPayloadCommand& c) {
  eo_ir_ = c;
  for (auto& s : payload_states_) {
    if ((s.station.bits() & c.station.bits()) == 0) continue;
    s.addressed_sensor = c.addressed_sensor;
    s.system_operating_mode = c.system_operating_mode;
    s.eo_camera_status = c.eo_sensor_mode;
    s.ir_polarity_status = c.ir_polarity;
    s.image_output_state = c.image_output;
    if (c.pointing_mode != PayloadPointingMode::NoValue) s.pointing_mode_state = c.pointing_mode;
    if (s.pointing_mode_state != PayloadPointingMode::LatLongSlaved) s.image_position_valid = false;
    s.preplanned_mode = c.preplanned_mode;
    s.laser_designator_code = c.laser_designator_code;
  }
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::command_payload_bay(const PayloadBayCommand& c) {
  bay_ = c;
  for (auto& s : bay_states_) {
    if ((s.station.bits() & c.station.bits()) != 0) s.door_status = c.doors;
  }
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::load_mission(const Mission& mission) {
  if (refuse_missions_) return count(CommandResult::Rejected);
  mission_ = mission;
  return count(CommandResult::Accepted);
}

CommandResult SimpleVehicle::clear_mission() {
  mission_ = Mission{};
  return count(CommandResult::Accepted);
}

}  // namespace vsm
