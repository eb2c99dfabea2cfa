// Tests of JSBSim's atmosphere/ inputs on a Model (libfdm/src/model/atmosphere_inputs.cpp):
// the gust and turbulence properties, psiw-rad and wind-mag-fps, delta-T, SL-graded-delta-T and
// P-sl-psf; and the offset-day atmosphere they build (fdm/atmosphere.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numbers>
#include <string>
#include <vector>

#include "fdm/atmosphere.hpp"
#include "fdm/disturbances.hpp"
#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

std::shared_ptr<const fdm::AircraftDefinition> light_aircraft() {
  static const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "light_aircraft");
  return def;
}

fdm::Model trimmed() {
  fdm::Model m(light_aircraft());
  m.set_initial_conditions(fdm::load_initial_conditions(light_aircraft()->aircraft_dir() / "cruise.xml"));
  m.trim(fdm::TrimMode::Longitudinal);
  return m;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("every aircraft publishes JSBSim's wind and atmosphere inputs with JSBSim's defaults",
          "[fdm][atmosphere][gust]") {
  const fdm::Model m = trimmed();
  CHECK(m.property("atmosphere/turb-type") == 3.0);
  CHECK(m.property("atmosphere/turb-rate") == 10.0);
  CHECK(m.property("atmosphere/turb-gain") == 1.0);
  CHECK(m.property("atmosphere/turb-rhythmicity") == 0.1);
  CHECK(m.property("atmosphere/turbulence/milspec/severity") == 0.0);
  CHECK(m.property("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps") == 0.0);
  for (const char* name : {"atmosphere/cosine-gust/start", "atmosphere/cosine-gust/frame", "atmosphere/gust-north-fps",
                           "atmosphere/turb-down-fps", "atmosphere/total-wind-north-fps", "atmosphere/delta-T",
                           "atmosphere/SL-graded-delta-T", "atmosphere/updownburst/number-of-cells",
                           "atmosphere/randomseed"}) {
    INFO(name);
    CHECK(m.find_property(name) != fdm::kNoProperty);
    CHECK(m.property(name) == 0.0);
  }
}

TEST_CASE("a cosine gust written through the properties flies as JSBSim's (the first step zero)",
          "[fdm][gust]") {
  fdm::Model m = trimmed();
  const double dt = m.options().dt_s;
  const double alpha0 = m.property("aero/alpha-deg");
  m.set_property("atmosphere/cosine-gust/startup-duration-sec", 1.0);
  m.set_property("atmosphere/cosine-gust/steady-duration-sec", 2.0);
  m.set_property("atmosphere/cosine-gust/end-duration-sec", 1.0);
  m.set_property("atmosphere/cosine-gust/magnitude-ft_sec", 15.0);
  m.set_property("atmosphere/cosine-gust/frame", 3.0);
  m.set_property("atmosphere/cosine-gust/Z-velocity-ft_sec", -1.0);
  m.set_property("atmosphere/cosine-gust/start", 1.0);
  // write-only in JSBSim: they read 0
  CHECK(m.property("atmosphere/cosine-gust/start") == 0.0);
  CHECK(m.property("atmosphere/cosine-gust/magnitude-ft_sec") == 0.0);
  double alpha_max = alpha0;
  for (int k = 1; k <= 300; ++k) {
    m.step();
    alpha_max = std::max(alpha_max, m.property("aero/alpha-deg"));
    const double expected = -15.0 * fdm::cosine_gust_factor(1.0, 2.0, 1.0, k * dt);
    INFO("step " << k);
    REQUIRE(m.property("atmosphere/total-wind-down-fps") == Approx(expected).margin(1e-9));
  }
  CHECK(m.property("atmosphere/wind-down-fps") == 0.0);  // the steady wind is not the gust
  CHECK(alpha_max > alpha0 + 1.0);  // 15 ft/s up at 177 ft/s, built up over 1 s: +1.45 deg
  m.step(300);
  CHECK(m.property("atmosphere/total-wind-down-fps") == 0.0);  // over
}

TEST_CASE("without a gust or turbulence the inputs change nothing: the same bits as before any write",
          "[fdm][gust][turbulence]") {
  fdm::Model a = trimmed();
  fdm::Model b = trimmed();
  b.set_property("atmosphere/turb-type", 0.0);
  b.set_property("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", 30.0);  // severity 0: off
  b.set_property("atmosphere/cosine-gust/magnitude-ft_sec", 12.0);                  // not started
  b.set_property("atmosphere/delta-T", 0.0);
  b.set_property("atmosphere/gust-north-fps", 0.0);
  b.set_property("atmosphere/turb-type", 3.0);
  a.step(600);
  b.step(600);
  std::vector<double> va = a.property_values(), vb = b.property_values();
  for (const char* name : {"atmosphere/turb-type", "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"}) {
    va[static_cast<std::size_t>(a.find_property(name))] = 0.0;
    vb[static_cast<std::size_t>(b.find_property(name))] = 0.0;
  }
  CHECK(same_bits(va, vb));
}

TEST_CASE("steady gust, psiw-rad and wind-mag-fps act on the wind as JSBSim's setters do", "[fdm][gust]") {
  fdm::Model m = trimmed();
  m.set_property("atmosphere/wind-north-fps", 10.0);
  m.step();
  CHECK(m.property("atmosphere/psiw-rad") == Approx(0.0).margin(1e-15));
  CHECK(m.property("atmosphere/wind-mag-fps") == Approx(10.0));
  m.set_property("atmosphere/psiw-rad", 0.5 * kPi);  // turned to blow towards the east
  m.step();
  CHECK(m.property("atmosphere/wind-north-fps") == Approx(0.0).margin(1e-12));
  CHECK(m.property("atmosphere/wind-east-fps") == Approx(10.0));
  CHECK(m.property("atmosphere/psiw-rad") == Approx(0.5 * kPi));
  m.set_property("atmosphere/wind-mag-fps", 20.0);  // along psiw
  m.step();
  CHECK(m.property("atmosphere/wind-east-fps") == Approx(20.0));
  m.set_property("atmosphere/gust-north-fps", 7.0);
  m.step();
  CHECK(m.property("atmosphere/wind-north-fps") == Approx(0.0).margin(1e-12));
  CHECK(m.property("atmosphere/total-wind-north-fps") == Approx(7.0));
  CHECK(m.property("atmosphere/total-wind-east-fps") == Approx(20.0));
  CHECK(m.property("atmosphere/gust-north-fps") == 7.0);
  // in calm air a speed goes north (JSBSim's SetWindspeed with psiw 0)
  fdm::Model calm = trimmed();
  calm.set_property("atmosphere/wind-mag-fps", 5.0);
  calm.step();
  CHECK(calm.property("atmosphere/wind-north-fps") == Approx(5.0));
}

TEST_CASE("Milspec turbulence through the properties: rates and velocities published, frozen by type 0, "
          "reproducible with atmosphere/randomseed",
          "[fdm][turbulence]") {
  auto fly = [](double seed, int type_after) {
    fdm::Model m = trimmed();
    m.set_property("atmosphere/randomseed", seed);
    m.set_property("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", 50.0);
    m.set_property("atmosphere/turbulence/milspec/severity", 4.0);
    m.step(240);
    m.set_property("atmosphere/turb-type", type_after);
    m.step(10);
    return m;
  };
  const fdm::Model a = fly(7.0, 3), b = fly(7.0, 3), c = fly(8.0, 3);
  const double turb = a.property("atmosphere/turb-down-fps");
  CHECK(std::isfinite(turb));
  CHECK(turb != 0.0);
  CHECK(a.property("atmosphere/p-turb-rad_sec") != 0.0);
  CHECK(a.property("atmosphere/total-wind-down-fps") == Approx(turb));
  CHECK(b.property("atmosphere/turb-down-fps") == turb);
  CHECK(c.property("atmosphere/turb-down-fps") != turb);
  // int properties in JSBSim: a fraction is cut off
  fdm::Model m = trimmed();
  m.set_property("atmosphere/turbulence/milspec/severity", 4.9);
  CHECK(m.property("atmosphere/turbulence/milspec/severity") == 4.0);
  m.set_property("atmosphere/turb-type", 2.5);
  CHECK(m.property("atmosphere/turb-type") == 2.0);
  // 4000 ft: sigma is the moderate curve's 10.3 ft/s, the samples of the order of it
  CHECK(std::fabs(turb) < 60.0);
  // type 0 keeps the last values (JSBSim 2020.3), so the wind stays
  fdm::Model frozen = fly(7.0, 0);
  const double held = frozen.property("atmosphere/turb-north-fps");
  frozen.step(50);
  CHECK(frozen.property("atmosphere/turb-north-fps") == held);
  CHECK(frozen.property("atmosphere/total-wind-north-fps") == Approx(held));
}

TEST_CASE("delta-T, SL-graded-delta-T and P-sl-psf build JSBSim's offset day", "[fdm][atmosphere]") {
  fdm::Model m = trimmed();
  const double h_m = m.state().altitude_msl_m;
  m.set_property("atmosphere/delta-T", 27.0);  // R
  m.step();
  const double h1 = m.state().altitude_msl_m;
  const fdm::AtmosphereState expected =
      fdm::Atmosphere(fdm::AtmosphereOptions{.delta_temperature_k = 15.0, .pressure_follows_temperature = true})
          .at_geometric(h1);
  CHECK(m.property("atmosphere/T-R") == Approx(expected.temperature_k * 1.8).epsilon(1e-12));
  CHECK(m.property("atmosphere/P-psf") * fdm::units::kPsfToPa == Approx(expected.pressure_pa).epsilon(1e-12));
  CHECK(m.property("atmosphere/T-sl-R") == Approx(518.67 + 27.0).epsilon(1e-12));
  CHECK(m.property("atmosphere/delta-T") == 27.0);
  // a warm day's pressure falls more slowly: higher than the standard day's at 4000 ft
  CHECK(expected.pressure_pa > fdm::atmosphere_at_geometric(h1).pressure_pa * 1.001);
  (void)h_m;
  m.set_property("atmosphere/SL-graded-delta-T", -18.0);
  CHECK(m.property("atmosphere/SL-graded-delta-T") == Approx(-18.0 / 298556.4304).epsilon(1e-15));
  m.set_property("atmosphere/P-sl-psf", 2050.0);
  m.step();
  CHECK(m.property("atmosphere/P-sl-psf") == Approx(2050.0).epsilon(1e-12));
  CHECK(m.property("atmosphere/T-sl-R") == Approx(518.67 + 27.0 - 18.0).epsilon(1e-12));
  REQUIRE_THROWS_AS(m.set_property("atmosphere/delta-T", 1000.0), fdm::Error);
  REQUIRE_THROWS_WITH(m.set_property("atmosphere/cosine-gust/magnitude-ft_sec", NAN),
                      Catch::Contains("atmosphere/cosine-gust/magnitude-ft_sec") && Catch::Contains("finite"));
}

TEST_CASE("the offset day: JSBSim's hydrostatic profile of a temperature offset and graded delta",
          "[fdm][atmosphere]") {
  const double g0 = fdm::kStandardGravity_m_s2, R = fdm::kAirGasConstant_j_kg_k;
  SECTION("offset only: troposphere in closed form") {
    const fdm::Atmosphere a(fdm::AtmosphereOptions{.delta_temperature_k = 10.0, .pressure_follows_temperature = true});
    for (double h : {0.0, 1000.0, 5000.0, 10000.0}) {
      const double H = fdm::geopotential_from_geometric_m(h);
      const double t0 = 298.15, L = -0.0065;
      const fdm::AtmosphereState s = a.at_geometric(h);
      CHECK(s.temperature_k == Approx(t0 + L * H).epsilon(1e-13));
      CHECK(s.pressure_pa == Approx(101325.0 * std::pow(t0 / (t0 + L * H), g0 / (R * L))).epsilon(1e-12));
      CHECK(s.density_kg_m3 == Approx(s.pressure_pa / (R * s.temperature_k)).epsilon(1e-14));
    }
  }
  SECTION("graded delta: faded out at 91 km', continuous at the layer bases") {
    const fdm::Atmosphere a(fdm::AtmosphereOptions{.sea_level_graded_delta_temperature_k = -10.0,
                                                   .pressure_follows_temperature = true});
    CHECK(a.at_geometric(0.0).temperature_k == Approx(278.15).epsilon(1e-14));
    CHECK(a.at_geometric(0.0).pressure_pa == Approx(101325.0).epsilon(1e-14));
    const double h91 = fdm::geometric_from_geopotential_m(91000.0);
    CHECK(a.at_geometric(h91).temperature_k == Approx(fdm::atmosphere_at_geometric(h91).temperature_k).epsilon(1e-12));
    for (double H : {11000.0, 20000.0, 32000.0, 47000.0}) {
      const double below = fdm::geometric_from_geopotential_m(H - 1e-6), above = fdm::geometric_from_geopotential_m(H + 1e-6);
      CHECK(a.at_geometric(below).pressure_pa == Approx(a.at_geometric(above).pressure_pa).epsilon(1e-9));
      CHECK(a.at_geometric(below).temperature_k == Approx(a.at_geometric(above).temperature_k).epsilon(1e-9));
    }
  }
  SECTION("without pressure_follows_temperature, or with no offset: the standard profile, its bits") {
    for (const fdm::AtmosphereOptions& o : {fdm::AtmosphereOptions{.delta_temperature_k = 10.0},
                                            fdm::AtmosphereOptions{.sea_level_pressure_pa = 100000.0,
                                                                   .pressure_follows_temperature = true}}) {
      const fdm::Atmosphere a(o);
      for (double h : {0.0, 1234.5, 15000.0}) {
        const fdm::AtmosphereState s = a.at_geometric(h);
        const fdm::AtmosphereState r = fdm::atmosphere_at_geometric(h, o.delta_temperature_k, o.sea_level_pressure_pa);
        CHECK(std::memcmp(&s.pressure_pa, &r.pressure_pa, sizeof(double)) == 0);
        CHECK(std::memcmp(&s.temperature_k, &r.temperature_k, sizeof(double)) == 0);
      }
    }
  }
  fdm::AtmosphereOptions bad{.sea_level_graded_delta_temperature_k = 200.0};
  std::string error;
  CHECK_FALSE(bad.is_valid(&error));
  CHECK(error.find("sea_level_graded_delta_temperature_k") != std::string::npos);
}

TEST_CASE("a <system> writing the inputs: applied in the step after; a bad value is reported, not thrown",
          "[fdm][atmosphere][gust]") {
  namespace fs = std::filesystem;
  const fs::path data = test_paths::source_dir() / "data";
  test_paths::ScratchDir root("avsim_system_inputs");
  fs::create_directory_symlink(data / "engine", root.path / "engine");
  std::string text;
  {
    std::ifstream in(data / "aircraft/light_aircraft/light_aircraft.xml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  text.insert(text.rfind("</fdm_config>"),
              "  <system name=\"inputs\">\n    <channel name=\"inputs\">\n"
              "      <fcs_function name=\"test/gust-north\"><function><value>6</value></function>"
              "<output>atmosphere/gust-north-fps</output></fcs_function>\n"
              "      <fcs_function name=\"test/delta-T\"><function><product><value>1000</value>"
              "<property>test/too-hot</property></product></function>"
              "<output>atmosphere/delta-T</output></fcs_function>\n"
              "    </channel>\n  </system>\n");
  root.write("aircraft/gusty/gusty.xml", text);
  fs::copy_file(data / "aircraft/light_aircraft/cruise.xml", root.path / "aircraft/gusty/cruise.xml");
  const auto def = fdm::AircraftDefinition::load(root.path, "gusty");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  m.step();
  m.step();
  CHECK(m.property("atmosphere/total-wind-north-fps") == Approx(6.0));
  CHECK(m.property("atmosphere/wind-north-fps") == 0.0);
  std::vector<std::string> warnings;
  fdm::set_log_sink([&warnings](fdm::LogLevel, const std::string& message) { warnings.push_back(message); });
  const double t_r = m.property("atmosphere/T-R");
  m.set_property("test/too-hot", 1.0);  // the system now writes delta-T = 1000 R: out of range
  REQUIRE_NOTHROW(m.step(3));
  fdm::set_log_sink(nullptr);
  CHECK(m.property("atmosphere/T-R") == Approx(t_r).margin(0.05));  // not applied
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("a <system> of aircraft") != std::string::npos);
  CHECK(warnings[0].find("delta_temperature_k") != std::string::npos);
}

TEST_CASE("a vertical wind enters the air-relative velocity: a 10 ft/s downdraft lowers alpha by "
          "about atan(10 / vt)", "[fdm][atmosphere][wind]") {
  fdm::Model calm = trimmed();
  fdm::Model down = trimmed();
  down.set_property("atmosphere/wind-down-fps", 10.0);
  calm.step();
  down.step();
  const double vt_fps = calm.property("velocities/vt-fps");
  const double a_calm = calm.property("aero/alpha-rad");
  const double a_down = down.property("aero/alpha-rad");
  REQUIRE(std::isfinite(vt_fps));
  REQUIRE(std::isfinite(a_calm));
  REQUIRE(std::isfinite(a_down));
  REQUIRE(vt_fps > 100.0);
  CHECK(down.property("atmosphere/total-wind-down-fps") == Approx(10.0));
  // Sinking air: the aircraft moves up through it, the relative wind comes from above.
  const double expected = -std::atan(10.0 / vt_fps);
  CHECK(a_down - a_calm == Approx(expected).epsilon(0.05));
  // And the other way for an updraft.
  fdm::Model up = trimmed();
  up.set_property("atmosphere/wind-down-fps", -10.0);
  up.step();
  CHECK(up.property("aero/alpha-rad") - a_calm == Approx(-expected).epsilon(0.05));
}
