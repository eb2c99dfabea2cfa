// SimulatedVehicleAdapter's payload side: #200/#201 onto the avsim gimbals, #302 from them,
// #300/#301 from their configuration, and the #804 conversions.
#include <cmath>
#include <limits>

#include "avsim_vsm/adapter.hpp"
#include "payload_conversion.hpp"

namespace avsim_vsm {
namespace {
double kNaN() { return std::numeric_limits<double>::quiet_NaN(); }
}  // namespace

namespace internal {
namespace {

std::optional<avsim::GimbalMode> to_avsim(vsm::PayloadOperatingMode m) {
  const auto v = static_cast<int>(m);
  if (v < 0 || v > static_cast<int>(avsim::GimbalMode::Calibrating)) return std::nullopt;
  return static_cast<avsim::GimbalMode>(v);  // the same order (#201)
}
std::optional<avsim::PointingMode> to_avsim(vsm::PayloadPointingMode m) {
  const auto v = static_cast<int>(m);
  if (v < 0 || v > static_cast<int>(avsim::PointingMode::TargetSlaved)) return std::nullopt;
  return static_cast<avsim::PointingMode>(v);
}
std::optional<avsim::ImageOutput> to_avsim(vsm::ImageOutput o) {
  const auto v = static_cast<int>(o);
  if (v < 0 || v > static_cast<int>(avsim::ImageOutput::Both)) return std::nullopt;
  return static_cast<avsim::ImageOutput>(v);
}

std::int16_t px(int v) { return static_cast<std::int16_t>(std::min(v, 32767)); }

}  // namespace

std::vector<vsm::PayloadStation> payload_stations(const avsim::PayloadSet& payloads) {
  std::vector<vsm::PayloadStation> out;
  for (const avsim::Gimbal& g : payloads.gimbals()) {
    const avsim::GimbalConfig& c = g.config();
    vsm::PayloadStation p;
    p.station = c.station;
    p.configuration.payload_type = c.eo.present && c.ir.present ? vsm::PayloadType::EoIr
                                   : c.eo.present               ? vsm::PayloadType::Eo
                                                                : vsm::PayloadType::Ir;
    p.configuration.station_door = vsm::StationDoor::No;
    p.eo_ir.eo_ir_type.assign(c.name);
    p.eo_ir.eo_ir_type_revision = 1;
    if (c.eo.present) {
      p.eo_ir.eo_horizontal_pixels = px(c.eo.width_px);
      p.eo_ir.eo_vertical_pixels = px(c.eo.height_px);
    }
    if (c.ir.present) {
      p.eo_ir.ir_horizontal_pixels = px(c.ir.width_px);
      p.eo_ir.ir_vertical_pixels = px(c.ir.height_px);
    }
    p.eo_ir.field_of_regard_elevation_min_rad = c.min_elevation_rad;
    p.eo_ir.field_of_regard_elevation_max_rad = c.max_elevation_rad;
    p.eo_ir.field_of_regard_azimuth_min_rad = c.min_azimuth_rad;
    p.eo_ir.field_of_regard_azimuth_max_rad = c.max_azimuth_rad;
    out.push_back(p);
  }
  return out;
}

avsim::PayloadCommand payload_command_of(const vsm::PayloadActionWaypoint& w, int station) {
  avsim::PayloadCommand c;
  c.station = station;
  if (w.sensor_1_mode <= static_cast<int>(avsim::GimbalMode::Calibrating)) {
    c.mode = static_cast<avsim::GimbalMode>(w.sensor_1_mode);
  }
  if (w.sensor_output <= static_cast<int>(avsim::ImageOutput::Both)) {
    c.image_output = static_cast<avsim::ImageOutput>(w.sensor_output);
  }
  if (w.sensor_pointing_mode >= 1 && w.sensor_pointing_mode <= 5) {
    c.pointing = static_cast<avsim::PointingMode>(w.sensor_pointing_mode);
  }
  switch (c.pointing.value_or(avsim::PointingMode::NoValue)) {
    case avsim::PointingMode::AngleRelative:
      c.azimuth_rad = w.payload_azimuth_rad;
      c.elevation_rad = w.payload_elevation_rad;
      break;
    case avsim::PointingMode::LatLonSlaved:
    case avsim::PointingMode::TargetSlaved:
      c.latitude_rad = w.starepoint_latitude_rad;
      c.longitude_rad = w.starepoint_longitude_rad;
      c.altitude_m = w.starepoint_altitude_type == vsm::AltitudeType::Agl ? kNaN() : w.starepoint_altitude_m;
      break;
    default:
      break;
  }
  return c;
}

void fill_payload_action(vsm::PayloadActionWaypoint& w, const avsim::PayloadCommand& c) {
  w.station = vsm::StationSet{};
  w.station.add(c.station);
  w.sensor_1_mode = c.mode ? static_cast<std::uint8_t>(*c.mode) : 255;
  w.sensor_output = c.image_output ? static_cast<std::uint8_t>(*c.image_output) : 255;
  w.sensor_pointing_mode = c.pointing ? static_cast<std::uint8_t>(*c.pointing) : 0;
  if (std::isfinite(c.latitude_rad)) {
    w.starepoint_latitude_rad = c.latitude_rad;
    w.starepoint_longitude_rad = c.longitude_rad;
    w.starepoint_altitude_type = std::isnan(c.altitude_m) ? vsm::AltitudeType::Agl : vsm::AltitudeType::Wgs84;
    w.starepoint_altitude_m = std::isnan(c.altitude_m) ? 0.0 : c.altitude_m;
  }
  if (std::isfinite(c.azimuth_rad)) w.payload_azimuth_rad = c.azimuth_rad;
  if (std::isfinite(c.elevation_rad)) w.payload_elevation_rad = c.elevation_rad;
}

}  // namespace internal

vsm::EoIrLaserOperatingState SimulatedVehicleAdapter::payload_state(int station) const {
  vsm::EoIrLaserOperatingState s;
  const avsim::Gimbal* g = vehicle_.payloads().find(station);
  if (g == nullptr) return s;
  const avsim::GimbalConfig& c = g->config();
  const avsim::GimbalStatus& st = g->status();
  s.addressed_sensor = static_cast<std::uint8_t>((c.eo.present ? vsm::kSensorEo : 0) |
                                                 (c.ir.present ? vsm::kSensorIr : 0) |
                                                 (c.rangefinder ? vsm::kSensorLaser : 0));
  s.system_operating_mode = static_cast<vsm::PayloadOperatingMode>(static_cast<int>(st.mode));
  s.image_output_state = static_cast<vsm::ImageOutput>(static_cast<int>(st.image_output));
  s.centreline_elevation_rad = st.elevation_rad;
  s.centreline_azimuth_rad = st.azimuth_rad;
  s.vertical_fov_rad = st.vfov_rad;
  s.horizontal_fov_rad = st.hfov_rad;
  s.sensor_rotation_rad = 0.0;
  s.image_position_valid = st.image_valid;
  if (st.image_valid) {
    s.image_latitude_rad = st.image_latitude_rad;
    s.image_longitude_rad = st.image_longitude_rad;
    s.image_altitude_m = st.image_altitude_m;
  }
  s.pointing_mode_state = static_cast<vsm::PayloadPointingMode>(static_cast<int>(st.pointing));
  s.reported_range_m = st.range_valid ? st.laser_range_m : 0.0;
  s.laser_status = st.laser_firing ? 1 : 0;
  return s;
}

// Turns a refusal into the VSM's answer and remembers why (payload_refusal_text()).
vsm::CommandResult SimulatedVehicleAdapter::payload_result(avsim::PayloadCommandResult r,
                                                            int station) {
  if (r == avsim::PayloadCommandResult::Accepted) return vsm::CommandResult::Accepted;
  const avsim::Gimbal* g = vehicle_.payloads().find(station);
  last_payload_refusal_ = (g != nullptr && r != avsim::PayloadCommandResult::NotAvailable)
                              ? g->status().last_refusal_text
                              : vehicle_.payloads().last_refusal_text();
  return r == avsim::PayloadCommandResult::NoSuchStation ? vsm::CommandResult::Unsupported
                                                         : vsm::CommandResult::Rejected;
}

vsm::CommandResult SimulatedVehicleAdapter::steer_payload(const vsm::PayloadSteeringCommand& cmd) {
  vsm::CommandResult result = vsm::CommandResult::Accepted;
  for (int station = 1; station <= 32; ++station) {
    if (!cmd.station.has(station)) continue;
    steering_[station] = cmd;
    const avsim::Gimbal* g = vehicle_.payloads().find(station);
    avsim::PayloadCommand c;
    c.station = station;
    if (g != nullptr) {
      // The #200 values feed the pointing mode #201 selected.
      const avsim::PointingMode p = g->status().pointing;
      if (p != avsim::PointingMode::NoValue) {
        if (const auto pc = pointing_command(station, p)) {
          c = *pc;
        } else {
          result = payload_result(avsim::PayloadCommandResult::InvalidValue, station);
          last_payload_refusal_ = "payload station " + std::to_string(station) +
                                  ": no target near the #200 stare point to track";
          continue;
        }
      }
      // Zoom of the output camera (both: the EO camera).
      const avsim::GimbalConfig& gc = g->config();
      const bool ir = g->status().image_output == avsim::ImageOutput::Ir;
      const avsim::CameraConfig& cam = ir ? gc.ir : gc.eo;
      double hfov = kNaN();
      switch (cmd.zoom) {
        case vsm::ZoomCommand::UseFov: hfov = cmd.horizontal_fov_rad; break;
        case vsm::ZoomCommand::ZoomIn: hfov = cam.min_hfov_rad; break;
        case vsm::ZoomCommand::ZoomOut: hfov = cam.max_hfov_rad; break;
        default: break;
      }
      (ir ? c.ir_hfov_rad : c.eo_hfov_rad) = hfov;
    }
    const avsim::PayloadCommandResult r = vehicle_.command_payload(c);
    if (r != avsim::PayloadCommandResult::Accepted) result = payload_result(r, station);
  }
  return result;
}

std::optional<avsim::PayloadCommand> SimulatedVehicleAdapter::pointing_command(
    int station, avsim::PointingMode p) const {
  avsim::PayloadCommand c;
  c.station = station;
  c.pointing = p;
  const avsim::Gimbal* g = vehicle_.payloads().find(station);
  auto it = steering_.find(station);
  const vsm::PayloadSteeringCommand* s = it != steering_.end() ? &it->second : nullptr;
  switch (p) {
    case avsim::PointingMode::NoValue: break;
    case avsim::PointingMode::AngleRelative:
      c.azimuth_rad = s ? s->centreline_azimuth_rad : (g ? g->status().azimuth_rad : 0.0);
      c.elevation_rad = s ? s->centreline_elevation_rad : (g ? g->status().elevation_rad : 0.0);
      break;
    case avsim::PointingMode::SlewRelative:
    case avsim::PointingMode::SlewInertial:
      c.azimuth_rate_rad_s = s ? s->horizontal_slew_rate_rad_s : 0.0;
      c.elevation_rate_rad_s = s ? s->vertical_slew_rate_rad_s : 0.0;
      break;
    case avsim::PointingMode::TargetSlaved:
      // A target designated by id (#2101) wins over the #200 point.
      if (auto d = designated_.find(station); d != designated_.end()) {
        c.target_id = d->second;
        break;
      }
      [[fallthrough]];
    case avsim::PointingMode::LatLonSlaved: {
      // The #200 stare point; without one, the present image centre.
      if (s != nullptr && (s->latitude_rad != 0.0 || s->longitude_rad != 0.0)) {
        c.latitude_rad = s->latitude_rad;
        c.longitude_rad = s->longitude_rad;
        c.altitude_m = s->altitude_type == vsm::AltitudeType::Agl ? kNaN() : s->altitude_m;
      } else if (g != nullptr && g->status().image_valid) {
        c.latitude_rad = g->status().image_latitude_rad;
        c.longitude_rad = g->status().image_longitude_rad;
        c.altitude_m = g->status().image_altitude_m;
      } else {
        return std::nullopt;
      }
      break;
    }
  }
  return c;
}

vsm::CommandResult SimulatedVehicleAdapter::command_eo_ir(const vsm::EoIrLaserPayloadCommand& cmd) {
  vsm::CommandResult result = vsm::CommandResult::Accepted;
  for (int station = 1; station <= 32; ++station) {
    if (!cmd.station.has(station)) continue;
    avsim::PayloadCommand c;
    c.station = station;
    if (const auto p = internal::to_avsim(cmd.pointing_mode); p && *p != avsim::PointingMode::NoValue) {
      const auto pc = pointing_command(station, *p);
      if (!pc) {
        result = payload_result(avsim::PayloadCommandResult::InvalidValue, station);
        last_payload_refusal_ = "payload station " + std::to_string(station) + ": " +
                                avsim::to_string(*p) + " needs a #200 stare point (or a valid image centre)";
        continue;
      }
      c = *pc;
    }
    c.mode = internal::to_avsim(cmd.system_operating_mode);
    c.image_output = internal::to_avsim(cmd.image_output);
    if ((cmd.addressed_sensor & vsm::kSensorLaser) != 0) c.laser_firing = cmd.fire_laser != 0;
    const avsim::PayloadCommandResult r = vehicle_.command_payload(c);
    if (r != avsim::PayloadCommandResult::Accepted) result = payload_result(r, station);
  }
  return result;
}

}  // namespace avsim_vsm
