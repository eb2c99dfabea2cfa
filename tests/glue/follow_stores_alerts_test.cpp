// What the vehicle adapter reports (#1100) about the world's follow-the-lead and stores: a
// leader faster than the follower's envelope (Caution, warning 1001) and a store's impact
// point (Payload, warning 2000 + station).
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "test_paths.hpp"

namespace {

avsim::VehicleSetup uav(const std::string& id, double north_m) {
  avsim::VehicleSetup s;
  s.id = id;
  s.aircraft = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  s.config = avsim::load_vehicle_config(test_paths::source_dir() / "data" / "vehicles" /
                                        "tactical_uav.json");
  s.initial = fdm::load_initial_conditions(s.aircraft->aircraft_dir() / "cruise.xml");
  s.initial.latitude_geod_rad += north_m / 6.37e6;
  return s;
}

}  // namespace

TEST_CASE("the adapter reports a leader too fast to follow and a store impact as #1100 alerts",
          "[glue][formation][stores]") {
  avsim::World w;
  avsim::VehicleSetup lead = uav("lead", 0.0);
  avsim::VehicleSetup wing = uav("wing", -80.0);
  wing.config.envelope.max_speed_eas_m_s = 42.0;
  avsim::StoreStation st;
  st.station = 2;
  st.store = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "practice_bomb");
  wing.stores.push_back(st);
  w.add_vehicle(lead);
  w.add_vehicle(wing);
  avsim_vsm::SimulatedVehicleAdapter a{w.vehicle(1), 0x07000102, 0.0};
  a.attach_world(&w);
  avsim::FormationOffset off;
  off.behind_m = 80.0;
  REQUIRE(w.command_follow("wing", "lead", off) == avsim::CommandResult::Accepted);
  avsim::FlightDirectorCommand c;
  c.speed_type = avsim::SpeedType::TrueAirspeed;
  c.speed_m_s = 56.0;
  REQUIRE(w.vehicle(0).vehicle().command_flight_director(c) == avsim::CommandResult::Accepted);
  std::vector<vsm::SubsystemStatusAlert> alerts;
  bool released = false;
  while (w.time_s() < 90.0) {
    w.step();
    if (!released && w.time_s() >= 30.0) {
      REQUIRE(w.release_store("wing", 2) == avsim::CommandResult::Accepted);
      released = true;
    }
    a.update();
    a.take_subsystem_alerts(alerts);
  }
  int follow = 0, impact = 0;
  for (const auto& al : alerts) {
    const std::string text(al.text.view());
    if (al.warning_id == 1001) {
      ++follow;
      CHECK(al.priority == vsm::SubsystemState::Caution);
      CHECK(al.subsystem_id == vsm::SubsystemId::VsmStatus);
      CHECK_THAT(text, Catch::Contains("LeaderTooFast"));
    }
    if (al.warning_id == 2002) {
      ++impact;
      CHECK(al.subsystem_id == vsm::SubsystemId::Payload);
      CHECK_THAT(text, Catch::Contains("store 2 impact 47.0"));
    }
  }
  CHECK(follow == 1);
  CHECK(impact == 1);
  REQUIRE(w.store_impacts().size() == 1);
}
