// Edition 2.5 codec. Each message layout is written once, as a body() template over an "IO"
// that is a Sizer (counts bytes), a Writer (encodes) or a Reader (decodes), so the encode and
// decode sides cannot disagree on field order or width.
#include "vsm/edition25_codec.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>

#include "vsm/error.hpp"
#include "wire.hpp"

namespace vsm {
namespace {

using namespace vsm::internal;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::uint8_t loi_to_wire(LoiSet s, LoiBitMapping m) {
  return m == LoiBitMapping::LevelMinusOne ? static_cast<std::uint8_t>(s.mask() >> 1)
                                           : static_cast<std::uint8_t>(s.mask() >> 2);
}
LoiSet loi_from_wire(std::uint32_t w, LoiBitMapping m) {
  return LoiSet::from_mask(static_cast<std::uint8_t>(m == LoiBitMapping::LevelMinusOne ? w << 1 : w << 2));
}

// ---- IO: byte counter -----------------------------------------------------------------------
struct Sizer {
  const Edition25Options& o;
  bool short_text{false};  // strings as text + NUL (write_short_strings)
  std::size_t n{0};
  unsigned texts{0};       // string fields seen
  template <class T> void u1(const T&, const char*) { n += 1; }
  void i1(const std::int8_t&, const char*) { n += 1; }
  void u2(const std::uint16_t&, const char*) { n += 2; }
  void i2(const std::int16_t&, const char*) { n += 2; }
  void u4(const std::uint32_t&, const char*) { n += 4; }
  void i4(const std::int32_t&, const char*) { n += 4; }
  void f4(const double&, const char*) { n += 4; }
  void d8(const double&, const char*) { n += 8; }
  void time_d8(const double&, const char*) { n += 8; }
  void loi(const LoiSet&, const char*) { n += 1; }
  void stations(const StationSet&, const char*) { n += 4; }
  template <std::size_t N> void text(const FixedString<N>& s, std::size_t width, const char*) {
    n += short_text ? std::min(s.size(), width - 1) + 1 : width;
    ++texts;
  }
  template <class E, std::size_t N> void code(const E&, const std::array<std::uint8_t, N>&, const char*) { n += 1; }
  void deg_i1(const double&, const char*) { n += 1; }
  void round_u2(const double&, const char*) { n += 2; }
  template <class M> void waypoint_position(const M&) { n += 17; }
};

// ---- IO: encoder ----------------------------------------------------------------------------
struct Writer {
  const Edition25Options& o;
  LoiBitMapping loi_map;
  std::uint8_t* p;
  bool short_text{false};  // strings as text + NUL (write_short_strings)
  EncodeStatus status{EncodeStatus::Ok};
  const char* field{""};

  void fail(EncodeStatus s, const char* f) {
    if (status == EncodeStatus::Ok) {
      status = s;
      field = f;
    }
  }
  template <class T> void u1(const T& v, const char*) { put_u8(p, static_cast<std::uint8_t>(v)); }
  void i1(const std::int8_t& v, const char*) { put_u8(p, static_cast<std::uint8_t>(v)); }
  void u2(const std::uint16_t& v, const char*) { put_u16(p, v); }
  void i2(const std::int16_t& v, const char*) { put_u16(p, static_cast<std::uint16_t>(v)); }
  void u4(const std::uint32_t& v, const char*) { put_u32(p, v); }
  void i4(const std::int32_t& v, const char*) { put_u32(p, static_cast<std::uint32_t>(v)); }
  void f4(const double& v, const char* f) {
    float x = 0.0f;  // converting an out-of-range double to float is undefined: check first
    if (std::fabs(v) <= FLT_MAX) x = static_cast<float>(v);
    else fail(std::isfinite(v) ? EncodeStatus::ValueOutOfRange : EncodeStatus::NonFiniteValue, f);
    put_u32(p, float_bits(x));
  }
  void d8(const double& v, const char* f) {
    if (!std::isfinite(v)) fail(EncodeStatus::NonFiniteValue, f);
    put_u64(p, double_bits(v));
  }
  void time_d8(const double& unix_s, const char* f) { d8(unix_s - o.epoch_unix_s, f); }
  void loi(const LoiSet& s, const char*) { put_u8(p, loi_to_wire(s, loi_map)); }
  void stations(const StationSet& s, const char*) { put_u32(p, s.bits()); }
  template <std::size_t N>
  void text(const FixedString<N>& s, std::size_t width, const char* f) {
    // Character(n) includes the NUL: at most width-1 characters.
    if (s.size() >= width) fail(EncodeStatus::TextTooLong, f);
    const std::size_t k = std::min(s.size(), width - 1);
    std::copy_n(s.view().data(), k, p);
    const std::size_t used = short_text ? k + 1 : width;
    std::fill(p + k, p + used, std::uint8_t{0});
    p += used;
  }
  // An enumeration through its configured wire-code table (PayloadEnumCodes).
  template <class E, std::size_t N>
  void code(const E& v, const std::array<std::uint8_t, N>& table, const char*) {
    const auto i = static_cast<std::size_t>(v);
    put_u8(p, i < N ? table[i] : static_cast<std::uint8_t>(i));
  }
  void deg_i1(const double& rad, const char* f) {
    const double d = rad * kDegPerRad;
    long r = 0;
    if (!std::isfinite(d)) fail(EncodeStatus::NonFiniteValue, f);
    else if ((r = std::lround(d)) < -128 || r > 127) fail(EncodeStatus::ValueOutOfRange, f);
    put_u8(p, static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(r, -128L, 127L))));
  }
  void round_u2(const double& v, const char* f) {
    long r = 0;
    if (!std::isfinite(v)) fail(EncodeStatus::NonFiniteValue, f);
    else if ((r = std::lround(v)) < 0 || r > 65535) fail(EncodeStatus::ValueOutOfRange, f);
    put_u16(p, static_cast<std::uint32_t>(std::clamp(r, 0L, 65535L)));
  }
  template <class M>
  void waypoint_position(const M& m) {
    const bool absolute = m.location_type != LocationType::Relative;
    d8(absolute ? m.latitude_rad : m.relative_y_m, absolute ? "latitude_rad" : "relative_y_m");
    d8(absolute ? m.longitude_rad : m.relative_x_m, absolute ? "longitude_rad" : "relative_x_m");
    u1(m.location_type, "location_type");
  }
};

// ---- IO: decoder (lengths were checked by the caller) ---------------------------------------
struct Reader {
  const Edition25Options& o;
  LoiBitMapping loi_map;
  const std::uint8_t* p;
  bool non_finite{false};
  // Tolerant reading (accept_short_strings): bit i set = string field i is short (text + NUL).
  // The caller then reads from a zero-padded copy of at least the table's length.
  std::uint32_t short_mask{0};
  unsigned text_index{0};
  bool unterminated{false};  // a short string without its NUL within its width, or a padded
                             // one whose padding is not NUL (tolerant readings only)

  template <class T> void u1(T& v, const char*) {
    if constexpr (std::is_same_v<T, bool>) v = get_u8(p) != 0;
    else v = static_cast<T>(get_u8(p));
  }
  void i1(std::int8_t& v, const char*) { v = static_cast<std::int8_t>(get_u8(p)); }
  void u2(std::uint16_t& v, const char*) { v = static_cast<std::uint16_t>(get_u16(p)); }
  void i2(std::int16_t& v, const char*) { v = static_cast<std::int16_t>(get_u16(p)); }
  void u4(std::uint32_t& v, const char*) { v = get_u32(p); }
  void i4(std::int32_t& v, const char*) { v = static_cast<std::int32_t>(get_u32(p)); }
  void f4(double& v, const char*) {
    const float f = bits_float(get_u32(p));
    if (!std::isfinite(f)) non_finite = true;
    v = f;
  }
  void d8(double& v, const char*) {
    v = bits_double(get_u64(p));
    if (!std::isfinite(v)) non_finite = true;
  }
  void time_d8(double& unix_s, const char* f) {
    d8(unix_s, f);
    unix_s += o.epoch_unix_s;
  }
  void loi(LoiSet& s, const char*) { s = loi_from_wire(get_u8(p), loi_map); }
  void stations(StationSet& s, const char*) { s = StationSet::from_bits(get_u32(p)); }
  template <std::size_t N>
  void text(FixedString<N>& s, std::size_t width, const char*) {
    const bool is_short = ((short_mask >> text_index++) & 1u) != 0;
    std::size_t len = 0;
    while (len < width && p[len] != 0) ++len;
    (void)s.assign(std::string_view(reinterpret_cast<const char*>(p), std::min(len, N)));
    if (!is_short) {
      // In a tolerant reading a padded string must be NUL up to its width, so a reading that
      // takes the next string's text for padding is not a fit.
      if (short_mask != 0) {
        for (std::size_t i = len; i < width; ++i) {
          if (p[i] != 0) unterminated = true;
        }
      }
      p += width;
    } else if (len < width) {
      p += len + 1;
    } else {
      unterminated = true;
      p += width;
    }
  }
  template <class E, std::size_t N>
  void code(E& v, const std::array<std::uint8_t, N>& table, const char*) {
    const std::uint8_t c = static_cast<std::uint8_t>(get_u8(p));
    for (std::size_t i = 0; i < N; ++i) {
      if (table[i] == c) {
        v = static_cast<E>(i);
        return;
      }
    }
    v = static_cast<E>(c >= N ? c : 0xFF);  // VSM specific code, or a named value's code: unnamed
  }
  void deg_i1(double& rad, const char*) {
    rad = static_cast<std::int8_t>(get_u8(p)) / kDegPerRad;
  }
  void round_u2(double& v, const char*) { v = get_u16(p); }
  template <class M>
  void waypoint_position(M& m) {
    double a = 0.0, b = 0.0;
    d8(a, "");
    d8(b, "");
    u1(m.location_type, "");
    m.latitude_rad = m.longitude_rad = m.relative_y_m = m.relative_x_m = 0.0;
    if (m.location_type == LocationType::Relative) {
      m.relative_y_m = a;
      m.relative_x_m = b;
    } else {
      m.latitude_rad = a;
      m.longitude_rad = b;
    }
  }
};

// ---- message layouts (fields after the 16-byte Time Stamp / Vehicle ID / CUCS ID prefix) ----
#define VSM_BODY(T) \
  template <class IO, class M> requires std::is_same_v<std::remove_const_t<M>, T> \
  void body(IO& io, M& m)
#define F(member) m.member, #member

VSM_BODY(CucsAuthorisationRequest) {  // #1
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.u2(F(vehicle_type)); io.u2(F(vehicle_subtype));
  io.loi(F(requested_loi)); io.stations(F(controlled_station)); io.u1(F(controlled_station_mode));
  io.u1(F(wait_for_data_link_transition));
}
VSM_BODY(VehicleId) {  // #20
  io.u4(F(vsm_id)); io.u4(F(vehicle_id_update)); io.u2(F(vehicle_type)); io.u2(F(vehicle_subtype));
  io.u1(F(owning_id)); io.text(m.tail_number, 16, "tail_number");
  io.text(m.mission_id, 20, "mission_id"); io.text(m.atc_call_sign, 32, "atc_call_sign");
  io.u2(F(configuration_checksum));
}
VSM_BODY(VsmAuthorisationResponse) {  // #21
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.loi(F(loi_authorised)); io.loi(F(loi_granted));
  io.stations(F(controlled_station)); io.u1(F(controlled_station_mode)); io.u2(F(vehicle_type));
  io.u2(F(vehicle_subtype));
}
VSM_BODY(VehicleConfigurationCommand) { io.f4(F(initial_propulsion_energy_percent)); }  // #40
VSM_BODY(LoiterConfiguration) {  // #41
  io.u1(F(loiter_type)); io.f4(F(radius_m)); io.f4(F(length_m)); io.f4(F(bearing_rad));
  io.u1(F(direction)); io.f4(F(altitude_m)); io.u1(F(altitude_type)); io.f4(F(speed_m_s));
  io.u1(F(speed_type));
}
VSM_BODY(VehicleOperatingModeCommand) { io.u1(F(mode)); }  // #42
VSM_BODY(VehicleSteeringCommand) {  // #43
  io.u1(F(altitude_command_type)); io.f4(F(commanded_altitude_m));
  io.f4(F(commanded_vertical_speed_m_s)); io.u1(F(heading_command_type));
  io.f4(F(commanded_heading_rad)); io.f4(F(commanded_course_rad));
  io.f4(F(commanded_turn_rate_rad_s)); io.f4(F(commanded_roll_rate_rad_s));
  io.f4(F(commanded_roll_rad)); io.f4(F(commanded_speed_m_s)); io.u1(F(speed_type));
  io.u2(F(commanded_waypoint_number)); io.f4(F(altimeter_setting_pa)); io.u1(F(altitude_type));
  io.d8(F(loiter_latitude_rad)); io.d8(F(loiter_longitude_rad));
}
VSM_BODY(VehicleLightsCommand) { io.u2(F(lights)); }  // #44
VSM_BODY(EngineCommand) { io.i4(F(engine_number)); io.u1(F(command)); }  // #45
VSM_BODY(FlightTerminationCommand) { io.u1(F(state)); io.u1(F(mode)); }  // #46
VSM_BODY(ModePreferenceCommand) {  // #48
  io.u1(F(altitude_mode)); io.u1(F(speed_mode)); io.u1(F(course_heading_mode));
}
VSM_BODY(VehicleConfiguration) {  // #100
  io.u4(F(vsm_id)); io.u4(F(configuration_id)); io.f4(F(propulsion_fuel_capacity_kg));
  io.f4(F(propulsion_battery_capacity_j)); io.f4(F(max_indicated_airspeed_m_s));
  io.f4(F(optimum_cruise_indicated_airspeed_m_s));
  io.f4(F(optimum_endurance_indicated_airspeed_m_s)); io.f4(F(max_load_factor_g));
  io.f4(F(gross_weight_kg)); io.f4(F(x_cg_m)); io.u1(F(number_of_engines));
}
VSM_BODY(InertialStates) {  // #101
  io.d8(F(latitude_rad)); io.d8(F(longitude_rad)); io.f4(F(altitude_m)); io.u1(F(altitude_type));
  io.f4(F(u_speed_m_s)); io.f4(F(v_speed_m_s)); io.f4(F(w_speed_m_s));
  io.f4(F(u_accel_m_s2)); io.f4(F(v_accel_m_s2)); io.f4(F(w_accel_m_s2));
  io.f4(F(roll_rad)); io.f4(F(pitch_rad)); io.f4(F(heading_rad));
  io.f4(F(roll_rate_rad_s)); io.f4(F(pitch_rate_rad_s)); io.f4(F(turn_rate_rad_s));
  io.f4(F(magnetic_variation_rad));
}
VSM_BODY(AirAndGroundRelativeStates) {  // #102
  io.f4(F(angle_of_attack_rad)); io.f4(F(sideslip_rad)); io.f4(F(true_airspeed_m_s));
  io.f4(F(indicated_airspeed_m_s)); io.f4(F(outside_air_temperature_k)); io.f4(F(u_wind_m_s));
  io.f4(F(v_wind_m_s)); io.f4(F(altimeter_setting_pa)); io.f4(F(barometric_altitude_m));
  io.f4(F(barometric_altitude_rate_m_s)); io.f4(F(pressure_altitude_m));
  io.f4(F(agl_altitude_m)); io.f4(F(wgs84_altitude_m)); io.f4(F(u_ground_m_s));
  io.f4(F(v_ground_m_s));
}
VSM_BODY(BodyRelativeSensedStates) {  // #103 [U layout]
  io.f4(F(x_body_accel_m_s2)); io.f4(F(y_body_accel_m_s2)); io.f4(F(z_body_accel_m_s2));
  io.f4(F(roll_rate_rad_s)); io.f4(F(pitch_rate_rad_s)); io.f4(F(yaw_rate_rad_s));
}
VSM_BODY(VehicleOperatingStates) {  // #104
  io.f4(F(commanded_altitude_m)); io.u1(F(altitude_type)); io.f4(F(commanded_heading_rad));
  io.f4(F(commanded_course_rad)); io.f4(F(commanded_turn_rate_rad_s));
  io.f4(F(commanded_roll_rate_rad_s)); io.f4(F(commanded_speed_m_s)); io.u1(F(speed_type));
  io.round_u2(F(power_level_percent)); io.deg_i1(F(flap_deployment_rad));
  io.deg_i1(F(speed_brake_rad)); io.u1(F(landing_gear_state));
  io.f4(F(current_propulsion_energy_percent)); io.f4(F(energy_usage_rate_percent_s));
  io.f4(F(commanded_roll_rad)); io.u1(F(altitude_command_type)); io.u1(F(heading_command_type));
}
VSM_BODY(EngineOperatingStates) {  // #105
  io.i4(F(engine_number)); io.u1(F(engine_status)); io.u1(F(reported_engine_command));
  io.f4(F(engine_power_setting_percent)); io.f4(F(engine_speed_rad_s));
  io.u1(F(engine_speed_status)); io.u1(F(output_power_status));
  io.u1(F(engine_body_temperature_status)); io.u1(F(exhaust_gas_temperature_status));
  io.u1(F(coolant_temperature_status)); io.u1(F(lubricant_pressure_status));
  io.u1(F(lubricant_temperature_status)); io.u1(F(fire_detection_sensor_status));
}
VSM_BODY(VehicleOperatingModeReport) { io.u1(F(mode)); }  // #106
VSM_BODY(VehicleLightsState) { io.u2(F(lights)); }        // #107
VSM_BODY(FlightTerminationModeReport) { io.u1(F(state)); io.u1(F(mode)); }  // #108
VSM_BODY(ModePreferenceReport) {  // #109
  io.u1(F(altitude_mode)); io.u1(F(speed_mode)); io.u1(F(course_heading_mode));
}
template <class IO, class W>
void waypoint_block(IO& io, W& w, bool with_speed) {
  io.d8(w.latitude_rad, "latitude_rad"); io.d8(w.longitude_rad, "longitude_rad");
  io.f4(w.altitude_m, "altitude_m");
  if (with_speed) io.f4(w.speed_m_s, "speed_m_s");
  io.time_d8(w.time_s, "time_s"); io.u2(w.waypoint_number, "waypoint_number");
}
VSM_BODY(FromToNextWaypointStates) {  // #110
  io.u1(F(altitude_type)); io.u1(F(speed_type));
  waypoint_block(io, m.from, false); waypoint_block(io, m.to, true);
  waypoint_block(io, m.next, true);
}
// Payload messages, ../shared/spec/stanag4586.md section 3.1b [1 src]. C(x) = the wire-code
// table of that enumeration (Edition25Options::payload_codes).
#define C(member, table) m.member, io.o.payload_codes.table, #member
VSM_BODY(PayloadSteeringCommand) {  // #200
  io.stations(F(station)); io.f4(F(centreline_azimuth_rad)); io.f4(F(centreline_elevation_rad));
  io.code(C(zoom, zoom)); io.f4(F(horizontal_fov_rad)); io.f4(F(vertical_fov_rad));
  io.f4(F(horizontal_slew_rate_rad_s)); io.f4(F(vertical_slew_rate_rad_s));
  io.d8(F(latitude_rad)); io.d8(F(longitude_rad));
  if (io.o.payload_steering_altitude_f4) io.f4(F(altitude_m));
  else io.d8(F(altitude_m));
  io.u1(F(altitude_type)); io.u1(F(focus)); io.code(C(focus_type, focus_type));
}
VSM_BODY(EoIrLaserPayloadCommand) {  // #201
  io.stations(F(station)); io.u1(F(addressed_sensor));
  io.code(C(system_operating_mode, operating_mode)); io.code(C(eo_sensor_mode, eo_camera));
  io.code(C(ir_polarity, ir_polarity)); io.code(C(image_output, image_output));
  io.code(C(pointing_mode, pointing_mode)); io.u1(F(fire_laser)); io.u1(F(laser_pulse_select));
  io.u2(F(laser_designator_code)); io.u1(F(initiate_laser_designator)); io.u1(F(preplanned_mode));
}
VSM_BODY(PayloadBayCommand) {  // #206
  io.stations(F(station)); io.code(C(doors, bay_door));
}
VSM_BODY(PayloadConfiguration) {  // #300
  io.u4(F(vsm_id)); io.stations(F(stations_available)); io.stations(F(station));
  io.code(C(payload_type, payload_type)); io.code(C(station_door, station_door));
  io.u1(F(number_of_recording_devices));
}
VSM_BODY(EoIrConfiguration) {  // #301
  io.stations(F(station)); io.text(m.eo_ir_type, io.o.eo_ir_type_bytes, "eo_ir_type");
  io.u1(F(eo_ir_type_revision));
  io.i2(F(eo_vertical_pixels)); io.i2(F(eo_horizontal_pixels)); io.i2(F(ir_vertical_pixels));
  io.i2(F(ir_horizontal_pixels)); io.f4(F(field_of_regard_elevation_min_rad));
  io.f4(F(field_of_regard_elevation_max_rad)); io.f4(F(field_of_regard_azimuth_min_rad));
  io.f4(F(field_of_regard_azimuth_max_rad));
}
VSM_BODY(EoIrLaserOperatingState) {  // #302
  io.stations(F(station)); io.u1(F(addressed_sensor));
  io.code(C(system_operating_mode, operating_mode)); io.code(C(eo_camera_status, eo_camera));
  io.code(C(ir_polarity_status, ir_polarity)); io.code(C(image_output_state, image_output));
  io.f4(F(centreline_elevation_rad)); io.f4(F(vertical_fov_rad));
  io.f4(F(centreline_azimuth_rad)); io.f4(F(horizontal_fov_rad)); io.f4(F(sensor_rotation_rad));
  io.u1(F(image_position_valid));
  io.d8(F(image_latitude_rad)); io.d8(F(image_longitude_rad)); io.f4(F(image_altitude_m));
  io.code(C(pointing_mode_state, pointing_mode)); io.u1(F(preplanned_mode));
  io.f4(F(reported_range_m)); io.u1(F(laser_status)); io.u1(F(laser_pulse_selected));
  io.u2(F(laser_designator_code)); io.u1(F(laser_designator_status));
}
VSM_BODY(PayloadBayStatus) {  // #308
  io.stations(F(station)); io.code(C(door_status, bay_door));
}
#undef C
VSM_BODY(MissionUploadCommand) {  // #800
  io.text(m.mission_id, 20, "mission_id"); io.u1(F(mission_plan_mode)); io.u2(F(waypoint_number));
}
VSM_BODY(AvRoute) {  // #801
  io.u2(F(initial_waypoint_number)); io.text(m.route_id, io.o.route_id_bytes, "route_id");
  io.u1(F(route_type));
}
VSM_BODY(PositionWaypoint) {  // #802
  io.u2(F(waypoint_number)); io.waypoint_position(m); io.f4(F(altitude_m));
  io.u1(F(altitude_type)); io.f4(F(speed_m_s)); io.u1(F(speed_type)); io.u2(F(next_waypoint));
  io.u2(F(contingency_waypoint_a)); io.u2(F(contingency_waypoint_b));
  io.time_d8(F(arrival_time_s)); io.u1(F(turn_type));
}
VSM_BODY(LoiterWaypoint) {  // #803
  io.u2(F(waypoint_number)); io.round_u2(F(loiter_time_s)); io.u1(F(loiter_type));
  io.f4(F(radius_m)); io.f4(F(length_m));
  if (io.o.loiter_waypoint_bearing_f4) io.f4(F(bearing_rad));
  else io.d8(F(bearing_rad));
  io.u1(F(direction));
}
VSM_BODY(PayloadActionWaypoint) {  // #804
  io.u2(F(waypoint_number)); io.stations(F(station)); io.u1(F(sensor_1_mode));
  io.u1(F(sensor_2_mode)); io.u1(F(sensor_output)); io.u1(F(sensor_pointing_mode));
  io.d8(F(starepoint_latitude_rad)); io.d8(F(starepoint_longitude_rad));
  io.f4(F(starepoint_altitude_m)); io.u1(F(starepoint_altitude_type));
  io.f4(F(payload_azimuth_rad)); io.f4(F(payload_elevation_rad)); io.f4(F(sensor_rotation_rad));
}
VSM_BODY(AirframeActionWaypoint) {  // #805 [U layout]
  io.u2(F(waypoint_number)); io.u1(F(function)); io.u1(F(enumerated_state));
}
VSM_BODY(VehicleSpecificWaypoint) {  // #806 [U layout]
  io.u2(F(waypoint_number)); io.u1(F(tag_type)); io.text(m.data, 16, "data");
}
VSM_BODY(MissionUploadDownloadStatus) { io.u1(F(status)); io.u1(F(percent_complete)); }  // #900
VSM_BODY(SubsystemStatusRequest) { io.u4(F(subsystem)); }  // #1000
VSM_BODY(SubsystemStatusAlert) {  // #1100
  io.u1(F(priority)); io.i4(F(report_reference)); io.u1(F(subsystem_id)); io.u1(F(type));
  io.i4(F(warning_id)); io.text(m.text, io.o.alert_text_bytes, "text"); io.i1(F(persistence_s));
}
VSM_BODY(SubsystemStatusReport) {  // #1101
  io.u1(F(subsystem_id)); io.u1(F(state)); io.i4(F(report_reference));
}
VSM_BODY(FieldConfigurationRequest) {  // #1200
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.u1(F(request_type)); io.u4(F(requested_message));
  io.u1(F(requested_field)); io.stations(F(station)); io.u1(F(sensor_select));
}
VSM_BODY(DisplayUnitRequest) { io.u4(F(vsm_id)); io.u4(F(data_link_id)); }     // #1201 [U]
VSM_BODY(ConfigurationComplete) { io.u4(F(vsm_id)); io.u4(F(data_link_id)); }  // #1203 [U]

template <class IO> void limit(IO& io, const std::int32_t& v, const char* n) { io.i4(v, n); }
template <class IO> void limit(IO& io, std::int32_t& v, const char* n) { io.i4(v, n); }
template <class IO> void limit(IO& io, const double& v, const char* n) { io.d8(v, n); }
template <class IO> void limit(IO& io, double& v, const char* n) { io.d8(v, n); }
template <class IO, class M>
void field_response(IO& io, M& m) {  // #1300 (I4 limits) / #1301 (D8 limits)
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.stations(F(station));
  io.u4(F(requested_message)); io.u1(F(requested_field)); io.u1(F(field_supported));
  auto& l = m.limits;
  limit(io, l.max, "max"); limit(io, l.min, "min"); limit(io, l.max_display, "max_display");
  limit(io, l.min_display, "min_display");
  limit(io, l.min_display_resolution, "min_display_resolution");
  limit(io, l.high_caution, "high_caution"); limit(io, l.high_warning, "high_warning");
  limit(io, l.low_caution, "low_caution"); limit(io, l.low_warning, "low_warning");
  io.text(m.help_text, io.o.help_text_bytes, "help_text"); io.u1(F(subsystem_id));
}
VSM_BODY(FieldConfigurationIntegerResponse) { field_response(io, m); }
VSM_BODY(FieldConfigurationDoubleResponse) { field_response(io, m); }
VSM_BODY(FieldConfigurationEnumeratedResponse) {  // #1302
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.stations(F(station));
  io.u4(F(requested_message)); io.u1(F(requested_field)); io.u1(F(field_supported));
  io.u1(F(enumeration_count)); io.u1(F(enumeration_index));
  io.text(m.enumeration_text, io.o.enumeration_text_bytes, "enumeration_text");
  io.text(m.help_text, io.o.help_text_bytes, "help_text");
}
VSM_BODY(FieldConfigurationCommand) {  // #1303
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.stations(F(station));
  io.u4(F(reported_message)); io.u1(F(reported_field)); io.u1(F(field_available));
  io.u1(F(reported_enumerated_index)); io.u4(F(enumerated_index_enable));
}
VSM_BODY(MessageAcknowledgement) {  // #1400
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.time_d8(F(original_time_s));
  io.u4(F(original_instance_id)); io.u4(F(original_message_type));
}
VSM_BODY(MessageAcknowledgeConfiguration) {  // #1401
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.u4(F(message_type));
}
VSM_BODY(ScheduleMessageUpdateCommand) {  // #1402
  io.u4(F(requested_message_type)); io.f4(F(frequency_hz));
}
VSM_BODY(GenericInformationRequest) {  // #1403
  io.u4(F(vsm_id)); io.u4(F(data_link_id)); io.u4(F(station)); io.u4(F(requested_message_type));
}
// This VSM's own layouts ([U], vsm/messages/vehicle_specific.hpp).
VSM_BODY(StoresManagementCommand) {  // #203
  io.stations(F(station)); io.u1(F(release));
}
VSM_BODY(StoresManagementStatus) {  // #304
  io.stations(F(station)); io.u2(F(stores_remaining)); io.u1(F(state));
  io.d8(F(impact_latitude_rad)); io.d8(F(impact_longitude_rad)); io.f4(F(impact_altitude_m));
  io.f4(F(impact_ground_range_m));
}
VSM_BODY(FollowTheLeadCommand) {  // #2100
  io.text(m.leader_id, 16, "leader_id"); io.f4(F(behind_m)); io.f4(F(right_m)); io.f4(F(above_m));
}
VSM_BODY(TargetDesignationCommand) {  // #2101
  io.stations(F(station)); io.text(m.target_id, 16, "target_id");
}

#undef F
#undef VSM_BODY

// Fields an Ed 2 frame carries, for the messages with a presence set.
template <class T> void mark_edition25_fields(T&) {}
void mark_edition25_fields(VehicleOperatingStates& m) {
  using F = VehicleOperatingStates::Field;
  m.present = FieldSet<F>::all();
  m.present.clear(F::BingoEnergy);
  m.present.clear(F::VehicleState);
  m.present.clear(F::ThrustDirection);
  m.present.clear(F::Thrust);
}

constexpr std::size_t kPrefixBytes = 16;  // Time Stamp D8, Vehicle ID I4, CUCS ID I4

template <class T>
std::size_t body_size(const Edition25Options& o) {
  Sizer s{o};
  const T probe{};
  body(s, probe);
  return s.n;
}
template <class T>
unsigned text_fields(const Edition25Options& o) {
  Sizer s{o};
  const T probe{};
  body(s, probe);
  return s.texts;
}

struct DecodeContext {
  const Edition25Options& o;
  LoiBitMapping loi;
  const std::uint8_t* data;  // Message Data (prefix included)
  std::size_t length;        // its length
  Header& header;
  Message& message;
};

// Read prefix and body from data with the given short-string mask.
// @return the bytes consumed, or 0 when a short string had no NUL within its width.
template <class T>
std::size_t read_frame(const DecodeContext& c, const std::uint8_t* data, std::uint32_t short_mask,
                       Header& h, T& m, bool& non_finite) {
  Reader r{c.o, c.loi, data};
  r.short_mask = short_mask;
  r.time_d8(h.time_s, "time_s");
  h.time_present = true;
  h.vehicle_id = get_u32(r.p);
  h.cucs_id = get_u32(r.p);
  body(r, m);
  non_finite = r.non_finite;
  return r.unterminated ? 0 : static_cast<std::size_t>(r.p - data);
}

template <class T>
DecodeReason decode_as(DecodeContext& c) {
  const std::size_t fixed = kPrefixBytes + body_size<T>(c.o);
  Header h = c.header;
  T m{};
  bool non_finite = false;
  if (c.length == fixed) {
    (void)read_frame(c, c.data, 0, h, m, non_finite);
  } else {
    // Tolerant reading of short NUL-terminated strings (Edition25Options::accept_short_strings):
    // only a body shorter than the table, with strings, from a CUCS the option covers.
    const unsigned n = text_fields<T>(c.o);
    const std::uint8_t* cucs_at = c.data + 12;
    if (!c.o.accept_short_strings || n == 0 || n > 8 || c.length > fixed ||
        c.length < kPrefixBytes || !c.o.short_strings_for(get_u32(cucs_at))) {
      return DecodeReason::WrongBodyLength;
    }
    // A zero-padded copy: every reading stays within the table's length.
    std::array<std::uint8_t, kEdition25MaxDataBytes + 1> padded{};
    if (fixed > padded.size()) return DecodeReason::WrongBodyLength;  // (no table is that long)
    std::copy_n(c.data, c.length, padded.begin());
    const std::uint32_t all = (1u << n) - 1u;
    std::uint32_t found = 0;
    std::size_t matches = 0;
    for (std::uint32_t mask = all; mask != 0; --mask) {  // all short first, then the mixes
      Header th = c.header;
      T tm{};
      bool tn = false;
      if (read_frame(c, padded.data(), mask, th, tm, tn) != c.length) continue;
      if (matches > 0 && tm == m) continue;  // a string of full width reads alike both ways
      if (matches == 0) {
        found = mask;
        h = th;
        m = tm;
        non_finite = tn;
      }
      ++matches;
      if (mask == all) break;  // the whole short form fits: take it
    }
    if (matches == 0 || (matches > 1 && found != all)) return DecodeReason::WrongBodyLength;
  }
  if (non_finite) return DecodeReason::NonFiniteValue;
  mark_edition25_fields(m);
  h.ack_requested = false;
  c.header = h;
  if (auto* held = std::get_if<T>(&c.message)) {
    *held = m;
  } else {
    c.message.template emplace<T>(m);
  }
  return DecodeReason::Ok;
}

using DecodeFn = DecodeReason (*)(DecodeContext&);
template <std::size_t... I>
constexpr std::array<DecodeFn, sizeof...(I)> make_decode_table(std::index_sequence<I...>) {
  return {&decode_as<std::variant_alternative_t<I, Message>>...};
}
constexpr auto kDecodeTable = make_decode_table(std::make_index_sequence<kMessageKindCount>{});

// Ed 2.5 message number -> kind index (0xFF = none).
constexpr std::size_t kMaxEdition25Type = 2101;
const std::array<std::uint8_t, kMaxEdition25Type + 1>& edition25_kinds() {
  static const auto table = [] {
    std::array<std::uint8_t, kMaxEdition25Type + 1> t{};
    t.fill(0xFF);
    for (std::size_t i = 0; i < kMessageKindCount; ++i) {
      t[message_info(static_cast<MessageKind>(i)).edition25_type] = static_cast<std::uint8_t>(i);
    }
    return t;
  }();
  return table;
}

}  // namespace

Edition25Codec::Edition25Codec(const CodecConfig& config) : Codec(config) {
  std::string error;
  if (!config.is_valid(&error)) throw Error(error);
  (void)edition25_kinds();
}

std::size_t Edition25Codec::data_length(MessageKind kind) const {
  std::size_t n = 0;
  const auto i = static_cast<std::size_t>(kind);
  if (i >= kMessageKindCount) return 0;
  // Measure the alternative of index i and measure it.
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((i == I ? (n = body_size<std::variant_alternative_t<I, Message>>(config_.edition25), 0) : 0), ...);
  }(std::make_index_sequence<kMessageKindCount>{});
  return kPrefixBytes + n;
}

EncodeResult Edition25Codec::encode(const Header& header, const Message& message,
                                    std::span<std::uint8_t> out) const {
  const Edition25Options& o = config_.edition25;
  return std::visit(
      [&](const auto& m) -> EncodeResult {
        using T = std::decay_t<decltype(m)>;
        const bool short_text = o.write_short_strings && o.short_strings_for(header.cucs_id);
        std::size_t length = kPrefixBytes + body_size<T>(o);
        if (short_text) {
          Sizer sz{o, true};
          body(sz, m);
          length = kPrefixBytes + sz.n;
        }
        const std::size_t frame = kEdition25HeaderBytes + length + kEdition25ChecksumBytes;
        if (out.size() < frame) return {EncodeStatus::BufferTooSmall, 0, "out"};
        std::uint8_t* const start = out.data();
        std::uint8_t* p = start;
        // IDD Version C10, NUL padded.
        const std::string_view idd = o.idd_version.view();
        std::copy_n(idd.data(), idd.size(), p);
        std::fill(p + idd.size(), p + 10, std::uint8_t{0});
        p += 10;
        put_u32(p, header.instance_id);
        put_u32(p, message_info(kind_of(message)).edition25_type);
        put_u32(p, static_cast<std::uint32_t>(length));
        put_u32(p, 0);  // Stream ID
        put_u32(p, o.packet_sequence_number);
        Writer w{o, config_.loi_bits, p, short_text};
        w.time_d8(header.time_s, "time_s");
        put_u32(w.p, header.vehicle_id);
        put_u32(w.p, header.cucs_id);
        body(w, m);
        if (w.status != EncodeStatus::Ok) return {w.status, 0, w.field};
        p = w.p;
        put_u32(p, byte_sum(start, static_cast<std::size_t>(p - start)));
        return {EncodeStatus::Ok, frame, ""};
      },
      message);
}

FrameResult Edition25Codec::decode_frame(std::span<const std::uint8_t> bytes, Header& header,
                                         Message& message) {
  FrameResult r;
  auto finish = [&](DecodeReason reason) {
    r.reason = reason;
    ++stats_.frames[static_cast<std::size_t>(reason)];
    if (r.idd_version_mismatch) ++stats_.idd_version_mismatches;
    return r;
  };
  if (bytes.empty()) return finish(DecodeReason::EmptyDatagram);
  if (bytes.size() < kEdition25HeaderBytes + kEdition25ChecksumBytes) {
    return finish(DecodeReason::Truncated);
  }
  const std::uint8_t* p = bytes.data() + 10;
  const std::uint32_t instance = get_u32(p);
  r.wire_type = get_u32(p);
  const std::uint32_t length = get_u32(p);
  if (length == 0 || length > kEdition25MaxDataBytes) return finish(DecodeReason::LengthOutOfRange);
  const std::size_t frame = kEdition25HeaderBytes + length + kEdition25ChecksumBytes;
  if (frame > bytes.size()) return finish(DecodeReason::LengthBeyondDatagram);
  const std::uint8_t* sum_at = bytes.data() + frame - kEdition25ChecksumBytes;
  if (byte_sum(bytes.data(), frame - kEdition25ChecksumBytes) != get_u32(sum_at)) {
    return finish(DecodeReason::BadChecksum);
  }
  // IDD Version: compare the C10 field with the configured string (NUL padded).
  const std::string_view idd = config_.edition25.idd_version.view();
  for (std::size_t i = 0; i < 10; ++i) {
    const std::uint8_t want = i < idd.size() ? static_cast<std::uint8_t>(idd[i]) : 0;
    if (bytes[i] != want) {
      r.idd_version_mismatch = true;
      break;
    }
  }
  if (r.idd_version_mismatch && config_.edition25.require_idd_version) {
    return finish(DecodeReason::WrongIddVersion);
  }
  r.size = frame;  // delimited and checksummed: later errors skip only this frame
  const auto& kinds = edition25_kinds();
  if (r.wire_type > kMaxEdition25Type || kinds[r.wire_type] == 0xFF) {
    return finish(DecodeReason::UnknownMessageType);
  }
  const std::size_t k = kinds[r.wire_type];
  r.kind = static_cast<MessageKind>(k);
  Header h = header;
  h.instance_id = instance;
  DecodeContext c{config_.edition25, config_.loi_bits, bytes.data() + kEdition25HeaderBytes,
                  length, h, message};
  const DecodeReason reason = kDecodeTable[k](c);
  if (reason == DecodeReason::Ok) header = h;
  return finish(reason);
}

}  // namespace vsm
