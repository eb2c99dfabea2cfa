/// @file
/// Earth geometry, rotation and gravitation: WGS-84 ellipsoid (or a sphere), SI throughout.
///
/// Frames:
///  - ECEF: Earth-centred Earth-fixed; x through (lat 0, lon 0), z through the north pole, y
///    completing a right-handed frame (lon +90 deg east).
///  - ECI: Earth-centred inertial, equal to ECEF at t = 0 and fixed in space; ECEF rotates about
///    the common z axis by the Earth rotation angle theta = omega t (positive eastward).
///  - NED: local North-East-Down at a geodetic point (Down along the ellipsoid normal, i.e.
///  opposite
///    to the geodetic "up"; on the Sphere model along minus the radius).
/// Latitudes and longitudes are radians; latitude is geodetic unless named geocentric. Altitude
/// is height above the ellipsoid (or above the sphere).
///
/// Constants are the WGS-84 defining parameters (NIMA TR8350.2). J2 is the dynamic form factor
/// derived from them for the WGS-84 normal gravity field (TR8350.2: J2 = 1.08262982131e-3,
/// i.e. -sqrt(5) times C20 of the ellipsoid). The EGM96 geoid value 1.0826267e-3 (used by JSBSim)
/// differs by 3e-9, i.e. < 1e-11 relative in the gravitation: the choice is invisible at
/// flight-simulation accuracy.
///
/// All functions are pure, allocation-free and never throw.
///
/// Example:
/// @code
///   fdm::GeodeticPosition here{.lat_rad = 0.8, .lon_rad = 0.1, .alt_m = 1000.0};
///   Eigen::Vector3d p_ecef_m = fdm::ecef_from_geodetic(here);
///   Eigen::Vector3d g_ecef_m_s2 = fdm::gravity_ecef(p_ecef_m);            // J2 + centrifugal
///   Eigen::Vector3d g_ned_m_s2 = fdm::R_ecef_from_ned(here).transpose() * g_ecef_m_s2;
/// @endcode
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string_view>

namespace fdm {

/// WGS-84 semi-major axis (equatorial radius) a [m].
inline constexpr double kWgs84SemiMajorAxis_m = 6378137.0;
/// WGS-84 flattening f (dimensionless).
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;
/// WGS-84 semi-minor axis b = a (1 - f) [m].
inline constexpr double kWgs84SemiMinorAxis_m = kWgs84SemiMajorAxis_m * (1.0 - kWgs84Flattening);
/// WGS-84 first eccentricity squared e^2 = f (2 - f) (dimensionless).
inline constexpr double kWgs84EccentricitySquared = kWgs84Flattening * (2.0 - kWgs84Flattening);
/// WGS-84 Earth gravitational constant GM (atmosphere included) [m^3/s^2].
inline constexpr double kWgs84GravitationalParameter_m3_s2 = 3.986004418e14;
/// WGS-84 nominal mean angular velocity of the Earth omega [rad/s].
inline constexpr double kWgs84RotationRate_rad_s = 7.292115e-5;
/// WGS-84 ellipsoid dynamic form factor J2 (dimensionless), see the file comment.
inline constexpr double kWgs84J2 = 1.08262982131e-3;
/// Radius of the spherical Earth model [m]: the WGS-84 equatorial radius, as JSBSim's spherical
/// Earth uses (20 925 650 ft).
inline constexpr double kSphereEarthRadius_m = kWgs84SemiMajorAxis_m;

/// Shape used for geodesy (geodetic <-> ECEF, NED axes, radii of curvature).
enum class EarthModel {
  Wgs84Ellipsoid,  ///< WGS-84 ellipsoid (default).
  Sphere,          ///< Sphere of radius kSphereEarthRadius_m: geodetic latitude = geocentric.
};

/// @return "Wgs84Ellipsoid" or "Sphere".
std::string_view to_string(EarthModel model);

/// Gravitation model.
enum class GravitationModel {
  Spherical,  ///< Point mass, GM / r^2 toward the centre.
  J2,         ///< Point mass plus the J2 zonal term (oblateness).
};

/// @return "Spherical" or "J2".
std::string_view to_string(GravitationModel model);

/// A position in geodetic coordinates.
struct GeodeticPosition {
  double lat_rad{0.0};  ///< Geodetic latitude, positive north, [-pi/2, pi/2] [rad].
  double lon_rad{0.0};  ///< Longitude, positive east, (-pi, pi] on output [rad].
  double alt_m{0.0};    ///< Height above the ellipsoid (or sphere) [m].
};

/// ECEF position of a geodetic point.
/// @param position geodetic latitude, longitude and height.
/// @param model ellipsoid or sphere.
/// @return position in ECEF [m].
Eigen::Vector3d ecef_from_geodetic(const GeodeticPosition& position,
                                   EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Geodetic coordinates of an ECEF position. On the ellipsoid: Bowring's initial value followed by
/// a fixed-point iteration of (sin lat, cos lat) until they change by less than 5e-16 (at most
/// 20 iterations, typically 1 to 5), then a cancellation-friendly height formula valid at the
/// poles. The iteration itself converges far below the double resolution of ECEF coordinates
/// (4.7e-10 m rounding at 6.4e6 m); measured against a long-double reference from -10 km to
/// 1000 km height, the height is within 3e-9 m and the latitude within 5e-16 rad (3e-9 m), i.e.
/// 1e-9 m is reached up to 2-3 units in the last place of the inputs. At geostationary distance
/// round trips agree within 5e-8 m. At the Earth's centre returns lat 0, lon 0, alt -b.
/// @param p_ecef_m position in ECEF [m].
/// @param model ellipsoid or sphere.
/// @return geodetic latitude, longitude (atan2(y, x), 0 on the polar axis) and height.
GeodeticPosition geodetic_from_ecef(const Eigen::Vector3d& p_ecef_m,
                                    EarthModel model = EarthModel::Wgs84Ellipsoid);

/// A geodetic position together with the sine and cosine of its latitude, as the conversion
/// from ECEF finds them (for building NED axes without trigonometric calls).
struct GeodeticSolution {
  GeodeticPosition position;  ///< as geodetic_from_ecef() returns it
  double sin_lat{0.0};        ///< sine of position.lat_rad (to about 1 ulp) [-]
  double cos_lat{1.0};        ///< cosine of position.lat_rad (to about 1 ulp), >= 0 [-]
};

/// geodetic_from_ecef(), also giving the sine and cosine of the latitude: the normalised
/// (z + e^2 N sin(lat), p) pair of the final iteration (on the sphere z/r and p/r), which agree
/// with std::sin/std::cos of the returned latitude to about one unit in the last place.
/// @param p_ecef_m position in ECEF [m].
/// @param model ellipsoid or sphere.
/// @return the position, the same bits as geodetic_from_ecef(), and sin/cos of its latitude.
GeodeticSolution geodetic_solution_from_ecef(const Eigen::Vector3d& p_ecef_m,
                                             EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Geocentric latitude of an ECEF position, atan2(z, sqrt(x^2 + y^2)).
/// @param p_ecef_m position in ECEF [m].
/// @return geocentric latitude [rad].
double geocentric_latitude_rad(const Eigen::Vector3d& p_ecef_m);

/// Geocentric latitude of a geodetic point (on the Sphere model equal to the geodetic latitude).
/// @param position geodetic point.
/// @param model ellipsoid or sphere.
/// @return geocentric latitude [rad].
double geocentric_latitude_rad(const GeodeticPosition& position,
                               EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Distance from the Earth's centre of a geodetic point.
/// @param position geodetic point.
/// @param model ellipsoid or sphere.
/// @return geocentric radius [m].
double geocentric_radius_m(const GeodeticPosition& position,
                           EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Meridian radius of curvature M = a (1 - e^2) / (1 - e^2 sin^2 lat)^1.5 (sphere: R).
/// @param lat_rad geodetic latitude [rad].
/// @param model ellipsoid or sphere.
/// @return M [m].
double meridian_radius_m(double lat_rad, EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Prime-vertical radius of curvature N = a / sqrt(1 - e^2 sin^2 lat) (sphere: R).
/// @param lat_rad geodetic latitude [rad].
/// @param model ellipsoid or sphere.
/// @return N [m].
double prime_vertical_radius_m(double lat_rad, EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Rates of geodetic latitude, longitude and height from a velocity relative to the Earth in NED:
/// lat_dot = v_n / (M + h), lon_dot = v_e / ((N + h) cos lat), h_dot = -v_d.
/// At the poles (cos lat < 1e-12) lon_dot is returned as 0.
/// @param position current geodetic point.
/// @param vel_ned_m_s velocity relative to the Earth (ECEF-fixed), NED axes [m/s].
/// @param model ellipsoid or sphere.
/// @return (lat_dot [rad/s], lon_dot [rad/s], alt_dot [m/s]).
Eigen::Vector3d geodetic_rates(const GeodeticPosition& position, const Eigen::Vector3d& vel_ned_m_s,
                               EarthModel model = EarthModel::Wgs84Ellipsoid);

/// Rotation taking NED components at a geodetic point to ECEF components: its columns are the
/// North, East and Down unit vectors expressed in ECEF. (The transpose is R_ned_from_ecef.)
/// Latitude is geodetic (on the Sphere model, geodetic = geocentric).
/// @param lat_rad geodetic latitude [rad].
/// @param lon_rad longitude [rad].
/// @return R_ecef_from_ned (orthonormal, det +1).
Eigen::Matrix3d R_ecef_from_ned(double lat_rad, double lon_rad);

/// Overload taking a geodetic position (its altitude is not used).
/// @param position geodetic point.
/// @return R_ecef_from_ned.
inline Eigen::Matrix3d R_ecef_from_ned(const GeodeticPosition& position) {
  return R_ecef_from_ned(position.lat_rad, position.lon_rad);
}

/// Earth rotation angle at a time since the ECI/ECEF alignment epoch, theta = omega t.
/// @param time_s time since alignment [s].
/// @return theta [rad] (not wrapped).
inline double earth_rotation_angle_rad(double time_s) { return kWgs84RotationRate_rad_s * time_s; }

/// Rotation taking ECEF components to ECI components for an Earth rotation angle theta
/// (a rotation about z by +theta).
/// @param earth_rotation_angle_rad theta [rad].
/// @return R_eci_from_ecef.
inline Eigen::Matrix3d R_eci_from_ecef(double earth_rotation_angle_rad) {
  const double s = std::sin(earth_rotation_angle_rad);
  const double c = std::cos(earth_rotation_angle_rad);
  Eigen::Matrix3d r;
  // clang-format off
  r << c, -s, 0.0,
       s,  c, 0.0,
     0.0, 0.0, 1.0;
  // clang-format on
  return r;
}

/// Rotation taking ECI components to ECEF components, the transpose of R_eci_from_ecef() (built
/// directly: the same entries).
/// @param earth_rotation_angle_rad theta [rad].
/// @return R_ecef_from_eci.
inline Eigen::Matrix3d R_ecef_from_eci(double earth_rotation_angle_rad) {
  const double s = std::sin(earth_rotation_angle_rad);
  const double c = std::cos(earth_rotation_angle_rad);
  Eigen::Matrix3d r;
  // clang-format off
  r <<  c,   s, 0.0,
       -s,   c, 0.0,
      0.0, 0.0, 1.0;
  // clang-format on
  return r;
}

/// Earth angular velocity vector (0, 0, omega), the same in ECI and ECEF components [rad/s].
/// @return omega_ecef_rad_s.
inline Eigen::Vector3d earth_angular_velocity_rad_s() {
  return Eigen::Vector3d(0.0, 0.0, kWgs84RotationRate_rad_s);
}

/// Gravitational acceleration (attraction only, no centrifugal term), ECEF components.
///  - Spherical: -GM r / |r|^3.
///  - J2: a_x = -GM x / r^3 [1 + 1.5 J2 (a/r)^2 (1 - 5 z^2/r^2)], same for y,
///        a_z = -GM z / r^3 [1 + 1.5 J2 (a/r)^2 (3 - 5 z^2/r^2)].
/// The formula is valid in ECI too (J2 is symmetric about z). At r = 0 returns zero.
/// @param p_ecef_m position in ECEF (or ECI) [m].
/// @param model Spherical or J2.
/// @return gravitational acceleration [m/s^2], same frame as the input.
inline Eigen::Vector3d gravitation_ecef(const Eigen::Vector3d& p_ecef_m,
                                        GravitationModel model = GravitationModel::J2) {
  const double r2 = p_ecef_m.squaredNorm();
  if (r2 == 0.0) return Eigen::Vector3d::Zero();
  const double r = std::sqrt(r2);
  const double k = -kWgs84GravitationalParameter_m3_s2 / (r2 * r);
  if (model == GravitationModel::Spherical) return k * p_ecef_m;
  const double j = 1.5 * kWgs84J2 * (kWgs84SemiMajorAxis_m * kWgs84SemiMajorAxis_m) / r2;
  const double z2r2 = p_ecef_m.z() * p_ecef_m.z() / r2;
  const double fxy = 1.0 + j * (1.0 - 5.0 * z2r2);
  const double fz = 1.0 + j * (3.0 - 5.0 * z2r2);
  return Eigen::Vector3d(k * p_ecef_m.x() * fxy, k * p_ecef_m.y() * fxy, k * p_ecef_m.z() * fz);
}

/// Centrifugal acceleration of a point fixed in ECEF, -omega x (omega x r) = omega^2 (x, y, 0).
/// @param p_ecef_m position in ECEF [m].
/// @return centrifugal acceleration, ECEF [m/s^2].
Eigen::Vector3d centrifugal_ecef(const Eigen::Vector3d& p_ecef_m);

/// Gravity (what a plumb line feels at rest on the Earth): gravitation plus centrifugal term.
/// @param p_ecef_m position in ECEF [m].
/// @param model gravitation model.
/// @return gravity, ECEF [m/s^2].
Eigen::Vector3d gravity_ecef(const Eigen::Vector3d& p_ecef_m,
                             GravitationModel model = GravitationModel::J2);

}  // namespace fdm
