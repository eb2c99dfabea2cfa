// VSM vehicle commands: steering in every command type, loiter, engine, lights, flight
// termination, vehicle configuration, mode preference; value checks; what reaches the vehicle.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::RefusalReason;

namespace {

struct ControlledRig : Rig {
  vsm::CucsClient& a;
  ControlledRig() : Rig(), a(add_cucs(kA)) { authorise(a, kV1, levels({2, 4})); }
  void send(const vsm::Message& m) {
    (void)a.send(kV1, m, t);
    step(2);
  }
};

}  // namespace

TEST_CASE("steering commands of every altitude and heading command type reach the vehicle as sent",
          "[vsm]") {
  ControlledRig rig;
  int sent = 0;
  for (int alt = 0; alt <= 3; ++alt) {
    for (int hdg = 0; hdg <= 5; ++hdg) {
      vsm::VehicleSteeringCommand c;
      c.altitude_command_type = static_cast<vsm::AltitudeCommandType>(alt);
      c.heading_command_type = static_cast<vsm::HeadingCommandType>(hdg);
      c.commanded_altitude_m = 1000.0 + 10 * alt;
      c.commanded_vertical_speed_m_s = 2.5;
      c.commanded_heading_rad = 0.25 * hdg;
      c.commanded_course_rad = 0.5;
      c.commanded_turn_rate_rad_s = 0.0625;
      c.commanded_roll_rate_rad_s = 0.125;
      c.commanded_roll_rad = -0.25;
      c.commanded_speed_m_s = 30.5;
      c.speed_type = vsm::SpeedType::True;
      c.commanded_waypoint_number = 7;
      c.altimeter_setting_pa = 101325.0;
      c.altitude_type = vsm::AltitudeType::Wgs84;
      c.loiter_latitude_rad = 0.875;
      c.loiter_longitude_rad = 0.125;
      rig.send(c);
      ++sent;
      REQUIRE(rig.v1.last_steering());
      CHECK(*rig.v1.last_steering() == c);  // values exact in F4/D8
    }
  }
  CHECK(rig.v1.commands_accepted() == static_cast<std::size_t>(sent));
  CHECK(rig.vsm->stats().commands_to_vehicle == static_cast<std::uint64_t>(sent));
  // The commanded values come back in Vehicle Operating States.
  rig.step(60);
  const auto* ops = rig.a.vehicle(kV1)->get<vsm::VehicleOperatingStates>();
  REQUIRE(ops);
  CHECK(ops->commanded_altitude_m == 1030.0);
  CHECK(ops->heading_command_type == vsm::HeadingCommandType::HeadingRate);
}

TEST_CASE("commands with unnamed enumerations or out-of-range values are refused as BadValue",
          "[vsm]") {
  ControlledRig rig;
  vsm::VehicleSteeringCommand s;
  s.altitude_command_type = static_cast<vsm::AltitudeCommandType>(9);
  rig.send(s);
  s = {};
  s.loiter_latitude_rad = 2.0;  // beyond the pole
  rig.send(s);
  vsm::LoiterConfiguration l;
  l.radius_m = -5.0;
  rig.send(l);
  vsm::EngineCommand e;
  e.engine_number = 3;  // the vehicle has one engine
  rig.send(e);
  vsm::VehicleConfigurationCommand vc;
  vc.initial_propulsion_energy_percent = 150.0;
  rig.send(vc);
  vsm::FlightTerminationCommand ft;
  ft.state = static_cast<vsm::FlightTerminationState>(7);
  rig.send(ft);
  vsm::VehicleOperatingModeCommand m;
  m.mode = static_cast<vsm::FlightPathControlMode>(5);  // reserved
  rig.send(m);
  CHECK(rig.refused(RefusalReason::BadValue) == 7);
  CHECK(rig.v1.commands_received() == 0);
}

TEST_CASE("loiter, engine, lights, termination, configuration and preference are applied and reported",
          "[vsm]") {
  ControlledRig rig;
  vsm::LoiterConfiguration l;
  l.loiter_type = vsm::LoiterType::Racetrack;
  l.radius_m = 500.0;
  l.length_m = 2000.0;
  l.bearing_rad = 1.5;
  l.direction = vsm::LoiterDirection::Clockwise;
  l.altitude_m = 1500.0;
  l.speed_m_s = 28.0;
  rig.send(l);
  REQUIRE(rig.v1.last_loiter());
  CHECK(*rig.v1.last_loiter() == l);

  vsm::EngineCommand e;
  e.command = vsm::EngineCommandType::Start;
  rig.send(e);
  CHECK(rig.v1.engine_states()[0].engine_status == vsm::EngineStatus::Started);

  vsm::VehicleLightsCommand lights;
  lights.lights = 0x00A5;
  rig.send(lights);

  vsm::FlightTerminationCommand ft;
  ft.state = vsm::FlightTerminationState::Execute;  // not armed yet: the vehicle rejects
  rig.send(ft);
  CHECK(rig.refused(RefusalReason::VehicleRejected) == 1);
  CHECK(rig.v1.flight_termination_report().state == vsm::FlightTerminationState::Reset);
  ft.state = vsm::FlightTerminationState::Arm;
  ft.mode = 2;
  rig.send(ft);

  vsm::VehicleConfigurationCommand vc;
  vc.initial_propulsion_energy_percent = 80.0;
  rig.send(vc);
  REQUIRE(rig.v1.last_configuration_command());
  CHECK(rig.v1.last_configuration_command()->initial_propulsion_energy_percent == 80.0);

  vsm::ModePreferenceCommand mp;
  mp.altitude_mode = 1;
  mp.speed_mode = 2;
  mp.course_heading_mode = 3;
  rig.send(mp);
  CHECK(rig.v1.mode_preference_report().speed_mode == 2);

  rig.step(110);  // > 1 s: every 1 Hz report has been sent since
  const auto* view = rig.a.vehicle(kV1);
  REQUIRE(view->get<vsm::EngineOperatingStates>());
  CHECK(view->get<vsm::EngineOperatingStates>()->reported_engine_command ==
        vsm::EngineCommandType::Start);
  REQUIRE(view->get<vsm::VehicleLightsState>());
  CHECK(view->get<vsm::VehicleLightsState>()->lights == 0x00A5);
  REQUIRE(view->get<vsm::FlightTerminationModeReport>());
  CHECK(view->get<vsm::FlightTerminationModeReport>()->state == vsm::FlightTerminationState::Arm);
  CHECK(view->get<vsm::FlightTerminationModeReport>()->mode == 2);
  REQUIRE(view->get<vsm::VehicleOperatingStates>());
  CHECK(view->get<vsm::VehicleOperatingStates>()->current_propulsion_energy_percent == 80.0);
}

TEST_CASE("EO/IR payload command needs the station and reaches the vehicle", "[vsm]") {
  Rig rig;
  auto& c = rig.add_cucs(kC);
  rig.authorise(c, kV1, levels({2, 3}), vsm::ControlledStationMode::RequestControl, stations({1}));
  vsm::EoIrLaserPayloadCommand cmd;
  cmd.station = stations({1});
  cmd.system_operating_mode = vsm::PayloadOperatingMode::Standby;
  cmd.pointing_mode = vsm::PayloadPointingMode::SlewRateRelativeToVehicle;
  (void)c.send(kV1, cmd, rig.t);
  rig.step(120);
  REQUIRE(rig.v1.last_eo_ir());
  CHECK(*rig.v1.last_eo_ir() == cmd);
  const auto* st = c.vehicle(kV1)->get<vsm::EoIrLaserOperatingState>();
  REQUIRE(st);
  CHECK(st->system_operating_mode == vsm::PayloadOperatingMode::Standby);
  CHECK(st->pointing_mode_state == vsm::PayloadPointingMode::SlewRateRelativeToVehicle);
  CHECK(st->station == stations({1}));
}

TEST_CASE("a loiter type the vehicle lacks (Hover on a fixed wing) is refused clearly, in #41 and #803",
          "[vsm]") {
  vsm::set_log_level(vsm::LogLevel::Off);
  vsm::InMemoryNetwork net;
  auto vsm_t = net.attach(vsm::Endpoint::parse("10.0.0.1:4586"));
  auto cucs_t = net.attach(vsm::Endpoint::parse("10.0.1.1:5000"));
  vsm::VehicleCapabilities caps = vsm::SimpleVehicle::default_capabilities();
  caps.loiter_types = {vsm::LoiterType::Circular, vsm::LoiterType::Racetrack};
  REQUIRE_FALSE(caps.supports(vsm::LoiterType::Hover));
  REQUIRE(vsm::SimpleVehicle::default_capabilities().supports(vsm::LoiterType::Hover));  // empty = all
  vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(kV1), caps};
  vsm::VsmConfig cfg = immediate_config();
  cfg.vsm_id = kVsmId;
  vsm::Vsm core{cfg, *vsm_t};
  core.add_vehicle(v, {});
  vsm::CucsClientConfig cc;
  cc.cucs_id = kA;
  cc.vsm = vsm_t->local_endpoint();
  vsm::CucsClient a{cc, *cucs_t};
  double t = 1.8e9;
  auto step = [&](int n) {
    for (int i = 0; i < n; ++i) {
      t += 0.01;
      core.service(t);
      a.poll(t);
    }
  };
  a.request_loi(kV1, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, t);
  step(2);
  REQUIRE(core.controller(kV1) == kA);

  vsm::LoiterConfiguration hover;
  hover.loiter_type = vsm::LoiterType::Hover;
  hover.radius_m = 0.0;
  (void)a.send(kV1, hover, t);
  step(2);
  CHECK(core.stats().count(RefusalReason::ModeNotSupported) == 1);
  CHECK_FALSE(v.last_loiter().has_value());
  REQUIRE(a.vehicle(kV1)->alerts.size() == 1);
  CHECK(a.vehicle(kV1)->alerts[0].text.view() == "LOITER Hover NOT SUPPORTED");
  CHECK(a.vehicle(kV1)->alerts[0].warning_id == 4304);

  vsm::LoiterConfiguration circle;
  circle.loiter_type = vsm::LoiterType::Circular;
  circle.radius_m = 300.0;
  (void)a.send(kV1, circle, t);
  step(2);
  REQUIRE(v.last_loiter().has_value());
  CHECK(v.last_loiter()->radius_m == 300.0);

  // A mission with a hovering loiter waypoint is aborted at that item; the current one stays.
  vsm::Mission m;
  m.mission_id = "HOVER";
  vsm::PositionWaypoint wp;
  wp.waypoint_number = 1;
  wp.latitude_rad = 0.8;
  wp.longitude_rad = 0.1;
  wp.altitude_m = 500.0;
  vsm::LoiterWaypoint lw;
  lw.waypoint_number = 1;
  lw.loiter_type = vsm::LoiterType::Hover;
  m.items = {wp, lw};
  (void)a.upload_mission(kV1, m, t);
  step(3);
  CHECK(core.stats().count(RefusalReason::ModeNotSupported) == 2);
  CHECK_FALSE(a.vehicle(kV1)->upload_complete);
  CHECK(a.vehicle(kV1)->mission_status->status == vsm::MissionTransferStatus::Aborted);
  CHECK(v.current_mission().empty());
}
