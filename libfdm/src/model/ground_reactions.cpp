// The ground reactions: <ground_reactions><contact> loaded, and each step's strut and friction
// loads, as JSBSim 2020.3 computes them (FGGroundReactions, FGLGear, and the friction part of
// FGAccelerations). See model/reactions.hpp for the order of the step.
//
// Per contact touching the flat ground:
//   compression  BOGEY: the uncompressed wheel's depth below the ground along the strut axis
//                (depth / cos of the strut's angle to the ground normal); STRUCTURE: the depth.
//   contact      the wheel's point pushed up the strut by the compression (STRUCTURE: along the
//                ground normal); its velocity u + w x r relative to the ground.
//   wheel frame  roll axis = the strut frame's x turned by the steering angle about its z,
//                projected on the ground; side axis = normal x roll.
//   strut force  -k x - b v (compressing) or -k x - b_r v (extending), b v^2 for SQUARE laws,
//                or the <strut_force> function; never pulling (<= 0); the compression speed is
//                0 while trimming and bounded by compression / dt (a wheel touching down).
//   friction     BOGEY: rolling/braking along the roll axis up to
//                (rolling + brake (static - rolling)) N, side force up to |C(slip)| N with
//                C Pacejka's curve D sin(C atan(B s - E (B s - atan B s))), B 0.06, C 2.8,
//                D static, E 1.03, of the slip angle s (deg), or the CORNERING_COEFF table.
//                STRUCTURE: static (both axes, up to static N) at rest, sliding (against the
//                velocity, up to dynamic N) when moving faster than 1e-3 ft/s.
//   The friction forces are those that stop each constraint's velocity within the step, each
//   within its bounds (resolve_friction()).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "model/model_impl.hpp"
#include "model/reactions.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

namespace u = fdm::units;

namespace {

// Structural (x aft, y right, z up, inches) difference to body axes (x fwd, y right, z down, ft).
Eigen::Vector3d structural_to_body(const Eigen::Vector3d& d_in) {
  return Eigen::Vector3d(-d_in.x(), d_in.y(), -d_in.z()) * (1.0 / 12.0);
}

// Reads a damping coefficient element: type="SQUARE" in lbs/ft^2/sec^2, else lbs/ft/sec.
void read_damping(const xml::Element& e, double& coefficient, DampingLaw& law) {
  if (e.attribute("type") == "SQUARE") {
    law = DampingLaw::Square;
    const std::string unit = e.attribute("unit");
    if (!unit.empty() && unit != "LBS/FT2/SEC2" && unit != "N/M2/SEC2") {
      e.fail("<" + e.name() + " type=\"SQUARE\"> is a force per speed squared: unit LBS/FT2/SEC2 or N/M2/SEC2, not '" +
             unit + "'");
    }
    coefficient = e.number("LBS/FT2/SEC2");
  } else {
    law = DampingLaw::Linear;
    coefficient = e.number("LBS/FT/SEC");
  }
  if (!std::isfinite(coefficient)) e.fail("the damping coefficient is not a finite number");
}

// <table name="CORNERING_COEFF"> rows "slip_deg coefficient".
void read_cornering_table(Contact& c, const xml::Element& table) {
  const xml::Element data = table.child("tableData");
  if (!data) table.fail("<table name=\"CORNERING_COEFF\"> needs a <tableData> of rows \"slip_deg coefficient\"");
  const std::vector<double> n = data.numbers();
  if (n.size() < 2 || n.size() % 2 != 0) {
    data.fail("CORNERING_COEFF: expected rows of two numbers (slip angle in deg, side friction coefficient)");
  }
  for (std::size_t i = 0; i < n.size(); i += 2) {
    if (!c.cornering_slip_deg.empty() && !(n[i] > c.cornering_slip_deg.back())) {
      data.fail("CORNERING_COEFF: the slip angles must increase (" + std::to_string(n[i]) + " after " +
                std::to_string(c.cornering_slip_deg.back()) + ")");
    }
    c.cornering_slip_deg.push_back(n[i]);
    c.cornering_coeff.push_back(n[i + 1]);
  }
}

// Linear interpolation in a table held at its ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (!(at > x.front())) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double f = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

}  // namespace

void load_ground_reactions(Definition& d, const xml::Element& gr) {
  gr.warn_unknown_children({"contact", "documentation", "description", "property", "function"});
  for (const xml::Element& f : gr.children("function")) {
    f.warn("<function> in <ground_reactions> is not evaluated (JSBSim runs it as the model's pre/post function)");
  }
  for (const xml::Element& p : gr.children("property")) {
    d.catalog.set_default_value(d.catalog.intern(p.text()), p.number_attribute("value", 0.0));
  }
  // JSBSim's structure contacts default to a spring of the empty weight per foot.
  const double empty_weight_lbs = d.empty_weight_lbs;
  int i = 0;
  for (const xml::Element& ce : gr.children("contact")) {
    ce.warn_unknown_children({"location", "orientation", "static_friction", "dynamic_friction",
                              "rolling_friction", "spring_coeff", "damping_coeff", "damping_coeff_rebound",
                              "max_steer", "brake_group", "retractable", "relaxation_velocity",
                              "force_lag_filter", "wheel_slip_filter", "table", "bleed_rate", "documentation",
                              "description", "strut_force", "steerability", "castered", "pitch", "yaw", "angle"});
    Contact c;
    c.name = ce.attribute("name", "contact " + std::to_string(i));
    const std::string type = ce.attribute("type");
    if (type == "BOGEY") {
      c.bogey = true;
    } else {
      // JSBSim treats a contact of no or an unknown type as STRUCTURE
      c.bogey = false;
      if (type != "STRUCTURE") ce.warn("contact type '" + type + "' is neither BOGEY nor STRUCTURE: STRUCTURE, as JSBSim");
    }
    if (!c.bogey) {
      c.spring_lbs_ft = empty_weight_lbs;
      c.damping_lbs_ft_s = c.spring_lbs_ft;
      c.damping_rebound_lbs_ft_s = 10.0 * c.spring_lbs_ft;
      c.static_friction = 1.0;
      c.dynamic_friction = 1.0;
    }
    c.location_in = ce.required_child("location").triplet("IN");
    if (xml::Element o = ce.child("orientation"); o && c.bogey) {
      // roll, pitch, yaw (JSBSim's Euler sequence: yaw, then pitch, then roll)
      const Eigen::Vector3d a = o.triplet("RAD", true);
      const double cr = std::cos(a.x()), sr = std::sin(a.x()), cp = std::cos(a.y()), sp = std::sin(a.y()),
                   cy = std::cos(a.z()), sy = std::sin(a.z());
      Eigen::Matrix3d gear_from_body;
      gear_from_body << cp * cy, cp * sy, -sp, sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp,
          cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp;
      c.R_body_from_gear = gear_from_body;  // JSBSim's mTGear: the quaternion's matrix as it is
    }
    if (auto v = ce.optional_child_number("static_friction", "")) c.static_friction = *v;
    if (auto v = ce.optional_child_number("dynamic_friction", "")) c.dynamic_friction = *v;
    if (auto v = ce.optional_child_number("rolling_friction", "")) c.rolling_friction = *v;
    const std::string prefix = (c.bogey ? "gear/unit[" : "contact/unit[") + std::to_string(i) + "]/";
    c.compression_ft = d.catalog.intern(prefix + "compression-ft");
    c.compression_velocity_fps = d.catalog.intern(prefix + "compression-velocity-fps");
    if (xml::Element sf = ce.child("strut_force")) {
      const xml::Element fe = sf.child("function");
      if (!fe) sf.fail("<strut_force> needs a <function> (the strut force in lbs from " + prefix + "compression-ft)");
      c.strut_force = compile_function(fe, d.catalog);
      c.has_strut_function = true;
      for (const char* ignored : {"spring_coeff", "damping_coeff", "damping_coeff_rebound"}) {
        if (xml::Element e = ce.child(ignored)) {
          e.warn(std::string("<") + ignored + "> is ignored: the <strut_force> function gives the strut force (as in JSBSim)");
        }
      }
    } else {
      if (xml::Element k = ce.child("spring_coeff")) c.spring_lbs_ft = k.number("LBS/FT");
      if (xml::Element b = ce.child("damping_coeff")) read_damping(b, c.damping_lbs_ft_s, c.damping_law);
      if (xml::Element b = ce.child("damping_coeff_rebound")) {
        read_damping(b, c.damping_rebound_lbs_ft_s, c.rebound_law);
      } else if (ce.child("damping_coeff") || c.bogey) {
        c.damping_rebound_lbs_ft_s = c.damping_lbs_ft_s;
        c.rebound_law = c.damping_law;
      }
      if (!(c.spring_lbs_ft >= 0.0)) ce.fail("spring_coeff must be a number >= 0");
    }
    c.max_steer_deg = ce.child_number("max_steer", "DEG", 0.0);
    const xml::Element castered = ce.child("castered");
    if ((c.max_steer_deg == 360.0 && !castered) || (castered && castered.number() != 0.0)) {
      c.steer_type = SteerType::Castered;
    } else if (c.max_steer_deg == 0.0) {
      c.steer_type = SteerType::Fixed;
    } else {
      c.steer_type = SteerType::Steerable;
    }
    if (xml::Element st = ce.child("steerability")) {
      const std::string s = st.text();
      if (s != "STEERABLE" && s != "FIXED" && s != "CASTERED") {
        st.fail("unknown steerability '" + s + "' (STEERABLE, FIXED, CASTERED)");
      }
    }
    c.retractable = ce.child_number("retractable", "", 0.0) != 0.0;
    if (xml::Element bg = ce.child("brake_group")) {
      const std::string g = bg.text();
      if (g == "NONE" || g.empty()) c.brake_group = 0;
      else if (g == "LEFT") c.brake_group = 1;
      else if (g == "RIGHT") c.brake_group = 2;
      else if (g == "CENTER" || g == "NOSE" || g == "TAIL") c.brake_group = 3;
      else bg.fail("unknown brake_group '" + g + "' (NONE LEFT RIGHT CENTER NOSE TAIL)");
    }
    for (const xml::Element& t : ce.children("table")) {
      const std::string kind = t.attribute("name", t.attribute("type"));
      if (kind == "CORNERING_COEFF") {
        if (c.cornering_slip_deg.empty()) read_cornering_table(c, t);
      } else {
        t.warn("contact table '" + kind + "' is not used (JSBSim reads only CORNERING_COEFF)");
      }
    }
    for (const char* ignored : {"relaxation_velocity", "force_lag_filter", "wheel_slip_filter", "bleed_rate"}) {
      if (xml::Element e = ce.child(ignored)) {
        e.warn(std::string("<") + ignored + "> is ignored (as JSBSim 2020.3 ignores it)");
      }
    }
    // Published as JSBSim binds them.
    c.wow = d.catalog.intern(prefix + "WOW");
    d.catalog.set_default_value(d.catalog.intern(prefix + "x-position"), c.location_in.x());
    d.catalog.set_default_value(d.catalog.intern(prefix + "y-position"), c.location_in.y());
    d.catalog.set_default_value(d.catalog.intern(prefix + "z-position"), c.location_in.z());
    c.static_friction_coeff = d.catalog.intern(prefix + "static_friction_coeff");
    d.catalog.set_default_value(c.static_friction_coeff, c.static_friction);
    c.dynamic_friction_coeff = d.catalog.intern(prefix + "dynamic_friction_coeff");
    d.catalog.set_default_value(c.dynamic_friction_coeff, c.dynamic_friction);
    if (c.bogey) {
      c.slip_angle_deg = d.catalog.intern(prefix + "slip-angle-deg");
      c.wheel_speed_fps = d.catalog.intern(prefix + "wheel-speed-fps");
      c.side_friction_coeff = d.catalog.intern(prefix + "side_friction_coeff");
      c.rolling_friction_coeff = d.catalog.intern(prefix + "rolling_friction_coeff");
      d.catalog.set_default_value(c.rolling_friction_coeff, c.rolling_friction);
      if (c.steer_type == SteerType::Castered) {
        c.steering_angle_deg = d.catalog.intern(prefix + "steering-angle-deg");
        c.castered = d.catalog.intern(prefix + "castered");
        d.catalog.set_default_value(c.castered, 1.0);
      }
    }
    if (c.retractable) {
      c.pos_norm = d.catalog.intern(prefix + "pos-norm");
      d.catalog.set_default_value(c.pos_norm, 1.0);
    }
    if (c.steer_type != SteerType::Fixed) {
      c.steer_pos_deg = d.catalog.intern("fcs/steer-pos-deg[" + std::to_string(i) + "]");
      d.ground.any_steerable = true;
    }
    d.contacts.push_back(std::move(c));
    ++i;
  }
  GroundInputs& in = d.ground;
  in.steer_cmd_norm = d.catalog.intern("fcs/steer-cmd-norm");
  in.brake_cmd_norm[1] = d.catalog.intern("fcs/left-brake-cmd-norm");
  in.brake_cmd_norm[2] = d.catalog.intern("fcs/right-brake-cmd-norm");
  in.brake_cmd_norm[3] = d.catalog.intern("fcs/center-brake-cmd-norm");
  in.gear_pos_norm = d.catalog.intern("gear/gear-pos-norm");
  d.catalog.set_default_value(in.gear_pos_norm, 1.0);
  d.catalog.set_default_value(d.catalog.intern("gear/num-units"), static_cast<double>(d.contacts.size()));
}

void default_steering(const Definition& d, double* v) {
  const double cmd = v[d.ground.steer_cmd_norm];
  for (const Contact& c : d.contacts) {
    if (c.steer_pos_deg != kNoProperty) v[c.steer_pos_deg] = cmd * c.max_steer_deg;
  }
}

bool contact_loads(ModelImpl& m, double* v, double dt_s, bool trimming, Eigen::Vector3d& f_lbs,
                   Eigen::Vector3d& m_lbsft) {
  const Definition& d = *m.def;
  GroundState& g = m.ground;
  if (g.contacts.size() != d.contacts.size()) g.contacts.assign(d.contacts.size(), ContactState{});
  g.constraints.clear();
  const Eigen::Matrix3d& R_ned_b = m.R_ned_from_body;
  const double h_cg_ft = m.state.altitude_agl_m * (1.0 / u::kFtToM);
  const Eigen::Vector3d uvw_fps = m.state.velocity_body_m_s * (1.0 / u::kFtToM);
  const Eigen::Vector3d& pqr = m.state.body_rates_rad_s;
  // the ground's upward normal in body axes
  const Eigen::Vector3d normal_b(-R_ned_b(2, 0), -R_ned_b(2, 1), -R_ned_b(2, 2));
  bool any_bogey_wow = false, keep_active = false;
  for (std::size_t i = 0; i < d.contacts.size(); ++i) {
    const Contact& c = d.contacts[i];
    ContactState& s = g.contacts[i];
    double gear_pos = 1.0;
    if (c.retractable) {
      const double fcs_pos = v[d.ground.gear_pos_norm];
      if (s.use_fcs_gear_pos || fcs_pos != 1.0) {
        s.use_fcs_gear_pos = true;
        gear_pos = fcs_pos;
      } else {
        gear_pos = v[c.pos_norm];
      }
    }
    if (gear_pos > 0.99) {
      const Eigen::Vector3d r_b = structural_to_body(c.location_in - m.mass.cg_in);
      // height of the uncompressed wheel above the ground (the local z of r_b is its depth)
      const double height = h_cg_ft - (R_ned_b(2, 0) * r_b.x() + R_ned_b(2, 1) * r_b.y() + R_ned_b(2, 2) * r_b.z());
      if (height < 0.0) {
        s.wow = true;
        double compression = 0.0, strut_axis_z = -1.0;
        Eigen::Vector3d displacement;
        if (c.bogey) {
          strut_axis_z = (c.R_body_from_gear.transpose() * normal_b).z();  // the normal along the strut
          const double projection = -strut_axis_z;
          compression = projection > 0.0 ? -height / projection : 0.0;
          displacement = c.R_body_from_gear * Eigen::Vector3d(0.0, 0.0, -compression);
        } else {
          compression = -height;
          displacement = compression * normal_b;
        }
        const Eigen::Vector3d contact = r_b + displacement;
        const Eigen::Vector3d velocity = uvw_fps + pqr.cross(contact);
        s.wheel_velocity_fps = c.R_body_from_gear.transpose() * velocity;
        // steering
        if (c.steer_type == SteerType::Steerable) {
          s.steer_rad = v[c.steer_pos_deg] * u::kDegToRad;
        } else if (c.steer_type == SteerType::Castered) {
          if (v[c.castered] != 0.0) {
            const Eigen::Vector3d& w = s.wheel_velocity_fps;
            if (w.x() * w.x() + w.y() * w.y() > 0.1 * 0.1) s.steer_rad = std::atan2(w.y(), std::fabs(w.x()));
          } else {
            s.steer_rad = v[c.steer_pos_deg] * u::kDegToRad;
          }
        } else {
          s.steer_rad = 0.0;
        }
        // wheel frame on the ground (the steering angle's cosine and sine kept while it holds)
        if (s.steer_rad != s.trig_steer_rad) {
          s.trig_steer_rad = s.steer_rad;
          s.cos_steer = std::cos(s.steer_rad);
          s.sin_steer = std::sin(s.steer_rad);
        }
        Eigen::Vector3d roll = c.R_body_from_gear * Eigen::Vector3d(s.cos_steer, s.sin_steer, 0.0);
        Eigen::Vector3d side = normal_b.cross(roll);
        roll -= roll.dot(normal_b) * normal_b;
        roll.normalize();
        side.normalize();
        const Eigen::Vector3d v_ground(roll.dot(velocity), side.dot(velocity), normal_b.dot(velocity));
        double compression_speed = 0.0;
        if (!trimming && dt_s > 0.0) {
          compression_speed = -v_ground.z();
          if (c.bogey) compression_speed /= -strut_axis_z;
          const double max_speed = compression / dt_s;
          if (std::fabs(compression_speed) > max_speed) compression_speed = std::copysign(max_speed, compression_speed);
        }
        v[c.compression_ft] = compression;
        v[c.compression_velocity_fps] = compression_speed;
        // strut force (<= 0: pushing the aircraft off the ground)
        double strut = 0.0;
        if (c.has_strut_function) {
          strut = std::min(c.strut_force.evaluate(v, &m.rng), 0.0);
        } else {
          double damping;
          if (compression_speed >= 0.0) {
            damping = c.damping_law == DampingLaw::Linear ? -compression_speed * c.damping_lbs_ft_s
                                                          : -compression_speed * compression_speed * c.damping_lbs_ft_s;
          } else {
            damping = c.rebound_law == DampingLaw::Linear
                          ? -compression_speed * c.damping_rebound_lbs_ft_s
                          : compression_speed * compression_speed * c.damping_rebound_lbs_ft_s;
          }
          strut = std::min(-compression * c.spring_lbs_ft + damping, 0.0);
        }
        const double normal_lbs = strut == 0.0 ? 0.0 : c.bogey ? strut / strut_axis_z : -strut;
        const Eigen::Vector3d f_normal = normal_lbs * normal_b;
        f_lbs += f_normal;
        m_lbsft += contact.cross(f_normal);
        // friction coefficients and constraints
        const double mu_static = v[c.static_friction_coeff];
        if (c.bogey) {
          any_bogey_wow = true;
          if (v_ground.x() * v_ground.x() + v_ground.y() * v_ground.y() > 1e-6) {
            s.wheel_slip_deg = -std::atan2(v_ground.y(), std::fabs(v_ground.x())) * u::kRadToDeg;
          }
          const double mu_rolling = v[c.rolling_friction_coeff];
          double mu_brake = mu_rolling;
          if (c.brake_group != 0) mu_brake += v[d.ground.brake_cmd_norm[c.brake_group]] * (mu_static - mu_rolling);
          double mu_side;
          if (!c.cornering_slip_deg.empty()) {
            mu_side = interpolate(c.cornering_slip_deg, c.cornering_coeff, s.wheel_slip_deg);
          } else {
            // Pacejka's curve of the slip angle, kept while the slip angle holds
            if (s.wheel_slip_deg != s.curve_slip_deg) {
              s.curve_slip_deg = s.wheel_slip_deg;
              const double bs = 0.06 * s.wheel_slip_deg;
              s.curve_value = std::sin(2.8 * std::atan(bs - 1.03 * (bs - std::atan(bs))));
            }
            mu_side = mu_static * s.curve_value;
          }
          v[c.slip_angle_deg] = s.wheel_slip_deg;
          v[c.side_friction_coeff] = mu_side;
          const double roll_max = std::fabs(mu_brake * normal_lbs), side_max = std::fabs(mu_side * normal_lbs);
          s.multiplier_lbs[0] = std::clamp(s.multiplier_lbs[0], -roll_max, roll_max);
          s.multiplier_lbs[1] = std::clamp(s.multiplier_lbs[1], -side_max, side_max);
          g.constraints.push_back({roll, contact, -roll_max, roll_max, static_cast<int>(i), 0});
          g.constraints.push_back({side, contact, -side_max, side_max, static_cast<int>(i), 1});
        } else if (v_ground.x() * v_ground.x() + v_ground.y() * v_ground.y() > 1e-6) {
          // sliding: against the velocity, up to the dynamic coefficient
          const Eigen::Vector2d dir = Eigen::Vector2d(v_ground.x(), v_ground.y()).normalized();
          const double bound = std::fabs(v[c.dynamic_friction_coeff] * normal_lbs);
          s.multiplier_lbs[2] = std::clamp(s.multiplier_lbs[2], -bound, 0.0);
          g.constraints.push_back({roll * dir.x() + side * dir.y(), contact, -bound, 0.0, static_cast<int>(i), 2});
        } else {
          const double bound = std::fabs(mu_static * normal_lbs);
          s.multiplier_lbs[0] = std::clamp(s.multiplier_lbs[0], -bound, bound);
          s.multiplier_lbs[1] = std::clamp(s.multiplier_lbs[1], -bound, bound);
          g.constraints.push_back({roll, contact, -bound, bound, static_cast<int>(i), 0});
          g.constraints.push_back({side, contact, -bound, bound, static_cast<int>(i), 1});
        }
      } else {
        s.wow = false;
        v[c.compression_ft] = 0.0;
        v[c.compression_velocity_fps] = 0.0;
        s.wheel_slip_deg = 0.0;
        if (c.bogey) v[c.slip_angle_deg] = 0.0;
        s.multiplier_lbs[0] = s.multiplier_lbs[1] = s.multiplier_lbs[2] = 0.0;
        s.steer_rad *= std::max(gear_pos - 0.8, 0.0) / 0.2;  // back to neutral between 1 and 0.8
      }
    }
    if (!s.wow) {
      // the wheel spins down slowly
      s.wheel_velocity_fps.x() = std::max(s.wheel_velocity_fps.x() - 13.0 * dt_s, 0.0);
    }
    v[c.wow] = s.wow ? 1.0 : 0.0;
    if (c.bogey) {
      if (s.steer_rad != s.trig_steer_rad) {
        s.trig_steer_rad = s.steer_rad;
        s.cos_steer = std::cos(s.steer_rad);
        s.sin_steer = std::sin(s.steer_rad);
      }
      v[c.wheel_speed_fps] = s.wheel_velocity_fps.x() * s.cos_steer + s.wheel_velocity_fps.y() * s.sin_steer;
      if (c.steering_angle_deg != kNoProperty) v[c.steering_angle_deg] = s.steer_rad * u::kRadToDeg;
    }
    keep_active = keep_active || s.wow || s.wheel_velocity_fps.x() > 0.0;
  }
  v[index(CoreProperty::GearWowAny)] = any_bogey_wow ? 1.0 : 0.0;
  g.active = keep_active;
  return !g.constraints.empty();
}

void resolve_friction(ModelImpl& m, double dt_s, const Eigen::Vector3d& f_total_lbs,
                      const Eigen::Vector3d& m_total_lbsft, Eigen::Vector3d& f_friction_lbs,
                      Eigen::Vector3d& m_friction_lbsft) {
  GroundState& g = m.ground;
  const std::size_t n = g.constraints.size();
  f_friction_lbs.setZero();
  m_friction_lbsft.setZero();
  if (n == 0) return;
  // Mass properties in slugs and slug*ft^2.
  const double mass_slug = m.mass.mass_kg / u::kSlugToKg;
  const Eigen::Matrix3d J = m.mass.inertia_matrix_kg_m2() * (1.0 / u::kSlugFt2ToKgM2);
  const Eigen::Matrix3d J_inv = m.mass.inverse_inertia_matrix() * u::kSlugFt2ToKgM2;
  // The accelerations without friction, relative to the Earth, in body axes (JSBSim's
  // FGAccelerations: uvw-dot with the Coriolis, centripetal and gravitational terms, pqr-dot).
  const Eigen::Matrix3d R_b_i = m.R_eci_from_body().transpose();
  const Eigen::Vector3d omega_e_b = R_b_i * Eigen::Vector3d(0.0, 0.0, m.earth_rate());
  const Eigen::Vector3d uvw = m.state.velocity_body_m_s * (1.0 / u::kFtToM);
  const Eigen::Vector3d& pqr = m.state.body_rates_rad_s;
  const Eigen::Vector3d& pqr_i = m.x.omega_body_rad_s;
  const Eigen::Vector3d omega_i(0.0, 0.0, m.earth_rate());
  const Eigen::Vector3d gravity_b = R_b_i * m.gravitation_at_state() * (1.0 / u::kFtToM);
  const Eigen::Vector3d centripetal_b = R_b_i * omega_i.cross(omega_i.cross(m.x.r_eci_m)) * (1.0 / u::kFtToM);
  Eigen::Vector3d vdot = f_total_lbs / mass_slug - (pqr + 2.0 * omega_e_b).cross(uvw) - centripetal_b + gravity_b;
  Eigen::Vector3d wdot = J_inv * (m_total_lbsft - pqr_i.cross(J * pqr_i)) - pqr_i.cross(omega_e_b);
  if (dt_s > 0.0) {  // what stops the contact points' sliding within the step
    vdot += uvw / dt_s;
    wdot += pqr / dt_s;
  }
  // The system J M^-1 J^T lambda = -J (vdot, wdot), each row divided by its diagonal element.
  std::vector<double>& a = m.ground_scratch;
  a.assign(n * n + 4 * n, 0.0);  // the matrix, then rhs, values and bounds
  double* rhs = a.data() + n * n;
  for (std::size_t i = 0; i < n; ++i) {
    const FrictionConstraint& ci = g.constraints[i];
    const Eigen::Vector3d v1 = ci.direction_body / mass_slug;
    const Eigen::Vector3d v2 = J_inv * ci.arm_body_ft.cross(ci.direction_body);
    for (std::size_t j = 0; j < i; ++j) a[i * n + j] = a[j * n + i];
    for (std::size_t j = i; j < n; ++j) {
      const FrictionConstraint& cj = g.constraints[j];
      a[i * n + j] = cj.direction_body.dot(v1 + v2.cross(cj.arm_body_ft));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const FrictionConstraint& ci = g.constraints[i];
    const double diagonal = a[i * n + i];
    rhs[i] = -ci.direction_body.dot(vdot + wdot.cross(ci.arm_body_ft)) / diagonal;
    for (std::size_t j = 0; j < n; ++j) a[i * n + j] /= diagonal;
  }
  // Projected Gauss-Seidel from the last step's values (lambda: a copy, bounds beside it).
  double* lambda = rhs + n;
  double* lo = lambda + n;
  double* hi = lo + n;
  for (std::size_t i = 0; i < n; ++i) {
    const FrictionConstraint& c = g.constraints[i];
    lambda[i] = g.contacts[static_cast<std::size_t>(c.contact)].multiplier_lbs[c.slot];
    lo[i] = c.min_lbs;
    hi[i] = c.max_lbs;
  }
  for (int iteration = 0; iteration < 50; ++iteration) {
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double before = lambda[i];
      const double* row = a.data() + i * n;
      double step = rhs[i];
      for (std::size_t j = 0; j < n; ++j) step -= row[j] * lambda[j];
      lambda[i] = std::clamp(before + step, lo[i], hi[i]);
      change += std::fabs(lambda[i] - before);
    }
    if (change < 1e-5) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const FrictionConstraint& ci = g.constraints[i];
    g.contacts[static_cast<std::size_t>(ci.contact)].multiplier_lbs[ci.slot] = lambda[i];
    const Eigen::Vector3d f = lambda[i] * ci.direction_body;
    f_friction_lbs += f;
    m_friction_lbsft += ci.arm_body_ft.cross(f);
  }
}

void hold_down_loads(ModelImpl& m) {
  // Velocity and rates relative to the Earth held: the inertial acceleration of a point moving
  // at v_rel in the Earth's frame without accelerating in it, Omega x (Omega x r) + 2 Omega x v_rel,
  // and the inertial rates turning with the Earth, d(omega_i)/dt = Omega_b x omega_i (body axes).
  const RigidState& x = m.x;
  const Eigen::Vector3d omega(0.0, 0.0, m.earth_rate());
  const Eigen::Vector3d v_rel = x.v_eci_m_s - omega.cross(x.r_eci_m);
  const Eigen::Vector3d a_eci = omega.cross(omega.cross(x.r_eci_m)) + 2.0 * omega.cross(v_rel);
  const Eigen::Matrix3d R_b_i = m.R_eci_from_body().transpose();
  m.loads.force_n = R_b_i * ((a_eci - m.gravitation_at_state()) * m.mass.mass_kg);
  const Eigen::Vector3d omega_b = R_b_i * omega;
  const Eigen::Vector3d& w = x.omega_body_rad_s;
  const Eigen::Matrix3d J = m.mass.inertia_matrix_kg_m2();
  m.loads.moment_nm = J * omega_b.cross(w) + w.cross(J * w);
  m.constraint_loads = m.loads;
  m.have_constraint_loads = true;
}

}  // namespace fdm::internal
