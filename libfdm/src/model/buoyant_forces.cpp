// The buoyant forces: <buoyant_forces><gas_cell> (with <ballonet>s) loaded, and their state and
// buoyancy each step, as JSBSim's FGBuoyantForces, FGGasCell and FGBallonet compute them.
//
//   <gas_cell type="HYDROGEN|HELIUM|AIR">          an ellipsoid (three radii) or a cylinder along
//     <location unit=...> x y z                    x (x_width with y and z radii) of gas at the
//     <x_radius|x_width>, <y_...>, <z_...>         location (structural frame); other radius and
//     <max_overpressure unit="LBS/FT2">            width combinations give JSBSim's general
//     <valve_coefficient unit="FT4*SEC/SLUG">      volume formula with a warning, as JSBSim.
//     <fullness> (initial volume / max volume)
//     <heat><function>...                          heat flows into the gas, lbs ft / s (summed)
//     <ballonet> ... the same elements (air), and <blower_input><function> (ft^3/s of air)
//
// The gas is an ideal gas (R = 3.4071 lbs ft / (mol R)): n mol at temperature T fill
// V = n R T / P at the cell's pressure P, which is the air's pressure, or more while the gas
// (with the ballonets' volume taken out) is held in the cell, up to the air's pressure plus the
// overpressure, beyond which gas is let out. With heat functions the temperature follows the
// first law, dT = (dU dt - P dV - ballonet heat) / (Cv n R), else it is the air's. The buoyancy
// is the cell's whole volume times the air's density and gravity, straight up (local frame),
// at the cell's location; the gas's own weight is in the mass properties (the last step's gas,
// as JSBSim's mass balance runs before its buoyant forces). The state starts at load from
// JSBSim's standard sea-level air (518.67 R, 2116.228 lbs/ft^2) and is not reset by an initial
// condition, as in JSBSim; the properties buoyant_forces/gas-cell[i]/{temp-R, pressure-psf,
// volume-ft3, contents-mol, valve_open, buoyancy-lbs, max_volume-ft3} (and
// .../ballonet[j]/...) hold it and may be written (a script empties a burst balloon so).
#include <algorithm>
#include <cmath>
#include <string>

#include "fdm/properties.hpp"
#include "fdm/units.hpp"
#include "model/model_impl.hpp"
#include "model/reactions.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

namespace {

using GasCell = Definition::GasCell;

constexpr double kGasConstant = 3.4071;        // lbs ft / (mol R)
constexpr double kMolarMassAir = 0.0019186;    // slug/mol
constexpr double kMolarMassHydrogen = 0.00013841;
constexpr double kMolarMassHelium = 0.00027409;
constexpr double kSeaLevelTemperatureR = 518.67;   // JSBSim's standard day at sea level
constexpr double kSeaLevelPressurePsf = 2116.228;
constexpr double kPi = 3.14159265358979323846;

// Shape, volume and own inertia per slug from the radius and width elements.
void load_shape(GasCell& c, const xml::Element& e, const char* what) {
  const auto has = [&e](const char* a, const char* b) { return bool(e.child(a)) || bool(e.child(b)); };
  if (!has("x_radius", "x_width") || !has("y_radius", "y_width") || !has("z_radius", "z_width")) {
    e.fail(std::string("the ") + what + " shape must be given: x_radius or x_width, y_radius or y_width, z_radius or z_width");
  }
  c.x_radius_ft = e.child_number("x_radius", "FT", 0.0);
  c.y_radius_ft = e.child_number("y_radius", "FT", 0.0);
  c.z_radius_ft = e.child_number("z_radius", "FT", 0.0);
  c.x_width_ft = e.child_number("x_width", "FT", 0.0);
  c.y_width_ft = e.child_number("y_width", "FT", 0.0);
  c.z_width_ft = e.child_number("z_width", "FT", 0.0);
  const double a = c.x_radius_ft, b = c.y_radius_ft, r = c.z_radius_ft;
  const double wx = c.x_width_ft, wy = c.y_width_ft, wz = c.z_width_ft;
  const bool ellipsoid = a != 0.0 && b != 0.0 && r != 0.0 && wx == 0.0 && wy == 0.0 && wz == 0.0;
  const bool cylinder = a == 0.0 && b != 0.0 && r != 0.0 && wx != 0.0 && wy == 0.0 && wz == 0.0;
  if (ellipsoid) {
    c.max_volume_ft3 = 4.0 * kPi * a * b * r / 3.0;
    c.inertia_per_slug_ft2 = Eigen::Vector3d(b * b + r * r, a * a + r * r, a * a + b * b) * 0.2;
  } else if (cylinder) {
    c.max_volume_ft3 = kPi * b * r * wx;
    const double side = 0.25 * b * r + wx * wx / 12.0;
    c.inertia_per_slug_ft2 = Eigen::Vector3d(0.5 * b * r, side, side);
  } else {
    e.warn(std::string("unsupported ") + what + " shape (an ellipsoid of three radii, or x_width with y and z radii): "
           "the volume of an extruded ellipsoid, no own inertia");
    c.max_volume_ft3 = 4.0 * kPi * a * b * r / 3.0 + kPi * b * r * wx + kPi * a * r * wy + kPi * a * b * wz +
                       2.0 * a * wy * wz + 2.0 * b * wx * wz + 2.0 * r * wx * wy + wx * wy * wz;
  }
  if (!(c.max_volume_ft3 > 0.0) || !std::isfinite(c.max_volume_ft3)) {
    e.fail(std::string("the ") + what + " volume is not positive (" + std::to_string(c.max_volume_ft3) + " ft3)");
  }
}

// One gas cell or ballonet (parent: its gas cell) with its initial state, as JSBSim's
// constructors make it.
void load_cell(Definition& d, const xml::Element& e, const std::string& base, const GasCell* parent,
               double parent_temp_r, double parent_pressure_psf, GasCell& c) {
  const char* what = parent ? "ballonet" : "gas cell";
  e.warn_unknown_children({"location", "x_radius", "y_radius", "z_radius", "x_width", "y_width", "z_width",
                           "max_overpressure", "valve_coefficient", "fullness", "heat", "ballonet", "blower_input",
                           "documentation", "description"});
  if (parent) {
    c.molar_mass_slug_mol = kMolarMassAir;
    c.cv = 2.5;
    if (xml::Element b = e.child("ballonet")) b.fail("a ballonet cannot hold ballonets");
  } else {
    const std::string type = e.attribute("type");
    if (type == "HYDROGEN") {
      c.molar_mass_slug_mol = kMolarMassHydrogen;
    } else if (type == "HELIUM") {
      c.molar_mass_slug_mol = kMolarMassHelium;
      c.cv = 1.5;
    } else if (type != "AIR") {
      e.warn("unknown gas cell type '" + type + "' (HYDROGEN, HELIUM, AIR): air");
    }
    if (xml::Element b = e.child("blower_input")) b.fail("<blower_input> belongs in a <ballonet>");
  }
  c.location_in = e.required_child("location").triplet("IN");
  load_shape(c, e, what);
  c.max_overpressure_psf = e.child_number("max_overpressure", "LBS/FT2", 0.0);
  c.valve_coefficient_ft4_s_slug = std::max(0.0, e.child_number("valve_coefficient", "FT4*SEC/SLUG", 0.0));
  double volume = 0.0;
  if (xml::Element f = e.child("fullness")) {
    const double fullness = f.number();
    if (fullness >= 0.0) volume = fullness * c.max_volume_ft3;
    else f.warn("a negative fullness is ignored (the " + std::string(what) + " starts full)");
  }
  if (xml::Element heat = e.child("heat")) {
    heat.warn_unknown_children({"function", "documentation", "description"});
    for (const xml::Element& fn : heat.children("function")) c.heat.push_back(compile_function(fn, d.catalog));
  }
  if (parent) {
    if (xml::Element blower = e.child("blower_input")) {
      c.blower = compile_function(blower.required_child("function"), d.catalog);
      c.has_blower = true;
    }
  }
  // The initial state: the parent's temperature and pressure for a ballonet, JSBSim's
  // standard sea-level air for a gas cell (its atmosphere when the aircraft loads).
  const double t = parent ? parent_temp_r : kSeaLevelTemperatureR;
  double p = parent ? parent_pressure_psf : kSeaLevelPressurePsf;
  double contents;
  if (volume != 0.0) {
    contents = p * volume / (kGasConstant * t);
    const double ideal = contents * kGasConstant * t / c.max_volume_ft3;
    if (ideal > p + c.max_overpressure_psf) {
      contents = (p + c.max_overpressure_psf) * c.max_volume_ft3 / (kGasConstant * t);
      p += c.max_overpressure_psf;
    } else {
      p = std::max(ideal, p);
    }
  } else {
    contents = p * c.max_volume_ft3 / (kGasConstant * t);
  }
  volume = contents * kGasConstant * t / p;
  c.slot = d.gas_slots++;
  // (the heat functions may have named these already: the initial values are set explicitly)
  auto& cat = d.catalog;
  const auto state = [&cat, &base](const char* name, double value) {
    const PropertyIndex i = cat.intern(base + name);
    cat.set_default_value(i, value);
    return i;
  };
  state("/max_volume-ft3", c.max_volume_ft3);
  c.temp_r = state("/temp-R", t);
  c.pressure_psf = state("/pressure-psf", p);
  c.volume_ft3 = state("/volume-ft3", volume);
  c.contents_mol = state("/contents-mol", contents);
  c.valve_open = state("/valve_open", 0.0);
  if (!parent) {
    c.buoyancy_lbs = state("/buoyancy-lbs", 0.0);
    int j = 0;
    for (const xml::Element& be : e.children("ballonet")) {
      GasCell b;
      load_cell(d, be, base + "/ballonet[" + std::to_string(j++) + "]", &c, t, p, b);
      c.ballonets.push_back(std::move(b));
    }
  }
}

double sum_heat(const GasCell& c, double* v, Rng* rng) {
  double du = 0.0;
  for (const Function& f : c.heat) {
    const double value = f.evaluate(v, rng);
    if (f.output() != kNoProperty) v[f.output()] = value;
    du += value;
  }
  return du;
}

// JSBSim's FGBallonet::Calculate: a ballonet of air inside gas cell `parent`.
void step_ballonet(ModelImpl& m, double* v, const GasCell& b, const GasCell& parent, double dt_s, double air_pressure_psf) {
  GasCellState& s = m.gas[static_cast<std::size_t>(b.slot)];
  const double parent_pressure = v[parent.pressure_psf];
  const double old_t = v[b.temp_r], old_p = v[b.pressure_psf];
  double t = old_t, contents = v[b.contents_mol];
  s.heat_flow = sum_heat(b, v, &m.rng);
  if (contents > 0.0) t += (s.heat_flow * dt_s - old_p * s.dvolume_ideal_ft3) / (b.cv * contents * kGasConstant);
  else t = v[parent.temp_r];
  double p = std::max(contents * kGasConstant * t / b.max_volume_ft3, parent_pressure);
  if (b.has_blower) {
    const double rate_ft3_s = b.blower.evaluate(v, &m.rng);
    if (b.blower.output() != kNoProperty) v[b.blower.output()] = rate_ft3_s;
    const double added_ft3 = rate_ft3_s * dt_s;
    if (added_ft3 > 0.0) contents += p * added_ft3 / (kGasConstant * t);
  }
  const double valve_open = v[b.valve_open];
  const bool relief = p > air_pressure_psf + b.max_overpressure_psf;
  if (b.valve_coefficient_ft4_s_slug > 0.0 && (valve_open > 0.0 || relief)) {
    const double valved_ft3 = (relief ? 1.0 : valve_open) * b.valve_coefficient_ft4_s_slug * (p - air_pressure_psf) * dt_s;
    // at least 1 mol stays (JSBSim's guard against a vanishing content)
    contents = std::max(1.0, contents - p * valved_ft3 / (kGasConstant * t));
  }
  v[b.temp_r] = t;
  if (contents <= 0.0) {
    v[b.contents_mol] = 0.0;
    v[b.pressure_psf] = parent_pressure;
    v[b.volume_ft3] = 0.0;
    s.dvolume_ideal_ft3 = 0.0;
    return;
  }
  v[b.contents_mol] = contents;
  v[b.pressure_psf] = p;
  v[b.volume_ft3] = contents * kGasConstant * t / p;
  s.dvolume_ideal_ft3 = contents * kGasConstant * (t / p - old_t / old_p);
}

// JSBSim's FGGasCell::Calculate; @return the cell's buoyancy (lbs, up).
double step_cell(ModelImpl& m, double* v, const GasCell& c, double dt_s, double air_t_r, double air_p_psf,
                 double air_rho_slug_ft3, double g_ft_s2) {
  GasCellState& s = m.gas[static_cast<std::size_t>(c.slot)];
  const double old_t = v[c.temp_r], old_p = v[c.pressure_psf];
  double ballonets_volume = 0.0, ballonets_heat = 0.0;
  for (const GasCell& b : c.ballonets) {
    ballonets_volume += v[b.volume_ft3];
    ballonets_heat += m.gas[static_cast<std::size_t>(b.slot)].heat_flow;
  }
  double contents = v[c.contents_mol];
  double t = air_t_r;
  if (!c.heat.empty()) {
    const double du = sum_heat(c, v, &m.rng);
    // dt is in the volume change already (adiabatic expansion)
    if (contents > 0.0) t = old_t + (du * dt_s - old_p * s.dvolume_ideal_ft3 - ballonets_heat) / (c.cv * contents * kGasConstant);
  }
  const double ceiling = air_p_psf + c.max_overpressure_psf;
  const double ideal = contents * kGasConstant * t / (c.max_volume_ft3 - ballonets_volume);
  double p = ideal > ceiling ? ceiling : std::max(ideal, air_p_psf);
  const double valve_open = v[c.valve_open];
  if (c.valve_coefficient_ft4_s_slug > 0.0 && valve_open > 0.0) {
    // the gas's overpressure at the top of the cell drives the gas out (JSBSim's formula)
    const double height_ft = 2.0 * c.z_radius_ft + c.z_width_ft;
    const double gas_volume_ft3 = contents * kGasConstant * t / p;
    const double gas_density = contents * c.molar_mass_slug_mol / gas_volume_ft3;
    const double dp = p + height_ft * g_ft_s2 * (air_rho_slug_ft3 - gas_density) - air_p_psf;
    const double valved_ft3 = valve_open * c.valve_coefficient_ft4_s_slug * dp * dt_s;
    contents = std::max(0.0, contents - p * valved_ft3 / (kGasConstant * t));
  }
  v[c.temp_r] = t;
  v[c.pressure_psf] = p;
  v[c.contents_mol] = contents;
  ballonets_volume = 0.0;
  double mass = 0.0;
  for (const GasCell& b : c.ballonets) {
    step_ballonet(m, v, b, c, dt_s, air_p_psf);
    ballonets_volume += v[b.volume_ft3];
    GasCellState& bs = m.gas[static_cast<std::size_t>(b.slot)];
    bs.mass_slug = v[b.contents_mol] * b.molar_mass_slug_mol;
    bs.made = true;
  }
  // the relief valve: whatever exceeds the overpressure is let out at once
  if (contents * kGasConstant * t / (c.max_volume_ft3 - ballonets_volume) > ceiling) {
    contents = ceiling * (c.max_volume_ft3 - ballonets_volume) / (kGasConstant * t);
    v[c.contents_mol] = contents;
  }
  double volume;
  if (contents <= 0.0) {
    v[c.contents_mol] = 0.0;
    v[c.pressure_psf] = air_p_psf;
    volume = ballonets_volume;
    s.dvolume_ideal_ft3 = 0.0;
  } else {
    volume = contents * kGasConstant * t / p + ballonets_volume;
    s.dvolume_ideal_ft3 = contents * kGasConstant * (t / p - old_t / old_p);
    mass = contents * c.molar_mass_slug_mol;
  }
  v[c.volume_ft3] = volume;
  s.mass_slug = mass;
  s.made = true;
  const double buoyancy = volume * air_rho_slug_ft3 * g_ft_s2;
  v[c.buoyancy_lbs] = buoyancy;
  return buoyancy;
}

void make_state(ModelImpl& m, const double* v) {
  const Definition& d = *m.def;
  if (m.gas.size() != static_cast<std::size_t>(d.gas_slots)) m.gas.assign(static_cast<std::size_t>(d.gas_slots), GasCellState{});
  for (const GasCell& c : d.gas_cells) {
    GasCellState& s = m.gas[static_cast<std::size_t>(c.slot)];
    if (!s.made) {
      s.mass_slug = v[c.contents_mol] * c.molar_mass_slug_mol;
      s.made = true;
    }
    for (const GasCell& b : c.ballonets) {
      GasCellState& bs = m.gas[static_cast<std::size_t>(b.slot)];
      if (!bs.made) {
        bs.mass_slug = v[b.contents_mol] * b.molar_mass_slug_mol;
        bs.made = true;
      }
    }
  }
}

}  // namespace

void load_buoyant_forces(Definition& d, const xml::Element& bf) {
  bf.warn_unknown_children({"gas_cell", "property", "documentation", "description"});
  for (const xml::Element& p : bf.children("property")) {
    d.catalog.set_default_value(d.catalog.intern(p.text()), p.number_attribute("value", 0.0));
  }
  int i = 0;
  for (const xml::Element& e : bf.children("gas_cell")) {
    GasCell c;
    load_cell(d, e, "buoyant_forces/gas-cell[" + std::to_string(i++) + "]", nullptr, 0.0, 0.0, c);
    d.gas_cells.push_back(std::move(c));
  }
  if (d.gas_cells.empty()) return;
  const char* const axes[3] = {"x", "y", "z"};
  const char* const moments[3] = {"l", "m", "n"};
  for (int k = 0; k < 3; ++k) {
    d.buoyancy_force_lbs[k] = d.catalog.intern(std::string("forces/fb") + axes[k] + "-buoyancy-lbs");
    d.buoyancy_moment_lbsft[k] = d.catalog.intern(std::string("moments/") + moments[k] + "-buoyancy-lbsft");
  }
}

void buoyant_loads(ModelImpl& m, double* v, double dt_s, bool advance, Eigen::Vector3d& f_lbs, Eigen::Vector3d& m_lbsft) {
  using CP = CoreProperty;
  const Definition& d = *m.def;
  make_state(m, v);
  const double air_t = v[index(CP::AtmosphereTR)], air_p = v[index(CP::AtmospherePPsf)];
  const double air_rho = v[index(CP::AtmosphereRhoSlugsFt3)];
  const double g_ft_s2 = m.gravitation_at_state().norm() * (1.0 / units::kFtToM);
  const Eigen::Vector3d up_body = m.R_ned_from_body.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
  const Eigen::Vector3d& cg_in = m.mass.cg_in;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), mom = Eigen::Vector3d::Zero();
  for (const GasCell& c : d.gas_cells) {
    const double buoyancy = advance ? step_cell(m, v, c, dt_s, air_t, air_p, air_rho, g_ft_s2)
                                    : v[c.volume_ft3] * air_rho * g_ft_s2;
    const Eigen::Vector3d fb = up_body * buoyancy;
    f += fb;
    mom += structural_to_body_ft(c.location_in - cg_in).cross(fb);
  }
  for (int k = 0; k < 3; ++k) {
    v[d.buoyancy_force_lbs[k]] = f[k];
    v[d.buoyancy_moment_lbsft[k]] = mom[k];
  }
  f_lbs += f;
  m_lbsft += mom;
}

void gas_mass_points(ModelImpl& m, const double* v, std::vector<std::pair<double, Eigen::Vector3d>>& points,
                     Eigen::Vector3d& own_inertia_slug_ft2) {
  make_state(m, v);
  points.clear();
  constexpr double kSlugToLbs = units::kStandardGravityMPerS2 / units::kFtToM;
  const auto add = [&](const GasCell& c) {
    const double mass = m.gas[static_cast<std::size_t>(c.slot)].mass_slug;
    points.emplace_back(mass * kSlugToLbs, c.location_in);
    own_inertia_slug_ft2 += c.inertia_per_slug_ft2 * mass;
  };
  for (const GasCell& c : m.def->gas_cells) {
    add(c);
    for (const GasCell& b : c.ballonets) add(b);
  }
}

}  // namespace fdm::internal
