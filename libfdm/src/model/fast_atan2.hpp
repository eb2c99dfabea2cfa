// atan2 for the step's hot path (the angle of attack and sideslip, the propeller's p-factor):
// within 2 ulp of the correctly rounded value (a test sweeps it against std::atan2), at a
// third of the C library's cost. Private to libfdm.
//
// Method: with t = min(|x|, |y|) / max(|x|, |y|) in [0, 1], atan(t) = atan(c) + atan(u) with c
// the multiple of 1/64 at or below t and u = (t - c) / (1 + t c), 0 <= u < 1/64; atan(u) by its
// series to u^9 (the first term left out, u^11/11, is below 1e-19 of u). atan(c) comes from a table filled
// once with std::atan. The octant is then undone exactly as atan2 defines it. Zeros, infinities
// and NaN go to std::atan2, so every special case is the library's.
#pragma once

#include <array>
#include <cmath>

namespace fdm::internal {

namespace fast_atan2_detail {

constexpr int kSteps = 64;

struct Table {
  std::array<double, kSteps + 1> atan_c{};
  Table() {
    for (int k = 0; k <= kSteps; ++k) atan_c[static_cast<std::size_t>(k)] = std::atan(static_cast<double>(k) / kSteps);
  }
};

inline const Table kTable;

// pi/2 and pi as the double nearest plus the remainder (pi/2 - kHalfPi), for 1 ulp less error
constexpr double kHalfPi = 1.570796326794896619231321691639751442;
constexpr double kHalfPiLow = 6.123233995736766e-17;
constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kPiLow = 1.2246467991473532e-16;

}  // namespace fast_atan2_detail

/// atan2(y, x) in radians, (-pi, pi], within 2 ulp of std::atan2; special values as std::atan2.
inline double fast_atan2(double y, double x) {
  namespace d = fast_atan2_detail;
  const double ax = std::fabs(x), ay = std::fabs(y);
  // finite and not both zero: anything else (and subnormal-only ratios) to the library
  if (!(ax < 1e300 && ay < 1e300) || (ax == 0.0 && ay == 0.0)) return std::atan2(y, x);
  const bool swap = ay > ax;
  const double num = swap ? ax : ay, den = swap ? ay : ax;
  const double t = num / den;  // [0, 1]
  const int k = static_cast<int>(t * d::kSteps);  // c <= t: no cancellation with atan(c)
  const double c = static_cast<double>(k) * (1.0 / d::kSteps);
  const double u = (t - c) / (1.0 + t * c);
  const double u2 = u * u;
  const double series =
      u + u * u2 * (-1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (-1.0 / 7.0 + u2 * (1.0 / 9.0))));
  double r = d::kTable.atan_c[static_cast<std::size_t>(k)] + series;
  if (swap) r = (d::kHalfPi - r) + d::kHalfPiLow;
  if (x < 0.0) r = (d::kPi - r) + d::kPiLow;
  return std::signbit(y) ? -r : r;
}

/// The reference of tracked_atan2(): a direction (y, x), not normalised, and its fast_atan2 angle.
/// Value-initialised: no reference.
struct Atan2Track {
  double y = 0.0;
  double x = 0.0;
  double angle_rad = 0.0;
  bool valid = false;
};

/// atan2(y, x) of a direction that turns little from one call to the next (the angle of attack,
/// the sideslip): the reference's angle plus atan of the turn from the reference, whose tangent
/// q = (y x_r - x y_r) / (x x_r + y y_r) is below 1/64 (the series to q^9 leaves out less than
/// 1e-20 of it). A larger turn, or a reference beyond +-3 rad (so that the sum stays inside
/// (-pi, pi]), takes fast_atan2 and makes this direction the reference. Within a few ulp of
/// std::atan2 plus about 2e-16 (|angle| + |reference angle|) rad, the rounding of the two products
/// (a test sweeps it); the sign of a zero angle may differ from std::atan2's when the reference
/// is not that direction.
inline double tracked_atan2(double y, double x, Atan2Track& track) {
  const double cross = y * track.x - x * track.y;  // |v| |r| sin(angle - reference)
  const double dot = x * track.x + y * track.y;    // |v| |r| cos(angle - reference)
  if (track.valid && dot > 0.0 && std::fabs(cross) < dot * (1.0 / 64.0)) {  // NaN fails
    if (cross == 0.0) return track.angle_rad;  // the reference's direction (its signed zero too)
    const double q = cross / dot;
    const double q2 = q * q;
    return track.angle_rad + (q + q * q2 * (-1.0 / 3.0 + q2 * (1.0 / 5.0 + q2 * (-1.0 / 7.0 + q2 * (1.0 / 9.0)))));
  }
  const double a = fast_atan2(y, x);
  track.y = y;
  track.x = x;
  track.angle_rad = a;
  track.valid = std::fabs(a) < 3.0 && std::isfinite(x) && std::isfinite(y) && (x != 0.0 || y != 0.0);
  return a;
}

}  // namespace fdm::internal
