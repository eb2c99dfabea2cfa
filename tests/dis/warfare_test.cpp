// Fire and Detonation PDUs: golden bytes written by hand from IEEE 1278.1-2012's field layout (not
// produced by our encoder), round trips, refused datagrams, and Wireshark's own DIS dissector
// (through tshark: every field decoded as written, no malformed packet; skipped without tshark,
// failed under CI=true).
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dis/warfare.hpp"
#include "test_paths.hpp"

namespace {

dis::MunitionDescriptor golden_descriptor() {
  dis::MunitionDescriptor d;
  d.munition = {2, 9, 225, 1, 2, 3, 4};
  d.warhead = 5000;
  d.fuse = 1000;
  d.quantity = 1;
  d.rate = 0;
  return d;
}

dis::FirePdu golden_fire() {
  dis::FirePdu p;
  p.header.exercise_id = 3;
  p.header.timestamp = 0x12345679u;
  p.firing_entity = {0x0102, 0x0304, 0x0506};
  p.target_entity = dis::kNoEntity;
  p.munition_entity = {0x0102, 0x0304, 0x0700};
  p.event = {0x0102, 0x0304, 0x0009};
  p.fire_mission_index = 0x0A0B0C0Du;
  p.location_m = {1.0, -2.0, 0.5};
  p.descriptor = golden_descriptor();
  p.velocity_m_s = {1.0F, -2.0F, 0.5F};
  p.range_m = 2.0F;
  return p;
}

// Fire PDU by hand: header, firing/target/munition entity IDs, event ID, fire mission index,
// location (float64), descriptor (type, warhead, fuse, quantity, rate), velocity (float32), range.
const std::vector<std::uint8_t> kGoldenFire = {
    0x07, 0x03, 0x02, 0x02, 0x12, 0x34, 0x56, 0x79, 0x00, 0x60, 0x00, 0x00,  // header, 96 bytes
    0x01, 0x02, 0x03, 0x04, 0x05, 0x06,                                      // firing entity
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00,                                      // target: none
    0x01, 0x02, 0x03, 0x04, 0x07, 0x00,                                      // munition entity
    0x01, 0x02, 0x03, 0x04, 0x00, 0x09,                                      // event ID
    0x0A, 0x0B, 0x0C, 0x0D,                                                  // fire mission index
    0x3F, 0xF0, 0, 0, 0, 0, 0, 0, 0xC0, 0x00, 0, 0, 0, 0, 0, 0,              // location x, y
    0x3F, 0xE0, 0, 0, 0, 0, 0, 0,                                            // location z
    0x02, 0x09, 0x00, 0xE1, 0x01, 0x02, 0x03, 0x04,                          // munition type
    0x13, 0x88, 0x03, 0xE8, 0x00, 0x01, 0x00, 0x00,                          // warhead fuse qty rate
    0x3F, 0x80, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00,  // velocity
    0x40, 0x00, 0x00, 0x00};                                                 // range

dis::DetonationPdu golden_detonation() {
  dis::DetonationPdu p;
  p.header.exercise_id = 3;
  p.header.timestamp = 0x12345679u;
  p.firing_entity = {0x0102, 0x0304, 0x0506};
  p.munition_entity = {0x0102, 0x0304, 0x0700};
  p.event = {0x0102, 0x0304, 0x0009};
  p.velocity_m_s = {0.5F, 0.0F, -2.0F};
  p.location_m = {0.5, 1.0, -2.0};
  p.descriptor = golden_descriptor();
  p.location_in_entity_m = {0.0F, 0.0F, 1.0F};
  p.result = dis::DetonationResult::GroundImpact;
  return p;
}

// Detonation PDU by hand: header, firing/target/exploding entity IDs, event ID, velocity
// (float32), location (float64), descriptor, location in entity coordinates, result, record
// count, padding.
const std::vector<std::uint8_t> kGoldenDetonation = {
    0x07, 0x03, 0x03, 0x02, 0x12, 0x34, 0x56, 0x79, 0x00, 0x68, 0x00, 0x00,  // header, 104 bytes
    0x01, 0x02, 0x03, 0x04, 0x05, 0x06,                                      // firing entity
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00,                                      // target: none
    0x01, 0x02, 0x03, 0x04, 0x07, 0x00,                                      // exploding entity
    0x01, 0x02, 0x03, 0x04, 0x00, 0x09,                                      // event ID
    0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00,  // velocity
    0x3F, 0xE0, 0, 0, 0, 0, 0, 0, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0,              // location x, y
    0xC0, 0x00, 0, 0, 0, 0, 0, 0,                                            // location z
    0x02, 0x09, 0x00, 0xE1, 0x01, 0x02, 0x03, 0x04,                          // munition type
    0x13, 0x88, 0x03, 0xE8, 0x00, 0x01, 0x00, 0x00,                          // warhead fuse qty rate
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x3F, 0x80, 0x00, 0x00,  // in entity coords
    0x03, 0x00, 0x00, 0x00};                                                 // result, count, pad

void put16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
void put32le(std::ofstream& f, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.put(static_cast<char>((v >> (8 * i)) & 0xFF));
}

/// A pcap file (Ethernet) of one UDP datagram per payload, 10.0.0.1 -> 10.0.0.2:3000.
void write_pcap(const std::string& path, const std::vector<std::vector<std::uint8_t>>& payloads) {
  std::ofstream f(path, std::ios::binary);
  put32le(f, 0xa1b2c3d4u);
  f.put(2); f.put(0); f.put(4); f.put(0);
  put32le(f, 0); put32le(f, 0); put32le(f, 65535); put32le(f, 1);
  std::uint32_t sec = 1000;
  for (const auto& pl : payloads) {
    std::vector<std::uint8_t> fr = {0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 6, 0x08, 0x00};
    const std::size_t ip0 = fr.size();
    fr.insert(fr.end(), {0x45, 0x00});
    put16(fr, static_cast<std::uint16_t>(20 + 8 + pl.size()));
    fr.insert(fr.end(), {0x00, 0x01, 0x00, 0x00, 64, 17, 0x00, 0x00, 10, 0, 0, 1, 10, 0, 0, 2});
    std::uint32_t sum = 0;
    for (std::size_t i = ip0; i < ip0 + 20; i += 2) sum += (fr[i] << 8) | fr[i + 1];
    while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
    const auto ck = static_cast<std::uint16_t>(~sum);
    fr[ip0 + 10] = static_cast<std::uint8_t>(ck >> 8);
    fr[ip0 + 11] = static_cast<std::uint8_t>(ck);
    put16(fr, 40000);
    put16(fr, 3000);
    put16(fr, static_cast<std::uint16_t>(8 + pl.size()));
    put16(fr, 0);
    fr.insert(fr.end(), pl.begin(), pl.end());
    put32le(f, sec++); put32le(f, 0);
    put32le(f, static_cast<std::uint32_t>(fr.size())); put32le(f, static_cast<std::uint32_t>(fr.size()));
    f.write(reinterpret_cast<const char*>(fr.data()), static_cast<std::streamsize>(fr.size()));
  }
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) out += buf.data();
  pclose(p);
  return out;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

/// tshark's fields of the only packet of `pcap` (first occurrence of each, '|' separated).
std::vector<std::string> tshark_fields(const std::string& pcap, const std::vector<std::string>& fields,
                                       const std::string& filter) {
  std::string cmd = "tshark -r '" + pcap + "' -d udp.port==3000,dis -Y '" + filter +
                    "' -T fields -E separator='|' -E occurrence=f";
  for (const auto& f : fields) cmd += " -e " + f;
  const std::string out = run(cmd + " 2>/dev/null");
  INFO(cmd << "\n" << out);
  std::vector<std::string> lines = split(out, '\n');
  std::erase_if(lines, [](const std::string& l) { return l.find('|') == std::string::npos; });
  REQUIRE(lines.size() == 1);
  return split(lines[0], '|');
}

}  // namespace

TEST_CASE("DIS Fire and Detonation PDUs encode to the standard's layout byte for byte", "[dis]") {
  CHECK(dis::encode(golden_fire()) == kGoldenFire);
  CHECK(dis::encode(golden_detonation()) == kGoldenDetonation);
  CHECK(kGoldenFire.size() == dis::kFirePduBytes);
  CHECK(kGoldenDetonation.size() == dis::kDetonationPduBytes);
}

TEST_CASE("DIS Fire and Detonation PDUs decode the golden bytes and round trip", "[dis]") {
  const auto f = dis::decode_fire(kGoldenFire);
  REQUIRE(f);
  dis::FirePdu want = golden_fire();
  want.header.length_bytes = 96;
  CHECK(*f == want);
  const auto d = dis::decode_detonation(kGoldenDetonation);
  REQUIRE(d);
  dis::DetonationPdu wd = golden_detonation();
  wd.header.length_bytes = 104;
  CHECK(*d == wd);
  // with two variable parameter records
  wd.variable_parameters.push_back({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
  wd.variable_parameters.push_back({});
  const auto bytes = dis::encode(wd);
  CHECK(bytes.size() == 136);
  CHECK(bytes[101] == 2);
  const auto d2 = dis::decode_detonation(bytes);
  REQUIRE(d2);
  wd.header.length_bytes = 136;
  CHECK(*d2 == wd);
  CHECK(dis::pdu_type_of(kGoldenFire) == dis::kPduTypeFire);
  CHECK(dis::pdu_type_of(kGoldenDetonation) == dis::kPduTypeDetonation);
  CHECK(dis::pdu_type_of(std::span<const std::uint8_t>(kGoldenFire.data(), 11)) == 0);
}

TEST_CASE("DIS Fire and Detonation decoders refuse bad datagrams with the reason", "[dis]") {
  dis::DecodeError err{};
  CHECK_FALSE(dis::decode_fire(std::span<const std::uint8_t>(kGoldenFire.data(), 95), &err));
  CHECK(err == dis::DecodeError::Short);
  CHECK_FALSE(dis::decode_detonation(kGoldenFire, &err));
  CHECK(err == dis::DecodeError::WrongPduType);
  CHECK_FALSE(dis::decode_fire(kGoldenDetonation, &err));
  CHECK(err == dis::DecodeError::WrongPduType);
  auto v6 = kGoldenFire;
  v6[0] = 6;
  CHECK_FALSE(dis::decode_fire(v6, &err));
  CHECK(err == dis::DecodeError::WrongVersion);
  auto counted = kGoldenDetonation;
  counted[101] = 1;  // one record announced, none there
  CHECK_FALSE(dis::decode_detonation(counted, &err));
  CHECK(err == dis::DecodeError::BadLength);
  auto longer = kGoldenFire;
  longer[9] = 100;  // length field 100, datagram 96
  CHECK_FALSE(dis::decode_fire(longer, &err));
  CHECK(err == dis::DecodeError::Short);
  dis::FirePdu nan = golden_fire();
  nan.range_m = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(dis::decode_fire(dis::encode(nan), &err));
  CHECK(err == dis::DecodeError::NotFinite);
  dis::DetonationPdu inf = golden_detonation();
  inf.location_m.y = std::numeric_limits<double>::infinity();
  CHECK_FALSE(dis::decode_detonation(dis::encode(inf), &err));
  CHECK(err == dis::DecodeError::NotFinite);
}

TEST_CASE("DIS: tshark's DIS dissector decodes our Fire and Detonation PDUs field by field",
          "[dis][tshark]") {
  if (std::system("tshark -v > /dev/null 2>&1") != 0)
    AVSIM_SKIP_TEST("tshark not installed (Debian package tshark)");
  test_paths::ScratchDir dir("dis_tshark_warfare");
  const std::string pcap = (dir.path / "fd.pcap").string();
  dis::FirePdu fire = golden_fire();
  fire.location_m = {4194304.5, 623472.25, 4750000.125};
  fire.velocity_m_s = {12.5F, -3.25F, 0.75F};
  fire.range_m = 850.0F;
  dis::DetonationPdu det = golden_detonation();
  det.location_m = {4194404.5, 623473.25, 4749990.125};
  det.velocity_m_s = {1.5F, -2.5F, -30.0F};
  det.location_in_entity_m = {0.25F, -0.5F, 1.0F};
  write_pcap(pcap, {dis::encode(fire), dis::encode(det)});

  const std::vector<std::string> common = {
      "dis.proto_ver", "dis.exer_id", "dis.pdu_type", "dis.proto_fam", "dis.pdu_length",
      "dis.entity_id_site", "dis.entity_id_application", "dis.entity_id_entity", "dis.site",
      "dis.application", "dis.event_number", "dis.entityKind", "dis.entityDomain", "dis.country",
      "dis.category", "dis.subcategory", "dis.specific", "dis.extra", "dis.warhead", "dis.fuse",
      "dis.quality", "dis.rate", "dis.linear_velocity.x", "dis.linear_velocity.y",
      "dis.linear_velocity.z"};
  auto check_common = [](const std::vector<std::string>& v, int type, int length) {
    auto num = [&](std::size_t k) { return std::stod(v.at(k)); };
    CHECK(num(0) == 7);
    CHECK(num(1) == 3);
    CHECK(num(2) == type);
    CHECK(num(3) == 2);
    CHECK(num(4) == length);
    CHECK(num(5) == 0x0102);  // the firing entity (first of the three IDs)
    CHECK(num(6) == 0x0304);
    CHECK(num(7) == 0x0506);
    CHECK(num(8) == 0x0102);  // event ID
    CHECK(num(9) == 0x0304);
    CHECK(num(10) == 9);
    CHECK(num(11) == 2);  // munition type
    CHECK(num(12) == 9);
    CHECK(num(13) == 225);
    CHECK(num(14) == 1);
    CHECK(num(15) == 2);
    CHECK(num(16) == 3);
    CHECK(num(17) == 4);
    CHECK(num(18) == 5000);
    CHECK(num(19) == 1000);
    CHECK(num(20) == 1);
    CHECK(num(21) == 0);
  };
  {
    auto fields = common;
    for (const char* f : {"dis.fire.mission_index", "dis.fire.location.x", "dis.fire.location.y",
                          "dis.fire.location.z", "dis.range"})
      fields.emplace_back(f);
    const auto v = tshark_fields(pcap, fields, "dis.pdu_type == 2");
    REQUIRE(v.size() == fields.size());
    check_common(v, 2, 96);
    auto num = [&](std::size_t k) { return std::stod(v.at(k)); };
    CHECK(num(22) == Approx(12.5));
    CHECK(num(23) == Approx(-3.25));
    CHECK(num(24) == Approx(0.75));
    CHECK(num(25) == 0x0A0B0C0D);
    CHECK(num(26) == Approx(4194304.5).margin(1e-3));
    CHECK(num(27) == Approx(623472.25).margin(1e-3));
    CHECK(num(28) == Approx(4750000.125).margin(1e-3));
    CHECK(num(29) == Approx(850.0));
  }
  {
    auto fields = common;
    for (const char* f : {"dis.entity_location.x", "dis.entity_location.y", "dis.entity_location.z",
                          "dis.detonation.location.x", "dis.detonation.location.y",
                          "dis.detonation.location.z", "dis.detonation.result",
                          "dis.num_articulation_params"})
      fields.emplace_back(f);
    const auto v = tshark_fields(pcap, fields, "dis.pdu_type == 3");
    REQUIRE(v.size() == fields.size());
    check_common(v, 3, 104);
    auto num = [&](std::size_t k) { return std::stod(v.at(k)); };
    CHECK(num(22) == Approx(1.5));
    CHECK(num(23) == Approx(-2.5));
    CHECK(num(24) == Approx(-30.0));
    // Wireshark 4.0 files the location in entity coordinates under dis.entity_location and the
    // world location under dis.detonation.location
    CHECK(num(25) == Approx(0.25));
    CHECK(num(26) == Approx(-0.5));
    CHECK(num(27) == Approx(1.0));
    CHECK(num(28) == Approx(4194404.5).margin(1e-3));
    CHECK(num(29) == Approx(623473.25).margin(1e-3));
    CHECK(num(30) == Approx(4749990.125).margin(1e-3));
    CHECK(num(31) == 3);
    CHECK(num(32) == 0);
  }
  // No malformed packet and no expert error or warning anywhere.
  const std::string bad = run("tshark -r '" + pcap + "' -d udp.port==3000,dis -Y "
                              "'_ws.malformed || _ws.expert.severity >= warning' 2>&1");
  INFO(bad);
  CHECK(bad.find("DIS") == std::string::npos);
  const std::string all = run("tshark -r '" + pcap + "' -d udp.port==3000,dis 2>&1");
  INFO(all);
  CHECK(all.find("Malformed") == std::string::npos);
  CHECK(all.find("Fire") != std::string::npos);
  CHECK(all.find("Detonation") != std::string::npos);
}
