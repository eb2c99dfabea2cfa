// The faster atmosphere (per-layer constants, upward layer search, the subsonic impact pressure
// inline) against the formulas it replaced, kept here as the reference: the same bits for the
// same arguments, over a sweep of altitudes in every layer, with and without a temperature
// offset and a sea-level pressure override.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "fdm/atmosphere.hpp"

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The former implementation, arithmetic unchanged.
namespace ref {

constexpr double kR = fdm::kAirGasConstant_j_kg_k;
constexpr double kG0 = fdm::kStandardGravity_m_s2;
constexpr double kGamma = fdm::kAirHeatCapacityRatio;
constexpr int kLayerCount = 8;
constexpr std::array<double, kLayerCount> kBaseAltitude_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                             47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, kLayerCount> kLapseRate_k_m = {-0.0065, 0.0,     0.001,  0.0028,
                                                            0.0,     -0.0028, -0.002, 0.0};
struct LayerTable {
  std::array<double, kLayerCount> temperature_k{};
  std::array<double, kLayerCount> pressure_pa{};
  std::array<double, kLayerCount> pressure_exponent{};
};

double layer_pressure(double base_p, double base_t, double lapse, double exponent, double dh) {
  if (lapse == 0.0) return base_p * std::exp(-kG0 * dh / (kR * base_t));
  return base_p * std::pow(base_t / (base_t + lapse * dh), exponent);
}

LayerTable make_table() {
  LayerTable t;
  t.temperature_k[0] = fdm::kStdSeaLevelTemperature_k;
  t.pressure_pa[0] = fdm::kStdSeaLevelPressure_pa;
  for (int i = 0; i < kLayerCount; ++i) {
    t.pressure_exponent[i] = kLapseRate_k_m[i] == 0.0 ? 0.0 : kG0 / (kR * kLapseRate_k_m[i]);
    if (i > 0) {
      const double dh = kBaseAltitude_m[i] - kBaseAltitude_m[i - 1];
      t.temperature_k[i] = t.temperature_k[i - 1] + kLapseRate_k_m[i - 1] * dh;
      t.pressure_pa[i] = layer_pressure(t.pressure_pa[i - 1], t.temperature_k[i - 1],
                                        kLapseRate_k_m[i - 1], t.pressure_exponent[i - 1], dh);
    }
  }
  return t;
}

const LayerTable& table() {
  static const LayerTable t = make_table();
  return t;
}

double geopotential(double h) {
  return fdm::kUs1976EarthRadius_m * h / (fdm::kUs1976EarthRadius_m + h);
}

int layer_of(double geopotential_m) {
  int i = kLayerCount - 1;
  while (i > 0 && !(geopotential_m >= kBaseAltitude_m[i])) --i;
  return i;
}

void standard_tp(double h, double* temperature_k, double* pressure_pa) {
  const LayerTable& t = table();
  const int i = layer_of(h);
  const double dh = h - kBaseAltitude_m[i];
  *temperature_k = t.temperature_k[i] + kLapseRate_k_m[i] * dh;
  *pressure_pa = layer_pressure(t.pressure_pa[i], t.temperature_k[i], kLapseRate_k_m[i],
                                t.pressure_exponent[i], dh);
}

double clamp_geometric(double h) {
  if (h < fdm::kAtmosphereMinAltitude_m) return fdm::kAtmosphereMinAltitude_m;
  if (h > fdm::kAtmosphereMaxAltitude_m) return fdm::kAtmosphereMaxAltitude_m;
  return h;
}

double clamp_geopotential(double h) {
  const double lo = geopotential(fdm::kAtmosphereMinAltitude_m);
  const double hi = geopotential(fdm::kAtmosphereMaxAltitude_m);
  if (h < lo) return lo;
  if (h > hi) return hi;
  return h;
}

fdm::AtmosphereState at_geometric(double geometric_alt_m, double dt_k, double p_sl_pa) {
  const double h = geopotential(clamp_geometric(geometric_alt_m));
  double t_std = 0.0;
  double p_std = 0.0;
  standard_tp(h, &t_std, &p_std);
  fdm::AtmosphereState s;
  s.temperature_k = t_std + dt_k;
  s.pressure_pa = p_std * (p_sl_pa / fdm::kStdSeaLevelPressure_pa);
  s.density_kg_m3 = s.pressure_pa / (kR * s.temperature_k);
  s.speed_of_sound_m_s = std::sqrt(kGamma * kR * s.temperature_k);
  s.dynamic_viscosity_pa_s = fdm::kSutherlandBeta_kg_m_s_k05 * s.temperature_k *
                             std::sqrt(s.temperature_k) /
                             (s.temperature_k + fdm::kSutherlandTemperature_k);
  s.kinematic_viscosity_m2_s = s.dynamic_viscosity_pa_s / s.density_kg_m3;
  return s;
}

double impact_pressure(double mach, double static_pressure_pa) {
  const double m = mach > 0.0 ? mach : (std::isnan(mach) ? mach : 0.0);
  const double m2 = m * m;
  constexpr double kExp = kGamma / (kGamma - 1.0);
  if (m < 1.0) {
    const double x = 1.0 + 0.5 * (kGamma - 1.0) * m2;
    return static_pressure_pa * (x * x * x * std::sqrt(x) - 1.0);
  }
  const double a =
      (kGamma + 1.0) * (kGamma + 1.0) * m2 / (4.0 * kGamma * m2 - 2.0 * (kGamma - 1.0));
  const double b = (1.0 - kGamma + 2.0 * kGamma * m2) / (kGamma + 1.0);
  return static_pressure_pa * (std::pow(a, kExp) * b - 1.0);
}

}  // namespace ref

// Counts the fields of the two states whose bits differ.
int differing_fields(const fdm::AtmosphereState& a, const fdm::AtmosphereState& b) {
  return !same_bits(a.temperature_k, b.temperature_k) + !same_bits(a.pressure_pa, b.pressure_pa) +
         !same_bits(a.density_kg_m3, b.density_kg_m3) +
         !same_bits(a.speed_of_sound_m_s, b.speed_of_sound_m_s) +
         !same_bits(a.dynamic_viscosity_pa_s, b.dynamic_viscosity_pa_s) +
         !same_bits(a.kinematic_viscosity_m2_s, b.kinematic_viscosity_m2_s);
}

}  // namespace

TEST_CASE("atmosphere_at_geometric: the same bits as the former formulas, -5..100 km every 1.37 m "
          "(0 differing fields of 6)",
          "[fdm][atmosphere][bits]") {
  const double offsets_k[] = {0.0, 15.0, -27.5, 0.1};
  const double pressures_pa[] = {fdm::kStdSeaLevelPressure_pa, 98000.0};
  long compared = 0;
  long differing = 0;
  for (double dt : offsets_k) {
    for (double psl : pressures_pa) {
      for (double h = -5000.0; h <= 100000.0; h += 1.37) {
        differing += differing_fields(fdm::atmosphere_at_geometric(h, dt, psl),
                                      ref::at_geometric(h, dt, psl));
        ++compared;
      }
    }
  }
  INFO(compared << " altitudes compared");
  CHECK(compared > 600000);
  CHECK(differing == 0);
}

TEST_CASE("atmosphere_at_geometric: the same bits at the layer bases (+-4 ulp), the clamps and "
          "NaN",
          "[fdm][atmosphere][bits]") {
  long differing = 0;
  long compared = 0;
  for (double base : ref::kBaseAltitude_m) {
    // The geometric altitude of the base, and its neighbours a few ulp either way.
    double h = fdm::geometric_from_geopotential_m(base);
    for (int k = 0; k < 4; ++k) h = std::nextafter(h, -1e9);
    for (int k = 0; k < 9; ++k) {
      for (double dt : {0.0, 10.0}) {
        differing += differing_fields(fdm::atmosphere_at_geometric(h, dt),
                                      ref::at_geometric(h, dt, fdm::kStdSeaLevelPressure_pa));
        ++compared;
      }
      h = std::nextafter(h, 1e9);
    }
  }
  const double special[] = {-1e9, -5000.0, -4999.999, 86000.0, 999999.0, 1e6, 2e6, 1e300,
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), 0.0, -0.0};
  for (double h : special) {
    differing += differing_fields(fdm::atmosphere_at_geometric(h),
                                  ref::at_geometric(h, 0.0, fdm::kStdSeaLevelPressure_pa));
    ++compared;
  }
  CHECK(compared == 8 * 9 * 2 + 12);
  CHECK(differing == 0);
  const fdm::AtmosphereState nan_state =
      fdm::atmosphere_at_geometric(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isnan(nan_state.temperature_k));
  CHECK(std::isnan(nan_state.pressure_pa));
}

TEST_CASE("standard_temperature_k / standard_pressure_pa: the same bits as the former formulas "
          "(geopotential -5.1..101 km')",
          "[fdm][atmosphere][bits]") {
  long differing = 0;
  for (double h = -5100.0; h <= 101000.0; h += 3.3) {
    double t = 0.0;
    double p = 0.0;
    ref::standard_tp(ref::clamp_geopotential(h), &t, &p);
    differing += !same_bits(fdm::standard_temperature_k(h), t);
    differing += !same_bits(fdm::standard_pressure_pa(h), p);
  }
  CHECK(differing == 0);
}

TEST_CASE("impact_pressure_from_mach_pa (inline subsonic branch): the same bits, Mach -1..5",
          "[fdm][atmosphere][bits]") {
  long differing = 0;
  for (double m = -1.0; m <= 5.0; m += 0.000731) {
    for (double p : {101325.0, 54019.2, 1200.0}) {
      differing += !same_bits(fdm::impact_pressure_from_mach_pa(m, p), ref::impact_pressure(m, p));
    }
  }
  differing += !same_bits(fdm::impact_pressure_from_mach_pa(1.0, 101325.0),
                          ref::impact_pressure(1.0, 101325.0));
  differing += !same_bits(fdm::impact_pressure_from_mach_pa(std::nextafter(1.0, 0.0), 101325.0),
                          ref::impact_pressure(std::nextafter(1.0, 0.0), 101325.0));
  CHECK(differing == 0);
  CHECK(std::isnan(fdm::impact_pressure_from_mach_pa(std::nan(""), 101325.0)));
  // Mach 1 at sea level: qc = p ((gamma + 1)/2)^(gamma/(gamma-1)) - p = 0.8929 p.
  CHECK(std::abs(fdm::impact_pressure_from_mach_pa(1.0, 101325.0) / 101325.0 - 0.89293) < 1e-5);
}
