// Private to libfdm: the compiled, immutable content of an aircraft definition.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fdm/model.hpp"
#include "fdm/output.hpp"
#include "fdm/properties.hpp"
#include "math/function.hpp"
#include "planet_impl.hpp"

namespace fdm::internal {

class Systems;
class Propulsion;

// One <axis> of <aerodynamics>: the sum of its functions.
enum class AeroAxis { Drag, Side, Lift, Roll, Pitch, Yaw, X, Y, Z, Axial, Normal };

struct AeroTerm {
  AeroAxis axis;
  Function function;
};

enum class MomentFrame { Body, Stability, Wind };

struct PointMass {
  std::string name;
  PropertyIndex weight_lbs = kNoProperty;  // inertia/pointmass-weight-lbs[i] (writable)
  // inertia/pointmass-location-{X,Y,Z}-inches[i] (writable: the mass moves, as in JSBSim)
  PropertyIndex location_prop[3] = {kNoProperty, kNoProperty, kNoProperty};
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();  // structural frame
  Eigen::Matrix3d inertia_slug_ft2 = Eigen::Matrix3d::Zero();  // own inertia (body axes)
  // Shape for the own inertia, recomputed when the weight changes (0: none).
  enum class Shape { None, Tube, Cylinder, Sphere, Ball } shape = Shape::None;
  double radius_ft = 0.0, length_ft = 0.0;
};

// A <contact> of <ground_reactions> (JSBSim's FGLGear): a wheel on a strut (BOGEY) or a point
// of the structure (STRUCTURE), JSBSim units. ground_reactions.cpp computes its loads.
enum class SteerType { Steerable, Fixed, Castered };
enum class DampingLaw { Linear, Square };  // force = b v or b v^2 (damping_coeff type="SQUARE")

struct Contact {
  std::string name;
  bool bogey = true;  // BOGEY (wheel) or STRUCTURE
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();  // structural frame
  // <orientation> (BOGEY only): the strut's axes in body axes (identity: the strut along body z).
  Eigen::Matrix3d R_body_from_gear = Eigen::Matrix3d::Identity();
  // Coefficients as loaded (JSBSim's defaults: 0 for a BOGEY; 1, 1 and 0 for a STRUCTURE). The
  // step reads them from gear/unit[i]/*_coeff, which a script may write.
  double static_friction = 0.0, dynamic_friction = 0.0, rolling_friction = 0.0;
  double spring_lbs_ft = 0.0;
  // lbs/ft/sec (Linear) or lbs/ft^2/sec^2 (Square)
  double damping_lbs_ft_s = 0.0, damping_rebound_lbs_ft_s = 0.0;
  DampingLaw damping_law = DampingLaw::Linear, rebound_law = DampingLaw::Linear;
  // <strut_force><function>: the strut force (lbs, negative pushing the aircraft away from the
  // ground), evaluated every step from this contact's compression-ft and
  // compression-velocity-fps; replaces the spring and dampers.
  bool has_strut_function = false;
  Function strut_force;
  double max_steer_deg = 0.0;
  SteerType steer_type = SteerType::Fixed;
  int brake_group = 0;  // 0 none, 1 left, 2 right, 3 center (NOSE and TAIL brake with center)
  bool retractable = false;
  // <table name="CORNERING_COEFF">: side friction coefficient against the slip angle (deg),
  // breakpoints increasing; empty: Pacejka's formula with the static coefficient as its peak.
  std::vector<double> cornering_slip_deg, cornering_coeff;
  // Published (gear/unit[i]/... for a BOGEY, contact/unit[i]/... for a STRUCTURE).
  PropertyIndex wow = kNoProperty, compression_ft = kNoProperty, compression_velocity_fps = kNoProperty;
  PropertyIndex static_friction_coeff = kNoProperty, dynamic_friction_coeff = kNoProperty;
  PropertyIndex rolling_friction_coeff = kNoProperty, side_friction_coeff = kNoProperty;
  PropertyIndex slip_angle_deg = kNoProperty, wheel_speed_fps = kNoProperty;
  PropertyIndex steering_angle_deg = kNoProperty, castered = kNoProperty;  // CASTERED
  PropertyIndex pos_norm = kNoProperty;                                    // retractable
  PropertyIndex steer_pos_deg = kNoProperty;  // fcs/steer-pos-deg[i]: not FIXED
};

// Inputs of the ground reactions other than the contacts' own properties.
struct GroundInputs {
  PropertyIndex steer_cmd_norm = kNoProperty;  // fcs/steer-cmd-norm
  PropertyIndex brake_cmd_norm[4] = {kNoProperty, kNoProperty, kNoProperty, kNoProperty};  // -, left, right, center
  PropertyIndex gear_pos_norm = kNoProperty;  // gear/gear-pos-norm
  bool any_steerable = false;                 // some contact's fcs/steer-pos-deg[i] to set
};

// A top-level <function> outside any model section (or <aerodynamics><function>): evaluated
// every step before the aerodynamic axes, its value written to its output property.
struct Definition {
  std::string name;
  std::filesystem::path aircraft_dir, root_dir, file;
  PropertyCatalog catalog;

  // <planet> (JSBSim 1.1+): Earth size, shape, rotation and gravitation; WGS-84 by default.
  Planet planet;

  // metrics (JSBSim units)
  double wing_area_ft2 = 0.0, wing_span_ft = 0.0, chord_ft = 0.0;
  double htail_area_ft2 = 0.0, htail_arm_ft = 0.0, vtail_area_ft2 = 0.0, vtail_arm_ft = 0.0;
  double wing_incidence_rad = 0.0;
  Eigen::Vector3d aero_rp_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d eyepoint_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d vrp_in = Eigen::Vector3d::Zero();

  // mass balance
  double empty_weight_lbs = 0.0;
  Eigen::Vector3d empty_cg_in = Eigen::Vector3d::Zero();
  Eigen::Matrix3d empty_inertia_slug_ft2 = Eigen::Matrix3d::Identity();  // body axes matrix
  std::vector<PointMass> point_masses;

  // aerodynamics
  std::vector<Function> pre_functions;  // <aerodynamics><function> and top-level functions
  std::vector<AeroTerm> aero_terms;
  // pre_functions then aero_terms (slot: the term's AeroAxis), as compute_loads evaluates them;
  // built once loading is complete.
  FunctionBatch aero_batch;
  MomentFrame moment_frame = MomentFrame::Body;
  double alpha_limit_max_rad = 1e9, alpha_limit_min_rad = -1e9;  // aero/alpha-max/min
  double hysteresis_max_rad = 1e9, hysteresis_min_rad = -1e9;

  // ground
  std::vector<Contact> contacts;
  // The largest distance of a contact point from the empty CG (inches): with the CG anywhere
  // within c of it, no contact can touch the ground while the CG is higher than this plus c.
  double contact_reach_in = 0.0;

  GroundInputs ground;

  // <external_reactions>: <force>s and <moment>s (JSBSim's FGExternalForce), JSBSim units.
  enum class ReactionFrame { Body, Local, Wind, Inertial };
  struct ExternalForce {
    std::string name;
    bool is_moment = false;  // <moment>: magnitude-lbsft along (l, m, n), no location
    ReactionFrame frame = ReactionFrame::Body;
    bool has_function = false;
    Function magnitude_function;              // <function>, else the magnitude property
    PropertyIndex magnitude = kNoProperty;    // external_reactions/NAME/magnitude[-lbsft]
    PropertyIndex direction[3] = {kNoProperty, kNoProperty, kNoProperty};  // /x /y /z or /l /m /n
    PropertyIndex location_in[3] = {kNoProperty, kNoProperty, kNoProperty};  // /location-x-in ...
    Eigen::Vector3d location_default_in = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction_default = Eigen::Vector3d::Zero();
  };
  std::vector<ExternalForce> external_forces;

  // <buoyant_forces>: the gas cells (JSBSim's FGGasCell) with their ballonets (FGBallonet),
  // JSBSim units; model/buoyant_forces.cpp loads and steps them.
  struct GasCell {
    double molar_mass_slug_mol = 0.0019186;  // M: hydrogen, helium or air (a ballonet: air)
    double cv = 2.5;                         // heat capacity at constant volume over R
    Eigen::Vector3d location_in = Eigen::Vector3d::Zero();  // structural frame
    double x_radius_ft = 0.0, y_radius_ft = 0.0, z_radius_ft = 0.0;
    double x_width_ft = 0.0, y_width_ft = 0.0, z_width_ft = 0.0;
    double max_volume_ft3 = 0.0, max_overpressure_psf = 0.0, valve_coefficient_ft4_s_slug = 0.0;
    Eigen::Vector3d inertia_per_slug_ft2 = Eigen::Vector3d::Zero();  // own Ixx, Iyy, Izz per slug of gas
    std::vector<Function> heat;  // <heat><function>s: heat flow, lbs ft / s
    bool has_blower = false;     // a ballonet's <blower_input><function>: ft^3/s of air
    Function blower;
    // The state, published and writable (buoyant_forces/gas-cell[i]/... and
    // .../ballonet[j]/...); buoyancy_lbs: a gas cell only.
    PropertyIndex temp_r = kNoProperty, pressure_psf = kNoProperty, volume_ft3 = kNoProperty;
    PropertyIndex contents_mol = kNoProperty, valve_open = kNoProperty, buoyancy_lbs = kNoProperty;
    int slot = 0;  // of ModelImpl::gas (the step-to-step state not in properties)
    std::vector<GasCell> ballonets;
  };
  std::vector<GasCell> gas_cells;
  int gas_slots = 0;  // gas cells and ballonets
  PropertyIndex buoyancy_force_lbs[3] = {kNoProperty, kNoProperty, kNoProperty};     // forces/fb{x,y,z}-buoyancy-lbs
  PropertyIndex buoyancy_moment_lbsft[3] = {kNoProperty, kNoProperty, kNoProperty};  // moments/{l,m,n}-buoyancy-lbsft

  // <output> directives of the aircraft file (written by an fdm::OutputRun, not by the model)
  std::vector<OutputDirective> outputs;

  std::unique_ptr<Systems> systems;
  std::unique_ptr<Propulsion> propulsion;
  bool has_propulsion = false;  // a <propulsion> element was loaded

  // indices of frequently used inputs/outputs
  PropertyIndex simulation_do_simple_trim = kNoProperty;
  PropertyIndex simulation_reset = kNoProperty;
  PropertyIndex simulation_terminate = kNoProperty;
  // simulation/gravity-model (0: spherical, 1: WGS-84 with J2; JSBSim's FGAccelerations) and
  // simulation/gravitational-torque (non-zero: the gravity-gradient torque is applied)
  PropertyIndex simulation_gravity_model = kNoProperty, simulation_gravitational_torque = kNoProperty;
  // simulation/integrator/{rate/rotational, rate/translational, position/rotational,
  // position/translational}: JSBSim's integrator numbers (Model::set_property applies them)
  PropertyIndex simulation_integrator[4] = {kNoProperty, kNoProperty, kNoProperty, kNoProperty};
  PropertyIndex forces_hold_down = kNoProperty;  // forces/hold-down: non-zero holds the body to the Earth
  PropertyIndex propulsion_set_running = kNoProperty;
  PropertyIndex alpha_max_rad = kNoProperty, alpha_min_rad = kNoProperty;
  PropertyIndex stall_hyst_norm = kNoProperty;
  // The aircraft's files name one of JSBSim's atmosphere/ inputs (model/atmosphere_inputs.hpp):
  // a system may write it, so the model looks at them every step.
  bool files_name_atmosphere_inputs = false;

  Definition();
  ~Definition();
};

}  // namespace fdm::internal

namespace fdm {
struct AircraftDefinition::Impl : internal::Definition {};
}  // namespace fdm
