// Private: plane geometry, the local North-East frame, L1-style path guidance and the loop of
// segments that racetrack and figure-8 patterns are flown as.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace avsim::internal {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kG = 9.80665;

/// Wraps to (-pi, pi].
inline double wrap_pi(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - kPi;
}
/// Wraps to [0, 2 pi).
inline double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}
inline double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/// Horizontal vectors are (north, east) in metres.
using Vec2 = Eigen::Vector2d;

/// Bearing (clockwise from north) of a horizontal vector.
inline double bearing_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }
inline Vec2 unit_from_bearing(double b) { return Vec2(std::cos(b), std::sin(b)); }
/// Right-hand normal of a direction (north -> east).
inline Vec2 right_of(const Vec2& t) { return Vec2(-t.y(), t.x()); }

/// Local tangent-plane frame about a reference point (equirectangular; good to ~0.1 % within
/// 50 km of the reference).
class LocalFrame {
 public:
  LocalFrame() = default;
  LocalFrame(double lat0_rad, double lon0_rad);
  Vec2 to_ne(double lat_rad, double lon_rad) const;
  void to_geodetic(const Vec2& ne, double& lat_rad, double& lon_rad) const;

 private:
  double lat0_{0.0}, lon0_{0.0}, m_per_rad_lat_{6.4e6}, m_per_rad_lon_{6.4e6};
};

/// Lateral acceleration (right positive, m/s^2) that steers a vehicle at `ne` with ground
/// velocity `vel` onto a path of direction `t` (unit) whose cross-track error is `e` (right of
/// the path positive), with look-ahead `l1_m` and a curvature feed-forward `a_ff`. `course`
/// (if not null) receives the ground track the law steers to: the path's bearing plus the angle
/// that reaches the path L1 ahead.
double l1_lateral_accel(const Vec2& t, double e, const Vec2& vel, double l1_m, double a_ff,
                        double* course = nullptr);

/// Circle-following: lateral acceleration onto a circle (centre, radius, dir = +1 clockwise).
/// `cross_track` receives the signed error (right of the circle's direction of travel
/// positive), `chi_rel` the angle of the ground velocity from the circle's tangent.
double circle_accel(const Vec2& centre, double radius_m, double dir, const Vec2& ne,
                    const Vec2& vel, double l1_m, double* cross_track, double* chi_rel,
                    double* course = nullptr);

/// Straight line from a through b: lateral acceleration and signed cross-track error.
double line_accel(const Vec2& a, const Vec2& b, const Vec2& ne, const Vec2& vel, double l1_m,
                  double* cross_track, double* course = nullptr);

/// One piece of a closed loiter loop.
struct Segment {
  bool arc{false};
  // Line: from a to b.
  Vec2 a{Vec2::Zero()}, b{Vec2::Zero()};
  // Arc: circle centre, radius, direction (+1 clockwise), bearing (from the centre) where the
  // arc ends and its sweep (rad, > 0).
  Vec2 centre{Vec2::Zero()};
  double radius_m{0.0};
  double dir{1.0};
  double end_bearing_rad{0.0};
  double sweep_rad{0.0};
  int circle{0};  // which circle of the pattern (0 or 1)
};

/// The closed loop of a racetrack (two circles of the same direction) or figure-8 (opposite
/// directions): arc on circle 0, line to circle 1, arc on circle 1, line back.
/// Lines shorter than 1 m are left out.
std::vector<Segment> build_loop(const Vec2& c0, double d0, const Vec2& c1, double d1,
                                double radius_m);

/// A turn from one route leg onto the next, as a ground-track reference path: at most an arc, a
/// line and an arc (a Dubins CSC path), all of the same radius.
struct TurnPath {
  std::vector<Segment> segments;  ///< in flying order (arcs: sweep > 0; lines: length >= 0.5 m)
  Vec2 join{Vec2::Zero()};        ///< where the path joins the next leg
  double join_along_m{0.0};       ///< join point, along the next leg from its waypoint [m]
  double length_m{0.0};           ///< path length [m]
  bool single_arc{false};         ///< the fly-by tangent arc (no line, no second arc)
};

/// The fly-by tangent arc: the arc of `radius_m` tangent to the inbound leg (direction t1, unit)
/// and the outbound leg (direction t2) that both pass through the waypoint `b`. It begins
/// radius tan(turn / 2) before b and ends as far after it.
TurnPath fly_by_arc(const Vec2& b, const Vec2& t1, const Vec2& t2, double radius_m);

/// Shortest path of turn radius `radius_m` from the pose (p0, direction t0) onto the line through
/// `b` of direction t2, ending along it: the CSC path (right/left arc, line, right/left arc) to
/// the join point that minimises the path length minus cos(45 deg) times the join point's
/// distance along the line (so that a straight part meets the line at 45 degrees and the join
/// comes as early as a flyable path allows). Ties go to a first turn in the direction
/// `preferred_dir` (+1 right, -1 left).
TurnPath join_line(const Vec2& p0, const Vec2& t0, const Vec2& b, const Vec2& t2,
                   double radius_m, double preferred_dir);

/// @return the shortest horizontal distance from `p` to the path.
double distance_to_path(const TurnPath& path, const Vec2& p);

}  // namespace avsim::internal
