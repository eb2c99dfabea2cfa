// A model set back to its initial conditions flies the same run again to the bit, whatever it
// flew in between (ModelImpl::restart_tracking: the Earth angle's incremental sine and cosine,
// the pressure series, the geodetic start and alpha/beta start afresh when a state is set).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "fdm/model.hpp"
#include "test_paths.hpp"

namespace {

// Index of the first property whose bits differ, -1 if none.
long first_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return static_cast<long>(i);
  }
  return -1;
}

// From the file's cruise, trimmed, `steps` steps hands off: every property after the last.
std::vector<double> fly_from_cruise(fdm::Model& m, const fdm::InitialConditions& ic, int steps) {
  m.set_property("fcs/elevator-cmd-norm", 0.0);
  m.set_initial_conditions(ic);
  m.trim(fdm::TrimMode::Longitudinal);
  m.step(steps);
  return m.property_values();
}

}  // namespace

TEST_CASE("a run repeated after set_initial_conditions gives the same bits after a different flight in between",
          "[fdm][model]") {
  const auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav");
  const fdm::InitialConditions ic = fdm::load_initial_conditions(def->aircraft_dir() / "cruise.xml");

  fdm::Model fresh(def);
  const std::vector<double> first = fly_from_cruise(fresh, ic, 600);

  fdm::Model reused(def);
  // A different flight first: 7.5 s of a pull-up from the same cruise, some metres and degrees away.
  reused.set_initial_conditions(ic);
  const double start_m = reused.state().altitude_msl_m;
  reused.set_property("fcs/elevator-cmd-norm", -0.3);
  reused.step(900);
  const double moved_m = reused.state().altitude_msl_m - start_m;
  INFO("altitude change of the flight in between: " << moved_m << " m");
  CHECK(std::abs(moved_m) > 5.0);

  const std::vector<double> again = fly_from_cruise(reused, ic, 600);
  const long d = first_difference(first, again);
  INFO("first differing property: " << (d >= 0 ? reused.catalog().name(static_cast<fdm::PropertyIndex>(d)) : "none"));
  CHECK(d == -1);
  CHECK(reused.time_s() == fresh.time_s());
  // The run is not trivially at rest: the aircraft has moved and turned.
  CHECK(std::abs(reused.property("position/distance-from-start-mag-mt")) > 100.0);
}
