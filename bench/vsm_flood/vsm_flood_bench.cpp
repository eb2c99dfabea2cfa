// A VSM (default VsmConfig, two SimpleVehicles) on 127.0.0.1 in its own thread; a CUCS that
// controls vehicle 1 and keeps its session alive, in a second thread; the main thread floods
// the VSM with CUCS Authorisation Requests (#1, LOI 2) carrying fresh CUCS IDs, from one socket,
// at a given rate for a given time (both bounded), then stays silent for the session timeout.
// Prints: datagrams and bytes sent by the flooder and received back (amplification factor),
// the process's RSS before, at the end of the flood and after the timeout, the controller's
// Inertial States (#101) per second before and during the flood, whether it kept control, and
// the VSM's drop counters by reason.
//
// Usage: vsm_flood_bench [requests_per_s (default 330, at most 200000)] [seconds (default 20, at most 60)]
#include <poll.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "vsm/cucs_client.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/log.hpp"
#include "vsm/simple_vehicle.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr std::uint32_t kV1 = 0x07000101;
constexpr std::uint32_t kV2 = 0x07000102;
constexpr std::uint32_t kController = 0x0700FF01;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

long rss_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

vsm::UdpOptions loopback() {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const double rate = argc > 1 ? std::atof(argv[1]) : 330.0;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 20.0;
  if (!(rate > 0 && rate <= 200000) || !(seconds > 0 && seconds <= 60)) {
    std::fprintf(stderr, "vsm_flood_bench: rate in (0, 200000], seconds in (0, 60]\n");
    return 2;
  }
  vsm::set_log_level(vsm::LogLevel::Error);
  vsm::UdpTransport vsm_udp{loopback()};
  vsm::VsmConfig cfg;  // the defaults: the bounds under test
  vsm::Vsm core{cfg, vsm_udp};
  vsm::SimpleVehicle v1{vsm::SimpleVehicle::default_identity(kV1)};
  vsm::SimpleVehicle v2{vsm::SimpleVehicle::default_identity(kV2)};
  core.add_vehicle(v1, {});
  core.add_vehicle(v2, {});
  std::atomic<bool> stop{false};
  std::thread vsm_thread([&] {
    while (!stop.load()) core.service_wait(wall_s, 0.02);
  });

  vsm::UdpTransport cucs_udp{loopback()};
  vsm::CucsClientConfig cc;
  cc.cucs_id = kController;
  cc.vsm = vsm_udp.local_endpoint();
  vsm::CucsClient cucs{cc, cucs_udp};
  std::atomic<std::uint64_t> inertial{0};
  std::atomic<bool> in_control{false};
  std::atomic<bool> lost_control{false};
  cucs.discover(wall_s());
  std::thread cucs_thread([&] {
    bool asked = false;
    while (!stop.load()) {
      pollfd fd{cucs_udp.native_handle(), POLLIN, 0};
      (void)::poll(&fd, 1, 10);
      cucs.poll(wall_s());
      const auto* v = cucs.vehicle(kV1);
      if (!asked && v && v->identity) {
        vsm::LoiSet l;
        l.add(2);
        l.add(4);
        cucs.request_loi(kV1, l, vsm::ControlledStationMode::RequestControl, {}, wall_s());
        asked = true;
      }
      if (v) inertial.store(v->count(vsm::MessageKind::InertialStates));
      const bool c = cucs.in_control(kV1);
      if (in_control.load() && !c) lost_control.store(true);
      in_control.store(c);
    }
  });
  // Settle: control, established, 3 s of telemetry.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  if (!in_control.load()) {
    std::fprintf(stderr, "vsm_flood_bench: the controller did not get control\n");
    stop.store(true);
    vsm_thread.join();
    cucs_thread.join();
    return 1;
  }
  const std::uint64_t i0 = inertial.load();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const double before_hz = static_cast<double>(inertial.load() - i0) / 2.0;
  const long rss0 = rss_kb();

  vsm::UdpTransport flood_udp{loopback()};
  vsm::Edition25Codec codec;
  std::array<std::uint8_t, 640> frame{};
  std::uint64_t sent = 0, sent_bytes = 0, back = 0, back_bytes = 0;
  auto drain = [&] {
    (void)flood_udp.receive(
        [&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
          ++back;
          back_bytes += d.size();
        },
        100000);
  };
  const std::uint64_t f0 = inertial.load();
  const double t0 = wall_s();
  std::uint32_t id = 0x0800000;
  while (wall_s() - t0 < seconds) {
    const auto due = static_cast<std::uint64_t>((wall_s() - t0) * rate);
    while (sent < due) {
      vsm::Header h;
      h.time_s = wall_s();
      h.vehicle_id = sent % 2 ? kV1 : kV2;
      h.cucs_id = id++;
      vsm::CucsAuthorisationRequest r;
      r.vsm_id = cfg.vsm_id;
      r.requested_loi.add(2);
      r.controlled_station_mode = vsm::ControlledStationMode::RequestControl;
      const auto e = codec.encode(h, r, frame);
      (void)flood_udp.send(std::span(frame.data(), e.size), vsm_udp.local_endpoint());
      ++sent;
      sent_bytes += e.size;
    }
    drain();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  const double flood_s = wall_s() - t0;
  const double during_hz = static_cast<double>(inertial.load() - f0) / flood_s;
  const long rss1 = rss_kb();
  const double settle_s = cfg.cucs_timeout_s + 2.0;
  const double t1 = wall_s();
  while (wall_s() - t1 < settle_s) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const long rss2 = rss_kb();
  stop.store(true);
  vsm_thread.join();
  cucs_thread.join();
  const auto& st = core.stats();
  std::printf("flood: %llu requests (%llu bytes) in %.1f s = %.0f/s; back %llu datagrams, %llu bytes:"
              " amplification %.3f\n",
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(sent_bytes),
              flood_s, static_cast<double>(sent) / flood_s, static_cast<unsigned long long>(back),
              static_cast<unsigned long long>(back_bytes),
              sent_bytes ? static_cast<double>(back_bytes) / static_cast<double>(sent_bytes) : 0.0);
  std::printf("RSS: %ld kB before, %ld kB at the end of the flood, %ld kB %.0f s later\n", rss0, rss1,
              rss2, settle_s);
  std::printf("controller: #101 %.1f Hz before, %.1f Hz during the flood; control %s\n", before_hz,
              during_hz, lost_control.load() ? "LOST" : "kept");
  std::printf("VSM: sessions now %zu, CUCS %zu, withheld %llu, dropped",
              core.session_count(), core.cucs_count(),
              static_cast<unsigned long long>(st.frames_withheld));
  for (std::size_t r = 0; r < vsm::kDropReasonCount; ++r) {
    if (st.dropped[r]) {
      std::printf(" %s=%llu", vsm::to_string(static_cast<vsm::DropReason>(r)),
                  static_cast<unsigned long long>(st.dropped[r]));
    }
  }
  std::printf("\n");
  return lost_control.load() ? 1 : 0;
}
