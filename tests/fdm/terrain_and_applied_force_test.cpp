// Model::set_terrain_elevation_m (and its JSBSim form, a write of
// position/terrain-elevation-asl-ft) moves the ground under the gear; Model::set_applied_force_body_n
// pushes the aircraft with a force at the CG. The default UAV at rest on its runway start.
#include <catch2/catch.hpp>

#include <cmath>

#include "fdm/model.hpp"
#include "fdm/properties.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace {

fdm::Model settled_uav() {
  auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "runway.xml"));
  m.set_property("fcs/throttle-cmd-norm", 0.0);
  m.set_property("fcs/left-brake-cmd-norm", 1.0);
  m.set_property("fcs/right-brake-cmd-norm", 1.0);
  m.step(static_cast<int>(3.0 / m.options().dt_s));
  return m;
}

}  // namespace

TEST_CASE("the terrain elevation set through the API or the property moves the gear's ground",
          "[fdm][ground][terrain]") {
  fdm::Model m = settled_uav();
  const double h0 = m.state().altitude_msl_m;
  const double agl0 = m.state().altitude_agl_m;
  REQUIRE(m.property("gear/wow") == 1.0);
  m.set_terrain_elevation_m(-0.5);
  CHECK(m.terrain_elevation_m() == -0.5);
  CHECK(m.state().altitude_agl_m == Approx(agl0 + 0.5).margin(1e-9));
  CHECK(m.property(fdm::CoreProperty::PositionTerrainElevationAslFt) == Approx(-0.5 / fdm::units::kFtToM));
  m.step(static_cast<int>(3.0 / m.options().dt_s));
  CHECK(m.state().altitude_msl_m == Approx(h0 - 0.5).margin(0.02));  // settled on the lower ground
  CHECK(m.state().altitude_agl_m == Approx(agl0).margin(0.02));
  CHECK(m.property("gear/wow") == 1.0);
  // JSBSim's way: write position/terrain-elevation-asl-ft.
  m.set_property("position/terrain-elevation-asl-ft", -1.0 / fdm::units::kFtToM);
  CHECK(m.terrain_elevation_m() == Approx(-1.0));
  m.step(static_cast<int>(3.0 / m.options().dt_s));
  CHECK(m.state().altitude_msl_m == Approx(h0 - 1.0).margin(0.02));
  m.set_terrain_elevation_m(std::nan(""));
  CHECK(m.terrain_elevation_m() == Approx(-1.0));  // ignored
  REQUIRE(std::isfinite(m.state().altitude_msl_m));
}

TEST_CASE("an applied force at the CG accelerates the aircraft by F / m; zero removes it",
          "[fdm][ground]") {
  fdm::Model a = settled_uav();
  a.set_property("fcs/left-brake-cmd-norm", 0.0);
  a.set_property("fcs/right-brake-cmd-norm", 0.0);
  fdm::Model b = a;
  const double force_n = 3000.0;
  a.set_applied_force_body_n(Eigen::Vector3d(force_n, 0.0, 0.0));
  const int one_s = static_cast<int>(1.0 / a.options().dt_s);
  a.step(one_s);
  b.step(one_s);
  const double dv = a.state().ground_speed_m_s - b.state().ground_speed_m_s;
  CHECK(dv == Approx(force_n / a.state().mass_kg).epsilon(0.05));
  a.set_applied_force_body_n(Eigen::Vector3d::Zero());
  const double v1 = a.state().ground_speed_m_s;
  a.step(one_s);
  CHECK(a.state().ground_speed_m_s < v1 + 0.1);  // no push any more (rolling friction slows it)
  a.set_applied_force_body_n(Eigen::Vector3d(std::nan(""), 0.0, 0.0));  // ignored
  a.step(one_s);
  CHECK(std::isfinite(a.state().ground_speed_m_s));
}
