// The columns of JSBSim's output groups (see output_columns.hpp). Labels, order and number
// formats are those of JSBSim 2020.3's text and socket writers, checked against the reference
// binary's files (tests/conformance/output_compare_test.cpp).
#include "output/output_columns.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <utility>

#include "fdm/atmosphere.hpp"
#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "log_impl.hpp"
#include "model/definition_impl.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"

namespace fdm::internal {
namespace {

namespace u = fdm::units;
using CP = CoreProperty;
constexpr double kFt = 1.0 / u::kFtToM;
// Pa s -> slug / (ft s) (= lbf s / ft^2)
constexpr double kPaSToSlugFtS = u::kFt2ToM2 / u::kLbfToN;

// The record's source: the model, its state, and values read through Model::property() (which
// computes a deferred output group on first read).
struct Src {
  const Model& model;
  const ModelImpl& m;
  double p(PropertyIndex i) const { return i == kNoProperty ? 0.0 : model.property(i); }
  double c(CP cp) const { return model.property(cp); }
  Eigen::Vector3d c3(CP first) const {
    const PropertyIndex i = index(first);
    return {model.property(i), model.property(i + 1), model.property(i + 2)};
  }
  Eigen::Matrix3d R_eci_from_body() const { return m.x.q_eci_from_body.toRotationMatrix(); }
  Eigen::Matrix3d R_ecef_from_eci() const { return m.R_ecef_from_eci_at(m.time_s); }
  // Inertial acceleration of the CG, ft/s^2. JSBSim 2020.3's "UdotBody_i" columns hold it in
  // ECI components (the reference's values are the centripetal and Coriolis accelerations of
  // level flight in that frame), not in body axes as the label suggests.
  Eigen::Vector3d uvw_idot_ft_s2() const { return m.last_derivative.v_dot * kFt; }
  // Gravitational force in body axes (JSBSim's FGAccelerations::GetWeight), lbf.
  Eigen::Vector3d weight_body_lbf() const {
    return R_eci_from_body().transpose() * m.gravitation_at_state() * (m.mass.mass_kg / u::kLbfToN);
  }
  Eigen::Vector3d velocity_ecef_ft_s() const {
    const Eigen::Vector3d w(0.0, 0.0, m.earth_rate());
    return R_ecef_from_eci() * (m.x.v_eci_m_s - w.cross(m.x.r_eci_m)) * kFt;
  }
  Eigen::Vector3d position_ecef_ft() const { return R_ecef_from_eci() * m.x.r_eci_m * kFt; }
  // Aerodynamic moment about the moment reference point (JSBSim's GetMomentsMRC), lbf ft.
  Eigen::Vector3d aero_moment_mrc() const {
    const Eigen::Vector3d& cg = m.mass.cg_in;
    const Eigen::Vector3d& rp = m.def->aero_rp_in;
    const Eigen::Vector3d r((cg.x() - rp.x()) / 12.0, (rp.y() - cg.y()) / 12.0, (cg.z() - rp.z()) / 12.0);
    return c3(CP::MomentsLAeroLbsft) - r.cross(c3(CP::ForcesFbxAeroLbs));
  }
  Eigen::Vector3d ext_force() const {
    return c3(CP::ForcesFbxTotalLbs) - c3(CP::ForcesFbxAeroLbs) - c3(CP::ForcesFbxPropLbs) - c3(CP::ForcesFbxGearLbs);
  }
  Eigen::Vector3d ext_moment() const {
    return c3(CP::MomentsLTotalLbsft) - c3(CP::MomentsLAeroLbsft) - c3(CP::MomentsLPropLbsft) - c3(CP::MomentsLGearLbsft);
  }
  // JSBSim's wind-axes aerodynamic force (drag, side, lift), lbf.
  Eigen::Vector3d drag_side_lift() const {
    const Eigen::Vector3d fw = c3(CP::ForcesFwxAeroLbs);
    return {-fw.x(), fw.y(), -fw.z()};
  }
  double viscosity_slug_ft_s() const {
    const double t_k = c(CP::AtmosphereTR) * u::kRankineToKelvin;
    return t_k > 0.0 ? sutherland_viscosity_pa_s(t_k) * kPaSToSlugFtS : 0.0;
  }
  // Inertia matrix as JSBSim's J (products of inertia negated off the diagonal), slug ft^2.
  double j(int r, int col) const {
    static constexpr CP kDiag[3] = {CP::InertiaIxxSlugsFt2, CP::InertiaIyySlugsFt2, CP::InertiaIzzSlugsFt2};
    if (r == col) return c(kDiag[r]);
    const int a = std::min(r, col), b = std::max(r, col);
    const CP off = (a == 0 && b == 1) ? CP::InertiaIxySlugsFt2 : (a == 0 ? CP::InertiaIxzSlugsFt2 : CP::InertiaIyzSlugsFt2);
    return -c(off);
  }
  Eigen::Quaterniond q_ecef() const {
    return Eigen::Quaterniond(R_ecef_from_eci()) * m.x.q_eci_from_body;
  }
};

// A quaternion's components as JSBSim writes them: (w, x, y, z) with w >= 0.
Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) {
  const double s = q.w() < 0.0 ? -1.0 : 1.0;
  return {s * q.w(), s * q.x(), s * q.y(), s * q.z()};
}

class Text {
 public:
  Text(std::string& out, std::string delimiter) : out_(out), d_(std::move(delimiter)) {}
  void delim() { out_ += d_; }
  void num(double v, int precision) { append_number(out_, v, precision); }
  // A scalar preceded by the delimiter.
  void put(double v, int precision) {
    delim();
    num(v, precision);
  }
  // FGColumnVector3::Dump: 16 digits, preceded by the delimiter.
  void vec(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v[i], 16);
  }
  void quat(const Eigen::Vector4d& q) {
    for (int i = 0; i < 4; ++i) put(q[i], 16);
  }
  void label(const std::string& s) {
    delim();
    out_ += s;
  }
  std::string& out() { return out_; }

 private:
  std::string& out_;
  const std::string d_;
};

PropertyIndex find(const Model& model, const std::string& name) { return model.find_property(name); }

// "stem[i]/" (no index for 0, as canonical names), built with += (GCC 12 gives a false
// -Wrestrict warning for "[" + std::string&&).
std::string indexed_base(const char* stem, std::size_t i) {
  std::string s = stem;
  if (i != 0) {
    s += '[';
    s += std::to_string(i);
    s += ']';
  }
  s += '/';
  return s;
}

std::string engine_suffix(int i) {
  std::string s = " (engine ";
  s += std::to_string(i);
  s += ')';
  return s;
}

// The engine and thruster columns of the propulsion group, from the aircraft file's
// <propulsion> (element names and name= attributes, as JSBSim labels them).
void propulsion_columns(const Model& model, ColumnLayout& L) {
  const Definition& d = model.definition().impl();
  xml::Document doc = xml::load_file(d.file), section_doc;
  xml::Element prop = doc.root().child("propulsion");
  if (!prop) return;
  if (prop.has_attribute("file")) {  // <propulsion file="..."/>: the section in its own file
    std::filesystem::path f = d.aircraft_dir / prop.attribute("file");
    if (f.extension() != ".xml") f += ".xml";
    section_doc = xml::load_file(f);
    prop = section_doc.root();
  }
  const EngineFileResolver resolve = make_engine_file_resolver(d.aircraft_dir, d.root_dir);
  auto root_of = [&](const xml::Element& ref, xml::Document& holder) -> xml::Element {
    if (!ref.has_attribute("file")) return ref;
    holder = xml::load_file(resolve(ref.attribute("file"), ref));
    return holder.root();
  };
  int n = 0;
  for (const xml::Element& e : prop.children("engine")) {
    const std::string base = indexed_base("propulsion/engine", static_cast<std::size_t>(n));
    auto col = [&](const std::string& label, const std::string& property, double scale = 1.0) {
      NamedColumn c{label, find(model, base + property), 6, false, scale};
      L.propulsion.push_back(c);
    };
    xml::Document engine_doc;
    const xml::Element engine = root_of(e, engine_doc);
    const std::string kind = engine.name();
    const std::string name = engine.attribute("name");
    const std::string sfx = engine_suffix(n);
    if (kind == "piston_engine") {
      col(name + " Power Available (engine " + std::to_string(n) + " in ft-lbs/sec)", "power-hp", 550.0);
      col(name + " HP" + sfx, "power-hp");
      col(name + " equivalent ratio" + sfx, "equivalent-ratio");
      col(name + " MAP (engine " + std::to_string(n) + " in inHg)", "map-inhg");
    } else if (kind == "electric_engine") {
      col(name + " HP" + sfx, "power-hp");
    } else if (kind == "turbine_engine" || kind == "turboprop_engine") {
      // JSBSim's turbine labels: <name>_N1[n], <name>_N2[n] (the turboprop's are taken to be the
      // same: not checked against the reference, which flies no turboprop of ours)
      std::string idx = "[";
      idx += std::to_string(n);
      idx += ']';
      col(name + "_N1" + idx, "n1");
      col(name + "_N2" + idx, "n2");
    }
    // (rocket and other engines: no engine columns; JSBSim writes some, see the docs)
    if (const xml::Element t = e.child("thruster")) {
      xml::Document thruster_doc;
      const xml::Element thruster = root_of(t, thruster_doc);
      const std::string tname = thruster.attribute("name");
      if (thruster.name() == "propeller") {
        // JSBSim's column is the propeller's torque on the aircraft (negative for a right-hand
        // propeller); libfdm publishes its magnitude as propeller-torque-ftlb.
        col(tname + " Torque" + sfx, "propeller-torque-ftlb", -1.0);
        col(tname + " PFactor Pitch" + sfx, "propeller-pfactor-pitch");
        col(tname + " PFactor Yaw" + sfx, "propeller-pfactor-yaw");
        col(tname + " Thrust (engine " + std::to_string(n) + " in lbs)", "thrust-lbs");
        // JSBSim adds a Pitch column for a variable-pitch propeller (minpitch != maxpitch)
        if (model.find_property(base + "blade-angle") != kNoProperty && thruster.child("minpitch") &&
            thruster.child("maxpitch") && thruster.child_number("minpitch", "", 0.0) != thruster.child_number("maxpitch", "", 0.0)) {
          col(tname + " Pitch" + sfx, "blade-angle");
        }
        col(tname + " RPM" + sfx, "propeller-rpm");
      } else {
        col(tname + " Thrust (engine " + std::to_string(n) + " in lbs)", "thrust-lbs");
      }
    }
    ++n;
  }
  L.has_engines = n > 0;
  int tank = 0;
  for (const xml::Element& t : prop.children("tank")) {
    (void)t;
    const std::string p = indexed_base("propulsion/tank", static_cast<std::size_t>(tank)) + "contents-lbs";
    L.propulsion.push_back({"Fuel Tank " + std::to_string(tank), find(model, p), 6, false, 1.0});
    ++tank;
  }
}

void ground_columns(const Model& model, ColumnLayout& L) {
  const Definition& d = model.definition().impl();
  for (std::size_t i = 0; i < d.contacts.size(); ++i) {
    const Contact& c = d.contacts[i];
    const std::string base = indexed_base("gear/unit", i);
    auto col = [&](const std::string& label, const std::string& property, int precision, bool boolean = false) {
      L.ground.push_back({c.name + label, find(model, base + property), precision, boolean, 1.0});
    };
    col(" WOW", "WOW", 6, true);
    if (L.ground.back().index == kNoProperty) L.ground.back().index = c.wow;
    col(" stroke (ft)", "compression-ft", 5);
    if (L.ground.back().index == kNoProperty) L.ground.back().index = c.compression_ft;
    col(" stroke velocity (ft/sec)", "compression-velocity-fps", 6);
    col(" compress force (lbs)", "strut-force-lbs", 10);
    if (!c.bogey) continue;
    col(" wheel side force (lbs)", "side-force-lbs", 10);
    col(" wheel roll force (lbs)", "rolling-force-lbs", 10);
    col(" body X force (lbs)", "body-x-force-lbs", 10);
    col(" body Y force (lbs)", "body-y-force-lbs", 10);
    col(" wheel velocity vec X (ft/sec)", "wheel-velocity-x-fps", 6);
    col(" wheel velocity vec Y (ft/sec)", "wheel-velocity-y-fps", 6);
    col(" wheel rolling velocity (ft/sec)", "wheel-speed-fps", 6);
    col(" wheel side velocity (ft/sec)", "side-velocity-fps", 6);
    col(" wheel slip (deg)", "slip-angle-deg", 6);
  }
}

}  // namespace

void append_number(std::string& out, double v, int precision, int width) {
  // std::to_chars in general format with a precision writes what printf's %.*g writes (the C++
  // standard defines it so), which is what a C++ stream with that precision writes; several
  // times faster than snprintf.
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  const std::size_t n = r.ec == std::errc() ? static_cast<std::size_t>(r.ptr - buf) : 0;
  if (width > 0 && n < static_cast<std::size_t>(width)) out.append(static_cast<std::size_t>(width) - n, ' ');
  out.append(buf, n);
}

ColumnLayout make_layout(const OutputDirective& directive, const Model& model) {
  ColumnLayout L;
  L.groups = directive.groups;
  auto f = [&](const char* n) { return model.find_property(n); };
  L.da_cmd = f("fcs/aileron-cmd-norm");
  L.de_cmd = f("fcs/elevator-cmd-norm");
  L.dr_cmd = f("fcs/rudder-cmd-norm");
  L.df_cmd = f("fcs/flap-cmd-norm");
  L.dal_deg = f("fcs/left-aileron-pos-deg");
  L.dar_deg = f("fcs/right-aileron-pos-deg");
  L.de_deg = f("fcs/elevator-pos-deg");
  L.dr_deg = f("fcs/rudder-pos-deg");
  L.df_deg = f("fcs/flap-pos-deg");
  L.dal_rad = f("fcs/left-aileron-pos-rad");
  L.dar_rad = f("fcs/right-aileron-pos-rad");
  L.de_rad = f("fcs/elevator-pos-rad");
  L.dr_rad = f("fcs/rudder-pos-rad");
  L.df_rad = f("fcs/flap-pos-rad");
  for (int i = 0; i < 3; ++i) {
    L.total_gear[i] = index(CP::ForcesFbxGearLbs) + i;
    L.total_gear[3 + i] = index(CP::MomentsLGearLbsft) + i;
  }
  const Definition& d = model.definition().impl();
  if (L.groups & kOutputCoefficients) {
    // JSBSim lists them axis by axis (drag or x, side or y, lift or z, roll, pitch, yaw), each
    // axis's functions in file order.
    auto slot = [](AeroAxis a) {
      switch (a) {
        case AeroAxis::Drag: case AeroAxis::X: case AeroAxis::Axial: return 0;
        case AeroAxis::Side: case AeroAxis::Y: return 1;
        case AeroAxis::Lift: case AeroAxis::Z: case AeroAxis::Normal: return 2;
        case AeroAxis::Roll: return 3;
        case AeroAxis::Pitch: return 4;
        case AeroAxis::Yaw: return 5;
      }
      return 6;
    };
    for (int k = 0; k <= 6; ++k) {
      for (const AeroTerm& t : d.aero_terms) {
        if (slot(t.axis) != k) continue;
        const PropertyIndex o = t.function.output();
        L.coefficients.push_back({o == kNoProperty ? std::string() : model.catalog().name(o), o, 6, false, 1.0});
      }
    }
  }
  if ((L.groups & kOutputFcs) && d.systems) {
    for (const Systems::ComponentOutput& c : d.systems->component_outputs()) {
      L.fcs.push_back({c.name, c.output, 9, false, 1.0});  // (JSBSim writes them with 9 digits)
    }
  }
  if (L.groups & kOutputGroundReactions) ground_columns(model, L);
  if (L.groups & kOutputPropulsion) {
    try {
      propulsion_columns(model, L);
    } catch (const std::exception& e) {
      log(LogLevel::Warning, directive.file + ":" + std::to_string(directive.line) +
                                 ": <propulsion> output group: cannot read the engine files (" + e.what() +
                                 "); its engine columns are left out");
    }
  }
  for (const OutputProperty& p : directive.properties) {
    const PropertyIndex i = model.find_property(p.name);
    if (i == kNoProperty) {
      log(LogLevel::Warning, directive.file + ":" + std::to_string(p.line) + ": no property by the name " + p.name +
                                 " has been defined: it is not written (as JSBSim)");
      continue;
    }
    L.properties.push_back(i);
    const std::string& canonical = model.catalog().name(i);
    L.property_labels.push_back(p.caption.empty() ? "/fdm/jsbsim/" + canonical : p.caption);
    // (JSBSim's socket header names a property by its last path component, e.g. "vc-kts")
    L.property_socket_labels.push_back(p.caption.empty() ? canonical.substr(canonical.rfind('/') + 1) : p.caption);
  }
  return L;
}

std::string text_header(const ColumnLayout& L, const std::string& delimiter) {
  std::string s = "Time";
  Text t(s, delimiter);
  auto labels = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) t.label(n);
  };
  const std::uint32_t g = L.groups;
  if (g & kOutputAerosurfaces) {
    labels({"Aileron Command (norm)", "Elevator Command (norm)", "Rudder Command (norm)", "Flap Command (norm)",
            "Left Aileron Position (deg)", "Right Aileron Position (deg)", "Elevator Position (deg)",
            "Rudder Position (deg)", "Flap Position (deg)"});
  }
  if (g & kOutputRates) {
    labels({"P (deg/s)", "Q (deg/s)", "R (deg/s)", "P dot (deg/s^2)", "Q dot (deg/s^2)", "R dot (deg/s^2)",
            "P_{inertial} (deg/s)", "Q_{inertial} (deg/s)", "R_{inertial} (deg/s)"});
  }
  if (g & kOutputVelocities) {
    labels({"q bar (psf)", "Reynolds Number", "V_{Total} (ft/s)", "V_{Inertial} (ft/s)", "UBody", "VBody", "WBody",
            "UdotBody", "VdotBody", "WdotBody", "UdotBody_i", "VdotBody_i", "WdotBody_i", "BodyAccel_X",
            "BodyAccel_Y", "BodyAccel_Z", "Aero V_{X Body} (ft/s)", "Aero V_{Y Body} (ft/s)",
            "Aero V_{Z Body} (ft/s)", "V_{X_{inertial}} (ft/s)", "V_{Y_{inertial}} (ft/s)",
            "V_{Z_{inertial}} (ft/s)", "V_{X_{ecef}} (ft/s)", "V_{Y_{ecef}} (ft/s)", "V_{Z_{ecef}} (ft/s)",
            "V_{North} (ft/s)", "V_{East} (ft/s)", "V_{Down} (ft/s)"});
  }
  if (g & kOutputForces) {
    labels({"F_{Drag} (lbs)", "F_{Side} (lbs)", "F_{Lift} (lbs)", "L/D", "F_{Aero x} (lbs)", "F_{Aero y} (lbs)",
            "F_{Aero z} (lbs)", "F_{Prop x} (lbs)", "F_{Prop y} (lbs)", "F_{Prop z} (lbs)", "F_{Gear x} (lbs)",
            "F_{Gear y} (lbs)", "F_{Gear z} (lbs)", "F_{Ext x} (lbs)", "F_{Ext y} (lbs)", "F_{Ext z} (lbs)",
            "F_{Buoyant x} (lbs)", "F_{Buoyant y} (lbs)", "F_{Buoyant z} (lbs)", "F_{Weight x} (lbs)",
            "F_{Weight y} (lbs)", "F_{Weight z} (lbs)", "F_{Total x} (lbs)", "F_{Total y} (lbs)",
            "F_{Total z} (lbs)"});
  }
  if (g & kOutputMoments) {
    labels({"L_{Aero} (ft-lbs)", "M_{Aero} (ft-lbs)", "N_{Aero} (ft-lbs)", "L_{Aero MRC} (ft-lbs)",
            "M_{Aero MRC} (ft-lbs)", "N_{Aero MRC} (ft-lbs)", "L_{Prop} (ft-lbs)", "M_{Prop} (ft-lbs)",
            "N_{Prop} (ft-lbs)", "L_{Gear} (ft-lbs)", "M_{Gear} (ft-lbs)", "N_{Gear} (ft-lbs)", "L_{ext} (ft-lbs)",
            "M_{ext} (ft-lbs)", "N_{ext} (ft-lbs)", "L_{Buoyant} (ft-lbs)", "M_{Buoyant} (ft-lbs)",
            "N_{Buoyant} (ft-lbs)", "L_{Total} (ft-lbs)", "M_{Total} (ft-lbs)", "N_{Total} (ft-lbs)"});
  }
  if (g & kOutputAtmosphere) {
    labels({"Rho (slugs/ft^3)", "Absolute Viscosity", "Kinematic Viscosity", "Temperature (R)", "P_{SL} (psf)",
            "P_{Ambient} (psf)", "Turbulence Magnitude (ft/sec)", "Turbulence X Direction (deg)",
            "Wind V_{North} (ft/s)", "Wind V_{East} (ft/s)", "Wind V_{Down} (ft/s)", "Roll Turbulence (deg/sec)",
            "Pitch Turbulence (deg/sec)", "Yaw Turbulence (deg/sec)"});
  }
  if (g & kOutputMassProps) {
    labels({"I_{xx}", "I_{xy}", "I_{xz}", "I_{yx}", "I_{yy}", "I_{yz}", "I_{zx}", "I_{zy}", "I_{zz}", "Mass",
            "Weight", "X_{cg}", "Y_{cg}", "Z_{cg}"});
  }
  if (g & kOutputPosition) {
    labels({"Altitude ASL (ft)", "Altitude AGL (ft)", "Phi (deg)", "Theta (deg)", "Psi (deg)", "Q(1)_{LOCAL}",
            "Q(2)_{LOCAL}", "Q(3)_{LOCAL}", "Q(4)_{LOCAL}", "Q(1)_{ECEF}", "Q(2)_{ECEF}", "Q(3)_{ECEF}",
            "Q(4)_{ECEF}", "Q(1)_{ECI}", "Q(2)_{ECI}", "Q(3)_{ECI}", "Q(4)_{ECI}", "Alpha (deg)", "Beta (deg)",
            "Latitude (deg)", "Latitude Geodetic (deg)", "Longitude (deg)", "X_{ECI} (ft)", "Y_{ECI} (ft)",
            "Z_{ECI} (ft)", "X_{ECEF} (ft)", "Y_{ECEF} (ft)", "Z_{ECEF} (ft)", "Earth Position Angle (deg)",
            "Distance AGL (ft)", "Terrain Elevation (ft)"});
  }
  if (g & kOutputCoefficients) {
    for (const NamedColumn& c : L.coefficients) t.label(c.label);
  }
  if (g & kOutputFcs) {
    for (const NamedColumn& c : L.fcs) t.label(c.label);
  }
  if (g & kOutputGroundReactions) {
    for (const NamedColumn& c : L.ground) t.label(c.label);
    labels({" Total Gear Force_X (lbs)", " Total Gear Force_Y (lbs)", " Total Gear Force_Z (lbs)",
            " Total Gear Moment_L (ft-lbs)", " Total Gear Moment_M (ft-lbs)", " Total Gear Moment_N (ft-lbs)"});
  }
  if ((g & kOutputPropulsion) && L.has_engines) {
    for (const NamedColumn& c : L.propulsion) t.label(c.label);
  }
  for (const std::string& p : L.property_labels) t.label(p);
  return s;
}

namespace {

void named_values(Text& t, const Src& s, const std::vector<NamedColumn>& cols) {
  for (const NamedColumn& c : cols) {
    const double v = s.p(c.index);
    if (c.boolean) {
      t.label(v != 0.0 ? "1" : "0");
    } else {
      t.put(v * c.scale, c.precision);
    }
  }
}

}  // namespace

void text_record(std::string& out, const ColumnLayout& L, const Model& model, const std::string& delimiter) {
  const Src s{model, model.impl()};
  Text t(out, delimiter);
  t.num(s.m.time_s, 10);
  const std::uint32_t g = L.groups;
  if (g & kOutputAerosurfaces) {
    for (const PropertyIndex i : {L.da_cmd, L.de_cmd, L.dr_cmd, L.df_cmd, L.dal_deg, L.dar_deg, L.de_deg, L.dr_deg, L.df_deg}) {
      t.put(s.p(i), 10);
    }
  }
  if (g & kOutputRates) {
    t.vec(s.c3(CP::VelocitiesPRadSec) * u::kRadToDeg);
    t.vec(s.c3(CP::AccelerationsPdotRadSec2) * u::kRadToDeg);
    t.vec(s.c3(CP::VelocitiesPiRadSec) * u::kRadToDeg);
  }
  if (g & kOutputVelocities) {
    t.put(s.c(CP::AeroQbarPsf), 10);
    t.put(s.c(CP::AeroRe), 10);
    t.put(s.c(CP::VelocitiesVtFps), 12);
    t.put(s.c(CP::VelocitiesEciVelocityMagFps), 12);
    t.vec(s.c3(CP::VelocitiesUFps));
    t.vec(s.c3(CP::AccelerationsUdotFtSec2));
    t.vec(s.uvw_idot_ft_s2());
    t.vec(s.m.state.accel_body_m_s2 * kFt);
    t.vec(s.c3(CP::VelocitiesUAeroFps));
    t.vec(s.m.x.v_eci_m_s * kFt);
    t.vec(s.velocity_ecef_ft_s());
    t.vec(s.c3(CP::VelocitiesVNorthFps));
  }
  if (g & kOutputForces) {
    t.vec(s.drag_side_lift());
    t.put(s.c(CP::ForcesLodNorm), 10);
    t.vec(s.c3(CP::ForcesFbxAeroLbs));
    t.vec(s.c3(CP::ForcesFbxPropLbs));
    t.vec(s.c3(CP::ForcesFbxGearLbs));
    t.vec(s.ext_force());
    t.vec(Eigen::Vector3d::Zero());
    t.vec(s.weight_body_lbf());
    t.vec(s.c3(CP::ForcesFbxTotalLbs));
  }
  if (g & kOutputMoments) {
    t.vec(s.c3(CP::MomentsLAeroLbsft));
    t.vec(s.aero_moment_mrc());
    t.vec(s.c3(CP::MomentsLPropLbsft));
    t.vec(s.c3(CP::MomentsLGearLbsft));
    t.vec(s.ext_moment());
    t.vec(Eigen::Vector3d::Zero());
    t.vec(s.c3(CP::MomentsLTotalLbsft));
  }
  if (g & kOutputAtmosphere) {
    const double rho = s.c(CP::AtmosphereRhoSlugsFt3);
    const double mu = s.viscosity_slug_ft_s();
    t.put(rho, 10);
    t.put(mu, 10);
    t.put(rho > 0.0 ? mu / rho : 0.0, 10);
    t.put(s.c(CP::AtmosphereTR), 10);
    t.put(s.c(CP::AtmospherePSlPsf), 10);
    t.put(s.c(CP::AtmospherePPsf), 10);
    const Eigen::Vector3d turb = s.m.wind.turbulence_body_m_s() * kFt;
    t.put(turb.norm(), 10);
    t.put(turb.norm() > 0.0 ? std::atan2(turb.y(), turb.x()) : 0.0, 10);
    t.vec(s.c3(CP::AtmosphereWindNorthFps));
    t.vec(s.c3(CP::AtmospherePTurbRadSec) * u::kRadToDeg);
  }
  if (g & kOutputMassProps) {
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) {
        t.delim();
        append_number(t.out(), s.j(r, col), 10, 12);
      }
    }
    t.put(s.c(CP::InertiaMassSlugs), 10);
    t.put(s.c(CP::InertiaWeightLbs), 10);
    t.vec(s.c3(CP::InertiaCgXIn));
  }
  if (g & kOutputPosition) {
    t.put(s.c(CP::PositionHSlFt), 14);
    t.put(s.c(CP::PositionHAglFt), 14);
    t.vec(Eigen::Vector3d(s.c(CP::AttitudePhiDeg), s.c(CP::AttitudeThetaDeg), s.c(CP::AttitudePsiDeg)));
    (void)s.c(CP::AttitudePhiRad);  // brings the deferred attitude (and its quaternion) up to date
    t.quat(wxyz(s.m.state.q_ned_from_body));
    t.quat(wxyz(s.q_ecef()));
    t.quat(wxyz(s.m.x.q_eci_from_body));
    t.put(s.c(CP::AeroAlphaDeg), 14);
    t.put(s.c(CP::AeroBetaDeg), 14);
    t.put(s.c(CP::PositionLatGcDeg), 14);
    t.put(s.c(CP::PositionLatGeodDeg), 14);
    t.put(s.c(CP::PositionLongGcDeg), 14);
    t.vec(s.m.x.r_eci_m * kFt);
    t.vec(s.position_ecef_ft());
    t.put(std::fmod(s.m.earth_rate() * s.m.time_s, 2.0 * u::kPi) * u::kRadToDeg, 14);
    t.put(s.c(CP::PositionHAglFt), 14);
    t.put(s.c(CP::PositionTerrainElevationAslFt), 14);
  }
  if (g & kOutputCoefficients) named_values(t, s, L.coefficients);
  if (g & kOutputFcs) named_values(t, s, L.fcs);
  if (g & kOutputGroundReactions) {
    named_values(t, s, L.ground);
    for (const PropertyIndex i : L.total_gear) t.put(s.p(i), 10);
  }
  if ((g & kOutputPropulsion) && L.has_engines) named_values(t, s, L.propulsion);
  for (const PropertyIndex i : L.properties) t.put(s.p(i), 18);
}

std::string socket_header(const ColumnLayout& L) {
  // FGfdmSocket: "<LABELS>" and a space, then every label after a comma.
  std::string s = "<LABELS> ";
  const std::string comma = ",";
  Text t(s, comma);
  t.label("Time");
  auto labels = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) t.label(n);
  };
  const std::uint32_t g = L.groups;
  if (g & kOutputAerosurfaces) {
    labels({"Aileron Command", "Elevator Command", "Rudder Command", "Flap Command", "Left Aileron Position",
            "Right Aileron Position", "Elevator Position", "Rudder Position", "Flap Position"});
  }
  if (g & kOutputRates) labels({"P", "Q", "R", "PDot", "QDot", "RDot"});
  if (g & kOutputVelocities) {
    labels({"QBar", "Vtotal", "UBody", "VBody", "WBody", "UAero", "VAero", "WAero", "Vn", "Ve", "Vd"});
  }
  if (g & kOutputForces) labels({"F_Drag", "F_Side", "F_Lift", "LoD", "Fx", "Fy", "Fz"});
  if (g & kOutputMoments) labels({"L", "M", "N"});
  if (g & kOutputAtmosphere) {
    labels({"Rho", "SL pressure", "Ambient pressure", "Turbulence Magnitude", "Turbulence Direction", "NWind",
            "EWind", "DWind"});
  }
  if (g & kOutputMassProps) {
    labels({"Ixx", "Ixy", "Ixz", "Iyx", "Iyy", "Iyz", "Izx", "Izy", "Izz", "Mass", "Xcg", "Ycg", "Zcg"});
  }
  if (g & kOutputPosition) {
    labels({"Altitude", "Phi (deg)", "Tht (deg)", "Psi (deg)", "Alpha (deg)", "Beta (deg)", "Latitude (deg)",
            "Longitude (deg)"});
  }
  if (g & kOutputCoefficients) {
    for (const NamedColumn& c : L.coefficients) t.label(c.label);
  }
  if (g & kOutputFcs) {
    for (const NamedColumn& c : L.fcs) t.label(c.label);
  }
  if (g & kOutputGroundReactions) {
    for (const NamedColumn& c : L.ground) t.label(c.label);
    labels({" Total Gear Force_X (lbs)", " Total Gear Force_Y (lbs)", " Total Gear Force_Z (lbs)",
            " Total Gear Moment_L (ft-lbs)", " Total Gear Moment_M (ft-lbs)", " Total Gear Moment_N (ft-lbs)"});
  }
  if ((g & kOutputPropulsion) && L.has_engines) {
    for (const NamedColumn& c : L.propulsion) t.label(c.label);
  }
  for (const std::string& p : L.property_socket_labels) t.label(p);
  return s;
}

void socket_record(std::string& out, const ColumnLayout& L, const Model& model, int precision) {
  const Src s{model, model.impl()};
  const std::size_t start = out.size();
  auto put = [&](double v) {
    if (out.size() > start) out += ',';
    append_number(out, v, precision, 12);
  };
  auto put3 = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  };
  // Strings appended whole (JSBSim appends the groups' value strings as they are).
  auto text = [&](const std::vector<NamedColumn>& cols) {
    std::string part;
    Text t(part, ",");
    named_values(t, s, cols);
    if (part.empty()) return;
    if (out.size() > start) out += ',';
    out.append(part, 1, std::string::npos);  // (named_values put a leading comma)
  };
  put(s.m.time_s);
  const std::uint32_t g = L.groups;
  if (g & kOutputAerosurfaces) {
    for (const PropertyIndex i : {L.da_cmd, L.de_cmd, L.dr_cmd, L.df_cmd, L.dal_rad, L.dar_rad, L.de_rad, L.dr_rad, L.df_rad}) {
      put(s.p(i));
    }
  }
  if (g & kOutputRates) {
    put3(s.c3(CP::VelocitiesPRadSec) * u::kRadToDeg);
    put3(s.c3(CP::AccelerationsPdotRadSec2) * u::kRadToDeg);
  }
  if (g & kOutputVelocities) {
    put(s.c(CP::AeroQbarPsf));
    put(s.c(CP::VelocitiesVtFps));
    put3(s.c3(CP::VelocitiesUFps));
    put3(s.c3(CP::VelocitiesUAeroFps));
    put3(s.c3(CP::VelocitiesVNorthFps));
  }
  if (g & kOutputForces) {
    put3(s.drag_side_lift());
    put(s.c(CP::ForcesLodNorm));
    put3(s.c3(CP::ForcesFbxTotalLbs));
  }
  if (g & kOutputMoments) put3(s.c3(CP::MomentsLTotalLbsft));
  if (g & kOutputAtmosphere) {
    put(s.c(CP::AtmosphereRhoSlugsFt3));
    put(s.c(CP::AtmospherePSlPsf));
    put(s.c(CP::AtmospherePPsf));
    const Eigen::Vector3d turb = s.m.wind.turbulence_body_m_s() * kFt;
    put(turb.norm());
    put(turb.norm() > 0.0 ? std::atan2(turb.y(), turb.x()) : 0.0);
    // the wind as FGColumnVector3::Dump(",") gives it: 16 digits, no field width
    const Eigen::Vector3d w = s.c3(CP::AtmosphereWindNorthFps);
    out += ',';
    for (int i = 0; i < 3; ++i) {
      if (i) out += ',';
      append_number(out, w[i], 16);
    }
  }
  if (g & kOutputMassProps) {
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) put(s.j(r, col));
    }
    put(s.c(CP::InertiaMassSlugs));
    put3(s.c3(CP::InertiaCgXIn));
  }
  if (g & kOutputPosition) {
    put(s.c(CP::PositionHSlFt));
    put(s.c(CP::AttitudePhiDeg));
    put(s.c(CP::AttitudeThetaDeg));
    put(s.c(CP::AttitudePsiDeg));
    put(s.c(CP::AeroAlphaDeg));
    put(s.c(CP::AeroBetaDeg));
    put(s.c(CP::PositionLatGcDeg));
    put(s.c(CP::PositionLongGcDeg));
  }
  if (g & kOutputCoefficients) text(L.coefficients);
  if (g & kOutputFcs) text(L.fcs);
  if (g & kOutputGroundReactions) {
    text(L.ground);
    std::string part;
    Text t(part, ",");
    for (const PropertyIndex i : L.total_gear) t.put(s.p(i), 10);
    out += part;
  }
  if ((g & kOutputPropulsion) && L.has_engines) text(L.propulsion);
  for (const PropertyIndex i : L.properties) put(s.p(i));
}

}  // namespace fdm::internal
