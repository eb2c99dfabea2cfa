// Propulsion: the fuel draw of several engines from several tanks, checked step by step against
// a plain statement of JSBSim's rules written here (std::floor of the priority, the best priority
// >= 1 with usable fuel shares the need equally, what it cannot give comes from the next, oxidizer
// tanks never feed an engine). The step's draw loops over a per-engine list of fuel feeds made at
// load with a truncating floor; this test holds it to the plain rules, bit for bit, through
// non-integer, sub-1, NaN, huge and infinite priorities and tanks running dry.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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

const char* kEngine = R"(<?xml version="1.0"?>
<piston_engine name="e80">
  <minmp unit="INHG"> 6.0 </minmp>
  <maxmp unit="INHG"> 28.0 </maxmp>
  <displacement unit="IN3"> 200 </displacement>
  <maxhp> 80 </maxhp>
  <cycles> 4 </cycles>
  <idlerpm> 700 </idlerpm>
  <maxrpm> 2500 </maxrpm>
  <bsfc unit="LBS/HP*HR"> 0.5 </bsfc>
</piston_engine>)";

const char* kFixedProp = R"(<propeller name="fixed">
  <ixx unit="SLUG*FT2"> 1.2 </ixx>
  <diameter unit="IN"> 70 </diameter>
  <numblades> 2 </numblades>
  <table name="C_THRUST" type="internal"><tableData>
    0.0  0.10
    1.0  0.04
    2.0 -0.05
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
    0.0  0.050
    1.0  0.040
    2.0  0.000
  </tableData></table>
</propeller>)";

const char* kGovernedProp = R"(<propeller name="governed">
  <ixx unit="SLUG*FT2"> 1.5 </ixx>
  <diameter unit="IN"> 72 </diameter>
  <numblades> 3 </numblades>
  <minpitch> 10 </minpitch>
  <maxpitch> 40 </maxpitch>
  <constspeed> 1 </constspeed>
  <minrpm> 1500 </minrpm>
  <maxrpm> 2500 </maxrpm>
  <table name="C_THRUST" type="internal"><tableData>
          10     20     30     40
    0.0  0.08   0.11   0.13   0.14
    1.0  -0.02  0.04   0.09   0.12
    2.0  -0.12  -0.08  -0.01  0.05
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
          10     20     30     40
    0.0  0.03   0.06   0.10   0.16
    1.0  0.01   0.04   0.08   0.13
    2.0  -0.03  -0.01  0.03   0.09
  </tableData></table>
</propeller>)";

std::string tank(const char* type, double contents, double unusable, double priority) {
  return std::string("<tank type=\"") + type + R"(">
    <location unit="IN"> <x> 40 </x> <y> 0 </y> <z> 0 </z> </location>
    <capacity unit="LBS"> 50 </capacity>
    <contents unit="LBS"> )" +
         std::to_string(contents) + R"( </contents>
    <unusable unit="LBS"> )" +
         std::to_string(unusable) + R"( </unusable>
    <priority> )" +
         std::to_string(priority) + R"( </priority>
  </tank>)";
}

// Engine 0 (governed propeller) feeds from tanks 0-3 (tank 3 an oxidizer tank), engine 1 (fixed
// propeller) from tanks 4 and 1, engine 2 (fixed propeller) from tank 5 alone, which runs dry.
std::string aircraft() {
  return R"(<propulsion>
  <engine file="e80">
    <feed> 0 </feed> <feed> 1 </feed> <feed> 2 </feed> <feed> 3 </feed>
    <thruster file="governed"> <location unit="IN"> <x> 0 </x> <y> -60 </y> <z> 0 </z> </location> </thruster>
  </engine>
  <engine file="e80">
    <feed> 4 </feed> <feed> 1 </feed>
    <thruster file="fixed"> <location unit="IN"> <x> 0 </x> <y> 60 </y> <z> 0 </z> </location> </thruster>
  </engine>
  <engine file="e80">
    <feed> 5 </feed>
    <thruster file="fixed"> <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </thruster>
  </engine>
  )" + tank("FUEL", 0.52, 0.5, 1.7) +        // runs dry within seconds
         tank("FUEL", 30.0, 1.0, 1.2) +      // shares priority 1 with tank 0
         tank("FUEL", 30.0, 1.0, 2.9) +      // priority 2: next
         tank("OXIDIZER", 30.0, 0.0, 1.0) +  // never feeds an engine
         tank("FUEL", 20.0, 1.0, 1.0) +
         tank("FUEL", 0.6, 0.5, 1.0) + "\n</propulsion>";  // engine 2's only tank
}

// JSBSim's rules, plainly.
double reference_draw(const std::vector<int>& feeds, const std::vector<bool>& oxidizer,
                      const std::vector<double>& unusable, const std::vector<double>& priority,
                      std::vector<double>& contents, double need) {
  double drawn = 0.0;
  for (int round = 0; round < 8 && need - drawn > 1e-12; ++round) {
    double best = 1e30;
    int count = 0;
    for (int t : feeds) {
      const double pr = std::floor(priority[t]);
      if (oxidizer[t] || pr < 1.0 || contents[t] <= unusable[t]) continue;
      if (pr < best) best = pr, count = 0;
      if (pr == best) ++count;
    }
    if (count == 0) break;
    const double share = (need - drawn) / count;
    for (int t : feeds) {
      if (oxidizer[t] || std::floor(priority[t]) != best) continue;
      const double usable = contents[t] - unusable[t];
      if (usable <= 0.0) continue;
      const double take = std::min(share, usable);
      contents[t] -= take;
      drawn += take;
    }
  }
  return drawn;
}

// The twin's propulsion loaded from a scratch folder, in sea-level standard air, engines not
// yet running.
struct TwinRig {
  test_paths::ScratchDir dir;
  fdm::xml::Document doc;
  fdm::PropertyCatalog catalog;
  fdm::internal::Propulsion propulsion;
  std::vector<double> v;

  explicit TwinRig(const char* folder) : dir{folder}, doc{load(dir)} {
    propulsion.load(doc.root(), dir.path, dir.path, catalog);
    v = catalog.make_values();
    v[index(CoreProperty::AtmosphereTR)] = 518.67;
    v[index(CoreProperty::AtmospherePPsf)] = 2116.22;
    v[index(CoreProperty::AtmosphereRhoSlugsFt3)] = 0.0023769;
    v[index(CoreProperty::AtmosphereAFps)] = 1116.45;
  }
  static fdm::xml::Document load(const test_paths::ScratchDir& d) {
    d.write(fs::path("Engines") / "e80.xml", kEngine);
    d.write(fs::path("Engines") / "fixed.xml", kFixedProp);
    d.write(fs::path("Engines") / "governed.xml", kGovernedProp);
    return fdm::xml::load_string(aircraft(), (d.path / "twin.xml").string());
  }
  // The value slot of a property the propulsion published.
  std::size_t at(const std::string& name) const {
    const fdm::PropertyIndex i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return static_cast<std::size_t>(i);
  }
  void run(int steps) {
    Eigen::Vector3d f, m;
    for (int k = 0; k < steps; ++k) {
      fdm::internal::StepContext ctx{v.data(), 1.0 / 120.0};
      propulsion.run(ctx, f, m);
    }
  }
};

}  // namespace

TEST_CASE(
    "two engines draw from five tanks exactly by JSBSim's priority rules, step by step (bit for "
    "bit)",
    "[fdm][propulsion]") {
  TwinRig rig{"avsim_fuel_draw"};
  auto& propulsion = rig.propulsion;
  auto& v = rig.v;
  const auto at = [&](const std::string& name) { return rig.at(name); };
  v[index(CoreProperty::VelocitiesUAeroFps)] = 120.0;
  v[at("fcs/throttle-pos-norm")] = 1.0;
  v[at("fcs/throttle-pos-norm[1]")] = 0.8;
  v[at("fcs/throttle-pos-norm[2]")] = 1.0;
  v[at("fcs/advance-pos-norm")] = 0.6;
  propulsion.set_running(v.data(), -1, true);

  const int tanks = propulsion.tank_count();
  REQUIRE(tanks == 6);
  const std::vector<std::vector<int>> feeds = {{0, 1, 2, 3}, {4, 1}, {5}};
  const std::vector<bool> oxidizer = {false, false, false, true, false, false};
  const std::vector<double> unusable = {0.5, 1.0, 1.0, 0.0, 1.0, 0.5};
  std::vector<std::size_t> contents_at, priority_at;
  for (int t = 0; t < tanks; ++t) {
    const std::string base =
        t == 0 ? "propulsion/tank/" : "propulsion/tank[" + std::to_string(t) + "]/";
    contents_at.push_back(at(base + "contents-lbs"));
    priority_at.push_back(at(base + "priority"));
  }
  const std::size_t pps_at[3] = {at("propulsion/engine/fuel-flow-rate-pps"),
                                 at("propulsion/engine[1]/fuel-flow-rate-pps"),
                                 at("propulsion/engine[2]/fuel-flow-rate-pps")};
  const std::size_t used_at[3] = {at("propulsion/engine/fuel-used-lbs"),
                                  at("propulsion/engine[1]/fuel-used-lbs"),
                                  at("propulsion/engine[2]/fuel-used-lbs")};

  // Priorities written during the run, at these steps: each exercises another case of the floor.
  struct Change {
    int step, tank;
    double priority;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // (engines 0 and 1 keep one feeding tank throughout, so that they run and draw every step;
  // engine 2's single tank is refused at a priority above 1e30 for 100 steps)
  const Change changes[] = {{300, 5, 1e31},   {400, 5, 1.0},  {600, 2, 0.99},  {700, 2, 1e300},
                            {800, 1, nan},    {900, 1, 2.0},  {1000, 2, inf},  {1100, 4, 2.5},
                            {1200, 1, 0.0},   {1300, 1, 1.5}, {1400, 2, -3.5}, {1500, 4, 1.0},
                            {1600, 1, 1.999}, {1700, 2, 1.0}};
  const double dt = 1.0 / 120.0;
  int mismatches = 0, draws = 0;
  double used[3] = {0.0, 0.0, 0.0};
  int draws_by[3] = {0, 0, 0};
  for (int step = 0; step < 1800; ++step) {
    for (const Change& c : changes) {
      if (c.step == step) v[priority_at[static_cast<std::size_t>(c.tank)]] = c.priority;
    }
    std::vector<double> contents(static_cast<std::size_t>(tanks)),
        priority(static_cast<std::size_t>(tanks));
    for (int t = 0; t < tanks; ++t) {
      contents[static_cast<std::size_t>(t)] = v[contents_at[static_cast<std::size_t>(t)]];
      priority[static_cast<std::size_t>(t)] = v[priority_at[static_cast<std::size_t>(t)]];
    }
    fdm::internal::StepContext ctx{v.data(), dt};
    Eigen::Vector3d f, m;
    propulsion.run(ctx, f, m);
    for (int e = 0; e < 3; ++e) {
      const double need = v[pps_at[e]] * dt;  // the step draws fuel-flow-rate-pps * dt
      if (need > 0.0) {
        used[e] += reference_draw(feeds[static_cast<std::size_t>(e)], oxidizer, unusable, priority,
                                  contents, need);
        ++draws;
        ++draws_by[e];
      }
    }
    for (int t = 0; t < tanks; ++t) {
      if (!(v[contents_at[static_cast<std::size_t>(t)]] == contents[static_cast<std::size_t>(t)]))
        ++mismatches;
    }
    for (int e = 0; e < 3; ++e) {
      if (!(v[used_at[e]] == used[e])) ++mismatches;
    }
  }
  INFO("draws " << draws << " (" << draws_by[2] << " by engine 2), tank 0 " << v[contents_at[0]]
                << " lbs, tank 1 " << v[contents_at[1]] << ", tank 2 " << v[contents_at[2]]
                << ", tank 4 " << v[contents_at[4]]);
  CHECK(draws_by[0] == 1800);  // engines 0 and 1 ran and drew every step
  CHECK(draws_by[1] == 1800);
  CHECK(draws_by[2] > 300);  // engine 2 until its tank ran dry (or starved at priority 1e31)
  CHECK(mismatches == 0);
  // the cases happened: tank 0 ran dry to its unusable fuel, the oxidizer tank was never drawn,
  // and tanks 1, 2 and 4 all gave fuel
  CHECK(v[contents_at[0]] == Approx(0.5).margin(1e-9));
  CHECK(v[contents_at[3]] == 30.0);
  CHECK(v[contents_at[1]] < 30.0);
  CHECK(v[contents_at[2]] < 30.0);
  CHECK(v[contents_at[4]] < 20.0);
  CHECK(v[contents_at[5]] == Approx(0.5).margin(1e-9));
  CHECK(v[at("propulsion/engine[2]/starved")] == 1.0);
  CHECK(v[at("propulsion/engine/running")] == 1.0);
  CHECK(v[at("propulsion/engine[1]/running")] == 1.0);
}

TEST_CASE("an engine whose feed tanks all have priorities below 1 (or NaN) is starved and stops",
          "[fdm][propulsion]") {
  TwinRig rig{"avsim_fuel_draw"};
  auto& v = rig.v;
  v[rig.at("fcs/throttle-pos-norm[1]")] = 1.0;
  rig.propulsion.set_running(v.data(), -1, true);
  // engine 1 feeds from tanks 4 and 1
  v[rig.at("propulsion/tank[4]/priority")] = 0.999;
  v[rig.at("propulsion/tank[1]/priority")] = std::numeric_limits<double>::quiet_NaN();
  const double before4 = v[rig.at("propulsion/tank[4]/contents-lbs")];
  rig.run(240);
  CHECK(v[rig.at("propulsion/engine[1]/starved")] == 1.0);
  CHECK(v[rig.at("propulsion/engine[1]/running")] == 0.0);
  CHECK(v[rig.at("propulsion/tank[4]/contents-lbs")] == before4);
  CHECK(v[rig.at("propulsion/engine/running")] == 1.0);
}

TEST_CASE("with propulsion/fuel_freeze set an engine with no usable feed keeps running and draws "
          "nothing; cleared, it is starved and stops",
          "[fdm][propulsion]") {
  TwinRig rig{"avsim_fuel_freeze"};
  auto& v = rig.v;
  const auto at = [&](const char* name) { return rig.at(name); };
  v[at("fcs/throttle-pos-norm[1]")] = 1.0;
  rig.propulsion.set_running(v.data(), -1, true);
  // engine 1 feeds from tanks 4 and 1, neither of which it may draw from (priorities < 1)
  v[at("propulsion/tank[4]/priority")] = 0.5;
  v[at("propulsion/tank[1]/priority")] = 0.0;
  v[at("propulsion/fuel_freeze")] = 1.0;
  const double before4 = v[at("propulsion/tank[4]/contents-lbs")];
  const double before1 = v[at("propulsion/tank[1]/contents-lbs")];
  rig.run(240);
  // frozen: fuel is available whatever the tanks, burns (a positive flow is published) but no
  // tank loses any and fuel-used stays 0
  CHECK(v[at("propulsion/engine[1]/starved")] == 0.0);
  CHECK(v[at("propulsion/engine[1]/running")] == 1.0);
  CHECK(v[at("propulsion/engine[1]/fuel-flow-rate-pps")] > 0.0);
  CHECK(v[at("propulsion/engine[1]/fuel-used-lbs")] == 0.0);
  CHECK(v[at("propulsion/tank[4]/contents-lbs")] == before4);
  CHECK(v[at("propulsion/tank[1]/contents-lbs")] == before1);
  // thawed: no feed tank has priority >= 1, so the engine is starved and stops
  v[at("propulsion/fuel_freeze")] = 0.0;
  rig.run(240);
  CHECK(v[at("propulsion/engine[1]/starved")] == 1.0);
  CHECK(v[at("propulsion/engine[1]/running")] == 0.0);
  CHECK(v[at("propulsion/tank[4]/contents-lbs")] == before4);
  CHECK(v[at("propulsion/tank[1]/contents-lbs")] == before1);
}
