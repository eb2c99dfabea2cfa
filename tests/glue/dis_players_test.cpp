// DIS entities received become World players (avsim/players.hpp) that payloads can look up.
#include <catch2/catch.hpp>

#include <cmath>

#include "avsim/payload.hpp"
#include "avsim/players.hpp"
#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/dis_link.hpp"
#include "dis/geodesy.hpp"
#include "test_paths.hpp"

namespace {

avsim::VehicleSetup uav_for_players() {
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav.json");
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.sensors.enabled = false;
  return s;
}

}  // namespace

TEST_CASE("DIS entities received become World players that payloads can track", "[glue][dis]") {
  avsim::World world;
  world.add_vehicle(uav_for_players());
  std::uint16_t port = 0;
  {
    dis::Listener::Config probe;
    probe.port = 0;
    probe.bind_address = "127.0.0.1";
    dis::Listener l(probe);
    port = l.port();
  }
  avsim_vsm::DisOptions o;
  o.address = {"127.0.0.1", port};
  o.listen_address = "127.0.0.1";
  o.timeout_s = 2.0;
  avsim_vsm::DisLink link(o, world);

  dis::Publisher::Config pc;
  pc.to = {"127.0.0.1", port};
  pc.site = 99;
  pc.algorithm = dis::DrAlgorithm::FPW;
  dis::Publisher other(pc);
  const auto truck = other.add_entity(5, {1, 1, 222, 1, 0, 0, 0}, "TRUCK-5", dis::ForceId::Opposing);
  const auto jet = other.add_entity(6, {1, 2, 222, 1, 0, 0, 0}, "", dis::ForceId::Neutral);
  const dis::Geodetic g{0.7, 0.2, 450.0};
  auto state = [&](double t, double alt) {
    dis::KinematicState s;
    const dis::Vec3d p0 = dis::geodetic_to_ecef({g.latitude_rad, g.longitude_rad, alt});
    const dis::Vec3d v = dis::ned_to_ecef(g.latitude_rad, g.longitude_rad, {0.0, 10.0, 0.0});
    s.position_m = {p0.x + v.x * t, p0.y + v.y * t, p0.z + v.z * t};
    s.velocity_m_s = v;
    s.orientation_rad = dis::dis_orientation_from_ned(g.latitude_rad, g.longitude_rad, {M_PI / 2, 0.0, 0.0});
    return s;
  };
  REQUIRE(other.publish(truck, 0.0, state(0.0, 450.0)));
  REQUIRE(other.publish(jet, 0.0, state(0.0, 3000.0)));
  for (int k = 0; k < 5; ++k) {
    world.step();
    link.update();
  }
  REQUIRE(link.player_count() == 2);
  const avsim::Player* p = world.players().find("dis:99.1.5");
  REQUIRE(p != nullptr);
  CHECK(p->setup().identity == "TRUCK-5");
  CHECK(p->setup().side == avsim::Side::Hostile);
  CHECK(p->setup().kind == avsim::PlayerKind::GroundVehicle);
  CHECK(p->setup().speed_m_s == Approx(10.0).margin(1e-3));
  const avsim::Player* j = world.players().find("dis:99.1.6");
  REQUIRE(j != nullptr);
  CHECK(j->setup().kind == avsim::PlayerKind::Aircraft);
  CHECK(j->setup().side == avsim::Side::Neutral);
  CHECK(j->setup().identity == "DIS 1:2:222:1:0:0:0");

  // The world moves the player between PDUs: 1 s later it is ~10 m further east.
  const double lon0 = p->state().longitude_rad;
  for (int k = 0; k < 50; ++k) {
    world.step();
    link.update();
  }
  p = world.players().find("dis:99.1.5");
  REQUIRE(p != nullptr);
  const double east_m = (p->state().longitude_rad - lon0) * std::cos(0.7) * 6.371e6;
  CHECK(east_m == Approx(10.0).margin(0.5));
  CHECK(p->state().latitude_rad == Approx(0.7).margin(1e-6));
  // The payloads' target lookup finds it.
  const auto near = world.targets().nearest_target(p->state().latitude_rad, p->state().longitude_rad, "uav-1", 100.0);
  REQUIRE(near);
  CHECK(*near == "dis:99.1.5");
  const auto pos = world.targets().find_target("dis:99.1.5");
  REQUIRE(pos);
  CHECK(pos->latitude_rad == Approx(p->state().latitude_rad));

  // Silence beyond the 2 s time-out: the players go.
  for (int k = 0; k < 120; ++k) {
    world.step();
    link.update();
  }
  CHECK(link.player_count() == 0);
  CHECK(world.players().find("dis:99.1.5") == nullptr);
  CHECK(world.players().find("dis:99.1.6") == nullptr);
}

TEST_CASE("DIS player setups from remote entities", "[glue][dis]") {
  avsim_vsm::DisRemotePlayer r;
  r.entity.id = {1, 2, 3};
  r.entity.type = {1, 1, 225, 1, 0, 0, 0};
  r.entity.force_id = dis::ForceId::Friendly;
  r.latitude_rad = 0.8;
  r.longitude_rad = 0.1;
  r.altitude_m = 200.0;
  auto s = avsim_vsm::player_setup(r);
  CHECK(s.id == "dis:1.2.3");
  CHECK(s.route.size() == 1);  // standing still
  CHECK(s.side == avsim::Side::Friend);
  CHECK(s.validate().empty());
  r.velocity_ned_m_s[0] = 3.0;
  r.velocity_ned_m_s[1] = 4.0;
  r.velocity_ned_m_s[2] = -1.0;  // climbing 1 m/s
  s = avsim_vsm::player_setup(r);
  REQUIRE(s.route.size() == 2);
  CHECK(s.speed_m_s == Approx(5.0));
  CHECK(s.route[1].altitude_m == Approx(260.0));
  CHECK((s.route[1].latitude_rad - 0.8) * (6371000.0 + 200.0) == Approx(180.0));
  CHECK(s.validate().empty());
}
