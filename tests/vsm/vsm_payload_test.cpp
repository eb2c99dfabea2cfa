// The VSM's payload side: LOI 3 per station, commands to stations that do not exist refused and
// counted with an alert, unnamed payload enumerations refused, #206 payload bay doors, #300/#301
// in the LOI 3 configuration answer and on request, #302/#308 streamed per station.
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::RefusalReason;

namespace {

// Station 1: EO/IR turret, no door. Station 2: dispensable store behind a bay door.
vsm::VehicleCapabilities two_stations() {
  vsm::VehicleCapabilities c = vsm::SimpleVehicle::default_capabilities();
  vsm::PayloadStation store;
  store.station = 2;
  store.configuration.payload_type = vsm::PayloadType::Dispensable;
  store.configuration.station_door = vsm::StationDoor::Yes;
  c.payloads.push_back(store);
  return c;
}

struct PayloadRig {
  double t{1.8e9};
  vsm::InMemoryNetwork net;
  vsm::Endpoint vsm_at{vsm::Endpoint::parse("10.0.0.1:4586")};
  std::unique_ptr<vsm::InMemoryTransport> vsm_transport{net.attach(vsm_at)};
  vsm::SimpleVehicle v1{vsm::SimpleVehicle::default_identity(kV1), two_stations()};
  std::unique_ptr<vsm::Vsm> vsm;
  std::unique_ptr<vsm::InMemoryTransport> ct{net.attach(vsm::Endpoint::parse("10.0.1.1:5000"))};
  std::unique_ptr<vsm::CucsClient> c;

  PayloadRig() {
    vsm::set_log_level(vsm::LogLevel::Off);
    vsm::VsmConfig config = immediate_config();
    config.vsm_id = kVsmId;
    vsm = std::make_unique<vsm::Vsm>(config, *vsm_transport);
    vsm->add_vehicle(v1, vsm::VehicleConfig{});
    vsm::CucsClientConfig cc;
    cc.cucs_id = kC;
    cc.vsm = vsm_at;
    cc.transfer_attempts = 1;
    c = std::make_unique<vsm::CucsClient>(cc, *ct);
    c->request_loi(kV1, levels({2, 3}), vsm::ControlledStationMode::RequestControl,
                   stations({1, 2}), t);
    step(2);
  }
  void step(int n = 1, double dt = 0.01) {
    for (int i = 0; i < n; ++i) {
      t += dt;
      vsm->service(t);
      c->poll(t);
    }
  }
  const vsm::VehicleView& view() const { return *c->vehicle(kV1); }
  std::uint64_t refused(RefusalReason r) const { return vsm->stats().count(r); }
  bool alert_says(int warning_id, const std::string& text) const {
    for (const auto& a : view().alerts) {
      if (a.warning_id == warning_id && a.text.view() == text) return true;
    }
    return false;
  }
};

}  // namespace

TEST_CASE("payload commands to a station that does not exist are refused, counted and alerted; "
          "nothing reaches the vehicle", "[vsm][payload]") {
  PayloadRig rig;
  REQUIRE(rig.vsm->station_controller(kV1, 1) == kC);
  REQUIRE(rig.vsm->station_controller(kV1, 2) == kC);
  vsm::EoIrLaserPayloadCommand eo;
  eo.station = stations({5});
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  (void)rig.c->send(kV1, eo, rig.t);
  vsm::PayloadSteeringCommand ps;
  ps.station = stations({1, 7});  // one real, one not: the whole command is refused
  ps.centreline_azimuth_rad = 0.5;
  (void)rig.c->send(kV1, ps, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::NoSuchStation) == 2);
  CHECK(rig.vsm->refusals_for(kC)[static_cast<std::size_t>(RefusalReason::NoSuchStation)] == 2);
  CHECK(rig.alert_says(4505, "PAYLOAD STATION 5 DOES NOT EXIST"));
  CHECK(rig.alert_says(4507, "PAYLOAD STATION 7 DOES NOT EXIST"));
  CHECK_FALSE(rig.v1.last_eo_ir());
  CHECK_FALSE(rig.v1.last_payload_steering());
  CHECK(rig.v1.payload_state(1).system_operating_mode == vsm::PayloadOperatingMode::Standby);

  // The same commands to station 1 go through and show in #302.
  eo.station = stations({1});
  eo.pointing_mode = vsm::PayloadPointingMode::LatLongSlaved;
  (void)rig.c->send(kV1, eo, rig.t);
  ps.station = stations({1});
  ps.latitude_rad = 0.8213;
  ps.longitude_rad = 0.1357;
  ps.altitude_m = 120.0;
  (void)rig.c->send(kV1, ps, rig.t);
  rig.step(120);  // > 1 s: #302 at its 1 Hz default rate
  REQUIRE(rig.v1.last_eo_ir());
  CHECK(*rig.v1.last_eo_ir() == eo);
  const auto* st = rig.view().get<vsm::EoIrLaserOperatingState>();
  REQUIRE(st);
  CHECK(st->station == stations({1}));
  CHECK(st->system_operating_mode == vsm::PayloadOperatingMode::Active);
  CHECK(st->pointing_mode_state == vsm::PayloadPointingMode::LatLongSlaved);
  CHECK(st->image_position_valid);
  CHECK(st->image_latitude_rad == 0.8213);
  CHECK(st->centreline_azimuth_rad == 0.5);
  CHECK(rig.refused(RefusalReason::NoSuchStation) == 2);
}

TEST_CASE("unnamed payload enumerations and negative FOVs are refused as BadValue", "[vsm][payload]") {
  PayloadRig rig;
  vsm::EoIrLaserPayloadCommand eo;
  eo.station = stations({1});
  eo.system_operating_mode = static_cast<vsm::PayloadOperatingMode>(9);  // sent as code 9
  (void)rig.c->send(kV1, eo, rig.t);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = static_cast<vsm::PayloadPointingMode>(6);
  (void)rig.c->send(kV1, eo, rig.t);
  vsm::PayloadSteeringCommand ps;
  ps.station = stations({1});
  ps.zoom = static_cast<vsm::ZoomCommand>(4);
  (void)rig.c->send(kV1, ps, rig.t);
  ps.zoom = vsm::ZoomCommand::UseFov;
  ps.horizontal_fov_rad = -0.1;
  (void)rig.c->send(kV1, ps, rig.t);
  vsm::PayloadBayCommand bay;
  bay.station = stations({2});
  bay.doors = static_cast<vsm::PayloadBayDoor>(2);
  (void)rig.c->send(kV1, bay, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::BadValue) == 5);
  CHECK_FALSE(rig.v1.last_eo_ir());
  CHECK_FALSE(rig.v1.last_payload_steering());
  CHECK_FALSE(rig.v1.last_payload_bay());
}

TEST_CASE("#206 opens a payload bay door; #308 streams it; a station without a door refuses",
          "[vsm][payload]") {
  PayloadRig rig;
  vsm::PayloadBayCommand bay;
  bay.station = stations({1});  // the EO/IR turret has no door
  bay.doors = vsm::PayloadBayDoor::Open;
  (void)rig.c->send(kV1, bay, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::NoSuchStation) == 1);
  CHECK(rig.alert_says(4501, "PAYLOAD STATION 1 HAS NO DOOR"));
  CHECK_FALSE(rig.v1.last_payload_bay());

  bay.station = stations({2});
  (void)rig.c->send(kV1, bay, rig.t);
  rig.step(150);
  REQUIRE(rig.v1.last_payload_bay());
  CHECK(rig.v1.payload_bay_state(2).door_status == vsm::PayloadBayDoor::Open);
  const auto* s = rig.view().get<vsm::PayloadBayStatus>();
  REQUIRE(s);
  CHECK(s->station == stations({2}));
  CHECK(s->door_status == vsm::PayloadBayDoor::Open);
  // 1 Hz, station 2 only; #302 for the EO/IR station 1 only.
  CHECK(rig.view().count(vsm::MessageKind::PayloadBayStatus) >= 1);
  CHECK(rig.view().count(vsm::MessageKind::PayloadBayStatus) <= 2);
  const auto* eo = rig.view().get<vsm::EoIrLaserOperatingState>();
  REQUIRE(eo);
  CHECK(eo->station == stations({1}));
  CHECK(rig.view().count(vsm::MessageKind::EoIrLaserOperatingState) ==
        rig.view().count(vsm::MessageKind::PayloadBayStatus));
}

TEST_CASE("#300/#301 answer the LOI 3 configuration request and a Generic Information Request",
          "[vsm][payload]") {
  PayloadRig rig;
  (void)rig.c->request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi3, rig.t);
  rig.step(3);
  CHECK(rig.view().count(vsm::MessageKind::PayloadConfiguration) == 2);  // one per station
  CHECK(rig.view().count(vsm::MessageKind::EoIrConfiguration) == 1);     // the EO/IR one
  const auto* pc = rig.view().get<vsm::PayloadConfiguration>();
  REQUIRE(pc);
  CHECK(pc->vsm_id == kVsmId);
  CHECK(pc->stations_available == stations({1, 2}));
  CHECK(pc->station == stations({2}));  // the last one sent
  CHECK(pc->payload_type == vsm::PayloadType::Dispensable);
  CHECK(pc->station_door == vsm::StationDoor::Yes);
  const auto* ec = rig.view().get<vsm::EoIrConfiguration>();
  REQUIRE(ec);
  CHECK(ec->station == stations({1}));
  CHECK(ec->eo_ir_type.view() == "EOIR-SIM");
  CHECK(ec->eo_horizontal_pixels == 1920);

  vsm::GenericInformationRequest g;
  g.vsm_id = kVsmId;
  g.requested_message_type = 300;
  (void)rig.c->send(kV1, g, rig.t);
  rig.step(2);
  CHECK(rig.view().count(vsm::MessageKind::PayloadConfiguration) == 4);
}
