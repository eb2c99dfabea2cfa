// Internal: Eigen forms of the DIS records and the rotation helpers shared by the .cpp files.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "dis/entity_state.hpp"

namespace dis::detail {

inline Eigen::Vector3d v(const Vec3d& a) { return {a.x, a.y, a.z}; }
inline Eigen::Vector3d v(const Vec3f& a) { return {a.x, a.y, a.z}; }
inline Vec3d d(const Eigen::Vector3d& a) { return {a.x(), a.y(), a.z()}; }
inline Vec3f f(const Eigen::Vector3d& a) {
  return {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())};
}

/// Body-to-frame rotation of Z-Y-X Euler angles (psi, theta, phi).
inline Eigen::Matrix3d body_to_frame(double psi, double theta, double phi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Z-Y-X Euler angles (psi, theta, phi) of a body-to-frame rotation.
inline Eigen::Vector3d euler_of(const Eigen::Matrix3d& r) {
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  return {std::atan2(r(1, 0), r(0, 0)), std::asin(s), std::atan2(r(2, 1), r(2, 2))};
}

/// Columns: north, east, down unit vectors in geocentric axes.
inline Eigen::Matrix3d ned_to_ecef_matrix(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d m;
  m << -sl * co, -so, -cl * co,
       -sl * so, co, -cl * so,
       cl, 0.0, -sl;
  return m;
}

}  // namespace dis::detail
