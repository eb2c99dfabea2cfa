// What avsim-vsm's vehicle adapter reports in Vehicle Operating States (Ed 2 #104, Ed 3 #3002):
// the AV State of each phase, the commanded values from the first report on, the heading command
// type guidance holds, the energy usage rate and the thrust, on the default UAV.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"

namespace {

constexpr double kDeg = fdm::units::kDegToRad;
constexpr std::uint32_t kId = 0x07000101;

avsim::VehicleSetup uav_setup() {
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav.json");
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.sensors.enabled = false;  // the truth: the reports are compared with exact values
  return s;
}

avsim::Mission one_leg_mission(double north_m, double east_m, double altitude_m) {
  avsim::Mission m;
  const fdm::InitialConditions ic = uav_setup().initial;
  m.origin_latitude_rad = ic.latitude_geod_rad;
  m.origin_longitude_rad = ic.longitude_rad;
  avsim::Route& r = m.routes.emplace_back();
  r.name = "main";
  avsim::Waypoint w;
  w.number = 1;
  w.position_type = avsim::PositionType::Relative;
  w.north_m = north_m;
  w.east_m = east_m;
  w.altitude_m = altitude_m;
  r.waypoints.push_back(w);
  return m;
}

}  // namespace

TEST_CASE("the first #3002 after start carries the commanded values, the in-flight AV State and "
          "a Course heading command in Waypoint mode", "[glue][telemetry]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  s.mission = one_leg_mission(3000.0, 3000.0, 1100.0);  // north-east, 100 m above the start
  world.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  const vsm::VehicleOperatingStates o = a.operating_states();  // before any step
  std::printf("[telemetry] first: state %d, alt %.1f m, course %.2f deg, heading %.2f deg, speed "
              "%.2f m/s, power %.1f %%, thrust %.1f %%, energy %.3f %% at %.5f %%/s\n",
              static_cast<int>(o.vehicle_state), o.commanded_altitude_m,
              o.commanded_course_rad / kDeg, o.commanded_heading_rad / kDeg, o.commanded_speed_m_s,
              o.power_level_percent, o.thrust_percent, o.current_propulsion_energy_percent,
              o.energy_usage_rate_percent_s);
  CHECK(o.vehicle_state == avsim_vsm::kAvStateFlight);
  CHECK(o.altitude_command_type == vsm::AltitudeCommandType::Altitude);
  CHECK(o.commanded_altitude_m == Approx(1100.0).margin(0.01));
  CHECK(o.heading_command_type == vsm::HeadingCommandType::Course);
  CHECK(o.commanded_course_rad == Approx(45.0 * kDeg).margin(0.5 * kDeg));  // to the waypoint
  CHECK(o.commanded_heading_rad == Approx(45.0 * kDeg).margin(0.5 * kDeg));  // no wind
  CHECK(o.commanded_speed_m_s == Approx(world.vehicle(0).vehicle().trim_airspeed_m_s()).epsilon(0.01));
  CHECK(o.power_level_percent > 5.0);
  CHECK(o.energy_usage_rate_percent_s > 1e-4);
  CHECK(o.thrust_percent > 1.0);
  CHECK(o.thrust_percent < 100.0);
}

TEST_CASE("#3002 energy usage rate is the rate the energy level falls; thrust is the share of "
          "full-throttle thrust, not the power level", "[glue][telemetry]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  s.mission = one_leg_mission(20000.0, 0.0, 1000.0);
  world.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  world.run_batch(30.0);
  const vsm::VehicleOperatingStates o30 = a.operating_states();
  double rate_sum = 0.0;
  int n = 0;
  while (world.time_s() < 90.0 - 1e-9) {
    world.step();
    rate_sum += a.operating_states().energy_usage_rate_percent_s;
    ++n;
  }
  const vsm::VehicleOperatingStates o90 = a.operating_states();
  const double fall = (o30.current_propulsion_energy_percent - o90.current_propulsion_energy_percent) / 60.0;
  const double reported = rate_sum / n;
  std::printf("[telemetry] energy falls %.5f %%/s, reported %.5f %%/s; power %.1f %%, thrust %.1f %%\n",
              fall, reported, o90.power_level_percent, o90.thrust_percent);
  REQUIRE(std::isfinite(reported));
  CHECK(fall > 1e-3);
  CHECK(reported == Approx(fall).epsilon(0.02));
  // In cruise the propeller gives a part of its full-throttle thrust (at the trim speed) that is
  // not the throttle setting.
  CHECK(o90.thrust_percent > 5.0);
  CHECK(o90.thrust_percent < 95.0);
  CHECK(std::abs(o90.thrust_percent - o90.power_level_percent) > 3.0);
  const auto& sys = world.vehicle(0).systems();
  CHECK(o90.thrust_percent == Approx(100.0 * sys.thrust_n / sys.available_thrust_n).margin(1e-9));

  // Full throttle (a climb at the speed limit): the thrust share rises with it.
  avsim::FlightDirectorCommand fd;
  fd.altitude_type = avsim::AltitudeCommandType::VerticalSpeed;
  fd.vertical_speed_m_s = 8.0;
  REQUIRE(world.vehicle(0).vehicle().command_flight_director(fd) == avsim::CommandResult::Accepted);
  world.run_batch(110.0);
  const vsm::VehicleOperatingStates climb = a.operating_states();
  std::printf("[telemetry] climbing: power %.1f %%, thrust %.1f %%\n", climb.power_level_percent,
              climb.thrust_percent);
  CHECK(climb.power_level_percent > o90.power_level_percent + 5.0);
  CHECK(climb.thrust_percent > o90.thrust_percent + 10.0);
}

TEST_CASE("#3002 heading command type follows what guidance holds in each mode",
          "[glue][telemetry]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  world.add_vehicle(s);  // no mission: holds the start heading
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  avsim::Vehicle& v = world.vehicle(0).vehicle();
  CHECK(a.operating_states().heading_command_type == vsm::HeadingCommandType::Heading);
  CHECK(a.operating_states().commanded_heading_rad == Approx(0.0).margin(1e-6));
  struct Case {
    avsim::HeadingCommandType type;
    vsm::HeadingCommandType wire;
  };
  for (const Case c : {Case{avsim::HeadingCommandType::Course, vsm::HeadingCommandType::Course},
                       Case{avsim::HeadingCommandType::HeadingAndCourse,
                            vsm::HeadingCommandType::HeadingAndCourse},
                       Case{avsim::HeadingCommandType::Roll, vsm::HeadingCommandType::Roll},
                       Case{avsim::HeadingCommandType::TurnRate, vsm::HeadingCommandType::HeadingRate},
                       Case{avsim::HeadingCommandType::Heading, vsm::HeadingCommandType::Heading}}) {
    avsim::FlightDirectorCommand fd;
    fd.heading_type = c.type;
    fd.heading_rad = fd.course_rad = 30.0 * kDeg;
    fd.roll_rad = 10.0 * kDeg;
    fd.turn_rate_rad_s = 2.0 * kDeg;
    REQUIRE(v.command_flight_director(fd) == avsim::CommandResult::Accepted);
    INFO(avsim::to_string(c.type));
    CHECK(a.operating_states().heading_command_type == c.wire);  // at once
    world.run_batch(world.time_s() + 5.0);
    CHECK(a.operating_states().heading_command_type == c.wire);
  }
  avsim::LoiterPattern p;
  p.latitude_rad = v.navigation().latitude_rad;
  p.longitude_rad = v.navigation().longitude_rad;
  p.radius_m = 600.0;
  REQUIRE(v.command_loiter(p) == avsim::CommandResult::Accepted);
  world.run_batch(world.time_s() + 120.0);
  const vsm::VehicleOperatingStates o = a.operating_states();
  CHECK(o.heading_command_type == vsm::HeadingCommandType::Course);
  // The course steered to on a circle is about the velocity's direction once on it.
  const auto& vel = v.navigation().velocity_ned_m_s;
  const double track = std::atan2(vel.y(), vel.x());
  std::printf("[telemetry] loiter: commanded course %.1f deg, track %.1f deg\n",
              o.commanded_course_rad / kDeg, track / kDeg);
  CHECK(std::abs(std::remainder(o.commanded_course_rad - track, 2.0 * M_PI)) < 40.0 * kDeg);
}

TEST_CASE("#3002 AV State through engine failure and flight termination; the values survive Ed 3 "
          "and Ed 2.5 encoding", "[glue][telemetry]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  s.mission = one_leg_mission(20000.0, 0.0, 1000.0);
  world.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  world.run_batch(10.0);
  const vsm::VehicleOperatingStates flying = a.operating_states();
  CHECK(flying.vehicle_state == avsim_vsm::kAvStateFlight);

  // Both editions carry the reported values (Ed 3 within its LSBs; Ed 2.5 has no AV State or
  // thrust field).
  vsm::Header h;
  h.vehicle_id = kId;
  h.time_s = 1.8e9;  // Unix seconds (Ed 3 counts from 2000)
  std::array<std::uint8_t, 600> buf{};
  vsm::Edition3Codec ed3;
  const vsm::EncodeResult e3 = ed3.encode(h, flying, buf);
  INFO("Ed 3 encode: " << vsm::to_string(e3.status) << " field " << e3.field);
  REQUIRE(e3.ok());
  vsm::Header rh;
  vsm::Message rm;
  REQUIRE(ed3.decode_frame(std::span(buf.data(), e3.size), rh, rm).ok());
  const auto& d3 = std::get<vsm::VehicleOperatingStates>(rm);
  CHECK(d3.vehicle_state == avsim_vsm::kAvStateFlight);
  CHECK(d3.heading_command_type == vsm::HeadingCommandType::Course);
  CHECK(d3.energy_usage_rate_percent_s == Approx(flying.energy_usage_rate_percent_s).margin(0.0001));
  CHECK(d3.thrust_percent == Approx(flying.thrust_percent).margin(0.5));
  CHECK(d3.commanded_speed_m_s == Approx(flying.commanded_speed_m_s).margin(0.25));
  vsm::Edition25Codec ed25;
  const vsm::EncodeResult e2 = ed25.encode(h, flying, buf);
  INFO("Ed 2.5 encode: " << vsm::to_string(e2.status) << " field " << e2.field);
  REQUIRE(e2.ok());
  vsm::Message rm2;
  REQUIRE(ed25.decode_frame(std::span(buf.data(), e2.size), rh, rm2).ok());
  const auto& d2 = std::get<vsm::VehicleOperatingStates>(rm2);
  CHECK(d2.heading_command_type == vsm::HeadingCommandType::Course);
  CHECK(d2.energy_usage_rate_percent_s == Approx(flying.energy_usage_rate_percent_s).epsilon(1e-6));
  CHECK(d2.commanded_altitude_m == Approx(1000.0).margin(0.01));
  CHECK(d2.power_level_percent == Approx(flying.power_level_percent).margin(0.5));

  avsim::ScheduledFailure f;
  f.kind = avsim::FailureKind::EngineStop;
  world.vehicle(0).inject(f);
  world.run_batch(30.0);
  const vsm::VehicleOperatingStates glide = a.operating_states();
  std::printf("[telemetry] engine out: state %d, thrust %.1f %%, usage %.5f %%/s, altitude type %d\n",
              static_cast<int>(glide.vehicle_state), glide.thrust_percent,
              glide.energy_usage_rate_percent_s, static_cast<int>(glide.altitude_command_type));
  CHECK(glide.vehicle_state == avsim_vsm::kAvStateContingency);
  CHECK(glide.thrust_percent < 1.0);
  CHECK(glide.energy_usage_rate_percent_s == 0.0);
  CHECK(glide.altitude_command_type == vsm::AltitudeCommandType::None);
  CHECK(glide.heading_command_type == vsm::HeadingCommandType::Course);

  world.vehicle(0).arm_termination();
  REQUIRE(world.vehicle(0).execute_termination() == avsim::CommandResult::Accepted);
  world.step();
  CHECK(a.operating_states().vehicle_state == avsim_vsm::kAvStateTerminated);
  CHECK(a.operating_states().heading_command_type == vsm::HeadingCommandType::None);
  world.run_batch(400.0);  // falls to the ground
  CHECK(world.vehicle(0).systems().on_ground);
  CHECK(a.operating_states().vehicle_state == avsim_vsm::kAvStateLanded);
}

TEST_CASE("a parked vehicle reports power up, pre-start and, once its engine runs (#45), "
          "pre-launch; it stays on its wheels", "[glue][telemetry][parked]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  const fdm::InitialConditions cruise = s.initial;
  s.initial = fdm::InitialConditions{};
  s.initial.latitude_geod_rad = cruise.latitude_geod_rad;
  s.initial.longitude_rad = cruise.longitude_rad;
  s.initial.terrain_elevation_m = 420.0;
  s.initial.altitude_agl_m = 0.45;  // on its wheels (gear contact points 0.45 m below the CG)
  s.initial.velocity_ned_m_s = Eigen::Vector3d::Zero();
  s.initial.psi_rad = 90.0 * kDeg;
  s.parked = true;
  s.power_up_s = 3.0;
  world.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  const auto& sv = world.vehicle(0);
  CHECK(a.operating_states().vehicle_state == vsm::VehicleState::PowerUp);
  CHECK(sv.vehicle().mode() == avsim::FlightMode::Manual);
  CHECK(a.operating_mode().mode == vsm::FlightPathControlMode::NoMode);
  world.run_batch(2.0);
  CHECK(a.operating_states().vehicle_state == vsm::VehicleState::PowerUp);
  world.run_batch(10.0);
  const vsm::VehicleOperatingStates pre = a.operating_states();
  CHECK(pre.vehicle_state == vsm::VehicleState::PreStart);
  CHECK(pre.energy_usage_rate_percent_s == 0.0);
  CHECK(pre.power_level_percent == Approx(20.0).margin(1e-9));  // the ground idle setting
  CHECK(pre.heading_command_type == vsm::HeadingCommandType::None);
  const fdm::Model& model = sv.vehicle().model();
  CHECK(model.property(model.find_property("fcs/left-brake-cmd-norm")) == 1.0);

  vsm::EngineCommand start;
  start.engine_number = 0;
  start.command = vsm::EngineCommandType::Start;
  REQUIRE(a.command_engine(start) == vsm::CommandResult::Accepted);
  world.run_batch(30.0);
  const vsm::VehicleOperatingStates run = a.operating_states();
  const auto& t = sv.vehicle().truth();
  std::printf("[telemetry] parked: state %d, usage %.5f %%/s, thrust %.1f %%, AGL %.2f m, ground "
              "speed %.2f m/s\n", static_cast<int>(run.vehicle_state),
              run.energy_usage_rate_percent_s, run.thrust_percent, t.altitude_agl_m,
              t.ground_speed_m_s);
  CHECK(run.vehicle_state == vsm::VehicleState::PreLaunch);
  CHECK(run.energy_usage_rate_percent_s > 0.0);  // idling
  CHECK(run.thrust_percent > 1.0);               // idle thrust
  CHECK(run.thrust_percent < 30.0);
  CHECK_FALSE(sv.systems().on_ground);           // not a crash: it never flew
  CHECK(t.altitude_agl_m < 1.0);                 // still on its wheels
  CHECK(t.ground_speed_m_s < 0.05);              // the brakes hold the idle thrust
}

TEST_CASE("#102 AGL altitude is the height above the terrain, and flying into it raises a #1100 "
          "alert", "[glue][telemetry][terrain]") {
  avsim::World world;
  avsim::VehicleSetup s = uav_setup();
  s.terrain = std::make_shared<avsim::Terrain>(960.0);  // 40 m below the cruise altitude
  world.add_vehicle(s);
  avsim_vsm::SimulatedVehicleAdapter a{world.vehicle(0), kId, 0.0};
  world.step();
  const vsm::AirAndGroundRelativeStates air = a.air_and_ground_relative_states();
  CHECK(air.agl_altitude_m == Approx(air.wgs84_altitude_m - 960.0).margin(1e-6));
  CHECK(air.agl_altitude_m == Approx(40.0).margin(1.0));
  avsim::FlightDirectorCommand fd;
  fd.altitude_type = avsim::AltitudeCommandType::VerticalSpeed;
  fd.vertical_speed_m_s = -3.0;
  REQUIRE(world.vehicle(0).vehicle().command_flight_director(fd) == avsim::CommandResult::Accepted);
  std::vector<vsm::SubsystemStatusAlert> alerts;
  while (world.time_s() < 60.0 && !world.vehicle(0).systems().on_ground) {
    world.step();
    a.update();
    a.take_subsystem_alerts(alerts);
  }
  REQUIRE(world.vehicle(0).systems().on_ground);
  const auto it = std::find_if(alerts.begin(), alerts.end(), [](const vsm::SubsystemStatusAlert& x) {
    return x.subsystem_id == vsm::SubsystemId::Mechanical;
  });
  REQUIRE(it != alerts.end());
  std::printf("[telemetry] terrain impact at t = %.1f s: alert '%s'\n", world.time_s(),
              std::string(it->text.view()).c_str());
  CHECK(it->priority == vsm::SubsystemState::Failed);
  CHECK_THAT(std::string(it->text.view()), Catch::Contains("ground contact (terrain 960 m)"));
  CHECK(a.operating_states().vehicle_state == avsim_vsm::kAvStateLanded);
}
