// FlightGear's native-fdm packet (FGNetFDM version 24, see output_flightgear.hpp), filled as
// JSBSim 2020.3's FLIGHTGEAR output fills it.
#include "output/output_flightgear.hpp"

#include <algorithm>
#include <cstring>

#include "fdm/units.hpp"
#include "model/definition_impl.hpp"
#include "model/model_impl.hpp"

namespace fdm::internal {
namespace {

using CP = CoreProperty;
using L = NetFdmLayout;

void put_u32(std::array<std::uint8_t, L::kSize>& p, std::size_t at, std::uint32_t v) {
  p[at] = static_cast<std::uint8_t>(v >> 24);
  p[at + 1] = static_cast<std::uint8_t>(v >> 16);
  p[at + 2] = static_cast<std::uint8_t>(v >> 8);
  p[at + 3] = static_cast<std::uint8_t>(v);
}
void put_f32(std::array<std::uint8_t, L::kSize>& p, std::size_t at, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(p, at, bits);
}
void put_f64(std::array<std::uint8_t, L::kSize>& p, std::size_t at, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  put_u32(p, at, static_cast<std::uint32_t>(bits >> 32));
  put_u32(p, at + 4, static_cast<std::uint32_t>(bits));
}

std::string indexed(const char* stem, std::size_t i, const char* leaf) {
  std::string s = stem;  // (built with +=: GCC 12 warns falsely for "[" + std::string&&)
  if (i != 0) {
    s += '[';
    s += std::to_string(i);
    s += ']';
  }
  s += '/';
  s += leaf;
  return s;
}

}  // namespace

NetFdmSources make_net_fdm_sources(const Model& model) {
  NetFdmSources s;
  auto f = [&](const std::string& n) { return model.find_property(n); };
  for (std::size_t i = 0; i < static_cast<std::size_t>(std::max(0, model.definition().engine_count())); ++i) {
    NetFdmSources::Engine e;
    e.running = f(indexed("propulsion/engine", i, "running"));
    e.cranking = f(indexed("propulsion/engine", i, "cranking"));
    e.rpm = f(indexed("propulsion/engine", i, "engine-rpm"));
    e.fuel_flow_gph = f(indexed("propulsion/engine", i, "fuel-flow-rate-gph"));
    e.egt_degf = f(indexed("propulsion/engine", i, "egt-degF"));
    e.cht_degf = f(indexed("propulsion/engine", i, "cht-degF"));
    e.map_inhg = f(indexed("propulsion/engine", i, "map-inhg"));
    e.oil_temp_degf = f(indexed("propulsion/engine", i, "oil-temperature-degF"));
    e.oil_px_psi = f(indexed("propulsion/engine", i, "oil-pressure-psi"));
    e.piston = e.map_inhg != kNoProperty;  // JSBSim fills the engine values of piston engines only
    s.engines.push_back(e);
  }
  for (std::size_t i = 0;; ++i) {
    const PropertyIndex t = f(indexed("propulsion/tank", i, "contents-lbs"));
    if (t == kNoProperty) break;
    s.tanks.push_back(t);
  }
  const Definition& d = model.definition().impl();
  for (std::size_t i = 0; i < d.contacts.size(); ++i) {
    const Contact& c = d.contacts[i];
    NetFdmSources::Wheel w;
    w.wow = c.wow;
    w.compression_ft = c.compression_ft;
    w.steer_deg = f(indexed("gear/unit", i, "steering-angle-deg"));
    w.max_steer_deg = c.max_steer_deg;
    w.retractable = c.retractable;
    s.wheels.push_back(w);
  }
  s.gear_pos = f("gear/gear-pos-norm");
  s.elevator = f("fcs/elevator-pos-norm");
  s.pitch_trim = f("fcs/pitch-trim-cmd-norm");
  s.flap = f("fcs/flap-pos-norm");
  s.left_aileron = f("fcs/left-aileron-pos-norm");
  s.right_aileron = f("fcs/right-aileron-pos-norm");
  s.rudder = f("fcs/rudder-pos-norm");
  s.speedbrake = f("fcs/speedbrake-pos-norm");
  s.spoiler = f("fcs/spoiler-pos-norm");
  return s;
}

void fill_net_fdm(std::array<std::uint8_t, L::kSize>& p, const NetFdmSources& s, const Model& model) {
  p.fill(0);
  auto v = [&](PropertyIndex i) { return i == kNoProperty ? 0.0 : model.property(i); };
  auto c = [&](CP cp) { return model.property(cp); };
  put_u32(p, L::version, L::kVersion);
  // Position: FGNetFDM's latitude is geodetic (JSBSim 2020.3 sends its geocentric latitude
  // there; libfdm sends the geodetic one the layout documents), altitudes in metres.
  put_f64(p, L::longitude, c(CP::PositionLongGcRad));
  put_f64(p, L::latitude, c(CP::PositionLatGeodRad));
  put_f64(p, L::altitude, c(CP::PositionHSlFt) * units::kFtToM);
  put_f32(p, L::agl, c(CP::PositionHAglFt) * units::kFtToM);
  put_f32(p, L::phi, c(CP::AttitudePhiRad));
  put_f32(p, L::theta, c(CP::AttitudeThetaRad));
  put_f32(p, L::psi, c(CP::AttitudePsiRad));
  put_f32(p, L::alpha, c(CP::AeroAlphaRad));
  put_f32(p, L::beta, c(CP::AeroBetaRad));
  // Velocities (JSBSim sends the Earth-relative NED velocity in the air-relative fields too)
  put_f32(p, L::phidot, c(CP::VelocitiesPhidotRadSec));
  put_f32(p, L::thetadot, c(CP::VelocitiesThetadotRadSec));
  put_f32(p, L::psidot, c(CP::VelocitiesPsidotRadSec));
  put_f32(p, L::vcas, c(CP::VelocitiesVcKts));  // knots, as JSBSim sends and FlightGear reads it
  put_f32(p, L::climb_rate, c(CP::VelocitiesHDotFps));
  const double vn = c(CP::VelocitiesVNorthFps), ve = c(CP::VelocitiesVEastFps), vd = c(CP::VelocitiesVDownFps);
  put_f32(p, L::v_north, vn);
  put_f32(p, L::v_east, ve);
  put_f32(p, L::v_down, vd);
  put_f32(p, L::v_wind_body_north, vn);
  put_f32(p, L::v_wind_body_east, ve);
  put_f32(p, L::v_wind_body_down, vd);
  put_f32(p, L::a_x_pilot, c(CP::AccelerationsAPilotXFtSec2));
  put_f32(p, L::a_y_pilot, c(CP::AccelerationsAPilotYFtSec2));
  put_f32(p, L::a_z_pilot, c(CP::AccelerationsAPilotZFtSec2));
  put_f32(p, L::stall_warning, 0.0);
  put_f32(p, L::slip_deg, c(CP::AeroBetaDeg));
  // Engines
  const std::size_t engines = std::min<std::size_t>(s.engines.size(), L::kMaxEngines);
  put_u32(p, L::num_engines, static_cast<std::uint32_t>(engines));
  for (std::size_t i = 0; i < engines; ++i) {
    const NetFdmSources::Engine& e = s.engines[i];
    const std::uint32_t state = v(e.running) != 0.0 ? 2u : (v(e.cranking) != 0.0 ? 1u : 0u);
    put_u32(p, L::eng_state + 4 * i, state);
    if (!e.piston) continue;
    put_f32(p, L::rpm + 4 * i, v(e.rpm));
    put_f32(p, L::fuel_flow + 4 * i, v(e.fuel_flow_gph));
    put_f32(p, L::egt + 4 * i, v(e.egt_degf));
    put_f32(p, L::cht + 4 * i, v(e.cht_degf));
    put_f32(p, L::mp_osi + 4 * i, v(e.map_inhg));
    put_f32(p, L::oil_temp + 4 * i, v(e.oil_temp_degf));
    put_f32(p, L::oil_px + 4 * i, v(e.oil_px_psi));
  }
  // Fuel tanks (contents, lbs)
  const std::size_t tanks = std::min<std::size_t>(s.tanks.size(), L::kMaxTanks);
  put_u32(p, L::num_tanks, static_cast<std::uint32_t>(tanks));
  for (std::size_t i = 0; i < tanks; ++i) put_f32(p, L::fuel_quantity + 4 * i, v(s.tanks[i]));
  // Gear
  const std::size_t wheels = std::min<std::size_t>(s.wheels.size(), L::kMaxWheels);
  put_u32(p, L::num_wheels, static_cast<std::uint32_t>(wheels));
  const double gear_pos = s.gear_pos == kNoProperty ? 1.0 : v(s.gear_pos);
  for (std::size_t i = 0; i < wheels; ++i) {
    const NetFdmSources::Wheel& w = s.wheels[i];
    put_u32(p, L::wow + 4 * i, v(w.wow) != 0.0 ? 1u : 0u);
    put_f32(p, L::gear_pos + 4 * i, (!w.retractable || gear_pos > 0.99) ? 1.0 : 0.0);
    put_f32(p, L::gear_steer + 4 * i, w.max_steer_deg != 0.0 ? v(w.steer_deg) / w.max_steer_deg : 0.0);
    put_f32(p, L::gear_compression + 4 * i, v(w.compression_ft));
  }
  // Environment: the fixed values JSBSim sends (FlightGear does not use them)
  put_u32(p, L::cur_time, 1234567890u);
  put_u32(p, L::warp, 0u);
  put_f32(p, L::visibility, 25000.0);
  // Control surfaces (normalised)
  put_f32(p, L::elevator, v(s.elevator));
  put_f32(p, L::elevator_trim_tab, v(s.pitch_trim));
  put_f32(p, L::left_flap, v(s.flap));
  put_f32(p, L::right_flap, v(s.flap));
  put_f32(p, L::left_aileron, v(s.left_aileron));
  put_f32(p, L::right_aileron, v(s.right_aileron));
  put_f32(p, L::rudder, v(s.rudder));
  put_f32(p, L::nose_wheel, v(s.rudder));  // JSBSim sends the rudder position here too
  put_f32(p, L::speedbrake, v(s.speedbrake));
  put_f32(p, L::spoilers, v(s.spoiler));
}

}  // namespace fdm::internal
