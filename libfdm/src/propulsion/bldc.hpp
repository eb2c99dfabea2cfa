// Private to libfdm/src/propulsion: the brushless DC motor (<brushless_dc_motor>, bldc.cpp), a
// newer JSBSim engine than the reference 2020.3 (which cannot load it): JSBSim's "three constant"
// motor equations, here as its FGBrushLessDCMotor documents and computes them.
//
// Elements (numbers, JSBSim's units):
//   <maxvolts>             V       battery voltage at full throttle (required)
//   <velocityconstant>     rpm/V   Kv (required)
//   <coilresistance>       ohm     Rm (required)
//   <noloadcurrent>        A       I0 (required)
//   <deceleration_factor>  -       how slowly the controller brakes (default 1)
// With JSBSim's torque constant Kt = 6.1217: the current a torque Q (lbf*ft) needs is
// I = Q Kv / Kt + I0, the stall current Imax = maxvolts / Rm + I0 and the torque limit
// Imax Kt / Kv (1 - rpm / (maxvolts Kv)).
#pragma once

#include "fdm/properties.hpp"

namespace fdm::internal {

struct BldcSpec {
  double max_volts = 0.0;
  double kv_rpm_per_volt = 0.0;
  double coil_resistance_ohm = 0.0;
  double no_load_current_a = 0.0;
  double deceleration_factor = 1.0;
  double max_current_a = 0.0;  // derived: max_volts / Rm + I0
  PropertyIndex current = kNoProperty;  // propulsion/engine[i]/current-a
};

inline constexpr double kBldcTorqueConstant = 6.1217;  // JSBSim's

// JSBSim's motor torque on the propeller (lbf*ft) for one time step of dt_s: at throttle, the
// propeller at `rpm` absorbing torque_required_lbsft, the propeller's polar moment ixx_slugft2.
// Accelerating (the voltage exceeds the coil's drop) it adds to the absorbed torque at most what
// takes the propeller by the commanded speed in one step and at most the torque limit's margin;
// decelerating, the controller brakes by the inertia torque / (30 deceleration_factor), at
// most the back-EMF braking torque rpm Kt / (Kv^2 Rm).
double bldc_torque_lbsft(const BldcSpec& s, double throttle, double rpm, double torque_required_lbsft,
                         double ixx_slugft2, double dt_s);
// The torque the motor holds in steady state (the trim's): the absorbed torque the voltage can
// feed, (throttle maxvolts / Rm - I0) Kt / Kv, within the torque limit at `rpm` (lbf*ft).
double bldc_steady_torque_lbsft(const BldcSpec& s, double throttle, double rpm);
// The current the motor draws for an absorbed torque (A).
inline double bldc_current_a(const BldcSpec& s, double torque_required_lbsft) {
  return torque_required_lbsft * s.kv_rpm_per_volt / kBldcTorqueConstant + s.no_load_current_a;
}

}  // namespace fdm::internal
