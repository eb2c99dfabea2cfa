// Launch of the default UAV from the ground (Vehicle::command_launch, LaunchOptions): runway
// take-off in still air and in a crosswind, against the ground roll its own data predicts;
// catapult fly-away and failure; aborts; refusals.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "fdm/properties.hpp"
#include "flight_helpers.hpp"
#include "test_paths.hpp"

namespace {

using avsim_test::kDeg;

// The default UAV parked on runway 36 of data/runways/example.json (flat terrain at 420 m), in a
// steady wind from `wind_from_deg`; `vehicle_extra` is added to the vehicle's JSON object.
avsim::World parked_world(double wind_m_s = 0.0, double wind_from_deg = 0.0) {
  std::string text = R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
      "wind": { "from_deg": WFROM, "speed_m_s": WSPEED },
      "vehicles": [ { "id": "uav-1", "aircraft": "tactical_uav", "config": "vehicles/tactical_uav.json",
                      "parked": { "runway": "36", "power_up_s": 1 } } ] })";
  text.replace(text.find("WFROM"), 5, std::to_string(wind_from_deg));
  text.replace(text.find("WSPEED"), 6, std::to_string(wind_m_s));
  return avsim::build_world(
      avsim::parse_scenario(text, "launch_test.json", test_paths::source_dir() / "data"));
}

// A world with one parked vehicle set up by hand (to change its config).
avsim::World parked_world_with(const avsim::VehicleConfig& cfg) {
  avsim::Scenario s = avsim::parse_scenario(
      R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
           "vehicles": [ { "id": "uav-1", "aircraft": "tactical_uav",
                           "config": "vehicles/tactical_uav.json",
                           "parked": { "runway": "36", "power_up_s": 1 } } ] })",
      "launch_test.json", test_paths::source_dir() / "data");
  s.vehicles[0].config = cfg;
  return avsim::build_world(s);
}

// Engine started at 3 s (after the vehicle has settled on its gear), then 5 s at idle.
void start_engine(avsim::World& world) {
  world.run_batch(3.0);
  world.vehicle(0).vehicle().model().set_engine_running(-1, true);
  world.run_batch(8.0);
}

struct TakeoffRun {
  double liftoff_distance_m{0.0};    // truth: brake release to the last wheel off the ground
  double liftoff_tas_m_s{0.0};
  double max_ground_cross_track_m{0.0};  // truth, wheels on the ground
  double max_air_cross_track_m{0.0};     // truth, airborne in the climb-out
  bool complete{false};
  double time_to_complete_s{0.0};
};

// Launches from runway 36 and flies until the launch is complete (or `limit_s`), measuring the
// truth against the runway's centreline.
TakeoffRun take_off(avsim::World& world, double limit_s = 90.0) {
  avsim::SimulatedVehicle& sv = world.vehicle(0);
  avsim::Vehicle& v = sv.vehicle();
  const avsim::Runway* rw = sv.setup().terrain->find_runway("36");
  REQUIRE(rw != nullptr);
  avsim_test::LocalNe loc(rw->threshold_latitude_rad, rw->threshold_longitude_rad);
  const fdm::PropertyIndex wow = v.model().find_property("gear/wow");
  const double u_n = std::cos(rw->heading_rad), u_e = std::sin(rw->heading_rad);
  auto along = [&] {
    return loc.north(v.truth().latitude_geod_rad) * u_n + loc.east(v.truth().longitude_rad) * u_e;
  };
  auto cross = [&] {
    return -loc.north(v.truth().latitude_geod_rad) * u_e + loc.east(v.truth().longitude_rad) * u_n;
  };
  const avsim::CommandResult r = v.command_launch(rw);
  INFO(v.last_command_error());
  REQUIRE(r == avsim::CommandResult::Accepted);
  REQUIRE(v.mode() == avsim::FlightMode::Launch);
  TakeoffRun run;
  const double start_along = along();
  const double t0 = world.time_s();
  bool lifted = false;
  while (world.time_s() < t0 + limit_s) {
    world.step();
    const bool on_wheels = v.model().property(wow) > 0.5;
    const double xt = std::abs(cross());
    REQUIRE(std::isfinite(xt));
    if (std::getenv("LAUNCH_TRACE") && std::fmod(world.time_s() + 1e-6, 0.5) < 0.015)
      std::printf("t %5.1f %-10s along %6.1f xt %6.2f psi %6.2f beta %6.2f eas %5.1f agl %5.1f wow %d steer %5.2f rud %5.2f\n",
                  world.time_s(), avsim::to_string(v.launch_status().phase), along() - 0.0, cross(),
                  std::remainder(v.truth().psi_rad, 2 * M_PI) / kDeg, v.truth().beta_rad / kDeg,
                  v.truth().equivalent_airspeed_m_s, v.truth().altitude_agl_m, on_wheels ? 1 : 0,
                  v.model().property("fcs/steer-cmd-norm"), v.model().property("fcs/rudder-cmd-norm"));
    if (!lifted && on_wheels) run.max_ground_cross_track_m = std::max(run.max_ground_cross_track_m, xt);
    if (!lifted && !on_wheels) {
      lifted = true;
      run.liftoff_distance_m = along() - start_along;
      run.liftoff_tas_m_s = v.truth().true_airspeed_m_s;
    }
    if (lifted && !on_wheels) run.max_air_cross_track_m = std::max(run.max_air_cross_track_m, xt);
    if (v.launch_status().phase == avsim::LaunchPhase::Complete) {
      run.complete = true;
      run.time_to_complete_s = world.time_s() - t0;
      break;
    }
  }
  return run;
}

// The ground roll the aircraft's own data predicts, from rest to the lift-off speed (TAS):
//   m dV/dt = T(V) - D(V) - mu (W - L(V)),  D = q S CD_g,  L = q S CL_g,  distance = int V dt,
// with the mass, wing area and air density of the flight model at the runway; CL_g, CD_g the
// lift and drag coefficients of tactical_uav.xml's LIFT and DRAG tables at the attitude it rolls
// at (alpha = its pitch on the gear, interpolated between the table rows at 0 and 0.0698 rad:
// CL 0.3500/0.6502, CD 0.0474/0.0777); mu = 0.02, the contacts' rolling_friction; T(V) the
// full-throttle thrust of its engine and propeller (twostroke_65hp, prop_59in_pusher) at
// airspeed V, read on a copy of the parked flight model held in place (forces/hold-down) in a
// head wind of V for 4 s (forces/fbx-prop-lbs). The rotation is not modelled (the nose comes up
// over the last metres: more lift, less friction, more drag).
double predicted_ground_roll_m(const avsim::Vehicle& v, double liftoff_tas_m_s) {
  const fdm::Model& parked = v.model();
  const double m = parked.state().mass_kg;
  const double weight = m * 9.80665;
  const double area = parked.definition().wing_area_m2();
  const double rho = parked.property(fdm::CoreProperty::AtmosphereRhoSlugsFt3) * 515.378818;
  const double alpha_g = parked.state().theta_rad;
  const double f = std::clamp(alpha_g / 0.0698, -1.0, 1.0);
  const double cl = 0.35 + f * (0.6502 - 0.35);
  const double cd = f >= 0.0 ? 0.0474 + f * (0.0777 - 0.0474) : 0.0474 + (-f) * (0.0353 - 0.0474);
  const double mu = 0.02;
  const double psi = parked.state().psi_rad;
  auto thrust_n = [&](double airspeed) {
    fdm::Model c = parked;
    c.set_engine_running(-1, true);
    c.set_property("forces/hold-down", 1.0);
    c.set_property("fcs/throttle-cmd-norm", 1.0);
    c.set_wind_ned_m_s(Eigen::Vector3d(-airspeed * std::cos(psi), -airspeed * std::sin(psi), 0.0));
    c.step(static_cast<int>(std::lround(4.0 / c.options().dt_s)));
    return c.property(fdm::CoreProperty::ForcesFbxPropLbs) * 4.4482216152605;
  };
  std::vector<double> table;  // thrust every 5 m/s
  for (double s = 0.0; s <= liftoff_tas_m_s + 5.0; s += 5.0) table.push_back(thrust_n(s));
  auto thrust_at = [&](double speed) {
    const double x = speed / 5.0;
    const std::size_t i = std::min(table.size() - 2, static_cast<std::size_t>(x));
    return table[i] + (x - static_cast<double>(i)) * (table[i + 1] - table[i]);
  };
  double speed = 0.0, dist = 0.0;
  const double dt = 0.01;
  while (speed < liftoff_tas_m_s) {
    const double q = 0.5 * rho * speed * speed;
    const double a = (thrust_at(speed) - q * area * cd - mu * (weight - q * area * cl)) / m;
    REQUIRE(a > 0.0);
    dist += speed * dt + 0.5 * a * dt * dt;
    speed += a * dt;
  }
  std::printf("[launch] prediction: mass %.1f kg, rho %.4f kg/m3, alpha %.2f deg, CL %.3f CD %.4f, "
              "thrust %.0f N static, %.0f N at %.1f m/s\n",
              m, rho, alpha_g / kDeg, cl, cd, table.front(), thrust_at(liftoff_tas_m_s), liftoff_tas_m_s);
  return dist;
}

}  // namespace

TEST_CASE("a parked vehicle's brakes hold it at idle; the engine starts and stops", "[avsim][launch]") {
  avsim::World world = parked_world();
  avsim::SimulatedVehicle& sv = world.vehicle(0);
  avsim::Vehicle& v = sv.vehicle();
  start_engine(world);
  CHECK(sv.systems().engine_running);
  CHECK(sv.systems().phase == avsim::VehiclePhase::PreLaunch);
  const double n0 = v.truth().latitude_geod_rad;
  world.run_batch(world.time_s() + 20.0);
  const double crept_m = (v.truth().latitude_geod_rad - n0) * fdm::meridian_radius_m(n0);
  std::printf("[launch] parked at idle (throttle %.2f), brakes set: %.3f m in 20 s, %.3f m/s\n",
              v.model().property("fcs/throttle-cmd-norm"), crept_m, v.truth().ground_speed_m_s);
  CHECK(std::abs(crept_m) < 0.2);
  CHECK(v.truth().ground_speed_m_s < 0.05);
  CHECK(sv.systems().thrust_n > 10.0);  // idle thrust, held by the brakes
  // Brakes off: the idle thrust moves it.
  v.set_brakes(0.0);
  world.run_batch(world.time_s() + 10.0);
  CHECK(v.truth().ground_speed_m_s > 0.5);
  v.set_brakes(1.0);
  world.run_batch(world.time_s() + 10.0);
  CHECK(v.truth().ground_speed_m_s < 0.05);
  v.model().set_engine_running(-1, false);
  world.run_batch(world.time_s() + 3.0);
  CHECK_FALSE(sv.systems().engine_running);
  CHECK(sv.systems().phase == avsim::VehiclePhase::PreStart);
}

TEST_CASE("runway take-off in still air: lift-off within 10 % of the predicted ground roll, on "
          "the centreline, climb-out to the launch altitude", "[avsim][launch]") {
  avsim::World world = parked_world();
  avsim::SimulatedVehicle& sv = world.vehicle(0);
  avsim::Vehicle& v = sv.vehicle();
  start_engine(world);
  fdm::Model parked = v.model();  // for the prediction
  const TakeoffRun run = take_off(world);
  const avsim::LaunchStatus& ls = v.launch_status();
  // The prediction from the parked model (its attitude on the gear, mass and air).
  avsim::World w2 = parked_world();
  start_engine(w2);
  const double predicted_m = predicted_ground_roll_m(w2.vehicle(0).vehicle(), run.liftoff_tas_m_s);
  std::printf("[launch] still air: lift-off after %.1f m at %.1f m/s TAS (%.1f m/s EAS; rotation "
              "%.1f), predicted %.1f m (%+.1f %%); centreline: %.2f m max on the ground, %.2f m in "
              "the climb-out; launch altitude after %.1f s\n",
              run.liftoff_distance_m, run.liftoff_tas_m_s, ls.liftoff_speed_eas_m_s,
              ls.rotation_speed_eas_m_s, predicted_m,
              100.0 * (run.liftoff_distance_m / predicted_m - 1.0), run.max_ground_cross_track_m,
              run.max_air_cross_track_m, run.time_to_complete_s);
  CHECK(run.liftoff_distance_m > 50.0);
  CHECK(run.liftoff_distance_m == Approx(predicted_m).epsilon(0.10));
  CHECK(ls.liftoff_distance_m == Approx(run.liftoff_distance_m).margin(5.0));
  CHECK(run.max_ground_cross_track_m < 2.0);
  CHECK(run.max_air_cross_track_m < 10.0);
  REQUIRE(run.complete);
  CHECK(ls.liftoff_speed_eas_m_s >= ls.rotation_speed_eas_m_s);
  CHECK(sv.systems().phase == avsim::VehiclePhase::Flight);
  CHECK(v.mode() == avsim::FlightMode::FlightDirector);
  CHECK(v.truth().altitude_msl_m - 420.0 > 90.0);
  // Then it holds the launch altitude on the runway heading.
  world.run_batch(world.time_s() + 40.0);
  CHECK(v.truth().altitude_msl_m - 420.0 == Approx(100.0).margin(15.0));
  CHECK(std::abs(std::remainder(v.truth().psi_rad, 2.0 * M_PI)) < 10.0 * kDeg);
  CHECK_FALSE(sv.systems().on_ground);
}

TEST_CASE("runway take-off in a 5 m/s crosswind stays within 4 m of the centreline",
          "[avsim][launch]") {
  for (double from_deg : {90.0, 270.0}) {
    avsim::World world = parked_world(5.0, from_deg);
    start_engine(world);
    const TakeoffRun run = take_off(world);
    std::printf("[launch] crosswind 5 m/s from %.0f deg: lift-off after %.1f m, centreline %.2f m "
                "max on the ground, %.2f m in the climb-out\n",
                from_deg, run.liftoff_distance_m, run.max_ground_cross_track_m, run.max_air_cross_track_m);
    CHECK(run.liftoff_distance_m > 50.0);
    CHECK(run.max_ground_cross_track_m < 4.0);
    CHECK(run.max_air_cross_track_m < 15.0);
    CHECK(run.complete);
  }
}


TEST_CASE("a scenario starts the engine and launches a parked vehicle, which then flies its "
          "mission", "[avsim][launch][scenario]") {
  const avsim::Scenario s = avsim::parse_scenario(
      R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
           "vehicles": [ { "id": "uav-1",
             "parked": { "runway": "36", "power_up_s": 1, "engine_start_s": 2, "launch_s": 8 },
             "mission": { "routes": [ { "name": "circuit", "waypoints": [
               { "number": 1, "north_m": 2500, "east_m": 0, "altitude_m": 600, "speed_m_s": 40 },
               { "number": 2, "north_m": 2500, "east_m": 1500, "altitude_m": 600, "speed_m_s": 40 } ] } ] } } ] })",
      "plan.json", test_paths::source_dir() / "data");
  REQUIRE(s.vehicles.size() == 1);
  CHECK(s.vehicles[0].launch_runway == "36");
  CHECK(s.vehicles[0].launch_s == 8.0);
  avsim::World world = avsim::build_world(s);
  avsim::SimulatedVehicle& sv = world.vehicle(0);
  world.run_batch(5.0);
  CHECK(sv.systems().phase == avsim::VehiclePhase::PreLaunch);
  CHECK(sv.vehicle().mode() == avsim::FlightMode::Manual);
  world.run_batch(9.0);
  CHECK(sv.vehicle().mode() == avsim::FlightMode::Launch);
  CHECK(sv.systems().phase == avsim::VehiclePhase::Flight);  // rolling
  world.run_batch(90.0);
  CHECK(sv.vehicle().launch_status().phase == avsim::LaunchPhase::Complete);
  CHECK(sv.vehicle().mode() == avsim::FlightMode::Waypoint);
  CHECK(sv.vehicle().navigation_status().to_waypoint >= 1);
  CHECK_FALSE(sv.systems().on_ground);
  CHECK(sv.vehicle().truth().altitude_msl_m > 510.0);

  // A launch time before the engine start, or a launch waypoint the mission does not have.
  CHECK_THROWS_WITH(avsim::parse_scenario(
                        R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
                             "vehicles": [ { "id": "a", "parked": { "runway": "36", "launch_s": 8 } } ] })",
                        "plan.json", test_paths::source_dir() / "data"),
                    Catch::Contains("launch_s") && Catch::Contains("engine_start_s"));
  avsim::Scenario bad = s;
  bad.vehicles[0].launch_waypoint = 7;
  CHECK_THROWS_WITH(avsim::build_world(bad), Catch::Contains("launch_waypoint 7"));
}

TEST_CASE("take-off refusals: engine off, not on the ground, off the runway, bad waypoint, "
          "Launch through command_mode", "[avsim][launch]") {
  avsim::World world = parked_world();
  avsim::SimulatedVehicle& sv = world.vehicle(0);
  avsim::Vehicle& v = sv.vehicle();
  world.run_batch(3.0);
  const avsim::Runway* rw = sv.setup().terrain->find_runway("36");
  // Engine off.
  CHECK(v.command_launch(rw) == avsim::CommandResult::Invalid);
  CHECK_THAT(v.last_command_error(), Catch::Contains("no engine is running"));
  CHECK(v.mode() == avsim::FlightMode::Manual);
  v.model().set_engine_running(-1, true);
  world.run_batch(6.0);
  // No runway; the runway 18 (its threshold is 800 m away); a waypoint that does not exist.
  CHECK(v.command_launch(nullptr) == avsim::CommandResult::Invalid);
  CHECK_THAT(v.last_command_error(), Catch::Contains("no runway"));
  const avsim::Runway* rw18 = sv.setup().terrain->find_runway("18");
  REQUIRE(rw18 != nullptr);
  CHECK(v.command_launch(rw18) == avsim::CommandResult::Invalid);
  CHECK_THAT(v.last_command_error(), Catch::Contains("runway '18'") && Catch::Contains("along it"));
  avsim::Runway shifted = *rw;
  shifted.threshold_longitude_rad += 30.0 / (6.37e6 * std::cos(rw->threshold_latitude_rad));
  CHECK(v.command_launch(&shifted) == avsim::CommandResult::Invalid);
  CHECK_THAT(v.last_command_error(), Catch::Contains("off the centreline"));
  CHECK(v.command_launch(rw, 12) == avsim::CommandResult::UnknownWaypoint);
  CHECK(v.command_mode(avsim::FlightMode::Launch) == avsim::CommandResult::Invalid);
  CHECK(v.mode() == avsim::FlightMode::Manual);
  CHECK(v.launch_status().phase == avsim::LaunchPhase::None);
  // Airborne: nothing to launch from.
  auto flying = avsim_test::make_vehicle();
  CHECK(flying->command_launch(rw) == avsim::CommandResult::Invalid);
  CHECK_THAT(flying->last_command_error(), Catch::Contains("not on its wheels"));
  // Abort with nothing to abort.
  CHECK(v.abort_launch() == avsim::CommandResult::Invalid);
}

TEST_CASE("a take-off aborted on command or by an engine failure before rotation stops on the "
          "runway and reports launch abort", "[avsim][launch]") {
  for (bool engine_failure : {false, true}) {
    avsim::World world = parked_world();
    avsim::SimulatedVehicle& sv = world.vehicle(0);
    avsim::Vehicle& v = sv.vehicle();
    start_engine(world);
    const avsim::Runway* rw = sv.setup().terrain->find_runway("36");
    REQUIRE(v.command_launch(rw) == avsim::CommandResult::Accepted);
    world.run_batch(world.time_s() + 8.0);  // rolling at about 20 m/s
    const double speed = v.truth().ground_speed_m_s;
    CHECK(v.launch_status().phase == avsim::LaunchPhase::GroundRoll);
    if (engine_failure) {
      avsim::ScheduledFailure f;
      f.kind = avsim::FailureKind::EngineStop;
      sv.inject(f);
    } else {
      CHECK(v.abort_launch() == avsim::CommandResult::Accepted);
    }
    world.run_batch(world.time_s() + 25.0);
    const avsim::LaunchStatus& ls = v.launch_status();
    std::printf("[launch] abort (%s) at %.1f m/s: stopped %.1f m along the runway (length %.0f), "
                "%.2f m off the centreline: %s\n", engine_failure ? "engine failure" : "command",
                speed, ls.along_track_m, rw->length_m, ls.cross_track_m, ls.message.c_str());
    CHECK(speed > 10.0);
    CHECK(ls.phase == avsim::LaunchPhase::Aborted);
    CHECK_THAT(ls.message, Catch::Contains(engine_failure ? "engine stopped" : "on command"));
    CHECK(v.mode() == avsim::FlightMode::Manual);
    CHECK(v.truth().ground_speed_m_s < 0.1);
    CHECK(ls.along_track_m < rw->length_m);
    CHECK(std::abs(ls.cross_track_m) < 0.5 * rw->width_m);
    CHECK(sv.systems().phase == avsim::VehiclePhase::LaunchAbort);
    CHECK(sv.health().get(avsim::Subsystem::Vsm).state == avsim::HealthState::Warning);
    CHECK_FALSE(sv.systems().on_ground);  // not a crash
  }
}

TEST_CASE("catapult launch: the vehicle flies away at 1.3 Vs; a catapult too weak for it is a "
          "reported launch failure", "[avsim][launch][catapult]") {
  for (double speed_m_s : {38.0, 20.0}) {
    avsim::VehicleConfig cfg = avsim_test::tactical_config();
    cfg.launch.method = avsim::LaunchMethod::Catapult;
    cfg.launch.catapult_speed_m_s = speed_m_s;
    cfg.launch.catapult_stroke_m = 12.0;
    avsim::World world = parked_world_with(cfg);
    avsim::SimulatedVehicle& sv = world.vehicle(0);
    avsim::Vehicle& v = sv.vehicle();
    start_engine(world);
    REQUIRE(v.command_launch(nullptr) == avsim::CommandResult::Accepted);
    CHECK(v.launch_status().phase == avsim::LaunchPhase::Catapult);
    double max_agl = 0.0;
    for (int i = 0; i < 60 * 50 && v.launch_status().phase != avsim::LaunchPhase::Complete; ++i) {
      world.step();
      max_agl = std::max(max_agl, v.truth().altitude_agl_m);
    }
    const avsim::LaunchStatus& ls = v.launch_status();
    std::printf("[launch] catapult %.0f m/s over %.0f m: %s, left the rail at %.1f m/s EAS after "
                "%.2f s, highest %.1f m AGL %s\n", speed_m_s, cfg.launch.catapult_stroke_m,
                avsim::to_string(ls.phase), ls.liftoff_speed_eas_m_s,
                ls.liftoff_time_s - ls.start_time_s, max_agl, ls.message.c_str());
    REQUIRE(std::isfinite(ls.liftoff_speed_eas_m_s));
    if (speed_m_s > 30.0) {
      CHECK(ls.phase == avsim::LaunchPhase::Complete);
      CHECK(ls.liftoff_speed_eas_m_s == Approx(speed_m_s).margin(2.0));  // EAS, the rail's speed is ground speed
      CHECK(ls.liftoff_time_s - ls.start_time_s == Approx(2.0 * 12.0 / speed_m_s).margin(0.3));
      CHECK(v.truth().altitude_agl_m > 90.0);
      CHECK(sv.systems().phase == avsim::VehiclePhase::Flight);
    } else {
      CHECK(ls.phase == avsim::LaunchPhase::Failed);
      CHECK_THAT(ls.message, Catch::Contains("catapult launch failed"));
      CHECK(v.mode() == avsim::FlightMode::Manual);
      CHECK(sv.systems().phase == avsim::VehiclePhase::LaunchAbort);
      CHECK(sv.health().get(avsim::Subsystem::Vsm).state == avsim::HealthState::Emergency);
      CHECK(max_agl < 5.0);
    }
  }
}

TEST_CASE("the shipped take-off and catapult scenarios launch and fly their circuits",
          "[avsim][launch][scenario]") {
  for (const char* name : {"takeoff.json", "catapult.json"}) {
    const avsim::Scenario s =
        avsim::load_scenario(test_paths::source_dir() / "data" / "scenarios" / name);
    avsim::World world = avsim::build_world(s);
    avsim::SimulatedVehicle& sv = world.vehicle(0);
    const avsim::Vehicle& v = sv.vehicle();
    world.run_batch(9.0);
    CHECK(sv.systems().phase == avsim::VehiclePhase::PreLaunch);
    world.run_batch(150.0);
    const avsim::LaunchStatus& ls = v.launch_status();
    std::printf("[launch] %s: %s %s, off the ground after %.1f m, at 150 s: %s to waypoint %d, "
                "%.0f m above the runway\n", name, avsim::to_string(ls.method),
                avsim::to_string(ls.phase), ls.liftoff_distance_m, avsim::to_string(v.mode()),
                v.navigation_status().to_waypoint, v.truth().altitude_msl_m - 420.0);
    CHECK(ls.phase == avsim::LaunchPhase::Complete);
    CHECK(v.mode() == avsim::FlightMode::Waypoint);
    CHECK(v.navigation_status().waypoints_reached >= 1);
    CHECK(v.truth().altitude_msl_m - 420.0 > 150.0);
    CHECK_FALSE(sv.systems().on_ground);
    CHECK(sv.systems().phase == avsim::VehiclePhase::Flight);
  }
}
