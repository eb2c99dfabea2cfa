// JSBSim's gusts and turbulence (its FGWinds). See fdm/disturbances.hpp for the equations.
#include "fdm/disturbances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fdm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSqrt3 = std::numbers::sqrt3;

// MIL-F-8785C figure 7: sigma [ft/s] against height [ft] for the exceedance curves 1..7.
constexpr int kHeights = 12;
constexpr std::array<double, kHeights> kCurveHeight_ft = {500.0,   1750.0,  3750.0,  7500.0,
                                                          15000.0, 25000.0, 35000.0, 45000.0,
                                                          55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<std::array<double, kHeights>, 7> kCurveSigma_fps = {{
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

// One curve at a height, linear between the tabulated heights and held beyond them.
double curve_at(int curve, double h_ft) {
  const auto& s = kCurveSigma_fps[static_cast<std::size_t>(curve)];
  if (!(h_ft > kCurveHeight_ft.front())) return s.front();
  if (h_ft >= kCurveHeight_ft.back()) return s.back();
  std::size_t i = 1;
  while (h_ft > kCurveHeight_ft[i]) ++i;
  const double f = (h_ft - kCurveHeight_ft[i - 1]) / (kCurveHeight_ft[i] - kCurveHeight_ft[i - 1]);
  return s[i - 1] + f * (s[i] - s[i - 1]);
}

}  // namespace

double cosine_gust_factor(double startup_s, double steady_s, double end_s, double elapsed_s) {
  const double t = elapsed_s;
  if (!(t >= 0.0)) return 0.0;
  if (t <= startup_s) {
    // (JSBSim would divide 0 by 0 for a zero start-up: full strength at once instead)
    return startup_s > 0.0 ? 0.5 * (1.0 - std::cos(kPi * t / startup_s)) : 1.0;
  }
  const double steady_end = startup_s + steady_s;
  if (t <= steady_end) return 1.0;
  if (t <= steady_end + end_s) return 0.5 * (1.0 - std::cos(kPi * (1.0 - (t - steady_end) / end_s)));
  return 0.0;
}

Eigen::Matrix3d body_from_wind_axes(double alpha_rad, double beta_rad) {
  const double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  const double cb = std::cos(beta_rad), sb = std::sin(beta_rad);
  Eigen::Matrix3d m;
  m << ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca;
  return m;
}

double milspec_high_altitude_sigma_fps(double severity, double altitude_ft) {
  if (!(severity > 0.0)) return 0.0;
  // Curves numbered 1..7; between two curves linear in the number, held beyond 1 and 7.
  if (severity <= 1.0) return curve_at(0, altitude_ft);
  if (severity >= 7.0) return curve_at(6, altitude_ft);
  const int lo = static_cast<int>(std::floor(severity));
  const double f = severity - lo;
  const double a = curve_at(lo - 1, altitude_ft);
  return f == 0.0 ? a : a + f * (curve_at(lo, altitude_ft) - a);
}

MilspecParameters milspec_parameters(double altitude_ft, double w20_fps, int severity) {
  const double h = std::max(altitude_ft, 10.0);
  MilspecParameters p;
  const double low_sigma_w = 0.1 * w20_fps;
  if (h <= 1000.0) {
    const double k = 0.177 + 0.000823 * h;
    p.length_u_ft = h / std::pow(k, 1.2);
    p.length_w_ft = h;
    p.sigma_w_fps = low_sigma_w;
    p.sigma_u_fps = low_sigma_w / std::pow(k, 0.4);
  } else if (h <= 2000.0) {
    const double f = (h - 1000.0) / 1000.0;
    p.length_u_ft = p.length_w_ft = 1000.0 + f * 750.0;
    p.sigma_u_fps = p.sigma_w_fps =
        low_sigma_w + f * (milspec_high_altitude_sigma_fps(severity, h) - low_sigma_w);
  } else {
    p.length_u_ft = p.length_w_ft = 1750.0;
    p.sigma_u_fps = p.sigma_w_fps = milspec_high_altitude_sigma_fps(severity, h);
  }
  return p;
}

AtmosphericDisturbances::AtmosphericDisturbances(std::uint64_t seed) : engine_(seed) {}

void AtmosphericDisturbances::reseed(std::uint64_t seed) {
  engine_.seed(seed);
  has_cached_normal_ = false;
}

void AtmosphericDisturbances::set_turbulence_component_fps(int axis, double value_fps) {
  if (axis >= 0 && axis < 3) turbulence_ned_fps_[axis] = value_fps;
}

bool AtmosphericDisturbances::active() const {
  if (gust_running_) return true;
  switch (turbulence_.type) {
    case JsbsimTurbulenceType::Culp:
      return true;
    case JsbsimTurbulenceType::Milspec:
    case JsbsimTurbulenceType::Tustin:
      // with severity 0 a step zeroes the turbulence: needed once if it is not zero
      return turbulence_.severity != 0 || !turbulence_ned_fps_.isZero(0.0) ||
             !turbulence_rates_body_rad_s_.isZero(0.0);
    case JsbsimTurbulenceType::None:
    case JsbsimTurbulenceType::Standard:
      break;
  }
  return false;
}

double AtmosphericDisturbances::next_normal() {
  if (has_cached_normal_) {
    has_cached_normal_ = false;
    return cached_normal_;
  }
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kScale;  // (0, 1]
  const double u2 = static_cast<double>(engine_() >> 11) * kScale;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  cached_normal_ = r * std::sin(2.0 * kPi * u2);
  has_cached_normal_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

double AtmosphericDisturbances::next_uniform_symmetric() {
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  return 2.0 * (static_cast<double>(engine_() >> 11) * kScale) - 1.0;
}

void AtmosphericDisturbances::step(const DisturbanceInputs& in) {
  switch (turbulence_.type) {
    case JsbsimTurbulenceType::Culp:
      step_culp(in);
      break;
    case JsbsimTurbulenceType::Milspec:
    case JsbsimTurbulenceType::Tustin:
      step_dryden(in);
      break;
    case JsbsimTurbulenceType::None:
    case JsbsimTurbulenceType::Standard:
      break;  // JSBSim 2020.3 leaves the turbulence as it is
  }
  step_cosine_gust(in);
}

void AtmosphericDisturbances::step_culp(const DisturbanceInputs& in) {
  JsbsimTurbulenceSettings& s = turbulence_;
  turbulence_rates_body_rad_s_.x() = 0.0;  // JSBSim's wind_from_clockwise, always 0
  if (s.gain == 0.0) return;
  // JSBSim clamps its inputs in place.
  s.gain = std::clamp(s.gain, 0.0, 1.0);
  s.rate_hz = std::clamp(s.rate_hz, 0.0, 30.0);
  s.rhythmicity = std::clamp(s.rhythmicity, 0.0, 1.0);
  const double t = in.time_s;
  const double sine = std::sin(t * s.rate_hz * 2.0 * kPi);
  if (target_time_s_ == 0.0) {
    strength_ = next_uniform_symmetric();
    target_time_s_ = t + 0.71 + strength_ * 0.5;
  }
  if (t > target_time_s_) {
    spike_ = 1.0;
    target_time_s_ = 0.0;
  }
  constexpr double kMaxVertical_fps = 40.0;
  const double delta = strength_ * kMaxVertical_fps * s.gain * (1.0 - s.rhythmicity) * spike_;
  double down = sine * kMaxVertical_fps * s.gain * s.rhythmicity + delta;
  const double spans = in.altitude_agl_ft / in.wingspan_ft;
  if (spans < 3.0) down *= spans * 0.3333;
  turbulence_ned_fps_ = Eigen::Vector3d(std::sin(3.0 * delta), std::cos(3.0 * delta), down);
  turbulence_rates_body_rad_s_.x() += 0.04 * delta;
  spike_ *= 0.9;
}

void AtmosphericDisturbances::step_dryden(const DisturbanceInputs& in) {
  const JsbsimTurbulenceSettings& s = turbulence_;
  const double V = in.true_airspeed_fps;
  if (s.severity == 0 || V == 0.0) {
    turbulence_ned_fps_.setZero();
    turbulence_rates_body_rad_s_.setZero();
    return;
  }
  const double b = in.wingspan_ft == 0.0 ? 30.0 : in.wingspan_ft;
  const MilspecParameters m = milspec_parameters(in.altitude_asl_ft, s.w20_fps, s.severity);
  const double T = in.dt_s;
  const double Lw = m.length_w_ft, Lu = m.length_u_ft;
  const double su = m.sigma_u_fps, sw = m.sigma_w_fps;
  const double sp = 1.9 / std::sqrt(Lw * b) * sw;
  const double tau_u = Lu / V, tau_w = Lw / V;
  const double tau_p = std::sqrt(Lw * b) / 2.6 / V;
  const double tau_q = 4.0 * b / kPi / V, tau_r = 3.0 * b / kPi / V;
  const double nu = next_normal(), nv = next_normal(), nw = next_normal(), np = next_normal();
  double u = 0.0, v = 0.0, w = 0.0, p = 0.0, q = 0.0, r = 0.0;
  if (s.type == JsbsimTurbulenceType::Tustin) {
    // Bilinear transform with prewarping at each filter's corner (Yeager's C_BL); JSBSim uses
    // the u filter's constant for v and w too.
    const double c = 1.0 / (tau_u * std::tan(0.5 * T / tau_u));
    const double cp = 1.0 / (tau_p * std::tan(0.5 * T / tau_p));
    const double cq = 1.0 / (tau_q * std::tan(0.5 * T / tau_q));
    const double cr = 1.0 / (tau_r * std::tan(0.5 * T / tau_r));
    u = -(1.0 - c * tau_u) / (1.0 + c * tau_u) * u1_ +
        su * std::sqrt(2.0 * tau_u / T) / (1.0 + c * tau_u) * (nu + nu1_);
    auto second_order = [c, T](double omega, double sigma, double y1, double y2, double n0, double n1, double n2) {
      const double den = (omega + c) * (omega + c);
      return -2.0 * (omega * omega - c * c) / den * y1 - (omega - c) * (omega - c) / den * y2 +
             sigma * std::sqrt(3.0 * omega / T) / den *
                 ((c + omega / kSqrt3) * n0 + 2.0 / kSqrt3 * omega * n1 + (omega / kSqrt3 - c) * n2);
    };
    v = second_order(V / Lu, su, v1_, v2_, nv, nv1_, nv2_);
    w = second_order(V / Lw, sw, w1_, w2_, nw, nw1_, nw2_);
    p = -(1.0 - cp * tau_p) / (1.0 + cp * tau_p) * p1_ +
        sp * std::sqrt(2.0 * tau_p / T) / (1.0 + cp * tau_p) * (np + np1_);
    const double kq = 4.0 * b * cq / kPi / V, kr = 3.0 * b * cr / kPi / V;
    q = -(1.0 - kq) / (1.0 + kq) * q1_ + cq / V / (1.0 + kq) * (w - w1_);
    r = -(1.0 - kr) / (1.0 + kr) * r1_ + cr / V / (1.0 + kr) * (v - v1_);
  } else {
    u = (1.0 - T / tau_u) * u1_ + su * std::sqrt(2.0 * T / tau_u) * nu;
    v = (1.0 - 2.0 * T / tau_u) * v1_ + su * std::sqrt(4.0 * T / tau_u) * nv;
    w = (1.0 - 2.0 * T / tau_w) * w1_ + sw * std::sqrt(4.0 * T / tau_w) * nw;
    p = (1.0 - T / tau_p) * p1_ + sp * std::sqrt(2.0 * T / tau_p) * np;
    q = (1.0 - T / tau_q) * q1_ + kPi / 4.0 / b * (w - w1_);
    r = (1.0 - T / tau_r) * r1_ + kPi / 3.0 / b * (v - v1_);
  }
  const double c = std::cos(in.psiw_rad), sn = std::sin(in.psiw_rad);
  turbulence_ned_fps_ = Eigen::Vector3d(c * u + sn * v, -sn * u + c * v, w);
  turbulence_rates_body_rad_s_ = in.R_body_from_ned * Eigen::Vector3d(c * p + sn * q, -sn * p + c * q, r);
  u1_ = u;
  nu1_ = nu;
  v2_ = v1_;
  v1_ = v;
  nv2_ = nv1_;
  nv1_ = nv;
  w2_ = w1_;
  w1_ = w;
  nw2_ = nw1_;
  nw1_ = nw;
  p1_ = p;
  np1_ = np;
  q1_ = q;
  r1_ = r;
}

void AtmosphericDisturbances::step_cosine_gust(const DisturbanceInputs& in) {
  if (!gust_running_) return;
  CosineGustSettings& g = gust_;
  const double factor = cosine_gust_factor(g.startup_duration_s, g.steady_duration_s, g.end_duration_s, gust_elapsed_s_);
  // JSBSim normalises the direction in place, and freezes it into NED on the first step.
  const double n = g.direction.norm();
  if (n != 0.0) g.direction /= n;
  if (gust_frozen_ned_.norm() == 0.0) {
    switch (g.frame) {
      case GustFrame::Body:
        gust_frozen_ned_ = in.R_body_from_ned.transpose() * g.direction;
        break;
      case GustFrame::Wind:
        gust_frozen_ned_ = in.R_body_from_ned.transpose() * (in.R_body_from_wind * g.direction);
        break;
      case GustFrame::Local:
        gust_frozen_ned_ = g.direction;
        break;
      case GustFrame::None:
        break;
    }
  }
  cosine_gust_ned_fps_ = factor * gust_frozen_ned_ * g.magnitude_fps;
  gust_elapsed_s_ += in.dt_s;
  if (gust_elapsed_s_ > g.startup_duration_s + g.steady_duration_s + g.end_duration_s) {
    gust_running_ = false;
    gust_elapsed_s_ = 0.0;
    gust_frozen_ned_.setZero();
    cosine_gust_ned_fps_.setZero();
  }
}

}  // namespace fdm
