// Piston engine (<piston_engine>): loading and the power / fuel-flow model. The per-step
// functions of the model (piston_tmap_target_pa ... piston_torque_at_mixture) are inline in
// propulsion_impl.hpp, so that Propulsion::run evaluates them without calls; this file loads and
// calibrates the spec they read.
//
// The model follows the equations JSBSim's piston engine documents and uses, so that a file flies
// as it does in JSBSim (our own implementation; SI inside, as JSBSim computes this model):
//  - Manifold pressure: an impedance model. The intake pressure p_ram = p_amb + <ram-air-factor>
//    (p_total - p_amb) divides between the airbox (Za), the throttle (Zt = (1 - throttle)^2
//    Zt0) and the engine (Ze = <peak-piston-speed> / mean piston speed, the mean piston speed
//    being rpm * <stroke> / 360 ft/s; 999999 at rest): TMAP = p_ram Ze / (Ze + Za + Zt). Za is
//    calibrated so that full throttle at <maxrpm> gives <maxmp> (capped at 29.9 inHg) from
//    101320.73 Pa, unless <air-intake-impedance-factor> gives it; Zt0 so that a closed throttle at
//    <idlerpm> gives <minmp>. The caller lags TMAP by <man-press-lag> (first-order, Euler step).
//    A supercharger multiplies TMAP by 1 + (m - 1) rpm / <ratedrpmN>, m being the blower ratio
//    that makes the rated boost from the standard pressure at <ratedaltitudeN>, and its
//    regulator caps the result at the rated (or, above 98 % throttle, take-off) boost.
//  - Air flow: half the swept volume per revolution (JSBSim's formula, whatever <cycles> says)
//    times <volumetric-efficiency> times a factor for the difference between exhaust (ambient)
//    and manifold pressure, (g - 1) / g + (CR - p_amb / MAP) / (g (CR - 1)), g = 1.3, CR the
//    <compression-ratio>; the mass flow at the manifold density MAP / (R T_amb), R = 287.3.
//  - Fuel: equivalence ratio phi = 1.3 * mixture * 101325 Pa / p_amb (the carburettor), fuel mass
//    flow = air flow * phi / 14.7.
//  - Power: indicated = fuel flow (lbs/hr) / ISFC * mixture efficiency (of the fuel/air ratio,
//    <table name="MIXTURE"> or the built-in correlation) * spark (1 on both magnetos, 1 -
//    <sparkfaildrop> on one) - <static-friction>; stopped: - <static-friction>, or the starter's
//    power while cranking. Pumping and friction: (PMEP + FMEP) * displacement * rpm / (cycles *
//    22371) hp with PMEP = (TMAP - p_amb) * <volumetric-efficiency> and (running only) FMEP =
//    -(<dynamic-fmep> * mean piston speed in m/s + <static-fmep>). Shaft power = indicated +
//    pumping - the supercharger's compression work * <boost-loss-factor>.
//  - ISFC: <bsfc> when given, else calibrated so that <maxhp> comes out at <maxrpm> and <maxmp>.
//  - Starter: torque <starter-torque> (default 0.4 <maxhp>) * (1 - rpm / <starter-rpm>) (default
//    2 <idlerpm>).
// Below 30 rpm the non-starter torque fades to zero so that a stopped engine stays stopped.
#include <algorithm>
#include <cmath>

#include "fdm/units.hpp"
#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

namespace {

constexpr double kStandardPressurePa = 101320.73;  // JSBSim's calibration pressure
using namespace piston_model;  // the constants the per-step model shares (propulsion_impl.hpp)

}  // namespace

// JSBSim's default mixture efficiency correlation (fuel/air mass ratio -> efficiency), used when
// a file gives no <table name="MIXTURE">.
const LookupTable& default_mixture_curve() {
  static const LookupTable t = [] {
    LookupTable c;
    c.rows = {0.05000, 0.05137, 0.05179, 0.05430, 0.05842, 0.06312, 0.06942, 0.07786,
              0.08845, 0.09270, 0.10120, 0.11455, 0.12158, 0.12435, 0.12500};
    c.data = {0.00000, 0.00862, 0.21552, 0.48276, 0.70690, 0.83621, 0.93103, 1.00000,
              1.00000, 0.98276, 0.93103, 0.72414, 0.45690, 0.23276, 0.00000};
    return c;
  }();
  return t;
}

namespace {

// US standard atmosphere pressure (Pa) at a pressure altitude (ft), troposphere and the
// isothermal layer above it.
double standard_pressure_pa(double h_ft) {
  const double p_sl = 101325.0;
  if (h_ft < 36089.24) return p_sl * std::pow(1.0 - 6.8755856e-6 * h_ft, 5.2558797);
  return 22632.06 * std::exp(-4.806346e-5 * (h_ft - 36089.24));
}

double positive(const xml::Element& e, const char* name, double v) {
  if (!(v > 0.0)) e.required_child(name).fail("<" + std::string(name) + "> must be positive");
  return v;
}

}  // namespace

void load_piston(const xml::Element& e, PistonSpec& s) {
  // Elements JSBSim knows that this model parses but does not use (oil, temperatures, ...):
  // accepted silently so that standard files load without noise.
  e.warn_unknown_children(
      {"minmp", "maxmp", "displacement", "maxhp", "cycles", "idlerpm", "maxrpm", "sparkfaildrop",
       "volumetric-efficiency", "static-friction", "starter-torque", "starter-rpm", "bsfc",
       "man-press-lag", "numboostspeeds", "boostoverride", "boostmanual", "takeoffboost",
       "ratedboost1", "ratedboost2", "ratedboost3", "ratedpower1", "ratedpower2", "ratedpower3",
       "ratedrpm1", "ratedrpm2", "ratedrpm3", "ratedaltitude1", "ratedaltitude2", "ratedaltitude3",
       "boost-loss-factor", "air-intake-impedance-factor", "ram-air-factor", "cooling-factor",
       "cylinders", "bore", "stroke", "compression-ratio", "oil-pressure-relief-valve-psi",
       "design-oil-temp-degK", "oil-pressure-rpm-max", "oil-viscosity-index", "peak-piston-speed",
       "maxthrottle", "minthrottle", "table", "documentation", "description", "boosttype",
       "cylinder-head-mass", "fuel-flow-factor", "dynamic-fmep", "static-fmep", "function"});
  s.minmp_inhg = e.child_number("minmp", "INHG", s.minmp_inhg);
  s.maxmp_inhg = e.child_number("maxmp", "INHG", s.maxmp_inhg);
  s.displacement_in3 = e.child_number("displacement", "IN3", s.displacement_in3);
  if (xml::Element hp = e.child("maxhp")) s.maxhp = hp.number("HP");
  s.cycles = e.child_number("cycles", "", s.cycles);
  s.idlerpm = e.child_number("idlerpm", "", s.idlerpm);
  s.maxrpm = e.child_number("maxrpm", "", s.maxrpm);
  // JSBSim: the power on one magneto is (1 - <sparkfaildrop>); both magnetos are needed for full
  // power even without the element (its default factor is 1: no drop)
  if (xml::Element d = e.child("sparkfaildrop")) s.spark_fail_factor = std::clamp(1.0 - d.number(), 0.0, 1.0);
  s.volumetric_efficiency = e.child_number("volumetric-efficiency", "", s.volumetric_efficiency);
  s.compression_ratio = e.child_number("compression-ratio", "", s.compression_ratio);
  if (xml::Element f = e.child("static-friction")) s.static_friction_hp = f.number("HP");
  if (xml::Element t = e.child("starter-torque")) s.starter_torque_lbsft = t.number("LBS*FT");
  s.starter_rpm = e.child_number("starter-rpm", "", s.starter_rpm);
  if (xml::Element b = e.child("bsfc")) s.isfc_lbs_hphr = b.number("LBS/HP*HR");
  s.man_press_lag_s = e.child_number("man-press-lag", "SEC", s.man_press_lag_s);
  s.stroke_in = e.child_number("stroke", "IN", s.stroke_in);
  s.peak_piston_speed_fps = e.child_number("peak-piston-speed", "", s.peak_piston_speed_fps);
  s.ram_air_factor = e.child_number("ram-air-factor", "", s.ram_air_factor);
  s.z_airbox = e.child_number("air-intake-impedance-factor", "", -1.0);
  s.fmep_dynamic_pa_per_m_s = e.child_number("dynamic-fmep", "PA", s.fmep_dynamic_pa_per_m_s);
  s.fmep_static_pa = e.child_number("static-fmep", "PA", s.fmep_static_pa);

  positive(e, "maxhp", s.maxhp);
  positive(e, "displacement", s.displacement_in3);
  positive(e, "maxrpm", s.maxrpm);
  positive(e, "maxmp", s.maxmp_inhg);
  if (!(s.cycles == 2.0 || s.cycles == 4.0)) e.required_child("cycles").fail("<cycles> must be 2 or 4");
  if (s.minmp_inhg < 0.0 || s.minmp_inhg > s.maxmp_inhg) {
    e.fail("<minmp> must lie between 0 and <maxmp> (" + std::to_string(s.maxmp_inhg) + " inHg)");
  }
  if (!(s.idlerpm > 0.0) || s.idlerpm >= s.maxrpm) e.fail("<idlerpm> must be positive and below <maxrpm>");
  if (!(s.minmp_inhg > 0.0)) e.fail("<minmp> must be positive (the manifold pressure at idle)");
  positive(e, "stroke", s.stroke_in);
  positive(e, "peak-piston-speed", s.peak_piston_speed_fps);
  if (!(s.compression_ratio > 1.0)) e.required_child("compression-ratio").fail("<compression-ratio> must be above 1");
  if (!(s.volumetric_efficiency > 0.0)) e.required_child("volumetric-efficiency").fail("<volumetric-efficiency> must be positive");
  if (s.ram_air_factor < 0.0) e.required_child("ram-air-factor").fail("<ram-air-factor> must not be negative");
  if (s.static_friction_hp < 0.0) e.required_child("static-friction").fail("<static-friction> must not be negative");
  if (e.child("bsfc") && !(s.isfc_lbs_hphr > 0.0)) e.required_child("bsfc").fail("<bsfc> must be positive");
  if (s.man_press_lag_s < 0.0) e.required_child("man-press-lag").fail("<man-press-lag> must not be negative");
  if (e.child("starter-rpm") && !(s.starter_rpm > 0.0)) e.required_child("starter-rpm").fail("<starter-rpm> must be positive");
  if (s.fmep_dynamic_pa_per_m_s < 0.0) e.required_child("dynamic-fmep").fail("<dynamic-fmep> must not be negative");
  if (s.fmep_static_pa < 0.0) e.required_child("static-fmep").fail("<static-fmep> must not be negative");
  if (s.starter_rpm < 0.0) s.starter_rpm = 2.0 * s.idlerpm;
  if (s.starter_torque_lbsft < 0.0) s.starter_torque_lbsft = 0.4 * s.maxhp;

  // Supercharger (JSBSim's elements: boost in PSI above standard sea-level pressure).
  s.boost_speeds = static_cast<int>(e.child_number("numboostspeeds", "", 0.0));
  if (s.boost_speeds < 0 || s.boost_speeds > 3) e.required_child("numboostspeeds").fail("<numboostspeeds> must be 0 to 3");
  s.boost_override = e.child_number("boostoverride", "", 0.0) == 1.0;
  s.boost_manual = e.child_number("boostmanual", "", 0.0) == 1.0;
  s.boost_loss_factor = e.child_number("boost-loss-factor", "", 0.0);
  const double takeoff_psi = e.child_number("takeoffboost", "PSI", 0.0);
  constexpr double kPaPerPsi = 6895.0;  // as JSBSim
  std::array<double, 3> rated_alt_ft{};
  for (int k = 0; k < s.boost_speeds; ++k) {
    const std::string nb = "ratedboost" + std::to_string(k + 1);
    const std::string np = "ratedpower" + std::to_string(k + 1);
    const std::string nr = "ratedrpm" + std::to_string(k + 1);
    const std::string na = "ratedaltitude" + std::to_string(k + 1);
    const double boost_psi = e.child_number(nb.c_str(), "PSI", 0.0);
    const double power_hp = e.child_number(np.c_str(), "HP", 0.0);
    rated_alt_ft[k] = e.child_number(na.c_str(), "FT", 0.0);
    s.rated_rpm[k] = e.child_number(nr.c_str(), "", 2500.0);
    if (!(boost_psi > 0.0) || !(power_hp > 0.0) || rated_alt_ft[k] < 0.0 ||
        (k > 0 && rated_alt_ft[k] < rated_alt_ft[k - 1]) || !(s.rated_rpm[k] > 0.0)) {
      // JSBSim drops such a boost speed and those above it; so do we, but not silently
      e.warn("boost speed " + std::to_string(k + 1) + " needs a positive <" + nb + "> and <" + np +
             ">, a positive <" + nr + "> and a <" + na +
             "> not below the previous one: it and the speeds above it are not used");
      s.boost_speeds = k;
      break;
    }
    s.rated_map_pa[k] = kStandardPressurePa + boost_psi * kPaPerPsi;
    s.takeoff_boost = takeoff_psi > e.child_number("ratedboost1", "PSI", 0.0);
    s.takeoff_map_pa[k] = s.takeoff_boost
                              ? s.rated_map_pa[k] + (takeoff_psi - e.child_number("ratedboost1", "PSI", 0.0)) * kPaPerPsi
                              : s.rated_map_pa[k];
    s.boost_multiplier[k] = s.rated_map_pa[k] / standard_pressure_pa(rated_alt_ft[k]);
  }
  for (int k = 0; k + 1 < s.boost_speeds; ++k) {
    s.switch_pressure_pa[k] = standard_pressure_pa(rated_alt_ft[k] + 1000.0);
  }

  for (const xml::Element& t : e.children("table")) {
    const std::string name = t.attribute("name");
    if (name == "MIXTURE") {
      s.mixture_efficiency = parse_lookup_table(t);
      if (s.mixture_efficiency.two_d()) t.fail("table MIXTURE must be 1-D (fuel/air ratio)");
    } else if (name != "COMBUSTION") {  // COMBUSTION only feeds JSBSim's exhaust temperature
      t.warn("piston engine table '" + name + "' is not used by this model; ignored");
    }
  }
  for (const xml::Element& f : e.children("function")) {
    f.warn("<function> in a piston engine is not supported; ignored");
  }

  // the built-in curve when the file has none (a copy: no static guard per lookup)
  if (s.mixture_efficiency.empty()) s.mixture_efficiency = default_mixture_curve();
  s.displacement_m3 = s.displacement_in3 * 1.6387064e-5;
  const double rated_speed_fps = mean_piston_speed_fps(s, s.maxrpm);
  if (!(s.isfc_lbs_hphr > 0.0)) {
    // JSBSim's calibration: the ISFC that gives maxhp at maxrpm and maxmp, counting the pumping
    // and friction losses there (and a 10 % margin JSBSim applies to the air flow)
    const double pmep = (29.92 - s.maxmp_inhg) * units::kInHgToPa * s.volumetric_efficiency;
    const double fmep = s.fmep_dynamic_pa_per_m_s * rated_speed_fps * kFtToM + s.fmep_static_pa;
    const double hp_loss = (pmep + fmep) * s.displacement_m3 * s.maxrpm / (s.cycles * kPumpingConstant);
    const double denominator = 9411.0 * (s.maxhp + hp_loss - s.static_friction_hp);
    if (!(denominator > 0.0)) e.fail("cannot calibrate the specific fuel consumption; give <bsfc>");
    s.isfc_lbs_hphr = 1.1 * s.displacement_in3 * s.maxrpm * s.volumetric_efficiency *
                      (s.maxmp_inhg / 29.92) / denominator;
  }

  // The per-step model's merged constant factors (PistonSpec::k_*).
  const double swept_m3_per_rpm = s.displacement_m3 * s.volumetric_efficiency / 120.0;
  s.k_piston_speed_fps_per_rpm = s.stroke_in / 360.0;
  s.k_air0_m3 = swept_m3_per_rpm * ((kGammaIntake - 1.0) / kGammaIntake);
  s.k_air1_m3 = swept_m3_per_rpm / (kGammaIntake * (s.compression_ratio - 1.0));
  s.k_fmep_pa_per_rpm = s.fmep_dynamic_pa_per_m_s * s.stroke_in / 360.0 * kFtToM;
  s.k_pumping = s.displacement_m3 / (s.cycles * kPumpingConstant);
  s.k_inverse_isfc = 1.0 / s.isfc_lbs_hphr;

  // Intake impedances (MAP = p_ram Ze / (Ze + Za + Zt)).
  const double idle_speed_fps = mean_piston_speed_fps(s, s.idlerpm);
  const double map_full_pa = std::min(s.maxmp_inhg, 29.9) * units::kInHgToPa;
  if (s.z_airbox < 0.0) {
    const double ze_rated = s.peak_piston_speed_fps / rated_speed_fps;
    s.z_airbox = kStandardPressurePa * ze_rated / map_full_pa - ze_rated;
  }
  const double ze_idle = s.peak_piston_speed_fps / idle_speed_fps;
  s.z_throttle = ze_idle * (kStandardPressurePa / (s.minmp_inhg * units::kInHgToPa) - 1.0) - s.z_airbox;
  if (s.z_throttle < 0.0) {
    e.fail("<minmp> (" + std::to_string(s.minmp_inhg) + " inHg) is above what a closed throttle "
           "gives at <idlerpm> with this intake impedance; lower <minmp> or "
           "<air-intake-impedance-factor>");
  }
}

PistonOutput piston_torque(const PistonSpec& s, const AirState& air, double map_inhg, double rpm,
                           double mixture, int magnetos, bool running, bool cranking) {
  const double phi = piston_equivalence_ratio(mixture, air.p_psf);
  const double map_pa = map_inhg * units::kInHgToPa;
  return piston_torque_at_mixture(s, air, map_pa, map_pa, rpm, phi,
                                  piston_mixture_efficiency(s, phi), magnetos, running, cranking);
}

}  // namespace fdm::internal
