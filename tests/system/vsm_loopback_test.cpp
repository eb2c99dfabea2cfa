// System tests: CucsClient against Vsm + SimpleVehicle over UDP on 127.0.0.1, in one process.
// The clock is a fake one advanced 10 ms per loop; the sockets are real. Loops wait for a
// condition with a bounded number of iterations (no timing assertions).
#include <catch2/catch.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "test_paths.hpp"
#include "multicast_probe.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/error.hpp"
#include "vsm/log.hpp"
#include "vsm/simple_vehicle.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr std::uint32_t kVehicle = 0x07000101;
constexpr std::uint32_t kA = 0x0700FF01;
constexpr std::uint32_t kB = 0x0700FF02;

vsm::UdpOptions loopback() {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  return o;
}

vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

vsm::Mission demo_mission() {
  vsm::Mission m;
  m.mission_id = "SYSTEM-TEST";
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  r.route_id = "MAIN";
  m.items.push_back(r);
  for (int i = 1; i <= 6; ++i) {
    vsm::PositionWaypoint w;
    w.waypoint_number = static_cast<std::uint16_t>(i);
    w.latitude_rad = 0.9 + 0.0005 * i;  // D8 on the wire: exact
    w.longitude_rad = 0.2 + 0.0005 * i;
    w.altitude_m = 400.0 + 25.0 * i;    // F4: exact
    w.speed_m_s = 27.5;
    w.next_waypoint = static_cast<std::uint16_t>(i % 6 + 1);
    m.items.push_back(w);
  }
  vsm::LoiterWaypoint lw;
  lw.waypoint_number = 3;
  lw.loiter_time_s = 60;
  lw.radius_m = 250.0;
  m.items.push_back(lw);
  vsm::PayloadActionWaypoint pw;
  pw.waypoint_number = 4;
  pw.station.add(1);
  pw.starepoint_latitude_rad = 0.9021;
  pw.starepoint_longitude_rad = 0.2021;
  m.items.push_back(pw);
  return m;
}

struct LoopbackRig {
  double t{1.8e9};
  vsm::UdpTransport vsm_udp{loopback()};
  vsm::SimpleVehicle vehicle{vsm::SimpleVehicle::default_identity(kVehicle)};
  std::unique_ptr<vsm::Vsm> core;
  std::vector<std::unique_ptr<vsm::UdpTransport>> udps;
  std::vector<std::unique_ptr<vsm::CucsClient>> clients;

  LoopbackRig() {
    vsm::set_log_level(vsm::LogLevel::Off);
    vsm::VsmConfig cfg;
    cfg.cucs_timeout_s = 3.0;
    core = std::make_unique<vsm::Vsm>(cfg, vsm_udp);
    vsm::VehicleConfig vc;
    vc.fields = vsm::FieldTable::load_file(
        (test_paths::source_dir() / "libvsm/data/example_fields.json").string());
    core->add_vehicle(vehicle, std::move(vc));
  }
  vsm::CucsClient& add_cucs(std::uint32_t id) {
    udps.push_back(std::make_unique<vsm::UdpTransport>(loopback()));
    vsm::CucsClientConfig c;
    c.cucs_id = id;
    c.vsm = vsm_udp.local_endpoint();
    clients.push_back(std::make_unique<vsm::CucsClient>(c, *udps.back()));
    return *clients.back();
  }
  void step() {
    t += 0.01;
    core->service(t);
    for (auto& c : clients) c->poll(t);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  /// Step until pred() holds, at most max_steps. @return pred().
  bool run_until(const std::function<bool()>& pred, int max_steps = 1500) {
    for (int i = 0; i < max_steps && !pred(); ++i) step();
    return pred();
  }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) step();
  }
};

}  // namespace

TEST_CASE("a whole mission life over loopback UDP", "[system][vsm]") {
  LoopbackRig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);

  // Discover and authorise for control.
  a.discover(rig.t);
  REQUIRE(rig.run_until([&] { return a.vehicle(kVehicle) && a.vehicle(kVehicle)->identity; }));
  CHECK(a.vehicle(kVehicle)->identity->tail_number.view() == "AVSIM");
  a.request_loi(kVehicle, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
  REQUIRE(rig.run_until([&] { return a.in_control(kVehicle); }));
  CHECK(rig.core->controller(kVehicle) == kA);

  // Field configuration for LOI 4 from the vehicle's data file: 6 fields, one enumerated with
  // 4 values: 5 integer/double responses + 4 enumerated responses + 6 commands = 15 messages.
  (void)a.request_field_configuration(kVehicle, vsm::FieldConfigurationRequestType::Loi4, rig.t);
  REQUIRE(rig.run_until([&] { return a.vehicle(kVehicle)->field_configuration.size() >= 15; }));
  rig.run(10);
  CHECK(a.vehicle(kVehicle)->field_configuration.size() == 15);

  // Upload.
  const vsm::Mission mission = demo_mission();
  (void)a.upload_mission(kVehicle, mission, rig.t);
  REQUIRE(rig.run_until([&] { return a.vehicle(kVehicle)->upload_complete; }));
  CHECK(rig.vehicle.current_mission() == mission);

  // Waypoint mode to a commanded waypoint, then loiter, then flight director.
  vsm::VehicleOperatingModeCommand mode;
  mode.mode = vsm::FlightPathControlMode::Waypoint;
  vsm::VehicleSteeringCommand steer;
  steer.commanded_waypoint_number = 3;
  (void)a.send_all(kVehicle, {mode, steer}, rig.t);
  auto reported_mode = [&](vsm::FlightPathControlMode m) {
    const auto* r = a.vehicle(kVehicle)->get<vsm::VehicleOperatingModeReport>();
    return r && r->mode == m;
  };
  REQUIRE(rig.run_until([&] { return reported_mode(vsm::FlightPathControlMode::Waypoint); }));
  REQUIRE(rig.vehicle.last_steering());
  CHECK(rig.vehicle.last_steering()->commanded_waypoint_number == 3);
  vsm::LoiterConfiguration loiter;
  loiter.radius_m = 400.0;
  loiter.loiter_type = vsm::LoiterType::Circular;
  mode.mode = vsm::FlightPathControlMode::Loiter;
  (void)a.send_all(kVehicle, {loiter, mode}, rig.t);
  REQUIRE(rig.run_until([&] { return reported_mode(vsm::FlightPathControlMode::Loiter); }));
  REQUIRE(rig.vehicle.last_loiter());
  CHECK(rig.vehicle.last_loiter()->radius_m == 400.0);
  mode.mode = vsm::FlightPathControlMode::FlightDirector;
  steer = {};
  steer.altitude_command_type = vsm::AltitudeCommandType::Altitude;
  steer.commanded_altitude_m = 900.0;
  steer.heading_command_type = vsm::HeadingCommandType::Heading;
  steer.commanded_heading_rad = 1.25;
  (void)a.send_all(kVehicle, {mode, steer}, rig.t);
  REQUIRE(rig.run_until([&] { return reported_mode(vsm::FlightPathControlMode::FlightDirector); }));
  CHECK(rig.vehicle.last_steering()->commanded_heading_rad == 1.25);

  // A second CUCS monitors.
  b.request_loi(kVehicle, levels({2}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
  REQUIRE(rig.run_until([&] {
    return b.vehicle(kVehicle) && b.vehicle(kVehicle)->count(vsm::MessageKind::InertialStates) >= 3;
  }));
  CHECK_FALSE(b.in_control(kVehicle));

  // A failure alert reaches both.
  vsm::SubsystemStatusAlert alert;
  alert.priority = vsm::SubsystemState::Warning;
  alert.subsystem_id = vsm::SubsystemId::Engine;
  alert.type = vsm::AlertType::NotClearableByOperator;
  alert.text = "ENGINE OVERHEAT";
  rig.vehicle.inject_alert(alert);
  REQUIRE(rig.run_until([&] {
    return !a.vehicle(kVehicle)->alerts.empty() && !b.vehicle(kVehicle)->alerts.empty();
  }));
  CHECK(a.vehicle(kVehicle)->alerts.back().text.view() == "ENGINE OVERHEAT");
  CHECK(b.vehicle(kVehicle)->alerts.back() == alert);

  // Override: B takes control; A is told and refused.
  b.request_loi(kVehicle, levels({2, 4}), vsm::ControlledStationMode::OverrideControl, {}, rig.t);
  REQUIRE(rig.run_until([&] { return b.in_control(kVehicle) && !a.in_control(kVehicle); }));
  CHECK(rig.core->controller(kVehicle) == kB);
  const auto refused_before = rig.core->stats().total_refused();
  mode.mode = vsm::FlightPathControlMode::Waypoint;
  (void)a.send(kVehicle, mode, rig.t);
  REQUIRE(rig.run_until([&] { return rig.core->stats().total_refused() > refused_before; }));
  CHECK(rig.vehicle.operating_mode().mode == vsm::FlightPathControlMode::FlightDirector);

  // Relinquish.
  b.request_loi(kVehicle, levels({4}), vsm::ControlledStationMode::Relinquish, {}, rig.t);
  REQUIRE(rig.run_until([&] { return !b.in_control(kVehicle); }));
  CHECK_FALSE(rig.core->controller(kVehicle).has_value());

  // Download the mission back identical.
  (void)a.download_mission(kVehicle, rig.t);
  REQUIRE(rig.run_until([&] { return a.vehicle(kVehicle)->download_complete; }));
  CHECK(a.vehicle(kVehicle)->downloaded.items == mission.items);
  CHECK(a.vehicle(kVehicle)->downloaded.mission_id.view() == "SYSTEM-TEST");
  CHECK(a.vehicle(kVehicle)->downloaded == mission);  // identical end to end, ID included
  CHECK(rig.core->stats().count(vsm::DropReason::Malformed) == 0);
  CHECK(rig.core->stats().send_failures == 0);
}

TEST_CASE("over loopback a CUCS without control is refused every command", "[system][vsm]") {
  LoopbackRig rig;
  auto& a = rig.add_cucs(kA);
  auto& b = rig.add_cucs(kB);
  a.request_loi(kVehicle, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
  b.request_loi(kVehicle, levels({2}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
  REQUIRE(rig.run_until([&] { return a.in_control(kVehicle) && b.vehicle(kVehicle) &&
                                     b.vehicle(kVehicle)->authorisation; }));
  vsm::VehicleOperatingModeCommand mode;
  mode.mode = vsm::FlightPathControlMode::Loiter;
  vsm::EngineCommand engine;
  engine.command = vsm::EngineCommandType::Stop;
  vsm::FlightTerminationCommand term;
  term.state = vsm::FlightTerminationState::Arm;
  vsm::PayloadSteeringCommand ps;
  ps.station.add(1);
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  vsm::PositionWaypoint wp;
  wp.waypoint_number = 1;
  vsm::MissionUploadCommand clear;
  clear.mission_plan_mode = vsm::MissionPlanMode::ClearMission;
  vsm::MissionUploadCommand load;
  load.mission_plan_mode = vsm::MissionPlanMode::LoadMission;
  const std::vector<vsm::Message> all = {
      vsm::VehicleConfigurationCommand{}, vsm::LoiterConfiguration{}, mode,
      vsm::VehicleSteeringCommand{}, vsm::VehicleLightsCommand{}, engine, term,
      vsm::ModePreferenceCommand{}, ps, eo, vsm::AvRoute{}, wp, vsm::LoiterWaypoint{},
      vsm::PayloadActionWaypoint{}, vsm::AirframeActionWaypoint{},
      vsm::VehicleSpecificWaypoint{}, clear, load};
  (void)b.send_all(kVehicle, all, rig.t);
  REQUIRE(rig.run_until([&] { return rig.core->stats().total_refused() >= all.size(); }));
  rig.run(20);
  CHECK(rig.core->stats().total_refused() == all.size());
  CHECK(rig.vehicle.commands_received() == 0);
  CHECK(rig.core->incoming_mission(kVehicle)->empty());
  CHECK(rig.core->controller(kVehicle) == kA);
}

TEST_CASE("over loopback forged datagrams change nothing", "[system][vsm]") {
  LoopbackRig rig;
  auto& a = rig.add_cucs(kA);
  a.request_loi(kVehicle, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
  REQUIRE(rig.run_until([&] { return a.in_control(kVehicle); }));
  vsm::UdpTransport attacker{loopback()};
  vsm::Edition25Codec codec;
  auto forge = [&](std::uint32_t vehicle, std::uint32_t cucs, const vsm::Message& m) {
    std::array<std::uint8_t, 640> buf{};
    vsm::Header h;
    h.vehicle_id = vehicle;
    h.cucs_id = cucs;
    h.time_s = rig.t;
    const auto r = codec.encode(h, m, buf);
    return std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(r.size));
  };
  vsm::VehicleOperatingModeCommand mode;
  mode.mode = vsm::FlightPathControlMode::Loiter;
  vsm::CucsAuthorisationRequest grab;
  grab.vsm_id = vsm::kBroadcastId;
  grab.requested_loi = levels({2, 4});
  grab.controlled_station_mode = vsm::ControlledStationMode::OverrideControl;
  auto bad_sum = forge(kVehicle, kA, mode);
  bad_sum[bad_sum.size() - 1] ^= 0x5A;
  const std::vector<std::vector<std::uint8_t>> forged = {
      bad_sum,                           // bad checksum
      forge(0x07000999, kA, mode),       // wrong vehicle ID
      forge(kVehicle, kA, mode),         // spoofed CUCS ID from another address
      forge(kVehicle, kA, grab),         // ... trying to take control in its name
  };
  for (const auto& d : forged) {
    REQUIRE(attacker.send(d, rig.vsm_udp.local_endpoint()) == vsm::SendResult::Sent);
  }
  REQUIRE(rig.run_until([&] { return rig.core->stats().total_dropped() >= 4; }));
  rig.run(20);
  const auto& s = rig.core->stats();
  CHECK(s.count(vsm::DropReason::Malformed) == 1);
  CHECK(s.count(vsm::DropReason::UnknownVehicle) == 1);
  CHECK(s.count(vsm::DropReason::SpoofedSource) == 2);
  CHECK(rig.vehicle.commands_received() == 0);
  CHECK(rig.vehicle.operating_mode().mode == vsm::FlightPathControlMode::NoMode);
  CHECK(rig.core->controller(kVehicle) == kA);
  CHECK(a.in_control(kVehicle));
}

TEST_CASE("over UDP multicast a CUCS discovers the VSM through its group and then flies it",
          "[system][vsm]") {
  vsm::set_log_level(vsm::LogLevel::Off);
  // The VSM listens on 127.0.0.1-routed group 239.255.45.87 (as a real one would on e.g.
  // 224.10.10.10:4586) besides its unicast address.
  // Skipped only when the machine does not loop multicast back (probed without our code).
  if (const std::string why = test_multicast::loopback_unsupported("239.255.45.87"); !why.empty()) {
    WARN("SKIPPED: multicast over 127.0.0.1 is not supported here (" << why << ")");
    return;
  }
  vsm::UdpOptions vo;
  vo.bind_address = "0.0.0.0";
  vo.port = 0;
  vo.multicast_groups = {"239.255.45.87"};
  vo.multicast_interface = "127.0.0.1";
  auto vsm_udp = std::make_unique<vsm::UdpTransport>(vo);
  vsm::SimpleVehicle vehicle{vsm::SimpleVehicle::default_identity(kVehicle)};
  vsm::VsmConfig cfg;
  vsm::Vsm core{cfg, *vsm_udp};
  core.add_vehicle(vehicle, {});
  vsm::UdpOptions co = loopback();
  co.multicast_interface = "127.0.0.1";
  vsm::UdpTransport cucs_udp{co};
  vsm::CucsClientConfig cc;
  cc.cucs_id = kA;
  cc.vsm = vsm::Endpoint::parse("239.255.45.87");
  cc.vsm.port = vsm_udp->local_endpoint().port;
  vsm::CucsClient cucs{cc, cucs_udp};
  double t = 1.8e9;
  auto run_until = [&](const std::function<bool()>& pred) {
    for (int i = 0; i < 500 && !pred(); ++i) {
      t += 0.01;
      core.service(t);
      cucs.poll(t);
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    return pred();
  };
  cucs.discover(t);
  REQUIRE(run_until([&] { return cucs.vehicle(kVehicle) != nullptr; }));
  const auto* v = cucs.vehicle(kVehicle);
  REQUIRE(v->identity.has_value());
  CHECK(v->identity->vsm_id == cfg.vsm_id);
  CHECK(core.stats().count(vsm::DropReason::Malformed) == 0);
  // The answer came from the VSM's unicast address; the session continues there.
  cucs.request_loi(kVehicle, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, t);
  REQUIRE(run_until([&] { return cucs.in_control(kVehicle); }));
  vsm::VehicleSteeringCommand cmd;
  cmd.altitude_command_type = vsm::AltitudeCommandType::Altitude;
  cmd.commanded_altitude_m = 321.0;
  REQUIRE(cucs.send(kVehicle, cmd, t).ok());
  REQUIRE(run_until([&] { return vehicle.last_steering().has_value(); }));
  CHECK(vehicle.last_steering()->commanded_altitude_m == 321.0);
  CHECK(run_until([&] { return cucs.vehicle(kVehicle)->count(vsm::MessageKind::InertialStates) >= 3; }));
}
