// The C ABI of avsim (bindings/c/include/avsim/avsim.h) over the C++ libraries.
//
// Every entry point runs its body through guard(), which catches every exception and maps it to
// a status code and the thread-local last-error message: no exception leaves this file.

#include "avsim/avsim.h"
#include "avsim/flightgear.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <numbers>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "avsim/commands.hpp"
#include "avsim/failures.hpp"
#include "avsim/library.hpp"
#include "avsim/loiter.hpp"
#include "avsim/mission.hpp"
#include "avsim/scenario.hpp"
#include "avsim/vehicle.hpp"
#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "fdm/error.hpp"
#include "fdm/model.hpp"

#ifdef AVSIM_C_HAVE_VSM
#include <chrono>

#include "avsim_vsm/adapter.hpp"
#include "avsim_vsm/dis_link.hpp"
#include "vsm/error.hpp"
#include "vsm/udp_transport.hpp"
#include "vsm/vsm.hpp"

namespace {
/// One running VSM: its socket, the adapter over the vehicle and the VSM core. Serviced by
/// avsim_world_step / avsim_world_run_until / avsim_vsm_service on the caller's thread.
struct VsmRun {
  const avsim::SimulatedVehicle* vehicle{nullptr};
  std::unique_ptr<vsm::UdpTransport> udp;
  std::unique_ptr<avsim_vsm::SimulatedVehicleAdapter> adapter;
  std::unique_ptr<vsm::Vsm> core;
};
double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace
#endif

struct avsim_world {
  avsim::World world;
  double end_s{600.0};
  // avsim_flightgear_start: native-fdm senders, after world (destroyed first).
  std::vector<std::pair<const avsim::SimulatedVehicle*, std::unique_ptr<avsim::FlightGearOutput>>> flightgear;
  void service_flightgear() {
    for (auto& [v, out] : flightgear) (void)out->update();
  }
  // Aircraft loaded by avsim_world_add_vehicle, keyed by "<root>\n<name>", shared by vehicles.
  std::map<std::string, std::shared_ptr<const fdm::AircraftDefinition>> aircraft;
#ifdef AVSIM_C_HAVE_VSM
  std::vector<VsmRun> vsms;  // declared after `world`: destroyed first
  std::unique_ptr<avsim_vsm::DisLink> dis;  // avsim_dis_start
  /// Adapters see the step just taken, then each VSM handles its datagrams and sends status;
  /// DIS publishes and receives.
  void service_vsms() {
    if (dis) dis->update();
    if (vsms.empty()) return;
    const double now = unix_now_s();
    for (VsmRun& r : vsms) {
      r.adapter->update();
      r.core->service(now);
    }
  }
  VsmRun* vsm_of(const avsim::SimulatedVehicle* v) {
    for (VsmRun& r : vsms) {
      if (r.vehicle == v) return &r;
    }
    return nullptr;
  }
  /// @return whether every step must be followed by service_vsms().
  bool serviced() const { return !vsms.empty() || dis != nullptr; }
#else
  void service_vsms() {}
#endif
  explicit avsim_world(avsim::World w) : world(std::move(w)) {}
};

namespace {

thread_local std::string t_last_error;

/// An error raised inside this file with the status it maps to.
struct Status {
  int code;
  std::string message;
};

[[noreturn]] void fail(int code, std::string message) { throw Status{code, std::move(message)}; }

std::mutex g_log_mutex;
avsim_log_callback g_log_callback = nullptr;
void* g_log_user_data = nullptr;

int set_error(int code, std::string message) {
  t_last_error = std::move(message);
  avsim_log_callback cb;
  void* user;
  {
    std::lock_guard<std::mutex> lock(g_log_mutex);
    cb = g_log_callback;
    user = g_log_user_data;
  }
  if (cb != nullptr) {
    try {
      cb(code, t_last_error.c_str(), user);
    } catch (...) {  // a C++ host's callback must not unwind through us
    }
  }
  return code;
}

/// Runs `body` (returning a status), mapping every exception to a status. `avsim_error_code` is
/// the status of an avsim::Error / fdm::Error in this call's context (a file error when loading).
template <typename F>
int guard(const char* function, int avsim_error_code, F&& body) noexcept {
  try {
    return body();
  } catch (const Status& s) {
    return set_error(s.code, std::string(function) + ": " + s.message);
  } catch (const fdm::XmlError& e) {
    return set_error(AVSIM_E_FILE, std::string(function) + ": " + e.what());
  } catch (const fdm::Error& e) {
    return set_error(avsim_error_code, std::string(function) + ": " + e.what());
  } catch (const avsim::Error& e) {
    return set_error(avsim_error_code, std::string(function) + ": " + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return set_error(AVSIM_E_FILE, std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return set_error(AVSIM_E_NO_MEMORY, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return set_error(AVSIM_E_INTERNAL, std::string(function) + ": " + e.what());
  } catch (...) {
    return set_error(AVSIM_E_INTERNAL, std::string(function) + ": unknown exception");
  }
}

void need(const void* p, const char* what) {
  if (p == nullptr) fail(AVSIM_E_NULL, std::string(what) + " is NULL");
}

void need_version(uint32_t got, uint32_t known, const char* what) {
  if (got == 0 || got > known) {
    fail(AVSIM_E_VERSION, std::string(what) + ".version is " + std::to_string(got) +
                              ", this library knows versions 1.." + std::to_string(known) +
                              " (initialise it with its _INIT macro)");
  }
}

void need_finite(double v, const char* what) {
  if (!std::isfinite(v)) fail(AVSIM_E_INVALID_ARGUMENT, std::string(what) + " is not finite");
}

template <typename E>
E to_enum(int v, int count, const char* what) {
  if (v < 0 || v >= count) {
    fail(AVSIM_E_INVALID_ARGUMENT, std::string(what) + " is " + std::to_string(v) +
                                       ", valid 0.." + std::to_string(count - 1));
  }
  return static_cast<E>(v);
}

avsim::SimulatedVehicle& vehicle_at(avsim_world* w, int i) {
  need(w, "world");
  if (i < 0 || static_cast<std::size_t>(i) >= w->world.size()) {
    fail(AVSIM_E_RANGE, "vehicle index " + std::to_string(i) + " out of range (the world has " +
                            std::to_string(w->world.size()) + " vehicles)");
  }
  return w->world.vehicle(static_cast<std::size_t>(i));
}
const avsim::SimulatedVehicle& vehicle_at(const avsim_world* w, int i) {
  return vehicle_at(const_cast<avsim_world*>(w), i);
}

/// Maps a command result to a status.
int command_status(avsim::CommandResult r, const avsim::Vehicle& v, const char* what) {
  using avsim::CommandResult;
  switch (r) {
    case CommandResult::Accepted: return AVSIM_OK;
    case CommandResult::LimitedByEnvelope:
      return set_error(AVSIM_WARNING, std::string(what) + ": applied, limited by the flight envelope");
    case CommandResult::Invalid: fail(AVSIM_E_INVALID_ARGUMENT, v.last_command_error());
    case CommandResult::Unsupported: fail(AVSIM_E_REFUSED, "not supported by this vehicle");
    case CommandResult::UnknownWaypoint: fail(AVSIM_E_RANGE, "no route holds the waypoint");
    case CommandResult::NoMission: fail(AVSIM_E_STATE, "no mission loaded");
  }
  fail(AVSIM_E_INTERNAL, "unknown command result");
}

std::string str(const char* s) { return s ? std::string(s) : std::string(); }

avsim::WorldOptions world_options(const avsim_world_options* o) {
  avsim::WorldOptions wo;
  if (o == nullptr) return wo;
  need_version(o->version, AVSIM_WORLD_OPTIONS_VERSION, "avsim_world_options");
  wo.seed = o->seed;
  wo.step_s = o->step_s;
  wo.wind_from_rad = o->wind_from_rad;
  wo.wind_speed_m_s = o->wind_speed_m_s;
  if (o->turbulence != AVSIM_TURBULENCE_OFF) {
    wo.turbulence = to_enum<fdm::TurbulenceSeverity>(o->turbulence, 4, "turbulence");
  }
  if (std::string err = wo.validate(); !err.empty()) fail(AVSIM_E_INVALID_ARGUMENT, err);
  return wo;
}

void need_file(const char* path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fail(AVSIM_E_FILE, std::string(what) + " '" + path + "' does not exist or is not a file");
  }
}

int add_vehicle(int* out_index, avsim_world* w, const avsim_vehicle_options* o) {
  need(w, "world");
  need(o, "vehicle options");
  need_version(o->version, AVSIM_VEHICLE_OPTIONS_VERSION, "avsim_vehicle_options");
  need(o->id, "vehicle options id");
  need(o->root_dir, "vehicle options root_dir");
  need(o->aircraft, "vehicle options aircraft");
  if (o->id[0] == '\0') fail(AVSIM_E_INVALID_ARGUMENT, "vehicle id is empty");
  if (w->world.find(o->id) != nullptr) {
    fail(AVSIM_E_INVALID_ARGUMENT, std::string("vehicle id '") + o->id + "' is already in use");
  }
  avsim::VehicleSetup s;
  s.id = o->id;
  const std::string key = str(o->root_dir) + "\n" + o->aircraft;
  auto it = w->aircraft.find(key);
  if (it == w->aircraft.end()) {
    const std::filesystem::path file = std::filesystem::path(o->root_dir) / "aircraft" /
                                       o->aircraft / (std::string(o->aircraft) + ".xml");
    need_file(file.string().c_str(), "aircraft file");
    try {
      it = w->aircraft.emplace(key, fdm::AircraftDefinition::load(o->root_dir, o->aircraft)).first;
    } catch (const fdm::Error& e) {
      fail(AVSIM_E_FILE, e.what());
    }
  }
  s.aircraft = it->second;
  if (o->config_file != nullptr) {
    need_file(o->config_file, "vehicle config file");
    try {
      s.config = avsim::load_vehicle_config(o->config_file);
    } catch (const avsim::Error& e) {
      fail(AVSIM_E_FILE, e.what());
    }
  }
  if (o->init_file != nullptr) {
    need_file(o->init_file, "init file");
    s.initial = fdm::load_initial_conditions(o->init_file);
  } else {
    need_finite(o->latitude_rad, "latitude_rad");
    need_finite(o->longitude_rad, "longitude_rad");
    need_finite(o->altitude_msl_m, "altitude_msl_m");
    need_finite(o->heading_rad, "heading_rad");
    need_finite(o->terrain_elevation_m, "terrain_elevation_m");
    if (!(o->true_airspeed_m_s > 0.0) || !std::isfinite(o->true_airspeed_m_s)) {
      fail(AVSIM_E_INVALID_ARGUMENT,
           "true_airspeed_m_s is " + std::to_string(o->true_airspeed_m_s) + ", must be > 0");
    }
    if (std::fabs(o->latitude_rad) > std::numbers::pi / 2 || std::fabs(o->longitude_rad) > std::numbers::pi) {
      fail(AVSIM_E_INVALID_ARGUMENT, "latitude_rad/longitude_rad outside [-pi/2, pi/2]/[-pi, pi]");
    }
    s.initial.latitude_geod_rad = o->latitude_rad;
    s.initial.longitude_rad = o->longitude_rad;
    s.initial.altitude_msl_m = o->altitude_msl_m;
    s.initial.terrain_elevation_m = o->terrain_elevation_m;
    s.initial.true_airspeed_m_s = o->true_airspeed_m_s;
    s.initial.psi_rad = o->heading_rad;
    s.initial.running_engines = {-1};
  }
  s.link_loss_action = o->return_home_on_link_loss ? avsim::LinkLossAction::ReturnHome
                                                   : avsim::LinkLossAction::Continue;
  s.glide_on_engine_failure = o->glide_on_engine_failure != 0;
  const std::size_t index = w->world.add_vehicle(s);
  if (out_index) *out_index = static_cast<int>(index);
  return AVSIM_OK;
}

avsim::FlightMode flight_mode(int m) { return to_enum<avsim::FlightMode>(m, 4, "mode"); }

}  // namespace

extern "C" {

uint32_t avsim_version(void) {
  return AVSIM_VERSION_NUMBER;
}
const char* avsim_version_string(void) { return avsim::version_string(); }

const char* avsim_status_string(int status) {
  switch (status) {
    case AVSIM_OK: return "AVSIM_OK";
    case AVSIM_WARNING: return "AVSIM_WARNING";
    case AVSIM_E_INVALID_ARGUMENT: return "AVSIM_E_INVALID_ARGUMENT";
    case AVSIM_E_NULL: return "AVSIM_E_NULL";
    case AVSIM_E_RANGE: return "AVSIM_E_RANGE";
    case AVSIM_E_FILE: return "AVSIM_E_FILE";
    case AVSIM_E_STATE: return "AVSIM_E_STATE";
    case AVSIM_E_REFUSED: return "AVSIM_E_REFUSED";
    case AVSIM_E_NOT_AVAILABLE: return "AVSIM_E_NOT_AVAILABLE";
    case AVSIM_E_VERSION: return "AVSIM_E_VERSION";
    case AVSIM_E_NO_MEMORY: return "AVSIM_E_NO_MEMORY";
    case AVSIM_E_INTERNAL: return "AVSIM_E_INTERNAL";
    default: return "unknown status";
  }
}
const char* avsim_last_error(void) { return t_last_error.c_str(); }
void avsim_clear_error(void) { t_last_error.clear(); }
int avsim_set_log_callback(avsim_log_callback callback, void* user_data) {
  std::lock_guard<std::mutex> lock(g_log_mutex);
  g_log_callback = callback;
  g_log_user_data = user_data;
  return AVSIM_OK;
}

int avsim_world_options_init(avsim_world_options* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_world_options_init: out is NULL");
  const avsim_world_options defaults = AVSIM_WORLD_OPTIONS_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_vehicle_options_init(avsim_vehicle_options* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_vehicle_options_init: out is NULL");
  const avsim_vehicle_options defaults = AVSIM_VEHICLE_OPTIONS_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_steering_init(avsim_steering* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_steering_init: out is NULL");
  const avsim_steering defaults = AVSIM_STEERING_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_loiter_init(avsim_loiter* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_loiter_init: out is NULL");
  const avsim_loiter defaults = AVSIM_LOITER_INIT;
  *out = defaults;
  out->altitude_m = std::nan("");
  return AVSIM_OK;
}

int avsim_vehicle_state_init(avsim_vehicle_state* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_vehicle_state_init: out is NULL");
  const avsim_vehicle_state defaults = AVSIM_VEHICLE_STATE_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_waypoint_init(avsim_waypoint* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_waypoint_init: out is NULL");
  const avsim_waypoint defaults = AVSIM_WAYPOINT_INIT;
  *out = defaults;
  out->altitude_m = std::nan("");
  return AVSIM_OK;
}
int avsim_mission_init(avsim_mission* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_mission_init: out is NULL");
  const avsim_mission defaults = AVSIM_MISSION_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_failure_init(avsim_failure* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_failure_init: out is NULL");
  const avsim_failure defaults = AVSIM_FAILURE_INIT;
  *out = defaults;
  return AVSIM_OK;
}
int avsim_vsm_options_init(avsim_vsm_options* out) {
  if (!out) return set_error(AVSIM_E_NULL, "avsim_vsm_options_init: out is NULL");
  const avsim_vsm_options defaults = AVSIM_VSM_OPTIONS_INIT;
  *out = defaults;
  return AVSIM_OK;
}

int avsim_world_create(avsim_world** out, const avsim_world_options* options) {
  return guard("avsim_world_create", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    *out = nullptr;
    *out = new avsim_world(avsim::World(world_options(options)));
    return AVSIM_OK;
  });
}

int avsim_world_create_from_scenario(avsim_world** out, const char* scenario_file,
                                     const char* data_dir) {
  return guard("avsim_world_create_from_scenario", AVSIM_E_FILE, [&] {
    need(out, "out");
    *out = nullptr;
    need(scenario_file, "scenario_file");
    need_file(scenario_file, "scenario file");
    const avsim::Scenario s =
        avsim::load_scenario(scenario_file, data_dir ? std::filesystem::path(data_dir)
                                                     : std::filesystem::path());
    auto w = std::make_unique<avsim_world>(avsim::build_world(s));
    w->end_s = s.end_s;
    *out = w.release();
    return AVSIM_OK;
  });
}

int avsim_world_create_from_aircraft(avsim_world** out, const avsim_world_options* world_options_,
                                     const avsim_vehicle_options* vehicle) {
  return guard("avsim_world_create_from_aircraft", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    *out = nullptr;
    need(vehicle, "vehicle options");
    auto w = std::make_unique<avsim_world>(avsim::World(world_options(world_options_)));
    add_vehicle(nullptr, w.get(), vehicle);
    *out = w.release();
    return AVSIM_OK;
  });
}

void avsim_world_destroy(avsim_world* world) {
  try {
    delete world;
  } catch (...) {
    t_last_error = "avsim_world_destroy: exception while destroying the world";
  }
}

int avsim_world_add_vehicle(int* out_index, avsim_world* world,
                            const avsim_vehicle_options* vehicle) {
  return guard("avsim_world_add_vehicle", AVSIM_E_INVALID_ARGUMENT,
               [&] { return add_vehicle(out_index, world, vehicle); });
}

int avsim_world_remove_vehicle(avsim_world* world, int vehicle) {
  return guard("avsim_world_remove_vehicle", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
#ifdef AVSIM_C_HAVE_VSM
    // Its VSM (if any) refers to the vehicle: stop it first.
    std::erase_if(world->vsms, [v](const VsmRun& r) { return r.vehicle == v; });
#endif
    std::erase_if(world->flightgear, [v](const auto& f) { return f.first == v; });
    world->world.remove_vehicle(static_cast<std::size_t>(vehicle));
    return AVSIM_OK;
  });
}

int avsim_world_vehicle_count(int* out, const avsim_world* world) {
  return guard("avsim_world_vehicle_count", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = static_cast<int>(world->world.size());
    return AVSIM_OK;
  });
}

int avsim_world_find_vehicle(int* out, const avsim_world* world, const char* id) {
  return guard("avsim_world_find_vehicle", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    need(id, "id");
    for (std::size_t i = 0; i < world->world.size(); ++i) {
      if (world->world.vehicle(i).id() == id) {
        *out = static_cast<int>(i);
        return AVSIM_OK;
      }
    }
    fail(AVSIM_E_RANGE, std::string("no vehicle has id '") + id + "'");
  });
}

int avsim_world_time(double* out, const avsim_world* world) {
  return guard("avsim_world_time", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = world->world.time_s();
    return AVSIM_OK;
  });
}

int avsim_world_step_size(double* out, const avsim_world* world) {
  return guard("avsim_world_step_size", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = world->world.options().step_s;
    return AVSIM_OK;
  });
}

int avsim_world_scenario_end_time(double* out, const avsim_world* world) {
  return guard("avsim_world_scenario_end_time", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = world->end_s;
    return AVSIM_OK;
  });
}

int avsim_world_step(avsim_world* world) {
  return guard("avsim_world_step", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(world, "world");
    world->world.step();  // documented never to throw; guarded all the same
    world->service_vsms();
    world->service_flightgear();
    return AVSIM_OK;
  });
}

int avsim_world_run_until(avsim_world* world, double end_s) {
  return guard("avsim_world_run_until", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(world, "world");
    need_finite(end_s, "end_s");
#ifdef AVSIM_C_HAVE_VSM
    const bool serviced = world->serviced();
#else
    const bool serviced = false;
#endif
    if (serviced || !world->flightgear.empty()) {
      // With a VSM, DIS or a FlightGear output running, every step is followed by their
      // servicing (as avsim_world_step).
      const double half_step_s = 0.5 * world->world.options().step_s;
      while (world->world.time_s() + half_step_s < end_s) {
        world->world.step();
#ifdef AVSIM_C_HAVE_VSM
        world->service_vsms();
#endif
        world->service_flightgear();
      }
      return AVSIM_OK;
    }
    world->world.run_batch(end_s);
    return AVSIM_OK;
  });
}

int avsim_vehicle_get_state(avsim_vehicle_state* out, const avsim_world* world, int vehicle) {
  return guard("avsim_vehicle_get_state", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need_version(out->version, AVSIM_VEHICLE_STATE_VERSION, "avsim_vehicle_state");
    const avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    const avsim::Vehicle& v = sv.vehicle();
    const fdm::ModelState& t = v.truth();
    const avsim::VehicleSystemsState& sys = sv.systems();
    const avsim::AutopilotStatus& ap = v.autopilot_status();
    const avsim::NavigationStatus& ns = v.navigation_status();
    avsim_vehicle_state& o = *out;
    o.time_s = v.time_s();
    o.latitude_rad = t.latitude_geod_rad;
    o.longitude_rad = t.longitude_rad;
    o.altitude_msl_m = t.altitude_msl_m;
    o.altitude_agl_m = t.altitude_agl_m;
    o.roll_rad = t.phi_rad;
    o.pitch_rad = t.theta_rad;
    o.heading_rad = t.psi_rad;
    o.roll_rate_rad_s = t.body_rates_rad_s.x();
    o.pitch_rate_rad_s = t.body_rates_rad_s.y();
    o.yaw_rate_rad_s = t.body_rates_rad_s.z();
    o.velocity_north_m_s = t.velocity_ned_m_s.x();
    o.velocity_east_m_s = t.velocity_ned_m_s.y();
    o.velocity_down_m_s = t.velocity_ned_m_s.z();
    o.ground_speed_m_s = t.ground_speed_m_s;
    o.climb_rate_m_s = -t.velocity_ned_m_s.z();
    o.true_airspeed_m_s = t.true_airspeed_m_s;
    o.calibrated_airspeed_m_s = t.calibrated_airspeed_m_s;
    o.equivalent_airspeed_m_s = t.equivalent_airspeed_m_s;
    o.mach = t.mach;
    o.alpha_rad = t.alpha_rad;
    o.beta_rad = t.beta_rad;
    o.dynamic_pressure_pa = t.dynamic_pressure_pa;
    o.wind_north_m_s = t.wind_ned_m_s.x();
    o.wind_east_m_s = t.wind_ned_m_s.y();
    o.wind_down_m_s = t.wind_ned_m_s.z();
    o.engine_count = sys.engine_count;
    o.engine_running = sys.engine_running ? 1 : 0;
    o.engine_failed = sys.engine_failed ? 1 : 0;
    o.engine_power_w = sys.engine_power_w;
    o.throttle_cmd_norm = ap.throttle_cmd_norm;
    o.mass_kg = t.mass_kg;
    o.fuel_kg = sys.fuel_kg;
    o.battery_energy_j = sys.battery_energy_j;
    o.energy_fraction = sys.energy_fraction;
    o.mode = static_cast<int>(v.mode());
    o.gliding = sys.gliding ? 1 : 0;
    o.returning_home = sys.returning_home ? 1 : 0;
    o.link_lost = sys.link_lost ? 1 : 0;
    o.on_ground = sys.on_ground ? 1 : 0;
    o.altitude_target_msl_m = ap.altitude_target_msl_m;
    o.airspeed_target_tas_m_s = ap.airspeed_target_tas_m_s;
    o.route_index = ns.route_index;
    o.from_waypoint = ns.from_waypoint;
    o.to_waypoint = ns.to_waypoint;
    o.next_waypoint = ns.next_waypoint;
    o.last_reached_waypoint = ns.last_reached_waypoint;
    o.waypoints_reached = ns.waypoints_reached;
    o.route_finished = ns.route_finished ? 1 : 0;
    o.distance_to_go_m = ns.distance_to_go_m;
    o.cross_track_m = ns.cross_track_m;
    o.loiter_captured = ns.loiter_captured ? 1 : 0;
    o.loiter_turns_flown = ns.loiter_turns_flown;
    return AVSIM_OK;
  });
}

int avsim_vehicle_set_mode(avsim_world* world, int vehicle, int mode) {
  return guard("avsim_vehicle_set_mode", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    const avsim::FlightMode m = flight_mode(mode);
    return command_status(v.command_mode(m), v, "set_mode");
  });
}

int avsim_world_follow(avsim_world* world, int follower, int leader, double behind_m,
                       double right_m, double above_m) {
  return guard("avsim_world_follow", AVSIM_E_INVALID_ARGUMENT, [&] {
    const std::string f = vehicle_at(world, follower).id();
    const std::string l = vehicle_at(world, leader).id();
    const avsim::FormationOffset off{behind_m, right_m, above_m};
    if (world->world.command_follow(f, l, off) != avsim::CommandResult::Accepted)
      fail(AVSIM_E_INVALID_ARGUMENT, world->world.last_follow_error());
    return AVSIM_OK;
  });
}

int avsim_world_formation_state(int* out_state, double* out_error_m, const avsim_world* world,
                                int follower) {
  return guard("avsim_world_formation_state", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out_state, "out_state");
    const std::string id = vehicle_at(world, follower).id();
    const avsim::FormationStatus* f = world->world.formation_status(id);
    *out_state = f ? static_cast<int>(f->state) : AVSIM_FORMATION_INACTIVE;
    if (out_error_m != nullptr) *out_error_m = f ? f->error_m : 0.0;
    return AVSIM_OK;
  });
}

int avsim_world_release_store(avsim_world* world, int vehicle, int station) {
  return guard("avsim_world_release_store", AVSIM_E_STATE, [&] {
    const std::string id = vehicle_at(world, vehicle).id();
    if (world->world.release_store(id, station) != avsim::CommandResult::Accepted)
      fail(AVSIM_E_STATE, world->world.last_store_error());
    return AVSIM_OK;
  });
}

int avsim_world_store_impact_count(int* out, const avsim_world* world) {
  return guard("avsim_world_store_impact_count", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = static_cast<int>(world->world.store_impacts().size());
    return AVSIM_OK;
  });
}

int avsim_world_get_store_impact(avsim_store_impact* out, const avsim_world* world, int index) {
  return guard("avsim_world_get_store_impact", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    const auto& all = world->world.store_impacts();
    if (index < 0 || static_cast<std::size_t>(index) >= all.size())
      fail(AVSIM_E_RANGE, "store impact index " + std::to_string(index) + " out of range (" +
                              std::to_string(all.size()) + " impacts)");
    const avsim::StoreImpact& i = all[static_cast<std::size_t>(index)];
    out->vehicle = -1;
    for (std::size_t k = 0; k < world->world.size(); ++k) {
      if (world->world.vehicle(k).id() == i.vehicle) out->vehicle = static_cast<int>(k);
    }
    out->station = i.station;
    out->release_time_s = i.release_time_s;
    out->impact_time_s = i.impact_time_s;
    out->latitude_rad = i.latitude_rad;
    out->longitude_rad = i.longitude_rad;
    out->altitude_msl_m = i.altitude_msl_m;
    out->ground_range_m = i.ground_range_m;
    return AVSIM_OK;
  });
}

int avsim_vehicle_steer(avsim_world* world, int vehicle, const avsim_steering* c) {
  return guard("avsim_vehicle_steer", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    need(c, "command");
    need_version(c->version, AVSIM_STEERING_VERSION, "avsim_steering");
    avsim::FlightDirectorCommand fd;
    fd.altitude_type = to_enum<avsim::AltitudeCommandType>(c->altitude_type, 4, "altitude_type");
    fd.altitude_reference =
        to_enum<avsim::AltitudeReference>(c->altitude_reference, 4, "altitude_reference");
    fd.altitude_m = c->altitude_m;
    fd.altimeter_setting_pa = c->altimeter_setting_pa;
    fd.vertical_speed_m_s = c->vertical_speed_m_s;
    fd.heading_type = to_enum<avsim::HeadingCommandType>(c->heading_type, 6, "heading_type");
    fd.heading_rad = c->heading_rad;
    fd.course_rad = c->course_rad;
    fd.roll_rad = c->roll_rad;
    fd.roll_rate_rad_s = c->roll_rate_rad_s;
    fd.turn_rate_rad_s = c->turn_rate_rad_s;
    fd.speed_type = to_enum<avsim::SpeedType>(c->speed_type, 4, "speed_type");
    fd.speed_m_s = c->speed_m_s;
    if (std::string err = fd.validate(); !err.empty()) fail(AVSIM_E_INVALID_ARGUMENT, err);
    return command_status(v.command_flight_director(fd), v, "steer");
  });
}

int avsim_vehicle_loiter(avsim_world* world, int vehicle, const avsim_loiter* p) {
  return guard("avsim_vehicle_loiter", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    need(p, "pattern");
    need_version(p->version, AVSIM_LOITER_VERSION, "avsim_loiter");
    avsim::LoiterPattern lp;
    lp.type = to_enum<avsim::LoiterType>(p->type, 4, "loiter type");
    lp.latitude_rad = p->latitude_rad;
    lp.longitude_rad = p->longitude_rad;
    lp.radius_m = p->radius_m;
    lp.length_m = p->length_m;
    lp.bearing_rad = p->bearing_rad;
    lp.direction = to_enum<avsim::LoiterDirection>(p->direction, 4, "loiter direction");
    lp.altitude_reference =
        to_enum<avsim::AltitudeReference>(p->altitude_reference, 4, "altitude_reference");
    lp.altitude_m = p->altitude_m;
    lp.speed_type = to_enum<avsim::SpeedType>(p->speed_type, 4, "speed_type");
    lp.speed_m_s = p->speed_m_s;
    if (std::string err = lp.validate(); !err.empty()) fail(AVSIM_E_INVALID_ARGUMENT, err);
    return command_status(v.command_loiter(lp), v, "loiter");
  });
}

int avsim_vehicle_upload_mission(avsim_world* world, int vehicle, const avsim_mission* m) {
  return guard("avsim_vehicle_upload_mission", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    need(m, "mission");
    need_version(m->version, AVSIM_MISSION_VERSION, "avsim_mission");
    if (m->waypoint_size < sizeof(avsim_waypoint)) {
      fail(AVSIM_E_VERSION, "waypoint_size is " + std::to_string(m->waypoint_size) +
                                ", at least " + std::to_string(sizeof(avsim_waypoint)) +
                                " expected (sizeof(avsim_waypoint))");
    }
    if (m->waypoint_count == 0) fail(AVSIM_E_INVALID_ARGUMENT, "the mission has no waypoints");
    need(m->waypoints, "mission waypoints");
    if (m->waypoint_count > 65535) {
      fail(AVSIM_E_INVALID_ARGUMENT, "waypoint_count " + std::to_string(m->waypoint_count) +
                                         " exceeds 65535");
    }
    avsim::Mission mission;
    mission.origin_latitude_rad = m->origin_latitude_rad;
    mission.origin_longitude_rad = m->origin_longitude_rad;
    avsim::Route& route = mission.routes.emplace_back();
    route.name = m->route_name ? m->route_name : "route";
    const auto* bytes = reinterpret_cast<const unsigned char*>(m->waypoints);
    for (std::size_t i = 0; i < m->waypoint_count; ++i) {
      avsim_waypoint c;
      std::memcpy(&c, bytes + i * m->waypoint_size, sizeof c);
      const std::string where = "waypoints[" + std::to_string(i) + "].";
      avsim::Waypoint w;
      w.number = c.number;
      w.position_type =
          to_enum<avsim::PositionType>(c.position_type, 2, (where + "position_type").c_str());
      w.latitude_rad = c.latitude_rad;
      w.longitude_rad = c.longitude_rad;
      w.north_m = c.north_m;
      w.east_m = c.east_m;
      w.altitude_reference = to_enum<avsim::AltitudeReference>(
          c.altitude_reference, 4, (where + "altitude_reference").c_str());
      w.altitude_m = c.altitude_m;
      w.speed_type = to_enum<avsim::SpeedType>(c.speed_type, 4, (where + "speed_type").c_str());
      w.speed_m_s = c.speed_m_s;
      w.turn_type = to_enum<avsim::TurnType>(c.turn_type, 2, (where + "turn_type").c_str());
      w.acceptance_radius_m = c.acceptance_radius_m;
      w.next_waypoint = c.next_waypoint;
      if (!(c.loiter_time_s >= 0.0) || !(c.loiter_turns >= 0.0) || !(c.loiter_radius_m >= 0.0)) {
        fail(AVSIM_E_INVALID_ARGUMENT, where + "loiter_time_s/loiter_turns/loiter_radius_m must "
                                               "be finite and >= 0");
      }
      if (c.loiter_time_s > 0.0 || c.loiter_turns > 0.0) {
        avsim::WaypointAction a;
        a.type = avsim::WaypointActionType::Loiter;
        a.loiter.radius_m = c.loiter_radius_m;
        a.loiter_time_s = c.loiter_time_s;
        a.loiter_turns = c.loiter_turns;
        w.actions.push_back(a);
      }
      route.waypoints.push_back(std::move(w));
    }
    if (std::string err = mission.validate(); !err.empty()) fail(AVSIM_E_INVALID_ARGUMENT, err);
    int status = command_status(v.set_mission(mission), v, "upload_mission");
    if (m->start_waypoint > 0) {
      status = command_status(v.command_waypoint(m->start_waypoint), v, "start_waypoint");
    }
    return status;
  });
}

int avsim_vehicle_goto_waypoint(avsim_world* world, int vehicle, int number) {
  return guard("avsim_vehicle_goto_waypoint", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    if (v.mission().routes.empty()) fail(AVSIM_E_STATE, "no mission loaded");
    if (v.mission().waypoint(number) == nullptr) {
      fail(AVSIM_E_RANGE, "the mission has no waypoint " + std::to_string(number));
    }
    return command_status(v.command_waypoint(number), v, "goto_waypoint");
  });
}

int avsim_vehicle_land(avsim_world* world, int vehicle, const char* runway) {
  return guard("avsim_vehicle_land", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    need(runway, "runway");
    const avsim::Runway* r = sv.setup().terrain ? sv.setup().terrain->find_runway(runway) : nullptr;
    if (r == nullptr) {
      fail(AVSIM_E_RANGE, std::string("'") + runway + "' is not a runway of the vehicle's terrain");
    }
    return command_status(sv.vehicle().command_landing(*r), sv.vehicle(), "land");
  });
}

int avsim_vehicle_wave_off(avsim_world* world, int vehicle) {
  return guard("avsim_vehicle_wave_off", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    return command_status(v.command_wave_off(), v, "wave_off");
  });
}

int avsim_vehicle_get_landing_status(avsim_landing_status* out, const avsim_world* world,
                                     int vehicle) {
  return guard("avsim_vehicle_get_landing_status", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need_version(out->version, AVSIM_LANDING_STATUS_VERSION, "avsim_landing_status");
    const avsim::RecoveryStatus& s = vehicle_at(world, vehicle).vehicle().recovery_status();
    avsim_landing_status o = AVSIM_LANDING_STATUS_INIT;
    o.phase = static_cast<int>(s.phase);
    o.go_arounds = s.go_arounds;
    o.last_go_around = static_cast<int>(s.last_go_around);
    o.touched_down = s.touched_down ? 1 : 0;
    o.stopped = s.stopped ? 1 : 0;
    o.along_m = s.along_m;
    o.cross_m = s.cross_m;
    o.height_m = s.height_m;
    o.aim_point_m = s.aim_point_m;
    o.touchdown_along_m = s.touchdown_along_m;
    o.touchdown_cross_m = s.touchdown_cross_m;
    o.touchdown_sink_m_s = s.touchdown_sink_m_s;
    o.stop_along_m = s.stop_along_m;
    o.stop_cross_m = s.stop_cross_m;
    *out = o;
    return AVSIM_OK;
  });
}

int avsim_vehicle_set_engine(avsim_world* world, int vehicle, int engine, int running) {
  return guard("avsim_vehicle_set_engine", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    const int n = sv.vehicle().model().definition().engine_count();
    if (engine < -1 || engine >= n) {
      fail(AVSIM_E_RANGE, "engine " + std::to_string(engine) + " does not exist (the aircraft has " +
                              std::to_string(n) + "; -1: all)");
    }
    if (running != 0 && sv.systems().engine_failed) {
      fail(AVSIM_E_REFUSED, "the engine was stopped by a failure");
    }
    sv.vehicle().model().set_engine_running(engine, running != 0);
    return AVSIM_OK;
  });
}

int avsim_vehicle_set_brakes(avsim_world* world, int vehicle, double brake_norm) {
  return guard("avsim_vehicle_set_brakes", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    if (!std::isfinite(brake_norm)) fail(AVSIM_E_INVALID_ARGUMENT, "brake_norm is not finite");
    sv.vehicle().set_brakes(brake_norm);
    return AVSIM_OK;
  });
}

int avsim_vehicle_launch(avsim_world* world, int vehicle, const char* runway, int next_waypoint) {
  return guard("avsim_vehicle_launch", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    const avsim::Runway* rw = nullptr;
    if (runway != nullptr) {
      rw = sv.setup().terrain ? sv.setup().terrain->find_runway(runway) : nullptr;
      if (rw == nullptr) fail(AVSIM_E_RANGE, std::string("the terrain has no runway '") + runway + "'");
    }
    return command_status(sv.vehicle().command_launch(rw, next_waypoint), sv.vehicle(), "launch");
  });
}

int avsim_vehicle_abort_launch(avsim_world* world, int vehicle) {
  return guard("avsim_vehicle_abort_launch", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::Vehicle& v = vehicle_at(world, vehicle).vehicle();
    return command_status(v.abort_launch(), v, "abort_launch");
  });
}

int avsim_vehicle_launch_phase(int* out, double* liftoff_distance_m, const avsim_world* world,
                               int vehicle) {
  return guard("avsim_vehicle_launch_phase", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    const avsim::LaunchStatus& ls = vehicle_at(world, vehicle).vehicle().launch_status();
    *out = static_cast<int>(ls.phase);
    if (liftoff_distance_m != nullptr) *liftoff_distance_m = ls.liftoff_distance_m;
    return AVSIM_OK;
  });
}

int avsim_vehicle_inject_failure(avsim_world* world, int vehicle, const avsim_failure* f) {
  return guard("avsim_vehicle_inject_failure", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    need(f, "failure");
    need_version(f->version, AVSIM_FAILURE_VERSION, "avsim_failure");
    avsim::ScheduledFailure s;
    s.kind = to_enum<avsim::FailureKind>(f->kind, 8, "failure kind");
    s.engine = f->engine;
    if (f->engine < -1) {
      fail(AVSIM_E_INVALID_ARGUMENT, "engine is " + std::to_string(f->engine) +
                                         ", valid -1 (all) or an engine index");
    }
    if (s.kind == avsim::FailureKind::SubsystemFault) {
      s.subsystem = to_enum<avsim::Subsystem>(f->subsystem,
                                              static_cast<int>(avsim::kSubsystemCount), "subsystem");
      s.state = to_enum<avsim::HealthState>(f->health_state, 5, "health_state");
    }
    if (f->text) s.text = f->text;
    sv.inject(s);
    return AVSIM_OK;
  });
}

int avsim_vehicle_recover(avsim_world* world, int vehicle, int kind) {
  return guard("avsim_vehicle_recover", AVSIM_E_INVALID_ARGUMENT, [&] {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    const auto k = to_enum<avsim::FailureKind>(kind, 8, "failure kind");
    if (!avsim::is_recoverable(k)) {
      fail(AVSIM_E_REFUSED, std::string("failures of kind ") + avsim::to_string(k) +
                                " cannot recover");
    }
    sv.recover(k);
    return AVSIM_OK;
  });
}

int avsim_property_find(avsim_property* out, const avsim_world* world, int vehicle,
                        const char* name) {
  return guard("avsim_property_find", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    *out = -1;
    const fdm::Model& m = vehicle_at(world, vehicle).vehicle().model();
    need(name, "name");
    const fdm::PropertyIndex i = m.find_property(name);
    if (i == fdm::kNoProperty) {
      fail(AVSIM_E_RANGE, std::string("vehicle ") + std::to_string(vehicle) +
                              " has no property '" + name + "'");
    }
    *out = i;
    return AVSIM_OK;
  });
}

namespace {
inline bool property_ok(const fdm::Model& m, avsim_property p) {
  return p >= 0 && static_cast<std::size_t>(p) < m.catalog().size();
}
int bad_property(const char* fn, avsim_property p, const fdm::Model& m) {
  return set_error(AVSIM_E_RANGE, std::string(fn) + ": property handle " + std::to_string(p) +
                                      " out of range (the vehicle has " +
                                      std::to_string(m.catalog().size()) + ")");
}
}  // namespace

int avsim_property_get(double* out, const avsim_world* world, int vehicle,
                       avsim_property property) {
  // Hot path: no exception machinery needed beyond vehicle_at's checks.
  if (out == nullptr) return set_error(AVSIM_E_NULL, "avsim_property_get: out is NULL");
  if (world == nullptr) return set_error(AVSIM_E_NULL, "avsim_property_get: world is NULL");
  if (vehicle < 0 || static_cast<std::size_t>(vehicle) >= world->world.size()) {
    return guard("avsim_property_get", AVSIM_E_RANGE, [&] {
      vehicle_at(world, vehicle);
      return AVSIM_OK;
    });
  }
  const fdm::Model& m = world->world.vehicle(static_cast<std::size_t>(vehicle)).vehicle().model();
  if (!property_ok(m, property)) return bad_property("avsim_property_get", property, m);
  *out = m.property(property);  // an array read: cannot throw
  return AVSIM_OK;
}

int avsim_property_set(avsim_world* world, int vehicle, avsim_property property, double value) {
  return guard("avsim_property_set", AVSIM_E_INVALID_ARGUMENT, [&] {
    fdm::Model& m = vehicle_at(world, vehicle).vehicle().model();
    if (!property_ok(m, property)) return bad_property("avsim_property_set", property, m);
    need_finite(value, "value");
    m.set_property(property, value);
    return AVSIM_OK;
  });
}

int avsim_property_get_many(double* out, const avsim_world* world, int vehicle,
                            const avsim_property* properties, size_t count) {
  return guard("avsim_property_get_many", AVSIM_E_INVALID_ARGUMENT, [&] {
    const fdm::Model& m = vehicle_at(world, vehicle).vehicle().model();
    if (count == 0) return AVSIM_OK;
    need(out, "out");
    need(properties, "properties");
    for (size_t i = 0; i < count; ++i) {
      if (!property_ok(m, properties[i])) {
        fail(AVSIM_E_RANGE, "properties[" + std::to_string(i) + "] = " +
                                std::to_string(properties[i]) + " out of range");
      }
    }
    for (size_t i = 0; i < count; ++i) out[i] = m.property(properties[i]);
    return AVSIM_OK;
  });
}

int avsim_property_set_many(avsim_world* world, int vehicle, const avsim_property* properties,
                            const double* values, size_t count) {
  return guard("avsim_property_set_many", AVSIM_E_INVALID_ARGUMENT, [&] {
    fdm::Model& m = vehicle_at(world, vehicle).vehicle().model();
    if (count == 0) return AVSIM_OK;
    need(properties, "properties");
    need(values, "values");
    for (size_t i = 0; i < count; ++i) {
      if (!property_ok(m, properties[i])) {
        fail(AVSIM_E_RANGE, "properties[" + std::to_string(i) + "] = " +
                                std::to_string(properties[i]) + " out of range");
      }
      if (!std::isfinite(values[i])) {
        fail(AVSIM_E_INVALID_ARGUMENT, "values[" + std::to_string(i) + "] is not finite");
      }
    }
    for (size_t i = 0; i < count; ++i) m.set_property(properties[i], values[i]);
    return AVSIM_OK;
  });
}

int avsim_vsm_start(avsim_world* world, int vehicle, const avsim_vsm_options* options) {
  return guard("avsim_vsm_start", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    avsim_vsm_options o = AVSIM_VSM_OPTIONS_INIT;
    if (options) {
      need_version(options->version, AVSIM_VSM_OPTIONS_VERSION, "avsim_vsm_options");
      o = *options;
    }
#ifdef AVSIM_C_HAVE_VSM
    if (world->vsm_of(&sv) != nullptr) {
      fail(AVSIM_E_STATE, "a VSM is already running for vehicle " + std::to_string(vehicle) +
                              " ('" + sv.id() + "'); avsim_vsm_stop it first");
    }
    if (o.vehicle_id == 0 || o.vehicle_id == vsm::kBroadcastId) {
      fail(AVSIM_E_INVALID_ARGUMENT, "vehicle_id " + std::to_string(o.vehicle_id) +
                                         " is not a valid STANAG 4586 vehicle ID (not 0 or "
                                         "0xFFFFFFFF)");
    }
    for (const VsmRun& r : world->vsms) {
      if (r.adapter->vehicle_id() == o.vehicle_id) {
        fail(AVSIM_E_INVALID_ARGUMENT, "vehicle_id " + std::to_string(o.vehicle_id) +
                                           " is already served by another VSM of this world");
      }
    }
    VsmRun run;
    run.vehicle = &sv;
    vsm::UdpOptions uo;
    uo.bind_address = o.bind_address ? o.bind_address : "0.0.0.0";
    uo.port = o.bind_port;
    uo.reuse_address = false;  // a port already in use is an error, not a shared socket
    try {
      run.udp = std::make_unique<vsm::UdpTransport>(uo);
    } catch (const vsm::Error& e) {
      fail(AVSIM_E_REFUSED, std::string("cannot open the VSM socket on ") + uo.bind_address +
                                ":" + std::to_string(uo.port) + ": " + e.what());
    }
    // Simulation time 0 of this vehicle is now minus its present time (waypoint times).
    run.adapter = std::make_unique<avsim_vsm::SimulatedVehicleAdapter>(
        sv, o.vehicle_id, unix_now_s() - sv.vehicle().time_s());
    run.adapter->attach_world(&world->world);  // follow-the-lead and store alerts (#1100)
    try {
      vsm::VsmConfig vc;
      run.core = std::make_unique<vsm::Vsm>(vc, *run.udp);
      run.core->add_vehicle(*run.adapter, vsm::VehicleConfig{});
    } catch (const vsm::Error& e) {
      fail(AVSIM_E_INVALID_ARGUMENT, e.what());
    }
    world->vsms.push_back(std::move(run));
    return AVSIM_OK;
#else
    (void)sv;
    fail(AVSIM_E_NOT_AVAILABLE, "the STANAG 4586 VSM is not available in this build (libavsim_c "
                                "was built without the apps/common glue: AVSIM_BUILD_APPS=OFF)");
#endif
  });
}

int avsim_vsm_stop(avsim_world* world, int vehicle) {
  return guard("avsim_vsm_stop", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
#ifdef AVSIM_C_HAVE_VSM
    const auto n = std::erase_if(world->vsms, [v](const VsmRun& r) { return r.vehicle == v; });
    if (n > 0) return AVSIM_OK;
#endif
    (void)v;
    fail(AVSIM_E_STATE, "no VSM is running for vehicle " + std::to_string(vehicle));
  });
}

int avsim_vsm_port(uint16_t* out, const avsim_world* world, int vehicle) {
  return guard("avsim_vsm_port", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(out, "out");
    *out = 0;
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
#ifdef AVSIM_C_HAVE_VSM
    if (const VsmRun* r = const_cast<avsim_world*>(world)->vsm_of(v)) {
      *out = r->udp->local_endpoint().port;
      return AVSIM_OK;
    }
#endif
    (void)v;
    fail(AVSIM_E_STATE, "no VSM is running for vehicle " + std::to_string(vehicle));
  });
}

int avsim_vsm_service(avsim_world* world) {
  return guard("avsim_vsm_service", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(world, "world");
    world->service_vsms();
    return AVSIM_OK;
  });
}

int avsim_dis_start(avsim_world* world, const char* options_json) {
  return guard("avsim_dis_start", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(world, "world");
#ifdef AVSIM_C_HAVE_VSM
    if (world->dis) fail(AVSIM_E_STATE, "DIS is already started for this world; avsim_dis_stop it first");
    avsim_vsm::DisOptions o;
    try {
      if (options_json != nullptr) o = avsim_vsm::parse_dis_options(options_json, "options_json");
    } catch (const std::exception& e) {
      fail(AVSIM_E_INVALID_ARGUMENT, e.what());
    }
    try {
      world->dis = std::make_unique<avsim_vsm::DisLink>(o, world->world);
    } catch (const dis::SocketError& e) {
      fail(AVSIM_E_REFUSED, e.what());
    } catch (const std::exception& e) {
      fail(AVSIM_E_INVALID_ARGUMENT, e.what());
    }
    return AVSIM_OK;
#else
    (void)options_json;
    fail(AVSIM_E_NOT_AVAILABLE, "DIS is not available in this build");
#endif
  });
}

int avsim_dis_stop(avsim_world* world) {
  return guard("avsim_dis_stop", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(world, "world");
#ifdef AVSIM_C_HAVE_VSM
    if (world->dis) {
      world->dis.reset();
      return AVSIM_OK;
    }
#endif
    fail(AVSIM_E_STATE, "DIS is not started for this world");
  });
}

int avsim_dis_counts(uint64_t* out_sent, uint64_t* out_accepted, int* out_remote, avsim_world* world) {
  return guard("avsim_dis_counts", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(world, "world");
#ifdef AVSIM_C_HAVE_VSM
    if (world->dis) {
      if (out_sent) *out_sent = world->dis->publisher().sent();
      const dis::Listener* l = world->dis->listener();
      if (out_accepted) *out_accepted = l ? l->counts().accepted : 0;
      if (out_remote) *out_remote = static_cast<int>(world->dis->remote_players().size());
      return AVSIM_OK;
    }
#endif
    (void)out_sent, (void)out_accepted, (void)out_remote;
    fail(AVSIM_E_STATE, "DIS is not started for this world");
  });
}

}  // extern "C"

int avsim_flightgear_start(avsim_world* world, int vehicle, const char* address, double rate_hz) {
  return guard("avsim_flightgear_start", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(address, "address");
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
    for (const auto& f : world->flightgear) {
      if (f.first == v) fail(AVSIM_E_STATE, "a FlightGear output already runs for vehicle " + std::to_string(vehicle));
    }
    avsim::FlightGearOptions o = avsim::parse_flightgear_address(address);
    if (rate_hz != 0.0) o.rate_hz = rate_hz;
    auto out = std::make_unique<avsim::FlightGearOutput>(*v, o);
    out->send_now();
    world->flightgear.emplace_back(v, std::move(out));
    return AVSIM_OK;
  });
}

// ------------------------------------------------------------------ players and payloads

int avsim_world_add_player(int* out_index, avsim_world* world, const avsim_player_options* o) {
  return guard("avsim_world_add_player", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(world, "world");
    need(o, "player");
    need_version(o->version, AVSIM_PLAYER_OPTIONS_VERSION, "avsim_player_options");
    need(o->id, "player->id");
    if (o->route_count < 1) fail(AVSIM_E_INVALID_ARGUMENT, "player->route_count must be >= 1");
    need(o->route_latitude_rad, "player->route_latitude_rad");
    need(o->route_longitude_rad, "player->route_longitude_rad");
    if (o->side < AVSIM_SIDE_FRIEND || o->side > AVSIM_SIDE_UNKNOWN) {
      fail(AVSIM_E_INVALID_ARGUMENT, "player->side " + std::to_string(o->side) + " is not an AVSIM_SIDE_*");
    }
    if (o->kind < AVSIM_PLAYER_GROUND_VEHICLE || o->kind > AVSIM_PLAYER_AIRCRAFT) {
      fail(AVSIM_E_INVALID_ARGUMENT, "player->kind " + std::to_string(o->kind) + " is not an AVSIM_PLAYER_*");
    }
    avsim::PlayerSetup p;
    p.id = o->id;
    p.identity = o->identity != nullptr ? o->identity : "";
    p.side = static_cast<avsim::Side>(o->side);
    p.kind = static_cast<avsim::PlayerKind>(o->kind);
    for (int i = 0; i < o->route_count; ++i) {
      p.route.push_back({o->route_latitude_rad[i], o->route_longitude_rad[i],
                         o->route_altitude_m != nullptr ? o->route_altitude_m[i] : 0.0});
    }
    p.speed_m_s = o->speed_m_s;
    p.start_s = o->start_s;
    p.loop = o->loop != 0;
    p.height_agl_m = o->height_agl_m;
    const std::size_t i = world->world.add_player(p);
    if (out_index != nullptr) *out_index = static_cast<int>(i);
    return AVSIM_OK;
  });
}

int avsim_flightgear_stop(avsim_world* world, int vehicle) {
  return guard("avsim_flightgear_stop", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
    if (std::erase_if(world->flightgear, [v](const auto& f) { return f.first == v; }) > 0) return AVSIM_OK;
    fail(AVSIM_E_STATE, "no FlightGear output runs for vehicle " + std::to_string(vehicle));
  });
}

int avsim_flightgear_packets(uint64_t* out, const avsim_world* world, int vehicle) {
  return guard("avsim_flightgear_packets", AVSIM_E_INVALID_ARGUMENT, [&]() -> int {
    need(out, "out");
    *out = 0;
    const avsim::SimulatedVehicle* v = &vehicle_at(world, vehicle);
    for (const auto& f : world->flightgear) {
      if (f.first == v) {
        *out = f.second->packets_sent();
        return AVSIM_OK;
      }
    }
    fail(AVSIM_E_STATE, "no FlightGear output runs for vehicle " + std::to_string(vehicle));
  });
}

int avsim_world_player_count(int* out, const avsim_world* world) {
  return guard("avsim_world_player_count", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need(world, "world");
    *out = static_cast<int>(world->world.players().size());
    return AVSIM_OK;
  });
}

int avsim_world_get_player_state(avsim_player_state* out, const avsim_world* world, int player) {
  return guard("avsim_world_get_player_state", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need_version(out->version, AVSIM_PLAYER_STATE_VERSION, "avsim_player_state");
    need(world, "world");
    const avsim::PlayerSet& ps = world->world.players();
    if (player < 0 || static_cast<std::size_t>(player) >= ps.size()) {
      fail(AVSIM_E_RANGE, "player index " + std::to_string(player) + " out of range (the world has " +
                              std::to_string(ps.size()) + " players)");
    }
    const avsim::Player& p = ps.at(static_cast<std::size_t>(player));
    const avsim::PlayerState& s = p.state();
    out->latitude_rad = s.latitude_rad;
    out->longitude_rad = s.longitude_rad;
    out->altitude_m = s.altitude_m;
    out->heading_rad = s.heading_rad;
    out->speed_m_s = s.speed_m_s;
    out->side = static_cast<int>(p.setup().side);
    out->kind = static_cast<int>(p.setup().kind);
    out->finished = s.finished ? 1 : 0;
    return AVSIM_OK;
  });
}

int avsim_payload_command_init(avsim_payload_command* out) {
  if (out == nullptr) return set_error(AVSIM_E_NULL, "avsim_payload_command_init: out is NULL");
  const double nan = std::nan("");
  *out = avsim_payload_command{AVSIM_PAYLOAD_COMMAND_VERSION, 1, -1, -1, nan, nan, 0.0, 0.0,
                               nan, nan, nan, nullptr, nan, nan, -1};
  return AVSIM_OK;
}

int avsim_vehicle_command_payload(int* out_result, avsim_world* world, int vehicle,
                                  const avsim_payload_command* c) {
  return guard("avsim_vehicle_command_payload", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(c, "command");
    need_version(c->version, AVSIM_PAYLOAD_COMMAND_VERSION, "avsim_payload_command");
    avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    if (c->mode < -1 || c->mode > AVSIM_GIMBAL_CALIBRATING) {
      fail(AVSIM_E_INVALID_ARGUMENT, "command->mode " + std::to_string(c->mode) + " is not an AVSIM_GIMBAL_* (or -1)");
    }
    if (c->pointing < -1 || c->pointing > AVSIM_POINTING_TRACK) {
      fail(AVSIM_E_INVALID_ARGUMENT, "command->pointing " + std::to_string(c->pointing) + " is not an AVSIM_POINTING_* (or -1)");
    }
    avsim::PayloadCommand p;
    p.station = c->station;
    if (c->mode >= 0) p.mode = static_cast<avsim::GimbalMode>(c->mode);
    if (c->pointing >= 0) p.pointing = static_cast<avsim::PointingMode>(c->pointing);
    p.azimuth_rad = c->azimuth_rad;
    p.elevation_rad = c->elevation_rad;
    p.azimuth_rate_rad_s = c->azimuth_rate_rad_s;
    p.elevation_rate_rad_s = c->elevation_rate_rad_s;
    p.latitude_rad = c->latitude_rad;
    p.longitude_rad = c->longitude_rad;
    p.altitude_m = c->altitude_m;
    if (c->target_id != nullptr) p.target_id = c->target_id;
    p.eo_hfov_rad = c->eo_hfov_rad;
    p.ir_hfov_rad = c->ir_hfov_rad;
    if (c->laser >= 0) p.laser_firing = c->laser != 0;
    const avsim::PayloadCommandResult r = sv.command_payload(p);
    if (out_result != nullptr) *out_result = static_cast<int>(r);
    if (r == avsim::PayloadCommandResult::Accepted) return AVSIM_OK;
    const avsim::Gimbal* g = sv.payloads().find(p.station);
    const std::string why = (g != nullptr && r != avsim::PayloadCommandResult::NotAvailable)
                                ? g->status().last_refusal_text
                                : sv.payloads().last_refusal_text();
    fail(AVSIM_E_REFUSED, std::string(avsim::to_string(r)) + ": " + why);
  });
}

int avsim_vehicle_get_payload_state(avsim_payload_state* out, const avsim_world* world, int vehicle,
                                    int station) {
  return guard("avsim_vehicle_get_payload_state", AVSIM_E_INVALID_ARGUMENT, [&] {
    need(out, "out");
    need_version(out->version, AVSIM_PAYLOAD_STATE_VERSION, "avsim_payload_state");
    const avsim::SimulatedVehicle& sv = vehicle_at(world, vehicle);
    const avsim::Gimbal* g = sv.payloads().find(station);
    if (g == nullptr) {
      fail(AVSIM_E_RANGE, "vehicle " + std::to_string(vehicle) + " has no payload at station " +
                              std::to_string(station));
    }
    const avsim::GimbalStatus& s = g->status();
    out->mode = static_cast<int>(s.mode);
    out->pointing = static_cast<int>(s.pointing);
    out->azimuth_rad = s.azimuth_rad;
    out->elevation_rad = s.elevation_rad;
    out->hfov_rad = s.hfov_rad;
    out->vfov_rad = s.vfov_rad;
    out->image_valid = s.image_valid ? 1 : 0;
    out->image_latitude_rad = s.image_latitude_rad;
    out->image_longitude_rad = s.image_longitude_rad;
    out->image_altitude_m = s.image_altitude_m;
    out->slant_range_m = s.slant_range_m;
    out->laser_range_m = s.laser_range_m;
    out->pointing_error_rad = s.pointing_error_rad;
    out->outside_field_of_regard = s.outside_field_of_regard ? 1 : 0;
    out->obstructed = s.obstructed ? 1 : 0;
    out->accepted_commands = s.accepted_commands;
    out->refused_commands = s.refused_commands;
    return AVSIM_OK;
  });
}
