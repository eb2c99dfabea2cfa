// The adapter's payload side: #300/#301 from the vehicle's gimbals (LOI 3), #201 + #200 onto the
// gimbal (stare, track by a designated point, zoom), #302 back with the image centre and its
// validity, refusals answered Rejected with nothing changed, and #804 to and from avsim.
#include <catch2/catch.hpp>
#include <cmath>

#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "avsim_vsm/mission_file.hpp"
#include "fdm/earth.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kDeg = fdm::units::kDegToRad;
constexpr std::uint32_t kId = 0x07000101;

avsim::VehicleSetup eoir_setup() {
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav_eoir.json");
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.sensors.enabled = false;
  return s;
}

// A point `north_m`, `east_m` from the start, on the flat ground (0 m).
struct Point {
  double lat, lon;
};
Point offset(const avsim::World& w, double north_m, double east_m) {
  const fdm::ModelState& t = w.vehicle(0).vehicle().truth();
  return {t.latitude_geod_rad + north_m / fdm::meridian_radius_m(t.latitude_geod_rad),
          t.longitude_rad + east_m / (fdm::prime_vertical_radius_m(t.latitude_geod_rad) *
                                      std::cos(t.latitude_geod_rad))};
}

double ground_distance_m(double lat1, double lon1, double lat2, double lon2) {
  return (fdm::ecef_from_geodetic({lat1, lon1, 0.0}) - fdm::ecef_from_geodetic({lat2, lon2, 0.0})).norm();
}

void run(avsim::World& w, double seconds) {
  const double end = w.time_s() + seconds;
  while (w.time_s() < end - 1e-9) w.step();
}

}  // namespace

TEST_CASE("adapter payloads: #300/#301 from the vehicle's gimbal, LOI 3", "[glue][payload]") {
  avsim::World world;
  world.add_vehicle(eoir_setup());
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  const vsm::VehicleCapabilities c = a.capabilities();
  CHECK(c.levels.has(3));
  REQUIRE(c.payloads.size() == 1);
  const vsm::PayloadStation& p = c.payloads[0];
  CHECK(p.station == 1);
  CHECK(p.is_eo_ir());
  CHECK(p.configuration.payload_type == vsm::PayloadType::EoIr);
  CHECK(p.eo_ir.eo_horizontal_pixels == 1280);
  CHECK(p.eo_ir.ir_vertical_pixels == 512);
  CHECK(p.eo_ir.field_of_regard_elevation_min_rad == Approx(-90.0 * kDeg));
  CHECK(p.eo_ir.field_of_regard_elevation_max_rad == Approx(10.0 * kDeg));
  CHECK(std::string(p.eo_ir.eo_ir_type.view()) == "EO/IR turret");
  // A vehicle without payloads offers no LOI 3.
  avsim::World plain;
  avsim::VehicleSetup s = eoir_setup();
  s.config.payloads.clear();
  plain.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter b{plain.vehicle(0), kId, 0.0};
  CHECK_FALSE(b.capabilities().levels.has(3));
  CHECK(b.capabilities().payloads.empty());
}

TEST_CASE("adapter payloads: #200 stare point + #201 Active/LatLongSlaved; #302 reports the image centre", "[glue][payload]") {
  avsim::World world;
  world.add_vehicle(eoir_setup());
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  const Point p = offset(world, 2500.0, 800.0);
  vsm::PayloadSteeringCommand st;
  st.station.add(1);
  st.latitude_rad = p.lat;
  st.longitude_rad = p.lon;
  st.altitude_m = 0.0;
  st.zoom = vsm::ZoomCommand::UseFov;
  st.horizontal_fov_rad = 4.0 * kDeg;
  REQUIRE(a.steer_payload(st) == vsm::CommandResult::Accepted);  // stored; zoom applied
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::LatLongSlaved;
  eo.image_output = vsm::ImageOutput::Eo;
  eo.addressed_sensor = vsm::kSensorEo | vsm::kSensorLaser;
  eo.fire_laser = 1;
  REQUIRE(a.command_eo_ir(eo) == vsm::CommandResult::Accepted);
  double worst_m = 0.0;
  int valid = 0;
  for (int i = 0; i < 50; ++i) {
    run(world, 1.0);
    const vsm::EoIrLaserOperatingState s = a.payload_state(1);
    CHECK(s.system_operating_mode == vsm::PayloadOperatingMode::Active);
    CHECK(s.pointing_mode_state == vsm::PayloadPointingMode::LatLongSlaved);
    if (i < 5) continue;  // slewing from the stow position
    REQUIRE(s.image_position_valid);
    worst_m = std::max(worst_m, ground_distance_m(s.image_latitude_rad, s.image_longitude_rad, p.lat, p.lon));
    CHECK(s.horizontal_fov_rad == Approx(4.0 * kDeg));
    CHECK(s.vertical_fov_rad == Approx(4.0 * 0.5625 * kDeg));
    CHECK(s.reported_range_m > 500.0);
    CHECK(s.reported_range_m < 3000.0);
    CHECK(s.addressed_sensor == (vsm::kSensorEo | vsm::kSensorIr | vsm::kSensorLaser));
    ++valid;
  }
  CHECK(valid == 45);
  CHECK(worst_m < 15.0);
  // Past the point (north 3300 m at 80 s): still valid (continuous azimuth), looking behind.
  run(world, 30.0);
  CHECK(a.payload_state(1).image_position_valid);
  CHECK(std::abs(a.payload_state(1).centreline_azimuth_rad) > 90.0 * kDeg);
}

TEST_CASE("adapter payloads: target slaved on the player nearest to the #200 point", "[glue][payload]") {
  avsim::World world;
  world.add_vehicle(eoir_setup());
  const Point road = offset(world, 2000.0, -1000.0), road_end = offset(world, 2000.0, 3000.0);
  avsim::PlayerSetup truck;
  truck.id = "truck";
  truck.side = avsim::Side::Hostile;
  truck.route = {{road.lat, road.lon, 0.0}, {road_end.lat, road_end.lon, 0.0}};
  truck.speed_m_s = 15.0;
  world.add_player(truck);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  vsm::PayloadSteeringCommand st;
  st.station.add(1);
  const Point near = offset(world, 2050.0, -950.0);  // 70 m from the truck
  st.latitude_rad = near.lat;
  st.longitude_rad = near.lon;
  REQUIRE(a.steer_payload(st) == vsm::CommandResult::Accepted);
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::TargetSlaved;
  REQUIRE(a.command_eo_ir(eo) == vsm::CommandResult::Accepted);
  CHECK(world.vehicle(0).payloads().find(1)->target_id() == "truck");
  run(world, 20.0);
  const vsm::EoIrLaserOperatingState s = a.payload_state(1);
  const avsim::PlayerState& t = world.players().find("truck")->state();
  REQUIRE(s.image_position_valid);
  CHECK(ground_distance_m(s.image_latitude_rad, s.image_longitude_rad, t.latitude_rad, t.longitude_rad) < 15.0);
  // A designated point with nobody near: refused, nothing changed.
  const Point empty = offset(world, -5000.0, -5000.0);
  st.latitude_rad = empty.lat;
  st.longitude_rad = empty.lon;
  CHECK(a.steer_payload(st) == vsm::CommandResult::Rejected);
  CHECK_THAT(a.last_payload_refusal(), Catch::Contains("station 1"));
  CHECK(world.vehicle(0).payloads().find(1)->target_id() == "truck");
  CHECK(world.vehicle(0).payloads().find(1)->status().pointing == avsim::PointingMode::TargetSlaved);
}

TEST_CASE("adapter payloads: refusals answer Rejected and change nothing", "[glue][payload]") {
  avsim::World world;
  world.add_vehicle(eoir_setup());
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  vsm::PayloadSteeringCommand st;
  st.station.add(1);
  st.centreline_azimuth_rad = 30.0 * kDeg;
  st.centreline_elevation_rad = -30.0 * kDeg;
  REQUIRE(a.steer_payload(st) == vsm::CommandResult::Accepted);
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::AngleRelativeToVehicle;
  REQUIRE(a.command_eo_ir(eo) == vsm::CommandResult::Accepted);
  run(world, 5.0);
  const vsm::EoIrLaserOperatingState before = a.payload_state(1);
  CHECK(before.centreline_azimuth_rad == Approx(30.0 * kDeg).margin(1e-4));
  // Above the +10 deg elevation limit.
  st.centreline_elevation_rad = 30.0 * kDeg;
  CHECK(a.steer_payload(st) == vsm::CommandResult::Rejected);
  CHECK_THAT(a.last_payload_refusal(), Catch::Contains("outside the field of regard"));
  // A FOV outside the zoom range.
  st.centreline_elevation_rad = -30.0 * kDeg;
  st.zoom = vsm::ZoomCommand::UseFov;
  st.horizontal_fov_rad = 80.0 * kDeg;
  CHECK(a.steer_payload(st) == vsm::CommandResult::Rejected);
  CHECK_THAT(a.last_payload_refusal(), Catch::Contains("zoom range"));
  run(world, 1.0);
  const vsm::EoIrLaserOperatingState after = a.payload_state(1);
  CHECK(after.centreline_azimuth_rad == Approx(30.0 * kDeg).margin(1e-4));
  CHECK(after.centreline_elevation_rad == Approx(-30.0 * kDeg).margin(1e-4));
  CHECK(after.horizontal_fov_rad == before.horizontal_fov_rad);
  CHECK(world.vehicle(0).payloads().find(1)->status().refused_commands == 2);
}

TEST_CASE("adapter payloads: #804 becomes the waypoint's payload command and back", "[glue][payload]") {
  vsm::Mission m;
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  m.items.push_back(r);
  vsm::PositionWaypoint w;
  w.waypoint_number = 1;
  w.latitude_rad = 0.82;
  w.longitude_rad = 0.14;
  w.altitude_m = 1000.0;
  m.items.push_back(w);
  vsm::PayloadActionWaypoint pa;
  pa.waypoint_number = 1;
  pa.station.add(1);
  pa.sensor_1_mode = 5;          // Active
  pa.sensor_output = 2;          // IR
  pa.sensor_pointing_mode = 4;   // lat/long slaved
  pa.starepoint_latitude_rad = 0.8201;
  pa.starepoint_longitude_rad = 0.1402;
  pa.starepoint_altitude_m = 420.0;
  m.items.push_back(pa);
  std::string err;
  const auto am = avsim_vsm::to_avsim_mission(m, 0.82, 0.14, &err);
  REQUIRE(am);
  const avsim::Waypoint* aw = am->waypoint(1);
  REQUIRE(aw != nullptr);
  REQUIRE(aw->actions.size() == 1);
  REQUIRE(aw->actions[0].payload.has_value());
  const avsim::PayloadCommand& c = *aw->actions[0].payload;
  CHECK(c.station == 1);
  CHECK(c.mode == avsim::GimbalMode::Active);
  CHECK(c.image_output == avsim::ImageOutput::Ir);
  CHECK(c.pointing == avsim::PointingMode::LatLonSlaved);
  CHECK(c.latitude_rad == 0.8201);
  CHECK(c.altitude_m == 420.0);
  const vsm::Mission back = avsim_vsm::to_vsm_mission(*am, "M");
  bool found = false;
  for (const auto& item : back.items) {
    if (const auto* p = std::get_if<vsm::PayloadActionWaypoint>(&item)) {
      found = true;
      CHECK(p->sensor_1_mode == 5);
      CHECK(p->sensor_output == 2);
      CHECK(p->sensor_pointing_mode == 4);
      CHECK(p->starepoint_latitude_rad == 0.8201);
      CHECK(p->starepoint_longitude_rad == 0.1402);
      CHECK(p->starepoint_altitude_m == 420.0);
      CHECK(p->station.has(1));
    }
  }
  CHECK(found);
}

TEST_CASE("mission files: a payload item (#804) reads, writes and reads back the same", "[glue][payload]") {
  const std::string text = R"({ "mission_id": "EOIR", "items": [
    { "type": "route", "initial_waypoint": 1, "route_id": "MAIN" },
    { "type": "position", "number": 1, "latitude_deg": 47.01, "longitude_deg": 8.0, "altitude_m": 1000 },
    { "type": "payload", "number": 1, "station": 1, "sensor_1_mode": 5, "sensor_output": 1,
      "pointing_mode": 4, "starepoint_latitude_deg": 47.02, "starepoint_longitude_deg": 8.01,
      "starepoint_altitude_m": 420, "altitude_type": "Wgs84" } ] })";
  const vsm::Mission m = avsim_vsm::parse_mission_json(text, "eoir.json");
  REQUIRE(m.items.size() == 3);
  const auto* pa = std::get_if<vsm::PayloadActionWaypoint>(&m.items[2]);
  REQUIRE(pa != nullptr);
  CHECK(pa->station.has(1));
  CHECK(pa->sensor_1_mode == 5);
  CHECK(pa->sensor_pointing_mode == 4);
  CHECK(pa->starepoint_latitude_rad == Approx(47.02 * kDeg));
  CHECK(pa->starepoint_altitude_m == 420.0);
  const vsm::Mission back = avsim_vsm::parse_mission_json(avsim_vsm::mission_to_json(m), "back.json");
  CHECK(back == m);
  CHECK_THROWS_WITH(avsim_vsm::parse_mission_json(R"({ "mission_id": "X", "items": [
    { "type": "position", "number": 1, "latitude_deg": 47.01, "longitude_deg": 8.0, "altitude_m": 1000 },
    { "type": "payload", "number": 1, "station": 40 } ] })", "bad.json"),
                    Catch::Contains("station"));
}
