// Loading of the fdm_config aircraft file into an immutable Definition.
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/atmosphere_inputs.hpp"
#include "model/ic_properties.hpp"
#include "model/definition_impl.hpp"
#include "model/reactions.hpp"
#include "output/output_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"
#include "load_settings.hpp"
#include "log_impl.hpp"
#include "math/templates.hpp"

namespace fdm::internal {

Definition::Definition() = default;
Definition::~Definition() = default;

namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Products of inertia: the file gives Ixy, Ixz, Iyz as the positive integrals (JSBSim's
// default negated_crossproduct_inertia="true"), so the matrix holds their negatives; "false"
// means the file already gives the matrix elements.
Eigen::Matrix3d inertia_matrix(const xml::Element& mb) {
  const double ixx = mb.child_number("ixx", "SLUG*FT2", 0.0);
  const double iyy = mb.child_number("iyy", "SLUG*FT2", 0.0);
  const double izz = mb.child_number("izz", "SLUG*FT2", 0.0);
  double ixy = mb.child_number("ixy", "SLUG*FT2", 0.0);
  double ixz = mb.child_number("ixz", "SLUG*FT2", 0.0);
  double iyz = mb.child_number("iyz", "SLUG*FT2", 0.0);
  if (lower(mb.attribute("negated_crossproduct_inertia", "true")) == "false") {
    ixy = -ixy;
    ixz = -ixz;
    iyz = -iyz;
  }
  Eigen::Matrix3d j;
  j << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  return j;
}

void load_metrics(Definition& d, const xml::Element& m) {
  m.warn_unknown_children({"wingarea", "wingspan", "chord", "htailarea", "htailarm", "vtailarea",
                           "vtailarm", "wing_incidence", "location", "documentation", "description"});
  d.wing_area_ft2 = m.child_number("wingarea", "FT2", 0.0);
  // Given, the reference area scales every coefficient: it must be a real area (absent it stays
  // JSBSim's default 0, for bodies with no coefficient aerodynamics).
  if (const xml::Element e = m.child("wingarea"); e && !(std::isfinite(d.wing_area_ft2) && d.wing_area_ft2 > 0.0)) {
    e.fail("<wingarea> " + e.text() + " must be a finite area > 0");
  }
  d.wing_span_ft = m.child_number("wingspan", "FT", 0.0);
  d.chord_ft = m.child_number("chord", "FT", 0.0);
  d.htail_area_ft2 = m.child_number("htailarea", "FT2", 0.0);
  d.htail_arm_ft = m.child_number("htailarm", "FT", 0.0);
  d.vtail_area_ft2 = m.child_number("vtailarea", "FT2", 0.0);
  d.vtail_arm_ft = m.child_number("vtailarm", "FT", 0.0);
  d.wing_incidence_rad = m.child_number("wing_incidence", "RAD", 0.0);
  for (const xml::Element& loc : m.children("location")) {
    const std::string name = loc.attribute("name");
    const Eigen::Vector3d v = loc.triplet("IN");
    if (name == "AERORP") d.aero_rp_in = v;
    else if (name == "EYEPOINT") d.eyepoint_in = v;
    else if (name == "VRP") d.vrp_in = v;
    else loc.warn("unknown metrics location '" + name + "' ignored");
  }
  auto& c = d.catalog;
  c.set_default_value(c.intern("metrics/Sw-sqft"), d.wing_area_ft2);
  c.set_default_value(c.intern("metrics/bw-ft"), d.wing_span_ft);
  c.set_default_value(c.intern("metrics/cbarw-ft"), d.chord_ft);
  c.set_default_value(c.intern("metrics/iw-rad"), d.wing_incidence_rad);
  c.set_default_value(c.intern("metrics/iw-deg"), d.wing_incidence_rad * units::kRadToDeg);
  c.set_default_value(c.intern("metrics/Sh-sqft"), d.htail_area_ft2);
  c.set_default_value(c.intern("metrics/lh-ft"), d.htail_arm_ft);
  c.set_default_value(c.intern("metrics/Sv-sqft"), d.vtail_area_ft2);
  c.set_default_value(c.intern("metrics/lv-ft"), d.vtail_arm_ft);
  const double sc = d.wing_area_ft2 * d.chord_ft;
  const double sb = d.wing_area_ft2 * d.wing_span_ft;
  c.set_default_value(c.intern("metrics/lh-norm"), d.chord_ft > 0 ? d.htail_arm_ft / d.chord_ft : 0.0);
  c.set_default_value(c.intern("metrics/lv-norm"), d.wing_span_ft > 0 ? d.vtail_arm_ft / d.wing_span_ft : 0.0);
  c.set_default_value(c.intern("metrics/vbarh-norm"), sc > 0 ? d.htail_area_ft2 * d.htail_arm_ft / sc : 0.0);
  c.set_default_value(c.intern("metrics/vbarv-norm"), sb > 0 ? d.vtail_area_ft2 * d.vtail_arm_ft / sb : 0.0);
  c.set_default_value(c.intern("metrics/aero-rp-x-in"), d.aero_rp_in.x());
  c.set_default_value(c.intern("metrics/aero-rp-y-in"), d.aero_rp_in.y());
  c.set_default_value(c.intern("metrics/aero-rp-z-in"), d.aero_rp_in.z());
  c.set_default_value(c.intern("metrics/eyepoint-x-in"), d.eyepoint_in.x());
  c.set_default_value(c.intern("metrics/eyepoint-y-in"), d.eyepoint_in.y());
  c.set_default_value(c.intern("metrics/eyepoint-z-in"), d.eyepoint_in.z());
  c.set_default_value(c.intern("metrics/visualrefpoint-x-in"), d.vrp_in.x());
  c.set_default_value(c.intern("metrics/visualrefpoint-y-in"), d.vrp_in.y());
  c.set_default_value(c.intern("metrics/visualrefpoint-z-in"), d.vrp_in.z());
}

void load_mass_balance(Definition& d, const xml::Element& mb) {
  mb.warn_unknown_children({"ixx", "iyy", "izz", "ixy", "ixz", "iyz", "emptywt", "location",
                            "pointmass", "documentation", "description"});
  d.empty_inertia_slug_ft2 = inertia_matrix(mb);
  d.empty_weight_lbs = mb.required_child("emptywt").number("LBS");
  if (d.empty_weight_lbs <= 0.0) mb.required_child("emptywt").fail("<emptywt> must be positive");
  bool have_cg = false;
  for (const xml::Element& loc : mb.children("location")) {
    if (loc.attribute("name") == "CG") {
      d.empty_cg_in = loc.triplet("IN");
      have_cg = true;
    } else {
      loc.warn("unknown mass_balance location '" + loc.attribute("name") + "' ignored");
    }
  }
  if (!have_cg) mb.fail("<mass_balance> needs <location name=\"CG\">");
  const Eigen::Vector3d d_diag = d.empty_inertia_slug_ft2.diagonal();
  if (d_diag.minCoeff() <= 0.0) mb.fail("<mass_balance>: ixx, iyy and izz must all be positive");
  int i = 0;
  for (const xml::Element& pm : mb.children("pointmass")) {
    pm.warn_unknown_children({"weight", "location", "form", "ixx", "iyy", "izz", "ixy", "ixz",
                              "iyz", "documentation", "description"});
    PointMass p;
    p.name = pm.attribute("name", "pointmass " + std::to_string(i));
    const double w = pm.required_child("weight").number("LBS");
    p.location_in = pm.required_child("location").triplet("IN");
    p.inertia_slug_ft2 = inertia_matrix(pm);
    if (xml::Element form = pm.child("form")) {
      const std::string shape = lower(form.attribute("shape"));
      p.radius_ft = form.child_number("radius", "FT", 0.0);
      p.length_ft = form.child_number("length", "FT", 0.0);
      if (shape == "tube") p.shape = PointMass::Shape::Tube;
      else if (shape == "cylinder") p.shape = PointMass::Shape::Cylinder;
      else if (shape == "sphere") p.shape = PointMass::Shape::Sphere;
      else if (shape == "ball") p.shape = PointMass::Shape::Ball;
      else form.fail("unknown pointmass form shape '" + shape + "' (tube, cylinder, sphere, ball)");
    }
    p.weight_lbs = d.catalog.intern("inertia/pointmass-weight-lbs[" + std::to_string(i) + "]", w);
    const char* const axes[3] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) {
      p.location_prop[k] = d.catalog.intern("inertia/pointmass-location-" + std::string(axes[k]) + "-inches[" + std::to_string(i) + "]");
      d.catalog.set_default_value(p.location_prop[k], p.location_in[k]);
    }
    d.point_masses.push_back(std::move(p));
    ++i;
  }
}

AeroAxis axis_from_name(const xml::Element& axis) {
  const std::string n = axis.required_attribute("name");
  if (n == "DRAG") return AeroAxis::Drag;
  if (n == "SIDE") return AeroAxis::Side;
  if (n == "LIFT") return AeroAxis::Lift;
  if (n == "ROLL") return AeroAxis::Roll;
  if (n == "PITCH") return AeroAxis::Pitch;
  if (n == "YAW") return AeroAxis::Yaw;
  if (n == "X") return AeroAxis::X;
  if (n == "Y") return AeroAxis::Y;
  if (n == "Z") return AeroAxis::Z;
  if (n == "AXIAL") return AeroAxis::Axial;
  if (n == "NORMAL") return AeroAxis::Normal;
  axis.fail("unknown aerodynamic axis '" + n + "' (DRAG SIDE LIFT ROLL PITCH YAW X Y Z AXIAL NORMAL)");
}

// Reads <min>/<max> of an <alphalimits> or <hysteresis_limits> element (absent: unchanged) in
// radians. The children carry their own unit or inherit the parent's.
void read_angle_limits(const xml::Element& lim, double& min_rad, double& max_rad) {
  if (!lim) return;
  min_rad = lim.child_number("min", "RAD", -1e9);
  max_rad = lim.child_number("max", "RAD", 1e9);
  if (lim.has_attribute("unit")) {
    if (xml::Element mn = lim.child("min")) min_rad = xml::convert(mn.number(), lim.attribute("unit"), "RAD", mn);
    if (xml::Element mx = lim.child("max")) max_rad = xml::convert(mx.number(), lim.attribute("unit"), "RAD", mx);
  }
}

void load_aerodynamics(Definition& d, const xml::Element& aero) {
  aero.warn_unknown_children({"axis", "function", "alphalimits", "hysteresis_limits", "documentation",
                              "description", "property"});
  read_angle_limits(aero.child("alphalimits"), d.alpha_limit_min_rad, d.alpha_limit_max_rad);
  read_angle_limits(aero.child("hysteresis_limits"), d.hysteresis_min_rad, d.hysteresis_max_rad);
  d.catalog.set_default_value(d.alpha_max_rad, d.alpha_limit_max_rad);
  d.catalog.set_default_value(d.alpha_min_rad, d.alpha_limit_min_rad);
  for (const xml::Element& f : aero.children("function")) {
    if (is_template_function(f)) {
      if (!current_templates()) f.fail("template function outside an aircraft load");
      current_templates()->add(f);  // load_definition's scope
      continue;
    }
    d.pre_functions.push_back(compile_function(f, d.catalog));
  }
  for (const xml::Element& p : aero.children("property")) {
    const PropertyIndex i = d.catalog.intern(p.text());
    d.catalog.set_default_value(i, p.number_attribute("value", 0.0));
  }
  std::set<std::string> frames;
  for (const xml::Element& axis : aero.children("axis")) {
    axis.warn_unknown_children({"function", "documentation", "description"});
    const AeroAxis a = axis_from_name(axis);
    const std::string frame = lower(axis.attribute("frame", "body"));
    if (a == AeroAxis::Roll || a == AeroAxis::Pitch || a == AeroAxis::Yaw) {
      if (frame == "stability") d.moment_frame = MomentFrame::Stability;
      else if (frame == "wind") d.moment_frame = MomentFrame::Wind;
      else if (frame != "body") axis.fail("unknown axis frame '" + frame + "' (BODY, STABILITY, WIND)");
    }
    for (const xml::Element& f : axis.children("function")) {
      AeroTerm t{a, compile_function(f, d.catalog)};
      d.aero_terms.push_back(std::move(t));
    }
  }
}

fs::path resolve_system_file(const Definition& d, const std::string& name, const xml::Element& where) {
  const std::string file = name.size() > 4 && name.substr(name.size() - 4) == ".xml" ? name : name + ".xml";
  const fs::path candidates[] = {d.aircraft_dir / "Systems" / file, d.aircraft_dir / "systems" / file,
                                 d.aircraft_dir / file, d.root_dir / "systems" / file};
  for (const fs::path& p : candidates) {
    if (fs::is_regular_file(p)) return p;
  }
  where.fail("system file '" + file + "' not found in " + (d.aircraft_dir / "Systems").string() + ", " +
             (d.aircraft_dir / "systems").string() + ", " + d.aircraft_dir.string() + " or " +
             (d.root_dir / "systems").string());
}

void load_system_section(Definition& d, const xml::Element& el) {
  if (el.has_attribute("file")) {
    const fs::path path = resolve_system_file(d, el.attribute("file"), el);
    xml::Document doc = xml::load_file(path);
    const xml::Element root = doc.root();
    if (root.name() != "system" && root.name() != "autopilot" && root.name() != "flight_control") {
      root.fail("expected <system>, <autopilot> or <flight_control> as the root element");
    }
    d.systems->load(root, d.catalog, el);
  } else {
    d.systems->load(el, d.catalog);
  }
}

// <planet> (JSBSim 1.1+), inline or as <planet file="..."/> naming a file whose root element is
// <planet>: each child optional, WGS-84 otherwise. A sphere (semimajor = semiminor axis) of any
// radius or the WGS-84 ellipsoid; another ellipsoid is refused.
void load_planet(Definition& d, const xml::Element& p) {
  p.warn_unknown_children({"semimajor_axis", "equatorial_radius", "semiminor_axis", "polar_radius",
                           "rotation_rate", "GM", "J2", "documentation", "description"});
  Planet& pl = d.planet;
  if (auto a = p.optional_child_number("semimajor_axis", "M")) pl.semimajor_axis_m = *a;
  else if (auto a2 = p.optional_child_number("equatorial_radius", "M")) pl.semimajor_axis_m = *a2;
  const bool has_b = p.child("semiminor_axis") || p.child("polar_radius");
  if (auto b = p.optional_child_number("semiminor_axis", "M")) pl.semiminor_axis_m = *b;
  else if (auto b2 = p.optional_child_number("polar_radius", "M")) pl.semiminor_axis_m = *b2;
  else if (pl.semimajor_axis_m != kWgs84SemiMajorAxis_m && !has_b) {
    p.fail("<planet> gives semimajor_axis but no semiminor_axis (for a sphere give both equal)");
  }
  if (auto w = p.optional_child_number("rotation_rate", "RAD/SEC")) pl.rotation_rate_rad_s = *w;
  if (auto gm = p.optional_child_number("GM", "M3/SEC2")) pl.gm_m3_s2 = *gm;
  if (xml::Element j2 = p.child("J2")) pl.j2 = j2.number();
  if (!(pl.semimajor_axis_m > 0.0) || !(pl.semiminor_axis_m > 0.0) || !std::isfinite(pl.semimajor_axis_m) ||
      !std::isfinite(pl.semiminor_axis_m)) {
    p.fail("<planet> axes must be positive and finite");
  }
  if (!(pl.gm_m3_s2 > 0.0) || !std::isfinite(pl.gm_m3_s2)) p.fail("<planet> GM must be positive and finite");
  if (!std::isfinite(pl.rotation_rate_rad_s) || !std::isfinite(pl.j2)) {
    p.fail("<planet> rotation_rate and J2 must be finite");
  }
  if (!pl.spherical() &&
      (pl.semimajor_axis_m != kWgs84SemiMajorAxis_m || pl.semiminor_axis_m != kWgs84SemiMinorAxis_m)) {
    // JSBSim reads the WGS-84 semi-minor axis as 20855486.5951 ft; accept it within a millimetre.
    if (std::abs(pl.semimajor_axis_m - kWgs84SemiMajorAxis_m) < 1e-3 &&
        std::abs(pl.semiminor_axis_m - kWgs84SemiMinorAxis_m) < 1e-3) {
      pl.semimajor_axis_m = kWgs84SemiMajorAxis_m;
      pl.semiminor_axis_m = kWgs84SemiMinorAxis_m;
    } else {
      p.fail("<planet>: only the WGS-84 ellipsoid or a sphere (semimajor_axis = semiminor_axis) is supported");
    }
  }
  if (pl.spherical() && pl.j2 != 0.0 && p.child("J2")) {
    p.warn("<planet> is a sphere with a non-zero J2 (JSBSim warns the same)");
  }
}

// The figures of a built-in Earth (fdm::BuiltinPlanet).
Planet builtin_planet(BuiltinPlanet which) {
  Planet p;  // WGS-84
  if (which == BuiltinPlanet::Jsbsim2020) p.semiminor_axis_m = p.semimajor_axis_m;
  return p;
}

// A model section written in a file of its own (<aerodynamics file="..."/>, as JSBSim allows for
// every section): the file's root element, which must have the section's name; else the element.
xml::Element section_content(const Definition& d, const xml::Element& el) {
  if (!el.has_attribute("file")) return el;
  if (el.first_child()) el.warn("<" + el.name() + " file=...> also has content of its own, which is ignored");
  const fs::path path = resolve_system_file(d, el.attribute("file"), el);
  const xml::Document doc = xml::load_file(path);
  const xml::Element root = doc.root();
  if (root.name() != el.name()) {
    root.fail("expected <" + el.name() + "> as the root element (included by " + el.file() + ":" +
              std::to_string(el.line()) + "), found <" + root.name() + ">");
  }
  return root;  // keeps the document alive
}

}  // namespace

void load_definition(Definition& definition, const fs::path& file, const fs::path& root_dir, const LoadOptions& options) {
  Definition* d = &definition;
  d->file = file;
  d->aircraft_dir = file.parent_path();
  d->root_dir = root_dir;
  auto& c = d->catalog;
  d->simulation_do_simple_trim = c.intern("simulation/do_simple_trim", -1.0);
  d->simulation_reset = c.intern("simulation/reset");
  d->simulation_terminate = c.intern("simulation/terminate");
  d->forces_hold_down = c.intern("forces/hold-down");
  d->simulation_gravity_model = c.intern("simulation/gravity-model", 1.0);
  {
    // JSBSim 2020.3's defaults (FGPropagate): rectangular Euler for the rates and the attitude,
    // Adams-Bashforth 2 for the velocity, 3 for the position
    const char* const names[4] = {"rate/rotational", "rate/translational", "position/rotational", "position/translational"};
    const double defaults[4] = {1.0, 3.0, 1.0, 4.0};
    for (int k = 0; k < 4; ++k) d->simulation_integrator[k] = c.intern(std::string("simulation/integrator/") + names[k], defaults[k]);
  }
  d->simulation_gravitational_torque = c.intern("simulation/gravitational-torque");
  d->propulsion_set_running = c.intern("propulsion/set-running", -2.0);
  d->alpha_max_rad = c.intern("aero/alpha-max-rad");
  d->alpha_min_rad = c.intern("aero/alpha-min-rad");
  d->stall_hyst_norm = c.intern("aero/stall-hyst-norm");

  // LoadOptions and the template functions (math/templates.hpp) hold for everything loaded below.
  LoadSettingsScope load_settings_scope(options);
  TemplateRegistry templates;
  TemplateScope template_scope(&templates);
  xml::Document doc = xml::load_file(file);
  const xml::Element root = doc.root();
  if (root.name() != "fdm_config") root.fail("expected <fdm_config> as the root element, found <" + root.name() + ">");
  for (const xml::Element& f : root.children("function")) {
    if (!is_template_function(f)) f.fail("a <function> directly in <fdm_config> must be type=\"template\"");
    templates.add(f);
  }
  d->name = root.attribute("name", file.stem().string());
  root.warn_unknown_children({"fileheader", "metrics", "mass_balance", "ground_reactions", "external_reactions",
                              "propulsion", "system", "autopilot", "flight_control", "aerodynamics", "input",
                              "output", "buoyant_forces", "documentation", "description", "planet", "function"});
  if (xml::Element e = root.child("input")) e.warn("<input> (socket input) is not supported; ignored");
  for (const xml::Element& e : root.children("output")) d->outputs.push_back(parse_output_directive(e, d->aircraft_dir, d->root_dir));

  if (!options.planet_file.empty() && options.planet_override) {
    throw std::invalid_argument("fdm::LoadOptions: planet_file (" + options.planet_file.string() +
                                ") and planet_override both given; give one");
  }
  if (options.planet_override) {
    d->planet = builtin_planet(*options.planet_override);
  } else if (!options.planet_file.empty()) {
    const xml::Document planet_doc = xml::load_file(options.planet_file);
    const xml::Element pr = planet_doc.root();
    if (pr.name() != "planet") pr.fail("expected <planet> as the root element of the planet file, found <" + pr.name() + ">");
    load_planet(*d, pr);
  } else if (xml::Element pe = root.child("planet")) {
    load_planet(*d, section_content(*d, pe));
  } else {
    d->planet = builtin_planet(options.default_planet);
    if (options.default_planet == BuiltinPlanet::Jsbsim2020) {
      log(LogLevel::Info, file.string() + ": no <planet>: flying JSBSim 2020.3's Earth (a sphere of the WGS-84 "
                          "equatorial radius, geocentric latitudes; WGS-84 rotation, GM and J2)");
    }
  }
  load_metrics(*d, section_content(*d, root.required_child("metrics")));
  load_mass_balance(*d, section_content(*d, root.required_child("mass_balance")));
  if (xml::Element gr = root.child("ground_reactions")) load_ground_reactions(*d, section_content(*d, gr));
  if (xml::Element er = root.child("external_reactions")) load_external_reactions(*d, section_content(*d, er));
  if (xml::Element bf = root.child("buoyant_forces")) load_buoyant_forces(*d, section_content(*d, bf));
  for (const Contact& c : d->contacts) {
    d->contact_reach_in = std::max(d->contact_reach_in, (c.location_in - d->empty_cg_in).norm());
  }
  d->propulsion = std::make_unique<Propulsion>();
  if (xml::Element pe = root.child("propulsion")) {
    pe = section_content(*d, pe);
    d->propulsion->load(pe, d->aircraft_dir, d->root_dir, d->catalog);
    d->has_propulsion = true;
  }
  d->systems = std::make_unique<Systems>();
  d->systems->set_engine_count(d->propulsion->engine_count(), d->catalog);
  // As JSBSim: every <system> first, then <autopilot>, then <flight_control>; their channels
  // run in that order.
  for (const char* section : {"system", "autopilot", "flight_control"}) {
    for (const xml::Element& e : root.children(section)) load_system_section(*d, e);
  }
  if (xml::Element ae = root.child("aerodynamics")) {
    load_aerodynamics(*d, section_content(*d, ae));
  } else {
    root.warn("no <aerodynamics>: the aircraft has no aerodynamic forces");
  }
  for (const Function& f : d->pre_functions) d->aero_batch.add(f);
  for (const AeroTerm& t : d->aero_terms) d->aero_batch.add(t.function, static_cast<int>(t.axis));
  d->aero_batch.finish();
  // JSBSim's atmosphere/ gust, turbulence and temperature inputs (last: whether the files name one)
  d->files_name_atmosphere_inputs = intern_atmosphere_inputs(d->catalog);
  // JSBSim's ic/ properties (model/ic_properties.hpp)
  intern_ic_properties(d->catalog);
  (void)options;
}

}  // namespace fdm::internal
