// Payloads and players in a World built from a scenario: a payload waypoint action that starts a
// stare when the waypoint is reached, tracking a convoy vehicle by id, refusals through the
// SimulatedVehicle, and the scenario's "players" key with its errors.
#include <catch2/catch.hpp>

#include <cmath>

#include "avsim/scenario.hpp"
#include "flight_helpers.hpp"
#include "test_paths.hpp"
#include "avsim/vehicle_config.hpp"

using namespace avsim_test;

namespace {

const char* kScenario = R"({
  "name": "eoir",
  "end_s": 300,
  "terrain": { "elevation_m": 400 },
  "vehicles": [ {
    "id": "uav-1",
    "config": "vehicles/tactical_uav_eoir.json",
    "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                 "airspeed_m_s": 41.7, "heading_deg": 0, "terrain_elevation_m": 400 },
    "mission": { "routes": [ { "name": "search", "waypoints": [
      { "number": 1, "north_m": 1500, "east_m": 0, "altitude_m": 1000 },
      { "number": 2, "north_m": 3500, "east_m": 0, "altitude_m": 1000,
        "actions": [ { "type": "payload", "payload": {
          "station": 1, "mode": "active", "pointing": "stare",
          "stare": { "north_m": 4500, "east_m": 800 }, "eo_hfov_deg": 5 } } ] },
      { "number": 3, "north_m": 8000, "east_m": 0, "altitude_m": 1000 } ] } ] }
  } ],
  "players": [
    { "id": "convoy", "identity": "truck", "side": "hostile", "kind": "ground_vehicle",
      "route": [ { "north_m": 2000, "east_m": -2000 }, { "north_m": 2000, "east_m": 3000 } ],
      "speed_m_s": 15, "height_agl_m": 1.5, "count": 3, "interval_s": 4 },
    { "id": "sam-site", "identity": "SA-8", "side": "hostile", "kind": "stationary",
      "route": [ { "north_m": 6000, "east_m": 500 } ] }
  ]
})";

double distance_m(double lat1, double lon1, double h1, double lat2, double lon2, double h2) {
  return (fdm::ecef_from_geodetic({lat1, lon1, h1}) - fdm::ecef_from_geodetic({lat2, lon2, h2})).norm();
}

}  // namespace

TEST_CASE("world payloads: a payload waypoint action starts the stare when the waypoint is reached", "[avsim][payload]") {
  const avsim::Scenario s = avsim::parse_scenario(kScenario, "eoir.json", test_paths::source_dir() / "data");
  REQUIRE(s.players.size() == 4);
  CHECK(s.players[1].id == "convoy-2");
  CHECK(s.players[1].start_s == 4.0);
  CHECK(s.players[3].kind == avsim::PlayerKind::StationaryTarget);
  REQUIRE(s.vehicles[0].config.payloads.size() == 1);
  avsim::World w = avsim::build_world(s);
  avsim::SimulatedVehicle& v = w.vehicle(0);
  const avsim::Gimbal* g = v.payloads().find(1);
  REQUIRE(g != nullptr);
  const LocalNe ne(47.0 * kDeg, 8.0 * kDeg);
  const double lat = ne.lat_of(4500.0), lon = ne.lon_of(800.0);
  bool reached = false;
  double worst_m = 0.0, reached_at_s = 0.0;
  int valid = 0;
  while (w.time_s() < 150.0) {
    w.step();
    const int last = v.vehicle().navigation_status().last_reached_waypoint;
    if (!reached) {
      if (last == 2) {  // the action is applied in the step that reaches the waypoint
        reached = true;
        reached_at_s = w.time_s();
        CHECK(g->status().mode == avsim::GimbalMode::Active);
        CHECK(g->status().pointing == avsim::PointingMode::LatLonSlaved);
      } else {
        CHECK(g->status().mode == avsim::GimbalMode::Standby);  // nothing before waypoint 2
      }
      continue;
    }
    if (w.time_s() < reached_at_s + 5.0) continue;  // slewing from the stow position
    const avsim::GimbalStatus& st = g->status();
    if (st.outside_field_of_regard) continue;
    REQUIRE(st.image_valid);
    worst_m = std::max(worst_m, distance_m(st.image_latitude_rad, st.image_longitude_rad,
                                           st.image_altitude_m, lat, lon, 400.0));
    ++valid;
  }
  INFO("worst " << worst_m << " m over " << valid << " steps");
  REQUIRE(reached);
  CHECK(valid > 1000);
  CHECK(worst_m < 15.0);
  CHECK(g->status().eo_hfov_rad == Approx(5.0 * kDeg));
  CHECK(g->status().accepted_commands == 1);

  // The players drove: the convoy's first truck 15 m/s east, the others 4 s apart.
  const avsim::PlayerState& c1 = w.players().find("convoy-1")->state();
  const avsim::PlayerState& c2 = w.players().find("convoy-2")->state();
  const double east0 = ne.east(s.players[0].route[0].longitude_rad);
  CHECK(ne.east(c1.longitude_rad) - east0 == Approx(15.0 * 150.0).margin(1.0));
  CHECK(ne.east(c1.longitude_rad) - ne.east(c2.longitude_rad) == Approx(60.0).margin(1.0));
  CHECK(c1.altitude_m == Approx(401.5));
}

TEST_CASE("world payloads: tracking a player by id, refusals through the vehicle", "[avsim][payload]") {
  const avsim::Scenario s = avsim::parse_scenario(kScenario, "eoir.json", test_paths::source_dir() / "data");
  avsim::World w = avsim::build_world(s);
  avsim::SimulatedVehicle& v = w.vehicle(0);
  avsim::PayloadCommand c;
  c.mode = avsim::GimbalMode::Active;
  c.pointing = avsim::PointingMode::TargetSlaved;
  c.target_id = "ghost";
  CHECK(v.command_payload(c) == avsim::PayloadCommandResult::UnknownTarget);
  c.station = 3;
  c.target_id = "convoy-2";
  CHECK(v.command_payload(c) == avsim::PayloadCommandResult::NoSuchStation);
  CHECK(v.payloads().refused_commands() == 1);
  CHECK(v.payloads().find(1)->status().refused_commands == 1);
  CHECK(v.payloads().find(1)->status().mode == avsim::GimbalMode::Standby);  // unchanged
  c.station = 1;
  REQUIRE(v.command_payload(c) == avsim::PayloadCommandResult::Accepted);
  double worst_rad = 0.0;
  // Until 35 s: the vehicle (flying north) is then still 500 m short of the road. Flying over
  // the target brings the LOS through the nadir, where an azimuth/elevation gimbal cannot
  // follow (the azimuth would have to turn 180 deg at once): the keyhole of every such turret.
  while (w.time_s() < 35.0) {
    w.step();
    if (w.time_s() < 8.0) continue;
    const avsim::GimbalStatus& st = v.payloads().find(1)->status();
    const avsim::PlayerState& t = w.players().find("convoy-2")->state();
    const fdm::ModelState& tr = v.vehicle().truth();
    const Eigen::Vector3d to = (fdm::R_ecef_from_ned(tr.latitude_geod_rad, tr.longitude_rad).transpose() *
                                (fdm::ecef_from_geodetic({t.latitude_rad, t.longitude_rad, t.altitude_m}) -
                                 tr.position_ecef_m)).normalized();
    const double e = std::atan2(to.cross(st.los_ned).norm(), to.dot(st.los_ned));
    worst_rad = std::max(worst_rad, e);
    REQUIRE_FALSE(st.target_lost);
  }
  CHECK(worst_rad < 0.5 * 1.0 * 0.5625 * kDeg);  // inside the narrowest (EO) FOV
  // The vehicle itself can be tracked by another vehicle's payload through the same lookup.
  CHECK(w.targets().find_target("uav-1").has_value());
  CHECK_FALSE(w.targets().find_target("nobody").has_value());
  // A player cannot take a vehicle's id.
  avsim::PlayerSetup dup;
  dup.id = "uav-1";
  dup.route = {{0.8, 0.1, 0.0}};
  CHECK_THROWS_WITH(w.add_player(dup), Catch::Contains("already used by a vehicle"));
}

TEST_CASE("scenario players: errors name the path", "[avsim][payload]") {
  const auto data = test_paths::source_dir() / "data";
  auto with_players = [](const std::string& players) {
    return std::string(R"({"vehicles": [{"id": "a", "initial": {"latitude_deg": 47, "longitude_deg": 8,
      "altitude_m": 1000, "airspeed_m_s": 40}}], "players": )") + players + "}";
  };
  CHECK_THROWS_WITH(avsim::parse_scenario(with_players(R"([{"id": "t"}])"), "p.json", data),
                    Catch::Contains("p.json: players[0].route: is required"));
  CHECK_THROWS_WITH(avsim::parse_scenario(with_players(R"([{"id": "t", "route": [{"north_m": 0}], "side": "blue"}])"), "p.json", data),
                    Catch::Contains("players[0].side: unknown value 'blue'"));
  CHECK_THROWS_WITH(avsim::parse_scenario(with_players(R"([{"id": "a", "route": [{"north_m": 0}]}])"), "p.json", data),
                    Catch::Contains("player id 'a' is used twice"));
  CHECK_THROWS_WITH(avsim::parse_scenario(with_players(R"([{"id": "t", "route": [{"north_m": 0}], "speed_m_s": 900}])"), "p.json", data),
                    Catch::Contains("players[0].speed_m_s"));
  const std::string bad_action = R"({"vehicles": [{"id": "a", "initial": {"latitude_deg": 47, "longitude_deg": 8,
      "altitude_m": 1000, "airspeed_m_s": 40}, "mission": {"routes": [{"waypoints": [{"number": 1,
      "north_m": 100, "actions": [{"type": "payload", "payload": {"station": 1, "pointing": "stare"}}]}]}]}}]})";
  CHECK_THROWS_WITH(avsim::parse_scenario(bad_action, "m.json", data),
                    Catch::Contains("payload.stare': is required"));
}

TEST_CASE("world payloads: the nearest target to a ground point", "[avsim][payload]") {
  const avsim::Scenario s = avsim::parse_scenario(kScenario, "eoir.json", test_paths::source_dir() / "data");
  avsim::World w = avsim::build_world(s);
  const LocalNe ne(47.0 * kDeg, 8.0 * kDeg);
  const avsim::TargetSource& t = w.targets();
  // sam-site at north 6000, east 500 (the scenario's spherical offsets: within a few metres)
  auto near_sam = t.nearest_target(ne.lat_of(5990.0), ne.lon_of(520.0), "uav-1", 200.0);
  REQUIRE(near_sam.has_value());
  CHECK(*near_sam == "sam-site");
  CHECK_FALSE(t.nearest_target(ne.lat_of(5000.0), ne.lon_of(-5000.0), "uav-1", 200.0).has_value());
  // the vehicle itself is excluded, another id is not
  CHECK_FALSE(t.nearest_target(47.0 * kDeg, 8.0 * kDeg, "uav-1", 50.0).has_value());
  CHECK(t.nearest_target(47.0 * kDeg, 8.0 * kDeg, "", 50.0) == std::optional<std::string>("uav-1"));
}

TEST_CASE("vehicle data files: bad payload entries are errors naming the file and key", "[avsim][payload]") {
  test_paths::ScratchDir dir("avsim_payload_cfg");
  auto load = [&](const std::string& payloads) {
    return avsim::load_vehicle_config(dir.write("v.json", "{ \"payloads\": " + payloads + " }"));
  };
  CHECK(load(R"([{ "station": 2, "eo": null }])").payloads.at(0).eo.present == false);
  CHECK_THROWS_WITH(load(R"([{ "station": 40 }])"), Catch::Contains("v.json: key 'payloads[0].station': must be an integer 1..32"));
  CHECK_THROWS_WITH(load(R"([{ "station": 1, "zoom": 3 }])"), Catch::Contains("payloads[0].zoom': unknown key"));
  CHECK_THROWS_WITH(load(R"([{ "station": 1 }, { "station": 1 }])"), Catch::Contains("station 1 is used twice"));
  CHECK_THROWS_WITH(load(R"([{ "eo": { "hfov_deg": [30, 1] } }])"), Catch::Contains("eo.min_hfov_rad"));
  CHECK_THROWS_WITH(load(R"([{ "elevation_deg": [10, -90] }])"), Catch::Contains("min_elevation_rad"));
  CHECK_THROWS_WITH(load(R"([{ "eo": null, "ir": null }])"), Catch::Contains("at least one camera"));
  CHECK_THROWS_WITH(load(R"([{ "initial_mode": "on" }])"), Catch::Contains("unknown value 'on'"));
  CHECK_THROWS_WITH(load(R"([{ "max_rate_deg_s": 0 }])"), Catch::Contains("max_rate_rad_s = 0"));
  CHECK_THROWS_WITH(load(R"({ "station": 1 })"), Catch::Contains("must be an array"));
}
