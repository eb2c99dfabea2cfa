// Private: the landing guidance of FlightMode::Landing (avsim/recovery.hpp describes the phases).
// The Vehicle's autopilot calls RecoveryLaw::tick() once per step and flies its demands with its
// own inner loops and energy controller; on the ground it writes the demanded brake, steering
// and surface commands itself.
#pragma once

#include <limits>

#include "avsim/recovery.hpp"
#include "avsim/terrain.hpp"
#include "avsim/vehicle.hpp"
#include "guidance.hpp"

namespace avsim::internal {

/// What the law needs each step. SI; positions in the Vehicle's local North-East frame.
struct RecoveryInputs {
  double dt_s{0.02};
  double time_s{0.0};
  const NavigationSolution* nav{nullptr};
  Vec2 ne{Vec2::Zero()};
  Vec2 vel_ne{Vec2::Zero()};
  bool weight_on_wheels{false};
  double turn_radius_m{200.0};  ///< minimum turn radius at the approach speed
  double l1_m{150.0};           ///< L1 look-ahead
  double tas_per_eas{1.0};
  double throttle_norm{0.5};    ///< throttle commanded at the last step
};

/// What the autopilot flies this step.
struct RecoveryDemand {
  double lateral_accel_m_s2{0.0};  ///< right positive
  double course_rad{0.0};          ///< ground track steered to (reported)
  double tas_m_s{0.0};
  double altitude_target_msl_m{0.0};
  double climb_rate_m_s{0.0};      ///< before the vehicle's climb/sink limits
  bool free_sink{false};           ///< the sink-rate limit does not apply (flare, final)
  double pitch_rad{std::numeric_limits<double>::quiet_NaN()};  ///< finite: pitch demand (flare)
  double throttle_norm{-1.0};      ///< >= 0: throttle command (else the energy controller's)
  bool ground{false};              ///< on the wheels: the surface commands below
  double yaw_right_norm{0.0};      ///< ground: rudder and nose wheel, nose right positive [-1, 1]
  double brake_norm{0.0};          ///< ground: brake command [0, 1]
  double elevator_down_norm{0.0};  ///< ground: nose-down elevator [0, 1]
  double flap_norm{0.0};
  bool stop_engines{false};        ///< stopped and configured to shut the engines down
  bool end_in_loiter{false};       ///< the landing is given up: loiter over the aim point
  /// Decrab (finite while it is flown): the heading error the rudder flies out, in place of the
  /// sideslip the sideslip damper nulls (rad; positive: the nose must go right; proportional
  /// plus integral of the runway heading less the heading), with no coordinated-turn yaw rate;
  /// and the wing-low bank added to the roll demand (rad, right wing down positive).
  double decrab_yaw_error_rad{std::numeric_limits<double>::quiet_NaN()};
  double decrab_bank_rad{0.0};
};

class RecoveryLaw {
 public:
  /// @param approach_eas_m_s approach speed (EAS) in use; @param gear_height_m CG height above
  /// the wheels' contact points.
  void configure(const RecoveryOptions& options, double approach_eas_m_s, double gear_height_m);
  /// Starts an approach to `runway`, whose threshold is at `threshold_ne` in the local frame.
  void begin(const Runway& runway, const Vec2& threshold_ne, const RecoveryInputs& in);
  /// Wave-off: a go-around from any airborne phase. @return false once the wheels are down.
  bool wave_off();
  /// Ends the landing (another mode was commanded).
  void cancel();
  RecoveryDemand tick(const RecoveryInputs& in);
  [[nodiscard]] bool active() const { return status_.phase != RecoveryPhase::None; }
  [[nodiscard]] const RecoveryStatus& status() const { return status_; }
  [[nodiscard]] const Runway& runway() const { return runway_; }
  /// Aim point in the local frame.
  [[nodiscard]] Vec2 aim_point_ne() const { return thr_ + t_ * opt_.aim_point_m; }
  [[nodiscard]] double go_around_altitude_msl_m() const;

 private:
  void go_around(GoAroundReason why, const RecoveryInputs& in);
  void plan_entry(const RecoveryInputs& in);
  double wheel_height_m(const RecoveryInputs& in) const;

  RecoveryOptions opt_{};
  double v_app_eas_{30.0};
  double gear_h_m_{0.5};
  Runway runway_{};
  Vec2 thr_{Vec2::Zero()}, t_{1.0, 0.0}, r_{0.0, 1.0};
  double tan_gp_{0.0524};
  double gp_ground_along_m_{0.0};  // where the glide path meets the runway (from the threshold)
  RecoveryStatus status_{};
  // Positioning: fly to points (downwind, then the entry point).
  Vec2 leg_from_{Vec2::Zero()};
  Vec2 target_{Vec2::Zero()};
  bool via_downwind_{false};
  // Flare.
  double flare_theta0_{0.0}, flare_hdot0_{0.0}, flare_i_{0.0}, flare_t_s_{0.0}, flare_thr0_{0.0};
  double ground_t_s_{0.0};
  bool captured_{false};
  // Decrab: heading-error integral, filtered wing-low bank.
  double decrab_i_{0.0}, decrab_bank_{0.0}, decrab_roll_i_{0.0}, decrab_psi0_{0.0}, decrab_t_s_{0.0};
  bool decrab_on_{false};
  void decrab(const RecoveryInputs& in, RecoveryDemand& out);
};

}  // namespace avsim::internal
