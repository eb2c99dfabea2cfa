// A damping moment too stiff for libfdm's default integration: the stiff glider
// (data/aircraft/stiff_glider), whose yaw damping against its 2.5 slug ft^2 of Izz is about
// -210 /s, 1.76 over the 0.0083 s step. RK4 with the moment extrapolated linearly over the step
// amplifies that (stable only below 1; JSBSim's paraglider diverged in 3 s, this glider in
// 0.17 s). libfdm watches for the moment's step-rate oscillation that grows, and then flies on
// with JSBSim's own integrators (rectangular Euler for the rates and attitude, stable below 2),
// as the reference JSBSim does (data/scripts/stiff_glider_glide.xml is flown by both in the
// corpus ctest).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fdm/log.hpp"
#include "fdm/model.hpp"

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct Glide {
  double heading_deg, yaw_rate_rad_s, roll_deg, altitude_ft;
};

Glide glide(const fdm::ModelOptions& options, double until_s) {
  const fs::path data = test_paths::source_dir() / "data";
  const auto def = fdm::AircraftDefinition::load(data, "stiff_glider");
  fdm::Model m(def, options);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "glide.xml"));
  m.run_until(until_s);
  return Glide{m.property("attitude/psi-deg"), m.property("velocities/r-rad_sec"), m.property("attitude/phi-deg"),
               m.property("position/h-sl-ft")};
}

}  // namespace

TEST_CASE("a yaw damping too stiff for RK4 with the extrapolated moment: the glide stays finite and "
          "damped, as with JSBSim's integrators from the start",
          "[fdm][integration]") {
  fdm::ModelOptions defaults;
  defaults.dt_s = 0.00833333;
  const Glide ours = glide(defaults, 20.0);
  INFO("heading " << ours.heading_deg << " deg, r " << ours.yaw_rate_rad_s << " rad/s, roll " << ours.roll_deg
                  << " deg, altitude " << ours.altitude_ft << " ft");
  REQUIRE(std::isfinite(ours.heading_deg));
  REQUIRE(std::isfinite(ours.yaw_rate_rad_s));
  REQUIRE(std::isfinite(ours.altitude_ft));
  // the sideslip's yaw is damped out: the reference JSBSim 2020.3 ends at 89.997 deg, r 5e-9 rad/s
  CHECK(std::fabs(ours.yaw_rate_rad_s) < 1e-5);
  CHECK(std::fabs(ours.heading_deg - 90.0) < 1.0);
  CHECK(std::fabs(ours.roll_deg) < 0.1);
  // a glide: about 5 ft/s down for 20 s
  CHECK(ours.altitude_ft < 3000.0 - 50.0);
  CHECK(ours.altitude_ft > 3000.0 - 200.0);

  // JSBSim's integrators chosen from the start fly the same glide
  fdm::ModelOptions jsbsim = defaults;
  jsbsim.integrators = {fdm::Integrator::RectangularEuler, fdm::Integrator::AdamsBashforth2,
                        fdm::Integrator::RectangularEuler, fdm::Integrator::AdamsBashforth3};
  const Glide reference = glide(jsbsim, 20.0);
  INFO("with JSBSim's integrators throughout: heading " << reference.heading_deg << " deg, altitude "
                                                       << reference.altitude_ft << " ft");
  CHECK(std::fabs(ours.heading_deg - reference.heading_deg) < 0.5);
  CHECK(std::fabs(ours.altitude_ft - reference.altitude_ft) < 0.5);
}

TEST_CASE("the switch to JSBSim's integrators is reported (info) for the stiff glider, and not made "
          "for an ordinary aircraft in the same time",
          "[fdm][integration]") {
  std::vector<std::string> messages;
  fdm::set_log_sink([&](fdm::LogLevel level, const std::string& text) {
    if (level == fdm::LogLevel::Info) messages.push_back(text);
  });
  const fdm::LogLevel before = fdm::log_level();
  fdm::set_log_level(fdm::LogLevel::Info);
  const fs::path data = test_paths::source_dir() / "data";
  {
    const auto def = fdm::AircraftDefinition::load(data, "stiff_glider");
    fdm::Model m(def);
    m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "glide.xml"));
    m.run_until(2.0);
  }
  int switches = 0;
  for (const std::string& text : messages) switches += text.find("JSBSim's integrators") != std::string::npos;
  CHECK(switches == 1);
  messages.clear();
  {
    const auto def = fdm::AircraftDefinition::load(data, "light_aircraft");
    fdm::Model m(def);
    m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
    m.run_until(20.0);
  }
  for (const std::string& text : messages) CHECK(text.find("JSBSim's integrators") == std::string::npos);
  fdm::set_log_level(before);
  fdm::set_log_sink(nullptr);
}
