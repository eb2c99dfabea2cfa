// avsim-cucs against avsim-vsm as separate processes over loopback UDP (127.0.0.1 only): the life
// of a mission driven by two CUCS scripts. avsim-vsm binds port 0 (the kernel picks a free one)
// and prints it; every child is killed if it outlives its time limit. No timing assertions: the
// scripts wait for conditions (each wait bounded by a timeout that fails the script).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_paths.hpp"
#include "vsm/edition3_codec.hpp"
#include "vsm/udp_transport.hpp"

namespace fs = std::filesystem;

namespace {

fs::path app(const std::string& name) { return test_paths::binary_dir() / "apps" / name / name; }

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// A child process with stdout and stderr in files.
struct Child {
  pid_t pid{-1};
  fs::path out, err;
  int status{-1};
  bool killed{false};
};

Child spawn(const fs::path& exe, const std::vector<std::string>& args, const fs::path& out_file,
            const fs::path& err_file) {
  Child c;
  c.out = out_file;
  c.err = err_file;
  std::cout.flush();  // the child must not inherit unflushed output
  std::fflush(nullptr);
  c.pid = ::fork();
  if (c.pid == 0) {
    if (!std::freopen(out_file.c_str(), "w", stdout) || !std::freopen(err_file.c_str(), "w", stderr) ||
        !std::freopen("/dev/null", "r", stdin)) {
      ::_exit(127);
    }
    std::vector<char*> argv;
    std::string e = exe.string();
    argv.push_back(e.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(e.c_str(), argv.data());
    ::_exit(127);
  }
  return c;
}

// Wait for the child, killing it after limit_s. @return true when it exited by itself.
bool wait_for(Child& c, double limit_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (true) {
    int st = 0;
    const pid_t r = ::waitpid(c.pid, &st, WNOHANG);
    if (r == c.pid) {
      c.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return !c.killed;
    }
    if (std::chrono::steady_clock::now() > end) {
      ::kill(c.pid, SIGKILL);
      c.killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Run a child to completion within limit_s.
Child run(const fs::path& exe, const std::vector<std::string>& args, const fs::path& dir,
          const std::string& name, double limit_s) {
  Child c = spawn(exe, args, dir / (name + ".out"), dir / (name + ".err"));
  wait_for(c, limit_s);
  return c;
}

const char* const kScenario = R"({
  "name": "apps-test",
  "seed": 7,
  "step_s": 0.02,
  "vehicles": [ {
    "id": "uav-t",
    "aircraft": "tactical_uav",
    "config": "vehicles/tactical_uav.json",
    "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                 "airspeed_m_s": 41.7, "heading_deg": 0 },
    "failures": [ { "at_s": 20, "until_s": 40, "kind": "gps_loss" } ],
    "link_loss": "continue"
  } ],
  "vsm": { "cucs_timeout_s": 30, "status_rates_hz": { "110": 5, "106": 5 } }
})";

// Waypoint 2 is 1.5 km north-east of the start; 1 -> 2 -> 3 -> 1.
const char* const kMission = R"({ "mission_id": "APPS-TEST",
  "items": [
    { "type": "route", "initial_waypoint": 1, "route_id": "TRIANGLE" },
    { "type": "position", "number": 1, "latitude_deg": 47.012, "longitude_deg": 8.0,
      "altitude_m": 1050, "speed_m_s": 42, "next": 2 },
    { "type": "position", "number": 2, "latitude_deg": 47.012, "longitude_deg": 8.02,
      "altitude_m": 1100, "speed_m_s": 42, "next": 3, "turn": "Flyover" },
    { "type": "position", "number": 3, "latitude_deg": 47.0, "longitude_deg": 8.02,
      "altitude_m": 1100, "speed_m_s": 40, "next": 1 },
    { "type": "loiter", "number": 3, "time_s": 30, "loiter_type": "Circular", "radius_m": 400,
      "direction": "Clockwise" }
  ] })";

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("avsim-cucs flies a mission through avsim-vsm over loopback UDP", "[system][apps]") {
  if (!fs::exists(app("avsim-vsm")) || !fs::exists(app("avsim-cucs"))) FAIL("build the avsim-vsm and avsim-cucs targets first (ctest builds them first)");
  const fs::path dir = fs::temp_directory_path() / ("avsim_apps_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_file(dir / "scenario.json", kScenario);
  write_file(dir / "mission.json", kMission);

  // A: the controlling CUCS through the whole life of the mission.
  write_file(dir / "a.txt",
             "discover\n"
             "authorise 2 4\n"
             "expect-control yes\n"
             "fields 4\n"
             "upload " + (dir / "mission.json").string() + "\n"
             "mode waypoint\n"
             "waypoint 2\n"
             "wait-to 2 30\n"
             "wait-mode waypoint 10\n"
             "wait-passed 2 60\n"            // the commanded waypoint is reached
             "wait-alert Navigation 60\n"    // the scenario's GPS loss (failure timeline)
             "loiter type=circular radius=500 dir=cw\n"
             "mode loiter\n"
             "wait-mode loiter 10\n"
             "steer alt=1200 heading=90 speed=40\n"
             "mode fd\n"
             "wait-mode fd 10\n"
             "wait-heading 90 10 60\n"
             "fail electrical_failure\n"
             "wait-alert generator 20\n"
             "wait-control no 60\n"          // B overrides
             "wait-mode loiter 30\n"         // B's command took effect
             "acquire 2 4 60\n"              // control again once B has relinquished
             "expect-control yes\n"
             "download " + (dir / "downloaded.json").string() + "\n"
             "compare " + (dir / "mission.json").string() + "\n"
             "relinquish 4\n"
             "expect-control no\n"
             "status\n");
  // B: monitors, is refused every command while A controls, then overrides and relinquishes.
  write_file(dir / "b.txt",
             "discover\n"
             "monitor\n"
             "expect-control no\n"
             "wait-mode waypoint 30\n"
             "mode fd\n"
             "mode loiter\n"
             "waypoint 3\n"
             "steer alt=1500\n"
             "loiter radius=900\n"
             "fail engine_stop\n"
             "engine stop 0\n"
             "lights 0\n"
             "terminate arm\n"
             "sleep 1\n"
             "expect-mode waypoint\n"        // nothing B sent reached the vehicle
             "!upload " + (dir / "mission.json").string() + " 3\n"
             "wait-alert generator 90\n"     // A's injected failure reaches the monitor too
             "override 2 4\n"
             "expect-control yes\n"
             "mode loiter\n"
             "wait-mode loiter 10\n"
             "relinquish 4\n"
             "expect-control no\n");

  Child vsm = spawn(app("avsim-vsm"),
                    {(dir / "scenario.json").string(),
                     "--data=" + (test_paths::source_dir() / "data").string(), "--listen=127.0.0.1",
                     "--port=0", "--speed=10", "--wall-limit=150"},
                    dir / "vsm.out", dir / "vsm.err");
  // Its port, from "listening on 127.0.0.1:PORT".
  std::string port;
  const std::regex listening("listening on 127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 1500 && port.empty(); ++i) {  // building the world trims the aircraft
    std::smatch m;
    const std::string text = read_file(dir / "vsm.out");
    if (std::regex_search(text, m, listening)) port = m[1];
    int st = 0;
    if (::waitpid(vsm.pid, &st, WNOHANG) == vsm.pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  INFO("avsim-vsm stderr: " << read_file(dir / "vsm.err"));
  if (port.empty()) {
    ::kill(vsm.pid, SIGKILL);
    wait_for(vsm, 5);
  }
  REQUIRE(!port.empty());
  const std::string at = "--vsm=127.0.0.1:" + port;

  Child a = spawn(app("avsim-cucs"),
                  {at, "--cucs-id=0x0700FF01", "--script=" + (dir / "a.txt").string(),
                   "--wall-limit=120"},
                  dir / "a.out", dir / "a.err");
  Child b = spawn(app("avsim-cucs"),
                  {at, "--cucs-id=0x0700FF02", "--script=" + (dir / "b.txt").string(),
                   "--wall-limit=120"},
                  dir / "b.out", dir / "b.err");
  const bool a_done = wait_for(a, 130);
  const bool b_done = wait_for(b, 130);
  ::kill(vsm.pid, SIGTERM);
  const bool vsm_done = wait_for(vsm, 20);

  const std::string a_out = read_file(dir / "a.out"), b_out = read_file(dir / "b.out");
  const std::string vsm_out = read_file(dir / "vsm.out");
  INFO("CUCS A:\n" << a_out << read_file(dir / "a.err"));
  INFO("CUCS B:\n" << b_out << read_file(dir / "b.err"));
  INFO("avsim-vsm:\n" << vsm_out.substr(vsm_out.size() > 3000 ? vsm_out.size() - 3000 : 0));
  CHECK(a_done);
  CHECK(b_done);
  CHECK(a.status == 0);
  CHECK(b.status == 0);
  CHECK(count_of(a_out, "FAIL") == 0);
  CHECK(count_of(b_out, "FAIL") == 0);
  // The milestones, each printed once by A (29 commands) and B (23).
  CHECK(count_of(a_out, "OK ") == 29);
  // The field configuration is accepted only once a second request gave the same answers (a
  // clean link: exactly two requests).
  std::smatch fields;
  REQUIRE(std::regex_search(a_out, fields, std::regex("OK fields 4: responses=([0-9]+) fields=([0-9]+) requests=2 \\(confirmed\\)")));
  CHECK(std::stoi(fields[1]) == 12);
  CHECK(std::stoi(fields[2]) == 5);
  // A took control back after B relinquished, by asking again until granted (no guessed sleep).
  CHECK(a_out.find("OK acquire 2 4 60: control=yes requests=") != std::string::npos);
  CHECK(count_of(b_out, "OK ") == 23);
  CHECK(a_out.find("OK compare") != std::string::npos);
  // Downloaded back identical: every item and the Mission ID.
  CHECK(a_out.find("identical mission_id=APPS-TEST items=5") != std::string::npos);
  CHECK(a_out.find("OK wait-passed 2") != std::string::npos);
  // avsim-vsm stops cleanly on SIGTERM and counts what it refused B.
  CHECK(vsm_done);
  CHECK(vsm.status == 0);
  CHECK(vsm_out.find("(signal)") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(vsm_out, m, std::regex("refused=([0-9]+)")));
  // B's 9 commands and its upload (5 items + Load) were refused for not holding control: 15;
  // besides, only A's control requests made while B still held control (ControlDenied).
  std::smatch denied;
  const int control_denied = std::regex_search(vsm_out, denied, std::regex("ControlDenied=([0-9]+)"))
                                 ? std::stoi(denied[1]) : 0;
  CHECK(std::stoi(m[1]) == 15 + control_denied);
  CHECK(vsm_out.find("NotInControl=15") != std::string::npos);
  // The downloaded file holds the same 5 items as the uploaded one.
  CHECK(count_of(read_file(dir / "downloaded.json"), "\"type\"") == 5);
  if (!std::getenv("AVSIM_KEEP_TEST_DIR")) fs::remove_all(dir);
}

TEST_CASE("avsim-cucs and avsim-vsm refuse bad arguments with status 2", "[system][apps]") {
  if (!fs::exists(app("avsim-vsm")) || !fs::exists(app("avsim-cucs"))) FAIL("build the avsim-vsm and avsim-cucs targets first (ctest builds them first)");
  const fs::path dir = fs::temp_directory_path() / ("avsim_apps_args_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Case {
    fs::path exe;
    std::vector<std::string> args;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {app("avsim-cucs"), {"--port=70000"}, "--port"},
      {app("avsim-cucs"), {"--vsm=localhost"}, "--vsm"},
      {app("avsim-cucs"), {"--cucs-id=0"}, "--cucs-id"},
      {app("avsim-cucs"), {"--script=/nonexistent/x.txt"}, "--script"},
      {app("avsim-cucs"), {"--bogus"}, "bogus"},
      {app("avsim-cucs"), {"--codec={\"bogus\": 1}"}, "--codec.bogus"},
      {app("avsim-cucs"), {"--codec={\"loi_bits\": \"LevelMinusThree\"}"}, "--codec.loi_bits"},
      {app("avsim-cucs"), {"--codec=not json"}, "--codec"},
      {app("avsim-vsm"), {"--speed=0"}, "--speed"},
      {app("avsim-vsm"), {"--edition=4"}, "--edition"},
      {app("avsim-vsm"), {"--port=-1"}, "--port"},
  };
  int i = 0;
  for (const auto& c : cases) {
    Child r = run(c.exe, c.args, dir, "case" + std::to_string(i++), 20);
    const std::string err = read_file(r.err);
    INFO(c.exe.filename().string() << " " << c.args[0] << " -> " << err);
    CHECK(r.status == 2);
    CHECK(count_of(err, "\n") == 1);
    CHECK(err.find(c.mention) != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("avsim-vsm refuses bad scenario vsm settings and time limits, naming the file and key",
          "[system][apps]") {
  if (!fs::exists(app("avsim-vsm")) || !fs::exists(app("avsim-run"))) FAIL("build avsim-vsm and avsim-run first (ctest builds them first)");
  const fs::path dir = fs::temp_directory_path() / ("avsim_apps_vsm_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string good_vsm = R"("vsm": { "cucs_timeout_s": 30, "status_rates_hz": { "110": 5, "106": 5 } })";
  const std::string base = kScenario;
  REQUIRE(base.find(good_vsm) != std::string::npos);
  struct Case {
    std::string vsm;      // replaces the scenario's "vsm" section
    std::string mention;  // the error must name this
  };
  const std::vector<Case> cases = {
      {R"("vsm": { "port": 70000 })", "vsm.port: 70000 is outside [0, 65535]"},
      {R"("vsm": { "port": -1 })", "vsm.port: -1 is outside"},
      {R"("vsm": { "vsm_id": "0xZZ" })", "vsm.vsm_id: '0xZZ' is not an ID"},
      {R"("vsm": { "vsm_id": "0x1FFFFFFFF" })", "does not fit 32 bits"},
      {R"("vsm": { "status_rates_hz": { "abc": 5 } })", "vsm.status_rates_hz.abc: 'abc' is not a message type"},
      {R"("vsm": { "status_rates_hz": { "101": 1e9 } })", "vsm.status_rates_hz.101: 1e+09 is outside"},
      {R"("vsm": { "cucs_timeout_s": -1 })", "vsm.cucs_timeout_s: -1 is outside"},
      {R"("vsm": { "static_monitors": [ { "cucs_id": 5, "address": "nowhere" } ] })",
       "vsm.static_monitors[0].address"},
      {R"("vsm": { "codec": { "bogus": 1 } })", "vsm.codec.bogus: unknown key"},
      {R"("vsm": { "port": 1, "port": 2 })", "key \"port\" is given twice in vsm"},
      {R"("vsm": { "cucs_timeout_s": 1e400 })", "scenario.json: JSON parse error at byte"},
  };
  int i = 0;
  for (const auto& c : cases) {
    std::string text = base;
    text.replace(text.find(good_vsm), good_vsm.size(), c.vsm);
    const fs::path file = dir / "scenario.json";
    write_file(file, text);
    Child r = run(app("avsim-vsm"), {file.string(), "--data=" + (test_paths::source_dir() / "data").string(),
                                     "--port=0", "--wall-limit=5"},
                  dir, "vsm" + std::to_string(i++), 20);
    const std::string err = read_file(r.err);
    INFO(c.vsm << " -> " << err);
    CHECK(r.status == 1);
    CHECK(err.find(c.mention) != std::string::npos);
    CHECK(err.find("scenario.json") != std::string::npos);
    CHECK(read_file(r.out).find("listening") == std::string::npos);  // nothing started
  }
  // The codec's error names its key once ("vsm.codec.bogus", not "vsm.codec: vsm.codec.bogus").
  {
    std::string text = base;
    text.replace(text.find(good_vsm), good_vsm.size(), R"("vsm": { "codec": { "bogus": 1 } })");
    write_file(dir / "scenario.json", text);
    Child r = run(app("avsim-vsm"), {(dir / "scenario.json").string(), "--port=0", "--wall-limit=5",
                                     "--data=" + (test_paths::source_dir() / "data").string()},
                  dir, "codec-once", 20);
    CHECK(count_of(read_file(r.err), "vsm.codec") == 1);
  }
  // Time limits: nan, inf and absurd values are refused with status 2, not run for ever.
  for (const std::string bad : {"--end=nan", "--end=inf", "--end=1e300", "--end=-1", "--wall-limit=nan"}) {
    Child r = run(app("avsim-vsm"), {"--port=0", bad}, dir, "end", 20);
    INFO("avsim-vsm " << bad << " -> " << read_file(r.err));
    CHECK(r.status == 2);
    CHECK(read_file(r.err).find(bad.substr(0, bad.find('='))) != std::string::npos);
  }
  write_file(dir / "scenario.json", base);
  for (const std::string bad : {"--end=nan", "--end=inf", "--end=1e300", "--end=-5"}) {
    Child r = run(app("avsim-run"), {(dir / "scenario.json").string(), bad,
                                     "--data=" + (test_paths::source_dir() / "data").string()},
                  dir, "run-end", 20);
    INFO("avsim-run " << bad << " -> " << read_file(r.err));
    CHECK(r.status == 2);
    CHECK(read_file(r.err).find("--end=") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("the [U] codec options reach both apps: a non-default LOI bitmap on both ends works",
          "[system][apps]") {
  if (!fs::exists(app("avsim-vsm")) || !fs::exists(app("avsim-cucs"))) FAIL("build the avsim-vsm and avsim-cucs targets first (ctest builds them first)");
  const fs::path dir = fs::temp_directory_path() / ("avsim_apps_codec_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string scenario = kScenario;
  const std::string vsm_key = "\"vsm\": { ";
  const auto at_vsm = scenario.find(vsm_key);
  REQUIRE(at_vsm != std::string::npos);
  scenario.insert(at_vsm + vsm_key.size(),
                  "\"codec\": { \"loi_bits\": \"LevelMinusTwo\", \"edition25\": { \"idd_version\": \"2.5\" } }, ");
  write_file(dir / "scenario.json", scenario);
  write_file(dir / "a.txt", "discover\nauthorise 2 4\nexpect-control yes\nmode loiter\nwait-mode loiter 20\n");
  Child vsm = spawn(app("avsim-vsm"),
                    {(dir / "scenario.json").string(),
                     "--data=" + (test_paths::source_dir() / "data").string(), "--listen=127.0.0.1",
                     "--port=0", "--speed=5", "--wall-limit=60"},
                    dir / "vsm.out", dir / "vsm.err");
  std::string port;
  const std::regex listening("listening on 127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 1500 && port.empty(); ++i) {
    std::smatch m;
    const std::string text = read_file(dir / "vsm.out");
    if (std::regex_search(text, m, listening)) port = m[1];
    int st = 0;
    if (::waitpid(vsm.pid, &st, WNOHANG) == vsm.pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  INFO("avsim-vsm stderr: " << read_file(dir / "vsm.err"));
  if (port.empty()) {
    ::kill(vsm.pid, SIGKILL);
    wait_for(vsm, 5);
  }
  REQUIRE(!port.empty());
  Child a = run(app("avsim-cucs"),
                {"--vsm=127.0.0.1:" + port, "--script=" + (dir / "a.txt").string(),
                 "--codec={\"loi_bits\": \"LevelMinusTwo\"}", "--wall-limit=40"},
                dir, "a", 50);
  ::kill(vsm.pid, SIGTERM);
  wait_for(vsm, 20);
  const std::string a_out = read_file(a.out);
  INFO("avsim-cucs: " << a_out << read_file(a.err));
  CHECK(a.status == 0);
  CHECK(a_out.find("OK expect-control") != std::string::npos);
  CHECK(a_out.find("OK wait-mode loiter") != std::string::npos);
  CHECK(vsm.status == 0);
  fs::remove_all(dir);
}

TEST_CASE("avsim-vsm --edition 3 streams Ed 3 Inertial States (#4000) to a static monitor",
          "[system][apps]") {
  if (!fs::exists(app("avsim-vsm"))) FAIL("build the avsim-vsm target first (ctest builds them first)");
  const fs::path dir = fs::temp_directory_path() / ("avsim_apps_ed3_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  vsm::UdpOptions uo;
  uo.bind_address = "127.0.0.1";
  uo.port = 0;
  vsm::UdpTransport monitor{uo};
  std::string scenario = kScenario;
  const std::string vsm_key = "\"vsm\": { ";
  const auto at_vsm = scenario.find(vsm_key);
  REQUIRE(at_vsm != std::string::npos);
  scenario.insert(at_vsm + vsm_key.size(),
                  "\"edition\": \"3\", \"static_monitors\": [ { \"cucs_id\": \"0x0700FF10\", "
                  "\"address\": \"" + monitor.local_endpoint().to_string() + "\" } ], ");
  write_file(dir / "scenario.json", scenario);
  Child vsm = spawn(app("avsim-vsm"),
                    {(dir / "scenario.json").string(),
                     "--data=" + (test_paths::source_dir() / "data").string(), "--listen=127.0.0.1",
                     "--port=0", "--speed=1", "--wall-limit=60", "--quiet"},
                    dir / "vsm.out", dir / "vsm.err");
  vsm::Edition3Codec codec;
  vsm::Header h;
  vsm::Message m;
  std::map<std::uint32_t, int> types;  // Ed 3 message numbers received
  vsm::InertialStates last{};
  std::uint32_t source = 0;
  std::uint32_t destination = 0;
  for (int i = 0; i < 3000 && types[4000] < 5; ++i) {  // at most 60 s: trim, then 10 Hz
    (void)monitor.wait_readable(0.02);
    monitor.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
      codec.decode_datagram(d, h, m, [&](const vsm::FrameResult& r, const vsm::Header& fh,
                                         const vsm::Message& msg) {
        if (!r.ok()) return;
        ++types[vsm::message_info(vsm::kind_of(msg)).edition3_type];
        if (const auto* s = std::get_if<vsm::InertialStates>(&msg)) {
          last = *s;
          source = fh.vehicle_id;
          destination = fh.cucs_id;
        }
      });
    }, 64);
  }
  ::kill(vsm.pid, SIGTERM);
  wait_for(vsm, 20);
  INFO("avsim-vsm: " << read_file(dir / "vsm.out") << read_file(dir / "vsm.err"));
  CHECK(types[4000] >= 5);
  CHECK(types[3002] >= 1);  // the other Ed 3 messages with public tables come too
  CHECK(types[3009] >= 1);
  CHECK(types[3010] >= 1);
  CHECK(types.size() == 4);  // and nothing else: no Ed 2-only message is sent on an Ed 3 link
  CHECK(source == 0x07000101u);
  CHECK(destination == 0x0700FF10u);
  // The scenario starts at 47.0 N 8.0 E, 1000 m: within a few km / 200 m after a few seconds
  // (BAM4 LSB ~ 1.5e-9 rad; the vehicle flies north at ~42 m/s).
  CHECK(last.latitude_rad * 180.0 / 3.141592653589793 == Approx(47.0).margin(0.05));
  CHECK(last.longitude_rad * 180.0 / 3.141592653589793 == Approx(8.0).margin(0.05));
  CHECK(last.altitude_m == Approx(1000.0).margin(200.0));
  CHECK(vsm.status == 0);
  fs::remove_all(dir);
}
