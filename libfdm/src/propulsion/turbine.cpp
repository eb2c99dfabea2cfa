// Turbine engine (<turbine_engine>): loading and the per-step model, written from the equations,
// phases and defaults of JSBSim 2020.3's FGTurbine (turbine.hpp lists the elements and
// properties). The turboprop's step is in turboprop.cpp; both are stepped from
// step_turbine_engines() below, after the piston and electric engines of Propulsion::run.
#include "propulsion/turbine.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>  // Vector3d::cross (only declared by Eigen/Core)

#include "propulsion/propulsion_impl.hpp"
#include "propulsion/turboprop.hpp"

namespace fdm::internal {

namespace {

std::string engine_prop(int i, const char* leaf) {
  return "propulsion/engine[" + std::to_string(i) + "]/" + leaf;
}

// JSBSim's rate-limited approach of `x` to `target`: up at `up` per second, down at `down`.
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

// The value of named function k (its output property), or `fallback` when the file has none.
double fn(const TurbineSpec& s, const double* v, int k, double fallback) {
  return k >= 0 ? v[s.pre[static_cast<std::size_t>(k)].output] : fallback;
}

// JSBSim's default spool rate (FGSpoolUp): factor * 90 / (BPR + 3), slowed near idle and in thin
// air, n = min(1, N2norm + 0.1) of the previous run step.
double default_spool_rate(const TurbineSpec& s, double factor, double n2norm, double density_ratio) {
  const double delay = factor * 90.0 / (s.bypass_ratio + 3.0);
  const double n = std::min(1.0, n2norm + 0.1);
  return delay / (1.0 + 3.0 * (1.0 - n) * (1.0 - n) * (1.0 - n) + (1.0 - density_ratio));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Loading

void load_turbine(const xml::Element& e, int i, PropertyCatalog& c, TurbineSpec& s) {
  e.warn_unknown_children({"milthrust", "maxthrust", "bypassratio", "bleed", "tsfc", "atsfc",
                           "idlen1", "idlen2", "maxn1", "maxn2", "ignitionn1", "ignitionn2",
                           "n1spinup", "n2spinup", "n1startrate", "n2startrate", "n1spindown",
                           "n2spindown", "augmented", "augmethod", "injected", "injection-time",
                           "injection-N1-inc", "injection-N2-inc", "disable-windmill", "function",
                           "documentation", "description"});
  s.mil_thrust_lbs = e.child_number("milthrust", "LBS", s.mil_thrust_lbs);
  s.max_thrust_lbs = e.child_number("maxthrust", "LBS", s.max_thrust_lbs);
  s.bypass_ratio = e.child_number("bypassratio", "", s.bypass_ratio);
  s.bleed = e.child_number("bleed", "", s.bleed);
  s.tsfc = e.child_number("tsfc", "", s.tsfc);
  s.atsfc = e.child_number("atsfc", "", s.atsfc);
  s.idle_n1 = e.child_number("idlen1", "", s.idle_n1);
  s.idle_n2 = e.child_number("idlen2", "", s.idle_n2);
  s.max_n1 = e.child_number("maxn1", "", s.max_n1);
  s.max_n2 = e.child_number("maxn2", "", s.max_n2);
  s.ignition_n1 = e.child_number("ignitionn1", "", s.ignition_n1);
  s.ignition_n2 = e.child_number("ignitionn2", "", s.ignition_n2);
  s.n1_spinup = e.child_number("n1spinup", "", s.n1_spinup);
  s.n2_spinup = e.child_number("n2spinup", "", s.n2_spinup);
  s.n1_start_rate = e.child_number("n1startrate", "", s.n1_start_rate);
  s.n2_start_rate = e.child_number("n2startrate", "", s.n2_start_rate);
  s.n1_spindown = e.child_number("n1spindown", "", s.n1_spindown);
  s.n2_spindown = e.child_number("n2spindown", "", s.n2_spindown);
  s.augmented = static_cast<int>(e.child_number("augmented", "", 0.0));
  s.aug_method = static_cast<int>(e.child_number("augmethod", "", 0.0));
  s.injected = static_cast<int>(e.child_number("injected", "", 0.0));
  if (xml::Element t = e.child("injection-time")) {
    s.injection_time_s = t.number();
    s.initial_water_norm = 1.0;
  }
  s.inj_n1_inc = e.child_number("injection-N1-inc", "", 0.0);
  s.inj_n2_inc = e.child_number("injection-N2-inc", "", 0.0);
  s.disable_windmill = e.child_number("disable-windmill", "", 0.0) != 0.0;
  if (!(s.mil_thrust_lbs > 0.0)) e.fail("<turbine_engine>: <milthrust> must be positive");
  if (!(s.max_n1 > s.idle_n1) || !(s.max_n2 > s.idle_n2)) {
    e.fail("<turbine_engine>: <maxn1>/<maxn2> must exceed <idlen1>/<idlen2>");
  }
  if (!(s.n1_spindown > 0.0) || !(s.n2_spindown > 0.0)) {
    e.fail("<turbine_engine>: <n1spindown>/<n2spindown> must be positive");
  }
  s.idle_ff_pph = std::pow(s.mil_thrust_lbs, 0.2) * 107.0;

  // Functions: JSBSim publishes the eight it knows under propulsion/engine[#]/, the others under
  // their own names; type="post" ones run after the engine.
  struct Named {
    const char* name;
    int TurbineSpec::*slot;
  };
  static const Named kNamed[] = {
      {"IdleThrust", &TurbineSpec::idle_thrust},   {"MilThrust", &TurbineSpec::mil_thrust},
      {"AugThrust", &TurbineSpec::aug_thrust},     {"Injection", &TurbineSpec::injection},
      {"N1SpoolUp", &TurbineSpec::n1_spool_up},    {"N1SpoolDown", &TurbineSpec::n1_spool_down},
      {"N2SpoolUp", &TurbineSpec::n2_spool_up},    {"N2SpoolDown", &TurbineSpec::n2_spool_down}};
  for (const xml::Element& fe : e.children("function")) {
    const std::string name = fe.attribute("name");
    const std::string type = fe.attribute("type");
    CompileOptions options;
    options.hash_index = i;
    int* slot = nullptr;
    for (const Named& n : kNamed) {
      if (name == n.name) {
        options.output_name = std::string("propulsion/engine[#]/") + n.name;
        slot = &(s.*n.slot);
      }
    }
    if (type == "post" && !slot) {
      EngineFunction f{compile_function(fe, c, options), kNoProperty};
      f.output = f.f.output();
      s.post.push_back(std::move(f));
      continue;
    }
    if (!type.empty() && type != "pre" && type != "post") {
      fe.fail("<function type=\"" + type + "\">: expected pre or post");
    }
    EngineFunction f{compile_function(fe, c, options), kNoProperty};
    f.output = f.f.output();
    if (f.output == kNoProperty) {
      fe.warn("<function> without a name= in an engine file: its value is not used");
    }
    if (slot) *slot = static_cast<int>(s.pre.size());
    s.pre.push_back(std::move(f));
  }
  if (s.idle_thrust < 0) e.fail("<turbine_engine>: no <function name=\"IdleThrust\"> (JSBSim needs it)");
  if (s.mil_thrust < 0) e.fail("<turbine_engine>: no <function name=\"MilThrust\"> (JSBSim needs it)");
  if (s.augmented == 1 && s.aug_thrust < 0) {
    e.fail("<turbine_engine>: <augmented> 1 without a <function name=\"AugThrust\">");
  }
  if (s.injected == 1 && s.injection < 0) {
    e.fail("<turbine_engine>: <injected> 1 without a <function name=\"Injection\">");
  }

  // what the step reads of the flight condition, computed every step once named
  for (const char* name : {"velocities/mach", "aero/qbar-psf", "atmosphere/rho-sl-slugs_ft3"}) c.intern(name);
  TurbineProps& p = s.p;
  p.n1 = c.intern(engine_prop(i, "n1"));
  p.n2 = c.intern(engine_prop(i, "n2"));
  p.phase = c.intern(engine_prop(i, "phase"));
  p.augmentation = c.intern(engine_prop(i, "augmentation"));
  p.injection = c.intern(engine_prop(i, "injection_cmd"));
  p.seized = c.intern(engine_prop(i, "seized"));
  p.stalled = c.intern(engine_prop(i, "stalled"));
  p.bleed = c.intern(engine_prop(i, "bleed-factor"));
  c.set_default_value(p.bleed, s.bleed);
  p.max_n1 = c.intern(engine_prop(i, "MaxN1"));
  c.set_default_value(p.max_n1, s.max_n1);
  p.max_n2 = c.intern(engine_prop(i, "MaxN2"));
  c.set_default_value(p.max_n2, s.max_n2);
  p.injection_timer = c.intern(engine_prop(i, "InjectionTimer"));
  p.water_norm = c.intern(engine_prop(i, "InjWaterNorm"));
  c.set_default_value(p.water_norm, s.initial_water_norm);
  p.inj_n1_inc = c.intern(engine_prop(i, "InjN1increment"));
  c.set_default_value(p.inj_n1_inc, s.inj_n1_inc);
  p.inj_n2_inc = c.intern(engine_prop(i, "InjN2increment"));
  c.set_default_value(p.inj_n2_inc, s.inj_n2_inc);
  p.tsfc = c.intern(engine_prop(i, "tsfc"));
  c.set_default_value(p.tsfc, s.tsfc);
  p.atsfc = c.intern(engine_prop(i, "atsfc"));
  c.set_default_value(p.atsfc, s.atsfc);
  p.egt_degc = c.intern(engine_prop(i, "egt-degC"));
  c.set_default_value(p.egt_degc, 15.0);
  p.epr = c.intern(engine_prop(i, "epr"));
  c.set_default_value(p.epr, 1.0);
  p.oil_pressure_psi = c.intern(engine_prop(i, "oil-pressure-psi"));
  p.oil_temp_degf = c.intern(engine_prop(i, "oil-temperature-degF"));
  c.set_default_value(p.oil_temp_degf, 59.0);
  p.nozzle = c.intern(engine_prop(i, "nozzle-pos-norm"));
  c.set_default_value(p.nozzle, 1.0);
  p.n2norm = c.intern(engine_prop(i, "internal/n2-norm"));
  p.fuel_flow_pph = c.intern(engine_prop(i, "internal/fuel-flow-pph"));
  p.oil_temp_k = c.intern(engine_prop(i, "internal/oil-temperature-K"));
  c.set_default_value(p.oil_temp_k, 288.15);
  p.hold_run = c.intern(engine_prop(i, "internal/hold-run"));
}

// ---------------------------------------------------------------------------------------------
// The model

double turbine_trim_thrust(const TurbineSpec& s, const double* v, double throttle_in,
                           bool injection_on, bool& augmentation) {
  double throttle = throttle_in, augment_cmd = 0.0;
  if (throttle > 1.0) {
    augment_cmd = throttle - 1.0;
    throttle -= augment_cmd;
  }
  const double idle = s.mil_thrust_lbs * fn(s, v, s.idle_thrust, 0.0);
  const double mil = (s.mil_thrust_lbs - idle) * fn(s, v, s.mil_thrust, 0.0);
  const double n2_factor = v[s.p.max_n2] - s.idle_n2;
  const double n2 = s.idle_n2 + throttle * n2_factor;
  const double n2norm = (n2 - s.idle_n2) / n2_factor;
  double thrust = (idle + mil * n2norm * n2norm) * (1.0 - v[s.p.bleed]);
  if (s.aug_method == 1) augmentation = throttle > 0.99 && n2 > 97.0;
  if (s.augmented == 1 && augmentation && s.aug_method < 2) {
    thrust = s.max_thrust_lbs * fn(s, v, s.aug_thrust, 1.0);
  }
  if (s.aug_method == 2 && augment_cmd > 0.0) {
    const double diff = s.max_thrust_lbs * fn(s, v, s.aug_thrust, 1.0) - thrust;
    thrust += diff * std::min(augment_cmd, 1.0);
  }
  if (s.injected == 1 && injection_on) thrust *= fn(s, v, s.injection, 1.0);
  return thrust;
}

void consume_turbine_fuel(const PropulsionData& d, const EngineDef& e, double* v, double fuel_pps, double dt) {
  if (v[d.fuel_freeze] != 0.0) return;
  double best = 1e300;
  int count = 0;
  for (const FuelFeed& f : e.fuel_feeds) {
    const double pr = std::floor(v[f.priority]);
    if (!(pr >= 1.0) || !(v[f.contents] > f.unusable_lbs(v))) continue;
    if (pr < best) best = pr, count = 0;
    if (pr == best) ++count;
  }
  const EngineProps& p = e.p;
  v[p.starved] = count == 0 ? 1.0 : 0.0;
  if (count == 0) return;
  const double need = fuel_pps * dt;
  v[p.fuel_used_lbs] += need;
  const double share = need / count;
  for (const FuelFeed& f : e.fuel_feeds) {
    if (std::floor(v[f.priority]) != best || !(v[f.contents] > f.unusable_lbs(v))) continue;
    v[f.contents] = std::max(f.unusable_lbs(v), v[f.contents] - share);  // no lower than the unusable fuel
  }
}

namespace {

// One turbine step (JSBSim's FGTurbine::Calculate and its phase functions). Returns the thrust
// before the thruster, lbf.
double turbine_engine_step(const EngineDef& e, double* v, const TurbineEnv& env) {
  const TurbineSpec& s = *e.turbine;
  const EngineProps& p = e.p;
  const TurbineProps& q = s.p;
  const double dt = env.settle ? 0.0 : env.dt_s;
  double throttle = v[p.throttle], augment_cmd = 0.0;
  if (throttle > 1.0) {
    augment_cmd = throttle - 1.0;
    throttle -= augment_cmd;
  }
  if (v[q.hold_run] != 0.0) {
    if (env.settle && !env.trimming) {
      // just started (turbine_set_running): an evaluation at dt = 0 (the initial condition's)
      // leaves the engine in Run at its state; the thrust is that state's
      const double idle = s.mil_thrust_lbs * fn(s, v, s.idle_thrust, 0.0);
      const double mil = (s.mil_thrust_lbs - idle) * fn(s, v, s.mil_thrust, 0.0);
      const double n2norm = v[q.n2norm];
      return (idle + mil * n2norm * n2norm) * (1.0 - v[q.bleed]);
    }
    v[q.hold_run] = 0.0;
  }
  auto phase = static_cast<TurbinePhase>(static_cast<int>(v[q.phase]));
  bool running = v[p.running] != 0.0, cutoff = v[p.cutoff] != 0.0, starter = v[p.starter] != 0.0;
  const bool starved = v[p.starved] != 0.0;
  double n1 = v[q.n1], n2 = v[q.n2], n2norm = v[q.n2norm];
  double ff = v[q.fuel_flow_pph], egt = v[q.egt_degc], oil_t = v[q.oil_temp_k];
  double oil_p = v[q.oil_pressure_psi], nozzle = v[q.nozzle], epr = v[q.epr];
  bool augmentation = v[q.augmentation] != 0.0, injection = v[q.injection] != 0.0;
  bool stalled = v[q.stalled] != 0.0, cranking = v[p.cranking] != 0.0;
  const double tat = env.tat_c, qbar = env.qbar_psf;

  // When a trim ends, the engine runs at the steady state of its throttle, or is off.
  if (phase == TurbinePhase::Trim && dt > 0.0) {
    if (running && !starved) {
      phase = TurbinePhase::Run;
      n2 = s.idle_n2 + throttle * (v[q.max_n2] - s.idle_n2);
      n1 = s.idle_n1 + throttle * (v[q.max_n1] - s.idle_n1);
      oil_t = 366.0;
      cutoff = false;
    } else {
      phase = TurbinePhase::Off;
      cutoff = true;
      egt = tat;
    }
  }
  if (!running && cutoff && starter && phase == TurbinePhase::Off) phase = TurbinePhase::SpinUp;
  if ((starter || qbar > 30.0) && !running && !cutoff && n2 > 15.0) phase = TurbinePhase::Start;
  if (cutoff && phase != TurbinePhase::SpinUp) phase = TurbinePhase::Off;
  if (dt == 0.0) phase = TurbinePhase::Trim;
  if (starved) phase = TurbinePhase::Off;
  if (stalled) phase = TurbinePhase::Stall;
  if (v[q.seized] != 0.0) phase = TurbinePhase::Seize;

  double thrust = 0.0;
  switch (phase) {
    case TurbinePhase::Off:
      running = false;
      ff = seek(ff, 0.0, 1000.0, 10000.0, dt);
      if (!s.disable_windmill) {
        // (the + 0.1 lets a windmilling engine at rest start turning)
        n1 = seek(n1, qbar / 10.0, n1 / 2.0 + 0.1, n1 / s.n1_spindown, dt);
        n2 = seek(n2, qbar / 15.0, n2 / 2.0 + 0.1, n2 / s.n2_spindown, dt);
      } else {
        n1 = seek(n1, 0.0, n1 / 2.0, n1 / s.n1_spindown, dt);
        n2 = seek(n2, 0.0, n2 / 2.0, n2 / s.n2_spindown, dt);
      }
      egt = seek(egt, tat, 11.7, 7.3, dt);
      oil_t = seek(oil_t, tat + 273.0, 0.2, 0.2, dt);
      oil_p = n2 * 0.62;
      nozzle = seek(nozzle, 1.0, 0.8, 0.8, dt);
      epr = seek(epr, 1.0, 0.2, 0.2, dt);
      augmentation = false;
      break;
    case TurbinePhase::Run: {
      const double idle = s.mil_thrust_lbs * fn(s, v, s.idle_thrust, 0.0);
      const double mil = (s.mil_thrust_lbs - idle) * fn(s, v, s.mil_thrust, 0.0);
      running = true;
      starter = false;
      double n1_factor = v[q.max_n1] - s.idle_n1, n2_factor = v[q.max_n2] - s.idle_n2;
      const bool injecting = s.injected == 1 && injection && v[q.water_norm] > 0.0;
      if (injecting) {
        n1_factor += v[q.inj_n1_inc];
        n2_factor += v[q.inj_n2_inc];
      }
      const double sigma = env.density_ratio;
      const double n2_up = s.n2_spool_up >= 0 ? fn(s, v, s.n2_spool_up, 0.0) : default_spool_rate(s, 1.0, n2norm, sigma);
      const double n2_down = s.n2_spool_down >= 0 ? fn(s, v, s.n2_spool_down, 0.0) : default_spool_rate(s, 3.0, n2norm, sigma);
      const double n1_up = s.n1_spool_up >= 0 ? fn(s, v, s.n1_spool_up, 0.0) : default_spool_rate(s, 1.0, n2norm, sigma);
      const double n1_down = s.n1_spool_down >= 0 ? fn(s, v, s.n1_spool_down, 0.0) : default_spool_rate(s, 2.4, n2norm, sigma);
      n2 = seek(n2, s.idle_n2 + throttle * n2_factor, n2_up, n2_down, dt);
      n1 = seek(n1, s.idle_n1 + throttle * n1_factor, n1_up, n1_down, dt);
      n2norm = (n2 - s.idle_n2) / n2_factor;
      thrust = idle + mil * n2norm * n2norm;
      egt = tat + 363.1 + throttle * 357.1;
      oil_p = n2 * 0.62;
      oil_t = seek(oil_t, 366.0, 1.2, 0.1, dt);
      if (!augmentation) {
        const double tsfc = s.tsfc * std::sqrt(env.t_r / 389.7) * (0.84 + (1.0 - n2norm) * (1.0 - n2norm));
        v[q.tsfc] = tsfc;
        ff = seek(ff, thrust * tsfc, 1000.0, 10000.0, dt);
        if (ff < s.idle_ff_pph) ff = s.idle_ff_pph;
        nozzle = seek(nozzle, 1.0 - n2norm, 0.8, 0.8, dt);
        thrust *= 1.0 - v[q.bleed];
        epr = 1.0 + thrust / s.mil_thrust_lbs;
      }
      if (s.aug_method == 1) augmentation = throttle > 0.99 && n2 > 97.0;
      if (s.augmented == 1 && augmentation && s.aug_method < 2) {
        thrust = fn(s, v, s.aug_thrust, 1.0) * s.max_thrust_lbs;
        ff = seek(ff, thrust * s.atsfc, 5000.0, 10000.0, dt);
        nozzle = seek(nozzle, 1.0, 0.8, 0.8, dt);
      }
      if (s.aug_method == 2) {
        if (augment_cmd > 0.0) {
          augmentation = true;
          const double diff = s.max_thrust_lbs * fn(s, v, s.aug_thrust, 1.0) - thrust;
          thrust += diff * std::min(augment_cmd, 1.0);
          ff = seek(ff, thrust * s.atsfc, 5000.0, 10000.0, dt);
          nozzle = seek(nozzle, 1.0, 0.8, 0.8, dt);
        } else {
          augmentation = false;
        }
      }
      if (injecting) {
        const double timer = v[q.injection_timer] + dt;
        v[q.injection_timer] = timer;
        if (timer < s.injection_time_s) {
          thrust *= fn(s, v, s.injection, 1.0);
          v[q.water_norm] = 1.0 - timer / s.injection_time_s;
        } else {
          injection = false;
          v[q.water_norm] = 0.0;
        }
      }
      if (cutoff || starved) phase = TurbinePhase::Off;
      break;
    }
    case TurbinePhase::SpinUp:
      running = false;
      ff = 0.0;
      n2 = seek(n2, s.ignition_n2, s.n2_spinup, n2 / 2.0, dt);
      n1 = seek(n1, s.ignition_n1, s.n1_spinup, n1 / 2.0, dt);
      egt = seek(egt, tat, 11.7, 7.3, dt);
      oil_p = n2 * 0.62;
      oil_t = seek(oil_t, tat + 273.0, 0.2, 0.2, dt);
      epr = 1.0;
      nozzle = 1.0;
      if (!starter) phase = TurbinePhase::Off;
      break;
    case TurbinePhase::Start:
      if (n2 > 15.0 && !starved) {
        cranking = true;
        if (n2 < s.idle_n2) {
          n2 = seek(n2, s.idle_n2, s.n2_start_rate, n2 / 2.0, dt);
          n1 = seek(n1, s.idle_n1, s.n1_start_rate, n1 / 2.0, dt);
          egt = seek(egt, tat + 363.1, 21.3, 7.3, dt);
          ff = s.idle_ff_pph * n2 / s.idle_n2;
          oil_p = n2 * 0.62;
          if (!starter && qbar < 30.0) phase = TurbinePhase::Off;  // start aborted
        } else {
          phase = TurbinePhase::Run;
          running = true;
          starter = false;
          cranking = false;
        }
      } else {
        phase = TurbinePhase::Off;
        starter = false;
      }
      break;
    case TurbinePhase::Stall:
      egt = tat + 903.14;
      ff = s.idle_ff_pph;
      n1 = seek(n1, qbar / 10.0, 0.0, n1 / 10.0, dt);
      n2 = seek(n2, qbar / 15.0, 0.0, n2 / 10.0, dt);
      if (throttle < 0.01) {  // the stall clears at idle throttle
        phase = TurbinePhase::Run;
        stalled = false;
      }
      break;
    case TurbinePhase::Seize:
      n2 = 0.0;
      n1 = seek(n1, qbar / 20.0, 0.0, n1 / 15.0, dt);
      ff = cutoff ? 0.0 : s.idle_ff_pph;
      oil_p = 0.0;
      oil_t = seek(oil_t, tat + 273.0, 0.0, 0.2, dt);
      running = false;
      break;
    case TurbinePhase::Trim:
      thrust = turbine_trim_thrust(s, v, v[p.throttle], injection, augmentation);
      break;
  }

  v[q.phase] = static_cast<double>(static_cast<int>(phase));
  v[p.running] = running ? 1.0 : 0.0;
  v[p.cutoff] = cutoff ? 1.0 : 0.0;
  v[p.starter] = starter ? 1.0 : 0.0;
  v[p.cranking] = cranking ? 1.0 : 0.0;
  v[q.n1] = n1;
  v[q.n2] = n2;
  v[q.n2norm] = n2norm;
  v[q.fuel_flow_pph] = ff;
  v[q.egt_degc] = egt;
  v[q.oil_temp_k] = oil_t;
  v[q.oil_temp_degf] = (oil_t - 273.15) * 1.8 + 32.0;
  v[q.oil_pressure_psi] = oil_p;
  v[q.nozzle] = nozzle;
  v[q.epr] = epr;
  v[q.augmentation] = augmentation ? 1.0 : 0.0;
  v[q.injection] = injection ? 1.0 : 0.0;
  v[q.stalled] = stalled ? 1.0 : 0.0;
  return thrust;
}

}  // namespace

Eigen::Vector3d thrust_axis(double pitch_rad, double yaw_rad) {
  // (the usual unturned thruster without the trigonometric calls: the same numbers)
  if (pitch_rad == 0.0 && yaw_rad == 0.0) return Eigen::Vector3d(1.0, 0.0, -pitch_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  return Eigen::Vector3d(cp * std::cos(yaw_rad), cp * std::sin(yaw_rad), -sp);
}

void add_thruster_load(const EngineDef& e, const double* v, double thrust_lbs, const Eigen::Vector3d& cg_in,
                       Eigen::Vector3d& force, Eigen::Vector3d& moment, const Eigen::Vector3d* location_in) {
  const Eigen::Vector3d f = thrust_lbs * thrust_axis(v[e.p.pitch_angle], v[e.p.yaw_angle]);
  const Eigen::Vector3d& at = location_in ? *location_in : e.thruster_location_in;
  const Eigen::Vector3d arm_ft((cg_in.x() - at.x()) / 12.0, (at.y() - cg_in.y()) / 12.0,
                               (cg_in.z() - at.z()) / 12.0);
  force += f;
  moment += arm_ft.cross(f);
}

void run_engine_functions(const std::vector<EngineFunction>& fs, double* v, Rng* rng) {
  for (const EngineFunction& f : fs) {
    const double x = f.f.evaluate(v, rng);
    if (f.output != kNoProperty) v[f.output] = x;
  }
}

void step_turbine_engines(const PropulsionData& d, double* v, const TurbineEnv& env,
                          Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  for (const EngineDef& e : d.engines) {
    if (e.type != EngineType::Turbine && e.type != EngineType::Turboprop) continue;
    const EngineProps& p = e.p;
    // A written engine[i]/set-running starts or stops the engine now.
    if (v[p.set_running] != v[p.running_seen]) turbine_set_running(e, v, v[p.set_running] != 0.0);
    if (e.type == EngineType::Turboprop) {
      step_turboprop(d, e, v, env, force, moment);
    } else {
      const TurbineSpec& s = *e.turbine;
      run_engine_functions(s.pre, v, env.rng);
      const double raw = turbine_engine_step(e, v, env);
      // JSBSim's direct thruster: the engine's thrust turned by the reverser
      const double reverser = v[p.reverser_angle];
      const double thrust = reverser == 0.0 ? raw : std::cos(reverser) * raw;
      v[p.thrust_lbs] = thrust;
      run_engine_functions(s.post, v, env.rng);
      const double fuel_pps = v[s.p.fuel_flow_pph] / 3600.0;
      if (!env.settle) consume_turbine_fuel(d, e, v, fuel_pps, env.dt_s);
      v[p.fuel_flow_pps] = fuel_pps;
      v[p.fuel_flow_gph] = fuel_pps * e.gph_per_pps;
      add_thruster_load(e, v, thrust, env.cg_in, force, moment);
    }
    v[p.set_running] = v[p.running];
    v[p.running_seen] = v[p.running];
  }
}

void turbine_set_running(const EngineDef& e, double* v, bool running) {
  const EngineProps& p = e.p;
  if (e.type == EngineType::Turboprop) {
    turboprop_set_running(e, v, running);
  } else if (running) {
    // the steady state at full throttle (JSBSim 2020.3 runs the engine to its steady state
    // with the throttle at 1; measured: N1 = maxn1, N2 = maxn2 on the first step)
    const TurbineSpec& s = *e.turbine;
    const TurbineProps& q = s.p;
    v[p.cutoff] = 0.0;
    v[p.running] = 1.0;
    v[p.starved] = 0.0;
    v[p.starter] = 0.0;
    v[q.n2] = v[q.max_n2];
    v[q.n1] = v[q.max_n1];
    v[q.n2norm] = 1.0;
    const double idle = s.mil_thrust_lbs * fn(s, v, s.idle_thrust, 0.0);
    const double thrust = idle + (s.mil_thrust_lbs - idle) * fn(s, v, s.mil_thrust, 0.0);
    v[q.fuel_flow_pph] = std::max(s.idle_ff_pph, thrust * s.tsfc * 0.84 * std::sqrt(std::max(v[index(CoreProperty::AtmosphereTR)], 1.0) / 389.7));
    v[q.oil_temp_k] = 366.0;
    v[q.phase] = static_cast<double>(static_cast<int>(TurbinePhase::Run));
    v[q.hold_run] = 1.0;
  } else {
    v[p.running] = 0.0;
  }
  v[p.set_running] = v[p.running];
  v[p.running_seen] = v[p.running];
}

}  // namespace fdm::internal
