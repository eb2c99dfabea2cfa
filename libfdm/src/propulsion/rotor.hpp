// Private to libfdm/src/propulsion: JSBSim's <rotor> thruster (a helicopter's main, tail or tandem
// rotor) with the transmission between it and its engine. rotor.cpp loads it and steps it.
//
// The model is the one JSBSim 2020.3 computes (our own implementation of its equations, after
// Shaughnessy et al., NASA TP-1285 /SH79/, Talbot and Corliss, NASA TM-73254 /TA77/, and
// Bramwell's torque estimate); rotor.cpp explains it. Units are JSBSim's: ft, slug, lbf, rad, s,
// rpm.
//
// Elements of a <rotor> file (default in brackets, as JSBSim derives it):
//   diameter (FT) [42], numblades [3], gearratio [1] (engine rpm / rotor rpm),
//   nominalrpm [7160 / R], minrpm [1], maxrpm [2 nominalrpm], chord (FT) [solidity
//   clamp(2 / R, 0.07, 0.14) * pi R / blades], liftcurveslope (1/rad) [6], twist (RAD) [-0.17],
//   hingeoffset (FT) [0.05 R], flappingmoment (SLUG*FT2) [0.57 c^2 (R - e)^2],
//   massmoment (slug*ft) [3 I_b / R^2 * 0.45 R], polarmoment (SLUG*FT2) [1.1 I_b blades],
//   inflowlag (s) [16 / (Lock number * Omega_nominal)], tiplossfactor [1],
//   maxbrakepower (HP) [blades c R^2 / 60], gearloss (HP) [0.0025 * 0.5 blades c R^2],
//   gearmoment (SLUG*FT2) [0.1 polarmoment], groundeffectexp [0: none], groundeffectshift (FT) [0],
//   controlmap MAIN | TAIL | TANDEM [MAIN], ExternalRPM n (speed from engine n's rotor, or -1:
//   from propulsion/engine[i]/x-rpm-dict).
// The sense (+1 counter-clockwise seen from above, -1 clockwise, 0 coaxial: no torque), the
// location and the <orient> (roll, pitch, yaw: the rotor shaft along the thruster's x axis) come
// from the aircraft's <thruster> element.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "fdm/properties.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

struct PropulsionData;
struct AirState;
struct EngineDef;

enum class RotorControlMap { Main, Tail, Tandem };

struct RotorSpec {
  double radius_ft = 21.0;
  int blades = 3;
  double gear_ratio = 1.0;
  double nominal_rpm = 0.0, min_rpm = 1.0, max_rpm = 0.0;
  double chord_ft = 0.0;
  double lift_curve_slope = 6.0;  // 1/rad
  double twist_rad = -0.17;
  double hinge_offset_ft = 0.0;
  double flapping_moment_slugft2 = 0.0;
  double mass_moment_slugft = 0.0;
  double polar_moment_slugft2 = 0.0;
  double inflow_lag_s = 0.0;
  double tip_loss = 1.0;
  double max_brake_power_ftlbps = 0.0;
  double gear_loss_ftlbps = 0.0;
  double gear_moment_slugft2 = 0.0;
  double ground_effect_exp = 0.0;
  double ground_effect_shift_ft = 0.0;
  RotorControlMap control_map = RotorControlMap::Main;
  // <ExternalRPM>: the speed is not stepped but taken from engine `rpm_source`'s rotor-rpm
  // (times source_gear_ratio / gear_ratio), or from x-rpm-dict when rpm_source == -1
  bool external_rpm = false;
  int rpm_source = -1;
  double source_gear_ratio = 1.0;
  // derived at load
  double lock_number_by_rho = 0.0;  // a c R^4 / I_b (times rho: the Lock number)
  double solidity = 0.0;            // blades c / (pi R)
  double b2 = 1.0, b3 = 1.0, b4 = 1.0;  // powers of the tip loss factor
  double blade_area_r = 0.0;         // blades c R (ft^2 * ft / ft): the thrust's b c R
  // The step's filters use JSBSim's construction time step (FGFDMExec's default 1/120 s): the
  // first-order lag of the height above ground (1 Hz) and of the free-wheel unit (200 Hz).
  double filter_dt_s = 1.0 / 120.0;
  double hagl_ca = 0.0, hagl_cb = 0.0, fw_ca = 0.0, fw_cb = 0.0;
  double inflow_decay = 0.0;  // exp(-filter_dt_s / inflow_lag_s)
};

// Property indices of one rotor (its engine's are in EngineDef::p).
struct RotorProps {
  // inputs
  PropertyIndex collective = kNoProperty, lateral = kNoProperty, longitudinal = kNoProperty,
                ground_effect_scale = kNoProperty, brake = kNoProperty, clutch = kNoProperty,
                x_rpm_dict = kNoProperty, source_rpm = kNoProperty, h_agl = kNoProperty;
  // outputs
  PropertyIndex rotor_rpm = kNoProperty, a0 = kNoProperty, a1 = kNoProperty, b1 = kNoProperty,
                inflow_ratio = kNoProperty, advance_ratio = kNoProperty,
                induced_inflow_ratio = kNoProperty, vi = kNoProperty,
                thrust_coefficient = kNoProperty, torque = kNoProperty, theta_downwash = kNoProperty,
                phi_downwash = kNoProperty, free_wheel = kNoProperty;
  // state: the transmission's engine-side and rotor-side speeds (rotor rpm), the filters' last
  // input and output
  PropertyIndex engine_side_rpm = kNoProperty, rotor_side_rpm = kNoProperty,
                hagl_in = kNoProperty, hagl_out = kNoProperty, fw_in = kNoProperty,
                fw_out = kNoProperty;
  // 1 once the rotor has been time stepped (or its steady state searched): until then an
  // evaluation at a zero step starts from the rotor's initial state, however many the model
  // makes before its first step, and the first time step is itself made at a zero step
  // (rotor.cpp, rotor_engine_step: JSBSim's two RunIC evaluations)
  PropertyIndex stepped = kNoProperty;
  // steady-state searches asked for (an engine started) before the first time step: made after
  // it (rotor_settle_pending), as JSBSim evaluates the model before it starts the engines
  PropertyIndex pending_settles = kNoProperty;
};

struct RotorDef {
  RotorSpec spec;
  RotorProps p;
  // the thruster's orientation (<orient> roll, pitch, yaw): thruster axes to body axes
  Eigen::Matrix3d body_from_thruster = Eigen::Matrix3d::Identity();
  double pitch_rad = 0.0, yaw_rad = 0.0;  // the <orient> pitch and yaw body_from_thruster is of
  double roll_rad = 0.0;  // the <orient> roll (pitch and yaw: engine[i]/pitch-angle-rad, yaw-angle-rad)
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
  double sense = 1.0;  // +1, -1 or 0 (coaxial)
};

// JSBSim's thruster-to-body rotation for <orient> roll, pitch, yaw (FGForce's custom transform).
Eigen::Matrix3d rotor_body_from_thruster(double roll_rad, double pitch_rad, double yaw_rad);

// Sets a rotor engine's rotor speed to that of engine speed engine_rpm (JSBSim's piston engine
// start sets its thruster's speed to twice idle so).
void start_rotor_at(const EngineDef& e, double* values, double engine_rpm);

// Reads a <rotor> file's root into `spec`; `engine_index` is the engine the rotor is thruster
// of, `engine_count_before` how many engines were loaded before it (an <ExternalRPM> source must
// be one of them), `source_gear_ratios[k]` engine k's thruster gear ratio. Throws XmlError for
// bad values; warns where JSBSim warns (missing main dimensions, unknown control map).
void load_rotor(const xml::Element& rotor, int engine_index, const double* source_gear_ratios,
                int engine_count_before, RotorSpec& spec);

// Interns rotor `def`'s properties (engine i) and sets their defaults.
void intern_rotor_properties(int engine_index, RotorDef& def, PropertyCatalog& catalog);

// What a rotor's step reads of the flight condition (body axes, JSBSim units).
struct RotorInputs {
  double rho_slugft3 = 0.0023769;
  Eigen::Vector3d uvw_aero_fps = Eigen::Vector3d::Zero();
  Eigen::Vector3d pqr_aero_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d cg_in = Eigen::Vector3d::Zero();
};

// The rotor's aerodynamic state at one rotor speed (the quantities JSBSim publishes).
struct RotorLoads {
  double thrust_lbs = 0.0, torque_lbsft = 0.0;
  double mu = 0.0, lambda = 0.0, nu = 0.0, vi_fps = 0.0, ct = 0.0;
  double a0 = 0.0, a1s = 0.0, b1s = 0.0;
  double theta_downwash = 0.0, phi_downwash = 0.0;
  Eigen::Vector3d force_body_lbs = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_lbsft = Eigen::Vector3d::Zero();  // about the CG
};

// One evaluation of the rotor at speed rpm (already within [min_rpm, max_rpm]) with the inflow
// state lambda_prev / nu_prev (advanced here by one lag step) and ground-effect factor
// ge_factor; a1s_prev, b1s_prev are the last step's flapping (JSBSim's downwash angles use them).
// body_from_thruster: the shaft's current orientation (RotorDef::body_from_thruster unless the
// thruster's pitch or yaw properties turned it).
RotorLoads rotor_loads(const RotorDef& r, const Eigen::Matrix3d& body_from_thruster,
                       const RotorInputs& in, double rpm, double collective_rad,
                       double lateral_rad, double longitudinal_rad, double lambda_prev,
                       double nu_prev, double ge_factor, double a1s_prev, double b1s_prev);

// Power an engine delivers this step to a shaft that turns at engine_rpm (its own speed, rpm):
// runs its state machine (start, stop, manifold pressure lag), burns its fuel (not when
// settling), publishes its engine outputs, and returns the power in ft*lbf/s (JSBSim's
// HP * 550, negative when friction wins). Defined in propulsion.cpp; for every engine kind that
// can drive a rotor.
// (dt_s == 0: the manifold pressure holds, as JSBSim's lag does at a zero step; burn_fuel false:
// no fuel is drawn.)
double engine_shaft_power_ftlbps(const PropulsionData& d, std::size_t engine_index, double* values,
                                 const AirState& air, double engine_rpm, double dt_s, bool burn_fuel);

// The flight condition the engines see (propulsion.cpp's reading of the atmosphere properties).
AirState read_propulsion_air(const double* values);

// One step of engine `engine_index` with its rotor (settle: a zero time step, the rotor's lagged
// states advance but its speed does not, as in JSBSim's evaluation at a zero time step; before
// the first time step such evaluations restart from the initial state, see rotor.cpp, unless
// `trimming`); adds the rotor's force and moment (body axes, lbf and lbf*ft about the CG) to
// force / moment.
void rotor_engine_step(const PropulsionData& d, std::size_t engine_index, double* values,
                       const AirState& air, const RotorInputs& in, double dt_s, bool settle,
                       bool trimming, bool burn_fuel, Eigen::Vector3d& force,
                       Eigen::Vector3d& moment);

// JSBSim's steady-state search of a rotor engine just started (FGPropulsion::GetSteadyState): up
// to 6000 engine and rotor evaluations with a 0.5 s transmission step until the thrust changes by
// less than 1e-4 lbs for 120 in a row.
void rotor_engine_settle(const PropulsionData& d, std::size_t engine_index, double* values);

// After an engine is started: every rotor engine's steady-state search (rotor_engine_settle), now
// if the rotors have been time stepped, else recorded for rotor_settle_pending.
void rotor_request_settle(const PropulsionData& d, double* values);

// The searches rotor_request_settle recorded, made after the first time step's engines
// (Propulsion::run calls it after every rotor aircraft's engine pass; nothing to do but check,
// once they are made).
void rotor_settle_pending(const PropulsionData& d, double* values);

}  // namespace fdm::internal
