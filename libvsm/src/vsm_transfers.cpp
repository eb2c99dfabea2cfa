// The VSM's transfers: mission upload and download, field configuration.
#include "vsm_impl.hpp"

namespace vsm {

void Vsm::Impl::mission_status(VehicleEntry& ve, std::uint32_t cucs, MissionTransferStatus st,
                    std::uint8_t percent) {
  MissionUploadDownloadStatus m;
  m.status = st;
  m.percent_complete = percent;
  emit_to_cucs(cucs, ve.identity.vehicle_id, m);
}

void Vsm::Impl::abort_upload(VehicleEntry& ve, std::uint32_t cucs) {
  ve.incoming = Mission{};
  ve.upload_failed = true;
  mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
}

bool Vsm::Impl::handle_mission_item(VehicleEntry& ve, std::uint32_t cucs, const MissionItem& item,
                         MessageKind k) {
  if (!gate(ve, cucs, 4, k)) return false;
  if (ve.upload_failed) return false;  // already aborted and reported
  std::string why;
  if (!validate_mission_item(item, &why)) {
    refuse(ve, cucs, RefusalReason::MissionInvalid, k);
    refusal_alert(ve, cucs, 4400, std::string("MISSION ITEM REFUSED: ") + why);
    std::uint64_t more = 0;
    if (mission_log.allow(now_s, cfg.log_interval_s, &more)) {
      internal::logger().warn("vsm: upload to vehicle 0x{:08X} aborted: {} {}{}",
                              ve.identity.vehicle_id, to_string(k), why, and_more(more));
    } else {
      ++stats.log_lines_suppressed;
    }
    abort_upload(ve, cucs);
    return false;
  }
  if (const auto* lw = std::get_if<LoiterWaypoint>(&item);
      lw && !ve.caps.supports(lw->loiter_type)) {
    refuse_unsupported(ve, cucs, k, 4300 + static_cast<int>(lw->loiter_type),
                       std::string("LOITER ") + to_string(lw->loiter_type));
    abort_upload(ve, cucs);
    return false;
  }
  if (ve.incoming.items.size() >= cfg.max_mission_items) {
    refuse(ve, cucs, RefusalReason::MissionBufferFull, k);
    refusal_alert(ve, cucs, 4403, "MISSION BUFFER FULL: " + std::to_string(cfg.max_mission_items) +
                                      " ITEMS");
    abort_upload(ve, cucs);
    return false;
  }
  ve.incoming.items.push_back(item);
  return true;
}

void Vsm::Impl::queue_download(VehicleEntry& ve, Session& s, std::uint32_t cucs,
                    const std::vector<MissionItem>& items) {
  s.download_queue.clear();
  for (const auto& item : items) {
    std::visit([&](const auto& m) { s.download_queue.emplace_back(m); }, item);
  }
  s.download_total = items.size();
  s.download_sent = 0;
  s.download_active = true;
  schedule_dirty = true;
  mission_status(ve, cucs, MissionTransferStatus::InProgress, 0);
}

bool Vsm::Impl::handle_mission_command(VehicleEntry& ve, std::uint32_t cucs, const MissionUploadCommand& c) {
  const MessageKind k = MessageKind::MissionUploadCommand;
  if (!named(c.mission_plan_mode) || c.mission_plan_mode == MissionPlanMode::Unused) {
    return bad_value(ve, cucs, k);
  }
  switch (c.mission_plan_mode) {
    case MissionPlanMode::ClearMission: {
      if (!gate(ve, cucs, 4, k)) return false;
      ve.incoming = Mission{};
      ve.upload_failed = false;
      const bool ok = vehicle_result(ve, cucs, ve.vehicle->clear_mission(), k);
      mission_status(ve, cucs, ok ? MissionTransferStatus::Complete : MissionTransferStatus::Aborted,
                     ok ? 100 : 0);
      return ok;
    }
    case MissionPlanMode::LoadMission: {
      if (!gate(ve, cucs, 4, k)) return false;
      if (ve.upload_failed) {  // the end of an upload already aborted: say so again
        ve.upload_failed = false;
        mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
        return false;
      }
      if (ve.incoming.items.empty()) {
        refuse(ve, cucs, RefusalReason::NothingToLoad, k);
        refusal_alert(ve, cucs, 4402, "MISSION REFUSED: NO ITEMS TO LOAD");
        abort_upload(ve, cucs);
        return false;
      }
      Mission plan = std::move(ve.incoming);
      ve.incoming = Mission{};
      plan.mission_id = c.mission_id;
      std::string why;
      const bool has_route = std::any_of(plan.items.begin(), plan.items.end(), [](const MissionItem& i) {
        return std::holds_alternative<AvRoute>(i);
      });
      if (plan.validate(&why) && !has_route) {
        why = "no AV Route (#801): nothing names the route's initial waypoint";
      }
      if (!why.empty()) {
        refuse(ve, cucs, RefusalReason::MissionInvalid, k);
        std::uint64_t more = 0;
        if (mission_log.allow(now_s, cfg.log_interval_s, &more)) {
          internal::logger().warn("vsm: mission for vehicle 0x{:08X} refused: {}{}",
                                  ve.identity.vehicle_id, why, and_more(more));
        } else {
          ++stats.log_lines_suppressed;
        }
        refusal_alert(ve, cucs, 4400, "MISSION REFUSED: " + why);
        mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
        return false;
      }
      const bool ok = vehicle_result(ve, cucs, ve.vehicle->load_mission(plan), k);
      if (!ok) refusal_alert(ve, cucs, 4401, "MISSION REFUSED BY THE VEHICLE");
      mission_status(ve, cucs, ok ? MissionTransferStatus::Complete : MissionTransferStatus::Aborted,
                     ok ? 100 : 0);
      return ok;
    }
    case MissionPlanMode::DownloadMission: {
      Session* s = gate(ve, cucs, 2, k);
      if (!s) return false;
      const Mission current = ve.vehicle->current_mission();
      // The Mission ID travels in the Vehicle ID (#20) sent ahead of the items: Ed 2.5 has
      // no Mission ID field in #801-#806 or #900.
      emit_to_cucs(cucs, ve.identity.vehicle_id, vehicle_id_message(ve, &current));
      queue_download(ve, *s, cucs, current.items);
      return true;
    }
    case MissionPlanMode::DownloadSingleWaypoint: {
      Session* s = gate(ve, cucs, 2, k);
      if (!s) return false;
      auto items = ve.vehicle->mission_waypoint(c.waypoint_number);
      if (items.empty()) {
        refuse(ve, cucs, RefusalReason::BadValue, k);
        mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
        return false;
      }
      const Mission current = ve.vehicle->current_mission();
      emit_to_cucs(cucs, ve.identity.vehicle_id, vehicle_id_message(ve, &current));
      queue_download(ve, *s, cucs, items);
      return true;
    }
    case MissionPlanMode::CancelUploadDownload: {
      Session* s = gate(ve, cucs, 2, k);
      if (!s) return false;
      s->download_queue.clear();
      s->download_active = false;
      if (ve.controller && ve.controller->cucs == cucs) {
        ve.incoming = Mission{};
        ve.upload_failed = false;
      }
      mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
      return true;
    }
    default: return bad_value(ve, cucs, k);
  }
}

void Vsm::Impl::queue_field(const VehicleEntry& ve, Session& s, const FieldEntry& e) {
  StationSet station;
  if (e.station > 0) station.add(e.station);
  auto fill = [&](auto& r) {
    r.vsm_id = cfg.vsm_id;
    r.data_link_id = cfg.data_link_id;
    r.station = station;
    r.requested_message = e.message;
    r.requested_field = e.field;
    r.field_supported = true;
    (void)r.help_text.assign(e.help);
  };
  auto limits = [&](auto& l, auto cast) {
    l.max = cast(e.max);
    l.min = cast(e.min);
    l.max_display = cast(e.max_display);
    l.min_display = cast(e.min_display);
    l.min_display_resolution = cast(e.display_resolution);
    l.high_caution = cast(e.high_caution);
    l.high_warning = cast(e.high_warning);
    l.low_caution = cast(e.low_caution);
    l.low_warning = cast(e.low_warning);
  };
  if (e.type == FieldValueType::Integer) {
    FieldConfigurationIntegerResponse r;
    fill(r);
    limits(r.limits, [](double v) { return static_cast<std::int32_t>(v); });
    r.subsystem_id = e.subsystem;
    s.field_queue.emplace_back(r);
  } else if (e.type == FieldValueType::Double) {
    FieldConfigurationDoubleResponse r;
    fill(r);
    limits(r.limits, [](double v) { return v; });
    r.subsystem_id = e.subsystem;
    s.field_queue.emplace_back(r);
  } else {
    for (std::size_t i = 0; i < e.enumerations.size(); ++i) {
      FieldConfigurationEnumeratedResponse r;
      fill(r);
      r.enumeration_count = static_cast<std::uint8_t>(e.enumerations.size());
      r.enumeration_index = static_cast<std::uint8_t>(i);
      (void)r.enumeration_text.assign(e.enumerations[i]);
      s.field_queue.emplace_back(r);
    }
  }
  FieldConfigurationCommand c;
  c.vsm_id = cfg.vsm_id;
  c.data_link_id = cfg.data_link_id;
  c.station = station;
  c.reported_message = e.message;
  c.reported_field = e.field;
  c.field_available = e.available;
  c.enumerated_index_enable = e.type == FieldValueType::Enumerated ? e.enabled_mask : 0;
  s.field_queue.emplace_back(c);
  (void)ve;
}

bool Vsm::Impl::handle_field_request(VehicleEntry& ve, std::uint32_t cucs,
                          const FieldConfigurationRequest& r) {
  const MessageKind k = MessageKind::FieldConfigurationRequest;
  if (!named(r.request_type)) return bad_value(ve, cucs, k);
  Session* s = gate(ve, cucs, 2, k);
  if (!s) return false;
  schedule_dirty = true;  // answers are queued for poll()
  switch (r.request_type) {
    case FieldConfigurationRequestType::SingleField: {
      const FieldEntry* e = ve.config.fields.find(r.requested_message, r.requested_field);
      if (e) {
        queue_field(ve, *s, *e);
      } else {
        FieldConfigurationIntegerResponse no;
        no.vsm_id = cfg.vsm_id;
        no.data_link_id = cfg.data_link_id;
        no.station = r.station;
        no.requested_message = r.requested_message;
        no.requested_field = r.requested_field;
        no.field_supported = false;
        s->field_queue.emplace_back(no);
      }
      return true;
    }
    case FieldConfigurationRequestType::Loi2:
    case FieldConfigurationRequestType::Loi3:
    case FieldConfigurationRequestType::Loi4:
    case FieldConfigurationRequestType::Loi5: {
      const int loi = static_cast<int>(r.request_type) + 1;
      if (loi == 3) queue_payload_configuration(ve, *s, r.station);
      for (const FieldEntry* e : ve.config.fields.for_loi(loi)) queue_field(ve, *s, *e);
      return true;
    }
    case FieldConfigurationRequestType::DataLink: return true;  // no data-link fields
    case FieldConfigurationRequestType::AbortConfiguration: s->field_queue.clear(); return true;
  }
  return bad_value(ve, cucs, k);
}

// #300 of one station, with the fields the VSM fills.
PayloadConfiguration Vsm::Impl::payload_configuration(const VehicleEntry& ve, const PayloadStation& p) const {
  PayloadConfiguration c = p.configuration;
  c.vsm_id = cfg.vsm_id;
  c.stations_available = StationSet{};
  for (const auto& q : ve.caps.payloads) c.stations_available.add(q.station);
  c.station = StationSet{};
  c.station.add(p.station);
  return c;
}

// The payload configuration of the stations in st (all when empty or broadcast) ahead of the
// LOI 3 field answers: #300 per station, #301 per EO/IR station.
void Vsm::Impl::queue_payload_configuration(const VehicleEntry& ve, Session& s, StationSet st) {
  const bool all = st.bits() == 0 || st.bits() == kBroadcastId;
  for (const auto& p : ve.caps.payloads) {
    if (!all && !st.has(p.station)) continue;
    s.field_queue.emplace_back(payload_configuration(ve, p));
    if (p.is_eo_ir()) {
      EoIrConfiguration c = p.eo_ir;
      c.station = StationSet{};
      c.station.add(p.station);
      s.field_queue.emplace_back(c);
    }
  }
}

}  // namespace vsm
