// The VSM's output: frames to the CUCS, status messages, and the periodic work
// (status schedules, transfers, session time-outs).
#include "vsm_impl.hpp"

namespace vsm {

Endpoint Vsm::Impl::reply_endpoint(const Endpoint& at) const {
  Endpoint e = at;
  if (cfg.reply_port != 0) e.port = cfg.reply_port;
  return e;
}

void Vsm::Impl::flush(const Endpoint& to, std::vector<std::uint8_t>& buf) {
  if (buf.empty()) return;
  if (transport->send(buf, to) == SendResult::Sent) {
    ++stats.datagrams_out;
    stats.bytes_out += buf.size();
  } else {
    ++stats.send_failures;
  }
  buf.clear();
}

// @return the bytes of m's frame (0 when it cannot be encoded).
std::size_t Vsm::Impl::encoded_size(const Message& m) {
  std::array<std::uint8_t, kFrameBytes> frame;
  Header h;
  const EncodeResult r = codec->encode(h, m, frame);
  return r.ok() ? r.size : 0;
}

void Vsm::Impl::flush_all() {
  for (auto& [to, buf] : outbox) flush(to, buf);
}

void Vsm::Impl::emit(const Endpoint& to, std::uint32_t vehicle_id, std::uint32_t cucs_id,
          const Message& m, Binding* budget) {
  std::array<std::uint8_t, kFrameBytes> frame;
  Header h;
  h.time_s = fixed_time_stamp_s ? *fixed_time_stamp_s : now_s;
  h.vehicle_id = vehicle_id;
  h.cucs_id = cucs_id;
  std::uint32_t& counter = budget ? budget->instance[m.index()] : instance[m.index()];
  h.instance_id = counter + 1;
  const EncodeResult r = codec->encode(h, m, frame);
  if (r.status == EncodeStatus::NotInEdition) return;  // e.g. Ed 2-only status on an Ed 3 link
  if (!r.ok()) {
    ++stats.encode_failures;
    internal::logger().debug("vsm: cannot encode {}: {} ({})", to_string(kind_of(m)),
                             to_string(r.status), r.field);
    return;
  }
  if (!pay(budget, r.size)) return;
  ++counter;  // only frames that go out take an instance ID
  auto& buf = outbox[to];
  if (buf.size() + r.size > kMaxDatagramBytes) flush(to, buf);
  buf.insert(buf.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(r.size));
  ++stats.frames_out;
}

void Vsm::Impl::emit_to_cucs(std::uint32_t cucs, std::uint32_t vehicle_id, const Message& m) {
  auto it = bindings.find(cucs);
  if (it == bindings.end()) return;
  emit(reply_endpoint(it->second.at), vehicle_id, cucs, m, &it->second);
}

// @return true when cucs is pending and has no budget left for a frame of `bytes`.
bool Vsm::Impl::starved(std::uint32_t cucs, std::size_t bytes) const {
  auto it = bindings.find(cucs);
  if (it == bindings.end()) return true;
  const Binding& b = it->second;
  return !b.established && !b.permanent && b.credit_bytes < static_cast<std::int64_t>(bytes);
}

bool Vsm::Impl::is_established(std::uint32_t cucs) const {
  auto it = bindings.find(cucs);
  return it != bindings.end() && (it->second.established || it->second.permanent);
}

void Vsm::Impl::send_status(VehicleEntry& ve, std::uint32_t cucs, std::uint32_t type) {
  VehicleInterface& v = *ve.vehicle;
  const std::uint32_t id = ve.identity.vehicle_id;
  switch (type) {
    case 20: emit_to_cucs(cucs, id, vehicle_id_message(ve)); break;
    case 21: {
      const bool ctl = ve.controller && ve.controller->cucs == cucs;
      emit_to_cucs(cucs, id, auth_response(ve, cucs, ctl));
      break;
    }
    case 100: {
      VehicleConfiguration c = v.vehicle_configuration();
      c.vsm_id = cfg.vsm_id;
      emit_to_cucs(cucs, id, c);
      break;
    }
    case 101: emit_to_cucs(cucs, id, v.inertial_states()); break;
    case 102: emit_to_cucs(cucs, id, v.air_and_ground_relative_states()); break;
    case 103: emit_to_cucs(cucs, id, v.body_relative_sensed_states()); break;
    case 104: emit_to_cucs(cucs, id, v.operating_states()); break;
    case 105:
      for (const auto& e : v.engine_states()) emit_to_cucs(cucs, id, e);
      break;
    case 106: emit_to_cucs(cucs, id, v.operating_mode()); break;
    case 107: emit_to_cucs(cucs, id, v.lights_state()); break;
    case 108: emit_to_cucs(cucs, id, v.flight_termination_report()); break;
    case 109: emit_to_cucs(cucs, id, v.mode_preference_report()); break;
    case 110: emit_to_cucs(cucs, id, v.waypoint_states()); break;
    case 300:
    case 301:
    case 302:
    case 304:
    case 308:
      for (const auto& p : ve.caps.payloads) {
        StationSet st;
        st.add(p.station);
        if (type == 300) {
          emit_to_cucs(cucs, id, payload_configuration(ve, p));
        } else if (type == 301) {
          if (!p.is_eo_ir()) continue;
          EoIrConfiguration c = p.eo_ir;
          c.station = st;
          emit_to_cucs(cucs, id, c);
        } else if (type == 302) {
          if (!p.is_eo_ir()) continue;
          EoIrLaserOperatingState c = v.payload_state(p.station);
          c.station = st;
          emit_to_cucs(cucs, id, c);
        } else if (type == 304) {
          if (!p.is_dispensable()) continue;
          StoresManagementStatus c = v.stores_state(p.station);
          c.station = st;
          emit_to_cucs(cucs, id, c);
        } else {
          if (!p.has_door()) continue;
          PayloadBayStatus c = v.payload_bay_state(p.station);
          c.station = st;
          emit_to_cucs(cucs, id, c);
        }
      }
      break;
    case 1101:
      for (const auto& r : v.subsystem_reports()) emit_to_cucs(cucs, id, r);
      break;
    default: break;
  }
}

// current: the vehicle's current mission when the caller has it (else it is asked).
VehicleId Vsm::Impl::vehicle_id_message(const VehicleEntry& ve, const Mission* current) const {
  VehicleId m;
  m.vsm_id = cfg.vsm_id;
  m.vehicle_id_update = ve.identity.vehicle_id;
  m.vehicle_type = ve.identity.vehicle_type;
  m.vehicle_subtype = ve.identity.vehicle_subtype;
  m.owning_id = static_cast<std::uint8_t>(ve.identity.vehicle_id >> 24);
  (void)m.tail_number.assign(ve.identity.tail_number);
  // Mission ID: the current mission's (set by the Load command), else the vehicle's identity.
  const Mission asked = current ? Mission{} : ve.vehicle->current_mission();
  const Mission& cur = current ? *current : asked;
  if (!cur.mission_id.view().empty()) {
    m.mission_id = cur.mission_id;
  } else {
    (void)m.mission_id.assign(ve.identity.mission_id);
  }
  (void)m.atc_call_sign.assign(ve.identity.atc_call_sign);
  m.configuration_checksum = ve.identity.configuration_checksum;
  return m;
}

void Vsm::Impl::pump_transfers(VehicleEntry& ve, std::uint32_t cucs, Session& s) {
  std::size_t budget = cfg.transfer_messages_per_poll;
  while (budget > 0 && !s.field_queue.empty()) {
    emit_to_cucs(cucs, ve.identity.vehicle_id, s.field_queue.front());
    s.field_queue.pop_front();
    --budget;
  }
  if (!s.download_active) return;
  // Each datagram of a download ends with its #900 (In Progress or Complete), whose Message
  // Instance IDs count up by one for this CUCS: a client that sees them all, in order, has
  // every item, in order (items of a lost datagram leave a gap in the #900 IDs).
  auto bit = bindings.find(cucs);
  if (bit == bindings.end()) return;
  const Endpoint to = reply_endpoint(bit->second.at);
  if (auto ob = outbox.find(to); ob != outbox.end()) flush(to, ob->second);
  std::size_t bytes = 0;
  constexpr std::size_t kStatusFrameBytes = 30 + 18 + 4;  // #900
  while (budget > 0 && !s.download_queue.empty()) {
    const std::size_t n = encoded_size(s.download_queue.front());
    if (bytes != 0 && bytes + n + kStatusFrameBytes > kMaxDatagramBytes) break;
    bytes += n;
    emit_to_cucs(cucs, ve.identity.vehicle_id, s.download_queue.front());
    s.download_queue.pop_front();
    ++s.download_sent;
    --budget;
  }
  if (s.download_queue.empty()) {
    s.download_active = false;
    mission_status(ve, cucs, MissionTransferStatus::Complete, 100);
  } else {
    mission_status(ve, cucs, MissionTransferStatus::InProgress,
                   static_cast<std::uint8_t>(100 * s.download_sent / s.download_total));
  }
  if (auto ob = outbox.find(to); ob != outbox.end()) flush(to, ob->second);
}

void Vsm::Impl::poll(double now) {
  now_s = now;
  // Timeouts first: a silent CUCS must not keep control through this poll.
  std::vector<std::pair<std::uint32_t, double>> expired;
  for (const auto& [cucs, b] : bindings) {
    if (!b.permanent && now_s - b.last_heard_s > cfg.cucs_timeout_s) {
      expired.emplace_back(cucs, b.last_heard_s);
    }
  }
  for (const auto& [cucs, heard] : expired) {
    end_cucs(cucs, heard);
    if (auto b = bindings.find(cucs); b != bindings.end()) erase_binding(b);
  }
  // Pending CUCS become established with time as well as with datagrams.
  if (pending != 0) {
    for (auto& [cucs, b] : bindings) maybe_establish(cucs, b);
  }
  // Alerts go out as soon as the vehicle raises them.
  for (auto& [id, ve] : vehicles) {
    ve.alerts.clear();
    ve.vehicle->take_subsystem_alerts(ve.alerts);
    if (ve.alerts.empty()) continue;
    for (auto& [cucs, s] : ve.sessions) {
      if (!s.granted.has(2)) continue;
      for (const auto& a : ve.alerts) emit_to_cucs(cucs, id, a);
    }
  }
  // Scheduled work (transfers, periodic status): scan the sessions only when something is
  // due or the schedule changed, and remember the earliest due time for next_deadline().
  if (schedule_dirty || now_s + 1e-9 >= next_work_s) {
    schedule_dirty = false;
    double next = std::numeric_limits<double>::infinity();
    // A budget splits a burst of due messages over several polls, so that a loop receives
    // (and acts on) datagrams in between instead of after the whole burst.
    std::size_t budget = cfg.status_messages_per_poll == 0
                             ? std::numeric_limits<std::size_t>::max()
                             : cfg.status_messages_per_poll;
    for (auto& [id, ve] : vehicles) {
      for (auto& [cucs, s] : ve.sessions) {
        if (!s.granted.has(2)) continue;
        auto bit = bindings.find(cucs);
        if (bit == bindings.end()) continue;
        const Binding& bd = bit->second;
        const bool trusted = bd.established || bd.permanent;
        // Transfers wait until the CUCS is established (they are many frames).
        if (trusted) {
          pump_transfers(ve, cucs, s);
          if (!s.field_queue.empty() || s.download_active) next = now_s;  // more to pump
        }
        // Status only to a CUCS that keeps its session alive.
        const bool quiet = !bd.permanent &&
                           now_s - bd.last_heard_s > std::min(cfg.status_silence_s,
                                                              cfg.cucs_timeout_s);
        for (auto& [type, hz] : s.rates_hz) {
          if (hz <= 0.0) continue;
          double& due = s.next_due_s[type];
          if (now_s + 1e-9 >= due) {
            if (budget == 0) {  // still due: the next poll sends it
              next = now_s;
              continue;
            }
            --budget;
            // A pending CUCS without budget or a quiet one: skip this report (not queued).
            if (quiet) {
              // not sent: the CUCS stopped keeping its session alive
            } else if (starved(cucs, 48)) {
              ++stats.frames_withheld;
            } else {
              send_status(ve, cucs, type);
            }
            due += 1.0 / hz;
            if (due <= now_s) due = now_s + 1.0 / hz;
          }
          next = std::min(next, due);
        }
      }
    }
    next_work_s = next;
  }
  flush_all();
}

double Vsm::Impl::next_deadline() const {
  double t = schedule_dirty ? now_s : next_work_s;
  for (const auto& [cucs, b] : bindings) {
    // poll() ends a session once now - last_heard > timeout: a hair after this instant.
    if (!b.permanent) t = std::min(t, b.last_heard_s + cfg.cucs_timeout_s + 1e-6);
  }
  return t;
}

}  // namespace vsm
