// Our jet target drone (data/aircraft/jet_target_drone, a 1000 lbf class turbojet in JSBSim's
// <turbine_engine> format) and turboprop UAV (data/aircraft/turboprop_uav, <turboprop_engine>)
// flown by avsim-fdm and by the reference JSBSim 2020.3 from the same files and run scripts
// (data/scripts/<aircraft>_<case>.xml): trim and hands off, throttle steps (spool-down and up),
// a climb at high power (thrust against Mach and altitude), fuel cut off and a relight with the
// starter, a start on the ground, reheat and water injection. The init files are at the equator,
// where JSBSim 2020.3's geodesy and libfdm's coincide (see jsbsim_compare_test.cpp), so what is
// compared is the flight model.
//
// Asserted per case over 1 s <= t <= 120 s (ours interpolated at JSBSim's 10 Hz times): the
// flight (airspeed within 3 % of its start value; altitude, pitch, roll and heading within 10 %
// of their excursion, floors 50 ft, 5 deg, 5 deg, 10 deg, as jsbsim_compare_test.cpp) and the
// engine (N1 or N2 within 5 % of its excursion, floor 10 %; thrust within 8 % of its
// excursion, floor 100 lbf; fuel flow within 5 %, floor 0.05 lbs/s; for the turboprop N1
// within 5 % (floor 10 %), propeller rpm within 3 % (floor 200 rpm), blade angle within 10 %
// (floor 5 deg), shaft power within 3 % (floor 20 hp), thrust within 5 % (floor 100 lbf)).
// The engine's largest differences come in the step after a scripted control change: JSBSim
// 2020.3 advances its clock before running the script, so a <set> at "t ge 10" acts one step
// (1/120 s) earlier there than in avsim-fdm (measured: the throttle step's N2 is 0.46 % apart
// for 0.1 s, a reheat's thrust 20 lbf for one step); the spool-up and -down themselves agree
// to 0.01 %. Hence the looser engine tolerances; the flight ones are jsbsim_compare_test's.
//
// Without the reference binary the test WARNs SKIPPED; with CI=true in the environment it FAILs.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "jsbsim_runner.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using conformance::Quantity;

namespace {

constexpr double kStartS = 1.0;

const std::vector<Quantity> kFlight = {
    {"airspeed", "velocities/vtrue-kts", false, 0.0, 0.03},
    {"altitude", "position/h-sl-ft", false, 50.0, 0.10},
    {"pitch", "attitude/theta-deg", false, 5.0, 0.10},
    {"roll", "attitude/phi-deg", false, 5.0, 0.10},
    {"heading", "attitude/psi-deg", true, 10.0, 0.10},
};

struct Case {
  const char* script;
  std::vector<Quantity> engine;  // engine quantities asserted besides the flight
  bool on_ground = false;        // at rest: airspeed against a 10 kt floor, not its start value
};

std::vector<Quantity> turbine_quantities() {
  return {{"N2", "propulsion/engine/n2", false, 10.0, 0.05},
          {"N1", "propulsion/engine/n1", false, 10.0, 0.05},
          {"thrust", "propulsion/engine/thrust-lbs", false, 100.0, 0.08},
          {"fuel flow", "propulsion/engine/fuel-flow-rate-pps", false, 0.05, 0.05}};
}

std::vector<Quantity> turboprop_quantities() {
  return {{"N1", "propulsion/engine/n1", false, 10.0, 0.05},
          {"propeller rpm", "propulsion/engine/propeller-rpm", false, 200.0, 0.03},
          {"blade angle", "propulsion/engine/blade-angle", false, 5.0, 0.10},
          {"power", "propulsion/engine/power-hp", false, 20.0, 0.03},
          {"thrust", "propulsion/engine/thrust-lbs", false, 100.0, 0.05}};
}

bool ci() {
  const char* v = std::getenv("CI");
  return v && std::string(v) == "true";
}

}  // namespace

TEST_CASE("avsim-fdm and the reference JSBSim fly our turbine and turboprop aircraft alike",
          "[conformance][jsbsim][turbine]") {
  const auto jsbsim = conformance::reference_jsbsim();
  if (!jsbsim) {
    if (ci()) FAIL("no reference JSBSim binary (CI=true): set AVSIM_REFERENCE_JSBSIM");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path data = test_paths::source_dir() / "data";
  const fs::path work = fs::temp_directory_path() / ("avsim_turbine_compare_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);

  const std::vector<Case> cases = {
      {"jet_target_drone_cruise", turbine_quantities()},
      {"jet_target_drone_throttle_step", turbine_quantities()},
      {"jet_target_drone_power_climb", turbine_quantities()},
      {"jet_target_drone_cutoff_relight", turbine_quantities()},
      {"jet_target_drone_starter_start", turbine_quantities(), true},
      {"jet_target_drone_reheat_injection", turbine_quantities()},
      {"turboprop_uav_cruise", turboprop_quantities()},
      {"turboprop_uav_start", turboprop_quantities()},
  };

  std::ostringstream table;
  table << "JSBSim comparison (turbine family), max |ours - JSBSim| over " << kStartS
        << "..120 s (ratio to the scale):\n";
  int failures = 0;
  for (const Case& c : cases) {
    std::vector<Quantity> all = kFlight;
    if (c.on_ground) all[0].floor = 10.0;
    all.insert(all.end(), c.engine.begin(), c.engine.end());
    std::vector<std::string> properties;
    for (const Quantity& q : all) properties.push_back(q.property);
    const conformance::Flight f = conformance::fly_both(*jsbsim, avsim_fdm, data, work, c.script, properties);
    if (!f.error.empty()) {
      FAIL_CHECK(f.error);
      ++failures;
      continue;
    }
    table << std::left << std::setw(36) << c.script;
    for (const Quantity& q : all) {
      const conformance::Series ref = f.series(q, true), ours = f.series(q, false);
      // ours must cover the reference's time span (a run that stopped early cannot agree)
      REQUIRE(!ref.t.empty());
      REQUIRE(!ours.t.empty());
      CHECK(ours.t.back() >= ref.t.back() - 0.2);
      const conformance::Metric m = conformance::compare(ref, ours, q, kStartS);
      std::ostringstream cell;
      cell << q.label << " " << std::setprecision(3) << m.error << " (" << std::fixed << std::setprecision(1)
           << 100.0 * m.ratio() << "%)" << (m.ratio() > q.tolerance ? "!" : "");
      table << " " << std::setw(26) << cell.str();
      INFO(c.script << " " << q.label << " (" << q.property << "): max error " << m.error << " at t = " << m.at_s
                    << " s is " << 100.0 * m.ratio() << " % of the scale " << m.scale << " (tolerance "
                    << 100.0 * q.tolerance << " %)");
      CHECK(m.ratio() <= q.tolerance);
      if (!(m.ratio() <= q.tolerance)) ++failures;
    }
    table << "\n";
  }
  std::cout << table.str() << std::endl;
  WARN(table.str());
  std::error_code ec;
  if (failures == 0) fs::remove_all(work, ec);
  else WARN("outputs kept in " << work.string());
}
