// The launch Vehicle flies in FlightMode::Launch: runway take-off (ground roll on the centreline,
// rotation, climb-out) and catapult launch. See LaunchOptions (avsim/vehicle_config.hpp).
#include "launch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fdm/properties.hpp"
#include "fdm/units.hpp"

namespace avsim {

const char* to_string(LaunchMethod m) {
  switch (m) {
    case LaunchMethod::Runway: return "Runway";
    case LaunchMethod::Catapult: return "Catapult";
  }
  return "?";
}

const char* to_string(LaunchPhase p) {
  switch (p) {
    case LaunchPhase::None: return "None";
    case LaunchPhase::GroundRoll: return "GroundRoll";
    case LaunchPhase::Rotation: return "Rotation";
    case LaunchPhase::Catapult: return "Catapult";
    case LaunchPhase::ClimbOut: return "ClimbOut";
    case LaunchPhase::Complete: return "Complete";
    case LaunchPhase::Aborted: return "Aborted";
    case LaunchPhase::Failed: return "Failed";
  }
  return "?";
}

namespace internal {
namespace {

constexpr double kDeg = fdm::units::kDegToRad;
// Above the runway by this much after lift-off, the attitude hold gives way to the climb.
constexpr double kAttitudeHoldHeightM = 10.0;
// Largest heading correction the centreline law asks for on the ground.
constexpr double kMaxCentrelineCorrectionRad = 15.0 * kDeg;

// Which way a positive steering command turns the aircraft: measured on two copies of the model
// rolled for 2 s at take-off throttle, brakes off, one with full steering and one without
// (+1 yaw right, -1 yaw left, 0 no effect: no steerable contact, castering wheels).
double measure_steer_sign(const fdm::Model& model, const LaunchControls& c, double throttle) {
  if (c.steer == fdm::kNoProperty) return 0.0;
  auto roll = [&](double steer) {
    fdm::Model m = model;
    for (auto b : c.brake) {
      if (b != fdm::kNoProperty) m.set_property(b, 0.0);
    }
    for (auto t : c.throttle) m.set_property(t, throttle);
    m.set_property(c.steer, steer);
    m.step(static_cast<int>(std::lround(2.0 / m.options().dt_s)));
    return m.state().psi_rad;
  };
  const double d = wrap_pi(roll(1.0) - roll(0.0));
  if (d > 1e-4) return 1.0;
  if (d < -1e-4) return -1.0;
  return 0.0;
}

}  // namespace

void LaunchRun::set_brakes(fdm::Model& model, double v) const {
  for (auto b : c_.brake) {
    if (b != fdm::kNoProperty) model.set_property(b, v);
  }
}

void LaunchRun::set_throttle(fdm::Model& model, double v) const {
  for (auto t : c_.throttle) model.set_property(t, v);
}

std::string LaunchRun::start(const fdm::Model& model, const NavigationSolution& nav,
                             const LocalFrame& frame, const Vec2& ne, const Runway* runway,
                             const LaunchOptions& options, const LaunchControls& controls,
                             double stall_eas_m_s, double ground_elevation_m, int next_waypoint) {
  if (active()) return "a launch is already in progress (" + std::string(to_string(status_.phase)) + ")";
  // On the ground: a wheel down (gear/wow), or, for a catapult, resting on any contact (skids,
  // STRUCTURE contacts), i.e. within 5 m of the ground at rest.
  const bool wow = controls.wow != fdm::kNoProperty && model.property(controls.wow) > 0.5;
  const bool on_ground = wow || (options.method == LaunchMethod::Catapult &&
                                 nav.altitude_agl_m < 5.0 && nav.true_airspeed_m_s < 1.0 + nav.wind_ned_m_s.norm());
  if (!on_ground) {
    return options.method == LaunchMethod::Runway
               ? "the vehicle is not on its wheels (gear/wow = 0): nothing to take off from"
               : "the vehicle is not at rest on the ground: nothing to launch from";
  }
  if (nav.velocity_ned_m_s.head<2>().norm() > 1.0) {
    char t[96];
    std::snprintf(t, sizeof t, "the vehicle is moving (%.1f m/s): a launch starts at rest",
                  nav.velocity_ned_m_s.head<2>().norm());
    return t;
  }
  LaunchStatus st;
  st.method = options.method;
  st.next_waypoint = next_waypoint;
  if (options.method == LaunchMethod::Runway) {
    if (runway == nullptr) return "runway take-off: no runway given";
    if (const std::string e = runway->validate(); !e.empty()) return "runway take-off: " + e;
    const Vec2 thr = frame.to_ne(runway->threshold_latitude_rad, runway->threshold_longitude_rad);
    const Vec2 u = unit_from_bearing(runway->heading_rad);
    const Vec2 rel = ne - thr;
    const double along = rel.dot(u), cross = rel.dot(right_of(u));
    char t[200];
    if (std::abs(cross) > 0.5 * runway->width_m) {
      std::snprintf(t, sizeof t, "runway '%s': the vehicle is %.1f m off the centreline (half the "
                    "width is %.1f m)", runway->name.c_str(), cross, 0.5 * runway->width_m);
      return t;
    }
    if (along < -20.0 || along > 0.5 * runway->length_m) {
      std::snprintf(t, sizeof t, "runway '%s': the vehicle is %.0f m along it from the threshold "
                    "(a take-off starts between -20 m and half its length, %.0f m)",
                    runway->name.c_str(), along, 0.5 * runway->length_m);
      return t;
    }
    st.runway = runway->name;
    centreline_origin_ = thr;
    course_rad_ = runway->heading_rad;
    ground_m_ = runway->elevation_m;
  } else {
    centreline_origin_ = ne;
    course_rad_ = nav.psi_rad;
    ground_m_ = ground_elevation_m;
  }
  opt_ = options;
  c_ = controls;
  stall_eas_ = stall_eas_m_s;
  origin_ = ne;
  // The line held is the one through the start point along the runway: a start within the half
  // width is lined up, and the navigation's slowly varying GPS bias cancels along it.
  line_origin_ = ne;
  dir_ = unit_from_bearing(course_rad_);
  st.rotation_speed_eas_m_s = std::isnan(options.rotation_speed_eas_m_s) ? 1.1 * stall_eas_m_s
                                                                          : options.rotation_speed_eas_m_s;
  st.climb_speed_eas_m_s = std::isnan(options.climb_speed_eas_m_s) ? 1.3 * stall_eas_m_s
                                                                    : options.climb_speed_eas_m_s;
  st.start_time_s = nav.time_s;
  st.phase = options.method == LaunchMethod::Runway ? LaunchPhase::GroundRoll : LaunchPhase::Catapult;
  steer_sign_ = options.method == LaunchMethod::Runway
                    ? measure_steer_sign(model, controls, options.takeoff_throttle)
                    : 0.0;
  if (options.method == LaunchMethod::Catapult) {
    // The rail's push: the kinetic energy at the rail's end over the stroke, then trimmed as the
    // vehicle moves so that it leaves the rail at the launch speed (drag, friction and thrust
    // act all along).
    catapult_nominal_n_ = model.state().mass_kg * options.catapult_speed_m_s *
                          options.catapult_speed_m_s / (2.0 * options.catapult_stroke_m);
    catapult_force_n_ = catapult_nominal_n_;
    rail_speed_last_ = 0.0;
  }
  i_steer_ = 0.0;
  airborne_s_ = 0.0;
  xt_f_ = 0.0;
  line_xt_ = 0.0;
  climb_init_ = false;
  last_eas_ = nav.equivalent_airspeed_m_s;
  vdot_f_ = 0.0;
  time_s_ = nav.time_s;
  status_ = st;
  return {};
}

void LaunchRun::fail(fdm::Model& model, LaunchPhase phase, const std::string& why) {
  status_.phase = phase;
  status_.message = why;
  set_throttle(model, 0.0);
  model.set_applied_force_body_n(Eigen::Vector3d::Zero());
  if (c_.steer != fdm::kNoProperty) model.set_property(c_.steer, 0.0);
  set_brakes(model, 1.0);
}

bool LaunchRun::abort(fdm::Model& model, const std::string& why) {
  if (status_.phase != LaunchPhase::GroundRoll) return false;
  fail(model, LaunchPhase::Aborted, why);
  return true;
}

void LaunchRun::release(fdm::Model& model) {
  model.set_applied_force_body_n(Eigen::Vector3d::Zero());
  if (c_.steer != fdm::kNoProperty) model.set_property(c_.steer, 0.0);
  if (active()) status_.phase = LaunchPhase::Complete;
}

double LaunchRun::rotation_elevator(double dt, const NavigationSolution& nav, double theta_dem) {
  // Nose-up command positive here; the elevator's sign as measured (JSBSim: negative is nose up).
  const double err = theta_dem - nav.theta_rad;
  i_rotation_ = std::clamp(i_rotation_ + 4.0 * err * dt, -1.0, 1.0);
  const double u = 5.0 * err - 1.0 * nav.body_rates_rad_s.y() + i_rotation_;
  return std::clamp(-c_.sign_elev * u, -1.0, 1.0);
}

double LaunchRun::ground_steering(double dt, fdm::Model& model, const NavigationSolution& nav) {
  // Heading towards the centreline: the runway heading corrected by the cross-track error.
  xt_f_ = line_xt_;
  const double corr = std::clamp(opt_.centreline_gain_1_m * xt_f_,
                                 -kMaxCentrelineCorrectionRad, kMaxCentrelineCorrectionRad);
  const double e_psi = wrap_pi(course_rad_ - corr - nav.psi_rad);
  const double r = nav.body_rates_rad_s.z();
  // Integral: holds the steering a crosswind's weathercock moment needs.
  i_steer_ = std::clamp(i_steer_ + 0.5 * opt_.steering_gain * e_psi * dt, -0.5, 0.5);
  const double u = std::clamp(opt_.steering_gain * e_psi - 0.6 * r + i_steer_, -1.0, 1.0);
  if (c_.steer != fdm::kNoProperty) model.set_property(c_.steer, steer_sign_ * u);
  // The rudder follows the same command, as pedals that move the nose wheel and the rudder
  // together (a positive JSBSim rudder yaws nose left; the measured sign says).
  return -c_.sign_rud * u;
}

LaunchDemand LaunchRun::tick(double dt, fdm::Model& model, const NavigationSolution& nav,
                             const Vec2& ne, bool engines_stopped) {
  LaunchDemand d;
  time_s_ = nav.time_s;
  status_.cross_track_m = (ne - centreline_origin_).dot(right_of(dir_));
  // Offset from the line held, dead-reckoned from the start point on the ground velocity (its
  // noise is small and unbiased; a GPS position's white noise and bias would be steered).
  line_xt_ += nav.velocity_ned_m_s.head<2>().dot(right_of(dir_)) * dt;
  status_.along_track_m = (ne - origin_).dot(dir_);
  d.line_origin = line_origin_;
  d.line_course_rad = course_rad_;
  d.speed_eas_m_s = status_.climb_speed_eas_m_s;
  d.altitude_msl_m = ground_m_ + opt_.climb_altitude_agl_m;
  d.throttle = opt_.takeoff_throttle;
  const bool wow = c_.wow != fdm::kNoProperty && model.property(c_.wow) > 0.5;
  const double eas = nav.equivalent_airspeed_m_s;
  const double agl = nav.altitude_msl_m - ground_m_;
  if (wow) status_.max_abs_cross_track_m = std::max(status_.max_abs_cross_track_m, std::abs(status_.cross_track_m));

  switch (status_.phase) {
    case LaunchPhase::GroundRoll: {
      if (engines_stopped) {
        fail(model, LaunchPhase::Aborted, "take-off aborted: engine stopped during the ground roll");
        d.stopped = true;
        return d;
      }
      set_brakes(model, 0.0);
      set_throttle(model, opt_.takeoff_throttle);
      model.set_property(c_.rudder, ground_steering(dt, model, nav));
      // Wings level on the ailerons, elevator neutral (the nose wheel stays down).
      const double ail = -c_.sign_ail * (1.5 * nav.phi_rad + 0.3 * nav.body_rates_rad_s.x());
      model.set_property(c_.aileron, std::clamp(ail, -1.0, 1.0));
      model.set_property(c_.elevator, 0.0);
      if (eas >= status_.rotation_speed_eas_m_s) {
        status_.phase = LaunchPhase::Rotation;
        rotation_t0_s_ = nav.time_s;
        rotation_theta0_ = nav.theta_rad;
        i_rotation_ = 0.0;
      }
      d.direct = true;
      return d;
    }
    case LaunchPhase::Rotation:
    case LaunchPhase::ClimbOut: {
      const double theta_rot =
          std::min(opt_.rotation_pitch_rad,
                   rotation_theta0_ + opt_.rotation_rate_rad_s * (nav.time_s - rotation_t0_s_));
      if (status_.phase == LaunchPhase::Rotation) {
        d.rudder_norm = ground_steering(dt, model, nav);
        d.elevator_norm = rotation_elevator(dt, nav, theta_rot);
        if (!wow) {
          status_.phase = LaunchPhase::ClimbOut;
          status_.liftoff_distance_m = status_.along_track_m;
          status_.liftoff_time_s = nav.time_s;
          status_.liftoff_speed_eas_m_s = eas;
          if (c_.steer != fdm::kNoProperty) model.set_property(c_.steer, 0.0);
        }
      } else if (nav.time_s - status_.liftoff_time_s > 3.0 && agl < 2.0 &&
                 eas < 0.9 * stall_eas_) {
        // Back on the ground and too slow to fly: the launch failed.
        char t[160];
        std::snprintf(t, sizeof t, "launch failed: back on the ground %.1f s after %s at %.1f m/s EAS "
                      "(stall %.1f m/s)", nav.time_s - status_.liftoff_time_s,
                      status_.method == LaunchMethod::Catapult ? "leaving the rail" : "lift-off",
                      eas, stall_eas_);
        fail(model, LaunchPhase::Failed, t);
        d.stopped = true;
        return d;
      } else if (wow && agl < 2.0 && nav.time_s - status_.liftoff_time_s > 1.0) {
        // Back on the wheels: roll on and steer until it flies.
        d.rudder_norm = ground_steering(dt, model, nav);
      }
      const bool hold = status_.phase == LaunchPhase::Rotation ||
                        (agl < kAttitudeHoldHeightM && eas < status_.climb_speed_eas_m_s && !climb_init_);
      d.hold_pitch = true;
      d.pitch_rad = theta_rot;
      if (dt > 0.0) vdot_f_ += ((eas - last_eas_) / dt - vdot_f_) * std::min(1.0, dt / 0.5);
      last_eas_ = eas;
      if (!hold) {
        // Climb: the pitch holds the climb speed (proportional, integral and acceleration terms;
        // faster than the climb speed: nose up), the throttle stays at the take-off setting.
        if (!climb_init_) {
          climb_init_ = true;
          theta_i_ = nav.theta_rad;
        }
        const double vc = status_.climb_speed_eas_m_s;
        const double err = (eas - vc) / vc;
        theta_i_ = std::clamp(theta_i_ + 0.15 * err * dt, 0.0, 25.0 * kDeg);
        d.pitch_rad = theta_i_ + 0.8 * err + 0.3 * vdot_f_ / kG;
      }
      if (status_.phase == LaunchPhase::ClimbOut && agl >= opt_.climb_altitude_agl_m - 3.0) {
        status_.phase = LaunchPhase::Complete;
        d.finished = true;
      }
      return d;
    }
    case LaunchPhase::Catapult: {
      // Along the rail: the rail's direction, elevated, into body axes.
      const double cp = std::cos(opt_.catapult_pitch_rad), sp = std::sin(opt_.catapult_pitch_rad);
      const Eigen::Vector3d rail_ned(cp * dir_.x(), cp * dir_.y(), -sp);
      const fdm::ModelState& s = model.state();
      const Eigen::Matrix3d R = s.q_ned_from_body.toRotationMatrix();
      if (c_.hold_down != fdm::kNoProperty) model.set_property(c_.hold_down, 0.0);  // released
      const double v_rail = nav.velocity_ned_m_s.head<2>().dot(dir_);
      const double left_m = std::max(0.5, opt_.catapult_stroke_m - status_.along_track_m);
      if (dt > 0.0 && status_.along_track_m > 0.05) {
        const double vc = opt_.catapult_speed_m_s;
        const double a_req = (vc * vc - v_rail * v_rail) / (2.0 * left_m);
        const double a_meas = (v_rail - rail_speed_last_) / dt;
        catapult_force_n_ = std::clamp(catapult_force_n_ + 0.5 * s.mass_kg * (a_req - a_meas), 0.0,
                                       3.0 * catapult_nominal_n_);
      }
      rail_speed_last_ = v_rail;
      model.set_applied_force_body_n(R.transpose() * rail_ned * catapult_force_n_);
      set_brakes(model, 0.0);
      set_throttle(model, opt_.takeoff_throttle);
      d.hold_pitch = true;
      d.pitch_rad = opt_.catapult_pitch_rad;
      if (status_.along_track_m >= opt_.catapult_stroke_m) {
        model.set_applied_force_body_n(Eigen::Vector3d::Zero());
        status_.liftoff_distance_m = status_.along_track_m;
        status_.liftoff_time_s = nav.time_s;
        status_.liftoff_speed_eas_m_s = eas;
        rotation_t0_s_ = nav.time_s;
        rotation_theta0_ = opt_.catapult_pitch_rad;
        if (eas < 1.05 * stall_eas_) {
          char t[160];
          std::snprintf(t, sizeof t, "catapult launch failed: %.1f m/s EAS at the rail's end, below "
                        "1.05 x the stall speed (%.1f m/s)", eas, 1.05 * stall_eas_);
          fail(model, LaunchPhase::Failed, t);
          d.stopped = true;
          return d;
        }
        status_.phase = LaunchPhase::ClimbOut;
      }
      return d;
    }
    default: break;
  }
  return d;
}

}  // namespace internal
}  // namespace avsim
