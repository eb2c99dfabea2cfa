// Entity State PDU: golden bytes written by hand from IEEE 1278.1-2012's field layout (not produced
// by our encoder), round trips, and refused datagrams.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dis/entity_state.hpp"
#include "dis/exercise.hpp"

namespace {

dis::EntityStatePdu golden_pdu() {
  dis::EntityStatePdu p;
  p.header.exercise_id = 3;
  p.header.timestamp = 0x12345679u;
  p.entity_id = {0x0102, 0x0304, 0x0506};
  p.force_id = dis::ForceId::Friendly;
  p.entity_type = {1, 2, 225, 50, 3, 4, 5};
  p.alternate_type = {1, 2, 0, 0, 0, 0, 0};
  p.linear_velocity_m_s = {1.0F, -2.0F, 0.5F};
  p.location_m = {1.0, -2.0, 0.5};
  p.orientation_rad = {0.25F, 0.0F, -1.0F};
  p.appearance = 0x00010203u;
  p.dead_reckoning.algorithm = dis::DrAlgorithm::RVW;
  p.dead_reckoning.linear_acceleration_m_s2 = {2.0F, 0.0F, 0.0F};
  p.dead_reckoning.angular_velocity_rad_s = {0.0F, 0.0F, 0.5F};
  p.set_marking("AVSIM");
  p.capabilities = 0x0A0B0C0Du;
  return p;
}

// Hand-written from the standard's layout: header, entity ID, force, count, types, velocity
// (float32 big-endian), location (float64), orientation, appearance, DR record, marking,
// capabilities.
const std::vector<std::uint8_t> kGolden = {
    0x07, 0x03, 0x01, 0x01, 0x12, 0x34, 0x56, 0x79, 0x00, 0x90, 0x00, 0x00,  // header
    0x01, 0x02, 0x03, 0x04, 0x05, 0x06,                                      // entity ID
    0x01, 0x00,                                                              // force, nvp
    0x01, 0x02, 0x00, 0xE1, 0x32, 0x03, 0x04, 0x05,                          // entity type
    0x01, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,                          // alternate type
    0x3F, 0x80, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00,  // velocity
    0x3F, 0xF0, 0, 0, 0, 0, 0, 0, 0xC0, 0x00, 0, 0, 0, 0, 0, 0,              // location x, y
    0x3F, 0xE0, 0, 0, 0, 0, 0, 0,                                            // location z
    0x3E, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xBF, 0x80, 0x00, 0x00,  // psi theta phi
    0x00, 0x01, 0x02, 0x03,                                                  // appearance
    0x04, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,                       // DR alg + other
    0x40, 0x00, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0,                          // DR acceleration
    0, 0, 0, 0, 0, 0, 0, 0, 0x3F, 0x00, 0x00, 0x00,                          // DR angular vel.
    0x01, 'A', 'V', 'S', 'I', 'M', 0, 0, 0, 0, 0, 0,                         // marking
    0x0A, 0x0B, 0x0C, 0x0D};                                                 // capabilities

}  // namespace

TEST_CASE("DIS Entity State PDU encodes to the standard's layout byte for byte", "[dis]") {
  REQUIRE(kGolden.size() == dis::kEntityStateBytes);
  const auto bytes = dis::encode(golden_pdu());
  REQUIRE(bytes.size() == 144);
  CHECK(bytes == kGolden);
}

TEST_CASE("DIS Entity State PDU decodes the hand-written golden bytes", "[dis]") {
  dis::DecodeError err{};
  const auto pdu = dis::decode(kGolden, &err);
  REQUIRE(pdu);
  CHECK(err == dis::DecodeError::None);
  dis::EntityStatePdu want = golden_pdu();
  want.header.length_bytes = 144;
  CHECK(*pdu == want);
  CHECK(pdu->marking_text() == "AVSIM");
  CHECK(pdu->entity_type.country == 225);
  CHECK(pdu->location_m.y == -2.0);
}

TEST_CASE("DIS Entity State PDU round trip keeps every field, variable parameters too", "[dis]") {
  dis::EntityStatePdu p = golden_pdu();
  p.location_m = {4194304.123456789, 171241.987654321, 4780101.5};
  p.linear_velocity_m_s = {-12.25F, 33.5F, 1e-3F};
  p.dead_reckoning.other[0] = 0x01;
  p.dead_reckoning.other[14] = 0xFE;
  p.variable_parameters.push_back({});
  p.variable_parameters[0][0] = 0;  // articulated part
  p.variable_parameters[0][15] = 0x42;
  p.set_marking("A-LONG-MARKING-TEXT");  // truncated to 11
  const auto bytes = dis::encode(p);
  REQUIRE(bytes.size() == 160);
  CHECK(bytes[8] == 0x00);
  CHECK(bytes[9] == 160);
  CHECK(bytes[19] == 1);
  const auto back = dis::decode(bytes);
  REQUIRE(back);
  p.header.length_bytes = 160;
  CHECK(*back == p);
  CHECK(back->marking_text() == "A-LONG-MARK");
  CHECK(back->location_m.x == 4194304.123456789);
}

TEST_CASE("DIS timestamps are units of 3600/2^31 s with the absolute bit", "[dis]") {
  CHECK(dis::make_timestamp(0.0, true) == 1u);
  CHECK(dis::make_timestamp(1800.0, false) == 0x80000000u);
  CHECK(dis::make_timestamp(3600.0 + 1800.0, false) == 0x80000000u);  // wraps each hour
  CHECK(dis::timestamp_seconds(dis::make_timestamp(1234.5, true)) == Approx(1234.5).margin(1e-5));
  CHECK(dis::make_timestamp(std::numeric_limits<double>::quiet_NaN(), false) == 0u);
}

TEST_CASE("DIS bad datagrams are refused with the reason, and counted", "[dis]") {
  const auto good = dis::encode(golden_pdu());
  dis::DecodeError err{};

  CHECK_FALSE(dis::decode(std::span<const std::uint8_t>(good.data(), 11), &err));
  CHECK(err == dis::DecodeError::Short);
  CHECK_FALSE(dis::decode(std::span<const std::uint8_t>(good.data(), 143), &err));
  CHECK(err == dis::DecodeError::Short);

  auto v6 = good;
  v6[0] = 6;
  CHECK_FALSE(dis::decode(v6, &err));
  CHECK(err == dis::DecodeError::WrongVersion);

  auto fire = good;
  fire[2] = 2;  // Fire PDU
  CHECK_FALSE(dis::decode(fire, &err));
  CHECK(err == dis::DecodeError::WrongPduType);

  auto counted = good;
  counted[19] = 2;  // two variable parameters announced, none there
  CHECK_FALSE(dis::decode(counted, &err));
  CHECK(err == dis::DecodeError::BadLength);

  dis::EntityStatePdu nan = golden_pdu();
  nan.location_m.z = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(dis::decode(dis::encode(nan), &err));
  CHECK(err == dis::DecodeError::NotFinite);
  dis::EntityStatePdu inf = golden_pdu();
  inf.dead_reckoning.angular_velocity_rad_s.y = std::numeric_limits<float>::infinity();
  CHECK_FALSE(dis::decode(dis::encode(inf), &err));
  CHECK(err == dis::DecodeError::NotFinite);
  CHECK(std::string(dis::to_string(err)) == "not finite");

  // The Listener counts them (no socket traffic needed: handle() takes the datagram).
  dis::Listener::Config c;
  c.port = 0;  // any free port
  c.bind_address = "127.0.0.1";
  c.exercise_id = 3;
  dis::Listener lis(c);
  CHECK(lis.handle(good, 0.0));
  CHECK_FALSE(lis.handle(std::span<const std::uint8_t>(good.data(), 20), 0.0));
  CHECK_FALSE(lis.handle(v6, 0.0));
  CHECK_FALSE(lis.handle(fire, 0.0));
  CHECK_FALSE(lis.handle(counted, 0.0));
  CHECK_FALSE(lis.handle(dis::encode(nan), 0.0));
  auto other_exercise = good;
  other_exercise[1] = 9;
  CHECK_FALSE(lis.handle(other_exercise, 0.0));
  const auto& k = lis.counts();
  CHECK(k.datagrams == 7);
  CHECK(k.accepted == 1);
  CHECK(k.short_ == 1);
  CHECK(k.wrong_version == 1);
  CHECK(k.other_pdu_type == 1);
  CHECK(k.bad_length == 1);
  CHECK(k.not_finite == 1);
  CHECK(k.other_exercise == 1);
  CHECK(k.refused() == 4);
  CHECK(lis.entities_at(0.0).size() == 1);
}
