/// @file
/// US Standard Atmosphere 1976 and air-data helpers (SI throughout).
///
/// The model follows the US Standard Atmosphere 1976 (NOAA/NASA/USAF, 1976) from 0 to 86 km
/// geometric altitude: seven layers of constant molecular-scale temperature gradient in
/// geopotential altitude, hydrostatic pressure, ideal-gas density, Sutherland viscosity. Outside
/// that range:
///  - below 0 m the first layer's gradient is extrapolated down to -5 km geometric (as the 1976
///    tables do); inputs below -5 km are clamped to -5 km;
///  - above 86 km (84 852 m geopotential) the atmosphere continues isothermal at 186.946 K with a
///    hydrostatic pressure decay (a "sane continuation", not the 1976 upper-atmosphere model);
///    inputs above 1000 km are clamped to 1000 km so that density stays a positive normal number.
/// Between 80 and 86 km the 1976 kinetic temperature differs from the molecular-scale temperature
/// by less than 0.043 %; this model treats them as equal.
///
/// Non-standard days are expressed as JSBSim does it: a temperature offset @c delta_temperature_k
/// shifts the temperature at every altitude while the pressure as a function of geopotential
/// altitude is left unchanged; density then follows from the gas law. An optional sea-level
/// pressure override scales the whole pressure profile by p_sl / 101325 Pa.
///
/// Every function here is pure, allocation-free and never throws, except the Atmosphere
/// constructor which validates its options. NaN inputs give NaN outputs.
///
/// Example:
/// @code
///   fdm::Atmosphere isa_plus_10{fdm::AtmosphereOptions{.delta_temperature_k = 10.0}};
///   fdm::AtmosphereState s = isa_plus_10.at_geometric(3000.0);  // 3000 m above sea level
///   double mach = 80.0 / s.speed_of_sound_m_s;
///   double vc_m_s = fdm::calibrated_airspeed_from_mach_m_s(mach, s.pressure_pa);
/// @endcode
#pragma once

#include <cmath>
#include <string>

namespace fdm {

/// Universal gas constant used by US1976 [J/(mol K)].
inline constexpr double kUs1976GasConstant_j_mol_k = 8.31432;
/// Mean molar mass of sea-level air in US1976 [kg/mol].
inline constexpr double kUs1976AirMolarMass_kg_mol = 0.0289644;
/// Specific gas constant of air, R* / M0 [J/(kg K)] (about 287.0531).
inline constexpr double kAirGasConstant_j_kg_k =
    kUs1976GasConstant_j_mol_k / kUs1976AirMolarMass_kg_mol;
/// Ratio of specific heats of air (dimensionless).
inline constexpr double kAirHeatCapacityRatio = 1.4;
/// Standard gravitational acceleration g0 used for geopotential altitude [m/s^2].
inline constexpr double kStandardGravity_m_s2 = 9.80665;
/// Effective Earth radius r0 used by US1976 for geopotential altitude [m].
inline constexpr double kUs1976EarthRadius_m = 6356766.0;
/// Standard sea-level temperature [K].
inline constexpr double kStdSeaLevelTemperature_k = 288.15;
/// Standard sea-level pressure [Pa].
inline constexpr double kStdSeaLevelPressure_pa = 101325.0;
/// Standard sea-level density, p0 / (R T0) [kg/m^3] (about 1.225).
inline constexpr double kStdSeaLevelDensity_kg_m3 =
    kStdSeaLevelPressure_pa / (kAirGasConstant_j_kg_k * kStdSeaLevelTemperature_k);
/// Sutherland constant beta for air [kg/(m s K^0.5)].
inline constexpr double kSutherlandBeta_kg_m_s_k05 = 1.458e-6;
/// Sutherland temperature S for air [K].
inline constexpr double kSutherlandTemperature_k = 110.4;
/// Lowest geometric altitude modelled; lower inputs are clamped [m].
inline constexpr double kAtmosphereMinAltitude_m = -5000.0;
/// Highest geometric altitude modelled; higher inputs are clamped [m].
inline constexpr double kAtmosphereMaxAltitude_m = 1.0e6;
/// Top of the US1976 tabulated range, geometric [m].
inline constexpr double kUs1976TopGeometric_m = 86000.0;

/// Thermodynamic state of the air at one point. All SI.
struct AtmosphereState {
  double temperature_k{0.0};             ///< Static (kinetic) temperature [K].
  double pressure_pa{0.0};               ///< Static pressure [Pa].
  double density_kg_m3{0.0};             ///< Density [kg/m^3].
  double speed_of_sound_m_s{0.0};        ///< Speed of sound sqrt(gamma R T) [m/s].
  double dynamic_viscosity_pa_s{0.0};    ///< Dynamic viscosity mu, Sutherland's law [Pa s].
  double kinematic_viscosity_m2_s{0.0};  ///< Kinematic viscosity nu = mu / rho [m^2/s].
};

/// Options of a non-standard atmosphere. Slots:
/// | name                                 | type   | unit | default  | valid range               |
/// |--------------------------------------|--------|------|----------|---------------------------|
/// | delta_temperature_k                  | double | K    | 0        | finite, [-150, +150]      |
/// | sea_level_pressure_pa                | double | Pa   | 101325   | finite, [50 000, 150 000] |
/// | sea_level_graded_delta_temperature_k | double | K    | 0        | finite, [-150, +150]      |
/// | pressure_follows_temperature         | bool   | -    | false    | any                       |
///
/// With pressure_follows_temperature (JSBSim's FGStandardAtmosphere, set by the properties
/// `atmosphere/delta-T`, `atmosphere/SL-graded-delta-T` and `atmosphere/P-sl-psf`), a day with a
/// temperature offset or graded delta is hydrostatic: the temperature at geopotential H is
/// T_std(H) + delta_temperature + G (H_f - H) below H_f = 91 km' (G = graded delta / H_f, each
/// layer's gradient less G; the offset alone above H_f), and the pressure follows from it layer
/// by layer up from the sea-level pressure, p = p_b (T_b / (T_b + L (H - H_b)))^(g0 / (R L))
/// (exp(-g0 (H - H_b) / (R T_b)) where L = 0), T_b the layer base's offset temperature. Without
/// it the offset only shifts the temperature and the graded delta is ignored.
struct AtmosphereOptions {
  /// Temperature offset added at every altitude (JSBSim "temperature bias") [K].
  double delta_temperature_k{0.0};
  /// Pressure at 0 m geopotential altitude; the pressure profile is scaled by this / 101325 [Pa].
  double sea_level_pressure_pa{kStdSeaLevelPressure_pa};
  /// Sea-level temperature delta faded out linearly to 0 at 91 km geopotential (JSBSim's
  /// `atmosphere/SL-graded-delta-T`); used only with pressure_follows_temperature [K].
  double sea_level_graded_delta_temperature_k{0.0};
  /// The pressure profile of the offset day (JSBSim's), instead of the standard one.
  bool pressure_follows_temperature{false};

  /// @return true when the hydrostatic profile of an offset day applies (the option is set and
  ///         an offset or graded delta is not zero).
  [[nodiscard]] bool uses_offset_profile() const {
    return pressure_follows_temperature &&
           (delta_temperature_k != 0.0 || sea_level_graded_delta_temperature_k != 0.0);
  }

  /// Checks the slots against the table above.
  /// @param error if not null and the options are invalid, receives a message naming the slot,
  ///              its value and the allowed range.
  /// @return true when every slot is valid.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

/// Geopotential altitude from geometric altitude, US1976 (r0 = 6 356 766 m).
/// @param geometric_alt_m geometric altitude above mean sea level [m].
/// @return geopotential altitude [m'] (H = r0 h / (r0 + h)).
double geopotential_from_geometric_m(double geometric_alt_m);

/// Geometric altitude from geopotential altitude, the inverse of geopotential_from_geometric_m().
/// @param geopotential_alt_m geopotential altitude [m'], must be below r0 for a finite result.
/// @return geometric altitude above mean sea level [m] (h = r0 H / (r0 - H)).
double geometric_from_geopotential_m(double geopotential_alt_m);

/// Standard-day temperature at a geopotential altitude (molecular-scale temperature of US1976).
/// @param geopotential_alt_m geopotential altitude [m'], clamped to the modelled range.
/// @return temperature [K].
double standard_temperature_k(double geopotential_alt_m);

/// Standard-day pressure at a geopotential altitude (sea-level pressure 101325 Pa).
/// @param geopotential_alt_m geopotential altitude [m'], clamped to the modelled range.
/// @return pressure [Pa].
double standard_pressure_pa(double geopotential_alt_m);

/// Full atmosphere state at a geometric altitude, without validation of the options (the caller
/// vouches for them; use Atmosphere to validate once).
/// @param geometric_alt_m geometric altitude above mean sea level [m], clamped to
///        [kAtmosphereMinAltitude_m, kAtmosphereMaxAltitude_m].
/// @param delta_temperature_k temperature offset [K] (pressure profile unchanged).
/// @param sea_level_pressure_pa sea-level pressure scaling the pressure profile [Pa].
/// @return the state; every field is positive for valid options.
AtmosphereState atmosphere_at_geometric(double geometric_alt_m, double delta_temperature_k = 0.0,
                                        double sea_level_pressure_pa = kStdSeaLevelPressure_pa);

/// A reference point on the standard pressure profile that atmosphere_at_geometric(double, double,
/// double, AtmosphereTrack&) keeps between calls, for altitudes that change little from one call
/// to the next (a flight path). Value type; a value-initialised track holds no reference. Its
/// fields belong to that function (callers only keep it, copy it or reset it to {}).
struct AtmosphereTrack {
  double lo_m{1.0};          ///< validity interval [lo_m, hi_m) of geopotential altitude [m'] (empty)
  double hi_m{0.0};          ///< (see lo_m) [m']
  double reference_m{0.0};   ///< geopotential altitude of the reference [m']
  double pressure_pa{0.0};   ///< standard pressure there, as standard_pressure_pa() gives it [Pa]
  double c[5]{};             ///< p / p_ref - 1 = sum c[n-1] (H - reference_m)^n, n = 1..5 [m'^-n]
  int layer{0};              ///< the US1976 layer of the interval
};

/// atmosphere_at_geometric() along a flight path: inside a few tens of metres of the track's
/// reference altitude (and in the same layer) the standard pressure is the reference pressure
/// times the first five terms of its series in the height above the reference, (1 + L dH / T_ref)
/// ^(-g0 / (R L)) binomially (exp(-g0 dH / (R T)) in the isothermal layers), with |g0 dH / (R T)|
/// <= 0.004 so that the first term left out is below 1e-17; elsewhere (and the first time) the
/// closed form at the altitude itself, in long double where that is wider than double, which
/// becomes the new reference. The pressure is within 1.5 ulp of the exact value of the formula
/// (a test sweeps -5 km..1000 km); atmosphere_at_geometric()'s double pow/exp form is off by up to
/// |g0 / (R L)| / 2 ulp (17 ulp at 20..32 km, 3 in the troposphere) and, above 86 km, by
/// g0 dH / (R T) ulp (100 ulp at 1000 km), so the two differ by that error. The temperature is the
/// same; the other fields are made from it and the pressure in the same way.
/// @param geometric_alt_m geometric altitude above mean sea level [m], clamped as above.
/// @param delta_temperature_k temperature offset [K].
/// @param sea_level_pressure_pa sea-level pressure scaling the pressure profile [Pa].
/// @param track the reference, updated when a new one is made.
/// @param viscosity false: the two viscosities are left 0, for a caller that needs them rarely
///        (sutherland_viscosity_pa_s() of the temperature, divided by the density, gives them as
///        this function would).
/// @return the state.
AtmosphereState atmosphere_at_geometric(double geometric_alt_m, double delta_temperature_k,
                                        double sea_level_pressure_pa, AtmosphereTrack& track,
                                        bool viscosity = true);

/// Dynamic viscosity of air by Sutherland's law, mu = beta T^1.5 / (T + S).
/// @param temperature_k static temperature [K], > 0.
/// @return dynamic viscosity [Pa s].
double sutherland_viscosity_pa_s(double temperature_k);

/// Pressure altitude: the geometric altitude at which the standard atmosphere has this pressure
/// (the JSBSim convention: pressure inverted in geopotential altitude, then converted to
/// geometric). Exact closed-form inverse per layer.
/// @param pressure_pa static pressure [Pa], > 0. Values outside the modelled range give the
///        clamped end altitude.
/// @return pressure altitude, geometric [m].
double pressure_altitude_m(double pressure_pa);

/// Density altitude: the geometric altitude at which the standard atmosphere has this density.
/// Exact closed-form inverse per layer.
/// @param density_kg_m3 density [kg/m^3], > 0. Values outside the modelled range give the clamped
///        end altitude.
/// @return density altitude, geometric [m].
double density_altitude_m(double density_kg_m3);

/// Impact pressure qc = pt - p of a pitot tube at a Mach number: isentropic below Mach 1,
/// Rayleigh pitot formula (normal shock ahead of the probe) at and above Mach 1.
/// @param mach Mach number, >= 0 (negative values are treated as 0).
/// @param static_pressure_pa static pressure [Pa].
/// @return impact pressure [Pa].
inline double impact_pressure_from_mach_pa(double mach, double static_pressure_pa);

namespace detail {
/// The supersonic branch of impact_pressure_from_mach_pa() (out of line).
/// @param mach_squared M^2, M >= 1.
/// @param static_pressure_pa static pressure [Pa].
/// @return impact pressure [Pa].
double impact_pressure_supersonic_pa(double mach_squared, double static_pressure_pa);
}  // namespace detail

// Inline: the subsonic branch, (1 + (gamma - 1)/2 M^2)^(gamma/(gamma - 1)) - 1 times p; for air's
// gamma = 1.4 the exponent is 3.5, x^3 sqrt(x), within 2 ulp of pow() and a fraction of its cost.
inline double impact_pressure_from_mach_pa(double mach, double static_pressure_pa) {
  const double m = mach > 0.0 ? mach : (std::isnan(mach) ? mach : 0.0);
  const double m2 = m * m;
  if (m < 1.0) {
    static_assert(kAirHeatCapacityRatio == 1.4, "the subsonic branch assumes the exponent 3.5");
    const double x = 1.0 + 0.5 * (kAirHeatCapacityRatio - 1.0) * m2;
    return static_pressure_pa * (x * x * x * std::sqrt(x) - 1.0);
  }
  return detail::impact_pressure_supersonic_pa(m2, static_pressure_pa);
}

/// Mach number from impact pressure and static pressure, the inverse of
/// impact_pressure_from_mach_pa() (closed form subsonic; fixed-point iteration of the Rayleigh
/// formula, converged to 1e-12, supersonic).
/// @param impact_pressure_pa qc [Pa], >= 0 (negative treated as 0).
/// @param static_pressure_pa static pressure [Pa], > 0.
/// @return Mach number.
double mach_from_impact_pressure(double impact_pressure_pa, double static_pressure_pa);

/// Calibrated airspeed: the speed that gives the same impact pressure at standard sea level
/// (p0 = 101325 Pa, a0 = sqrt(gamma R 288.15 K) = 340.294 m/s) as this Mach at this static
/// pressure. Subsonic and supersonic (Rayleigh pitot) branches on both sides.
/// @param mach Mach number, >= 0.
/// @param static_pressure_pa static pressure [Pa].
/// @return calibrated airspeed [m/s].
double calibrated_airspeed_from_mach_m_s(double mach, double static_pressure_pa);

/// Mach number that gives a calibrated airspeed at a static pressure, the inverse of
/// calibrated_airspeed_from_mach_m_s() (for initial conditions given as vc).
/// @param calibrated_airspeed_m_s calibrated airspeed [m/s], >= 0.
/// @param static_pressure_pa static pressure [Pa], > 0.
/// @return Mach number.
double mach_from_calibrated_airspeed(double calibrated_airspeed_m_s, double static_pressure_pa);

/// Equivalent airspeed, EAS = TAS sqrt(rho / rho0) with rho0 = kStdSeaLevelDensity_kg_m3.
/// @param true_airspeed_m_s true airspeed [m/s].
/// @param density_kg_m3 local density [kg/m^3].
/// @return equivalent airspeed [m/s].
double equivalent_airspeed_m_s(double true_airspeed_m_s, double density_kg_m3);

/// True airspeed from equivalent airspeed, the inverse of equivalent_airspeed_m_s().
/// @param equivalent_airspeed_m_s equivalent airspeed [m/s].
/// @param density_kg_m3 local density [kg/m^3], > 0.
/// @return true airspeed [m/s].
double true_airspeed_from_equivalent_m_s(double equivalent_airspeed_m_s, double density_kg_m3);

/// A validated non-standard atmosphere (US1976 + temperature offset + sea-level pressure).
/// Immutable after construction; copyable; thread-compatible (all methods const).
class Atmosphere {
 public:
  /// Standard day.
  Atmosphere() = default;
  /// @param options non-standard day settings.
  /// @throws std::invalid_argument naming the bad slot, its value and the valid range.
  explicit Atmosphere(const AtmosphereOptions& options);

  /// Copyable and movable value type.
  Atmosphere(const Atmosphere&) = default;
  Atmosphere& operator=(const Atmosphere&) = default;
  Atmosphere(Atmosphere&&) = default;
  Atmosphere& operator=(Atmosphere&&) = default;
  /// Destructor.
  ~Atmosphere() = default;

  /// State at a geometric altitude.
  /// @param geometric_alt_m geometric altitude above mean sea level [m] (clamped to the model).
  /// @return the air state.
  [[nodiscard]] AtmosphereState at_geometric(double geometric_alt_m) const {
    if (offset_profile_) return offset_day_at(geometric_alt_m, true);
    return atmosphere_at_geometric(geometric_alt_m, options_.delta_temperature_k,
                                   options_.sea_level_pressure_pa);
  }
  /// State at a geometric altitude near the track's reference (see the AtmosphereTrack overload
  /// of atmosphere_at_geometric()).
  /// @param geometric_alt_m geometric altitude above mean sea level [m] (clamped to the model).
  /// @param track the reference kept between calls, updated when a new one is made.
  /// @param viscosity false: the viscosities are left 0 (see that function).
  /// @return the air state (pressure within a few ulp of at_geometric()'s).
  [[nodiscard]] AtmosphereState at_geometric(double geometric_alt_m, AtmosphereTrack& track,
                                             bool viscosity = true) const {
    if (offset_profile_) return offset_day_at(geometric_alt_m, viscosity);
    return atmosphere_at_geometric(geometric_alt_m, options_.delta_temperature_k,
                                   options_.sea_level_pressure_pa, track, viscosity);
  }
  /// @return the options this atmosphere was built from.
  [[nodiscard]] const AtmosphereOptions& options() const { return options_; }

 private:
  // The hydrostatic offset day (options_.uses_offset_profile()), see AtmosphereOptions.
  AtmosphereState offset_day_at(double geometric_alt_m, bool viscosity) const;
  AtmosphereOptions options_{};
  bool offset_profile_{false};
  // Per layer of the offset day: base temperature [K], base pressure [Pa], gradient [K/m'].
  double base_temperature_k_[8]{};
  double base_pressure_pa_[8]{};
  double lapse_k_m_[8]{};
};

}  // namespace fdm
