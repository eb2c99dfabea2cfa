// VSM authorisation: discovery, LOI grants, control, override rules, relinquish, payload
// stations, several CUCS and vehicles, timeouts, refusal counting.
#include <catch2/catch.hpp>

#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::ControlledStationMode;
using vsm::RefusalReason;

TEST_CASE("discovery to the broadcast vehicle ID answers one Vehicle ID per vehicle and grants nothing",
          "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  a.discover(rig.t);
  rig.step(2);
  REQUIRE(a.vehicles().size() == 2);
  const auto* v1 = a.vehicle(kV1);
  REQUIRE(v1);
  REQUIRE(v1->identity);
  CHECK(v1->identity->vehicle_id_update == kV1);
  CHECK(v1->identity->vsm_id == kVsmId);
  CHECK(v1->identity->tail_number.view() == "AVSIM");
  CHECK(v1->identity->owning_id == 0x07);
  CHECK(rig.vsm->session_count() == 0);
  CHECK_FALSE(v1->authorisation);
}

TEST_CASE("a monitoring CUCS gets LOI 2 and status but every command it sends is refused", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  vsm::InertialStates is;
  is.latitude_rad = 0.875;
  is.altitude_m = 1234.5;
  rig.v1.set_inertial_states(is);
  rig.authorise(a, kV1, levels({2}));
  const auto* view = a.vehicle(kV1);
  REQUIRE(view->authorisation);
  CHECK(view->authorisation->loi_granted == levels({2}));
  CHECK(view->authorisation->loi_authorised == levels({2, 3, 4, 5}));
  CHECK(view->authorisation->controlled_station_mode == vsm::ControlStatus::NotInControl);
  rig.step(100);  // 1 s
  const auto* got = view->get<vsm::InertialStates>();
  REQUIRE(got);
  CHECK(got->latitude_rad == 0.875);
  CHECK(got->altitude_m == 1234.5);
  CHECK(view->count(vsm::MessageKind::InertialStates) >= 10);

  vsm::VehicleOperatingModeCommand mode;
  mode.mode = vsm::FlightPathControlMode::Loiter;
  vsm::VehicleSteeringCommand steer;
  steer.altitude_command_type = vsm::AltitudeCommandType::Altitude;
  vsm::EngineCommand engine;
  engine.command = vsm::EngineCommandType::Start;
  (void)a.send_all(kV1, {mode, steer, engine, vsm::VehicleLightsCommand{}, vsm::LoiterConfiguration{},
                         vsm::FlightTerminationCommand{}, vsm::VehicleConfigurationCommand{}},
                   rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::NotInControl) == 7);
  CHECK(rig.vsm->refusals_for(kA)[static_cast<std::size_t>(RefusalReason::NotInControl)] == 7);
  CHECK(rig.v1.commands_received() == 0);
  CHECK(rig.v1.operating_mode().mode == vsm::FlightPathControlMode::NoMode);
}

TEST_CASE("a CUCS with no session is refused and no unauthorised CUCS moves the vehicle", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  vsm::VehicleOperatingModeCommand mode;
  mode.mode = vsm::FlightPathControlMode::Waypoint;
  (void)a.send(kV1, mode, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::NoSession) == 1);
  CHECK(rig.v1.commands_received() == 0);
}

TEST_CASE("control, request denial, override and the holder-asked-too rule", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2, 4}));
  REQUIRE(rig.vsm->controller(kV1) == kA);
  CHECK(a.in_control(kV1));
  CHECK(a.vehicle(kV1)->authorisation->controlled_station_mode == vsm::ControlStatus::InControl);

  SECTION("a plain request while another CUCS controls is denied and counted; it monitors") {
    rig.authorise(b, kV1, levels({2, 4}));
    CHECK(rig.vsm->controller(kV1) == kA);
    CHECK_FALSE(b.in_control(kV1));
    CHECK(b.vehicle(kV1)->authorisation->loi_granted == levels({2}));
    CHECK(rig.refused(RefusalReason::ControlDenied) == 1);
  }
  SECTION("override takes control from a holder that only requested; the loser is told") {
    rig.authorise(b, kV1, levels({2, 4}), ControlledStationMode::OverrideControl);
    CHECK(rig.vsm->controller(kV1) == kB);
    CHECK(b.in_control(kV1));
    CHECK_FALSE(a.in_control(kV1));
    CHECK(a.vehicle(kV1)->authorisation->loi_granted == levels({2}));
    // The loser's commands are now refused.
    vsm::VehicleOperatingModeCommand mode;
    mode.mode = vsm::FlightPathControlMode::Loiter;
    (void)a.send(kV1, mode, rig.t);
    rig.step(2);
    CHECK(rig.refused(RefusalReason::NotInControl) == 1);
    CHECK(rig.v1.operating_mode().mode == vsm::FlightPathControlMode::NoMode);

    SECTION("override is refused when the holder asked for override too") {
      rig.authorise(a, kV1, levels({2, 4}), ControlledStationMode::OverrideControl);
      CHECK(rig.vsm->controller(kV1) == kB);
      CHECK(rig.refused(RefusalReason::ControlDenied) == 1);
    }
    SECTION("after the holder relinquishes, a plain request succeeds") {
      rig.authorise(b, kV1, levels({4}), ControlledStationMode::Relinquish);
      CHECK_FALSE(rig.vsm->controller(kV1).has_value());
      CHECK(b.vehicle(kV1)->authorisation->loi_granted == levels({2}));
      rig.authorise(a, kV1, levels({2, 4}));
      CHECK(rig.vsm->controller(kV1) == kA);
    }
  }
  SECTION("relinquish with no level ends the session and status stops") {
    rig.authorise(a, kV1, levels({}), ControlledStationMode::Relinquish);
    CHECK_FALSE(rig.vsm->controller(kV1).has_value());
    CHECK(rig.vsm->granted_loi(kV1, kA).mask() == 0);
    const auto before = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates);
    rig.step(100);
    CHECK(a.vehicle(kV1)->count(vsm::MessageKind::InertialStates) == before);
  }
}

TEST_CASE("LOI 5 is needed for launch and recovery modes, a missing mode is refused clearly", "[vsm]") {
  vsm::VehicleCapabilities caps = vsm::SimpleVehicle::default_capabilities();
  Rig rig;
  auto& a = rig.add_cucs(kA);
  rig.authorise(a, kV1, levels({2, 4}));
  vsm::VehicleOperatingModeCommand launch;
  launch.mode = vsm::FlightPathControlMode::Launch;
  (void)a.send(kV1, launch, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::InsufficientLoi) == 1);

  rig.authorise(a, kV1, levels({2, 4, 5}));
  CHECK(rig.vsm->granted_loi(kV1, kA) == levels({2, 4, 5}));
  (void)a.send(kV1, launch, rig.t);  // LOI 5 now, but the vehicle has no launch mode
  vsm::VehicleOperatingModeCommand terrain;
  terrain.mode = vsm::FlightPathControlMode::TerrainAvoidance;
  (void)a.send(kV1, terrain, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::ModeNotSupported) == 2);
  CHECK(rig.v1.commands_received() == 0);
  const auto& alerts = a.vehicle(kV1)->alerts;
  REQUIRE(alerts.size() == 2);
  CHECK(alerts[1].text.view() == "MODE TerrainAvoidance NOT SUPPORTED");
  CHECK(alerts[1].subsystem_id == vsm::SubsystemId::VsmStatus);

  vsm::VehicleOperatingModeCommand wp;
  wp.mode = vsm::FlightPathControlMode::Waypoint;
  (void)a.send(kV1, wp, rig.t);
  rig.step(120);
  CHECK(rig.v1.operating_mode().mode == vsm::FlightPathControlMode::Waypoint);
  REQUIRE(a.vehicle(kV1)->get<vsm::VehicleOperatingModeReport>());
  CHECK(a.vehicle(kV1)->get<vsm::VehicleOperatingModeReport>()->mode ==
        vsm::FlightPathControlMode::Waypoint);
  (void)caps;
}

TEST_CASE("payload station control follows the same rules per station", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& c = rig.add_cucs(kC);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.authorise(c, kV1, levels({2, 3}), ControlledStationMode::RequestControl, stations({1}));
  REQUIRE(rig.vsm->station_controller(kV1, 1) == kC);
  CHECK(c.vehicle(kV1)->authorisation->controlled_station == stations({1}));
  CHECK(c.vehicle(kV1)->authorisation->loi_granted == levels({2, 3}));
  CHECK(rig.vsm->controller(kV1) == kA);  // vehicle and payload control are separate

  vsm::PayloadSteeringCommand ps;
  ps.station = stations({1});
  ps.centreline_azimuth_rad = 0.5;
  (void)c.send(kV1, ps, rig.t);
  rig.step(2);
  REQUIRE(rig.v1.last_payload_steering());
  CHECK(rig.v1.last_payload_steering()->centreline_azimuth_rad == 0.5);

  ps.centreline_azimuth_rad = -0.25;
  (void)a.send(kV1, ps, rig.t);  // vehicle controller, but no LOI 3
  ps.station = stations({2});    // no such station
  (void)c.send(kV1, ps, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::InsufficientLoi) == 1);
  CHECK(rig.refused(RefusalReason::NoSuchStation) == 1);  // refused as such, with an alert
  CHECK(rig.refused(RefusalReason::StationNotControlled) == 0);
  CHECK(rig.v1.last_payload_steering()->centreline_azimuth_rad == 0.5);

  SECTION("another CUCS overrides the station; the first then cannot command it") {
    rig.authorise(a, kV1, levels({2, 3, 4}), ControlledStationMode::OverrideControl, stations({1}));
    CHECK(rig.vsm->station_controller(kV1, 1) == kA);
    CHECK(c.vehicle(kV1)->authorisation->controlled_station.bits() == 0);
    ps.station = stations({1});
    (void)c.send(kV1, ps, rig.t);
    rig.step(2);
    CHECK(rig.refused(RefusalReason::InsufficientLoi) == 2);
  }
  SECTION("a plain request for a held station is denied; override fails when the holder overrode") {
    auto& b = rig.add_cucs(kB);
    rig.authorise(b, kV1, levels({2, 3}), ControlledStationMode::RequestControl, stations({1}));
    CHECK(rig.vsm->station_controller(kV1, 1) == kC);
    CHECK(rig.refused(RefusalReason::ControlDenied) == 1);
    CHECK(b.vehicle(kV1)->authorisation->loi_granted == levels({2}));
    // b overrides c (who only requested), then c's override cannot take it back.
    rig.authorise(b, kV1, levels({2, 3}), ControlledStationMode::OverrideControl, stations({1}));
    CHECK(rig.vsm->station_controller(kV1, 1) == kB);
    CHECK(c.vehicle(kV1)->authorisation->controlled_station.bits() == 0);  // c was told
    rig.authorise(c, kV1, levels({2, 3}), ControlledStationMode::OverrideControl, stations({1}));
    CHECK(rig.vsm->station_controller(kV1, 1) == kB);
    CHECK(rig.refused(RefusalReason::ControlDenied) == 2);
    ps.station = stations({1});
    ps.centreline_azimuth_rad = 1.0;
    (void)c.send(kV1, ps, rig.t);  // refused: c holds no station
    rig.step(2);
    CHECK(rig.v1.last_payload_steering()->centreline_azimuth_rad == 0.5);
  }
  SECTION("relinquishing the station frees it") {
    rig.authorise(c, kV1, levels({3}), ControlledStationMode::Relinquish, stations({1}));
    CHECK_FALSE(rig.vsm->station_controller(kV1, 1).has_value());
    CHECK(rig.vsm->granted_loi(kV1, kC) == levels({2}));
  }
}

TEST_CASE("several CUCS and several vehicles at once: each controls its own", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.authorise(b, kV2, levels({2, 4}));
  rig.authorise(b, kV1, levels({2}));
  rig.authorise(a, kV2, levels({2}));
  CHECK(rig.vsm->controller(kV1) == kA);
  CHECK(rig.vsm->controller(kV2) == kB);
  CHECK(rig.vsm->session_count() == 4);
  vsm::VehicleLightsCommand l;
  l.lights = 0x0005;
  (void)a.send(kV1, l, rig.t);
  l.lights = 0x0003;
  (void)b.send(kV2, l, rig.t);
  (void)a.send(kV2, l, rig.t);  // monitor only there: refused
  rig.step(120);
  CHECK(rig.v1.lights_state().lights == 0x0005);
  CHECK(rig.v2.lights_state().lights == 0x0003);
  CHECK(rig.v2.commands_received() == 1);
  CHECK(rig.refused(RefusalReason::NotInControl) == 1);
  // Both CUCS see both vehicles' lights in the periodic #107.
  REQUIRE(b.vehicle(kV1)->get<vsm::VehicleLightsState>());
  CHECK(b.vehicle(kV1)->get<vsm::VehicleLightsState>()->lights == 0x0005);
  REQUIRE(a.vehicle(kV2)->get<vsm::VehicleLightsState>());
  CHECK(a.vehicle(kV2)->get<vsm::VehicleLightsState>()->lights == 0x0003);
}

TEST_CASE("a CUCS silent past the timeout loses control and the vehicle hears of it", "[vsm]") {
  vsm::VsmConfig cfg = immediate_config();
  cfg.cucs_timeout_s = 2.0;
  Rig rig(cfg);
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.authorise(b, kV1, levels({2}));
  SECTION("a silent payload operator loses its station") {
    auto& c = rig.add_cucs(kC);
    rig.authorise(c, kV1, levels({2, 3}), ControlledStationMode::RequestControl, stations({1}));
    REQUIRE(rig.vsm->station_controller(kV1, 1) == kC);
    rig.step_only({&a, &b}, 250);
    CHECK_FALSE(rig.vsm->station_controller(kV1, 1).has_value());
    REQUIRE(rig.v1.link_losses().size() == 1);
    CHECK(rig.v1.link_losses()[0].cucs_id == kC);
    CHECK_FALSE(rig.v1.link_losses()[0].had_vehicle_control);
    CHECK(rig.v1.link_losses()[0].stations_lost == stations({1}));
    CHECK(rig.vsm->controller(kV1) == kA);
  }
  SECTION("keep-alives keep the session (10 s of polling)") {
    rig.step(1000);
    CHECK(rig.vsm->controller(kV1) == kA);
    CHECK(rig.v1.link_losses().empty());
  }
  SECTION("silence: control is lost after 2 s, reported once, and a new request works") {
    rig.step_only({&b}, 150);  // 1.5 s: not yet
    CHECK(rig.vsm->controller(kV1) == kA);
    rig.step_only({&b}, 100);  // 2.5 s
    CHECK_FALSE(rig.vsm->controller(kV1).has_value());
    REQUIRE(rig.v1.link_losses().size() == 1);
    CHECK(rig.v1.link_losses()[0].cucs_id == kA);
    CHECK(rig.v1.link_losses()[0].had_vehicle_control);
    CHECK(rig.vsm->granted_loi(kV1, kB) == levels({2}));  // the live monitor is untouched
    CHECK(rig.vsm->stats().link_losses == 1);
    rig.authorise(b, kV1, levels({2, 4}));
    CHECK(rig.vsm->controller(kV1) == kB);
  }
}

TEST_CASE("authorised CUCS list limits who may be granted what", "[vsm]") {
  vsm::VehicleConfig vc;
  vc.authorised_cucs[kA] = levels({2});
  Rig rig(immediate_config(), vc);
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2, 4}));
  CHECK(rig.vsm->granted_loi(kV1, kA) == levels({2}));
  CHECK_FALSE(rig.vsm->controller(kV1).has_value());
  CHECK(a.vehicle(kV1)->authorisation->loi_authorised == levels({2}));
  rig.authorise(b, kV1, levels({2}));
  CHECK(rig.vsm->granted_loi(kV1, kB).mask() == 0);
  CHECK(rig.refused(RefusalReason::NotAuthorised) == 2);
  // Discovery by an unlisted CUCS does not reveal the vehicle (the other one is open to all).
  b.discover(rig.t);
  rig.step(2);
  CHECK(b.vehicle(kV2) != nullptr);
  CHECK_FALSE(b.vehicle(kV1)->identity.has_value());
}

TEST_CASE("reply_port sends answers to a fixed port of the sender's address", "[vsm]") {
  vsm::VsmConfig cfg = immediate_config();
  cfg.reply_port = 4587;
  Rig rig(cfg);
  auto listener = rig.net.attach(vsm::Endpoint::parse("10.0.1.1:4587"));
  auto& a = rig.add_cucs(kA);  // sends from 10.0.1.1:5000
  a.discover(rig.t);
  rig.step(2);
  CHECK(a.vehicles().empty());         // nothing came back to the sending port
  CHECK(listener->pending() == 1);     // both Vehicle IDs, packed in one datagram, at port 4587
}
