// Publisher -> Listener over UDP on loopback: entities arrive with their IDs, type, marking and
// position, the Listener extrapolates them and ignores our own site/application when asked.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "dis/exercise.hpp"
#include "dis/geodesy.hpp"

namespace {
void drain(dis::Listener& lis, std::size_t want, double t) {
  for (int i = 0; i < 200 && lis.counts().datagrams < want; ++i) {
    lis.wait(10);
    lis.poll(t);
  }
}
}  // namespace

TEST_CASE("DIS Publisher and Listener over loopback UDP", "[dis][udp]") {
  dis::Listener::Config lc;
  lc.port = 0;
  lc.bind_address = "127.0.0.1";
  lc.exercise_id = 5;
  dis::Listener lis(lc);
  REQUIRE(lis.port() != 0);

  dis::Publisher::Config pc;
  pc.to = dis::Endpoint::parse("127.0.0.1:" + std::to_string(lis.port()));
  pc.exercise_id = 5;
  pc.site = 11;
  pc.application = 22;
  pc.algorithm = dis::DrAlgorithm::FPW;
  dis::Publisher pub(pc);
  const auto a = pub.add_entity(1, {1, 2, 225, 50, 0, 0, 0}, "UAV-A");
  const auto b = pub.add_entity(2, {1, 1, 225, 1, 0, 0, 0}, "TRUCK", dis::ForceId::Opposing);
  CHECK_THROWS_AS(pub.add_entity(2, {}, "DUP"), std::invalid_argument);
  CHECK_THROWS_AS(pub.add_entity(0, {}, "ZERO"), std::invalid_argument);

  dis::KinematicState s;
  const dis::Geodetic g{0.8, 0.15, 500.0};
  s.position_m = dis::geodetic_to_ecef(g);
  s.velocity_m_s = dis::ned_to_ecef(g.latitude_rad, g.longitude_rad, {20.0, 0.0, 0.0});
  s.orientation_rad = dis::dis_orientation_from_ned(g.latitude_rad, g.longitude_rad, {0.0, 0.0, 0.0});
  CHECK(pub.publish(a, 0.0, s));
  CHECK(pub.publish(b, 0.0, s));
  dis::KinematicState moved = s;  // 0.1 s later, where dead reckoning puts it: nothing due
  moved.position_m = {s.position_m.x + 0.1 * s.velocity_m_s.x, s.position_m.y + 0.1 * s.velocity_m_s.y,
                      s.position_m.z + 0.1 * s.velocity_m_s.z};
  CHECK_FALSE(pub.publish(a, 0.1, moved));
  CHECK(pub.publish(b, 0.1, s));  // b stood still: 2 m from its extrapolation, due again
  drain(lis, 3, 0.0);
  REQUIRE(lis.counts().accepted == 3);
  CHECK(pub.sent() == 3);
  CHECK(pub.send_failures() == 0);

  auto seen = lis.entities_at(2.0);
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].id == dis::EntityId{11, 22, 1});
  CHECK(seen[0].marking == "UAV-A");
  CHECK(seen[0].type.category == 50);
  CHECK(seen[1].force_id == dis::ForceId::Opposing);
  CHECK(seen[0].age_s == Approx(2.0));
  // Extrapolated 2 s north at 20 m/s: 40 m from where it was.
  const auto at = dis::ecef_to_geodetic(seen[0].state.position_m);
  const auto ned = dis::ecef_to_ned(g.latitude_rad, g.longitude_rad,
                                    {seen[0].state.position_m.x - s.position_m.x,
                                     seen[0].state.position_m.y - s.position_m.y,
                                     seen[0].state.position_m.z - s.position_m.z});
  CHECK(ned.x == Approx(40.0).margin(0.01));
  CHECK(at.height_m == Approx(500.0).margin(0.01));
  // After the 12 s time-out the entities are dropped.
  CHECK(lis.entities_at(12.5).empty());

  SECTION("own entities are ignored when the Listener knows our site and application") {
    dis::Listener::Config oc = lc;
    oc.own_site = 11;
    oc.own_application = 22;
    dis::Listener own(oc);
    dis::Publisher::Config p2 = pc;
    p2.to.port = own.port();
    dis::Publisher pub2(p2);
    pub2.publish(pub2.add_entity(3, {}, "SELF"), 0.0, s);
    drain(own, 1, 0.0);
    CHECK(own.counts().own == 1);
    CHECK(own.entities_at(0.0).empty());
  }
}

TEST_CASE("DIS endpoints and sockets report bad input clearly", "[dis][udp]") {
  CHECK(dis::Endpoint::parse("10.1.2.3").port == 3000);
  CHECK(dis::Endpoint::parse("10.1.2.255:3001").port == 3001);
  CHECK_THROWS_WITH(dis::Endpoint::parse("host:abc"), Catch::Contains("port 'abc'"));
  CHECK_THROWS_WITH(dis::Endpoint::parse("host:70000"), Catch::Contains("1..65535"));
  CHECK_THROWS_WITH(dis::Endpoint::parse(":3000"), Catch::Contains("empty host"));
  CHECK_THROWS_AS(dis::UdpSocket::sender({"no.such.host.invalid", 3000}), dis::SocketError);
  dis::Publisher::Config pc;
  pc.exercise_id = 0;
  CHECK_THROWS_WITH(dis::Publisher(pc), Catch::Contains("exercise ID"));
}
