// The faster Earth functions (inline rotations and gravitation, the planet dispatch inline, the
// geodetic iteration on SSE2 pairs) against the formulas they replace: the same bits for the same
// arguments.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include "fdm/earth.hpp"
#include "planet_impl.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
int differing(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return !same_bits(a.x(), b.x()) + !same_bits(a.y(), b.y()) + !same_bits(a.z(), b.z());
}
int differing(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  int n = 0;
  for (int i = 0; i < 9; ++i) n += !same_bits(a(i), b(i));
  return n;
}

// The former implementations, arithmetic unchanged.
namespace ref {

Eigen::Matrix3d R_eci_from_ecef(double theta) {
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Eigen::Matrix3d R_ecef_from_eci(double theta) { return R_eci_from_ecef(theta).transpose(); }

Eigen::Vector3d gravitation(const Eigen::Vector3d& p, bool j2) {
  constexpr double kA = fdm::kWgs84SemiMajorAxis_m;
  const double r2 = p.squaredNorm();
  if (r2 == 0.0) return Eigen::Vector3d::Zero();
  const double r = std::sqrt(r2);
  const double k = -fdm::kWgs84GravitationalParameter_m3_s2 / (r2 * r);
  if (!j2) return k * p;
  const double j = 1.5 * fdm::kWgs84J2 * (kA * kA) / r2;
  const double z2r2 = p.z() * p.z() / r2;
  const double fxy = 1.0 + j * (1.0 - 5.0 * z2r2);
  const double fz = 1.0 + j * (3.0 - 5.0 * z2r2);
  return Eigen::Vector3d(k * p.x() * fxy, k * p.y() * fxy, k * p.z() * fz);
}

double prime_vertical(double sin_lat) {
  return fdm::kWgs84SemiMajorAxis_m /
         std::sqrt(1.0 - fdm::kWgs84EccentricitySquared * sin_lat * sin_lat);
}

fdm::GeodeticSolution geodetic_without_angles(const Eigen::Vector3d& p_ecef_m) {
  constexpr double kA = fdm::kWgs84SemiMajorAxis_m;
  constexpr double kB = fdm::kWgs84SemiMinorAxis_m;
  constexpr double kE2 = fdm::kWgs84EccentricitySquared;
  constexpr double kEp2 = kE2 / (1.0 - kE2);
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double p = std::sqrt(x * x + y * y);
  fdm::GeodeticSolution solution;
  fdm::GeodeticPosition& out = solution.position;
  if (p == 0.0 && z == 0.0) {
    out.alt_m = -kB;
    return solution;
  }
  const double az = kA * z;
  const double bp = kB * p;
  const double ru = std::sqrt(az * az + bp * bp);
  const double su = az / ru;
  const double cu = bp / ru;
  double sy = z + kEp2 * kB * su * su * su;
  double cx = p - kE2 * kA * cu * cu * cu;
  double r = std::sqrt(sy * sy + cx * cx);
  double s = sy / r;
  double c = cx / r;
  for (int k = 0; k < 20; ++k) {
    const double n = prime_vertical(s);
    sy = z + kE2 * n * s;
    r = std::sqrt(sy * sy + p * p);
    const double s_next = sy / r;
    const double c_next = p / r;
    const double change = std::abs(s_next - s) + std::abs(c_next - c);
    s = s_next;
    c = c_next;
    if (!(change > 5e-16)) break;
  }
  const double n = prime_vertical(s);
  out.alt_m = c * (p - n * c) + s * (z - n * (1.0 - kE2) * s);
  solution.sin_lat = s;
  solution.cos_lat = c;
  return solution;
}

}  // namespace ref

}  // namespace

TEST_CASE("R_ecef_from_eci / R_eci_from_ecef inline: the same entries as before over four turns",
          "[fdm][earth][bits]") {
  int n = 0;
  for (double theta = -4.0 * std::numbers::pi; theta <= 4.0 * std::numbers::pi; theta += 1.3e-3) {
    n += differing(fdm::R_ecef_from_eci(theta), ref::R_ecef_from_eci(theta));
    n += differing(fdm::R_eci_from_ecef(theta), ref::R_eci_from_ecef(theta));
  }
  CHECK(n == 0);
}

TEST_CASE("gravitation_ecef inline and planet_gravitation: the same bits as before, 1e5 "
          "positions from the centre to 4e7 m",
          "[fdm][earth][bits]") {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const fdm::internal::Planet wgs84{};
  int n = 0;
  for (int k = 0; k < 100000; ++k) {
    Eigen::Vector3d p(u(g), u(g), u(g));
    p *= (k % 10 == 0 ? 4.0e7 : 6.5e6);
    if (k % 17 == 0) p.z() = 0.0;
    if (k % 19 == 0) p.x() = p.y() = 0.0;
    n += differing(fdm::gravitation_ecef(p, fdm::GravitationModel::J2), ref::gravitation(p, true));
    n += differing(fdm::gravitation_ecef(p, fdm::GravitationModel::Spherical),
                   ref::gravitation(p, false));
    n += differing(fdm::internal::planet_gravitation(wgs84, p, true), ref::gravitation(p, true));
    n += differing(fdm::internal::planet_gravitation(wgs84, p, false), ref::gravitation(p, false));
  }
  n += differing(fdm::gravitation_ecef(Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  CHECK(n == 0);
  // Another planet goes the general way: GM / r^2 at its radius.
  fdm::internal::Planet moon;
  moon.semimajor_axis_m = moon.semiminor_axis_m = 1737400.0;
  moon.gm_m3_s2 = 4.9048695e12;
  moon.j2 = 0.0;
  const Eigen::Vector3d gm = fdm::internal::planet_gravitation(moon, Eigen::Vector3d(1737400.0, 0, 0), true);
  CHECK(std::abs(gm.x() + 4.9048695e12 / (1737400.0 * 1737400.0)) < 1e-12);
}

TEST_CASE("planet_geodetic_without_angles: the same bits as the former iteration over the "
          "ellipsoid (poles, equator, -10 km..1000 km, the centre)",
          "[fdm][earth][bits]") {
  const fdm::internal::Planet wgs84{};
  int n = 0;
  int compared = 0;
  auto compare = [&](const Eigen::Vector3d& p) {
    const fdm::GeodeticSolution a = fdm::internal::planet_geodetic_without_angles(wgs84, p);
    const fdm::GeodeticSolution b = ref::geodetic_without_angles(p);
    n += !same_bits(a.position.alt_m, b.position.alt_m) + !same_bits(a.sin_lat, b.sin_lat) +
         !same_bits(a.cos_lat, b.cos_lat) + !same_bits(a.position.lat_rad, b.position.lat_rad) +
         !same_bits(a.position.lon_rad, b.position.lon_rad);
    ++compared;
  };
  for (double lat = -90.0; lat <= 90.0; lat += 0.2) {
    for (double lon = -180.0; lon <= 180.0; lon += 23.0) {
      for (double h : {-10000.0, -1.0, 0.0, 0.3, 152.4, 1524.0, 3048.7, 11000.0, 86000.0, 1.0e6}) {
        compare(fdm::ecef_from_geodetic({lat * kDeg, lon * kDeg, h}));
      }
    }
  }
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    compare(fdm::ecef_from_geodetic({0.5 * std::numbers::pi * u(g), std::numbers::pi * u(g),
                                     5000.0 + 5000.0 * u(g)}));
  }
  const double b = fdm::kWgs84SemiMinorAxis_m;
  compare(Eigen::Vector3d(0.0, 0.0, b));
  compare(Eigen::Vector3d(0.0, 0.0, -b - 100.0));
  compare(Eigen::Vector3d(0.0, -0.0, 0.0));
  compare(Eigen::Vector3d(-0.0, 0.0, -0.0));
  compare(Eigen::Vector3d(fdm::kWgs84SemiMajorAxis_m, 0.0, 0.0));
  compare(Eigen::Vector3d(0.0, fdm::kWgs84SemiMajorAxis_m + 1.0, -0.0));
  compare(Eigen::Vector3d(1e-300, 0.0, 0.0));
  compare(Eigen::Vector3d(0.0, 0.0, 1e-300));
  CHECK(compared > 160000);
  CHECK(n == 0);
  const fdm::GeodeticSolution nan_solution = fdm::internal::planet_geodetic_without_angles(
      wgs84, Eigen::Vector3d(std::nan(""), 1.0, 1.0));
  CHECK(std::isnan(nan_solution.position.alt_m));
}

TEST_CASE("planet_geodetic_without_angles on a sphere: height |r| - R, sin/cos of the geocentric "
          "latitude (1e-9 m, 1e-15)",
          "[fdm][earth][bits]") {
  fdm::internal::Planet sphere;
  sphere.semimajor_axis_m = sphere.semiminor_axis_m = 6371000.0;
  const Eigen::Vector3d p(3.0e6, 4.0e6, 5.0e6);
  const fdm::GeodeticSolution s = fdm::internal::planet_geodetic_without_angles(sphere, p);
  CHECK(std::abs(s.position.alt_m - (p.norm() - 6371000.0)) < 1e-9);
  CHECK(std::abs(s.sin_lat - 5.0e6 / p.norm()) < 1e-15);
  CHECK(std::abs(s.cos_lat - 5.0e6 / p.norm()) < 1e-15);  // hypot(3, 4) = 5
  const fdm::GeodeticSolution centre =
      fdm::internal::planet_geodetic_without_angles(sphere, Eigen::Vector3d::Zero());
  CHECK(centre.position.alt_m == -6371000.0);
  CHECK(centre.cos_lat == 1.0);
}
