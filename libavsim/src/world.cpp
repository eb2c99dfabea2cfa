// avsim::World and avsim::SimulatedVehicle: failures, sensors, energy, reactions, the clock.
#include "avsim/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

#include "fdm/earth.hpp"
#include "fdm/properties.hpp"
#include "fdm/units.hpp"

namespace avsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLbToKg = 0.45359237;
constexpr double kHpToW = 745.69987;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::string engine_prop(const char* base, int i, const char* leaf) {
  // "propulsion/engine/x" for engine 0, "propulsion/engine[i]/x" for others (JSBSim naming).
  std::string s(base);
  if (i > 0) s += "[" + std::to_string(i) + "]";
  s += "/";
  s += leaf;
  return s;
}

VehicleConfig seeded_config(const VehicleSetup& s, std::uint64_t world_seed) {
  if (const std::string err = s.validate(); !err.empty()) throw Error(err);
  VehicleConfig c = s.config;
  c.fdm.seed = derive_seed(world_seed, s.id, 0);
  // The engine-out glide is flown by the Vehicle itself (EngineOutOptions); the setup's slots
  // override the vehicle file's.
  c.engine_out.enabled = c.engine_out.enabled && s.glide_on_engine_failure;
  if (!std::isnan(s.best_glide_speed_eas_m_s)) {
    c.engine_out.best_glide_speed_eas_m_s = s.best_glide_speed_eas_m_s;
  }
  if (std::isnan(c.engine_out.target_latitude_rad) && !std::isnan(s.home_latitude_rad)) {
    c.engine_out.target_latitude_rad = s.home_latitude_rad;
    c.engine_out.target_longitude_rad = s.home_longitude_rad;
  }
  if (c.name.empty() || c.name == "vehicle") c.name = s.id;
  if (s.parked) c.trim_on_start = false;  // on the ground: nothing to trim
  return c;
}

// Thrust of every engine at full throttle, 2 s after opening it, on a copy of the vehicle's
// flight model with the engines running: the reference of the thrust percentage reported.
double full_throttle_thrust_n(const Vehicle& v) {
  const int engines = v.model().definition().engine_count();
  if (engines <= 0) return 0.0;
  fdm::Model m = v.model();
  try {
    m.set_engine_running(-1, true);
  } catch (const std::exception&) {
  }
  const std::string& thr = v.effective_config().controls.throttle;
  for (int i = 0; i < engines; ++i) {
    const fdm::PropertyIndex p = m.find_property(i == 0 ? thr : thr + "[" + std::to_string(i) + "]");
    if (p != fdm::kNoProperty) m.set_property(p, 1.0);
  }
  m.step(static_cast<int>(std::lround(2.0 / v.effective_config().fdm.dt_s)));
  return std::max(0.0, m.property(fdm::CoreProperty::ForcesFbxPropLbs) * fdm::units::kLbfToN);
}

}  // namespace

const char* to_string(LinkLossAction a) {
  switch (a) {
    case LinkLossAction::Continue: return "Continue";
    case LinkLossAction::ReturnHome: return "ReturnHome";
  }
  return "?";
}

std::uint64_t derive_seed(std::uint64_t world_seed, std::string_view id, std::uint64_t stream) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a
  for (unsigned char c : id) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return splitmix64(splitmix64(world_seed) ^ splitmix64(h + 0x632BE59BD9B4E019ULL * (stream + 1)));
}

std::string VehicleSetup::validate() const {
  const std::string who = "vehicle '" + id + "': ";
  std::ostringstream s;
  if (id.empty()) return "vehicle: id must not be empty";
  if (!aircraft) return who + "aircraft is not set";
  if (start_waypoint < 0) {
    s << who << "start_waypoint = " << start_waypoint << " must be >= 0";
    return s.str();
  }
  for (std::size_t i = 0; i < stores.size(); ++i) {
    std::string e = stores[i].validate();
    if (!e.empty()) return who + "stores[" + std::to_string(i) + "]: " + e;
    for (std::size_t j = 0; j < i; ++j) {
      if (stores[j].station == stores[i].station)
        return who + "stores[" + std::to_string(i) + "]: station " +
               std::to_string(stores[i].station) + " is given twice";
    }
  }
  if (start_waypoint > 0 && !mission) {
    s << who << "start_waypoint = " << start_waypoint << " given without a mission";
    return s.str();
  }
  if (!(std::isnan(best_glide_speed_eas_m_s) ||
        (std::isfinite(best_glide_speed_eas_m_s) && best_glide_speed_eas_m_s > 0.0))) {
    s << who << "best_glide_speed_eas_m_s = " << best_glide_speed_eas_m_s
      << " must be > 0 (or NaN: derived)";
    return s.str();
  }
  if (std::isnan(home_latitude_rad) != std::isnan(home_longitude_rad)) {
    return who + "home_latitude_rad and home_longitude_rad must be given together";
  }
  if (!std::isnan(home_latitude_rad) &&
      (std::abs(home_latitude_rad) > kPi / 2 || std::abs(home_longitude_rad) > kPi)) {
    s << who << "home position (" << home_latitude_rad << ", " << home_longitude_rad
      << ") rad is out of range";
    return s.str();
  }
  if (!land_runway.empty() && (!terrain || terrain->find_runway(land_runway) == nullptr)) {
    return who + "land_runway '" + land_runway + "' is not a runway of the terrain";
  }
  if (!(std::isnan(land_at_s) || (std::isfinite(land_at_s) && land_at_s >= 0.0))) {
    s << who << "land_at_s = " << land_at_s << " must be >= 0 (or NaN: at the route's end)";
    return s.str();
  }
  if (!std::isfinite(battery_capacity_wh) || battery_capacity_wh < 0.0) {
    s << who << "battery_capacity_wh = " << battery_capacity_wh << " must be >= 0";
    return s.str();
  }
  if (!(battery_efficiency > 0.0 && battery_efficiency <= 1.0)) {
    s << who << "battery_efficiency = " << battery_efficiency << " must be in (0, 1]";
    return s.str();
  }
  if (!(power_up_s >= 0.0 && power_up_s <= 600.0)) {
    s << who << "power_up_s = " << power_up_s << " must be in [0, 600] s";
    return s.str();
  }
  if (!(idle_throttle >= 0.0 && idle_throttle <= 1.0)) {
    s << who << "idle_throttle = " << idle_throttle << " must be in [0, 1]";
    return s.str();
  }
  if (parked && (loiter || flight_director)) {
    s << who << "parked: a parked vehicle cannot start in a loiter or on a flight director "
      << "command (it takes off with Vehicle::command_launch(); a mission is loaded, not started)";
    return s.str();
  }
  if (!std::isnan(engine_start_s) || !std::isnan(launch_s)) {
    if (!parked) return who + "engine_start_s / launch_s: only for a parked vehicle";
    if (!std::isnan(engine_start_s) && !(engine_start_s >= 0.0 && engine_start_s <= 1e6)) {
      s << who << "engine_start_s = " << engine_start_s << " must be in [0, 1e6] s";
      return s.str();
    }
    if (!std::isnan(launch_s)) {
      if (std::isnan(engine_start_s) || !(launch_s > engine_start_s) || !(launch_s <= 1e6)) {
        s << who << "launch_s = " << launch_s << " must come after engine_start_s ("
          << engine_start_s << " s): the engine must run for a launch";
        return s.str();
      }
      if (config.launch.method == LaunchMethod::Runway) {
        if (launch_runway.empty()) return who + "launch_runway: a runway launch needs the runway";
        if (!terrain || terrain->find_runway(launch_runway) == nullptr) {
          return who + "launch_runway '" + launch_runway + "' is not a runway of the terrain";
        }
      }
    }
  }
  if (launch_waypoint < -1) {
    s << who << "launch_waypoint = " << launch_waypoint << " must be >= -1";
    return s.str();
  }
  if (launch_waypoint > 0 && !(mission && mission->find(launch_waypoint))) {
    s << who << "launch_waypoint " << launch_waypoint << " is not a waypoint of the mission";
    return s.str();
  }
  for (std::size_t i = 0; i < failures.size(); ++i) {
    if (const std::string e = failures[i].validate(); !e.empty()) {
      s << who << "failures[" << i << "] (" << to_string(failures[i].kind) << "): " << e;
      return s.str();
    }
    if (failures[i].engine >= aircraft->engine_count()) {
      s << who << "failures[" << i << "]: engine " << failures[i].engine
        << " does not exist (the aircraft has " << aircraft->engine_count() << ")";
      return s.str();
    }
  }
  if (const std::string e = random_failures.validate(); !e.empty()) return who + e;
  if (const std::string e = sensors.validate(); !e.empty()) return who + e;
  if (const std::string e = config.validate(); !e.empty()) return who + "config: " + e;
  if (mission) {
    if (const std::string e = mission->validate(); !e.empty()) return who + "mission: " + e;
  }
  return {};
}

std::string WorldOptions::validate() const {
  std::ostringstream s;
  if (!(step_s > 0.0 && step_s <= 1.0)) {
    s << "world: step_s = " << step_s << " must be in (0, 1] s";
  } else if (!std::isfinite(wind_from_rad)) {
    s << "world: wind_from_rad = " << wind_from_rad << " must be finite";
  } else if (!(wind_speed_m_s >= 0.0 && wind_speed_m_s <= 100.0)) {
    s << "world: wind_speed_m_s = " << wind_speed_m_s << " must be in [0, 100] m/s";
  }
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Best glide

GlideEstimate estimate_best_glide(const fdm::Model& model, double stall_eas_m_s) {
  if (!(stall_eas_m_s > 0.0) || !std::isfinite(stall_eas_m_s)) {
    throw Error("estimate_best_glide: stall_eas_m_s = " + std::to_string(stall_eas_m_s) +
                " must be > 0");
  }
  const fdm::ModelState& s = model.state();
  fdm::Model m = model;
  std::vector<double> speeds, ratios;
  const double step = std::max(0.5, 0.05 * stall_eas_m_s);
  for (double v = 1.1 * stall_eas_m_s; v <= 2.5 * stall_eas_m_s + 1e-9; v += step) {
    fdm::InitialConditions ic;
    ic.latitude_geod_rad = s.latitude_geod_rad;
    ic.longitude_rad = s.longitude_rad;
    ic.altitude_msl_m = s.altitude_msl_m;
    ic.calibrated_airspeed_m_s = v;
    ic.psi_rad = s.psi_rad;
    ic.gamma_rad = 0.0;
    ic.running_engines = {-1};
    try {
      m.set_initial_conditions(ic);
      m.trim(fdm::TrimMode::Longitudinal);
    } catch (const std::exception&) {
      continue;  // not trimmable at this speed (e.g. too fast for the engine)
    }
    const double lift = -m.property(fdm::CoreProperty::ForcesFwzAeroLbs);
    const double drag = -m.property(fdm::CoreProperty::ForcesFwxAeroLbs);
    if (!(drag > 0.0) || !(lift > 0.0)) continue;
    speeds.push_back(m.state().equivalent_airspeed_m_s);
    ratios.push_back(lift / drag);
  }
  if (speeds.empty()) {
    throw Error("estimate_best_glide: the aircraft '" + model.definition().name() +
                "' could not be trimmed between 1.1 and 2.5 times the stall speed");
  }
  const auto best = static_cast<std::size_t>(
      std::max_element(ratios.begin(), ratios.end()) - ratios.begin());
  GlideEstimate g{speeds[best], ratios[best]};
  if (best > 0 && best + 1 < speeds.size()) {
    // Parabola through the three points around the maximum.
    const double x0 = speeds[best - 1], x1 = speeds[best], x2 = speeds[best + 1];
    const double y0 = ratios[best - 1], y1 = ratios[best], y2 = ratios[best + 1];
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    const double c = y1 - a * x1 * x1 - b * x1;
    if (a < 0.0) {
      const double xv = -b / (2.0 * a);
      if (xv > x0 && xv < x2) g = {xv, a * xv * xv + b * xv + c};
    }
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// SimulatedVehicle

SimulatedVehicle::SimulatedVehicle(const VehicleSetup& setup, std::uint64_t world_seed)
    : setup_(setup),
      vehicle_(setup.aircraft, seeded_config(setup, world_seed), setup.initial),
      sensors_(setup.sensors, derive_seed(world_seed, setup.id, 1)),
      injector_(setup.failures, setup.random_failures, derive_seed(world_seed, setup.id, 2)),
      payloads_(setup.config.payloads) {
  const std::string who = "vehicle '" + setup_.id + "': ";
  vehicle_.set_navigation_filter([this](const fdm::ModelState& truth, NavigationSolution& nav) {
    sensors_.apply(truth, nav);
    // Height above the terrain under the sensed position (the flight model knows only its flat
    // ground).
    if (setup_.terrain) {
      nav.altitude_agl_m = nav.altitude_msl_m - setup_.terrain->elevation_m(nav.latitude_rad, nav.longitude_rad);
    }
  });
  const fdm::ModelState& t = vehicle_.truth();
  payload_ground_ = setup_.terrain;
  if (!payload_ground_ && !payloads_.gimbals().empty()) {
    // The payloads look at the ground the flight model flies over (flat at its terrain elevation).
    payload_ground_ = std::make_shared<const Terrain>(
        std::clamp(t.altitude_msl_m - t.altitude_agl_m, -500.0, 9000.0));
  }
  home_lat_rad_ = std::isnan(setup_.home_latitude_rad) ? t.latitude_geod_rad : setup_.home_latitude_rad;
  home_lon_rad_ = std::isnan(setup_.home_longitude_rad) ? t.longitude_rad : setup_.home_longitude_rad;

  if (setup_.mission) {
    if (vehicle_.set_mission(*setup_.mission) != CommandResult::Accepted) {
      throw Error(who + "mission refused: " + vehicle_.last_command_error());
    }
    int wp = setup_.start_waypoint;
    if (setup_.parked) wp = -1;  // on the ground: the mission is flown after the launch
    if (wp == 0) {
      for (const auto& r : setup_.mission->routes) {
        if (!r.waypoints.empty()) {
          wp = r.waypoints.front().number;
          break;
        }
      }
    }
    if (wp > 0) {
      const CommandResult r = vehicle_.command_waypoint(wp);
      if (r != CommandResult::Accepted) {
        throw Error(who + "start waypoint " + std::to_string(wp) + ": " + to_string(r) + " " +
                    vehicle_.last_command_error());
      }
    }
  } else if (setup_.loiter) {
    const CommandResult r = vehicle_.command_loiter(*setup_.loiter);
    if (r != CommandResult::Accepted && r != CommandResult::LimitedByEnvelope) {
      throw Error(who + "loiter: " + to_string(r) + " " + vehicle_.last_command_error());
    }
  } else if (setup_.flight_director) {
    const CommandResult r = vehicle_.command_flight_director(*setup_.flight_director);
    if (r != CommandResult::Accepted) {
      throw Error(who + "flight director command: " + to_string(r) + " " +
                  vehicle_.last_command_error());
    }
  }

  const fdm::Model& m = vehicle_.model();
  p_fuel_lbs_ = m.find_property("propulsion/total-fuel-lbs");
  p_wow_ = m.find_property("gear/wow");
  const int engines = m.definition().engine_count();
  for (int i = 0; i < engines; ++i) {
    p_power_hp_.push_back(m.find_property(engine_prop("propulsion/engine", i, "power-hp")));
    p_magneto_cmd_.push_back(m.find_property(engine_prop("propulsion/engine", i, "magneto_cmd")));
    p_running_.push_back(m.find_property(engine_prop("propulsion/engine", i, "running")));
  }
  systems_.engine_count = engines;
  systems_.engine_running = engines > 0;
  if (p_fuel_lbs_ != fdm::kNoProperty) systems_.fuel_initial_kg = m.property(p_fuel_lbs_) * kLbToKg;
  systems_.fuel_kg = systems_.fuel_initial_kg;
  systems_.battery_capacity_j = setup_.battery_capacity_wh * 3600.0;
  systems_.battery_energy_j = systems_.battery_capacity_j;
  for (int i = 0; i < engines; ++i) {
    p_fuel_flow_pps_.push_back(m.find_property(engine_prop("propulsion/engine", i, "fuel-flow-rate-pps")));
  }
  systems_.available_thrust_n = full_throttle_thrust_n(vehicle_);
  if (setup_.parked) park();
  events_.reserve(16);
  failure_log_.reserve(16);
  update_systems(0.0);  // the first report carries the real state
}

void SimulatedVehicle::park() {
  airborne_ = false;
  fdm::Model& m = vehicle_.model();
  try {
    m.set_engine_running(-1, false);
  } catch (const std::exception&) {
  }
  const ControlProperties& cp = vehicle_.effective_config().controls;
  const auto set = [&m](const std::string& name, double v) {
    const fdm::PropertyIndex i = m.find_property(name);
    if (i != fdm::kNoProperty) m.set_property(i, v);
  };
  for (int i = 0; i < systems_.engine_count; ++i) {
    set(i == 0 ? cp.throttle : cp.throttle + "[" + std::to_string(i) + "]", setup_.idle_throttle);
  }
  for (const char* b : {"fcs/left-brake-cmd-norm", "fcs/right-brake-cmd-norm",
                        "fcs/center-brake-cmd-norm"}) {
    set(b, 1.0);
  }
  // On a catapult: the launcher holds the vehicle (JSBSim's forces/hold-down) until it fires.
  if (vehicle_.effective_config().launch.method == LaunchMethod::Catapult) set("forces/hold-down", 1.0);
  (void)vehicle_.command_mode(FlightMode::Manual);  // the autopilot leaves the controls alone
}

SimulatedVehicle::~SimulatedVehicle() = default;

void SimulatedVehicle::step(double dt_s) {
  if (!(dt_s > 0.0)) return;
  if (!systems_.on_ground) {
    const double t = vehicle_.time_s();
    if (injector_.next_event_time_s() <= t) {
      events_.clear();
      injector_.poll(t, events_);
      for (const auto& e : events_) apply(e);
    }
    if (setup_.parked) run_ground_plan(t);
    if (setup_.terrain) {
      // The wheels' ground is the terrain under the vehicle (flat or from the elevation file).
      const fdm::ModelState& truth = vehicle_.truth();
      vehicle_.model().set_terrain_elevation_m(
          setup_.terrain->elevation_m(truth.latitude_geod_rad, truth.longitude_rad));
    }
    vehicle_.step(dt_s);
    if (!landing_commanded_ && !setup_.land_runway.empty()) maybe_begin_landing();
    update_systems(dt_s);
  }
  step_payloads(dt_s);
}

void SimulatedVehicle::step_payloads(double dt_s) {
  const NavigationStatus& n = vehicle_.navigation_status();
  if (n.waypoints_reached != waypoints_reached_seen_) {
    waypoints_reached_seen_ = n.waypoints_reached;
    if (const Waypoint* w = vehicle_.mission().waypoint(n.last_reached_waypoint)) {
      for (const WaypointAction& a : w->actions) {
        if (a.type == WaypointActionType::Payload && a.payload) (void)command_payload(*a.payload);
      }
    }
  }
  if (payloads_.gimbals().empty()) return;
  payloads_.step(dt_s, vehicle_.truth(), payload_ground_.get(), targets_);
}

PayloadCommandResult SimulatedVehicle::command_payload(const PayloadCommand& command) {
  if (payloads_.find(command.station) != nullptr &&
      health_.get(Subsystem::Payload).state == HealthState::Failed) {
    return payloads_.refuse(PayloadCommandResult::NotAvailable,
                            "payload station " + std::to_string(command.station) +
                                ": the payload has failed (" + health_.get(Subsystem::Payload).text + ")");
  }
  if (command.pointing == PointingMode::TargetSlaved && command.target_id.empty() &&
      std::isfinite(command.latitude_rad) && std::isfinite(command.longitude_rad) &&
      targets_ != nullptr) {
    // A designated point instead of an id (STANAG #200/#804 carry no target id): the player or
    // vehicle nearest to it, within 500 m.
    if (auto id = targets_->nearest_target(command.latitude_rad, command.longitude_rad, setup_.id, 500.0)) {
      PayloadCommand c = command;
      c.target_id = *id;
      return payloads_.command(c, targets_);
    }
  }
  return payloads_.command(command, targets_);
}

void SimulatedVehicle::maybe_begin_landing() {
  const bool due = std::isfinite(setup_.land_at_s)
                       ? vehicle_.time_s() >= setup_.land_at_s
                       : (!setup_.mission || (vehicle_.mode() == FlightMode::Waypoint &&
                                              vehicle_.navigation_status().route_finished));
  if (!due || !airborne_) return;
  landing_commanded_ = true;
  const Runway* r = setup_.terrain ? setup_.terrain->find_runway(setup_.land_runway) : nullptr;
  if (r == nullptr || vehicle_.command_landing(*r) != CommandResult::Accepted) {
    health_.set(Subsystem::Recovery, HealthState::Caution,
                "landing on runway '" + setup_.land_runway + "' refused: " + vehicle_.last_command_error());
  }
}

void SimulatedVehicle::run_ground_plan(double t) {
  // The setup's engine start and launch times (VehicleSetup::engine_start_s, launch_s).
  if (!engine_start_done_ && t >= setup_.engine_start_s) {
    engine_start_done_ = true;
    if (!systems_.engine_failed) {
      try {
        vehicle_.model().set_engine_running(-1, true);
      } catch (const std::exception&) {
      }
    }
  }
  if (!launch_done_ && t >= setup_.launch_s) {
    launch_done_ = true;
    const Runway* rw = setup_.terrain ? setup_.terrain->find_runway(setup_.launch_runway) : nullptr;
    int next = setup_.launch_waypoint;
    if (next < 0) {
      next = 0;
      if (setup_.mission) {
        for (const auto& r : setup_.mission->routes) {
          if (!r.waypoints.empty()) {
            next = r.waypoints.front().number;
            break;
          }
        }
      }
    }
    if (vehicle_.command_launch(rw, next) != CommandResult::Accepted) {
      health_.set(Subsystem::Vsm, HealthState::Warning, vehicle_.last_command_error());
    }
  }
}

void SimulatedVehicle::inject(const ScheduledFailure& failure) {
  ScheduledFailure f = failure;
  f.start_s = vehicle_.time_s();
  f.end_s = kPermanent;
  if (const std::string err = f.validate(); !err.empty()) {
    throw Error("vehicle '" + setup_.id + "': inject " + to_string(f.kind) + ": " + err);
  }
  if (f.engine >= systems_.engine_count) {
    throw Error("vehicle '" + setup_.id + "': inject: engine " + std::to_string(f.engine) +
                " does not exist");
  }
  apply(FailureEvent{f.start_s, true, false, f});
}

void SimulatedVehicle::recover(FailureKind kind) {
  if (!is_recoverable(kind)) return;
  ScheduledFailure f;
  f.kind = kind;
  f.start_s = vehicle_.time_s();
  // End every active instance of the kind.
  int* counter = nullptr;
  switch (kind) {
    case FailureKind::GpsLoss: counter = &gps_loss_count_; break;
    case FailureKind::InsFailure: counter = &ins_failure_count_; break;
    case FailureKind::AirDataFailure: counter = &air_data_loss_count_; break;
    case FailureKind::LinkLoss: counter = &link_loss_count_; break;
    default: break;
  }
  if (counter) {
    while (*counter > 0) apply(FailureEvent{f.start_s, false, false, f});
  }
}

void SimulatedVehicle::apply(const FailureEvent& e) {
  failure_log_.push_back(e);
  const ScheduledFailure& f = e.failure;
  fdm::Model& model = vehicle_.model();
  char text[160];
  switch (f.kind) {
    case FailureKind::EngineStop:
      if (!e.begins) break;
      try {
        model.set_engine_running(f.engine, false);
      } catch (const std::exception&) {
      }
      systems_.engine_failed = true;
      std::snprintf(text, sizeof text, "%s at t = %.1f s", f.text.empty() ? "engine stopped" : f.text.c_str(), e.time_s);
      health_.set(Subsystem::Engine, HealthState::Failed, text);
      // The Vehicle sees the stopped engine and flies the engine-out glide itself.
      break;
    case FailureKind::EngineDerate: {
      if (!e.begins) break;
      bool done = false;
      double limit = f.throttle_limit;
      if (std::isnan(limit)) {
        for (std::size_t i = 0; i < p_magneto_cmd_.size(); ++i) {
          if (f.engine >= 0 && static_cast<std::size_t>(f.engine) != i) continue;
          if (p_magneto_cmd_[i] == fdm::kNoProperty) continue;
          model.set_property(p_magneto_cmd_[i], 1.0);  // one magneto left
          done = true;
        }
        if (!done) limit = 0.5;  // no ignition circuits (electric): half throttle at most
      }
      if (!std::isnan(limit)) {
        vehicle_.set_throttle_limit(std::min(limit, vehicle_.throttle_limit()));
        std::snprintf(text, sizeof text, "engine derated: throttle limited to %.0f %% at t = %.1f s",
                      100.0 * vehicle_.throttle_limit(), e.time_s);
        done = true;
      } else {
        std::snprintf(text, sizeof text, "ignition failure: one magneto left, power reduced "
                      "(t = %.1f s)", e.time_s);
      }
      systems_.engine_derated = done;
      if (!systems_.engine_failed) health_.set(Subsystem::Engine, HealthState::Warning, text);
      break;
    }
    case FailureKind::GpsLoss:
      gps_loss_count_ = std::max(0, gps_loss_count_ + (e.begins ? 1 : -1));
      sensors_.set_gps_available(gps_loss_count_ == 0);
      break;
    case FailureKind::InsFailure:
      ins_failure_count_ = std::max(0, ins_failure_count_ + (e.begins ? 1 : -1));
      sensors_.set_ins_failed(ins_failure_count_ > 0);
      break;
    case FailureKind::AirDataFailure:
      air_data_loss_count_ = std::max(0, air_data_loss_count_ + (e.begins ? 1 : -1));
      sensors_.set_air_data_available(air_data_loss_count_ == 0);
      break;
    case FailureKind::LinkLoss: {
      const bool was_lost = link_loss_count_ > 0;
      link_loss_count_ = std::max(0, link_loss_count_ + (e.begins ? 1 : -1));
      const bool lost = link_loss_count_ > 0;
      systems_.link_lost = lost;
      if (lost && !was_lost) {
        std::snprintf(text, sizeof text, "command link lost at t = %.1f s", e.time_s);
        health_.set(Subsystem::Communications, HealthState::Failed, text);
        health_.set(Subsystem::AirDataTerminal, HealthState::Warning, "no uplink received");
        if (setup_.link_loss_action == LinkLossAction::ReturnHome && !systems_.gliding &&
            systems_.termination != TerminationState::Executed) {
          start_return_home();
        }
      } else if (!lost && was_lost) {
        health_.clear(Subsystem::Communications);
        health_.clear(Subsystem::AirDataTerminal);
        if (systems_.returning_home) end_return_home();
      }
      break;
    }
    case FailureKind::ElectricalFailure:
      if (!e.begins) break;
      health_.set(Subsystem::Electrical, HealthState::Failed, "generator failed: lights and payload unpowered");
      health_.set(Subsystem::Payload, HealthState::Failed, "no electrical power");
      systems_.lights = LightsState{false, false, false, false};
      break;
    case FailureKind::SubsystemFault:
      if (e.begins) {
        health_.set(f.subsystem, f.state, f.text.empty() ? "injected fault" : f.text);
      } else {
        health_.clear(f.subsystem);
      }
      break;
  }
}

void SimulatedVehicle::start_return_home() {
  // A landing in progress goes on without the link (it needs no command to finish).
  if (vehicle_.mode() == FlightMode::Landing) return;
  mode_before_link_loss_ = vehicle_.mode();
  loiter_before_link_loss_ = vehicle_.navigation_status().loiter;
  fd_before_link_loss_ = vehicle_.flight_director_command();
  resume_waypoint_ = 0;
  if (mode_before_link_loss_ == FlightMode::Waypoint) {
    // Contingency waypoint A of the waypoint being flown (Mission): the link-loss route.
    const NavigationStatus& ns = vehicle_.navigation_status();
    const int current = ns.to_waypoint != 0 ? ns.to_waypoint : ns.last_reached_waypoint;
    const Waypoint* w = vehicle_.mission().waypoint(current);
    if (w != nullptr && w->contingency_waypoint_a != 0 &&
        vehicle_.command_waypoint(w->contingency_waypoint_a) == CommandResult::Accepted) {
      resume_waypoint_ = ns.route_finished ? 0 : current;
      systems_.returning_home = true;
      return;
    }
  }
  LoiterPattern p;
  p.type = LoiterType::Circular;
  p.latitude_rad = home_lat_rad_;
  p.longitude_rad = home_lon_rad_;
  p.direction = LoiterDirection::Clockwise;
  const CommandResult r = vehicle_.command_loiter(p);
  systems_.returning_home = r == CommandResult::Accepted || r == CommandResult::LimitedByEnvelope;
}

void SimulatedVehicle::end_return_home() {
  systems_.returning_home = false;
  switch (mode_before_link_loss_) {
    case FlightMode::Waypoint:
      if (resume_waypoint_ > 0) {
        (void)vehicle_.command_waypoint(resume_waypoint_);  // back from the contingency route
      } else {
        (void)vehicle_.command_mode(FlightMode::Waypoint);
      }
      break;
    case FlightMode::Loiter: (void)vehicle_.command_loiter(loiter_before_link_loss_); break;
    case FlightMode::FlightDirector:
      (void)vehicle_.command_flight_director(fd_before_link_loss_);
      break;
    case FlightMode::Manual: (void)vehicle_.command_mode(FlightMode::Manual); break;
    case FlightMode::Landing: break;  // not left for a link loss (start_return_home)
    case FlightMode::Launch: break;  // link lost during a launch: the launch carries on
  }
}

void SimulatedVehicle::arm_termination() {
  if (systems_.termination == TerminationState::Executed) return;
  systems_.termination = TerminationState::Armed;
  health_.set(Subsystem::Recovery, HealthState::Caution, "flight termination armed");
}

CommandResult SimulatedVehicle::disarm_termination() {
  if (systems_.termination == TerminationState::Executed) return CommandResult::Invalid;
  systems_.termination = TerminationState::Safe;
  health_.clear(Subsystem::Recovery);
  return CommandResult::Accepted;
}

CommandResult SimulatedVehicle::execute_termination() {
  if (systems_.termination != TerminationState::Armed) return CommandResult::Invalid;
  systems_.termination = TerminationState::Executed;
  systems_.gliding = false;
  systems_.returning_home = false;
  fdm::Model& m = vehicle_.model();
  try {
    m.set_engine_running(-1, false);
  } catch (const std::exception&) {
  }
  (void)vehicle_.command_mode(FlightMode::Manual);
  const ControlProperties& cp = vehicle_.effective_config().controls;
  const auto set = [&m](const std::string& name, double v) {
    const fdm::PropertyIndex i = m.find_property(name);
    if (i != fdm::kNoProperty) m.set_property(i, v);
  };
  set(cp.elevator, -1.0);  // full nose-up
  set(cp.aileron, 1.0);
  set(cp.rudder, 1.0);
  for (int i = 0; i < systems_.engine_count; ++i) {
    set(i == 0 ? cp.throttle : cp.throttle + "[" + std::to_string(i) + "]", 0.0);
  }
  systems_.engine_failed = true;
  health_.set(Subsystem::Recovery, HealthState::Emergency, "flight termination executed");
  health_.set(Subsystem::Engine, HealthState::Failed, "stopped by flight termination");
  return CommandResult::Accepted;
}

void SimulatedVehicle::set_lights(const LightsState& lights) {
  if (health_.get(Subsystem::Electrical).state == HealthState::Failed) return;
  systems_.lights = lights;
}

void SimulatedVehicle::update_systems(double dt_s) {
  const fdm::Model& m = vehicle_.model();
  double power_w = 0.0;
  for (auto p : p_power_hp_) {
    if (p != fdm::kNoProperty) power_w += std::max(0.0, m.property(p)) * kHpToW;
  }
  systems_.engine_power_w = power_w;
  systems_.gliding = vehicle_.engine_out_active() && vehicle_.mode() != FlightMode::Manual &&
                     systems_.termination != TerminationState::Executed;
  // Running as the flight model says (a commanded stop, fuel starvation or a failure all count).
  bool all_running = !systems_.engine_failed && systems_.engine_count > 0;
  for (auto p : p_running_) {
    if (p != fdm::kNoProperty && m.property(p) < 0.5) all_running = false;
  }
  systems_.engine_running = all_running;
  if (p_fuel_lbs_ != fdm::kNoProperty) systems_.fuel_kg = m.property(p_fuel_lbs_) * kLbToKg;
  double fraction = 1.0;
  if (systems_.battery_capacity_j > 0.0) {
    systems_.battery_energy_j =
        std::max(0.0, systems_.battery_energy_j - power_w / setup_.battery_efficiency * dt_s);
    fraction = systems_.battery_energy_j / systems_.battery_capacity_j;
    if (systems_.battery_energy_j <= 0.0 && !systems_.engine_failed) {
      ScheduledFailure f;
      f.kind = FailureKind::EngineStop;
      f.text = "battery empty: motor stopped";
      apply(FailureEvent{vehicle_.time_s(), true, false, f});
    }
  } else if (systems_.fuel_initial_kg > 0.0) {
    fraction = systems_.fuel_kg / systems_.fuel_initial_kg;
    if (systems_.fuel_kg <= 1e-6 && !systems_.engine_failed) {
      ScheduledFailure f;
      f.kind = FailureKind::EngineStop;
      f.text = "fuel exhausted: engine stopped";
      apply(FailureEvent{vehicle_.time_s(), true, false, f});
    }
  }
  systems_.energy_fraction = std::clamp(fraction, 0.0, 1.0);
  // Energy usage: what the engines draw now, as a fraction of the start's energy per second.
  double usage = 0.0;
  if (systems_.battery_capacity_j > 0.0) {
    usage = power_w / setup_.battery_efficiency / systems_.battery_capacity_j;
  } else if (systems_.fuel_initial_kg > 0.0) {
    double pps = 0.0;
    for (auto p : p_fuel_flow_pps_) {
      if (p != fdm::kNoProperty) pps += std::max(0.0, m.property(p));
    }
    usage = pps * kLbToKg / systems_.fuel_initial_kg;
  }
  systems_.energy_usage_rate_per_s = usage;
  systems_.thrust_n = m.property(fdm::CoreProperty::ForcesFbxPropLbs) * fdm::units::kLbfToN;
  systems_.weight_on_wheels = p_wow_ != fdm::kNoProperty && m.property(p_wow_) > 0.5;

  const fdm::ModelState& t = vehicle_.truth();
  const double ground_m = setup_.terrain
                              ? setup_.terrain->elevation_m(t.latitude_geod_rad, t.longitude_rad)
                              : t.altitude_msl_m - t.altitude_agl_m;
  // Above the higher of the terrain and the flight model's own ground.
  const double agl_m = std::min(t.altitude_agl_m, t.altitude_msl_m - ground_m);
  if (!airborne_ && agl_m > 3.0) airborne_ = true;
  // A landing's touchdown (Landing mode, the gear on the flight model's ground) is no crash.
  const RecoveryPhase rp = vehicle_.recovery_status().phase;
  const bool landing = vehicle_.mode() == FlightMode::Landing && rp != RecoveryPhase::None;
  const bool wheels_down = m.property(fdm::CoreProperty::GearWowAny) != 0.0;
  const RecoveryStatus& rs = vehicle_.recovery_status();
  const Runway& rwy = vehicle_.recovery_runway();
  // Low over the runway in the final, flare or a go-around: about to touch down on the gear.
  const bool over_runway = std::abs(rs.cross_m) < rwy.width_m && rs.along_m > -100.0 &&
                           rs.along_m < rwy.length_m + 100.0;
  const bool touched_down =
      landing && (wheels_down || rp == RecoveryPhase::Rollout || rp == RecoveryPhase::Stopped);
  const bool landing_contact =
      touched_down || (landing && over_runway &&
                       (rp == RecoveryPhase::Final || rp == RecoveryPhase::Flare ||
                        rp == RecoveryPhase::GoAround));
  // 1 m: the gear of a vehicle at rest on the ground keeps its CG above the terrain.
  if ((airborne_ && agl_m <= 1.0 && !landing_contact) || m.diverged()) {
    systems_.on_ground = true;
    char text[160];
    std::snprintf(text, sizeof text,
                  "ground contact (terrain %.0f m) at %.1f m/s, sinking %.1f m/s, t = %.1f s",
                  ground_m, t.ground_speed_m_s, t.velocity_ned_m_s.z(), t.time_s);
    health_.set(Subsystem::Mechanical, HealthState::Failed, m.diverged() ? "flight model diverged" : text);
  }
  // Launch: an abort or a failed launch is reported once (a #1100 alert through the health).
  const LaunchStatus& ls = vehicle_.launch_status();
  const LaunchPhase launch_phase = ls.phase;
  if (launch_phase != last_launch_phase_) {
    if (launch_phase == LaunchPhase::Aborted) {
      health_.set(Subsystem::Vsm, HealthState::Warning, ls.message);
    } else if (launch_phase == LaunchPhase::Failed) {
      health_.set(Subsystem::Vsm, HealthState::Emergency, ls.message);
    } else if (launch_phase == LaunchPhase::GroundRoll || launch_phase == LaunchPhase::Catapult) {
      health_.clear(Subsystem::Vsm);
    }
    last_launch_phase_ = launch_phase;
  }
  // Phase.
  if (systems_.on_ground || (landing && rp == RecoveryPhase::Stopped)) {
    systems_.phase = VehiclePhase::Landed;
  } else if (touched_down) {
    systems_.phase = VehiclePhase::Rollout;
  } else if (landing && airborne_) {
    systems_.phase = VehiclePhase::Landing;
  } else if (launch_phase == LaunchPhase::Aborted || launch_phase == LaunchPhase::Failed) {
    systems_.phase = VehiclePhase::LaunchAbort;
  } else if (!airborne_ && vehicle_.mode() == FlightMode::Launch) {
    systems_.phase = VehiclePhase::Flight;  // the ground roll or the catapult stroke
  } else if (!airborne_) {
    systems_.phase = vehicle_.time_s() < setup_.power_up_s ? VehiclePhase::PowerUp
                     : systems_.engine_running            ? VehiclePhase::PreLaunch
                                                          : VehiclePhase::PreStart;
  } else if (systems_.termination == TerminationState::Executed) {
    systems_.phase = VehiclePhase::Terminated;
  } else if (systems_.gliding || systems_.returning_home) {
    systems_.phase = VehiclePhase::Contingency;
  } else {
    systems_.phase = VehiclePhase::Flight;
  }

  if (vehicle_.time_s() < next_health_update_s_) return;
  next_health_update_s_ = vehicle_.time_s() + 1.0;
  char text[160];
  // Energy.
  if (systems_.energy_fraction <= 0.0) {
    health_.set(Subsystem::PropulsionEnergy, HealthState::Failed, "no energy left");
  } else if (systems_.energy_fraction < 0.05) {
    health_.set(Subsystem::PropulsionEnergy, HealthState::Emergency, "energy below 5 %");
  } else if (systems_.energy_fraction < 0.10) {
    health_.set(Subsystem::PropulsionEnergy, HealthState::Warning, "energy below 10 %");
  } else if (systems_.energy_fraction < 0.20) {
    health_.set(Subsystem::PropulsionEnergy, HealthState::Caution, "energy below 20 %");
  } else {
    health_.clear(Subsystem::PropulsionEnergy);
  }
  // Navigation.
  if (sensors_.ins_failed()) {
    health_.set(Subsystem::Navigation, HealthState::Emergency, "INS failed: attitude degraded");
  } else if (!sensors_.gps_available()) {
    std::snprintf(text, sizeof text, "GPS lost for %.0f s: INS dead reckoning, error %.0f m",
                  sensors_.gps_outage_s(), sensors_.horizontal_error_m());
    health_.set(Subsystem::Navigation, HealthState::Warning, text);
  } else if (!sensors_.air_data_available()) {
    health_.set(Subsystem::Navigation, HealthState::Warning, "air data failed: values frozen");
  } else {
    health_.clear(Subsystem::Navigation);
  }
}

// ---------------------------------------------------------------------------------------------
// World

// Players plus a lookup of the vehicles by id: what the payloads track (TargetSlaved). Held by
// pointer so that the vehicles' pointers to it stay valid when the World moves.
struct World::Directory final : TargetSource {
  PlayerSet players;
  std::vector<SimulatedVehicle*> vehicles;

  std::optional<TargetPosition> find_target(std::string_view id) const override {
    if (const Player* p = players.find(id)) {
      const PlayerState& s = p->state();
      return TargetPosition{s.latitude_rad, s.longitude_rad, s.altitude_m};
    }
    for (const SimulatedVehicle* v : vehicles) {
      if (v->id() == id) {
        const fdm::ModelState& t = v->vehicle().truth();
        return TargetPosition{t.latitude_geod_rad, t.longitude_rad, t.altitude_msl_m};
      }
    }
    return std::nullopt;
  }

  std::optional<std::string> nearest_target(double lat, double lon, std::string_view exclude,
                                            double max_distance_m) const override {
    std::optional<std::string> best;
    double best_m = max_distance_m;
    const double m_lat = fdm::meridian_radius_m(lat);
    const double m_lon = fdm::prime_vertical_radius_m(lat) * std::cos(lat);
    auto consider = [&](const std::string& id, double plat, double plon) {
      if (id == exclude) return;
      const double d = std::hypot((plat - lat) * m_lat, std::remainder(plon - lon, 2.0 * kPi) * m_lon);
      if (d <= best_m) {
        best_m = d;
        best = id;
      }
    };
    for (std::size_t i = 0; i < players.size(); ++i) {
      const PlayerState& s = players.at(i).state();
      consider(players.at(i).setup().id, s.latitude_rad, s.longitude_rad);
    }
    for (const SimulatedVehicle* v : vehicles) {
      const fdm::ModelState& t = v->vehicle().truth();
      consider(v->id(), t.latitude_geod_rad, t.longitude_rad);
    }
    return best;
  }
};

World::World(const WorldOptions& options)
    : options_(options), directory_(std::make_unique<Directory>()) {
  if (const std::string err = options_.validate(); !err.empty()) throw Error(err);
}

std::size_t World::add_player(const PlayerSetup& setup) {
  if (find(setup.id) != nullptr) {
    throw Error("player '" + setup.id + "': the id is already used by a vehicle of this world");
  }
  return directory_->players.add(setup);
}

bool World::remove_player(std::string_view id) { return directory_->players.remove(id); }
const PlayerSet& World::players() const { return directory_->players; }
void World::set_player_terrain(std::shared_ptr<const Terrain> terrain) {
  directory_->players.set_terrain(std::move(terrain));
}
const TargetSource& World::targets() const { return *directory_; }
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::size_t World::add_vehicle(const VehicleSetup& setup) {
  if (find(setup.id) != nullptr) {
    throw Error("vehicle '" + setup.id + "': the id is already used in this world");
  }
  if (directory_->players.find(setup.id) != nullptr) {
    throw Error("vehicle '" + setup.id + "': the id is already used by a player of this world");
  }
  auto v = std::make_unique<SimulatedVehicle>(setup, options_.seed);
  v->set_target_source(directory_.get());
  fdm::WindModel& w = v->vehicle().model().wind();
  if (options_.wind_speed_m_s > 0.0) w.set_steady_wind_from(options_.wind_from_rad, options_.wind_speed_m_s);
  if (options_.turbulence && *options_.turbulence != fdm::TurbulenceSeverity::None) {
    fdm::TurbulenceOptions t;
    t.severity = *options_.turbulence;
    t.wingspan_m = setup.aircraft->wing_span_m();
    w.set_turbulence(t);
  }
  directory_->vehicles.push_back(v.get());
  vehicles_.push_back(std::move(v));
  for (const StoreStation& st : setup.stores) racks_.push_back(StoreRack{setup.id, st, 0});
  return vehicles_.size() - 1;
}

void World::remove_vehicle(std::size_t index) {
  if (index >= vehicles_.size()) {
    throw Error("world: remove_vehicle index " + std::to_string(index) + " is out of range (" +
                std::to_string(vehicles_.size()) + " vehicles)");
  }
  directory_->vehicles.erase(directory_->vehicles.begin() + static_cast<std::ptrdiff_t>(index));
  vehicles_.erase(vehicles_.begin() + static_cast<std::ptrdiff_t>(index));
}

bool World::remove_vehicle(std::string_view id) {
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    if (vehicles_[i]->id() == id) {
      remove_vehicle(i);
      return true;
    }
  }
  return false;
}

SimulatedVehicle* World::find(std::string_view id) {
  for (auto& v : vehicles_) {
    if (v->id() == id) return v.get();
  }
  return nullptr;
}

void World::step() {
  const double dt = options_.step_s;
  directory_->players.step(dt);
  if (!follows_.empty()) update_formations();
  for (auto& v : vehicles_) v->step(dt);
  if (!racks_.empty() || !falling_.empty()) update_stores();
  ++steps_;
}

void World::run_batch(double end_s) {
  while (time_s() < end_s - 1e-9) step();
}

void World::run_paced(double end_s, double speed_factor,
                      const std::function<void(const World&)>& after_step) {
  if (!(speed_factor > 0.0) || !std::isfinite(speed_factor)) {
    throw Error("world: run_paced speed_factor = " + std::to_string(speed_factor) +
                " must be finite and > 0");
  }
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  const double sim0 = time_s();
  while (time_s() < end_s - 1e-9) {
    const double due_s = (time_s() - sim0) / speed_factor;
    const auto due = wall0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(due_s));
    if (Clock::now() < due) std::this_thread::sleep_until(due);
    step();
    if (after_step) after_step(*this);
  }
}

}  // namespace avsim

// --- follow the lead ------------------------------------------------------------------

namespace avsim {

CommandResult World::refuse_follow(std::string message) {
  ++follow_refusals_;
  last_follow_error_ = std::move(message);
  return CommandResult::Invalid;
}

CommandResult World::command_follow(std::string_view follower_id, std::string_view leader_id,
                                    const FormationOffset& offset,
                                    const FormationOptions& options) {
  if (find(leader_id) == nullptr)
    return refuse_follow("follow: no vehicle '" + std::string(leader_id) + "' to follow");
  if (leader_id == follower_id)
    return refuse_follow("follow: vehicle '" + std::string(follower_id) +
                         "' cannot follow itself");
  return command_follow(follower_id, LeaderSource{}, std::string(leader_id), offset, options);
}

CommandResult World::command_follow(std::string_view follower_id, LeaderSource leader,
                                    std::string leader_name, const FormationOffset& offset,
                                    const FormationOptions& options) {
  if (find(follower_id) == nullptr)
    return refuse_follow("follow: no vehicle '" + std::string(follower_id) + "' to command");
  const bool by_id = !leader;
  if (by_id && find(leader_name) == nullptr)
    return refuse_follow("follow: no leader given for vehicle '" + std::string(follower_id) + "'");
  std::string err = offset.validate();
  if (!err.empty()) return refuse_follow("follow: vehicle '" + std::string(follower_id) + "': " + err);
  (void)stop_follow(follower_id);
  follows_.push_back(Follow{std::string(follower_id), std::move(leader),
                            by_id ? leader_name : std::string(),
                            FormationController(leader_name, offset, options)});
  return CommandResult::Accepted;
}

bool World::stop_follow(std::string_view follower_id) {
  for (std::size_t i = 0; i < follows_.size(); ++i) {
    if (follows_[i].follower == follower_id) {
      follows_.erase(follows_.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  }
  return false;
}

const FormationStatus* World::formation_status(std::string_view follower_id) const {
  for (const Follow& f : follows_) {
    if (f.follower == follower_id) return &f.controller.status();
  }
  return nullptr;
}

void World::update_formations() {
  const double dt = options_.step_s;
  for (Follow& f : follows_) {
    if (!f.controller.active()) continue;
    SimulatedVehicle* follower = find(f.follower);
    if (follower == nullptr) continue;
    std::optional<LeaderState> leader;
    if (f.source) {
      leader = f.source();
    } else if (const SimulatedVehicle* lv = find(f.leader_id)) {
      const fdm::ModelState& t = lv->vehicle().truth();
      LeaderState p;
      p.latitude_rad = t.latitude_geod_rad;
      p.longitude_rad = t.longitude_rad;
      p.altitude_msl_m = t.altitude_msl_m;
      p.velocity_ned_m_s = t.velocity_ned_m_s;
      p.heading_rad = t.psi_rad;
      // Coordinated-turn rate from bank and airspeed: it leads the heading change.
      p.turn_rate_rad_s = 9.80665 * std::tan(t.phi_rad) / std::max(1.0, t.true_airspeed_m_s);
      leader = p;
    }
    f.controller.update(follower->vehicle(), leader, dt);
  }
}

}  // namespace avsim

// --- stores -----------------------------------------------------------------------------

namespace avsim {

CommandResult World::refuse_store(std::string message) {
  ++store_refusals_;
  last_store_error_ = std::move(message);
  return CommandResult::Invalid;
}

CommandResult World::release_store(std::string_view vehicle_id, int station) {
  SimulatedVehicle* v = find(vehicle_id);
  if (v == nullptr)
    return refuse_store("release_store: no vehicle '" + std::string(vehicle_id) + "'");
  StoreRack* rack = nullptr;
  for (StoreRack& r : racks_) {
    if (r.vehicle == vehicle_id && r.station.station == station) rack = &r;
  }
  if (rack == nullptr)
    return refuse_store("release_store: vehicle '" + std::string(vehicle_id) +
                        "' has no store station " + std::to_string(station));
  if (rack->station.count <= 0)
    return refuse_store("release_store: station " + std::to_string(station) + " of vehicle '" +
                        std::string(vehicle_id) + "' has no store left");
  try {
    falling_.emplace_back(rack->station.store, v->vehicle().truth(), v->setup().terrain,
                          v->setup().initial.terrain_elevation_m);
  } catch (const std::exception& e) {
    return refuse_store("release_store: station " + std::to_string(station) + " of vehicle '" +
                        std::string(vehicle_id) + "': the store cannot start its fall: " + e.what());
  }
  releases_.push_back(Release{std::string(vehicle_id), station, time_s()});
  --rack->station.count;
  return CommandResult::Accepted;
}

int World::stores_remaining(std::string_view vehicle_id, int station) const {
  for (const StoreRack& r : racks_) {
    if (r.vehicle == vehicle_id && r.station.station == station) return r.station.count;
  }
  return -1;
}

void World::update_stores() {
  // Releases due at waypoints: a Payload action "release_store" (target_id = station) of a
  // waypoint the carrier has just reached.
  for (std::size_t i = 0; i < racks_.size(); ++i) {
    SimulatedVehicle* v = find(racks_[i].vehicle);
    if (v == nullptr) continue;
    const NavigationStatus& ns = v->vehicle().navigation_status();
    if (ns.waypoints_reached == racks_[i].waypoints_seen) continue;
    racks_[i].waypoints_seen = ns.waypoints_reached;
    const Waypoint* w = v->vehicle().mission().waypoint(ns.last_reached_waypoint);
    if (w == nullptr) continue;
    for (const WaypointAction& a : w->actions) {
      if (a.type == WaypointActionType::Payload && a.text == "release_store" &&
          a.target_id == racks_[i].station.station)
        (void)release_store(racks_[i].vehicle, racks_[i].station.station);
    }
  }
  const double dt = options_.step_s;
  for (std::size_t i = 0; i < falling_.size();) {
    if (!falling_[i].step(dt)) {
      ++i;
      continue;
    }
    StoreImpact imp = falling_[i].impact();
    imp.vehicle = releases_[i].vehicle;
    imp.station = releases_[i].station;
    imp.release_time_s = releases_[i].time_s;
    imp.impact_time_s += releases_[i].time_s;
    impacts_.push_back(std::move(imp));
    falling_.erase(falling_.begin() + static_cast<std::ptrdiff_t>(i));
    releases_.erase(releases_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

}  // namespace avsim
