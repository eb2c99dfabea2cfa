// JSBSim init files version 2 (<initialize version="2.0">): each frame of <position>,
// <orientation>, <velocity> and <attitude_rate> is written next to its version-1 equivalent (or an
// analytic expectation), both are loaded into light_aircraft, and the states right after
// set_initial_conditions() are compared: position within 1e-6 deg and 0.01 ft, velocities within
// 1e-6 ft/s, attitude within 1e-9 rad, body rates within 1e-9 rad/s. Then the malformed files.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/earth.hpp"
#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = fdm::units::kDegToRad;
constexpr double kFt = fdm::units::kFtToM;
constexpr double kPosTolDeg = 1e-6;
constexpr double kAltTolFt = 0.01;
constexpr double kVelTolFtS = 1e-6;
constexpr double kAttTolRad = 1e-9;
constexpr double kRateTolRadS = 1e-9;

// A temporary folder of this test process, removed at exit.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("avsim_initfile_v2_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& temp_dir() {
  static TempDir dir;
  return dir.path;
}

fs::path write(const std::string& name, const std::string& body) {
  const fs::path f = temp_dir() / name;
  std::ofstream(f) << body;
  return f;
}

// A number written so that it reads back exactly.
std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::shared_ptr<const fdm::AircraftDefinition> aircraft() {
  static const auto a = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "light_aircraft");
  return a;
}

fdm::ModelState state_from(const fs::path& file) {
  fdm::Model m(aircraft());
  m.set_initial_conditions(fdm::load_initial_conditions(file));
  return m.state();
}

// Euler angles of a rotation R_ned_from_body (z-y-x: psi, theta, phi).
Eigen::Vector3d euler_of(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

Eigen::Matrix3d rot(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void check_position(const fdm::ModelState& a, const fdm::ModelState& b) {
  CHECK(std::abs(a.latitude_geod_rad - b.latitude_geod_rad) / kDeg < kPosTolDeg);
  CHECK(std::abs(std::remainder(a.longitude_rad - b.longitude_rad, 2 * fdm::units::kPi)) / kDeg < kPosTolDeg);
  CHECK(std::abs(a.altitude_msl_m - b.altitude_msl_m) / kFt < kAltTolFt);
  CHECK((a.position_ecef_m - b.position_ecef_m).norm() / kFt < kAltTolFt);
}

void check_attitude(const fdm::ModelState& a, const fdm::ModelState& b) {
  // The angle of the rotation between the two attitudes, and the Euler angles themselves.
  CHECK(a.q_ned_from_body.angularDistance(b.q_ned_from_body) < kAttTolRad);
  CHECK(std::abs(a.phi_rad - b.phi_rad) < kAttTolRad);
  CHECK(std::abs(a.theta_rad - b.theta_rad) < kAttTolRad);
  CHECK(std::abs(std::remainder(a.psi_rad - b.psi_rad, 2 * fdm::units::kPi)) < kAttTolRad);
}

void check_motion(const fdm::ModelState& a, const fdm::ModelState& b) {
  CHECK((a.velocity_ned_m_s - b.velocity_ned_m_s).norm() / kFt < kVelTolFtS);
  CHECK((a.velocity_body_m_s - b.velocity_body_m_s).norm() / kFt < kVelTolFtS);
  CHECK((a.body_rates_rad_s - b.body_rates_rad_s).norm() < kRateTolRadS);
  CHECK((a.body_rates_inertial_rad_s - b.body_rates_inertial_rad_s).norm() < kRateTolRadS);
}

void check_same(const fdm::ModelState& a, const fdm::ModelState& b) {
  check_position(a, b);
  check_attitude(a, b);
  check_motion(a, b);
}

std::string v2(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"2.0\">\n" + body + "</initialize>\n";
}
std::string v1(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"1.0\">\n" + body + "</initialize>\n";
}

// Captures libfdm's log while alive.
struct LogCapture {
  std::vector<std::string> lines;
  std::mutex mutex;
  LogCapture() {
    fdm::set_log_sink([this](fdm::LogLevel, const std::string& m) {
      std::lock_guard<std::mutex> lock(mutex);
      lines.push_back(m);
    });
  }
  ~LogCapture() { fdm::set_log_sink({}); }
  bool has(const std::string& a, const std::string& b) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& l : lines) {
      if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
    }
    return false;
  }
};

}  // namespace

TEST_CASE(
    "init v2: geodetic position, local orientation, body velocity and rates equal the v1 file "
    "(1e-6 deg, 0.01 ft, 1e-6 ft/s, 1e-9 rad)",
    "[fdm][initfile]") {
  const std::string v1_body = R"(  <latitude unit="DEG" type="geodetic"> 47.25 </latitude>
  <longitude unit="DEG"> 8.5 </longitude>
  <altitude unit="FT"> 4500 </altitude>
  <ubody unit="FT/SEC"> 170 </ubody> <vbody unit="FT/SEC"> -3 </vbody> <wbody unit="FT/SEC"> 9 </wbody>
  <phi unit="DEG"> 12 </phi> <theta unit="DEG"> 3 </theta> <psi unit="DEG"> 250 </psi>
  <p unit="DEG/SEC"> 2 </p> <q unit="DEG/SEC"> -1 </q> <r unit="DEG/SEC"> 0.5 </r>
)";
  const fdm::ModelState ref = state_from(write("geod_v1.xml", v1(v1_body)));
  SECTION("frame=ECEF with type=geodetic, altitudeMSL") {
    const fdm::ModelState s = state_from(write("geod_ecef.xml", v2(R"(
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 47.25 </latitude>
    <longitude unit="DEG"> 8.5 </longitude>
    <altitudeMSL unit="FT"> 4500 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL"> <roll> 12 </roll> <pitch> 3 </pitch> <yaw> 250 </yaw> </orientation>
  <velocity unit="FT/SEC" frame="BODY"> <x> 170 </x> <y> -3 </y> <z> 9 </z> </velocity>
  <attitude_rate unit="DEG/SEC" frame="BODY"> <x> 2 </x> <y> -1 </y> <z> 0.5 </z> </attitude_rate>
)")));
    check_same(s, ref);
  }
  SECTION("frame=geodetic, SI units, x/y/z names for the Euler angles, altitude") {
    const fdm::ModelState s = state_from(write("geod_geod.xml", v2(R"(
  <position frame="geodetic">
    <latitude unit="RAD"> )" + num(47.25 * kDeg) + R"( </latitude>
    <longitude unit="DEG"> 8.5 </longitude>
    <altitude unit="M"> )" + num(4500 * kFt) + R"( </altitude>
  </position>
  <orientation unit="RAD" frame="local"> <x> )" + num(12 * kDeg) + "</x> <y>" +
                                                                   num(3 * kDeg) + "</y> <z>" + num(250 * kDeg) +
                                                                   R"(</z> </orientation>
  <velocity unit="M/S" frame="body"> <x> )" + num(170 * kFt) + "</x> <y>" +
                                                                   num(-3 * kFt) + "</y> <z>" + num(9 * kFt) +
                                                                   R"(</z> </velocity>
  <attitude_rate unit="RAD/SEC" frame="body"> <x> )" + num(2 * kDeg) +
                                                                   "</x> <y>" + num(-1 * kDeg) + "</y> <z>" +
                                                                   num(0.5 * kDeg) + R"(</z> </attitude_rate>
)")));
    check_same(s, ref);
  }
}

TEST_CASE(
    "init v2: geocentric latitude (frame geocentric, or ECEF's default) equals v1's geocentric "
    "latitude (1e-6 deg, 0.01 ft)",
    "[fdm][initfile]") {
  const fdm::ModelState ref = state_from(write("geoc_v1.xml", v1(R"(  <latitude unit="DEG"> -33.5 </latitude>
  <longitude unit="DEG"> 151.2 </longitude> <altitude unit="FT"> 2000 </altitude>
  <vnorth> 100 </vnorth> <veast> 50 </veast> <vdown> -4 </vdown>
)")));
  // Sanity: the geocentric latitude really was taken as geocentric (0.18 deg apart at 33.5 S).
  CHECK(std::abs(ref.latitude_geod_rad / kDeg + 33.5) > 0.1);
  for (const char* position :
       {R"(<position frame="ECEF"> <latitude unit="DEG"> -33.5 </latitude>)",
        R"(<position frame="geocentric"> <latitude unit="DEG"> -33.5 </latitude>)",
        R"(<position frame="ECEF"> <latitude unit="DEG" type="geocentric"> -33.5 </latitude>)"}) {
    INFO(position);
    const std::string body = std::string("  ") + position + R"(
    <longitude unit="DEG"> 151.2 </longitude> <altitudeMSL unit="FT"> 2000 </altitudeMSL> </position>
  <velocity frame="local"> <x> 100 </x> <y> 50 </y> <z> -4 </z> </velocity>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)";
    check_same(state_from(write("geoc_v2.xml", v2(body))), ref);
  }
}

TEST_CASE("init v2: altitudeAGL above <elevation> equals v1's elevation + altitudeAGL (0.01 ft)", "[fdm][initfile]") {
  const fdm::ModelState ref =
      state_from(write("agl_v1.xml", v1(R"(  <latitude unit="DEG" type="geodetic"> 46 </latitude>
  <longitude unit="DEG"> 7 </longitude> <elevation unit="FT"> 1800 </elevation>
  <altitudeAGL unit="FT"> 700 </altitudeAGL> <ubody> 150 </ubody>
)")));
  const fdm::ModelState s =
      state_from(write("agl_v2.xml", v2(R"(  <elevation unit="M"> )" + num(1800 * kFt) + R"( </elevation>
  <position frame="ECEF"> <latitude unit="DEG" type="geod"> 46 </latitude> <longitude unit="DEG"> 7 </longitude>
    <altitudeAGL unit="FT"> 700 </altitudeAGL> </position>
  <velocity frame="body"> <x> 150 </x> </velocity>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)")));
  check_same(s, ref);
  CHECK(std::abs(s.altitude_msl_m / kFt - 2500.0) < kAltTolFt);
  CHECK(std::abs(s.altitude_agl_m / kFt - 700.0) < kAltTolFt);
  // <altitude> is above the elevation too, in both versions (the reference JSBSim 2020.3 flies
  // a v1 file with elevation 1000 ft and altitude 2000 ft at h-sl-ft 3000).
  const fdm::ModelState a1 = state_from(write("alt_v1.xml", v1(R"(  <latitude unit="DEG" type="geodetic"> 46 </latitude>
  <longitude unit="DEG"> 7 </longitude> <elevation unit="FT"> 1800 </elevation>
  <altitude unit="FT"> 700 </altitude> <ubody> 150 </ubody>
)")));
  check_same(a1, ref);
  const fdm::ModelState a2 = state_from(write("alt_v2.xml", v2(R"(  <elevation> 1800 </elevation>
  <position frame="geodetic"> <latitude unit="DEG"> 46 </latitude> <longitude unit="DEG"> 7 </longitude>
    <altitude> 700 </altitude> </position>
  <velocity frame="body"> <x> 150 </x> </velocity>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)")));
  check_same(a2, ref);
}

TEST_CASE("init v2: radius with geocentric or geodetic latitude (analytic, 0.01 ft, 1e-6 deg)", "[fdm][initfile]") {
  const double R_m = 6380000.0;
  SECTION("geocentric: the ECEF point R (cos lat cos lon, cos lat sin lon, sin lat)") {
    const fdm::ModelState s = state_from(write("radius_gc.xml", v2(R"(  <position frame="ECEF">
    <latitude unit="DEG"> 30 </latitude> <longitude unit="DEG"> -120 </longitude> <radius unit="M"> 6380000 </radius>
  </position>
)")));
    const double lat = 30 * kDeg, lon = -120 * kDeg;
    const Eigen::Vector3d r(R_m * std::cos(lat) * std::cos(lon), R_m * std::cos(lat) * std::sin(lon),
                            R_m * std::sin(lat));
    CHECK((s.position_ecef_m - r).norm() / kFt < kAltTolFt);
    const fdm::GeodeticPosition g = fdm::geodetic_from_ecef(r);
    CHECK(std::abs(s.latitude_geod_rad - g.lat_rad) / kDeg < kPosTolDeg);
    CHECK(std::abs(s.altitude_msl_m - g.alt_m) / kFt < kAltTolFt);
  }
  SECTION("geodetic: latitude kept, distance from the centre R") {
    const fdm::ModelState s = state_from(write("radius_gd.xml", v2(R"(  <position frame="geodetic">
    <latitude unit="DEG"> 30 </latitude> <longitude unit="DEG"> -120 </longitude> <radius unit="FT"> )" +
                                                                   num(R_m / kFt) + R"( </radius>
  </position>
)")));
    CHECK(std::abs(s.position_ecef_m.norm() - R_m) / kFt < kAltTolFt);
    CHECK(std::abs(s.latitude_geod_rad / kDeg - 30.0) < kPosTolDeg);
    CHECK(std::abs(s.longitude_rad / kDeg + 120.0) < kPosTolDeg);
  }
}

TEST_CASE(
    "init v2: ECEF x, y, z equal the v1 file at the geodetic point of that position "
    "(1e-6 deg, 0.01 ft)",
    "[fdm][initfile]") {
  const Eigen::Vector3d r_ft(13900000.0, 3000000.0, 15400000.0);  // about 23 km up at 47.6 N
  const fdm::GeodeticPosition g = fdm::geodetic_from_ecef(r_ft * kFt);
  const fdm::ModelState ref =
      state_from(write("ecef_v1.xml", v1("  <latitude unit=\"RAD\" type=\"geodetic\"> " + num(g.lat_rad) +
                                         " </latitude>\n  <longitude unit=\"RAD\"> " + num(g.lon_rad) +
                                         " </longitude>\n  <altitude unit=\"M\"> " + num(g.alt_m) + " </altitude>\n")));
  const fdm::ModelState s = state_from(write("ecef_v2.xml", v2(R"(  <position frame="ECEF" unit="FT">
    <x> 13900000 </x> <y> 3000000 </y> <z> 15400000 </z> </position>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)")));
  check_same(s, ref);
  CHECK((s.position_ecef_m - r_ft * kFt).norm() / kFt < kAltTolFt);
}

TEST_CASE("init v2: ECI x, y, z are rotated by planet_position_angle into ECEF (analytic, 0.01 ft)",
          "[fdm][initfile]") {
  const Eigen::Vector3d r_eci_m(4.0e6, 3.0e6, 3.95e6);  // about 2 km up
  for (double epa_deg : {0.0, 30.0, -135.0}) {
    INFO("planet_position_angle " << epa_deg << " deg");
    const fdm::ModelState s =
        state_from(write("eci_v2.xml", v2("  <planet_position_angle unit=\"DEG\"> " + num(epa_deg) +
                                          R"( </planet_position_angle>
  <position frame="ECI" unit="M"> <x> 4.0e6 </x> <y> 3.0e6 </y> <z> 3.95e6 </z> </position>
)")));
    // ECEF = ECI turned back by the angle about z.
    const double a = epa_deg * kDeg;
    const Eigen::Vector3d expected(std::cos(a) * r_eci_m.x() + std::sin(a) * r_eci_m.y(),
                                   -std::sin(a) * r_eci_m.x() + std::cos(a) * r_eci_m.y(), r_eci_m.z());
    CHECK((s.position_ecef_m - expected).norm() / kFt < kAltTolFt);
  }
}

TEST_CASE("init v2: orientation in ECEF and ECI axes (analytic, 1e-9 rad)", "[fdm][initfile]") {
  const std::string pos = R"(  <position frame="geodetic"> <latitude unit="DEG"> 0 </latitude>
    <longitude unit="DEG"> 0 </longitude> <altitudeMSL unit="FT"> 3000 </altitudeMSL> </position>
)";
  SECTION("at 0 N 0 E a pitch of -80 deg about ECEF's y axis is a 10 deg nose-up attitude heading north") {
    const fdm::ModelState s = state_from(write("orient_ecef0.xml", v2(pos + R"(
  <orientation unit="DEG" frame="ECEF"> <roll> 0 </roll> <pitch> -80 </pitch> <yaw> 0 </yaw> </orientation>
)")));
    CHECK(std::abs(s.theta_rad - 10 * kDeg) < kAttTolRad);
    CHECK(std::abs(s.phi_rad) < kAttTolRad);
    CHECK(std::abs(s.psi_rad) < kAttTolRad);
  }
  SECTION("anywhere: R_ned_from_body = R_ned_from_ecef * R(roll, pitch, yaw), same as the v1 Euler angles") {
    const double lat = 52.0 * kDeg, lon = -4.0 * kDeg;
    const Eigen::Matrix3d R_ned_b = fdm::R_ecef_from_ned(lat, lon).transpose() * rot(20 * kDeg, 35 * kDeg, -70 * kDeg);
    const Eigen::Vector3d e = euler_of(R_ned_b);
    const std::string where =
        R"(<latitude unit="DEG" type="geodetic"> 52 </latitude> <longitude unit="DEG"> -4 </longitude>)";
    const fdm::ModelState ref =
        state_from(write("orient_v1.xml", v1("  " + where +
                                             "\n  <altitude> 3000 </altitude>\n"
                                             "  <phi unit=\"RAD\">" +
                                             num(e.x()) + "</phi> <theta unit=\"RAD\">" + num(e.y()) +
                                             "</theta> <psi unit=\"RAD\">" + num(e.z()) + "</psi>\n")));
    const std::string body = "  <position frame=\"ECEF\"> " + where + R"( <altitudeMSL> 3000 </altitudeMSL> </position>
  <orientation unit="DEG" frame="ECEF"> <roll> 20 </roll> <pitch> 35 </pitch> <yaw> -70 </yaw> </orientation>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)";
    check_same(state_from(write("orient_ecef.xml", v2(body))), ref);
    // ECI at planet_position_angle 25 deg: the yaw about z is 25 deg larger than ECEF's.
    const std::string eci =
        "  <planet_position_angle unit=\"DEG\"> 25 </planet_position_angle>\n  <position frame=\"ECEF\"> " + where +
        R"( <altitudeMSL> 3000 </altitudeMSL> </position>
  <orientation unit="DEG" frame="ECI"> <roll> 20 </roll> <pitch> 35 </pitch> <yaw> -45 </yaw> </orientation>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)";
    check_same(state_from(write("orient_eci.xml", v2(eci))), ref);
  }
}

TEST_CASE("init v2: velocity in local, ECEF and ECI frames (v1 vnorth/veast/vdown, 1e-6 ft/s)", "[fdm][initfile]") {
  // At 0 N 0 E, level heading north: ECEF x is up, y east, z north.
  const std::string pos =
      R"(  <position frame="ECEF"> <latitude type="geodetic"> 0 </latitude> <longitude> 0 </longitude>
    <altitudeMSL unit="FT"> 5000 </altitudeMSL> </position>
  <orientation unit="DEG" frame="local"> <yaw> 30 </yaw> <pitch> 2 </pitch> </orientation>
  <attitude_rate frame="body"> <x> 0 </x> </attitude_rate>
)";
  const fdm::ModelState ref =
      state_from(write("vel_v1.xml", v1(R"(  <latitude type="geodetic"> 0 </latitude> <longitude> 0 </longitude>
  <altitude> 5000 </altitude> <psi unit="DEG"> 30 </psi> <theta unit="DEG"> 2 </theta>
  <vnorth> 150 </vnorth> <veast> 80 </veast> <vdown> 6 </vdown>
)")));
  SECTION("local (north, east, down)") {
    check_same(state_from(write(
                   "vel_local.xml",
                   v2(pos + R"(  <velocity unit="FT/SEC" frame="local"> <x> 150 </x> <y> 80 </y> <z> 6 </z> </velocity>
)"))),
               ref);
  }
  SECTION("ECEF (x up, y east, z north here)") {
    check_same(state_from(write("vel_ecef.xml",
                                v2(pos + R"(  <velocity frame="ECEF"> <x> -6 </x> <y> 80 </y> <z> 150 </z> </velocity>
)"))),
               ref);
  }
  SECTION("ECI: the Earth's surface speed omega (a + h) east is added") {
    const double omega = fdm::kWgs84RotationRate_rad_s;  // light_aircraft has no <planet>
    const double r_ft = (fdm::kWgs84SemiMajorAxis_m + 5000 * kFt) / kFt;
    check_same(state_from(write("vel_eci.xml", v2(pos + "  <velocity frame=\"ECI\"> <x> -6 </x> <y> " +
                                                  num(80 + omega * r_ft) + " </y> <z> 150 </z> </velocity>\n"))),
               ref);
  }
  SECTION("knots in local") {
    const double kt = 3600.0 / 1852.0 * kFt;  // kt per ft/s
    check_same(state_from(write("vel_kts.xml",
                                v2(pos + "  <velocity unit=\"KTS\" frame=\"local\"> <x> " + num(150 * kt) +
                                   " </x> <y> " + num(80 * kt) + " </y> <z> " + num(6 * kt) + " </z> </velocity>\n"))),
               ref);
  }
}

TEST_CASE("init v2: attitude_rate in local, ECEF and ECI frames, and its default (v1 p, q, r, 1e-9 rad/s)",
          "[fdm][initfile]") {
  const double lat = 40 * kDeg, h = 6000 * kFt;
  const Eigen::Vector3d v_ned_fps(160, -40, 3);
  const Eigen::Matrix3d R_ned_b = rot(5 * kDeg, 4 * kDeg, 100 * kDeg);
  const Eigen::Matrix3d R_ecef_ned = fdm::R_ecef_from_ned(lat, 0.0);
  // Transport rate of the local frame (relative to ECEF, NED components) on WGS-84.
  const double M = fdm::meridian_radius_m(lat), N = fdm::prime_vertical_radius_m(lat);
  const Eigen::Vector3d v = v_ned_fps * kFt;
  const Eigen::Vector3d transport(v.y() / (N + h), -v.x() / (M + h), -v.y() * std::tan(lat) / (N + h));
  const std::string where =
      R"(  <position frame="ECEF"> <latitude unit="DEG" type="geodetic"> 40 </latitude> <longitude> 0 </longitude>
    <altitudeMSL unit="FT"> 6000 </altitudeMSL> </position>
  <orientation unit="DEG" frame="local"> <roll> 5 </roll> <pitch> 4 </pitch> <yaw> 100 </yaw> </orientation>
  <velocity frame="local"> <x> 160 </x> <y> -40 </y> <z> 3 </z> </velocity>
)";
  auto v1_with_rates = [&](const Eigen::Vector3d& pqr) {
    return state_from(
        write("rate_v1.xml", v1(R"(  <latitude unit="DEG" type="geodetic"> 40 </latitude> <longitude> 0 </longitude>
  <altitude> 6000 </altitude> <phi unit="DEG"> 5 </phi> <theta unit="DEG"> 4 </theta> <psi unit="DEG"> 100 </psi>
  <vnorth> 160 </vnorth> <veast> -40 </veast> <vdown> 3 </vdown>
  <p> )" + num(pqr.x()) + " </p> <q> " +
                                num(pqr.y()) + " </q> <r> " + num(pqr.z()) + " </r>\n")));
  };
  const Eigen::Vector3d w(0.02, -0.03, 0.05);  // rad/s
  const std::string w_xyz = "<x> " + num(w.x()) + " </x> <y> " + num(w.y()) + " </y> <z> " + num(w.z()) + " </z>";
  SECTION("no <attitude_rate>: no rotation relative to the local frame (JSBSim's default)") {
    const fdm::ModelState s = state_from(write("rate_none.xml", v2(where)));
    check_same(s, v1_with_rates(R_ned_b.transpose() * transport));
    CHECK(s.body_rates_rad_s.norm() > 1e-6);  // the transport rate is there: ~2.5e-5 rad/s
  }
  SECTION("local") {
    check_same(state_from(write("rate_local.xml",
                                v2(where + "  <attitude_rate frame=\"local\"> " + w_xyz + " </attitude_rate>\n"))),
               v1_with_rates(R_ned_b.transpose() * (w + transport)));
  }
  SECTION("ECEF") {
    check_same(state_from(write("rate_ecef.xml",
                                v2(where + "  <attitude_rate frame=\"ECEF\"> " + w_xyz + " </attitude_rate>\n"))),
               v1_with_rates(R_ned_b.transpose() * R_ecef_ned.transpose() * w));
  }
  SECTION("ECI: the Earth's rotation is taken out") {
    const Eigen::Vector3d earth(0, 0, fdm::kWgs84RotationRate_rad_s);
    check_same(state_from(write("rate_eci.xml", v2(where + "  <attitude_rate frame=\"ECI\" unit=\"RAD/SEC\"> " + w_xyz +
                                                   " </attitude_rate>\n"))),
               v1_with_rates(R_ned_b.transpose() * R_ecef_ned.transpose() * (w - earth)));
  }
  SECTION("DEG/SEC in body axes") {
    check_same(
        state_from(
            write("rate_body.xml",
                  v2(where +
                     R"(  <attitude_rate frame="body" unit="DEG/SEC"> <x> 3 </x> <y> -2 </y> <z> 1 </z> </attitude_rate>
)"))),
        v1_with_rates(Eigen::Vector3d(3, -2, 1) * kDeg));
  }
}

TEST_CASE("init v2: running, targetNlf 1 and elevation are read; the fields land where documented", "[fdm][initfile]") {
  const fdm::InitialConditions ic = fdm::load_initial_conditions(write("misc.xml", v2(R"(  <elevation> 1200 </elevation>
  <position frame="ECEF"> <latitude type="geodetic" unit="DEG"> 10 </latitude> <longitude unit="DEG"> 20 </longitude>
    <altitudeAGL> 300 </altitudeAGL> </position>
  <running> -1 </running>
  <running> 0 </running>
  <targetNlf> 1.0 </targetNlf>
)")));
  CHECK(ic.running_engines == std::vector<int>{-1, 0});
  CHECK(ic.terrain_elevation_m == Approx(1200 * kFt).epsilon(1e-12));
  REQUIRE(ic.altitude_agl_m);
  CHECK(*ic.altitude_agl_m == Approx(300 * kFt).epsilon(1e-12));
  CHECK(ic.latitude_geod_rad == Approx(10 * kDeg).epsilon(1e-12));
  REQUIRE(ic.velocity_body_m_s);  // no <velocity>: at rest relative to the Earth
  CHECK(ic.velocity_body_m_s->norm() == 0.0);
  fdm::Model m(aircraft());
  m.set_initial_conditions(ic);
  CHECK(m.property("propulsion/engine/running") == 1.0);
}

TEST_CASE("init v2: a position with only an altitude is at 0 N 0 E, as JSBSim's manual's orbiting ball "
          "(warned; 1e-6 deg, 0.01 ft, 1e-6 ft/s)",
          "[fdm][initfile]") {
  LogCapture log;
  const fs::path f = write("ball.xml", v2(R"(  <position frame="ECEF">
    <altitudeMSL unit="FT"> 600000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL"> <yaw> 90.0 </yaw> </orientation>
  <velocity unit="FT/SEC" frame="BODY"> <x> 24000.0 </x> </velocity>
  <attitude_rate unit="DEG/SEC" frame="ECI"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </attitude_rate>
)"));
  const fdm::ModelState s = state_from(f);
  CHECK(log.has(f.string() + ":3:", "no <latitude>: 0 deg"));
  CHECK(log.has(f.string() + ":3:", "no <longitude>: 0 deg"));
  CHECK(std::abs(s.latitude_geod_rad) / kDeg < kPosTolDeg);
  CHECK(std::abs(s.longitude_rad) / kDeg < kPosTolDeg);
  CHECK(std::abs(s.altitude_msl_m / kFt - 600000.0) < kAltTolFt);
  // Heading east at 24000 ft/s; not turning relative to the stars: the body rates relative to
  // ECEF are minus the Earth's rate, -omega along north, and north is body -y heading east.
  CHECK((s.velocity_ned_m_s / kFt - Eigen::Vector3d(0, 24000, 0)).norm() < 1e-6 * 24000);
  CHECK(s.body_rates_inertial_rad_s.norm() < kRateTolRadS);
  CHECK((s.body_rates_rad_s - Eigen::Vector3d(0, fdm::kWgs84RotationRate_rad_s, 0)).norm() < kRateTolRadS);
}

TEST_CASE("init v2: a vector with none of x, y, z (u, v, w; an empty orientation) reads 0 with a warning, "
          "as JSBSim's triplet reader",
          "[fdm][initfile]") {
  LogCapture log;
  const fs::path f = write("uvw.xml", v2(R"(  <position frame="ECEF"> <latitude> 0 </latitude> <longitude> 0 </longitude>
    <altitudeMSL unit="FT"> 800000.0 </altitudeMSL> </position>
  <orientation unit="DEG" frame="LOCAL"> </orientation>
  <velocity unit="FT/SEC" frame="ECEF">
    <u> 24063.28 </u> <v> 0.0 </v> <w> 0.0 </w>
  </velocity>
)"));
  const fdm::ModelState s = state_from(f);
  const std::string file = f.string();
  CHECK(log.has(file + ":5:", "<orientation> gives no coordinate"));
  CHECK(log.has(file + ":6:", "<velocity> gives no coordinate"));
  CHECK(log.has(file + ":6:", "all three read 0"));
  CHECK(log.has(file + ":7:", "unknown element <u>"));
  // at rest relative to the Earth, level, heading north (JSBSim 2020.3 flies this file at rest)
  CHECK(s.velocity_ned_m_s.norm() < 1e-9);
  CHECK(std::abs(s.phi_rad) < 1e-12);
  CHECK(std::abs(s.theta_rad) < 1e-12);
  CHECK(std::abs(s.psi_rad) < 1e-12);
  CHECK(std::abs(s.altitude_msl_m / kFt - 800000.0) < kAltTolFt);
}

TEST_CASE("init v2: unsupported and version-1 elements are warned about with file and line", "[fdm][initfile]") {
  LogCapture log;
  const fs::path f =
      write("warn.xml", v2(R"(  <position frame="ECEF"> <latitude> 0 </latitude> <longitude> 0 </longitude>
    <altitudeMSL> 100 </altitudeMSL> <bogus> 1 </bogus> </position>
  <vt> 100 </vt>
  <targetNlf> 2.5 </targetNlf>
  <planet_rotation_rate> 0 </planet_rotation_rate>
  <attitude_rate> <x> 1 </x> </attitude_rate>
  <surprise/>
)"));
  const fdm::InitialConditions ic = fdm::load_initial_conditions(f);
  const std::string file = f.string();
  CHECK(log.has(file + ":4:", "unknown element <bogus>"));
  CHECK(log.has(file + ":5:", "<vt> is a version-1"));
  CHECK(log.has(file + ":6:", "<targetNlf> 2.5 is not supported"));
  CHECK(log.has(file + ":7:", "planet_rotation_rate"));
  CHECK(log.has(file + ":8:", "without frame= is ignored"));
  CHECK(log.has(file + ":9:", "unknown element <surprise>"));
  CHECK_FALSE(ic.true_airspeed_m_s);
  REQUIRE(ic.body_rates_local_rad_s);
  CHECK(ic.body_rates_local_rad_s->norm() == 0.0);
}

TEST_CASE("init v2: malformed files throw fdm::XmlError naming file, line and what was expected", "[fdm][initfile]") {
  struct Case {
    const char* what;
    std::string body;
    int line;
    const char* message;
  };
  const std::string pos =
      R"(  <position frame="ECEF"> <latitude> 0 </latitude> <longitude> 0 </longitude> <altitudeMSL> 100 </altitudeMSL> </position>
)";
  const std::vector<Case> cases = {
      {"unknown position frame", R"(  <position frame="NED"> <x> 1 </x> </position>
)",
       3, "unknown frame 'NED' for <position> (expected ECEF, ECI, geodetic, geocentric)"},
      {"no frame", R"(  <position> <x> 1 </x> </position>
)",
       3, "<position> needs a frame= attribute"},
      {"unknown orientation frame", pos + R"(  <orientation frame="wind"> <yaw> 1 </yaw> </orientation>
)",
       4, "unknown frame 'wind' for <orientation> (expected local, ECEF, ECI)"},
      {"unknown velocity frame", pos + R"(  <velocity frame="stability"> <x> 1 </x> </velocity>
)",
       4, "unknown frame 'stability' for <velocity>"},
      {"unknown rate frame", pos + R"(  <attitude_rate frame="wind"> <x> 1 </x> </attitude_rate>
)",
       4, "unknown frame 'wind' for <attitude_rate>"},
      {"missing z", R"(  <position frame="ECEF"> <x> 2.1e7 </x>
    <y> 0 </y> </position>
)",
       3, "<position> is missing its z coordinate"},
      {"missing altitude",
       R"(  <position frame="geodetic"> <latitude> 0 </latitude> <longitude> 0 </longitude> </position>
)",
       3, "missing its altitude"},
      {"two altitudes", R"(  <position frame="geodetic"> <latitude> 0 </latitude> <longitude> 0 </longitude>
    <altitudeMSL> 1 </altitudeMSL>
    <altitudeAGL> 1 </altitudeAGL> </position>
)",
       4, "gives both <altitudeAGL> and <altitudeMSL>"},
      {"both forms", R"(  <position frame="ECEF"> <x> 1 </x> <latitude> 0 </latitude> </position>
)",
       3, "gives both <x>/<y>/<z> and latitude"},
      {"ECI lat/lon", R"(  <position frame="ECI"> <latitude> 0 </latitude> </position>
)",
       3, "takes <x>, <y>, <z>"},
      {"non-number", R"(  <position frame="ECEF">
    <x> 2.1e7 </x> <y> zero </y> <z> 0 </z> </position>
)",
       4, "<y>: expected a number, found 'zero'"},
      {"non-number angle", pos + R"(  <orientation frame="local">
    <yaw> north </yaw> </orientation>
)",
       5, "<yaw>: expected a number, found 'north'"},
      {"roll and x", pos + R"(  <orientation frame="local"> <x> 1 </x>
    <roll> 1 </roll> </orientation>
)",
       5, "gives both <x> and <roll>"},
      {"latitude out of range", R"(  <position frame="ECEF">
    <latitude unit="DEG"> 91 </latitude> <longitude> 0 </longitude> <altitudeMSL> 1 </altitudeMSL> </position>
)",
       4, "latitude must be within -90..90 deg"},
      {"latitude type", R"(  <position frame="ECEF">
    <latitude type="mercator"> 0 </latitude> <longitude> 0 </longitude> <altitudeMSL> 1 </altitudeMSL> </position>
)",
       4, "unknown latitude type 'mercator'"},
      {"contradicting type", R"(  <position frame="geocentric">
    <latitude type="geodetic"> 0 </latitude> <longitude> 0 </longitude> <altitudeMSL> 1 </altitudeMSL> </position>
)",
       4, "contradicts <position frame=\"geocentric\">"},
      {"wrong unit kind", pos + R"(  <velocity frame="body" unit="DEG"> <x> 1 </x> </velocity>
)",
       4, "unit 'DEG' given where a unit convertible to 'M/S' was expected"},
      {"no position", R"(  <orientation frame="local"> <yaw> 1 </yaw> </orientation>
)",
       2, "needs a <position>"},
      {"two positions", pos + pos, 4, "more than one <position>"},
      {"bad running", pos + R"(  <running> 0.5 </running>
)",
       4, "<running> must be -1"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const fs::path f = write("bad.xml", v2(c.body));
    try {
      (void)fdm::load_initial_conditions(f);
      FAIL("accepted: " << c.what);
    } catch (const fdm::XmlError& e) {
      CHECK(e.file() == f.string());
      CHECK(e.line() == c.line);
      CHECK_THAT(e.what(), Catch::Contains(c.message));
    }
  }
  SECTION("versions") {
    for (const char* v : {"3.0", "0.5", "two"}) {
      INFO(v);
      const fs::path f = write("ver.xml", std::string("<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"") +
                                              v + "\">\n" + pos + "</initialize>\n");
      CHECK_THROWS_WITH(fdm::load_initial_conditions(f),
                        Catch::Contains(f.string() + ":2:") && Catch::Contains("version") && Catch::Contains(v));
    }
    // "2" and "2.1" are version 2, "1" version 1.
    CHECK_NOTHROW(
        fdm::load_initial_conditions(write("ver2.xml", "<initialize version=\"2\">\n" + pos + "</initialize>\n")));
    CHECK_NOTHROW(
        fdm::load_initial_conditions(write("ver21.xml", "<initialize version=\"2.1\">\n" + pos + "</initialize>\n")));
    CHECK_NOTHROW(fdm::load_initial_conditions(
        write("ver1.xml", "<initialize version=\"1\">\n<altitude> 10 </altitude>\n</initialize>\n")));
  }
}

TEST_CASE("init v2: set_initial_conditions refuses non-finite v2 fields and leaves the model as it was",
          "[fdm][initfile]") {
  fdm::Model m(aircraft());
  m.set_initial_conditions(
      fdm::load_initial_conditions(test_paths::source_dir() / "data/aircraft/light_aircraft/cruise.xml"));
  const double h0 = m.state().altitude_msl_m;
  fdm::InitialConditions ic;
  ic.position_ecef_m = Eigen::Vector3d(0.0, 0.0, 0.0);
  CHECK_THROWS_WITH(m.set_initial_conditions(ic), Catch::Contains("position_ecef_m is at the planet's centre"));
  ic.position_ecef_m = Eigen::Vector3d(6.4e6, std::nan(""), 0.0);
  CHECK_THROWS_WITH(m.set_initial_conditions(ic), Catch::Contains("position_ecef_m must be finite"));
  ic.position_ecef_m.reset();
  ic.radius_m = -1.0;
  CHECK_THROWS_WITH(m.set_initial_conditions(ic), Catch::Contains("radius_m must be > 0"));
  ic.radius_m.reset();
  ic.q_ecef_from_body = Eigen::Quaterniond(0, 0, 0, 0);
  CHECK_THROWS_WITH(m.set_initial_conditions(ic), Catch::Contains("q_ecef_from_body"));
  ic.q_ecef_from_body.reset();
  ic.body_rates_eci_rad_s = Eigen::Vector3d(INFINITY, 0, 0);
  CHECK_THROWS_WITH(m.set_initial_conditions(ic), Catch::Contains("body_rates_eci_rad_s must be finite"));
  CHECK(m.state().altitude_msl_m == h0);
}

TEST_CASE(
    "init v2: the shipped cruise_v2.xml starts light_aircraft as its v1 cruise.xml does "
    "(1e-6 deg, 0.01 ft, 1e-6 ft/s, 1e-9 rad)",
    "[fdm][initfile]") {
  const fs::path dir = test_paths::source_dir() / "data/aircraft/light_aircraft";
  const fdm::ModelState a = state_from(dir / "cruise_v2.xml");
  // v1 cruise.xml gives vt with gamma 0 and no wind: body velocity (vt, 0, 0), rates zero
  // relative to ECEF; cruise_v2.xml gives the same body velocity and no rate relative to ECEF.
  const fdm::ModelState b = state_from(dir / "cruise.xml");
  check_same(a, b);
}
