// What a vehicle's aircraft can do, measured when the vehicle is built: trim values, the
// envelope, the effect of each control on copies of the trimmed model and the autopilot
// gains from it, the landing gear's height.
#include "vehicle_impl.hpp"

namespace avsim {

void Vehicle::Impl::setup_recovery() {
  const int units = static_cast<int>(model.property("gear/num-units"));
  const double cg_z_in = model.property(fdm::CoreProperty::InertiaCgZIn);
  double lowest_in = std::numeric_limits<double>::infinity();
  for (int i = 0; i < units; ++i) {
    const fdm::PropertyIndex z = model.find_property("gear/unit[" + std::to_string(i) + "]/z-position");
    if (z != fdm::kNoProperty) lowest_in = std::min(lowest_in, model.property(z));
  }
  gear_height = std::isfinite(lowest_in) ? std::max(0.0, (cg_z_in - lowest_in) * 0.0254) : 0.0;
  RecoveryOptions& ro = cfg.recovery;
  ro.approach_speed_eas_m_s = pick(ro.approach_speed_eas_m_s, 1.3 * stall_eas);
  recovery.configure(ro, ro.approach_speed_eas_m_s, gear_height);
  p_steer = model.find_property("fcs/steer-cmd-norm");
  p_flap = model.find_property(ro.flap_property);
  p_brake[0] = model.find_property("fcs/left-brake-cmd-norm");
  p_brake[1] = model.find_property("fcs/right-brake-cmd-norm");
  p_brake[2] = model.find_property("fcs/center-brake-cmd-norm");
}

void Vehicle::Impl::derive_in_flight() {
  // The gains and trim values of a vehicle at rest on the ground: measured on the same aircraft
  // trimmed in level flight 300 m above the ground at 1.5 times its stall speed (1.3, 1.8 and
  // 2.2 times if that does not trim); the vehicle itself stays where it is.
  const fdm::Model ground = model;
  const fdm::ModelState& s = ground.state();
  const double stall = pick(cfg.envelope.stall_speed_eas_m_s,
                            std::sqrt(2.0 * s.mass_kg * kG /
                                      (kRho0 * std::max(1e-6, model.definition().wing_area_m2()) *
                                       cfg.envelope.cl_max)));
  bool trimmed = false;
  for (double factor : {1.5, 1.3, 1.8, 2.2}) {
    fdm::InitialConditions ic;
    ic.latitude_geod_rad = s.latitude_geod_rad;
    ic.longitude_rad = s.longitude_rad;
    ic.terrain_elevation_m = ground.terrain_elevation_m();
    ic.altitude_msl_m = s.altitude_msl_m + 300.0;
    ic.calibrated_airspeed_m_s = factor * stall;
    ic.psi_rad = s.psi_rad;
    ic.gamma_rad = 0.0;
    ic.running_engines = {-1};
    try {
      model.set_initial_conditions(ic);
      if (cfg.set_mixture_rich) {
        for (auto m : p_mix) model.set_property(m, 1.0);
      }
      model.trim(cfg.trim_mode);
      trimmed = true;
      break;
    } catch (const std::exception&) {
    }
  }
  if (!trimmed) {
    // Untrimmed in flight at 1.5 Vs is still the right dynamic pressure for the controls' signs
    // and effects; at rest they are the gear's (turboprop_uav measured its elevator reversed at
    // rest, held its nose on the ground after a catapult launch and sank back).
    bool in_flight = false;
    try {
      fdm::InitialConditions ic;
      ic.latitude_geod_rad = s.latitude_geod_rad;
      ic.longitude_rad = s.longitude_rad;
      ic.terrain_elevation_m = ground.terrain_elevation_m();
      ic.altitude_msl_m = s.altitude_msl_m + 300.0;
      ic.calibrated_airspeed_m_s = 1.5 * stall;
      ic.psi_rad = s.psi_rad;
      ic.gamma_rad = 0.0;
      ic.running_engines = {-1};
      model.set_initial_conditions(ic);
      in_flight = true;
    } catch (const std::exception&) {
    }
    spdlog::warn("avsim vehicle '{}': parked start: the aircraft could not be trimmed in flight "
                 "for its gains; they are measured {}", cfg.name,
                 in_flight ? "untrimmed in flight at 1.5 times its stall speed" : "at rest");
    if (!in_flight) model = ground;
  }
  const NavigationSolution saved_nav = nav;
  update_navigation();
  derive();
  model = ground;
  nav = saved_nav;
}

Probe Vehicle::Impl::probe() const {
  Probe r;
  const int n = 3;
  fdm::Model base = model;
  base.step(n);
  const Eigen::Vector3d w0 = base.state().body_rates_rad_s;
  const double span = n * fdm_dt;
  auto surface = [&](fdm::PropertyIndex p, int axis) {
    fdm::Model m = model;
    const double delta = 0.05;
    m.set_property(p, model.property(p) + delta);
    m.step(n);
    return (m.state().body_rates_rad_s[axis] - w0[axis]) / span / delta;
  };
  r.roll_accel_per_aileron = surface(p_ail, 0);
  r.pitch_accel_per_elevator = surface(p_elev, 1);
  r.yaw_accel_per_rudder = surface(p_rud, 2);
  // Throttle: thrust change after the engine has had 2 s to respond.
  const int ns = static_cast<int>(std::lround(2.0 / fdm_dt));
  fdm::Model b2 = model;
  fdm::Model t2 = model;
  for (auto p : p_thr) t2.set_property(p, std::min(1.0, model.property(p) + 0.1));
  b2.step(ns);
  t2.step(ns);
  const double dthrust_n =
      (t2.property(fdm::CoreProperty::ForcesFbxPropLbs) -
       b2.property(fdm::CoreProperty::ForcesFbxPropLbs)) * fdm::units::kLbfToN;
  const double mass = std::max(1e-3, model.state().mass_kg);
  r.energy_rate_per_throttle =
      dthrust_n / 0.1 * model.state().true_airspeed_m_s / (mass * kG);
  return r;
}

void Vehicle::Impl::derive() {
  const fdm::ModelState& s = model.state();
  trim_tas = std::max(1.0, s.true_airspeed_m_s);
  trim_eas = std::max(1.0, s.equivalent_airspeed_m_s);
  trim_theta = s.theta_rad;
  trim_elev = model.property(p_elev);
  trim_ail = model.property(p_ail);
  trim_rud = model.property(p_rud);
  trim_thr = model.property(p_thr[0]);

  EnvelopeLimits& l = cfg.envelope;
  const double area = model.definition().wing_area_m2();
  const double mass = s.mass_kg;
  stall_eas = pick(l.stall_speed_eas_m_s,
                   std::sqrt(2.0 * mass * kG / (kRho0 * std::max(1e-6, area) * l.cl_max)));
  l.stall_speed_eas_m_s = stall_eas;
  max_eas = pick(l.max_speed_eas_m_s, 1.6 * trim_eas);
  l.max_speed_eas_m_s = max_eas;
  bank_limit = phi_limit();

  Probe p = probe();
  if (p.roll_accel_per_aileron < -1e-6) sign_ail = -1.0;
  if (p.pitch_accel_per_elevator > 1e-6) sign_elev = -1.0;
  if (p.yaw_accel_per_rudder > 1e-6) sign_rud = -1.0;
  if (sign_ail < 0 || sign_elev < 0 || sign_rud < 0) {
    spdlog::warn("avsim vehicle '{}': control sign reversed against JSBSim's convention "
                 "(aileron {}, elevator {}, rudder {}); the autopilot follows the measured signs",
                 cfg.name, sign_ail, sign_elev, sign_rud);
  }
  AutopilotGains& g = cfg.gains;
  auto inv = [](double effect, double bandwidth, double fallback) {
    return std::abs(effect) > 1e-6 ? bandwidth / std::abs(effect) : fallback;
  };
  if (std::abs(p.roll_accel_per_aileron) < 1e-6 || std::abs(p.pitch_accel_per_elevator) < 1e-6 ||
      std::abs(p.yaw_accel_per_rudder) < 1e-6) {
    spdlog::warn("avsim vehicle '{}': a control surface shows no effect on the trimmed model "
                 "(roll {:.3g}, pitch {:.3g}, yaw {:.3g} rad/s^2 per unit); using fallback gains",
                 cfg.name, p.roll_accel_per_aileron, p.pitch_accel_per_elevator,
                 p.yaw_accel_per_rudder);
  }
  g.roll_rate_gain_s = pick(g.roll_rate_gain_s, inv(p.roll_accel_per_aileron, 7.0, 0.3));
  g.roll_integral_gain = pick(g.roll_integral_gain, 0.3 * g.roll_rate_gain_s);
  g.pitch_rate_gain_s = pick(g.pitch_rate_gain_s, inv(p.pitch_accel_per_elevator, 5.0, 0.5));
  g.pitch_integral_gain = pick(g.pitch_integral_gain, 0.5 * g.pitch_rate_gain_s);
  g.yaw_rate_gain_s = pick(g.yaw_rate_gain_s, inv(p.yaw_accel_per_rudder, 2.0, 0.5));
  g.sideslip_gain = pick(g.sideslip_gain, 0.5 * g.yaw_rate_gain_s);
  const double e_thr = p.energy_rate_per_throttle > 1e-3 ? p.energy_rate_per_throttle : 20.0;
  g.throttle_energy_gain_s_m = pick(g.throttle_energy_gain_s_m, 1.0 / e_thr);
  g.throttle_integral_gain_1_m = pick(g.throttle_integral_gain_1_m,
                                      0.15 * g.throttle_energy_gain_s_m);
  g.gain_reference_qbar_pa = pick(g.gain_reference_qbar_pa, std::max(1.0, s.dynamic_pressure_pa));
  climb_max = pick(l.max_climb_rate_m_s, clampd(0.5 * e_thr * (1.0 - trim_thr), 0.5, 15.0));
  l.max_climb_rate_m_s = climb_max;
  if (cfg.acceptance_radius_m <= 0.0) {
    cfg.acceptance_radius_m = std::max(30.0, min_radius(trim_tas) / 3.0);
  }
  if (cfg.default_loiter_radius_m <= 0.0) cfg.default_loiter_radius_m = 1.3 * min_radius(trim_tas);
  spdlog::debug("avsim vehicle '{}': trim {:.1f} m/s TAS, stall {:.1f} m/s EAS, effect roll "
                "{:.2f} pitch {:.2f} yaw {:.2f} rad/s^2, energy {:.2f} m/s per throttle",
                cfg.name, trim_tas, stall_eas, p.roll_accel_per_aileron,
                p.pitch_accel_per_elevator, p.yaw_accel_per_rudder, e_thr);
}

double Vehicle::Impl::phi_limit() const {
  const double n = cfg.envelope.max_load_factor;
  return std::min(cfg.envelope.max_bank_rad, std::acos(1.0 / n));
}

double Vehicle::Impl::min_radius(double tas) const {
  const double w = nav.wind_ned_m_s.head<2>().norm();
  const double v = std::max(1.0, tas) + w;
  return v * v / (kG * std::tan(0.8 * phi_limit()));
}

double Vehicle::Impl::guidance_l1_m() const {
  const double vg = std::max(5.0, vel_ne.norm());
  return cfg.gains.l1_period_s * cfg.gains.l1_damping * vg / kPi;
}

}  // namespace avsim
