// L1-style lateral guidance (after Park, Deyst & How, "A New Nonlinear Guidance Logic for
// Trajectory Tracking", AIAA 2004-4900: a_cmd = 2 V^2 / L1 sin(eta)) and loiter-loop geometry.
#include "guidance.hpp"

#include <algorithm>
#include <limits>

#include "fdm/earth.hpp"

namespace avsim::internal {

LocalFrame::LocalFrame(double lat0_rad, double lon0_rad)
    : lat0_(lat0_rad),
      lon0_(lon0_rad),
      m_per_rad_lat_(fdm::meridian_radius_m(lat0_rad)),
      m_per_rad_lon_(fdm::prime_vertical_radius_m(lat0_rad) * std::cos(lat0_rad)) {
  if (m_per_rad_lon_ < 1.0) m_per_rad_lon_ = 1.0;  // at a pole: degenerate, keep finite
}

Vec2 LocalFrame::to_ne(double lat_rad, double lon_rad) const {
  return Vec2((lat_rad - lat0_) * m_per_rad_lat_, wrap_pi(lon_rad - lon0_) * m_per_rad_lon_);
}

void LocalFrame::to_geodetic(const Vec2& ne, double& lat_rad, double& lon_rad) const {
  lat_rad = lat0_ + ne.x() / m_per_rad_lat_;
  lon_rad = wrap_pi(lon0_ + ne.y() / m_per_rad_lon_);
}

double l1_lateral_accel(const Vec2& t, double e, const Vec2& vel, double l1_m, double a_ff,
                        double* course) {
  const Vec2 n = right_of(t);
  const double v2 = vel.squaredNorm();
  // Angle of the ground velocity from the path direction (right positive) and the angle the
  // velocity should have to reach the path L1 ahead.
  const double want = -std::asin(clampd(e / l1_m, -1.0, 1.0));
  if (course) *course = wrap_2pi(bearing_of(t) + want);
  if (v2 < 1.0) return 0.0;
  const double chi_rel = std::atan2(vel.dot(n), vel.dot(t));
  double eta = wrap_pi(want - chi_rel);
  // Beyond 90 degrees the command saturates towards the shorter way round.
  eta = clampd(eta, -kPi / 2, kPi / 2);
  return 2.0 * v2 / l1_m * std::sin(eta) + a_ff;
}

double circle_accel(const Vec2& centre, double radius_m, double dir, const Vec2& ne,
                    const Vec2& vel, double l1_m, double* cross_track, double* chi_rel_out,
                    double* course) {
  Vec2 r = ne - centre;
  double dist = r.norm();
  Vec2 u;
  if (dist < 1.0) {
    // At the centre: any radial will do; take the one to the right of the velocity so that
    // the vehicle heads out and turns the right way.
    Vec2 vt = vel.norm() > 0.1 ? Vec2(vel / vel.norm()) : Vec2(1.0, 0.0);
    u = -dir * right_of(vt);
    dist = 1.0;
  } else {
    u = r / dist;
  }
  const Vec2 t = dir * Vec2(-u.y(), u.x());  // direction of travel on the circle
  const double e = -dir * (dist - radius_m);
  const Vec2 n = right_of(t);
  const double chi_rel = std::atan2(vel.dot(n), vel.dot(t));
  if (cross_track) *cross_track = e;
  if (chi_rel_out) *chi_rel_out = chi_rel;
  // Curvature feed-forward of the concentric circle through the vehicle, faded out when far
  // from the circle or flying against it.
  const double v2 = vel.squaredNorm();
  const double fade = clampd(1.5 - std::abs(e) / l1_m, 0.0, 1.0) * std::max(0.0, std::cos(chi_rel));
  const double a_ff = dir * v2 / std::max(dist, 0.5 * radius_m) * fade;
  return l1_lateral_accel(t, e, vel, l1_m, a_ff, course);
}

double line_accel(const Vec2& a, const Vec2& b, const Vec2& ne, const Vec2& vel, double l1_m,
                  double* cross_track, double* course) {
  Vec2 d = b - a;
  Vec2 t = d.norm() > 1e-3 ? Vec2(d / d.norm()) : Vec2(1.0, 0.0);
  const double e = (ne - a).dot(right_of(t));
  if (cross_track) *cross_track = e;
  return l1_lateral_accel(t, e, vel, l1_m, 0.0, course);
}

namespace {

// Radial unit vector (centre -> point) at which a circle of direction d has tangent t.
Vec2 radial_for_tangent(const Vec2& t, double d) { return d * Vec2(t.y(), -t.x()); }

// Direction of the tangent line leaving circle i (dir di) and arriving on circle j (dir dj).
Vec2 tangent_direction(const Vec2& ci, double di, const Vec2& cj, double dj, double radius_m) {
  const Vec2 dvec = cj - ci;
  const double dist = dvec.norm();
  const double s = clampd(-radius_m * (dj - di) / dist, -1.0, 1.0);
  return unit_from_bearing(bearing_of(dvec) + std::asin(s));
}

}  // namespace

std::vector<Segment> build_loop(const Vec2& c0, double d0, const Vec2& c1, double d1,
                                double radius_m) {
  const Vec2 c[2] = {c0, c1};
  const double d[2] = {d0, d1};
  // Line k leaves circle k for circle 1-k.
  Vec2 dep[2], arr[2];
  for (int k = 0; k < 2; ++k) {
    const int j = 1 - k;
    const Vec2 t = tangent_direction(c[k], d[k], c[j], d[j], radius_m);
    dep[k] = c[k] + radius_m * radial_for_tangent(t, d[k]);
    arr[j] = c[j] + radius_m * radial_for_tangent(t, d[j]);
  }
  std::vector<Segment> loop;
  for (int k = 0; k < 2; ++k) {
    Segment arc;
    arc.arc = true;
    arc.centre = c[k];
    arc.radius_m = radius_m;
    arc.dir = d[k];
    arc.circle = k;
    const double b_arr = bearing_of(arr[k] - c[k]);
    const double b_dep = bearing_of(dep[k] - c[k]);
    arc.end_bearing_rad = b_dep;
    arc.sweep_rad = wrap_2pi(d[k] * (b_dep - b_arr));
    if (arc.sweep_rad < 1e-6) arc.sweep_rad = kTwoPi;
    loop.push_back(arc);
    const int j = 1 - k;
    if ((arr[j] - dep[k]).norm() >= 1.0) {
      Segment line;
      line.a = dep[k];
      line.b = arr[j];
      line.circle = k;
      loop.push_back(line);
    }
  }
  return loop;
}

// ---------------------------------------------------------------------------------------------
// Turns between route legs

namespace {

// Angle swept from `from` to `to` around centre c in direction d (+1 clockwise), in [0, 2 pi);
// a sweep within rounding of a full turn is none.
double sweep_between(const Vec2& c, double d, const Vec2& from, const Vec2& to) {
  const double a = wrap_2pi(d * (bearing_of(to - c) - bearing_of(from - c)));
  return a > kTwoPi - 1e-7 ? 0.0 : a;
}

// One CSC candidate: arc of direction d1 from (p0, t0), tangent line, arc of direction d2 to
// (pj, tj).
struct Csc {
  bool ok{false};
  double length_m{0.0};
  Vec2 c1{Vec2::Zero()}, c2{Vec2::Zero()}, dep{Vec2::Zero()}, arr{Vec2::Zero()};
  double a1{0.0}, a2{0.0};
};

Csc csc_path(const Vec2& p0, const Vec2& t0, double d1, const Vec2& pj, const Vec2& tj, double d2,
             double radius_m) {
  Csc r;
  r.c1 = p0 + radius_m * d1 * right_of(t0);
  r.c2 = pj + radius_m * d2 * right_of(tj);
  const double dist = (r.c2 - r.c1).norm();
  if (d1 != d2 && dist < 2.0 * radius_m) return r;  // circles overlap: no inner tangent
  if (dist < 1e-9) {
    r.dep = r.arr = pj;  // the same circle: one arc
  } else {
    const Vec2 t = tangent_direction(r.c1, d1, r.c2, d2, radius_m);
    r.dep = r.c1 + radius_m * radial_for_tangent(t, d1);
    r.arr = r.c2 + radius_m * radial_for_tangent(t, d2);
  }
  r.a1 = sweep_between(r.c1, d1, p0, r.dep);
  r.a2 = sweep_between(r.c2, d2, r.arr, pj);
  r.length_m = radius_m * (r.a1 + r.a2) + (r.arr - r.dep).norm();
  r.ok = true;
  return r;
}

Segment arc_segment(const Vec2& centre, double radius_m, double dir, const Vec2& from,
                    const Vec2& to, double sweep_rad) {
  Segment s;
  s.arc = true;
  s.centre = centre;
  s.radius_m = radius_m;
  s.dir = dir;
  s.a = from;
  s.b = to;
  s.end_bearing_rad = bearing_of(to - centre);
  s.sweep_rad = sweep_rad;
  return s;
}

}  // namespace

TurnPath fly_by_arc(const Vec2& b, const Vec2& t1, const Vec2& t2, double radius_m) {
  const double turn = wrap_pi(bearing_of(t2) - bearing_of(t1));
  const double dir = turn >= 0.0 ? 1.0 : -1.0;
  const double angle = std::abs(turn);
  const double d = radius_m * std::tan(0.5 * angle);
  const Vec2 start = b - d * t1;
  TurnPath p;
  p.join = b + d * t2;
  p.join_along_m = d;
  p.length_m = radius_m * angle;
  p.single_arc = true;
  if (angle > 1e-6) {
    p.segments.push_back(arc_segment(start + radius_m * dir * right_of(t1), radius_m, dir, start,
                                     p.join, angle));
  }
  return p;
}

TurnPath join_line(const Vec2& p0, const Vec2& t0, const Vec2& b, const Vec2& t2,
                   double radius_m, double preferred_dir) {
  const double R = std::max(1.0, radius_m);
  // Cost of joining at s (along the line from b): the path length less cos(45 deg) times s.
  // Less s itself would be the distance flown to a far point of the line, which an ever
  // shallower approach keeps shortening; with the factor, a straight part of the path meets the
  // line at 45 degrees (the angle at which d(length)/ds equals the factor), and the join comes
  // as early as a flyable path allows. A tie goes to the preferred first turn.
  const double factor = std::sqrt(0.5);
  auto cost = [&](double s, double d1, double d2, Csc* out) {
    const Csc c = csc_path(p0, t0, d1, b + s * t2, t2, d2, R);
    if (out) *out = c;
    if (!c.ok) return std::numeric_limits<double>::infinity();
    return c.length_m - factor * s + (d1 == preferred_dir ? 0.0 : 1e-4 * R);
  };
  const double s0 = (p0 - b).dot(t2);
  const double lo = std::min(0.0, s0) - 2.0 * R;
  const double hi = std::max(0.0, s0) + 12.0 * R;
  const double step = R / 16.0;
  double best = std::numeric_limits<double>::infinity();
  double best_s = 0.0, best_d1 = preferred_dir, best_d2 = preferred_dir;
  for (double d1 : {preferred_dir, -preferred_dir}) {
    for (double d2 : {1.0, -1.0}) {
      for (double s = lo; s <= hi + 1e-9; s += step) {
        const double c = cost(s, d1, d2, nullptr);
        if (c < best - 1e-9) {
          best = c;
          best_s = s;
          best_d1 = d1;
          best_d2 = d2;
        }
      }
    }
  }
  TurnPath p;
  if (!std::isfinite(best)) return p;  // cannot happen: same-direction CSC always exists
  // Golden-section refinement of the join point around the best grid point.
  double a = best_s - step, c = best_s + step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 40; ++k) {
    const double x1 = c - g * (c - a), x2 = a + g * (c - a);
    if (cost(x1, best_d1, best_d2, nullptr) <= cost(x2, best_d1, best_d2, nullptr)) {
      c = x2;
    } else {
      a = x1;
    }
  }
  double s = 0.5 * (a + c);
  if (!(cost(s, best_d1, best_d2, nullptr) <= best)) s = best_s;
  Csc k;
  (void)cost(s, best_d1, best_d2, &k);
  const Vec2 pj = b + s * t2;
  if (k.a1 > 1e-4) p.segments.push_back(arc_segment(k.c1, R, best_d1, p0, k.dep, k.a1));
  if ((k.arr - k.dep).norm() >= 0.5) {
    Segment line;
    line.a = k.dep;
    line.b = k.arr;
    p.segments.push_back(line);
  }
  if (k.a2 > 1e-4) p.segments.push_back(arc_segment(k.c2, R, best_d2, k.arr, pj, k.a2));
  p.join = pj;
  p.join_along_m = s;
  p.length_m = k.length_m;
  return p;
}

double distance_to_path(const TurnPath& path, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : path.segments) {
    if (s.arc) {
      const double start = s.end_bearing_rad - s.dir * s.sweep_rad;
      const double into = wrap_2pi(s.dir * (bearing_of(p - s.centre) - start));
      if (into <= s.sweep_rad) {
        best = std::min(best, std::abs((p - s.centre).norm() - s.radius_m));
      } else {
        best = std::min({best, (p - s.a).norm(), (p - s.b).norm()});
      }
    } else {
      const Vec2 d = s.b - s.a;
      const double len2 = d.squaredNorm();
      const double u = len2 > 1e-12 ? clampd((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (p - (s.a + u * d)).norm());
    }
  }
  return best;
}

}  // namespace avsim::internal
