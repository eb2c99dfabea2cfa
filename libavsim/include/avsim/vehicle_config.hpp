/// @file
/// Configuration of a Vehicle: autopilot gains, flight envelope, rates, control properties; and
/// the vehicle data file (data/vehicles/<name>.json) that fills it.
///
/// Every gain and limit defaults to NaN or a documented value. NaN means "derive it from the
/// airframe": when the Vehicle is built it measures the trimmed aircraft (mass, wing area, trim
/// speed, and the angular acceleration one FDM step of each control surface produces on a copy
/// of the model, and the thrust change per throttle) and computes the gain from that, so a new
/// aircraft flies without tuning. Vehicle::effective_config() returns the values in use.
///
/// Vehicle data file (JSON). Every key is optional; unknown keys are an error naming the key and
/// the file. Layout and slots:
/// @code
/// {
///   "aircraft": "tactical_uav",          // string: aircraft under data/aircraft/ (informative)
///   "autopilot_rate_hz": 50,             // Hz, (0, fdm rate]
///   "fdm_rate_hz": 120,                  // Hz, [20, 1000]
///   "envelope": {                        // EnvelopeLimits, SI: see the struct's slot table
///     "max_bank_deg": 35, "max_pitch_deg": 20, "min_pitch_deg": -20, "max_load_factor": 2.5,
///     "stall_speed_eas_m_s": null, "cl_max": 1.3, "stall_margin": 1.2,
///     "max_speed_eas_m_s": null, "max_roll_rate_deg_s": 45, "max_climb_rate_m_s": null,
///     "max_sink_rate_m_s": 4.0 },
///   "gains": { ... AutopilotGains slot names, SI, null = derive ... },
///   "navigation": { "acceptance_radius_m": 0, "default_loiter_radius_m": 0 },
///   "engine_out": { "enabled": true, "best_glide_speed_eas_m_s": null, "steer_to_target": true,
///                   "target_latitude_deg": null, "target_longitude_deg": null,
///                   "circle_radius_m": 0, "use_contingency_waypoint": true,
///                   "detect_derate": true, "derate_detection_s": 10,
///                   "derate_energy_rate_m_s": 0.5 },
///   "payloads": [                        // EO/IR gimbals, GimbalConfig slots (avsim/payload.hpp)
///     { "station": 1, "name": "EO/IR", "mount_body_m": [0.5, 0, 0.3],
///       "mount_roll_deg": 0, "mount_pitch_deg": 0, "mount_yaw_deg": 0,
///       "azimuth_deg": [-180, 180], "elevation_deg": [-90, 10],
///       "max_rate_deg_s": 60, "max_acceleration_deg_s2": 120, "servo_gain_1_s": 8,
///       "stow_deg": [0, 0], "cage_deg": [0, -45], "initial_mode": "standby", "initialise_s": 2,
///       "eo": { "hfov_deg": [1, 30], "aspect": 0.75, "zoom_time_s": 3, "image_px": [1280, 720] },
///       "ir": { "hfov_deg": [2, 24], "aspect": 0.8, "zoom_time_s": 3, "image_px": [640, 512] },
///       "rangefinder": true, "rangefinder_m": [20, 10000], "max_image_range_m": 30000,
///       "mask": [ { "azimuth_deg": [-10, 10], "elevation_deg": [-30, -20] } ] } ]
///   // "eo": null or "ir": null: no such camera
/// }
/// @endcode
/// Angles in the file are in degrees where the key ends in _deg (converted once, at load).
///
/// Example:
/// @code
///   avsim::VehicleConfig cfg = avsim::load_vehicle_config("data/vehicles/tactical_uav.json");
///   cfg.autopilot_rate_hz = 100.0;
/// @endcode
#pragma once

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include <vector>

#include "avsim/payload.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"

namespace avsim {

/// Any libavsim load, configuration or usage error; the message names what and where.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

inline constexpr double kDerive = std::numeric_limits<double>::quiet_NaN();  ///< "derive it"

/// Flight envelope protected by the autopilot. Slots:
/// | name                 | type   | unit  | default | meaning                                     |
/// |----------------------|--------|-------|---------|---------------------------------------------|
/// | max_bank_rad         | double | rad   | 35 deg  | bank limit (also limited by max_load_factor) |
/// | max_pitch_rad        | double | rad   | 20 deg  | nose-up pitch limit                         |
/// | min_pitch_rad        | double | rad   | -20 deg | nose-down pitch limit                       |
/// | max_load_factor      | double | g     | 2.5     | normal load factor limit (> 1)              |
/// | stall_speed_eas_m_s  | double | m/s   | NaN     | 1-g stall speed, EAS; NaN: from cl_max, mass, wing area |
/// | cl_max               | double | -     | 1.3     | used only to derive the stall speed         |
/// | stall_margin         | double | -     | 1.2     | minimum speed = margin * stall speed * sqrt(n) |
/// | max_speed_eas_m_s    | double | m/s   | NaN     | NaN: 1.6 * the trim speed (EAS)             |
/// | max_roll_rate_rad_s  | double | rad/s | 45 deg/s| roll-rate limit of the roll loop            |
/// | max_climb_rate_m_s   | double | m/s   | NaN     | NaN: half the climb rate at full throttle   |
/// | max_sink_rate_m_s    | double | m/s   | 4       | sink-rate limit of the energy controller (not applied in the engine-out glide) |
struct EnvelopeLimits {
  double max_bank_rad{35.0 * fdm::units::kDegToRad};
  double max_pitch_rad{20.0 * fdm::units::kDegToRad};
  double min_pitch_rad{-20.0 * fdm::units::kDegToRad};
  double max_load_factor{2.5};
  double stall_speed_eas_m_s{kDerive};
  double cl_max{1.3};
  double stall_margin{1.2};
  double max_speed_eas_m_s{kDerive};
  double max_roll_rate_rad_s{45.0 * fdm::units::kDegToRad};
  double max_climb_rate_m_s{kDerive};
  double max_sink_rate_m_s{4.0};
};

/// Autopilot gains. NaN = derived from the airframe (see the file comment). Slots (all double):
/// | name                        | unit            | default | meaning                           |
/// |-----------------------------|-----------------|---------|-----------------------------------|
/// | roll_angle_gain_1_s         | 1/s             | 3.0     | roll error -> roll-rate demand    |
/// | roll_rate_gain_s            | 1/(rad/s)       | NaN     | roll-rate error -> aileron (norm); derived: 7 rad/s divided by the roll acceleration of a unit aileron command (measured) |
/// | roll_integral_gain          | 1/(rad s)       | NaN     | roll error integral -> aileron; derived 0.3 * roll_rate_gain_s |
/// | pitch_angle_gain_1_s        | 1/s             | 2.5     | pitch error -> pitch-rate demand  |
/// | pitch_rate_gain_s           | 1/(rad/s)       | NaN     | pitch-rate error -> elevator; derived: 5 rad/s over the measured pitch acceleration per unit elevator |
/// | pitch_integral_gain         | 1/(rad s)       | NaN     | pitch error integral -> elevator; derived 0.5 * pitch_rate_gain_s |
/// | yaw_rate_gain_s             | 1/(rad/s)       | NaN     | yaw-rate error (against the coordinated-turn rate) -> rudder; derived: 2 rad/s over the measured yaw acceleration per unit rudder |
/// | sideslip_gain               | 1/rad           | NaN     | sideslip -> rudder; derived 0.5 * yaw_rate_gain_s |
/// | altitude_gain_1_s           | 1/s             | 0.12    | altitude error -> climb-rate demand |
/// | speed_gain_1_s              | 1/s             | 0.25    | speed error -> acceleration demand  |
/// | throttle_energy_gain_s_m    | 1/(m/s)         | NaN     | total-energy-rate demand and error -> throttle; derived: 1 over the measured energy rate (thrust change x V / (m g)) per unit throttle |
/// | throttle_integral_gain_1_m  | 1/m             | NaN     | integral of the energy-rate error -> throttle; derived 0.15 * throttle_energy_gain_s_m |
/// | pitch_energy_gain           | -               | 1.0     | energy-balance rate error -> pitch (divided by V) |
/// | pitch_energy_integral_1_s   | 1/s             | 0.15    | integral of it                    |
/// | heading_gain_1_s            | 1/s             | 0.35    | heading/course error -> turn-rate demand |
/// | l1_period_s                 | s               | 18      | L1 guidance period (L1 = period * damping * V / pi) |
/// | l1_damping                  | -               | 0.75    | L1 guidance damping               |
/// | gain_reference_qbar_pa      | Pa              | NaN     | dynamic pressure at which the surface gains hold (they scale with qref / q, limited to 0.25..4); derived: the trim value |
/// The sign of each surface's effect is measured too (JSBSim's convention: a positive aileron
/// command rolls right, a positive elevator command pitches nose down, a positive rudder command
/// yaws nose left); an aircraft wired the other way is flown with the measured sign and a
/// warning is logged.
struct AutopilotGains {
  double roll_angle_gain_1_s{3.0};
  double roll_rate_gain_s{kDerive};
  double roll_integral_gain{kDerive};
  double pitch_angle_gain_1_s{2.5};
  double pitch_rate_gain_s{kDerive};
  double pitch_integral_gain{kDerive};
  double yaw_rate_gain_s{kDerive};
  double sideslip_gain{kDerive};
  double altitude_gain_1_s{0.12};
  double speed_gain_1_s{0.25};
  double throttle_energy_gain_s_m{kDerive};
  double throttle_integral_gain_1_m{kDerive};
  double pitch_energy_gain{1.0};
  double pitch_energy_integral_1_s{0.15};
  double heading_gain_1_s{0.35};
  double l1_period_s{18.0};
  double l1_damping{0.75};
  double gain_reference_qbar_pa{kDerive};
};

/// Engine-out behaviour of the autopilot (Vehicle). When no engine is running any more
/// (propulsion/engine[i]/running = 0 for every engine), or when the engines at full available
/// throttle cannot hold level flight (derated: the total energy falls faster than
/// derate_energy_rate_m_s for derate_detection_s while at or below the trim speed, wings within
/// 15 deg of level), the Vehicle flies an engine-out glide: pitch holds the best-glide speed
/// (elevator), the throttle is 0 (all engines stopped) or the available maximum (derated), and the
/// descent is whatever the glide gives (envelope.max_sink_rate_m_s does not apply; the pitch,
/// bank and speed limits still do). Laterally it flies, in this order of preference: the
/// contingency waypoint B of the waypoint being flown (Waypoint mode, use_contingency_waypoint),
/// else towards the target point (steer_to_target) and circles over it, else it keeps the
/// present lateral mode. mode() is not changed by the glide; while it steers to the target the
/// mode's route or pattern progress (NavigationStatus) stays as it was when the glide began. A
/// lateral command given while gliding (Flight Director heading, waypoint, loiter) is flown; the
/// glide keeps the speed. AutopilotStatus::engine_out reports the glide. The glide ends when an engine runs again (or, after
/// a derate, when the vehicle climbs at best-glide speed for derate_detection_s).
/// Slots:
/// | name                     | type   | unit | default | meaning                               |
/// |--------------------------|--------|------|---------|---------------------------------------|
/// | enabled                  | bool   | -    | true    | false: no engine-out reaction         |
/// | best_glide_speed_eas_m_s | double | m/s  | NaN     | NaN: derived when the glide starts (speed of the best lift/drag ratio, estimate_best_glide()) |
/// | steer_to_target          | bool   | -    | true    | fly to the target point and circle there |
/// | target_latitude_rad      | double | rad  | NaN     | target point (the contingency point); NaN: the initial position (home) |
/// | target_longitude_rad     | double | rad  | NaN     | given together with target_latitude_rad |
/// | circle_radius_m          | double | m    | 0       | >= 0; 0: the default loiter radius    |
/// | use_contingency_waypoint | bool   | -    | true    | in Waypoint mode fly to contingency_waypoint_b |
/// | detect_derate            | bool   | -    | true    | also glide when derated below level flight |
/// | derate_detection_s       | double | s    | 10      | [1, 600]                              |
/// | derate_energy_rate_m_s   | double | m/s  | 0.5     | (0, 20]: total-energy loss rate (height + V^2/2g per second) at full throttle that means "derated" |
struct EngineOutOptions {
  bool enabled{true};
  double best_glide_speed_eas_m_s{kDerive};
  bool steer_to_target{true};
  double target_latitude_rad{kDerive};
  double target_longitude_rad{kDerive};
  double circle_radius_m{0.0};
  bool use_contingency_waypoint{true};
  bool detect_derate{true};
  double derate_detection_s{10.0};
  double derate_energy_rate_m_s{0.5};
};

/// Names of the FCS input properties the autopilot writes (JSBSim names; normalised commands).
struct ControlProperties {
  std::string elevator{"fcs/elevator-cmd-norm"};
  std::string aileron{"fcs/aileron-cmd-norm"};
  std::string rudder{"fcs/rudder-cmd-norm"};
  std::string throttle{"fcs/throttle-cmd-norm"};  ///< engine 0; others get "[i]" appended
  std::string mixture{"fcs/mixture-cmd-norm"};    ///< engine 0; others get "[i]" appended
  std::string pitch_trim{"fcs/pitch-trim-cmd-norm"};
};

/// Everything that configures a Vehicle. Plain struct with defaults; see validate().
/// | name                     | type            | unit | default      | valid               |
/// |--------------------------|-----------------|------|--------------|---------------------|
/// | name                     | string          | -    | "vehicle"    | any                 |
/// | fdm                      | ModelOptions    | -    | dt 1/120 s   | fdm validate()      |
/// | autopilot_rate_hz        | double          | Hz   | 50           | (0, 1/fdm.dt_s]     |
/// | autopilot_engaged        | bool            | -    | true         | false: the autopilot writes nothing (the aircraft's own XML autopilot, or the user, flies) |
/// | trim_on_start            | bool            | -    | true         | trim at construction|
/// | trim_mode                | fdm::TrimMode   | -    | Longitudinal | any but Ground      |
/// | set_mixture_rich         | bool            | -    | true         | write mixture 1 before trimming |
/// | envelope                 | EnvelopeLimits  | -    | see there    |                     |
/// | gains                    | AutopilotGains  | -    | see there    |                     |
/// | controls                 | ControlProperties | -  | JSBSim names | must exist in the aircraft |
/// | acceptance_radius_m      | double          | m    | 0            | >= 0; 0: derived (the turn radius / 3, at least 30 m) |
/// | default_loiter_radius_m  | double          | m    | 0            | >= 0; 0: 1.3 * the minimum turn radius |
/// | fixed_wing               | bool            | -    | true         | false allows Hover (not implemented: still Unsupported) |
/// | engine_out               | EngineOutOptions | -   | see there    | engine-out glide    |
/// | payloads                 | GimbalConfig[]  | -    | none         | EO/IR payloads (avsim/payload.hpp), stations unique; flown by SimulatedVehicle |
struct VehicleConfig {
  std::string name{"vehicle"};
  fdm::ModelOptions fdm{};
  double autopilot_rate_hz{50.0};
  bool autopilot_engaged{true};
  bool trim_on_start{true};
  fdm::TrimMode trim_mode{fdm::TrimMode::Longitudinal};
  bool set_mixture_rich{true};
  EnvelopeLimits envelope{};
  AutopilotGains gains{};
  ControlProperties controls{};
  double acceptance_radius_m{0.0};
  double default_loiter_radius_m{0.0};
  bool fixed_wing{true};
  EngineOutOptions engine_out{};
  std::vector<GimbalConfig> payloads;

  /// @return empty when valid, else a message naming the slot, its value and the valid range.
  [[nodiscard]] std::string validate() const;
};

/// Reads a vehicle data file (JSON, layout in the file comment) on top of the defaults.
/// @param file path of the .json file.
/// @return the configuration.
/// @throws avsim::Error naming the file and the offending key (or the JSON parse position).
VehicleConfig load_vehicle_config(const std::filesystem::path& file);

}  // namespace avsim
