// Private to libfdm: the compiled, immutable content of an aircraft definition.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fdm/model.hpp"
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
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();  // structural frame
  Eigen::Matrix3d inertia_slug_ft2 = Eigen::Matrix3d::Zero();  // own inertia (body axes)
  // Shape for the own inertia, recomputed when the weight changes (0: none).
  enum class Shape { None, Tube, Cylinder, Sphere, Ball } shape = Shape::None;
  double radius_ft = 0.0, length_ft = 0.0;
};

struct Contact {
  std::string name;
  bool bogey = true;  // BOGEY (wheel) or STRUCTURE
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
  double static_friction = 0.8, dynamic_friction = 0.5, rolling_friction = 0.02;
  double spring_lbs_ft = 0.0, damping_lbs_ft_s = 0.0, damping_rebound_lbs_ft_s = 0.0;
  double max_steer_rad = 0.0;
  int brake_group = 0;  // 0 none, 1 left, 2 right, 3 center, 4 nose, 5 tail
  bool retractable = false;
  PropertyIndex wow = kNoProperty, compression_ft = kNoProperty;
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

  // external forces (<external_reactions><force>): magnitude function, location, direction
  struct ExternalForce {
    std::string name;
    PropertyIndex magnitude_lbs = kNoProperty;
    Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction_body = Eigen::Vector3d::UnitX();
  };
  std::vector<ExternalForce> external_forces;

  std::unique_ptr<Systems> systems;
  std::unique_ptr<Propulsion> propulsion;
  bool has_propulsion = false;  // a <propulsion> element was loaded

  // indices of frequently used inputs/outputs
  PropertyIndex simulation_do_simple_trim = kNoProperty;
  PropertyIndex simulation_reset = kNoProperty;
  PropertyIndex simulation_terminate = kNoProperty;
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
