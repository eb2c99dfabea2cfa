// The rigid-body equations and their integration over one step: Euler's equations and the
// quaternion rate, the classical RK4 (attitude and rates; the closed form for position and
// velocity) and the multistep integrators. Called by Model::step() (model.cpp).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "fdm/units.hpp"
#include "kernels/kernels.hpp"
#include "log_impl.hpp"
#include "model/model_impl.hpp"

namespace fdm::internal {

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

// Steps in a row whose moment change flips sign, and the growth over them, after which a
// moment axis counts as oscillating at the step rate (a numerical mode: a physical one at half
// the step rate is not resolved by the step anyway).
constexpr int kStiffAlternations = 4;
constexpr double kStiffGrowth = 4.0;
constexpr double kStiffFloor = 1e-5;  // of the weight (N) times 1 m

// Watches the moment's change over the last step, dM, for an oscillation at the step rate that
// grows: the linear extrapolation of the moment over the step (the Adams-Bashforth-2 pattern,
// stable only while the rate damping times dt over the inertia stays below 1) amplifies a stiff
// damping moment where JSBSim's rectangular Euler for the body rates (stable below 2) damps it.
// Sets m.stiff_fallback when one axis has flipped sign kStiffAlternations steps in a row and
// grown kStiffGrowth times over them, by more than the floor. Only in flight: on the ground
// the friction is integrated as a constraint, and the multistep integrators there would change
// ground handling that agrees with JSBSim today. A few comparisons a step.
inline void watch_step_rate_oscillation(ModelImpl& m, const Eigen::Vector3d& dM) {
  // Changes below 1e-5 of the weight times a metre are rounding, not a mode (a trimmed
  // aircraft's moment alternates in its last digits).
  const double floor_nm = kStiffFloor * m.mass.mass_kg * 9.80665;
  for (int i = 0; i < 3; ++i) {
    const double d = dM[i], last = m.stiff_last_dM[i];
    if (d * last < 0.0 && std::abs(d) > floor_nm) {
      if (m.stiff_alternations[i]++ == 0) m.stiff_run_start[i] = std::abs(last);
      if (m.stiff_alternations[i] >= kStiffAlternations && std::abs(d) > kStiffGrowth * m.stiff_run_start[i] &&
          !m.stiff_fallback) {
        m.stiff_fallback = true;
        static const char* const kAxis[3] = {"roll", "pitch", "yaw"};
        log(LogLevel::Info, "the " + std::string(kAxis[i]) + " moment oscillates at the step rate and grows (t = " +
                                std::to_string(m.time_s) +
                                " s): a damping too stiff for RK4 with the extrapolated moment; flying on with "
                                "JSBSim's integrators (Euler rates and attitude, Adams-Bashforth 2 and 3)");
      }
    } else {
      m.stiff_alternations[i] = 0;
    }
  }
  m.stiff_last_dM = dM;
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
    if (!m.have_constraint_loads) watch_step_rate_oscillation(m, dM);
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
[[gnu::noinline]] bool integrate_multistep(ModelImpl& m, double dt, const IntegratorOptions& io) {
  const double t = m.time_s;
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
}  // namespace

// One step of the state; @return false when the new state is not finite.
bool integrate(ModelImpl& m) {
  const double dt = m.options.dt_s;
  bool finite;
  if (m.options.integrators.translational_rate != Integrator::RungeKutta4) {
    finite = integrate_multistep(m, dt, m.options.integrators);
  } else if (!m.stiff_fallback) {
    finite = integrate_rk4(m, dt);
  } else {
    // JSBSim's defaults (FGPropagate): rectangular Euler for the body rates and the attitude,
    // Adams-Bashforth 2 for the velocity and 3 for the position.
    static constexpr IntegratorOptions kJsbsim{Integrator::RectangularEuler, Integrator::AdamsBashforth2,
                                               Integrator::RectangularEuler, Integrator::AdamsBashforth3};
    finite = integrate_multistep(m, dt, kJsbsim);
  }
  m.previous_loads = m.loads;
  if (m.have_constraint_loads) m.previous_loads.moment_nm -= m.constraint_loads.moment_nm;
  m.have_previous_loads = true;
  return finite;
}

}  // namespace fdm::internal
