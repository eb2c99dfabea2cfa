// Tests of the outputs a Model computes only when read (ModelOptions::outputs_on_demand,
// libfdm/src/model/publish.cpp publish_step_outputs / publish_output_groups).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fdm/atmosphere.hpp"
#include "fdm/model.hpp"
#include "fdm/script.hpp"
#include "test_paths.hpp"

namespace {

std::shared_ptr<const fdm::AircraftDefinition> aircraft(const std::string& name) {
  return fdm::AircraftDefinition::load(test_paths::source_dir() / "data", name);
}

fdm::Model trimmed(const std::shared_ptr<const fdm::AircraftDefinition>& def, bool on_demand) {
  fdm::ModelOptions o;
  o.outputs_on_demand = on_demand;
  fdm::Model m(def, o);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  m.trim(fdm::TrimMode::Longitudinal);
  return m;
}

// Index of the first property whose bits differ, or -1.
long first_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return static_cast<long>(i);
  }
  return -1;
}

}  // namespace

TEST_CASE("outputs on demand: every property and the state equal the eager model's bit for bit "
          "(3 aircraft, 30 s with elevator, aileron and rudder inputs)",
          "[fdm][model][outputs]") {
  for (const char* name : {"tactical_uav", "light_aircraft", "small_electric_uav"}) {
    INFO(name);
    const auto def = aircraft(name);
    fdm::Model lazy = trimmed(def, true);
    fdm::Model eager = trimmed(def, false);
    REQUIRE(first_difference(lazy.property_values(), eager.property_values()) == -1);
    const double dt = lazy.options().dt_s;
    const int steps = static_cast<int>(std::lround(30.0 / dt));
    long worst = -1;
    int compared = 0;
    double max_roll_deg = 0.0, max_pitch_rate = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt;
      for (fdm::Model* m : {&lazy, &eager}) {
        m->set_property("fcs/elevator-cmd-norm", t > 2.0 && t < 3.0 ? -0.1 : 0.0);
        m->set_property("fcs/aileron-cmd-norm", t > 8.0 && t < 10.0 ? 0.2 : 0.0);
        m->set_property("fcs/rudder-cmd-norm", t > 15.0 && t < 16.0 ? 0.15 : 0.0);
      }
      lazy.step();
      eager.step();
      max_roll_deg = std::max(max_roll_deg, std::abs(eager.property("attitude/phi-deg")));
      max_pitch_rate = std::max(max_pitch_rate, std::abs(eager.property("velocities/q-rad_sec")));
      // Read the lazy model in different ways on different steps: a single deferred output, the
      // state, or the whole array (which brings everything up to date).
      if (k % 7 == 3) CHECK(lazy.property(fdm::CoreProperty::AttitudePhiRad) == eager.property(fdm::CoreProperty::AttitudePhiRad));
      if (k % 11 == 5) CHECK(lazy.state().psi_rad == eager.state().psi_rad);
      if (k % 5 == 0) {
        const long d = first_difference(lazy.property_values(), eager.property_values());
        if (d >= 0 && worst < 0) worst = d;
        ++compared;
      }
    }
    INFO("first differing property " << (worst >= 0 ? lazy.property_names()[static_cast<std::size_t>(worst)] : "none"));
    CHECK(worst == -1);
    CHECK(compared > 100);
    const fdm::ModelState& a = lazy.state();
    const fdm::ModelState& b = eager.state();
    CHECK(a.phi_rad == b.phi_rad);
    CHECK(a.theta_rad == b.theta_rad);
    CHECK(a.latitude_geod_rad == b.latitude_geod_rad);
    CHECK(a.longitude_rad == b.longitude_rad);
    CHECK(a.calibrated_airspeed_m_s == b.calibrated_airspeed_m_s);
    CHECK(a.equivalent_airspeed_m_s == b.equivalent_airspeed_m_s);
    // The inputs moved the aircraft: it rolled more than 2 deg and pitched at more than 0.01 rad/s.
    CHECK(max_roll_deg > 2.0);
    CHECK(max_pitch_rate > 0.01);
  }
}

TEST_CASE("outputs on demand: an output the aircraft does not read is computed only when read",
          "[fdm][model][outputs]") {
  const auto def = aircraft("tactical_uav");
  // The tactical UAV's files read alpha, beta, qbar and the aerodynamic rates, not the attitude.
  CHECK(def->catalog().referenced(fdm::CoreProperty::AeroQbarPsf));
  CHECK(def->catalog().referenced(fdm::CoreProperty::AeroAlphadotRadSec));
  CHECK_FALSE(def->catalog().referenced(fdm::CoreProperty::AttitudePhiRad));
  CHECK_FALSE(def->catalog().referenced(fdm::CoreProperty::FlightPathGammaRad));
  fdm::Model m = trimmed(def, true);
  m.set_property("fcs/aileron-cmd-norm", 0.3);
  const std::size_t phi = static_cast<std::size_t>(fdm::index(fdm::CoreProperty::AttitudePhiDeg));
  const std::size_t qbar = static_cast<std::size_t>(fdm::index(fdm::CoreProperty::AeroQbarPsf));
  const double phi_before = m.property_data()[phi];
  const double time_before = m.property_data()[static_cast<std::size_t>(fdm::index(fdm::CoreProperty::SimulationSimTimeSec))];
  m.step(240);  // 2 s of roll
  // Not read yet: the raw array still holds the value of before the steps ...
  CHECK(m.property_data()[phi] == phi_before);
  // ... while what the step always writes is current.
  CHECK(m.property_data()[static_cast<std::size_t>(fdm::index(fdm::CoreProperty::SimulationSimTimeSec))] > time_before + 1.99);
  const double qbar_raw = m.property_data()[qbar];
  CHECK(m.property(fdm::CoreProperty::AeroQbarPsf) == qbar_raw);
  // Reading it computes it (and the raw array then shows it).
  const double phi_now = m.property("attitude/phi-deg");
  CHECK(std::abs(phi_now - phi_before) > 1.0);
  CHECK(m.property_data()[phi] == phi_now);
  CHECK(m.state().phi_rad * 180.0 / M_PI == Approx(phi_now).margin(1e-9));
}

TEST_CASE("outputs on demand: publish_every_step keeps a deferred output current in the raw array",
          "[fdm][model][outputs]") {
  const auto def = aircraft("tactical_uav");
  fdm::Model lazy = trimmed(def, true);
  fdm::Model eager = trimmed(def, false);
  const fdm::PropertyIndex gamma = lazy.find_property("flight-path/gamma-deg");
  lazy.publish_every_step(gamma);
  for (fdm::Model* m : {&lazy, &eager}) m->set_property("fcs/elevator-cmd-norm", -0.1);
  for (int k = 0; k < 120; ++k) {
    lazy.step();
    eager.step();
    REQUIRE(lazy.property_data()[gamma] == eager.property_data()[gamma]);
  }
  CHECK(std::abs(eager.property(gamma)) > 0.01);  // the elevator made it climb
  REQUIRE_THROWS_WITH(lazy.publish_every_step(-1), Catch::Matchers::Contains("out of range"));
  REQUIRE_THROWS_WITH(lazy.publish_every_step(static_cast<fdm::PropertyIndex>(lazy.property_values().size())),
                      Catch::Matchers::Contains("out of range"));
}

TEST_CASE("outputs on demand: a value written into a deferred output stays until the next step, "
          "as in the eager model",
          "[fdm][model][outputs]") {
  const auto def = aircraft("tactical_uav");
  for (bool on_demand : {true, false}) {
    INFO("outputs_on_demand " << on_demand);
    fdm::Model m = trimmed(def, on_demand);
    m.step(10);
    m.set_property("attitude/phi-deg", 123.0);
    // Reading another output of the same group must not overwrite the written one.
    (void)m.property("attitude/theta-deg");
    (void)m.property_values();
    CHECK(m.property("attitude/phi-deg") == 123.0);
    m.step();
    CHECK(std::abs(m.property("attitude/phi-deg")) < 5.0);
  }
}

TEST_CASE("outputs on demand: a script event on a deferred output fires on the same step as with "
          "every output computed",
          "[fdm][model][outputs][script]") {
  const std::string text = R"(<?xml version="1.0"?>
<runscript name="roll_until">
  <use aircraft="tactical_uav" initialize="cruise"/>
  <run start="0" end="20" dt="0.00833333333">
    <event name="trim"><condition>simulation/sim-time-sec ge 0</condition>
      <set name="simulation/do_simple_trim" value="0"/></event>
    <event name="roll"><condition>simulation/sim-time-sec ge 1</condition>
      <set name="fcs/aileron-cmd-norm" value="0.3"/></event>
    <event name="level"><condition>attitude/phi-deg ge 20</condition>
      <set name="fcs/aileron-cmd-norm" value="0"/><notify/></event>
  </run>
</runscript>
)";
  const fdm::Script script = fdm::Script::load_string(text, "roll_until.xml");
  const auto def = aircraft("tactical_uav");
  double fired_at[2] = {-1.0, -1.0};
  for (int pass = 0; pass < 2; ++pass) {
    fdm::ModelOptions o;
    o.outputs_on_demand = pass == 0;
    o.dt_s = script.dt_s();
    fdm::Model m(def, o);
    m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
    fdm::ScriptRunner runner(script, m);
    runner.set_notify_handler([&](const fdm::ScriptNotification& n) {
      if (n.event_name == "level" && fired_at[pass] < 0) fired_at[pass] = n.time_s;
    });
    runner.run_to_end();
    CHECK(runner.fire_count(2) >= 1);
  }
  INFO("lazy " << fired_at[0] << " s, eager " << fired_at[1] << " s");
  CHECK(fired_at[0] > 1.5);  // it took a while to roll 20 deg
  CHECK(fired_at[0] == fired_at[1]);
}

TEST_CASE("outputs on demand: dt, frame, h-sl-ft, h-agl-ft, p/q/r, Mach, qbar-area and cl-squared "
          "(which the step does not read) are computed when read, with their values (1e-15)",
          "[fdm][model][outputs]") {
  const auto def = aircraft("tactical_uav");
  using CP = fdm::CoreProperty;
  for (CP p : {CP::VelocitiesMach, CP::AeroQbarArea, CP::AeroClSquared, CP::PositionHAglFt,
               CP::VelocitiesPRadSec, CP::SimulationFrame}) {
    CHECK_FALSE(def->catalog().referenced(p));
  }
  fdm::Model m = trimmed(def, true);
  m.set_property("fcs/elevator-cmd-norm", -0.05);
  const std::size_t mach_i = static_cast<std::size_t>(fdm::index(CP::VelocitiesMach));
  const std::size_t frame_i = static_cast<std::size_t>(fdm::index(CP::SimulationFrame));
  const double mach_before = m.property_data()[mach_i];
  const double frame_before = m.property(CP::SimulationFrame);
  m.step(120);
  CHECK(m.property_data()[mach_i] == mach_before);  // not computed yet
  CHECK(m.property_data()[frame_i] == frame_before);
  const fdm::ModelState& s = m.state();
  CHECK(m.property(CP::SimulationFrame) == frame_before + 120.0);
  CHECK(m.property(CP::SimulationDtSec) == m.options().dt_s);
  CHECK(m.property(CP::VelocitiesMach) == s.mach);
  CHECK(m.property_data()[mach_i] != mach_before);
  CHECK(m.property(CP::PositionHSlFt) == Approx(s.altitude_msl_m / 0.3048).epsilon(1e-15));
  CHECK(m.property(CP::PositionHAglFt) == Approx(s.altitude_agl_m / 0.3048).epsilon(1e-15));
  CHECK(m.property(CP::VelocitiesPRadSec) == s.body_rates_rad_s.x());
  CHECK(m.property(CP::VelocitiesQRadSec) == s.body_rates_rad_s.y());
  CHECK(m.property(CP::VelocitiesRRadSec) == s.body_rates_rad_s.z());
  const double qbar_psf = m.property(CP::AeroQbarPsf);
  const double area_ft2 = m.property("metrics/Sw-sqft");
  REQUIRE(area_ft2 > 0.0);
  CHECK(m.property(CP::AeroQbarArea) == Approx(qbar_psf * area_ft2).epsilon(1e-15));
  const double cl = -m.property(CP::ForcesFwzAeroLbs) / (qbar_psf * area_ft2);
  CHECK(cl > 0.1);  // lift in cruise
  CHECK(m.property(CP::AeroClSquared) == Approx(cl * cl).epsilon(1e-14));
  // The Reynolds number with the viscosity the step no longer computes (Sutherland's law).
  const fdm::AtmosphereState atm = fdm::atmosphere_at_geometric(s.altitude_msl_m);
  const double re = s.true_airspeed_m_s * m.property("metrics/cbarw-ft") * 0.3048 / atm.kinematic_viscosity_m2_s;
  CHECK(m.property(CP::AeroRe) == Approx(re).epsilon(1e-12));
}
