// Script and init-file forms of JSBSim's, flown by avsim-fdm and by the reference JSBSim 2020.3
// from the same files written here (our tactical UAV, at the equator, where the two programs'
// geodesy agrees: see jsbsim_compare_test.cpp):
//   - an init file with <hwind> and <xwind> (and <alpha> without <gamma>): the initial wind,
//     airspeed and sideslip, then a trimmed flight;
//   - <set> actions and types written in lower case (ramp, exp, step; delta, value) and a ramp
//     without tc (JSBSim's 1 s);
//   - simulation/reset in a script (value 1: JSBSim goes on in a new output file, <name>_0.csv;
//     with value 0 the 2020.3 binary fails to reopen its file and logs nothing more), a
//     persistent script property counting the resets, the trim event re-armed by the reset.
// Each run is split at the resets (the time column going back), and each flight compared over
// its first 20 s: airspeed within 3 % of the start value, altitude within 10 % of max(its
// excursion, 50 ft), pitch and roll within 10 % of max(excursion, 5 deg), heading within 10 % of
// max(excursion, 10 deg), as the main comparison asserts.
//
// Without the reference binary ($AVSIM_REFERENCE_JSBSIM, else build/reference/usr/games/JSBSim)
// the test says SKIPPED, and fails when CI=true.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> reference_binary() {
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM"); env && *env && fs::is_regular_file(env)) {
    return fs::path(env);
  }
  for (const fs::path& p : {test_paths::source_dir() / "build/reference/usr/games/JSBSim",
                            test_paths::binary_dir() / "reference/usr/games/JSBSim"}) {
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

struct Quantity {
  const char* label;
  const char* property;
  bool heading;
  double floor;      // 0: relative to the start value
  double tolerance;  // of the scale
};

const Quantity kQuantities[] = {
    {"airspeed", "velocities/vtrue-kts", false, 0.0, 0.03},   {"altitude", "position/h-sl-ft", false, 50.0, 0.10},
    {"pitch", "attitude/theta-deg", false, 5.0, 0.10},        {"roll", "attitude/phi-deg", false, 5.0, 0.10},
    {"heading", "attitude/psi-deg", true, 10.0, 0.10},
};
// Extra columns read at t = 0 (the initial conditions themselves).
const char* const kInitialColumns[] = {"atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "aero/beta-deg",
                                       "test/resets"};

int column_of(const conformance::CsvTable& t, const std::string& property) {
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    const std::string& n = t.names[i];
    if (n == property) return static_cast<int>(i);
    if (n.size() > property.size() && n.compare(n.size() - property.size(), property.size(), property) == 0 &&
        n[n.size() - property.size() - 1] == '/') {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// One flight: rows from a time-0 start up to the next time the clock goes back.
struct Flight {
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
};

std::vector<Flight> flights(const conformance::CsvTable& table) {
  std::vector<Flight> out;
  for (const auto& row : table.rows) {
    if (out.empty() || (!out.back().t.empty() && row[0] < out.back().t.back() - 1e-9)) out.emplace_back();
    Flight& f = out.back();
    if (!f.t.empty() && row[0] <= f.t.back()) {  // a repeated time: keep the later row
      f.rows.back() = row;
      continue;
    }
    f.t.push_back(row[0]);
    f.rows.push_back(row);
  }
  return out;
}

double at(const Flight& f, int column, double time, bool heading) {
  auto value = [&](std::size_t i) { return f.rows[i][static_cast<std::size_t>(column)]; };
  if (time <= f.t.front()) return value(0);
  if (time >= f.t.back()) return value(f.t.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(f.t.begin(), f.t.end(), time) - f.t.begin());
  double a = value(i - 1), b = value(i);
  if (heading) b = a + std::remainder(b - a, 360.0);
  return a + (time - f.t[i - 1]) / (f.t[i] - f.t[i - 1]) * (b - a);
}

struct Case {
  std::string name;
  std::string init_file;  // the init file's text (aircraft folder, name "<case>_init")
  std::string events;     // the <run> body
  double end_s;
  int flights;            // expected number of flights (1 + resets)
  bool compare_flight = true;  // false: only the initial conditions at t = 0 are compared
};

}  // namespace

TEST_CASE("script forms: hwind/xwind, lower-case actions, reset fly as in JSBSim", "[conformance][jsbsim]") {
  const std::optional<fs::path> jsbsim = reference_binary();
  if (!jsbsim) {
    if (in_ci()) FAIL("CI=true and no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  REQUIRE(fs::is_regular_file(avsim_fdm));
  const fs::path data = test_paths::source_dir() / "data";
  const fs::path root = fs::temp_directory_path() / ("avsim_script_forms_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "aircraft/tactical_uav");
  for (const char* sub : {"engine", "systems"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, root / sub);
  }
  for (const auto& f : fs::directory_iterator(data / "aircraft/tactical_uav")) {
    fs::create_symlink(f.path(), root / "aircraft/tactical_uav" / f.path().filename());
  }

  const std::string cruise_head =
      "<?xml version=\"1.0\"?>\n<initialize name=\"forms\" version=\"1.0\">\n"
      "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
      "  <altitude unit=\"FT\">3280.8</altitude>\n  <vt unit=\"KTS\">80.99</vt>\n  <running>-1</running>\n";
  // Every script declares the counter the reset case uses (so that both programs log it).
  const std::string trim_event =
      "    <property value=\"0\" persistent=\"true\">test/resets</property>\n"
      "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
      "      <set name=\"fcs/mixture-cmd-norm\" value=\"1\"/>\n      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n"
      "    </event>\n";
  const std::vector<Case> cases = {
      // Head and cross wind: the initial conditions only. Trimmed, the two differ by their trims
      // (JSBSim's full trim in a cross wind keeps the nose on the ground track with sideslip and
      // bank, its longitudinal trim keeps the sideslip, ours trims the sideslip out; listed in
      // docs/jsbsim-compatibility.md), and untrimmed flights differ from the first second by the
      // engine's start-up, so the flight is not compared.
      {"forms_head_cross_wind",
       cruise_head + "  <psi unit=\"DEG\">30.0</psi>\n  <alpha unit=\"DEG\">2.0</alpha>\n"
                     "  <hwind unit=\"KTS\">10</hwind>\n  <xwind unit=\"KTS\">5</xwind>\n</initialize>\n",
       "    <property value=\"0\" persistent=\"true\">test/resets</property>\n"
       "    <event name=\"mixture\"><condition>simulation/sim-time-sec ge 0.0</condition>\n"
       "      <set name=\"fcs/mixture-cmd-norm\" value=\"1\"/></event>\n",
       0.2, 1, false},
      // A head wind alone, trimmed, 20 s.
      {"forms_head_wind_trimmed",
       cruise_head + "  <psi unit=\"DEG\">300.0</psi>\n  <gamma unit=\"DEG\">0.0</gamma>\n"
                     "  <hwind unit=\"KTS\">15</hwind>\n</initialize>\n",
       trim_event, 20.0, 1},
      {"forms_lower_case_actions",
       cruise_head + "  <psi unit=\"DEG\">0.0</psi>\n  <gamma unit=\"DEG\">0.0</gamma>\n</initialize>\n",
       trim_event +
           "    <event name=\"ramp delta\">\n      <condition>simulation/sim-time-sec ge 3.0</condition>\n"
           "      <set name=\"fcs/elevator-cmd-norm\" value=\"-0.05\" type=\"delta\" action=\"ramp\" tc=\"1.0\"/>\n"
           "    </event>\n"
           "    <event name=\"exp delta\">\n      <condition>simulation/sim-time-sec ge 8.0</condition>\n"
           "      <set name=\"fcs/elevator-cmd-norm\" value=\"0.05\" type=\"Delta\" action=\"exp\" tc=\"0.5\"/>\n"
           "    </event>\n"
           "    <event name=\"aileron ramp without tc, value type\">\n"
           "      <condition>simulation/sim-time-sec ge 12.0</condition>\n"
           "      <set name=\"fcs/aileron-cmd-norm\" value=\"0.08\" type=\"value\" action=\"ramp\"/>\n    </event>\n"
           "    <event name=\"aileron back, step\">\n      <condition>simulation/sim-time-sec ge 14.0</condition>\n"
           "      <set name=\"fcs/aileron-cmd-norm\" value=\"-0.08\" type=\"delta\" action=\"step\"/>\n    </event>\n",
       20.0, 1},
      {"forms_reset",
       cruise_head + "  <psi unit=\"DEG\">45.0</psi>\n  <gamma unit=\"DEG\">0.0</gamma>\n</initialize>\n",
       trim_event +
           "    <event name=\"aileron\">\n      <condition>simulation/sim-time-sec ge 2.0</condition>\n"
           "      <set name=\"fcs/aileron-cmd-norm\" value=\"0.1\" action=\"FG_RAMP\" tc=\"0.5\"/>\n    </event>\n"
           "    <event name=\"reset\">\n      <condition logic=\"AND\">\n        simulation/sim-time-sec ge 6.0\n"
           "        test/resets lt 1\n      </condition>\n"
           "      <set name=\"simulation/reset\" value=\"1\"/>\n"
           "      <set name=\"test/resets\" value=\"1\" type=\"FG_DELTA\"/>\n    </event>\n",
       20.0, 2},
  };

  for (const Case& c : cases) {
    INFO("case " << c.name);
    write(root / "aircraft/tactical_uav" / (c.name + "_init.xml"), c.init_file);
    const fs::path script = root / "scripts" / (c.name + ".xml");
    std::ostringstream end;
    end << c.end_s;
    write(script, "<?xml version=\"1.0\"?>\n<runscript name=\"" + c.name + "\">\n  <use aircraft=\"tactical_uav\" initialize=\"" +
                      c.name + "_init\"/>\n  <run start=\"0\" end=\"" + end.str() + "\" dt=\"0.00833333333\">\n" + c.events +
                      "  </run>\n</runscript>\n");
    const fs::path directive = root / (c.name + "_output.xml");
    {
      std::ofstream out(directive);
      out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << c.name << ".csv\" type=\"CSV\" rate=\"10\">\n";
      for (const Quantity& q : kQuantities) out << "  <property> " << q.property << " </property>\n";
      for (const char* p : kInitialColumns) out << "  <property> " << p << " </property>\n";
      out << "</output>\n";
    }
    const fs::path jsb_csv = root / ("jsbsim_" + c.name + ".csv");
    const std::string jsb_cmd = "cd " + quoted(root) + " && " + quoted(*jsbsim) + " --root=" + quoted(root) +
                                " --script=scripts/" + c.name + ".xml --logdirectivefile=" + quoted(directive) + " > " +
                                quoted(root / (c.name + "_jsbsim.log")) + " 2>&1";
    const int jrc = conformance::run_command(jsb_cmd);
    REQUIRE(jrc == 0);
    REQUIRE(fs::is_regular_file(jsb_csv));
    // avsim-fdm from another folder, the script named relative to --root as a JSBSim user does.
    const fs::path our_csv = root / ("avsim_" + c.name + ".csv");
    std::string our_cmd = "cd / && " + quoted(avsim_fdm) + " --root=" + quoted(root) + " --script=scripts/" + c.name +
                          ".xml --rate=10 --csv=" + quoted(our_csv);
    for (const Quantity& q : kQuantities) our_cmd += std::string(" --column=") + q.property;
    for (const char* p : kInitialColumns) our_cmd += std::string(" --column=") + p;
    our_cmd += " > " + quoted(root / (c.name + "_avsim.log")) + " 2>&1";
    REQUIRE(conformance::run_command(our_cmd) == 0);

    const conformance::CsvTable ref = conformance::read_csv(jsb_csv);
    const conformance::CsvTable ours = conformance::read_csv(our_csv);
    std::vector<Flight> ref_flights = flights(ref);
    const std::vector<Flight> our_flights = flights(ours);
    // JSBSim's flights after each reset, each in a file of its own (same columns).
    for (int n = 0;; ++n) {
      const fs::path next = root / ("jsbsim_" + c.name + "_" + std::to_string(n) + ".csv");
      if (!fs::is_regular_file(next)) break;
      for (Flight& f : flights(conformance::read_csv(next))) ref_flights.push_back(std::move(f));
    }
    REQUIRE(ref_flights.size() == static_cast<std::size_t>(c.flights));
    REQUIRE(our_flights.size() == ref_flights.size());

    // The initial conditions themselves, at t = 0 of the first flight: the wind, the sideslip.
    for (const char* p : {"atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "aero/beta-deg",
                          "velocities/vtrue-kts", "attitude/theta-deg"}) {
      const int rc = column_of(ref, p), oc = column_of(ours, p);
      REQUIRE(rc >= 0);
      REQUIRE(oc >= 0);
      const double r = ref_flights[0].rows[0][static_cast<std::size_t>(rc)];
      const double o = our_flights[0].rows[0][static_cast<std::size_t>(oc)];
      INFO(p << " at t = 0: JSBSim " << r << ", avsim-fdm " << o);
      REQUIRE(std::isfinite(o));
      CHECK(std::fabs(o - r) <= 1e-3 * std::max(1.0, std::fabs(r)));
    }
    // The persistent counter: 1 at the end of the last flight in both.
    {
      const int rc = column_of(ref, "test/resets"), oc = column_of(ours, "test/resets");
      REQUIRE(rc >= 0);
      REQUIRE(oc >= 0);
      CHECK(our_flights.back().rows.back()[static_cast<std::size_t>(oc)] ==
            ref_flights.back().rows.back()[static_cast<std::size_t>(rc)]);
    }

    for (std::size_t k = 0; c.compare_flight && k < ref_flights.size(); ++k) {
      const Flight& rf = ref_flights[k];
      const Flight& of = our_flights[k];
      const double until = std::min({20.0, rf.t.back(), of.t.back()});
      for (const Quantity& q : kQuantities) {
        const int rc = column_of(ref, q.property), oc = column_of(ours, q.property);
        REQUIRE(rc >= 0);
        REQUIRE(oc >= 0);
        const double r0 = at(rf, rc, 1.0, q.heading);
        double excursion = 0.0, error = 0.0, error_at = 0.0;
        for (std::size_t i = 0; i < rf.t.size() && rf.t[i] <= until; ++i) {
          if (rf.t[i] < 1.0) continue;
          const double r = at(rf, rc, rf.t[i], q.heading), o = at(of, oc, rf.t[i], q.heading);
          excursion = std::max(excursion, std::fabs(q.heading ? std::remainder(r - r0, 360.0) : r - r0));
          const double e = std::fabs(q.heading ? std::remainder(o - r, 360.0) : o - r);
          if (!std::isfinite(o)) error = INFINITY;
          if (e > error) error = e, error_at = rf.t[i];
        }
        const double scale = q.floor > 0 ? std::max(excursion, q.floor) : std::fabs(r0);
        INFO("flight " << k + 1 << " " << q.label << ": max error " << error << " at t = " << error_at << " s, "
                       << 100.0 * error / scale << " % of " << scale << " (tolerance " << 100.0 * q.tolerance << " %)");
        CHECK(error <= q.tolerance * scale);
        WARN(c.name << " flight " << k + 1 << " " << q.label << ": max |avsim - JSBSim| " << error << " ("
                    << 100.0 * error / scale << " % of " << scale << ")");
      }
    }
  }
  std::error_code ec;
  fs::remove_all(root, ec);
}
