// Subsystem health table and the names of the subsystem/health/termination enumerators.
#include "avsim/subsystems.hpp"

#include <algorithm>
#include <cctype>

namespace avsim {
namespace {

constexpr std::array<const char*, kSubsystemCount> kSubsystemNames{
    "Engine",   "Mechanical", "Electrical", "Communications",  "PropulsionEnergy",
    "Navigation", "Payload",  "Recovery",   "EnvironmentalControl", "Vsm",
    "AirDataTerminal", "GroundDataTerminal"};

constexpr std::array<const char*, kSubsystemCount> kSubsystemSnake{
    "engine",   "mechanical", "electrical", "communications", "propulsion_energy",
    "navigation", "payload",  "recovery",   "environmental_control", "vsm",
    "air_data_terminal", "ground_data_terminal"};

constexpr std::array<const char*, 5> kHealthNames{"Nominal", "Caution", "Warning", "Emergency",
                                                  "Failed"};

bool equal_nocase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* to_string(Subsystem s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kSubsystemCount ? kSubsystemNames[i] : "?";
}

std::optional<Subsystem> subsystem_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kSubsystemCount; ++i) {
    if (equal_nocase(name, kSubsystemNames[i]) || name == kSubsystemSnake[i]) {
      return static_cast<Subsystem>(i);
    }
  }
  return std::nullopt;
}

const char* to_string(HealthState h) {
  const auto i = static_cast<std::size_t>(h);
  return i < kHealthNames.size() ? kHealthNames[i] : "?";
}

std::optional<HealthState> health_state_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kHealthNames.size(); ++i) {
    if (equal_nocase(name, kHealthNames[i])) return static_cast<HealthState>(i);
  }
  return std::nullopt;
}

const char* to_string(VehiclePhase p) {
  switch (p) {
    case VehiclePhase::PowerUp: return "PowerUp";
    case VehiclePhase::PreStart: return "PreStart";
    case VehiclePhase::PreLaunch: return "PreLaunch";
    case VehiclePhase::LaunchAbort: return "LaunchAbort";
    case VehiclePhase::Flight: return "Flight";
    case VehiclePhase::Contingency: return "Contingency";
    case VehiclePhase::Terminated: return "Terminated";
    case VehiclePhase::Landed: return "Landed";
    case VehiclePhase::Landing: return "Landing";
    case VehiclePhase::Rollout: return "Rollout";
  }
  return "unknown";
}

const char* to_string(TerminationState t) {
  switch (t) {
    case TerminationState::Safe: return "Safe";
    case TerminationState::Armed: return "Armed";
    case TerminationState::Executed: return "Executed";
  }
  return "?";
}

void SubsystemHealthTable::set(Subsystem s, HealthState state, std::string_view text) {
  auto& e = entries_[static_cast<std::size_t>(s)];
  e.state = state;
  e.text.assign(text.begin(), text.end());
}

HealthState SubsystemHealthTable::worst() const {
  HealthState w = HealthState::Nominal;
  for (const auto& e : entries_) w = std::max(w, e.state);
  return w;
}

}  // namespace avsim
