// JSBSim output directives (fdm/output.hpp): parsing and its errors, CSV/TABULAR records at
// JSBSim's frame rates, the groups, file numbering on a reset, SOCKET lines over loopback TCP and
// UDP, and FlightGear native-fdm packets decoded against the published FGNetFDM v24 layout.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/output.hpp"
#include "fdm/script.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct LogCapture {
  std::string text;
  LogCapture() {
    fdm::set_log_sink([this](fdm::LogLevel, const std::string& m) { text += m + "\n"; });
  }
  ~LogCapture() { fdm::set_log_sink({}); }
};

fs::path data_dir() { return test_paths::source_dir() / "data"; }

// The tactical UAV at its cruise init file (engine running), not trimmed.
fdm::Model cruise_model() {
  auto def = fdm::AircraftDefinition::load(data_dir(), "tactical_uav");
  fdm::Model model(def);
  model.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  return model;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& s, char d) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == d) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// A loopback UDP receiver on a free port (bounded waits).
struct UdpReceiver {
  int fd = -1;
  int port = 0;
  UdpReceiver() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
    timeval tv{1, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~UdpReceiver() { ::close(fd); }
  std::vector<std::string> receive_all(std::size_t max) {
    std::vector<std::string> out;
    char buf[65536];
    while (out.size() < max) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return out;
  }
};

struct TcpListener {
  int fd = -1;
  int port = 0;
  TcpListener() {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    REQUIRE(::listen(fd, 1) == 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~TcpListener() { ::close(fd); }
  // Accepts the (already queued) connection and reads until the peer closes or 1 s of silence.
  std::string accept_and_read() {
    const int c = ::accept(fd, nullptr, nullptr);
    REQUIRE(c >= 0);
    timeval tv{1, 0};
    ::setsockopt(c, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    std::string out;
    char buf[65536];
    for (;;) {
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
    ::close(c);
    return out;
  }
};

std::uint32_t be32(const std::string& p, std::size_t at) {
  return (std::uint32_t(std::uint8_t(p[at])) << 24) | (std::uint32_t(std::uint8_t(p[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(p[at + 2])) << 8) | std::uint32_t(std::uint8_t(p[at + 3]));
}
float bef(const std::string& p, std::size_t at) {
  const std::uint32_t b = be32(p, at);
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
double bed(const std::string& p, std::size_t at) {
  const std::uint64_t b = (std::uint64_t(be32(p, at)) << 32) | be32(p, at + 4);
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}

}  // namespace

TEST_CASE("output directives parse JSBSim's attributes, groups and properties", "[fdm][output]") {
  const fdm::OutputSet s = fdm::OutputSet::load_directive_string(
      "<output name=\"a.csv\" type=\"tabular\" rate=\"20\">\n"
      "  <rates> ON </rates>\n  <velocities>OFF</velocities>\n  <position> ON </position>\n"
      "  <aerodynamics> ON </aerodynamics>\n"
      "  <property caption=\"Altitude\"> position/h-sl-ft </property>\n"
      "  <property>/velocities/vc-kts</property>\n</output>\n",
      "dir.xml");
  REQUIRE(s.directives().size() == 1);
  const fdm::OutputDirective& d = s.directives()[0];
  CHECK(d.type == fdm::OutputType::Tabular);
  CHECK(d.name == "a.csv");
  CHECK(d.rate_hz == 20.0);
  CHECK(d.groups == (fdm::kOutputRates | fdm::kOutputPosition | fdm::kOutputCoefficients));
  REQUIRE(d.properties.size() == 2);
  CHECK(d.properties[0].name == "position/h-sl-ft");
  CHECK(d.properties[0].caption == "Altitude");
  CHECK(d.properties[0].line == 6);
  CHECK(d.properties[1].name == "/velocities/vc-kts");
  CHECK(d.file == "dir.xml");
  CHECK(d.line == 1);
  CHECK_FALSE(s.empty());

  SECTION("SOCKET and FLIGHTGEAR: host, port, protocol (TCP by default, as JSBSim)") {
    const auto sock = fdm::OutputSet::load_directive_string(
        "<output type=\"SOCKET\" name=\"localhost\" port=\"5138\" protocol=\"udp\" precision=\"9\"/>", "s.xml");
    CHECK(sock.directives()[0].type == fdm::OutputType::Socket);
    CHECK(sock.directives()[0].port == 5138);
    CHECK(sock.directives()[0].protocol == fdm::OutputProtocol::Udp);
    CHECK(sock.directives()[0].precision == 9);
    CHECK(sock.directives()[0].rate_hz == 1.0);  // JSBSim's default
    const auto fg = fdm::OutputSet::load_directive_string("<output type=\"FLIGHTGEAR\" port=\"5500\"/>", "f.xml");
    CHECK(fg.directives()[0].protocol == fdm::OutputProtocol::Tcp);
    CHECK(fg.directives()[0].name == "localhost");
  }
  SECTION("rates are clamped to [0, 1000] Hz; 0 disables, NONE writes nothing") {
    LogCapture log;
    CHECK(fdm::OutputSet::load_directive_string("<output type=\"CSV\" name=\"x\" rate=\"5000\"/>", "r.xml")
              .directives()[0].rate_hz == 1000.0);
    CHECK(fdm::OutputSet::load_directive_string("<output type=\"CSV\" name=\"x\" rate=\"0\"/>", "r.xml").empty());
    CHECK(fdm::OutputSet::load_directive_string("<output type=\"NONE\"/>", "r.xml").empty());
    CHECK(log.text.find("r.xml:1: <output> rate=\"5000\" is over 1000 Hz") != std::string::npos);
  }
}

TEST_CASE("bad output directives are errors naming file and line", "[fdm][output]") {
  auto load = [](const std::string& text) { return fdm::OutputSet::load_directive_string(text, "bad.xml"); };
  REQUIRE_THROWS_WITH(load("<output name=\"x.csv\" type=\"XML\"/>"),
                      "bad.xml:1: <output> type=\"XML\" is not a known output type (CSV, TABULAR, SOCKET, FLIGHTGEAR, NONE)");
  REQUIRE_THROWS_WITH(load("<output name=\"x.csv\"/>"),
                      Catch::Contains("bad.xml:1: <output> needs a type= attribute"));
  REQUIRE_THROWS_WITH(load("<output name=\"x.csv\" type=\"CSV\" rate=\"fast\"/>"),
                      "bad.xml:1: <output> rate=\"fast\" is not a number (records per second, Hz)");
  REQUIRE_THROWS_WITH(load("<output name=\"h\" type=\"SOCKET\" port=\"70000\"/>"),
                      "bad.xml:1: <output> port=\"70000\" is not an integer in [1, 65535]");
  REQUIRE_THROWS_WITH(load("<output name=\"h\" type=\"SOCKET\" protocol=\"SCTP\"/>"),
                      "bad.xml:1: <output> protocol=\"SCTP\" is not TCP or UDP");
  REQUIRE_THROWS_WITH(fdm::OutputSet::load_directive_string("<runscript/>", "d.xml"),
                      Catch::Contains("d.xml:1: expected <output> as the root element"));
  REQUIRE_THROWS_WITH(fdm::OutputSet::load_directive_file("/nonexistent/out.xml"), Catch::Contains("/nonexistent/out.xml"));
}

TEST_CASE("a misspelt group value or a malformed property name is warned about, naming file and line, and "
          "left out (JSBSim reads them as OFF / no property)", "[fdm][output]") {
  LogCapture log;
  const auto s = fdm::OutputSet::load_directive_string(
      "<output name=\"x\" type=\"CSV\">\n\n  <rates>yes</rates>\n  <property>bad name!</property>\n"
      "  <property>velocities/vc-kts</property>\n</output>",
      "warn.xml");
  CHECK(s.directives()[0].groups == 0u);
  CHECK(fdm::OutputSet::load_directive_string("<output type=\"CSV\"/>", "noname.xml").empty());
  CHECK(log.text.find("noname.xml:1: <output type=\"CSV\"> has no name= (the file to write): it writes nothing") != std::string::npos);
  REQUIRE(s.directives()[0].properties.size() == 1);
  CHECK(log.text.find("warn.xml:3: <rates> in <output> is ON or OFF, not 'yes': taken as OFF") != std::string::npos);
  CHECK(log.text.find("warn.xml:4: <property> 'bad name!' in <output> is not a valid property name") != std::string::npos);
}

TEST_CASE("an unknown output property is left out with a warning naming file and line", "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_unknown");
  fdm::Model model = cruise_model();
  const auto set = fdm::OutputSet::load_directive_string(
      "<output name=\"u.csv\" type=\"CSV\" rate=\"10\">\n  <property>no/such-property</property>\n"
      "  <property>velocities/vc-kts</property>\n</output>",
      "u.xml");
  LogCapture log;
  fdm::OutputRun run(set, model, dir.path);
  run.write_initial();
  run.flush();
  CHECK(log.text.find("u.xml:2: no property by the name no/such-property has been defined") != std::string::npos);
  const auto lines = lines_of(dir.path / "u.csv");
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "Time,/fdm/jsbsim/velocities/vc-kts");
}

TEST_CASE("CSV records come every int(0.5 + 1/(dt rate)) frames from the initial state on, as JSBSim's",
          "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_rate");
  fdm::Model model = cruise_model();  // dt 1/120 s
  const std::string props = "<property caption=\"h\">position/h-sl-ft</property><property>velocities/vtrue-kts</property>";
  fdm::OutputSet set = fdm::OutputSet::load_directive_string(
      "<output name=\"r10.csv\" type=\"CSV\" rate=\"10\">" + props + "</output>", "a.xml");
  set.append(fdm::OutputSet::load_directive_string("<output name=\"r7.csv\" type=\"CSV\" rate=\"7\">" + props + "</output>", "b.xml"));
  set.append(fdm::OutputSet::load_directive_string("<output name=\"r500.tab\" type=\"TABULAR\" rate=\"500\">" + props + "</output>", "c.xml"));
  set.append(fdm::OutputSet::load_directive_string("<output name=\"off.csv\" type=\"CSV\" rate=\"0\">" + props + "</output>", "d.xml"));
  fdm::OutputRun run(set, model, dir.path);
  CHECK(run.active_count() == 3);
  CHECK(run.file_of(0) == dir.path / "r10.csv");
  run.write_initial();
  std::vector<double> h_at_step;
  for (int i = 0; i < 120; ++i) {
    model.step();
    run.after_step();
    h_at_step.push_back(model.property("position/h-sl-ft"));
  }
  run.flush();

  const auto r10 = lines_of(dir.path / "r10.csv");
  REQUIRE(r10.size() == 1 + 11);  // header, t = 0, 0.1 ... 1.0
  CHECK(r10[0] == "Time,h,/fdm/jsbsim/velocities/vtrue-kts");
  for (int k = 0; k <= 10; ++k) {
    const auto f = split(r10[static_cast<std::size_t>(1 + k)], ',');
    REQUIRE(f.size() == 3);
    CHECK(std::stod(f[0]) == Approx(0.1 * k).margin(1e-9));
    if (k > 0) CHECK(std::stod(f[1]) == h_at_step[static_cast<std::size_t>(12 * k - 1)]);  // 18 digits: exact
  }
  // 7 Hz at 120 Hz: every int(0.5 + 17.14) = 17 frames
  const auto r7 = lines_of(dir.path / "r7.csv");
  REQUIRE(r7.size() == 1 + 1 + 120 / 17);
  CHECK(std::stod(split(r7[2], ',')[0]) == Approx(17.0 / 120.0).margin(1e-9));
  // faster than the step rate: every frame, tab-separated
  const auto r500 = lines_of(dir.path / "r500.tab");
  REQUIRE(r500.size() == 1 + 121);
  CHECK(r500[0] == "Time\th\t/fdm/jsbsim/velocities/vtrue-kts");
  // rate 0: the header only (JSBSim opens the file, then writes nothing)
  CHECK(lines_of(dir.path / "off.csv").size() == 1);
}

TEST_CASE("each output group writes JSBSim's columns with the model's values", "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_groups");
  fdm::Model model = cruise_model();
  const auto set = fdm::OutputSet::load_directive_string(
      "<output name=\"g.csv\" type=\"CSV\" rate=\"120\">\n"
      "<simulation>ON</simulation><aerosurfaces>ON</aerosurfaces><rates>ON</rates><velocities>ON</velocities>\n"
      "<forces>ON</forces><moments>ON</moments><atmosphere>ON</atmosphere><massprops>ON</massprops>\n"
      "<position>ON</position><coefficients>ON</coefficients><fcs>ON</fcs><ground_reactions>ON</ground_reactions>\n"
      "<propulsion>ON</propulsion></output>",
      "g.xml");
  fdm::OutputRun run(set, model, dir.path);
  run.write_initial();
  for (int i = 0; i < 60; ++i) {
    model.step();
    run.after_step();
  }
  run.flush();
  const auto lines = lines_of(dir.path / "g.csv");
  REQUIRE(lines.size() == 62);
  const auto h = split(lines[0], ',');
  const auto v = split(lines.back(), ',');
  REQUIRE(h.size() == v.size());
  for (const std::string& x : v) CHECK(std::isfinite(std::stod(x)));
  auto at = [&](const std::string& name) {
    const int c = column(h, name);
    INFO(name);
    REQUIRE(c >= 0);
    return std::stod(v[static_cast<std::size_t>(c)]);
  };
  // the groups in JSBSim's order
  CHECK(column(h, "Aileron Command (norm)") == 1);
  CHECK(column(h, "P (deg/s)") == 10);
  CHECK(column(h, "q bar (psf)") == 19);
  CHECK(column(h, "F_{Drag} (lbs)") == 47);
  CHECK(column(h, "L_{Aero} (ft-lbs)") == 72);
  CHECK(column(h, "Rho (slugs/ft^3)") == 93);
  CHECK(column(h, "I_{xx}") == 107);
  CHECK(column(h, "Altitude ASL (ft)") == 121);
  CHECK(column(h, "aero/force/Drag_alpha") == 152);  // the aircraft's drag functions first
  CHECK(column(h, "Pitch Trim Sum") > 152);
  CHECK(column(h, "NOSE WOW") > column(h, "Pitch Trim Sum"));
  CHECK(column(h, " Total Gear Force_X (lbs)") > column(h, "RIGHT_MAIN wheel slip (deg)"));
  CHECK(column(h, "Fuel Tank 0") == static_cast<int>(h.size()) - 1);
  // values: the model's own (written with 10 to 16 digits)
  CHECK(at("Time") == Approx(0.5).margin(1e-9));
  CHECK(at("q bar (psf)") == Approx(model.property("aero/qbar-psf")).epsilon(1e-9));
  CHECK(at("V_{Total} (ft/s)") == Approx(model.property("velocities/vt-fps")).epsilon(1e-11));
  CHECK(at("UBody") == Approx(model.property("velocities/u-fps")).epsilon(1e-14));
  CHECK(at("F_{Lift} (lbs)") == Approx(-model.property("forces/fwz-aero-lbs")).epsilon(1e-14));
  CHECK(at("F_{Weight z} (lbs)") == Approx(model.property("inertia/weight-lbs")).epsilon(0.01));
  CHECK(at("M_{Total} (ft-lbs)") == Approx(model.property("moments/m-total-lbsft")).epsilon(1e-14));
  CHECK(at("Temperature (R)") == Approx(model.property("atmosphere/T-R")).epsilon(1e-9));
  CHECK(at("Kinematic Viscosity") == Approx(at("Absolute Viscosity") / at("Rho (slugs/ft^3)")).epsilon(1e-6));
  CHECK(at("I_{xx}") == Approx(model.property("inertia/ixx-slugs_ft2")).epsilon(1e-9));
  CHECK(at("I_{xz}") == Approx(-model.property("inertia/ixz-slugs_ft2")).epsilon(1e-9));
  CHECK(at("I_{zx}") == at("I_{xz}"));
  CHECK(at("Mass") == Approx(model.property("inertia/mass-slugs")).epsilon(1e-9));
  CHECK(at("X_{cg}") == Approx(model.property("inertia/cg-x-in")).epsilon(1e-14));
  CHECK(at("Altitude ASL (ft)") == Approx(model.property("position/h-sl-ft")).epsilon(1e-13));
  CHECK(at("Theta (deg)") == Approx(model.property("attitude/theta-deg")).epsilon(1e-14));
  CHECK(at("Latitude Geodetic (deg)") == Approx(model.property("position/lat-geod-deg")).epsilon(1e-13));
  const double q0 = at("Q(1)_{LOCAL}"), q1 = at("Q(2)_{LOCAL}"), q2 = at("Q(3)_{LOCAL}"), q3 = at("Q(4)_{LOCAL}");
  CHECK(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3 == Approx(1.0).epsilon(1e-12));
  CHECK(2.0 * std::asin(q2) * fdm::units::kRadToDeg == Approx(at("Theta (deg)")).epsilon(0.01));  // wings level
  const double r_ecef = std::hypot(at("X_{ECEF} (ft)"), at("Y_{ECEF} (ft)"), at("Z_{ECEF} (ft)"));
  CHECK(r_ecef == Approx(model.property("position/radius-to-vehicle-ft")).epsilon(1e-12));
  CHECK(std::hypot(at("X_{ECI} (ft)"), at("Y_{ECI} (ft)"), at("Z_{ECI} (ft)")) == Approx(r_ecef).epsilon(1e-12));
  CHECK(at("Earth Position Angle (deg)") == Approx(7.292115e-5 * 0.5 * fdm::units::kRadToDeg).epsilon(1e-4));
  CHECK(at("aero/force/Drag_alpha") == Approx(model.property("aero/force/Drag_alpha")).epsilon(1e-5));
  CHECK(at("Throttle Position") == Approx(model.property("fcs/throttle-pos-norm")).epsilon(1e-8));
  CHECK(at("NOSE WOW") == 0.0);
  CHECK(at("avsim 59 in fixed-pitch two-blade pusher propeller RPM (engine 0)") ==
        Approx(model.property("propulsion/engine/propeller-rpm")).epsilon(1e-5));
  CHECK(at("avsim 59 in fixed-pitch two-blade pusher propeller Thrust (engine 0 in lbs)") ==
        Approx(model.property("propulsion/engine/thrust-lbs")).epsilon(1e-5));
  CHECK(at("Fuel Tank 0") == Approx(model.property("propulsion/tank/contents-lbs")).epsilon(1e-5));
}

TEST_CASE("a reset starts JSBSim's numbered series of the file name", "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_series");
  fdm::Model model = cruise_model();
  const auto set = fdm::OutputSet::load_directive_string(
      "<output name=\"sub/run.csv\" type=\"CSV\" rate=\"10\"><property>position/h-sl-ft</property></output>", "n.xml");
  fs::create_directories(dir.path / "sub");
  fdm::OutputRun run(set, model, dir.path);
  run.write_initial();
  for (const char* expected : {"sub/run_0.csv", "sub/run_1.csv"}) {
    run.start_new_output();
    CHECK(run.file_of(0) == dir.path / expected);
    run.write_initial();
  }
  run.flush();
  CHECK(lines_of(dir.path / "sub/run.csv").size() == 2);
  CHECK(lines_of(dir.path / "sub/run_0.csv").size() == 2);
  CHECK(lines_of(dir.path / "sub/run_1.csv") == std::vector<std::string>{"Time,/fdm/jsbsim/position/h-sl-ft", lines_of(dir.path / "sub/run_0.csv")[1]});
}

TEST_CASE("a file that cannot be opened, or a socket nobody listens on, disables that output with a warning",
          "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_fail");
  fdm::Model model = cruise_model();
  // A loopback port held by a socket that does not listen: connecting is refused.
  const int holder = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(holder, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  socklen_t len = sizeof a;
  ::getsockname(holder, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  fdm::OutputSet set = fdm::OutputSet::load_directive_string(
      "<output name=\"no/such/dir/x.csv\" type=\"CSV\"/>", "f.xml");
  set.append(fdm::OutputSet::load_directive_string(
      "<output name=\"localhost\" type=\"SOCKET\" port=\"" + std::to_string(port) + "\"/>", "g.xml"));
  LogCapture log;
  fdm::OutputRun run(set, model, dir.path);
  CHECK(run.active_count() == 0);
  run.write_initial();
  model.step();
  run.after_step();
  CHECK(log.text.find("f.xml:1: unable to open the file") != std::string::npos);
  CHECK(log.text.find("g.xml:1: could not connect to localhost:" + std::to_string(port) + "/TCP") != std::string::npos);
  ::close(holder);
}

TEST_CASE("SOCKET sends JSBSim's label line and comma-separated records over loopback TCP and UDP",
          "[fdm][output][socket]") {
  fdm::Model model = cruise_model();
  const std::string body =
      " rate=\"30\"><velocities>ON</velocities><position>ON</position>"
      "<property caption=\"alt\">position/h-sl-ft</property><property>velocities/vc-kts</property></output>";
  std::vector<std::string> lines;
  SECTION("TCP") {
    TcpListener listener;
    {
      fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                             "<output name=\"localhost\" type=\"SOCKET\" port=\"" + std::to_string(listener.port) + "\"" + body,
                             "t.xml"),
                         model, {});
      REQUIRE(run.active_count() == 1);
      run.write_initial();
      for (int i = 0; i < 12; ++i) {
        model.step();
        run.after_step();
      }
    }  // closes the connection
    std::istringstream in(listener.accept_and_read());
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  SECTION("UDP: one datagram a line") {
    UdpReceiver rx;
    fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                           "<output name=\"localhost\" type=\"SOCKET\" protocol=\"UDP\" port=\"" + std::to_string(rx.port) + "\"" + body,
                           "u.xml"),
                       model, {});
    run.write_initial();
    for (int i = 0; i < 12; ++i) {
      model.step();
      run.after_step();
    }
    for (std::string d : rx.receive_all(10)) {
      REQUIRE(d.back() == '\n');
      d.pop_back();
      lines.push_back(d);
    }
  }
  REQUIRE(lines.size() == 1 + 4);  // labels, t = 0, 1/30, 2/30, 3/30 s (every 4 frames)
  CHECK(lines[0] == "<LABELS> ,Time,QBar,Vtotal,UBody,VBody,WBody,UAero,VAero,WAero,Vn,Ve,Vd,Altitude,Phi (deg),"
                    "Tht (deg),Psi (deg),Alpha (deg),Beta (deg),Latitude (deg),Longitude (deg),alt,vc-kts");
  const auto last = split(lines.back(), ',');
  REQUIRE(last.size() == 22);
  CHECK(last[0] == "         0.1");  // 12-wide fields, 7 digits
  CHECK(std::stod(last[12]) == Approx(model.property("position/h-sl-ft")).epsilon(1e-6));
  CHECK(std::stod(last[21]) == Approx(model.property("velocities/vc-kts")).epsilon(1e-6));
}

TEST_CASE("FLIGHTGEAR sends FGNetFDM v24 packets (408 bytes, network byte order) with the model's state",
          "[fdm][output][flightgear]") {
  fdm::Model model = cruise_model();
  UdpReceiver rx;
  fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                         "<output name=\"localhost\" type=\"FLIGHTGEAR\" protocol=\"UDP\" rate=\"60\" port=\"" +
                             std::to_string(rx.port) + "\"/>",
                         "fg.xml"),
                     model, {});
  run.write_initial();
  for (int i = 0; i < 24; ++i) {
    model.step();
    run.after_step();
  }
  const auto packets = rx.receive_all(100);
  REQUIRE(packets.size() == 13);  // t = 0 and every 2 frames
  const std::string& p = packets.back();
  REQUIRE(p.size() == 408);
  using fdm::CoreProperty;
  CHECK(be32(p, 0) == 24u);  // version
  CHECK(bed(p, 8) == model.property(CoreProperty::PositionLongGcRad));
  CHECK(bed(p, 16) == model.property(CoreProperty::PositionLatGeodRad));
  CHECK(bed(p, 24) == Approx(model.state().altitude_msl_m).epsilon(1e-12));
  CHECK(bef(p, 32) == Approx(model.state().altitude_agl_m).epsilon(1e-6));
  CHECK(bef(p, 36) == static_cast<float>(model.property(CoreProperty::AttitudePhiRad)));
  CHECK(bef(p, 40) == static_cast<float>(model.property(CoreProperty::AttitudeThetaRad)));
  CHECK(bef(p, 44) == static_cast<float>(model.property(CoreProperty::AttitudePsiRad)));
  CHECK(bef(p, 48) == static_cast<float>(model.property(CoreProperty::AeroAlphaRad)));
  CHECK(bef(p, 68) == static_cast<float>(model.property(CoreProperty::VelocitiesVcKts)));  // knots
  CHECK(bef(p, 72) == static_cast<float>(model.property(CoreProperty::VelocitiesHDotFps)));
  CHECK(bef(p, 76) == static_cast<float>(model.property(CoreProperty::VelocitiesVNorthFps)));
  CHECK(bef(p, 108) == static_cast<float>(model.property(CoreProperty::AccelerationsAPilotZFtSec2)));
  CHECK(be32(p, 120) == 1u);  // one engine
  CHECK(be32(p, 124) == 2u);  // running
  CHECK(bef(p, 140) == static_cast<float>(model.property("propulsion/engine/engine-rpm")));
  CHECK(bef(p, 140) > 1000.0f);
  CHECK(bef(p, 220) == static_cast<float>(model.property("propulsion/engine/map-inhg")));
  CHECK(be32(p, 284) == 1u);  // one tank
  CHECK(bef(p, 288) == static_cast<float>(model.property("propulsion/tank/contents-lbs")));
  CHECK(be32(p, 304) == 3u);  // three wheels, airborne
  CHECK(be32(p, 308) == 0u);
  CHECK(bef(p, 320) == 1.0f);  // gear down
  CHECK(be32(p, 356) == 1234567890u);
  CHECK(bef(p, 364) == 25000.0f);
  CHECK(bef(p, 368) == static_cast<float>(model.property("fcs/elevator-pos-norm")));
  CHECK(bef(p, 392) == static_cast<float>(model.property("fcs/rudder-pos-norm")));
}

TEST_CASE("<output> in an aircraft file and in a run script are read; a bad one fails the load with file and line",
          "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_sources");
  const fs::path data = data_dir();
  // An aircraft folder of links to the tactical UAV's files, with an aircraft file that adds outputs.
  for (const char* sub : {"engine", "systems"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, dir.path / sub);
  }
  const fs::path src = data / "aircraft/tactical_uav";
  fs::create_directories(dir.path / "aircraft/uav_out");
  for (const auto& f : fs::directory_iterator(src)) {
    if (f.path().filename() != "tactical_uav.xml") fs::create_symlink(f.path(), dir.path / "aircraft/uav_out" / f.path().filename());
  }
  std::stringstream text;
  text << std::ifstream(src / "tactical_uav.xml").rdbuf();
  std::string aircraft = text.str();
  auto with_outputs = [&](const std::string& outputs) {
    std::string a = aircraft;
    a.insert(a.rfind("</fdm_config>"), outputs);
    return a;
  };
  dir.write("aircraft/uav_out/more.xml", "<output name=\"more.csv\" type=\"CSV\" rate=\"5\"><rates>ON</rates></output>");
  dir.write("aircraft/uav_out/uav_out.xml",
            with_outputs("<output name=\"a.csv\" type=\"CSV\" rate=\"2\"><property>position/h-sl-ft</property></output>\n"
                         "<output file=\"more\" rate=\"4\"/>\n"));
  auto def = fdm::AircraftDefinition::load(dir.path, "uav_out");
  const fdm::OutputSet a = fdm::OutputSet::from_aircraft(*def);
  REQUIRE(a.directives().size() == 2);
  CHECK(a.directives()[0].name == "a.csv");
  CHECK(a.directives()[1].name == "more.csv");
  CHECK(a.directives()[1].rate_hz == 4.0);  // the including element's attribute wins
  CHECK(a.directives()[1].groups == fdm::kOutputRates);

  const fs::path script = dir.write("scripts/s.xml",
                                    "<runscript name=\"s\">\n<use aircraft=\"uav_out\" initialize=\"cruise\"/>\n"
                                    "<run start=\"0\" end=\"0.5\" dt=\"0.01\"/>\n"
                                    "<output name=\"s.tab\" type=\"TABULAR\" rate=\"10\"><property>velocities/vc-kts</property></output>\n"
                                    "</runscript>\n");
  const fdm::Script s = fdm::Script::load_file(script);
  const fdm::OutputSet so = fdm::OutputSet::from_script(s);
  REQUIRE(so.directives().size() == 1);
  CHECK(so.directives()[0].type == fdm::OutputType::Tabular);
  CHECK(so.directives()[0].line == 4);

  dir.write("aircraft/uav_out/uav_out.xml", with_outputs("\n<output name=\"x\" type=\"HTML\"/>\n"));
  REQUIRE_THROWS_AS(fdm::AircraftDefinition::load(dir.path, "uav_out"), fdm::XmlError);
  try {
    fdm::AircraftDefinition::load(dir.path, "uav_out");
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == (dir.path / "aircraft/uav_out/uav_out.xml").string());
    CHECK(e.message() == "<output> type=\"HTML\" is not a known output type (CSV, TABULAR, SOCKET, FLIGHTGEAR, NONE)");
  }
}

TEST_CASE("an empty output set costs nothing: no writer, the model steps the same bits", "[fdm][output]") {
  fdm::Model a = cruise_model();
  fdm::Model b = cruise_model();
  fdm::OutputRun run(fdm::OutputSet{}, a, {});
  CHECK(run.active_count() == 0);
  run.write_initial();
  for (int i = 0; i < 240; ++i) {
    a.step();
    run.after_step();
    b.step();
  }
  CHECK(a.state().altitude_msl_m == b.state().altitude_msl_m);
  CHECK(a.state().true_airspeed_m_s == b.state().true_airspeed_m_s);
}

TEST_CASE("SOCKET records of the per-item groups have one field per label, every one a finite number",
          "[fdm][output][socket]") {
  fdm::Model model = cruise_model();
  UdpReceiver rx;
  fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                         "<output name=\"localhost\" type=\"SOCKET\" protocol=\"UDP\" rate=\"60\" port=\"" +
                             std::to_string(rx.port) +
                             "\"><aerosurfaces>ON</aerosurfaces><rates>ON</rates><forces>ON</forces><moments>ON</moments>"
                             "<atmosphere>ON</atmosphere><massprops>ON</massprops><coefficients>ON</coefficients>"
                             "<fcs>ON</fcs><ground_reactions>ON</ground_reactions><propulsion>ON</propulsion></output>",
                         "all.xml"),
                     model, {});
  run.write_initial();
  for (int i = 0; i < 4; ++i) {
    model.step();
    run.after_step();
  }
  const auto d = rx.receive_all(10);
  REQUIRE(d.size() == 1 + 3);
  REQUIRE(d[0].rfind("<LABELS> ,Time,Aileron Command,", 0) == 0);
  const auto labels = split(d[0].substr(10, d[0].size() - 11), ',');
  CHECK(labels.size() == 138);  // the tactical UAV's: Time and the ten groups
  for (std::size_t i = 1; i < d.size(); ++i) {
    const auto f = split(d[i].substr(0, d[i].size() - 1), ',');
    REQUIRE(f.size() == labels.size());
    for (const std::string& x : f) CHECK(std::isfinite(std::stod(x)));
  }
}

TEST_CASE("records are the same whether the model defers its outputs or computes them all every step",
          "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_on_demand");
  auto def = fdm::AircraftDefinition::load(data_dir(), "tactical_uav");
  const auto ic = fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml");
  std::string files[2];
  for (int all = 0; all < 2; ++all) {
    fdm::ModelOptions options;
    options.outputs_on_demand = all == 0;
    fdm::Model model(def, options);
    model.set_initial_conditions(ic);
    std::string name = "d";  // (built with +=: GCC 12 warns falsely for "d" + std::string&&)
    name += std::to_string(all);
    name += ".csv";
    {
      fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                             "<output name=\"" + name + "\" type=\"CSV\" rate=\"30\"><rates>ON</rates><velocities>ON</velocities>"
                             "<forces>ON</forces><atmosphere>ON</atmosphere><position>ON</position>"
                             "<property>flight-path/gamma-deg</property><property>accelerations/n-pilot-z-norm</property></output>",
                             "d.xml"),
                         model, dir.path);
      run.write_initial();
      for (int i = 0; i < 120; ++i) {
        model.step();
        run.after_step();
      }
    }
    std::ifstream in(dir.path / name);
    std::stringstream ss;
    ss << in.rdbuf();
    files[all] = ss.str();
  }
  CHECK(files[0].size() > 10000);
  CHECK(files[0] == files[1]);
}

TEST_CASE("a simulation/reset goes on in the next file of the series with the initial record, as JSBSim's mode 1",
          "[fdm][output]") {
  test_paths::ScratchDir dir("fdm_output_reset");
  fdm::Model model = cruise_model();
  fdm::OutputRun run(fdm::OutputSet::load_directive_string(
                         "<output name=\"r.csv\" type=\"CSV\" rate=\"10\"><property>position/h-sl-ft</property></output>", "r.xml"),
                     model, dir.path);
  run.write_initial();
  auto fly = [&](int steps) {
    for (int i = 0; i < steps; ++i) {
      run.before_step();
      model.step();
      run.after_step();
    }
  };
  fly(24);
  model.set_property("simulation/reset", 1.0);  // as a script's <set> does: time back to 0
  REQUIRE(model.time_s() == 0.0);
  fly(12);
  model.set_property("simulation/reset", 1.0);
  fly(6);
  run.flush();
  const auto first = lines_of(dir.path / "r.csv");
  const auto second = lines_of(dir.path / "r_0.csv");
  const auto third = lines_of(dir.path / "r_1.csv");
  REQUIRE(first.size() == 1 + 3);   // t = 0, 0.1, 0.2
  REQUIRE(second.size() == 1 + 2);  // t = 0, 0.1 after the first reset
  REQUIRE(third.size() == 1 + 1);   // t = 0 after the second
  CHECK(second[0] == first[0]);
  CHECK(second[1] == first[1]);     // the same initial state
  CHECK(third[1] == first[1]);
  CHECK(std::stod(split(second[2], ',')[0]) == Approx(0.1).margin(1e-9));
}
