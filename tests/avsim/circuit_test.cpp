// The whole mission from the shipped scenarios: parked at a threshold, engine start, launch
// (runway take-off, or catapult), a few waypoints, the landing on the same runway and the stop.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "test_paths.hpp"

namespace {

struct Mission {
  std::vector<avsim::VehiclePhase> phases;
  int waypoints{0};
  bool ground_in_air{false};     // after the launch: on_ground reported while no wheel touches
  bool air_on_wheels{false};     // after the launch: on_ground not reported while a wheel touches
  double max_height_m{0.0};
  double end_s{0.0};
};

Mission fly(const std::string& file, avsim::World& world) {
  const avsim::Scenario sc =
      avsim::load_scenario(test_paths::source_dir() / "data" / "scenarios" / file);
  world = avsim::build_world(sc);
  const avsim::SimulatedVehicle& v = world.vehicle(0);
  Mission m;
  while (world.time_s() < sc.end_s) {
    world.step();
    const avsim::VehiclePhase p = v.systems().phase;
    if (m.phases.empty() || m.phases.back() != p) {
      m.phases.push_back(p);
      std::printf("  [%s] t %6.1f phase %s\n", file.c_str(), world.time_s(), avsim::to_string(p));
    }
    const bool on_ground = v.systems().on_ground || avsim::on_ground(p);
    const bool wheels = v.vehicle().model().property(fdm::CoreProperty::GearWowAny) != 0.0;
    // After the launch (the parked phases are on the ground by definition, the rail too).
    const bool launched = v.vehicle().launch_status().phase == avsim::LaunchPhase::Complete;
    if (launched && on_ground && !wheels && p != avsim::VehiclePhase::Landed) m.ground_in_air = true;
    if (launched && !on_ground && wheels) m.air_on_wheels = true;
    m.max_height_m = std::max(m.max_height_m, v.vehicle().truth().altitude_agl_m);
    m.waypoints = std::max(m.waypoints, v.vehicle().navigation_status().waypoints_reached);
    if (v.vehicle().recovery_status().phase == avsim::RecoveryPhase::Stopped) break;
  }
  m.end_s = world.time_s();
  return m;
}

bool in_order(const std::vector<avsim::VehiclePhase>& seen, const std::vector<avsim::VehiclePhase>& want) {
  std::size_t i = 0;
  for (avsim::VehiclePhase p : seen) {
    if (i < want.size() && p == want[i]) ++i;
  }
  return i == want.size();
}

void check_landing(const avsim::SimulatedVehicle& v, const Mission& m, const char* name) {
  const avsim::RecoveryStatus& st = v.vehicle().recovery_status();
  std::printf("[%s] %.0f s: %d waypoints, highest %.0f m AGL; touchdown %.1f m along (aim %.0f), "
              "%.2f m across, sink %.2f m/s; stop %.0f m along, %.2f m across (rollout max %.2f m); "
              "go-arounds %d\n",
              name, m.end_s, m.waypoints, m.max_height_m, st.touchdown_along_m, st.aim_point_m,
              st.touchdown_cross_m, st.touchdown_sink_m_s, st.stop_along_m, st.stop_cross_m,
              st.max_rollout_cross_m, st.go_arounds);
  REQUIRE(st.stopped);
  CHECK(v.systems().phase == avsim::VehiclePhase::Landed);
  CHECK_FALSE(v.systems().on_ground);  // landed, not crashed
  CHECK(st.go_arounds == 0);
  CHECK(std::abs(st.touchdown_along_m - st.aim_point_m) < 60.0);
  CHECK(std::abs(st.touchdown_cross_m) < 3.0);
  CHECK(st.touchdown_sink_m_s < 1.0);
  CHECK(st.stop_along_m > 0.0);
  CHECK(st.stop_along_m < 800.0);
  CHECK(st.max_rollout_cross_m < 5.0);
  CHECK_FALSE(m.ground_in_air);
  CHECK_FALSE(m.air_on_wheels);
}

}  // namespace

TEST_CASE("circuit.json: parked at the threshold, take-off, a left-hand circuit, landing on the "
          "same runway and stop", "[avsim][circuit][landing][launch]") {
  avsim::World world;
  const Mission m = fly("circuit.json", world);
  const avsim::SimulatedVehicle& v = world.vehicle(0);
  CHECK(in_order(m.phases, {avsim::VehiclePhase::PowerUp, avsim::VehiclePhase::PreStart,
                            avsim::VehiclePhase::PreLaunch, avsim::VehiclePhase::Flight,
                            avsim::VehiclePhase::Landing, avsim::VehiclePhase::Rollout,
                            avsim::VehiclePhase::Landed}));
  CHECK(m.waypoints == 3);
  CHECK(m.max_height_m > 80.0);
  CHECK(v.vehicle().launch_status().phase == avsim::LaunchPhase::Complete);
  check_landing(v, m, "circuit");
}

TEST_CASE("catapult_crosswind.json: catapult launch, two waypoints, landing on runway 36 in a "
          "5 m/s crosswind with light turbulence", "[avsim][circuit][landing][launch][catapult]") {
  avsim::World world;
  const Mission m = fly("catapult_crosswind.json", world);
  const avsim::SimulatedVehicle& v = world.vehicle(0);
  CHECK(v.setup().config.launch.method == avsim::LaunchMethod::Catapult);
  CHECK(in_order(m.phases, {avsim::VehiclePhase::PreLaunch, avsim::VehiclePhase::Flight,
                            avsim::VehiclePhase::Landing, avsim::VehiclePhase::Rollout,
                            avsim::VehiclePhase::Landed}));
  CHECK(m.waypoints == 2);
  CHECK(v.vehicle().launch_status().phase == avsim::LaunchPhase::Complete);
  check_landing(v, m, "catapult crosswind");
}
