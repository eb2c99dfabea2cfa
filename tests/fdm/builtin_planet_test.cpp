// fdm::LoadOptions' built-in Earths: the library default (WGS-84) for an aircraft without
// <planet>, default_planet = Jsbsim2020 (the reference JSBSim 2020.3's sphere, as avsim-fdm flies
// it), planet_override over the aircraft's own <planet>, and the refusal of two overrides.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fdm/model.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A 1-slug body; `planet` is written before <metrics> (empty: none).
std::string body_with(const std::string& planet) {
  return "<?xml version=\"1.0\"?>\n<fdm_config name=\"b\" version=\"2.0\">\n" + planet +
         "\n  <metrics><wingarea unit=\"FT2\">1</wingarea><wingspan unit=\"FT\">1</wingspan>"
         "<chord unit=\"FT\">1</chord></metrics>\n"
         "  <mass_balance><ixx unit=\"SLUG*FT2\">1</ixx><iyy unit=\"SLUG*FT2\">1</iyy>"
         "<izz unit=\"SLUG*FT2\">1</izz><emptywt unit=\"LBS\">32.174049</emptywt>"
         "<location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location></mass_balance>\n"
         "  <aerodynamics/>\n</fdm_config>\n";
}

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("avsim_builtin_planet_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
  }
};

// The geocentric latitude (deg) of the body placed at 45 deg, 1000 m.
double geocentric_latitude_deg(const fs::path& file, const fs::path& root, const fdm::LoadOptions& o) {
  fdm::Model m(fdm::AircraftDefinition::load_file(file, root, o));
  fdm::InitialConditions ic;
  ic.latitude_geod_rad = 45.0 * kDeg;
  ic.altitude_msl_m = 1000.0;
  m.set_initial_conditions(ic);
  const double lat = m.property("position/lat-gc-deg");
  REQUIRE(std::isfinite(lat));
  return lat;
}

}  // namespace

TEST_CASE("LoadOptions: WGS-84 by default, JSBSim 2020.3's sphere as default_planet, planet_override "
          "over the aircraft's <planet>",
          "[fdm][planet]") {
  Folder f;
  const fs::path bare = f.write("bare.xml", body_with(""));
  const fs::path own_sphere = f.write(
      "sphere.xml", body_with("<planet><semimajor_axis unit=\"M\">6378137</semimajor_axis>"
                              "<semiminor_axis unit=\"M\">6378137</semiminor_axis></planet>"));
  fdm::LoadOptions library;
  // WGS-84 at 45 deg geodetic, 1000 m: 44.8076 deg geocentric.
  const double wgs84 = geocentric_latitude_deg(bare, f.dir, library);
  CHECK(wgs84 == Approx(44.80757).margin(1e-4));

  fdm::LoadOptions jsbsim;
  jsbsim.default_planet = fdm::BuiltinPlanet::Jsbsim2020;
  CHECK(geocentric_latitude_deg(bare, f.dir, jsbsim) == Approx(45.0).margin(1e-12));
  // The aircraft's own <planet> wins over default_planet (either way round).
  CHECK(geocentric_latitude_deg(own_sphere, f.dir, library) == Approx(45.0).margin(1e-12));
  const fs::path own_wgs84 = f.write("wgs84.xml", body_with("<planet name=\"WGS-84\"/>"));
  CHECK(geocentric_latitude_deg(own_wgs84, f.dir, jsbsim) == wgs84);

  // planet_override wins over the aircraft's <planet>.
  fdm::LoadOptions override_wgs84;
  override_wgs84.planet_override = fdm::BuiltinPlanet::Wgs84;
  CHECK(geocentric_latitude_deg(own_sphere, f.dir, override_wgs84) == wgs84);
  fdm::LoadOptions override_sphere;
  override_sphere.planet_override = fdm::BuiltinPlanet::Jsbsim2020;
  CHECK(geocentric_latitude_deg(own_wgs84, f.dir, override_sphere) == Approx(45.0).margin(1e-12));

  // planet_file and planet_override together are refused, naming both.
  fdm::LoadOptions both = override_wgs84;
  both.planet_file = own_sphere;
  try {
    (void)fdm::AircraftDefinition::load_file(bare, f.dir, both);
    FAIL("planet_file with planet_override was accepted");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("planet_override") != std::string::npos);
    CHECK(std::string(e.what()).find("sphere.xml") != std::string::npos);
  }
}
