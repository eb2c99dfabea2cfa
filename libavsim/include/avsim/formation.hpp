/// @file
/// Follow the lead: a vehicle flies formation on a leader at an offset given in the leader's
/// heading frame (behind, right, above), through the leader's turns and speed changes, within
/// its own envelope.
///
/// The leader is anything that can say where it is and how it moves (LeaderState): an avsim
/// vehicle of the World today (World::command_follow by id), any other player through a
/// LeaderSource callback.
///
/// Guidance law (FormationController::update, run once per World step): the offset point P is
/// the leader's position plus the offset rotated by the leader's heading; its velocity is the
/// leader's velocity plus the leader's turn rate (estimated from its heading, low-pass
/// filtered) times the offset arm. With e = P - follower (horizontal) split along P's track
/// (e_along, ahead positive) and across it (e_cross, right positive):
///  - speed: ground speed = |v_P| + k_along * e_along (clipped to +-max_speed_correction_m_s);
///  - lateral: course = track of v_P + turn rate * course_lead_s + atan(e_cross / L) with
///    L = max(min_lookahead_m, |v_P| * lookahead_s);
///  - vertical: altitude (WGS-84) = leader altitude + above_m.
/// The commands go to the follower as Flight Director commands (Course / GroundSpeed /
/// Altitude), so the follower's envelope protection (bank, load factor, stall margin, maximum
/// speed, climb limits) is always in force: a leader faster (or slower) than the follower's
/// speed range is reported (FormationState::LeaderTooFast / LeaderTooSlow) and the follower
/// flies at its limit instead of into a stall. Any other command given to the follower (a
/// mode, a Flight Director command) ends the formation (FormationState::Interrupted).
///
/// Example:
/// @code
///   avsim::FormationOffset off;
///   off.behind_m = 60.0;
///   off.right_m = 40.0;
///   avsim::CommandResult r = world.command_follow("uav-2", "uav-1", off);
///   world.run_batch(300.0);
///   const avsim::FormationStatus* s = world.formation_status("uav-2");
/// @endcode
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace avsim {

class Vehicle;

/// Where a player (leader) is and how it moves. SI, geodetic WGS-84.
struct LeaderState {
  double latitude_rad{0.0};
  double longitude_rad{0.0};
  double altitude_msl_m{0.0};                                 ///< above the WGS-84 ellipsoid
  Eigen::Vector3d velocity_ned_m_s{Eigen::Vector3d::Zero()};  ///< relative to the Earth
  double heading_rad{0.0};                                    ///< true heading of the nose
  /// Turn rate, right positive [rad/s] (a vehicle leader: its coordinated-turn rate from bank
  /// and airspeed, which leads its heading). NaN: estimated from the heading (filtered).
  double turn_rate_rad_s{std::numeric_limits<double>::quiet_NaN()};
};

/// Gives the leader's present state, or nothing when the leader is gone. Must not throw.
using LeaderSource = std::function<std::optional<LeaderState>()>;

/// Offset of the station from the leader, in the leader's heading frame. Slots:
/// | name      | unit | default | valid                                |
/// |-----------|------|---------|--------------------------------------|
/// | behind_m  | m    | 50      | finite, [-5000, 5000]; negative: ahead |
/// | right_m   | m    | 0       | finite, [-5000, 5000]; negative: left |
/// | above_m   | m    | 0       | finite, [-2000, 2000]; negative: below |
/// The station must be at least 10 m from the leader (a collision otherwise).
struct FormationOffset {
  double behind_m{50.0};
  double right_m{0.0};
  double above_m{0.0};
  /// @return empty when valid, else a message naming the slot, its value and the valid range.
  [[nodiscard]] std::string validate() const;
};

/// A formation to fly from the start (a scenario vehicle's "follow"): applied by build_world()
/// through World::command_follow once every vehicle is in the world.
struct FollowSetup {
  std::string leader;  ///< id of the leading vehicle
  FormationOffset offset{};
};

/// Gains of the formation law (see the file comment). Defaults suit the tactical UAV.
struct FormationOptions {
  double along_gain_1_s{0.12};          ///< ground speed per metre of along-track error [1/s]
  double max_speed_correction_m_s{8.0}; ///< clip of the along-track speed correction [m/s]
  double lookahead_s{3.0};              ///< lateral look-ahead distance per unit speed [s]
  double min_lookahead_m{40.0};         ///< smallest look-ahead distance [m]
  double course_lead_s{3.0};            ///< course lead for the leader's turn rate [s]
  double turn_rate_filter_s{1.0};       ///< time constant of the leader turn-rate estimate [s]
  double bank_use{0.85};                ///< share of tan(bank limit) the aim circle may need [-]
  double envelope_report_s{3.0};        ///< out of envelope this long before it is reported [s]
};

/// What the formation is doing.
enum class FormationState {
  Inactive,        ///< no formation commanded
  Joining,         ///< flying to the station (more than join_radius_m from it)
  StationKeeping,  ///< on station
  LeaderTooFast,   ///< the station needs more speed than the follower's envelope allows
  LeaderTooSlow,   ///< the station needs less speed than the follower's minimum speed
  LeaderLost,      ///< the leader gave no state (removed) or a non-finite one: the follower
                   ///< keeps its last commands
  Interrupted,     ///< another command was given to the follower, or its engine-out glide
                   ///< began: formation ended
};
/// @return the enumerator name, e.g. "StationKeeping".
const char* to_string(FormationState s);

/// Formation progress. SI.
struct FormationStatus {
  FormationState state{FormationState::Inactive};
  std::string leader;             ///< leader's id ("" for a LeaderSource without one)
  FormationOffset offset{};
  double error_m{0.0};            ///< 3-D distance from the follower to the station
  double along_error_m{0.0};      ///< station ahead of the follower positive
  double cross_error_m{0.0};      ///< station right of the follower's path positive
  double vertical_error_m{0.0};   ///< station above the follower positive
  double station_speed_m_s{0.0};  ///< ground speed of the station point
  double required_airspeed_m_s{0.0};  ///< true airspeed the station needs (wind removed)
  double leader_turn_rate_rad_s{0.0}; ///< estimated, right positive
  double course_command_rad{0.0};
  double ground_speed_command_m_s{0.0};
  int envelope_reports{0};        ///< times LeaderTooFast / LeaderTooSlow was entered
};

/// The formation guidance law for one follower. Not tied to the World: anything that steps a
/// Vehicle can call update() once per step.
class FormationController {
 public:
  /// Distance within which the follower is on station [m].
  static constexpr double kJoinRadiusM = 100.0;

  /// @param leader_id name reported in the status.
  /// @param offset a valid offset (see FormationOffset::validate()).
  FormationController(std::string leader_id, const FormationOffset& offset,
                      const FormationOptions& options = {});

  /// One guidance step: reads `leader` (nullopt: lost) and commands `follower`.
  /// @param dt_s time since the last call [s] (> 0).
  void update(Vehicle& follower, const std::optional<LeaderState>& leader, double dt_s);

  /// @return false once the formation was interrupted by another command.
  bool active() const { return status_.state != FormationState::Interrupted; }
  /// @return the status after the last update.
  const FormationStatus& status() const { return status_; }

 private:
  FormationOptions options_;
  FormationStatus status_;
  bool started_{false};
  double last_heading_rad_{0.0};
  double turn_rate_rad_s_{0.0};
  double out_of_envelope_s_{0.0};
  double last_course_rad_{0.0};
  double last_speed_m_s_{0.0};
  double last_altitude_m_{0.0};
};

}  // namespace avsim
