// A ground impact: our light aircraft started with its CG 1 ft above the runway, its wheels
// 2.5 ft into the ground (data/aircraft/light_aircraft/runway.xml with altitudeAGL 1 ft instead
// of 3.45 ft, brakes set). The gear (12 600 lbf/ft of springs 2.5 ft deep) pushes with about 15
// times the weight (2 060 lbs) in the first step and
// throws the aircraft up and nose down. The step does not resolve that, so what the run does
// depends on the integrator: libfdm then flies on with JSBSim's integrators, as for a stiff
// damping in flight (JSBSim's p51d, whose reset00 starts 0.44 ft below the runway, agrees with
// the reference since: pitch 2.8 deg at most, 3.2 deg before).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kFtToM = 0.3048;

struct Attitude {
  double theta_deg, phi_deg, h_agl_ft;
};

// The light aircraft on the runway, CG at agl_ft, brakes set; the attitude at each of times_s.
std::vector<Attitude> drop(const fdm::ModelOptions& options, double agl_ft, const std::vector<double>& times_s) {
  const fs::path data = test_paths::source_dir() / "data";
  const auto def = fdm::AircraftDefinition::load(data, "light_aircraft");
  fdm::Model m(def, options);
  fdm::InitialConditions ic = fdm::load_initial_conditions(def->aircraft_dir() / "runway.xml");
  ic.altitude_agl_m = agl_ft * kFtToM;
  m.set_initial_conditions(ic);
  m.set_property("fcs/left-brake-cmd-norm", 1.0);
  m.set_property("fcs/right-brake-cmd-norm", 1.0);
  std::vector<Attitude> out;
  for (double t : times_s) {
    m.run_until(t);
    out.push_back({m.property("attitude/theta-deg"), m.property("attitude/phi-deg"), m.property("position/h-agl-ft")});
  }
  return out;
}

struct LogCapture {
  std::vector<std::string> messages;
  fdm::LogLevel before = fdm::log_level();
  LogCapture() {
    fdm::set_log_sink([this](fdm::LogLevel level, const std::string& text) {
      if (level == fdm::LogLevel::Info) messages.push_back(text);
    });
    fdm::set_log_level(fdm::LogLevel::Info);
  }
  ~LogCapture() {
    fdm::set_log_level(before);
    fdm::set_log_sink(nullptr);
  }
  int count(const std::string& what) const {
    int n = 0;
    for (const std::string& text : messages) n += text.find(what) != std::string::npos;
    return n;
  }
};

}  // namespace

TEST_CASE("a ground impact (gear force above 10 times the weight) switches to JSBSim's integrators: "
          "the bounce follows the reference JSBSim's",
          "[fdm][ground][integration]") {
  fdm::ModelOptions defaults;
  defaults.dt_s = 0.00833333333;
  const std::vector<double> times{0.9, 1.2, 3.0};
  const std::vector<Attitude> ours = drop(defaults, 1.0, times);
  for (const Attitude& a : ours) {
    REQUIRE(std::isfinite(a.theta_deg));
    REQUIRE(std::isfinite(a.phi_deg));
    REQUIRE(std::isfinite(a.h_agl_ft));
  }
  INFO("theta " << ours[0].theta_deg << ", " << ours[1].theta_deg << ", " << ours[2].theta_deg << " deg");
  // The reference JSBSim 2020.3 on the same files (script with the brakes set, dt 1/120 s):
  // theta -29.28 deg at 0.9 s (the deepest nose-down after the bounce), -18.26 deg at 1.2 s,
  // -2.37 deg at 3 s resting on the gear. RK4 throughout read -25.32 and -11.74 deg (4.0 and
  // 6.5 deg off); now -28.5 and -15.6.
  CHECK(std::fabs(ours[0].theta_deg - -29.28) < 1.5);
  CHECK(std::fabs(ours[1].theta_deg - -18.26) < 3.0);
  CHECK(std::fabs(ours[2].theta_deg - -2.37) < 0.5);
  CHECK(std::fabs(ours[2].h_agl_ft - 3.687) < 0.05);

  // The switch happens in the first step: the run is the one with JSBSim's integrators from the start.
  fdm::ModelOptions jsbsim = defaults;
  jsbsim.integrators = {fdm::Integrator::RectangularEuler, fdm::Integrator::AdamsBashforth2,
                        fdm::Integrator::RectangularEuler, fdm::Integrator::AdamsBashforth3};
  const std::vector<Attitude> reference = drop(jsbsim, 1.0, times);
  for (std::size_t i = 0; i < times.size(); ++i) {
    CHECK(ours[i].theta_deg == Approx(reference[i].theta_deg).margin(0.05));
    CHECK(ours[i].phi_deg == Approx(reference[i].phi_deg).margin(0.05));
  }
}

TEST_CASE("the impact switch is reported once (info) for the drop, and not made for a start at the "
          "resting height",
          "[fdm][ground][integration]") {
  fdm::ModelOptions defaults;
  defaults.dt_s = 0.00833333333;
  {
    LogCapture log;
    drop(defaults, 1.0, {2.0});
    CHECK(log.count("ground impact") == 1);
  }
  {
    LogCapture log;
    const std::vector<Attitude> rest = drop(defaults, 3.45, {5.0});
    CHECK(log.count("ground impact") == 0);
    CHECK(log.count("JSBSim's integrators") == 0);
    CHECK(std::fabs(rest[0].theta_deg) < 3.0);
  }
}
