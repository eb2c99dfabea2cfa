/// @file
/// Ed 2.5 payload messages: Payload Steering Command (#200), EO/IR/Laser Payload Command (#201),
/// Payload Bay Command (#206), Payload Configuration (#300), EO/IR Configuration State (#301),
/// EO/IR/Laser Operating State (#302) and Payload Bay Status (#308). Edition 2.5 only (the Ed 3
/// tables of these messages are not public).
///
/// Layouts: ../shared/spec/stanag4586.md section 3.1b, field for field and in that order
/// (one public source, **[1 src]**). Every body starts with the Station Number bitmap (U4,
/// station n = bit n-1). What the sheet marks [U] is a codec option (Edition25Options):
/// #200 Altitude D8 or F4 (payload_steering_altitude_f4), #301 EO/IR Type width
/// (eo_ir_type_bytes, C14 by default) and the wire codes of every enumeration below
/// (Edition25Options::payload_codes). Units: radians, rad/s, m.
///
///     vsm::PayloadSteeringCommand c;
///     c.station.add(1); c.centreline_azimuth_rad = 0.5;
#pragma once

#include <cstdint>

#include "vsm/fixed_string.hpp"
#include "vsm/messages/common.hpp"
#include "vsm/messages/enums.hpp"

namespace vsm {

/// Addressed Sensor bitmap bits (#201, #302) [U: bit order not in the sheet].
inline constexpr std::uint8_t kSensorEo = 0x01;     ///< EO sensor.
inline constexpr std::uint8_t kSensorIr = 0x02;     ///< IR sensor.
inline constexpr std::uint8_t kSensorLaser = 0x04;  ///< Laser pointer / rangefinder / designator.

/// Payload Steering Command (#200): 72 bytes (68 with the F4 altitude option).
struct PayloadSteeringCommand {
  StationSet station;                     ///< Addressed payload stations.
  double centreline_azimuth_rad{0.0};     ///< Set centreline azimuth, vehicle axes, right + [rad].
  double centreline_elevation_rad{0.0};   ///< Set centreline elevation, up positive [rad].
  ZoomCommand zoom{ZoomCommand::NoChange};  ///< Set Zoom (UseFov: take the FOV fields).
  double horizontal_fov_rad{0.0};         ///< Set horizontal field of view [rad].
  double vertical_fov_rad{0.0};           ///< Set vertical field of view [rad].
  double horizontal_slew_rate_rad_s{0.0}; ///< Horizontal slew rate [rad/s].
  double vertical_slew_rate_rad_s{0.0};   ///< Vertical slew rate [rad/s].
  double latitude_rad{0.0};               ///< Stare point latitude, WGS-84 [rad].
  double longitude_rad{0.0};              ///< Stare point longitude, WGS-84 [rad].
  double altitude_m{0.0};                 ///< Stare point altitude [m] (D8 or F4 on the wire).
  AltitudeType altitude_type{AltitudeType::Wgs84};  ///< Stare point altitude reference.
  std::uint8_t focus{0};                  ///< Set Focus (vehicle specific code).
  FocusType focus_type{FocusType::Auto};  ///< Focus Type.
  friend bool operator==(const PayloadSteeringCommand&, const PayloadSteeringCommand&) = default;
};

/// EO/IR/Laser Payload Command (#201): 32 bytes.
struct EoIrLaserPayloadCommand {
  StationSet station;                       ///< Addressed payload stations.
  std::uint8_t addressed_sensor{0};         ///< Bitmap kSensorEo | kSensorIr | kSensorLaser.
  PayloadOperatingMode system_operating_mode{PayloadOperatingMode::Standby};  ///< Requested mode.
  EoCameraMode eo_sensor_mode{EoCameraMode::Colour};    ///< Set EO Sensor Mode.
  IrPolarity ir_polarity{IrPolarity::WhiteHot};         ///< Set IR Polarity.
  ImageOutput image_output{ImageOutput::Eo};            ///< Image Output.
  PayloadPointingMode pointing_mode{PayloadPointingMode::NoValue};  ///< Set EO/IR Pointing Mode.
  std::uint8_t fire_laser{0};               ///< Fire Laser Pointer/Rangefinder (code [U]).
  std::uint8_t laser_pulse_select{0};       ///< Select Laser Rangefinder First/Last Pulse [U].
  std::uint16_t laser_designator_code{0};   ///< Set Laser Designator Code.
  std::uint8_t initiate_laser_designator{0};  ///< Initiate Laser Designator (code [U]).
  std::uint8_t preplanned_mode{0};          ///< Preplanned Mode (0 operator, else preplanned [U]).
  friend bool operator==(const EoIrLaserPayloadCommand&, const EoIrLaserPayloadCommand&) = default;
};

/// Payload Bay Command (#206): 21 bytes.
struct PayloadBayCommand {
  StationSet station;                               ///< Addressed payload stations.
  PayloadBayDoor doors{PayloadBayDoor::Closed};     ///< Payload Bay Doors: open or close.
  friend bool operator==(const PayloadBayCommand&, const PayloadBayCommand&) = default;
};

/// Payload Configuration (#300): 31 bytes. One message per station.
struct PayloadConfiguration {
  std::uint32_t vsm_id{0};                         ///< VSM ID (filled by the VSM).
  StationSet stations_available;                   ///< Every station of the vehicle (VSM fills).
  StationSet station;                              ///< Station described (VSM fills).
  PayloadType payload_type{PayloadType::Unspecified};  ///< Payload Type.
  StationDoor station_door{StationDoor::No};       ///< The station has a door (#206/#308).
  std::uint8_t number_of_recording_devices{0};     ///< Payload recording devices.
  friend bool operator==(const PayloadConfiguration&, const PayloadConfiguration&) = default;
};

/// EO/IR Configuration State (#301): 59 bytes with the default C14 EO/IR Type.
struct EoIrConfiguration {
  StationSet station;                        ///< Station described (VSM fills).
  FixedString<31> eo_ir_type;                ///< EO/IR Type name (wire Cn, n = eo_ir_type_bytes).
  std::uint8_t eo_ir_type_revision{0};       ///< EO/IR Type Revision Level.
  std::int16_t eo_vertical_pixels{0};        ///< EO Vertical Image Dimension [pixels].
  std::int16_t eo_horizontal_pixels{0};      ///< EO Horizontal Image Dimension [pixels].
  std::int16_t ir_vertical_pixels{0};        ///< IR Vertical Image Dimension [pixels].
  std::int16_t ir_horizontal_pixels{0};      ///< IR Horizontal Image Dimension [pixels].
  double field_of_regard_elevation_min_rad{0.0};  ///< Field of regard, lowest elevation [rad].
  double field_of_regard_elevation_max_rad{0.0};  ///< Field of regard, highest elevation [rad].
  double field_of_regard_azimuth_min_rad{0.0};    ///< Field of regard, leftmost azimuth [rad].
  double field_of_regard_azimuth_max_rad{0.0};    ///< Field of regard, rightmost azimuth [rad].
  friend bool operator==(const EoIrConfiguration&, const EoIrConfiguration&) = default;
};

/// EO/IR/Laser Operating State (#302): 77 bytes. One message per station.
struct EoIrLaserOperatingState {
  StationSet station;                       ///< Station reported (VSM fills).
  std::uint8_t addressed_sensor{0};         ///< Bitmap kSensorEo | kSensorIr | kSensorLaser.
  PayloadOperatingMode system_operating_mode{PayloadOperatingMode::Off};  ///< Mode state.
  EoCameraMode eo_camera_status{EoCameraMode::Colour};    ///< EO Camera Status.
  IrPolarity ir_polarity_status{IrPolarity::WhiteHot};    ///< IR Polarity Status.
  ImageOutput image_output_state{ImageOutput::None};      ///< Image Output State.
  double centreline_elevation_rad{0.0};     ///< Actual centreline elevation, up + [rad].
  double vertical_fov_rad{0.0};             ///< Actual vertical FOV [rad].
  double centreline_azimuth_rad{0.0};       ///< Actual centreline azimuth, vehicle axes [rad].
  double horizontal_fov_rad{0.0};           ///< Actual horizontal FOV [rad].
  double sensor_rotation_rad{0.0};          ///< Actual sensor rotation [rad].
  bool image_position_valid{false};         ///< Image Position: the image centre below is valid.
  double image_latitude_rad{0.0};           ///< Latitude of image centre, WGS-84 [rad].
  double image_longitude_rad{0.0};          ///< Longitude of image centre, WGS-84 [rad].
  double image_altitude_m{0.0};             ///< Altitude of image centre, WGS-84 [m].
  PayloadPointingMode pointing_mode_state{PayloadPointingMode::NoValue};  ///< Pointing Mode State.
  std::uint8_t preplanned_mode{0};          ///< Preplanned Mode.
  double reported_range_m{0.0};             ///< Reported Range (laser rangefinder) [m].
  std::uint8_t laser_status{0};             ///< Fire Laser Pointer/Rangefinder Status [U code].
  std::uint8_t laser_pulse_selected{0};     ///< Selected Laser Rangefinder Pulse [U code].
  std::uint16_t laser_designator_code{0};   ///< Laser Designator Code.
  std::uint8_t laser_designator_status{0};  ///< Laser Designator Status [U code].
  friend bool operator==(const EoIrLaserOperatingState&, const EoIrLaserOperatingState&) = default;
};

/// Payload Bay Status (#308): 21 bytes. One message per station that has a door.
struct PayloadBayStatus {
  StationSet station;                               ///< Station reported (VSM fills).
  PayloadBayDoor door_status{PayloadBayDoor::Closed};  ///< Payload Bay Door Status.
  friend bool operator==(const PayloadBayStatus&, const PayloadBayStatus&) = default;
};

}  // namespace vsm
