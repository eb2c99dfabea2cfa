// propulsion/set-running and propulsion/engine[i]/set-running written by a script (or through
// set_property) start the engines and leave the mixture command as the script wrote it, as
// JSBSim does: there the mixture position follows the command from the next FCS pass. libfdm
// used to overwrite the command with p/p_sl for good (0.74 at 8000 ft), and a JSBSim script that
// wrote the mixture before set-running (the survey's Boeing314 run) flew with 40 % less engine
// power than in JSBSim. (An initial condition's <running> still sets the command, as before.)
// Uses tests/data/jsbsim_format/aircraft/fmt_plane (a piston single of our own, reset00 at
// 4000 ft with <running> -1).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "fdm/model.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

fs::path format_root() { return test_paths::source_dir() / "tests/data/jsbsim_format"; }

fdm::Model make_model() {
  fdm::Model m(fdm::AircraftDefinition::load(format_root(), "fmt_plane"));
  m.set_initial_conditions(fdm::load_initial_conditions(format_root() / "aircraft/fmt_plane/reset00.xml"));
  return m;
}

}  // namespace

TEST_CASE("set-running: propulsion/set-running written after the mixture keeps the mixture command (exact)",
          "[fdm][propulsion]") {
  fdm::Model m = make_model();
  m.set_property("propulsion/engine/set-running", 0.0);  // stop ...
  CHECK(m.property("propulsion/engine/set-running") == 0.0);
  m.set_property("fcs/mixture-cmd-norm", 1.0);
  m.set_property("propulsion/set-running", -1);  // ... and start every engine again
  CHECK(m.property("fcs/mixture-cmd-norm") == 1.0);
  CHECK(m.property("propulsion/engine/set-running") == 1.0);
  m.step();
  m.step();
  CHECK(m.property("fcs/mixture-pos-norm") == 1.0);
  CHECK(m.property("propulsion/engine/engine-rpm") > 500.0);
}

TEST_CASE("set-running: engine[0]/set-running written after the mixture keeps the mixture command (exact)",
          "[fdm][propulsion]") {
  fdm::Model m = make_model();
  m.set_property("propulsion/engine/set-running", 0.0);
  m.set_property("fcs/mixture-cmd-norm", 0.95);
  m.set_property("propulsion/engine/set-running", 1.0);
  CHECK(m.property("fcs/mixture-cmd-norm") == 0.95);
  m.step();
  m.step();
  CHECK(m.property("fcs/mixture-pos-norm") == 0.95);
}

TEST_CASE("simulation/reset on an aircraft with engines goes back to the initial conditions",
          "[fdm][model]") {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  const double h0 = m.state().altitude_msl_m;
  m.set_property("fcs/elevator-cmd-norm", -0.3);
  m.step(600);
  REQUIRE(m.time_s() > 4.9);
  REQUIRE(std::abs(m.state().altitude_msl_m - h0) > 1.0);
  m.set_property("simulation/reset", 1.0);
  CHECK(m.time_s() == 0.0);
  CHECK(m.state().altitude_msl_m == Approx(h0).margin(1e-6));
}
