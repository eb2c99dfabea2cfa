// The Model: the per-step pipeline (loads, integration, mass, outputs) and its public API. The
// rigid-body integration is integration.cpp, the mass properties mass_update.cpp, the published
// outputs publish.cpp.
#include "fdm/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "kernels/kernels.hpp"
#include "log_impl.hpp"
#include "model/fast_atan2.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "systems/systems.hpp"

namespace fdm {

namespace u = units;
using internal::Definition;
using internal::Loads;
using internal::ModelImpl;
using internal::RigidDerivative;
using internal::RigidState;

const char* to_string(Integrator i) {
  switch (i) {
    case Integrator::None: return "None";
    case Integrator::RectangularEuler: return "RectangularEuler";
    case Integrator::Trapezoidal: return "Trapezoidal";
    case Integrator::AdamsBashforth2: return "AdamsBashforth2";
    case Integrator::AdamsBashforth3: return "AdamsBashforth3";
    case Integrator::AdamsBashforth4: return "AdamsBashforth4";
    case Integrator::RungeKutta4: return "RungeKutta4";
  }
  return "unknown";
}

const char* to_string(GravityModel g) {
  return g == GravityModel::Wgs84J2 ? "Wgs84J2" : "Spherical";
}

const char* to_string(TrimMode m) {
  switch (m) {
    case TrimMode::Longitudinal: return "Longitudinal";
    case TrimMode::Full: return "Full";
    case TrimMode::CoordinatedTurn: return "CoordinatedTurn";
    case TrimMode::Ground: return "Ground";
  }
  return "unknown";
}

std::string ModelOptions::validate() const {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return "dt_s must be a positive number of seconds";
  if (dt_s > 1.0) return "dt_s must not exceed 1 s";
  const Integrator all[] = {integrators.rotational_rate, integrators.translational_rate,
                            integrators.rotational_position, integrators.translational_position};
  const int rk4 = static_cast<int>(std::count(std::begin(all), std::end(all), Integrator::RungeKutta4));
  if (rk4 != 0 && rk4 != 4) {
    return "RungeKutta4 integrates the coupled rigid-body state: choose it for all four state groups or none";
  }
  return {};
}

namespace internal {


Eigen::Matrix3d ModelImpl::R_ecef_from_eci_at(double t) const {
  return fdm::R_ecef_from_eci(earth_rate() * t);
}

// The out-of-line part of earth_angle_sin_cos(): sine and cosine afresh (every kEarthTrigRefresh
// calls, or after a move of 1e-3 rad or more).
void ModelImpl::earth_angle_sin_cos_refresh(double angle, double& s, double& c) const {
  s = std::sin(angle);
  c = std::cos(angle);
  earth_trig_age = 0;
  earth_trig_angle_rad = angle;
  earth_trig_sin = s;
  earth_trig_cos = c;
}

Eigen::Vector3d ModelImpl::gravitation_eci(const Eigen::Vector3d& r_eci, double /*t*/) const {
  // Both gravitation models (spherical and J2) are symmetric about the Earth's spin axis, which
  // is also the axis of the ECI <-> ECEF rotation: rotating the position into ECEF, evaluating
  // and rotating back gives the same vector (up to rounding) as evaluating the ECEF formula on
  // the ECI position directly, without the rotation angle's sin/cos and two matrix products.
  // The planet's GM, J2 and radius (<planet>; WGS-84 unless the aircraft file says otherwise).
  if (gravitation_wgs84_j2) return gravitation_ecef(r_eci, GravitationModel::J2);
  return planet_gravitation(def->planet, r_eci, options.gravity == GravityModel::Wgs84J2);
}

void ModelImpl::set_gravity_model(double value) {
  // JSBSim's FGAccelerations: 0 the spherical gravitation GM / r^2, else WGS-84's with J2
  gravity_model_value = value;
  options.gravity = value == 0.0 ? GravityModel::Spherical : GravityModel::Wgs84J2;
  gravitation_wgs84_j2 = options.gravity == GravityModel::Wgs84J2 && def->planet.wgs84_gravitation();
  have_gravitation = false;
}

void ModelImpl::update_gravitation_at_state() const {
  // Asked twice for the same position: by the publication after a step and by the first
  // integration stage of the next step.
  gravitation_m_s2 = gravitation_eci(x.r_eci_m, time_s);
  gravitation_at_m = x.r_eci_m;
  have_gravitation = true;
}

void ModelImpl::update_R_eci_from_body() const {
  R_eci_from_body_m = x.q_eci_from_body.toRotationMatrix();
  R_eci_from_body_q = x.q_eci_from_body;
  have_R_eci_from_body = true;
}

const AtmosphereState& ModelImpl::sea_level_atmosphere() {
  const AtmosphereOptions& o = atmosphere.options();
  if (!have_sea_level || o.delta_temperature_k != sea_level_key.delta_temperature_k ||
      o.sea_level_pressure_pa != sea_level_key.sea_level_pressure_pa ||
      o.sea_level_graded_delta_temperature_k != sea_level_key.sea_level_graded_delta_temperature_k ||
      o.pressure_follows_temperature != sea_level_key.pressure_follows_temperature) {
    sea_level = atmosphere.at_geometric(0.0);
    sea_level_key = o;
    have_sea_level = true;
  }
  return sea_level;
}

namespace {

// An impact: the ground pushes on the contacts with more than kImpactLoadFactor times the
// weight (a contact driven deep into the ground, e.g. an aircraft started below the runway).
// The step then does not resolve the contact's spring and damping, and what the run does
// depends on how the integrator treats it; libfdm then flies on with JSBSim's integrators
// (Euler rates and attitude, Adams-Bashforth 2 and 3: ModelImpl::stiff_fallback, as for a
// stiff damping in flight) until the next initial conditions. Landings and take-offs stay far
// below it (1-3 times the weight).
constexpr double kImpactLoadFactor = 10.0;

[[gnu::noinline]] void watch_ground_impact(ModelImpl& m, const Eigen::Vector3d& f_gear_lbf) {
  const double weight_lbf = m.mass.mass_kg * 9.80665 / u::kLbfToN;
  const double limit_lbf = kImpactLoadFactor * weight_lbf;
  if (!(f_gear_lbf.squaredNorm() > limit_lbf * limit_lbf)) return;
  m.stiff_fallback = true;
  log(LogLevel::Info, "ground impact at t = " + std::to_string(m.time_s) + " s (contact force " +
                          std::to_string(f_gear_lbf.norm() / weight_lbf) +
                          " times the weight): flying on with JSBSim's integrators (Euler rates and attitude, "
                          "Adams-Bashforth 2 and 3)");
}

// Ground contact loads (body axes, lbf and lbf*ft about the CG) on flat terrain into f_lbf and
// mom_lbsft (zero on entry); @return true when friction constraints wait for
// resolve_friction() (ground_reactions.cpp).
[[gnu::always_inline]] inline bool ground_loads(ModelImpl& m, double* v, const StepContext& ctx, Eigen::Vector3d& f_lbf,
                                                Eigen::Vector3d& mom_lbsft) {
  const Definition& d = *m.def;
  if (d.contacts.empty()) {
    v[index(CoreProperty::GearWowAny)] = 0.0;
    return false;
  }
  // Airborne with room to spare: every contact point is within contact_reach_in of the empty CG
  // and the CG is |cg - empty CG| from it, so none is lower than that sum below the CG. Unless a
  // contact touched or a wheel spins down since (m.ground.active), nothing is left to update.
  const double h_cg_ft = m.state.altitude_agl_m * (1.0 / u::kFtToM);
  if (!m.ground.active && h_cg_ft * 12.0 > d.contact_reach_in + (m.mass.cg_in - d.empty_cg_in).norm()) {
    v[index(CoreProperty::GearWowAny)] = 0.0;
    return false;
  }
  return contact_loads(m, v, ctx.dt_s, ctx.trimming, f_lbf, mom_lbsft);
}

}  // namespace

// simulation/gravitational-torque (JSBSim's FGAccelerations, after Harris and Lyle, NASA
// SP-8024): the gravity-gradient torque 3 (GM / r^3) u x (J u), u the unit vector from the
// Earth's centre to the vehicle in body axes, J the inertia about the CG; added to the loads
// integrated, not to the published moments/*-total-lbsft (as JSBSim).
[[gnu::noinline, gnu::cold]] void add_gravity_gradient_torque(ModelImpl& m) {
  const double r = m.x.r_eci_m.norm();
  if (!(r > 0.0)) return;
  const Eigen::Vector3d u_body = m.R_eci_from_body().transpose() * (m.x.r_eci_m / r);
  const Eigen::Vector3d ju = matrix_of(m.mass.inertia_sym_kg_m2) * u_body;
  m.loads.moment_nm += (3.0 * m.def->planet.gm_m3_s2 / (r * r * r)) * u_body.cross(ju);
}

void compute_loads(ModelImpl& m, double* v, StepContext& ctx) {
  using CP = CoreProperty;
  const Definition& d = *m.def;
  if (d.ground.any_steerable) default_steering(d, v);
  d.systems->run(ctx);
  Eigen::Vector3d f_prop = Eigen::Vector3d::Zero(), m_prop = Eigen::Vector3d::Zero();
  if (d.has_propulsion) d.propulsion->run(ctx, f_prop, m_prop);
  update_mass(m, v);

  // Aerodynamics, JSBSim units.
  // pre_functions, then aero_terms summed per axis (d.aero_batch holds both, in that order).
  double axis[11] = {0.0};
  d.aero_batch.evaluate(v, ctx.rng, axis);
  // sin/cos of alpha and beta as publish_outputs() found them, unless the properties were written
  // since (then from the written values).
  const double a = v[index(CP::AeroAlphaRad)], b = v[index(CP::AeroBetaRad)];
  const bool same_a = a == m.trig_alpha_rad, same_b = b == m.trig_beta_rad;
  const double ca = same_a ? m.cos_alpha : std::cos(a), sa = same_a ? m.sin_alpha : std::sin(a);
  const double cb = same_b ? m.cos_beta : std::cos(b), sb = same_b ? m.sin_beta : std::sin(b);
  const auto ax = [&axis](AeroAxis e) { return axis[static_cast<int>(e)]; };
  // The wind-axis force (drag, side force and lift) into body axes: T_b_w f_wind, with
  // T_b_w = [ca cb, -ca sb, -sa; sb, cb, 0; sa cb, -sa sb, ca].
  const double fwx = -ax(AeroAxis::Drag), fwy = ax(AeroAxis::Side), fwz = -ax(AeroAxis::Lift);
  const double cacb = ca * cb, casb = ca * sb, sacb = sa * cb, sasb = sa * sb;
  const double fax = cacb * fwx - casb * fwy - sa * fwz + (ax(AeroAxis::X) - ax(AeroAxis::Axial));
  const double fay = sb * fwx + cb * fwy + ax(AeroAxis::Y);
  const double faz = sacb * fwx - sasb * fwy + ca * fwz + (ax(AeroAxis::Z) - ax(AeroAxis::Normal));
  double mx = ax(AeroAxis::Roll), my = ax(AeroAxis::Pitch), mz = ax(AeroAxis::Yaw);
  if (d.moment_frame == MomentFrame::Stability) {
    const double sx = ca * mx - sa * mz, sz = sa * mx + ca * mz;
    mx = sx;
    mz = sz;
  } else if (d.moment_frame == MomentFrame::Wind) {
    const double wx = cacb * mx - casb * my - sa * mz, wy = sb * mx + cb * my, wz = sacb * mx - sasb * my + ca * mz;
    mx = wx;
    my = wy;
    mz = wz;
  }
  // the moment about the CG: plus r_arp x f_aero, r_arp the reference point's offset (body ft)
  const Eigen::Vector3d& cg_in = m.mass.cg_in;
  const double rx = (cg_in.x() - d.aero_rp_in.x()) * (1.0 / 12.0), ry = (d.aero_rp_in.y() - cg_in.y()) * (1.0 / 12.0),
               rz = (cg_in.z() - d.aero_rp_in.z()) * (1.0 / 12.0);
  const double max_ = mx + (ry * faz - rz * fay), may = my + (rz * fax - rx * faz), maz = mz + (rx * fay - ry * fax);

  Eigen::Vector3d f_gear = Eigen::Vector3d::Zero(), m_gear = Eigen::Vector3d::Zero();
  const bool friction = ground_loads(m, v, ctx, f_gear, m_gear);
  if (!m.stiff_fallback && ctx.dt_s > 0.0 && !ctx.trimming && !d.contacts.empty()) [[unlikely]] {
    watch_ground_impact(m, f_gear);
  }

  Eigen::Vector3d f_total = Eigen::Vector3d(fax, fay, faz) + f_prop + f_gear;
  Eigen::Vector3d m_total = Eigen::Vector3d(max_, may, maz) + m_prop + m_gear;
  if (m.has_applied_force) f_total += m.applied_force_lbf;
  if (!d.external_forces.empty()) {
    Eigen::Vector3d f_ext = Eigen::Vector3d::Zero(), m_ext = Eigen::Vector3d::Zero();
    external_loads(m, v, f_ext, m_ext);
    f_total += f_ext;
    m_total += m_ext;
  }
  if (!d.gas_cells.empty()) {
    Eigen::Vector3d f_gas = Eigen::Vector3d::Zero(), m_gas = Eigen::Vector3d::Zero();
    buoyant_loads(m, v, ctx.dt_s, !ctx.trimming, f_gas, m_gas);
    f_total += f_gas;
    m_total += m_gas;
  }
  const bool held = v[d.forces_hold_down] != 0.0;
  if (held != m.held_down) {
    m.held_down = held;
    m.have_previous_loads = false;  // no trend across the switch (the held loads are no trend)
  }
  m.have_constraint_loads = friction && !held;
  if (friction && !held) {
    // the friction that stops the contact points' sliding, given every other load
    Eigen::Vector3d f_friction, m_friction;
    resolve_friction(m, ctx.dt_s, f_total, m_total, f_friction, m_friction);
    f_gear += f_friction;
    m_gear += m_friction;
    f_total += f_friction;
    m_total += m_friction;
    m.constraint_loads.force_n = f_friction * u::kLbfToN;
    m.constraint_loads.moment_nm = m_friction * u::kFtLbfToNm;
  }
  m.loads.force_n = f_total * u::kLbfToN;
  m.loads.moment_nm = m_total * u::kFtLbfToNm;
  if (v[d.simulation_gravitational_torque] != 0.0) [[unlikely]] add_gravity_gradient_torque(m);
  // forces/hold-down: the loads that keep the body still relative to the Earth replace them (the
  // published forces and moments stay the aircraft's own, as JSBSim's)
  if (held) hold_down_loads(m);

  auto set3 = [v](CP p, double x, double y, double z) {
    v[index(p)] = x;
    v[index(p) + 1] = y;
    v[index(p) + 2] = z;
  };
  set3(CP::ForcesFbxAeroLbs, fax, fay, faz);
  set3(CP::ForcesFwxAeroLbs, fwx, fwy, fwz);
  set3(CP::ForcesFbxPropLbs, f_prop.x(), f_prop.y(), f_prop.z());
  set3(CP::ForcesFbxGearLbs, f_gear.x(), f_gear.y(), f_gear.z());
  set3(CP::ForcesFbxTotalLbs, f_total.x(), f_total.y(), f_total.z());
  set3(CP::MomentsLAeroLbsft, max_, may, maz);
  set3(CP::MomentsLPropLbsft, m_prop.x(), m_prop.y(), m_prop.z());
  set3(CP::MomentsLGearLbsft, m_gear.x(), m_gear.y(), m_gear.z());
  set3(CP::MomentsLTotalLbsft, m_total.x(), m_total.y(), m_total.z());
  const double weight = v[index(CP::InertiaWeightLbs)];
  v[index(CP::ForcesLoadFactor)] = weight > 0 ? -f_total.z() / weight : 0.0;
  v[index(CP::ForcesLodNorm)] = std::abs(fwx) > 1e-9 ? -fwz / -fwx : 0.0;
}

void settle_outputs(ModelImpl& m, double* v);  // initial_conditions.cpp (JSBSim's RunIC)

}  // namespace internal

// ---------------------------------------------------------------------------------------------

Model::Model(std::shared_ptr<const AircraftDefinition> definition, const ModelOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!definition) throw Error("Model: the aircraft definition is null");
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("Model options: " + problem);
  impl_->definition = std::move(definition);
  impl_->def = &impl_->definition->impl();
  impl_->options = options;
  impl_->rng.state = options.seed * 0x2545F4914F6CDD1Dull + 1;
  impl_->wind.reset(options.seed ^ 0x5DEECE66Dull);
  impl_->disturbances.reseed(options.seed ^ 0x2B992DDFA23249D6ull);
  const PropertyCatalog& c = impl_->def->catalog;
  values_ = c.make_values();
  impl_->atmosphere_inputs.find_in(c);
  impl_->ic_properties.find_in(c);
  impl_->pitch_trim_cmd = c.find("fcs/pitch-trim-cmd-norm");
  impl_->roll_trim_cmd = c.find("fcs/roll-trim-cmd-norm");
  impl_->yaw_trim_cmd = c.find("fcs/yaw-trim-cmd-norm");
  impl_->elevator_cmd = c.find("fcs/elevator-cmd-norm");
  impl_->aileron_cmd = c.find("fcs/aileron-cmd-norm");
  impl_->rudder_cmd = c.find("fcs/rudder-cmd-norm");
  for (int i = 0; i < impl_->definition->engine_count(); ++i) {
    impl_->throttle_cmd.push_back(c.find("fcs/throttle-cmd-norm[" + std::to_string(i) + "]"));
  }
  // Outputs the aircraft's files read are computed in every step, the others when read.
  impl_->gravitation_wgs84_j2 = options.gravity == GravityModel::Wgs84J2 && impl_->def->planet.wgs84_gravitation();
  impl_->gravity_model_value = options.gravity == GravityModel::Wgs84J2 ? 1.0 : 0.0;
  values_[impl_->def->simulation_gravity_model] = impl_->gravity_model_value;
  impl_->every_step_outputs = internal::kOutputsAll;
  if (options.outputs_on_demand) {
    impl_->every_step_outputs = 0;
    for (PropertyIndex i = 0; i < index(CoreProperty::Count); ++i) {
      if (c.referenced(static_cast<CoreProperty>(i))) impl_->every_step_outputs |= internal::output_group(i);
    }
  }
  InitialConditions ic;
  ic.altitude_msl_m = 0.0;
  ic.velocity_ned_m_s = Eigen::Vector3d::Zero();
  set_initial_conditions(ic);
}

Model::~Model() = default;

Model::Model(const Model& other) : impl_(std::make_unique<Impl>(*other.impl_)), values_(other.values_) {}

Model& Model::operator=(const Model& other) {
  if (this != &other) {
    Model copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

void Model::step() {
  internal::ModelImpl& m = *impl_;
  if (m.diverged) return;
  double* v = values_.data();
  internal::StepContext ctx{v, m.options.dt_s, &m.rng, false};
  if (v[m.def->simulation_gravity_model] != m.gravity_model_value) [[unlikely]] m.set_gravity_model(v[m.def->simulation_gravity_model]);
  internal::compute_loads(m, v, ctx);
  const bool finite = internal::integrate(m);
  m.time_s += m.options.dt_s;
  ++m.frame;
  {
    // A wind written into atmosphere/wind-{north,east,down}-fps (by a <system>, a script or
    // set_property) since the last publication becomes the steady wind, as JSBSim ties these
    // properties to its wind vector. Unwritten, they hold exactly what was published.
    using CP = CoreProperty;
    const Eigen::Vector3d published_fps = m.published.steady_wind_ned_m_s * (1.0 / u::kFtToM);
    const Eigen::Vector3d written_fps(v[index(CP::AtmosphereWindNorthFps)],
                                      v[index(CP::AtmosphereWindEastFps)],
                                      v[index(CP::AtmosphereWindDownFps)]);
    if (written_fps != published_fps && written_fps.allFinite()) {
      m.wind.set_steady_wind_ned(written_fps * u::kFtToM);
    }
  }
  if (m.def->files_name_atmosphere_inputs) internal::poll_atmosphere_inputs(m, v);
  m.wind.step(m.options.dt_s, m.state.altitude_agl_m, m.state.true_airspeed_m_s, m.R_ned_from_body);
  if (m.disturbances_on) internal::step_disturbances(m, v);
  internal::publish_step_outputs(m, v, &m.last_derivative);
  if (!finite) m.diverged = true;
}

void Model::step(int n) {
  for (int i = 0; i < n; ++i) step();
}

void Model::run_until(double time_s) {
  // Stop within half a step of the target so that accumulated rounding never adds a step.
  while (!impl_->diverged && impl_->time_s + 0.5 * impl_->options.dt_s <= time_s) step();
}

double Model::time_s() const { return impl_->time_s; }
bool Model::diverged() const { return impl_->diverged; }
const ModelState& Model::state() const {
  // The state's Euler angles, latitude/longitude and calibrated/equivalent airspeeds.
  internal::publish_output_groups(*impl_, values_.data(),
                                  internal::kOutputsAttitude | internal::kOutputsPosition | internal::kOutputsAirspeeds);
  return impl_->state;
}

void Model::refresh_outputs(PropertyIndex index) const {
  internal::ModelImpl& m = *impl_;
  if (m.stale_outputs == 0) return;
  internal::publish_output_groups(m, values_.data(), index == kNoProperty ? internal::kOutputsAll : internal::output_group(index));
}

double Model::property(PropertyIndex index) const {
  if (impl_->stale_outputs != 0) refresh_outputs(index);
  return values_[static_cast<std::size_t>(index)];
}

const std::vector<double>& Model::property_values() const {
  refresh_outputs(kNoProperty);
  return values_;
}

void Model::publish_every_step(PropertyIndex index) {
  if (index < 0 || static_cast<std::size_t>(index) >= values_.size()) {
    throw Error("publish_every_step: index " + std::to_string(index) + " is out of range (0.." +
                std::to_string(values_.size()) + ")");
  }
  const std::uint32_t g = internal::output_group(index);
  impl_->every_step_outputs |= g;
  refresh_outputs(index);
}
const ModelOptions& Model::options() const { return impl_->options; }
const AircraftDefinition& Model::definition() const { return *impl_->definition; }
const std::shared_ptr<const AircraftDefinition>& Model::definition_ptr() const { return impl_->definition; }
WindModel& Model::wind() { return impl_->wind; }
const WindModel& Model::wind() const { return impl_->wind; }

void Model::set_wind_ned_m_s(const Eigen::Vector3d& wind_ned_m_s) {
  impl_->wind.set_steady_wind_ned(wind_ned_m_s);
  impl_->wind.step(0.0, impl_->state.altitude_agl_m, impl_->state.true_airspeed_m_s, impl_->R_ned_from_body);
  internal::publish_outputs(*impl_, values_.data(), &impl_->last_derivative);
}

const PropertyCatalog& Model::catalog() const {
  return impl_->own_catalog ? *impl_->own_catalog : impl_->def->catalog;
}

const std::vector<std::string>& Model::property_names() const { return catalog().names(); }

PropertyIndex Model::find_property(std::string_view name) const { return catalog().find(name); }

PropertyIndex Model::add_property(std::string_view name, double value) {
  if (PropertyIndex i = find_property(name); i != kNoProperty) return i;
  if (!impl_->own_catalog) impl_->own_catalog = std::make_unique<PropertyCatalog>(impl_->def->catalog);
  const PropertyIndex i = impl_->own_catalog->intern(name, value);
  values_.resize(impl_->own_catalog->size(), 0.0);
  values_[static_cast<std::size_t>(i)] = value;
  return i;
}

double Model::property(std::string_view name) const {
  const PropertyIndex i = find_property(name);
  if (i == kNoProperty) throw Error("unknown property '" + std::string(name) + "'");
  return property(i);
}

void Model::set_property(std::string_view name, double value) {
  const PropertyIndex i = find_property(name);
  if (i == kNoProperty) throw Error("unknown property '" + std::string(name) + "'");
  set_property(i, value);
}

void Model::set_engine_running(int engine, bool running) {
  const int n = impl_->definition->engine_count();
  if (engine < -1 || engine >= n) {
    throw Error("set_engine_running: engine " + std::to_string(engine) + " does not exist (the aircraft has " +
                std::to_string(n) + ")");
  }
  if (!impl_->def->has_propulsion) return;
  // Before the first step the flight control system has not run since the initial condition:
  // its outputs (the throttle position an engine starts at, among them) still read the
  // definition's defaults, not the controls set since. An engine started then would settle at
  // throttle 0 (a low manifold pressure, a deeper undershoot of its rpm toward idle, and a piston
  // engine idling close to its 80 %-of-idle cut-out stopped within 2 s). So the model is
  // evaluated first (dt = 0, as the initial condition does). (Not again after the start: that
  // evaluation would balance the propeller at the throttle, below the twice-idle rpm a started
  // engine turns at, and a piston engine at throttle 0 would stop at the first step.)
  if (running && impl_->frame == 0 && impl_->have_ic) internal::settle_outputs(*impl_, values_.data());
  impl_->def->propulsion->set_running(values_.data(), engine, running);
}

void Model::set_terrain_elevation_m(double elevation_m) {
  if (!std::isfinite(elevation_m)) return;
  ModelImpl& m = *impl_;
  m.terrain_elevation_m = elevation_m;
  m.state.altitude_agl_m = m.state.altitude_msl_m - elevation_m;
  values_[static_cast<std::size_t>(fdm::index(CoreProperty::PositionTerrainElevationAslFt))] =
      elevation_m / units::kFtToM;
  values_[static_cast<std::size_t>(fdm::index(CoreProperty::PositionHAglFt))] =
      m.state.altitude_agl_m / units::kFtToM;
}

double Model::terrain_elevation_m() const { return impl_->terrain_elevation_m; }

void Model::set_applied_force_body_n(const Eigen::Vector3d& force_body_n) {
  if (!force_body_n.allFinite()) return;
  impl_->applied_force_lbf = force_body_n * (1.0 / u::kLbfToN);
  impl_->has_applied_force = force_body_n.squaredNorm() > 0.0;
}

}  // namespace fdm
