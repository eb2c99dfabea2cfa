// The VSM core: authorisation, command gating, missions, field configuration, status.
#include "vsm/vsm.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <numbers>
#include <cstdio>
#include <set>
#include <utility>
#include <vector>

#include "log_impl.hpp"
#include "vsm/error.hpp"

namespace vsm {
namespace {

constexpr std::size_t kFrameBytes = 640;  // > largest Ed 2.5 frame (30 + 538 + 4)

std::string fmt_hex(std::uint32_t v) {
  char b[12];
  std::snprintf(b, sizeof b, "%08X", v);
  return b;
}

template <class E>
bool named(E v) {
  return std::strcmp(to_string(v), "unnamed") != 0;
}
bool finite_all(std::initializer_list<double> xs) {
  for (double x : xs) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// Status message numbers a CUCS may schedule (#1402) and defaults may name.
bool schedulable(std::uint32_t type) {
  return (type >= 100 && type <= 110) || type == 302 || type == 304 || type == 308 ||
         type == 1101;
}
// ... and what a Generic Information Request may ask for once.
bool requestable(std::uint32_t type) {
  return schedulable(type) || type == 20 || type == 21 || type == 300 || type == 301;
}

enum class Transfer : std::uint8_t { FieldConfiguration, Download };

struct Session {
  LoiSet granted;                  // levels held now
  std::uint8_t vehicle_loi{0};     // 4 or 5 when it controls the vehicle
  std::map<std::uint32_t, double> rates_hz;
  std::map<std::uint32_t, double> next_due_s;
  std::set<std::uint32_t> ack_types;
  std::deque<Message> field_queue;
  std::deque<Message> download_queue;
  std::size_t download_total{0};
  std::size_t download_sent{0};
  bool download_active{false};
  std::array<std::uint64_t, kRefusalReasonCount> refused{};
};

struct Holder {
  std::uint32_t cucs{0};
  bool by_override{false};
};

struct VehicleEntry {
  VehicleInterface* vehicle{nullptr};
  VehicleConfig config;
  VehicleIdentity identity;
  VehicleCapabilities caps;
  std::map<std::uint32_t, Session> sessions;
  std::optional<Holder> controller;
  std::map<int, Holder> stations;  // station -> holder
  Mission incoming;
  bool upload_failed{false};  // an item was refused: ignore the rest until Load or Cancel
  std::vector<SubsystemStatusAlert> alerts;
};

struct Binding {
  Endpoint at;
  double last_heard_s{0.0};
  bool permanent{false};  // add_static_monitor(): never times out
  double first_heard_s{0.0};
  std::uint64_t datagrams{0};     // datagrams heard from it
  bool established{false};        // see VsmConfig: until then, replies are paid from credit
  std::int64_t credit_bytes{0};   // bytes heard minus bytes sent, while pending
  std::size_t discovery_next{0};  // next vehicle (index) a budgeted discovery announces
  std::array<std::uint64_t, kRefusalReasonCount> refused{};
  // Message Instance IDs of the frames sent to this CUCS, per message kind: consecutive for one
  // CUCS, so it can tell a lost, duplicated or reordered transfer frame (see mission transfer).
  std::array<std::uint32_t, kMessageKindCount> instance{};
  // The Message Instance IDs this CUCS sent, per mission message kind (#800-#806): once it has
  // been seen counting up, a frame whose ID is not above the last is a duplicate or a late copy.
  std::array<std::uint32_t, kMessageKindCount> rx_instance{};
  std::array<std::uint8_t, kMessageKindCount> rx_state{};  // 0 none seen, 1 seen, 2 counting
};

bool mission_kind(MessageKind k) {
  switch (k) {
    case MessageKind::MissionUploadCommand:
    case MessageKind::AvRoute:
    case MessageKind::PositionWaypoint:
    case MessageKind::LoiterWaypoint:
    case MessageKind::PayloadActionWaypoint:
    case MessageKind::AirframeActionWaypoint:
    case MessageKind::VehicleSpecificWaypoint: return true;
    default: return false;
  }
}

// A token bucket: `tokens` refill at rate_hz up to burst.
struct Bucket {
  double tokens{0.0};
  double last_s{0.0};
  bool take(double now_s, double rate_hz, double burst) {
    tokens = std::min(burst, tokens + std::max(0.0, now_s - last_s) * rate_hz);
    last_s = now_s;
    if (tokens < 1.0) return false;
    tokens -= 1.0;
    return true;
  }
};

// A log line kind limited to one line per interval; the next line says how many were held back.
struct LogLimiter {
  double logged_s{-1e300};
  std::uint64_t held{0};
  // @return true when a line may go out now; *more receives the lines held back since the last.
  bool allow(double now_s, double interval_s, std::uint64_t* more) {
    if (now_s - logged_s < interval_s) {
      ++held;
      return false;
    }
    *more = held;
    held = 0;
    logged_s = now_s;
    return true;
  }
};

std::string and_more(std::uint64_t n) {
  return n == 0 ? std::string() : " (and " + std::to_string(n) + " more since the last report)";
}

}  // namespace

struct Vsm::Impl {
  VsmConfig cfg;
  Transport* transport;
  std::unique_ptr<Codec> codec;
  std::map<std::uint32_t, VehicleEntry> vehicles;
  std::map<std::uint32_t, Binding> bindings;
  VsmStats stats;
  std::map<Endpoint, std::uint32_t> established_at;  // bound address -> established CUCS
  std::map<Endpoint, Bucket> sources;                  // rate of the other sources
  Bucket global_bucket;
  std::size_t pending{0};  // bindings not established (and not permanent)
  std::size_t sessions_open{0};
  LogLimiter session_end_log, mission_log, withheld_log, limit_log;
  std::array<double, kDropReasonCount> drop_logged_s{};
  std::array<std::uint64_t, kDropReasonCount> drop_unlogged{};
  std::array<double, kRefusalReasonCount> refusal_logged_s{};
  std::array<std::uint64_t, kRefusalReasonCount> refusal_unlogged{};
  std::array<std::uint32_t, kMessageKindCount> instance{};
  std::map<Endpoint, std::vector<std::uint8_t>> outbox;
  Header rx_header;
  Message rx_message;
  std::size_t rx_bytes{0};                 // size of the datagram being handled
  std::vector<std::uint32_t> rx_credited;  // CUCS credited for it already
  double now_s{0.0};
  // Scheduling cache: poll() scans sessions only when schedule_dirty or now >= next_work_s.
  bool schedule_dirty{true};
  double next_work_s{0.0};
  std::optional<double> fixed_time_stamp_s;  // set_fixed_time_stamp()
  std::vector<std::uint32_t> releasing;      // CUCS that relinquished all in this datagram

  Impl(const VsmConfig& c, Transport& t) : cfg(c), transport(&t) {
    std::string why;
    if (!cfg.is_valid(&why)) throw Error(why);
    codec = make_codec(cfg.edition, cfg.codec);
    drop_logged_s.fill(-1e300);
    refusal_logged_s.fill(-1e300);
    global_bucket.tokens = cfg.global_burst;
  }

  // ---- bindings and budgets ---------------------------------------------------------------
  void erase_binding(std::map<std::uint32_t, Binding>::iterator b) {
    if (b->second.established) {
      auto e = established_at.find(b->second.at);
      if (e != established_at.end() && e->second == b->first) established_at.erase(e);
    } else if (!b->second.permanent) {
      --pending;
    }
    bindings.erase(b);
  }

  void maybe_establish(std::uint32_t cucs, Binding& b) {
    if (b.established || b.permanent) return;
    if (b.datagrams < cfg.establish_datagrams || now_s - b.first_heard_s < cfg.establish_s) return;
    b.established = true;
    b.credit_bytes = 0;
    --pending;
    established_at[b.at] = cucs;
    schedule_dirty = true;  // transfers held for it may go now
  }

  // @return true when a frame of `bytes` may go to b now (and pays for it when b is pending).
  bool pay(Binding* b, std::size_t bytes) {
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
  bool admit_source(const Endpoint& from) {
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

  // ---- output ---------------------------------------------------------------------------
  Endpoint reply_endpoint(const Endpoint& at) const {
    Endpoint e = at;
    if (cfg.reply_port != 0) e.port = cfg.reply_port;
    return e;
  }

  void flush(const Endpoint& to, std::vector<std::uint8_t>& buf) {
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
  std::size_t encoded_size(const Message& m) {
    std::array<std::uint8_t, kFrameBytes> frame;
    Header h;
    const EncodeResult r = codec->encode(h, m, frame);
    return r.ok() ? r.size : 0;
  }

  void flush_all() {
    for (auto& [to, buf] : outbox) flush(to, buf);
  }

  void emit(const Endpoint& to, std::uint32_t vehicle_id, std::uint32_t cucs_id,
            const Message& m, Binding* budget = nullptr) {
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

  void emit_to_cucs(std::uint32_t cucs, std::uint32_t vehicle_id, const Message& m) {
    auto it = bindings.find(cucs);
    if (it == bindings.end()) return;
    emit(reply_endpoint(it->second.at), vehicle_id, cucs, m, &it->second);
  }

  // @return true when cucs is pending and has no budget left for a frame of `bytes`.
  bool starved(std::uint32_t cucs, std::size_t bytes) const {
    auto it = bindings.find(cucs);
    if (it == bindings.end()) return true;
    const Binding& b = it->second;
    return !b.established && !b.permanent && b.credit_bytes < static_cast<std::int64_t>(bytes);
  }
  bool is_established(std::uint32_t cucs) const {
    auto it = bindings.find(cucs);
    return it != bindings.end() && (it->second.established || it->second.permanent);
  }

  // ---- accounting -----------------------------------------------------------------------
  void drop(DropReason r, std::uint32_t cucs, const Endpoint& from, const char* detail) {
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

  void refuse(VehicleEntry& ve, std::uint32_t cucs, RefusalReason r, MessageKind k) {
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

  // ---- sessions and control -------------------------------------------------------------
  LoiSet offered_levels(const VehicleEntry& ve, std::uint32_t cucs) const {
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

  Session& open_session(VehicleEntry& ve, std::uint32_t cucs) {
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

  StationSet stations_of(const VehicleEntry& ve, std::uint32_t cucs) const {
    StationSet s;
    for (const auto& [station, h] : ve.stations) {
      if (h.cucs == cucs) s.add(station);
    }
    return s;
  }

  void recompute_grant(VehicleEntry& ve, std::uint32_t cucs, Session& s, bool monitor) {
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

  VsmAuthorisationResponse auth_response(const VehicleEntry& ve, std::uint32_t cucs,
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
  static bool take(std::optional<Holder>& holder, std::uint32_t cucs, bool override_mode,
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

  void notify_lost(VehicleEntry& ve, std::uint32_t loser) {
    auto s = ve.sessions.find(loser);
    if (s == ve.sessions.end()) return;
    recompute_grant(ve, loser, s->second, s->second.granted.has(2));
    emit_to_cucs(loser, ve.identity.vehicle_id, auth_response(ve, loser, false));
  }

  void release_vehicle(VehicleEntry& ve, std::uint32_t cucs) {
    if (ve.controller && ve.controller->cucs == cucs) {
      ve.controller.reset();
      ve.incoming = Mission{};
      ve.upload_failed = false;
    }
  }

  bool handle_authorisation(VehicleEntry& ve, std::uint32_t cucs,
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

  void close_session(VehicleEntry& ve, std::map<std::uint32_t, Session>::iterator it) {
    if (it == ve.sessions.end()) return;
    ve.sessions.erase(it);
    --sessions_open;
    schedule_dirty = true;
  }

  void end_cucs(std::uint32_t cucs, double last_heard_s) {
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

  // ---- gating ---------------------------------------------------------------------------
  // @return the session when cucs may send a message needing `loi`, else counts a refusal.
  Session* gate(VehicleEntry& ve, std::uint32_t cucs, int loi, MessageKind k) {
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

  bool vehicle_result(VehicleEntry& ve, std::uint32_t cucs, CommandResult r, MessageKind k) {
    ++stats.commands_to_vehicle;
    if (r == CommandResult::Accepted) return true;
    refuse(ve, cucs,
           r == CommandResult::Unsupported ? RefusalReason::VehicleUnsupported
                                           : RefusalReason::VehicleRejected,
           k);
    return false;
  }

  bool bad_value(VehicleEntry& ve, std::uint32_t cucs, MessageKind k) {
    refuse(ve, cucs, RefusalReason::BadValue, k);
    return false;
  }

  // ---- missions -------------------------------------------------------------------------
  void mission_status(VehicleEntry& ve, std::uint32_t cucs, MissionTransferStatus st,
                      std::uint8_t percent) {
    MissionUploadDownloadStatus m;
    m.status = st;
    m.percent_complete = percent;
    emit_to_cucs(cucs, ve.identity.vehicle_id, m);
  }

  void abort_upload(VehicleEntry& ve, std::uint32_t cucs) {
    ve.incoming = Mission{};
    ve.upload_failed = true;
    mission_status(ve, cucs, MissionTransferStatus::Aborted, 0);
  }

  bool handle_mission_item(VehicleEntry& ve, std::uint32_t cucs, const MissionItem& item,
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

  void queue_download(VehicleEntry& ve, Session& s, std::uint32_t cucs,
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

  bool handle_mission_command(VehicleEntry& ve, std::uint32_t cucs, const MissionUploadCommand& c) {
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

  // ---- field configuration --------------------------------------------------------------
  void queue_field(const VehicleEntry& ve, Session& s, const FieldEntry& e) {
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

  bool handle_field_request(VehicleEntry& ve, std::uint32_t cucs,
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
  PayloadConfiguration payload_configuration(const VehicleEntry& ve, const PayloadStation& p) const {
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
  void queue_payload_configuration(const VehicleEntry& ve, Session& s, StationSet st) {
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

  // ---- status ---------------------------------------------------------------------------
  void send_status(VehicleEntry& ve, std::uint32_t cucs, std::uint32_t type) {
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
  VehicleId vehicle_id_message(const VehicleEntry& ve, const Mission* current = nullptr) const {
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

  // ---- vehicle commands -----------------------------------------------------------------
  bool handle_mode(VehicleEntry& ve, std::uint32_t cucs, const VehicleOperatingModeCommand& c) {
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

  bool handle_steering(VehicleEntry& ve, std::uint32_t cucs, const VehicleSteeringCommand& c) {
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
  void refuse_unsupported(VehicleEntry& ve, std::uint32_t cucs, MessageKind k, int warning_id,
                          const std::string& what) {
    refuse(ve, cucs, RefusalReason::ModeNotSupported, k);
    refusal_alert(ve, cucs, warning_id, what + " NOT SUPPORTED");
  }

  // The reason of a refusal, as a Caution alert from the VSM to that CUCS (the text is cut to
  // the #1100 text width).
  void refusal_alert(VehicleEntry& ve, std::uint32_t cucs, int warning_id, const std::string& text) {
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

  bool handle_loiter(VehicleEntry& ve, std::uint32_t cucs, const LoiterConfiguration& c) {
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
  bool handle_payload_gate(VehicleEntry& ve, std::uint32_t cucs, StationSet st, MessageKind k,
                           bool need_door = false, bool need_stores = false) {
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

  bool dispatch(VehicleEntry& ve, std::uint32_t cucs, const Header& h, const Message& m,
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

  // ---- input ----------------------------------------------------------------------------
  void handle_frame(const Header& h, const Message& m, const Endpoint& from) {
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

  void handle_datagram(std::span<const std::uint8_t> d, const Endpoint& from, double now) {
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
  void release_idle_bindings() {
    for (const std::uint32_t cucs : releasing) {
      bool idle = true;
      for (const auto& [id, v] : vehicles) idle = idle && v.sessions.count(cucs) == 0;
      auto b = bindings.find(cucs);
      if (idle && b != bindings.end() && !b->second.permanent) erase_binding(b);
    }
    releasing.clear();
  }

  // ---- periodic -------------------------------------------------------------------------
  void pump_transfers(VehicleEntry& ve, std::uint32_t cucs, Session& s) {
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

  void poll(double now) {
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

  double next_deadline() const {
    double t = schedule_dirty ? now_s : next_work_s;
    for (const auto& [cucs, b] : bindings) {
      // poll() ends a session once now - last_heard > timeout: a hair after this instant.
      if (!b.permanent) t = std::min(t, b.last_heard_s + cfg.cucs_timeout_s + 1e-6);
    }
    return t;
  }
};

// ---- public ---------------------------------------------------------------------------------

const char* to_string(DropReason r) {
  switch (r) {
    case DropReason::Malformed: return "Malformed";
    case DropReason::WrongDirection: return "WrongDirection";
    case DropReason::BroadcastSender: return "BroadcastSender";
    case DropReason::UnknownVehicle: return "UnknownVehicle";
    case DropReason::WrongVsmId: return "WrongVsmId";
    case DropReason::SpoofedSource: return "SpoofedSource";
    case DropReason::NotHandled: return "NotHandled";
    case DropReason::RateLimited: return "RateLimited";
    case DropReason::TooManyCucs: return "TooManyCucs";
    case DropReason::TooManyPending: return "TooManyPending";
    case DropReason::Replayed: return "Replayed";
  }
  return "unnamed";
}

const char* to_string(RefusalReason r) {
  switch (r) {
    case RefusalReason::NotAuthorised: return "NotAuthorised";
    case RefusalReason::NoSession: return "NoSession";
    case RefusalReason::InsufficientLoi: return "InsufficientLoi";
    case RefusalReason::NotInControl: return "NotInControl";
    case RefusalReason::StationNotControlled: return "StationNotControlled";
    case RefusalReason::NoSuchStation: return "NoSuchStation";
    case RefusalReason::ModeNotSupported: return "ModeNotSupported";
    case RefusalReason::BadValue: return "BadValue";
    case RefusalReason::VehicleUnsupported: return "VehicleUnsupported";
    case RefusalReason::VehicleRejected: return "VehicleRejected";
    case RefusalReason::MissionInvalid: return "MissionInvalid";
    case RefusalReason::MissionBufferFull: return "MissionBufferFull";
    case RefusalReason::NothingToLoad: return "NothingToLoad";
    case RefusalReason::ControlDenied: return "ControlDenied";
    case RefusalReason::SessionLimit: return "SessionLimit";
  }
  return "unnamed";
}

std::uint64_t VsmStats::total_dropped() const {
  std::uint64_t n = 0;
  for (auto c : dropped) n += c;
  return n;
}

std::uint64_t VsmStats::total_refused() const {
  std::uint64_t n = 0;
  for (auto c : refused) n += c;
  return n;
}

bool VsmConfig::is_valid(std::string* error) const {
  auto bad = [&](const char* what) {
    if (error) *error = std::string("VsmConfig: ") + what;
    return false;
  };
  if (vsm_id == 0 || vsm_id == kBroadcastId) return bad("vsm_id must not be 0 or 0xFFFFFFFF");
  if (!std::isfinite(cucs_timeout_s) || cucs_timeout_s <= 0.0) {
    return bad("cucs_timeout_s must be finite and > 0");
  }
  if (!std::isfinite(log_interval_s) || log_interval_s < 0.0) {
    return bad("log_interval_s must be finite and >= 0");
  }
  if (transfer_messages_per_poll == 0) return bad("transfer_messages_per_poll must be >= 1");
  if (max_mission_items == 0) return bad("max_mission_items must be >= 1");
  if (!std::isfinite(max_rate_hz) || max_rate_hz <= 0.0) {
    return bad("max_rate_hz must be finite and > 0");
  }
  if (max_cucs == 0) return bad("max_cucs must be >= 1");
  if (max_sessions == 0) return bad("max_sessions must be >= 1");
  if (max_sources == 0) return bad("max_sources must be >= 1");
  if (!std::isfinite(establish_s) || establish_s < 0.0 || establish_s > 3600.0) {
    return bad("establish_s must be 0..3600");
  }
  for (auto [v, name] : {std::pair{source_rate_hz, "source_rate_hz"},
                         std::pair{global_rate_hz, "global_rate_hz"}}) {
    if (!std::isfinite(v) || v <= 0.0) return bad((std::string(name) + " must be finite and > 0").c_str());
  }
  for (auto [v, name] : {std::pair{source_burst, "source_burst"},
                         std::pair{global_burst, "global_burst"}}) {
    if (!std::isfinite(v) || v < 1.0) return bad((std::string(name) + " must be finite and >= 1").c_str());
  }
  if (!std::isfinite(status_silence_s) || status_silence_s <= 0.0) {
    return bad("status_silence_s must be finite and > 0");
  }
  std::string why;
  if (!codec.is_valid(&why)) {
    if (error) *error = "VsmConfig.codec: " + why;
    return false;
  }
  return true;
}

std::map<std::uint32_t, double> VehicleConfig::default_status_rates() {
  return {{101, 10.0}, {102, 5.0}, {103, 5.0}, {104, 2.0}, {105, 1.0}, {106, 1.0},
          {107, 1.0},  {108, 1.0}, {110, 1.0}, {302, 1.0}, {304, 1.0}, {308, 1.0}, {1101, 0.2}};
}

Vsm::Vsm(const VsmConfig& config, Transport& transport)
    : impl_(std::make_unique<Impl>(config, transport)) {}
Vsm::~Vsm() = default;
Vsm::Vsm(Vsm&&) noexcept = default;
Vsm& Vsm::operator=(Vsm&&) noexcept = default;

void Vsm::add_vehicle(VehicleInterface& vehicle, VehicleConfig config) {
  VehicleEntry e;
  e.vehicle = &vehicle;
  e.identity = vehicle.identity();
  e.caps = vehicle.capabilities();
  const std::uint32_t id = e.identity.vehicle_id;
  const std::string name = "vehicle 0x" + fmt_hex(id);
  if (id == 0 || id == kBroadcastId) throw Error(name + ": vehicle ID must not be 0 or broadcast");
  if (impl_->vehicles.count(id) != 0) throw Error(name + ": already behind this VSM");
  for (const auto& [type, hz] : config.status_rates_hz) {
    if (!schedulable(type)) {
      throw Error(name + ": status_rates_hz names message " + std::to_string(type) +
                  ", which is not a periodic status message (100-110, 302, 304, 308, 1101)");
    }
    if (!std::isfinite(hz) || hz < 0.0 || hz > impl_->cfg.max_rate_hz) {
      throw Error(name + ": status rate of message " + std::to_string(type) +
                  " must be 0..max_rate_hz");
    }
  }
  e.config = std::move(config);
  impl_->vehicles.emplace(id, std::move(e));
  impl_->schedule_dirty = true;
}

bool Vsm::remove_vehicle(std::uint32_t vehicle_id) {
  auto it = impl_->vehicles.find(vehicle_id);
  if (it == impl_->vehicles.end()) return false;
  impl_->sessions_open -= std::min(impl_->sessions_open, it->second.sessions.size());
  impl_->vehicles.erase(it);
  impl_->schedule_dirty = true;
  return true;
}

void Vsm::set_fixed_time_stamp(std::optional<double> time_stamp_unix_s) {
  impl_->fixed_time_stamp_s = time_stamp_unix_s;
}

void Vsm::handle_datagram(std::span<const std::uint8_t> datagram, const Endpoint& from,
                          double now_s) {
  impl_->handle_datagram(datagram, from, now_s);
}

void Vsm::poll(double now_s) { impl_->poll(now_s); }

double Vsm::next_deadline_s() const { return impl_->next_deadline(); }

std::size_t Vsm::service_wait(const Clock& clock, double max_wait_s, std::size_t max_datagrams) {
  const double now = clock();
  double wait_s = std::min(max_wait_s, impl_->next_deadline() - now);
  if (!(wait_s > 0.0)) wait_s = 0.0;
  (void)impl_->transport->wait_readable(wait_s);
  return service(clock(), max_datagrams);
}

std::size_t Vsm::service(double now_s, std::size_t max_datagrams) {
  const std::size_t n = impl_->transport->receive(
      [&](std::span<const std::uint8_t> d, const Endpoint& from) {
        impl_->handle_datagram(d, from, now_s);
      },
      max_datagrams);
  impl_->poll(now_s);
  return n;
}

void Vsm::add_static_monitor(std::uint32_t vehicle_id, std::uint32_t cucs_id, const Endpoint& at,
                             double now_s) {
  auto it = impl_->vehicles.find(vehicle_id);
  if (it == impl_->vehicles.end()) throw Error("add_static_monitor: unknown vehicle");
  if (cucs_id == 0 || cucs_id == kBroadcastId) {
    throw Error("add_static_monitor: CUCS ID must not be 0 or broadcast");
  }
  impl_->now_s = now_s;
  if (auto b = impl_->bindings.find(cucs_id); b != impl_->bindings.end()) impl_->erase_binding(b);
  Binding nb;
  nb.at = at;
  nb.last_heard_s = now_s;
  nb.first_heard_s = now_s;
  nb.permanent = true;
  impl_->bindings.emplace(cucs_id, nb);
  Session& s = impl_->open_session(it->second, cucs_id);
  s.granted.add(2);
}

const VsmStats& Vsm::stats() const { return impl_->stats; }
const DecodeStats& Vsm::decode_stats() const { return impl_->codec->stats(); }

std::optional<std::uint32_t> Vsm::controller(std::uint32_t vehicle_id) const {
  auto it = impl_->vehicles.find(vehicle_id);
  if (it == impl_->vehicles.end() || !it->second.controller) return std::nullopt;
  return it->second.controller->cucs;
}

std::optional<std::uint32_t> Vsm::station_controller(std::uint32_t vehicle_id, int station) const {
  auto it = impl_->vehicles.find(vehicle_id);
  if (it == impl_->vehicles.end()) return std::nullopt;
  auto s = it->second.stations.find(station);
  if (s == it->second.stations.end()) return std::nullopt;
  return s->second.cucs;
}

LoiSet Vsm::granted_loi(std::uint32_t vehicle_id, std::uint32_t cucs_id) const {
  auto it = impl_->vehicles.find(vehicle_id);
  if (it == impl_->vehicles.end()) return {};
  auto s = it->second.sessions.find(cucs_id);
  return s == it->second.sessions.end() ? LoiSet{} : s->second.granted;
}

const Mission* Vsm::incoming_mission(std::uint32_t vehicle_id) const {
  auto it = impl_->vehicles.find(vehicle_id);
  return it == impl_->vehicles.end() ? nullptr : &it->second.incoming;
}

std::array<std::uint64_t, kRefusalReasonCount> Vsm::refusals_for(std::uint32_t cucs_id) const {
  auto it = impl_->bindings.find(cucs_id);
  return it == impl_->bindings.end() ? std::array<std::uint64_t, kRefusalReasonCount>{}
                                     : it->second.refused;
}

std::size_t Vsm::cucs_count() const { return impl_->bindings.size(); }
std::size_t Vsm::pending_cucs_count() const { return impl_->pending; }
std::size_t Vsm::tracked_source_count() const { return impl_->sources.size(); }

std::size_t Vsm::session_count() const {
  std::size_t n = 0;
  for (const auto& [id, ve] : impl_->vehicles) n += ve.sessions.size();
  return n;
}

}  // namespace vsm
