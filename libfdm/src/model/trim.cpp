// Trim: Newton iteration on controls and attitude to zero the body accelerations, and the
// property writes that JSBSim treats as actions.
#include <cmath>
#include <functional>
#include <sstream>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "systems/systems.hpp"

namespace fdm {

namespace u = units;

namespace internal {
void set_rigid_state(ModelImpl& m, double lat, double lon, double alt, const Eigen::Matrix3d& R_ned_b,
                     const Eigen::Vector3d& v_body_earth, const Eigen::Vector3d& w_body_earth);
Eigen::Matrix3d R_ned_from_euler(double phi, double theta, double psi);
void settle_outputs(ModelImpl& m, double* v);
}  // namespace internal

namespace {

struct TrimVariable {
  const char* name;
  double value, lo, hi, delta;
};

// The accelerations trim drives to zero: body-axis derivatives of the Earth-relative velocity
// (udot, vdot, wdot) and of the body rates (pdot, qdot, rdot), in that order.
enum class Acceleration { Udot, Vdot, Wdot, Pdot, Qdot, Rdot };

struct Residual {
  Acceleration which;
  const char* name;  // for messages
  double tolerance;
};

}  // namespace

void Model::trim(TrimMode mode) {
  internal::ModelImpl& m = *impl_;
  if (m.diverged) throw TrimError("trim: the model has diverged; set initial conditions first");
  if (m.ic_dirty) {
    // ic/ properties were written since the initial conditions were set: as JSBSim's FGTrim, which
    // initialises from its (changed) initial conditions, start from the state they give (a copy
    // of the model is set to them, so that this one keeps its FCS and engine state and time).
    Model probe(*this);
    probe.set_initial_conditions(m.last_ic);
    m.ic_state = probe.impl_->ic_state;
    m.ic_dirty = false;
    internal::publish_ic_properties(m.ic_properties, m.last_ic, m.ic_state, values_.data());
  }
  const std::vector<double> saved_values = values_;
  const internal::RigidState saved_state = m.x;
  // As JSBSim, the trim starts from the last initial conditions (position, airspeed, heading,
  // bank, flight path), not from wherever the model has flown since; controls keep their values.
  const ModelState s0 = m.have_ic ? m.ic_state : m.state;
  double* v = values_.data();
  const internal::Definition& d = *m.def;
  const int engines = d.has_propulsion ? d.propulsion->engine_count() : 0;

  // What stays fixed: position, airspeed, heading, bank (turn), flight path angle.
  const double lat = s0.latitude_geod_rad, lon = s0.longitude_rad;
  const double alt0 = s0.altitude_msl_m;
  const double vt = s0.true_airspeed_m_s;
  const double psi = s0.psi_rad;
  const double phi_turn = mode == TrimMode::CoordinatedTurn ? s0.phi_rad : 0.0;
  const double gamma0 = s0.ground_speed_m_s > 0.1 || std::abs(s0.velocity_ned_m_s.z()) > 0.1
                            ? std::atan2(-s0.velocity_ned_m_s.z(), s0.ground_speed_m_s)
                            : 0.0;
  // JSBSim's turn trim varies the sideslip through FGInitialCondition::SetBetaRadIC, which keeps
  // the airspeed vector (size and direction, climb included) and turns the heading instead: the
  // trimmed aircraft flies the initial conditions' air track, its nose off it by the sideslip and
  // by the bank's share of the angle of attack. The azimuth of the initial air velocity:
  const Eigen::Vector3d v_air_ic_ned = s0.velocity_ned_m_s - s0.wind_ned_m_s;
  const double air_track_ic = std::hypot(v_air_ic_ned.x(), v_air_ic_ned.y()) > 0.1
                                  ? std::atan2(v_air_ic_ned.y(), v_air_ic_ned.x())
                                  : s0.psi_rad;
  if (mode != TrimMode::Ground && vt < 1.0) {
    throw TrimError("trim " + std::string(to_string(mode)) + ": the airspeed is " + std::to_string(vt) +
                    " m/s; set a flying speed first");
  }
  const Eigen::Vector3d wind_ned = m.wind.wind_ned_m_s();
  const GravitationModel gm = m.options.gravity == GravityModel::Wgs84J2 ? GravitationModel::J2 : GravitationModel::Spherical;

  // Control properties: trim commands when the aircraft's FCS uses them, else the surfaces.
  PropertyIndex pitch = m.pitch_trim_cmd != kNoProperty ? m.pitch_trim_cmd : m.elevator_cmd;
  // As JSBSim's full and turn trims: the lateral axes are trimmed with the aileron and rudder
  // commands (the roll and yaw trim commands when the aircraft has no such commands).
  PropertyIndex roll = m.aileron_cmd != kNoProperty ? m.aileron_cmd : m.roll_trim_cmd;
  PropertyIndex yaw = m.rudder_cmd != kNoProperty ? m.rudder_cmd : m.yaw_trim_cmd;

  std::vector<TrimVariable> vars;
  std::vector<Residual> res;
  enum Var { kAlpha, kThrottle, kPitch, kBeta, kRoll, kYaw, kGamma, kAlt, kTheta, kPhi };
  std::vector<Var> ids;
  auto add = [&](Var id, const char* n, double val, double lo, double hi, double delta) {
    vars.push_back({n, val, lo, hi, delta});
    ids.push_back(id);
  };
  if (mode == TrimMode::Ground) {
    add(kAlt, "altitude", alt0, alt0 - 50.0, alt0 + 50.0, 1e-3);
    add(kTheta, "theta", s0.theta_rad, -0.5, 0.5, 1e-4);
    add(kPhi, "phi", s0.phi_rad, -0.5, 0.5, 1e-4);
    res = {{Acceleration::Wdot, "wdot", 1e-3}, {Acceleration::Qdot, "qdot", 1e-4}, {Acceleration::Pdot, "pdot", 1e-4}};
  } else {
    add(kAlpha, "alpha", s0.alpha_rad, d.alpha_limit_min_rad > -1.0 ? d.alpha_limit_min_rad : -0.35,
        d.alpha_limit_max_rad < 1.0 ? d.alpha_limit_max_rad : 0.45, 1e-5);
    // A closed throttle leaves the engine at idle where thrust hardly responds: start from half.
    if (engines > 0) {
      const double t0 = v[m.throttle_cmd[0]];
      // A coarse difference step: manifold pressure hardly responds near full throttle.
      add(kThrottle, "throttle", t0 < 0.05 ? 0.5 : t0, 0.0, 1.0, 1e-2);
    }
    else add(kGamma, "gamma", gamma0, -0.6, 0.3, 1e-5);
    if (pitch == kNoProperty) throw TrimError("trim: the aircraft has neither fcs/pitch-trim-cmd-norm nor fcs/elevator-cmd-norm");
    add(kPitch, "pitch trim", v[pitch], -1.0, 1.0, 1e-4);
    res = {{Acceleration::Udot, "udot", 1e-3}, {Acceleration::Wdot, "wdot", 1e-3}, {Acceleration::Qdot, "qdot", 1e-4}};
    if (mode == TrimMode::Full || mode == TrimMode::CoordinatedTurn) {
      if (roll == kNoProperty || yaw == kNoProperty) throw TrimError("trim: the aircraft lacks roll or yaw controls for a full trim");
      // Full trim (JSBSim tFull): bank balances the side force with zero sideslip. Turn trim
      // (tTurn): the bank is given, sideslip balances the side force.
      if (mode == TrimMode::Full) add(kPhi, "phi", 0.0, -0.5, 0.5, 1e-5);
      else add(kBeta, "beta", 0.0, -0.3, 0.3, 1e-5);
      add(kRoll, "roll trim", v[roll], -1.0, 1.0, 1e-4);
      add(kYaw, "yaw trim", v[yaw], -1.0, 1.0, 1e-4);
      res.push_back({Acceleration::Vdot, "vdot", 1e-3});
      res.push_back({Acceleration::Pdot, "pdot", 1e-4});
      res.push_back({Acceleration::Rdot, "rdot", 1e-4});
    }
  }
  const std::size_t n = vars.size();
  const bool cl_squared_read = d.catalog.referenced(CoreProperty::AeroClSquared);
  // Sets the state for the variables, runs the model without advancing it, returns residuals.
  auto evaluate = [&](const std::vector<double>& x) {
    double alpha = 0, beta = 0, gamma = gamma0, theta = s0.theta_rad, phi = phi_turn, alt = alt0, heading = psi;
    for (std::size_t i = 0; i < n; ++i) {
      switch (ids[i]) {
        case kAlpha: alpha = x[i]; break;
        case kBeta: beta = x[i]; break;
        case kGamma: gamma = x[i]; break;
        case kAlt: alt = x[i]; break;
        case kTheta: theta = x[i]; break;
        case kPhi: phi = x[i]; break;
        case kThrottle: for (PropertyIndex t : m.throttle_cmd) v[t] = x[i]; break;
        case kPitch: v[pitch] = x[i]; break;
        case kRoll: v[roll] = x[i]; break;
        case kYaw: v[yaw] = x[i]; break;
      }
    }
    Eigen::Vector3d v_body = Eigen::Vector3d::Zero(), w_body = Eigen::Vector3d::Zero();
    if (mode != TrimMode::Ground) {
      const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
      const double a = ca * cb, b = sb * std::sin(phi) + sa * cb * std::cos(phi);
      const double r = std::hypot(a, b);
      theta = std::asin(std::clamp(std::sin(gamma) / r, -1.0, 1.0)) + std::atan2(b, a);
      if (mode == TrimMode::CoordinatedTurn) {
        // the heading that puts the air velocity on the initial air track (see air_track_ic)
        const Eigen::Vector3d v_air_ned = internal::R_ned_from_euler(phi, theta, 0.0) *
                                          Eigen::Vector3d(ca * cb, sb, sa * cb);
        heading = air_track_ic - std::atan2(v_air_ned.y(), v_air_ned.x());
      }
      const Eigen::Matrix3d R = internal::R_ned_from_euler(phi, theta, heading);
      v_body = Eigen::Vector3d(vt * ca * cb, vt * sb, vt * sa * cb) + R.transpose() * wind_ned;
      if (mode == TrimMode::CoordinatedTurn) {
        // JSBSim's FGTrim::updateRates: psidot = g tan(phi) / u, g the gravitation at the
        // aircraft, u the body-axis velocity along x
        const double g_here = internal::planet_gravitation(m.def->planet,
                                                           internal::planet_ecef(m.def->planet, GeodeticPosition{lat, lon, alt}),
                                                           gm == GravitationModel::J2).norm();
        const double psidot = g_here * std::tan(phi) / v_body.x();
        w_body = psidot * Eigen::Vector3d(-std::sin(theta), std::sin(phi) * std::cos(theta), std::cos(phi) * std::cos(theta));
      }
    }
    const Eigen::Matrix3d R_ned_b = internal::R_ned_from_euler(phi, theta, heading);
    internal::set_rigid_state(m, lat, lon, alt, R_ned_b, v_body, w_body);
    internal::publish_outputs(m, v, nullptr);
    internal::StepContext ctx{v, 0.0, &m.rng, true};
    d.systems->run(ctx);
    // The engines go to their steady state at these conditions inside compute_loads (the
    // propulsion settles them when ctx.trimming: manifold pressure, governed blade angle, rpm
    // at the torque balance; running engines kept running), and no fuel is drawn.
    internal::compute_loads(m, v, ctx);
    // aero/cl-squared is the lift coefficient of the last loads, squared (JSBSim's, one frame
    // old): within a trim the last loads are the previous evaluation's, at other values of the
    // variables, so an aircraft whose drag reads it (the 737's induced drag) saw each evaluation
    // depend on the one before and the differences went wrong (the trim failed at a quarter
    // throttle). JSBSim's trim runs the model again and again until it settles, which leaves the
    // coefficient consistent with the state: evaluate again until it is (a few passes).
    if (cl_squared_read) {
      for (int pass = 0; pass < 6; ++pass) {
        const double before = v[fdm::index(CoreProperty::AeroClSquared)];
        internal::publish_outputs(m, v, nullptr);
        if (std::abs(v[fdm::index(CoreProperty::AeroClSquared)] - before) <= 1e-12 * std::max(1.0, before)) break;
        d.systems->run(ctx);
        internal::compute_loads(m, v, ctx);
      }
    }
    // Body-frame accelerations of the Earth-relative velocity and body rates.
    const Eigen::Vector3d f_m = m.loads.force_n / m.mass.mass_kg;
    // Gravity as felt in the rotating Earth frame (gravitation plus centrifugal), body axes.
    const Eigen::Vector3d r_ecef = internal::planet_ecef(m.def->planet, GeodeticPosition{lat, lon, alt});
    const double w_e = m.earth_rate();
    const Eigen::Vector3d g_ecef =
        internal::planet_gravitation(m.def->planet, r_ecef, gm == GravitationModel::J2) +
        w_e * w_e * Eigen::Vector3d(r_ecef.x(), r_ecef.y(), 0.0);
    const Eigen::Vector3d g_b = R_ned_b.transpose() * (R_ecef_from_ned(lat, lon).transpose() * g_ecef);
    const Eigen::Vector3d acc = f_m + g_b - w_body.cross(v_body);
    const Eigen::Matrix3d J = m.mass.inertia_matrix_kg_m2();
    const Eigen::Vector3d wdot = m.mass.inverse_inertia_matrix() * (m.loads.moment_nm - w_body.cross(J * w_body));
    std::vector<double> r;
    r.reserve(res.size());
    for (const Residual& rr : res) {
      switch (rr.which) {
        case Acceleration::Udot: r.push_back(acc.x()); break;
        case Acceleration::Vdot: r.push_back(acc.y()); break;
        case Acceleration::Wdot: r.push_back(acc.z()); break;
        case Acceleration::Pdot: r.push_back(wdot.x()); break;
        case Acceleration::Qdot: r.push_back(wdot.y()); break;
        case Acceleration::Rdot: r.push_back(wdot.z()); break;
      }
    }
    return r;
  };
  auto converged = [&](const std::vector<double>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!(std::abs(r[i]) < res[i].tolerance)) return false;
    }
    return true;
  };
  auto norm = [&](const std::vector<double>& r) {
    double s = 0;
    for (std::size_t i = 0; i < r.size(); ++i) s += (r[i] / res[i].tolerance) * (r[i] / res[i].tolerance);
    return std::sqrt(s);
  };

  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(vars[i].value, vars[i].lo, vars[i].hi);
  std::vector<double> r = evaluate(x);
  bool ok = converged(r);
  for (int iter = 0; iter < 60 && !ok; ++iter) {
    Eigen::MatrixXd jac(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> xp = x;
      double h = vars[j].delta;
      if (xp[j] + h > vars[j].hi) h = -h;
      xp[j] += h;
      const std::vector<double> rp = evaluate(xp);
      for (std::size_t i = 0; i < r.size(); ++i) jac(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (rp[i] - r[i]) / h;
    }
    // Levenberg-Marquardt on the tolerance-scaled residuals: a Gauss-Newton step first, more
    // damping (toward steepest descent) while the scaled residual does not decrease.
    const Eigen::Index nr = static_cast<Eigen::Index>(r.size());
    Eigen::VectorXd rv(nr);
    for (Eigen::Index i = 0; i < nr; ++i) {
      rv[i] = r[static_cast<std::size_t>(i)] / res[static_cast<std::size_t>(i)].tolerance;
      jac.row(i) /= res[static_cast<std::size_t>(i)].tolerance;
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd jtr = jac.transpose() * rv;
    const double n0 = norm(r);
    bool improved = false;
    double lambda = 0.0;
    for (int k = 0; k < 14 && !improved; ++k) {
      Eigen::MatrixXd a = jtj;
      for (Eigen::Index j = 0; j < a.rows(); ++j) a(j, j) += lambda * std::max(jtj(j, j), 1e-12);
      const Eigen::VectorXd dx = k == 0 ? Eigen::VectorXd(jac.completeOrthogonalDecomposition().solve(-rv))
                                        : Eigen::VectorXd(a.ldlt().solve(-jtr));
      lambda = lambda == 0.0 ? 1e-3 : lambda * 10.0;
      if (!dx.allFinite()) continue;
      // No variable moves by more than a quarter of its range in one iteration.
      double scale = 1.0;
      for (std::size_t j = 0; j < n; ++j) {
        const double max_step = 0.25 * (vars[j].hi - vars[j].lo);
        const double step_j = std::abs(dx[static_cast<Eigen::Index>(j)]);
        if (step_j > max_step) scale = std::min(scale, max_step / step_j);
      }
      std::vector<double> xn = x;
      for (std::size_t j = 0; j < n; ++j) xn[j] = std::clamp(x[j] + scale * dx[static_cast<Eigen::Index>(j)], vars[j].lo, vars[j].hi);
      const std::vector<double> rn = evaluate(xn);
      if (norm(rn) < n0) {
        x = xn;
        r = rn;
        improved = true;
      }
    }
    if (!improved) break;
    ok = converged(r);
  }
  if (!ok) {
    std::ostringstream msg;
    msg << "trim " << to_string(mode) << " failed:";
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!(std::abs(r[i]) < res[i].tolerance)) msg << " " << res[i].name << "=" << r[i] << " (tolerance " << res[i].tolerance << ")";
    }
    msg << "; controls at";
    for (std::size_t j = 0; j < n; ++j) {
      msg << " " << vars[j].name << "=" << x[j];
      if (x[j] <= vars[j].lo || x[j] >= vars[j].hi) msg << " (at its limit)";
    }
    values_ = saved_values;
    m.x = saved_state;
    internal::settle_outputs(m, values_.data());
    throw TrimError(msg.str());
  }
  evaluate(x);
  internal::settle_outputs(m, v);
}

void Model::set_property(PropertyIndex index, double value) {
  if (index < 0 || static_cast<std::size_t>(index) >= values_.size()) {
    throw Error("set_property: index " + std::to_string(index) + " is out of range (0.." +
                std::to_string(values_.size()) + ")");
  }
  refresh_outputs(index);  // a deferred output computed later would overwrite the value written
  values_[static_cast<std::size_t>(index)] = value;
  const internal::Definition& d = *impl_->def;
  if (index == d.simulation_do_simple_trim) {
    const int mode = static_cast<int>(value);
    switch (mode) {
      // JSBSim's trim modes (FGTrim): 0 longitudinal, 1 full, 2 ground, 3 pull-up, 4 custom, 5
      // turn, 6 none. A pull-up trims the full set of axes for the target load factor, which is
      // 1 here (init files' <targetNlf> other than 1 are warned about), so it is the full trim.
      // Custom (axes added through JSBSim's C++ API only, none from a script) and none trim
      // nothing there: the write does nothing here either (checked with the 2020.3 binary).
      // Other values stop JSBSim with an exception.
      case 0: trim(TrimMode::Longitudinal); break;
      case 1: trim(TrimMode::Full); break;
      case 2: trim(TrimMode::Ground); break;
      case 3: trim(TrimMode::Full); break;
      case 4: break;
      case 5: trim(TrimMode::CoordinatedTurn); break;
      case 6: break;
      default:
        throw Error("simulation/do_simple_trim = " + std::to_string(mode) +
                    ": JSBSim's trim modes are 0 (longitudinal), 1 (full), 2 (ground), 3 (pull-up), 4 (custom), "
                    "5 (turn), 6 (none)");
    }
  } else if (index == d.propulsion_set_running) {
    const int e = static_cast<int>(value);
    if (e >= -1) {
      const int n = impl_->definition->engine_count();
      if (e >= n) {
        throw Error("propulsion/set-running = " + std::to_string(e) + ": engine " + std::to_string(e) +
                    " does not exist (the aircraft has " + std::to_string(n) + ")");
      }
      // as JSBSim: the property write leaves the mixture command (written before it) as it is
      if (d.has_propulsion) d.propulsion->set_running(values_.data(), e, true, true);
    }
  } else if (index == d.simulation_integrator[0] || index == d.simulation_integrator[1] ||
             index == d.simulation_integrator[2] || index == d.simulation_integrator[3]) {
    // A write of any of JSBSim's four integrator properties (a script's <property value=> or
    // <set>) switches every state group to the integrators those properties name (JSBSim's
    // numbers; the groups not written keep JSBSim's defaults), as JSBSim integrates.
    IntegratorOptions io;
    Integrator* groups[4] = {&io.rotational_rate, &io.translational_rate, &io.rotational_position, &io.translational_position};
    for (int k = 0; k < 4; ++k) {
      const double n = values_[static_cast<std::size_t>(d.simulation_integrator[k])];
      switch (static_cast<int>(n)) {
        case 0: *groups[k] = Integrator::None; break;
        case 1: *groups[k] = Integrator::RectangularEuler; break;
        case 2: *groups[k] = Integrator::Trapezoidal; break;
        case 3: *groups[k] = Integrator::AdamsBashforth2; break;
        case 4: *groups[k] = Integrator::AdamsBashforth3; break;
        case 5: *groups[k] = Integrator::AdamsBashforth4; break;
        case 6:
        case 7:
        case 8:
          if (k == 2) {
            // JSBSim's quaternion integrators (Buss 1st and 2nd order, local linearisation):
            // not in libfdm; the attitude is integrated by rectangular Euler instead
            *groups[k] = Integrator::RectangularEuler;
            break;
          }
          [[fallthrough]];
        default:
          throw Error(d.catalog.name(d.simulation_integrator[k]) + " = " + std::to_string(n) +
                      ": JSBSim's integrators are 0 (none), 1 (rectangular Euler), 2 (trapezoidal), 3, 4, 5 "
                      "(Adams-Bashforth 2, 3, 4), and for position/rotational 6, 7, 8 (Buss 1, Buss 2, local "
                      "linearisation: rectangular Euler in libfdm)");
      }
    }
    impl_->options.integrators = io;
  } else if (index == d.simulation_reset) {
    // Any write resets, as JSBSim's simulation/reset (its value only picks whether JSBSim starts
    // a new output file).
    if (impl_->have_ic) set_initial_conditions(impl_->last_ic);
  } else if (index == fdm::index(CoreProperty::PositionTerrainElevationAslFt)) {
    // JSBSim: the terrain under the aircraft moves (its ground callback's elevation).
    set_terrain_elevation_m(value * units::kFtToM);
  } else if (const internal::IcProperty ic = impl_->ic_properties.which(index); ic != internal::IcProperty::Count) {
    // JSBSim's ic/ setters: the stored initial conditions change; the next trim or
    // simulation/reset uses them
    internal::write_ic_property(ic, value, impl_->have_ic ? impl_->ic_state : impl_->state, impl_->last_ic);
    impl_->ic_dirty = true;
  } else if (internal::write_atmosphere_input(*impl_, values_.data(), index, value)) {
    // atmosphere/ gusts, turbulence, wind heading and speed, temperature and pressure
  } else if (d.has_propulsion) {
    // propulsion/engine[i]/set-running acts when written, as in JSBSim (so that controls a
    // script writes after it, such as the mixture, are kept).
    if (const int e = d.propulsion->engine_of_set_running(index); e >= 0) {
      d.propulsion->set_running(values_.data(), e, value != 0.0, true);
    }
  }
}

}  // namespace fdm
