// JSBSim's ic/ properties: what they read after set_initial_conditions() and what a write changes
// in the stored initial conditions (see ic_properties.hpp).
#include "model/ic_properties.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "fdm/model.hpp"
#include "fdm/units.hpp"

namespace fdm::internal {

namespace u = units;

namespace {

// Names in IcProperty order (JSBSim's FGInitialCondition names; units in the names).
constexpr std::array<const char*, static_cast<std::size_t>(IcProperty::Count)> kNames = {
    "ic/h-sl-ft",     "ic/h-agl-ft",     "ic/terrain-elevation-ft", "ic/lat-geod-deg", "ic/lat-geod-rad",
    "ic/long-gc-deg", "ic/long-gc-rad",  "ic/mach",                 "ic/vc-kts",       "ic/vt-kts",
    "ic/vt-fps",      "ic/u-fps",        "ic/v-fps",                "ic/w-fps",        "ic/vn-fps",
    "ic/ve-fps",      "ic/vd-fps",       "ic/alpha-deg",            "ic/alpha-rad",    "ic/beta-deg",
    "ic/beta-rad",    "ic/gamma-deg",    "ic/gamma-rad",            "ic/phi-deg",      "ic/phi-rad",
    "ic/theta-deg",   "ic/theta-rad",    "ic/psi-true-deg",         "ic/psi-true-rad", "ic/p-rad_sec",
    "ic/q-rad_sec",   "ic/r-rad_sec",    "ic/roc-fps",              "ic/roc-fpm",
};

bool has_velocity_vector(const InitialConditions& ic) {
  return ic.velocity_body_m_s || ic.velocity_ned_m_s || ic.velocity_ecef_m_s || ic.velocity_eci_m_s;
}

void clear_velocity_vectors(InitialConditions& ic) {
  ic.velocity_body_m_s.reset();
  ic.velocity_ned_m_s.reset();
  ic.velocity_ecef_m_s.reset();
  ic.velocity_eci_m_s.reset();
}

void clear_airspeeds(InitialConditions& ic) {
  ic.true_airspeed_m_s.reset();
  ic.calibrated_airspeed_m_s.reset();
  ic.mach.reset();
}

// The speed becomes an airspeed along the body-axis direction the state has (alpha, beta), as
// JSBSim's speed setters keep the direction of the airspeed in the body frame.
void speed_as_airspeed(const ModelState& s, InitialConditions& ic) {
  if (has_velocity_vector(ic)) {
    clear_velocity_vectors(ic);
    ic.true_airspeed_m_s = s.true_airspeed_m_s;
    if (!ic.alpha_rad) ic.alpha_rad = s.alpha_rad;
    if (!ic.beta_rad) ic.beta_rad = s.beta_rad;
  }
  if (!ic.true_airspeed_m_s && !ic.mach && !ic.calibrated_airspeed_m_s) ic.true_airspeed_m_s = s.true_airspeed_m_s;
}

// The position becomes latitude, longitude and altitude (of the state where the conditions gave
// an ECEF position or a radius), so that one of them can be written.
void position_as_geodetic(const ModelState& s, InitialConditions& ic) {
  if (ic.position_ecef_m || ic.radius_m) {
    ic.position_ecef_m.reset();
    ic.radius_m.reset();
    ic.latitude_geod_rad = s.latitude_geod_rad;
    ic.longitude_rad = s.longitude_rad;
    ic.altitude_msl_m = s.altitude_msl_m;
  }
}

// The attitude becomes Euler angles (of the state where the conditions gave a quaternion).
void attitude_as_euler(const ModelState& s, InitialConditions& ic) {
  if (ic.q_ecef_from_body) {
    ic.q_ecef_from_body.reset();
    ic.phi_rad = s.phi_rad;
    ic.theta_rad = s.theta_rad;
    ic.psi_rad = s.psi_rad;
  }
}

void set_body_rate(int axis, double value, const ModelState& s, InitialConditions& ic) {
  if (ic.body_rates_local_rad_s || ic.body_rates_ecef_rad_s || ic.body_rates_eci_rad_s) {
    ic.body_rates_local_rad_s.reset();
    ic.body_rates_ecef_rad_s.reset();
    ic.body_rates_eci_rad_s.reset();
    ic.body_rates_rad_s = s.body_rates_rad_s;
  }
  ic.body_rates_rad_s[axis] = value;
}

void set_velocity_component(bool ned, int axis, double value_m_s, const ModelState& s, InitialConditions& ic) {
  Eigen::Vector3d v = ned ? ic.velocity_ned_m_s.value_or(s.velocity_ned_m_s) : ic.velocity_body_m_s.value_or(s.velocity_body_m_s);
  v[axis] = value_m_s;
  clear_velocity_vectors(ic);
  clear_airspeeds(ic);
  if (ned) ic.velocity_ned_m_s = v;
  else ic.velocity_body_m_s = v;
}

}  // namespace

void intern_ic_properties(PropertyCatalog& catalog) {
  for (const char* name : kNames) catalog.intern(name, 0.0);
}

void IcPropertyIndices::find_in(const PropertyCatalog& catalog) {
  lo = 0;
  hi = -1;
  bool first = true;
  for (std::size_t k = 0; k < kNames.size(); ++k) {
    index[k] = catalog.find(kNames[k]);
    if (index[k] == kNoProperty) continue;
    if (first || index[k] < lo) lo = index[k];
    if (first || index[k] > hi) hi = index[k];
    first = false;
  }
}

IcProperty IcPropertyIndices::which(PropertyIndex i) const {
  if (!may_hold(i)) return IcProperty::Count;
  for (std::size_t k = 0; k < index.size(); ++k) {
    if (index[k] == i) return static_cast<IcProperty>(k);
  }
  return IcProperty::Count;
}

void publish_ic_properties(const IcPropertyIndices& ix, const InitialConditions& ic, const ModelState& s,
                           double* values) {
  const double gamma = s.ground_speed_m_s > 0.0 || s.velocity_ned_m_s.z() != 0.0
                           ? std::atan2(-s.velocity_ned_m_s.z(), s.ground_speed_m_s)
                           : 0.0;
  const double lat = s.latitude_geod_rad, lon = s.longitude_rad;
  const double v[] = {
      s.altitude_msl_m / u::kFtToM, s.altitude_agl_m / u::kFtToM, ic.terrain_elevation_m / u::kFtToM,
      lat * u::kRadToDeg, lat, lon * u::kRadToDeg, lon,
      s.mach, s.calibrated_airspeed_m_s / u::kKtToMPerS, s.true_airspeed_m_s / u::kKtToMPerS,
      s.true_airspeed_m_s / u::kFtToM,
      s.velocity_body_m_s.x() / u::kFtToM, s.velocity_body_m_s.y() / u::kFtToM, s.velocity_body_m_s.z() / u::kFtToM,
      s.velocity_ned_m_s.x() / u::kFtToM, s.velocity_ned_m_s.y() / u::kFtToM, s.velocity_ned_m_s.z() / u::kFtToM,
      s.alpha_rad * u::kRadToDeg, s.alpha_rad, s.beta_rad * u::kRadToDeg, s.beta_rad,
      gamma * u::kRadToDeg, gamma,
      s.phi_rad * u::kRadToDeg, s.phi_rad, s.theta_rad * u::kRadToDeg, s.theta_rad,
      s.psi_rad * u::kRadToDeg, s.psi_rad,
      s.body_rates_rad_s.x(), s.body_rates_rad_s.y(), s.body_rates_rad_s.z(),
      -s.velocity_ned_m_s.z() / u::kFtToM, -s.velocity_ned_m_s.z() / u::kFtToM * 60.0,
  };
  static_assert(sizeof(v) / sizeof(v[0]) == static_cast<std::size_t>(IcProperty::Count));
  for (std::size_t k = 0; k < ix.index.size(); ++k) {
    if (ix.index[k] != kNoProperty) values[static_cast<std::size_t>(ix.index[k])] = v[k];
  }
}

void write_ic_property(IcProperty p, double value, const ModelState& s, InitialConditions& ic) {
  const double deg = u::kDegToRad, ft = u::kFtToM;
  switch (p) {
    case IcProperty::HSlFt:
      position_as_geodetic(s, ic);
      ic.altitude_msl_m = value * ft;
      ic.altitude_agl_m.reset();
      break;
    case IcProperty::HAglFt:
      position_as_geodetic(s, ic);
      ic.altitude_agl_m = value * ft;
      ic.altitude_msl_m.reset();
      break;
    case IcProperty::TerrainElevationFt: ic.terrain_elevation_m = value * ft; break;
    case IcProperty::LatGeodDeg:
    case IcProperty::LatGeodRad:
      position_as_geodetic(s, ic);
      ic.latitude_geod_rad = p == IcProperty::LatGeodDeg ? value * deg : value;
      break;
    case IcProperty::LongGcDeg:
    case IcProperty::LongGcRad:
      position_as_geodetic(s, ic);
      ic.longitude_rad = p == IcProperty::LongGcDeg ? value * deg : value;
      break;
    case IcProperty::Mach:
    case IcProperty::VcKts:
    case IcProperty::VtKts:
    case IcProperty::VtFps:
      speed_as_airspeed(s, ic);
      clear_airspeeds(ic);
      if (p == IcProperty::Mach) ic.mach = value;
      else if (p == IcProperty::VcKts) ic.calibrated_airspeed_m_s = value * u::kKtToMPerS;
      else if (p == IcProperty::VtKts) ic.true_airspeed_m_s = value * u::kKtToMPerS;
      else ic.true_airspeed_m_s = value * ft;
      break;
    case IcProperty::UFps: set_velocity_component(false, 0, value * ft, s, ic); break;
    case IcProperty::VFps: set_velocity_component(false, 1, value * ft, s, ic); break;
    case IcProperty::WFps: set_velocity_component(false, 2, value * ft, s, ic); break;
    case IcProperty::VnFps: set_velocity_component(true, 0, value * ft, s, ic); break;
    case IcProperty::VeFps: set_velocity_component(true, 1, value * ft, s, ic); break;
    case IcProperty::VdFps: set_velocity_component(true, 2, value * ft, s, ic); break;
    case IcProperty::AlphaDeg:
    case IcProperty::AlphaRad:
      speed_as_airspeed(s, ic);
      ic.alpha_rad = p == IcProperty::AlphaDeg ? value * deg : value;
      break;
    case IcProperty::BetaDeg:
    case IcProperty::BetaRad:
      speed_as_airspeed(s, ic);
      ic.beta_rad = p == IcProperty::BetaDeg ? value * deg : value;
      break;
    case IcProperty::GammaDeg:
    case IcProperty::GammaRad:
      speed_as_airspeed(s, ic);
      attitude_as_euler(s, ic);
      if (!ic.alpha_rad) ic.alpha_rad = s.alpha_rad;
      ic.gamma_rad = p == IcProperty::GammaDeg ? value * deg : value;
      break;
    case IcProperty::PhiDeg:
    case IcProperty::PhiRad:
      attitude_as_euler(s, ic);
      ic.phi_rad = p == IcProperty::PhiDeg ? value * deg : value;
      break;
    case IcProperty::ThetaDeg:
    case IcProperty::ThetaRad:
      attitude_as_euler(s, ic);
      ic.gamma_rad.reset();  // an explicit pitch replaces the one the flight path angle gave
      ic.theta_rad = p == IcProperty::ThetaDeg ? value * deg : value;
      break;
    case IcProperty::PsiTrueDeg:
    case IcProperty::PsiTrueRad:
      attitude_as_euler(s, ic);
      ic.psi_rad = p == IcProperty::PsiTrueDeg ? value * deg : value;
      break;
    case IcProperty::PRadSec: set_body_rate(0, value, s, ic); break;
    case IcProperty::QRadSec: set_body_rate(1, value, s, ic); break;
    case IcProperty::RRadSec: set_body_rate(2, value, s, ic); break;
    case IcProperty::RocFps:
    case IcProperty::RocFpm: {
      // JSBSim's SetClimbRateFpsIC: the airspeed's vertical part becomes the climb rate, its size
      // kept (nothing happens below 0.1 ft/s of airspeed)
      const double roc_m_s = (p == IcProperty::RocFps ? value : value / 60.0) * ft;
      const double vt = s.true_airspeed_m_s;
      if (vt > 0.1 * ft) {
        speed_as_airspeed(s, ic);
        attitude_as_euler(s, ic);
        if (!ic.alpha_rad) ic.alpha_rad = s.alpha_rad;
        ic.gamma_rad = std::asin(std::clamp(roc_m_s / vt, -1.0, 1.0));
      }
      break;
    }
    case IcProperty::Count: break;
  }
}

}  // namespace fdm::internal
