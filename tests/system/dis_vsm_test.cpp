// avsim-vsm with a scenario "dis" object and --dis: its vehicle appears as a DIS entity (IDs,
// type, marking from the scenario) to an independent Listener over loopback, at the dead-
// reckoning rate (far fewer PDUs than steps); a bad "dis" key is refused naming it.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

#include "dis/exercise.hpp"
#include "dis/geodesy.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

fs::path vsm_app() { return test_paths::binary_dir() / "apps" / "avsim-vsm" / "avsim-vsm"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string scenario(const std::string& dis_object) {
  return R"({ "name": "dis-test", "seed": 3, "step_s": 0.02,
  "vehicles": [ { "id": "uav-d", "aircraft": "tactical_uav", "config": "vehicles/tactical_uav.json",
    "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                 "airspeed_m_s": 41.7, "heading_deg": 90 } } ],
  "dis": )" + dis_object + " }";
}

}  // namespace

TEST_CASE("avsim-vsm publishes its vehicle as a DIS entity", "[system][dis]") {
  if (!fs::exists(vsm_app())) FAIL("build avsim-vsm first (ctest builds it first)");
  test_paths::ScratchDir dir("avsim_dis_vsm");
  dis::Listener::Config lc;
  lc.port = 0;
  lc.bind_address = "127.0.0.1";
  dis::Listener rx(lc);
  const fs::path file = dir.write("scenario.json", scenario(R"({ "exercise_id": 6, "site": 40,
      "application": 2, "listen": false, "entity_type": [1, 2, 225, 50, 2, 0, 0],
      "vehicles": { "uav-d": { "entity": 3, "marking": "DIS-UAV" } } })"));
  const std::string cmd = "'" + vsm_app().string() + "' '" + file.string() + "' --data='" +
                          (test_paths::source_dir() / "data").string() +
                          "' --port=0 --quiet --end=20 --speed=10 --dis=127.0.0.1:" +
                          std::to_string(rx.port()) + " > '" + (dir.path / "out.txt").string() +
                          "' 2>&1";
  std::atomic<bool> done{false};
  int status = -1;
  std::thread t([&] {
    status = std::system(cmd.c_str());
    done = true;
  });
  double wall = 0.0;
  while (!done) {
    rx.wait(20);
    rx.poll(0.0);
    wall += 0.02;
  }
  t.join();
  rx.poll(0.0);
  const std::string out = slurp(dir.path / "out.txt");
  INFO(cmd << "\n" << out);
  CHECK(status == 0);
  CHECK(out.find("DIS exercise 6 site 40 application 2") != std::string::npos);
  const auto seen = rx.entities_at(0.0);
  REQUIRE(seen.size() == 1);
  const auto& e = seen[0];
  CHECK(e.id == dis::EntityId{40, 2, 3});
  CHECK(e.exercise_id == 6);
  CHECK(e.marking == "DIS-UAV");
  CHECK(e.type == dis::EntityType{1, 2, 225, 50, 2, 0, 0});
  // 20 s of flight: the heartbeat at least (0, 5, 10, 15 s), far fewer than the 1000 steps.
  CHECK(e.pdus >= 4);
  CHECK(e.pdus < 100);
  CHECK(rx.counts().refused() == 0);
  const auto g = dis::ecef_to_geodetic(e.last_pdu.location_m);
  CHECK(g.latitude_rad * 180.0 / M_PI == Approx(47.0).margin(0.01));
  CHECK(g.longitude_rad * 180.0 / M_PI == Approx(8.0).margin(0.02));
  CHECK(g.height_m == Approx(1000.0).margin(100.0));
  CHECK(out.find("DIS: PDUs sent=" + std::to_string(e.pdus)) != std::string::npos);
}

TEST_CASE("avsim-vsm refuses a bad scenario dis object, naming the key", "[system][dis]") {
  if (!fs::exists(vsm_app())) FAIL("build avsim-vsm first (ctest builds it first)");
  test_paths::ScratchDir dir("avsim_dis_vsm_bad");
  for (const auto& [obj, mention] : std::vector<std::pair<std::string, std::string>>{
           {R"({ "colour": 1 })", "scenario.json: dis.colour: unknown key"},
           {R"({ "exercise_id": 300 })", "dis.exercise_id: 300 is outside [1, 255]"},
           {R"({ "vehicles": { "nope": {} } })", "dis.vehicles.nope: no vehicle"},
           {R"([1])", "dis: not an object"}}) {
    const fs::path file = dir.write("scenario.json", scenario(obj));
    const std::string cmd = "'" + vsm_app().string() + "' '" + file.string() + "' --data='" +
                            (test_paths::source_dir() / "data").string() +
                            "' --port=0 --quiet --wall-limit=5 > '" + (dir.path / "out.txt").string() + "' 2>&1";
    const int st = std::system(cmd.c_str());
    const std::string out = slurp(dir.path / "out.txt");
    INFO(obj << " -> " << out);
    CHECK(WEXITSTATUS(st) == 1);
    CHECK(out.find(mention) != std::string::npos);
  }
  const std::string cmd = "'" + vsm_app().string() + "' --port=0 --dis=host:abc > /dev/null 2>&1";
  CHECK(WEXITSTATUS(std::system(cmd.c_str())) == 2);
}
