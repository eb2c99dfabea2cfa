// Soak benchmark (not a test): avsim-vsm (a child process, real time, 127.0.0.1) flies 100
// tactical_uav loitering in a row; 10 CUCS in this process (libvsm's CucsClient, one socket
// each) take control of 10 vehicles each and, for the whole run, every second ask each of their
// vehicles for control again (a #1 answered by the VSM with #21 at once: the command latency is
// the time to that answer) and every 5 s send it a steering command (#43, altitude 900/1000 m).
// Every window (default 60 s) prints: avsim-vsm's RSS and CPU (of one core), the Inertial States
// (#101) received per second, their loss (gaps in the per-CUCS Message Instance IDs, which
// avsim-vsm numbers one by one), the command latency percentiles, the datagrams this side sent,
// and whether every CUCS still holds control of its 10 vehicles. At the end: the first and last
// window side by side, and avsim-vsm's own summary line.
//
// Usage: vsm_soak_bench [--minutes=M (default 60)] [--window=S (default 60)]
//                       [--vsm=PATH (default: the build's avsim-vsm)] [--data=DIR]
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/udp_transport.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kVehicles = 100;
constexpr int kCucs = 10;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

/// User + system CPU time of a process [s].
double cpu_s(pid_t pid) {
  const std::string s = read_file("/proc/" + std::to_string(pid) + "/stat");
  const auto close = s.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream in(s.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p / 100.0 * v.size())));
  return v[i];
}

struct Window {
  double t0{0}, t1{0};
  long rss_kb{0};
  double cpu_pct{0};
  std::uint64_t inertial{0}, inertial_lost{0};
  std::vector<double> latency_s;
  std::uint64_t unanswered{0};
  bool all_in_control{false};
  std::uint64_t sent{0};

  void print(const char* label) const {
    const double dt = t1 - t0;
    const double loss = inertial + inertial_lost ? 100.0 * inertial_lost / double(inertial + inertial_lost) : 0.0;
    std::printf("%-6s t=%7.0f..%7.0f s  rss=%6.1f MB  cpu=%5.1f %%  #101=%7.1f/s  loss=%.3f %%  "
                "latency ms p50=%.2f p95=%.2f p99=%.2f max=%.2f (n=%zu, unanswered=%llu)  "
                "control=%s  sent=%.0f/s\n",
                label, t0, t1, rss_kb / 1024.0, cpu_pct, inertial / dt, loss,
                1e3 * percentile(latency_s, 50), 1e3 * percentile(latency_s, 95),
                1e3 * percentile(latency_s, 99), 1e3 * percentile(latency_s, 100), latency_s.size(),
                static_cast<unsigned long long>(unanswered), all_in_control ? "all" : "LOST",
                sent / dt);
    std::fflush(stdout);
  }
};

struct Cucs {
  std::unique_ptr<vsm::UdpTransport> udp;
  std::unique_ptr<vsm::CucsClient> client;
  std::vector<std::uint32_t> vehicles;
  std::map<std::uint32_t, double> asked_at;                 // pending #1 -> its send time
  std::uint32_t last_instance_101{0};  // the VSM numbers per CUCS and type (all its vehicles)
};

}  // namespace

int main(int argc, char** argv) {
  double minutes = 60, window_s = 60;
  std::string vsm_exe, data_dir;
#ifdef AVSIM_VSM_EXE
  vsm_exe = AVSIM_VSM_EXE;
  data_dir = AVSIM_DATA_DIR;
#endif
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* key) -> const char* {
      const std::string k = std::string(key) + "=";
      return a.rfind(k, 0) == 0 ? argv[i] + k.size() : nullptr;
    };
    if (const char* v = value("--minutes")) minutes = std::atof(v);
    else if (const char* v = value("--window")) window_s = std::atof(v);
    else if (const char* v = value("--vsm")) vsm_exe = v;
    else if (const char* v = value("--data")) data_dir = v;
    else {
      std::fprintf(stderr, "vsm_soak_bench: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (!(minutes > 0 && minutes <= 24 * 60) || !(window_s >= 5 && window_s <= 3600) ||
      vsm_exe.empty() || !fs::exists(vsm_exe)) {
    std::fprintf(stderr, "vsm_soak_bench: --minutes in (0, 1440], --window in [5, 3600], --vsm=avsim-vsm\n");
    return 2;
  }
  vsm::set_log_level(vsm::LogLevel::Error);

  const fs::path dir = fs::temp_directory_path() / ("avsim_soak_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.json")
      << "{ \"name\": \"soak\", \"end_s\": 600, \"vehicles\": [ { \"id\": \"uav\", \"count\": " << kVehicles
      << ", \"spacing\": { \"east_m\": 3000 }, \"initial\": { \"latitude_deg\": 47, \"longitude_deg\": 8,"
         " \"altitude_m\": 1000, \"airspeed_m_s\": 40 }, \"loiter\": { \"radius_m\": 500 } } ] }\n";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = (dir / "vsm.out").string(), err = (dir / "vsm.err").string();
    (void)!std::freopen(out.c_str(), "w", stdout);
    (void)!std::freopen(err.c_str(), "w", stderr);
    const std::string scenario = (dir / "scenario.json").string(), data = "--data=" + data_dir;
    ::execl(vsm_exe.c_str(), vsm_exe.c_str(), scenario.c_str(), data.c_str(), "--listen=127.0.0.1",
            "--port=0", "--end=0", static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  auto finish = [&](int code) {
    ::kill(pid, SIGTERM);
    int st = 0;
    ::waitpid(pid, &st, 0);
    const std::string out = read_file(dir / "vsm.out");
    const auto stopped = out.find("avsim-vsm: stopped");
    if (stopped != std::string::npos) std::printf("%s", out.substr(stopped).c_str());
    if (code != 0) std::fprintf(stderr, "avsim-vsm stderr:\n%s", read_file(dir / "vsm.err").c_str());
    fs::remove_all(dir);
    return code;
  };
  std::string port;
  const std::regex listening("listening on 127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 6000 && port.empty(); ++i) {
    std::smatch m;
    const std::string text = read_file(dir / "vsm.out");
    if (std::regex_search(text, m, listening)) port = m[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (port.empty()) {
    std::fprintf(stderr, "vsm_soak_bench: avsim-vsm did not start listening\n");
    return finish(1);
  }

  std::vector<Cucs> cucs(kCucs);
  Window w;
  for (int c = 0; c < kCucs; ++c) {
    vsm::UdpOptions o;
    o.bind_address = "127.0.0.1";
    o.port = 0;
    cucs[c].udp = std::make_unique<vsm::UdpTransport>(o);
    vsm::CucsClientConfig cc;
    cc.cucs_id = 0x0700FF01 + static_cast<std::uint32_t>(c);
    cc.vsm = vsm::Endpoint::parse("127.0.0.1:" + port);
    cucs[c].client = std::make_unique<vsm::CucsClient>(cc, *cucs[c].udp);
    Cucs* self = &cucs[c];
    cucs[c].client->set_message_handler([self, &w](const vsm::Header& h, const vsm::Message& m) {
      const auto kind = vsm::kind_of(m);
      if (kind == vsm::MessageKind::VsmAuthorisationResponse) {
        if (auto it = self->asked_at.find(h.vehicle_id); it != self->asked_at.end()) {
          w.latency_s.push_back(wall_s() - it->second);
          self->asked_at.erase(it);
        }
      } else if (kind == vsm::MessageKind::InertialStates) {
        ++w.inertial;
        std::uint32_t& last = self->last_instance_101;
        if (last != 0 && h.instance_id > last + 1) w.inertial_lost += h.instance_id - last - 1;
        if (h.instance_id > last) last = h.instance_id;
      }
    });
  }
  auto poll_all = [&](int timeout_ms) {
    std::vector<pollfd> fds;
    for (auto& c : cucs) fds.push_back({c.udp->native_handle(), POLLIN, 0});
    (void)::poll(fds.data(), fds.size(), timeout_ms);
    const double now = wall_s();
    for (auto& c : cucs) c.client->poll(now);
  };
  // Discovery: every CUCS learns all vehicles; CUCS k takes vehicles 10k .. 10k+9 (sorted IDs).
  // A bounded VSM answers a CUCS not yet established with at most the bytes it sent (one Vehicle
  // ID per discovery datagram): discovery is repeated until every vehicle is known.
  const double discover_until = wall_s() + 120;
  double next_discovery = 0;
  while (wall_s() < discover_until) {
    if (wall_s() >= next_discovery) {
      for (auto& c : cucs) {
        if (c.client->vehicles().size() < kVehicles) c.client->discover(wall_s());
      }
      next_discovery = wall_s() + 0.1;
    }
    poll_all(10);
    bool all = true;
    for (auto& c : cucs) all = all && c.client->vehicles().size() >= kVehicles;
    if (all) break;
  }
  std::vector<std::uint32_t> ids;
  for (const auto& [id, v] : cucs[0].client->vehicles()) ids.push_back(id);
  if (ids.size() < kVehicles) {
    std::fprintf(stderr, "vsm_soak_bench: discovered %zu of %d vehicles\n", ids.size(), kVehicles);
    return finish(1);
  }
  vsm::LoiSet levels;
  levels.add(2);
  levels.add(4);
  for (int c = 0; c < kCucs; ++c) {
    for (int k = 0; k < kVehicles / kCucs; ++k) cucs[c].vehicles.push_back(ids[c * (kVehicles / kCucs) + k]);
  }
  auto all_in_control = [&] {
    for (auto& c : cucs)
      for (auto id : c.vehicles)
        if (!c.client->in_control(id)) return false;
    return true;
  };
  for (auto& c : cucs)
    for (auto id : c.vehicles)
      c.client->request_loi(id, levels, vsm::ControlledStationMode::RequestControl, {}, wall_s());
  const double control_until = wall_s() + 30;
  while (!all_in_control() && wall_s() < control_until) poll_all(10);
  if (!all_in_control()) {
    std::fprintf(stderr, "vsm_soak_bench: not every CUCS got control of its vehicles\n");
    return finish(1);
  }
  std::printf("vsm_soak_bench: %d vehicles, %d CUCS in control of %d each; %.0f min, windows of %.0f s\n",
              kVehicles, kCucs, kVehicles / kCucs, minutes, window_s);

  const double start = wall_s();
  const double end = start + minutes * 60.0;
  double next_ask = start, next_steer = start, window_end = start + window_s;
  w.t0 = 0;
  double cpu0 = cpu_s(pid);
  std::vector<Window> windows;
  bool high = false;
  while (true) {
    poll_all(5);
    const double now = wall_s();
    if (now >= next_ask) {
      for (auto& c : cucs) {
        for (auto id : c.vehicles) {
          if (c.asked_at.count(id)) ++w.unanswered;  // the previous one never came back
          c.asked_at[id] = wall_s();
          c.client->request_loi(id, levels, vsm::ControlledStationMode::RequestControl, {}, wall_s());
          ++w.sent;
        }
      }
      next_ask += 1.0;
    }
    if (now >= next_steer) {
      high = !high;
      vsm::VehicleSteeringCommand cmd;
      cmd.altitude_command_type = vsm::AltitudeCommandType::Altitude;
      cmd.altitude_type = vsm::AltitudeType::Wgs84;
      cmd.commanded_altitude_m = high ? 1000.0 : 900.0;
      for (auto& c : cucs)
        for (auto id : c.vehicles) {
          (void)c.client->send(id, cmd, wall_s());
          ++w.sent;
        }
      next_steer += 5.0;
    }
    if (now >= window_end || now >= end) {
      const double cpu1 = cpu_s(pid);
      w.t1 = now - start;
      w.rss_kb = rss_kb(pid);
      w.cpu_pct = 100.0 * (cpu1 - cpu0) / (w.t1 - w.t0);
      w.all_in_control = all_in_control();
      w.print("window");
      windows.push_back(w);
      const double t1 = w.t1;
      w = Window{};
      w.t0 = t1;
      cpu0 = cpu1;
      window_end += window_s;
      if (now >= end) break;
    }
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      std::fprintf(stderr, "vsm_soak_bench: avsim-vsm exited early\n%s", read_file(dir / "vsm.err").c_str());
      return 1;
    }
  }
  std::printf("--- first and last window\n");
  windows.front().print("start");
  windows.back().print("end");
  return finish(0);
}
