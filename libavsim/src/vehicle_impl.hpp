// Private to libavsim: a vehicle's state (Vehicle::Impl) and the types its parts share.
// vehicle.cpp has the public Vehicle API; the parts of Impl are in vehicle_derive.cpp (what
// the aircraft can do, the gains), vehicle_navigation.cpp (navigation and references),
// autopilot_modes.cpp (what to fly), autopilot_laws.cpp (the control laws), waypoint_mode.cpp
// and loiter_mode.cpp.
#pragma once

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

namespace internal {

inline constexpr double kRho0 = fdm::kStdSeaLevelDensity_kg_m3;
// Sharpest turn flown as a fly-by (the limit RNAV procedure design uses for fly-by waypoints):
// its tangent arc begins tan(60 deg) = 1.73 turn radii before the waypoint and passes one radius
// inside it. A sharper turn at a short-turn waypoint is flown as at a flyover waypoint. (One
// degree more is allowed so that rounded waypoint positions of a 120 degree turn stay fly-by.)
inline constexpr double kMaxFlyByTurnRad = 121.0 * fdm::units::kDegToRad;

inline bool is_nan(double v) { return std::isnan(v); }
inline double pick(double configured, double derived) { return is_nan(configured) ? derived : configured; }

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

}  // namespace internal

using internal::kRho0;
using internal::kMaxFlyByTurnRad;
using internal::is_nan;
using internal::pick;
using internal::LateralDemand;
using internal::AltitudeChannel;
using internal::SpeedChannel;
using internal::LoiterRun;
using internal::Probe;
using internal::ModeDemands;
using internal::LawState;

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

}  // namespace avsim
