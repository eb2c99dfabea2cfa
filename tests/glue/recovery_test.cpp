// STANAG recovery through avsim-vsm's vehicle adapter: an approach route (#801 Route Type 1) names
// the runway, Autoland Engage (#42 = 19) lands on it, Wave-off (#42 = 20) goes around; the
// capabilities offer them with LOI 5; #3002 AV State reports landing, rollout and landed.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "fdm/earth.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kDeg = fdm::units::kDegToRad;
constexpr std::uint32_t kId = 0x07000101;
constexpr double kLat0 = 47.0 * kDeg, kLon0 = 8.0 * kDeg, kElev = 420.0;

avsim::VehicleSetup final_setup() {
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav.json");
  s.initial.latitude_geod_rad = kLat0 - 2500.0 / fdm::meridian_radius_m(kLat0);
  s.initial.longitude_rad = kLon0;
  s.initial.altitude_msl_m = kElev + 120.0;
  s.initial.terrain_elevation_m = kElev;
  s.initial.true_airspeed_m_s = 40.0;
  s.initial.running_engines = {-1};
  s.sensors.enabled = false;
  return s;
}

vsm::PositionWaypoint point(std::uint16_t n, double north_m, std::uint16_t next) {
  vsm::PositionWaypoint p;
  p.waypoint_number = n;
  p.location_type = vsm::LocationType::Absolute;
  p.latitude_rad = kLat0 + north_m / fdm::meridian_radius_m(kLat0);
  p.longitude_rad = kLon0;
  p.altitude_m = kElev + 80.0;
  p.altitude_type = vsm::AltitudeType::Wgs84;
  p.speed_m_s = 38.0;
  p.next_waypoint = next;
  return p;
}

}  // namespace

TEST_CASE("Autoland Engage lands on the approach route's runway; AV State landing, rollout, "
          "landed; Wave-off goes around; LOI 5 offered", "[glue][recovery]") {
  avsim::World world;
  world.add_vehicle(final_setup());
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  const auto caps = a.capabilities();
  CHECK(caps.levels.has(5));
  CHECK(std::count(caps.modes.begin(), caps.modes.end(), vsm::FlightPathControlMode::AutolandEngage) == 1);
  CHECK(std::count(caps.modes.begin(), caps.modes.end(), vsm::FlightPathControlMode::AutolandWaveOff) == 1);
  // Without an approach route or a runway: refused with an alert naming why.
  CHECK(a.set_operating_mode(vsm::FlightPathControlMode::AutolandEngage) == vsm::CommandResult::Rejected);
  std::vector<vsm::SubsystemStatusAlert> alerts;
  a.take_subsystem_alerts(alerts);
  REQUIRE_FALSE(alerts.empty());
  CHECK(std::string(alerts.back().text.view()).find("approach route") != std::string::npos);
  CHECK(a.set_operating_mode(vsm::FlightPathControlMode::AutolandWaveOff) == vsm::CommandResult::Rejected);

  // An approach route: 1.5 km final to the threshold (runway heading north).
  vsm::Mission m;
  m.items.push_back(point(1, -1500.0, 2));
  m.items.push_back(point(2, 0.0, 0));
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  r.route_id.assign("approach-36");
  r.route_type = vsm::RouteType::Approach;
  m.items.push_back(r);
  REQUIRE(a.load_mission(m) == vsm::CommandResult::Accepted);
  REQUIRE(a.set_operating_mode(vsm::FlightPathControlMode::AutolandEngage) == vsm::CommandResult::Accepted);
  const auto& sv = world.vehicle(0);
  CHECK(sv.vehicle().mode() == avsim::FlightMode::Landing);
  CHECK(a.operating_mode().mode == vsm::FlightPathControlMode::AutolandEngage);
  CHECK(sv.vehicle().recovery_runway().elevation_m == Approx(kElev));
  CHECK(sv.vehicle().recovery_runway().heading_rad == Approx(0.0).margin(1e-6));
  world.run_batch(1.0);
  CHECK(a.operating_states().vehicle_state == avsim_vsm::kAvStateLanding);

  // Wave-off on the final, then the vehicle re-enters and lands.
  bool waved = false, saw_rollout = false;
  while (world.time_s() < 700.0) {
    world.step();
    const auto& st = sv.vehicle().recovery_status();
    if (!waved && st.phase == avsim::RecoveryPhase::Final && st.height_m < 40.0) {
      REQUIRE(a.set_operating_mode(vsm::FlightPathControlMode::AutolandWaveOff) == vsm::CommandResult::Accepted);
      waved = true;
      CHECK(st.phase == avsim::RecoveryPhase::GoAround);
    }
    if (a.operating_states().vehicle_state == avsim_vsm::kAvStateRollout) saw_rollout = true;
    if (st.phase == avsim::RecoveryPhase::Stopped) break;
  }
  const auto& st = sv.vehicle().recovery_status();
  std::printf("[recovery] via STANAG: %d go-arounds (%s), touchdown %.1f m along, %.2f m across, "
              "sink %.2f m/s, stopped %.0f m along at t = %.0f s\n",
              st.go_arounds, avsim::to_string(st.last_go_around), st.touchdown_along_m,
              st.touchdown_cross_m, st.touchdown_sink_m_s, st.stop_along_m, world.time_s());
  CHECK(waved);
  CHECK(st.go_arounds == 1);
  CHECK(st.last_go_around == avsim::GoAroundReason::WaveOff);
  CHECK(saw_rollout);
  REQUIRE(st.stopped);
  CHECK(std::abs(st.touchdown_along_m - st.aim_point_m) < 60.0);
  CHECK(a.operating_states().vehicle_state == avsim_vsm::kAvStateLanded);
  CHECK(avsim::on_ground(sv.systems().phase));
  CHECK_FALSE(sv.systems().on_ground);  // landed, not crashed
  CHECK(a.set_operating_mode(vsm::FlightPathControlMode::AutolandWaveOff) == vsm::CommandResult::Rejected);
}
