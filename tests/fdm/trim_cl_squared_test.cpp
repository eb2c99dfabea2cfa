// A full trim of an aircraft whose drag reads aero/cl-squared (the lift coefficient of the last
// loads, squared, one frame old as JSBSim's): the trim's evaluations must see the coefficient of
// their own state, not of the evaluation before (found with JSBSim's 737, whose induced drag
// reads it: libfdm's trim failed at a quarter throttle where JSBSim trims at 0.92).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <cmath>

#include "fdm/model.hpp"

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("trim: an induced drag written with aero/cl-squared trims, and the trimmed state holds",
          "[fdm][trim]") {
  const fs::path data = test_paths::source_dir() / "data";
  test_paths::ScratchDir root("avsim_trim_cl_squared");
  fs::create_directory_symlink(data / "engine", root.path / "engine");
  std::string text = read(data / "aircraft/jet_target_drone/jet_target_drone.xml");
  // an extra induced drag, 0.3 * CL^2, in the 737's form
  const std::string extra =
      "      <function name=\"aero/force/test-induced-drag\">\n"
      "        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>\n"
      "          <property>aero/cl-squared</property><value>0.3</value></product>\n"
      "      </function>\n";
  const std::size_t at = text.find("<axis name=\"DRAG\">");
  REQUIRE(at != std::string::npos);
  text.insert(text.find('\n', at) + 1, extra);
  root.write("aircraft/induced/induced.xml", text);
  fs::copy_file(data / "aircraft/jet_target_drone/cruise.xml", root.path / "aircraft/induced/cruise.xml");
  const auto def = fdm::AircraftDefinition::load(root.path, "induced");
  fdm::Model m(def);
  m.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml"));
  m.set_engine_running(-1, true);
  m.set_property("fcs/throttle-cmd-norm", 0.0);
  REQUIRE_NOTHROW(m.trim(fdm::TrimMode::Full));
  const double throttle = m.property("fcs/throttle-cmd-norm");
  CHECK(throttle > 0.05);
  CHECK(throttle < 1.0);
  // the trimmed state is the model's: flown 10 s it stays within 0.5 kt and 20 ft
  const double vc0 = m.property("velocities/vc-kts");
  const double h0 = m.property("position/h-sl-ft");
  m.run_until(10.0);
  CHECK(std::isfinite(m.property("velocities/vc-kts")));
  CHECK(m.property("velocities/vc-kts") == Approx(vc0).margin(0.5));
  CHECK(m.property("position/h-sl-ft") == Approx(h0).margin(20.0));
}
