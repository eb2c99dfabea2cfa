// Endpoints, the in-memory network, and UDP over 127.0.0.1.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>
#include <vector>

#include "multicast_probe.hpp"
#include "vsm/error.hpp"
#include "vsm/transport.hpp"
#include "vsm/udp_transport.hpp"

TEST_CASE("endpoints parse and print, bad text is named", "[vsm]") {
  using Catch::Matchers::Contains;
  const auto e = vsm::Endpoint::parse("127.0.0.1:4586");
  CHECK(e.address == 0x7F000001u);
  CHECK(e.port == 4586);
  CHECK(e.to_string() == "127.0.0.1:4586");
  CHECK(vsm::Endpoint::parse("224.10.10.10").is_multicast());
  CHECK_FALSE(e.is_multicast());
  REQUIRE_THROWS_WITH(vsm::Endpoint::parse("127.0.0:1"), Contains("\"127.0.0:1\": bad IPv4"));
  REQUIRE_THROWS_WITH(vsm::Endpoint::parse("1.2.3.4:70000"), Contains("bad port"));
  REQUIRE_THROWS_WITH(vsm::Endpoint::parse("1.2.3.256"), Contains("bad IPv4"));
  REQUIRE_THROWS_WITH(vsm::Endpoint::parse("a.b.c.d"), Contains("bad IPv4"));
}

TEST_CASE("the in-memory network delivers in order, with the sender, and broadcasts by port",
          "[vsm]") {
  vsm::InMemoryNetwork net;
  auto a = net.attach(vsm::Endpoint::parse("10.0.0.1:100"));
  auto b = net.attach(vsm::Endpoint::parse("10.0.0.2:200"));
  auto c = net.attach(vsm::Endpoint::parse("10.0.0.3:200"));
  std::vector<std::uint8_t> d1{1}, d2{2, 2};
  CHECK(a->send(d1, b->local_endpoint()) == vsm::SendResult::Sent);
  CHECK(a->send(d2, b->local_endpoint()) == vsm::SendResult::Sent);
  CHECK(a->send(d1, vsm::Endpoint::parse("255.255.255.255:200")) == vsm::SendResult::Sent);
  CHECK(a->send(d1, vsm::Endpoint::parse("10.0.0.9:1")) == vsm::SendResult::Sent);
  CHECK(net.undeliverable() == 1);
  std::vector<std::size_t> sizes;
  vsm::Endpoint from;
  CHECK(b->receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint& f) {
          sizes.push_back(d.size());
          from = f;
        }, 10) == 3);
  CHECK(sizes == std::vector<std::size_t>{1, 2, 1});
  CHECK(from == a->local_endpoint());
  CHECK(c->pending() == 1);
  CHECK(a->sent_log().size() == 4);
  REQUIRE_THROWS_AS(net.attach(vsm::Endpoint::parse("10.0.0.1:100")), vsm::Error);
}

TEST_CASE("UDP unicast over 127.0.0.1 with one socket for several peers", "[vsm]") {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  vsm::UdpTransport server{o};
  vsm::UdpTransport p1{o};
  vsm::UdpTransport p2{o};
  REQUIRE(server.local_endpoint().port != 0);
  std::vector<std::uint8_t> m1{1, 2, 3}, m2{4, 5};
  CHECK(p1.send(m1, server.local_endpoint()) == vsm::SendResult::Sent);
  CHECK(p2.send(m2, server.local_endpoint()) == vsm::SendResult::Sent);
  std::vector<std::pair<std::size_t, vsm::Endpoint>> got;
  for (int i = 0; i < 1000 && got.size() < 2; ++i) {
    server.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint& f) {
      got.emplace_back(d.size(), f);
    }, 16);
    if (got.size() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE(got.size() == 2);
  CHECK(got[0].second == p1.local_endpoint());
  CHECK(got[1].second == p2.local_endpoint());
  CHECK(got[0].first == 3);
  // Nothing waiting: receive returns at once with 0 (non-blocking).
  CHECK(server.receive([](std::span<const std::uint8_t>, const vsm::Endpoint&) {}, 16) == 0);
}

TEST_CASE("UDP options are validated", "[vsm]") {
  using Catch::Matchers::Contains;
  vsm::UdpOptions o;
  o.bind_address = "no-such-host.invalid";
  REQUIRE_THROWS_WITH(vsm::UdpTransport{o}, Contains("bind_address \"no-such-host.invalid\""));
  // A host name that resolves is bound at its first IPv4 address.
  o.bind_address = "localhost";
  o.port = 0;
  vsm::UdpTransport named{o};
  CHECK(named.local_endpoint().address == 0x7F000001u);
  CHECK(vsm::Endpoint::resolve("localhost:4586") == vsm::Endpoint::parse("127.0.0.1:4586"));
  CHECK(vsm::Endpoint::resolve("10.0.0.1:7") == vsm::Endpoint::parse("10.0.0.1:7"));
  REQUIRE_THROWS_WITH(vsm::Endpoint::resolve("localhost:99999"), Contains("bad port"));
  REQUIRE_THROWS_WITH(vsm::Endpoint::resolve("no-such-host.invalid:1"), Contains("cannot resolve host"));
  o = {};
  o.multicast_groups = {"10.1.1.1"};
  REQUIRE_THROWS_WITH(vsm::UdpTransport{o}, Contains("not an IPv4 multicast address"));
}

TEST_CASE("UDP multicast on the loopback interface", "[vsm]") {
  // Skipped only when the machine itself does not loop multicast back (probed without our
  // code); when it does, our transport must join, send and receive.
  if (const std::string why = test_multicast::loopback_unsupported("239.255.45.86"); !why.empty()) {
    WARN("SKIPPED: multicast over 127.0.0.1 is not supported here (" << why << ")");
    return;
  }
  vsm::UdpOptions rx;
  rx.bind_address = "0.0.0.0";
  rx.port = 0;
  rx.multicast_groups = {"239.255.45.86"};
  rx.multicast_interface = "127.0.0.1";
  vsm::UdpTransport listener{rx};
  vsm::UdpOptions tx;
  tx.bind_address = "127.0.0.1";
  tx.port = 0;
  tx.multicast_interface = "127.0.0.1";
  vsm::UdpTransport sender{tx};
  vsm::Endpoint group = vsm::Endpoint::parse("239.255.45.86");
  group.port = listener.local_endpoint().port;
  std::vector<std::uint8_t> m{7, 7, 7};
  REQUIRE(sender.send(m, group) == vsm::SendResult::Sent);
  std::size_t got = 0;
  std::vector<std::uint8_t> received;
  for (int i = 0; i < 2000 && got == 0; ++i) {  // until it arrives; 2 s at most
    got = listener.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
      received.assign(d.begin(), d.end());
    }, 4);
    if (got == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  CHECK(got == 1);
  CHECK(received == m);
}
