// The EO/IR gimbal: stare at a point while the default UAV loiters around it and flies a
// straight pass, pointing error beyond the field of regard, tracking a ground vehicle through a
// crossroads, bad commands refused and counted.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "avsim/payload.hpp"
#include "avsim/players.hpp"
#include "flight_helpers.hpp"
#include "test_paths.hpp"

using namespace avsim_test;

namespace {

constexpr double kGround_m = 400.0;  // flat terrain under the cruise (1000 m MSL): 600 m height

// Distance [m] between two geodetic points (through ECEF).
double distance_m(double lat1, double lon1, double h1, double lat2, double lon2, double h2) {
  return (fdm::ecef_from_geodetic({lat1, lon1, h1}) - fdm::ecef_from_geodetic({lat2, lon2, h2})).norm();
}

// Angle [rad] between the gimbal's LOS and the direction from the vehicle to a point.
double off_axis_rad(const avsim::GimbalStatus& s, const fdm::ModelState& v, double lat, double lon,
                    double alt) {
  const Eigen::Vector3d to = fdm::R_ecef_from_ned(v.latitude_geod_rad, v.longitude_rad).transpose() *
                             (fdm::ecef_from_geodetic({lat, lon, alt}) - v.position_ecef_m);
  return std::atan2(to.normalized().cross(s.los_ned).norm(), to.normalized().dot(s.los_ned));
}

struct PlayerTargets : avsim::TargetSource {
  const avsim::PlayerSet* set{nullptr};
  std::optional<avsim::TargetPosition> find_target(std::string_view id) const override {
    const avsim::Player* p = set->find(id);
    if (p == nullptr) return std::nullopt;
    return avsim::TargetPosition{p->state().latitude_rad, p->state().longitude_rad,
                                 p->state().altitude_m};
  }
};

avsim::GimbalConfig belly_turret() {
  avsim::GimbalConfig c;  // defaults: continuous azimuth, elevation -90..10 deg
  c.max_rate_rad_s = 20.0 * kDeg;
  c.max_acceleration_rad_s2 = 40.0 * kDeg;
  c.mount_body_m = {0.5, 0.0, 0.3};
  return c;
}

avsim::PayloadCommand stare_at(double lat, double lon) {
  avsim::PayloadCommand c;
  c.station = 1;
  c.mode = avsim::GimbalMode::Active;
  c.pointing = avsim::PointingMode::LatLonSlaved;
  c.latitude_rad = lat;
  c.longitude_rad = lon;
  return c;  // altitude NaN: on the terrain
}

}  // namespace

TEST_CASE("gimbal: stare point held within 15 m at 1 km slant range while loitering around it", "[avsim][payload]") {
  auto v = make_vehicle();
  const avsim::Terrain terrain(kGround_m);
  const fdm::ModelState& t0 = v->truth();
  const LocalNe ne(t0.latitude_geod_rad, t0.longitude_rad);
  const double lat = ne.lat_of(1500.0), lon = ne.lon_of(1200.0);
  avsim::LoiterPattern p;
  p.latitude_rad = lat;
  p.longitude_rad = lon;
  p.radius_m = 800.0;  // 600 m above the point: 1000 m slant range
  p.direction = avsim::LoiterDirection::Clockwise;
  REQUIRE(v->command_loiter(p) != avsim::CommandResult::Invalid);
  avsim::PayloadSet payloads({belly_turret()});
  REQUIRE(payloads.command(stare_at(lat, lon), nullptr) == avsim::PayloadCommandResult::Accepted);

  double worst_m = 0.0, max_rate = 0.0, max_bank = 0.0, min_slant = 1e9, max_slant = 0.0;
  int samples = 0;
  fly(*v, 200.0, [&](avsim::Vehicle& veh) {
    payloads.step(0.02, veh.truth(), &terrain, nullptr);
    if (veh.time_s() < 80.0) return;  // capture the loiter first
    const avsim::GimbalStatus& s = payloads.find(1)->status();
    REQUIRE(s.image_valid);
    REQUIRE(std::isfinite(s.image_latitude_rad));
    worst_m = std::max(worst_m, distance_m(s.image_latitude_rad, s.image_longitude_rad,
                                           s.image_altitude_m, lat, lon, kGround_m));
    max_rate = std::max({max_rate, std::abs(s.servo_azimuth_rate_rad_s), std::abs(s.servo_elevation_rate_rad_s)});
    max_bank = std::max(max_bank, std::abs(veh.truth().phi_rad));
    min_slant = std::min(min_slant, s.slant_range_m);
    max_slant = std::max(max_slant, s.slant_range_m);
    ++samples;
  });
  INFO("worst " << worst_m << " m, slant " << min_slant << ".." << max_slant << " m, bank "
                << max_bank / kDeg << " deg, rate " << max_rate / kDeg << " deg/s");
  REQUIRE(samples > 5000);
  CHECK(min_slant > 850.0);
  CHECK(max_slant < 1200.0);
  CHECK(max_bank > 5.0 * kDeg);          // it really turns
  CHECK(max_rate <= 20.0 * kDeg + 1e-9);  // rate limit in force
  CHECK(worst_m < 15.0);
}

TEST_CASE("gimbal: stare point held within 15 m on a straight pass at 1 km closest slant range", "[avsim][payload]") {
  auto v = make_vehicle();  // north at 41.7 m/s, 1000 m MSL
  const avsim::Terrain terrain(kGround_m);
  const fdm::ModelState& t0 = v->truth();
  const LocalNe ne(t0.latitude_geod_rad, t0.longitude_rad);
  const double lat = ne.lat_of(2500.0), lon = ne.lon_of(800.0);  // 800 m abeam, 600 m below
  avsim::PayloadSet payloads({belly_turret()});
  REQUIRE(payloads.command(stare_at(lat, lon), nullptr) == avsim::PayloadCommandResult::Accepted);
  double worst_m = 0.0, min_slant = 1e9, max_rate = 0.0;
  int samples = 0;
  fly(*v, 110.0, [&](avsim::Vehicle& veh) {
    payloads.step(0.02, veh.truth(), &terrain, nullptr);
    const avsim::GimbalStatus& s = payloads.find(1)->status();
    max_rate = std::max({max_rate, std::abs(s.servo_azimuth_rate_rad_s), std::abs(s.servo_elevation_rate_rad_s)});
    if (veh.time_s() < 10.0) return;  // slew from the stow position first
    REQUIRE(s.image_valid);
    worst_m = std::max(worst_m, distance_m(s.image_latitude_rad, s.image_longitude_rad,
                                           s.image_altitude_m, lat, lon, kGround_m));
    min_slant = std::min(min_slant, s.slant_range_m);
    ++samples;
  });
  INFO("worst " << worst_m << " m, closest slant " << min_slant << " m");
  REQUIRE(samples >= 4990);
  CHECK(min_slant == Approx(1000.0).margin(40.0));
  CHECK(max_rate <= 20.0 * kDeg + 1e-9);
  CHECK(worst_m < 15.0);
}

TEST_CASE("gimbal: a stare point leaving the field of regard is reported with its pointing error", "[avsim][payload]") {
  auto v = make_vehicle();
  const avsim::Terrain terrain(kGround_m);
  const fdm::ModelState& t0 = v->truth();
  const LocalNe ne(t0.latitude_geod_rad, t0.longitude_rad);
  const double lat = ne.lat_of(2000.0), lon = ne.lon_of(800.0);
  avsim::GimbalConfig cfg = belly_turret();
  cfg.min_azimuth_rad = -120.0 * kDeg;  // a forward-looking turret: cannot look behind
  cfg.max_azimuth_rad = 120.0 * kDeg;
  avsim::PayloadSet payloads({cfg});
  REQUIRE(payloads.command(stare_at(lat, lon), nullptr) == avsim::PayloadCommandResult::Accepted);
  bool was_valid = false, left = false;
  double worst_err_mismatch = 0.0, max_err = 0.0, worst_valid_m = 0.0;
  fly(*v, 120.0, [&](avsim::Vehicle& veh) {
    payloads.step(0.02, veh.truth(), &terrain, nullptr);
    const avsim::GimbalStatus& s = payloads.find(1)->status();
    REQUIRE(std::isfinite(s.pointing_error_rad));
    if (veh.time_s() < 10.0) return;
    if (!s.outside_field_of_regard) {
      REQUIRE_FALSE(left);  // once behind, it stays behind
      REQUIRE(s.image_valid);
      was_valid = true;
      worst_valid_m = std::max(worst_valid_m, distance_m(s.image_latitude_rad, s.image_longitude_rad,
                                                         s.image_altitude_m, lat, lon, kGround_m));
      return;
    }
    left = true;
    CHECK_FALSE(s.image_valid);
    // The reported error is the true angle between the LOS and the direction to the point
    // (within the mount offset's parallax and one step of the vehicle's motion).
    const double truth = off_axis_rad(s, veh.truth(), lat, lon, kGround_m);
    worst_err_mismatch = std::max(worst_err_mismatch, std::abs(truth - s.pointing_error_rad));
    max_err = std::max(max_err, s.pointing_error_rad);
    CHECK(std::abs(std::abs(s.azimuth_rad) - 120.0 * kDeg) < 1e-6);  // at the stop
  });
  REQUIRE(was_valid);
  REQUIRE(left);
  CHECK(worst_valid_m < 15.0);
  CHECK(max_err > 45.0 * kDeg);  // the point ends well behind the limit
  CHECK(worst_err_mismatch < 0.2 * kDeg);
}

TEST_CASE("gimbal: a ground vehicle at 15 m/s turning at a crossroads stays inside the narrowest FOV", "[avsim][payload]") {
  auto v = make_vehicle();
  auto terrain = std::make_shared<const avsim::Terrain>(kGround_m);
  const fdm::ModelState& t0 = v->truth();
  const LocalNe ne(t0.latitude_geod_rad, t0.longitude_rad);
  const double xlat = ne.lat_of(1500.0), xlon = ne.lon_of(1200.0);  // the crossroads
  avsim::LoiterPattern p;
  p.latitude_rad = xlat;
  p.longitude_rad = xlon;
  p.radius_m = 800.0;
  REQUIRE(v->command_loiter(p) != avsim::CommandResult::Invalid);
  avsim::PlayerSet players;
  players.set_terrain(terrain);
  avsim::PlayerSetup truck;
  truck.id = "truck-1";
  truck.identity = "truck";
  truck.side = avsim::Side::Hostile;
  truck.kind = avsim::PlayerKind::GroundVehicle;
  truck.height_agl_m = 1.5;
  // West-east road to the crossroads, then north: 1500 m then 2500 m at 15 m/s, starting at 80 s.
  truck.route = {{xlat, ne.lon_of(1200.0 - 1500.0), 0.0}, {xlat, xlon, 0.0}, {ne.lat_of(4000.0), xlon, 0.0}};
  truck.speed_m_s = 15.0;
  truck.start_s = 80.0;
  truck.turn_radius_m = 30.0;  // the corner is an arc (continuous track), 7.5 m/s2 at 15 m/s
  players.add(truck);
  PlayerTargets targets;
  targets.set = &players;
  avsim::PayloadSet payloads({belly_turret()});
  avsim::PayloadCommand c;
  c.mode = avsim::GimbalMode::Active;
  c.pointing = avsim::PointingMode::TargetSlaved;
  c.target_id = "truck-1";
  c.eo_hfov_rad = payloads.find(1)->config().eo.min_hfov_rad;  // zoomed fully in
  REQUIRE(payloads.command(c, &targets) == avsim::PayloadCommandResult::Accepted);
  const avsim::CameraConfig& eo = payloads.find(1)->config().eo;
  const avsim::CameraConfig& ir = payloads.find(1)->config().ir;
  const double narrowest_half_rad = 0.5 * std::min(eo.min_hfov_rad * eo.aspect, ir.min_hfov_rad * ir.aspect);
  double worst_rad = 0.0, max_range = 0.0;
  bool turned = false;
  fly(*v, 280.0, [&](avsim::Vehicle& veh) {
    players.step(0.02);
    payloads.step(0.02, veh.truth(), terrain.get(), &targets);
    const avsim::PlayerState& ts = players.find("truck-1")->state();
    if (ts.leg == 1) turned = true;
    if (veh.time_s() < 80.0) return;
    const avsim::GimbalStatus& s = payloads.find(1)->status();
    REQUIRE(s.image_valid);
    REQUIRE_FALSE(s.target_lost);
    // The target's centre seen from the gimbal (mount offset included through the LOS origin:
    // use the image centre's line, i.e. compare directions from the vehicle CG; the 0.6 m
    // mount offset is < 0.04 deg at 1 km).
    worst_rad = std::max(worst_rad, off_axis_rad(s, veh.truth(), ts.latitude_rad, ts.longitude_rad, ts.altitude_m));
    max_range = std::max(max_range, s.slant_range_m);
  });
  const avsim::PlayerState& ts = players.find("truck-1")->state();
  INFO("worst off-axis " << worst_rad / kDeg << " deg (half narrowest FOV " << narrowest_half_rad / kDeg
                         << " deg), range up to " << max_range << " m");
  REQUIRE(turned);
  CHECK(ts.finished == false);
  CHECK(std::abs(wrap_pi(ts.heading_rad)) < 1e-6);  // driving north after the crossroads
  CHECK(worst_rad < narrowest_half_rad);
  CHECK(std::abs(payloads.find(1)->status().eo_hfov_rad - eo.min_hfov_rad) < 1e-12);
}

TEST_CASE("gimbal: bad commands are refused, counted, and change nothing", "[avsim][payload]") {
  auto v = make_vehicle();
  const avsim::Terrain terrain(kGround_m);
  avsim::GimbalConfig cfg = belly_turret();
  cfg.min_azimuth_rad = -120.0 * kDeg;
  cfg.max_azimuth_rad = 120.0 * kDeg;
  avsim::PayloadSet payloads({cfg});
  avsim::PlayerSet players;
  PlayerTargets targets;
  targets.set = &players;
  avsim::PayloadCommand good;
  good.mode = avsim::GimbalMode::Active;
  good.pointing = avsim::PointingMode::AngleRelative;
  good.azimuth_rad = 30.0 * kDeg;
  good.elevation_rad = -40.0 * kDeg;
  REQUIRE(payloads.command(good, &targets) == avsim::PayloadCommandResult::Accepted);
  fly(*v, 5.0, [&](avsim::Vehicle& veh) { payloads.step(0.02, veh.truth(), &terrain, &targets); });
  const avsim::GimbalStatus before = payloads.find(1)->status();
  REQUIRE(before.azimuth_rad == Approx(30.0 * kDeg).margin(1e-6));
  REQUIRE(before.elevation_rad == Approx(-40.0 * kDeg).margin(1e-6));
  REQUIRE(before.image_valid);

  avsim::PayloadCommand c = good;
  SECTION("a station that does not exist") {
    c.station = 2;
    CHECK(payloads.command(c, &targets) == avsim::PayloadCommandResult::NoSuchStation);
    CHECK(payloads.refused_commands() == 1);
    CHECK(payloads.last_refusal_text() == "payload station 2: no payload at this station");
  }
  SECTION("pointing outside the field of regard") {
    c.azimuth_rad = 150.0 * kDeg;
    c.mode = avsim::GimbalMode::Standby;  // the whole command is refused: the mode too
    CHECK(payloads.command(c, &targets) == avsim::PayloadCommandResult::OutsideFieldOfRegard);
    CHECK(payloads.find(1)->status().refused_commands == 1);
    CHECK_THAT(payloads.find(1)->status().last_refusal_text,
               Catch::Contains("azimuth 150 deg") && Catch::Contains("outside the field of regard"));
    c.azimuth_rad = 0.0;
    c.elevation_rad = 30.0 * kDeg;
    CHECK(payloads.command(c, &targets) == avsim::PayloadCommandResult::OutsideFieldOfRegard);
    CHECK(payloads.find(1)->status().refused_commands == 2);
  }
  SECTION("tracking an unknown player") {
    c.pointing = avsim::PointingMode::TargetSlaved;
    c.target_id = "ghost";
    CHECK(payloads.command(c, &targets) == avsim::PayloadCommandResult::UnknownTarget);
    CHECK(payloads.find(1)->status().refused_commands == 1);
    CHECK_THAT(payloads.find(1)->status().last_refusal_text, Catch::Contains("'ghost'"));
  }
  SECTION("a FOV outside the zoom range, a slew faster than the gimbal, NaN angles") {
    avsim::PayloadCommand f;
    f.eo_hfov_rad = 0.1 * kDeg;
    CHECK(payloads.command(f, &targets) == avsim::PayloadCommandResult::InvalidValue);
    avsim::PayloadCommand s;
    s.pointing = avsim::PointingMode::SlewRelative;
    s.azimuth_rate_rad_s = 90.0 * kDeg;
    CHECK(payloads.command(s, &targets) == avsim::PayloadCommandResult::InvalidValue);
    avsim::PayloadCommand n;
    n.pointing = avsim::PointingMode::AngleRelative;
    n.azimuth_rad = std::nan("");
    n.elevation_rad = 0.0;
    CHECK(payloads.command(n, &targets) == avsim::PayloadCommandResult::InvalidValue);
    CHECK(payloads.find(1)->status().refused_commands == 3);
  }
  // Nothing else changed: the gimbal flies on exactly as before.
  fly(*v, 1.0, [&](avsim::Vehicle& veh) { payloads.step(0.02, veh.truth(), &terrain, &targets); });
  const avsim::GimbalStatus& after = payloads.find(1)->status();
  CHECK(after.mode == avsim::GimbalMode::Active);
  CHECK(after.pointing == avsim::PointingMode::AngleRelative);
  CHECK(after.azimuth_rad == Approx(30.0 * kDeg).margin(1e-6));
  CHECK(after.elevation_rad == Approx(-40.0 * kDeg).margin(1e-6));
  CHECK(after.eo_hfov_rad == before.eo_hfov_rad);
  CHECK(after.accepted_commands == 1);
  CHECK(after.image_valid);
}

TEST_CASE("gimbal: modes, stabilised slew, rangefinder and airframe mask", "[avsim][payload]") {
  auto v = make_vehicle();
  const avsim::Terrain terrain(kGround_m);
  avsim::GimbalConfig cfg = belly_turret();
  cfg.mask.push_back({-10.0 * kDeg, 10.0 * kDeg, -30.0 * kDeg, -20.0 * kDeg});  // the nose gear
  avsim::PayloadSet payloads({cfg});
  auto run = [&](double s) {
    fly(*v, s, [&](avsim::Vehicle& veh) { payloads.step(0.02, veh.truth(), &terrain, nullptr); });
  };
  const avsim::GimbalStatus& st = payloads.find(1)->status();
  SECTION("standby holds, stowed images nothing") {
    run(1.0);
    CHECK(st.mode == avsim::GimbalMode::Standby);
    CHECK_FALSE(st.image_valid);  // at the stow angles (el 0): looks at the horizon
    avsim::PayloadCommand c;
    c.mode = avsim::GimbalMode::Initialising;
    REQUIRE(payloads.command(c, nullptr) == avsim::PayloadCommandResult::Accepted);
    run(1.0);
    CHECK(st.mode == avsim::GimbalMode::Initialising);
    run(1.2);
    CHECK(st.mode == avsim::GimbalMode::Standby);  // after initialise_s = 2 s
  }
  SECTION("inertial slew keeps the LOS fixed in the local level frame while the vehicle turns") {
    payloads = avsim::PayloadSet({avsim::GimbalConfig{}});  // default rates: 60 deg/s, 120 deg/s2
    const avsim::GimbalStatus& g = payloads.find(1)->status();
    avsim::PayloadCommand c;
    c.mode = avsim::GimbalMode::Active;
    c.pointing = avsim::PointingMode::AngleRelative;
    c.azimuth_rad = 90.0 * kDeg;
    c.elevation_rad = -30.0 * kDeg;
    REQUIRE(payloads.command(c, nullptr) == avsim::PayloadCommandResult::Accepted);
    run(8.0);
    avsim::PayloadCommand s;
    s.pointing = avsim::PointingMode::SlewInertial;  // rates 0: hold the direction in space
    REQUIRE(payloads.command(s, nullptr) == avsim::PayloadCommandResult::Accepted);
    run(0.5);
    const Eigen::Vector3d held = g.los_ned;
    avsim::FlightDirectorCommand fd;
    fd.heading_type = avsim::HeadingCommandType::Heading;
    fd.heading_rad = 60.0 * kDeg;  // turn right 60 deg
    REQUIRE(v->command_flight_director(fd) != avsim::CommandResult::Invalid);
    double worst = 0.0;
    fly(*v, 30.0, [&](avsim::Vehicle& veh) {
      payloads.step(0.02, veh.truth(), &terrain, nullptr);
      worst = std::max(worst, std::atan2(held.cross(g.los_ned).norm(), held.dot(g.los_ned)));
    });
    CHECK(v->truth().psi_rad == Approx(60.0 * kDeg).margin(3.0 * kDeg));
    CHECK(g.azimuth_rad == Approx(30.0 * kDeg).margin(3.0 * kDeg));  // the gimbal turned back
    INFO("worst LOS drift " << worst / kDeg << " deg");
    CHECK(worst < 1.0 * kDeg);
  }
  SECTION("rangefinder range and the airframe mask") {
    avsim::PayloadCommand c;
    c.mode = avsim::GimbalMode::Active;
    c.pointing = avsim::PointingMode::AngleRelative;
    c.azimuth_rad = 0.0;
    c.elevation_rad = -60.0 * kDeg;
    c.laser_firing = true;
    REQUIRE(payloads.command(c, nullptr) == avsim::PayloadCommandResult::Accepted);
    run(5.0);
    REQUIRE(st.range_valid);
    // The LOS is 60 deg below the body axis, i.e. 60 deg - theta below the horizon (wings level),
    // and the range is the mount's height over the flat ground along it.
    const fdm::ModelState& tr = v->truth();
    CHECK(std::asin(st.los_ned.z()) == Approx(60.0 * kDeg - tr.theta_rad).margin(0.3 * kDeg));
    const double mount_down_m = (tr.q_ned_from_body * cfg.mount_body_m).z();
    const double expect = (tr.altitude_msl_m - mount_down_m - kGround_m) / st.los_ned.z();
    CHECK(st.laser_range_m == Approx(expect).margin(0.5));
    CHECK(st.laser_range_m == st.slant_range_m);
    c.elevation_rad = -25.0 * kDeg;  // into the mask
    REQUIRE(payloads.command(c, nullptr) == avsim::PayloadCommandResult::Accepted);
    run(5.0);
    CHECK(st.obstructed);
    CHECK_FALSE(st.image_valid);
    CHECK_FALSE(st.range_valid);
    CHECK(st.laser_range_m == 0.0);
  }
}

TEST_CASE("gimbal: stare on an elevation raster (image centre on the sloping terrain)", "[avsim][payload]") {
  if (!avsim::terrain_files_supported()) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL("libavsim was built without GDAL (libgdal-dev)");
    WARN("SKIPPED: libavsim was built without GDAL (install libgdal-dev: scripts/install-deps)");
    return;
  }
  // 5 x 5 posts 0.01 deg apart from 47.00 N 8.00 E: 400 m + 20 m per 0.001 deg north (a slope
  // of about 10 deg rising north).
  std::ostringstream grid;
  grid << "ncols 5\nnrows 5\nxllcorner 7.995\nyllcorner 46.995\ncellsize 0.01\nNODATA_value -9999\n";
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 5; ++col) grid << 400.0 + 20000.0 * (0.04 - 0.01 * row) << ' ';
    grid << '\n';
  }
  test_paths::ScratchDir dir("avsim_gimbal_raster");
  avsim::TerrainOptions o;
  o.elevation_m = 400.0;
  o.elevation_file = dir.write("slope.asc", grid.str());
  const avsim::Terrain terrain = avsim::Terrain::load(o);
  auto v = make_vehicle();  // 47.0 N 8.0 E, 1000 m, north
  const double lat = 47.01 * kDeg, lon = 8.005 * kDeg;
  const double ground_m = terrain.elevation_m(lat, lon);
  REQUIRE(ground_m == Approx(600.0).margin(0.5));
  avsim::PayloadSet payloads({belly_turret()});
  REQUIRE(payloads.command(stare_at(lat, lon), nullptr) == avsim::PayloadCommandResult::Accepted);
  double worst_m = 0.0;
  fly(*v, 20.0, [&](avsim::Vehicle& veh) {
    payloads.step(0.02, veh.truth(), &terrain, nullptr);
    if (veh.time_s() < 8.0) return;
    const avsim::GimbalStatus& s = payloads.find(1)->status();
    REQUIRE(s.image_valid);
    CHECK(s.image_altitude_m == Approx(terrain.elevation_m(s.image_latitude_rad, s.image_longitude_rad)).margin(0.05));
    worst_m = std::max(worst_m, distance_m(s.image_latitude_rad, s.image_longitude_rad,
                                           s.image_altitude_m, lat, lon, ground_m));
  });
  INFO("worst " << worst_m << " m");
  CHECK(worst_m < 15.0);
}
