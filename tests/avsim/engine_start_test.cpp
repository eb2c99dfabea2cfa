// An engine started before the first step (t = 0) runs as one started after it. The default UAV
// parked on runway 36 with its throttle at idle: before the fix, an engine started at t = 0
// settled at the flight control system's throttle position of the initial condition (0, the
// controls had not run yet) and stopped within 2 s; one started at the first step ran at 1751 rpm.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "fdm/properties.hpp"
#include "flight_helpers.hpp"
#include "test_paths.hpp"

namespace {

avsim::World parked_world(const std::string& parked_extra = "") {
  std::string text = R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
           "vehicles": [ { "id": "uav-1", "aircraft": "tactical_uav",
                           "config": "vehicles/tactical_uav.json",
                           "parked": { "runway": "36", "power_up_s": 0 EXTRA } } ] })";
  text.replace(text.find("EXTRA"), 5, parked_extra);
  return avsim::build_world(
      avsim::parse_scenario(text, "engine_start_test.json", test_paths::source_dir() / "data"));
}

struct Run {
  double rpm_min{1e9}, rpm_end{0.0};
  bool running_end{false};
};

// 10 s parked at idle; the engine started through the flight model after `start_after_steps`
// steps (-1: the scenario's engine_start_s starts it).
Run run(int start_after_steps, const std::string& parked_extra = "") {
  avsim::World world = parked_world(parked_extra);
  fdm::Model& m = world.vehicle(0).vehicle().model();
  Run r;
  for (int i = 0; i < 500; ++i) {
    if (i == start_after_steps) m.set_engine_running(-1, true);
    world.step();
    if (i > std::max(start_after_steps, 0)) {
      const double rpm = m.property("propulsion/engine/engine-rpm");
      r.rpm_min = std::min(r.rpm_min, rpm);
      r.rpm_end = rpm;
    }
  }
  r.running_end = m.property("propulsion/engine/set-running") != 0.0 &&
                  world.vehicle(0).systems().engine_running;
  return r;
}

}  // namespace

TEST_CASE("an engine started at t = 0, before the first step, runs as one started after it",
          "[avsim][launch][engine_start]") {
  const Run at0 = run(0);
  const Run at1 = run(1);
  const Run at15 = run(15);
  const Run scenario0 = run(-1, R"(, "engine_start_s": 0)");
  std::printf("[engine start] at t = 0: running %d, %.0f rpm (min %.0f); at the first step: running %d, "
              "%.0f rpm (min %.0f); at 0.3 s: running %d, %.0f rpm; scenario engine_start_s 0: "
              "running %d, %.0f rpm\n",
              at0.running_end, at0.rpm_end, at0.rpm_min, at1.running_end, at1.rpm_end, at1.rpm_min,
              at15.running_end, at15.rpm_end, scenario0.running_end, scenario0.rpm_end);
  REQUIRE(std::isfinite(at0.rpm_end));
  REQUIRE(std::isfinite(at0.rpm_min));
  CHECK(at1.running_end);
  CHECK(at15.running_end);
  CHECK(at0.running_end);
  CHECK(scenario0.running_end);
  // The same idle speed however it was started; never below the piston's cut-out (80 % of its
  // 2000 rpm idle) on the way.
  CHECK(at1.rpm_end > 1700.0);
  CHECK(at0.rpm_end == Approx(at1.rpm_end).epsilon(0.01));
  CHECK(scenario0.rpm_end == Approx(at1.rpm_end).epsilon(0.01));
  CHECK(at0.rpm_min > 1600.0);
  CHECK(scenario0.rpm_min > 1600.0);
}

TEST_CASE("a bare flight model on its gear, throttle at 0, engine started before the first step, "
          "then full throttle: it runs", "[avsim][launch][engine_start]") {
  const fdm::InitialConditions cruise = avsim_test::cruise_ic();
  fdm::InitialConditions ic;
  ic.latitude_geod_rad = cruise.latitude_geod_rad;
  ic.longitude_rad = cruise.longitude_rad;
  ic.terrain_elevation_m = 420.0;
  ic.altitude_agl_m = 0.45;
  ic.velocity_ned_m_s = Eigen::Vector3d::Zero();
  fdm::Model m(avsim_test::tactical_uav());
  m.set_initial_conditions(ic);
  m.set_engine_running(-1, true);
  // A started engine turns at no less than twice its idle rpm (2000), as JSBSim's.
  CHECK(m.property("propulsion/engine/engine-rpm") >= 4000.0);
  m.set_property("fcs/throttle-cmd-norm", 1.0);
  m.step(240);  // 2 s
  const double rpm = m.property("propulsion/engine/engine-rpm");
  const double thrust_lbf = m.property(fdm::CoreProperty::ForcesFbxPropLbs);
  std::printf("[engine start] bare model, throttle 0 then 1: %.0f rpm, %.1f lbf after 2 s\n", rpm, thrust_lbf);
  REQUIRE(std::isfinite(thrust_lbf));
  CHECK(m.property("propulsion/engine/set-running") == 1.0);
  CHECK(rpm > 4500.0);
  CHECK(thrust_lbf > 150.0);
}
