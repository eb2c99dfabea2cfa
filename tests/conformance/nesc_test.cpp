// NASA NESC 6-DoF atmospheric check cases (NASA/TM-2015-218675) flown with avsim-fdm and
// compared with the reference trajectories of NASA's own simulators in ../shared/conformance/nesc.
//
// Data-driven: every Atmos_NN_* folder found there is a case. A case we have data for (kOurCases:
// aircraft and init file in data/aircraft/nesc_*) is flown and compared with every simulator file
// in its folder; a folder we have no data for is reported (WARN naming it), never silently
// skipped; a case we have data for but no reference folder is flown anyway and sanity-checked
// (loads, runs 30 s, finite and plausible) so that its files cannot rot.
//
// Criterion, per variable and per 0.1 s row: our value must lie inside the envelope of the
// reference simulators (their spread), widened by a tenth of the envelope's width plus a floor at
// the level of the printed digits. The report also gives the largest deviation from the median.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>

#include "csv_table.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct Quantity {
  const char* nasa;      // NASA column
  const char* property;  // our property
  double scale;          // multiply ours to NASA's unit
  double floor;          // absolute tolerance floor (NASA's unit)
  bool angle;            // compare modulo 360 deg
  const char* group;
};

const Quantity kQuantities[] = {
    {"altitudeMsl_ft", "position/h-sl-ft", 1.0, 2e-3, false, "altitude"},
    {"latitude_deg", "position/lat-geod-deg", 1.0, 1e-9, false, "position"},
    {"longitude_deg", "position/long-gc-deg", 1.0, 1e-9, false, "position"},
    {"feVelocity_ft_s_X", "velocities/v-north-fps", 1.0, 1e-4, false, "velocity"},
    {"feVelocity_ft_s_Y", "velocities/v-east-fps", 1.0, 1e-4, false, "velocity"},
    {"feVelocity_ft_s_Z", "velocities/v-down-fps", 1.0, 1e-4, false, "velocity"},
    {"eulerAngle_deg_Yaw", "attitude/psi-deg", 1.0, 1e-5, true, "attitude"},
    {"eulerAngle_deg_Pitch", "attitude/theta-deg", 1.0, 1e-5, true, "attitude"},
    {"eulerAngle_deg_Roll", "attitude/phi-deg", 1.0, 1e-5, true, "attitude"},
    {"bodyAngularRateWrtEi_deg_s_Roll", "velocities/pi-rad_sec", 180.0 / 3.14159265358979323846, 1e-5, false, "body rates"},
    {"bodyAngularRateWrtEi_deg_s_Pitch", "velocities/qi-rad_sec", 180.0 / 3.14159265358979323846, 1e-5, false, "body rates"},
    {"bodyAngularRateWrtEi_deg_s_Yaw", "velocities/ri-rad_sec", 180.0 / 3.14159265358979323846, 1e-5, false, "body rates"},
};

double wrap180(double a) { return std::remainder(a, 360.0); }

struct CaseResult {
  std::string report;
  int failures = 0;
};

// Our data for the NASA cases: the aircraft and init file of case NN (the number in the folder
// name Atmos_NN_...). Written from the case definitions (docs/nesc.md).
struct OurCase {
  const char* id;        // "01" ... as in the folder names
  const char* aircraft;  // data/aircraft/<aircraft>
  const char* init;      // its init file
  const char* what;
};
const OurCase kOurCases[] = {
    {"01", "nesc_sphere_dragless", "atmos_01", "dropped sphere, no drag"},
    {"02", "nesc_brick", "atmos_02", "tumbling brick, no damping"},
    {"03", "nesc_brick_damped", "atmos_03", "tumbling brick with rate damping"},
    {"04", "nesc_sphere_round_nonrotating", "atmos_04", "sphere over a round non-rotating Earth"},
    {"05", "nesc_sphere_round_rotating", "atmos_05", "sphere over a round rotating Earth"},
    {"06", "nesc_sphere", "atmos_06", "sphere over the ellipsoidal Earth"},
    {"07", "nesc_sphere", "atmos_07", "sphere in a steady wind"},
    {"08", "nesc_sphere_shear", "atmos_08", "sphere in a 2-D wind shear"},
    {"09", "nesc_sphere", "atmos_09", "eastward cannonball"},
    {"10", "nesc_sphere", "atmos_10", "northward cannonball"},
};

const OurCase* our_case(const std::string& id) {
  for (const OurCase& c : kOurCases) {
    if (id == c.id) return &c;
  }
  return nullptr;
}

// Flies a case for 30 s with avsim-fdm, 10 Hz output of kQuantities. Returns the exit status.
int fly_case(const std::string& aircraft, const std::string& init, double dt, conformance::CsvTable& ours,
             std::string& command) {
  const fs::path out = fs::temp_directory_path() / ("avsim_nesc_" + aircraft + "_" + init + ".csv");
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << (test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm").string()
      << " --root=" << (test_paths::source_dir() / "data").string() << " --aircraft=" << aircraft
      << " --initfile=" << init << " --end=30 --dt=" << dt << " --rate=10 --csv=" << out.string();
  for (const Quantity& q : kQuantities) cmd << " --column=" << q.property;
  command = cmd.str();
  const int rc = conformance::run_command(command);
  if (rc == 0) ours = conformance::read_csv(out);
  return rc;
}

// Plausibility of a flight without reference data: 301 rows over 30 s, everything finite, the
// vehicle between -1000 and 100000 ft, speeds below 5000 ft/s and rates below 1000 deg/s.
std::string sanity_problems(const conformance::CsvTable& t) {
  std::ostringstream bad;
  if (t.rows.size() < 301 || std::abs(t.rows.back()[0] - 30.0) > 1e-6) {
    bad << "expected 301 rows to t = 30 s, got " << t.rows.size() << "; ";
  }
  const int h = t.column("position/h-sl-ft");
  const int vn = t.column("velocities/v-north-fps"), ve = t.column("velocities/v-east-fps"),
            vd = t.column("velocities/v-down-fps");
  const int p = t.column("velocities/pi-rad_sec");
  for (const auto& row : t.rows) {
    for (double x : row) {
      if (!std::isfinite(x)) {
        bad << "non-finite value at t=" << row[0] << "; ";
        return bad.str();
      }
    }
    if (h >= 0 && (row[static_cast<std::size_t>(h)] < -1000.0 || row[static_cast<std::size_t>(h)] > 100000.0)) {
      bad << "altitude " << row[static_cast<std::size_t>(h)] << " ft at t=" << row[0] << "; ";
      break;
    }
    if (vn >= 0 && ve >= 0 && vd >= 0) {
      const double v = std::hypot(row[static_cast<std::size_t>(vn)], row[static_cast<std::size_t>(ve)],
                                  row[static_cast<std::size_t>(vd)]);
      if (v > 5000.0) {
        bad << "speed " << v << " ft/s at t=" << row[0] << "; ";
        break;
      }
    }
    if (p >= 0) {
      for (int k = 0; k < 3; ++k) {
        if (std::abs(row[static_cast<std::size_t>(p + k)]) * 180.0 / 3.14159265358979323846 > 1000.0) {
          bad << "body rate above 1000 deg/s at t=" << row[0] << "; ";
          return bad.str();
        }
      }
    }
  }
  return bad.str();
}

// Flies one case and compares. dt is the integration step given to avsim-fdm.
CaseResult check_case(const fs::path& nesc, const std::string& folder, const std::string& aircraft,
                      const std::string& init, double dt) {
  CaseResult result;
  conformance::CsvTable ours;
  std::string command;
  const int rc = fly_case(aircraft, init, dt, ours, command);
  if (rc != 0) {
    result.failures = 1;
    result.report = "avsim-fdm exited with " + std::to_string(rc) + ": " + command;
    return result;
  }
  std::vector<conformance::CsvTable> refs;
  for (const auto& entry : fs::directory_iterator(nesc / folder)) {
    if (entry.path().extension() == ".csv") refs.push_back(conformance::read_csv(entry.path()));
  }
  std::vector<std::map<long long, std::size_t>> ref_rows(refs.size());
  for (std::size_t k = 0; k < refs.size(); ++k) {
    for (std::size_t r = 0; r < refs[k].rows.size(); ++r) {
      const double tr = refs[k].rows[r][0];
      const long long key = std::llround(tr * 1000.0);
      if (std::abs(tr * 1000.0 - static_cast<double>(key)) < 0.1) ref_rows[k].emplace(key, r);
    }
  }
  int compared_quantities = 0;
  std::ostringstream rep;
  rep << folder << " (" << refs.size() << " reference simulators, dt " << dt << " s):\n";
  for (const Quantity& q : kQuantities) {
    const int oc = ours.column(q.property);
    double worst_ratio = 0.0, worst_err = 0.0, worst_spread = 0.0, worst_t = 0.0, max_err = 0.0;
    int rows = 0;
    for (std::size_t r = 0; r < ours.rows.size(); ++r) {
      const double t = ours.rows[r][0];
      std::vector<double> vals;
      // Reference rows are matched by time (some simulators write 0.01 s rows, times in float).
      const long long key = std::llround(t * 1000.0);
      for (std::size_t k = 0; k < refs.size(); ++k) {
        const int c = refs[k].column(q.nasa);
        if (c < 0) continue;
        const auto it = ref_rows[k].find(key);
        if (it == ref_rows[k].end()) continue;
        vals.push_back(refs[k].rows[it->second][static_cast<std::size_t>(c)]);
      }
      if (vals.size() < 2) continue;
      std::vector<double> sorted = vals;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                              : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
      // Envelope of the reference simulators around their median; ours must lie inside it,
      // widened by a tenth of its width plus the floor.
      double lo = 0.0, hi = 0.0;
      for (double v : vals) {
        const double d = q.angle ? wrap180(v - median) : v - median;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      const double mine = ours.rows[r][static_cast<std::size_t>(oc)] * q.scale;
      const double d = q.angle ? wrap180(mine - median) : mine - median;
      // a non-finite value (ours or a reference's) would slip through every comparison below
      const double outside = std::isfinite(d) && std::isfinite(lo) && std::isfinite(hi)
                                 ? std::max({0.0, lo - d, d - hi})
                                 : INFINITY;
      const double margin = 0.1 * (hi - lo) + q.floor;
      ++rows;
      const double ratio = outside / margin;
      if (ratio > worst_ratio || rows == 1) {
        worst_ratio = ratio;
        worst_err = std::abs(d);
        worst_spread = hi - lo;
        worst_t = t;
      }
      max_err = std::max(max_err, std::abs(d));
    }
    if (rows == 0) continue;
    ++compared_quantities;
    rep << "  " << q.nasa << ": max |ours - median| " << max_err << "; worst row t=" << worst_t
        << " s: error " << worst_err << ", reference envelope width " << worst_spread
        << ", outside/allowed " << worst_ratio << (worst_ratio > 1.0 ? "  FAIL" : "") << "\n";
    if (worst_ratio > 1.0) ++result.failures;
  }
  if (compared_quantities == 0) {
    // Fewer than two simulators (or none of our columns): no spread to judge by. Never a silent
    // pass: say so, and hold the flight to the sanity checks at least.
    const std::string problems = sanity_problems(ours);
    rep << "  no variable could be compared (" << refs.size()
        << " reference file(s); the criterion needs two or more with the columns above): flown and "
           "sanity-checked only" << (problems.empty() ? "" : ": " + problems) << "\n";
    if (!problems.empty()) ++result.failures;
  }
  result.report = rep.str();
  return result;
}


// The case id of a folder name Atmos_<id>_<description> ("01", "13p1", ...), or "".
std::string case_id(const std::string& folder) {
  static const std::regex re("^Atmos_([0-9]+[A-Za-z0-9]*)_.*");
  std::smatch m;
  return std::regex_match(folder, m, re) ? m[1].str() : std::string();
}


}  // namespace

TEST_CASE("NASA NESC atmospheric check cases stay inside the spread of NASA's simulators", "[conformance][nesc]") {
  const auto shared = test_paths::shared_dir();
  std::map<std::string, std::string> folders;  // case id -> reference folder
  if (!shared || !fs::is_directory(*shared / "conformance/nesc")) {
    AVSIM_SKIP_TEST("no reference data: ../shared/conformance/nesc is not present (set AVSIM_SHARED_DIR)");
  } else {
    for (const auto& entry : fs::directory_iterator(*shared / "conformance/nesc")) {
      if (!entry.is_directory()) continue;
      const std::string name = entry.path().filename().string();
      const std::string id = case_id(name);
      if (!id.empty()) folders.emplace(id, name);
    }
  }
  int compared = 0;
  for (const auto& [id, folder] : folders) {
    const OurCase* c = our_case(id);
    if (!c) {
      WARN("NASA case folder " << folder << " has reference data but avsim has no aircraft/init "
           "file for case " << id << " (not flown; see docs/nesc.md)");
      continue;
    }
    ++compared;
    SECTION(folder) {
      // JSBSim's default rate (120 Hz): the default integrator must be accurate at it.
      const CaseResult r = check_case(*shared / "conformance/nesc", folder, c->aircraft, c->init, 1.0 / 120.0);
      INFO(r.report);
      CHECK(r.failures == 0);
      WARN(r.report);
    }
  }
  for (const OurCase& c : kOurCases) {
    if (folders.count(c.id)) continue;
    SECTION(std::string("no reference data for case ") + c.id + ": " + c.aircraft + "/" + c.init) {
      conformance::CsvTable ours;
      std::string command;
      const int rc = fly_case(c.aircraft, c.init, 1.0 / 120.0, ours, command);
      INFO(command);
      REQUIRE(rc == 0);
      const std::string problems = sanity_problems(ours);
      INFO("case " << c.id << " (" << c.what << "): " << problems);
      CHECK(problems.empty());
      const int h = ours.column("position/h-sl-ft");
      WARN("case " << c.id << " (" << c.what << ") has no reference folder under "
           "../shared/conformance/nesc: flown 30 s and sanity-checked only; altitude at 30 s "
           << (h >= 0 ? ours.rows.back()[static_cast<std::size_t>(h)] : 0.0) << " ft");
    }
  }
  WARN("NASA reference folders compared: " << compared << " of " << folders.size());
  REQUIRE(compared > 0);
}
