// Private to libfdm/src/propulsion: the compiled, immutable description of engines, thrusters and
// tanks, and the per-component models. All state is in the property values (indices below).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <memory>
#include <type_traits>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "fdm/units.hpp"
#include "propulsion/bldc.hpp"
#include "propulsion/rocket.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// A JSBSim "internal" table (no independentVar): 1-D (rows only) or 2-D (rows x columns),
// linear interpolation clamped at the ends.
struct LookupTable {
  std::vector<double> rows;
  std::vector<double> cols;  // empty: 1-D
  std::vector<double> data;  // rows.size() * max(cols.size(), 1), row major
  bool empty() const { return rows.empty(); }
  bool two_d() const { return !cols.empty(); }
  double lookup(double r, double c = 0.0) const;

  // Where a point falls between the breakpoints: lower indices, upper indices and fractions.
  // Found once, it serves every table with the same breakpoints (same_breakpoints), so that two
  // such lookups give exactly what two lookup() calls give.
  struct Bracket {
    std::size_t i = 0, i1 = 0, j = 0, j1 = 0;
    double fr = 0.0, fc = 0.0;
  };
  Bracket bracket(double r, double c = 0.0) const;  // the table must not be empty
  double interpolate(const Bracket& b) const;       // b from a table with the same breakpoints
  // lookup(r) of a 1-D table, trying first the row interval `row_hint` (set to the interval
  // found): exactly lookup(r)'s value, without the search while r stays in the same interval.
  // Any hint is safe (NaN, out of range); a 2-D table ignores it.
  double lookup_from(double r, double& row_hint) const;
  // bracket(r, c), trying first the row interval `row_hint` (set to the row interval found):
  // the same bracket, found without the row search while r stays in the same interval.
  Bracket bracket_from(double r, double c, double& row_hint) const;  // the table must not be empty
  // Bit for bit the same row and column breakpoints.
  bool same_breakpoints(const LookupTable& other) const;
};

// The lookup functions, inline for the per-step code (propeller.cpp parses the tables).
namespace table_detail {
// Index i with v[i] <= x < v[i+1], clamped to [0, n-2]; fraction in [0, 1]. A NaN reads the
// first breakpoint. The breakpoints strictly increase (checked at load).
[[gnu::always_inline]] inline void bracket_axis(const std::vector<double>& v, double x,
                                                std::size_t& i, double& f) {
  const std::size_t n = v.size();
  if (n < 2 || !(x > v.front())) {
    i = 0;
    f = 0.0;
    return;
  }
  if (x >= v.back()) {
    i = n - 2;
    f = 1.0;
    return;
  }
  // The i that std::upper_bound gives (the last breakpoint not above x), found by a guess that
  // is right for evenly spaced breakpoints and a short walk to it otherwise: propeller and
  // mixture tables have a few tens of rows at most. Exact whatever the guess, as the walk stops
  // only at v[i] <= x < v[i+1], which one i meets; it stays inside as v.front() < x < v.back().
  std::size_t k = static_cast<std::size_t>((x - v.front()) / (v.back() - v.front()) *
                                           static_cast<double>(n - 1));
  if (k > n - 2) k = n - 2;
  while (k > 0 && x < v[k]) --k;
  while (!(x < v[k + 1])) ++k;
  i = k;
  const double span = v[i + 1] - v[i];
  f = span > 0.0 ? (x - v[i]) / span : 0.0;
}

// bracket_axis's i and f for x, found from the interval `hint` when x lies in it inside the
// breakpoints (rows[hint] <= x < rows[hint + 1]): false otherwise (NaN, out-of-range hint
// included), and then i and f are not set.
[[gnu::always_inline]] inline bool hinted_axis(const std::vector<double>& v, double x, double hint,
                                               std::size_t& i, double& f) {
  // 0 <= hint < n - 1 (none when n < 2); k = the hint truncated, as a signed conversion (one
  // instruction; the value is small and non-negative)
  if (!(hint >= 0.0 && hint < static_cast<double>(v.size()) - 1.0)) return false;
  const double* const p = v.data();
  const long k = static_cast<long>(hint);
  // (x == p[0] falls in interval 0 with fraction +0, what bracket_axis gives there)
  if (!(p[k] <= x && x < p[k + 1])) return false;
  i = static_cast<std::size_t>(k);
  f = (x - p[k]) / (p[k + 1] - p[k]);  // the span is positive: breakpoints strictly increase
  return true;
}

}  // namespace table_detail

[[gnu::always_inline]] inline LookupTable::Bracket LookupTable::bracket(double r, double c) const {
  Bracket b;
  table_detail::bracket_axis(rows, r, b.i, b.fr);
  if (rows.size() == 1) b.i = 0, b.fr = 0.0;
  b.i1 = rows.size() == 1 ? b.i : b.i + 1;
  if (!cols.empty()) {
    table_detail::bracket_axis(cols, c, b.j, b.fc);
    if (cols.size() == 1) b.j = 0, b.fc = 0.0;
    b.j1 = cols.size() == 1 ? b.j : b.j + 1;
  }
  return b;
}

[[gnu::always_inline]] inline double LookupTable::interpolate(const Bracket& b) const {
  if (cols.empty()) {
    if (rows.size() == 1) return data[0];
    return data[b.i] + b.fr * (data[b.i1] - data[b.i]);
  }
  const std::size_t nc = cols.size();
  const double* lo = data.data() + b.i * nc;
  const double* hi = data.data() + b.i1 * nc;
  const double a = lo[b.j] + b.fc * (lo[b.j1] - lo[b.j]);
  const double c = hi[b.j] + b.fc * (hi[b.j1] - hi[b.j]);
  return a + b.fr * (c - a);
}

[[gnu::always_inline]] inline double LookupTable::lookup(double r, double c) const {
  if (rows.empty()) return 0.0;
  return interpolate(bracket(r, c));
}

[[gnu::always_inline]] inline double LookupTable::lookup_from(double r, double& row_hint) const {
  std::size_t i;
  double f;
  if (cols.empty() && table_detail::hinted_axis(rows, r, row_hint, i, f))
    return data[i] + f * (data[i + 1] - data[i]);
  if (rows.empty()) return 0.0;
  const Bracket b = bracket(r);
  row_hint = static_cast<double>(b.i);
  return interpolate(b);
}

[[gnu::always_inline]] inline LookupTable::Bracket LookupTable::bracket_from(
    double r, double c, double& row_hint) const {
  Bracket b;
  if (table_detail::hinted_axis(rows, r, row_hint, b.i, b.fr)) {
    b.i1 = b.i + 1;
    if (!cols.empty()) {
      table_detail::bracket_axis(cols, c, b.j, b.fc);
      if (cols.size() == 1) b.j = 0, b.fc = 0.0;
      b.j1 = cols.size() == 1 ? b.j : b.j + 1;
    }
    return b;
  }
  b = bracket(r, c);
  row_hint = static_cast<double>(b.i);
  return b;
}

// Parses <table> with <tableData> (optionally an independentVar, ignored: the caller knows what
// the table is a function of). Throws XmlError for malformed data.
LookupTable parse_lookup_table(const xml::Element& table);

// ---------------------------------------------------------------------------------------------
// Piston engine (<piston_engine>). Elements in JSBSim's units; the model in piston.cpp.
struct PistonSpec {
  double minmp_inhg = 6.5, maxmp_inhg = 28.5;  // maxmp as given (the calibration caps it at 29.9)
  double displacement_in3 = 360.0;
  double maxhp = 200.0;
  double cycles = 4.0;
  double idlerpm = 600.0, maxrpm = 2800.0;
  double spark_fail_factor = 1.0;  // power factor on one magneto: 1 - <sparkfaildrop> (none: 1)
  double volumetric_efficiency = 0.85;
  double compression_ratio = 8.5;
  double static_friction_hp = 1.5;
  double starter_torque_lbsft = -1.0;  // < 0: 0.4 * maxhp
  double starter_rpm = -1.0;           // < 0: 2 * idlerpm
  double isfc_lbs_hphr = -1.0;         // <bsfc>, else derived at load (JSBSim's calibration)
  double man_press_lag_s = 1.0;        // JSBSim's default
  double fmep_dynamic_pa_per_m_s = 18400.0;  // <dynamic-fmep>: friction MEP per m/s piston speed
  double fmep_static_pa = 46500.0;           // <static-fmep>
  // manifold pressure impedance model (JSBSim's): <stroke>, <peak-piston-speed>,
  // <ram-air-factor>, <air-intake-impedance-factor> (z_airbox; derived at load when absent)
  double stroke_in = 4.375;
  double peak_piston_speed_fps = 100.0;
  double ram_air_factor = 1.0;
  double z_airbox = -1.0;
  double z_throttle = 0.0;  // derived at load: throttle impedance at a closed throttle
  LookupTable mixture_efficiency;  // fuel/air mass ratio -> efficiency (<table name="MIXTURE">)
  // supercharger, per boost speed: rated (regulated) manifold pressure, take-off MAP, the blower's
  // pressure ratio at the rated rpm, the rated rpm, and the ambient pressure at which the next
  // speed engages (1000 ft above the rated altitude)
  int boost_speeds = 0;
  bool boost_override = false, boost_manual = false, takeoff_boost = false;
  double boost_loss_factor = 0.0;
  std::array<double, 3> rated_map_pa{}, takeoff_map_pa{}, boost_multiplier{}, rated_rpm{},
      switch_pressure_pa{};
  // derived at load
  double displacement_m3 = 0.0;
  // Constant factors of the per-step model, merged at load (load_piston, after the calibration)
  // from the fields above, so that the step multiplies once where the equations multiply and
  // divide by several constants (the same equations; the merged products round differently, by
  // an ulp or so):
  //   mean piston speed (ft/s) = rpm * k_piston_speed_fps_per_rpm         (stroke / 360)
  //   air flow (m3/s) = rpm * (k_air0 + (CR - p_amb / MAP) * k_air1)     (displacement * VE / 120
  //                     times (g - 1) / g, and times 1 / (g (CR - 1)))
  //   FMEP (Pa) = -(rpm * k_fmep_per_rpm + <static-fmep>)                (<dynamic-fmep> * stroke /
  //                                                                        360 * 0.3048)
  //   pumping hp = (PMEP + FMEP) * rpm * k_pumping                       (displacement / (cycles *
  //                                                                        22371))
  //   indicated hp = fuel (lbs/hr) * k_inverse_isfc * efficiency * spark - friction
  double k_piston_speed_fps_per_rpm = 0.0;
  double k_air0_m3 = 0.0, k_air1_m3 = 0.0;
  double k_fmep_pa_per_rpm = 0.0;
  double k_pumping = 0.0;
  double k_inverse_isfc = 0.0;
};

// Electric engine (<electric_engine>)
struct ElectricSpec {
  double power_hp = 0.0;
};

// Turbine and Turboprop: turbine.hpp, turboprop.hpp (stepped after the others, out of the
// piston and electric step's code); Rocket: rocket.hpp; Bldc: bldc.cpp.
enum class EngineType { Piston, Electric, Turbine, Turboprop, Rocket, Bldc };
struct TurbineSpec;
struct TurbopropSpec;
enum class ThrusterType { Propeller, Direct, Rotor, Nozzle };

struct RotorDef;  // rotor.hpp

struct PropellerSpec {
  double ixx_slugft2 = 0.0;
  double diameter_ft = 0.0;
  int blades = 2;
  double gear_ratio = 1.0;
  double min_pitch_deg = 0.0, max_pitch_deg = 0.0;
  double min_rpm = 0.0, max_rpm = 0.0;  // governor range (constant speed)
  bool constant_speed = false;
  bool variable_pitch = false;
  double feather_pitch_deg = 90.0;
  double ct_factor = 1.0, cp_factor = 1.0;
  // JSBSim keeps an old sign error in the gyroscopic moment of propellers whose <propeller>
  // version attribute is absent or not above 1.0: the moment is omega x H instead of H x omega.
  bool legacy_gyro_sign = true;
  LookupTable c_thrust, c_power, ct_mach, cp_mach;
  // Set at load: C_THRUST and C_POWER (and CT_MACH and CP_MACH) have the same breakpoints, so
  // one bracketing serves both lookups.
  bool shared_ct_cp_breakpoints = false;
  bool shared_mach_breakpoints = false;
  // Powers of the diameter the loads use, set by derive_propeller_constants (load_propeller
  // calls it; a spec built by hand must too): D^4 (ft^4), D^5 (ft^5), D^5 / (2 pi), pi D (ft).
  double d4_ft4 = 0.0, d5_ft5 = 0.0, torque_d5_ft5 = 0.0, tip_ft = 0.0;
};

// Sets PropellerSpec's derived powers of the diameter from diameter_ft.
inline void derive_propeller_constants(PropellerSpec& s) {
  const double d = s.diameter_ft;
  s.d4_ft4 = d * d * d * d;  // as the loads multiplied it out
  s.d5_ft5 = s.d4_ft4 * d;
  s.torque_d5_ft5 = s.d5_ft5 / (2.0 * units::kPi);
  s.tip_ft = units::kPi * d;
}

// Indices of one engine's properties.
struct EngineProps {
  // inputs
  PropertyIndex throttle = kNoProperty, mixture = kNoProperty, mixture_cmd = kNoProperty, advance = kNoProperty,
                feather = kNoProperty, magneto = kNoProperty, starter = kNoProperty,
                cutoff = kNoProperty, set_running = kNoProperty, pitch_angle = kNoProperty,
                yaw_angle = kNoProperty, reverser_angle = kNoProperty,
                constant_speed_mode = kNoProperty;
  // state and outputs
  PropertyIndex running = kNoProperty, cranking = kNoProperty, starved = kNoProperty,
                engine_rpm = kNoProperty, propeller_rpm = kNoProperty, blade_angle = kNoProperty,
                map_inhg = kNoProperty, map_pa = kNoProperty, power_hp = kNoProperty,
                thrust_lbs = kNoProperty, fuel_flow_pps = kNoProperty, fuel_flow_gph = kNoProperty,
                fuel_used_lbs = kNoProperty, bsfc = kNoProperty, torque_lbsft = kNoProperty,
                prop_torque = kNoProperty, prop_power = kNoProperty, advance_ratio = kNoProperty,
                helical_tip_mach = kNoProperty, induced_velocity = kNoProperty,
                thrust_coefficient = kNoProperty, power_coefficient = kNoProperty,
                boost_speed = kNoProperty, running_seen = kNoProperty,
                tmap_pa = kNoProperty;
  // state of the shaft integration (propulsion.cpp, Propulsion::run): the propeller rpm of the
  // next step and the rpm published with this step's loads (a different propeller-rpm means it
  // was written from outside); the lagged Jacobian k = d(net shaft torque)/d(omega) (lbf*ft*s),
  // the steps since it was computed and the inputs it was computed at; a count of the shaft
  // balances evaluated while time stepping
  PropertyIndex rpm_next = kNoProperty, rpm_published = kNoProperty, shaft_k = kNoProperty,
                k_age = kNoProperty, k_throttle = kNoProperty, k_phi = kNoProperty,
                k_map = kNoProperty, k_pitch = kNoProperty, k_j = kNoProperty,
                k_rho = kNoProperty, k_rpm = kNoProperty, k_state = kNoProperty,
                shaft_evaluations = kNoProperty;
  PropertyIndex mixture_row = kNoProperty;  // search hint of the mixture efficiency table
  PropertyIndex j_row = kNoProperty;        // search hint of the advance ratio in C_THRUST
  // 1 from an initial condition's start of a piston engine (settled at full throttle, as
  // JSBSim's InitRunning) until its first time step or trim: the settling pass in between keeps
  // that state instead of settling it again at the current throttle
  PropertyIndex init_hold = kNoProperty;
};

// EngineProps is nothing but property indices, in this order: kEnginePropCount of them.
inline constexpr std::size_t kEnginePropCount = sizeof(EngineProps) / sizeof(PropertyIndex);
static_assert(sizeof(EngineProps) == kEnginePropCount * sizeof(PropertyIndex) &&
                  std::is_trivially_copyable_v<EngineProps>,
              "EngineProps must hold only PropertyIndex fields");
// The layout of an engine's properties interned as one block (EngineDef::block_base): each field
// holds its position, the offset of that property from the block's first.
inline constexpr EngineProps kEngineBlockLayout = [] {
  std::array<PropertyIndex, kEnginePropCount> offsets{};
  for (std::size_t k = 0; k < offsets.size(); ++k) offsets[k] = static_cast<PropertyIndex>(k);
  return std::bit_cast<EngineProps>(offsets);
}();

// A FUEL tank an engine draws from (its <feed>s without the oxidizer tanks), in feed order.
// Its unusable fuel is propulsion/tank[t]/unusable-volume-gal times the tank's density (JSBSim:
// the volume is a property a script may set), read through unusable_lbs().
struct FuelFeed {
  PropertyIndex priority = kNoProperty, contents = kNoProperty, unusable_gal = kNoProperty;
  double density_lbs_gal = 6.6;
  double unusable_lbs(const double* v) const { return v[unusable_gal] * density_lbs_gal; }
};

struct EngineDef {
  std::string name;
  std::string file;
  EngineType type = EngineType::Piston;
  ThrusterType thruster = ThrusterType::Propeller;
  PistonSpec piston;
  ElectricSpec electric;
  RocketSpec rocket;  // rocket.cpp
  BldcSpec bldc;      // bldc.cpp (<brushless_dc_motor>)
  PropellerSpec prop;
  NozzleSpec nozzle;  // nozzle.cpp
  Eigen::Vector3d engine_location_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d thruster_location_in = Eigen::Vector3d::Zero();
  double sense = 1.0;     // +1: clockwise seen from behind
  double p_factor = 0.0;  // in/rad (JSBSim)
  std::vector<int> feeds;
  std::vector<FuelFeed> fuel_feeds;  // derived at load from feeds
  // derived at load: the propeller disk area pi D^2 / 4 (ft2) and the fuel density of the first
  // feed tank (lbs/gal; 6.02 without a feed), for fuel-flow-rate-gph
  double disk_area_ft2 = 0.0;
  double feed_density_lbs_gal = 6.02;
  double gph_per_pps = 3600.0 / 6.02;  // 3600 / feed_density_lbs_gal
  // the propeller's angular momentum per rpm along the thrust axis, slug*ft2*rad/s:
  // ixx * 2 pi / 60 * sense (0 for a direct thruster)
  double spin_momentum_per_rpm = 0.0;
  bool p_factor_applies = false;  // p_factor > 1e-4 on a propeller
  EngineProps p;
  // the turbine-family specs (set for EngineType::Turbine / Turboprop only)
  std::shared_ptr<const TurbineSpec> turbine;
  std::shared_ptr<const TurbopropSpec> turboprop;
  // p.throttle when the engine's properties are one block in kEngineBlockLayout's order
  // (p.x == block_base + kEngineBlockLayout.x for every field: they were new names when load
  // interned them), else kNoProperty
  PropertyIndex block_base = kNoProperty;
  // the <rotor> thruster (thruster == ThrusterType::Rotor), else null
  std::shared_ptr<const RotorDef> rotor;
};

struct TankDef {
  bool oxidizer = false;
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d drain_location_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d drain_to_full_in = Eigen::Vector3d::Zero();  // location_in - drain_location_in
  double capacity_lbs = 0.0;
  double unusable_lbs = 0.0;  // initial unusable fuel: <unusable-volume> (GAL) * density, or <unusable> (LBS)
  double standpipe_lbs = 0.0;
  double radius_in = 0.0;
  double density_lbs_gal = 6.6;
  bool has_temperature = false;
  double temperature_degc = 0.0;
  double initial_contents_lbs = 0.0;
  double initial_priority = 1.0;
  // the contents' own inertia (Propulsion::tank_local_inertia_slug_ft2): <inertia_factor>, and a
  // solid grain's shape (<grain_config>) with its <length> and its full volume (in3)
  double inertia_factor = 1.0;
  enum class Grain { None, Cylindrical, EndBurning, Function } grain = Grain::None;
  double grain_length_in = 0.0, grain_volume_in3 = 0.0;
  // properties
  PropertyIndex contents = kNoProperty, pct_full = kNoProperty, priority = kNoProperty,
                volume_gal = kNoProperty, capacity = kNoProperty, unusable = kNoProperty,
                density = kNoProperty, x = kNoProperty, y = kNoProperty, z = kNoProperty,
                temperature = kNoProperty, external_flow = kNoProperty,
                unusable_gal = kNoProperty,  // unusable-volume-gal (read-write, as JSBSim)
                local_ixx = kNoProperty, local_iyy = kNoProperty, local_izz = kNoProperty;
};

struct PropulsionData {
  std::vector<EngineDef> engines;
  std::vector<TankDef> tanks;
  // globals
  bool engine_blocks = false;  // every engine's block_base is set (never with a rotor)
  bool has_turbines = false;   // a Turbine or Turboprop engine (step_turbine_engines)
  bool has_rotor = false;      // an engine drives a <rotor> (its step goes through rotor.cpp)
  PropertyIndex magneto_cmd = kNoProperty, starter_cmd = kNoProperty, cutoff_cmd = kNoProperty,
                set_running = kNoProperty, fuel_freeze = kNoProperty,
                total_oxidizer = kNoProperty;
  // JSBSim's refuelling and fuel dumping (tank.cpp): propulsion/refuel and propulsion/fuel_dump,
  // at <refuel-rate> (default 6000) and <dump-rate> (default 0) lbs/min
  PropertyIndex refuel = kNoProperty, fuel_dump = kNoProperty;
  double refuel_rate_lbs_min = 6000.0, dump_rate_lbs_min = 0.0;
};

// Loaders (one per file of this folder).
void load_piston(const xml::Element& e, PistonSpec& spec);
void load_electric(const xml::Element& e, ElectricSpec& spec);
void load_propeller(const xml::Element& e, PropellerSpec& spec);
void load_tank(const xml::Element& e, TankDef& tank);
// JSBSim's tank drain and fill (tank.cpp): the contents fall by used_lbs but not below the
// tank's unusable fuel; rise by amount_lbs up to the capacity (@return the amount that did not fit).
void tank_drain(double* v, const TankDef& t, double used_lbs);
double tank_fill(double* v, const TankDef& t, double amount_lbs);
// propulsion/refuel and propulsion/fuel_dump for one step of dt_s (JSBSim's DoRefuel, DumpFuel).
void refuel_and_dump(const PropulsionData& d, double* v, double dt_s);
void load_rocket(const xml::Element& e, RocketSpec& spec);
void load_nozzle(const xml::Element& e, NozzleSpec& spec);
void load_bldc(const xml::Element& e, BldcSpec& spec);
// Interns engine `i`'s rocket properties (RocketSpec::p) and sets their defaults (rocket.cpp).
void intern_rocket_properties(int i, EngineDef& e, PropertyCatalog& catalog);

// JSBSim's InitRunning of a rocket (rocket.cpp): its steady-state search at full throttle
// ignites a solid motor (burn time as that search leaves it); a liquid engine is left as it is.
void rocket_init_running(const EngineDef& e, double* v, double p_amb_psf);

// One rocket engine and its thruster (rocket.cpp): burns, publishes its properties and adds its
// force and moment (about the CG, body axes) to force_lbf / moment_lbsft. settle (trim, dt ==
// 0): the outputs of the current state, nothing burnt or advanced.
void rocket_step(const PropulsionData& d, const EngineDef& e, double* v, double p_amb_psf,
                 const Eigen::Vector3d& cg_in, double dt, bool settle, Eigen::Vector3d& force_lbf,
                 Eigen::Vector3d& moment_lbsft);

// The flight condition an engine sees.
struct AirState {
  double rho_slugft3 = 0.0023769;
  double p_psf = 2116.22;
  double t_r = 518.67;
  double a_fps = 1116.45;
};

// Constants of the per-step piston model (JSBSim's values; piston.cpp explains the model).
namespace piston_model {
inline constexpr double kCarburettorPa = 101325.0;  // reference of the equivalence ratio
inline constexpr double kAirGasConstant = 287.3;    // J/(kg K), as JSBSim
inline constexpr double kHpToFtLbfPerS = 550.0;
inline constexpr double kStoichiometric = 14.7;
inline constexpr double kKgToLb = 2.2046;
inline constexpr double kPumpingConstant = 22371.0;  // 0.5 * 60 * 745.7: Pa m3 rpm -> hp per cycle
inline constexpr double kGammaIntake = 1.3;
inline constexpr double kGammaBoost = 1.414;
inline constexpr double kWattsPerHp = 745.7;
inline constexpr double kFtToM = 0.3048;
inline constexpr double kBoostHysteresisPa = 1000.0;
inline constexpr double kFadeRpm = 30.0;
// fuel flow (lbs/hr) = air flow (m3/s) * MAP (Pa) * phi / T_amb (R) * kFuelPph: the manifold
// density MAP / (R T_amb / 1.8), over the stoichiometric ratio, kg/s -> lbs/hr
inline constexpr double kFuelPph = 1.8 / kAirGasConstant / kStoichiometric * kKgToLb * 3600.0;
inline constexpr double kRpmToRadS = 2.0 * units::kPi / 60.0;

inline double mean_piston_speed_fps(const PistonSpec& s, double rpm) {
  return std::max(rpm, 0.0) * s.stroke_in / 360.0;
}
}  // namespace piston_model

// JSBSim's default mixture efficiency correlation (piston.cpp), for a spec without a MIXTURE table.
const LookupTable& default_mixture_curve();

// Piston engine model (JSBSim's equations). All torques on the crankshaft, lbf*ft, positive
// driving.
struct PistonOutput {
  double q_brake_lbsft = 0.0;    // net shaft torque: combustion, pumping, friction (no starter)
  double q_starter_lbsft = 0.0;  // starter motor torque
  double power_hp = 0.0;         // shaft power, starter included (JSBSim's power-hp)
  double indicated_hp = 0.0;     // combustion power less static friction (JSBSim's)
  double fuel_pph = 0.0;         // fuel flow, lbs/hr (0 unless running)
  double air_m3_s = 0.0;         // volume flow of air into the cylinders (for the boost loss)
};
// The steady manifold pressure before any boost ("TMAP", Pa) at a throttle, engine speed (rpm)
// and the ambient and total (pitot) pressures.
[[gnu::always_inline]] inline double piston_tmap_target_pa(const PistonSpec& s, double throttle,
                                                           double p_amb_psf, double p_total_psf,
                                                           double engine_rpm) {
  using namespace piston_model;
  const double thr = std::clamp(throttle, 0.0, 1.0);
  const double p_amb = p_amb_psf * units::kPsfToPa;
  const double p_total = p_total_psf > 0.0 ? p_total_psf * units::kPsfToPa : p_amb;
  const double p_ram = p_amb + s.ram_air_factor * (p_total - p_amb);
  const double speed = std::max(engine_rpm, 0.0) * s.k_piston_speed_fps_per_rpm;
  const double z_engine = speed > 0.0 ? s.peak_piston_speed_fps / speed : 999999.0;
  const double z_throttle = (1.0 - thr) * (1.0 - thr) * s.z_throttle;
  return p_ram * z_engine / (z_engine + s.z_airbox + z_throttle);
}
// Manifold pressure (Pa) the supercharger makes of TMAP at an engine speed and boost speed.
[[gnu::always_inline]] inline double piston_boosted_map_pa(const PistonSpec& s, double tmap_pa,
                                                           double engine_rpm, int boost_speed,
                                                           double throttle) {
  using namespace piston_model;
  if (s.boost_speeds <= 0) return tmap_pa;
  const int k = std::clamp(boost_speed, 0, s.boost_speeds - 1);
  const double factor =
      (s.boost_multiplier[k] - 1.0) / s.rated_rpm[k] * std::max(engine_rpm, 0.0) + 1.0;
  double map = tmap_pa * factor;
  if (!s.boost_override) {
    const double cap = s.takeoff_boost && throttle > 0.98 ? s.takeoff_map_pa[k] : s.rated_map_pa[k];
    map = std::min(map, cap);
  }
  return map;
}
// The boost speed after `current` at an ambient pressure (JSBSim's automatic switching with
// 1000 Pa of hysteresis).
[[gnu::always_inline]] inline int piston_boost_speed(const PistonSpec& s, int current,
                                                     double p_amb_psf) {
  using namespace piston_model;
  if (s.boost_speeds <= 0) return 0;
  int k = std::clamp(current, 0, s.boost_speeds - 1);
  if (s.boost_manual) return k;
  const double p = p_amb_psf * units::kPsfToPa;
  if (k < s.boost_speeds - 1 && p < s.switch_pressure_pa[k] - kBoostHysteresisPa) {
    ++k;
  } else if (k > 0 && p > s.switch_pressure_pa[k - 1] + kBoostHysteresisPa) {
    --k;
  }
  return k;
}
// Equivalence ratio JSBSim's carburettor gives: 1.3 * mixture * 101325 Pa / p_amb.
[[gnu::always_inline]] inline double piston_equivalence_ratio(double mixture, double p_amb_psf) {
  using namespace piston_model;
  return 1.3 * std::max(mixture, 0.0) * kCarburettorPa / std::max(p_amb_psf * units::kPsfToPa, 1.0);
}
// Mixture efficiency at equivalence ratio `phi` (the MIXTURE table of fuel/air mass ratio).
[[gnu::always_inline]] inline double piston_mixture_efficiency(const PistonSpec& s, double phi) {
  using namespace piston_model;
  const LookupTable& t =
      s.mixture_efficiency.empty() ? default_mixture_curve() : s.mixture_efficiency;
  return std::max(0.0, t.lookup(phi / kStoichiometric));
}
// The same, starting the table search at `row_hint` (LookupTable::lookup_from): same value.
[[gnu::always_inline]] inline double piston_mixture_efficiency(const PistonSpec& s, double phi,
                                                               double& row_hint) {
  using namespace piston_model;
  const LookupTable& t =
      s.mixture_efficiency.empty() ? default_mixture_curve() : s.mixture_efficiency;
  return std::max(0.0, t.lookup_from(phi / kStoichiometric, row_hint));
}
// The engine's power and torque at manifold pressure `map_pa` (after boost), `tmap_pa` (before),
// engine speed `rpm`, equivalence ratio `phi` with its mixture efficiency `me`, the magnetos
// (0 off, 1 or 2 one, 3 both) and the running / cranking state.
[[gnu::always_inline]] inline PistonOutput piston_torque_at_mixture(
    const PistonSpec& s, const AirState& air, double map_pa, double tmap_pa, double rpm, double phi,
    double me, int magnetos, bool running, bool cranking) {
  using namespace piston_model;
  PistonOutput o;
  const double n_rpm = std::max(rpm, 0.0);
  const double p_amb = air.p_psf * units::kPsfToPa;
  const double cr = s.compression_ratio;
  // air flow: half the swept volume per revolution times the volumetric efficiency and the
  // exhaust-to-manifold pressure ratio's loss of it, (g - 1) / g + (CR - ratio) / (g (CR - 1))
  // (the constant factors merged at load: PistonSpec::k_air0_m3, k_air1_m3)
  const double ratio = map_pa < 1.0 ? cr : std::min(p_amb / map_pa, cr);
  o.air_m3_s = n_rpm * (s.k_air0_m3 + (cr - ratio) * s.k_air1_m3);
  // fuel: the air's mass flow at the manifold density MAP / (R T_amb) times phi / 14.7
  const double fuel_pph = o.air_m3_s * std::max(map_pa, 0.0) * phi * kFuelPph / air.t_r;

  double indicated_hp = -s.static_friction_hp;
  double fmep = 0.0;
  double starter_hp = 0.0;
  if (running) {
    const double spark = magnetos == 3 ? 1.0 : magnetos == 0 ? 0.0 : s.spark_fail_factor;
    fmep = -(n_rpm * s.k_fmep_pa_per_rpm + s.fmep_static_pa);
    indicated_hp = fuel_pph * s.k_inverse_isfc * me * spark - s.static_friction_hp;
    o.fuel_pph = fuel_pph;
  } else if (cranking) {
    o.q_starter_lbsft = s.starter_torque_lbsft * std::max(0.0, 1.0 - n_rpm / s.starter_rpm);
    starter_hp = o.q_starter_lbsft * std::max(n_rpm, 1.0) / 5252.0;
    indicated_hp = starter_hp;
  }
  const double pmep = (tmap_pa - p_amb) * s.volumetric_efficiency;
  const double pumping_hp = (pmep + fmep) * n_rpm * s.k_pumping;
  double boost_loss_hp = 0.0;
  if (s.boost_loss_factor > 0.0 && tmap_pa > 0.0 && map_pa > tmap_pa) {
    const double g = kGammaBoost;
    boost_loss_hp = tmap_pa * o.air_m3_s * g / (g - 1.0) *
                    (std::pow(map_pa / tmap_pa, (g - 1.0) / g) - 1.0) * s.boost_loss_factor /
                    kWattsPerHp;
  }
  o.indicated_hp = indicated_hp;
  o.power_hp = indicated_hp + pumping_hp - boost_loss_hp;
  // torque of everything but the starter, faded out below kFadeRpm
  const double omega = n_rpm * kRpmToRadS;
  constexpr double omega_fade = kFadeRpm * kRpmToRadS;
  const double other_hp = o.power_hp - starter_hp;
  if (running || cranking) {
    o.q_brake_lbsft =
        other_hp * kHpToFtLbfPerS / std::max(omega, omega_fade) * std::min(1.0, n_rpm / kFadeRpm);
  } else {
    // A stopped engine: as JSBSim 2020.3, its (negative: friction and pumping) power over the
    // shaft speed, taken as 1 rad/s below 0.01 rad/s, so that its static friction holds a
    // propeller at rest against the airflow (the same value as above 30 rpm, where nothing fades)
    o.q_brake_lbsft = other_hp * kHpToFtLbfPerS / (omega > 0.01 ? omega : 1.0);
  }
  return o;
}
// The same, computing phi and me from `mixture`; without boost (map = tmap), MAP in inHg.
PistonOutput piston_torque(const PistonSpec& s, const AirState& air, double map_inhg, double rpm,
                           double mixture, int magnetos, bool running, bool cranking);

// Propeller aerodynamics at one operating point.
struct PropOutput {
  double thrust_lbs = 0.0;
  double torque_lbsft = 0.0;  // absorbed torque at the propeller shaft
  double power_ftlbps = 0.0;
  double j = 0.0;
  double ct = 0.0, cp = 0.0;
  double tip_mach = 0.0;
};
// With torque_only, thrust_lbs and ct stay 0 (the rest as without it): for the shaft torque
// balance, which needs only the absorbed torque.
// A non-null j_row is the search hint of the advance ratio's row in C_THRUST / C_POWER
// (LookupTable::bracket_from): the same loads, found faster while J stays in one interval.
[[gnu::always_inline]] inline PropOutput propeller_loads(const PropellerSpec& s, double rho,
                                                         double a_fps, double v_axial_fps,
                                                         double rpm, double pitch_deg,
                                                         bool torque_only = false,
                                                         double* j_row = nullptr) {
  PropOutput o;
  const double n = std::max(rpm, 0.0) / 60.0;
  const double d = s.diameter_ft;
  // (JSBSim 2020.3: V / D when the propeller is at rest, below 0.01 rev/s)
  o.j = n > 0.01 ? v_axial_fps / (n * d) : v_axial_fps / d;
  if (torque_only) {
    // (any hint gives the bracket lookup() finds; the torque-only caller passes a copy)
    o.cp = (j_row && !s.c_power.empty()
                ? s.c_power.interpolate(s.c_power.bracket_from(o.j, pitch_deg, *j_row))
                : s.c_power.lookup(o.j, pitch_deg)) *
           s.cp_factor;
  } else if (s.shared_ct_cp_breakpoints) {
    // one bracketing for both tables (exactly what two lookups give)
    const LookupTable::Bracket b = j_row ? s.c_thrust.bracket_from(o.j, pitch_deg, *j_row)
                                         : s.c_thrust.bracket(o.j, pitch_deg);
    o.ct = s.c_thrust.interpolate(b) * s.ct_factor;
    o.cp = s.c_power.interpolate(b) * s.cp_factor;
  } else {
    o.ct = s.c_thrust.lookup(o.j, pitch_deg) * s.ct_factor;
    o.cp = s.c_power.lookup(o.j, pitch_deg) * s.cp_factor;
  }
  const double tip = n * s.tip_ft;
  o.tip_mach = a_fps > 0.0 ? std::sqrt(v_axial_fps * v_axial_fps + tip * tip) / a_fps : 0.0;
  if (torque_only) {
    if (!s.cp_mach.empty()) o.cp *= s.cp_mach.lookup(o.tip_mach);
  } else if (s.shared_mach_breakpoints) {
    const LookupTable::Bracket b = s.ct_mach.bracket(o.tip_mach);
    o.ct *= s.ct_mach.interpolate(b);
    o.cp *= s.cp_mach.interpolate(b);
  } else {
    if (!s.ct_mach.empty()) o.ct *= s.ct_mach.lookup(o.tip_mach);
    if (!s.cp_mach.empty()) o.cp *= s.cp_mach.lookup(o.tip_mach);
  }
  // thrust CT rho n^2 D^4, power CP rho n^3 D^5 and torque = P / omega = CP rho n^2 D^5 / (2 pi)
  // (finite at n = 0), the powers of D from the spec
  const double cp_rho_n2 = o.cp * rho * (n * n);
  if (!torque_only) o.thrust_lbs = o.ct * rho * (n * n) * s.d4_ft4;
  o.power_ftlbps = cp_rho_n2 * n * s.d5_ft5;
  o.torque_lbsft = cp_rho_n2 * s.torque_d5_ft5;
  // (at rest these loads vanish with n: JSBSim 2020.3's absorbed power at rest, that of
  // 0.01 rev/s, is below 1e-4 ft*lbf/s for a light aircraft's propeller, and the friction of a
  // stopped engine holds the propeller, piston_torque_at_mixture)
  return o;
}

// Shared by loading (propulsion_load.cpp) and stepping (propulsion.cpp).
inline constexpr double kRpmToRadS = 2.0 * units::kPi / 60.0;
// The value set-running reads for "idle" and the global commands' "no command".
inline constexpr double kSetRunningIdle = -2.0;
inline constexpr double kNoCommand = -1.0;
// The lagged Jacobian's longest life in steps (see propulsion.cpp, kJacobianRelative).
inline constexpr double kJacobianRefreshSteps = 10.0;

// Sets engine i running or stopped (JSBSim's set-running), with the propeller's steady state
// (propulsion.cpp; cold).
void apply_running(const PropulsionData& d, double* v, int i, bool running, bool keep_mixture_command,
                   bool initial_condition = false);

}  // namespace fdm::internal
