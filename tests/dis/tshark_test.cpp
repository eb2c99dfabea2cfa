// Wireshark's own DIS dissector (through tshark) decodes our Entity State PDUs with every field
// as we wrote it and no malformed or error mark. Skips without tshark; fails under CI=true.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dis/entity_state.hpp"
#include "test_paths.hpp"

namespace {

void put16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
void put32le(std::ofstream& f, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.put(static_cast<char>((v >> (8 * i)) & 0xFF));
}

/// A pcap file (link type Ethernet) of one UDP datagram per payload, 10.0.0.1 -> 10.0.0.2:3000.
void write_pcap(const std::string& path, const std::vector<std::vector<std::uint8_t>>& payloads) {
  std::ofstream f(path, std::ios::binary);
  put32le(f, 0xa1b2c3d4u);
  f.put(2); f.put(0); f.put(4); f.put(0);  // version 2.4
  put32le(f, 0); put32le(f, 0); put32le(f, 65535); put32le(f, 1);
  std::uint32_t sec = 1000;
  for (const auto& pl : payloads) {
    std::vector<std::uint8_t> fr = {0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 6, 0x08, 0x00};
    const std::size_t ip0 = fr.size();
    const auto total = static_cast<std::uint16_t>(20 + 8 + pl.size());
    fr.insert(fr.end(), {0x45, 0x00});
    put16(fr, total);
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
    put16(fr, 0);  // no UDP checksum
    fr.insert(fr.end(), pl.begin(), pl.end());
    put32le(f, sec++); put32le(f, 0);
    put32le(f, static_cast<std::uint32_t>(fr.size())); put32le(f, static_cast<std::uint32_t>(fr.size()));
    f.write(reinterpret_cast<const char*>(fr.data()), static_cast<std::streamsize>(fr.size()));
  }
}

bool have_tshark() { return std::system("tshark -v > /dev/null 2>&1") == 0; }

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

dis::EntityStatePdu sample(int i) {
  dis::EntityStatePdu p;
  p.header.exercise_id = 7;
  p.header.timestamp = dis::make_timestamp(12.5 * i, false);
  p.entity_id = {42, 17, static_cast<std::uint16_t>(100 + i)};
  p.force_id = dis::ForceId::Opposing;
  p.entity_type = {1, 2, 225, 50, 3, 4, 5};
  p.alternate_type = {1, 2, 222, 1, 0, 0, 0};
  p.linear_velocity_m_s = {12.5F, -3.25F, 0.75F};
  p.location_m = {4194304.5 + i, 623472.25, 4750000.125};
  p.orientation_rad = {1.5F, -0.25F, 0.125F};
  p.appearance = 0x00400000u;
  p.dead_reckoning.algorithm = i % 2 == 0 ? dis::DrAlgorithm::RVW : dis::DrAlgorithm::FPW;
  p.dead_reckoning.linear_acceleration_m_s2 = {0.5F, -1.5F, 2.0F};
  p.dead_reckoning.angular_velocity_rad_s = {0.25F, 0.0625F, -0.125F};
  p.set_marking("AVSIM" + std::to_string(i));
  p.capabilities = 0;
  return p;
}

}  // namespace

TEST_CASE("DIS: tshark's DIS dissector decodes our Entity State PDUs field by field", "[dis][tshark]") {
  if (!have_tshark()) AVSIM_SKIP_TEST("tshark not installed (Debian package tshark)");
  test_paths::ScratchDir dir("dis_tshark");
  const std::string pcap = (dir.path / "es.pcap").string();
  std::vector<std::vector<std::uint8_t>> payloads;
  for (int i = 0; i < 4; ++i) payloads.push_back(dis::encode(sample(i)));
  write_pcap(pcap, payloads);

  const std::vector<std::string> fields = {
      "dis.proto_ver", "dis.exer_id", "dis.pdu_type", "dis.proto_fam", "dis.pdu_length",
      "dis.entity_id_site", "dis.entity_id_application", "dis.entity_id_entity", "dis.force_id",
      "dis.num_articulation_params", "dis.entityKind", "dis.entityDomain", "dis.country",
      "dis.category.air", "dis.subcategory", "dis.specific", "dis.extra",
      "dis.entity_linear_velocity.x", "dis.entity_linear_velocity.y", "dis.entity_linear_velocity.z",
      "dis.entity_location.x", "dis.entity_location.y", "dis.entity_location.z",
      "dis.entity_orientation.psi", "dis.entity_orientation.theta", "dis.entity_orientation.phi",
      "dis.entity_linear_acceleration.x", "dis.entity_linear_acceleration.y",
      "dis.entity_linear_acceleration.z", "dis.entity_angular_velocity.x",
      "dis.entity_angular_velocity.y", "dis.entity_angular_velocity.z", "dis.entity_marking",
      "dis.capabilities"};
  std::string cmd = "tshark -r '" + pcap + "' -d udp.port==3000,dis -T fields -E separator='|'"
                    " -E occurrence=f";
  for (const auto& f : fields) cmd += " -e " + f;
  cmd += " 2>&1";
  const std::string out = run(cmd);
  INFO(cmd << "\n" << out);
  std::vector<std::string> lines = split(out, '\n');
  std::erase_if(lines, [](const std::string& l) { return l.find('|') == std::string::npos; });
  REQUIRE(lines.size() == 4);
  for (int i = 0; i < 4; ++i) {
    const auto v = split(lines[static_cast<std::size_t>(i)], '|');
    REQUIRE(v.size() == fields.size());
    const dis::EntityStatePdu p = sample(i);
    auto num = [&](std::size_t k) { return std::stod(v[k]); };
    CHECK(num(0) == 7);
    CHECK(num(1) == 7);
    CHECK(num(2) == 1);
    CHECK(num(3) == 1);
    CHECK(num(4) == 144);
    CHECK(num(5) == 42);
    CHECK(num(6) == 17);
    CHECK(num(7) == 100 + i);
    CHECK(num(8) == 2);
    CHECK(num(9) == 0);
    CHECK(num(10) == 1);
    CHECK(num(11) == 2);
    CHECK(num(12) == 225);
    CHECK(num(13) == 50);
    CHECK(num(14) == 3);
    CHECK(num(15) == 4);
    CHECK(num(16) == 5);
    CHECK(num(17) == Approx(12.5));
    CHECK(num(18) == Approx(-3.25));
    CHECK(num(19) == Approx(0.75));
    CHECK(num(20) == Approx(p.location_m.x).margin(1e-3));
    CHECK(num(21) == Approx(623472.25).margin(1e-3));
    CHECK(num(22) == Approx(4750000.125).margin(1e-3));
    CHECK(num(23) == Approx(1.5));
    CHECK(num(24) == Approx(-0.25));
    CHECK(num(25) == Approx(0.125));
    CHECK(num(26) == Approx(0.5));
    CHECK(num(27) == Approx(-1.5));
    CHECK(num(28) == Approx(2.0));
    CHECK(num(29) == Approx(0.25));
    CHECK(num(30) == Approx(0.0625));
    CHECK(num(31) == Approx(-0.125));
    CHECK(v[32] == p.marking_text());
    CHECK(num(33) == 0);
  }
  // Fields that occur twice: entity and alternate country; DR algorithm and marking character set
  // (Wireshark 4.0 files both of those under dis.entity_marking_character_set); appearance.
  const std::string twice = run("tshark -r '" + pcap + "' -d udp.port==3000,dis -T fields -E occurrence=a"
                                " -E aggregator=';' -E separator='|' -e dis.country"
                                " -e dis.entity_marking_character_set -e dis.appearance 2>/dev/null");
  INFO(twice);
  std::vector<std::string> tl = split(twice, '\n');
  std::erase_if(tl, [](const std::string& l) { return l.find('|') == std::string::npos; });
  REQUIRE(tl.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto v = split(tl[i], '|');
    REQUIRE(v.size() == 3);
    CHECK(v[0] == "225;222");
    CHECK(v[1] == (i % 2 == 0 ? "4;1" : "2;1"));
    CHECK((v[2] == "0x00400000" || v[2] == "4194304"));
  }
  // No malformed packet and no expert error or warning anywhere.
  const std::string bad = run("tshark -r '" + pcap + "' -d udp.port==3000,dis -Y "
                              "'_ws.malformed || _ws.expert.severity >= warning' 2>&1");
  INFO(bad);
  CHECK(bad.find("DIS") == std::string::npos);
  const std::string all = run("tshark -r '" + pcap + "' -d udp.port==3000,dis 2>&1");
  INFO(all);
  CHECK(all.find("Malformed") == std::string::npos);
  CHECK(all.find("Entity State") != std::string::npos);
}
