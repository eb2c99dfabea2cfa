// JSBSim's ic/ properties written by a script, then a trim, flown by avsim-fdm and by the
// reference JSBSim 2020.3 from the same files: our jet target drone, whose init file starts it
// at 10000 ft and 250 kt true airspeed heading north at the equator. At t = 0 the script writes
// ic/h-sl-ft = 14000, ic/vc-kts = 200 and ic/psi-true-deg = 60, then trims (do_simple_trim = 1):
// JSBSim's FGTrim initialises from the changed initial conditions, so both programs must fly
// the trimmed aircraft at 14000 ft, 200 kt CAS, heading 60 deg (a second run writes ic/mach =
// 0.5 and ic/gamma-deg = 3 instead: a climb at Mach 0.5 from 10000 ft; a third ic/roc-fpm =
// 1500: a climb at 250 kt).
// Asserted over 20 s at 10 Hz: altitude within 50 ft, calibrated airspeed within 3 kt, pitch and
// roll within 3 deg, heading within 10 deg of JSBSim's (the corpus tolerances), and the start
// point itself: the first trimmed row within 5 ft (the climb moves 2.8 ft in 0.1 s), 0.5 kt and 0.5 deg of the conditions written.
//
// Without the reference binary ($AVSIM_REFERENCE_JSBSIM, else build/reference/usr/games/JSBSim)
// the test says SKIPPED, and fails when CI=true.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "compare_run.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace scripted = conformance::scripted;

namespace {

std::string script_text(const std::string& sets) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<runscript name=\"ic properties\">\n"
    << "  <use aircraft=\"jet_target_drone\" initialize=\"cruise\"/>\n"
    << "  <run start=\"0.0\" end=\"20.0\" dt=\"0.00833333333\">\n"
    << "    <event name=\"New initial conditions\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    << sets << "    </event>\n"
    << "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    << "      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n    </event>\n"
    << "  </run>\n</runscript>\n";
  return s.str();
}

struct Quantity {
  const char* property;
  double tolerance;
  bool heading;
};

const Quantity kQuantities[] = {
    {"position/h-sl-ft", 50.0, false}, {"velocities/vc-kts", 3.0, false}, {"attitude/theta-deg", 3.0, false},
    {"attitude/phi-deg", 3.0, false},  {"attitude/psi-deg", 10.0, true},
};

}  // namespace

TEST_CASE("ic/ properties written by a script move the trimmed start point as in the reference JSBSim",
          "[conformance][jsbsim][ic]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_ic_properties_compare", "jet_target_drone");
  std::vector<std::string> properties;
  for (const Quantity& q : kQuantities) properties.emplace_back(q.property);
  properties.emplace_back("velocities/mach");

  struct Case {
    const char* name;
    std::string sets;
    double altitude_ft, heading_deg;  // the start point written (NaN: not checked)
    double vc_kts, mach;
  };
  const double nan = std::nan("");
  const Case cases[] = {
      {"ic_alt_cas_heading",
       "      <set name=\"ic/h-sl-ft\" value=\"14000\"/>\n      <set name=\"ic/vc-kts\" value=\"200\"/>\n"
       "      <set name=\"ic/psi-true-deg\" value=\"60\"/>\n",
       14000.0, 60.0, 200.0, nan},
      {"ic_mach_gamma",
       "      <set name=\"ic/mach\" value=\"0.5\"/>\n      <set name=\"ic/gamma-deg\" value=\"3\"/>\n",
       10000.0, 0.0, nan, 0.5},
      {"ic_roc", "      <set name=\"ic/roc-fpm\" value=\"1500\"/>\n", 10000.0, 0.0, nan, nan},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      const auto [jsb, ours] = root.fly(*jsbsim, avsim_fdm, c.name, script_text(c.sets), properties, 10.0);
      std::ostringstream report;
      report << c.name << ", max |avsim-fdm - JSBSim| over 20 s:";
      for (const Quantity& q : kQuantities) {
        const scripted::Series j = scripted::series(jsb, q.property, "JSBSim", q.heading);
        const scripted::Series o = scripted::series(ours, q.property, "avsim-fdm", q.heading);
        REQUIRE(j.t.size() >= 150);
        double worst = 0.0, at = 0.0;
        for (std::size_t i = 0; i < j.t.size(); ++i) {
          const double ov = o.at(j.t[i]);
          REQUIRE(std::isfinite(ov));
          const double d = q.heading ? std::fabs(scripted::wrapped_deg(ov - j.x[i])) : std::fabs(ov - j.x[i]);
          if (d > worst) worst = d, at = j.t[i];
        }
        report << " " << q.property << " " << worst << " (at " << at << " s)";
        INFO(c.name << ": " << q.property << " differs by " << worst << " at t = " << at << " s");
        CHECK(worst <= q.tolerance);
      }
      WARN(report.str());
      // The trimmed start (the row at 0.1 s: both programs write the t = 0 row before the trim)
      // is the point the ic/ writes asked for, in both programs.
      for (const auto* table : {&jsb, &ours}) {
        const char* who = table == &jsb ? "JSBSim" : "avsim-fdm";
        const double t = 0.1;
        INFO(who << " at t = " << t << " s");
        CHECK(scripted::series(*table, "position/h-sl-ft", who).at(t) == Approx(c.altitude_ft).margin(5.0));
        CHECK(std::fabs(scripted::wrapped_deg(scripted::series(*table, "attitude/psi-deg", who, true).at(t) -
                                              c.heading_deg)) < 0.5);
        if (!std::isnan(c.vc_kts)) {
          CHECK(scripted::series(*table, "velocities/vc-kts", who).at(t) == Approx(c.vc_kts).margin(0.5));
        }
        if (!std::isnan(c.mach)) {
          CHECK(scripted::series(*table, "velocities/mach", who).at(t) == Approx(c.mach).margin(0.002));
        }
      }
    }
  }
}
