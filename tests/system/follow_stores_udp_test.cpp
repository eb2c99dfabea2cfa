// Follow the lead and stores over UDP against avsim-vsm (docs/avsim-vsm.md "Follow the lead and
// stores on the wire"): a CUCS in this process takes LOI 4 control of "wing", is refused an
// unknown leader (#1100 warning 1002), sets the leader and offset (#2100), selects the
// vehicle-specific mode 32 (#42) and sees it in #106 and in the two vehicles' #101 positions,
// stops it with Loiter, then takes LOI 3 of the store station, releases a practice bomb (#203)
// and reads its impact in #304 and #1100.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "test_paths.hpp"
#include "vsm/cucs_client.hpp"
#include "vsm/log.hpp"
#include "vsm/udp_transport.hpp"

namespace fs = std::filesystem;
using system_test::Child;

namespace {

constexpr std::uint32_t kLead = 0x07000101;
constexpr std::uint32_t kWing = 0x07000102;
// The wire contract (docs/avsim-vsm.md): the vehicle-specific #42 value of follow the lead and
// the #1100 Warning ID of a refused follow command.
constexpr auto kFollowTheLeadMode = static_cast<vsm::FlightPathControlMode>(32);
constexpr std::int32_t kFollowRefusedWarningId = 1002;
constexpr double kEarthRadiusM = 6.371e6;  // metres per radian, near enough over 100 m

fs::path vsm_exe() { return test_paths::binary_dir() / "apps" / "avsim-vsm" / "avsim-vsm"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

vsm::LoiSet levels(std::initializer_list<int> l) {
  vsm::LoiSet s;
  for (int x : l) s.add(x);
  return s;
}

}  // namespace

TEST_CASE("avsim-vsm: follow the lead and a store release commanded over UDP", "[system][formation][stores]") {
  if (!fs::exists(vsm_exe())) FAIL("build the avsim-vsm target first (ctest builds it first)");
  vsm::set_log_level(vsm::LogLevel::Off);
  test_paths::ScratchDir dir{"avsim_follow_udp"};
  dir.write("scenario.json", R"({ "name": "follow-udp", "seed": 3, "step_s": 0.02, "vehicles": [
      { "id": "lead", "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                                   "airspeed_m_s": 41.7, "heading_deg": 0 } },
      { "id": "wing", "initial": { "latitude_deg": 46.99928, "longitude_deg": 8.0, "altitude_m": 1000,
                                   "airspeed_m_s": 41.7, "heading_deg": 0 },
        "stores": [ { "station": 2, "aircraft": "practice_bomb", "count": 1 } ] } ] })");
  Child vsm(vsm_exe(), {(dir.path / "scenario.json").string(), "--data=" + (test_paths::source_dir() / "data").string(),
             "--listen=127.0.0.1", "--port=0", "--speed=5", "--wall-limit=120"},
            dir.path);
  std::string port;
  for (int i = 0; i < 3000 && port.empty() && !vsm.finished(); ++i) {
    std::smatch m;
    const std::string text = slurp(vsm.out);
    if (std::regex_search(text, m, std::regex("listening on 127\\.0\\.0\\.1:([0-9]+)"))) port = m[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  INFO("avsim-vsm: " << slurp(vsm.out) << slurp(dir.path / "vsm.err"));
  REQUIRE(!port.empty());

  vsm::UdpOptions uo;
  uo.bind_address = "127.0.0.1";
  uo.port = 0;
  vsm::UdpTransport udp{uo};
  vsm::CucsClientConfig cc;
  cc.cucs_id = 0x0700FF01;
  cc.vsm = vsm::Endpoint::parse("127.0.0.1:" + port);
  vsm::CucsClient cucs{cc, udp};
  // Services the link until `done` holds or `limit_s` of wall time has passed.
  auto pump_until = [&](const std::function<bool()>& done, double limit_s) {
    const double end = now_s() + limit_s;
    while (now_s() < end) {
      (void)udp.wait_readable(0.01);
      cucs.poll(now_s());
      if (done && done()) return true;
    }
    return false;
  };
  auto view = [&](std::uint32_t id) { return cucs.vehicle(id); };
  auto alert = [&](std::int32_t warning_id, const std::string& text) {
    const vsm::VehicleView* v = view(kWing);
    if (v == nullptr) return false;
    for (const auto& a : v->alerts) {
      if (a.warning_id == warning_id && std::string(a.text.view()).find(text) != std::string::npos) return true;
    }
    return false;
  };
  auto mode_is = [&](vsm::FlightPathControlMode m) {
    const vsm::VehicleView* v = view(kWing);
    const auto* r = v ? v->get<vsm::VehicleOperatingModeReport>() : nullptr;
    return r != nullptr && r->mode == m;
  };

  cucs.request_loi(kLead, levels({2}), vsm::ControlledStationMode::RequestControl, {}, now_s());
  cucs.request_loi(kWing, levels({2, 4}), vsm::ControlledStationMode::RequestControl, {}, now_s());
  REQUIRE(pump_until([&] {
    return view(kWing) && view(kWing)->authorisation && view(kWing)->authorisation->loi_granted.has(4) &&
           view(kLead) && view(kLead)->get<vsm::InertialStates>();
  }, 10.0));

  vsm::FollowTheLeadCommand f;
  (void)f.leader_id.assign("ghost");
  f.behind_m = 60.0;
  f.right_m = 40.0;
  // (Sent again if the VSM was still establishing the session: it drops commands until then.)
  bool refused = false;
  for (int i = 0; i < 5 && !refused; ++i) {
    (void)cucs.send(kWing, f, now_s());
    refused = pump_until([&] { return alert(kFollowRefusedWarningId, "no vehicle or player 'ghost'"); }, 1.0);
  }
  CHECK(refused);

  (void)f.leader_id.assign("lead");
  (void)cucs.send(kWing, f, now_s());
  vsm::VehicleOperatingModeCommand m;
  m.mode = kFollowTheLeadMode;
  (void)cucs.send(kWing, m, now_s());
  REQUIRE(pump_until([&] { return mode_is(kFollowTheLeadMode); }, 5.0));
  // 60 s of simulated flight (speed 5) on station: 60 m behind, 40 m right of the leader.
  pump_until(nullptr, 12.0);
  {
    const auto* l = view(kLead)->get<vsm::InertialStates>();
    const auto* w = view(kWing)->get<vsm::InertialStates>();
    REQUIRE(l != nullptr);
    REQUIRE(w != nullptr);
    const double dn = (l->latitude_rad - w->latitude_rad) * kEarthRadiusM;
    const double de = (l->longitude_rad - w->longitude_rad) * kEarthRadiusM * std::cos(l->latitude_rad);
    // The leader flies north: behind = its north minus ours, right = our east minus its.
    INFO("behind " << dn << " m, right " << -de << " m");
    CHECK(std::isfinite(dn));
    CHECK(dn == Approx(60.0).margin(20.0));
    CHECK(-de == Approx(40.0).margin(20.0));
    CHECK(mode_is(kFollowTheLeadMode));
  }
  m.mode = vsm::FlightPathControlMode::Loiter;
  (void)cucs.send(kWing, m, now_s());
  CHECK(pump_until([&] { return mode_is(vsm::FlightPathControlMode::Loiter); }, 5.0));

  // The store: LOI 3 control of station 2, #203, then #304 and #1100 tell where it came down.
  vsm::StationSet two;
  two.add(2);
  cucs.request_loi(kWing, levels({2, 3, 4}), vsm::ControlledStationMode::RequestControl, two, now_s());
  REQUIRE(pump_until([&] {
    const auto* s = view(kWing)->get<vsm::StoresManagementStatus>();
    return view(kWing)->authorisation && view(kWing)->authorisation->loi_granted.has(3) && s != nullptr &&
           s->state == vsm::StoreState::Loaded;
  }, 10.0));
  vsm::StoresManagementCommand rel;
  rel.station = two;
  rel.release = vsm::StoreRelease::ReleaseOne;
  (void)cucs.send(kWing, rel, now_s());
  REQUIRE(pump_until([&] {
    const auto* s = view(kWing)->get<vsm::StoresManagementStatus>();
    return s != nullptr && s->state == vsm::StoreState::Impacted;
  }, 20.0));
  const auto* s = view(kWing)->get<vsm::StoresManagementStatus>();
  CHECK(s->stores_remaining == 0);
  CHECK(std::isfinite(s->impact_ground_range_m));
  CHECK(s->impact_ground_range_m > 300.0);
  CHECK(s->impact_ground_range_m < 900.0);
  CHECK(s->impact_latitude_rad * 180.0 / M_PI == Approx(47.0).margin(0.05));
  CHECK(pump_until([&] { return alert(2002, "store 2 impact"); }, 5.0));
}
