// Private to libfdm: JSBSim-format propulsion (<propulsion> of an aircraft file).
//
// Loads <engine file="..."> (piston_engine, electric_engine, rocket_engine, brushless_dc_motor)
// with their <thruster file="..."> (propeller, nozzle, direct) and <tank> elements, and computes per step the propulsive force and moment
// in body axes. Everything that changes while flying (rpm, manifold pressure lag, blade angle,
// tank contents, running/cranking flags, fuel used ...) lives in the instance's property values,
// so a Model is copied by copying its value array; a Propulsion is immutable after load().
//
//   fdm::PropertyCatalog catalog;
//   fdm::internal::Propulsion propulsion;
//   propulsion.load(root.required_child("propulsion"), aircraft_dir, root_dir, catalog);
//   std::vector<double> values = catalog.make_values();
//   propulsion.set_running(values.data(), -1, true);
//   fdm::internal::StepContext ctx{values.data(), 1.0 / 120.0};
//   Eigen::Vector3d f_lbf, m_lbsft;
//   propulsion.run(ctx, f_lbf, m_lbsft);
//
// Frames and units: forces in body axes (x forward, y right, z down) in lbf, moments about the CG
// in lbf*ft; locations in JSBSim's structural frame (x aft, y right, z up) in inches. Properties
// carry JSBSim's names and units.
//
// <engine> and <thruster> accept <orientation> or JSBSim's older <orient> (pitch and yaw turn the
// thrust line; they are the defaults of engine[i]/pitch-angle-rad and yaw-angle-rad).
//
// Published properties (i = engine index, written "engine" for i = 0; t = tank index):
//   inputs   fcs/throttle-pos-norm[i], fcs/mixture-pos-norm[i] (default 1; fcs/mixture-cmd-norm[i]
//            also defaults to 1 for piston engines and is set with pos by set_running),
//            fcs/advance-pos-norm[i], fcs/feather-pos-norm[i],
//            propulsion/engine[i]/magneto_cmd (0 off, 1 left, 2 right, 3 both),
//            propulsion/engine[i]/starter, propulsion/engine[i]/cutoff,
//            propulsion/engine[i]/set-running (read: running; write 0/1: stop/start now),
//            propulsion/engine[i]/pitch-angle-rad, yaw-angle-rad, reverser-angle-rad,
//            propulsion/engine[i]/constant-speed-mode,
//            propulsion/magneto_cmd, starter_cmd, cutoff_cmd (written: copied to every engine at
//            the next run(), then reset to -1, "no command"),
//            propulsion/set-running (written N: start engine N, -1: all; reads back -2),
//            propulsion/fuel_freeze, propulsion/tank[t]/contents-lbs, priority,
//            external-flow-rate-pps
//   outputs  propulsion/engine[i]/ thrust-lbs, engine-rpm, propeller-rpm, advance-ratio,
//            blade-angle, power-hp, map-inhg, map-pa, fuel-flow-rate-pps, fuel-flow-rate-gph,
//            fuel-used-lbs, bsfc-lbs_hphr, running, cranking, starved, torque-lbsft (engine shaft),
//            propeller-torque-ftlb, propeller-power-ftlbps, helical-tip-Mach,
//            prop-induced-velocity_fps, thrust-coefficient, power-coefficient, boost-speed,
//            rockets (rocket.cpp): vacuum-thrust_lbs, total-impulse, total-vac-impulse,
//            oxi-flow-rate-pps, isp, mixture-ratio, thrust-variation_pct,
//            total-isp-variation_pct; brushless motors (bldc.cpp): current-a,
//            propulsion/tank[t]/ pct-full, contents-volume-gal, capacity-lbs, unusable-lbs,
//            unusable-volume-gal (read-write: the unusable fuel is this volume times the density),
//            density-lbs_per_gal, x-position, y-position, z-position (in), temperature-degC,
//            local-ixx-slug_ft2, local-iyy-slug_ft2, local-izz-slug_ft2,
//            propulsion/refuel, propulsion/fuel_dump (inputs: JSBSim's refuelling and dumping),
//            propulsion/total-fuel-lbs, propulsion/total-oxidizer-lbs,
//            forces/fb[xyz]-prop-lbs, moments/[lmn]-prop-lbsft.
//   A propeller's outputs of a step are those at the rpm its shaft has at the start of the step
//   (as JSBSim computes thrust, then advances the rpm), and engine-rpm / propeller-rpm publish
//   that rpm; the rpm the step advances the shaft to is the next step's. The shaft step is an
//   implicit Euler step with a lagged Jacobian (propulsion.cpp, kJacobianRefreshSteps), one full
//   engine + propeller evaluation per step in steady running.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// Finds the file an <engine file="name"> or <thruster file="name"> names: returns an existing
// path, or throws XmlError at `where` (the including element: its file and line).
using EngineFileResolver =
    std::function<std::filesystem::path(const std::string& name, const xml::Element& where)>;

// JSBSim's search order for `name` (".xml" appended unless present): the aircraft folder, its
// Engines/ and engine/ sub-folders, then `root_dir`/engine/. Throws XmlError at `where` naming
// the file and every place looked in.
std::filesystem::path resolve_engine_file(const std::filesystem::path& aircraft_dir,
                                          const std::filesystem::path& root_dir,
                                          const std::string& name, const xml::Element& where);

// A resolver bound to resolve_engine_file(aircraft_dir, root_dir, ...).
EngineFileResolver make_engine_file_resolver(const std::filesystem::path& aircraft_dir,
                                             const std::filesystem::path& root_dir);

struct PropulsionData;  // implementation (propulsion_impl.hpp)

class Propulsion {
 public:
  Propulsion();
  ~Propulsion();
  Propulsion(const Propulsion&) = delete;
  Propulsion& operator=(const Propulsion&) = delete;
  Propulsion(Propulsion&&) noexcept;
  Propulsion& operator=(Propulsion&&) noexcept;

  // Loads a <propulsion> element; engine and thruster files are found with `resolve`.
  // Interns every property it reads or publishes into `catalog` and sets their defaults (tank
  // contents, blade angle ...). Throws XmlError naming file and line for any bad input.
  void load(const xml::Element& propulsion, PropertyCatalog& catalog,
            const EngineFileResolver& resolve);
  // Same, resolving files with resolve_engine_file(aircraft_dir, root_dir, ...).
  void load(const xml::Element& propulsion, const std::filesystem::path& aircraft_dir,
            const std::filesystem::path& root_dir, PropertyCatalog& catalog);

  // One step: engines, thrusters, fuel. Reads atmosphere/, velocities/, inertia/cg-*-in and the
  // inputs above from ctx.values; writes the outputs. With ctx.dt_s == 0 or ctx.trimming, the
  // engines are put in their steady state at the current controls (rpm, manifold pressure,
  // governed blade angle) and no fuel is burnt. Never allocates or throws.
  // @param force_body_lbf total propulsive force, body axes, lbf.
  // @param moment_body_lbsft total propulsive moment about the CG (thrust arm, torque reaction,
  //        gyroscopic), body axes, lbf*ft.
  void run(StepContext& ctx, Eigen::Vector3d& force_body_lbf,
           Eigen::Vector3d& moment_body_lbsft) const;

  // Starts (running = true: magnetos on both, starter off, fcs/mixture-cmd/pos-norm set to
  // p_amb / p_sl (full rich at sea level), rpm, blade angle and manifold pressure at their
  // steady state for the current controls and flight condition, as JSBSim's init `running`) or
  // stops (magnetos off) engine `engine`, or every engine when engine == -1. Out-of-range
  // indices are ignored. keep_mixture_command: a set-running property written by a script or
  // the user (JSBSim's propulsion/set-running, engine[i]/set-running) leaves
  // fcs/mixture-cmd-norm as it is, as JSBSim does (its mixture position follows the command from
  // the next FCS pass on); only the initial condition's `running` sets the command too.
  // initial_condition: the start of an initial condition's `running` (JSBSim's InitRunning): a
  // piston engine is settled at full throttle whatever its throttle reads, and the settling
  // passes (dt == 0, not trimming) before the first time step or trim keep that state.
  void set_running(double* values, int engine, bool running, bool keep_mixture_command = false,
                   bool initial_condition = false) const;
  // @return the engine whose propulsion/engine[i]/set-running is property `index`, or -1.
  int engine_of_set_running(PropertyIndex index) const;

  int engine_count() const;
  int tank_count() const { return static_cast<int>(tank_mass_.size()); }

  // Current weight of tank i (its contents), lbs; 0 for an invalid index.
  double tank_weight_lbs(const double* values, int i) const {
    if (i < 0 || i >= tank_count()) return 0.0;
    return std::max(0.0, values[tank_mass_[static_cast<std::size_t>(i)].contents]);
  }
  // Location of tank i's contents when full, structural frame, inches.
  Eigen::Vector3d tank_location_in(int i) const;
  // Current location of tank i's contents: moves linearly towards <drain_location> as it
  // empties (JSBSim), structural frame, inches.
  Eigen::Vector3d tank_location_in(const double* values, int i) const {
    if (i < 0 || i >= tank_count()) return Eigen::Vector3d::Zero();
    const TankMass& t = tank_mass_[static_cast<std::size_t>(i)];
    const double f = std::clamp(values[t.contents] / t.capacity_lbs, 0.0, 1.0);
    return t.drain_location_in + f * (t.location_in - t.drain_location_in);
  }
  // Sum of FUEL tank contents, lbs.
  double total_fuel_lbs(const double* values) const;
  // Whether any tank's contents have moments of inertia of their own (tank_local_inertia_slug_ft2).
  bool has_tank_local_inertia() const { return has_local_inertia_; }
  // The principal moments of inertia (xx, yy, zz; body axes = the tank's) of tank i's contents
  // about their own centre, as JSBSim's tanks compute them, slug*ft2: a liquid in a tank with a
  // <radius> r, 0.4 m r^2 <inertia_factor> (a sphere); a solid grain (<grain_config>) a hollow
  // (CYLINDRICAL, the bore growing as it burns) or solid (ENDBURNING, shortening) cylinder along
  // x. Zero for other tanks and invalid indices. (The parallel-axis part is the caller's.)
  Eigen::Vector3d tank_local_inertia_slug_ft2(const double* values, int i) const;

 private:
  // What the mass properties read of each tank every step (a copy of the TankDef fields, here
  // so that those reads are inline): contents property, capacity (lbs), full and drain
  // locations (structural frame, in).
  struct TankMass {
    PropertyIndex contents = kNoProperty;
    double capacity_lbs = 0.0;
    Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
    Eigen::Vector3d drain_location_in = Eigen::Vector3d::Zero();
  };
  std::unique_ptr<PropulsionData> data_;
  std::vector<TankMass> tank_mass_;
  bool has_local_inertia_ = false;
};

}  // namespace fdm::internal
