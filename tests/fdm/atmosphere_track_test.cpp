// The atmosphere along a flight path (the pressure by a five-term series about a reference kept in
// an AtmosphereTrack) against the closed form (atmosphere_at_geometric without a track, the
// pow/exp form): the pressure within a few ulp over the whole altitude range, the temperature the
// same bits, and the series used for most points of a slow climb.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "fdm/atmosphere.hpp"

namespace {

// Relative difference of a to b in units of 2^-52 (one ulp at the bottom of a binade, half an
// ulp at its top): "ulp" below.
double ulps(double a, double b) { return std::abs(a - b) / std::abs(b) / std::ldexp(1.0, -52); }

// The standard pressure at a geometric altitude in long double, from the layer table in double
// as the library builds it (the same base pressures): the exact value the double formulas
// approximate. The closed form's own error grows with the layer's exponent (0.5 ulp in the
// ratio T_b / T becomes |g0 / (R L)| / 2 ulp in the pressure: up to 17 ulp at 20..32 km).
namespace truth {

constexpr double kR = fdm::kAirGasConstant_j_kg_k;
constexpr double kG0 = fdm::kStandardGravity_m_s2;
constexpr double kBase[8] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
constexpr double kLapse[8] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002, 0.0};

struct Table {
  double t[8]{};
  double p[8]{};
  double e[8]{};
  Table() {
    t[0] = fdm::kStdSeaLevelTemperature_k;
    p[0] = fdm::kStdSeaLevelPressure_pa;
    for (int i = 0; i < 8; ++i) {
      e[i] = kLapse[i] == 0.0 ? 0.0 : kG0 / (kR * kLapse[i]);
      if (i > 0) {
        const double dh = kBase[i] - kBase[i - 1];
        t[i] = t[i - 1] + kLapse[i - 1] * dh;
        p[i] = kLapse[i - 1] == 0.0 ? p[i - 1] * std::exp(-kG0 * dh / (kR * t[i - 1]))
                                    : p[i - 1] * std::pow(t[i - 1] / (t[i - 1] + kLapse[i - 1] * dh), e[i - 1]);
      }
    }
  }
};

long double standard_pressure_at_geometric(double alt_m) {
  static const Table tab;
  const double hg = std::clamp(alt_m, fdm::kAtmosphereMinAltitude_m, fdm::kAtmosphereMaxAltitude_m);
  const double h = fdm::kUs1976EarthRadius_m * hg / (fdm::kUs1976EarthRadius_m + hg);  // as the library
  int i = 0;
  while (i < 7 && h >= kBase[i + 1]) ++i;
  const long double dh = static_cast<long double>(h) - kBase[i];
  const long double tb = tab.t[i];
  if (kLapse[i] == 0.0) {
    return tab.p[i] * std::exp(-static_cast<long double>(kG0) * dh / (static_cast<long double>(kR) * tb));
  }
  return tab.p[i] * std::pow(tb / (tb + static_cast<long double>(kLapse[i]) * dh), static_cast<long double>(tab.e[i]));
}

}  // namespace truth

struct Worst {
  double truth_series = 0;  // standard pressure with the track against the exact value
  double truth_closed = 0;  // the closed form against the exact value
  double beyond = 0;        // |series - closed| beyond the closed form's own error
  double pressure = 0;
  double density = 0;
  double other = 0;  // speed of sound and viscosities
  int temperature_bits = 0;
  int points = 0;
  int new_references = 0;
};

void compare(double alt_m, double dt_k, double p_sl, fdm::AtmosphereTrack& track, Worst& w) {
  const double ref_before = track.reference_m;
  const fdm::AtmosphereState a = fdm::atmosphere_at_geometric(alt_m, dt_k, p_sl, track);
  const fdm::AtmosphereState b = fdm::atmosphere_at_geometric(alt_m, dt_k, p_sl);
  ++w.points;
  if (std::memcmp(&ref_before, &track.reference_m, sizeof ref_before) != 0) ++w.new_references;
  const double closed = ulps(a.pressure_pa, b.pressure_pa);
  w.pressure = std::max(w.pressure, closed);
  {
    // as the library scales the standard pressure (the ratio in double)
    const double exact = static_cast<double>(truth::standard_pressure_at_geometric(alt_m) *
                                             (p_sl / fdm::kStdSeaLevelPressure_pa));
    const double series_error = ulps(a.pressure_pa, exact);
    const double closed_error = ulps(b.pressure_pa, exact);
    w.truth_series = std::max(w.truth_series, series_error);
    w.truth_closed = std::max(w.truth_closed, closed_error);
    w.beyond = std::max(w.beyond, closed - closed_error);
  }
  // the density and the rest follow the pressure (one or two roundings more)
  w.density = std::max(w.density, ulps(a.density_kg_m3, b.density_kg_m3) - closed);
  w.other = std::max({w.other, ulps(a.speed_of_sound_m_s, b.speed_of_sound_m_s),
                      ulps(a.dynamic_viscosity_pa_s, b.dynamic_viscosity_pa_s),
                      ulps(a.kinematic_viscosity_m2_s, b.kinematic_viscosity_m2_s) - closed});
  w.temperature_bits += std::memcmp(&a.temperature_k, &b.temperature_k, sizeof(double)) != 0;
}

}  // namespace

TEST_CASE("atmosphere_at_geometric with a track: the pressure within 1.5 ulp of the exact value "
          "(the closed form's own error: up to 110 ulp), so within the closed form's error + 1.5 "
          "ulp of it, density and viscosity 2 ulp beyond the pressure's difference; climbing and "
          "descending -5 km..1000 km, every layer, non-standard days",
          "[fdm][atmosphere]") {
  for (double dt_k : {0.0, -20.0, 15.0}) {
    for (double p_sl : {fdm::kStdSeaLevelPressure_pa, 98000.0}) {
      Worst w;
      fdm::AtmosphereTrack up;
      for (double h = -5100.0; h <= 120000.0; h += 0.731) compare(h, dt_k, p_sl, up, w);
      for (double h = 120000.0; h <= 1.01e6; h += 97.0) compare(h, dt_k, p_sl, up, w);
      fdm::AtmosphereTrack down;
      for (double h = 100000.0; h >= -5100.0; h -= 3.17) compare(h, dt_k, p_sl, down, w);
      INFO("dT " << dt_k << " K, p_sl " << p_sl << " Pa: " << w.points << " points, "
                 << w.new_references << " new references; pressure against the closed form "
                 << w.pressure << " ulp (standard day: series against exact " << w.truth_series
                 << " ulp, closed form against exact " << w.truth_closed << " ulp, difference beyond the "
                 << "closed form's error " << w.beyond << " ulp), density " << w.density
                 << " ulp beyond, others " << w.other << " ulp");
      CHECK(w.points > 200000);
      CHECK(w.new_references < w.points / 10);  // the series, not the closed form, for most points
      CHECK(w.temperature_bits == 0);
      CHECK(w.truth_series <= 1.5);
      CHECK(w.truth_closed <= 110.0);
      CHECK(w.beyond <= 1.5);
      CHECK(w.density <= 2.0);
      CHECK(w.other <= 2.0);
    }
  }
}

TEST_CASE("atmosphere_at_geometric with a track: random walks and jumps, the layer bases crossed "
          "in steps of a few ulp (pressure within 1.5 ulp of the exact value)",
          "[fdm][atmosphere]") {
  Worst w;
  fdm::AtmosphereTrack track;
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double h = 1000.0;
  for (int k = 0; k < 200000; ++k) {
    h += 2.0 * u(g);
    if (k % 5000 == 0) h = 45000.0 * (1.0 + u(g));  // a jump: a new reference
    compare(h, 0.0, fdm::kStdSeaLevelPressure_pa, track, w);
  }
  // Geometric altitudes whose geopotential altitudes are the layer bases, crossed upwards.
  for (double base : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0}) {
    const double geometric = fdm::geometric_from_geopotential_m(base);
    double x = geometric - 40.0;
    for (int k = 0; k < 4000; ++k) {
      compare(x, 0.0, fdm::kStdSeaLevelPressure_pa, track, w);
      x += 0.02;
    }
    for (int k = 0; k < 64; ++k) {
      compare(x, 0.0, fdm::kStdSeaLevelPressure_pa, track, w);
      x = std::nextafter(x, 1e9);
    }
  }
  INFO(w.points << " points, " << w.new_references << " new references; pressure against exact "
                << w.truth_series << " ulp (closed form " << w.truth_closed << "), against the closed form "
                << w.pressure << " ulp, density " << w.density << " ulp beyond, others " << w.other << " ulp");
  CHECK(w.new_references < w.points / 10);
  CHECK(w.temperature_bits == 0);
  CHECK(w.truth_series <= 1.5);
  CHECK(w.beyond <= 1.5);
  CHECK(w.density <= 2.0);
  CHECK(w.other <= 2.0);
}

TEST_CASE("atmosphere_at_geometric with a track: NaN gives NaN and empties the track; the clamps",
          "[fdm][atmosphere]") {
  fdm::AtmosphereTrack track;
  (void)fdm::atmosphere_at_geometric(1000.0, 0.0, fdm::kStdSeaLevelPressure_pa, track);
  CHECK(track.lo_m < track.hi_m);
  CHECK(track.hi_m - track.lo_m > 40.0);   // 2 x 0.004 R T / g0, about 64 m at 282 K
  CHECK(track.hi_m - track.lo_m < 100.0);
  const fdm::AtmosphereState n =
      fdm::atmosphere_at_geometric(std::nan(""), 0.0, fdm::kStdSeaLevelPressure_pa, track);
  CHECK(std::isnan(n.pressure_pa));
  CHECK(std::isnan(n.temperature_k));
  CHECK_FALSE(track.lo_m < track.hi_m);
  for (double h : {-1e9, -5000.0, 1.0e6, 2.0e6, std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()}) {
    const fdm::AtmosphereState a = fdm::atmosphere_at_geometric(h, 0.0, fdm::kStdSeaLevelPressure_pa, track);
    const fdm::AtmosphereState b = fdm::atmosphere_at_geometric(h, 0.0, fdm::kStdSeaLevelPressure_pa);
    INFO("h " << h);
    CHECK(ulps(a.pressure_pa, b.pressure_pa) <= 110.0);  // 1000 km: the closed form's own error
    CHECK(a.temperature_k == b.temperature_k);
  }
  // Atmosphere::at_geometric with a track is the function with the atmosphere's options.
  const fdm::Atmosphere hot{fdm::AtmosphereOptions{.delta_temperature_k = 10.0, .sea_level_pressure_pa = 100000.0}};
  fdm::AtmosphereTrack t1;
  fdm::AtmosphereTrack t2;
  const fdm::AtmosphereState a = hot.at_geometric(2500.0, t1);
  const fdm::AtmosphereState b = fdm::atmosphere_at_geometric(2500.0, 10.0, 100000.0, t2);
  CHECK(std::memcmp(&a, &b, sizeof a) == 0);
  CHECK(a.temperature_k == hot.at_geometric(2500.0).temperature_k);
}
