// JSBSim's ic/ properties on our jet target drone: what they read after the initial conditions
// are set, and what a write followed by simulation/reset or a trim does (see
// libfdm/src/model/ic_properties.hpp; the flight against the reference JSBSim is in
// tests/conformance/jsbsim_ic_properties_test.cpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace {

fdm::Model make_drone() {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "jet_target_drone");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  return m;
}

}  // namespace

TEST_CASE("ic/ properties read the initial conditions (cruise.xml: 10000 ft, 250 kt, heading 0)", "[fdm][ic]") {
  fdm::Model m = make_drone();
  CHECK(m.property("ic/h-sl-ft") == Approx(10000.0).margin(1e-6));
  CHECK(m.property("ic/vt-kts") == Approx(250.0).margin(1e-6));
  CHECK(m.property("ic/vt-fps") == Approx(250.0 * fdm::units::kKtToMPerS / fdm::units::kFtToM).margin(1e-6));
  CHECK(m.property("ic/psi-true-deg") == Approx(0.0).margin(1e-9));
  CHECK(m.property("ic/lat-geod-deg") == Approx(0.0).margin(1e-9));
  CHECK(m.property("ic/long-gc-deg") == Approx(10.0).margin(1e-9));
  CHECK(m.property("ic/mach") == Approx(m.state().mach).margin(1e-12));
  CHECK(m.property("ic/vc-kts") < 250.0);  // at 10000 ft
}

TEST_CASE("ic/ writes act at simulation/reset, not at once", "[fdm][ic]") {
  fdm::Model m = make_drone();
  m.step(120);
  const double h1 = m.state().altitude_msl_m;
  m.set_property("ic/h-sl-ft", 12000.0);
  m.set_property("ic/vc-kts", 180.0);
  m.set_property("ic/psi-true-deg", 90.0);
  m.set_property("ic/phi-deg", 10.0);
  CHECK(m.property("ic/h-sl-ft") == 12000.0);        // reads what was written
  CHECK(m.state().altitude_msl_m == h1);             // nothing moved yet
  m.set_property("simulation/reset", 1.0);
  CHECK(m.time_s() == 0.0);
  CHECK(m.state().altitude_msl_m == Approx(12000.0 * fdm::units::kFtToM).margin(1e-6));
  CHECK(m.state().calibrated_airspeed_m_s == Approx(180.0 * fdm::units::kKtToMPerS).margin(1e-3));
  CHECK(m.state().psi_rad * fdm::units::kRadToDeg == Approx(90.0).margin(1e-9));
  CHECK(m.state().phi_rad * fdm::units::kRadToDeg == Approx(10.0).margin(1e-9));
  // after the reset every ic/ property reads the new conditions
  CHECK(m.property("ic/vc-kts") == Approx(180.0).margin(1e-3));
  CHECK(m.property("ic/h-agl-ft") == Approx(12000.0).margin(1e-3));
}

TEST_CASE("ic/ writes then a trim: the trim starts from the changed conditions, time and engine go on",
          "[fdm][ic]") {
  fdm::Model m = make_drone();
  m.step(60);
  const double t = m.time_s();
  const double n2 = m.property("propulsion/engine/n2");
  m.set_property("ic/mach", 0.45);
  m.set_property("ic/h-sl-ft", 8000.0);
  m.set_property("simulation/do_simple_trim", 1.0);
  CHECK(m.time_s() == t);
  CHECK(m.state().mach == Approx(0.45).margin(1e-6));
  CHECK(m.state().altitude_msl_m == Approx(8000.0 * fdm::units::kFtToM).margin(1e-3));
  CHECK(m.property("ic/mach") == Approx(0.45).margin(1e-9));
  CHECK(std::isfinite(m.property("propulsion/engine/n2")));
  CHECK(n2 > 50.0);
  m.step(120);
  CHECK(std::abs(m.state().altitude_msl_m - 8000.0 * fdm::units::kFtToM) < 3.0);
  CHECK(std::abs(m.state().mach - 0.45) < 0.005);
}

TEST_CASE("ic/u-fps and ic/alpha-deg: a body velocity, then an angle of attack of the same speed", "[fdm][ic]") {
  fdm::Model m = make_drone();
  m.set_property("ic/u-fps", 300.0);
  m.set_property("ic/w-fps", 0.0);
  m.set_property("simulation/reset", 1.0);
  CHECK(m.state().velocity_body_m_s.x() == Approx(300.0 * fdm::units::kFtToM).margin(1e-9));
  m.set_property("ic/alpha-deg", 4.0);
  m.set_property("simulation/reset", 1.0);
  CHECK(m.state().alpha_rad * fdm::units::kRadToDeg == Approx(4.0).margin(1e-6));
  CHECK(m.state().true_airspeed_m_s == Approx(300.0 * fdm::units::kFtToM).margin(1e-6));
}

TEST_CASE("ic/roc-fpm: the climb rate of the airspeed, its size kept (JSBSim's SetClimbRateFpsIC)", "[fdm][ic]") {
  fdm::Model m = make_drone();
  CHECK(m.property("ic/roc-fpm") == Approx(0.0).margin(1e-6));
  const double vt = m.state().true_airspeed_m_s;
  m.set_property("ic/roc-fpm", 3000.0);
  m.set_property("simulation/reset", 1.0);
  CHECK(-m.state().velocity_ned_m_s.z() == Approx(3000.0 / 60.0 * fdm::units::kFtToM).margin(1e-6));
  CHECK(m.state().true_airspeed_m_s == Approx(vt).margin(1e-9));
  CHECK(m.property("ic/roc-fps") == Approx(50.0).margin(1e-6));
  CHECK(m.property("ic/gamma-deg") == Approx(std::asin(50.0 * fdm::units::kFtToM / vt) * fdm::units::kRadToDeg).margin(1e-9));
}
