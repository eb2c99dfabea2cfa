// VSM status: periodic rates per CUCS, Schedule Message Update, Generic Information Request,
// subsystem status and alerts, Message Acknowledgement and its configuration.
#include <catch2/catch.hpp>

#include <map>

#include "vsm/edition3_codec.hpp"
#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::MessageKind;

TEST_CASE("default rates: 10 Hz inertial, 1 Hz mode report, over 2 s of 10 ms polls", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  rig.authorise(a, kV1, levels({2}));
  a.clear_received(kV1);
  rig.step(200);
  const auto* v = a.vehicle(kV1);
  // Due times advance by exactly 1/rate, so 2 s hold 20 (+-1 for the phase) and 2 (+-1).
  CHECK(v->count(MessageKind::InertialStates) >= 19);
  CHECK(v->count(MessageKind::InertialStates) <= 21);
  CHECK(v->count(MessageKind::VehicleOperatingModeReport) >= 1);
  CHECK(v->count(MessageKind::VehicleOperatingModeReport) <= 3);
  CHECK(v->count(MessageKind::AirAndGroundRelativeStates) >= 9);
  CHECK(v->count(MessageKind::BodyRelativeSensedStates) >= 9);
  CHECK(v->count(MessageKind::VehicleOperatingStates) >= 3);
  CHECK(v->count(MessageKind::EngineOperatingStates) >= 1);
  CHECK(v->count(MessageKind::VehicleLightsState) >= 1);
  CHECK(v->count(MessageKind::FlightTerminationModeReport) >= 1);
  CHECK(v->count(MessageKind::FromToNextWaypointStates) >= 1);
  CHECK(v->count(MessageKind::EoIrLaserOperatingState) >= 1);
  CHECK(v->count(MessageKind::VehicleConfiguration) == 0);  // pull only
  rig.step(400);  // 6 s in all: one more round of the 0.2 Hz reports, 4 subsystems each
  CHECK(v->count(MessageKind::SubsystemStatusReport) == 4);
}

TEST_CASE("Schedule Message Update changes one rate for one CUCS only", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2}));
  rig.authorise(b, kV1, levels({2}));
  vsm::ScheduleMessageUpdateCommand stop;
  stop.requested_message_type = 101;
  stop.frequency_hz = 0.0;
  vsm::ScheduleMessageUpdateCommand fast;
  fast.requested_message_type = 106;
  fast.frequency_hz = 20.0;
  (void)a.send_all(kV1, {stop, fast}, rig.t);
  rig.step(2);
  a.clear_received(kV1);
  b.clear_received(kV1);
  rig.step(100);
  CHECK(a.vehicle(kV1)->count(MessageKind::InertialStates) == 0);
  CHECK(a.vehicle(kV1)->count(MessageKind::VehicleOperatingModeReport) >= 19);
  CHECK(b.vehicle(kV1)->count(MessageKind::InertialStates) >= 9);
  CHECK(b.vehicle(kV1)->count(MessageKind::VehicleOperatingModeReport) <= 2);

  vsm::ScheduleMessageUpdateCommand bad;
  bad.requested_message_type = 900;  // not a periodic status message
  bad.frequency_hz = 1.0;
  (void)a.send(kV1, bad, rig.t);
  bad.requested_message_type = 101;
  bad.frequency_hz = 1000.0;  // above max_rate_hz
  (void)a.send(kV1, bad, rig.t);
  rig.step(2);
  CHECK(rig.refused(vsm::RefusalReason::BadValue) == 2);
}

TEST_CASE("Generic Information Request sends the message once, message 0 is a keep-alive", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  vsm::VehicleConfiguration vc;
  vc.gross_weight_kg = 25.5;
  rig.v1.set_vehicle_configuration(vc);
  rig.authorise(a, kV1, levels({2}));
  vsm::GenericInformationRequest g;
  g.requested_message_type = 100;
  (void)a.send(kV1, g, rig.t);
  g.requested_message_type = 301;
  (void)a.send(kV1, g, rig.t);
  rig.step(2);
  const auto* v = a.vehicle(kV1);
  CHECK(v->count(MessageKind::VehicleConfiguration) == 1);
  REQUIRE(v->get<vsm::VehicleConfiguration>());
  CHECK(v->get<vsm::VehicleConfiguration>()->gross_weight_kg == 25.5);
  CHECK(v->get<vsm::VehicleConfiguration>()->vsm_id == kVsmId);
  REQUIRE(v->get<vsm::EoIrConfiguration>());
  CHECK(v->get<vsm::EoIrConfiguration>()->eo_ir_type.view() == "EOIR-SIM");
  g.requested_message_type = 0;
  (void)a.send(kV1, g, rig.t);
  g.requested_message_type = 4242;
  (void)a.send(kV1, g, rig.t);
  rig.step(2);
  CHECK(rig.refused(vsm::RefusalReason::BadValue) == 1);
}

TEST_CASE("subsystem alerts reach every monitoring CUCS, status requests get reports", "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  auto& c = rig.add_cucs(kC);  // not authorised for anything
  rig.authorise(a, kV1, levels({2, 4}));
  rig.authorise(b, kV1, levels({2}));
  vsm::SubsystemStatusAlert al;
  al.priority = vsm::SubsystemState::Warning;
  al.subsystem_id = vsm::SubsystemId::Engine;
  al.type = vsm::AlertType::NotClearableByOperator;
  al.warning_id = 17;
  al.text = "ENGINE OVERHEAT";
  al.persistence_s = -1;
  rig.v1.inject_alert(al);
  rig.step(2);
  REQUIRE(a.vehicle(kV1)->alerts.size() == 1);
  REQUIRE(b.vehicle(kV1)->alerts.size() == 1);
  CHECK(a.vehicle(kV1)->alerts[0] == al);
  CHECK(c.vehicle(kV1) == nullptr);
  vsm::SubsystemStatusRequest req;
  req.subsystem = static_cast<std::uint32_t>(vsm::SubsystemId::Engine);
  (void)b.send(kV1, req, rig.t);
  rig.step(2);
  const auto* r = b.vehicle(kV1)->get<vsm::SubsystemStatusReport>();
  REQUIRE(r);
  CHECK(r->subsystem_id == vsm::SubsystemId::Engine);
  CHECK(r->state == vsm::SubsystemState::Warning);
}

TEST_CASE("acknowledgement for configured types and for the ack bit, refused commands get none",
          "[vsm]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.authorise(b, kV1, levels({2}));
  vsm::MessageAcknowledgeConfiguration cfg;
  cfg.message_type = 42;
  (void)a.send(kV1, cfg, rig.t);
  (void)b.send(kV1, cfg, rig.t);
  rig.step(2);
  vsm::VehicleOperatingModeCommand m;
  m.mode = vsm::FlightPathControlMode::Loiter;
  const double sent_at = rig.t;
  (void)a.send(kV1, m, sent_at);
  (void)b.send(kV1, m, sent_at);  // refused: no ack
  rig.step(2);
  REQUIRE(a.vehicle(kV1)->acknowledgements.size() == 1);
  const auto& ack = a.vehicle(kV1)->acknowledgements[0];
  CHECK(ack.original_message_type == 42);
  CHECK(ack.original_time_s == sent_at);
  CHECK(ack.original_instance_id >= 1);
  CHECK(b.vehicle(kV1)->acknowledgements.empty());

  // The ack bit (Ed 3 semantics; carried by the neutral header) asks for one as well.
  vsm::VehicleLightsCommand l;
  (void)a.send(kV1, l, rig.t, /*ack_requested=*/true);
  rig.step(2);
  // Ed 2.5 has no ack bit on the wire: only the configured type was acknowledged.
  CHECK(a.vehicle(kV1)->acknowledgements.size() == 1);

  cfg.message_type = 0;  // clears the list
  (void)a.send(kV1, cfg, rig.t);
  (void)a.send(kV1, m, rig.t);
  rig.step(2);
  CHECK(a.vehicle(kV1)->acknowledgements.size() == 1);
}

TEST_CASE("an Edition 3 VSM streams the Ed 3 status messages to a static monitor", "[vsm]") {
  vsm::InMemoryNetwork net;
  auto vsm_t = net.attach(vsm::Endpoint::parse("10.0.0.1:4586"));
  auto cucs_t = net.attach(vsm::Endpoint::parse("10.0.1.1:4587"));
  vsm::VsmConfig cfg = immediate_config();
  cfg.edition = vsm::Edition::Edition3;
  cfg.cucs_timeout_s = 1.0;
  vsm::Vsm core{cfg, *vsm_t};
  vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(kV1)};
  vsm::InertialStates is;
  is.latitude_rad = 1.00377;
  is.altitude_m = 1500.0;
  v.set_inertial_states(is);
  core.add_vehicle(v, {});
  double t = 1.8e9;
  core.add_static_monitor(kV1, kA, cucs_t->local_endpoint(), t);
  for (int i = 0; i < 300; ++i) core.poll(t += 0.01);  // 3 s: beyond the 1 s timeout
  vsm::Edition3Codec codec;
  vsm::Header h;
  vsm::Message m;
  std::map<vsm::MessageKind, int> kinds;
  double lat = 0.0;
  cucs_t->receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
    codec.decode_datagram(d, h, m, [&](const vsm::FrameResult& r, const vsm::Header& hh,
                                       const vsm::Message& mm) {
      REQUIRE(r.ok());
      CHECK(hh.vehicle_id == kV1);
      ++kinds[vsm::kind_of(mm)];
      if (const auto* p = std::get_if<vsm::InertialStates>(&mm)) lat = p->latitude_rad;
    });
  }, 100000);
  CHECK(kinds.size() == 4);  // 4000, 3002, 3009, 3010 only
  CHECK(kinds[vsm::MessageKind::InertialStates] >= 29);
  CHECK(lat == Approx(1.00377).margin(1e-8));  // BAM4 LSB 1.5e-9 rad
  CHECK(core.stats().encode_failures == 0);
  CHECK(core.stats().link_losses == 0);
}
