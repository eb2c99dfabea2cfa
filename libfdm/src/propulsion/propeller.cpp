// Propeller (<propeller>) loading and aerodynamics, and the internal lookup tables thrusters and
// engines use. propeller_loads and the table lookups are inline in propulsion_impl.hpp (the
// step calls them); this file parses the tables and the propeller.
//
// Semantics (JSBSim's propeller): advance ratio J = V / (n D) with V the airspeed along the
// thrust axis and n the propeller speed in rev/s; thrust T = CT(J[, blade angle]) rho n^2 D^4,
// absorbed power P = CP(J[, blade angle]) rho n^3 D^5, each coefficient scaled by ct_factor /
// cp_factor and by the CT_MACH / CP_MACH tables of the helical tip Mach number
// sqrt(V^2 + (pi n D)^2) / a.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "propulsion/propulsion_impl.hpp"
#include "fdm/units.hpp"

namespace fdm::internal {

namespace {

constexpr double kMinPropellerIxxSlugFt2 = 0.001;  // JSBSim's floor on a propeller's <ixx>

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::vector<std::vector<double>> split_lines(const xml::Element& data) {
  std::vector<std::vector<double>> lines;
  std::istringstream in(data.text());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w;
    std::vector<double> nums;
    while (words >> w) {
      auto n = xml::parse_number(w);
      if (!n) data.fail("<tableData>: expected numbers, found '" + w + "'");
      nums.push_back(*n);
    }
    if (!nums.empty()) lines.push_back(std::move(nums));
  }
  return lines;
}

void check_increasing(const std::vector<double>& v, const xml::Element& where, const char* what) {
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (!(v[k] > v[k - 1])) {
      where.fail(std::string("<tableData>: ") + what + " breakpoints must increase (" +
                 std::to_string(v[k - 1]) + " then " + std::to_string(v[k]) + ")");
    }
  }
}

}  // namespace

bool LookupTable::same_breakpoints(const LookupTable& other) const {
  return same_bits(rows, other.rows) && same_bits(cols, other.cols);
}

LookupTable parse_lookup_table(const xml::Element& table) {
  const xml::Element data = table.required_child("tableData");
  if (data.next_sibling("tableData")) table.fail("3-D tables are not supported here");
  const auto vars = table.children("independentVar");
  const auto lines = split_lines(data);
  if (lines.empty()) data.fail("<tableData> is empty");
  LookupTable t;
  bool two_d;
  if (vars.size() >= 2) {
    two_d = true;
  } else if (vars.size() == 1) {
    two_d = false;
  } else {
    two_d = lines.size() >= 2 && lines[0].size() + 1 == lines[1].size() && lines[1].size() != 2;
    if (!two_d && lines.size() >= 2 && lines[0].size() == 1 && lines[1].size() == 2) two_d = true;
  }
  if (!two_d) {
    for (const auto& l : lines) {
      if (l.size() != 2) data.fail("<tableData>: a 1-D table needs two numbers per line (breakpoint, value)");
      t.rows.push_back(l[0]);
      t.data.push_back(l[1]);
    }
    check_increasing(t.rows, data, "row");
    return t;
  }
  t.cols = lines[0];
  if (lines.size() < 2) data.fail("<tableData>: a 2-D table needs a column line and at least one row");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].size() != t.cols.size() + 1) {
      data.fail("<tableData>: row " + std::to_string(k) + " has " + std::to_string(lines[k].size()) +
                " numbers, expected " + std::to_string(t.cols.size() + 1));
    }
    t.rows.push_back(lines[k][0]);
    t.data.insert(t.data.end(), lines[k].begin() + 1, lines[k].end());
  }
  check_increasing(t.rows, data, "row");
  check_increasing(t.cols, data, "column");
  return t;
}

void load_propeller(const xml::Element& e, PropellerSpec& s) {
  e.warn_unknown_children({"ixx", "diameter", "numblades", "gearratio", "minpitch", "maxpitch",
                           "minrpm", "maxrpm", "constspeed", "reversepitch", "p_factor", "sense",
                           "table", "ct_factor", "cp_factor", "feathered", "documentation",
                           "description", "location", "orientation", "function"});
  s.ixx_slugft2 = e.required_child_number("ixx", "SLUG*FT2");
  s.diameter_ft = e.required_child_number("diameter", "FT");
  s.blades = static_cast<int>(e.child_number("numblades", "", 2.0));
  s.gear_ratio = e.child_number("gearratio", "", 1.0);
  s.min_pitch_deg = e.child_number("minpitch", "DEG", 0.0);
  s.max_pitch_deg = e.child_number("maxpitch", "DEG", s.min_pitch_deg);
  s.min_rpm = e.child_number("minrpm", "", 0.0);
  s.max_rpm = e.child_number("maxrpm", "", 0.0);
  s.constant_speed = e.child_number("constspeed", "", 0.0) != 0.0;
  s.ct_factor = e.child_number("ct_factor", "", 1.0);
  s.cp_factor = e.child_number("cp_factor", "", 1.0);
  // JSBSim fixes the gyroscopic moment's sign only for version > 1.0 (e.g. version="1.1")
  s.legacy_gyro_sign = !(e.number_attribute("version", 1.0) > 1.0);
  if (!(s.ixx_slugft2 > 0.0)) e.required_child("ixx").fail("<ixx> must be positive");
  if (s.ixx_slugft2 < kMinPropellerIxxSlugFt2) {
    // JSBSim raises a smaller polar moment to 0.001 slug*ft2 (checked with the 2020.3 binary: a
    // 10 in propeller of 0.0001 and of 0.0005 slug*ft2 gives the same gyroscopic moment,
    // 0.001 * omega); so do we, so that small propellers fly (spin up, precess) as in JSBSim
    e.required_child("ixx").warn("<ixx> " + std::to_string(s.ixx_slugft2) +
                                 " slug*ft2 is below JSBSim's minimum; 0.001 slug*ft2 is used, as JSBSim does");
    s.ixx_slugft2 = kMinPropellerIxxSlugFt2;
  }
  if (!(s.diameter_ft > 0.0)) e.required_child("diameter").fail("<diameter> must be positive");
  if (!(s.gear_ratio > 0.0)) e.required_child("gearratio").fail("<gearratio> must be positive");
  if (s.max_pitch_deg < s.min_pitch_deg) e.required_child("maxpitch").fail("<maxpitch> is below <minpitch>");
  s.variable_pitch = s.max_pitch_deg > s.min_pitch_deg;
  if (s.constant_speed && !(s.max_rpm > s.min_rpm)) {
    e.fail("a constant-speed propeller (<constspeed>) needs <minrpm> below <maxrpm>");
  }
  if (!s.constant_speed && s.variable_pitch && s.max_rpm > s.min_rpm && s.min_rpm > 0.0) {
    s.constant_speed = true;  // governor range given: JSBSim governs between minrpm and maxrpm
  }
  s.feather_pitch_deg = s.max_pitch_deg;
  for (const xml::Element& t : e.children("table")) {
    const std::string name = t.attribute("name");
    LookupTable* dst = nullptr;
    if (name == "C_THRUST") dst = &s.c_thrust;
    else if (name == "C_POWER") dst = &s.c_power;
    else if (name == "CT_MACH") dst = &s.ct_mach;
    else if (name == "CP_MACH") dst = &s.cp_mach;
    if (!dst) {
      t.warn("unknown propeller table '" + name + "' ignored (known: C_THRUST, C_POWER, CT_MACH, CP_MACH)");
      continue;
    }
    *dst = parse_lookup_table(t);
    if ((dst == &s.ct_mach || dst == &s.cp_mach) && dst->two_d()) t.fail("table '" + name + "' must be 1-D (helical tip Mach)");
  }
  for (const xml::Element& f : e.children("function")) {
    f.warn("<function> in a propeller is not supported; ignored");
  }
  if (s.c_thrust.empty()) e.fail("<propeller> needs a <table name=\"C_THRUST\">");
  if (s.c_power.empty()) e.fail("<propeller> needs a <table name=\"C_POWER\">");
  s.shared_ct_cp_breakpoints = s.c_thrust.same_breakpoints(s.c_power);
  s.shared_mach_breakpoints = !s.ct_mach.empty() && s.ct_mach.same_breakpoints(s.cp_mach);
  derive_propeller_constants(s);
}

}  // namespace fdm::internal
