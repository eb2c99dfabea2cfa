// Tests of JSBSim's gusts and turbulence (fdm/disturbances.hpp): the one-minus-cosine gust's
// shape, frames and life cycle; the Milspec and Tustin Dryden turbulence's intensities and
// correlation against MIL-F-8785C, their scaling with height and severity; Culp's sine;
// determinism with the seed.
#include "fdm/disturbances.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1.0 / 120.0;

fdm::DisturbanceInputs cruise(double v_fps, double h_ft, double span_ft = 36.0) {
  fdm::DisturbanceInputs in;
  in.dt_s = kDt;
  in.true_airspeed_fps = v_fps;
  in.altitude_asl_ft = h_ft;
  in.altitude_agl_ft = h_ft;
  in.wingspan_ft = span_ft;
  return in;
}

// Sample statistics of a series.
struct Sample {
  std::vector<double> x;
  double mean() const {
    double s = 0.0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
  }
  double sigma() const {
    const double m = mean();
    double s = 0.0;
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size()));
  }
  // Autocorrelation at a lag of `lag` samples.
  double correlation(std::size_t lag) const {
    const double m = mean();
    double c = 0.0, v = 0.0;
    for (std::size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - m) * (x[i + lag] - m);
    for (double s : x) v += (s - m) * (s - m);
    return c / v * static_cast<double>(x.size()) / static_cast<double>(x.size() - lag);
  }
};

struct TurbulenceRun {
  Sample u, v, w, p;  // wind-axis components (psiw 0: north, east, down) and the roll rate
};

TurbulenceRun fly_turbulence(fdm::JsbsimTurbulenceType type, double v_fps, double h_ft, double w20_fps, int severity,
                             int steps, std::uint64_t seed = 11) {
  fdm::AtmosphericDisturbances d{seed};
  d.turbulence().type = type;
  d.turbulence().w20_fps = w20_fps;
  d.turbulence().severity = severity;
  fdm::DisturbanceInputs in = cruise(v_fps, h_ft);
  // start from the stationary state: let the filters settle for 10 of their longest time constants
  const fdm::MilspecParameters p = fdm::milspec_parameters(h_ft, w20_fps, severity);
  const int settle = static_cast<int>(10.0 * p.length_u_ft / v_fps / kDt);
  for (int k = 0; k < settle; ++k, in.time_s += kDt) d.step(in);
  TurbulenceRun run;
  for (int k = 0; k < steps; ++k, in.time_s += kDt) {
    d.step(in);
    run.u.x.push_back(d.turbulence_ned_fps().x());
    run.v.x.push_back(d.turbulence_ned_fps().y());
    run.w.x.push_back(d.turbulence_ned_fps().z());
    run.p.x.push_back(d.turbulence_rates_body_rad_s().x());
  }
  return run;
}

}  // namespace

TEST_CASE("cosine gust profile: (1 - cos) build-up and fade-out around a steady part", "[fdm][gust]") {
  const double t1 = 2.0, t2 = 3.0, t3 = 1.5;
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 0.0) == 0.0);
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 0.5) == Approx(0.5 * (1.0 - std::cos(kPi * 0.25))).epsilon(1e-15));
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 1.0) == Approx(0.5).epsilon(1e-15));
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 2.0) == Approx(1.0).epsilon(1e-15));
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 3.7) == 1.0);
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 5.0) == 1.0);
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 5.75) == Approx(0.5).epsilon(1e-14));
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 6.5) == Approx(0.0).margin(1e-15));
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, 6.6) == 0.0);
  CHECK(fdm::cosine_gust_factor(t1, t2, t3, -0.1) == 0.0);
  // the fade-out mirrors a build-up of the same length
  for (double x : {0.1, 0.4, 0.9, 1.3}) {
    CHECK(fdm::cosine_gust_factor(1.5, t2, t3, 1.5 + t2 + x) == Approx(fdm::cosine_gust_factor(1.5, t2, t3, 1.5 - x)).epsilon(1e-12));
  }
  // monotonic build-up
  double last = -1.0;
  for (double t = 0.0; t <= t1; t += 0.01) {
    const double f = fdm::cosine_gust_factor(t1, t2, t3, t);
    CHECK(f >= last);
    last = f;
  }
  // a zero build-up time steps straight to full strength (JSBSim would give NaN)
  CHECK(fdm::cosine_gust_factor(0.0, 1.0, 1.0, 0.0) == 1.0);
  CHECK(std::isfinite(fdm::cosine_gust_factor(0.0, 0.0, 0.0, 0.0)));
}

TEST_CASE("cosine gust: stepped as JSBSim does, zero on the first step, then M f(k dt); ends and can restart",
          "[fdm][gust]") {
  fdm::AtmosphericDisturbances d;
  CHECK_FALSE(d.active());
  fdm::CosineGustSettings& g = d.cosine_gust();
  g.startup_duration_s = 0.5;
  g.steady_duration_s = 0.25;
  g.end_duration_s = 0.5;
  g.magnitude_fps = 20.0;
  g.frame = fdm::GustFrame::Local;
  g.direction = Eigen::Vector3d(0.0, 0.0, -4.0);  // normalised when used: up
  d.start_cosine_gust(true);
  REQUIRE(d.active());
  const fdm::DisturbanceInputs in = cruise(150.0, 3000.0);
  const int total_steps = static_cast<int>(std::floor(1.25 / kDt)) + 1;
  for (int k = 0; k < total_steps; ++k) {
    d.step(in);
    const double expected = -20.0 * fdm::cosine_gust_factor(0.5, 0.25, 0.5, k * kDt);
    INFO("step " << k);
    CHECK(d.cosine_gust_ned_fps().z() == Approx(expected).margin(1e-12));
    CHECK(d.cosine_gust_ned_fps().x() == 0.0);
    CHECK(d.wind_ned_fps().z() == d.cosine_gust_ned_fps().z());
  }
  CHECK(g.direction.norm() == Approx(1.0));  // normalised in place, as JSBSim's
  // the step after the end: zero and finished
  d.step(in);
  CHECK_FALSE(d.cosine_gust_running());
  CHECK(d.cosine_gust_ned_fps().isZero(0.0));
  CHECK_FALSE(d.active());
  // restarts from zero
  d.start_cosine_gust(true);
  d.step(in);
  d.step(in);
  CHECK(d.cosine_gust_ned_fps().z() == Approx(-20.0 * fdm::cosine_gust_factor(0.5, 0.25, 0.5, kDt)).margin(1e-12));
}

TEST_CASE("cosine gust frames: body and wind directions are frozen into NED on the first step", "[fdm][gust]") {
  fdm::DisturbanceInputs in = cruise(150.0, 3000.0);
  // heading 90 deg (east): body x is east
  Eigen::Matrix3d R_ned_from_body;
  R_ned_from_body << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  in.R_body_from_ned = R_ned_from_body.transpose();
  SECTION("body frame") {
    fdm::AtmosphericDisturbances d;
    d.cosine_gust() = fdm::CosineGustSettings{0.1, 1.0, 0.1, 10.0, fdm::GustFrame::Body, Eigen::Vector3d(1, 0, 0)};
    d.start_cosine_gust(true);
    for (int k = 0; k < 30; ++k) d.step(in);
    CHECK(d.cosine_gust_ned_fps().y() == Approx(10.0));
    CHECK(d.cosine_gust_ned_fps().x() == Approx(0.0).margin(1e-12));
    // turning the aircraft afterwards does not turn the gust
    in.R_body_from_ned = Eigen::Matrix3d::Identity();
    d.step(in);
    CHECK(d.cosine_gust_ned_fps().y() == Approx(10.0));
  }
  SECTION("wind frame: x along the air velocity (alpha 10 deg, beta 5 deg)") {
    const double a = 10.0 * kPi / 180.0, b = 5.0 * kPi / 180.0;
    in.R_body_from_ned = Eigen::Matrix3d::Identity();
    in.R_body_from_wind = fdm::body_from_wind_axes(a, b);
    fdm::AtmosphericDisturbances d;
    d.cosine_gust() = fdm::CosineGustSettings{0.1, 1.0, 0.1, 10.0, fdm::GustFrame::Wind, Eigen::Vector3d(-1, 0, 0)};
    d.start_cosine_gust(true);
    for (int k = 0; k < 30; ++k) d.step(in);
    const Eigen::Vector3d expected = -10.0 * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
    CHECK((d.cosine_gust_ned_fps() - expected).norm() < 1e-12);
  }
  SECTION("no frame, or a zero direction: no gust") {
    for (const auto& [frame, dir] : {std::pair{fdm::GustFrame::None, Eigen::Vector3d(1, 0, 0)},
                                     std::pair{fdm::GustFrame::Local, Eigen::Vector3d(0, 0, 0)}}) {
      fdm::AtmosphericDisturbances d;
      d.cosine_gust() = fdm::CosineGustSettings{0.1, 1.0, 0.1, 10.0, frame, dir};
      d.start_cosine_gust(true);
      for (int k = 0; k < 30; ++k) d.step(in);
      CHECK(d.cosine_gust_ned_fps().isZero(0.0));
    }
  }
  SECTION("stopped while running: the last value stays (as in JSBSim)") {
    fdm::AtmosphericDisturbances d;
    d.cosine_gust() = fdm::CosineGustSettings{1.0, 1.0, 1.0, 10.0, fdm::GustFrame::Local, Eigen::Vector3d(1, 0, 0)};
    d.start_cosine_gust(true);
    for (int k = 0; k < 60; ++k) d.step(in);
    const double held = d.cosine_gust_ned_fps().x();
    CHECK(held > 4.0);
    d.start_cosine_gust(false);
    for (int k = 0; k < 600; ++k) d.step(in);
    CHECK(d.cosine_gust_ned_fps().x() == held);
  }
}

TEST_CASE("Milspec/Tustin scales and intensities follow MIL-F-8785C with height, W20 and severity",
          "[fdm][turbulence]") {
  // low altitude: sigma_w = 0.1 W20, L_w = h, sigma_u and L_u from 0.177 + 0.000823 h
  const fdm::MilspecParameters low = fdm::milspec_parameters(500.0, 50.0, 4);
  const double k = 0.177 + 0.000823 * 500.0;
  CHECK(low.sigma_w_fps == Approx(5.0));
  CHECK(low.length_w_ft == Approx(500.0));
  CHECK(low.sigma_u_fps == Approx(5.0 / std::pow(k, 0.4)));
  CHECK(low.length_u_ft == Approx(500.0 / std::pow(k, 1.2)));
  CHECK(fdm::milspec_parameters(2.0, 50.0, 4).length_w_ft == Approx(10.0));  // clamped at 10 ft
  // low altitude: independent of the severity; high: independent of W20
  CHECK(fdm::milspec_parameters(500.0, 50.0, 6).sigma_u_fps == low.sigma_u_fps);
  const fdm::MilspecParameters high = fdm::milspec_parameters(5000.0, 25.0, 4);
  CHECK(high.length_u_ft == 1750.0);
  CHECK(high.sigma_w_fps == Approx(10.6 + (5000.0 - 3750.0) / (7500.0 - 3750.0) * (10.1 - 10.6)));
  CHECK(fdm::milspec_parameters(5000.0, 75.0, 4).sigma_w_fps == high.sigma_w_fps);
  // severities 3 (light), 4 (moderate), 6 (severe) at 15 000 ft: 4.6, 8.0, 22.1 ft/s
  CHECK(fdm::milspec_parameters(15000.0, 0.0, 3).sigma_u_fps == Approx(4.6));
  CHECK(fdm::milspec_parameters(15000.0, 0.0, 4).sigma_u_fps == Approx(8.0));
  CHECK(fdm::milspec_parameters(15000.0, 0.0, 6).sigma_u_fps == Approx(22.1));
  CHECK(fdm::milspec_parameters(90000.0, 0.0, 7).sigma_u_fps == Approx(7.2));  // held above 80 000 ft
  // 1000..2000 ft: linear between the two
  const fdm::MilspecParameters mid = fdm::milspec_parameters(1500.0, 30.0, 4);
  const double table_1500 = 8.6 + (1500.0 - 500.0) / 1250.0 * (9.6 - 8.6);
  CHECK(mid.sigma_w_fps == Approx(3.0 + 0.5 * (table_1500 - 3.0)));
  CHECK(mid.length_u_ft == Approx(1375.0));
  CHECK(fdm::milspec_high_altitude_sigma_fps(0, 5000.0) == 0.0);
}

TEST_CASE("Milspec turbulence: intensities and correlation times of MIL-STD-1797A's first-order forms",
          "[fdm][turbulence]") {
  // 5000 ft, moderate: L = 1750 ft, V = 250 ft/s: tau_u = 7 s (v and w: tau/2)
  const double V = 250.0, h = 5000.0;
  const fdm::MilspecParameters p = fdm::milspec_parameters(h, 50.0, 4);
  const TurbulenceRun r = fly_turbulence(fdm::JsbsimTurbulenceType::Milspec, V, h, 50.0, 4, 1'200'000);  // 10 000 s
  const double tau = p.length_u_ft / V;
  // stationary variance of x(k) = (1 - T/tau) x + sigma sqrt(2 T/tau) n: sigma^2 / (1 - T / (2 tau))
  const double su = p.sigma_u_fps / std::sqrt(1.0 - kDt / (2.0 * tau));
  const double svw = p.sigma_u_fps / std::sqrt(1.0 - kDt / tau);
  CHECK(r.u.sigma() == Approx(su).epsilon(0.05));
  CHECK(r.v.sigma() == Approx(svw).epsilon(0.05));
  CHECK(r.w.sigma() == Approx(svw).epsilon(0.05));
  CHECK(std::fabs(r.u.mean()) < 0.15 * su);
  // roll rate: sigma_p = 1.9 sigma_w / sqrt(L_w b)
  const double tau_p = std::sqrt(1750.0 * 36.0) / 2.6 / V;
  CHECK(r.p.sigma() == Approx(1.9 * p.sigma_w_fps / std::sqrt(1750.0 * 36.0) / std::sqrt(1.0 - kDt / (2.0 * tau_p)))
                           .epsilon(0.03));
  // correlation after 2 s: exp(-2 / tau) for u, exp(-4 / tau) for v and w
  const std::size_t lag = 240;
  CHECK(r.u.correlation(lag) == Approx(std::pow(1.0 - kDt / tau, 240.0)).margin(0.06));
  CHECK(r.v.correlation(lag) == Approx(std::pow(1.0 - 2.0 * kDt / tau, 240.0)).margin(0.06));
  CHECK(r.w.correlation(lag) == Approx(std::pow(1.0 - 2.0 * kDt / tau, 240.0)).margin(0.06));
  CHECK(r.u.correlation(lag) > r.w.correlation(lag) + 0.1);
}

TEST_CASE("Tustin turbulence: the Dryden forms' intensities, second-order v and w", "[fdm][turbulence]") {
  const double V = 200.0, h = 600.0;  // low altitude: L_u = 997 ft, L_w = 600 ft
  const fdm::MilspecParameters p = fdm::milspec_parameters(h, 40.0, 4);
  const TurbulenceRun r = fly_turbulence(fdm::JsbsimTurbulenceType::Tustin, V, h, 40.0, 4, 1'200'000);
  CHECK(r.u.sigma() == Approx(p.sigma_u_fps).epsilon(0.05));
  CHECK(r.v.sigma() == Approx(p.sigma_u_fps).epsilon(0.05));
  CHECK(r.w.sigma() == Approx(p.sigma_w_fps).epsilon(0.05));
  // the Dryden v and w spectra roll off as 1/omega^2 like u's, but their autocorrelation has a
  // zero crossing near 2.3 L/V (u's first-order form never crosses): at 4 L/V it is negative
  const std::size_t lag_w = static_cast<std::size_t>(4.0 * p.length_w_ft / V / kDt);
  CHECK(r.w.correlation(lag_w) < 0.0);
  CHECK(r.u.correlation(static_cast<std::size_t>(4.0 * p.length_u_ft / V / kDt)) > 0.0);
}

TEST_CASE("turbulence scales with the intensity: the same seed gives the same sequence times sigma",
          "[fdm][turbulence]") {
  // at low altitude sigma is 0.1 W20: doubling W20 doubles every sample
  const TurbulenceRun a = fly_turbulence(fdm::JsbsimTurbulenceType::Milspec, 180.0, 400.0, 20.0, 3, 2000, 5);
  const TurbulenceRun b = fly_turbulence(fdm::JsbsimTurbulenceType::Milspec, 180.0, 400.0, 40.0, 3, 2000, 5);
  for (std::size_t i = 0; i < a.w.x.size(); i += 97) {
    CHECK(b.w.x[i] == Approx(2.0 * a.w.x[i]).epsilon(1e-12));
    CHECK(b.u.x[i] == Approx(2.0 * a.u.x[i]).epsilon(1e-12));
  }
  // above 2000 ft the severity sets it: 15 000 ft light 4.6, severe 22.1 ft/s
  const TurbulenceRun light = fly_turbulence(fdm::JsbsimTurbulenceType::Milspec, 400.0, 15000.0, 0.0, 3, 2000, 5);
  const TurbulenceRun severe = fly_turbulence(fdm::JsbsimTurbulenceType::Milspec, 400.0, 15000.0, 0.0, 6, 2000, 5);
  for (std::size_t i = 0; i < light.w.x.size(); i += 97) {
    CHECK(severe.w.x[i] == Approx(22.1 / 4.6 * light.w.x[i]).epsilon(1e-9));
  }
}

TEST_CASE("turbulence is deterministic with the seed", "[fdm][turbulence]") {
  for (auto type : {fdm::JsbsimTurbulenceType::Milspec, fdm::JsbsimTurbulenceType::Tustin, fdm::JsbsimTurbulenceType::Culp}) {
    const TurbulenceRun a = fly_turbulence(type, 200.0, 3000.0, 30.0, 4, 3000, 99);
    const TurbulenceRun b = fly_turbulence(type, 200.0, 3000.0, 30.0, 4, 3000, 99);
    const TurbulenceRun c = fly_turbulence(type, 200.0, 3000.0, 30.0, 4, 3000, 100);
    CHECK(std::memcmp(a.w.x.data(), b.w.x.data(), a.w.x.size() * sizeof(double)) == 0);
    CHECK(std::memcmp(a.w.x.data(), c.w.x.data(), a.w.x.size() * sizeof(double)) != 0);
    for (double x : a.w.x) REQUIRE(std::isfinite(x));
  }
  // a copy continues the same sequence; reseed() restarts it
  fdm::AtmosphericDisturbances d{3};
  d.turbulence().severity = 4;
  d.turbulence().w20_fps = 30.0;
  const fdm::DisturbanceInputs in = cruise(200.0, 800.0);
  for (int k = 0; k < 50; ++k) d.step(in);
  fdm::AtmosphericDisturbances copy = d;
  d.step(in);
  copy.step(in);
  CHECK(copy.turbulence_ned_fps() == d.turbulence_ned_fps());
}

TEST_CASE("turbulence off: severity 0 or no airspeed gives zero; 'none' and 'standard' keep what is there",
          "[fdm][turbulence]") {
  fdm::AtmosphericDisturbances d;
  d.turbulence().severity = 4;
  d.turbulence().w20_fps = 30.0;
  fdm::DisturbanceInputs in = cruise(200.0, 800.0);
  for (int k = 0; k < 10; ++k) d.step(in);
  REQUIRE_FALSE(d.turbulence_ned_fps().isZero(0.0));
  in.true_airspeed_fps = 0.0;
  d.step(in);
  CHECK(d.turbulence_ned_fps().isZero(0.0));
  CHECK(d.turbulence_rates_body_rad_s().isZero(0.0));
  // written by hand (atmosphere/turb-north-fps) under type none: kept, as JSBSim 2020.3 does
  d.turbulence().type = fdm::JsbsimTurbulenceType::None;
  d.set_turbulence_component_fps(0, 5.0);
  CHECK_FALSE(d.active());
  d.step(in);
  CHECK(d.wind_ned_fps().x() == 5.0);
  // and zeroed by Milspec with severity 0
  d.turbulence().type = fdm::JsbsimTurbulenceType::Milspec;
  d.turbulence().severity = 0;
  CHECK(d.active());
  d.step(in);
  CHECK(d.turbulence_ned_fps().isZero(0.0));
  CHECK_FALSE(d.active());
}

TEST_CASE("Culp turbulence: the vertical sine of turb-rate Hz, inputs clamped as JSBSim clamps them",
          "[fdm][turbulence]") {
  fdm::AtmosphericDisturbances d;
  d.turbulence().type = fdm::JsbsimTurbulenceType::Culp;
  d.turbulence().gain = 2.0;         // clamped to 1
  d.turbulence().rhythmicity = 1.0;  // all sine, no spikes
  d.turbulence().rate_hz = 0.5;
  REQUIRE(d.active());
  fdm::DisturbanceInputs in = cruise(150.0, 1000.0, 30.0);  // 33 spans up: no ground reduction
  for (double t : {0.1, 0.5, 1.3, 2.0}) {
    in.time_s = t;
    d.step(in);
    CHECK(d.turbulence_ned_fps().z() == Approx(40.0 * std::sin(2.0 * kPi * 0.5 * t)).margin(1e-12));
    CHECK(d.turbulence_ned_fps().x() == 0.0);  // sin(3 * 0)
    CHECK(d.turbulence_ned_fps().y() == 1.0);  // cos(3 * 0): JSBSim's constant 1 ft/s east
  }
  CHECK(d.turbulence().gain == 1.0);
  // near the ground (below three wingspans) the vertical part is reduced: h / b / 3
  in.altitude_agl_ft = 30.0;
  in.time_s = 0.5;
  d.step(in);
  CHECK(d.turbulence_ned_fps().z() == Approx(40.0 * std::sin(kPi * 0.5) * 0.3333).margin(1e-12));
}
