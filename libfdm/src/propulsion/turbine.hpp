// Private to libfdm/src/propulsion: JSBSim's turbine (<turbine_engine>) and turboprop
// (<turboprop_engine>) engines. The per-step state lives in the instance's property values, as
// for the other engines (propulsion.hpp); the specs here are immutable after load.
//
// turbine_engine (turbine.cpp), as JSBSim 2020.3 computes it (FGTurbine): N1 and N2 (percent)
// follow the throttle through rate-limited "seeks", thrust is idle + (mil - idle) N2norm^2 from
// the IdleThrust and MilThrust functions (of Mach and altitude, say), the afterburner
// (augmented, augmethod 0/1/2 with AugThrust) and water injection (injected, Injection,
// injection-time) scale it, fuel flow is TSFC * thrust, and the engine passes through the
// phases Off, SpinUp (starter), Start, Run, Stall, Seize and Trim (dt = 0). It drives a
// <direct> thruster: thrust * cos(reverser angle) along the thruster axis.
//
// Elements read (JSBSim's names; default in brackets):
//   milthrust [10000 lbf], maxthrust [10000 lbf] (unit= LBS or N), bypassratio [0], bleed [0],
//   tsfc [0.8 lbm/hr/lbf], atsfc [1.7], idlen1 [30], idlen2 [60], maxn1 [100], maxn2 [100],
//   ignitionn1 [5.21], ignitionn2 [25.18], n1spinup [1], n2spinup [3], n1startrate [1.4],
//   n2startrate [2], n1spindown [2], n2spindown [2], augmented [0], augmethod [0], injected [0],
//   injection-time [30 s; when present InjWaterNorm starts at 1], injection-N1-inc [0],
//   injection-N2-inc [0], disable-windmill [0], and <function>s: IdleThrust, MilThrust,
//   AugThrust, Injection, N1SpoolUp, N1SpoolDown, N2SpoolUp, N2SpoolDown (published as
//   propulsion/engine[i]/<name>; the spool functions replace JSBSim's default spool rates),
//   and any other function (pre, or type="post"), published under its own name.
//
// Properties (i = engine index): inputs fcs/throttle-pos-norm[i] (above 1: afterburner command
// with augmethod 2), propulsion/engine[i]/starter, cutoff (default 1), set-running,
// augmentation (augmethod 0), injection_cmd, bleed-factor, MaxN1, MaxN2, InjectionTimer,
// InjWaterNorm, InjN1increment, InjN2increment, seized, stalled, reverser-angle-rad;
// outputs n1, n2, thrust-lbs, fuel-flow-rate-pps, fuel-flow-rate-gph, fuel-used-lbs, running,
// cranking, starved, tsfc (the corrected TSFC), atsfc, egt-degC, epr, oil-pressure-psi,
// oil-temperature-degF, nozzle-pos-norm, phase (0 Off, 1 Run, 2 SpinUp, 3 Start, 4 Stall,
// 5 Seize, 6 Trim).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "math/function.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

struct EngineDef;
struct PropulsionData;
struct AirState;

// JSBSim's engine phases (FGTurbine::phaseType), the values of propulsion/engine[i]/phase.
enum class TurbinePhase { Off = 0, Run = 1, SpinUp = 2, Start = 3, Stall = 4, Seize = 5, Trim = 6 };

// Property indices of one turbine (the EngineProps of propulsion_impl.hpp hold the ones every
// engine has: throttle, starter, cutoff, running, thrust, fuel flow ...).
struct TurbineProps {
  PropertyIndex n1 = kNoProperty, n2 = kNoProperty, phase = kNoProperty, augmentation = kNoProperty,
                injection = kNoProperty, seized = kNoProperty, stalled = kNoProperty,
                bleed = kNoProperty, max_n1 = kNoProperty, max_n2 = kNoProperty,
                injection_timer = kNoProperty, water_norm = kNoProperty, inj_n1_inc = kNoProperty,
                inj_n2_inc = kNoProperty, tsfc = kNoProperty, atsfc = kNoProperty,
                egt_degc = kNoProperty, epr = kNoProperty, oil_pressure_psi = kNoProperty,
                oil_temp_degf = kNoProperty, nozzle = kNoProperty;
  // state JSBSim keeps in members: N2 normalised (0 idle .. 1 max) of the last run step, fuel
  // flow (lbs/hr), oil temperature (K); and whether the engine was just started by
  // set_running (it then stays in Run through evaluations at dt = 0 until the first step)
  PropertyIndex n2norm = kNoProperty, fuel_flow_pph = kNoProperty, oil_temp_k = kNoProperty,
                hold_run = kNoProperty;
};

// A function of the engine file and where its value goes.
struct EngineFunction {
  Function f;
  PropertyIndex output = kNoProperty;
};

struct TurbineSpec {
  double mil_thrust_lbs = 10000.0, max_thrust_lbs = 10000.0;
  double bypass_ratio = 0.0, bleed = 0.0, tsfc = 0.8, atsfc = 1.7;
  double idle_n1 = 30.0, idle_n2 = 60.0, max_n1 = 100.0, max_n2 = 100.0;
  double ignition_n1 = 5.21, ignition_n2 = 25.18;
  double n1_spinup = 1.0, n2_spinup = 3.0, n1_start_rate = 1.4, n2_start_rate = 2.0;
  double n1_spindown = 2.0, n2_spindown = 2.0;
  int augmented = 0, aug_method = 0, injected = 0;
  double injection_time_s = 30.0;
  double initial_water_norm = 0.0;  // 1 when <injection-time> is given (JSBSim)
  double inj_n1_inc = 0.0, inj_n2_inc = 0.0;
  bool disable_windmill = false;
  double idle_ff_pph = 0.0;  // JSBSim's estimate 107 milthrust^0.2
  // pre functions (in file order) and post functions; the named ones by position in `pre`
  // (-1: absent)
  std::vector<EngineFunction> pre, post;
  int idle_thrust = -1, mil_thrust = -1, aug_thrust = -1, injection = -1;
  int n1_spool_up = -1, n1_spool_down = -1, n2_spool_up = -1, n2_spool_down = -1;
  TurbineProps p;
};

// Reads a <turbine_engine> (engine index `i`: '#' in its functions' property names) and interns
// its properties. Throws XmlError naming file and line for bad input.
void load_turbine(const xml::Element& e, int i, PropertyCatalog& catalog, TurbineSpec& spec);

// The flight condition a turbine-family engine sees in one step.
struct TurbineEnv {
  double dt_s = 0.0;
  bool settle = false;    // trimming or dt == 0: JSBSim's Trim phase
  bool trimming = false;  // the trim's evaluations (not an evaluation at dt == 0 of the IC)
  double qbar_psf = 0.0, tat_c = 15.0, density_ratio = 1.0, t_r = 518.67;
  Eigen::Vector3d uvw = Eigen::Vector3d::Zero(), cg_in = Eigen::Vector3d::Zero();
  Rng* rng = nullptr;
};

// The thrust (lbf, before the thruster) of JSBSim's Trim phase: the steady state at throttle
// `throttle` (above 1: afterburner command), with the engine's function values as they stand in
// `v`. Sets `augmentation` as the Trim phase does (augmethod 1).
double turbine_trim_thrust(const TurbineSpec& s, const double* v, double throttle,
                           bool injection_on, bool& augmentation);

// Evaluates engine functions in order, each writing its output property.
void run_engine_functions(const std::vector<EngineFunction>& fs, double* v, Rng* rng);

// The unit thrust axis in body axes for engine[i]/pitch-angle-rad and yaw-angle-rad.
Eigen::Vector3d thrust_axis(double pitch_rad, double yaw_rad);

// Adds a thruster's force (`thrust_lbs` along its axis, turned by engine[i]/pitch-angle-rad and
// yaw-angle-rad, body axes, lbf) and its moment about the CG (lbf*ft), the force acting at
// `location_in` (structural frame, in; nullptr: the thruster's location).
void add_thruster_load(const EngineDef& e, const double* v, double thrust_lbs,
                       const Eigen::Vector3d& cg_in, Eigen::Vector3d& force_lbf,
                       Eigen::Vector3d& moment_lbsft, const Eigen::Vector3d* location_in = nullptr);

// Draws one step's fuel (fuel_pps for dt s) as JSBSim's FGPropulsion::ConsumeFuel does: the feed
// tanks of the best priority (lowest, >= 1) holding usable fuel share it equally, none drained
// below its unusable fuel; sets engine[i]/starved when none has usable fuel. Nothing with
// propulsion/fuel_freeze set.
void consume_turbine_fuel(const PropulsionData& d, const EngineDef& e, double* v, double fuel_pps, double dt);

// One step of every turbine-family engine of `d` (each EngineDef with a turbine spec): engine,
// thruster, fuel. Adds their force (body axes, lbf) and moment (about the CG, lbf*ft).
void step_turbine_engines(const PropulsionData& d, double* v, const TurbineEnv& env,
                          Eigen::Vector3d& force_lbf, Eigen::Vector3d& moment_lbsft);

// Starts a turbine-family engine as JSBSim 2020.3's init `running` and propulsion/set-running
// do (measured with the 2020.3 binary: the engine is in Run at the steady state of full
// throttle, N1 = maxn1 and N2 = maxn2, whatever the throttle, and spools to the throttle's from
// the first step on; a turboprop's propeller keeps its rpm), or marks one not running or marks it not running (as JSBSim's set-running 0,
// which leaves cutoff as it is: a turbine above 15 % N2 then restarts by itself).
void turbine_set_running(const EngineDef& e, double* v, bool running);

}  // namespace fdm::internal
