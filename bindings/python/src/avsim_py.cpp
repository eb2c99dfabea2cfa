// avsim.sim: bindings of libavsim (scenarios, the World and its vehicles): build worlds from
// scenario files or vehicle setups, step and run them with the GIL released, record trajectories
// as numpy arrays, command modes, steering, loiters and missions, inject failures now or at a
// scheduled time, and command engines, lights and flight termination.
//
// World is bound through a small wrapper (PyWorld) that adds a timeline of failures scheduled
// from Python on vehicles already flying (libavsim schedules failures only in a VehicleSetup);
// they are applied between steps, at the first step where the vehicle's clock has reached them.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "avsim/scenario.hpp"
#include "avsim/vehicle.hpp"
#include "avsim/vehicle_config.hpp"
#include "avsim/world.hpp"
#include "sim_py.hpp"

namespace py = pybind11;

namespace {

/// Raised (as avsim.sim.CommandError) when a vehicle refuses a command.
struct CommandRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Columns of a trajectory row (TRAJECTORY_COLUMNS in Python). The first ten are those of the
// first version; new ones are appended.
constexpr int kTrajectoryColumns = 16;
const char* const kColumnNames[kTrajectoryColumns] = {
    "time_s",          "latitude_rad",    "longitude_rad",     "altitude_msl_m",
    "phi_rad",         "theta_rad",       "psi_rad",           "true_airspeed_m_s",
    "ground_speed_m_s", "mode",           "altitude_agl_m",    "climb_rate_m_s",
    "to_waypoint",     "engine_running",  "engine_power_w",    "energy_fraction"};

void fill_row(double* row, const avsim::SimulatedVehicle& sv) {
  const avsim::Vehicle& v = sv.vehicle();
  const fdm::ModelState& s = v.truth();
  row[0] = s.time_s;
  row[1] = s.latitude_geod_rad;
  row[2] = s.longitude_rad;
  row[3] = s.altitude_msl_m;
  row[4] = s.phi_rad;
  row[5] = s.theta_rad;
  row[6] = s.psi_rad;
  row[7] = s.true_airspeed_m_s;
  row[8] = s.ground_speed_m_s;
  row[9] = static_cast<double>(static_cast<int>(v.mode()));
  row[10] = s.altitude_agl_m;
  row[11] = -s.velocity_ned_m_s.z();
  row[12] = static_cast<double>(v.navigation_status().to_waypoint);
  row[13] = sv.systems().engine_running ? 1.0 : 0.0;
  row[14] = sv.systems().engine_power_w;
  row[15] = sv.systems().energy_fraction;
}

py::array_t<double> state_row(const avsim::SimulatedVehicle& v) {
  py::array_t<double> out(kTrajectoryColumns);
  fill_row(out.mutable_data(), v);
  return out;
}

/// A failure scheduled from Python: begins (inject) or ends (recover) at time_s of the vehicle.
struct Pending {
  const avsim::SimulatedVehicle* vehicle;
  double time_s;
  bool begins;
  avsim::ScheduledFailure failure;
};

/// avsim::World plus the failures scheduled from Python.
struct PyWorld {
  avsim::World world;
  std::vector<Pending> pending;  // sorted by time_s

  explicit PyWorld(avsim::World w) : world(std::move(w)) {}

  avsim::SimulatedVehicle& at(std::size_t i, const char* fn) {
    if (i >= world.size()) {
      throw py::index_error(std::string("World.") + fn + ": index " + std::to_string(i) +
                            " out of range (" + std::to_string(world.size()) + " vehicles)");
    }
    return world.vehicle(i);
  }
  avsim::SimulatedVehicle& by_id(std::string_view id, const char* fn) {
    avsim::SimulatedVehicle* v = world.find(id);
    if (!v) throw py::key_error(std::string("World.") + fn + ": no vehicle '" + std::string(id) + "'");
    return *v;
  }
  avsim::SimulatedVehicle& resolve(const py::object& vehicle, const char* fn) {
    if (py::isinstance<py::str>(vehicle)) return by_id(vehicle.cast<std::string>(), fn);
    return at(vehicle.cast<std::size_t>(), fn);
  }

  /// Applies the pending events due. Never throws (every failure was validated when scheduled).
  void apply_due() {
    while (!pending.empty()) {
      auto it = std::find_if(pending.begin(), pending.end(), [](const Pending& p) {
        return p.vehicle->vehicle().time_s() + 1e-9 >= p.time_s;
      });
      if (it == pending.end()) return;
      auto* v = const_cast<avsim::SimulatedVehicle*>(it->vehicle);
      const Pending p = *it;
      pending.erase(it);
      try {
        if (p.begins) {
          v->inject(p.failure);
        } else {
          v->recover(p.failure.kind);
        }
      } catch (...) {  // validated at scheduling; nothing sensible to do in a step loop
      }
    }
  }
  void step() {
    world.step();
    if (!pending.empty()) apply_due();
  }
  void run_until(double end_s) {
    if (pending.empty()) {
      world.run_batch(end_s);
      return;
    }
    while (world.time_s() < end_s - 1e-9) step();
  }
  void drop_pending_of(const avsim::SimulatedVehicle* v) {
    std::erase_if(pending, [v](const Pending& p) { return p.vehicle == v; });
  }
};

// Runs the world to end_s, sampling every vehicle every `every_s` of simulated time. Returns a
// list (one per vehicle) of (n, kTrajectoryColumns) arrays.
std::vector<py::array_t<double>> record(PyWorld& pw, double end_s, double every_s) {
  if (!std::isfinite(end_s)) throw std::invalid_argument("World.record: end_s must be finite");
  if (!(every_s > 0.0) || !std::isfinite(every_s)) {
    throw std::invalid_argument("World.record: every_s must be > 0, got " +
                                std::to_string(every_s));
  }
  avsim::World& world = pw.world;
  const std::size_t nv = world.size();
  std::vector<std::vector<double>> rows(nv);
  {
    py::gil_scoped_release release;
    const double step = world.options().step_s;
    double next_sample = world.time_s();
    auto sample = [&] {
      for (std::size_t i = 0; i < nv; ++i) {
        auto& r = rows[i];
        // A vehicle on the ground is no longer stepped: its time stands still, and its
        // trajectory ends at that last real time instead of repeating the row.
        if (!r.empty() && !(world.vehicle(i).vehicle().truth().time_s >
                            r[r.size() - kTrajectoryColumns])) {
          continue;
        }
        r.resize(r.size() + kTrajectoryColumns);
        fill_row(r.data() + r.size() - kTrajectoryColumns, world.vehicle(i));
      }
    };
    sample();
    next_sample += every_s;
    // The clock only moves in whole steps: the run ends at the first tick at or after end_s
    // (with World::run_batch's 1e-9 s tolerance), i.e. where run_until(end_s) ends, so a
    // remainder shorter than a step is covered by one more full step instead of being dropped.
    while (world.time_s() < end_s - 1e-9) {
      pw.step();
      if (world.time_s() + 0.5 * step >= next_sample) {
        sample();
        next_sample += every_s;
      }
    }
  }
  std::vector<py::array_t<double>> out;
  for (auto& r : rows) {
    const auto n = static_cast<py::ssize_t>(r.size() / kTrajectoryColumns);
    py::array_t<double> a({n, static_cast<py::ssize_t>(kTrajectoryColumns)});
    std::copy(r.begin(), r.end(), a.mutable_data());
    out.push_back(std::move(a));
  }
  return out;
}

/// Turns a refused command into sim.CommandError naming the command and why.
avsim::CommandResult checked(avsim::CommandResult r, const avsim::Vehicle& v, const char* what) {
  using avsim::CommandResult;
  if (r == CommandResult::Accepted || r == CommandResult::LimitedByEnvelope) return r;
  std::string msg = std::string(what) + ": " + avsim::to_string(r);
  if (r == CommandResult::Invalid && !v.last_command_error().empty()) {
    msg += ": " + v.last_command_error();
  }
  throw CommandRefused(msg);
}

}  // namespace

void init_avsim(py::module_& m) {
  py::register_exception<avsim::Error>(m, "Error", PyExc_RuntimeError)
      .doc() = "Error raised by the vehicle/world layer (bad scenario, setup or options).";
  py::register_exception<CommandRefused>(m, "CommandError", PyExc_ValueError).doc() =
      "A vehicle refused a command (Invalid, Unsupported, UnknownWaypoint or NoMission); the "
      "message names the command, the result and, for Invalid, the offending value.";
  py::list cols;
  for (const char* c : kColumnNames) cols.append(c);
  m.attr("TRAJECTORY_COLUMNS") = cols;

  init_payload_types(m);  // before the types that hold payload commands
  init_sim_types(m);

  using NS = avsim::NavigationSolution;
  py::class_<NS>(m, "NavigationSolution", "What the vehicle's navigation system believes (SI).")
      .def_readonly("time_s", &NS::time_s, "Time [s].")
      .def_readonly("latitude_rad", &NS::latitude_rad, "Geodetic latitude [rad].")
      .def_readonly("longitude_rad", &NS::longitude_rad, "Longitude [rad].")
      .def_readonly("altitude_msl_m", &NS::altitude_msl_m, "Altitude MSL [m].")
      .def_readonly("altitude_agl_m", &NS::altitude_agl_m, "Altitude above terrain [m].")
      .def_readonly("velocity_ned_m_s", &NS::velocity_ned_m_s, "NED velocity [m/s].")
      .def_readonly("phi_rad", &NS::phi_rad, "Roll [rad].")
      .def_readonly("theta_rad", &NS::theta_rad, "Pitch [rad].")
      .def_readonly("psi_rad", &NS::psi_rad, "True heading [rad].")
      .def_readonly("true_airspeed_m_s", &NS::true_airspeed_m_s, "TAS [m/s].")
      .def_readonly("indicated_airspeed_m_s", &NS::indicated_airspeed_m_s, "IAS [m/s].")
      .def_readonly("wind_ned_m_s", &NS::wind_ned_m_s, "Wind estimate NED [m/s].");

  py::class_<avsim::VehicleConfig>(m, "VehicleConfig",
                                   "A vehicle's autopilot/envelope configuration (load_vehicle_config).")
      .def(py::init<>(), "The defaults.")
      .def_readwrite("name", &avsim::VehicleConfig::name, "Name.")
      .def_readwrite("payloads", &avsim::VehicleConfig::payloads,
                     "List of GimbalConfig: the EO/IR payloads (a copy: assign a list).")
      .def_readwrite("autopilot_rate_hz", &avsim::VehicleConfig::autopilot_rate_hz,
                     "Autopilot rate [Hz].")
      .def_readwrite("acceptance_radius_m", &avsim::VehicleConfig::acceptance_radius_m,
                     "Waypoint acceptance radius [m]; 0 derived.")
      .def_readwrite("default_loiter_radius_m", &avsim::VehicleConfig::default_loiter_radius_m,
                     "Default loiter radius [m]; 0 derived.")
      .def("validate", &avsim::VehicleConfig::validate, "Empty string when valid, else why not.");
  m.def("load_vehicle_config", &avsim::load_vehicle_config, py::arg("file"),
        "Read a vehicle data file (JSON, data/vehicles/*.json).");

  using V = avsim::Vehicle;
  py::class_<V>(m, "Vehicle", R"pbdoc(The aircraft with its autopilot and navigation (owned by a
World). Commands return CommandResult.Accepted or LimitedByEnvelope and raise CommandError when
refused.)pbdoc")
      .def_property_readonly("time_s", &V::time_s, "Time [s].")
      .def_property_readonly(
          "truth", [](const V& v) { return v.truth(); }, "Copy of the true fdm.ModelState.")
      .def_property_readonly(
          "navigation", [](const V& v) { return v.navigation(); },
          "Copy of the NavigationSolution.")
      .def_property_readonly(
          "model", py::overload_cast<>(&V::model), py::return_value_policy::reference_internal,
          "The fdm.Model flown (a reference owned by the vehicle).")
      .def_property_readonly("mode", &V::mode, "Current FlightMode.")
      .def(
          "command_mode",
          [](V& v, avsim::FlightMode mode) {
            avsim::CommandResult r = v.command_mode(mode);
            // A mission loaded but never started has no route to resume: start its first
            // waypoint, as avsim-vsm does for #42 Waypoint after an upload.
            if (mode == avsim::FlightMode::Waypoint && r == avsim::CommandResult::NoMission &&
                !v.mission().routes.empty() && !v.mission().routes.front().waypoints.empty()) {
              r = v.command_waypoint(v.mission().routes.front().waypoints.front().number);
            }
            return checked(r, v, "command_mode");
          },
          py::arg("mode"),
          "Switch mode: FlightDirector holds the present state, Loiter circles here, Waypoint "
          "resumes the route, or starts the first waypoint of a mission not flown yet "
          "(CommandError NoMission without a mission).")
      .def(
          "command_flight_director",
          [](V& v, const avsim::FlightDirectorCommand& command) {
            return checked(v.command_flight_director(command), v, "command_flight_director");
          },
          py::arg("command"), "Steer with a FlightDirectorCommand (switches to FlightDirector).")
      .def_property_readonly(
          "flight_director_command", [](const V& v) { return v.flight_director_command(); },
          "Copy of the FlightDirectorCommand in force.")
      .def(
          "set_mission",
          [](V& v, const avsim::Mission& mission) { return checked(v.set_mission(mission), v, "set_mission"); },
          py::arg("mission"), "Load (upload) a Mission, replacing any other; the mode is unchanged.")
      .def_property_readonly(
          "mission", [](const V& v) { return v.mission(); }, "Copy of the loaded Mission.")
      .def(
          "command_waypoint",
          [](V& v, int number) { return checked(v.command_waypoint(number), v, "command_waypoint"); },
          py::arg("number"), "Fly to waypoint `number` in Waypoint mode (from the present position).")
      .def(
          "command_loiter",
          [](V& v, const avsim::LoiterPattern& pattern) {
            return checked(v.command_loiter(pattern), v, "command_loiter");
          },
          py::arg("pattern"),
          "Loiter with a LoiterPattern (circular/racetrack/figure-8); a radius below the minimum "
          "turn radius is raised (LimitedByEnvelope).")
      .def_property_readonly("last_command_error", &V::last_command_error,
                             "Why the last command was refused as Invalid (empty if none).")
      .def_property_readonly(
          "autopilot_status", [](const V& v) { return v.autopilot_status(); },
          "Copy of the AutopilotStatus.")
      .def_property_readonly(
          "navigation_status", [](const V& v) { return v.navigation_status(); },
          "Copy of the NavigationStatus (waypoint and loiter progress).")
      .def("take_action_events", &V::take_action_events,
           "Return and clear the payload/airframe/vehicle-specific ActionEvents that came due.")
      .def("minimum_turn_radius_m", &V::minimum_turn_radius_m, py::arg("tas_m_s"),
           "Smallest turn radius [m] the autopilot flies at true airspeed tas_m_s [m/s].")
      .def_property_readonly("trim_airspeed_m_s", &V::trim_airspeed_m_s, "Trim TAS [m/s].")
      .def_property_readonly("stall_speed_eas_m_s", &V::stall_speed_eas_m_s, "Stall EAS [m/s].");

  using SV = avsim::SimulatedVehicle;
  py::class_<SV>(m, "SimulatedVehicle", R"pbdoc(A vehicle in a World with its sensors, subsystem
health, failures, engine, lights and flight termination.)pbdoc")
      .def_property_readonly("id", &SV::id, "Vehicle id.")
      .def_property_readonly("vehicle", py::overload_cast<>(&SV::vehicle),
                             py::return_value_policy::reference_internal, "The Vehicle.")
      .def_property_readonly("best_glide_speed_eas_m_s", &SV::best_glide_speed_eas_m_s,
                             "Best-glide EAS [m/s] (NaN until the engine fails, if derived).")
      .def_property_readonly(
          "systems", [](const SV& v) { return v.systems(); }, "Copy of the VehicleSystemsState.")
      .def_property_readonly("failure_log", &SV::failure_log,
                             "List of FailureEvent applied so far, in order.")
      .def(
          "health",
          [](const SV& v, avsim::Subsystem s) { return v.health().get(s); }, py::arg("subsystem"),
          "SubsystemHealth of one subsystem.")
      .def_property_readonly(
          "worst_health", [](const SV& v) { return v.health().worst(); },
          "The most severe HealthState of every subsystem.")
      .def("inject", &SV::inject, py::arg("failure"),
           "Begin a ScheduledFailure now (its start/end times are ignored; see "
           "World.schedule_failure for later ones). Raises sim.Error if it is invalid.")
      .def(
          "inject_failure",
          [](SV& v, avsim::FailureKind kind, int engine) {
            avsim::ScheduledFailure f;
            f.kind = kind;
            f.engine = engine;
            v.inject(f);
          },
          py::arg("kind"), py::arg("engine") = -1,
          "Begin a failure of `kind` now (engine -1 = all engines).")
      .def("recover", &SV::recover, py::arg("kind"),
           "End failures of `kind` now (recoverable kinds only; others are ignored).")
      .def(
          "command_engine",
          [](SV& v, int engine, bool running) {
            const int n = v.systems().engine_count;
            if (engine < -1 || engine >= n) {
              throw py::index_error("command_engine: engine " + std::to_string(engine) +
                                    " does not exist (" + std::to_string(n) +
                                    " engines; -1 = all)");
            }
            if (running && v.systems().engine_failed) {
              throw CommandRefused(
                  "command_engine: Rejected: an injected failure stopped the engine");
            }
            for (int e = 0; e < n; ++e) {
              if (engine == -1 || engine == e) v.vehicle().model().set_engine_running(e, running);
            }
          },
          py::arg("engine"), py::arg("running"),
          "Start (running=True) or stop an engine (-1 = all), as STANAG #45 does.")
      .def("set_lights", &SV::set_lights, py::arg("lights"),
           "Set the exterior lights (LightsState; all off while the electrical system failed).")
      .def("arm_termination", &SV::arm_termination, "Arm the flight termination system.")
      .def(
          "disarm_termination",
          [](SV& v) { return checked(v.disarm_termination(), v.vehicle(), "disarm_termination"); },
          "Disarm it (CommandError once executed).")
      .def(
          "execute_termination",
          [](SV& v) { return checked(v.execute_termination(), v.vehicle(), "execute_termination"); },
          "Terminate the flight (needs arm_termination first, else CommandError).")
      .def("state_array", &state_row,
           "State as a numpy row with the columns of TRAJECTORY_COLUMNS.")
      .def("command_payload", &SV::command_payload, py::arg("command"),
           "Give a PayloadCommand to the payload at command.station: applied whole or refused "
           "whole; returns the PayloadCommandResult (refusals are counted).")
      .def_property_readonly(
          "payload_stations",
          [](const SV& v) {
            std::vector<int> s;
            for (const auto& g : v.payloads().gimbals()) s.push_back(g.config().station);
            return s;
          },
          "Station numbers of the vehicle's payloads.")
      .def(
          "payload_status",
          [](const SV& v, int station) {
            const avsim::Gimbal* g = v.payloads().find(station);
            if (g == nullptr) {
              throw py::key_error("payload_status: no payload at station " + std::to_string(station));
            }
            return g->status();
          },
          py::arg("station"), "Copy of the GimbalStatus of a station.")
      .def_property_readonly(
          "payload_refusals", [](const SV& v) { return v.payloads().refused_commands(); },
          "Payload commands refused before reaching a gimbal (no such station, payload failed).");

  py::class_<avsim::WorldOptions>(m, "WorldOptions", "Options of a World.")
      .def(py::init<>())
      .def_readwrite("seed", &avsim::WorldOptions::seed, "World seed.")
      .def_readwrite("step_s", &avsim::WorldOptions::step_s, "Clock step [s].")
      .def_readwrite("wind_from_rad", &avsim::WorldOptions::wind_from_rad, "Wind from [rad].")
      .def_readwrite("wind_speed_m_s", &avsim::WorldOptions::wind_speed_m_s, "Wind speed [m/s].")
      .def("validate", &avsim::WorldOptions::validate, "Empty string when valid, else why not.");

  using VS = avsim::VehicleSetup;
  py::class_<VS>(m, "VehicleSetup", R"pbdoc(Everything that defines one vehicle of a world: id,
aircraft (fdm.AircraftDefinition), config (VehicleConfig), initial (fdm.InitialConditions),
mission (Mission or None), start_waypoint, loiter, flight_director, failures (list of
ScheduledFailure, times in [s] of the vehicle's clock), link_loss_action, home position.)pbdoc")
      .def(py::init<>())
      .def_readwrite("id", &VS::id, "Unique id.")
      .def_readwrite("aircraft", &VS::aircraft, "fdm.AircraftDefinition (required).")
      .def_readwrite("config", &VS::config, "VehicleConfig.")
      .def_readwrite("initial", &VS::initial, "fdm.InitialConditions.")
      .def_readwrite("mission", &VS::mission, "Mission loaded at start, or None.")
      .def_readwrite("start_waypoint", &VS::start_waypoint, "> 0: fly from this waypoint.")
      .def_readwrite("loiter", &VS::loiter, "Start in this LoiterPattern (no mission), or None.")
      .def_readwrite("flight_director", &VS::flight_director,
                     "Start with this FlightDirectorCommand, or None.")
      .def_readwrite("failures", &VS::failures, "List of ScheduledFailure (a copy).")
      .def_readwrite("link_loss_action", &VS::link_loss_action, "LinkLossAction.")
      .def_readwrite("glide_on_engine_failure", &VS::glide_on_engine_failure,
                     "Fly the best-glide descent when the engine fails.")
      .def_readwrite("home_latitude_rad", &VS::home_latitude_rad, "Home [rad]; NaN: start.")
      .def_readwrite("home_longitude_rad", &VS::home_longitude_rad, "Home [rad]; NaN: start.")
      .def("validate", &VS::validate, "Empty string when valid, else why not.");

  using SC = avsim::Scenario;
  py::class_<SC>(m, "Scenario", "A scenario file: world options and vehicle setups.")
      .def_readonly("name", &SC::name, "Scenario name.")
      .def_readonly("description", &SC::description, "Free text.")
      .def_readonly("file", &SC::file, "The scenario file.")
      .def_readonly("data_dir", &SC::data_dir, "Root of aircraft/ and vehicles/.")
      .def_readwrite("end_s", &SC::end_s, "Default run length [s].")
      .def_readwrite("world", &SC::world, "WorldOptions.")
      .def_readwrite("vehicles", &SC::vehicles, "List of VehicleSetup (a copy: assign a list).")
      .def_readwrite("players", &SC::players, "List of PlayerSetup (a copy: assign a list).")
      .def_property_readonly(
          "vehicle_ids",
          [](const SC& s) {
            std::vector<std::string> ids;
            for (const auto& v : s.vehicles) ids.push_back(v.id);
            return ids;
          },
          "Ids of the vehicles.")
      .def(
          "add_failure",
          [](SC& s, const std::string& vehicle_id, const avsim::ScheduledFailure& f) {
            if (std::string err = f.validate(); !err.empty()) {
              throw py::value_error("Scenario.add_failure: " + err);
            }
            for (auto& v : s.vehicles) {
              if (v.id == vehicle_id) {
                v.failures.push_back(f);
                return;
              }
            }
            throw py::key_error("Scenario.add_failure: no vehicle '" + vehicle_id + "'");
          },
          py::arg("vehicle_id"), py::arg("failure"),
          "Add a ScheduledFailure to a vehicle's timeline before the world is built.");

  // data_dir defaults to None, not to path{}: pybind11 turns a default path{} into Path("."), which
  // made the default "the current folder" instead of the one the file names or implies.
  m.def(
      "load_scenario",
      [](const std::filesystem::path& file, const std::optional<std::filesystem::path>& data_dir) {
        return avsim::load_scenario(file, data_dir.value_or(std::filesystem::path{}));
      },
      py::arg("file"), py::arg("data_dir") = py::none(),
      "Read a scenario JSON file (data_dir, default None: the one the file names or implies).");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& source, const std::filesystem::path& data_dir) {
        return avsim::parse_scenario(text, source, data_dir);
      },
      py::arg("text"), py::arg("source"), py::arg("data_dir"),
      "Parse scenario JSON text (comments allowed); source names it in error messages and data_dir "
      "is the root of aircraft/ and vehicles/ (the text's own data_dir key is not used).");

  py::class_<PyWorld>(m, "World", R"pbdoc(Vehicles flown together on one clock. step/run_until/record
release the GIL while the simulation runs.)pbdoc")
      .def(py::init([](const avsim::WorldOptions& o) {
             return std::make_unique<PyWorld>(avsim::World(o));
           }),
           py::arg("options") = avsim::WorldOptions{}, "An empty world.")
      .def(py::init([](const SC& scenario) {
             return std::make_unique<PyWorld>(avsim::build_world(scenario));
           }),
           py::arg("scenario"), "Build the world of a Scenario.")
      .def_static(
          "from_scenario_file",
          [](const std::filesystem::path& file, const std::optional<std::filesystem::path>& data_dir) {
            return std::make_unique<PyWorld>(avsim::build_world(
                avsim::load_scenario(file, data_dir.value_or(std::filesystem::path{}))));
          },
          py::arg("file"), py::arg("data_dir") = py::none(),
          "Load a scenario file and build its world (data_dir as load_scenario).")
      .def("step", &PyWorld::step, py::call_guard<py::gil_scoped_release>(),
           "Advance one clock step.")
      .def(
          "run_until",
          [](PyWorld& w, double end_s) {
            if (!std::isfinite(end_s)) {
              throw py::value_error("World.run_until: end_s must be finite, got " +
                                    std::to_string(end_s));
            }
            py::gil_scoped_release release;
            w.run_until(end_s);
          },
          py::arg("end_s"), "Step every vehicle until the clock reaches end_s [s], as fast as possible.")
      .def("record", &record, py::arg("end_s"), py::arg("every_s") = 1.0,
           R"pbdoc(Run until end_s [s], sampling each vehicle every every_s [s]. Returns one
numpy array of shape (n, len(TRAJECTORY_COLUMNS)) per vehicle, first row at the start time; a
vehicle that has reached the ground (systems.on_ground) is no longer stepped, and its array ends at
its last real time (time stamps strictly increase).
The clock moves in whole steps: the run ends at the first tick at or after end_s (within 1e-9 s),
where run_until(end_s) ends, so afterwards time_s >= end_s - 1e-9 (record(10.005) with a 0.01 s
step ends at 10.01 s).)pbdoc")
      .def_property_readonly(
          "time_s", [](const PyWorld& w) { return w.world.time_s(); }, "Clock time [s].")
      .def_property_readonly(
          "step_s", [](const PyWorld& w) { return w.world.options().step_s; }, "Clock step [s].")
      .def_property_readonly(
          "step_count", [](const PyWorld& w) { return w.world.step_count(); }, "Steps taken.")
      .def("__len__", [](const PyWorld& w) { return w.world.size(); }, "Number of vehicles.")
      .def(
          "add_vehicle", [](PyWorld& w, const VS& setup) { return w.world.add_vehicle(setup); },
          py::arg("setup"), "Add a vehicle from a VehicleSetup; returns its index.")
      .def(
          "remove_vehicle",
          [](PyWorld& w, const py::object& vehicle) {
            avsim::SimulatedVehicle& v = w.resolve(vehicle, "remove_vehicle");
            w.drop_pending_of(&v);
            w.world.remove_vehicle(std::string_view(v.id()));
          },
          py::arg("vehicle"),
          "Remove a vehicle (index or id); later vehicles move down one index. References to "
          "it become invalid.")
      .def(
          "vehicle", [](PyWorld& w, std::size_t i) -> SV& { return w.at(i, "vehicle"); },
          py::arg("index"), py::return_value_policy::reference_internal, "Vehicle by index.")
      .def(
          "find", [](PyWorld& w, std::string_view id) -> SV& { return w.by_id(id, "find"); },
          py::arg("id"), py::return_value_policy::reference_internal, "Vehicle by id.")
      .def(
          "schedule_failure",
          [](PyWorld& w, const py::object& vehicle, const avsim::ScheduledFailure& f) {
            avsim::SimulatedVehicle& v = w.resolve(vehicle, "schedule_failure");
            if (std::string err = f.validate(); !err.empty()) {
              throw py::value_error("World.schedule_failure: " + err);
            }
            if (f.engine >= v.systems().engine_count) {
              throw py::value_error("World.schedule_failure: engine " + std::to_string(f.engine) +
                                    " does not exist (" + std::to_string(v.systems().engine_count) +
                                    " engines)");
            }
            w.pending.push_back(Pending{&v, f.start_s, true, f});
            if (std::isfinite(f.end_s) && avsim::is_recoverable(f.kind)) {
              w.pending.push_back(Pending{&v, f.end_s, false, f});
            }
            std::stable_sort(w.pending.begin(), w.pending.end(),
                             [](const Pending& a, const Pending& b) { return a.time_s < b.time_s; });
            w.apply_due();
          },
          py::arg("vehicle"), py::arg("failure"),
          R"pbdoc(Schedule a ScheduledFailure on a flying vehicle (index or id): it begins at the
first step where the vehicle's clock reaches failure.start_s [s] (at once if already past) and,
for recoverable kinds with a finite end_s, ends at end_s.)pbdoc")
      .def_property_readonly(
          "pending_failures", [](const PyWorld& w) { return w.pending.size(); },
          "Number of scheduled begin/end events not yet applied.")
      .def(
          "add_player", [](PyWorld& w, const avsim::PlayerSetup& p) { return w.world.add_player(p); },
          py::arg("setup"), "Add another player (PlayerSetup); returns its index.")
      .def(
          "remove_player", [](PyWorld& w, std::string_view id) { return w.world.remove_player(id); },
          py::arg("id"), "Remove the player called id; False if there is none.")
      .def_property_readonly(
          "player_ids",
          [](const PyWorld& w) {
            std::vector<std::string> ids;
            for (std::size_t i = 0; i < w.world.players().size(); ++i) ids.push_back(w.world.players().at(i).setup().id);
            return ids;
          },
          "Ids of the other players.")
      .def(
          "player_state",
          [](const PyWorld& w, std::string_view id) {
            const avsim::Player* p = w.world.players().find(id);
            if (p == nullptr) throw py::key_error("World.player_state: no player '" + std::string(id) + "'");
            return p->state();
          },
          py::arg("id"), "Copy of a player's PlayerState.")
      .def(
          "player_setup",
          [](const PyWorld& w, std::string_view id) {
            const avsim::Player* p = w.world.players().find(id);
            if (p == nullptr) throw py::key_error("World.player_setup: no player '" + std::string(id) + "'");
            return p->setup();
          },
          py::arg("id"), "Copy of a player's PlayerSetup.");

  // Benchmark helpers (bench/python_overhead): the C++ loops that Python's run_until and a
  // Python per-frame loop are compared with, timed inside C++ (steady clock). Private.
  m.def(
      "_bench_cpp_run_until",
      [](PyWorld& w, double end_s) {
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        w.world.run_batch(end_s);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      },
      py::arg("world"), py::arg("end_s"),
      "Benchmark helper: World::run_batch(end_s) timed in C++; returns wall seconds.");
  m.def(
      "_bench_cpp_frames",
      [](PyWorld& w, double end_s) {
        py::gil_scoped_release release;
        double sink = 0.0;
        double row[kTrajectoryColumns];
        const auto t0 = std::chrono::steady_clock::now();
        while (w.world.time_s() < end_s - 1e-9) {
          w.world.step();
          fill_row(row, w.world.vehicle(0));  // what state_array() reads
          sink += row[3];
        }
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return std::make_pair(dt, sink);
      },
      py::arg("world"), py::arg("end_s"),
      "Benchmark helper: per frame World::step() + a state row read, timed in C++; returns "
      "(wall seconds, checksum).");
}
