// Rocket nozzle (<nozzle>): loading. JSBSim 2020.3's nozzle has one parameter, its exit area
// (<area>, FT2 or any area unit), and gives thrust = max(0, vacuum thrust - p_amb * area); the
// step is in rocket.cpp. The older nozzle elements (exit pressure, expansion ratio, efficiency,
// diameter) are no longer read by JSBSim: <pe> (still in most nozzle files) is accepted
// silently, the others with a warning. Any engine kind may drive a nozzle through
// nozzle_thrust_lbs (JSBSim's turbines can too).
#include <algorithm>

#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

void load_nozzle(const xml::Element& e, NozzleSpec& s) {
  e.warn_unknown_children({"area", "pe", "expr", "nzl_eff", "diam", "location", "orientation",
                           "orient", "documentation", "description"});
  for (const char* old : {"expr", "nzl_eff", "diam"}) {
    if (xml::Element o = e.child(old)) {
      o.warn(std::string("<") + old + "> is not used by JSBSim's nozzle (only <area> is); ignored");
    }
  }
  const xml::Element area = e.child("area");
  if (!area) e.fail("<nozzle> needs its exit <area> (JSBSim: \"Nozzle exit area must be given\")");
  s.area_ft2 = area.number("FT2");
  if (!(s.area_ft2 >= 0.0)) area.fail("<area> must not be negative");
}

double nozzle_thrust_lbs(const NozzleSpec& s, double vacuum_thrust_lbs, double p_amb_psf) {
  return std::max(0.0, vacuum_thrust_lbs - p_amb_psf * s.area_ft2);
}

}  // namespace fdm::internal
