// Private to libfdm: the mutable state of one Model instance.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "fdm/atmosphere.hpp"
#include "fdm/disturbances.hpp"
#include "fdm/earth.hpp"
#include "fdm/model.hpp"
#include "fdm/wind.hpp"
#include "model/atmosphere_inputs.hpp"
#include "model/ic_properties.hpp"
#include "model/definition_impl.hpp"
#include "model/fast_atan2.hpp"
#include "model/reactions.hpp"
#include "model/step_context.hpp"

namespace fdm::internal {

// The integrated rigid-body state, ECI frame, SI.
struct RigidState {
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_eci_m_s = Eigen::Vector3d::Zero();  // inertial velocity
  Eigen::Quaterniond q_eci_from_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();  // relative to ECI, body axes
};

// Time derivatives of a RigidState.
struct RigidDerivative {
  Eigen::Vector3d r_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_dot = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  // (w, x, y, z)
  Eigen::Vector3d omega_dot = Eigen::Vector3d::Zero();
};

// A symmetric 3x3 tensor as its six distinct elements, in the order xx, xy, xz, yy, yz, zz.
using SymmetricTensor = std::array<double, 6>;
enum SymmetricElement : int { kXX = 0, kXY = 1, kXZ = 2, kYY = 3, kYZ = 4, kZZ = 5 };

// The full matrix of a symmetric tensor.
inline Eigen::Matrix3d matrix_of(const SymmetricTensor& j) {
  Eigen::Matrix3d m;
  m << j[kXX], j[kXY], j[kXZ], j[kXY], j[kYY], j[kYZ], j[kXZ], j[kYZ], j[kZZ];
  return m;
}

// Mass properties at the current instant (SI; CG also in structural inches). The inertia about
// the CG (body axes) and its inverse as symmetric tensors; inertia_matrix() and
// inverse_inertia_matrix() give the full matrices.
struct MassProperties {
  double mass_kg = 1.0;
  Eigen::Vector3d cg_in = Eigen::Vector3d::Zero();
  SymmetricTensor inertia_sym_kg_m2{1.0, 0.0, 0.0, 1.0, 0.0, 1.0};
  SymmetricTensor inertia_inv_sym{1.0, 0.0, 0.0, 1.0, 0.0, 1.0};  // 1/(kg m^2)
  Eigen::Matrix3d inertia_matrix_kg_m2() const { return matrix_of(inertia_sym_kg_m2); }
  Eigen::Matrix3d inverse_inertia_matrix() const { return matrix_of(inertia_inv_sym); }
};

// The part of the mass properties that changes only when a point mass's weight is written
// (update_mass() adds the tanks to it): weight, moment and inertia of the empty aircraft and the
// point masses about the empty CG. And what the last update was made of (point-mass and tank
// weights), so that an update with the same inputs keeps its result.
struct MassCache {
  bool valid = false;
  std::vector<double> point_weights_lbs;  // the weights it was made with
  std::vector<double> point_locations_in;  // and the locations (x, y, z of each point mass)
  double static_weight_lbs = 0.0;
  Eigen::Vector3d static_moment_lbs_in = Eigen::Vector3d::Zero();  // about the empty CG
  SymmetricTensor static_inertia_slug_ft2{};                      // about the empty CG, body axes
  bool have_result = false;
  std::vector<double> tank_weights_lbs;  // each tank's weight in the last update
  std::array<double, 12> published{};  // the inertia/* values of the last update, CoreProperty order
};

// External (non-gravitational) loads in body axes about the CG, SI.
struct Loads {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();
};

// An owning pointer that copies what it points to, so that ModelImpl keeps its implicit
// (member-wise) copy constructor: a copied model gets its own copy of the pointee.
template <class T>
class DeepCopyPtr {
 public:
  DeepCopyPtr() = default;
  DeepCopyPtr(const DeepCopyPtr& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
  DeepCopyPtr& operator=(const DeepCopyPtr& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
    return *this;
  }
  DeepCopyPtr(DeepCopyPtr&&) noexcept = default;
  DeepCopyPtr& operator=(DeepCopyPtr&&) noexcept = default;
  DeepCopyPtr& operator=(std::unique_ptr<T> p) noexcept {
    p_ = std::move(p);
    return *this;
  }
  ~DeepCopyPtr() = default;
  T* get() const { return p_.get(); }
  T& operator*() const { return *p_; }
  T* operator->() const { return p_.get(); }
  explicit operator bool() const { return p_ != nullptr; }

 private:
  std::unique_ptr<T> p_;
};

// Outputs a Model computes only when something reads them (ModelOptions::outputs_on_demand),
// in groups that share their intermediate results. Bits of ModelImpl::stale_outputs.
enum OutputGroup : std::uint32_t {
  kOutputsAttitude = 1u << 0,       // Euler angles and their rates
  kOutputsPosition = 1u << 1,       // latitude, longitude, ECEF position, radius, distance
  kOutputsFlightPath = 1u << 2,     // flight-path angle, ground track
  kOutputsAccelerations = 1u << 3,  // body accelerations, alpha/beta rates, gravity
  kOutputsPilot = 1u << 4,          // angular accelerations, pilot accelerations, load factor
  kOutputsAirspeeds = 1u << 5,      // calibrated and equivalent airspeed, total temperature
  kOutputsAtmosphere = 1u << 6,     // sea-level values, ratios, density/pressure altitude, Re
  kOutputsAirExtras = 1u << 7,      // unit conversions and duplicates: ft/s, knots, degrees, wind
  kOutputsCoreExtras = 1u << 8,     // dt, frame, altitudes in ft, p/q/r, Mach, qbar * S, CL^2
  kOutputsAll = (1u << 9) - 1u,
};

// @return the output group of property `index`, 0 for a property the step always writes (or
// one it does not write).
std::uint32_t output_group(PropertyIndex index);

// What the last publication computed that the deferred output groups reuse.
struct PublishedIntermediates {
  GeodeticSolution geodetic;  // height and sin/cos of the latitude (angles when published)
  AtmosphereState atmosphere;
  Eigen::Vector3d v_air_body_m_s = Eigen::Vector3d::Zero();
  double uw2 = 0.0;           // u^2 + w^2 of the air velocity
  double impact_pressure_pa = 0.0;
  bool have_derivative = false;
  Eigen::Vector3d omega_dot_rad_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d turbulence_rates_body_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d steady_wind_ned_m_s = Eigen::Vector3d::Zero();  // atmosphere/wind-*-fps (the total less the disturbances)
};

// The mutable state of one Model. Copyable member-wise (Model's copy constructor copies it);
// the definition is shared, an own catalog (add_property) is copied.
struct ModelImpl {
  std::shared_ptr<const AircraftDefinition> definition;
  const Definition* def = nullptr;
  ModelOptions options;
  Atmosphere atmosphere;
  WindModel wind;
  // JSBSim's gusts and turbulence (atmosphere/cosine-gust/*, atmosphere/turb-*), stepped and
  // added to the wind only while disturbances_on.
  AtmosphericDisturbances disturbances;
  bool disturbances_on = false;
  AtmosphereInputIndices atmosphere_inputs;
  std::vector<double> polled_inputs;  // the inputs' values poll_atmosphere_inputs() last saw
  bool gust_started_by_system = false;  // in this step, by poll_atmosphere_inputs()
  Rng rng;

  RigidState x;
  double time_s = 0.0;
  long frame = 0;
  double terrain_elevation_m = 0.0;
  bool diverged = false;
  // A force at the CG set through Model::set_applied_force_body_n() (a launcher), body axes, lbf.
  bool has_applied_force = false;
  Eigen::Vector3d applied_force_lbf = Eigen::Vector3d::Zero();

  MassProperties mass;
  MassCache mass_cache;
  GroundState ground;                // contacts' state between steps (ground_reactions.cpp)
  std::vector<GasCellState> gas;     // per Definition::GasCell::slot (buoyant_forces.cpp)
  std::vector<std::pair<double, Eigen::Vector3d>> gas_points;  // update_mass()'s scratch: weight, location
  std::vector<double> ground_scratch;  // the friction solve's matrix (no allocation once sized)
  Loads loads, previous_loads;
  // The ground's friction within `loads` (resolve_friction()), when have_constraint_loads:
  // integrated as constant over the step.
  Loads constraint_loads;
  bool have_constraint_loads = false;
  bool held_down = false;  // forces/hold-down was set in the last evaluation
  Eigen::Vector3d previous_force_eci_n = Eigen::Vector3d::Zero();  // previous_loads.force_n in ECI
  bool have_previous_loads = false;
  // A moment that oscillates at the step rate with a growing amplitude (a damping derivative
  // too stiff for RK4 with the moment extrapolated over the step, such as a paraglider's yaw
  // damping against its 1.5 slug ft^2 of Izz): per body axis, the moment's change over the last
  // step, how many steps in a row it has changed sign, and its size when that run began.
  // Once detected (integration.cpp), the run goes on with JSBSim's own integrators
  // (stiff_fallback) until the next initial conditions.
  Eigen::Vector3d stiff_last_dM = Eigen::Vector3d::Zero();
  std::array<int, 3> stiff_alternations{};
  Eigen::Vector3d stiff_run_start = Eigen::Vector3d::Zero();
  bool stiff_fallback = false;
  // Derivative history for the multistep integrators, newest first.
  std::array<RigidDerivative, 3> history{};
  int history_count = 0;
  RigidDerivative last_derivative;

  Eigen::Vector3d start_ecef_m = Eigen::Vector3d::Zero();
  ModelState state;
  DeepCopyPtr<PropertyCatalog> own_catalog;  // set once add_property() was called
  InitialConditions last_ic;
  bool have_ic = false;
  ModelState ic_state;  // the state right after the last set_initial_conditions (trim starts there)
  IcPropertyIndices ic_properties;  // JSBSim's ic/ properties (model/ic_properties.hpp)
  bool ic_dirty = false;  // an ic/ property was written since ic_state was made from last_ic

  // Derived quantities publish_outputs() computes and later stages of the step reuse instead of
  // recomputing them (each with the value it belongs to, so a value written in between by a user
  // or script is still honoured).
  Eigen::Matrix3d R_ned_from_body = Eigen::Matrix3d::Identity();  // of the last publication (state.q_ned_from_body is made from it)
  double trig_alpha_rad = 0.0, cos_alpha = 1.0, sin_alpha = 0.0;  // of the published aero/alpha-rad
  double trig_beta_rad = 0.0, cos_beta = 1.0, sin_beta = 0.0;     // of the published aero/beta-rad
  Eigen::Vector3d psiw_wind_ned_m_s = Eigen::Vector3d::Zero();    // the wind atmosphere/psiw-rad is of
  double psiw_rad = 0.0;
  PublishedIntermediates published;
  std::uint32_t stale_outputs = 0;              // groups not yet computed for the current state
  std::uint32_t every_step_outputs = kOutputsAll;  // groups computed in every step

  // Frequently used property indices.
  PropertyIndex pitch_trim_cmd = kNoProperty, roll_trim_cmd = kNoProperty, yaw_trim_cmd = kNoProperty;
  PropertyIndex elevator_cmd = kNoProperty, aileron_cmd = kNoProperty, rudder_cmd = kNoProperty;
  std::vector<PropertyIndex> throttle_cmd;

  // Gravitational acceleration in ECI at r (J2 or spherical), at Earth rotation angle.
  Eigen::Vector3d gravitation_eci(const Eigen::Vector3d& r_eci, double t) const;
  // True when the gravitation is WGS-84's J2 model (the options and the planet say so), decided
  // once when the model is made: gravitation_eci() is then fdm::gravitation_ecef() inline.
  bool gravitation_wgs84_j2 = false;
  // The value of simulation/gravity-model options.gravity was last set from (Model::step()
  // follows a write of it: set_gravity_model()).
  double gravity_model_value = 1.0;
  void set_gravity_model(double value);
  // The same at x.r_eci_m, kept for the position it was evaluated at.
  Eigen::Vector3d gravitation_at_state() const {
    if (!have_gravitation || x.r_eci_m != gravitation_at_m) update_gravitation_at_state();
    return gravitation_m_s2;
  }
  void update_gravitation_at_state() const;
  mutable Eigen::Vector3d gravitation_at_m = Eigen::Vector3d::Zero(), gravitation_m_s2 = Eigen::Vector3d::Zero();
  mutable bool have_gravitation = false;
  // x.q_eci_from_body as a rotation matrix (made again only when the quaternion changed).
  const Eigen::Matrix3d& R_eci_from_body() const {
    if (!have_R_eci_from_body || x.q_eci_from_body.coeffs() != R_eci_from_body_q.coeffs()) update_R_eci_from_body();
    return R_eci_from_body_m;
  }
  void update_R_eci_from_body() const;
  mutable Eigen::Matrix3d R_eci_from_body_m = Eigen::Matrix3d::Identity();
  mutable Eigen::Quaterniond R_eci_from_body_q = Eigen::Quaterniond::Identity();
  mutable bool have_R_eci_from_body = false;
  double earth_rate() const { return options.earth_rotation ? def->planet.rotation_rate_rad_s : 0.0; }
  Eigen::Matrix3d R_ecef_from_eci_at(double t) const;
  // Sine and cosine of the Earth's rotation angle earth_rate() * t (ECEF is ECI turned by it
  // about z). From one call to the next (a step) the angle moves by well under 1e-3 rad: the
  // last sine and cosine are turned on by that small angle (its sine and cosine from their
  // series, exact to rounding), and every kEarthTrigRefresh calls, or after a larger move,
  // computed afresh, so that rounding cannot build up beyond about 1e-13 rad.
  // (The common case inline: turned on by a small angle; the rest out of line.)
  void earth_angle_sin_cos(double t, double& s, double& c) const {
    const double angle = earth_rate() * t;
    const double d = angle - earth_trig_angle_rad;
    if (earth_trig_age < kEarthTrigRefresh && std::fabs(d) < 1e-3) {
      // sin d and cos d to within 1e-17 (|d| < 1e-3: the next terms are d^5/120 and d^6/720),
      // below the rounding of the results; d = 0 gives the last values back exactly
      const double d2 = d * d;
      const double sd = d * (1.0 - d2 * (1.0 / 6.0));
      const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));
      s = earth_trig_sin * cd + earth_trig_cos * sd;
      c = earth_trig_cos * cd - earth_trig_sin * sd;
      earth_trig_age += d != 0.0;
      earth_trig_angle_rad = angle;
      earth_trig_sin = s;
      earth_trig_cos = c;
    } else {
      earth_angle_sin_cos_refresh(angle, s, c);
    }
  }
  void earth_angle_sin_cos_refresh(double angle, double& s, double& c) const;
  static constexpr int kEarthTrigRefresh = 1024;
  mutable double earth_trig_angle_rad = 0.0, earth_trig_sin = 0.0, earth_trig_cos = 1.0;
  mutable int earth_trig_age = kEarthTrigRefresh;  // calls since the last full computation
  // The atmosphere at sea level, recomputed only when the atmosphere's options change.
  const AtmosphereState& sea_level_atmosphere();
  AtmosphereState sea_level;
  AtmosphereOptions sea_level_key;
  bool have_sea_level = false;

  // Publication caches (session 5).
  AtmosphereTrack atmosphere_track;  // reference of the standard pressure's series (at_geometric)
  bool have_geodetic = false;        // published.geodetic holds a solution the next one starts from
  Atan2Track alpha_track, beta_track;  // references of the published alpha and beta (tracked_atan2)

  // Forgets what the incremental computations carry from one step to the next (the Earth
  // angle's sine and cosine, the pressure series, the geodetic start, alpha/beta), so that a
  // state set from outside gives the same bits whatever was flown before.
  void restart_tracking() {
    earth_trig_age = kEarthTrigRefresh;
    atmosphere_track = AtmosphereTrack{};
    have_geodetic = false;
    alpha_track = Atan2Track{};
    beta_track = Atan2Track{};
  }
};

// Runs the per-step model pipeline up to the loads (systems, propulsion, mass, aero, ground):
// fills impl.loads and impl.mass from the current state and values.
void compute_loads(ModelImpl& impl, double* values, StepContext& ctx);
// Recomputes every published output (geodetic position, air data, ...) from impl.x and writes
// them into values and impl.state. `derivative` (null or &impl.last_derivative) gives the
// accelerations for accelerations/* and alpha-dot (zero when null).
void publish_outputs(ModelImpl& impl, double* values, const RigidDerivative* derivative);
// The same for a step: the output groups of impl.every_step_outputs and those always written;
// the others are marked stale (impl.stale_outputs) for publish_output_groups().
void publish_step_outputs(ModelImpl& impl, double* values, const RigidDerivative* derivative);
// Computes the stale groups among `groups` from the last publication's state.
void publish_output_groups(ModelImpl& impl, double* values, std::uint32_t groups);
// Derivative of the rigid-body state with the given loads at time t.
RigidDerivative rigid_derivative(const ModelImpl& impl, const RigidState& s, double t, const Loads& loads);
// Structural (x aft, y right, z up, inches) difference to body axes (x fwd, y right, z down, ft).
inline Eigen::Vector3d structural_to_body_ft(const Eigen::Vector3d& d_in) {
  return Eigen::Vector3d(-d_in.x(), d_in.y(), -d_in.z()) * (1.0 / 12.0);
}
// Mass properties from the definition and current values (point masses, tanks).
void update_mass(ModelImpl& impl, double* values);
// One step of the rigid-body state (integration.cpp); @return false when the new state is not
// finite.
bool integrate(ModelImpl& impl);

}  // namespace fdm::internal

namespace fdm {
struct Model::Impl : internal::ModelImpl {};
}  // namespace fdm
