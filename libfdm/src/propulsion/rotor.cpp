// JSBSim's <rotor> thruster: loading, the blade-element / momentum rotor and the transmission.
//
// The equations are those JSBSim 2020.3 computes (FGRotor, FGTransmission), written here from
// its documented model so that a helicopter file flies as in JSBSim:
//  - Axes. The shaft is the thruster's x axis (the aircraft's <orient> turns it: a main rotor has
//    pitch 90 deg). "Shaft axes" are (thruster z, thruster y, -thruster x): forward, right, down
//    for an upright main rotor. The hub's airspeed u + omega x r (r from the CG to the rotor's
//    <location>) in shaft axes gives the sideslip angle beta = atan2(v, u) of the control axes,
//    the in-plane speed U = u cos beta + v sin beta and the normal speed W = w - B u - A v with
//    A, B the lateral and longitudinal cyclic (rad). The body rates are turned the same way.
//  - Inflow. mu = min(U / (Omega R), 0.7); with the tip loss B (powers B^k) and collective
//    theta_0, twist theta_1:  CT/sigma = a/2 [ (B^2/2 + mu^2/4) lambda + (B^3/3 + B mu^2/2 -
//    4 mu^3 / (9 pi)) theta_0 + (B^4/4 + B^2 mu^2/4) theta_1 ]. The induced inflow nu lags its
//    momentum value CT / (2 sqrt(mu^2 + lambda^2)) (CT from the last lambda) with <inflowlag>
//    (exactly integrated over JSBSim's construction time step, 1/120 s), times the ground-effect
//    factor; then lambda = W / (Omega R) - nu, and thrust T = b c R rho (Omega R)^2 CT/sigma.
//  - Ground effect (<groundeffectexp> > 0): 1 - scale exp(-(h' + shift) k) rpm / nominal,
//    within [0.5, 1], with h' the height above ground through a 1 Hz first-order lag (JSBSim's
//    Tustin filter, starting from 0) and scale propulsion/engine[i]/groundeffect-scale-norm.
//  - Flapping: coning a0 = gamma [(1/6 + 0.04 mu^3) lambda + (1/8 + mu^2/8) theta_0 + (1/10 +
//    mu^2/12) theta_1] (gamma = Lock number at the current density); longitudinal and lateral
//    flapping a1, b1 in control axes with the body rates (the 16 / gamma terms), and the drag's
//    a_dw with the pitch-rate term of /SH79/; H = T a_dw, side force J from CY/sigma.
//  - Torque: rho b c delta (Omega R)^2 R^2 (1 + 4.5 mu^2) / 8 - (T lambda + H mu) R, blade drag
//    delta = 0.009 + 0.3 (6 CT / (a sigma))^2.
//  - Loads: force (-H cos beta - J sin beta + T B, -H sin beta + J cos beta + T A, -T) in shaft
//    axes; hub moments from the hinge offset, 0.5 e b Omega^2 <massmoment> times the flapping
//    relative to the shaft (b1s roll, a1s pitch), and the torque times the sense about the shaft;
//    plus the thrust's moment about the CG.
//  - Transmission (rotors not <ExternalRPM>): engine side (inertia <gearmoment>, friction
//    <gearloss>) and rotor side (<polarmoment>, brake propulsion/engine[i]/brake-ctrl-norm *
//    <maxbrakepower>), both in rotor rpm, coupled by the clutch (clutch-ctrl-norm) and a free-wheel
//    unit that opens when the rotor would outrun the engine (its state through a 200 Hz lag);
//    fully coupled: one Euler step of (Q_engine - Q_rotor) / (I_rotor + I_engine). The rotor
//    speed is then kept within [<minrpm>, <maxrpm>].
//  - The rotor's aerodynamics of a step use the rotor speed the previous step left, the engine
//    its engine-side speed; the engine delivers its power (HP * 550) to the transmission.
#include "propulsion/rotor.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "fdm/units.hpp"
#include "model/fast_atan2.hpp"
#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

namespace {

constexpr double kHpToFtLbfPerS = 550.0;
constexpr double kRpmToOmega = 2.0 * units::kPi / 60.0;
// FGTransmission's conversions (its own constants)
constexpr double kTransmissionOmegaToRpm = 9.54929658551372014613302580235;
constexpr double kTransmissionRpmToOmega = 0.104719755119659774615421446109;
constexpr double kInitialDensity = 0.002356;  // the density JSBSim's inflow-lag estimate assumes

double sqr(double x) { return x * x; }

std::string engine_prop(int i, const char* leaf) {
  return "propulsion/engine[" + std::to_string(i) + "]/" + leaf;
}

// A value JSBSim reads with a default, warning (as it does) when one of the main dimensions is
// missing.
double value_or(const xml::Element& e, const char* name, const char* unit, double fallback,
                bool warn_missing) {
  if (xml::Element c = e.child(name)) return unit ? c.number(unit) : c.number();
  if (warn_missing) {
    e.warn("<rotor> has no <" + std::string(name) + ">: JSBSim's estimate " +
           std::to_string(fallback) + " is used");
  }
  return fallback;
}

// JSBSim's first-order Tustin filter coefficients for a break frequency `coeff` (rad/s).
void tustin(double coeff, double dt, double& ca, double& cb) {
  const double denom = 2.0 + coeff * dt;
  ca = coeff * dt / denom;
  cb = (2.0 - coeff * dt) / denom;
}

}  // namespace

void load_rotor(const xml::Element& e, int engine_index, const double* source_gear_ratios,
                int engine_count_before, RotorSpec& s) {
  e.warn_unknown_children({"diameter", "numblades", "gearratio", "nominalrpm", "minrpm", "maxrpm",
                           "chord", "liftcurveslope", "twist", "hingeoffset", "flappingmoment",
                           "massmoment", "polarmoment", "inflowlag", "tiplossfactor",
                           "maxbrakepower", "gearloss", "gearmoment", "controlmap", "ExternalRPM",
                           "groundeffectexp", "groundeffectshift", "cgroundeffect",
                           "documentation", "description"});
  if (xml::Element c = e.child("cgroundeffect")) {
    c.warn("<cgroundeffect> is defunct (JSBSim ignores it); use <groundeffectexp>");
  }
  s.radius_ft = std::clamp(0.5 * value_or(e, "diameter", "FT", 42.0, true), 1e-3, 1e9);
  const double r = s.radius_ft;
  const double blades = value_or(e, "numblades", nullptr, 3.0, true);
  if (!(blades >= 1.0)) e.required_child("numblades").fail("<numblades> must be at least 1");
  s.blades = static_cast<int>(blades);
  s.gear_ratio = std::clamp(value_or(e, "gearratio", nullptr, 1.0, true), 1e-9, 1e9);
  s.nominal_rpm = std::clamp(value_or(e, "nominalrpm", nullptr, 750.0 / r / (2.0 * units::kPi) * 60.0, true), 2.0, 1e9);
  s.min_rpm = std::clamp(value_or(e, "minrpm", nullptr, 1.0, false), 1.0, s.nominal_rpm - 1.0);
  s.max_rpm = std::clamp(value_or(e, "maxrpm", nullptr, 2.0 * s.nominal_rpm, false), s.nominal_rpm, 1e9);
  const double solidity_guess = std::clamp(2.0 / r, 0.07, 0.14);
  s.chord_ft = value_or(e, "chord", "FT", solidity_guess * units::kPi * r / s.blades, true);
  if (!(s.chord_ft > 0.0)) e.required_child("chord").fail("<chord> must be positive");
  s.lift_curve_slope = value_or(e, "liftcurveslope", nullptr, 6.0, false);
  // (a zero slope makes the Lock number zero, which the flapping divides by)
  if (!(s.lift_curve_slope > 0.0)) e.required_child("liftcurveslope").fail("<liftcurveslope> must be positive");
  s.twist_rad = value_or(e, "twist", "RAD", -0.17, false);
  s.hinge_offset_ft = value_or(e, "hingeoffset", "FT", 0.05 * r, false);
  s.flapping_moment_slugft2 = std::clamp(
      value_or(e, "flappingmoment", "SLUG*FT2", sqr(s.chord_ft) * sqr(r - s.hinge_offset_ft) * 0.57, false),
      1e-9, 1e9);
  s.mass_moment_slugft = std::clamp(
      value_or(e, "massmoment", nullptr, 3.0 * s.flapping_moment_slugft2 / sqr(r) * (0.45 * r), false),
      1e-9, 1e9);
  s.polar_moment_slugft2 = std::clamp(
      value_or(e, "polarmoment", "SLUG*FT2", 1.1 * s.flapping_moment_slugft2 * s.blades, false), 1e-9, 1e9);
  s.tip_loss = value_or(e, "tiplossfactor", nullptr, 1.0, false);
  const double engine_power_estimate_hp = 0.5 * s.blades * s.chord_ft * r * r;
  s.max_brake_power_ftlbps =
      value_or(e, "maxbrakepower", "HP", engine_power_estimate_hp / 30.0, false) * kHpToFtLbfPerS;
  s.ground_effect_exp = value_or(e, "groundeffectexp", nullptr, 0.0, false);
  s.ground_effect_shift_ft = value_or(e, "groundeffectshift", "FT", 0.0, false);

  s.control_map = RotorControlMap::Main;
  if (xml::Element c = e.child("controlmap")) {
    std::string m = c.text();
    for (char& ch : m) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (m == "TAIL") s.control_map = RotorControlMap::Tail;
    else if (m == "TANDEM") s.control_map = RotorControlMap::Tandem;
    else if (m != "MAIN") c.warn("unknown <controlmap> '" + c.text() + "': the main rotor's controls are used (as JSBSim)");
  }

  s.external_rpm = false;
  if (xml::Element x = e.child("ExternalRPM")) {
    s.external_rpm = true;
    const int wanted = static_cast<int>(x.number());
    s.rpm_source = wanted;
    s.source_gear_ratio = 1.0;
    if (wanted >= 0) {
      if (wanted >= engine_count_before || wanted == engine_index) {
        x.warn("<ExternalRPM> " + std::to_string(wanted) + " is not an engine defined before this one; "
               "the speed is taken from propulsion/engine[" + std::to_string(engine_index) +
               "]/x-rpm-dict instead (as JSBSim)");
        s.rpm_source = -1;
      } else {
        s.source_gear_ratio = source_gear_ratios[wanted];
      }
    } else if (wanted != -1) {
      x.warn("<ExternalRPM> " + std::to_string(wanted) + " is not handled (JSBSim neither): the rotor speed stays at <minrpm>");
    }
  } else {
    s.gear_moment_slugft2 = std::clamp(value_or(e, "gearmoment", "SLUG*FT2", 0.1 * s.polar_moment_slugft2, false), 1e-6, 1e9);
    s.gear_loss_ftlbps = std::clamp(value_or(e, "gearloss", "HP", 0.0025 * engine_power_estimate_hp, false), 0.0, 1e9) *
                         kHpToFtLbfPerS;
  }

  s.b2 = s.tip_loss * s.tip_loss;
  s.b3 = s.b2 * s.tip_loss;
  s.b4 = s.b3 * s.tip_loss;
  const double r4 = r * r * r * r;
  s.lock_number_by_rho = s.lift_curve_slope * s.chord_ft * r4 / s.flapping_moment_slugft2;
  s.solidity = s.blades * s.chord_ft / (units::kPi * r);
  s.blade_area_r = s.blades * s.chord_ft * r;
  const double omega_nominal = s.nominal_rpm / 60.0 * 2.0 * units::kPi;
  s.inflow_lag_s = std::clamp(
      value_or(e, "inflowlag", nullptr, 16.0 / (s.lock_number_by_rho * kInitialDensity * omega_nominal), true),
      1e-6, 2.0);
  tustin(1.0, s.filter_dt_s, s.hagl_ca, s.hagl_cb);
  tustin(200.0, s.filter_dt_s, s.fw_ca, s.fw_cb);
  s.inflow_decay = std::exp(-s.filter_dt_s / s.inflow_lag_s);
}

void intern_rotor_properties(int i, RotorDef& r, PropertyCatalog& c) {
  RotorProps& p = r.p;
  const RotorSpec& s = r.spec;
  switch (s.control_map) {
    case RotorControlMap::Tail:
      p.collective = c.intern(engine_prop(i, "antitorque-ctrl-rad"));
      p.lateral = c.intern(engine_prop(i, "internal/rotor-no-cyclic"));
      p.longitudinal = p.lateral;
      break;
    case RotorControlMap::Tandem:
      p.collective = c.intern(engine_prop(i, "tail-collective-ctrl-rad"));
      p.lateral = c.intern(engine_prop(i, "lateral-ctrl-rad"));
      p.longitudinal = c.intern(engine_prop(i, "longitudinal-ctrl-rad"));
      break;
    case RotorControlMap::Main:
      p.collective = c.intern(engine_prop(i, "collective-ctrl-rad"));
      p.lateral = c.intern(engine_prop(i, "lateral-ctrl-rad"));
      p.longitudinal = c.intern(engine_prop(i, "longitudinal-ctrl-rad"));
      break;
  }
  p.ground_effect_scale = c.intern(engine_prop(i, "groundeffect-scale-norm"));
  c.set_default_value(p.ground_effect_scale, 1.0);
  if (!s.external_rpm) {
    p.brake = c.intern(engine_prop(i, "brake-ctrl-norm"));
    p.clutch = c.intern(engine_prop(i, "clutch-ctrl-norm"));
    c.set_default_value(p.clutch, 1.0);
    p.free_wheel = c.intern(engine_prop(i, "free-wheel-transmission"));
    c.set_default_value(p.free_wheel, 1.0);
  } else if (s.rpm_source == -1) {
    p.x_rpm_dict = c.intern(engine_prop(i, "x-rpm-dict"));
  } else if (s.rpm_source >= 0) {
    p.source_rpm = c.intern(engine_prop(s.rpm_source, "rotor-rpm"));
  }
  p.h_agl = c.intern("position/h-agl-ft");
  p.rotor_rpm = c.intern(engine_prop(i, "rotor-rpm"));
  p.a0 = c.intern(engine_prop(i, "a0-rad"));
  p.a1 = c.intern(engine_prop(i, "a1-rad"));
  p.b1 = c.intern(engine_prop(i, "b1-rad"));
  p.inflow_ratio = c.intern(engine_prop(i, "inflow-ratio"));
  c.set_default_value(p.inflow_ratio, -0.001);
  p.advance_ratio = c.intern(engine_prop(i, "advance-ratio"));
  p.induced_inflow_ratio = c.intern(engine_prop(i, "induced-inflow-ratio"));
  c.set_default_value(p.induced_inflow_ratio, 0.001);
  p.vi = c.intern(engine_prop(i, "vi-fps"));
  p.thrust_coefficient = c.intern(engine_prop(i, "thrust-coefficient"));
  p.torque = c.intern(engine_prop(i, "torque-lbsft"));
  p.theta_downwash = c.intern(engine_prop(i, "theta-downwash-rad"));
  p.phi_downwash = c.intern(engine_prop(i, "phi-downwash-rad"));
  p.engine_side_rpm = c.intern(engine_prop(i, "internal/transmission-engine-rpm"));
  p.rotor_side_rpm = c.intern(engine_prop(i, "internal/transmission-rotor-rpm"));
  p.hagl_in = c.intern(engine_prop(i, "internal/rotor-hagl-filter-in"));
  p.hagl_out = c.intern(engine_prop(i, "internal/rotor-hagl-filter-out"));
  p.fw_in = c.intern(engine_prop(i, "internal/rotor-free-wheel-filter-in"));
  p.fw_out = c.intern(engine_prop(i, "internal/rotor-free-wheel-filter-out"));
  p.stepped = c.intern(engine_prop(i, "internal/rotor-time-stepped"));
  p.pending_settles = c.intern(engine_prop(i, "internal/rotor-pending-settles"));
}

Eigen::Matrix3d rotor_body_from_thruster(double roll, double pitch, double yaw) {
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d t;
  t << cp * cy, sr * sp * cy - cr * sy, cr * cy * sp + sr * sy,
       cp * sy, sr * sp * sy + cr * cy, cr * sy * sp - sr * cy,
       -sp, sr * cp, cr * cp;
  return t;
}

void start_rotor_at(const EngineDef& e, double* v, double engine_rpm) {
  if (!e.rotor) return;
  v[e.rotor->p.rotor_rpm] = engine_rpm / e.rotor->spec.gear_ratio;
}

RotorLoads rotor_loads(const RotorDef& rd, const Eigen::Matrix3d& t, const RotorInputs& in,
                       double rpm, double theta_0,
                       double a_ic, double b_ic, double lambda_prev, double nu_prev,
                       double ge_factor, double a1s_prev, double b1s_prev) {
  const RotorSpec& s = rd.spec;
  RotorLoads o;
  const double rho = in.rho_slugft3;
  const double r = s.radius_ft;
  const double omega = rpm / 60.0 * 2.0 * units::kPi;
  const double omega_r = omega * r;
  const double a = s.lift_curve_slope;
  const double twist = s.twist_rad;

  // body -> shaft axes: (thruster z, thruster y, -thruster x)
  const auto to_shaft = [&t](const Eigen::Vector3d& b) {
    const Eigen::Vector3d th = t.transpose() * b;
    return Eigen::Vector3d(th.z(), th.y(), -th.x());
  };
  const auto from_shaft = [&t](const Eigen::Vector3d& sh) {
    return Eigen::Vector3d(t * Eigen::Vector3d(-sh.z(), sh.y(), sh.x()));
  };
  // the hub relative to the CG, body axes (ft)
  const Eigen::Vector3d arm_ft((in.cg_in.x() - rd.location_in.x()) / 12.0,
                               (rd.location_in.y() - in.cg_in.y()) / 12.0,
                               (in.cg_in.z() - rd.location_in.z()) / 12.0);
  const Eigen::Vector3d v_hub = in.uvw_aero_fps + in.pqr_aero_rad_s.cross(arm_ft);
  const Eigen::Vector3d v_shaft = to_shaft(v_hub);
  // the control axes' orientation beta = atan2(v, u): its cosine and sine from the components
  // (beta = 0 in still air, as atan2(0, 0))
  const double r_uv = std::sqrt(v_shaft.x() * v_shaft.x() + v_shaft.y() * v_shaft.y());
  const double cb = r_uv > 0.0 ? v_shaft.x() / r_uv : 1.0;
  const double sb = r_uv > 0.0 ? v_shaft.y() / r_uv : 0.0;
  const double u_w = v_shaft.x() * cb + v_shaft.y() * sb;
  const double w_w = v_shaft.z() - b_ic * v_shaft.x() - a_ic * v_shaft.y();
  const Eigen::Vector3d w_shaft = to_shaft(in.pqr_aero_rad_s);
  const double p_w = w_shaft.x() * cb + w_shaft.y() * sb;
  const double q_w = -w_shaft.x() * sb + w_shaft.y() * cb;

  // (reciprocals taken once: the step divides by them several times)
  const double inv_omega_r = 1.0 / omega_r;
  const double inv_omega = 1.0 / omega;
  // inflow and thrust
  double mu = u_w * inv_omega_r;
  if (mu > 0.7) mu = 0.7;
  const double mu2 = mu * mu;
  const double ct_t0 = (1.0 / 3.0 * s.b3 + 1.0 / 2.0 * s.tip_loss * mu2 - 4.0 / (9.0 * units::kPi) * mu * mu2) * theta_0;
  const double ct_t1 = (1.0 / 4.0 * s.b4 + 1.0 / 4.0 * s.b2 * mu2) * twist;
  const double k_lambda = 1.0 / 2.0 * s.b2 + 1.0 / 4.0 * mu2;
  double c0 = (a / 2.0) * (k_lambda * lambda_prev + ct_t0 + ct_t1) * s.solidity;
  c0 = c0 / (2.0 * std::sqrt(mu2 + lambda_prev * lambda_prev) + 1e-15);
  const double nu = ge_factor * ((nu_prev - c0) * s.inflow_decay + c0);
  const double lambda = w_w * inv_omega_r - nu;
  const double ct_over_sigma = (a / 2.0) * (k_lambda * lambda + ct_t0 + ct_t1);
  const double dynamic = rho * omega_r * omega_r;
  const double thrust = s.blade_area_r * dynamic * ct_over_sigma;
  const double ct = ct_over_sigma * s.solidity;

  // coning and flapping
  const double lock = s.lock_number_by_rho * rho;
  const double a0 = lock * ((1.0 / 6.0 + 0.04 * mu * mu2) * lambda + (1.0 / 8.0 + 1.0 / 8.0 * mu2) * theta_0 +
                            (1.0 / 10.0 + 1.0 / 12.0 * mu2) * twist);
  const double mu2_2 = mu2 / 2.0;
  const double t075 = theta_0 + 0.75 * twist;
  const double inv_lock_omega = inv_omega / lock;
  const double inv_1m = 1.0 / (1.0 - mu2_2);
  const double flap_mu = (2.0 * lambda + (8.0 / 3.0) * t075) * mu;
  const double a_1 = inv_1m * (flap_mu + p_w * inv_omega - 16.0 * q_w * inv_lock_omega);
  const double b_1 = ((4.0 / 3.0) * mu * a0 - q_w * inv_omega - 16.0 * p_w * inv_lock_omega) / (1.0 + mu2_2);
  const double a_dw = inv_1m * (flap_mu - 24.0 * q_w * inv_lock_omega * (1.0 - (0.29 * t075 / ct_over_sigma)));

  // drag and side force
  const double h_drag = thrust * a_dw;
  const double cy_over_sigma =
      (a / 2.0) * (0.75 * b_1 * lambda - 1.5 * a0 * mu * lambda + 0.25 * a_1 * b_1 * mu - a0 * a_1 * mu2 +
                   (1.0 / 6.0) * a0 * a_1 - (0.75 * mu * a0 - (1.0 / 3.0) * b_1 - 0.5 * mu2 * b_1) * t075);
  const double j_side = s.blade_area_r * dynamic * cy_over_sigma;

  // torque
  const double delta_dr = 0.009 + 0.3 * sqr(6.0 * ct / (a * s.solidity));
  const double torque = rho * s.blades * s.chord_ft * delta_dr * omega_r * omega_r * (r * r) * (1.0 + 4.5 * mu2) / 8.0 -
                        (thrust * lambda + h_drag * mu) * r;

  // downwash angles, shaft axes (airspeed only), with the last step's flapping
  const Eigen::Vector3d v_air_shaft = to_shaft(in.uvw_aero_fps);
  const double vi = nu * omega_r;
  // (fast_atan2: within 2 ulp of std::atan2, a third of its cost)
  o.theta_downwash = fast_atan2(-v_air_shaft.x(), vi - v_air_shaft.z()) + a1s_prev;
  o.phi_downwash = fast_atan2(v_air_shaft.y(), vi - v_air_shaft.z()) + b1s_prev;

  // loads
  const Eigen::Vector3d f_shaft(-h_drag * cb - j_side * sb + thrust * b_ic,
                                -h_drag * sb + j_side * cb + thrust * a_ic, -thrust);
  const double a1s = a_1 * cb + b_1 * sb - b_ic;
  const double b1s = b_1 * cb - a_1 * sb + a_ic;
  const double mf = 0.5 * s.hinge_offset_ft * s.blades * omega * omega * s.mass_moment_slugft;
  const Eigen::Vector3d m_shaft(mf * b1s, mf * a1s, torque * rd.sense);
  o.force_body_lbs = from_shaft(f_shaft);
  o.moment_body_lbsft = from_shaft(m_shaft) + arm_ft.cross(o.force_body_lbs);

  o.thrust_lbs = thrust;
  o.torque_lbsft = torque;
  o.mu = mu;
  o.lambda = lambda;
  o.nu = nu;
  o.vi_fps = vi;
  o.ct = ct;
  o.a0 = a0;
  o.a1s = a1s;
  o.b1s = b1s;
  return o;
}

namespace {

// One evaluation of the engine, the rotor and the transmission (rotor_engine_step).
void rotor_engine_evaluate(const PropulsionData& d, std::size_t ei, double* v, const AirState& air,
                           const RotorInputs& in, double dt, bool settle, bool burn_fuel,
                           Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  const EngineDef& e = d.engines[ei];
  const RotorDef& rd = *e.rotor;
  const RotorSpec& s = rd.spec;
  const RotorProps& p = rd.p;
  const double step_dt = settle ? 0.0 : dt;

  // the engine, at the speed the transmission's engine side has (engine rpm)
  // (the placeholder engine of a rotor with <ExternalRPM> runs too; its power is not used)
  const double engine_power =
      engine_shaft_power_ftlbps(d, ei, v, air, v[e.p.engine_rpm], step_dt, !settle && burn_fuel);

  // rotor speed of this step
  double rpm = v[p.rotor_rpm];
  if (s.external_rpm) {
    if (p.source_rpm != kNoProperty) rpm = v[p.source_rpm] * (s.source_gear_ratio / s.gear_ratio);
    else if (p.x_rpm_dict != kNoProperty) rpm = v[p.x_rpm_dict] * (s.source_gear_ratio / s.gear_ratio);
  }
  rpm = std::clamp(rpm, s.min_rpm, s.max_rpm);

  // ground effect
  double ge = 1.0;
  if (s.ground_effect_exp > 1e-5) {
    const double h = std::max(v[p.h_agl], 0.0);
    const double filtered = (h + v[p.hagl_in]) * s.hagl_ca + v[p.hagl_out] * s.hagl_cb;
    v[p.hagl_in] = h;
    v[p.hagl_out] = filtered;
    ge -= v[p.ground_effect_scale] *
          (std::exp(-(filtered + s.ground_effect_shift_ft) * s.ground_effect_exp) * (rpm / s.nominal_rpm));
    ge = std::clamp(ge, 0.5, 1.0);
  }

  // the shaft's orientation (the thruster's pitch and yaw properties may turn it)
  const double pitch = v[e.p.pitch_angle], yaw = v[e.p.yaw_angle];
  const Eigen::Matrix3d t = pitch == rd.pitch_rad && yaw == rd.yaw_rad
                                ? rd.body_from_thruster
                                : rotor_body_from_thruster(rd.roll_rad, pitch, yaw);
  const RotorLoads o = rotor_loads(rd, t, in, rpm, v[p.collective], v[p.lateral], v[p.longitudinal],
                                   v[p.inflow_ratio], v[p.induced_inflow_ratio], ge, v[p.a1], v[p.b1]);

  // the transmission
  double engine_rpm_out;
  if (!s.external_rpm) {
    double engine_side = v[p.engine_side_rpm], rotor_side = v[p.rotor_side_rpm];
    const double engine_omega = kTransmissionRpmToOmega * engine_side;
    const double safe_engine_omega = engine_omega < 1e-1 ? 1e-1 : engine_omega;
    double engine_torque = engine_power / safe_engine_omega;
    const double rotor_omega = kTransmissionRpmToOmega * rotor_side;
    const double safe_rotor_omega = rotor_omega < 1e-1 ? 1e-1 : rotor_omega;
    engine_torque -= s.gear_loss_ftlbps / safe_engine_omega;
    const double rotor_torque =
        o.torque_lbsft + std::clamp(v[p.brake], 0.0, 1.0) * s.max_brake_power_ftlbps / safe_rotor_omega;
    const double engine_d_omega = engine_torque / s.gear_moment_slugft2 * step_dt;
    const double rotor_d_omega = -rotor_torque / s.polar_moment_slugft2 * step_dt;
    const double free_wheel = rotor_omega + rotor_d_omega > engine_omega + engine_d_omega ? 0.0 : 1.0;
    const double fw_mult = (free_wheel + v[p.fw_in]) * s.fw_ca + v[p.fw_out] * s.fw_cb;
    v[p.fw_in] = free_wheel;
    v[p.fw_out] = fw_mult;
    v[p.free_wheel] = free_wheel;
    const double coupling = fw_mult * std::clamp(v[p.clutch], 0.0, 1.0);
    const double ie = s.gear_moment_slugft2, ir = s.polar_moment_slugft2;
    if (coupling < 0.999999) {
      const double de = (engine_torque - rotor_torque * coupling) / (ir * coupling + ie) * step_dt;
      const double dr = (engine_torque * coupling - rotor_torque) / (ir + ie * coupling) * step_dt;
      engine_side += kTransmissionOmegaToRpm * de;
      rotor_side += kTransmissionOmegaToRpm * dr;
      // the sliding clutch's pull towards a common speed
      const double c2 = coupling * coupling;
      engine_side = (1.0 - c2) * engine_side + c2 * 0.02 * (49.0 * engine_side + rotor_side);
      rotor_side = (1.0 - c2) * rotor_side + c2 * 0.02 * (engine_side + 49.0 * rotor_side);
      if (std::fabs(engine_side - rotor_side) < 1e-3) engine_side = rotor_side = 0.5 * (engine_side + rotor_side);
    } else {
      const double dw = (engine_torque - rotor_torque) / (ir + ie) * step_dt;
      rotor_side += kTransmissionOmegaToRpm * dw;
      engine_side = rotor_side;
    }
    if (engine_side < 0.0) engine_side = 0.0;
    if (rotor_side < 0.0) rotor_side = 0.0;
    v[p.engine_side_rpm] = engine_side;
    v[p.rotor_side_rpm] = rotor_side;
    engine_rpm_out = engine_side * s.gear_ratio;
    rpm = rotor_side;
  } else {
    engine_rpm_out = rpm * s.gear_ratio;
  }
  rpm = std::clamp(rpm, s.min_rpm, s.max_rpm);

  v[p.rotor_rpm] = rpm;
  v[e.p.engine_rpm] = engine_rpm_out;
  v[e.p.thrust_lbs] = o.thrust_lbs;
  v[p.torque] = o.torque_lbsft;
  v[p.a0] = o.a0;
  v[p.a1] = o.a1s;
  v[p.b1] = o.b1s;
  v[p.inflow_ratio] = o.lambda;
  v[p.advance_ratio] = o.mu;
  v[p.induced_inflow_ratio] = o.nu;
  v[p.vi] = o.vi_fps;
  v[p.thrust_coefficient] = o.ct;
  v[p.theta_downwash] = o.theta_downwash;
  v[p.phi_downwash] = o.phi_downwash;
  force += o.force_body_lbs;
  moment += o.moment_body_lbsft;
}

}  // namespace

void rotor_engine_step(const PropulsionData& d, std::size_t ei, double* v, const AirState& air,
                       const RotorInputs& in, double dt, bool settle, bool trimming, bool burn_fuel,
                       Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  const RotorProps& p = d.engines[ei].rotor->p;
  // JSBSim's standalone program evaluates the model twice at a zero step before its first time
  // step (its script loading and its main each run RunIC), and a frame's loads belong to the
  // state after its integration where libfdm's step evaluates the loads first: so libfdm's
  // initialisation (however many zero-step evaluations it makes) stands for JSBSim's first
  // RunIC, one evaluation from the rotor's initial state, and libfdm's first time step for the
  // second, again at a zero step (the transmission holds); from the second time step on a
  // libfdm step and a JSBSim frame advance alike. A trim's evaluations advance the lagged
  // states one step each, as JSBSim's trim iterations do, and count as stepped.
  if (trimming) v[p.stepped] = 1.0;
  if (settle && v[p.stepped] == 0.0) {
    v[p.inflow_ratio] = -0.001;
    v[p.induced_inflow_ratio] = 0.001;
    v[p.a1] = v[p.b1] = 0.0;
    v[p.hagl_in] = v[p.hagl_out] = v[p.fw_in] = v[p.fw_out] = 0.0;
  }
  if (!settle && v[p.stepped] == 0.0) {
    v[p.stepped] = 1.0;
    rotor_engine_evaluate(d, ei, v, air, in, dt, true, false, force, moment);
    return;
  }
  rotor_engine_evaluate(d, ei, v, air, in, dt, settle, burn_fuel, force, moment);
}

void rotor_request_settle(const PropulsionData& d, double* v) {
  for (std::size_t k = 0; k < d.engines.size(); ++k) {
    const EngineDef& e = d.engines[k];
    if (!e.rotor) continue;
    if (v[e.rotor->p.stepped] != 0.0) rotor_engine_settle(d, k, v);
    else v[e.rotor->p.pending_settles] += 1.0;
  }
}

void rotor_settle_pending(const PropulsionData& d, double* v) {
  // as many rounds as engines were started, each over every rotor engine in order
  for (;;) {
    bool any = false;
    for (std::size_t k = 0; k < d.engines.size(); ++k) {
      const EngineDef& e = d.engines[k];
      if (!e.rotor || !(v[e.rotor->p.pending_settles] > 0.0)) continue;
      v[e.rotor->p.pending_settles] -= 1.0;
      rotor_engine_settle(d, k, v);
      any = true;
    }
    if (!any) return;
  }
}

void rotor_engine_settle(const PropulsionData& d, std::size_t ei, double* v) {
  // FGPropulsion::GetSteadyState: a 0.5 s step for the engine and the transmission (the rotor's
  // inflow and filters keep their construction step), until the thrust settles
  const AirState air = read_propulsion_air(v);
  RotorInputs in;
  in.rho_slugft3 = air.rho_slugft3;
  in.uvw_aero_fps = Eigen::Vector3d(v[index(CoreProperty::VelocitiesUAeroFps)],
                                    v[index(CoreProperty::VelocitiesVAeroFps)],
                                    v[index(CoreProperty::VelocitiesWAeroFps)]);
  in.pqr_aero_rad_s = Eigen::Vector3d(v[index(CoreProperty::VelocitiesPAeroRadSec)],
                                      v[index(CoreProperty::VelocitiesQAeroRadSec)],
                                      v[index(CoreProperty::VelocitiesRAeroRadSec)]);
  in.cg_in = Eigen::Vector3d(v[index(CoreProperty::InertiaCgXIn)], v[index(CoreProperty::InertiaCgYIn)],
                             v[index(CoreProperty::InertiaCgZIn)]);
  const EngineDef& e = d.engines[ei];
  double current = 0.0, last = -1.0;
  int steady_count = 0;
  for (int j = 0; j < 6000; ++j) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    rotor_engine_step(d, ei, v, air, in, 0.5, false, false, false, f, m);
    last = current;
    current = v[e.p.thrust_lbs];
    if (std::fabs(last - current) < 0.0001) {
      if (++steady_count > 120) break;
    } else {
      steady_count = 0;
    }
  }
}

}  // namespace fdm::internal
