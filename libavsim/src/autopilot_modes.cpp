// The autopilot's mode logic: what the present mode (launch, landing, engine-out glide, Flight
// Director) asks the control laws to fly, and what the autopilot reports it holds.
#include "vehicle_impl.hpp"

namespace avsim {

internal::RecoveryInputs Vehicle::Impl::recovery_inputs(double dt) const {
  internal::RecoveryInputs in;
  in.dt_s = dt;
  in.time_s = nav.time_s;
  in.nav = &nav;
  in.ne = ne;
  in.vel_ne = vel_ne;
  in.weight_on_wheels = model.property(fdm::CoreProperty::GearWowAny) != 0.0;
  const double tas_per_eas = nav.equivalent_airspeed_m_s > 1.0
                                 ? nav.true_airspeed_m_s / nav.equivalent_airspeed_m_s
                                 : 1.0;
  in.tas_per_eas = tas_per_eas;
  in.turn_radius_m = min_radius(cfg.recovery.approach_speed_eas_m_s * tas_per_eas);
  in.l1_m = guidance_l1_m();
  in.throttle_norm = model.property(p_thr[0]);
  return in;
}

void Vehicle::Impl::end_landing_in_loiter() {
  LoiterPattern p;
  const Vec2 c = recovery.aim_point_ne();
  frame.to_geodetic(c, p.latitude_rad, p.longitude_rad);
  p.altitude_m = recovery.go_around_altitude_msl_m();
  p.altitude_reference = AltitudeReference::Wgs84;
  recovery.cancel();
  if (start_loiter(p, false) == CommandResult::Accepted) mode = FlightMode::Loiter;
  else { hold_present(); mode = FlightMode::FlightDirector; }
}

bool Vehicle::Impl::mode_demands(double dt, ModeDemands& d) {
  // Mode logic sets lat / alt / spd.
  // (Not while the engine-out glide steers to its target: the route or pattern is not being
  // flown, so its progress is left as it was when the glide began.)
  const bool glide_steers = glide.active && glide.steer;
  if (mode == FlightMode::Waypoint && !glide_steers) waypoint_tick(dt);
  if (mode == FlightMode::Loiter && !glide_steers) loiter_tick(dt);
  if (mode == FlightMode::Manual) return false;
  d.launching = mode == FlightMode::Launch;
  if (d.launching && !launch_step(dt, d.launch)) return false;  // on the ground roll: the launch flies
  // Landing (recovery.cpp): its demands replace the mode's below.
  d.landing = mode == FlightMode::Landing && recovery.active();
  if (d.landing) {
    d.recovery = recovery.tick(recovery_inputs(dt));
    if (d.recovery.end_in_loiter) {
      end_landing_in_loiter();
      d.landing = false;
    }
  }
  // Engine-out: every engine stopped starts the glide; an engine running again ends it. (Not
  // while landing: the landing goes on without the engine.)
  if (cfg.engine_out.enabled && !d.landing) {
    const bool stopped = engines_stopped();
    if (stopped && !glide.active) {
      begin_glide(false);
    } else if (stopped && glide.derated) {
      glide.derated = false;  // derated, then stopped: no throttle any more
    } else if (!stopped && glide.active && !glide.derated) {
      end_glide();
    }
  } else if (glide.active) {
    end_glide();
  }
  if (mode == FlightMode::FlightDirector && fd.heading_type == HeadingCommandType::HeadingAndCourse) {
    const Vec2 t = internal::unit_from_bearing(fd.course_rad);
    const double e = (ne - course_line_origin).dot(internal::right_of(t));
    lat.kind = LateralDemand::Kind::Accel;
    lat.value = internal::l1_lateral_accel(t, e, vel_ne, guidance_l1_m(), 0.0, &lat.course);
    nstat.cross_track_m = e;
  }
  // The engine-out glide may steer (to its target point); otherwise the mode's demand.
  const internal::RecoveryDemand& rd = d.recovery;
  d.lateral = d.landing ? LateralDemand{LateralDemand::Kind::Accel, rd.lateral_accel_m_s2, 0.0,
                                        rd.course_rad}
              : (glide.active && glide.steer) ? glide_lateral()
                                              : lat;
  return true;
}

void Vehicle::Impl::detect_derate(const LawState& s, double thr) {
  // Derate detection: at full available throttle, at or below the trim speed, wings nearly
  // level, and still losing total energy: the engines cannot hold level flight.
  energy_rate_f += (s.ste_dot - energy_rate_f) * std::min(1.0, s.dt / 3.0);
  const EngineOutOptions& eo = cfg.engine_out;
  if (eo.enabled && eo.detect_derate) {
    const bool full = thr >= throttle_limit - 0.02;
    if (!glide.active) {
      const bool deficit = full && energy_rate_f < -eo.derate_energy_rate_m_s &&
                           s.V <= 1.05 * trim_tas && std::abs(nav.phi_rad) < 15.0 * fdm::units::kDegToRad;
      derate_timer_s = deficit ? derate_timer_s + s.dt : 0.0;
      if (derate_timer_s >= eo.derate_detection_s) begin_glide(true);
    } else if (glide.derated) {
      const bool surplus = energy_rate_f > eo.derate_energy_rate_m_s;
      recover_timer_s = surplus ? recover_timer_s + s.dt : 0.0;
      if (recover_timer_s >= eo.derate_detection_s) end_glide();
    }
  }
}

void Vehicle::Impl::report_lateral(const LateralDemand& eff) {
  // What guidance holds, in the terms of STANAG 4586's Heading Command Type: a path (waypoint
  // leg, turn, loiter pattern, glide circle) is a course, the ground track the L1 law steers to;
  // the heading reported with a course is the one that makes it good in the present wind.
  double course = std::numeric_limits<double>::quiet_NaN();
  double heading = std::numeric_limits<double>::quiet_NaN();
  HeadingCommandType type = HeadingCommandType::Heading;
  switch (eff.kind) {
    case LateralDemand::Kind::Roll: type = HeadingCommandType::Roll; break;
    case LateralDemand::Kind::TurnRate: type = HeadingCommandType::TurnRate; break;
    case LateralDemand::Kind::Heading:
      type = HeadingCommandType::Heading;
      heading = wrap_2pi(eff.value);
      break;
    case LateralDemand::Kind::Course:
      type = HeadingCommandType::Course;
      course = wrap_2pi(eff.value);
      break;
    case LateralDemand::Kind::Accel:
      type = (mode == FlightMode::FlightDirector && !(glide.active && glide.steer) &&
              fd.heading_type == HeadingCommandType::HeadingAndCourse)
                 ? HeadingCommandType::HeadingAndCourse
                 : HeadingCommandType::Course;
      course = eff.course;
      break;
  }
  if (std::isfinite(course)) {
    const Vec2 u = internal::unit_from_bearing(course);
    const double cross_wind = nav.wind_ned_m_s.head<2>().dot(internal::right_of(u));
    const double tas = std::max(nav.true_airspeed_m_s, 1.0);
    heading = wrap_2pi(course - std::asin(clampd(cross_wind / tas, -1.0, 1.0)));
  }
  status.heading_command_type = type;
  status.course_target_rad = course;
  status.heading_target_rad = heading;
}

void Vehicle::Impl::refresh_status() {
  // The demands of the mode just commanded (or of the start), before the first autopilot step
  // runs: what the autopilot will hold. The next step overwrites them with its own.
  if (mode != FlightMode::Launch && launch.active()) launch.release(model);  // commanded away
  const bool glide_steers = glide.active && glide.steer;
  if (mode == FlightMode::Waypoint && !glide_steers) waypoint_tick(0.0);
  if (mode == FlightMode::Loiter && !glide_steers) loiter_tick(0.0);
  const EnvelopeLimits& l = cfg.envelope;
  const double tas_per_eas = nav.equivalent_airspeed_m_s > 1.0
                                 ? nav.true_airspeed_m_s / nav.equivalent_airspeed_m_s
                                 : 1.0;
  const double v_min = l.stall_margin * stall_eas * tas_per_eas;
  const double v_max = std::max(v_min, max_eas * tas_per_eas);
  const double off = reference_offset_m(alt.reference, alt.qnh_pa);
  double h_target = nav.altitude_msl_m, h_final = nav.altitude_msl_m;
  switch (alt.type) {
    case AltitudeCommandType::None:
    case AltitudeCommandType::Altitude: h_target = h_final = alt.value_m - off; break;
    case AltitudeCommandType::VerticalSpeed: h_target = h_final = alt.moving_demand_m - off; break;
    case AltitudeCommandType::RateLimitedAltitude:
      h_target = alt.moving_demand_m - off;
      h_final = alt.value_m - off;
      break;
  }
  status.altitude_target_msl_m = h_target;
  status.altitude_final_msl_m = h_final;
  status.altitude_command_type = glide.active ? AltitudeCommandType::None : alt.type;
  const double v_dem = glide.active ? best_glide_eas * tas_per_eas : tas_from(spd.type, spd.value_m_s);
  status.airspeed_target_tas_m_s = clampd(v_dem, v_min, v_max);
  status.min_speed_tas_m_s = v_min;
  status.max_speed_tas_m_s = v_max;
  report_lateral((glide.active && glide.steer) ? glide_lateral() : lat);
  status.roll_demand_rad = nav.phi_rad;
  status.pitch_demand_rad = nav.theta_rad;
  status.elevator_cmd_norm = model.property(p_elev);
  status.aileron_cmd_norm = model.property(p_ail);
  status.rudder_cmd_norm = model.property(p_rud);
  status.throttle_cmd_norm = model.property(p_thr[0]);
  status.throttle_limit_norm = throttle_limit;
  status.engine_out = glide.active;
}

bool Vehicle::Impl::launch_step(double dt, internal::LaunchDemand& d) {
  d = launch.tick(dt, model, nav, ne, engines_stopped());
  if (d.stopped) {
    mode = FlightMode::Manual;
    return false;
  }
  if (d.direct) return false;
  if (d.finished) {
    finish_launch(d);
    return true;
  }
  // Climb on the runway centreline (extended) at the climb speed to the launch altitude.
  const Vec2 t = internal::unit_from_bearing(d.line_course_rad);
  const double e = (ne - d.line_origin).dot(internal::right_of(t));
  lat.kind = LateralDemand::Kind::Accel;
  lat.value = internal::l1_lateral_accel(t, e, vel_ne, guidance_l1_m(), 0.0, &lat.course);
  nstat.cross_track_m = e;
  alt = AltitudeChannel{};
  alt.value_m = d.altitude_msl_m;
  spd.type = SpeedType::IndicatedAirspeed;
  spd.value_m_s = d.speed_eas_m_s;
  return true;
}

void Vehicle::Impl::apply_launch_surfaces(const internal::LaunchDemand& d, double& elev,
                                          double& rud, double sched, double q_err) {
  if (!std::isnan(d.elevator_norm)) {
    elev = d.elevator_norm;
    // The pitch integrator follows, so that the pitch loop takes over the rotation's elevator.
    const AutopilotGains& g = cfg.gains;
    const double ki = std::max(1e-6, g.pitch_integral_gain);
    i_pitch = clampd(((trim_elev - elev) / (sign_elev * sched) - g.pitch_rate_gain_s * q_err) / ki,
                     -0.5 / ki, 0.5 / ki);
  }
  if (!std::isnan(d.rudder_norm)) rud = d.rudder_norm;
}

void Vehicle::Impl::finish_launch(const internal::LaunchDemand& d) {
  launch.release(model);
  const int next = launch.status().next_waypoint;
  if (next > 0 && has_mission) {
    if (auto loc = mission.find(next)) {
      begin_leg(loc->route_index, loc->waypoint_index, ne, 0);
      mode = FlightMode::Waypoint;
      return;
    }
  }
  hold_present();
  mode = FlightMode::FlightDirector;
  alt.value_m = d.altitude_msl_m;
  fd.altitude_m = d.altitude_msl_m;
  lat.kind = LateralDemand::Kind::Heading;
  lat.value = d.line_course_rad;
  fd.heading_rad = wrap_2pi(d.line_course_rad);
  spd.type = SpeedType::IndicatedAirspeed;  // the climb speed
  spd.value_m_s = d.speed_eas_m_s;
  fd.speed_type = SpeedType::IndicatedAirspeed;
  fd.speed_m_s = d.speed_eas_m_s;
}

bool Vehicle::Impl::engines_stopped() const {
  if (p_running.empty()) return false;  // no engine: a glider is never "engine out"
  for (auto p : p_running) {
    if (model.property(p) != 0.0) return false;
  }
  return true;
}

void Vehicle::Impl::begin_glide(bool derated) {
  glide = Glide{};
  glide.active = true;
  glide.derated = derated;
  derate_timer_s = recover_timer_s = 0.0;
  double lift_to_drag = 0.0;
  if (is_nan(best_glide_eas)) {
    try {
      const GlideEstimate e = estimate_best_glide(model, stall_eas);
      best_glide_eas = e.speed_eas_m_s;
      lift_to_drag = e.lift_to_drag;
    } catch (const std::exception& ex) {
      best_glide_eas = 1.35 * stall_eas;
      spdlog::warn("avsim vehicle '{}': best-glide speed not found ({}); gliding at 1.35 x the "
                   "stall speed, {:.1f} m/s EAS", cfg.name, ex.what(), best_glide_eas);
    }
    cfg.engine_out.best_glide_speed_eas_m_s = best_glide_eas;
  }
  // Pitch feed-forward: the glide path of the airframe's L/D, steepened 30 % for the drag of a
  // stopped or windmilling propeller (the speed loop's integrator trims the rest).
  if (!derated && lift_to_drag > 1.0) glide.pitch_ff_rad = -1.3 / lift_to_drag;
  i_thr = 0.0;
  const EngineOutOptions& eo = cfg.engine_out;
  // Lateral: contingency waypoint B of the waypoint being flown, else the target point.
  if (eo.use_contingency_waypoint && mode == FlightMode::Waypoint && has_mission && route >= 0) {
    const int current = nstat.to_waypoint != 0 ? nstat.to_waypoint : nstat.last_reached_waypoint;
    const Waypoint* w = mission.waypoint(current);
    if (w != nullptr && w->contingency_waypoint_b != 0) {
      if (auto loc = mission.find(w->contingency_waypoint_b)) {
        begin_leg(loc->route_index, loc->waypoint_index, ne, 0);
        spdlog::debug("avsim vehicle '{}': engine out at t = {:.1f} s: gliding at {:.1f} m/s EAS "
                     "to contingency waypoint {}", cfg.name, nav.time_s, best_glide_eas,
                     w->contingency_waypoint_b);
        return;
      }
    }
  }
  if (eo.steer_to_target) {
    glide.steer = true;
    glide.target = is_nan(eo.target_latitude_rad)
                       ? Vec2(Vec2::Zero())  // the local frame's origin: the initial position
                       : frame.to_ne(eo.target_latitude_rad, eo.target_longitude_rad);
    const double r_min = min_radius(best_glide_eas * (nav.equivalent_airspeed_m_s > 1.0
                                                          ? nav.true_airspeed_m_s /
                                                                nav.equivalent_airspeed_m_s
                                                          : 1.0));
    glide.radius_m = std::max(eo.circle_radius_m > 0 ? eo.circle_radius_m
                                                     : cfg.default_loiter_radius_m, r_min);
  }
  spdlog::debug("avsim vehicle '{}': {} at t = {:.1f} s: gliding at {:.1f} m/s EAS", cfg.name,
               derated ? "engine derated below level flight" : "engine out", nav.time_s,
               best_glide_eas);
}

void Vehicle::Impl::end_glide() {
  glide = Glide{};
  derate_timer_s = recover_timer_s = 0.0;
  i_seb = 0.0;  // the glide's pitch offset is not the powered one
  i_thr = 0.0;
}

LateralDemand Vehicle::Impl::glide_lateral() {
  LateralDemand out;
  const Vec2 d = glide.target - ne;
  const double dist = d.norm();
  const double R = glide.radius_m;
  const double l1 = guidance_l1_m();
  if (glide.circling && dist > R + 4.0 * l1) glide.circling = false;
  if (!glide.circling && dist < R + 2.0 * l1) glide.circling = true;
  if (!glide.circling) {
    out.kind = LateralDemand::Kind::Course;
    out.value = internal::bearing_of(d);
    out.course = out.value;
  } else {
    out.kind = LateralDemand::Kind::Accel;
    out.value = internal::circle_accel(glide.target, R, 1.0, ne, vel_ne, std::min(l1, 0.6 * R),
                                       nullptr, nullptr, &out.course);
  }
  return out;
}

}  // namespace avsim
