// The C ABI's DIS (avsim_dis_start/stop/counts): the world's vehicle, stepped through the ABI,
// reaches a libdis Listener over loopback UDP as an Entity State PDU stream; misuse is refused.
#include <catch2/catch.hpp>

#include <string>

#include "avsim/avsim.h"
#include "dis/exercise.hpp"
#include "test_paths.hpp"

TEST_CASE("C ABI: avsim_dis_start publishes the world's vehicle over DIS", "[c_api][dis]") {
  dis::Listener::Config lc;
  lc.port = 0;
  lc.bind_address = "127.0.0.1";
  dis::Listener rx(lc);
  avsim_world* w = nullptr;
  const std::string scenario = (test_paths::source_dir() / "data/scenarios/default.json").string();
  const std::string data = (test_paths::source_dir() / "data").string();
  REQUIRE(avsim_world_create_from_scenario(&w, scenario.c_str(), data.c_str()) == AVSIM_OK);

  CHECK(avsim_dis_counts(nullptr, nullptr, nullptr, w) == AVSIM_E_STATE);
  CHECK(avsim_dis_start(w, "{\"exercise_id\": 0}") == AVSIM_E_INVALID_ARGUMENT);
  CHECK(std::string(avsim_last_error()).find("options_json.exercise_id") != std::string::npos);
  CHECK(avsim_dis_start(nullptr, nullptr) == AVSIM_E_NULL);
  const std::string opts = "{\"address\": \"127.0.0.1:" + std::to_string(rx.port()) +
                           "\", \"site\": 77, \"listen\": false}";
  REQUIRE(avsim_dis_start(w, opts.c_str()) == AVSIM_OK);
  CHECK(avsim_dis_start(w, opts.c_str()) == AVSIM_E_STATE);
  for (int s = 1; s <= 12; ++s) {
    REQUIRE(avsim_world_run_until(w, s) == AVSIM_OK);
    for (int i = 0; i < 5 && rx.wait(5); ++i) rx.poll(s);
  }
  std::uint64_t sent = 0, accepted = 99;
  int remote = -1;
  REQUIRE(avsim_dis_counts(&sent, &accepted, &remote, w) == AVSIM_OK);
  CHECK(sent >= 3);  // t = 0, 5, 10 s at least
  CHECK(sent < 200);
  CHECK(accepted == 0);  // not listening
  CHECK(remote == 0);
  const auto seen = rx.entities_at(12.0);
  REQUIRE(seen.size() == 1);
  CHECK(seen[0].id.site == 77);
  CHECK(seen[0].pdus == sent);
  CHECK(avsim_dis_stop(w) == AVSIM_OK);
  CHECK(avsim_dis_stop(w) == AVSIM_E_STATE);
  avsim_world_destroy(w);
}
