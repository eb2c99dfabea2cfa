// Writes the seed datagrams of corpus/vsm_decode_fuzz/ (one file per datagram: Ed 2.5 frames of
// the common messages, one Ed 3 frame, one Ed 2.5 datagram of several frames). Not part of the
// build; run by hand after a format change, e.g. with a Release build in build/:
//   g++ -std=c++20 -Ilibvsm/include tests/fuzz/make_vsm_seeds.cpp build/libvsm/libavsim_vsm.a \
//       -lspdlog -lfmt -lpthread -o /tmp/make_vsm_seeds && /tmp/make_vsm_seeds tests/fuzz/corpus/vsm_decode_fuzz
// (messages the Ed 3 codec does not carry are reported "not encoded" and skipped).
#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>
#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"
#include "vsm/messages/message.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string out = argv[1];
  vsm::Edition25Codec ed25;
  vsm::Edition3Codec ed3;
  std::vector<std::pair<std::string, vsm::Message>> ms;
  { vsm::CucsAuthorisationRequest r; r.vsm_id = 0x07000001; r.requested_loi.add(2); r.requested_loi.add(4);
    r.controlled_station_mode = vsm::ControlledStationMode::RequestControl; ms.push_back({"auth_request", r}); }
  { vsm::VehicleId v; v.vsm_id = 0x07000001; v.tail_number = "TAIL-1"; v.mission_id = "M1"; ms.push_back({"vehicle_id", v}); }
  { vsm::VsmAuthorisationResponse a; a.loi_granted.add(2); a.loi_granted.add(4); ms.push_back({"auth_response", a}); }
  { vsm::InertialStates s; s.latitude_rad = 0.82; s.longitude_rad = 0.14; s.altitude_m = 1000; s.roll_rad = 0.1; ms.push_back({"inertial", s}); }
  { vsm::VehicleSteeringCommand c; c.altitude_command_type = vsm::AltitudeCommandType::Altitude; c.commanded_altitude_m = 900; ms.push_back({"steering", c}); }
  { vsm::MissionUploadCommand c; c.mission_id = "DEMO"; c.mission_plan_mode = vsm::MissionPlanMode::LoadMission; ms.push_back({"mission_upload", c}); }
  { vsm::PositionWaypoint w; w.waypoint_number = 1; w.latitude_rad = 0.82; w.longitude_rad = 0.14; w.altitude_m = 1050; w.next_waypoint = 2; ms.push_back({"waypoint", w}); }
  { vsm::AvRoute r; r.initial_waypoint_number = 1; r.route_id = "MAIN"; ms.push_back({"route", r}); }
  { vsm::LoiterWaypoint l; l.waypoint_number = 2; l.radius_m = 400; ms.push_back({"loiter", l}); }
  { vsm::MissionUploadDownloadStatus s; s.status = vsm::MissionTransferStatus::Complete; ms.push_back({"mission_status", s}); }
  { vsm::FieldConfigurationRequest f; f.request_type = vsm::FieldConfigurationRequestType::Loi4; ms.push_back({"field_request", f}); }
  { vsm::SubsystemStatusAlert a; a.text = "GPS LOST"; ms.push_back({"alert", a}); }
  int n = 0;
  std::vector<std::uint8_t> multi;
  for (auto& [name, m] : ms) {
    for (int ed = 0; ed < 2; ++ed) {
      vsm::Codec& c = ed ? static_cast<vsm::Codec&>(ed3) : static_cast<vsm::Codec&>(ed25);
      vsm::Header h; h.time_s = 1.8e9 + n; h.vehicle_id = 0x07000101; h.cucs_id = 0x0700FF01; h.instance_id = 7 + n;
      std::array<std::uint8_t, 640> buf{};
      auto e = c.encode(h, m, buf);
      if (!e.ok()) { std::fprintf(stderr, "%s ed%d: not encoded\n", name.c_str(), ed); continue; }
      std::ofstream(out + "/" + (ed ? "ed3_" : "ed25_") + name + ".bin", std::ios::binary).write(reinterpret_cast<char*>(buf.data()), e.size);
      if (!ed && multi.size() < 500) multi.insert(multi.end(), buf.begin(), buf.begin() + e.size);
      ++n;
    }
  }
  std::ofstream(out + "/ed25_multi_frame.bin", std::ios::binary).write(reinterpret_cast<char*>(multi.data()), multi.size());
  std::printf("%d seeds\n", n + 1);
}
