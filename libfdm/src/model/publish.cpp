// The published outputs of a step: the JSBSim properties of the state, the air data, the
// attitude, position and flight path, the accelerations, the pilot and atmosphere groups, with
// the groups computed only when read (publish_output_groups()).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "fdm/units.hpp"
#include "model/fast_atan2.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "systems/systems.hpp"

namespace fdm::internal {

namespace u = units;

// Metres to feet as a multiplication (the published JSBSim-unit outputs).
constexpr double kFtPerM = 1.0 / units::kFtToM;

namespace {

inline void publish_accelerations_with(ModelImpl& m, double* v, const Eigen::Matrix3d& R_i_b);

// Everything the step itself needs (geodetic height, NED axes, air data, atmosphere at the
// vehicle) and the cheap outputs; keeps in m.published what the deferred groups reuse.
// accelerations: also the accelerations group (with this publication's R_eci_from_body).
void publish_core(ModelImpl& m, double* v, const RigidDerivative* deriv, bool accelerations) {
  using CP = CoreProperty;
  const double t = m.time_s;
  // The Earth's rotation angle: ECEF is ECI turned by it about the z axis.
  const double w_e = m.earth_rate();
  double se = 0.0, ce = 1.0;
  m.earth_angle_sin_cos(t, se, ce);
  const Eigen::Vector3d& r_eci = m.x.r_eci_m;
  const Eigen::Vector3d r_ecef(ce * r_eci.x() + se * r_eci.y(), ce * r_eci.y() - se * r_eci.x(), r_eci.z());
  PublishedIntermediates& pub = m.published;
  // From the last publication's latitude (one fixed-point round and a Newton step), or in full.
  planet_geodetic_near(m.def->planet, r_ecef, m.have_geodetic, pub.geodetic);
  m.have_geodetic = true;
  const GeodeticSolution& geo_trig = pub.geodetic;
  const GeodeticPosition& geo = geo_trig.position;
  // NED axes in ECI from the geodetic latitude and the inertial longitude (longitude plus Earth
  // angle), without trigonometric calls: the latitude's sine and cosine from the geodetic
  // conversion itself, the inertial longitude's from the ECI position's own ratios.
  const double p_xy = std::sqrt(r_eci.x() * r_eci.x() + r_eci.y() * r_eci.y());
  const double slat = geo_trig.sin_lat, clat = geo_trig.cos_lat;
  const double slon = p_xy > 0.0 ? r_eci.y() / p_xy : se;
  const double clon = p_xy > 0.0 ? r_eci.x() / p_xy : ce;
  Eigen::Matrix3d R_ned_eci;
  // rows: North, East, Down in ECI
  R_ned_eci << -slat * clon, -slat * slon, clat, -slon, clon, 0.0, -clat * clon, -clat * slon, -slat;
  // velocity relative to the Earth: v - omega_e x r
  const Eigen::Vector3d v_rel(m.x.v_eci_m_s.x() + w_e * r_eci.y(), m.x.v_eci_m_s.y() - w_e * r_eci.x(), m.x.v_eci_m_s.z());
  const Eigen::Vector3d v_ned = R_ned_eci * v_rel;
  const Eigen::Matrix3d& R_i_b = m.R_eci_from_body();
  const Eigen::Matrix3d R_ned_b = R_ned_eci * R_i_b;
  const Eigen::Vector3d v_body = R_ned_b.transpose() * v_ned;
  const Eigen::Vector3d w_bi = m.x.omega_body_rad_s;
  // minus the Earth's rate in body axes: R_i_b^T (0, 0, w_e)
  const Eigen::Vector3d w_be = w_bi - w_e * R_i_b.row(2).transpose();

  ModelState& s = m.state;
  s.time_s = t;
  s.altitude_msl_m = geo.alt_m;
  s.altitude_agl_m = geo.alt_m - m.terrain_elevation_m;
  s.position_ecef_m = r_ecef;
  s.velocity_ned_m_s = v_ned;
  s.velocity_body_m_s = v_body;
  m.R_ned_from_body = R_ned_b;  // s.q_ned_from_body is made from it with the attitude
  s.body_rates_rad_s = w_be;
  s.body_rates_inertial_rad_s = w_bi;
  s.mass_kg = m.mass.mass_kg;

  // Air data. The wind: libfdm's steady wind (shear, own turbulence) and JSBSim's gusts and
  // turbulence while they are on.
  const Eigen::Vector3d& steady_wind_ned = m.wind.wind_ned_m_s();
  pub.steady_wind_ned_m_s = steady_wind_ned;
  Eigen::Vector3d wind_ned = steady_wind_ned;
  if (m.disturbances_on) wind_ned += m.disturbances.wind_ned_fps() * u::kFtToM;
  s.wind_ned_m_s = wind_ned;
  // In calm air (the wind exactly zero) the air velocity is the body velocity: subtracting the
  // rotated zero changes no value (only an exactly -0 component could turn +0).
  const bool calm = wind_ned.x() == 0.0 && wind_ned.y() == 0.0 && wind_ned.z() == 0.0;
  const Eigen::Vector3d v_air = calm ? v_body : Eigen::Vector3d(v_body - R_ned_b.transpose() * wind_ned);
  const double vt = v_air.norm();
  const double uw2 = v_air.x() * v_air.x() + v_air.z() * v_air.z();
  const double uw = std::sqrt(uw2);
  // From the last steps' angles (the atan of the small turn since a reference), or fast_atan2.
  const double alpha = uw2 > 1e-12 ? tracked_atan2(v_air.z(), v_air.x(), m.alpha_track) : 0.0;
  const double beta = vt > 1e-9 ? tracked_atan2(v_air.y(), uw, m.beta_track) : 0.0;
  pub.v_air_body_m_s = v_air;
  pub.uw2 = uw2;
  // Their sines and cosines from the velocity components (what the angles are made of), for the
  // wind-to-body rotation of the next loads.
  m.trig_alpha_rad = alpha;
  m.cos_alpha = uw2 > 1e-12 ? v_air.x() / uw : 1.0;
  m.sin_alpha = uw2 > 1e-12 ? v_air.z() / uw : 0.0;
  m.trig_beta_rad = beta;
  m.cos_beta = vt > 1e-9 ? uw / vt : 1.0;
  m.sin_beta = vt > 1e-9 ? v_air.y() / vt : 0.0;
  // (the viscosities, for aero/Re only, in publish_atmosphere)
  pub.atmosphere = m.atmosphere.at_geometric(geo.alt_m, m.atmosphere_track, false);
  const AtmosphereState& atm = pub.atmosphere;
  const double qbar = 0.5 * atm.density_kg_m3 * vt * vt;
  const double mach = vt / atm.speed_of_sound_m_s;
  // The impact pressure, for the total pressure here and the calibrated airspeed (Airspeeds).
  const double qc = impact_pressure_from_mach_pa(mach, atm.pressure_pa);
  pub.impact_pressure_pa = qc;
  s.true_airspeed_m_s = vt;
  s.ground_speed_m_s = std::sqrt(v_ned.x() * v_ned.x() + v_ned.y() * v_ned.y());  // no overflow at any speed
  s.mach = mach;
  s.alpha_rad = alpha;
  s.beta_rad = beta;
  s.dynamic_pressure_pa = qbar;
  Eigen::Vector3d w_turb = m.wind.turbulence_rates_body_rad_s();
  if (m.disturbances_on) w_turb += m.disturbances.turbulence_rates_body_rad_s();
  pub.turbulence_rates_body_rad_s = w_turb;
  const Eigen::Vector3d w_aero = w_be - w_turb;
  pub.have_derivative = deriv != nullptr;
  pub.omega_dot_rad_s2 = deriv ? deriv->omega_dot : Eigen::Vector3d::Zero();
  const Eigen::Vector3d specific_force = m.loads.force_n / m.mass.mass_kg;
  s.accel_body_m_s2 = specific_force;

  auto set = [v](CP p, double x) { v[index(p)] = x; };
  set(CP::SimulationSimTimeSec, t);
  set(CP::VelocitiesUAeroFps, v_air.x() * kFtPerM);
  set(CP::VelocitiesVAeroFps, v_air.y() * kFtPerM);
  set(CP::VelocitiesWAeroFps, v_air.z() * kFtPerM);
  set(CP::VelocitiesPAeroRadSec, w_aero.x());
  set(CP::VelocitiesQAeroRadSec, w_aero.y());
  set(CP::VelocitiesRAeroRadSec, w_aero.z());
  set(CP::VelocitiesPiRadSec, w_bi.x());
  set(CP::VelocitiesQiRadSec, w_bi.y());
  set(CP::VelocitiesRiRadSec, w_bi.z());
  set(CP::AeroAlphaRad, alpha);
  set(CP::AeroBetaRad, beta);
  const double rho_slug = atm.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3);
  const double qbar_psf = qbar * (1.0 / u::kPsfToPa);
  set(CP::AeroQbarPsf, qbar_psf);
  const Definition& d = *m.def;
  const double vt_fps = vt * kFtPerM;
  set(CP::AeroBi2vel, vt_fps > 1e-6 ? d.wing_span_ft / (2.0 * vt_fps) : 0.0);
  set(CP::AeroCi2vel, vt_fps > 1e-6 ? d.chord_ft / (2.0 * vt_fps) : 0.0);
  // Atmosphere, JSBSim units.
  const double r_per_k = 1.8;
  set(CP::AtmosphereTR, atm.temperature_k * r_per_k);
  set(CP::AtmosphereRhoSlugsFt3, rho_slug);
  set(CP::AtmospherePPsf, atm.pressure_pa * (1.0 / u::kPsfToPa));
  set(CP::AtmosphereAFps, atm.speed_of_sound_m_s * kFtPerM);
  set(CP::AtmosphereWindNorthFps, steady_wind_ned.x() * kFtPerM);
  set(CP::AtmosphereWindEastFps, steady_wind_ned.y() * kFtPerM);
  set(CP::AtmosphereWindDownFps, steady_wind_ned.z() * kFtPerM);
  set(CP::PropulsionPtLbsSqft, (atm.pressure_pa + qc) * (1.0 / u::kPsfToPa));
  if (accelerations) publish_accelerations_with(m, v, R_i_b);
}

// The simple outputs of publish_core()'s quantities that the step itself does not read (the
// files may: then this group is computed in every step too).
void publish_core_extras(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const ModelState& s = m.state;
  set(CP::SimulationDtSec, m.options.dt_s);
  set(CP::SimulationFrame, static_cast<double>(m.frame));
  set(CP::PositionHSlFt, s.altitude_msl_m * kFtPerM);
  set(CP::PositionHAglFt, s.altitude_agl_m * kFtPerM);
  const Eigen::Vector3d& w_be = s.body_rates_rad_s;
  set(CP::VelocitiesPRadSec, w_be.x());
  set(CP::VelocitiesQRadSec, w_be.y());
  set(CP::VelocitiesRRadSec, w_be.z());
  set(CP::VelocitiesMach, s.mach);
  const double qbar_psf = s.dynamic_pressure_pa * (1.0 / u::kPsfToPa);
  const double wing_area_ft2 = m.def->wing_area_ft2;
  set(CP::AeroQbarArea, qbar_psf * wing_area_ft2);
  // the aerodynamic lift of the last loads (forces/fwz-aero-lbs) over this qbar S
  const double cl = qbar_psf * wing_area_ft2 > 1e-9 ? -v[index(CP::ForcesFwzAeroLbs)] / (qbar_psf * wing_area_ft2) : 0.0;
  set(CP::AeroClSquared, cl * cl);
}

// Unit conversions and duplicates of what publish_core() computed (altitudes, body and NED
// velocities in ft/s, speeds, angles in degrees, wind magnitude and direction, turbulence rates).
void publish_air_extras(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const ModelState& s = m.state;
  const Definition& d = *m.def;
  set(CP::PositionHSlMeters, s.altitude_msl_m);
  set(CP::PositionHAglKm, s.altitude_agl_m * 1e-3);
  set(CP::PositionGeodAltFt, s.altitude_msl_m * kFtPerM);
  set(CP::PositionTerrainElevationAslFt, m.terrain_elevation_m * kFtPerM);
  const Eigen::Vector3d& v_body = s.velocity_body_m_s;
  set(CP::VelocitiesUFps, v_body.x() * kFtPerM);
  set(CP::VelocitiesVFps, v_body.y() * kFtPerM);
  set(CP::VelocitiesWFps, v_body.z() * kFtPerM);
  const Eigen::Vector3d& v_ned = s.velocity_ned_m_s;
  set(CP::VelocitiesVNorthFps, v_ned.x() * kFtPerM);
  set(CP::VelocitiesVEastFps, v_ned.y() * kFtPerM);
  set(CP::VelocitiesVDownFps, v_ned.z() * kFtPerM);
  const double vt = s.true_airspeed_m_s;
  set(CP::VelocitiesVtFps, vt * kFtPerM);
  set(CP::VelocitiesVtrueFps, vt * kFtPerM);
  set(CP::VelocitiesVtrueKts, vt * (1.0 / u::kKtToMPerS));
  set(CP::VelocitiesVgFps, s.ground_speed_m_s * kFtPerM);
  set(CP::VelocitiesHDotFps, -v_ned.z() * kFtPerM);
  const double alpha = s.alpha_rad, beta = s.beta_rad;
  set(CP::AeroAlphaDeg, alpha * u::kRadToDeg);
  set(CP::AeroBetaDeg, beta * u::kRadToDeg);
  set(CP::AeroMagBetaRad, std::abs(beta));
  set(CP::AeroMagBetaDeg, std::abs(beta) * u::kRadToDeg);
  set(CP::AeroAlphaWingRad, alpha + d.wing_incidence_rad);
  const double agl_ft = s.altitude_agl_m * kFtPerM;
  set(CP::AeroHBCgFt, d.wing_span_ft > 0 ? agl_ft / d.wing_span_ft : 0.0);
  set(CP::AeroHBMacFt, d.wing_span_ft > 0 ? agl_ft / d.wing_span_ft : 0.0);
  // JSBSim's wind-mag-fps and psiw-rad are of the steady wind; total-wind-* of all of it.
  const Eigen::Vector3d& steady_ned = m.published.steady_wind_ned_m_s;
  set(CP::AtmosphereWindMagFps, steady_ned.norm() * kFtPerM);
  // The wind's heading changes only with the wind (steady in most runs); JSBSim keeps it while
  // the north component is 0.
  if (std::memcmp(steady_ned.data(), m.psiw_wind_ned_m_s.data(), 3 * sizeof(double)) != 0) {  // bits: -0 differs
    if (steady_ned.x() != 0.0) {
      double psiw = std::atan2(steady_ned.y(), steady_ned.x());
      if (psiw < 0) psiw += 2.0 * u::kPi;
      m.psiw_rad = psiw;
    }
    m.psiw_wind_ned_m_s = steady_ned;
  }
  set(CP::AtmospherePsiwRad, m.psiw_rad);
  const Eigen::Vector3d& total_ned = s.wind_ned_m_s;
  set(CP::AtmosphereTotalWindNorthFps, total_ned.x() * kFtPerM);
  set(CP::AtmosphereTotalWindEastFps, total_ned.y() * kFtPerM);
  set(CP::AtmosphereTotalWindDownFps, total_ned.z() * kFtPerM);
  const Eigen::Vector3d& w_turb = m.published.turbulence_rates_body_rad_s;
  set(CP::AtmospherePTurbRadSec, w_turb.x());
  set(CP::AtmosphereQTurbRadSec, w_turb.y());
  set(CP::AtmosphereRTurbRadSec, w_turb.z());
}

// True heading (0..2 pi) of the body x axis.
double heading_rad(const Eigen::Matrix3d& R_ned_b) {
  double psi = std::atan2(R_ned_b(1, 0), R_ned_b(0, 0));
  if (psi < 0.0) psi += 2.0 * u::kPi;
  return psi;
}

void publish_attitude(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Matrix3d& R_ned_b = m.R_ned_from_body;
  const Eigen::Vector3d& w_be = m.state.body_rates_rad_s;
  const double phi = std::atan2(R_ned_b(2, 1), R_ned_b(2, 2));
  const double theta = -std::asin(std::clamp(R_ned_b(2, 0), -1.0, 1.0));
  const double psi = heading_rad(R_ned_b);
  m.state.q_ned_from_body = Eigen::Quaterniond(R_ned_b);
  m.state.phi_rad = phi;
  m.state.theta_rad = theta;
  m.state.psi_rad = psi;
  set(CP::AttitudePhiRad, phi);
  set(CP::AttitudeThetaRad, theta);
  set(CP::AttitudePsiRad, psi);
  set(CP::AttitudePhiDeg, phi * u::kRadToDeg);
  set(CP::AttitudeThetaDeg, theta * u::kRadToDeg);
  set(CP::AttitudePsiDeg, psi * u::kRadToDeg);
  set(CP::AttitudeRollRad, phi);
  set(CP::AttitudePitchRad, theta);
  set(CP::AttitudeHeadingTrueRad, psi);
  // Euler angle rates from Earth-relative body rates.
  // cos(theta) >= 0, cos/sin(phi) and tan(theta) from the rotation matrix itself (equal to the
  // trigonometric functions of the angles above up to rounding); near +-90 deg pitch, where the
  // ratios lose accuracy, from the angles.
  const double cth = std::sqrt(R_ned_b(2, 1) * R_ned_b(2, 1) + R_ned_b(2, 2) * R_ned_b(2, 2));
  double cphi, sphi, tth;
  if (cth > 1e-6) {
    cphi = R_ned_b(2, 2) / cth;
    sphi = R_ned_b(2, 1) / cth;
    tth = -std::clamp(R_ned_b(2, 0), -1.0, 1.0) / cth;
  } else {
    cphi = std::cos(phi);
    sphi = std::sin(phi);
    tth = cth > 1e-9 ? std::tan(theta) : 0.0;
  }
  set(CP::VelocitiesPhidotRadSec, w_be.x() + (w_be.y() * sphi + w_be.z() * cphi) * tth);
  set(CP::VelocitiesThetadotRadSec, w_be.y() * cphi - w_be.z() * sphi);
  set(CP::VelocitiesPsidotRadSec, std::abs(cth) > 1e-9 ? (w_be.y() * sphi + w_be.z() * cphi) / cth : 0.0);
}

void publish_position(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Vector3d& r_ecef = m.state.position_ecef_m;
  GeodeticSolution& geo_trig = m.published.geodetic;
  planet_geodetic_angles(m.def->planet, r_ecef, geo_trig);
  const GeodeticPosition& geo = geo_trig.position;
  m.state.latitude_geod_rad = geo.lat_rad;
  m.state.longitude_rad = geo.lon_rad;
  set(CP::PositionLatGeodRad, geo.lat_rad);
  set(CP::PositionLatGeodDeg, geo.lat_rad * u::kRadToDeg);
  const double p_xy = std::sqrt(r_ecef.x() * r_ecef.x() + r_ecef.y() * r_ecef.y());
  const double lat_gc = std::atan2(r_ecef.z(), p_xy);
  set(CP::PositionLatGcRad, lat_gc);
  set(CP::PositionLatGcDeg, lat_gc * u::kRadToDeg);
  set(CP::PositionLongGcRad, geo.lon_rad);
  set(CP::PositionLongGcDeg, geo.lon_rad * u::kRadToDeg);
  set(CP::PositionRadiusToVehicleFt, r_ecef.norm() * kFtPerM);
  set(CP::PositionDistanceFromStartMagMt, (r_ecef - m.start_ecef_m).norm());
  set(CP::PositionEcefXFt, r_ecef.x() * kFtPerM);
  set(CP::PositionEcefYFt, r_ecef.y() * kFtPerM);
  set(CP::PositionEcefZFt, r_ecef.z() * kFtPerM);
  set(CP::VelocitiesEciVelocityMagFps, m.x.v_eci_m_s.norm() * kFtPerM);
}

void publish_flight_path(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Vector3d& v_ned = m.state.velocity_ned_m_s;
  const double vg = m.state.ground_speed_m_s;
  const double gamma = (vg > 1e-9 || std::abs(v_ned.z()) > 1e-9) ? std::atan2(-v_ned.z(), vg) : 0.0;
  set(CP::FlightPathGammaRad, gamma);
  set(CP::FlightPathGammaDeg, gamma * u::kRadToDeg);
  double track = vg > 1e-9 ? std::atan2(v_ned.y(), v_ned.x()) : heading_rad(m.R_ned_from_body);
  if (track < 0) track += 2.0 * u::kPi;
  set(CP::FlightPathPsiGtRad, track);
  set(CP::FlightPathPsiGtDeg, track * u::kRadToDeg);
}

// The accelerations group from the state's R_eci_from_body() (publish_core() passes the one it
// has; publish_accelerations() asks for it).
inline void publish_accelerations_with(ModelImpl& m, double* v, const Eigen::Matrix3d& R_i_b) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const PublishedIntermediates& pub = m.published;
  // Gravitation at the vehicle (its magnitude is the same in every frame).
  const Eigen::Vector3d g_eci = m.gravitation_at_state();
  Eigen::Vector3d accel_body = Eigen::Vector3d::Zero();  // d/dt of Earth-relative body velocity
  if (pub.have_derivative) {
    const double w_e = m.earth_rate();
    const Eigen::Vector3d& v_body = m.state.velocity_body_m_s;
    const Eigen::Vector3d& w_bi = m.x.omega_body_rad_s;
    const Eigen::Vector3d& r = m.x.r_eci_m;
    // As JSBSim's vUVWdot: Coriolis and the centripetal acceleration of the rotating Earth frame
    // included (without the latter, alphadot reads omega_e^2 r / V, 0.0007 rad/s at the equator):
    // udot = f/m + R^T (g - w_e x (w_e x r)) - (w_bi + R^T w_e) x v, with
    // -w_e x (w_e x r) = w_e^2 (x, y, 0) and R^T w_e = w_bi - w_be.
    const Eigen::Vector3d g_rel(g_eci.x() + w_e * w_e * r.x(), g_eci.y() + w_e * w_e * r.y(), g_eci.z());
    const Eigen::Vector3d w_sum = 2.0 * w_bi - m.state.body_rates_rad_s;
    accel_body = m.state.accel_body_m_s2 + R_i_b.transpose() * g_rel - w_sum.cross(v_body);
  }
  set(CP::AccelerationsUdotFtSec2, accel_body.x() * kFtPerM);
  set(CP::AccelerationsVdotFtSec2, accel_body.y() * kFtPerM);
  set(CP::AccelerationsWdotFtSec2, accel_body.z() * kFtPerM);
  // Angle-of-attack and sideslip rates from the body accelerations (air-mass acceleration ignored).
  const Eigen::Vector3d& v_air = pub.v_air_body_m_s;
  const double uw2 = pub.uw2;
  const double vt = m.state.true_airspeed_m_s;
  const double adot = uw2 > 1e-9 ? (v_air.x() * accel_body.z() - v_air.z() * accel_body.x()) / uw2 : 0.0;
  const double bdot = vt > 1e-6 ? (accel_body.y() * uw2 - v_air.y() * (v_air.x() * accel_body.x() + v_air.z() * accel_body.z())) /
                                      (vt * vt * std::sqrt(std::max(uw2, 1e-12)))
                                : 0.0;
  set(CP::AeroAlphadotRadSec, adot);
  set(CP::AeroAlphadotDegSec, adot * u::kRadToDeg);
  set(CP::AeroBetadotRadSec, bdot);
  set(CP::AeroBetadotDegSec, bdot * u::kRadToDeg);
  // JSBSim's accelerations/gravity-ft_sec2 is the gravitation (no centrifugal term).
  set(CP::AccelerationsGravityFtSec2, g_eci.norm() * kFtPerM);
}

void publish_accelerations(ModelImpl& m, double* v) { publish_accelerations_with(m, v, m.R_eci_from_body()); }

void publish_pilot(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const double ft = u::kFtToM;
  const Eigen::Vector3d& omega_dot = m.published.omega_dot_rad_s2;
  const Eigen::Vector3d& specific_force = m.state.accel_body_m_s2;
  const Eigen::Vector3d& w_bi = m.x.omega_body_rad_s;
  set(CP::AccelerationsPdotRadSec2, omega_dot.x());
  set(CP::AccelerationsQdotRadSec2, omega_dot.y());
  set(CP::AccelerationsRdotRadSec2, omega_dot.z());
  const Eigen::Vector3d r_pilot = structural_to_body_ft(m.def->eyepoint_in - m.mass.cg_in) * ft;
  const Eigen::Vector3d a_pilot = specific_force + omega_dot.cross(r_pilot) + w_bi.cross(w_bi.cross(r_pilot));
  const double g0 = u::kStandardGravityMPerS2;
  set(CP::AccelerationsAPilotXFtSec2, a_pilot.x() * kFtPerM);
  set(CP::AccelerationsAPilotYFtSec2, a_pilot.y() * kFtPerM);
  set(CP::AccelerationsAPilotZFtSec2, a_pilot.z() * kFtPerM);
  set(CP::AccelerationsNPilotXNorm, a_pilot.x() / g0);
  set(CP::AccelerationsNPilotYNorm, a_pilot.y() / g0);
  set(CP::AccelerationsNPilotZNorm, a_pilot.z() / g0);
  set(CP::AccelerationsNz, -specific_force.z() / g0);
}

void publish_airspeeds(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const AtmosphereState& atm = m.published.atmosphere;
  // Calibrated airspeed as calibrated_airspeed_from_mach_m_s computes it, from the impact
  // pressure the total pressure was made of.
  static const double a_sl = std::sqrt(kAirHeatCapacityRatio * kAirGasConstant_j_kg_k * kStdSeaLevelTemperature_k);
  const double vc = a_sl * mach_from_impact_pressure(m.published.impact_pressure_pa, kStdSeaLevelPressure_pa);
  const double ve = equivalent_airspeed_m_s(m.state.true_airspeed_m_s, atm.density_kg_m3);
  m.state.calibrated_airspeed_m_s = vc;
  m.state.equivalent_airspeed_m_s = ve;
  set(CP::VelocitiesVcFps, vc * kFtPerM);
  set(CP::VelocitiesVcKts, vc * (1.0 / u::kKtToMPerS));
  set(CP::VelocitiesVeFps, ve * kFtPerM);
  set(CP::VelocitiesVeKts, ve * (1.0 / u::kKtToMPerS));
  const double r_per_k = 1.8;
  const double mach = m.state.mach;
  const double tat_k = atm.temperature_k * (1.0 + 0.2 * mach * mach);
  set(CP::PropulsionTatR, tat_k * r_per_k);
  set(CP::PropulsionTatC, tat_k - u::kCelsiusOffsetK);
}

void publish_atmosphere(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const double ft = u::kFtToM;
  const AtmosphereState& atm = m.published.atmosphere;
  const AtmosphereState& sl = m.sea_level_atmosphere();
  const double r_per_k = 1.8;
  set(CP::AtmosphereTSlR, sl.temperature_k * r_per_k);
  set(CP::AtmosphereRhoSlSlugsFt3, sl.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3));
  set(CP::AtmospherePSlPsf, sl.pressure_pa * (1.0 / u::kPsfToPa));
  set(CP::AtmosphereASlFps, sl.speed_of_sound_m_s * kFtPerM);
  set(CP::AtmosphereTheta, atm.temperature_k / sl.temperature_k);
  set(CP::AtmosphereSigma, atm.density_kg_m3 / sl.density_kg_m3);
  set(CP::AtmosphereDelta, atm.pressure_pa / sl.pressure_pa);
  set(CP::AtmosphereARatio, atm.speed_of_sound_m_s / sl.speed_of_sound_m_s);
  // On a standard day the pressure and density altitudes are the geometric altitude itself
  // (the inverse functions would give it back up to rounding); inside the table's range.
  const double alt_m = m.state.altitude_msl_m;
  const AtmosphereOptions& ao = m.atmosphere.options();
  const bool standard_day = ao.delta_temperature_k == 0.0 &&
                            ao.sea_level_pressure_pa == kStdSeaLevelPressure_pa &&
                            alt_m >= 0.0 && alt_m <= 80000.0;
  set(CP::AtmosphereDensityAltitude, (standard_day ? alt_m : density_altitude_m(atm.density_kg_m3)) * kFtPerM);
  set(CP::AtmospherePressureAltitude, (standard_day ? alt_m : pressure_altitude_m(atm.pressure_pa)) * kFtPerM);
  const Eigen::Vector3d& v_air = m.published.v_air_body_m_s;
  const double rho_slug = atm.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3);
  set(CP::AeroQbarUWPsf, 0.5 * rho_slug * m.published.uw2 / (ft * ft));
  set(CP::AeroQbarUVPsf, 0.5 * rho_slug * (v_air.x() * v_air.x() + v_air.y() * v_air.y()) / (ft * ft));
  const double vt = m.state.true_airspeed_m_s;
  // the viscosities publish_core() left out, as atmosphere_at_geometric() makes them
  const double nu = sutherland_viscosity_pa_s(atm.temperature_k) / atm.density_kg_m3;
  set(CP::AeroRe, nu > 0 ? vt * m.def->chord_ft * ft / nu : 0.0);
}

// The groups of each core property; 0 for those publish_core() and compute_loads() write.
constexpr std::uint32_t core_output_group(CoreProperty p) {
  using CP = CoreProperty;
  switch (p) {
    case CP::AttitudePhiRad: case CP::AttitudeThetaRad: case CP::AttitudePsiRad:
    case CP::AttitudePhiDeg: case CP::AttitudeThetaDeg: case CP::AttitudePsiDeg:
    case CP::AttitudeRollRad: case CP::AttitudePitchRad: case CP::AttitudeHeadingTrueRad:
    case CP::VelocitiesPhidotRadSec: case CP::VelocitiesThetadotRadSec: case CP::VelocitiesPsidotRadSec:
      return kOutputsAttitude;
    case CP::PositionLatGeodRad: case CP::PositionLatGeodDeg: case CP::PositionLatGcRad:
    case CP::PositionLatGcDeg: case CP::PositionLongGcRad: case CP::PositionLongGcDeg:
    case CP::PositionRadiusToVehicleFt: case CP::PositionDistanceFromStartMagMt:
    case CP::PositionEcefXFt: case CP::PositionEcefYFt: case CP::PositionEcefZFt:
    case CP::VelocitiesEciVelocityMagFps:
      return kOutputsPosition;
    case CP::FlightPathGammaRad: case CP::FlightPathGammaDeg: case CP::FlightPathPsiGtRad:
    case CP::FlightPathPsiGtDeg:
      return kOutputsFlightPath;
    case CP::AccelerationsUdotFtSec2: case CP::AccelerationsVdotFtSec2: case CP::AccelerationsWdotFtSec2:
    case CP::AeroAlphadotRadSec: case CP::AeroAlphadotDegSec: case CP::AeroBetadotRadSec:
    case CP::AeroBetadotDegSec: case CP::AccelerationsGravityFtSec2:
      return kOutputsAccelerations;
    case CP::AccelerationsPdotRadSec2: case CP::AccelerationsQdotRadSec2: case CP::AccelerationsRdotRadSec2:
    case CP::AccelerationsAPilotXFtSec2: case CP::AccelerationsAPilotYFtSec2: case CP::AccelerationsAPilotZFtSec2:
    case CP::AccelerationsNPilotXNorm: case CP::AccelerationsNPilotYNorm: case CP::AccelerationsNPilotZNorm:
    case CP::AccelerationsNz:
      return kOutputsPilot;
    case CP::VelocitiesVcFps: case CP::VelocitiesVcKts: case CP::VelocitiesVeFps: case CP::VelocitiesVeKts:
    case CP::PropulsionTatR: case CP::PropulsionTatC:
      return kOutputsAirspeeds;
    case CP::AtmosphereTSlR: case CP::AtmosphereRhoSlSlugsFt3: case CP::AtmospherePSlPsf:
    case CP::AtmosphereASlFps: case CP::AtmosphereTheta: case CP::AtmosphereSigma: case CP::AtmosphereDelta:
    case CP::AtmosphereARatio: case CP::AtmosphereDensityAltitude: case CP::AtmospherePressureAltitude:
    case CP::AeroQbarUWPsf: case CP::AeroQbarUVPsf: case CP::AeroRe:
      return kOutputsAtmosphere;
    case CP::PositionHSlMeters: case CP::PositionHAglKm: case CP::PositionGeodAltFt:
    case CP::PositionTerrainElevationAslFt: case CP::VelocitiesUFps: case CP::VelocitiesVFps:
    case CP::VelocitiesWFps: case CP::VelocitiesVNorthFps: case CP::VelocitiesVEastFps:
    case CP::VelocitiesVDownFps: case CP::VelocitiesVtFps: case CP::VelocitiesVtrueFps:
    case CP::VelocitiesVtrueKts: case CP::VelocitiesVgFps: case CP::VelocitiesHDotFps:
    case CP::AeroAlphaDeg: case CP::AeroBetaDeg: case CP::AeroMagBetaRad: case CP::AeroMagBetaDeg:
    case CP::AeroAlphaWingRad: case CP::AeroHBCgFt: case CP::AeroHBMacFt: case CP::AtmosphereWindMagFps:
    case CP::AtmospherePsiwRad: case CP::AtmospherePTurbRadSec: case CP::AtmosphereQTurbRadSec:
    case CP::AtmosphereRTurbRadSec: case CP::AtmosphereTotalWindNorthFps: case CP::AtmosphereTotalWindEastFps:
    case CP::AtmosphereTotalWindDownFps:
      return kOutputsAirExtras;
    case CP::SimulationDtSec: case CP::SimulationFrame: case CP::PositionHSlFt: case CP::PositionHAglFt:
    case CP::VelocitiesPRadSec: case CP::VelocitiesQRadSec: case CP::VelocitiesRRadSec:
    case CP::VelocitiesMach: case CP::AeroQbarArea: case CP::AeroClSquared:
      return kOutputsCoreExtras;
    default: return 0;
  }
}

struct OutputGroupTable {
  std::uint16_t group[static_cast<std::size_t>(CoreProperty::Count)];
  constexpr OutputGroupTable() : group() {
    for (std::size_t i = 0; i < static_cast<std::size_t>(CoreProperty::Count); ++i) {
      group[i] = static_cast<std::uint16_t>(core_output_group(static_cast<CoreProperty>(i)));
    }
  }
};
constexpr OutputGroupTable kOutputGroups;
static_assert(kOutputsAll <= 0xFFFF, "output groups fit the table's 16 bits");

}  // namespace

std::uint32_t output_group(PropertyIndex i) {
  return i >= 0 && i < index(CoreProperty::Count) ? kOutputGroups.group[i] : 0u;
}

void publish_output_groups(ModelImpl& m, double* v, std::uint32_t groups) {
  const std::uint32_t todo = groups & m.stale_outputs;
  if (todo == 0) return;
  if (todo & kOutputsAttitude) publish_attitude(m, v);
  if (todo & kOutputsPosition) publish_position(m, v);
  if (todo & kOutputsFlightPath) publish_flight_path(m, v);
  if (todo & kOutputsAccelerations) publish_accelerations(m, v);
  if (todo & kOutputsPilot) publish_pilot(m, v);
  if (todo & kOutputsAirspeeds) publish_airspeeds(m, v);
  if (todo & kOutputsAtmosphere) publish_atmosphere(m, v);
  if (todo & kOutputsAirExtras) publish_air_extras(m, v);
  if (todo & kOutputsCoreExtras) publish_core_extras(m, v);
  m.stale_outputs &= ~todo;
}

namespace {

// The outputs the step always writes, then the output groups `groups`; the others stale.
void publish(ModelImpl& m, double* v, const RigidDerivative* deriv, std::uint32_t groups) {
  const std::uint32_t with_core = groups & kOutputsAccelerations;  // computed by publish_core
  publish_core(m, v, deriv, with_core != 0);
  m.stale_outputs = kOutputsAll & ~with_core;
  publish_output_groups(m, v, groups);
}

}  // namespace

void publish_outputs(ModelImpl& m, double* v, const RigidDerivative* deriv) {
  // A full publication follows a state set from outside (initial conditions, trim, a new wind):
  // the tracked references start afresh.
  m.restart_tracking();
  publish(m, v, deriv, kOutputsAll);
}

void publish_step_outputs(ModelImpl& m, double* v, const RigidDerivative* deriv) {
  publish(m, v, deriv, m.every_step_outputs);
}

}  // namespace fdm::internal
