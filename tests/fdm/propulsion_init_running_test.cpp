// An initial condition's <running> starts a piston engine as JSBSim 2020.3's InitRunning does:
// settled at full throttle whatever the throttle reads, kept so until the first time step or trim.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "propulsion/propulsion.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace fs = std::filesystem;
using fdm::CoreProperty;
using fdm::index;

namespace {

const char* kPiston = R"(<piston_engine name="p">
  <minmp unit="INHG"> 6.0 </minmp> <maxmp unit="INHG"> 28.0 </maxmp>
  <displacement unit="IN3"> 200 </displacement> <maxhp> 100 </maxhp> <cycles> 4 </cycles>
  <idlerpm> 700 </idlerpm> <maxrpm> 2500 </maxrpm>
  <static-friction unit="HP"> 2 </static-friction> <bsfc unit="LBS/HP*HR"> 0.5 </bsfc>
</piston_engine>)";
const char* kProp = R"(<propeller name="pr">
  <ixx unit="SLUG*FT2"> 0.4 </ixx> <diameter unit="IN"> 66 </diameter> <numblades> 2 </numblades>
  <table name="C_THRUST" type="internal"><tableData> 0.0 0.09
 2.0 -0.08 </tableData></table>
  <table name="C_POWER" type="internal"><tableData> 0.0 0.05
 2.0 -0.03 </tableData></table>
</propeller>)";

struct Engine {
  test_paths::ScratchDir dir{"avsim_init_running"};
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
  Engine() {
    dir.write(fs::path("aircraft") / "Engines" / "p.xml", kPiston);
    dir.write(fs::path("aircraft") / "Engines" / "pr.xml", kProp);
    const std::string xml = R"(<propulsion> <engine file="p"> <feed> 0 </feed>
      <thruster file="pr"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </thruster>
    </engine>
    <tank type="FUEL"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <capacity unit="LBS"> 100 </capacity> <contents unit="LBS"> 100 </contents> </tank> </propulsion>)";
    const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023769;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
    v[index(CoreProperty::VelocitiesUAeroFps)] = 130.0;
  }
  double& operator[](const std::string& name) {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  }
  void run(double dt, bool trimming = false) {
    fdm::internal::StepContext ctx{v.data(), dt, nullptr, trimming};
    propulsion.run(ctx, f, m);
  }
};

}  // namespace

TEST_CASE("an initial condition's running settles a piston engine at full throttle and keeps it until "
          "the first step or trim, as JSBSim's InitRunning",
          "[fdm][propulsion]") {
  // the full-throttle steady state, for reference
  Engine full;
  full["fcs/throttle-pos-norm"] = 1.0;
  full.propulsion.set_running(full.v.data(), -1, true);
  const double rpm_full = full["propulsion/engine/propeller-rpm"];
  REQUIRE(rpm_full > 2000.0);

  Engine e;
  e["fcs/throttle-pos-norm"] = 0.0;
  e.propulsion.set_running(e.v.data(), -1, true, false, true);  // the initial condition's start
  CHECK(e["propulsion/engine/propeller-rpm"] == rpm_full);
  CHECK(e["fcs/throttle-pos-norm"] == 0.0);  // the throttle is left as it reads
  const double map_full = e["propulsion/engine/map-inhg"];
  e.run(0.0);  // the outputs' settling pass after the initial condition: kept
  CHECK(e["propulsion/engine/propeller-rpm"] == rpm_full);
  CHECK(e["propulsion/engine/map-inhg"] == map_full);
  // a trim settles it again, at the throttle it reads
  Engine t;
  t["fcs/throttle-pos-norm"] = 0.0;
  t.propulsion.set_running(t.v.data(), -1, true, false, true);
  t.run(0.0, true);
  CHECK(t["propulsion/engine/propeller-rpm"] < 0.8 * rpm_full);
  // a time step starts from the kept state and ends the hold: a later settling pass settles
  e.run(1.0 / 120.0);
  CHECK(e["propulsion/engine/propeller-rpm"] == rpm_full);  // (published: the step's start)
  e.run(0.0);
  CHECK(e["propulsion/engine/propeller-rpm"] < 0.8 * rpm_full);
  // any other start (a script's, the API's) settles at the throttle it reads, as before
  Engine s;
  s["fcs/throttle-pos-norm"] = 0.0;
  s.propulsion.set_running(s.v.data(), -1, true);
  CHECK(s["propulsion/engine/propeller-rpm"] < 0.8 * rpm_full);
}
