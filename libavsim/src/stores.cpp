// Stores: the ballistic fall of a released store, flown by libfdm (see avsim/stores.hpp).
#include "avsim/stores.hpp"

#include <cmath>
#include <sstream>

#include "avsim/terrain.hpp"
#include "guidance.hpp"

namespace avsim {

std::string StoreStation::validate() const {
  std::ostringstream os;
  if (station < 1 || station > 255) {
    os << "store station: station = " << station << " is outside [1, 255]";
  } else if (!store) {
    os << "store station " << station << ": no store aircraft";
  } else if (count < 0 || count > 1000) {
    os << "store station " << station << ": count = " << count << " is outside [0, 1000]";
  }
  return os.str();
}

namespace {
fdm::InitialConditions release_conditions(const fdm::ModelState& c, double ground_m) {
  fdm::InitialConditions ic;
  ic.latitude_geod_rad = c.latitude_geod_rad;
  ic.longitude_rad = c.longitude_rad;
  ic.altitude_msl_m = c.altitude_msl_m;
  ic.terrain_elevation_m = ground_m;
  ic.velocity_ned_m_s = c.velocity_ned_m_s;
  ic.psi_rad = c.psi_rad;
  ic.theta_rad = c.theta_rad;
  ic.phi_rad = c.phi_rad;
  ic.body_rates_rad_s = c.body_rates_rad_s;
  ic.wind_ned_m_s = c.wind_ned_m_s;
  return ic;
}
}  // namespace

FallingStore::FallingStore(std::shared_ptr<const fdm::AircraftDefinition> store,
                           const fdm::ModelState& carrier, std::shared_ptr<const Terrain> terrain,
                           double flat_elevation_m)
    : model_(std::move(store)), terrain_(std::move(terrain)), flat_elevation_m_(flat_elevation_m) {
  const double ground = terrain_ ? terrain_->elevation_m(carrier.latitude_geod_rad,
                                                         carrier.longitude_rad)
                                 : flat_elevation_m_;
  model_.set_initial_conditions(release_conditions(carrier, ground));
  impact_.store = model_.definition().name();
  impact_.release_latitude_rad = carrier.latitude_geod_rad;
  impact_.release_longitude_rad = carrier.longitude_rad;
  impact_.release_altitude_msl_m = carrier.altitude_msl_m;
}

bool FallingStore::step(double dt_s) {
  if (impacted_ || !(dt_s > 0.0) || !std::isfinite(dt_s)) return impacted_;
  const double h = model_.options().dt_s;
  carry_s_ += dt_s;
  while (carry_s_ >= h - 1e-12 && !impacted_) {
    carry_s_ -= h;
    const fdm::ModelState before = model_.state();
    model_.step();
    const fdm::ModelState& s = model_.state();
    const double ground = terrain_ ? terrain_->elevation_m(s.latitude_geod_rad, s.longitude_rad)
                                   : flat_elevation_m_;
    const double above = s.altitude_msl_m - ground;
    if (above > 0.0 && std::isfinite(above)) continue;
    // Came down within this step: interpolate to the ground.
    const double above_before = before.altitude_msl_m - ground;
    double f = 1.0;
    if (std::isfinite(above) && above_before > above) f = above_before / (above_before - above);
    f = internal::clampd(f, 0.0, 1.0);
    impact_.latitude_rad = before.latitude_geod_rad + f * (s.latitude_geod_rad - before.latitude_geod_rad);
    impact_.longitude_rad = before.longitude_rad + f * (s.longitude_rad - before.longitude_rad);
    impact_.altitude_msl_m = ground;
    impact_.impact_time_s = before.time_s + f * (s.time_s - before.time_s);
    const Eigen::Vector3d v = before.velocity_ned_m_s + f * (s.velocity_ned_m_s - before.velocity_ned_m_s);
    impact_.impact_speed_m_s = v.norm();
    impact_.impact_angle_rad = std::atan2(v.z(), std::hypot(v.x(), v.y()));
    const internal::LocalFrame frame(impact_.release_latitude_rad, impact_.release_longitude_rad);
    impact_.ground_range_m = frame.to_ne(impact_.latitude_rad, impact_.longitude_rad).norm();
    impacted_ = true;
  }
  return impacted_;
}

}  // namespace avsim
