// JSBSim run scripts: parsing, errors with file and line, events, conditions, ramps, notify.
#include "fdm/script.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

// A tiny aircraft written for these tests: a 100 lb body with no aerodynamic force (a zero drag
// coefficient), one FCS channel, a fuel tank and no engine. It falls freely, which gives exact numbers to check.
const char* const kTinyAircraft = R"(<?xml version="1.0"?>
<fdm_config name="script_test_body" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2">10.0</wingarea>
    <wingspan unit="FT">10.0</wingspan>
    <chord unit="FT">1.0</chord>
    <location name="AERORP" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">10</ixx>
    <iyy unit="SLUG*FT2">10</iyy>
    <izz unit="SLUG*FT2">10</izz>
    <emptywt unit="LBS">100</emptywt>
    <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>
  <flight_control name="test">
    <channel name="pitch">
      <pure_gain name="fcs/elevator-pos-norm">
        <input>fcs/elevator-cmd-norm</input>
        <gain>1.0</gain>
      </pure_gain>
    </channel>
  </flight_control>
  <propulsion>
    <tank type="FUEL">
      <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
      <capacity unit="LBS">10</capacity>
      <contents unit="LBS">5</contents>
    </tank>
  </propulsion>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_zero">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>0.0</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
)";

const char* const kTinyInit = R"(<?xml version="1.0"?>
<initialize name="start" version="1.0">
  <latitude unit="DEG">45.0</latitude>
  <longitude unit="DEG">10.0</longitude>
  <altitude unit="FT">5000.0</altitude>
  <vt unit="FT/SEC">100.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
</initialize>
)";

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p);
  out << text;
}

// A root folder with aircraft/script_test_body/{script_test_body,start}.xml.
fs::path make_root() {
  static int counter = 0;
  const fs::path root = fs::temp_directory_path() /
                        ("avsim_script_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(root);
  write_file(root / "aircraft" / "script_test_body" / "script_test_body.xml", kTinyAircraft);
  write_file(root / "aircraft" / "script_test_body" / "start.xml", kTinyInit);
  return root;
}

std::string script_text(const std::string& run_body, const std::string& run_attributes = R"(start="0" end="2" dt="0.01")") {
  return "<?xml version=\"1.0\"?>\n<runscript name=\"test\">\n  <description>a test script</description>\n"
         "  <use aircraft=\"script_test_body\" initialize=\"start\"/>\n  <run " +
         run_attributes + ">\n" + run_body + "  </run>\n</runscript>\n";
}

}  // namespace

TEST_CASE("script: metadata of <runscript>, <use> and <run>", "[fdm][script]") {
  const fdm::Script s = fdm::Script::load_string(script_text(R"(
    <event name="first"><condition>simulation/sim-time-sec ge 1</condition></event>
    <event name="second"><condition>simulation/sim-time-sec ge 2</condition></event>
)", R"(start="0" end="12.5" dt="0.005")"), "meta.xml");
  CHECK(s.name() == "test");
  CHECK(s.description() == "a test script");
  CHECK(s.aircraft_name() == "script_test_body");
  CHECK(s.initialize_name() == "start");
  CHECK(s.end_time_s() == 12.5);
  CHECK(s.dt_s() == 0.005);
  CHECK(s.has_dt());
  REQUIRE(s.event_count() == 2);
  CHECK(s.event_name(0) == "first");
  CHECK(s.event_name(1) == "second");
  CHECK(s.file() == "meta.xml");
}

TEST_CASE("script: malformed scripts throw XmlError naming file and line", "[fdm][script]") {
  using Catch::Matchers::Contains;
  SECTION("not a runscript") {
    REQUIRE_THROWS_WITH(fdm::Script::load_string("<fdm_config/>", "a.xml"),
                        Contains("a.xml:1:") && Contains("runscript"));
  }
  SECTION("no <use>") {
    REQUIRE_THROWS_WITH(fdm::Script::load_string("<runscript>\n<run end=\"1\"/>\n</runscript>", "b.xml"),
                        Contains("b.xml:1:") && Contains("<use"));
  }
  SECTION("no end time") {
    REQUIRE_THROWS_WITH(fdm::Script::load_string("<runscript>\n<use aircraft=\"x\"/>\n<run dt=\"0.01\"/>\n</runscript>", "c.xml"),
                        Contains("c.xml:3:") && Contains("end"));
  }
  SECTION("negative dt") {
    REQUIRE_THROWS_WITH(fdm::Script::load_string(script_text("", R"(end="1" dt="-0.01")"), "d.xml"),
                        Contains("d.xml:5:") && Contains("dt"));
  }
  SECTION("ramp with a zero tc") {
    const std::string body = "    <event name=\"e\">\n      <condition>simulation/sim-time-sec ge 1</condition>\n"
                             "      <set name=\"fcs/elevator-cmd-norm\" value=\"1\" action=\"ramp\" tc=\"0\"/>\n    </event>\n";
    REQUIRE_THROWS_WITH(fdm::Script::load_string(script_text(body), "f.xml"), Contains("f.xml:8:") && Contains("tc"));
  }
  SECTION("unknown comparison, reported at its own line") {
    const std::string body = "    <event name=\"e\">\n      <condition>\n        simulation/sim-time-sec ge 1\n"
                             "        simulation/sim-time-sec about 2\n      </condition>\n    </event>\n";
    REQUIRE_THROWS_WITH(fdm::Script::load_string(script_text(body), "g.xml"),
                        Contains("g.xml:9:") && Contains("about"));
  }
  SECTION("event without condition") {
    const std::string body = "    <event name=\"lonely\">\n      <set name=\"a/b\" value=\"1\"/>\n    </event>\n";
    REQUIRE_THROWS_WITH(fdm::Script::load_string(script_text(body), "h.xml"),
                        Contains("h.xml:6:") && Contains("lonely") && Contains("<condition>"));
  }
  SECTION("bad logic") {
    const std::string body = "    <event name=\"e\">\n      <condition logic=\"XOR\">a/b ge 1</condition>\n    </event>\n";
    REQUIRE_THROWS_WITH(fdm::Script::load_string(script_text(body), "i.xml"), Contains("i.xml:7:") && Contains("XOR"));
  }
  SECTION("malformed XML") {
    REQUIRE_THROWS_AS(fdm::Script::load_string("<runscript>\n<use aircraft=\"x\">\n</runscript>", "j.xml"),
                      fdm::XmlError);
  }
  SECTION("missing file") {
    REQUIRE_THROWS_WITH(fdm::Script::load_file("/nonexistent/script.xml"), Contains("/nonexistent/script.xml"));
  }
}

TEST_CASE("script: the model takes dt from <run dt> and the init file from <use>", "[fdm][script]") {
  const fs::path root = make_root();
  const fdm::Script s = fdm::Script::load_string(script_text("", R"(end="1" dt="0.015625")"), "dt.xml");
  fdm::Model model = s.make_model(root);
  CHECK(model.options().dt_s == 0.015625);
  CHECK(model.property("position/h-sl-ft") == Approx(5000.0).margin(0.01));  // init file: 5000 ft
  CHECK(model.property("velocities/vt-fps") == Approx(100.0).margin(0.01));
  fdm::ScriptRunner runner(s, model);
  const std::int64_t steps = runner.run_to_end();
  // JSBSim runs the script while time <= end: 0, 1/64, ..., 1.00 -> 65 steps.
  CHECK(steps == 65);
  CHECK(runner.finished());
  fs::remove_all(root);
}

TEST_CASE("script: the body falls freely under the script (g within 0.5 %)", "[fdm][script]") {
  const fs::path root = make_root();
  const fdm::Script s = fdm::Script::load_string(script_text("", R"(end="2" dt="0.005")"), "fall.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  runner.set_end_time_s(1.999);  // stop at t = 2.000
  runner.run_to_end();
  REQUIRE(model.time_s() == Approx(2.0).margin(1e-9));
  const double g_ft_s2 = 9.806 / fdm::units::kFtToM;  // 45 deg latitude, 5000 ft
  CHECK(model.property("velocities/v-down-fps") == Approx(g_ft_s2 * 2.0).epsilon(0.005));
  CHECK(5000.0 - model.property("position/h-sl-ft") == Approx(0.5 * g_ft_s2 * 4.0).epsilon(0.005));
  fs::remove_all(root);
}

TEST_CASE("script: FG_STEP, FG_RAMP and FG_EXP reach their values on time (tolerance one step)", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="0">test/step</property>
    <property value="2">test/ramp</property>
    <property value="0">test/exp</property>
    <event name="step at 0.5">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="test/step" value="7"/>
    </event>
    <event name="ramp from 1.0">
      <condition>simulation/sim-time-sec &gt;= 1.0</condition>
      <set name="test/ramp" value="12" action="FG_RAMP" tc="2.0"/>
    </event>
    <event name="exp from 1.0">
      <condition>simulation/sim-time-sec ge 1.0</condition>
      <set name="test/exp" value="-4" action="FG_EXP" tc="0.5"/>
    </event>
)";
  // dt = 1/128 s: the times of interest are whole steps, exactly.
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="4" dt="0.0078125")"), "actions.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  const fdm::PropertyIndex step = model.find_property("test/step");
  const fdm::PropertyIndex ramp = model.find_property("test/ramp");
  const fdm::PropertyIndex exp = model.find_property("test/exp");
  REQUIRE(step != fdm::kNoProperty);
  REQUIRE(ramp != fdm::kNoProperty);
  REQUIRE(exp != fdm::kNoProperty);
  CHECK(model.property(ramp) == 2.0);  // the declared value

  // One event pass per step, as JSBSim's executive does: the pass at time t, then the step.
  REQUIRE(runner.run_events());
  auto run_to = [&](double t) {
    while (model.time_s() < t - 1e-9) {
      model.step();
      REQUIRE(runner.run_events());
    }
  };
  run_to(0.4921875);
  CHECK(model.property(step) == 0.0);
  run_to(0.50);
  CHECK(model.property(step) == 7.0);
  run_to(2.0);  // ramp half way: 2 + (12 - 2) * (1.0 / 2.0) = 7; exp: -4 * (1 - e^-2) = -3.4587
  CHECK(model.property(ramp) == Approx(7.0).margin(1e-9));
  CHECK(model.property(exp) == Approx(-4.0 * (1.0 - std::exp(-2.0))).margin(1e-9));
  run_to(3.5);  // ramp done, exp nearly there
  CHECK(model.property(ramp) == 12.0);
  CHECK(model.property(exp) == Approx(-4.0 * (1.0 - std::exp(-5.0))).margin(1e-9));
  CHECK(runner.fire_count(0) == 1);
  CHECK(runner.fire_count(1) == 1);
  fs::remove_all(root);
}

TEST_CASE("script: persistent FG_DELTA events repeat and notify with values", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="0">simulation/notify-time-trigger</property>
    <event name="Repeating Notify" persistent="true">
      <description>the event's own description, which JSBSim does not echo</description>
      <condition>simulation/sim-time-sec ge simulation/notify-time-trigger</condition>
      <set name="simulation/notify-time-trigger" value="0.5" type="FG_DELTA"/>
      <notify>
        <description>every half second</description>
        <property caption="altitude">position/h-sl-ft</property>
        <property>simulation/notify-time-trigger</property>
      </notify>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="2" dt="0.0078125")"), "notify.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  std::vector<fdm::ScriptNotification> seen;
  runner.set_notify_handler([&](const fdm::ScriptNotification& n) { seen.push_back(n); });
  runner.run_to_end();
  // Fires at 0, 0.5, 1.0, 1.5 and 2.0 (end is inclusive).
  REQUIRE(seen.size() == 5);
  CHECK(runner.fire_count(0) == 5);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    INFO("notify " << k);
    CHECK(seen[k].time_s == Approx(0.5 * static_cast<double>(k)).margin(1e-9));
    CHECK(seen[k].event_name == "Repeating Notify");
    CHECK(seen[k].description == "every half second");
    REQUIRE(seen[k].values.size() == 2);
    CHECK(seen[k].values[0].caption == "altitude");
    CHECK(seen[k].values[0].property == "position/h-sl-ft");
    CHECK(seen[k].values[1].caption == "simulation/notify-time-trigger");
    // The trigger moved on by 0.5 when the event fired.
    CHECK(seen[k].values[1].value == Approx(0.5 * static_cast<double>(k + 1)));
  }
  CHECK(seen[0].values[0].value == Approx(5000.0).margin(0.01));
  CHECK(seen[4].values[0].value < seen[0].values[0].value - 50.0);  // it fell ~64 ft in 2 s

  // The stream form prints JSBSim's layout.
  fdm::Model model2 = s.make_model(root);
  fdm::ScriptRunner runner2(s, model2);
  std::ostringstream out;
  runner2.set_notify_stream(&out);
  runner2.set_end_time_s(0.6);
  runner2.run_to_end();
  const std::string text = out.str();
  CHECK(text.find("Repeating Notify (Event 0) executed at time: 0.000000\n    every half second\n") != std::string::npos);
  CHECK(text.find("Repeating Notify (Event 0) executed at time: 0.500000\n") != std::string::npos);
  CHECK(text.find("    altitude = 5000.000000\n    simulation/notify-time-trigger = 0.500000\n") != std::string::npos);
  fs::remove_all(root);
}

TEST_CASE("script: non-persistent events fire once, delay postpones the actions", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property>test/once</property>
    <property>test/delayed</property>
    <event name="once">
      <condition>simulation/sim-time-sec ge 0.2</condition>
      <set name="test/once" value="1" type="FG_DELTA"/>
    </event>
    <event name="delayed">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <delay>0.25</delay>
      <set name="test/delayed" value="3"/>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="1.5" dt="0.0078125")"), "once.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  double delayed_at = -1.0;
  runner.run_to_end([&] {
    if (delayed_at < 0.0 && model.property("test/delayed") == 3.0) delayed_at = model.time_s();
  });
  CHECK(model.property("test/once") == 1.0);
  CHECK(runner.fire_count(0) == 1);
  // Set in the pass at t = 0.75 (0.5 + 0.25), seen after the step that follows (t = 0.7578125).
  CHECK(delayed_at == Approx(0.7578125).margin(1e-9));
  fs::remove_all(root);
}

TEST_CASE("script: AND/OR conditions, nested conditions and property comparisons", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="0.3">test/threshold</property>
    <property>test/and</property>
    <property>test/or</property>
    <property>test/nested</property>
    <event name="and" persistent="true">
      <condition>
        simulation/sim-time-sec gt 0.5
        simulation/sim-time-sec lt 1.0
      </condition>
      <set name="test/and" value="1" type="FG_DELTA"/>
    </event>
    <event name="or" persistent="true">
      <condition logic="OR">
        simulation/sim-time-sec le test/threshold
        simulation/sim-time-sec ge 1.7
      </condition>
      <set name="test/or" value="1" type="FG_DELTA"/>
    </event>
    <event name="nested">
      <condition>
        position/h-sl-ft lt 5000
        <condition logic="OR">
          simulation/sim-time-sec eq 99
          velocities/v-down-fps gt 20
        </condition>
      </condition>
      <set name="test/nested">
        <function><product><property>simulation/sim-time-sec</property><value>10</value></product></function>
      </set>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="2" dt="0.0078125")"), "logic.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  runner.run_to_end();
  // "and" fires once when its window opens (persistent events re-arm only when it closes).
  CHECK(runner.fire_count(0) == 1);
  CHECK(model.property("test/and") == 1.0);
  // "or": true from 0 to 0.3, false, true again from 1.7: two triggers.
  CHECK(runner.fire_count(1) == 2);
  // "nested": v-down exceeds 20 ft/s at t = 20 / 32.17 = 0.62 s; the function gives 10 t then.
  CHECK(runner.fire_count(2) == 1);
  // (10 t, t within one step of 0.6217 s and g within 0.5 %).
  CHECK(model.property("test/nested") == Approx(10.0 * 20.0 / (9.806 / fdm::units::kFtToM)).margin(0.12));
  fs::remove_all(root);
}

TEST_CASE("script: a continuous event tracks its function while the condition holds", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property>test/track</property>
    <event name="track" continuous="true">
      <condition>simulation/sim-time-sec le 1.0</condition>
      <set name="test/track">
        <function><product><property>simulation/sim-time-sec</property><value>3</value></product></function>
      </set>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="2" dt="0.0078125")"), "cont.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  std::vector<std::pair<double, double>> samples;  // (time of the pass, value written)
  while (true) {
    const double t = model.time_s();
    if (!runner.run_events()) break;
    samples.emplace_back(t, model.property("test/track"));
    model.step();
  }
  REQUIRE(samples.size() > 150);
  for (const auto& [t, v] : samples) {
    INFO("t = " << t);
    if (t <= 1.0 - 1e-9) CHECK(v == Approx(3.0 * t).margin(1e-9));
    if (t > 1.0 + 1e-9) CHECK(v == 3.0);  // held at the value written at t = 1
  }
  fs::remove_all(root);
}

TEST_CASE("script: properties the aircraft lacks are created, declared ones keep their value", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="4.5">test/declared</property>
    <event name="e">
      <condition>test/undeclared-input ge 0</condition>
      <set name="test/undeclared-output" value="2"/>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="0.1" dt="0.01")"), "props.xml");
  fdm::Model model = s.make_model(root);
  REQUIRE(model.find_property("test/declared") == fdm::kNoProperty);
  fdm::ScriptRunner runner(s, model);
  CHECK(model.property("test/declared") == 4.5);
  CHECK(model.find_property("test/undeclared-input") != fdm::kNoProperty);
  runner.run_to_end();
  CHECK(model.property("test/undeclared-output") == 2.0);
  fs::remove_all(root);
}

TEST_CASE("script: an event writes an aircraft control that its FCS passes on", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <event name="elevator">
      <condition>simulation/sim-time-sec ge 0.1</condition>
      <set name="fcs/elevator-cmd-norm" value="-0.4"/>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="0.3" dt="0.01")"), "fcs.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  runner.run_to_end();
  CHECK(model.property("fcs/elevator-cmd-norm") == -0.4);
  CHECK(model.property("fcs/elevator-pos-norm") == Approx(-0.4));
  fs::remove_all(root);
}

TEST_CASE("script: simulation/do_simple_trim from an event trims the default aircraft", "[fdm][script]") {
  const fs::path data = test_paths::source_dir() / "data";
  REQUIRE(fs::is_regular_file(data / "aircraft" / "tactical_uav" / "cruise.xml"));
  const std::string text = R"(<?xml version="1.0"?>
<runscript name="trim test">
  <use aircraft="tactical_uav" initialize="cruise"/>
  <run start="0" end="20" dt="0.008333333333333333">
    <event name="trim">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
  </run>
</runscript>
)";
  const fdm::Script s = fdm::Script::load_string(text, "trim.xml");
  fdm::Model model = s.make_model(data);
  const double h0_m = model.state().altitude_msl_m;
  const double tas0_m_s = model.state().true_airspeed_m_s;
  fdm::ScriptRunner runner(s, model);
  runner.run_to_end();
  // Trimmed level flight: after 20 s hands-off, within 5 m of altitude and 1 m/s of speed.
  CHECK(model.state().altitude_msl_m == Approx(h0_m).margin(5.0));
  CHECK(model.state().true_airspeed_m_s == Approx(tas0_m_s).margin(1.0));
}


TEST_CASE("script: a time-condition event fires on its step; once done (step, ramp) it never "
          "writes again, while a persistent one re-arms (dt 1/128, exact times)",
          "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property>test/a</property>
    <property>test/b</property>
    <property>test/c</property>
    <event name="step at 0.25">
      <condition>simulation/sim-time-sec ge 0.25</condition>
      <set name="test/a" value="2"/>
    </event>
    <event name="ramp at 0.5">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="test/b" value="1" action="FG_RAMP" tc="0.25"/>
    </event>
    <event name="persistent" persistent="true">
      <condition>test/a ge 2</condition>
      <set name="test/c" value="1" type="FG_DELTA"/>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="1.5" dt="0.0078125")"), "spent.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  const fdm::PropertyIndex a = model.find_property("test/a");
  const fdm::PropertyIndex b = model.find_property("test/b");
  const fdm::PropertyIndex c = model.find_property("test/c");
  double a_at = -1.0, b_mid = -1.0;
  bool b_done = false;
  runner.run_to_end([&] {
    const double t = model.time_s();
    if (a_at < 0.0 && model.property(a) == 2.0) a_at = t;
    if (std::abs(t - 0.6328125) < 1e-9) b_mid = model.property(b);
    // After each event is done, writes from outside stick: the spent events do not act again.
    if (std::abs(t - 0.5) < 1e-9) model.set_property(a, 0.0);   // persistent event re-arms
    if (std::abs(t - 0.625) < 1e-9) model.set_property(a, 5.0);  // and fires again
    if (!b_done && t > 0.8) {
      b_done = true;
      CHECK(model.property(b) == 1.0);
      model.set_property(b, 7.0);
    }
  });
  // Written in the pass at t = 0.25 (32 steps of 1/128 s), seen after the step that follows.
  CHECK(a_at == Approx(0.2578125).margin(1e-9));
  CHECK(model.property(a) == 5.0);
  // The ramp started at t = 0.5: at the pass t = 0.625 it is half way (0.5).
  CHECK(b_mid == Approx(0.5).margin(1e-9));
  CHECK(model.property(b) == 7.0);
  CHECK(runner.fire_count(0) == 1);
  CHECK(runner.fire_count(1) == 1);
  CHECK(runner.fire_count(2) == 2);
  CHECK(model.property(c) == 2.0);
  fs::remove_all(root);
}

TEST_CASE("script: action= and type= as JSBSim reads them (any case, FG_ prefix optional), tc 1 s by default",
          "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="0">test/ramp</property>
    <property value="0">test/ramp_default_tc</property>
    <property value="1">test/delta</property>
    <property value="1">test/delta_upper</property>
    <property value="0">test/exp</property>
    <property value="0">test/value</property>
    <property value="0">test/unknown</property>
    <property value="0">test/bool</property>
    <event name="lower case">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="test/ramp" value="4" action="ramp" tc="0.5"/>
      <set name="test/ramp_default_tc" value="2" action="Ramp"/>
      <set name="test/delta" value="2" type="delta"/>
      <set name="test/delta_upper" value="2" type="FG_DELTA"/>
      <set name="test/exp" value="1" action="exp" tc="0.25"/>
      <set name="test/value" value="3" type="value" action="step"/>
      <set name="test/unknown" value="5" action="FG_JUMP"/>
      <set name="test/bool" value="2" type="FG_BOOL"/>
    </event>
)";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="2" dt="0.0078125")"), "lower.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  REQUIRE(runner.run_events());
  auto run_to = [&](double t) {
    while (model.time_s() < t - 1e-9) {
      model.step();
      REQUIRE(runner.run_events());
    }
  };
  run_to(0.75);  // 0.25 s into the actions
  CHECK(model.property("test/ramp") == Approx(2.0).margin(1e-9));              // half of 4 over 0.5 s
  CHECK(model.property("test/ramp_default_tc") == Approx(0.5).margin(1e-9));   // a quarter of 2 over 1 s
  CHECK(model.property("test/delta") == 3.0);                                  // 1 + 2
  CHECK(model.property("test/delta_upper") == 3.0);
  CHECK(model.property("test/exp") == Approx(1.0 - std::exp(-1.0)).margin(1e-9));
  CHECK(model.property("test/value") == 3.0);
  CHECK(model.property("test/unknown") == 5.0);  // an unknown action is JSBSim's default, a step
  CHECK(model.property("test/bool") == 2.0);     // FG_BOOL writes the value as FG_VALUE, as JSBSim
  run_to(1.5);
  CHECK(model.property("test/ramp") == 4.0);
  CHECK(model.property("test/ramp_default_tc") == 2.0);
  fs::remove_all(root);
}

TEST_CASE("script: simulation/reset goes back to the initial conditions and re-arms the events, as JSBSim",
          "[fdm][script]") {
  const fs::path root = make_root();
  // Checked with the 2020.3 binary on the same layout: after the reset the time is 0, the
  // non-persistent script property is back at its declared value, the persistent one keeps
  // counting, the events fire again, and the reset event's notify shows the reset state.
  const std::string body = R"(
    <property value="0" persistent="true">test/runs</property>
    <property value="0">test/fired</property>
    <event name="fire">
      <condition>simulation/sim-time-sec ge 0.05</condition>
      <set name="test/fired" value="1" type="delta"/>
      <set name="fcs/elevator-cmd-norm" value="-0.2" action="ramp" tc="0.5"/>
    </event>
    <event name="reset">
      <condition logic="AND">
        simulation/sim-time-sec ge 0.5
        test/runs lt 2
      </condition>
      <set name="simulation/reset" value="1"/>
      <set name="test/runs" value="1" type="FG_DELTA"/>
      <notify>
        <property>test/runs</property>
        <property>test/fired</property>
        <property>simulation/sim-time-sec</property>
        <property>position/h-sl-ft</property>
      </notify>
    </event>
  )";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="1" dt="0.0078125")"), "reset.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  std::vector<fdm::ScriptNotification> seen;
  runner.set_notify_handler([&](const fdm::ScriptNotification& n) { seen.push_back(n); });
  std::int64_t steps = runner.run_to_end();
  CHECK(runner.reset_count() == 2);
  CHECK(runner.fire_count(0) == 3);
  CHECK(runner.fire_count(1) == 2);
  REQUIRE(seen.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    INFO("reset " << k);
    CHECK(seen[k].time_s == Approx(0.5).margin(1e-9));
    CHECK(seen[k].values[0].value == static_cast<double>(k + 1));  // persistent: 1, then 2
    CHECK(seen[k].values[1].value == 0.0);                         // back at its declared value
    CHECK(seen[k].values[2].value == 0.0);                         // time 0
    CHECK(seen[k].values[3].value == Approx(5000.0).margin(1e-6)); // the initial altitude
  }
  // Three flights: 0..0.5 s twice, then 0..1 s: 64 + 64 + 129 steps.
  CHECK(steps == 64 + 64 + 129);
  CHECK(model.time_s() == Approx(1.0078125));
  CHECK(model.property("test/fired") == 1.0);
  CHECK(model.property("test/runs") == 2.0);
  fs::remove_all(root);
}

TEST_CASE("script: simulation/terminate ends the run after the step that follows the pass", "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <event name="stop">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="simulation/terminate" value="1"/>
    </event>
  )";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="2" dt="0.0078125")"), "term.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  CHECK(runner.run_to_end() == 65);  // 64 steps to 0.5 s, the pass there, one step more (as JSBSim)
  CHECK(runner.finished());
  CHECK(model.time_s() == Approx(0.5078125));
  fs::remove_all(root);
}

TEST_CASE("script: persistent= and continuous= are true only when they read \"true\", as in JSBSim",
          "[fdm][script]") {
  const fs::path root = make_root();
  const std::string body = R"(
    <property value="0">test/a</property>
    <property value="0">test/b</property>
    <event name="persistent" persistent="true">
      <condition logic="OR">
        simulation/sim-time-sec lt 0.02
        simulation/sim-time-sec ge 0.05
      </condition>
      <set name="test/a" value="1" type="FG_DELTA"/>
    </event>
    <event name="not persistent for JSBSim" persistent="1">
      <condition logic="OR">
        simulation/sim-time-sec lt 0.02
        simulation/sim-time-sec ge 0.05
      </condition>
      <set name="test/b" value="1" type="FG_DELTA"/>
    </event>
  )";
  const fdm::Script s = fdm::Script::load_string(script_text(body, R"(end="0.1" dt="0.0078125")"), "flags.xml");
  fdm::Model model = s.make_model(root);
  fdm::ScriptRunner runner(s, model);
  runner.run_to_end();
  // The condition holds, turns false at 0.0234 s and holds again from 0.0547 s: the persistent
  // event fires twice, the other once.
  CHECK(runner.fire_count(0) == 2);
  CHECK(model.property("test/a") == 2.0);
  CHECK(runner.fire_count(1) == 1);
  CHECK(model.property("test/b") == 1.0);
  fs::remove_all(root);
}
