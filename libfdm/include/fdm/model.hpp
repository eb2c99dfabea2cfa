/// @file
/// libfdm's main API: load a JSBSim-format aircraft once, fly any number of instances of it.
///
/// An AircraftDefinition is immutable after loading and shared by every Model made from it (its
/// property layout, compiled functions, tables and systems). A Model is one flying aircraft: a
/// property value array plus the rigid-body state, stepped synchronously with step(); it reads no
/// wall clock and never throws while stepping.
///
/// Frames: ECI (Earth-centred inertial, aligned with ECEF at t = 0), ECEF, local NED at the
/// vehicle, body (x forward, y right, z down). SI units throughout this API; the property names
/// keep JSBSim's units (their suffix says which).
///
/// Example:
/// @code
///   auto aircraft = fdm::AircraftDefinition::load("data", "tactical_uav");
///   fdm::Model model(aircraft);
///   model.set_initial_conditions(fdm::load_initial_conditions(aircraft->aircraft_dir() / "cruise.xml"));
///   model.trim(fdm::TrimMode::Longitudinal);
///   for (int i = 0; i < 120 * 60; ++i) model.step();
///   double h_m = model.state().altitude_msl_m;
///   double qbar_psf = model.property(fdm::CoreProperty::AeroQbarPsf);
/// @endcode
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fdm/properties.hpp"
#include "fdm/wind.hpp"

namespace fdm {

class Model;

/// A built-in Earth model (LoadOptions::default_planet and LoadOptions::planet_override).
enum class BuiltinPlanet {
  /// The WGS-84 ellipsoid with WGS-84's rotation rate, GM and J2: geodetic latitudes, heights
  /// above the ellipsoid. libfdm's default.
  Wgs84,
  /// The Earth of the reference JSBSim 2020.3 program: a sphere of the WGS-84 equatorial radius
  /// (geocentric latitudes, heights above the sphere, local axes levelled with the radius) with
  /// WGS-84's rotation rate, GM and J2. avsim-fdm's default (docs/jsbsim-compatibility.md).
  Jsbsim2020,
};

/// Options for loading an aircraft.
struct LoadOptions {
  /// Log a warning for each unknown element (file and line). Unknown elements never change the
  /// model silently: they are either warned about or an error. false: unknown elements are
  /// ignored without a warning (other warnings, and errors, stay).
  bool warn_unknown_elements{true};
  /// A planet file (root element `<planet>`, JSBSim 1.1+'s format: semimajor_axis,
  /// semiminor_axis, rotation_rate, GM, J2) that overrides the aircraft file's `<planet>`, as
  /// JSBSim's --planet option does. Empty: planet_override, else the aircraft's `<planet>`,
  /// else default_planet.
  std::filesystem::path planet_file;
  /// A built-in Earth that overrides the aircraft file's `<planet>` as planet_file does
  /// (avsim-fdm --planet=wgs84). Giving it with planet_file is refused (std::invalid_argument).
  std::optional<BuiltinPlanet> planet_override;
  /// The Earth of an aircraft whose file has no `<planet>` (when neither planet_file nor
  /// planet_override is given). WGS-84 for the library; avsim-fdm and avsim.jsbsim.FGFDMExec fly
  /// Jsbsim2020, as the reference JSBSim 2020.3 program does.
  BuiltinPlanet default_planet{BuiltinPlanet::Wgs84};
};

/// A parsed, compiled aircraft. Immutable and shareable between threads once loaded.
class AircraftDefinition {
 public:
  /// Loads `<root_dir>/aircraft/<name>/<name>.xml` with engines, thrusters and systems resolved
  /// as JSBSim does (aircraft folder, its Engines/ and engine/ sub-folders, then
  /// `<root_dir>/engine/`; systems in the aircraft's Systems/ or systems/, then
  /// `<root_dir>/systems/`).
  /// @throws fdm::XmlError naming file and line for malformed or inconsistent files.
  static std::shared_ptr<const AircraftDefinition> load(const std::filesystem::path& root_dir,
                                                        const std::string& name,
                                                        const LoadOptions& options = {});

  /// Loads an aircraft from its file path; `root_dir` is where engine/ and systems/ are looked
  /// for last.
  static std::shared_ptr<const AircraftDefinition> load_file(const std::filesystem::path& file,
                                                             const std::filesystem::path& root_dir,
                                                             const LoadOptions& options = {});

  ~AircraftDefinition();
  AircraftDefinition(const AircraftDefinition&) = delete;
  AircraftDefinition& operator=(const AircraftDefinition&) = delete;

  /// @return the aircraft's name (the name= attribute of fdm_config).
  const std::string& name() const;
  /// @return the folder the aircraft file is in.
  const std::filesystem::path& aircraft_dir() const;
  /// @return the root folder given to load().
  const std::filesystem::path& root_dir() const;
  /// @return the property layout shared by every instance.
  const PropertyCatalog& catalog() const;
  /// @return the number of engines.
  int engine_count() const;
  /// @return reference wing area (m^2), span (m) and mean chord (m).
  double wing_area_m2() const;
  double wing_span_m() const;
  double wing_chord_m() const;
  /// @return the empty mass (kg) and the total mass at load time with full tanks as the file
  ///         gives their contents (kg).
  double empty_mass_kg() const;

  struct Impl;
  /// Internal; not part of the stable API.
  const Impl& impl() const { return *impl_; }

 private:
  explicit AircraftDefinition(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Numerical integration methods, chosen per state group as JSBSim allows. Forces and moments
/// from aerodynamics, propulsion and ground are evaluated once per step; the methods differ in
/// how they combine derivatives.
enum class Integrator {
  None,                ///< state held constant
  RectangularEuler,    ///< x += dt * xdot(n)
  Trapezoidal,         ///< x += dt/2 * (xdot(n) + xdot(n-1))
  AdamsBashforth2,     ///< 2nd-order Adams-Bashforth
  AdamsBashforth3,     ///< 3rd-order Adams-Bashforth
  AdamsBashforth4,     ///< 4th-order Adams-Bashforth
  RungeKutta4,         ///< classical RK4 on the rigid-body equations in the inertial frame:
                       ///< gyroscopic terms and quaternion kinematics re-evaluated at each
                       ///< stage; position and velocity by the closed form RK4 gives for the
                       ///< translational equations with the gravitation linearised about the
                       ///< step's start; external forces and moments linearly extrapolated
                       ///< in time
};
/// @return the name of an integrator, e.g. "RungeKutta4".
const char* to_string(Integrator i);

/// The integrator for each of JSBSim's four state groups.
struct IntegratorOptions {
  Integrator rotational_rate{Integrator::RungeKutta4};        ///< body rates
  Integrator translational_rate{Integrator::RungeKutta4};     ///< velocity
  Integrator rotational_position{Integrator::RungeKutta4};    ///< attitude quaternion
  Integrator translational_position{Integrator::RungeKutta4}; ///< position
};

/// Gravitation models.
enum class GravityModel {
  Wgs84J2,    ///< WGS-84 J2 zonal harmonic (default, as NASA's check cases)
  Spherical,  ///< GM / r^2 toward the Earth's centre
};
/// @return the name of a gravity model.
const char* to_string(GravityModel g);

/// Options of one Model instance. Plain struct with defaults; see validate().
struct ModelOptions {
  double dt_s{1.0 / 120.0};          ///< fixed step length (s), JSBSim's default 120 Hz
  IntegratorOptions integrators{};   ///< per-state integration methods
  GravityModel gravity{GravityModel::Wgs84J2};
  bool earth_rotation{true};         ///< false: the Earth does not rotate (ECI == ECEF)
  std::uint64_t seed{1};             ///< seeds turbulence and sensor noise of this instance
  /// true: outputs that nothing in the aircraft's files reads (Euler angles, geodetic latitude and
  /// longitude, flight-path angles, calibrated airspeed, pilot accelerations, atmosphere ratios
  /// ...) are computed when first read after a step (property(), property_values(), state()),
  /// with the same values as if computed in the step. false: every output every step.
  bool outputs_on_demand{true};
  /// @return empty if valid, else what is wrong.
  std::string validate() const;
};

/// Initial conditions, in SI. Each optional field that is set is applied; speed and angle
/// fields combine as in JSBSim's init files (one speed source: vt, vc, mach, body or NED
/// components; attitude from psi/theta/phi, or alpha/beta/gamma with the speed).
///
/// A version-2 init file may give its position, attitude, velocity and rates in other frames;
/// those land in the fields marked "(v2)", resolved by Model::set_initial_conditions() with the
/// aircraft's planet. Precedence when several are set: position_ecef_m over latitude/longitude
/// with radius_m over latitude/longitude/altitude; q_ecef_from_body over the Euler angles;
/// velocity_eci_m_s, velocity_ecef_m_s, velocity_ned_m_s, velocity_body_m_s, then the airspeeds;
/// body_rates_eci_rad_s, body_rates_ecef_rad_s, body_rates_local_rad_s, then body_rates_rad_s.
/// ECI here is the model's: aligned with ECEF at the initial time (the loader rotates a file's
/// ECI values by its planet_position_angle into it).
struct InitialConditions {
  double latitude_geod_rad{0.0};       ///< geodetic latitude
  double longitude_rad{0.0};
  std::optional<double> altitude_msl_m;  ///< above mean sea level (the WGS-84 ellipsoid)
  std::optional<double> altitude_agl_m;  ///< above the terrain (used if altitude_msl_m unset)
  double terrain_elevation_m{0.0};     ///< terrain height above MSL
  /// (v2) Distance from the planet's centre (m); with latitude_geod_rad and longitude_rad it
  /// replaces the altitude fields (the height above the planet is solved for).
  std::optional<double> radius_m;
  /// (v2) ECEF position (m); replaces latitude, longitude, altitude and radius_m.
  std::optional<Eigen::Vector3d> position_ecef_m;

  std::optional<double> true_airspeed_m_s;       ///< vt
  std::optional<double> calibrated_airspeed_m_s; ///< vc
  std::optional<double> mach;
  std::optional<Eigen::Vector3d> velocity_body_m_s;  ///< ubody, vbody, wbody (relative to Earth)
  std::optional<Eigen::Vector3d> velocity_ned_m_s;   ///< vnorth, veast, vdown (relative to Earth)

  double psi_rad{0.0};    ///< true heading
  double theta_rad{0.0};  ///< pitch
  double phi_rad{0.0};    ///< roll
  std::optional<double> alpha_rad;  ///< angle of attack (sets theta with gamma)
  std::optional<double> beta_rad;
  std::optional<double> gamma_rad;  ///< flight path angle (sets theta with alpha)
  /// (v2) Attitude of the body relative to ECEF axes (rotates body components into ECEF ones);
  /// replaces psi/theta/phi and alpha/gamma's pitch.
  std::optional<Eigen::Quaterniond> q_ecef_from_body;

  /// (v2) Velocity relative to the Earth in ECEF components (m/s).
  std::optional<Eigen::Vector3d> velocity_ecef_m_s;
  /// (v2) Inertial velocity in ECI components (m/s); the Earth's rotation is taken out.
  std::optional<Eigen::Vector3d> velocity_eci_m_s;

  Eigen::Vector3d body_rates_rad_s{Eigen::Vector3d::Zero()};  ///< p, q, r relative to ECEF
  /// (v2) Angular velocity of the body relative to the local NED frame (which itself turns as
  /// the vehicle moves over the Earth), NED components (rad/s). A version-2 file without
  /// <attitude_rate> sets this to zero, as JSBSim does (reset() it to use body_rates_rad_s).
  std::optional<Eigen::Vector3d> body_rates_local_rad_s;
  /// (v2) Angular velocity of the body relative to ECEF, ECEF components (rad/s).
  std::optional<Eigen::Vector3d> body_rates_ecef_rad_s;
  /// (v2) Angular velocity of the body relative to ECI (inertial), ECI components (rad/s).
  std::optional<Eigen::Vector3d> body_rates_eci_rad_s;

  double wind_from_rad{0.0};  ///< direction the wind blows from (true)
  double wind_speed_m_s{0.0};
  std::optional<Eigen::Vector3d> wind_ned_m_s;  ///< overrides direction/speed when set
  /// (v1 <hwind>) Head wind (m/s, blowing from ahead along the heading psi_rad); with
  /// cross_wind_m_s it replaces that component of the wind after the velocity is set, keeping the
  /// velocity relative to the ground (so the airspeed changes), as JSBSim does.
  std::optional<double> head_wind_m_s;
  /// (v1 <xwind>) Cross wind (m/s, blowing from the left of the heading to its right).
  std::optional<double> cross_wind_m_s;
  /// (v1 <trim>1</trim>) JSBSim's standalone program trims on the ground after loading such a
  /// file; set_initial_conditions() does not trim, avsim-fdm does (TrimMode::Ground).
  bool ground_trim_requested{false};

  /// Engines to start running: -1 all, or an index; empty: none.
  std::vector<int> running_engines;
};

/// Reads a JSBSim init file, `<initialize>` version 1 (no version= or 1.x: latitude, longitude,
/// altitude, vt, psi ...) or version 2 (version="2.x"):
/// | element (v2)            | frame=                       | children, default unit          |
/// |-------------------------|------------------------------|---------------------------------|
/// | position (required)     | ECEF, ECI; geodetic, geocentric (avsim: lat/lon form) | x y z FT; or latitude RAD (type= geodetic/geocentric), longitude RAD and one of altitudeAGL, altitudeMSL, altitude (above elevation), radius FT |
/// | orientation             | local, ECEF, ECI             | roll pitch yaw (or x y z) RAD   |
/// | velocity                | local (N, E, D), body, ECEF, ECI | x y z FT/SEC                |
/// | attitude_rate           | body, local, ECEF, ECI       | x y z RAD/SEC                   |
/// | elevation               | -                            | terrain height FT               |
/// | planet_position_angle (earth_position_angle) | -       | ECI-to-ECEF angle RAD           |
/// | running                 | -                            | engine index, -1 all            |
/// | targetNlf               | -                            | 1 only (other values warned)    |
/// The unit= attribute sits on the frame element (a child's own unit= overrides it). A missing
/// latitude or longitude reads 0, a missing orientation, velocity or rate component 0 (as in
/// JSBSim); a missing x/y/z position coordinate or altitude is an error. Unsupported elements
/// and defaulted coordinates get a warning naming file and line. Geocentric latitudes given with an altitude are
/// converted to geodetic on the WGS-84 ellipsoid (as for version 1).
/// @throws fdm::XmlError naming file and line (unknown frame, missing coordinate, non-number,
///         unsupported version).
InitialConditions load_initial_conditions(const std::filesystem::path& file);

/// Trim modes.
enum class TrimMode {
  Longitudinal,      ///< steady wings-level flight at the current speed and flight path angle
  Full,              ///< as Longitudinal, with the lateral axes balanced too
  CoordinatedTurn,   ///< steady turn at the current bank or turn rate, ball centred
  Ground,            ///< at rest on the ground contacts
};
/// @return the name of a trim mode.
const char* to_string(TrimMode m);

/// Rigid-body and air-data state of a Model, in SI. Read-only snapshot.
struct ModelState {
  double time_s{0.0};
  double latitude_geod_rad{0.0};
  double longitude_rad{0.0};
  double altitude_msl_m{0.0};
  double altitude_agl_m{0.0};
  Eigen::Vector3d position_ecef_m{Eigen::Vector3d::Zero()};
  Eigen::Vector3d velocity_ned_m_s{Eigen::Vector3d::Zero()};   ///< relative to Earth
  Eigen::Vector3d velocity_body_m_s{Eigen::Vector3d::Zero()};  ///< relative to Earth
  Eigen::Quaterniond q_ned_from_body{Eigen::Quaterniond::Identity()};
  double phi_rad{0.0}, theta_rad{0.0}, psi_rad{0.0};
  Eigen::Vector3d body_rates_rad_s{Eigen::Vector3d::Zero()};          ///< relative to ECEF
  Eigen::Vector3d body_rates_inertial_rad_s{Eigen::Vector3d::Zero()}; ///< relative to ECI
  Eigen::Vector3d accel_body_m_s2{Eigen::Vector3d::Zero()};  ///< specific force at the CG
  double true_airspeed_m_s{0.0};
  double calibrated_airspeed_m_s{0.0};
  double equivalent_airspeed_m_s{0.0};
  double ground_speed_m_s{0.0};
  double mach{0.0};
  double alpha_rad{0.0}, beta_rad{0.0};
  double dynamic_pressure_pa{0.0};
  double mass_kg{0.0};
  Eigen::Vector3d wind_ned_m_s{Eigen::Vector3d::Zero()};
};

/// One simulated aircraft.
class Model {
 public:
  /// Makes an instance at rest at lat 0, lon 0, 0 m. Call set_initial_conditions() next.
  /// @throws fdm::Error if `definition` is null or options are invalid.
  explicit Model(std::shared_ptr<const AircraftDefinition> definition,
                 const ModelOptions& options = {});
  ~Model();
  Model(const Model& other);             ///< deep copy of the state; shares the definition
  Model& operator=(const Model& other);
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  /// Resets the state to `ic` (time back to 0, FCS and engine state reset).
  /// @throws fdm::Error if the conditions cannot be met (e.g. no speed and alpha given).
  void set_initial_conditions(const InitialConditions& ic);

  /// Advances one fixed step of options().dt_s. Never throws; a non-finite state stops the
  /// model (diverged() becomes true) instead of propagating NaN.
  void step();
  /// Advances `n` steps.
  void step(int n);
  /// Advances until time_s() >= `time_s` (at least zero steps).
  void run_until(double time_s);

  /// Trims the aircraft, changing the controls and attitude the mode allows.
  /// @throws fdm::TrimError naming the axes that did not converge (the state is then restored).
  void trim(TrimMode mode = TrimMode::Longitudinal);

  /// @return simulation time (s).
  double time_s() const;
  /// @return true if the state became non-finite and stepping stopped.
  bool diverged() const;
  /// Explains a divergence (nothing is computed for it while stepping; this call reads what the
  /// failing step left and the aircraft's files again): the time, the first non-finite quantity
  /// (the property whose producer, a `<function>`, an FCS component or an engine, turned finite
  /// inputs into a non-finite value, with its file and line), the loads and state parts that are
  /// not finite, and the non-finite properties.
  /// @return one line, empty when diverged() is false.
  std::string divergence_report() const;
  /// @return the current state snapshot.
  const ModelState& state() const;
  /// @return the options.
  const ModelOptions& options() const;
  /// @return the definition.
  const AircraftDefinition& definition() const;
  /// @return the definition's shared pointer.
  const std::shared_ptr<const AircraftDefinition>& definition_ptr() const;

  /// @return the index of `name`, or kNoProperty. Resolve once, then use property(index).
  PropertyIndex find_property(std::string_view name) const;
  /// @return the value of property `index` (JSBSim units), 0 <= index < catalog().size().
  ///         An output not yet computed for this step is computed first (see
  ///         ModelOptions::outputs_on_demand): reading is not thread-safe on a shared Model.
  double property(PropertyIndex index) const;
  /// @return the value of a core property.
  double property(CoreProperty p) const { return property(fdm::index(p)); }
  /// Writes property `index`; values read by the model (controls, ic/..., systems) take effect
  /// at the next step. Writes that JSBSim treats as actions (simulation/do_simple_trim,
  /// propulsion/set-running, ic/... then simulation/reset) are carried out.
  /// @throws fdm::Error if index is out of range, or a triggered action fails (e.g. trim).
  void set_property(PropertyIndex index, double value);
  /// By name. @throws fdm::Error naming the property if it does not exist.
  double property(std::string_view name) const;
  void set_property(std::string_view name, double value);
  /// @return every property name, in index order.
  const std::vector<std::string>& property_names() const;
  /// @return the property layout of this instance: the definition's catalog plus any property
  ///         added with add_property().
  const PropertyCatalog& catalog() const;
  /// Adds a property of this instance only (e.g. one a run script declares), or returns the
  /// existing one. Its value is only stored: the compiled model does not read it.
  /// @throws fdm::Error for an invalid name.
  PropertyIndex add_property(std::string_view name, double value = 0.0);
  /// @return the raw value array (JSBSim units, catalog order), every output brought up to
  ///         date first. Call it again after each step: outputs computed on demand are not
  ///         refreshed in an array read earlier unless publish_every_step() asked for them.
  const std::vector<double>& property_values() const;
  /// @return the raw value array as it is, without computing deferred outputs: current for every
  ///         property the model computes in each step (those the aircraft's files refer to, those
  ///         given to publish_every_step(), all of them without ModelOptions::outputs_on_demand).
  const double* property_data() const { return values_.data(); }
  /// Computes the output `index` belongs to in every step from now on, so that it is current in
  /// the raw array without a call (for readers that keep a pointer to property_values()). Other
  /// properties are current anyway; this only changes when the work is done.
  /// @throws fdm::Error if index is out of range.
  void publish_every_step(PropertyIndex index);

  /// Sets a steady wind (NED, the velocity of the air, m/s).
  void set_wind_ned_m_s(const Eigen::Vector3d& wind_ned_m_s);
  /// @return the wind model of this instance (steady wind, shear, Dryden turbulence), for
  ///         configuration. Changes take effect at the next step.
  WindModel& wind();
  const WindModel& wind() const;

  /// Starts (true) or stops (false) engine `engine` (-1: all). Stopping cuts fuel and ignition.
  void set_engine_running(int engine, bool running);

  /// Sets the terrain elevation under the aircraft (above MSL, m): the ground the gear contacts
  /// and the AGL altitude are measured from it from now on (JSBSim: a write to
  /// position/terrain-elevation-asl-ft, which does the same). Nothing else changes: an aircraft
  /// on its gear settles onto the new ground over the next steps. Non-finite values are ignored.
  /// @param elevation_m terrain height above MSL [m].
  void set_terrain_elevation_m(double elevation_m);
  /// @return the terrain elevation in use (above MSL, m).
  double terrain_elevation_m() const;
  /// Applies a force at the centre of gravity, body axes (x forward, y right, z down) [N], from
  /// the next step on, added to the aerodynamic, propulsive and ground loads (the gear's friction
  /// sees it): a launcher's push (avsim's catapult), a tow. Zero removes it; non-finite
  /// components are ignored. Not reported in the forces/ properties (they stay the aircraft's
  /// own, as JSBSim's).
  /// @param force_body_n the force [N].
  void set_applied_force_body_n(const Eigen::Vector3d& force_body_n);
  /// Puts the aircraft at another place in the middle of a run (a harness's `move`): the time,
  /// the FCS, engine and system states are kept, and so are the attitude relative to the local
  /// level frame (with heading `psi_rad` instead, if given), the velocity relative to the Earth
  /// and the body rates (both in body axes). The ground contacts start afresh; the terrain
  /// elevation stays what it was (set it for the new place with set_terrain_elevation_m()).
  /// The outputs are made consistent at once (as JSBSim's RunIC, no time passes).
  /// @throws fdm::Error for a non-finite or out-of-range value (the model is then unchanged).
  void reposition(double latitude_geod_rad, double longitude_rad, double altitude_msl_m,
                  std::optional<double> psi_rad = std::nullopt);

  struct Impl;
  /// Internal; not part of the stable API (fdm::OutputRun reads the state through it).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  // Brings the outputs that `index` (or, with kNoProperty, every output) belongs to up to date.
  void refresh_outputs(PropertyIndex index) const;
  mutable std::vector<double> values_;  // property values, JSBSim units, catalog layout
};

}  // namespace fdm
