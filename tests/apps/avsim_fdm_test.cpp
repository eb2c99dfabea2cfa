// avsim-fdm, run as a program: CSV output, scripts, and the exit status and message for bad
// arguments. The aircraft is written here, into a temporary root folder.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

// A 100 lb body (plus 5 lb of fuel) with zero aerodynamic force and no engine: it falls freely, so its values are
// known exactly (v_down = g t).
const char* const kBody = R"(<?xml version="1.0"?>
<fdm_config name="app_test_body" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2">10.0</wingarea>
    <wingspan unit="FT">10.0</wingspan>
    <chord unit="FT">1.0</chord>
    <location name="AERORP" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">10</ixx>
    <iyy unit="SLUG*FT2">10</iyy>
    <izz unit="SLUG*FT2">10</izz>
    <emptywt unit="LBS">100</emptywt>
    <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>
  <flight_control name="test">
    <channel name="pitch">
      <pure_gain name="fcs/elevator-pos-norm">
        <input>fcs/elevator-cmd-norm</input>
        <gain>1.0</gain>
      </pure_gain>
    </channel>
  </flight_control>
  <propulsion>
    <tank type="FUEL">
      <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
      <capacity unit="LBS">10</capacity>
      <contents unit="LBS">5</contents>
    </tank>
  </propulsion>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_zero">
        <product>
          <property>aero/qbar-psf</property>
          <value>0.0</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
)";

const char* const kInit = R"(<?xml version="1.0"?>
<initialize name="start" version="1.0">
  <latitude unit="DEG">45.0</latitude>
  <longitude unit="DEG">10.0</longitude>
  <altitude unit="FT">5000.0</altitude>
  <vt unit="FT/SEC">100.0</vt>
  <psi unit="DEG">0.0</psi>
</initialize>
)";

const char* const kScript = R"(<?xml version="1.0"?>
<runscript name="app test">
  <use aircraft="app_test_body" initialize="start"/>
  <run start="0" end="1.5" dt="0.0078125">
    <property value="0">test/marker</property>
    <event name="mark">
      <condition>simulation/sim-time-sec ge 1.0</condition>
      <set name="test/marker" value="5"/>
      <notify>
        <property caption="alt">position/h-sl-ft</property>
      </notify>
    </event>
  </run>
</runscript>
)";

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p);
  out << text;
}

struct Root {
  fs::path dir;
  Root() {
    static int counter = 0;
    dir = fs::temp_directory_path() /
          ("avsim_app_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir);
    write_file(dir / "aircraft" / "app_test_body" / "app_test_body.xml", kBody);
    write_file(dir / "aircraft" / "app_test_body" / "start.xml", kInit);
    write_file(dir / "scripts" / "test.xml", kScript);
  }
  ~Root() { fs::remove_all(dir); }
  Root(const Root&) = delete;
  Root& operator=(const Root&) = delete;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int status = -1;
  std::string out;
  std::string err;
};

fs::path app() { return test_paths::binary_dir() / "apps" / "avsim-fdm" / "avsim-fdm"; }

Run run_app(const Root& root, const std::string& arguments) {
  const fs::path out = root.dir / "stdout.txt";
  const fs::path err = root.dir / "stderr.txt";
  const std::string command = "'" + app().string() + "' " + arguments + " >'" + out.string() + "' 2>'" +
                              err.string() + "'";
  const int rc = std::system(command.c_str());
  Run r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t line_count(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += (c == '\n');
  return n;
}

bool have_app() {
  if (fs::is_regular_file(app())) return true;
  FAIL(app().string() << " is not built (ctest builds it first: cmake --build build)");
  return false;
}

}  // namespace

TEST_CASE("avsim-fdm: CSV rows at the output rate with the named properties", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const fs::path csv = root.dir / "out.csv";
  const Run r = run_app(root, "--root='" + root.dir.string() +
                                  "' --aircraft=app_test_body --initfile=start --end=2 --rate=10 --csv='" +
                                  csv.string() +
                                  "' --column=position/h-sl-ft --column=velocities/v-down-fps"
                                  " --column=simulation/sim-time-sec --column=fcs/elevator-pos-norm"
                                  " --set=fcs/elevator-cmd-norm=0.25");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = parse_csv(read_file(csv));
  REQUIRE(rows.size() == 1 + 21);  // header + end * rate + 1
  CHECK(rows[0] == std::vector<std::string>{"time", "position/h-sl-ft", "velocities/v-down-fps",
                                            "simulation/sim-time-sec", "fcs/elevator-pos-norm"});
  const double g_ft_s2 = 9.806 / 0.3048;  // 45 deg latitude, 5000 ft
  double last_t = -1.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    INFO("row " << k);
    REQUIRE(rows[k].size() == 5);
    const double t = std::stod(rows[k][0]);
    CHECK(t > last_t);
    last_t = t;
    CHECK(t == Approx(0.1 * static_cast<double>(k - 1)).margin(1.0 / 120.0));  // within one step
    CHECK(std::stod(rows[k][3]) == Approx(t).margin(1e-9));
    // Free fall from 5000 ft (tolerance 0.5 % of g, plus 0.01 ft).
    const double h = std::stod(rows[k][1]);
    CHECK(h == Approx(5000.0 - 0.5 * g_ft_s2 * t * t).margin(0.01 + 0.005 * 0.5 * g_ft_s2 * t * t));
    CHECK(std::stod(rows[k][2]) == Approx(g_ft_s2 * t).margin(0.01 + 0.005 * g_ft_s2 * t));
    if (k > 1) CHECK(std::stod(rows[k][4]) == Approx(0.25));  // --set, through the FCS
  }
  CHECK(std::stod(rows.back()[0]) == Approx(2.0).margin(1e-9));
}

TEST_CASE("avsim-fdm: row count is end * rate + 1 for other rates and steps", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const fs::path csv = root.dir / "out.csv";
  const Run r = run_app(root, "--root='" + root.dir.string() +
                                  "' --aircraft=app_test_body --initfile=start.xml --end=1.5 --rate=4 --dt=0.01"
                                  " --csv='" + csv.string() + "' --column=attitude/psi-deg");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = parse_csv(read_file(csv));
  REQUIRE(rows.size() == 1 + 7);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    CHECK(std::stod(rows[k][0]) == Approx(0.25 * static_cast<double>(k - 1)).margin(0.0101));
    CHECK(std::stod(rows[k][1]) == Approx(0.0).margin(1e-6));  // heading north, no moments
  }
}

TEST_CASE("avsim-fdm: without --csv nothing is written", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const Run r = run_app(root, "--root='" + root.dir.string() + "' --aircraft=app_test_body --initfile=start --end=1");
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(root.dir)) files += e.is_regular_file() ? 1 : 0;
  CHECK(files == 2);  // only stdout.txt and stderr.txt
}

TEST_CASE("avsim-fdm: --column without --csv warns on standard error and still flies", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const Run r = run_app(root, "--root='" + root.dir.string() +
                                  "' --aircraft=app_test_body --initfile=start --end=1 --column=position/h-sl-ft");
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(r.err == "avsim-fdm: warning: --column given without --csv: nothing is written\n");
}

TEST_CASE("avsim-fdm: --script runs the events, notifies and sets the end and dt", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const fs::path csv = root.dir / "script.csv";
  const Run r = run_app(root, "--root='" + root.dir.string() + "' --script='" + (root.dir / "scripts" / "test.xml").string() +
                                  "' --csv='" + csv.string() + "' --rate=8 --column=test/marker --column=simulation/dt");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("mark (Event 0) executed at time: 1.000000\n") != std::string::npos);
  CHECK(r.out.find("    alt = ") != std::string::npos);
  const auto rows = parse_csv(read_file(csv));
  REQUIRE(rows.size() == 1 + 13);  // 1.5 s at 8 Hz
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double t = std::stod(rows[k][0]);
    INFO("t = " << t);
    CHECK(t == Approx(0.125 * static_cast<double>(k - 1)).margin(1e-9));
    CHECK(std::stod(rows[k][2]) == 0.0078125);  // the script's dt
    // Set by the event pass at 1.0 s, which runs before the row at 1.0 s is written (as JSBSim
    // writes its output after the script in each frame).
    CHECK(std::stod(rows[k][1]) == (t > 1.0 - 1e-9 ? 5.0 : 0.0));
  }
}

TEST_CASE("avsim-fdm: bad arguments give one line naming the problem and status 2", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const std::string base = "--root='" + root.dir.string() + "' --aircraft=app_test_body --initfile=start ";
  struct Case {
    std::string arguments;
    std::string expected;  // part of the message
  };
  const std::vector<Case> cases = {
      {base + "--end=1 --bogus", "--bogus"},
      {base + "--end=0", "--end"},
      {base + "--end=-3", "--end"},
      {base + "--end=abc", "--end"},
      {base + "--end", "--end"},
      {base + "--end=1 --dt=0", "--dt"},
      {base + "--end=1 --dt=-0.01", "--dt"},
      {base + "--end=1 --rate=0", "--rate"},
      {base + "--end=1 --csv=x.csv --column=no/such-property", "no/such-property"},
      {base + "--end=1 --set=no/such-property=1", "no/such-property"},
      {base + "--end=1 --set=fcs/elevator-cmd-norm", "PROPERTY=VALUE"},
      {base + "--end=1 --set=fcs/elevator-cmd-norm=abc", "abc"},
      {base + "--end=1 --script=/nonexistent/script.xml", "/nonexistent/script.xml"},
      {base + "--end=1 --csv=/nonexistent/dir/out.csv", "/nonexistent/dir/out.csv"},
      {"--root='" + root.dir.string() + "' --aircraft=no_such_plane --end=1", "no_such_plane"},
      {"--root='" + root.dir.string() + "' --aircraft=app_test_body --initfile=missing --end=1", "missing"},
      {"--root=/nonexistent/root --aircraft=app_test_body --end=1", "/nonexistent/root"},
      {"--root='" + root.dir.string() + "' --aircraft=app_test_body --initfile=start", "--end"},
  };
  for (const Case& c : cases) {
    INFO("arguments: " << c.arguments);
    const Run r = run_app(root, c.arguments);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(line_count(r.err) == 1);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(r.out.empty());
  }
}

TEST_CASE("avsim-fdm: a malformed aircraft file gives file:line and status 1", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const fs::path file = root.dir / "aircraft" / "broken" / "broken.xml";
  write_file(file, "<?xml version=\"1.0\"?>\n<fdm_config name=\"broken\">\n  <metrics>\n    <wingarea unit=\"FT2\">ten</wingarea>\n  </metrics>\n</fdm_config>\n");
  const Run r = run_app(root, "--root='" + root.dir.string() + "' --aircraft=broken --end=1");
  INFO("stderr: " << r.err);
  CHECK(r.status == 1);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find(file.string() + ":4:") != std::string::npos);

  const fs::path script = root.dir / "scripts" / "broken.xml";
  write_file(script, "<runscript>\n  <use aircraft=\"app_test_body\"/>\n  <run end=\"1\">\n    <event name=\"e\">\n      <condition>a/b resembles 1</condition>\n    </event>\n  </run>\n</runscript>\n");
  const Run s = run_app(root, "--root='" + root.dir.string() + "' --script='" + script.string() + "'");
  INFO("stderr: " << s.err);
  CHECK(s.status == 1);
  CHECK(line_count(s.err) == 1);
  CHECK(s.err.find(script.string() + ":5:") != std::string::npos);
}

TEST_CASE("avsim-fdm --summary flies the default aircraft trimmed for 60 s", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  REQUIRE(fs::is_regular_file(test_paths::source_dir() / "data" / "aircraft" / "tactical_uav" / "cruise.xml"));
  Root root;  // only for the output files
  const Run r = run_app(root, "--summary");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find("tactical_uav") != std::string::npos);
  CHECK(r.out.find("trim: converged") != std::string::npos);
  CHECK(r.out.find("real-time factor") != std::string::npos);
  // 60 s at the default 120 Hz.
  CHECK(r.out.find("7200 steps") != std::string::npos);
  CHECK(r.out.find("60.00") != std::string::npos);
}

TEST_CASE("avsim-fdm: unknown script elements and undeclared properties are warned about with file and line",
          "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const fs::path script = root.dir / "scripts" / "warn.xml";
  write_file(script,
             "<runscript>\n"
             "  <use aircraft=\"app_test_body\" initialize=\"start\"/>\n"
             "  <run end=\"0.5\" dt=\"0.01\">\n"
             "    <event name=\"e\">\n"
             "      <condition>simulation/sim-time-sec ge 0</condition>\n"
             "      <frobnicate/>\n"
             "      <set name=\"test/nobody-declared-me\" value=\"1\"/>\n"
             "    </event>\n"
             "    <when/>\n"
             "  </run>\n"
             "</runscript>\n");
  const Run r = run_app(root, "--root='" + root.dir.string() + "' --script='" + script.string() + "'");
  INFO("stderr: " << r.err);
  CHECK(r.status == 0);
  CHECK(r.err.find(script.string() + ":6: unknown element <frobnicate> in <event> ignored") != std::string::npos);
  CHECK(r.err.find(script.string() + ":9: unknown element <when> in <run> ignored") != std::string::npos);
  CHECK(r.err.find(script.string() + ":7: property 'test/nobody-declared-me'") != std::string::npos);
  CHECK(r.out.empty());
}

TEST_CASE("avsim-fdm --planet=FILE: a non-rotating sphere with GM = 1.0e16 ft3/s2 sets the free "
          "fall (v_down = GM/r^2 t within 0.5 %); a missing file is exit 2, a wrong root exit 1",
          "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const double radius_ft = 20902254.53, gm_ft3_s2 = 1.0e16;
  write_file(root.dir / "planet_small_gm.xml",
             "<?xml version=\"1.0\"?>\n<planet name=\"test sphere\">\n"
             "  <semimajor_axis unit=\"FT\">20902254.53</semimajor_axis>\n"
             "  <semiminor_axis unit=\"FT\">20902254.53</semiminor_axis>\n"
             "  <rotation_rate unit=\"RAD/SEC\">0.0</rotation_rate>\n"
             "  <GM unit=\"FT3/SEC2\">1.0e16</GM>\n  <J2>0.0</J2>\n</planet>\n");
  write_file(root.dir / "not_a_planet.xml", "<?xml version=\"1.0\"?>\n<earth/>\n");
  const fs::path csv = root.dir / "planet.csv";
  const std::string common = "--root='" + root.dir.string() +
                             "' --aircraft=app_test_body --initfile=start --end=2 --rate=10";
  const Run r = run_app(root, common + " --planet='" + (root.dir / "planet_small_gm.xml").string() +
                                  "' --csv='" + csv.string() +
                                  "' --column=velocities/v-down-fps --column=position/h-sl-ft");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = parse_csv(read_file(csv));
  REQUIRE(rows.size() == 22);
  const double h_ft = std::stod(rows[1][2]);
  const double g_ft_s2 = gm_ft3_s2 / ((radius_ft + h_ft) * (radius_ft + h_ft));
  INFO("g on the test planet " << g_ft_s2 << " ft/s2 (Earth's about 32.1)");
  CHECK(std::stod(rows.back()[1]) == Approx(g_ft_s2 * 2.0).epsilon(0.005));

  const Run missing = run_app(root, common + " --planet='" + (root.dir / "nope.xml").string() + "'");
  CHECK(missing.status == 2);
  CHECK(missing.err.find("--planet") != std::string::npos);
  const Run wrong = run_app(root, common + " --planet='" + (root.dir / "not_a_planet.xml").string() + "'");
  CHECK(wrong.status == 1);
  CHECK(wrong.err.find("not_a_planet.xml") != std::string::npos);
  CHECK(wrong.err.find("<planet>") != std::string::npos);
}

// The first CSV row (t = 0) of the test body at 45 deg, 5000 ft with `extra` options: the
// geocentric and geodetic latitudes (deg) and the gravitation (ft/s2).
std::vector<double> earth_row(const Root& root, const std::string& aircraft, const std::string& extra) {
  const fs::path csv = root.dir / "earth.csv";
  const Run r = run_app(root, "--root='" + root.dir.string() + "' --aircraft=" + aircraft +
                                  " --initfile=start --end=0.1 --rate=10 --csv='" + csv.string() +
                                  "' --column=position/lat-gc-deg --column=position/lat-geod-deg"
                                  " --column=accelerations/gravity-ft_sec2 " + extra);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = parse_csv(read_file(csv));
  REQUIRE(rows.size() >= 2);
  REQUIRE(rows[1].size() == 4);
  std::vector<double> v{std::stod(rows[1][1]), std::stod(rows[1][2]), std::stod(rows[1][3])};
  for (double x : v) REQUIRE(std::isfinite(x));
  return v;
}

TEST_CASE("avsim-fdm flies JSBSim 2020.3's spherical Earth for an aircraft without <planet>; "
          "--planet=wgs84 and the aircraft's own <planet> select the WGS-84 ellipsoid",
          "[apps][avsim-fdm][planet]") {
  if (!have_app()) return;
  Root root;
  // The test body with the WGS-84 ellipsoid named in its own <planet>.
  std::string with_planet = kBody;
  const std::string metrics = "  <metrics>";
  with_planet.replace(with_planet.find(metrics), 0,
                      "  <planet name=\"WGS-84\">\n"
                      "    <semimajor_axis unit=\"M\">6378137.0</semimajor_axis>\n"
                      "    <semiminor_axis unit=\"M\">6356752.314245179</semiminor_axis>\n"
                      "  </planet>\n");
  with_planet.replace(with_planet.find("app_test_body"), 13, "app_test_wgs84");
  write_file(root.dir / "aircraft" / "app_test_wgs84" / "app_test_wgs84.xml", with_planet);
  write_file(root.dir / "aircraft" / "app_test_wgs84" / "start.xml", kInit);

  // The sphere of the equatorial radius: geodetic and geocentric latitudes coincide, the height
  // is above the sphere, r = 6378137 m + 5000 ft; gravitation GM/r^2 with WGS-84's J2 term. (The
  // init file's geocentric 45 deg are converted to geodetic on WGS-84 when the file is read,
  // before the planet is known, so the sphere is flown at 45.19 deg: see
  // docs/jsbsim-compatibility.md difference 4.)
  const std::vector<double> sphere = earth_row(root, "app_test_body", "");
  CHECK(sphere[0] == Approx(sphere[1]).margin(1e-9));
  CHECK(sphere[0] == Approx(45.1924).margin(0.001));
  const double r_m = 6378137.0 + 5000.0 * 0.3048, gm = 3.986004418e14, j2 = 1.08262982131e-3;
  const double s_lat = std::sin(sphere[0] * 3.14159265358979323846 / 180.0), c_lat = std::sqrt(1.0 - s_lat * s_lat);
  const double k = 1.5 * j2 * (6378137.0 / r_m) * (6378137.0 / r_m);
  const double gxy = gm / (r_m * r_m) * (1.0 + k * (1.0 - 5.0 * s_lat * s_lat)) * c_lat;
  const double gz = gm / (r_m * r_m) * (1.0 + k * (3.0 - 5.0 * s_lat * s_lat)) * s_lat;
  CHECK(sphere[2] == Approx(std::hypot(gxy, gz) / 0.3048).epsilon(1e-6));

  // WGS-84: the init file's 45 deg geocentric are 45.19 deg geodetic; gravitation 0.11 ft/s2
  // stronger (the radius 10 km shorter).
  const std::vector<double> wgs84 = earth_row(root, "app_test_body", "--planet=wgs84");
  CHECK(wgs84[0] == Approx(45.0).margin(1e-9));
  CHECK(wgs84[1] == Approx(45.1924).margin(0.001));
  CHECK(wgs84[2] - sphere[2] == Approx(0.106).margin(0.01));
  // The aircraft's own <planet> wins over the default, and gives the same Earth bit for bit.
  const std::vector<double> own = earth_row(root, "app_test_wgs84", "");
  CHECK(own == wgs84);
  // --planet=FILE wins over the aircraft's <planet>: the 2020.3 Earth's file flies the sphere.
  const fs::path sphere_file = test_paths::source_dir() / "data" / "planets" / "jsbsim_2020_earth.xml";
  const std::vector<double> from_file = earth_row(root, "app_test_wgs84", "--planet='" + sphere_file.string() + "'");
  CHECK(from_file == sphere);

  const Run v = run_app(root, "--version");
  CHECK(v.status == 0);
  CHECK(v.out.find("JSBSim 2020.3's") != std::string::npos);
  CHECK(v.out.find("--planet=wgs84") != std::string::npos);
}

TEST_CASE("avsim-fdm takes JSBSim's command line: --script relative to --root, positional script, "
          "--property=NAME=VALUE, --simulation-rate, --catalog, --version and the flags",
          "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  const std::string r = "--root='" + root.dir.string() + "' ";
  const fs::path csv = root.dir / "out.csv";

  SECTION("--script=scripts/test.xml is found under --root, as JSBSim finds it") {
    const Run run = run_app(root, r + "--script=scripts/test.xml --csv='" + csv.string() + "' --rate=8 --column=test/marker");
    INFO(run.err);
    REQUIRE(run.status == 0);
    const auto rows = parse_csv(read_file(csv));
    REQUIRE(rows.size() == 14);  // header + 0 .. 1.5 s at 8 Hz
    CHECK(std::stod(rows.back()[1]) == 5.0);
    CHECK(run.out.find("mark (Event 0) executed at time") != std::string::npos);
  }
  SECTION("without --root, a current folder holding aircraft/ is the root, as JSBSim's default") {
    const std::string command = "cd '" + root.dir.string() + "' && '" + app().string() +
                                "' --script=scripts/test.xml --end=0.5 >/dev/null 2>&1";
    CHECK(std::system(command.c_str()) == 0);
  }
  SECTION("the script as JSBSim's positional argument") {
    const Run run = run_app(root, r + "'" + (root.dir / "scripts" / "test.xml").string() + "' --end=0.5");
    INFO(run.err);
    CHECK(run.status == 0);
    const Run two = run_app(root, r + "scripts/test.xml --script=scripts/test.xml");
    CHECK(two.status == 2);
    CHECK(two.err.find("two scripts") != std::string::npos);
  }
  SECTION("--property=NAME=VALUE writes the value; a bare --property=NAME points to --column") {
    const Run run = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --rate=2 --property=fcs/elevator-cmd-norm=0.25 "
                                      "--csv='" + csv.string() + "' --column=fcs/elevator-pos-norm");
    INFO(run.err);
    REQUIRE(run.status == 0);
    const auto rows = parse_csv(read_file(csv));
    REQUIRE(rows.size() == 3);
    CHECK(std::stod(rows[2][1]) == 0.25);
    const Run bare = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --property=fcs/elevator-pos-norm");
    CHECK(bare.status == 2);
    CHECK(line_count(bare.err) == 1);
    CHECK(bare.err.find("--column=fcs/elevator-pos-norm") != std::string::npos);
    const Run unknown = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --property=no/such=1");
    CHECK(unknown.status == 2);
    CHECK(unknown.err.find("no/such") != std::string::npos);
  }
  SECTION("--simulation-rate: below 1 a step length, else a rate") {
    for (const auto& [arg, dt] : {std::pair<std::string, double>{"64", 0.015625}, {"0.01", 0.01}}) {
      const Run run = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --rate=2 --simulation-rate=" + arg +
                                        " --csv='" + csv.string() + "' --column=simulation/dt");
      INFO(arg << ": " << run.err);
      REQUIRE(run.status == 0);
      CHECK(std::stod(parse_csv(read_file(csv))[1][1]) == Approx(dt).epsilon(1e-12));
    }
    for (const char* bad : {"0", "-5", "fast"}) {
      const Run run = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --simulation-rate=" + std::string(bad));
      INFO(bad);
      CHECK(run.status == 2);
      CHECK(run.err.find("--simulation-rate") != std::string::npos);
    }
  }
  SECTION("--catalog prints every property, the script's too, and flies nothing") {
    const Run run = run_app(root, r + "--script=scripts/test.xml --catalog --csv='" + csv.string() + "'");
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK(run.out.find("  Property Catalog for app_test_body\n") != std::string::npos);
    CHECK(run.out.find("\n    fcs/elevator-pos-norm\n") != std::string::npos);
    CHECK(run.out.find("\n    test/marker\n") != std::string::npos);
    CHECK(run.out.find("\n    position/h-sl-ft\n") != std::string::npos);
    CHECK_FALSE(fs::exists(csv));
  }
  SECTION("--version, --nice, --nohighlight, --suspend (warned) and --realtime") {
    const Run v = run_app(root, "--version");
    CHECK(v.status == 0);
    CHECK(v.out.rfind("avsim-fdm ", 0) == 0);
    const Run flags = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.25 --nice --nohighlight --suspend");
    CHECK(flags.status == 0);
    CHECK(flags.err.find("--suspend") != std::string::npos);
    const auto t0 = std::chrono::steady_clock::now();
    const Run rt = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --realtime");
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(rt.status == 0);
    CHECK(wall_s >= 0.49);  // paced to the wall clock (the run alone takes a few ms)
  }
  SECTION("unknown options are refused, status 2") {
    const Run run = run_app(root, r + "--aircraft=app_test_body --initfile=start --end=0.5 --frobnicate=3");
    CHECK(run.status == 2);
    CHECK(line_count(run.err) == 1);
    CHECK(run.err.find("unknown option") != std::string::npos);
    CHECK(run.err.find("--frobnicate") != std::string::npos);
  }
}

TEST_CASE("avsim-fdm: a script's simulation/reset restarts the CSV rows from time 0", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  Root root;
  write_file(root.dir / "scripts" / "reset.xml", R"(<?xml version="1.0"?>
<runscript name="reset once">
  <use aircraft="app_test_body" initialize="start"/>
  <run start="0" end="1" dt="0.0078125">
    <property value="0" persistent="true">test/resets</property>
    <event name="reset">
      <condition logic="AND">
        simulation/sim-time-sec ge 0.5
        test/resets lt 1
      </condition>
      <set name="simulation/reset" value="1"/>
      <set name="test/resets" value="1" type="delta"/>
    </event>
  </run>
</runscript>
)");
  const fs::path csv = root.dir / "reset.csv";
  const Run run = run_app(root, "--root='" + root.dir.string() + "' --script=scripts/reset.xml --rate=4 --csv='" + csv.string() +
                                    "' --column=position/h-sl-ft --column=test/resets");
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto rows = parse_csv(read_file(csv));
  // 0, 0.25 s, then the reset in the pass at 0.5 s (before that row, as JSBSim's old file ends
  // with the frame before the reset), then 0, 0.25, 0.5, 0.75, 1.0 s: the second flight starts at
  // the initial altitude again.
  REQUIRE(rows.size() == 1 + 2 + 5);
  const std::vector<double> times = {0, 0.25, 0, 0.25, 0.5, 0.75, 1.0};
  for (std::size_t k = 0; k < times.size(); ++k) {
    INFO("row " << k + 1);
    CHECK(std::stod(rows[k + 1][0]) == Approx(times[k]).margin(1e-9));
  }
  CHECK(std::stod(rows[1][1]) == 5000.0);
  CHECK(std::stod(rows[3][1]) == 5000.0);  // the row at the reset: the initial altitude
  CHECK(std::stod(rows[2][1]) < 4999.2);  // 0.25 s of free fall: about 1 ft lower
  CHECK(std::stod(rows.back()[2]) == 1.0);
}

TEST_CASE("avsim-fdm: the README's examples run from the source folder", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  const fs::path data = test_paths::source_dir() / "data";
  if (!fs::is_regular_file(data / "scripts" / "tactical_uav_elevator_doublet.xml")) {
    WARN("skipping: data/scripts is absent");
    return;
  }
  Root root;  // for the output files
  const fs::path csv = root.dir / "readme.csv";
  const std::string cd = "cd '" + test_paths::source_dir().string() + "' && '" + app().string() + "' ";
  const std::string first = cd + "--root=data --aircraft=tactical_uav --initfile=cruise --end=2 --csv='" + csv.string() +
                            "' --column=position/h-sl-ft --column=velocities/vc-kts --rate=10 >/dev/null 2>&1";
  CHECK(std::system(first.c_str()) == 0);
  CHECK(parse_csv(read_file(csv)).size() == 22);
  const std::string second = cd + "--root=data --script=scripts/tactical_uav_elevator_doublet.xml --end=2 --csv='" +
                             csv.string() + "' --column=attitude/theta-deg >/dev/null 2>&1";
  CHECK(std::system(second.c_str()) == 0);
  CHECK(parse_csv(read_file(csv)).size() == 22);
}

TEST_CASE("avsim-fdm: the CSV row at the time of a trim shows the trimmed state, as JSBSim's", "[apps][avsim-fdm]") {
  if (!have_app()) return;
  const fs::path data = test_paths::source_dir() / "data";
  if (!fs::is_regular_file(data / "aircraft" / "tactical_uav" / "cruise.xml")) {
    WARN("skipping: data/aircraft/tactical_uav is absent");
    return;
  }
  Root root;
  // Untrimmed from the init file for 0.25 s, then a full trim: the reference JSBSim 2020.3 writes
  // its row at 0.2583 s trimmed (vtrue 80.990 kt, theta 5.525 deg; the row before 0.492 deg).
  write_file(root.dir / "scripts" / "late_trim.xml", R"(<?xml version="1.0"?>
<runscript name="late trim">
  <use aircraft="tactical_uav" initialize="cruise"/>
  <run start="0.0" end="0.4" dt="0.00833333333">
    <event name="Trim">
      <condition>simulation/sim-time-sec ge 0.25</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
  </run>
</runscript>
)");
  const fs::path csv = root.dir / "trim.csv";
  const Run run = run_app(root, "--root='" + data.string() + "' --script='" + (root.dir / "scripts" / "late_trim.xml").string() +
                                    "' --rate=120 --csv='" + csv.string() + "' --column=velocities/vtrue-kts --column=attitude/theta-deg");
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto rows = parse_csv(read_file(csv));
  std::size_t at = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (std::abs(std::stod(rows[k][0]) - 0.2583333332) < 1e-6) at = k;
  }
  REQUIRE(at > 1);
  REQUIRE(at + 1 < rows.size());
  const double theta_before = std::stod(rows[at - 1][2]), theta_at = std::stod(rows[at][2]);
  const double theta_next = std::stod(rows[at + 1][2]);
  CHECK(std::stod(rows[at][1]) == Approx(80.99).margin(1e-6));  // the trim holds the init file's airspeed
  CHECK(std::abs(theta_at - theta_next) < 1e-3);                // trimmed: steady from this row on
  CHECK(theta_at - theta_before > 4.0);                         // the row before is the untrimmed flight
  CHECK(theta_at == Approx(5.525).margin(0.05));                // JSBSim's 5.525 (trims differ by 0.04 deg)
}
