// The published body accelerations (accelerations/udot-ft_sec2 ...) are, as JSBSim's vUVWdot, the
// rate of the Earth-relative body velocity in the rotating Earth frame: with the Coriolis and the
// centripetal terms. Without the centripetal one, a trimmed aircraft at the equator read
// wdot = omega_e^2 r = 0.111 ft/s^2 and alphadot = 0.00065 rad/s, and the aircraft file's
// alphadot terms (CLadot, Cmadot) pushed it out of its trim (JSBSim's c172x and Camel drifted
// from JSBSim by up to 43 ft in 60 s). Uses tests/data/jsbsim_format/aircraft/sensor_box, a box
// held up by a body-fixed external force.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kOmegaEarth = 7.292115e-5;  // rad/s, WGS-84
constexpr double kEquatorRadius_m = 6378137.0;
constexpr double kAltitude_ft = 3000.0;

std::shared_ptr<const fdm::AircraftDefinition> load_box() {
  return fdm::AircraftDefinition::load(test_paths::source_dir() / "tests/data/jsbsim_format", "sensor_box");
}

// At rest relative to the Earth, 3000 ft over the equator, wings level, heading north.
void start(fdm::Model& m) {
  fdm::InitialConditions ic;
  ic.altitude_msl_m = kAltitude_ft * fdm::units::kFtToM;
  ic.velocity_body_m_s = Eigen::Vector3d::Zero();
  m.set_initial_conditions(ic);
}

// omega_e^2 r at the box's position (ft/s^2), pointing away from the Earth's axis: up here.
double centripetal_ft_s2() {
  const double r_m = kEquatorRadius_m + kAltitude_ft * fdm::units::kFtToM;
  return kOmegaEarth * kOmegaEarth * r_m / fdm::units::kFtToM;
}

}  // namespace

TEST_CASE("earth frame: a box held up by its weight's gravitation rises at omega^2 r (wdot within 1e-3 ft/s^2)",
          "[fdm][accelerations]") {
  fdm::Model m(load_box());
  start(m);
  const double g = m.property("accelerations/gravity-ft_sec2");
  // Support equal to mass times gravitation: the centrifugal effect of the rotating frame is left.
  m.set_property("external_reactions/support/magnitude", m.property("inertia/mass-slugs") * g);
  m.step(12);
  const double expected = -centripetal_ft_s2();  // body z is down: rising is negative
  INFO("omega^2 r = " << centripetal_ft_s2() << " ft/s^2, wdot " << m.property("accelerations/wdot-ft_sec2"));
  CHECK(m.property("accelerations/wdot-ft_sec2") == Approx(expected).margin(1e-3));
  CHECK(std::abs(m.property("accelerations/udot-ft_sec2")) < 1e-3);
  CHECK(std::abs(m.property("accelerations/vdot-ft_sec2")) < 1e-3);
  // And the motion agrees with the published acceleration: after 12 steps (0.1 s) the climb
  // rate is wdot * t (1e-3 ft/s).
  const double t = m.property("simulation/sim-time-sec");
  CHECK(m.property("velocities/h-dot-fps") == Approx(-expected * t).margin(1e-3));
}

TEST_CASE("earth frame: supported for the effective gravity, the box stays put and reads wdot 0 "
          "(1e-4 ft/s^2, 1e-3 ft in 2 s)",
          "[fdm][accelerations]") {
  fdm::Model m(load_box());
  start(m);
  const double g = m.property("accelerations/gravity-ft_sec2");
  m.set_property("external_reactions/support/magnitude", m.property("inertia/mass-slugs") * (g - centripetal_ft_s2()));
  const double h0 = m.property("position/h-sl-ft");
  m.run_until(2.0);
  INFO("wdot " << m.property("accelerations/wdot-ft_sec2") << " ft/s^2, height change "
               << m.property("position/h-sl-ft") - h0 << " ft");
  CHECK(std::abs(m.property("accelerations/wdot-ft_sec2")) < 1e-4);
  CHECK(std::abs(m.property("position/h-sl-ft") - h0) < 1e-3);
}
