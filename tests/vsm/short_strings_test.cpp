// Tolerant decoding of short NUL-terminated strings (Edition25Options::accept_short_strings,
// write_short_strings, short_strings_cucs). The datagrams are written byte by byte
// (tests/vsm/wire_bytes.hpp) in the form an independent Ed 2.5 implementation sends: #800
// Mission ID "SKYMISSION" + NUL in 11 bytes where the spec has C20, #801 Route ID "RT1" + NUL in
// 4 bytes where C33 is expected.
#include <array>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsm/codec.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm_rig.hpp"
#include "wire_bytes.hpp"

using namespace vsm_test;
using vsm::DecodeReason;

namespace {

constexpr double kT = 1.8e9;

WireBytes prefix(std::uint32_t cucs = kA) {
  WireBytes b;
  b.prefix(kT, kV1, cucs);
  return b;
}

// #801 AV Route: Initial Waypoint 1, Route ID "RT1" + NUL (4 bytes), Route Type 2 (flight).
std::vector<std::uint8_t> short_route(std::uint32_t instance, std::uint32_t cucs = kA) {
  WireBytes b = prefix(cucs);
  b.u2(1).textz("RT1").u1(2);
  REQUIRE(b.v.size() == 16 + 2 + 4 + 1);
  return ed25_frame(801, instance, b);
}
// #802 Position Waypoint n (no strings: the standard 60 bytes).
std::vector<std::uint8_t> waypoint(std::uint16_t n, std::uint16_t next, std::uint32_t instance,
                                   std::uint32_t cucs = kA) {
  WireBytes b = prefix(cucs);
  b.u2(n).d8(0.8213 + 0.001 * n).d8(0.1357).u1(0).f4(600.0f).u1(1).f4(30.0f).u1(1).u2(next)
      .u2(0).u2(0).d8(0.0).u1(0);
  REQUIRE(b.v.size() == 60);
  return ed25_frame(802, instance, b);
}
// #800 Mission Upload Command: Mission ID "SKYMISSION" + NUL (11 bytes), Load Mission, 0.
std::vector<std::uint8_t> short_load(std::uint32_t instance, std::uint32_t cucs = kA) {
  WireBytes b = prefix(cucs);
  b.textz("SKYMISSION").u1(2).u2(0);
  REQUIRE(b.v.size() == 16 + 11 + 1 + 2);
  return ed25_frame(800, instance, b);
}

vsm::Message decode_one(vsm::Codec& c, const std::vector<std::uint8_t>& bytes, DecodeReason& why) {
  vsm::Header h;
  vsm::Message m;
  why = c.decode_frame(std::span(bytes.data(), bytes.size()), h, m).reason;
  return m;
}

struct UploadRig : Rig {
  vsm::CucsClient& a;
  explicit UploadRig(vsm::VsmConfig c) : Rig(c), a(add_cucs(kA)) { authorise(a, kV1, levels({2, 4})); }
  void send(const std::vector<std::uint8_t>& d) {
    REQUIRE(transports.at(0)->send(d, vsm_at) == vsm::SendResult::Sent);
    step(1);
  }
  void upload_short_form() {
    send(short_route(1));
    send(waypoint(1, 2, 1));
    send(waypoint(2, 1, 2));
    send(short_load(1));
  }
};

vsm::VsmConfig tolerant(std::vector<std::uint32_t> cucs = {}) {
  vsm::VsmConfig c = immediate_config();
  c.codec.edition25.accept_short_strings = true;
  c.codec.edition25.short_strings_cucs = std::move(cucs);
  return c;
}

}  // namespace

TEST_CASE("short strings: #800 and #801 in the short form decode only with the option",
          "[vsm][codec][ed25][strings]") {
  vsm::CodecConfig on;
  on.edition25.accept_short_strings = true;
  vsm::Edition25Codec strict;
  vsm::Edition25Codec tolerant_codec{on};
  DecodeReason why{};

  (void)decode_one(strict, short_load(1), why);
  CHECK(why == DecodeReason::WrongBodyLength);
  (void)decode_one(strict, short_route(1), why);
  CHECK(why == DecodeReason::WrongBodyLength);
  CHECK(strict.stats().count(DecodeReason::WrongBodyLength) == 2);

  const auto load = std::get<vsm::MissionUploadCommand>(decode_one(tolerant_codec, short_load(1), why));
  REQUIRE(why == DecodeReason::Ok);
  CHECK(load.mission_id.view() == "SKYMISSION");
  CHECK(load.mission_plan_mode == vsm::MissionPlanMode::LoadMission);  // the field after it
  CHECK(load.waypoint_number == 0);
  const auto route = std::get<vsm::AvRoute>(decode_one(tolerant_codec, short_route(1), why));
  REQUIRE(why == DecodeReason::Ok);
  CHECK(route.initial_waypoint_number == 1);
  CHECK(route.route_id.view() == "RT1");
  CHECK(route.route_type == vsm::RouteType::Flight);

  SECTION("the standard fixed form still decodes the standard way") {
    WireBytes b = prefix();
    b.text("SKYMISSION", 20).u1(2).u2(5);
    const auto m = std::get<vsm::MissionUploadCommand>(
        decode_one(tolerant_codec, ed25_frame(800, 2, b), why));
    REQUIRE(why == DecodeReason::Ok);
    CHECK(m.mission_id.view() == "SKYMISSION");
    CHECK(m.waypoint_number == 5);
  }
  SECTION("a body that no reading fits is still WrongBodyLength") {
    WireBytes b = prefix();  // "ABC" without its NUL: the string runs into the fields after it
    b.u1('A').u1('B').u1('C').u1(2).u2(0);
    (void)decode_one(tolerant_codec, ed25_frame(800, 3, b), why);
    CHECK(why == DecodeReason::WrongBodyLength);
    WireBytes longer = prefix();  // longer than the table: never tolerated
    longer.text("SKYMISSION", 20).u1(2).u2(5).u1(0);
    (void)decode_one(tolerant_codec, ed25_frame(800, 4, longer), why);
    CHECK(why == DecodeReason::WrongBodyLength);
    WireBytes nostring = prefix();  // #900 has no string: a short body is not tolerated
    nostring.u1(1);
    (void)decode_one(tolerant_codec, ed25_frame(900, 5, nostring), why);
    CHECK(why == DecodeReason::WrongBodyLength);
  }
  SECTION("several strings: all short, or one padded and the others short (#20)") {
    WireBytes all_short = prefix();
    all_short.u4(0x07000001).u4(kV1).u2(60).u2(1).u1(7).textz("TAIL-7").textz("SKYMISSION")
        .textz("SKY01").u2(0xBEEF);
    const vsm::Message d1 = decode_one(tolerant_codec, ed25_frame(20, 1, all_short), why);
    INFO(vsm::to_string(why));
    REQUIRE(why == DecodeReason::Ok);
    const auto id = std::get<vsm::VehicleId>(d1);
    CHECK(id.tail_number.view() == "TAIL-7");
    CHECK(id.mission_id.view() == "SKYMISSION");
    CHECK(id.atc_call_sign.view() == "SKY01");
    CHECK(id.configuration_checksum == 0xBEEF);
    WireBytes mixed = prefix();  // Tail Number padded to C16, the other two short
    mixed.u4(0x07000001).u4(kV1).u2(60).u2(1).u1(7).text("TAIL-7", 16).textz("SKYMISSION")
        .textz("SKY01").u2(0xBEEF);
    const vsm::Message d2 = decode_one(tolerant_codec, ed25_frame(20, 2, mixed), why);
    REQUIRE(why == DecodeReason::Ok);
    const auto id2 = std::get<vsm::VehicleId>(d2);
    CHECK(id2 == id);
  }
  SECTION("write_short_strings writes the same bytes the peer sends") {
    vsm::CodecConfig w = on;
    w.edition25.write_short_strings = true;
    vsm::Edition25Codec writer{w};
    vsm::MissionUploadCommand m;
    m.mission_id = "SKYMISSION";
    m.mission_plan_mode = vsm::MissionPlanMode::LoadMission;
    vsm::Header h;
    h.time_s = kT;
    h.vehicle_id = kV1;
    h.cucs_id = kA;
    h.instance_id = 1;
    std::array<std::uint8_t, 640> buf{};
    const auto e = writer.encode(h, m, buf);
    REQUIRE(e.ok());
    CHECK(std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(e.size)) == short_load(1));
    // Only for the listed CUCS when a list is given: another CUCS gets the fixed form.
    w.edition25.short_strings_cucs = {kB};
    vsm::Edition25Codec listed{w};
    const auto fixed = listed.encode(h, m, buf);
    REQUIRE(fixed.ok());
    CHECK(fixed.size == 30 + 39 + 4);
  }
}

TEST_CASE("short strings: a mission upload #801/#802/#800 in the short form loads with the option, "
          "and is refused and counted without it", "[vsm][strings]") {
  SECTION("option on (every CUCS): the mission loads with its IDs") {
    UploadRig rig{tolerant()};
    rig.upload_short_form();
    const vsm::Mission m = rig.v1.current_mission();
    CHECK(m.mission_id.view() == "SKYMISSION");
    REQUIRE(m.items.size() == 3);
    const auto* route = std::get_if<vsm::AvRoute>(&m.items[0]);
    REQUIRE(route);
    CHECK(route->route_id.view() == "RT1");
    CHECK(route->route_type == vsm::RouteType::Flight);
    const auto* w2 = std::get_if<vsm::PositionWaypoint>(&m.items[2]);
    REQUIRE(w2);
    CHECK(w2->waypoint_number == 2);
    CHECK(w2->altitude_m == 600.0);
    CHECK(rig.a.vehicle(kV1)->mission_status->status == vsm::MissionTransferStatus::Complete);
    CHECK(rig.vsm->decode_stats().count(DecodeReason::WrongBodyLength) == 0);
    CHECK(rig.dropped(vsm::DropReason::Malformed) == 0);
  }
  SECTION("option off (the default): #801 and #800 are dropped as WrongBodyLength, nothing loads") {
    UploadRig rig{immediate_config()};
    rig.upload_short_form();
    CHECK(rig.v1.current_mission().items.empty());
    CHECK(rig.v1.current_mission().mission_id.view().empty());
    CHECK(rig.vsm->decode_stats().count(DecodeReason::WrongBodyLength) == 2);
    CHECK(rig.dropped(vsm::DropReason::Malformed) == 2);
  }
  SECTION("option for another CUCS only: refused as without it") {
    UploadRig rig{tolerant({kB})};
    rig.upload_short_form();
    CHECK(rig.v1.current_mission().items.empty());
    CHECK(rig.vsm->decode_stats().count(DecodeReason::WrongBodyLength) == 2);
  }
  SECTION("option for this CUCS: loads") {
    UploadRig rig{tolerant({kB, kA})};
    rig.upload_short_form();
    CHECK(rig.v1.current_mission().mission_id.view() == "SKYMISSION");
  }
}

TEST_CASE("short strings on output: a VSM with write_short_strings sends #20 in the short form; a "
          "CUCS with accept_short_strings reads it, a strict one drops it as WrongBodyLength",
          "[vsm][strings]") {
  vsm::VsmConfig vc = immediate_config();
  vc.codec.edition25.write_short_strings = true;
  vc.codec.edition25.short_strings_cucs = {kA, kB};
  Rig rig{vc};
  vsm::CucsClient& tolerant_cucs = [&]() -> vsm::CucsClient& {
    rig.transports.push_back(rig.net.attach(vsm::Endpoint::parse("10.0.1.9:5000")));
    vsm::CucsClientConfig cc;
    cc.cucs_id = kA;
    cc.vsm = rig.vsm_at;
    cc.codec.edition25.accept_short_strings = true;
    rig.clients.push_back(std::make_unique<vsm::CucsClient>(cc, *rig.transports.back()));
    return *rig.clients.back();
  }();
  vsm::CucsClient& strict_cucs = rig.add_cucs(kB);
  vsm::CucsClient& other_cucs = rig.add_cucs(kC);  // not in the list: the standard form
  for (vsm::CucsClient* c : {&tolerant_cucs, &strict_cucs, &other_cucs}) c->discover(rig.t);
  rig.step(3);
  REQUIRE(tolerant_cucs.vehicle(kV1) != nullptr);
  REQUIRE(tolerant_cucs.vehicle(kV1)->identity.has_value());
  CHECK(tolerant_cucs.vehicle(kV1)->identity->tail_number.view() == "AVSIM");
  CHECK(tolerant_cucs.vehicle(kV1)->identity->atc_call_sign.view() == "AVSIM");
  CHECK(strict_cucs.decode_stats().count(DecodeReason::WrongBodyLength) >= 2);  // both vehicles
  CHECK((strict_cucs.vehicle(kV1) == nullptr || !strict_cucs.vehicle(kV1)->identity.has_value()));
  REQUIRE(other_cucs.vehicle(kV1) != nullptr);
  CHECK(other_cucs.vehicle(kV1)->identity.has_value());
  CHECK(other_cucs.decode_stats().count(DecodeReason::WrongBodyLength) == 0);
}
