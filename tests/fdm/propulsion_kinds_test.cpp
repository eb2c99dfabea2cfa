// Propulsion::run steps each engine with a loop body made for its engine and thruster kind
// (piston or electric, propeller or direct) and settles with another: engines of every kind in
// one <propulsion> must fly exactly as each flies alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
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
using fdm::internal::Propulsion;
using fdm::internal::StepContext;

namespace {

const char* kPiston = R"(<piston_engine name="p">
  <minmp unit="INHG"> 6.0 </minmp> <maxmp unit="INHG"> 28.0 </maxmp>
  <displacement unit="IN3"> 200 </displacement> <maxhp> 100 </maxhp> <cycles> 4 </cycles>
  <idlerpm> 700 </idlerpm> <maxrpm> 2500 </maxrpm> <sparkfaildrop> 0.1 </sparkfaildrop>
  <static-friction unit="HP"> 2 </static-friction> <bsfc unit="LBS/HP*HR"> 0.5 </bsfc>
  <man-press-lag> 0.1 </man-press-lag>
</piston_engine>)";
const char* kMotor = R"(<electric_engine name="m"> <power unit="WATTS"> 7456.9987 </power> </electric_engine>)";
const char* kDirect = R"(<direct name="d"/>)";
const char* kProp = R"(<propeller name="pr">
  <ixx unit="SLUG*FT2"> 0.4 </ixx> <diameter unit="IN"> 66 </diameter> <numblades> 2 </numblades>
  <gearratio> 1 </gearratio>
  <table name="C_THRUST" type="internal"><tableData>
    0.0 0.090
    0.4 0.080
    0.8 0.045
    1.2 -0.010
    2.0 -0.080
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
    0.0 0.050
    0.4 0.049
    0.8 0.040
    1.2 0.015
    2.0 -0.030
  </tableData></table>
</propeller>)";

struct EngineKind {
  const char* engine_file;
  const char* thruster_file;
  bool piston;
};
// piston + propeller, piston + direct, electric + propeller, electric + direct
const EngineKind kKinds[4] = {{"p", "pr", true}, {"p", "d", true}, {"m", "pr", false}, {"m", "d", false}};

std::string engine_xml(const EngineKind& k, int index_in_file, int tank) {
  const double y = 30.0 * index_in_file - 45.0;
  std::string s = std::string("  <engine file=\"") + k.engine_file + "\">\n";
  s += "    <location unit=\"IN\"> <x> 20 </x> <y> " + std::to_string(y) + " </y> <z> 5 </z> </location>\n";
  if (k.piston) s += "    <feed> " + std::to_string(tank) + " </feed>\n";
  s += std::string("    <thruster file=\"") + k.thruster_file + "\">\n";
  s += "      <location unit=\"IN\"> <x> 10 </x> <y> " + std::to_string(y) + " </y> <z> -4 </z> </location>\n";
  s += "      <orientation unit=\"DEG\"> <roll> 0 </roll> <pitch> 2 </pitch> <yaw> -1 </yaw> </orientation>\n";
  s += "      <sense> -1 </sense> <p_factor> 2.5 </p_factor>\n    </thruster>\n  </engine>\n";
  return s;
}

std::string tank_xml(double contents) {
  return "  <tank type=\"FUEL\"> <location unit=\"IN\"> <x> 40 </x> <y> 0 </y> <z> 10 </z> </location>"
         " <capacity unit=\"LBS\"> 60 </capacity> <contents unit=\"LBS\"> " +
         std::to_string(contents) + " </contents> <unusable unit=\"LBS\"> 0.5 </unusable> </tank>\n";
}

struct Flight {
  fdm::PropertyCatalog catalog;
  Propulsion propulsion;
  std::vector<double> v;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  // named_first: properties another part of the aircraft names before the propulsion loads
  Flight(const test_paths::ScratchDir& dir, const std::string& xml,
         const std::vector<std::string>& named_first = {}) {
    for (const std::string& n : named_first) catalog.intern(n);
    const auto doc = fdm::xml::load_string(xml, (dir.path / "aircraft" / "a.xml").string());
    propulsion.load(doc.root(), dir.path / "aircraft", dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 510.0;
    v[index(CoreProperty::AtmospherePPsf)] = 2000.0;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 2000.0 / (1716.56 * 510.0);
    v[index(CoreProperty::AtmosphereAFps)] = std::sqrt(1.4 * 1716.56 * 510.0);
    v[index(CoreProperty::InertiaCgXIn)] = 38.0;
    v[index(CoreProperty::InertiaCgZIn)] = 2.0;
  }
  fdm::PropertyIndex at(const std::string& name) const {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return i;
  }
  double& operator[](const std::string& name) { return v[static_cast<std::size_t>(at(name))]; }
  void run(double dt) {
    StepContext ctx{v.data(), dt};
    propulsion.run(ctx, force, moment);
  }
};

std::string engine_name(int i, const char* leaf) {
  return std::string(i == 0 ? "propulsion/engine/" : "propulsion/engine[" + std::to_string(i) + "]/") + leaf;
}
std::string throttle_name(int i) {
  return i == 0 ? std::string("fcs/throttle-pos-norm") : "fcs/throttle-pos-norm[" + std::to_string(i) + "]";
}

// The four engine and thruster files in the scratch folder's aircraft/Engines.
void write_engine_files(const test_paths::ScratchDir& dir) {
  dir.write(fs::path("aircraft") / "Engines" / "p.xml", kPiston);
  dir.write(fs::path("aircraft") / "Engines" / "m.xml", kMotor);
  dir.write(fs::path("aircraft") / "Engines" / "d.xml", kDirect);
  dir.write(fs::path("aircraft") / "Engines" / "pr.xml", kProp);
}

// All four kinds in one propulsion; the piston engines feed from tanks 0 and 1.
std::string four_kinds_propulsion() {
  std::string all = "<propulsion>\n";
  for (int i = 0; i < 4; ++i) all += engine_xml(kKinds[i], i, i == 0 ? 0 : 1);
  all += tank_xml(30.0) + tank_xml(0.004) + "</propulsion>";
  return all;
}

}  // namespace

TEST_CASE("engines of all four kinds in one propulsion fly bit for bit as each alone, settled and stepped",
          "[fdm][propulsion]") {
  const test_paths::ScratchDir dir{"avsim_prop_kinds"};
  write_engine_files(dir);

  // all four together
  const std::string all = four_kinds_propulsion();
  Flight together(dir, all);
  // each alone, with a copy of its tank
  std::vector<std::unique_ptr<Flight>> alone;
  for (int i = 0; i < 4; ++i) {
    const std::string xml = "<propulsion>\n" + engine_xml(kKinds[i], i, 0) +
                            tank_xml(i == 0 ? 30.0 : 0.004) + "</propulsion>";
    alone.push_back(std::make_unique<Flight>(dir, xml));
  }

  const char* leaves[] = {"thrust-lbs", "engine-rpm", "propeller-rpm", "power-hp", "torque-lbsft",
                          "fuel-flow-rate-pps", "fuel-used-lbs", "running", "starved", "map-inhg",
                          "advance-ratio", "propeller-torque-ftlb", "blade-angle",
                          "prop-induced-velocity_fps"};
  const auto set_all = [&](const std::string& core_or_name, int engine, double value, bool core) {
    if (core) {
      together.v[static_cast<std::size_t>(std::stoi(core_or_name))] = value;
      for (auto& f : alone) f->v[static_cast<std::size_t>(std::stoi(core_or_name))] = value;
    } else {
      together[throttle_name(engine)] = value;
      (*alone[static_cast<std::size_t>(engine)])[throttle_name(0)] = value;
    }
  };
  const auto u = std::to_string(index(CoreProperty::VelocitiesUAeroFps));
  const auto w = std::to_string(index(CoreProperty::VelocitiesWAeroFps));
  const auto q = std::to_string(index(CoreProperty::VelocitiesQiRadSec));
  set_all(u, 0, 95.0, true);
  set_all(w, 0, 6.0, true);
  set_all(q, 0, 0.05, true);
  for (int i = 0; i < 4; ++i) set_all("", i, 0.55 + 0.1 * i, false);
  together.propulsion.set_running(together.v.data(), -1, true);
  for (auto& f : alone) f->propulsion.set_running(f->v.data(), -1, true);

  int compared = 0, mismatches = 0;
  double thrust_sum = 0.0;
  const auto compare = [&](int step) {
    Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), m_sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      Flight& a = *alone[static_cast<std::size_t>(i)];
      for (const char* leaf : leaves) {
        const double x = together[engine_name(i, leaf)], y = a[engine_name(0, leaf)];
        ++compared;
        if (!(x == y || (std::isnan(x) && std::isnan(y)))) {
          ++mismatches;
          if (mismatches <= 5) WARN("step " << step << " engine " << i << " " << leaf << ": " << x << " != " << y);
        }
      }
      f_sum += a.force;
      m_sum += a.moment;
    }
    thrust_sum = together.force.x();
    CHECK(together.force == f_sum);
    CHECK(together.moment == m_sum);
  };

  // settling (dt = 0), then 10 s at 120 Hz with throttle steps; tank 1 runs dry under the
  // piston-direct engine (starved, stops)
  together.run(0.0);
  for (auto& f : alone) f->run(0.0);
  compare(-1);
  for (int step = 0; step < 1200; ++step) {
    if (step == 300) for (int i = 0; i < 4; ++i) set_all("", i, 0.9 - 0.2 * i, false);
    if (step == 700) set_all(u, 0, 60.0, true);
    together.run(1.0 / 120.0);
    for (auto& f : alone) f->run(1.0 / 120.0);
    compare(step);
  }
  CHECK(compared == 1201 * 4 * 14);
  CHECK(mismatches == 0);
  // the kinds really differ: the flight is not trivially zero
  CHECK(thrust_sum > 10.0);
  CHECK(together[engine_name(0, "running")] == 1.0);
  CHECK(together[engine_name(1, "starved")] == 1.0);
  CHECK(together[engine_name(2, "thrust-lbs")] > 1.0);
  CHECK(together[engine_name(3, "thrust-lbs")] > 1.0);
}

TEST_CASE("engines whose properties were named before the propulsion loaded fly bit for bit as "
          "engines whose properties are one block",
          "[fdm][propulsion]") {
  // Propulsion::run addresses an engine's properties from one base when load interned them as
  // one block (new names, in EngineProps order), else through each index: both must give the
  // same flight. Here a system named three of them first (an input, an output and a state).
  const test_paths::ScratchDir dir{"avsim_prop_blocks"};
  write_engine_files(dir);
  const std::string all = four_kinds_propulsion();
  Flight block(dir, all);
  Flight named(dir, all, {"fcs/throttle-pos-norm[1]", "propulsion/engine[2]/thrust-lbs",
                          "propulsion/engine[3]/internal/rpm-next"});
  // the layouts: one block per engine in the first (each field at its kEngineBlockLayout offset
  // from the throttle), not in the second
  const fdm::internal::EngineProps& layout = fdm::internal::kEngineBlockLayout;
  for (int i = 0; i < 4; ++i) {
    CHECK(block.at(engine_name(i, "thrust-lbs")) == block.at(throttle_name(i)) + layout.thrust_lbs);
    CHECK(block.at(engine_name(i, "internal/advance-ratio-row")) == block.at(throttle_name(i)) + layout.j_row);
  }
  CHECK(named.at(engine_name(2, "thrust-lbs")) != named.at(throttle_name(2)) + layout.thrust_lbs);

  const char* leaves[] = {"thrust-lbs", "engine-rpm", "propeller-rpm", "power-hp", "torque-lbsft",
                          "fuel-flow-rate-pps", "fuel-used-lbs", "running", "starved", "map-inhg",
                          "advance-ratio", "propeller-torque-ftlb", "blade-angle",
                          "prop-induced-velocity_fps", "internal/rpm-next", "internal/shaft-k",
                          "internal/shaft-evaluations"};
  for (Flight* f : {&block, &named}) {
    f->v[index(CoreProperty::VelocitiesUAeroFps)] = 95.0;
    f->v[index(CoreProperty::VelocitiesWAeroFps)] = 6.0;
    f->v[index(CoreProperty::VelocitiesQiRadSec)] = 0.05;
    for (int i = 0; i < 4; ++i) (*f)[throttle_name(i)] = 0.55 + 0.1 * i;
    f->propulsion.set_running(f->v.data(), -1, true);
    f->run(0.0);
  }
  int compared = 0, mismatches = 0;
  for (int step = 0; step < 1200; ++step) {
    if (step == 300) for (Flight* f : {&block, &named}) for (int i = 0; i < 4; ++i) (*f)[throttle_name(i)] = 0.9 - 0.2 * i;
    if (step == 700) for (Flight* f : {&block, &named}) f->v[index(CoreProperty::VelocitiesUAeroFps)] = 60.0;
    if (step == 900) for (Flight* f : {&block, &named}) (*f)[engine_name(0, "propeller-rpm")] = 1500.0;
    block.run(1.0 / 120.0);
    named.run(1.0 / 120.0);
    for (int i = 0; i < 4; ++i) {
      for (const char* leaf : leaves) {
        const double x = block[engine_name(i, leaf)], y = named[engine_name(i, leaf)];
        ++compared;
        if (!(x == y || (std::isnan(x) && std::isnan(y)))) {
          ++mismatches;
          if (mismatches <= 5) WARN("step " << step << " engine " << i << " " << leaf << ": " << x << " != " << y);
        }
      }
    }
    CHECK(block.force == named.force);
    CHECK(block.moment == named.moment);
  }
  CHECK(compared == 1200 * 4 * 17);
  CHECK(mismatches == 0);
  CHECK(block.force.x() > 10.0);
  CHECK(block[engine_name(0, "running")] == 1.0);
  CHECK(block[engine_name(1, "starved")] == 1.0);
}
