// The Model: per-step pipeline, rigid-body equations and integration, published outputs.
#include "fdm/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "kernels/kernels.hpp"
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

// Metres to feet as a multiplication (the published JSBSim-unit outputs).
constexpr double kFtPerM = 1.0 / units::kFtToM;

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

// qdot = 1/2 q (x) (0, w), as (w, x, y, z).
[[gnu::always_inline]] inline Eigen::Vector4d quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  Eigen::Vector4d q_dot;
  q_dot << -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z()),
      0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y()),
      0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z()),
      0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  return q_dot;
}

// The derivative of `s` with the inertial acceleration `v_dot` (ECI) and the moment about the CG
// (body axes): Euler's equations for the rates, the quaternion rate for the attitude.
[[gnu::always_inline]] inline RigidDerivative derivative_with(const MassProperties& mass, const RigidState& s,
                                                              const Eigen::Vector3d& v_dot,
                                                              const Eigen::Vector3d& moment_nm) {
  RigidDerivative d;
  d.r_dot = s.v_eci_m_s;
  d.v_dot = v_dot;
  const Eigen::Vector3d& w = s.omega_body_rad_s;
  d.omega_dot = mass.inverse_inertia_matrix() * (moment_nm - w.cross(mass.inertia_matrix_kg_m2() * w));
  d.q_dot = quaternion_rate(s.q_eci_from_body, w);
  return d;
}

}  // namespace

RigidDerivative rigid_derivative(const ModelImpl& impl, const RigidState& s, double t, const Loads& loads) {
  const Eigen::Matrix3d R_i_b = s.q_eci_from_body.toRotationMatrix();
  const Eigen::Vector3d v_dot = impl.gravitation_eci(s.r_eci_m, t) + R_i_b * (loads.force_n / impl.mass.mass_kg);
  return derivative_with(impl.mass, s, v_dot, loads.moment_nm);
}

namespace {

// Multistep update of one vector-valued group: x += dt * sum(c_k * xdot_{n-k}).
template <class V>
V multistep(const V& x, Integrator method, const V& d0, const V* d1, const V* d2, const V* d3, int history, double dt) {
  switch (method) {
    case Integrator::None: return x;
    case Integrator::RectangularEuler: return x + dt * d0;
    case Integrator::Trapezoidal:
      return history >= 1 ? V(x + 0.5 * dt * (d0 + *d1)) : V(x + dt * d0);
    case Integrator::AdamsBashforth2:
      return history >= 1 ? V(x + dt * (1.5 * d0 - 0.5 * *d1)) : V(x + dt * d0);
    case Integrator::AdamsBashforth3:
      if (history >= 2) return x + dt * (23.0 / 12.0 * d0 - 16.0 / 12.0 * *d1 + 5.0 / 12.0 * *d2);
      if (history >= 1) return x + dt * (1.5 * d0 - 0.5 * *d1);
      return x + dt * d0;
    case Integrator::AdamsBashforth4:
      if (history >= 3) return x + dt * (55.0 / 24.0 * d0 - 59.0 / 24.0 * *d1 + 37.0 / 24.0 * *d2 - 9.0 / 24.0 * *d3);
      if (history >= 2) return x + dt * (23.0 / 12.0 * d0 - 16.0 / 12.0 * *d1 + 5.0 / 12.0 * *d2);
      if (history >= 1) return x + dt * (1.5 * d0 - 0.5 * *d1);
      return x + dt * d0;
    case Integrator::RungeKutta4: break;
  }
  return x + dt * d0;
}

// Body rates (rad/s) or their rates, and an attitude quaternion (w, x, y, z) or twice its rate.
struct Rates {
  double p, q, r;
};
// (w, x) and (y, z) in pairs (kernels::Pair: SSE2 registers where the build has them), so that
// an element-wise update takes one instruction for two elements.
using kernels::Pair;
struct Quat {
  Pair wx, yz;
};

// Euler's equations in the angular momentum H = J w (body axes): dH/dt = M - w x H, w = K H,
// with the inertia's inverse K as a symmetric tensor. K's first two rows as columns of pairs:
// one instruction for two products.
struct InverseInertia {
  Pair c0, c1, c2;        // (Kxx, Kxy), (Kxy, Kyy), (Kxz, Kyz)
  double kxz, kyz, kzz;   // the third row
};
[[gnu::always_inline]] inline Rates rates_of(const InverseInertia& K, const Rates& H) {
  const Pair pq = K.c0 * H.p + K.c1 * H.q + K.c2 * H.r;
  return Rates{kernels::low(pq), kernels::high(pq), K.kxz * H.p + K.kyz * H.q + K.kzz * H.r};
}
[[gnu::always_inline]] inline Rates momentum_rate(const Rates& w, const Rates& H, double mx, double my, double mz) {
  return Rates{mx - (w.q * H.r - w.r * H.q), my - (w.r * H.p - w.p * H.r), mz - (w.p * H.q - w.q * H.p)};
}
[[gnu::always_inline]] inline Rates rates_plus(const Rates& a, double h, const Rates& d) {
  return Rates{a.p + h * d.p, a.q + h * d.q, a.r + h * d.r};
}

// Twice the quaternion rate: q (x) (0, w), i.e.
// (w', x') = p (-x, w) + q (-y, -z) + r (-z, y), (y', z') = p (z, -y) + q (w, x) + r (-x, w).
[[gnu::always_inline]] inline Quat quaternion_rate2(const Quat& s, const Rates& w) {
  const Pair u = kernels::make(-kernels::high(s.wx), kernels::low(s.wx));
  const Pair t = kernels::make(-kernels::high(s.yz), kernels::low(s.yz));  // (-x, w), (-z, y)
  return Quat{w.p * u - w.q * s.yz + w.r * t, w.q * s.wx + w.r * u - w.p * t};
}
[[gnu::always_inline]] inline Quat quat_plus(const Quat& a, double h, const Quat& d) {
  return Quat{a.wx + h * d.wx, a.yz + h * d.yz};
}

// True when none of the state's 13 numbers is infinite or NaN (x * 0 is 0 for finite x, NaN
// otherwise), by pairs.
[[gnu::always_inline]] inline bool state_finite(const RigidState& x) {
  const Eigen::Vector3d& r = x.r_eci_m;
  const Eigen::Vector3d& v = x.v_eci_m_s;
  const Eigen::Vector3d& w = x.omega_body_rad_s;
  const Eigen::Quaterniond& q = x.q_eci_from_body;
  const Pair z = ((kernels::make(r.x(), r.y()) * 0.0 + kernels::make(r.z(), v.x()) * 0.0) + (kernels::make(v.y(), v.z()) * 0.0 + kernels::make(q.x(), q.y()) * 0.0)) +
                 ((kernels::make(q.z(), q.w()) * 0.0 + kernels::make(w.x(), w.y()) * 0.0) + kernels::make(w.z(), 0.0) * 0.0);
  return kernels::low(z) + kernels::high(z) == 0.0;
}

// One step of the rigid body under loads extrapolated linearly over the step: the classical RK4
// for the attitude and body rates (Euler's equations are not linear), and for the position and
// velocity the closed form that RK4 reproduces there. The translational equations are linear:
// r'' = g0 + G (r - r0) + a + a' tau, with the gravitation linearised about the step's start
// (G = GM/|r0|^3 (3 u u^T - I), the gradient of the central term; J2's share of the gradient,
// 1e-3 of it, left out: over the metres a step moves that is below 1e-8 m/s^2 at 300 m/s, and
// the curvature below 1e-11 m/s^2). RK4 integrates such a system exactly to fourth order in dt,
// which is the Taylor polynomial written out below (what it leaves out, G^2 dt^4 and G a' dt^4,
// is below 1e-15 m/s); the four stages are then needed for the rotation only. Scalar code on the
// symmetric inertia and its inverse (six elements each); the moment at the stages' times
// 0, dt/2 and dt is the step's moment plus 0, 1/2 and 1 times its change over the last step.
// @return false when the new state is not finite.
bool integrate_rk4(ModelImpl& m, double dt) {
  RigidState& x = m.x;
  const MassProperties& mp = m.mass;
  const double inv_mass = 1.0 / mp.mass_kg;
  // The force is extrapolated in inertial axes (the moment in body axes): a force whose
  // direction is fixed in space, such as the drag of a tumbling sphere, then stays fixed
  // within the step; extrapolated in body axes it would pick up a spurious second-order
  // component of (omega dt)^2 along the stage rotations (NASA check cases 04/05: 5.8e-4 ft/s of
  // sideways drift in 30 s at 0.65 rad/s). For a body-fixed force both are accurate to O(dt^2).
  const Eigen::Matrix3d& R = m.R_eci_from_body();
  const Eigen::Vector3d& F = m.loads.force_n;
  const Eigen::Vector3d& M0 = m.loads.moment_nm;
  const Eigen::Vector3d force_eci_n(R(0, 0) * F.x() + R(0, 1) * F.y() + R(0, 2) * F.z(),
                                    R(1, 0) * F.x() + R(1, 1) * F.y() + R(1, 2) * F.z(),
                                    R(2, 0) * F.x() + R(2, 1) * F.y() + R(2, 2) * F.z());
  Eigen::Vector3d a_slope = Eigen::Vector3d::Zero();  // d(F/m)/dt, ECI (m/s^3)
  Eigen::Vector3d dM = Eigen::Vector3d::Zero();       // the moment's change over the last step
  // The ground's friction (m.constraint_loads) is held constant over the step, not
  // extrapolated: it is what stops the contact points within this step, and its change from
  // one step to the next is no trend (extrapolated, a wheel at rest would rock at half the
  // step rate).
  Eigen::Vector3d trend_force_eci_n = force_eci_n;
  Eigen::Vector3d trend_moment_nm = M0;
  if (m.have_constraint_loads) {
    trend_force_eci_n -= R * m.constraint_loads.force_n;
    trend_moment_nm -= m.constraint_loads.moment_nm;
  }
  if (m.have_previous_loads) {
    a_slope = (trend_force_eci_n - m.previous_force_eci_n) * (inv_mass / dt);
    dM = trend_moment_nm - m.previous_loads.moment_nm;
  }
  m.previous_force_eci_n = trend_force_eci_n;

  // Translation.
  const Eigen::Vector3d g0 = m.gravitation_at_state();
  const Eigen::Vector3d r0 = x.r_eci_m, v0 = x.v_eci_m_s;
  const double r2 = r0.squaredNorm();
  // G d = gm_r3 (3 (r0.d) r0 / |r0|^2 - d)
  double gm_r3 = 0.0, k3 = 0.0;
  if (r2 > 0.0) {
    gm_r3 = m.def->planet.gm_m3_s2 / (r2 * std::sqrt(r2));
    k3 = 3.0 * gm_r3 / r2;
  }
  const Eigen::Vector3d a0 = g0 + force_eci_n * inv_mass;            // acceleration at the start
  const Eigen::Vector3d jerk = a_slope + (k3 * r0.dot(v0)) * r0 - gm_r3 * v0;  // its rate
  const Eigen::Vector3d snap = (k3 * r0.dot(a0)) * r0 - gm_r3 * a0;   // and the rate of that
  const double dt6 = dt * (1.0 / 6.0), dt24 = dt * (1.0 / 24.0);
  x.v_eci_m_s = v0 + dt * (a0 + dt * (0.5 * jerk + dt6 * snap));
  x.r_eci_m = r0 + dt * (v0 + dt * (0.5 * a0 + dt * ((1.0 / 6.0) * jerk + dt24 * snap)));

  // Rotation.
  const SymmetricTensor& J = mp.inertia_sym_kg_m2;
  const SymmetricTensor& K = mp.inertia_inv_sym;
  const Eigen::Quaterniond& q0 = x.q_eci_from_body;
  const Eigen::Vector3d& w0 = x.omega_body_rad_s;
  // The body rates do not depend on the attitude: their four stages first (keeping each
  // stage's rates), then the attitude's with those rates; two passes with fewer values live.
  // The rates' stages integrate the angular momentum H = J w (J constant over the step, RK4 on
  // H is RK4 on w: the method commutes with a linear change of variables), one matrix product
  // a stage fewer than Euler's equations in w.
  const Rates w1{w0.x(), w0.y(), w0.z()};
  const Rates H1{J[kXX] * w1.p + J[kXY] * w1.q + J[kXZ] * w1.r, J[kXY] * w1.p + J[kYY] * w1.q + J[kYZ] * w1.r,
                 J[kXZ] * w1.p + J[kYZ] * w1.q + J[kZZ] * w1.r};
  const InverseInertia Kp{kernels::make(K[kXX], K[kXY]), kernels::make(K[kXY], K[kYY]), kernels::make(K[kXZ], K[kYZ]), K[kXZ], K[kYZ], K[kZZ]};
  const double mhx = M0.x() + 0.5 * dM.x(), mhy = M0.y() + 0.5 * dM.y(), mhz = M0.z() + 0.5 * dM.z();
  const double h = 0.5 * dt;
  const Rates k1 = momentum_rate(w1, H1, M0.x(), M0.y(), M0.z());
  const Rates H2 = rates_plus(H1, h, k1);
  const Rates w2 = rates_of(Kp, H2);
  const Rates k2 = momentum_rate(w2, H2, mhx, mhy, mhz);
  const Rates H3 = rates_plus(H1, h, k2);
  const Rates w3 = rates_of(Kp, H3);
  const Rates k3s = momentum_rate(w3, H3, mhx, mhy, mhz);
  const Rates H4 = rates_plus(H1, dt, k3s);
  const Rates w4 = rates_of(Kp, H4);
  const Rates k4 = momentum_rate(w4, H4, M0.x() + dM.x(), M0.y() + dM.y(), M0.z() + dM.z());
  const Rates H5{H1.p + dt6 * (k1.p + 2.0 * (k2.p + k3s.p) + k4.p), H1.q + dt6 * (k1.q + 2.0 * (k2.q + k3s.q) + k4.q),
                 H1.r + dt6 * (k1.r + 2.0 * (k2.r + k3s.r) + k4.r)};
  const Rates w5 = rates_of(Kp, H5);
  x.omega_body_rad_s = Eigen::Vector3d(w5.p, w5.q, w5.r);
  const Quat a1{kernels::make(q0.w(), q0.x()), kernels::make(q0.y(), q0.z())};
  const Quat d1 = quaternion_rate2(a1, w1);
  Quat sum = d1;
  Quat d = quaternion_rate2(quat_plus(a1, 0.5 * h, d1), w2);
  sum = quat_plus(sum, 2.0, d);
  d = quaternion_rate2(quat_plus(a1, 0.5 * h, d), w3);
  sum = quat_plus(sum, 2.0, d);
  d = quaternion_rate2(quat_plus(a1, h, d), w4);
  sum = quat_plus(sum, 1.0, d);
  const Quat s1 = quat_plus(a1, dt * (1.0 / 12.0), sum);
  // the quaternion normalised
  const Pair n2 = s1.wx * s1.wx + s1.yz * s1.yz;
  const double qn2 = kernels::low(n2) + kernels::high(n2);
  const double qk = qn2 > 0.0 ? 1.0 / std::sqrt(qn2) : 1.0;
  const Pair wx = s1.wx * qk, yz = s1.yz * qk;
  x.q_eci_from_body = Eigen::Quaterniond(kernels::low(wx), kernels::high(wx), kernels::low(yz), kernels::high(yz));

  RigidDerivative& last = m.last_derivative;  // at the step's start
  last.r_dot = v0;
  last.v_dot = a0;
  last.q_dot = Eigen::Vector4d(0.5 * kernels::low(d1.wx), 0.5 * kernels::high(d1.wx), 0.5 * kernels::low(d1.yz), 0.5 * kernels::high(d1.yz));
  const Rates w_dot = rates_of(Kp, k1);
  last.omega_dot = Eigen::Vector3d(w_dot.p, w_dot.q, w_dot.r);
  return state_finite(x);
}

// One step of the multistep integrators (each state group with its own, IntegratorOptions).
[[gnu::noinline]] bool integrate_multistep(ModelImpl& m, double dt) {
  const double t = m.time_s;
  const IntegratorOptions& io = m.options.integrators;
  const RigidDerivative d = rigid_derivative(m, m.x, t, m.loads);
  const int h = m.history_count;
  const RigidDerivative* h1 = h >= 1 ? &m.history[0] : nullptr;
  const RigidDerivative* h2 = h >= 2 ? &m.history[1] : nullptr;
  const RigidDerivative* h3 = h >= 3 ? &m.history[2] : nullptr;
  RigidState n;
  n.r_eci_m = multistep<Eigen::Vector3d>(m.x.r_eci_m, io.translational_position, d.r_dot, h1 ? &h1->r_dot : nullptr,
                                         h2 ? &h2->r_dot : nullptr, h3 ? &h3->r_dot : nullptr, h, dt);
  n.v_eci_m_s = multistep<Eigen::Vector3d>(m.x.v_eci_m_s, io.translational_rate, d.v_dot, h1 ? &h1->v_dot : nullptr,
                                           h2 ? &h2->v_dot : nullptr, h3 ? &h3->v_dot : nullptr, h, dt);
  n.omega_body_rad_s =
      multistep<Eigen::Vector3d>(m.x.omega_body_rad_s, io.rotational_rate, d.omega_dot, h1 ? &h1->omega_dot : nullptr,
                                 h2 ? &h2->omega_dot : nullptr, h3 ? &h3->omega_dot : nullptr, h, dt);
  const Eigen::Vector4d q0(m.x.q_eci_from_body.w(), m.x.q_eci_from_body.x(), m.x.q_eci_from_body.y(), m.x.q_eci_from_body.z());
  const Eigen::Vector4d q1 = multistep<Eigen::Vector4d>(q0, io.rotational_position, d.q_dot, h1 ? &h1->q_dot : nullptr,
                                                        h2 ? &h2->q_dot : nullptr, h3 ? &h3->q_dot : nullptr, h, dt);
  n.q_eci_from_body = Eigen::Quaterniond(q1[0], q1[1], q1[2], q1[3]);
  n.q_eci_from_body.normalize();
  m.x = n;
  m.history[2] = m.history[1];
  m.history[1] = m.history[0];
  m.history[0] = d;
  m.history_count = std::min(3, m.history_count + 1);
  m.last_derivative = d;
  return state_finite(m.x);
}

// One step of the state; @return false when the new state is not finite.
bool integrate(ModelImpl& m) {
  const double dt = m.options.dt_s;
  const bool finite = m.options.integrators.translational_rate == Integrator::RungeKutta4 ? integrate_rk4(m, dt)
                                                                                            : integrate_multistep(m, dt);
  m.previous_loads = m.loads;
  if (m.have_constraint_loads) m.previous_loads.moment_nm -= m.constraint_loads.moment_nm;
  m.have_previous_loads = true;
  return finite;
}

// Inertia of a point mass of `mass` at offset (dx, dy, dz) (body axes): m (|d|^2 I - d d^T), as
// a symmetric tensor.
[[gnu::always_inline]] inline SymmetricTensor parallel_axis(double mass, double dx, double dy, double dz) {
  const double sq = dx * dx + dy * dy + dz * dz;
  return SymmetricTensor{mass * (sq - dx * dx), mass * -(dx * dy), mass * -(dx * dz),
                         mass * (sq - dy * dy), mass * -(dy * dz), mass * (sq - dz * dz)};
}

SymmetricTensor symmetric_of(const Eigen::Matrix3d& j) {
  return SymmetricTensor{j(0, 0), j(0, 1), j(0, 2), j(1, 1), j(1, 2), j(2, 2)};
}

// Inverse of a symmetric 3x3 tensor by its cofactors (the inertia tensor's own symmetry spares
// half of a general inverse's work).
SymmetricTensor symmetric_inverse(const SymmetricTensor& j) {
  const double a = j[kXX], b = j[kXY], c = j[kXZ], d = j[kYY], e = j[kYZ], f = j[kZZ];
  const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
  const double D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
  const double k = 1.0 / (a * A + b * B + c * C);
  return SymmetricTensor{A * k, B * k, C * k, D * k, E * k, F * k};
}

// Structural (x aft, y right, z up, inches) difference to body axes (x fwd, y right, z down, ft).
Eigen::Vector3d structural_to_body_ft(const Eigen::Vector3d& d_in) {
  return Eigen::Vector3d(-d_in.x(), d_in.y(), -d_in.z()) * (1.0 / 12.0);
}

Eigen::Matrix3d shape_inertia(const PointMass& p, double mass_slug) {
  const double r2 = p.radius_ft * p.radius_ft, l2 = p.length_ft * p.length_ft;
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  switch (p.shape) {
    case PointMass::Shape::None: return p.inertia_slug_ft2;
    case PointMass::Shape::Tube:
      j(0, 0) = mass_slug * r2;
      j(1, 1) = j(2, 2) = mass_slug * (6.0 * r2 + l2) / 12.0;
      break;
    case PointMass::Shape::Cylinder:
      j(0, 0) = 0.5 * mass_slug * r2;
      j(1, 1) = j(2, 2) = mass_slug * (3.0 * r2 + l2) / 12.0;
      break;
    case PointMass::Shape::Sphere: j = Eigen::Matrix3d::Identity() * (2.0 / 3.0) * mass_slug * r2; break;
    case PointMass::Shape::Ball: j = Eigen::Matrix3d::Identity() * 0.4 * mass_slug * r2; break;
  }
  return j;
}

constexpr double kGravityFtS2 = u::kStandardGravityMPerS2 / u::kFtToM;  // 32.174 ft/s^2

// The empty aircraft plus the point masses (their weight, moment and inertia about the empty
// CG) into mc. Out of line: it runs only when a point mass's weight changes.
[[gnu::noinline, gnu::cold]] void cache_static_mass(const Definition& d, const double* v, MassCache& mc) {
  const Eigen::Vector3d& ref_in = d.empty_cg_in;
  mc.point_weights_lbs.resize(d.point_masses.size());
  double weight = d.empty_weight_lbs;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the reference
  Eigen::Matrix3d j = d.empty_inertia_slug_ft2;
  for (std::size_t i = 0; i < d.point_masses.size(); ++i) {
    const PointMass& p = d.point_masses[i];
    const double w = v[p.weight_lbs];
    mc.point_weights_lbs[i] = w;
    weight += w;
    moment += w * (p.location_in - ref_in);
    const double ms = w * (1.0 / kGravityFtS2);
    const Eigen::Vector3d b = structural_to_body_ft(p.location_in - ref_in);
    j += shape_inertia(p, ms) + matrix_of(parallel_axis(ms, b.x(), b.y(), b.z()));
  }
  mc.static_weight_lbs = weight;
  mc.static_moment_lbs_in = moment;
  mc.static_inertia_slug_ft2 = symmetric_of(j);
  mc.valid = true;
  mc.have_result = false;
}

// The tanks' last weights sized for n tanks (first update).
[[gnu::noinline, gnu::cold]] void size_tank_weights(MassCache& mc, int n) {
  mc.tank_weights_lbs.assign(static_cast<std::size_t>(n), 0.0);
}

// The mass properties from the static part (mc) and the tanks (each read again, with its
// location) into m.mass, mc.published and mc.tank_weights_lbs. About the empty CG a tank of
// weight w at offset o (structural, in) adds w to the weight, w o to the moment and its second
// moment w o o^T to Q; with the weight W and moment M of the whole aircraft, the CG is at
// c = M / W and the tanks and the shift to the CG together add to the static inertia
// (tr(Q') I - Q') / (144 g) with Q' = Q - M c^T (the parallel-axis theorem, in body axes: the
// x and z axes reversed). When no tank's weight changed (and none is empty: an empty tank's
// location is that of its contents, which may be clamped, not known from its weight) and the
// static part is unchanged, the last result is kept. Writes inertia/* into v.
[[gnu::noinline]] void combine_mass(ModelImpl& m, double* v, MassCache& mc) {
  const Definition& d = *m.def;
  bool changed = !mc.have_result;
  const Eigen::Vector3d& ref_in = d.empty_cg_in;
  double weight = mc.static_weight_lbs;
  double mx = mc.static_moment_lbs_in.x(), my = mc.static_moment_lbs_in.y(), mz = mc.static_moment_lbs_in.z();
  double qxx = 0.0, qyy = 0.0, qzz = 0.0, qxy = 0.0, qxz = 0.0, qyz = 0.0;  // lbs in^2
  if (d.has_propulsion) {
    const Propulsion& prop = *d.propulsion;
    const int n = prop.tank_count();
    if (mc.tank_weights_lbs.size() != static_cast<std::size_t>(n)) {
      size_tank_weights(mc, n);
      changed = true;
    }
    double* last = mc.tank_weights_lbs.data();
    for (int i = 0; i < n; ++i) {
      const double w = prop.tank_weight_lbs(v, i);
      changed |= (w != last[i]) | (w == 0.0);
      last[i] = w;
      const Eigen::Vector3d at = prop.tank_location_in(v, i);
      const double ox = at.x() - ref_in.x(), oy = at.y() - ref_in.y(), oz = at.z() - ref_in.z();
      const double wx = w * ox, wy = w * oy, wz = w * oz;
      weight += w;
      mx += wx;
      my += wy;
      mz += wz;
      qxx += wx * ox;
      qyy += wy * oy;
      qzz += wz * oz;
      qxy += wx * oy;
      qxz += wx * oz;
      qyz += wy * oz;
    }
  }
  double* out = v + index(CoreProperty::InertiaMassSlugs);  // inertia/*, MassCache::published's order
  if (!changed) {
    std::memcpy(out, mc.published.data(), sizeof mc.published);
    return;
  }
  const SymmetricTensor* js = &mc.static_inertia_slug_ft2;
  SymmetricTensor empty_j;
  if (!(weight > 0.0)) {
    weight = d.empty_weight_lbs;
    mx = my = mz = 0.0;
    qxx = qyy = qzz = qxy = qxz = qyz = 0.0;
    empty_j = symmetric_of(d.empty_inertia_slug_ft2);
    js = &empty_j;
  }
  const double inv_w = 1.0 / weight;
  const double cx = mx * inv_w, cy = my * inv_w, cz = mz * inv_w;  // the CG's offset from the reference
  constexpr double k = 1.0 / (144.0 * kGravityFtS2);               // lbs in^2 to slug ft^2
  qxx -= mx * cx;
  qyy -= my * cy;
  qzz -= mz * cz;
  const SymmetricTensor& s = *js;
  double jxx = s[kXX] + k * (qyy + qzz), jyy = s[kYY] + k * (qxx + qzz), jzz = s[kZZ] + k * (qxx + qyy);
  if (d.has_propulsion && d.propulsion->has_tank_local_inertia()) [[unlikely]] {
    // the contents' own moments of inertia (JSBSim's tanks: liquid spheres, solid grains)
    const Propulsion& prop = *d.propulsion;
    for (int i = 0; i < prop.tank_count(); ++i) {
      const Eigen::Vector3d local = prop.tank_local_inertia_slug_ft2(v, i);
      jxx += local.x();
      jyy += local.y();
      jzz += local.z();
    }
  }
  const double jxy = s[kXY] + k * (qxy - mx * cy);  // -(-x) y: the body x axis is the structural -x
  const double jxz = s[kXZ] - k * (qxz - mx * cz);  // -(-x)(-z)
  const double jyz = s[kYZ] + k * (qyz - my * cz);  // -y (-z)
  MassProperties& mp = m.mass;
  mp.mass_kg = weight * u::kLbmToKg;
  const double cgx = ref_in.x() + cx, cgy = ref_in.y() + cy, cgz = ref_in.z() + cz;
  mp.cg_in = Eigen::Vector3d(cgx, cgy, cgz);
  constexpr double si = u::kSlugFt2ToKgM2;
  const SymmetricTensor j_si{jxx * si, jxy * si, jxz * si, jyy * si, jyz * si, jzz * si};
  mp.inertia_sym_kg_m2 = j_si;
  mp.inertia_inv_sym = symmetric_inverse(j_si);
  // inertia/*, in CoreProperty order from InertiaMassSlugs
  mc.published = {weight * (1.0 / kGravityFtS2), weight, d.empty_weight_lbs, cgx, cgy, cgz, jxx, jyy, jzz, -jxy, -jxz, -jyz};
  std::memcpy(out, mc.published.data(), sizeof mc.published);
  mc.have_result = true;
}

}  // namespace

void update_mass(ModelImpl& m, double* v) {
  const Definition& d = *m.def;
  // The empty aircraft and the point masses change only when a point mass's weight is written:
  // their weight, moment and inertia about the empty CG are kept (m.mass_cache). The mass
  // properties are made again (with the tanks' locations) when a point mass's or a tank's weight
  // differs from the last update's, or a tank is empty (combine_mass()); else they are kept. One
  // compare a point mass and a tank.
  MassCache& mc = m.mass_cache;
  bool same = mc.valid;  // made by cache_static_mass() with this definition's point masses
  if (same) {
    const double* w = mc.point_weights_lbs.data();
    const PointMass* p = d.point_masses.data();
    const std::size_t n_pm = mc.point_weights_lbs.size();  // d.point_masses.size()
    for (std::size_t i = 0; i < n_pm; ++i) same &= w[i] == v[p[i].weight_lbs];
  }
  if (!same) {
    cache_static_mass(d, v, mc);
    return combine_mass(m, v, mc);
  }
  // with tanks (or the first time) the tanks are read and compared there
  if (!mc.have_result || !mc.tank_weights_lbs.empty()) return combine_mass(m, v, mc);
  static_assert(index(CoreProperty::InertiaIyzSlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 11 &&
                    index(CoreProperty::InertiaCgXIn) - index(CoreProperty::InertiaMassSlugs) == 3 &&
                    index(CoreProperty::InertiaIxxSlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 6 &&
                    index(CoreProperty::InertiaIxySlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 9,
                "inertia/* are 12 consecutive core properties in MassCache::published's order");
  std::memcpy(v + index(CoreProperty::InertiaMassSlugs), mc.published.data(), sizeof mc.published);
}

namespace {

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

  Eigen::Vector3d f_total = Eigen::Vector3d(fax, fay, faz) + f_prop + f_gear;
  Eigen::Vector3d m_total = Eigen::Vector3d(max_, may, maz) + m_prop + m_gear;
  if (!d.external_forces.empty()) {
    Eigen::Vector3d f_ext = Eigen::Vector3d::Zero(), m_ext = Eigen::Vector3d::Zero();
    external_loads(m, v, f_ext, m_ext);
    f_total += f_ext;
    m_total += m_ext;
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

namespace {

inline void publish_accelerations_with(ModelImpl& m, double* v, const Eigen::Matrix3d& R_i_b);

// Everything the step itself needs (geodetic height, NED axes, air data, atmosphere at the
// vehicle) and the cheap outputs; keeps in m.published what the deferred groups reuse.
// accelerations: also the accelerations group (with this publication's R_eci_from_body).
void publish_core(ModelImpl& m, double* v, const RigidDerivative* deriv, bool accelerations) {
  using CP = CoreProperty;
  const double t = m.time_s;
  // The Earth's rotation angle: ECEF is ECI turned by it about the z axis.
  const double w_e = m.earth_rate();
  double se = 0.0, ce = 1.0;
  m.earth_angle_sin_cos(t, se, ce);
  const Eigen::Vector3d& r_eci = m.x.r_eci_m;
  const Eigen::Vector3d r_ecef(ce * r_eci.x() + se * r_eci.y(), ce * r_eci.y() - se * r_eci.x(), r_eci.z());
  PublishedIntermediates& pub = m.published;
  // From the last publication's latitude (one fixed-point round and a Newton step), or in full.
  planet_geodetic_near(m.def->planet, r_ecef, m.have_geodetic, pub.geodetic);
  m.have_geodetic = true;
  const GeodeticSolution& geo_trig = pub.geodetic;
  const GeodeticPosition& geo = geo_trig.position;
  // NED axes in ECI from the geodetic latitude and the inertial longitude (longitude plus Earth
  // angle), without trigonometric calls: the latitude's sine and cosine from the geodetic
  // conversion itself, the inertial longitude's from the ECI position's own ratios.
  const double p_xy = std::sqrt(r_eci.x() * r_eci.x() + r_eci.y() * r_eci.y());
  const double slat = geo_trig.sin_lat, clat = geo_trig.cos_lat;
  const double slon = p_xy > 0.0 ? r_eci.y() / p_xy : se;
  const double clon = p_xy > 0.0 ? r_eci.x() / p_xy : ce;
  Eigen::Matrix3d R_ned_eci;
  // rows: North, East, Down in ECI
  R_ned_eci << -slat * clon, -slat * slon, clat, -slon, clon, 0.0, -clat * clon, -clat * slon, -slat;
  // velocity relative to the Earth: v - omega_e x r
  const Eigen::Vector3d v_rel(m.x.v_eci_m_s.x() + w_e * r_eci.y(), m.x.v_eci_m_s.y() - w_e * r_eci.x(), m.x.v_eci_m_s.z());
  const Eigen::Vector3d v_ned = R_ned_eci * v_rel;
  const Eigen::Matrix3d& R_i_b = m.R_eci_from_body();
  const Eigen::Matrix3d R_ned_b = R_ned_eci * R_i_b;
  const Eigen::Vector3d v_body = R_ned_b.transpose() * v_ned;
  const Eigen::Vector3d w_bi = m.x.omega_body_rad_s;
  // minus the Earth's rate in body axes: R_i_b^T (0, 0, w_e)
  const Eigen::Vector3d w_be = w_bi - w_e * R_i_b.row(2).transpose();

  ModelState& s = m.state;
  s.time_s = t;
  s.altitude_msl_m = geo.alt_m;
  s.altitude_agl_m = geo.alt_m - m.terrain_elevation_m;
  s.position_ecef_m = r_ecef;
  s.velocity_ned_m_s = v_ned;
  s.velocity_body_m_s = v_body;
  m.R_ned_from_body = R_ned_b;  // s.q_ned_from_body is made from it with the attitude
  s.body_rates_rad_s = w_be;
  s.body_rates_inertial_rad_s = w_bi;
  s.mass_kg = m.mass.mass_kg;

  // Air data. The wind: libfdm's steady wind (shear, own turbulence) and JSBSim's gusts and
  // turbulence while they are on.
  const Eigen::Vector3d& steady_wind_ned = m.wind.wind_ned_m_s();
  pub.steady_wind_ned_m_s = steady_wind_ned;
  Eigen::Vector3d wind_ned = steady_wind_ned;
  if (m.disturbances_on) wind_ned += m.disturbances.wind_ned_fps() * u::kFtToM;
  s.wind_ned_m_s = wind_ned;
  // In calm air (the wind exactly zero) the air velocity is the body velocity: subtracting the
  // rotated zero changes no value (only an exactly -0 component could turn +0).
  const bool calm = wind_ned.x() == 0.0 && wind_ned.y() == 0.0 && wind_ned.z() == 0.0;
  const Eigen::Vector3d v_air = calm ? v_body : Eigen::Vector3d(v_body - R_ned_b.transpose() * wind_ned);
  const double vt = v_air.norm();
  const double uw2 = v_air.x() * v_air.x() + v_air.z() * v_air.z();
  const double uw = std::sqrt(uw2);
  // From the last steps' angles (the atan of the small turn since a reference), or fast_atan2.
  const double alpha = uw2 > 1e-12 ? tracked_atan2(v_air.z(), v_air.x(), m.alpha_track) : 0.0;
  const double beta = vt > 1e-9 ? tracked_atan2(v_air.y(), uw, m.beta_track) : 0.0;
  pub.v_air_body_m_s = v_air;
  pub.uw2 = uw2;
  // Their sines and cosines from the velocity components (what the angles are made of), for the
  // wind-to-body rotation of the next loads.
  m.trig_alpha_rad = alpha;
  m.cos_alpha = uw2 > 1e-12 ? v_air.x() / uw : 1.0;
  m.sin_alpha = uw2 > 1e-12 ? v_air.z() / uw : 0.0;
  m.trig_beta_rad = beta;
  m.cos_beta = vt > 1e-9 ? uw / vt : 1.0;
  m.sin_beta = vt > 1e-9 ? v_air.y() / vt : 0.0;
  // (the viscosities, for aero/Re only, in publish_atmosphere)
  pub.atmosphere = m.atmosphere.at_geometric(geo.alt_m, m.atmosphere_track, false);
  const AtmosphereState& atm = pub.atmosphere;
  const double qbar = 0.5 * atm.density_kg_m3 * vt * vt;
  const double mach = vt / atm.speed_of_sound_m_s;
  // The impact pressure, for the total pressure here and the calibrated airspeed (Airspeeds).
  const double qc = impact_pressure_from_mach_pa(mach, atm.pressure_pa);
  pub.impact_pressure_pa = qc;
  s.true_airspeed_m_s = vt;
  s.ground_speed_m_s = std::sqrt(v_ned.x() * v_ned.x() + v_ned.y() * v_ned.y());  // no overflow at any speed
  s.mach = mach;
  s.alpha_rad = alpha;
  s.beta_rad = beta;
  s.dynamic_pressure_pa = qbar;
  Eigen::Vector3d w_turb = m.wind.turbulence_rates_body_rad_s();
  if (m.disturbances_on) w_turb += m.disturbances.turbulence_rates_body_rad_s();
  pub.turbulence_rates_body_rad_s = w_turb;
  const Eigen::Vector3d w_aero = w_be - w_turb;
  pub.have_derivative = deriv != nullptr;
  pub.omega_dot_rad_s2 = deriv ? deriv->omega_dot : Eigen::Vector3d::Zero();
  const Eigen::Vector3d specific_force = m.loads.force_n / m.mass.mass_kg;
  s.accel_body_m_s2 = specific_force;

  auto set = [v](CP p, double x) { v[index(p)] = x; };
  set(CP::SimulationSimTimeSec, t);
  set(CP::VelocitiesUAeroFps, v_air.x() * kFtPerM);
  set(CP::VelocitiesVAeroFps, v_air.y() * kFtPerM);
  set(CP::VelocitiesWAeroFps, v_air.z() * kFtPerM);
  set(CP::VelocitiesPAeroRadSec, w_aero.x());
  set(CP::VelocitiesQAeroRadSec, w_aero.y());
  set(CP::VelocitiesRAeroRadSec, w_aero.z());
  set(CP::VelocitiesPiRadSec, w_bi.x());
  set(CP::VelocitiesQiRadSec, w_bi.y());
  set(CP::VelocitiesRiRadSec, w_bi.z());
  set(CP::AeroAlphaRad, alpha);
  set(CP::AeroBetaRad, beta);
  const double rho_slug = atm.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3);
  const double qbar_psf = qbar * (1.0 / u::kPsfToPa);
  set(CP::AeroQbarPsf, qbar_psf);
  const Definition& d = *m.def;
  const double vt_fps = vt * kFtPerM;
  set(CP::AeroBi2vel, vt_fps > 1e-6 ? d.wing_span_ft / (2.0 * vt_fps) : 0.0);
  set(CP::AeroCi2vel, vt_fps > 1e-6 ? d.chord_ft / (2.0 * vt_fps) : 0.0);
  // Atmosphere, JSBSim units.
  const double r_per_k = 1.8;
  set(CP::AtmosphereTR, atm.temperature_k * r_per_k);
  set(CP::AtmosphereRhoSlugsFt3, rho_slug);
  set(CP::AtmospherePPsf, atm.pressure_pa * (1.0 / u::kPsfToPa));
  set(CP::AtmosphereAFps, atm.speed_of_sound_m_s * kFtPerM);
  set(CP::AtmosphereWindNorthFps, steady_wind_ned.x() * kFtPerM);
  set(CP::AtmosphereWindEastFps, steady_wind_ned.y() * kFtPerM);
  set(CP::AtmosphereWindDownFps, steady_wind_ned.z() * kFtPerM);
  set(CP::PropulsionPtLbsSqft, (atm.pressure_pa + qc) * (1.0 / u::kPsfToPa));
  if (accelerations) publish_accelerations_with(m, v, R_i_b);
}

// The simple outputs of publish_core()'s quantities that the step itself does not read (the
// files may: then this group is computed in every step too).
void publish_core_extras(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const ModelState& s = m.state;
  set(CP::SimulationDtSec, m.options.dt_s);
  set(CP::SimulationFrame, static_cast<double>(m.frame));
  set(CP::PositionHSlFt, s.altitude_msl_m * kFtPerM);
  set(CP::PositionHAglFt, s.altitude_agl_m * kFtPerM);
  const Eigen::Vector3d& w_be = s.body_rates_rad_s;
  set(CP::VelocitiesPRadSec, w_be.x());
  set(CP::VelocitiesQRadSec, w_be.y());
  set(CP::VelocitiesRRadSec, w_be.z());
  set(CP::VelocitiesMach, s.mach);
  const double qbar_psf = s.dynamic_pressure_pa * (1.0 / u::kPsfToPa);
  const double wing_area_ft2 = m.def->wing_area_ft2;
  set(CP::AeroQbarArea, qbar_psf * wing_area_ft2);
  // the aerodynamic lift of the last loads (forces/fwz-aero-lbs) over this qbar S
  const double cl = qbar_psf * wing_area_ft2 > 1e-9 ? -v[index(CP::ForcesFwzAeroLbs)] / (qbar_psf * wing_area_ft2) : 0.0;
  set(CP::AeroClSquared, cl * cl);
}

// Unit conversions and duplicates of what publish_core() computed (altitudes, body and NED
// velocities in ft/s, speeds, angles in degrees, wind magnitude and direction, turbulence rates).
void publish_air_extras(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const ModelState& s = m.state;
  const Definition& d = *m.def;
  set(CP::PositionHSlMeters, s.altitude_msl_m);
  set(CP::PositionHAglKm, s.altitude_agl_m * 1e-3);
  set(CP::PositionGeodAltFt, s.altitude_msl_m * kFtPerM);
  set(CP::PositionTerrainElevationAslFt, m.terrain_elevation_m * kFtPerM);
  const Eigen::Vector3d& v_body = s.velocity_body_m_s;
  set(CP::VelocitiesUFps, v_body.x() * kFtPerM);
  set(CP::VelocitiesVFps, v_body.y() * kFtPerM);
  set(CP::VelocitiesWFps, v_body.z() * kFtPerM);
  const Eigen::Vector3d& v_ned = s.velocity_ned_m_s;
  set(CP::VelocitiesVNorthFps, v_ned.x() * kFtPerM);
  set(CP::VelocitiesVEastFps, v_ned.y() * kFtPerM);
  set(CP::VelocitiesVDownFps, v_ned.z() * kFtPerM);
  const double vt = s.true_airspeed_m_s;
  set(CP::VelocitiesVtFps, vt * kFtPerM);
  set(CP::VelocitiesVtrueFps, vt * kFtPerM);
  set(CP::VelocitiesVtrueKts, vt * (1.0 / u::kKtToMPerS));
  set(CP::VelocitiesVgFps, s.ground_speed_m_s * kFtPerM);
  set(CP::VelocitiesHDotFps, -v_ned.z() * kFtPerM);
  const double alpha = s.alpha_rad, beta = s.beta_rad;
  set(CP::AeroAlphaDeg, alpha * u::kRadToDeg);
  set(CP::AeroBetaDeg, beta * u::kRadToDeg);
  set(CP::AeroMagBetaRad, std::abs(beta));
  set(CP::AeroMagBetaDeg, std::abs(beta) * u::kRadToDeg);
  set(CP::AeroAlphaWingRad, alpha + d.wing_incidence_rad);
  const double agl_ft = s.altitude_agl_m * kFtPerM;
  set(CP::AeroHBCgFt, d.wing_span_ft > 0 ? agl_ft / d.wing_span_ft : 0.0);
  set(CP::AeroHBMacFt, d.wing_span_ft > 0 ? agl_ft / d.wing_span_ft : 0.0);
  // JSBSim's wind-mag-fps and psiw-rad are of the steady wind; total-wind-* of all of it.
  const Eigen::Vector3d& steady_ned = m.published.steady_wind_ned_m_s;
  set(CP::AtmosphereWindMagFps, steady_ned.norm() * kFtPerM);
  // The wind's heading changes only with the wind (steady in most runs); JSBSim keeps it while
  // the north component is 0.
  if (std::memcmp(steady_ned.data(), m.psiw_wind_ned_m_s.data(), 3 * sizeof(double)) != 0) {  // bits: -0 differs
    if (steady_ned.x() != 0.0) {
      double psiw = std::atan2(steady_ned.y(), steady_ned.x());
      if (psiw < 0) psiw += 2.0 * u::kPi;
      m.psiw_rad = psiw;
    }
    m.psiw_wind_ned_m_s = steady_ned;
  }
  set(CP::AtmospherePsiwRad, m.psiw_rad);
  const Eigen::Vector3d& total_ned = s.wind_ned_m_s;
  set(CP::AtmosphereTotalWindNorthFps, total_ned.x() * kFtPerM);
  set(CP::AtmosphereTotalWindEastFps, total_ned.y() * kFtPerM);
  set(CP::AtmosphereTotalWindDownFps, total_ned.z() * kFtPerM);
  const Eigen::Vector3d& w_turb = m.published.turbulence_rates_body_rad_s;
  set(CP::AtmospherePTurbRadSec, w_turb.x());
  set(CP::AtmosphereQTurbRadSec, w_turb.y());
  set(CP::AtmosphereRTurbRadSec, w_turb.z());
}

// True heading (0..2 pi) of the body x axis.
double heading_rad(const Eigen::Matrix3d& R_ned_b) {
  double psi = std::atan2(R_ned_b(1, 0), R_ned_b(0, 0));
  if (psi < 0.0) psi += 2.0 * u::kPi;
  return psi;
}

void publish_attitude(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Matrix3d& R_ned_b = m.R_ned_from_body;
  const Eigen::Vector3d& w_be = m.state.body_rates_rad_s;
  const double phi = std::atan2(R_ned_b(2, 1), R_ned_b(2, 2));
  const double theta = -std::asin(std::clamp(R_ned_b(2, 0), -1.0, 1.0));
  const double psi = heading_rad(R_ned_b);
  m.state.q_ned_from_body = Eigen::Quaterniond(R_ned_b);
  m.state.phi_rad = phi;
  m.state.theta_rad = theta;
  m.state.psi_rad = psi;
  set(CP::AttitudePhiRad, phi);
  set(CP::AttitudeThetaRad, theta);
  set(CP::AttitudePsiRad, psi);
  set(CP::AttitudePhiDeg, phi * u::kRadToDeg);
  set(CP::AttitudeThetaDeg, theta * u::kRadToDeg);
  set(CP::AttitudePsiDeg, psi * u::kRadToDeg);
  set(CP::AttitudeRollRad, phi);
  set(CP::AttitudePitchRad, theta);
  set(CP::AttitudeHeadingTrueRad, psi);
  // Euler angle rates from Earth-relative body rates.
  // cos(theta) >= 0, cos/sin(phi) and tan(theta) from the rotation matrix itself (equal to the
  // trigonometric functions of the angles above up to rounding); near +-90 deg pitch, where the
  // ratios lose accuracy, from the angles.
  const double cth = std::sqrt(R_ned_b(2, 1) * R_ned_b(2, 1) + R_ned_b(2, 2) * R_ned_b(2, 2));
  double cphi, sphi, tth;
  if (cth > 1e-6) {
    cphi = R_ned_b(2, 2) / cth;
    sphi = R_ned_b(2, 1) / cth;
    tth = -std::clamp(R_ned_b(2, 0), -1.0, 1.0) / cth;
  } else {
    cphi = std::cos(phi);
    sphi = std::sin(phi);
    tth = cth > 1e-9 ? std::tan(theta) : 0.0;
  }
  set(CP::VelocitiesPhidotRadSec, w_be.x() + (w_be.y() * sphi + w_be.z() * cphi) * tth);
  set(CP::VelocitiesThetadotRadSec, w_be.y() * cphi - w_be.z() * sphi);
  set(CP::VelocitiesPsidotRadSec, std::abs(cth) > 1e-9 ? (w_be.y() * sphi + w_be.z() * cphi) / cth : 0.0);
}

void publish_position(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Vector3d& r_ecef = m.state.position_ecef_m;
  GeodeticSolution& geo_trig = m.published.geodetic;
  planet_geodetic_angles(m.def->planet, r_ecef, geo_trig);
  const GeodeticPosition& geo = geo_trig.position;
  m.state.latitude_geod_rad = geo.lat_rad;
  m.state.longitude_rad = geo.lon_rad;
  set(CP::PositionLatGeodRad, geo.lat_rad);
  set(CP::PositionLatGeodDeg, geo.lat_rad * u::kRadToDeg);
  const double p_xy = std::sqrt(r_ecef.x() * r_ecef.x() + r_ecef.y() * r_ecef.y());
  const double lat_gc = std::atan2(r_ecef.z(), p_xy);
  set(CP::PositionLatGcRad, lat_gc);
  set(CP::PositionLatGcDeg, lat_gc * u::kRadToDeg);
  set(CP::PositionLongGcRad, geo.lon_rad);
  set(CP::PositionLongGcDeg, geo.lon_rad * u::kRadToDeg);
  set(CP::PositionRadiusToVehicleFt, r_ecef.norm() * kFtPerM);
  set(CP::PositionDistanceFromStartMagMt, (r_ecef - m.start_ecef_m).norm());
  set(CP::PositionEcefXFt, r_ecef.x() * kFtPerM);
  set(CP::PositionEcefYFt, r_ecef.y() * kFtPerM);
  set(CP::PositionEcefZFt, r_ecef.z() * kFtPerM);
  set(CP::VelocitiesEciVelocityMagFps, m.x.v_eci_m_s.norm() * kFtPerM);
}

void publish_flight_path(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const Eigen::Vector3d& v_ned = m.state.velocity_ned_m_s;
  const double vg = m.state.ground_speed_m_s;
  const double gamma = (vg > 1e-9 || std::abs(v_ned.z()) > 1e-9) ? std::atan2(-v_ned.z(), vg) : 0.0;
  set(CP::FlightPathGammaRad, gamma);
  set(CP::FlightPathGammaDeg, gamma * u::kRadToDeg);
  double track = vg > 1e-9 ? std::atan2(v_ned.y(), v_ned.x()) : heading_rad(m.R_ned_from_body);
  if (track < 0) track += 2.0 * u::kPi;
  set(CP::FlightPathPsiGtRad, track);
  set(CP::FlightPathPsiGtDeg, track * u::kRadToDeg);
}

// The accelerations group from the state's R_eci_from_body() (publish_core() passes the one it
// has; publish_accelerations() asks for it).
inline void publish_accelerations_with(ModelImpl& m, double* v, const Eigen::Matrix3d& R_i_b) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const PublishedIntermediates& pub = m.published;
  // Gravitation at the vehicle (its magnitude is the same in every frame).
  const Eigen::Vector3d g_eci = m.gravitation_at_state();
  Eigen::Vector3d accel_body = Eigen::Vector3d::Zero();  // d/dt of Earth-relative body velocity
  if (pub.have_derivative) {
    const double w_e = m.earth_rate();
    const Eigen::Vector3d& v_body = m.state.velocity_body_m_s;
    const Eigen::Vector3d& w_bi = m.x.omega_body_rad_s;
    const Eigen::Vector3d& r = m.x.r_eci_m;
    // As JSBSim's vUVWdot: Coriolis and the centripetal acceleration of the rotating Earth frame
    // included (without the latter, alphadot reads omega_e^2 r / V, 0.0007 rad/s at the equator):
    // udot = f/m + R^T (g - w_e x (w_e x r)) - (w_bi + R^T w_e) x v, with
    // -w_e x (w_e x r) = w_e^2 (x, y, 0) and R^T w_e = w_bi - w_be.
    const Eigen::Vector3d g_rel(g_eci.x() + w_e * w_e * r.x(), g_eci.y() + w_e * w_e * r.y(), g_eci.z());
    const Eigen::Vector3d w_sum = 2.0 * w_bi - m.state.body_rates_rad_s;
    accel_body = m.state.accel_body_m_s2 + R_i_b.transpose() * g_rel - w_sum.cross(v_body);
  }
  set(CP::AccelerationsUdotFtSec2, accel_body.x() * kFtPerM);
  set(CP::AccelerationsVdotFtSec2, accel_body.y() * kFtPerM);
  set(CP::AccelerationsWdotFtSec2, accel_body.z() * kFtPerM);
  // Angle-of-attack and sideslip rates from the body accelerations (air-mass acceleration ignored).
  const Eigen::Vector3d& v_air = pub.v_air_body_m_s;
  const double uw2 = pub.uw2;
  const double vt = m.state.true_airspeed_m_s;
  const double adot = uw2 > 1e-9 ? (v_air.x() * accel_body.z() - v_air.z() * accel_body.x()) / uw2 : 0.0;
  const double bdot = vt > 1e-6 ? (accel_body.y() * uw2 - v_air.y() * (v_air.x() * accel_body.x() + v_air.z() * accel_body.z())) /
                                      (vt * vt * std::sqrt(std::max(uw2, 1e-12)))
                                : 0.0;
  set(CP::AeroAlphadotRadSec, adot);
  set(CP::AeroAlphadotDegSec, adot * u::kRadToDeg);
  set(CP::AeroBetadotRadSec, bdot);
  set(CP::AeroBetadotDegSec, bdot * u::kRadToDeg);
  // JSBSim's accelerations/gravity-ft_sec2 is the gravitation (no centrifugal term).
  set(CP::AccelerationsGravityFtSec2, g_eci.norm() * kFtPerM);
}

void publish_accelerations(ModelImpl& m, double* v) { publish_accelerations_with(m, v, m.R_eci_from_body()); }

void publish_pilot(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const double ft = u::kFtToM;
  const Eigen::Vector3d& omega_dot = m.published.omega_dot_rad_s2;
  const Eigen::Vector3d& specific_force = m.state.accel_body_m_s2;
  const Eigen::Vector3d& w_bi = m.x.omega_body_rad_s;
  set(CP::AccelerationsPdotRadSec2, omega_dot.x());
  set(CP::AccelerationsQdotRadSec2, omega_dot.y());
  set(CP::AccelerationsRdotRadSec2, omega_dot.z());
  const Eigen::Vector3d r_pilot = structural_to_body_ft(m.def->eyepoint_in - m.mass.cg_in) * ft;
  const Eigen::Vector3d a_pilot = specific_force + omega_dot.cross(r_pilot) + w_bi.cross(w_bi.cross(r_pilot));
  const double g0 = u::kStandardGravityMPerS2;
  set(CP::AccelerationsAPilotXFtSec2, a_pilot.x() * kFtPerM);
  set(CP::AccelerationsAPilotYFtSec2, a_pilot.y() * kFtPerM);
  set(CP::AccelerationsAPilotZFtSec2, a_pilot.z() * kFtPerM);
  set(CP::AccelerationsNPilotXNorm, a_pilot.x() / g0);
  set(CP::AccelerationsNPilotYNorm, a_pilot.y() / g0);
  set(CP::AccelerationsNPilotZNorm, a_pilot.z() / g0);
  set(CP::AccelerationsNz, -specific_force.z() / g0);
}

void publish_airspeeds(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const AtmosphereState& atm = m.published.atmosphere;
  // Calibrated airspeed as calibrated_airspeed_from_mach_m_s computes it, from the impact
  // pressure the total pressure was made of.
  static const double a_sl = std::sqrt(kAirHeatCapacityRatio * kAirGasConstant_j_kg_k * kStdSeaLevelTemperature_k);
  const double vc = a_sl * mach_from_impact_pressure(m.published.impact_pressure_pa, kStdSeaLevelPressure_pa);
  const double ve = equivalent_airspeed_m_s(m.state.true_airspeed_m_s, atm.density_kg_m3);
  m.state.calibrated_airspeed_m_s = vc;
  m.state.equivalent_airspeed_m_s = ve;
  set(CP::VelocitiesVcFps, vc * kFtPerM);
  set(CP::VelocitiesVcKts, vc * (1.0 / u::kKtToMPerS));
  set(CP::VelocitiesVeFps, ve * kFtPerM);
  set(CP::VelocitiesVeKts, ve * (1.0 / u::kKtToMPerS));
  const double r_per_k = 1.8;
  const double mach = m.state.mach;
  const double tat_k = atm.temperature_k * (1.0 + 0.2 * mach * mach);
  set(CP::PropulsionTatR, tat_k * r_per_k);
  set(CP::PropulsionTatC, tat_k - u::kCelsiusOffsetK);
}

void publish_atmosphere(ModelImpl& m, double* v) {
  using CP = CoreProperty;
  auto set = [v](CP p, double x) { v[index(p)] = x; };
  const double ft = u::kFtToM;
  const AtmosphereState& atm = m.published.atmosphere;
  const AtmosphereState& sl = m.sea_level_atmosphere();
  const double r_per_k = 1.8;
  set(CP::AtmosphereTSlR, sl.temperature_k * r_per_k);
  set(CP::AtmosphereRhoSlSlugsFt3, sl.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3));
  set(CP::AtmospherePSlPsf, sl.pressure_pa * (1.0 / u::kPsfToPa));
  set(CP::AtmosphereASlFps, sl.speed_of_sound_m_s * kFtPerM);
  set(CP::AtmosphereTheta, atm.temperature_k / sl.temperature_k);
  set(CP::AtmosphereSigma, atm.density_kg_m3 / sl.density_kg_m3);
  set(CP::AtmosphereDelta, atm.pressure_pa / sl.pressure_pa);
  set(CP::AtmosphereARatio, atm.speed_of_sound_m_s / sl.speed_of_sound_m_s);
  // On a standard day the pressure and density altitudes are the geometric altitude itself
  // (the inverse functions would give it back up to rounding); inside the table's range.
  const double alt_m = m.state.altitude_msl_m;
  const AtmosphereOptions& ao = m.atmosphere.options();
  const bool standard_day = ao.delta_temperature_k == 0.0 &&
                            ao.sea_level_pressure_pa == kStdSeaLevelPressure_pa &&
                            alt_m >= 0.0 && alt_m <= 80000.0;
  set(CP::AtmosphereDensityAltitude, (standard_day ? alt_m : density_altitude_m(atm.density_kg_m3)) * kFtPerM);
  set(CP::AtmospherePressureAltitude, (standard_day ? alt_m : pressure_altitude_m(atm.pressure_pa)) * kFtPerM);
  const Eigen::Vector3d& v_air = m.published.v_air_body_m_s;
  const double rho_slug = atm.density_kg_m3 * (1.0 / u::kSlugFt3ToKgM3);
  set(CP::AeroQbarUWPsf, 0.5 * rho_slug * m.published.uw2 / (ft * ft));
  set(CP::AeroQbarUVPsf, 0.5 * rho_slug * (v_air.x() * v_air.x() + v_air.y() * v_air.y()) / (ft * ft));
  const double vt = m.state.true_airspeed_m_s;
  // the viscosities publish_core() left out, as atmosphere_at_geometric() makes them
  const double nu = sutherland_viscosity_pa_s(atm.temperature_k) / atm.density_kg_m3;
  set(CP::AeroRe, nu > 0 ? vt * m.def->chord_ft * ft / nu : 0.0);
}

// The groups of each core property; 0 for those publish_core() and compute_loads() write.
constexpr std::uint32_t core_output_group(CoreProperty p) {
  using CP = CoreProperty;
  switch (p) {
    case CP::AttitudePhiRad: case CP::AttitudeThetaRad: case CP::AttitudePsiRad:
    case CP::AttitudePhiDeg: case CP::AttitudeThetaDeg: case CP::AttitudePsiDeg:
    case CP::AttitudeRollRad: case CP::AttitudePitchRad: case CP::AttitudeHeadingTrueRad:
    case CP::VelocitiesPhidotRadSec: case CP::VelocitiesThetadotRadSec: case CP::VelocitiesPsidotRadSec:
      return kOutputsAttitude;
    case CP::PositionLatGeodRad: case CP::PositionLatGeodDeg: case CP::PositionLatGcRad:
    case CP::PositionLatGcDeg: case CP::PositionLongGcRad: case CP::PositionLongGcDeg:
    case CP::PositionRadiusToVehicleFt: case CP::PositionDistanceFromStartMagMt:
    case CP::PositionEcefXFt: case CP::PositionEcefYFt: case CP::PositionEcefZFt:
    case CP::VelocitiesEciVelocityMagFps:
      return kOutputsPosition;
    case CP::FlightPathGammaRad: case CP::FlightPathGammaDeg: case CP::FlightPathPsiGtRad:
    case CP::FlightPathPsiGtDeg:
      return kOutputsFlightPath;
    case CP::AccelerationsUdotFtSec2: case CP::AccelerationsVdotFtSec2: case CP::AccelerationsWdotFtSec2:
    case CP::AeroAlphadotRadSec: case CP::AeroAlphadotDegSec: case CP::AeroBetadotRadSec:
    case CP::AeroBetadotDegSec: case CP::AccelerationsGravityFtSec2:
      return kOutputsAccelerations;
    case CP::AccelerationsPdotRadSec2: case CP::AccelerationsQdotRadSec2: case CP::AccelerationsRdotRadSec2:
    case CP::AccelerationsAPilotXFtSec2: case CP::AccelerationsAPilotYFtSec2: case CP::AccelerationsAPilotZFtSec2:
    case CP::AccelerationsNPilotXNorm: case CP::AccelerationsNPilotYNorm: case CP::AccelerationsNPilotZNorm:
    case CP::AccelerationsNz:
      return kOutputsPilot;
    case CP::VelocitiesVcFps: case CP::VelocitiesVcKts: case CP::VelocitiesVeFps: case CP::VelocitiesVeKts:
    case CP::PropulsionTatR: case CP::PropulsionTatC:
      return kOutputsAirspeeds;
    case CP::AtmosphereTSlR: case CP::AtmosphereRhoSlSlugsFt3: case CP::AtmospherePSlPsf:
    case CP::AtmosphereASlFps: case CP::AtmosphereTheta: case CP::AtmosphereSigma: case CP::AtmosphereDelta:
    case CP::AtmosphereARatio: case CP::AtmosphereDensityAltitude: case CP::AtmospherePressureAltitude:
    case CP::AeroQbarUWPsf: case CP::AeroQbarUVPsf: case CP::AeroRe:
      return kOutputsAtmosphere;
    case CP::PositionHSlMeters: case CP::PositionHAglKm: case CP::PositionGeodAltFt:
    case CP::PositionTerrainElevationAslFt: case CP::VelocitiesUFps: case CP::VelocitiesVFps:
    case CP::VelocitiesWFps: case CP::VelocitiesVNorthFps: case CP::VelocitiesVEastFps:
    case CP::VelocitiesVDownFps: case CP::VelocitiesVtFps: case CP::VelocitiesVtrueFps:
    case CP::VelocitiesVtrueKts: case CP::VelocitiesVgFps: case CP::VelocitiesHDotFps:
    case CP::AeroAlphaDeg: case CP::AeroBetaDeg: case CP::AeroMagBetaRad: case CP::AeroMagBetaDeg:
    case CP::AeroAlphaWingRad: case CP::AeroHBCgFt: case CP::AeroHBMacFt: case CP::AtmosphereWindMagFps:
    case CP::AtmospherePsiwRad: case CP::AtmospherePTurbRadSec: case CP::AtmosphereQTurbRadSec:
    case CP::AtmosphereRTurbRadSec: case CP::AtmosphereTotalWindNorthFps: case CP::AtmosphereTotalWindEastFps:
    case CP::AtmosphereTotalWindDownFps:
      return kOutputsAirExtras;
    case CP::SimulationDtSec: case CP::SimulationFrame: case CP::PositionHSlFt: case CP::PositionHAglFt:
    case CP::VelocitiesPRadSec: case CP::VelocitiesQRadSec: case CP::VelocitiesRRadSec:
    case CP::VelocitiesMach: case CP::AeroQbarArea: case CP::AeroClSquared:
      return kOutputsCoreExtras;
    default: return 0;
  }
}

struct OutputGroupTable {
  std::uint16_t group[static_cast<std::size_t>(CoreProperty::Count)];
  constexpr OutputGroupTable() : group() {
    for (std::size_t i = 0; i < static_cast<std::size_t>(CoreProperty::Count); ++i) {
      group[i] = static_cast<std::uint16_t>(core_output_group(static_cast<CoreProperty>(i)));
    }
  }
};
constexpr OutputGroupTable kOutputGroups;
static_assert(kOutputsAll <= 0xFFFF, "output groups fit the table's 16 bits");

}  // namespace

std::uint32_t output_group(PropertyIndex i) {
  return i >= 0 && i < index(CoreProperty::Count) ? kOutputGroups.group[i] : 0u;
}

void publish_output_groups(ModelImpl& m, double* v, std::uint32_t groups) {
  const std::uint32_t todo = groups & m.stale_outputs;
  if (todo == 0) return;
  if (todo & kOutputsAttitude) publish_attitude(m, v);
  if (todo & kOutputsPosition) publish_position(m, v);
  if (todo & kOutputsFlightPath) publish_flight_path(m, v);
  if (todo & kOutputsAccelerations) publish_accelerations(m, v);
  if (todo & kOutputsPilot) publish_pilot(m, v);
  if (todo & kOutputsAirspeeds) publish_airspeeds(m, v);
  if (todo & kOutputsAtmosphere) publish_atmosphere(m, v);
  if (todo & kOutputsAirExtras) publish_air_extras(m, v);
  if (todo & kOutputsCoreExtras) publish_core_extras(m, v);
  m.stale_outputs &= ~todo;
}

namespace {

// The outputs the step always writes, then the output groups `groups`; the others stale.
void publish(ModelImpl& m, double* v, const RigidDerivative* deriv, std::uint32_t groups) {
  const std::uint32_t with_core = groups & kOutputsAccelerations;  // computed by publish_core
  publish_core(m, v, deriv, with_core != 0);
  m.stale_outputs = kOutputsAll & ~with_core;
  publish_output_groups(m, v, groups);
}

}  // namespace

void publish_outputs(ModelImpl& m, double* v, const RigidDerivative* deriv) {
  // A full publication follows a state set from outside (initial conditions, trim, a new wind):
  // the tracked references start afresh.
  m.restart_tracking();
  publish(m, v, deriv, kOutputsAll);
}

void publish_step_outputs(ModelImpl& m, double* v, const RigidDerivative* deriv) {
  publish(m, v, deriv, m.every_step_outputs);
}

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
  if (impl_->def->has_propulsion) impl_->def->propulsion->set_running(values_.data(), engine, running);
}

}  // namespace fdm
