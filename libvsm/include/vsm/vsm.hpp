/// @file
/// vsm::Vsm: the STANAG 4586 Vehicle Specific Module core. Transport-independent: it is fed
/// datagrams with their source address and the time (handle_datagram), produces datagrams through
/// a vsm::Transport, and poll(now) drives everything periodic (status, paced transfers,
/// timeouts). A test drives it with byte buffers and a fake clock; an application calls
/// service(now) from its loop with a UdpTransport. Several vehicles (VehicleInterface) may sit
/// behind one VSM; any number of CUCS may talk to it.
///
/// Authorisation (CUCS Authorisation Request #1 -> VSM Authorisation Response #21):
/// - Discovery: #1 to Vehicle ID 0xFFFFFFFF is answered with one Vehicle ID (#20) per vehicle.
///   It grants nothing.
/// - A CUCS may be granted the levels it is authorised for (VehicleConfig::authorised_cucs, by
///   default every level the vehicle offers). LOI 2 (monitor) is shared: any number of CUCS
///   monitor and receive status. LOI 4/5 (vehicle control) and LOI 3 (payload station control,
///   per station) are exclusive: one CUCS at a time.
/// - Controlled Station Mode RequestControl takes control only when nobody else holds it.
///   OverrideControl takes it from the holder unless the holder asked for override too (its own
///   request holding that control was an override): then the holder keeps it ("override unless
///   the controlling CUCS asked for it too"). The CUCS that lost control gets a #21 saying so.
///   Relinquish releases the requested control (vehicle when LOI 4/5 is requested or the request
///   names no level, the named stations or all of them when none is named); with no level
///   requested it ends the session (no more status).
/// - A flight path control mode (#42) or a loiter type (#41, #803) the vehicle lacks
///   (VehicleCapabilities::modes / loiter_types, e.g. Hover on a fixed wing) is refused with
///   RefusalReason::ModeNotSupported and a Caution alert naming it (warning ID 4200 + mode,
///   4300 + loiter type); an upload with such a loiter waypoint is aborted.
/// - Every command needs its level: #40-#46, #48, mission upload items, Load/Clear/Cancel: LOI 4
///   with vehicle control (launch and autoland modes: LOI 5); #200/#201/#206: LOI 3 and control
///   of every addressed station, each of which must exist (else NoSuchStation, counted, and a
///   Caution alert "PAYLOAD STATION n DOES NOT EXIST", warning ID 4500 + n); requests (#1000, #1200, #1401-#1403, mission download): LOI 2.
///   Anything else is refused, counted (RefusalReason), logged, and reaches no vehicle.
/// - A CUCS is bound to the address it was first heard from. A datagram with its CUCS ID from
///   another address is dropped (DropReason::SpoofedSource) unless the session has timed out,
///   or the CUCS has released it: a Relinquish with no level (from the bound address) that
///   leaves it no session with any vehicle frees the binding, so a restarted CUCS with the same
///   ID is heard at once from its new address (avsim-cucs sends it on exit).
/// - Restart policy (VsmConfig::restart_from_same_host, on by default): a CUCS killed without
///   releasing (SIGKILL, a crash) and started again comes back from the same IPv4 address on a
///   new port. Its CUCS Authorisation Request (#1) from the bound address's host is taken as the
///   restart: the old sessions end at once (as on a timeout: control released, the vehicle's
///   on_link_loss() called, counted in VsmStats::cucs_restarts) and the CUCS is bound to its new
///   port. Any other message from another port of that host, and anything from another address,
///   is still dropped as SpoofedSource while the session lives; a static monitor never moves.
/// - A CUCS silent for longer than VsmConfig::cucs_timeout_s loses its session and whatever it
///   controlled; the vehicle hears it through VehicleInterface::on_link_loss(). Any message from
///   the CUCS (a Generic Information Request for message 0 is a pure keep-alive) refreshes it.
///
/// Missions: upload items (#801-#806) from the controlling CUCS go into the vehicle's incoming
/// buffer; #800 Load validates the whole plan and hands it to the vehicle; only then does it
/// become current. A bad item, a full buffer, a refused plan or Cancel aborts the upload
/// (#900 Aborted) and the incoming buffer is emptied; after a bad item or a full buffer the
/// rest of that upload is ignored up to its Load (answered Aborted again) or a Cancel. The
/// current mission is never touched by a failed upload. Losing control empties the buffer.
/// Download (#800 Download Mission / Download Single Waypoint) sends the current mission back,
/// message by message in the stored order, paced by poll(), with #900 In Progress / Complete and
/// percent complete; Cancel stops it. A Vehicle ID (#20) goes just ahead of the items: its
/// Mission ID is the current mission's (Ed 2.5 has no Mission ID in #801-#806 or #900), so a
/// download gives back the whole plan, ID included. Every #20 names the current mission (the
/// identity's Mission ID while none is loaded).
/// Whole or failed (no wire change): the Message Instance IDs of the frames sent to a CUCS count
/// up by one per CUCS and message type, and each download datagram ends with its #900, so a
/// client can tell a lost, duplicated or reordered datagram (vsm::CucsClient does). A mission
/// frame (#800-#806) whose instance ID is not above the last of its type from a CUCS seen
/// counting up is dropped (DropReason::Replayed: a duplicated or late datagram must not re-run a
/// Load). A refused Load or item also sends its reason as a Caution alert from VSM Status
/// ("MISSION REFUSED: ...", warning ID 4400-4403); a plan without an AV Route is refused.
///
/// Field configuration: #1200 Single Field answers that field (#1300/#1301 or one #1302 per
/// enumeration, then a #1303), unknown fields with a #1300 saying "not supported"; LOI 2..5
/// answers every field of that level (LOI 3 first sends the Payload Configuration #300 of each
/// requested station, all when the request names none, and the EO/IR Configuration #301 of each
/// EO/IR one); Data Link answers nothing (no data-link fields);
/// Abort cancels the answers still queued.
///
/// Status: each monitoring CUCS gets every message in VehicleConfig::status_rates_hz at its rate;
/// Schedule Message Update (#1402) changes one rate for that CUCS (0 stops it); Generic
/// Information Request (#1403) sends one message now. Subsystem alerts go to every monitoring
/// CUCS as the vehicle raises them. Message Acknowledgement (#1400) is sent for an accepted
/// message when the frame asked for it (Ed 3 ack bit) or its type was configured by Message
/// Acknowledge Configuration (#1401; type 0 clears the list).
///
/// Bad input (undecodable frames, wrong direction, unknown vehicle or VSM ID, spoofed source) is
/// dropped, counted per DropReason, and logged at most once per reason per
/// VsmConfig::log_interval_s; it changes no state.
///
/// Edition: the codec is chosen by VsmConfig::edition. Authorisation, commands and missions exist
/// only in Edition 2.5 in this library (Ed 3 tables are not public), so an Ed 3 VSM can only
/// stream the Ed 3 status messages (#4000, #3002, #3009, #3010) to CUCS registered with
/// add_static_monitor(); messages the edition lacks are skipped.
///
/// Acknowledgement is sent only for messages that were accepted (a refused command gets none).
///
/// Latency: handle_datagram() acts on a datagram immediately and flushes the replies before it
/// returns; poll() only does scheduled work, and skips its per-session scan while nothing is due
/// (it keeps the earliest due time, next_deadline_s()). An application loop either waits on the
/// socket itself and calls service(), or calls service_wait(clock, max_wait), which sleeps in the
/// transport until a datagram or the next deadline.
///
/// Threading: thread-compatible; call everything from one thread. The VehicleInterface is
/// called on that thread, from handle_datagram()/poll()/service().
///
///     vsm::InMemoryNetwork net; auto t = net.attach(vsm::Endpoint::parse("10.0.0.1:4586"));
///     vsm::SimpleVehicle v{vsm::SimpleVehicle::default_identity(0x07000101)};
///     vsm::Vsm core{vsm::VsmConfig{}, *t};
///     core.add_vehicle(v, vsm::VehicleConfig{});
///     core.service(now_s);   // in the loop
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "vsm/codec.hpp"
#include "vsm/field_table.hpp"
#include "vsm/mission.hpp"
#include "vsm/transport.hpp"
#include "vsm/vehicle_interface.hpp"

namespace vsm {

/// VSM settings (slot table: name, type, unit, default).
/// | option                 | type      | unit | default     | meaning                              |
/// |------------------------|-----------|------|-------------|--------------------------------------|
/// | vsm_id                 | U4        |      | 0x07000001  | this VSM's ID (#1 must name it or broadcast) |
/// | data_link_id           | U4        |      | 0           | Data Link ID sent                    |
/// | edition                | Edition   |      | Edition25   | wire edition                         |
/// | codec                  | CodecConfig |    | defaults    | codec options ([U] values)           |
/// | cucs_timeout_s         | double    | s    | 5           | silence that ends a session (> 0)    |
/// | reply_port             | U2        |      | 0           | port CUCS replies go to (0 = source port) |
/// | log_interval_s         | double    | s    | 10          | per-reason log rate limit (>= 0)     |
/// | transfer_messages_per_poll | size  |      | 16          | queued field-config / download messages sent per poll (>= 1) |
/// | max_mission_items      | size      |      | 1000        | incoming buffer capacity (>= 1)      |
/// | max_rate_hz            | double    | Hz   | 50          | highest status rate a CUCS may schedule |
/// | status_messages_per_poll | size    |      | 0           | scheduled status messages sent per poll (0 = all that are due); the rest go in the next polls, so a loop handles datagrams between parts of a burst |
/// | max_cucs               | size      |      | 64          | CUCS IDs known at once (pending, established, static); a new one beyond it is dropped (TooManyCucs) |
/// | max_pending_cucs       | size      |      | 16          | CUCS not yet established (see below); a new one beyond it is dropped (TooManyPending) |
/// | max_sessions           | size      |      | 4096        | sessions (CUCS, vehicle) at once; an authorisation beyond it is refused (SessionLimit) |
/// | establish_datagrams    | size      |      | 3           | datagrams a CUCS must send, ...          |
/// | establish_s            | double    | s    | 1.5         | ... over at least this time, to be established (>= 0) |
/// | source_rate_hz         | double    | Hz   | 200         | datagrams per second accepted from one address:port that is not an established CUCS (> 0) |
/// | source_burst           | double    |      | 400         | burst of the same (>= 1) |
/// | global_rate_hz         | double    | Hz   | 5000        | the same for all such sources together (> 0) |
/// | global_burst           | double    |      | 10000       | burst of the same (>= 1) |
/// | max_sources            | size      |      | 1024        | sources whose rate is tracked; a new one beyond it (none idle) is dropped |
/// | restart_from_same_host | bool      |      | true        | a #1 from the bound CUCS's IPv4 address on another port ends its sessions and rebinds it (restart policy above); false: only a release or the timeout frees the binding |
/// | status_silence_s       | double    | s    | 5           | periodic status goes only to a CUCS heard within this time (and the session timeout); > 0. The default equals the default session timeout, so a CUCS that keeps its session alive as the protocol asks never sees a gap in its status |
///
/// Bounds and amplification (issue 16). A CUCS is *pending* from its first datagram until it
/// has sent establish_datagrams datagrams spanning establish_s (an ordinary CUCS does so with its
/// request and the keep-alives of the next two seconds), then *established* until its session
/// times out. A pending CUCS earns a byte budget of exactly the bytes it sent; every frame sent to
/// it (the #21 answer, discovery's #20s, #900, status) is paid from it and withheld when the
/// budget is short (VsmStats::frames_withheld), and queued transfers (field configuration,
/// download) wait until it is established. So an unknown or unauthorised CUCS, or a flood of
/// fresh IDs from a forged address, never gets more bytes back than it sent. An established CUCS
/// gets its status at the rates it asked for while it keeps the session alive (status stops
/// after status_silence_s of silence, the session after cucs_timeout_s): the rate of what a
/// monitor receives is what the protocol asks of a monitor, and it is bounded by max_cucs.
/// Datagrams from a source that is not the bound address of an established CUCS pass per-source
/// and global token buckets first (DropReason::RateLimited); an established CUCS's datagrams
/// are never rate-limited, so a flood does not take the controlling CUCS's session or its
/// telemetry. Per-CUCS state (bindings, refusal counters, sessions) is erased when the session
/// ends, so fresh IDs do not grow memory.
struct VsmConfig {
  std::uint32_t vsm_id{0x07000001u};
  std::uint32_t data_link_id{0};
  Edition edition{Edition::Edition25};
  CodecConfig codec;
  double cucs_timeout_s{5.0};
  std::uint16_t reply_port{0};
  double log_interval_s{10.0};
  std::size_t transfer_messages_per_poll{16};
  std::size_t max_mission_items{1000};
  double max_rate_hz{50.0};
  std::size_t status_messages_per_poll{0};
  std::size_t max_cucs{64};
  std::size_t max_pending_cucs{16};
  std::size_t max_sessions{4096};
  std::size_t establish_datagrams{3};
  double establish_s{1.5};
  double source_rate_hz{200.0};
  double source_burst{400.0};
  double global_rate_hz{5000.0};
  double global_burst{10000.0};
  std::size_t max_sources{1024};
  double status_silence_s{5.0};
  bool restart_from_same_host{true};
  /// @param error receives the first bad option (may be null). @return true when valid.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

/// Per-vehicle settings.
struct VehicleConfig {
  /// Field configuration (from FieldTable::load_file). Empty: every field "not supported".
  FieldTable fields;
  /// Default status rates by Ed 2 message number [Hz] for every monitoring CUCS. Known
  /// numbers: 100-110, 302 (every EO/IR station), 304 (every dispensable station), 308 (every
  /// station with a door), 1101 (every subsystem). Default: default_status_rates().
  std::map<std::uint32_t, double> status_rates_hz{default_status_rates()};
  /// CUCS allowed to talk to this vehicle, with the levels each may be granted. Empty: any CUCS,
  /// every level the vehicle offers.
  std::map<std::uint32_t, LoiSet> authorised_cucs;
  /// @return 101 at 10 Hz, 102/103 at 5 Hz, 104 at 2 Hz, 105-108/110/302/304/308 at 1 Hz, 1101 at
  ///         0.2 Hz.
  static std::map<std::uint32_t, double> default_status_rates();
};

/// Why a datagram or frame was dropped before reaching the VSM logic.
enum class DropReason : std::uint8_t {
  Malformed,       ///< The codec refused the frame (see Vsm::decode_stats() for why).
  WrongDirection,  ///< A vehicle-to-CUCS message sent to the VSM.
  BroadcastSender, ///< CUCS ID 0xFFFFFFFF (or 0) as the sender.
  UnknownVehicle,  ///< No vehicle with that ID behind this VSM.
  WrongVsmId,      ///< #1 naming another VSM.
  SpoofedSource,   ///< A CUCS ID heard from an address other than its bound one.
  NotHandled,      ///< A message the VSM does not act on (e.g. #1201, #1203).
  RateLimited,     ///< Over the per-source or global rate (not from an established CUCS).
  TooManyCucs,     ///< A new CUCS ID while VsmConfig::max_cucs are known.
  TooManyPending,  ///< A new CUCS ID while VsmConfig::max_pending_cucs are pending.
  Replayed         ///< A mission frame (#800-#806) whose Message Instance ID is not above the
                   ///< last of its type from that CUCS, once that CUCS was seen counting up
                   ///< (a duplicated or late datagram).
};
inline constexpr std::size_t kDropReasonCount = 11;  ///< Number of DropReason values.
/// @return the enumerator name.
const char* to_string(DropReason r);

/// Why a command or request from a known CUCS was refused.
enum class RefusalReason : std::uint8_t {
  NotAuthorised,        ///< The CUCS is not in VehicleConfig::authorised_cucs (or level not offered).
  NoSession,            ///< The CUCS holds no level for this vehicle.
  InsufficientLoi,      ///< It holds a lower level than the message needs.
  NotInControl,         ///< Another CUCS (or nobody) controls the vehicle.
  StationNotControlled, ///< A payload station it does not control (or no station named).
  ModeNotSupported,     ///< A flight path control mode the vehicle lacks.
  BadValue,             ///< An unnamed enumeration, non-finite or out-of-range value.
  VehicleUnsupported,   ///< The vehicle answered Unsupported.
  VehicleRejected,      ///< The vehicle answered Rejected.
  MissionInvalid,       ///< An upload item or the whole plan failed validation.
  MissionBufferFull,    ///< More items than VsmConfig::max_mission_items.
  NothingToLoad,        ///< Load with an empty incoming buffer.
  ControlDenied,        ///< An authorisation request for control that could not be granted.
  SessionLimit,         ///< VsmConfig::max_sessions sessions are open.
  NoSuchStation         ///< A payload command (#200/#201/#206) to a station the vehicle lacks
                        ///< (or, for #206, one without a door); a Caution alert names it.
};
inline constexpr std::size_t kRefusalReasonCount = 15;  ///< Number of RefusalReason values.
/// @return the enumerator name.
const char* to_string(RefusalReason r);

/// VSM counters.
struct VsmStats {
  std::array<std::uint64_t, kDropReasonCount> dropped{};     ///< By DropReason.
  std::array<std::uint64_t, kRefusalReasonCount> refused{};  ///< By RefusalReason.
  std::uint64_t datagrams_in{0};       ///< Datagrams handled.
  std::uint64_t frames_accepted{0};    ///< Frames that reached the VSM logic and were acted on.
  std::uint64_t commands_to_vehicle{0};  ///< Commands passed to a vehicle.
  std::uint64_t datagrams_out{0};      ///< Datagrams sent.
  std::uint64_t frames_out{0};         ///< Frames sent.
  std::uint64_t send_failures{0};      ///< Transport::send() not Sent.
  std::uint64_t encode_failures{0};    ///< Frames the codec could not encode (not sent).
  std::uint64_t link_losses{0};        ///< Sessions ended by timeout.
  std::uint64_t bytes_in{0};           ///< Bytes of the datagrams handled.
  std::uint64_t bytes_out{0};          ///< Bytes of the datagrams sent.
  std::uint64_t frames_withheld{0};    ///< Frames not sent to a pending CUCS: over its byte budget.
  std::uint64_t log_lines_suppressed{0};  ///< Log lines folded into a later "... and N more".
  std::uint64_t cucs_restarts{0};      ///< Bindings moved by the restart policy (VsmConfig::restart_from_same_host).
  /// @return the counter of r.
  [[nodiscard]] std::uint64_t count(DropReason r) const {
    return dropped[static_cast<std::size_t>(r)];
  }
  /// @return the counter of r.
  [[nodiscard]] std::uint64_t count(RefusalReason r) const {
    return refused[static_cast<std::size_t>(r)];
  }
  /// @return all drops.
  [[nodiscard]] std::uint64_t total_dropped() const;
  /// @return all refusals.
  [[nodiscard]] std::uint64_t total_refused() const;
};

/// The VSM core (see file comment).
class Vsm {
 public:
  /// @param config settings; validated.
  /// @param transport where datagrams go (and come from, in service()); must outlive the Vsm.
  /// @throws vsm::Error naming the bad option.
  Vsm(const VsmConfig& config, Transport& transport);
  ~Vsm();
  Vsm(const Vsm&) = delete;
  Vsm& operator=(const Vsm&) = delete;
  Vsm(Vsm&&) noexcept;
  Vsm& operator=(Vsm&&) noexcept;

  /// Put a vehicle behind this VSM.
  /// @param vehicle must outlive the Vsm; its identity() and capabilities() are read now.
  /// @param config its settings.
  /// @throws vsm::Error when its ID is 0, broadcast or already present, or a rate is negative,
  ///         not finite or above VsmConfig::max_rate_hz.
  void add_vehicle(VehicleInterface& vehicle, VehicleConfig config);
  /// Take a vehicle from behind this VSM: its sessions (and any control or static monitor of
  /// it) end without a message, its incoming mission is dropped; nothing of it is sent again.
  /// The vehicle object may be destroyed after this call.
  /// @param vehicle_id its STANAG Vehicle ID.
  /// @return false (and nothing changed) when no vehicle has that ID.
  bool remove_vehicle(std::uint32_t vehicle_id);

  /// Freeze the time stamp of the frames sent (e.g. while the simulation behind is paused):
  /// while set, every frame carries `time_stamp_unix_s` instead of the time given to
  /// service()/poll(); timeouts and rates still run on that time. nullopt returns to it.
  /// @param time_stamp_unix_s Unix time [s], or nullopt.
  void set_fixed_time_stamp(std::optional<double> time_stamp_unix_s);

  /// Handle one received datagram (untrusted). Never throws.
  /// @param datagram its bytes.
  /// @param from its source address.
  /// @param now_s current time, Unix seconds [s] (also the time stamp of replies).
  void handle_datagram(std::span<const std::uint8_t> datagram, const Endpoint& from,
                       double now_s);
  /// Periodic work: timeouts, alerts, paced transfers, scheduled status. Never throws.
  /// @param now_s current time, Unix seconds [s]; should not go backwards.
  void poll(double now_s);
  /// Receive what the transport holds (at most max_datagrams), handle it, then poll().
  /// @return datagrams handled.
  std::size_t service(double now_s, std::size_t max_datagrams = 1024);

  /// Time source for service_wait(): returns the current time, Unix seconds [s]. A test passes
  /// a fake clock (a lambda reading its own variable).
  using Clock = std::function<double()>;
  /// @return the earliest time [s] (same clock as poll()) at which poll() has work: the next
  ///         scheduled status message of any session, the next session timeout, or the last
  ///         time seen when work is already due (a transfer in progress, a session just opened
  ///         or rescheduled). +infinity when nothing is scheduled. Alerts raised by a vehicle
  ///         are collected at the next poll(), so bound waits with service_wait()'s max_wait_s.
  [[nodiscard]] double next_deadline_s() const;
  /// One iteration of an event-driven loop: wait on the transport (Transport::wait_readable)
  /// until a datagram arrives, the next deadline (next_deadline_s()) or max_wait_s, whichever
  /// comes first; then read the clock again and service() at that time. A datagram is handled
  /// (and the command reaches the vehicle) as soon as the transport reports it, with no poll
  /// interval in between. With a transport that cannot block (InMemoryTransport) it returns at
  /// once, which keeps tests deterministic under a fake clock. Never throws unless the clock does.
  /// @param clock current time, Unix seconds [s].
  /// @param max_wait_s longest wait [s] (e.g. to step a simulation); <= 0 never waits.
  /// @param max_datagrams as service().
  /// @return datagrams handled.
  std::size_t service_wait(const Clock& clock, double max_wait_s,
                           std::size_t max_datagrams = 1024);

  /// Make a CUCS a monitor of a vehicle without an authorisation exchange (for Ed 3 links,
  /// which have no public authorisation messages). It never times out; status messages the
  /// edition lacks are skipped for it.
  /// @throws vsm::Error for an unknown vehicle or a broadcast CUCS ID.
  void add_static_monitor(std::uint32_t vehicle_id, std::uint32_t cucs_id, const Endpoint& at,
                          double now_s);

  /// @return the counters.
  [[nodiscard]] const VsmStats& stats() const;
  /// @return the codec's decode counters (why frames were Malformed).
  [[nodiscard]] const DecodeStats& decode_stats() const;
  /// @return the CUCS controlling a vehicle (LOI 4/5), if any.
  [[nodiscard]] std::optional<std::uint32_t> controller(std::uint32_t vehicle_id) const;
  /// @return the CUCS controlling a payload station, if any.
  [[nodiscard]] std::optional<std::uint32_t> station_controller(std::uint32_t vehicle_id,
                                                                int station) const;
  /// @return the levels granted to a CUCS for a vehicle (empty when none).
  [[nodiscard]] LoiSet granted_loi(std::uint32_t vehicle_id, std::uint32_t cucs_id) const;
  /// @return the incoming (being uploaded) mission of a vehicle, or null (valid until the next
  ///         call into the Vsm).
  [[nodiscard]] const Mission* incoming_mission(std::uint32_t vehicle_id) const;
  /// @return refusals counted for one CUCS (all vehicles), by RefusalReason.
  [[nodiscard]] std::array<std::uint64_t, kRefusalReasonCount> refusals_for(
      std::uint32_t cucs_id) const;
  /// @return the number of sessions (CUCS, vehicle) holding at least one level.
  [[nodiscard]] std::size_t session_count() const;
  /// @return CUCS IDs known now (pending + established + static monitors).
  [[nodiscard]] std::size_t cucs_count() const;
  /// @return CUCS known now that are not yet established (see VsmConfig).
  [[nodiscard]] std::size_t pending_cucs_count() const;
  /// @return sources whose datagram rate is tracked now.
  [[nodiscard]] std::size_t tracked_source_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsm
