// Landing guidance: approach, glide path, flare, rollout and go-around (avsim/recovery.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "avsim/vehicle_config.hpp"
#include "recovery_law.hpp"

namespace avsim {

using internal::clampd;
using internal::kG;
using internal::Vec2;
using internal::wrap_pi;

const char* to_string(RecoveryPhase p) {
  switch (p) {
    case RecoveryPhase::None: return "None";
    case RecoveryPhase::Positioning: return "Positioning";
    case RecoveryPhase::Intercept: return "Intercept";
    case RecoveryPhase::Final: return "Final";
    case RecoveryPhase::Flare: return "Flare";
    case RecoveryPhase::Rollout: return "Rollout";
    case RecoveryPhase::Stopped: return "Stopped";
    case RecoveryPhase::GoAround: return "GoAround";
  }
  return "?";
}

const char* to_string(GoAroundReason r) {
  switch (r) {
    case GoAroundReason::None: return "None";
    case GoAroundReason::WaveOff: return "WaveOff";
    case GoAroundReason::Speed: return "Speed";
    case GoAroundReason::Path: return "Path";
    case GoAroundReason::Lateral: return "Lateral";
    case GoAroundReason::LongLanding: return "LongLanding";
  }
  return "?";
}

std::string RecoveryOptions::validate() const {
  std::ostringstream e;
  auto check = [&](const char* slot, double v, bool ok, const char* range) {
    if (!ok && e.tellp() == 0) e << "recovery." << slot << " = " << v << " is not " << range;
  };
  constexpr double deg = fdm::units::kDegToRad;
  check("glide_path_rad", glide_path_rad, glide_path_rad > 1.0 * deg && glide_path_rad <= 8.0 * deg,
        "in (1, 8] deg");
  check("approach_height_m", approach_height_m, approach_height_m >= 20.0 && approach_height_m <= 1000.0,
        "in [20, 1000] m");
  check("aim_point_m", aim_point_m, aim_point_m >= 0.0 && aim_point_m <= 2000.0, "in [0, 2000] m");
  check("approach_speed_eas_m_s", approach_speed_eas_m_s,
        std::isnan(approach_speed_eas_m_s) ||
            (approach_speed_eas_m_s >= 1.0 && approach_speed_eas_m_s <= 300.0),
        "NaN (derive) or in [1, 300] m/s");
  check("flare_time_s", flare_time_s, flare_time_s >= 0.3 && flare_time_s <= 10.0, "in [0.3, 10] s");
  check("touchdown_sink_m_s", touchdown_sink_m_s, touchdown_sink_m_s > 0.0 && touchdown_sink_m_s <= 2.0,
        "in (0, 2] m/s");
  check("gate_height_m", gate_height_m, gate_height_m >= 5.0 && gate_height_m <= 500.0, "in [5, 500] m");
  check("speed_tolerance_m_s", speed_tolerance_m_s, speed_tolerance_m_s > 0.0 && speed_tolerance_m_s < 100.0,
        "in (0, 100) m/s");
  check("path_tolerance_m", path_tolerance_m, path_tolerance_m > 0.0 && path_tolerance_m < 1000.0,
        "in (0, 1000) m");
  check("lateral_tolerance_m", lateral_tolerance_m,
        lateral_tolerance_m > 0.0 && lateral_tolerance_m < 1000.0, "in (0, 1000) m");
  check("long_landing_m", long_landing_m, long_landing_m > 0.0 && long_landing_m <= 10000.0,
        "in (0, 10000] m");
  check("go_around_height_m", go_around_height_m,
        std::isnan(go_around_height_m) || (go_around_height_m >= 20.0 && go_around_height_m <= 3000.0),
        "NaN (approach_height_m) or in [20, 3000] m");
  check("max_go_arounds", max_go_arounds, max_go_arounds >= 0 && max_go_arounds <= 100, "in [0, 100]");
  check("approach_flap_norm", approach_flap_norm, approach_flap_norm >= 0.0 && approach_flap_norm <= 1.0,
        "in [0, 1]");
  check("landing_flap_norm", landing_flap_norm, landing_flap_norm >= 0.0 && landing_flap_norm <= 1.0,
        "in [0, 1]");
  check("idle_throttle_norm", idle_throttle_norm, idle_throttle_norm >= 0.0 && idle_throttle_norm <= 1.0,
        "in [0, 1]");
  check("max_brake_norm", max_brake_norm, max_brake_norm >= 0.0 && max_brake_norm <= 1.0, "in [0, 1]");
  check("nose_down_s", nose_down_s, nose_down_s >= 0.0 && nose_down_s <= 30.0, "in [0, 30] s");
  check("rollout_elevator_norm", rollout_elevator_norm,
        rollout_elevator_norm >= 0.0 && rollout_elevator_norm <= 1.0, "in [0, 1]");
  check("steer_gain_1_m", steer_gain_1_m, steer_gain_1_m >= 0.0 && steer_gain_1_m <= 10.0, "in [0, 10] 1/m");
  check("steer_heading_gain_1_rad", steer_heading_gain_1_rad,
        steer_heading_gain_1_rad >= 0.0 && steer_heading_gain_1_rad <= 50.0, "in [0, 50] 1/rad");
  check("decrab_height_m", decrab_height_m, decrab_height_m >= 0.0 && decrab_height_m <= 100.0,
        "in [0, 100] m");
  check("decrab_max_bank_rad", decrab_max_bank_rad,
        decrab_max_bank_rad >= 0.0 && decrab_max_bank_rad <= 30.0 * deg, "in [0, 30] deg");
  if (e.tellp() == 0 && flap_property.empty()) e << "recovery.flap_property is empty";
  return e.str();
}

namespace internal {

namespace {
constexpr double kStopSpeed_m_s = 0.3;
constexpr double kGlidePathGain_1_s = 0.3;
constexpr double kFloatFraction = 0.35;
constexpr double kFlarePitchGain = 5.0;  // flight-path error -> pitch in the flare
// Decrab: heading loop (with the vehicle's derived yaw gains and the added rate term the yaw closes as s^2 + 4 s + 10,
// about 0.6 damping), the integral holds the rudder a steady sideslip needs; the heading
// reference turns from the crab to the runway over kDecrabRamp_s; the wing-low bank follows the
// side force with a time constant of kDecrabBankTau_s.
constexpr double kDecrabHeadingGain = 10.0;
constexpr double kDecrabRateGain_s = 2.0;  // doubles the vehicle's yaw damping
constexpr double kDecrabIntegralGain_1_s = 6.0;
constexpr double kDecrabIntegralLimit_rad = 1.0;
constexpr double kDecrabRamp_s = 0.5;
constexpr double kDecrabBankTau_s = 0.5;
constexpr double kDecrabRollIntegralGain_1_s = 2.0;
}  // namespace

// Wing-low decrab: yaw onto the runway heading, bank into the wind against the side force.
void RecoveryLaw::decrab(const RecoveryInputs& in, RecoveryDemand& out) {
  const NavigationSolution& nav = *in.nav;
  if (!decrab_on_) {
    decrab_on_ = true;
    decrab_i_ = 0.0;
    decrab_bank_ = 0.0;
    decrab_roll_i_ = 0.0;
    decrab_t_s_ = 0.0;
    decrab_psi0_ = nav.psi_rad;
  }
  decrab_t_s_ += in.dt_s;
  const double ramp = clampd(decrab_t_s_ / kDecrabRamp_s, 0.0, 1.0);
  const double psi_ref = decrab_psi0_ + ramp * wrap_pi(runway_.heading_rad - decrab_psi0_);
  const double e = wrap_pi(psi_ref - nav.psi_rad);
  decrab_i_ = clampd(decrab_i_ + kDecrabIntegralGain_1_s * e * in.dt_s, -kDecrabIntegralLimit_rad,
                     kDecrabIntegralLimit_rad);
  out.decrab_yaw_error_rad = kDecrabHeadingGain * e + decrab_i_ - kDecrabRateGain_s * nav.body_rates_rad_s.z();
  // Straight flight in a sideslip: the side force (specific force fy) is balanced by the weight's
  // component along the wing, g sin(phi) cos(theta).
  const double smax = std::sin(opt_.decrab_max_bank_rad);
  const double s = clampd(-nav.specific_force_body_m_s2.y() / (kG * std::max(0.5, std::cos(nav.theta_rad))),
                          -smax, smax);
  decrab_bank_ += (std::asin(s) - decrab_bank_) * std::min(1.0, in.dt_s / kDecrabBankTau_s);
  // The sideslip also rolls the vehicle away from the wind (dihedral effect), which the roll loop
  // alone leaves as a steady bank error: an integral of the bank error (against the bank the
  // centreline tracking and the side force ask for) makes it up.
  const double phi_target = std::atan(out.lateral_accel_m_s2 / kG) + decrab_bank_;
  const double imax = 0.5 * opt_.decrab_max_bank_rad;
  decrab_roll_i_ = clampd(decrab_roll_i_ + kDecrabRollIntegralGain_1_s * (phi_target - nav.phi_rad) * in.dt_s,
                          -imax, imax);
  out.decrab_bank_rad = clampd(decrab_bank_ + decrab_roll_i_, -opt_.decrab_max_bank_rad, opt_.decrab_max_bank_rad);
}

void RecoveryLaw::configure(const RecoveryOptions& options, double approach_eas_m_s,
                            double gear_height_m) {
  opt_ = options;
  v_app_eas_ = approach_eas_m_s;
  gear_h_m_ = gear_height_m;
  tan_gp_ = std::tan(opt_.glide_path_rad);
}

double RecoveryLaw::go_around_altitude_msl_m() const {
  const double h = std::isnan(opt_.go_around_height_m) ? opt_.approach_height_m : opt_.go_around_height_m;
  return runway_.elevation_m + gear_h_m_ + h;
}

double RecoveryLaw::wheel_height_m(const RecoveryInputs& in) const {
  return in.nav->altitude_msl_m - runway_.elevation_m - gear_h_m_;
}

void RecoveryLaw::begin(const Runway& runway, const Vec2& threshold_ne, const RecoveryInputs& in) {
  runway_ = runway;
  thr_ = threshold_ne;
  t_ = unit_from_bearing(runway.heading_rad);
  r_ = right_of(t_);
  status_ = RecoveryStatus{};
  status_.runway = runway.name;
  status_.aim_point_m = opt_.aim_point_m;
  status_.approach_speed_eas_m_s = v_app_eas_;
  plan_entry(in);
}

void RecoveryLaw::cancel() { status_.phase = RecoveryPhase::None; }

bool RecoveryLaw::wave_off() {
  switch (status_.phase) {
    case RecoveryPhase::Rollout:
    case RecoveryPhase::Stopped:
    case RecoveryPhase::None: return false;
    default: break;
  }
  status_.phase = RecoveryPhase::GoAround;
  status_.last_go_around = GoAroundReason::WaveOff;
  ++status_.go_arounds;
  return true;
}

void RecoveryLaw::go_around(GoAroundReason why, const RecoveryInputs&) {
  status_.phase = RecoveryPhase::GoAround;
  status_.last_go_around = why;
  ++status_.go_arounds;
}

// Chooses how to reach the final from where the vehicle is.
void RecoveryLaw::plan_entry(const RecoveryInputs& in) {
  const Vec2 d = in.ne - thr_;
  const double along = d.dot(t_);
  const double cross = d.dot(r_);
  const double R = in.turn_radius_m;
  const double faf = gp_ground_along_m_ - opt_.approach_height_m / tan_gp_;
  const double entry = faf - 3.0 * R;
  const double track = bearing_of(in.vel_ne);
  const double track_err = std::abs(wrap_pi(track - runway_.heading_rad));
  captured_ = false;
  // Already on a long final, heading along the runway: join the centreline.
  if (along < faf - R && std::abs(cross) < 3.0 * R && track_err < 60.0 * fdm::units::kDegToRad) {
    status_.phase = RecoveryPhase::Intercept;
    return;
  }
  status_.phase = RecoveryPhase::Positioning;
  leg_from_ = in.ne;
  const Vec2 entry_ne = thr_ + t_ * entry;
  if (along > entry + R) {
    // Beside or past the threshold: a downwind leg abeam the entry point first, on the side the
    // vehicle is on (left when over the centreline).
    const double side = cross > R ? 1.0 : -1.0;
    target_ = thr_ + t_ * (entry + R) + r_ * (side * 4.0 * R);
    via_downwind_ = true;
  } else {
    target_ = entry_ne;
    via_downwind_ = false;
  }
}

RecoveryDemand RecoveryLaw::tick(const RecoveryInputs& in) {
  RecoveryDemand out;
  const NavigationSolution& nav = *in.nav;
  const Vec2 d = in.ne - thr_;
  const double along = d.dot(t_);
  const double cross = d.dot(r_);
  const double h = wheel_height_m(in);
  const double vg_along = std::max(1.0, in.vel_ne.dot(t_));
  const double hdot = -nav.velocity_ned_m_s.z();
  const double R = in.turn_radius_m;
  status_.along_m = along;
  status_.cross_m = cross;
  status_.height_m = h;
  status_.glide_path_error_m = 0.0;
  out.tas_m_s = v_app_eas_ * in.tas_per_eas;
  const double base_msl = runway_.elevation_m + gear_h_m_;
  out.altitude_target_msl_m = base_msl + opt_.approach_height_m;
  out.flap_norm = opt_.approach_flap_norm;

  // Where the glide path meets the runway: before the aim point by the float of the flare,
  // predicted from the present ground speed (the flare's sink falls from s0 to s_td with time
  // constant tau: it lands tau ln(s0/s_td) after it begins, from tau (s0 - s_td) high).
  if (!captured_) {
    const double s0 = std::max(vg_along * tan_gp_, opt_.touchdown_sink_m_s * 1.5);
    const double tau = opt_.flare_time_s;
    const double st = opt_.touchdown_sink_m_s;
    // The pitch response lags the demand, so the sink falls later than the ideal exponential
    // and the vehicle floats about a third of its distance (measured with the default UAV).
    const double flt = kFloatFraction * vg_along * tau * (std::log(s0 / st) - (1.0 - st / s0));
    gp_ground_along_m_ = std::max(0.0, opt_.aim_point_m - std::max(0.0, flt));
  }
  const double faf = gp_ground_along_m_ - opt_.approach_height_m / tan_gp_;
  const Vec2 on_line_from = thr_ + t_ * (faf - 10.0 * R);
  const Vec2 on_line_to = thr_ + t_ * 1.0e4;

  auto fly_centreline = [&]() {
    double e = 0.0;
    out.lateral_accel_m_s2 = line_accel(on_line_from, on_line_to, in.ne, in.vel_ne, in.l1_m, &e,
                                        &out.course_rad);
  };
  auto hold_height = [&](double target_msl) {
    out.altitude_target_msl_m = target_msl;
    out.climb_rate_m_s = 0.12 * (target_msl - nav.altitude_msl_m);
  };

  switch (status_.phase) {
    case RecoveryPhase::None: break;
    case RecoveryPhase::Positioning: {
      double e = 0.0;
      out.lateral_accel_m_s2 = line_accel(leg_from_, target_, in.ne, in.vel_ne, in.l1_m, &e,
                                          &out.course_rad);
      hold_height(base_msl + opt_.approach_height_m);
      const Vec2 leg = target_ - leg_from_;
      const bool passed = leg.norm() > 1.0 && (in.ne - target_).dot(leg) > 0.0;
      if ((in.ne - target_).norm() < std::max(R, 100.0) || passed) {
        if (via_downwind_) {
          leg_from_ = in.ne;
          target_ = thr_ + t_ * (faf - 3.0 * R);
          via_downwind_ = false;
        } else {
          status_.phase = RecoveryPhase::Intercept;
        }
      }
      break;
    }
    case RecoveryPhase::Intercept: {
      fly_centreline();
      hold_height(base_msl + opt_.approach_height_m);
      const double track_err = std::abs(wrap_pi(bearing_of(in.vel_ne) - runway_.heading_rad));
      if (std::abs(cross) < opt_.lateral_tolerance_m && track_err < 20.0 * fdm::units::kDegToRad) {
        status_.phase = RecoveryPhase::Final;
      }
      break;
    }
    case RecoveryPhase::Final: {
      fly_centreline();
      const double h_gp = (gp_ground_along_m_ - along) * tan_gp_;
      const double h_dem = std::min(opt_.approach_height_m, h_gp);
      const bool on_path = h_gp < opt_.approach_height_m;
      if (on_path) captured_ = true;
      out.flap_norm = on_path ? opt_.landing_flap_norm : opt_.approach_flap_norm;
      out.altitude_target_msl_m = base_msl + h_dem;
      out.climb_rate_m_s = (on_path ? -vg_along * tan_gp_ : 0.0) + kGlidePathGain_1_s * (h_dem - h);
      if (on_path) status_.glide_path_error_m = h - h_gp;
      // Stability gate.
      if (h < opt_.gate_height_m) {
        if (std::abs(nav.equivalent_airspeed_m_s - v_app_eas_) > opt_.speed_tolerance_m_s) {
          go_around(GoAroundReason::Speed, in);
        } else if (std::abs(h - h_gp) > opt_.path_tolerance_m) {
          go_around(GoAroundReason::Path, in);
        } else if (std::abs(cross) > opt_.lateral_tolerance_m) {
          go_around(GoAroundReason::Lateral, in);
        }
      }
      // The flare begins where its sink demand meets the sink rate flown (the glide path's, or
      // more when a gust pushes the vehicle down: then it begins higher).
      const double s0 = std::max(vg_along * tan_gp_, -hdot);
      const double flare_h = opt_.flare_time_s * std::max(0.0, s0 - opt_.touchdown_sink_m_s);
      if (status_.phase == RecoveryPhase::Final && on_path && h <= flare_h) {
        status_.phase = RecoveryPhase::Flare;
        flare_theta0_ = nav.theta_rad;
        flare_hdot0_ = hdot;
        flare_i_ = 0.0;
        flare_t_s_ = 0.0;
        flare_thr0_ = in.throttle_norm;
      }
      out.free_sink = true;
      if (on_path && opt_.decrab_height_m > 0.0 && h < opt_.decrab_height_m) decrab(in, out);
      break;
    }
    case RecoveryPhase::Flare: {
      fly_centreline();
      if (opt_.decrab_height_m > 0.0) decrab(in, out);
      out.flap_norm = opt_.landing_flap_norm;
      flare_t_s_ += in.dt_s;
      const double hdot_dem = -(std::max(0.0, h) / opt_.flare_time_s + opt_.touchdown_sink_m_s);
      out.climb_rate_m_s = hdot_dem;
      out.altitude_target_msl_m = base_msl;
      out.free_sink = true;
      // Pitch flies the sink rate: flight-path error (rad) through a PI law from the pitch at
      // the flare's start.
      // the flare's start, with the change of flight-path angle demanded as feed-forward.
      const double v = std::max(10.0, nav.true_airspeed_m_s);
      const double e = (hdot_dem - hdot) / v;
      flare_i_ = clampd(flare_i_ + 1.5 * e * in.dt_s, -0.2, 0.2);
      out.pitch_rad = flare_theta0_ + (hdot_dem - flare_hdot0_) / v + kFlarePitchGain * e + flare_i_;
      const double ramp = clampd(flare_t_s_ / 1.0, 0.0, 1.0);
      out.throttle_norm = flare_thr0_ + (opt_.idle_throttle_norm - flare_thr0_) * ramp;
      if (along > opt_.aim_point_m + opt_.long_landing_m) go_around(GoAroundReason::LongLanding, in);
      break;
    }
    case RecoveryPhase::Rollout:
    case RecoveryPhase::Stopped: break;  // below
    case RecoveryPhase::GoAround: {
      fly_centreline();
      out.flap_norm = opt_.approach_flap_norm;
      const double target = go_around_altitude_msl_m();
      out.altitude_target_msl_m = target;
      out.climb_rate_m_s = 100.0;  // as fast as the vehicle climbs (its climb limit applies)
      if (nav.altitude_msl_m >= target - 5.0) {
        if (opt_.reenter_after_go_around && status_.go_arounds <= opt_.max_go_arounds) {
          plan_entry(in);
        } else {
          status_.phase = RecoveryPhase::None;
          out.end_in_loiter = true;
        }
      }
      break;
    }
  }

  if (!std::isfinite(out.decrab_yaw_error_rad)) decrab_on_ = false;
  // Touchdown: weight on the wheels in the flare, the final or a go-around's first seconds.
  const bool airborne_phase = status_.phase == RecoveryPhase::Final ||
                              status_.phase == RecoveryPhase::Flare ||
                              status_.phase == RecoveryPhase::GoAround;
  if (in.weight_on_wheels && airborne_phase && h < 1.0) {
    status_.phase = RecoveryPhase::Rollout;
    status_.touched_down = true;
    status_.touchdown_time_s = in.time_s;
    status_.touchdown_along_m = along;
    status_.touchdown_cross_m = cross;
    status_.touchdown_sink_m_s = nav.velocity_ned_m_s.z();
    status_.touchdown_speed_eas_m_s = nav.equivalent_airspeed_m_s;
    status_.touchdown_heading_error_rad = wrap_pi(nav.psi_rad - runway_.heading_rad);
    status_.max_rollout_cross_m = std::abs(cross);
    ground_t_s_ = 0.0;
  }
  if (status_.phase == RecoveryPhase::Rollout || status_.phase == RecoveryPhase::Stopped) {
    out.ground = true;
    out.decrab_yaw_error_rad = std::numeric_limits<double>::quiet_NaN();
    out.decrab_bank_rad = 0.0;
    decrab_on_ = false;
    out.flap_norm = opt_.landing_flap_norm;
    ground_t_s_ += in.dt_s;
    status_.max_rollout_cross_m = std::max(status_.max_rollout_cross_m, std::abs(cross));
    // Steer to a heading that brings the vehicle back onto the centreline.
    const double psi_dem =
        runway_.heading_rad - std::atan(clampd(opt_.steer_gain_1_m * cross, -0.3, 0.3));
    const double r = nav.body_rates_rad_s.z();
    out.yaw_right_norm =
        clampd(opt_.steer_heading_gain_1_rad * wrap_pi(psi_dem - nav.psi_rad) - 0.5 * r, -1.0, 1.0);
    out.throttle_norm = opt_.idle_throttle_norm;
    out.elevator_down_norm = opt_.rollout_elevator_norm;
    out.tas_m_s = nav.true_airspeed_m_s;
    out.altitude_target_msl_m = base_msl;
    out.climb_rate_m_s = 0.0;
    out.course_rad = runway_.heading_rad;
    const double ramp = clampd((ground_t_s_ - opt_.nose_down_s) / 1.0, 0.0, 1.0);
    out.brake_norm = opt_.max_brake_norm * ramp;
    const double gs = in.vel_ne.norm();
    if (status_.phase == RecoveryPhase::Rollout && gs < kStopSpeed_m_s && ground_t_s_ > 1.0) {
      status_.phase = RecoveryPhase::Stopped;
      status_.stopped = true;
      status_.stop_along_m = along;
      status_.stop_cross_m = cross;
    }
    if (status_.phase == RecoveryPhase::Stopped) {
      out.brake_norm = opt_.max_brake_norm;
      out.stop_engines = opt_.stop_engine_on_stop;
      if (out.stop_engines) out.throttle_norm = 0.0;
    }
  }
  return out;
}

}  // namespace internal
}  // namespace avsim
