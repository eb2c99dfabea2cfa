// Private: the launch (runway take-off, catapult) that Vehicle flies in FlightMode::Launch.
//
// The Vehicle calls LaunchRun::tick() once per autopilot step with what it knows (the flight
// model, the navigation solution, its local position); the run writes the ground controls
// itself (steering, brakes; on the ground roll also the surfaces and the throttle) and tells
// the autopilot what to fly once the nose comes up (pitch, throttle, the centreline course line,
// the climb speed and altitude). Nothing here runs for a vehicle that is not launching.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "avsim/terrain.hpp"
#include "avsim/vehicle.hpp"
#include "fdm/model.hpp"
#include "guidance.hpp"

namespace avsim::internal {

/// FCS inputs and measured control signs a launch needs (resolved by the Vehicle).
struct LaunchControls {
  fdm::PropertyIndex aileron{fdm::kNoProperty}, elevator{fdm::kNoProperty}, rudder{fdm::kNoProperty};
  std::vector<fdm::PropertyIndex> throttle;
  fdm::PropertyIndex steer{fdm::kNoProperty};  // fcs/steer-cmd-norm (kNoProperty: none)
  fdm::PropertyIndex brake[3]{fdm::kNoProperty, fdm::kNoProperty, fdm::kNoProperty};
  fdm::PropertyIndex wow{fdm::kNoProperty};    // gear/wow
  fdm::PropertyIndex hold_down{fdm::kNoProperty};  // forces/hold-down (the catapult's hold)
  double sign_ail{1.0}, sign_elev{1.0}, sign_rud{1.0};
};

/// What the autopilot flies during this step of a launch.
struct LaunchDemand {
  bool direct{false};       // the launch wrote every control: the autopilot writes nothing
  bool finished{false};     // launch complete: fly the next mode
  bool stopped{false};      // aborted or failed: Manual mode, the controls as the launch left them
  double pitch_rad{0.0};    // pitch demand (when hold_pitch)
  bool hold_pitch{false};
  double throttle{1.0};     // throttle in every launch phase the autopilot flies
  // Surface commands that replace the autopilot's (NaN: the autopilot's): the rotation's
  // elevator and the wheels' rudder while a wheel is on the ground.
  double elevator_norm{std::numeric_limits<double>::quiet_NaN()};
  double rudder_norm{std::numeric_limits<double>::quiet_NaN()};
  Vec2 line_origin{Vec2::Zero()};  // course line flown (the runway centreline)
  double line_course_rad{0.0};
  double speed_eas_m_s{0.0};       // climb speed
  double altitude_msl_m{0.0};      // launch altitude
};

class LaunchRun {
 public:
  /// Starts a launch. `frame` is the vehicle's local frame, `ne` its position in it.
  /// @return empty, or why the launch is refused.
  std::string start(const fdm::Model& model, const NavigationSolution& nav, const LocalFrame& frame,
                    const Vec2& ne, const Runway* runway, const LaunchOptions& options,
                    const LaunchControls& controls, double stall_eas_m_s, double ground_elevation_m,
                    int next_waypoint);
  /// One autopilot step.
  LaunchDemand tick(double dt, fdm::Model& model, const NavigationSolution& nav, const Vec2& ne,
                    bool engines_stopped);
  /// Aborts (before rotation / the catapult's firing only). @return false when not possible.
  bool abort(fdm::Model& model, const std::string& why);
  bool active() const {
    return status_.phase != LaunchPhase::None && status_.phase != LaunchPhase::Complete &&
           status_.phase != LaunchPhase::Aborted && status_.phase != LaunchPhase::Failed;
  }
  const LaunchStatus& status() const { return status_; }
  /// Ends the run without a result (the mode was changed by a command after lift-off).
  void release(fdm::Model& model);

 private:
  // Nose wheel and rudder on the heading that holds the line; @return the rudder command.
  double ground_steering(double dt, fdm::Model& model, const NavigationSolution& nav);
  // The rotation's elevator: pitch attitude to `theta_dem` (PI, rate damping).
  double rotation_elevator(double dt, const NavigationSolution& nav, double theta_dem);
  void set_brakes(fdm::Model& model, double v) const;
  void set_throttle(fdm::Model& model, double v) const;
  void fail(fdm::Model& model, LaunchPhase phase, const std::string& why);

  LaunchOptions opt_{};
  LaunchControls c_{};
  LaunchStatus status_{};
  Vec2 origin_{Vec2::Zero()};   // start point (local frame)
  Vec2 dir_{1.0, 0.0};          // along the runway / rail
  Vec2 line_origin_{Vec2::Zero()};  // the line held: through the start point along the runway
  Vec2 centreline_origin_{Vec2::Zero()};  // the runway threshold (the cross-track reported)
  double course_rad_{0.0};
  double ground_m_{0.0};        // runway elevation
  double stall_eas_{0.0};
  double steer_sign_{0.0};      // +1: a positive steering command yaws right; 0: no steering
  double i_steer_{0.0};
  double rotation_t0_s_{0.0}, rotation_theta0_{0.0};
  double time_s_{0.0};
  double catapult_force_n_{0.0};    // the rail's push in force now
  double catapult_nominal_n_{0.0};  // m V^2 / (2 stroke)
  double rail_speed_last_{0.0};     // ground speed along the rail at the last step
  double airborne_s_{0.0};
  double line_xt_{0.0};         // cross-track from the line held
  double xt_f_{0.0};            // cross-track, low-passed (GPS noise)
  bool climb_init_{false};
  double theta_i_{0.0};         // climb: the pitch-for-speed integrator
  double last_eas_{0.0}, vdot_f_{0.0};
  double i_rotation_{0.0};      // the rotation's elevator integrator
};

}  // namespace avsim::internal
