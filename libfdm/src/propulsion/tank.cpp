// Tanks (<tank type="FUEL|OXIDIZER">): loading. Draining is done by Propulsion::run().
#include <algorithm>
#include <cmath>
#include <utility>

#include "propulsion/propulsion.hpp"
#include "propulsion/propulsion_impl.hpp"

namespace fdm::internal {

namespace {

// JSBSim's densities of the fuels a tank's <type> element may name, lbs/gal.
double fuel_density_lbs_gal(const std::string& name, bool& known) {
  static const std::pair<const char*, double> kFuels[] = {
      {"AVGAS", 6.02}, {"JET-A", 6.74},    {"JET-A1", 6.74}, {"JET-B", 6.48}, {"JP-1", 6.76},
      {"JP-2", 6.38},  {"JP-3", 6.34},     {"JP-4", 6.48},   {"JP-5", 6.81},  {"JP-6", 6.55},
      {"JP-7", 6.61},  {"JP-8", 6.66},     {"JP-8+100", 6.66}, {"RP-1", 6.73}, {"T-1", 6.88},
      {"ETHANOL", 6.58}, {"HYDRAZINE", 8.61}, {"F-34", 6.66}, {"F-35", 6.74}, {"F-40", 6.48},
      {"F-44", 6.81},  {"AVTAG", 6.48},    {"AVCAT", 6.81}};
  for (const auto& f : kFuels) {
    if (name == f.first) {
      known = true;
      return f.second;
    }
  }
  known = false;
  return 6.6;  // JSBSim's value for a name it does not know
}

// <grain_config type="CYLINDRICAL|ENDBURNING|FUNCTION"> of a solid propellant "tank": checked as
// JSBSim checks it (its inertia is not modelled here: the tank is a point mass, as any tank).
void check_grain(const xml::Element& tank, const xml::Element& g, TankDef& t) {
  const double radius_in = t.radius_in;
  g.warn_unknown_children({"length", "bore_diameter", "ixx", "iyy", "izz", "documentation", "description"});
  const std::string type = g.attribute("type");
  if (type == "CYLINDRICAL") {
    const double bore_in = g.child_number("bore_diameter", "IN", 0.0);
    if (!(radius_in > 0.5 * bore_in)) {
      g.fail("<grain_config type=\"CYLINDRICAL\">: the bore diameter must be smaller than the grain's "
             "(twice the tank's <radius>)");
    }
    if (!(g.child_number("length", "IN", 0.0) > 0.0)) g.fail("<grain_config>: <length> must be positive");
    t.grain = TankDef::Grain::Cylindrical;
    t.grain_length_in = g.child_number("length", "IN", 0.0);
    t.grain_volume_in3 = units::kPi * t.grain_length_in * (radius_in * radius_in - 0.25 * bore_in * bore_in);
  } else if (type == "ENDBURNING") {
    if (!(g.child_number("length", "IN", 0.0) > 0.0)) g.fail("<grain_config>: <length> must be positive");
    if (!(radius_in > 0.0)) tank.fail("an ENDBURNING grain needs the tank's <radius>");
    t.grain = TankDef::Grain::EndBurning;
    t.grain_length_in = g.child_number("length", "IN", 0.0);
    t.grain_volume_in3 = units::kPi * t.grain_length_in * radius_in * radius_in;
  } else if (type == "FUNCTION") {
    for (const char* axis : {"ixx", "iyy", "izz"}) {
      if (!g.child(axis)) g.fail(std::string("<grain_config type=\"FUNCTION\"> needs <") + axis + ">");
    }
    g.warn("<grain_config type=\"FUNCTION\">: the grain's inertia functions are not evaluated; the grain is a point mass");
    t.grain = TankDef::Grain::Function;
  } else {
    g.fail("unknown grain type '" + type + "' (JSBSim knows CYLINDRICAL, ENDBURNING and FUNCTION)");
  }
}

}  // namespace

void load_tank(const xml::Element& e, TankDef& t) {
  e.warn_unknown_children({"location", "drain_location", "radius", "capacity", "contents",
                           "unusable", "unusable-volume", "standpipe", "priority", "density",
                           "temperature", "type", "inertia_factor", "grain_config",
                           "documentation", "description"});
  const std::string type = e.attribute("type", "FUEL");
  if (type == "FUEL") {
    t.oxidizer = false;
  } else if (type == "OXIDIZER") {
    t.oxidizer = true;
  } else {
    e.fail("tank type '" + type + "' is not supported (expected FUEL or OXIDIZER)");
  }
  t.location_in = e.required_child("location").triplet("IN");
  if (xml::Element d = e.child("drain_location")) {
    t.drain_location_in = d.triplet("IN");
  } else {
    t.drain_location_in = t.location_in;
  }
  t.capacity_lbs = e.required_child_number("capacity", "LBS");
  t.initial_contents_lbs = e.child_number("contents", "LBS", 0.0);
  t.unusable_lbs = e.child_number("unusable", "LBS", 0.0);
  t.standpipe_lbs = e.child_number("standpipe", "LBS", 0.0);
  t.radius_in = e.child_number("radius", "IN", 0.0);
  t.initial_priority = e.child_number("priority", "", 1.0);
  if (xml::Element d = e.child("density")) {
    const std::string unit = d.attribute("unit");
    if (!unit.empty() && unit != "LBS/GAL") d.fail("density unit '" + unit + "' is not supported (expected LBS/GAL)");
    t.density_lbs_gal = d.number();
  }
  // A named fuel (<type>JET-A</type>) sets the density, over <density>, as in JSBSim
  if (xml::Element ft = e.child("type")) {
    bool known = false;
    t.density_lbs_gal = fuel_density_lbs_gal(ft.text(), known);
    if (!known) ft.warn("unknown fuel type '" + ft.text() + "': JSBSim's default density 6.6 lbs/gal is used");
  }
  // JSBSim's unusable fuel is a volume (<unusable-volume>, GAL; property unusable-volume-gal);
  // <unusable> in LBS (which JSBSim does not read) is kept as the same thing by weight
  if (xml::Element u = e.child("unusable-volume")) {
    const double gal = u.number("GAL");
    if (e.child("unusable")) u.fail("give <unusable-volume> or <unusable>, not both");
    t.unusable_lbs = gal * t.density_lbs_gal;
  }
  t.inertia_factor = e.child_number("inertia_factor", "", 1.0);
  if (xml::Element g = e.child("grain_config")) check_grain(e, g, t);
  if (xml::Element temp = e.child("temperature")) {
    t.has_temperature = true;
    t.temperature_degc = temp.number(temp.has_attribute("unit") ? "DEGC" : "");
    if (!temp.has_attribute("unit")) t.temperature_degc = (t.temperature_degc - 32.0) * 5.0 / 9.0;  // JSBSim: degF
  }
  if (!(t.capacity_lbs > 0.0)) e.required_child("capacity").fail("<capacity> must be positive");
  if (t.initial_contents_lbs < 0.0) e.required_child("contents").fail("<contents> must not be negative");
  if (t.initial_contents_lbs > t.capacity_lbs) {
    e.required_child("contents").warn("<contents> exceeds <capacity>: the tank is filled to its capacity");
    t.initial_contents_lbs = t.capacity_lbs;
  }
  if (t.unusable_lbs < 0.0 || t.unusable_lbs >= t.capacity_lbs) {
    xml::Element u = e.child("unusable-volume");
    if (!u) u = e.required_child("unusable");
    u.fail("the unusable fuel must be at least 0 and below <capacity> (JSBSim refuses such a tank)");
  }
  if (!(t.density_lbs_gal > 0.0)) e.required_child("density").fail("<density> must be positive");
  if (t.initial_priority < 0.0) e.required_child("priority").fail("<priority> must not be negative");
}

void tank_drain(double* v, const TankDef& t, double used_lbs) {
  const double unusable = v[t.unusable_gal] * t.density_lbs_gal;
  double& contents = v[t.contents];
  if (contents - used_lbs >= unusable) {
    contents -= used_lbs;
  } else if (contents > unusable) {
    contents = unusable;
  }
}

double tank_fill(double* v, const TankDef& t, double amount_lbs) {
  double& contents = v[t.contents];
  contents += amount_lbs;
  if (contents > t.capacity_lbs) {
    const double overage = contents - t.capacity_lbs;
    contents = t.capacity_lbs;
    return overage;
  }
  return 0.0;
}

void refuel_and_dump(const PropulsionData& d, double* v, double dt_s) {
  if (v[d.refuel] != 0.0) {
    // equally into every tank (fuel or oxidizer) below 99.99 % full
    int not_full = 0;
    for (const TankDef& t : d.tanks) not_full += 100.0 * v[t.contents] / t.capacity_lbs < 99.99 ? 1 : 0;
    if (not_full > 0) {
      const double each = d.refuel_rate_lbs_min / 60.0 * dt_s / not_full;
      for (const TankDef& t : d.tanks) {
        if (100.0 * v[t.contents] / t.capacity_lbs < 99.99) tank_fill(v, t, each);
      }
    }
  }
  if (v[d.fuel_dump] != 0.0) {
    // equally out of every tank above its standpipe
    int dumping = 0;
    for (const TankDef& t : d.tanks) dumping += v[t.contents] > t.standpipe_lbs ? 1 : 0;
    if (dumping > 0) {
      const double each = d.dump_rate_lbs_min / 60.0 * dt_s / dumping;
      for (const TankDef& t : d.tanks) {
        if (v[t.contents] > t.standpipe_lbs) tank_drain(v, t, each);
      }
    }
  }
}

Eigen::Vector3d Propulsion::tank_local_inertia_slug_ft2(const double* v, int i) const {
  if (i < 0 || i >= tank_count()) return Eigen::Vector3d::Zero();
  const TankDef& t = data_->tanks[static_cast<std::size_t>(i)];
  constexpr double kSlugPerLb = 1.0 / 32.174049;  // JSBSim's lbtoslug
  const double contents = std::max(0.0, v[t.contents]);
  const double mass = contents * kSlugPerLb;
  const double r2 = t.radius_in * t.radius_in;
  switch (t.grain) {
    case TankDef::Grain::None: {
      if (!(t.radius_in > 0.0)) return Eigen::Vector3d::Zero();
      const double j = mass * t.inertia_factor * 0.4 * r2 / 144.0;  // a liquid "snowball"
      return Eigen::Vector3d(j, j, j);
    }
    case TankDef::Grain::Cylindrical: {
      // the propellant left fills the outside of the grain: the bore grows as it burns
      const double volume = contents / t.capacity_lbs * t.grain_volume_in3;
      const double inner2 = std::max(0.0, r2 - volume / (units::kPi * t.grain_length_in));
      const double sum = (r2 + inner2) / 144.0;
      const double jyy = mass * (3.0 * sum + t.grain_length_in * t.grain_length_in / 144.0) / 12.0;
      return Eigen::Vector3d(0.5 * mass * sum, jyy, jyy);
    }
    case TankDef::Grain::EndBurning: {
      // a solid cylinder that shortens as it burns
      const double length = contents / t.capacity_lbs * t.grain_volume_in3 / (units::kPi * r2);
      const double jyy = mass * (3.0 * r2 + length * length) / (144.0 * 12.0);
      return Eigen::Vector3d(0.5 * mass * r2 / 144.0, jyy, jyy);
    }
    case TankDef::Grain::Function:
      break;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace fdm::internal
