// Ground handling flown by avsim-fdm and by the reference JSBSim 2020.3 from the same files: the
// light aircraft (and the tactical UAV) from a runway at the equator (data/aircraft/light_aircraft/runway.xml; the
// equator keeps JSBSim's spherical geodesy out, see jsbsim_compare_test.cpp) through three run
// scripts of ours:
//   light_aircraft_takeoff_roll      run-up on the brakes, brake release, roll, rotate, climb
//   light_aircraft_taxi_turn         taxi, full nose-wheel steering (a full circle), one brake
//   light_aircraft_rejected_takeoff  roll to 45 kt, then full brakes to the stop
//   tactical_uav_takeoff_roll        the tactical UAV's take-off (its own runway.xml), as the first
//   light_aircraft_landing           dead-stick touchdown from 12 ft on short final (short_final.xml,
//                                    engine off), braked from 6 s to the stop
// Asserted over the whole run (JSBSim's 10 Hz rows, ours interpolated at its times):
//   ground track  |d north|, |d east| <= 10 ft + 2 % of the distance from the start
//   heading       |d psi| <= 4 deg (unwrapped)
//   speed         |d vg| <= 3 ft/s
//   attitude      |d theta|, |d phi| <= 2 deg from 4 s (brake release) on: before it the engine
//                 starts, and libfdm's piston engine leaves its initial condition at the idle
//                 rpm of the zero throttle where JSBSim's starts at twice the idle rpm (a
//                 propulsion difference, docs/jsbsim-compatibility.md): pitched by the run-up's
//                 thrust differently on the braked wheels, up to 3 deg for the first 2 s
//   weight on the nose wheel: the same at every row but within 0.5 s of a change
//   stop point    (rejected take-off, landing) within 5 ft
// Without the reference binary the test is skipped (a warning), and fails where CI=true.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "jsbsim_reference.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

// The track from the geocentric latitude: JSBSim 2020.3 (and avsim-fdm, which flies its spherical
// Earth by default) places the aircraft on a sphere, while 2020.3's lat-geod-deg is taken on the
// WGS-84 ellipsoid (0.67 % more degrees per foot north at the equator).
const char* const kProperties[] = {"position/lat-gc-deg", "position/long-gc-deg", "attitude/psi-deg",
                                   "velocities/vg-fps",     "attitude/theta-deg",   "attitude/phi-deg",
                                   "gear/unit[0]/WOW"};
enum Column { kLat, kLon, kPsi, kVg, kTheta, kPhi, kWow, kColumns };

constexpr double kFtPerDeg = 60.0 * 6076.12;
constexpr double kBrakeReleaseS = 4.0;  // the scripts' run-up on the brakes ends here  // at the equator, near enough for metres of error

// Columns of `table` in kProperties order (JSBSim writes /fdm/jsbsim/<name>, gear/unit/WOW for
// gear/unit[0]/WOW).
std::vector<int> columns(const conformance::CsvTable& table, const std::string& who) {
  std::vector<int> c;
  for (const char* p : kProperties) {
    std::string short_name = p;
    const std::size_t zero = short_name.find("[0]");
    if (zero != std::string::npos) short_name.erase(zero, 3);
    int found = -1;
    for (std::size_t i = 0; i < table.names.size() && found < 0; ++i) {
      const std::string& n = table.names[i];
      for (const std::string& want : {std::string(p), short_name}) {
        if (n == want || (n.size() > want.size() && n.compare(n.size() - want.size(), want.size(), want) == 0 &&
                          n[n.size() - want.size() - 1] == '/')) {
          found = static_cast<int>(i);
        }
      }
    }
    if (found < 0) throw std::runtime_error(who + " output has no column " + p);
    c.push_back(found);
  }
  return c;
}

struct Track {
  std::vector<double> t;
  std::vector<std::array<double, kColumns>> x;  // north ft, east ft, psi unwrapped, vg, theta, phi, wow
  std::array<double, kColumns> at(double time) const {
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    if (it == t.begin()) return x.front();
    if (it == t.end()) return x.back();
    const std::size_t i = static_cast<std::size_t>(it - t.begin());
    const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
    std::array<double, kColumns> r{};
    for (int k = 0; k < kColumns; ++k) r[k] = x[i - 1][k] + f * (x[i][k] - x[i - 1][k]);
    r[kWow] = f < 0.5 ? x[i - 1][kWow] : x[i][kWow];
    return r;
  }
};

Track track(const conformance::CsvTable& table, const std::string& who) {
  const std::vector<int> c = columns(table, who);
  Track tr;
  double lat0 = 0.0, lon0 = 0.0, offset = 0.0;
  for (const auto& row : table.rows) {
    auto v = [&](Column k) { return row[static_cast<std::size_t>(c[k])]; };
    if (tr.t.empty()) lat0 = v(kLat), lon0 = v(kLon);
    std::array<double, kColumns> s{(v(kLat) - lat0) * kFtPerDeg, (v(kLon) - lon0) * kFtPerDeg, v(kPsi) + offset,
                                   v(kVg), v(kTheta), v(kPhi), v(kWow)};
    if (!tr.x.empty()) {
      const double jump = s[kPsi] - tr.x.back()[kPsi];
      if (jump > 180.0) offset -= 360.0, s[kPsi] -= 360.0;
      else if (jump < -180.0) offset += 360.0, s[kPsi] += 360.0;
    }
    if (!tr.t.empty() && row[0] <= tr.t.back()) {
      tr.x.back() = s;
      continue;
    }
    tr.t.push_back(row[0]);
    tr.x.push_back(s);
  }
  return tr;
}

}  // namespace

TEST_CASE("avsim-fdm and the reference JSBSim roll, steer and brake the light aircraft alike on the "
          "runway (track 10 ft + 2 %, heading 4 deg, speed 3 ft/s, attitude 2 deg, stop point 5 ft)",
          "[conformance][jsbsim][ground]") {
  const std::optional<fs::path> jsbsim = conformance::reference_jsbsim();
  if (!jsbsim) {
    if (conformance::in_ci()) FAIL("no reference JSBSim binary (CI=true): scripts/install-deps fetches it");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const fs::path data = test_paths::source_dir() / "data";
  const fs::path root = fs::temp_directory_path() / ("avsim_ground_compare_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  for (const char* sub : {"aircraft", "engine", "systems", "scripts"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, root / sub);
  }
  const fs::path directive = root / "ground_output.xml";
  {
    std::ofstream out(directive);
    out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_ground.csv\" type=\"CSV\" rate=\"10\">\n";
    for (const char* p : kProperties) out << "  <property> " << p << " </property>\n";
    out << "</output>\n";
  }
  bool all_ok = true;
  struct Run {
    const char* name;
    double attitude_from_s;  // the run-ups on the brakes end at 4 s; the landing has none
  };
  for (const Run& run : {Run{"light_aircraft_takeoff_roll", kBrakeReleaseS}, Run{"light_aircraft_taxi_turn", kBrakeReleaseS},
                         Run{"light_aircraft_rejected_takeoff", kBrakeReleaseS}, Run{"tactical_uav_takeoff_roll", kBrakeReleaseS},
                         Run{"light_aircraft_landing", 0.0}}) {
    const char* name = run.name;
    const fs::path script = data / "scripts" / (std::string(name) + ".xml");
    REQUIRE(fs::is_regular_file(script));
    const fs::path jsb_csv = root / "jsbsim_ground.csv", jsb_keep = root / (std::string("jsbsim_") + name + ".csv");
    const fs::path jsb_log = root / (std::string("jsbsim_") + name + ".log");
    const std::string jsb_cmd = conformance::quoted(*jsbsim) + " --root=" + conformance::quoted(root) + " --script=" +
                                conformance::quoted(root / "scripts" / (std::string(name) + ".xml")) +
                                " --logdirectivefile=" + conformance::quoted(directive) + " > " +
                                conformance::quoted(jsb_log) + " 2>&1";
    const int jrc = conformance::run_command(jsb_cmd);
    if (jrc != 0 || !fs::is_regular_file(jsb_csv)) {
      FAIL_CHECK(name << ": JSBSim failed (exit " << jrc << "): " << jsb_cmd << "\n" << conformance::tail_of(jsb_log, 1500));
      all_ok = false;
      continue;
    }
    fs::rename(jsb_csv, jsb_keep);
    const fs::path our_csv = root / (std::string("avsim_") + name + ".csv");
    const fs::path our_log = root / (std::string("avsim_") + name + ".log");
    std::string our_cmd = conformance::quoted(avsim_fdm) + " --root=" + conformance::quoted(data) +
                          " --script=" + conformance::quoted(script) + " --rate=10 --csv=" + conformance::quoted(our_csv);
    for (const char* p : kProperties) our_cmd += std::string(" --column=") + p;
    our_cmd += " > " + conformance::quoted(our_log) + " 2>&1";
    const int orc = conformance::run_command(our_cmd);
    if (orc != 0 || !fs::is_regular_file(our_csv)) {
      FAIL_CHECK(name << ": avsim-fdm failed (exit " << orc << "): " << our_cmd << "\n" << conformance::tail_of(our_log, 1500));
      all_ok = false;
      continue;
    }
    const Track ref = track(conformance::read_csv(jsb_keep), "JSBSim");
    const Track ours = track(conformance::read_csv(our_csv), "avsim-fdm");
    REQUIRE(ref.t.size() > 100);
    REQUIRE(ours.t.size() > 100);
    double e_track = 0.0, e_psi = 0.0, e_vg = 0.0, e_att = 0.0, at_track = 0.0, at_psi = 0.0, at_vg = 0.0, at_att = 0.0;
    int wow_mismatch = 0;
    bool finite = true;
    for (std::size_t i = 0; i < ref.t.size(); ++i) {
      const double t = ref.t[i];
      const auto& r = ref.x[i];
      const auto o = ours.at(t);
      for (double v : o) finite = finite && std::isfinite(v);
      const double allowed = 10.0 + 0.02 * std::hypot(r[kLat], r[kLon]);
      const double track_ratio = std::max(std::fabs(o[kLat] - r[kLat]), std::fabs(o[kLon] - r[kLon])) / allowed;
      if (track_ratio > e_track) e_track = track_ratio, at_track = t;
      // (each track unwrapped from its own start: 360 and 0 are the same north)
      const double d_psi = std::fabs(std::remainder(o[kPsi] - r[kPsi], 360.0));
      if (d_psi > e_psi) e_psi = d_psi, at_psi = t;
      if (std::fabs(o[kVg] - r[kVg]) > e_vg) e_vg = std::fabs(o[kVg] - r[kVg]), at_vg = t;
      const double att = std::max(std::fabs(o[kTheta] - r[kTheta]), std::fabs(o[kPhi] - r[kPhi]));
      if (t >= run.attitude_from_s && att > e_att) e_att = att, at_att = t;
      if (o[kWow] != r[kWow]) {
        // a change of weight on wheels within 0.5 s in the other program is agreement
        const double a = ours.at(t - 0.5)[kWow], b = ours.at(t + 0.5)[kWow];
        if (a == b) ++wow_mismatch;
      }
    }
    const auto r_end = ref.x.back();
    const auto o_end = ours.at(ref.t.back());
    const double stop_error_ft = std::hypot(o_end[kLat] - r_end[kLat], o_end[kLon] - r_end[kLon]);
    std::ostringstream report;
    report << std::fixed << std::setprecision(2) << name << ": track " << 100.0 * e_track << " % of its allowance (at "
           << at_track << " s), heading " << e_psi << " deg (" << at_psi << " s), ground speed " << e_vg << " ft/s ("
           << at_vg << " s), attitude " << e_att << " deg (" << at_att << " s), nose-wheel WOW rows apart "
           << wow_mismatch << "; end: JSBSim " << r_end[kLat] << " ft N " << r_end[kLon] << " ft E psi " << r_end[kPsi]
           << ", ours " << o_end[kLat] << " N " << o_end[kLon] << " E psi " << o_end[kPsi] << " (" << stop_error_ft
           << " ft apart)";
    WARN(report.str());
    INFO(report.str());
    CHECK(finite);
    CHECK(e_track <= 1.0);
    CHECK(e_psi <= 4.0);
    CHECK(e_vg <= 3.0);
    CHECK(e_att <= 2.0);
    CHECK(wow_mismatch == 0);
    if (std::string(name) == "light_aircraft_rejected_takeoff" || std::string(name) == "light_aircraft_landing") {
      CHECK(r_end[kVg] < 0.05);  // both at a stop
      CHECK(o_end[kVg] < 0.05);
      CHECK(stop_error_ft <= 5.0);
    }
    all_ok = all_ok && finite && e_track <= 1.0 && e_psi <= 4.0 && e_vg <= 3.0 && e_att <= 2.0 && wow_mismatch == 0;
  }
  std::error_code ec;
  if (all_ok) fs::remove_all(root, ec);
  else WARN("outputs kept in " << root.string());
}
