// The external reactions: <external_reactions><force> and <moment> loaded, and their loads each
// step, as JSBSim's FGExternalForce computes them.
//
//   <force name="N" frame="BODY|LOCAL|WIND|INERTIAL">   the force magnitude * direction, in the
//     <location unit=...> x y z                         frame's axes, acting at the location
//     <direction> x y z (normalised when loaded)        (structural frame): its moment about the
//     <function> (optional)                             CG is arm x force.
//   <moment name="N" frame=...>                         magnitude-lbsft * direction (l, m, n)
//     <direction> l m n, <function> (optional)          in the frame's axes, a pure moment.
// The magnitude is the function's value, else external_reactions/N/magnitude (a force, lbs) or
// external_reactions/N/magnitude-lbsft (a moment). The direction is read from
// external_reactions/N/x, /y, /z (a moment: /l, /m, /n) and the location from
// external_reactions/N/location-x-in, -y-in, -z-in every step, so that a script may write them.
// Frames: BODY as is; LOCAL: north, east, down; WIND: the wind axes of aero/alpha-rad and
// aero/beta-rad (x into the relative wind); INERTIAL: the Earth-centred inertial axes. A frame of
// another name is BODY with a warning, as in JSBSim; no direction is (0, 0, 0), as in JSBSim.
#include <cmath>
#include <string>

#include "fdm/properties.hpp"
#include "model/model_impl.hpp"
#include "model/reactions.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

namespace {

using Reaction = Definition::ExternalForce;

void load_reaction(Definition& d, const xml::Element& e, bool is_moment) {
  Reaction r;
  r.is_moment = is_moment;
  r.name = e.required_attribute("name");
  const std::string base = "external_reactions/" + r.name + "/";
  e.warn_unknown_children({"location", "direction", "function", "documentation", "description"});
  const std::string frame = e.attribute("frame");
  if (frame == "BODY") r.frame = Definition::ReactionFrame::Body;
  else if (frame == "LOCAL") r.frame = Definition::ReactionFrame::Local;
  else if (frame == "WIND") r.frame = Definition::ReactionFrame::Wind;
  else if (frame == "INERTIAL") r.frame = Definition::ReactionFrame::Inertial;
  else if (frame.empty()) e.warn("no frame given for external " + e.name() + " '" + r.name + "': BODY");
  else e.warn("unknown frame '" + frame + "' for external " + e.name() + " '" + r.name + "' (BODY, LOCAL, WIND, INERTIAL): BODY");
  if (xml::Element dir = e.child("direction")) {
    const Eigen::Vector3d v = dir.triplet("");
    if (!v.allFinite()) dir.fail("the direction is not finite");
    if (v.norm() > 0.0) r.direction_default = v.normalized();
  } else {
    e.warn("no <direction> for external " + e.name() + " '" + r.name + "': (0, 0, 0)");
  }
  const char* const names[2][3] = {{"x", "y", "z"}, {"l", "m", "n"}};
  for (int k = 0; k < 3; ++k) {
    r.direction[k] = d.catalog.intern(base + names[is_moment ? 1 : 0][k]);
    d.catalog.set_default_value(r.direction[k], r.direction_default[k]);
  }
  r.magnitude = d.catalog.intern(base + (is_moment ? "magnitude-lbsft" : "magnitude"));
  if (xml::Element fn = e.child("function")) {
    r.magnitude_function = compile_function(fn, d.catalog);
    r.has_function = true;
  }
  if (!is_moment) {
    if (xml::Element loc = e.child("location")) r.location_default_in = loc.triplet("IN");
    else e.warn("no <location> for external force '" + r.name + "': (0, 0, 0)");
    const char* const loc_names[3] = {"location-x-in", "location-y-in", "location-z-in"};
    for (int k = 0; k < 3; ++k) {
      r.location_in[k] = d.catalog.intern(base + loc_names[k]);
      d.catalog.set_default_value(r.location_in[k], r.location_default_in[k]);
    }
  }
  d.external_forces.push_back(std::move(r));
}

}  // namespace

void load_external_reactions(Definition& d, const xml::Element& er) {
  er.warn_unknown_children({"force", "moment", "property", "documentation", "description"});
  for (const xml::Element& p : er.children("property")) {
    d.catalog.set_default_value(d.catalog.intern(p.text()), p.number_attribute("value", 0.0));
  }
  for (const xml::Element& fe : er.children("force")) load_reaction(d, fe, false);
  for (const xml::Element& me : er.children("moment")) load_reaction(d, me, true);
}

void external_loads(ModelImpl& m, double* v, Eigen::Vector3d& f_lbs, Eigen::Vector3d& m_lbsft) {
  const Eigen::Vector3d& cg_in = m.mass.cg_in;
  for (const Reaction& r : m.def->external_forces) {
    double magnitude;
    if (r.has_function) {
      magnitude = r.magnitude_function.evaluate(v, &m.rng);
      if (r.magnitude_function.output() != kNoProperty) v[r.magnitude_function.output()] = magnitude;
    } else {
      magnitude = v[r.magnitude];
    }
    const Eigen::Vector3d vn(v[r.direction[0]] * magnitude, v[r.direction[1]] * magnitude, v[r.direction[2]] * magnitude);
    Eigen::Vector3d vb = vn;  // BODY
    switch (r.frame) {
      case Definition::ReactionFrame::Body: break;
      case Definition::ReactionFrame::Local: vb = m.R_ned_from_body.transpose() * vn; break;
      case Definition::ReactionFrame::Inertial: vb = m.R_eci_from_body().transpose() * vn; break;
      case Definition::ReactionFrame::Wind: {
        // body from wind axes, as the aerodynamic forces are turned
        const double a = v[index(CoreProperty::AeroAlphaRad)], b = v[index(CoreProperty::AeroBetaRad)];
        const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
        vb = Eigen::Vector3d(ca * cb * vn.x() - ca * sb * vn.y() - sa * vn.z(), sb * vn.x() + cb * vn.y(),
                             sa * cb * vn.x() - sa * sb * vn.y() + ca * vn.z());
        break;
      }
    }
    if (r.is_moment) {
      m_lbsft += vb;
    } else {
      const Eigen::Vector3d d_in = Eigen::Vector3d(v[r.location_in[0]], v[r.location_in[1]], v[r.location_in[2]]) - cg_in;
      const Eigen::Vector3d arm_ft(-d_in.x() * (1.0 / 12.0), d_in.y() * (1.0 / 12.0), -d_in.z() * (1.0 / 12.0));
      f_lbs += vb;
      m_lbsft += arm_ft.cross(vb);
    }
  }
}

}  // namespace fdm::internal
