// The brushless DC motor (<brushless_dc_motor>) against numbers worked by hand from the equations
// of JSBSim's FGBrushLessDCMotor (a newer JSBSim engine: the reference 2020.3 cannot load it, so
// there is no run of the reference to compare with).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "propulsion/propulsion.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace fs = std::filesystem;
using fdm::CoreProperty;
using fdm::index;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKt = 6.1217;  // JSBSim's torque constant
constexpr double kRho = 0.0023769;

const char* kMotor = R"(<brushless_dc_motor name="m">
  <maxvolts> 50 </maxvolts> <velocityconstant> 50 </velocityconstant>
  <coilresistance> 0.05 </coilresistance> <noloadcurrent> 2 </noloadcurrent>
</brushless_dc_motor>)";
// 6 ft, C_POWER 0.05 throughout: absorbed torque a n^2 (n in rev/s), a = 0.05 rho 6^5 / (2 pi)
const char* kProp = R"(<propeller name="p">
  <ixx unit="SLUG*FT2"> 0.5 </ixx> <diameter unit="IN"> 72 </diameter> <numblades> 2 </numblades>
  <table name="C_THRUST" type="internal"><tableData> 0.0 0.08
 3.0 0.08 </tableData></table>
  <table name="C_POWER" type="internal"><tableData> 0.0 0.05
 3.0 0.05 </tableData></table>
</propeller>)";
const double kA = 0.05 * kRho * 7776.0 / (2.0 * kPi);

// The motor's numbers: stall current 50 / 0.05 + 2 = 1002 A; torque limit
// 1002 / 50 * Kt * (1 - rpm / 2500).
double max_torque(double rpm) { return 1002.0 / 50.0 * kKt * (1.0 - rpm / 2500.0); }
double current(double torque) { return torque * 50.0 / kKt + 2.0; }

struct Motor {
  test_paths::ScratchDir dir{"avsim_bldc"};
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  Motor() {
    dir.write(fs::path("aircraft") / "Engines" / "m.xml", kMotor);
    dir.write(fs::path("aircraft") / "Engines" / "p.xml", kProp);
    const std::string xml = R"(<propulsion> <engine file="m">
      <thruster file="p"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </thruster>
    </engine> </propulsion>)";
    const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = kRho;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
  }
  double& operator[](const std::string& name) {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  }
  void run(double dt) {
    fdm::internal::StepContext ctx{v.data(), dt};
    propulsion.run(ctx, force, moment);
  }
};

}  // namespace

TEST_CASE("JSBSim's brushless DC motor torque: acceleration, braking and steady state by hand (1e-12)",
          "[fdm][propulsion][bldc]") {
  fdm::internal::BldcSpec s;
  s.max_volts = 12.0;
  s.kv_rpm_per_volt = 1000.0;
  s.coil_resistance_ohm = 0.1;
  s.no_load_current_a = 1.0;
  s.max_current_a = 12.0 / 0.1 + 1.0;  // 121 A
  const double limit_6000 = 121.0 / 1000.0 * kKt * 0.5;  // the torque limit at half the 12000 rpm
  // full throttle at 6000 rpm absorbing 0.2 lbf*ft: current 0.2 * 1000 / Kt + 1 = 33.67 A, speed
  // command round((12 - 3.367) * 1000) = 8633 rpm: the inertia torque (8633 rpm in one step)
  // far exceeds the limit's margin, so the motor gives its limit
  CHECK(fdm::internal::bldc_torque_lbsft(s, 1.0, 6000.0, 0.2, 0.001, 1.0 / 120.0) == Approx(limit_6000).epsilon(1e-12));
  // a small command: throttle 0.29 gives round((3.48 - 3.367) * 1000) = 113 rpm, whose inertia
  // torque 113 / 60 * 2 pi * 120 * 0.001 = 1.42 is still above the 0.17 margin; with ixx 1e-5 it
  // is 0.0142 and sets the torque: 0.2 + 0.0142
  const double cmd = std::round((12.0 * 0.29 - (0.2 * 1000.0 / kKt + 1.0) * 0.1) * 1000.0);
  CHECK(cmd == 113.0);
  CHECK(fdm::internal::bldc_torque_lbsft(s, 0.29, 6000.0, 0.2, 1e-5, 1.0 / 120.0) ==
        Approx(0.2 + cmd / 60.0 * 2.0 * kPi * 120.0 * 1e-5).epsilon(1e-12));
  // throttle 0.2 (2.4 V) under the coil's 3.367 V drop: braking, round(-967.09) = -967 rpm,
  // |inertia| / 30 = 0.405 above the back-EMF torque 6000 Kt / (1000^2 * 0.1) = 0.3673: that one
  CHECK(fdm::internal::bldc_torque_lbsft(s, 0.2, 6000.0, 0.2, 0.001, 1.0 / 120.0) ==
        Approx(0.2 - 6000.0 * kKt / 1e6 / 0.1).epsilon(1e-12));
  // steady: the torque 6 V can feed, (6 / 0.1 - 1) * Kt / 1000 = 0.36118, under the 0.37037 limit
  CHECK(fdm::internal::bldc_steady_torque_lbsft(s, 0.5, 6000.0) == Approx(59.0 * kKt / 1000.0).epsilon(1e-12));
  CHECK(fdm::internal::bldc_steady_torque_lbsft(s, 1.0, 6000.0) == Approx(limit_6000).epsilon(1e-12));
}

TEST_CASE("a brushless DC motor settles its propeller where the torque balances and steps it as "
          "JSBSim does (1e-9)",
          "[fdm][propulsion][bldc]") {
  Motor m;
  REQUIRE(m["propulsion/engine/running"] == 1.0);
  // throttle 0.3: 15 V feed (15 / 0.05 - 2) * Kt / 50 = 36.49 lbf*ft, under the limit at the
  // speed where a n^2 equals it
  m["fcs/throttle-pos-norm"] = 0.3;
  m.run(0.0);
  const double fed = (15.0 / 0.05 - 2.0) * kKt / 50.0;
  const double n_fed = std::sqrt(fed / kA);
  CHECK(max_torque(60.0 * n_fed) > fed);
  // (the settling's bisection stops within 1e-6 of the speed)
  CHECK(m["propulsion/engine/propeller-rpm"] == Approx(60.0 * n_fed).epsilon(1e-6));
  // full throttle: the torque limit sets it, a n^2 = max_torque(60 n)
  m["fcs/throttle-pos-norm"] = 1.0;
  m.run(0.0);
  const double b = 1002.0 / 50.0 * kKt * 60.0 / 2500.0, c = 1002.0 / 50.0 * kKt;
  const double n_max = (-b + std::sqrt(b * b + 4.0 * kA * c)) / (2.0 * kA);
  CHECK(m["propulsion/engine/propeller-rpm"] == Approx(60.0 * n_max).epsilon(1e-6));
  CHECK(m["propulsion/engine/current-a"] == Approx(current(kA * n_max * n_max)).epsilon(1e-6));
  // back to throttle 0.3 and one explicit step of 1/120 s from the full-throttle speed, by hand
  m["fcs/throttle-pos-norm"] = 0.3;
  // (from the settled speed itself)
  const double dt = 1.0 / 120.0, rpm0 = m["propulsion/engine/propeller-rpm"];
  const double q0 = kA * (rpm0 / 60.0) * (rpm0 / 60.0);
  const double cmd = std::round((15.0 - current(q0) * 0.05) * 50.0);  // negative: brake
  REQUIRE(cmd < 0.0);
  const double inertia = std::fabs(cmd / 60.0 * 2.0 * kPi / dt * 0.5);
  const double torque = q0 - std::min(inertia / 30.0, rpm0 * kKt / 2500.0 / 0.05);
  const double rpm1 = rpm0 + (torque - q0) / 0.5 / (2.0 * kPi) * dt * 60.0;
  m.run(dt);
  CHECK(m["propulsion/engine/propeller-rpm"] == Approx(rpm0).epsilon(1e-12));  // published: the step's start
  CHECK(m["propulsion/engine/power-hp"] == Approx(2.0 * kPi * rpm0 * torque / 60.0 / 550.0).epsilon(1e-9));
  m.run(dt);
  CHECK(m["propulsion/engine/propeller-rpm"] == Approx(rpm1).epsilon(1e-9));
  CHECK(m["propulsion/engine/propeller-rpm"] < rpm0);
  // it slows towards the throttle-0.3 balance and stays finite
  for (int k = 0; k < 1200; ++k) m.run(dt);
  const double rpm = m["propulsion/engine/propeller-rpm"];
  REQUIRE(std::isfinite(rpm));
  CHECK(rpm == Approx(60.0 * n_fed).epsilon(0.01));
}

TEST_CASE("a brushless DC motor file without its constants is refused naming the element", "[fdm][propulsion][bldc]") {
  const auto doc = fdm::xml::load_string("<brushless_dc_motor name=\"m\"> <maxvolts> 12 </maxvolts> </brushless_dc_motor>", "m.xml");
  fdm::internal::BldcSpec s;
  CHECK_THROWS_WITH(fdm::internal::load_bldc(doc.root(), s), Catch::Contains("velocityconstant"));
}
