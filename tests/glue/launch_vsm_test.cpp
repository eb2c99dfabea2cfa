// STANAG 4586 launch of a parked simulated vehicle through the VSM: #42 Launch needs LOI 5 and a
// running engine, flies the launch route (#801 Route Type 0) once airborne, and another mode on
// the ground roll aborts the take-off (#3002 launch abort).
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "test_paths.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr std::uint32_t kVsmId = 0x07000001;
constexpr std::uint32_t kVehicle = 0x07000101;
constexpr std::uint32_t kCucs = 0x0700FF01;

vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

// The default UAV parked on runway 36, a VSM serving it and one CUCS, on an in-memory network.
struct LaunchRig {
  avsim::World world;
  std::unique_ptr<avsim_vsm::SimulatedVehicleAdapter> adapter;
  vsm::InMemoryNetwork net;
  vsm::Endpoint vsm_at{vsm::Endpoint::parse("10.0.0.1:4586")};
  std::unique_ptr<vsm::InMemoryTransport> vsm_transport{net.attach(vsm_at)};
  std::unique_ptr<vsm::Vsm> vsm;
  std::unique_ptr<vsm::InMemoryTransport> cucs_transport;
  std::unique_ptr<vsm::CucsClient> cucs;
  double t{1.8e9};

  LaunchRig()
      : world(avsim::build_world(avsim::parse_scenario(
            R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
                 "vehicles": [ { "id": "uav-1", "parked": { "runway": "36", "power_up_s": 1 },
                   "mission": { "routes": [ { "name": "launch", "waypoints": [
                     { "number": 1, "north_m": 2500, "east_m": 0, "altitude_m": 600, "speed_m_s": 40 },
                     { "number": 2, "north_m": 2500, "east_m": 1500, "altitude_m": 600, "speed_m_s": 40 } ] } ] } } ] })",
            "launch_vsm.json", test_paths::source_dir() / "data"))) {
    vsm::set_log_level(vsm::LogLevel::Off);
    adapter = std::make_unique<avsim_vsm::SimulatedVehicleAdapter>(world.vehicle(0), kVehicle, 0.0);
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
    cc.transfer_attempts = 1;
    cc.upload_datagram_gap_s = 0.0;
    cucs = std::make_unique<vsm::CucsClient>(cc, *cucs_transport);
  }
  // Simulated time and the network together, in 0.02 s steps.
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
  void authorise(vsm::LoiSet l) {
    cucs->request_loi(kVehicle, l, vsm::ControlledStationMode::RequestControl, {}, t);
    run(0.1);
  }
  void mode(vsm::FlightPathControlMode m) {
    vsm::VehicleOperatingModeCommand c;
    c.mode = m;
    (void)cucs->send(kVehicle, c, t);
    run(0.1);
  }
  bool alert_says(const std::string& what) const {
    const vsm::VehicleView* view = cucs->vehicle(kVehicle);
    if (view == nullptr) return false;
    for (const auto& a : view->alerts) {
      if (std::string(a.text.view()).find(what) != std::string::npos) return true;
    }
    return false;
  }
};

}  // namespace

TEST_CASE("#42 Launch: refused without LOI 5 and with the engine off (alerts say why); with LOI 5 "
          "and the engine running the vehicle takes off and flies the launch route",
          "[glue][launch]") {
  LaunchRig rig;
  rig.run(2.0);
  rig.authorise(levels({2, 4}));
  rig.mode(vsm::FlightPathControlMode::Launch);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::InsufficientLoi) == 1);
  CHECK(rig.alert_says("NEEDS LOI 5"));
  avsim::Vehicle& v = rig.world.vehicle(0).vehicle();
  CHECK(v.mode() == avsim::FlightMode::Manual);

  rig.authorise(levels({2, 4, 5}));
  REQUIRE(rig.vsm->granted_loi(kVehicle, kCucs) == levels({2, 4, 5}));
  rig.mode(vsm::FlightPathControlMode::Launch);  // engine off
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::VehicleRejected) == 1);
  CHECK(rig.alert_says("no engine is running"));
  CHECK(v.mode() == avsim::FlightMode::Manual);

  // #801: the mission's route as a launch route (Route Type 0).
  vsm::Mission m = rig.adapter->current_mission();
  for (auto& item : m.items) {
    if (auto* r = std::get_if<vsm::AvRoute>(&item)) r->route_type = vsm::RouteType::Launch;
  }
  REQUIRE(rig.adapter->load_mission(m) == vsm::CommandResult::Accepted);
  vsm::EngineCommand start;
  start.engine_number = 0;
  start.command = vsm::EngineCommandType::Start;
  (void)rig.cucs->send(kVehicle, start, rig.t);
  rig.run(5.0);
  CHECK(rig.adapter->operating_states().vehicle_state == vsm::VehicleState::PreLaunch);
  // #104: the default UAV's fixed gear is down; it has no flaps.
  CHECK(rig.adapter->operating_states().landing_gear_state == avsim_vsm::kLandingGearDown);
  CHECK(rig.adapter->operating_states().flap_deployment_rad == 0.0);
  rig.mode(vsm::FlightPathControlMode::Launch);
  CHECK(v.mode() == avsim::FlightMode::Launch);
  CHECK(rig.adapter->operating_mode().mode == vsm::FlightPathControlMode::Launch);
  rig.run(80.0);
  CHECK(v.launch_status().phase == avsim::LaunchPhase::Complete);
  CHECK(v.mode() == avsim::FlightMode::Waypoint);
  CHECK(v.navigation_status().to_waypoint >= 1);
  CHECK(rig.adapter->operating_mode().mode == vsm::FlightPathControlMode::Waypoint);
  CHECK_FALSE(rig.world.vehicle(0).systems().on_ground);
}

TEST_CASE("#42 another mode on the ground roll aborts the take-off: #3002 launch abort",
          "[glue][launch]") {
  LaunchRig rig;
  rig.run(3.0);
  rig.world.vehicle(0).vehicle().model().set_engine_running(-1, true);
  rig.run(5.0);
  rig.authorise(levels({2, 4, 5}));
  rig.mode(vsm::FlightPathControlMode::Launch);
  avsim::Vehicle& v = rig.world.vehicle(0).vehicle();
  REQUIRE(v.mode() == avsim::FlightMode::Launch);
  rig.run(5.0);
  CHECK(v.launch_status().phase == avsim::LaunchPhase::GroundRoll);
  CHECK(v.truth().ground_speed_m_s > 5.0);
  rig.mode(vsm::FlightPathControlMode::Loiter);
  rig.run(20.0);
  CHECK(v.launch_status().phase == avsim::LaunchPhase::Aborted);
  CHECK(v.truth().ground_speed_m_s < 0.1);
  CHECK(rig.adapter->operating_states().vehicle_state == vsm::VehicleState::LaunchAbort);
}
