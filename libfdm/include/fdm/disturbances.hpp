/// @file
/// JSBSim's atmospheric disturbances (its FGWinds model, as JSBSim 2020.3 computes them): the
/// steady NED gust, the one-minus-cosine gust and the four turbulence types selected by
/// `atmosphere/turb-type`. This is the part of libfdm that JSBSim-format aircraft and scripts
/// drive through JSBSim's property names (`atmosphere/cosine-gust/...`, `atmosphere/turb-...`);
/// libfdm's own SI wind model with exact Dryden filters is fdm::WindModel (fdm/wind.hpp).
///
/// Units are JSBSim's, as in the properties: ft, ft/s, rad/s, s; vectors NED (north, east,
/// down) unless named body.
///
/// One-minus-cosine gust (`atmosphere/cosine-gust/*`): a direction vector (normalised, any
/// length but zero) in a frame, a magnitude and three durations. The gust is frozen into NED
/// on its first step (body frame: with the attitude then; wind frame: with the attitude, alpha
/// and beta then) and scaled by the profile factor
///   f(t) = (1 - cos(pi t / T1)) / 2            for 0 <= t <= T1,
///          1                                    for T1 < t <= T1 + T2,
///          (1 - cos(pi (1 - (t - T1 - T2) / T3))) / 2 for T1 + T2 < t <= T1 + T2 + T3,
///          0                                    otherwise,
/// t being the time since the start (0 on the gust's first step, dt more on each). When t
/// exceeds T1 + T2 + T3 the gust ends (it contributes 0 from that step) and may be started
/// again. A zero start-up duration steps straight to full strength (JSBSim divides by it and
/// gets NaN). Stopping the gust by writing `start` = 0 freezes its last value, as in JSBSim.
///
/// Turbulence (`atmosphere/turb-type`):
///  - 0 none, 1 "standard" (JSBSim 2020.3 computes nothing for it: the turbulence keeps the
///    value it had);
///  - 2 Culp: a vertical sine of `turb-rate` Hz and weight `turb-rhythmicity` plus random spikes
///    (every 0.71 + 0.5 u s, u uniform in [-1, 1], decaying by 0.9 a step), 40 ft/s at
///    `turb-gain` 1, reduced below three wingspans above the ground; north sin(3 d), east
///    cos(3 d) ft/s and a roll rate 0.04 d rad/s, d the spike's vertical part;
///  - 3 Milspec and 4 Tustin: the MIL-F-8785C Dryden model of Yeager (NASA CR-1998-206937),
///    with the intensity from `turbulence/milspec/windspeed_at_20ft_AGL-fps` (W20) below 1000 ft
///    and from the probability-of-exceedance curve number `turbulence/milspec/severity` (1..7,
///    MIL-F-8785C figure 7; 3 light, 4 moderate, 6 severe; 0 off) above 2000 ft, linear in
///    between. Heights are above sea level (as JSBSim passes them), clamped at 10 ft:
///      h <= 1000:  L_u = h / (0.177 + 0.000823 h)^1.2, L_w = h, sigma_w = 0.1 W20,
///                  sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4;
///      h <= 2000:  L_u = L_w = 1000 + 0.75 (h - 1000),
///                  sigma_u = sigma_w = 0.1 W20 + (h - 1000)/1000 (sigma_table(h) - 0.1 W20);
///      else:       L_u = L_w = 1750, sigma_u = sigma_w = sigma_table(h).
///    With V the true airspeed, b the wingspan (30 ft if 0), T the step: tau_u = L_u/V,
///    tau_w = L_w/V, L_p = sqrt(L_w b)/2.6, tau_p = L_p/V, sigma_p = 1.9 sigma_w / sqrt(L_w b),
///    tau_q = 4b/(pi V), tau_r = 3b/(pi V). Milspec (MIL-STD-1797A first-order forms):
///      u(k) = (1 - T/tau_u) u(k-1) + sigma_u sqrt(2T/tau_u) n_u,
///      v(k) = (1 - 2T/tau_u) v(k-1) + sigma_u sqrt(4T/tau_u) n_v,
///      w(k) = (1 - 2T/tau_w) w(k-1) + sigma_w sqrt(4T/tau_w) n_w,
///      p(k) = (1 - T/tau_p) p(k-1) + sigma_p sqrt(2T/tau_p) n_p,
///      q(k) = (1 - T/tau_q) q(k-1) + pi/(4b) (w(k) - w(k-1)),
///      r(k) = (1 - T/tau_r) r(k-1) + pi/(3b) (v(k) - v(k-1)),
///    n_* independent standard normal draws. Tustin: the bilinear (Tustin) discretisation of
///    the Dryden forms (first order for u and p, second order for v and w with omega = V/L),
///    Yeager's equations (18) to (26). The velocities are turned by the wind heading psiw:
///    north = cos(psiw) u + sin(psiw) v, east = -sin(psiw) u + cos(psiw) v, down = w; the rates
///    (cos(psiw) p + sin(psiw) q, -sin(psiw) p + cos(psiw) q, r) are taken as NED and turned
///    into body axes. Severity 0 or V = 0 gives zero turbulence.
///
/// The random draws come from a std::mt19937_64 owned by the instance through a Box-Muller
/// transform written here: a seed gives the same sequence on every standard library (not
/// JSBSim's sequence, which cannot be matched sample by sample).
///
/// Example:
/// @code
///   fdm::AtmosphericDisturbances d{7};
///   d.cosine_gust().magnitude_fps = 20.0;
///   d.cosine_gust().direction = Eigen::Vector3d(0, 0, -1);  // up, in the local (NED) frame
///   d.start_cosine_gust(true);
///   fdm::DisturbanceInputs in{.dt_s = 1.0 / 120, .true_airspeed_fps = 150, .altitude_asl_ft = 3000};
///   d.step(in);
///   Eigen::Vector3d w = d.wind_ned_fps();  // cosine gust + steady gust + turbulence
/// @endcode
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace fdm {

/// Frame of the cosine gust's direction vector (JSBSim's eGustFrame numbers).
enum class GustFrame : int {
  None = 0,   ///< No frame: the gust stays zero.
  Body = 1,   ///< Body axes (x forward, y right wing, z down).
  Wind = 2,   ///< Wind axes (x along the air-relative velocity).
  Local = 3,  ///< Local NED (the default).
};

/// JSBSim's turbulence types (`atmosphere/turb-type`).
enum class JsbsimTurbulenceType : int {
  None = 0,      ///< No turbulence (zero).
  Standard = 1,  ///< JSBSim 2020.3 computes nothing: the turbulence keeps its last value.
  Culp = 2,      ///< David Culp's sine-and-spike model.
  Milspec = 3,   ///< MIL-F-8785C Dryden, MIL-STD-1797A first-order discrete forms.
  Tustin = 4,    ///< MIL-F-8785C Dryden, Tustin (bilinear) discretisation.
};

/// One-minus-cosine gust profile factor (see the file comment), in [0, 1].
/// @param startup_s start-up duration T1 [s] (0: full strength at once).
/// @param steady_s steady duration T2 [s].
/// @param end_s end duration T3 [s].
/// @param elapsed_s time since the gust started [s].
/// @return the factor.
double cosine_gust_factor(double startup_s, double steady_s, double end_s, double elapsed_s);

/// The one-minus-cosine gust settings (`atmosphere/cosine-gust/*`), JSBSim's defaults. Slots:
/// | name                 | type      | unit | default | JSBSim property              |
/// |----------------------|-----------|------|---------|------------------------------|
/// | startup_duration_s   | double    | s    | 2       | startup-duration-sec         |
/// | steady_duration_s    | double    | s    | 4       | steady-duration-sec          |
/// | end_duration_s       | double    | s    | 2       | end-duration-sec             |
/// | magnitude_fps        | double    | ft/s | 1       | magnitude-ft_sec             |
/// | frame                | GustFrame | -    | Local   | frame                        |
/// | direction            | Vector3d  | -    | 0       | X/Y/Z-velocity-ft_sec        |
struct CosineGustSettings {
  double startup_duration_s{2.0};  ///< Build-up time T1 [s].
  double steady_duration_s{4.0};   ///< Time at full strength T2 [s].
  double end_duration_s{2.0};      ///< Fade-out time T3 [s].
  double magnitude_fps{1.0};       ///< Peak speed [ft/s] (negative reverses the direction).
  GustFrame frame{GustFrame::Local};       ///< Frame of `direction`.
  Eigen::Vector3d direction{Eigen::Vector3d::Zero()};  ///< Direction (normalised when used).
};

/// JSBSim's turbulence settings (`atmosphere/turb-*`, `atmosphere/turbulence/milspec/*`), its
/// defaults. Slots:
/// | name              | type                 | unit | default | JSBSim property                          |
/// |-------------------|----------------------|------|---------|------------------------------------------|
/// | type              | JsbsimTurbulenceType | -    | Milspec | turb-type                                |
/// | rate_hz           | double               | Hz   | 10      | turb-rate (Culp; clamped to [0, 30])     |
/// | gain              | double               | -    | 1       | turb-gain (Culp; clamped to [0, 1])      |
/// | rhythmicity       | double               | -    | 0.1     | turb-rhythmicity (Culp; [0, 1])          |
/// | w20_fps           | double               | ft/s | 0       | turbulence/milspec/windspeed_at_20ft_AGL-fps |
/// | severity          | int                  | -    | 0       | turbulence/milspec/severity (0..7)       |
struct JsbsimTurbulenceSettings {
  JsbsimTurbulenceType type{JsbsimTurbulenceType::Milspec};  ///< Model.
  double rate_hz{10.0};      ///< Culp: frequency of the vertical sine [Hz].
  double gain{1.0};          ///< Culp: gain (1: 40 ft/s peaks).
  double rhythmicity{0.1};   ///< Culp: weight of the sine against the spikes.
  double w20_fps{0.0};       ///< Milspec/Tustin: wind speed at 20 ft [ft/s].
  int severity{0};           ///< Milspec/Tustin: exceedance curve 1..7 (0: off).
};

/// What the disturbances read from the aircraft at each step (JSBSim's FGWinds inputs).
struct DisturbanceInputs {
  double dt_s{0.0};                ///< Step [s].
  double time_s{0.0};              ///< Simulation time (Culp's sine) [s].
  double true_airspeed_fps{0.0};   ///< True airspeed V [ft/s].
  double altitude_asl_ft{0.0};     ///< Height above sea level (Milspec/Tustin scales) [ft].
  double altitude_agl_ft{0.0};     ///< Height above ground (Culp) [ft].
  double wingspan_ft{0.0};         ///< Wingspan b [ft] (0: 30 ft for Milspec/Tustin).
  double psiw_rad{0.0};            ///< Wind heading, the direction the wind blows towards [rad].
  Eigen::Matrix3d R_body_from_ned{Eigen::Matrix3d::Identity()};   ///< JSBSim's Tl2b.
  Eigen::Matrix3d R_body_from_wind{Eigen::Matrix3d::Identity()};  ///< JSBSim's Tw2b.
};

/// Wind-to-body rotation from the angles of attack and sideslip (JSBSim's Tw2b).
/// @param alpha_rad angle of attack [rad].
/// @param beta_rad sideslip angle [rad].
/// @return the matrix taking wind-axis components to body-axis components.
Eigen::Matrix3d body_from_wind_axes(double alpha_rad, double beta_rad);

/// MIL-F-8785C figure 7: turbulence intensity sigma [ft/s] at a height for exceedance curve
/// `severity` (1..7, interpolated between curves and in height, held beyond the ends; 0 and
/// below give 0).
/// @param severity curve number (JSBSim's severity).
/// @param altitude_ft height [ft].
/// @return sigma [ft/s].
double milspec_high_altitude_sigma_fps(double severity, double altitude_ft);

/// Dryden scales and intensities of JSBSim's Milspec/Tustin models at one height.
struct MilspecParameters {
  double length_u_ft{0.0};  ///< L_u (also used for v) [ft].
  double length_w_ft{0.0};  ///< L_w [ft].
  double sigma_u_fps{0.0};  ///< sigma_u (also used for v) [ft/s].
  double sigma_w_fps{0.0};  ///< sigma_w [ft/s].
};

/// The scales and intensities of the file comment.
/// @param altitude_ft height [ft] (clamped to >= 10 ft).
/// @param w20_fps wind speed at 20 ft [ft/s].
/// @param severity exceedance curve (1..7).
/// @return the parameters.
MilspecParameters milspec_parameters(double altitude_ft, double w20_fps, int severity);

/// JSBSim's gusts and turbulence. Copyable value type (a copy continues the same random
/// sequence); never allocates; step() never throws.
class AtmosphericDisturbances {
 public:
  /// Default seed.
  static constexpr std::uint64_t kDefaultSeed = 0x9E3779B97F4A7C15ULL;

  /// No gust, no turbulence (JSBSim's defaults: Milspec with severity 0).
  /// @param seed seed of the random draws.
  explicit AtmosphericDisturbances(std::uint64_t seed = kDefaultSeed);
  AtmosphericDisturbances(const AtmosphericDisturbances&) = default;             ///< Copy.
  AtmosphericDisturbances& operator=(const AtmosphericDisturbances&) = default;  ///< Copy.
  AtmosphericDisturbances(AtmosphericDisturbances&&) = default;                  ///< Move.
  AtmosphericDisturbances& operator=(AtmosphericDisturbances&&) = default;       ///< Move.
  ~AtmosphericDisturbances() = default;                                          ///< Destructor.

  /// Reseeds the random draws (the filter states are kept).
  /// @param seed new seed.
  void reseed(std::uint64_t seed);

  /// @return the cosine gust settings, writable (JSBSim reads them at every step of the gust,
  ///         except the direction and frame, frozen on its first step).
  CosineGustSettings& cosine_gust() { return gust_; }
  /// @return the cosine gust settings.
  [[nodiscard]] const CosineGustSettings& cosine_gust() const { return gust_; }
  /// Starts (true) or stops (false) the cosine gust, as writing `atmosphere/cosine-gust/start`
  /// does: starting a running gust changes nothing; stopping keeps its last value.
  /// @param running the new state.
  void start_cosine_gust(bool running) { gust_running_ = running; }
  /// @return true while the cosine gust runs.
  [[nodiscard]] bool cosine_gust_running() const { return gust_running_; }

  /// @return the turbulence settings, writable.
  JsbsimTurbulenceSettings& turbulence() { return turbulence_; }
  /// @return the turbulence settings.
  [[nodiscard]] const JsbsimTurbulenceSettings& turbulence() const { return turbulence_; }

  /// Sets the steady gust (`atmosphere/gust-north/east/down-fps`).
  /// @param gust_ned_fps gust [ft/s], NED.
  void set_steady_gust_ned_fps(const Eigen::Vector3d& gust_ned_fps) { steady_gust_ned_fps_ = gust_ned_fps; }
  /// @return the steady gust [ft/s], NED.
  [[nodiscard]] const Eigen::Vector3d& steady_gust_ned_fps() const { return steady_gust_ned_fps_; }
  /// Overwrites one turbulence velocity component (`atmosphere/turb-north-fps` ...), as JSBSim
  /// does: the next step of an active model replaces it.
  /// @param axis 0 north, 1 east, 2 down.
  /// @param value_fps the value [ft/s].
  void set_turbulence_component_fps(int axis, double value_fps);

  /// @return true if step() can change anything: a running cosine gust, a non-zero steady gust
  ///         or turbulence, or a turbulence model that computes something (Culp; Milspec or
  ///         Tustin with a severity). When false the outputs are zero and step() may be skipped.
  [[nodiscard]] bool active() const;

  /// One JSBSim FGWinds step: the turbulence, then the cosine gust.
  /// @param in the aircraft's state and the step.
  void step(const DisturbanceInputs& in);

  /// @return steady gust + cosine gust + turbulence [ft/s], NED (add the steady wind for
  ///         JSBSim's total wind).
  [[nodiscard]] Eigen::Vector3d wind_ned_fps() const {
    return steady_gust_ned_fps_ + cosine_gust_ned_fps_ + turbulence_ned_fps_;
  }
  /// @return the cosine gust's present value [ft/s], NED.
  [[nodiscard]] const Eigen::Vector3d& cosine_gust_ned_fps() const { return cosine_gust_ned_fps_; }
  /// @return the turbulence velocity [ft/s], NED (`atmosphere/turb-north-fps` ...).
  [[nodiscard]] const Eigen::Vector3d& turbulence_ned_fps() const { return turbulence_ned_fps_; }
  /// @return the turbulence rotation rates [rad/s], body axes (`atmosphere/p-turb-rad_sec` ...).
  [[nodiscard]] const Eigen::Vector3d& turbulence_rates_body_rad_s() const { return turbulence_rates_body_rad_s_; }
  /// @return the time since the cosine gust started [s] (0 when none runs, or before its first
  ///         step).
  [[nodiscard]] double cosine_gust_elapsed_s() const { return gust_elapsed_s_; }

  /// Only the cosine gust's part of step() (nothing if it does not run): for a caller that must
  /// give a gust started within a step its first step (factor 0, the direction frozen) apart.
  /// @param in the aircraft's state and the step.
  void step_cosine_gust(const DisturbanceInputs& in);

 private:
  double next_normal();
  double next_uniform_symmetric();
  void step_culp(const DisturbanceInputs& in);
  void step_dryden(const DisturbanceInputs& in);

  CosineGustSettings gust_{};
  bool gust_running_{false};
  double gust_elapsed_s_{0.0};
  Eigen::Vector3d gust_frozen_ned_{Eigen::Vector3d::Zero()};  // unit direction in NED, 0 until frozen

  JsbsimTurbulenceSettings turbulence_{};
  // Milspec/Tustin filter states (previous outputs and draws), ft/s and rad/s.
  double u1_{0.0}, v1_{0.0}, v2_{0.0}, w1_{0.0}, w2_{0.0}, p1_{0.0}, q1_{0.0}, r1_{0.0};
  double nu1_{0.0}, nv1_{0.0}, nv2_{0.0}, nw1_{0.0}, nw2_{0.0}, np1_{0.0};
  // Culp state.
  double spike_{0.0}, target_time_s_{0.0}, strength_{0.0};

  std::mt19937_64 engine_;
  double cached_normal_{0.0};
  bool has_cached_normal_{false};

  Eigen::Vector3d steady_gust_ned_fps_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d cosine_gust_ned_fps_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d turbulence_ned_fps_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d turbulence_rates_body_rad_s_{Eigen::Vector3d::Zero()};
};

}  // namespace fdm
