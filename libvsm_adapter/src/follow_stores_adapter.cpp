// The adapter's world commands: follow the lead (#42 vehicle-specific mode, #2100), stores
// (#203, #304) and target designation by id (#2101). See avsim_vsm/adapter.hpp and
// docs/avsim-vsm.md "Follow the lead and stores on the wire".
#include <cmath>
#include <string>

#include "avsim_vsm/adapter.hpp"

namespace avsim_vsm {

// --- follow the lead -------------------------------------------------------------------

bool SimulatedVehicleAdapter::following() const {
  if (world_ == nullptr) return false;
  const avsim::FormationStatus* f = world_->formation_status(vehicle_.id());
  return f != nullptr && f->state != avsim::FormationState::Interrupted &&
         f->state != avsim::FormationState::Inactive;
}

void SimulatedVehicleAdapter::follow_refusal(const std::string& text) {
  vsm::SubsystemStatusAlert a;
  a.priority = vsm::SubsystemState::Caution;
  a.subsystem_id = vsm::SubsystemId::VsmStatus;
  a.report_reference = kFollowRefusedWarningId;
  a.warning_id = kFollowRefusedWarningId;
  a.type = vsm::AlertType::ClearableByOperator;
  a.text.assign(text.substr(0, 79));
  a.persistence_s = 10;
  alerts_.push_back(a);
}

vsm::CommandResult SimulatedVehicleAdapter::command_follow(const vsm::FollowTheLeadCommand& c) {
  note_contact();
  if (command_world_ == nullptr) return vsm::CommandResult::Unsupported;
  const std::string leader(c.leader_id.view());
  avsim::FormationOffset off;
  off.behind_m = c.behind_m;
  off.right_m = c.right_m;
  off.above_m = c.above_m;
  if (leader.empty() || leader == vehicle_.id() ||
      (command_world_->find(leader) == nullptr &&
       command_world_->players().find(leader) == nullptr)) {
    follow_refusal(leader == vehicle_.id() ? "follow refused: a vehicle cannot follow itself"
                                           : "follow refused: no vehicle or player '" + leader + "'");
    return vsm::CommandResult::Rejected;
  }
  if (const std::string err = off.validate(); !err.empty()) {
    follow_refusal("follow refused: " + err);
    return vsm::CommandResult::Rejected;
  }
  const std::optional<std::string> old_leader = follow_leader_;
  const avsim::FormationOffset old_offset = follow_offset_;
  follow_leader_ = leader;
  follow_offset_ = off;
  if (!following()) return vsm::CommandResult::Accepted;
  // Following now: the new leader / offset applies at once.
  const vsm::CommandResult r = start_follow();
  if (r != vsm::CommandResult::Accepted) {
    follow_leader_ = old_leader;
    follow_offset_ = old_offset;
  }
  return r;
}

vsm::CommandResult SimulatedVehicleAdapter::start_follow() {
  if (command_world_ == nullptr) return vsm::CommandResult::Unsupported;
  if (!follow_leader_ && vehicle_.setup().follow) {
    follow_leader_ = vehicle_.setup().follow->leader;
    follow_offset_ = vehicle_.setup().follow->offset;
  }
  if (!follow_leader_) {
    follow_refusal("follow the lead refused: no leader set (send #2100 first)");
    return vsm::CommandResult::Rejected;
  }
  const std::string& id = *follow_leader_;
  avsim::CommandResult r;
  if (command_world_->find(id) != nullptr) {
    r = command_world_->command_follow(vehicle_.id(), id, follow_offset_);
  } else {
    // A player: its truth, looked up each step (gone: the formation reports LeaderLost).
    const avsim::World* w = command_world_;
    avsim::LeaderSource src = [w, id]() -> std::optional<avsim::LeaderState> {
      const avsim::Player* p = w->players().find(id);
      if (p == nullptr) return std::nullopt;
      const avsim::PlayerState& s = p->state();
      avsim::LeaderState l;
      l.latitude_rad = s.latitude_rad;
      l.longitude_rad = s.longitude_rad;
      l.altitude_msl_m = s.altitude_m;
      l.velocity_ned_m_s = s.velocity_ned_m_s;
      l.heading_rad = s.heading_rad;
      return l;
    };
    r = command_world_->command_follow(vehicle_.id(), std::move(src), id, follow_offset_);
  }
  if (r != avsim::CommandResult::Accepted) {
    follow_refusal("follow refused: " + command_world_->last_follow_error());
    return vsm::CommandResult::Rejected;
  }
  return vsm::CommandResult::Accepted;
}

// --- stores ----------------------------------------------------------------------------

bool SimulatedVehicleAdapter::is_store_station(int station) const {
  if (vehicle_.payloads().find(station) != nullptr) return false;  // a gimbal has it
  for (const avsim::StoreStation& s : vehicle_.setup().stores) {
    if (s.station == station) return true;
  }
  return false;
}

void SimulatedVehicleAdapter::store_refusal(int station, const std::string& text) {
  vsm::SubsystemStatusAlert a;
  a.priority = vsm::SubsystemState::Caution;
  a.subsystem_id = vsm::SubsystemId::Payload;
  a.report_reference = kStoreRefusedWarningId + station;
  a.warning_id = kStoreRefusedWarningId + station;
  a.type = vsm::AlertType::ClearableByOperator;
  a.text.assign(text.substr(0, 79));
  a.persistence_s = 10;
  alerts_.push_back(a);
}

vsm::CommandResult SimulatedVehicleAdapter::command_stores(const vsm::StoresManagementCommand& c) {
  note_contact();
  if (command_world_ == nullptr) return vsm::CommandResult::Unsupported;
  if (c.release != vsm::StoreRelease::ReleaseOne) return vsm::CommandResult::Accepted;
  // All or none: every addressed station must have a store left.
  for (int n = 1; n <= 32; ++n) {
    if (!c.station.has(n)) continue;
    if (!is_store_station(n)) return vsm::CommandResult::Unsupported;
    if (command_world_->stores_remaining(vehicle_.id(), n) <= 0) {
      store_refusal(n, "store release refused: station " + std::to_string(n) + " has no store left");
      return vsm::CommandResult::Rejected;
    }
  }
  vsm::CommandResult result = vsm::CommandResult::Accepted;
  for (int n = 1; n <= 32; ++n) {
    if (!c.station.has(n)) continue;
    if (command_world_->release_store(vehicle_.id(), n) != avsim::CommandResult::Accepted) {
      store_refusal(n, "store release refused: " + command_world_->last_store_error());
      result = vsm::CommandResult::Rejected;
    }
  }
  return result;
}

vsm::StoresManagementStatus SimulatedVehicleAdapter::stores_state(int station) const {
  vsm::StoresManagementStatus s;
  s.station.add(station);
  s.state = vsm::StoreState::Empty;
  int loaded = 0;
  for (const avsim::StoreStation& st : vehicle_.setup().stores) {
    if (st.station == station) loaded = st.count;
  }
  const int left = world_ != nullptr ? world_->stores_remaining(vehicle_.id(), station) : loaded;
  s.stores_remaining = static_cast<std::uint16_t>(left > 0 ? left : 0);
  const int released = loaded - (left > 0 ? left : 0);
  if (released <= 0) {
    s.state = left > 0 ? vsm::StoreState::Loaded : vsm::StoreState::Empty;
    return s;
  }
  int impacts = 0;
  const avsim::StoreImpact* last = nullptr;
  if (world_ != nullptr) {
    for (const avsim::StoreImpact& i : world_->store_impacts()) {
      if (i.vehicle == vehicle_.id() && i.station == station) {
        ++impacts;
        last = &i;
      }
    }
  }
  if (impacts < released || last == nullptr) {
    s.state = vsm::StoreState::Falling;
  } else {
    s.state = vsm::StoreState::Impacted;
  }
  if (last != nullptr) {  // the latest impact (of an earlier store while this one falls)
    s.impact_latitude_rad = last->latitude_rad;
    s.impact_longitude_rad = last->longitude_rad;
    s.impact_altitude_m = last->altitude_msl_m;
    s.impact_ground_range_m = last->ground_range_m;
  }
  return s;
}

// --- target designation ----------------------------------------------------------------

vsm::CommandResult SimulatedVehicleAdapter::designate_target(const vsm::TargetDesignationCommand& c) {
  note_contact();
  const std::string id(c.target_id.view());
  for (int n = 1; n <= 32; ++n) {
    if (!c.station.has(n)) continue;
    if (vehicle_.payloads().find(n) == nullptr) {
      store_refusal(n, "target designation refused: station " + std::to_string(n) +
                           " has no gimbal");
      last_payload_refusal_ = "payload station " + std::to_string(n) + ": no gimbal to point";
      return vsm::CommandResult::Rejected;
    }
    const avsim::TargetSource* targets = vehicle_.target_source();
    if (!id.empty() && (id == vehicle_.id() || targets == nullptr || !targets->find_target(id))) {
      store_refusal(n, "target designation refused: no player or vehicle '" + id + "'");
      last_payload_refusal_ = "payload station " + std::to_string(n) + ": no target '" + id + "'";
      return vsm::CommandResult::Rejected;
    }
  }
  vsm::CommandResult result = vsm::CommandResult::Accepted;
  for (int n = 1; n <= 32; ++n) {
    if (!c.station.has(n)) continue;
    if (id.empty()) {
      designated_.erase(n);
    } else {
      designated_[n] = id;
    }
    // A station tracking now switches to the designated target at once.
    const avsim::Gimbal* g = vehicle_.payloads().find(n);
    if (!id.empty() && g->status().pointing == avsim::PointingMode::TargetSlaved) {
      if (const auto pc = pointing_command(n, avsim::PointingMode::TargetSlaved)) {
        const avsim::PayloadCommandResult r = vehicle_.command_payload(*pc);
        if (r != avsim::PayloadCommandResult::Accepted) result = payload_result(r, n);
      }
    }
  }
  return result;
}

}  // namespace avsim_vsm
