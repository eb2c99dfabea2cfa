// The VSM's event-driven loop: next_deadline_s() (what poll() has to do next and when),
// service_wait() (wait on the transport, then service at the clock's time), the burst budget
// status_messages_per_poll, and Transport::wait_readable() of the in-memory and UDP transports.
// Everything here runs under a fake clock except the UDP cases, which assert no timing.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "vsm/udp_transport.hpp"
#include "vsm_rig.hpp"

using namespace vsm_test;

namespace {

const vsm::Endpoint kCucsAt = vsm::Endpoint::parse("10.0.1.9:5000");

std::vector<std::uint8_t> monitor_request(std::uint32_t vehicle) {
  vsm::CucsAuthorisationRequest r;
  r.vsm_id = kVsmId;
  r.requested_loi = levels({2});
  r.controlled_station_mode = vsm::ControlledStationMode::RequestControl;
  return Rig::frame(vehicle, kA, r);
}

// Ed 2.5 message numbers of every frame the VSM sent since the log was cleared.
std::map<std::uint32_t, int> sent_types(const vsm::InMemoryTransport& t) {
  std::map<std::uint32_t, int> out;
  vsm::Edition25Codec codec;
  vsm::Header h;
  vsm::Message m;
  for (const auto& d : t.sent_log()) {
    codec.decode_datagram(d, h, m, [&](const vsm::FrameResult& r, const vsm::Header&,
                                       const vsm::Message& msg) {
      if (r.ok()) ++out[vsm::message_info(vsm::kind_of(msg)).edition25_type];
    });
  }
  return out;
}

int total(const std::map<std::uint32_t, int>& m) {
  int n = 0;
  for (const auto& [t, c] : m) n += c;
  return n;
}

class NoWaitTransport final : public vsm::Transport {
 public:
  vsm::SendResult send(std::span<const std::uint8_t>, const vsm::Endpoint&) override {
    return vsm::SendResult::Sent;
  }
  std::size_t receive(const vsm::ReceiveHandler&, std::size_t) override { return 0; }
  vsm::Endpoint local_endpoint() const override { return {}; }
};

}  // namespace

TEST_CASE("next_deadline_s: infinite with no session, now after input, then the next due report",
          "[vsm][latency]") {
  vsm::VehicleConfig vc1;
  vc1.status_rates_hz = {{101, 10.0}, {104, 2.0}};
  vsm::VehicleConfig vc2;
  vc2.status_rates_hz = {};
  Rig rig(immediate_config(), vc1, vc2);
  const double t0 = rig.t;
  rig.vsm->poll(t0);
  CHECK(std::isinf(rig.vsm->next_deadline_s()));

  rig.vsm->handle_datagram(monitor_request(kV1), kCucsAt, t0);
  REQUIRE(rig.vsm->granted_loi(kV1, kA).has(2));
  CHECK(rig.vsm->next_deadline_s() == t0);  // a session just opened: poll now
  rig.vsm_transport->clear_sent_log();
  rig.vsm->poll(t0);
  CHECK(sent_types(*rig.vsm_transport) == std::map<std::uint32_t, int>{{101, 1}, {104, 1}});
  CHECK(rig.vsm->next_deadline_s() == Approx(t0 + 0.1).margin(1e-9));

  SECTION("a poll before the deadline sends nothing and keeps it") {
    rig.vsm_transport->clear_sent_log();
    rig.vsm->poll(t0 + 0.05);
    CHECK(rig.vsm_transport->sent_log().empty());
    CHECK(rig.vsm->next_deadline_s() == Approx(t0 + 0.1).margin(1e-9));
  }
  SECTION("at the deadline the 10 Hz report goes and the deadline moves one period on") {
    rig.vsm_transport->clear_sent_log();
    rig.vsm->poll(t0 + 0.1);
    CHECK(sent_types(*rig.vsm_transport) == std::map<std::uint32_t, int>{{101, 1}});
    CHECK(rig.vsm->next_deadline_s() == Approx(t0 + 0.2).margin(1e-9));
  }
  SECTION("the session timeout is the deadline when no report is scheduled") {
    vsm::ScheduleMessageUpdateCommand stop;
    stop.requested_message_type = 101;
    stop.frequency_hz = 0.0;
    rig.vsm->handle_datagram(Rig::frame(kV1, kA, stop), kCucsAt, t0 + 0.01);
    stop.requested_message_type = 104;
    rig.vsm->handle_datagram(Rig::frame(kV1, kA, stop), kCucsAt, t0 + 0.02);
    rig.vsm->poll(t0 + 0.02);
    // Silent since t0 + 0.02: the session ends just after t0 + 0.02 + cucs_timeout_s (5 s).
    CHECK(rig.vsm->next_deadline_s() == Approx(t0 + 5.02).margin(1e-5));
    rig.vsm->poll(t0 + 5.03);
    CHECK(rig.vsm->session_count() == 0);
    CHECK(std::isinf(rig.vsm->next_deadline_s()));
  }
}

TEST_CASE("service_wait handles a waiting command at once, at the clock's time, in-memory never blocks",
          "[vsm][latency]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  rig.authorise(a, kV1, levels({2, 4}));
  REQUIRE(rig.vsm->controller(kV1) == kA);
  double fake_now = rig.t + 0.5;
  int clock_reads = 0;
  const vsm::Vsm::Clock clock = [&] {
    ++clock_reads;
    return fake_now;
  };

  vsm::VehicleSteeringCommand cmd;
  cmd.altitude_command_type = vsm::AltitudeCommandType::Altitude;
  cmd.commanded_altitude_m = 1234.0;
  REQUIRE(a.send(kV1, cmd, rig.t).ok());
  // A long max wait: the datagram is already there, so nothing waits.
  CHECK(rig.vsm->service_wait(clock, 3600.0) == 1);
  REQUIRE(rig.v1.last_steering().has_value());
  CHECK(rig.v1.last_steering()->commanded_altitude_m == 1234.0);
  CHECK(clock_reads == 2);  // once for the deadline, once for service()

  // Nothing waiting: returns at once having handled nothing; polls at the clock's time.
  CHECK(rig.vsm->service_wait(clock, 3600.0) == 0);
  fake_now += 10.0;  // past the session timeout (the CUCS is silent under this clock)
  CHECK(rig.vsm->service_wait(clock, 3600.0) == 0);
  CHECK_FALSE(rig.vsm->controller(kV1).has_value());
  CHECK(rig.v1.link_losses().size() == 1);
}

TEST_CASE("status_messages_per_poll spreads a burst over polls and every due report still goes",
          "[vsm][latency]") {
  vsm::VehicleConfig vc1;
  vc1.status_rates_hz = {{101, 10.0}, {104, 2.0}, {106, 1.0}};
  vsm::VehicleConfig vc2;
  vc2.status_rates_hz = {};
  SECTION("budget 1: one report per poll, the deadline stays 'now' until all three are out") {
    vsm::VsmConfig c = immediate_config();
    c.status_messages_per_poll = 1;
    Rig rig(c, vc1, vc2);
    const double t0 = rig.t;
    rig.vsm->handle_datagram(monitor_request(kV1), kCucsAt, t0);
    rig.vsm_transport->clear_sent_log();
    for (int i = 1; i <= 3; ++i) {
      rig.vsm->poll(t0);
      CHECK(total(sent_types(*rig.vsm_transport)) == i);
      if (i < 3) CHECK(rig.vsm->next_deadline_s() == t0);
    }
    CHECK(sent_types(*rig.vsm_transport) ==
          std::map<std::uint32_t, int>{{101, 1}, {104, 1}, {106, 1}});
    CHECK(rig.vsm->next_deadline_s() == Approx(t0 + 0.1).margin(1e-9));
  }
  SECTION("default (0 = no limit): one poll sends all three") {
    Rig rig(immediate_config(), vc1, vc2);
    const double t0 = rig.t;
    rig.vsm->handle_datagram(monitor_request(kV1), kCucsAt, t0);
    rig.vsm_transport->clear_sent_log();
    rig.vsm->poll(t0);
    CHECK(total(sent_types(*rig.vsm_transport)) == 3);
  }
}

TEST_CASE("skipping idle polls keeps the report cadence: 10 Hz over 2 s of 1 ms polls gives 20 +-1",
          "[vsm][latency]") {
  Rig rig;
  auto& a = rig.add_cucs(kA);
  rig.authorise(a, kV1, levels({2}));
  a.clear_received(kV1);
  rig.step(2000, 0.001);
  const auto n = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates);
  CHECK(n >= 19);
  CHECK(n <= 21);
}

TEST_CASE("wait_readable: the default cannot wait, UDP reports a waiting datagram", "[vsm][latency]") {
  NoWaitTransport none;
  CHECK_FALSE(none.wait_readable(0.5));

  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  vsm::UdpTransport a{o};
  vsm::UdpTransport b{o};
  CHECK_FALSE(b.wait_readable(0.0));
  CHECK_FALSE(b.wait_readable(0.01));  // times out: nothing sent yet
  const std::uint8_t bytes[3] = {1, 2, 3};
  REQUIRE(a.send(bytes, b.local_endpoint()) == vsm::SendResult::Sent);
  CHECK(b.wait_readable(5.0));  // true as soon as it is there (loopback delivers at once)
  CHECK(b.wait_readable(0.0));  // waiting does not consume
  std::size_t got = 0;
  CHECK(b.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint& from) {
    got = d.size();
    CHECK(from == a.local_endpoint());
  }, 8) == 1);
  CHECK(got == 3);
  CHECK_FALSE(b.wait_readable(0.0));
}

TEST_CASE("service_wait over UDP: a command from a CUCS reaches the vehicle in the same call",
          "[vsm][latency]") {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  vsm::UdpTransport vsm_udp{o};
  vsm::UdpTransport cucs_udp{o};
  vsm::set_log_level(vsm::LogLevel::Off);
  vsm::VsmConfig cfg = immediate_config();
  vsm::Vsm core{cfg, vsm_udp};
  vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(kV1)};
  core.add_vehicle(v, {});
  vsm::CucsClientConfig cc;
  cc.cucs_id = kA;
  cc.vsm = vsm_udp.local_endpoint();
  vsm::CucsClient cucs{cc, cucs_udp};
  double now = 1.8e9;
  const vsm::Vsm::Clock clock = [&] { return now; };
  cucs.request_loi(kV1, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, now);
  CHECK(core.service_wait(clock, 5.0) == 1);
  REQUIRE(core.controller(kV1) == kA);
  (void)cucs_udp.wait_readable(5.0);
  cucs.poll(now);
  REQUIRE(cucs.in_control(kV1));
  vsm::VehicleSteeringCommand cmd;
  cmd.altitude_command_type = vsm::AltitudeCommandType::Altitude;
  cmd.commanded_altitude_m = 777.0;
  REQUIRE(cucs.send(kV1, cmd, now).ok());
  CHECK(core.service_wait(clock, 5.0) >= 1);  // the command (and the client's keep-alive)
  REQUIRE(v.last_steering().has_value());
  CHECK(v.last_steering()->commanded_altitude_m == 777.0);
}
