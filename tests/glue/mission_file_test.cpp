// Mission files (apps/common/mission_file.cpp): values a mission cannot mean or its wire formats
// cannot carry are refused when the file is read, naming the file, the item and the key.
#include <catch2/catch.hpp>

#include <string>

#include "avsim_vsm/mission_file.hpp"

namespace {

std::string mission_with(const std::string& position_extra, const std::string& route_id = "R1") {
  return R"({ "mission_id": "M", "items": [
    { "type": "route", "initial_waypoint": 1, "route_id": ")" + route_id + R"(" },
    { "type": "position", "number": 1, "latitude_deg": 47.0, "longitude_deg": 8.0, "next": 1)" +
         position_extra + R"( } ] })";
}

}  // namespace

TEST_CASE("mission files: a good file reads back its values", "[glue][mission_file]") {
  const vsm::Mission m = avsim_vsm::parse_mission_json(mission_with(R"(, "altitude_m": 1050, "speed_m_s": 42)"), "m.json");
  REQUIRE(m.items.size() == 2);
  const auto* p = std::get_if<vsm::PositionWaypoint>(&m.items[1]);
  REQUIRE(p != nullptr);
  CHECK(p->altitude_m == 1050.0);
  CHECK(p->speed_m_s == 42.0);
}

TEST_CASE("mission files: out-of-range values and over-long strings are refused, naming file, item and key",
          "[glue][mission_file]") {
  using avsim_vsm::parse_mission_json;
  REQUIRE_THROWS_WITH(parse_mission_json(mission_with(R"(, "altitude_m": 1e300)"), "m.json"),
                      Catch::Contains("m.json: items[1].altitude_m: 1e+300 is outside [-1000, 100000]"));
  REQUIRE_THROWS_WITH(parse_mission_json(mission_with(R"(, "altitude_m": 1000, "speed_m_s": -3)"), "m.json"),
                      Catch::Contains("items[1].speed_m_s: -3 is outside"));
  REQUIRE_THROWS_WITH(parse_mission_json(mission_with(R"(, "altitude_m": 1000)", std::string(200, 'x')), "m.json"),
                      Catch::Contains("m.json: items[0].route_id: 200 characters, more than 127"));
  REQUIRE_THROWS_WITH(
      parse_mission_json(R"({ "mission_id": "M", "items": [ { "type": "route", "initial_waypoint": 1 },
        { "type": "position", "number": 1, "latitude_deg": 91, "longitude_deg": 8, "altitude_m": 1000 } ] })",
                         "m.json"),
      Catch::Contains("items[1].latitude_deg: 91 is outside [-90, 90]"));
  REQUIRE_THROWS_WITH(parse_mission_json(R"({ "mission_id": "M", "mission_id": "N", "items": [] })", "m.json"),
                      Catch::Contains("m.json: key \"mission_id\" is given twice"));
  REQUIRE_THROWS_WITH(parse_mission_json(mission_with(R"(, "altitude_m": 1e400)"), "m.json"),
                      Catch::Contains("m.json: JSON parse error at byte"));
}
