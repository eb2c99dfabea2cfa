// Loiter mode: circular, racetrack, figure-8 and hover patterns, their entry and capture.
#include "vehicle_impl.hpp"

namespace avsim {

CommandResult Vehicle::Impl::start_loiter(const LoiterPattern& in, bool report_limit) {
  LoiterPattern p = in;
  if (p.type == LoiterType::Hover) return CommandResult::Unsupported;
  const double v_loiter = p.speed_type != SpeedType::None ? tas_from(p.speed_type, p.speed_m_s)
                                                          : tas_from(spd.type, spd.value_m_s);
  const double r_min = min_radius(v_loiter);
  bool limited = false;
  if (p.radius_m <= 0.0) p.radius_m = std::max(cfg.default_loiter_radius_m, r_min);
  if (p.radius_m < r_min) {
    p.radius_m = r_min;
    limited = true;
  }
  if (p.type == LoiterType::Racetrack && p.length_m < 1.0) p.type = LoiterType::Circular;
  if (p.type == LoiterType::Figure8 && p.length_m < 2.0 * p.radius_m) p.length_m = 2.0 * p.radius_m;

  LoiterRun run;
  run.centre = frame.to_ne(p.latitude_rad, p.longitude_rad);
  if (p.direction == LoiterDirection::IntoWind) {
    const Vec2 w = nav.wind_ned_m_s.head<2>();
    if (w.norm() >= 0.5) p.bearing_rad = wrap_2pi(internal::bearing_of(-w));  // from-direction
    p.direction = LoiterDirection::Clockwise;
  }
  const Vec2 t = internal::unit_from_bearing(p.bearing_rad);
  if (p.type == LoiterType::Circular) {
    run.circle_centre[0] = run.circle_centre[1] = run.centre;
  } else {
    run.circle_centre[0] = run.centre + 0.5 * p.length_m * t;
    run.circle_centre[1] = run.centre - 0.5 * p.length_m * t;
  }
  // Entry circle: the nearer one.
  run.entry_circle = (ne - run.circle_centre[1]).norm() < (ne - run.circle_centre[0]).norm() ? 1 : 0;
  double dir = 1.0;
  if (p.direction == LoiterDirection::CounterClockwise) dir = -1.0;
  if (p.direction == LoiterDirection::VehicleChosen) {
    const Vec2 rel = ne - run.circle_centre[run.entry_circle];
    const double cross = rel.x() * vel_ne.y() - rel.y() * vel_ne.x();
    double sense = cross >= 0.0 ? 1.0 : -1.0;
    if (p.type == LoiterType::Figure8 && run.entry_circle == 1) sense = -sense;
    dir = sense;
    p.direction = dir > 0 ? LoiterDirection::Clockwise : LoiterDirection::CounterClockwise;
  }
  run.dir = dir;
  run.circle_dir[0] = dir;
  run.circle_dir[1] = p.type == LoiterType::Figure8 ? -dir : dir;
  if (p.type != LoiterType::Circular) {
    run.loop = internal::build_loop(run.circle_centre[0], run.circle_dir[0],
                                    run.circle_centre[1], run.circle_dir[1], p.radius_m);
  }
  run.pattern = p;
  run.last_psi_rad = nav.psi_rad;
  loiter = run;
  if (!is_nan(p.altitude_m)) set_altitude_from(p.altitude_reference, p.altitude_m,
                                                p.altimeter_setting_pa);
  set_speed_from(p.speed_type, p.speed_m_s);
  nstat.loiter = p;
  nstat.loiter_captured = false;
  nstat.loiter_turns_flown = 0.0;
  nstat.loiter_time_s = 0.0;
  nstat.loiter_clockwise = dir > 0;
  return (limited && report_limit) ? CommandResult::LimitedByEnvelope : CommandResult::Accepted;
}

void Vehicle::Impl::loiter_tick(double dt) {
  LoiterRun& L = loiter;
  const double R = L.pattern.radius_m;
  const double l1 = std::min(guidance_l1_m(), 0.6 * R);
  double e = 0.0, chi_rel = 0.0;
  double a = 0.0;
  double course = std::numeric_limits<double>::quiet_NaN();
  if (L.segment < 0) {
    // Entry: converge on the entry circle.
    const int c = L.entry_circle;
    a = internal::circle_accel(L.circle_centre[c], R, L.circle_dir[c], ne, vel_ne, l1, &e, &chi_rel,
                               &course);
    const bool on = std::abs(e) < std::max(0.05 * R, 15.0) && std::abs(chi_rel) < 0.35;
    L.capture_timer_s = on ? L.capture_timer_s + dt : 0.0;
    if (L.capture_timer_s >= 3.0) {
      if (L.loop.empty()) {
        L.segment = 0;  // circular: stay on the circle
        L.captured = true;
      } else {
        // Captured once the loop itself is joined (the first segment change below).
        // Fly on around this circle until its departure point, then follow the loop.
        for (std::size_t k = 0; k < L.loop.size(); ++k) {
          if (L.loop[k].arc && L.loop[k].circle == c) L.segment = static_cast<int>(k);
        }
        const internal::Segment& s = L.loop[static_cast<std::size_t>(L.segment)];
        const double b = internal::bearing_of(ne - s.centre);
        L.needed_rad = wrap_2pi(s.dir * (s.end_bearing_rad - b));
        L.progress_rad = 0.0;
        L.last_bearing_rad = b;
      }
    }
  } else if (L.loop.empty()) {
    a = internal::circle_accel(L.circle_centre[0], R, L.circle_dir[0], ne, vel_ne, l1, &e, &chi_rel,
                               &course);
  } else {
    const internal::Segment* s = &L.loop[static_cast<std::size_t>(L.segment)];
    // Advance through finished segments.
    for (int guard = 0; guard < 4; ++guard) {
      bool done = false;
      if (s->arc) {
        const double b = internal::bearing_of(ne - s->centre);
        L.progress_rad += s->dir * wrap_pi(b - L.last_bearing_rad);
        L.last_bearing_rad = b;
        done = L.progress_rad >= L.needed_rad;
      } else {
        const Vec2 d = s->b - s->a;
        done = (ne - s->b).dot(d) >= 0.0;
      }
      if (!done) break;
      L.captured = true;
      L.segment = (L.segment + 1) % static_cast<int>(L.loop.size());
      s = &L.loop[static_cast<std::size_t>(L.segment)];
      if (s->arc) {
        const double b = internal::bearing_of(ne - s->centre);
        double rem = wrap_2pi(s->dir * (s->end_bearing_rad - b));
        // The vehicle is near the arc's start: the angle to go is about the sweep.
        if (std::abs(rem + kTwoPi - s->sweep_rad) < std::abs(rem - s->sweep_rad)) rem += kTwoPi;
        L.needed_rad = rem;
        L.progress_rad = 0.0;
        L.last_bearing_rad = b;
      }
    }
    if (s->arc) {
      a = internal::circle_accel(s->centre, s->radius_m, s->dir, ne, vel_ne, l1, &e, &chi_rel,
                                 &course);
    } else {
      a = internal::line_accel(s->a, s->b, ne, vel_ne, l1, &e, &course);
    }
  }
  lat.kind = LateralDemand::Kind::Accel;
  lat.value = a;
  lat.course = course;
  if (L.captured) {
    L.time_since_capture_s += dt;
    L.turns_abs_rad += std::abs(wrap_pi(nav.psi_rad - L.last_psi_rad));
  }
  L.last_psi_rad = nav.psi_rad;
  nstat.loiter_captured = L.captured;
  nstat.loiter_turns_flown = L.turns_abs_rad / kTwoPi;
  nstat.loiter_time_s = L.time_since_capture_s;
  nstat.cross_track_m = e;
  nstat.distance_to_go_m = (ne - L.centre).norm();
}

}  // namespace avsim
