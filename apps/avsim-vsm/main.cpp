// avsim-vsm: the simulator behind a STANAG 4586 VSM. Flies a scenario's vehicles in real time
// (times a speed factor) and serves CUCS over UDP. With no arguments: the default scenario with
// the console CUCS in demo mode against it, for a bounded time. Manual: docs/avsim-vsm.md.
#include <poll.h>
#include <unistd.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "avsim/json_text.hpp"
#include "avsim/scenario.hpp"
#include "avsim_vsm/adapter.hpp"
#include "avsim_vsm/codec_options.hpp"
#include "progress.hpp"
#include "avsim_vsm/dis_link.hpp"
#include "app_cli.hpp"
#include "control_channel.hpp"
#include "control_session.hpp"
#include "cucs_console.hpp"
#include "data_dir.hpp"
#include "avsim_vsm/mission_file.hpp"
#include "vsm/error.hpp"
#include "vsm/field_table.hpp"
#include "vsm/pcap.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Field configuration offered when the scenario names no field table: the commands this
// simulated vehicle accepts (LOI 4/5) and the status it reports (LOI 2).
const char* const kDefaultFields = R"({ "fields": [
  { "message": 42, "field": 4, "type": "enumerated", "loi": [4, 5],
    "enumerations": ["FlightDirector", "Waypoint", "Loiter"], "help": "Flight path control mode" },
  { "message": 43, "field": 5, "type": "double", "loi": [4, 5], "min": 100, "max": 4500,
    "min_display": 0, "max_display": 5000, "display_resolution": 1, "low_caution": 200,
    "low_warning": 150, "high_caution": 4000, "high_warning": 4300,
    "help": "Commanded altitude [m] WGS-84", "subsystem": 5 },
  { "message": 43, "field": 12, "type": "double", "loi": [4, 5], "min": 25, "max": 60,
    "min_display": 0, "max_display": 70, "display_resolution": 0.5, "low_caution": 30,
    "low_warning": 27, "high_caution": 55, "high_warning": 58, "help": "Commanded speed [m/s]" },
  { "message": 41, "field": 5, "type": "double", "loi": [4, 5], "min": 0, "max": 5000,
    "max_display": 5000, "display_resolution": 10, "help": "Loiter radius [m]" },
  { "message": 101, "field": 6, "type": "double", "loi": [2, 3, 4, 5], "min": -500, "max": 30000,
    "min_display": -500, "max_display": 30000, "display_resolution": 1, "help": "Altitude [m]" }
] })";

// The demo CUCS's mission: a triangle north-east of the start with a loiter at waypoint 3.
const char* const kDemoMission = R"({ "mission_id": "DEMO",
  "items": [
    { "type": "route", "initial_waypoint": 1, "route_id": "DEMO", "route_type": "Flight" },
    { "type": "position", "number": 1, "north_m": 1500, "east_m": 0, "altitude_m": 1050,
      "speed_m_s": 42, "next": 2 },
    { "type": "position", "number": 2, "north_m": 1500, "east_m": 1500, "altitude_m": 1100,
      "speed_m_s": 42, "next": 3 },
    { "type": "position", "number": 3, "north_m": 0, "east_m": 1500, "altitude_m": 1100,
      "speed_m_s": 40, "next": 1 },
    { "type": "loiter", "number": 3, "time_s": 60, "loiter_type": "Circular", "radius_m": 400,
      "direction": "Clockwise" }
  ] })";

struct Settings {
  std::string scenario;
  std::string data_dir;
  double speed{1.0};
  std::string listen{"127.0.0.1"};
  int port{4586};
  std::string edition{"2.5"};
  std::uint32_t vsm_id{0x07000001u};
  std::uint32_t vehicle_id_base{0x07000101u};
  double cucs_timeout_s{5.0};
  double end_s{0.0};           // simulated; 0 = until a signal
  double wall_limit_s{0.0};    // wall clock; 0 = none
  std::string fields_file;
  std::map<std::uint32_t, double> rates;
  std::vector<std::pair<std::uint32_t, std::string>> static_monitors;
  std::vector<std::string> multicast_groups;
  vsm::CodecConfig codec;
  bool quiet{false};
  bool demo{false};
  double demo_seconds{60.0};
  std::string dis_json;     // the scenario's "dis" object (JSON text), empty when none
  std::string dis_address;  // --dis HOST:PORT
};

// The longest run a time option may ask for (116 days): a larger value is a typo, not a run.
constexpr double kMaxRunS = 1.0e7;

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "avsim-vsm: " << what << " (see --help)\n";
  std::exit(2);
}

// Typed, range-checked values of the scenario's "vsm" section; every error names the file and
// the key ("default.json: vsm.port: 70000 is outside [0, 65535]").
std::uint32_t parse_id(const Json& j, const std::string& where) {
  if (j.is_number_unsigned()) {
    const std::uint64_t v = j.get<std::uint64_t>();
    if (v > 0xFFFFFFFFu) throw std::runtime_error(where + ": " + std::to_string(v) + " does not fit 32 bits");
    return static_cast<std::uint32_t>(v);
  }
  if (j.is_string()) {
    const std::string t = j.get<std::string>();
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
      v = std::stoull(t, &used, 0);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size() || t[0] == '-') {
      throw std::runtime_error(where + ": '" + t + "' is not an ID (a decimal number or \"0x...\" hexadecimal)");
    }
    if (v > 0xFFFFFFFFull) throw std::runtime_error(where + ": '" + t + "' does not fit 32 bits");
    return static_cast<std::uint32_t>(v);
  }
  throw std::runtime_error(where + ": not an ID (a number or a \"0x...\" string)");
}

long long integer_in(const Json& j, const std::string& where, long long lo, long long hi) {
  if (!j.is_number_integer()) throw std::runtime_error(where + ": " + j.dump() + " is not an integer");
  const long long v = j.get<long long>();
  if (v < lo || v > hi) {
    throw std::runtime_error(where + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]");
  }
  return v;
}

double number_in(const Json& j, const std::string& where, double lo, double hi) {
  if (!j.is_number()) throw std::runtime_error(where + ": " + j.dump() + " is not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << where << ": " << v << " is outside [" << lo << ", " << hi << "]";
    throw std::runtime_error(m.str());
  }
  return v;
}

std::string text_of(const Json& j, const std::string& where) {
  if (!j.is_string()) throw std::runtime_error(where + ": " + j.dump() + " is not a string");
  return j.get<std::string>();
}

// "HOST:port" (an IPv4 address or a host name, and a port 1..65535), resolved as libvsm does.
std::string endpoint_of(const Json& j, const std::string& where) {
  const std::string t = text_of(j, where);
  vsm::Endpoint e;
  try {
    e = vsm::Endpoint::resolve(t);
  } catch (const std::exception& ex) {
    throw std::runtime_error(where + ": " + ex.what());
  }
  if (t.find(':') == std::string::npos || e.port == 0) {
    throw std::runtime_error(where + ": '" + t + "' needs a port 1..65535 (HOST:port)");
  }
  return t;
}

// Take the "vsm" object out of the scenario (libavsim's format knows no such key) and apply it.
std::string apply_vsm_section(const std::string& file, Settings& s, bool port_given,
                              bool listen_given, bool edition_given) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  Json root;
  avsim::check_json_text(ss.str(), file);  // duplicate keys, binary files, numbers out of range
  try {
    root = Json::parse(ss.str(), nullptr, true, true);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": JSON parse error: " + e.what());
  }
  if (!root.is_object()) throw std::runtime_error(file + ": not a JSON object");
  if (root.contains("vsm")) {
    const Json v = root["vsm"];
    root.erase("vsm");
    if (!v.is_object()) throw std::runtime_error(file + ": vsm: not an object");
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string k = it.key();
      const std::string where = file + ": vsm." + k;
      const Json& x = it.value();
      if (k == "edition") {
        if (!edition_given) s.edition = x.is_string() ? x.get<std::string>() : x.dump();
      } else if (k == "listen") {
        const std::string a = text_of(x, where);
        if (a.empty()) throw std::runtime_error(where + ": empty address");
        if (!listen_given) s.listen = a;
      } else if (k == "port") {
        const int p = static_cast<int>(integer_in(x, where, 0, 65535));
        if (!port_given) s.port = p;
      } else if (k == "vsm_id") {
        s.vsm_id = parse_id(x, where);
      } else if (k == "vehicle_id_base") {
        s.vehicle_id_base = parse_id(x, where);
      } else if (k == "cucs_timeout_s") {
        s.cucs_timeout_s = number_in(x, where, 0.1, 3600.0);
      } else if (k == "fields") {
        s.fields_file = (fs::path(file).parent_path() / text_of(x, where)).string();
      } else if (k == "status_rates_hz") {
        if (!x.is_object()) throw std::runtime_error(where + ": not an object of message type -> rate");
        for (auto r = x.begin(); r != x.end(); ++r) {
          const std::string rk = r.key();
          const std::string rw = where + "." + rk;
          std::size_t used = 0;
          unsigned long type = 0;
          try {
            type = std::stoul(rk, &used, 10);
          } catch (const std::exception&) {
            used = 0;
          }
          if (rk.empty() || used != rk.size() || rk[0] == '-' || type > 65535) {
            throw std::runtime_error(rw + ": '" + rk + "' is not a message type number (0..65535)");
          }
          s.rates[static_cast<std::uint32_t>(type)] = number_in(r.value(), rw, 0.0, 100.0);
        }
      } else if (k == "codec") {
        s.codec = avsim_vsm::parse_codec_options(x.dump(), file + ": vsm.codec");  // its errors name the key
      } else if (k == "multicast_groups") {
        if (!x.is_array()) throw std::runtime_error(where + ": not an array of addresses");
        s.multicast_groups.clear();
        for (std::size_t i = 0; i < x.size(); ++i) {
          s.multicast_groups.push_back(text_of(x[i], where + "[" + std::to_string(i) + "]"));
        }
      } else if (k == "static_monitors") {
        if (!x.is_array()) throw std::runtime_error(where + ": not an array of {cucs_id, address}");
        for (std::size_t i = 0; i < x.size(); ++i) {
          const std::string mw = where + "[" + std::to_string(i) + "]";
          const Json& m = x[i];
          if (!m.is_object() || !m.contains("cucs_id") || !m.contains("address") || m.size() != 2) {
            throw std::runtime_error(mw + ": must be {\"cucs_id\": ID, \"address\": \"HOST:PORT\"}");
          }
          s.static_monitors.emplace_back(parse_id(m.at("cucs_id"), mw + ".cucs_id"),
                                         endpoint_of(m.at("address"), mw + ".address"));
        }
      } else {
        throw std::runtime_error(where + ": unknown key");
      }
    }
  }
  if (root.contains("dis")) {  // DIS (avsim_vsm/dis_link.hpp), off unless given
    if (!root["dis"].is_object()) throw std::runtime_error(file + ": dis: not an object");
    s.dis_json = root["dis"].dump();
    root.erase("dis");
  }
  if (s.data_dir.empty()) {
    const std::string rel = root.contains("data_dir") && root["data_dir"].is_string()
                                ? root["data_dir"].get<std::string>()
                                : std::string("..");
    s.data_dir = (fs::path(file).parent_path() / rel).lexically_normal().string();
  }
  return root.dump();
}

fs::path write_demo_mission() {
  const fs::path p = fs::temp_directory_path() /
                     ("avsim-demo-mission-" + std::to_string(::getpid()) + ".json");
  std::ofstream out(p);
  out << kDemoMission;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  const bool no_arguments = argc == 1;
  CLI::App app{"avsim-vsm: simulated vehicles behind a STANAG 4586 VSM, served over UDP"};
  app.add_option("scenario", s.scenario, "scenario file (default: data/scenarios/default.json)");
  app.add_option("--data", s.data_dir, "data folder (aircraft/, vehicles/)");
  app.add_option("--speed", s.speed, "simulated seconds per wall-clock second (> 0)");
  auto* listen_opt = app.add_option("--listen", s.listen, "IPv4 address to bind (default 127.0.0.1)");
  auto* port_opt = app.add_option("--port", s.port, "UDP port (default 4586)");
  auto* edition_opt = app.add_option("--edition", s.edition, "STANAG 4586 edition: 2.5 or 3");
  app.add_option("--cucs-timeout", s.cucs_timeout_s, "silence that ends a CUCS session [s]");
  app.add_option("--end", s.end_s, "stop at this simulated time [s] (0: run until a signal)");
  app.add_option("--wall-limit", s.wall_limit_s, "stop after this many wall-clock seconds (0: none)");
  app.add_option("--fields", s.fields_file, "field configuration table (JSON, vsm::FieldTable)");
  app.add_flag("--quiet", s.quiet, "no status line");
  app.add_flag("--demo", s.demo, "run the console CUCS demo against the simulator");
  app.add_option("--demo-seconds", s.demo_seconds, "simulated length of the demo [s]");
  std::string log_level;
  app.set_version_flag("--version", avsim_apps::version_line("avsim-vsm"));
  app.add_option("--log-level", log_level,
                 "trace, debug, info, warn, error, off (default: SPDLOG_LEVEL, else warn); logs go to stderr");
  app.add_option("--dis", s.dis_address,
                 "publish the vehicles as DIS entities to HOST[:PORT] (port 3000) and receive others; "
                 "the scenario's \"dis\" object sets the rest (docs/avsim-vsm.md)");
  std::string record_file;
  app.add_option("--record", record_file,
                 "write every datagram in and out to this pcap file ('-': standard output, status "
                 "lines then on standard error; docs/avsim-vsm.md)");
  std::string control_address;
  app.add_option("--control", control_address,
                 "accept control commands on this local socket: HOST:PORT (TCP, port 0: any) or "
                 "unix:PATH (docs/avsim-vsm.md, \"Control channel\")");
  std::vector<std::string> flightgear;
  app.add_option("--flightgear", flightgear,
                 "send a vehicle to FlightGear (native-fdm over UDP, 30 Hz): HOST:PORT[,VEHICLE] "
                 "(default the first vehicle); repeatable");
  bool control_console = false;
  app.add_flag("--console", control_console, "read control commands from standard input too");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "avsim-vsm: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (record_file == "-" && control_console) usage_error("--record=- with --console: standard output carries the pcap; drop one");
  // --record=-: the pcap goes to standard output, the status lines to standard error.
  const avsim_apps::StatusToStderr status_to_stderr{record_file == "-"};
  try {
    avsim_apps::setup_logging(log_level);
  } catch (const std::exception& e) {
    usage_error(e.what());
  }
  if (no_arguments) s.demo = true;
  if (s.demo && app.count("--speed") == 0) s.speed = 10.0;
  if (!(s.speed > 0.0) || !std::isfinite(s.speed)) usage_error("--speed must be a finite number > 0");
  if (s.port < 0 || s.port > 65535) usage_error("--port must be 0..65535");
  if (s.edition != "2.5" && s.edition != "3") usage_error("--edition must be 2.5 or 3");
  if (!(s.demo_seconds > 0.0)) usage_error("--demo-seconds must be > 0");
  if (!(s.end_s >= 0.0 && s.end_s <= kMaxRunS) || !(s.wall_limit_s >= 0.0 && s.wall_limit_s <= kMaxRunS)) {
    usage_error("--end and --wall-limit must be finite, 0 .. 1e7 s (0: no limit)");
  }
  if (!(s.cucs_timeout_s >= 0.1 && s.cucs_timeout_s <= 3600.0)) usage_error("--cucs-timeout must be 0.1 .. 3600 s");
  if (!(s.demo_seconds <= kMaxRunS)) usage_error("--demo-seconds must be finite, at most 1e7 s");
  if (s.demo && s.edition == "3") usage_error("the demo needs edition 2.5 (Ed 3 has no public command messages)");
  if (s.scenario.empty()) s.scenario = (avsim_apps::data_dir() / "scenarios" / "default.json").string();

  try {
    const std::string text = apply_vsm_section(s.scenario, s, listen_opt->count() > 0,
                                               port_opt->count() > 0, edition_opt->count() > 0);
    if (s.edition != "2.5" && s.edition != "3") {
      throw std::runtime_error(s.scenario + ": vsm.edition: '" + s.edition + "' is not 2.5 or 3");
    }
    avsim::Scenario scenario = avsim::parse_scenario(text, s.scenario, s.data_dir);
    avsim::World world = avsim::build_world(scenario);

    vsm::UdpOptions uo;
    uo.bind_address = s.listen;
    uo.port = static_cast<std::uint16_t>(s.port);
    uo.multicast_groups = s.multicast_groups;
    vsm::UdpTransport udp{uo};
    // --record (and the control channel's record): the VSM talks through a recording transport
    // (every datagram in and out).
    vsm::RecordingTransport recorder{udp, nullptr};

    vsm::VsmConfig vc;
    vc.vsm_id = s.vsm_id;
    vc.edition = s.edition == "3" ? vsm::Edition::Edition3 : vsm::Edition::Edition25;
    vc.cucs_timeout_s = s.cucs_timeout_s;
    vc.codec = s.codec;
    vsm::Vsm core{vc, recorder};

    const double epoch_unix_s = unix_now_s();
    const vsm::FieldTable fields = s.fields_file.empty()
                                       ? vsm::FieldTable::parse(kDefaultFields, "built-in fields")
                                       : vsm::FieldTable::load_file(s.fields_file);
    // The vehicles behind the VSM, their pacing and the control channel's commands.
    avsim_vsm_app::SimulationParts parts;
    parts.world = &world;
    parts.core = &core;
    parts.recorder = &recorder;
    parts.vehicle_config.fields = fields;
    for (const auto& [n, hz] : s.rates) parts.vehicle_config.status_rates_hz[n] = hz;
    parts.vehicle_id_base = s.vehicle_id_base;
    parts.epoch_unix_s = epoch_unix_s;
    parts.static_monitors = s.static_monitors;
    parts.data_dir = s.data_dir;
    const auto wall0 = std::chrono::steady_clock::now();
    avsim_vsm_app::SimulationControl sim{parts, s.speed, 0.0, unix_now_s()};
    if (!record_file.empty()) sim.start_recording(record_file);
    for (const std::string& f : flightgear) {
      const std::size_t comma = f.find(',');
      sim.add_flightgear(avsim::parse_flightgear_address(f.substr(0, comma)),
                         comma == std::string::npos ? std::string() : f.substr(comma + 1));
    }
    std::unique_ptr<avsim_vsm_app::ControlChannel> control;
    if (!control_address.empty() || control_console) {
      control = std::make_unique<avsim_vsm_app::ControlChannel>(control_address, control_console);
    }

    // DIS: the scenario's "dis" object and/or --dis (which overrides its address).
    std::unique_ptr<avsim_vsm::DisLink> dis_link;
    if (!s.dis_json.empty() || !s.dis_address.empty()) {
      avsim_vsm::DisOptions dopt;
      if (!s.dis_json.empty()) dopt = avsim_vsm::parse_dis_options(s.dis_json, s.scenario + ": dis");
      if (!s.dis_address.empty()) {
        try {
          dopt.address = dis::Endpoint::parse(s.dis_address);
        } catch (const std::invalid_argument& e) {
          usage_error(std::string("--dis: ") + e.what());
        }
      }
      dis_link = std::make_unique<avsim_vsm::DisLink>(dopt, world);
      std::cout << "avsim-vsm: DIS exercise " << int(dopt.exercise_id) << " site " << dopt.site
                << " application " << dopt.application << " to " << dopt.address.host << ":"
                << dopt.address.port << "\n";
    }

    std::cout << "avsim-vsm: scenario '" << scenario.name << "', " << world.size()
              << " vehicle(s), edition " << s.edition << ", listening on "
              << udp.local_endpoint().to_string() << ", speed x" << s.speed << "\n";
    if (control && !control->address().empty()) {
      std::cout << "avsim-vsm: control channel on " << control->address() << "\n";
    }
    std::cout << std::flush;

    // Demo: the console CUCS in this process, on its own socket.
    std::unique_ptr<vsm::UdpTransport> demo_udp;
    std::unique_ptr<avsim_vsm::CucsConsole> demo;
    fs::path demo_file;
    if (s.demo) {
      vsm::UdpOptions co;
      co.bind_address = "127.0.0.1";
      co.port = 0;
      demo_udp = std::make_unique<vsm::UdpTransport>(co);
      avsim_vsm::CucsConsoleOptions cco;
      cco.client.vsm = vsm::Endpoint{udp.local_endpoint().address == 0 ? 0x7F000001u
                                                                       : udp.local_endpoint().address,
                                     udp.local_endpoint().port};
      cco.client.codec = s.codec;
      cco.default_timeout_s = 15.0;
      cco.watch_interval_s = 0.5;
      demo = std::make_unique<avsim_vsm::CucsConsole>(cco, *demo_udp, std::cout);
      demo_file = write_demo_mission();
      char watch_wall[32];
      std::snprintf(watch_wall, sizeof watch_wall, "%.1f",
                    std::max(1.0, 0.6 * s.demo_seconds / s.speed));
      for (const std::string& line : std::vector<std::string>{std::string("discover"), std::string("authorise 2 4"), std::string("fields 4"),
            "upload " + demo_file.string(), std::string("mode waypoint"), std::string("waypoint 1"),
            std::string("wait-to 1"), "watch " + std::string(watch_wall),
            "download", "compare " + demo_file.string(), std::string("status")}) {
        demo->add_line(line);
      }
      std::cout << "avsim-vsm: demo: the console CUCS authorises, uploads a mission and flies it "
                   "for " << s.demo_seconds << " s of simulated time\n";
    }

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    double next_status_wall_s = 0.0;
    const double sim_end_s = s.demo ? s.demo_seconds : s.end_s;
    auto status_line = [&](double wall_s) {
      std::ostringstream o;
      o.setf(std::ios::fixed);
      o.precision(1);
      o << "t=" << world.time_s() << "s";
      for (std::size_t i = 0; i < world.size() && i < 4; ++i) {
        const auto& v = world.vehicle(i).vehicle();
        o << " | " << world.vehicle(i).id() << " " << avsim::to_string(v.mode())
          << " alt=" << v.truth().altitude_msl_m << "m tas=" << v.truth().true_airspeed_m_s << "m/s"
          << " wp=" << v.navigation_status().to_waypoint;
      }
      if (world.size() > 4) o << " | +" << world.size() - 4 << " more";
      o << " | cucs=" << core.session_count() << (sim.paused() ? " paused" : "") << " wall=" << wall_s << "s";
      std::cout << o.str() << "\n" << std::flush;
    };

    while (!g_stop) {
      // Input first: a datagram that woke the loop acts before the next physics steps.
      core.service(unix_now_s());
      auto wall_now = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      };
      if (control) {
        control->service([&](std::string_view line) { return sim.handle_line(line, wall_now(), unix_now_s()); });
        if (sim.stop_requested()) break;
      }
      const double wall_s = wall_now();
      const auto steps = sim.advance(wall_s, sim_end_s);
      if (dis_link && steps > 0) dis_link->update();  // DIS: dead reckoning after the new steps
      const double now = unix_now_s();
      core.service(now);
      if (demo) {
        demo->poll(now);
        if (demo->quit_requested()) break;
      }
      if (!s.quiet && wall_s >= next_status_wall_s) {
        status_line(wall_s);
        next_status_wall_s = std::floor(wall_s) + 1.0;
      }
      if (sim_end_s > 0.0 && world.time_s() >= sim_end_s && (!demo || demo->idle())) break;
      if (s.wall_limit_s > 0.0 && wall_s >= s.wall_limit_s) break;
      // Sleep until a datagram arrives, the next physics step is due, or the VSM has scheduled
      // work (next_deadline_s), whichever comes first; at most 50 ms.
      const bool sim_ended = sim_end_s > 0.0 && world.time_s() >= sim_end_s;
      const double next_step_wall_s = sim_ended ? wall_s + 1.0 : sim.next_step_wall_s();
      double wait_s = std::min({0.05, next_step_wall_s - wall_s, core.next_deadline_s() - now});
      if (!(wait_s > 0.0)) wait_s = 0.0;
      std::vector<pollfd> fds{{udp.native_handle(), POLLIN, 0}};
      if (demo_udp) fds.push_back({demo_udp->native_handle(), POLLIN, 0});
      if (control) control->add_fds(fds);
      timespec ts{0, static_cast<long>(wait_s * 1e9)};
      (void)::ppoll(fds.data(), fds.size(), &ts, nullptr);
    }
    if (!demo_file.empty()) fs::remove(demo_file);
    if (dis_link) {
      std::cout << "avsim-vsm: DIS: PDUs sent=" << dis_link->publisher().sent()
                << " send failures=" << dis_link->publisher().send_failures();
      if (const dis::Listener* l = dis_link->listener()) {
        const auto& c = l->counts();
        std::cout << " received=" << c.datagrams << " accepted=" << c.accepted
                  << " refused=" << c.refused() << " own=" << c.own
                  << " remote entities=" << dis_link->remote_players().size();
      }
      std::cout << "\n";
    }

    const auto& st = core.stats();
    std::cout << "avsim-vsm: stopped at t=" << world.time_s() << " s"
              << (g_stop ? " (signal)" : sim.stop_requested() ? " (control: stop)" : "")
              << "; datagrams in=" << st.datagrams_in << " out=" << st.datagrams_out
              << " commands=" << st.commands_to_vehicle << " refused=" << st.total_refused();
    for (std::size_t r = 0; r < vsm::kRefusalReasonCount; ++r) {
      if (st.refused[r]) {
        std::cout << " " << vsm::to_string(static_cast<vsm::RefusalReason>(r)) << "=" << st.refused[r];
      }
    }
    std::cout << " dropped=" << st.total_dropped();
    for (std::size_t r = 0; r < vsm::kDropReasonCount; ++r) {
      if (st.dropped[r]) {
        std::cout << " " << vsm::to_string(static_cast<vsm::DropReason>(r)) << "=" << st.dropped[r];
      }
    }
    std::cout << " withheld=" << st.frames_withheld << " bytes in=" << st.bytes_in
              << " out=" << st.bytes_out << "\n" << std::flush;
    for (std::size_t i = 0; i < flightgear.size(); ++i) {
      std::cout << "avsim-vsm: sent " << sim.flightgear_packets(i) << " FlightGear packets to " << flightgear[i] << "\n";
    }
    if (const std::string r = sim.stop_recording(); !r.empty()) {
      std::cout << "avsim-vsm: recorded " << r << "\n" << std::flush;
    }
    if (demo && demo->failures() > 0) {
      std::cerr << "avsim-vsm: demo: " << demo->failures() << " command(s) failed\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "avsim-vsm: " << e.what() << "\n";
    return 1;
  }
}
