// Turbine and turboprop engines (libfdm/src/propulsion/turbine.cpp, turboprop.cpp) against values
// computed by hand from JSBSim 2020.3's FGTurbine / FGTurboProp equations.
//
// The test turbine's thrust functions are constants (IdleThrust 0.05, MilThrust 0.8, AugThrust
// 1.0, Injection 1.1), so at milthrust 1000 lbf the idle thrust is 50 lbf and the dry thrust
// idle + 760 N2norm^2 lbf. bypassratio 0 gives JSBSim's default spool rates 30 / d %/s up
// (N1 and N2) and 72 / d (N1) and 90 / d (N2) %/s down, d = 1 + 3 (1 - n)^3 + (1 - sigma),
// n = min(1, N2norm + 0.1).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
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
using fdm::internal::Propulsion;
using fdm::internal::StepContext;

namespace {

constexpr double kDt = 1.0 / 120.0;

const char* kTurbine = R"(<?xml version="1.0"?>
<turbine_engine name="test-jet">
  <milthrust unit="LBS"> 1000 </milthrust>
  <maxthrust unit="LBS"> 1500 </maxthrust>
  <bypassratio> 0 </bypassratio>
  <tsfc> 1.0 </tsfc>
  <atsfc> 2.0 </atsfc>
  <idlen1> 50 </idlen1>
  <idlen2> 60 </idlen2>
  <maxn1> 100 </maxn1>
  <maxn2> 100 </maxn2>
  <augmented> 1 </augmented>
  <augmethod> 2 </augmethod>
  <injected> 1 </injected>
  <injection-time> 10 </injection-time>
  <function name="IdleThrust"> <value> 0.05 </value> </function>
  <function name="MilThrust"> <value> 0.8 </value> </function>
  <function name="AugThrust"> <value> 1.0 </value> </function>
  <function name="Injection"> <value> 1.1 </value> </function>
</turbine_engine>
)";

std::string propulsion_xml(const std::string& engine, const std::string& thruster) {
  return R"(<propulsion>
  <engine file=")" + engine + R"(">
    <feed> 0 </feed>
    <thruster file=")" + thruster + R"(">
      <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> 10 </z> </location>
    </thruster>
  </engine>
  <tank type="FUEL">
    <location unit="IN"> <x> 40 </x> <y> 0 </y> <z> 0 </z> </location>
    <capacity unit="LBS"> 500 </capacity>
    <contents unit="LBS"> 400 </contents>
  </tank>
</propulsion>)";
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

struct Rig {
  const test_paths::ScratchDir dir{"avsim_turbine"};
  fdm::PropertyCatalog catalog;
  Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();

  explicit Rig(const std::string& engine_text = kTurbine) {
    write(dir.path / "aircraft" / "Engines" / "jet.xml", engine_text);
    write(dir.path / "aircraft" / "Engines" / "direct.xml", "<direct name=\"d\"/>");
    const auto doc = fdm::xml::load_string(propulsion_xml("jet", "direct"), (dir.path / "aircraft" / "a.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    // sea level, standard, at rest
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023768924;
    v[index(CoreProperty::AtmosphereRhoSlSlugsFt3)] = 0.0023768924;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
    v[index(CoreProperty::InertiaCgXIn)] = 40.0;
  }
  fdm::PropertyIndex at(const std::string& name) const {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return i;
  }
  double& operator[](const std::string& name) { return v[static_cast<std::size_t>(at(name))]; }
  void settle(bool trimming = false) {
    StepContext ctx{v.data(), 0.0, nullptr, trimming};
    propulsion.run(ctx, force, moment);
  }
  void step(int n = 1) {
    for (int k = 0; k < n; ++k) {
      StepContext ctx{v.data(), kDt};
      propulsion.run(ctx, force, moment);
    }
  }
};

double spool(double factor, double n2norm) {
  const double n = std::min(1.0, n2norm + 0.1);
  return factor * 30.0 / (1.0 + 3.0 * (1.0 - n) * (1.0 - n) * (1.0 - n));
}

}  // namespace

TEST_CASE("turbine: the trim (dt = 0) thrust is idle + (mil - idle) throttle^2, on the thrust axis",
          "[propulsion][turbine]") {
  Rig r;
  r["fcs/throttle-pos-norm"] = 0.5;
  r.settle(true);
  // 50 + 760 * 0.25
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(240.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/phase"] == 6.0);  // Trim
  CHECK(r.force.x() == Approx(240.0).epsilon(1e-12));
  CHECK(r.force.z() == Approx(0.0).margin(1e-12));
  // thrust at z = 10 in above the CG (z 0) and 60 in aft: a nose-down pitching moment
  // arm (x, y, z) body = ((40 - 100) / 12, 0, (0 - 10) / 12) ft; m = arm x f, m_y = arm_z f_x
  CHECK(r.moment.y() == Approx(-10.0 / 12.0 * 240.0).epsilon(1e-12));
  // reheat (augmethod 2): throttle 1.5 adds half the way to maxthrust * AugThrust
  r["fcs/throttle-pos-norm"] = 1.5;
  r.settle(true);
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(810.0 + (1500.0 - 810.0) * 0.5).epsilon(1e-12));
  // the reverser turns the thrust: cos(pi) = -1
  r["fcs/throttle-pos-norm"] = 1.0;
  r["propulsion/engine/reverser-angle-rad"] = 3.14159265358979323846;
  r.settle(true);
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(-810.0).epsilon(1e-12));
}

TEST_CASE("turbine: a started engine spools from full-throttle N1 / N2 to the throttle's at "
          "JSBSim's rates, and the fuel flow follows TSFC * thrust",
          "[propulsion][turbine]") {
  Rig r;
  r["fcs/throttle-pos-norm"] = 0.0;
  r.propulsion.set_running(r.v.data(), 0, true);
  CHECK(r["propulsion/engine/n2"] == 100.0);
  CHECK(r["propulsion/engine/n1"] == 100.0);
  r.settle();  // the initial condition's evaluation keeps it in Run
  CHECK(r["propulsion/engine/phase"] == 1.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(810.0).epsilon(1e-12));
  r.step();
  // N2norm 1 of the start: n = 1, d = 1; down 90 %/s (N2), 72 %/s (N1)
  CHECK(r["propulsion/engine/n2"] == Approx(100.0 - 90.0 * kDt).epsilon(1e-12));
  CHECK(r["propulsion/engine/n1"] == Approx(100.0 - 72.0 * kDt).epsilon(1e-12));
  const double n2norm = (100.0 - 90.0 * kDt - 60.0) / 40.0;
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(50.0 + 760.0 * n2norm * n2norm).epsilon(1e-12));
  CHECK(r["propulsion/engine/running"] == 1.0);

  // at idle after 10 s: the fuel flow is JSBSim's idle estimate 107 milthrust^0.2 (above
  // thrust * TSFC), and the tank has lost what flowed
  r.step(1200);
  CHECK(r["propulsion/engine/n2"] == Approx(60.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(50.0).epsilon(1e-12));
  const double idle_ff_pps = 107.0 * std::pow(1000.0, 0.2) / 3600.0;
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(idle_ff_pps).epsilon(1e-12));

  // throttle 1: spool-up from idle, N2norm 0: n = 0.1, up 30 / (1 + 3 * 0.9^3) %/s
  r["fcs/throttle-pos-norm"] = 1.0;
  r.step();
  CHECK(r["propulsion/engine/n2"] == Approx(60.0 + spool(1.0, 0.0) * kDt).epsilon(1e-12));
  // steady at full throttle: fuel = thrust * TSFC sqrt(T / 389.7) * (0.84 + (1 - 1)^2),
  // reached at 1000 lbs/hr/s
  r.step(120 * 30);
  const double tsfc = 1.0 * std::sqrt(518.67 / 389.7) * 0.84;
  CHECK(r["propulsion/engine/n2"] == Approx(100.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(810.0 * tsfc / 3600.0).epsilon(1e-9));
  CHECK(r["propulsion/engine/tsfc"] == Approx(tsfc).epsilon(1e-12));
  const double before = r["propulsion/tank/contents-lbs"];
  r.step(120);
  CHECK(before - r["propulsion/tank/contents-lbs"] == Approx(810.0 * tsfc / 3600.0).epsilon(1e-9));
}

TEST_CASE("turbine: cutoff, starter spin-up, start and run; water injection for its time",
          "[propulsion][turbine]") {
  Rig r;
  r["fcs/throttle-pos-norm"] = 0.0;
  r.settle();
  r.step();  // from Trim, not running: Off with the fuel cut off
  CHECK(r["propulsion/engine/phase"] == 0.0);
  CHECK(r["propulsion/engine/cutoff"] == 1.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == 0.0);
  // the starter spins N2 up at n2spinup 3 %/s (SpinUp) towards 25.18 %
  r["propulsion/starter_cmd"] = 1.0;
  r.step(610);
  CHECK(r["propulsion/engine/phase"] == 2.0);
  CHECK(r["propulsion/engine/n2"] == Approx(3.0 * 610 * kDt).epsilon(1e-9));
  CHECK(r["propulsion/engine/n1"] == Approx(1.0 * 610 * kDt).epsilon(1e-9));
  // fuel on above 15 % N2: Start, N2 to idle at 2 %/s with fuel idle_ff * N2 / idlen2
  r["propulsion/cutoff_cmd"] = 0.0;
  r.step();
  CHECK(r["propulsion/engine/phase"] == 3.0);
  const double n2 = 3.0 * 610 * kDt + 2.0 * kDt;
  CHECK(r["propulsion/engine/n2"] == Approx(n2).epsilon(1e-9));
  CHECK(r["propulsion/engine/fuel-flow-rate-pps"] == Approx(107.0 * std::pow(1000.0, 0.2) * n2 / 60.0 / 3600.0).epsilon(1e-9));
  r.step(120 * 25);  // 45 % of N2 at 2 %/s: idle after 22.5 s, then Run
  CHECK(r["propulsion/engine/phase"] == 1.0);
  CHECK(r["propulsion/engine/running"] == 1.0);
  CHECK(r["propulsion/engine/starter"] == 0.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(50.0).epsilon(1e-9));
  // water injection: thrust * 1.1 while InjWaterNorm runs down over injection-time (10 s)
  r["propulsion/engine/injection_cmd"] = 1.0;
  r.step();
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(55.0).epsilon(1e-9));
  CHECK(r["propulsion/engine/InjWaterNorm"] == Approx(1.0 - kDt / 10.0).epsilon(1e-9));
  r.step(1200);
  CHECK(r["propulsion/engine/injection_cmd"] == 0.0);
  CHECK(r["propulsion/engine/InjWaterNorm"] == 0.0);
  CHECK(r["propulsion/engine/thrust-lbs"] == Approx(50.0).epsilon(1e-9));
  // cutoff: Off, N2 runs down at N2 / n2spindown (2) per second towards qbar / 15 = 0
  r["propulsion/cutoff_cmd"] = 1.0;
  const double n2_run = r["propulsion/engine/n2"];
  r.step();
  CHECK(r["propulsion/engine/phase"] == 0.0);
  CHECK(r["propulsion/engine/running"] == 0.0);
  CHECK(r["propulsion/engine/n2"] == Approx(n2_run - kDt * n2_run / 2.0).epsilon(1e-12));
  CHECK(r["propulsion/engine/thrust-lbs"] == 0.0);
}

TEST_CASE("turbine: bad engine files are refused naming file and element", "[propulsion][turbine]") {
  std::string no_idle = kTurbine;
  no_idle.erase(no_idle.find("<function name=\"IdleThrust\">"), std::string("<function name=\"IdleThrust\"> <value> 0.05 </value> </function>").size());
  CHECK_THROWS_WITH(Rig(no_idle), Catch::Contains("jet.xml") && Catch::Contains("IdleThrust"));
  std::string bad_n = kTurbine;
  bad_n.replace(bad_n.find("<maxn2> 100 </maxn2>"), 20, "<maxn2> 50 </maxn2>");
  CHECK_THROWS_WITH(Rig(bad_n), Catch::Contains("maxn2"));
}

namespace {

// A turboprop whose power table is linear in N1 (0 hp at N1 0, 200 hp at N1 100, whatever the
// rpm), EnginePowerVC 0.9, maxpower 150 hp, psfc 0.6 and the default combustion efficiency, on a
// fixed-pitch propeller with flat coefficients (CT 0.1, CP 0.05).
const char* kTurboprop = R"(<?xml version="1.0"?>
<turboprop_engine name="test-tp">
  <milthrust> 500 </milthrust>
  <idlen1> 60 </idlen1>
  <maxn1> 100 </maxn1>
  <maxpower> 150 </maxpower>
  <psfc> 0.6 </psfc>
  <n1idle_max_delay> 2 </n1idle_max_delay>
  <startern1> 20 </startern1>
  <function name="EnginePowerVC"> <value> 0.9 </value> </function>
  <table name="EnginePowerRPM_N1" type="internal">
    <tableData>
              0    100
         0    0    200
      3000    0    200
    </tableData>
  </table>
  <table name="ITT_N1" type="internal">
    <tableData>
              0     1
        0     0     0
      100   300   700
    </tableData>
  </table>
</turboprop_engine>
)";

const char* kFlatProp = R"(<propeller name="flat">
  <ixx unit="SLUG*FT2"> 2.0 </ixx>
  <diameter unit="IN"> 72 </diameter>
  <numblades> 3 </numblades>
  <gearratio> 1 </gearratio>
  <table name="C_THRUST" type="internal"><tableData>
    0.0 0.1
    3.0 0.1
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
    0.0 0.05
    3.0 0.05
  </tableData></table>
</propeller>)";

}  // namespace

TEST_CASE("turboprop: N1 by JSBSim's exponential seek, power from EnginePowerRPM_N1 * "
          "EnginePowerVC capped at maxpower, fuel psfc / efficiency * power, the propeller's "
          "explicit shaft step",
          "[propulsion][turbine]") {
  const test_paths::ScratchDir dir{"avsim_turboprop"};
  write(dir.path / "aircraft" / "Engines" / "tp.xml", kTurboprop);
  write(dir.path / "aircraft" / "Engines" / "flat.xml", kFlatProp);
  const auto doc = fdm::xml::load_string(propulsion_xml("tp", "flat"), (dir.path / "aircraft" / "a.xml").string());
  fdm::PropertyCatalog catalog;
  Propulsion p;
  p.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
  std::vector<double> v = catalog.make_values();
  v[index(CoreProperty::AtmosphereTR)] = 518.67;
  v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
  v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023768924;
  v[index(CoreProperty::AtmosphereRhoSlSlugsFt3)] = 0.0023768924;
  v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
  const auto at = [&](const char* name) -> double& {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  };
  Eigen::Vector3d f, m;
  at("fcs/throttle-pos-norm") = 0.5;
  p.set_running(v.data(), 0, true);
  CHECK(at("propulsion/engine/n1") == 100.0);
  {
    StepContext ctx{v.data(), 0.0};
    p.run(ctx, f, m);  // the initial condition's evaluation: no power yet, still Run
  }
  CHECK(at("propulsion/engine/phase") == 1.0);
  CHECK(at("propulsion/engine/power-hp") == 0.0);
  StepContext ctx{v.data(), kDt};
  p.run(ctx, f, m);
  // N1 seeks 60 + 0.5 * 40 = 80 down with the time constant 2.4 * 2 s
  const double n1 = (100.0 - 80.0) * std::exp(-kDt / 4.8) + 80.0;
  CHECK(at("propulsion/engine/n1") == Approx(n1).epsilon(1e-12));
  // power 200 * N1 / 100 * 0.9 = 179.96 hp, capped at 150
  CHECK(at("propulsion/engine/power-hp") == Approx(150.0).epsilon(1e-12));
  // fuel: psfc / efficiency(N1) * power; the default efficiency table is 12/16 at 96 % and 1
  // at 100 %
  const double eff = 0.75 + (n1 - 96.0) / 4.0 * 0.25;
  CHECK(at("propulsion/engine/fuel-flow-rate-pps") == Approx(0.6 / eff * 150.0 / 3600.0).epsilon(1e-12));
  // the propeller from rest: omega 0, so the excess torque is the power over 1 rad/s; rpm =
  // 60 * (power / 1) / Ixx / (2 pi) * dt (the absorbed power at rest is the stationary
  // estimate, 0 in still air)
  CHECK(at("propulsion/engine/propeller-rpm") == Approx(60.0 * 150.0 * 550.0 / 2.0 / (2.0 * 3.14159265358979323846) * kDt).epsilon(1e-12));
  // after 60 s: N1 near 80, the shaft at the balance of about 144 hp (200 * 0.8 * 0.9) with
  // CP rho n^3 D^5
  for (int k = 0; k < 7200; ++k) p.run(ctx, f, m);
  const double n1_end = 80.0 + 20.0 * std::exp(-7201 * kDt / 4.8);
  CHECK(at("propulsion/engine/n1") == Approx(n1_end).epsilon(1e-9));
  CHECK(at("propulsion/engine/power-hp") == Approx(200.0 * n1_end / 100.0 * 0.9).epsilon(1e-9));
  const double n_rps = std::cbrt(144.0 * 550.0 / (0.05 * 0.0023768924 * std::pow(6.0, 5)));
  CHECK(at("propulsion/engine/propeller-rpm") == Approx(n_rps * 60.0).epsilon(1e-5));
  CHECK(at("propulsion/engine/thrust-lbs") == Approx(0.1 * 0.0023768924 * n_rps * n_rps * std::pow(6.0, 4)).epsilon(1e-5));
  CHECK(f.x() == Approx(at("propulsion/engine/thrust-lbs")).epsilon(1e-12));
}

TEST_CASE("turboprop: the unit attributes of psfc, ielumaxtorque and the other plain numbers are "
          "not read, as FGTurboProp reads them (JSBSim's M601 writes LBS/HR/HP and FT*LB)",
          "[propulsion][turbine]") {
  const test_paths::ScratchDir dir{"avsim_turboprop_units"};
  std::string text = kTurboprop;
  text.replace(text.find("<psfc>"), 6, "<psfc unit=\"LBS/HR/HP\">");
  text.replace(text.find("<n1idle_max_delay>"), 18, "<ielumaxtorque unit=\"FT*LB\"> 5000 </ielumaxtorque>\n  <n1idle_max_delay>");
  write(dir.path / "aircraft" / "Engines" / "tp.xml", text);
  write(dir.path / "aircraft" / "Engines" / "flat.xml", kFlatProp);
  const auto doc = fdm::xml::load_string(propulsion_xml("tp", "flat"), (dir.path / "aircraft" / "a.xml").string());
  fdm::PropertyCatalog catalog;
  Propulsion p;
  REQUIRE_NOTHROW(p.load(doc.root(), dir.path / "aircraft", dir.path, catalog));
  std::vector<double> v = catalog.make_values();
  v[index(CoreProperty::AtmosphereTR)] = 518.67;
  v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
  v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023768924;
  v[index(CoreProperty::AtmosphereRhoSlSlugsFt3)] = 0.0023768924;
  v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
  const auto at = [&](const char* name) -> double& {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  };
  Eigen::Vector3d f, m;
  at("fcs/throttle-pos-norm") = 0.5;
  p.set_running(v.data(), 0, true);
  {
    StepContext ctx{v.data(), 0.0};
    p.run(ctx, f, m);
  }
  StepContext ctx{v.data(), kDt};
  p.run(ctx, f, m);
  // the same fuel flow as with a bare <psfc> 0.6: psfc / efficiency(N1) * 150 hp
  const double n1 = at("propulsion/engine/n1");
  const double eff = 0.75 + (n1 - 96.0) / 4.0 * 0.25;
  CHECK(at("propulsion/engine/power-hp") == Approx(150.0).epsilon(1e-12));
  CHECK(at("propulsion/engine/fuel-flow-rate-pps") == Approx(0.6 / eff * 150.0 / 3600.0).epsilon(1e-12));
}
