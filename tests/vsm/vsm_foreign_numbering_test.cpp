// CucsClient against an Ed 2.5 VSM that does not number its frames as libvsm does (simulated: a
// libvsm Vsm behind a transport that sends every Message Instance ID as 0, as several VSMs do).
// The client detects it from the first frames and transfers missions without any flag (reported
// not verified); with the detection off, the old behaviour: its downloads fail.
#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "vsm/edition25_codec.hpp"
#include "vsm_rig.hpp"

using namespace vsm_test;

namespace {

// Re-encodes every frame the VSM sends with Message Instance ID 0.
class ZeroInstanceTransport final : public vsm::Transport {
 public:
  explicit ZeroInstanceTransport(vsm::Transport& inner) : inner_(inner) {}
  vsm::SendResult send(std::span<const std::uint8_t> datagram, const vsm::Endpoint& to) override {
    std::vector<std::uint8_t> out;
    vsm::Header h;
    vsm::Message m;
    codec_.decode_datagram(datagram, h, m,
                           [&](const vsm::FrameResult& r, const vsm::Header& fh, const vsm::Message& fm) {
                             if (!r.ok()) return;
                             vsm::Header z = fh;
                             z.instance_id = 0;
                             std::array<std::uint8_t, 640> buf{};
                             const vsm::EncodeResult e = codec_.encode(z, fm, buf);
                             if (e.ok()) out.insert(out.end(), buf.begin(), buf.begin() + static_cast<long>(e.size));
                           });
    ++frames_rewritten_;
    return inner_.send(out, to);
  }
  std::size_t receive(const vsm::ReceiveHandler& handler, std::size_t max_datagrams) override {
    return inner_.receive(handler, max_datagrams);
  }
  vsm::Endpoint local_endpoint() const override { return inner_.local_endpoint(); }
  std::uint64_t datagrams() const { return frames_rewritten_; }

 private:
  vsm::Transport& inner_;
  vsm::Edition25Codec codec_;
  std::uint64_t frames_rewritten_{0};
};

vsm::Mission small_mission() {
  vsm::Mission m;
  m.mission_id = "FOREIGN";
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  r.route_id = "R";
  r.route_type = vsm::RouteType::Flight;
  m.items.push_back(r);
  for (int i = 1; i <= 3; ++i) {
    vsm::PositionWaypoint w;
    w.waypoint_number = static_cast<std::uint16_t>(i);
    w.latitude_rad = 0.875 + 0.001 * i;
    w.longitude_rad = 0.125 + 0.001 * i;
    w.altitude_m = 500.0 + 50 * i;
    w.altitude_type = vsm::AltitudeType::Baro;
    w.speed_m_s = 25.5;
    w.speed_type = vsm::WaypointSpeedType::True;
    w.next_waypoint = static_cast<std::uint16_t>(i == 3 ? 1 : i + 1);
    m.items.push_back(w);
  }
  return m;
}

struct ForeignRig {
  double t{1.8e9};
  vsm::InMemoryNetwork net;
  vsm::Endpoint vsm_at{vsm::Endpoint::parse("10.0.0.1:4586")};
  std::unique_ptr<vsm::InMemoryTransport> inner{net.attach(vsm_at)};
  ZeroInstanceTransport foreign{*inner};
  vsm::SimpleVehicle v1{vsm::SimpleVehicle::default_identity(kV1)};
  vsm::SimpleVehicle v2{vsm::SimpleVehicle::default_identity(kV2)};
  std::unique_ptr<vsm::Vsm> core;
  std::unique_ptr<vsm::InMemoryTransport> cucs_transport{net.attach(vsm::Endpoint::parse("10.0.1.1:5000"))};
  std::unique_ptr<vsm::CucsClient> client;

  explicit ForeignRig(bool detect, bool zero_ids = true) {
    vsm::set_log_level(vsm::LogLevel::Off);
    vsm::VsmConfig c = immediate_config();
    c.vsm_id = kVsmId;
    core = std::make_unique<vsm::Vsm>(c, zero_ids ? static_cast<vsm::Transport&>(foreign) : *inner);
    core->add_vehicle(v1, {});
    core->add_vehicle(v2, {});
    vsm::CucsClientConfig cc;
    cc.cucs_id = kA;
    cc.vsm = vsm_at;
    cc.upload_datagram_gap_s = 0.0;
    cc.transfer_attempts = 2;
    cc.detect_frame_numbering = detect;
    client = std::make_unique<vsm::CucsClient>(cc, *cucs_transport);
  }
  template <class Pred>
  bool step_until(Pred done, double max_s) {
    for (double s = 0; s < max_s && !done(); s += 0.01) {
      t += 0.01;
      core->service(t);
      client->poll(t);
    }
    return done();
  }
  const vsm::VehicleView& view() const { return *client->vehicle(kV1); }
  void connect() {
    client->discover(t);
    REQUIRE(step_until([&] { return client->vehicle(kV1) && client->vehicle(kV1)->identity; }, 5));
    client->request_loi(kV1, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, t);
    REQUIRE(step_until([&] { return client->in_control(kV1); }, 5));
    // Monitoring a second vehicle interleaves its frames with the first's: the VSM's numbering
    // runs per CUCS and message type across vehicles, and the detection must see it so.
    client->request_loi(kV2, levels({2}), vsm::ControlledStationMode::RequestControl, {}, t);
    // Telemetry for the detection (libvsm's default status rates: several frames a second).
    step_until([] { return false; }, 3.0);
  }
  bool transfer_done(const vsm::TransferOutcome& o) const {
    return o.state == vsm::TransferState::Complete || o.state == vsm::TransferState::Failed;
  }
};

}  // namespace

TEST_CASE("a VSM sending Message Instance ID 0 is detected; missions go up and down without flags",
          "[vsm][cucs]") {
  ForeignRig rig(true);
  rig.connect();
  REQUIRE(rig.foreign.datagrams() > 10);
  REQUIRE(rig.view().frames_numbered.has_value());
  CHECK_FALSE(*rig.view().frames_numbered);

  const vsm::Mission m = small_mission();
  REQUIRE(rig.client->upload_mission(kV1, m, rig.t).ok());
  REQUIRE(rig.step_until([&] { return rig.transfer_done(rig.view().upload_outcome); }, 20));
  INFO("upload: " << rig.view().upload_outcome.reason);
  CHECK(rig.view().upload_outcome.state == vsm::TransferState::Complete);
  CHECK_FALSE(rig.view().upload_outcome.verified);
  CHECK(rig.v1.current_mission().items.size() == m.items.size());

  REQUIRE(rig.client->download_mission(kV1, rig.t).ok());
  REQUIRE(rig.step_until([&] { return rig.transfer_done(rig.view().download_outcome); }, 20));
  INFO("download: " << rig.view().download_outcome.reason);
  CHECK(rig.view().download_outcome.state == vsm::TransferState::Complete);
  CHECK_FALSE(rig.view().download_outcome.verified);
  CHECK(rig.view().downloaded.items == m.items);
  CHECK(rig.view().downloaded.mission_id.view() == m.mission_id.view());
}

TEST_CASE("without the detection, a VSM sending Instance ID 0 fails downloads (the old default)",
          "[vsm][cucs]") {
  ForeignRig rig(false);
  rig.connect();
  CHECK_FALSE(rig.view().frames_numbered.has_value());
  REQUIRE(rig.client->download_mission(kV1, rig.t).ok());
  REQUIRE(rig.step_until([&] { return rig.transfer_done(rig.view().download_outcome); }, 30));
  CHECK(rig.view().download_outcome.state == vsm::TransferState::Failed);
}

TEST_CASE("libvsm's own Vsm is detected as numbering its frames: transfers stay verified",
          "[vsm][cucs]") {
  ForeignRig rig(true, false);
  rig.connect();
  REQUIRE(rig.client->vehicle(kV2) != nullptr);
  REQUIRE(rig.client->vehicle(kV2)->count(vsm::MessageKind::InertialStates) > 3);
  REQUIRE(rig.client->vehicle(kV2)->frames_numbered.has_value());
  CHECK(*rig.client->vehicle(kV2)->frames_numbered);
  REQUIRE(rig.view().frames_numbered.has_value());
  CHECK(*rig.view().frames_numbered);
  const vsm::Mission m = small_mission();
  REQUIRE(rig.client->upload_mission(kV1, m, rig.t).ok());
  REQUIRE(rig.step_until([&] { return rig.transfer_done(rig.view().upload_outcome); }, 20));
  CHECK(rig.view().upload_outcome.state == vsm::TransferState::Complete);
  CHECK(rig.view().upload_outcome.verified);
}
