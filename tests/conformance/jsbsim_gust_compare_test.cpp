// JSBSim's one-minus-cosine gust (atmosphere/cosine-gust/*) flown by avsim-fdm and by the
// reference JSBSim from the same files: our light aircraft, trimmed in level flight at the
// equator (where JSBSim's geodesy coincides with WGS-84, see jsbsim_compare_test.cpp), meets a
// gust at t = 5 s, given in each of JSBSim's three frames; 30 s in all.
//
// The scripts are written by the test into a scratch JSBSim root whose engine/ and systems/ are
// links to data/, and whose aircraft/light_aircraft/ holds links to data/'s files plus an init
// file at the equator. Each case is flown twice by each program, with and without the gust; the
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

#include "csv_table.hpp"
#include "reference_jsbsim.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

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


double wrapped(double deg) { return deg - 360.0 * std::floor((deg + 180.0) / 360.0); }

const char* const kGustColumns[] = {"atmosphere/total-wind-north-fps", "atmosphere/total-wind-east-fps",
                                    "atmosphere/total-wind-down-fps"};

constexpr double kStartS = 4.0;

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

// Column whose name is `property` or ends in "/property" (JSBSim writes /fdm/jsbsim/<name>).
int find_column(const conformance::CsvTable& t, const std::string& property) {
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    const std::string& n = t.names[i];
    if (n == property || (n.size() > property.size() + 1 &&
                          n.compare(n.size() - property.size(), property.size(), property) == 0 &&
                          n[n.size() - property.size() - 1] == '/')) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// A column by time (a repeated time keeps its later row), linear between rows.
struct Series {
  std::vector<double> t, x;
  double at(double time) const {
    if (t.empty()) return NAN;
    if (time <= t.front()) return x.front();
    if (time >= t.back()) return x.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
    const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
    return x[i - 1] + f * (x[i] - x[i - 1]);
  }
};

// (a heading unwrapped: no jump of more than 180 deg between rows)
Series series(const conformance::CsvTable& table, const std::string& property, const std::string& who,
              bool is_heading = false) {
  const int c = find_column(table, property);
  if (c < 0) throw std::runtime_error(who + " output has no column " + property);
  Series s;
  for (const auto& row : table.rows) {
    double v = row[static_cast<std::size_t>(c)];
    if (is_heading && !s.x.empty()) v = s.x.back() + wrapped(v - s.x.back());
    if (!s.t.empty() && row[0] <= s.t.back()) {
      s.x.back() = v;
      continue;
    }
    s.t.push_back(row[0]);
    s.x.push_back(v);
  }
  return s;
}

}  // namespace

TEST_CASE("a one-minus-cosine gust in the body, wind and local frames: avsim-fdm and the reference "
          "JSBSim fly the same gust and the same response",
          "[conformance][jsbsim][gust]") {
  const auto jsbsim = conformance::reference_jsbsim();
  if (!jsbsim) {
    if (conformance::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path data = test_paths::source_dir() / "data";

  test_paths::ScratchDir root("avsim_gust_compare");
  for (const char* sub : {"engine", "systems"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, root.path / sub);
  }
  const fs::path aircraft = root.path / "aircraft" / "light_aircraft";
  fs::create_directories(aircraft);
  for (const auto& f : fs::directory_iterator(data / "aircraft" / "light_aircraft")) {
    if (f.is_directory()) fs::create_directory_symlink(f.path(), aircraft / f.path().filename());
    else fs::create_symlink(f.path(), aircraft / f.path().filename());
  }
  root.write("aircraft/light_aircraft/gust_equator.xml",
             "<?xml version=\"1.0\"?>\n<initialize name=\"gust_equator\" version=\"1.0\">\n"
             "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
             "  <altitude unit=\"FT\">4000.0</altitude>\n  <vt unit=\"KTS\">105.0</vt>\n"
             "  <psi unit=\"DEG\">0.0</psi>\n  <theta unit=\"DEG\">0.0</theta>\n  <phi unit=\"DEG\">0.0</phi>\n"
             "  <beta unit=\"DEG\">0.0</beta>\n  <gamma unit=\"DEG\">0.0</gamma>\n  <running>-1</running>\n"
             "</initialize>\n");
  std::vector<std::string> properties(std::begin(kGustColumns), std::end(kGustColumns));
  for (const Response& r : kResponses) properties.emplace_back(r.property);
  {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<output name=\"OUTPUT_NAME\" type=\"CSV\" rate=\"20\">\n";
    for (const std::string& p : properties) out << "  <property> " << p << " </property>\n";
    out << "</output>\n";
    root.write("directive.xml.in", out.str());
  }

  // Runs one script in both programs: {JSBSim's table, ours}.
  auto fly = [&](const std::string& name, const std::string& text) {
    const fs::path script = root.write("scripts/" + name + ".xml", text);
    std::string directive;
    {
      std::ifstream in(root.path / "directive.xml.in");
      std::stringstream ss;
      ss << in.rdbuf();
      directive = ss.str();
      directive.replace(directive.find("OUTPUT_NAME"), 11, "jsbsim_" + name + ".csv");
    }
    const fs::path directive_file = root.write("directive_" + name + ".xml", directive);
    const fs::path jsb_log = root.path / ("jsbsim_" + name + ".log");
    const std::string jsb_cmd = conformance::quoted(*jsbsim) + " --root=" + conformance::quoted(root.path) +
                                " --script=" + conformance::quoted(script) +
                                " --logdirectivefile=" + conformance::quoted(directive_file) + " > " +
                                conformance::quoted(jsb_log) + " 2>&1";
    const int jrc = conformance::run_command(jsb_cmd);
    const fs::path jsb_csv = root.path / ("jsbsim_" + name + ".csv");
    INFO(jsb_cmd);
    REQUIRE(jrc == 0);
    REQUIRE(fs::is_regular_file(jsb_csv));
    const fs::path our_csv = root.path / ("avsim_" + name + ".csv");
    std::string our_cmd = conformance::quoted(avsim_fdm) + " --root=" + conformance::quoted(root.path) +
                          " --script=" + conformance::quoted(script) + " --rate=20 --csv=" + conformance::quoted(our_csv);
    for (const std::string& p : properties) our_cmd += " --property=" + p;
    our_cmd += " > " + conformance::quoted(root.path / ("avsim_" + name + ".log")) + " 2>&1";
    INFO(our_cmd);
    REQUIRE(conformance::run_command(our_cmd) == 0);
    return std::make_pair(conformance::read_csv(jsb_csv), conformance::read_csv(our_csv));
  };

  std::ostringstream table;
  table << "cosine gust, avsim-fdm against JSBSim " << jsbsim->string() << " (max |ours - JSBSim| over "
        << kStartS << "..30 s; responses: with the gust less without):\n";
  for (const GustCase& c : kCases) {
    const auto [jsb_gust, our_gust] = fly(std::string(c.name) + "_gust", script_text(c, true));
    const auto [jsb_calm, our_calm] = fly(std::string(c.name) + "_calm", script_text(c, false));
    table << c.name << ":\n";
    // The gust.
    const Series jsb_axes[3] = {series(jsb_gust, kGustColumns[0], "JSBSim"), series(jsb_gust, kGustColumns[1], "JSBSim"),
                                series(jsb_gust, kGustColumns[2], "JSBSim")};
    const Series our_axes[3] = {series(our_gust, kGustColumns[0], "avsim-fdm"),
                                series(our_gust, kGustColumns[1], "avsim-fdm"),
                                series(our_gust, kGustColumns[2], "avsim-fdm")};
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
      const Series jg = series(jsb_gust, r.property, "JSBSim", r.is_heading);
      const Series jc = series(jsb_calm, r.property, "JSBSim", r.is_heading);
      const Series og = series(our_gust, r.property, "avsim-fdm", r.is_heading);
      const Series oc = series(our_calm, r.property, "avsim-fdm", r.is_heading);
      double largest = 0.0, error = 0.0, at = 0.0;
      for (double t : jg.t) {
        if (t < kStartS) continue;
        double jr = jg.at(t) - jc.at(t), our = og.at(t) - oc.at(t);
        REQUIRE(std::isfinite(our));
        if (r.is_heading) jr = wrapped(jr), our = wrapped(our);
        const double e = r.is_heading ? std::fabs(wrapped(our - jr)) : std::fabs(our - jr);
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
  WARN(table.str());
}
