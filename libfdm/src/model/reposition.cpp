// Model::reposition: the aircraft put at another place (and heading) in the middle of a run,
// keeping its clock, its attitude relative to the local level (heading optional), its velocity
// relative to the Earth and its body rates (body axes), and every FCS, engine and system state.
#include <cmath>
#include <string>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/model_impl.hpp"

namespace fdm {

namespace internal {
void set_rigid_state(ModelImpl& m, double lat, double lon, double alt, const Eigen::Matrix3d& R_ned_b,
                     const Eigen::Vector3d& v_body_earth, const Eigen::Vector3d& w_body_earth);
Eigen::Matrix3d R_ned_from_euler(double phi, double theta, double psi);
void settle_outputs(ModelImpl& m, double* v);
}  // namespace internal

void Model::reposition(double latitude_geod_rad, double longitude_rad, double altitude_msl_m,
                       std::optional<double> psi_rad) {
  if (!std::isfinite(latitude_geod_rad) || std::abs(latitude_geod_rad) > units::kPi / 2 + 1e-12) {
    throw Error("reposition: latitude must be finite and within -90..90 deg");
  }
  if (!std::isfinite(longitude_rad)) throw Error("reposition: longitude must be finite");
  if (!std::isfinite(altitude_msl_m) || altitude_msl_m < -1.0e5) {
    throw Error("reposition: altitude must be finite and above -100 km (got " + std::to_string(altitude_msl_m) +
                " m)");
  }
  if (psi_rad && !std::isfinite(*psi_rad)) throw Error("reposition: heading must be finite");
  if (impl_->diverged) throw Error("reposition: the model has diverged (set_initial_conditions() first)");
  const ModelState s = state();  // brings the deferred outputs (attitude, rates) up to date
  // The attitude relative to the local level frame is kept (with the new heading, if given), the
  // velocity relative to the Earth and the body rates relative to ECEF are kept in body axes: the
  // aircraft flies on at the new place as it flew at the old one.
  const Eigen::Matrix3d R_ned_b = psi_rad ? internal::R_ned_from_euler(s.phi_rad, s.theta_rad, *psi_rad)
                                          : s.q_ned_from_body.normalized().toRotationMatrix();
  internal::set_rigid_state(*impl_, latitude_geod_rad, longitude_rad, altitude_msl_m, R_ned_b, s.velocity_body_m_s,
                            s.body_rates_rad_s);
  internal::settle_outputs(*impl_, values_.data());
}

}  // namespace fdm
