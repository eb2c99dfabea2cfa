// vsm/pcap.hpp: written files read back, IPv4/UDP checksums, and bad files refused naming the
// file and the byte offset.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

#include "test_paths.hpp"
#include "vsm/error.hpp"
#include "vsm/pcap.hpp"

namespace {
std::vector<std::uint8_t> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
// RFC 1071 check: the one's-complement sum of a block holding its own checksum is 0xFFFF.
std::uint32_t folded_sum(const std::vector<std::uint8_t>& b, std::size_t from, std::size_t n, std::uint32_t sum = 0) {
  for (std::size_t i = 0; i + 1 < n; i += 2) sum += (b[from + i] << 8) | b[from + i + 1];
  if (n % 2) sum += b[from + n - 1] << 8;
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return sum;
}
}  // namespace

TEST_CASE("pcap files round-trip datagrams with times, endpoints and valid checksums", "[vsm][pcap]") {
  test_paths::ScratchDir dir{"vsm_pcap"};
  const std::string f = (dir.path / "a.pcap").string();
  const auto a = vsm::Endpoint::parse("127.0.0.1:4587");
  const auto b = vsm::Endpoint::parse("10.1.2.3:4586");
  const std::vector<std::uint8_t> odd = {1, 2, 3, 4, 5};
  {
    vsm::PcapWriter w{f};
    w.write(1798187303.195434, a, b, odd);
    w.write(1798187303.5, b, a, std::vector<std::uint8_t>(548, 0xAB));
    CHECK(w.packets() == 2);
  }
  const auto bytes = file_bytes(f);
  REQUIRE(bytes.size() == 24 + 16 + 20 + 8 + 5 + 16 + 20 + 8 + 548);
  CHECK(bytes[20] == 101);  // LINKTYPE_RAW
  const std::size_t ip = 24 + 16;
  CHECK(folded_sum(bytes, ip, 20) == 0xFFFF);  // IPv4 header checksum
  // UDP: pseudo-header (addresses, protocol 17, UDP length) + header + payload.
  std::uint32_t pseudo = 0;
  pseudo = folded_sum(bytes, ip + 12, 8) + 17 + 13;
  CHECK(folded_sum(bytes, ip + 20, 13, pseudo) == 0xFFFF);

  vsm::PcapReader r{f};
  auto p1 = r.next();
  auto p2 = r.next();
  REQUIRE(p1);
  REQUIRE(p2);
  CHECK_FALSE(r.next());
  CHECK(p1->time_s == Approx(1798187303.195434).margin(1e-6));
  CHECK(p1->source == a);
  CHECK(p1->destination == b);
  CHECK(p1->payload == odd);
  CHECK(p2->payload.size() == 548);
  CHECK(p2->source == b);
}

TEST_CASE("bad pcap files are refused naming the file and the offset", "[vsm][pcap]") {
  test_paths::ScratchDir dir{"vsm_pcap_bad"};
  CHECK_THROWS_WITH(vsm::PcapReader{(dir.path / "missing.pcap").string()},
                    Catch::Contains("missing.pcap: cannot open"));
  const auto text = dir.write("text.pcap", "this is not a capture file at all");
  CHECK_THROWS_WITH(vsm::PcapReader{text.string()}, Catch::Contains("text.pcap: not a pcap file"));
  const std::string good = (dir.path / "good.pcap").string();
  {
    vsm::PcapWriter w{good};
    w.write(1.0, vsm::Endpoint::parse("127.0.0.1:1"), vsm::Endpoint::parse("127.0.0.1:2"),
            std::vector<std::uint8_t>(40, 7));
  }
  auto bytes = file_bytes(good);
  bytes.resize(bytes.size() - 10);  // cut inside the packet
  const auto cut = dir.path / "cut.pcap";
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                             static_cast<std::streamsize>(bytes.size()));
  vsm::PcapReader r{cut.string()};
  CHECK_THROWS_WITH(r.next(), Catch::Contains("cut.pcap: truncated packet at byte 24"));
  CHECK_THROWS_AS(vsm::PcapWriter{(dir.path / "no" / "such" / "x.pcap").string()}, vsm::Error);
}
