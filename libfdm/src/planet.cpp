// Geodesy and gravitation of a <planet> (WGS-84 ellipsoid or a sphere). See planet_impl.hpp.
#include "planet_impl.hpp"

#include <cmath>

namespace fdm::internal {

GeodeticSolution planet_geodetic(const Planet& planet, const Eigen::Vector3d& r_ecef_m) {
  GeodeticSolution s = planet_geodetic_without_angles(planet, r_ecef_m);
  planet_geodetic_angles(planet, r_ecef_m, s);
  return s;
}

GeodeticSolution sphere_geodetic_without_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m) {
  GeodeticSolution s;
  const double p_xy = std::hypot(r_ecef_m.x(), r_ecef_m.y());
  const double r = r_ecef_m.norm();
  s.position.alt_m = r - planet.semimajor_axis_m;
  s.sin_lat = r > 0.0 ? r_ecef_m.z() / r : 0.0;
  s.cos_lat = r > 0.0 ? p_xy / r : 1.0;
  return s;
}

void planet_geodetic_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m, GeodeticSolution& s) {
  if (!planet.spherical()) {
    wgs84_geodetic_angles(r_ecef_m, s);
    return;
  }
  const double p_xy = std::hypot(r_ecef_m.x(), r_ecef_m.y());
  s.position.lat_rad = std::atan2(r_ecef_m.z(), p_xy);
  s.position.lon_rad = p_xy > 0.0 ? std::atan2(r_ecef_m.y(), r_ecef_m.x()) : 0.0;
}

Eigen::Vector3d planet_ecef(const Planet& planet, const GeodeticPosition& position) {
  if (!planet.spherical()) return ecef_from_geodetic(position);
  const double r = planet.semimajor_axis_m + position.alt_m;
  const double cl = std::cos(position.lat_rad);
  return Eigen::Vector3d(r * cl * std::cos(position.lon_rad), r * cl * std::sin(position.lon_rad),
                         r * std::sin(position.lat_rad));
}

Eigen::Vector3d planet_gravitation_general(const Planet& planet, const Eigen::Vector3d& r_m, bool with_j2) {
  const double r2 = r_m.squaredNorm();
  if (r2 <= 0.0) return Eigen::Vector3d::Zero();
  const double r = std::sqrt(r2);
  const double gm_r3 = planet.gm_m3_s2 / (r2 * r);
  if (!with_j2 || planet.j2 == 0.0) return -gm_r3 * r_m;
  const double a_r = planet.semimajor_axis_m / r;
  const double k = 1.5 * planet.j2 * a_r * a_r;
  const double z2_r2 = r_m.z() * r_m.z() / r2;
  const double fxy = 1.0 + k * (1.0 - 5.0 * z2_r2);
  const double fz = 1.0 + k * (3.0 - 5.0 * z2_r2);
  return Eigen::Vector3d(-gm_r3 * fxy * r_m.x(), -gm_r3 * fxy * r_m.y(), -gm_r3 * fz * r_m.z());
}

}  // namespace fdm::internal
