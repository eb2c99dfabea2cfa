/// @file
/// avsim::World: many simulated vehicles on one fixed-step clock, run as fast as possible
/// (batch) or paced to real time with a speed factor.
///
/// A SimulatedVehicle is a Vehicle (flight model + autopilot) plus what a real UAV adds around
/// it: subsystem health, failure injection, GPS/INS and air-data sensors (the autopilot flies on
/// them), engine/energy/lights/flight-termination state, and the reactions a UAV has: an engine
/// failure makes it glide at its best-glide speed towards home; a link loss makes it fly home and
/// circle there (when link_loss_action is ReturnHome), resuming its mission when the link returns.
///
/// Determinism: each vehicle's randomness (turbulence, sensor noise, random failures) is seeded
/// from the world seed and the vehicle's id only (derive_seed()), never from the order of
/// stepping or from the wall clock; vehicles do not interact. So a vehicle flies bit-identically
/// whether the world is run in batch or paced, and whether it flies alone or with 49 others.
/// (A payload tracking another vehicle (TargetSlaved) reads that vehicle's truth as it is when
/// the tracking vehicle steps: a vehicle earlier in the list has already moved. This changes
/// only the payload's state, never a flight.)
///
/// Other players (add_player(), avsim/players.hpp: ground vehicles, stationary targets,
/// scripted aircraft) are stepped first in each world step; payloads track them and vehicles
/// by id (targets()).
///
/// Performance: vehicles are held by unique_ptr in one vector and stepped in order; a step
/// allocates nothing (unless a failure event or waypoint action comes due).
///
/// Example:
/// @code
///   avsim::World world({.seed = 42});
///   avsim::VehicleSetup s;
///   s.id = "uav-1";
///   s.aircraft = fdm::AircraftDefinition::load("data", "tactical_uav");
///   s.config = avsim::load_vehicle_config("data/vehicles/tactical_uav.json");
///   s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
///   s.failures.push_back(avsim::scheduled(avsim::FailureKind::EngineStop, 120.0));
///   world.add_vehicle(s);
///   world.run_batch(600.0);
///   double h_m = world.vehicle(0).vehicle().truth().altitude_msl_m;
/// @endcode
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "avsim/commands.hpp"
#include "avsim/failures.hpp"
#include "avsim/loiter.hpp"
#include "avsim/mission.hpp"
#include "avsim/payload.hpp"
#include "avsim/players.hpp"
#include "avsim/sensors.hpp"
#include "avsim/subsystems.hpp"
#include "avsim/terrain.hpp"
#include "avsim/vehicle.hpp"
#include "avsim/vehicle_config.hpp"
#include "fdm/model.hpp"

namespace avsim {

/// What a vehicle does when its command link is lost.
enum class LinkLossAction {
  Continue,    ///< carry on with the present mode
  ReturnHome,  ///< fly to the home position and circle there until the link returns
};
/// @return the enumerator name, e.g. "ReturnHome".
const char* to_string(LinkLossAction a);

/// Everything that defines one vehicle of a world. Slots:
/// | name                      | type                 | unit | default    | meaning              |
/// |---------------------------|----------------------|------|------------|----------------------|
/// | id                        | string               | -    | ""         | unique, not empty; seeds the vehicle's randomness |
/// | aircraft                  | AircraftDefinition   | -    | null       | required             |
/// | config                    | VehicleConfig        | -    | defaults   | config.fdm.seed is replaced by a derived seed |
/// | initial                   | InitialConditions    | -    | -          | where and how it starts |
/// | mission                   | optional<Mission>    | -    | none       | loaded at start      |
/// | start_waypoint            | int                  | -    | 0          | > 0: fly from this waypoint; 0: the first of the first route (if a mission) |
/// | loiter                    | optional<LoiterPattern> | - | none       | start in this loiter (if no mission) |
/// | flight_director           | optional<FlightDirectorCommand> | - | none | start with this command (if neither) |
/// | failures                  | FailureSchedule      | -    | none       | the failure timeline |
/// | random_failures           | RandomFailureOptions | -    | rate 0     | random failures      |
/// | sensors                   | SensorOptions        | -    | defaults   | noise and bias       |
/// | link_loss_action          | LinkLossAction       | -    | ReturnHome |                      |
/// | glide_on_engine_failure   | bool                 | -    | true       | fly the best-glide descent when the engine fails (see below) |
/// | best_glide_speed_eas_m_s  | double               | m/s  | NaN        | NaN: derived from the airframe (speed of the best lift/drag ratio, found by trimming a copy of the flight model) |
/// | home_latitude_rad, home_longitude_rad | double   | rad  | NaN        | NaN: the initial position |
/// | battery_capacity_wh       | double               | Wh   | 0          | > 0: model a battery feeding the engine power (electric aircraft) |
/// | battery_efficiency        | double               | -    | 0.8        | (0, 1]: shaft power / battery power |
/// | parked                    | bool                 | -    | false      | start on the ground (see below) |
/// | power_up_s                | double               | s    | 5          | [0, 600]: parked, the systems start this long (VehiclePhase::PowerUp) |
/// | terrain                   | shared_ptr<const Terrain> | - | null      | ground elevation (avsim/terrain.hpp): the AGL altitude of the navigation solution and the ground-contact check; null: the flight model's flat ground at the initial conditions' terrain elevation |
/// | idle_throttle             | double               | -    | 0.2        | [0, 1]: parked, the throttle setting (ground idle: the default UAV's piston engine stalls below ~0.2) |
///
/// Parked start: the vehicle sits where `initial` puts it (on the ground: altitude_agl_m about
/// the gear height, no speed; config.trim_on_start is switched off), engines stopped, throttle
/// at idle_throttle, the brakes set (fcs/left-, right- and center-brake-cmd-norm where the aircraft has
/// them) and the autopilot disengaged (Manual mode): it reports PowerUp, then PreStart, and
/// PreLaunch once an engine runs (e.g. started through the VSM, #45). Ground contact is a crash
/// only after the vehicle has been airborne (above 3 m). Take-off is not modelled yet.
///
/// Engine-out glide: flown by the Vehicle itself (VehicleConfig::engine_out, EngineOutOptions):
/// pitch holds the best-glide speed, no throttle, any sink rate (the envelope's max_sink_rate_m_s
/// does not apply), towards the contingency waypoint B of the waypoint being flown, else towards
/// config.engine_out's target point, else home (home_latitude_rad/longitude_rad, or the initial
/// position), circling over it. glide_on_engine_failure = false switches it off,
/// best_glide_speed_eas_m_s (when given) and the home position (when config.engine_out has no
/// target) are passed on to the config.
///
/// Link loss with ReturnHome: in Waypoint mode, when the waypoint being flown names a contingency
/// waypoint A, the vehicle flies the route from A (the link-loss route); otherwise it flies to
/// home and circles there. When the link returns it resumes the mode it had (a route: the
/// waypoint it was flying to when the link was lost).
struct VehicleSetup {
  std::string id;
  std::shared_ptr<const fdm::AircraftDefinition> aircraft;
  VehicleConfig config{};
  fdm::InitialConditions initial{};
  std::optional<Mission> mission;
  int start_waypoint{0};
  std::optional<LoiterPattern> loiter;
  std::optional<FlightDirectorCommand> flight_director;
  FailureSchedule failures;
  RandomFailureOptions random_failures{};
  SensorOptions sensors{};
  LinkLossAction link_loss_action{LinkLossAction::ReturnHome};
  bool glide_on_engine_failure{true};
  double best_glide_speed_eas_m_s{std::numeric_limits<double>::quiet_NaN()};
  double home_latitude_rad{std::numeric_limits<double>::quiet_NaN()};
  double home_longitude_rad{std::numeric_limits<double>::quiet_NaN()};
  double battery_capacity_wh{0.0};
  double battery_efficiency{0.8};
  std::shared_ptr<const Terrain> terrain;
  bool parked{false};
  double power_up_s{5.0};
  double idle_throttle{0.2};

  /// @return empty when valid, else a message naming the vehicle and slot.
  [[nodiscard]] std::string validate() const;
};

// GlideEstimate and estimate_best_glide() are declared in avsim/vehicle.hpp (included above).

/// @return a 64-bit seed derived from `world_seed`, the vehicle id and a stream number (0
///         turbulence, 1 sensors, 2 random failures), by FNV-1a on the id and SplitMix64 mixing.
std::uint64_t derive_seed(std::uint64_t world_seed, std::string_view id, std::uint64_t stream);

/// One vehicle of a World. Not copyable or movable (the sensor model is bound to the vehicle's
/// navigation filter by address); the World owns it through a unique_ptr.
class SimulatedVehicle {
 public:
  /// Builds the vehicle, its sensors and failure injector.
  /// @param setup the definition; validated.
  /// @param world_seed the world's seed (see derive_seed()).
  /// @throws avsim::Error naming the vehicle id and slot; errors of Vehicle's constructor.
  SimulatedVehicle(const VehicleSetup& setup, std::uint64_t world_seed);
  ~SimulatedVehicle();
  SimulatedVehicle(const SimulatedVehicle&) = delete;
  SimulatedVehicle& operator=(const SimulatedVehicle&) = delete;
  SimulatedVehicle(SimulatedVehicle&&) = delete;
  SimulatedVehicle& operator=(SimulatedVehicle&&) = delete;

  /// Advances by `dt_s`: applies the failure events due, steps the vehicle, updates energy and
  /// health. Once the vehicle reaches the terrain it is no longer stepped. Never throws.
  void step(double dt_s);

  /// @return the vehicle id.
  const std::string& id() const { return setup_.id; }
  /// @return the flown vehicle (truth(), navigation() = the sensed solution, model()).
  Vehicle& vehicle() { return vehicle_; }
  const Vehicle& vehicle() const { return vehicle_; }
  /// @return the sensor model.
  const SensorModel& sensors() const { return sensors_; }
  /// @return subsystem health.
  const SubsystemHealthTable& health() const { return health_; }
  /// @return engine, energy, lights and termination state.
  const VehicleSystemsState& systems() const { return systems_; }
  /// @return the failure events applied so far, in order.
  const std::vector<FailureEvent>& failure_log() const { return failure_log_; }
  /// @return the setup the vehicle was built from.
  const VehicleSetup& setup() const { return setup_; }
  /// @return the best-glide speed in use (EAS) [m/s]; NaN until the engine fails if derived.
  double best_glide_speed_eas_m_s() const { return vehicle_.best_glide_speed_eas_m_s(); }

  /// Applies a failure now (begins it), as if scheduled at the present time.
  /// @throws avsim::Error if `failure` is invalid.
  void inject(const ScheduledFailure& failure);
  /// Ends failures of `kind` now (recoverable kinds only; others are ignored).
  void recover(FailureKind kind);

  /// Arms the flight termination system.
  void arm_termination();
  /// Disarms it (refused once executed).
  [[nodiscard]] CommandResult disarm_termination();
  /// Terminates the flight: engine stopped, autopilot to Manual, controls to the termination
  /// setting (full nose-up elevator, full right aileron and rudder). Needs Armed first.
  /// @return Accepted, or Invalid when not armed.
  [[nodiscard]] CommandResult execute_termination();
  /// Sets the exterior lights (ignored, all off, while the electrical system has failed).
  void set_lights(const LightsState& lights);

  /// Commands a payload (config.payloads, avsim/payload.hpp): applied whole or refused whole
  /// (a station without a payload, pointing outside the field of regard, an unknown target...),
  /// refusals counted in payloads(). Refused (NotAvailable) while the electrical system or the
  /// Payload subsystem has failed. TargetSlaved without a target_id but with a point
  /// (latitude_rad/longitude_rad) tracks the player or vehicle nearest to it within 500 m.
  /// @return Accepted or why not.
  [[nodiscard]] PayloadCommandResult command_payload(const PayloadCommand& command);
  /// @return the payloads and their state (stepped after the vehicle, each step). Payload
  ///         waypoint actions that carry a PayloadCommand are given to them when the waypoint is
  ///         reached.
  const PayloadSet& payloads() const { return payloads_; }
  /// Sets what TargetSlaved pointing looks targets up in (a World sets itself: its players and
  /// vehicles). Null: no targets. The source must outlive the vehicle or be reset.
  void set_target_source(const TargetSource* targets) { targets_ = targets; }
  /// @return the target lookup in use (null: none).
  const TargetSource* target_source() const { return targets_; }

 private:
  void apply(const FailureEvent& e);
  void start_return_home();
  void end_return_home();
  void update_systems(double dt_s);
  void park();
  void step_payloads(double dt_s);

  VehicleSetup setup_;
  Vehicle vehicle_;
  SensorModel sensors_;
  FailureInjector injector_;
  SubsystemHealthTable health_;
  VehicleSystemsState systems_;
  std::vector<FailureEvent> events_;       // scratch, reused
  std::vector<FailureEvent> failure_log_;
  double home_lat_rad_{0.0}, home_lon_rad_{0.0};
  int resume_waypoint_{0};  // waypoint to resume after a link loss flown on contingency A
  int link_loss_count_{0};
  int gps_loss_count_{0};
  int air_data_loss_count_{0};
  int ins_failure_count_{0};
  FlightMode mode_before_link_loss_{FlightMode::FlightDirector};
  LoiterPattern loiter_before_link_loss_{};
  FlightDirectorCommand fd_before_link_loss_{};
  double next_health_update_s_{0.0};
  fdm::PropertyIndex p_fuel_lbs_{fdm::kNoProperty};
  std::vector<fdm::PropertyIndex> p_power_hp_;
  std::vector<fdm::PropertyIndex> p_running_;
  std::vector<fdm::PropertyIndex> p_magneto_cmd_;
  std::vector<fdm::PropertyIndex> p_fuel_flow_pps_;
  bool airborne_{true};  // has been airborne (a parked start: not until it climbs above 3 m)
  PayloadSet payloads_;
  const TargetSource* targets_{nullptr};
  int waypoints_reached_seen_{0};  // payload actions: the navigation counter last looked at
};

/// Options of a World. Slots:
/// | name            | type     | unit | default | valid                                   |
/// |-----------------|----------|------|---------|-----------------------------------------|
/// | seed            | uint64   | -    | 1       | any                                     |
/// | step_s          | double   | s    | 0.02    | (0, 1]: the world clock step            |
/// | wind_from_rad   | double   | rad  | 0       | finite: direction the steady wind blows from (true) |
/// | wind_speed_m_s  | double   | m/s  | 0       | [0, 100]                                |
/// | turbulence      | optional<fdm::TurbulenceSeverity> | - | none | Dryden turbulence (fdm/wind.hpp) when set and not None |
struct WorldOptions {
  std::uint64_t seed{1};
  double step_s{0.02};
  double wind_from_rad{0.0};
  double wind_speed_m_s{0.0};
  std::optional<fdm::TurbulenceSeverity> turbulence;

  /// @return empty when valid, else a message naming the slot and value.
  [[nodiscard]] std::string validate() const;
};

/// Many vehicles on one clock. Thread-compatible.
class World {
 public:
  /// @throws avsim::Error for invalid options.
  explicit World(const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Adds a vehicle (at the world's present time its own clock starts at 0; add vehicles before
  /// running for a common clock). The world's wind is applied to it.
  /// @return its index.
  /// @throws avsim::Error for an invalid setup or an id already in use.
  std::size_t add_vehicle(const VehicleSetup& setup);

  /// Removes vehicle `index`; the vehicles after it move down one index (their ids stay). The
  /// others fly on unchanged (vehicles do not interact, so removal does not alter their runs).
  /// @throws avsim::Error if index >= size() (nothing is changed).
  void remove_vehicle(std::size_t index);
  /// Removes the vehicle called `id`.
  /// @return false (and nothing changed) when no vehicle has that id.
  bool remove_vehicle(std::string_view id);

  /// One clock step: every vehicle in order. Never throws.
  void step();
  /// Steps until time_s() >= end_s, as fast as possible.
  void run_batch(double end_s);
  /// Steps until time_s() >= end_s, paced so simulated time advances `speed_factor` times as
  /// fast as the wall clock (1: real time); when the computer is too slow it runs behind (the
  /// results are the same). `after_step`, if given, runs after every step (e.g. to record).
  /// @throws avsim::Error if speed_factor is not finite and > 0.
  void run_paced(double end_s, double speed_factor,
                 const std::function<void(const World&)>& after_step = {});

  /// @return simulated time [s].
  double time_s() const { return static_cast<double>(steps_) * options_.step_s; }
  /// @return the number of steps taken.
  std::uint64_t step_count() const { return steps_; }
  /// @return the number of vehicles.
  std::size_t size() const { return vehicles_.size(); }
  /// @return vehicle `i` (i < size()).
  SimulatedVehicle& vehicle(std::size_t i) { return *vehicles_[i]; }
  const SimulatedVehicle& vehicle(std::size_t i) const { return *vehicles_[i]; }
  /// @return the vehicle with `id`, or nullptr.
  SimulatedVehicle* find(std::string_view id);
  /// @return the options.
  const WorldOptions& options() const { return options_; }

  /// Adds another player (avsim/players.hpp; stepped before the vehicles, each step). Ground
  /// players drive on the terrain set with set_player_terrain().
  /// @return its index in players().
  /// @throws avsim::Error for an invalid setup or an id already used by a player or a vehicle.
  std::size_t add_player(const PlayerSetup& setup);
  /// Removes the player called `id`. @return false when there is none.
  bool remove_player(std::string_view id);
  /// @return the players.
  const PlayerSet& players() const;
  /// Sets the terrain ground players drive on (null: their route altitudes).
  void set_player_terrain(std::shared_ptr<const Terrain> terrain);
  /// @return the target lookup the vehicles' payloads use: players, then vehicles (their truth),
  ///         by id. Valid while the world exists (it moves with the world).
  const TargetSource& targets() const;

 private:
  struct Directory;
  WorldOptions options_;
  std::unique_ptr<Directory> directory_;  // players + vehicle lookup: a stable address
  std::vector<std::unique_ptr<SimulatedVehicle>> vehicles_;
  std::uint64_t steps_{0};
};

}  // namespace avsim
