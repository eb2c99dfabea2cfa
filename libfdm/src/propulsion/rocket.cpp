// Rocket engine (<rocket_engine>): loading, properties and the per-step model, as JSBSim 2020.3
// computes it (our own implementation of the equations its FGRocket documents and uses).
//
// Each step, in JSBSim's order:
//  1. The engine's thrust from the propellant the previous step drew: flow = (fuel + oxidizer
//     drawn) / dt, and the propellant burnt so far grows by it.
//     - Solid (a <thrust_table>): once the throttle reads exactly 1, or the motor has burnt for a
//       while, and not starved: vacuum thrust = table(propellant burnt) * (1 + thrust variation)
//       * (1 + total Isp variation), times sin(pi/2 * burn time / <builduptime>) during the
//       build-up; the burn time grows by dt. Nothing stops it but starvation.
//     - Liquid: below <minthrottle> or starved it flames out (no thrust); else the power fraction
//       is the throttle and the vacuum thrust Isp * flow.
//  2. The thruster: a <nozzle> gives max(0, vacuum thrust - p_amb * <area>), a <direct> thruster
//     the vacuum thrust. Total impulse and total vacuum impulse integrate both.
//  3. The propellant for the next step (not while trimming or with propulsion/fuel_freeze): of
//     the engine's FUEL feed tanks, those of the best priority (1 ... number of tanks; 0 does not
//     feed) holding more than their unusable fuel share the fuel need equally; OXIDIZER feed
//     tanks the same for the oxidizer. With no such fuel tank, or oxidizer tanks but none with
//     oxidizer, the engine is starved and draws nothing (the last draw is kept, as JSBSim keeps
//     it). Fuel flow: solid, vacuum thrust / Isp / (1 + total Isp variation); liquid, propellant
//     flow max / (1 + mixture ratio) * power fraction, oxidizer flow the rest. A tank gives at
//     most down to its unusable fuel.
// Like JSBSim, a rocket does not count propulsion/engine[i]/fuel-used-lbs.
#include <cmath>

#include <Eigen/Geometry>  // Vector3d::cross (only declared by Eigen/Core)

#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

namespace {

std::string rocket_prop(int i, const char* leaf) {
  return "propulsion/engine[" + std::to_string(i) + "]/" + leaf;
}

// The feed tanks of one kind (oxidizer or fuel) at the best priority that hold more than their
// unusable fuel, as JSBSim looks for them (priorities 1 up to the number of tanks). `seen`: a feed
// tank of that kind with a non-zero priority exists.
int feed_level(const PropulsionData& d, const EngineDef& e, const double* v, bool oxidizer,
               int& count, bool& seen) {
  count = 0;
  seen = false;
  const int levels = static_cast<int>(d.tanks.size());
  for (int level = 1; level <= levels; ++level) {
    for (int ti : e.feeds) {
      const TankDef& t = d.tanks[static_cast<std::size_t>(ti)];
      if (t.oxidizer != oxidizer) continue;
      const double pr = v[t.priority];
      if (!(pr >= 1.0)) continue;  // 0 (and below): not fed
      seen = true;
      if (static_cast<int>(pr) != level) continue;
      if (v[t.contents] > v[t.unusable_gal] * t.density_lbs_gal) ++count;
    }
    if (count > 0) return level;
  }
  return 0;
}

void drain_level(const PropulsionData& d, const EngineDef& e, double* v, bool oxidizer, int level,
                 double share_lbs) {
  for (int ti : e.feeds) {
    const TankDef& t = d.tanks[static_cast<std::size_t>(ti)];
    if (t.oxidizer != oxidizer || !(v[t.priority] >= 1.0) || static_cast<int>(v[t.priority]) != level) continue;
    if (!(v[t.contents] > v[t.unusable_gal] * t.density_lbs_gal)) continue;
    tank_drain(v, t, share_lbs);
  }
}

}  // namespace

double rocket_table_thrust_lbs(const RocketSpec& s, double burnt_lbs) {
  const std::vector<double>& x = s.table_burnt_lbs;
  const std::vector<double>& y = s.table_thrust_lbs;
  if (x.empty()) return 0.0;
  if (!(burnt_lbs > x.front())) return y.front();
  if (burnt_lbs >= x.back()) return y.back();
  std::size_t k = 0;
  while (!(burnt_lbs < x[k + 1])) ++k;
  const double f = (burnt_lbs - x[k]) / (x[k + 1] - x[k]);
  return y[k] + f * (y[k + 1] - y[k]);
}

void load_rocket(const xml::Element& e, RocketSpec& s) {
  e.warn_unknown_children({"isp", "builduptime", "maxthrottle", "minthrottle", "slfuelflowmax",
                           "sloxiflowmax", "propflowmax", "mixtureratio", "thrust_table",
                           "variation", "function", "documentation", "description"});
  const xml::Element isp = e.required_child("isp");
  if (isp.child("function")) isp.fail("<isp> as a <function> is not supported; give a number (seconds)");
  s.isp_s = isp.number();
  if (!(s.isp_s > 0.0)) isp.fail("<isp> must be positive (seconds)");
  s.buildup_time_s = e.child_number("builduptime", "SEC", 0.0);
  s.max_throttle = e.child_number("maxthrottle", "", 1.0);
  s.min_throttle = e.child_number("minthrottle", "", 0.0);
  if (xml::Element fuel = e.child("slfuelflowmax")) {
    const double fuel_pps = fuel.number("LBS/SEC");
    const double oxi_pps = e.child_number("sloxiflowmax", "LBS/SEC", 0.0);
    if (!(fuel_pps > 0.0)) fuel.fail("<slfuelflowmax> must be positive");
    if (oxi_pps < 0.0) e.required_child("sloxiflowmax").fail("<sloxiflowmax> must not be negative");
    s.prop_flow_max_pps = fuel_pps + oxi_pps;
    s.mixture_ratio = oxi_pps / fuel_pps;
  } else if (xml::Element flow = e.child("propflowmax")) {
    s.prop_flow_max_pps = flow.number("LBS/SEC");
    if (s.prop_flow_max_pps < 0.0) flow.fail("<propflowmax> must not be negative");
    s.mixture_ratio = e.child_number("mixtureratio", "", 0.0);
    if (s.mixture_ratio < 0.0) e.required_child("mixtureratio").fail("<mixtureratio> must not be negative");
  }
  if (xml::Element t = e.child("thrust_table")) {
    const LookupTable table = parse_lookup_table(t);
    if (table.two_d()) t.fail("<thrust_table> must be 1-D (vacuum thrust, lbs, of the propellant burnt, lbs)");
    s.solid = true;
    s.table_burnt_lbs = table.rows;
    s.table_thrust_lbs = table.data;
    if (xml::Element var = e.child("variation")) {
      var.warn_unknown_children({"thrust", "total_isp", "documentation", "description"});
      s.thrust_variation = var.child_number("thrust", "", 0.0);
      s.isp_variation = var.child_number("total_isp", "", 0.0);
      if (!(s.isp_variation > -1.0)) var.required_child("total_isp").fail("<total_isp> variation must be above -1");
    }
  } else if (xml::Element var = e.child("variation")) {
    var.warn("<variation> applies to solid motors (with a <thrust_table>) only; ignored, as JSBSim does");
  }
  if (!s.solid && !(s.prop_flow_max_pps > 0.0)) {
    e.warn("liquid rocket engine without <slfuelflowmax> or <propflowmax>: it burns nothing and gives no thrust");
  }
  for (const xml::Element& f : e.children("function")) {
    f.warn("<function> in a rocket engine is not supported; ignored");
  }
}

void intern_rocket_properties(int i, EngineDef& e, PropertyCatalog& c) {
  RocketSpec& s = e.rocket;
  RocketProps& p = s.p;
  p.vacuum_thrust = c.intern(rocket_prop(i, "vacuum-thrust_lbs"));
  p.total_impulse = c.intern(rocket_prop(i, "total-impulse"));
  p.total_vac_impulse = c.intern(rocket_prop(i, "total-vac-impulse"));
  p.oxi_flow = c.intern(rocket_prop(i, "oxi-flow-rate-pps"));
  p.isp = c.intern(rocket_prop(i, "isp"));
  c.set_default_value(p.isp, s.isp_s);
  p.mixture_ratio = c.intern(rocket_prop(i, "mixture-ratio"));
  c.set_default_value(p.mixture_ratio, s.mixture_ratio);
  p.thrust_variation = c.intern(rocket_prop(i, "thrust-variation_pct"));
  c.set_default_value(p.thrust_variation, s.thrust_variation);
  p.isp_variation = c.intern(rocket_prop(i, "total-isp-variation_pct"));
  c.set_default_value(p.isp_variation, s.isp_variation);
  p.throttle_cmd = c.intern("fcs/throttle-cmd-norm[" + std::to_string(i) + "]");
  p.burn_time = c.intern(rocket_prop(i, "internal/burn-time-s"));
  p.total_expended = c.intern(rocket_prop(i, "internal/propellant-expended-lbs"));
  p.fuel_expended = c.intern(rocket_prop(i, "internal/fuel-drawn-lbs"));
  p.oxi_expended = c.intern(rocket_prop(i, "internal/oxidizer-drawn-lbs"));
  p.flameout = c.intern(rocket_prop(i, "internal/flameout"));
  p.pct_power = c.intern(rocket_prop(i, "internal/power-fraction"));
}

void rocket_init_running(const EngineDef& e, double* v, double p_amb_psf) {
  const RocketSpec& s = e.rocket;
  const RocketProps& rp = s.p;
  if (!s.solid || v[e.p.starved] != 0.0) return;
  // JSBSim 2020.3 runs the engine at throttle 1 in steps of 0.5 s, burning nothing, until its
  // thrust has stayed the same (within 1e-4 lbs) for 121 steps (at most 6000): each step
  // advances the burn time and adds to the total impulses
  constexpr double kStep = 0.5;
  const double vac_full = rocket_table_thrust_lbs(s, v[rp.total_expended]) *
                          (v[rp.thrust_variation] + 1.0) * (v[rp.isp_variation] + 1.0);
  double burn_time = v[rp.burn_time], last = 0.0;
  int same = 0;
  for (int k = 0; k < 6000 && same <= 120; ++k) {
    double vac = vac_full;
    if (burn_time <= s.buildup_time_s && s.buildup_time_s > 0.0) {
      vac *= std::sin(burn_time / s.buildup_time_s * units::kPi / 2.0);
    }
    burn_time += kStep;
    const double thrust = e.thruster == ThrusterType::Nozzle ? nozzle_thrust_lbs(e.nozzle, vac, p_amb_psf) : vac;
    same = std::fabs(last - thrust) < 0.0001 ? same + 1 : 0;
    last = thrust;
    // (JSBSim's impulses count these steps too)
    v[rp.total_impulse] += thrust * kStep;
    v[rp.total_vac_impulse] += vac * kStep;
  }
  v[rp.burn_time] = burn_time;
}

void rocket_step(const PropulsionData& d, const EngineDef& e, double* v, double p_amb_psf,
                 const Eigen::Vector3d& cg_in, double dt, bool settle, Eigen::Vector3d& force_lbf,
                 Eigen::Vector3d& moment_lbsft) {
  const RocketSpec& s = e.rocket;
  const RocketProps& rp = s.p;
  const EngineProps& p = e.p;
  // engine[i]/set-running written: the running flag follows (a rocket's model does not read it)
  if (v[p.set_running] != v[p.running_seen]) v[p.running] = v[p.set_running] != 0.0 ? 1.0 : 0.0;

  const double throttle = v[p.throttle];
  const bool starved = v[p.starved] != 0.0;
  double vac = v[rp.vacuum_thrust];
  if (!settle) {
    // 1. thrust from the propellant drawn by the previous step
    const double drawn = v[rp.fuel_expended] + v[rp.oxi_expended];
    const double flow_pps = drawn / dt;
    v[rp.total_expended] += drawn;
    if (s.solid) {
      const double burn_time = v[rp.burn_time];
      if ((throttle == 1.0 || burn_time > 0.0) && !starved) {
        vac = rocket_table_thrust_lbs(s, v[rp.total_expended]) * (v[rp.thrust_variation] + 1.0) *
              (v[rp.isp_variation] + 1.0);
        if (burn_time <= s.buildup_time_s && s.buildup_time_s > 0.0) {
          vac *= std::sin(burn_time / s.buildup_time_s * units::kPi / 2.0);
        }
        v[rp.burn_time] = burn_time + dt;
      } else {
        vac = 0.0;
      }
    } else if (throttle < s.min_throttle || starved) {
      v[rp.pct_power] = 0.0;
      v[rp.flameout] = 1.0;
      vac = 0.0;
    } else {
      v[rp.pct_power] = throttle;
      v[rp.flameout] = 0.0;
      vac = v[rp.isp] * flow_pps;
    }
  }
  // 2. the thruster
  const double thrust =
      e.thruster == ThrusterType::Nozzle ? nozzle_thrust_lbs(e.nozzle, vac, p_amb_psf) : vac;
  if (!settle) {
    v[rp.total_impulse] += thrust * dt;
    v[rp.total_vac_impulse] += vac * dt;
  }
  v[rp.vacuum_thrust] = vac;
  v[p.thrust_lbs] = thrust;

  // 3. propellant for the next step
  if (!settle && v[d.fuel_freeze] == 0.0) {
    int fuel_tanks = 0, oxi_tanks = 0;
    bool fuel_seen = false, oxi_seen = false;
    const int fuel_level = feed_level(d, e, v, false, fuel_tanks, fuel_seen);
    const int oxi_level = feed_level(d, e, v, true, oxi_tanks, oxi_seen);
    const bool now_starved = fuel_tanks == 0 || (oxi_seen && oxi_tanks == 0);
    v[p.starved] = now_starved ? 1.0 : 0.0;
    if (!now_starved) {
      const double pct = v[rp.pct_power];
      const double mxr = v[rp.mixture_ratio];
      const double fuel_pps = s.solid ? vac / v[rp.isp] / (1.0 + v[rp.isp_variation])
                                      : s.prop_flow_max_pps / (1.0 + mxr) * pct;
      const double oxi_pps = s.prop_flow_max_pps * mxr / (1.0 + mxr) * pct;
      const double fuel_lbs = fuel_pps * dt, oxi_lbs = oxi_pps * dt;
      drain_level(d, e, v, false, fuel_level, fuel_lbs / fuel_tanks);
      if (oxi_tanks > 0) drain_level(d, e, v, true, oxi_level, oxi_lbs / oxi_tanks);
      v[rp.fuel_expended] = fuel_lbs;
      v[rp.oxi_expended] = oxi_lbs;
      v[p.fuel_flow_pps] = fuel_pps;
      v[p.fuel_flow_gph] = fuel_pps * e.gph_per_pps;
      v[rp.oxi_flow] = oxi_pps;
    }
  }
  v[p.set_running] = v[p.running];
  v[p.running_seen] = v[p.running];

  // loads: the thrust along the thruster's axis (pitch and yaw), times cos(reverser angle) as
  // JSBSim's nozzle, at the thruster's location
  const double pitch = v[p.pitch_angle], yaw = v[p.yaw_angle];
  const Eigen::Vector3d axis(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                             -std::sin(pitch));
  const Eigen::Vector3d f = thrust * std::cos(v[p.reverser_angle]) * axis;
  const Eigen::Vector3d& at = e.thruster_location_in;
  const Eigen::Vector3d arm_ft((cg_in.x() - at.x()) / 12.0, (at.y() - cg_in.y()) / 12.0,
                               (cg_in.z() - at.z()) / 12.0);
  force_lbf += f;
  moment_lbsft += arm_ft.cross(f);
}

}  // namespace fdm::internal
