// Test helper: one message of every kind with every field set to a non-default value. Values
// are exactly representable as IEEE floats (k + 0.25, k + 0.5 ...) so that an Ed 2.5 round trip
// (F4/D8 fields) must reproduce them bit for bit; integer-degree and whole-second fields use
// whole numbers. A field the codec forgets to send comes back as its default and fails the test.
#pragma once

#include <numbers>
#include <vector>

#include "vsm/messages/message.hpp"

namespace vsm_test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline vsm::InertialStates sample_inertial_states() {
  vsm::InertialStates m;
  m.latitude_rad = 1.00377;          // 57.512 deg
  m.longitude_rad = 0.381948;        // 21.884 deg
  m.altitude_m = 1500.25;
  m.altitude_type = vsm::AltitudeType::Agl;
  m.u_speed_m_s = 62.5;
  m.v_speed_m_s = -35.25;
  m.w_speed_m_s = -2.5;
  m.u_accel_m_s2 = 0.75;
  m.v_accel_m_s2 = -0.5;
  m.w_accel_m_s2 = 1.25;
  m.roll_rad = 0.125;
  m.pitch_rad = -0.0625;
  m.heading_rad = 2.5;
  m.roll_rate_rad_s = 0.25;
  m.pitch_rate_rad_s = -0.125;
  m.turn_rate_rad_s = 0.0625;
  m.magnetic_variation_rad = -0.09375;
  return m;
}

inline vsm::AirAndGroundRelativeStates sample_air_and_ground() {
  vsm::AirAndGroundRelativeStates m;
  m.angle_of_attack_rad = 0.0625;
  m.sideslip_rad = -0.03125;
  m.true_airspeed_m_s = 71.5;
  m.indicated_airspeed_m_s = 66.25;
  m.outside_air_temperature_k = 281.5;
  m.u_wind_m_s = -4.25;
  m.v_wind_m_s = 3.75;
  m.altimeter_setting_pa = 101320.0;
  m.barometric_altitude_m = 1498.5;
  m.barometric_altitude_rate_m_s = -1.5;
  m.pressure_altitude_m = 1510.25;
  m.agl_altitude_m = 1476.5;
  m.wgs84_altitude_m = 1500.75;
  m.u_ground_m_s = 60.25;
  m.v_ground_m_s = -30.5;
  return m;
}

inline vsm::BodyRelativeSensedStates sample_body_relative() {
  vsm::BodyRelativeSensedStates m;
  m.x_body_accel_m_s2 = 0.125;
  m.y_body_accel_m_s2 = -0.0625;
  m.z_body_accel_m_s2 = 9.75;
  m.roll_rate_rad_s = 0.0625;
  m.pitch_rate_rad_s = -0.03125;
  m.yaw_rate_rad_s = 0.015625;
  return m;
}

// Every field of both editions set (Ed 2 only carries some of them; see the tests).
inline vsm::VehicleOperatingStates sample_operating_states() {
  vsm::VehicleOperatingStates m;
  m.commanded_altitude_m = 1200.5;
  m.altitude_type = vsm::AltitudeType::Wgs84;
  m.commanded_heading_rad = 1.5;
  m.commanded_course_rad = -1.25;
  m.commanded_turn_rate_rad_s = 0.0625;
  m.commanded_roll_rate_rad_s = 0.25;
  m.commanded_speed_m_s = 65.5;
  m.speed_type = vsm::SpeedType::True;
  m.power_level_percent = 74.0;
  m.bingo_energy_percent = 20.0;
  m.current_propulsion_energy_percent = 55.5;
  m.energy_usage_rate_percent_s = 0.125;
  m.commanded_roll_rad = -0.375;
  m.altitude_command_type = vsm::AltitudeCommandType::RateLimitedAltitude;
  m.heading_command_type = vsm::HeadingCommandType::HeadingAndCourse;
  m.vehicle_state = vsm::VehicleState::PreLaunch;
  m.thrust_direction_rad = 0.5;
  m.thrust_percent = 71.0;
  m.flap_deployment_rad = 10.0 * kDeg;
  m.speed_brake_rad = -5.0 * kDeg;
  m.landing_gear_state = 2;
  return m;
}

// One message of every kind (in MessageKind order), every field non-default.
inline std::vector<vsm::Message> all_sample_messages() {
  using namespace vsm;
  std::vector<Message> out;
  {
    CucsAuthorisationRequest m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.vehicle_type = 60;
    m.vehicle_subtype = 3; m.requested_loi.add(2); m.requested_loi.add(4);
    m.controlled_station = StationSet::from_bits(0x5); 
    m.controlled_station_mode = ControlledStationMode::OverrideControl;
    m.wait_for_data_link_transition = 1;
    out.emplace_back(m);
  }
  {
    VehicleId m;
    m.vsm_id = 0x07000001; m.vehicle_id_update = 0x07000101; m.vehicle_type = 60;
    m.vehicle_subtype = 7; m.owning_id = 7; m.tail_number = "AVSIM-001";
    m.mission_id = "DEMO MISSION"; m.atc_call_sign = "AVSIM ONE"; m.configuration_checksum = 0xBEEF;
    out.emplace_back(m);
  }
  {
    VsmAuthorisationResponse m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.loi_authorised.add(2);
    m.loi_authorised.add(3); m.loi_authorised.add(4); m.loi_authorised.add(5);
    m.loi_granted.add(4); m.controlled_station = StationSet::from_bits(0x1);
    m.controlled_station_mode = ControlStatus::InControl; m.vehicle_type = 60; m.vehicle_subtype = 3;
    out.emplace_back(m);
  }
  { VehicleConfigurationCommand m; m.initial_propulsion_energy_percent = 87.5; out.emplace_back(m); }
  {
    LoiterConfiguration m;
    m.loiter_type = LoiterType::Racetrack; m.radius_m = 350.5; m.length_m = 1200.25;
    m.bearing_rad = 0.75; m.direction = LoiterDirection::CounterClockwise; m.altitude_m = 800.5;
    m.altitude_type = AltitudeType::Agl; m.speed_m_s = 30.25; m.speed_type = SpeedType::Ground;
    out.emplace_back(m);
  }
  { VehicleOperatingModeCommand m; m.mode = FlightPathControlMode::Loiter; out.emplace_back(m); }
  {
    VehicleSteeringCommand m;
    m.altitude_command_type = AltitudeCommandType::VerticalSpeed; m.commanded_altitude_m = 1000.5;
    m.commanded_vertical_speed_m_s = -2.25; m.heading_command_type = HeadingCommandType::Roll;
    m.commanded_heading_rad = 1.25; m.commanded_course_rad = 1.125; m.commanded_turn_rate_rad_s = 0.0625;
    m.commanded_roll_rate_rad_s = 0.125; m.commanded_roll_rad = -0.25; m.commanded_speed_m_s = 40.5;
    m.speed_type = SpeedType::True; m.commanded_waypoint_number = 12; m.altimeter_setting_pa = 101325.0;
    m.altitude_type = AltitudeType::Pressure; m.loiter_latitude_rad = 0.9012345678901;
    m.loiter_longitude_rad = -0.1234567890123;
    out.emplace_back(m);
  }
  { VehicleLightsCommand m; m.lights = 0x0013; out.emplace_back(m); }
  { EngineCommand m; m.engine_number = 2; m.command = EngineCommandType::Enable; out.emplace_back(m); }
  {
    FlightTerminationCommand m;
    m.state = FlightTerminationState::Arm; m.mode = 3;
    out.emplace_back(m);
  }
  {
    ModePreferenceCommand m;
    m.altitude_mode = 1; m.speed_mode = 2; m.course_heading_mode = 3;
    out.emplace_back(m);
  }
  {
    VehicleConfiguration m;
    m.vsm_id = 0x07000001; m.configuration_id = 42; m.propulsion_fuel_capacity_kg = 55.5;
    m.propulsion_battery_capacity_j = 3.6e6; m.max_indicated_airspeed_m_s = 80.5;
    m.optimum_cruise_indicated_airspeed_m_s = 45.25; m.optimum_endurance_indicated_airspeed_m_s = 35.75;
    m.max_load_factor_g = 4.5; m.gross_weight_kg = 210.5; m.x_cg_m = 1.375; m.number_of_engines = 1;
    out.emplace_back(m);
  }
  out.emplace_back(sample_inertial_states());
  out.emplace_back(sample_air_and_ground());
  out.emplace_back(sample_body_relative());
  {
    // Ed 2 has no bingo energy, vehicle state or thrust: leave them default here.
    VehicleOperatingStates m = sample_operating_states();
    m.bingo_energy_percent = 0; m.vehicle_state = VehicleState::Unknown;
    m.thrust_direction_rad = 0; m.thrust_percent = 0;
    using F = VehicleOperatingStates::Field;
    m.present.clear(F::BingoEnergy); m.present.clear(F::VehicleState);
    m.present.clear(F::ThrustDirection); m.present.clear(F::Thrust);
    out.emplace_back(m);
  }
  {
    EngineOperatingStates m;
    m.engine_number = 1; m.engine_status = EngineStatus::Running;
    m.reported_engine_command = EngineCommandType::Start; m.engine_power_setting_percent = 82.5;
    m.engine_speed_rad_s = 650.25; m.engine_speed_status = 1; m.output_power_status = 2;
    m.engine_body_temperature_status = 3; m.exhaust_gas_temperature_status = 4;
    m.coolant_temperature_status = 5; m.lubricant_pressure_status = 6;
    m.lubricant_temperature_status = 7; m.fire_detection_sensor_status = 8;
    out.emplace_back(m);
  }
  { VehicleOperatingModeReport m; m.mode = FlightPathControlMode::Waypoint; out.emplace_back(m); }
  { VehicleLightsState m; m.lights = 0x0201; out.emplace_back(m); }
  {
    FlightTerminationModeReport m;
    m.state = FlightTerminationState::Execute; m.mode = 9;
    out.emplace_back(m);
  }
  {
    ModePreferenceReport m;
    m.altitude_mode = 4; m.speed_mode = 5; m.course_heading_mode = 6;
    out.emplace_back(m);
  }
  {
    FromToNextWaypointStates m;
    m.altitude_type = AltitudeType::Wgs84; m.speed_type = SpeedType::Ground;
    m.from = {0.901, 0.301, 500.5, 0.0, 1777443100.5, 1};
    m.to = {0.902, 0.302, 600.25, 35.5, 1777443200.25, 2};
    m.next = {0.903, 0.303, 700.75, 36.5, 1777443300.75, 3};
    out.emplace_back(m);
  }
  {
    PayloadSteeringCommand m;
    m.station = StationSet::from_bits(0x1); m.centreline_azimuth_rad = 0.5;
    m.centreline_elevation_rad = -0.25; m.zoom = ZoomCommand::ZoomIn; m.horizontal_fov_rad = 0.375;
    m.vertical_fov_rad = 0.25; m.horizontal_slew_rate_rad_s = 0.125; m.vertical_slew_rate_rad_s = -0.125;
    m.latitude_rad = 0.9001; m.longitude_rad = 0.3001; m.altitude_m = 120.5;
    m.altitude_type = AltitudeType::Agl; m.focus = 3; m.focus_type = FocusType::Manual;
    out.emplace_back(m);
  }
  {
    EoIrLaserPayloadCommand m;
    m.station = StationSet::from_bits(0x1); m.addressed_sensor = 3;
    m.system_operating_mode = PayloadOperatingMode::Active; m.eo_sensor_mode = EoCameraMode::Colour;
    m.ir_polarity = IrPolarity::BlackHot; m.image_output = ImageOutput::Ir;
    m.pointing_mode = PayloadPointingMode::TargetSlaved; m.fire_laser = 1; m.laser_pulse_select = 1;
    m.laser_designator_code = 1688; m.initiate_laser_designator = 1; m.preplanned_mode = 2;
    out.emplace_back(m);
  }
  {
    PayloadConfiguration m;
    m.vsm_id = 0x07000001; m.stations_available = StationSet::from_bits(0x3);
    m.station = StationSet::from_bits(0x1); m.payload_type = PayloadType::EoIr;
    m.station_door = StationDoor::Yes; m.number_of_recording_devices = 2;
    out.emplace_back(m);
  }
  {
    EoIrConfiguration m;
    m.station = StationSet::from_bits(0x1); m.eo_ir_type = "AVSIM EOIR"; m.eo_ir_type_revision = 4;
    m.eo_vertical_pixels = 1080; m.eo_horizontal_pixels = 1920; m.ir_vertical_pixels = 512;
    m.ir_horizontal_pixels = 640; m.field_of_regard_elevation_min_rad = -1.5;
    m.field_of_regard_elevation_max_rad = 0.25; m.field_of_regard_azimuth_min_rad = -3.0;
    m.field_of_regard_azimuth_max_rad = 3.0;
    out.emplace_back(m);
  }
  {
    EoIrLaserOperatingState m;
    m.station = StationSet::from_bits(0x1); m.addressed_sensor = 1;
    m.system_operating_mode = PayloadOperatingMode::Cage; m.eo_camera_status = EoCameraMode::Colour;
    m.ir_polarity_status = IrPolarity::WhiteHot; m.image_output_state = ImageOutput::Ir;
    m.centreline_elevation_rad = -0.5; m.vertical_fov_rad = 0.25; m.centreline_azimuth_rad = 0.75;
    m.horizontal_fov_rad = 0.375; m.sensor_rotation_rad = 0.0625; m.image_position_valid = true;
    m.image_latitude_rad = 0.9002; m.image_longitude_rad = 0.3002; m.image_altitude_m = 15.5;
    m.pointing_mode_state = PayloadPointingMode::LatLongSlaved; m.preplanned_mode = 1;
    m.reported_range_m = 1234.5; m.laser_status = 2; m.laser_pulse_selected = 1;
    m.laser_designator_code = 1111; m.laser_designator_status = 1;
    out.emplace_back(m);
  }
  {
    MissionUploadCommand m;
    m.mission_id = "SURVEY-7"; m.mission_plan_mode = MissionPlanMode::DownloadSingleWaypoint;
    m.waypoint_number = 5;
    out.emplace_back(m);
  }
  {
    AvRoute m;
    m.initial_waypoint_number = 10; m.route_id = "ROUTE ALPHA"; m.route_type = RouteType::ContingencyA;
    out.emplace_back(m);
  }
  {
    PositionWaypoint m;
    m.waypoint_number = 3; m.latitude_rad = 0.9003; m.longitude_rad = 0.3003;
    m.location_type = LocationType::Absolute; m.altitude_m = 450.5; m.altitude_type = AltitudeType::Baro;
    m.speed_m_s = 33.25; m.speed_type = WaypointSpeedType::True; m.next_waypoint = 4;
    m.contingency_waypoint_a = 90; m.contingency_waypoint_b = 91; m.arrival_time_s = 1777444000.5;
    m.turn_type = TurnType::Flyover;
    out.emplace_back(m);
  }
  {
    LoiterWaypoint m;
    m.waypoint_number = 4; m.loiter_time_s = 300; m.loiter_type = LoiterType::FigureEight;
    m.radius_m = 250.5; m.length_m = 900.25; m.bearing_rad = 1.0625;
    m.direction = LoiterDirection::Clockwise;
    out.emplace_back(m);
  }
  {
    PayloadActionWaypoint m;
    m.waypoint_number = 5; m.station = StationSet::from_bits(0x3); m.sensor_1_mode = 1;
    m.sensor_2_mode = 2; m.sensor_output = 3; m.sensor_pointing_mode = 4;
    m.starepoint_latitude_rad = 0.9004; m.starepoint_longitude_rad = 0.3004;
    m.starepoint_altitude_m = 20.5; m.starepoint_altitude_type = AltitudeType::Agl;
    m.payload_azimuth_rad = 0.5; m.payload_elevation_rad = -0.75; m.sensor_rotation_rad = 0.125;
    out.emplace_back(m);
  }
  {
    AirframeActionWaypoint m;
    m.waypoint_number = 6; m.function = 2; m.enumerated_state = 1;
    out.emplace_back(m);
  }
  {
    VehicleSpecificWaypoint m;
    m.waypoint_number = 7; m.tag_type = 1; m.data = "DROP-PKG";
    out.emplace_back(m);
  }
  {
    MissionUploadDownloadStatus m;
    m.status = MissionTransferStatus::Complete; m.percent_complete = 100;
    out.emplace_back(m);
  }
  { SubsystemStatusRequest m; m.subsystem = 5; out.emplace_back(m); }
  {
    SubsystemStatusAlert m;
    m.priority = SubsystemState::Warning; m.report_reference = 17;
    m.subsystem_id = SubsystemId::Engine; m.type = AlertType::ClearableByOperator;
    m.warning_id = 1001; m.text = "ENGINE OVERHEAT"; m.persistence_s = -1;
    out.emplace_back(m);
  }
  {
    SubsystemStatusReport m;
    m.subsystem_id = SubsystemId::Navigation; m.state = SubsystemState::Caution; m.report_reference = 18;
    out.emplace_back(m);
  }
  {
    FieldConfigurationRequest m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002;
    m.request_type = FieldConfigurationRequestType::Loi4; m.requested_message = 43;
    m.requested_field = 5; m.station = StationSet::from_bits(0x1); m.sensor_select = 2;
    out.emplace_back(m);
  }
  { DisplayUnitRequest m; m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; out.emplace_back(m); }
  { ConfigurationComplete m; m.vsm_id = 0x07000003; m.data_link_id = 0x07000004; out.emplace_back(m); }
  {
    FieldConfigurationIntegerResponse m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.station = StationSet::from_bits(0x1);
    m.requested_message = 43; m.requested_field = 12; m.field_supported = true;
    m.limits = {500, 1, 450, 2, 1, 400, 420, 10, 5};
    m.help_text = "Commanded waypoint number"; m.subsystem_id = 5;
    out.emplace_back(m);
  }
  {
    FieldConfigurationDoubleResponse m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.station = StationSet::from_bits(0x2);
    m.requested_message = 43; m.requested_field = 3; m.field_supported = true;
    m.limits = {5000.5, -100.25, 4500.0, -50.0, 0.5, 4000.0, 4200.0, 50.0, 10.0};
    m.help_text = "Commanded altitude [m]"; m.subsystem_id = 5;
    out.emplace_back(m);
  }
  {
    FieldConfigurationEnumeratedResponse m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.station = StationSet::from_bits(0x1);
    m.requested_message = 42; m.requested_field = 1; m.field_supported = true;
    m.enumeration_count = 4; m.enumeration_index = 2; m.enumeration_text = "Loiter";
    m.help_text = "Flight path control mode";
    out.emplace_back(m);
  }
  {
    FieldConfigurationCommand m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.station = StationSet::from_bits(0x1);
    m.reported_message = 42; m.reported_field = 1; m.field_available = true;
    m.reported_enumerated_index = 3; m.enumerated_index_enable = 0x0000000F;
    out.emplace_back(m);
  }
  {
    MessageAcknowledgement m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.original_time_s = 1777443164.25;
    m.original_instance_id = 77; m.original_message_type = 800;
    out.emplace_back(m);
  }
  {
    MessageAcknowledgeConfiguration m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.message_type = 802;
    out.emplace_back(m);
  }
  {
    ScheduleMessageUpdateCommand m;
    m.requested_message_type = 101; m.frequency_hz = 12.5;
    out.emplace_back(m);
  }
  {
    GenericInformationRequest m;
    m.vsm_id = 0x07000001; m.data_link_id = 0x07000002; m.station = 0x1;
    m.requested_message_type = 100;
    out.emplace_back(m);
  }
  {
    PayloadBayCommand m;
    m.station = StationSet::from_bits(0x2); m.doors = PayloadBayDoor::Open;
    out.emplace_back(m);
  }
  {
    PayloadBayStatus m;
    m.station = StationSet::from_bits(0x2); m.door_status = PayloadBayDoor::Open;
    out.emplace_back(m);
  }
  {
    StoresManagementCommand m;
    m.station = StationSet::from_bits(0x4); m.release = StoreRelease::ReleaseOne;
    out.emplace_back(m);
  }
  {
    StoresManagementStatus m;
    m.station = StationSet::from_bits(0x4); m.stores_remaining = 3; m.state = StoreState::Impacted;
    m.impact_latitude_rad = 0.8206; m.impact_longitude_rad = 0.1403; m.impact_altitude_m = 412.5;
    m.impact_ground_range_m = 574.75;
    out.emplace_back(m);
  }
  {
    FollowTheLeadCommand m;
    (void)m.leader_id.assign("lead"); m.behind_m = 60.0; m.right_m = -40.0; m.above_m = 20.0;
    out.emplace_back(m);
  }
  {
    TargetDesignationCommand m;
    m.station = StationSet::from_bits(0x1); (void)m.target_id.assign("convoy-2");
    out.emplace_back(m);
  }
  return out;
}

}  // namespace vsm_test
