// Tests of the mass properties a step publishes (update_mass in libfdm/src/model/mass_update.cpp):
// the cached empty-plus-point-masses part, the tanks combined per pound of contents, the update
// kept while no input changes, against a direct computation about the final CG.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/definition_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "test_paths.hpp"

namespace {

using fdm::PropertyIndex;

// inertia/* computed directly: every mass (empty aircraft, point masses, tanks) moved to the CG
// by its own parallel-axis term, in long double.
struct Reference {
  long double weight = 0, cg[3] = {0, 0, 0}, j[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

Reference reference_mass(const fdm::Model& m) {
  const fdm::internal::Definition& d = m.definition().impl();
  const std::vector<double>& v = m.property_values();
  struct Mass {
    long double w;
    Eigen::Vector3d at;
  };
  std::vector<Mass> masses{{d.empty_weight_lbs, d.empty_cg_in}};
  for (const fdm::internal::PointMass& p : d.point_masses) masses.push_back({v[p.weight_lbs], p.location_in});
  for (int i = 0; i < d.propulsion->tank_count(); ++i) {
    masses.push_back({d.propulsion->tank_weight_lbs(v.data(), i), d.propulsion->tank_location_in(v.data(), i)});
  }
  Reference r;
  for (const Mass& s : masses) {
    r.weight += s.w;
    for (int k = 0; k < 3; ++k) r.cg[k] += s.w * s.at[k];
  }
  for (long double& c : r.cg) c /= r.weight;
  const long double g_ft = fdm::units::kStandardGravityMPerS2 / fdm::units::kFtToM;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) r.j[a][b] = d.empty_inertia_slug_ft2(a, b);
  }
  for (std::size_t n = 0; n < masses.size(); ++n) {
    // body axes (x forward, z down), feet
    const long double dx = -(masses[n].at.x() - r.cg[0]) / 12, dy = (masses[n].at.y() - r.cg[1]) / 12,
                      dz = -(masses[n].at.z() - r.cg[2]) / 12;
    const long double dd[3] = {dx, dy, dz}, sq = dx * dx + dy * dy + dz * dz, ms = masses[n].w / g_ft;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) r.j[a][b] += ms * ((a == b ? sq : 0.0L) - dd[a] * dd[b]);
    }
    if (n >= 1 && n <= d.point_masses.size()) {
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) r.j[a][b] += d.point_masses[n - 1].inertia_slug_ft2(a, b);
      }
    }
  }
  return r;
}

// Every inertia/* value within `rel` of the reference (the inertia relative to its largest
// element, since products of inertia may be 0).
void check_against_reference(const fdm::Model& m, double rel) {
  const Reference r = reference_mass(m);
  auto p = [&](const char* name) { return m.property(std::string(name)); };
  CHECK(p("inertia/weight-lbs") == Approx(static_cast<double>(r.weight)).epsilon(rel));
  CHECK(p("inertia/mass-slugs") ==
        Approx(static_cast<double>(r.weight / (fdm::units::kStandardGravityMPerS2 / fdm::units::kFtToM))).epsilon(rel));
  const char* cg[3] = {"inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in"};
  for (int k = 0; k < 3; ++k) {
    INFO(cg[k] << " within " << rel << " of 100 in");
    CHECK(std::abs(p(cg[k]) - static_cast<double>(r.cg[k])) <= rel * 100.0);
  }
  const long double scale = std::max({r.j[0][0], r.j[1][1], r.j[2][2]});
  const std::array<std::pair<const char*, long double>, 6> j{{{"inertia/ixx-slugs_ft2", r.j[0][0]},
                                                                {"inertia/iyy-slugs_ft2", r.j[1][1]},
                                                                {"inertia/izz-slugs_ft2", r.j[2][2]},
                                                                {"inertia/ixy-slugs_ft2", -r.j[0][1]},
                                                                {"inertia/ixz-slugs_ft2", -r.j[0][2]},
                                                                {"inertia/iyz-slugs_ft2", -r.j[1][2]}}};
  for (const auto& [name, want] : j) {
    INFO(name << " = " << p(name) << ", reference " << static_cast<double>(want) << ", within " << rel
              << " of the largest moment " << static_cast<double>(scale));
    CHECK(std::abs(p(name) - static_cast<double>(want)) <= rel * static_cast<double>(scale));
  }
}

std::array<double, 12> inertia_values(const fdm::Model& m) {
  std::array<double, 12> a{};
  for (int k = 0; k < 12; ++k) a[k] = m.property(fdm::index(fdm::CoreProperty::InertiaMassSlugs) + k);
  return a;
}

}  // namespace

TEST_CASE("the mass properties equal a direct parallel-axis sum about the CG (relative 1e-12)", "[fdm][mass]") {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "light_aircraft");
  const fdm::internal::Definition& d = def->impl();
  REQUIRE(d.point_masses.size() == 4);
  REQUIRE(d.propulsion->tank_count() == 2);
  fdm::Model m(def);
  const PropertyIndex tank0 = m.find_property("propulsion/tank[0]/contents-lbs");
  const PropertyIndex tank1 = m.find_property("propulsion/tank[1]/contents-lbs");
  REQUIRE(tank0 != fdm::kNoProperty);
  REQUIRE(tank1 != fdm::kNoProperty);

  SECTION("as loaded") {
    m.step();
    check_against_reference(m, 1e-12);
  }
  SECTION("point masses written (the cached part made again) and tanks of different contents") {
    m.set_property(d.point_masses[2].weight_lbs, 340.0);
    m.set_property(d.point_masses[3].weight_lbs, 55.0);
    m.set_property(tank0, 97.5);
    m.set_property(tank1, 12.25);
    m.step();
    CHECK(m.property("inertia/weight-lbs") == Approx(1500.0 + 180 + 180 + 340 + 55 + 97.5 + 12.25).epsilon(1e-12));
    check_against_reference(m, 1e-12);
  }
  SECTION("an empty tank and a full one") {
    m.set_property(tank0, 0.0);
    m.set_property(tank1, 120.0);
    m.step();
    check_against_reference(m, 1e-12);
    // asymmetric fuel moves the CG to the right (tank 1 is at y = +60 in)
    CHECK(m.property("inertia/cg-y-in") > 1.0);
  }
}

TEST_CASE("unchanged mass inputs keep the mass properties; a changed input is not missed", "[fdm][mass]") {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "light_aircraft");
  const fdm::internal::Definition& d = def->impl();
  fdm::Model m(def);  // engines off: no fuel is drawn
  const PropertyIndex tank1 = m.find_property("propulsion/tank[1]/contents-lbs");
  REQUIRE(tank1 != fdm::kNoProperty);
  m.step();
  const std::array<double, 12> before = inertia_values(m);
  m.step(10);
  CHECK(inertia_values(m) == before);

  // an output overwritten by a user is written again by the next step, as every step does
  m.set_property("inertia/cg-x-in", -1.0);
  m.set_property("inertia/ixx-slugs_ft2", 5.0);
  m.step();
  CHECK(inertia_values(m) == before);

  // each input, changed by a little, changes the result
  m.set_property(tank1, m.property(tank1) - 0.01);
  m.step();
  CHECK(m.property("inertia/weight-lbs") == Approx(before[1] - 0.01).epsilon(1e-13));
  CHECK(m.property("inertia/cg-y-in") < before[4]);  // less fuel on the right
  check_against_reference(m, 1e-12);
  const double w = m.property("inertia/weight-lbs");
  m.set_property(d.point_masses[0].weight_lbs, 180.5);
  m.step();
  CHECK(m.property("inertia/weight-lbs") == Approx(w + 0.5).epsilon(1e-13));
  check_against_reference(m, 1e-12);
}

TEST_CASE("a tank whose contents move towards its drain location: the mass properties follow (relative 1e-12)",
          "[fdm][mass]") {
  // the light aircraft with a drain location for tank 0 (12 in lower and 2 in aft of its location)
  const std::filesystem::path src = test_paths::source_dir() / "data";
  const test_paths::ScratchDir root("mass_drain");
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  for (const auto& e : std::filesystem::directory_iterator(src / "engine")) {
    if (e.is_regular_file()) root.write(std::filesystem::path("engine") / e.path().filename(), read(e.path()));
  }
  for (const auto& e : std::filesystem::directory_iterator(src / "aircraft" / "light_aircraft")) {
    if (!e.is_regular_file()) continue;
    std::string text = read(e.path());
    if (e.path().filename() == "light_aircraft.xml") {
      const std::size_t tank = text.find("<tank type=\"FUEL\" number=\"0\">");
      REQUIRE(tank != std::string::npos);
      const std::size_t end = text.find("</location>", tank);
      REQUIRE(end != std::string::npos);
      text.insert(end + std::string("</location>").size(),
                  "\n      <drain_location unit=\"IN\"> <x> 50 </x> <y> -60 </y> <z> 60 </z> </drain_location>");
    }
    root.write(std::filesystem::path("aircraft") / "light_aircraft" / e.path().filename(), text);
  }
  const auto def = fdm::AircraftDefinition::load(root.path, "light_aircraft");
  fdm::Model m(def);
  const PropertyIndex tank0 = m.find_property("propulsion/tank[0]/contents-lbs");
  REQUIRE(tank0 != fdm::kNoProperty);
  const fdm::internal::Definition& d = def->impl();
  for (const double contents : {120.0, 60.0, 60.0, 15.5, 0.0}) {
    INFO("tank 0 holds " << contents << " lbs");
    m.set_property(tank0, contents);
    m.step();
    // the contents' centre is between the drain location (empty) and the location (full)
    const double z = d.propulsion->tank_location_in(m.property_values().data(), 0).z();
    CHECK(z == Approx(60.0 + 12.0 * contents / 120.0).epsilon(1e-14));
    check_against_reference(m, 1e-12);
  }
}
