// Steady wind, shear and Dryden turbulence. See fdm/wind.hpp for the model and conventions.
#include "fdm/wind.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace fdm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSqrt3 = std::numbers::sqrt3;
constexpr double kFootToMetre = 0.3048;
constexpr double kKnotToMetrePerSecond = 1852.0 / 3600.0;
constexpr double kMinAirspeed_m_s = 0.5;
constexpr double kMinTurbulenceHeight_ft = 10.0;
constexpr double kHighAltitudeScale_ft = 1750.0;

// MIL-HDBK-1797 medium/high-altitude turbulence intensity (ft/s) against altitude (ft) for the
// probabilities of exceedance 1e-2 (light), 1e-3 (moderate) and 1e-5 (severe).
constexpr int kTableSize = 12;
constexpr std::array<double, kTableSize> kTableAltitude_ft = {500.0,   1750.0,  3750.0,  7500.0,
                                                              15000.0, 25000.0, 35000.0, 45000.0,
                                                              55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<std::array<double, kTableSize>, 3> kTableSigma_ft_s = {{
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
}};

double table_row(int row, double altitude_ft) {
  const auto& alt = kTableAltitude_ft;
  const auto& val = kTableSigma_ft_s[static_cast<std::size_t>(row)];
  if (!(altitude_ft > alt.front())) return val.front();
  if (altitude_ft >= alt.back()) return val.back();
  std::size_t i = 1;
  while (altitude_ft > alt[i]) ++i;
  const double t = (altitude_ft - alt[i - 1]) / (alt[i] - alt[i - 1]);
  return val[i - 1] + t * (val[i] - val[i - 1]);
}

// Medium/high-altitude sigma [ft/s] for a W20 [kt], interpolating between the severity curves.
double high_altitude_sigma_ft_s(double altitude_ft, double w20_kt) {
  if (w20_kt <= 0.0) return 0.0;
  const double light = table_row(0, altitude_ft);
  if (w20_kt <= 15.0) return light * w20_kt / 15.0;
  const double moderate = table_row(1, altitude_ft);
  if (w20_kt <= 30.0) return light + (moderate - light) * (w20_kt - 15.0) / 15.0;
  const double severe = table_row(2, altitude_ft);
  if (w20_kt <= 45.0) return moderate + (severe - moderate) * (w20_kt - 30.0) / 15.0;
  return severe * w20_kt / 45.0;
}

std::string describe(const char* where, const char* slot, double value, const char* rule) {
  std::ostringstream os;
  os << "fdm::" << where << ": " << slot << " = " << value << " " << rule;
  return os.str();
}

void require(bool ok, const char* where, const char* slot, double value, const char* rule) {
  if (!ok) throw std::invalid_argument(describe(where, slot, value, rule));
}

}  // namespace

std::string_view to_string(WindShearModel model) {
  switch (model) {
    case WindShearModel::None:
      return "None";
    case WindShearModel::Linear:
      return "Linear";
    case WindShearModel::PowerLaw:
      return "PowerLaw";
  }
  return "unknown WindShearModel";
}

std::string_view to_string(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::None:
      return "None";
    case TurbulenceSeverity::Light:
      return "Light";
    case TurbulenceSeverity::Moderate:
      return "Moderate";
    case TurbulenceSeverity::Severe:
      return "Severe";
  }
  return "unknown TurbulenceSeverity";
}

double wind_speed_20ft_m_s(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::None:
      return 0.0;
    case TurbulenceSeverity::Light:
      return 15.0 * kKnotToMetrePerSecond;
    case TurbulenceSeverity::Moderate:
      return 30.0 * kKnotToMetrePerSecond;
    case TurbulenceSeverity::Severe:
      return 45.0 * kKnotToMetrePerSecond;
  }
  return 0.0;
}

bool TurbulenceOptions::is_valid(std::string* error) const {
  auto fail = [error](const char* slot, double value, const char* rule) {
    if (error != nullptr) *error = describe("TurbulenceOptions", slot, value, rule);
    return false;
  };
  if (!std::isfinite(wind_speed_20ft_m_s) || wind_speed_20ft_m_s > 100.0) {
    return fail("wind_speed_20ft_m_s", wind_speed_20ft_m_s,
                "must be finite and <= 100 m/s (negative: use the severity)");
  }
  if (!std::isfinite(wingspan_m) || wingspan_m <= 0.0 || wingspan_m > 200.0) {
    return fail("wingspan_m", wingspan_m, "must be in (0, 200] m");
  }
  const int s = static_cast<int>(severity);
  if (s < 0 || s > static_cast<int>(TurbulenceSeverity::Severe)) {
    return fail("severity", s, "is not a TurbulenceSeverity");
  }
  return true;
}

DrydenParameters dryden_parameters(double altitude_agl_m, double w20_m_s) {
  DrydenParameters out;
  if (!(w20_m_s > 0.0)) return out;
  const double h_ft = std::max(altitude_agl_m / kFootToMetre, kMinTurbulenceHeight_ft);
  const double w20_ft_s = w20_m_s / kFootToMetre;
  const double w20_kt = w20_m_s / kKnotToMetrePerSecond;

  auto low = [w20_ft_s](double h, double* su, double* sw, double* lu, double* lw) {
    const double k = 0.177 + 0.000823 * h;
    *sw = 0.1 * w20_ft_s;
    *su = *sw / std::pow(k, 0.4);
    *lu = h / std::pow(k, 1.2);
    *lw = h;
  };
  double su = 0.0, sv = 0.0, sw = 0.0, lu = 0.0, lv = 0.0, lw = 0.0;  // ft/s, ft
  if (h_ft <= 1000.0) {
    low(h_ft, &su, &sw, &lu, &lw);
    sv = su;
    lv = lu;
  } else {
    const double s_high = high_altitude_sigma_ft_s(std::max(h_ft, 2000.0), w20_kt);
    if (h_ft >= 2000.0) {
      su = sv = sw = s_high;
      lu = lv = lw = kHighAltitudeScale_ft;
    } else {
      double su1 = 0.0, sw1 = 0.0, lu1 = 0.0, lw1 = 0.0;
      low(1000.0, &su1, &sw1, &lu1, &lw1);
      const double t = (h_ft - 1000.0) / 1000.0;
      su = sv = su1 + t * (s_high - su1);
      sw = sw1 + t * (s_high - sw1);
      lu = lv = lu1 + t * (kHighAltitudeScale_ft - lu1);
      lw = lw1 + t * (kHighAltitudeScale_ft - lw1);
    }
  }
  out.sigma_u_m_s = su * kFootToMetre;
  out.sigma_v_m_s = sv * kFootToMetre;
  out.sigma_w_m_s = sw * kFootToMetre;
  out.length_u_m = lu * kFootToMetre;
  out.length_v_m = lv * kFootToMetre;
  out.length_w_m = lw * kFootToMetre;
  return out;
}

double dryden_roll_rate_sigma_rad_s(double sigma_w_m_s, double length_w_m, double wingspan_m) {
  const double b = wingspan_m;
  return sigma_w_m_s * std::sqrt(0.1 * kPi * kPi * std::cbrt(kPi / (4.0 * b)) /
                                 (b * std::cbrt(length_w_m * length_w_m)));
}

WindModel::WindModel(std::uint64_t seed) : engine_(seed) { update_steady_mean(); }

void WindModel::update_steady_mean() {
  const double speed = speed_ref_m_s_;
  const double from = from_direction_ref_rad_;
  steady_mean_ned_m_s_ = Eigen::Vector3d(-speed * std::cos(from), -speed * std::sin(from), down_m_s_);
}

void WindModel::set_steady_wind_ned(const Eigen::Vector3d& wind_ned_m_s) {
  require(std::isfinite(wind_ned_m_s.x()), "WindModel::set_steady_wind_ned", "north_m_s",
          wind_ned_m_s.x(), "must be finite");
  require(std::isfinite(wind_ned_m_s.y()), "WindModel::set_steady_wind_ned", "east_m_s",
          wind_ned_m_s.y(), "must be finite");
  require(std::isfinite(wind_ned_m_s.z()), "WindModel::set_steady_wind_ned", "down_m_s",
          wind_ned_m_s.z(), "must be finite");
  speed_ref_m_s_ = std::hypot(wind_ned_m_s.x(), wind_ned_m_s.y());
  from_direction_ref_rad_ =
      speed_ref_m_s_ > 0.0 ? std::atan2(-wind_ned_m_s.y(), -wind_ned_m_s.x()) : 0.0;
  down_m_s_ = wind_ned_m_s.z();
  update_steady_mean();
}

void WindModel::set_steady_wind_from(double from_direction_rad, double speed_m_s, double down_m_s) {
  const char* where = "WindModel::set_steady_wind_from";
  require(std::isfinite(from_direction_rad), where, "from_direction_rad", from_direction_rad,
          "must be finite");
  require(std::isfinite(speed_m_s) && speed_m_s >= 0.0, where, "speed_m_s", speed_m_s,
          "must be finite and >= 0");
  require(std::isfinite(down_m_s), where, "down_m_s", down_m_s, "must be finite");
  speed_ref_m_s_ = speed_m_s;
  from_direction_ref_rad_ = from_direction_rad;
  down_m_s_ = down_m_s;
  update_steady_mean();
}

void WindModel::set_linear_shear(double reference_altitude_agl_m, double speed_gradient_m_s_per_m,
                                 double direction_gradient_rad_per_m) {
  const char* where = "WindModel::set_linear_shear";
  require(std::isfinite(reference_altitude_agl_m), where, "reference_altitude_agl_m",
          reference_altitude_agl_m, "must be finite");
  require(std::isfinite(speed_gradient_m_s_per_m), where, "speed_gradient_m_s_per_m",
          speed_gradient_m_s_per_m, "must be finite");
  require(std::isfinite(direction_gradient_rad_per_m), where, "direction_gradient_rad_per_m",
          direction_gradient_rad_per_m, "must be finite");
  shear_ = WindShearModel::Linear;
  shear_reference_agl_m_ = reference_altitude_agl_m;
  speed_gradient_1_s_ = speed_gradient_m_s_per_m;
  direction_gradient_rad_m_ = direction_gradient_rad_per_m;
}

void WindModel::set_power_law_shear(double reference_altitude_agl_m, double exponent) {
  const char* where = "WindModel::set_power_law_shear";
  require(std::isfinite(reference_altitude_agl_m) && reference_altitude_agl_m > 0.0, where,
          "reference_altitude_agl_m", reference_altitude_agl_m, "must be finite and > 0 m");
  require(std::isfinite(exponent) && exponent >= 0.0 && exponent <= 1.0, where, "exponent",
          exponent, "must be in [0, 1]");
  shear_ = WindShearModel::PowerLaw;
  shear_reference_agl_m_ = reference_altitude_agl_m;
  power_exponent_ = exponent;
}

void WindModel::set_turbulence(const TurbulenceOptions& options) {
  std::string error;
  if (!options.is_valid(&error)) throw std::invalid_argument(error);
  turbulence_ = options;
  w20_m_s_ = options.effective_w20_m_s();
  states_initialised_ = false;
  if (!(w20_m_s_ > 0.0)) {
    parameters_ = DrydenParameters{};
    turbulence_body_m_s_.setZero();
    turbulence_rates_body_rad_s_.setZero();
  }
}

void WindModel::reset(std::uint64_t seed) {
  engine_.seed(seed);
  has_cached_normal_ = false;
  states_initialised_ = false;
  turbulence_body_m_s_.setZero();
  turbulence_rates_body_rad_s_.setZero();
}

double WindModel::next_normal() {
  if (has_cached_normal_) {
    has_cached_normal_ = false;
    return cached_normal_;
  }
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  // u1 in (0, 1], u2 in [0, 1): 53-bit uniforms from the top bits of the engine output.
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kScale;
  const double u2 = static_cast<double>(engine_() >> 11) * kScale;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = 2.0 * kPi * u2;
  cached_normal_ = r * std::sin(theta);
  has_cached_normal_ = true;
  return r * std::cos(theta);
}

void WindModel::draw_stationary_states() {
  // Stationary covariance of the normalised second-order states: [[1/2, 1/4], [1/4, 1/4]].
  constexpr double kL11 = 0.70710678118654752;  // sqrt(1/2)
  constexpr double kL21 = 0.35355339059327376;  // (1/4) / sqrt(1/2)
  constexpr double kL22 = 0.35355339059327376;  // sqrt(1/4 - 1/8)
  x_u_ = next_normal();
  double n1 = next_normal();
  double n2 = next_normal();
  x_v1_ = kL11 * n1;
  x_v2_ = kL21 * n1 + kL22 * n2;
  n1 = next_normal();
  n2 = next_normal();
  x_w1_ = kL11 * n1;
  x_w2_ = kL21 * n1 + kL22 * n2;
  x_p_ = next_normal();
}

namespace {

// Exact discrete update of a unit-variance first-order Gauss-Markov state over h = dt / tau.
double first_order_step(double x, double h, double noise) {
  return std::exp(-h) * x + std::sqrt(-std::expm1(-2.0 * h)) * noise;
}

// Exact discrete update of the normalised Dryden second-order states over h = dt V / L:
// x1' = -x1 / T + n / T, x2' = (x1 - x2) / T with stationary covariance P = [[1/2,1/4],[1/4,1/4]];
// the discrete noise covariance is Q = P - A P A^T.
void second_order_step(double* x1, double* x2, double h, double n1, double n2) {
  const double phi = std::exp(-h);
  const double em = -std::expm1(-2.0 * h);  // 1 - phi^2
  const double phi2 = 1.0 - em;
  const double q11 = 0.5 * em;
  const double q12 = 0.25 * em - 0.5 * phi2 * h;
  const double q22 = 0.25 * em - 0.5 * phi2 * h * (h + 1.0);
  double l11 = 0.0, l21 = 0.0, l22 = 0.0;
  if (q11 > 0.0) {
    l11 = std::sqrt(q11);
    l21 = q12 / l11;
    l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
  }
  const double a = *x1;
  const double b = *x2;
  *x1 = phi * a + l11 * n1;
  *x2 = phi * (h * a + b) + l21 * n1 + l22 * n2;
}

}  // namespace

void WindModel::step(double dt_s, double altitude_agl_m, double airspeed_m_s,
                     const Eigen::Matrix3d& R_ned_from_body) {
  if (!std::isfinite(altitude_agl_m) || !std::isfinite(airspeed_m_s)) return;
  if (w20_m_s_ > 0.0) advance_turbulence(dt_s, altitude_agl_m, airspeed_m_s);
  // Without shear the mean wind is the steady one the setters made (the same bits as
  // mean_wind_ned_m_s()). Without turbulence turbulence_body_m_s_ is zero, but its rotation is
  // kept: R * 0 is -0, +0 or NaN by the signs and finiteness of R, and the sum keeps those bits.
  if (shear_ == WindShearModel::None) {
    wind_ned_m_s_ = steady_mean_ned_m_s_ + R_ned_from_body * turbulence_body_m_s_;
  } else {
    wind_ned_m_s_ = mean_wind_for_step(altitude_agl_m) + R_ned_from_body * turbulence_body_m_s_;
  }
}

// Out of line, so that step() without turbulence stays a small leaf function.
[[gnu::noinline]] void WindModel::advance_turbulence(double dt_s, double altitude_agl_m,
                                                     double airspeed_m_s) {
  parameters_ = dryden_parameters(altitude_agl_m, w20_m_s_);
  const double v = std::max(airspeed_m_s, kMinAirspeed_m_s);
  const double b = turbulence_.wingspan_m;
  const bool fresh = !states_initialised_;
  if (fresh) {
    draw_stationary_states();
    states_initialised_ = true;
  } else if (std::isfinite(dt_s) && dt_s > 0.0) {
    x_u_ = first_order_step(x_u_, dt_s * v / parameters_.length_u_m, next_normal());
    double n1 = next_normal();
    double n2 = next_normal();
    second_order_step(&x_v1_, &x_v2_, dt_s * v / parameters_.length_v_m, n1, n2);
    n1 = next_normal();
    n2 = next_normal();
    second_order_step(&x_w1_, &x_w2_, dt_s * v / parameters_.length_w_m, n1, n2);
    x_p_ = first_order_step(x_p_, dt_s * kPi * v / (4.0 * b), next_normal());
  }
  const double ug = parameters_.sigma_u_m_s * x_u_;
  const double vg = parameters_.sigma_v_m_s * (kSqrt3 * x_v1_ + (1.0 - kSqrt3) * x_v2_);
  const double wg = parameters_.sigma_w_m_s * (kSqrt3 * x_w1_ + (1.0 - kSqrt3) * x_w2_);
  const double pg =
      dryden_roll_rate_sigma_rad_s(parameters_.sigma_w_m_s, parameters_.length_w_m, b) * x_p_;
  if (fresh) {
    lag_q_m_s_ = wg;
    lag_r_m_s_ = vg;
  } else if (std::isfinite(dt_s) && dt_s > 0.0) {
    // First-order lags with tau_q = 4 b / (pi V), tau_r = 3 b / (pi V).
    lag_q_m_s_ += -std::expm1(-dt_s * kPi * v / (4.0 * b)) * (wg - lag_q_m_s_);
    lag_r_m_s_ += -std::expm1(-dt_s * kPi * v / (3.0 * b)) * (vg - lag_r_m_s_);
  }
  const double qg = kPi / (4.0 * b) * (wg - lag_q_m_s_);
  const double rg = -kPi / (3.0 * b) * (vg - lag_r_m_s_);
  turbulence_body_m_s_ = Eigen::Vector3d(ug, vg, wg);
  turbulence_rates_body_rad_s_ = Eigen::Vector3d(pg, qg, rg);
}

Eigen::Vector3d WindModel::mean_wind_for_step(double altitude_agl_m) {
  if (shear_ == WindShearModel::Linear) return mean_wind_ned_m_s(altitude_agl_m);
  // No shear or a power law: the direction is the reference direction, usually the same as
  // last step (compared by its bits, so -0 is not taken for +0).
  if (std::memcmp(&from_direction_ref_rad_, &trig_from_rad_, sizeof(double)) != 0) {
    trig_from_rad_ = from_direction_ref_rad_;
    cos_from_ = std::cos(trig_from_rad_);
    sin_from_ = std::sin(trig_from_rad_);
  }
  double speed = speed_ref_m_s_;
  if (shear_ == WindShearModel::PowerLaw) {
    speed = altitude_agl_m > 0.0
                ? speed * std::pow(altitude_agl_m / shear_reference_agl_m_, power_exponent_)
                : 0.0;
  }
  return Eigen::Vector3d(-speed * cos_from_, -speed * sin_from_, down_m_s_);
}

Eigen::Vector3d WindModel::mean_wind_ned_m_s(double altitude_agl_m) const {
  double speed = speed_ref_m_s_;
  double from = from_direction_ref_rad_;
  switch (shear_) {
    case WindShearModel::None:
      break;
    case WindShearModel::Linear: {
      const double dh = altitude_agl_m - shear_reference_agl_m_;
      speed = std::max(0.0, speed + speed_gradient_1_s_ * dh);
      from += direction_gradient_rad_m_ * dh;
      break;
    }
    case WindShearModel::PowerLaw:
      speed = altitude_agl_m > 0.0
                  ? speed * std::pow(altitude_agl_m / shear_reference_agl_m_, power_exponent_)
                  : 0.0;
      break;
  }
  return Eigen::Vector3d(-speed * std::cos(from), -speed * std::sin(from), down_m_s_);
}

}  // namespace fdm
