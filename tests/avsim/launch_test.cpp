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

