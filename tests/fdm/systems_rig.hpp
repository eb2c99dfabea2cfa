// Test rig for the FCS / systems tests (systems_test.cpp, systems_flat_test.cpp): a property
// catalog, a Systems over it, the value array and a seeded generator; load() compiles an XML
// string, step() runs one frame.
//
//   systems_test::SystemsRig r;                       // flat program (the default options)
//   r.channel("<pure_gain name=\"g\"><input>in/a</input><gain>2</gain></pure_gain>");
//   r["in/a"] = 1.5;
//   r.step(1.0 / 120);                                 // r["fcs/g"] == 3
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"

namespace systems_test {

struct SystemsRig {
  fdm::PropertyCatalog catalog;
  fdm::internal::Systems systems;
  std::vector<double> v;
  fdm::internal::Rng rng;

  explicit SystemsRig(const fdm::internal::SystemsOptions& options = {})
      : systems(catalog, options) {}
  // One engine declared, then `xml` loaded; `flat` false: every component through its run().
  SystemsRig(const std::string& xml, bool flat) : systems(catalog, options(flat)) {
    systems.set_engine_count(1, catalog);
    load(xml, "flat.xml");
  }
  SystemsRig(const SystemsRig&) = delete;
  SystemsRig& operator=(const SystemsRig&) = delete;

  static fdm::internal::SystemsOptions options(bool flat) {
    fdm::internal::SystemsOptions o;
    o.flat = flat;
    return o;
  }
  // Loads `xml` (a <system>, <autopilot> or <flight_control>) and makes a fresh value array.
  void load(const std::string& xml, const std::string& file = "fcs.xml") {
    auto doc = fdm::xml::load_string(xml, file);
    systems.load(doc.root(), catalog);
    v = catalog.make_values();
  }
  // One channel of rate `rate` holding `body`.
  void channel(const std::string& body, int rate = 1) {
    load("<flight_control name=\"t\">\n<channel name=\"c\" execrate=\"" + std::to_string(rate) +
         "\">\n" + body + "\n</channel>\n</flight_control>");
  }
  // The value of property `name` (which must exist).
  double& operator[](const std::string& name) {
    const auto i = catalog.find(name);
    INFO("property " << name);
    REQUIRE(i != fdm::kNoProperty);
    return v[static_cast<std::size_t>(i)];
  }
  double& at(const std::string& name) { return (*this)[name]; }
  // Runs one frame of `dt` seconds (0: no time passes).
  void step(double dt, bool trimming = false) {
    fdm::internal::StepContext ctx;
    ctx.values = v.data();
    ctx.dt_s = dt;
    ctx.rng = &rng;
    ctx.trimming = trimming;
    systems.run(ctx);
  }
};

}  // namespace systems_test
