// Waypoint turns on the default UAV: fly-by (short turn) and flyover at 60 to 180 degrees, in
// still air and in a 10 m/s wind. Each run flies a 4 km leg north to waypoint 1, turns there and
// flies a 5 km leg to waypoint 2; the next leg's cross-track error is measured from 30 % of its
// length on, the closest passage of waypoint 1 against what the turn geometry predicts.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <limits>
#include <vector>

#include "flight_helpers.hpp"

using namespace avsim_test;
using avsim::CommandResult;
using avsim::Waypoint;

namespace {

constexpr double kFirstLeg_m = 4000.0;
constexpr double kSecondLeg_m = 5000.0;

Waypoint relative_wp(int number, double north_m, double east_m, avsim::TurnType type) {
  Waypoint w;
  w.number = number;
  w.position_type = avsim::PositionType::Relative;
  w.north_m = north_m;
  w.east_m = east_m;
  w.turn_type = type;
  return w;
}

struct TurnRun {
  double rms_m{0.0};           // cross-track RMS over the next leg from 30 % of its length
  double max_after_m{0.0};     // largest cross-track error over that part
  double overshoot_m{0.0};     // largest excursion beyond the next leg, after the turn path
  double closest_m{0.0};       // closest passage of waypoint 1
  int samples{0};
  avsim::TurnReport turn{};
  bool reached_2{false};
};

// Turn `angle_deg` to the right at waypoint 1 (a right turn for positive angles).
TurnRun fly_turn(double angle_deg, avsim::TurnType type, double wind_from_deg, double wind_m_s) {
  auto v = make_vehicle();
  if (wind_m_s > 0.0) v->model().wind().set_steady_wind_from(wind_from_deg * kDeg, wind_m_s);
  const auto& s0 = v->truth();
  LocalNe frame(s0.latitude_geod_rad, s0.longitude_rad);
  const double a = angle_deg * kDeg;
  const double n1 = kFirstLeg_m, e1 = 0.0;
  const double tn = std::cos(a), te = std::sin(a);  // direction of the second leg
  avsim::Mission m;
  m.origin_latitude_rad = s0.latitude_geod_rad;
  m.origin_longitude_rad = s0.longitude_rad;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "turn";
  r.waypoints.push_back(relative_wp(1, n1, e1, type));
  r.waypoints.push_back(relative_wp(2, n1 + kSecondLeg_m * tn, e1 + kSecondLeg_m * te,
                                    avsim::TurnType::ShortTurn));
  REQUIRE(v->set_mission(m) == CommandResult::Accepted);
  REQUIRE(v->command_waypoint(1) == CommandResult::Accepted);
  TurnRun out;
  out.closest_m = std::numeric_limits<double>::infinity();
  double sum2 = 0.0;
  bool turned = false;
  fly(*v, 1.2 * (kFirstLeg_m + kSecondLeg_m) / 40.0 + 120.0, [&](avsim::Vehicle& x) {
    const auto& s = x.truth();
    const double n = frame.north(s.latitude_geod_rad), e = frame.east(s.longitude_rad);
    out.closest_m = std::min(out.closest_m, std::hypot(n - n1, e - e1));
    const auto& ns = x.navigation_status();
    if (ns.turn.waypoint == 1 && !turned) {
      turned = true;
      out.turn = ns.turn;
    }
    if (ns.last_reached_waypoint == 2) out.reached_2 = true;
    if (ns.to_waypoint != 2) return;
    const double along = (n - n1) * tn + (e - e1) * te;
    const double cross = -(n - n1) * te + (e - e1) * tn;  // right of the second leg positive
    if (!ns.in_turn) {
      // Beyond the leg: on the side away from the turn's centre (left for a right turn).
      out.overshoot_m = std::max(out.overshoot_m, -cross);
    }
    if (along >= 0.3 * kSecondLeg_m && along <= kSecondLeg_m - 200.0) {
      sum2 += cross * cross;
      out.max_after_m = std::max(out.max_after_m, std::abs(cross));
      ++out.samples;
    }
  });
  out.rms_m = out.samples > 0 ? std::sqrt(sum2 / out.samples) : std::nan("");
  std::printf("[turn] %s %5.0f deg wind %4.1f m/s from %3.0f: R %.0f m anticipation %.0f m, "
              "passage %.1f m (predicted %.1f, %s), join %.0f m; next leg RMS %.2f m, max %.2f m, "
              "overshoot %.1f m\n",
              type == avsim::TurnType::FlyOver ? "flyover" : "fly-by ", angle_deg, wind_m_s,
              wind_from_deg, out.turn.radius_m, out.turn.anticipation_m, out.closest_m,
              out.turn.passage_distance_m, out.turn.tangent_arc ? "arc" : "join path",
              out.turn.join_distance_m, out.rms_m, out.max_after_m, out.overshoot_m);
  return out;
}

}  // namespace

TEST_CASE("fly-by turns of 60 to 180 deg roll out on the next leg in still air, passing the "
          "waypoint as the turn geometry predicts (tangent arc up to 120 deg, flown over beyond)",
          "[avsim][waypoint][turn]") {
  for (double angle : {60.0, 90.0, 120.0, 150.0, 180.0}) {
    INFO("turn " << angle << " deg");
    const TurnRun t = fly_turn(angle, avsim::TurnType::ShortTurn, 0.0, 0.0);
    REQUIRE(t.samples > 100);
    REQUIRE(std::isfinite(t.rms_m));
    CHECK(t.rms_m < 10.0);
    CHECK(t.turn.waypoint == 1);
    CHECK(t.turn.turn_angle_rad == Approx(angle * kDeg).margin(0.01));
    // Turn radius: (V + W)^2 / (g tan(0.8 bank limit)) at about 42 m/s and 35 deg: ~340 m.
    CHECK(t.turn.radius_m > 250.0);
    CHECK(t.turn.radius_m < 450.0);
    const double R = t.turn.radius_m;
    if (angle <= 120.0) {
      // The tangent arc: anticipation R tan(turn / 2), passage R (1 / cos(turn / 2) - 1).
      CHECK(t.turn.tangent_arc);
      CHECK(t.turn.anticipation_m == Approx(R * std::tan(0.5 * angle * kDeg)).epsilon(1e-6));
      CHECK(t.turn.passage_distance_m ==
            Approx(R * (1.0 / std::cos(0.5 * angle * kDeg) - 1.0)).epsilon(1e-3));
      CHECK(std::abs(t.closest_m - t.turn.passage_distance_m) < 0.1 * t.turn.passage_distance_m);
    } else {
      // Sharper than a fly-by may be: flown over, then back onto the leg.
      CHECK_FALSE(t.turn.tangent_arc);
      CHECK(t.turn.anticipation_m == 0.0);
      CHECK(t.closest_m < 10.0);
    }
    CHECK(t.overshoot_m < 10.0);  // no overshoot of the next leg
  }
}

TEST_CASE("fly-by turns of 60 to 180 deg hold the next leg in a 10 m/s wind",
          "[avsim][waypoint][turn]") {
  for (double angle : {60.0, 90.0, 120.0, 150.0, 180.0}) {
    for (double from : {90.0, 180.0 + angle}) {  // across the first leg; a tailwind on the next
      INFO("turn " << angle << " deg, wind from " << from << " deg");
      const TurnRun t = fly_turn(angle, avsim::TurnType::ShortTurn, from, 10.0);
      REQUIRE(t.samples > 100);
      REQUIRE(std::isfinite(t.rms_m));
      CHECK(t.rms_m < 20.0);
      // The radius allows for the wind: (V + 10)^2 rather than V^2.
      CHECK(t.turn.radius_m > 420.0);
      CHECK(std::abs(t.closest_m - t.turn.passage_distance_m) <
            std::max(0.1 * t.turn.passage_distance_m, 15.0));
    }
  }
}

TEST_CASE("flyover turns pass over the waypoint, then return onto the next leg",
          "[avsim][waypoint][turn]") {
  for (double angle : {60.0, 90.0, 120.0, 150.0, 180.0}) {
    INFO("turn " << angle << " deg");
    const TurnRun t = fly_turn(angle, avsim::TurnType::FlyOver, 0.0, 0.0);
    REQUIRE(t.samples > 100);
    CHECK(t.closest_m < 10.0);
    CHECK(t.rms_m < 10.0);
    CHECK_FALSE(t.turn.tangent_arc);
    CHECK(t.turn.anticipation_m == 0.0);
    CHECK(t.turn.passage_distance_m == 0.0);
  }
  const TurnRun w = fly_turn(120.0, avsim::TurnType::FlyOver, 90.0, 10.0);
  CHECK(w.closest_m < 20.0);
  CHECK(w.rms_m < 20.0);
}

namespace {

// Flies a closed route of the given corner points (north, east) for `seconds`; returns the
// cross-track RMS over the middle 40 % to 95 % of every leg flown and the order of waypoints.
struct ClosedRoute {
  double rms_m{0.0};
  double worst_m{0.0};
  double off_route_m{0.0};  // largest distance from the route's polygon, whole flight after 60 s
  std::vector<int> order;
};

ClosedRoute fly_closed(const std::vector<std::pair<double, double>>& corners, double seconds) {
  auto v = make_vehicle();
  const auto& s0 = v->truth();
  LocalNe frame(s0.latitude_geod_rad, s0.longitude_rad);
  avsim::Mission m;
  m.origin_latitude_rad = s0.latitude_geod_rad;
  m.origin_longitude_rad = s0.longitude_rad;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "closed";
  for (std::size_t k = 0; k < corners.size(); ++k) {
    r.waypoints.push_back(relative_wp(static_cast<int>(k + 1), corners[k].first,
                                      corners[k].second, avsim::TurnType::ShortTurn));
  }
  r.waypoints.back().next_waypoint = 1;
  REQUIRE(v->set_mission(m) == CommandResult::Accepted);
  REQUIRE(v->command_waypoint(1) == CommandResult::Accepted);
  ClosedRoute out;
  double sum2 = 0.0;
  int n = 0;
  fly(*v, seconds, [&](avsim::Vehicle& x) {
    const auto& ns = x.navigation_status();
    if (ns.last_reached_waypoint != 0 &&
        (out.order.empty() || out.order.back() != ns.last_reached_waypoint)) {
      out.order.push_back(ns.last_reached_waypoint);
    }
    if (x.time_s() > 60.0) {
      const auto& s = x.truth();
      const double pn = frame.north(s.latitude_geod_rad), pe = frame.east(s.longitude_rad);
      double best = 1e12;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const auto& a = corners[k];
        const auto& b = corners[(k + 1) % corners.size()];
        const double dn = b.first - a.first, de = b.second - a.second;
        const double u = std::clamp(((pn - a.first) * dn + (pe - a.second) * de) /
                                        (dn * dn + de * de), 0.0, 1.0);
        best = std::min(best, std::hypot(pn - a.first - u * dn, pe - a.second - u * de));
      }
      out.off_route_m = std::max(out.off_route_m, best);
    }
    if (ns.from_waypoint == 0 || ns.in_turn) return;  // the first leg starts off the route
    const auto& a = corners[static_cast<std::size_t>(ns.from_waypoint - 1)];
    const auto& b = corners[static_cast<std::size_t>(ns.to_waypoint - 1)];
    const auto& s = x.truth();
    const double pn = frame.north(s.latitude_geod_rad) - a.first;
    const double pe = frame.east(s.longitude_rad) - a.second;
    const double ln = b.first - a.first, le = b.second - a.second;
    const double len = std::hypot(ln, le);
    const double along = (pn * ln + pe * le) / len;
    const double cross = (-pn * le + pe * ln) / len;
    if (along < 0.4 * len || along > 0.95 * len) return;
    sum2 += cross * cross;
    out.worst_m = std::max(out.worst_m, std::abs(cross));
    ++n;
  });
  out.rms_m = n > 0 ? std::sqrt(sum2 / n) : std::nan("");
  return out;
}

}  // namespace

TEST_CASE("a closed route with 120 deg turns holds every leg (the case of issue 13)",
          "[avsim][waypoint][turn]") {
  // Equilateral triangle of 3 km sides, flown clockwise twice.
  const ClosedRoute c = fly_closed({{3000, 0}, {1500, 2598}, {0, 0}}, 480.0);
  std::printf("[closed route] 120 deg turns: RMS %.2f m, worst %.2f m, %zu waypoints\n", c.rms_m,
              c.worst_m, c.order.size());
  REQUIRE(c.order.size() >= 5);
  for (std::size_t k = 0; k < c.order.size(); ++k) CHECK(c.order[k] == static_cast<int>(k % 3) + 1);
  CHECK(c.rms_m < 5.0);
  CHECK(c.worst_m < 15.0);
}

TEST_CASE("legs shorter than the turn needs: every waypoint is still reached in order and the "
          "vehicle stays near the route", "[avsim][waypoint][turn]") {
  // A 400 m square: a 90 deg fly-by needs 1 turn radius (~330 m) on each side of a corner.
  const ClosedRoute c = fly_closed({{600, 0}, {600, 400}, {200, 400}, {200, 0}}, 300.0);
  std::printf("[short legs] 400 m square: %zu waypoints reached, at most %.0f m off the route\n",
              c.order.size(), c.off_route_m);
  REQUIRE(c.order.size() >= 8);
  for (std::size_t k = 0; k < c.order.size(); ++k) CHECK(c.order[k] == static_cast<int>(k % 4) + 1);
  // The turn radius (~330 m) is most of a side: the path is a rounded loop about the square.
  CHECK(c.off_route_m < 400.0);
  const ClosedRoute closed = fly_closed({{3000, 0}, {1500, 2598}, {0, 0}}, 480.0);
  CHECK(closed.off_route_m < 340.0);  // the fly-by passage of a 120 deg turn, one radius
}
