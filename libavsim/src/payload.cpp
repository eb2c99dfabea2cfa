// avsim::Gimbal and avsim::PayloadSet: the EO/IR gimbal model (pointing, servo, image centre).
#include "avsim/payload.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "avsim/vehicle_config.hpp"  // avsim::Error
#include "fdm/earth.hpp"

namespace avsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a;
}

// LOS unit vector in the base frame for gimbal angles.
Eigen::Vector3d los_of(double az, double el) {
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};
}

void angles_of(const Eigen::Vector3d& u, double& az, double& el) {
  const double h = std::hypot(u.x(), u.y());
  el = std::atan2(-u.z(), h);
  az = h > 1e-12 ? std::atan2(u.y(), u.x()) : az;  // at the pole keep the azimuth
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool in_sector(const MaskSector& m, double az, double el) {
  if (el < m.min_elevation_rad || el > m.max_elevation_rad) return false;
  const double lo = wrap_pi(m.min_azimuth_rad), hi = wrap_pi(m.max_azimuth_rad);
  const double a = wrap_pi(az);
  return lo <= hi ? (a >= lo && a <= hi) : (a >= lo || a <= hi);
}

double terrain_elevation(const Terrain* t, double lat, double lon) {
  return t != nullptr ? t->elevation_m(lat, lon) : 0.0;
}

std::string deg(double rad) {
  std::ostringstream s;
  s << rad / kDeg << " deg";
  return s.str();
}

std::string camera_problem(const CameraConfig& c, const char* which) {
  if (!c.present) return {};
  std::ostringstream e;
  if (!(c.min_hfov_rad > 0.0 && c.min_hfov_rad <= c.max_hfov_rad)) {
    e << which << ".min_hfov_rad = " << c.min_hfov_rad << " (must be in (0, max_hfov_rad])";
  } else if (!(c.max_hfov_rad <= 170.0 * kDeg)) {
    e << which << ".max_hfov_rad = " << c.max_hfov_rad << " (must be at most 170 deg)";
  } else if (!(c.aspect > 0.0 && c.aspect <= 2.0)) {
    e << which << ".aspect = " << c.aspect << " (must be in (0, 2])";
  } else if (!(c.zoom_time_s > 0.0 && c.zoom_time_s <= 60.0)) {
    e << which << ".zoom_time_s = " << c.zoom_time_s << " (must be in (0, 60] s)";
  } else if (!(c.width_px >= 1 && c.width_px <= 65535 && c.height_px >= 1 && c.height_px <= 65535)) {
    e << which << ": width_px/height_px = " << c.width_px << "/" << c.height_px
      << " (must be in [1, 65535])";
  }
  return e.str();
}

// Rotation of the gimbal base frame into body axes.
Eigen::Matrix3d body_from_base(const GimbalConfig& c) {
  return (Eigen::AngleAxisd(c.mount_yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(c.mount_pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c.mount_roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

const char* to_string(GimbalMode m) {
  switch (m) {
    case GimbalMode::Stowed: return "Stowed";
    case GimbalMode::Off: return "Off";
    case GimbalMode::Caged: return "Caged";
    case GimbalMode::Initialising: return "Initialising";
    case GimbalMode::Standby: return "Standby";
    case GimbalMode::Active: return "Active";
    case GimbalMode::Calibrating: return "Calibrating";
  }
  return "?";
}

const char* to_string(PointingMode m) {
  switch (m) {
    case PointingMode::NoValue: return "NoValue";
    case PointingMode::AngleRelative: return "AngleRelative";
    case PointingMode::SlewRelative: return "SlewRelative";
    case PointingMode::SlewInertial: return "SlewInertial";
    case PointingMode::LatLonSlaved: return "LatLonSlaved";
    case PointingMode::TargetSlaved: return "TargetSlaved";
  }
  return "?";
}

const char* to_string(ImageOutput o) {
  switch (o) {
    case ImageOutput::None: return "None";
    case ImageOutput::Eo: return "Eo";
    case ImageOutput::Ir: return "Ir";
    case ImageOutput::Both: return "Both";
  }
  return "?";
}

const char* to_string(PayloadCommandResult r) {
  switch (r) {
    case PayloadCommandResult::Accepted: return "Accepted";
    case PayloadCommandResult::NoSuchStation: return "NoSuchStation";
    case PayloadCommandResult::OutsideFieldOfRegard: return "OutsideFieldOfRegard";
    case PayloadCommandResult::UnknownTarget: return "UnknownTarget";
    case PayloadCommandResult::InvalidValue: return "InvalidValue";
    case PayloadCommandResult::NotAvailable: return "NotAvailable";
  }
  return "?";
}

bool GimbalConfig::continuous_azimuth() const {
  return max_azimuth_rad - min_azimuth_rad >= 2.0 * kPi - 1e-9;
}

std::string GimbalConfig::validate() const {
  std::ostringstream e;
  e << "payload station " << station << ": ";
  const std::size_t prefix = e.str().size();
  auto bad = [&](const char* slot, double v, const char* range) {
    if (static_cast<std::size_t>(e.tellp()) == prefix) {
      e << slot << " = " << v << " (must be " << range << ")";
    }
  };
  if (!(station >= 1 && station <= 32)) bad("station", station, "in 1..32");
  if (!mount_body_m.allFinite() || mount_body_m.cwiseAbs().maxCoeff() > 100.0) {
    bad("mount_body_m", mount_body_m.cwiseAbs().maxCoeff(), "finite, each within 100 m");
  }
  for (auto [slot, v] : {std::pair{"mount_roll_rad", mount_roll_rad},
                         std::pair{"mount_pitch_rad", mount_pitch_rad},
                         std::pair{"mount_yaw_rad", mount_yaw_rad}}) {
    if (!(std::abs(v) <= kPi)) bad(slot, v, "in [-pi, pi]");
  }
  if (!(std::isfinite(min_azimuth_rad) && min_azimuth_rad >= -2 * kPi && min_azimuth_rad <= 2 * kPi)) {
    bad("min_azimuth_rad", min_azimuth_rad, "finite, within 2 pi");
  }
  if (!(std::isfinite(max_azimuth_rad) && max_azimuth_rad > min_azimuth_rad &&
        max_azimuth_rad <= 2 * kPi)) {
    bad("max_azimuth_rad", max_azimuth_rad, "above min_azimuth_rad, within 2 pi");
  }
  if (!(min_elevation_rad >= -kPi / 2 && min_elevation_rad < max_elevation_rad)) {
    bad("min_elevation_rad", min_elevation_rad, "in [-pi/2, max_elevation_rad)");
  }
  if (!(max_elevation_rad <= kPi / 2)) bad("max_elevation_rad", max_elevation_rad, "at most pi/2");
  if (!(max_rate_rad_s > 0.0 && max_rate_rad_s <= 20.0)) bad("max_rate_rad_s", max_rate_rad_s, "in (0, 20]");
  if (!(max_acceleration_rad_s2 > 0.0 && max_acceleration_rad_s2 <= 200.0)) {
    bad("max_acceleration_rad_s2", max_acceleration_rad_s2, "in (0, 200]");
  }
  if (!(servo_gain_1_s > 0.0 && servo_gain_1_s <= 100.0)) bad("servo_gain_1_s", servo_gain_1_s, "in (0, 100]");
  auto inside = [&](const char* slot, double az, double el) {
    const bool az_ok = continuous_azimuth() ||
                       (std::isfinite(az) && az >= min_azimuth_rad && az <= max_azimuth_rad);
    if (!std::isfinite(az) || !az_ok) bad(slot, az, "inside the azimuth limits");
    if (!(el >= min_elevation_rad && el <= max_elevation_rad)) bad(slot, el, "inside the elevation limits");
  };
  inside("stow_azimuth_rad/stow_elevation_rad", stow_azimuth_rad, stow_elevation_rad);
  inside("cage_azimuth_rad/cage_elevation_rad", cage_azimuth_rad, cage_elevation_rad);
  if (!(initialise_s >= 0.0 && initialise_s <= 60.0)) bad("initialise_s", initialise_s, "in [0, 60] s");
  if (static_cast<std::size_t>(e.tellp()) == prefix) {
    if (!eo.present && !ir.present) return e.str() + "eo, ir: at least one camera must be present";
    for (auto [cam, which] : {std::pair{&eo, "eo"}, std::pair{&ir, "ir"}}) {
      if (std::string p = camera_problem(*cam, which); !p.empty()) return e.str() + p;
    }
  }
  if (!(rangefinder_min_m >= 0.0 && rangefinder_min_m < rangefinder_max_m)) {
    bad("rangefinder_min_m", rangefinder_min_m, "in [0, rangefinder_max_m)");
  }
  if (!(rangefinder_max_m <= 100e3)) bad("rangefinder_max_m", rangefinder_max_m, "at most 100 km");
  if (!(max_image_range_m > 0.0 && max_image_range_m <= 200e3)) {
    bad("max_image_range_m", max_image_range_m, "in (0, 200 km]");
  }
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const MaskSector& m = mask[i];
    if (!(std::isfinite(m.min_azimuth_rad) && std::isfinite(m.max_azimuth_rad) &&
          std::isfinite(m.min_elevation_rad) && m.min_elevation_rad <= m.max_elevation_rad)) {
      if (static_cast<std::size_t>(e.tellp()) == prefix) {
        e << "mask[" << i << "]: angles must be finite with min_elevation <= max_elevation";
      }
    }
  }
  if (static_cast<std::size_t>(e.tellp()) == prefix) return {};
  return e.str();
}

Gimbal::Gimbal(const GimbalConfig& config) : config_(config) {
  if (const std::string err = config_.validate(); !err.empty()) throw Error(err);
  status_.mode = config_.initial_mode;
  status_.image_output = config_.eo.present ? ImageOutput::Eo : ImageOutput::Ir;
  status_.azimuth_rad = config_.stow_azimuth_rad;
  status_.elevation_rad = config_.stow_elevation_rad;
  if (config_.initial_mode == GimbalMode::Caged) {
    status_.azimuth_rad = config_.cage_azimuth_rad;
    status_.elevation_rad = config_.cage_elevation_rad;
  }
  az_cmd_rad_ = status_.azimuth_rad;
  el_cmd_rad_ = status_.elevation_rad;
  status_.eo_hfov_rad = eo_hfov_cmd_rad_ = config_.eo.present ? config_.eo.max_hfov_rad : 0.0;
  status_.ir_hfov_rad = ir_hfov_cmd_rad_ = config_.ir.present ? config_.ir.max_hfov_rad : 0.0;
  mode_timer_s_ = config_.initialise_s;
}

bool Gimbal::in_field_of_regard(double az, double el) const {
  const double a = wrap_pi(az);
  const bool az_ok = config_.continuous_azimuth() ||
                     (a >= config_.min_azimuth_rad && a <= config_.max_azimuth_rad);
  return az_ok && el >= config_.min_elevation_rad && el <= config_.max_elevation_rad;
}

PayloadCommandResult Gimbal::refuse(PayloadCommandResult r, std::string why) {
  ++status_.refused_commands;
  status_.last_refusal = r;
  std::ostringstream s;
  s << "payload station " << config_.station << ": " << why;
  status_.last_refusal_text = s.str();
  return r;
}

PayloadCommandResult Gimbal::command(const PayloadCommand& c, const TargetSource* targets) {
  using R = PayloadCommandResult;
  // Check everything first: a refused command changes nothing.
  if (c.pointing) {
    switch (*c.pointing) {
      case PointingMode::NoValue: break;
      case PointingMode::AngleRelative: {
        if (!std::isfinite(c.azimuth_rad) || !std::isfinite(c.elevation_rad)) {
          return refuse(R::InvalidValue, "AngleRelative needs a finite azimuth and elevation");
        }
        if (!in_field_of_regard(c.azimuth_rad, c.elevation_rad)) {
          return refuse(R::OutsideFieldOfRegard,
                        "azimuth " + deg(c.azimuth_rad) + ", elevation " + deg(c.elevation_rad) +
                            " is outside the field of regard (azimuth " +
                            deg(config_.min_azimuth_rad) + " .. " + deg(config_.max_azimuth_rad) +
                            ", elevation " + deg(config_.min_elevation_rad) + " .. " +
                            deg(config_.max_elevation_rad) + ")");
        }
        break;
      }
      case PointingMode::SlewRelative:
      case PointingMode::SlewInertial: {
        const double m = config_.max_rate_rad_s;
        if (!(std::abs(c.azimuth_rate_rad_s) <= m) || !(std::abs(c.elevation_rate_rad_s) <= m)) {
          return refuse(R::InvalidValue, "slew rates " + deg(c.azimuth_rate_rad_s) + "/s, " +
                                             deg(c.elevation_rate_rad_s) +
                                             "/s exceed the gimbal's rate limit " + deg(m) + "/s");
        }
        if (*c.pointing == PointingMode::SlewRelative && std::isfinite(c.azimuth_rad) &&
            std::isfinite(c.elevation_rad) && !in_field_of_regard(c.azimuth_rad, c.elevation_rad)) {
          return refuse(R::OutsideFieldOfRegard,
                        "SlewRelative start angles azimuth " + deg(c.azimuth_rad) +
                            ", elevation " + deg(c.elevation_rad) + " are outside the field of regard");
        }
        break;
      }
      case PointingMode::LatLonSlaved: {
        if (!(std::abs(c.latitude_rad) <= kPi / 2) || !(std::abs(c.longitude_rad) <= kPi)) {
          return refuse(R::InvalidValue, "LatLonSlaved needs latitude in [-90, 90] deg and "
                                         "longitude in [-180, 180] deg");
        }
        if (!std::isnan(c.altitude_m) && !(c.altitude_m >= -500.0 && c.altitude_m <= 30000.0)) {
          return refuse(R::InvalidValue, "stare point altitude must be NaN (terrain) or in "
                                         "[-500, 30000] m");
        }
        break;
      }
      case PointingMode::TargetSlaved: {
        if (c.target_id.empty()) {
          return refuse(R::UnknownTarget, "TargetSlaved needs a target id (or, through a "
                                          "SimulatedVehicle, a point with a player within 500 m)");
        }
        if (targets == nullptr || !targets->find_target(c.target_id)) {
          return refuse(R::UnknownTarget, "no player or vehicle '" + c.target_id + "' to track");
        }
        break;
      }
      default:
        return refuse(R::InvalidValue, "unknown pointing mode");
    }
  }
  if (c.mode && static_cast<int>(*c.mode) > static_cast<int>(GimbalMode::Calibrating)) {
    return refuse(R::InvalidValue, "unknown operating mode");
  }
  auto check_fov = [&](double hfov, const CameraConfig& cam, const char* which) -> std::optional<R> {
    if (std::isnan(hfov)) return std::nullopt;
    if (!cam.present) {
      refuse(R::NotAvailable, std::string("no ") + which + " camera fitted");
      return R::NotAvailable;
    }
    if (!(hfov >= cam.min_hfov_rad * (1 - 1e-9) && hfov <= cam.max_hfov_rad * (1 + 1e-9))) {
      refuse(R::InvalidValue, std::string(which) + " horizontal FOV " + deg(hfov) +
                                  " outside its zoom range " + deg(cam.min_hfov_rad) + " .. " +
                                  deg(cam.max_hfov_rad));
      return R::InvalidValue;
    }
    return std::nullopt;
  };
  if (auto r = check_fov(c.eo_hfov_rad, config_.eo, "EO")) return *r;
  if (auto r = check_fov(c.ir_hfov_rad, config_.ir, "IR")) return *r;
  if (c.image_output) {
    const ImageOutput o = *c.image_output;
    if (static_cast<int>(o) > static_cast<int>(ImageOutput::Both)) {
      return refuse(R::InvalidValue, "unknown image output");
    }
    if ((o == ImageOutput::Eo || o == ImageOutput::Both) && !config_.eo.present) {
      return refuse(R::NotAvailable, "no EO camera fitted");
    }
    if ((o == ImageOutput::Ir || o == ImageOutput::Both) && !config_.ir.present) {
      return refuse(R::NotAvailable, "no IR camera fitted");
    }
  }
  if (c.laser_firing && *c.laser_firing && !config_.rangefinder) {
    return refuse(R::NotAvailable, "no laser rangefinder fitted");
  }

  // Apply.
  if (c.mode) {
    status_.mode = *c.mode;
    if (*c.mode == GimbalMode::Initialising || *c.mode == GimbalMode::Calibrating) {
      mode_timer_s_ = config_.initialise_s;
    }
    have_prev_demand_ = false;
  }
  if (c.pointing) {
    const PointingMode p = *c.pointing;
    status_.pointing = p;
    have_prev_demand_ = false;
    inertial_init_ = false;
    status_.target_lost = false;
    switch (p) {
      case PointingMode::NoValue: break;
      case PointingMode::AngleRelative:
        az_cmd_rad_ = wrap_pi(c.azimuth_rad);
        el_cmd_rad_ = c.elevation_rad;
        break;
      case PointingMode::SlewRelative:
        az_cmd_rad_ = std::isfinite(c.azimuth_rad) ? wrap_pi(c.azimuth_rad) : status_.azimuth_rad;
        el_cmd_rad_ = std::isfinite(c.elevation_rad) ? c.elevation_rad : status_.elevation_rad;
        [[fallthrough]];
      case PointingMode::SlewInertial:
        az_rate_cmd_rad_s_ = c.azimuth_rate_rad_s;
        el_rate_cmd_rad_s_ = c.elevation_rate_rad_s;
        break;
      case PointingMode::LatLonSlaved:
        stare_lat_rad_ = c.latitude_rad;
        stare_lon_rad_ = c.longitude_rad;
        stare_alt_m_ = c.altitude_m;
        break;
      case PointingMode::TargetSlaved:
        target_id_ = c.target_id;
        break;
    }
  }
  if (!std::isnan(c.eo_hfov_rad)) eo_hfov_cmd_rad_ = c.eo_hfov_rad;
  if (!std::isnan(c.ir_hfov_rad)) ir_hfov_cmd_rad_ = c.ir_hfov_rad;
  if (c.image_output) status_.image_output = *c.image_output;
  if (c.laser_firing) status_.laser_firing = *c.laser_firing;
  ++status_.accepted_commands;
  return R::Accepted;
}

void Gimbal::axis(double demand, double demand_rate, double dt, bool azimuth) {
  double& angle = azimuth ? status_.azimuth_rad : status_.elevation_rad;
  double& rate = azimuth ? servo_az_rate_rad_s_ : servo_el_rate_rad_s_;
  const bool wraps = azimuth && config_.continuous_azimuth();
  const double a = config_.max_acceleration_rad_s2;
  const double vmax = config_.max_rate_rad_s;
  const double ff = std::clamp(demand_rate, -vmax, vmax);
  // The demand already moved by this step's feed-forward: the feedback acts on the rest (else
  // the gimbal would settle one step's motion ahead of the demand).
  const double e = (wraps ? wrap_pi(demand - angle) : demand - angle) - ff * dt;
  const double ae = std::abs(e);
  double v_des = ff + std::copysign(std::min(config_.servo_gain_1_s * ae, std::sqrt(2.0 * a * ae)), e);
  v_des = std::clamp(v_des, -vmax, vmax);
  rate += std::clamp(v_des - rate, -a * dt, a * dt);
  angle += rate * dt;
  const double lo = azimuth ? config_.min_azimuth_rad : config_.min_elevation_rad;
  const double hi = azimuth ? config_.max_azimuth_rad : config_.max_elevation_rad;
  if (wraps) {
    angle = wrap_pi(angle);
  } else if (angle < lo || angle > hi) {
    angle = std::clamp(angle, lo, hi);
    rate = 0.0;
  }
}

void Gimbal::step(double dt, const fdm::ModelState& v, const Terrain* terrain,
                  const TargetSource* targets) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  GimbalStatus& s = status_;
  s.time_s += dt;
  // Mode timers.
  if (s.mode == GimbalMode::Initialising || s.mode == GimbalMode::Calibrating) {
    mode_timer_s_ -= dt;
    if (mode_timer_s_ <= 0.0) {
      s.mode = GimbalMode::Standby;
      have_prev_demand_ = false;
    }
  }
  // Frames.
  const Eigen::Matrix3d R_ned_from_body = v.q_ned_from_body.toRotationMatrix();
  const Eigen::Matrix3d R_ecef_from_ned = fdm::R_ecef_from_ned(v.latitude_geod_rad, v.longitude_rad);
  const Eigen::Matrix3d R_ned_from_base = R_ned_from_body * body_from_base(config_);
  const Eigen::Vector3d mount_ecef = v.position_ecef_m + R_ecef_from_ned * (R_ned_from_body * config_.mount_body_m);

  // Stabilisation: in the inertially referenced modes the gimbal keeps last step's LOS fixed in
  // the local level frame while the airframe rotates under it (joint motion not limited by the
  // servo's slew limits, only by the joint limits and 4 x max_rate_rad_s).
  const double az0 = s.azimuth_rad, el0 = s.elevation_rad;
  const bool stabilised = s.mode == GimbalMode::Active &&
                          (s.pointing == PointingMode::SlewInertial ||
                           s.pointing == PointingMode::LatLonSlaved ||
                           s.pointing == PointingMode::TargetSlaved);
  if (stabilised && have_prev_los_) {
    double a = s.azimuth_rad, e = s.elevation_rad;
    angles_of(R_ned_from_base.transpose() * prev_los_ned_, a, e);
    const double cap = 4.0 * config_.max_rate_rad_s * dt;
    const bool wraps = config_.continuous_azimuth();
    double da = std::clamp(wraps ? wrap_pi(a - s.azimuth_rad) : a - s.azimuth_rad, -cap, cap);
    s.azimuth_rad += da;
    if (wraps) {
      s.azimuth_rad = wrap_pi(s.azimuth_rad);
    } else {
      s.azimuth_rad = std::clamp(s.azimuth_rad, config_.min_azimuth_rad, config_.max_azimuth_rad);
    }
    s.elevation_rad = std::clamp(s.elevation_rad + std::clamp(e - s.elevation_rad, -cap, cap),
                                 config_.min_elevation_rad, config_.max_elevation_rad);
  }

  // Demanded LOS (base frame) of the mode.
  double d_az = s.azimuth_rad, d_el = s.elevation_rad;
  double ff_az = 0.0, ff_el = 0.0;
  bool differentiate = false;  // feed-forward from the change of the demand
  bool image_mode = s.mode == GimbalMode::Active || s.mode == GimbalMode::Standby ||
                    s.mode == GimbalMode::Caged;
  s.target_lost = false;
  auto look_at = [&](const Eigen::Vector3d& point_ecef) {
    const Eigen::Vector3d los_ned = R_ecef_from_ned.transpose() * (point_ecef - mount_ecef);
    if (los_ned.norm() < 1e-3) return;
    angles_of(R_ned_from_base.transpose() * los_ned.normalized(), d_az, d_el);
    differentiate = true;
  };
  switch (s.mode) {
    case GimbalMode::Stowed:
      d_az = config_.stow_azimuth_rad;
      d_el = config_.stow_elevation_rad;
      break;
    case GimbalMode::Caged:
      d_az = config_.cage_azimuth_rad;
      d_el = config_.cage_elevation_rad;
      break;
    case GimbalMode::Active:
      switch (s.pointing) {
        case PointingMode::NoValue: break;
        case PointingMode::AngleRelative:
          d_az = az_cmd_rad_;
          d_el = el_cmd_rad_;
          break;
        case PointingMode::SlewRelative:
          az_cmd_rad_ += az_rate_cmd_rad_s_ * dt;
          el_cmd_rad_ += el_rate_cmd_rad_s_ * dt;
          if (config_.continuous_azimuth()) {
            az_cmd_rad_ = wrap_pi(az_cmd_rad_);
          } else {
            az_cmd_rad_ = std::clamp(az_cmd_rad_, config_.min_azimuth_rad, config_.max_azimuth_rad);
          }
          el_cmd_rad_ = std::clamp(el_cmd_rad_, config_.min_elevation_rad, config_.max_elevation_rad);
          d_az = az_cmd_rad_;
          d_el = el_cmd_rad_;
          ff_az = az_rate_cmd_rad_s_;
          ff_el = el_rate_cmd_rad_s_;
          break;
        case PointingMode::SlewInertial: {
          if (!inertial_init_) {
            double az = 0.0;
            angles_of(R_ned_from_base * los_of(s.azimuth_rad, s.elevation_rad), az, ned_el_rad_);
            ned_az_rad_ = az;
            inertial_init_ = true;
          }
          ned_az_rad_ = wrap_pi(ned_az_rad_ + az_rate_cmd_rad_s_ * dt);
          ned_el_rad_ = std::clamp(ned_el_rad_ + el_rate_cmd_rad_s_ * dt, -kPi / 2, kPi / 2);
          angles_of(R_ned_from_base.transpose() * los_of(ned_az_rad_, ned_el_rad_), d_az, d_el);
          differentiate = true;
          break;
        }
        case PointingMode::LatLonSlaved: {
          const double alt = std::isnan(stare_alt_m_)
                                 ? terrain_elevation(terrain, stare_lat_rad_, stare_lon_rad_)
                                 : stare_alt_m_;
          look_at(fdm::ecef_from_geodetic({stare_lat_rad_, stare_lon_rad_, alt}));
          break;
        }
        case PointingMode::TargetSlaved: {
          std::optional<TargetPosition> t =
              targets != nullptr ? targets->find_target(target_id_) : std::nullopt;
          if (t) {
            look_at(fdm::ecef_from_geodetic({t->latitude_rad, t->longitude_rad, t->altitude_m}));
          } else {
            s.target_lost = true;
          }
          break;
        }
      }
      break;
    default:
      break;  // Off, Initialising, Standby, Calibrating: hold
  }
  if (differentiate) {
    // Feed-forward: the demand's own motion in the local level frame (the last demand seen in
    // today's base frame), the airframe's rotation being taken out by the stabilisation.
    if (have_prev_demand_) {
      double pa = d_az, pe = d_el;
      angles_of(R_ned_from_base.transpose() * prev_demand_los_ned_, pa, pe);
      ff_az = wrap_pi(d_az - pa) / dt;
      ff_el = (d_el - pe) / dt;
    }
    prev_demand_los_ned_ = R_ned_from_base * los_of(d_az, d_el);
    have_prev_demand_ = true;
  } else {
    have_prev_demand_ = false;
  }
  s.demanded_azimuth_rad = d_az;
  s.demanded_elevation_rad = d_el;
  // Limit the demand to the field of regard.
  double c_az = d_az, c_el = std::clamp(d_el, config_.min_elevation_rad, config_.max_elevation_rad);
  if (!config_.continuous_azimuth()) {
    const double a = wrap_pi(d_az);
    if (a < config_.min_azimuth_rad || a > config_.max_azimuth_rad) {
      const double to_lo = std::abs(wrap_pi(a - config_.min_azimuth_rad));
      const double to_hi = std::abs(wrap_pi(a - config_.max_azimuth_rad));
      c_az = to_lo < to_hi ? config_.min_azimuth_rad : config_.max_azimuth_rad;
      ff_az = 0.0;
    } else {
      c_az = a;
    }
  }
  if (c_el != d_el) ff_el = 0.0;
  s.outside_field_of_regard =
      s.mode == GimbalMode::Active && (std::abs(wrap_pi(c_az - d_az)) > 1e-9 || c_el != d_el);
  // Servo.
  axis(c_az, ff_az, dt, true);
  axis(c_el, ff_el, dt, false);
  s.servo_azimuth_rate_rad_s = servo_az_rate_rad_s_;
  s.servo_elevation_rate_rad_s = servo_el_rate_rad_s_;
  s.azimuth_rate_rad_s = (config_.continuous_azimuth() ? wrap_pi(s.azimuth_rad - az0) : s.azimuth_rad - az0) / dt;
  s.elevation_rate_rad_s = (s.elevation_rad - el0) / dt;
  // Zoom (log-space rate) and FOV.
  auto zoom = [dt](double& hfov, double cmd, const CameraConfig& c) {
    if (!c.present) return;
    const double r = std::log(c.max_hfov_rad / c.min_hfov_rad) / c.zoom_time_s;
    const double l = std::log(hfov) + std::clamp(std::log(cmd) - std::log(hfov), -r * dt, r * dt);
    hfov = std::clamp(std::exp(l), c.min_hfov_rad, c.max_hfov_rad);
  };
  zoom(s.eo_hfov_rad, eo_hfov_cmd_rad_, config_.eo);
  zoom(s.ir_hfov_rad, ir_hfov_cmd_rad_, config_.ir);
  s.eo_vfov_rad = s.eo_hfov_rad * config_.eo.aspect;
  s.ir_vfov_rad = s.ir_hfov_rad * config_.ir.aspect;
  const bool ir_out = s.image_output == ImageOutput::Ir;
  s.hfov_rad = ir_out ? s.ir_hfov_rad : s.eo_hfov_rad;
  s.vfov_rad = ir_out ? s.ir_vfov_rad : s.eo_vfov_rad;

  // Actual LOS, pointing error, obstruction.
  const Eigen::Vector3d los_base = los_of(s.azimuth_rad, s.elevation_rad);
  s.los_ned = R_ned_from_base * los_base;
  prev_los_ned_ = s.los_ned;
  have_prev_los_ = true;
  s.pointing_error_rad = angle_between(los_of(d_az, d_el), los_base);
  s.obstructed = false;
  for (const MaskSector& m : config_.mask) {
    if (in_sector(m, s.azimuth_rad, s.elevation_rad)) s.obstructed = true;
  }

  // Image centre: the LOS from the mount intersected with the terrain.
  bool hit = false;
  double range = 0.0;
  fdm::GeodeticPosition g_hit;
  if (image_mode) {
    const Eigen::Vector3d d = R_ecef_from_ned * s.los_ned;
    auto height_at = [&](double r, fdm::GeodeticPosition& g) {
      g = fdm::geodetic_from_ecef(mount_ecef + r * d);
      return g.alt_m - terrain_elevation(terrain, g.lat_rad, g.lon_rad);
    };
    fdm::GeodeticPosition g;
    double h = height_at(0.0, g);
    const bool flat = terrain == nullptr || !terrain->has_raster();
    if (flat && h > 0.0) {
      // Flat ground at height h0 above the ellipsoid: the ray meets the ellipsoid of semi-axes
      // (a + h0, b + h0) (closer than a millimetre to the surface of constant height at UAV
      // heights), then Newton steps on the geodetic height make it exact.
      const double h0 = terrain_elevation(terrain, g.lat_rad, g.lon_rad);
      const double A = fdm::kWgs84SemiMajorAxis_m + h0, B = fdm::kWgs84SemiMinorAxis_m + h0;
      const Eigen::Vector3d os(mount_ecef.x() / A, mount_ecef.y() / A, mount_ecef.z() / B);
      const Eigen::Vector3d ds(d.x() / A, d.y() / A, d.z() / B);
      const double qa = ds.squaredNorm(), qb = 2.0 * os.dot(ds), qc = os.squaredNorm() - 1.0;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        double r = (-qb - std::sqrt(disc)) / (2.0 * qa);
        if (r > 0.0 && r <= config_.max_image_range_m * 1.01) {
          fdm::GeodeticPosition gr;
          for (int k = 0; k < 4; ++k) {
            const double hr = height_at(r, gr);
            const double up = -d.dot(fdm::R_ecef_from_ned(gr.lat_rad, gr.lon_rad).col(2));
            if (std::abs(hr) < 1e-3 || up >= 0.0) break;
            r -= hr / up;
          }
          if (r > 0.0 && r <= config_.max_image_range_m) {
            range = r;
            height_at(range, g_hit);
            hit = true;
          }
        }
      }
    } else {
      // Elevation raster: march along the LOS (steps of 0.7 h / sin(depression), 2-200 m), then
      // bisect the crossing to 1 cm.
      const double sin_dep = std::max(s.los_ned.z(), 0.1);
      double r = 0.0;
      for (int i = 0; i < 4000 && h > 0.0 && r < config_.max_image_range_m; ++i) {
        const double ds = std::clamp(0.7 * h / sin_dep, 2.0, 200.0);
        const double r1 = std::min(r + ds, config_.max_image_range_m);
        fdm::GeodeticPosition g1;
        const double h1 = height_at(r1, g1);
        if (h1 <= 0.0) {
          double lo = r, hi = r1;
          for (int k = 0; k < 30 && hi - lo > 0.01; ++k) {
            const double mid = 0.5 * (lo + hi);
            fdm::GeodeticPosition gm;
            (height_at(mid, gm) > 0.0 ? lo : hi) = mid;
          }
          range = 0.5 * (lo + hi);
          height_at(range, g_hit);
          hit = true;
          break;
        }
        if (r1 >= config_.max_image_range_m) break;
        r = r1;
        h = h1;
      }
    }
  }
  s.image_valid = image_mode && hit && !s.obstructed && !s.outside_field_of_regard &&
                  !s.target_lost && s.image_output != ImageOutput::None;
  s.slant_range_m = hit ? range : 0.0;
  if (hit) {
    s.image_latitude_rad = g_hit.lat_rad;
    s.image_longitude_rad = g_hit.lon_rad;
    s.image_altitude_m = g_hit.alt_m;
  }
  s.range_valid = s.laser_firing && config_.rangefinder && hit && !s.obstructed &&
                  s.mode != GimbalMode::Stowed && s.mode != GimbalMode::Off &&
                  range >= config_.rangefinder_min_m && range <= config_.rangefinder_max_m;
  s.laser_range_m = s.range_valid ? range : 0.0;
}

PayloadSet::PayloadSet(const std::vector<GimbalConfig>& configs) {
  for (const GimbalConfig& c : configs) {
    if (find(c.station) != nullptr) {
      throw Error("payload station " + std::to_string(c.station) + ": two payloads at this station");
    }
    gimbals_.emplace_back(c);
  }
}

PayloadCommandResult PayloadSet::command(const PayloadCommand& c, const TargetSource* targets) {
  for (Gimbal& g : gimbals_) {
    if (g.config().station == c.station) return g.command(c, targets);
  }
  ++refused_;
  last_refusal_text_ = "payload station " + std::to_string(c.station) + ": no payload at this station";
  return PayloadCommandResult::NoSuchStation;
}

PayloadCommandResult PayloadSet::refuse(PayloadCommandResult result, std::string why) {
  ++refused_;
  last_refusal_text_ = std::move(why);
  return result;
}

void PayloadSet::step(double dt_s, const fdm::ModelState& vehicle, const Terrain* terrain,
                      const TargetSource* targets) {
  for (Gimbal& g : gimbals_) g.step(dt_s, vehicle, terrain, targets);
}

const Gimbal* PayloadSet::find(int station) const {
  for (const Gimbal& g : gimbals_) {
    if (g.config().station == station) return &g;
  }
  return nullptr;
}

}  // namespace avsim
