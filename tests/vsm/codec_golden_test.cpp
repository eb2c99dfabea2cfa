// The Ed 3 golden datagrams of ../shared/conformance/stanag4586/ed3_golden.md decode to the
// values given there, re-encode to the same bytes, and every bad-input variant the file lists
// is dropped with the right reason.
//
// Values the golden file states: source/destination IDs, type, properties, time stamp
// 2026-04-29T06:12:44Z, latitude 57.512 deg, longitude 21.884 deg, altitude 1500.0 m, altitude
// type 3, and the presence vectors. Values the file leaves as "the speeds ..." are checked
// against the raw integers read by hand from the hex (e.g. U speed 0x04D8 = 1240 x 0.05 m/s).
#include <array>
#include <chrono>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "golden_support.hpp"
#include "vsm/edition3_codec.hpp"

using namespace vsm;
using namespace vsm_test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kBam2 = std::numbers::pi / 32768.0;

struct Decoded {
  FrameResult result;
  Header header;
  Message message;
};

std::vector<Decoded> decode_all(Edition3Codec& codec, const Bytes& datagram) {
  std::vector<Decoded> out;
  Header h;
  Message m;
  codec.decode_datagram(std::span(datagram.data(), datagram.size()), h, m,
                        [&](const FrameResult& r, const Header& hh, const Message& mm) {
                          out.push_back({r, hh, mm});
                        });
  return out;
}

double unix_seconds(int y, unsigned mo, unsigned d, int hh, int mi, int ss) {
  using namespace std::chrono;
  const sys_days day = year_month_day{year{y}, month{mo}, std::chrono::day{d}};
  return static_cast<double>(day.time_since_epoch().count()) * 86400.0 + hh * 3600 + mi * 60 + ss;
}

constexpr const char* kNoGolden = "../shared/conformance/stanag4586/ed3_golden.md is absent";

}  // namespace

TEST_CASE("golden 1: one #4000 decodes to the stated values", "[vsm][codec][ed3][golden]") {
  const auto golden = load_ed3_golden();
  if (!golden) AVSIM_SKIP_TEST(kNoGolden);
  REQUIRE(golden->size() == 2);
  const Bytes& d = (*golden)[0];
  REQUIRE(d.size() == 50);
  Edition3Codec codec;
  const auto frames = decode_all(codec, d);
  REQUIRE(frames.size() == 1);
  const Decoded& f = frames[0];
  REQUIRE(f.result.ok());
  CHECK(f.result.wire_type == 4000);
  CHECK(f.result.kind == MessageKind::InertialStates);
  CHECK(f.result.size == 50);
  CHECK_FALSE(f.result.idd_version_mismatch);
  CHECK(f.header.vehicle_id == 0x07000101);
  CHECK(f.header.vehicle_id >> 24 == 7);  // Owning ID
  CHECK(f.header.cucs_id == 0x0700FF01);
  CHECK_FALSE(f.header.ack_requested);
  REQUIRE(f.header.time_present);
  CHECK(f.header.time_s == Approx(unix_seconds(2026, 4, 29, 6, 12, 44)).margin(0.0005));
  CHECK(f.header.time_s - 946684800.0 == Approx(830758364.0).margin(0.0005));
  const auto& s = std::get<InertialStates>(f.message);
  CHECK(s.latitude_rad / kDeg == Approx(57.512).margin(0.0005));
  CHECK(s.longitude_rad / kDeg == Approx(21.884).margin(0.0005));
  CHECK(s.altitude_m == Approx(1500.0).margin(1e-9));
  CHECK(s.altitude_type == AltitudeType::Wgs84);
  CHECK(s.u_speed_m_s == Approx(62.0).margin(1e-9));   // 0x04D8
  CHECK(s.v_speed_m_s == Approx(35.0).margin(1e-9));   // 0x02BC
  CHECK(s.w_speed_m_s == Approx(-2.5).margin(1e-9));   // 0xFFCE
  CHECK(s.roll_rad == Approx(546 * kBam2).margin(1e-12));     // 0x0222, 3.0 deg
  CHECK(s.pitch_rad == Approx(273 * kBam2).margin(1e-12));    // 0x0111, 1.5 deg
  CHECK(s.heading_rad == Approx(5352 * kBam2).margin(1e-12)); // 0x14E8, 29.4 deg
  // PV 0x0038FF: fields 1-8 and 12-14.
  using F = InertialStates::Field;
  for (F x : {F::Latitude, F::Longitude, F::Altitude, F::AltitudeType, F::USpeed, F::VSpeed,
              F::WSpeed, F::Roll, F::Pitch, F::Heading}) {
    CHECK(s.present.has(x));
  }
  for (F x : {F::UAccel, F::VAccel, F::WAccel, F::RollRate, F::PitchRate, F::TurnRate,
              F::MagneticVariation}) {
    CHECK_FALSE(s.present.has(x));
  }
  CHECK(codec.stats().decoded() == 1);
  CHECK(codec.stats().datagrams_clean == 1);
}

TEST_CASE("golden 2: four messages in one datagram decode in order", "[vsm][codec][ed3][golden]") {
  const auto golden = load_ed3_golden();
  if (!golden) AVSIM_SKIP_TEST(kNoGolden);
  const Bytes& d = (*golden)[1];
  REQUIRE(d.size() == 158);
  Edition3Codec codec;
  const auto frames = decode_all(codec, d);
  REQUIRE(frames.size() == 4);
  for (const auto& f : frames) REQUIRE(f.result.ok());
  CHECK(frames[0].result.wire_type == 4000);
  CHECK(frames[1].result.wire_type == 3002);
  CHECK(frames[2].result.wire_type == 3009);
  CHECK(frames[3].result.wire_type == 3010);
  // Data lengths 32 / 14 / 22 / 18, each + 16 wrapper + 2 checksum.
  CHECK(frames[0].result.size == 50);
  CHECK(frames[1].result.size == 32);
  CHECK(frames[2].result.size == 40);
  CHECK(frames[3].result.size == 36);
  CHECK(frames[3].result.offset == 122);
  const double t0 = unix_seconds(2026, 4, 29, 6, 12, 44);
  for (int i = 0; i < 4; ++i) {
    CHECK(frames[i].header.time_s == Approx(t0 + 0.2 * i).margin(0.0005));
    CHECK(frames[i].header.vehicle_id == 0x07000101);
  }

  const auto& is = std::get<InertialStates>(frames[0].message);  // PV 0x01C0FF
  CHECK(is.latitude_rad / kDeg == Approx(57.512).margin(0.0005));
  CHECK(is.altitude_m == Approx(1500.0).margin(1e-9));
  CHECK(is.roll_rate_rad_s == Approx(0.05).margin(1e-12));    // 0x000A x 0.005
  CHECK(is.pitch_rate_rad_s == Approx(-0.02).margin(1e-12));  // 0xFFFC
  CHECK(is.turn_rate_rad_s == Approx(0.015).margin(1e-12));   // 0x0003
  CHECK_FALSE(is.present.has(InertialStates::Field::Roll));
  CHECK(is.present.has(InertialStates::Field::TurnRate));

  const auto& os = std::get<VehicleOperatingStates>(frames[1].message);  // PV 0x050381
  using OF = VehicleOperatingStates::Field;
  CHECK(os.commanded_speed_m_s == Approx(65.0).margin(1e-9));  // 0x0082 x 0.5
  CHECK(os.speed_type == SpeedType::True);
  CHECK(os.power_level_percent == Approx(74.0).margin(1e-9));  // 0x4A
  CHECK(os.vehicle_state == VehicleState::PreLaunch);
  CHECK(os.thrust_percent == Approx(71.0).margin(1e-9));       // 0x47
  CHECK(os.present.has(OF::CommandedSpeed));
  CHECK(os.present.has(OF::PowerLevel));
  CHECK_FALSE(os.present.has(OF::CommandedAltitude));
  CHECK_FALSE(os.present.has(OF::ThrustDirection));

  const auto& ag = std::get<AirAndGroundRelativeStates>(frames[2].message);  // PV 0x3239
  CHECK(ag.true_airspeed_m_s == Approx(71.5).margin(1e-9));        // 0x0596 x 0.05
  CHECK(ag.indicated_airspeed_m_s == Approx(66.0).margin(1e-9));   // 0x0528
  CHECK(ag.outside_air_temperature_k == Approx(281.0).margin(1e-9));  // 0x0232 x 0.5
  CHECK(ag.barometric_altitude_m == Approx(1498.0).margin(1e-9));  // 0x012494 x 0.02
  CHECK(ag.agl_altitude_m == Approx(1476.0).margin(1e-9));         // 0x012048
  CHECK(ag.wgs84_altitude_m == Approx(1500.0).margin(1e-9));       // 0x0124F8
  CHECK_FALSE(ag.present.has(AirAndGroundRelativeStates::Field::AngleOfAttack));

  const auto& br = std::get<BodyRelativeSensedStates>(frames[3].message);  // PV 0x7F
  CHECK(br.x_body_accel_m_s2 == Approx(0.15).margin(1e-12));   // 0x001E x 0.005
  CHECK(br.y_body_accel_m_s2 == Approx(-0.05).margin(1e-12));  // 0xFFF6
  CHECK(br.z_body_accel_m_s2 == Approx(9.79).margin(1e-12));   // 0x07A6
  CHECK(br.roll_rate_rad_s == Approx(0.05).margin(1e-12));     // 0x01F4 x 0.0001
  CHECK(br.pitch_rate_rad_s == Approx(-0.02).margin(1e-12));   // 0xFF38
  CHECK(br.yaw_rate_rad_s == Approx(0.015).margin(1e-12));     // 0x0096
  CHECK(codec.stats().decoded() == 4);
}

TEST_CASE("golden frames re-encode to the same bytes", "[vsm][codec][ed3][golden]") {
  const auto golden = load_ed3_golden();
  if (!golden) AVSIM_SKIP_TEST(kNoGolden);
  Edition3Codec codec;
  std::vector<Bytes> frames = split_ed3((*golden)[0]);
  for (const auto& f : split_ed3((*golden)[1])) frames.push_back(f);
  REQUIRE(frames.size() == 5);
  for (const Bytes& frame : frames) {
    Header h;
    Message m;
    REQUIRE(codec.decode_frame(std::span(frame.data(), frame.size()), h, m).ok());
    std::array<std::uint8_t, kMaxDatagramBytes> buf{};
    const EncodeResult e = codec.encode(h, m, buf);
    REQUIRE(e.ok());
    CHECK(Bytes(buf.begin(), buf.begin() + static_cast<long>(e.size)) == frame);
  }
}

TEST_CASE("golden bad-input variants are dropped with the right reason",
          "[vsm][codec][ed3][golden]") {
  const auto golden = load_ed3_golden();
  if (!golden) AVSIM_SKIP_TEST(kNoGolden);
  const Bytes one = (*golden)[0];
  const std::vector<Bytes> four = split_ed3((*golden)[1]);
  REQUIRE(four.size() == 4);
  Edition3Codec codec;

  SECTION("corrupt checksum byte: BadChecksum, caller state unchanged") {
    Bytes bad = one;
    bad.back() ^= 0x01;
    Header h;
    h.vehicle_id = 99;
    Message m = VehicleLightsState{};
    const FrameResult r = codec.decode_frame(std::span(bad.data(), bad.size()), h, m);
    CHECK(r.reason == DecodeReason::BadChecksum);
    CHECK(h.vehicle_id == 99);
    CHECK(std::holds_alternative<VehicleLightsState>(m));
    CHECK(codec.stats().count(DecodeReason::BadChecksum) == 1);
  }
  SECTION("corrupt data byte: BadChecksum") {
    Bytes bad = one;
    bad[20] ^= 0x40;
    CHECK(decode_all(codec, bad).at(0).result.reason == DecodeReason::BadChecksum);
  }
  SECTION("no checksum (properties 0x1E00): decodes; refused when checksums are required") {
    const Bytes plain = with_ed3_checksum(one, 0);
    REQUIRE(plain.size() == 48);
    CHECK(plain[14] == 0x1E);
    CHECK(plain[15] == 0x00);
    const auto frames = decode_all(codec, plain);
    REQUIRE(frames.size() == 1);
    REQUIRE(frames[0].result.ok());
    CHECK(std::get<InertialStates>(frames[0].message).altitude_m == Approx(1500.0).margin(1e-9));
    CodecConfig strict;
    strict.edition3.require_checksum = true;
    Edition3Codec strict_codec{strict};
    CHECK(decode_all(strict_codec, plain).at(0).result.reason == DecodeReason::MissingChecksum);
  }
  SECTION("4-byte checksum (properties 0x1E80): decodes") {
    const Bytes four_cs = with_ed3_checksum(one, 4);
    REQUIRE(four_cs.size() == 52);
    CHECK(four_cs[15] == 0x80);
    const auto frames = decode_all(codec, four_cs);
    REQUIRE(frames.size() == 1);
    REQUIRE(frames[0].result.ok());
    CHECK(std::get<InertialStates>(frames[0].message).longitude_rad / kDeg ==
          Approx(21.884).margin(0.0005));
  }
  SECTION("declared length longer than the datagram: LengthBeyondDatagram") {
    Bytes bad = one;
    bad[3] = 0x40;  // 64 bytes of data declared, 32 present
    const auto frames = decode_all(codec, bad);
    REQUIRE(frames.size() == 1);
    CHECK(frames[0].result.reason == DecodeReason::LengthBeyondDatagram);
  }
  SECTION("datagram cut in the middle of a frame: earlier frames decode, then one drop") {
    const Bytes whole = (*golden)[1];
    const Bytes cut(whole.begin(), whole.begin() + 100);  // inside the 3009 frame's data
    const auto frames = decode_all(codec, cut);
    REQUIRE(frames.size() == 3);
    CHECK(frames[0].result.ok());
    CHECK(frames[1].result.ok());
    CHECK(frames[2].result.reason == DecodeReason::LengthBeyondDatagram);
    const Bytes cut_wrapper(whole.begin(), whole.begin() + 90);  // 8 bytes of the 3rd wrapper
    const auto frames2 = decode_all(codec, cut_wrapper);
    REQUIRE(frames2.size() == 3);
    CHECK(frames2[2].result.reason == DecodeReason::Truncated);
    CHECK(codec.stats().datagrams_with_drops == 2);
  }
  SECTION("unknown message type between two good frames: skipped, walk continues") {
    Bytes unknown = four[1];
    unknown[12] = 0x13;  // type 0x1388 = 5000
    unknown[13] = 0x88;
    unknown = with_ed3_checksum(unknown, 2);
    const Bytes datagram = concat({four[0], unknown, four[2]});
    const auto frames = decode_all(codec, datagram);
    REQUIRE(frames.size() == 3);
    CHECK(frames[0].result.ok());
    CHECK(frames[1].result.reason == DecodeReason::UnknownMessageType);
    CHECK(frames[1].result.wire_type == 5000);
    CHECK(frames[2].result.ok());
    CHECK(frames[2].result.kind == MessageKind::AirAndGroundRelativeStates);
    CHECK(codec.stats().count(DecodeReason::UnknownMessageType) == 1);
    CHECK(codec.stats().decoded() == 2);
  }
  SECTION("checksum code 11 (unassigned): UnsupportedChecksumCode") {
    Bytes bad = one;
    bad[15] = 0xC0;
    CHECK(decode_all(codec, bad).at(0).result.reason == DecodeReason::UnsupportedChecksumCode);
  }
  SECTION("length 0 and length 529: LengthOutOfRange") {
    Bytes zero = one;
    zero[2] = 0;
    zero[3] = 0;
    CHECK(decode_all(codec, zero).at(0).result.reason == DecodeReason::LengthOutOfRange);
    Bytes big = one;
    big[2] = 0x02;
    big[3] = 0x11;
    CHECK(decode_all(codec, big).at(0).result.reason == DecodeReason::LengthOutOfRange);
  }
  SECTION("IDD version 40: accepted and counted; dropped when required") {
    Bytes other = one;
    other[14] = 40;
    other = with_ed3_checksum(other, 2);
    const auto frames = decode_all(codec, other);
    REQUIRE(frames.at(0).result.ok());
    CHECK(frames[0].result.idd_version_mismatch);
    CHECK(codec.stats().idd_version_mismatches == 1);
    CodecConfig strict;
    strict.edition3.require_idd_version = true;
    Edition3Codec strict_codec{strict};
    CHECK(decode_all(strict_codec, other).at(0).result.reason == DecodeReason::WrongIddVersion);
  }
  SECTION("presence vector announces more data than the frame has: WrongBodyLength") {
    Bytes bad = one;
    bad[17] = 0x3C;  // also announce W accel (field 11, PV bit 10): 2 bytes missing
    bad = with_ed3_checksum(bad, 2);
    CHECK(decode_all(codec, bad).at(0).result.reason == DecodeReason::WrongBodyLength);
    Bytes extra = one;  // one byte more data than the PV announces
    extra.insert(extra.begin() + 48, 0x00);
    extra[3] = 33;
    extra = with_ed3_checksum(extra, 2);
    CHECK(decode_all(codec, extra).at(0).result.reason == DecodeReason::WrongBodyLength);
  }
  SECTION("trailing garbage shorter than a wrapper: Truncated after the good frame") {
    const Bytes datagram = concat({one, Bytes{0xde, 0xad, 0xbe, 0xef}});
    const auto frames = decode_all(codec, datagram);
    REQUIRE(frames.size() == 2);
    CHECK(frames[0].result.ok());
    CHECK(frames[1].result.reason == DecodeReason::Truncated);
  }
}
