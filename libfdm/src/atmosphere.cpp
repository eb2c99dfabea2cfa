// US Standard Atmosphere 1976 (0..86 km) with JSBSim-style temperature offset, and air-data
// conversions. See fdm/atmosphere.hpp for the conventions.
#include "fdm/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fdm {
namespace {

constexpr double kR = kAirGasConstant_j_kg_k;
constexpr double kG0 = kStandardGravity_m_s2;
constexpr double kGamma = kAirHeatCapacityRatio;

constexpr int kLayerCount = 8;

// US1976 base geopotential altitudes [m'] and molecular-scale temperature gradients [K/m'].
// The eighth "layer" is this model's isothermal continuation above 84 852 m'.
constexpr std::array<double, kLayerCount> kBaseAltitude_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                             47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, kLayerCount> kLapseRate_k_m = {-0.0065, 0.0,     0.001,  0.0028,
                                                            0.0,     -0.0028, -0.002, 0.0};

struct LayerTable {
  std::array<double, kLayerCount> temperature_k{};
  std::array<double, kLayerCount> pressure_pa{};  // standard day, p_sl = 101325
  std::array<double, kLayerCount> density_kg_m3{};
  std::array<double, kLayerCount> pressure_exponent{};  // g0 / (R L) for gradient layers
  std::array<double, kLayerCount> r_temperature{};      // R T_b, for the isothermal layers
};

double layer_pressure(double base_p, double base_t, double lapse, double exponent, double dh) {
  if (lapse == 0.0) return base_p * std::exp(-kG0 * dh / (kR * base_t));
  return base_p * std::pow(base_t / (base_t + lapse * dh), exponent);
}

LayerTable make_table() {
  LayerTable t;
  t.temperature_k[0] = kStdSeaLevelTemperature_k;
  t.pressure_pa[0] = kStdSeaLevelPressure_pa;
  for (int i = 0; i < kLayerCount; ++i) {
    t.pressure_exponent[i] = kLapseRate_k_m[i] == 0.0 ? 0.0 : kG0 / (kR * kLapseRate_k_m[i]);
    if (i > 0) {
      const double dh = kBaseAltitude_m[i] - kBaseAltitude_m[i - 1];
      t.temperature_k[i] = t.temperature_k[i - 1] + kLapseRate_k_m[i - 1] * dh;
      t.pressure_pa[i] = layer_pressure(t.pressure_pa[i - 1], t.temperature_k[i - 1],
                                        kLapseRate_k_m[i - 1], t.pressure_exponent[i - 1], dh);
    }
    t.density_kg_m3[i] = t.pressure_pa[i] / (kR * t.temperature_k[i]);
    t.r_temperature[i] = kR * t.temperature_k[i];
  }
  return t;
}

const LayerTable& table() {
  static const LayerTable t = make_table();
  return t;
}

constexpr double geopotential(double h) {
  return kUs1976EarthRadius_m * h / (kUs1976EarthRadius_m + h);
}
constexpr double kMinGeopotential_m = geopotential(kAtmosphereMinAltitude_m);
constexpr double kMaxGeopotential_m = geopotential(kAtmosphereMaxAltitude_m);

double clamp_geopotential(double h) {
  // std::clamp would turn NaN into a bound on some paths; keep NaN as NaN.
  if (h < kMinGeopotential_m) return kMinGeopotential_m;
  if (h > kMaxGeopotential_m) return kMaxGeopotential_m;
  return h;
}

// The layer of a geopotential altitude: the highest whose base is at or below it (0 for NaN).
// Searched upwards from the troposphere, where flight mostly is (one comparison there); the
// bases increase, so this is the same layer as a search downwards from the top.
inline int layer_of(double geopotential_m) {
  int i = 0;
  while (i < kLayerCount - 1 && geopotential_m >= kBaseAltitude_m[i + 1]) ++i;
  return i;
}

// Standard temperature and pressure at a clamped geopotential altitude: layer_pressure() with
// the base temperature plus the gradient times the height in the layer as the temperature (the
// same sum), R T_b from the table (the same product).
inline void standard_tp(double h, double* temperature_k, double* pressure_pa) {
  const LayerTable& t = table();
  const int i = layer_of(h);
  const double dh = h - kBaseAltitude_m[i];
  const double lapse = kLapseRate_k_m[i];
  const double base_t = t.temperature_k[i];
  const double temperature = base_t + lapse * dh;
  *temperature_k = temperature;
  if (lapse == 0.0) {
    *pressure_pa = t.pressure_pa[i] * std::exp(-kG0 * dh / t.r_temperature[i]);
  } else {
    *pressure_pa = t.pressure_pa[i] * std::pow(base_t / temperature, t.pressure_exponent[i]);
  }
}

double clamp_geometric(double h) {
  if (h < kAtmosphereMinAltitude_m) return kAtmosphereMinAltitude_m;
  if (h > kAtmosphereMaxAltitude_m) return kAtmosphereMaxAltitude_m;
  return h;
}

// a0 at standard sea level [m/s].
double sea_level_speed_of_sound_m_s() { return std::sqrt(kGamma * kR * kStdSeaLevelTemperature_k); }

}  // namespace

bool AtmosphereOptions::is_valid(std::string* error) const {
  auto fail = [error](const char* slot, double value, const char* range) {
    if (error != nullptr) {
      std::ostringstream os;
      os << "fdm::AtmosphereOptions: " << slot << " = " << value << " is outside " << range;
      *error = os.str();
    }
    return false;
  };
  if (!std::isfinite(delta_temperature_k) || delta_temperature_k < -150.0 ||
      delta_temperature_k > 150.0) {
    return fail("delta_temperature_k", delta_temperature_k, "[-150, 150] K");
  }
  if (!std::isfinite(sea_level_pressure_pa) || sea_level_pressure_pa < 50000.0 ||
      sea_level_pressure_pa > 150000.0) {
    return fail("sea_level_pressure_pa", sea_level_pressure_pa, "[50000, 150000] Pa");
  }
  if (!std::isfinite(sea_level_graded_delta_temperature_k) || sea_level_graded_delta_temperature_k < -150.0 ||
      sea_level_graded_delta_temperature_k > 150.0) {
    return fail("sea_level_graded_delta_temperature_k", sea_level_graded_delta_temperature_k, "[-150, 150] K");
  }
  return true;
}

namespace {
// Top of JSBSim's graded temperature delta (its temperature table ends at 91 km') [m'].
constexpr double kGradedDeltaTop_m = 91000.0;
}  // namespace

Atmosphere::Atmosphere(const AtmosphereOptions& options) : options_(options) {
  std::string error;
  if (!options_.is_valid(&error)) throw std::invalid_argument(error);
  offset_profile_ = options_.uses_offset_profile();
  if (!offset_profile_) return;
  // The offset day's layers: base temperatures and gradients, then the base pressures upwards
  // from the sea-level pressure (JSBSim's CalculatePressureBreakpoints).
  const LayerTable& t = table();
  const double bias = options_.delta_temperature_k;
  const double grade = options_.sea_level_graded_delta_temperature_k / kGradedDeltaTop_m;  // K/m'
  for (int i = 0; i < kLayerCount; ++i) {
    base_temperature_k_[i] = t.temperature_k[i] + bias + grade * (kGradedDeltaTop_m - kBaseAltitude_m[i]);
    lapse_k_m_[i] = kLapseRate_k_m[i] - grade;
  }
  base_pressure_pa_[0] = options_.sea_level_pressure_pa;
  for (int i = 1; i < kLayerCount; ++i) {
    const double lapse = lapse_k_m_[i - 1];
    const double dh = kBaseAltitude_m[i] - kBaseAltitude_m[i - 1];
    base_pressure_pa_[i] = layer_pressure(base_pressure_pa_[i - 1], base_temperature_k_[i - 1], lapse,
                                          lapse == 0.0 ? 0.0 : kG0 / (kR * lapse), dh);
  }
}

AtmosphereState Atmosphere::offset_day_at(double geometric_alt_m, bool viscosity) const {
  const double h = geopotential(clamp_geometric(geometric_alt_m));
  const int i = layer_of(h);
  const double dh = h - kBaseAltitude_m[i];
  const double lapse = lapse_k_m_[i];
  const double base_t = base_temperature_k_[i];
  AtmosphereState s;
  // the temperature: the layer's line below 91 km', the offset standard temperature above
  double t_std = 0.0, p_std = 0.0;
  if (h <= kGradedDeltaTop_m) {
    s.temperature_k = base_t + lapse * dh;
  } else {
    standard_tp(h, &t_std, &p_std);
    s.temperature_k = t_std + options_.delta_temperature_k;
  }
  s.pressure_pa = layer_pressure(base_pressure_pa_[i], base_t, lapse, lapse == 0.0 ? 0.0 : kG0 / (kR * lapse), dh);
  s.density_kg_m3 = s.pressure_pa / (kR * s.temperature_k);
  s.speed_of_sound_m_s = std::sqrt(kGamma * kR * s.temperature_k);
  if (viscosity) {
    s.dynamic_viscosity_pa_s = sutherland_viscosity_pa_s(s.temperature_k);
    s.kinematic_viscosity_m2_s = s.dynamic_viscosity_pa_s / s.density_kg_m3;
  }
  return s;
}

double geopotential_from_geometric_m(double geometric_alt_m) {
  return geopotential(geometric_alt_m);
}

double geometric_from_geopotential_m(double geopotential_alt_m) {
  return kUs1976EarthRadius_m * geopotential_alt_m / (kUs1976EarthRadius_m - geopotential_alt_m);
}

double standard_temperature_k(double geopotential_alt_m) {
  double t = 0.0;
  double p = 0.0;
  standard_tp(clamp_geopotential(geopotential_alt_m), &t, &p);
  return t;
}

double standard_pressure_pa(double geopotential_alt_m) {
  double t = 0.0;
  double p = 0.0;
  standard_tp(clamp_geopotential(geopotential_alt_m), &t, &p);
  return p;
}

double sutherland_viscosity_pa_s(double temperature_k) {
  return kSutherlandBeta_kg_m_s_k05 * temperature_k * std::sqrt(temperature_k) /
         (temperature_k + kSutherlandTemperature_k);
}

namespace {

// The state from the standard temperature and pressure at the altitude.
inline AtmosphereState state_from_standard(double t_std, double p_std, double delta_temperature_k,
                                           double sea_level_pressure_pa, bool viscosity = true) {
  AtmosphereState s;
  s.temperature_k = t_std + delta_temperature_k;
  s.pressure_pa = p_std * (sea_level_pressure_pa / kStdSeaLevelPressure_pa);
  s.density_kg_m3 = s.pressure_pa / (kR * s.temperature_k);
  s.speed_of_sound_m_s = std::sqrt(kGamma * kR * s.temperature_k);
  if (!viscosity) return s;
  s.dynamic_viscosity_pa_s = sutherland_viscosity_pa_s(s.temperature_k);
  s.kinematic_viscosity_m2_s = s.dynamic_viscosity_pa_s / s.density_kg_m3;
  return s;
}

// Largest |g0 dH / (R T_ref)| inside a track: the first term the five-term series leaves out is
// then below 1e-17 of the pressure in every layer (|binomial(k, 6)| (0.004 / |k|)^6 for the
// layers' exponents k = -g0 / (R L), 5.3 <= |k| <= 34.2; 0.004^6 / 6! in the isothermal ones).
constexpr double kTrackScaleFraction = 0.004;

// The closed form at h, which becomes the track's reference (out of line: once every few tens of
// metres of climb or descent). Its pressure is evaluated in long double (where that is wider than
// double, as on x86-64): the double pow/exp form loses |g0 / (R L)| / 2 ulp to the rounding of
// T_b / T (up to 17 ulp at 20..32 km) and g0 dH / (R T_b) ulp to that of the exponent above
// 86 km, which every pressure of the track would carry.
[[gnu::noinline]] void new_track(double h, AtmosphereTrack& track, double* t_std, double* p_std) {
  standard_tp(h, t_std, p_std);
  if (!(std::isfinite(h) && std::isfinite(*p_std) && *p_std > 0.0)) {
    track = AtmosphereTrack{};
    return;
  }
  const int i = layer_of(h);
  const double temperature = *t_std;
  {
    const LayerTable& t = table();
    const long double dh = static_cast<long double>(h) - kBaseAltitude_m[i];
    const long double base_t = t.temperature_k[i];
    const long double ratio =
        kLapseRate_k_m[i] == 0.0
            ? std::exp(-static_cast<long double>(kG0) * dh / (static_cast<long double>(kR) * base_t))
            : std::pow(base_t / (base_t + static_cast<long double>(kLapseRate_k_m[i]) * dh),
                       static_cast<long double>(t.pressure_exponent[i]));
    *p_std = static_cast<double>(t.pressure_pa[i] * ratio);
  }
  const double half_width = kTrackScaleFraction * kR * temperature / kG0;
  double lo = h - half_width;
  double hi = h + half_width;
  if (i > 0 && lo < kBaseAltitude_m[i]) lo = kBaseAltitude_m[i];
  if (i < kLayerCount - 1 && hi > kBaseAltitude_m[i + 1]) hi = kBaseAltitude_m[i + 1];
  track.lo_m = lo;
  track.hi_m = hi;
  track.reference_m = h;
  track.pressure_pa = *p_std;
  track.layer = i;
  const double lapse = kLapseRate_k_m[i];
  if (lapse == 0.0) {
    // exp(a dH), a = -g0 / (R T): c_n = a^n / n!
    const double a = -kG0 / (kR * temperature);
    double c = 1.0;
    for (int n = 1; n <= 5; ++n) {
      c *= a / n;
      track.c[n - 1] = c;
    }
  } else {
    // (1 + x)^k with x = L dH / T_ref, k = -g0 / (R L): c_n = binomial(k, n) (L / T_ref)^n
    const double k = -table().pressure_exponent[i];
    const double xs = lapse / temperature;
    double c = 1.0;
    for (int n = 1; n <= 5; ++n) {
      c *= (k - (n - 1)) / n * xs;
      track.c[n - 1] = c;
    }
  }
}

}  // namespace

AtmosphereState atmosphere_at_geometric(double geometric_alt_m, double delta_temperature_k,
                                        double sea_level_pressure_pa) {
  const double h = geopotential(clamp_geometric(geometric_alt_m));
  double t_std = 0.0;
  double p_std = 0.0;
  standard_tp(h, &t_std, &p_std);
  return state_from_standard(t_std, p_std, delta_temperature_k, sea_level_pressure_pa);
}

AtmosphereState atmosphere_at_geometric(double geometric_alt_m, double delta_temperature_k,
                                        double sea_level_pressure_pa, AtmosphereTrack& track,
                                        bool viscosity) {
  const double h = geopotential(clamp_geometric(geometric_alt_m));
  double t_std = 0.0;
  double p_std = 0.0;
  if (h >= track.lo_m && h < track.hi_m) {  // NaN fails
    const int i = track.layer;
    t_std = table().temperature_k[i] + kLapseRate_k_m[i] * (h - kBaseAltitude_m[i]);  // as standard_tp
    const double d = h - track.reference_m;
    const double* c = track.c;
    const double rel = d * (c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * c[4]))));
    p_std = track.pressure_pa + track.pressure_pa * rel;
  } else {
    new_track(h, track, &t_std, &p_std);
  }
  return state_from_standard(t_std, p_std, delta_temperature_k, sea_level_pressure_pa, viscosity);
}

double pressure_altitude_m(double pressure_pa) {
  if (std::isnan(pressure_pa)) return pressure_pa;
  const LayerTable& t = table();
  int i = kLayerCount - 1;
  while (i > 0 && pressure_pa > t.pressure_pa[i]) --i;
  double h = 0.0;
  if (pressure_pa <= 0.0) {
    h = kMaxGeopotential_m;
  } else if (kLapseRate_k_m[i] == 0.0) {
    h = kBaseAltitude_m[i] -
        kR * t.temperature_k[i] / kG0 * std::log(pressure_pa / t.pressure_pa[i]);
  } else {
    const double ratio = std::pow(pressure_pa / t.pressure_pa[i], -1.0 / t.pressure_exponent[i]);
    h = kBaseAltitude_m[i] + t.temperature_k[i] * (ratio - 1.0) / kLapseRate_k_m[i];
  }
  return geometric_from_geopotential_m(clamp_geopotential(h));
}

double density_altitude_m(double density_kg_m3) {
  if (std::isnan(density_kg_m3)) return density_kg_m3;
  const LayerTable& t = table();
  int i = kLayerCount - 1;
  while (i > 0 && density_kg_m3 > t.density_kg_m3[i]) --i;
  double h = 0.0;
  if (density_kg_m3 <= 0.0) {
    h = kMaxGeopotential_m;
  } else if (kLapseRate_k_m[i] == 0.0) {
    h = kBaseAltitude_m[i] -
        kR * t.temperature_k[i] / kG0 * std::log(density_kg_m3 / t.density_kg_m3[i]);
  } else {
    // rho / rho_b = (T / T_b)^-(g0 / (R L) + 1)
    const double ratio =
        std::pow(density_kg_m3 / t.density_kg_m3[i], -1.0 / (t.pressure_exponent[i] + 1.0));
    h = kBaseAltitude_m[i] + t.temperature_k[i] * (ratio - 1.0) / kLapseRate_k_m[i];
  }
  return geometric_from_geopotential_m(clamp_geopotential(h));
}

namespace detail {

double impact_pressure_supersonic_pa(double mach_squared, double static_pressure_pa) {
  // Rayleigh pitot formula: total pressure behind a normal shock.
  const double m2 = mach_squared;
  constexpr double kExp = kGamma / (kGamma - 1.0);
  const double a =
      (kGamma + 1.0) * (kGamma + 1.0) * m2 / (4.0 * kGamma * m2 - 2.0 * (kGamma - 1.0));
  const double b = (1.0 - kGamma + 2.0 * kGamma * m2) / (kGamma + 1.0);
  return static_pressure_pa * (std::pow(a, kExp) * b - 1.0);
}

}  // namespace detail

double mach_from_impact_pressure(double impact_pressure_pa, double static_pressure_pa) {
  const double qc = impact_pressure_pa > 0.0
                        ? impact_pressure_pa
                        : (std::isnan(impact_pressure_pa) ? impact_pressure_pa : 0.0);
  const double ratio = qc / static_pressure_pa + 1.0;  // pt / p
  constexpr double kExp = kGamma / (kGamma - 1.0);
  static const double sonic_ratio = std::pow(1.0 + 0.5 * (kGamma - 1.0), kExp);  // pt/p at M 1
  if (!(ratio >= sonic_ratio)) {
    if (std::isnan(ratio)) return ratio;
    return std::sqrt(2.0 / (kGamma - 1.0) * (std::pow(ratio, 1.0 / kExp) - 1.0));
  }
  // Supersonic: Newton iteration on g(M) = kExp ln A(M) + ln B(M) - ln(pt/p), where pt/p = A^kExp B
  // is the Rayleigh pitot formula; g is increasing for M >= 1. Start from the isentropic guess.
  const double target = std::log(ratio);
  double m = std::max(1.0, std::sqrt(2.0 / (kGamma - 1.0) * (std::pow(ratio, 1.0 / kExp) - 1.0)));
  for (int k = 0; k < 50; ++k) {
    const double m2 = m * m;
    const double a_den = 4.0 * kGamma * m2 - 2.0 * (kGamma - 1.0);
    const double b_num = 1.0 - kGamma + 2.0 * kGamma * m2;
    const double g = kExp * std::log((kGamma + 1.0) * (kGamma + 1.0) * m2 / a_den) +
                     std::log(b_num / (kGamma + 1.0)) - target;
    const double dg = kExp * (2.0 / m - 8.0 * kGamma * m / a_den) + 4.0 * kGamma * m / b_num;
    const double next = std::max(1.0, m - g / dg);
    const double change = std::abs(next - m);
    m = next;
    if (!(change > 1e-14 * m)) break;
  }
  return m;
}

double calibrated_airspeed_from_mach_m_s(double mach, double static_pressure_pa) {
  const double qc = impact_pressure_from_mach_pa(mach, static_pressure_pa);
  return sea_level_speed_of_sound_m_s() * mach_from_impact_pressure(qc, kStdSeaLevelPressure_pa);
}

double mach_from_calibrated_airspeed(double calibrated_airspeed_m_s, double static_pressure_pa) {
  const double qc = impact_pressure_from_mach_pa(
      calibrated_airspeed_m_s / sea_level_speed_of_sound_m_s(), kStdSeaLevelPressure_pa);
  return mach_from_impact_pressure(qc, static_pressure_pa);
}

double equivalent_airspeed_m_s(double true_airspeed_m_s, double density_kg_m3) {
  return true_airspeed_m_s * std::sqrt(density_kg_m3 / kStdSeaLevelDensity_kg_m3);
}

double true_airspeed_from_equivalent_m_s(double equivalent_airspeed_m_s, double density_kg_m3) {
  return equivalent_airspeed_m_s * std::sqrt(kStdSeaLevelDensity_kg_m3 / density_kg_m3);
}

}  // namespace fdm
