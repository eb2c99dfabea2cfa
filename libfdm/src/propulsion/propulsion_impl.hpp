// Private to libfdm/src/propulsion: the compiled, immutable description of engines, thrusters and
// tanks, and the per-component models. All state is in the property values (indices below).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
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
};

// Electric engine (<electric_engine>)
struct ElectricSpec {
  double power_hp = 0.0;
};

enum class EngineType { Piston, Electric };
enum class ThrusterType { Propeller, Direct };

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
};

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
};

struct EngineDef {
  std::string name;
  std::string file;
  EngineType type = EngineType::Piston;
  ThrusterType thruster = ThrusterType::Propeller;
  PistonSpec piston;
  ElectricSpec electric;
  PropellerSpec prop;
  Eigen::Vector3d engine_location_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d thruster_location_in = Eigen::Vector3d::Zero();
  double sense = 1.0;     // +1: clockwise seen from behind
  double p_factor = 0.0;  // in/rad (JSBSim)
  std::vector<int> feeds;
  EngineProps p;
};

struct TankDef {
  bool oxidizer = false;
  Eigen::Vector3d location_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d drain_location_in = Eigen::Vector3d::Zero();
  double capacity_lbs = 0.0;
  double unusable_lbs = 0.0;
  double standpipe_lbs = 0.0;
  double radius_in = 0.0;
  double density_lbs_gal = 6.6;
  bool has_temperature = false;
  double temperature_degc = 0.0;
  double initial_contents_lbs = 0.0;
  double initial_priority = 1.0;
  // properties
  PropertyIndex contents = kNoProperty, pct_full = kNoProperty, priority = kNoProperty,
                volume_gal = kNoProperty, capacity = kNoProperty, unusable = kNoProperty,
                density = kNoProperty, x = kNoProperty, y = kNoProperty, z = kNoProperty,
                temperature = kNoProperty, external_flow = kNoProperty;
};

struct PropulsionData {
  std::vector<EngineDef> engines;
  std::vector<TankDef> tanks;
  // globals
  PropertyIndex magneto_cmd = kNoProperty, starter_cmd = kNoProperty, cutoff_cmd = kNoProperty,
                set_running = kNoProperty, fuel_freeze = kNoProperty,
                total_oxidizer = kNoProperty;
};

// Loaders (one per file of this folder).
void load_piston(const xml::Element& e, PistonSpec& spec);
void load_electric(const xml::Element& e, ElectricSpec& spec);
void load_propeller(const xml::Element& e, PropellerSpec& spec);
void load_tank(const xml::Element& e, TankDef& tank);

// The flight condition an engine sees.
struct AirState {
  double rho_slugft3 = 0.0023769;
  double p_psf = 2116.22;
  double t_r = 518.67;
  double a_fps = 1116.45;
};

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
double piston_tmap_target_pa(const PistonSpec& s, double throttle, double p_amb_psf,
                             double p_total_psf, double engine_rpm);
// Manifold pressure (Pa) the supercharger makes of TMAP at an engine speed and boost speed.
double piston_boosted_map_pa(const PistonSpec& s, double tmap_pa, double engine_rpm,
                             int boost_speed, double throttle);
// The boost speed after `current` at an ambient pressure (JSBSim's automatic switching with
// 1000 Pa of hysteresis).
int piston_boost_speed(const PistonSpec& s, int current, double p_amb_psf);
// Equivalence ratio JSBSim's carburettor gives: 1.3 * mixture * 101325 Pa / p_amb.
double piston_equivalence_ratio(double mixture, double p_amb_psf);
// Mixture efficiency at equivalence ratio `phi` (the MIXTURE table of fuel/air mass ratio).
double piston_mixture_efficiency(const PistonSpec& s, double phi);
// The same, starting the table search at `row_hint` (LookupTable::lookup_from): same value.
double piston_mixture_efficiency(const PistonSpec& s, double phi, double& row_hint);
// The engine's power and torque at manifold pressure `map_pa` (after boost), `tmap_pa` (before),
// engine speed `rpm`, equivalence ratio `phi` with its mixture efficiency `me`, the magnetos
// (0 off, 1 or 2 one, 3 both) and the running / cranking state.
PistonOutput piston_torque_at_mixture(const PistonSpec& s, const AirState& air, double map_pa,
                                      double tmap_pa, double rpm, double phi, double me,
                                      int magnetos, bool running, bool cranking);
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
PropOutput propeller_loads(const PropellerSpec& s, double rho, double a_fps, double v_axial_fps,
                           double rpm, double pitch_deg, bool torque_only = false,
                           double* j_row = nullptr);

}  // namespace fdm::internal
