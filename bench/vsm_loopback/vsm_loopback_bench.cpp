// 100 vehicles behind one VSM report Inertial States at 10 Hz to 10 CUCS over UDP on 127.0.0.1.
// Every CUCS monitors every vehicle and controls ten of them, sending one steering command every
// 10 ms. Two threads: the VSM loop and the CUCS loop (all ten clients). Both are event-driven:
// the VSM loop calls Vsm::service_wait(), which sleeps in poll(2) on its socket until a datagram
// arrives or the next status message is due; the CUCS loop sleeps in poll(2) on its ten sockets
// until one is readable or the next command is due. Prints, from one run: status frames sent and
// received (loss) and the command-to-vehicle latency (median, p90, p99, max): from the CUCS
// handing the datagram to its socket to the VSM loop seeing the command stored in the vehicle.
//
// Usage: vsm_loopback_bench [seconds (default 3)] [--spin]
//   --spin: the VSM loop calls service() without waiting (the session-1 loop), for comparison.
#include <poll.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <ctime>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/simple_vehicle.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr int kVehicles = 100;
constexpr int kCucs = 10;
constexpr double kRateHz = 10.0;
constexpr std::uint32_t kVehicleBase = 0x07000100;
constexpr std::uint32_t kCucsBase = 0x0700FF00;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
std::int64_t mono_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

vsm::UdpOptions loopback() {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  o.receive_buffer_bytes = 8 << 20;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0;
  bool spin = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--spin") == 0) {
      spin = true;
      continue;
    }
    seconds = std::atof(argv[i]);
    if (!(seconds > 0.0 && seconds <= 60.0)) {
      std::fprintf(stderr, "vsm_loopback_bench: seconds must be in (0, 60], got '%s'\n", argv[i]);
      return 2;
    }
  }
  vsm::set_log_level(vsm::LogLevel::Error);

  vsm::UdpTransport vsm_udp{loopback()};
  vsm::VsmConfig cfg;
  cfg.cucs_timeout_s = 10.0;
  cfg.status_messages_per_poll = spin ? 0 : 50;  // bursts of 1000 due reports go out in parts
  vsm::Vsm core{cfg, vsm_udp};
  std::vector<std::unique_ptr<vsm::SimpleVehicle>> vehicles;
  for (int i = 0; i < kVehicles; ++i) {
    vehicles.push_back(std::make_unique<vsm::SimpleVehicle>(
        vsm::SimpleVehicle::default_identity(kVehicleBase + static_cast<std::uint32_t>(i))));
    vsm::VehicleConfig vc;
    vc.status_rates_hz = {{101, kRateHz}};
    core.add_vehicle(*vehicles.back(), vc);
  }
  std::vector<std::unique_ptr<vsm::UdpTransport>> udps;
  std::vector<std::unique_ptr<vsm::CucsClient>> clients;
  for (int c = 0; c < kCucs; ++c) {
    udps.push_back(std::make_unique<vsm::UdpTransport>(loopback()));
    vsm::CucsClientConfig cc;
    cc.cucs_id = kCucsBase + static_cast<std::uint32_t>(c + 1);
    cc.vsm = vsm_udp.local_endpoint();
    clients.push_back(std::make_unique<vsm::CucsClient>(cc, *udps.back()));
  }

  // Authorise single-threaded: CUCS c controls vehicles 10c..10c+9 and monitors the rest.
  for (int c = 0; c < kCucs; ++c) {
    for (int v = 0; v < kVehicles; ++v) {
      vsm::LoiSet l;
      l.add(2);
      if (v / (kVehicles / kCucs) == c) l.add(4);
      clients[c]->request_loi(kVehicleBase + static_cast<std::uint32_t>(v), l,
                              vsm::ControlledStationMode::RequestControl, {}, wall_s());
    }
  }
  // Until every CUCS is established (VsmConfig::establish_s of keep-alives), and at least 0.2 s.
  for (int i = 0; i < 200 || (core.pending_cucs_count() > 0 && i < 5000); ++i) {
    core.service(wall_s());
    for (auto& c : clients) c->poll(wall_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int controlled = 0;
  for (int v = 0; v < kVehicles; ++v) {
    controlled += core.controller(kVehicleBase + static_cast<std::uint32_t>(v)) ? 1 : 0;
  }
  if (controlled != kVehicles) {
    std::fprintf(stderr, "vsm_loopback_bench: only %d of %d vehicles under control\n", controlled,
                 kVehicles);
    return 1;
  }

  const std::uint64_t frames_out_0 = core.stats().frames_out;
  const std::uint64_t send_fail_0 = core.stats().send_failures;
  std::uint64_t received_0 = 0;
  for (auto& c : clients) {
    for (const auto& [id, v] : c->vehicles()) {
      for (const auto& [k, n] : v.counts) received_0 += n;
    }
  }

  const std::size_t max_commands = static_cast<std::size_t>(seconds * 100.0 * kCucs) + 1000;
  std::vector<std::atomic<std::int64_t>> sent_ns(max_commands);
  for (auto& s : sent_ns) s.store(0);
  std::atomic<bool> stop_commands{false};
  std::atomic<bool> stop_vsm{false};
  std::atomic<std::size_t> commands_sent{0};
  std::vector<double> latencies_us;
  latencies_us.reserve(max_commands);

  double vsm_cpu_s = 0.0;
  std::thread vsm_thread([&] {
    std::vector<double> last_seen(kVehicles, -1.0);
    while (!stop_vsm.load()) {
      if (spin) {
        core.service(wall_s());
      } else {
        core.service_wait(wall_s, 0.02);  // wakes for a datagram or the next status message
      }
      const std::int64_t now = mono_ns();
      for (int v = 0; v < kVehicles; ++v) {
        const auto& s = vehicles[static_cast<std::size_t>(v)]->last_steering();
        if (!s || s->commanded_altitude_m == last_seen[static_cast<std::size_t>(v)]) continue;
        last_seen[static_cast<std::size_t>(v)] = s->commanded_altitude_m;
        const auto seq = static_cast<std::size_t>(s->commanded_altitude_m);
        if (seq < sent_ns.size() && sent_ns[seq].load() != 0) {
          latencies_us.push_back(static_cast<double>(now - sent_ns[seq].load()) / 1000.0);
        }
      }
    }
    timespec cpu{};
    if (::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu) == 0) {
      vsm_cpu_s = static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec);
    }
  });

  std::thread cucs_thread([&] {
    double next_command = wall_s();
    std::size_t seq = 1;
    int round = 0;
    std::vector<pollfd> fds;
    for (auto& u : udps) fds.push_back({u->native_handle(), POLLIN, 0});
    bool draining = false;
    while (!draining) {
      draining = stop_commands.load();
      // Sleep until a socket is readable or the next command is due.
      const double wait = std::max(0.0, std::min(0.02, next_command - wall_s()));
      timespec ts{0, static_cast<long>(wait * 1e9)};
      if (!stop_commands.load()) (void)::ppoll(fds.data(), fds.size(), &ts, nullptr);
      const double now = wall_s();
      for (auto& c : clients) c->poll(now);
      if (!stop_commands.load() && now >= next_command) {
        next_command += 0.01;
        for (int c = 0; c < kCucs && seq < sent_ns.size(); ++c) {
          const int v = c * (kVehicles / kCucs) + round % (kVehicles / kCucs);
          vsm::VehicleSteeringCommand cmd;
          cmd.altitude_command_type = vsm::AltitudeCommandType::Altitude;
          cmd.commanded_altitude_m = static_cast<double>(seq);
          sent_ns[seq].store(mono_ns());
          (void)clients[static_cast<std::size_t>(c)]->send(
              kVehicleBase + static_cast<std::uint32_t>(v), cmd, now);
          ++seq;
        }
        ++round;
        commands_sent.store(seq - 1);
      }
    }
  });

  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop_commands.store(true);
  cucs_thread.join();  // its last iteration polls once more without sending
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // last commands arrive
  stop_vsm.store(true);
  vsm_thread.join();
  const std::uint64_t frames_out = core.stats().frames_out - frames_out_0;
  const std::uint64_t send_failures = core.stats().send_failures - send_fail_0;
  // Let the CUCS drain what is in flight.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (auto& c : clients) c->poll(wall_s());

  std::uint64_t received = 0;
  for (auto& c : clients) {
    for (const auto& [id, v] : c->vehicles()) {
      for (const auto& [k, n] : v.counts) received += n;
    }
  }
  received -= received_0;
  const double loss = frames_out ? 1.0 - static_cast<double>(received) / static_cast<double>(frames_out) : 0.0;
  std::sort(latencies_us.begin(), latencies_us.end());
  auto pct = [&](double p) {
    if (latencies_us.empty()) return 0.0;
    return latencies_us[static_cast<std::size_t>(p * static_cast<double>(latencies_us.size() - 1))];
  };
  const std::size_t commands = commands_sent.load();
  std::printf("vsm_loopback: %d vehicles x %.0f Hz -> %d CUCS over 127.0.0.1 for %.1f s (VSM loop: %s)\n",
              kVehicles, kRateHz, kCucs, seconds, spin ? "service() spinning" : "service_wait()");
  std::printf("  status frames sent %llu (%.0f/s, expected ~%.0f/s), received %llu, loss %.4f %%, "
              "send failures %llu\n",
              static_cast<unsigned long long>(frames_out), static_cast<double>(frames_out) / seconds,
              kVehicles * kCucs * kRateHz, static_cast<unsigned long long>(received), 100.0 * loss,
              static_cast<unsigned long long>(send_failures));
  std::printf("  commands sent %zu, seen by vehicles %zu (missing %zu), refused %llu\n", commands,
              latencies_us.size(), commands - std::min(commands, latencies_us.size()),
              static_cast<unsigned long long>(core.stats().total_refused()));
  std::printf("  command-to-vehicle latency: median %.1f us, p90 %.1f us, p99 %.1f us, max %.1f us\n",
              pct(0.5), pct(0.9), pct(0.99), latencies_us.empty() ? 0.0 : latencies_us.back());
  double load[1] = {0.0};
  const bool have_load = ::getloadavg(load, 1) == 1;
  std::printf("  VSM thread CPU %.2f s over %.1f s; machine load average %s%.2f (on %u cores)\n",
              vsm_cpu_s, seconds + 0.1, have_load ? "" : "unknown ", load[0],
              std::thread::hardware_concurrency());
  return 0;
}
