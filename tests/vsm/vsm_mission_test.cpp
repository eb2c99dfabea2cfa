// VSM missions: upload with every item type, Load, the two buffers, cancel, clear, download
// (whole and single waypoint) with percent complete.
#include <catch2/catch.hpp>

#include <vector>

#include "vsm_rig.hpp"

using namespace vsm_test;
using vsm::MissionTransferStatus;
using vsm::RefusalReason;

namespace {

// Values exact in F4 so that a round trip through the wire is bit-identical.
vsm::Mission demo_mission(int waypoints = 3) {
  vsm::Mission m;
  m.mission_id = "DEMO-1";
  vsm::AvRoute r;
  r.initial_waypoint_number = 1;
  r.route_id = "ROUTE-A";
  r.route_type = vsm::RouteType::Flight;
  m.items.push_back(r);
  for (int i = 1; i <= waypoints; ++i) {
    vsm::PositionWaypoint w;
    w.waypoint_number = static_cast<std::uint16_t>(i);
    w.latitude_rad = 0.875 + 0.001 * i;
    w.longitude_rad = 0.125 + 0.001 * i;
    w.altitude_m = 500.0 + 50 * i;
    w.altitude_type = vsm::AltitudeType::Baro;
    w.speed_m_s = 25.5;
    w.speed_type = vsm::WaypointSpeedType::True;
    w.next_waypoint = static_cast<std::uint16_t>(i == waypoints ? 1 : i + 1);
    w.turn_type = vsm::TurnType::Flyover;
    m.items.push_back(w);
  }
  vsm::LoiterWaypoint lw;
  lw.waypoint_number = 2;
  lw.loiter_time_s = 120;
  lw.loiter_type = vsm::LoiterType::Circular;
  lw.radius_m = 300.0;
  lw.direction = vsm::LoiterDirection::CounterClockwise;
  m.items.push_back(lw);
  vsm::PayloadActionWaypoint pw;
  pw.waypoint_number = 2;
  pw.station = stations({1});
  pw.sensor_1_mode = 1;
  pw.starepoint_latitude_rad = 0.876;
  pw.starepoint_longitude_rad = 0.126;
  pw.starepoint_altitude_m = 100.0;
  m.items.push_back(pw);
  vsm::AirframeActionWaypoint aw;
  aw.waypoint_number = 3;
  aw.function = 4;
  aw.enumerated_state = 1;
  m.items.push_back(aw);
  vsm::VehicleSpecificWaypoint vw;
  vw.waypoint_number = 1;
  vw.tag_type = 9;
  vw.data = "DROP";
  m.items.push_back(vw);
  return m;
}

struct MissionRig : Rig {
  vsm::CucsClient& a;
  vsm::CucsClient& b;
  std::vector<vsm::MissionUploadDownloadStatus> statuses_a;
  explicit MissionRig(vsm::VsmConfig c = immediate_config()) : Rig(c), a(add_cucs(kA)), b(add_cucs(kB)) {
    authorise(a, kV1, levels({2, 4}));
    authorise(b, kV1, levels({2}));
    a.set_message_handler([this](const vsm::Header&, const vsm::Message& m) {
      if (const auto* s = std::get_if<vsm::MissionUploadDownloadStatus>(&m)) statuses_a.push_back(*s);
    });
  }
  void upload(const vsm::Mission& m) {
    (void)a.upload_mission(kV1, m, t);
    step(3);
  }
};

}  // namespace

TEST_CASE("a mission upload with every item type loads, becomes current and downloads identical",
          "[vsm]") {
  MissionRig rig;
  const vsm::Mission m = demo_mission();
  REQUIRE(m.validate(nullptr));
  rig.upload(m);
  CHECK(rig.a.vehicle(kV1)->upload_complete);
  REQUIRE_FALSE(rig.statuses_a.empty());
  CHECK(rig.statuses_a.back().status == MissionTransferStatus::Complete);
  CHECK(rig.statuses_a.back().percent_complete == 100);
  CHECK(rig.v1.current_mission() == m);
  CHECK(rig.vsm->incoming_mission(kV1)->empty());

  SECTION("a monitoring CUCS downloads it back, message for message") {
    (void)rig.b.download_mission(kV1, rig.t);
    rig.step(5);
    const auto* view = rig.b.vehicle(kV1);
    CHECK(view->download_complete);
    CHECK(view->downloaded.items == m.items);
    // The Mission ID comes back too (in the #20 sent ahead of the items): the whole plan equals.
    CHECK(view->downloaded.mission_id.view() == m.mission_id.view());
    CHECK(view->downloaded == m);
    // Vehicle ID (#20) names the current mission from now on, e.g. on discovery.
    auto& c = rig.add_cucs(kC);
    c.discover(rig.t);
    rig.step(2);
    REQUIRE(c.vehicle(kV1) != nullptr);
    REQUIRE(c.vehicle(kV1)->identity.has_value());
    CHECK(c.vehicle(kV1)->identity->mission_id.view() == "DEMO-1");
  }
  SECTION("the download is paced and reports percent complete") {
    vsm::VsmConfig cfg = immediate_config();
    cfg.transfer_messages_per_poll = 2;
    MissionRig paced(cfg);
    paced.upload(m);
    paced.statuses_a.clear();
    (void)paced.a.download_mission(kV1, paced.t);
    paced.step(10);
    // 8 items, 2 per poll: 0 (start), 25, 50, 75, then Complete 100.
    std::vector<int> percents;
    for (const auto& s : paced.statuses_a) percents.push_back(s.percent_complete);
    CHECK(percents == std::vector<int>{0, 25, 50, 75, 100});
    CHECK(paced.statuses_a.back().status == MissionTransferStatus::Complete);
    CHECK(paced.a.vehicle(kV1)->downloaded == m);
  }
  SECTION("cancel stops a paced download") {
    vsm::VsmConfig cfg = immediate_config();
    cfg.transfer_messages_per_poll = 2;
    MissionRig paced(cfg);
    paced.upload(m);
    (void)paced.b.download_mission(kV1, paced.t);
    paced.step(1);  // the request arrives; 2 of 8 items go out
    vsm::MissionUploadCommand cancel;
    cancel.mission_plan_mode = vsm::MissionPlanMode::CancelUploadDownload;
    (void)paced.b.send(kV1, cancel, paced.t);
    paced.step(10);
    const auto* view = paced.b.vehicle(kV1);
    CHECK_FALSE(view->download_complete);
    CHECK(view->mission_status->status == MissionTransferStatus::Aborted);
    // 2 of 8 items came before the cancel landed: a partial download is never the mission.
    CHECK(view->downloaded.items.empty());
    // The Aborted answers a Cancel sent behind the client's back: the download is incomplete
    // and fails at the client's retry timeout (one attempt in this rig).
    CHECK(view->download_outcome.state == vsm::TransferState::InProgress);
    paced.step(250);
    CHECK(view->download_outcome.state == vsm::TransferState::Failed);
    CHECK(view->download_outcome.reason.find("no complete answer within 2.0 s") == 0);
    CHECK(paced.v1.current_mission() == m);     // a download cancel touches nothing
  }
  SECTION("single waypoint download returns that waypoint's items") {
    (void)rig.b.download_waypoint(kV1, 2, rig.t);
    rig.step(3);
    const auto& items = rig.b.vehicle(kV1)->downloaded.items;
    CHECK(rig.b.vehicle(kV1)->downloaded.mission_id.view() == m.mission_id.view());
    REQUIRE(items.size() == 3);
    CHECK(std::get<vsm::PositionWaypoint>(items[0]).waypoint_number == 2);
    CHECK(std::holds_alternative<vsm::LoiterWaypoint>(items[1]));
    CHECK(std::holds_alternative<vsm::PayloadActionWaypoint>(items[2]));
    (void)rig.b.download_waypoint(kV1, 42, rig.t);  // no such waypoint
    rig.step(3);
    CHECK_FALSE(rig.b.vehicle(kV1)->download_complete);
    CHECK(rig.b.vehicle(kV1)->mission_status->status == MissionTransferStatus::Aborted);
  }
  SECTION("a failed second upload leaves the flying mission untouched") {
    vsm::Mission bad = demo_mission(4);
    std::get<vsm::PositionWaypoint>(bad.items[2]).next_waypoint = 99;  // dangling
    rig.upload(bad);
    CHECK_FALSE(rig.a.vehicle(kV1)->upload_complete);
    CHECK(rig.statuses_a.back().status == MissionTransferStatus::Aborted);
    CHECK(rig.refused(RefusalReason::MissionInvalid) == 1);
    CHECK(rig.v1.current_mission() == m);
    CHECK(rig.vsm->incoming_mission(kV1)->empty());
  }
  SECTION("an invalid item aborts the upload at once") {
    vsm::Mission bad = demo_mission(2);
    std::get<vsm::PositionWaypoint>(bad.items[1]).latitude_rad = 2.0;  // beyond the pole
    rig.upload(bad);
    CHECK(rig.refused(RefusalReason::MissionInvalid) == 1);
    CHECK(rig.refused(RefusalReason::NothingToLoad) == 0);  // the rest was ignored, not reloaded
    CHECK(rig.statuses_a.back().status == MissionTransferStatus::Aborted);
    CHECK(rig.v1.current_mission() == m);
  }
  SECTION("a vehicle that refuses the plan keeps its mission") {
    rig.v1.set_refuse_missions(true);
    rig.upload(demo_mission(5));
    CHECK(rig.refused(RefusalReason::VehicleRejected) == 1);
    CHECK(rig.statuses_a.back().status == MissionTransferStatus::Aborted);
    CHECK(rig.v1.current_mission() == m);
  }
  SECTION("clear empties the current mission") {
    vsm::MissionUploadCommand c;
    c.mission_plan_mode = vsm::MissionPlanMode::ClearMission;
    (void)rig.a.send(kV1, c, rig.t);
    rig.step(2);
    CHECK(rig.v1.current_mission().empty());
    CHECK(rig.statuses_a.back().status == MissionTransferStatus::Complete);
  }
}

TEST_CASE("cancel empties the incoming buffer, the next Load has nothing to load", "[vsm]") {
  MissionRig rig;
  const vsm::Mission m = demo_mission();
  std::vector<vsm::Message> items;
  for (const auto& i : m.items) std::visit([&](const auto& x) { items.emplace_back(x); }, i);
  (void)rig.a.send_all(kV1, items, rig.t);
  rig.step(2);
  CHECK(rig.vsm->incoming_mission(kV1)->items.size() == m.items.size());
  CHECK(rig.v1.current_mission().empty());  // nothing flies before Load
  vsm::MissionUploadCommand cancel;
  cancel.mission_plan_mode = vsm::MissionPlanMode::CancelUploadDownload;
  (void)rig.a.send(kV1, cancel, rig.t);
  rig.step(2);
  CHECK(rig.vsm->incoming_mission(kV1)->empty());
  CHECK(rig.statuses_a.back().status == MissionTransferStatus::Aborted);
  vsm::MissionUploadCommand load;
  load.mission_plan_mode = vsm::MissionPlanMode::LoadMission;
  (void)rig.a.send(kV1, load, rig.t);
  rig.step(2);
  CHECK(rig.refused(RefusalReason::NothingToLoad) == 1);
  CHECK(rig.v1.current_mission().empty());
}

TEST_CASE("mission upload from a CUCS without control is refused and stores nothing", "[vsm]") {
  MissionRig rig;
  (void)rig.b.upload_mission(kV1, demo_mission(), rig.t);
  rig.step(3);
  CHECK(rig.refused(RefusalReason::NotInControl) == demo_mission().items.size() + 1);
  CHECK(rig.vsm->incoming_mission(kV1)->empty());
  CHECK(rig.v1.current_mission().empty());
}

TEST_CASE("the incoming buffer is bounded", "[vsm]") {
  vsm::VsmConfig cfg = immediate_config();
  cfg.max_mission_items = 4;
  MissionRig rig(cfg);
  rig.upload(demo_mission(5));
  CHECK(rig.refused(RefusalReason::MissionBufferFull) == 1);
  CHECK(rig.v1.current_mission().empty());
}

TEST_CASE("losing control mid-upload discards the incoming buffer", "[vsm]") {
  MissionRig rig;
  vsm::PositionWaypoint w;
  w.waypoint_number = 1;
  (void)rig.a.send(kV1, w, rig.t);
  rig.step(2);
  REQUIRE(rig.vsm->incoming_mission(kV1)->items.size() == 1);
  rig.authorise(rig.b, kV1, levels({2, 4}), vsm::ControlledStationMode::OverrideControl);
  CHECK(rig.vsm->controller(kV1) == kB);
  CHECK(rig.vsm->incoming_mission(kV1)->empty());
}

TEST_CASE("Mission::validate names the item and the problem", "[vsm]") {
  std::string why;
  vsm::Mission empty;
  CHECK_FALSE(empty.validate(&why));
  CHECK(why == "mission has no position waypoint");
  vsm::Mission m = demo_mission();
  std::get<vsm::LoiterWaypoint>(m.items[4]).waypoint_number = 8;
  CHECK_FALSE(m.validate(&why));
  CHECK(why == "item 4 (LoiterWaypoint): waypoint_number refers to no position waypoint");
  m = demo_mission();
  m.items.push_back(m.items[1]);
  CHECK_FALSE(m.validate(&why));
  CHECK(why == "item 8 (PositionWaypoint): waypoint 1 defined twice");
}

TEST_CASE("a plan without an AV Route is refused with its reason", "[vsm]") {
  MissionRig rig;
  vsm::Mission m;
  m.mission_id = "NOROUTE";
  vsm::PositionWaypoint w;
  w.waypoint_number = 1;
  w.latitude_rad = 0.8;
  w.longitude_rad = 0.14;
  w.altitude_m = 500;
  w.next_waypoint = 1;
  m.items.push_back(w);
  (void)rig.a.upload_mission(kV1, m, rig.t);
  rig.step(5);
  const auto* v = rig.a.vehicle(kV1);
  CHECK(v->upload_outcome.state == vsm::TransferState::Failed);
  CHECK(v->upload_outcome.reason.find("aborted by the VSM: MISSION REFUSED: no AV Route (#801)") == 0);
  CHECK(rig.refused(RefusalReason::MissionInvalid) == 1);

}
