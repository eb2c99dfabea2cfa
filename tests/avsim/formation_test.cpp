// Follow the lead (avsim/formation.hpp): station keeping through the leader's turn and speed
// change, a leader faster than the follower's envelope, refused commands.
#include <catch2/catch.hpp>
#include <cmath>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "flight_helpers.hpp"

namespace {

using avsim_test::kDeg;

avsim::VehicleSetup setup(const std::string& id, double north_m, double east_m,
                          const avsim::VehicleConfig& cfg = avsim_test::tactical_config()) {
  avsim::VehicleSetup s;
  s.id = id;
  s.aircraft = avsim_test::tactical_uav();
  s.config = cfg;
  s.initial = avsim_test::cruise_ic();
  const avsim_test::LocalNe ne(s.initial.latitude_geod_rad, s.initial.longitude_rad);
  s.initial.latitude_geod_rad = ne.lat_of(north_m);
  s.initial.longitude_rad = ne.lon_of(east_m);
  return s;
}

// Distance from the follower to its station (60 m behind, 40 m right, 20 m above the leader).
double station_error_m(const avsim::World& w, const avsim::FormationOffset& off) {
  const fdm::ModelState& l = w.vehicle(0).vehicle().truth();
  const fdm::ModelState& f = w.vehicle(1).vehicle().truth();
  const avsim_test::LocalNe ne(l.latitude_geod_rad, l.longitude_rad);
  const double psi = l.psi_rad;
  const double sn = -off.behind_m * std::cos(psi) - off.right_m * std::sin(psi);
  const double se = -off.behind_m * std::sin(psi) + off.right_m * std::cos(psi);
  const double dn = ne.north(f.latitude_geod_rad) - sn;
  const double de = ne.east(f.longitude_rad) - se;
  const double dh = f.altitude_msl_m - (l.altitude_msl_m + off.above_m);
  return std::sqrt(dn * dn + de * de + dh * dh);
}

void command_leader(avsim::World& w, double heading_rad, double tas_m_s) {
  avsim::FlightDirectorCommand c;
  c.heading_type = avsim::HeadingCommandType::Heading;
  c.heading_rad = heading_rad;
  c.speed_type = avsim::SpeedType::TrueAirspeed;
  c.speed_m_s = tas_m_s;
  REQUIRE(w.vehicle(0).vehicle().command_flight_director(c) == avsim::CommandResult::Accepted);
}

}  // namespace

TEST_CASE("Follow the lead: station-keeping error RMS under 10 m through a 90 deg standard-rate "
          "turn and a 5 m/s speed change of the leader", "[avsim][formation]") {
  avsim::World w;
  w.add_vehicle(setup("lead", 0.0, 0.0));
  w.add_vehicle(setup("wing", -60.0, 40.0));
  avsim::FormationOffset off;
  off.behind_m = 60.0;
  off.right_m = 40.0;
  off.above_m = 20.0;
  REQUIRE(w.command_follow("wing", "lead", off) == avsim::CommandResult::Accepted);
  const double v0 = w.vehicle(0).vehicle().truth().true_airspeed_m_s;
  command_leader(w, 0.0, v0);

  double sum_sq = 0.0, max_err = 0.0;
  int n = 0;
  bool turned = false, sped_up = false;
  while (w.time_s() < 200.0) {
    // The 90 deg turn at the standard rate (3 deg/s, 30 s), then a heading hold.
    if (!turned && w.time_s() >= 40.0) {
      avsim::FlightDirectorCommand c;
      c.heading_type = avsim::HeadingCommandType::TurnRate;
      c.turn_rate_rad_s = 3.0 * kDeg;
      REQUIRE(w.vehicle(0).vehicle().command_flight_director(c) == avsim::CommandResult::Accepted);
      turned = true;
    }
    if (turned && !sped_up && w.vehicle(0).vehicle().flight_director_command().heading_type ==
                                  avsim::HeadingCommandType::TurnRate &&
        avsim_test::wrap_pi(w.vehicle(0).vehicle().truth().psi_rad) >= 89.0 * kDeg) {
      command_leader(w, 90.0 * kDeg, v0);
    }
    if (!sped_up && w.time_s() >= 110.0) {
      command_leader(w, 90.0 * kDeg, v0 + 5.0);
      sped_up = true;
    }
    w.step();
    if (w.time_s() >= 30.0) {
      const double e = station_error_m(w, off);
      REQUIRE(std::isfinite(e));
      sum_sq += e * e;
      max_err = std::max(max_err, e);
      ++n;
    }
  }
  const double rms = std::sqrt(sum_sq / n);
  INFO("station-keeping RMS " << rms << " m, max " << max_err << " m");
  CHECK(rms < 10.0);
  CHECK(max_err < 25.0);
  // The leader did turn and speed up.
  const fdm::ModelState& l = w.vehicle(0).vehicle().truth();
  CHECK(std::abs(avsim_test::wrap_pi(l.psi_rad - 90.0 * kDeg)) < 5.0 * kDeg);
  CHECK(l.true_airspeed_m_s == Approx(v0 + 5.0).margin(1.0));
  const avsim::FormationStatus* s = w.formation_status("wing");
  REQUIRE(s != nullptr);
  CHECK(s->state == avsim::FormationState::StationKeeping);
  CHECK(s->leader == "lead");
  CHECK(s->envelope_reports == 0);
  CHECK(s->error_m < 10.0);
}

TEST_CASE("Follow the lead: a leader faster than the follower's envelope is reported, not "
          "followed into a stall or over the speed limit", "[avsim][formation]") {
  avsim::VehicleConfig slow = avsim_test::tactical_config();
  slow.envelope.max_speed_eas_m_s = 42.0;  // the follower cannot go faster than 42 m/s EAS
  avsim::World w;
  w.add_vehicle(setup("lead", 0.0, 0.0));
  w.add_vehicle(setup("wing", -80.0, 0.0, slow));
  avsim::FormationOffset off;
  off.behind_m = 80.0;
  REQUIRE(w.command_follow("wing", "lead", off) == avsim::CommandResult::Accepted);
  command_leader(w, 0.0, 56.0);  // ~53 m/s EAS at 1000 m
  double min_eas = 1e9, max_eas = 0.0;
  while (w.time_s() < 120.0) {
    w.step();
    const fdm::ModelState& f = w.vehicle(1).vehicle().truth();
    REQUIRE(std::isfinite(f.equivalent_airspeed_m_s));
    if (w.time_s() > 10.0) {
      min_eas = std::min(min_eas, f.equivalent_airspeed_m_s);
      max_eas = std::max(max_eas, f.equivalent_airspeed_m_s);
    }
  }
  const avsim::FormationStatus* s = w.formation_status("wing");
  REQUIRE(s != nullptr);
  INFO("follower EAS " << min_eas << " .. " << max_eas << " m/s; required TAS "
                       << s->required_airspeed_m_s << ", error " << s->error_m << " m");
  CHECK(s->state == avsim::FormationState::LeaderTooFast);
  CHECK(s->envelope_reports == 1);
  CHECK(s->error_m > 300.0);  // left behind, as it must be
  CHECK(max_eas < 42.0 * 1.05);
  CHECK(min_eas > 29.2 * 1.15);  // above the stall margin throughout
  const fdm::ModelState& f = w.vehicle(1).vehicle().truth();
  CHECK(f.altitude_msl_m > 1000.0 - 30.0);  // no descent: it did not trade height for speed
}

TEST_CASE("Follow the lead: unknown vehicles, following itself and bad offsets are refused and "
          "counted; nothing changes", "[avsim][formation]") {
  avsim::World w;
  w.add_vehicle(setup("lead", 0.0, 0.0));
  w.add_vehicle(setup("wing", -60.0, 0.0));
  avsim::FormationOffset off;
  CHECK(w.command_follow("wing", "ghost", off) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_follow_error(), Catch::Contains("ghost"));
  CHECK(w.command_follow("ghost", "lead", off) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_follow_error(), Catch::Contains("ghost"));
  CHECK(w.command_follow("wing", "wing", off) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_follow_error(), Catch::Contains("itself"));
  off.behind_m = std::nan("");
  CHECK(w.command_follow("wing", "lead", off) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_follow_error(), Catch::Contains("behind_m"));
  off.behind_m = 3.0;
  CHECK(w.command_follow("wing", "lead", off) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_follow_error(), Catch::Contains("at least 10 m"));
  CHECK(w.command_follow("wing", avsim::LeaderSource{}, "", avsim::FormationOffset{}) ==
        avsim::CommandResult::Invalid);
  CHECK(w.follow_refusals() == 6);
  CHECK(w.formation_status("wing") == nullptr);
  CHECK(w.vehicle(1).vehicle().mode() == avsim::FlightMode::FlightDirector);

  // Another command to the follower ends the formation.
  REQUIRE(w.command_follow("wing", "lead", avsim::FormationOffset{}) ==
          avsim::CommandResult::Accepted);
  w.run_batch(5.0);
  REQUIRE(w.formation_status("wing")->state != avsim::FormationState::Interrupted);
  REQUIRE(w.vehicle(1).vehicle().command_mode(avsim::FlightMode::Loiter) ==
          avsim::CommandResult::Accepted);
  w.run_batch(6.0);
  CHECK(w.formation_status("wing")->state == avsim::FormationState::Interrupted);
  CHECK(w.vehicle(1).vehicle().mode() == avsim::FlightMode::Loiter);
  CHECK(w.stop_follow("wing"));
  CHECK(w.formation_status("wing") == nullptr);
}

TEST_CASE("Follow the lead: any player through a LeaderSource; a lost leader is reported",
          "[avsim][formation]") {
  avsim::World w;
  w.add_vehicle(setup("wing", -100.0, 0.0));
  const fdm::ModelState t0 = w.vehicle(0).vehicle().truth();
  // A scripted player flying north at 42 m/s, level, starting at the origin.
  double time_s = 0.0;
  bool present = true;
  avsim::LeaderSource src = [&]() -> std::optional<avsim::LeaderState> {
    if (!present) return std::nullopt;
    const avsim_test::LocalNe ne(t0.latitude_geod_rad, t0.longitude_rad);
    avsim::LeaderState p;
    p.latitude_rad = ne.lat_of(100.0 + 42.0 * time_s);
    p.longitude_rad = t0.longitude_rad;
    p.altitude_msl_m = t0.altitude_msl_m;
    p.velocity_ned_m_s = Eigen::Vector3d(42.0, 0.0, 0.0);
    p.heading_rad = 0.0;
    return p;
  };
  avsim::FormationOffset off;
  off.behind_m = 100.0;
  REQUIRE(w.command_follow("wing", src, "target-7", off) == avsim::CommandResult::Accepted);
  while (w.time_s() < 90.0) {
    w.step();
    time_s = w.time_s();
  }
  const avsim::FormationStatus* s = w.formation_status("wing");
  REQUIRE(s != nullptr);
  CHECK(s->leader == "target-7");
  CHECK(s->state == avsim::FormationState::StationKeeping);
  CHECK(s->error_m < 10.0);
  present = false;
  w.step();
  CHECK(w.formation_status("wing")->state == avsim::FormationState::LeaderLost);
  // A non-finite leader state is a lost leader too; the follower flies on, finite.
  avsim::FormationOffset off2;
  REQUIRE(w.command_follow("wing",
                           []() -> std::optional<avsim::LeaderState> {
                             avsim::LeaderState p;
                             p.latitude_rad = std::nan("");
                             return p;
                           },
                           "broken", off2) == avsim::CommandResult::Accepted);
  w.run_batch(100.0);
  CHECK(w.formation_status("wing")->state == avsim::FormationState::LeaderLost);
  CHECK(std::isfinite(w.vehicle(0).vehicle().truth().altitude_msl_m));
}

TEST_CASE("Follow the lead and stores from a scenario file: flown from the start; bad entries "
          "name their JSON path", "[avsim][formation][stores][scenario]") {
  const char* text = R"({ "vehicles": [
    { "id": "lead", "initial": { "latitude_deg": 47, "longitude_deg": 8, "altitude_m": 1000,
                                 "airspeed_m_s": 41.7 } },
    { "id": "wing", "initial": { "latitude_deg": 46.9995, "longitude_deg": 8, "altitude_m": 1000,
                                 "airspeed_m_s": 41.7 },
      "follow": { "leader": "lead", "behind_m": 55, "right_m": -30 },
      "stores": [ { "station": 1, "aircraft": "practice_bomb", "count": 2 } ] } ] })";
  const std::filesystem::path data = test_paths::source_dir() / "data";
  const avsim::Scenario s = avsim::parse_scenario(text, "follow.json", data);
  REQUIRE(s.vehicles.size() == 2);
  REQUIRE(s.vehicles[1].follow.has_value());
  CHECK(s.vehicles[1].follow->offset.right_m == -30.0);
  REQUIRE(s.vehicles[1].stores.size() == 1);
  CHECK(s.vehicles[1].stores[0].count == 2);
  avsim::World w = avsim::build_world(s);
  w.run_batch(60.0);
  const avsim::FormationStatus* f = w.formation_status("wing");
  REQUIRE(f != nullptr);
  CHECK(f->state == avsim::FormationState::StationKeeping);
  CHECK(f->error_m < 10.0);
  CHECK(w.stores_remaining("wing", 1) == 2);

  std::string bad = text;
  bad.replace(bad.find("\"leader\": \"lead\""), 16, "\"leader\": \"wing\"");
  CHECK_THROWS_WITH(avsim::build_world(avsim::parse_scenario(bad, "follow.json", data)),
                    Catch::Contains("cannot follow itself"));
  bad = text;
  bad.replace(bad.find("\"behind_m\": 55"), 14, "\"behind_m\": 5 ");
  bad.replace(bad.find("\"right_m\": -30"), 14, "\"right_m\": 0  ");
  CHECK_THROWS_WITH(avsim::parse_scenario(bad, "follow.json", data), Catch::Contains("at least 10 m"));
  bad = text;
  bad.replace(bad.find("practice_bomb"), 13, "no_such_store");
  CHECK_THROWS_WITH(avsim::parse_scenario(bad, "follow.json", data),
                    Catch::Contains("vehicles[1].stores[0].aircraft"));
}

TEST_CASE("Follow the lead: the follower's engine-out glide ends the formation",
          "[avsim][formation]") {
  avsim::World w;
  w.add_vehicle(setup("lead", 0.0, 0.0));
  w.add_vehicle(setup("wing", -60.0, 0.0));
  REQUIRE(w.command_follow("wing", "lead", avsim::FormationOffset{}) ==
          avsim::CommandResult::Accepted);
  w.run_batch(10.0);
  REQUIRE(w.formation_status("wing")->state == avsim::FormationState::StationKeeping);
  w.vehicle(1).inject(avsim::scheduled(avsim::FailureKind::EngineStop, 10.0));
  w.run_batch(40.0);
  CHECK(w.vehicle(1).vehicle().autopilot_status().engine_out);
  CHECK(w.formation_status("wing")->state == avsim::FormationState::Interrupted);
}

TEST_CASE("Follow the lead: a 90 deg turn of the leader at its bank limit, follower inside and "
          "outside the turn", "[avsim][formation][bank]") {
  // Measured (course lead 3 s from the leader's bank-derived turn rate, aim point cut inside the
  // station's arc when the follower's bank / minimum speed cannot fly it): inside RMS 10.8 m
  // (max 35 m), outside RMS 16.5 m (max 60 m); before: 21.0 m (70 m) and 28.3 m (94 m).
  // The leader turns right by 90 deg with a heading step: its heading loop saturates at the bank
  // limit (35 deg, about 9 deg/s at 42 m/s, radius ~250 m). The follower has the same limit.
  for (const double right_m : {40.0, -40.0}) {
    avsim::World w;
    w.add_vehicle(setup("lead", 0.0, 0.0));
    w.add_vehicle(setup("wing", -60.0, right_m));
    avsim::FormationOffset off;
    off.behind_m = 60.0;
    off.right_m = right_m;
    REQUIRE(w.command_follow("wing", "lead", off) == avsim::CommandResult::Accepted);
    const double v0 = w.vehicle(0).vehicle().truth().true_airspeed_m_s;
    command_leader(w, 0.0, v0);
    double sum_sq = 0.0, max_err = 0.0, max_bank = 0.0;
    int n = 0;
    bool turned = false;
    while (w.time_s() < 120.0) {
      if (!turned && w.time_s() >= 30.0) {
        command_leader(w, 90.0 * kDeg, v0);
        turned = true;
      }
      w.step();
      if (w.time_s() >= 25.0) {
        const double e = station_error_m(w, off);
        REQUIRE(std::isfinite(e));
        sum_sq += e * e;
        max_err = std::max(max_err, e);
        max_bank = std::max(max_bank, std::abs(w.vehicle(0).vehicle().truth().phi_rad));
        ++n;
      }
    }
    const double rms = std::sqrt(sum_sq / n);
    WARN("follower " << (right_m > 0 ? "inside" : "outside") << ": RMS " << rms << " m, max "
                     << max_err << " m, leader bank max " << max_bank / kDeg << " deg");
    CHECK(max_bank > 33.0 * kDeg);  // the leader did turn at its limit
    CHECK(rms < (right_m > 0 ? 13.0 : 19.0));
    CHECK(max_err < (right_m > 0 ? 45.0 : 70.0));
    // Back on station after the turn.
    CHECK(station_error_m(w, off) < 10.0);
  }
}
