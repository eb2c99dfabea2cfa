// The bounded VSM (issue 16): byte budget of pending CUCS (no amplification), limits on CUCS,
// pending CUCS, sessions and request rates, state returned when sessions end, and the controlling
// CUCS keeping control and telemetry under a flood of fresh IDs. Default VsmConfig throughout.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "vsm_rig.hpp"

using namespace vsm_test;

namespace {

vsm::CucsAuthorisationRequest auth_request() {
  vsm::CucsAuthorisationRequest r;
  r.vsm_id = kVsmId;
  r.requested_loi = levels({2});
  r.controlled_station_mode = vsm::ControlledStationMode::RequestControl;
  return r;
}

// Bytes and datagrams that reached one transport.
struct Tap {
  std::uint64_t bytes{0};
  std::uint64_t datagrams{0};
  void drain(vsm::InMemoryTransport& t) {
    (void)t.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
      bytes += d.size();
      ++datagrams;
    }, 100000);
  }
};

}  // namespace

TEST_CASE("an unknown CUCS's authorisation request gets no more bytes back than it sent") {
  Rig rig(vsm::VsmConfig{});
  auto attacker = rig.net.attach(vsm::Endpoint::parse("10.0.9.9:6000"));
  const auto f = Rig::frame(kV1, 0x0700AA01, auth_request());
  (void)attacker->send(f, rig.vsm_at);
  Tap tap;
  for (int i = 0; i < 800; ++i) {  // 8 s, past the session timeout
    rig.step();
    tap.drain(*attacker);
  }
  INFO("sent " << f.size() << " bytes, got " << tap.bytes << " in " << tap.datagrams);
  CHECK(f.size() == 69);
  CHECK(tap.bytes <= f.size());
  CHECK(tap.bytes == 69);  // exactly its #21 (69 bytes): the answer it asked for
  CHECK(rig.vsm->stats().frames_withheld > 0);  // the status it would have had
  CHECK(rig.vsm->session_count() == 0);         // timed out
  CHECK(rig.vsm->cucs_count() == 0);
}

TEST_CASE("an ordinary CUCS (request, then keep-alives) is established and served in full") {
  Rig rig(vsm::VsmConfig{});
  auto& a = rig.add_cucs(kA);
  a.discover(rig.t);
  rig.step(50);  // discovery is repeated until the budget pays for a Vehicle ID
  REQUIRE(a.vehicle(kV1) != nullptr);
  REQUIRE(a.vehicle(kV1)->identity);
  rig.authorise(a, kV1, levels({2, 4}));
  REQUIRE(a.in_control(kV1));
  CHECK(rig.vsm->pending_cucs_count() == 1);
  rig.step(300);  // 3 s of keep-alives
  CHECK(rig.vsm->pending_cucs_count() == 0);
  const auto before = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates);
  rig.step(200);
  const auto got = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates) - before;
  CHECK(got >= 19);  // 10 Hz for 2 s
  CHECK(got <= 21);
  // Field configuration and downloads go once established.
  a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::SingleField, rig.t, 101, 4);
  rig.step(5);
  CHECK(a.vehicle(kV1)->field_configuration.size() == 1);
}

TEST_CASE("a flood of fresh CUCS IDs is bounded and the controller keeps control and telemetry") {
  Rig rig(vsm::VsmConfig{});
  auto& a = rig.add_cucs(kA);
  a.discover(rig.t);
  rig.step(50);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.step(300);
  REQUIRE(rig.vsm->controller(kV1) == kA);
  REQUIRE(rig.vsm->pending_cucs_count() == 0);

  // 6600 requests with fresh IDs in 20 s (the flood), from one address and from 50
  // ports, and for both vehicles.
  std::vector<std::unique_ptr<vsm::InMemoryTransport>> flooders;
  for (int p = 0; p < 50; ++p) {
    flooders.push_back(rig.net.attach(vsm::Endpoint::parse("10.0.9.9:" + std::to_string(7000 + p))));
  }
  Tap tap;
  std::uint64_t sent_bytes = 0;
  const auto inertial_before = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates);
  std::size_t max_sessions = 0;
  std::size_t max_cucs = 0;
  std::uint32_t id = 0x0700B000;
  for (int step = 0; step < 2000; ++step) {  // 20 s at 10 ms
    for (int k = 0; k < 3 + (step % 10 == 0 ? 3 : 0); ++k) {  // 3.3 per step
      const auto f = Rig::frame(step % 2 ? kV1 : kV2, id++, auth_request());
      (void)flooders[static_cast<std::size_t>(step + k) % flooders.size()]->send(f, rig.vsm_at);
      sent_bytes += f.size();
    }
    rig.step();
    for (auto& fl : flooders) tap.drain(*fl);
    max_sessions = std::max(max_sessions, rig.vsm->session_count());
    max_cucs = std::max(max_cucs, rig.vsm->cucs_count());
    REQUIRE(rig.vsm->controller(kV1) == kA);
  }
  const auto inertial = a.vehicle(kV1)->count(vsm::MessageKind::InertialStates) - inertial_before;
  INFO("flood " << (id - 0x0700B000) << " requests, " << sent_bytes << " bytes; back "
                << tap.bytes << " bytes; controller got " << inertial << " #101 in 20 s");
  CHECK(id - 0x0700B000 == 6600);
  CHECK(tap.bytes <= sent_bytes);  // amplification <= 1
  CHECK(inertial >= 195);          // 10 Hz kept
  CHECK(max_cucs <= 1 + 16);       // the controller + max_pending_cucs
  CHECK(max_sessions <= 1 + 16);
  CHECK(rig.vsm->stats().count(vsm::DropReason::TooManyPending) > 5000);
  // Steering still reaches the vehicle.
  vsm::VehicleSteeringCommand s;
  s.commanded_waypoint_number = 3;
  const auto accepted = rig.vsm->stats().commands_to_vehicle;
  a.send(kV1, s, rig.t);
  rig.step();
  CHECK(rig.vsm->stats().commands_to_vehicle == accepted + 1);
  // Every fresh ID's state is gone once their sessions end.
  rig.step(700);
  CHECK(rig.vsm->session_count() == 1);
  CHECK(rig.vsm->cucs_count() == 1);
  CHECK(rig.vsm->refusals_for(0x0700B000)[0] == 0);
}

TEST_CASE("a datagram flood from one source is rate-limited, an established CUCS never") {
  vsm::VsmConfig c;
  c.source_rate_hz = 100;
  c.source_burst = 10;
  Rig rig(c);
  auto& a = rig.add_cucs(kA);
  a.discover(rig.t);
  rig.step(50);
  rig.authorise(a, kV1, levels({2, 4}));
  rig.step(300);
  REQUIRE(rig.vsm->pending_cucs_count() == 0);
  auto flooder = rig.net.attach(vsm::Endpoint::parse("10.0.9.8:6000"));
  vsm::GenericInformationRequest keepalive;
  const auto f = Rig::frame(kV1, 0x0700C001, keepalive);
  for (int i = 0; i < 1000; ++i) (void)flooder->send(f, rig.vsm_at);  // 1000 at once
  rig.step();
  // The burst of 10 passes, the rest is dropped.
  CHECK(rig.vsm->stats().count(vsm::DropReason::RateLimited) == 990);
  // The established CUCS sends 1000 at once too: none is dropped.
  for (int i = 0; i < 1000; ++i) a.send(kV1, keepalive, rig.t);
  rig.step();
  CHECK(rig.vsm->stats().count(vsm::DropReason::RateLimited) == 990);
  CHECK(rig.vsm->controller(kV1) == kA);
  CHECK(rig.vsm->tracked_source_count() == 2);  // A's while it was pending, the flooder's
}

TEST_CASE("session, CUCS and pending limits hold and their refusals are counted") {
  vsm::VsmConfig c;
  c.max_sessions = 3;
  c.max_cucs = 5;
  c.max_pending_cucs = 4;
  c.establish_datagrams = 1;
  c.establish_s = 0;
  Rig rig(c);
  for (std::uint32_t i = 0; i < 8; ++i) {
    auto& cu = rig.add_cucs(0x0700D000 + i);
    cu.request_loi(kV1, levels({2}), vsm::ControlledStationMode::RequestControl, {}, rig.t);
    rig.step();
  }
  CHECK(rig.vsm->session_count() == 3);
  CHECK(rig.vsm->cucs_count() == 5);
  CHECK(rig.vsm->stats().count(vsm::RefusalReason::SessionLimit) == 2);
  CHECK(rig.vsm->stats().count(vsm::DropReason::TooManyCucs) == 3);
}

TEST_CASE("VsmConfig's bounds are validated") {
  auto bad = [](auto set) {
    vsm::VsmConfig c;
    set(c);
    std::string why;
    CHECK_FALSE(c.is_valid(&why));
    return why;
  };
  CHECK(bad([](vsm::VsmConfig& c) { c.max_cucs = 0; }).find("max_cucs") != std::string::npos);
  CHECK(bad([](vsm::VsmConfig& c) { c.max_sessions = 0; }).find("max_sessions") != std::string::npos);
  CHECK(bad([](vsm::VsmConfig& c) { c.source_rate_hz = std::nan(""); }).find("source_rate_hz") !=
        std::string::npos);
  CHECK(bad([](vsm::VsmConfig& c) { c.global_burst = 0.5; }).find("global_burst") != std::string::npos);
  CHECK(bad([](vsm::VsmConfig& c) { c.establish_s = -1; }).find("establish_s") != std::string::npos);
  CHECK(bad([](vsm::VsmConfig& c) { c.status_silence_s = 0; }).find("status_silence_s") !=
        std::string::npos);
  std::string why;
  CHECK(vsm::VsmConfig{}.is_valid(&why));
}
