// Players with a turn radius (avsim/players.hpp turn_radius_m): the track through a route point
// is an arc tangent to both legs, so position and heading are continuous; without one the
// player turns at once (as before); bad radii are refused naming the slot.
#include <catch2/catch.hpp>
#include <cmath>

#include "avsim/players.hpp"
#include "avsim/vehicle_config.hpp"
#include "fdm/earth.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLat0 = 0.82, kLon0 = 0.14;

double north_m(double lat) { return (lat - kLat0) * fdm::meridian_radius_m(kLat0); }
double east_m(double lon) { return (lon - kLon0) * fdm::prime_vertical_radius_m(kLat0) * std::cos(kLat0); }
avsim::RoutePoint at(double n, double e) {
  return {kLat0 + n / fdm::meridian_radius_m(kLat0),
          kLon0 + e / (fdm::prime_vertical_radius_m(kLat0) * std::cos(kLat0)), 100.0};
}
double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

TEST_CASE("players: a turn radius rounds the corner with an arc; position and heading stay "
          "continuous", "[avsim][players]") {
  for (const double radius : {0.0, 30.0}) {
    avsim::PlayerSetup s;
    s.id = "truck";
    s.route = {at(0.0, 0.0), at(0.0, 1000.0), at(1000.0, 1000.0)};  // east, then north (left)
    s.speed_m_s = 15.0;
    s.turn_radius_m = radius;
    avsim::PlayerSet set;
    set.add(s);
    double prev_n = 0.0, prev_e = 0.0, prev_h = set.at(0).state().heading_rad;
    double max_jump_m = 0.0, max_turn_rad = 0.0, closest_m = 1e9;
    for (int i = 0; i < 8000; ++i) {
      set.step(0.02);
      const avsim::PlayerState& p = set.at(0).state();
      const double n = north_m(p.latitude_rad), e = east_m(p.longitude_rad);
      REQUIRE(std::isfinite(n));
      REQUIRE(std::isfinite(p.heading_rad));
      max_jump_m = std::max(max_jump_m, std::hypot(n - prev_n, e - prev_e));
      max_turn_rad = std::max(max_turn_rad, std::abs(wrap_pi(p.heading_rad - prev_h)));
      closest_m = std::min(closest_m, std::hypot(n - 0.0, e - 1000.0));
      prev_n = n;
      prev_e = e;
      prev_h = p.heading_rad;
    }
    const avsim::PlayerState& end = set.at(0).state();
    CHECK(end.finished);
    CHECK(max_jump_m < 15.0 * 0.02 * 1.01);  // never faster than its speed
    if (radius == 0.0) {
      CHECK(max_turn_rad == Approx(kPi / 2).margin(1e-9));  // the old instant turn
      CHECK(closest_m < 0.31);                               // through the route point
    } else {
      // At most speed / radius per step (0.5 rad/s), and it cuts the corner by R (sqrt 2 - 1).
      CHECK(max_turn_rad < 15.0 / radius * 0.02 * 1.05);
      CHECK(closest_m == Approx(radius * (std::sqrt(2.0) - 1.0)).margin(0.3));
    }
    CHECK(std::abs(wrap_pi(end.heading_rad)) < 1e-9);  // north on the last leg
  }
  avsim::PlayerSetup bad;
  bad.id = "x";
  bad.route = {at(0.0, 0.0)};
  bad.turn_radius_m = -1.0;
  CHECK_THROWS_WITH(avsim::Player(bad), Catch::Contains("turn_radius_m = -1"));
}
