// WGS-84 / spherical Earth geodesy, frame rotations and gravitation. See fdm/earth.hpp.
#include "fdm/earth.hpp"


#include <cmath>

#include "kernels/kernels.hpp"
#include "planet_impl.hpp"

namespace fdm {
namespace {

constexpr double kA = kWgs84SemiMajorAxis_m;
constexpr double kB = kWgs84SemiMinorAxis_m;
constexpr double kE2 = kWgs84EccentricitySquared;
constexpr double kEp2 = kE2 / (1.0 - kE2);  // second eccentricity squared
constexpr double kOmega = kWgs84RotationRate_rad_s;

double prime_vertical(double sin_lat) { return kA / std::sqrt(1.0 - kE2 * sin_lat * sin_lat); }

// The height above the ellipsoid of the point (p, z) (distance from the axis, height above the
// equator plane) at the latitude whose sine and cosine are s and c: h = p c + z s - a^2 / N, valid
// at every latitude, evaluated as c (p - N c) + s (z - N (1 - e^2) s) so that the large terms
// cancel first.
double ellipsoid_height_m(double p, double z, double s, double c) {
  const double n = prime_vertical(s);
  return c * (p - n * c) + s * (z - n * (1.0 - kE2) * s);
}

}  // namespace

std::string_view to_string(EarthModel model) {
  switch (model) {
    case EarthModel::Wgs84Ellipsoid:
      return "Wgs84Ellipsoid";
    case EarthModel::Sphere:
      return "Sphere";
  }
  return "unknown EarthModel";
}

std::string_view to_string(GravitationModel model) {
  switch (model) {
    case GravitationModel::Spherical:
      return "Spherical";
    case GravitationModel::J2:
      return "J2";
  }
  return "unknown GravitationModel";
}

Eigen::Vector3d ecef_from_geodetic(const GeodeticPosition& position, EarthModel model) {
  const double sl = std::sin(position.lat_rad);
  const double cl = std::cos(position.lat_rad);
  const double so = std::sin(position.lon_rad);
  const double co = std::cos(position.lon_rad);
  if (model == EarthModel::Sphere) {
    const double r = kSphereEarthRadius_m + position.alt_m;
    return Eigen::Vector3d(r * cl * co, r * cl * so, r * sl);
  }
  const double n = prime_vertical(sl);
  const double rp = (n + position.alt_m) * cl;
  return Eigen::Vector3d(rp * co, rp * so, (n * (1.0 - kE2) + position.alt_m) * sl);
}

GeodeticPosition geodetic_from_ecef(const Eigen::Vector3d& p_ecef_m, EarthModel model) {
  return geodetic_solution_from_ecef(p_ecef_m, model).position;
}

GeodeticSolution geodetic_solution_from_ecef(const Eigen::Vector3d& p_ecef_m, EarthModel model) {
  if (model == EarthModel::Wgs84Ellipsoid) {
    GeodeticSolution solution = internal::wgs84_geodetic_without_angles(p_ecef_m);
    internal::wgs84_geodetic_angles(p_ecef_m, solution);
    return solution;
  }
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double p = std::sqrt(x * x + y * y);  // no overflow for any physical position
  GeodeticSolution solution;
  GeodeticPosition& out = solution.position;
  out.lon_rad = (p == 0.0) ? 0.0 : std::atan2(y, x);
  const double r = std::hypot(p, z);
  out.lat_rad = (p == 0.0 && z == 0.0) ? 0.0 : std::atan2(z, p);
  out.alt_m = r - kSphereEarthRadius_m;
  if (r > 0.0) {
    solution.sin_lat = z / r;
    solution.cos_lat = p / r;
  }
  return solution;
}

namespace internal {

GeodeticSolution wgs84_geodetic_without_angles(const Eigen::Vector3d& p_ecef_m) {
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double p = std::sqrt(x * x + y * y);  // no overflow for any physical position
  GeodeticSolution solution;
  GeodeticPosition& out = solution.position;
  // p == 0 and z == 0 (one test: a sum of two non-negative numbers is 0 only when both are; NaN
  // fails it as it fails both).
  if (p + std::abs(z) == 0.0) {
    out.alt_m = -kB;
    return solution;
  }
  // Bowring's initial latitude (from the parametric latitude u), then the exact fixed-point
  // relation tan(lat) = (z + e^2 N sin(lat)) / p, iterated on (sin, cos) without trigonometric
  // calls; it contracts by about e^2 per iteration and is well defined at the poles (p = 0).
  // The (sine, cosine) pairs are kept as kernels::Pair, the sine in the low lane: every lane does
  // the scalar formula's own operations in its order (the cosine's "p - X" as p + (-X), which is
  // the same IEEE operation), so the results are those of the scalar code bit for bit.
  namespace k = kernels;
  const k::Pair zp = k::make(z, p);
  const k::Pair v = k::make(kA, kB) * zp;  // (a z, b p)
  const k::Pair v2 = v * v;
  const double ru = std::sqrt(k::low(v2) + k::high(v2));
  const k::Pair scu = v / k::splat(ru);  // (sin u, cos u)
  // (e'^2 b su^3, -(e^2 a cu^3)), each as ((k u) u) u.
  const k::Pair w = k::make(kEp2 * kB, -(kE2 * kA)) * scu * scu * scu;
  const k::Pair syx = zp + w;  // (z + ..., p - ...)
  const k::Pair syx2 = syx * syx;
  double r = std::sqrt(k::low(syx2) + k::high(syx2));
  k::Pair sc = syx / k::splat(r);  // (s, c)
  const double pp = p * p;
  for (int i = 0; i < 20; ++i) {
    const double s = k::low(sc);
    const double n = prime_vertical(s);
    const double sy = z + kE2 * n * s;
    r = std::sqrt(sy * sy + pp);
    const k::Pair next = k::make(sy, p) / k::splat(r);
    const k::Pair d = k::abs(next - sc);
    const double change = k::low(d) + k::high(d);
    sc = next;
    if (!(change > 5e-16)) break;  // a few ulp; also leaves on NaN
  }
  const double s = k::low(sc);
  const double c = k::high(sc);
  out.alt_m = ellipsoid_height_m(p, z, s, c);
  solution.sin_lat = s;
  solution.cos_lat = c;
  return solution;
}

bool wgs84_geodetic_near(const Eigen::Vector3d& p_ecef_m, GeodeticSolution& solution) {
  // The latitude lat* solves lat = g(lat), g(lat) = atan((z + e^2 N(lat) sin(lat)) / p), the map
  // the full solution iterates. From the nearby lat0 one round gives lat1 = g(lat0), off by
  // g' (lat* - lat0) with g' <= e^2; the Newton step for lat - g(lat) = 0 adds
  // eps = (lat1 - lat0) g' / (1 - g'), g'(lat) = e^2 N cos(lat) cos(g(lat)) / (W^2 r) (p = r cos g)
  // taken half way between lat0 and lat1 (cos(lat) as the mean of the two cosines; N, W and r, which
  // change e^2 times slower, at lat0). What is left is of order e^4 (lat1 - lat0)^2, below 5e-17
  // rad for a start within 1e-6 rad (a sweep finds the result as close to the exact latitude as
  // the full solution is).
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double p = std::sqrt(x * x + y * y);
  const double s0 = solution.sin_lat;
  const double c0 = solution.cos_lat;
  const double w2 = 1.0 - kE2 * s0 * s0;
  const double n0 = kA / std::sqrt(w2);
  const double sy = z + kE2 * n0 * s0;
  const double r = std::sqrt(sy * sy + p * p);
  const double s1 = sy / r;
  const double c1 = p / r;
  // sin and cos of lat1 - lat0 (times the start's norm): within 1e-6 rad, and (s0, c0) a unit
  // vector to 1e-12 (so a start that is no latitude's sine and cosine is refused); NaN fails.
  const double d = s1 * c0 - c1 * s0;
  const double dc = c1 * c0 + s1 * s0;
  if (!(std::abs(d) < 1e-6 && std::abs(dc - 1.0) < 1e-12)) return false;
  const double g1 = kE2 * n0 * (0.5 * (c0 + c1)) * c1 / (w2 * r);
  const double eps = d * g1 / (1.0 - g1);
  const double s = s1 + eps * c1;
  const double c = c1 - eps * s1;
  GeodeticPosition& out = solution.position;
  out = GeodeticPosition{};
  out.alt_m = ellipsoid_height_m(p, z, s, c);
  solution.sin_lat = s;
  solution.cos_lat = c;
  return true;
}

void wgs84_geodetic_angles(const Eigen::Vector3d& p_ecef_m, GeodeticSolution& solution) {
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double p = std::sqrt(x * x + y * y);
  GeodeticPosition& out = solution.position;
  out.lon_rad = (p == 0.0) ? 0.0 : std::atan2(y, x);
  out.lat_rad = (p == 0.0 && z == 0.0) ? 0.0 : std::atan2(solution.sin_lat, solution.cos_lat);
}

}  // namespace internal

double geocentric_latitude_rad(const Eigen::Vector3d& p_ecef_m) {
  return std::atan2(p_ecef_m.z(), std::hypot(p_ecef_m.x(), p_ecef_m.y()));
}

double geocentric_latitude_rad(const GeodeticPosition& position, EarthModel model) {
  if (model == EarthModel::Sphere) return position.lat_rad;
  return geocentric_latitude_rad(ecef_from_geodetic(position, model));
}

double geocentric_radius_m(const GeodeticPosition& position, EarthModel model) {
  return ecef_from_geodetic(position, model).norm();
}

double meridian_radius_m(double lat_rad, EarthModel model) {
  if (model == EarthModel::Sphere) return kSphereEarthRadius_m;
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - kE2 * s * s;
  return kA * (1.0 - kE2) / (w2 * std::sqrt(w2));
}

double prime_vertical_radius_m(double lat_rad, EarthModel model) {
  if (model == EarthModel::Sphere) return kSphereEarthRadius_m;
  return prime_vertical(std::sin(lat_rad));
}

Eigen::Vector3d geodetic_rates(const GeodeticPosition& position, const Eigen::Vector3d& vel_ned_m_s,
                               EarthModel model) {
  const double m = meridian_radius_m(position.lat_rad, model);
  const double n = prime_vertical_radius_m(position.lat_rad, model);
  const double c = std::cos(position.lat_rad);
  const double lon_dot = std::abs(c) < 1e-12 ? 0.0 : vel_ned_m_s.y() / ((n + position.alt_m) * c);
  return Eigen::Vector3d(vel_ned_m_s.x() / (m + position.alt_m), lon_dot, -vel_ned_m_s.z());
}

Eigen::Matrix3d R_ecef_from_ned(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad);
  const double co = std::cos(lon_rad);
  Eigen::Matrix3d r;
  // columns: North, East, Down in ECEF
  // clang-format off
  r << -sl * co, -so, -cl * co,
       -sl * so,  co, -cl * so,
             cl, 0.0,      -sl;
  // clang-format on
  return r;
}

// R_eci_from_ecef, R_ecef_from_eci and gravitation_ecef are inline in fdm/earth.hpp.

Eigen::Vector3d centrifugal_ecef(const Eigen::Vector3d& p_ecef_m) {
  const double w2 = kOmega * kOmega;
  return Eigen::Vector3d(w2 * p_ecef_m.x(), w2 * p_ecef_m.y(), 0.0);
}

Eigen::Vector3d gravity_ecef(const Eigen::Vector3d& p_ecef_m, GravitationModel model) {
  return gravitation_ecef(p_ecef_m, model) + centrifugal_ecef(p_ecef_m);
}

}  // namespace fdm
