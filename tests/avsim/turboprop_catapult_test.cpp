// turboprop_uav (data/aircraft/turboprop_uav, no vehicle file: every gain and limit derived) from
// a catapult. Its launch failures were two things:
//  - its gains were measured at rest (libfdm's trim does not trim it in flight), where the
//    elevator's effect is the skids' and came out reversed: the autopilot held the nose down;
//    now they are measured untrimmed in flight at 1.5 Vs;
//  - it sits on two skids (nose 1.4 m ahead of the CG, tail 2.3 m behind it; dynamic friction
//    0.5), level: the catapult pushes it along the ground at zero incidence, and full up
//    elevator at 45 m/s (1.29 Vs) cannot lift the nose skid, so it slides, slows and is a
//    reported failure. From 55 m/s (1.58 Vs) it rotates and climbs away.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "test_paths.hpp"

namespace {

struct CatapultRun {
  avsim::LaunchPhase phase{avsim::LaunchPhase::None};
  double max_agl_m{0.0}, max_theta_rad{-1.0}, exit_eas_m_s{0.0};
  std::string message;
};

CatapultRun launch_turboprop(double speed_m_s) {
  avsim::Scenario s = avsim::parse_scenario(
      R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
           "vehicles": [ { "id": "tp", "aircraft": "turboprop_uav",
                           "parked": { "runway": "36", "power_up_s": 1 } } ] })",
      "turboprop_catapult_test.json", test_paths::source_dir() / "data");
  avsim::VehicleConfig& cfg = s.vehicles[0].config;
  cfg.launch.method = avsim::LaunchMethod::Catapult;
  cfg.launch.catapult_speed_m_s = speed_m_s;
  cfg.launch.catapult_stroke_m = 25.0;
  avsim::World world = avsim::build_world(s);
  avsim::Vehicle& v = world.vehicle(0).vehicle();
  world.run_batch(3.0);
  v.model().set_engine_running(-1, true);
  world.run_batch(13.0);
  CatapultRun r;
  if (v.command_launch(nullptr) != avsim::CommandResult::Accepted) return r;
  for (int i = 0; i < 40 * 50; ++i) {
    world.step();
    REQUIRE(std::isfinite(v.truth().altitude_agl_m));
    r.max_agl_m = std::max(r.max_agl_m, v.truth().altitude_agl_m);
    r.max_theta_rad = std::max(r.max_theta_rad, v.truth().theta_rad);
    const avsim::LaunchPhase p = v.launch_status().phase;
    if (p == avsim::LaunchPhase::Failed || p == avsim::LaunchPhase::Complete) break;
  }
  r.phase = v.launch_status().phase;
  r.exit_eas_m_s = v.launch_status().liftoff_speed_eas_m_s;
  r.message = v.launch_status().message;
  std::printf("[turboprop catapult] %.0f m/s over 25 m: %s, left the rail at %.1f m/s EAS, highest "
              "%.1f m AGL, pitch at most %.1f deg %s\n", speed_m_s, avsim::to_string(r.phase),
              r.exit_eas_m_s, r.max_agl_m, r.max_theta_rad / fdm::units::kDegToRad, r.message.c_str());
  return r;
}

}  // namespace

TEST_CASE("turboprop_uav from a catapult: 45 m/s cannot rotate it on its skids (a reported "
          "failure), 55 m/s flies it away", "[avsim][launch][catapult][turboprop]") {
  const CatapultRun slow = launch_turboprop(45.0);
  CHECK(slow.phase == avsim::LaunchPhase::Failed);
  CHECK_THAT(slow.message, Catch::Contains("launch failed"));
  CHECK(slow.max_theta_rad < 2.0 * fdm::units::kDegToRad);  // the nose stays on its skid
  CHECK(slow.max_agl_m < 2.0);
  const CatapultRun fast = launch_turboprop(55.0);
  CHECK(fast.phase == avsim::LaunchPhase::Complete);
  CHECK(fast.exit_eas_m_s == Approx(55.0).margin(3.0));
  CHECK(fast.max_agl_m > 90.0);
  CHECK(fast.max_theta_rad > 10.0 * fdm::units::kDegToRad);
}
