/// @file
/// Wind model: steady wind, wind shear with height, and Dryden turbulence (MIL-F-8785C /
/// MIL-HDBK-1797), SI throughout. This is libfdm's own model, set through the API; the gusts and
/// turbulence that JSBSim-format files and scripts set through JSBSim's properties
/// (`atmosphere/cosine-gust/*`, `atmosphere/turb-type` ...) are fdm::AtmosphericDisturbances
/// (fdm/disturbances.hpp), computed as JSBSim computes them and added to this wind.
///
/// Conventions:
///  - Wind vectors are the velocity of the air mass relative to the Earth, in NED [m/s]. The
///    aircraft's air-relative velocity is its ground velocity minus the wind.
///  - Wind "from" directions are meteorological: the true heading the wind blows FROM, clockwise
///    from north, in radians. A wind from 0 rad (northerly) has a negative North component.
///  - Altitudes are above ground level (AGL) [m]: the shear profile and the turbulence scales are
///    functions of height above the ground.
///  - Turbulence velocities (u, v, w) are in body axes [m/s]; turbulence rotation rates (p, q, r)
///    are in body axes [rad/s], defined as in MIL-F-8785C (p_g, q_g = dw_g/dx, r_g = -dv_g/dx),
///    i.e. the upper signs of the specification's transfer functions.
///  - MIL-F-8785C aligns the low-altitude gust axes with the mean wind (w vertical); this model
///    applies the u, v, w gusts along the body axes at every height (as the spec does above
///    2000 ft), a simplification that matters only for large attitude or sideslip near the ground.
///
/// Turbulence (MIL-F-8785C section 3.7, Dryden forms; heights in the formulas in ft):
///  - low altitude, h < 1000 ft: L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
///    sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, h >= 10 ft;
///  - medium/high altitude, h > 2000 ft: L_u = L_v = L_w = 1750 ft, sigma_u = sigma_v = sigma_w
///    from the MIL-HDBK-1797 "probability of exceedance" curves (light = 1e-2, moderate = 1e-3,
///    severe = 1e-5), tabulated from 500 to 80 000 ft and interpolated linearly, held beyond;
///  - 1000..2000 ft: sigmas and scales interpolated linearly between the two regimes.
/// (MIL-HDBK-1797 writes the v and w filters with 2 L_v, 2 L_w and halves the scales; the
/// filters are the same.) The intensity is set by W20, the wind speed at 20 ft: the severities
/// are W20 = 15, 30 and 45 kt. For the medium/high-altitude sigma, W20 is mapped onto the
/// curves: 0 kt -> 0, 15 kt -> light, 30 kt -> moderate, 45 kt -> severe, linear in between and
/// proportional beyond 45 kt.
///
/// Filters, V = airspeed (clamped to >= 0.5 m/s), b = wingspan:
///  - u: sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s);
///  - v, w: sigma sqrt(L / (pi V)) (1 + sqrt(3) (L/V) s) / (1 + (L/V) s)^2;
///  - p: sigma_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + (4 b / (pi V)) s));
///  - q: (s / V) / (1 + (4 b / (pi V)) s) applied to w;  r: -(s / V) / (1 + (3 b / (pi V)) s)
///    applied to v.
/// They are discretised exactly for a step of constant V and scales (exact state transition and
/// exact discrete noise covariance), so the stationary standard deviations equal the specified
/// sigmas for any step size. States are normalised to unit variance, so a change of sigma with
/// height rescales the output at once. On the first step after turbulence is enabled or the
/// model is reset, the states are drawn from their stationary distribution.
///
/// Determinism: the noise comes from a std::mt19937_64 owned by the instance (seeded in the
/// constructor or reset()) through a Box-Muller transform written here, so a given seed gives
/// bit-identical output on every standard library.
///
/// Example:
/// @code
///   fdm::WindModel wind{42};
///   wind.set_steady_wind_from(1.5 * std::numbers::pi, 10.0);  // 10 m/s from the west
///   wind.set_power_law_shear(10.0, 1.0 / 7.0);               // 10 m/s is the value at 10 m AGL
///   wind.set_turbulence(fdm::TurbulenceOptions{.severity = fdm::TurbulenceSeverity::Light});
///   wind.step(0.01, 300.0, 50.0, R_ned_from_body);
///   Eigen::Vector3d w_ned = wind.wind_ned_m_s();
/// @endcode
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace fdm {

/// Wind shear profile applied to the horizontal steady wind.
enum class WindShearModel {
  None,      ///< The steady wind at every height.
  Linear,    ///< Speed and direction change linearly with height from a reference height.
  PowerLaw,  ///< Speed = speed_ref (h / h_ref)^exponent, direction unchanged, 0 at and below 0 m.
};

/// @return the enumerator name, e.g. "PowerLaw".
std::string_view to_string(WindShearModel model);

/// Turbulence severity of MIL-F-8785C (sets W20).
enum class TurbulenceSeverity {
  None,      ///< No turbulence unless wind_speed_20ft_m_s is given.
  Light,     ///< W20 = 15 kt; probability of exceedance 1e-2 at medium/high altitude.
  Moderate,  ///< W20 = 30 kt; probability of exceedance 1e-3.
  Severe,    ///< W20 = 45 kt; probability of exceedance 1e-5.
};

/// @return the enumerator name, e.g. "Moderate".
std::string_view to_string(TurbulenceSeverity severity);

/// Wind speed at 20 ft for a severity: 0, 15, 30 or 45 kt, in m/s.
/// @param severity the severity.
/// @return W20 [m/s].
double wind_speed_20ft_m_s(TurbulenceSeverity severity);

/// Dryden turbulence settings. Slots:
/// | name                 | type               | unit | default | valid                        |
/// |----------------------|--------------------|------|---------|------------------------------|
/// | severity             | TurbulenceSeverity | -    | None    | any                          |
/// | wind_speed_20ft_m_s  | double             | m/s  | -1      | < 0: from severity; else finite,
/// <= 100 | | wingspan_m           | double             | m    | 10      | finite, (0, 200] |
struct TurbulenceOptions {
  /// Severity; gives W20 when wind_speed_20ft_m_s is negative.
  TurbulenceSeverity severity{TurbulenceSeverity::None};
  /// W20, the wind speed at 20 ft AGL, overriding the severity when >= 0 [m/s].
  double wind_speed_20ft_m_s{-1.0};
  /// Wingspan b for the rotational terms p, q, r [m].
  double wingspan_m{10.0};

  /// @return the W20 these options stand for [m/s].
  [[nodiscard]] double effective_w20_m_s() const {
    return wind_speed_20ft_m_s >= 0.0 ? wind_speed_20ft_m_s : fdm::wind_speed_20ft_m_s(severity);
  }
  /// Checks the slots against the table above.
  /// @param error if not null and invalid, receives a message naming slot, value and range.
  /// @return true when valid.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

/// Dryden intensities and scale lengths at one height.
struct DrydenParameters {
  double sigma_u_m_s{0.0};  ///< Longitudinal (body x) standard deviation [m/s].
  double sigma_v_m_s{0.0};  ///< Lateral (body y) standard deviation [m/s].
  double sigma_w_m_s{0.0};  ///< Vertical (body z) standard deviation [m/s].
  double length_u_m{0.0};   ///< Scale length L_u [m].
  double length_v_m{0.0};   ///< Scale length L_v [m].
  double length_w_m{0.0};   ///< Scale length L_w [m].
};

/// MIL-F-8785C Dryden intensities and scale lengths (see the file comment).
/// @param altitude_agl_m height above ground [m] (clamped to >= 10 ft = 3.048 m).
/// @param w20_m_s wind speed at 20 ft [m/s], >= 0.
/// @return sigmas and scale lengths.
DrydenParameters dryden_parameters(double altitude_agl_m, double w20_m_s);

/// Stationary standard deviation of the Dryden roll-rate gust p_g (MIL-F-8785C spectrum):
/// sigma_p = sigma_w sqrt(0.1 pi^2 (pi / (4 b))^(1/3) / (b L_w^(2/3))).
/// @param sigma_w_m_s vertical gust intensity [m/s].
/// @param length_w_m vertical scale length [m], > 0.
/// @param wingspan_m wingspan b [m], > 0.
/// @return sigma_p [rad/s].
double dryden_roll_rate_sigma_rad_s(double sigma_w_m_s, double length_w_m, double wingspan_m);

/// Wind at the aircraft: steady wind, shear with height and Dryden turbulence.
/// Thread-compatible; copyable (a copy continues the same random sequence). Setters validate and
/// throw std::invalid_argument; step() and the getters never throw and never allocate.
class WindModel {
 public:
  /// Default seed used by the default constructor.
  static constexpr std::uint64_t kDefaultSeed = 0x243F6A8885A308D3ULL;

  /// Calm air, no shear, no turbulence.
  /// @param seed seed of the turbulence noise generator.
  explicit WindModel(std::uint64_t seed = kDefaultSeed);

  /// Copyable and movable value type (a copy continues the same random sequence).
  WindModel(const WindModel&) = default;
  WindModel& operator=(const WindModel&) = default;
  WindModel(WindModel&&) = default;
  WindModel& operator=(WindModel&&) = default;
  /// Destructor.
  ~WindModel() = default;

  /// Sets the steady wind as a vector. With shear, this is the wind at the reference height.
  /// @param wind_ned_m_s air-mass velocity, NED [m/s] (the down component is kept at all heights).
  /// @throws std::invalid_argument if a component is not finite.
  void set_steady_wind_ned(const Eigen::Vector3d& wind_ned_m_s);

  /// Sets the steady wind from a meteorological direction and speed.
  /// @param from_direction_rad direction the wind blows from, clockwise from true north [rad].
  /// @param speed_m_s horizontal speed [m/s], >= 0.
  /// @param down_m_s vertical component, positive down [m/s].
  /// @throws std::invalid_argument if a value is not finite or the speed is negative.
  void set_steady_wind_from(double from_direction_rad, double speed_m_s, double down_m_s = 0.0);

  /// Linear shear: horizontal speed(h) = max(0, speed_ref + speed_gradient (h - h_ref)) and
  /// from-direction(h) = direction_ref + direction_gradient (h - h_ref), where speed_ref and
  /// direction_ref are those of the steady wind (direction 0 if the steady wind is calm and was
  /// set as a vector).
  /// @param reference_altitude_agl_m h_ref [m].
  /// @param speed_gradient_m_s_per_m change of speed per metre of height [(m/s)/m].
  /// @param direction_gradient_rad_per_m change of from-direction per metre, clockwise [rad/m].
  /// @throws std::invalid_argument if a value is not finite.
  void set_linear_shear(double reference_altitude_agl_m, double speed_gradient_m_s_per_m,
                        double direction_gradient_rad_per_m);

  /// Power-law shear: horizontal speed(h) = speed_ref (h / h_ref)^exponent for h > 0, 0 for
  /// h <= 0; direction unchanged.
  /// @param reference_altitude_agl_m h_ref [m], > 0.
  /// @param exponent the exponent (1/7 over open terrain), in [0, 1].
  /// @throws std::invalid_argument if h_ref <= 0, the exponent is outside [0, 1] or not finite.
  void set_power_law_shear(double reference_altitude_agl_m, double exponent);

  /// Removes the shear: the steady wind applies at every height.
  void clear_shear() { shear_ = WindShearModel::None; }

  /// Enables (or, with zero W20, disables) Dryden turbulence; the filter states restart from their
  /// stationary distribution on the next step. The random sequence is not reseeded.
  /// @param options intensity and wingspan.
  /// @throws std::invalid_argument naming the bad slot.
  void set_turbulence(const TurbulenceOptions& options);

  /// Reseeds the noise generator and restarts the turbulence filters (next step draws stationary
  /// states). Steady wind and shear settings are kept.
  /// @param seed new seed.
  void reset(std::uint64_t seed);

  /// Advances the turbulence by one step and updates the total wind.
  /// Non-finite or non-positive dt_s leaves the turbulence states unchanged; non-finite altitude or
  /// airspeed leave the whole output unchanged.
  /// @param dt_s step [s].
  /// @param altitude_agl_m height above ground [m].
  /// @param airspeed_m_s true airspeed [m/s] (clamped to >= 0.5 m/s for the filter time scales).
  /// @param R_ned_from_body attitude: rotation taking body components to NED components.
  void step(double dt_s, double altitude_agl_m, double airspeed_m_s,
            const Eigen::Matrix3d& R_ned_from_body);

  /// Steady wind plus shear at a height (no turbulence); pure.
  /// @param altitude_agl_m height above ground [m].
  /// @return air-mass velocity, NED [m/s].
  [[nodiscard]] Eigen::Vector3d mean_wind_ned_m_s(double altitude_agl_m) const;

  /// @return total wind after the last step (mean wind + turbulence rotated to NED), NED [m/s].
  [[nodiscard]] const Eigen::Vector3d& wind_ned_m_s() const { return wind_ned_m_s_; }
  /// @return turbulence velocity (u_g, v_g, w_g) after the last step, body axes [m/s].
  [[nodiscard]] const Eigen::Vector3d& turbulence_body_m_s() const { return turbulence_body_m_s_; }
  /// @return turbulence rotation rates (p_g, q_g, r_g) after the last step, body axes [rad/s].
  [[nodiscard]] const Eigen::Vector3d& turbulence_rates_body_rad_s() const {
    return turbulence_rates_body_rad_s_;
  }
  /// @return Dryden intensities and scales used in the last step (zeros if turbulence is off).
  [[nodiscard]] const DrydenParameters& turbulence_parameters() const { return parameters_; }
  /// @return the current turbulence settings.
  [[nodiscard]] const TurbulenceOptions& turbulence_options() const { return turbulence_; }
  /// @return the current shear model.
  [[nodiscard]] WindShearModel shear_model() const { return shear_; }

 private:
  double next_normal();
  void draw_stationary_states();
  // mean_wind_ned_m_s() as step() needs it, with the from-direction's cosine and sine kept from
  // the last step while the direction stays the same (its bits).
  Eigen::Vector3d mean_wind_for_step(double altitude_agl_m);
  // The steady wind without shear, (-speed cos(from), -speed sin(from), down), as
  // mean_wind_ned_m_s() computes it: made by the steady-wind setters (and the constructor), so
  // that step() without shear reads it instead of computing it again.
  void update_steady_mean();
  // The Dryden part of step() (w20 > 0): parameters, filter states, turbulence velocity and rates.
  void advance_turbulence(double dt_s, double altitude_agl_m, double airspeed_m_s);
  Eigen::Vector3d steady_mean_ned_m_s_{Eigen::Vector3d::Zero()};
  double trig_from_rad_{0.0};  // the direction cos_from_/sin_from_ belong to
  double cos_from_{1.0};
  double sin_from_{0.0};

  // Steady wind at the reference height, as horizontal speed + from-direction + down component.
  double speed_ref_m_s_{0.0};
  double from_direction_ref_rad_{0.0};
  double down_m_s_{0.0};
  WindShearModel shear_{WindShearModel::None};
  double shear_reference_agl_m_{0.0};
  double speed_gradient_1_s_{0.0};
  double direction_gradient_rad_m_{0.0};
  double power_exponent_{0.0};

  TurbulenceOptions turbulence_{};
  double w20_m_s_{0.0};
  bool states_initialised_{false};
  // Normalised (unit-variance) filter states.
  double x_u_{0.0};
  double x_v1_{0.0};
  double x_v2_{0.0};
  double x_w1_{0.0};
  double x_w2_{0.0};
  double x_p_{0.0};
  // First-order lags of w_g and v_g for q_g and r_g [m/s].
  double lag_q_m_s_{0.0};
  double lag_r_m_s_{0.0};

  std::mt19937_64 engine_;
  double cached_normal_{0.0};
  bool has_cached_normal_{false};

  DrydenParameters parameters_{};
  Eigen::Vector3d turbulence_body_m_s_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d turbulence_rates_body_rad_s_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d wind_ned_m_s_{Eigen::Vector3d::Zero()};
};

}  // namespace fdm
