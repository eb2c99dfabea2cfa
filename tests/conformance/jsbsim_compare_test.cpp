// Our three aircraft flown by avsim-fdm and by the reference JSBSim from the same files and run
// scripts (data/scripts/<aircraft>_<manoeuvre>.xml: trim, then 120 s hands off or with one
// control input), and the trajectories compared.
//
// The reference binary is $AVSIM_REFERENCE_JSBSIM, else build/reference/usr/games/JSBSim (as
// scripts/install-deps fetches it), else <build>/reference/usr/games/JSBSim. Without one the test
// WARNs and skips.
//
// JSBSim logs through a logging directive given on its command line (--logdirectivefile). It
// writes the output file relative to its --root, so it runs on a temporary root whose aircraft/,
// engine/, systems/ and scripts/ are links to data/: the very same files.
//
// Two passes. First the files as they are (47 deg N). Then the same files with only the init
// files' <latitude> set to 0 (each aircraft folder a folder of links, cruise.xml a rewritten
// copy): the reference JSBSim (2020.3) measures altitude from a sphere of the equatorial radius
// and levels its local frame with the geocentric latitude, so away from the equator its aircraft
// flies 12.4 km above the WGS-84 ellipsoid at 47 deg N (position/geod-alt-ft 40661 for h-sl-ft
// 3281) in gravity 0.35 % weaker and tilted 0.19 deg towards the equator from its "level", where
// libfdm flies at the altitude asked for above the ellipsoid. At the equator both coincide, so
// the second pass compares the flight models alone. avsim-fdm flies that 2020.3 Earth itself for
// an aircraft without <planet> (its default; libfdm's library default is WGS-84), so both passes
// are asserted.
//
// Metrics (per case, over 1 s <= t <= 120 s, ours interpolated linearly at JSBSim's 10 Hz times;
// headings unwrapped first):
//   airspeed  max |dV| / V(1 s)                               (true airspeed, kt)
//   altitude  max |dh| / max(excursion of JSBSim's h, 50 ft)
//   pitch     max |dtheta| / max(excursion of JSBSim's theta, 5 deg)
//   roll      max |dphi| / max(excursion of JSBSim's phi, 5 deg)
//   heading   max |dpsi| / max(excursion of JSBSim's psi, 10 deg)
// where the excursion is max |x(t) - x(1 s)|. The floors keep a hands-off case (whose excursion
// is a fraction of a foot or degree) from dividing by nearly zero: they are the scale below which
// a 120 s run's drift reflects trim tolerances rather than the model. Tolerances: airspeed 3 %,
// the others 10 % of that scale.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "jsbsim_reference.hpp"
#include "jsbsim_runner.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using conformance::quoted;
using conformance::reference_jsbsim;
using conformance::tail_of;

namespace {

constexpr double kStartS = 1.0;  // comparison starts here (both programs trimmed by then)

using conformance::Metric;
using conformance::Quantity;
using conformance::Series;

const Quantity kQuantities[] = {
    {"airspeed", "velocities/vtrue-kts", false, 0.0, 0.03},
    {"altitude", "position/h-sl-ft", false, 50.0, 0.10},
    {"pitch", "attitude/theta-deg", false, 5.0, 0.10},
    {"roll", "attitude/phi-deg", false, 5.0, 0.10},
    {"heading", "attitude/psi-deg", true, 10.0, 0.10},
};
constexpr std::size_t kQuantityCount = sizeof(kQuantities) / sizeof(kQuantities[0]);

// The runner's series and metric (jsbsim_runner.hpp: a series that does not cover JSBSim's time
// span or holds a non-finite value compares as an infinite error).
Series series(const conformance::CsvTable& table, const Quantity& q, const std::string& who) {
  return conformance::series_of(table, q, who);
}

}  // namespace

namespace {

// The manoeuvres of the first pass (the files as they are, 47 deg N) reported but not asserted.
// None since avsim-fdm flies JSBSim 2020.3's Earth for aircraft without <planet> (see the
// header): the three that differed in altitude on the WGS-84 ellipsoid (tactical UAV aileron
// step 9.7 ft, throttle step 49.8 ft, light aircraft aileron step 42.8 ft) agree to 0.06-0.16 ft.
bool known_difference(const std::string& /*name*/, bool /*at_equator*/) { return false; }

// Copies init file `from` to `to` with the text of its <latitude> element replaced by 0.
void write_at_equator(const fs::path& from, const fs::path& to) {
  std::ifstream in(from);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t open = text.find("<latitude");
  const std::size_t body = open == std::string::npos ? open : text.find('>', open);
  const std::size_t close = body == std::string::npos ? body : text.find("</latitude>", body);
  if (close == std::string::npos) throw std::runtime_error(from.string() + ": no <latitude> element to move to the equator");
  text.replace(body + 1, close - body - 1, " 0.0 ");
  std::ofstream(to) << text;
}

// A JSBSim root like data/ whose aircraft folders hold links to data/'s files except the init
// files, rewritten at the equator.
void make_equator_root(const fs::path& data, const fs::path& root) {
  for (const char* sub : {"engine", "systems", "scripts"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, root / sub);
  }
  for (const auto& dir : fs::directory_iterator(data / "aircraft")) {
    if (!dir.is_directory()) continue;
    const fs::path out = root / "aircraft" / dir.path().filename();
    fs::create_directories(out);
    for (const auto& f : fs::directory_iterator(dir.path())) {
      const fs::path target = out / f.path().filename();
      if (f.path().filename() == "cruise.xml") write_at_equator(f.path(), target);
      else if (f.is_directory()) fs::create_directory_symlink(f.path(), target);
      else fs::create_symlink(f.path(), target);
    }
  }
}

}  // namespace

TEST_CASE("avsim-fdm and the reference JSBSim fly our aircraft alike (airspeed within 3 %, "
          "altitude, pitch, roll, heading within 10 % of their excursion)",
          "[conformance][jsbsim]") {
  const std::optional<fs::path> jsbsim = reference_jsbsim();
  if (!jsbsim) {
    AVSIM_SKIP_TEST("no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run "
                    "scripts/install-deps, which unpacks Debian's flightgear package into "
                    "build/reference/usr/games/JSBSim)");
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path data = test_paths::source_dir() / "data";

  // Temporary JSBSim roots, output written beside them: north/ links to data/'s folders (the
  // files as they are), equator/ the same with the init files moved to the equator.
  const fs::path base = fs::temp_directory_path() / ("avsim_jsbsim_compare_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const fs::path north = base / "north", equator = base / "equator";
  fs::create_directories(north);
  fs::create_directories(equator);
  for (const char* sub : {"aircraft", "engine", "systems", "scripts"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, north / sub);
  }
  make_equator_root(data, equator);

  const char* aircraft[] = {"tactical_uav", "small_electric_uav", "light_aircraft"};
  const char* manoeuvres[] = {"cruise", "elevator_doublet", "aileron_step", "throttle_step"};

  std::ostringstream table;
  table << "JSBSim comparison (" << jsbsim->string() << "), max |ours - JSBSim| over "
        << kStartS << "..120 s and its ratio to the scale (see the test's header):\n"
        << std::left << std::setw(48) << "case";
  for (const Quantity& q : kQuantities) table << std::setw(24) << q.label;
  table << "\n";

  int failures = 0, known = 0;
  for (const bool at_equator : {false, true}) {
    const fs::path root = at_equator ? equator : north;       // JSBSim's root
    const fs::path our_root = at_equator ? equator : data;    // avsim-fdm's
    const std::string suffix = at_equator ? " (equator)" : "";
    for (const char* a : aircraft) {
      for (const char* man : manoeuvres) {
        const std::string name = std::string(a) + "_" + man;
        const std::string label = name + suffix;
        const fs::path script = our_root / "scripts" / (name + ".xml");
        if (!fs::is_regular_file(script)) {
          FAIL_CHECK("missing run script " << script);
          ++failures;
          continue;
        }
        // JSBSim: logging directive with the five properties at 10 Hz.
        const fs::path directive = root / ("output_" + name + ".xml");
        {
          std::ofstream out(directive);
          out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << name
              << ".csv\" type=\"CSV\" rate=\"10\">\n";
          for (const Quantity& q : kQuantities) out << "  <property> " << q.property << " </property>\n";
          out << "</output>\n";
        }
        const fs::path jsb_csv = root / ("jsbsim_" + name + ".csv");
        const fs::path jsb_log = root / ("jsbsim_" + name + ".log");
        const std::string jsb_cmd = quoted(*jsbsim) + " --root=" + quoted(root) + " --script=" +
                                    quoted(root / "scripts" / (name + ".xml")) +
                                    " --logdirectivefile=" + quoted(directive) + " > " + quoted(jsb_log) +
                                    " 2>&1";
        const int jrc = conformance::run_command(jsb_cmd);
        if (jrc != 0 || !fs::is_regular_file(jsb_csv)) {
          FAIL_CHECK(label << ": JSBSim failed (exit " << jrc << "): " << jsb_cmd << "\n" << tail_of(jsb_log, 1500));
          ++failures;
          continue;
        }
        // avsim-fdm: the same script, the same properties.
        const fs::path our_csv = root / ("avsim_" + name + ".csv");
        const fs::path our_log = root / ("avsim_" + name + ".log");
        std::string our_cmd = quoted(avsim_fdm) + " --root=" + quoted(our_root) + " --script=" + quoted(script) +
                              " --rate=10 --csv=" + quoted(our_csv);
        for (const Quantity& q : kQuantities) our_cmd += std::string(" --column=") + q.property;
        our_cmd += " > " + quoted(our_log) + " 2>&1";
        const int orc = conformance::run_command(our_cmd);
        if (orc != 0 || !fs::is_regular_file(our_csv)) {
          FAIL_CHECK(label << ": avsim-fdm failed (exit " << orc << "): " << our_cmd << "\n" << tail_of(our_log, 1500));
          ++failures;
          continue;
        }
        const conformance::CsvTable ref = conformance::read_csv(jsb_csv);
        const conformance::CsvTable ours = conformance::read_csv(our_csv);
        table << std::setw(48) << label;
        std::ostringstream lines;  // the same numbers, one quantity a line (Catch wraps long lines)
        lines << label << ":";
        for (const Quantity& q : kQuantities) {
          const Metric m = conformance::compare(series(ref, q, "JSBSim"), series(ours, q, "avsim-fdm"), q, kStartS);
          std::ostringstream cell;
          cell << std::setprecision(3) << m.error << " (" << std::fixed << std::setprecision(1)
               << 100.0 * m.ratio() << "%)" << (m.ratio() > q.tolerance ? "!" : "");
          table << std::setw(24) << cell.str();
          lines << "\n  " << std::setw(9) << q.label << " max error " << std::setprecision(3) << m.error
                << " at t = " << std::fixed << std::setprecision(1) << m.at_s << " s: " << 100.0 * m.ratio()
                << " % of " << std::setprecision(3) << std::defaultfloat << m.scale << " (tolerance "
                << 100.0 * q.tolerance << " %)" << (m.ratio() > q.tolerance ? " FAIL" : "");
          {
            INFO(label << " " << q.label << " (" << q.property << "): max error " << m.error << " at t = "
                      << m.at_s << " s is " << 100.0 * m.ratio() << " % of the scale " << m.scale
                      << " (tolerance " << 100.0 * q.tolerance << " %)");
            // Cases with a known, documented difference from JSBSim (docs/jsbsim-compatibility.md:
            // JSBSim's geodesy away from the equator) are reported, not asserted.
            if (!known_difference(name, at_equator)) CHECK(m.ratio() <= q.tolerance);
          }
          if (m.ratio() > q.tolerance) ++failures;
          if (m.ratio() > q.tolerance && known_difference(name, at_equator)) ++known;
        }
        table << "\n";
        WARN(lines.str());
      }
    }
  }
  table << "units: kt, ft, deg; '!' marks a value over its tolerance (" << failures << " in all, " << known
        << " of them in cases with a known difference, reported but not asserted)";
  // The whole table on standard output too, unwrapped (ctest keeps it in its log).
  std::cout << table.str() << std::endl;
  WARN(table.str());
  std::error_code ec;
  if (failures == known) fs::remove_all(base, ec);
  else WARN("outputs kept in " << base.string());
}

namespace {

// Our helicopter (data/aircraft/helicopter_uav: JSBSim's <rotor> main and tail rotor, a piston
// engine through the rotor's transmission, a stability augmentation in its FCS) in three scripts:
// engine start and rotor run-up on the ground, lift-off at 15 s, then a 30 ft hover with a
// heading change, or forward flight accelerating to about 35 kt, or a climb to 200 ft, the engine
// declutched at 45 s and an autorotative descent to 20 ft. Compared from 30 s (15 s after
// lift-off) to the script's end: on the ground the skids' STRUCTURE contacts hold the helicopter
// against the rotor's torque and in-plane forces differently in the two programs (libfdm's ground
// reactions, not the rotor: the helicopter rocks, slides and turns by up to 13 deg on the ground
// in libfdm, not in JSBSim), so it lifts off in a slightly different attitude, and the stability
// augmentation removes that difference within about ten seconds of lift-off (at 20 s the
// difference is still up to 4.5 deg of roll, by 25 s 0.5 deg). Scales as for the fixed-wing
// cases, with the airspeed's floored at 10 kt (a hover's airspeed is a few knots), plus the
// rotor speed within 1 % of its value at 30 s.
const Quantity kRotorQuantities[] = {
    {"airspeed", "velocities/vtrue-kts", false, 10.0, 0.03},
    {"altitude", "position/h-sl-ft", false, 50.0, 0.10},
    {"pitch", "attitude/theta-deg", false, 5.0, 0.10},
    {"roll", "attitude/phi-deg", false, 5.0, 0.10},
    {"heading", "attitude/psi-deg", true, 10.0, 0.10},
    {"rotor rpm", "propulsion/engine/rotor-rpm", false, 0.0, 0.01},
};
constexpr double kRotorStartS = 30.0;

}  // namespace

TEST_CASE("avsim-fdm and the reference JSBSim fly our helicopter alike (rotor thrusters, "
          "hover and forward flight)",
          "[conformance][jsbsim][rotor]") {
  const std::optional<fs::path> jsbsim = reference_jsbsim();
  if (!jsbsim) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL("no reference JSBSim binary, and CI=true");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path data = test_paths::source_dir() / "data";
  const fs::path root = fs::temp_directory_path() / ("avsim_jsbsim_rotor_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  for (const char* sub : {"aircraft", "engine", "systems", "scripts"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, root / sub);
  }
  int failures = 0;
  for (const char* man : {"hover", "forward", "autorotation"}) {
    const std::string name = std::string("helicopter_uav_") + man;
    const fs::path script = data / "scripts" / (name + ".xml");
    REQUIRE(fs::is_regular_file(script));
    const fs::path directive = root / ("output_" + name + ".xml");
    {
      std::ofstream out(directive);
      out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << name << ".csv\" type=\"CSV\" rate=\"10\">\n";
      for (const Quantity& q : kRotorQuantities) out << "  <property> " << q.property << " </property>\n";
      out << "</output>\n";
    }
    const fs::path jsb_csv = root / ("jsbsim_" + name + ".csv");
    const fs::path jsb_log = root / ("jsbsim_" + name + ".log");
    const std::string jsb_cmd = quoted(*jsbsim) + " --root=" + quoted(root) + " --script=" +
                                quoted(root / "scripts" / (name + ".xml")) + " --logdirectivefile=" +
                                quoted(directive) + " > " + quoted(jsb_log) + " 2>&1";
    const int jrc = conformance::run_command(jsb_cmd);
    if (!(jrc == 0 && fs::is_regular_file(jsb_csv))) FAIL(name << ": JSBSim failed\n" << tail_of(jsb_log, 1500));
    const fs::path our_csv = root / ("avsim_" + name + ".csv");
    const fs::path our_log = root / ("avsim_" + name + ".log");
    std::string our_cmd = quoted(avsim_fdm) + " --root=" + quoted(data) + " --script=" + quoted(script) +
                          " --rate=10 --csv=" + quoted(our_csv);
    for (const Quantity& q : kRotorQuantities) our_cmd += std::string(" --column=") + q.property;
    our_cmd += " > " + quoted(our_log) + " 2>&1";
    const int orc = conformance::run_command(our_cmd);
    if (!(orc == 0 && fs::is_regular_file(our_csv))) FAIL(name << ": avsim-fdm failed\n" << tail_of(our_log, 1500));
    const conformance::CsvTable ref = conformance::read_csv(jsb_csv);
    const conformance::CsvTable ours = conformance::read_csv(our_csv);
    REQUIRE(ref.rows.size() > 100);
    REQUIRE(ours.rows.size() > 100);
    std::ostringstream lines;
    lines << name << " (from " << kRotorStartS << " s to the end):";
    for (const Quantity& q : kRotorQuantities) {
      const Metric m = conformance::compare(series(ref, q, "JSBSim"), series(ours, q, "avsim-fdm"), q, kRotorStartS);
      lines << "\n  " << std::setw(9) << q.label << " max error " << std::setprecision(3) << m.error << " at t = "
            << std::fixed << std::setprecision(1) << m.at_s << " s: " << 100.0 * m.ratio() << " % of "
            << std::setprecision(3) << std::defaultfloat << m.scale << " (tolerance " << 100.0 * q.tolerance << " %)";
      INFO(name << " " << q.label << ": max error " << m.error << " at t = " << m.at_s << " s is "
                << 100.0 * m.ratio() << " % of " << m.scale);
      CHECK(std::isfinite(m.error));
      CHECK(m.ratio() <= q.tolerance);
      if (!(m.ratio() <= q.tolerance)) ++failures;
    }
    std::cout << lines.str() << std::endl;
    WARN(lines.str());
  }
  std::error_code ec;
  if (failures == 0) fs::remove_all(root, ec);
  else WARN("outputs kept in " << root.string());
}
