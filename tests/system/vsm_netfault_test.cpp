// System tests through the userspace UDP impairment proxy (udp_impairment_proxy.hpp): Vsm +
// SimpleVehicle and a CucsClient over 127.0.0.1, the proxy between them, the wall clock. Mission
// upload/download cycles through a lossy, jittery, reordering, duplicating link either complete
// with the right mission or fail loudly; control and telemetry survive the loss; an outage longer
// than the session timeout ends the session on both sides (the vehicle hears the link loss) and
// the CUCS takes control again afterwards.
//
// The suite runs 20 cycles (about 20-40 s); AVSIM_FAULT_CYCLES=100 runs the full 100.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "udp_impairment_proxy.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/simple_vehicle.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace {

constexpr std::uint32_t kVehicle = 0x07000101;
constexpr std::uint32_t kA = 0x0700FF01;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

vsm::UdpOptions loopback() {
  vsm::UdpOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  return o;
}

vsm::Mission cycle_mission(int i) {
  vsm::Mission m;
  (void)m.mission_id.assign("CYCLE-" + std::to_string(i));
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  r.route_id = "MAIN";
  m.items.push_back(r);
  const int n = 3 + i % 6;  // 3..8 waypoints: one to three download datagrams
  for (int k = 1; k <= n; ++k) {
    vsm::PositionWaypoint w;
    w.waypoint_number = static_cast<std::uint16_t>(k);
    w.latitude_rad = 0.9 + 0.0005 * k;
    w.longitude_rad = 0.2 + 0.0005 * k + 0.00001 * i;
    w.altitude_m = 400.0 + 25.0 * k + i;
    w.speed_m_s = 27.5;
    w.next_waypoint = static_cast<std::uint16_t>(k % n + 1);
    m.items.push_back(w);
  }
  vsm::LoiterWaypoint lw;
  lw.waypoint_number = 2;
  lw.loiter_time_s = 60;
  lw.radius_m = 250.0 + i;
  m.items.push_back(lw);
  return m;
}

struct FaultRig {
  vsm::UdpTransport vsm_udp{loopback()};
  vsm::SimpleVehicle vehicle{vsm::SimpleVehicle::default_identity(kVehicle)};
  std::unique_ptr<vsm::Vsm> core;
  std::unique_ptr<avsim_test::UdpImpairmentProxy> proxy;
  std::unique_ptr<vsm::UdpTransport> cucs_udp;
  std::unique_ptr<vsm::CucsClient> cucs;

  FaultRig(const avsim_test::Impairment& up, const avsim_test::Impairment& down, std::uint64_t seed) {
    vsm::set_log_level(vsm::LogLevel::Off);
    core = std::make_unique<vsm::Vsm>(vsm::VsmConfig{}, vsm_udp);  // the bounded defaults
    core->add_vehicle(vehicle, {});
    proxy = std::make_unique<avsim_test::UdpImpairmentProxy>(vsm_udp.local_endpoint(), up, down, seed);
    cucs_udp = std::make_unique<vsm::UdpTransport>(loopback());
    vsm::CucsClientConfig c;
    c.cucs_id = kA;
    c.vsm = proxy->client_endpoint();
    c.transfer_retry_s = 0.5;
    c.transfer_attempts = 8;
    c.upload_datagram_gap_s = 0.06;  // above the proxy's jitter + reorder delay (40 ms)
    cucs = std::make_unique<vsm::CucsClient>(c, *cucs_udp);
  }
  void step() {
    const double now = wall_s();
    core->service(now);
    cucs->poll(now);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  bool run_until(const std::function<bool()>& pred, double max_s) {
    const double end = wall_s() + max_s;
    while (!pred() && wall_s() < end) step();
    return pred();
  }
  void run_for(double s) {
    const double end = wall_s() + s;
    while (wall_s() < end) step();
  }
  // Discover and take control, asking again while the answer is lost.
  bool take_control(double max_s) {
    cucs->discover(wall_s());
    if (!run_until([&] { return cucs->vehicle(kVehicle) && cucs->vehicle(kVehicle)->identity; }, max_s)) {
      return false;
    }
    vsm::LoiSet l;
    l.add(2);
    l.add(4);
    const double end = wall_s() + max_s;
    while (wall_s() < end) {
      cucs->request_loi(kVehicle, l, vsm::ControlledStationMode::RequestControl, {}, wall_s());
      if (run_until([&] { return cucs->in_control(kVehicle); }, 1.0)) return true;
    }
    return false;
  }
  std::uint64_t inertial() const {
    const auto* v = cucs->vehicle(kVehicle);
    return v ? v->count(vsm::MessageKind::InertialStates) : 0;
  }
};

avsim_test::Impairment lossy() {
  avsim_test::Impairment i;
  i.loss = 0.10;
  i.delay_s = 0.020;
  i.jitter_s = 0.010;
  i.reorder = 0.05;
  i.reorder_delay_s = 0.030;
  i.duplicate = 0.05;
  return i;
}

}  // namespace

TEST_CASE("mission cycles through 10 % loss, jitter, reorder and duplicates: whole or failed loudly",
          "[system][netfault]") {
  int cycles = 20;
  if (const char* e = std::getenv("AVSIM_FAULT_CYCLES")) cycles = std::max(1, std::atoi(e));
  FaultRig rig(lossy(), lossy(), 4586);
  REQUIRE(rig.take_control(10.0));
  rig.run_for(2.0);  // established
  int up_ok = 0, up_failed = 0, down_ok = 0, down_failed = 0, wrong = 0, attempts = 0;
  const std::uint64_t i0 = rig.inertial();
  const double t0 = wall_s();
  for (int i = 0; i < cycles; ++i) {
    const vsm::Mission m = cycle_mission(i);
    REQUIRE(rig.cucs->upload_mission(kVehicle, m, wall_s()).ok());
    const auto* v = rig.cucs->vehicle(kVehicle);
    REQUIRE(rig.run_until([&] {
      const auto s = v->upload_outcome.state;
      return s == vsm::TransferState::Complete || s == vsm::TransferState::Failed;
    }, 30.0));
    attempts += v->upload_outcome.attempts;
    if (v->upload_outcome.state == vsm::TransferState::Complete) {
      ++up_ok;
      if (!(rig.vehicle.current_mission() == m)) {  // a wrong success
        ++wrong;
        WARN("cycle " << i << " WRONG upload success: the vehicle holds "
                      << rig.vehicle.current_mission().items.size() << " items, mission '"
                      << rig.vehicle.current_mission().mission_id.view() << "'");
      }
    } else {
      ++up_failed;
      WARN("cycle " << i << " upload failed: " << v->upload_outcome.reason);
    }
    REQUIRE(rig.cucs->download_mission(kVehicle, wall_s()).ok());
    REQUIRE(rig.run_until([&] {
      const auto s = v->download_outcome.state;
      return s == vsm::TransferState::Complete || s == vsm::TransferState::Failed;
    }, 30.0));
    if (v->download_outcome.state == vsm::TransferState::Complete) {
      ++down_ok;
      if (!(v->downloaded == rig.vehicle.current_mission())) {
        ++wrong;
        const vsm::Mission cur = rig.vehicle.current_mission();
        std::size_t first = 0;
        while (first < cur.items.size() && first < v->downloaded.items.size() &&
               cur.items[first] == v->downloaded.items[first]) {
          ++first;
        }
        WARN("cycle " << i << " WRONG download success: " << v->downloaded.items.size()
                      << " items, mission '" << v->downloaded.mission_id.view() << "'; the vehicle: "
                      << cur.items.size() << " items, '" << cur.mission_id.view()
                      << "'; first difference at item " << first << "; attempts "
                      << v->download_outcome.attempts << " (" << v->download_outcome.reason << ")");
      }
    } else {
      ++down_failed;
      WARN("cycle " << i << " download failed: " << v->download_outcome.reason);
    }
    REQUIRE(rig.cucs->in_control(kVehicle));
  }
  const double span_s = wall_s() - t0;
  const double hz = static_cast<double>(rig.inertial() - i0) / span_s;
  const auto up = rig.proxy->to_server_stats();
  const auto down = rig.proxy->to_client_stats();
  INFO(cycles << " cycles in " << span_s << " s: uploads " << up_ok << " ok / " << up_failed
              << " failed (" << attempts << " attempts), downloads " << down_ok << " ok / "
              << down_failed << " failed; #101 at " << hz << " Hz; proxy up lost " << up.lost
              << " dup " << up.duplicated << " of " << up.received << ", down lost " << down.lost
              << " dup " << down.duplicated << " reordered " << down.reordered << " of "
              << down.received);
  // One run of 100 cycles before the upload pacing (upload_datagram_gap_s) had 2 downloads that
  // completed with a mission other than the vehicle's, cause not found; none in 280 cycles since.
  // The WARN above prints both missions if it happens again.
  CHECK(wrong == 0);
  CHECK(up_ok + up_failed == cycles);
  CHECK(up_ok >= cycles * 9 / 10);
  CHECK(down_ok >= cycles * 9 / 10);
  CHECK(down.lost > 0);
  CHECK(down.duplicated > 0);
  CHECK(hz > 7.0);  // 10 Hz less the 10 % loss
  CHECK(rig.core->controller(kVehicle) == kA);
  CHECK(rig.vehicle.link_losses().empty());
}

TEST_CASE("an outage past the session timeout ends the session on both sides, then control returns",
          "[system][netfault]") {
  FaultRig rig({}, {}, 7);
  REQUIRE(rig.take_control(10.0));
  rig.run_for(3.0);  // established after 1.5 s, then 10 Hz
  REQUIRE(rig.inertial() > 10);
  rig.proxy->set_outage(true);
  const double t0 = wall_s();
  // The client shows the link lost (and control over) once the VSM's timeout has passed.
  REQUIRE(rig.run_until([&] { return rig.cucs->vehicle(kVehicle)->link == vsm::LinkState::Lost; }, 8.0));
  const double lost_after_s = wall_s() - t0;
  CHECK(lost_after_s > 4.9);
  CHECK(lost_after_s < 6.0);
  CHECK_FALSE(rig.cucs->in_control(kVehicle));
  // The VSM has ended it too, and the vehicle heard the link loss (its link-loss behaviour).
  REQUIRE(rig.run_until([&] { return !rig.vehicle.link_losses().empty(); }, 2.0));
  CHECK(rig.vehicle.link_losses().front().had_vehicle_control);
  CHECK(rig.core->controller(kVehicle) == std::nullopt);
  rig.run_for(1.0);
  CHECK_FALSE(rig.cucs->in_control(kVehicle));  // never control=yes after the session ended
  const std::uint64_t frozen = rig.inertial();
  rig.proxy->set_outage(false);
  rig.run_for(1.0);
  CHECK(rig.inertial() == frozen);  // no session: no telemetry until the CUCS asks again
  REQUIRE(rig.take_control(10.0));
  CHECK(rig.core->controller(kVehicle) == kA);
  rig.run_for(3.0);
  CHECK(rig.inertial() > frozen + 10);
  CHECK(rig.cucs->vehicle(kVehicle)->link == vsm::LinkState::Up);
  CHECK(rig.cucs->vehicle(kVehicle)->link_losses == 1);
}
