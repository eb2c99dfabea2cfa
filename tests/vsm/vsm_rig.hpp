// Test rig: a Vsm with two SimpleVehicles on an InMemoryNetwork, CucsClients on the same
// network, and a fake clock. step() advances the clock and lets everybody handle their input.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vsm/cucs_client.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/log.hpp"
#include "vsm/simple_vehicle.hpp"
#include "vsm/transport.hpp"
#include "vsm/vsm.hpp"

namespace vsm_test {

inline constexpr std::uint32_t kVsmId = 0x07000001;
inline constexpr std::uint32_t kV1 = 0x07000101;
inline constexpr std::uint32_t kV2 = 0x07000102;
inline constexpr std::uint32_t kA = 0x0700FF01;
inline constexpr std::uint32_t kB = 0x0700FF02;
inline constexpr std::uint32_t kC = 0x0700FF03;

inline vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

inline vsm::StationSet stations(std::initializer_list<int> l) {
  vsm::StationSet s;
  for (int x : l) s.add(x);
  return s;
}

/// A VsmConfig whose CUCS are established at their first datagram (no byte budget while
/// pending): the functional tests of authorisation, commands, missions and status use it; the
/// bounds themselves are tested with the defaults (vsm_bounds_test.cpp).
inline vsm::VsmConfig immediate_config() {
  vsm::VsmConfig c;
  c.establish_datagrams = 1;
  c.establish_s = 0.0;
  return c;
}

struct Rig {
  double t{1.8e9};
  vsm::InMemoryNetwork net;
  vsm::Endpoint vsm_at{vsm::Endpoint::parse("10.0.0.1:4586")};
  std::unique_ptr<vsm::InMemoryTransport> vsm_transport{net.attach(vsm_at)};
  vsm::SimpleVehicle v1{vsm::SimpleVehicle::default_identity(kV1)};
  vsm::SimpleVehicle v2{vsm::SimpleVehicle::default_identity(kV2)};
  vsm::VsmConfig config;
  std::unique_ptr<vsm::Vsm> vsm;
  std::vector<std::unique_ptr<vsm::InMemoryTransport>> transports;
  std::vector<std::unique_ptr<vsm::CucsClient>> clients;

  explicit Rig(vsm::VsmConfig c = immediate_config(), vsm::VehicleConfig vc1 = {},
               vsm::VehicleConfig vc2 = {})
      : config(c) {
    vsm::set_log_level(vsm::LogLevel::Off);  // the log test turns it back on with a sink
    config.vsm_id = kVsmId;
    vsm = std::make_unique<vsm::Vsm>(config, *vsm_transport);
    vsm->add_vehicle(v1, std::move(vc1));
    vsm->add_vehicle(v2, std::move(vc2));
  }

  /// Add a CUCS at 10.0.1.<n>:5000.
  vsm::CucsClient& add_cucs(std::uint32_t id) {
    const std::string at = "10.0.1." + std::to_string(clients.size() + 1) + ":5000";
    transports.push_back(net.attach(vsm::Endpoint::parse(at)));
    vsm::CucsClientConfig cc;
    cc.cucs_id = id;
    cc.vsm = vsm_at;
    // One try per transfer: these tests count the VSM's answers to each exchange (the retries
    // are tested through the lossy link, tests/system/vsm_netfault_test.cpp).
    cc.transfer_attempts = 1;
    cc.upload_datagram_gap_s = 0.0;  // an upload's datagrams at once (no reordering here)
    clients.push_back(std::make_unique<vsm::CucsClient>(cc, *transports.back()));
    return *clients.back();
  }
  vsm::Endpoint cucs_endpoint(std::size_t i) const { return transports.at(i)->local_endpoint(); }

  /// n steps of dt: VSM handles its input and polls, then every client polls.
  void step(int n = 1, double dt = 0.01) {
    for (int i = 0; i < n; ++i) {
      t += dt;
      vsm->service(t);
      for (auto& c : clients) c->poll(t);
    }
  }
  /// Like step() but only the listed clients poll (the others are "silent").
  void step_only(const std::vector<vsm::CucsClient*>& active, int n, double dt = 0.01) {
    for (int i = 0; i < n; ++i) {
      t += dt;
      vsm->service(t);
      for (auto* c : active) c->poll(t);
    }
  }
  /// Authorise client c for vehicle v at the given levels and let the answer arrive.
  void authorise(vsm::CucsClient& c, std::uint32_t v, vsm::LoiSet l,
                 vsm::ControlledStationMode mode = vsm::ControlledStationMode::RequestControl,
                 vsm::StationSet st = {}) {
    c.request_loi(v, l, mode, st, t);
    step(2);
  }
  /// Encode one Ed 2.5 frame.
  static std::vector<std::uint8_t> frame(std::uint32_t vehicle, std::uint32_t cucs,
                                         const vsm::Message& m, double time_s = 1.8e9) {
    vsm::Edition25Codec codec;
    std::array<std::uint8_t, 640> buf{};
    vsm::Header h;
    h.vehicle_id = vehicle;
    h.cucs_id = cucs;
    h.time_s = time_s;
    const auto r = codec.encode(h, m, buf);
    return std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(r.size));
  }
  std::uint64_t refused(vsm::RefusalReason r) const { return vsm->stats().count(r); }
  std::uint64_t dropped(vsm::DropReason r) const { return vsm->stats().count(r); }
};

}  // namespace vsm_test
