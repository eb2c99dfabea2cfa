// The C ABI's VSM (avsim_vsm_start/stop/port/service) against libvsm's CucsClient over loopback
// UDP, in one process: the world is stepped through the C ABI (which services the VSM), the CUCS
// polls its own socket. Loops wait for a condition with a bounded number of iterations (no timing
// assertions); the clock is the wall clock because the VSM's status rates are.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>

#include "avsim/avsim.h"
#include "test_paths.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/udp_transport.hpp"

namespace {

constexpr std::uint32_t kVehicleId = 0x07000155u;
constexpr std::uint32_t kCucsId = 0x0700FF21u;

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// A world with a scenario's vehicle (index 0; default: the default scenario's, flying its
/// mission).
avsim_world* default_world(const char* file = "default.json") {
  avsim_world* w = nullptr;
  const std::string scenario = (test_paths::source_dir() / "data/scenarios" / file).string();
  const std::string data = (test_paths::source_dir() / "data").string();
  REQUIRE(avsim_world_create_from_scenario(&w, scenario.c_str(), data.c_str()) == AVSIM_OK);
  return w;
}

struct Rig {
  avsim_world* world;
  std::uint16_t port{0};
  std::unique_ptr<vsm::UdpTransport> udp;
  std::unique_ptr<vsm::CucsClient> cucs;

  explicit Rig(const char* scenario = "default.json") : world(default_world(scenario)) {
    vsm::set_log_level(vsm::LogLevel::Off);
    avsim_vsm_options o = AVSIM_VSM_OPTIONS_INIT;
    o.bind_address = "127.0.0.1";
    o.bind_port = 0;
    o.vehicle_id = kVehicleId;
    REQUIRE(avsim_vsm_start(world, 0, &o) == AVSIM_OK);
    REQUIRE(avsim_vsm_port(&port, world, 0) == AVSIM_OK);
    REQUIRE(port != 0);
    vsm::UdpOptions uo;
    uo.bind_address = "127.0.0.1";
    uo.port = 0;
    udp = std::make_unique<vsm::UdpTransport>(uo);
    vsm::CucsClientConfig cc;
    cc.cucs_id = kCucsId;
    cc.vsm = vsm::Endpoint{0x7F000001u, port};
    cucs = std::make_unique<vsm::CucsClient>(cc, *udp);
  }
  ~Rig() { avsim_world_destroy(world); }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  /// One world step through the C ABI (services the VSM), then the CUCS polls.
  void step() {
    REQUIRE(avsim_world_step(world) == AVSIM_OK);
    cucs->poll(unix_now_s());
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  bool until(const std::function<bool()>& pred, int max_steps = 6000) {
    for (int i = 0; i < max_steps && !pred(); ++i) step();
    return pred();
  }
  const vsm::VehicleView* view() const { return cucs->vehicle(kVehicleId); }
};

vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

}  // namespace

TEST_CASE("a CUCS discovers the C ABI's VSM and reads the vehicle's telemetry", "[c_api][vsm]") {
  Rig rig;
  rig.cucs->discover(unix_now_s());
  REQUIRE(rig.until([&] { return rig.view() != nullptr && rig.view()->identity.has_value(); }));
  CHECK(rig.view()->identity->vehicle_id_update == kVehicleId);
  CHECK(std::string(rig.view()->identity->tail_number.view()) == "uav-1");

  rig.cucs->request_loi(kVehicleId, levels({2}), vsm::ControlledStationMode::RequestControl, {},
                        unix_now_s());
  REQUIRE(rig.until([&] {
    const auto* v = rig.view();
    return v->get<vsm::InertialStates>() != nullptr &&
           v->get<vsm::VehicleOperatingModeReport>() != nullptr;
  }));
  const vsm::InertialStates is = *rig.view()->get<vsm::InertialStates>();
  avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
  REQUIRE(avsim_vehicle_get_state(&s, rig.world, 0) == AVSIM_OK);
  // The VSM reports the navigation solution (sensor noise, a few metres) of the vehicle the ABI
  // steps, at most a few steps old: 1e-5 rad is about 64 m, 30 m of altitude.
  INFO("reported lat " << is.latitude_rad << " truth " << s.latitude_rad);
  CHECK(std::fabs(is.latitude_rad - s.latitude_rad) < 1e-5);
  CHECK(std::fabs(is.longitude_rad - s.longitude_rad) < 1e-5);
  CHECK(std::fabs(is.altitude_m - s.altitude_msl_m) < 30.0);
  // The default scenario flies its mission: Waypoint mode (#106 value 11).
  CHECK(rig.view()->get<vsm::VehicleOperatingModeReport>()->mode ==
        vsm::FlightPathControlMode::Waypoint);
  CHECK(s.mode == AVSIM_MODE_WAYPOINT);
}

TEST_CASE("a CUCS in control commands the vehicle stepped through the C ABI", "[c_api][vsm]") {
  Rig rig;
  rig.cucs->request_loi(kVehicleId, levels({2, 4}), vsm::ControlledStationMode::RequestControl,
                        {}, unix_now_s());
  REQUIRE(rig.until([&] { return rig.cucs->in_control(kVehicleId); }));
  vsm::LoiterConfiguration lc;
  lc.loiter_type = vsm::LoiterType::Circular;
  lc.radius_m = 600.0;
  lc.direction = vsm::LoiterDirection::Clockwise;
  lc.altitude_type = vsm::AltitudeType::Wgs84;
  lc.altitude_m = 1100.0;
  lc.speed_type = vsm::SpeedType::True;
  lc.speed_m_s = 40.0;
  REQUIRE(rig.cucs->send(kVehicleId, lc, unix_now_s()).ok());
  REQUIRE(rig.cucs->send(kVehicleId, vsm::VehicleOperatingModeCommand{vsm::FlightPathControlMode::Loiter},
                         unix_now_s())
              .ok());
  avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
  REQUIRE(rig.until([&] {
    REQUIRE(avsim_vehicle_get_state(&s, rig.world, 0) == AVSIM_OK);
    return s.mode == AVSIM_MODE_LOITER;
  }));
  // ... and the mode report comes back over the link.
  CHECK(rig.until([&] {
    const auto* m = rig.view()->get<vsm::VehicleOperatingModeReport>();
    return m != nullptr && m->mode == vsm::FlightPathControlMode::Loiter;
  }));
}

TEST_CASE("a CUCS with LOI 3 points the simulated EO/IR turret over the wire and reads #302", "[c_api][vsm][payload]") {
  Rig rig("eoir_convoy.json");  // tactical_uav with the turret of tactical_uav_eoir.json
  vsm::StationSet st;
  st.add(1);
  rig.cucs->request_loi(kVehicleId, levels({2, 3, 4}), vsm::ControlledStationMode::RequestControl,
                        st, unix_now_s());
  REQUIRE(rig.until([&] { return rig.cucs->in_control(kVehicleId); }));
  // The SAM site of the scenario (north 4300 m, east 1200 m of the start, spherical offsets as
  // the scenario file computes them; ground 400 m + 2 m).
  int sam = -1, players = 0;
  REQUIRE(avsim_world_player_count(&players, rig.world) == AVSIM_OK);
  avsim_player_state ps = AVSIM_PLAYER_STATE_INIT;
  for (int i = 0; i < players; ++i) {
    REQUIRE(avsim_world_get_player_state(&ps, rig.world, i) == AVSIM_OK);
    if (ps.kind == AVSIM_PLAYER_STATIONARY) sam = i;
  }
  REQUIRE(sam >= 0);
  REQUIRE(avsim_world_get_player_state(&ps, rig.world, sam) == AVSIM_OK);
  vsm::PayloadSteeringCommand steer;
  steer.station = st;
  steer.latitude_rad = ps.latitude_rad;
  steer.longitude_rad = ps.longitude_rad;
  steer.altitude_m = ps.altitude_m;
  steer.zoom = vsm::ZoomCommand::UseFov;
  steer.horizontal_fov_rad = 3.0 * 3.14159265358979323846 / 180.0;
  vsm::EoIrLaserPayloadCommand eo;
  eo.station = st;
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::LatLongSlaved;
  eo.image_output = vsm::ImageOutput::Eo;
  REQUIRE(rig.cucs->send(kVehicleId, steer, unix_now_s()).ok());
  REQUIRE(rig.cucs->send(kVehicleId, eo, unix_now_s()).ok());
  // #302 comes back with a valid image position on the SAM site (the vehicle reaches its
  // waypoint 2, where the mission's own payload action changes the stare, after ~84 s).
  auto near_sam = [&] {
    const auto* s = rig.view()->get<vsm::EoIrLaserOperatingState>();
    if (s == nullptr || !s->image_position_valid ||
        s->pointing_mode_state != vsm::PayloadPointingMode::LatLongSlaved) {
      return false;
    }
    const double dn = (s->image_latitude_rad - ps.latitude_rad) * 6.371e6;
    const double de = (s->image_longitude_rad - ps.longitude_rad) * 6.371e6 * std::cos(ps.latitude_rad);
    return std::hypot(dn, de) < 15.0 && std::fabs(s->horizontal_fov_rad - steer.horizontal_fov_rad) < 1e-6;
  };
  // The VSM's periodic messages follow the wall clock (#302 at 1 Hz, the first ~2 s after the
  // request) while the world runs faster than real time: pace the steps (at least 2 ms of wall
  // time each) so that the 60 s of flight take at least 6 s, however fast the machine is.
  bool seen = near_sam();
  for (int i = 0; i < 3000 && !seen; ++i) {
    rig.step();
    std::this_thread::sleep_for(std::chrono::microseconds(1500));
    seen = near_sam();
  }
  CHECK(seen);
  avsim_payload_state p = AVSIM_PAYLOAD_STATE_INIT;
  REQUIRE(avsim_vehicle_get_payload_state(&p, rig.world, 0, 1) == AVSIM_OK);
  CHECK(p.mode == AVSIM_GIMBAL_ACTIVE);
  CHECK(p.accepted_commands >= 2);
}

TEST_CASE("avsim_vsm_start and avsim_vsm_stop: states and ports and vehicle removal", "[c_api][vsm]") {
  avsim_world* w = default_world();
  avsim_vsm_options o = AVSIM_VSM_OPTIONS_INIT;
  o.bind_address = "127.0.0.1";
  o.bind_port = 0;
  o.vehicle_id = kVehicleId;
  std::uint16_t port = 0;
  CHECK(avsim_vsm_port(&port, w, 0) == AVSIM_E_STATE);
  REQUIRE(avsim_vsm_start(w, 0, &o) == AVSIM_OK);
  CHECK(avsim_vsm_start(w, 0, &o) == AVSIM_E_STATE);
  CHECK(std::string(avsim_last_error()).find("already running") != std::string::npos);
  REQUIRE(avsim_vsm_port(&port, w, 0) == AVSIM_OK);

  // A second VSM on the same port is refused, naming the port.
  avsim_world* w2 = default_world();
  avsim_vsm_options same = o;
  same.bind_port = port;
  CHECK(avsim_vsm_start(w2, 0, &same) == AVSIM_E_REFUSED);
  CHECK(std::string(avsim_last_error()).find(std::to_string(port)) != std::string::npos);
  o.vehicle_id = 0;
  CHECK(avsim_vsm_start(w2, 0, &o) == AVSIM_E_INVALID_ARGUMENT);
  avsim_world_destroy(w2);

  // run_until services the VSM and still reaches the time asked for.
  CHECK(avsim_world_run_until(w, 1.0) == AVSIM_OK);
  double t = 0.0;
  REQUIRE(avsim_world_time(&t, w) == AVSIM_OK);
  CHECK(t == Approx(1.0).margin(0.021));
  CHECK(avsim_vsm_service(w) == AVSIM_OK);
  CHECK(avsim_vsm_service(nullptr) == AVSIM_E_NULL);

  CHECK(avsim_vsm_stop(w, 0) == AVSIM_OK);
  CHECK(avsim_vsm_stop(w, 0) == AVSIM_E_STATE);
  // The port is free again once stopped: a new VSM binds it.
  o.vehicle_id = kVehicleId;
  o.bind_port = port;
  CHECK(avsim_vsm_start(w, 0, &o) == AVSIM_OK);
  // Removing the vehicle stops its VSM; the world is then empty.
  CHECK(avsim_world_remove_vehicle(w, 0) == AVSIM_OK);
  int n = -1;
  REQUIRE(avsim_world_vehicle_count(&n, w) == AVSIM_OK);
  CHECK(n == 0);
  CHECK(avsim_vsm_port(&port, w, 0) == AVSIM_E_RANGE);
  CHECK(avsim_world_step(w) == AVSIM_OK);
  avsim_world_destroy(w);
}
