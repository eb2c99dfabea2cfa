// JSBSim's temperature and pressure inputs (atmosphere/delta-T, atmosphere/SL-graded-delta-T,
// atmosphere/P-sl-psf, FGStandardAtmosphere) written by a script, flown by avsim-fdm and the
// reference JSBSim from the same files: our light aircraft trimmed at 4000 ft at the equator;
// delta-T = 27 R at 2 s, SL-graded-delta-T = -18 R at 12 s, P-sl-psf = 2050 psf at 22 s; 32 s.
//
// Asserted at the 20 Hz output times from 1 s on, but for 0.1 s after each input (see
// just_changed()); the two programs' altitudes differ by a few feet, which the tolerances allow
// for:
//  - the air at the aircraft: T-R within 0.01 R, P-psf, rho-slugs_ft3 within 2e-5 of JSBSim's
//    (relative; libfdm's standard sea-level pressure is 101325 Pa = 2116.2166 psf, JSBSim's
//    2116.228 psf, 5.4e-6 more, until the script writes it), theta, delta, sigma within 5e-6;
//    pressure-altitude and density-altitude within 1 ft; T-sl-R within 1e-9 R;
//  - what the properties read back: delta-T the offset written, SL-graded-delta-T JSBSim's
//    gradient (the delta over 298556.4304 ft), P-sl-psf the pressure written;
//  - the response (with the inputs less without): airspeed within 0.05 kt, altitude within 1 ft
//    (measured: 0.005 kt of 3.7, 0.05 ft of 53).
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "compare_run.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace scripted = conformance::scripted;

namespace {

const char* const kEquatorInit =
    "<?xml version=\"1.0\"?>\n<initialize name=\"atmosphere_equator\" version=\"1.0\">\n"
    "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
    "  <altitude unit=\"FT\">4000.0</altitude>\n  <vt unit=\"KTS\">105.0</vt>\n"
    "  <psi unit=\"DEG\">0.0</psi>\n  <theta unit=\"DEG\">0.0</theta>\n  <phi unit=\"DEG\">0.0</phi>\n"
    "  <beta unit=\"DEG\">0.0</beta>\n  <gamma unit=\"DEG\">0.0</gamma>\n  <running>-1</running>\n"
    "</initialize>\n";

std::string script_text(bool with_inputs) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<runscript name=\"atmosphere inputs\">\n"
    << "  <use aircraft=\"light_aircraft\" initialize=\"atmosphere_equator\"/>\n"
    << "  <run start=\"0.0\" end=\"32.0\" dt=\"0.00833333333\">\n"
    << "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    << "      <set name=\"fcs/mixture-cmd-norm\" value=\"1\"/>\n"
    << "      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n    </event>\n";
  if (with_inputs) {
    s << "    <event name=\"Warm day\">\n      <condition>simulation/sim-time-sec ge 2.0</condition>\n"
      << "      <set name=\"atmosphere/delta-T\" value=\"27\"/>\n    </event>\n"
      << "    <event name=\"Graded\">\n      <condition>simulation/sim-time-sec ge 12.0</condition>\n"
      << "      <set name=\"atmosphere/SL-graded-delta-T\" value=\"-18\"/>\n    </event>\n"
      << "    <event name=\"Low pressure\">\n      <condition>simulation/sim-time-sec ge 22.0</condition>\n"
      << "      <set name=\"atmosphere/P-sl-psf\" value=\"2050\"/>\n    </event>\n";
  }
  s << "  </run>\n</runscript>\n";
  return s.str();
}

struct Check {
  const char* property;
  double tolerance;
  bool relative;
};

const Check kChecks[] = {
    {"atmosphere/T-R", 0.01, false},
    {"atmosphere/P-psf", 2e-5, true},
    {"atmosphere/rho-slugs_ft3", 2e-5, true},
    {"atmosphere/T-sl-R", 1e-9, false},
    {"atmosphere/theta", 5e-6, false},
    {"atmosphere/delta", 5e-6, false},
    {"atmosphere/sigma", 5e-6, false},
    {"atmosphere/pressure-altitude", 1.0, false},
    {"atmosphere/density-altitude", 1.0, false},
    {"atmosphere/delta-T", 1e-12, false},
    {"atmosphere/SL-graded-delta-T", 1e-15, false},
};

// Within 0.1 s after an input's step (2, 12, 22 s): the two programs' output rows fall on
// different frames there (avsim-fdm's a frame later after the first events), so a value that
// steps is interpolated across the step in one of them.
bool just_changed(double t) {
  for (double e : {2.0, 12.0, 22.0}) {
    if (t >= e && t < e + 0.1) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("atmosphere/delta-T, SL-graded-delta-T and P-sl-psf written by a script: avsim-fdm's air "
          "and flight agree with the reference JSBSim's",
          "[conformance][jsbsim][atmosphere]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_atmosphere_compare", "light_aircraft");
  root.write("aircraft/light_aircraft/atmosphere_equator.xml", kEquatorInit);
  std::vector<std::string> properties = {"velocities/vtrue-kts", "position/h-sl-ft", "atmosphere/P-sl-psf"};
  for (const Check& c : kChecks) properties.emplace_back(c.property);
  const auto [jsb, ours] = root.fly(*jsbsim, avsim_fdm, "atmosphere_inputs", script_text(true), properties, 20.0);
  const auto [jsb_calm, ours_calm] = root.fly(*jsbsim, avsim_fdm, "atmosphere_calm", script_text(false), properties, 20.0);

  std::ostringstream report;
  report << std::setprecision(6) << "atmosphere inputs, avsim-fdm against JSBSim (max |ours - JSBSim| from 1 s):\n";
  for (const Check& c : kChecks) {
    const scripted::Series j = scripted::series(jsb, c.property, "JSBSim");
    const scripted::Series o = scripted::series(ours, c.property, "avsim-fdm");
    double worst = 0.0, at = 0.0;
    for (std::size_t i = 0; i < j.t.size(); ++i) {
      if (j.t[i] < 1.0 || just_changed(j.t[i])) continue;
      const double ov = o.at(j.t[i]);
      REQUIRE(std::isfinite(ov));
      const double e = std::fabs(ov - j.x[i]) / (c.relative ? std::fabs(j.x[i]) : 1.0);
      if (e > worst) worst = e, at = j.t[i];
    }
    report << "  " << c.property << ": " << worst << (c.relative ? " (relative)" : "") << " at " << at << " s\n";
    INFO(c.property << ": max difference " << worst << (c.relative ? " (relative)" : "") << " at t = " << at
                    << " s, tolerance " << c.tolerance);
    CHECK(worst <= c.tolerance);
  }
  // What the inputs read back, at the end.
  const scripted::Series psl = scripted::series(ours, "atmosphere/P-sl-psf", "avsim-fdm");
  CHECK(psl.x.back() == Approx(2050.0).epsilon(1e-12));
  CHECK(scripted::series(ours, "atmosphere/delta-T", "avsim-fdm").x.back() == Approx(27.0).epsilon(1e-12));
  CHECK(scripted::series(ours, "atmosphere/SL-graded-delta-T", "avsim-fdm").x.back() ==
        Approx(-18.0 / 298556.4304).epsilon(1e-12));
  // The flight's response to the inputs.
  for (const auto& [property, tolerance] : {std::pair<const char*, double>{"velocities/vtrue-kts", 0.05},
                                            std::pair<const char*, double>{"position/h-sl-ft", 1.0}}) {
    const scripted::Series jg = scripted::series(jsb, property, "JSBSim"), jc = scripted::series(jsb_calm, property, "JSBSim");
    const scripted::Series og = scripted::series(ours, property, "avsim-fdm"),
                              oc = scripted::series(ours_calm, property, "avsim-fdm");
    double worst = 0.0, largest = 0.0, at = 0.0;
    for (double t : jg.t) {
      if (t < 1.0) continue;
      const double jr = jg.at(t) - jc.at(t), our = og.at(t) - oc.at(t);
      REQUIRE(std::isfinite(our));
      largest = std::max(largest, std::fabs(jr));
      if (std::fabs(our - jr) > worst) worst = std::fabs(our - jr), at = t;
    }
    report << "  response of " << property << ": JSBSim's largest " << largest << ", max difference " << worst
           << " at " << at << " s\n";
    INFO(property << " response: JSBSim's largest " << largest << ", max difference " << worst << " at t = " << at);
    CHECK(largest > 5.0 * tolerance);  // the inputs do move the aircraft
    CHECK(worst <= tolerance);
  }
  WARN(report.str());
}
