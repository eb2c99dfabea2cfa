// The C ABI's FlightGear output (avsim_flightgear_start/stop/packets): the vehicle's native-fdm
// packets, sent after each avsim_world_step / avsim_world_run_until step, arrive on a loopback UDP
// socket and decode to its position; misuse returns the documented codes.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "avsim/avsim.h"
#include "test_paths.hpp"

TEST_CASE("C ABI: avsim_flightgear_start sends native-fdm packets of a vehicle", "[c_api][flightgear]") {
  avsim_world* w = nullptr;
  const std::string scenario = (test_paths::source_dir() / "data/scenarios/default.json").string();
  const std::string data = (test_paths::source_dir() / "data").string();
  REQUIRE(avsim_world_create_from_scenario(&w, scenario.c_str(), data.c_str()) == AVSIM_OK);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0);
  socklen_t len = sizeof sa;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
  const std::string address = "127.0.0.1:" + std::to_string(ntohs(sa.sin_port));

  CHECK(avsim_flightgear_start(w, 0, "localhost", 0.0) == AVSIM_E_INVALID_ARGUMENT);
  CHECK(std::string(avsim_last_error()).find("is not HOST:PORT") != std::string::npos);
  CHECK(avsim_flightgear_start(w, 0, address.c_str(), -1.0) == AVSIM_E_INVALID_ARGUMENT);
  CHECK(avsim_flightgear_start(w, 7, address.c_str(), 0.0) == AVSIM_E_RANGE);
  CHECK(avsim_flightgear_start(w, 0, nullptr, 0.0) == AVSIM_E_NULL);
  REQUIRE(avsim_flightgear_start(w, 0, address.c_str(), 0.0) == AVSIM_OK);  // 30 Hz
  CHECK(avsim_flightgear_start(w, 0, address.c_str(), 0.0) == AVSIM_E_STATE);
  REQUIRE(avsim_world_run_until(w, 1.0) == AVSIM_OK);
  REQUIRE(avsim_world_step(w) == AVSIM_OK);
  std::uint64_t sent = 0;
  REQUIRE(avsim_flightgear_packets(&sent, w, 0) == AVSIM_OK);
  CHECK(sent == 32);  // the one at start, then due at 0, 1/30 ... 30/30 s (t = 1.02 s)
  std::vector<std::vector<std::uint8_t>> got;
  std::vector<std::uint8_t> b(2048);
  for (ssize_t n; (n = ::recv(fd, b.data(), b.size(), MSG_DONTWAIT)) > 0;) got.emplace_back(b.begin(), b.begin() + n);
  REQUIRE(got.size() == sent);
  const auto& p = got.back();
  REQUIRE(p.size() == 408);
  std::uint64_t lat_bits = 0;
  for (int i = 0; i < 8; ++i) lat_bits = (lat_bits << 8) | p[16 + static_cast<std::size_t>(i)];
  const double lat_deg = std::bit_cast<double>(lat_bits) * 180.0 / 3.14159265358979323846;
  CHECK(lat_deg == Approx(47.0).margin(0.01));
  REQUIRE(avsim_flightgear_stop(w, 0) == AVSIM_OK);
  CHECK(avsim_flightgear_stop(w, 0) == AVSIM_E_STATE);
  CHECK(avsim_flightgear_packets(&sent, w, 0) == AVSIM_E_STATE);
  ::close(fd);
  avsim_world_destroy(w);
}
