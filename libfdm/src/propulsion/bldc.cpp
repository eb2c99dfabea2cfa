// Brushless DC motor (<brushless_dc_motor>): loading and JSBSim's motor torque (bldc.hpp). The
// propeller it drives is stepped by Propulsion::run like any other, explicitly (as JSBSim: the
// motor's torque is made for one explicit step of the shaft).
#include "propulsion/bldc.hpp"

#include <algorithm>
#include <cmath>

#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

namespace {

double max_torque_lbsft(const BldcSpec& s, double rpm) {
  return s.max_current_a / s.kv_rpm_per_volt * kBldcTorqueConstant *
         (1.0 - rpm / (s.max_volts * s.kv_rpm_per_volt));
}

}  // namespace

void load_bldc(const xml::Element& e, BldcSpec& s) {
  e.warn_unknown_children({"maxvolts", "velocityconstant", "coilresistance", "noloadcurrent",
                           "deceleration_factor", "maxcurrent", "torqueconstant", "documentation",
                           "description"});
  // (JSBSim leaves these unset when absent: required here)
  s.max_volts = e.required_child("maxvolts").number();
  s.kv_rpm_per_volt = e.required_child("velocityconstant").number();
  s.coil_resistance_ohm = e.required_child("coilresistance").number();
  s.no_load_current_a = e.required_child("noloadcurrent").number();
  s.deceleration_factor = e.child_number("deceleration_factor", "", 1.0);
  if (!(s.max_volts > 0.0)) e.required_child("maxvolts").fail("<maxvolts> must be positive");
  if (!(s.kv_rpm_per_volt > 0.0)) e.required_child("velocityconstant").fail("<velocityconstant> must be positive (rpm/V)");
  if (!(s.coil_resistance_ohm > 0.0)) e.required_child("coilresistance").fail("<coilresistance> must be positive (ohm)");
  if (s.no_load_current_a < 0.0) e.required_child("noloadcurrent").fail("<noloadcurrent> must not be negative");
  for (const char* unused : {"maxcurrent", "torqueconstant"}) {
    if (xml::Element u = e.child(unused)) u.warn(std::string("<") + unused + "> is not read by JSBSim's motor (derived / fixed); ignored");
  }
  s.max_current_a = s.max_volts / s.coil_resistance_ohm + s.no_load_current_a;
}

double bldc_torque_lbsft(const BldcSpec& s, double throttle, double rpm, double torque_required_lbsft,
                         double ixx_slugft2, double dt_s) {
  const double required = std::fabs(torque_required_lbsft);
  const double current = bldc_current_a(s, required);
  const double volts = s.max_volts * throttle;
  // (JSBSim rounds this speed to whole rpm)
  const double delta_rpm = std::round((volts - current * s.coil_resistance_ohm) * s.kv_rpm_per_volt);
  const double available = max_torque_lbsft(s, rpm) - required;
  const double inertia = delta_rpm / 60.0 * 2.0 * units::kPi / std::max(0.00001, dt_s) * ixx_slugft2;
  if (delta_rpm >= 0.0) return std::min(inertia, available) + required;
  const double braking = rpm * kBldcTorqueConstant / s.kv_rpm_per_volt / s.kv_rpm_per_volt / s.coil_resistance_ohm;
  return required - std::min(std::fabs(inertia) / (std::max(s.deceleration_factor, 0.01) * 30.0), braking);
}

double bldc_steady_torque_lbsft(const BldcSpec& s, double throttle, double rpm) {
  const double fed = (s.max_volts * throttle / s.coil_resistance_ohm - s.no_load_current_a) *
                     kBldcTorqueConstant / s.kv_rpm_per_volt;
  return std::min(fed, max_torque_lbsft(s, rpm));
}

}  // namespace fdm::internal
