// The VSM's input: datagram and frame dispatch, and the vehicle commands
// (mode, steering, loiter) that reach the vehicle.
#include "vsm_impl.hpp"

namespace vsm {

bool Vsm::Impl::handle_mode(VehicleEntry& ve, std::uint32_t cucs, const VehicleOperatingModeCommand& c) {
  const MessageKind k = MessageKind::VehicleOperatingModeCommand;
  // A value without a name is refused unless the vehicle declares it (a vehicle-specific mode).
  if (!named(c.mode) && !ve.caps.supports(c.mode)) return bad_value(ve, cucs, k);
  const bool launch_recovery = c.mode == FlightPathControlMode::Launch ||
                               c.mode == FlightPathControlMode::AutolandEngage ||
                               c.mode == FlightPathControlMode::AutolandWaveOff;
  if (!gate(ve, cucs, launch_recovery ? 5 : 4, k)) {
    // A launch or recovery mode asked by the controlling CUCS without LOI 5: say why.
    const auto s = ve.sessions.find(cucs);
    if (launch_recovery && s != ve.sessions.end() && ve.controller && ve.controller->cucs == cucs &&
        s->second.vehicle_loi < 5) {
      refusal_alert(ve, cucs, 4300 + static_cast<int>(c.mode),
                    std::string("MODE ") + to_string(c.mode) + " NEEDS LOI 5");
    }
    return false;
  }
  if (!ve.caps.supports(c.mode)) {
    // A clear answer: the unchanged mode report and an alert naming the refused mode.
    emit_to_cucs(cucs, ve.identity.vehicle_id, ve.vehicle->operating_mode());
    refuse_unsupported(ve, cucs, k, 4200 + static_cast<int>(c.mode),
                       std::string("MODE ") + to_string(c.mode));
    return false;
  }
  return vehicle_result(ve, cucs, ve.vehicle->set_operating_mode(c.mode), k);
}

bool Vsm::Impl::handle_steering(VehicleEntry& ve, std::uint32_t cucs, const VehicleSteeringCommand& c) {
  const MessageKind k = MessageKind::VehicleSteeringCommand;
  if (!gate(ve, cucs, 4, k)) return false;
  if (!named(c.altitude_command_type) || !named(c.heading_command_type) ||
      !named(c.speed_type) || !named(c.altitude_type) ||
      !finite_all({c.commanded_altitude_m, c.commanded_vertical_speed_m_s,
                   c.commanded_heading_rad, c.commanded_course_rad, c.commanded_turn_rate_rad_s,
                   c.commanded_roll_rate_rad_s, c.commanded_roll_rad, c.commanded_speed_m_s,
                   c.altimeter_setting_pa, c.loiter_latitude_rad, c.loiter_longitude_rad}) ||
      std::fabs(c.loiter_latitude_rad) > std::numbers::pi / 2 || std::fabs(c.loiter_longitude_rad) > std::numbers::pi ||
      c.commanded_speed_m_s < 0.0 || c.altimeter_setting_pa < 0.0) {
    return bad_value(ve, cucs, k);
  }
  return vehicle_result(ve, cucs, ve.vehicle->steer(c), k);
}

// A clear answer to a mode or loiter type the vehicle lacks: the refusal is counted and the
// CUCS gets a caution alert naming it (warning ID 4200 + mode, 4300 + loiter type).
void Vsm::Impl::refuse_unsupported(VehicleEntry& ve, std::uint32_t cucs, MessageKind k, int warning_id,
                        const std::string& what) {
  refuse(ve, cucs, RefusalReason::ModeNotSupported, k);
  refusal_alert(ve, cucs, warning_id, what + " NOT SUPPORTED");
}

// The reason of a refusal, as a Caution alert from the VSM to that CUCS (the text is cut to
// the #1100 text width).
void Vsm::Impl::refusal_alert(VehicleEntry& ve, std::uint32_t cucs, int warning_id, const std::string& text) {
  SubsystemStatusAlert a;
  a.priority = SubsystemState::Caution;
  a.subsystem_id = SubsystemId::VsmStatus;
  a.type = AlertType::ClearableByOperator;
  a.warning_id = warning_id;
  // Cut to the #1100 text width in use (it holds the terminating NUL).
  const std::size_t width = std::min<std::size_t>(a.text.capacity(),
                                                  cfg.codec.edition25.alert_text_bytes - 1);
  (void)a.text.assign(std::string_view(text).substr(0, width));
  a.persistence_s = 10;
  emit_to_cucs(cucs, ve.identity.vehicle_id, a);
}

bool Vsm::Impl::handle_loiter(VehicleEntry& ve, std::uint32_t cucs, const LoiterConfiguration& c) {
  const MessageKind k = MessageKind::LoiterConfiguration;
  if (!gate(ve, cucs, 4, k)) return false;
  if (!named(c.loiter_type) || !named(c.direction) || !named(c.altitude_type) ||
      !named(c.speed_type) ||
      !finite_all({c.radius_m, c.length_m, c.bearing_rad, c.altitude_m, c.speed_m_s}) ||
      c.radius_m < 0.0 || c.length_m < 0.0 || c.speed_m_s < 0.0) {
    return bad_value(ve, cucs, k);
  }
  if (!ve.caps.supports(c.loiter_type)) {
    refuse_unsupported(ve, cucs, k, 4300 + static_cast<int>(c.loiter_type),
                       std::string("LOITER ") + to_string(c.loiter_type));
    return false;
  }
  return vehicle_result(ve, cucs, ve.vehicle->configure_loiter(c), k);
}

// LOI 3, every addressed station exists (and has a door when need_door), and the CUCS controls
// every one. A station that does not exist is refused as NoSuchStation with a Caution alert
// (warning ID 4500 + station number, "PAYLOAD STATION n DOES NOT EXIST" / "... HAS NO DOOR").
bool Vsm::Impl::handle_payload_gate(VehicleEntry& ve, std::uint32_t cucs, StationSet st, MessageKind k,
                         bool need_door, bool need_stores) {
  if (!gate(ve, cucs, 3, k)) return false;
  if (st.bits() == 0) {
    refuse(ve, cucs, RefusalReason::StationNotControlled, k);
    return false;
  }
  for (int n = 1; n <= 32; ++n) {
    if (!st.has(n)) continue;
    const PayloadStation* p = ve.caps.find_station(n);
    if (p == nullptr || (need_door && !p->has_door()) || (need_stores && !p->is_dispensable())) {
      refuse(ve, cucs, RefusalReason::NoSuchStation, k);
      refusal_alert(ve, cucs, 4500 + n,
                    "PAYLOAD STATION " + std::to_string(n) +
                        (p == nullptr ? " DOES NOT EXIST"
                                      : need_door ? " HAS NO DOOR" : " HAS NO STORES"));
      return false;
    }
  }
  for (int n = 1; n <= 32; ++n) {
    if (!st.has(n)) continue;
    auto it = ve.stations.find(n);
    if (it == ve.stations.end() || it->second.cucs != cucs) {
      refuse(ve, cucs, RefusalReason::StationNotControlled, k);
      return false;
    }
  }
  return true;
}

bool Vsm::Impl::dispatch(VehicleEntry& ve, std::uint32_t cucs, const Header& h, const Message& m,
              const Endpoint& from) {
  const MessageKind k = kind_of(m);
  VehicleInterface& v = *ve.vehicle;
  switch (k) {
    case MessageKind::CucsAuthorisationRequest:
      return handle_authorisation(ve, cucs, std::get<CucsAuthorisationRequest>(m), from);
    case MessageKind::VehicleConfigurationCommand: {
      const auto& c = std::get<VehicleConfigurationCommand>(m);
      if (!gate(ve, cucs, 4, k)) return false;
      if (!std::isfinite(c.initial_propulsion_energy_percent) ||
          c.initial_propulsion_energy_percent < 0.0 || c.initial_propulsion_energy_percent > 100.0) {
        return bad_value(ve, cucs, k);
      }
      return vehicle_result(ve, cucs, v.configure_vehicle(c), k);
    }
    case MessageKind::LoiterConfiguration:
      return handle_loiter(ve, cucs, std::get<LoiterConfiguration>(m));
    case MessageKind::VehicleOperatingModeCommand:
      return handle_mode(ve, cucs, std::get<VehicleOperatingModeCommand>(m));
    case MessageKind::VehicleSteeringCommand:
      return handle_steering(ve, cucs, std::get<VehicleSteeringCommand>(m));
    case MessageKind::VehicleLightsCommand:
      if (!gate(ve, cucs, 4, k)) return false;
      return vehicle_result(ve, cucs, v.set_lights(std::get<VehicleLightsCommand>(m)), k);
    case MessageKind::EngineCommand: {
      const auto& c = std::get<EngineCommand>(m);
      if (!gate(ve, cucs, 4, k)) return false;
      if (!named(c.command) || c.engine_number < 0 || c.engine_number >= ve.caps.engine_count) {
        return bad_value(ve, cucs, k);
      }
      return vehicle_result(ve, cucs, v.command_engine(c), k);
    }
    case MessageKind::FlightTerminationCommand: {
      const auto& c = std::get<FlightTerminationCommand>(m);
      if (!gate(ve, cucs, 4, k)) return false;
      if (!named(c.state)) return bad_value(ve, cucs, k);
      return vehicle_result(ve, cucs, v.command_flight_termination(c), k);
    }
    case MessageKind::ModePreferenceCommand:
      if (!gate(ve, cucs, 4, k)) return false;
      return vehicle_result(ve, cucs, v.set_mode_preference(std::get<ModePreferenceCommand>(m)), k);
    case MessageKind::PayloadSteeringCommand: {
      const auto& c = std::get<PayloadSteeringCommand>(m);
      if (!handle_payload_gate(ve, cucs, c.station, k)) return false;
      if (!finite_all({c.centreline_azimuth_rad, c.centreline_elevation_rad, c.horizontal_fov_rad,
                       c.vertical_fov_rad, c.horizontal_slew_rate_rad_s, c.vertical_slew_rate_rad_s,
                       c.latitude_rad, c.longitude_rad, c.altitude_m}) ||
          !named(c.altitude_type) || !named(c.zoom) || !named(c.focus_type) ||
          c.horizontal_fov_rad < 0.0 || c.vertical_fov_rad < 0.0) {
        return bad_value(ve, cucs, k);
      }
      return vehicle_result(ve, cucs, v.steer_payload(c), k);
    }
    case MessageKind::EoIrLaserPayloadCommand: {
      const auto& c = std::get<EoIrLaserPayloadCommand>(m);
      if (!handle_payload_gate(ve, cucs, c.station, k)) return false;
      if (!named(c.system_operating_mode) || !named(c.eo_sensor_mode) || !named(c.ir_polarity) ||
          !named(c.image_output) || !named(c.pointing_mode)) {
        return bad_value(ve, cucs, k);
      }
      return vehicle_result(ve, cucs, v.command_eo_ir(c), k);
    }
    case MessageKind::PayloadBayCommand: {
      const auto& c = std::get<PayloadBayCommand>(m);
      if (!handle_payload_gate(ve, cucs, c.station, k, true)) return false;
      if (!named(c.doors)) return bad_value(ve, cucs, k);
      return vehicle_result(ve, cucs, v.command_payload_bay(c), k);
    }
    case MessageKind::StoresManagementCommand: {
      const auto& c = std::get<StoresManagementCommand>(m);
      if (!handle_payload_gate(ve, cucs, c.station, k, false, true)) return false;
      if (!named(c.release)) return bad_value(ve, cucs, k);
      return vehicle_result(ve, cucs, v.command_stores(c), k);
    }
    case MessageKind::TargetDesignationCommand: {
      const auto& c = std::get<TargetDesignationCommand>(m);
      if (!handle_payload_gate(ve, cucs, c.station, k)) return false;
      return vehicle_result(ve, cucs, v.designate_target(c), k);
    }
    case MessageKind::FollowTheLeadCommand: {
      const auto& c = std::get<FollowTheLeadCommand>(m);
      if (!gate(ve, cucs, 4, k)) return false;
      if (!finite_all({c.behind_m, c.right_m, c.above_m})) return bad_value(ve, cucs, k);
      return vehicle_result(ve, cucs, v.command_follow(c), k);
    }
    case MessageKind::MissionUploadCommand:
      return handle_mission_command(ve, cucs, std::get<MissionUploadCommand>(m));
    case MessageKind::AvRoute:
      return handle_mission_item(ve, cucs, std::get<AvRoute>(m), k);
    case MessageKind::PositionWaypoint:
      return handle_mission_item(ve, cucs, std::get<PositionWaypoint>(m), k);
    case MessageKind::LoiterWaypoint:
      return handle_mission_item(ve, cucs, std::get<LoiterWaypoint>(m), k);
    case MessageKind::PayloadActionWaypoint:
      return handle_mission_item(ve, cucs, std::get<PayloadActionWaypoint>(m), k);
    case MessageKind::AirframeActionWaypoint:
      return handle_mission_item(ve, cucs, std::get<AirframeActionWaypoint>(m), k);
    case MessageKind::VehicleSpecificWaypoint:
      return handle_mission_item(ve, cucs, std::get<VehicleSpecificWaypoint>(m), k);
    case MessageKind::SubsystemStatusRequest: {
      if (!gate(ve, cucs, 2, k)) return false;
      const std::uint32_t want = std::get<SubsystemStatusRequest>(m).subsystem;
      bool found = false;
      for (const auto& r : v.subsystem_reports()) {
        if (want == kBroadcastId || static_cast<std::uint32_t>(r.subsystem_id) == want) {
          emit_to_cucs(cucs, ve.identity.vehicle_id, r);
          found = true;
        }
      }
      if (!found) {
        if (want > 255) return bad_value(ve, cucs, k);
        SubsystemStatusReport none;
        none.subsystem_id = static_cast<SubsystemId>(want);
        none.state = SubsystemState::NoStatus;
        emit_to_cucs(cucs, ve.identity.vehicle_id, none);
      }
      return true;
    }
    case MessageKind::FieldConfigurationRequest:
      return handle_field_request(ve, cucs, std::get<FieldConfigurationRequest>(m));
    case MessageKind::MessageAcknowledgement:
      return true;  // a CUCS acknowledging one of ours: nothing to do
    case MessageKind::MessageAcknowledgeConfiguration: {
      Session* s = gate(ve, cucs, 2, k);
      if (!s) return false;
      const std::uint32_t t = std::get<MessageAcknowledgeConfiguration>(m).message_type;
      if (t == 0) {
        s->ack_types.clear();
      } else if (kind_from_edition25_type(t)) {
        s->ack_types.insert(t);
      } else {
        return bad_value(ve, cucs, k);
      }
      return true;
    }
    case MessageKind::ScheduleMessageUpdateCommand: {
      Session* s = gate(ve, cucs, 2, k);
      if (!s) return false;
      const auto& c = std::get<ScheduleMessageUpdateCommand>(m);
      if (!schedulable(c.requested_message_type) || !std::isfinite(c.frequency_hz) ||
          c.frequency_hz < 0.0 || c.frequency_hz > cfg.max_rate_hz) {
        return bad_value(ve, cucs, k);
      }
      s->rates_hz[c.requested_message_type] = c.frequency_hz;
      s->next_due_s[c.requested_message_type] = now_s;
      schedule_dirty = true;
      return true;
    }
    case MessageKind::GenericInformationRequest: {
      const auto& c = std::get<GenericInformationRequest>(m);
      if (c.requested_message_type == 0) return true;  // keep-alive
      if (!gate(ve, cucs, 2, k)) return false;
      if (!requestable(c.requested_message_type)) return bad_value(ve, cucs, k);
      send_status(ve, cucs, c.requested_message_type);
      return true;
    }
    default:
      drop(DropReason::NotHandled, cucs, from, to_string(k));
      (void)h;
      return false;
  }
}

void Vsm::Impl::handle_frame(const Header& h, const Message& m, const Endpoint& from) {
  const MessageKind k = kind_of(m);
  const std::uint32_t cucs = h.cucs_id;
  if (message_info(k).direction == Direction::VehicleToCucs) {
    drop(DropReason::WrongDirection, cucs, from, to_string(k));
    return;
  }
  if (cucs == kBroadcastId || cucs == 0) {
    drop(DropReason::BroadcastSender, cucs, from, to_string(k));
    return;
  }
  const bool discovery = k == MessageKind::CucsAuthorisationRequest && h.vehicle_id == kBroadcastId;
  VehicleEntry* ve = nullptr;
  if (!discovery) {
    auto it = vehicles.find(h.vehicle_id);
    if (it == vehicles.end()) {
      drop(DropReason::UnknownVehicle, cucs, from, to_string(k));
      return;
    }
    ve = &it->second;
  } else {
    const auto& req = std::get<CucsAuthorisationRequest>(m);
    if (req.vsm_id != cfg.vsm_id && req.vsm_id != kBroadcastId) {
      drop(DropReason::WrongVsmId, cucs, from, "discovery names another VSM");
      return;
    }
  }
  auto b = bindings.find(cucs);
  if (b != bindings.end() && b->second.at != from) {
    // Restart policy (VsmConfig::restart_from_same_host): an authorisation request from the
    // bound IPv4 address on another port is the same CUCS restarted without releasing.
    const bool restart = cfg.restart_from_same_host && !b->second.permanent &&
                         k == MessageKind::CucsAuthorisationRequest && from.address == b->second.at.address;
    if (!restart && now_s - b->second.last_heard_s <= cfg.cucs_timeout_s) {
      drop(DropReason::SpoofedSource, cucs, from, to_string(k));
      return;
    }
    if (restart) {
      ++stats.cucs_restarts;
      internal::logger().info("vsm: CUCS 0x{:08X} restarted: {} replaces {}", cucs, from.to_string(),
                              b->second.at.to_string());
    }
    end_cucs(cucs, b->second.last_heard_s);  // expired or restarted: start afresh
    erase_binding(b);
    b = bindings.end();
  }
  if (b == bindings.end()) {
    if (bindings.size() >= cfg.max_cucs) {
      drop(DropReason::TooManyCucs, cucs, from, to_string(k));
      return;
    }
    if (pending >= cfg.max_pending_cucs) {
      drop(DropReason::TooManyPending, cucs, from, to_string(k));
      return;
    }
    Binding nb;
    nb.at = from;
    nb.first_heard_s = now_s;
    b = bindings.emplace(cucs, nb).first;
    ++pending;
  }
  Binding& bound = b->second;
  bound.last_heard_s = now_s;
  // The datagram counts (and earns its bytes) once, whatever the number of its frames.
  if (std::find(rx_credited.begin(), rx_credited.end(), cucs) == rx_credited.end()) {
    rx_credited.push_back(cucs);
    ++bound.datagrams;
    if (!bound.established && !bound.permanent) {
      bound.credit_bytes += static_cast<std::int64_t>(rx_bytes);
    }
    maybe_establish(cucs, bound);
  }

  if (discovery) {
    ++stats.frames_accepted;
    // A pending CUCS gets the #20s its budget pays for, the next ones at its next request.
    const bool budgeted = !bound.established && !bound.permanent;
    const std::size_t n = vehicles.size();
    std::size_t start = budgeted ? bound.discovery_next % std::max<std::size_t>(n, 1) : 0;
    std::size_t i = 0;
    auto v = vehicles.begin();
    std::advance(v, static_cast<std::ptrdiff_t>(start));
    for (; i < n; ++i, ++v) {
      if (v == vehicles.end()) v = vehicles.begin();
      if (offered_levels(v->second, cucs).mask() == 0) continue;
      const std::uint64_t withheld = stats.frames_withheld;
      emit(reply_endpoint(from), v->first, cucs, vehicle_id_message(v->second), &bound);
      if (stats.frames_withheld != withheld) break;
    }
    if (budgeted) bound.discovery_next = (start + i) % std::max<std::size_t>(n, 1);
    return;
  }
  if (mission_kind(k)) {
    // A duplicated or late mission datagram would re-run an exchange the CUCS has moved past
    // (a second Load of half a plan): dropped, for a CUCS whose instance IDs count up.
    const std::size_t i = m.index();
    std::uint8_t& st = bound.rx_state[i];
    std::uint32_t& last = bound.rx_instance[i];
    if (st == 2 && h.instance_id <= last) {
      drop(DropReason::Replayed, cucs, from, to_string(k));
      return;
    }
    if (st == 1 && h.instance_id > last) st = 2;
    if (st == 0) st = 1;
    if (st == 1 || h.instance_id > last) last = h.instance_id;
  }
  if (!dispatch(*ve, cucs, h, m, from)) return;
  ++stats.frames_accepted;
  const std::uint32_t type = message_info(k).edition25_type;
  auto s = ve->sessions.find(cucs);
  const bool configured = s != ve->sessions.end() && s->second.ack_types.count(type) != 0;
  if (h.ack_requested || configured) {
    MessageAcknowledgement a;
    a.vsm_id = cfg.vsm_id;
    a.data_link_id = cfg.data_link_id;
    a.original_time_s = h.time_s;
    a.original_instance_id = h.instance_id;
    a.original_message_type = type;
    emit_to_cucs(cucs, ve->identity.vehicle_id, a);
  }
}

void Vsm::Impl::handle_datagram(std::span<const std::uint8_t> d, const Endpoint& from, double now) {
  now_s = now;
  ++stats.datagrams_in;
  stats.bytes_in += d.size();
  if (!admit_source(from)) {
    drop(DropReason::RateLimited, 0, from, "datagram rate of a source that is not established");
    return;
  }
  rx_bytes = d.size();
  rx_credited.clear();
  codec->decode_datagram(d, rx_header, rx_message,
                         [&](const FrameResult& r, const Header& h, const Message& m) {
                           if (!r.ok()) {
                             drop(DropReason::Malformed, 0, from, to_string(r.reason));
                             return;
                           }
                           handle_frame(h, m, from);
                         });
  flush_all();
  release_idle_bindings();
}

// Restart policy: a CUCS that has relinquished every level of every vehicle (a Relinquish
// with no level, as avsim-cucs sends on exit) frees its address binding, so that the same
// CUCS ID may come back at once from another address (a restarted avsim-cucs on a new port)
// instead of being dropped as SpoofedSource until cucs_timeout_s. Only a datagram from the
// bound address can relinquish, so the guard against other addresses is unchanged while a
// session lives.
void Vsm::Impl::release_idle_bindings() {
  for (const std::uint32_t cucs : releasing) {
    bool idle = true;
    for (const auto& [id, v] : vehicles) idle = idle && v.sessions.count(cucs) == 0;
    auto b = bindings.find(cucs);
    if (idle && b != bindings.end() && !b->second.permanent) erase_binding(b);
  }
  releasing.clear();
}

}  // namespace vsm
