/// @file
/// Subsystem health and vehicle-systems state of a simulated air vehicle: the twelve subsystems
/// STANAG 4586's Subsystem Status messages name, each with a health state and a text, and the
/// engine, energy (fuel or battery), lights and flight-termination state.
///
/// Health states are ordered: Nominal < Caution < Warning < Emergency < Failed; worst() gives the
/// most severe of a table. A SubsystemHealthTable is a plain fixed-size array (no allocation when
/// states change unless a text grows beyond its small-string capacity).
///
/// Example:
/// @code
///   avsim::SubsystemHealthTable health;
///   health.set(avsim::Subsystem::Engine, avsim::HealthState::Failed, "engine stopped");
///   if (health.worst() >= avsim::HealthState::Warning) { ... }
///   const char* name = avsim::to_string(avsim::Subsystem::Engine);  // "Engine"
/// @endcode
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace avsim {

/// The subsystems whose health is reported.
enum class Subsystem {
  Engine,
  Mechanical,
  Electrical,
  Communications,
  PropulsionEnergy,      ///< fuel or battery
  Navigation,            ///< GPS, INS and air data sensors
  Payload,
  Recovery,              ///< recovery and flight-termination system
  EnvironmentalControl,
  Vsm,                   ///< the vehicle-specific module
  AirDataTerminal,       ///< the air-side data-link terminal (ADT)
  GroundDataTerminal,    ///< the ground-side data-link terminal (GDT)
};
/// Number of Subsystem values.
inline constexpr std::size_t kSubsystemCount = 12;
/// @return the enumerator name, e.g. "PropulsionEnergy".
const char* to_string(Subsystem s);
/// @return the subsystem named `name` (the enumerator name, or its snake_case form such as
///         "propulsion_energy"), or nullopt.
std::optional<Subsystem> subsystem_from_string(std::string_view name);

/// Health of one subsystem, least to most severe.
enum class HealthState {
  Nominal,
  Caution,
  Warning,
  Emergency,
  Failed,
};
/// @return the enumerator name, e.g. "Emergency".
const char* to_string(HealthState h);
/// @return the state named `name` (enumerator name or lower case), or nullopt.
std::optional<HealthState> health_state_from_string(std::string_view name);

/// Health of one subsystem: state and a human-readable reason (empty when Nominal).
struct SubsystemHealth {
  HealthState state{HealthState::Nominal};
  std::string text;
};

/// Health of every subsystem, indexed by Subsystem. Copyable value type.
class SubsystemHealthTable {
 public:
  SubsystemHealthTable() = default;
  SubsystemHealthTable(const SubsystemHealthTable&) = default;
  SubsystemHealthTable& operator=(const SubsystemHealthTable&) = default;
  SubsystemHealthTable(SubsystemHealthTable&&) noexcept = default;
  SubsystemHealthTable& operator=(SubsystemHealthTable&&) noexcept = default;

  /// Sets the health of `s`.
  void set(Subsystem s, HealthState state, std::string_view text);
  /// Back to Nominal with no text.
  void clear(Subsystem s) { set(s, HealthState::Nominal, {}); }
  /// @return the health of `s`.
  const SubsystemHealth& get(Subsystem s) const { return entries_[static_cast<std::size_t>(s)]; }
  /// @return the most severe state in the table.
  HealthState worst() const;
  /// @return every entry, in Subsystem order.
  const std::array<SubsystemHealth, kSubsystemCount>& entries() const { return entries_; }

 private:
  std::array<SubsystemHealth, kSubsystemCount> entries_{};
};

/// Flight termination system state.
enum class TerminationState {
  Safe,      ///< not armed
  Armed,     ///< armed: an execute command will terminate the flight
  Executed,  ///< flight terminated: engine stopped, controls set to the termination position,
             ///< the autopilot no longer flies the vehicle
};
/// @return the enumerator name, e.g. "Armed".
const char* to_string(TerminationState t);

/// Phase of a vehicle's life, as a ground station sees it (reported in STANAG 4586 Ed 3 #3002
/// AV State, see docs/avsim-vsm.md).
enum class VehiclePhase {
  PowerUp,      ///< parked, the systems starting (the first VehicleSetup::power_up_s)
  PreStart,     ///< parked and ready, the engines not running
  PreLaunch,    ///< parked, the engines running, not launched
  LaunchAbort,  ///< a launch was aborted (Vehicle::abort_launch(), an engine stop on the ground
                ///< roll) or failed (a catapult launch too slow to fly)
  Flight,       ///< airborne, flying its mode
  Contingency,  ///< airborne, flying a contingency: the engine-out glide or the link-loss return
  Terminated,   ///< flight termination executed, not yet on the ground
  Landed,       ///< on the ground after a flight: stopped after a landing, or ground contact
                ///< outside a landing (a crash: no longer stepped)
  Landing,      ///< airborne in Landing mode: approach, final, flare, go-around
  Rollout,      ///< on the wheels after a touchdown in Landing mode, not yet stopped
};
/// @return the enumerator name, e.g. "PreLaunch".
const char* to_string(VehiclePhase p);
/// @return whether the phase is one on the ground (parked, launch abort, landed).
constexpr bool on_ground(VehiclePhase p) {
  return p == VehiclePhase::PowerUp || p == VehiclePhase::PreStart || p == VehiclePhase::PreLaunch ||
         p == VehiclePhase::LaunchAbort || p == VehiclePhase::Landed || p == VehiclePhase::Rollout;
}

/// Exterior lights.
struct LightsState {
  bool navigation{true};
  bool strobe{true};
  bool landing{false};
  bool infrared{false};
};

/// Engine, energy, lights and termination state of a vehicle (SI). A snapshot.
struct VehicleSystemsState {
  int engine_count{0};
  bool engine_running{false};     ///< every engine running
  bool engine_failed{false};      ///< an injected failure stopped an engine
  bool engine_derated{false};     ///< an injected failure derates an engine
  double engine_power_w{0.0};     ///< shaft power, all engines [W]
  double fuel_kg{0.0};            ///< fuel on board (0 for electric aircraft) [kg]
  double fuel_initial_kg{0.0};    ///< at the start [kg]
  double battery_energy_j{0.0};   ///< battery energy left (0 if no battery modelled) [J]
  double battery_capacity_j{0.0}; ///< battery capacity (0: no battery modelled) [J]
  double energy_fraction{1.0};    ///< fuel or battery left as a fraction of the start, [0, 1]
  /// Rate at which energy_fraction falls [1/s]: the engines' fuel flow over the initial fuel,
  /// or the battery power over its capacity (0 with neither).
  double energy_usage_rate_per_s{0.0};
  double thrust_n{0.0};           ///< propulsive force along the body x axis (forces/fbx-prop-lbs) [N]
  /// Thrust of every engine at full throttle at the start condition (measured on a copy of the
  /// flight model, engines running, 2 s after full throttle) [N]; 0 for a glider.
  double available_thrust_n{0.0};
  VehiclePhase phase{VehiclePhase::Flight};  ///< see VehiclePhase
  LightsState lights{};
  TerminationState termination{TerminationState::Safe};
  bool link_lost{false};          ///< the command link is down
  bool gliding{false};            ///< flying the engine-out glide
  bool returning_home{false};     ///< flying home after a link loss
  bool on_ground{false};          ///< reached the terrain: the vehicle is no longer stepped
  bool weight_on_wheels{false};   ///< a contact touches the ground (gear/wow): parked, rolling
};

}  // namespace avsim
