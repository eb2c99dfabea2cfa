// Round trips through both edition codecs: every Ed 2.5 message exactly, the four Ed 3
// messages within their wire quantisation, plus the codec options and encode refusals.
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>

#include "sample_messages.hpp"
#include "vsm/codec.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"
#include "vsm/error.hpp"

using namespace vsm;
using vsm_test::all_sample_messages;

namespace {

Header sample_header(std::uint32_t instance = 0) {
  Header h;
  h.time_s = 1777443164.5;
  h.vehicle_id = 0x07000101;
  h.cucs_id = 0x0700FF01;
  h.instance_id = instance;
  return h;
}

std::uint32_t read_u32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

}  // namespace

TEST_CASE("the sample set holds one non-default message of every kind", "[vsm][codec]") {
  const auto msgs = all_sample_messages();
  REQUIRE(msgs.size() == kMessageKindCount);
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    INFO("index " << i << " " << to_string(kind_of(msgs[i])));
    CHECK(static_cast<std::size_t>(kind_of(msgs[i])) == i);
    Message fresh = msgs[i];
    std::visit([](auto& m) { m = std::decay_t<decltype(m)>{}; }, fresh);
    CHECK_FALSE(fresh == msgs[i]);
  }
}

TEST_CASE("Ed 2.5: every message round-trips bit-exactly (F4-exact values, tolerance 0)",
          "[vsm][codec][ed25]") {
  Edition25Codec codec;
  const auto msgs = all_sample_messages();
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    const MessageKind kind = kind_of(msgs[i]);
    INFO(to_string(kind));
    const Header h = sample_header(static_cast<std::uint32_t>(1000 + i));
    std::array<std::uint8_t, 600> buf{};
    const EncodeResult e = codec.encode(h, msgs[i], buf);
    INFO("encode: " << to_string(e.status) << " field " << e.field);
    REQUIRE(e.ok());
    REQUIRE(e.size == kEdition25HeaderBytes + codec.data_length(kind) + kEdition25ChecksumBytes);
    CHECK(read_u32(buf.data() + 14) == message_info(kind).edition25_type);
    CHECK(read_u32(buf.data() + 18) == codec.data_length(kind));

    Header rh;
    Message rm;
    const FrameResult r = codec.decode_frame(std::span(buf.data(), e.size), rh, rm);
    INFO("decode: " << to_string(r.reason));
    REQUIRE(r.ok());
    CHECK(r.kind == kind);
    CHECK(r.size == e.size);
    CHECK_FALSE(r.idd_version_mismatch);
    CHECK(rh.time_s == h.time_s);
    CHECK(rh.vehicle_id == h.vehicle_id);
    CHECK(rh.cucs_id == h.cucs_id);
    CHECK(rh.instance_id == h.instance_id);
    if (auto* s = std::get_if<VehicleOperatingStates>(&rm)) {
      // Flap and speed brake travel as whole degrees (I1): compare within 1e-12 rad.
      const auto& want = std::get<VehicleOperatingStates>(msgs[i]);
      CHECK(s->flap_deployment_rad == Approx(want.flap_deployment_rad).margin(1e-12));
      CHECK(s->speed_brake_rad == Approx(want.speed_brake_rad).margin(1e-12));
      s->flap_deployment_rad = want.flap_deployment_rad;
      s->speed_brake_rad = want.speed_brake_rad;
    }
    CHECK(rm == msgs[i]);
  }
  CHECK(codec.stats().decoded() == msgs.size());
  CHECK(codec.stats().dropped() == 0);
}

TEST_CASE("Ed 2.5: data lengths equal the byte counts of the spec table", "[vsm][codec][ed25]") {
  Edition25Codec codec;
  const std::pair<MessageKind, std::size_t> table[] = {
      {MessageKind::CucsAuthorisationRequest, 35}, {MessageKind::VehicleId, 99},
      {MessageKind::VsmAuthorisationResponse, 35}, {MessageKind::VehicleConfigurationCommand, 20},
      {MessageKind::LoiterConfiguration, 40}, {MessageKind::VehicleOperatingModeCommand, 17},
      {MessageKind::VehicleSteeringCommand, 74}, {MessageKind::VehicleLightsCommand, 18},
      {MessageKind::EngineCommand, 21}, {MessageKind::FlightTerminationCommand, 18},
      {MessageKind::ModePreferenceCommand, 19}, {MessageKind::VehicleConfiguration, 57},
      {MessageKind::InertialStates, 89}, {MessageKind::AirAndGroundRelativeStates, 76},
      {MessageKind::VehicleOperatingStates, 61}, {MessageKind::EngineOperatingStates, 38},
      {MessageKind::VehicleOperatingModeReport, 17}, {MessageKind::VehicleLightsState, 18},
      {MessageKind::FlightTerminationModeReport, 18}, {MessageKind::ModePreferenceReport, 19},
      {MessageKind::FromToNextWaypointStates, 116}, {MessageKind::MissionUploadCommand, 39},
      {MessageKind::PositionWaypoint, 60}, {MessageKind::LoiterWaypoint, 38},
      {MessageKind::PayloadActionWaypoint, 59}, {MessageKind::MissionUploadDownloadStatus, 18},
      {MessageKind::SubsystemStatusRequest, 20}, {MessageKind::SubsystemStatusReport, 22},
      {MessageKind::FieldConfigurationRequest, 35}, {MessageKind::FieldConfigurationCommand, 39},
      {MessageKind::MessageAcknowledgement, 40}, {MessageKind::MessageAcknowledgeConfiguration, 28},
      {MessageKind::ScheduleMessageUpdateCommand, 24}, {MessageKind::GenericInformationRequest, 32},
      // payload messages, ../shared/spec/stanag4586.md section 3.1b
      {MessageKind::PayloadSteeringCommand, 72}, {MessageKind::EoIrLaserPayloadCommand, 32},
      {MessageKind::PayloadBayCommand, 21}, {MessageKind::PayloadConfiguration, 31},
      {MessageKind::EoIrConfiguration, 59}, {MessageKind::EoIrLaserOperatingState, 77},
      {MessageKind::PayloadBayStatus, 21},
      // this VSM's own layouts, vsm/messages/vehicle_specific.hpp
      {MessageKind::StoresManagementCommand, 21}, {MessageKind::StoresManagementStatus, 47},
      {MessageKind::FollowTheLeadCommand, 44}, {MessageKind::TargetDesignationCommand, 36},
  };
  for (const auto& [kind, bytes] : table) {
    INFO(to_string(kind));
    CHECK(codec.data_length(kind) == bytes);
  }
}

TEST_CASE("Ed 2.5: [U] text widths and the #803 bearing type follow the options",
          "[vsm][codec][ed25]") {
  CodecConfig config;
  Edition25Codec defaults{config};
  CHECK(defaults.data_length(MessageKind::AvRoute) == 16 + 2 + 33 + 1);
  CHECK(defaults.data_length(MessageKind::SubsystemStatusAlert) == 16 + 1 + 4 + 1 + 1 + 4 + 80 + 1);
  config.edition25.route_id_bytes = 64;
  config.edition25.alert_text_bytes = 40;
  config.edition25.loiter_waypoint_bearing_f4 = true;
  Edition25Codec custom{config};
  CHECK(custom.data_length(MessageKind::AvRoute) == 16 + 2 + 64 + 1);
  CHECK(custom.data_length(MessageKind::SubsystemStatusAlert) == 16 + 1 + 4 + 1 + 1 + 4 + 40 + 1);
  CHECK(custom.data_length(MessageKind::LoiterWaypoint) == 34);
  // A route encoded with one width is refused (wrong length) by a codec using the other.
  const auto msgs = all_sample_messages();
  std::array<std::uint8_t, 600> buf{};
  const Message& route = msgs[static_cast<std::size_t>(MessageKind::AvRoute)];
  const EncodeResult e = custom.encode(sample_header(), route, buf);
  REQUIRE(e.ok());
  Header h;
  Message m;
  CHECK(defaults.decode_frame(std::span(buf.data(), e.size), h, m).reason ==
        DecodeReason::WrongBodyLength);
  const FrameResult ok = custom.decode_frame(std::span(buf.data(), e.size), h, m);
  REQUIRE(ok.ok());
  CHECK(m == route);
}

TEST_CASE("Ed 2.5: LOI bitmap mapping option changes the wire byte", "[vsm][codec][ed25]") {
  CucsAuthorisationRequest req;
  req.requested_loi.add(2);
  req.requested_loi.add(4);
  // Requested LOI is at data offset 16 + 4 + 4 + 2 + 2 = 28, frame offset 58.
  std::array<std::uint8_t, 128> buf{};
  CodecConfig config;
  SECTION("default: LOI n = bit n-1 (0x02 | 0x08)") {
    Edition25Codec codec{config};
    REQUIRE(codec.encode(sample_header(), req, buf).ok());
    CHECK(buf[58] == 0x0A);
  }
  SECTION("LevelMinusTwo: LOI n = bit n-2 (0x01 | 0x04)") {
    config.loi_bits = LoiBitMapping::LevelMinusTwo;
    Edition25Codec codec{config};
    const EncodeResult e = codec.encode(sample_header(), req, buf);
    REQUIRE(e.ok());
    CHECK(buf[58] == 0x05);
    Header h;
    Message m;
    REQUIRE(codec.decode_frame(std::span(buf.data(), e.size), h, m).ok());
    const auto& back = std::get<CucsAuthorisationRequest>(m);
    CHECK(back.requested_loi.has(2));
    CHECK(back.requested_loi.has(4));
    CHECK_FALSE(back.requested_loi.has(3));
  }
}

TEST_CASE("Ed 2.5: time epoch option shifts the D8 time stamp (tolerance 1e-6 s)",
          "[vsm][codec][ed25]") {
  CodecConfig config;
  config.edition25.epoch_unix_s = 946684800.0;  // 2000-01-01
  Edition25Codec codec{config};
  std::array<std::uint8_t, 128> buf{};
  const Header h = sample_header();
  const EncodeResult e = codec.encode(h, VehicleOperatingModeReport{}, buf);
  REQUIRE(e.ok());
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits = (bits << 8) | buf[30 + i];
  double wire = 0;
  std::memcpy(&wire, &bits, 8);
  CHECK(wire == Approx(h.time_s - 946684800.0).margin(1e-6));
  Header rh;
  Message rm;
  REQUIRE(codec.decode_frame(std::span(buf.data(), e.size), rh, rm).ok());
  CHECK(rh.time_s == Approx(h.time_s).margin(1e-6));
}

TEST_CASE("Ed 2.5: encode refuses what it cannot send, naming the field", "[vsm][codec][ed25]") {
  Edition25Codec codec;
  std::array<std::uint8_t, 600> buf{};
  SECTION("NaN") {
    InertialStates s = vsm_test::sample_inertial_states();
    s.pitch_rad = std::nan("");
    const EncodeResult e = codec.encode(sample_header(), s, buf);
    CHECK(e.status == EncodeStatus::NonFiniteValue);
    CHECK(std::string(e.field) == "pitch_rad");
    CHECK(e.size == 0);
  }
  SECTION("F4 overflow") {
    LoiterConfiguration l;
    l.radius_m = 1e300;
    const EncodeResult e = codec.encode(sample_header(), l, buf);
    CHECK(e.status == EncodeStatus::ValueOutOfRange);
    CHECK(std::string(e.field) == "radius_m");
  }
  SECTION("text longer than its Character(n) field") {
    AvRoute r;
    const std::string long_id(40, 'R');  // C33 holds 32 characters + NUL
    r.route_id = std::string_view(long_id);
    const EncodeResult e = codec.encode(sample_header(), r, buf);
    CHECK(e.status == EncodeStatus::TextTooLong);
    CHECK(std::string(e.field) == "route_id");
  }
  SECTION("buffer too small") {
    const EncodeResult e = codec.encode(sample_header(), InertialStates{}, std::span(buf.data(), 122));
    CHECK(e.status == EncodeStatus::BufferTooSmall);
    CHECK(codec.encode(sample_header(), InertialStates{}, std::span(buf.data(), 123)).ok());
  }
}

namespace {

// Ed 3 quantisation: half an LSB (plus a hair for float rounding) per field.
constexpr double kPi = std::numbers::pi;
constexpr double half_bam(int bytes) { return kPi / static_cast<double>(1ull << (8 * bytes - 1)) / 2 + 1e-12; }
constexpr double half(double lsb) { return lsb / 2 + 1e-12; }

template <class T>
T ed3_round_trip(Edition3Codec& codec, const T& in, Header& out_header, std::size_t* size = nullptr) {
  std::array<std::uint8_t, kMaxDatagramBytes> buf{};
  const EncodeResult e = codec.encode(sample_header(), in, buf);
  INFO("encode " << to_string(e.status) << " " << e.field);
  REQUIRE(e.ok());
  if (size) *size = e.size;
  Message m;
  const FrameResult r = codec.decode_frame(std::span(buf.data(), e.size), out_header, m);
  INFO("decode " << to_string(r.reason));
  REQUIRE(r.ok());
  REQUIRE(r.size == e.size);
  return std::get<T>(m);
}

}  // namespace

TEST_CASE("Ed 3: #4000 Inertial States round-trips within half an LSB", "[vsm][codec][ed3]") {
  Edition3Codec codec;
  const InertialStates in = vsm_test::sample_inertial_states();
  Header h;
  std::size_t size = 0;
  const InertialStates out = ed3_round_trip(codec, in, h, &size);
  CHECK(size == 16 + 3 + 5 + 4 + 4 + 3 + 1 + 6 * 2 + 3 * 2 + 3 * 2 + 2 + 2);
  CHECK(h.time_s == Approx(1777443164.5).margin(0.0005));
  CHECK(h.vehicle_id == 0x07000101);
  CHECK(h.cucs_id == 0x0700FF01);
  CHECK(out.latitude_rad == Approx(in.latitude_rad).margin(half_bam(4)));
  CHECK(out.longitude_rad == Approx(in.longitude_rad).margin(half_bam(4)));
  CHECK(out.altitude_m == Approx(in.altitude_m).margin(half(0.02)));
  CHECK(out.altitude_type == in.altitude_type);
  CHECK(out.u_speed_m_s == Approx(in.u_speed_m_s).margin(half(0.05)));
  CHECK(out.v_speed_m_s == Approx(in.v_speed_m_s).margin(half(0.05)));
  CHECK(out.w_speed_m_s == Approx(in.w_speed_m_s).margin(half(0.05)));
  CHECK(out.u_accel_m_s2 == Approx(in.u_accel_m_s2).margin(half(0.005)));
  CHECK(out.v_accel_m_s2 == Approx(in.v_accel_m_s2).margin(half(0.005)));
  CHECK(out.w_accel_m_s2 == Approx(in.w_accel_m_s2).margin(half(0.005)));
  CHECK(out.roll_rad == Approx(in.roll_rad).margin(half_bam(2)));
  CHECK(out.pitch_rad == Approx(in.pitch_rad).margin(half_bam(2)));
  CHECK(out.heading_rad == Approx(in.heading_rad).margin(half_bam(2)));
  CHECK(out.roll_rate_rad_s == Approx(in.roll_rate_rad_s).margin(half(0.005)));
  CHECK(out.pitch_rate_rad_s == Approx(in.pitch_rate_rad_s).margin(half(0.005)));
  CHECK(out.turn_rate_rad_s == Approx(in.turn_rate_rad_s).margin(half(0.005)));
  CHECK(out.magnetic_variation_rad == Approx(in.magnetic_variation_rad).margin(half_bam(2)));
  for (int f = 0; f <= static_cast<int>(InertialStates::Field::MagneticVariation); ++f) {
    CHECK(out.present.has(static_cast<InertialStates::Field>(f)));
  }
}

TEST_CASE("Ed 3: #3002 Vehicle Operating States round-trips within half an LSB",
          "[vsm][codec][ed3]") {
  Edition3Codec codec;
  const VehicleOperatingStates in = vsm_test::sample_operating_states();
  Header h;
  const VehicleOperatingStates out = ed3_round_trip(codec, in, h);
  CHECK(out.commanded_altitude_m == Approx(in.commanded_altitude_m).margin(half(0.02)));
  CHECK(out.altitude_type == in.altitude_type);
  CHECK(out.commanded_heading_rad == Approx(in.commanded_heading_rad).margin(half_bam(2)));
  CHECK(out.commanded_course_rad == Approx(in.commanded_course_rad).margin(half_bam(2)));
  CHECK(out.commanded_turn_rate_rad_s == Approx(in.commanded_turn_rate_rad_s).margin(half(0.0001)));
  CHECK(out.commanded_roll_rate_rad_s == Approx(in.commanded_roll_rate_rad_s).margin(half(0.005)));
  CHECK(out.commanded_speed_m_s == Approx(in.commanded_speed_m_s).margin(half(0.5)));
  CHECK(out.speed_type == in.speed_type);
  CHECK(out.power_level_percent == Approx(in.power_level_percent).margin(half(1.0)));
  CHECK(out.bingo_energy_percent == Approx(in.bingo_energy_percent).margin(half(0.0016)));
  CHECK(out.current_propulsion_energy_percent ==
        Approx(in.current_propulsion_energy_percent).margin(half(0.0016)));
  CHECK(out.energy_usage_rate_percent_s ==
        Approx(in.energy_usage_rate_percent_s).margin(half(0.0002)));
  CHECK(out.commanded_roll_rad == Approx(in.commanded_roll_rad).margin(half_bam(2)));
  CHECK(out.altitude_command_type == in.altitude_command_type);
  CHECK(out.heading_command_type == in.heading_command_type);
  CHECK(out.vehicle_state == in.vehicle_state);
  CHECK(out.thrust_direction_rad == Approx(in.thrust_direction_rad).margin(half_bam(2)));
  CHECK(out.thrust_percent == Approx(in.thrust_percent).margin(half(1.0)));
  using F = VehicleOperatingStates::Field;
  CHECK(out.present.has(F::Thrust));
  // Ed 2-only fields are not in #3002: not marked present, left at their defaults.
  CHECK_FALSE(out.present.has(F::FlapDeployment));
  CHECK_FALSE(out.present.has(F::LandingGear));
  CHECK(out.landing_gear_state == 0);
}

TEST_CASE("Ed 3: #3009 and #3010 round-trip within half an LSB", "[vsm][codec][ed3]") {
  Edition3Codec codec;
  Header h;
  const AirAndGroundRelativeStates a_in = vsm_test::sample_air_and_ground();
  const AirAndGroundRelativeStates a = ed3_round_trip(codec, a_in, h);
  CHECK(a.angle_of_attack_rad == Approx(a_in.angle_of_attack_rad).margin(half_bam(2)));
  CHECK(a.sideslip_rad == Approx(a_in.sideslip_rad).margin(half_bam(2)));
  CHECK(a.true_airspeed_m_s == Approx(a_in.true_airspeed_m_s).margin(half(0.05)));
  CHECK(a.indicated_airspeed_m_s == Approx(a_in.indicated_airspeed_m_s).margin(half(0.05)));
  CHECK(a.outside_air_temperature_k == Approx(a_in.outside_air_temperature_k).margin(half(0.5)));
  CHECK(a.u_wind_m_s == Approx(a_in.u_wind_m_s).margin(half(0.05)));
  CHECK(a.v_wind_m_s == Approx(a_in.v_wind_m_s).margin(half(0.05)));
  CHECK(a.altimeter_setting_pa == Approx(a_in.altimeter_setting_pa).margin(half(10.0)));
  CHECK(a.barometric_altitude_m == Approx(a_in.barometric_altitude_m).margin(half(0.02)));
  CHECK(a.barometric_altitude_rate_m_s == Approx(a_in.barometric_altitude_rate_m_s).margin(half(0.05)));
  CHECK(a.pressure_altitude_m == Approx(a_in.pressure_altitude_m).margin(half(0.02)));
  CHECK(a.agl_altitude_m == Approx(a_in.agl_altitude_m).margin(half(0.02)));
  CHECK(a.wgs84_altitude_m == Approx(a_in.wgs84_altitude_m).margin(half(0.02)));
  CHECK(a.u_ground_m_s == Approx(a_in.u_ground_m_s).margin(half(0.05)));
  CHECK(a.v_ground_m_s == Approx(a_in.v_ground_m_s).margin(half(0.05)));

  const BodyRelativeSensedStates b_in = vsm_test::sample_body_relative();
  const BodyRelativeSensedStates b = ed3_round_trip(codec, b_in, h);
  CHECK(b.x_body_accel_m_s2 == Approx(b_in.x_body_accel_m_s2).margin(half(0.005)));
  CHECK(b.y_body_accel_m_s2 == Approx(b_in.y_body_accel_m_s2).margin(half(0.005)));
  CHECK(b.z_body_accel_m_s2 == Approx(b_in.z_body_accel_m_s2).margin(half(0.005)));
  CHECK(b.roll_rate_rad_s == Approx(b_in.roll_rate_rad_s).margin(half(0.0001)));
  CHECK(b.pitch_rate_rad_s == Approx(b_in.pitch_rate_rad_s).margin(half(0.0001)));
  CHECK(b.yaw_rate_rad_s == Approx(b_in.yaw_rate_rad_s).margin(half(0.0001)));
}

TEST_CASE("Ed 3: presence vector sends only present fields, absent ones keep old values",
          "[vsm][codec][ed3]") {
  Edition3Codec codec;
  std::array<std::uint8_t, kMaxDatagramBytes> buf{};
  InertialStates partial = vsm_test::sample_inertial_states();
  partial.present = FieldSet<InertialStates::Field>::none();
  partial.present.set(InertialStates::Field::Altitude);
  partial.present.set(InertialStates::Field::Heading);
  Header h = sample_header();
  h.time_present = false;
  const EncodeResult e = codec.encode(h, partial, buf);
  REQUIRE(e.ok());
  CHECK(e.size == 16 + 3 + 3 + 2 + 2);
  // PV: altitude = field 4 (bit 3), heading = field 14 (bit 13), no time stamp.
  CHECK(buf[16] == 0x00);
  CHECK(buf[17] == 0x20);
  CHECK(buf[18] == 0x08);

  Header rh;
  rh.time_s = 42.0;
  InertialStates previous;
  previous.latitude_rad = 0.7;
  Message m = previous;
  REQUIRE(codec.decode_frame(std::span(buf.data(), e.size), rh, m).ok());
  const auto& got = std::get<InertialStates>(m);
  CHECK_FALSE(rh.time_present);
  CHECK(rh.time_s == 42.0);
  CHECK(got.latitude_rad == 0.7);  // absent: kept
  CHECK(got.altitude_m == Approx(partial.altitude_m).margin(half(0.02)));
  CHECK(got.heading_rad == Approx(partial.heading_rad).margin(half_bam(2)));
  CHECK(got.present.has(InertialStates::Field::Altitude));
  CHECK_FALSE(got.present.has(InertialStates::Field::Latitude));
}

TEST_CASE("Ed 3: checksum width, ack bit and IDD follow the options", "[vsm][codec][ed3]") {
  std::array<std::uint8_t, kMaxDatagramBytes> buf{};
  CodecConfig config;
  Header h = sample_header();
  for (std::uint8_t cs : {std::uint8_t{0}, std::uint8_t{2}, std::uint8_t{4}}) {
    config.edition3.checksum_bytes = cs;
    Edition3Codec codec{config};
    h.ack_requested = cs == 4;
    const EncodeResult e = codec.encode(h, BodyRelativeSensedStates{}, buf);
    REQUIRE(e.ok());
    CHECK(e.size == std::size_t{16 + 1 + 5 + 12} + cs);
    const std::uint32_t props = (std::uint32_t{buf[14]} << 8) | buf[15];
    CHECK(props == ((cs == 4 ? 0x8000u : 0u) | 0x1E00u | (cs == 2 ? 0x40u : cs == 4 ? 0x80u : 0u)));
    Header rh;
    Message m;
    const FrameResult r = codec.decode_frame(std::span(buf.data(), e.size), rh, m);
    REQUIRE(r.ok());
    CHECK(rh.ack_requested == (cs == 4));
  }
}

TEST_CASE("Ed 3: BAM wraps, scaled integers refuse out-of-range values", "[vsm][codec][ed3]") {
  Edition3Codec codec;
  std::array<std::uint8_t, kMaxDatagramBytes> buf{};
  Header h;
  SECTION("heading 3.5 rad comes back as 3.5 - 2 pi (BAM2, half LSB)") {
    InertialStates s;
    s.heading_rad = 3.5;
    const InertialStates out = ed3_round_trip(codec, s, h);
    CHECK(out.heading_rad == Approx(3.5 - 2 * kPi).margin(half_bam(2)));
  }
  SECTION("altitude beyond I3 * 0.02 m (167772 m)") {
    InertialStates s;
    s.altitude_m = 200000.0;
    const EncodeResult e = codec.encode(sample_header(), s, buf);
    CHECK(e.status == EncodeStatus::ValueOutOfRange);
    CHECK(std::string(e.field) == "altitude_m");
  }
  SECTION("negative unsigned airspeed") {
    AirAndGroundRelativeStates a;
    a.true_airspeed_m_s = -1.0;
    const EncodeResult e = codec.encode(sample_header(), a, buf);
    CHECK(e.status == EncodeStatus::ValueOutOfRange);
    CHECK(std::string(e.field) == "true_airspeed_m_s");
  }
  SECTION("time before the 2000 epoch") {
    Header early = sample_header();
    early.time_s = 900000000.0;
    CHECK(codec.encode(early, InertialStates{}, buf).status == EncodeStatus::ValueOutOfRange);
  }
  SECTION("messages without a public Ed 3 table") {
    const EncodeResult e = codec.encode(sample_header(), VehicleSteeringCommand{}, buf);
    CHECK(e.status == EncodeStatus::NotInEdition);
    CHECK(std::string(e.field) == "VehicleSteeringCommand");
  }
}

TEST_CASE("factory and configuration validation", "[vsm][codec]") {
  CHECK(make_codec(Edition::Edition25)->edition() == Edition::Edition25);
  CHECK(make_codec(Edition::Edition3)->edition() == Edition::Edition3);
  CodecConfig bad;
  bad.edition3.checksum_bytes = 3;
  std::string error;
  CHECK_FALSE(bad.is_valid(&error));
  CHECK_THAT(error, Catch::Contains("edition3.checksum_bytes = 3"));
  REQUIRE_THROWS_AS(make_codec(Edition::Edition3, bad), Error);
  REQUIRE_THROWS_WITH(make_codec(Edition::Edition25, bad), Catch::Contains("checksum_bytes"));
  CodecConfig narrow;
  narrow.edition25.help_text_bytes = 1;
  REQUIRE_THROWS_WITH(Edition25Codec{narrow}, Catch::Contains("edition25.help_text_bytes = 1"));
  CodecConfig shift;
  shift.edition3.checksum_code_shift = 7;
  REQUIRE_THROWS_WITH(Edition3Codec{shift}, Catch::Contains("checksum_code_shift"));
}

TEST_CASE("message table and enum names", "[vsm][codec]") {
  CHECK(message_info(MessageKind::InertialStates).edition25_type == 101);
  CHECK(message_info(MessageKind::InertialStates).edition3_type == 4000);
  CHECK(message_info(MessageKind::VehicleOperatingStates).edition3_type == 3002);
  CHECK(kind_from_edition25_type(1303) == MessageKind::FieldConfigurationCommand);
  CHECK(kind_from_edition3_type(3010) == MessageKind::BodyRelativeSensedStates);
  CHECK_FALSE(kind_from_edition25_type(47).has_value());
  CHECK(std::string(to_string(MessageKind::PositionWaypoint)) == "PositionWaypoint");
  CHECK(std::string(to_string(FlightPathControlMode::Loiter)) == "Loiter");
  CHECK(std::string(to_string(static_cast<FlightPathControlMode>(13))) == "unnamed");
  CHECK(std::string(to_string(DecodeReason::BadChecksum)) == "BadChecksum");
  for (std::size_t i = 0; i < kDecodeReasonCount; ++i) {
    CHECK(std::string(to_string(static_cast<DecodeReason>(i))) != "unnamed");
  }
}

TEST_CASE("Ed 3: the 2-byte checksum is the byte sum of every byte before it, the last one "
          "included (hand-computed frame)", "[vsm][codec][ed3]") {
  // Our own vector, worked out by hand from the Ed 3 frame layout: #4000 with altitude 1500 m
  // (raw 75000 = 01 24 F8 at 0.02 m) and heading 1.0 rad (raw round(32768 / pi) = 10430 = 28 BE).
  const std::array<std::uint8_t, 26> expected{
      0xFF, 0xFF, 0x00, 0x08,              // sequence, length (PV 3 + altitude 3 + heading 2)
      0x07, 0x00, 0x01, 0x01,              // source: vehicle 0x07000101
      0x07, 0x00, 0xFF, 0x01,              // destination: CUCS 0x0700FF01
      0x0F, 0xA0, 0x1E, 0x40,              // type 4000, properties: IDD 30, 2-byte checksum
      0x00, 0x20, 0x08,                    // presence vector: fields 4 and 14
      0x01, 0x24, 0xF8, 0x28, 0xBE,        // altitude, heading
      0x06, 0x4E};                         // checksum: 1614 = 0x064E (1424 without the last byte)
  Edition3Codec codec;
  InertialStates s;
  s.present = FieldSet<InertialStates::Field>::none();
  s.present.set(InertialStates::Field::Altitude);
  s.present.set(InertialStates::Field::Heading);
  s.altitude_m = 1500.0;
  s.heading_rad = 1.0;
  Header h = sample_header();
  h.time_present = false;
  std::array<std::uint8_t, kMaxDatagramBytes> buf{};
  const EncodeResult e = codec.encode(h, s, buf);
  REQUIRE(e.ok());
  REQUIRE(e.size == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("byte " << i);
    CHECK(buf[i] == expected[i]);
  }
  Header rh;
  Message m;
  REQUIRE(codec.decode_frame(std::span(expected.data(), expected.size()), rh, m).ok());
  CHECK(std::get<InertialStates>(m).heading_rad == Approx(1.0).margin(half_bam(2)));
  // Any change of the last checksummed byte (the heading's low byte) must be refused.
  for (const std::uint8_t last : {std::uint8_t{0xBF}, std::uint8_t{0x00}, std::uint8_t{0xBE ^ 0x80}}) {
    std::array<std::uint8_t, 26> bad = expected;
    bad[23] = last;
    Message bm;
    Header bh;
    INFO("last checksummed byte 0x" << std::hex << int{last});
    CHECK(codec.decode_frame(std::span(bad.data(), bad.size()), bh, bm).reason ==
          DecodeReason::BadChecksum);
  }
}
