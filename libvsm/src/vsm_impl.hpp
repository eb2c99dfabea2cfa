// Private to libvsm: the VSM core's state (Vsm::Impl) and the types it keeps, shared by
// vsm.cpp (the public API) and the files of its parts: vsm_sessions.cpp, vsm_transfers.cpp,
// vsm_commands.cpp and vsm_output.cpp.
#pragma once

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
namespace internal {

inline constexpr std::size_t kFrameBytes = 640;  // > largest Ed 2.5 frame (30 + 538 + 4)

inline std::string fmt_hex(std::uint32_t v) {
  char b[12];
  std::snprintf(b, sizeof b, "%08X", v);
  return b;
}

template <class E>
inline bool named(E v) {
  return std::strcmp(to_string(v), "unnamed") != 0;
}
inline bool finite_all(std::initializer_list<double> xs) {
  for (double x : xs) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// Status message numbers a CUCS may schedule (#1402) and defaults may name.
inline bool schedulable(std::uint32_t type) {
  return (type >= 100 && type <= 110) || type == 302 || type == 304 || type == 308 ||
         type == 1101;
}
// ... and what a Generic Information Request may ask for once.
inline bool requestable(std::uint32_t type) {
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

inline bool mission_kind(MessageKind k) {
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

inline std::string and_more(std::uint64_t n) {
  return n == 0 ? std::string() : " (and " + std::to_string(n) + " more since the last report)";
}

}  // namespace internal

using internal::Binding;
using internal::Bucket;
using internal::Holder;
using internal::LogLimiter;
using internal::Session;
using internal::Transfer;
using internal::VehicleEntry;
using internal::and_more;
using internal::finite_all;
using internal::fmt_hex;
using internal::kFrameBytes;
using internal::mission_kind;
using internal::named;
using internal::requestable;
using internal::schedulable;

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

  Impl(const VsmConfig& c, Transport& t);

  // ---- bindings and budgets ---------------------------------------------------------------
  void erase_binding(std::map<std::uint32_t, Binding>::iterator b);

  void maybe_establish(std::uint32_t cucs, Binding& b);

  // @return true when a frame of `bytes` may go to b now (and pays for it when b is pending).
  bool pay(Binding* b, std::size_t bytes);

  // The rate limits for a datagram from a source that is not an established CUCS.
  bool admit_source(const Endpoint& from);

  // ---- output ---------------------------------------------------------------------------
  Endpoint reply_endpoint(const Endpoint& at) const;

  void flush(const Endpoint& to, std::vector<std::uint8_t>& buf);

  // @return the bytes of m's frame (0 when it cannot be encoded).
  std::size_t encoded_size(const Message& m);

  void flush_all();

  void emit(const Endpoint& to, std::uint32_t vehicle_id, std::uint32_t cucs_id,
            const Message& m, Binding* budget = nullptr);

  void emit_to_cucs(std::uint32_t cucs, std::uint32_t vehicle_id, const Message& m);

  // @return true when cucs is pending and has no budget left for a frame of `bytes`.
  bool starved(std::uint32_t cucs, std::size_t bytes) const;
  bool is_established(std::uint32_t cucs) const;

  // ---- accounting -----------------------------------------------------------------------
  void drop(DropReason r, std::uint32_t cucs, const Endpoint& from, const char* detail);

  void refuse(VehicleEntry& ve, std::uint32_t cucs, RefusalReason r, MessageKind k);

  // ---- sessions and control -------------------------------------------------------------
  LoiSet offered_levels(const VehicleEntry& ve, std::uint32_t cucs) const;

  Session& open_session(VehicleEntry& ve, std::uint32_t cucs);

  StationSet stations_of(const VehicleEntry& ve, std::uint32_t cucs) const;

  void recompute_grant(VehicleEntry& ve, std::uint32_t cucs, Session& s, bool monitor);

  VsmAuthorisationResponse auth_response(const VehicleEntry& ve, std::uint32_t cucs,
                                         bool in_control) const;

  // Take an exclusive control. @return true when cucs holds it afterwards.
  static bool take(std::optional<Holder>& holder, std::uint32_t cucs, bool override_mode,
                   std::optional<std::uint32_t>& lost_by);

  void notify_lost(VehicleEntry& ve, std::uint32_t loser);

  void release_vehicle(VehicleEntry& ve, std::uint32_t cucs);

  bool handle_authorisation(VehicleEntry& ve, std::uint32_t cucs,
                            const CucsAuthorisationRequest& req, const Endpoint& from);

  void close_session(VehicleEntry& ve, std::map<std::uint32_t, Session>::iterator it);

  void end_cucs(std::uint32_t cucs, double last_heard_s);

  // ---- gating ---------------------------------------------------------------------------
  // @return the session when cucs may send a message needing `loi`, else counts a refusal.
  Session* gate(VehicleEntry& ve, std::uint32_t cucs, int loi, MessageKind k);

  bool vehicle_result(VehicleEntry& ve, std::uint32_t cucs, CommandResult r, MessageKind k);

  bool bad_value(VehicleEntry& ve, std::uint32_t cucs, MessageKind k);

  // ---- missions -------------------------------------------------------------------------
  void mission_status(VehicleEntry& ve, std::uint32_t cucs, MissionTransferStatus st,
                      std::uint8_t percent);

  void abort_upload(VehicleEntry& ve, std::uint32_t cucs);

  bool handle_mission_item(VehicleEntry& ve, std::uint32_t cucs, const MissionItem& item,
                           MessageKind k);

  void queue_download(VehicleEntry& ve, Session& s, std::uint32_t cucs,
                      const std::vector<MissionItem>& items);

  bool handle_mission_command(VehicleEntry& ve, std::uint32_t cucs, const MissionUploadCommand& c);

  // ---- field configuration --------------------------------------------------------------
  void queue_field(const VehicleEntry& ve, Session& s, const FieldEntry& e);

  bool handle_field_request(VehicleEntry& ve, std::uint32_t cucs,
                            const FieldConfigurationRequest& r);

  // #300 of one station, with the fields the VSM fills.
  PayloadConfiguration payload_configuration(const VehicleEntry& ve, const PayloadStation& p) const;

  // The payload configuration of the stations in st (all when empty or broadcast) ahead of the
  // LOI 3 field answers: #300 per station, #301 per EO/IR station.
  void queue_payload_configuration(const VehicleEntry& ve, Session& s, StationSet st);

  // ---- status ---------------------------------------------------------------------------
  void send_status(VehicleEntry& ve, std::uint32_t cucs, std::uint32_t type);

  // current: the vehicle's current mission when the caller has it (else it is asked).
  VehicleId vehicle_id_message(const VehicleEntry& ve, const Mission* current = nullptr) const;

  // ---- vehicle commands -----------------------------------------------------------------
  bool handle_mode(VehicleEntry& ve, std::uint32_t cucs, const VehicleOperatingModeCommand& c);

  bool handle_steering(VehicleEntry& ve, std::uint32_t cucs, const VehicleSteeringCommand& c);

  // A clear answer to a mode or loiter type the vehicle lacks: the refusal is counted and the
  // CUCS gets a caution alert naming it (warning ID 4200 + mode, 4300 + loiter type).
  void refuse_unsupported(VehicleEntry& ve, std::uint32_t cucs, MessageKind k, int warning_id,
                          const std::string& what);

  // The reason of a refusal, as a Caution alert from the VSM to that CUCS (the text is cut to
  // the #1100 text width).
  void refusal_alert(VehicleEntry& ve, std::uint32_t cucs, int warning_id, const std::string& text);

  bool handle_loiter(VehicleEntry& ve, std::uint32_t cucs, const LoiterConfiguration& c);

  // LOI 3, every addressed station exists (and has a door when need_door), and the CUCS controls
  // every one. A station that does not exist is refused as NoSuchStation with a Caution alert
  // (warning ID 4500 + station number, "PAYLOAD STATION n DOES NOT EXIST" / "... HAS NO DOOR").
  bool handle_payload_gate(VehicleEntry& ve, std::uint32_t cucs, StationSet st, MessageKind k,
                           bool need_door = false, bool need_stores = false);

  bool dispatch(VehicleEntry& ve, std::uint32_t cucs, const Header& h, const Message& m,
                const Endpoint& from);

  // ---- input ----------------------------------------------------------------------------
  void handle_frame(const Header& h, const Message& m, const Endpoint& from);

  void handle_datagram(std::span<const std::uint8_t> d, const Endpoint& from, double now);

  // Restart policy: a CUCS that has relinquished every level of every vehicle (a Relinquish
  // with no level, as avsim-cucs sends on exit) frees its address binding, so that the same
  // CUCS ID may come back at once from another address (a restarted avsim-cucs on a new port)
  // instead of being dropped as SpoofedSource until cucs_timeout_s. Only a datagram from the
  // bound address can relinquish, so the guard against other addresses is unchanged while a
  // session lives.
  void release_idle_bindings();

  // ---- periodic -------------------------------------------------------------------------
  void pump_transfers(VehicleEntry& ve, std::uint32_t cucs, Session& s);

  void poll(double now);

  double next_deadline() const;
};

}  // namespace vsm
