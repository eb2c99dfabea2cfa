// Ed 2.5 payload messages (#200, #201, #206, #300, #301, #302, #308): golden frames whose bytes
// the test writes by hand, field by field, from the table of ../shared/spec/stanag4586.md
// section 3.1b (tests/vsm/wire_bytes.hpp; no libvsm code builds them), the [U] options (#200
// altitude F4, #301 type width, enumeration code tables) and bad input.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsm/codec.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/error.hpp"
#include "wire_bytes.hpp"

using namespace vsm;
using vsm_test::ed25_frame;
using vsm_test::WireBytes;

namespace {

constexpr double kT = 1777443164.5;  // exact in D8
constexpr std::uint32_t kVehicle = 0x07000101;
constexpr std::uint32_t kCucs = 0x0700FF01;

Header header(std::uint32_t instance = 7) {
  Header h;
  h.time_s = kT;
  h.vehicle_id = kVehicle;
  h.cucs_id = kCucs;
  h.instance_id = instance;
  return h;
}

std::vector<std::uint8_t> encode(const Codec& c, const Message& m, std::uint32_t instance = 7) {
  std::array<std::uint8_t, 640> buf{};
  const EncodeResult r = c.encode(header(instance), m, buf);
  INFO("encode " << to_string(r.status) << " " << r.field);
  REQUIRE(r.ok());
  return {buf.begin(), buf.begin() + static_cast<long>(r.size)};
}

// Decodes one frame; returns the reason and leaves the message in out.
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

TEST_CASE("Ed 2.5 payload golden frames: bytes written by hand from the 3.1b table equal the "
          "codec's, and decode back to the values", "[vsm][codec][ed25][payload][golden]") {
  Edition25Codec codec;

  SECTION("#200 Payload Steering Command, 72 bytes of data (Altitude D8)") {
    PayloadSteeringCommand m;
    m.station.add(2);
    m.centreline_azimuth_rad = 0.5;
    m.centreline_elevation_rad = -0.25;
    m.zoom = ZoomCommand::UseFov;
    m.horizontal_fov_rad = 0.125;
    m.vertical_fov_rad = 0.0625;
    m.horizontal_slew_rate_rad_s = 0.75;
    m.vertical_slew_rate_rad_s = -0.375;
    m.latitude_rad = 0.8213;
    m.longitude_rad = 0.1357;
    m.altitude_m = 432.125;
    m.altitude_type = AltitudeType::Wgs84;
    m.focus = 9;
    m.focus_type = FocusType::Manual;
    WireBytes b = body();
    b.u4(0x00000002).f4(0.5f).f4(-0.25f).u1(0).f4(0.125f).f4(0.0625f).f4(0.75f).f4(-0.375f)
        .d8(0.8213).d8(0.1357).d8(432.125).u1(3).u1(9).u1(1);
    REQUIRE(b.v.size() == 72);
    const auto golden = ed25_frame(200, 7, b);
    CHECK(encode(codec, m) == golden);
    Message r;
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<PayloadSteeringCommand>(r) == m);
  }
  SECTION("#201 EO/IR/Laser Payload Command, 32 bytes") {
    EoIrLaserPayloadCommand m;
    m.station.add(1);
    m.station.add(3);
    m.addressed_sensor = kSensorEo | kSensorLaser;
    m.system_operating_mode = PayloadOperatingMode::Active;
    m.eo_sensor_mode = EoCameraMode::BlackWhite;
    m.ir_polarity = IrPolarity::BlackHot;
    m.image_output = ImageOutput::Both;
    m.pointing_mode = PayloadPointingMode::LatLongSlaved;
    m.fire_laser = 1;
    m.laser_pulse_select = 1;
    m.laser_designator_code = 1688;
    m.initiate_laser_designator = 1;
    m.preplanned_mode = 0;
    WireBytes b = body();
    b.u4(0x00000005).u1(0x05).u1(5).u1(0).u1(0).u1(3).u1(4).u1(1).u1(1).u2(1688).u1(1).u1(0);
    REQUIRE(b.v.size() == 32);
    const auto golden = ed25_frame(201, 7, b);
    CHECK(encode(codec, m) == golden);
    Message r;
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<EoIrLaserPayloadCommand>(r) == m);
  }
  SECTION("#206 Payload Bay Command and #308 Payload Bay Status, 21 bytes each") {
    PayloadBayCommand c;
    c.station.add(4);
    c.doors = PayloadBayDoor::Open;
    WireBytes b = body();
    b.u4(0x00000008).u1(1);
    REQUIRE(b.v.size() == 21);
    CHECK(encode(codec, c) == ed25_frame(206, 7, b));
    PayloadBayStatus s;
    s.station.add(4);
    s.door_status = PayloadBayDoor::Open;
    CHECK(encode(codec, s) == ed25_frame(308, 7, b));
    Message r;
    REQUIRE(decode(codec, ed25_frame(308, 7, b), r) == DecodeReason::Ok);
    CHECK(std::get<PayloadBayStatus>(r) == s);
  }
  SECTION("#300 Payload Configuration, 31 bytes") {
    PayloadConfiguration m;
    m.vsm_id = 0x07000001;
    m.stations_available = StationSet::from_bits(0x3);
    m.station = StationSet::from_bits(0x2);
    m.payload_type = PayloadType::Dispensable;
    m.station_door = StationDoor::Yes;
    m.number_of_recording_devices = 1;
    WireBytes b = body();
    b.u4(0x07000001).u4(0x3).u4(0x2).u1(7).u1(1).u1(1);
    REQUIRE(b.v.size() == 31);
    const auto golden = ed25_frame(300, 7, b);
    CHECK(encode(codec, m) == golden);
    Message r;
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<PayloadConfiguration>(r) == m);
  }
  SECTION("#301 EO/IR Configuration State, 59 bytes (EO/IR Type C14, image sizes I2)") {
    EoIrConfiguration m;
    m.station.add(1);
    m.eo_ir_type = "TURRET-9";
    m.eo_ir_type_revision = 3;
    m.eo_vertical_pixels = 1080;
    m.eo_horizontal_pixels = 1920;
    m.ir_vertical_pixels = 512;
    m.ir_horizontal_pixels = 640;
    m.field_of_regard_elevation_min_rad = -1.5;
    m.field_of_regard_elevation_max_rad = 0.25;
    m.field_of_regard_azimuth_min_rad = -3.0;
    m.field_of_regard_azimuth_max_rad = 3.0;
    WireBytes b = body();
    b.u4(1).text("TURRET-9", 14).u1(3).u2(1080).u2(1920).u2(512).u2(640).f4(-1.5f).f4(0.25f)
        .f4(-3.0f).f4(3.0f);
    REQUIRE(b.v.size() == 59);
    const auto golden = ed25_frame(301, 7, b);
    CHECK(encode(codec, m) == golden);
    Message r;
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<EoIrConfiguration>(r) == m);
  }
  SECTION("#302 EO/IR/Laser Operating State, 77 bytes (Image Position, Reported Range)") {
    EoIrLaserOperatingState m;
    m.station.add(1);
    m.addressed_sensor = kSensorEo | kSensorIr;
    m.system_operating_mode = PayloadOperatingMode::Active;
    m.eo_camera_status = EoCameraMode::Colour;
    m.ir_polarity_status = IrPolarity::WhiteHot;
    m.image_output_state = ImageOutput::Eo;
    m.centreline_elevation_rad = -0.5;
    m.vertical_fov_rad = 0.046875;
    m.centreline_azimuth_rad = 1.25;
    m.horizontal_fov_rad = 0.0625;
    m.sensor_rotation_rad = 0.0;
    m.image_position_valid = true;
    m.image_latitude_rad = 0.82131;
    m.image_longitude_rad = 0.13571;
    m.image_altitude_m = 312.5;
    m.pointing_mode_state = PayloadPointingMode::LatLongSlaved;
    m.preplanned_mode = 0;
    m.reported_range_m = 1024.75;
    m.laser_status = 1;
    m.laser_pulse_selected = 0;
    m.laser_designator_code = 1111;
    m.laser_designator_status = 0;
    WireBytes b = body();
    b.u4(1).u1(0x03).u1(5).u1(1).u1(1).u1(1).f4(-0.5f).f4(0.046875f).f4(1.25f).f4(0.0625f)
        .f4(0.0f).u1(1).d8(0.82131).d8(0.13571).f4(312.5f).u1(4).u1(0).f4(1024.75f).u1(1).u1(0)
        .u2(1111).u1(0);
    REQUIRE(b.v.size() == 77);
    const auto golden = ed25_frame(302, 7, b);
    CHECK(encode(codec, m) == golden);
    Message r;
    REQUIRE(decode(codec, golden, r) == DecodeReason::Ok);
    CHECK(std::get<EoIrLaserOperatingState>(r) == m);
  }
  CHECK(codec.stats().dropped() == 0);
}

TEST_CASE("Ed 2.5 payload [U] options: #200 altitude F4, #301 type width, enumeration codes",
          "[vsm][codec][ed25][payload]") {
  CodecConfig config;
  SECTION("#200 Altitude as F4 makes 68 bytes; a D8 frame is then WrongBodyLength") {
    config.edition25.payload_steering_altitude_f4 = true;
    Edition25Codec f4{config};
    CHECK(f4.data_length(MessageKind::PayloadSteeringCommand) == 68);
    PayloadSteeringCommand m;
    m.station.add(1);
    m.altitude_m = 250.5;
    m.zoom = ZoomCommand::ZoomOut;
    WireBytes b = body();
    b.u4(1).f4(0).f4(0).u1(3).f4(0).f4(0).f4(0).f4(0).d8(0).d8(0).f4(250.5f).u1(3).u1(0).u1(0);
    REQUIRE(b.v.size() == 68);
    CHECK(encode(f4, m) == ed25_frame(200, 7, b));
    Edition25Codec d8;  // default: D8
    Message r;
    CHECK(decode(d8, ed25_frame(200, 7, b), r) == DecodeReason::WrongBodyLength);
    CHECK(d8.stats().count(DecodeReason::WrongBodyLength) == 1);
    CHECK(decode(f4, ed25_frame(200, 7, b), r) == DecodeReason::Ok);
    CHECK(std::get<PayloadSteeringCommand>(r).altitude_m == 250.5);
  }
  SECTION("#301 EO/IR Type C20") {
    config.edition25.eo_ir_type_bytes = 20;
    Edition25Codec c{config};
    CHECK(c.data_length(MessageKind::EoIrConfiguration) == 65);
    EoIrConfiguration m;
    m.eo_ir_type = "A-VERY-LONG-NAME-19";  // 19 characters + NUL
    const auto bytes = encode(c, m);
    Message r;
    REQUIRE(decode(c, bytes, r) == DecodeReason::Ok);
    CHECK(std::get<EoIrConfiguration>(r).eo_ir_type.view() == "A-VERY-LONG-NAME-19");
    Edition25Codec narrow;  // C14 cannot carry it
    std::array<std::uint8_t, 640> buf{};
    const EncodeResult e = narrow.encode(header(), m, buf);
    CHECK(e.status == EncodeStatus::TextTooLong);
    CHECK(std::string(e.field) == "eo_ir_type");
  }
  SECTION("a remapped code table changes the wire byte both ways") {
    // A peer that counts System Operating Mode from 1 (stow = 1 ... calibrate = 7).
    config.edition25.payload_codes.operating_mode = {1, 2, 3, 4, 5, 6, 7};
    Edition25Codec c{config};
    EoIrLaserPayloadCommand m;
    m.station.add(1);
    m.system_operating_mode = PayloadOperatingMode::Active;  // 5 -> wire 6
    const auto bytes = encode(c, m);
    CHECK(bytes[30 + 16 + 4 + 1] == 6);
    Message r;
    REQUIRE(decode(c, bytes, r) == DecodeReason::Ok);
    CHECK(std::get<EoIrLaserPayloadCommand>(r).system_operating_mode == PayloadOperatingMode::Active);
    // Wire 0 is in no entry and is the value of a named enumerator: unnamed (255).
    WireBytes b = body();
    b.u4(1).u1(0).u1(0).u1(0).u1(0).u1(0).u1(0).u1(0).u1(0).u2(0).u1(0).u1(0);
    REQUIRE(decode(c, ed25_frame(201, 8, b), r) == DecodeReason::Ok);
    CHECK(static_cast<int>(std::get<EoIrLaserPayloadCommand>(r).system_operating_mode) == 255);
    CHECK(std::string(to_string(std::get<EoIrLaserPayloadCommand>(r).system_operating_mode)) == "unnamed");
  }
  SECTION("VSM-specific Payload Type codes (51..255) pass through unnamed") {
    Edition25Codec c;
    WireBytes b = body();
    b.u4(1).u4(1).u4(1).u1(77).u1(0).u1(0);
    Message r;
    REQUIRE(decode(c, ed25_frame(300, 7, b), r) == DecodeReason::Ok);
    CHECK(static_cast<int>(std::get<PayloadConfiguration>(r).payload_type) == 77);
    CHECK(encode(c, r) == ed25_frame(300, 7, b));
  }
  SECTION("invalid options are refused naming them") {
    config.edition25.payload_codes.zoom = {0, 1, 1, 3};
    std::string why;
    CHECK_FALSE(config.is_valid(&why));
    CHECK(why.find("payload_codes.zoom") != std::string::npos);
    CHECK_THROWS_AS(Edition25Codec{config}, vsm::Error);
    config = CodecConfig{};
    config.edition25.eo_ir_type_bytes = 1;
    CHECK_FALSE(config.is_valid(&why));
    CHECK(why.find("eo_ir_type_bytes") != std::string::npos);
    config.edition25.eo_ir_type_bytes = 33;
    CHECK_FALSE(config.is_valid(nullptr));
  }
}

TEST_CASE("Ed 2.5 payload bad input: wrong lengths and non-finite values are dropped and counted",
          "[vsm][codec][ed25][payload]") {
  Edition25Codec codec;
  Message r = VehicleLightsState{};  // must stay as it is after every drop
  const Message before = r;
  for (std::uint32_t type : {200u, 201u, 206u, 300u, 301u, 302u, 308u}) {
    INFO("type " << type);
    const std::size_t want = codec.data_length(*kind_from_edition25_type(type));
    for (std::size_t n : {want - 1, want + 1, std::size_t{16}}) {
      WireBytes b = body();
      while (b.v.size() < n) b.u1(0);
      b.v.resize(n);
      CHECK(decode(codec, ed25_frame(type, 1, b), r) == DecodeReason::WrongBodyLength);
    }
  }
  CHECK(codec.stats().count(DecodeReason::WrongBodyLength) == 21);
  WireBytes b = body();
  b.u4(1).u1(0).u1(5).u1(1).u1(1).u1(1).f4(std::numeric_limits<float>::quiet_NaN()).f4(0).f4(0)
      .f4(0).f4(0).u1(1).d8(0).d8(0).f4(0).u1(4).u1(0).f4(0).u1(0).u1(0).u2(0).u1(0);
  CHECK(decode(codec, ed25_frame(302, 1, b), r) == DecodeReason::NonFiniteValue);
  CHECK(codec.stats().count(DecodeReason::NonFiniteValue) == 1);
  CHECK(r == before);
  CHECK(codec.stats().decoded() == 0);
}
