// The geodetic solution started from a nearby latitude (the model's per-step path: one round of
// the fixed-point map from the last step's latitude and a Newton step) against the full solution
// (Bowring's start and the iteration to convergence): within a few units in the last place over
// the ellipsoid, and refused when the start is too far or not a latitude's sine and cosine.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include "fdm/earth.hpp"
#include "planet_impl.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Distance in units of 2^-53 (half an ulp of 1, the ulp of [0.5, 1)): sines and cosines are
// compared in absolute terms, as the latitude they stand for.
double units_of_2m53(double a, double b) { return std::abs(a - b) / std::ldexp(1.0, -53); }

struct Worst {
  double sin_cos = 0.0;  // [2^-53]
  double alt_m = 0.0;
  double lat_rad = 0.0;
  int refused = 0;
  int compared = 0;
};

// The solution at p started from the full solution at `start`, compared with the full one at p.
void compare(const Eigen::Vector3d& p, const Eigen::Vector3d& start, Worst& w) {
  const fdm::internal::Planet wgs84{};
  const fdm::GeodeticSolution full = fdm::internal::planet_geodetic_without_angles(wgs84, p);
  fdm::GeodeticSolution near = fdm::internal::planet_geodetic_without_angles(wgs84, start);
  if (!fdm::internal::wgs84_geodetic_near(p, near)) {
    ++w.refused;
    return;
  }
  ++w.compared;
  w.sin_cos = std::max({w.sin_cos, units_of_2m53(near.sin_lat, full.sin_lat),
                        units_of_2m53(near.cos_lat, full.cos_lat)});
  w.alt_m = std::max(w.alt_m, std::abs(near.position.alt_m - full.position.alt_m));
  w.lat_rad = std::max(w.lat_rad, std::abs(std::atan2(near.sin_lat, near.cos_lat) -
                                           std::atan2(full.sin_lat, full.cos_lat)));
  CHECK(near.position.lat_rad == 0.0);  // the angles are filled in later, as for the full one
  CHECK(near.position.lon_rad == 0.0);
}

}  // namespace

TEST_CASE("wgs84_geodetic_near: within 4 * 2^-53 in sin/cos of the latitude and 4e-9 m in height "
          "of the full solution, starts up to 9e-7 rad away, poles to poles, -10 km..1000 km",
          "[fdm][earth]") {
  Worst w;
  for (double lat = -90.0; lat <= 90.0; lat += 0.1) {
    for (double lon = -180.0; lon <= 180.0; lon += 47.0) {
      for (double h : {-10000.0, 0.0, 152.4, 3048.7, 11000.0, 86000.0, 1.0e6}) {
        const Eigen::Vector3d p = fdm::ecef_from_geodetic({lat * kDeg, lon * kDeg, h});
        for (double d : {0.0, 1e-12, -3e-9, 4e-8, -1.5e-7, 4e-7, -9e-7}) {
          compare(p, fdm::ecef_from_geodetic({lat * kDeg + d, lon * kDeg, h + 1e6 * d}), w);
        }
      }
    }
  }
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50000; ++k) {
    const fdm::GeodeticPosition at{0.5 * std::numbers::pi * u(g), std::numbers::pi * u(g), 5000.0 + 5000.0 * u(g)};
    const Eigen::Vector3d p = fdm::ecef_from_geodetic(at);
    const Eigen::Vector3d step(3.0 * u(g), 3.0 * u(g), 3.0 * u(g));  // up to 5.2 m from the last point
    compare(p, p + step, w);
  }
  INFO("compared " << w.compared << ", refused " << w.refused << ": sin/cos " << w.sin_cos
                   << " * 2^-53, height " << w.alt_m << " m, latitude " << w.lat_rad << " rad");
  CHECK(w.compared > 300000);
  // Near the poles the latitude moves by more than 1e-6 rad for some of the displaced starts
  // (the latitude of a point 1e6 * d metres higher and d rad further), nowhere else.
  CHECK(w.refused < w.compared / 100);
  CHECK(w.sin_cos <= 4.0);
  CHECK(w.alt_m <= 4e-9);
  CHECK(w.lat_rad <= 5e-16);
}

TEST_CASE("wgs84_geodetic_near: refuses a start over 1e-6 rad away, a start that is no unit "
          "vector, the centre and NaN, leaving the solution as it was",
          "[fdm][earth]") {
  const fdm::internal::Planet wgs84{};
  const Eigen::Vector3d p = fdm::ecef_from_geodetic({0.7, 0.2, 1000.0});
  auto refused = [&](const Eigen::Vector3d& at, fdm::GeodeticSolution start) {
    fdm::GeodeticSolution s = start;
    const bool ok = fdm::internal::wgs84_geodetic_near(at, s);
    const bool unchanged = std::memcmp(&s, &start, sizeof s) == 0 ||
                           (std::isnan(start.sin_lat) && std::isnan(s.sin_lat));
    return !ok && unchanged;
  };
  fdm::GeodeticSolution far = fdm::internal::planet_geodetic_without_angles(
      wgs84, fdm::ecef_from_geodetic({0.7 + 3e-6, 0.2, 1000.0}));
  CHECK(refused(p, far));
  fdm::GeodeticSolution zero;
  zero.sin_lat = 0.0;
  zero.cos_lat = 0.0;
  CHECK(refused(fdm::ecef_from_geodetic({0.0, 0.2, 1000.0}), zero));
  fdm::GeodeticSolution long_vector;  // the right direction, 1e-9 too long
  long_vector.sin_lat = std::sin(0.7) * (1.0 + 1e-9);
  long_vector.cos_lat = std::cos(0.7) * (1.0 + 1e-9);
  CHECK(refused(p, long_vector));
  fdm::GeodeticSolution opposite;  // the other pole, seen from near the north pole
  opposite.sin_lat = -1.0;
  opposite.cos_lat = 0.0;
  CHECK(refused(fdm::ecef_from_geodetic({0.5 * std::numbers::pi - 1e-9, 0.2, 1000.0}), opposite));
  const fdm::GeodeticSolution good = fdm::internal::planet_geodetic_without_angles(wgs84, p);
  CHECK(refused(Eigen::Vector3d::Zero(), good));
  CHECK(refused(Eigen::Vector3d(std::nan(""), 1.0, 1.0), good));
  fdm::GeodeticSolution nan_start;
  nan_start.sin_lat = std::nan("");
  CHECK(refused(p, nan_start));
  // planet_geodetic_near falls back to the full solution in each case.
  fdm::GeodeticSolution s = far;
  fdm::internal::planet_geodetic_near(wgs84, p, true, s);
  CHECK(std::memcmp(&s, &good, sizeof s) == 0);
  s = zero;
  fdm::internal::planet_geodetic_near(wgs84, p, false, s);
  CHECK(std::memcmp(&s, &good, sizeof s) == 0);
}

TEST_CASE("planet_geodetic_near on a sphere: always the full (geocentric) solution", "[fdm][earth]") {
  fdm::internal::Planet sphere;
  sphere.semimajor_axis_m = sphere.semiminor_axis_m = 6371000.0;
  const Eigen::Vector3d p(3.0e6, 4.0e6, 5.0e6);
  fdm::GeodeticSolution s = fdm::internal::planet_geodetic_without_angles(sphere, p + Eigen::Vector3d(1, 0, 0));
  fdm::internal::planet_geodetic_near(sphere, p, true, s);
  const fdm::GeodeticSolution full = fdm::internal::planet_geodetic_without_angles(sphere, p);
  CHECK(std::memcmp(&s, &full, sizeof s) == 0);
}
