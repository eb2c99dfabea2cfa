// Propulsion: the per-step engine/thruster/fuel loop (the shaft balances, the lagged Jacobian,
// the engines' steps) and set_running's steady state. Loading <propulsion> and the engine files
// is propulsion_load.cpp.
#include "propulsion/propulsion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <system_error>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "kernels/kernels.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "propulsion/turbine.hpp"
#include "propulsion/turboprop.hpp"
#include "propulsion/rotor.hpp"

namespace fs = std::filesystem;

namespace fdm::internal {

namespace {

constexpr double kPslPsf = 2116.2166;
constexpr double kHpToFtLbfPerS = 550.0;

// The shaft equation I d(omega)/dt = Q_net(omega) is stepped by a linearised implicit Euler step,
// omega_new = omega + dt Q_net / (I - dt k), with k = dQ_net/d(omega) <= 0, which stays stable
// however small the propeller's inertia I (with JSBSim's floor, 0.001 slug*ft2, dt |k| / I
// reaches 10 or more at 120 Hz on a propeller sized for a 100 hp engine: explicit Euler, stable
// only below 2, would diverge). k is a lagged Jacobian (a modified Newton /
// Rosenbrock step with a frozen Jacobian): computed by a finite difference (a second balance at
// rpm + drpm) and kept while the quantities it depends on stay within kJacobianRelative of where
// it was computed (rpm, advance ratio, density, manifold pressure, equivalence ratio, throttle,
// blade angle; magnetos, running, cranking and boost speed exactly), and at most
// kJacobianRefreshSteps steps. The rpm the step reaches does not depend on k at its fixed point
// (Q_net = 0); k only sets how fast it is approached. A k off by a fraction e changes one step's
// rpm change by at most the fraction e (by e dt |k| / (I + dt |k|)), so the 2 % bounds keep the
// transients within about 2 % of the exact Jacobian's; in the stiff case (dt |k| >> I) the
// deviation from the balance left after a step is about e of the one before, so a 2 % stale k
// still removes 98 % of it per step (no growth, no visible oscillation). Ten steps (1/12 s at
// 120 Hz) bound what the watched quantities do not cover (temperature, speed of sound and tip
// Mach number, ram pressure): they move k by far less than 1 % in that time in any flight, and
// the refresh costs one torque-only balance per ten steps. (kJacobianRefreshSteps:
// propulsion_impl.hpp.)
constexpr double kJacobianRelative = 0.02;

AirState read_air(const double* v) {
  AirState a;
  const double rho = v[index(CoreProperty::AtmosphereRhoSlugsFt3)];
  const double p = v[index(CoreProperty::AtmospherePPsf)];
  const double t = v[index(CoreProperty::AtmosphereTR)];
  const double sound = v[index(CoreProperty::AtmosphereAFps)];
  if (rho > 0.0 && p > 0.0) {
    a.rho_slugft3 = rho;
    a.p_psf = p;
  }
  if (t > 0.0) a.t_r = t;
  if (sound > 0.0) a.a_fps = sound;
  return a;
}

// Thruster axes in body frame from the thruster pitch and yaw (roll does not turn the thrust).
struct Axes {
  Eigen::Vector3d x, y, z;
};
[[gnu::always_inline]] inline Axes thruster_axes(double pitch_rad, double yaw_rad) {
  std::uint64_t pitch_bits, yaw_bits;
  std::memcpy(&pitch_bits, &pitch_rad, sizeof pitch_bits);
  std::memcpy(&yaw_bits, &yaw_rad, sizeof yaw_bits);
  if ((pitch_bits | yaw_bits) == 0) {  // both +0.0
    // The usual unturned thruster: the general formulas below with cos 0 = 1, sin 0 = 0,
    // signed zeros included, without the trigonometric calls.
    Axes a;
    a.x = Eigen::Vector3d(1.0, 0.0, -0.0);
    a.y = Eigen::Vector3d(-0.0, 1.0, 0.0);
    a.z = Eigen::Vector3d(0.0, 0.0, 1.0);
    return a;
  }
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  Axes a;
  a.x = Eigen::Vector3d(cp * cy, cp * sy, -sp);
  a.y = Eigen::Vector3d(-sy, cy, 0.0);
  a.z = Eigen::Vector3d(sp * cy, sp * sy, cp);
  return a;
}

// The magneto switch 0..3 from its property: what clamp(lround(x), 0, 3) gave, without the
// library call. Halves round away from zero; NaN, everything below 0.5, and values beyond the
// range of long (+inf included, where lround overflowed to LONG_MIN) give 0.
int magneto_setting(double x) {
  constexpr double kLongLimit = 9223372036854775808.0;  // 2^63
  if (!(x < kLongLimit)) return 0;
  return x >= 2.5 ? 3 : x >= 1.5 ? 2 : x >= 0.5 ? 1 : 0;
}

// std::floor(x) for x >= 1 (the only tank priorities the fuel draw compares), without the
// library call: truncation is the floor there, and x >= 2^52 (+inf included) is integral already.
inline double priority_floor(double x) {
  return x < 4503599627370496.0 ? static_cast<double>(static_cast<long long>(x)) : x;
}

// Discrete engine state and controls for one evaluation of the shaft torque balance.
struct Operating {
  double throttle = 0.0, mixture = 1.0;
  int magnetos = 0;
  bool running = false, cranking = false;
  double map_pa = 101325.0, tmap_pa = 101325.0;  // manifold pressure after and before boost
  int boost_speed = 0;
  double v_axial_fps = 0.0;
  // Equivalence ratio and mixture efficiency of `mixture` at the current ambient pressure, when
  // the caller has computed them (else piston_torque computes them from `mixture`).
  bool have_mixture = false;
  double phi = 0.0, me = 0.0;
  // Settling (trim): the manifold pressure is the steady one at each rpm tried (it depends on
  // the rpm through the engine's intake impedance) instead of map_pa / tmap_pa.
  bool map_follows_rpm = false;
  double p_total_psf = 0.0;
  // Brushless DC motor: the time step its torque is made for (0: the steady torque, settling)
  double bldc_dt_s = 0.0;
};

struct Balance {
  double net_lbsft;  // at the propeller shaft: engine torque * gear - propeller torque (always set)
  double engine_q_lbsft;
  PistonOutput piston;
  PropOutput prop;
};

// Whether x has left ref by more than rel * |ref| + abs (a NaN on either side counts as moved).
[[maybe_unused]] bool moved(double x, double ref, double rel, double abs) {
  return !(std::fabs(x - ref) <= rel * std::fabs(ref) + abs);
}

// Whether any of the seven inputs the lagged Jacobian watches has moved from where it was computed
// (see kJacobianRefreshSteps): moved(x, ref, rel, abs) of each, as one test. The seven tests
// run in pairs (kernels::Pair; an eighth lane that never moves pads the last pair): the same
// subtraction, absolute value, multiplication, addition and comparison per lane as moved(), so
// the same answer for every input, NaN included (a NaN fails <= in either form).
[[gnu::always_inline]] inline bool jacobian_inputs_moved(const double* v, const EngineProps& p,
                                                         double rpm, double j, double rho,
                                                         double map_pa, double phi,
                                                         double throttle, double pitch) {
  namespace k = kernels;
  constexpr double rel = kJacobianRelative;
  const auto pair_ok = [](double x0, double x1, double r0, double r1, double rel0, double rel1,
                          double abs0, double abs1) {
    const k::Pair ref = k::make(r0, r1);
    return k::less_equal(k::abs(k::make(x0, x1) - ref),
                         k::make(rel0, rel1) * k::abs(ref) + k::make(abs0, abs1));
  };
  // (paired in EngineProps order, k_throttle ... k_rpm, so that each pair of references is
  // one load in an engine's block)
  const k::PairMask ok =
      (pair_ok(throttle, phi, v[p.k_throttle], v[p.k_phi], rel, rel, 0.005, 0.0) &
       pair_ok(map_pa, pitch, v[p.k_map], v[p.k_pitch], rel, 0.0, 0.0, 0.25)) &
      (pair_ok(j, rho, v[p.k_j], v[p.k_rho], rel, rel, 0.002, 0.0) &
       pair_ok(rpm, 0.0, v[p.k_rpm], 0.0, rel, 0.0, 1.0, 1.0));
  return !k::all(ok);
}

// The discrete part of the engine state as one number (magnetos, running, cranking, boost
// speed): the lagged Jacobian is recomputed whenever it changes.
double discrete_state(const Operating& op) {
  // the sum in integers: every term and partial sum is a small integer, exact in a double, so
  // this is the value of the sum of doubles m + 4 r + 8 c + 16 b
  return static_cast<double>(op.magnetos + (op.running ? 4 : 0) + (op.cranking ? 8 : 0) +
                             16 * op.boost_speed);
}

// With torque_only, only net_lbsft and engine_q_lbsft are meant to be read (the propeller's
// thrust is not computed).
// A non-null j_row is propeller_loads's search hint (same result).
template <int kType = -1>  // -1: e.type at run time; 0 piston, 1 electric
[[gnu::always_inline]] inline Balance shaft_balance_inline(const EngineDef& e, const AirState& air,
                                                       const Operating& op, double prop_rpm,
                                                       double pitch_deg, bool torque_only,
                                                       double* j_row) {
  Balance b;
  const double g = e.prop.gear_ratio;
  const double engine_rpm = prop_rpm * g;
  const bool piston = kType < 0 ? e.type == EngineType::Piston : kType == 0;
  if (piston) {
    double tmap = op.tmap_pa, map = op.map_pa;
    if (op.map_follows_rpm) {
      tmap = piston_tmap_target_pa(e.piston, op.throttle, air.p_psf, op.p_total_psf, engine_rpm);
      map = piston_boosted_map_pa(e.piston, tmap, engine_rpm, op.boost_speed, op.throttle);
    }
    const double phi = op.have_mixture ? op.phi : piston_equivalence_ratio(op.mixture, air.p_psf);
    const double me = op.have_mixture ? op.me : piston_mixture_efficiency(e.piston, phi);
    b.piston = piston_torque_at_mixture(e.piston, air, map, tmap, engine_rpm, phi, me, op.magnetos,
                                        op.running, op.cranking);
    b.engine_q_lbsft = b.piston.q_brake_lbsft + b.piston.q_starter_lbsft;
  } else if (e.type == EngineType::Bldc) [[unlikely]] {
    // (bldc.cpp) the motor's torque answers the propeller's: its loads first
    b.prop = propeller_loads(e.prop, air.rho_slugft3, air.a_fps, op.v_axial_fps, prop_rpm, pitch_deg,
                             false, j_row);
    const double thr = std::clamp(op.throttle, 0.0, 1.0);
    b.engine_q_lbsft = !op.running ? 0.0
                       : op.bldc_dt_s > 0.0
                           ? bldc_torque_lbsft(e.bldc, thr, prop_rpm, b.prop.torque_lbsft, e.prop.ixx_slugft2, op.bldc_dt_s)
                           : bldc_steady_torque_lbsft(e.bldc, thr, prop_rpm);
    b.net_lbsft = b.engine_q_lbsft * g - b.prop.torque_lbsft;
    return b;
  } else {
    const double p = op.running ? e.electric.power_hp * std::clamp(op.throttle, 0.0, 1.0) * kHpToFtLbfPerS : 0.0;
    b.engine_q_lbsft = p / std::max(engine_rpm * kRpmToRadS, 5.0);
  }
  b.prop = propeller_loads(e.prop, air.rho_slugft3, air.a_fps, op.v_axial_fps, prop_rpm, pitch_deg,
                           torque_only, j_row);
  b.net_lbsft = b.engine_q_lbsft * g - b.prop.torque_lbsft;
  return b;
}

// The same, out of line (the settling's bisections and the Jacobian's second balance).
[[gnu::noinline]] Balance shaft_balance(const EngineDef& e, const AirState& air,
                                        const Operating& op, double prop_rpm, double pitch_deg,
                                        bool torque_only = false, double* j_row = nullptr) {
  return shaft_balance_inline(e, air, op, prop_rpm, pitch_deg, torque_only, j_row);
}

// Steady propeller rpm at a fixed blade angle: the root of the shaft torque balance (bisection;
// the balance falls with rpm as the propeller torque grows with n^2).
double steady_prop_rpm(const EngineDef& e, const AirState& air, const Operating& op,
                       double pitch_deg) {
  double hi = e.type == EngineType::Piston ? 2.0 * e.piston.maxrpm / e.prop.gear_ratio
              : e.type == EngineType::Bldc   ? e.bldc.max_volts * e.bldc.kv_rpm_per_volt / e.prop.gear_ratio
                                             : 60000.0 / e.prop.gear_ratio;
  if (shaft_balance(e, air, op, hi, pitch_deg, true).net_lbsft > 0.0) return hi;
  // The highest root: a piston engine's power grows with rpm while its static friction does not,
  // so at very low rpm the balance is negative again; scan down from the top for the first
  // speed at which the shaft still accelerates, then bisect above it.
  constexpr int kScan = 24;
  double lo = 0.0;
  bool found = false;
  for (int k = kScan - 1; k >= 1; --k) {
    const double r = hi * k / kScan;
    if (shaft_balance(e, air, op, r, pitch_deg, true).net_lbsft > 0.0) {
      lo = r;
      hi = hi * (k + 1) / kScan;
      found = true;
      break;
    }
  }
  if (!found) {
    if (shaft_balance(e, air, op, 1.0, pitch_deg, true).net_lbsft <= 0.0) return 0.0;
    lo = 1.0;
    hi = hi / kScan;
  }
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (shaft_balance(e, air, op, mid, pitch_deg, true).net_lbsft > 0.0) lo = mid;
    else hi = mid;
    if (hi - lo < 1e-6 * hi) break;
  }
  return 0.5 * (lo + hi);
}

double clamp_pitch(const PropellerSpec& s, double pitch) {
  return std::clamp(pitch, s.min_pitch_deg, s.max_pitch_deg);
}

// (p, vb: the engine's property indices and the values they index, e.p and the value array, or
// kEngineBlockLayout and the engine's block; see EngineDef::block_base)
[[gnu::always_inline]] inline bool governed(const EngineDef& e, const EngineProps& p,
                                            const double* vb) {
  return e.thruster == ThrusterType::Propeller && e.prop.variable_pitch &&
         e.prop.max_rpm > e.prop.min_rpm && vb[p.constant_speed_mode] != 0.0 &&
         vb[p.feather] < 0.5;
}
bool governed(const EngineDef& e, const double* v) { return governed(e, e.p, v); }

[[gnu::always_inline]] inline double governor_rpm(const EngineDef& e, const EngineProps& p,
                                                  const double* vb) {
  const double adv = std::clamp(vb[p.advance], 0.0, 1.0);
  return e.prop.min_rpm + adv * (e.prop.max_rpm - e.prop.min_rpm);
}
double governor_rpm(const EngineDef& e, const double* v) { return governor_rpm(e, e.p, v); }

// Blade angle the controls command when no governor acts (fixed, feathered, or set from
// fcs/advance-pos-norm), or the current one when governed.
// gov: governed(e, v), when the caller has it.
[[gnu::always_inline]] inline double commanded_pitch(const EngineDef& e, const EngineProps& p,
                                                     const double* vb, bool gov) {
  const PropellerSpec& s = e.prop;
  if (!s.variable_pitch) return s.min_pitch_deg;
  if (vb[p.feather] >= 0.5) return s.feather_pitch_deg;
  if (gov) return clamp_pitch(s, vb[p.blade_angle]);
  return s.min_pitch_deg + std::clamp(vb[p.advance], 0.0, 1.0) * (s.max_pitch_deg - s.min_pitch_deg);
}
double commanded_pitch(const EngineDef& e, const double* v) {
  return commanded_pitch(e, e.p, v, governed(e, v));
}

// Whether a piston engine can draw fuel: the fuel is frozen (propulsion/fuel_freeze), or one of
// its feed tanks has priority >= 1 and more than its unusable fuel. Only the piston branch of the
// time step asks (the other kinds burn no fuel), so the kind is not tested; inlined there (the
// call cost more than the test).
[[gnu::always_inline]] inline bool piston_fuel_available(const PropulsionData& d, const EngineDef& e,
                                                         const double* v) {
  if (v[d.fuel_freeze] != 0.0) return true;
  for (const FuelFeed& f : e.fuel_feeds) {
    if (v[f.priority] >= 1.0 && v[f.contents] > f.unusable_lbs(v)) return true;
  }
  return false;
}

// draw_fuel's general case: rounds over the feed tanks by priority (out of line: a one-tank
// engine with fuel enough never gets here), with a short way for the usual two-tank case.
[[gnu::noinline]] double draw_fuel_rounds(const FuelFeed* begin, const FuelFeed* end, double* v,
                                          double need_lbs) {
  if (end - begin == 2) {
    // Two feed tanks at one priority the rounds accept (1 <= floor <= 1e30), each holding half
    // the need: their first round counts both (usable >= share > 0), shares the need between
    // them (share = (need - 0) / 2, exact), takes min(share, usable) = share from each
    // (drawn = 0 + share + share = need exactly: halving is exact above 1e-12) and stops there.
    const double raw0 = v[begin[0].priority], raw1 = v[begin[1].priority];
    const double share = need_lbs / 2.0;
    const double usable0 = v[begin[0].contents] - begin[0].unusable_lbs(v);
    const double usable1 = v[begin[1].contents] - begin[1].unusable_lbs(v);
    if (need_lbs > 1e-12 && raw0 >= 1.0 && raw1 >= 1.0) {
      const double pr = priority_floor(raw0);
      if (pr == priority_floor(raw1) && pr <= 1e30 && usable0 >= share && usable1 >= share) {
        v[begin[0].contents] -= share;
        v[begin[1].contents] -= share;
        return share + share;
      }
    }
  }
  double drawn = 0.0;
  for (int round = 0; round < 8 && need_lbs - drawn > 1e-12; ++round) {
    double best = 1e30;
    int count = 0;
    for (const FuelFeed* f = begin; f != end; ++f) {
      const double raw = v[f->priority];
      if (!(raw >= 1.0) || v[f->contents] <= f->unusable_lbs(v)) continue;
      const double pr = priority_floor(raw);
      if (pr < best) best = pr, count = 0;
      if (pr == best) ++count;
    }
    if (count == 0) break;
    const double share = (need_lbs - drawn) / count;
    for (const FuelFeed* f = begin; f != end; ++f) {
      const double raw = v[f->priority];
      if (!(raw >= 1.0) || priority_floor(raw) != best) continue;
      const double usable = v[f->contents] - f->unusable_lbs(v);
      if (usable <= 0.0) continue;
      const double take = std::min(share, usable);
      v[f->contents] -= take;
      drawn += take;
    }
  }
  return drawn;
}

// Draws `need_lbs` from the engine's feed tanks: the tanks of the best (lowest, >= 1) priority
// that still hold usable fuel share it equally; what they cannot give comes from the next.
// Priorities are floor(priority); below 1 (and NaN) a tank does not feed. Oxidizer tanks never
// feed an engine (EngineDef::fuel_feeds leaves them out).
// @return the amount drawn.
[[gnu::always_inline]] inline double draw_fuel(const EngineDef& e, double* v, double need_lbs) {
  const FuelFeed* const begin = e.fuel_feeds.data();
  const FuelFeed* const end = begin + e.fuel_feeds.size();
  if (end - begin == 1) {
    // One feed tank that holds the whole need (usable >= need > 1e-12, so contents > unusable)
    // at a priority the rounds below accept (1 <= floor <= 1e30, their starting "best"): they
    // take exactly the need from it in their first round (count 1, share = need - 0 = need,
    // take = min(need, usable) = need, drawn = 0 + need) and stop there.
    const double raw = v[begin->priority];
    const double usable = v[begin->contents] - begin->unusable_lbs(v);
    if (need_lbs > 1e-12 && raw >= 1.0 && priority_floor(raw) <= 1e30 && usable >= need_lbs) {
      v[begin->contents] -= need_lbs;
      return need_lbs;
    }
  }
  return draw_fuel_rounds(begin, end, v, need_lbs);
}

// Puts one engine in its steady state at the current controls and flight condition: manifold
// pressure at its target, governed blade angle, propeller rpm at the torque balance.
[[gnu::noinline]] void settle_engine(const EngineDef& e, double* v) {
  if (e.thruster == ThrusterType::Rotor) return;  // Propulsion::set_running settles rotors
  const AirState air = read_air(v);
  const Axes ax = thruster_axes(v[e.p.pitch_angle], v[e.p.yaw_angle]);
  const Eigen::Vector3d uvw(v[index(CoreProperty::VelocitiesUAeroFps)],
                            v[index(CoreProperty::VelocitiesVAeroFps)],
                            v[index(CoreProperty::VelocitiesWAeroFps)]);
  Operating op;
  op.throttle = v[e.p.throttle];
  op.mixture = std::clamp(v[e.p.mixture], 0.0, 1.0);
  op.magnetos = static_cast<int>(std::clamp(std::lround(v[e.p.magneto]), 0L, 3L));
  op.running = v[e.p.running] != 0.0;
  op.cranking = v[e.p.cranking] != 0.0;
  op.v_axial_fps = uvw.dot(ax.x);
  op.p_total_psf = v[index(CoreProperty::PropulsionPtLbsSqft)];
  if (e.type == EngineType::Piston) {
    // the boost speed the automatic switching settles on at this ambient pressure
    int speed = static_cast<int>(v[e.p.boost_speed]);
    for (int k = 0; k < 3; ++k) speed = piston_boost_speed(e.piston, speed, air.p_psf);
    op.boost_speed = speed;
    v[e.p.boost_speed] = speed;
    op.phi = piston_equivalence_ratio(op.mixture, air.p_psf);
    op.me = piston_mixture_efficiency(e.piston, op.phi);
    op.have_mixture = true;
  }
  // the steady manifold pressure at the engine rpm found below
  const auto set_map = [&](double engine_rpm) {
    if (e.type != EngineType::Piston) return;
    op.tmap_pa = piston_tmap_target_pa(e.piston, op.throttle, air.p_psf, op.p_total_psf, engine_rpm);
    op.map_pa = piston_boosted_map_pa(e.piston, op.tmap_pa, engine_rpm, op.boost_speed, op.throttle);
    v[e.p.tmap_pa] = op.tmap_pa;
    v[e.p.map_pa] = op.map_pa;
    v[e.p.map_inhg] = op.map_pa / units::kInHgToPa;
  };
  if (e.thruster == ThrusterType::Direct) {
    if (e.type == EngineType::Piston) {
      const double rpm = op.running ? e.piston.idlerpm + std::clamp(op.throttle, 0.0, 1.0) *
                                                             (e.piston.maxrpm - e.piston.idlerpm)
                                    : 0.0;
      v[e.p.engine_rpm] = rpm;
      set_map(rpm);
    }
    return;
  }
  op.map_follows_rpm = e.type == EngineType::Piston;
  double pitch = commanded_pitch(e, v);
  // A stopped piston engine whose propeller is at rest stays at rest (JSBSim 2020.3: its static
  // friction holds the propeller against any airflow, so its steady state is rest)
  const bool held = e.type == EngineType::Piston && !op.running && !op.cranking &&
                    !(v[e.p.propeller_rpm] > 0.0);
  double rpm = held ? 0.0 : steady_prop_rpm(e, air, op, pitch);
  if (!held && governed(e, v)) {
    const double target = governor_rpm(e, v);
    double lo = e.prop.min_pitch_deg, hi = e.prop.max_pitch_deg;
    if (steady_prop_rpm(e, air, op, lo) <= target) {
      pitch = lo;  // cannot reach the set speed even at fine pitch
    } else if (steady_prop_rpm(e, air, op, hi) >= target) {
      pitch = hi;
    } else {
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (steady_prop_rpm(e, air, op, mid) > target) lo = mid;
        else hi = mid;
      }
      pitch = 0.5 * (lo + hi);
    }
    rpm = steady_prop_rpm(e, air, op, pitch);
  }
  v[e.p.blade_angle] = pitch;
  v[e.p.propeller_rpm] = rpm;
  v[e.p.engine_rpm] = rpm * e.prop.gear_ratio;
  // in balance: the next step starts from this rpm, with a new Jacobian
  v[e.p.rpm_next] = rpm;
  v[e.p.rpm_published] = rpm;
  v[e.p.k_age] = kJacobianRefreshSteps;
  set_map(rpm * e.prop.gear_ratio);
}

}  // namespace

[[gnu::noinline, gnu::cold]] void apply_running(const PropulsionData& d, double* v, int i, bool running,
                                                bool keep_mixture_command, bool initial_condition) {
  const EngineDef& e = d.engines[static_cast<std::size_t>(i)];
  if (e.type == EngineType::Turbine || e.type == EngineType::Turboprop) {
    turbine_set_running(e, v, running);
    return;
  }
  if (e.type == EngineType::Electric || e.type == EngineType::Bldc) {
    // An electric motor runs from the start; stopping it (a failure) cuts its power.
    v[e.p.running] = running ? 1.0 : 0.0;
  } else if (e.type == EngineType::Rocket) {
    v[e.p.running] = running ? 1.0 : 0.0;
    if (running) rocket_init_running(e, v, read_air(v).p_psf);  // rocket.cpp: a solid motor ignites
  } else if (running) {
    // as JSBSim's init `running`: mixture set for the altitude (the rated equivalence ratio,
    // full rich at sea level)
    const double mixture = std::clamp(read_air(v).p_psf / kPslPsf, 0.05, 1.0);
    v[e.p.mixture] = mixture;
    if (!keep_mixture_command) v[e.p.mixture_cmd] = mixture;
    v[e.p.magneto] = 3.0;
    v[e.p.starter] = 0.0;
    v[e.p.cranking] = 0.0;
    v[e.p.cutoff] = 0.0;
    v[e.p.running] = 1.0;
    v[e.p.starved] = 0.0;
    if (initial_condition && e.type == EngineType::Piston && e.thruster == ThrusterType::Propeller) {
      // An initial condition's start: JSBSim's InitRunning finds the engine's steady state at
      // full throttle (whatever the throttle then reads), and no settling follows it before the
      // first time step (measured with the 2020.3 binary: our light aircraft at 80 kt starts at
      // 2335 rpm with its throttle at 0)
      const double throttle = v[e.p.throttle];
      v[e.p.throttle] = 1.0;
      settle_engine(e, v);
      v[e.p.throttle] = throttle;
      v[e.p.init_hold] = 1.0;
    } else {
      settle_engine(e, v);
    }
    if (e.rotor && e.type == EngineType::Piston) start_rotor_at(e, v, 2.0 * e.piston.idlerpm);
    // JSBSim starts a running piston engine's propeller at no less than twice the idle rpm (at
    // the engine), whatever the controls say: settled at idle throttle, a constant-speed
    // propeller could sit below the 80 % of idle at which the engine stops on the first step.
    if (e.type == EngineType::Piston && e.thruster == ThrusterType::Propeller && e.prop.gear_ratio > 0.0) {
      const double start_rpm = 2.0 * e.piston.idlerpm / e.prop.gear_ratio;
      if (v[e.p.propeller_rpm] < start_rpm) {
        v[e.p.propeller_rpm] = start_rpm;
        v[e.p.engine_rpm] = start_rpm * e.prop.gear_ratio;
        v[e.p.rpm_next] = start_rpm;
        v[e.p.rpm_published] = start_rpm;
      }
    }
  } else {
    v[e.p.magneto] = 0.0;
    v[e.p.running] = 0.0;
  }
  v[e.p.set_running] = v[e.p.running];
  v[e.p.running_seen] = v[e.p.running];
}


AirState read_propulsion_air(const double* v) { return read_air(v); }

// The engine half of a rotor engine's step (rotor.cpp steps the rotor and the transmission): the
// piston engine's rules and model as engine_step applies them to a propeller's engine, at the
// transmission's engine speed; JSBSim's rules at any step, a zero one included (its RunIC
// evaluation): the manifold pressure lag holds at dt = 0, the engine stops below 80 % of idle.
double engine_shaft_power_ftlbps(const PropulsionData& d, std::size_t ei, double* v,
                                 const AirState& air, double engine_rpm, double dt, bool burn_fuel) {
  const EngineDef& e = d.engines[ei];
  const EngineProps& p = e.p;
  if (v[p.set_running] != v[p.running_seen]) {
    apply_running(d, v, static_cast<int>(ei), v[p.set_running] != 0.0, true);
  }
  const double throttle = std::clamp(v[p.throttle], 0.0, 1.0);
  double power_hp = 0.0, fuel_pph = 0.0;
  if (e.type == EngineType::Piston) {
    const PistonSpec& s = e.piston;
    const double mixture = std::clamp(v[p.mixture], 0.0, 1.0);
    const int magnetos = magneto_setting(v[p.magneto]);
    const bool fuel = piston_fuel_available(d, e, v) && v[p.cutoff] == 0.0;
    const double phi = piston_equivalence_ratio(mixture, air.p_psf);
    const double me = piston_mixture_efficiency(s, phi, v[p.mixture_row]);
    const bool spark = magnetos != 0;
    const bool cranking = v[p.starter] != 0.0;
    const bool fuel_flows = fuel && phi > 0.0;
    bool running = v[p.running] != 0.0;
    if (running && (!spark || !fuel_flows || engine_rpm < 0.8 * s.idlerpm)) running = false;
    if (!running && spark && fuel_flows && engine_rpm > 0.8 * s.idlerpm) running = true;
    const int boost_speed = piston_boost_speed(s, static_cast<int>(v[p.boost_speed]), air.p_psf);
    const double target = piston_tmap_target_pa(s, throttle, air.p_psf,
                                                v[index(CoreProperty::PropulsionPtLbsSqft)], engine_rpm);
    double tmap = v[p.tmap_pa];
    if (s.man_press_lag_s <= dt) tmap = target;
    else tmap += (target - tmap) * dt / s.man_press_lag_s;
    const double map = piston_boosted_map_pa(s, tmap, engine_rpm, boost_speed, throttle);
    const PistonOutput po = piston_torque_at_mixture(s, air, map, tmap, engine_rpm, phi, me, magnetos,
                                                     running, cranking);
    power_hp = po.power_hp;
    fuel_pph = po.fuel_pph;
    // JSBSim stops an engine whose indicated power falls below 1/8 hp (after this step's power)
    if (running && po.indicated_hp < 0.125) running = false;
    v[p.running] = running ? 1.0 : 0.0;
    v[p.cranking] = cranking ? 1.0 : 0.0;
    v[p.starved] = fuel ? 0.0 : 1.0;
    v[p.tmap_pa] = tmap;
    v[p.map_pa] = map;
    v[p.map_inhg] = map / units::kInHgToPa;
    v[p.boost_speed] = boost_speed;
  } else if (e.type == EngineType::Electric) {
    power_hp = v[p.running] != 0.0 ? e.electric.power_hp * throttle : 0.0;
    v[p.cranking] = 0.0;
    v[p.starved] = 0.0;
  }
  const double fuel_pps = fuel_pph / 3600.0;
  if (burn_fuel && fuel_pps > 0.0 && v[d.fuel_freeze] == 0.0) {
    const double need = fuel_pps * dt;
    const double got = draw_fuel(e, v, need);
    v[p.fuel_used_lbs] += got;
    if (got < 0.999 * need) v[p.starved] = 1.0;
  }
  v[p.fuel_flow_pps] = fuel_pps;
  v[p.fuel_flow_gph] = fuel_pps * e.gph_per_pps;
  v[p.power_hp] = power_hp;
  v[p.set_running] = v[p.running];
  v[p.running_seen] = v[p.running];
  return power_hp * kHpToFtLbfPerS;
}

// ---------------------------------------------------------------------------------------------
// Stepping

namespace {

// The lagged Jacobian's refresh (see kJacobianRefreshSteps): a second, torque-only balance at
// rpm + drpm; stores k and the inputs it was computed at. Out of line: at most one step in ten.
// (air and op by value: copies made on this path only; measured no different from references)
[[gnu::noinline]] double refresh_jacobian(const EngineDef& e, const AirState air,
                                          const Operating op, double prop_rpm, double pitch,
                                          double net_lbsft, double j, double state, double* v) {
  const EngineProps& p = e.p;
  const double drpm = std::max(1.0, 1e-3 * prop_rpm);
  // a copy of the search hint: the hint property keeps the main lookup's row
  double row_guess = v[p.j_row];
  const Balance b1 = shaft_balance(e, air, op, prop_rpm + drpm, pitch, true, &row_guess);
  const double k = std::min(0.0, (b1.net_lbsft - net_lbsft) / (drpm * kRpmToRadS));
  v[p.shaft_k] = k;
  v[p.k_age] = 0.0;
  v[p.k_state] = state;
  v[p.k_rpm] = prop_rpm;
  v[p.k_j] = j;
  v[p.k_rho] = air.rho_slugft3;
  v[p.k_map] = op.map_pa;
  v[p.k_phi] = op.phi;
  v[p.k_throttle] = op.throttle;
  v[p.k_pitch] = pitch;
  return k;
}

// Copies a written global magneto/starter/cutoff command to every engine and resets it to
// "no command" (rare: out of the step's code).
[[gnu::noinline, gnu::cold]] void apply_global_commands(const PropulsionData& d, double* v) {
  const PropertyIndex globals[3] = {d.magneto_cmd, d.starter_cmd, d.cutoff_cmd};
  for (int g = 0; g < 3; ++g) {
    const double cmd = v[globals[g]];
    if (cmd == kNoCommand) continue;
    for (const EngineDef& e : d.engines) {
      v[g == 0 ? e.p.magneto : g == 1 ? e.p.starter : e.p.cutoff] = cmd;
    }
    v[globals[g]] = kNoCommand;
  }
}

// What every engine of a step reads of the flight condition.
struct StepEnv {
  AirState air;
  Eigen::Vector3d uvw, pqr_i, cg_in;
  double dt_s;
  bool trimming = false;  // StepContext::trimming (read by the rotors' settling only)
};

// One engine and its thruster for one step (the body of Propulsion::run's engine loop), for one
// engine kind, thruster kind and mode (kSettle: trimming or dt == 0), so that no branch on
// them is left in the step; run() picks the instantiation per engine. The arithmetic is the
// general loop's, unchanged.
template <bool kPiston, bool kProp, bool kSettle, bool kBlock = false>
[[gnu::always_inline]] inline void engine_step(const PropulsionData& d, std::size_t ei, double* v,
                                               const StepEnv& env, Eigen::Vector3d& force,
                                               Eigen::Vector3d& moment) {
  const double dt = env.dt_s;
  const AirState& air = env.air;
  const Eigen::Vector3d& uvw = env.uvw;
  const Eigen::Vector3d& pqr_i = env.pqr_i;
  const Eigen::Vector3d& cg_in = env.cg_in;
  const EngineDef& e = d.engines[ei];
  // kBlock: the engine's properties are one block (EngineDef::block_base), addressed from its
  // base with the constant offsets of kEngineBlockLayout: the same values as v[e.p.x], without
  // loading each index. Else v[e.p.x].
  const EngineProps& p = kBlock ? kEngineBlockLayout : e.p;
  double* const vb = kBlock ? v + e.block_base : v;
  // A written engine[i]/set-running starts or stops the engine now.
  if (vb[p.set_running] != vb[p.running_seen]) {
    apply_running(d, v, static_cast<int>(ei), vb[p.set_running] != 0.0, true);
  }
  // the settling pass right after an initial condition's start keeps the engine's state
  // (EngineProps::init_hold); a trim or a time step settles or steps it as usual
  const bool hold = kSettle && kPiston && kProp && vb[p.init_hold] != 0.0 && !env.trimming;
  const Axes ax = thruster_axes(vb[p.pitch_angle], vb[p.yaw_angle]);
  const double v_axial = uvw.dot(ax.x);
  // The propeller rpm of this step: the one the previous step advanced the shaft to, unless
  // propeller-rpm was written since it was published (then the written value).
  constexpr bool propeller = kProp;
  const double step_rpm = propeller && vb[p.propeller_rpm] == vb[p.rpm_published]
                              ? vb[p.rpm_next]
                              : vb[p.propeller_rpm];

  Operating op;
  op.throttle = std::clamp(vb[p.throttle], 0.0, 1.0);
  op.mixture = std::clamp(vb[p.mixture], 0.0, 1.0);
  op.magnetos = magneto_setting(vb[p.magneto]);
  op.v_axial_fps = v_axial;
  op.bldc_dt_s = kSettle ? 0.0 : dt;  // (read by a brushless DC motor only)

  // --- engine state machine (piston)
  if (kPiston) {
    const PistonSpec& s = e.piston;
    const bool fuel = piston_fuel_available(d, e, v) && vb[p.cutoff] == 0.0;
    const bool spark = op.magnetos != 0;
    op.phi = piston_equivalence_ratio(op.mixture, air.p_psf);
    op.me = piston_mixture_efficiency(s, op.phi, vb[p.mixture_row]);
    op.have_mixture = true;
    const double rpm_now = propeller && !kSettle ? step_rpm * e.prop.gear_ratio : vb[p.engine_rpm];
    bool running = vb[p.running] != 0.0;
    const bool cranking = vb[p.starter] != 0.0;
    // JSBSim's rules: the engine stops without spark or fuel or below 80 % of <idlerpm>
    // (and, below, when its indicated power falls under 1/8 hp); it fires with spark and fuel
    // above 80 % of <idlerpm>, windmilling or on the starter. While settling (trim) a running
    // engine is kept running whatever its speed, as JSBSim's trim restarts its engines, so
    // that the throttle keeps its effect; the time steps after the trim apply the rules.
    const bool fuel_flows = fuel && op.phi > 0.0;
    if (running && (!spark || !fuel_flows || (!kSettle && rpm_now < 0.8 * s.idlerpm))) running = false;
    if (!running && spark && fuel_flows && rpm_now > 0.8 * s.idlerpm) running = true;
    vb[p.running] = running ? 1.0 : 0.0;
    vb[p.cranking] = cranking ? 1.0 : 0.0;
    vb[p.starved] = fuel ? 0.0 : 1.0;
    op.running = running;
    op.cranking = cranking;
    op.boost_speed = piston_boost_speed(s, static_cast<int>(vb[p.boost_speed]), air.p_psf);
    // at the current engine speed (the direct thruster's engine runs at its throttle rpm)
    const double map_rpm = !kProp && running
                               ? s.idlerpm + op.throttle * (s.maxrpm - s.idlerpm)
                               : rpm_now;
    const double target = piston_tmap_target_pa(s, op.throttle, air.p_psf,
                                                v[index(CoreProperty::PropulsionPtLbsSqft)], map_rpm);
    // JSBSim's lag: an Euler step of the first-order lag, the whole way when the lag is
    // shorter than the step
    double tmap = vb[p.tmap_pa];
    if (hold) [[unlikely]] {
      // (kept)
    } else if (kSettle || s.man_press_lag_s <= dt) {
      tmap = target;
    } else {
      tmap += (target - tmap) * dt / s.man_press_lag_s;
    }
    const double map = piston_boosted_map_pa(s, tmap, map_rpm, op.boost_speed, op.throttle);
    vb[p.tmap_pa] = tmap;
    vb[p.map_pa] = map;
    vb[p.map_inhg] = map / units::kInHgToPa;
    vb[p.boost_speed] = op.boost_speed;
    op.tmap_pa = tmap;
    op.map_pa = map;
  } else {
    op.running = vb[p.running] != 0.0;
    vb[p.cranking] = 0.0;
    vb[p.starved] = 0.0;
  }

  double thrust = 0.0, prop_torque_lbsft = 0.0, engine_power_hp = 0.0, fuel_pph = 0.0;
  double prop_rpm = 0.0, engine_q = 0.0;
  if (kProp) {
    const PropellerSpec& s = e.prop;
    double pitch;
    if (kSettle) {
      vb[p.running_seen] = vb[p.running];
      if (!hold) settle_engine(e, v);
      pitch = vb[p.blade_angle];
      prop_rpm = vb[p.propeller_rpm];
      op.tmap_pa = vb[p.tmap_pa];  // the steady values at that rpm
      op.map_pa = vb[p.map_pa];
    } else {
      prop_rpm = std::max(0.0, step_rpm);
      const bool gov = governed(e, p, vb);
      pitch = commanded_pitch(e, p, vb, gov);
      if (gov && prop_rpm > 200.0) {
        // JSBSim's governor: blade angle rate 1 deg/s per rpm of error
        pitch = clamp_pitch(s, pitch + dt * (prop_rpm - governor_rpm(e, p, vb)));
      }
    }
    vb[p.blade_angle] = pitch;
    // The one full evaluation of the step, at the step's rpm: as JSBSim, the thrust, torques,
    // power and fuel flow of this step are those at the rpm the shaft has at its start, and
    // that rpm is what propeller-rpm and engine-rpm publish with them (so the published
    // thrust, torque, advance ratio, gyroscopic moment and rpm belong together); the shaft
    // is then advanced from its net torque, and the step after starts from the new rpm
    // (kept in internal/rpm-next).
    const Balance b = shaft_balance_inline<kPiston ? 0 : 1>(e, air, op, prop_rpm, pitch, false, &vb[p.j_row]);
    if (kSettle) {
      vb[p.rpm_next] = prop_rpm;
    } else {
      // Implicit Euler on the shaft, I d(omega)/dt = Q_net(omega) linearised, with the lagged
      // Jacobian k (see kJacobianRefreshSteps): recomputed from a second, torque-only balance
      // at rpm + drpm only when it may be stale.
      double evaluations = 1.0;
      double k = vb[p.shaft_k];
      const double state = discrete_state(op);
      if (!kPiston && e.type == EngineType::Bldc) [[unlikely]] {
        k = 0.0;  // a brushless motor's torque is JSBSim's for one explicit step (bldc.hpp)
      } else if (!(vb[p.k_age] < kJacobianRefreshSteps) || vb[p.k_state] != state ||
                 jacobian_inputs_moved(vb, p, prop_rpm, b.prop.j, air.rho_slugft3, op.map_pa, op.phi,
                                       op.throttle, pitch)) {
        k = refresh_jacobian(e, air, op, prop_rpm, pitch, b.net_lbsft, b.prop.j, state, v);
        evaluations += 1.0;
      }
      vb[p.k_age] += 1.0;
      vb[p.shaft_evaluations] += evaluations;
      const double omega = prop_rpm * kRpmToRadS;
      double omega_new = omega + dt * b.net_lbsft / (s.ixx_slugft2 - dt * k);
      if (!(omega_new > 0.0)) omega_new = 0.0;
      vb[p.rpm_next] = omega_new / kRpmToRadS;
    }
    thrust = b.prop.thrust_lbs;
    prop_torque_lbsft = b.prop.torque_lbsft;
    engine_q = b.engine_q_lbsft;
    const double engine_rpm = prop_rpm * s.gear_ratio;
    if (kPiston) {
      engine_power_hp = b.piston.power_hp;
      fuel_pph = b.piston.fuel_pph;
      // JSBSim stops an engine whose indicated power falls below 1/8 hp
      if (!kSettle && op.running && b.piston.indicated_hp < 0.125) vb[p.running] = 0.0;
    } else if (e.type == EngineType::Bldc) [[unlikely]] {
      // JSBSim's: the motor's torque at the shaft speed (at least 1e-4 rpm), and its current
      engine_power_hp = 2.0 * units::kPi * std::max(prop_rpm, 0.0001) * engine_q / 60.0 / kHpToFtLbfPerS;
      v[e.bldc.current] = bldc_current_a(e.bldc, std::fabs(b.prop.torque_lbsft));
    } else {
      engine_power_hp = op.running ? e.electric.power_hp * op.throttle : 0.0;
    }
    vb[p.propeller_rpm] = prop_rpm;
    vb[p.rpm_published] = prop_rpm;
    vb[p.engine_rpm] = engine_rpm;
    vb[p.advance_ratio] = b.prop.j;
    vb[p.thrust_coefficient] = b.prop.ct;
    vb[p.power_coefficient] = b.prop.cp;
    vb[p.helical_tip_mach] = b.prop.tip_mach;
    vb[p.prop_torque] = b.prop.torque_lbsft;
    vb[p.prop_power] = b.prop.power_ftlbps;
    // induced velocity from momentum theory, signs handled as JSBSim does: V|V| + 2 T / (rho A)
    // under the root, and where the slipstream would flow against the airspeed (momentum
    // theory no longer holds) the total V + 2 v_i saturates at 0
    const double sum =
        v_axial * std::fabs(v_axial) + 2.0 * thrust / (air.rho_slugft3 * e.disk_area_ft2);
    double vi = sum > 0.0 ? 0.5 * (-v_axial + std::sqrt(sum)) : 0.5 * (-v_axial - std::sqrt(-sum));
    if ((v_axial + 2.0 * vi) * v_axial < 0.0) vi = -0.5 * v_axial;
    vb[p.induced_velocity] = vi;
  } else {
    // Direct thruster: JSBSim passes the engine's power (ft*lbf/s) through as thrust (lbs).
    double engine_rpm = 0.0;
    if (kPiston) {
      const PistonSpec& s = e.piston;
      engine_rpm = op.running ? s.idlerpm + op.throttle * (s.maxrpm - s.idlerpm) : 0.0;
      const PistonOutput po = piston_torque_at_mixture(s, air, op.map_pa, op.tmap_pa, engine_rpm,
                                                       op.phi, op.me, op.magnetos, op.running,
                                                       op.cranking);
      engine_power_hp = po.power_hp;
      engine_q = po.q_brake_lbsft;
      fuel_pph = po.fuel_pph;
    } else {
      engine_power_hp = op.running ? e.electric.power_hp * op.throttle : 0.0;
    }
    thrust = std::max(0.0, engine_power_hp) * kHpToFtLbfPerS * std::cos(vb[p.reverser_angle]);
    vb[p.engine_rpm] = engine_rpm;
  }

  // --- fuel
  double fuel_pps = fuel_pph / 3600.0;
  if (!kSettle && fuel_pps > 0.0) {
    const double need = fuel_pps * dt;
    if (v[d.fuel_freeze] == 0.0) {
      const double got = draw_fuel(e, v, need);
      vb[p.fuel_used_lbs] += got;
      if (got < 0.999 * need) vb[p.starved] = 1.0;
    }
  }
  vb[p.fuel_flow_pps] = fuel_pps;
  vb[p.fuel_flow_gph] = fuel_pps * e.gph_per_pps;
  vb[p.power_hp] = engine_power_hp;
  vb[p.torque_lbsft] = engine_q;
  vb[p.thrust_lbs] = thrust;
  vb[p.set_running] = vb[p.running];
  vb[p.running_seen] = vb[p.running];
  if (kPiston && kProp && !hold) vb[p.init_hold] = 0.0;

  // --- loads
  const Eigen::Vector3d f = thrust * ax.x;
  Eigen::Vector3d at = e.thruster_location_in;
  if (e.p_factor_applies) {
    const double vt = uvw.dot(ax.y), wt = uvw.dot(ax.z);
    const double tangential = std::hypot(vt, wt);
    if (tangential > 1e-4) {
      const double angle = std::atan2(tangential, v_axial);
      const double factor = e.sense * e.p_factor * angle / tangential;
      at.y() += factor * wt;
      at.z() += factor * vt;
    }
  }
  const Eigen::Vector3d arm_ft((cg_in.x() - at.x()) / 12.0, (at.y() - cg_in.y()) / 12.0,
                               (cg_in.z() - at.z()) / 12.0);
  Eigen::Vector3d m = arm_ft.cross(f);
  if (kProp) {
    // reaction of the propeller's aerodynamic torque (JSBSim's: the absorbed torque)
    m += -e.sense * prop_torque_lbsft * ax.x;
    // gyroscopic moment of the spinning propeller: H x omega; JSBSim's legacy sign (omega x H)
    // for propeller files of version <= 1.0, so that they fly as in JSBSim
    const Eigen::Vector3d h = (prop_rpm * e.spin_momentum_per_rpm) * ax.x;
    m += e.prop.legacy_gyro_sign ? pqr_i.cross(h) : h.cross(pqr_i);
  }
  force += f;
  moment += m;
}

// The instantiations run() steps with, one per engine kind and thruster kind (inlined there:
// a call boundary costs more than it saves; a normal step runs one of them per engine, so the
// others never enter the instruction cache).
template <bool kPiston, bool kProp>
[[gnu::always_inline]] inline void engine_step_timed(const PropulsionData& d, std::size_t ei, double* v,
                                         const StepEnv& env, Eigen::Vector3d& force,
                                         Eigen::Vector3d& moment) {
  engine_step<kPiston, kProp, false, true>(d, ei, v, env, force, moment);
}

// An engine with a <rotor> thruster (rotor.cpp), with what the rotor reads of the flight
// condition. Out of line: only helicopters come here (their engines are never one block).
[[gnu::noinline]] void step_rotor_engine(const PropulsionData& d, std::size_t ei, double* v,
                                         const StepEnv& env, bool settle, Eigen::Vector3d& force,
                                         Eigen::Vector3d& moment) {
  RotorInputs in;
  in.rho_slugft3 = env.air.rho_slugft3;
  in.uvw_aero_fps = env.uvw;
  in.pqr_aero_rad_s = Eigen::Vector3d(v[index(CoreProperty::VelocitiesPAeroRadSec)],
                                      v[index(CoreProperty::VelocitiesQAeroRadSec)],
                                      v[index(CoreProperty::VelocitiesRAeroRadSec)]);
  in.cg_in = env.cg_in;
  rotor_engine_step(d, ei, v, env.air, in, env.dt_s, settle, env.trimming, true, force, moment);
}

// Every engine through its indices (e.p), each with the body of its kind; kSettle: the
// settling pass (trim, dt == 0) rather than a time step.
template <bool kSettle>
[[gnu::always_inline]] inline void step_each_engine(const PropulsionData& d, double* v, const StepEnv& env,
                                                    Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  for (std::size_t ei = 0; ei < d.engines.size(); ++ei) {
    const EngineDef& e = d.engines[ei];
    if (e.thruster == ThrusterType::Rotor) [[unlikely]] {
      step_rotor_engine(d, ei, v, env, kSettle, force, moment);
      continue;
    }
    if (e.type == EngineType::Rocket) {  // rocket.cpp
      rocket_step(d, e, v, env.air.p_psf, env.cg_in, env.dt_s, kSettle, force, moment);
      continue;
    }
    if (e.type == EngineType::Turbine || e.type == EngineType::Turboprop) continue;  // turbines: run()
    const bool piston = e.type == EngineType::Piston;
    const bool prop = e.thruster == ThrusterType::Propeller;
    if (piston && prop) engine_step<true, true, kSettle>(d, ei, v, env, force, moment);
    else if (piston) engine_step<true, false, kSettle>(d, ei, v, env, force, moment);
    else if (prop) engine_step<false, true, kSettle>(d, ei, v, env, force, moment);
    else engine_step<false, false, kSettle>(d, ei, v, env, force, moment);
  }
}

// The time step of an aircraft with an engine whose properties are not one block (another part
// of the aircraft named one of them before the propulsion loaded): the same bodies, indexing
// through e.p; out of the usual step's code.
[[gnu::noinline, gnu::cold]] void step_engines_indexed(const PropulsionData& d, double* v,
                                                       const StepEnv& env, Eigen::Vector3d& force,
                                                       Eigen::Vector3d& moment) {
  step_each_engine<false>(d, v, env, force, moment);
  if (d.has_rotor) rotor_settle_pending(d, v);
}

// The settling (trim, dt == 0) pass over every engine: out of the time step's code.
[[gnu::noinline, gnu::cold]] void settle_engines(const PropulsionData& d, double* v,
                                                 const StepEnv& env, Eigen::Vector3d& force,
                                                 Eigen::Vector3d& moment) {
  step_each_engine<true>(d, v, env, force, moment);
}

// The turbine-family engines of a step (turbine.cpp, turboprop.cpp): out of the piston and
// electric step's code.
[[gnu::noinline]] void step_turbines(const PropulsionData& d, double* v, const StepContext& ctx,
                                     bool settle, const AirState& air, const Eigen::Vector3d& uvw,
                                     const Eigen::Vector3d& cg_in, Eigen::Vector3d& force,
                                     Eigen::Vector3d& moment) {
  TurbineEnv env;
  env.dt_s = ctx.dt_s;
  env.settle = settle;
  env.trimming = ctx.trimming;
  env.qbar_psf = v[index(CoreProperty::AeroQbarPsf)];
  const double mach = v[index(CoreProperty::VelocitiesMach)];
  // JSBSim's total air temperature, T (1 + 0.2 M^2), in degC
  env.tat_c = (air.t_r * (1.0 + 0.2 * mach * mach) - 491.67) / 1.8;
  const double rho_sl = v[index(CoreProperty::AtmosphereRhoSlSlugsFt3)];
  env.density_ratio = rho_sl > 0.0 ? air.rho_slugft3 / rho_sl : 1.0;
  env.t_r = air.t_r;
  env.uvw = uvw;
  env.cg_in = cg_in;
  env.rng = ctx.rng;
  step_turbine_engines(d, v, env, force, moment);
}

}  // namespace

void Propulsion::run(StepContext& ctx, Eigen::Vector3d& force_body_lbf,
                     Eigen::Vector3d& moment_body_lbsft) const {
  const PropulsionData& d = *data_;
  double* v = ctx.values;
  const double dt = ctx.dt_s;
  const bool settle = ctx.trimming || !(dt > 0.0);
  force_body_lbf.setZero();
  moment_body_lbsft.setZero();

  // Global commands (JSBSim's setters): a written value is copied to every engine, then the
  // property reads "no command" (-1) again so the next write is seen even if it repeats.
  // (compared as bit patterns: only -1.0 itself has the pattern of -1.0, so "all three are the
  // pattern" is "all three == -1.0"; anything else, NaN included, takes the comparisons below)
  std::uint64_t cmd_bits[3];
  std::memcpy(&cmd_bits[0], &v[d.magneto_cmd], sizeof(std::uint64_t));
  std::memcpy(&cmd_bits[1], &v[d.starter_cmd], sizeof(std::uint64_t));
  std::memcpy(&cmd_bits[2], &v[d.cutoff_cmd], sizeof(std::uint64_t));
  constexpr std::uint64_t kNoCommandBits = 0xBFF0000000000000ull;  // -1.0
  if (((cmd_bits[0] ^ kNoCommandBits) | (cmd_bits[1] ^ kNoCommandBits) |
       (cmd_bits[2] ^ kNoCommandBits)) != 0) {
    apply_global_commands(d, v);
  }
  if (v[d.set_running] != kSetRunningIdle) {
    const double req = v[d.set_running];
    v[d.set_running] = kSetRunningIdle;
    if (req == -1.0) set_running(v, -1, true, true);
    else if (req >= 0.0 && req == std::floor(req)) set_running(v, static_cast<int>(req), true, true);
  }

  const AirState air = read_air(v);
  const Eigen::Vector3d uvw(v[index(CoreProperty::VelocitiesUAeroFps)],
                            v[index(CoreProperty::VelocitiesVAeroFps)],
                            v[index(CoreProperty::VelocitiesWAeroFps)]);
  const Eigen::Vector3d pqr_i(v[index(CoreProperty::VelocitiesPiRadSec)],
                              v[index(CoreProperty::VelocitiesQiRadSec)],
                              v[index(CoreProperty::VelocitiesRiRadSec)]);
  const Eigen::Vector3d cg_in(v[index(CoreProperty::InertiaCgXIn)], v[index(CoreProperty::InertiaCgYIn)],
                              v[index(CoreProperty::InertiaCgZIn)]);

  const StepEnv env{air, uvw, pqr_i, cg_in, dt, ctx.trimming};
  if (settle) {
    settle_engines(d, v, env, force_body_lbf, moment_body_lbsft);
  } else if (!d.engine_blocks) {
    step_engines_indexed(d, v, env, force_body_lbf, moment_body_lbsft);
  } else {
    for (std::size_t ei = 0; ei < d.engines.size(); ++ei) {
      const EngineDef& e = d.engines[ei];
      if (e.type == EngineType::Piston) {
        if (e.thruster == ThrusterType::Propeller) engine_step_timed<true, true>(d, ei, v, env, force_body_lbf, moment_body_lbsft);
        else engine_step_timed<true, false>(d, ei, v, env, force_body_lbf, moment_body_lbsft);
      } else if (e.type == EngineType::Rocket) {  // rocket.cpp
        rocket_step(d, e, v, air.p_psf, cg_in, dt, false, force_body_lbf, moment_body_lbsft);
      } else if (e.type == EngineType::Electric || e.type == EngineType::Bldc) {
        if (e.thruster == ThrusterType::Propeller) engine_step_timed<false, true>(d, ei, v, env, force_body_lbf, moment_body_lbsft);
        else engine_step_timed<false, false>(d, ei, v, env, force_body_lbf, moment_body_lbsft);
      }
    }
  }

  if (d.has_turbines) step_turbines(d, v, ctx, settle, air, uvw, cg_in, force_body_lbf, moment_body_lbsft);

  // --- tanks
  double fuel = 0.0, oxidizer = 0.0;
  const double air_temperature_degc = (air.t_r * 5.0 / 9.0) - units::kCelsiusOffsetK;
  for (const TankDef& t : d.tanks) {
    double contents = v[t.contents];
    if (!settle && v[t.external_flow] != 0.0) [[unlikely]] {
      // JSBSim: a negative flow drains the tank (not below its unusable fuel), a positive one
      // fills it
      if (v[t.external_flow] < 0.0) {
        tank_drain(v, t, -v[t.external_flow] * dt);
      } else {
        tank_fill(v, t, v[t.external_flow] * dt);
      }
      contents = v[t.contents];
    }
    contents = std::clamp(contents, 0.0, t.capacity_lbs);
    v[t.contents] = contents;
    const double frac = contents / t.capacity_lbs;
    v[t.pct_full] = 100.0 * frac;
    v[t.volume_gal] = contents / t.density_lbs_gal;
    const Eigen::Vector3d xyz = t.drain_location_in + frac * t.drain_to_full_in;
    v[t.x] = xyz.x();
    v[t.y] = xyz.y();
    v[t.z] = xyz.z();
    if (!t.has_temperature) v[t.temperature] = air_temperature_degc;
    (t.oxidizer ? oxidizer : fuel) += contents;
    v[t.unusable] = v[t.unusable_gal] * t.density_lbs_gal;
  }
  v[index(CoreProperty::PropulsionTotalFuelLbs)] = fuel;
  v[d.total_oxidizer] = oxidizer;
  if (has_local_inertia_) [[unlikely]] {
    for (std::size_t i = 0; i < d.tanks.size(); ++i) {
      const Eigen::Vector3d j = tank_local_inertia_slug_ft2(v, static_cast<int>(i));
      v[d.tanks[i].local_ixx] = j.x();
      v[d.tanks[i].local_iyy] = j.y();
      v[d.tanks[i].local_izz] = j.z();
    }
  }
  // (after the totals, as JSBSim: they show a refuelling or dump from the next step on)
  if (!settle && (v[d.refuel] != 0.0 || v[d.fuel_dump] != 0.0)) [[unlikely]] refuel_and_dump(d, v, dt);
  v[index(CoreProperty::ForcesFbxPropLbs)] = force_body_lbf.x();
  v[index(CoreProperty::ForcesFbyPropLbs)] = force_body_lbf.y();
  v[index(CoreProperty::ForcesFbzPropLbs)] = force_body_lbf.z();
  v[index(CoreProperty::MomentsLPropLbsft)] = moment_body_lbsft.x();
  v[index(CoreProperty::MomentsMPropLbsft)] = moment_body_lbsft.y();
  v[index(CoreProperty::MomentsNPropLbsft)] = moment_body_lbsft.z();
}

}  // namespace fdm::internal
