// JSBSim's output directives written by avsim-fdm and by the reference JSBSim (2020.3) from the
// same directive files, for our three aircraft: CSV and TABULAR files with every group and a
// property list (headers identical, the same record times, values within tolerances), the
// SOCKET label line and records over loopback TCP, and FLIGHTGEAR packets over loopback UDP.
//
// JSBSim writes its files relative to --root and resolves --logdirectivefile there, so both
// programs run on one temporary root whose aircraft/, engine/, systems/ and scripts/ are links to
// data/. JSBSim's socket code resolves host names only (not "127.0.0.1"), so the directives name
// "localhost".
//
// Value tolerances: both programs fly the same trimmed cruise but their trims and models differ
// slightly (docs/jsbsim-compatibility.md), and away from the equator the 2020.3 reference's
// geodesy differs (its altitude and position frame: see jsbsim_compare_test.cpp), so only the
// columns that do not depend on it are compared, over 1 s <= t <= end, each with the tolerance
// given in kChecks.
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
#include <tuple>
#include <vector>

#include "jsbsim_reference.hpp"
#include "csv_table.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kEndS = 10.0;

struct Check {
  const char* column;
  double abs_tol;  // allowed |ours - JSBSim|
  double rel_tol;  // or this fraction of |JSBSim|
};

// (per aircraft, columns missing from an aircraft's header are skipped: e.g. no fuel tank)
const Check kChecks[] = {
    {"q bar (psf)", 0.0, 0.02},
    {"V_{Total} (ft/s)", 0.0, 0.01},
    {"UBody", 0.0, 0.01},
    {"F_{Drag} (lbs)", 0.0, 0.03},
    {"F_{Lift} (lbs)", 0.0, 0.03},
    {"F_{Aero z} (lbs)", 0.0, 0.03},
    {"F_{Total z} (lbs)", 0.0, 0.03},
    {"Rho (slugs/ft^3)", 0.0, 0.005},
    {"Absolute Viscosity", 0.0, 0.005},
    {"Temperature (R)", 0.0, 0.002},
    {"P_{Ambient} (psf)", 0.0, 0.005},
    {"P_{SL} (psf)", 0.0, 1e-5},  // (JSBSim 2116.228 psf, libfdm 101325 Pa = 2116.217 psf)
    {"I_{xx}", 0.0, 0.002},
    {"I_{zz}", 0.0, 0.002},
    {"I_{xz}", 0.01, 0.002},
    {"Mass", 0.0, 0.002},
    {"Weight", 0.0, 0.002},
    {"X_{cg}", 0.02, 0.0},
    {"Altitude ASL (ft)", 50.0, 0.0},
    {"Phi (deg)", 3.0, 0.0},
    {"Theta (deg)", 3.0, 0.0},
    {"Alpha (deg)", 1.0, 0.0},
    {"Q(1)_{LOCAL}", 0.02, 0.0},
    {"Latitude Geodetic (deg)", 0.001, 0.0},
    {"Longitude (deg)", 0.001, 0.0},
    {"aero/force/Lift_alpha", 0.0, 0.03},
    {"Elevator Position Normalized", 0.02, 0.0},
    {"Throttle Position", 0.02, 0.0},
    {"Fuel Tank 0", 0.0, 0.005},
    {"Alt", 50.0, 0.0},
    {"/fdm/jsbsim/velocities/vc-kts", 3.0, 0.0},
};

std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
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

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Table read_table(const fs::path& file, char delimiter) {
  std::ifstream in(file);
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty");
  t.header = split(line, delimiter);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& f : split(line, delimiter)) row.push_back(std::stod(f));
    if (row.size() != t.header.size()) throw std::runtime_error(file.string() + ": a row of " + std::to_string(row.size()) + " fields");
    t.rows.push_back(std::move(row));
  }
  return t;
}

int column(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    if (t.header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int loopback_socket(int type, int& port) {
  const int fd = ::socket(AF_INET, type, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return -1;
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  timeval tv{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  if (type == SOCK_STREAM) ::listen(fd, 1);
  return fd;
}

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

struct Programs {
  fs::path jsbsim, avsim_fdm, root;
};

std::optional<Programs> programs(const std::string& name) {
  const auto jsbsim = conformance::reference_jsbsim();
  if (!jsbsim) {
    if (conformance::in_ci()) FAIL("no reference JSBSim binary, and CI=true");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return std::nullopt;
  }
  Programs p;
  p.jsbsim = *jsbsim;
  p.avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(p.avsim_fdm)) FAIL("avsim-fdm is not built: " << p.avsim_fdm.string());
  p.root = fs::temp_directory_path() / ("avsim_output_compare_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p.root);
  fs::create_directories(p.root);
  const fs::path data = test_paths::source_dir() / "data";
  for (const char* sub : {"aircraft", "engine", "systems", "scripts"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, p.root / sub);
  }
  return p;
}

const char* const kAircraft[] = {"tactical_uav", "small_electric_uav", "light_aircraft"};

const char* const kAllGroups =
    "  <simulation> ON </simulation>\n  <atmosphere> ON </atmosphere>\n  <massprops> ON </massprops>\n"
    "  <aerosurfaces> ON </aerosurfaces>\n  <rates> ON </rates>\n  <velocities> ON </velocities>\n"
    "  <forces> ON </forces>\n  <moments> ON </moments>\n  <position> ON </position>\n"
    "  <coefficients> ON </coefficients>\n  <ground_reactions> ON </ground_reactions>\n"
    "  <fcs> ON </fcs>\n  <propulsion> ON </propulsion>\n"
    "  <property caption=\"Alt\"> position/h-sl-ft </property>\n"
    "  <property> velocities/vc-kts </property>\n";

}  // namespace

TEST_CASE("avsim-fdm writes JSBSim's CSV and TABULAR outputs: the same headers, record times and values",
          "[conformance][jsbsim][output]") {
  const auto p = programs("files");
  if (!p) return;
  for (const char* a : kAircraft) {
    const std::string ac = a;
    std::ofstream(p->root / ("csv_" + ac + ".xml"))
        << "<?xml version=\"1.0\"?>\n<output name=\"out_" << ac << ".csv\" type=\"CSV\" rate=\"10\">\n" << kAllGroups << "</output>\n";
    std::ofstream(p->root / ("tab_" + ac + ".xml"))
        << "<?xml version=\"1.0\"?>\n<output name=\"out_" << ac << ".tab\" type=\"TABULAR\" rate=\"4\">\n" << kAllGroups << "</output>\n";
  }
  for (const char* a : kAircraft) {
    const std::string ac = a;
    // JSBSim writes first; its files are moved aside before avsim-fdm writes the same names.
    std::string jd = " --logdirectivefile=csv_" + ac + ".xml --logdirectivefile=tab_" + ac + ".xml";
    const std::string end = " --end=" + std::to_string(kEndS);
    const std::string script = quoted(p->root / "scripts" / (ac + "_cruise.xml"));
    const fs::path log = p->root / (ac + ".log");
    REQUIRE(conformance::run_command(quoted(p->jsbsim) + " --root=" + quoted(p->root) + " --script=" + script + end + jd +
                                     " > " + quoted(log) + " 2>&1") == 0);
    for (const char* ext : {".csv", ".tab"}) fs::rename(p->root / ("out_" + ac + ext), p->root / ("jsbsim_" + ac + ext));
    INFO("JSBSim: " << slurp(log).substr(0, 300));
    REQUIRE(conformance::run_command(quoted(p->avsim_fdm) + " --root=" + quoted(p->root) + " --script=" + script + end + jd +
                                     " > " + quoted(log) + " 2>&1") == 0);
    for (const auto& [ext, delimiter, rate] : {std::tuple{".csv", ',', 10.0}, std::tuple{".tab", '\t', 4.0}}) {
      const Table ref = read_table(p->root / ("jsbsim_" + ac + ext), delimiter);
      const Table ours = read_table(p->root / ("out_" + ac + ext), delimiter);
      INFO(ac << ext);
      // headers identical, column for column
      CHECK(ours.header.size() == ref.header.size());
      for (std::size_t i = 0; i < std::min(ours.header.size(), ref.header.size()); ++i) {
        INFO("column " << i);
        CHECK(ours.header[i] == ref.header[i]);
      }
      // the same records: at k / rate s (JSBSim's frame count), t = 0 included
      REQUIRE(ours.rows.size() == ref.rows.size());
      CHECK(ref.rows.size() == static_cast<std::size_t>(std::floor(kEndS * rate + 1e-9)) + 1);
      for (std::size_t r = 0; r < ref.rows.size(); ++r) CHECK(ours.rows[r][0] == Approx(ref.rows[r][0]).margin(1e-6));
      // every value finite; the compared columns within their tolerances after 1 s
      for (const auto& row : ours.rows) {
        for (double x : row) REQUIRE(std::isfinite(x));
      }
      int compared = 0;
      for (const Check& c : kChecks) {
        const int ci = column(ref, c.column);
        if (ci < 0) continue;
        REQUIRE(column(ours, c.column) == ci);
        ++compared;
        double worst = 0.0, at = 0.0, ref_v = 0.0, our_v = 0.0;
        bool ok = true;
        for (std::size_t r = 0; r < ref.rows.size(); ++r) {
          if (ref.rows[r][0] < 1.0) continue;
          const double x = ref.rows[r][static_cast<std::size_t>(ci)], y = ours.rows[r][static_cast<std::size_t>(ci)];
          const double d = std::fabs(x - y);
          if (d > c.abs_tol + c.rel_tol * std::fabs(x)) ok = false;
          if (d >= worst) {
            worst = d;
            at = ref.rows[r][0];
            ref_v = x;
            our_v = y;
          }
        }
        INFO(c.column << ": worst |ours - JSBSim| " << worst << " at t = " << at << " s (JSBSim " << ref_v << ", ours "
                      << our_v << "), tolerance " << c.abs_tol << " + " << c.rel_tol << " |JSBSim|");
        CHECK(ok);
      }
      CHECK(compared >= 25);
    }
  }
  std::error_code ec;
  fs::remove_all(p->root, ec);
}

TEST_CASE("avsim-fdm's SOCKET output sends what JSBSim's does (label line, fields, records) over loopback TCP",
          "[conformance][jsbsim][output][socket]") {
  const auto p = programs("socket");
  if (!p) return;
  std::vector<std::string> lines[2];
  for (int who = 0; who < 2; ++who) {
    int port = 0;
    const int fd = loopback_socket(SOCK_STREAM, port);
    REQUIRE(fd >= 0);
    std::ofstream(p->root / "socket.xml")
        << "<?xml version=\"1.0\"?>\n<output name=\"localhost\" type=\"SOCKET\" port=\"" << port
        << "\" protocol=\"TCP\" rate=\"5\">\n"
        << "  <rates> ON </rates>\n  <velocities> ON </velocities>\n  <forces> ON </forces>\n  <moments> ON </moments>\n"
        << "  <atmosphere> ON </atmosphere>\n  <massprops> ON </massprops>\n  <position> ON </position>\n"
        << "  <ground_reactions> ON </ground_reactions>\n  <propulsion> ON </propulsion>\n"
        << "  <property caption=\"Alt\"> position/h-sl-ft </property>\n  <property> velocities/vc-kts </property>\n"
        << "</output>\n";
    const fs::path& program = who == 0 ? p->jsbsim : p->avsim_fdm;
    const std::string cmd = quoted(program) + " --root=" + quoted(p->root) + " --script=" +
                            quoted(p->root / "scripts/tactical_uav_cruise.xml") + " --end=2 --logdirectivefile=socket.xml > " +
                            quoted(p->root / "socket.log") + " 2>&1";
    REQUIRE(conformance::run_command(cmd) == 0);  // (connected: the records wait in the socket buffer)
    const int c = ::accept(fd, nullptr, nullptr);
    REQUIRE(c >= 0);
    timeval tv{1, 0};
    ::setsockopt(c, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    std::string all;
    char buf[65536];
    for (ssize_t n; (n = ::recv(c, buf, sizeof buf, 0)) > 0;) all.append(buf, static_cast<std::size_t>(n));
    ::close(c);
    ::close(fd);
    std::istringstream in(all);
    for (std::string l; std::getline(in, l);) lines[who].push_back(l);
  }
  const auto& ref = lines[0];
  const auto& ours = lines[1];
  REQUIRE(ref.size() == 1 + 11);  // labels, t = 0 ... 2 s at 5 Hz
  REQUIRE(ours.size() == ref.size());
  CHECK(ours[0] == ref[0]);
  for (std::size_t i = 1; i < ref.size(); ++i) {
    const auto r = split(ref[i], ','), o = split(ours[i], ',');
    REQUIRE(o.size() == r.size());
    CHECK(o[0] == r[0]);                               // the time, in the same 12-wide field
    CHECK(std::stod(o.back()) == Approx(std::stod(r.back())).margin(3.0));  // vc-kts
  }
}

TEST_CASE("avsim-fdm's FLIGHTGEAR output sends JSBSim's FGNetFDM v24 packets over loopback UDP",
          "[conformance][jsbsim][output][flightgear]") {
  const auto p = programs("flightgear");
  if (!p) return;
  std::vector<std::string> packets[2];
  for (int who = 0; who < 2; ++who) {
    int port = 0;
    const int fd = loopback_socket(SOCK_DGRAM, port);
    REQUIRE(fd >= 0);
    std::ofstream(p->root / "fg.xml") << "<?xml version=\"1.0\"?>\n<output name=\"localhost\" type=\"FLIGHTGEAR\" port=\""
                                      << port << "\" protocol=\"UDP\" rate=\"10\"/>\n";
    const fs::path& program = who == 0 ? p->jsbsim : p->avsim_fdm;
    const std::string cmd = quoted(program) + " --root=" + quoted(p->root) + " --script=" +
                            quoted(p->root / "scripts/light_aircraft_cruise.xml") + " --end=3 --logdirectivefile=fg.xml > " +
                            quoted(p->root / "fg.log") + " 2>&1";
    REQUIRE(conformance::run_command(cmd) == 0);
    char buf[4096];
    for (ssize_t n; packets[who].size() < 100 && (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) {
      packets[who].emplace_back(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
  }
  REQUIRE(packets[0].size() == 31);
  REQUIRE(packets[1].size() == packets[0].size());
  for (std::size_t i = 10; i < packets[0].size(); ++i) {
    const std::string& r = packets[0][i];
    const std::string& o = packets[1][i];
    INFO("packet " << i);
    REQUIRE(r.size() == 408);
    REQUIRE(o.size() == 408);
    CHECK(be32(o, 0) == be32(r, 0));
    CHECK(be32(o, 0) == 24u);
    CHECK(bed(o, 8) == Approx(bed(r, 8)).margin(1e-5));          // longitude (rad)
    CHECK(bed(o, 24) == Approx(bed(r, 24)).margin(15.0));        // altitude (m)
    CHECK(bef(o, 36) == Approx(bef(r, 36)).margin(0.05));        // phi (rad)
    CHECK(bef(o, 40) == Approx(bef(r, 40)).margin(0.05));        // theta (rad)
    CHECK(bef(o, 68) == Approx(bef(r, 68)).epsilon(0.03));       // vcas (ft/s)
    CHECK(be32(o, 120) == be32(r, 120));                         // engines
    CHECK(be32(o, 124) == be32(r, 124));                         // engine state
    CHECK(bef(o, 140) == Approx(bef(r, 140)).epsilon(0.03));     // rpm
    CHECK(bef(o, 220) == Approx(bef(r, 220)).epsilon(0.05));     // manifold pressure (inHg)
    CHECK(be32(o, 284) == be32(r, 284));                         // tanks
    CHECK(bef(o, 288) == Approx(bef(r, 288)).epsilon(0.005));    // fuel (lbs)
    CHECK(be32(o, 304) == be32(r, 304));                         // wheels
    CHECK(be32(o, 308) == be32(r, 308));                         // weight on wheels
    CHECK(be32(o, 356) == be32(r, 356));                         // cur_time
    CHECK(bef(o, 364) == bef(r, 364));                           // visibility
    CHECK(bef(o, 368) == Approx(bef(r, 368)).margin(0.02));      // elevator (norm)
  }
  std::error_code ec;
  fs::remove_all(p->root, ec);
}

// At the equator the 2020.3 reference's geodesy coincides with libfdm's (jsbsim_compare_test.cpp),
// so the frame-dependent columns can be compared as well: positions, velocities and inertial
// accelerations in ECI and ECEF, the three attitude quaternions (up to sign), latitudes.
TEST_CASE("at the equator the frame columns of the velocities and position groups agree with JSBSim's",
          "[conformance][jsbsim][output]") {
  const auto p = programs("equator");
  if (!p) return;
  // the tactical UAV's folder as links, its cruise init file rewritten at latitude 0
  fs::remove(p->root / "aircraft");
  const fs::path src = test_paths::source_dir() / "data/aircraft/tactical_uav";
  const fs::path dst = p->root / "aircraft/tactical_uav";
  fs::create_directories(dst);
  for (const auto& f : fs::directory_iterator(src)) {
    if (f.path().filename() != "cruise.xml") fs::create_symlink(f.path(), dst / f.path().filename());
  }
  std::string init = slurp(src / "cruise.xml");
  const std::size_t open = init.find("<latitude"), body = init.find('>', open), close = init.find("</latitude>", body);
  REQUIRE(close != std::string::npos);
  init.replace(body + 1, close - body - 1, " 0.0 ");
  std::ofstream(dst / "cruise.xml") << init;
  std::ofstream(p->root / "eq.xml") << "<?xml version=\"1.0\"?>\n<output name=\"eq.csv\" type=\"CSV\" rate=\"10\">\n"
                                    << "  <velocities> ON </velocities>\n  <position> ON </position>\n</output>\n";
  const std::string script = quoted(p->root / "scripts/tactical_uav_cruise.xml");
  const std::string end = " --end=" + std::to_string(kEndS) + " --logdirectivefile=eq.xml > " + quoted(p->root / "eq.log") + " 2>&1";
  REQUIRE(conformance::run_command(quoted(p->jsbsim) + " --root=" + quoted(p->root) + " --script=" + script + end) == 0);
  fs::rename(p->root / "eq.csv", p->root / "jsbsim_eq.csv");
  REQUIRE(conformance::run_command(quoted(p->avsim_fdm) + " --root=" + quoted(p->root) + " --script=" + script + end) == 0);
  const Table ref = read_table(p->root / "jsbsim_eq.csv", ',');
  const Table ours = read_table(p->root / "eq.csv", ',');
  REQUIRE(ours.header == ref.header);
  REQUIRE(ours.rows.size() == ref.rows.size());
  struct Near {
    const char* column;
    double tol;
  };
  const Near checks[] = {
      {"V_{Inertial} (ft/s)", 0.5},     {"UdotBody_i", 0.02},          {"VdotBody_i", 0.02},
      {"WdotBody_i", 0.02},             {"V_{X_{inertial}} (ft/s)", 1.0}, {"V_{Y_{inertial}} (ft/s)", 1.0},
      {"V_{Z_{inertial}} (ft/s)", 1.0}, {"V_{X_{ecef}} (ft/s)", 1.0},  {"V_{Y_{ecef}} (ft/s)", 1.0},
      {"V_{Z_{ecef}} (ft/s)", 1.0},     {"Latitude (deg)", 1e-4},      {"Latitude Geodetic (deg)", 1e-4},
      {"Longitude (deg)", 1e-4},        {"X_{ECI} (ft)", 50.0},        {"Y_{ECI} (ft)", 50.0},
      {"Z_{ECI} (ft)", 50.0},           {"X_{ECEF} (ft)", 50.0},       {"Y_{ECEF} (ft)", 50.0},
      {"Z_{ECEF} (ft)", 50.0},          {"Earth Position Angle (deg)", 1e-6},
  };
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.rows[r][0] < 1.0) continue;
    INFO("t = " << ref.rows[r][0]);
    for (const Near& c : checks) {
      const auto i = static_cast<std::size_t>(column(ref, c.column));
      INFO(c.column);
      CHECK(ours.rows[r][i] == Approx(ref.rows[r][i]).margin(c.tol));
    }
    // quaternions: the same rotation (q or -q)
    for (const char* frame : {"LOCAL", "ECEF", "ECI"}) {
      double dot = 0.0;
      for (int k = 1; k <= 4; ++k) {
        const auto i = static_cast<std::size_t>(column(ref, "Q(" + std::to_string(k) + ")_{" + frame + "}"));
        dot += ours.rows[r][i] * ref.rows[r][i];
      }
      INFO(frame);
      CHECK(std::fabs(dot) == Approx(1.0).margin(1e-4));
    }
  }
  std::error_code ec;
  fs::remove_all(p->root, ec);
}
