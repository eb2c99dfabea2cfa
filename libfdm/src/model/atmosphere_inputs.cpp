// JSBSim's writable atmosphere/ properties and what writing them does (see
// atmosphere_inputs.hpp).
#include "model/atmosphere_inputs.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fdm/disturbances.hpp"
#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "log_impl.hpp"
#include "model/model_impl.hpp"

namespace fdm::internal {
namespace {

namespace u = units;
constexpr double kFtPerM = 1.0 / u::kFtToM;

struct InputSpec {
  const char* name;
  double default_value;
  bool write_only;  // JSBSim ties it without a getter: it reads 0 whatever was written
};

// In AtmosphereInput order.
constexpr InputSpec kInputs[] = {
    {"atmosphere/gust-north-fps", 0.0, false},
    {"atmosphere/gust-east-fps", 0.0, false},
    {"atmosphere/gust-down-fps", 0.0, false},
    {"atmosphere/cosine-gust/startup-duration-sec", 0.0, true},
    {"atmosphere/cosine-gust/steady-duration-sec", 0.0, true},
    {"atmosphere/cosine-gust/end-duration-sec", 0.0, true},
    {"atmosphere/cosine-gust/magnitude-ft_sec", 0.0, true},
    {"atmosphere/cosine-gust/frame", 0.0, true},
    {"atmosphere/cosine-gust/X-velocity-ft_sec", 0.0, true},
    {"atmosphere/cosine-gust/Y-velocity-ft_sec", 0.0, true},
    {"atmosphere/cosine-gust/Z-velocity-ft_sec", 0.0, true},
    {"atmosphere/cosine-gust/start", 0.0, true},
    {"atmosphere/updownburst/number-of-cells", 0.0, true},
    {"atmosphere/turb-north-fps", 0.0, false},
    {"atmosphere/turb-east-fps", 0.0, false},
    {"atmosphere/turb-down-fps", 0.0, false},
    {"atmosphere/turb-type", 3.0, false},
    {"atmosphere/turb-rate", 10.0, false},
    {"atmosphere/turb-gain", 1.0, false},
    {"atmosphere/turb-rhythmicity", 0.1, false},
    {"atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", 0.0, false},
    {"atmosphere/turbulence/milspec/severity", 0.0, false},
    {"atmosphere/randomseed", 0.0, false},
    {"simulation/randomseed", 0.0, false},
    {"atmosphere/delta-T", 0.0, false},
    {"atmosphere/SL-graded-delta-T", 0.0, false},
};
static_assert(sizeof(kInputs) / sizeof(kInputs[0]) == static_cast<std::size_t>(AtmosphereInput::Count),
              "one name per AtmosphereInput");

// JSBSim's int-typed properties take the value truncated towards zero.
int as_int(double value) {
  if (!(value > -2147483648.0 && value < 2147483648.0)) return 0;
  return static_cast<int>(value);
}

void require_finite(double value, const char* name) {
  if (std::isfinite(value)) return;
  std::string message = name;  // (built up with +=: GCC 12 warns falsely about operator+ here)
  message += " = ";
  message += std::to_string(value);
  message += " is not a finite number";
  throw Error(message);
}

// The disturbances may change something, or add something to the wind.
void update_disturbances_on(ModelImpl& m) {
  const AtmosphericDisturbances& d = m.disturbances;
  m.disturbances_on = d.active() || !d.wind_ned_fps().isZero(0.0) || !d.turbulence_rates_body_rad_s().isZero(0.0);
}

// The steady wind JSBSim's SetWindspeed() makes: along psiw with the speed, or, in calm air,
// north (and psiw 0).
void set_wind_speed(ModelImpl& m, double speed_fps) {
  const Eigen::Vector3d wind_m_s = m.wind.wind_ned_m_s();
  Eigen::Vector3d out;
  if (wind_m_s.norm() == 0.0) {
    m.psiw_rad = 0.0;
    out = Eigen::Vector3d(speed_fps * u::kFtToM, wind_m_s.y(), wind_m_s.z());
  } else {
    out = Eigen::Vector3d(speed_fps * std::cos(m.psiw_rad), speed_fps * std::sin(m.psiw_rad), 0.0) * u::kFtToM;
  }
  m.wind.set_steady_wind_ned(out);
}

// Rebuilds the atmosphere with new options, the rest as they were (JSBSim's units: R, psf).
void apply_atmosphere(ModelImpl& m, AtmosphereOptions o) {
  o.pressure_follows_temperature = true;  // JSBSim's hydrostatic profile of the offset day
  std::string error;
  if (!o.is_valid(&error)) throw Error("atmosphere: " + error);
  // (the track follows the standard pressure, the same for every option: kept)
  m.atmosphere = Atmosphere(o);
}

// JSBSim's GradientFadeoutAltitude (the top of its temperature table, 91 km') [ft]:
// atmosphere/SL-graded-delta-T reads the delta over it (R/ft).
constexpr double kGradedDeltaTop_ft = 298556.4304;

}  // namespace

bool intern_atmosphere_inputs(PropertyCatalog& catalog) {
  bool named = false;
  for (const InputSpec& s : kInputs) {
    named = named || catalog.find(s.name) != kNoProperty;
    catalog.intern(s.name, s.default_value);
  }
  return named;
}

void poll_atmosphere_inputs(ModelImpl& m, double* v) {
  const AtmosphereInputIndices& ix = m.atmosphere_inputs;
  if (m.polled_inputs.size() != ix.index.size()) {
    m.polled_inputs.assign(ix.index.size(), 0.0);
    // JSBSim's defaults: a value a <system> declares for an input acts at the first step
    for (std::size_t k = 0; k < ix.index.size(); ++k) m.polled_inputs[k] = kInputs[k].default_value;
  }
  for (std::size_t k = 0; k < ix.index.size(); ++k) {
    const PropertyIndex i = ix.index[k];
    if (i == kNoProperty || std::memcmp(&v[i], &m.polled_inputs[k], sizeof(double)) == 0) continue;
    const double value = v[i];
    const bool was_running = m.disturbances.cosine_gust_running();
    try {
      write_atmosphere_input(m, v, i, value);
    } catch (const Error& e) {
      // (a step never throws: a system's bad value is reported and left without effect)
      std::string message = "a <system> of aircraft '";
      message += m.def->name;
      message += "' wrote ";
      message += e.what();
      message += ": ignored, the previous setting is kept";
      log(LogLevel::Warning, message);
    }
    // a gust a system starts takes its first (zero) step in the next step, as in JSBSim, whose
    // winds run before its systems
    if (!was_running && m.disturbances.cosine_gust_running()) m.gust_started_by_system = true;
    m.polled_inputs[k] = v[i];  // (a write-only input reads 0 again)
  }
}

void AtmosphereInputIndices::find_in(const PropertyCatalog& catalog) {
  lo = 0;
  hi = -1;
  bool first = true;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const PropertyIndex i = catalog.find(kInputs[k].name);
    index[k] = i;
    if (i == kNoProperty) continue;
    if (first || i < lo) lo = i;
    if (first || i > hi) hi = i;
    first = false;
  }
}

bool write_atmosphere_input(ModelImpl& m, double* v, PropertyIndex i, double value) {
  using CP = CoreProperty;
  AtmosphericDisturbances& d = m.disturbances;
  if (i == index(CP::AtmospherePsiwRad)) {
    // JSBSim's SetWindPsi: the steady wind turned to blow towards `value`, its speed kept
    require_finite(value, "atmosphere/psiw-rad");
    const double speed_fps = m.wind.wind_ned_m_s().norm() * kFtPerM;
    m.psiw_rad = value;
    set_wind_speed(m, speed_fps);
    return true;
  }
  if (i == index(CP::AtmosphereWindMagFps)) {
    require_finite(value, "atmosphere/wind-mag-fps");
    set_wind_speed(m, value);
    return true;
  }
  if (i == index(CP::AtmospherePSlPsf)) {
    require_finite(value, "atmosphere/P-sl-psf");
    AtmosphereOptions o = m.atmosphere.options();
    o.sea_level_pressure_pa = value * u::kPsfToPa;
    apply_atmosphere(m, o);
    return true;
  }
  const AtmosphereInputIndices& ix = m.atmosphere_inputs;
  if (!ix.may_hold(i)) return false;
  int k = 0;
  while (k < static_cast<int>(AtmosphereInput::Count) && ix.index[static_cast<std::size_t>(k)] != i) ++k;
  if (k == static_cast<int>(AtmosphereInput::Count)) return false;
  const auto input = static_cast<AtmosphereInput>(k);
  require_finite(value, kInputs[k].name);
  CosineGustSettings& g = d.cosine_gust();
  JsbsimTurbulenceSettings& t = d.turbulence();
  switch (input) {
    case AtmosphereInput::GustNorth:
    case AtmosphereInput::GustEast:
    case AtmosphereInput::GustDown: {
      Eigen::Vector3d gust = d.steady_gust_ned_fps();
      gust[k - static_cast<int>(AtmosphereInput::GustNorth)] = value;
      d.set_steady_gust_ned_fps(gust);
      break;
    }
    case AtmosphereInput::CosineGustStartup: g.startup_duration_s = value; break;
    case AtmosphereInput::CosineGustSteady: g.steady_duration_s = value; break;
    case AtmosphereInput::CosineGustEnd: g.end_duration_s = value; break;
    case AtmosphereInput::CosineGustMagnitude: g.magnitude_fps = value; break;
    case AtmosphereInput::CosineGustFrame: {
      const int f = as_int(value);
      g.frame = f >= 0 && f <= 3 ? static_cast<GustFrame>(f) : GustFrame::None;
      break;
    }
    case AtmosphereInput::CosineGustX: g.direction.x() = value; break;
    case AtmosphereInput::CosineGustY: g.direction.y() = value; break;
    case AtmosphereInput::CosineGustZ: g.direction.z() = value; break;
    case AtmosphereInput::CosineGustStart: d.start_cosine_gust(value != 0.0); break;
    case AtmosphereInput::UpDownBurstCells: break;  // JSBSim 2020.3 models no cells
    case AtmosphereInput::TurbNorth:
    case AtmosphereInput::TurbEast:
    case AtmosphereInput::TurbDown:
      d.set_turbulence_component_fps(k - static_cast<int>(AtmosphereInput::TurbNorth), value);
      break;
    case AtmosphereInput::TurbType: {
      const int type = as_int(value);
      // JSBSim computes nothing for a number it does not know, as for "standard"
      t.type = type >= 0 && type <= 4 ? static_cast<JsbsimTurbulenceType>(type) : JsbsimTurbulenceType::Standard;
      break;
    }
    case AtmosphereInput::TurbRate: t.rate_hz = value; break;
    case AtmosphereInput::TurbGain: t.gain = value; break;
    case AtmosphereInput::TurbRhythmicity: t.rhythmicity = value; break;
    case AtmosphereInput::MilspecW20: t.w20_fps = value; break;
    case AtmosphereInput::MilspecSeverity: t.severity = as_int(value); break;
    case AtmosphereInput::RandomSeed:
    case AtmosphereInput::SimulationRandomSeed:
      // (JSBSim 2020.3's turbulence draws from the generator simulation/randomseed seeds; newer
      // versions let atmosphere/randomseed give the winds their own)
      d.reseed(static_cast<std::uint64_t>(static_cast<std::int64_t>(as_int(value))));
      break;
    case AtmosphereInput::DeltaT: {
      AtmosphereOptions o = m.atmosphere.options();
      o.delta_temperature_k = value / 1.8;
      apply_atmosphere(m, o);
      break;
    }
    case AtmosphereInput::SlGradedDeltaT: {
      AtmosphereOptions o = m.atmosphere.options();
      o.sea_level_graded_delta_temperature_k = value / 1.8;
      apply_atmosphere(m, o);
      v[i] = value / kGradedDeltaTop_ft;  // JSBSim's getter gives the gradient, R/ft
      break;
    }
    case AtmosphereInput::Count: break;
  }
  if (kInputs[k].write_only) {
    v[i] = 0.0;
  } else if (input == AtmosphereInput::TurbType || input == AtmosphereInput::MilspecSeverity ||
             input == AtmosphereInput::RandomSeed || input == AtmosphereInput::SimulationRandomSeed) {
    v[i] = as_int(value);  // JSBSim's int properties read the truncated value
  }
  update_disturbances_on(m);
  return true;
}

void update_wind_heading(ModelImpl& m) {
  const Eigen::Vector3d& w = m.wind.wind_ned_m_s();
  if (w.x() != 0.0) {
    double psiw = std::atan2(w.y(), w.x());
    if (psiw < 0.0) psiw += 2.0 * u::kPi;
    m.psiw_rad = psiw;
  }
}

void step_disturbances(ModelImpl& m, double* v) {
  AtmosphericDisturbances& d = m.disturbances;
  if (d.active()) {
    const ModelState& s = m.state;
    update_wind_heading(m);
    DisturbanceInputs in;
    in.dt_s = m.options.dt_s;
    in.time_s = m.time_s;
    in.true_airspeed_fps = s.true_airspeed_m_s * kFtPerM;
    in.altitude_asl_ft = s.altitude_msl_m * kFtPerM;
    in.altitude_agl_ft = s.altitude_agl_m * kFtPerM;
    in.wingspan_ft = m.def->wing_span_ft;
    in.psiw_rad = m.psiw_rad;
    in.R_body_from_ned = m.R_ned_from_body.transpose();
    in.R_body_from_wind << m.cos_alpha * m.cos_beta, -m.cos_alpha * m.sin_beta, -m.sin_alpha, m.sin_beta, m.cos_beta, 0.0,
        m.sin_alpha * m.cos_beta, -m.sin_alpha * m.sin_beta, m.cos_alpha;
    // A gust started since the last step: JSBSim gives it its first step (factor 0, direction
    // frozen with this attitude) in the frame of the write, before the loads that follow, so
    // it flies the next value from the next frame on; this step does both.
    if (d.cosine_gust_running() && d.cosine_gust_elapsed_s() == 0.0 && !m.gust_started_by_system) {
      d.step_cosine_gust(in);
    }
    m.gust_started_by_system = false;
    d.step(in);
    const AtmosphereInputIndices& ix = m.atmosphere_inputs;
    const Eigen::Vector3d& turb = d.turbulence_ned_fps();
    const AtmosphereInput outs[3] = {AtmosphereInput::TurbNorth, AtmosphereInput::TurbEast, AtmosphereInput::TurbDown};
    for (int a = 0; a < 3; ++a) {
      if (ix[outs[a]] != kNoProperty) v[ix[outs[a]]] = turb[a];
    }
    if (d.turbulence().type == JsbsimTurbulenceType::Culp) {
      // JSBSim clamps the Culp inputs in place: the properties read the clamped values
      const JsbsimTurbulenceSettings& t = d.turbulence();
      if (ix[AtmosphereInput::TurbGain] != kNoProperty) v[ix[AtmosphereInput::TurbGain]] = t.gain;
      if (ix[AtmosphereInput::TurbRate] != kNoProperty) v[ix[AtmosphereInput::TurbRate]] = t.rate_hz;
      if (ix[AtmosphereInput::TurbRhythmicity] != kNoProperty) v[ix[AtmosphereInput::TurbRhythmicity]] = t.rhythmicity;
    }
  }
  update_disturbances_on(m);
}

}  // namespace fdm::internal
