/// @file
/// Recovery: the approach to a runway, the automatic landing (glide path, flare, touchdown,
/// rollout with braking to a stop) and the go-around, flown by a Vehicle in FlightMode::Landing
/// (Vehicle::command_landing(), command_wave_off()).
///
/// Geometry (runway frame: along the runway heading from the threshold, right positive):
///  - the aim point (touchdown target) is RecoveryOptions::aim_point_m past the threshold;
///  - the glide path is a straight line of glide_path_rad that meets the runway surface
///    (wheel height 0) a little before the aim point: the flare (below) ends past where the
///    line meets the ground, so the line is moved back by the distance the flare is predicted
///    to float (from the ground speed and the sink rates, at glide-path capture);
///  - the final approach fix (FAF) is where the glide path is approach_height_m above the
///    runway: final_length = approach_height_m / tan(glide_path_rad) before the glide path's
///    ground point (80 m at 3 deg: 1.5 km).
///
/// Phases (RecoveryPhase):
///  - Positioning: far from the final, or ahead of the FAF: fly (at approach height) to a
///    downwind point abeam the final (when beside or past the threshold), then to the entry
///    point 3 turn radii behind the FAF on the extended centreline;
///  - Intercept: L1 guidance onto the extended centreline at approach height (the approach
///    flap and the approach speed are set);
///  - Final: established (cross-track within 3 turn radii... under the lateral limit and the
///    track within 30 deg of the runway), the glide path is captured from below or ahead
///    (height demand = the lower of approach height and the glide path; the landing flap set);
///    the stability gate (below gate_height_m) checks the speed, path and lateral errors;
///  - Decrab (the Flare, and the Final below decrab_height_m when the flare begins lower): in a
///    crosswind the vehicle flies the final crabbed (nose into the wind). Then the rudder yaws the nose onto the
///    runway heading (a heading loop with an integral, in place of the sideslip damper) and the
///    wings are lowered into the wind by the bank that balances the sideslip's side force
///    (measured by the accelerometers, up to decrab_max_bank_rad), on top of the bank the
///    centreline tracking asks for: a wing-low (sideslip) approach, so the wheels touch aligned
///    with the runway and on the centreline;
///  - Flare: from flare_height (tau times the glide sink rate, less the touchdown sink) the
///    sink-rate demand is -(height / flare_time_s + touchdown_sink_m_s), so the sink falls
///    exponentially to the touchdown sink; throttle to idle; pitch flies the sink rate;
///  - Rollout: weight on wheels: throttle 0, nose down, wings level, rudder and nose-wheel
///    steering (fcs/steer-cmd-norm) onto the centreline, brakes (fcs/left-, right-, center-
///    brake-cmd-norm) ramped in after nose_down_s;
///  - Stopped: ground speed under 0.3 m/s: brakes held (the engine stopped if
///    stop_engine_on_stop);
///  - GoAround: full climb at approach speed on the runway track to go_around_height_m, then
///    (reenter_after_go_around) Positioning again, or a circular loiter over the aim point
///    (Vehicle mode Loiter) after max_go_arounds or when re-entry is off.
/// A go-around is flown on Vehicle::command_wave_off() (from any airborne phase) and when the
/// approach is unstable below gate_height_m: airspeed off the approach speed by more than
/// speed_tolerance_m_s, height off the glide path by more than path_tolerance_m, or more than
/// lateral_tolerance_m off the centreline; and when the flare floats past the aim point by more
/// than long_landing_m. Once the wheels are down the landing is committed (no go-around).
#pragma once

#include <limits>
#include <string>

#include "fdm/units.hpp"

namespace avsim {

/// How a vehicle lands (VehicleConfig::recovery; the vehicle data file's "recovery" object,
/// keys ending in _deg in degrees). Slots (SI):
/// | name                     | unit | default | meaning |
/// |--------------------------|------|---------|---------|
/// | glide_path_rad           | rad  | 3 deg   | (1, 8] deg: glide-path angle |
/// | approach_height_m        | m    | 80      | [20, 1000]: height above the runway of the intercept and of the FAF |
/// | aim_point_m              | m    | 60      | [0, 2000]: touchdown aim point past the threshold |
/// | approach_speed_eas_m_s   | m/s  | NaN     | NaN: 1.3 x the stall speed (EAS) |
/// | flare_time_s             | s    | 2       | [0.3, 10]: time constant of the flare's exponential |
/// | touchdown_sink_m_s       | m/s  | 0.4     | (0, 2]: sink rate the flare ends in |
/// | gate_height_m            | m    | 50      | [5, 500]: below this the stability checks apply |
/// | speed_tolerance_m_s      | m/s  | 6       | > 0: airspeed (EAS) error that is unstable |
/// | path_tolerance_m         | m    | 12      | > 0: height error from the glide path that is unstable |
/// | lateral_tolerance_m      | m    | 20      | > 0: distance from the centreline that is unstable |
/// | long_landing_m           | m    | 300     | > 0: no touchdown this far past the aim point: go around |
/// | go_around_height_m       | m    | NaN     | NaN: approach_height_m; climb-out height above the runway |
/// | max_go_arounds           | int  | 3       | >= 0: more, and the vehicle loiters over the aim point |
/// | reenter_after_go_around  | bool | true    | false: loiter after the first go-around |
/// | flap_property            | -    | "fcs/flap-cmd-norm" | written only where the aircraft has it |
/// | approach_flap_norm       | -    | 0       | [0, 1] from the intercept |
/// | landing_flap_norm        | -    | 0       | [0, 1] from glide-path capture |
/// | idle_throttle_norm       | -    | 0.2     | [0, 1]: throttle of the flare and rollout (the default UAV's piston engine stalls below ~0.2) |
/// | max_brake_norm           | -    | 1       | [0, 1]: brake command of the rollout |
/// | nose_down_s              | s    | 1       | [0, 30]: after touchdown before the brakes come in |
/// | rollout_elevator_norm    | -    | 0.2     | [0, 1]: nose-down elevator on the ground |
/// | steer_gain_1_m           | 1/m  | 0.05    | cross-track -> nose-wheel/rudder command (per m) |
/// | steer_heading_gain_1_rad | 1/rad| 2       | heading error -> command |
/// | stop_engine_on_stop      | bool | false   | shut the engines down once stopped (else on command) |
/// | decrab_height_m          | m    | 1.5     | [0, 100]: in the flare, and below this wheel height on the glide path, the nose is yawed onto the runway heading (decrab); 0: land crabbed |
/// | decrab_max_bank_rad      | rad  | 10 deg  | (file: decrab_max_bank_deg) [0, 30] deg: largest wing-low bank the decrab's sideslip may add |
struct RecoveryOptions {
  double glide_path_rad{3.0 * fdm::units::kDegToRad};
  double approach_height_m{80.0};
  double aim_point_m{60.0};
  double approach_speed_eas_m_s{std::numeric_limits<double>::quiet_NaN()};
  double flare_time_s{2.0};
  double touchdown_sink_m_s{0.4};
  double gate_height_m{50.0};
  double speed_tolerance_m_s{6.0};
  double path_tolerance_m{12.0};
  double lateral_tolerance_m{20.0};
  double long_landing_m{300.0};
  double go_around_height_m{std::numeric_limits<double>::quiet_NaN()};
  int max_go_arounds{3};
  bool reenter_after_go_around{true};
  std::string flap_property{"fcs/flap-cmd-norm"};
  double approach_flap_norm{0.0};
  double landing_flap_norm{0.0};
  double idle_throttle_norm{0.2};
  double max_brake_norm{1.0};
  double nose_down_s{1.0};
  double rollout_elevator_norm{0.2};
  double steer_gain_1_m{0.05};
  double steer_heading_gain_1_rad{2.0};
  bool stop_engine_on_stop{false};
  double decrab_height_m{1.5};
  double decrab_max_bank_rad{10.0 * fdm::units::kDegToRad};

  /// @return empty when valid, else a message naming the slot ("recovery.<slot>"), its value
  ///         and the valid range.
  [[nodiscard]] std::string validate() const;
};

/// Where a landing is.
enum class RecoveryPhase {
  None,         ///< no landing commanded (or it ended in a loiter)
  Positioning,  ///< flying to the entry point of the final
  Intercept,    ///< joining the extended centreline at approach height
  Final,        ///< on the final: glide path
  Flare,        ///< flaring
  Rollout,      ///< on the wheels, braking
  Stopped,      ///< at rest on the runway
  GoAround,     ///< climbing away
};
/// @return the enumerator name, e.g. "Flare".
const char* to_string(RecoveryPhase p);

/// Why the last go-around was flown.
enum class GoAroundReason {
  None,
  WaveOff,       ///< commanded (Vehicle::command_wave_off(), STANAG Autoland Wave-off)
  Speed,         ///< airspeed off the approach speed below the gate
  Path,          ///< off the glide path below the gate
  Lateral,       ///< off the centreline below the gate
  LongLanding,   ///< no touchdown by aim point + long_landing_m
};
/// @return the enumerator name, e.g. "WaveOff".
const char* to_string(GoAroundReason r);

/// Progress of a landing (Vehicle::recovery_status()). SI; runway frame: along = past the
/// threshold positive, cross = right of the centreline positive.
struct RecoveryStatus {
  RecoveryPhase phase{RecoveryPhase::None};
  std::string runway;              ///< runway name
  double along_m{0.0};             ///< along the runway from the threshold
  double cross_m{0.0};             ///< right of the centreline
  double height_m{0.0};            ///< wheel height above the runway
  double glide_path_error_m{0.0};  ///< height above the glide path (Final; 0 otherwise)
  double approach_speed_eas_m_s{0.0};
  int go_arounds{0};
  GoAroundReason last_go_around{GoAroundReason::None};
  bool touched_down{false};
  double touchdown_time_s{0.0};
  double touchdown_along_m{0.0};   ///< from the threshold
  double touchdown_cross_m{0.0};
  double touchdown_sink_m_s{0.0};  ///< sink rate at the first weight on wheels
  double touchdown_speed_eas_m_s{0.0};
  double touchdown_heading_error_rad{0.0};  ///< heading minus the runway's at touchdown (navigation's)
  double aim_point_m{0.0};         ///< from the threshold
  bool stopped{false};
  double stop_along_m{0.0};
  double stop_cross_m{0.0};
  double max_rollout_cross_m{0.0};  ///< largest |cross| from touchdown to the stop
};

}  // namespace avsim
