// Follow the lead, stores and target designation over the wire (an in-memory network, the real
// VSM and CUCS client): #42 with the vehicle-specific mode 32 and #2100 (start, change the
// offset, stop; LOI 4; refusals with #1100 and counts), #203/#304 and #804 on a dispensable
// station, #2101 (track a player picked by id).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "fdm/earth.hpp"
#include "test_paths.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr std::uint32_t kVsmId = 0x07000001;
constexpr std::uint32_t kWing = 0x07000102;
constexpr std::uint32_t kCucs = 0x0700FF01;

vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

avsim::VehicleSetup uav(const std::string& id, double north_m, const char* config = "tactical_uav.json") {
  avsim::VehicleSetup s;
  s.id = id;
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" / config);
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.initial.latitude_geod_rad += north_m / fdm::meridian_radius_m(s.initial.latitude_geod_rad);
  s.sensors.enabled = false;
  return s;
}

// A world (leader "lead", follower "wing" with two practice bombs on station 2), the wing's
// adapter behind a VSM, one CUCS, on an in-memory network.
struct Rig {
  avsim::World world;
  std::unique_ptr<avsim_vsm::SimulatedVehicleAdapter> adapter;
  vsm::InMemoryNetwork net;
  vsm::Endpoint vsm_at{vsm::Endpoint::parse("10.0.0.1:4586")};
  std::unique_ptr<vsm::InMemoryTransport> vsm_transport{net.attach(vsm_at)};
  std::unique_ptr<vsm::Vsm> vsm;
  std::unique_ptr<vsm::InMemoryTransport> cucs_transport;
  std::unique_ptr<vsm::CucsClient> cucs;
  double t{1.8e9};

  explicit Rig(bool eoir = false) {
    vsm::set_log_level(vsm::LogLevel::Off);
    world.add_vehicle(uav("lead", 0.0));
    avsim::VehicleSetup wing = uav("wing", -80.0, eoir ? "tactical_uav_eoir.json" : "tactical_uav.json");
    avsim::StoreStation st;
    st.station = 2;
    st.count = 2;
    st.store = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "practice_bomb");
    wing.stores.push_back(st);
    world.add_vehicle(wing);
    adapter = std::make_unique<avsim_vsm::SimulatedVehicleAdapter>(world.vehicle(1), kWing, 0.0);
    adapter->attach_world(&world);
    vsm::VsmConfig c;
    c.vsm_id = kVsmId;
    c.establish_datagrams = 1;
    c.establish_s = 0.0;
    vsm = std::make_unique<vsm::Vsm>(c, *vsm_transport);
    vsm->add_vehicle(*adapter, vsm::VehicleConfig{});
    cucs_transport = net.attach(vsm::Endpoint::parse("10.0.1.1:5000"));
    vsm::CucsClientConfig cc;
    cc.cucs_id = kCucs;
    cc.vsm = vsm_at;
    cucs = std::make_unique<vsm::CucsClient>(cc, *cucs_transport);
  }
  void run(double seconds) {
    const int n = static_cast<int>(seconds / 0.02 + 0.5);
    for (int i = 0; i < n; ++i) {
      world.step();
      adapter->update();
      t += 0.02;
      vsm->service(t);
      cucs->poll(t);
    }
  }
  void authorise(vsm::LoiSet l, vsm::StationSet stations = {}) {
    cucs->request_loi(kWing, l, vsm::ControlledStationMode::RequestControl, stations, t);
    run(0.2);
  }
  void send(const vsm::Message& m) {
    (void)cucs->send(kWing, m, t);
    run(0.1);
  }
  void mode(vsm::FlightPathControlMode m) {
    vsm::VehicleOperatingModeCommand c;
    c.mode = m;
    send(c);
  }
  void follow(const char* leader, double behind, double right, double above) {
    vsm::FollowTheLeadCommand f;
    (void)f.leader_id.assign(leader);
    f.behind_m = behind;
    f.right_m = right;
    f.above_m = above;
    send(f);
  }
  int alerts_with(std::int32_t warning_id, const std::string& text) const {
    const vsm::VehicleView* view = cucs->vehicle(kWing);
    int n = 0;
    if (view == nullptr) return 0;
    for (const auto& a : view->alerts) {
      if (a.warning_id == warning_id && std::string(a.text.view()).find(text) != std::string::npos) ++n;
    }
    return n;
  }
  vsm::FlightPathControlMode reported_mode() const {
    const vsm::VehicleView* view = cucs->vehicle(kWing);
    const auto* r = view ? view->get<vsm::VehicleOperatingModeReport>() : nullptr;
    return r ? r->mode : vsm::FlightPathControlMode::NoMode;
  }
  std::uint64_t rejected() const { return vsm->stats().count(vsm::RefusalReason::VehicleRejected); }
};

double distance_m(double lat1, double lon1, double lat2, double lon2) {
  return (fdm::ecef_from_geodetic({lat1, lon1, 0.0}) - fdm::ecef_from_geodetic({lat2, lon2, 0.0})).norm();
}

}  // namespace

TEST_CASE("follow the lead over the wire: #2100 sets leader and offset, #42 mode 32 starts, a new "
          "#2100 moves the station, another mode stops; bad input refused with #1100",
          "[glue][formation][wire]") {
  Rig rig;
  CHECK(rig.adapter->capabilities().supports(avsim_vsm::kFollowTheLeadMode));
  rig.run(1.0);
  // Without LOI 4 control nothing reaches the vehicle.
  rig.authorise(levels({2}));
  rig.follow("lead", 60.0, 40.0, 0.0);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::NotInControl) == 1);
  rig.mode(avsim_vsm::kFollowTheLeadMode);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::NotInControl) == 2);
  CHECK(rig.world.formation_status("wing") == nullptr);

  rig.authorise(levels({2, 4}));
  // Mode 32 before any leader was set: refused, said why.
  rig.mode(avsim_vsm::kFollowTheLeadMode);
  CHECK(rig.rejected() == 1);
  CHECK(rig.alerts_with(avsim_vsm::kFollowRefusedWarningId, "no leader set") == 1);
  // An unknown leader and an offset out of range: refused, counted, nothing changed.
  rig.follow("nobody", 60.0, 40.0, 0.0);
  CHECK(rig.rejected() == 2);
  CHECK(rig.alerts_with(avsim_vsm::kFollowRefusedWarningId, "no vehicle or player 'nobody'") == 1);
  rig.follow("lead", 9000.0, 0.0, 0.0);
  CHECK(rig.rejected() == 3);
  CHECK(rig.alerts_with(avsim_vsm::kFollowRefusedWarningId, "behind_m = 9000") == 1);
  rig.follow("wing", 60.0, 0.0, 0.0);
  CHECK(rig.rejected() == 4);
  CHECK(rig.world.formation_status("wing") == nullptr);

  // Start: behind 60 m, right 40 m.
  rig.follow("lead", 60.0, 40.0, 0.0);
  CHECK(rig.rejected() == 4);
  rig.mode(avsim_vsm::kFollowTheLeadMode);
  REQUIRE(rig.world.formation_status("wing") != nullptr);
  rig.run(90.0);
  const avsim::FormationStatus* f = rig.world.formation_status("wing");
  REQUIRE(f != nullptr);
  CHECK(f->state == avsim::FormationState::StationKeeping);
  CHECK(std::isfinite(f->error_m));
  CHECK(f->error_m < 15.0);
  CHECK(f->offset.right_m == 40.0);
  CHECK(rig.reported_mode() == avsim_vsm::kFollowTheLeadMode);
  // Change the offset while following: to the left, 20 m above.
  rig.follow("lead", 60.0, -40.0, 20.0);
  f = rig.world.formation_status("wing");
  REQUIRE(f != nullptr);
  CHECK(f->offset.right_m == -40.0);
  CHECK(f->offset.above_m == 20.0);
  rig.run(60.0);
  f = rig.world.formation_status("wing");
  REQUIRE(f != nullptr);
  CHECK(f->state == avsim::FormationState::StationKeeping);
  CHECK(f->error_m < 15.0);
  // The follower is left of the leader now (east of it, the leader heading north... or not:
  // measured in the leader's frame).
  {
    const fdm::ModelState& l = rig.world.vehicle(0).vehicle().truth();
    const fdm::ModelState& w = rig.world.vehicle(1).vehicle().truth();
    const double dn = (w.latitude_geod_rad - l.latitude_geod_rad) * fdm::meridian_radius_m(l.latitude_geod_rad);
    const double de = (w.longitude_rad - l.longitude_rad) *
                      fdm::prime_vertical_radius_m(l.latitude_geod_rad) * std::cos(l.latitude_geod_rad);
    const double right = -dn * std::sin(l.psi_rad) + de * std::cos(l.psi_rad);
    CHECK(right == Approx(-40.0).margin(12.0));
    CHECK(w.altitude_msl_m - l.altitude_msl_m == Approx(20.0).margin(5.0));
  }
  // Stop: another mode.
  rig.mode(vsm::FlightPathControlMode::Loiter);
  CHECK(rig.world.formation_status("wing") == nullptr);
  rig.run(1.5);
  CHECK(rig.reported_mode() == vsm::FlightPathControlMode::Loiter);
  CHECK(rig.rejected() == 4);
}

TEST_CASE("stores over the wire: #300 Payload Type 7, #203 release (LOI 3), #304 state and impact, "
          "refusals; #804 on the store station releases at the waypoint",
          "[glue][stores][wire]") {
  Rig rig;
  const vsm::VehicleCapabilities caps = rig.adapter->capabilities();
  const vsm::PayloadStation* p = caps.find_station(2);
  REQUIRE(p != nullptr);
  CHECK(p->configuration.payload_type == vsm::PayloadType::Dispensable);
  CHECK(p->is_dispensable());
  CHECK(caps.levels.has(3));
  rig.run(1.0);
  vsm::StationSet two;
  two.add(2);
  rig.authorise(levels({2}));
  rig.run(1.2);
  const vsm::VehicleView* view = rig.cucs->vehicle(kWing);
  REQUIRE(view != nullptr);
  const auto* s = view->get<vsm::StoresManagementStatus>();
  REQUIRE(s != nullptr);
  CHECK(s->station.has(2));
  CHECK(s->stores_remaining == 2);
  CHECK(s->state == vsm::StoreState::Loaded);
  // #300 on request names station 2 as dispensable.
  vsm::GenericInformationRequest gir;
  gir.requested_message_type = 300;
  rig.send(gir);
  const auto* pc = view->get<vsm::PayloadConfiguration>();
  REQUIRE(pc != nullptr);
  CHECK(pc->payload_type == vsm::PayloadType::Dispensable);
  CHECK(pc->station.has(2));

  vsm::StoresManagementCommand rel;
  rel.station = two;
  rel.release = vsm::StoreRelease::ReleaseOne;
  rig.send(rel);  // monitoring only: refused
  CHECK(rig.world.stores_remaining("wing", 2) == 2);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::InsufficientLoi) == 1);
  rig.authorise(levels({2, 3}), two);
  vsm::StoresManagementCommand bad = rel;
  bad.station = vsm::StationSet{};
  bad.station.add(5);
  rig.send(bad);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::NoSuchStation) == 1);
  rig.send(rel);
  CHECK(rig.world.stores_remaining("wing", 2) == 1);
  rig.run(1.2);
  s = view->get<vsm::StoresManagementStatus>();
  REQUIRE(s != nullptr);
  CHECK(s->state == vsm::StoreState::Falling);
  CHECK(s->stores_remaining == 1);
  rig.run(40.0);
  REQUIRE(rig.world.store_impacts().size() == 1);
  const avsim::StoreImpact& imp = rig.world.store_impacts()[0];
  s = view->get<vsm::StoresManagementStatus>();
  REQUIRE(s != nullptr);
  CHECK(s->state == vsm::StoreState::Impacted);
  CHECK(s->impact_latitude_rad == imp.latitude_rad);
  CHECK(s->impact_longitude_rad == imp.longitude_rad);
  CHECK(s->impact_ground_range_m == Approx(imp.ground_range_m).epsilon(1e-6));
  CHECK(imp.ground_range_m > 300.0);
  CHECK(rig.alerts_with(2002, "store 2 impact") == 1);
  // The last one, then none left: refused with an alert, nothing changed.
  rig.send(rel);
  CHECK(rig.world.stores_remaining("wing", 2) == 0);
  const std::uint64_t before = rig.rejected();
  rig.send(rel);
  CHECK(rig.rejected() == before + 1);
  CHECK(rig.alerts_with(avsim_vsm::kStoreRefusedWarningId + 2, "no store left") == 1);
}

TEST_CASE("#804 on a dispensable station releases one store when the waypoint is reached",
          "[glue][stores][mission]") {
  Rig rig;
  const fdm::ModelState& t0 = rig.world.vehicle(1).vehicle().truth();
  const double lat_wp = t0.latitude_geod_rad + 1500.0 / fdm::meridian_radius_m(t0.latitude_geod_rad);
  vsm::Mission m;
  (void)m.mission_id.assign("drop");
  vsm::PositionWaypoint w1;
  w1.waypoint_number = 1;
  w1.latitude_rad = lat_wp;
  w1.longitude_rad = t0.longitude_rad;
  w1.altitude_m = t0.altitude_msl_m;
  w1.altitude_type = vsm::AltitudeType::Wgs84;
  w1.speed_m_s = 40.0;
  w1.speed_type = vsm::WaypointSpeedType::True;
  w1.next_waypoint = 2;
  vsm::PositionWaypoint w2 = w1;
  w2.waypoint_number = 2;
  w2.latitude_rad = lat_wp + 3000.0 / fdm::meridian_radius_m(t0.latitude_geod_rad);
  w2.next_waypoint = 0;
  vsm::PayloadActionWaypoint drop;
  drop.waypoint_number = 1;
  drop.station.add(2);
  m.items = {w1, w2, drop};
  REQUIRE(rig.adapter->load_mission(m) == vsm::CommandResult::Accepted);
  REQUIRE(rig.adapter->set_operating_mode(vsm::FlightPathControlMode::Waypoint) == vsm::CommandResult::Accepted);
  rig.run(80.0);
  REQUIRE(rig.world.store_impacts().size() == 1);
  const avsim::StoreImpact& imp = rig.world.store_impacts()[0];
  CHECK(imp.station == 2);
  CHECK(rig.world.stores_remaining("wing", 2) == 1);
  // Released at the waypoint (within the capture distance of the waypoint logic).
  CHECK(distance_m(imp.release_latitude_rad, imp.release_longitude_rad, lat_wp, t0.longitude_rad) < 120.0);
  // No payload refusal from a store station mistaken for a gimbal.
  CHECK(rig.world.vehicle(1).payloads().refused_commands() == 0);
  // Downloads send the same #804 back.
  bool found = false;
  for (const auto& item : rig.adapter->current_mission().items) {
    if (const auto* pa = std::get_if<vsm::PayloadActionWaypoint>(&item)) found = pa->station.has(2);
  }
  CHECK(found);
}

TEST_CASE("#2101 picks the tracked player by id; unknown ids and stations without a gimbal are "
          "refused, nothing changed", "[glue][payload][wire]") {
  Rig rig(true);
  const fdm::ModelState& t0 = rig.world.vehicle(1).vehicle().truth();
  const double m_lat = fdm::meridian_radius_m(t0.latitude_geod_rad);
  auto truck = [&](const char* id, double north_m, double east_m) {
    avsim::PlayerSetup p;
    p.id = id;
    p.kind = avsim::PlayerKind::StationaryTarget;
    p.side = avsim::Side::Hostile;
    p.route = {{t0.latitude_geod_rad + north_m / m_lat,
                t0.longitude_rad + east_m / (fdm::prime_vertical_radius_m(t0.latitude_geod_rad) *
                                             std::cos(t0.latitude_geod_rad)), 0.0}};
    rig.world.add_player(p);
    return p.route[0];
  };
  const avsim::RoutePoint a = truck("truck-a", 1500.0, 300.0);
  const avsim::RoutePoint b = truck("truck-b", 1500.0, 450.0);
  // #200 at truck-a, #201 Active + TargetSlaved: the nearest rule picks truck-a.
  vsm::PayloadSteeringCommand st;
  st.station.add(1);
  st.latitude_rad = a.latitude_rad;
  st.longitude_rad = a.longitude_rad;
  st.zoom = vsm::ZoomCommand::NoChange;
  REQUIRE(rig.adapter->steer_payload(st) == vsm::CommandResult::Accepted);
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::TargetSlaved;
  eo.image_output = vsm::ImageOutput::Eo;
  REQUIRE(rig.adapter->command_eo_ir(eo) == vsm::CommandResult::Accepted);
  const avsim::Gimbal* g = rig.world.vehicle(1).payloads().find(1);
  REQUIRE(g != nullptr);
  CHECK(g->target_id() == "truck-a");
  // By id: truck-b, at once.
  vsm::TargetDesignationCommand d;
  d.station.add(1);
  (void)d.target_id.assign("truck-b");
  REQUIRE(rig.adapter->designate_target(d) == vsm::CommandResult::Accepted);
  CHECK(g->target_id() == "truck-b");
  rig.run(10.0);
  const vsm::EoIrLaserOperatingState s = rig.adapter->payload_state(1);
  REQUIRE(s.image_position_valid);
  CHECK(distance_m(s.image_latitude_rad, s.image_longitude_rad, b.latitude_rad, b.longitude_rad) < 15.0);
  // A later #201 TargetSlaved keeps the designated one (the #200 point is still at truck-a).
  REQUIRE(rig.adapter->command_eo_ir(eo) == vsm::CommandResult::Accepted);
  CHECK(g->target_id() == "truck-b");
  // Unknown id: refused, still truck-b; a station without a gimbal (the store station): refused.
  (void)d.target_id.assign("truck-z");
  CHECK(rig.adapter->designate_target(d) == vsm::CommandResult::Rejected);
  CHECK(g->target_id() == "truck-b");
  CHECK_THAT(rig.adapter->last_payload_refusal(), Catch::Contains("truck-z"));
  vsm::TargetDesignationCommand d2;
  d2.station.add(2);
  (void)d2.target_id.assign("truck-a");
  CHECK(rig.adapter->designate_target(d2) == vsm::CommandResult::Rejected);
  // Empty id: back to the nearest-to-#200 rule at the next #201.
  (void)d.target_id.assign("");
  REQUIRE(rig.adapter->designate_target(d) == vsm::CommandResult::Accepted);
  REQUIRE(rig.adapter->command_eo_ir(eo) == vsm::CommandResult::Accepted);
  CHECK(g->target_id() == "truck-a");
}
