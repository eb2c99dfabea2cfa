// JSBSim's <rotor> thruster (libfdm/src/propulsion/rotor.cpp): its hover thrust, inflow and
// torque against momentum theory and a hand computation of the blade-element equations, and its
// loading errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "propulsion/rotor.hpp"
#include "xml/element.hpp"

namespace {

using fdm::internal::RotorDef;
using fdm::internal::RotorInputs;
using fdm::internal::RotorLoads;

constexpr double kPi = 3.14159265358979323846;

RotorDef load(const std::string& body) {
  const fdm::xml::Document doc =
      fdm::xml::load_string("<rotor name=\"test\">" + body + "</rotor>", "test_rotor.xml");
  RotorDef r;
  const double gear[1] = {1.0};
  fdm::internal::load_rotor(doc.root(), 0, gear, 0, r.spec);
  // an upright main rotor (<orient> pitch 90 deg) at the CG
  r.body_from_thruster = fdm::internal::rotor_body_from_thruster(0.0, kPi / 2.0, 0.0);
  return r;
}

// Hover at `rpm` and collective `theta`: steps the inflow lag until it settles.
RotorLoads hover(const RotorDef& r, double rpm, double theta, double rho) {
  RotorInputs in;
  in.rho_slugft3 = rho;
  double lambda = -0.001, nu = 0.001, a1 = 0.0, b1 = 0.0;
  RotorLoads o;
  for (int k = 0; k < 20000; ++k) {
    o = fdm::internal::rotor_loads(r, r.body_from_thruster, in, rpm, theta, 0.0, 0.0, lambda, nu, 1.0, a1, b1);
    lambda = o.lambda;
    nu = o.nu;
    a1 = o.a1s;
    b1 = o.b1s;
  }
  return o;
}

const char* kRotor =
    "<diameter unit=\"FT\">20</diameter><numblades>2</numblades><nominalrpm>500</nominalrpm>"
    "<chord unit=\"FT\">1.0</chord><liftcurveslope>6.0</liftcurveslope><twist>0.0</twist>"
    "<tiplossfactor>1.0</tiplossfactor><flappingmoment unit=\"SLUG*FT2\">200</flappingmoment>"
    "<inflowlag>0.1</inflowlag>";

}  // namespace

TEST_CASE("rotor: hover thrust and induced velocity match momentum theory and the blade-element solution",
          "[fdm][propulsion][rotor]") {
  const RotorDef r = load(kRotor);
  const double rho = 0.0023769, rpm = 500.0, theta = 0.12;
  const RotorLoads o = hover(r, rpm, theta, rho);
  REQUIRE(std::isfinite(o.thrust_lbs));
  const double radius = 10.0, omega_r = rpm / 60.0 * 2.0 * kPi * radius;
  const double area = kPi * radius * radius;
  // momentum theory: T = 2 rho A vi^2
  const double vi_momentum = std::sqrt(o.thrust_lbs / (2.0 * rho * area));
  CHECK(o.vi_fps == Approx(vi_momentum).epsilon(1e-6));
  // blade element with uniform inflow, no twist, no tip loss: CT/sigma = a/2 (theta/3 - nu/2) and
  // nu^2 = CT / 2, i.e. nu^2 + (sigma a / 8) nu - sigma a theta / 12 = 0
  const double sigma = 2.0 * 1.0 / (kPi * radius), a = 6.0;
  const double p = sigma * a / 8.0, q = sigma * a * theta / 12.0;
  const double nu = 0.5 * (-p + std::sqrt(p * p + 4.0 * q));
  CHECK(o.nu == Approx(nu).epsilon(1e-6));
  CHECK(o.lambda == Approx(-nu).epsilon(1e-6));
  const double ct = sigma * a / 2.0 * (theta / 3.0 - nu / 2.0);
  CHECK(o.ct == Approx(ct).epsilon(1e-6));
  const double thrust = ct * rho * area * omega_r * omega_r;
  CHECK(o.thrust_lbs == Approx(thrust).epsilon(1e-6));
  // by hand: sigma 0.063662, nu 0.042381, CT 0.0035924, (Omega R)^2 274156 ft2/s2, rho A 0.74673
  CHECK(o.thrust_lbs == Approx(735.4).epsilon(1e-3));
  CHECK(o.vi_fps == Approx(0.042381 * 523.6).epsilon(1e-3));
  // torque: profile (Bramwell, drag coefficient 0.009 + 0.3 (6 CT / (a sigma))^2) + induced T vi / Omega
  const double delta = 0.009 + 0.3 * std::pow(6.0 * ct / (a * sigma), 2);
  const double q_profile = rho * 2.0 * 1.0 * delta * omega_r * omega_r * radius * radius / 8.0;
  const double q_induced = thrust * nu * radius;
  CHECK(o.torque_lbsft == Approx(q_profile + q_induced).epsilon(1e-6));
  // hover: no flapping, no in-plane force, thrust straight up (body -z) through the hub
  CHECK(std::fabs(o.a1s) < 1e-12);
  CHECK(std::fabs(o.b1s) < 1e-12);
  CHECK(o.force_body_lbs.z() == Approx(-o.thrust_lbs).epsilon(1e-12));
  CHECK(std::fabs(o.force_body_lbs.x()) < 1e-9 * o.thrust_lbs);
  CHECK(std::fabs(o.force_body_lbs.y()) < 1e-9 * o.thrust_lbs);
  // the torque reaction (sense +1: counter-clockwise seen from above) yaws the body nose right
  CHECK(o.moment_body_lbsft.z() == Approx(o.torque_lbsft).epsilon(1e-12));
}

TEST_CASE("rotor: thrust grows with collective and with the square of the rotor speed at fixed inflow ratio",
          "[fdm][propulsion][rotor]") {
  const RotorDef r = load(kRotor);
  const RotorLoads lo = hover(r, 500.0, 0.08, 0.0023769);
  const RotorLoads hi = hover(r, 500.0, 0.14, 0.0023769);
  CHECK(hi.thrust_lbs > 1.5 * lo.thrust_lbs);
  // same collective, double speed: the same inflow ratio (it depends on theta and sigma a only),
  // four times the thrust
  const RotorLoads fast = hover(r, 1000.0, 0.08, 0.0023769);
  CHECK(fast.nu == Approx(lo.nu).epsilon(1e-6));
  CHECK(fast.thrust_lbs == Approx(4.0 * lo.thrust_lbs).epsilon(1e-6));
}

TEST_CASE("rotor: JSBSim's defaults and derived constants", "[fdm][propulsion][rotor]") {
  const RotorDef r = load("<diameter unit=\"FT\">40</diameter><numblades>4</numblades><nominalrpm>300</nominalrpm>"
                          "<chord unit=\"FT\">1.5</chord>");
  const auto& s = r.spec;
  CHECK(s.radius_ft == 20.0);
  CHECK(s.min_rpm == 1.0);
  CHECK(s.max_rpm == 600.0);
  CHECK(s.hinge_offset_ft == Approx(1.0));                                   // 0.05 R
  CHECK(s.flapping_moment_slugft2 == Approx(1.5 * 1.5 * 19.0 * 19.0 * 0.57)); // 0.57 c^2 (R - e)^2
  CHECK(s.polar_moment_slugft2 == Approx(1.1 * 4.0 * s.flapping_moment_slugft2));
  CHECK(s.solidity == Approx(4.0 * 1.5 / (kPi * 20.0)));
  CHECK(s.twist_rad == -0.17);
  CHECK(s.lift_curve_slope == 6.0);
  // inflow lag 16 / (Lock number at 0.002356 slug/ft3 * nominal Omega)
  const double lock = 6.0 * 1.5 * std::pow(20.0, 4) / s.flapping_moment_slugft2 * 0.002356;
  CHECK(s.inflow_lag_s == Approx(16.0 / (lock * 300.0 / 60.0 * 2.0 * kPi)));
  CHECK(s.control_map == fdm::internal::RotorControlMap::Main);
  CHECK_FALSE(s.external_rpm);
}

TEST_CASE("rotor: a tail rotor driven by an earlier engine, and bad input", "[fdm][propulsion][rotor]") {
  const fdm::xml::Document doc = fdm::xml::load_string(
      "<rotor name=\"tail\"><diameter unit=\"FT\">5</diameter><numblades>2</numblades><gearratio>2</gearratio>"
      "<nominalrpm>2000</nominalrpm><chord unit=\"FT\">0.5</chord><ExternalRPM>0</ExternalRPM>"
      "<controlmap>tail</controlmap></rotor>",
      "tail.xml");
  fdm::internal::RotorSpec s;
  const double gear[1] = {6.0};
  fdm::internal::load_rotor(doc.root(), 1, gear, 1, s);
  CHECK(s.external_rpm);
  CHECK(s.rpm_source == 0);
  CHECK(s.source_gear_ratio == 6.0);  // its speed: the main rotor's times 6 / 2
  CHECK(s.control_map == fdm::internal::RotorControlMap::Tail);
  fdm::PropertyCatalog c;
  RotorDef def;
  def.spec = s;
  fdm::internal::intern_rotor_properties(1, def, c);
  CHECK(c.find("propulsion/engine[1]/antitorque-ctrl-rad") == def.p.collective);
  CHECK(c.find("propulsion/engine[0]/rotor-rpm") == def.p.source_rpm);

  const fdm::xml::Document bad = fdm::xml::load_string(
      "<rotor name=\"bad\">\n<diameter unit=\"FT\">5</diameter>\n<numblades>0</numblades></rotor>", "bad_rotor.xml");
  fdm::internal::RotorSpec b;
  CHECK_THROWS_WITH(fdm::internal::load_rotor(bad.root(), 0, gear, 0, b),
                    Catch::Contains("bad_rotor.xml") && Catch::Contains("numblades"));
  const fdm::xml::Document flat = fdm::xml::load_string(
      "<rotor name=\"flat\">\n<diameter unit=\"FT\">5</diameter>\n<liftcurveslope>0</liftcurveslope></rotor>",
      "flat_rotor.xml");
  CHECK_THROWS_WITH(fdm::internal::load_rotor(flat.root(), 0, gear, 0, b),
                    Catch::Contains("flat_rotor.xml:3") && Catch::Contains("liftcurveslope"));
}

// ---------------------------------------------------------------------------------------------
// The rotor in a <propulsion>: an electric motor driving a main rotor through the transmission,
// and a tail rotor linked to it by <ExternalRPM>.

#include <filesystem>
#include <vector>

#include "propulsion/propulsion.hpp"
#include "test_paths.hpp"

namespace {

using fdm::CoreProperty;
using fdm::index;

const char* kMotor20Hp = R"(<electric_engine name="m"> <power unit="HP"> 20 </power> </electric_engine>)";
const char* kMain = R"(<rotor name="main">
  <diameter unit="FT"> 12 </diameter> <numblades> 2 </numblades> <gearratio> 6 </gearratio>
  <nominalrpm> 1000 </nominalrpm> <maxrpm> 1200 </maxrpm> <chord unit="FT"> 0.7 </chord>
  <twist unit="DEG"> -8 </twist> <flappingmoment unit="SLUG*FT2"> 2.0 </flappingmoment>
  <massmoment> 0.5 </massmoment> <polarmoment unit="SLUG*FT2"> 5 </polarmoment>
  <inflowlag> 0.1 </inflowlag> <maxbrakepower unit="HP"> 5 </maxbrakepower>
  <gearloss unit="HP"> 0 </gearloss>
</rotor>)";
const char* kTail = R"(<rotor name="tail">
  <diameter unit="FT"> 2 </diameter> <numblades> 2 </numblades> <gearratio> 1.2 </gearratio>
  <nominalrpm> 5000 </nominalrpm> <chord unit="FT"> 0.2 </chord> <inflowlag> 0.05 </inflowlag>
  <ExternalRPM> 0 </ExternalRPM> <controlmap> TAIL </controlmap>
</rotor>)";
const char* kHeliPropulsion = R"(<propulsion>
  <engine file="m">
    <thruster file="main">
      <location unit="IN"> <x> 40 </x> <y> 0 </y> <z> 30 </z> </location>
      <orient unit="DEG"> <roll> 0 </roll> <pitch> 90 </pitch> <yaw> 0 </yaw> </orient>
      <sense> 1 </sense>
    </thruster>
  </engine>
  <engine file="m">
    <thruster file="tail">
      <location unit="IN"> <x> 120 </x> <y> 0 </y> <z> 20 </z> </location>
      <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 90 </yaw> </orient>
    </thruster>
  </engine>
</propulsion>)";

struct HeliRig {
  test_paths::ScratchDir dir{"rotor_rig"};
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  HeliRig() {
    dir.write("engine/m.xml", kMotor20Hp);
    dir.write("engine/main.xml", kMain);
    dir.write("engine/tail.xml", kTail);
    const auto doc = fdm::xml::load_string(kHeliPropulsion, (dir.path / "aircraft" / "h.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023769;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
    v[index(CoreProperty::InertiaCgXIn)] = 40.0;
    v[index(CoreProperty::PositionHAglFt)] = 500.0;
  }
  double& operator[](const std::string& name) {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  }
  void run(int steps, double dt = 1.0 / 120.0) {
    for (int k = 0; k < steps; ++k) {
      fdm::internal::StepContext ctx{v.data(), dt};
      propulsion.run(ctx, force, moment);
    }
  }
};

}  // namespace

TEST_CASE("rotor: an electric motor spins a main rotor up through the transmission; the tail rotor "
          "follows it by ExternalRPM", "[fdm][propulsion][rotor]") {
  HeliRig h;
  h["fcs/throttle-pos-norm"] = 1.0;
  h["propulsion/engine/collective-ctrl-rad"] = 0.22;
  h["propulsion/engine[1]/antitorque-ctrl-rad"] = 0.1;
  // the first step is made at a zero step (JSBSim's second RunIC evaluation): the rotor stays at
  // <minrpm> (default 1); the second one spins it up
  h.run(1);
  CHECK(h["propulsion/engine/rotor-rpm"] == 1.0);
  h.run(1);
  CHECK(h["propulsion/engine/rotor-rpm"] > 1.0);
  h.run(120 * 30);
  const double rpm = h["propulsion/engine/rotor-rpm"];
  REQUIRE(std::isfinite(rpm));
  // 20 hp against the rotor's torque: it settles below <maxrpm>, the engine geared 6:1 to it
  CHECK(rpm > 500.0);
  CHECK(rpm <= 1200.0);
  CHECK(h["propulsion/engine/engine-rpm"] == Approx(6.0 * rpm).epsilon(1e-9));
  CHECK(h["propulsion/engine/free-wheel-transmission"] == 1.0);
  // steady: the rotor absorbs the motor's power (torque * omega = 20 hp), less nothing (no gear loss)
  const double omega = rpm / 60.0 * 2.0 * kPi;
  h.run(120 * 30);
  CHECK(h["propulsion/engine/torque-lbsft"] * omega == Approx(20.0 * 550.0).epsilon(0.01));
  // the tail rotor turns at the main rotor's speed times 6 / 1.2, a step behind it
  const double main_before = h["propulsion/engine/rotor-rpm"];
  h.run(1);
  CHECK(h["propulsion/engine[1]/rotor-rpm"] == Approx(h["propulsion/engine/rotor-rpm"] * 6.0 / 1.2).epsilon(1e-12));
  CHECK(std::fabs(h["propulsion/engine/rotor-rpm"] - main_before) < 0.5);
  // thrust up (body -z) and the main rotor's torque reaction nose right (sense +1)
  CHECK(h["propulsion/engine/thrust-lbs"] > 50.0);
  CHECK(h.force.z() < -50.0);
  CHECK(std::isfinite(h["propulsion/engine/a0-rad"]));
  CHECK(h["propulsion/engine/a0-rad"] > 0.0);  // coning up under thrust
  CHECK(h["propulsion/engine/inflow-ratio"] < 0.0);
  CHECK(h["propulsion/engine/induced-inflow-ratio"] > 0.0);
  CHECK(h["propulsion/engine/vi-fps"] == Approx(h["propulsion/engine/induced-inflow-ratio"] * omega * 6.0).epsilon(1e-3));
}

TEST_CASE("rotor: declutched, the rotor runs down; the brake stops it faster", "[fdm][propulsion][rotor]") {
  double after_free = 0.0, after_brake = 0.0;
  for (int braked = 0; braked < 2; ++braked) {
    HeliRig h;
    h["fcs/throttle-pos-norm"] = 1.0;
    h["propulsion/engine/collective-ctrl-rad"] = 0.05;
    h.run(120 * 30);
    const double spun = h["propulsion/engine/rotor-rpm"];
    h["propulsion/engine/clutch-ctrl-norm"] = 0.0;
    h["propulsion/engine/brake-ctrl-norm"] = braked ? 1.0 : 0.0;
    h.run(120 * 5);
    const double rpm = h["propulsion/engine/rotor-rpm"];
    CHECK(rpm < spun);
    // the motor, unloaded, runs away from the rotor
    CHECK(h["propulsion/engine/engine-rpm"] > 6.0 * rpm);
    (braked ? after_brake : after_free) = rpm;
  }
  CHECK(after_brake < after_free - 10.0);
}

TEST_CASE("rotor: speed dictated by x-rpm-dict, the ground effect's lagged height, TANDEM controls",
          "[fdm][propulsion][rotor]") {
  test_paths::ScratchDir dir("rotor_dict");
  dir.write("engine/m.xml", kMotor20Hp);
  dir.write("engine/dict.xml", R"(<rotor name="dict">
    <diameter unit="FT"> 12 </diameter> <numblades> 2 </numblades> <gearratio> 4 </gearratio>
    <nominalrpm> 1000 </nominalrpm> <chord unit="FT"> 0.7 </chord> <inflowlag> 0.1 </inflowlag>
    <groundeffectexp> 0.1 </groundeffectexp> <groundeffectshift unit="FT"> 2 </groundeffectshift>
    <ExternalRPM> -1 </ExternalRPM> <controlmap> tandem </controlmap>
  </rotor>)");
  const auto doc = fdm::xml::load_string(R"(<propulsion>
    <engine file="m"><thruster file="dict">
      <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <orient unit="DEG"> <roll> 0 </roll> <pitch> 90 </pitch> <yaw> 0 </yaw> </orient>
    </thruster></engine></propulsion>)", (dir.path / "aircraft" / "d.xml").string());
  fdm::PropertyCatalog c;
  fdm::internal::Propulsion prop;
  prop.load(doc.root(), dir.path / "aircraft", dir.path, c);
  for (const char* n : {"propulsion/engine/tail-collective-ctrl-rad", "propulsion/engine/lateral-ctrl-rad",
                        "propulsion/engine/longitudinal-ctrl-rad", "propulsion/engine/x-rpm-dict"}) {
    CHECK(c.find(n) != fdm::kNoProperty);
  }
  CHECK(c.find("propulsion/engine/collective-ctrl-rad") == fdm::kNoProperty);
  CHECK(c.find("propulsion/engine/clutch-ctrl-norm") == fdm::kNoProperty);  // no transmission
  const auto thrust_after = [&](double h_agl_ft, double seconds) {
    std::vector<double> v = c.make_values();
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023769;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[static_cast<std::size_t>(c.find("propulsion/engine/x-rpm-dict"))] = 4000.0;
    v[static_cast<std::size_t>(c.find("propulsion/engine/tail-collective-ctrl-rad"))] = 0.15;
    v[index(CoreProperty::PositionHAglFt)] = h_agl_ft;
    Eigen::Vector3d f, m;
    for (int k = 0; k < static_cast<int>(seconds * 120.0); ++k) {
      fdm::internal::StepContext ctx{v.data(), 1.0 / 120.0};
      prop.run(ctx, f, m);
    }
    // the dictated speed over this rotor's gear ratio (the source's ratio is 1)
    CHECK(v[static_cast<std::size_t>(c.find("propulsion/engine/rotor-rpm"))] == 1000.0);
    CHECK(v[static_cast<std::size_t>(c.find("propulsion/engine/engine-rpm"))] == 4000.0);
    return v[static_cast<std::size_t>(c.find("propulsion/engine/thrust-lbs"))];
  };
  const double far = thrust_after(500.0, 20.0);
  const double near = thrust_after(3.0, 20.0);
  REQUIRE(std::isfinite(far));
  CHECK(far > 20.0);
  // in ground effect the inflow is scaled down by 1 - exp(-0.1 (3 + 2)) = 0.39 -> clamped 0.5:
  // more thrust at the same collective
  CHECK(near > 1.15 * far);
  // the height is lagged by JSBSim's 1 Hz Tustin filter from 0: after one step at 500 ft the
  // filtered height is 500 * (1/120) / (2 + 1/120)
  std::vector<double> v = c.make_values();
  v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023769;
  v[static_cast<std::size_t>(c.find("propulsion/engine/x-rpm-dict"))] = 4000.0;
  v[index(CoreProperty::PositionHAglFt)] = 500.0;
  Eigen::Vector3d f, m;
  fdm::internal::StepContext ctx{v.data(), 1.0 / 120.0};
  prop.run(ctx, f, m);
  const double ca = (1.0 / 120.0) / (2.0 + 1.0 / 120.0);
  CHECK(v[static_cast<std::size_t>(c.find("propulsion/engine/internal/rotor-hagl-filter-out"))] ==
        Approx(500.0 * ca).epsilon(1e-12));
}
