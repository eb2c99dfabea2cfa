// The planet of an aircraft file's <planet> element (JSBSim 1.1+): size, shape, rotation and
// gravitation of the Earth model. Private to libfdm.
//
// JSBSim reads <planet> in the aircraft file (or a file whose root element is <planet>) with the
// children semimajor_axis (or equatorial_radius), semiminor_axis (or polar_radius),
// rotation_rate, GM and J2; every child is optional and defaults to WGS-84. libfdm supports the
// WGS-84 ellipsoid itself or a sphere (semimajor = semiminor axis) of any radius; another
// ellipsoid is refused at load with an error naming the file and line.
#pragma once

#include <Eigen/Core>

#include "fdm/earth.hpp"

namespace fdm::internal {

struct Planet {
  double semimajor_axis_m = kWgs84SemiMajorAxis_m;
  double semiminor_axis_m = kWgs84SemiMinorAxis_m;
  double rotation_rate_rad_s = kWgs84RotationRate_rad_s;
  double gm_m3_s2 = kWgs84GravitationalParameter_m3_s2;
  double j2 = kWgs84J2;

  // True when a sphere (a == b) rather than the WGS-84 ellipsoid.
  bool spherical() const { return semimajor_axis_m == semiminor_axis_m; }
  // True when the gravitation is WGS-84's (GM, J2 and a), so the library's own functions apply.
  bool wgs84_gravitation() const {
    return gm_m3_s2 == kWgs84GravitationalParameter_m3_s2 && j2 == kWgs84J2 &&
           semimajor_axis_m == kWgs84SemiMajorAxis_m;
  }
};

// Geodetic position (and sine/cosine of the latitude) of an ECEF point on this planet. On a
// sphere the latitude is geocentric and the height is measured from the sphere.
GeodeticSolution planet_geodetic(const Planet& planet, const Eigen::Vector3d& r_ecef_m);
// The same in two parts: the height and sin/cos of the latitude (position.lat_rad and lon_rad
// left 0), then the two angles (two atan2 calls) filled into that solution. Together they give
// planet_geodetic()'s result bit for bit; the model publishes the angles only when read.
// (The ellipsoid dispatch is inline; the sphere's part is sphere_geodetic_without_angles.)
inline GeodeticSolution planet_geodetic_without_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m);
void planet_geodetic_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m, GeodeticSolution& solution);

// WGS-84 parts of fdm::geodetic_solution_from_ecef (earth.cpp), split as above.
GeodeticSolution wgs84_geodetic_without_angles(const Eigen::Vector3d& p_ecef_m);
void wgs84_geodetic_angles(const Eigen::Vector3d& p_ecef_m, GeodeticSolution& solution);
// wgs84_geodetic_without_angles() started from the latitude of `solution` (sin_lat, cos_lat; a
// nearby point's, e.g. the last step's): one round of the fixed-point map from there and a Newton
// correction, within about an ulp of the full solution. Returns false, leaving `solution` as it
// was, when the start is more than 1e-6 rad from the solution (or not finite), for the caller to
// use the full solution.
bool wgs84_geodetic_near(const Eigen::Vector3d& p_ecef_m, GeodeticSolution& solution);
// planet_geodetic_without_angles() on a spherical planet.
GeodeticSolution sphere_geodetic_without_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m);

inline GeodeticSolution planet_geodetic_without_angles(const Planet& planet, const Eigen::Vector3d& r_ecef_m) {
  if (!planet.spherical()) return wgs84_geodetic_without_angles(r_ecef_m);
  return sphere_geodetic_without_angles(planet, r_ecef_m);
}

// planet_geodetic_without_angles() for a point near the one `solution` holds (near: true when it
// holds a solution at all): on the ellipsoid from its latitude (wgs84_geodetic_near), else, or
// when that start is too far, the full solution.
inline void planet_geodetic_near(const Planet& planet, const Eigen::Vector3d& r_ecef_m, bool near,
                                 GeodeticSolution& solution) {
  if (near && !planet.spherical() && wgs84_geodetic_near(r_ecef_m, solution)) return;
  solution = planet_geodetic_without_angles(planet, r_ecef_m);
}

// ECEF position of a geodetic point on this planet.
Eigen::Vector3d planet_ecef(const Planet& planet, const GeodeticPosition& position);

// Gravitational attraction (no centrifugal term) at r, ECEF or ECI components: GM / r^2 with the
// planet's J2 term (when with_j2 and J2 != 0), as fdm::gravitation_ecef() with the planet's GM, J2
// and equatorial radius.
// Inline: the WGS-84 case is fdm::gravitation_ecef() (inline in fdm/earth.hpp); another planet's
// gravitation is planet_gravitation_general().
Eigen::Vector3d planet_gravitation_general(const Planet& planet, const Eigen::Vector3d& r_m, bool with_j2);
inline Eigen::Vector3d planet_gravitation(const Planet& planet, const Eigen::Vector3d& r_m, bool with_j2) {
  if (planet.wgs84_gravitation()) {
    return gravitation_ecef(r_m, with_j2 ? GravitationModel::J2 : GravitationModel::Spherical);
  }
  return planet_gravitation_general(planet, r_m, with_j2);
}

}  // namespace fdm::internal
