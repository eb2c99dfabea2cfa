// The flat program of Systems (summers, gains, aerosurface scales and switches run as plain data,
// channel headers in the same row) against every component run through its own run()
// (SystemsOptions::flat = false): bit for bit the same property values after every step, for
// component shapes that have a flat form and for those that do not.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"
#include "systems_rig.hpp"

using fdm::internal::Systems;
using fdm::internal::SystemsOptions;

namespace {

using FlatRig = systems_test::SystemsRig;

// Index of the first value whose bits differ, or -1.
long first_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return static_cast<long>(i);
  }
  return -1;
}

// Flies `xml` flat and not flat for `steps` steps, setting every property of `inputs` to a
// value of `samples` (cycling, a different phase per input) before each step, and requires
// the two value arrays to be bit-identical after every step. Returns the number of steps
// compared.
int compare_flat(const std::string& xml, const std::vector<std::string>& inputs,
                 const std::vector<double>& samples, int steps, bool trim_first = false) {
  FlatRig flat(xml, true);
  FlatRig call(xml, false);
  REQUIRE(flat.catalog.size() == call.catalog.size());
  if (trim_first) {
    flat.step(0.0, true);
    call.step(0.0, true);
  }
  for (int k = 0; k < steps; ++k) {
    for (std::size_t j = 0; j < inputs.size(); ++j) {
      const double x = samples[(static_cast<std::size_t>(k) * 3 + j * 5) % samples.size()];
      flat.at(inputs[j]) = x;
      call.at(inputs[j]) = x;
    }
    const double dt = k % 7 == 6 ? 0.0 : 1.0 / 120.0;  // now and then an evaluation without time
    flat.step(dt);
    call.step(dt);
    const long d = first_difference(flat.v, call.v);
    INFO("step " << k << ", property " << (d >= 0 ? flat.catalog.name(static_cast<fdm::PropertyIndex>(d)) : ""));
    REQUIRE(d == -1);
  }
  return steps;
}

const std::vector<double> kSamples = {
    0.0, -0.0, 0.25, -0.75, 1.5, -3.0, 0.999, -1.0, 1.0, 1e-300, -2.5e7, 0.1, -0.1, 0.5,
    std::numeric_limits<double>::quiet_NaN(), 0.3491, -0.3491, 7.0, -7.0, 2.0};

}  // namespace

TEST_CASE("systems flat program: summers of 1 to 5 inputs, signs, numbers, biases, clips equal "
          "run() bit for bit",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="sums">
      <summer name="s1"><input>in/a</input></summer>
      <summer name="s2"><input>in/a</input><input>in/b</input><bias>0.125</bias>
        <clipto><min>-1</min><max>1</max></clipto><output>out/s2</output></summer>
      <summer name="s3"><input>in/a</input><input>in/b</input><input>in/c</input>
        <output>out/s3a</output><output>out/s3b</output></summer>
      <summer name="s4"><input>in/a</input><input>in/b</input><input>in/c</input><input>in/d</input>
        <bias>-0.5</bias></summer>
      <summer name="s5"><input>in/a</input><input>in/b</input><input>in/c</input><input>in/d</input>
        <input>in/e</input></summer>
      <summer name="neg"><input>in/a</input><input>-in/b</input></summer>
      <summer name="num"><input>in/a</input><input>2.5</input></summer>
      <summer name="pbias"><input>in/a</input><bias>in/e</bias></summer>
      <summer name="pclip"><input>in/a</input><input>in/b</input>
        <clipto><min>in/lo</min><max>in/hi</max></clipto></summer>
      <summer name="cyc"><input>in/a</input><clipto type="cyclic"><min>-3</min><max>3</max></clipto></summer>
      <summer name="del"><input>in/a</input><delay type="frames">3</delay></summer>
      <summer name="many"><input>in/a</input><output>out/m1</output><output>out/m2</output>
        <output>out/m3</output></summer>
      <summer name="self"><input>fcs/self</input><input>in/a</input>
        <clipto><min>-100</min><max>100</max></clipto></summer>
    </channel>
  </flight_control>)";
  CHECK(compare_flat(xml, {"in/a", "in/b", "in/c", "in/d", "in/e", "in/lo", "in/hi"}, kSamples, 400) == 400);
}

TEST_CASE("systems flat program: pure_gain, scheduled_gain, aerosurface_scale (zero centered, "
          "linear, degenerate) equal run() bit for bit",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="gains">
      <pure_gain name="g1"><input>in/a</input><gain>-1</gain><output>out/g1</output></pure_gain>
      <pure_gain name="g2"><input>in/a</input><gain>in/k</gain></pure_gain>
      <pure_gain name="g3"><input>-in/a</input><gain>3</gain>
        <clipto><min>0</min><max>1</max></clipto></pure_gain>
      <pure_gain name="g4"><input>in/b</input></pure_gain>
      <scheduled_gain name="sg"><input>in/a</input>
        <table><independentVar>in/b</independentVar>
          <tableData>
            -1 0.5
             0 1
             1 2
          </tableData></table></scheduled_gain>
      <aerosurface_scale name="zc"><input>in/a</input>
        <range><min>-0.4887</min><max>0.4014</max></range><output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="zcg"><input>in/b</input><gain>0.5</gain>
        <domain><min>-2</min><max>3</max></domain>
        <range><min>-0.2</min><max>0.3</max></range><output>fcs/rudder-pos-deg</output>
      </aerosurface_scale>
      <aerosurface_scale name="zc0"><input>in/a</input>
        <domain><min>0</min><max>1</max></domain><range><min>-1</min><max>1</max></range>
      </aerosurface_scale>
      <aerosurface_scale name="lin"><input>fcs/elevator-pos-rad</input>
        <domain><min>-0.4887</min><max>0.4014</max></domain>
        <range><min>-1</min><max>1</max></range><zero_centered>0</zero_centered>
        <output>fcs/elevator-pos-norm</output>
      </aerosurface_scale>
      <aerosurface_scale name="linpg"><input>in/a</input><gain>in/k</gain>
        <range><min>0</min><max>10</max></range><zero_centered>false</zero_centered>
      </aerosurface_scale>
      <pure_gain name="left"><input>in/c</input><gain>0.2</gain>
        <output>fcs/left-aileron-pos-rad</output></pure_gain>
      <pure_gain name="right"><input>fcs/left-aileron-pos-rad</input><gain>-1</gain>
        <output>fcs/right-aileron-pos-rad</output></pure_gain>
    </channel>
  </flight_control>)";
  CHECK(compare_flat(xml, {"in/a", "in/b", "in/c", "in/k"}, kSamples, 400) == 400);
}

TEST_CASE("systems flat program: switches, channel rates and execute=, other components "
          "between flat ones equal run() bit for bit",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="fast">
      <switch name="sw1"><default value="1.0"/>
        <test logic="AND" value="in/a">in/a gt 0.0</test>
        <output>out/sw1</output></switch>
      <switch name="sw2"><default value="-in/b"/>
        <test logic="OR" value="2">in/a lt -1
          in/b ge 1.5</test>
        <test value="in/c">
          in/c ne 0
          <test logic="OR">in/a == 0.25
            in/b le -3</test>
        </test>
        <clipto><min>-1.5</min><max>1.5</max></clipto></switch>
      <switch name="sw3"><test value="4">in/a gt 100</test></switch>
      <lag_filter name="lag"><input>fcs/sw2</input><c1>20</c1></lag_filter>
      <summer name="after"><input>fcs/lag</input><input>fcs/sw1</input></summer>
    </channel>
    <channel name="slow" execrate="3">
      <pure_gain name="g"><input>fcs/after</input><gain>2</gain></pure_gain>
      <actuator name="act"><input>fcs/g</input><rate_limit>5</rate_limit>
        <clipto><min>-2</min><max>2</max></clipto><output>fcs/rudder-pos-rad</output></actuator>
      <aerosurface_scale name="sc"><input>fcs/act</input>
        <range><min>-1</min><max>1</max></range></aerosurface_scale>
    </channel>
    <channel name="switched" execute="in/on">
      <summer name="count"><input>fcs/count</input><bias>1</bias></summer>
      <integrator name="int"><input>in/a</input><c1>1</c1></integrator>
    </channel>
  </flight_control>)";
  CHECK(compare_flat(xml, {"in/a", "in/b", "in/c", "in/on"}, kSamples, 500) == 500);
  CHECK(compare_flat(xml, {"in/a", "in/b", "in/c", "in/on"}, kSamples, 100, true) == 100);
}

TEST_CASE("systems flat program: a skipped or switched-off channel's components do not run "
          "(counts 1 of 3 frames, 0 while off)",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="slow" execrate="3">
      <summer name="n"><input>fcs/n</input><bias>1</bias></summer>
    </channel>
    <channel name="off" execute="in/on">
      <summer name="m"><input>fcs/m</input><bias>1</bias></summer>
    </channel>
    <channel name="every">
      <summer name="e"><input>fcs/e</input><bias>1</bias></summer>
    </channel>
  </flight_control>)";
  FlatRig r(xml, true);
  for (int k = 0; k < 30; ++k) {
    r.at("in/on") = k < 10 ? 1.0 : 0.0;
    r.step(0.01);
  }
  CHECK(r.at("fcs/n") == 10.0);  // frames 3, 6, ... 30
  CHECK(r.at("fcs/m") == 10.0);  // the first 10 frames only
  CHECK(r.at("fcs/e") == 30.0);
  CHECK(r.at("simulation/channel-dt") == Approx(0.01).epsilon(1e-12));
}

TEST_CASE("systems flat program: surface triplets after outside writes of -rad, -deg and mag- "
          "(1e-15)",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="pitch">
      <aerosurface_scale name="elev"><input>in/a</input>
        <range><min>-0.35</min><max>0.35</max></range><output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
  </flight_control>)";
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (const bool flat : {true, false}) {
    INFO("flat " << flat);
    FlatRig r(xml, flat);
    r.at("in/a") = 0.5;
    r.step(0.01);
    CHECK(r.at("fcs/elevator-pos-rad") == Approx(0.175).epsilon(1e-15));
    CHECK(r.at("fcs/elevator-pos-deg") == Approx(0.175 * kDeg).epsilon(1e-15));
    CHECK(r.at("fcs/mag-elevator-pos-rad") == Approx(0.175).epsilon(1e-15));
    // Outside writes of a surface nothing here writes: -deg sets -rad and mag-, -rad sets -deg.
    r.at("fcs/rudder-pos-deg") = -10.0;
    r.step(0.01);
    CHECK(r.at("fcs/rudder-pos-rad") == Approx(-10.0 / kDeg).epsilon(1e-15));
    CHECK(r.at("fcs/mag-rudder-pos-rad") == Approx(10.0 / kDeg).epsilon(1e-15));
    r.at("fcs/rudder-pos-rad") = 0.2;
    r.step(0.01);
    CHECK(r.at("fcs/rudder-pos-deg") == Approx(0.2 * kDeg).epsilon(1e-15));
    CHECK(r.at("fcs/mag-rudder-pos-rad") == Approx(0.2).epsilon(1e-15));
    // mag- written from outside is restored from -rad, with nothing else changed.
    r.at("fcs/mag-rudder-pos-rad") = 5.0;
    r.at("fcs/mag-left-aileron-pos-rad") = 5.0;
    r.step(0.01);
    CHECK(r.at("fcs/mag-rudder-pos-rad") == Approx(0.2).epsilon(1e-15));
    CHECK(r.at("fcs/mag-left-aileron-pos-rad") == 0.0);
    // An outside -deg write of a surface a component writes loses to the component.
    r.at("fcs/elevator-pos-deg") = 3.0;
    r.step(0.01);
    CHECK(r.at("fcs/elevator-pos-rad") == Approx(0.175).epsilon(1e-15));
    CHECK(r.at("fcs/elevator-pos-deg") == Approx(0.175 * kDeg).epsilon(1e-15));
    // A flap (no mag-) written in degrees.
    r.at("fcs/flap-pos-deg") = 20.0;
    r.step(0.01);
    CHECK(r.at("fcs/flap-pos-rad") == Approx(20.0 / kDeg).epsilon(1e-15));
  }
}

namespace {

// Flies `xml` flat and not flat for `steps` steps as compare_flat() does, the inputs of step k
// written into both by set_inputs(k, flat, call), and in addition now and then gives every
// hidden state slot (frame counters, remembered surface values) a value of `kOdd`, writes a
// surface property from outside, evaluates without time or trims. Requires bit-identical value
// arrays after every step; returns the number of steps compared (and in *hidden_slots the number
// of hidden state slots perturbed).
int compare_flat_perturbed(const std::string& xml,
                           const std::function<void(int, FlatRig&, FlatRig&)>& set_inputs, int steps,
                           std::size_t* hidden_slots = nullptr) {
  FlatRig flat(xml, true);
  FlatRig call(xml, false);
  REQUIRE(flat.catalog.size() == call.catalog.size());
  std::vector<std::size_t> hidden;
  for (std::size_t i = 0; i < flat.v.size(); ++i) {
    if (flat.catalog.name(static_cast<fdm::PropertyIndex>(i)).rfind("systems/_state/", 0) == 0) hidden.push_back(i);
  }
  if (hidden_slots) *hidden_slots = hidden.size();
  const std::vector<std::string> surfaces = {"fcs/elevator-pos-deg", "fcs/rudder-pos-rad",
                                             "fcs/left-aileron-pos-deg", "fcs/flap-pos-rad",
                                             "fcs/mag-spoiler-pos-rad", "fcs/right-aileron-pos-rad",
                                             "fcs/mag-elevator-pos-rad"};
  const std::vector<double> kOdd = {0.5, -2.0, 0.0, -0.0, 1.0, 3.0, 2.999,
                                    std::numeric_limits<double>::quiet_NaN(), 1e300, -1e-300};
  int compared = 0;
  for (int k = 0; k < steps; ++k) {
    set_inputs(k, flat, call);
    if (k % 11 == 3) {
      for (std::size_t j = 0; j < hidden.size(); ++j) {
        flat.v[hidden[j]] = call.v[hidden[j]] = kOdd[(j + static_cast<std::size_t>(k)) % kOdd.size()];
      }
    }
    if (k % 13 == 5) {
      const std::string& s = surfaces[static_cast<std::size_t>(k) % surfaces.size()];
      flat.at(s) = call.at(s) = kOdd[static_cast<std::size_t>(k) % kOdd.size()];
    }
    const double dt = k % 7 == 6 ? 0.0 : 1.0 / 120.0;
    const bool trimming = k % 17 == 9;
    flat.step(dt, trimming);
    call.step(dt, trimming);
    const long d = first_difference(flat.v, call.v);
    INFO("step " << k << ", property " << (d >= 0 ? flat.catalog.name(static_cast<fdm::PropertyIndex>(d)) : ""));
    REQUIRE(d == -1);
    ++compared;
  }
  return compared;
}

// The same with `inputs` given samples of kSamples, each its own sequence.
int compare_flat_perturbed(const std::string& xml, const std::vector<std::string>& inputs, int steps) {
  return compare_flat_perturbed(
      xml,
      [&](int k, FlatRig& flat, FlatRig& call) {
        for (std::size_t j = 0; j < inputs.size(); ++j) {
          const double x = kSamples[(static_cast<std::size_t>(k) * 3 + j * 5) % kSamples.size()];
          flat.at(inputs[j]) = call.at(inputs[j]) = x;
        }
      },
      steps);
}

}  // namespace

TEST_CASE("systems flat program: execrate-1 channel headers and the surface sync equal the "
          "general path with any hidden state (frame counters, remembered surface values) and "
          "outside surface writes (bit for bit)",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="every">
      <summer name="s"><input>in/a</input><bias>1</bias></summer>
      <aerosurface_scale name="elev"><input>in/a</input>
        <range><min>-0.35</min><max>0.35</max></range><output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
    <channel name="every too">
      <pure_gain name="g"><input>in/b</input><gain>2</gain><output>fcs/rudder-pos-rad</output></pure_gain>
    </channel>
    <channel name="three" execrate="3">
      <summer name="t"><input>fcs/t</input><bias>1</bias></summer>
    </channel>
  </flight_control>)";
  // Every hidden state slot (channel frame counters, remembered -rad/-deg of each surface) and
  // the outside-writable surface properties get values of `kOdd` now and then.
  std::size_t hidden = 0;
  const int compared = compare_flat_perturbed(
      xml,
      [](int k, FlatRig& flat, FlatRig& call) {
        const double a = kSamples[static_cast<std::size_t>(k) % kSamples.size()];
        flat.at("in/a") = call.at("in/a") = a;
        flat.at("in/b") = call.at("in/b") = k % 5 == 0 ? a : 0.125;
      },
      400, &hidden);
  REQUIRE(hidden >= 17);  // 7 surfaces x 2 + 3 channel counters
  CHECK(compared == 400);
  // A frame counter below 0 (only an outside write makes one) holds an execrate-1 channel back
  // until it has counted up to 1: -2 -> -1, 0 (skipped), 1 (runs), in the flat path too.
  FlatRig r(R"(<flight_control name="t"><channel name="every">
      <summer name="e"><input>fcs/e</input><bias>1</bias></summer></channel></flight_control>)", true);
  for (std::size_t i = 0; i < r.v.size(); ++i) {
    if (r.catalog.name(static_cast<fdm::PropertyIndex>(i)).rfind("systems/_state/", 0) == 0) r.v[i] = -2.0;
  }
  r.step(0.01);
  r.step(0.01);
  CHECK(r.at("fcs/e") == 0.0);
  r.step(0.01);
  CHECK(r.at("fcs/e") == 1.0);
}


TEST_CASE("systems flat program: switches of one comparison with a number (each operator, "
          "either side, NaN and signed zeros) equal run() bit for bit",
          "[fdm][systems][flat]") {
  std::string body;
  const char* ops[] = {"==", "!=", "gt", "ge", "lt", "le", "eq", "ne", "&gt;", "&gt;=", "&lt;", "&lt;="};
  int n = 0;
  for (const char* op : ops) {
    for (const char* form : {"in/a %s 0.25", "0.0 %s in/a", "in/b %s -0.0", "-1 %s in/b"}) {
      char test[64];
      std::snprintf(test, sizeof test, form, op);
      const std::string i = std::to_string(n++);
      const char* value = n % 3 == 0 ? "-in/c" : n % 3 == 1 ? "in/c" : "2.5";
      const char* fallback = n % 2 == 0 ? "in/b" : "-0.5";
      body += "<switch name=\"sw" + i + "\"><default value=\"" + fallback + "\"/><test value=\"" +
              value + "\">" + test + "</test><output>out/sw" + i + "</output></switch>\n";
    }
  }
  const std::string xml = "<flight_control name=\"t\"><channel name=\"c\">\n" + body +
                          "</channel></flight_control>";
  CHECK(compare_flat(xml, {"in/a", "in/b", "in/c"}, kSamples, 400) == 400);
  CHECK(compare_flat_perturbed(xml, {"in/a", "in/b", "in/c"}, 200) == 200);
  // Real numbers (sw<4 * operator + form>): in/a = 0.5, in/b = 7, in/c = 3.
  FlatRig r(xml, true);
  r.at("in/a") = 0.5;
  r.at("in/b") = 7.0;
  r.at("in/c") = 3.0;
  r.step(0.01);
  CHECK(r.at("out/sw8") == -3.0);   // "in/a gt 0.25" holds: -in/c
  CHECK(r.at("out/sw9") == 7.0);    // "0.0 gt in/a" fails: the default in/b
  CHECK(r.at("out/sw16") == -0.5);  // "in/a lt 0.25" fails: the default -0.5
  CHECK(r.at("out/sw17") == -3.0);  // "0.0 lt in/a" holds: -in/c
  CHECK(r.at("out/sw2") == -0.5);   // "in/b == -0.0" fails for 7: the default -0.5
  r.at("in/b") = 0.0;
  r.step(0.01);
  CHECK(r.at("out/sw2") == -3.0);   // +0 == -0 holds: -in/c
}

TEST_CASE("systems flat program: surfaces written by one flat component (synced by it), by two "
          "components or a post function, grouped execrate-1 channels (more than four, "
          "channel-dt written, between other rates and execute=) equal run() bit for bit",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <function name="fcs/speedbrake-pos-deg" type="post"><product><property>in/c</property>
      <value>2</value></product></function>
    <channel name="a">
      <summer name="sum"><input>in/a</input><input>in/b</input>
        <clipto><min>-1</min><max>1</max></clipto></summer>
      <aerosurface_scale name="elev"><input>fcs/sum</input>
        <range><min>-0.35</min><max>0.3</max></range><output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="norm"><input>fcs/elevator-pos-rad</input>
        <domain><min>-0.35</min><max>0.3</max></domain><range><min>-1</min><max>1</max></range>
        <zero_centered>0</zero_centered></aerosurface_scale>
    </channel>
    <channel name="b">
      <pure_gain name="left"><input>in/c</input><gain>0.2</gain>
        <output>fcs/left-aileron-pos-rad</output></pure_gain>
      <pure_gain name="right"><input>fcs/left-aileron-pos-rad</input><gain>-1</gain>
        <output>fcs/right-aileron-pos-rad</output></pure_gain>
    </channel>
    <channel name="c">
      <pure_gain name="rud1"><input>in/a</input><gain>0.1</gain>
        <clipto><min>-0.3</min><max>0.3</max></clipto><output>fcs/rudder-pos-rad</output></pure_gain>
    </channel>
    <channel name="d">
      <summer name="rud2"><input>in/b</input><output>fcs/rudder-pos-rad</output></summer>
      <pure_gain name="spoil"><input>in/a</input><gain>0.3</gain>
        <clipto><min>-0.5</min><max>0.5</max></clipto><output>fcs/spoiler-pos-rad</output></pure_gain>
    </channel>
    <channel name="e">
      <pure_gain name="brake"><input>in/b</input><gain>0.4</gain><output>fcs/speedbrake-pos-rad</output></pure_gain>
      <summer name="dt"><input>simulation/channel-dt</input><output>out/dt</output></summer>
    </channel>
    <channel name="slow" execrate="2">
      <summer name="slowdt"><input>simulation/channel-dt</input></summer>
    </channel>
    <channel name="f">
      <summer name="fdt"><input>simulation/channel-dt</input></summer>
      <summer name="writes-dt"><input>in/a</input><output>simulation/channel-dt</output></summer>
    </channel>
    <channel name="g">
      <summer name="gdt"><input>simulation/channel-dt</input></summer>
    </channel>
    <channel name="on" execute="in/on">
      <summer name="ondt"><input>simulation/channel-dt</input></summer>
    </channel>
    <channel name="h">
      <summer name="hdt"><input>simulation/channel-dt</input></summer>
      <lag_filter name="lag"><input>fcs/hdt</input><c1>10</c1></lag_filter>
    </channel>
  </flight_control>)";
  const std::vector<std::string> inputs = {"in/a", "in/b", "in/c", "in/on"};
  CHECK(compare_flat(xml, inputs, kSamples, 400) == 400);
  CHECK(compare_flat_perturbed(xml, inputs, 400) == 400);
  // Real numbers: channel-dt as each channel starts (a channel writing it cuts the group).
  FlatRig r(xml, true);
  r.at("in/a") = 0.5;
  r.at("in/b") = 0.25;
  r.at("in/c") = -1.0;
  r.at("in/on") = 1.0;
  r.step(0.01);
  r.step(0.01);  // the execrate-2 channel's frame
  CHECK(r.at("out/dt") == 0.01);
  CHECK(r.at("fcs/slowdt") == 0.02);
  CHECK(r.at("fcs/fdt") == 0.01);
  CHECK(r.at("fcs/gdt") == 0.01);  // its header stores dt again after "writes-dt" (in/a)
  CHECK(r.at("fcs/ondt") == 0.01);
  CHECK(r.at("fcs/hdt") == 0.01);
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  CHECK(r.at("fcs/elevator-pos-rad") == Approx(0.3 * 0.75).epsilon(1e-15));
  CHECK(r.at("fcs/elevator-pos-deg") == Approx(0.3 * 0.75 * kDeg).epsilon(1e-15));
  CHECK(r.at("fcs/mag-right-aileron-pos-rad") == Approx(0.2).epsilon(1e-15));
  CHECK(r.at("fcs/rudder-pos-rad") == 0.25);  // rud2 writes it after rud1
  CHECK(r.at("fcs/speedbrake-pos-rad") == Approx(-2.0 / kDeg).epsilon(1e-15));  // the post function
}

TEST_CASE("systems flat program: a surface's only writer syncs it as the sync after the channels "
          "would, also when -rad equals the remembered -rad and -deg does not (1e-15)",
          "[fdm][systems][flat]") {
  const std::string xml = R"(<flight_control name="t">
    <channel name="pitch">
      <pure_gain name="elev"><input>in/a</input><gain>0.1</gain><output>fcs/elevator-pos-rad</output></pure_gain>
      <pure_gain name="after"><input>fcs/elevator-pos-rad</input><gain>1</gain></pure_gain>
    </channel>
  </flight_control>)";
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  FlatRig flat(xml, true);
  FlatRig call(xml, false);
  std::vector<std::size_t> hidden;
  for (std::size_t i = 0; i < flat.v.size(); ++i) {
    if (flat.catalog.name(static_cast<fdm::PropertyIndex>(i)).rfind("systems/_state/", 0) == 0) hidden.push_back(i);
  }
  REQUIRE(hidden.size() == 15);  // 7 surfaces x (-rad, -deg), the channel's counter
  for (FlatRig* r : {&flat, &call}) {
    r->at("in/a") = 1.0;
    r->step(0.01);
    // Every surface's -rad, -deg and remembered pair (x, 1), consistent for the sync before
    // the channels; for the elevator x is the -rad the gain writes next, its -deg (x in
    // degrees) is not 1, so -deg wins in the sync after them: -rad = (x * deg) / deg.
    for (std::size_t j = 0; j + 1 < hidden.size(); j += 2) {
      r->v[hidden[j]] = 0.1;
      r->v[hidden[j + 1]] = 1.0;
    }
    for (const char* s : {"left-aileron", "right-aileron", "elevator", "rudder", "flap",
                          "speedbrake", "spoiler"}) {
      r->at(std::string("fcs/") + s + "-pos-rad") = 0.1;
      r->at(std::string("fcs/") + s + "-pos-deg") = 1.0;
    }
    r->step(0.01);
    CHECK(r->at("fcs/after") == 0.1);  // the channel read -rad before the sync
    CHECK(r->at("fcs/elevator-pos-rad") == Approx(0.1).epsilon(1e-15));
    CHECK(r->at("fcs/elevator-pos-deg") == Approx(0.1 * kDeg).epsilon(1e-15));
    CHECK(r->at("fcs/mag-elevator-pos-rad") == Approx(0.1).epsilon(1e-15));
  }
  CHECK(first_difference(flat.v, call.v) == -1);
}
