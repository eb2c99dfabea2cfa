// Tests of the wind model: conventions, shear, Dryden turbulence statistics and determinism.
#include "fdm/wind.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;

struct Stats {
  double mean{0.0};
  double sigma{0.0};
};

struct RunStats {
  Stats u, v, w, p, q, r;
};

Stats finish(double sum, double sum2, double n) {
  const double mean = sum / n;
  return Stats{mean, std::sqrt(sum2 / n - mean * mean)};
}

RunStats run(fdm::WindModel& wind, int steps, double dt_s, double h_m, double v_m_s) {
  double s[6] = {0, 0, 0, 0, 0, 0};
  double s2[6] = {0, 0, 0, 0, 0, 0};
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  for (int k = 0; k < steps; ++k) {
    wind.step(dt_s, h_m, v_m_s, identity);
    const Eigen::Vector3d& t = wind.turbulence_body_m_s();
    const Eigen::Vector3d& pqr = wind.turbulence_rates_body_rad_s();
    const double x[6] = {t.x(), t.y(), t.z(), pqr.x(), pqr.y(), pqr.z()};
    for (int i = 0; i < 6; ++i) {
      s[i] += x[i];
      s2[i] += x[i] * x[i];
    }
  }
  const double n = steps;
  return RunStats{finish(s[0], s2[0], n), finish(s[1], s2[1], n), finish(s[2], s2[2], n),
                  finish(s[3], s2[3], n), finish(s[4], s2[4], n), finish(s[5], s2[5], n)};
}

}  // namespace

TEST_CASE("Steady wind: meteorological 'from' convention", "[fdm][wind]") {
  fdm::WindModel wind;
  SECTION("from north blows south") {
    wind.set_steady_wind_from(0.0, 10.0);
    const Eigen::Vector3d w = wind.mean_wind_ned_m_s(100.0);
    CHECK(std::abs(w.x() + 10.0) < 1e-12);
    CHECK(std::abs(w.y()) < 1e-12);
  }
  SECTION("from 270 deg (west) blows east") {
    wind.set_steady_wind_from(270.0 * kDeg, 8.0, -1.0);
    const Eigen::Vector3d w = wind.mean_wind_ned_m_s(100.0);
    CHECK(std::abs(w.x()) < 1e-12);
    CHECK(std::abs(w.y() - 8.0) < 1e-12);
    CHECK(w.z() == -1.0);
  }
  SECTION("NED vector is stored as given, and step() reports it without turbulence") {
    wind.set_steady_wind_ned(Eigen::Vector3d(3.0, -4.0, 0.5));
    wind.step(0.01, 200.0, 40.0, Eigen::Matrix3d::Identity());
    CHECK((wind.wind_ned_m_s() - Eigen::Vector3d(3.0, -4.0, 0.5)).norm() < 1e-12);
    CHECK(wind.turbulence_body_m_s().norm() == 0.0);
  }
  SECTION("bad values are rejected naming the argument") {
    REQUIRE_THROWS_WITH(wind.set_steady_wind_from(0.0, -1.0), Catch::Contains("speed_m_s = -1"));
    REQUIRE_THROWS_WITH(wind.set_steady_wind_ned(Eigen::Vector3d(NAN, 0.0, 0.0)),
                        Catch::Contains("north_m_s"));
  }
}

TEST_CASE("Linear shear: +0.02 (m/s)/m and +0.1 deg/m from 10 m/s from 270 deg at 100 m",
          "[fdm][wind]") {
  fdm::WindModel wind;
  wind.set_steady_wind_from(270.0 * kDeg, 10.0);
  wind.set_linear_shear(100.0, 0.02, 0.1 * kDeg);
  CHECK(wind.shear_model() == fdm::WindShearModel::Linear);
  // at 100 m: the reference wind
  CHECK((wind.mean_wind_ned_m_s(100.0) - Eigen::Vector3d(0.0, 10.0, 0.0)).norm() < 1e-12);
  // at 600 m: speed 20 m/s, from 320 deg
  const Eigen::Vector3d w600 = wind.mean_wind_ned_m_s(600.0);
  CHECK(std::abs(w600.head<2>().norm() - 20.0) < 1e-12);
  const double from600 = std::atan2(-w600.y(), -w600.x()) / kDeg + 360.0;
  CHECK(std::abs(from600 - 320.0) < 1e-9);
  // far below: the speed is clipped at 0
  CHECK(wind.mean_wind_ned_m_s(-500.0).norm() < 1e-12);
  wind.clear_shear();
  CHECK((wind.mean_wind_ned_m_s(600.0) - Eigen::Vector3d(0.0, 10.0, 0.0)).norm() < 1e-12);
}

TEST_CASE("Power-law shear 1/7 from 10 m: 10 m/s at 10 m gives 13.895 m/s at 100 m",
          "[fdm][wind]") {
  fdm::WindModel wind;
  wind.set_steady_wind_from(90.0 * kDeg, 10.0);
  wind.set_power_law_shear(10.0, 1.0 / 7.0);
  const Eigen::Vector3d w100 = wind.mean_wind_ned_m_s(100.0);
  CHECK(std::abs(w100.norm() - 13.8950) < 1e-4);
  CHECK(w100.y() < 0.0);  // from the east: blows west
  CHECK(std::abs(wind.mean_wind_ned_m_s(10.0).norm() - 10.0) < 1e-12);
  CHECK(wind.mean_wind_ned_m_s(0.0).norm() == 0.0);
  REQUIRE_THROWS_WITH(wind.set_power_law_shear(0.0, 0.2),
                      Catch::Contains("reference_altitude_agl_m"));
  REQUIRE_THROWS_WITH(wind.set_power_law_shear(10.0, 2.0), Catch::Contains("exponent = 2"));
}

TEST_CASE("Dryden parameters per MIL-F-8785C", "[fdm][wind]") {
  const double w20 = fdm::wind_speed_20ft_m_s(fdm::TurbulenceSeverity::Moderate);
  CHECK(std::abs(w20 - 30.0 * kKt) < 1e-12);
  SECTION("low altitude, 500 ft") {
    const fdm::DrydenParameters d = fdm::dryden_parameters(500.0 * kFt, w20);
    const double k = 0.177 + 0.000823 * 500.0;
    CHECK(std::abs(d.sigma_w_m_s - 0.1 * w20) < 1e-12);
    CHECK(std::abs(d.sigma_u_m_s - 0.1 * w20 / std::pow(k, 0.4)) < 1e-12);
    CHECK(d.sigma_v_m_s == d.sigma_u_m_s);
    CHECK(std::abs(d.length_w_m - 500.0 * kFt) < 1e-9);
    CHECK(std::abs(d.length_u_m - 500.0 / std::pow(k, 1.2) * kFt) < 1e-9);
    // numbers: L_u = 944.66 ft = 287.93 m, sigma_u = 1.9079 m/s (W20 = 30 kt)
    CHECK(std::abs(d.length_u_m - 287.93) < 0.01);
    CHECK(std::abs(d.sigma_u_m_s - 1.9079) < 1e-4);
  }
  SECTION("medium altitude, 10,000 ft moderate: L = 1750 ft, sigma from the 1e-3 curve") {
    const fdm::DrydenParameters d = fdm::dryden_parameters(10000.0 * kFt, w20);
    CHECK(std::abs(d.length_u_m - 1750.0 * kFt) < 1e-9);
    CHECK(d.length_w_m == d.length_u_m);
    // 1e-3 curve: 10.1 ft/s at 7500 ft, 8.0 ft/s at 15000 ft -> 9.4 ft/s at 10000 ft
    CHECK(std::abs(d.sigma_u_m_s / kFt - 9.4) < 1e-9);
    CHECK(d.sigma_w_m_s == d.sigma_u_m_s);
  }
  SECTION("transition is continuous at 1000 ft and 2000 ft (1e-6 relative)") {
    const fdm::DrydenParameters a = fdm::dryden_parameters(1000.0 * kFt - 1e-7, w20);
    const fdm::DrydenParameters b = fdm::dryden_parameters(1000.0 * kFt + 1e-7, w20);
    CHECK(std::abs(a.sigma_u_m_s / b.sigma_u_m_s - 1.0) < 1e-6);
    CHECK(std::abs(a.length_w_m / b.length_w_m - 1.0) < 1e-6);
    const fdm::DrydenParameters c = fdm::dryden_parameters(2000.0 * kFt - 1e-7, w20);
    const fdm::DrydenParameters e = fdm::dryden_parameters(2000.0 * kFt + 1e-7, w20);
    CHECK(std::abs(c.sigma_w_m_s / e.sigma_w_m_s - 1.0) < 1e-6);
    CHECK(std::abs(c.length_u_m / e.length_u_m - 1.0) < 1e-6);
  }
  SECTION("no turbulence for W20 = 0") {
    CHECK(fdm::dryden_parameters(300.0, 0.0).sigma_u_m_s == 0.0);
  }
}

TEST_CASE("Dryden statistics over 20,000 s: sigma within 10 %, mean within 0.1 sigma",
          "[fdm][wind]") {
  struct Case {
    const char* name;
    double h_m;
    double v_m_s;
    fdm::TurbulenceSeverity sev;
  };
  const Case cases[] = {
      {"low altitude 100 m, moderate", 100.0, 40.0, fdm::TurbulenceSeverity::Moderate},
      {"medium altitude 3000 m, severe", 3000.0, 80.0, fdm::TurbulenceSeverity::Severe}};
  for (const Case& c : cases) {
    INFO(c.name);
    fdm::WindModel wind{12345};
    wind.set_turbulence(fdm::TurbulenceOptions{.severity = c.sev, .wingspan_m = 12.0});
    const double dt = 0.02;
    const RunStats s = run(wind, 1000000, dt, c.h_m, c.v_m_s);
    const fdm::DrydenParameters d = wind.turbulence_parameters();
    const double sigma_p = fdm::dryden_roll_rate_sigma_rad_s(d.sigma_w_m_s, d.length_w_m, 12.0);
    INFO("sigma u " << s.u.sigma << " / " << d.sigma_u_m_s << ", v " << s.v.sigma << " / "
                    << d.sigma_v_m_s << ", w " << s.w.sigma << " / " << d.sigma_w_m_s << ", p "
                    << s.p.sigma << " / " << sigma_p);
    CHECK(std::abs(s.u.sigma / d.sigma_u_m_s - 1.0) < 0.10);
    CHECK(std::abs(s.v.sigma / d.sigma_v_m_s - 1.0) < 0.10);
    CHECK(std::abs(s.w.sigma / d.sigma_w_m_s - 1.0) < 0.10);
    CHECK(std::abs(s.p.sigma / sigma_p - 1.0) < 0.10);
    CHECK(std::abs(s.u.mean) < 0.1 * d.sigma_u_m_s);
    CHECK(std::abs(s.v.mean) < 0.1 * d.sigma_v_m_s);
    CHECK(std::abs(s.w.mean) < 0.1 * d.sigma_w_m_s);
    CHECK(std::abs(s.p.mean) < 0.1 * sigma_p);
    // q and r: zero mean, non-zero and bounded by the gust-gradient scale
    CHECK(s.q.sigma > 0.0);
    CHECK(s.r.sigma > 0.0);
    CHECK(std::abs(s.q.mean) < 0.1 * s.q.sigma);
    CHECK(std::abs(s.r.mean) < 0.1 * s.r.sigma);
    CHECK(s.q.sigma < std::numbers::pi / (4.0 * 12.0) * 2.0 * d.sigma_w_m_s);
  }
}

TEST_CASE("Dryden statistics do not depend on the step size (dt 0.005 s vs 0.1 s, 10 %)",
          "[fdm][wind]") {
  fdm::WindModel fine{7};
  fdm::WindModel coarse{7};
  const fdm::TurbulenceOptions opt{.severity = fdm::TurbulenceSeverity::Light};
  fine.set_turbulence(opt);
  coarse.set_turbulence(opt);
  const RunStats a = run(fine, 2000000, 0.005, 50.0, 30.0);
  const RunStats b = run(coarse, 100000, 0.1, 50.0, 30.0);
  const double sigma_w = fine.turbulence_parameters().sigma_w_m_s;
  CHECK(std::abs(a.w.sigma / sigma_w - 1.0) < 0.10);
  CHECK(std::abs(b.w.sigma / sigma_w - 1.0) < 0.10);
}

TEST_CASE("Turbulence is deterministic per seed and differs between seeds", "[fdm][wind]") {
  auto record = [](std::uint64_t seed) {
    fdm::WindModel wind{seed};
    wind.set_steady_wind_from(45.0 * kDeg, 5.0);
    wind.set_turbulence(fdm::TurbulenceOptions{.wind_speed_20ft_m_s = 12.0, .wingspan_m = 8.0});
    Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<double> out;
    for (int k = 0; k < 500; ++k) {
      wind.step(0.01, 150.0 + k * 0.1, 35.0, r);
      for (int i = 0; i < 3; ++i) {
        out.push_back(wind.wind_ned_m_s()[i]);
        out.push_back(wind.turbulence_rates_body_rad_s()[i]);
      }
    }
    return out;
  };
  const std::vector<double> a = record(99);
  const std::vector<double> b = record(99);
  const std::vector<double> c = record(100);
  CHECK(a == b);  // bit-identical
  REQUIRE(a.size() == c.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += (a[i] != c[i]) ? 1 : 0;
  CHECK(differing > static_cast<int>(a.size()) * 9 / 10);

  // reset(seed) replays the sequence of a fresh instance
  fdm::WindModel wind{5};
  wind.set_turbulence(fdm::TurbulenceOptions{.severity = fdm::TurbulenceSeverity::Light});
  for (int k = 0; k < 10; ++k) wind.step(0.01, 200.0, 30.0, Eigen::Matrix3d::Identity());
  wind.reset(5);
  fdm::WindModel fresh{5};
  fresh.set_turbulence(fdm::TurbulenceOptions{.severity = fdm::TurbulenceSeverity::Light});
  wind.step(0.01, 200.0, 30.0, Eigen::Matrix3d::Identity());
  fresh.step(0.01, 200.0, 30.0, Eigen::Matrix3d::Identity());
  CHECK(wind.turbulence_body_m_s() == fresh.turbulence_body_m_s());

  // A copy continues the same sequence
  fdm::WindModel copy = wind;
  wind.step(0.01, 200.0, 30.0, Eigen::Matrix3d::Identity());
  copy.step(0.01, 200.0, 30.0, Eigen::Matrix3d::Identity());
  CHECK(wind.turbulence_rates_body_rad_s() == copy.turbulence_rates_body_rad_s());
  CHECK(wind.turbulence_body_m_s() == copy.turbulence_body_m_s());
}

TEST_CASE("Total wind = mean wind + R_ned_from_body * body turbulence", "[fdm][wind]") {
  fdm::WindModel wind{3};
  wind.set_steady_wind_from(180.0 * kDeg, 6.0);
  wind.set_turbulence(fdm::TurbulenceOptions{.severity = fdm::TurbulenceSeverity::Severe});
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  wind.step(0.01, 300.0, 50.0, r);
  wind.step(0.01, 300.0, 50.0, r);
  const Eigen::Vector3d expected = wind.mean_wind_ned_m_s(300.0) + r * wind.turbulence_body_m_s();
  CHECK((wind.wind_ned_m_s() - expected).norm() < 1e-12);
  CHECK(wind.turbulence_body_m_s().norm() > 0.0);
  // Non-finite inputs leave the state untouched
  const Eigen::Vector3d before = wind.wind_ned_m_s();
  wind.step(0.01, NAN, 50.0, r);
  CHECK(wind.wind_ned_m_s() == before);
  // Turning turbulence off zeroes it
  wind.set_turbulence(fdm::TurbulenceOptions{});
  wind.step(0.01, 300.0, 50.0, r);
  CHECK(wind.turbulence_body_m_s().norm() == 0.0);
  CHECK((wind.wind_ned_m_s() - Eigen::Vector3d(6.0, 0.0, 0.0)).norm() < 1e-12);
}

TEST_CASE("Invalid turbulence options are rejected naming the slot", "[fdm][wind]") {
  fdm::WindModel wind;
  REQUIRE_THROWS_WITH(wind.set_turbulence(fdm::TurbulenceOptions{.wingspan_m = 0.0}),
                      Catch::Contains("wingspan_m = 0"));
  REQUIRE_THROWS_WITH(wind.set_turbulence(fdm::TurbulenceOptions{.wind_speed_20ft_m_s = INFINITY}),
                      Catch::Contains("wind_speed_20ft_m_s"));
  CHECK(fdm::to_string(fdm::TurbulenceSeverity::Moderate) == "Moderate");
  CHECK(fdm::to_string(fdm::WindShearModel::PowerLaw) == "PowerLaw");
}

TEST_CASE("Without shear step() uses the steady wind the setters made: the same bits as "
          "mean_wind_ned_m_s() + R * 0 (signed zeros of calm air included)",
          "[fdm][wind][bits]") {
  auto bits = [](double x) {
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  auto same = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return bits(a.x()) == bits(b.x()) && bits(a.y()) == bits(b.y()) && bits(a.z()) == bits(b.z());
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // Attitudes whose rows are all negative (R * 0 = -0 there), mixed, and the identity.
  Eigen::Matrix3d negative;
  negative << -0.6, -0.48, -0.64, -0.8, -0.36, -0.48, -0.0, -0.8, -0.6;
  const Eigen::Matrix3d mixed =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Matrix3d attitudes[] = {Eigen::Matrix3d::Identity(), negative, mixed};
  fdm::WindModel wind;
  int checked = 0;
  auto check_all = [&](double h) {
    for (const Eigen::Matrix3d& r : attitudes) {
      wind.step(0.01, h, 40.0, r);
      const Eigen::Vector3d expected = wind.mean_wind_ned_m_s(h) + r * zero;
      CHECK(same(wind.wind_ned_m_s(), expected));
      ++checked;
    }
  };
  check_all(100.0);  // calm: (-0, -0, 0) plus R * 0
  CHECK(std::signbit(wind.mean_wind_ned_m_s(100.0).x()));
  wind.set_steady_wind_from(250.0 * kDeg, 7.5, -0.5);
  check_all(100.0);
  CHECK(std::abs(wind.wind_ned_m_s().x() - 7.5 * std::cos(70.0 * kDeg)) < 1e-12);
  wind.set_steady_wind_ned(Eigen::Vector3d(-3.0, 4.0, 0.25));
  check_all(50.0);
  CHECK(std::abs(wind.wind_ned_m_s().y() - 4.0) < 1e-12);
  // A shear in between, then cleared: back to the steady wind.
  wind.set_power_law_shear(10.0, 1.0 / 7.0);
  check_all(300.0);
  CHECK(std::abs(std::hypot(wind.wind_ned_m_s().x(), wind.wind_ned_m_s().y()) -
                 5.0 * std::pow(30.0, 1.0 / 7.0)) < 1e-9);
  wind.clear_shear();
  check_all(300.0);
  wind.set_steady_wind_from(0.0, 0.0);
  check_all(10.0);
  // A copy carries the steady wind with it.
  fdm::WindModel copy = wind;
  wind.set_steady_wind_from(90.0 * kDeg, 3.0);
  copy.step(0.01, 10.0, 40.0, mixed);
  CHECK(same(copy.wind_ned_m_s(), copy.mean_wind_ned_m_s(10.0) + mixed * zero));
  CHECK(checked == 18);
}
