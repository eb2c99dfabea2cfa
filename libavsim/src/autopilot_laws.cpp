// The autopilot's control laws: from the modes' demands to surface and throttle commands
// (roll demand, speed envelope, altitude, total energy control, inner loops).
#include "vehicle_impl.hpp"

namespace avsim {

void Vehicle::Impl::autopilot_tick(double dt) {
  update_navigation();
  // Wind correction for ground-speed commands: TAS - GS, filtered over 5 s.
  wind_corr_m_s += (nav.true_airspeed_m_s - vel_ne.norm() - wind_corr_m_s) * std::min(1.0, dt / 5.0);
  ModeDemands d;
  if (!mode_demands(dt, d)) return;  // Manual, or the launch flies the controls itself

  LawState s;
  s.dt = dt;
  s.V = std::max(nav.true_airspeed_m_s, 5.0);
  s.Vg = std::max(vel_ne.norm(), 1.0);
  s.sphi = std::sin(nav.phi_rad);
  s.cphi = std::cos(nav.phi_rad);
  roll_demand_law(d, s);
  speed_envelope_law(d, s);
  altitude_law(d, s);
  energy_law(d, s);
  inner_loop_laws(d, s);
  apply_commands(d, s);
  report_laws(s);
}

void Vehicle::Impl::roll_demand_law(const ModeDemands& d, LawState& s) {
  const AutopilotGains& g = cfg.gains;
  const double V = s.V, Vg = s.Vg, dt = s.dt;
  const double psi_dot = (nav.body_rates_rad_s.y() * s.sphi + nav.body_rates_rad_s.z() * s.cphi) /
                         std::max(0.2, std::cos(nav.theta_rad));
  const double turn_rate_max = kG * std::tan(bank_limit) / V;
  double phi_dem = 0.0;
  double r_dem = 0.0;
  s.roll_rate_limit = cfg.envelope.max_roll_rate_rad_s;
  const LateralDemand& eff = d.lateral;
  switch (eff.kind) {
    case LateralDemand::Kind::Roll:
      phi_dem = eff.value;
      if (eff.roll_rate_limit > 0.0) s.roll_rate_limit = eff.roll_rate_limit;
      r_dem = kG * std::tan(phi_dem) / V;
      break;
    case LateralDemand::Kind::Heading: {
      r_dem = clampd(g.heading_gain_1_s * wrap_pi(eff.value - nav.psi_rad), -turn_rate_max,
                     turn_rate_max);
      phi_dem = std::atan(V * r_dem / kG);
      break;
    }
    case LateralDemand::Kind::Course: {
      const double chi = std::atan2(vel_ne.y(), vel_ne.x());
      const double rmax = kG * std::tan(bank_limit) / Vg;
      r_dem = clampd(g.heading_gain_1_s * wrap_pi(eff.value - chi), -rmax, rmax);
      phi_dem = std::atan(Vg * r_dem / kG);
      break;
    }
    case LateralDemand::Kind::TurnRate: {
      r_dem = clampd(eff.value, -turn_rate_max, turn_rate_max);
      i_turn = clampd(i_turn + 0.5 * (r_dem - psi_dot) * dt, -0.2, 0.2);
      phi_dem = std::atan(V * r_dem / kG) + i_turn;
      break;
    }
    case LateralDemand::Kind::Accel:
      phi_dem = std::atan(eff.value / kG);
      r_dem = eff.value / Vg;
      break;
  }
  if (eff.kind != LateralDemand::Kind::TurnRate) i_turn *= std::max(0.0, 1.0 - dt / 2.0);
  report_lateral(eff);
  if (d.landing) phi_dem += d.recovery.decrab_bank_rad;  // decrab: wing low into the wind
  status.bank_limited = std::abs(phi_dem) > bank_limit;
  phi_dem = clampd(phi_dem, -bank_limit, bank_limit);
  last_phi_dem = phi_dem;
  s.phi_dem = phi_dem;
  s.r_dem = r_dem;
}

void Vehicle::Impl::speed_envelope_law(const ModeDemands& d, LawState& s) {
  const EnvelopeLimits& l = cfg.envelope;
  const double tas_per_eas = nav.equivalent_airspeed_m_s > 1.0
                                 ? nav.true_airspeed_m_s / nav.equivalent_airspeed_m_s
                                 : 1.0;
  const double n_turn = 1.0 / std::max(0.1, std::cos(std::max(std::abs(s.phi_dem),
                                                              std::abs(nav.phi_rad))));
  s.v_min = l.stall_margin * stall_eas * std::sqrt(n_turn) * tas_per_eas;
  s.v_max = max_eas * tas_per_eas;
  const double v_dem_raw = d.landing    ? d.recovery.tas_m_s
                           : glide.active ? best_glide_eas * tas_per_eas
                                          : tas_from(spd.type, spd.value_m_s);
  s.v_dem = clampd(v_dem_raw, s.v_min, std::max(s.v_min, s.v_max));
  status.speed_limited = s.v_dem != v_dem_raw;
}

void Vehicle::Impl::altitude_law(const ModeDemands& d, LawState& s) {
  const AutopilotGains& g = cfg.gains;
  const EnvelopeLimits& l = cfg.envelope;
  const double dt = s.dt;
  const double off = reference_offset_m(alt.reference, alt.qnh_pa);
  const double h = nav.altitude_msl_m;
  const double hdot = -nav.velocity_ned_m_s.z();
  double hdot_dem = 0.0;
  double h_target = h;
  double h_final = h;
  switch (alt.type) {
    case AltitudeCommandType::None:
    case AltitudeCommandType::Altitude:
      h_target = h_final = alt.value_m - off;
      hdot_dem = g.altitude_gain_1_s * (h_target - h);
      break;
    case AltitudeCommandType::VerticalSpeed: {
      alt.moving_demand_m += alt.vertical_speed_m_s * dt;
      // Keep the moving demand within 20 m of the vehicle (no wind-up at a rate limit).
      const double href = h + off;
      alt.moving_demand_m = clampd(alt.moving_demand_m, href - 20.0, href + 20.0);
      h_target = alt.moving_demand_m - off;
      h_final = h_target;
      hdot_dem = alt.vertical_speed_m_s + g.altitude_gain_1_s * (h_target - h);
      break;
    }
    case AltitudeCommandType::RateLimitedAltitude: {
      const double rate = std::abs(alt.vertical_speed_m_s);
      const double gap = alt.value_m - alt.moving_demand_m;
      const double step = clampd(gap, -rate * dt, rate * dt);
      alt.moving_demand_m += step;
      const double ff = std::abs(gap) > rate * dt ? (gap > 0 ? rate : -rate) : 0.0;
      h_target = alt.moving_demand_m - off;
      h_final = alt.value_m - off;
      hdot_dem = ff + g.altitude_gain_1_s * (h_target - h);
      break;
    }
  }
  hdot_dem = clampd(hdot_dem, -l.max_sink_rate_m_s, climb_max);
  if (d.landing) {
    const internal::RecoveryDemand& rd = d.recovery;
    h_target = h_final = rd.altitude_target_msl_m;
    hdot_dem = clampd(rd.climb_rate_m_s, rd.free_sink ? -3.0 * l.max_sink_rate_m_s : -l.max_sink_rate_m_s,
                      climb_max);
  }
  if (glide.active) {
    // Engine out: the descent is what the glide gives; no altitude demand, no sink limit.
    hdot_dem = hdot;
    h_target = h_final = h;
  }
  s.hdot = hdot;
  s.hdot_dem = hdot_dem;
  s.h_target = h_target;
  s.h_final = h_final;
}

void Vehicle::Impl::energy_law(const ModeDemands& d, LawState& s) {
  const AutopilotGains& g = cfg.gains;
  const EnvelopeLimits& l = cfg.envelope;
  const double V = s.V, dt = s.dt, sphi = s.sphi, cphi = s.cphi;
  const double hdot = s.hdot, hdot_dem = s.hdot_dem, v_dem = s.v_dem;
  // Air velocity in body axes: R_ned_from_body^T (v - w), with R_ned_from_body = Rz(psi)
  // Ry(theta) Rx(phi) written out (cheaper than building the matrix).
  Eigen::Vector3d v_air_body;
  {
    const Eigen::Vector3d va = nav.velocity_ned_m_s - nav.wind_ned_m_s;
    const double spsi = std::sin(nav.psi_rad), cpsi = std::cos(nav.psi_rad);
    const double sth = std::sin(nav.theta_rad), cth = std::cos(nav.theta_rad);
    const double ax = cpsi * va.x() + spsi * va.y();
    const double ay = -spsi * va.x() + cpsi * va.y();
    const double bx = cth * ax - sth * va.z();
    const double bz = sth * ax + cth * va.z();
    v_air_body = Eigen::Vector3d(bx, cphi * ay + sphi * bz, -sphi * ay + cphi * bz);
  }
  const double vab = v_air_body.norm();
  const double f_along = vab > 1.0 ? nav.specific_force_body_m_s2.dot(v_air_body / vab) : 0.0;
  const double vdot = f_along - kG * hdot / V;
  const double vdot_dem = clampd(g.speed_gain_1_s * (v_dem - V), -1.5, 1.5);
  const double ste_dot_dem = hdot_dem + V * vdot_dem / kG;
  const double ste_dot = hdot + V * vdot / kG;
  s.ste_dot = ste_dot;
  status.underspeed = V < s.v_min * 0.97 || V > s.v_max * 1.03;
  // Speed weight in the balance: 2 = pitch flies speed only (underspeed, engine-out glide).
  const double ws = (status.underspeed || glide.active || d.launching) ? 2.0 : 1.0;
  const double seb_dot_dem = (2.0 - ws) * hdot_dem - ws * V * vdot_dem / kG;
  const double seb_dot = (2.0 - ws) * hdot - ws * V * vdot / kG;

  // Throttle: the total energy rate.
  const double thr_gain = g.throttle_energy_gain_s_m;
  const double ste_err = ste_dot_dem - ste_dot;
  double thr = 0.0;
  if (glide.active) {
    // Engine out: no throttle when stopped; what is left of the engine when derated.
    thr = glide.derated ? throttle_limit : 0.0;
    i_thr = 0.0;
  } else if (d.landing && d.recovery.throttle_norm >= 0.0) {
    thr = std::min(d.recovery.throttle_norm, throttle_limit);  // flare, rollout: the landing's setting
  } else {
    thr = trim_thr + thr_gain * (ste_dot_dem + 0.5 * ste_err) + i_thr;
    if (!((thr >= throttle_limit && ste_err > 0) || (thr <= 0.0 && ste_err < 0))) {
      i_thr = clampd(i_thr + g.throttle_integral_gain_1_m * ste_err * dt, -1.0, 1.0);
    }
    thr = clampd(trim_thr + thr_gain * (ste_dot_dem + 0.5 * ste_err) + i_thr, 0.0, throttle_limit);
  }
  if (d.launching && !glide.active) {
    // Take-off throttle all through the climb-out; the integrator follows it so that the energy
    // control takes over without a jump.
    thr = std::min(d.launch.throttle, throttle_limit);
    i_thr = clampd(thr - trim_thr - thr_gain * (ste_dot_dem + 0.5 * ste_err), -1.0, 1.0);
  }
  s.thr = thr;
  detect_derate(s, thr);  // may begin or end the glide: the pitch below follows at once

  // Pitch: the energy balance.
  const double seb_err = seb_dot_dem - seb_dot;
  const double theta_ff = trim_theta + (glide.active ? glide.pitch_ff_rad : 0.0);
  double theta_dem = theta_ff + i_seb + (seb_dot_dem + g.pitch_energy_gain * seb_err) / V;
  const bool theta_sat_hi = theta_dem >= l.max_pitch_rad && seb_err > 0;
  const bool theta_sat_lo = theta_dem <= l.min_pitch_rad && seb_err < 0;
  if (!theta_sat_hi && !theta_sat_lo) {
    i_seb = clampd(i_seb + g.pitch_energy_integral_1_s * seb_err / V * dt, -0.35, 0.35);
  }
  theta_dem = theta_ff + i_seb + (seb_dot_dem + g.pitch_energy_gain * seb_err) / V;
  if (d.launching && d.launch.hold_pitch) {
    // Rotation, attitude hold, climb at the climb speed: the energy integrator follows so that
    // the energy control takes over without a jump.
    i_seb = clampd(d.launch.pitch_rad - theta_ff - (seb_dot_dem + g.pitch_energy_gain * seb_err) / V,
                   -0.35, 0.35);
    theta_dem = d.launch.pitch_rad;
  }
  status.pitch_limited = theta_dem > l.max_pitch_rad || theta_dem < l.min_pitch_rad;
  if (d.landing && std::isfinite(d.recovery.pitch_rad)) theta_dem = d.recovery.pitch_rad;  // the flare's pitch
  s.theta_dem = clampd(theta_dem, l.min_pitch_rad, l.max_pitch_rad);
}

void Vehicle::Impl::inner_loop_laws(const ModeDemands& d, LawState& s) {
  const AutopilotGains& g = cfg.gains;
  const EnvelopeLimits& l = cfg.envelope;
  const double V = s.V, dt = s.dt, sphi = s.sphi, cphi = s.cphi;
  const double qbar = std::max(nav.dynamic_pressure_pa, 1.0);
  const double sched = clampd(g.gain_reference_qbar_pa / qbar, 0.25, 4.0);
  const double p = nav.body_rates_rad_s.x(), q = nav.body_rates_rad_s.y(),
               r = nav.body_rates_rad_s.z();
  // Roll.
  const double phi_err = s.phi_dem - nav.phi_rad;
  const double p_dem = clampd(g.roll_angle_gain_1_s * phi_err, -s.roll_rate_limit, s.roll_rate_limit);
  // Conditional integration: only near the demand, so a large roll-in does not wind up and
  // overshoot the bank limit.
  if (std::abs(phi_err) < 5.0 * fdm::units::kDegToRad) i_roll += phi_err * dt;
  i_roll = clampd(i_roll, -0.3 / std::max(1e-6, g.roll_integral_gain),
                  0.3 / std::max(1e-6, g.roll_integral_gain));
  s.ail = clampd(
      trim_ail + sign_ail * sched * (g.roll_rate_gain_s * (p_dem - p) + g.roll_integral_gain * i_roll),
      -1.0, 1.0);
  // Pitch, with the pitch rate a coordinated turn needs.
  const double theta_err = s.theta_dem - nav.theta_rad;
  const double q_turn = kG / V * std::tan(nav.phi_rad) * sphi;
  double q_dem = g.pitch_angle_gain_1_s * theta_err / std::max(0.5, cphi) + q_turn;
  // Load factor: n ~ cos(phi) + V q / g in the pitch plane.
  const double q_max = kG * (l.max_load_factor - cphi) / V;
  const double q_min = -kG * cphi / V;
  q_dem = clampd(q_dem, q_min, q_max);
  if (std::abs(theta_err) < 5.0 * fdm::units::kDegToRad) i_pitch += theta_err * dt;
  i_pitch = clampd(i_pitch, -0.5 / std::max(1e-6, g.pitch_integral_gain),
                   0.5 / std::max(1e-6, g.pitch_integral_gain));
  s.elev = clampd(
      trim_elev - sign_elev * sched * (g.pitch_rate_gain_s * (q_dem - q) + g.pitch_integral_gain * i_pitch),
      -1.0, 1.0);
  // Yaw: damp the yaw rate towards the coordinated value and null the sideslip.
  // (Decrab, recovery.cpp: the heading error replaces the sideslip, no turn rate is coordinated.)
  const bool decrab = d.landing && std::isfinite(d.recovery.decrab_yaw_error_rad);
  const double r_coord = decrab ? 0.0 : kG / V * sphi * std::cos(nav.theta_rad);
  s.rud = clampd(trim_rud + sign_rud * sched * (g.yaw_rate_gain_s * (r - r_coord) -
                                                g.sideslip_gain * (decrab ? d.recovery.decrab_yaw_error_rad
                                                                          : nav.beta_rad)),
                 -1.0, 1.0);
  s.sched = sched;
  s.q_err = q_dem - q;
}

void Vehicle::Impl::apply_commands(const ModeDemands& d, LawState& s) {
  if (d.landing) {
    // On the wheels: nose down, rudder and nose wheel steer onto the centreline, brakes.
    const internal::RecoveryDemand& rd = d.recovery;
    if (rd.ground) {
      s.elev = clampd(trim_elev + sign_elev * rd.elevator_down_norm, -1.0, 1.0);
      s.rud = clampd(trim_rud - sign_rud * rd.yaw_right_norm, -1.0, 1.0);
      if (p_steer != fdm::kNoProperty) model.set_property(p_steer, rd.yaw_right_norm);
    }
    for (auto b : p_brake) {
      if (b != fdm::kNoProperty) model.set_property(b, rd.ground ? rd.brake_norm : 0.0);
    }
    if (p_flap != fdm::kNoProperty) model.set_property(p_flap, rd.flap_norm);
    if (rd.stop_engines && !engines_shut_down) {
      engines_shut_down = true;
      try {
        model.set_engine_running(-1, false);
      } catch (const std::exception&) {
      }
    }
  }
  if (d.launching) apply_launch_surfaces(d.launch, s.elev, s.rud, s.sched, s.q_err);
  model.set_property(p_ail, s.ail);
  model.set_property(p_elev, s.elev);
  model.set_property(p_rud, s.rud);
  for (auto pt : p_thr) model.set_property(pt, s.thr);
  if (cfg.set_mixture_rich && !engines_shut_down) {
    for (auto m : p_mix) model.set_property(m, 1.0);
  }
}

void Vehicle::Impl::report_laws(const LawState& s) {
  status.altitude_target_msl_m = s.h_target;
  status.altitude_final_msl_m = s.h_final;
  status.climb_rate_demand_m_s = s.hdot_dem;
  status.airspeed_target_tas_m_s = s.v_dem;
  status.altitude_command_type = glide.active ? AltitudeCommandType::None : alt.type;
  status.roll_demand_rad = s.phi_dem;
  status.pitch_demand_rad = s.theta_dem;
  status.turn_rate_demand_rad_s = s.r_dem;
  status.elevator_cmd_norm = s.elev;
  status.aileron_cmd_norm = s.ail;
  status.rudder_cmd_norm = s.rud;
  status.throttle_cmd_norm = s.thr;
  status.min_speed_tas_m_s = s.v_min;
  status.max_speed_tas_m_s = s.v_max;
  status.engine_out = glide.active;
  status.engine_out_derated = glide.active && glide.derated;
  status.glide_speed_eas_m_s = glide.active ? best_glide_eas : 0.0;
  status.throttle_limit_norm = throttle_limit;
}

}  // namespace avsim
