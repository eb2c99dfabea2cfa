// Propulsion: piston and electric engines, fixed and governed propellers, tanks, file lookup.
//
// The engine and propellers are written inline with flat C_THRUST / C_POWER tables so that the
// steady states have closed forms: at full throttle and the rated manifold-pressure ratio the
// piston's brake torque is constant, so n^2 = 2 pi Q / (CP rho D^5) and T = CT rho n^2 D^4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/properties.hpp"
#include "propulsion/propulsion.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace fs = std::filesystem;
using fdm::CoreProperty;
using fdm::index;
using fdm::internal::Propulsion;
using fdm::internal::StepContext;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPsl = 2116.2166;   // psf
constexpr double kRhoSl = 0.0023768924;  // slug/ft3
constexpr double kInHg = 3386.389 / (4.4482216152605 / 0.09290304);  // psf per inHg (70.726)

// A scratch folder deleted at the end of the test.
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Engine: 100 hp at 2500 rpm and 28 inHg, 200 in3 four-stroke, bsfc 0.5 (which JSBSim's model
// takes as the indicated specific fuel consumption, so the rated power is not reached), 2 hp
// friction, 10 % power lost on one magneto.
const char* kEngine = R"(<?xml version="1.0"?>
<piston_engine name="test100">
  <minmp unit="INHG"> 6.0 </minmp>
  <maxmp unit="INHG"> 28.0 </maxmp>
  <displacement unit="IN3"> 200 </displacement>
  <maxhp> 100 </maxhp>
  <cycles> 4 </cycles>
  <idlerpm> 700 </idlerpm>
  <maxrpm> 2500 </maxrpm>
  <sparkfaildrop> 0.1 </sparkfaildrop>
  <static-friction unit="HP"> 2 </static-friction>
  <starter-torque> 60 </starter-torque>
  <starter-rpm> 1200 </starter-rpm>
  <bsfc unit="LBS/HP*HR"> 0.5 </bsfc>
  <man-press-lag> 0.1 </man-press-lag>
</piston_engine>
)";

std::string flat_prop(double ct, double cp, double ixx = 1.5) {
  return R"(<propeller name="flat">
  <ixx unit="SLUG*FT2"> )" + std::to_string(ixx) + R"( </ixx>
  <diameter unit="IN"> 72 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 1 </gearratio>
  <table name="C_THRUST" type="internal"><tableData>
    0.0 )" + std::to_string(ct) + R"(
    3.0 )" + std::to_string(ct) + R"(
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
    0.0 )" + std::to_string(cp) + R"(
    3.0 )" + std::to_string(cp) + R"(
  </tableData></table>
</propeller>)";
}

std::string propulsion_xml(const std::string& engine, const std::string& prop,
                           double contents0 = 80.0, double contents1 = 80.0,
                           int priority1 = 1) {
  return R"(<propulsion>
  <engine file=")" + engine + R"(">
    <location unit="IN"> <x> 10 </x> <y> 0 </y> <z> 0 </z> </location>
    <feed> 0 </feed>
    <feed> 1 </feed>
    <thruster file=")" + prop + R"(">
      <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <orientation unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orientation>
      <sense> 1 </sense>
    </thruster>
  </engine>
  <tank type="FUEL">
    <location unit="IN"> <x> 40 </x> <y> -50 </y> <z> 20 </z> </location>
    <drain_location unit="IN"> <x> 40 </x> <y> -50 </y> <z> 10 </z> </drain_location>
    <capacity unit="LBS"> 100 </capacity>
    <contents unit="LBS"> )" + std::to_string(contents0) + R"( </contents>
    <unusable unit="LBS"> 1 </unusable>
  </tank>
  <tank type="FUEL">
    <location unit="IN"> <x> 40 </x> <y> 50 </y> <z> 20 </z> </location>
    <capacity unit="LBS"> 100 </capacity>
    <contents unit="LBS"> )" + std::to_string(contents1) + R"( </contents>
    <unusable unit="LBS"> 1 </unusable>
    <priority> )" + std::to_string(priority1) + R"( </priority>
  </tank>
</propulsion>)";
}

// Standard atmosphere (troposphere) in JSBSim units.
void set_air(std::vector<double>& v, double h_ft) {
  const double t = 518.67 - 0.00356616 * h_ft;
  const double p = kPsl * std::pow(t / 518.67, 5.2558797);
  v[index(CoreProperty::AtmosphereTR)] = t;
  v[index(CoreProperty::AtmospherePPsf)] = p;
  const double r = kPsl / (kRhoSl * 518.67);  // 1716.56 ft*lbf/(slug*R)
  v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = p / (r * t);
  v[index(CoreProperty::AtmosphereAFps)] = std::sqrt(1.4 * r * t);
  v[index(CoreProperty::AtmospherePressureAltitude)] = h_ft;
}

struct Rig {
  const test_paths::ScratchDir dir{"avsim_prop"};
  fdm::PropertyCatalog catalog;
  Propulsion propulsion;
  std::vector<double> v;

  explicit Rig(const std::string& prop_text, const std::string& engine_text = kEngine,
               double c0 = 80.0, double c1 = 80.0, int priority1 = 1) {
    write(dir.path / "aircraft" / "Engines" / "test100.xml", engine_text);
    write(dir.path / "aircraft" / "Engines" / "flat.xml", prop_text);
    const auto doc = fdm::xml::load_string(propulsion_xml("test100", "flat", c0, c1, priority1),
                                           (dir.path / "aircraft" / "uav.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    set_air(v, 0.0);
    v[index(CoreProperty::InertiaCgXIn)] = 40.0;
    v[at("fcs/throttle-pos-norm")] = 1.0;
  }
  fdm::PropertyIndex at(const std::string& name) const {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return i;
  }
  double& operator[](const std::string& name) { return v[static_cast<std::size_t>(at(name))]; }
  Eigen::Vector3d force, moment;
  void settle() {
    StepContext ctx{v.data(), 0.0};
    propulsion.run(ctx, force, moment);
  }
  void step(double seconds, double dt = 1.0 / 120.0) {
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < n; ++k) {
      StepContext ctx{v.data(), dt};
      propulsion.run(ctx, force, moment);
    }
  }
};

// Hand calculation of the test engine with JSBSim's piston equations (SI, as JSBSim computes
// them): manifold pressure from the intake impedances, air flow from the swept volume, fuel from
// the equivalence ratio, power = fuel / ISFC * mixture efficiency - friction + pumping.
// Ambient pressure p (psf), temperature t (R), no ram air.
struct Hand {
  static constexpr double kPaPerPsf = 47.88025898;
  static constexpr double kPaPerInHg = 3386.389;
  double disp_m3 = 200.0 * 1.6387064e-5;  // 200 in3
  double ve = 0.85, cr = 8.5;             // JSBSim's default volumetric efficiency, compression
  double isfc = 0.5, friction_hp = 2.0;
  // Ze = 100 / (rpm * 4.375 / 360) (default stroke and peak piston speed); the airbox Za makes
  // 28 inHg at 2500 rpm and full throttle from 101320.73 Pa (Za = 3.2914 * (29.920 / 28 - 1) =
  // 0.2257); the throttle's Zt0 = Ze(700 rpm) * (29.920 / 6 - 1) - Za = 46.64 makes 6 inHg
  // closed at 700 rpm.
  double ze(double rpm) const { return 100.0 / (rpm * 4.375 / 360.0); }
  double za = ze(2500.0) * (101320.73 / (28.0 * kPaPerInHg) - 1.0);
  double zt0 = ze(700.0) * (101320.73 / (6.0 * kPaPerInHg) - 1.0) - za;
  double map_inhg(double p, double throttle, double rpm) const {
    const double zt = (1.0 - throttle) * (1.0 - throttle) * zt0;
    return p * kPaPerPsf / kPaPerInHg * ze(rpm) / (ze(rpm) + za + zt);
  }
  // JSBSim's default mixture efficiency is 1 between fuel/air ratios 0.07786 and 0.08845; the
  // rated equivalence ratio 1.3 gives 0.08844.
  struct Power {
    double hp = 0.0, fuel_pph = 0.0, combustion_hp = 0.0;
  };
  Power power(double p, double t, double map_in, double rpm, double spark = 1.0) const {
    const double pa = p * kPaPerPsf, map = map_in * kPaPerInHg;
    const double ratio = std::min(pa / map, cr);
    const double ve_pressure = 0.3 / 1.3 + (cr - ratio) / (1.3 * (cr - 1.0));
    const double air_kg_s = disp_m3 * rpm / 120.0 * ve * ve_pressure * map / (287.3 * t / 1.8);
    Power out;
    out.fuel_pph = air_kg_s * 1.3 / 14.7 * 2.2046 * 3600.0;
    out.combustion_hp = out.fuel_pph / isfc * spark;
    const double fmep = -(18400.0 * rpm * 4.375 / 360.0 * 0.3048 + 46500.0);
    const double pmep = (map - pa) * ve;
    out.hp = out.combustion_hp - friction_hp + (pmep + fmep) * disp_m3 * rpm / (4.0 * 22371.0);
    return out;
  }
  // Steady propeller speed (rev/s) of the flat propeller (D = 6 ft) at full throttle and the
  // rated mixture: the fixed point of P(n, MAP(n)) = CP rho n^3 D^5; power and MAP there.
  double steady_n(double p, double t, double rho, double cp, double spark, Power& power_out,
                  double& map_out) const {
    double n = 30.0;
    for (int k = 0; k < 300; ++k) {
      map_out = map_inhg(p, 1.0, n * 60.0);
      power_out = power(p, t, map_out, n * 60.0, spark);
      n = std::cbrt(power_out.hp * 550.0 / (cp * rho * std::pow(6.0, 5)));
    }
    return n;
  }
};

}  // namespace

TEST_CASE("static thrust and power at sea level match the hand calculation (0.2 %)", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  REQUIRE(rig.propulsion.engine_count() == 1);
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.settle();
  // Hand calculation: at 1959 rpm Ze = 4.200, MAP = 29.921 * 4.200 / 4.426 = 28.40 inHg; the
  // air flow (3.277e-3 m3 * 1959 / 120 * 0.85 * 1.005 at 1.184 kg/m3) burns 36.88 lbs/hr, i.e.
  // 73.76 hp of combustion at ISFC 0.5, less 2 hp friction and 13.2 hp of pumping and friction
  // losses: 58.5 hp = CP rho n^3 D^5; T = CT rho n^2 D^4 = 328.5 lbf.
  const Hand h;
  CHECK(h.map_inhg(kPsl, 1.0, 2500.0) == Approx(28.0 * 101325.0 / 101320.73).epsilon(1e-6));
  Hand::Power pw;
  double map = 0.0;
  const double n = h.steady_n(kPsl, 518.67, kRhoSl, 0.05, 1.0, pw, map);
  CHECK(n * 60.0 == Approx(1959.5).epsilon(0.001));
  CHECK(pw.hp == Approx(58.52).epsilon(0.001));
  CHECK(map == Approx(28.395).epsilon(0.001));
  const double thrust = 0.1 * kRhoSl * n * n * std::pow(6.0, 4);
  CHECK(thrust == Approx(328.5).epsilon(0.001));
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(n * 60.0).epsilon(0.002));
  CHECK(rig["propulsion/engine/engine-rpm"] == Approx(n * 60.0).epsilon(0.002));
  CHECK(rig["propulsion/engine/thrust-lbs"] == Approx(thrust).epsilon(0.002));
  CHECK(rig.force.x() == Approx(thrust).epsilon(0.002));
  CHECK(std::abs(rig.force.y()) < 1e-9);
  CHECK(rig["propulsion/engine/power-hp"] == Approx(pw.hp).epsilon(0.002));
  CHECK(rig["propulsion/engine/map-inhg"] == Approx(map).epsilon(1e-5));
  CHECK(rig["propulsion/engine/advance-ratio"] == Approx(0.0).margin(1e-12));
  // momentum theory at rest: v_i = sqrt(2 T / (rho A)) / 2, A = pi 9 ft2
  CHECK(rig["propulsion/engine/prop-induced-velocity_fps"] ==
        Approx(0.5 * std::sqrt(2.0 * thrust / (kRhoSl * kPi * 9.0))).epsilon(0.002));
  CHECK(rig["propulsion/engine/running"] == 1.0);
  CHECK(rig["propulsion/engine/set-running"] == 1.0);
  CHECK(rig["propulsion/engine/magneto_cmd"] == 3.0);
  // torque reaction of a clockwise (sense +1) propeller rolls the aircraft left
  const double q = pw.hp * 550.0 / (2.0 * kPi * n);
  CHECK(rig.moment.x() == Approx(-q).epsilon(0.002));

  SECTION("time stepping from rest under the starter reaches the same steady state (0.5 %)") {
    Rig r2(flat_prop(0.1, 0.05));
    r2["propulsion/magneto_cmd"] = 3;
    r2["propulsion/starter_cmd"] = 1;
    r2.step(3.0);
    CHECK(r2["propulsion/engine/running"] == 1.0);
    r2["propulsion/starter_cmd"] = 0;
    r2.step(20.0);
    CHECK(r2["propulsion/engine/cranking"] == 0.0);
    CHECK(r2["propulsion/engine/propeller-rpm"] == Approx(n * 60.0).epsilon(0.005));
    CHECK(r2["propulsion/engine/thrust-lbs"] == Approx(thrust).epsilon(0.005));
  }
}

TEST_CASE("power and thrust at 10000 ft match the hand calculation and fall with density (0.2 %)", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  set_air(rig.v, 10000.0);
  const double p = rig.v[index(CoreProperty::AtmospherePPsf)];
  const double t = rig.v[index(CoreProperty::AtmosphereTR)];
  const double rho = rig.v[index(CoreProperty::AtmosphereRhoSlugsFt3)];
  // Lean to the sea-level equivalence ratio: phi = 1.3 * mixture * 101325 Pa / p.
  rig["fcs/mixture-pos-norm"] = p / kPsl;
  rig.propulsion.set_running(rig.v.data(), 0, true);
  rig.settle();
  const Hand h;
  Hand::Power pw;
  double map = 0.0;
  const double n = h.steady_n(p, t, rho, 0.05, 1.0, pw, map);
  CHECK(rig["propulsion/engine/map-inhg"] == Approx(map).epsilon(1e-5));
  // 20.58 inHg ambient; at 1880 rpm the impedances pass 0.951 of it
  CHECK(map == Approx(19.57).epsilon(0.001));
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(n * 60.0).epsilon(0.002));
  CHECK(rig["propulsion/engine/thrust-lbs"] == Approx(0.1 * rho * n * n * 1296.0).epsilon(0.002));
  const double power_alt = rig["propulsion/engine/power-hp"];
  CHECK(power_alt == Approx(pw.hp).epsilon(0.002));
  CHECK(pw.hp == Approx(38.15).epsilon(0.001));
  // the air (and so the fuel) flow falls with the manifold pressure; the losses do not
  Rig sl(flat_prop(0.1, 0.05));
  sl.propulsion.set_running(sl.v.data(), -1, true);
  sl.settle();
  CHECK(power_alt < 0.7 * sl["propulsion/engine/power-hp"]);

  SECTION("full rich at 10000 ft is beyond JSBSim's rich limit (fuel/air 0.125): the engine stops") {
    rig["fcs/mixture-pos-norm"] = 1.0;
    rig.step(1.0);
    CHECK(rig["propulsion/engine/running"] == 0.0);
    CHECK(rig["propulsion/engine/power-hp"] < 0.0);
  }
}

TEST_CASE("fuel flow is ISFC times the combustion power (1e-6)", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.settle();
  const Hand h;
  const double rpm = rig["propulsion/engine/engine-rpm"];
  const Hand::Power pw = h.power(kPsl, 518.67, rig["propulsion/engine/map-inhg"], rpm);
  CHECK(rig["propulsion/engine/fuel-flow-rate-pps"] * 3600.0 == Approx(pw.fuel_pph).epsilon(1e-6));
  CHECK(pw.fuel_pph == Approx(0.5 * pw.combustion_hp).epsilon(1e-12));
  CHECK(rig["propulsion/engine/power-hp"] == Approx(pw.hp).epsilon(1e-6));
  CHECK(rig["propulsion/engine/fuel-flow-rate-gph"] == Approx(pw.fuel_pph / 6.6).epsilon(1e-6));
  CHECK(rig["propulsion/engine/bsfc-lbs_hphr"] == 0.5);

  SECTION("at part throttle fuel per horsepower is higher (friction and pumping losses)") {
    const double full = rig["propulsion/engine/fuel-flow-rate-pps"] * 3600.0 / rig["propulsion/engine/power-hp"];
    rig["fcs/throttle-pos-norm"] = 0.5;
    rig.settle();
    const double pph = rig["propulsion/engine/fuel-flow-rate-pps"] * 3600.0;
    const double hp = rig["propulsion/engine/power-hp"];
    CHECK(hp < 40.0);
    CHECK(pph / hp > full + 0.05);
  }
  SECTION("without <bsfc>, the ISFC is calibrated so that the rated point gives about maxhp") {
    std::string engine = kEngine;
    const std::string bsfc = "  <bsfc unit=\"LBS/HP*HR\"> 0.5 </bsfc>\n";
    engine.erase(engine.find(bsfc), bsfc.size());
    const auto doc = fdm::xml::load_string(engine, "nobsfc.xml");
    fdm::internal::PistonSpec s;
    fdm::internal::load_piston(doc.root(), s);
    // JSBSim's calibration: ISFC = 1.1 * 200 * 2500 * 0.85 * (28 / 29.92) / (9411 * (100 +
    // losses - 2)), the losses (pumping below 29.92 inHg and friction at 2500 rpm) 20.4 hp
    const double pmep = (29.92 - 28.0) * 3386.389 * 0.85;
    const double fmep = 18400.0 * 2500.0 * 4.375 / 360.0 * 0.3048 + 46500.0;
    const double losses = (pmep + fmep) * 200.0 * 1.6387064e-5 * 2500.0 / (4.0 * 22371.0);
    CHECK(losses == Approx(20.37).epsilon(0.001));
    CHECK(s.isfc_lbs_hphr == Approx(1.1 * 200.0 * 2500.0 * 0.85 * (28.0 / 29.92) / (9411.0 * (100.0 + losses - 2.0))).epsilon(1e-12));
    fdm::internal::AirState air;
    const auto o = fdm::internal::piston_torque(s, air, 28.0, 2500.0, 1.0, 3, true, false);
    CHECK(o.power_hp > 95.0);
    CHECK(o.power_hp < 101.0);
  }
}

TEST_CASE("magnetos off stop the engine and the propeller runs down", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.settle();
  const double rpm0 = rig["propulsion/engine/engine-rpm"];
  rig.step(1.0);
  CHECK(rig["propulsion/engine/engine-rpm"] == Approx(rpm0).epsilon(0.001));
  rig["fcs/throttle-pos-norm"] = 0.0;
  rig["propulsion/magneto_cmd"] = 0;  // global command, copied to every engine
  rig.step(1.0 / 120.0);
  CHECK(rig["propulsion/engine/magneto_cmd"] == 0.0);
  CHECK(rig["propulsion/engine/running"] == 0.0);
  CHECK(rig["propulsion/engine/set-running"] == 0.0);
  CHECK(rig["propulsion/engine/fuel-flow-rate-pps"] == 0.0);
  rig.step(10.0);
  CHECK(rig["propulsion/engine/engine-rpm"] < 150.0);
  CHECK(rig["propulsion/engine/thrust-lbs"] < 2.0);

  SECTION("one magneto loses sparkfaildrop (10 %) of the combustion power") {
    Rig r(flat_prop(0.1, 0.05));
    r.propulsion.set_running(r.v.data(), -1, true);
    r["propulsion/engine/magneto_cmd"] = 1;
    r.settle();
    const Hand h;
    Hand::Power pw;
    double map = 0.0;
    const double n = h.steady_n(kPsl, 518.67, kRhoSl, 0.05, 0.9, pw, map);
    // steady at 1844 rpm: 49.2 hp
    CHECK(n * 60.0 == Approx(1843.9).epsilon(0.001));
    CHECK(r["propulsion/engine/engine-rpm"] == Approx(n * 60.0).epsilon(1e-5));
    CHECK(r["propulsion/engine/power-hp"] == Approx(pw.hp).epsilon(1e-5));
    CHECK(r["propulsion/engine/torque-lbsft"] == Approx(pw.hp * 550.0 / (2.0 * kPi * n)).epsilon(1e-5));
  }
  SECTION("mixture cut-off stops it too") {
    rig.propulsion.set_running(rig.v.data(), 0, true);
    rig["fcs/mixture-pos-norm"] = 0.0;
    rig.step(1.0 / 120.0);
    CHECK(rig["propulsion/engine/running"] == 0.0);
  }
}

TEST_CASE("the starter spins the engine up and it keeps running", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  CHECK(rig["propulsion/engine/running"] == 0.0);
  rig["propulsion/engine/magneto_cmd"] = 3;
  // (at 0.2 this engine, weak with its ISFC of 0.5, cannot overcome its own losses and stops)
  rig["fcs/throttle-pos-norm"] = 0.5;
  rig["propulsion/engine/starter"] = 1;
  rig.step(0.1);
  CHECK(rig["propulsion/engine/cranking"] == 1.0);
  CHECK(rig["propulsion/engine/engine-rpm"] > 10.0);
  CHECK(rig["propulsion/engine/running"] == 0.0);
  rig.step(4.0);
  CHECK(rig["propulsion/engine/running"] == 1.0);
  rig["propulsion/engine/starter"] = 0;
  rig.step(10.0);
  CHECK(rig["propulsion/engine/running"] == 1.0);
  CHECK(rig["propulsion/engine/engine-rpm"] > 700.0);

  SECTION("without magnetos the starter turns it but it does not start") {
    Rig r(flat_prop(0.1, 0.05));
    r["propulsion/engine/starter"] = 1;
    r.step(5.0);
    CHECK(r["propulsion/engine/running"] == 0.0);
    CHECK(r["propulsion/engine/engine-rpm"] > 100.0);
    CHECK(r["propulsion/engine/engine-rpm"] < 1200.0);
  }
}

TEST_CASE("tanks drain by the fuel flow, in priority order, and an empty feed starves the engine", "[fdm][propulsion]") {
  SECTION("equal priorities share the flow (1e-6)") {
    Rig rig(flat_prop(0.1, 0.05));
    rig.propulsion.set_running(rig.v.data(), -1, true);
    rig.settle();
    const double pps = rig["propulsion/engine/fuel-flow-rate-pps"];
    REQUIRE(pps > 0.005);
    CHECK(rig["propulsion/total-fuel-lbs"] == Approx(160.0));
    rig.step(60.0);
    const double burnt = 160.0 - rig["propulsion/total-fuel-lbs"];
    CHECK(burnt == Approx(pps * 60.0).epsilon(1e-6));
    CHECK(rig["propulsion/engine/fuel-used-lbs"] == Approx(burnt).epsilon(1e-9));
    CHECK(rig["propulsion/tank/contents-lbs"] == Approx(80.0 - burnt / 2).epsilon(1e-9));
    CHECK(rig["propulsion/tank[1]/contents-lbs"] == Approx(80.0 - burnt / 2).epsilon(1e-9));
    CHECK(rig.propulsion.tank_weight_lbs(rig.v.data(), 1) == Approx(80.0 - burnt / 2).epsilon(1e-9));
    CHECK(rig["propulsion/tank/pct-full"] == Approx(80.0 - burnt / 2).epsilon(1e-9));
    // the fuel's centre moves towards the drain location (z 20 in full, 10 in empty)
    const double f = rig.propulsion.tank_weight_lbs(rig.v.data(), 0) / 100.0;
    CHECK(rig.propulsion.tank_location_in(rig.v.data(), 0).z() == Approx(10.0 + 10.0 * f));
    CHECK(rig.propulsion.tank_location_in(0).z() == 20.0);
    CHECK(rig.propulsion.tank_location_in(1).y() == 50.0);
  }
  SECTION("priority 1 drains before priority 2") {
    Rig rig(flat_prop(0.1, 0.05), kEngine, 80.0, 80.0, 2);
    rig.propulsion.set_running(rig.v.data(), -1, true);
    rig.step(30.0);
    CHECK(rig["propulsion/tank/contents-lbs"] < 80.0);
    CHECK(rig["propulsion/tank[1]/contents-lbs"] == 80.0);
  }
  SECTION("the tanks empty down to their unusable fuel, then the engine stops") {
    Rig rig(flat_prop(0.1, 0.05), kEngine, 1.05, 1.05);
    rig.propulsion.set_running(rig.v.data(), -1, true);
    rig.settle();
    const double pps = rig["propulsion/engine/fuel-flow-rate-pps"];
    // 0.1 lbs usable: lasts 0.1 / pps seconds (about 8 s)
    rig.step(0.5 * 0.1 / pps);
    CHECK(rig["propulsion/engine/running"] == 1.0);
    rig.step(0.6 * 0.1 / pps + 0.1);
    CHECK(rig["propulsion/tank/contents-lbs"] == Approx(1.0).epsilon(1e-9));
    CHECK(rig["propulsion/tank[1]/contents-lbs"] == Approx(1.0).epsilon(1e-9));
    CHECK(rig["propulsion/engine/starved"] == 1.0);
    CHECK(rig["propulsion/engine/running"] == 0.0);
    CHECK(rig["propulsion/engine/fuel-flow-rate-pps"] == 0.0);
    // a starter cannot restart it
    rig["propulsion/engine/starter"] = 1;
    rig.step(5.0);
    CHECK(rig["propulsion/engine/running"] == 0.0);
  }
}

TEST_CASE("a constant-speed propeller's governor holds the set rpm (5 rpm)", "[fdm][propulsion]") {
  // CT and CP fall with J and rise with blade angle: a generic variable-pitch map.
  const std::string prop = R"(<propeller name="cs">
  <ixx unit="SLUG*FT2"> 1.5 </ixx>
  <diameter unit="IN"> 72 </diameter>
  <numblades> 2 </numblades>
  <minpitch> 10 </minpitch>
  <maxpitch> 40 </maxpitch>
  <constspeed> 1 </constspeed>
  <minrpm> 1500 </minrpm>
  <maxrpm> 2500 </maxrpm>
  <table name="C_THRUST" type="internal"><tableData>
          10     20     30     40
    0.0  0.08   0.11   0.13   0.14
    0.5  0.04   0.09   0.12   0.13
    1.0  -0.02  0.04   0.09   0.12
    1.5  -0.08  -0.02  0.04   0.09
    2.0  -0.12  -0.08  -0.01  0.05
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
          10     20     30     40
    0.0  0.03   0.06   0.10   0.16
    0.5  0.025  0.055  0.095  0.15
    1.0  0.01   0.04   0.08   0.13
    1.5  -0.01  0.02   0.06   0.11
    2.0  -0.03  -0.01  0.03   0.09
  </tableData></table>
</propeller>)";
  Rig rig(prop);
  rig.v[index(CoreProperty::VelocitiesUAeroFps)] = 150.0;
  rig["fcs/advance-pos-norm"] = 0.5;  // 2000 rpm
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.settle();
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(2000.0).margin(0.5));
  const double pitch_full = rig["propulsion/engine/blade-angle"];
  CHECK(pitch_full > 10.0);
  CHECK(pitch_full < 40.0);
  rig.step(5.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(2000.0).margin(5.0));
  // throttle back: the governor fines the pitch and keeps 2000 rpm
  rig["fcs/throttle-pos-norm"] = 0.9;
  rig.step(30.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(2000.0).margin(5.0));
  CHECK(rig["propulsion/engine/blade-angle"] < pitch_full - 1.0);
  // a new set speed
  rig["fcs/advance-pos-norm"] = 0.3;  // 1800 rpm
  rig.step(30.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(1800.0).margin(5.0));
  CHECK(rig["propulsion/engine/advance-ratio"] == Approx(150.0 / (1800.0 / 60.0 * 6.0)).epsilon(0.005));
}

TEST_CASE("electric engine power is throttle times rated power (0.2 %)", "[fdm][propulsion]") {
  const std::string motor = R"(<electric_engine name="m"> <power unit="WATTS"> 7456.9987 </power> </electric_engine>)";
  Rig rig(flat_prop(0.1, 0.05, 0.2), motor);  // 10 hp
  CHECK(rig["propulsion/engine/running"] == 1.0);
  rig["fcs/throttle-pos-norm"] = 0.6;
  rig.settle();
  // P = 6 hp = 3300 ft*lbf/s = CP rho n^3 D^5 -> n = 26.79 rps
  const double n = std::cbrt(3300.0 / (0.05 * kRhoSl * 7776.0));
  CHECK(rig["propulsion/engine/power-hp"] == Approx(6.0).epsilon(1e-6));
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(n * 60.0).epsilon(0.002));
  CHECK(rig["propulsion/engine/thrust-lbs"] == Approx(0.1 * kRhoSl * n * n * 1296.0).epsilon(0.002));
  CHECK(rig["propulsion/engine/fuel-flow-rate-pps"] == 0.0);
  rig.step(2.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] == Approx(n * 60.0).epsilon(0.002));
  CHECK(rig["propulsion/total-fuel-lbs"] == 160.0);

  SECTION("a stopped (failed) motor gives no power; the propeller runs down (below 50 % rpm, 10 % thrust in 5 s)") {
    const double running_thrust = rig["propulsion/engine/thrust-lbs"];
    rig["propulsion/engine/set-running"] = 0.0;
    rig.step(5.0);
    CHECK(rig["propulsion/engine/running"] == 0.0);
    CHECK(rig["propulsion/engine/power-hp"] == 0.0);
    CHECK(rig["propulsion/engine/thrust-lbs"] < 0.1 * running_thrust);
    CHECK(rig["propulsion/engine/propeller-rpm"] < 0.5 * n * 60.0);
  }
}

TEST_CASE("manifold pressure follows JSBSim's impedance model: minmp closed at idle, maxmp open at maxrpm (1e-9)", "[fdm][propulsion]") {
  const auto doc = fdm::xml::load_string(kEngine, "test100.xml");
  fdm::internal::PistonSpec s;
  fdm::internal::load_piston(doc.root(), s);
  const Hand h;
  CHECK(s.z_airbox == Approx(h.za).epsilon(1e-9));
  CHECK(s.z_throttle == Approx(h.zt0).epsilon(1e-9));
  CHECK(h.za == Approx(0.2257).epsilon(0.001));
  CHECK(h.zt0 == Approx(46.64).epsilon(0.001));
  const auto map = [&](double thr, double rpm, double p = kPsl, double pt = 0.0) {
    return fdm::internal::piston_tmap_target_pa(s, thr, p, pt, rpm) / 3386.389;
  };
  CHECK(map(1.0, 2500.0) == Approx(h.map_inhg(kPsl, 1.0, 2500.0)).epsilon(1e-9));
  // calibrated on 101320.73 Pa (JSBSim's): 28 inHg from that pressure
  CHECK(map(1.0, 2500.0, 101320.73 / 47.88025898) == Approx(28.0).epsilon(1e-9));
  CHECK(map(0.0, 700.0, 101320.73 / 47.88025898) == Approx(6.0).epsilon(1e-9));
  // half throttle at 2000 rpm: Ze = 4.1143, Zt = 0.25 * 46.64 = 11.66, MAP = 29.921 * 4.1143 /
  // 16.000 = 7.694 inHg
  CHECK(map(0.5, 2000.0) == Approx(h.map_inhg(kPsl, 0.5, 2000.0)).epsilon(1e-9));
  CHECK(map(0.5, 2000.0) == Approx(7.694).epsilon(0.001));
  // scales with ambient pressure; ram air (the whole impact pressure by default) adds
  CHECK(map(1.0, 2500.0, 0.5 * kPsl) == Approx(0.5 * map(1.0, 2500.0)).epsilon(1e-9));
  CHECK(map(1.0, 2500.0, kPsl, kPsl + 50.0) == Approx(map(1.0, 2500.0) * (kPsl + 50.0) / kPsl).epsilon(1e-9));
  // stopped (Ze = 999999 against Za + Zt = 23.1): the intake pressure, to 1e-4
  CHECK(map(0.3, 0.0) == Approx(kPsl / kInHg).epsilon(1e-4));
  CHECK(map(0.3, 0.0) < kPsl / kInHg);

  SECTION("an idle rpm of 0 or a minmp of 0 is an error naming the file") {
    for (const char* bad : {"<idlerpm> 700 </idlerpm>", "<minmp unit=\"INHG\"> 6.0 </minmp>"}) {
      std::string text = kEngine;
      const std::string repl = std::string(bad).find("idlerpm") != std::string::npos
                                   ? "<idlerpm> 0 </idlerpm>" : "<minmp unit=\"INHG\"> 0 </minmp>";
      text.replace(text.find(bad), std::string(bad).size(), repl);
      const auto d = fdm::xml::load_string(text, "bad_engine.xml");
      fdm::internal::PistonSpec b;
      CHECK_THROWS_WITH(fdm::internal::load_piston(d.root(), b), Catch::Contains("bad_engine.xml"));
    }
  }
}

TEST_CASE("gyroscopic moment is the propeller's angular momentum crossed with the body rate (1e-9)", "[fdm][propulsion]") {
  // JSBSim's rule: a <propeller> with version above 1.0 gets the physical H x omega; without a
  // version (or 1.0) JSBSim's old sign, omega x H, which users' files are flown with
  std::string fixed = flat_prop(0.1, 0.05);
  const std::string tag = "<propeller name=\"flat\">";
  fixed.replace(fixed.find(tag), tag.size(), "<propeller name=\"flat\" version=\"1.1\">");
  for (const bool legacy : {false, true}) {
    Rig rig(legacy ? flat_prop(0.1, 0.05) : fixed);
    rig.propulsion.set_running(rig.v.data(), -1, true);
    rig.settle();
    const Eigen::Vector3d m0 = rig.moment;
    rig.v[index(CoreProperty::VelocitiesQiRadSec)] = 0.2;
    rig.settle();
    const double omega = rig["propulsion/engine/propeller-rpm"] * 2.0 * kPi / 60.0;
    REQUIRE(omega > 200.0);
    // H = (1.5 omega, 0, 0); H x (0, q, 0) = (0, 0, 1.5 omega q): pitching up yaws right
    const double sign = legacy ? -1.0 : 1.0;
    CHECK(rig.moment.z() - m0.z() == Approx(sign * 1.5 * omega * 0.2).epsilon(1e-9));
    CHECK(rig.moment.x() == Approx(m0.x()).epsilon(1e-12));
  }
}

TEST_CASE("thrust below the CG pitches up and p-factor yaws left at positive alpha (1e-9)", "[fdm][propulsion]") {
  std::string prop = flat_prop(0.1, 0.05);
  prop.insert(prop.find("</propeller>"), "  <p_factor> 12 </p_factor>\n");
  Rig rig(prop);
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.v[index(CoreProperty::InertiaCgZIn)] = 10.0;  // the thrust line is 10 in below the CG
  rig.v[index(CoreProperty::VelocitiesUAeroFps)] = 100.0;
  rig.settle();
  const double t = rig["propulsion/engine/thrust-lbs"];
  REQUIRE(t > 100.0);
  CHECK(rig.moment.y() == Approx(10.0 / 12.0 * t).epsilon(1e-9));
  const double n0 = rig.moment.z();
  CHECK(n0 == Approx(0.0).margin(1e-9));
  rig.v[index(CoreProperty::VelocitiesWAeroFps)] = 10.0;  // alpha = 5.7 deg
  rig.settle();
  // JSBSim's p-factor: the thrust acts p_factor * angle inches to the right (sense +1)
  const double shift_in = 12.0 * std::atan2(10.0, 100.0);
  CHECK(rig["propulsion/engine/thrust-lbs"] == Approx(t).epsilon(1e-9));
  CHECK(rig.moment.z() == Approx(-shift_in / 12.0 * t).epsilon(1e-9));
}

TEST_CASE("set-running properties start and stop engines as JSBSim's do", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  CHECK(rig["propulsion/set-running"] == -2.0);
  rig["propulsion/set-running"] = -1;  // all engines
  rig.step(1.0 / 120.0);
  CHECK(rig["propulsion/engine/running"] == 1.0);
  CHECK(rig["propulsion/set-running"] == -2.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] > 1900.0);
  rig["propulsion/engine/set-running"] = 0;
  rig.step(1.0 / 120.0);
  CHECK(rig["propulsion/engine/running"] == 0.0);
  CHECK(rig["propulsion/engine/magneto_cmd"] == 0.0);
  rig["propulsion/engine/set-running"] = 1;
  rig.step(1.0 / 120.0);
  CHECK(rig["propulsion/engine/running"] == 1.0);
  rig["propulsion/set-running"] = 3;  // no such engine: ignored
  rig.step(1.0 / 120.0);
  CHECK(rig["propulsion/set-running"] == -2.0);
  CHECK(rig["propulsion/engine/running"] == 1.0);
}

TEST_CASE("CT_MACH and CP_MACH scale the coefficients at the helical tip Mach number (1e-12)", "[fdm][propulsion]") {
  fdm::internal::PropellerSpec s;
  s.diameter_ft = 6.0;
  s.c_thrust.rows = {0.0, 2.0};
  s.c_thrust.data = {0.1, 0.1};
  s.c_power.rows = {0.0, 2.0};
  s.c_power.data = {0.05, 0.05};
  s.ct_mach.rows = {0.85, 1.05};
  s.ct_mach.data = {1.0, 0.5};
  s.cp_mach.rows = {0.85, 1.05};
  s.cp_mach.data = {1.0, 1.4};
  fdm::internal::derive_propeller_constants(s);
  // 3000 rpm, 200 ft/s: tip speed pi * 50 * 6 = 942.5 ft/s, helical 963.4 ft/s, Mach 0.8629 / ...
  const double a = 1000.0;
  const double tip = std::hypot(200.0, kPi * 50.0 * 6.0) / a;
  const auto o = fdm::internal::propeller_loads(s, kRhoSl, a, 200.0, 3000.0, 0.0);
  CHECK(o.tip_mach == Approx(tip).epsilon(1e-12));
  const double f = (tip - 0.85) / 0.2;
  CHECK(o.ct == Approx(0.1 * (1.0 - 0.5 * f)).epsilon(1e-12));
  CHECK(o.cp == Approx(0.05 * (1.0 + 0.4 * f)).epsilon(1e-12));
  CHECK(o.j == Approx(200.0 / (50.0 * 6.0)).epsilon(1e-12));
  CHECK(o.thrust_lbs == Approx(o.ct * kRhoSl * 2500.0 * 1296.0).epsilon(1e-12));
  CHECK(o.torque_lbsft * 2.0 * kPi * 50.0 == Approx(o.power_ftlbps).epsilon(1e-12));
}

TEST_CASE("a propeller <ixx> below 0.001 slug*ft2 is raised to 0.001 as JSBSim does, with a warning naming the file", "[fdm][propulsion]") {
  std::string warnings;
  fdm::set_log_sink([&](fdm::LogLevel, const std::string& m) { warnings += m + "\n"; });
  std::string light = flat_prop(0.1, 0.05, 0.0001);
  const auto doc = fdm::xml::load_string(light, "small_prop.xml");
  fdm::internal::PropellerSpec s;
  fdm::internal::load_propeller(doc.root(), s);
  fdm::set_log_sink({});
  CHECK(s.ixx_slugft2 == 0.001);
  CHECK_THAT(warnings, Catch::Contains("small_prop.xml:2") && Catch::Contains("0.001 slug*ft2 is used"));
  // at or above the minimum: kept, no warning
  warnings.clear();
  fdm::set_log_sink([&](fdm::LogLevel, const std::string& m) { warnings += m + "\n"; });
  const auto doc2 = fdm::xml::load_string(flat_prop(0.1, 0.05, 0.002), "prop.xml");
  fdm::internal::PropellerSpec s2;
  fdm::internal::load_propeller(doc2.root(), s2);
  fdm::set_log_sink({});
  CHECK(s2.ixx_slugft2 == 0.002);
  CHECK(warnings.empty());
}

TEST_CASE("a stopped engine's friction holds its propeller at rest in an airflow, as JSBSim 2020.3's (1e-12)", "[fdm][propulsion]") {
  // C_POWER falls below zero at high advance ratios: the airflow could drive the propeller there
  std::string prop = flat_prop(-0.05, 0.05);
  prop.replace(prop.find("    3.0 0.050000"), 16, "    3.0 -0.100000");
  Rig rig(prop);
  rig.v[index(CoreProperty::VelocitiesUAeroFps)] = 150.0;
  rig["fcs/throttle-pos-norm"] = 0.0;
  REQUIRE(rig["propulsion/engine/running"] == 0.0);
  REQUIRE(rig["propulsion/engine/propeller-rpm"] == 0.0);
  fdm::internal::PropellerSpec s;
  s.diameter_ft = 6.0;
  s.c_thrust.rows = {0.0};
  s.c_thrust.data = {0.0};
  s.c_power.rows = {0.0};
  s.c_power.data = {-0.1};
  fdm::internal::derive_propeller_constants(s);
  // at rest the loads vanish with n (JSBSim's, at 0.01 rev/s, are below 1e-4 ft*lbf/s) and the
  // advance ratio is V / D, as JSBSim publishes it
  const auto still = fdm::internal::propeller_loads(s, kRhoSl, 1116.0, 150.0, 0.0, 0.0);
  CHECK(still.power_ftlbps == 0.0);
  CHECK(still.torque_lbsft == 0.0);
  CHECK(still.j == Approx(150.0 / 6.0).epsilon(1e-12));
  // the stopped engine's torque at rest: its static friction power (2 hp) over 1 rad/s
  fdm::internal::PistonSpec ps;
  fdm::internal::load_piston(fdm::xml::load_string(kEngine, "e.xml").root(), ps);
  const fdm::internal::AirState air;
  const auto q0 = fdm::internal::piston_torque(ps, air, 29.92, 0.0, 1.0, 0, false, false);
  CHECK(q0.q_brake_lbsft == Approx(-ps.static_friction_hp * 550.0).epsilon(1e-12));
  // at 10 rpm (1.047 rad/s): friction and pumping power over omega, nothing faded
  const auto q10 = fdm::internal::piston_torque(ps, air, 29.92, 10.0, 1.0, 0, false, false);
  CHECK(q10.q_brake_lbsft == Approx(q10.power_hp * 550.0 / (10.0 * 2.0 * kPi / 60.0)).epsilon(1e-12));
  // so it stays at rest in the 150 ft/s airflow
  rig.step(1.0);
  CHECK(rig["propulsion/engine/propeller-rpm"] == 0.0);
  CHECK(rig["propulsion/engine/running"] == 0.0);  // no spark
}

TEST_CASE("sparkfaildrop is the fraction of power lost on one magneto, none without the element (1e-12)", "[fdm][propulsion]") {
  fdm::internal::PistonSpec with, without;
  fdm::internal::load_piston(fdm::xml::load_string(kEngine, "e.xml").root(), with);
  std::string text = kEngine;
  const std::string drop = "  <sparkfaildrop> 0.1 </sparkfaildrop>\n";
  text.erase(text.find(drop), drop.size());
  fdm::internal::load_piston(fdm::xml::load_string(text, "e.xml").root(), without);
  CHECK(with.spark_fail_factor == Approx(0.9).epsilon(1e-12));
  CHECK(without.spark_fail_factor == 1.0);
  fdm::internal::AirState air;
  const auto both = fdm::internal::piston_torque(with, air, 28.0, 2500.0, 1.0, 3, true, false);
  const auto one = fdm::internal::piston_torque(with, air, 28.0, 2500.0, 1.0, 1, true, false);
  // the combustion power (indicated + friction) drops by 10 %, the losses stay
  CHECK(one.indicated_hp + 2.0 == Approx(0.9 * (both.indicated_hp + 2.0)).epsilon(1e-12));
  CHECK(both.power_hp - one.power_hp == Approx(0.1 * (both.indicated_hp + 2.0)).epsilon(1e-12));
}

TEST_CASE("a supercharger multiplies the manifold pressure in proportion to rpm up to its rated boost (1e-9)", "[fdm][propulsion]") {
  std::string text = kEngine;
  text.insert(text.find("</piston_engine>"), R"(  <numboostspeeds> 1 </numboostspeeds>
  <ratedboost1 unit="PSI"> 5 </ratedboost1>
  <ratedpower1 unit="HP"> 120 </ratedpower1>
  <ratedrpm1> 2500 </ratedrpm1>
  <ratedaltitude1 unit="FT"> 10000 </ratedaltitude1>
)");
  fdm::internal::PistonSpec s;
  fdm::internal::load_piston(fdm::xml::load_string(text, "boosted.xml").root(), s);
  REQUIRE(s.boost_speeds == 1);
  // rated MAP 101320.73 + 5 * 6895 = 135795.73 Pa; the blower ratio makes it from the standard
  // pressure at 10000 ft (69681.7 Pa): 1.9488
  CHECK(s.rated_map_pa[0] == Approx(135795.73).epsilon(1e-12));
  CHECK(s.boost_multiplier[0] == Approx(135795.73 / 69681.7).epsilon(1e-4));
  const double m = s.boost_multiplier[0];
  // half the rated rpm: half the extra ratio; at sea level the regulator caps it
  CHECK(fdm::internal::piston_boosted_map_pa(s, 50000.0, 1250.0, 0, 1.0) == Approx(50000.0 * (1.0 + 0.5 * (m - 1.0))).epsilon(1e-9));
  CHECK(fdm::internal::piston_boosted_map_pa(s, 95000.0, 2500.0, 0, 1.0) == Approx(135795.73).epsilon(1e-9));
  // the power includes the higher manifold pressure: more air, more fuel
  fdm::internal::AirState air;
  const double map = fdm::internal::piston_boosted_map_pa(s, 90000.0, 2500.0, 0, 1.0);
  const auto boosted = fdm::internal::piston_torque_at_mixture(s, air, map, 90000.0, 2500.0, 1.3, 1.0, 3, true, false);
  const auto plain = fdm::internal::piston_torque_at_mixture(s, air, 90000.0, 90000.0, 2500.0, 1.3, 1.0, 3, true, false);
  CHECK(boosted.fuel_pph == Approx(plain.fuel_pph * map / 90000.0 * 1.0).epsilon(0.05));
  CHECK(boosted.power_hp > plain.power_hp + 10.0);

  SECTION("a boost speed without its rated power is dropped with a warning, as JSBSim drops it") {
    std::string bad = text;
    const std::string rp = "  <ratedpower1 unit=\"HP\"> 120 </ratedpower1>\n";
    bad.erase(bad.find(rp), rp.size());
    std::string warnings;
    fdm::set_log_sink([&](fdm::LogLevel, const std::string& msg) { warnings += msg; });
    fdm::internal::PistonSpec b;
    fdm::internal::load_piston(fdm::xml::load_string(bad, "boosted.xml").root(), b);
    fdm::set_log_sink({});
    CHECK(b.boost_speeds == 0);
    CHECK_THAT(warnings, Catch::Contains("boosted.xml") && Catch::Contains("ratedpower1"));
  }
}

TEST_CASE("engine files are found in the aircraft folder, Engines/, engine/, then the root's engine/", "[fdm][propulsion]") {
  const test_paths::ScratchDir dir{"avsim_prop"};
  const fs::path ac = dir.path / "aircraft" / "uav";
  const fs::path root = dir.path;
  const auto doc = fdm::xml::load_string("<propulsion>\n  <engine file=\"e\"/>\n</propulsion>", (ac / "uav.xml").string());
  const fdm::xml::Element where = doc.root().child("engine");
  write(root / "engine" / "e.xml", "<x/>");
  CHECK(fdm::internal::resolve_engine_file(ac, root, "e", where) == root / "engine" / "e.xml");
  write(ac / "engine" / "e.xml", "<x/>");
  CHECK(fdm::internal::resolve_engine_file(ac, root, "e", where) == ac / "engine" / "e.xml");
  write(ac / "Engines" / "e.xml", "<x/>");
  CHECK(fdm::internal::resolve_engine_file(ac, root, "e", where) == ac / "Engines" / "e.xml");
  write(ac / "e.xml", "<x/>");
  CHECK(fdm::internal::resolve_engine_file(ac, root, "e", where) == ac / "e.xml");
  CHECK(fdm::internal::resolve_engine_file(ac, root, "e.xml", where) == ac / "e.xml");
}

TEST_CASE("a missing engine or thruster file is an XmlError naming the including file and line", "[fdm][propulsion]") {
  const test_paths::ScratchDir dir{"avsim_prop"};
  const fs::path ac = dir.path / "aircraft" / "uav";
  write(ac / "Engines" / "test100.xml", kEngine);
  const std::string file = (ac / "uav.xml").string();
  fdm::PropertyCatalog catalog;
  Propulsion p;
  SECTION("engine") {
    const auto doc = fdm::xml::load_string(propulsion_xml("nosuch", "flat"), file);
    REQUIRE_THROWS_WITH(p.load(doc.root(), ac, dir.path, catalog),
                        Catch::StartsWith(file + ":2: <engine file=\"nosuch\">: file not found") &&
                            Catch::Contains((dir.path / "engine" / "nosuch.xml").string()));
  }
  SECTION("thruster") {
    const auto doc = fdm::xml::load_string(propulsion_xml("test100", "noprop"), file);
    REQUIRE_THROWS_WITH(p.load(doc.root(), ac, dir.path, catalog),
                        Catch::StartsWith(file + ":6: <thruster file=\"noprop\">: file not found"));
  }
  SECTION("a feed that names no tank") {
    std::string text = propulsion_xml("test100", "flat");
    text.replace(text.find("<feed> 1 </feed>"), 16, "<feed> 7 </feed>");
    write(ac / "Engines" / "flat.xml", flat_prop(0.1, 0.05));
    const auto doc = fdm::xml::load_string(text, file);
    REQUIRE_THROWS_WITH(p.load(doc.root(), ac, dir.path, catalog),
                        Catch::StartsWith(file + ":5: <feed> 7 is not a tank index"));
  }
  SECTION("an unknown engine type") {
    write(ac / "Engines" / "jet.xml", "<jet_engine name=\"j\">\n</jet_engine>");
    const auto doc = fdm::xml::load_string(propulsion_xml("jet", "flat"), file);
    REQUIRE_THROWS_WITH(p.load(doc.root(), ac, dir.path, catalog),
                        Catch::Contains("jet.xml:1: expected <piston_engine>") && Catch::Contains("found <jet_engine>"));
  }
  SECTION("a turbine on a propeller") {
    write(ac / "Engines" / "jet.xml", R"(<turbine_engine name="j">
  <function name="IdleThrust"> <value> 0.05 </value> </function>
  <function name="MilThrust"> <value> 0.8 </value> </function>
</turbine_engine>)");
    write(ac / "Engines" / "flat.xml", flat_prop(0.1, 0.05));
    const auto doc = fdm::xml::load_string(propulsion_xml("jet", "flat"), file);
    REQUIRE_THROWS_WITH(p.load(doc.root(), ac, dir.path, catalog),
                        Catch::Contains("flat.xml") && Catch::Contains("a <turbine_engine> drives a <direct> thruster"));
  }
}

// ---------------------------------------------------------------------------------------------
// The shaft integration: one full engine + propeller evaluation per step, a lagged Jacobian.

namespace {

// One time step of dt; with fresh_jacobian the lagged Jacobian is declared stale first, so that
// it is recomputed at this step from a second balance, as the former scheme did every step.
void shaft_step(Rig& rig, double dt, bool fresh_jacobian = false) {
  if (fresh_jacobian) rig["propulsion/engine/internal/shaft-k-age"] = 1e9;
  StepContext ctx{rig.v.data(), dt};
  rig.propulsion.run(ctx, rig.force, rig.moment);
}

double shaft_evaluations(Rig& rig) { return rig["propulsion/engine/internal/shaft-evaluations"]; }

}  // namespace

TEST_CASE("after a throttle step the rpm follows the three-evaluation scheme's to 0.01 %, and a 16x finer step's as closely as that scheme (0.5 %)", "[fdm][propulsion]") {
  // The former scheme evaluated the balance at rpm and rpm + drpm (a fresh Jacobian every step),
  // advanced the shaft, then evaluated again at the new rpm. Its rpm after step n is the shaft
  // state this scheme reaches at step n with a fresh Jacobian (internal/rpm-next): the rpm
  // sequence is the same, only the loads are now published with the rpm at the step's start.
  const double dt = 1.0 / 120.0;
  auto make = [] {
    auto r = std::make_unique<Rig>(flat_prop(0.1, 0.05));
    r->propulsion.set_running(r->v.data(), -1, true);
    (*r)["fcs/throttle-pos-norm"] = 0.5;
    r->settle();
    (*r)["fcs/throttle-pos-norm"] = 1.0;
    return r;
  };
  auto lagged = make(), fresh = make(), fine = make();
  const double rpm0 = (*lagged)["propulsion/engine/propeller-rpm"];
  const double e0 = shaft_evaluations(*lagged);
  double worst_fresh = 0.0, worst_fine = 0.0, worst_fresh_fine = 0.0, rpm_end = 0.0;
  for (int n = 1; n <= 360; ++n) {
    shaft_step(*lagged, dt);
    shaft_step(*fresh, dt, true);
    for (int m = 0; m < 16; ++m) shaft_step(*fine, dt / 16.0);
    const double r = (*lagged)["propulsion/engine/internal/rpm-next"];  // the rpm at t = n dt
    worst_fresh = std::max(worst_fresh, std::abs(r / (*fresh)["propulsion/engine/internal/rpm-next"] - 1.0));
    worst_fine = std::max(worst_fine, std::abs(r / (*fine)["propulsion/engine/internal/rpm-next"] - 1.0));
    worst_fresh_fine = std::max(worst_fresh_fine, std::abs((*fresh)["propulsion/engine/internal/rpm-next"] /
                                                           (*fine)["propulsion/engine/internal/rpm-next"] - 1.0));
    rpm_end = r;
  }
  INFO("rpm " << rpm0 << " -> " << rpm_end << " in 3 s; largest relative difference from the fresh-Jacobian "
       "scheme " << worst_fresh << ", from dt/16 " << worst_fine << " (the fresh-Jacobian scheme's from dt/16 "
       << worst_fresh_fine << ")");
  CHECK(rpm_end > rpm0 + 300.0);  // a real transient: about 1660 -> 1960 rpm
  CHECK(worst_fresh < 1e-4);
  // the step's own (first-order) error, about 0.46 % at its largest in this transient, is the
  // former scheme's: the lagged Jacobian adds less than 1e-4 to it
  CHECK(worst_fine < 5e-3);
  CHECK(worst_fine < worst_fresh_fine + 1e-4);
  // the lagged scheme recomputed k when the manifold pressure and rpm moved, not every step
  const double per_step = (shaft_evaluations(*lagged) - e0) / 360.0;
  INFO("full + Jacobian evaluations per step over the transient: " << per_step);
  CHECK(per_step < 1.5);
  CHECK(per_step > 1.0);
}

TEST_CASE("a stiff propeller of 0.001 slug*ft2 follows throttle steps monotonically (1e-6)", "[fdm][propulsion]") {
  // The test engine on the 6 ft flat propeller with JSBSim's minimum inertia: dt |k| / I is
  // about 13 at 120 Hz, where explicit Euler (stable below 2) would diverge.
  const double dt = 1.0 / 120.0;
  const double ixx = 0.001;
  auto steady_rpm = [&](double throttle) {
    Rig r(flat_prop(0.1, 0.05, ixx));
    r.propulsion.set_running(r.v.data(), -1, true);
    r["fcs/throttle-pos-norm"] = throttle;
    r.v[index(CoreProperty::VelocitiesUAeroFps)] = 60.0;
    r.settle();
    return r["propulsion/engine/propeller-rpm"];
  };
  Rig rig(flat_prop(0.1, 0.05, ixx));
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.v[index(CoreProperty::VelocitiesUAeroFps)] = 60.0;
  for (const auto& [from, to] : {std::pair{0.4, 1.0}, std::pair{1.0, 0.3}}) {
    CAPTURE(from, to);
    rig["fcs/throttle-pos-norm"] = from;
    rig.settle();
    const double start = rig["propulsion/engine/propeller-rpm"];
    const double target = steady_rpm(to);  // the balance found by bisection (to 1e-6)
    REQUIRE(std::abs(target - start) > 0.3 * start);
    rig["fcs/throttle-pos-norm"] = to;
    const double sign = target > start ? 1.0 : -1.0;
    double prev = start, worst_reversal = 0.0, worst_overshoot = 0.0, stiffness = 0.0;
    for (int n = 0; n < 600; ++n) {
      shaft_step(rig, dt);
      const double r = rig["propulsion/engine/propeller-rpm"];
      worst_reversal = std::max(worst_reversal, -sign * (r - prev) / start);
      worst_overshoot = std::max(worst_overshoot, sign * (r - target) / target);
      stiffness = std::max(stiffness, -dt * rig["propulsion/engine/internal/shaft-k"] / ixx);
      prev = r;
    }
    INFO("rpm " << start << " -> " << prev << " (steady " << target << "), dt |k| / I up to "
         << stiffness << ", largest reversal " << worst_reversal << ", overshoot " << worst_overshoot);
    CHECK(stiffness > 2.0);
    CHECK(worst_reversal < 1e-6);
    CHECK(worst_overshoot < 1e-6);
    CHECK(prev == Approx(target).epsilon(1e-5));
  }
}

TEST_CASE("one full shaft evaluation per step in steady running, 1.1 with the Jacobian refreshed every 10 steps", "[fdm][propulsion]") {
  Rig rig(flat_prop(0.1, 0.05));
  rig.propulsion.set_running(rig.v.data(), -1, true);
  rig.v[index(CoreProperty::VelocitiesUAeroFps)] = 100.0;
  rig.settle();
  rig.step(1.0);
  const double e0 = shaft_evaluations(rig);
  rig.step(10.0);  // 1200 steps at a fixed condition
  // each step: 1 full balance; every 10th step 1 more (torque only) for the Jacobian
  CHECK((shaft_evaluations(rig) - e0) / 1200.0 == Approx(1.1).margin(1e-12));

  SECTION("a discrete change (one magneto) recomputes the Jacobian at once") {
    rig.step(1.0 / 120.0 * 5);  // mid-way between two periodic refreshes
    const double e1 = shaft_evaluations(rig);
    const double age = rig["propulsion/engine/internal/shaft-k-age"];
    REQUIRE(age > 1.0);
    rig["propulsion/engine/magneto_cmd"] = 1;
    rig.step(1.0 / 120.0);
    CHECK(shaft_evaluations(rig) - e1 == 2.0);
    CHECK(rig["propulsion/engine/internal/shaft-k-age"] == 1.0);
  }
  SECTION("the published thrust and rpm belong together: the thrust is CT rho n^2 D^4 at the published rpm (1e-12)") {
    rig["fcs/throttle-pos-norm"] = 0.6;
    for (int k = 0; k < 30; ++k) {
      rig.step(1.0 / 120.0);
      const double n = rig["propulsion/engine/propeller-rpm"] / 60.0;
      const double rho = rig.v[index(CoreProperty::AtmosphereRhoSlugsFt3)];
      CHECK(rig["propulsion/engine/thrust-lbs"] == Approx(0.1 * rho * n * n * 1296.0).epsilon(1e-12));
      CHECK(rig["propulsion/engine/advance-ratio"] == Approx(100.0 / (n * 6.0)).epsilon(1e-12));
      CHECK(rig["propulsion/engine/engine-rpm"] == rig["propulsion/engine/propeller-rpm"]);
    }
    // while the rpm falls, the next step's rpm is below the published one
    CHECK(rig["propulsion/engine/internal/rpm-next"] < rig["propulsion/engine/propeller-rpm"] - 1.0);
  }
  SECTION("a written propeller-rpm is the next step's rpm") {
    rig["propulsion/engine/propeller-rpm"] = 1500.0;
    rig.step(1.0 / 120.0);
    CHECK(rig["propulsion/engine/propeller-rpm"] == 1500.0);
    CHECK(rig["propulsion/engine/internal/rpm-next"] > 1500.0);  // accelerating back
  }
}

TEST_CASE("a copy of the property values steps exactly as the original (lagged state in the values)", "[fdm][propulsion]") {
  Rig a(flat_prop(0.1, 0.05));
  a.propulsion.set_running(a.v.data(), -1, true);
  a["fcs/throttle-pos-norm"] = 0.7;
  a.settle();
  a["fcs/throttle-pos-norm"] = 1.0;
  a.step(0.3 + 1.0 / 120.0 * 3);  // mid-transient, between two Jacobian refreshes
  Rig b(flat_prop(0.1, 0.05));
  REQUIRE(b.v.size() == a.v.size());
  b.v = a.v;
  for (int k = 0; k < 240; ++k) {
    a.step(1.0 / 120.0);
    b.step(1.0 / 120.0);
  }
  CHECK(a.v == b.v);
  // and a settle (trim, reset) restarts the shaft from the balance with a new Jacobian
  a.settle();
  CHECK(a["propulsion/engine/internal/rpm-next"] == a["propulsion/engine/propeller-rpm"]);
  const double e0 = shaft_evaluations(a);
  a.step(1.0 / 120.0);
  CHECK(shaft_evaluations(a) - e0 == 2.0);
}

TEST_CASE("table lookups from a row hint give exactly the lookups without one (bit for bit)", "[fdm][propulsion]") {
  // The default mixture curve (15 uneven rows, copied into the engine at load) and a 2-D table
  // with uneven rows; points inside, outside, on breakpoints and NaN; hints right, wrong,
  // fractional, out of range (infinite and beyond 2^63 too) and NaN.
  fdm::internal::PistonSpec s;
  fdm::internal::load_piston(fdm::xml::load_string(kEngine, "e.xml").root(), s);
  REQUIRE(s.mixture_efficiency.rows.size() == 15);
  fdm::internal::LookupTable two;
  two.rows = {-0.2, 0.0, 0.05, 0.4, 0.41, 1.3};
  two.cols = {10.0, 20.0, 35.0};
  for (std::size_t k = 0; k < two.rows.size() * two.cols.size(); ++k) two.data.push_back(std::sin(1.7 * k));
  std::mt19937 rng(12345);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int hinted = 0, checked = 0;
  for (const fdm::internal::LookupTable* t : {&s.mixture_efficiency, &two}) {
    const std::vector<double>& r = t->rows;
    const double lo = r.front() - 0.1 * (r.back() - r.front()), hi = r.back() + 0.1 * (r.back() - r.front());
    std::uniform_real_distribution<double> x(lo, hi), h(-2.0, r.size() + 2.0), c(5.0, 40.0);
    double hint = 0.0;
    for (int n = 0; n < 20000; ++n) {
      double xr = n % 97 == 0 ? nan : n % 13 == 0 ? r[n % r.size()] : x(rng);
      if (n % 2 == 1) xr = t->rows[static_cast<std::size_t>(std::max(0.0, std::min(hint, r.size() - 2.0)))] + 1e-9;
      if (n % 5 == 0) hint = h(rng);
      if (n % 211 == 0) hint = nan;
      if (n % 307 == 0) hint = n % 2 == 0 ? std::numeric_limits<double>::infinity() : 1e19;  // beyond 2^63 too
      if (n % 401 == 0) hint = -std::numeric_limits<double>::infinity();
      const double before = hint;
      const double xc = c(rng);
      const auto b0 = t->bracket(xr, xc);
      const auto b1 = t->bracket_from(xr, xc, hint);
      hinted += hint == before;  // kept: found from the hint (or the search gave the same row)
      CHECK((b0.i == b1.i && b0.i1 == b1.i1 && b0.j == b1.j && b0.j1 == b1.j1 && b0.fr == b1.fr && b0.fc == b1.fc));
      if (!t->two_d()) {
        double h2 = before;
        const double v0 = t->lookup(xr), v1 = t->lookup_from(xr, h2);
        CHECK(std::memcmp(&v0, &v1, sizeof v0) == 0);
      }
      ++checked;
    }
  }
  INFO(hinted << " of " << checked << " found from the hint");
  CHECK(hinted > checked / 4);  // the hint is used, not only the search
}

TEST_CASE("engine[i]/set-running acts when written: controls written after it are kept, and the "
          "propeller starts at no less than twice the idle rpm",
          "[fdm][propulsion]") {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  m.set_engine_running(0, false);
  m.set_property("fcs/throttle-cmd-norm", 0.0);
  m.step(120);
  REQUIRE(m.property("propulsion/engine/running") == 0.0);
  m.set_property("propulsion/engine/set-running", 1.0);
  // Before any step: running, its propeller at least 2 * idle (2000 rpm) / gear ratio 2.62.
  CHECK(m.property("propulsion/engine/running") == 1.0);
  const double start_rpm = 2.0 * 2000.0 / 2.62;
  CHECK(m.property("propulsion/engine/propeller-rpm") >= start_rpm - 1e-9);
  // A mixture written after it (in the same script event, say) is not overwritten by the start.
  m.set_property("fcs/mixture-cmd-norm", 0.7);
  m.step();
  CHECK(m.property("fcs/mixture-cmd-norm") == 0.7);
  CHECK(m.property("propulsion/engine/running") == 1.0);
  m.step(240);
  CHECK(m.property("propulsion/engine/running") == 1.0);  // it did not stop below idle
}
