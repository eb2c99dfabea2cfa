// avsim-vsm's control channel (--control, docs/avsim-vsm.md "Control channel") end to end over
// loopback: a test client sends the line protocol over TCP while a static monitor receives the
// VSM's telemetry (Inertial States #101 and Engine Operating States #105 at 10 Hz). Paused: the
// position and the time stamps in the telemetry stay fixed while the VSM keeps sending; step N
// advances exactly N frames; move puts a vehicle elsewhere keeping its clock; an injected engine
// stop shows as a stopped engine in #105; added and removed vehicles appear in and leave the
// telemetry; record writes a pcap.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "test_paths.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/pcap.hpp"
#include "vsm/udp_transport.hpp"

namespace fs = std::filesystem;
using system_test::Child;

namespace {

fs::path vsm_exe() { return test_paths::binary_dir() / "apps" / "avsim-vsm" / "avsim-vsm"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One TCP connection speaking the control protocol: a line out, its reply line back.
class ControlLink {
 public:
  explicit ControlLink(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<std::uint16_t>(port));
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
    timeval tv{10, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~ControlLink() { ::close(fd_); }
  ControlLink(const ControlLink&) = delete;
  ControlLink& operator=(const ControlLink&) = delete;
  bool connected() const { return connected_; }
  std::string ask(const std::string& line) {
    const std::string l = line + "\n";
    if (::send(fd_, l.data(), l.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(l.size())) return "(send failed)";
    for (;;) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        std::string r = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return r;
      }
      char b[4096];
      const ssize_t n = ::recv(fd_, b, sizeof b, 0);
      if (n <= 0) return "(no reply)";
      buffer_.append(b, static_cast<std::size_t>(n));
    }
  }
  nlohmann::json status() {
    const std::string r = ask("status");
    REQUIRE(r.rfind("ok {", 0) == 0);
    return nlohmann::json::parse(r.substr(3));
  }

 private:
  int fd_{-1};
  bool connected_{false};
  std::string buffer_;
};

// Telemetry frames the monitor decoded, with their header.
struct Frame {
  vsm::Header header;
  vsm::Message message;
};

std::vector<Frame> receive_for(vsm::UdpTransport& t, double seconds) {
  std::vector<Frame> out;
  vsm::Edition25Codec codec;
  vsm::Header h;
  vsm::Message m;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  do {
    (void)t.wait_readable(0.02);
    t.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
      codec.decode_datagram(d, h, m, [&](const vsm::FrameResult& r, const vsm::Header& fh, const vsm::Message& msg) {
        if (r.ok()) out.push_back({fh, msg});
      });
    }, 1024);
  } while (std::chrono::steady_clock::now() < end);
  return out;
}

template <class T>
std::vector<std::pair<vsm::Header, T>> only(const std::vector<Frame>& frames) {
  std::vector<std::pair<vsm::Header, T>> out;
  for (const Frame& f : frames) {
    if (const T* x = std::get_if<T>(&f.message)) out.emplace_back(f.header, *x);
  }
  return out;
}

}  // namespace

TEST_CASE("avsim-vsm --control: pause freezes the vehicles and the time stamps, step N advances N "
          "frames, an injected failure shows in the telemetry", "[system][control]") {
  if (!fs::exists(vsm_exe())) FAIL("build the avsim-vsm target first (ctest builds it first)");
  test_paths::ScratchDir dir{"avsim_control"};
  vsm::UdpOptions uo;
  uo.bind_address = "127.0.0.1";
  uo.port = 0;
  vsm::UdpTransport monitor{uo};
  const std::string scenario =
      R"({ "name": "control-test", "seed": 3, "step_s": 0.02, "vehicles": [
           { "id": "uav-0", "aircraft": "tactical_uav", "config": "vehicles/tactical_uav.json",
             "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                          "airspeed_m_s": 41.7, "heading_deg": 0 } } ],
         "vsm": { "status_rates_hz": { "101": 10, "105": 10 },
                  "static_monitors": [ { "cucs_id": "0x0700FF10", "address": ")" +
      monitor.local_endpoint().to_string() + R"(" } ] } })";
  dir.write("scenario.json", scenario);
  Child vsm(vsm_exe(), {(dir.path / "scenario.json").string(), "--data=" + (test_paths::source_dir() / "data").string(),
             "--listen=127.0.0.1", "--port=0", "--control=localhost:0", "--wall-limit=60", "--quiet"},
            dir.path);
  int port = -1;
  for (int i = 0; i < 3000 && port < 0 && !vsm.finished(); ++i) {
    std::smatch m;
    const std::string text = slurp(vsm.out);
    if (std::regex_search(text, m, std::regex("control channel on 127\\.0\\.0\\.1:([0-9]+)"))) port = std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  INFO("avsim-vsm: " << slurp(vsm.out) << slurp(dir.path / "vsm.err"));
  REQUIRE(port > 0);
  ControlLink link{port};
  REQUIRE(link.connected());

  // Running: the telemetry moves.
  const std::vector<Frame> running = receive_for(monitor, 1.0);
  const auto moving = only<vsm::InertialStates>(running);
  REQUIRE(moving.size() >= 5);
  CHECK(moving.back().second.latitude_rad != moving.front().second.latitude_rad);

  // Paused: no vehicle moves and the time stamps stay, while #101 keeps coming at 10 Hz.
  const std::string paused_reply = link.ask("pause");
  CHECK(paused_reply.rfind("ok paused at", 0) == 0);
  const nlohmann::json s0 = link.status();
  CHECK(s0["paused"] == true);
  (void)receive_for(monitor, 0.15);  // frames sent before the pause took effect
  const auto frozen = only<vsm::InertialStates>(receive_for(monitor, 1.5));
  CHECK(frozen.size() >= 10);
  std::set<double> lats, alts, stamps;
  for (const auto& [h, s] : frozen) {
    REQUIRE(std::isfinite(s.latitude_rad));
    lats.insert(s.latitude_rad);
    alts.insert(s.altitude_m);
    stamps.insert(h.time_s);
  }
  CHECK(lats.size() == 1);
  CHECK(alts.size() == 1);
  CHECK(stamps.size() == 1);
  const nlohmann::json s1 = link.status();
  CHECK(s1["frames"] == s0["frames"]);
  CHECK(s1["vehicles"][0]["latitude_deg"] == s0["vehicles"][0]["latitude_deg"]);

  // step N: exactly N frames, still paused.
  CHECK(link.ask("step 25").rfind("ok stepped 25 frame(s)", 0) == 0);
  const nlohmann::json s2 = link.status();
  CHECK(s2["frames"].get<std::uint64_t>() == s1["frames"].get<std::uint64_t>() + 25);
  CHECK(s2["time_s"].get<double>() == Approx(s1["time_s"].get<double>() + 0.5).margin(1e-9));
  CHECK(s2["paused"] == true);
  CHECK(s2["vehicles"][0]["latitude_deg"].get<double>() > s1["vehicles"][0]["latitude_deg"].get<double>());
  CHECK(link.ask("step 0").rfind("error step:", 0) == 0);

  // move: in place, while paused. The clock, the frame count, the speed and the Vehicle ID stay;
  // the place and heading are the new ones, in the status and in the telemetry at once.
  const double tas_before = s2["vehicles"][0]["true_airspeed_m_s"].get<double>();
  CHECK(link.ask("move uav-0 47.2 8.1 1500 90").rfind("ok uav-0 moved to 47.200000 8.100000 1500.0 m at", 0) == 0);
  const nlohmann::json s3 = link.status();
  CHECK(s3["frames"] == s2["frames"]);
  CHECK(s3["time_s"].get<double>() == s2["time_s"].get<double>());
  CHECK(s3["vehicles"][0]["time_s"].get<double>() == s2["vehicles"][0]["time_s"].get<double>());
  CHECK(s3["vehicles"][0]["vehicle_id"] == s2["vehicles"][0]["vehicle_id"]);
  CHECK(s3["vehicles"][0]["latitude_deg"].get<double>() == Approx(47.2).margin(1e-9));
  CHECK(s3["vehicles"][0]["longitude_deg"].get<double>() == Approx(8.1).margin(1e-9));
  CHECK(s3["vehicles"][0]["altitude_msl_m"].get<double>() == Approx(1500.0).margin(1e-6));
  CHECK(s3["vehicles"][0]["heading_deg"].get<double>() == Approx(90.0).margin(1e-6));
  CHECK(s3["vehicles"][0]["true_airspeed_m_s"].get<double>() == Approx(tas_before).margin(0.5));
  (void)receive_for(monitor, 0.15);
  const auto moved = only<vsm::InertialStates>(receive_for(monitor, 0.5));
  REQUIRE(!moved.empty());
  CHECK(moved.back().second.latitude_rad == Approx(47.2 * M_PI / 180.0).margin(1e-4));
  CHECK(moved.back().second.altitude_m == Approx(1500.0).margin(30.0));
  CHECK(moved.back().first.time_s == Approx(frozen.back().first.time_s).margin(1e-9));  // still frozen
  // it flies on from there (east at about its speed), its clock going on, not restarting
  CHECK(link.ask("step 50").rfind("ok stepped 50 frame(s)", 0) == 0);
  const nlohmann::json s4 = link.status();
  CHECK(s4["vehicles"][0]["time_s"].get<double>() == Approx(s3["vehicles"][0]["time_s"].get<double>() + 1.0).margin(1e-9));
  const double east_m = (s4["vehicles"][0]["longitude_deg"].get<double>() - 8.1) * M_PI / 180.0 * 6.371e6 *
                        std::cos(47.2 * M_PI / 180.0);
  CHECK(east_m == Approx(tas_before).margin(8.0));
  CHECK(std::abs(s4["vehicles"][0]["altitude_msl_m"].get<double>() - 1500.0) < 20.0);
  CHECK(link.ask("move uav-0 95 8.1 1500").rfind("error move:", 0) == 0);
  CHECK(link.ask("move nobody 47 8 1500").rfind("error no vehicle 'nobody'", 0) == 0);
  CHECK(link.status()["vehicles"][0]["latitude_deg"] == s4["vehicles"][0]["latitude_deg"]);

  // A failure injected shows in the telemetry: the engine is reported stopped.
  CHECK(link.ask("resume").rfind("ok running", 0) == 0);
  const auto before = only<vsm::EngineOperatingStates>(receive_for(monitor, 0.6));
  REQUIRE(!before.empty());
  CHECK(before.back().second.engine_status == vsm::EngineStatus::Running);
  CHECK(link.ask("fail uav-0 engine_stop").rfind("ok uav-0: EngineStop injected", 0) == 0);
  const auto after = only<vsm::EngineOperatingStates>(receive_for(monitor, 1.0));
  REQUIRE(!after.empty());
  CHECK(after.back().second.engine_status == vsm::EngineStatus::Stopped);
  CHECK(link.status()["vehicles"][0]["failures"] == nlohmann::json::array({"EngineStop"}));
  CHECK(link.ask("fail uav-0 no_such_failure").rfind("error fail: unknown failure kind", 0) == 0);
  CHECK(link.ask("clear uav-0 engine_stop").rfind("error clear: EngineStop is permanent", 0) == 0);

  // Add a vehicle: its telemetry arrives under the next Vehicle ID; remove it: it stops.
  CHECK(link.ask("add uav-9 tactical_uav 47.05 8.05 1200 40 90").rfind("ok added uav-9", 0) == 0);
  const auto two = only<vsm::InertialStates>(receive_for(monitor, 0.8));
  std::set<std::uint32_t> ids;
  for (const auto& [h, s] : two) ids.insert(h.vehicle_id);
  CHECK(ids == std::set<std::uint32_t>{0x07000101u, 0x07000102u});
  CHECK(link.ask("remove uav-9").rfind("ok removed uav-9", 0) == 0);
  (void)receive_for(monitor, 0.15);
  ids.clear();
  for (const auto& [h, s] : only<vsm::InertialStates>(receive_for(monitor, 0.6))) ids.insert(h.vehicle_id);
  CHECK(ids == std::set<std::uint32_t>{0x07000101u});
  CHECK(link.ask("remove uav-9").rfind("error no vehicle 'uav-9'", 0) == 0);

  // Wind and speed take effect; record start/stop writes a pcap of what was sent meanwhile.
  CHECK(link.ask("wind 270 12") == "ok wind from 270.0 deg at 12.0 m/s");
  CHECK(link.status()["wind"]["speed_m_s"].get<double>() == 12.0);
  CHECK(link.ask("speed 2") == "ok speed x2.000");
  const fs::path pcap = dir.path / "control.pcap";
  CHECK(link.ask("record " + pcap.string()) == "ok recording to " + pcap.string());
  (void)receive_for(monitor, 0.6);
  const std::string rec = link.ask("record stop");
  CHECK(rec.rfind("ok recorded ", 0) == 0);
  const std::vector<vsm::PcapPacket> packets = vsm::read_pcap(pcap.string());
  CHECK(packets.size() >= 3);
  CHECK(rec.find("ok recorded " + std::to_string(packets.size()) + " datagrams") == 0);

  // flightgear HOST:PORT VEHICLE: native-fdm packets (408 bytes, version 24) from now on.
  vsm::UdpTransport fg{uo};
  const std::string fg_at = fg.local_endpoint().to_string();
  CHECK(link.ask("flightgear " + fg_at + " uav-0") == "ok sending uav-0 to FlightGear at " + fg_at + " (native-fdm, 30 Hz)");
  CHECK(link.ask("flightgear " + fg_at + " nobody").rfind("error no vehicle 'nobody'", 0) == 0);
  std::vector<std::vector<std::uint8_t>> fg_packets;
  const auto fg_end = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
  while (std::chrono::steady_clock::now() < fg_end) {
    (void)fg.wait_readable(0.02);
    fg.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) { fg_packets.emplace_back(d.begin(), d.end()); },
               256);
  }
  REQUIRE(fg_packets.size() >= 10);  // 30 per simulated second at speed 2, over 0.6 s
  CHECK(fg_packets.back().size() == 408);
  CHECK(fg_packets.back()[3] == 24);

  CHECK(link.ask("bogus").rfind("error unknown command 'bogus'", 0) == 0);
  CHECK(link.ask("stop").rfind("ok stopping", 0) == 0);
  vsm.wait(20);
  CHECK(vsm.status == 0);
  CHECK(slurp(vsm.out).find("(control: stop)") != std::string::npos);
}

TEST_CASE("avsim-vsm --console takes the same commands on standard input", "[system][control]") {
  if (!fs::exists(vsm_exe())) FAIL("build the avsim-vsm target first (ctest builds it first)");
  test_paths::ScratchDir dir{"avsim_console"};
  const fs::path out = dir.path / "out";
  const std::string scenario = (test_paths::source_dir() / "data" / "scenarios" / "default.json").string();
  const std::string cmd = "printf 'pause\\nstep 5\\n# a comment\\n\\nbogus\\nstop\\n' | '" + vsm_exe().string() +
                          "' '" + scenario + "' --port=0 --console --quiet --wall-limit=20 > '" + out.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 0);
  const std::string text = slurp(out);
  INFO(text);
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("\nok paused at t=[0-9.]+ s frame=([0-9]+)\nok stepped 5 frame\\(s\\), "
                                                "paused at t=[0-9.]+ s frame=([0-9]+)\nerror unknown command 'bogus' "
                                                "\\(help lists them\\)\nok stopping at t=[0-9.]+ s frame=([0-9]+)\n")));
  CHECK(std::stoi(m[2]) == std::stoi(m[1]) + 5);  // paused: nothing but the 5 frames
  CHECK(m[3] == m[2]);
  CHECK(text.find(" (control: stop)") != std::string::npos);
}
