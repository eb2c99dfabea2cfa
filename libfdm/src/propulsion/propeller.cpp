// Propeller (<propeller>) loading and aerodynamics, and the internal lookup tables thrusters and
// engines use.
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
constexpr double kStationaryRps = 0.1;             // below it, JSBSim's stationary-propeller torque

// Index i with v[i] <= x < v[i+1], clamped to [0, n-2]; fraction in [0, 1]. A NaN reads the
// first breakpoint. The breakpoints strictly increase (checked at load).
inline void bracket_axis(const std::vector<double>& v, double x, std::size_t& i, double& f) {
  const std::size_t n = v.size();
  if (n < 2 || !(x > v.front())) {
    i = 0;
    f = 0.0;
    return;
  }
  if (x >= v.back()) {
    i = n - 2;
    f = 1.0;
    return;
  }
  // The i that std::upper_bound gives (the last breakpoint not above x), found by a guess that
  // is right for evenly spaced breakpoints and a short walk to it otherwise: propeller and
  // mixture tables have a few tens of rows at most. Exact whatever the guess, as the walk stops
  // only at v[i] <= x < v[i+1], which one i meets; it stays inside as v.front() < x < v.back().
  std::size_t k = static_cast<std::size_t>((x - v.front()) / (v.back() - v.front()) *
                                           static_cast<double>(n - 1));
  if (k > n - 2) k = n - 2;
  while (k > 0 && x < v[k]) --k;
  while (!(x < v[k + 1])) ++k;
  i = k;
  const double span = v[i + 1] - v[i];
  f = span > 0.0 ? (x - v[i]) / span : 0.0;
}

// bracket_axis's i and f for x, found from the interval `hint` when x lies in it inside the
// breakpoints (rows[hint] <= x < rows[hint + 1], x above the first): false otherwise (NaN,
// out-of-range hint included), and then i and f are not set.
inline bool hinted_axis(const std::vector<double>& v, double x, double hint, std::size_t& i, double& f) {
  const std::size_t n = v.size();
  if (n < 2 || !(hint >= 0.0 && hint < static_cast<double>(n - 1))) return false;
  const std::size_t k = static_cast<std::size_t>(hint);
  if (!(v[k] <= x && x < v[k + 1] && x > v.front())) return false;
  i = k;
  f = (x - v[k]) / (v[k + 1] - v[k]);  // the span is positive: breakpoints strictly increase
  return true;
}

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

LookupTable::Bracket LookupTable::bracket(double r, double c) const {
  Bracket b;
  bracket_axis(rows, r, b.i, b.fr);
  if (rows.size() == 1) b.i = 0, b.fr = 0.0;
  b.i1 = rows.size() == 1 ? b.i : b.i + 1;
  if (!cols.empty()) {
    bracket_axis(cols, c, b.j, b.fc);
    if (cols.size() == 1) b.j = 0, b.fc = 0.0;
    b.j1 = cols.size() == 1 ? b.j : b.j + 1;
  }
  return b;
}

double LookupTable::interpolate(const Bracket& b) const {
  if (cols.empty()) {
    if (rows.size() == 1) return data[0];
    return data[b.i] + b.fr * (data[b.i1] - data[b.i]);
  }
  const std::size_t nc = cols.size();
  const double* lo = data.data() + b.i * nc;
  const double* hi = data.data() + b.i1 * nc;
  const double a = lo[b.j] + b.fc * (lo[b.j1] - lo[b.j]);
  const double c = hi[b.j] + b.fc * (hi[b.j1] - hi[b.j]);
  return a + b.fr * (c - a);
}

double LookupTable::lookup(double r, double c) const {
  if (rows.empty()) return 0.0;
  return interpolate(bracket(r, c));
}

double LookupTable::lookup_from(double r, double& row_hint) const {
  std::size_t i;
  double f;
  if (cols.empty() && hinted_axis(rows, r, row_hint, i, f)) return data[i] + f * (data[i + 1] - data[i]);
  if (rows.empty()) return 0.0;
  const Bracket b = bracket(r);
  row_hint = static_cast<double>(b.i);
  return interpolate(b);
}

LookupTable::Bracket LookupTable::bracket_from(double r, double c, double& row_hint) const {
  Bracket b;
  if (hinted_axis(rows, r, row_hint, b.i, b.fr)) {
    b.i1 = b.i + 1;
    if (!cols.empty()) {
      bracket_axis(cols, c, b.j, b.fc);
      if (cols.size() == 1) b.j = 0, b.fc = 0.0;
      b.j1 = cols.size() == 1 ? b.j : b.j + 1;
    }
    return b;
  }
  b = bracket(r, c);
  row_hint = static_cast<double>(b.i);
  return b;
}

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
}

PropOutput propeller_loads(const PropellerSpec& s, double rho, double a_fps, double v_axial_fps,
                           double rpm, double pitch_deg, bool torque_only, double* j_row) {
  PropOutput o;
  const double n = std::max(rpm, 0.0) / 60.0;
  const double d = s.diameter_ft;
  o.j = n > 0.01 ? v_axial_fps / (n * d) : (v_axial_fps > 0.0 ? 1000.0 : 0.0);
  if (torque_only) {
    o.cp = s.c_power.lookup(o.j, pitch_deg) * s.cp_factor;
  } else if (s.shared_ct_cp_breakpoints) {
    // one bracketing for both tables (exactly what two lookups give)
    const LookupTable::Bracket b =
        j_row ? s.c_thrust.bracket_from(o.j, pitch_deg, *j_row) : s.c_thrust.bracket(o.j, pitch_deg);
    o.ct = s.c_thrust.interpolate(b) * s.ct_factor;
    o.cp = s.c_power.interpolate(b) * s.cp_factor;
  } else {
    o.ct = s.c_thrust.lookup(o.j, pitch_deg) * s.ct_factor;
    o.cp = s.c_power.lookup(o.j, pitch_deg) * s.cp_factor;
  }
  const double tip = units::kPi * n * d;
  o.tip_mach = a_fps > 0.0 ? std::sqrt(v_axial_fps * v_axial_fps + tip * tip) / a_fps : 0.0;
  if (torque_only) {
    if (!s.cp_mach.empty()) o.cp *= s.cp_mach.lookup(o.tip_mach);
  } else if (s.shared_mach_breakpoints) {
    const LookupTable::Bracket b = s.ct_mach.bracket(o.tip_mach);
    o.ct *= s.ct_mach.interpolate(b);
    o.cp *= s.cp_mach.interpolate(b);
  } else {
    if (!s.ct_mach.empty()) o.ct *= s.ct_mach.lookup(o.tip_mach);
    if (!s.cp_mach.empty()) o.cp *= s.cp_mach.lookup(o.tip_mach);
  }
  const double n2 = n * n, d4 = d * d * d * d;
  if (!torque_only) o.thrust_lbs = o.ct * rho * n2 * d4;
  o.power_ftlbps = o.cp * rho * n2 * n * d4 * d;
  // torque = P / omega = CP rho n^2 D^5 / (2 pi): finite at n = 0
  o.torque_lbsft = o.cp * rho * n2 * d4 * d / (2.0 * units::kPi);
  if (n <= kStationaryRps) {
    // JSBSim's estimate for a (nearly) stationary propeller, so that the airflow can start it
    // windmilling: the blades (area D^2 / 32 per blade) at a lift coefficient
    // min((90 - blade angle) / 20, 1.5) give an absorbed power of -0.2 pi * 0.19 CL A D rho V|V|,
    // applied over an angular speed of at least 1 rad/s
    const double cl = std::min((90.0 - pitch_deg) / 20.0, 1.5);
    const double blade_area_ft2 = d * d / 32.0 * s.blades;
    const double drive = blade_area_ft2 * d * std::fabs(v_axial_fps) * v_axial_fps * rho * 0.19 * cl;
    o.power_ftlbps = -0.2 * units::kPi * drive;
    o.torque_lbsft = o.power_ftlbps / std::max(2.0 * units::kPi * n, 1.0);
  }
  return o;
}

}  // namespace fdm::internal
