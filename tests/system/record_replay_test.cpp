// avsim-vsm --record, avsim-replay and the Wireshark dissector (tools/wireshark/stanag4586.lua)
// end to end, over loopback UDP (127.0.0.1 only): 10 vehicles streaming at 10 Hz to a static
// monitor are recorded without loss (the file against the VSM's own counters and against what
// the monitor received), replayed with the same bytes, and decoded by tshark with no frame
// flagged; a CUCS session is replayed to a fresh VSM with the same bytes. The tshark parts skip
// (fail under CI=true) when tshark is absent; scripts/install-deps installs it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_paths.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/pcap.hpp"
#include "vsm/udp_transport.hpp"

namespace fs = std::filesystem;

namespace {

fs::path app(const std::string& name) { return test_paths::binary_dir() / "apps" / name / name; }
fs::path dissector() { return test_paths::source_dir() / "tools" / "wireshark" / "stanag4586.lua"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Proc {
  pid_t pid{-1};
  fs::path out, err;
  int status{-1};
};

Proc start(const fs::path& exe, const std::vector<std::string>& args, const fs::path& dir,
           const std::string& name) {
  Proc c;
  c.out = dir / (name + ".out");
  c.err = dir / (name + ".err");
  std::fflush(nullptr);
  c.pid = ::fork();
  if (c.pid == 0) {
    if (!std::freopen(c.out.c_str(), "w", stdout) || !std::freopen(c.err.c_str(), "w", stderr) ||
        !std::freopen("/dev/null", "r", stdin)) {
      ::_exit(127);
    }
    std::vector<std::string> copy = args;
    std::string e = exe.string();
    std::vector<char*> argv{e.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(e.c_str(), argv.data());
    ::_exit(127);
  }
  return c;
}

// @return true when the process has ended (status set); kills it after limit_s.
bool finished(Proc& c) {
  int st = 0;
  if (c.status >= 0) return true;
  if (::waitpid(c.pid, &st, WNOHANG) == c.pid) {
    c.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return true;
  }
  return false;
}
void wait_for(Proc& c, double limit_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (!finished(c)) {
    if (std::chrono::steady_clock::now() > end) ::kill(c.pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// The port avsim-vsm prints ("listening on 127.0.0.1:PORT"), waiting up to 20 s.
int listening_port(Proc& vsm) {
  const std::regex re("listening on [0-9.]+:([0-9]+)");
  for (int i = 0; i < 2000; ++i) {
    std::smatch m;
    const std::string text = slurp(vsm.out);
    if (std::regex_search(text, m, re)) return std::stoi(m[1]);
    if (finished(vsm)) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

// "datagrams in=X out=Y" and "recorded N datagrams (in=A out=B)".
struct Counters {
  long in{-1}, out{-1}, recorded{-1}, recorded_in{-1}, recorded_out{-1};
};
Counters counters_of(const std::string& text) {
  Counters c;
  std::smatch m;
  if (std::regex_search(text, m, std::regex("datagrams in=([0-9]+) out=([0-9]+)"))) {
    c.in = std::stol(m[1]);
    c.out = std::stol(m[2]);
  }
  if (std::regex_search(text, m, std::regex("recorded ([0-9]+) datagrams \\(in=([0-9]+) out=([0-9]+)\\)"))) {
    c.recorded = std::stol(m[1]);
    c.recorded_in = std::stol(m[2]);
    c.recorded_out = std::stol(m[3]);
  }
  return c;
}

using Bytes = std::vector<std::uint8_t>;

// Receive on `t` while `running` says so (and 0.5 s after), appending every datagram.
template <class Running>
void collect(vsm::UdpTransport& t, std::vector<Bytes>& into, Running running) {
  auto drain = [&] {
    t.receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) { into.emplace_back(d.begin(), d.end()); },
              1024);
  };
  while (running()) {
    (void)t.wait_readable(0.02);
    drain();
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (std::chrono::steady_clock::now() < end) {
    (void)t.wait_readable(0.02);
    drain();
  }
}

std::string scenario_json(int vehicles, const std::string& monitor, const std::string& edition) {
  std::ostringstream s;
  s << "{ \"name\": \"record-test\", \"seed\": 3, \"step_s\": 0.02, \"vehicles\": [";
  for (int i = 0; i < vehicles; ++i) {
    s << (i ? "," : "") << "{ \"id\": \"uav-" << i << "\", \"aircraft\": \"tactical_uav\", "
      << "\"config\": \"vehicles/tactical_uav.json\", \"initial\": { \"latitude_deg\": "
      << 47.0 + 0.01 * i << ", \"longitude_deg\": 8.0, \"altitude_m\": 1000, "
      << "\"airspeed_m_s\": 41.7, \"heading_deg\": 0 } }";
  }
  s << "], \"vsm\": { \"edition\": \"" << edition << "\", \"status_rates_hz\": { \"101\": 10 }, "
    << "\"static_monitors\": [ { \"cucs_id\": \"0x0700FF10\", \"address\": \"" << monitor << "\" } ] } }";
  return s.str();
}

bool have_tshark() { return std::system("tshark --version > /dev/null 2>&1") == 0; }

// Runs tshark with the dissector on `pcap` and returns its standard output.
std::string tshark(const fs::path& pcap, const std::string& args) {
  const std::string cmd = "tshark -X lua_script:" + dissector().string() + " -r " + pcap.string() +
                          " " + args + " 2>/dev/null";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) if (!l.empty()) out.push_back(l);
  return out;
}

const char* const kFlagged =
    "-Y \"_ws.malformed || stanag4586.malformed || stanag4586.checksum.bad || "
    "stanag4586.unknown_type || stanag4586.checksum.ok == 0\"";

}  // namespace

TEST_CASE("avsim-vsm --record: 10 vehicles at 10 Hz recorded without loss, replayed with the same "
          "bytes, decoded by tshark without a malformed frame", "[system][record]") {
  for (const char* a : {"avsim-vsm", "avsim-replay"}) {
    if (!fs::exists(app(a))) FAIL("build the " << a << " target first (ctest builds it first)");
  }
  test_paths::ScratchDir dir{"avsim_record"};
  vsm::UdpOptions uo;
  uo.bind_address = "127.0.0.1";
  uo.port = 0;
  uo.receive_buffer_bytes = 8 << 20;
  vsm::UdpTransport monitor{uo};
  dir.write("scenario.json", scenario_json(10, monitor.local_endpoint().to_string(), "2.5"));
  const fs::path pcap = dir.path / "session.pcap";
  // 6 s of wall time (the VSM paces status by the wall clock): 10 vehicles x 10 Hz of #101
  // plus the other default-rate messages.
  Proc vsm = start(app("avsim-vsm"),
                   {(dir.path / "scenario.json").string(),
                    "--data=" + (test_paths::source_dir() / "data").string(), "--listen=127.0.0.1",
                    "--port=0", "--speed=10", "--wall-limit=6", "--quiet", "--record=" + pcap.string()},
                   dir.path, "vsm");
  std::vector<Bytes> received;
  collect(monitor, received, [&] { return !finished(vsm); });
  wait_for(vsm, 30);
  const std::string vsm_out = slurp(vsm.out) + slurp(vsm.err);
  INFO("avsim-vsm: " << vsm_out);
  REQUIRE(vsm.status == 0);
  const Counters c = counters_of(vsm_out);
  const std::vector<vsm::PcapPacket> packets = vsm::read_pcap(pcap.string());
  // Without loss: the file holds every datagram the VSM counted, and the monitor got them all.
  CHECK(c.out >= 200);  // datagrams: the VSM packs several frames in one
  CHECK(c.recorded_out == c.out);
  CHECK(c.recorded_in == c.in);
  CHECK(static_cast<long>(packets.size()) == c.in + c.out);
  std::vector<Bytes> recorded_out;
  const vsm::Endpoint mon = monitor.local_endpoint();
  for (const auto& p : packets) {
    if (p.destination == mon) recorded_out.push_back(p.payload);
    CHECK(std::isfinite(p.time_s));
  }
  CHECK(static_cast<long>(recorded_out.size()) == c.out);
  // 10 vehicles x 10 Hz of Inertial States (#101) over ~6 s, minus the start-up.
  {
    vsm::Edition25Codec codec;
    vsm::Header h;
    vsm::Message m;
    std::map<std::uint32_t, int> per_vehicle;
    for (const auto& d : recorded_out) {
      codec.decode_datagram(std::span<const std::uint8_t>(d), h, m,
                            [&](const vsm::FrameResult& r, const vsm::Header& fh, const vsm::Message& msg) {
        if (r.ok() && std::holds_alternative<vsm::InertialStates>(msg)) ++per_vehicle[fh.vehicle_id];
      });
    }
    CHECK(per_vehicle.size() == 10);
    for (const auto& [id, n] : per_vehicle) {
      INFO("vehicle " << id);
      CHECK(n >= 45);  // 10 Hz for >= 4.5 s of the 6 s
      CHECK(n <= 75);
    }
  }
  CHECK(received == recorded_out);
  // Real time stamps, in order, spanning the run.
  REQUIRE(packets.size() > 2);
  CHECK(packets.back().time_s - packets.front().time_s == Approx(6.0).margin(1.5));
  CHECK(std::fabs(packets.front().time_s -
                  std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()) < 120.0);

  // Replay the VSM side to a second monitor, 3x faster: the same bytes in the same order.
  vsm::UdpTransport monitor2{uo};
  Proc replay = start(app("avsim-replay"),
                      {pcap.string(), "--side=vsm", "--to=" + monitor2.local_endpoint().to_string(),
                       "--speed=3", "--linger=0.2", "--quiet"},
                      dir.path, "replay");
  std::vector<Bytes> replayed;
  const auto t0 = std::chrono::steady_clock::now();
  collect(monitor2, replayed, [&] { return !finished(replay); });
  const double replay_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  wait_for(replay, 30);
  INFO("avsim-replay: " << slurp(replay.out) << slurp(replay.err));
  CHECK(replay.status == 0);
  CHECK(replayed.size() == recorded_out.size());
  CHECK(replayed == recorded_out);
  CHECK(replay_wall_s == Approx(6.0 / 3.0 + 0.7).margin(1.0));  // paced: 6 s recorded / 3

  // tshark with the dissector: every datagram is STANAG 4586, none flagged, and the decoded
  // Inertial States agree with libvsm's decoder.
  if (!have_tshark()) AVSIM_SKIP_TEST("tshark not installed (scripts/install-deps installs it)");
  CHECK(lines_of(tshark(pcap, "-Y stanag4586 -T fields -e frame.number")).size() == packets.size());
  CHECK(lines_of(tshark(pcap, kFlagged + std::string(" -T fields -e frame.number"))).empty());
  const auto rows = lines_of(tshark(pcap, "-Y \"stanag4586.type == 101\" -T fields -E separator=, "
                                          "-E \"aggregator=;\" -e frame.number -e stanag4586.vehicle_id "
                                          "-e stanag4586.inertial_states.latitude_rad "
                                          "-e stanag4586.inertial_states.altitude_m"));
  REQUIRE(rows.size() >= 100);
  auto split = [](const std::string& text, char sep) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string x; std::getline(in, x, sep);) out.push_back(x);
    return out;
  };
  vsm::Edition25Codec codec;
  int compared = 0;
  for (std::size_t i = 0; i < rows.size(); i += rows.size() / 10) {
    INFO("tshark row: " << rows[i]);
    const auto cols = split(rows[i], ',');
    REQUIRE(cols.size() == 4);
    const auto ids = split(cols[1], ';');
    const auto lats = split(cols[2], ';');
    const auto alts = split(cols[3], ';');
    // The same datagram through libvsm's decoder: every frame's vehicle ID, every #101's values.
    const auto& payload = packets.at(std::stoul(cols[0]) - 1).payload;
    vsm::Header h;
    vsm::Message m;
    std::vector<std::uint32_t> want_ids;
    std::vector<vsm::InertialStates> want;
    codec.decode_datagram(std::span<const std::uint8_t>(payload), h, m,
                          [&](const vsm::FrameResult& r, const vsm::Header& fh, const vsm::Message& msg) {
      if (!r.ok()) return;
      want_ids.push_back(fh.vehicle_id);
      if (const auto* s = std::get_if<vsm::InertialStates>(&msg)) want.push_back(*s);
    });
    REQUIRE(ids.size() == want_ids.size());
    REQUIRE(lats.size() == want.size());
    REQUIRE(alts.size() == want.size());
    for (std::size_t k = 0; k < ids.size(); ++k) CHECK(std::stoul(ids[k], nullptr, 16) == want_ids[k]);
    for (std::size_t k = 0; k < want.size(); ++k) {
      CHECK(std::stod(lats[k]) == Approx(want[k].latitude_rad).epsilon(1e-12));
      CHECK(std::stod(alts[k]) == Approx(want[k].altitude_m).margin(1e-3));
      CHECK(std::stod(alts[k]) == Approx(1000.0).margin(300.0));
      CHECK(std::stod(lats[k]) * 180.0 / 3.141592653589793 == Approx(47.05).margin(0.1));
      ++compared;
    }
  }
  CHECK(compared >= 10);
}

TEST_CASE("the dissector decodes Ed 3 recordings and flags bad checksums and truncated frames",
          "[system][record]") {
  if (!fs::exists(app("avsim-vsm"))) FAIL("build the avsim-vsm target first");
  if (!have_tshark()) AVSIM_SKIP_TEST("tshark not installed (scripts/install-deps installs it)");
  test_paths::ScratchDir dir{"avsim_record_ed3"};
  vsm::UdpOptions uo;
  uo.bind_address = "127.0.0.1";
  uo.port = 0;
  vsm::UdpTransport monitor{uo};
  dir.write("scenario.json", scenario_json(2, monitor.local_endpoint().to_string(), "3"));
  const fs::path pcap = dir.path / "ed3.pcap";
  Proc vsm = start(app("avsim-vsm"),
                   {(dir.path / "scenario.json").string(),
                    "--data=" + (test_paths::source_dir() / "data").string(), "--listen=127.0.0.1",
                    "--port=0", "--speed=1", "--wall-limit=3", "--quiet", "--record=" + pcap.string()},
                   dir.path, "vsm");
  std::vector<Bytes> received;
  collect(monitor, received, [&] { return !finished(vsm); });
  wait_for(vsm, 30);
  INFO("avsim-vsm: " << slurp(vsm.out) << slurp(vsm.err));
  REQUIRE(vsm.status == 0);
  const auto packets = vsm::read_pcap(pcap.string());
  REQUIRE(packets.size() >= 20);
  CHECK(lines_of(tshark(pcap, "-Y stanag4586 -T fields -e frame.number")).size() == packets.size());
  CHECK(lines_of(tshark(pcap, kFlagged + std::string(" -T fields -e frame.number"))).empty());
  const auto rows = lines_of(tshark(pcap, "-Y \"stanag4586.type == 4000\" -T fields -E separator=, "
                                          "-E occurrence=f -e stanag4586.e3_inertial_states.altitude_m "
                                          "-e stanag4586.e3_inertial_states.longitude_rad "
                                          "-e stanag4586.e3.source_id"));
  REQUIRE(rows.size() >= 10);
  for (const auto& r : rows) {
    INFO(r);
    std::istringstream row(r);
    std::string alt, lon, src;
    std::getline(row, alt, ',');
    std::getline(row, lon, ',');
    std::getline(row, src, ',');
    CHECK(std::stod(alt) == Approx(1000.0).margin(300.0));
    CHECK(std::stod(lon) * 180.0 / 3.141592653589793 == Approx(8.0).margin(0.05));
    const auto id = std::stoul(src, nullptr, 16);
    CHECK((id == 0x07000101u || id == 0x07000102u));
  }

  // Damaged copies of a recorded datagram: a wrong checksum, then a truncated frame.
  const fs::path bad = dir.path / "bad.pcap";
  {
    vsm::PcapWriter w{bad.string()};
    Bytes wrong_sum = packets[0].payload;
    wrong_sum.back() ^= 0x01;
    Bytes truncated = packets[0].payload;
    truncated.resize(truncated.size() - 3);
    w.write(packets[0].time_s, packets[0].source, packets[0].destination, packets[0].payload);
    w.write(packets[0].time_s, packets[0].source, packets[0].destination, wrong_sum);
    w.write(packets[0].time_s, packets[0].source, packets[0].destination, truncated);
  }
  CHECK(lines_of(tshark(bad, "-Y stanag4586.checksum.bad -T fields -e frame.number")) ==
        std::vector<std::string>{"2"});
  CHECK(lines_of(tshark(bad, "-Y stanag4586.malformed -T fields -e frame.number")) ==
        std::vector<std::string>{"3"});
}

TEST_CASE("the dissector decodes the Ed 2.5 payload messages (#200-#308) field by field as libvsm "
          "encodes them", "[system][record][payload]") {
  if (!have_tshark()) AVSIM_SKIP_TEST("tshark not installed (scripts/install-deps installs it)");
  test_paths::ScratchDir dir{"avsim_payload_dissector"};
  const fs::path pcap = dir.path / "payload.pcap";
  const vsm::Endpoint cucs = vsm::Endpoint::parse("10.0.1.1:4587");
  const vsm::Endpoint vsm_at = vsm::Endpoint::parse("10.0.0.1:4586");
  vsm::PayloadSteeringCommand steer;
  steer.station.add(2);
  steer.zoom = vsm::ZoomCommand::ZoomIn;
  steer.altitude_m = 432.125;
  steer.focus_type = vsm::FocusType::Manual;
  vsm::EoIrLaserPayloadCommand eo;
  eo.station.add(1);
  eo.system_operating_mode = vsm::PayloadOperatingMode::Active;
  eo.pointing_mode = vsm::PayloadPointingMode::TargetSlaved;
  vsm::PayloadBayCommand bay;
  bay.station.add(2);
  bay.doors = vsm::PayloadBayDoor::Open;
  vsm::PayloadConfiguration pc;
  pc.vsm_id = 0x07000001;
  pc.stations_available = vsm::StationSet::from_bits(0x3);
  pc.station.add(2);
  pc.payload_type = vsm::PayloadType::Dispensable;
  vsm::EoIrConfiguration ec;
  ec.station.add(1);
  ec.eo_ir_type = "TURRET-9";
  ec.eo_vertical_pixels = 1080;
  ec.ir_horizontal_pixels = -1;  // I2: signed
  vsm::EoIrLaserOperatingState st;
  st.station.add(1);
  st.image_position_valid = true;
  st.image_altitude_m = 312.5;
  st.reported_range_m = 1024.75;
  vsm::PayloadBayStatus bs;
  bs.station.add(2);
  bs.door_status = vsm::PayloadBayDoor::Open;
  {
    vsm::PcapWriter w{pcap.string()};
    vsm::Edition25Codec codec;
    const vsm::Message msgs[] = {steer, eo, bay, pc, ec, st, bs};
    double t = 1.8e9;
    for (const auto& m : msgs) {
      vsm::Header h;
      h.time_s = t;
      h.vehicle_id = 0x07000101;
      h.cucs_id = 0x0700FF01;
      std::array<std::uint8_t, 640> buf{};
      const auto e = codec.encode(h, m, buf);
      REQUIRE(e.ok());
      const bool up = message_info(kind_of(m)).direction == vsm::Direction::CucsToVehicle;
      w.write(t, up ? cucs : vsm_at, up ? vsm_at : cucs, Bytes(buf.begin(), buf.begin() + static_cast<long>(e.size)));
      t += 0.1;
    }
  }
  CHECK(lines_of(tshark(pcap, "-Y stanag4586 -T fields -e frame.number")).size() == 7);
  CHECK(lines_of(tshark(pcap, kFlagged + std::string(" -T fields -e frame.number"))).empty());
  auto field = [&](const std::string& name) {
    const auto l = lines_of(tshark(pcap, "-Y " + name + " -T fields -e " + name));
    return l.size() == 1 ? l[0] : std::string("(") + std::to_string(l.size()) + " rows)";
  };
  CHECK(field("stanag4586.payload_steering_command.altitude_m") == "432.125");  // D8
  CHECK(field("stanag4586.payload_steering_command.zoom") == "2");
  CHECK(field("stanag4586.payload_steering_command.focus_type") == "1");
  CHECK(field("stanag4586.eo_ir_laser_payload_command.system_operating_mode") == "5");
  CHECK(field("stanag4586.eo_ir_laser_payload_command.pointing_mode") == "5");
  CHECK(field("stanag4586.payload_bay_command.doors") == "1");
  CHECK(field("stanag4586.payload_configuration.vsm_id") == "117440513");
  CHECK(field("stanag4586.payload_configuration.stations_available") == "0x00000003");
  CHECK(field("stanag4586.payload_configuration.payload_type") == "7");
  CHECK(field("stanag4586.eo_ir_configuration.eo_ir_type") == "TURRET-9");
  CHECK(field("stanag4586.eo_ir_configuration.eo_vertical_pixels") == "1080");
  CHECK(field("stanag4586.eo_ir_configuration.ir_horizontal_pixels") == "-1");
  CHECK(field("stanag4586.eo_ir_laser_operating_state.image_position_valid") == "1");
  CHECK(field("stanag4586.eo_ir_laser_operating_state.image_altitude_m") == "312.5");
  CHECK(field("stanag4586.eo_ir_laser_operating_state.reported_range_m") == "1024.75");
  CHECK(field("stanag4586.payload_bay_status.door_status") == "1");
  // Enumerations are shown by name.
  const std::string verbose = tshark(pcap, "-V");
  for (const char* named : {"Active (5)", "TargetSlaved (5)", "ZoomIn (2)", "Dispensable (7)", "Open (1)"}) {
    INFO(named);
    CHECK(verbose.find(named) != std::string::npos);
  }
}

TEST_CASE("the dissector flags short NUL-terminated strings as malformed, and reads them with its "
          "short-strings preference", "[system][record][strings]") {
  if (!have_tshark()) AVSIM_SKIP_TEST("tshark not installed (scripts/install-deps installs it)");
  test_paths::ScratchDir dir{"avsim_short_strings_dissector"};
  const fs::path pcap = dir.path / "short.pcap";
  {
    // #801 Route ID "RT1" + NUL (4 bytes for C33), #800 Mission ID "SKYMISSION" + NUL (11 for C20):
    // the bytes tests/vsm/short_strings_test.cpp writes by hand.
    vsm::CodecConfig c;
    c.edition25.write_short_strings = true;
    vsm::Edition25Codec codec{c};
    vsm::AvRoute route;
    route.initial_waypoint_number = 1;
    route.route_id = "RT1";
    route.route_type = vsm::RouteType::Flight;
    vsm::MissionUploadCommand load;
    load.mission_id = "SKYMISSION";
    load.mission_plan_mode = vsm::MissionPlanMode::LoadMission;
    vsm::PcapWriter w{pcap.string()};
    double t = 1.8e9;
    for (const vsm::Message& m : {vsm::Message{route}, vsm::Message{load}}) {
      vsm::Header h;
      h.time_s = t;
      h.vehicle_id = 0x07000101;
      h.cucs_id = 0x0700FF01;
      std::array<std::uint8_t, 640> buf{};
      const auto e = codec.encode(h, m, buf);
      REQUIRE(e.ok());
      CHECK(e.size == (std::holds_alternative<vsm::AvRoute>(m) ? 30u + 23u + 4u : 30u + 30u + 4u));
      w.write(t, vsm::Endpoint::parse("10.0.1.1:4587"), vsm::Endpoint::parse("10.0.0.1:4586"),
              Bytes(buf.begin(), buf.begin() + static_cast<long>(e.size)));
      t += 0.1;
    }
  }
  CHECK(lines_of(tshark(pcap, "-Y stanag4586.malformed -T fields -e frame.number")) ==
        std::vector<std::string>{"1", "2"});
  const std::string pref = "-o stanag4586.short_strings:TRUE ";
  CHECK(lines_of(tshark(pcap, pref + kFlagged + " -T fields -e frame.number")).empty());
  CHECK(lines_of(tshark(pcap, pref + "-Y \"stanag4586.type == 801\" -T fields -e stanag4586.av_route.route_id "
                                     "-e stanag4586.av_route.route_type")) ==
        std::vector<std::string>{"RT1\t2"});
  CHECK(lines_of(tshark(pcap, pref + "-Y \"stanag4586.type == 800\" -T fields "
                                     "-e stanag4586.mission_upload_command.mission_id "
                                     "-e stanag4586.mission_upload_command.mission_plan_mode")) ==
        std::vector<std::string>{"SKYMISSION\t2"});
}

TEST_CASE("avsim-replay plays a recorded CUCS session to a fresh VSM with the same bytes",
          "[system][record]") {
  for (const char* a : {"avsim-vsm", "avsim-replay", "avsim-cucs"}) {
    if (!fs::exists(app(a))) FAIL("build the " << a << " target first (ctest builds it first)");
  }
  test_paths::ScratchDir dir{"avsim_replay"};
  const std::string data = "--data=" + (test_paths::source_dir() / "data").string();
  const std::string scenario = (test_paths::source_dir() / "data" / "scenarios" / "default.json").string();
  // The original session: a CUCS discovers, authorises, reads the fields, switches modes.
  const fs::path original = dir.path / "original.pcap";
  Proc vsm = start(app("avsim-vsm"), {scenario, data, "--listen=127.0.0.1", "--port=0", "--speed=1",
                                      "--wall-limit=30", "--quiet", "--record=" + original.string()},
                   dir.path, "vsm1");
  const int port = listening_port(vsm);
  REQUIRE(port > 0);
  const fs::path script = dir.write("cucs.txt", "discover\nauthorise 2 4\nexpect-control yes\n"
                                                "fields 4\nmode loiter\nwait-mode loiter 10\n"
                                                "sleep 1\nrelinquish 4\nstatus\n");
  Proc cucs = start(app("avsim-cucs"), {"--vsm=127.0.0.1:" + std::to_string(port),
                                        "--script=" + script.string(), "--wall-limit=25"},
                    dir.path, "cucs");
  wait_for(cucs, 30);
  INFO("avsim-cucs: " << slurp(cucs.out) << slurp(cucs.err));
  REQUIRE(cucs.status == 0);
  ::kill(vsm.pid, SIGTERM);
  wait_for(vsm, 20);
  REQUIRE(vsm.status == 0);

  // Replay the CUCS side to a fresh VSM that records too.
  const fs::path again = dir.path / "replayed.pcap";
  Proc vsm2 = start(app("avsim-vsm"), {scenario, data, "--listen=127.0.0.1", "--port=0", "--speed=1",
                                       "--wall-limit=30", "--quiet", "--record=" + again.string()},
                    dir.path, "vsm2");
  const int port2 = listening_port(vsm2);
  REQUIRE(port2 > 0);
  Proc replay = start(app("avsim-replay"), {original.string(), "--side=cucs",
                                            "--to=127.0.0.1:" + std::to_string(port2), "--compare",
                                            "--linger=1", "--quiet"},
                      dir.path, "replay");
  wait_for(replay, 40);
  ::kill(vsm2.pid, SIGTERM);
  wait_for(vsm2, 20);
  const std::string replay_out = slurp(replay.out) + slurp(replay.err);
  INFO("avsim-replay: " << replay_out);
  CHECK((replay.status == 0 || replay.status == 1));  // 1: some periodic counts differ
  // The authorisation was answered as in the recording, and the report names message types.
  CHECK(std::regex_search(replay_out, std::regex("#21 +recorded=([1-9]) +received=\\1 .* ok")));
  CHECK(std::regex_search(replay_out, std::regex("#101 +recorded=[1-9][0-9]* +received=[1-9]")));

  auto inbound = [](const fs::path& f, int vsm_port) {
    std::vector<Bytes> out;
    for (const auto& p : vsm::read_pcap(f.string())) {
      if (p.destination.port == vsm_port) out.push_back(p.payload);
    }
    return out;
  };
  const auto a = inbound(original, port);
  const auto b = inbound(again, port2);
  CHECK(a.size() >= 5);
  CHECK(a == b);  // the VSM under test received exactly the recorded CUCS datagrams
}
