// The vehicle's navigation solution (truth, or the sensors' filter) and the references its
// commands are given in: altitude references, speed types, waypoint positions.
#include "vehicle_impl.hpp"

namespace avsim {

void Vehicle::Impl::update_navigation() {
  const fdm::ModelState& s = model.state();
  NavigationSolution& n = nav;
  n.time_s = s.time_s;
  n.latitude_rad = s.latitude_geod_rad;
  n.longitude_rad = s.longitude_rad;
  n.altitude_msl_m = s.altitude_msl_m;
  n.altitude_agl_m = s.altitude_agl_m;
  n.static_pressure_pa = model.property(fdm::CoreProperty::AtmospherePPsf) * fdm::units::kPsfToPa;
  n.pressure_altitude_m = fdm::pressure_altitude_m(n.static_pressure_pa);
  n.velocity_ned_m_s = s.velocity_ned_m_s;
  n.phi_rad = s.phi_rad;
  n.theta_rad = s.theta_rad;
  n.psi_rad = s.psi_rad;
  n.body_rates_rad_s = s.body_rates_rad_s;
  n.specific_force_body_m_s2 = s.accel_body_m_s2;
  n.true_airspeed_m_s = s.true_airspeed_m_s;
  n.indicated_airspeed_m_s = s.calibrated_airspeed_m_s;
  n.equivalent_airspeed_m_s = s.equivalent_airspeed_m_s;
  n.alpha_rad = s.alpha_rad;
  n.beta_rad = s.beta_rad;
  n.dynamic_pressure_pa = s.dynamic_pressure_pa;
  n.wind_ned_m_s = s.wind_ned_m_s;
  if (filter) filter(s, n);
  ne = frame.to_ne(n.latitude_rad, n.longitude_rad);
  vel_ne = n.velocity_ned_m_s.head<2>();
}

double Vehicle::Impl::reference_offset_m(AltitudeReference ref, double qnh_pa) const {
  switch (ref) {
    case AltitudeReference::Wgs84: return 0.0;
    case AltitudeReference::Agl: return nav.altitude_agl_m - nav.altitude_msl_m;
    case AltitudeReference::Pressure: return nav.pressure_altitude_m - nav.altitude_msl_m;
    case AltitudeReference::Baro:
      return fdm::pressure_altitude_m(nav.static_pressure_pa * fdm::kStdSeaLevelPressure_pa /
                                      qnh_pa) -
             nav.altitude_msl_m;
  }
  return 0.0;
}

double Vehicle::Impl::tas_from(SpeedType type, double value) const {
  switch (type) {
    case SpeedType::IndicatedAirspeed: {
      const double ratio = nav.indicated_airspeed_m_s > 1.0
                               ? nav.true_airspeed_m_s / nav.indicated_airspeed_m_s
                               : 1.0;
      return value * ratio;
    }
    case SpeedType::GroundSpeed: return value + wind_corr_m_s;
    case SpeedType::TrueAirspeed:
    case SpeedType::None: return value;
  }
  return value;
}

Vec2 Vehicle::Impl::waypoint_ne(const Waypoint& w) const {
  if (w.position_type == PositionType::Absolute) return frame.to_ne(w.latitude_rad, w.longitude_rad);
  return frame.to_ne(mission.origin_latitude_rad, mission.origin_longitude_rad) +
         Vec2(w.north_m, w.east_m);
}

void Vehicle::Impl::set_altitude_from(AltitudeReference ref, double value, double qnh) {
  if (is_nan(value)) return;
  alt.type = AltitudeCommandType::Altitude;
  alt.reference = ref;
  alt.value_m = value;
  alt.qnh_pa = qnh;
}

void Vehicle::Impl::set_speed_from(SpeedType type, double value) {
  if (type == SpeedType::None || !(value > 0.0)) return;
  spd.type = type;
  spd.value_m_s = value;
}

void Vehicle::Impl::hold_present() {
  alt = AltitudeChannel{};
  alt.type = AltitudeCommandType::Altitude;
  alt.reference = AltitudeReference::Wgs84;
  alt.value_m = nav.altitude_msl_m;
  spd.type = SpeedType::TrueAirspeed;
  spd.value_m_s = std::max(nav.true_airspeed_m_s, 1.0);
  lat.kind = LateralDemand::Kind::Heading;
  lat.value = nav.psi_rad;
  fd = FlightDirectorCommand{};
  fd.altitude_type = AltitudeCommandType::Altitude;
  fd.altitude_m = alt.value_m;
  fd.heading_type = HeadingCommandType::Heading;
  fd.heading_rad = wrap_2pi(nav.psi_rad);
  fd.speed_type = SpeedType::TrueAirspeed;
  fd.speed_m_s = spd.value_m_s;
}

}  // namespace avsim
