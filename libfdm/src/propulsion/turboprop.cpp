// Turboprop engine (<turboprop_engine>) and its propeller, written from the equations, phases and
// defaults of JSBSim 2020.3's FGTurboProp and FGPropeller.
//
// Engine: N1 (percent) follows idlen1 + throttle (maxn1 - idlen1) through an exponential lag
// (n1idle_max_delay up, 2.4 times that down); shaft power = EnginePowerRPM_N1(engine rpm, N1) *
// EnginePowerVC (a function or table of the flight condition), capped at maxpower; fuel flow =
// psfc / CombustionEfficiency_N1(N1) * power; ITT from ITT_N1; phases Off (windmilling, -0.012 hp
// of friction while the propeller turns), SpinUp (starter to startern1, maxstartingtime), Start
// (above 15 % N1 with fuel on, to idle), Run and Trim (dt = 0: no power, as JSBSim).
// Propeller: JSBSim's explicit step of the shaft, rpm += (P_engine - P_required) / (omega Ixx)
// dt, with the thrust and power of the C_THRUST / C_POWER tables (propulsion_impl.hpp's
// propeller_loads), the governor (constant speed: blade angle rate 1 deg/s per rpm of error
// above 200 rpm), feathering (a 1/300 step per frame towards maxpitch) and manual pitch
// (propulsion/engine[i]/blade-angle as written).
//
// Elements: milthrust, idlen1 [30], maxn1 [100], maxpower (hp, required), psfc (lbs/hr/hp),
// n1idle_max_delay [1 s], maxstartingtime [none], startern1 [0], ielumaxtorque (lbf*ft, torque
// limiter), itt_delay [0.05 s], betarangeend, reversemaxpower (read, for the reverser); tables
// EnginePowerRPM_N1, ITT_N1, CombustionEfficiency_N1 (default: JSBSim's 9.333 - N1/12 fit),
// EnginePowerVC (a <function name="EnginePowerVC"> or, deprecated, a <table>); other
// functions as for the turbine.
// Properties: propulsion/engine[i]/n1, power-hp, itt-c, engtemp-c, ielu_intervent,
// combustion_efficiency, reverser, oil-pressure-psi, oil-temperature-degF, phase, and the
// propeller's engine-rpm, propeller-rpm, blade-angle, thrust-lbs, advance-ratio,
// thrust-coefficient, power-coefficient, helical-tip-Mach, propeller-torque-ftlb,
// propeller-power-ftlbps, prop-induced-velocity_fps.
// Not modelled: the reverse pitch (reversepitch) of a turboprop's propeller.
#include "propulsion/turboprop.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>  // Vector3d::cross (only declared by Eigen/Core)

#include "propulsion/propulsion_impl.hpp"
#include "propulsion/turbine.hpp"

namespace fdm::internal {

struct TurbopropProps {
  PropertyIndex n1 = kNoProperty, phase = kNoProperty, itt_c = kNoProperty, engtemp_c = kNoProperty,
                ielu = kNoProperty, combustion_efficiency = kNoProperty, reverser = kNoProperty,
                oil_pressure_psi = kNoProperty, oil_temp_degf = kNoProperty,
                oil_temp_k = kNoProperty, fuel_flow_pph = kNoProperty, start_time = kNoProperty,
                old_throttle = kNoProperty, hold_run = kNoProperty;
  // exp(-dt / tau) of the exponential seeks' time constants (kTau order) for the step length
  // `exp_dt`, kept so that a step computes none while dt stays the same
  PropertyIndex exp_dt = kNoProperty;
  std::array<PropertyIndex, 10> exp_k{};
};

struct TurbopropSpec {
  double mil_thrust_lbs = 10000.0, idle_n1 = 30.0, max_n1 = 100.0;
  double beta_range_end = 0.0, reverse_max_power = 0.0;
  double max_power_hp = 0.0, psfc = 0.0, idle_max_delay_s = 1.0, max_starting_time_s = 999999.0;
  double starter_n1 = 0.0, ielu_max_torque = -1.0, itt_delay_s = 0.05;
  LookupTable power_rpm_n1, itt_n1, combustion_efficiency;
  std::vector<EngineFunction> pre, post;
  int power_vc = -1;  // position in pre (-1: none, factor 1)
  TurbopropProps p;
};

namespace {

std::string engine_prop(int i, const char* leaf) {
  return "propulsion/engine[" + std::to_string(i) + "]/" + leaf;
}

double seek(double x, double target, double up, double down, double dt) {
  if (x > target) {
    x -= dt * down;
    if (x < target) x = target;
  } else if (x < target) {
    x += dt * up;
    if (x > target) x = target;
  }
  return x;
}

// JSBSim's exponential approach (ExpSeek) with the factors exp(-dt / tau) of its time constants
// up and down: the same numbers as computing them in place.
double exp_seek(double x, double target, double up_factor, double down_factor) {
  if (x > target) return (x - target) * down_factor + target;
  if (x < target) return (target - x) * (1.0 - up_factor) + x;
  return x;
}

// The seeks' time constants, in TurbopropProps::exp_k's order.
std::array<double, 10> time_constants(const TurbopropSpec& s) {
  const double d = s.idle_max_delay_s;
  return {d, d * 2.4, d * 2.5, d * 5.0, d * 6.0, d * 4.0, 300.0, 400.0, s.itt_delay_s, s.itt_delay_s * 1.2};
}

double oil_pressure_psi(double n1, double oil_t_k) {
  // JSBSim's estimate, MPa converted to psi
  return (n1 / 100.0 * 0.25 + (0.1 - (oil_t_k - 273.15) * 0.1 / 80.0) * n1 / 100.0) / 7692.0e-6;
}

}  // namespace

// The number of child `name`, or `fallback` without one. Its unit attribute is not read, as
// FGTurboProp reads these elements (FindElementValueAsNumber): JSBSim's M601 engine writes
// <psfc unit="LBS/HR/HP"> and <ielumaxtorque unit="FT*LB">, units its table does not have.
static double plain_child_number(const xml::Element& e, const char* name, double fallback) {
  const xml::Element c = e.child(name);
  return c ? c.number() : fallback;
}

std::shared_ptr<const TurbopropSpec> load_turboprop_spec(const xml::Element& e, int i, PropertyCatalog& c) {
  auto sp = std::make_shared<TurbopropSpec>();
  TurbopropSpec& s = *sp;
  e.warn_unknown_children({"milthrust", "idlen1", "maxn1", "idlen2", "maxn2", "betarangeend",
                           "reversemaxpower", "maxpower", "idlefuelflow", "psfc",
                           "n1idle_max_delay", "maxstartingtime", "startern1", "ielumaxtorque",
                           "itt_delay", "table", "function", "documentation", "description"});
  s.mil_thrust_lbs = e.child_number("milthrust", "LBS", s.mil_thrust_lbs);
  s.idle_n1 = plain_child_number(e, "idlen1", s.idle_n1);
  s.max_n1 = plain_child_number(e, "maxn1", s.max_n1);
  s.beta_range_end = std::clamp(plain_child_number(e, "betarangeend", 0.0) / 100.0, 0.0, 0.99999);
  s.reverse_max_power = plain_child_number(e, "reversemaxpower", 0.0) / 100.0;
  const xml::Element max_power = e.child("maxpower");
  if (!max_power) e.fail("<turboprop_engine> needs <maxpower> (hp)");
  s.max_power_hp = max_power.number();
  if (xml::Element f = e.child("idlefuelflow")) f.warn("<idlefuelflow> is obsolete (JSBSim ignores it too): use a CombustionEfficiency_N1 table");
  s.psfc = plain_child_number(e, "psfc", 0.0);
  s.idle_max_delay_s = plain_child_number(e, "n1idle_max_delay", s.idle_max_delay_s);
  s.max_starting_time_s = plain_child_number(e, "maxstartingtime", s.max_starting_time_s);
  s.starter_n1 = plain_child_number(e, "startern1", s.starter_n1);
  s.ielu_max_torque = plain_child_number(e, "ielumaxtorque", s.ielu_max_torque);
  s.itt_delay_s = plain_child_number(e, "itt_delay", s.itt_delay_s);
  if (!(s.idle_max_delay_s > 0.0)) e.fail("<turboprop_engine>: <n1idle_max_delay> must be positive");
  if (!(s.itt_delay_s > 0.0)) e.fail("<turboprop_engine>: <itt_delay> must be positive");

  for (const xml::Element& fe : e.children("function")) {
    const std::string name = fe.attribute("name");
    const std::string type = fe.attribute("type");
    CompileOptions options;
    options.hash_index = i;
    const bool vc = name == "EnginePowerVC";
    if (vc) options.output_name = "propulsion/engine[#]/EnginePowerVC";
    EngineFunction f{compile_function(fe, c, options), kNoProperty};
    f.output = f.f.output();
    if (type == "post" && !vc) {
      s.post.push_back(std::move(f));
      continue;
    }
    if (vc) s.power_vc = static_cast<int>(s.pre.size());
    s.pre.push_back(std::move(f));
  }
  for (const xml::Element& t : e.children("table")) {
    const std::string name = t.attribute("name");
    if (name == "EnginePowerRPM_N1") {
      s.power_rpm_n1 = parse_lookup_table(t);
    } else if (name == "ITT_N1") {
      s.itt_n1 = parse_lookup_table(t);
    } else if (name == "CombustionEfficiency_N1") {
      s.combustion_efficiency = parse_lookup_table(t);
    } else if (name == "EnginePowerVC" && s.power_vc < 0) {
      t.warn("EnginePowerVC as a bare <table> is deprecated (JSBSim warns too): enclose it in a <function>");
      CompileOptions options;
      options.hash_index = i;
      options.output_name = "propulsion/engine[#]/EnginePowerVC";
      EngineFunction f{compile_table(t, c, options), kNoProperty};
      f.output = f.f.output();
      s.power_vc = static_cast<int>(s.pre.size());
      s.pre.push_back(std::move(f));
    } else {
      t.warn("unknown turboprop table '" + name + "' ignored");
    }
  }
  if (s.power_rpm_n1.empty() || !s.power_rpm_n1.two_d()) {
    e.fail("<turboprop_engine> needs a 2-D <table name=\"EnginePowerRPM_N1\"> (engine rpm rows, N1 columns)");
  }
  if (s.itt_n1.empty()) e.fail("<turboprop_engine> needs a <table name=\"ITT_N1\">");
  if (s.power_vc < 0) e.fail("<turboprop_engine> needs an EnginePowerVC <function> (or <table>)");
  if (s.combustion_efficiency.empty()) {
    // JSBSim's default: the fit 9.333 - N1 / 12 (430 % of the fuel at 60 % N1) as a table
    s.combustion_efficiency.rows = {60.0, 82.0, 96.0, 100.0, 104.0, 110.0};
    s.combustion_efficiency.data = {12.0 / 52.0, 12.0 / 30.0, 12.0 / 16.0, 1.0, 1.5, 6.0};
  }
  for (const char* name : {"velocities/mach", "aero/qbar-psf", "atmosphere/rho-sl-slugs_ft3"}) c.intern(name);

  TurbopropProps& p = s.p;
  p.n1 = c.intern(engine_prop(i, "n1"));
  p.phase = c.intern(engine_prop(i, "phase"));
  p.itt_c = c.intern(engine_prop(i, "itt-c"));
  p.engtemp_c = c.intern(engine_prop(i, "engtemp-c"));
  p.ielu = c.intern(engine_prop(i, "ielu_intervent"));
  p.combustion_efficiency = c.intern(engine_prop(i, "combustion_efficiency"));
  c.set_default_value(p.combustion_efficiency, 1.0);
  p.reverser = c.intern(engine_prop(i, "reverser"));
  p.oil_pressure_psi = c.intern(engine_prop(i, "oil-pressure-psi"));
  p.oil_temp_degf = c.intern(engine_prop(i, "oil-temperature-degF"));
  c.set_default_value(p.oil_temp_degf, 59.0);
  p.oil_temp_k = c.intern(engine_prop(i, "internal/oil-temperature-K"));
  c.set_default_value(p.oil_temp_k, 288.15);
  p.fuel_flow_pph = c.intern(engine_prop(i, "internal/fuel-flow-pph"));
  p.start_time = c.intern(engine_prop(i, "internal/start-time-s"));
  c.set_default_value(p.start_time, -1.0);
  p.old_throttle = c.intern(engine_prop(i, "internal/ielu-throttle"));
  p.hold_run = c.intern(engine_prop(i, "internal/hold-run"));
  p.exp_dt = c.intern(engine_prop(i, "internal/exp-dt"), -1.0);
  c.set_default_value(p.exp_dt, -1.0);
  for (std::size_t k = 0; k < p.exp_k.size(); ++k) {
    p.exp_k[k] = c.intern(engine_prop(i, ("internal/exp-factor-" + std::to_string(k)).c_str()));
  }
  return sp;
}

namespace {

// The turboprop's shaft power (hp) of one step: JSBSim's FGTurboProp::Calculate.
double turboprop_power_hp(const EngineDef& e, double* v, const TurbineEnv& env, double engine_rpm) {
  const TurbopropSpec& s = *e.turboprop;
  const EngineProps& p = e.p;
  const TurbopropProps& q = s.p;
  const double dt = env.settle ? 0.0 : env.dt_s;
  if (v[q.hold_run] != 0.0) {
    // just started (turboprop_set_running): an evaluation at dt = 0 (the initial condition's)
    // leaves the engine in Run; no power until the first step
    if (env.settle && !env.trimming) return 0.0;
    v[q.hold_run] = 0.0;
  }
  if (v[q.exp_dt] != dt) {
    const std::array<double, 10> tau = time_constants(s);
    for (std::size_t k = 0; k < tau.size(); ++k) v[q.exp_k[k]] = std::exp(-dt / tau[k]);
    v[q.exp_dt] = dt;
  }
  const auto K = [&](int k) { return v[q.exp_k[static_cast<std::size_t>(k)]]; };
  double throttle = v[p.throttle];
  const bool reversed = v[q.reverser] != 0.0;
  if (reversed) {
    throttle = throttle < s.beta_range_end
                   ? 0.0
                   : (throttle - s.beta_range_end) / (1.0 - s.beta_range_end) * s.reverse_max_power;
  }
  auto phase = static_cast<TurbinePhase>(static_cast<int>(v[q.phase]));
  bool running = v[p.running] != 0.0, cutoff = v[p.cutoff] != 0.0, starter = v[p.starter] != 0.0;
  const bool starved = v[p.starved] != 0.0;
  bool cranking = v[p.cranking] != 0.0;
  double n1 = v[q.n1], ff = v[q.fuel_flow_pph], oil_t = v[q.oil_temp_k], oil_p = v[q.oil_pressure_psi];
  double itt = v[q.itt_c], eng_t = v[q.engtemp_c], start_time = v[q.start_time];
  double efficiency = v[q.combustion_efficiency];
  const double tat = env.tat_c;
  const double vc = s.power_vc >= 0 ? v[s.pre[static_cast<std::size_t>(s.power_vc)].output] : 1.0;
  const double n1_factor = s.max_n1 - s.idle_n1;
  const auto shaft_hp = [&](double n) {
    return std::min(s.power_rpm_n1.lookup(engine_rpm, n) * vc, s.max_power_hp);
  };

  if (phase == TurbinePhase::Trim && dt > 0.0) {
    if (running && !starved) {
      phase = TurbinePhase::Run;
      n1 = s.idle_n1;
      oil_t = 366.0;
      cutoff = false;
    } else {
      phase = TurbinePhase::Off;
      cutoff = true;
      itt = tat;
      eng_t = tat;
      oil_t = tat + 273.15;
    }
  }
  if (!running && starter && phase == TurbinePhase::Off) {
    phase = TurbinePhase::SpinUp;
    if (start_time < 0.0) start_time = 0.0;
  }
  if (!running && !cutoff && n1 > 15.0) {
    phase = TurbinePhase::Start;
    start_time = -1.0;
  }
  if (cutoff && phase != TurbinePhase::SpinUp) phase = TurbinePhase::Off;
  if (dt == 0.0) phase = TurbinePhase::Trim;
  if (starved) phase = TurbinePhase::Off;

  // the torque limiter (IELU)
  if (s.ielu_max_torque > 0.0) {
    const double torque = v[p.prop_torque];
    const double old = v[q.old_throttle];
    bool intervene = v[q.ielu] != 0.0;
    if (std::fabs(torque) > s.ielu_max_torque && throttle >= old) {
      throttle = old - 0.1 * dt;
      intervene = true;
    } else if (intervene && throttle >= old) {
      throttle = old + 0.05 * dt;
    } else {
      intervene = false;
    }
    v[q.ielu] = intervene ? 1.0 : 0.0;
    v[q.old_throttle] = throttle;
  }

  double hp = 0.0;
  switch (phase) {
    case TurbinePhase::Off: {
      running = false;
      ff = seek(ff, 0.0, 800.0, 800.0, dt);
      n1 = exp_seek(n1, env.qbar_psf / 15.0, K(2), K(3));
      oil_t = exp_seek(oil_t, 273.15 + tat, K(7), K(7));
      eng_t = exp_seek(eng_t, tat, K(6), K(7));
      const double goal = s.itt_n1.lookup(n1, 0.1) + (n1 > 20.0 ? 0.0 : (20.0 - n1) / 20.0 * eng_t);
      itt = exp_seek(itt, goal, K(8), K(9));
      oil_p = oil_pressure_psi(n1, oil_t);
      hp = engine_rpm > 5.0 ? -0.012 : 0.0;  // friction while the propeller turns (JSBSim)
      break;
    }
    case TurbinePhase::Run: {
      running = true;
      starter = false;
      const double old_n1 = n1;
      n1 = exp_seek(n1, s.idle_n1 + throttle * n1_factor, K(0), K(1));
      hp = shaft_hp(n1);
      efficiency = s.combustion_efficiency.lookup(n1);
      ff = s.psfc / efficiency * hp;
      eng_t = exp_seek(eng_t, itt, K(6), K(7));
      const double goal = s.itt_n1.lookup((n1 - old_n1) * 300.0 + n1, 1.0);
      itt = exp_seek(itt, goal, K(8), K(9));
      oil_p = oil_pressure_psi(n1, oil_t);
      oil_t = seek(oil_t, 353.15, 0.4 - n1 * 0.001, 0.04, dt);
      if (cutoff || starved) phase = TurbinePhase::Off;
      break;
    }
    case TurbinePhase::SpinUp: {
      running = false;
      ff = 0.0;
      n1 = exp_seek(n1, s.starter_n1, K(4), K(1));
      eng_t = exp_seek(eng_t, tat, K(6), K(7));
      const double goal = s.itt_n1.lookup(n1, 0.1) + (n1 > 20.0 ? 0.0 : (20.0 - n1) / 20.0 * eng_t);
      itt = exp_seek(itt, goal, K(8), K(9));
      oil_t = exp_seek(oil_t, 273.15 + tat, K(7), K(7));
      oil_p = oil_pressure_psi(n1, oil_t);
      hp = shaft_hp(n1);
      if (start_time >= 0.0) start_time += dt;
      if (start_time > s.max_starting_time_s && s.max_starting_time_s > 0.0) {  // start timed out
        phase = TurbinePhase::Off;
        start_time = -1.0;
      }
      break;
    }
    case TurbinePhase::Start:
      if (n1 > 15.0 && !starved) {
        const double old_n1 = n1;
        cranking = true;
        if (n1 < s.idle_n1) {
          hp = shaft_hp(n1);
          n1 = exp_seek(n1, s.idle_n1 * 1.1, K(5), K(1));
          efficiency = s.combustion_efficiency.lookup(n1);
          ff = s.psfc / efficiency * hp;
          eng_t = exp_seek(eng_t, itt, K(6), K(7));
          const double goal = s.itt_n1.lookup((n1 - old_n1) * 300.0 + n1, 1.0);
          itt = exp_seek(itt, goal, K(8), K(9));
          oil_p = oil_pressure_psi(n1, oil_t);
          oil_t = seek(oil_t, 353.15, 0.4 - n1 * 0.001, 0.04, dt);
        } else {
          phase = TurbinePhase::Run;
          running = true;
          starter = false;
          cranking = false;
          ff = 0.0;
        }
      } else {
        phase = TurbinePhase::Off;
        starter = false;
      }
      break;
    default:  // Trim: no power (JSBSim)
      break;
  }
  v[q.phase] = static_cast<double>(static_cast<int>(phase));
  v[p.running] = running ? 1.0 : 0.0;
  v[p.cutoff] = cutoff ? 1.0 : 0.0;
  v[p.starter] = starter ? 1.0 : 0.0;
  v[p.cranking] = cranking ? 1.0 : 0.0;
  v[q.n1] = n1;
  v[q.fuel_flow_pph] = ff;
  v[q.oil_temp_k] = oil_t;
  v[q.oil_temp_degf] = (oil_t - 273.15) * 1.8 + 32.0;
  v[q.oil_pressure_psi] = oil_p;
  v[q.itt_c] = itt;
  v[q.engtemp_c] = eng_t;
  v[q.start_time] = start_time;
  v[q.combustion_efficiency] = efficiency;
  return hp;
}

}  // namespace

void step_turboprop(const PropulsionData& d, const EngineDef& e, double* v, const TurbineEnv& env,
                    Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  const TurbopropSpec& s = *e.turboprop;
  const EngineProps& p = e.p;
  const PropellerSpec& ps = e.prop;
  const double dt = env.settle ? 0.0 : env.dt_s;
  run_engine_functions(s.pre, v, env.rng);
  const double rpm = std::max(0.0, v[p.propeller_rpm]);
  const double engine_rpm = rpm * ps.gear_ratio;
  double power_ftlbps = turboprop_power_hp(e, v, env, engine_rpm) * 550.0;
  if (engine_rpm <= 0.1) power_ftlbps = std::max(power_ftlbps, 0.0);

  // propeller (JSBSim's FGPropeller::Calculate): blade angle, then loads at the rpm of the step
  const Eigen::Vector3d ax = thrust_axis(v[p.pitch_angle], v[p.yaw_angle]);
  const double v_axial = env.uvw.dot(ax);
  double pitch = v[p.blade_angle];
  if (!ps.variable_pitch) {
    pitch = ps.min_pitch_deg;
  } else if (v[p.constant_speed_mode] != 0.0) {
    if (v[p.feather] < 0.5) {
      const double rpm_req = ps.min_rpm + (ps.max_rpm - ps.min_rpm) * v[p.advance];
      if (rpm > 200.0) pitch -= (rpm_req - rpm) * dt;
      pitch = std::clamp(pitch, ps.min_pitch_deg, ps.max_pitch_deg);
    } else if (dt > 0.0) {
      pitch += (ps.max_pitch_deg - pitch) / 300.0;  // about 5 s to feathered (JSBSim's guess)
    }
  }
  const AirState air{v[index(CoreProperty::AtmosphereRhoSlugsFt3)], v[index(CoreProperty::AtmospherePPsf)], env.t_r,
                     v[index(CoreProperty::AtmosphereAFps)]};
  const PropOutput o = propeller_loads(ps, air.rho_slugft3, air.a_fps, v_axial, rpm, pitch, false, &v[p.j_row]);
  const double omega = rpm / 60.0 * 2.0 * units::kPi;
  const double excess_lbsft = (power_ftlbps - o.power_ftlbps) / (omega > 0.0 ? omega : 1.0);
  double rpm_new = (rpm / 60.0 + excess_lbsft / ps.ixx_slugft2 / (2.0 * units::kPi) * dt) * 60.0;
  if (!(rpm_new > 0.0)) rpm_new = 0.0;

  v[p.blade_angle] = pitch;
  v[p.propeller_rpm] = rpm_new;
  v[p.engine_rpm] = rpm_new * ps.gear_ratio;
  v[p.power_hp] = power_ftlbps / 550.0;
  v[p.thrust_lbs] = o.thrust_lbs;
  v[p.advance_ratio] = o.j;
  v[p.thrust_coefficient] = o.ct;
  v[p.power_coefficient] = o.cp;
  v[p.helical_tip_mach] = o.tip_mach;
  v[p.prop_torque] = o.torque_lbsft;
  v[p.prop_power] = o.power_ftlbps;
  const double rho = air.rho_slugft3;
  const double sum = v_axial * std::fabs(v_axial) + 2.0 * o.thrust_lbs / (rho * e.disk_area_ft2);
  v[p.induced_velocity] = sum > 0.0 ? 0.5 * (-v_axial + std::sqrt(sum)) : 0.5 * (-v_axial - std::sqrt(-sum));
  run_engine_functions(s.post, v, env.rng);

  const double fuel_pps = v[s.p.fuel_flow_pph] / 3600.0;
  if (!env.settle) consume_turbine_fuel(d, e, v, fuel_pps, env.dt_s);
  v[p.fuel_flow_pps] = fuel_pps;
  v[p.fuel_flow_gph] = fuel_pps * e.gph_per_pps;

  // P-factor as JSBSim models it (and propulsion.cpp for the piston engines): the thrust acts
  // off the hub, shifted in proportion to the angle between the shaft and the airflow
  Eigen::Vector3d at = e.thruster_location_in;
  if (e.p_factor_applies) {
    const double pr = v[p.pitch_angle], yr = v[p.yaw_angle];
    double vt = env.uvw.y(), wt = env.uvw.z();  // an unturned thruster's y and z axes are the body's
    if (pr != 0.0 || yr != 0.0) {
      const Eigen::Vector3d ay(-std::sin(yr), std::cos(yr), 0.0);
      const Eigen::Vector3d az(std::sin(pr) * std::cos(yr), std::sin(pr) * std::sin(yr), std::cos(pr));
      vt = env.uvw.dot(ay);
      wt = env.uvw.dot(az);
    }
    const double tangential = std::sqrt(vt * vt + wt * wt);  // (JSBSim's Magnitude(eV, eW))
    if (tangential > 1e-4) {
      const double factor = e.sense * e.p_factor * std::atan2(tangential, v_axial) / tangential;
      at.y() += factor * wt;
      at.z() += factor * vt;
    }
  }
  add_thruster_load(e, v, o.thrust_lbs, env.cg_in, force, moment, &at);
  // torque reaction and the gyroscopic moment, as for the piston engines' propellers
  const Eigen::Vector3d pqr_i(v[index(CoreProperty::VelocitiesPiRadSec)], v[index(CoreProperty::VelocitiesQiRadSec)],
                              v[index(CoreProperty::VelocitiesRiRadSec)]);
  moment += -e.sense * o.torque_lbsft * ax;
  const Eigen::Vector3d h = (rpm * e.spin_momentum_per_rpm) * ax;
  moment += ps.legacy_gyro_sign ? pqr_i.cross(h) : h.cross(pqr_i);
}

void turboprop_set_running(const EngineDef& e, double* v, bool running) {
  const EngineProps& p = e.p;
  if (running) {
    // as the 2020.3 binary does (measured): in Run at N1 = maxn1 from the first step, the
    // propeller at the rpm it has
    const TurbopropSpec& s = *e.turboprop;
    v[p.cutoff] = 0.0;
    v[p.running] = 1.0;
    v[p.starved] = 0.0;
    v[p.starter] = 0.0;
    v[s.p.n1] = s.max_n1;
    v[s.p.oil_temp_k] = 366.0;
    v[s.p.phase] = static_cast<double>(static_cast<int>(TurbinePhase::Run));
    v[s.p.hold_run] = 1.0;
  } else {
    v[p.running] = 0.0;
  }
}

}  // namespace fdm::internal
