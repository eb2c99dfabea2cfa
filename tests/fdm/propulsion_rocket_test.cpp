// Rocket engines (<rocket_engine> with a <nozzle>) and tanks' unusable volume, against numbers
// worked by hand from JSBSim 2020.3's equations (libfdm/src/propulsion/rocket.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"
#include "propulsion/propulsion.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace fs = std::filesystem;
using fdm::CoreProperty;
using fdm::index;

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kNozzle = R"(<nozzle name="n"> <area unit="FT2"> 0.1 </area> </nozzle>)";
const char* kSolid = R"(<rocket_engine name="s">
  <isp> 250 </isp>
  <thrust_table name="t" type="internal"><tableData>
      0.0 1000.0
    100.0 1000.0
  </tableData></thrust_table>
</rocket_engine>)";
const char* kSolidBuildup = R"(<rocket_engine name="sb">
  <isp> 250 </isp> <builduptime> 0.4 </builduptime>
  <thrust_table name="t" type="internal"><tableData>
      0.0 1000.0
    100.0 1000.0
  </tableData></thrust_table>
</rocket_engine>)";
const char* kLiquid = R"(<rocket_engine name="l">
  <isp> 300 </isp> <minthrottle> 0.5 </minthrottle>
  <propflowmax unit="LBS/SEC"> 3.0 </propflowmax> <mixtureratio> 2.0 </mixtureratio>
</rocket_engine>)";

const char* kLiquidSeaLevelFlows = R"(<rocket_engine name="ls">
  <isp> 300 </isp>
  <slfuelflowmax unit="LBS/SEC"> 1.0 </slfuelflowmax> <sloxiflowmax unit="LBS/SEC"> 2.0 </sloxiflowmax>
</rocket_engine>)";

std::string rocket_propulsion(const char* engine, bool oxidizer, const std::string& fuel_extra = "") {
  std::string s = "<propulsion>\n  <engine file=\"";
  s += engine;
  s += "\">\n    <feed> 0 </feed>\n";
  if (oxidizer) s += "    <feed> 1 </feed>\n";
  s += "    <thruster file=\"n\"> <location unit=\"IN\"> <x> 100 </x> <y> 0 </y> <z> 10 </z> </location> </thruster>\n"
       "  </engine>\n"
       "  <tank type=\"FUEL\"> <location unit=\"IN\"> <x> 40 </x> <y> 0 </y> <z> 0 </z> </location>"
       " <capacity unit=\"LBS\"> 30 </capacity> <contents unit=\"LBS\"> 30 </contents>" + fuel_extra + " </tank>\n";
  if (oxidizer) {
    s += "  <tank type=\"OXIDIZER\"> <location unit=\"IN\"> <x> 60 </x> <y> 0 </y> <z> 0 </z> </location>"
         " <capacity unit=\"LBS\"> 40 </capacity> <contents unit=\"LBS\"> 20 </contents> </tank>\n";
  }
  return s + "</propulsion>";
}

struct Rocket {
  test_paths::ScratchDir dir{"avsim_rocket"};
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  explicit Rocket(const std::string& xml) {
    dir.write(fs::path("aircraft") / "Engines" / "n.xml", kNozzle);
    dir.write(fs::path("aircraft") / "Engines" / "s.xml", kSolid);
    dir.write(fs::path("aircraft") / "Engines" / "sb.xml", kSolidBuildup);
    dir.write(fs::path("aircraft") / "Engines" / "l.xml", kLiquid);
    dir.write(fs::path("aircraft") / "Engines" / "ls.xml", kLiquidSeaLevelFlows);
    const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2000.0;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.0;
    v[index(CoreProperty::InertiaCgXIn)] = 38.0;
    v[index(CoreProperty::InertiaCgZIn)] = 2.0;
  }
  double& operator[](const std::string& name) {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  }
  void step(double dt = 0.1) {
    fdm::internal::StepContext ctx{v.data(), dt};
    propulsion.run(ctx, force, moment);
  }
};

}  // namespace

TEST_CASE("a solid motor ignites at throttle 1, burns its thrust table and cannot be stopped (1e-12)",
          "[fdm][propulsion][rocket]") {
  Rocket r(rocket_propulsion("s", false));
  r["fcs/throttle-pos-norm"] = 0.5;  // not ignited below exactly 1
  r.step();
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == 0.0);
  CHECK(r["propulsion/tank/contents-lbs"] == 30.0);
  r["fcs/throttle-pos-norm"] = 1.0;
  r.step();
  // table(0 lbs burnt) = 1000 lbs in vacuum; the nozzle loses p * area = 2000 * 0.1 = 200 lbs
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(1000.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(800.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/total-impulse"] == Approx(80.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/total-vac-impulse"] == Approx(100.0).epsilon(1e-12));
  // fuel flow = vacuum thrust / Isp = 4 lbs/s: 0.4 lbs in 0.1 s
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(4.0).epsilon(1e-12));
  CHECK(r["propulsion/tank/contents-lbs"] == Approx(29.6).epsilon(1e-12));
  // the force along the body x axis at the nozzle (x 100 in, z 10 in) about the CG (38, 0, 2 in):
  // arm (-62/12, 0, -8/12) ft x (800, 0, 0) lbs = (0, -533.33, 0) lbf*ft
  CHECK(r.force.x() == Approx(800.0).epsilon(1e-12));
  CHECK(r.moment.y() == Approx(-8.0 / 12.0 * 800.0).epsilon(1e-12));
  CHECK(std::fabs(r.moment.x()) + std::fabs(r.moment.z()) < 1e-9);
  // the throttle no longer matters once it burns
  r["fcs/throttle-pos-norm"] = 0.0;
  r.step();
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(800.0).epsilon(1e-12));
  CHECK(r["propulsion/tank/contents-lbs"] == Approx(29.2).epsilon(1e-12));
  CHECK(r["propulsion/engine/total-impulse"] == Approx(160.0).epsilon(1e-12));
}

TEST_CASE("a solid motor's thrust builds up as sin(pi/2 t / builduptime) (1e-12)", "[fdm][propulsion][rocket]") {
  Rocket r(rocket_propulsion("sb", false));
  r["fcs/throttle-pos-norm"] = 1.0;
  r.step();  // burn time 0: sin(0)
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == 0.0);
  r.step();  // burn time 0.1 s of 0.4
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(1000.0 * std::sin(kPi / 8.0)).epsilon(1e-12));
  r.step();
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(1000.0 * std::sin(kPi / 4.0)).epsilon(1e-12));
}

TEST_CASE("a liquid rocket burns fuel and oxidizer at its mixture ratio, flames out below minthrottle "
          "and starves without oxidizer (1e-12)",
          "[fdm][propulsion][rocket]") {
  Rocket r(rocket_propulsion("l", true));
  r["fcs/throttle-pos-norm"] = 1.0;
  r.step();
  // the first step's thrust comes from the previous step's propellant: none
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == 0.0);
  // 3 lbs/s at mixture ratio 2: fuel 1 lbs/s, oxidizer 2 lbs/s
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(1.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/oxi-flow-rate-pps"] == Approx(2.0).epsilon(1e-12));
  CHECK(r["propulsion/tank/contents-lbs"] == Approx(29.9).epsilon(1e-12));
  CHECK(r["propulsion/tank[1]/contents-lbs"] == Approx(19.8).epsilon(1e-12));
  r.step();
  // Isp 300 s * 3 lbs/s = 900 lbs in vacuum, 700 out of the nozzle
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(900.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(700.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/isp"] == 300.0);
  CHECK(r["propulsion/engine/mixture-ratio"] == 2.0);
  // 60 % throttle: 1.8 lbs/s from the next step on, 540 lbs the step after
  r["fcs/throttle-pos-norm"] = 0.6;
  r.step();
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(900.0).epsilon(1e-12));
  r.step();
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(540.0).epsilon(1e-12));
  // below minthrottle (0.5): flame-out, nothing burnt
  r["fcs/throttle-pos-norm"] = 0.4;
  const double fuel = r["propulsion/tank/contents-lbs"];
  r.step();
  CHECK(r["propulsion/engine/thrust-lbs"] == 0.0);
  r.step();
  CHECK(r["propulsion/tank/contents-lbs"] == fuel);  // a flamed-out engine draws nothing
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == 0.0);
  // no oxidizer: starved, no thrust
  r["fcs/throttle-pos-norm"] = 1.0;
  r["propulsion/tank[1]/contents-lbs"] = 0.0;
  r.step();
  r.step();
  CHECK(r["propulsion/engine/starved"] == 1.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == 0.0);
}

TEST_CASE("a tank's unusable volume (element and property, gal times density) is left in it and "
          "starves the engine (1e-9)",
          "[fdm][propulsion][rocket][tank]") {
  // 30 lbs at 6 lbs/gal with 1 gal (6 lbs) unusable: 24 lbs for the 1 lbs/s of fuel
  Rocket r(rocket_propulsion("l", true, " <density unit=\"LBS/GAL\"> 6.0 </density> <unusable-volume unit=\"GAL\"> 1.0 </unusable-volume>"));
  CHECK(r["propulsion/tank/unusable-volume-gal"] == 1.0);
  r["propulsion/tank[1]/contents-lbs"] = 40.0;
  r["fcs/throttle-pos-norm"] = 1.0;
  for (int k = 0; k < 245; ++k) {
    r["propulsion/tank[1]/contents-lbs"] = 40.0;  // oxidizer enough
    r.step();
  }
  CHECK(r["propulsion/tank/contents-lbs"] == Approx(6.0).margin(1e-9));
  CHECK(r["propulsion/engine/starved"] == 1.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == 0.0);
  // more fuel, but the script raises the unusable volume to 2 gal (12 lbs): 0.5 lbs usable
  r["propulsion/tank/contents-lbs"] = 12.5;
  r["propulsion/tank/unusable-volume-gal"] = 2.0;
  r.step();
  CHECK(r["propulsion/engine/starved"] == 0.0);
  for (int k = 0; k < 10; ++k) {
    r["propulsion/tank[1]/contents-lbs"] = 40.0;
    r.step();
  }
  CHECK(r["propulsion/tank/contents-lbs"] == Approx(12.0).margin(1e-9));
  CHECK(r["propulsion/engine/starved"] == 1.0);
}

TEST_CASE("bad rocket, nozzle and tank files are refused naming the element", "[fdm][propulsion][rocket]") {
  const auto load = [](const char* engine_text, const char* nozzle_text, const std::string& tank_extra) {
    Rocket r(rocket_propulsion("s", false));  // a good set first (writes the files)
    r.dir.write(fs::path("aircraft") / "Engines" / "x.xml", engine_text);
    r.dir.write(fs::path("aircraft") / "Engines" / "n.xml", nozzle_text);
    std::string xml = rocket_propulsion("x", false, tank_extra);
    const auto doc = fdm::xml::load_string(xml, (r.dir.path / "aircraft" / "a.xml").string());
    fdm::PropertyCatalog c;
    fdm::internal::Propulsion p;
    p.load(doc.root(), r.dir.path / "aircraft", r.dir.path, c);
  };
  CHECK_THROWS_WITH(load("<rocket_engine name=\"x\"> <propflowmax> 1 </propflowmax> </rocket_engine>", kNozzle, ""),
                    Catch::Contains("isp"));
  CHECK_THROWS_WITH(load(kSolid, "<nozzle name=\"n\"> <pe> 1 </pe> </nozzle>", ""), Catch::Contains("area"));
  CHECK_THROWS_WITH(load(kSolid, kNozzle, " <unusable-volume unit=\"GAL\"> 10 </unusable-volume>"),
                    Catch::Contains("unusable"));
  CHECK_THROWS_WITH(load(kSolid, kNozzle, " <radius unit=\"IN\"> 1 </radius> <grain_config type=\"CYLINDRICAL\">"
                                          " <length unit=\"IN\"> 10 </length> <bore_diameter unit=\"IN\"> 3 </bore_diameter>"
                                          " </grain_config>"),
                    Catch::Contains("bore"));
}

TEST_CASE("refuelling, fuel dumping and an external flow follow JSBSim's tanks (1e-12)", "[fdm][propulsion][tank]") {
  test_paths::ScratchDir dir{"avsim_tanks"};
  const std::string xml = R"(<propulsion>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <capacity unit="LBS"> 30 </capacity> <contents unit="LBS"> 30 </contents>
    <standpipe unit="LBS"> 5 </standpipe> </tank>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <capacity unit="LBS"> 40 </capacity> <contents unit="LBS"> 20 </contents>
    <standpipe unit="LBS"> 19.5 </standpipe> <density unit="LBS/GAL"> 6 </density>
    <unusable-volume unit="GAL"> 2 </unusable-volume> </tank>
  <dump-rate unit="LBS/MIN"> 600 </dump-rate>
</propulsion>)";
  const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
  std::vector<double> v = catalog.make_values();
  const auto at = [&](const char* name) -> double& { return v[static_cast<std::size_t>(catalog.find(name))]; };
  Eigen::Vector3d f, m;
  const auto step = [&] {
    fdm::internal::StepContext ctx{v.data(), 0.1};
    propulsion.run(ctx, f, m);
  };
  // refuel at the default 6000 lbs/min: 10 lbs in 0.1 s, all into the one tank not full
  at("propulsion/refuel") = 1.0;
  step();
  CHECK(at("propulsion/tank/contents-lbs") == 30.0);
  CHECK(at("propulsion/tank[1]/contents-lbs") == Approx(30.0).epsilon(1e-12));
  at("propulsion/refuel") = 0.0;
  // dump at 600 lbs/min: 1 lbs in 0.1 s shared by the two tanks above their standpipes
  at("propulsion/fuel_dump") = 1.0;
  step();
  CHECK(at("propulsion/tank/contents-lbs") == Approx(29.5).epsilon(1e-12));
  CHECK(at("propulsion/tank[1]/contents-lbs") == Approx(29.5).epsilon(1e-12));
  at("propulsion/fuel_dump") = 0.0;
  // an external flow of -200 lbs/s drains tank 1 (20 lbs in a step) but not below its unusable
  // 2 gal * 6 lbs/gal = 12 lbs
  at("propulsion/tank[1]/external-flow-rate-pps") = -200.0;
  step();
  CHECK(at("propulsion/tank[1]/contents-lbs") == 12.0);
  at("propulsion/tank[1]/external-flow-rate-pps") = 500.0;  // fills up to the 40 lbs capacity
  step();
  CHECK(at("propulsion/tank[1]/contents-lbs") == 40.0);
}

TEST_CASE("a tank's contents have JSBSim's moments of inertia: liquid sphere, bored and end-burning grains (1e-12)",
          "[fdm][propulsion][tank]") {
  test_paths::ScratchDir dir{"avsim_tank_inertia"};
  const std::string xml = R"(<propulsion>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <radius unit="IN"> 12 </radius> <inertia_factor> 0.5 </inertia_factor>
    <capacity unit="LBS"> 100 </capacity> <contents unit="LBS"> 64.348098 </contents> </tank>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <radius unit="IN"> 3 </radius>
    <grain_config type="CYLINDRICAL"> <length unit="IN"> 30 </length> <bore_diameter unit="IN"> 2 </bore_diameter> </grain_config>
    <capacity unit="LBS"> 20 </capacity> <contents unit="LBS"> 20 </contents> </tank>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <radius unit="IN"> 3 </radius>
    <grain_config type="ENDBURNING"> <length unit="IN"> 30 </length> </grain_config>
    <capacity unit="LBS"> 20 </capacity> <contents unit="LBS"> 10 </contents> </tank>
  <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <capacity unit="LBS"> 20 </capacity> <contents unit="LBS"> 10 </contents> </tank>
</propulsion>)";
  const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion p;
  p.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
  const std::vector<double> v = catalog.make_values();
  REQUIRE(p.has_tank_local_inertia());
  const double slug = 1.0 / 32.174049;
  // 2 slugs in a 1 ft sphere, factor 0.5: 2 * 0.5 * 0.4 * 1 = 0.4 slug*ft2 about every axis
  const Eigen::Vector3d liquid = p.tank_local_inertia_slug_ft2(v.data(), 0);
  CHECK(liquid.x() == Approx(0.4).epsilon(1e-6));
  CHECK(liquid.y() == liquid.x());
  // full bored grain: radii 3 and 1 in, 30 in long: Ixx = m (9 + 1) / 144 / 2, Iyy = m (3 (10 / 144) + 900 / 144) / 12
  const double m = 20.0 * slug;
  const Eigen::Vector3d bored = p.tank_local_inertia_slug_ft2(v.data(), 1);
  CHECK(bored.x() == Approx(0.5 * m * 10.0 / 144.0).epsilon(1e-12));
  CHECK(bored.y() == Approx(m * (3.0 * 10.0 / 144.0 + 900.0 / 144.0) / 12.0).epsilon(1e-12));
  CHECK(bored.z() == bored.y());
  // half-burnt end-burner: 15 in left of 30: Ixx = m r^2 / 2, Iyy = m (3 r^2 + 15^2) / (144 * 12)
  const double mh = 10.0 * slug;
  const Eigen::Vector3d end = p.tank_local_inertia_slug_ft2(v.data(), 2);
  CHECK(end.x() == Approx(0.5 * mh * 9.0 / 144.0).epsilon(1e-12));
  CHECK(end.y() == Approx(mh * (27.0 + 225.0) / 1728.0).epsilon(1e-12));
  // no radius, no grain: a point mass
  CHECK(p.tank_local_inertia_slug_ft2(v.data(), 3).norm() == 0.0);
}

TEST_CASE("an init file's running ignites a solid motor as JSBSim 2020.3's steady-state search does (1e-12)",
          "[fdm][propulsion][rocket]") {
  Rocket r(rocket_propulsion("sb", false));
  r["fcs/throttle-pos-norm"] = 0.0;
  r.propulsion.set_running(r.v.data(), -1, true);
  // the search at throttle 1 in 0.5 s steps: thrust 0 at burn time 0 (the sine), then 800 lbs
  // (out of the nozzle) from 0.5 s on, steady after 121 more steps: 123 steps, 61.5 s
  CHECK(r["propulsion/engine/internal/burn-time-s"] == Approx(61.5).epsilon(1e-12));
  CHECK(r["fcs/throttle-pos-norm"] == 0.0);  // the throttle is left alone
  r.step();
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(1000.0).epsilon(1e-12));  // burning, built up
  // a liquid engine is not started by it: at throttle 0 nothing burns
  Rocket l(rocket_propulsion("l", true));
  l["fcs/throttle-pos-norm"] = 0.0;
  l.propulsion.set_running(l.v.data(), -1, true);
  l.step();
  l.step();
  CHECK(l["propulsion/engine/thrust-lbs"] == 0.0);
  CHECK(l["propulsion/tank/contents-lbs"] == 30.0);
}

TEST_CASE("a liquid rocket given its sea-level fuel and oxidizer flows burns at their ratio (1e-12)",
          "[fdm][propulsion][rocket]") {
  Rocket r(rocket_propulsion("ls", true));
  // slfuelflowmax 1 and sloxiflowmax 2 lbs/s: propellant 3 lbs/s at mixture ratio 2
  CHECK(r["propulsion/engine/mixture-ratio"] == Approx(2.0).epsilon(1e-12));
  r["fcs/throttle-pos-norm"] = 0.5;
  r.step();
  r.step();
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(0.5).epsilon(1e-12));
  CHECK(r["propulsion/engine/oxi-flow-rate-pps"] == Approx(1.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/vacuum-thrust_lbs"] == Approx(300.0 * 1.5).epsilon(1e-12));
}
