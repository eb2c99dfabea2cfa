// Waypoint mode: legs, fly-by and flyover turns, arrival, actions and the route's end.
#include "vehicle_impl.hpp"

namespace avsim {

int Vehicle::Impl::successor_index(int route_index, int index) const {
  const Route& r = mission.routes[static_cast<std::size_t>(route_index)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(index)];
  if (w.next_waypoint != 0) {
    for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
      if (r.waypoints[k].number == w.next_waypoint) return static_cast<int>(k);
    }
  }
  return index + 1 < static_cast<int>(r.waypoints.size()) ? index + 1 : -1;
}

void Vehicle::Impl::begin_leg(int route_index, int index, const Vec2& from, int from_number) {
  route = route_index;
  wp_index = index;
  leg_from = from;
  leg_from_number = from_number;
  in_action = false;
  action = nullptr;
  turn.active = false;
  leg_join_along_m = 0.0;
  nstat.in_turn = false;
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(index)];
  set_altitude_from(w.altitude_reference, w.altitude_m, w.altimeter_setting_pa);
  set_speed_from(w.speed_type, w.speed_m_s);
  nstat.route_index = route;
  nstat.route_name = r.name;
  nstat.from_waypoint = from_number;
  nstat.to_waypoint = w.number;
  const int nx = successor_index(route, index);
  nstat.next_waypoint = nx >= 0 ? r.waypoints[static_cast<std::size_t>(nx)].number : 0;
  nstat.route_finished = false;
  nstat.in_waypoint_action = false;
}

void Vehicle::Impl::finish_route(const Waypoint& last) {
  LoiterPattern p;
  p.type = LoiterType::Circular;
  frame.to_geodetic(waypoint_ne(last), p.latitude_rad, p.longitude_rad);
  p.radius_m = cfg.default_loiter_radius_m;
  p.direction = LoiterDirection::Clockwise;
  (void)start_loiter(p, false);
  nstat.route_finished = true;
  nstat.from_waypoint = last.number;
  nstat.to_waypoint = 0;
  nstat.next_waypoint = 0;
}

void Vehicle::Impl::clear_route_report() {
  // Not flying a route: nothing to report as from/to/next (the route itself is kept so that
  // Waypoint mode can resume it).
  nstat.route_index = -1;
  nstat.route_name.clear();
  nstat.from_waypoint = 0;
  nstat.to_waypoint = 0;
  nstat.next_waypoint = 0;
  nstat.in_waypoint_action = false;
}

void Vehicle::Impl::resume_route() {
  // Back to Waypoint mode from another mode: fly on to the waypoint that was being flown to,
  // from the present position (its action, if one was running, starts again on arrival); after
  // the end of the route, loiter at its last waypoint again.
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(wp_index)];
  if (nstat.route_finished) {
    nstat.route_index = route;
    nstat.route_name = r.name;
    finish_route(w);
    return;
  }
  begin_leg(route, wp_index, ne, 0);
}

void Vehicle::Impl::arrive(const Waypoint& w) {
  nstat.last_reached_waypoint = w.number;
  ++nstat.waypoints_reached;
  for (const WaypointAction& a : w.actions) {
    if (a.type == WaypointActionType::Loiter) {
      action = &a;
    } else {
      events.push_back(ActionEvent{nav.time_s, w.number, a});
    }
  }
  if (action) {
    LoiterPattern p = action->loiter;
    frame.to_geodetic(waypoint_ne(w), p.latitude_rad, p.longitude_rad);
    if (is_nan(p.altitude_m) && !is_nan(w.altitude_m)) {
      p.altitude_m = w.altitude_m;
      p.altitude_reference = w.altitude_reference;
      p.altimeter_setting_pa = w.altimeter_setting_pa;
    }
    if (p.speed_type == SpeedType::None && w.speed_type != SpeedType::None && w.speed_m_s > 0) {
      p.speed_type = w.speed_type;
      p.speed_m_s = w.speed_m_s;
    }
    (void)start_loiter(p, false);
    in_action = true;
    nstat.in_waypoint_action = true;
    return;
  }
  advance_after(w);
}

void Vehicle::Impl::advance_after(const Waypoint& w) {
  const int nx = successor_index(route, wp_index);
  if (nx < 0) {
    finish_route(w);
    in_action = false;
    return;
  }
  begin_leg(route, nx, waypoint_ne(w), w.number);
}

double Vehicle::Impl::turn_radius_m(const Waypoint& next) const {
  // The ground track's radius at the bank the guidance may use (min_radius: 80 % of the bank
  // limit) and the largest ground speed of the turn (airspeed plus the wind): the turn is flyable
  // with the wind from any side. The airspeed is the faster of the present one and the next
  // leg's demand.
  double tas = nav.true_airspeed_m_s;
  if (next.speed_type != SpeedType::None && next.speed_m_s > 0.0) {
    tas = std::max(tas, tas_from(next.speed_type, next.speed_m_s));
  }
  return min_radius(tas);
}

double Vehicle::Impl::turn_lead_m(double radius_m) const {
  // Rolling into (or out of) the bank of an arc takes time: half the roll at the roll-rate limit
  // plus the roll loop's lag. Switching segments this far early centres the roll on the
  // geometric junction.
  const double vg = std::max(5.0, vel_ne.norm());
  const double bank = std::atan(vg * vg / (kG * std::max(1.0, radius_m)));
  return vg * (0.5 * bank / cfg.envelope.max_roll_rate_rad_s + 1.0);
}

void Vehicle::Impl::enter_turn_segment() {
  const internal::Segment& s = turn.path.segments[turn.index];
  if (!s.arc) return;
  const double b = internal::bearing_of(ne - s.centre);
  double rem = wrap_2pi(s.dir * (s.end_bearing_rad - b));
  // Near the arc's start the angle to go is about the sweep (the vehicle may be a little before
  // or after the start).
  if (std::abs(rem + kTwoPi - s.sweep_rad) < std::abs(rem - s.sweep_rad)) rem += kTwoPi;
  if (std::abs(rem - kTwoPi - s.sweep_rad) < std::abs(rem - s.sweep_rad)) rem -= kTwoPi;
  turn.needed_rad = rem;
  turn.progress_rad = 0.0;
  turn.last_bearing_rad = b;
}

double Vehicle::Impl::turn_tick(double dt, double* cross_track, double* course) {
  turn.elapsed_s += dt;
  const double l1 = guidance_l1_m();
  for (int guard = 0; guard < 4 && turn.active; ++guard) {
    const internal::Segment& s = turn.path.segments[turn.index];
    // The next segment begins its roll a lead ahead of the junction (and the roll-out of a last
    // arc onto the leg too; a last line ends where it joins the leg, in line with it).
    const double lead = turn_lead_m(turn.radius_m);
    bool done = false;
    if (s.arc) {
      const double b = internal::bearing_of(ne - s.centre);
      turn.progress_rad += s.dir * wrap_pi(b - turn.last_bearing_rad);
      turn.last_bearing_rad = b;
      // Rolling out onto the leg line: a shorter lead (the line's L1 law takes over smoothly).
      const bool last = turn.index + 1 == turn.path.segments.size();
      done = turn.progress_rad >= turn.needed_rad - (last ? 0.5 : 1.0) * lead / s.radius_m;
    } else {
      const Vec2 d = s.b - s.a;
      const bool next_is_arc = turn.index + 1 < turn.path.segments.size();
      done = (ne - s.b).dot(d.normalized()) >= (next_is_arc ? -lead : 0.0);
    }
    if (turn.elapsed_s > turn.budget_s) {
      // Far behind the plan (e.g. a gust or a failure on the way): give up the turn path and
      // fly the leg line.
      turn.active = false;
      break;
    }
    if (!done) break;
    if (++turn.index >= turn.path.segments.size()) {
      turn.active = false;
      break;
    }
    enter_turn_segment();
  }
  if (!turn.active) return 0.0;
  const internal::Segment& s = turn.path.segments[turn.index];
  if (s.arc) {
    return internal::circle_accel(s.centre, s.radius_m, s.dir, ne, vel_ne,
                                  std::min(l1, 0.6 * s.radius_m), cross_track, nullptr, course);
  }
  return internal::line_accel(s.a, s.b, ne, vel_ne, l1, cross_track, course);
}

void Vehicle::Impl::waypoint_tick(double dt) {
  if (route < 0) return;
  const Route& r = mission.routes[static_cast<std::size_t>(route)];
  const Waypoint& w = r.waypoints[static_cast<std::size_t>(wp_index)];
  if (nstat.route_finished) {
    loiter_tick(dt);
    return;
  }
  if (in_action) {
    loiter_tick(dt);
    const WaypointAction& a = *action;
    const bool time_done = a.loiter_time_s > 0 && loiter.time_since_capture_s >= a.loiter_time_s;
    const bool turns_done = a.loiter_turns > 0 && nstat.loiter_turns_flown >= a.loiter_turns;
    if (time_done || turns_done) {
      in_action = false;
      action = nullptr;
      nstat.in_waypoint_action = false;
      advance_after(w);
    }
    return;
  }
  const Vec2 b = waypoint_ne(w);
  Vec2 leg = b - leg_from;
  if (leg.norm() < 1.0) leg = b - ne;
  const Vec2 t = leg.norm() > 1e-6 ? Vec2(leg / leg.norm()) : Vec2(1.0, 0.0);
  const double l1 = guidance_l1_m();
  const double e = (ne - leg_from).dot(internal::right_of(t));
  double e_turn = 0.0;
  double a = 0.0;
  double course = std::numeric_limits<double>::quiet_NaN();
  if (turn.active) a = turn_tick(dt, &e_turn, &course);
  if (!turn.active) a = internal::l1_lateral_accel(t, e, vel_ne, l1, 0.0, &course);
  lat.kind = LateralDemand::Kind::Accel;
  lat.value = a;
  lat.course = course;
  const double dist = (b - ne).norm();
  const double to_go = (b - ne).dot(t);
  nstat.distance_to_go_m = dist;
  nstat.cross_track_m = turn.active ? e_turn : e;
  nstat.in_turn = turn.active;
  if (turn.active) return;  // the leg itself is joined where the turn path ends

  const double acc = w.acceptance_radius_m > 0 ? w.acceptance_radius_m : cfg.acceptance_radius_m;
  const int nx = successor_index(route, wp_index);
  const bool loiters = std::any_of(w.actions.begin(), w.actions.end(), [](const WaypointAction& x) {
    return x.type == WaypointActionType::Loiter;
  });
  const Waypoint* next = nx >= 0 ? &r.waypoints[static_cast<std::size_t>(nx)] : nullptr;
  const Vec2 next_leg = next ? Vec2(waypoint_ne(*next) - b) : Vec2(Vec2::Zero());
  if (next == nullptr || loiters || next_leg.norm() < 1.0) {
    // No turn onto a next leg (end of route, a loiter at the waypoint): fly to the waypoint.
    if (dist < acc || to_go <= 0.0) arrive(w);
    return;
  }
  const Vec2 t2 = next_leg / next_leg.norm();
  const double turn_signed = wrap_pi(internal::bearing_of(t2) - internal::bearing_of(t));
  const double angle = std::abs(turn_signed);
  const double R = turn_radius_m(*next);
  // Fly-by: the turn begins where the tangent arc meets the inbound leg, but not before the
  // start of this leg's straight part nor later than half-way along the next leg (the next turn
  // needs its own room). Flyover (and a fly-by sharper than kMaxFlyByTurnRad): at the waypoint.
  const bool fly_by = w.turn_type == TurnType::ShortTurn && angle <= kMaxFlyByTurnRad;
  double start_before = 0.0;
  double nominal = 0.0;
  if (fly_by) {
    nominal = R * std::tan(0.5 * angle);
    const double room_in = std::max(0.0, leg.norm() - leg_join_along_m);
    start_before = std::min({nominal, 0.5 * next_leg.norm(), room_in});
  }
  const double lead = fly_by ? turn_lead_m(R) : 0.0;
  const bool begin = to_go <= 0.0 ||
                     (fly_by && to_go <= start_before + lead && std::abs(e) < start_before + acc + l1);
  if (!begin) return;

  // Plan the turn from where it begins on the inbound leg (or from the vehicle, when it is not
  // on the leg), then pass the waypoint.
  TurnReport rep;
  rep.waypoint = w.number;
  rep.type = w.turn_type;
  rep.turn_angle_rad = angle;
  rep.radius_m = R;
  rep.anticipation_m = start_before;
  const Vec2 track = vel_ne.norm() > 1.0 ? Vec2(vel_ne / vel_ne.norm()) : t;
  // On the leg: near it, along it, and not past where the turn should have begun (after a turn
  // path that joined this leg late, e.g. a short leg).
  const bool on_leg = std::abs(e) < std::max(20.0, 0.1 * R) &&
                      to_go > start_before - std::max(30.0, vel_ne.norm()) &&
                      std::abs(wrap_pi(internal::bearing_of(track) - internal::bearing_of(t))) <
                          20.0 * fdm::units::kDegToRad;
  const double preferred = turn_signed >= 0.0 ? 1.0 : -1.0;
  internal::TurnPath path;
  if (fly_by && on_leg && start_before >= nominal - 1e-6) {
    path = internal::fly_by_arc(b, t, t2, R);
  } else if (on_leg) {
    path = internal::join_line(b - start_before * t, t, b, t2, R, preferred);
  } else {
    path = internal::join_line(ne, track, b, t2, R, preferred);
    rep.anticipation_m = std::max(0.0, to_go);
  }
  // A join path that would meet the next leg only in its second half leaves no room for the
  // next turn (a leg shorter than the turns need): no reference path then, the leg's L1 law
  // captures it from where the turn begins (a rounded corner, as a loiter-sized circle allows).
  if (!path.single_arc && path.join_along_m > 0.5 * next_leg.norm()) path = internal::TurnPath{};
  rep.tangent_arc = path.single_arc;
  rep.passage_distance_m = !fly_by && on_leg
                               ? 0.0
                               : std::min(internal::distance_to_path(path, b),
                                          start_before > 0.0 ? start_before : dist);
  rep.join_distance_m = path.segments.empty() ? 0.0 : path.join_along_m;
  rep.path_length_m = path.length_m;
  const int from_route = route;
  arrive(w);
  nstat.turn = rep;
  if (route == from_route && !in_action && !nstat.route_finished && !path.segments.empty()) {
    turn.active = true;
    turn.path = std::move(path);
    turn.index = 0;
    turn.elapsed_s = 0.0;
    turn.radius_m = R;
    const double vg = std::max(5.0, vel_ne.norm());
    turn.budget_s = 2.0 * turn.path.length_m / vg + 30.0;
    leg_join_along_m = std::max(0.0, turn.path.join_along_m);
    enter_turn_segment();
    nstat.in_turn = true;
  }
}

}  // namespace avsim
