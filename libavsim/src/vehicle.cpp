// avsim::Vehicle: FDM + autopilot (inner loops, energy controller, L1 guidance) + modes.
#include "avsim/vehicle.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdm/atmosphere.hpp"
#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "guidance.hpp"
#include "recovery_law.hpp"
#include "launch.hpp"

namespace avsim {

using internal::clampd;
using internal::kG;
using internal::kPi;
using internal::kTwoPi;
using internal::Vec2;
using internal::wrap_2pi;
using internal::wrap_pi;

namespace {

constexpr double kRho0 = fdm::kStdSeaLevelDensity_kg_m3;
// Sharpest turn flown as a fly-by (the limit RNAV procedure design uses for fly-by waypoints):
// its tangent arc begins tan(60 deg) = 1.73 turn radii before the waypoint and passes one radius
// inside it. A sharper turn at a short-turn waypoint is flown as at a flyover waypoint. (One
// degree more is allowed so that rounded waypoint positions of a 120 degree turn stay fly-by.)
constexpr double kMaxFlyByTurnRad = 121.0 * fdm::units::kDegToRad;

bool is_nan(double v) { return std::isnan(v); }
double pick(double configured, double derived) { return is_nan(configured) ? derived : configured; }

// Lateral demand for one autopilot step.
struct LateralDemand {
  enum class Kind { Roll, Heading, Course, TurnRate, Accel } kind{Kind::Heading};
  double value{0.0};           // rad, rad, rad, rad/s, m/s^2
  double roll_rate_limit{0.0}; // rad/s, 0 = default
  double course{std::numeric_limits<double>::quiet_NaN()};  // Accel: ground track steered to
};

// Altitude channel state (demand values in the command's reference).
struct AltitudeChannel {
  AltitudeCommandType type{AltitudeCommandType::Altitude};
  AltitudeReference reference{AltitudeReference::Wgs84};
  double value_m{0.0};
  double qnh_pa{101325.0};
  double vertical_speed_m_s{0.0};
  double moving_demand_m{0.0};  // VerticalSpeed / RateLimited: demand in the reference
};

struct SpeedChannel {
  SpeedType type{SpeedType::TrueAirspeed};
  double value_m_s{0.0};
};

// Loiter execution state.
struct LoiterRun {
  LoiterPattern pattern{};  // as resolved (radius, length, direction after limits)
  Vec2 centre{Vec2::Zero()};
  double dir{1.0};          // first circle: +1 clockwise
  std::vector<internal::Segment> loop;  // empty: circular
  Vec2 circle_centre[2]{Vec2::Zero(), Vec2::Zero()};
  double circle_dir[2]{1.0, 1.0};
  int entry_circle{0};
  bool captured{false};
  double capture_timer_s{0.0};
  int segment{-1};          // -1: entry phase
  double needed_rad{0.0};   // arc: angle still to go
  double progress_rad{0.0};
  double last_bearing_rad{0.0};
  double turns_abs_rad{0.0};
  double last_psi_rad{0.0};
  double time_since_capture_s{0.0};
};

// Surface effectiveness measured on copies of the trimmed model.
struct Probe {
  double roll_accel_per_aileron{0.0};   // rad/s^2 per unit command
  double pitch_accel_per_elevator{0.0};
  double yaw_accel_per_rudder{0.0};
  double energy_rate_per_throttle{0.0};  // m/s per unit throttle
};

// What the modes ask of the control laws for one autopilot step.
struct ModeDemands {
  bool launching{false};           // Launch mode (after its ground roll)
  internal::LaunchDemand launch;   // launching: the launch's demands
  bool landing{false};             // Landing mode with the landing active
  internal::RecoveryDemand recovery;  // landing: its demands replace the mode's
  LateralDemand lateral;           // what the roll law steers to
};

// The control laws' values within one step, from the roll demand to the surface commands.
struct LawState {
  double dt{0.0};
  double V{0.0}, Vg{0.0};          // TAS and ground speed (floored) [m/s]
  double sphi{0.0}, cphi{1.0};     // of the present roll angle
  double phi_dem{0.0}, r_dem{0.0}, roll_rate_limit{0.0};
  double v_min{0.0}, v_max{0.0}, v_dem{0.0};  // TAS [m/s]
  double hdot{0.0}, hdot_dem{0.0}, h_target{0.0}, h_final{0.0};
  double ste_dot{0.0};             // specific total energy rate [m/s]
  double thr{0.0}, theta_dem{0.0};
  double ail{0.0}, elev{0.0}, rud{0.0};
  double sched{1.0}, q_err{0.0};   // gain schedule, pitch-rate error (the launch's elevator)
};

}  // namespace

struct Vehicle::Impl {
  // --- configuration and FDM -------------------------------------------------
  VehicleConfig cfg;
  fdm::Model model;
  fdm::PropertyIndex p_elev{}, p_ail{}, p_rud{}, p_trim{};
  std::vector<fdm::PropertyIndex> p_thr, p_mix;
  std::vector<fdm::PropertyIndex> p_running;  // propulsion/engine[i]/running
  double throttle_limit{1.0};
  double fdm_dt{1.0 / 120.0};
  long long fdm_steps{0};
  long long last_ap_step{-1};
  double time_carry_s{0.0};

  // --- derived values --------------------------------------------------------
  double trim_tas{0.0}, trim_eas{0.0}, trim_theta{0.0};
  double trim_elev{0.0}, trim_ail{0.0}, trim_rud{0.0}, trim_thr{0.5};
  double stall_eas{0.0}, max_eas{0.0}, climb_max{2.0};
  double bank_limit{0.6};
  // Signs of the surfaces' measured effects relative to JSBSim's convention (+1 = as JSBSim:
  // aileron rolls right, elevator pitches nose down, rudder yaws nose left).
  double sign_ail{1.0}, sign_elev{1.0}, sign_rud{1.0};

  // --- navigation --------------------------------------------------------------
  internal::LocalFrame frame;
  NavigationSolution nav;
  NavigationFilter filter;
  Vec2 ne{Vec2::Zero()};
  Vec2 vel_ne{Vec2::Zero()};

  // --- autopilot state -------------------------------------------------------
  FlightMode mode{FlightMode::FlightDirector};
  FlightDirectorCommand fd;
  AltitudeChannel alt;
  SpeedChannel spd;
  LateralDemand lat;
  Vec2 course_line_origin{Vec2::Zero()};
  double i_roll{0.0}, i_pitch{0.0}, i_turn{0.0}, i_thr{0.0}, i_seb{0.0};
  double wind_corr_m_s{0.0};  // TAS - ground speed, filtered (ground speed mode)
  double last_phi_dem{0.0};
  AutopilotStatus status;

  // --- mission / loiter -------------------------------------------------------
  Mission mission;
  bool has_mission{false};
  NavigationStatus nstat;
  int route{-1}, wp_index{-1};
  Vec2 leg_from{Vec2::Zero()};
  int leg_from_number{0};
  bool in_action{false};
  const WaypointAction* action{nullptr};
  LoiterRun loiter;
  // Turn onto the present leg (from the waypoint before it), flown before the leg's line.
  struct TurnRun {
    bool active{false};
    internal::TurnPath path;
    std::size_t index{0};
    double needed_rad{0.0}, progress_rad{0.0}, last_bearing_rad{0.0};
    double elapsed_s{0.0}, budget_s{0.0};
    double radius_m{0.0};
  } turn;
  double leg_join_along_m{0.0};  // the present leg is joined this far along it (after a turn)
  std::vector<ActionEvent> events;
  std::string last_error;

  // --- engine-out glide --------------------------------------------------------
  struct Glide {
    bool active{false};
    bool derated{false};     // started by the derate detection (throttle stays at its limit)
    bool steer{false};       // lateral: to `target`, then circle over it
    bool circling{false};
    Vec2 target{Vec2::Zero()};
    double radius_m{0.0};
    double pitch_ff_rad{0.0};  // glide-path angle guess (pitch feed-forward)
  } glide;
  double best_glide_eas{std::numeric_limits<double>::quiet_NaN()};
  double energy_rate_f{0.0};  // filtered total-energy rate [m/s]
  double derate_timer_s{0.0};
  double recover_timer_s{0.0};

  // --- landing (recovery.cpp) ------------------------------------------------------
  internal::RecoveryLaw recovery;
  double gear_height{0.0};  // CG above the lowest gear contact [m]; 0: no gear
  fdm::PropertyIndex p_steer{fdm::kNoProperty}, p_flap{fdm::kNoProperty};
  fdm::PropertyIndex p_brake[3]{fdm::kNoProperty, fdm::kNoProperty, fdm::kNoProperty};
  bool engines_shut_down{false};
  void setup_recovery();
  internal::RecoveryInputs recovery_inputs(double dt) const;
  void end_landing_in_loiter();
  // --- launch (launch.cpp) ------------------------------------------------------
  internal::LaunchRun launch;
  internal::LaunchControls launch_controls;

  Impl(std::shared_ptr<const fdm::AircraftDefinition> aircraft, const VehicleConfig& c,
       const fdm::InitialConditions& ic);

  fdm::PropertyIndex require(const std::string& name, const char* slot) const;
  void derive();
  Probe probe() const;
  void update_navigation();
  void autopilot_tick(double dt);
  // Mode logic: what to fly this step. @return false when the autopilot commands nothing
  // (Manual mode, or the launch's ground roll flying the controls itself).
  bool mode_demands(double dt, ModeDemands& d);
  void detect_derate(const LawState& s, double thr);
  // Control laws, in their order within a step.
  void roll_demand_law(const ModeDemands& d, LawState& s);
  void speed_envelope_law(const ModeDemands& d, LawState& s);
  void altitude_law(const ModeDemands& d, LawState& s);
  void energy_law(const ModeDemands& d, LawState& s);
  void inner_loop_laws(const ModeDemands& d, LawState& s);
  void apply_commands(const ModeDemands& d, LawState& s);
  void report_laws(const LawState& s);
  void report_lateral(const LateralDemand& eff);
  void refresh_status();
  void hold_present();
  double reference_offset_m(AltitudeReference ref, double qnh_pa) const;
  double tas_from(SpeedType type, double value_m_s) const;
  double phi_limit() const;
  double min_radius(double tas) const;
  double guidance_l1_m() const;
  Vec2 waypoint_ne(const Waypoint& w) const;
  void set_altitude_from(AltitudeReference ref, double value, double qnh);
  void set_speed_from(SpeedType type, double value);
  CommandResult start_loiter(const LoiterPattern& p, bool report_limit);
  void loiter_tick(double dt);
  void waypoint_tick(double dt);
  double turn_radius_m(const Waypoint& next) const;
  double turn_lead_m(double radius_m) const;
  void enter_turn_segment();
  double turn_tick(double dt, double* cross_track, double* course);
  void begin_leg(int route_index, int index, const Vec2& from, int from_number);
  void arrive(const Waypoint& w);
  void advance_after(const Waypoint& w);
  int successor_index(int route_index, int index) const;
  void finish_route(const Waypoint& last);
  bool engines_stopped() const;
  void begin_glide(bool derated);
  void end_glide();
  LateralDemand glide_lateral();
  void clear_route_report();
  void resume_route();
  void derive_in_flight();
  bool launch_step(double dt, internal::LaunchDemand& d);
  void finish_launch(const internal::LaunchDemand& d);
  // On the ground roll or the catapult's rail a new mode is refused (abort_launch() first).
  bool refuse_during_launch_roll() {
    const LaunchPhase p = launch.status().phase;
    if (mode != FlightMode::Launch ||
        (p != LaunchPhase::GroundRoll && p != LaunchPhase::Catapult && p != LaunchPhase::Aborted)) {
      return false;
    }
    last_error = std::string("launching (") + to_string(p) +
                 "): abort the launch first (abort_launch() or Manual mode)";
    return true;
  }
  void apply_launch_surfaces(const internal::LaunchDemand& d, double& elev, double& rud,
                             double sched, double q_err);
};

// ----------------------------------------------------------------------------------------------
// Construction

fdm::PropertyIndex Vehicle::Impl::require(const std::string& name, const char* slot) const {
  fdm::PropertyIndex i = model.find_property(name);
  if (i == fdm::kNoProperty) {
    throw Error("vehicle '" + cfg.name + "': controls." + slot + " property '" + name +
                "' does not exist in aircraft '" + model.definition().name() + "'");
  }
  return i;
}

Vehicle::Impl::Impl(std::shared_ptr<const fdm::AircraftDefinition> aircraft,
                    const VehicleConfig& c, const fdm::InitialConditions& ic)
    : cfg(c), model((aircraft ? aircraft
                              : throw Error("avsim::Vehicle: the aircraft definition is null")),
                    c.fdm) {
  std::string err = cfg.validate();
  if (!err.empty()) throw Error(err);
  fdm_dt = cfg.fdm.dt_s;
  p_elev = require(cfg.controls.elevator, "elevator");
  p_ail = require(cfg.controls.aileron, "aileron");
  p_rud = require(cfg.controls.rudder, "rudder");
  p_trim = require(cfg.controls.pitch_trim, "pitch_trim");
  const int engines = std::max(1, model.definition().engine_count());
  for (int e = 0; e < engines; ++e) {
    std::string suffix = e == 0 ? "" : "[" + std::to_string(e) + "]";
    p_thr.push_back(require(cfg.controls.throttle + suffix, "throttle"));
    fdm::PropertyIndex m = model.find_property(cfg.controls.mixture + suffix);
    if (m != fdm::kNoProperty) p_mix.push_back(m);  // electric engines have no mixture
  }
  for (int e = 0; e < model.definition().engine_count(); ++e) {
    const std::string name = e == 0 ? std::string("propulsion/engine/running")
                                    : "propulsion/engine[" + std::to_string(e) + "]/running";
    const fdm::PropertyIndex r = model.find_property(name);
    if (r != fdm::kNoProperty) p_running.push_back(r);
  }
  best_glide_eas = cfg.engine_out.best_glide_speed_eas_m_s;
  model.set_initial_conditions(ic);
  if (cfg.set_mixture_rich) {
    for (auto m : p_mix) model.set_property(m, 1.0);
  }
  if (cfg.trim_on_start) model.trim(cfg.trim_mode);
  frame = internal::LocalFrame(model.state().latitude_geod_rad, model.state().longitude_rad);
  launch_controls.aileron = p_ail;
  launch_controls.elevator = p_elev;
  launch_controls.rudder = p_rud;
  launch_controls.throttle = p_thr;
  launch_controls.steer = model.find_property("fcs/steer-cmd-norm");
  launch_controls.brake[0] = model.find_property("fcs/left-brake-cmd-norm");
  launch_controls.brake[1] = model.find_property("fcs/right-brake-cmd-norm");
  launch_controls.brake[2] = model.find_property("fcs/center-brake-cmd-norm");
  launch_controls.wow = model.find_property("gear/wow");
  launch_controls.hold_down = model.find_property("forces/hold-down");
  // At rest (a parked start, on or just above its gear): the gains are measured on a copy
  // trimmed in flight.
  const bool at_rest = !cfg.trim_on_start && model.state().true_airspeed_m_s < 1.0 &&
                       model.state().ground_speed_m_s < 1.0;
  if (at_rest) derive_in_flight();
  else derive();
  launch_controls.sign_ail = sign_ail;
  launch_controls.sign_elev = sign_elev;
  launch_controls.sign_rud = sign_rud;
  setup_recovery();
  update_navigation();
  hold_present();
  refresh_status();
}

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

// ----------------------------------------------------------------------------------------------
// Navigation and references

void Vehicle::Impl::update_navigation() {
  const fdm::ModelState& s = model.state();
  NavigationSolution& n = nav;
  n.time_s = s.time_s;
  n.latitude_rad = s.latitude_geod_rad;
  n.longitude_rad = s.longitude_rad;
  n.altitude_msl_m = s.altitude_msl_m;
  n.altitude_agl_m = s.altitude_agl_m;
  n.static_pressure_pa = model.property(fdm::CoreProperty::AtmospherePPsf) * fdm::units::kPsfToPa;
  n.pressure_altitude_m = fdm::pressure_altitude_m(n.static_pressure_pa);
  n.velocity_ned_m_s = s.velocity_ned_m_s;
  n.phi_rad = s.phi_rad;
  n.theta_rad = s.theta_rad;
  n.psi_rad = s.psi_rad;
  n.body_rates_rad_s = s.body_rates_rad_s;
  n.specific_force_body_m_s2 = s.accel_body_m_s2;
  n.true_airspeed_m_s = s.true_airspeed_m_s;
  n.indicated_airspeed_m_s = s.calibrated_airspeed_m_s;
  n.equivalent_airspeed_m_s = s.equivalent_airspeed_m_s;
  n.alpha_rad = s.alpha_rad;
  n.beta_rad = s.beta_rad;
  n.dynamic_pressure_pa = s.dynamic_pressure_pa;
  n.wind_ned_m_s = s.wind_ned_m_s;
  if (filter) filter(s, n);
  ne = frame.to_ne(n.latitude_rad, n.longitude_rad);
  vel_ne = n.velocity_ned_m_s.head<2>();
}

double Vehicle::Impl::reference_offset_m(AltitudeReference ref, double qnh_pa) const {
  switch (ref) {
    case AltitudeReference::Wgs84: return 0.0;
    case AltitudeReference::Agl: return nav.altitude_agl_m - nav.altitude_msl_m;
    case AltitudeReference::Pressure: return nav.pressure_altitude_m - nav.altitude_msl_m;
    case AltitudeReference::Baro:
      return fdm::pressure_altitude_m(nav.static_pressure_pa * fdm::kStdSeaLevelPressure_pa /
                                      qnh_pa) -
             nav.altitude_msl_m;
  }
  return 0.0;
}

double Vehicle::Impl::tas_from(SpeedType type, double value) const {
  switch (type) {
    case SpeedType::IndicatedAirspeed: {
      const double ratio = nav.indicated_airspeed_m_s > 1.0
                               ? nav.true_airspeed_m_s / nav.indicated_airspeed_m_s
                               : 1.0;
      return value * ratio;
    }
    case SpeedType::GroundSpeed: return value + wind_corr_m_s;
    case SpeedType::TrueAirspeed:
    case SpeedType::None: return value;
  }
  return value;
}

Vec2 Vehicle::Impl::waypoint_ne(const Waypoint& w) const {
  if (w.position_type == PositionType::Absolute) return frame.to_ne(w.latitude_rad, w.longitude_rad);
  return frame.to_ne(mission.origin_latitude_rad, mission.origin_longitude_rad) +
         Vec2(w.north_m, w.east_m);
}

void Vehicle::Impl::set_altitude_from(AltitudeReference ref, double value, double qnh) {
  if (is_nan(value)) return;
  alt.type = AltitudeCommandType::Altitude;
  alt.reference = ref;
  alt.value_m = value;
  alt.qnh_pa = qnh;
}

void Vehicle::Impl::set_speed_from(SpeedType type, double value) {
  if (type == SpeedType::None || !(value > 0.0)) return;
  spd.type = type;
  spd.value_m_s = value;
}

void Vehicle::Impl::hold_present() {
  alt = AltitudeChannel{};
  alt.type = AltitudeCommandType::Altitude;
  alt.reference = AltitudeReference::Wgs84;
  alt.value_m = nav.altitude_msl_m;
  spd.type = SpeedType::TrueAirspeed;
  spd.value_m_s = std::max(nav.true_airspeed_m_s, 1.0);
  lat.kind = LateralDemand::Kind::Heading;
  lat.value = nav.psi_rad;
  fd = FlightDirectorCommand{};
  fd.altitude_type = AltitudeCommandType::Altitude;
  fd.altitude_m = alt.value_m;
  fd.heading_type = HeadingCommandType::Heading;
  fd.heading_rad = wrap_2pi(nav.psi_rad);
  fd.speed_type = SpeedType::TrueAirspeed;
  fd.speed_m_s = spd.value_m_s;
}

// ----------------------------------------------------------------------------------------------
// Autopilot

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

// ----------------------------------------------------------------------------------------------
// Launch (the logic is in launch.cpp)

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

// ----------------------------------------------------------------------------------------------
// Engine-out glide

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

// ----------------------------------------------------------------------------------------------
// Loiter

CommandResult Vehicle::Impl::start_loiter(const LoiterPattern& in, bool report_limit) {
  LoiterPattern p = in;
  if (p.type == LoiterType::Hover) return CommandResult::Unsupported;
  const double v_loiter = p.speed_type != SpeedType::None ? tas_from(p.speed_type, p.speed_m_s)
                                                          : tas_from(spd.type, spd.value_m_s);
  const double r_min = min_radius(v_loiter);
  bool limited = false;
  if (p.radius_m <= 0.0) p.radius_m = std::max(cfg.default_loiter_radius_m, r_min);
  if (p.radius_m < r_min) {
    p.radius_m = r_min;
    limited = true;
  }
  if (p.type == LoiterType::Racetrack && p.length_m < 1.0) p.type = LoiterType::Circular;
  if (p.type == LoiterType::Figure8 && p.length_m < 2.0 * p.radius_m) p.length_m = 2.0 * p.radius_m;

  LoiterRun run;
  run.centre = frame.to_ne(p.latitude_rad, p.longitude_rad);
  if (p.direction == LoiterDirection::IntoWind) {
    const Vec2 w = nav.wind_ned_m_s.head<2>();
    if (w.norm() >= 0.5) p.bearing_rad = wrap_2pi(internal::bearing_of(-w));  // from-direction
    p.direction = LoiterDirection::Clockwise;
  }
  const Vec2 t = internal::unit_from_bearing(p.bearing_rad);
  if (p.type == LoiterType::Circular) {
    run.circle_centre[0] = run.circle_centre[1] = run.centre;
  } else {
    run.circle_centre[0] = run.centre + 0.5 * p.length_m * t;
    run.circle_centre[1] = run.centre - 0.5 * p.length_m * t;
  }
  // Entry circle: the nearer one.
  run.entry_circle = (ne - run.circle_centre[1]).norm() < (ne - run.circle_centre[0]).norm() ? 1 : 0;
  double dir = 1.0;
  if (p.direction == LoiterDirection::CounterClockwise) dir = -1.0;
  if (p.direction == LoiterDirection::VehicleChosen) {
    const Vec2 rel = ne - run.circle_centre[run.entry_circle];
    const double cross = rel.x() * vel_ne.y() - rel.y() * vel_ne.x();
    double sense = cross >= 0.0 ? 1.0 : -1.0;
    if (p.type == LoiterType::Figure8 && run.entry_circle == 1) sense = -sense;
    dir = sense;
    p.direction = dir > 0 ? LoiterDirection::Clockwise : LoiterDirection::CounterClockwise;
  }
  run.dir = dir;
  run.circle_dir[0] = dir;
  run.circle_dir[1] = p.type == LoiterType::Figure8 ? -dir : dir;
  if (p.type != LoiterType::Circular) {
    run.loop = internal::build_loop(run.circle_centre[0], run.circle_dir[0],
                                    run.circle_centre[1], run.circle_dir[1], p.radius_m);
  }
  run.pattern = p;
  run.last_psi_rad = nav.psi_rad;
  loiter = run;
  if (!is_nan(p.altitude_m)) set_altitude_from(p.altitude_reference, p.altitude_m,
                                                p.altimeter_setting_pa);
  set_speed_from(p.speed_type, p.speed_m_s);
  nstat.loiter = p;
  nstat.loiter_captured = false;
  nstat.loiter_turns_flown = 0.0;
  nstat.loiter_time_s = 0.0;
  nstat.loiter_clockwise = dir > 0;
  return (limited && report_limit) ? CommandResult::LimitedByEnvelope : CommandResult::Accepted;
}

void Vehicle::Impl::loiter_tick(double dt) {
  LoiterRun& L = loiter;
  const double R = L.pattern.radius_m;
  const double l1 = std::min(guidance_l1_m(), 0.6 * R);
  double e = 0.0, chi_rel = 0.0;
  double a = 0.0;
  double course = std::numeric_limits<double>::quiet_NaN();
  if (L.segment < 0) {
    // Entry: converge on the entry circle.
    const int c = L.entry_circle;
    a = internal::circle_accel(L.circle_centre[c], R, L.circle_dir[c], ne, vel_ne, l1, &e, &chi_rel,
                               &course);
    const bool on = std::abs(e) < std::max(0.05 * R, 15.0) && std::abs(chi_rel) < 0.35;
    L.capture_timer_s = on ? L.capture_timer_s + dt : 0.0;
    if (L.capture_timer_s >= 3.0) {
      if (L.loop.empty()) {
        L.segment = 0;  // circular: stay on the circle
        L.captured = true;
      } else {
        // Captured once the loop itself is joined (the first segment change below).
        // Fly on around this circle until its departure point, then follow the loop.
        for (std::size_t k = 0; k < L.loop.size(); ++k) {
          if (L.loop[k].arc && L.loop[k].circle == c) L.segment = static_cast<int>(k);
        }
        const internal::Segment& s = L.loop[static_cast<std::size_t>(L.segment)];
        const double b = internal::bearing_of(ne - s.centre);
        L.needed_rad = wrap_2pi(s.dir * (s.end_bearing_rad - b));
        L.progress_rad = 0.0;
        L.last_bearing_rad = b;
      }
    }
  } else if (L.loop.empty()) {
    a = internal::circle_accel(L.circle_centre[0], R, L.circle_dir[0], ne, vel_ne, l1, &e, &chi_rel,
                               &course);
  } else {
    const internal::Segment* s = &L.loop[static_cast<std::size_t>(L.segment)];
    // Advance through finished segments.
    for (int guard = 0; guard < 4; ++guard) {
      bool done = false;
      if (s->arc) {
        const double b = internal::bearing_of(ne - s->centre);
        L.progress_rad += s->dir * wrap_pi(b - L.last_bearing_rad);
        L.last_bearing_rad = b;
        done = L.progress_rad >= L.needed_rad;
      } else {
        const Vec2 d = s->b - s->a;
        done = (ne - s->b).dot(d) >= 0.0;
      }
      if (!done) break;
      L.captured = true;
      L.segment = (L.segment + 1) % static_cast<int>(L.loop.size());
      s = &L.loop[static_cast<std::size_t>(L.segment)];
      if (s->arc) {
        const double b = internal::bearing_of(ne - s->centre);
        double rem = wrap_2pi(s->dir * (s->end_bearing_rad - b));
        // The vehicle is near the arc's start: the angle to go is about the sweep.
        if (std::abs(rem + kTwoPi - s->sweep_rad) < std::abs(rem - s->sweep_rad)) rem += kTwoPi;
        L.needed_rad = rem;
        L.progress_rad = 0.0;
        L.last_bearing_rad = b;
      }
    }
    if (s->arc) {
      a = internal::circle_accel(s->centre, s->radius_m, s->dir, ne, vel_ne, l1, &e, &chi_rel,
                                 &course);
    } else {
      a = internal::line_accel(s->a, s->b, ne, vel_ne, l1, &e, &course);
    }
  }
  lat.kind = LateralDemand::Kind::Accel;
  lat.value = a;
  lat.course = course;
  if (L.captured) {
    L.time_since_capture_s += dt;
    L.turns_abs_rad += std::abs(wrap_pi(nav.psi_rad - L.last_psi_rad));
  }
  L.last_psi_rad = nav.psi_rad;
  nstat.loiter_captured = L.captured;
  nstat.loiter_turns_flown = L.turns_abs_rad / kTwoPi;
  nstat.loiter_time_s = L.time_since_capture_s;
  nstat.cross_track_m = e;
  nstat.distance_to_go_m = (ne - L.centre).norm();
}

// ----------------------------------------------------------------------------------------------
// Waypoints

int Vehicle::Impl::successor_index(int route_index, int index) const {
  const Route& r = mission.routes[static_cast<std::size_t>(route_index)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(index)];
  if (w.next_waypoint != 0) {
    for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
      if (r.waypoints[k].number == w.next_waypoint) return static_cast<int>(k);
    }
  }
  return index + 1 < static_cast<int>(r.waypoints.size()) ? index + 1 : -1;
}

void Vehicle::Impl::begin_leg(int route_index, int index, const Vec2& from, int from_number) {
  route = route_index;
  wp_index = index;
  leg_from = from;
  leg_from_number = from_number;
  in_action = false;
  action = nullptr;
  turn.active = false;
  leg_join_along_m = 0.0;
  nstat.in_turn = false;
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(index)];
  set_altitude_from(w.altitude_reference, w.altitude_m, w.altimeter_setting_pa);
  set_speed_from(w.speed_type, w.speed_m_s);
  nstat.route_index = route;
  nstat.route_name = r.name;
  nstat.from_waypoint = from_number;
  nstat.to_waypoint = w.number;
  const int nx = successor_index(route, index);
  nstat.next_waypoint = nx >= 0 ? r.waypoints[static_cast<std::size_t>(nx)].number : 0;
  nstat.route_finished = false;
  nstat.in_waypoint_action = false;
}

void Vehicle::Impl::finish_route(const Waypoint& last) {
  LoiterPattern p;
  p.type = LoiterType::Circular;
  frame.to_geodetic(waypoint_ne(last), p.latitude_rad, p.longitude_rad);
  p.radius_m = cfg.default_loiter_radius_m;
  p.direction = LoiterDirection::Clockwise;
  (void)start_loiter(p, false);
  nstat.route_finished = true;
  nstat.from_waypoint = last.number;
  nstat.to_waypoint = 0;
  nstat.next_waypoint = 0;
}

void Vehicle::Impl::clear_route_report() {
  // Not flying a route: nothing to report as from/to/next (the route itself is kept so that
  // Waypoint mode can resume it).
  nstat.route_index = -1;
  nstat.route_name.clear();
  nstat.from_waypoint = 0;
  nstat.to_waypoint = 0;
  nstat.next_waypoint = 0;
  nstat.in_waypoint_action = false;
}

void Vehicle::Impl::resume_route() {
  // Back to Waypoint mode from another mode: fly on to the waypoint that was being flown to,
  // from the present position (its action, if one was running, starts again on arrival); after
  // the end of the route, loiter at its last waypoint again.
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(wp_index)];
  if (nstat.route_finished) {
    nstat.route_index = route;
    nstat.route_name = r.name;
    finish_route(w);
    return;
  }
  begin_leg(route, wp_index, ne, 0);
}

void Vehicle::Impl::arrive(const Waypoint& w) {
  nstat.last_reached_waypoint = w.number;
  ++nstat.waypoints_reached;
  for (const WaypointAction& a : w.actions) {
    if (a.type == WaypointActionType::Loiter) {
      action = &a;
    } else {
      events.push_back(ActionEvent{nav.time_s, w.number, a});
    }
  }
  if (action) {
    LoiterPattern p = action->loiter;
    frame.to_geodetic(waypoint_ne(w), p.latitude_rad, p.longitude_rad);
    if (is_nan(p.altitude_m) && !is_nan(w.altitude_m)) {
      p.altitude_m = w.altitude_m;
      p.altitude_reference = w.altitude_reference;
      p.altimeter_setting_pa = w.altimeter_setting_pa;
    }
    if (p.speed_type == SpeedType::None && w.speed_type != SpeedType::None && w.speed_m_s > 0) {
      p.speed_type = w.speed_type;
      p.speed_m_s = w.speed_m_s;
    }
    (void)start_loiter(p, false);
    in_action = true;
    nstat.in_waypoint_action = true;
    return;
  }
  advance_after(w);
}

void Vehicle::Impl::advance_after(const Waypoint& w) {
  const int nx = successor_index(route, wp_index);
  if (nx < 0) {
    finish_route(w);
    in_action = false;
    return;
  }
  begin_leg(route, nx, waypoint_ne(w), w.number);
}

double Vehicle::Impl::turn_radius_m(const Waypoint& next) const {
  // The ground track's radius at the bank the guidance may use (min_radius: 80 % of the bank
  // limit) and the largest ground speed of the turn (airspeed plus the wind): the turn is flyable
  // with the wind from any side. The airspeed is the faster of the present one and the next
  // leg's demand.
  double tas = nav.true_airspeed_m_s;
  if (next.speed_type != SpeedType::None && next.speed_m_s > 0.0) {
    tas = std::max(tas, tas_from(next.speed_type, next.speed_m_s));
  }
  return min_radius(tas);
}

double Vehicle::Impl::turn_lead_m(double radius_m) const {
  // Rolling into (or out of) the bank of an arc takes time: half the roll at the roll-rate limit
  // plus the roll loop's lag. Switching segments this far early centres the roll on the
  // geometric junction.
  const double vg = std::max(5.0, vel_ne.norm());
  const double bank = std::atan(vg * vg / (kG * std::max(1.0, radius_m)));
  return vg * (0.5 * bank / cfg.envelope.max_roll_rate_rad_s + 1.0);
}

void Vehicle::Impl::enter_turn_segment() {
  const internal::Segment& s = turn.path.segments[turn.index];
  if (!s.arc) return;
  const double b = internal::bearing_of(ne - s.centre);
  double rem = wrap_2pi(s.dir * (s.end_bearing_rad - b));
  // Near the arc's start the angle to go is about the sweep (the vehicle may be a little before
  // or after the start).
  if (std::abs(rem + kTwoPi - s.sweep_rad) < std::abs(rem - s.sweep_rad)) rem += kTwoPi;
  if (std::abs(rem - kTwoPi - s.sweep_rad) < std::abs(rem - s.sweep_rad)) rem -= kTwoPi;
  turn.needed_rad = rem;
  turn.progress_rad = 0.0;
  turn.last_bearing_rad = b;
}

double Vehicle::Impl::turn_tick(double dt, double* cross_track, double* course) {
  turn.elapsed_s += dt;
  const double l1 = guidance_l1_m();
  for (int guard = 0; guard < 4 && turn.active; ++guard) {
    const internal::Segment& s = turn.path.segments[turn.index];
    // The next segment begins its roll a lead ahead of the junction (and the roll-out of a last
    // arc onto the leg too; a last line ends where it joins the leg, in line with it).
    const double lead = turn_lead_m(turn.radius_m);
    bool done = false;
    if (s.arc) {
      const double b = internal::bearing_of(ne - s.centre);
      turn.progress_rad += s.dir * wrap_pi(b - turn.last_bearing_rad);
      turn.last_bearing_rad = b;
      // Rolling out onto the leg line: a shorter lead (the line's L1 law takes over smoothly).
      const bool last = turn.index + 1 == turn.path.segments.size();
      done = turn.progress_rad >= turn.needed_rad - (last ? 0.5 : 1.0) * lead / s.radius_m;
    } else {
      const Vec2 d = s.b - s.a;
      const bool next_is_arc = turn.index + 1 < turn.path.segments.size();
      done = (ne - s.b).dot(d.normalized()) >= (next_is_arc ? -lead : 0.0);
    }
    if (turn.elapsed_s > turn.budget_s) {
      // Far behind the plan (e.g. a gust or a failure on the way): give up the turn path and
      // fly the leg line.
      turn.active = false;
      break;
    }
    if (!done) break;
    if (++turn.index >= turn.path.segments.size()) {
      turn.active = false;
      break;
    }
    enter_turn_segment();
  }
  if (!turn.active) return 0.0;
  const internal::Segment& s = turn.path.segments[turn.index];
  if (s.arc) {
    return internal::circle_accel(s.centre, s.radius_m, s.dir, ne, vel_ne,
                                  std::min(l1, 0.6 * s.radius_m), cross_track, nullptr, course);
  }
  return internal::line_accel(s.a, s.b, ne, vel_ne, l1, cross_track, course);
}

void Vehicle::Impl::waypoint_tick(double dt) {
  if (route < 0) return;
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(wp_index)];
  if (nstat.route_finished) {
    loiter_tick(dt);
    return;
  }
  if (in_action) {
    loiter_tick(dt);
    const WaypointAction& a = *action;
    const bool time_done = a.loiter_time_s > 0 && loiter.time_since_capture_s >= a.loiter_time_s;
    const bool turns_done = a.loiter_turns > 0 && nstat.loiter_turns_flown >= a.loiter_turns;
    if (time_done || turns_done) {
      in_action = false;
      action = nullptr;
      nstat.in_waypoint_action = false;
      advance_after(w);
    }
    return;
  }
  const Vec2 b = waypoint_ne(w);
  Vec2 leg = b - leg_from;
  if (leg.norm() < 1.0) leg = b - ne;
  const Vec2 t = leg.norm() > 1e-6 ? Vec2(leg / leg.norm()) : Vec2(1.0, 0.0);
  const double l1 = guidance_l1_m();
  const double e = (ne - leg_from).dot(internal::right_of(t));
  double e_turn = 0.0;
  double a = 0.0;
  double course = std::numeric_limits<double>::quiet_NaN();
  if (turn.active) a = turn_tick(dt, &e_turn, &course);
  if (!turn.active) a = internal::l1_lateral_accel(t, e, vel_ne, l1, 0.0, &course);
  lat.kind = LateralDemand::Kind::Accel;
  lat.value = a;
  lat.course = course;
  const double dist = (b - ne).norm();
  const double to_go = (b - ne).dot(t);
  nstat.distance_to_go_m = dist;
  nstat.cross_track_m = turn.active ? e_turn : e;
  nstat.in_turn = turn.active;
  if (turn.active) return;  // the leg itself is joined where the turn path ends

  const double acc = w.acceptance_radius_m > 0 ? w.acceptance_radius_m : cfg.acceptance_radius_m;
  const int nx = successor_index(route, wp_index);
  const bool loiters = std::any_of(w.actions.begin(), w.actions.end(), [](const WaypointAction& x) {
    return x.type == WaypointActionType::Loiter;
  });
  const Waypoint* next = nx >= 0 ? &r.waypoints[static_cast<std::size_t>(nx)] : nullptr;
  const Vec2 next_leg = next ? Vec2(waypoint_ne(*next) - b) : Vec2(Vec2::Zero());
  if (next == nullptr || loiters || next_leg.norm() < 1.0) {
    // No turn onto a next leg (end of route, a loiter at the waypoint): fly to the waypoint.
    if (dist < acc || to_go <= 0.0) arrive(w);
    return;
  }
  const Vec2 t2 = next_leg / next_leg.norm();
  const double turn_signed = wrap_pi(internal::bearing_of(t2) - internal::bearing_of(t));
  const double angle = std::abs(turn_signed);
  const double R = turn_radius_m(*next);
  // Fly-by: the turn begins where the tangent arc meets the inbound leg, but not before the
  // start of this leg's straight part nor later than half-way along the next leg (the next turn
  // needs its own room). Flyover (and a fly-by sharper than kMaxFlyByTurnRad): at the waypoint.
  const bool fly_by = w.turn_type == TurnType::ShortTurn && angle <= kMaxFlyByTurnRad;
  double start_before = 0.0;
  double nominal = 0.0;
  if (fly_by) {
    nominal = R * std::tan(0.5 * angle);
    const double room_in = std::max(0.0, leg.norm() - leg_join_along_m);
    start_before = std::min({nominal, 0.5 * next_leg.norm(), room_in});
  }
  const double lead = fly_by ? turn_lead_m(R) : 0.0;
  const bool begin = to_go <= 0.0 ||
                     (fly_by && to_go <= start_before + lead && std::abs(e) < start_before + acc + l1);
  if (!begin) return;

  // Plan the turn from where it begins on the inbound leg (or from the vehicle, when it is not
  // on the leg), then pass the waypoint.
  TurnReport rep;
  rep.waypoint = w.number;
  rep.type = w.turn_type;
  rep.turn_angle_rad = angle;
  rep.radius_m = R;
  rep.anticipation_m = start_before;
  const Vec2 track = vel_ne.norm() > 1.0 ? Vec2(vel_ne / vel_ne.norm()) : t;
  // On the leg: near it, along it, and not past where the turn should have begun (after a turn
  // path that joined this leg late, e.g. a short leg).
  const bool on_leg = std::abs(e) < std::max(20.0, 0.1 * R) &&
                      to_go > start_before - std::max(30.0, vel_ne.norm()) &&
                      std::abs(wrap_pi(internal::bearing_of(track) - internal::bearing_of(t))) <
                          20.0 * fdm::units::kDegToRad;
  const double preferred = turn_signed >= 0.0 ? 1.0 : -1.0;
  internal::TurnPath path;
  if (fly_by && on_leg && start_before >= nominal - 1e-6) {
    path = internal::fly_by_arc(b, t, t2, R);
  } else if (on_leg) {
    path = internal::join_line(b - start_before * t, t, b, t2, R, preferred);
  } else {
    path = internal::join_line(ne, track, b, t2, R, preferred);
    rep.anticipation_m = std::max(0.0, to_go);
  }
  // A join path that would meet the next leg only in its second half leaves no room for the
  // next turn (a leg shorter than the turns need): no reference path then, the leg's L1 law
  // captures it from where the turn begins (a rounded corner, as a loiter-sized circle allows).
  if (!path.single_arc && path.join_along_m > 0.5 * next_leg.norm()) path = internal::TurnPath{};
  rep.tangent_arc = path.single_arc;
  rep.passage_distance_m = !fly_by && on_leg
                               ? 0.0
                               : std::min(internal::distance_to_path(path, b),
                                          start_before > 0.0 ? start_before : dist);
  rep.join_distance_m = path.segments.empty() ? 0.0 : path.join_along_m;
  rep.path_length_m = path.length_m;
  const int from_route = route;
  arrive(w);
  nstat.turn = rep;
  if (route == from_route && !in_action && !nstat.route_finished && !path.segments.empty()) {
    turn.active = true;
    turn.path = std::move(path);
    turn.index = 0;
    turn.elapsed_s = 0.0;
    turn.radius_m = R;
    const double vg = std::max(5.0, vel_ne.norm());
    turn.budget_s = 2.0 * turn.path.length_m / vg + 30.0;
    leg_join_along_m = std::max(0.0, turn.path.join_along_m);
    enter_turn_segment();
    nstat.in_turn = true;
  }
}

// ----------------------------------------------------------------------------------------------
// Vehicle

namespace {
// Refreshes the reported demands when a command returns (see Impl::refresh_status).
struct StatusRefresh {
  Vehicle::Impl& m;
  ~StatusRefresh() {
    // Another mode commanded: the landing ends (brakes released).
    if (m.mode != FlightMode::Landing && m.recovery.active()) {
      m.recovery.cancel();
      for (auto b : m.p_brake) {
        if (b != fdm::kNoProperty) m.model.set_property(b, 0.0);
      }
    }
    m.refresh_status();
  }
};
}  // namespace

Vehicle::Vehicle(std::shared_ptr<const fdm::AircraftDefinition> aircraft,
                 const VehicleConfig& config, const fdm::InitialConditions& initial)
    : impl_(std::make_unique<Impl>(std::move(aircraft), config, initial)) {}
Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

void Vehicle::step(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  Impl& m = *impl_;
  m.time_carry_s += dt_s;
  const long long n = static_cast<long long>(std::floor(m.time_carry_s / m.fdm_dt + 1e-6));
  m.time_carry_s -= static_cast<double>(n) * m.fdm_dt;
  if (m.time_carry_s < 0.0) m.time_carry_s = 0.0;
  const double ap_per_fdm = m.cfg.autopilot_rate_hz * m.fdm_dt;
  for (long long k = 0; k < n; ++k) {
    if (m.model.diverged()) return;
    const long long i = m.fdm_steps;
    const auto tick_of = [&](long long s) {
      return static_cast<long long>(std::floor(static_cast<double>(s) * ap_per_fdm + 1e-9));
    };
    if (m.last_ap_step < 0 || tick_of(i) != tick_of(i - 1)) {
      const double dt = m.last_ap_step < 0 ? 1.0 / m.cfg.autopilot_rate_hz
                                           : static_cast<double>(i - m.last_ap_step) * m.fdm_dt;
      if (m.cfg.autopilot_engaged) m.autopilot_tick(dt);
      else m.update_navigation();
      m.last_ap_step = i;
    }
    if (m.throttle_limit < 1.0) {
      // A throttle limit is a limit of the engine, whoever writes the command.
      for (auto p : m.p_thr) {
        if (m.model.property(p) > m.throttle_limit) m.model.set_property(p, m.throttle_limit);
      }
    }
    m.model.step();
    ++m.fdm_steps;
  }
}

double Vehicle::time_s() const { return impl_->model.time_s(); }
const fdm::ModelState& Vehicle::truth() const { return impl_->model.state(); }
const NavigationSolution& Vehicle::navigation() const { return impl_->nav; }
const fdm::Model& Vehicle::model() const { return impl_->model; }
fdm::Model& Vehicle::model() { return impl_->model; }
FlightMode Vehicle::mode() const { return impl_->mode; }

CommandResult Vehicle::command_mode(FlightMode mode) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (mode == m.mode) return CommandResult::Accepted;
  if (mode == FlightMode::Manual && m.mode == FlightMode::Launch) {
    // On the ground roll an abort first (throttle closed, brakes); after it the launch is left.
    (void)m.launch.abort(m.model, "take-off aborted: Manual mode commanded");
    m.mode = FlightMode::Manual;
    return CommandResult::Accepted;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  switch (mode) {
    case FlightMode::Manual:
      m.mode = FlightMode::Manual;
      return CommandResult::Accepted;
    case FlightMode::Landing:
      m.last_error = "command_mode: Landing needs a runway (command_landing)";
      return CommandResult::Invalid;
    case FlightMode::FlightDirector:
      m.update_navigation();
      m.hold_present();
      m.mode = FlightMode::FlightDirector;
      m.clear_route_report();
      m.glide.steer = false;
      return CommandResult::Accepted;
    case FlightMode::Loiter: {
      LoiterPattern p;
      p.latitude_rad = m.nav.latitude_rad;
      p.longitude_rad = m.nav.longitude_rad;
      CommandResult r = m.start_loiter(p, false);
      if (r == CommandResult::Accepted) {
        m.mode = FlightMode::Loiter;
        m.clear_route_report();
        m.glide.steer = false;
      }
      return r;
    }
    case FlightMode::Launch:
      m.last_error = "command_mode: Launch is entered with command_launch() (runway or catapult)";
      return CommandResult::Invalid;
    case FlightMode::Waypoint:
      if (!m.has_mission || m.route < 0) return CommandResult::NoMission;
      m.update_navigation();
      if (m.mode != FlightMode::Manual) m.resume_route();
      m.mode = FlightMode::Waypoint;
      m.glide.steer = false;
      return CommandResult::Accepted;
  }
  return CommandResult::Invalid;
}

CommandResult Vehicle::command_flight_director(const FlightDirectorCommand& c) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = c.validate();
  if (!err.empty()) {
    m.last_error = "flight director command: " + err;
    return CommandResult::Invalid;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;

  if (m.mode != FlightMode::FlightDirector) {
    m.hold_present();
    m.mode = FlightMode::FlightDirector;
    m.clear_route_report();
  }
  if (c.heading_type != HeadingCommandType::None) m.glide.steer = false;
  FlightDirectorCommand& fd = m.fd;
  if (c.altitude_type != AltitudeCommandType::None) {
    fd.altitude_type = c.altitude_type;
    fd.altitude_reference = c.altitude_reference;
    fd.altitude_m = c.altitude_m;
    fd.altimeter_setting_pa = c.altimeter_setting_pa;
    fd.vertical_speed_m_s = c.vertical_speed_m_s;
    AltitudeChannel a;
    a.type = c.altitude_type;
    a.reference = c.altitude_reference;
    a.value_m = c.altitude_m;
    a.qnh_pa = c.altimeter_setting_pa;
    a.vertical_speed_m_s = c.vertical_speed_m_s;
    a.moving_demand_m = m.nav.altitude_msl_m + m.reference_offset_m(a.reference, a.qnh_pa);
    m.alt = a;
  }
  if (c.heading_type != HeadingCommandType::None) {
    fd.heading_type = c.heading_type;
    fd.heading_rad = c.heading_rad;
    fd.course_rad = c.course_rad;
    fd.roll_rad = c.roll_rad;
    fd.roll_rate_rad_s = c.roll_rate_rad_s;
    fd.turn_rate_rad_s = c.turn_rate_rad_s;
    LateralDemand d;
    switch (c.heading_type) {
      case HeadingCommandType::Heading:
        d.kind = LateralDemand::Kind::Heading;
        d.value = c.heading_rad;
        break;
      case HeadingCommandType::Course:
        d.kind = LateralDemand::Kind::Course;
        d.value = c.course_rad;
        break;
      case HeadingCommandType::HeadingAndCourse:
        d.kind = LateralDemand::Kind::Accel;  // course line, see fd_lateral below
        d.value = 0.0;
        m.course_line_origin = m.ne;
        break;
      case HeadingCommandType::Roll:
        d.kind = LateralDemand::Kind::Roll;
        d.value = c.roll_rad;
        d.roll_rate_limit = c.roll_rate_rad_s;
        break;
      case HeadingCommandType::TurnRate:
        d.kind = LateralDemand::Kind::TurnRate;
        d.value = c.turn_rate_rad_s;
        m.i_turn = 0.0;
        break;
      case HeadingCommandType::None: break;
    }
    m.lat = d;
  }
  if (c.speed_type != SpeedType::None) {
    fd.speed_type = c.speed_type;
    fd.speed_m_s = c.speed_m_s;
    m.spd.type = c.speed_type;
    m.spd.value_m_s = c.speed_m_s;
  }
  return CommandResult::Accepted;
}

const FlightDirectorCommand& Vehicle::flight_director_command() const { return impl_->fd; }

CommandResult Vehicle::set_mission(const Mission& mission) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = mission.validate();
  if (!err.empty()) {
    m.last_error = "mission: " + err;
    return CommandResult::Invalid;
  }
  m.mission = mission;
  m.has_mission = true;
  m.route = -1;
  m.wp_index = -1;
  m.in_action = false;
  m.action = nullptr;
  m.nstat = NavigationStatus{};
  if (m.mode == FlightMode::Waypoint) {
    m.hold_present();
    m.mode = FlightMode::FlightDirector;
  }
  return CommandResult::Accepted;
}

const Mission& Vehicle::mission() const { return impl_->mission; }
const std::string& Vehicle::last_command_error() const { return impl_->last_error; }

CommandResult Vehicle::command_waypoint(int number) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  if (!m.has_mission) return CommandResult::NoMission;
  auto loc = m.mission.find(number);
  if (!loc) {
    m.last_error = "command_waypoint: no route holds waypoint " + std::to_string(number);
    return CommandResult::UnknownWaypoint;
  }
  m.update_navigation();
  m.begin_leg(loc->route_index, loc->waypoint_index, m.ne, 0);
  m.mode = FlightMode::Waypoint;
  m.glide.steer = false;
  return CommandResult::Accepted;
}

CommandResult Vehicle::command_loiter(const LoiterPattern& pattern) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = pattern.validate();
  if (!err.empty()) {
    m.last_error = "loiter pattern: " + err;
    return CommandResult::Invalid;
  }
  if (pattern.type == LoiterType::Hover) {
    m.last_error = "loiter pattern: Hover is not supported by a fixed-wing vehicle";
    return CommandResult::Unsupported;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;

  m.update_navigation();
  CommandResult r = m.start_loiter(pattern, true);
  if (r == CommandResult::Accepted || r == CommandResult::LimitedByEnvelope) {
    m.mode = FlightMode::Loiter;
    m.clear_route_report();
    m.glide.steer = false;
  }
  return r;
}

CommandResult Vehicle::command_landing(const Runway& runway) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  const std::string err = runway.validate();
  if (!err.empty()) {
    m.last_error = "command_landing: " + err;
    return CommandResult::Invalid;
  }
  if (!(m.gear_height > 0.0)) {
    m.last_error = "command_landing: the aircraft has no landing gear (gear/unit[i])";
    return CommandResult::Unsupported;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  m.update_navigation();
  if (m.model.property(fdm::CoreProperty::GearWowAny) != 0.0) {
    m.last_error = "command_landing: the vehicle is on the ground";
    return CommandResult::Invalid;
  }
  const Vec2 thr = m.frame.to_ne(runway.threshold_latitude_rad, runway.threshold_longitude_rad);
  if ((thr - m.ne).norm() > 50000.0) {
    m.last_error = "command_landing: runway '" + runway.name + "' is " +
                   std::to_string(static_cast<long>((thr - m.ne).norm() / 1000.0)) +
                   " km away (at most 50 km)";
    return CommandResult::Invalid;
  }
  m.recovery.begin(runway, thr, m.recovery_inputs(1.0 / m.cfg.autopilot_rate_hz));
  m.mode = FlightMode::Landing;
  m.clear_route_report();
  m.glide.steer = false;
  return CommandResult::Accepted;
}

CommandResult Vehicle::command_wave_off() {
  Impl& m = *impl_;
  if (m.mode != FlightMode::Landing || !m.recovery.active()) {
    m.last_error = "command_wave_off: no landing in progress";
    return CommandResult::Invalid;
  }
  if (!m.recovery.wave_off()) {
    m.last_error = "command_wave_off: the wheels are down, the landing is committed";
    return CommandResult::Invalid;
  }
  return CommandResult::Accepted;
}

const RecoveryStatus& Vehicle::recovery_status() const { return impl_->recovery.status(); }
double Vehicle::gear_height_m() const { return impl_->gear_height; }
const Runway& Vehicle::recovery_runway() const { return impl_->recovery.runway(); }
CommandResult Vehicle::command_launch(const Runway* runway, int next_waypoint) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (!m.cfg.autopilot_engaged) {
    m.last_error = "launch: the autopilot is not engaged (VehicleConfig::autopilot_engaged)";
    return CommandResult::Invalid;
  }
  if (m.p_running.empty() || m.engines_stopped()) {
    m.last_error = "launch: no engine is running (start the engine first)";
    return CommandResult::Invalid;
  }
  if (next_waypoint < 0 || (next_waypoint > 0 && !(m.has_mission && m.mission.find(next_waypoint)))) {
    m.last_error = "launch: next waypoint " + std::to_string(next_waypoint) + " is not in the mission";
    return CommandResult::UnknownWaypoint;
  }
  m.update_navigation();
  const std::string err =
      m.launch.start(m.model, m.nav, m.frame, m.ne, runway, m.cfg.launch, m.launch_controls,
                     m.stall_eas, m.model.terrain_elevation_m(), next_waypoint);
  if (!err.empty()) {
    m.last_error = "launch: " + err;
    return CommandResult::Invalid;
  }
  m.mode = FlightMode::Launch;
  m.clear_route_report();
  m.glide.steer = false;
  m.i_seb = m.i_thr = m.i_pitch = m.i_roll = 0.0;
  return CommandResult::Accepted;
}

CommandResult Vehicle::abort_launch() {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (m.mode != FlightMode::Launch || !m.launch.abort(m.model, "take-off aborted on command")) {
    m.last_error = std::string("abort_launch: no launch that can be aborted (phase ") +
                   to_string(m.launch.status().phase) + "; after rotation the take-off continues)";
    return CommandResult::Invalid;
  }
  return CommandResult::Accepted;  // braking to a stop on the line, then Manual mode
}

const LaunchStatus& Vehicle::launch_status() const { return impl_->launch.status(); }

void Vehicle::set_brakes(double norm) {
  if (!std::isfinite(norm)) return;
  for (auto b : impl_->launch_controls.brake) {
    if (b != fdm::kNoProperty) impl_->model.set_property(b, clampd(norm, 0.0, 1.0));
  }
}

const AutopilotStatus& Vehicle::autopilot_status() const { return impl_->status; }

void Vehicle::set_throttle_limit(double max_norm) {
  if (!std::isfinite(max_norm)) return;
  impl_->throttle_limit = clampd(max_norm, 0.0, 1.0);
  impl_->status.throttle_limit_norm = impl_->throttle_limit;
}
double Vehicle::throttle_limit() const { return impl_->throttle_limit; }
void Vehicle::reposition(double latitude_rad, double longitude_rad, double altitude_msl_m,
                         std::optional<double> psi_rad) {
  try {
    impl_->model.reposition(latitude_rad, longitude_rad, altitude_msl_m, psi_rad);
  } catch (const fdm::Error& e) {
    throw Error(e.what());
  }
  impl_->update_navigation();
}
bool Vehicle::engine_out_active() const { return impl_->glide.active; }
double Vehicle::best_glide_speed_eas_m_s() const { return impl_->best_glide_eas; }
const NavigationStatus& Vehicle::navigation_status() const { return impl_->nstat; }

std::vector<ActionEvent> Vehicle::take_action_events() {
  std::vector<ActionEvent> out;
  out.swap(impl_->events);
  return out;
}

void Vehicle::set_navigation_filter(NavigationFilter filter) { impl_->filter = std::move(filter); }
double Vehicle::minimum_turn_radius_m(double tas_m_s) const { return impl_->min_radius(tas_m_s); }
const VehicleConfig& Vehicle::effective_config() const { return impl_->cfg; }
double Vehicle::trim_airspeed_m_s() const { return impl_->trim_tas; }
double Vehicle::stall_speed_eas_m_s() const { return impl_->stall_eas; }

}  // namespace avsim
