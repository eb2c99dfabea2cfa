// avsim::Terrain: flat ground, an elevation raster read through GDAL (an Arc/Info ASCII grid
// written here: GDAL reads GeoTIFF and DTED through the same path), runways from a data file,
// and a vehicle that flies into rising terrain (a reported crash).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "avsim/terrain.hpp"
#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "flight_helpers.hpp"
#include "test_paths.hpp"

using namespace avsim_test;

namespace {

// 5 x 5 posts, 0.01 deg apart, lower-left pixel corner at (46.995, 7.995) deg: post centres at
// 47.000 .. 47.040 N and 8.000 .. 8.040 E. Elevation 400 m + 20 m per 0.001 deg of latitude
// north of 47.0 (a plane rising north), one no-data post.
std::string plane_grid() {
  std::ostringstream s;
  s << "ncols 5\nnrows 5\nxllcorner 7.995\nyllcorner 46.995\ncellsize 0.01\nNODATA_value -9999\n";
  for (int row = 0; row < 5; ++row) {
    const double lat = 47.04 - 0.01 * row;  // row 0 is the northern edge
    for (int col = 0; col < 5; ++col) {
      if (row == 4 && col == 4) {
        s << "-9999 ";
      } else {
        s << 400.0 + 20000.0 * (lat - 47.0) << ' ';
      }
    }
    s << '\n';
  }
  return s.str();
}

bool gdal_or_skip() {
  if (avsim::terrain_files_supported()) return true;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") FAIL("libavsim was built without GDAL (libgdal-dev)");
  WARN("SKIPPED: libavsim was built without GDAL (install libgdal-dev: scripts/install-deps)");
  return false;
}

}  // namespace

TEST_CASE("flat terrain: the configured elevation everywhere; bad options are refused naming the "
          "slot", "[avsim][terrain]") {
  const avsim::Terrain t(420.0);
  CHECK(t.elevation_m(47.0 * kDeg, 8.0 * kDeg) == 420.0);
  CHECK(t.elevation_m(-10.0 * kDeg, 100.0 * kDeg) == 420.0);
  CHECK(t.covers(0.0, 0.0));
  CHECK_FALSE(t.has_raster());
  CHECK(avsim::Terrain().elevation_m(0.1, 0.1) == 0.0);
  CHECK_THROWS_WITH(avsim::Terrain(12000.0), Catch::Contains("elevation_m = 12000"));
  avsim::TerrainOptions o;
  o.offset_m = 500.0;
  CHECK_THROWS_WITH(avsim::Terrain::load(o), Catch::Contains("offset_m = 500"));
}

TEST_CASE("an elevation raster is interpolated between its posts, flat outside and at no-data",
          "[avsim][terrain]") {
  if (!gdal_or_skip()) return;
  test_paths::ScratchDir dir("avsim_terrain");
  avsim::TerrainOptions o;
  o.elevation_m = 380.0;
  o.elevation_file = dir.write("plane.asc", plane_grid());
  const avsim::Terrain t = avsim::Terrain::load(o);
  CHECK(t.has_raster());
  // On posts, between posts (bilinear on a plane: exact), and east-west it does not change.
  CHECK(t.elevation_m(47.0 * kDeg, 8.0 * kDeg) == Approx(400.0).margin(1e-3));
  CHECK(t.elevation_m(47.02 * kDeg, 8.01 * kDeg) == Approx(800.0).margin(1e-3));
  CHECK(t.elevation_m(47.0137 * kDeg, 8.0234 * kDeg) == Approx(674.0).margin(1e-2));
  CHECK(t.elevation_m(47.03 * kDeg, 8.0 * kDeg) == Approx(t.elevation_m(47.03 * kDeg, 8.03 * kDeg)).margin(1e-6));
  // Outside the posts: the flat elevation.
  CHECK_FALSE(t.covers(46.99 * kDeg, 8.0 * kDeg));
  CHECK(t.elevation_m(46.99 * kDeg, 8.0 * kDeg) == 380.0);
  CHECK(t.elevation_m(47.1 * kDeg, 8.02 * kDeg) == 380.0);
  // The square touching the no-data post (south-east corner) is flat too.
  CHECK(t.elevation_m(47.005 * kDeg, 8.035 * kDeg) == 380.0);
  // A geoid offset shifts every raster value.
  o.offset_m = 48.0;
  CHECK(avsim::Terrain::load(o).elevation_m(47.02 * kDeg, 8.01 * kDeg) == Approx(848.0).margin(1e-3));

  // A file that is not there, or not a raster: an error naming it.
  o.elevation_file = dir.path / "missing.tif";
  CHECK_THROWS_WITH(avsim::Terrain::load(o), Catch::Contains("missing.tif") && Catch::Contains("no such file"));
  o.elevation_file = dir.write("junk.tif", "not a raster");
  CHECK_THROWS_WITH(avsim::Terrain::load(o), Catch::Contains("junk.tif"));
}

TEST_CASE("runways come from a data file; bad ones are refused naming file, runway and key, and a "
          "runway outside the terrain file is refused", "[avsim][terrain]") {
  test_paths::ScratchDir dir("avsim_runways");
  const auto good = dir.write("field.json", R"({
    // two runways of one strip
    "runways": [
      { "name": "09", "threshold": { "latitude_deg": 47.01, "longitude_deg": 8.005 },
        "heading_deg": 90, "length_m": 800, "width_m": 20, "elevation_m": 600 },
      { "name": "27", "threshold": { "latitude_deg": 47.01, "longitude_deg": 8.0155 },
        "heading_deg": 270, "length_m": 800, "width_m": 20, "elevation_m": 600 }
    ] })");
  const std::vector<avsim::Runway> rw = avsim::load_runways(good);
  REQUIRE(rw.size() == 2);
  CHECK(rw[0].name == "09");
  CHECK(rw[0].threshold_latitude_rad == Approx(47.01 * kDeg));
  CHECK(rw[1].heading_rad == Approx(270.0 * kDeg));
  CHECK(rw[1].length_m == 800.0);
  CHECK(rw[1].width_m == 20.0);
  CHECK(rw[1].elevation_m == 600.0);
  avsim::Terrain flat(600.0);
  for (const auto& r : rw) flat.add_runway(r);
  REQUIRE(flat.find_runway("27") != nullptr);
  CHECK(flat.find_runway("27")->heading_rad == Approx(270.0 * kDeg));
  CHECK(flat.find_runway("18") == nullptr);
  CHECK_THROWS_WITH(flat.add_runway(rw[0]), Catch::Contains("'09'") && Catch::Contains("already used"));

  const auto no_width = dir.write("bad1.json", R"({ "runways": [ { "name": "18",
      "threshold": { "latitude_deg": 47, "longitude_deg": 8 }, "heading_deg": 180,
      "length_m": 800, "elevation_m": 600 } ] })");
  CHECK_THROWS_WITH(avsim::load_runways(no_width),
                    Catch::Contains("bad1.json") && Catch::Contains("runways[0] ('18').width_m"));
  const auto bad_heading = dir.write("bad2.json", R"({ "runways": [ { "name": "18",
      "threshold": { "latitude_deg": 47, "longitude_deg": 8 }, "heading_deg": 400,
      "length_m": 800, "width_m": 20, "elevation_m": 600 } ] })");
  CHECK_THROWS_WITH(avsim::load_runways(bad_heading),
                    Catch::Contains("bad2.json") && Catch::Contains("heading_rad"));
  CHECK_THROWS_WITH(avsim::load_runways(dir.path / "none.json"), Catch::Contains("none.json"));

  if (!gdal_or_skip()) return;
  avsim::TerrainOptions o;
  o.elevation_file = dir.write("plane.asc", plane_grid());
  avsim::Terrain t = avsim::Terrain::load(o);
  t.add_runway(rw[0]);  // inside
  avsim::Runway far = rw[0];
  far.name = "36";
  far.threshold_latitude_rad = 47.5 * kDeg;
  CHECK_THROWS_WITH(t.add_runway(far), Catch::Contains("'36'") && Catch::Contains("outside the terrain"));
  avsim::Runway long_one = rw[0];
  long_one.name = "09L";
  long_one.length_m = 5000.0;  // its far end leaves the raster
  CHECK_THROWS_WITH(t.add_runway(long_one), Catch::Contains("'09L'") && Catch::Contains("outside"));
}

TEST_CASE("the AGL altitude comes from the terrain, and flying into rising terrain is a reported "
          "crash", "[avsim][terrain]") {
  if (!gdal_or_skip()) return;
  test_paths::ScratchDir dir("avsim_terrain_crash");
  avsim::TerrainOptions o;
  o.elevation_m = 0.0;
  o.elevation_file = dir.write("plane.asc", plane_grid());
  auto terrain = std::make_shared<avsim::Terrain>(avsim::Terrain::load(o));
  avsim::World world;
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = tactical_uav();
  s.config = tactical_config();
  s.initial = cruise_ic();  // 1000 m at 47.0 N, heading north: the plane rises to 1200 m
  s.initial.longitude_rad = 8.02 * kDeg;  // the raster's middle column
  s.sensors.enabled = false;
  s.terrain = terrain;
  world.add_vehicle(s);
  avsim::SimulatedVehicle& v = world.vehicle(0);
  world.step();
  const auto& nav = v.vehicle().navigation();
  const double expected_agl = nav.altitude_msl_m - terrain->elevation_m(nav.latitude_rad, nav.longitude_rad);
  CHECK(nav.altitude_agl_m == Approx(expected_agl).margin(1e-6));
  CHECK(nav.altitude_agl_m == Approx(1000.0 - 400.0).margin(2.0));
  double t_impact = -1.0;
  while (world.time_s() < 200.0 && !v.systems().on_ground) world.step();
  t_impact = world.time_s();
  const auto& truth = v.vehicle().truth();
  const double north_m = (truth.latitude_geod_rad - 47.0 * kDeg) * fdm::meridian_radius_m(47.0 * kDeg);
  const auto& health = v.health().get(avsim::Subsystem::Mechanical);
  std::printf("[terrain] impact at t = %.1f s, %.0f m north, %.0f m MSL (terrain %.0f m): %s\n",
              t_impact, north_m, truth.altitude_msl_m,
              terrain->elevation_m(truth.latitude_geod_rad, truth.longitude_rad), health.text.c_str());
  REQUIRE(v.systems().on_ground);
  CHECK(v.systems().phase == avsim::VehiclePhase::Landed);
  CHECK(health.state == avsim::HealthState::Failed);
  CHECK_THAT(health.text, Catch::Contains("ground contact (terrain"));
  // The terrain reaches the 1000 m flight altitude 0.03 deg (3.3 km) north of the start.
  CHECK(north_m == Approx(0.03 * kDeg * fdm::meridian_radius_m(47.0 * kDeg)).margin(150.0));
  CHECK(truth.altitude_msl_m > 900.0);  // far above the flight model's own (flat, 0 m) ground
}

TEST_CASE("a scenario parks a vehicle on a runway of its terrain; a runway it does not have is "
          "refused naming the key", "[avsim][terrain][scenario]") {
  const avsim::Scenario s =
      avsim::load_scenario(test_paths::source_dir() / "data" / "scenarios" / "parked.json");
  REQUIRE(s.vehicles.size() == 1);
  const avsim::VehicleSetup& v = s.vehicles[0];
  CHECK(v.parked);
  REQUIRE(v.terrain != nullptr);
  CHECK(v.terrain->elevation_m(47.0 * kDeg, 8.0 * kDeg) == 420.0);
  REQUIRE(v.terrain->find_runway("36") != nullptr);
  CHECK(v.initial.latitude_geod_rad == Approx(47.036 * kDeg));
  CHECK(v.initial.terrain_elevation_m == 420.0);
  avsim::World world = avsim::build_world(s);
  world.run_batch(8.0);
  const avsim::SimulatedVehicle& sv = world.vehicle(0);
  const auto& t = sv.vehicle().truth();
  std::printf("[parked] after 8 s: phase %s, %.2f m above the ground, %.2f m MSL, heading %.1f deg\n",
              avsim::to_string(sv.systems().phase), t.altitude_agl_m, t.altitude_msl_m,
              t.psi_rad / kDeg);
  CHECK(sv.systems().phase == avsim::VehiclePhase::PreStart);
  CHECK_FALSE(sv.systems().engine_running);
  CHECK_FALSE(sv.systems().on_ground);  // parked, not crashed
  CHECK(t.altitude_agl_m < 1.0);
  CHECK(t.altitude_msl_m == Approx(420.4).margin(0.3));
  CHECK(sv.vehicle().navigation().altitude_agl_m < 1.0);

  const std::string text = R"({ "terrain": { "elevation_m": 420, "runways": "runways/example.json" },
      "vehicles": [ { "id": "a", "parked": { "runway": "09" } } ] })";
  CHECK_THROWS_WITH(avsim::parse_scenario(text, "inline.json", test_paths::source_dir() / "data"),
                    Catch::Contains("vehicles[0].parked.runway") && Catch::Contains("'09'"));
  const std::string no_file = R"({ "terrain": { "file": "terrain/none.tif" },
      "vehicles": [ { "id": "a", "parked": { "runway": "36" } } ] })";
  CHECK_THROWS_WITH(avsim::parse_scenario(no_file, "inline.json", test_paths::source_dir() / "data"),
                    Catch::Contains("terrain.file") && Catch::Contains("none.tif"));
}
