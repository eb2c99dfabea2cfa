// Propulsion cases flown by avsim-fdm and by the reference JSBSim 2020.3 from the same files, the
// sibling of jsbsim_compare_test.cpp (the same way of running both programs: JSBSim on a
// temporary root of links, logging through --logdirectivefile; avsim-fdm with --csv):
//  - target_rocket_boost: our solid-motor target (tests/data/propulsion_compare), boost and coast;
//  - target_rocket_running: the same motor lit by the initial condition's <running>;
//  - liquid_rocket_throttle: the same airframe with a liquid engine and an OXIDIZER tank: full and
//    part throttle, flame-out below <minthrottle>, relight, burn-out on the fuel's unusable volume;
//  - light_aircraft_engine_off_glide: data/aircraft/light_aircraft released with its engine off,
//    the propeller at rest (JSBSim's stays at rest: no windmilling, no yaw from it);
//  - light_aircraft_airstart: the same, then magnetos and starter: the engine fires in flight;
//  - light_aircraft_engine_cut: released with its engine running, magnetos off at 3 s;
//  - light_aircraft_fuel_starvation: the same aircraft left with 2 lbs per tank of which 0.25 gal
//    is unusable (unusable-volume-gal set by the script): the engine starves, then it glides.
// Asserted over 1 s ... end (ours interpolated at JSBSim's 10 Hz times): altitude within 50 ft,
// true airspeed within 3 kt, pitch and roll within 3 deg, heading within 10 deg (the issue's
// goal), and per case the propulsion figures named below.
// Without the reference binary the test WARNs and skips; with CI=true it fails instead.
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
#include "jsbsim_reference.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

// Column `property` of a table (JSBSim writes /fdm/jsbsim/<name>), as (time, value) pairs.
struct Series {
  std::vector<double> t, x;
  double at(double time) const {
    if (time <= t.front()) return x.front();
    if (time >= t.back()) return x.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
    const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
    return x[i - 1] + f * (x[i] - x[i - 1]);
  }
};

Series column(const conformance::CsvTable& table, const std::string& property, bool heading) {
  int c = -1;
  for (std::size_t i = 0; i < table.names.size(); ++i) {
    const std::string& n = table.names[i];
    if (n == property || (n.size() > property.size() &&
                          n.compare(n.size() - property.size(), property.size(), property) == 0 &&
                          n[n.size() - property.size() - 1] == '/')) {
      c = static_cast<int>(i);
    }
  }
  if (c < 0) throw std::runtime_error("no column " + property);
  Series s;
  double offset = 0.0;
  for (const auto& row : table.rows) {
    double v = row[static_cast<std::size_t>(c)];
    if (heading && !s.x.empty()) {
      v += offset;
      if (v - s.x.back() > 180.0) offset -= 360.0, v -= 360.0;
      else if (v - s.x.back() < -180.0) offset += 360.0, v += 360.0;
    }
    if (!s.t.empty() && row[0] <= s.t.back()) {  // a repeated time (trim row): the later one
      s.x.back() = v;
      continue;
    }
    s.t.push_back(row[0]);
    s.x.push_back(v);
  }
  return s;
}

struct Check {
  const char* property;
  double tolerance;  // max |ours - JSBSim| over 1 s ... end, the property's unit
  bool heading = false;
};

const Check kFlight[] = {{"position/h-sl-ft", 50.0},        {"velocities/vtrue-kts", 3.0},
                         {"attitude/theta-deg", 3.0},       {"attitude/phi-deg", 3.0},
                         {"attitude/psi-deg", 10.0, true}};

struct Case {
  const char* script;
  std::vector<Check> propulsion;  // beyond kFlight
};

}  // namespace

TEST_CASE("avsim-fdm and the reference JSBSim agree on rockets, an engine-off glide and fuel "
          "starvation on unusable fuel",
          "[conformance][jsbsim][propulsion]") {
  const std::optional<fs::path> jsbsim = conformance::reference_jsbsim();
  if (!jsbsim) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL("no reference JSBSim binary under CI (scripts/install-deps fetches it)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path src = test_paths::source_dir();
  const fs::path ours = src / "tests/data/propulsion_compare";

  // The root both programs read: our rocket aircraft, data/'s light aircraft with our two
  // initial conditions beside its files, every engine file of data/ and of ours, our scripts.
  const fs::path root = fs::temp_directory_path() / ("avsim_propulsion_compare_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "aircraft/light_aircraft");
  fs::create_directories(root / "engine");
  for (const char* a : {"target_rocket", "liquid_rocket"}) fs::create_directory_symlink(ours / "aircraft" / a, root / "aircraft" / a);
  for (const fs::path& dir : {src / "data/aircraft/light_aircraft", ours / "light_aircraft_inits"}) {
    for (const auto& f : fs::directory_iterator(dir)) fs::create_symlink(f.path(), root / "aircraft/light_aircraft" / f.path().filename());
  }
  for (const fs::path& dir : {src / "data/engine", ours / "engine"}) {
    for (const auto& f : fs::directory_iterator(dir)) fs::create_symlink(f.path(), root / "engine" / f.path().filename());
  }
  fs::create_directory_symlink(ours / "scripts", root / "scripts");

  const std::vector<Case> cases = {
      {"target_rocket_boost",
       {{"propulsion/engine/total-impulse", 40.0},  // of 3834 lbf*s (one step of boost: 7.5)
        {"propulsion/engine/vacuum-thrust_lbs", 25.0},
        {"propulsion/tank/contents-lbs", 0.1}}},
      // lit by the init file's <running>: JSBSim's steady-state search ignites it
      {"target_rocket_running",
       {{"propulsion/engine/total-impulse", 40.0},
        {"propulsion/engine/vacuum-thrust_lbs", 25.0},
        {"propulsion/tank/contents-lbs", 0.1}}},
      {"liquid_rocket_throttle",
       {{"propulsion/engine/total-impulse", 40.0},
        {"propulsion/engine/oxi-flow-rate-pps", 0.02},
        {"propulsion/tank/contents-lbs", 0.02},     // RP-1 down to its 0.02 gal unusable: 0.1346
        {"propulsion/tank[1]/contents-lbs", 0.05}}},
      {"light_aircraft_engine_off_glide", {{"propulsion/engine/propeller-rpm", 1.0}}},
      // the same, then magnetos and starter at 5 s: the engine fires and runs up (the script's
      // event fires a step later in avsim-fdm: some 20 rpm apart while it spins up)
      {"light_aircraft_airstart", {{"propulsion/engine/propeller-rpm", 60.0}}},
      // released with its engine running (JSBSim settles it at full throttle), cut at 3 s: the
      // turning propeller windmills on
      {"light_aircraft_engine_cut", {{"propulsion/engine/propeller-rpm", 40.0}}},
      {"light_aircraft_fuel_starvation",
       {{"propulsion/tank/contents-lbs", 0.01},     // stops at 0.25 gal * 6.6 lbs/gal
        {"propulsion/engine/fuel-flow-rate-pps", 0.003}}},
  };

  int failures = 0;
  for (const Case& c : cases) {
    std::vector<Check> checks(std::begin(kFlight), std::end(kFlight));
    checks.insert(checks.end(), c.propulsion.begin(), c.propulsion.end());
    const std::string name = c.script;
    const fs::path directive = root / ("output_" + name + ".xml");
    {
      std::ofstream out(directive);
      out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << name << ".csv\" type=\"CSV\" rate=\"10\">\n";
      for (const Check& k : checks) out << "  <property> " << k.property << " </property>\n";
      out << "</output>\n";
    }
    const fs::path jsb_csv = root / ("jsbsim_" + name + ".csv");
    const std::string jsb_cmd = conformance::quoted(*jsbsim) + " --root=" + conformance::quoted(root) + " --script=" +
                                conformance::quoted(root / "scripts" / (name + ".xml")) + " --logdirectivefile=" +
                                conformance::quoted(directive) + " > " + conformance::quoted(root / ("jsbsim_" + name + ".log")) + " 2>&1";
    const int jrc = conformance::run_command(jsb_cmd);
    if (jrc != 0 || !fs::is_regular_file(jsb_csv)) {
      FAIL_CHECK(name << ": JSBSim failed (exit " << jrc << "): " << jsb_cmd);
      ++failures;
      continue;
    }
    const fs::path our_csv = root / ("avsim_" + name + ".csv");
    std::string our_cmd = conformance::quoted(avsim_fdm) + " --root=" + conformance::quoted(root) + " --script=" +
                          conformance::quoted(root / "scripts" / (name + ".xml")) + " --rate=10 --csv=" + conformance::quoted(our_csv);
    for (const Check& k : checks) our_cmd += std::string(" --column=") + k.property;
    our_cmd += " > " + conformance::quoted(root / ("avsim_" + name + ".log")) + " 2>&1";
    const int orc = conformance::run_command(our_cmd);
    if (orc != 0 || !fs::is_regular_file(our_csv)) {
      FAIL_CHECK(name << ": avsim-fdm failed (exit " << orc << "): " << our_cmd);
      ++failures;
      continue;
    }
    const conformance::CsvTable ref = conformance::read_csv(jsb_csv);
    const conformance::CsvTable mine = conformance::read_csv(our_csv);
    std::ostringstream report;
    report << name << ":";
    for (const Check& k : checks) {
      const Series r = column(ref, k.property, k.heading), o = column(mine, k.property, k.heading);
      double worst = 0.0, at = 0.0;
      bool finite = true;
      for (std::size_t i = 0; i < r.t.size(); ++i) {
        if (r.t[i] < 1.0) continue;
        const double d = o.at(r.t[i]) - r.x[i];
        // (headings: the difference wrapped to +-180 deg, one program may start a turn away)
        const double e = std::fabs(k.heading ? std::remainder(d, 360.0) : d);
        if (!std::isfinite(e)) finite = false;
        if (e > worst) worst = e, at = r.t[i];
      }
      report << "\n  " << k.property << ": max |ours - JSBSim| " << worst << " at " << at << " s (tolerance "
             << k.tolerance << ")";
      INFO(name << " " << k.property << ": max error " << worst << " at t = " << at << " s, tolerance " << k.tolerance);
      CHECK(finite);
      CHECK(worst <= k.tolerance);
      if (!finite || worst > k.tolerance) ++failures;
    }
    WARN(report.str());
  }
  std::error_code ec;
  if (failures == 0) fs::remove_all(root, ec);
  else WARN("outputs kept in " << root.string());
}
