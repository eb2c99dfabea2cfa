// avsim::FlightGearOutput: one vehicle's native-fdm packets (libfdm's FLIGHTGEAR encoder) received
// on a loopback UDP socket and decoded: version 24, the vehicle's position, 30 per simulated s.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "avsim/flightgear.hpp"
#include "avsim/scenario.hpp"
#include "test_paths.hpp"

namespace {

// A UDP socket on 127.0.0.1 (a free port), read without blocking.
struct Receiver {
  int fd{-1};
  int port{0};
  Receiver() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0);
    socklen_t len = sizeof sa;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
    port = ntohs(sa.sin_port);
  }
  ~Receiver() { ::close(fd); }
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;
  std::vector<std::vector<std::uint8_t>> drain() const {
    std::vector<std::vector<std::uint8_t>> out;
    std::array<std::uint8_t, 2048> b{};
    for (ssize_t n; (n = ::recv(fd, b.data(), b.size(), MSG_DONTWAIT)) > 0;) out.emplace_back(b.begin(), b.begin() + n);
    return out;
  }
};

std::uint32_t be32(const std::vector<std::uint8_t>& p, std::size_t at) {
  return (std::uint32_t{p[at]} << 24) | (std::uint32_t{p[at + 1]} << 16) | (std::uint32_t{p[at + 2]} << 8) | p[at + 3];
}
double be_double(const std::vector<std::uint8_t>& p, std::size_t at) {
  const std::uint64_t v = (std::uint64_t{be32(p, at)} << 32) | be32(p, at + 4);
  return std::bit_cast<double>(v);
}
float be_float(const std::vector<std::uint8_t>& p, std::size_t at) { return std::bit_cast<float>(be32(p, at)); }

}  // namespace

TEST_CASE("FlightGearOutput sends one vehicle's native-fdm packets at its rate", "[avsim][flightgear]") {
  avsim::World world = avsim::build_world(
      avsim::load_scenario(test_paths::source_dir() / "data" / "scenarios" / "default.json"));
  Receiver rx;
  avsim::FlightGearOptions o = avsim::parse_flightgear_address("localhost:" + std::to_string(rx.port));
  CHECK(o.host == "localhost");
  CHECK(o.rate_hz == 30.0);
  avsim::FlightGearOutput fg{world.vehicle(0), o};
  for (int i = 0; i < 100; ++i) {  // 2 s at 0.02 s
    world.step();
    (void)fg.update();
  }
  const auto packets = rx.drain();
  CHECK(fg.packets_sent() == 61);  // due at 0, 1/30, ... 60/30 s: 61 over the 2 s
  REQUIRE(packets.size() == fg.packets_sent());
  const auto& last = packets.back();
  REQUIRE(last.size() == 408);
  CHECK(be32(last, 0) == 24);  // FGNetFDM version
  const auto& t = world.vehicle(0).vehicle().truth();
  const double lon = be_double(last, 8), lat = be_double(last, 16), alt = be_double(last, 24);
  REQUIRE(std::isfinite(lat));
  CHECK(lat == Approx(t.latitude_geod_rad).margin(1e-6));
  CHECK(lon == Approx(t.longitude_rad).margin(1e-6));
  CHECK(alt == Approx(t.altitude_msl_m).margin(1.0));
  CHECK(lat == Approx(47.0 * std::numbers::pi / 180.0).margin(1e-3));
  CHECK(be_float(last, 44) == Approx(static_cast<float>(t.psi_rad)).margin(1e-3));  // psi

  CHECK_THROWS_WITH(avsim::parse_flightgear_address("localhost"), Catch::Contains("is not HOST:PORT"));
  CHECK_THROWS_WITH(avsim::parse_flightgear_address("localhost:0"), Catch::Contains("is not 1..65535"));
  avsim::FlightGearOptions bad = o;
  bad.host = "no-such-host.invalid";
  CHECK_THROWS_WITH(avsim::FlightGearOutput(world.vehicle(0), bad), Catch::Contains("no-such-host.invalid"));
  bad = o;
  bad.rate_hz = 0.0;
  CHECK_THROWS_WITH(avsim::FlightGearOutput(world.vehicle(0), bad), Catch::Contains("rate_hz"));
}
