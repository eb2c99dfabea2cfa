// Scenario files: the shipped ones load with the documented contents; errors name file and path.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "avsim/scenario.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::filesystem::path data_dir() { return test_paths::source_dir() / "data"; }

avsim::Scenario parse(const std::string& text) {
  return avsim::parse_scenario(text, "test.json", data_dir());
}

const char* kMinimal = R"({ "vehicles": [ { "id": "a",
  "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })";

}  // namespace

TEST_CASE("default.json: one tactical_uav, six waypoints, the documented failure timeline and "
          "wind", "[avsim][scenario]") {
  const avsim::Scenario s = avsim::load_scenario(data_dir() / "scenarios" / "default.json");
  CHECK(s.name == "default");
  CHECK(s.world.seed == 4586);
  CHECK(s.world.wind_speed_m_s == 5.0);
  CHECK(s.world.wind_from_rad == Approx(270.0 * kDeg));
  REQUIRE(s.vehicles.size() == 1);
  const avsim::VehicleSetup& v = s.vehicles[0];
  CHECK(v.id == "uav-1");
  CHECK(v.aircraft->name() == "tactical_uav");
  REQUIRE(v.mission);
  REQUIRE(v.mission->routes.size() == 1);
  CHECK(v.mission->routes[0].waypoints.size() == 6);
  CHECK(v.mission->routes[0].waypoints[1].turn_type == avsim::TurnType::FlyOver);
  CHECK(v.mission->routes[0].waypoints[2].actions.size() == 1);
  REQUIRE(v.failures.size() == 3);
  CHECK(v.failures[0].kind == avsim::FailureKind::GpsLoss);
  CHECK((v.failures[0].start_s == 300.0 && v.failures[0].end_s == 420.0));
  CHECK(v.failures[1].kind == avsim::FailureKind::LinkLoss);
  CHECK(v.failures[2].kind == avsim::FailureKind::EngineStop);
  CHECK(v.failures[2].end_s == avsim::kPermanent);
  CHECK(*v.initial.altitude_msl_m == 1000.0);
}

TEST_CASE("default.json flies its mission: at least 3 waypoints reached in 400 s",
          "[avsim][scenario]") {
  const avsim::Scenario s = avsim::load_scenario(data_dir() / "scenarios" / "default.json");
  avsim::World w = avsim::build_world(s);
  w.run_batch(400.0);
  const auto& ns = w.vehicle(0).vehicle().navigation_status();
  INFO("waypoints reached " << ns.waypoints_reached << ", flying to " << ns.to_waypoint);
  CHECK(ns.waypoints_reached >= 3);
  CHECK(!w.vehicle(0).systems().on_ground);
}

TEST_CASE("swarm50.json: 50 vehicles uav-1 .. uav-50, 600 m apart east", "[avsim][scenario]") {
  const avsim::Scenario s = avsim::load_scenario(data_dir() / "scenarios" / "swarm50.json");
  REQUIRE(s.vehicles.size() == 50);
  CHECK(s.vehicles.front().id == "uav-1");
  CHECK(s.vehicles.back().id == "uav-50");
  const double dlon = s.vehicles[1].initial.longitude_rad - s.vehicles[0].initial.longitude_rad;
  const double east_m = dlon * 6371008.8 * std::cos(s.vehicles[0].initial.latitude_geod_rad);
  CHECK(east_m == Approx(600.0).margin(0.5));
  CHECK(s.vehicles[3].random_failures.rate_per_hour == 4.0);  // from "defaults"
  CHECK(s.world.turbulence == fdm::TurbulenceSeverity::Light);
}

TEST_CASE("Scenario errors name the file, the JSON path and the problem", "[avsim][scenario]") {
  CHECK_NOTHROW(parse(kMinimal));
  REQUIRE_THROWS_WITH(parse(R"({ "vehicles": [] })"), Catch::Contains("vehicles") &&
                                                         Catch::Contains("at least one"));
  REQUIRE_THROWS_WITH(parse(R"({ "vehicle": [] })"), Catch::Contains("test.json"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "altitud": 3,
        "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      Catch::Contains("vehicles[0].altitud: unknown key"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "failures": [ { "at_s": 10, "kind": "gps" } ],
        "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      Catch::Contains("vehicles[0].failures[0].kind: unknown failure kind 'gps'"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a",
        "initial": { "latitude_deg": 95, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      Catch::Contains("vehicles[0].initial.latitude_deg"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "initial": { "latitude_deg": 47 } } ] })"),
      Catch::Contains("longitude_deg: is required"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "seed": "x", "vehicles": [ { "id": "a" } ] })"), Catch::Contains("seed"));
  REQUIRE_THROWS_WITH(parse("{ nope"), Catch::Contains("JSON parse error"));
  // Found by scenario_json_fuzz: a required object or array left out was the json library's
  // out_of_range ("key 'routes' not found") without file or path.
  REQUIRE_THROWS_MATCHES(
      parse(R"({ "vehicles": [ { "id": "a", "mission": { "route": [] },
        "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      avsim::Error, Catch::Message("test.json: vehicles[0].mission.routes: is required"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "aircraft": "no_such_plane",
        "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      Catch::Contains("vehicles[0].aircraft"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "count": 2 }, { "id": "a-1",
        "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ],
        "defaults": { "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } })"),
      Catch::Contains("'a-1' is used twice"));
  REQUIRE_THROWS_WITH(avsim::load_scenario(data_dir() / "scenarios" / "missing.json"),
                      Catch::Contains("cannot open"));
}

TEST_CASE("Scenario JSON is read strictly: duplicate keys, binary files, huge numbers and aircraft "
          "paths out of the data root are refused, naming file and path", "[avsim][scenario]") {
  const std::string vehicle = R"("initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 })";
  // a duplicate key would otherwise silently keep the last value
  REQUIRE_THROWS_WITH(parse(R"({ "seed": 1, "seed": 2, "vehicles": [ { "id": "a", )" + vehicle + " } ] }"),
                      Catch::Contains("test.json: key \"seed\" is given twice in the top-level object"));
  REQUIRE_THROWS_WITH(parse(R"({ "vehicles": [ { "id": "a", )" + vehicle + R"(, "id": "b" } ] })"),
                      Catch::Contains("key \"id\" is given twice in vehicles[0]"));
  REQUIRE_THROWS_WITH(
      parse(R"({ "vehicles": [ { "id": "a", "initial": { "latitude_deg": 47, "latitude_deg": 48, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } } ] })"),
      Catch::Contains("given twice in vehicles[0].initial"));
  // a number a double cannot hold: named with its byte and path, not a raw library exception
  REQUIRE_THROWS_WITH(parse(R"({ "end_s": 1e400, "vehicles": [ { "id": "a", )" + vehicle + " } ] }"),
                      Catch::Contains("test.json: JSON parse error at byte") && Catch::Contains("(in end_s)"));
  // a binary file
  const std::string binary("{\0\x01\x02 \"vehicles\"", 15);
  REQUIRE_THROWS_WITH(parse(binary), Catch::Contains("test.json: byte 1: control byte 0x00: not a JSON text file"));
  // an aircraft name is a folder under data/aircraft, never a path out of the data root
  for (const char* bad : {"../../../etc", "/etc/passwd", "..", "tactical_uav/../../x"}) {
    INFO(bad);
    REQUIRE_THROWS_WITH(parse(std::string(R"({ "vehicles": [ { "id": "a", "aircraft": ")") + bad + "\", " + vehicle + " } ] }"),
                        Catch::Contains("vehicles[0].aircraft") && Catch::Contains("is not an aircraft name"));
  }
  // a run length past 1e7 s is a typo, not a run
  REQUIRE_THROWS_WITH(parse(R"({ "end_s": 1e300, "vehicles": [ { "id": "a", )" + vehicle + " } ] }"),
                      Catch::Contains("end_s") && Catch::Contains("outside"));
  // the strict reading accepts what the shipped files hold (comments included)
  CHECK_NOTHROW(parse("// a comment\n" + std::string(kMinimal)));
}

TEST_CASE("Scenario init files: a version-2 file by latitude/longitude/altitude is used, one with "
          "an ECEF position is refused naming the key",
          "[avsim][scenario]") {
  const avsim::Scenario s = parse(R"({ "vehicles": [ { "id": "a", "aircraft": "light_aircraft",
    "init_file": "cruise_v2.xml" } ] })");
  REQUIRE(s.vehicles.size() == 1);
  REQUIRE(s.vehicles[0].initial.altitude_msl_m);
  CHECK(s.vehicles[0].initial.latitude_geod_rad == Approx(47.0 * kDeg).margin(1e-12));

  const std::filesystem::path file = std::filesystem::temp_directory_path() / "avsim_scenario_ecef_v2.xml";
  {
    std::ofstream out(file);
    out << R"(<?xml version="1.0"?>
<initialize name="ecef" version="2.0">
  <position frame="ECEF"><x unit="M">4345000</x><y unit="M">611000</y><z unit="M">4640000</z></position>
  <velocity unit="FT/SEC" frame="BODY"><x>150</x></velocity>
</initialize>
)";
  }
  REQUIRE_THROWS_WITH(parse(R"({ "vehicles": [ { "id": "a", "aircraft": "light_aircraft", "init_file": ")" +
                            file.string() + R"(" } ] })"),
                      Catch::Contains("vehicles[0].init_file") && Catch::Contains("x/y/z position"));
  std::filesystem::remove(file);
}
