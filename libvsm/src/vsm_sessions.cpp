// The VSM's sessions: CUCS bindings and byte budgets, drop and refusal accounting,
// sessions, levels of interoperability and control, and the gate every command passes.
#include "vsm_impl.hpp"

namespace vsm {

void Vsm::Impl::erase_binding(std::map<std::uint32_t, Binding>::iterator b) {
  if (b->second.established) {
    auto e = established_at.find(b->second.at);
    if (e != established_at.end() && e->second == b->first) established_at.erase(e);
  } else if (!b->second.permanent) {
    --pending;
  }
  bindings.erase(b);
}

void Vsm::Impl::maybe_establish(std::uint32_t cucs, Binding& b) {
  if (b.established || b.permanent) return;
  if (b.datagrams < cfg.establish_datagrams || now_s - b.first_heard_s < cfg.establish_s) return;
  b.established = true;
  b.credit_bytes = 0;
  --pending;
  established_at[b.at] = cucs;
  schedule_dirty = true;  // transfers held for it may go now
}

// @return true when a frame of `bytes` may go to b now (and pays for it when b is pending).
bool Vsm::Impl::pay(Binding* b, std::size_t bytes) {
  if (!b || b->established || b->permanent) return true;
  if (b->credit_bytes < static_cast<std::int64_t>(bytes)) {
    ++stats.frames_withheld;
    std::uint64_t more = 0;
    if (withheld_log.allow(now_s, cfg.log_interval_s, &more)) {
      internal::logger().info("vsm: reply of {} bytes withheld from pending CUCS at {}: its "
                              "byte budget is {}{}",
                              bytes, b->at.to_string(), b->credit_bytes, and_more(more));
    } else {
      ++stats.log_lines_suppressed;
    }
    return false;
  }
  b->credit_bytes -= static_cast<std::int64_t>(bytes);
  return true;
}

// The rate limits for a datagram from a source that is not an established CUCS.
bool Vsm::Impl::admit_source(const Endpoint& from) {
  if (established_at.count(from) != 0) return true;
  auto it = sources.find(from);
  if (it == sources.end()) {
    if (sources.size() >= cfg.max_sources) {
      // Forget the sources whose bucket has refilled (idle ones); they start full again.
      const double refill_s = cfg.source_burst / cfg.source_rate_hz;
      for (auto s = sources.begin(); s != sources.end();) {
        s = now_s - s->second.last_s >= refill_s ? sources.erase(s) : std::next(s);
      }
      if (sources.size() >= cfg.max_sources) return false;
    }
    it = sources.emplace(from, Bucket{cfg.source_burst, now_s}).first;
  }
  if (!global_bucket.take(now_s, cfg.global_rate_hz, cfg.global_burst)) return false;
  return it->second.take(now_s, cfg.source_rate_hz, cfg.source_burst);
}

void Vsm::Impl::drop(DropReason r, std::uint32_t cucs, const Endpoint& from, const char* detail) {
  const auto i = static_cast<std::size_t>(r);
  ++stats.dropped[i];
  ++drop_unlogged[i];
  if (now_s - drop_logged_s[i] >= cfg.log_interval_s) {
    internal::logger().warn("vsm: dropped input ({}: {}) from {} CUCS 0x{:08X}; {} such drop(s) "
                            "since the last report",
                            to_string(r), detail, from.to_string(), cucs, drop_unlogged[i]);
    drop_logged_s[i] = now_s;
    drop_unlogged[i] = 0;
  } else {
    ++stats.log_lines_suppressed;
  }
}

void Vsm::Impl::refuse(VehicleEntry& ve, std::uint32_t cucs, RefusalReason r, MessageKind k) {
  const auto i = static_cast<std::size_t>(r);
  ++stats.refused[i];
  if (auto b = bindings.find(cucs); b != bindings.end()) ++b->second.refused[i];
  auto s = ve.sessions.find(cucs);
  if (s != ve.sessions.end()) ++s->second.refused[i];
  ++refusal_unlogged[i];
  if (now_s - refusal_logged_s[i] >= cfg.log_interval_s) {
    internal::logger().warn("vsm: refused {} from CUCS 0x{:08X} for vehicle 0x{:08X}: {}; {} "
                            "such refusal(s) since the last report",
                            to_string(k), cucs, ve.identity.vehicle_id, to_string(r),
                            refusal_unlogged[i]);
    refusal_logged_s[i] = now_s;
    refusal_unlogged[i] = 0;
  } else {
    ++stats.log_lines_suppressed;
  }
}

LoiSet Vsm::Impl::offered_levels(const VehicleEntry& ve, std::uint32_t cucs) const {
  LoiSet levels = ve.caps.levels;
  if (!ve.config.authorised_cucs.empty()) {
    auto it = ve.config.authorised_cucs.find(cucs);
    if (it == ve.config.authorised_cucs.end()) return LoiSet{};
    levels = LoiSet::from_mask(static_cast<std::uint8_t>(levels.mask() & it->second.mask()));
  }
  if (ve.caps.payloads.empty()) {
    levels = LoiSet::from_mask(static_cast<std::uint8_t>(levels.mask() & ~(1u << 3)));
  }
  return levels;
}

Session& Vsm::Impl::open_session(VehicleEntry& ve, std::uint32_t cucs) {
  auto [it, fresh] = ve.sessions.try_emplace(cucs);
  schedule_dirty = true;
  if (fresh) {
    ++sessions_open;
    for (const auto& [type, hz] : ve.config.status_rates_hz) {
      it->second.rates_hz[type] = hz;
      it->second.next_due_s[type] = now_s;
    }
  }
  return it->second;
}

StationSet Vsm::Impl::stations_of(const VehicleEntry& ve, std::uint32_t cucs) const {
  StationSet s;
  for (const auto& [station, h] : ve.stations) {
    if (h.cucs == cucs) s.add(station);
  }
  return s;
}

void Vsm::Impl::recompute_grant(VehicleEntry& ve, std::uint32_t cucs, Session& s, bool monitor) {
  schedule_dirty = true;
  LoiSet g;
  if (monitor) g.add(2);
  if (stations_of(ve, cucs).bits() != 0) g.add(3);
  if (ve.controller && ve.controller->cucs == cucs) {
    g.add(4);
    if (s.vehicle_loi == 5) g.add(5);
  } else {
    s.vehicle_loi = 0;
  }
  s.granted = g;
}

VsmAuthorisationResponse Vsm::Impl::auth_response(const VehicleEntry& ve, std::uint32_t cucs,
                                       bool in_control) const {
  VsmAuthorisationResponse r;
  r.vsm_id = cfg.vsm_id;
  r.data_link_id = cfg.data_link_id;
  r.loi_authorised = offered_levels(ve, cucs);
  auto s = ve.sessions.find(cucs);
  if (s != ve.sessions.end()) r.loi_granted = s->second.granted;
  r.controlled_station = stations_of(ve, cucs);
  r.controlled_station_mode = in_control ? ControlStatus::InControl : ControlStatus::NotInControl;
  r.vehicle_type = ve.identity.vehicle_type;
  r.vehicle_subtype = ve.identity.vehicle_subtype;
  return r;
}

// Take an exclusive control. @return true when cucs holds it afterwards.
bool Vsm::Impl::take(std::optional<Holder>& holder, std::uint32_t cucs, bool override_mode,
                 std::optional<std::uint32_t>& lost_by) {
  if (!holder || holder->cucs == cucs) {
    holder = Holder{cucs, override_mode};
    return true;
  }
  if (override_mode && !holder->by_override) {
    lost_by = holder->cucs;
    holder = Holder{cucs, true};
    return true;
  }
  return false;
}

void Vsm::Impl::notify_lost(VehicleEntry& ve, std::uint32_t loser) {
  auto s = ve.sessions.find(loser);
  if (s == ve.sessions.end()) return;
  recompute_grant(ve, loser, s->second, s->second.granted.has(2));
  emit_to_cucs(loser, ve.identity.vehicle_id, auth_response(ve, loser, false));
}

void Vsm::Impl::release_vehicle(VehicleEntry& ve, std::uint32_t cucs) {
  if (ve.controller && ve.controller->cucs == cucs) {
    ve.controller.reset();
    ve.incoming = Mission{};
    ve.upload_failed = false;
  }
}

bool Vsm::Impl::handle_authorisation(VehicleEntry& ve, std::uint32_t cucs,
                          const CucsAuthorisationRequest& req, const Endpoint& from) {
  const MessageKind kind = MessageKind::CucsAuthorisationRequest;
  if (req.vsm_id != cfg.vsm_id && req.vsm_id != kBroadcastId) {
    drop(DropReason::WrongVsmId, cucs, from, "authorisation request names another VSM");
    return false;
  }
  if (!named(req.controlled_station_mode)) {
    refuse(ve, cucs, RefusalReason::BadValue, kind);
    return false;
  }
  const LoiSet offered = offered_levels(ve, cucs);
  if (offered.mask() == 0) {
    refuse(ve, cucs, RefusalReason::NotAuthorised, kind);
    emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
    return false;
  }
  const LoiSet requested = req.requested_loi;
  if ((requested.mask() & ~offered.mask()) != 0) {
    refuse(ve, cucs, RefusalReason::NotAuthorised, kind);
  }
  const LoiSet want = LoiSet::from_mask(static_cast<std::uint8_t>(requested.mask() & offered.mask()));
  const bool wants_vehicle = want.has(4) || want.has(5);
  bool in_control = false;

  if (req.controlled_station_mode == ControlledStationMode::Relinquish) {
    auto it = ve.sessions.find(cucs);
    if (it == ve.sessions.end()) {
      emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
      return true;
    }
    const bool no_level = requested.mask() == 0;
    if (no_level || requested.has(4) || requested.has(5)) release_vehicle(ve, cucs);
    if (no_level || requested.has(3)) {
      for (auto s = ve.stations.begin(); s != ve.stations.end();) {
        const bool named_station =
            req.controlled_station.bits() == 0 || req.controlled_station.bits() == kBroadcastId ||
            req.controlled_station.has(s->first);
        if (s->second.cucs == cucs && (no_level || named_station)) {
          s = ve.stations.erase(s);
        } else {
          ++s;
        }
      }
    }
    if (no_level) {
      it->second.granted = LoiSet{};
      emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
      close_session(ve, it);
      releasing.push_back(cucs);  // its binding may be freed at the end of this datagram
      return true;
    }
    recompute_grant(ve, cucs, it->second, true);
    emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
    return true;
  }

  const bool override_mode = req.controlled_station_mode == ControlledStationMode::OverrideControl;
  if (ve.sessions.count(cucs) == 0 && sessions_open >= cfg.max_sessions) {
    refuse(ve, cucs, RefusalReason::SessionLimit, kind);
    emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
    return false;
  }
  Session& s = open_session(ve, cucs);
  bool denied = false;
  if (wants_vehicle) {
    std::optional<std::uint32_t> lost_by;
    if (take(ve.controller, cucs, override_mode, lost_by)) {
      s.vehicle_loi = want.has(5) ? 5 : 4;
      in_control = true;
      if (lost_by) {
        ve.incoming = Mission{};
        ve.upload_failed = false;
        notify_lost(ve, *lost_by);
      }
    } else {
      denied = true;
    }
  }
  if (want.has(3)) {
    bool all_taken = true;
    bool any_named = false;
    for (const auto& p : ve.caps.payloads) {
      if (!req.controlled_station.has(p.station)) continue;
      any_named = true;
      std::optional<Holder> h;
      if (auto f = ve.stations.find(p.station); f != ve.stations.end()) h = f->second;
      std::optional<std::uint32_t> lost_by;
      if (take(h, cucs, override_mode, lost_by)) {
        ve.stations[p.station] = *h;
        if (lost_by) notify_lost(ve, *lost_by);
      } else {
        all_taken = false;
      }
    }
    if (!any_named || !all_taken) denied = true;
    if (!wants_vehicle) in_control = any_named && all_taken;
  }
  if (denied) refuse(ve, cucs, RefusalReason::ControlDenied, kind);
  recompute_grant(ve, cucs, s, want.mask() != 0);
  if (s.granted.mask() == 0) {
    emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, false));
    close_session(ve, ve.sessions.find(cucs));
    return !denied;
  }
  emit_to_cucs(cucs, ve.identity.vehicle_id, auth_response(ve, cucs, in_control));
  return !denied;
}

void Vsm::Impl::close_session(VehicleEntry& ve, std::map<std::uint32_t, Session>::iterator it) {
  if (it == ve.sessions.end()) return;
  ve.sessions.erase(it);
  --sessions_open;
  schedule_dirty = true;
}

void Vsm::Impl::end_cucs(std::uint32_t cucs, double last_heard_s) {
  for (auto& [id, ve] : vehicles) {
    auto it = ve.sessions.find(cucs);
    if (it == ve.sessions.end()) continue;
    LinkLossEvent ev;
    ev.cucs_id = cucs;
    ev.last_heard_s = last_heard_s;
    ev.detected_s = now_s;
    ev.had_vehicle_control = ve.controller && ve.controller->cucs == cucs;
    ev.stations_lost = stations_of(ve, cucs);
    release_vehicle(ve, cucs);
    for (auto s = ve.stations.begin(); s != ve.stations.end();) {
      s = s->second.cucs == cucs ? ve.stations.erase(s) : std::next(s);
    }
    close_session(ve, it);
    ++stats.link_losses;
    std::uint64_t more = 0;
    // A line for every session that had control; the others share the rate limit.
    if (ev.had_vehicle_control || session_end_log.allow(now_s, cfg.log_interval_s, &more)) {
      internal::logger().warn("vsm: CUCS 0x{:08X} silent for {:.1f} s: session with vehicle "
                              "0x{:08X} ended{}{}",
                              cucs, now_s - last_heard_s, id,
                              ev.had_vehicle_control ? " (it had control)" : "", and_more(more));
    } else {
      ++stats.log_lines_suppressed;
    }
    ve.vehicle->on_link_loss(ev);
  }
}

// @return the session when cucs may send a message needing `loi`, else counts a refusal.
Session* Vsm::Impl::gate(VehicleEntry& ve, std::uint32_t cucs, int loi, MessageKind k) {
  auto it = ve.sessions.find(cucs);
  if (it == ve.sessions.end() || it->second.granted.mask() == 0) {
    refuse(ve, cucs, RefusalReason::NoSession, k);
    return nullptr;
  }
  Session& s = it->second;
  if (loi >= 4) {
    if (!ve.controller || ve.controller->cucs != cucs) {
      refuse(ve, cucs, RefusalReason::NotInControl, k);
      return nullptr;
    }
    if (s.vehicle_loi < loi) {
      refuse(ve, cucs, RefusalReason::InsufficientLoi, k);
      return nullptr;
    }
  } else if (loi == 3) {
    if (!s.granted.has(3)) {
      refuse(ve, cucs, RefusalReason::InsufficientLoi, k);
      return nullptr;
    }
  } else if (!s.granted.has(2)) {
    refuse(ve, cucs, RefusalReason::InsufficientLoi, k);
    return nullptr;
  }
  return &s;
}

bool Vsm::Impl::vehicle_result(VehicleEntry& ve, std::uint32_t cucs, CommandResult r, MessageKind k) {
  ++stats.commands_to_vehicle;
  if (r == CommandResult::Accepted) return true;
  refuse(ve, cucs,
         r == CommandResult::Unsupported ? RefusalReason::VehicleUnsupported
                                         : RefusalReason::VehicleRejected,
         k);
  return false;
}

bool Vsm::Impl::bad_value(VehicleEntry& ve, std::uint32_t cucs, MessageKind k) {
  refuse(ve, cucs, RefusalReason::BadValue, k);
  return false;
}

}  // namespace vsm
