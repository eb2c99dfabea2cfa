// This VSM's own Ed 2.5 layouts (vsm/messages/vehicle_specific.hpp): #203 Stores Management
// System Command, #304 Stores Management System Status, #2100 Follow-the-Lead Command and
// #2101 Target Designation Command. Golden frames written by hand, field by field, from the
// table in that header (tests/vsm/wire_bytes.hpp), their decoding, and bad lengths.
#include <array>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsm/codec.hpp"
#include "vsm/edition25_codec.hpp"
#include "wire_bytes.hpp"

using namespace vsm;
using vsm_test::ed25_frame;
using vsm_test::WireBytes;

namespace {

constexpr double kT = 1777443164.5;
constexpr std::uint32_t kVehicle = 0x07000101;
constexpr std::uint32_t kCucs = 0x0700FF01;

std::vector<std::uint8_t> encode(const Codec& c, const Message& m) {
  Header h;
  h.time_s = kT;
  h.vehicle_id = kVehicle;
  h.cucs_id = kCucs;
  h.instance_id = 9;
  std::array<std::uint8_t, 640> buf{};
  const EncodeResult r = c.encode(h, m, buf);
  INFO("encode " << to_string(r.status) << " " << r.field);
  REQUIRE(r.ok());
  return {buf.begin(), buf.begin() + static_cast<long>(r.size)};
}

DecodeReason decode(Codec& c, const std::vector<std::uint8_t>& bytes, Message& out) {
  Header h;
  return c.decode_frame(std::span(bytes.data(), bytes.size()), h, out).reason;
}

WireBytes body() {
  WireBytes b;
  b.prefix(kT, kVehicle, kCucs);
  return b;
}

}  // namespace

TEST_CASE("this VSM's own layouts: golden frames equal the codec's and decode back",
          "[vsm][codec][ed25][payload][golden]") {
  Edition25Codec codec;
  Message r;

  SECTION("#203 Stores Management System Command, 21 bytes") {
    StoresManagementCommand m;
    m.station.add(3);
    m.release = StoreRelease::ReleaseOne;
    WireBytes b = body();
    b.u4(0x00000004).u1(1);
    REQUIRE(b.v.size() == 21);
    const auto golden = ed25_frame(203, 9, b);
    CHECK(encode(codec, m) == golden);
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<StoresManagementCommand>(r) == m);
  }
  SECTION("#304 Stores Management System Status, 47 bytes") {
    StoresManagementStatus m;
    m.station.add(3);
    m.stores_remaining = 2;
    m.state = StoreState::Impacted;
    m.impact_latitude_rad = 0.8206;
    m.impact_longitude_rad = 0.1403;
    m.impact_altitude_m = 412.5;
    m.impact_ground_range_m = 574.75;
    WireBytes b = body();
    b.u4(0x00000004).u2(2).u1(2).d8(0.8206).d8(0.1403).f4(412.5f).f4(574.75f);
    REQUIRE(b.v.size() == 47);
    const auto golden = ed25_frame(304, 9, b);
    CHECK(encode(codec, m) == golden);
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<StoresManagementStatus>(r) == m);
  }
  SECTION("#2100 Follow-the-Lead Command, 44 bytes") {
    FollowTheLeadCommand m;
    (void)m.leader_id.assign("lead");
    m.behind_m = 60.0;
    m.right_m = -40.0;
    m.above_m = 20.0;
    WireBytes b = body();
    b.text("lead", 16).f4(60.0f).f4(-40.0f).f4(20.0f);
    REQUIRE(b.v.size() == 44);
    const auto golden = ed25_frame(2100, 9, b);
    CHECK(encode(codec, m) == golden);
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<FollowTheLeadCommand>(r) == m);
    // One byte short: dropped, not guessed.
    WireBytes shorter = b;
    shorter.v.pop_back();
    CHECK(decode(codec, ed25_frame(2100, 9, shorter), r) == DecodeReason::WrongBodyLength);
  }
  SECTION("#2101 Target Designation Command, 36 bytes") {
    TargetDesignationCommand m;
    m.station.add(1);
    (void)m.target_id.assign("convoy-2");
    WireBytes b = body();
    b.u4(0x00000001).text("convoy-2", 16);
    REQUIRE(b.v.size() == 36);
    const auto golden = ed25_frame(2101, 9, b);
    CHECK(encode(codec, m) == golden);
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<TargetDesignationCommand>(r) == m);
  }
}
