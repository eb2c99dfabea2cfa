// Private to libfdm: the ground reactions (<ground_reactions>, JSBSim's FGGroundReactions and
// FGLGear) and the external reactions (<external_reactions>, JSBSim's FGExternalForce): their
// loading and their per-step loads. JSBSim units (ft, lbs, slugs, degrees where JSBSim's
// properties are in degrees).
//
// The step, as JSBSim computes it:
//   1. default_steering() before the systems run: fcs/steer-pos-deg[i] = fcs/steer-cmd-norm *
//      max_steer for each steerable contact (a system may then write it).
//   2. ground_loads() with the other loads: each contact's compression and strut force (normal
//      to the ground), its friction coefficients and the friction constraints of the step.
//   3. external_loads() (forces and moments in BODY, LOCAL, WIND or INERTIAL axes).
//   4. resolve_friction() once every other load is known: the friction forces that stop each
//      contact point's sliding within the step, bounded by coefficient * normal force (JSBSim's
//      Lagrange multipliers solved by projected Gauss-Seidel, FGAccelerations).
// Airborne with room to spare, ground_loads() returns at once (no contact is evaluated).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "model/definition_impl.hpp"

namespace fdm::internal {

struct ModelImpl;

// What a contact keeps from one step to the next (JSBSim's FGLGear members).
struct ContactState {
  double steer_rad = 0.0;       // the wheel's steering angle
  double wheel_slip_deg = 0.0;  // kept while the wheel is nearly at rest
  Eigen::Vector3d wheel_velocity_fps = Eigen::Vector3d::Zero();  // gear axes (spins down off the ground)
  double multiplier_lbs[3] = {0.0, 0.0, 0.0};  // friction along roll, side, sliding (warm start)
  bool wow = false;
  bool use_fcs_gear_pos = false;  // gear/gear-pos-norm has been moved off 1: it drives the unit
  // Kept results: cos and sin of trig_steer_rad; Pacejka's curve (without its peak) at curve_slip_deg.
  double trig_steer_rad = 0.0, cos_steer = 1.0, sin_steer = 0.0;
  double curve_slip_deg = 0.0, curve_value = 0.0;
};

// One friction constraint of a step: a force along `direction_body` at `arm_body_ft` from the
// CG, between min_lbs and max_lbs; its value is ContactState::multiplier_lbs[slot] of `contact`.
struct FrictionConstraint {
  Eigen::Vector3d direction_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d arm_body_ft = Eigen::Vector3d::Zero();
  double min_lbs = 0.0, max_lbs = 0.0;
  int contact = 0, slot = 0;
};

// Per-model state of the ground reactions (ModelImpl::ground).
struct GroundState {
  std::vector<ContactState> contacts;  // sized on the first evaluation near the ground
  std::vector<FrictionConstraint> constraints;  // of the current step
  // Some contact touched, or a wheel still spins: evaluate every contact. True when made, so
  // that the first evaluation after an initial condition publishes every contact's state.
  bool active = true;
};

// What a gas cell or ballonet keeps from one step to the next besides its published
// properties (JSBSim's FGGasCell / FGBallonet members).
struct GasCellState {
  double dvolume_ideal_ft3 = 0.0;  // the ideal-gas volume's change over the last step
  double heat_flow = 0.0;          // a ballonet's heat flow of its last step (lbs ft / s)
  double mass_slug = 0.0;          // the gas's mass (a gas cell: with its ballonets') of the last step
  bool made = false;               // mass_slug set (the first use sets it from the contents)
};

// Loading (definition.cpp calls these for the sections).
void load_buoyant_forces(Definition& d, const xml::Element& buoyant_forces);
void load_ground_reactions(Definition& d, const xml::Element& ground_reactions);
void load_external_reactions(Definition& d, const xml::Element& external_reactions);

// Step 1: fcs/steer-pos-deg[i] from fcs/steer-cmd-norm (only when d.ground.any_steerable).
void default_steering(const Definition& d, double* v);

// Step 2, the evaluation near the ground (out of line). dt_s = 0 or trimming: no strut velocity.
// Adds the strut loads (body axes, lbs and lbs*ft about the CG); @return true when friction
// constraints are pending for resolve_friction().
bool contact_loads(ModelImpl& m, double* v, double dt_s, bool trimming, Eigen::Vector3d& f_lbs,
                   Eigen::Vector3d& m_lbsft);

// Step 4: the friction forces and moments (body axes, lbs and lbs*ft about the CG) given the
// sum of every other load, f_total_lbs and m_total_lbsft.
void resolve_friction(ModelImpl& m, double dt_s, const Eigen::Vector3d& f_total_lbs,
                      const Eigen::Vector3d& m_total_lbsft, Eigen::Vector3d& f_friction_lbs,
                      Eigen::Vector3d& m_friction_lbsft);

// forces/hold-down (JSBSim's FGAccelerations with its hold-down set): replaces m.loads by the
// loads that keep the body's velocity and rates relative to the Earth as they are (at rest after
// an initial condition at rest), and makes them the step's constraint loads (not extrapolated).
void hold_down_loads(ModelImpl& m);

// After step 3: the gas cells' buoyancy (body axes, lbs and lbs*ft about the CG). advance:
// the cells' state steps by dt_s (JSBSim runs them with dt = 0 at an initial condition);
// false (trimming): the buoyancy of the current state only.
void buoyant_loads(ModelImpl& m, double* v, double dt_s, bool advance, Eigen::Vector3d& f_lbs,
                   Eigen::Vector3d& m_lbsft);
// For the mass properties: // properties: each gas cell's and ballonet's weight (lbs) at its location (structural, in) into
// points (cleared first), their own moments of inertia (slug ft^2, diagonal, body axes) summed
// into own_inertia_slug_ft2; the masses of the last step, as JSBSim's mass balance runs before
// its buoyant forces.
void gas_mass_points(ModelImpl& m, const double* v, std::vector<std::pair<double, Eigen::Vector3d>>& points,
                     Eigen::Vector3d& own_inertia_slug_ft2);

// Step 3: the external forces' and moments' sum (body axes, lbs and lbs*ft about the CG).
void external_loads(ModelImpl& m, double* v, Eigen::Vector3d& f_lbs, Eigen::Vector3d& m_lbsft);

}  // namespace fdm::internal
