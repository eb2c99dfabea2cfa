// JSBSim's turn trim (simulation/do_simple_trim = 5), flown by avsim-fdm and by the reference
// JSBSim 2020.3 from the same files: our jet target drone at the equator (where the two programs'
// Earths agree), 10000 ft, 170 kt, heading 40 deg, banked 40 deg, trimmed at t = 0, then 30 s of
// the steady turn. JSBSim's FGTrim varies the sideslip through SetBetaRadIC, which keeps the
// airspeed vector and turns the heading, so the trimmed nose is off the initial track by the
// sideslip and the bank's share of the angle of attack (alpha 5.8 deg here); its turn rate is
// g tan(phi) / u with g the gravitation at the aircraft and u the body x velocity
// (FGTrim::updateRates). libfdm's turn trim used to keep the heading and turn at
// g0 tan(phi) / vt: the heading was 5.1 deg off JSBSim's from the first row, 5.9 at 30 s (now
// 0.06 deg).
// Asserted at 10 Hz over the 30 s: heading within 0.3 deg, altitude within 50 ft, calibrated
// airspeed within 3 kt, pitch and roll within 3 deg of JSBSim's; and the first row's heading
// within 0.2 deg of JSBSim's.
//
// Without the reference binary ($AVSIM_REFERENCE_JSBSIM, else build/reference/usr/games/JSBSim)
// the test says SKIPPED, and fails when CI=true.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "compare_run.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace scripted = conformance::scripted;

namespace {

const char* const kTurnInit =
    "<?xml version=\"1.0\"?>\n<initialize name=\"turn\" version=\"1.0\">\n"
    "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">10.0</longitude>\n"
    "  <altitude unit=\"FT\">10000.0</altitude>\n  <vt unit=\"KTS\">170.0</vt>\n"
    "  <psi unit=\"DEG\">40.0</psi>\n  <phi unit=\"DEG\">40.0</phi>\n"
    "  <gamma unit=\"DEG\">0.0</gamma>\n  <running>-1</running>\n"
    "</initialize>\n";

const char* const kScript =
    "<?xml version=\"1.0\"?>\n<runscript name=\"turn trim\">\n"
    "  <use aircraft=\"jet_target_drone\" initialize=\"turn\"/>\n"
    "  <run start=\"0.0\" end=\"30.0\" dt=\"0.00833333333\">\n"
    "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    "      <set name=\"simulation/do_simple_trim\" value=\"5\"/>\n    </event>\n"
    "  </run>\n</runscript>\n";

struct Quantity {
  const char* property;
  double tolerance;
  bool heading;
};

const Quantity kQuantities[] = {
    {"attitude/psi-deg", 0.3, true},   {"position/h-sl-ft", 50.0, false}, {"velocities/vc-kts", 3.0, false},
    {"attitude/theta-deg", 3.0, false}, {"attitude/phi-deg", 3.0, false},
};

}  // namespace

TEST_CASE("turn trim: the heading and turn of the trimmed aircraft follow the reference JSBSim's",
          "[conformance][jsbsim][trim]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_turn_trim_compare", "jet_target_drone");
  root.write("aircraft/jet_target_drone/turn.xml", kTurnInit);
  std::vector<std::string> properties;
  for (const Quantity& q : kQuantities) properties.emplace_back(q.property);
  const auto [jsb, ours] = root.fly(*jsbsim, avsim_fdm, "turn_trim", kScript, properties, 10.0);

  std::ostringstream report;
  report << "turn trim, max |avsim-fdm - JSBSim| over 30 s:";
  for (const Quantity& q : kQuantities) {
    const scripted::Series j = scripted::series(jsb, q.property, "JSBSim", q.heading);
    const scripted::Series o = scripted::series(ours, q.property, "avsim-fdm", q.heading);
    REQUIRE(j.t.size() >= 290);
    double worst = 0.0, at = 0.0;
    for (std::size_t i = 1; i < j.t.size(); ++i) {  // from the first row after the trim
      const double ov = o.at(j.t[i]);
      REQUIRE(std::isfinite(ov));
      const double d = q.heading ? std::fabs(scripted::wrapped_deg(ov - j.x[i])) : std::fabs(ov - j.x[i]);
      if (d > worst) worst = d, at = j.t[i];
    }
    report << " " << q.property << " " << worst << " (at " << at << " s)";
    INFO(q.property << " differs by " << worst << " at t = " << at << " s");
    CHECK(worst <= q.tolerance);
  }
  WARN(report.str());
  // The trimmed heading itself, and the turn happening (JSBSim's heading moves on by > 40 deg).
  const scripted::Series jp = scripted::series(jsb, "attitude/psi-deg", "JSBSim", true);
  const scripted::Series op = scripted::series(ours, "attitude/psi-deg", "avsim-fdm", true);
  CHECK(std::fabs(scripted::wrapped_deg(op.at(0.1) - jp.at(0.1))) < 0.2);
  CHECK(std::fabs(jp.at(30.0) - jp.at(0.1)) > 40.0);
}
