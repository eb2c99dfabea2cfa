/// @file
/// WGS-84 conversions between geodetic position / local north-east-down (NED) quantities and the
/// DIS world frame (geocentric ECEF: X through latitude 0 longitude 0, Z through the north pole),
/// and between NED Euler angles (heading, pitch, roll) and the DIS orientation (psi, theta, phi:
/// the Z-Y-X Euler angles of the body relative to the geocentric axes).
#pragma once

#include "dis/entity_state.hpp"

namespace dis {

/// Geodetic position: latitude and longitude [rad], height above the WGS-84 ellipsoid [m].
struct Geodetic {
  double latitude_rad{0.0};
  double longitude_rad{0.0};
  double height_m{0.0};
};

/// Euler angles in the local NED frame [rad] (true heading, pitch up positive, roll right).
struct NedEuler {
  double heading_rad{0.0};
  double pitch_rad{0.0};
  double roll_rad{0.0};
};

/// @return the geocentric position of `g` [m].
Vec3d geodetic_to_ecef(const Geodetic& g);
/// @return the geodetic position of a geocentric point (iterative, better than 1 mm).
Geodetic ecef_to_geodetic(const Vec3d& p_m);
/// @return the geocentric components of the local NED vector (n, e, d) at latitude/longitude.
Vec3d ned_to_ecef(double latitude_rad, double longitude_rad, const Vec3d& ned);
/// @return the local NED components (n, e, d) of a geocentric vector at latitude/longitude.
Vec3d ecef_to_ned(double latitude_rad, double longitude_rad, const Vec3d& ecef);
/// @return DIS psi, theta, phi (as x, y, z) [rad] of a body with NED Euler angles `e` at
///         latitude/longitude.
Vec3d dis_orientation_from_ned(double latitude_rad, double longitude_rad, const NedEuler& e);
/// @return NED Euler angles of a body with DIS orientation psi/theta/phi (x, y, z) [rad].
NedEuler ned_from_dis_orientation(double latitude_rad, double longitude_rad, const Vec3d& psi_theta_phi);

}  // namespace dis
