// avsim::Vehicle: the public API over Vehicle::Impl (vehicle_impl.hpp): construction, the
// step, the commands and the accessors. The autopilot and its modes are in the files
// vehicle_impl.hpp lists.
#include "avsim/vehicle.hpp"

#include "vehicle_impl.hpp"

namespace avsim {

// ----------------------------------------------------------------------------------------------
// Construction

fdm::PropertyIndex Vehicle::Impl::require(const std::string& name, const char* slot) const {
  fdm::PropertyIndex i = model.find_property(name);
  if (i == fdm::kNoProperty) {
    throw Error("vehicle '" + cfg.name + "': controls." + slot + " property '" + name +
                "' does not exist in aircraft '" + model.definition().name() + "'");
  }
  return i;
}

Vehicle::Impl::Impl(std::shared_ptr<const fdm::AircraftDefinition> aircraft,
                    const VehicleConfig& c, const fdm::InitialConditions& ic)
    : cfg(c), model((aircraft ? aircraft
                              : throw Error("avsim::Vehicle: the aircraft definition is null")),
                    c.fdm) {
  std::string err = cfg.validate();
  if (!err.empty()) throw Error(err);
  fdm_dt = cfg.fdm.dt_s;
  p_elev = require(cfg.controls.elevator, "elevator");
  p_ail = require(cfg.controls.aileron, "aileron");
  p_rud = require(cfg.controls.rudder, "rudder");
  p_trim = require(cfg.controls.pitch_trim, "pitch_trim");
  const int engines = std::max(1, model.definition().engine_count());
  for (int e = 0; e < engines; ++e) {
    std::string suffix = e == 0 ? "" : "[" + std::to_string(e) + "]";
    p_thr.push_back(require(cfg.controls.throttle + suffix, "throttle"));
    fdm::PropertyIndex m = model.find_property(cfg.controls.mixture + suffix);
    if (m != fdm::kNoProperty) p_mix.push_back(m);  // electric engines have no mixture
  }
  for (int e = 0; e < model.definition().engine_count(); ++e) {
    const std::string name = e == 0 ? std::string("propulsion/engine/running")
                                    : "propulsion/engine[" + std::to_string(e) + "]/running";
    const fdm::PropertyIndex r = model.find_property(name);
    if (r != fdm::kNoProperty) p_running.push_back(r);
  }
  best_glide_eas = cfg.engine_out.best_glide_speed_eas_m_s;
  model.set_initial_conditions(ic);
  if (cfg.set_mixture_rich) {
    for (auto m : p_mix) model.set_property(m, 1.0);
  }
  if (cfg.trim_on_start) model.trim(cfg.trim_mode);
  frame = internal::LocalFrame(model.state().latitude_geod_rad, model.state().longitude_rad);
  launch_controls.aileron = p_ail;
  launch_controls.elevator = p_elev;
  launch_controls.rudder = p_rud;
  launch_controls.throttle = p_thr;
  launch_controls.steer = model.find_property("fcs/steer-cmd-norm");
  launch_controls.brake[0] = model.find_property("fcs/left-brake-cmd-norm");
  launch_controls.brake[1] = model.find_property("fcs/right-brake-cmd-norm");
  launch_controls.brake[2] = model.find_property("fcs/center-brake-cmd-norm");
  launch_controls.wow = model.find_property("gear/wow");
  launch_controls.hold_down = model.find_property("forces/hold-down");
  // At rest (a parked start, on or just above its gear): the gains are measured on a copy
  // trimmed in flight.
  const bool at_rest = !cfg.trim_on_start && model.state().true_airspeed_m_s < 1.0 &&
                       model.state().ground_speed_m_s < 1.0;
  if (at_rest) derive_in_flight();
  else derive();
  launch_controls.sign_ail = sign_ail;
  launch_controls.sign_elev = sign_elev;
  launch_controls.sign_rud = sign_rud;
  setup_recovery();
  update_navigation();
  hold_present();
  refresh_status();
}

namespace {
// Refreshes the reported demands when a command returns (see Impl::refresh_status).
struct StatusRefresh {
  Vehicle::Impl& m;
  ~StatusRefresh() {
    // Another mode commanded: the landing ends (brakes released).
    if (m.mode != FlightMode::Landing && m.recovery.active()) {
      m.recovery.cancel();
      for (auto b : m.p_brake) {
        if (b != fdm::kNoProperty) m.model.set_property(b, 0.0);
      }
    }
    m.refresh_status();
  }
};
}  // namespace

Vehicle::Vehicle(std::shared_ptr<const fdm::AircraftDefinition> aircraft,
                 const VehicleConfig& config, const fdm::InitialConditions& initial)
    : impl_(std::make_unique<Impl>(std::move(aircraft), config, initial)) {}
Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

void Vehicle::step(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  Impl& m = *impl_;
  m.time_carry_s += dt_s;
  const long long n = static_cast<long long>(std::floor(m.time_carry_s / m.fdm_dt + 1e-6));
  m.time_carry_s -= static_cast<double>(n) * m.fdm_dt;
  if (m.time_carry_s < 0.0) m.time_carry_s = 0.0;
  const double ap_per_fdm = m.cfg.autopilot_rate_hz * m.fdm_dt;
  for (long long k = 0; k < n; ++k) {
    if (m.model.diverged()) return;
    const long long i = m.fdm_steps;
    const auto tick_of = [&](long long s) {
      return static_cast<long long>(std::floor(static_cast<double>(s) * ap_per_fdm + 1e-9));
    };
    if (m.last_ap_step < 0 || tick_of(i) != tick_of(i - 1)) {
      const double dt = m.last_ap_step < 0 ? 1.0 / m.cfg.autopilot_rate_hz
                                           : static_cast<double>(i - m.last_ap_step) * m.fdm_dt;
      if (m.cfg.autopilot_engaged) m.autopilot_tick(dt);
      else m.update_navigation();
      m.last_ap_step = i;
    }
    if (m.throttle_limit < 1.0) {
      // A throttle limit is a limit of the engine, whoever writes the command.
      for (auto p : m.p_thr) {
        if (m.model.property(p) > m.throttle_limit) m.model.set_property(p, m.throttle_limit);
      }
    }
    m.model.step();
    ++m.fdm_steps;
  }
}

double Vehicle::time_s() const { return impl_->model.time_s(); }
const fdm::ModelState& Vehicle::truth() const { return impl_->model.state(); }
const NavigationSolution& Vehicle::navigation() const { return impl_->nav; }
const fdm::Model& Vehicle::model() const { return impl_->model; }
fdm::Model& Vehicle::model() { return impl_->model; }
FlightMode Vehicle::mode() const { return impl_->mode; }

CommandResult Vehicle::command_mode(FlightMode mode) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (mode == m.mode) return CommandResult::Accepted;
  if (mode == FlightMode::Manual && m.mode == FlightMode::Launch) {
    // On the ground roll an abort first (throttle closed, brakes); after it the launch is left.
    (void)m.launch.abort(m.model, "take-off aborted: Manual mode commanded");
    m.mode = FlightMode::Manual;
    return CommandResult::Accepted;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  switch (mode) {
    case FlightMode::Manual:
      m.mode = FlightMode::Manual;
      return CommandResult::Accepted;
    case FlightMode::Landing:
      m.last_error = "command_mode: Landing needs a runway (command_landing)";
      return CommandResult::Invalid;
    case FlightMode::FlightDirector:
      m.update_navigation();
      m.hold_present();
      m.mode = FlightMode::FlightDirector;
      m.clear_route_report();
      m.glide.steer = false;
      return CommandResult::Accepted;
    case FlightMode::Loiter: {
      LoiterPattern p;
      p.latitude_rad = m.nav.latitude_rad;
      p.longitude_rad = m.nav.longitude_rad;
      CommandResult r = m.start_loiter(p, false);
      if (r == CommandResult::Accepted) {
        m.mode = FlightMode::Loiter;
        m.clear_route_report();
        m.glide.steer = false;
      }
      return r;
    }
    case FlightMode::Launch:
      m.last_error = "command_mode: Launch is entered with command_launch() (runway or catapult)";
      return CommandResult::Invalid;
    case FlightMode::Waypoint:
      if (!m.has_mission || m.route < 0) return CommandResult::NoMission;
      m.update_navigation();
      if (m.mode != FlightMode::Manual) m.resume_route();
      m.mode = FlightMode::Waypoint;
      m.glide.steer = false;
      return CommandResult::Accepted;
  }
  return CommandResult::Invalid;
}

CommandResult Vehicle::command_flight_director(const FlightDirectorCommand& c) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = c.validate();
  if (!err.empty()) {
    m.last_error = "flight director command: " + err;
    return CommandResult::Invalid;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;

  if (m.mode != FlightMode::FlightDirector) {
    m.hold_present();
    m.mode = FlightMode::FlightDirector;
    m.clear_route_report();
  }
  if (c.heading_type != HeadingCommandType::None) m.glide.steer = false;
  FlightDirectorCommand& fd = m.fd;
  if (c.altitude_type != AltitudeCommandType::None) {
    fd.altitude_type = c.altitude_type;
    fd.altitude_reference = c.altitude_reference;
    fd.altitude_m = c.altitude_m;
    fd.altimeter_setting_pa = c.altimeter_setting_pa;
    fd.vertical_speed_m_s = c.vertical_speed_m_s;
    AltitudeChannel a;
    a.type = c.altitude_type;
    a.reference = c.altitude_reference;
    a.value_m = c.altitude_m;
    a.qnh_pa = c.altimeter_setting_pa;
    a.vertical_speed_m_s = c.vertical_speed_m_s;
    a.moving_demand_m = m.nav.altitude_msl_m + m.reference_offset_m(a.reference, a.qnh_pa);
    m.alt = a;
  }
  if (c.heading_type != HeadingCommandType::None) {
    fd.heading_type = c.heading_type;
    fd.heading_rad = c.heading_rad;
    fd.course_rad = c.course_rad;
    fd.roll_rad = c.roll_rad;
    fd.roll_rate_rad_s = c.roll_rate_rad_s;
    fd.turn_rate_rad_s = c.turn_rate_rad_s;
    LateralDemand d;
    switch (c.heading_type) {
      case HeadingCommandType::Heading:
        d.kind = LateralDemand::Kind::Heading;
        d.value = c.heading_rad;
        break;
      case HeadingCommandType::Course:
        d.kind = LateralDemand::Kind::Course;
        d.value = c.course_rad;
        break;
      case HeadingCommandType::HeadingAndCourse:
        d.kind = LateralDemand::Kind::Accel;  // course line, see fd_lateral below
        d.value = 0.0;
        m.course_line_origin = m.ne;
        break;
      case HeadingCommandType::Roll:
        d.kind = LateralDemand::Kind::Roll;
        d.value = c.roll_rad;
        d.roll_rate_limit = c.roll_rate_rad_s;
        break;
      case HeadingCommandType::TurnRate:
        d.kind = LateralDemand::Kind::TurnRate;
        d.value = c.turn_rate_rad_s;
        m.i_turn = 0.0;
        break;
      case HeadingCommandType::None: break;
    }
    m.lat = d;
  }
  if (c.speed_type != SpeedType::None) {
    fd.speed_type = c.speed_type;
    fd.speed_m_s = c.speed_m_s;
    m.spd.type = c.speed_type;
    m.spd.value_m_s = c.speed_m_s;
  }
  return CommandResult::Accepted;
}

const FlightDirectorCommand& Vehicle::flight_director_command() const { return impl_->fd; }

CommandResult Vehicle::set_mission(const Mission& mission) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = mission.validate();
  if (!err.empty()) {
    m.last_error = "mission: " + err;
    return CommandResult::Invalid;
  }
  m.mission = mission;
  m.has_mission = true;
  m.route = -1;
  m.wp_index = -1;
  m.in_action = false;
  m.action = nullptr;
  m.nstat = NavigationStatus{};
  if (m.mode == FlightMode::Waypoint) {
    m.hold_present();
    m.mode = FlightMode::FlightDirector;
  }
  return CommandResult::Accepted;
}

const Mission& Vehicle::mission() const { return impl_->mission; }
const std::string& Vehicle::last_command_error() const { return impl_->last_error; }

CommandResult Vehicle::command_waypoint(int number) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  if (!m.has_mission) return CommandResult::NoMission;
  auto loc = m.mission.find(number);
  if (!loc) {
    m.last_error = "command_waypoint: no route holds waypoint " + std::to_string(number);
    return CommandResult::UnknownWaypoint;
  }
  m.update_navigation();
  m.begin_leg(loc->route_index, loc->waypoint_index, m.ne, 0);
  m.mode = FlightMode::Waypoint;
  m.glide.steer = false;
  return CommandResult::Accepted;
}

CommandResult Vehicle::command_loiter(const LoiterPattern& pattern) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  std::string err = pattern.validate();
  if (!err.empty()) {
    m.last_error = "loiter pattern: " + err;
    return CommandResult::Invalid;
  }
  if (pattern.type == LoiterType::Hover) {
    m.last_error = "loiter pattern: Hover is not supported by a fixed-wing vehicle";
    return CommandResult::Unsupported;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;

  m.update_navigation();
  CommandResult r = m.start_loiter(pattern, true);
  if (r == CommandResult::Accepted || r == CommandResult::LimitedByEnvelope) {
    m.mode = FlightMode::Loiter;
    m.clear_route_report();
    m.glide.steer = false;
  }
  return r;
}

CommandResult Vehicle::command_landing(const Runway& runway) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  const std::string err = runway.validate();
  if (!err.empty()) {
    m.last_error = "command_landing: " + err;
    return CommandResult::Invalid;
  }
  if (!(m.gear_height > 0.0)) {
    m.last_error = "command_landing: the aircraft has no landing gear (gear/unit[i])";
    return CommandResult::Unsupported;
  }
  if (m.refuse_during_launch_roll()) return CommandResult::Invalid;
  m.update_navigation();
  if (m.model.property(fdm::CoreProperty::GearWowAny) != 0.0) {
    m.last_error = "command_landing: the vehicle is on the ground";
    return CommandResult::Invalid;
  }
  const Vec2 thr = m.frame.to_ne(runway.threshold_latitude_rad, runway.threshold_longitude_rad);
  if ((thr - m.ne).norm() > 50000.0) {
    m.last_error = "command_landing: runway '" + runway.name + "' is " +
                   std::to_string(static_cast<long>((thr - m.ne).norm() / 1000.0)) +
                   " km away (at most 50 km)";
    return CommandResult::Invalid;
  }
  m.recovery.begin(runway, thr, m.recovery_inputs(1.0 / m.cfg.autopilot_rate_hz));
  m.mode = FlightMode::Landing;
  m.clear_route_report();
  m.glide.steer = false;
  return CommandResult::Accepted;
}

CommandResult Vehicle::command_wave_off() {
  Impl& m = *impl_;
  if (m.mode != FlightMode::Landing || !m.recovery.active()) {
    m.last_error = "command_wave_off: no landing in progress";
    return CommandResult::Invalid;
  }
  if (!m.recovery.wave_off()) {
    m.last_error = "command_wave_off: the wheels are down, the landing is committed";
    return CommandResult::Invalid;
  }
  return CommandResult::Accepted;
}

const RecoveryStatus& Vehicle::recovery_status() const { return impl_->recovery.status(); }
double Vehicle::gear_height_m() const { return impl_->gear_height; }
const Runway& Vehicle::recovery_runway() const { return impl_->recovery.runway(); }
CommandResult Vehicle::command_launch(const Runway* runway, int next_waypoint) {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (!m.cfg.autopilot_engaged) {
    m.last_error = "launch: the autopilot is not engaged (VehicleConfig::autopilot_engaged)";
    return CommandResult::Invalid;
  }
  if (m.p_running.empty() || m.engines_stopped()) {
    m.last_error = "launch: no engine is running (start the engine first)";
    return CommandResult::Invalid;
  }
  if (next_waypoint < 0 || (next_waypoint > 0 && !(m.has_mission && m.mission.find(next_waypoint)))) {
    m.last_error = "launch: next waypoint " + std::to_string(next_waypoint) + " is not in the mission";
    return CommandResult::UnknownWaypoint;
  }
  m.update_navigation();
  const std::string err =
      m.launch.start(m.model, m.nav, m.frame, m.ne, runway, m.cfg.launch, m.launch_controls,
                     m.stall_eas, m.model.terrain_elevation_m(), next_waypoint);
  if (!err.empty()) {
    m.last_error = "launch: " + err;
    return CommandResult::Invalid;
  }
  m.mode = FlightMode::Launch;
  m.clear_route_report();
  m.glide.steer = false;
  m.i_seb = m.i_thr = m.i_pitch = m.i_roll = 0.0;
  return CommandResult::Accepted;
}

CommandResult Vehicle::abort_launch() {
  Impl& m = *impl_;
  const StatusRefresh refresh{m};
  if (m.mode != FlightMode::Launch || !m.launch.abort(m.model, "take-off aborted on command")) {
    m.last_error = std::string("abort_launch: no launch that can be aborted (phase ") +
                   to_string(m.launch.status().phase) + "; after rotation the take-off continues)";
    return CommandResult::Invalid;
  }
  return CommandResult::Accepted;  // braking to a stop on the line, then Manual mode
}

const LaunchStatus& Vehicle::launch_status() const { return impl_->launch.status(); }

void Vehicle::set_brakes(double norm) {
  if (!std::isfinite(norm)) return;
  for (auto b : impl_->launch_controls.brake) {
    if (b != fdm::kNoProperty) impl_->model.set_property(b, clampd(norm, 0.0, 1.0));
  }
}

const AutopilotStatus& Vehicle::autopilot_status() const { return impl_->status; }

void Vehicle::set_throttle_limit(double max_norm) {
  if (!std::isfinite(max_norm)) return;
  impl_->throttle_limit = clampd(max_norm, 0.0, 1.0);
  impl_->status.throttle_limit_norm = impl_->throttle_limit;
}
double Vehicle::throttle_limit() const { return impl_->throttle_limit; }
void Vehicle::reposition(double latitude_rad, double longitude_rad, double altitude_msl_m,
                         std::optional<double> psi_rad) {
  try {
    impl_->model.reposition(latitude_rad, longitude_rad, altitude_msl_m, psi_rad);
  } catch (const fdm::Error& e) {
    throw Error(e.what());
  }
  impl_->update_navigation();
}
bool Vehicle::engine_out_active() const { return impl_->glide.active; }
double Vehicle::best_glide_speed_eas_m_s() const { return impl_->best_glide_eas; }
const NavigationStatus& Vehicle::navigation_status() const { return impl_->nstat; }

std::vector<ActionEvent> Vehicle::take_action_events() {
  std::vector<ActionEvent> out;
  out.swap(impl_->events);
  return out;
}

void Vehicle::set_navigation_filter(NavigationFilter filter) { impl_->filter = std::move(filter); }
double Vehicle::minimum_turn_radius_m(double tas_m_s) const { return impl_->min_radius(tas_m_s); }
const VehicleConfig& Vehicle::effective_config() const { return impl_->cfg; }
double Vehicle::trim_airspeed_m_s() const { return impl_->trim_tas; }
double Vehicle::stall_speed_eas_m_s() const { return impl_->stall_eas; }

}  // namespace avsim
