// avsim-vsm --flightgear=HOST:PORT[,VEHICLE]: the chosen vehicle's FlightGear native-fdm packets
// (FGNetFDM v24, libfdm's encoder) arrive on a loopback UDP socket, decode to its position, and
// their number matches the one avsim-vsm reports; a bad address is a clear error.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <catch2/catch.hpp>
#include <bit>
#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "child_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using system_test::Child;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint64_t be(const std::vector<std::uint8_t>& p, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[at + static_cast<std::size_t>(i)];
  return v;
}

}  // namespace

TEST_CASE("avsim-vsm --flightgear sends the chosen vehicle's native-fdm packets", "[system][flightgear]") {
  const fs::path exe = test_paths::binary_dir() / "apps" / "avsim-vsm" / "avsim-vsm";
  if (!fs::exists(exe)) FAIL("build the avsim-vsm target first (ctest builds it first)");
  test_paths::ScratchDir dir{"avsim_flightgear"};
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0);
  socklen_t len = sizeof sa;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
  const int port = ntohs(sa.sin_port);
  dir.write("two.json", R"({ "name": "fg", "vehicles": [
      { "id": "a", "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000, "airspeed_m_s": 41.7 } },
      { "id": "b", "initial": { "latitude_deg": 46, "longitude_deg": 7, "altitude_m": 1500, "airspeed_m_s": 41.7 } } ] })");
  Child vsm(exe, {(dir.path / "two.json").string(), "--data=" + (test_paths::source_dir() / "data").string(),
                  "--port=0", "--quiet", "--end=3", "--speed=3", "--flightgear=localhost:" + std::to_string(port) + ",b"},
            dir.path);
  std::vector<std::vector<std::uint8_t>> packets;
  std::vector<std::uint8_t> buf(2048);
  auto drain = [&] {
    for (ssize_t n; (n = ::recv(fd, buf.data(), buf.size(), MSG_DONTWAIT)) > 0;) packets.emplace_back(buf.begin(), buf.begin() + n);
  };
  while (!vsm.finished()) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  drain();
  ::close(fd);
  const std::string out = slurp(vsm.out) + slurp(dir.path / "vsm.err");
  INFO(out);
  REQUIRE(vsm.status == 0);
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex("sent ([0-9]+) FlightGear packets to localhost:")));
  CHECK(std::stoul(m[1]) == packets.size());
  CHECK(packets.size() >= 85);  // 30 Hz over 3 s of simulated time, plus the first
  CHECK(packets.size() <= 95);
  for (const auto& p : packets) {
    REQUIRE(p.size() == 408);
    CHECK(be(p, 0, 4) == 24);
    const double lat_deg = std::bit_cast<double>(be(p, 16, 8)) * 180.0 / std::numbers::pi;
    const double alt_m = std::bit_cast<double>(be(p, 24, 8));
    REQUIRE(std::isfinite(lat_deg));
    CHECK(lat_deg == Approx(46.0).margin(0.01));  // vehicle b, not a
    CHECK(alt_m == Approx(1500.0).margin(30.0));
  }

  Child bad(exe, {(dir.path / "two.json").string(), "--data=" + (test_paths::source_dir() / "data").string(),
                  "--port=0", "--quiet", "--end=1", "--flightgear=localhost:" + std::to_string(port) + ",zz"},
            dir.path);
  bad.wait(30);
  CHECK(bad.status == 1);
  CHECK(slurp(dir.path / "vsm.err").find("no vehicle 'zz' (vehicles: a, b)") != std::string::npos);
}
