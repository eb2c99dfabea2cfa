// WGS-84 geodetic <-> geocentric, and NED <-> geocentric vectors and Euler angles.
#include "dis/geodesy.hpp"

#include <algorithm>
#include <cmath>

#include "frames.hpp"

namespace dis {
namespace {
constexpr double kA = 6378137.0;                 // WGS-84 semi-major axis [m]
constexpr double kF = 1.0 / 298.257223563;       // flattening
constexpr double kE2 = kF * (2.0 - kF);          // first eccentricity squared
}  // namespace

Vec3d geodetic_to_ecef(const Geodetic& g) {
  const double sl = std::sin(g.latitude_rad), cl = std::cos(g.latitude_rad);
  const double n = kA / std::sqrt(1.0 - kE2 * sl * sl);
  return {(n + g.height_m) * cl * std::cos(g.longitude_rad),
          (n + g.height_m) * cl * std::sin(g.longitude_rad),
          (n * (1.0 - kE2) + g.height_m) * sl};
}

Geodetic ecef_to_geodetic(const Vec3d& p) {
  Geodetic g;
  const double r = std::hypot(p.x, p.y);
  g.longitude_rad = std::atan2(p.y, p.x);
  if (r < 1e-9) {  // on the polar axis
    g.latitude_rad = p.z >= 0.0 ? M_PI / 2.0 : -M_PI / 2.0;
    g.height_m = std::abs(p.z) - kA * (1.0 - kF);
    return g;
  }
  double lat = std::atan2(p.z, r * (1.0 - kE2));
  double h = 0.0;
  for (int i = 0; i < 8; ++i) {
    const double sl = std::sin(lat);
    const double n = kA / std::sqrt(1.0 - kE2 * sl * sl);
    h = r / std::cos(lat) - n;
    lat = std::atan2(p.z, r * (1.0 - kE2 * n / (n + h)));
  }
  const double sl = std::sin(lat);
  const double n = kA / std::sqrt(1.0 - kE2 * sl * sl);
  // Height from the better-conditioned component near the poles.
  h = std::abs(lat) < M_PI / 4.0 ? r / std::cos(lat) - n : p.z / sl - n * (1.0 - kE2);
  g.latitude_rad = lat;
  g.height_m = h;
  return g;
}

Vec3d ned_to_ecef(double lat, double lon, const Vec3d& ned) {
  return detail::d(detail::ned_to_ecef_matrix(lat, lon) * detail::v(ned));
}

Vec3d ecef_to_ned(double lat, double lon, const Vec3d& ecef) {
  return detail::d(detail::ned_to_ecef_matrix(lat, lon).transpose() * detail::v(ecef));
}

Vec3d dis_orientation_from_ned(double lat, double lon, const NedEuler& e) {
  const Eigen::Matrix3d r = detail::ned_to_ecef_matrix(lat, lon) *
                            detail::body_to_frame(e.heading_rad, e.pitch_rad, e.roll_rad);
  return detail::d(detail::euler_of(r));
}

NedEuler ned_from_dis_orientation(double lat, double lon, const Vec3d& ptp) {
  const Eigen::Matrix3d r = detail::ned_to_ecef_matrix(lat, lon).transpose() *
                            detail::body_to_frame(ptp.x, ptp.y, ptp.z);
  const Eigen::Vector3d e = detail::euler_of(r);
  double heading = e.x();
  if (heading < 0.0) heading += 2.0 * M_PI;
  return {heading, e.y(), e.z()};
}

}  // namespace dis
