/// @file
/// avsim::Vehicle: one flying unmanned aircraft = one fdm::Model + autopilot + navigation +
/// mission, stepped synchronously.
///
/// The autopilot (C++, not the aircraft file's XML autopilot) runs at
/// VehicleConfig::autopilot_rate_hz (50 Hz by default) and writes the FCS input properties
/// (elevator, aileron, rudder, throttle, mixture); the FDM steps at its own dt (1/120 s by
/// default). Structure of the autopilot:
///  - inner loops: roll angle -> roll rate -> aileron; pitch angle -> pitch rate -> elevator
///    (with turn compensation); yaw damper and turn coordination on the rudder; surface gains
///    scheduled with dynamic pressure;
///  - a total-energy controller (TECS-style): throttle controls the total energy rate, pitch the
///    balance between height and speed, for altitude and airspeed together;
///  - lateral guidance: heading/course/turn-rate/roll holds, and L1 guidance onto straight paths
///    and circles (waypoint legs, loiter patterns) with the circles' curvature as feed-forward;
///    turns between waypoint legs are planned reference paths (the fly-by tangent arc, or the
///    shortest arc-line-arc path back onto the next leg: see "Turns" in avsim/mission.hpp);
///  - envelope protection: bank (and load factor), pitch, stall margin (minimum speed grows with
///    the load factor of the turn) and maximum speed.
///
/// Modes (FlightMode): FlightDirector (FlightDirectorCommand), Waypoint (a Mission's routes),
/// Loiter (LoiterPattern), Manual (the autopilot writes nothing).
///
/// Engine out (VehicleConfig::engine_out, EngineOutOptions): when every engine has stopped, or
/// the engines at full available throttle cannot hold level flight, the autopilot flies the
/// best-glide speed on the elevator with no throttle and no sink-rate limit, to the contingency
/// waypoint B of the route or to its target point (home by default). set_throttle_limit() caps
/// the throttle the flight model's engines receive (an engine derate).
///
/// The autopilot flies on a NavigationSolution. By default it is the truth; a sensor model can
/// replace it with set_navigation_filter() (the truth stays available through truth()).
///
/// Time: step(dt_s) advances the simulation by dt_s, as a whole number of FDM steps (a remainder
/// shorter than one FDM step is carried to the next call, so any dt_s works and the result does
/// not depend on how the time is cut). No wall clock is read. step() never throws.
///
/// Example:
/// @code
///   auto aircraft = fdm::AircraftDefinition::load("data", "tactical_uav");
///   avsim::VehicleConfig cfg = avsim::load_vehicle_config("data/vehicles/tactical_uav.json");
///   avsim::Vehicle v(aircraft, cfg,
///                    fdm::load_initial_conditions(aircraft->aircraft_dir() / "cruise.xml"));
///   avsim::FlightDirectorCommand c;
///   c.heading_type = avsim::HeadingCommandType::Heading;
///   c.heading_rad = 1.57;
///   v.command_flight_director(c);
///   for (int i = 0; i < 60 * 50; ++i) v.step(0.02);
///   double psi_rad = v.truth().psi_rad;
/// @endcode
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avsim/commands.hpp"
#include "avsim/loiter.hpp"
#include "avsim/mission.hpp"
#include "avsim/recovery.hpp"
#include "avsim/terrain.hpp"
#include "avsim/vehicle_config.hpp"
#include "fdm/model.hpp"

namespace avsim {

/// What the vehicle is doing.
enum class FlightMode {
  FlightDirector,  ///< holding a FlightDirectorCommand
  Waypoint,        ///< flying the mission's routes
  Loiter,          ///< flying a loiter pattern
  Manual,          ///< autopilot disengaged: the FCS inputs are left to the user
  Launch,          ///< taking off / being launched (command_launch(), LaunchOptions)
  Landing,         ///< approach, landing and rollout on a runway (avsim/recovery.hpp)
};
/// @return the enumerator name, e.g. "Waypoint".
const char* to_string(FlightMode m);

/// The state the autopilot flies on (truth by default, or a sensor model's output). SI.
struct NavigationSolution {
  double time_s{0.0};
  double latitude_rad{0.0};       ///< geodetic
  double longitude_rad{0.0};
  double altitude_msl_m{0.0};     ///< above the WGS-84 ellipsoid
  double altitude_agl_m{0.0};
  double pressure_altitude_m{0.0};  ///< standard-atmosphere altitude of the static pressure
  double static_pressure_pa{0.0};
  Eigen::Vector3d velocity_ned_m_s{Eigen::Vector3d::Zero()};  ///< relative to the Earth
  double phi_rad{0.0}, theta_rad{0.0}, psi_rad{0.0};          ///< attitude (psi true)
  Eigen::Vector3d body_rates_rad_s{Eigen::Vector3d::Zero()};  ///< p, q, r
  Eigen::Vector3d specific_force_body_m_s2{Eigen::Vector3d::Zero()};  ///< accelerometers
  double true_airspeed_m_s{0.0};
  double indicated_airspeed_m_s{0.0};  ///< taken equal to calibrated airspeed
  double equivalent_airspeed_m_s{0.0};
  double alpha_rad{0.0}, beta_rad{0.0};
  double dynamic_pressure_pa{0.0};
  Eigen::Vector3d wind_ned_m_s{Eigen::Vector3d::Zero()};  ///< wind estimate (air-mass velocity)
};

/// Replaces the navigation solution: called once per autopilot step with the truth and the
/// solution filled from it; it may add noise, bias or outages. Must not throw.
using NavigationFilter = std::function<void(const fdm::ModelState& truth, NavigationSolution& nav)>;

/// What the autopilot is commanding right now (after envelope protection). SI.
struct AutopilotStatus {
  double altitude_target_msl_m{0.0};       ///< current altitude demand (WGS-84)
  double altitude_final_msl_m{0.0};        ///< where the altitude demand is heading
  double climb_rate_demand_m_s{0.0};
  double airspeed_target_tas_m_s{0.0};     ///< TAS demand after envelope limits
  /// Heading held, or the heading that makes good the course held in the present wind (NaN in
  /// roll/turn-rate holds).
  double heading_target_rad{0.0};
  /// Ground track held: a Course hold's course, or on a path (waypoint leg, turn, loiter
  /// pattern, glide circle) the course the L1 law steers to (NaN otherwise).
  double course_target_rad{0.0};
  /// What the lateral guidance holds: Heading, Course (also every path: waypoint, loiter,
  /// engine-out glide), HeadingAndCourse (a course line), Roll or TurnRate.
  HeadingCommandType heading_command_type{HeadingCommandType::Heading};
  /// What the vertical guidance holds (None in the engine-out glide).
  AltitudeCommandType altitude_command_type{AltitudeCommandType::Altitude};
  double roll_demand_rad{0.0};
  double pitch_demand_rad{0.0};
  double turn_rate_demand_rad_s{0.0};
  double elevator_cmd_norm{0.0}, aileron_cmd_norm{0.0}, rudder_cmd_norm{0.0};
  double throttle_cmd_norm{0.0};
  double min_speed_tas_m_s{0.0};  ///< stall-margin speed at the current load factor
  double max_speed_tas_m_s{0.0};
  bool bank_limited{false};       ///< roll demand clipped by the bank/load-factor limit
  bool pitch_limited{false};      ///< pitch demand clipped
  bool speed_limited{false};      ///< speed demand clipped to [min, max]
  bool underspeed{false};         ///< below the minimum speed: pitch flies speed first
  bool engine_out{false};         ///< flying the engine-out glide (VehicleConfig::engine_out)
  bool engine_out_derated{false}; ///< the glide was started by a derate (throttle at its limit)
  double glide_speed_eas_m_s{0.0};  ///< best-glide speed flown in the glide, EAS [m/s] (0: none)
  double throttle_limit_norm{1.0};  ///< throttle limit in force (set_throttle_limit) [0, 1]
};

/// A turn at a waypoint onto the next leg, as planned when it began (see "Turns" in
/// avsim/mission.hpp). SI.
struct TurnReport {
  int waypoint{0};                   ///< waypoint turned at (0: no turn flown yet)
  TurnType type{TurnType::ShortTurn};  ///< the waypoint's turn type
  bool tangent_arc{false};           ///< flown as the fly-by tangent arc (else the join path)
  double turn_angle_rad{0.0};        ///< change of ground track between the legs, [0, pi]
  double radius_m{0.0};              ///< turn radius of the reference path [m]
  double anticipation_m{0.0};        ///< distance before the waypoint where the turn began [m]
  double passage_distance_m{0.0};    ///< predicted closest distance of the path to the waypoint [m]
  double join_distance_m{0.0};       ///< the path joins the next leg this far past the waypoint [m]
  double path_length_m{0.0};         ///< length of the turn path [m]
};

/// Waypoint and loiter progress. SI.
struct NavigationStatus {
  int route_index{-1};          ///< route being flown, -1 if none
  std::string route_name;
  int from_waypoint{0};         ///< 0 = the position where the leg began
  int to_waypoint{0};           ///< waypoint being flown to (0: none)
  int next_waypoint{0};         ///< waypoint after it (0: end of route)
  int last_reached_waypoint{0};
  int waypoints_reached{0};     ///< count since the mission was loaded
  double distance_to_go_m{0.0}; ///< horizontal distance to the to-waypoint (or loiter centre)
  double cross_track_m{0.0};    ///< right of the leg/pattern positive
  bool route_finished{false};   ///< end of route reached: loitering at the last waypoint
  bool in_waypoint_action{false};  ///< a waypoint's loiter action is running
  bool in_turn{false};          ///< flying the turn path onto the leg to to_waypoint
  TurnReport turn{};            ///< the last turn begun (kept after it ends)
  // Loiter
  LoiterPattern loiter{};          ///< pattern in use (radius/length after envelope limits)
  bool loiter_captured{false};     ///< entry finished, the pattern itself is being flown
  double loiter_turns_flown{0.0};  ///< full turns of heading since capture
  double loiter_time_s{0.0};       ///< time since capture
  bool loiter_clockwise{true};     ///< direction actually flown (first circle for a figure-8)
};

/// A payload, airframe or vehicle-specific waypoint action that came due.
struct ActionEvent {
  double time_s{0.0};
  int waypoint{0};
  WaypointAction action;
};

/// Progress of a launch (Vehicle::command_launch()).
enum class LaunchPhase {
  None,        ///< no launch commanded
  GroundRoll,  ///< runway: brakes off, take-off throttle, steering on the centreline
  Rotation,    ///< runway: at the rotation speed, the nose coming up, wheels on the ground
  Catapult,    ///< on the rail, being accelerated
  ClimbOut,    ///< airborne, climbing on the extended centreline to the launch altitude
  Complete,    ///< the launch altitude reached: the next mode is flown
  Aborted,     ///< aborted before rotation (command or engine failure): braking to a stop on
               ///< the line (FlightMode::Launch), then at rest (Manual mode)
  Failed,      ///< a catapult launch that did not fly (too slow at the rail's end, or sank)
};
/// @return the enumerator name, e.g. "GroundRoll".
const char* to_string(LaunchPhase p);

/// Where and how a launch is flown. SI.
struct LaunchStatus {
  LaunchPhase phase{LaunchPhase::None};
  LaunchMethod method{LaunchMethod::Runway};
  std::string runway;                    ///< runway name (empty for a catapult)
  double start_time_s{0.0};              ///< brake release / catapult fire
  double along_track_m{0.0};             ///< distance along the runway heading from the start point
  double cross_track_m{0.0};             ///< right of the centreline positive
  double max_abs_cross_track_m{0.0};     ///< largest |cross_track_m| on the ground
  double rotation_speed_eas_m_s{0.0};    ///< in use
  double climb_speed_eas_m_s{0.0};       ///< in use
  double liftoff_distance_m{0.0};        ///< from the start point to the last wheel leaving the ground (0: not yet)
  double liftoff_time_s{0.0};            ///< time of lift-off (or leaving the rail)
  double liftoff_speed_eas_m_s{0.0};     ///< EAS at lift-off (or at the rail's end)
  int next_waypoint{0};                  ///< flown when complete (0: a Flight Director hold)
  std::string message;                   ///< why it aborted or failed (empty otherwise)
};

/// Result of the best-glide search (see estimate_best_glide()).
struct GlideEstimate {
  double speed_eas_m_s{0.0};  ///< equivalent airspeed of the best lift/drag ratio [m/s]
  double lift_to_drag{0.0};   ///< airframe L/D there (propeller drag not included) [-]
};

/// Finds the speed of the best lift/drag ratio of `model`'s aircraft at its present altitude and
/// mass by trimming copies of the model in level flight from 1.1 to 2.5 times `stall_eas_m_s` and
/// reading the aerodynamic lift and drag (forces/fwz-aero-lbs, forces/fwx-aero-lbs).
/// @param model the flight model (not changed).
/// @param stall_eas_m_s the 1-g stall speed (EAS) [m/s], > 0.
/// @return the estimate.
/// @throws avsim::Error if no speed of the range could be trimmed.
GlideEstimate estimate_best_glide(const fdm::Model& model, double stall_eas_m_s);

/// One simulated air vehicle. Thread-compatible; movable, not copyable.
class Vehicle {
 public:
  /// Builds the FDM instance, applies `initial`, trims (if config.trim_on_start), derives the
  /// gains still NaN in the config and starts in FlightDirector mode holding the present
  /// altitude, heading and true airspeed.
  /// @param aircraft the loaded aircraft (shared, not copied).
  /// @param config configuration; invalid values throw.
  /// @param initial initial conditions.
  /// @throws avsim::Error for an invalid config or a missing control property (naming it);
  ///         fdm::Error / fdm::TrimError from the flight model (trim failures name the axes).
  Vehicle(std::shared_ptr<const fdm::AircraftDefinition> aircraft, const VehicleConfig& config,
          const fdm::InitialConditions& initial);
  ~Vehicle();
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;

  /// Advances the simulation by `dt_s` (see the file comment). Non-finite or negative dt_s does
  /// nothing. Never throws.
  void step(double dt_s);

  /// @return simulation time (s).
  double time_s() const;
  /// @return the true state of the flight model.
  const fdm::ModelState& truth() const;
  /// @return the navigation solution the autopilot used at its last step.
  const NavigationSolution& navigation() const;
  /// @return the flight model (read access to every property).
  const fdm::Model& model() const;
  /// @return the flight model, for failure injection and environment (engine stop, wind).
  ///         Writes to the FCS input properties are overwritten by the autopilot unless it is in
  ///         Manual mode.
  fdm::Model& model();

  /// @return the active mode.
  FlightMode mode() const;
  /// Switches to Manual (the autopilot stops writing) or back. Switching to FlightDirector from
  /// another mode holds the present altitude, heading and speed; to Loiter starts a circular
  /// loiter about the present position; to Waypoint resumes the route (NoMission if none).
  [[nodiscard]] CommandResult command_mode(FlightMode mode);

  /// Flight Director command: switches to FlightDirector mode. Channels of type None keep their
  /// current demand (when coming from another mode, the present altitude/heading/speed).
  [[nodiscard]] CommandResult command_flight_director(const FlightDirectorCommand& command);
  /// @return the Flight Director command in force (channels merged, types never None after the
  ///         first command: the initial hold is Altitude/Heading/TrueAirspeed).
  const FlightDirectorCommand& flight_director_command() const;

  /// Loads a mission (replacing any other); does not change mode.
  /// @return Invalid (with nothing changed) if mission.validate() fails.
  [[nodiscard]] CommandResult set_mission(const Mission& mission);
  /// @return the loaded mission.
  const Mission& mission() const;
  /// @return the message of the last command that was refused as Invalid (empty if none).
  const std::string& last_command_error() const;
  /// Flies to waypoint `number` in Waypoint mode, switching to the route that holds it; the leg
  /// starts at the present position.
  [[nodiscard]] CommandResult command_waypoint(int number);

  /// Loiter mode with `pattern`. Hover is Unsupported for fixed-wing; a radius below the minimum
  /// turn radius is raised to it (LimitedByEnvelope).
  [[nodiscard]] CommandResult command_loiter(const LoiterPattern& pattern);

  /// Launches the vehicle (LaunchOptions, effective_config().launch): a runway take-off from the
  /// present position along `runway`'s heading and centreline (the vehicle is expected lined up
  /// near its threshold), or, with LaunchMethod::Catapult, a catapult launch along the present
  /// heading (`runway` unused, may be null). Switches to FlightMode::Launch; when the launch
  /// altitude is reached it flies waypoint `next_waypoint` (Waypoint mode, > 0) or holds the
  /// altitude, the runway heading and the climb speed (Flight Director).
  /// @return Accepted; Invalid (last_command_error() says why) when no engine runs, the vehicle
  ///         is not at rest on the ground, it is more than half the runway width off the
  ///         centreline or beyond the runway's first half, the runway is missing (runway take-off)
  ///         or invalid; UnknownWaypoint when next_waypoint is not in the mission.
  [[nodiscard]] CommandResult command_launch(const Runway* runway, int next_waypoint = 0);
  /// Aborts a launch before rotation: throttle closed, full brakes, the nose wheel and rudder
  /// holding the line until the vehicle stops, then Manual mode; LaunchPhase::Aborted.
  /// @return Accepted; Invalid when no launch is in a phase that can be aborted (after
  ///         rotation the take-off is continued).
  [[nodiscard]] CommandResult abort_launch();
  /// @return the launch progress (phase None before any launch).
  const LaunchStatus& launch_status() const;
  /// Sets the wheel brakes (fcs/left-, right- and center-brake-cmd-norm where the aircraft has
  /// them) to `norm`, clamped to [0, 1]; a launch releases them. Non-finite values are ignored.
  void set_brakes(double norm);
  /// Lands on `runway` (Landing mode, avsim/recovery.hpp): approach, glide path, flare,
  /// touchdown near the aim point, rollout on the centreline braking to a stop, as
  /// VehicleConfig::recovery sets them. The runway's elevation should be the flight model's
  /// ground (the initial conditions' terrain elevation), where its wheels touch.
  /// @return Invalid (naming the runway slot, nothing changed) for an invalid runway, a runway
  ///         more than 50 km away, or when on the ground; Unsupported for an aircraft without
  ///         landing gear.
  [[nodiscard]] CommandResult command_landing(const Runway& runway);
  /// Wave-off: the landing goes around (then re-enters the approach, see RecoveryOptions).
  /// @return Invalid when not in Landing mode or once the wheels are down (the landing is
  ///         committed).
  [[nodiscard]] CommandResult command_wave_off();
  /// @return the progress of the landing (phase None when none is flown).
  const RecoveryStatus& recovery_status() const;
  /// @return the runway of the last landing commanded (a default Runway before any).
  const Runway& recovery_runway() const;
  /// @return the CG height above the lowest landing-gear contact point [m] (0 without gear).
  double gear_height_m() const;

  /// @return the autopilot's present demands.
  const AutopilotStatus& autopilot_status() const;
  /// @return waypoint/loiter progress.
  const NavigationStatus& navigation_status() const;
  /// @return and clears the payload/airframe/vehicle-specific actions that came due.
  std::vector<ActionEvent> take_action_events();

  /// Installs a navigation filter (see NavigationFilter); an empty function restores the truth.
  void set_navigation_filter(NavigationFilter filter);

  /// Smallest turn radius the autopilot flies at a true airspeed: (V + W)^2 / (g tan(0.8 phi))
  /// with W the present wind speed and phi the bank limit (the smaller of max_bank_rad and
  /// acos(1 / max_load_factor)); the 20 % bank margin leaves authority for guidance.
  /// @param tas_m_s true airspeed [m/s].
  /// @return radius [m].
  double minimum_turn_radius_m(double tas_m_s) const;

  /// Limits the throttle of every engine to `max_norm` (an engine derate / throttle-limit
  /// failure): the autopilot never commands more, and before each FDM step a larger value in the
  /// throttle command properties (e.g. written by a user in Manual mode) is cut to it, so the
  /// flight model's engines never get more. 1 removes the limit. Non-finite values are ignored,
  /// others are clamped to [0, 1].
  /// @param max_norm normalised throttle limit [0, 1].
  void set_throttle_limit(double max_norm);
  /// @return the throttle limit in force [0, 1].
  double throttle_limit() const;
  /// Puts the vehicle at another place without restarting it (a harness's `move`): its clock,
  /// mode, mission, autopilot, engines and failures are kept, and so are its attitude relative to
  /// the local level (heading `psi_rad` instead, if given), its velocity relative to the Earth and
  /// its body rates (fdm::Model::reposition). The navigation solution follows at once.
  /// @throws avsim::Error for a non-finite or out-of-range value (the vehicle is then unchanged).
  void reposition(double latitude_rad, double longitude_rad, double altitude_msl_m,
                  std::optional<double> psi_rad = std::nullopt);
  /// @return true while the engine-out glide is flown (see EngineOutOptions).
  bool engine_out_active() const;
  /// @return the best-glide speed (EAS) [m/s]: the configured one, or the derived one once a
  ///         glide has started; NaN before that when it is to be derived.
  double best_glide_speed_eas_m_s() const;

  /// @return the configuration in use, every derived value filled in.
  const VehicleConfig& effective_config() const;
  /// @return the trim speed (TAS) at construction [m/s].
  double trim_airspeed_m_s() const;
  /// @return the 1-g stall speed in use, EAS [m/s].
  double stall_speed_eas_m_s() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace avsim
