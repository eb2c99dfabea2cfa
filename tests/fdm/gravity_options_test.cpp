// simulation/gravity-model and simulation/gravitational-torque (JSBSim's FGAccelerations) on a
// small body of our own with unequal inertias, against the formulas by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "fdm/model.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kGM = 3.986004418e14;  // m^3/s^2, WGS-84
constexpr double kSlugFt2ToKgM2 = 1.3558179483314004;

const char* kBody = R"(<?xml version="1.0"?>
<fdm_config name="body">
  <metrics> <wingarea unit="FT2"> 1 </wingarea> <wingspan unit="FT"> 1 </wingspan> <chord unit="FT"> 1 </chord> </metrics>
  <mass_balance> <ixx unit="SLUG*FT2"> 100 </ixx> <iyy unit="SLUG*FT2"> 200 </iyy> <izz unit="SLUG*FT2"> 300 </izz>
    <emptywt unit="LBS"> 500 </emptywt> <location name="CG" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </mass_balance>
</fdm_config>
)";

fdm::Model body_at(double theta_rad, const test_paths::ScratchDir& dir) {
  auto def = fdm::AircraftDefinition::load_file(dir.write("body/body.xml", kBody), dir.path);
  fdm::Model m(def);
  fdm::InitialConditions ic;
  ic.altitude_msl_m = 200e3;
  ic.velocity_body_m_s = Eigen::Vector3d::Zero();
  ic.theta_rad = theta_rad;
  m.set_initial_conditions(ic);
  return m;
}

}  // namespace

TEST_CASE("gravitational torque: 3 GM/r^3 u x (J u), only when simulation/gravitational-torque is set", "[fdm][gravity]") {
  test_paths::ScratchDir dir("avsim_gravity");
  const double theta = 0.5;
  fdm::Model off = body_at(theta, dir);
  fdm::Model on = body_at(theta, dir);
  CHECK(on.property("simulation/gravitational-torque") == 0.0);  // off by default, as JSBSim
  on.set_property("simulation/gravitational-torque", 1.0);
  off.step();
  on.step();
  const double dt = 1.0 / 120.0;
  const double q_on = on.property("velocities/q-rad_sec"), q_off = off.property("velocities/q-rad_sec");
  REQUIRE(std::isfinite(q_on));
  // pitched by theta, the local up is (sin theta, 0, -cos theta) in body axes: the torque is about
  // y, 3 GM/r^3 (Izz - Ixx) sin theta cos theta, the pitch acceleration that over Iyy
  const double r = 6378137.0 + 200e3;  // at the equator
  const double qdot = 3.0 * kGM / (r * r * r) * (300.0 - 100.0) * std::sin(theta) * std::cos(theta) / 200.0;
  CHECK((q_on - q_off) / dt == Approx(qdot).epsilon(1e-2));
  CHECK(std::abs(on.property("velocities/p-rad_sec") - off.property("velocities/p-rad_sec")) < 1e-3 * qdot * dt);
  // the published total moment is the body's own (none here), as JSBSim's
  CHECK(on.property("moments/m-total-lbsft") == 0.0);
  (void)kSlugFt2ToKgM2;
}

TEST_CASE("gravity model: simulation/gravity-model 0 is GM/r^2, 1 (the default) WGS-84 with J2", "[fdm][gravity]") {
  test_paths::ScratchDir dir("avsim_gravity");
  fdm::Model m = body_at(0.0, dir);
  CHECK(m.property("simulation/gravity-model") == 1.0);
  m.step();
  const double g_j2 = m.property("accelerations/gravity-ft_sec2");
  m.set_property("simulation/gravity-model", 0.0);
  m.step();
  const double g_spherical = m.property("accelerations/gravity-ft_sec2");
  const double r = 6378137.0 + 200e3;
  CHECK(g_spherical * 0.3048 == Approx(kGM / (r * r)).epsilon(1e-6));
  // at the equator J2 pulls harder: (1 + 1.5 J2 (a/r)^2) GM/r^2
  CHECK(g_j2 / g_spherical == Approx(1.0 + 1.5 * 1.08262998905e-3 * std::pow(6378137.0 / r, 2)).epsilon(1e-6));
  m.set_property("simulation/gravity-model", 1.0);
  m.step();
  CHECK(m.property("accelerations/gravity-ft_sec2") == Approx(g_j2).epsilon(1e-6));
}

TEST_CASE("integrators: JSBSim's simulation/integrator/* properties select every state group's integrator", "[fdm][gravity]") {
  test_paths::ScratchDir dir("avsim_integrators");
  auto def = fdm::AircraftDefinition::load_file(dir.write("body/body.xml", kBody), dir.path);
  fdm::InitialConditions ic;
  ic.altitude_msl_m = 200e3;
  ic.velocity_body_m_s = Eigen::Vector3d(7000.0, 0.0, 0.0);
  ic.theta_rad = 0.3;
  ic.body_rates_rad_s = Eigen::Vector3d(0.2, 0.1, 0.0);
  // JSBSim's defaults: rates and attitude by rectangular Euler, velocity AB2, position AB3;
  // a script naming one of them (here the attitude's, trapezoidal) gets that set with its change
  fdm::ModelOptions jsbsim;
  jsbsim.integrators = {fdm::Integrator::RectangularEuler, fdm::Integrator::AdamsBashforth2,
                        fdm::Integrator::Trapezoidal, fdm::Integrator::AdamsBashforth3};
  fdm::Model expected(def, jsbsim);
  expected.set_initial_conditions(ic);
  fdm::Model named(def);
  CHECK(named.property("simulation/integrator/rate/rotational") == 1.0);
  CHECK(named.property("simulation/integrator/position/translational") == 4.0);
  named.set_property("simulation/integrator/position/rotational", 2.0);
  named.set_initial_conditions(ic);
  fdm::Model rk4(def);
  rk4.set_initial_conditions(ic);
  for (int i = 0; i < 50; ++i) {
    expected.step();
    named.step();
    rk4.step();
  }
  for (const char* p : {"position/h-sl-ft", "velocities/u-fps", "attitude/theta-rad", "attitude/phi-rad"}) {
    INFO(p);
    CHECK(named.property(p) == expected.property(p));  // the same integration, to the bit
  }
  CHECK(std::abs(rk4.property("attitude/phi-rad") - expected.property("attitude/phi-rad")) > 1e-9);  // not RK4's
  CHECK_THROWS_WITH(named.set_property("simulation/integrator/rate/rotational", 7.0),
                    Catch::Contains("simulation/integrator/rate/rotational") && Catch::Contains("Buss"));
}
