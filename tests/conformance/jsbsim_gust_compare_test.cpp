// JSBSim's one-minus-cosine gust (atmosphere/cosine-gust/*) flown by avsim-fdm and by the
// reference JSBSim from the same files: our light aircraft, trimmed in level flight at the
// equator (where JSBSim's geodesy coincides with WGS-84, see jsbsim_compare_test.cpp), meets a
// gust at t = 5 s, given in each of JSBSim's three frames; 30 s in all.
//
// The scripts are written by the test into a scratch JSBSim root (compare_run.hpp) whose
// aircraft/light_aircraft/ holds links to data/'s files plus an init file at the equator. Each case is flown twice by each program, with and without the gust; the
// response (with minus without) is compared, so that the small trim differences of the two
// programs cancel.
//
// Asserted, over 4..30 s at the 20 Hz output times:
//  - the gust itself (atmosphere/total-wind-*-fps): max |ours - JSBSim| <= 1 % of its magnitude
//    (the direction frozen with the attitude of the two programs' trims; the profile the same);
//  - the response of airspeed, altitude, pitch, roll and heading: max |ours - JSBSim| within
//    10 % of JSBSim's largest response plus a floor (0.2 kt, 2 ft, 0.2 deg, 0.2 deg, 0.3 deg).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "compare_run.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace scripted = conformance::scripted;

namespace {

struct GustCase {
  const char* name;
  int frame;  // 1 body, 2 wind, 3 local
  double x, y, z;
  double magnitude_fps;
  double startup_s, steady_s, end_s;
};

const GustCase kCases[] = {
    {"updraft_wind_frame", 2, 0.0, 0.0, -1.0, 20.0, 1.0, 2.0, 1.5},
    {"headwind_local_frame", 3, -1.0, 0.0, 0.0, 25.0, 2.0, 3.0, 2.0},
    {"side_gust_body_frame", 1, 0.0, 1.0, 0.0, 15.0, 0.5, 1.0, 1.0},
};

struct Response {
  const char* label;
  const char* property;
  double floor;
  bool is_heading;  // differences wrapped into [-180, 180)
};

const Response kResponses[] = {
    {"airspeed (kt)", "velocities/vtrue-kts", 0.2, false}, {"altitude (ft)", "position/h-sl-ft", 2.0, false},
    {"pitch (deg)", "attitude/theta-deg", 0.2, false},     {"roll (deg)", "attitude/phi-deg", 0.2, false},
    {"heading (deg)", "attitude/psi-deg", 0.3, true},
};


const char* const kGustColumns[] = {"atmosphere/total-wind-north-fps", "atmosphere/total-wind-east-fps",
                                    "atmosphere/total-wind-down-fps"};

constexpr double kStartS = 4.0;

// The light aircraft's cruise (105 kt, 4000 ft, heading north) at the equator.
const char* const kEquatorInit =
    "<?xml version=\"1.0\"?>\n<initialize name=\"gust_equator\" version=\"1.0\">\n"
    "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
    "  <altitude unit=\"FT\">4000.0</altitude>\n  <vt unit=\"KTS\">105.0</vt>\n"
    "  <psi unit=\"DEG\">0.0</psi>\n  <theta unit=\"DEG\">0.0</theta>\n  <phi unit=\"DEG\">0.0</phi>\n"
    "  <beta unit=\"DEG\">0.0</beta>\n  <gamma unit=\"DEG\">0.0</gamma>\n  <running>-1</running>\n"
    "</initialize>\n";

std::string script_text(const GustCase& c, bool with_gust) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<runscript name=\"gust " << c.name << "\">\n"
    << "  <use aircraft=\"light_aircraft\" initialize=\"gust_equator\"/>\n"
    << "  <run start=\"0.0\" end=\"30.0\" dt=\"0.00833333333\">\n"
    << "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    << "      <set name=\"fcs/mixture-cmd-norm\" value=\"1\"/>\n"
    << "      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n    </event>\n";
  if (with_gust) {
    s << "    <event name=\"Gust\">\n      <condition>simulation/sim-time-sec ge 5.0</condition>\n";
    auto set = [&s](const char* n, double v) {
      s << "      <set name=\"atmosphere/cosine-gust/" << n << "\" value=\"" << v << "\"/>\n";
    };
    set("startup-duration-sec", c.startup_s);
    set("steady-duration-sec", c.steady_s);
    set("end-duration-sec", c.end_s);
    set("magnitude-ft_sec", c.magnitude_fps);
    set("frame", c.frame);
    set("X-velocity-ft_sec", c.x);
    set("Y-velocity-ft_sec", c.y);
    set("Z-velocity-ft_sec", c.z);
    set("start", 1);
    s << "    </event>\n";
  }
  s << "  </run>\n</runscript>\n";
  return s.str();
}

// Compares one case's gust (total-wind-*-fps) and response (with the gust less without), both
// programs, and reports into `table`.
void compare_case(const GustCase& c, const conformance::CsvTable& jsb_gust, const conformance::CsvTable& our_gust,
                  const conformance::CsvTable& jsb_calm, const conformance::CsvTable& our_calm,
                  std::ostringstream& table) {
  table << c.name << ":\n";
  // The gust.
  const scripted::Series jsb_axes[3] = {scripted::series(jsb_gust, kGustColumns[0], "JSBSim"), scripted::series(jsb_gust, kGustColumns[1], "JSBSim"),
                              scripted::series(jsb_gust, kGustColumns[2], "JSBSim")};
  const scripted::Series our_axes[3] = {scripted::series(our_gust, kGustColumns[0], "avsim-fdm"),
                              scripted::series(our_gust, kGustColumns[1], "avsim-fdm"),
                              scripted::series(our_gust, kGustColumns[2], "avsim-fdm")};
  double gust_error = 0.0, gust_peak = 0.0;
  for (double t : jsb_axes[0].t) {
    if (t < kStartS) continue;
    double peak2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double e = std::fabs(our_axes[a].at(t) - jsb_axes[a].at(t));
      REQUIRE(std::isfinite(e));
      gust_error = std::max(gust_error, e);
      peak2 += jsb_axes[a].at(t) * jsb_axes[a].at(t);
    }
    gust_peak = std::max(gust_peak, std::sqrt(peak2));
  }
  table << "  gust: JSBSim's peak " << gust_peak << " ft/s, max axis error " << gust_error << " ft/s\n";
  {
    INFO(c.name << ": JSBSim's gust peaks at " << gust_peak << " ft/s, the largest difference is " << gust_error);
    CHECK(gust_peak == Approx(c.magnitude_fps).epsilon(0.01));
    CHECK(gust_error <= 0.01 * c.magnitude_fps);
  }
  // The response.
  for (const Response& r : kResponses) {
    const scripted::Series jg = scripted::series(jsb_gust, r.property, "JSBSim", r.is_heading);
    const scripted::Series jc = scripted::series(jsb_calm, r.property, "JSBSim", r.is_heading);
    const scripted::Series og = scripted::series(our_gust, r.property, "avsim-fdm", r.is_heading);
    const scripted::Series oc = scripted::series(our_calm, r.property, "avsim-fdm", r.is_heading);
    double largest = 0.0, error = 0.0, at = 0.0;
    for (double t : jg.t) {
      if (t < kStartS) continue;
      double jr = jg.at(t) - jc.at(t), our = og.at(t) - oc.at(t);
      REQUIRE(std::isfinite(our));
      if (r.is_heading) jr = scripted::wrapped_deg(jr), our = scripted::wrapped_deg(our);
      const double e = r.is_heading ? std::fabs(scripted::wrapped_deg(our - jr)) : std::fabs(our - jr);
      largest = std::max(largest, std::fabs(jr));
      if (e > error) error = e, at = t;
    }
    const double allowed = 0.10 * largest + r.floor;
    table << "  " << std::setw(14) << std::left << r.label << " JSBSim's largest response " << std::setprecision(4)
          << largest << ", max error " << error << " at " << at << " s (allowed " << allowed << ")\n";
    INFO(c.name << " " << r.label << ": JSBSim's largest response " << largest << ", max error " << error << " at t = "
                << at << " s, allowed " << allowed);
    CHECK(error <= allowed);
  }
}

}  // namespace

TEST_CASE("a one-minus-cosine gust in the body, wind and local frames: avsim-fdm and the reference "
          "JSBSim fly the same gust and the same response",
          "[conformance][jsbsim][gust]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_gust_compare", "light_aircraft");
  root.write("aircraft/light_aircraft/gust_equator.xml", kEquatorInit);
  std::vector<std::string> properties(std::begin(kGustColumns), std::end(kGustColumns));
  for (const Response& r : kResponses) properties.emplace_back(r.property);
  auto fly = [&](const std::string& name, const std::string& text) {
    return root.fly(*jsbsim, avsim_fdm, name, text, properties, 20.0);
  };

  std::ostringstream table;
  table << "cosine gust, avsim-fdm against JSBSim " << jsbsim->string() << " (max |ours - JSBSim| over "
        << kStartS << "..30 s; responses: with the gust less without):\n";
  for (const GustCase& c : kCases) {
    const auto [jsb_gust, our_gust] = fly(std::string(c.name) + "_gust", script_text(c, true));
    const auto [jsb_calm, our_calm] = fly(std::string(c.name) + "_calm", script_text(c, false));
    compare_case(c, jsb_gust, our_gust, jsb_calm, our_calm, table);
  }
  WARN(table.str());
}

TEST_CASE("a one-minus-cosine gust that a <system> sets up and starts: avsim-fdm and the reference "
          "JSBSim fly the same gusts (started again each time one ends) and the same response",
          "[conformance][jsbsim][gust]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_system_gust_compare", "light_aircraft");
  root.write("aircraft/light_aircraft/gust_equator.xml", kEquatorInit);
  // The light aircraft with a system that writes the gust's settings every frame and its start
  // from 5 s on (a gust of 1 + 2 + 1.5 s, restarted as soon as it ends).
  std::string text;
  {
    std::ifstream in(test_paths::source_dir() / "data/aircraft/light_aircraft/light_aircraft.xml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  std::ostringstream system;
  system << "  <system name=\"gust from a system\">\n    <channel name=\"gust\">\n";
  auto output = [&system](const char* name, const char* function, const char* property) {
    system << "      <fcs_function name=\"test/" << name << "\"><function>" << function << "</function><output>"
           << property << "</output></fcs_function>\n";
  };
  output("gust-startup", "<value>1</value>", "atmosphere/cosine-gust/startup-duration-sec");
  output("gust-steady", "<value>2</value>", "atmosphere/cosine-gust/steady-duration-sec");
  output("gust-end", "<value>1.5</value>", "atmosphere/cosine-gust/end-duration-sec");
  output("gust-magnitude", "<value>20</value>", "atmosphere/cosine-gust/magnitude-ft_sec");
  output("gust-frame", "<value>2</value>", "atmosphere/cosine-gust/frame");
  output("gust-z", "<value>-1</value>", "atmosphere/cosine-gust/Z-velocity-ft_sec");
  output("gust-start", "<ge><property>simulation/sim-time-sec</property><value>5</value></ge>",
         "atmosphere/cosine-gust/start");
  system << "    </channel>\n  </system>\n";
  const std::size_t end = text.rfind("</fdm_config>");
  REQUIRE(end != std::string::npos);
  text.insert(end, system.str());
  root.add_aircraft_variant("light_aircraft", "light_aircraft_gusty", text);
  root.write("aircraft/light_aircraft_gusty/gust_equator.xml", kEquatorInit);

  std::vector<std::string> properties(std::begin(kGustColumns), std::end(kGustColumns));
  for (const Response& r : kResponses) properties.emplace_back(r.property);
  const GustCase c{"updraft_from_a_system", 2, 0.0, 0.0, -1.0, 20.0, 1.0, 2.0, 1.5};
  const GustCase calm{"calm", 2, 0.0, 0.0, -1.0, 20.0, 1.0, 2.0, 1.5};
  std::string gusty_script = script_text(calm, false);
  gusty_script.replace(gusty_script.find("aircraft=\"light_aircraft\""), 25, "aircraft=\"light_aircraft_gusty\"");
  const auto [jsb_gust, our_gust] = root.fly(*jsbsim, avsim_fdm, "system_gust", gusty_script, properties, 20.0);
  const auto [jsb_calm, our_calm] = root.fly(*jsbsim, avsim_fdm, "system_calm", script_text(calm, false), properties, 20.0);
  std::ostringstream table;
  table << "cosine gust started by a system, avsim-fdm against JSBSim:\n";
  compare_case(c, jsb_gust, our_gust, jsb_calm, our_calm, table);
  WARN(table.str());
}
