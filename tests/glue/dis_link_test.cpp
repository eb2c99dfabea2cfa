// DisLink: a World's vehicles published as DIS Entity State PDUs (received by an independent
// Listener, which extrapolates them to within the thresholds of the truth), entities of another
// simulator received as remote players, and the "dis" options with their errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <span>
#include <vector>

#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/dis_link.hpp"
#include "dis/geodesy.hpp"
#include "test_paths.hpp"

namespace {

avsim::VehicleSetup uav(const std::string& id, double dlat_rad) {
  avsim::VehicleSetup s;
  s.id = id;
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav.json");
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.initial.latitude_geod_rad += dlat_rad;
  s.sensors.enabled = false;
  return s;
}

void drain(dis::Listener& l, double t) {
  for (int i = 0; i < 20 && l.wait(2); ++i) l.poll(t);
}

}  // namespace

TEST_CASE("DisLink publishes every vehicle; a receiver extrapolates them within the thresholds",
          "[glue][dis]") {
  dis::Listener::Config lc;
  lc.port = 0;
  lc.bind_address = "127.0.0.1";
  dis::Listener rx(lc);

  avsim::World world;
  world.add_vehicle(uav("uav-1", 0.0));
  world.add_vehicle(uav("uav-2", 0.001));
  const std::string json = R"({"address": "127.0.0.1:)" + std::to_string(rx.port()) +
                           R"(", "exercise_id": 4, "site": 12, "application": 34, "listen": false,
      "entity_type": [1, 2, 225, 50, 1, 2, 0],
      "vehicles": {"uav-2": {"entity": 7, "marking": "SHADOW-2", "force": "Neutral",
                             "entity_type": [1, 2, 71, 50, 9, 0, 0]}}})";
  const auto opt = avsim_vsm::parse_dis_options(json, "test");
  avsim_vsm::DisLink link(opt, world);
  CHECK(link.listener() == nullptr);

  double worst_m = 0.0, worst_deg = 0.0;
  const int steps = static_cast<int>(30.0 / world.options().step_s);
  for (int k = 0; k < steps; ++k) {
    world.step();
    link.update();
    drain(rx, world.time_s());
    if (k < 10) continue;  // the first PDUs in flight
    for (const auto& e : rx.entities_at(world.time_s())) {
      const std::size_t i = e.id.entity == 1 ? 0 : 1;
      const auto truth = avsim_vsm::dis_kinematics(world.vehicle(i).vehicle().truth());
      const double dx = e.state.position_m.x - truth.position_m.x;
      const double dy = e.state.position_m.y - truth.position_m.y;
      const double dz = e.state.position_m.z - truth.position_m.z;
      REQUIRE(std::isfinite(dx + dy + dz));
      worst_m = std::max(worst_m, std::sqrt(dx * dx + dy * dy + dz * dz));
      worst_deg = std::max(worst_deg, dis::orientation_difference_rad(e.state.orientation_rad,
                                                                      truth.orientation_rad) * 57.29577951);
    }
  }
  const auto seen = rx.entities_at(world.time_s());
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].id == dis::EntityId{12, 34, 1});
  CHECK(seen[0].marking == "uav-1");
  CHECK(seen[0].type == dis::EntityType{1, 2, 225, 50, 1, 2, 0});
  CHECK(seen[0].force_id == dis::ForceId::Friendly);
  CHECK(seen[1].id == dis::EntityId{12, 34, 7});
  CHECK(seen[1].marking == "SHADOW-2");
  CHECK(seen[1].force_id == dis::ForceId::Neutral);
  CHECK(seen[1].type.country == 71);
  CHECK(seen[0].exercise_id == 4);
  // Between PDUs the receiver's picture stays within the 1 m / 3 deg thresholds (one step late
  // at most: the 20 ms of a step at ~40 m/s is small next to the threshold).
  CHECK(worst_m < 1.5);
  CHECK(worst_deg < 3.5);
  // At least the heartbeat (t = 0, 5, ... 25 s in these 30 s), far fewer than one per step.
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(link.publisher().model(i).sent() >= 6);
    CHECK(link.publisher().model(i).sent() < static_cast<std::size_t>(steps) / 10);
  }
  CHECK(rx.counts().accepted == link.publisher().sent());
}

TEST_CASE("DisLink receives the entities of another simulator as remote players", "[glue][dis]") {
  avsim::World world;
  world.add_vehicle(uav("uav-1", 0.0));
  dis::Listener::Config probe;  // find a free port for the link to listen on
  probe.port = 0;
  probe.bind_address = "127.0.0.1";
  std::uint16_t port = 0;
  {
    dis::Listener l(probe);
    port = l.port();
  }
  avsim_vsm::DisOptions o;
  o.address = {"127.0.0.1", port};  // our own PDUs come back: ignored as our site/application
  o.listen_address = "127.0.0.1";
  avsim_vsm::DisLink link(o, world);
  REQUIRE(link.listener() != nullptr);

  dis::Publisher::Config pc;
  pc.to = {"127.0.0.1", port};
  pc.site = 99;
  pc.algorithm = dis::DrAlgorithm::FPW;
  dis::Publisher other(pc);
  const auto i = other.add_entity(5, {1, 1, 222, 2, 0, 0, 0}, "TRUCK-5", dis::ForceId::Opposing);
  const dis::Geodetic g{0.7, 0.2, 450.0};
  dis::KinematicState s;
  s.position_m = dis::geodetic_to_ecef(g);
  s.velocity_m_s = dis::ned_to_ecef(g.latitude_rad, g.longitude_rad, {0.0, 10.0, 0.0});
  s.orientation_rad = dis::dis_orientation_from_ned(g.latitude_rad, g.longitude_rad, {M_PI / 2, 0.0, 0.0});
  REQUIRE(other.publish(i, 0.0, s));
  const double t0 = world.time_s();
  for (int k = 0; k < 50; ++k) {
    world.step();
    link.update();
  }
  const double dt = world.time_s() - t0;
  const auto players = link.remote_players();
  REQUIRE(players.size() == 1);
  const auto& p = players[0];
  CHECK(p.entity.marking == "TRUCK-5");
  CHECK(p.entity.id == dis::EntityId{99, 1, 5});
  CHECK(p.entity.force_id == dis::ForceId::Opposing);
  CHECK(p.latitude_rad == Approx(0.7).margin(1e-7));
  CHECK(p.altitude_m == Approx(450.0).margin(0.05));
  // Extrapolated east at 10 m/s over the age of the PDU (received during the first update).
  const double east_m = (p.longitude_rad - 0.2) * std::cos(0.7) * 6.3885e6;
  CHECK(east_m == Approx(10.0 * p.entity.age_s).margin(0.2));
  CHECK(p.entity.age_s == Approx(dt - world.options().step_s).margin(0.03));
  CHECK(p.velocity_ned_m_s[1] == Approx(10.0).margin(1e-3));
  CHECK(p.heading_rad == Approx(M_PI / 2).margin(1e-6));
  CHECK(link.listener()->counts().own >= 1);  // our uav-1's first PDU came back and was ignored
}

TEST_CASE("DIS options refuse bad keys and values, naming them", "[glue][dis]") {
  using avsim_vsm::parse_dis_options;
  CHECK(parse_dis_options(R"({"algorithm": "FPW"})", "s").algorithm == dis::DrAlgorithm::FPW);
  CHECK(parse_dis_options(R"({"algorithm": 9})", "s").algorithm == dis::DrAlgorithm::FVB);
  CHECK(parse_dis_options(R"({"address": "10.0.0.255"})", "s").address.port == 3000);
  CHECK_THROWS_WITH(parse_dis_options(R"({"exercise_id": 0})", "s.json: dis"),
                    Catch::Contains("s.json: dis.exercise_id: 0 is outside [1, 255]"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"algorithm": "XYZ"})", "d"), Catch::Contains("d.algorithm"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"entity_type": [1, 2]})", "d"),
                    Catch::Contains("d.entity_type: not an array of 7"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"heartbeat_s": -1})", "d"), Catch::Contains("d.heartbeat_s"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"address": "h:99999"})", "d"), Catch::Contains("d.address"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"colour": 1})", "d"), Catch::Contains("d.colour: unknown key"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"warhead": 70000})", "d"), Catch::Contains("d.warhead"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"munition_type": [2, 9]})", "d"), Catch::Contains("d.munition_type"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"fire_detonation": 1})", "d"), Catch::Contains("d.fire_detonation"));
  CHECK_THROWS_WITH(parse_dis_options(R"({"vehicles": {"a": {"marking": "TWELVE-CHARS"}}})", "d"),
                    Catch::Contains("longer than 11"));
  CHECK_THROWS_WITH(parse_dis_options("[1]", "d"), Catch::Contains("not a JSON object"));
  avsim::World world;
  world.add_vehicle(uav("uav-1", 0.0));
  auto o = parse_dis_options(R"({"listen": false, "vehicles": {"nope": {}}})", "d");
  CHECK_THROWS_WITH(avsim_vsm::DisLink(o, world), Catch::Contains("nope: no vehicle"));
}

TEST_CASE("DisLink sends a Fire PDU at a store release and a Detonation PDU where it lands",
          "[glue][dis]") {
  dis::UdpSocket rx = dis::UdpSocket::receiver(0, "127.0.0.1");
  avsim::World world;
  avsim::VehicleSetup s = uav("uav-1", 0.0);
  avsim::StoreStation st;
  st.station = 3;
  st.store = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "practice_bomb");
  st.count = 2;
  s.stores.push_back(st);
  world.add_vehicle(s);
  const std::string json = R"({"address": "127.0.0.1:)" + std::to_string(rx.local_port()) +
                           R"(", "exercise_id": 5, "site": 12, "application": 34, "listen": false,
      "munition_type": [2, 9, 225, 4, 1, 0, 0], "warhead": 5000, "fuse": 1000})";
  avsim_vsm::DisLink link(avsim_vsm::parse_dis_options(json, "test"), world);
  std::vector<dis::FirePdu> fires;
  std::vector<dis::DetonationPdu> detonations;
  std::vector<std::uint8_t> buf(2048);
  std::size_t entity_states = 0;
  auto drain = [&] {
    for (int i = 0; i < 20 && rx.wait(2); ++i) {
      for (long n; (n = rx.receive(buf)) > 0;) {
        const std::span<const std::uint8_t> d(buf.data(), static_cast<std::size_t>(n));
        if (auto f = dis::decode_fire(d)) fires.push_back(*f);
        else if (auto x = dis::decode_detonation(d)) detonations.push_back(*x);
        else if (dis::decode(d)) ++entity_states;
      }
    }
  };
  fdm::ModelState at_release;
  const int steps = static_cast<int>(60.0 / world.options().step_s);
  for (int k = 0; k < steps; ++k) {
    if (k == 100 || k == 150) {
      REQUIRE(world.release_store("uav-1", 3) == avsim::CommandResult::Accepted);
      if (k == 100) at_release = world.vehicle(0).vehicle().truth();
    }
    world.step();
    link.update();
    drain();
  }
  REQUIRE(world.store_impacts().size() == 2);
  REQUIRE(fires.size() == 2);
  REQUIRE(detonations.size() == 2);
  CHECK(entity_states > 0);
  CHECK(link.publisher().warfare_sent() == 4);
  for (std::size_t i = 0; i < 2; ++i) {
    const dis::FirePdu& f = fires[i];
    const dis::DetonationPdu& d = detonations[i];
    CHECK(f.header.exercise_id == 5);
    CHECK(f.firing_entity == dis::EntityId{12, 34, 1});
    CHECK(f.event == dis::EventId{12, 34, static_cast<std::uint16_t>(i + 1)});
    CHECK(d.event == f.event);  // the detonation answers its shot
    CHECK(d.firing_entity == f.firing_entity);
    CHECK(f.descriptor.munition == dis::EntityType{2, 9, 225, 4, 1, 0, 0});
    CHECK(f.descriptor.warhead == 5000);
    CHECK(d.descriptor.fuse == 1000);
    CHECK(d.result == dis::DetonationResult::GroundImpact);
    // the Detonation is where the world says the store came down
    const avsim::StoreImpact& imp = world.store_impacts()[i];
    const dis::Geodetic g = dis::ecef_to_geodetic(d.location_m);
    CHECK(g.latitude_rad == Approx(imp.latitude_rad).margin(1e-8));
    CHECK(g.longitude_rad == Approx(imp.longitude_rad).margin(1e-8));
    CHECK(g.height_m == Approx(imp.altitude_msl_m).margin(0.01));
    // descending at the impact speed
    const dis::Vec3d v_ned = dis::ecef_to_ned(g.latitude_rad, g.longitude_rad,
                                              {d.velocity_m_s.x, d.velocity_m_s.y, d.velocity_m_s.z});
    CHECK(std::hypot(v_ned.x, v_ned.y, v_ned.z) == Approx(imp.impact_speed_m_s).epsilon(1e-4));
    CHECK(v_ned.z > 0.0);
  }
  // the first Fire PDU is where the carrier was at the release (within one step of flight)
  const dis::Vec3d p0 = dis::geodetic_to_ecef(
      {at_release.latitude_geod_rad, at_release.longitude_rad, at_release.altitude_msl_m});
  const double miss = std::hypot(fires[0].location_m.x - p0.x, fires[0].location_m.y - p0.y,
                                 fires[0].location_m.z - p0.z);
  CHECK(miss < 2.0);
  // the second went 50 steps later, so its impact is further along the track
  CHECK(world.store_impacts()[1].release_time_s > world.store_impacts()[0].release_time_s);

  // switched off: nothing but Entity State PDUs
  avsim::World quiet;
  quiet.add_vehicle(s);
  avsim_vsm::DisLink off(avsim_vsm::parse_dis_options(
                             R"({"address": "127.0.0.1:)" + std::to_string(rx.local_port()) +
                                 R"(", "listen": false, "fire_detonation": false})",
                             "test"),
                         quiet);
  REQUIRE(quiet.release_store("uav-1", 3) == avsim::CommandResult::Accepted);
  for (int k = 0; k < steps; ++k) {
    quiet.step();
    off.update();
  }
  CHECK(quiet.store_impacts().size() == 1);
  CHECK(off.publisher().warfare_sent() == 0);
}
