// Follow the lead: the formation guidance law (see avsim/formation.hpp).
#include "avsim/formation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "avsim/vehicle.hpp"
#include "guidance.hpp"

namespace avsim {

using internal::clampd;
using internal::Vec2;

const char* to_string(FormationState s) {
  switch (s) {
    case FormationState::Inactive: return "Inactive";
    case FormationState::Joining: return "Joining";
    case FormationState::StationKeeping: return "StationKeeping";
    case FormationState::LeaderTooFast: return "LeaderTooFast";
    case FormationState::LeaderTooSlow: return "LeaderTooSlow";
    case FormationState::LeaderLost: return "LeaderLost";
    case FormationState::Interrupted: return "Interrupted";
  }
  return "?";
}

namespace {
std::string range_error(const char* slot, double v, double lim) {
  std::ostringstream os;
  os << "formation offset: " << slot << " = " << v << " m is outside [" << -lim << ", " << lim
     << "] m";
  return os.str();
}
}  // namespace

std::string FormationOffset::validate() const {
  if (!std::isfinite(behind_m) || std::abs(behind_m) > 5000.0)
    return range_error("behind_m", behind_m, 5000.0);
  if (!std::isfinite(right_m) || std::abs(right_m) > 5000.0)
    return range_error("right_m", right_m, 5000.0);
  if (!std::isfinite(above_m) || std::abs(above_m) > 2000.0)
    return range_error("above_m", above_m, 2000.0);
  const double d = std::sqrt(behind_m * behind_m + right_m * right_m + above_m * above_m);
  if (d < 10.0) {
    std::ostringstream os;
    os << "formation offset: the station is " << d
       << " m from the leader; it must be at least 10 m away";
    return os.str();
  }
  return {};
}

FormationController::FormationController(std::string leader_id, const FormationOffset& offset,
                                         const FormationOptions& options)
    : options_(options) {
  status_.state = FormationState::Joining;
  status_.leader = std::move(leader_id);
  status_.offset = offset;
}

void FormationController::update(Vehicle& follower, const std::optional<LeaderState>& leader,
                                 double dt_s) {
  if (status_.state == FormationState::Interrupted) return;
  if (started_) {
    // Somebody else commanded the follower since the last step: the formation ends.
    const FlightDirectorCommand& fd = follower.flight_director_command();
    if (follower.mode() != FlightMode::FlightDirector ||
        fd.heading_type != HeadingCommandType::Course || fd.course_rad != last_course_rad_ ||
        fd.speed_type != SpeedType::GroundSpeed || fd.speed_m_s != last_speed_m_s_ ||
        fd.altitude_m != last_altitude_m_) {
      status_.state = FormationState::Interrupted;
      return;
    }
  }
  if (follower.autopilot_status().engine_out) {
    // The engine-out glide flies the follower now (best-glide speed to its target): let it.
    status_.state = FormationState::Interrupted;
    return;
  }
  const bool finite = leader && std::isfinite(leader->latitude_rad) &&
                      std::isfinite(leader->longitude_rad) &&
                      std::isfinite(leader->altitude_msl_m) && leader->velocity_ned_m_s.allFinite() &&
                      std::isfinite(leader->heading_rad);
  if (!finite) {
    // No leader (or a state with non-finite values): keep the last commands (the follower flies
    // on straight) and report it.
    status_.state = FormationState::LeaderLost;
    return;
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;

  const NavigationSolution& nav = follower.navigation();
  const internal::LocalFrame frame(nav.latitude_rad, nav.longitude_rad);
  const Vec2 leader_ne = frame.to_ne(leader->latitude_rad, leader->longitude_rad);
  const Vec2 v_leader(leader->velocity_ned_m_s.x(), leader->velocity_ned_m_s.y());

  // Leader turn rate: given (a vehicle's, from its bank), else from its heading, filtered.
  if (std::isfinite(leader->turn_rate_rad_s)) {
    turn_rate_rad_s_ = leader->turn_rate_rad_s;
  } else if (started_) {
    const double raw = internal::wrap_pi(leader->heading_rad - last_heading_rad_) / dt_s;
    const double a = dt_s / (options_.turn_rate_filter_s + dt_s);
    turn_rate_rad_s_ += a * (raw - turn_rate_rad_s_);
  }
  last_heading_rad_ = leader->heading_rad;

  // Station point and its velocity (rigid offset rotating with the leader's heading).
  const Vec2 fwd = internal::unit_from_bearing(leader->heading_rad);
  const Vec2 right = internal::right_of(fwd);
  const Vec2 arm = -status_.offset.behind_m * fwd + status_.offset.right_m * right;
  const Vec2 station = leader_ne + arm;
  const Vec2 v_station = v_leader + turn_rate_rad_s_ * Vec2(-arm.y(), arm.x());
  const double station_speed = v_station.norm();
  const double track = station_speed > 0.5 ? internal::bearing_of(v_station) : leader->heading_rad;
  const Vec2 t = internal::unit_from_bearing(track);

  const Vec2 e = station;  // the follower is the frame's origin
  const double along = e.dot(t);
  const double cross = e.dot(internal::right_of(t));
  const double station_alt = leader->altitude_msl_m + status_.offset.above_m;
  const double vertical = station_alt - nav.altitude_msl_m;

  // The point the follower steers for: the station, unless the leader's turn puts it on a
  // circle (about the leader's turn centre) the follower cannot fly at the same turn rate within
  // its bank limit: then the same angle on the widest circle it can fly (it cuts inside the
  // station's arc instead of falling behind and outside; back on the station when the turn ends).
  Vec2 aim = station;
  Vec2 v_aim = v_station;
  const double w = turn_rate_rad_s_;
  const double v_lead = v_leader.norm();
  if (std::abs(w) > 1e-3 && v_lead > 1.0) {
    const EnvelopeLimits& env = follower.effective_config().envelope;
    double bank = env.max_bank_rad;
    if (env.max_load_factor > 1.0) bank = std::min(bank, std::acos(1.0 / env.max_load_factor));
    const double usable_tan = options_.bank_use * std::tan(bank);
    const Vec2 to_centre = (w > 0.0 ? 1.0 : -1.0) * internal::right_of(v_leader / v_lead);
    const Vec2 centre = leader_ne + (v_lead / std::abs(w)) * to_centre;
    const Vec2 radius = station - centre;
    const double r_station = radius.norm();
    // Circles it can fly at the leader's turn rate: V = |w| r with tan(bank) = |w| V / g within
    // the usable bank, and V at least its minimum speed at that bank's load factor.
    const double r_max = 9.80665 * usable_tan / (w * w);
    const double phi = follower.truth().phi_rad;
    const double n_now = 1.0 / std::max(0.2, std::cos(phi));
    const double n_turn = std::sqrt(1.0 + usable_tan * usable_tan);
    const double v_min = follower.autopilot_status().min_speed_tas_m_s * std::sqrt(n_turn / n_now);
    const double r_min = std::min(r_max, v_min / std::abs(w));
    const double r_aim = clampd(r_station, r_min, r_max);
    if (r_aim != r_station && r_station > 1.0) {
      aim = centre + radius * (r_aim / r_station);
      v_aim = v_station * (r_aim / r_station);
    }
  }
  const double aim_speed = v_aim.norm();
  const double aim_track = aim_speed > 0.5 ? internal::bearing_of(v_aim) : track;
  const Vec2 ta = internal::unit_from_bearing(aim_track);
  const double aim_along = aim.dot(ta);
  const double aim_cross = aim.dot(internal::right_of(ta));

  // Speed: the aim point's speed plus a correction for the along-track error.
  const double correction = clampd(options_.along_gain_1_s * aim_along,
                                   -options_.max_speed_correction_m_s,
                                   options_.max_speed_correction_m_s);
  const double gs_cmd = std::max(1.0, aim_speed + correction);

  // Lateral: the aim point's track, led by the leader's turn, plus a cross-track capture.
  const double lookahead = std::max(options_.min_lookahead_m, aim_speed * options_.lookahead_s);
  const double course = internal::wrap_2pi(aim_track + turn_rate_rad_s_ * options_.course_lead_s +
                                           std::atan2(aim_cross, lookahead));

  // Envelope: the airspeed the station needs against the follower's speed range.
  const Vec2 wind(nav.wind_ned_m_s.x(), nav.wind_ned_m_s.y());
  const double required_tas = (v_station - wind).norm();
  const AutopilotStatus& ap = follower.autopilot_status();
  const bool too_fast = ap.max_speed_tas_m_s > 0.0 && required_tas > ap.max_speed_tas_m_s;
  const bool too_slow = ap.min_speed_tas_m_s > 0.0 && required_tas < ap.min_speed_tas_m_s;
  out_of_envelope_s_ = (too_fast || too_slow) ? out_of_envelope_s_ + dt_s : 0.0;

  FlightDirectorCommand c;
  c.heading_type = HeadingCommandType::Course;
  c.course_rad = course;
  c.speed_type = SpeedType::GroundSpeed;
  c.speed_m_s = gs_cmd;
  c.altitude_type = AltitudeCommandType::None;
  // Re-issue the altitude only when it moved (a new altitude command restarts its channel).
  if (!started_ || std::abs(station_alt - last_altitude_m_) > 0.5) {
    c.altitude_type = AltitudeCommandType::Altitude;
    c.altitude_reference = AltitudeReference::Wgs84;
    c.altitude_m = station_alt;
  }
  if (follower.command_flight_director(c) != CommandResult::Accepted) return;
  last_course_rad_ = course;
  last_speed_m_s_ = gs_cmd;
  last_altitude_m_ = follower.flight_director_command().altitude_m;
  started_ = true;

  FormationState next = std::hypot(along, cross) > kJoinRadiusM ? FormationState::Joining
                                                                 : FormationState::StationKeeping;
  if (out_of_envelope_s_ >= options_.envelope_report_s)
    next = too_fast ? FormationState::LeaderTooFast : FormationState::LeaderTooSlow;
  if ((next == FormationState::LeaderTooFast || next == FormationState::LeaderTooSlow) &&
      next != status_.state)
    ++status_.envelope_reports;
  status_.state = next;
  status_.error_m = std::sqrt(along * along + cross * cross + vertical * vertical);
  status_.along_error_m = along;
  status_.cross_error_m = cross;
  status_.vertical_error_m = vertical;
  status_.station_speed_m_s = station_speed;
  status_.required_airspeed_m_s = required_tas;
  status_.leader_turn_rate_rad_s = turn_rate_rad_s_;
  status_.course_command_rad = course;
  status_.ground_speed_command_m_s = gs_cmd;
}

}  // namespace avsim
