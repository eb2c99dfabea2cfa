// Untrusted input to the VSM core: forged and malformed datagrams are dropped, counted per
// reason, logged once per reason per interval, and change no state.
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "vsm/log.hpp"
#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::DropReason;

namespace {

struct ForgeryRig : Rig {
  vsm::CucsClient& a;
  vsm::Endpoint attacker{vsm::Endpoint::parse("10.0.9.9:5000")};
  ForgeryRig() : Rig(), a(add_cucs(kA)) {
    authorise(a, kV1, levels({2, 4}));
    vsm::VehicleOperatingModeCommand m;
    m.mode = vsm::FlightPathControlMode::Loiter;
    (void)a.send(kV1, m, t);
    step(2);
  }
  void inject(const std::vector<std::uint8_t>& bytes, const vsm::Endpoint& from) {
    (void)net.inject(bytes, from, vsm_at);
    step(2);
  }
  void check_unchanged() {
    CHECK(v1.operating_mode().mode == vsm::FlightPathControlMode::Loiter);
    CHECK(v1.commands_received() == 1);
    CHECK(vsm->controller(kV1) == kA);
    CHECK(vsm->granted_loi(kV1, kA) == levels({2, 4}));
    CHECK(vsm->session_count() == 1);
  }
};

vsm::Message waypoint_mode() {
  vsm::VehicleOperatingModeCommand m;
  m.mode = vsm::FlightPathControlMode::Waypoint;
  return m;
}

}  // namespace

TEST_CASE("forged datagrams change nothing and are counted by reason", "[vsm]") {
  ForgeryRig rig;
  SECTION("spoofed CUCS ID from another address") {
    rig.inject(Rig::frame(kV1, kA, waypoint_mode()), rig.attacker);
    CHECK(rig.dropped(DropReason::SpoofedSource) == 1);
    // ... even an override request in its name
    vsm::CucsAuthorisationRequest r;
    r.vsm_id = kVsmId;
    r.requested_loi = levels({2, 4});
    r.controlled_station_mode = vsm::ControlledStationMode::OverrideControl;
    rig.inject(Rig::frame(kV1, kA, r), rig.attacker);
    CHECK(rig.dropped(DropReason::SpoofedSource) == 2);
    rig.check_unchanged();
  }
  SECTION("bad checksum") {
    auto bytes = Rig::frame(kV1, kA, waypoint_mode());
    bytes.back() ^= 0x01;
    rig.inject(bytes, rig.cucs_endpoint(0));
    CHECK(rig.dropped(DropReason::Malformed) == 1);
    CHECK(rig.vsm->decode_stats().count(vsm::DecodeReason::BadChecksum) == 1);
    rig.check_unchanged();
  }
  SECTION("wrong vehicle ID") {
    rig.inject(Rig::frame(0x07000999, kA, waypoint_mode()), rig.cucs_endpoint(0));
    CHECK(rig.dropped(DropReason::UnknownVehicle) == 1);
    rig.check_unchanged();
  }
  SECTION("a vehicle-to-CUCS message sent to the VSM") {
    rig.inject(Rig::frame(kV1, kA, vsm::InertialStates{}), rig.cucs_endpoint(0));
    CHECK(rig.dropped(DropReason::WrongDirection) == 1);
    rig.check_unchanged();
  }
  SECTION("broadcast CUCS ID as the sender") {
    rig.inject(Rig::frame(kV1, vsm::kBroadcastId, waypoint_mode()), rig.attacker);
    CHECK(rig.dropped(DropReason::BroadcastSender) == 1);
    rig.check_unchanged();
  }
  SECTION("authorisation request naming another VSM") {
    vsm::CucsAuthorisationRequest r;
    r.vsm_id = 0x07000077;
    r.requested_loi = levels({2, 4});
    r.controlled_station_mode = vsm::ControlledStationMode::OverrideControl;
    rig.inject(Rig::frame(kV1, kB, r), rig.attacker);
    CHECK(rig.dropped(DropReason::WrongVsmId) == 1);
    rig.check_unchanged();
  }
  SECTION("truncated frame and garbage") {
    auto bytes = Rig::frame(kV1, kA, waypoint_mode());
    bytes.resize(bytes.size() - 5);
    rig.inject(bytes, rig.cucs_endpoint(0));
    rig.inject({}, rig.cucs_endpoint(0));
    CHECK(rig.dropped(DropReason::Malformed) == 2);
    CHECK(rig.vsm->decode_stats().count(vsm::DecodeReason::LengthBeyondDatagram) == 1);
    CHECK(rig.vsm->decode_stats().count(vsm::DecodeReason::EmptyDatagram) == 1);
    rig.check_unchanged();
  }
  SECTION("a valid frame after a bad one in the same datagram is still walked") {
    auto bytes = Rig::frame(kV1, kB, waypoint_mode());  // kB has no session: refused
    auto more = Rig::frame(kV1, kA, vsm::VehicleLightsCommand{});
    bytes.insert(bytes.end(), more.begin(), more.end());
    rig.inject(bytes, rig.cucs_endpoint(0));
    CHECK(rig.refused(vsm::RefusalReason::NoSession) == 1);
    CHECK(rig.v1.commands_received() == 2);  // the lights command from the bound address
  }
}

TEST_CASE("a million random bytes in 10000 datagrams change no state", "[vsm]") {
  ForgeryRig rig;
  std::mt19937 rng(4586);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 200);
  std::uint64_t n = 0;
  for (int i = 0; i < 10000; ++i) {
    std::vector<std::uint8_t> d(static_cast<std::size_t>(len(rng)));
    for (auto& b : d) b = static_cast<std::uint8_t>(byte(rng));
    rig.vsm->handle_datagram(d, i % 2 ? rig.attacker : rig.cucs_endpoint(0), rig.t);
    ++n;
  }
  rig.check_unchanged();
  CHECK(rig.vsm->stats().datagrams_in >= n);
  // Every datagram had at least one bad frame, or was over the attacker's rate limit (all
  // 5000 of its datagrams arrive at the same instant: its burst of 400 is decoded).
  CHECK(rig.dropped(DropReason::RateLimited) == 5000 - 400);
  CHECK(rig.dropped(DropReason::Malformed) + rig.dropped(DropReason::RateLimited) >= n);
}

TEST_CASE("drops are logged once per reason per interval", "[vsm]") {
  vsm::VsmConfig cfg = immediate_config();
  cfg.log_interval_s = 10.0;
  Rig rig(cfg);
  std::vector<std::string> lines;
  vsm::set_log_level(vsm::LogLevel::Warning);
  vsm::set_log_sink([&](vsm::LogLevel, const std::string& s) { lines.push_back(s); });
  const auto bad = Rig::frame(0x07000999, kA, vsm::VehicleLightsCommand{});
  const auto from = vsm::Endpoint::parse("10.0.1.1:5000");
  for (int i = 0; i < 5; ++i) rig.vsm->handle_datagram(bad, from, rig.t + 0.5 * i);
  CHECK(lines.size() == 1);
  rig.vsm->handle_datagram(bad, from, rig.t + 10.5);
  REQUIRE(lines.size() == 2);
  CHECK(lines[1].find("UnknownVehicle") != std::string::npos);
  CHECK(lines[1].find("5 such drop(s)") != std::string::npos);  // 4 suppressed + this one
  auto garbage = std::vector<std::uint8_t>{1, 2, 3};
  rig.vsm->handle_datagram(garbage, from, rig.t + 11);  // another reason: logged at once
  CHECK(lines.size() == 3);
  CHECK(rig.dropped(DropReason::UnknownVehicle) == 6);
  vsm::set_log_sink({});
  vsm::set_log_level(vsm::LogLevel::Off);
}

TEST_CASE("VSM settings are validated with a message naming the option", "[vsm]") {
  using Catch::Matchers::Contains;
  vsm::InMemoryNetwork net;
  auto t = net.attach(vsm::Endpoint::parse("10.0.0.1:1"));
  vsm::VsmConfig c = immediate_config();
  c.cucs_timeout_s = 0.0;
  REQUIRE_THROWS_WITH(vsm::Vsm(c, *t), Contains("cucs_timeout_s"));
  c = {};
  c.vsm_id = vsm::kBroadcastId;
  REQUIRE_THROWS_WITH(vsm::Vsm(c, *t), Contains("vsm_id"));
  vsm::Vsm ok{vsm::VsmConfig{}, *t};
  vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(kV1)};
  vsm::VehicleConfig vc;
  vc.status_rates_hz[101] = -1.0;
  REQUIRE_THROWS_WITH(ok.add_vehicle(v, vc), Contains("status rate of message 101"));
  vc = {};
  vc.status_rates_hz[900] = 1.0;
  REQUIRE_THROWS_WITH(ok.add_vehicle(v, vc), Contains("message 900"));
  ok.add_vehicle(v, {});
  REQUIRE_THROWS_WITH(ok.add_vehicle(v, {}), Contains("already behind this VSM"));
}

TEST_CASE("a CUCS that relinquishes everything frees its address for a restart; the guard stays",
          "[vsm]") {
  ForgeryRig rig;
  vsm::CucsAuthorisationRequest release;
  release.vsm_id = kVsmId;
  release.controlled_station_mode = vsm::ControlledStationMode::Relinquish;  // no level: all
  // While the session lives, the same CUCS ID from another address is dropped.
  rig.inject(Rig::frame(kV1, kA, release), rig.attacker);
  CHECK(rig.dropped(DropReason::SpoofedSource) == 1);
  rig.check_unchanged();
  // The CUCS itself releases everything (from its bound address): the session ends ...
  (void)rig.a.send(kV1, release, rig.t);
  rig.step(2);
  CHECK(rig.vsm->session_count() == 0);
  CHECK(!rig.vsm->controller(kV1));
  // ... and a restarted CUCS with the same ID, from a new address, is heard at once.
  vsm::CucsAuthorisationRequest again;
  again.vsm_id = kVsmId;
  again.requested_loi = levels({2, 4});
  again.controlled_station_mode = vsm::ControlledStationMode::RequestControl;
  rig.inject(Rig::frame(kV1, kA, again), vsm::Endpoint::parse("127.0.0.1:6001"));
  CHECK(rig.dropped(DropReason::SpoofedSource) == 1);
  CHECK(rig.vsm->granted_loi(kV1, kA) == levels({2, 4}));
}

TEST_CASE("restart policy: a CUCS killed without releasing comes back from its host on a new port; "
          "other addresses and other messages stay guarded", "[vsm]") {
  vsm::CucsAuthorisationRequest again;
  again.vsm_id = kVsmId;
  again.requested_loi = levels({2, 4});
  again.controlled_station_mode = vsm::ControlledStationMode::RequestControl;
  const vsm::Endpoint restarted = vsm::Endpoint::parse("10.0.1.1:5001");  // kA was at 10.0.1.1:5000
  SECTION("on (the default)") {
    ForgeryRig rig;
    REQUIRE(rig.cucs_endpoint(0) == vsm::Endpoint::parse("10.0.1.1:5000"));
    // Another host may not take the ID over, not even with an authorisation request.
    rig.inject(Rig::frame(kV1, kA, again), rig.attacker);
    CHECK(rig.dropped(DropReason::SpoofedSource) == 1);
    rig.check_unchanged();
    // The same host on another port, with anything but #1: still dropped.
    rig.inject(Rig::frame(kV1, kA, waypoint_mode()), restarted);
    CHECK(rig.dropped(DropReason::SpoofedSource) == 2);
    rig.check_unchanged();
    // Its #1: the old session ends at once (control released, the vehicle told) and the new one
    // gets control, long before the 5 s session timeout.
    rig.inject(Rig::frame(kV1, kA, again), restarted);
    CHECK(rig.vsm->stats().cucs_restarts == 1);
    CHECK(rig.vsm->controller(kV1) == kA);
    CHECK(rig.vsm->granted_loi(kV1, kA) == levels({2, 4}));
    CHECK(rig.vsm->session_count() == 1);
    CHECK(rig.vsm->stats().link_losses == 1);
    // Now the new port is the bound one: a command from it acts, the dead old port is guarded.
    rig.inject(Rig::frame(kV1, kA, waypoint_mode()), restarted);
    CHECK(rig.v1.operating_mode().mode == vsm::FlightPathControlMode::Waypoint);
    const auto spoofed = rig.dropped(DropReason::SpoofedSource);
    vsm::VehicleOperatingModeCommand loiter;
    loiter.mode = vsm::FlightPathControlMode::Loiter;
    rig.inject(Rig::frame(kV1, kA, loiter), rig.cucs_endpoint(0));
    CHECK(rig.dropped(DropReason::SpoofedSource) > spoofed);
    CHECK(rig.v1.operating_mode().mode == vsm::FlightPathControlMode::Waypoint);
  }
  SECTION("off: only a release or the timeout frees the binding") {
    vsm::VsmConfig c = immediate_config();
    c.restart_from_same_host = false;
    Rig rig{c};
    vsm::CucsClient& a = rig.add_cucs(kA);
    rig.authorise(a, kV1, levels({2, 4}));
    REQUIRE(rig.vsm->controller(kV1) == kA);
    (void)rig.net.inject(Rig::frame(kV1, kA, again), restarted, rig.vsm_at);
    rig.step(2);
    CHECK(rig.dropped(DropReason::SpoofedSource) == 1);
    CHECK(rig.vsm->stats().cucs_restarts == 0);
  }
}
