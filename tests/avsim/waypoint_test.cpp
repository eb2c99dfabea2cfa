// Waypoint mode flown on the default UAV: a six-waypoint route with a fly-over and a loiter
// action, and route switching by waypoint number.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <map>
#include <vector>

#include "flight_helpers.hpp"

using namespace avsim_test;
using avsim::CommandResult;
using avsim::Waypoint;

namespace {

Waypoint relative_wp(int number, double north_m, double east_m, double alt_m = std::nan("")) {
  Waypoint w;
  w.number = number;
  w.position_type = avsim::PositionType::Relative;
  w.north_m = north_m;
  w.east_m = east_m;
  w.altitude_m = alt_m;
  return w;
}

}  // namespace

TEST_CASE("six-waypoint mission with a fly-over and a loiter action: short-turn waypoints passed "
          "within 250 m, fly-over within 30 m", "[avsim][waypoint]") {
  auto v = make_vehicle();
  const auto& s0 = v->truth();
  LocalNe frame(s0.latitude_geod_rad, s0.longitude_rad);
  avsim::Mission m;
  m.origin_latitude_rad = s0.latitude_geod_rad;
  m.origin_longitude_rad = s0.longitude_rad;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "survey";
  r.waypoints.push_back(relative_wp(1, 3000, 0));
  r.waypoints.push_back(relative_wp(2, 3000, 3000));
  r.waypoints.back().turn_type = avsim::TurnType::FlyOver;
  r.waypoints.push_back(relative_wp(3, 0, 4000, 1050));
  avsim::WaypointAction loiter;
  loiter.type = avsim::WaypointActionType::Loiter;
  loiter.loiter.radius_m = 450;
  loiter.loiter.direction = avsim::LoiterDirection::Clockwise;
  loiter.loiter_turns = 1.0;
  r.waypoints.back().actions.push_back(loiter);
  r.waypoints.push_back(relative_wp(4, -2000, 2000, 1100));
  r.waypoints.push_back(relative_wp(5, -2000, -1500));
  r.waypoints.back().speed_m_s = 45.0;
  r.waypoints.push_back(relative_wp(6, 0, -2500));
  avsim::WaypointAction payload;
  payload.type = avsim::WaypointActionType::Payload;
  payload.target_id = 2;
  payload.command = 7;
  r.waypoints.back().actions.push_back(payload);
  REQUIRE(v->set_mission(m) == CommandResult::Accepted);
  REQUIRE(v->command_waypoint(1) == CommandResult::Accepted);
  CHECK(v->mode() == avsim::FlightMode::Waypoint);
  CHECK(v->navigation_status().to_waypoint == 1);
  CHECK(v->navigation_status().next_waypoint == 2);

  std::map<int, double> closest;
  std::vector<int> order;
  double loiter_start = -1, loiter_end = -1, max_alt_4 = 0;
  double from_to_next_ok = true;
  std::vector<avsim::ActionEvent> events;
  fly(*v, 900.0, [&](avsim::Vehicle& x) {
    const auto& s = x.truth();
    const double n = frame.north(s.latitude_geod_rad), e = frame.east(s.longitude_rad);
    for (const auto& w : r.waypoints) {
      const double d = std::hypot(n - w.north_m, e - w.east_m);
      auto it = closest.find(w.number);
      if (it == closest.end() || d < it->second) closest[w.number] = d;
    }
    const auto& ns = x.navigation_status();
    if (order.empty() || order.back() != ns.last_reached_waypoint) {
      if (ns.last_reached_waypoint != 0) order.push_back(ns.last_reached_waypoint);
      // At each arrival the from/to/next report moves on by one.
      if (ns.to_waypoint != 0 && !ns.in_waypoint_action) {
        from_to_next_ok = from_to_next_ok && ns.from_waypoint == ns.last_reached_waypoint &&
                          ns.to_waypoint == ns.last_reached_waypoint + 1;
      }
    }
    if (ns.in_waypoint_action && loiter_start < 0) loiter_start = x.time_s();
    if (!ns.in_waypoint_action && loiter_start > 0 && loiter_end < 0) loiter_end = x.time_s();
    if (ns.to_waypoint == 5) max_alt_4 = std::max(max_alt_4, s.altitude_msl_m);
    for (auto& ev : x.take_action_events()) events.push_back(ev);
  });
  for (const auto& [num, d] : closest) std::printf("[mission] waypoint %d closest %.1f m\n", num, d);
  std::printf("[mission] loiter action %.0f s .. %.0f s (%.0f s), altitude at wp 4 %.1f m\n",
              loiter_start, loiter_end, loiter_end - loiter_start, max_alt_4);
  REQUIRE(order == std::vector<int>{1, 2, 3, 4, 5, 6});
  CHECK(from_to_next_ok);
  for (int num : {1, 3, 4, 5, 6}) {
    INFO("waypoint " << num);
    CHECK(closest[num] < 250.0);
  }
  CHECK(closest[2] < 30.0);  // fly-over
  // One loiter turn of radius 450 m at about 42 m/s takes about 67 s (plus entry).
  CHECK(loiter_end - loiter_start > 60.0);
  CHECK(loiter_end - loiter_start < 200.0);
  CHECK(std::abs(max_alt_4 - 1100.0) < 10.0);
  REQUIRE(events.size() == 1);
  CHECK(events[0].waypoint == 6);
  CHECK(events[0].action.type == avsim::WaypointActionType::Payload);
  CHECK(events[0].action.command == 7);
  // End of the route: loitering at the last waypoint.
  CHECK(v->navigation_status().route_finished);
  const auto& s = v->truth();
  const double d_last = std::hypot(frame.north(s.latitude_geod_rad) - 0.0,
                                   frame.east(s.longitude_rad) + 2500.0);
  CHECK(std::abs(d_last - v->navigation_status().loiter.radius_m) < 50.0);
}

TEST_CASE("commanding a waypoint of another route switches route and flies on from there",
          "[avsim][waypoint]") {
  auto v = make_vehicle();
  const auto& s0 = v->truth();
  LocalNe frame(s0.latitude_geod_rad, s0.longitude_rad);
  avsim::Mission m;
  m.origin_latitude_rad = s0.latitude_geod_rad;
  m.origin_longitude_rad = s0.longitude_rad;
  avsim::Route& a = m.routes.emplace_back();
  a.name = "A";
  a.waypoints = {relative_wp(1, 3000, 0), relative_wp(2, 6000, 0), relative_wp(3, 9000, 0)};
  avsim::Route& b = m.routes.emplace_back();
  b.name = "B";
  b.waypoints = {relative_wp(11, 0, 3000), relative_wp(12, 2000, 3000), relative_wp(13, 2000, 6000)};
  b.waypoints[2].next_waypoint = 11;  // closed route
  REQUIRE(v->set_mission(m) == CommandResult::Accepted);
  REQUIRE(v->command_waypoint(1) == CommandResult::Accepted);
  CHECK(v->navigation_status().route_name == "A");
  fly(*v, 30.0);
  CHECK(v->command_waypoint(99) == CommandResult::UnknownWaypoint);
  CHECK(v->navigation_status().route_name == "A");
  REQUIRE(v->command_waypoint(12) == CommandResult::Accepted);
  CHECK(v->navigation_status().route_index == 1);
  CHECK(v->navigation_status().route_name == "B");
  CHECK(v->navigation_status().to_waypoint == 12);
  CHECK(v->navigation_status().next_waypoint == 13);
  std::vector<int> order;
  fly(*v, 500.0, [&](avsim::Vehicle& x) {
    const int last = x.navigation_status().last_reached_waypoint;
    if (last != 0 && (order.empty() || order.back() != last)) order.push_back(last);
  });
  std::printf("[route switch] waypoints reached after the switch:");
  for (int n : order) std::printf(" %d", n);
  std::printf("\n");
  REQUIRE(order.size() >= 3);
  CHECK(order[0] == 12);
  CHECK(order[1] == 13);
  CHECK(order[2] == 11);  // next_waypoint closes route B
  CHECK(std::find(order.begin(), order.end(), 2) == order.end());
}

TEST_CASE("invalid missions are refused naming route, waypoint and slot", "[avsim][waypoint]") {
  auto v = make_vehicle();
  avsim::Mission m;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "bad";
  r.waypoints = {relative_wp(1, 100, 0), relative_wp(1, 200, 0)};
  CHECK(v->set_mission(m) == CommandResult::Invalid);
  CHECK_THAT(v->last_command_error(), Catch::Contains("waypoint number 1"));
  r.waypoints[1].number = 2;
  r.waypoints[1].next_waypoint = 7;
  CHECK(v->set_mission(m) == CommandResult::Invalid);
  CHECK_THAT(v->last_command_error(), Catch::Contains("next_waypoint"));
  CHECK(v->command_waypoint(1) == CommandResult::NoMission);
}

TEST_CASE("a waypoint's own acceptance radius decides where it is reached", "[avsim][waypoint]") {
  // A single waypoint 3 km straight ahead (end of route, so no turn): reached where the distance to
  // it first drops below its own acceptance radius, 800 m here, far more than the vehicle default.
  const avsim::VehicleConfig cfg = tactical_config();
  auto v = make_vehicle();
  const auto& s0 = v->truth();
  LocalNe frame(s0.latitude_geod_rad, s0.longitude_rad);
  avsim::Mission m;
  m.origin_latitude_rad = s0.latitude_geod_rad;
  m.origin_longitude_rad = s0.longitude_rad;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "one";
  r.waypoints.push_back(relative_wp(1, 3000, 0));
  r.waypoints.back().acceptance_radius_m = 800.0;
  REQUIRE(v->set_mission(m) == CommandResult::Accepted);
  REQUIRE(v->command_waypoint(1) == CommandResult::Accepted);
  double reached_at_m = -1.0;
  fly(*v, 120.0, [&](avsim::Vehicle& x) {
    if (reached_at_m >= 0.0 || x.navigation_status().waypoints_reached == 0) return;
    const auto& s = x.truth();
    reached_at_m = std::hypot(frame.north(s.latitude_geod_rad) - 3000.0, frame.east(s.longitude_rad));
  });
  std::printf("[acceptance radius] reached at %.1f m (radius 800 m, vehicle default %.1f m)\n",
              reached_at_m, cfg.acceptance_radius_m);
  REQUIRE(std::isfinite(reached_at_m));
  // One 0.02 s step at ~42 m/s moves under 1 m: reached just inside 800 m.
  CHECK(reached_at_m <= 800.0);
  CHECK(reached_at_m > 795.0);
}
