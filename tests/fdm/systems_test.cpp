// Tests of the FCS / systems machinery (systems/systems.hpp) with real numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"
#include "systems_rig.hpp"

using Catch::Matchers::Contains;
using fdm::internal::Systems;

namespace {

constexpr double kPi = 3.14159265358979323846;

using Rig = systems_test::SystemsRig;

}  // namespace

TEST_CASE("systems: summer sums inputs with sign and bias, writes name and outputs", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <summer name="My Summer">
      <input>a/x</input>
      <input>-a/y</input>
      <input>2.5</input>
      <bias>0.25</bias>
      <output>a/out1</output>
      <output>a/out2</output>
    </summer>)");
  r["a/x"] = 1.0;
  r["a/y"] = 4.0;
  r.step(0.01);
  CHECK(r["fcs/my-summer"] == Approx(1.0 - 4.0 + 2.5 + 0.25));
  CHECK(r["a/out1"] == Approx(-0.25));
  CHECK(r["a/out2"] == Approx(-0.25));
  CHECK(r.systems.component_count() == 1);
  CHECK(r.systems.channel_names() == std::vector<std::string>{"c"});
}

TEST_CASE("systems: clipto with numbers, properties and cyclic wrap", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <pure_gain name="g1"><input>a/x</input><gain>2</gain>
      <clipto><min>-1</min><max>a/max</max></clipto></pure_gain>
    <pure_gain name="g2"><input>a/x</input><gain>1</gain>
      <clipto><min>-a/max</min><max>1</max></clipto></pure_gain>
    <pure_gain name="heading"><input>a/h</input>
      <clipto type="cyclic"><min>-180</min><max>180</max></clipto></pure_gain>)");
  r["a/max"] = 3.0;
  r["a/x"] = 5.0;
  r["a/h"] = 190.0;
  r.step(0.01);
  CHECK(r["fcs/g1"] == Approx(3.0));
  CHECK(r["fcs/g2"] == Approx(1.0));
  CHECK(r["fcs/heading"] == Approx(-170.0));
  r["a/x"] = -5.0;
  r["a/h"] = -190.0;
  r.step(0.01);
  CHECK(r["fcs/g1"] == Approx(-1.0));
  CHECK(r["fcs/g2"] == Approx(-3.0));
  CHECK(r["fcs/heading"] == Approx(170.0));
  r["a/h"] = 540.0;
  r.step(0.01);
  CHECK(r["fcs/heading"] == Approx(-180.0));
}

TEST_CASE("systems: pure_gain with a property gain, scheduled_gain, aerosurface_scale", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <pure_gain name="pg"><input>a/x</input><gain>-a/k</gain></pure_gain>
    <scheduled_gain name="sg"><input>a/x</input><gain>2</gain>
      <table><independentVar>a/q</independentVar>
        <tableData>
          0   1.0
          10  0.5
        </tableData></table></scheduled_gain>
    <aerosurface_scale name="as"><input>a/x</input>
      <domain><min>-1</min><max>1</max></domain>
      <range><min>-0.35</min><max>0.25</max></range></aerosurface_scale>
    <aerosurface_scale name="asl"><input>a/x</input>
      <zero_centered>false</zero_centered>
      <domain><min>0</min><max>2</max></domain>
      <range><min>10</min><max>30</max></range>
      <gain>0.5</gain></aerosurface_scale>)");
  r["a/k"] = 3.0;
  r["a/x"] = 0.5;
  r["a/q"] = 5.0;  // table 0.75
  r.step(0.01);
  CHECK(r["fcs/pg"] == Approx(-1.5));
  CHECK(r["fcs/sg"] == Approx(2.0 * 0.75 * 0.5));
  CHECK(r["fcs/as"] == Approx(0.125));
  CHECK(r["fcs/asl"] == Approx(0.5 * (10.0 + 0.25 * 20.0)));
  r["a/x"] = -0.5;
  r.step(0.01);
  CHECK(r["fcs/as"] == Approx(-0.175));
}

TEST_CASE("systems: switch picks the first passing test, else the default", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <switch name="sw">
      <default value="-1"/>
      <test logic="AND" value="10">
        a/mode == 1
        a/speed gt 50
      </test>
      <test logic="OR" value="-a/v">
        a/mode == 2
        a/mode == 3
      </test>
      <test value="99">
        a/mode ge 1
      </test>
    </switch>)");
  r["a/v"] = 7.0;
  r.step(0.01);
  CHECK(r["fcs/sw"] == -1.0);
  r["a/mode"] = 1;
  r["a/speed"] = 40;
  r.step(0.01);
  CHECK(r["fcs/sw"] == 99.0);
  r["a/speed"] = 60;
  r.step(0.01);
  CHECK(r["fcs/sw"] == 10.0);
  r["a/mode"] = 3;
  r.step(0.01);
  CHECK(r["fcs/sw"] == -7.0);
}

TEST_CASE("systems: deadband and fcs_function", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <deadband name="db"><input>a/x</input><width>2</width><gain>3</gain></deadband>
    <fcs_function name="ff">
      <function><product><property>a/x</property><value>4</value></product></function>
    </fcs_function>)");
  r["a/x"] = 2.5;
  r.step(0.01);
  CHECK(r["fcs/db"] == Approx(4.5));
  CHECK(r["fcs/ff"] == Approx(10.0));
  r["a/x"] = -0.5;
  r.step(0.01);
  CHECK(r["fcs/db"] == 0.0);
  r["a/x"] = -3;
  r.step(0.01);
  CHECK(r["fcs/db"] == Approx(-6.0));
}

TEST_CASE("systems: first-order filter step responses match the analytic solution (tol 1e-3)",
          "[fdm][systems]") {
  // JSBSim filters output 0 on their first run; the input step then enters between the first
  // and the second run, i.e. at t = dt/2 for a Tustin filter.
  Rig r;
  r.channel(R"(
    <lag_filter name="lag"><input>a/x</input><c1>5</c1></lag_filter>
    <washout_filter name="wo"><input>a/x</input><c1>2</c1></washout_filter>
    <lead_lag_filter name="ll"><input>a/x</input><c1>1</c1><c2>2</c2><c3>1</c3><c4>4</c4></lead_lag_filter>)");
  const double dt = 1.0 / 120.0;
  r["a/x"] = 1.0;
  r.step(dt);
  CHECK(r["fcs/lag"] == 0.0);
  CHECK(r["fcs/wo"] == 0.0);
  double max_err_lag = 0, max_err_wo = 0, max_err_ll = 0;
  for (int k = 1; k <= 360; ++k) {
    r.step(dt);
    const double t = (k - 0.5) * dt;
    max_err_lag = std::max(max_err_lag, std::fabs(r["fcs/lag"] - (1.0 - std::exp(-5.0 * t))));
    max_err_wo = std::max(max_err_wo, std::fabs(r["fcs/wo"] - std::exp(-2.0 * t)));
    if (k > 1) {
      max_err_ll = std::max(max_err_ll, std::fabs(r["fcs/ll"] - (0.5 + 0.5 * std::exp(-4.0 * t))));
    }
  }
  CHECK(max_err_lag < 1e-3);
  CHECK(max_err_wo < 1e-3);
  CHECK(max_err_ll < 1e-3);
  CHECK(r["fcs/lag"] == Approx(1.0).margin(1e-6));  // 3 s = 15 time constants
}

TEST_CASE("systems: second-order filter step response matches the analytic solution (tol 2e-3)",
          "[fdm][systems]") {
  // wn^2 / (s^2 + 2 zeta wn s + wn^2), wn = 10 rad/s, zeta = 0.5.
  Rig r;
  r.channel(R"(
    <second_order_filter name="so"><input>a/x</input>
      <c1>0</c1><c2>0</c2><c3>100</c3><c4>1</c4><c5>10</c5><c6>100</c6>
    </second_order_filter>)");
  const double dt = 1.0 / 480.0, wn = 10.0, zeta = 0.5;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  r["a/x"] = 1.0;
  r.step(dt);
  double max_err = 0, peak = 0;
  for (int k = 1; k <= 960; ++k) {
    r.step(dt);
    const double t = (k - 0.5) * dt;
    const double y = 1.0 - std::exp(-zeta * wn * t) *
                               (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    max_err = std::max(max_err, std::fabs(r["fcs/so"] - y));
    peak = std::max(peak, r["fcs/so"]);
  }
  CHECK(max_err < 2e-3);
  // Overshoot of a zeta = 0.5 system: exp(-pi zeta / sqrt(1 - zeta^2)) = 16.3 %.
  CHECK(peak == Approx(1.163).margin(2e-3));
}

TEST_CASE("systems: pid integrates and differentiates with JSBSim's schemes", "[fdm][systems]") {
  const double dt = 0.01;
  SECTION("rect integration, kp, trigger holds and resets") {
    Rig r;
    r.channel(R"(
      <pid name="p"><input>a/e</input><kp>2</kp><ki type="rect">0.5</ki><trigger>a/hold</trigger></pid>)");
    r["a/e"] = 3.0;
    for (int k = 1; k <= 100; ++k) r.step(dt);
    CHECK(r["fcs/p"] == Approx(2 * 3.0 + 0.5 * 3.0 * dt * 100));  // 6 + 1.5
    r["a/hold"] = 1.0;
    for (int k = 1; k <= 50; ++k) r.step(dt);
    CHECK(r["fcs/p"] == Approx(7.5));
    r["a/hold"] = -1.0;
    r.step(dt);
    CHECK(r["fcs/p"] == Approx(6.0));
  }
  SECTION("default ab2, derivative from the input difference") {
    Rig r;
    r.channel(R"(<pid name="p"><input>a/e</input><ki>1</ki><kd>0.1</kd></pid>)");
    r["a/e"] = 1.0;
    r.step(dt);  // I = dt * (1.5*1 - 0.5*0), D = (1 - 0)/dt
    CHECK(r["fcs/p"] == Approx(1.5 * dt + 0.1 * (1.0 / dt)));
    r.step(dt);  // I += dt * (1.5 - 0.5), D = 0
    CHECK(r["fcs/p"] == Approx(2.5 * dt));
  }
  SECTION("standard form with pvdot, and initial-integrator-value") {
    Rig r;
    r.channel(R"(<pid name="p" type="standard"><input>a/e</input><kp>2</kp><ki type="trap">1</ki>
                 <kd>0.5</kd><pvdot>a/edot</pvdot></pid>)");
    r["a/e"] = 1.0;
    r["a/edot"] = 4.0;
    r["fcs/p/initial-integrator-value"] = 0.3;
    r.step(dt);  // I = 0.3 + dt * 0.5 * (1 + 0)
    CHECK(r["fcs/p"] == Approx(2.0 * (1.0 + 0.3 + 0.5 * dt + 0.5 * 4.0)));
  }
}

TEST_CASE("systems: integrator is trapezoidal by default and obeys its trigger", "[fdm][systems]") {
  Rig r;
  r.channel(R"(<integrator name="i"><input>a/x</input><c1>2</c1><trigger>a/t</trigger></integrator>)");
  const double dt = 0.01;
  r["a/x"] = 1.0;
  for (int k = 1; k <= 200; ++k) r.step(dt);
  // trapezoid from an input of 0 before the first run: 2 * dt * (N - 1/2)
  CHECK(r["fcs/i"] == Approx(2 * dt * (200 - 0.5)));
  r["a/t"] = 1;
  r.step(dt);
  CHECK(r["fcs/i"] == Approx(2 * dt * (200 - 0.5)));
  r["a/t"] = -1;
  r.step(dt);
  CHECK(r["fcs/i"] == 0.0);
}

TEST_CASE("systems: actuator rate limits, lag, bias, deadband, hysteresis", "[fdm][systems]") {
  const double dt = 0.01;
  SECTION("symmetric and sensed rate limits") {
    Rig r;
    r.channel(R"(
      <actuator name="a1"><input>a/x</input><rate_limit>2</rate_limit></actuator>
      <actuator name="a2"><input>a/x</input><rate_limit sense="incr">2</rate_limit>
        <rate_limit sense="decr">a/down</rate_limit></actuator>)");
    r["a/down"] = 0.5;
    r.step(dt);  // first run passes the input (0) through
    r["a/x"] = 1.0;
    for (int k = 1; k <= 30; ++k) {
      r.step(dt);
      CHECK(r["fcs/a1"] == Approx(std::min(1.0, 2.0 * dt * k)));
    }
    for (int k = 1; k <= 30; ++k) r.step(dt);
    CHECK(r["fcs/a2"] == Approx(1.0));
    r["a/x"] = 0.0;
    for (int k = 1; k <= 40; ++k) r.step(dt);
    CHECK(r["fcs/a1"] == Approx(0.2).margin(1e-12));
    CHECK(r["fcs/a2"] == Approx(1.0 - 0.5 * dt * 40));
  }
  SECTION("lag follows 1 - exp(-t/tau), bias adds (tol 1e-3)") {
    Rig r;
    r.channel(R"(<actuator name="act"><input>a/x</input><lag>10</lag><bias>0.1</bias></actuator>)");
    const double h = dt / 2;
    r.step(h);
    CHECK(r["fcs/act"] == Approx(0.1));
    r["a/x"] = 1.0;
    double max_err = 0;
    for (int k = 1; k <= 200; ++k) {
      r.step(h);
      const double t = (k - 0.5) * h;
      max_err = std::max(max_err, std::fabs(r["fcs/act"] - 0.1 - (1.0 - std::exp(-10.0 * t))));
    }
    CHECK(max_err < 1e-3);
  }
  SECTION("deadband and hysteresis") {
    Rig r;
    r.channel(R"(
      <actuator name="db"><input>a/x</input><deadband_width>0.2</deadband_width></actuator>
      <actuator name="hy"><input>a/x</input><hysteresis_width>0.4</hysteresis_width></actuator>)");
    r["a/x"] = 0.05;
    r.step(dt);
    CHECK(r["fcs/db"] == 0.0);
    CHECK(r["fcs/hy"] == Approx(0.05));
    r["a/x"] = 0.5;
    r.step(dt);
    CHECK(r["fcs/db"] == Approx(0.4));
    CHECK(r["fcs/hy"] == Approx(0.3));  // moves to input - width/2
    r["a/x"] = 0.2;
    r.step(dt);
    CHECK(r["fcs/hy"] == Approx(0.3));  // inside the band: holds
    r["a/x"] = -0.5;
    r.step(dt);
    CHECK(r["fcs/db"] == Approx(-0.4));
    CHECK(r["fcs/hy"] == Approx(-0.3));
  }
}

TEST_CASE("systems: actuator failures and saturation", "[fdm][systems]") {
  Rig r;
  r.channel(R"(<actuator name="Elevator Act"><input>a/x</input>
      <clipto><min>-0.3</min><max>0.4</max></clipto><output>fcs/elevator-pos-rad</output></actuator>)");
  r["a/x"] = 0.2;
  r.step(0.01);
  CHECK(r["fcs/elevator-act"] == Approx(0.2));
  CHECK(r["fcs/elevator-act/saturated"] == 0.0);
  CHECK(r["fcs/elevator-pos-deg"] == Approx(0.2 * 180 / kPi));
  CHECK(r["fcs/mag-elevator-pos-rad"] == Approx(0.2));
  r["a/x"] = 0.9;
  r.step(0.01);
  CHECK(r["fcs/elevator-act"] == Approx(0.4));
  CHECK(r["fcs/elevator-act/saturated"] == 1.0);
  r["fcs/elevator-act/malfunction/fail_stuck"] = 1;
  r["a/x"] = -0.1;
  r.step(0.01);
  CHECK(r["fcs/elevator-act"] == Approx(0.4));
  r["fcs/elevator-act/malfunction/fail_stuck"] = 0;
  r["fcs/elevator-act/malfunction/fail_hardover"] = 1;
  r.step(0.01);
  CHECK(r["fcs/elevator-act"] == Approx(-0.3));
  CHECK(r["fcs/elevator-pos-rad"] == Approx(-0.3));
  CHECK(r["fcs/mag-elevator-pos-rad"] == Approx(0.3));
  r["fcs/elevator-act/malfunction/fail_hardover"] = 0;
  r["fcs/elevator-act/malfunction/fail_zero"] = 1;
  r.step(0.01);
  CHECK(r["fcs/elevator-act"] == 0.0);
}

TEST_CASE("systems: kinematic traverses detents at their rates", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <kinematic name="flaps"><input>a/cmd</input>
      <traverse>
        <setting><position>0</position><time>0</time></setting>
        <setting><position>10</position><time>2</time></setting>
        <setting><position>30</position><time>4</time></setting>
      </traverse>
      <output>fcs/flap-pos-deg</output>
    </kinematic>
    <kinematic name="raw"><input>a/raw</input><noscale/>
      <traverse>
        <setting><position>-1</position><time>0</time></setting>
        <setting><position>1</position><time>1</time></setting>
      </traverse>
    </kinematic>)");
  const double dt = 0.1;
  r["a/cmd"] = 1.0;  // normalised: 30 deg
  r["a/raw"] = 5.0;  // clamps to 1
  for (int k = 0; k < 10; ++k) r.step(dt);
  CHECK(r["fcs/flaps"] == Approx(5.0));   // 5 deg/s in the first interval
  CHECK(r["fcs/raw"] == Approx(1.0));     // from 0 to 1 at 2/s takes 0.5 s
  for (int k = 0; k < 10; ++k) r.step(dt);
  CHECK(r["fcs/flaps"] == Approx(10.0));
  for (int k = 0; k < 20; ++k) r.step(dt);
  CHECK(r["fcs/flaps"] == Approx(20.0));  // 5 deg/s in the second interval too
  CHECK(r["fcs/flap-pos-rad"] == Approx(20.0 * kPi / 180));
  for (int k = 0; k < 30; ++k) r.step(dt);
  CHECK(r["fcs/flaps"] == Approx(30.0));
  r["a/cmd"] = 0.0;
  r.step(0.0, true);  // trimming: jumps
  CHECK(r["fcs/flaps"] == 0.0);
}

TEST_CASE("systems: a kinematic with an <output> moves on from that property's value (gear down at the "
          "start), as JSBSim's FGKinemat",
          "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <kinematic name="Gear Control"><input>gear/gear-cmd-norm</input>
      <traverse>
        <setting><position>0</position><time>0</time></setting>
        <setting><position>1</position><time>5</time></setting>
      </traverse>
      <output>gear/gear-pos-norm</output>
    </kinematic>)");
  const double dt = 0.1;
  // The catalog's defaults: gear commanded and standing down (JSBSim's FGFCS), so the gear stays
  // down; a kinematic starting from its own 0 lowered it over 5 s (JSBSim's c310 then sat on its
  // cabin for the first half second of JSBSim's c3105 take-off script).
  CHECK(r["gear/gear-cmd-norm"] == 1.0);
  CHECK(r["gear/gear-pos-norm"] == 1.0);
  r.step(dt);
  CHECK(r["gear/gear-pos-norm"] == 1.0);
  CHECK(r["fcs/gear-control"] == 1.0);
  r["gear/gear-cmd-norm"] = 0.0;  // retract: 0.2 per second
  for (int k = 0; k < 10; ++k) r.step(dt);
  CHECK(r["gear/gear-pos-norm"] == Approx(0.8));
  r["gear/gear-pos-norm"] = 0.3;  // written from outside: the travel goes on from there
  r.step(dt);
  CHECK(r["gear/gear-pos-norm"] == Approx(0.28));
}

TEST_CASE("systems: an fcs_function with an <input> is the function times the input, as JSBSim's "
          "FGFCSFunction",
          "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <fcs_function name="fcs/hdot-command">
      <input>a/error</input>
      <function><quotient><difference><value>25.7</value>
        <quotient><property>a/h</property><value>833.33</value></quotient></difference>
        <value>100.0</value></quotient></function>
    </fcs_function>
    <fcs_function name="plain"><function><property>a/h</property></function></fcs_function>
    <fcs_function name="negated"><input>-a/error</input>
      <function><value>2</value></function></fcs_function>)");
  r["a/h"] = 1000.0;
  r["a/error"] = -35.4;
  r.step(0.01);
  // c310 autopilot at 1000 ft with the altitude error clipped at 100 ft: 24.5 ft/s (its comment)
  CHECK(r["fcs/hdot-command"] == Approx(-35.4 * (25.7 - 1000.0 / 833.33) / 100.0).epsilon(1e-12));
  CHECK(r["fcs/plain"] == 1000.0);
  CHECK(r["fcs/negated"] == Approx(70.8));
  r["a/error"] = 100.0;
  r.step(0.01);
  CHECK(r["fcs/hdot-command"] == Approx(24.4999).epsilon(1e-4));
}

TEST_CASE("systems: sensor quantizes, biases, drifts, delays and fails", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <sensor name="s"><input>a/x</input>
      <quantization name="s-count"><bits>4</bits><min>0</min><max>16</max></quantization>
      <bias>0.5</bias><gain>2</gain></sensor>
    <sensor name="d"><input>a/x</input><drift_rate>0.1</drift_rate><delay type="frames">3</delay></sensor>)");
  const double dt = 0.01;
  r["a/x"] = 1.6;
  r.step(dt);
  // gain then bias: 1.6 * 2 + 0.5 = 3.7, quantized to steps of 16/2^4 = 1
  CHECK(r["fcs/s"] == 3.0);
  CHECK(r["fcs/s-count"] == 3.0);
  r["a/x"] = 100;
  r.step(dt);
  CHECK(r["fcs/s"] == 16.0);
  r["fcs/s/malfunction/fail_low"] = 1;
  r.step(dt);
  CHECK(r["fcs/s"] == 0.0);  // -inf clamps to min in quantization
  // d: drift 0.1/s; delay of 3 frames outputs the value of 2 frames ago (JSBSim's ring)
  Rig q;
  q.channel(R"(<sensor name="d"><input>a/x</input><drift_rate>0.1</drift_rate>
               <delay type="frames">3</delay></sensor>)");
  std::vector<double> out;
  for (int k = 1; k <= 5; ++k) {
    q["a/x"] = k;
    q.step(dt);
    out.push_back(q["fcs/d"]);
  }
  CHECK(out[0] == 0.0);
  CHECK(out[1] == 0.0);
  CHECK(out[2] == Approx(1.0 + 0.1 * dt * 1));
  CHECK(out[4] == Approx(3.0 + 0.1 * dt * 3));
}

TEST_CASE("systems: sensor noise statistics (uniform bound, gaussian sigma within 3 %)", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <sensor name="u"><input>a/x</input><noise variation="ABSOLUTE" distribution="UNIFORM">0.2</noise></sensor>
    <sensor name="g"><input>a/x</input><noise variation="ABSOLUTE" distribution="GAUSSIAN">0.5</noise></sensor>
    <sensor name="p"><input>a/x</input><noise variation="PERCENT">0.1</noise></sensor>)");
  r.rng.state = 12345;
  r["a/x"] = 10.0;
  double max_u = 0, max_p = 0, sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    r.step(0.01);
    max_u = std::max(max_u, std::fabs(r["fcs/u"] - 10.0));
    max_p = std::max(max_p, std::fabs(r["fcs/p"] - 10.0));
    const double e = r["fcs/g"] - 10.0;
    sum += e;
    sum2 += e * e;
  }
  CHECK(max_u <= 0.2);
  CHECK(max_u > 0.19);
  CHECK(max_p <= 1.0);
  CHECK(max_p > 0.95);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::fabs(mean) < 0.02);
  CHECK(sigma == Approx(0.5).epsilon(0.03));
}

TEST_CASE("systems: delay in seconds uses the nominal step (JSBSim frames semantics)", "[fdm][systems]") {
  Rig r;
  // 0.025 s at 120 Hz = 3 frames -> the value of 2 frames earlier.
  r.channel(R"(<pure_gain name="d"><input>a/x</input><gain>1</gain><delay>0.025</delay></pure_gain>)");
  std::vector<double> out;
  for (int k = 1; k <= 6; ++k) {
    r["a/x"] = k;
    r.step(1.0 / 120);
    out.push_back(r["fcs/d"]);
  }
  CHECK(out == std::vector<double>{0, 0, 1, 2, 3, 4});
  r["a/x"] = 42;
  r.step(0.0, true);  // trimming fills the ring
  r.step(1.0 / 120);
  CHECK(r["fcs/d"] == 42.0);
}

TEST_CASE("systems: channels run every execrate-th frame with the channel step", "[fdm][systems]") {
  Rig r;
  r.channel(R"(<integrator name="i"><input>a/x</input><c1 type="rect">1</c1></integrator>
               <summer name="runs"><input>fcs/runs</input><input>1</input></summer>)",
            3);
  const double dt = 0.01;
  r["a/x"] = 1.0;
  r.step(dt);
  r.step(dt);
  CHECK(r["fcs/runs"] == 0.0);  // JSBSim: a rate-3 channel first runs on frame 3
  r.step(dt);
  CHECK(r["fcs/runs"] == 1.0);
  CHECK(r["fcs/i"] == Approx(3 * dt));
  CHECK(r["simulation/channel-dt"] == Approx(3 * dt));
  for (int k = 0; k < 6; ++k) r.step(dt);
  CHECK(r["fcs/runs"] == 3.0);
  CHECK(r["fcs/i"] == Approx(9 * dt));
  r.step(0.0, true);  // trimming runs every channel
  CHECK(r["fcs/runs"] == 4.0);
  CHECK(r["fcs/i"] == Approx(9 * dt));  // the integral holds while trimming
}

TEST_CASE("systems: execute= switches a channel off", "[fdm][systems]") {
  Rig r;
  r.load(R"(<autopilot name="ap">
    <channel name="on-off" execute="ap/enabled">
      <summer name="n"><input>fcs/n</input><input>1</input></summer>
    </channel></autopilot>)");
  r.step(0.01);
  CHECK(r["fcs/n"] == 0.0);
  r["ap/enabled"] = 1;
  r.step(0.01);
  r.step(0.01);
  CHECK(r["fcs/n"] == 2.0);
}

TEST_CASE("systems: trimming settles filters and passes actuators through", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <lag_filter name="lag"><input>a/x</input><c1>1</c1></lag_filter>
    <lead_lag_filter name="ll"><input>a/x</input><c1>1</c1><c2>3</c2><c3>1</c3><c4>2</c4></lead_lag_filter>
    <washout_filter name="wo"><input>a/x</input><c1>1</c1></washout_filter>
    <actuator name="act"><input>a/x</input><lag>2</lag><rate_limit>0.1</rate_limit></actuator>)");
  r["a/x"] = 0.7;
  r.step(0.0, true);
  CHECK(r["fcs/lag"] == Approx(0.7));
  CHECK(r["fcs/ll"] == Approx(0.7 * 1.5));
  CHECK(r["fcs/wo"] == 0.0);
  CHECK(r["fcs/act"] == Approx(0.7));
  // After trim the states hold the steady state: a step with the same input stays put.
  r.step(0.01);
  CHECK(r["fcs/lag"] == Approx(0.7));
  CHECK(r["fcs/ll"] == Approx(1.05));
  CHECK(r["fcs/wo"] == Approx(0.0).margin(1e-12));
  CHECK(r["fcs/act"] == Approx(0.7));
}

TEST_CASE("systems: waypoint heading and distance, angle", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <waypoint_heading name="hdg" unit="DEG">
      <target_latitude unit="DEG">a/tlat</target_latitude>
      <target_longitude unit="DEG">a/tlon</target_longitude>
      <source_latitude unit="DEG">a/slat</source_latitude>
      <source_longitude unit="DEG">a/slon</source_longitude>
    </waypoint_heading>
    <waypoint_distance name="dist" unit="M">
      <target_latitude unit="DEG">a/tlat</target_latitude>
      <target_longitude unit="DEG">a/tlon</target_longitude>
      <source_latitude unit="DEG">a/slat</source_latitude>
      <source_longitude unit="DEG">a/slon</source_longitude>
    </waypoint_distance>
    <angle name="ang" unit="DEG">
      <target_angle unit="DEG">a/t</target_angle>
      <source_angle unit="RAD">a/s</source_angle>
    </angle>)");
  r["a/tlon"] = 1.0;  // one degree east along the equator
  r["a/t"] = 350.0;
  r["a/s"] = 10.0 * kPi / 180;
  r.step(0.01);
  CHECK(r["fcs/hdg"] == Approx(90.0));
  // WGS-84 equatorial radius 6378137 m: 1 degree of arc = 111319.49 m
  CHECK(r["fcs/dist"] == Approx(6378137.0 * kPi / 180).epsilon(1e-6));
  CHECK(r["fcs/ang"] == Approx(-20.0));
  r["a/tlon"] = -1.0;
  r.step(0.01);
  CHECK(r["fcs/hdg"] == Approx(270.0));
  r["a/tlon"] = 0.0;
  r["a/tlat"] = -0.5;
  r.step(0.01);
  CHECK(r["fcs/hdg"] == Approx(180.0));
}

TEST_CASE("systems: waypoint heading and distance away from the equator read the latitudes as given, as "
          "JSBSim 2020.3 (the c310's first waypoint)",
          "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <waypoint_heading name="hdg" unit="RAD">
      <target_latitude unit="RAD">a/tlat</target_latitude>
      <target_longitude unit="RAD">a/tlon</target_longitude>
      <source_latitude unit="RAD">a/slat</source_latitude>
      <source_longitude unit="RAD">a/slon</source_longitude>
    </waypoint_heading>
    <waypoint_distance name="dist" unit="FT">
      <target_latitude unit="RAD">a/tlat</target_latitude>
      <target_longitude unit="RAD">a/tlon</target_longitude>
      <source_latitude unit="RAD">a/slat</source_latitude>
      <source_longitude unit="RAD">a/slon</source_longitude>
    </waypoint_distance>)");
  // JSBSim 2020.3's guidance/wp-heading-rad and guidance/wp-distance for these inputs (its c310
  // flying JSBSim's c3105 script, 1 s after the start at Ellington): 3.76955379888503561 rad and
  // 55871.2495380349283 ft. (Converting the source latitude to a geocentric one, as libfdm did,
  // gave 5.14 rad and 36 000 ft: the autopilot turned to 281 deg where JSBSim's turns to 208.)
  r["a/slat"] = 0.519399329037604329;
  r["a/slon"] = -1.66092231939014368;
  r["a/tlat"] = 0.517238;
  r["a/tlon"] = -1.662727;
  r.step(0.01);
  CHECK(r["fcs/hdg"] == Approx(3.76955379888503561).epsilon(1e-12));
  CHECK(r["fcs/dist"] == Approx(55871.2495380349283).epsilon(1e-9));
}

TEST_CASE("systems: distributor inclusive and exclusive", "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <distributor name="ex" type="exclusive">
      <case><test>a/m == 1</test><property value="1">a/out1</property></case>
      <case><test>a/m ge 1</test><property value="2">a/out1</property>
                                 <property value="a/v">a/out2</property></case>
    </distributor>
    <distributor name="in" type="inclusive">
      <case><test>a/m ge 1</test><property value="3">a/in1</property></case>
      <case><test>a/m ge 1</test><property value="-a/v">a/in2</property></case>
      <case><property value="5">a/always</property></case>
    </distributor>)");
  r["a/v"] = 9;
  r["a/m"] = 1;
  r.step(0.01);
  CHECK(r["a/out1"] == 1.0);
  CHECK(r["a/out2"] == 0.0);
  CHECK(r["a/in1"] == 3.0);
  CHECK(r["a/in2"] == -9.0);
  CHECK(r["a/always"] == 5.0);
  r["a/m"] = 2;
  r.step(0.01);
  CHECK(r["a/out1"] == 2.0);
  CHECK(r["a/out2"] == 9.0);
}

TEST_CASE("systems: property declarations, includes override, functions", "[fdm][systems]") {
  fdm::PropertyCatalog catalog;
  Systems systems(catalog);
  auto file = fdm::xml::load_string(R"(<system name="ap">
      <property value="2.5">ap/gain</property>
      <property value="7">ap/other</property>
      <property>ap/zero</property>
      <function name="ap/pre"><product><property>ap/gain</property><value>2</value></product></function>
      <channel name="c"><pure_gain name="out"><input>ap/pre</input><gain>ap/other</gain></pure_gain></channel>
      <function name="ap/post" type="post"><sum><property>fcs/out</property><value>1</value></sum></function>
    </system>)", "ap.xml");
  auto aircraft = fdm::xml::load_string(
      R"(<system file="ap"><property value="4">ap/gain</property></system>)", "aircraft.xml");
  systems.load(file.root(), catalog, aircraft.root());
  auto v = catalog.make_values();
  auto at = [&](const char* n) -> double& { return v[static_cast<std::size_t>(catalog.find(n))]; };
  CHECK(at("ap/gain") == 4.0);
  CHECK(at("ap/other") == 7.0);
  CHECK(at("ap/zero") == 0.0);
  fdm::internal::StepContext ctx;
  ctx.values = v.data();
  ctx.dt_s = 0.01;
  systems.run(ctx);
  CHECK(at("ap/pre") == 8.0);
  CHECK(at("fcs/out") == 56.0);
  CHECK(at("ap/post") == 57.0);
}

TEST_CASE("systems: standard FCS properties, engines and surface companions", "[fdm][systems]") {
  fdm::PropertyCatalog catalog;
  Systems systems(catalog);
  systems.set_engine_count(2, catalog);
  CHECK(systems.engine_count() == 2);
  for (const char* n : {"fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm",
                        "fcs/flap-cmd-norm", "fcs/speedbrake-cmd-norm", "fcs/spoiler-cmd-norm",
                        "fcs/pitch-trim-cmd-norm", "fcs/roll-trim-cmd-norm", "fcs/yaw-trim-cmd-norm",
                        "fcs/left-aileron-pos-rad", "fcs/right-aileron-pos-norm", "fcs/flap-pos-deg",
                        "fcs/mag-rudder-pos-rad", "fcs/speedbrake-pos-rad", "fcs/spoiler-pos-deg",
                        "fcs/left-brake-cmd-norm", "fcs/right-brake-cmd-norm",
                        "fcs/center-brake-cmd-norm", "fcs/steer-cmd-norm", "gear/gear-cmd-norm",
                        "fcs/throttle-cmd-norm", "fcs/throttle-pos-norm[1]", "fcs/mixture-pos-norm[1]",
                        "fcs/advance-cmd-norm", "fcs/feather-pos-norm[1]"}) {
    INFO(n);
    CHECK(catalog.find(n) != fdm::kNoProperty);
  }
  auto v = catalog.make_values();
  auto at = [&](const char* n) -> double& { return v[static_cast<std::size_t>(catalog.find(n))]; };
  CHECK(at("gear/gear-cmd-norm") == 1.0);
  CHECK(at("gear/gear-pos-norm") == 1.0);
  at("fcs/throttle-cmd-norm[1]") = 0.8;
  at("fcs/mixture-cmd-norm") = 0.9;
  at("fcs/rudder-pos-deg") = 10.0;  // written from outside: -rad follows
  fdm::internal::StepContext ctx;
  ctx.values = v.data();
  ctx.dt_s = 0.01;
  systems.run(ctx);
  CHECK(at("fcs/throttle-pos-norm[1]") == 0.8);
  CHECK(at("fcs/mixture-pos-norm") == 0.9);
  CHECK(at("fcs/rudder-pos-rad") == Approx(10.0 * kPi / 180));
  CHECK(at("fcs/mag-rudder-pos-rad") == Approx(10.0 * kPi / 180));
  at("fcs/rudder-pos-rad") = -0.1;
  systems.run(ctx);
  CHECK(at("fcs/rudder-pos-deg") == Approx(-0.1 * 180 / kPi));
  CHECK(at("fcs/mag-rudder-pos-rad") == Approx(0.1));
}

TEST_CASE("systems: copying the value array copies the instance", "[fdm][systems]") {
  Rig r;
  r.channel(R"(<lag_filter name="lag"><input>a/x</input><c1>3</c1></lag_filter>
               <integrator name="i"><input>a/x</input><c1>1</c1></integrator>)", 2);
  r["a/x"] = 1;
  for (int k = 0; k < 7; ++k) r.step(0.01);
  std::vector<double> copy = r.v;
  for (int k = 0; k < 5; ++k) r.step(0.01);
  const double lag = r["fcs/lag"], integ = r["fcs/i"];
  r.v = copy;
  for (int k = 0; k < 5; ++k) r.step(0.01);
  CHECK(r["fcs/lag"] == lag);
  CHECK(r["fcs/i"] == integ);
}

TEST_CASE("systems: load errors name file and line", "[fdm][systems]") {
  auto load = [](const std::string& body) {
    fdm::PropertyCatalog catalog;
    Systems systems(catalog);
    auto doc = fdm::xml::load_string("<flight_control name=\"x\">\n<channel name=\"c\">\n" + body +
                                         "\n</channel>\n</flight_control>",
                                     "bad_fcs.xml");
    systems.load(doc.root(), catalog);
  };
  SECTION("unknown component") {
    REQUIRE_THROWS_AS(load("<summer name=\"a\"><input>x/y</input></summer>\n<gizmo name=\"g\"/>"),
                      fdm::XmlError);
    REQUIRE_THROWS_WITH(load("<summer name=\"a\"><input>x/y</input></summer>\n<gizmo name=\"g\"/>"),
                        Contains("bad_fcs.xml:4:") && Contains("<gizmo>"));
  }
  SECTION("missing input") {
    REQUIRE_THROWS_WITH(load("<pure_gain name=\"g\"><gain>2</gain></pure_gain>"),
                        Contains("bad_fcs.xml:3:") && Contains("<input>"));
  }
  SECTION("scheduled gain without table") {
    REQUIRE_THROWS_WITH(load("<scheduled_gain name=\"g\"><input>x/y</input></scheduled_gain>"),
                        Contains("bad_fcs.xml:3:") && Contains("<table>"));
  }
  SECTION("bad property name in an input") {
    REQUIRE_THROWS_WITH(load("<summer name=\"s\">\n<input>x/y z</input></summer>"),
                        Contains("bad_fcs.xml:4:"));
  }
  SECTION("switch test without value") {
    REQUIRE_THROWS_WITH(load("<switch name=\"s\">\n<test>x/a == 1</test></switch>"),
                        Contains("bad_fcs.xml:4:") && Contains("value="));
  }
  SECTION("kinematic with one setting") {
    REQUIRE_THROWS_WITH(load("<kinematic name=\"k\"><input>x/a</input>\n<traverse><setting>"
                             "<position>0</position><time>0</time></setting></traverse></kinematic>"),
                        Contains("bad_fcs.xml:4:") && Contains("2 <setting>"));
  }
  SECTION("integrator without c1") {
    REQUIRE_THROWS_WITH(load("<integrator name=\"i\"><input>x/a</input></integrator>"),
                        Contains("bad_fcs.xml:3:") && Contains("<c1>"));
  }
  SECTION("clipto max below min") {
    REQUIRE_THROWS_WITH(load("<summer name=\"s\"><input>x/a</input>\n<clipto><min>1</min><max>0</max></clipto></summer>"),
                        Contains("bad_fcs.xml:4:"));
  }
  SECTION("not a systems element") {
    fdm::PropertyCatalog catalog;
    Systems systems(catalog);
    auto doc = fdm::xml::load_string("<aerodynamics/>", "bad_fcs.xml");
    REQUIRE_THROWS_WITH(systems.load(doc.root(), catalog), Contains("bad_fcs.xml:1:"));
  }
}

TEST_CASE("systems: a default-constructed Systems publishes the standard properties on first use",
          "[fdm][systems]") {
  fdm::PropertyCatalog catalog;
  Systems systems;
  CHECK(catalog.find("fcs/elevator-cmd-norm") == fdm::kNoProperty);
  systems.set_engine_count(1, catalog);
  CHECK(catalog.find("fcs/elevator-cmd-norm") != fdm::kNoProperty);
  CHECK(catalog.find("fcs/mag-elevator-pos-rad") != fdm::kNoProperty);
  CHECK(catalog.find("fcs/throttle-pos-norm") != fdm::kNoProperty);
  CHECK(catalog.find("fcs/throttle-pos-norm[1]") == fdm::kNoProperty);
  const auto v = catalog.make_values();
  CHECK(v[static_cast<std::size_t>(catalog.find("gear/gear-cmd-norm"))] == 1.0);
  const std::size_t n = catalog.size();
  systems.set_engine_count(1, catalog);  // idempotent
  CHECK(catalog.size() == n);
}

TEST_CASE("systems: a clipped (constant or property bounds) and an unclipped component, each "
          "writing plain and surface targets, give the clip's exact values",
          "[fdm][systems]") {
  // Three summers on the same input: constant bounds (the inline clip), the same bounds read
  // from properties (clip()), and none. Each writes its own name, a plain <output> and a
  // surface -rad or -deg (with the -deg/-rad and mag- companions).
  Rig r;
  r.channel(R"(
    <summer name="Const Clip">
      <input>x/in</input>
      <clipto><min>-0.25</min><max>0.5</max></clipto>
      <output>x/const</output>
      <output>fcs/elevator-pos-rad</output>
    </summer>
    <summer name="Prop Clip">
      <input>x/in</input>
      <clipto><min>x/lo</min><max>x/hi</max></clipto>
      <output>x/prop</output>
      <output>fcs/rudder-pos-deg</output>
    </summer>
    <summer name="No Clip">
      <input>x/in</input>
      <output>x/none</output>
    </summer>)");
  r["x/lo"] = -0.25;
  r["x/hi"] = 0.5;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double in : {-3.0, -0.25, -0.1, 0.0, 0.3, 0.5, 0.7, nan}) {
    INFO("input " << in);
    r["x/in"] = in;
    r.step(0.01);
    const double clipped = in <= -0.25 ? -0.25 : (in >= 0.5 ? 0.5 : in);
    auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
    CHECK(same(r["x/none"], in));
    CHECK(same(r["fcs/no-clip"], in));
    CHECK(same(r["x/const"], clipped));
    CHECK(same(r["fcs/const-clip"], clipped));
    CHECK(same(r["x/prop"], clipped));
    CHECK(same(r["fcs/prop-clip"], clipped));
    // Surface companions, exactly as the component writes them.
    CHECK(same(r["fcs/elevator-pos-rad"], clipped));
    CHECK(same(r["fcs/elevator-pos-deg"], clipped * (180.0 / kPi)));
    CHECK(same(r["fcs/mag-elevator-pos-rad"], std::fabs(clipped)));
    // -deg written by the component; the surface sync may give it back from -rad (round trip
    // within 1e-15 relative).
    if (std::isnan(clipped)) CHECK(std::isnan(r["fcs/rudder-pos-deg"]));
    else CHECK(r["fcs/rudder-pos-deg"] == Approx(clipped).epsilon(1e-15));
    CHECK(same(r["fcs/rudder-pos-rad"], clipped * (kPi / 180.0)));
    CHECK(same(r["fcs/mag-rudder-pos-rad"], std::fabs(clipped * (kPi / 180.0))));
  }
}

TEST_CASE("systems: surfaces written inside the channels (targets, a distributor, mag- alone) are "
          "synced after them; the others keep what the first sync made (exact)",
          "[fdm][systems]") {
  Rig r;
  r.channel(R"(
    <pure_gain name="Mag Writer">
      <input>x/in</input>
      <gain>1</gain>
      <output>fcs/mag-elevator-pos-rad</output>
    </pure_gain>
    <distributor name="Dist" type="inclusive">
      <case>
        <property value="x/in">fcs/left-aileron-pos-deg</property>
      </case>
    </distributor>)");
  r["fcs/elevator-pos-rad"] = -0.2;
  r["x/in"] = 7.0;
  r.step(0.01);
  // The channel wrote mag- = 7; the sync after it restores |rad|.
  CHECK(r["fcs/mag-elevator-pos-rad"] == std::fabs(-0.2));
  CHECK(r["fcs/elevator-pos-deg"] == -0.2 * (180.0 / kPi));
  // The distributor's -deg reaches -rad and mag- in the same run.
  CHECK(r["fcs/left-aileron-pos-rad"] == 7.0 * (kPi / 180.0));
  CHECK(r["fcs/mag-left-aileron-pos-rad"] == 7.0 * (kPi / 180.0));
  // A surface nothing here writes: set from outside, synced before the channels.
  r["fcs/rudder-pos-rad"] = 0.05;
  r["x/in"] = -3.0;
  r.step(0.01);
  CHECK(r["fcs/rudder-pos-deg"] == 0.05 * (180.0 / kPi));
  CHECK(r["fcs/mag-rudder-pos-rad"] == 0.05);
  CHECK(r["fcs/left-aileron-pos-rad"] == -3.0 * (kPi / 180.0));
  CHECK(r["fcs/mag-left-aileron-pos-rad"] == 3.0 * (kPi / 180.0));
  CHECK(r["fcs/mag-elevator-pos-rad"] == std::fabs(-0.2));
}
