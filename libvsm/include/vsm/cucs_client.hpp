/// @file
/// vsm::CucsClient: the CUCS side of the link, as a helper for ground-station programs, tests and
/// bindings. It discovers vehicles, requests levels of interoperability, sends commands, uploads
/// and downloads missions, requests field configuration, keeps its sessions alive, and tracks
/// everything it receives per vehicle (last message of each kind, alerts, mission transfer,
/// field configuration answers, acknowledgements).
///
/// Polled like the Vsm: poll(now) drains the transport on the calling thread and sends the
/// keep-alive (a Generic Information Request for message 0, per vehicle with a grant, every
/// keepalive_interval_s). Thread-compatible: one thread. Edition 2.5 (the authorisation, command
/// and mission messages exist only there in this library).
///
///     vsm::CucsClientConfig c; c.cucs_id = 0x0700FF01; c.vsm = vsm::Endpoint::parse("127.0.0.1:4586");
///     vsm::CucsClient cucs{c, transport};
///     cucs.discover(now_s);                       // -> vehicles() after poll()
///     vsm::LoiSet loi; loi.add(2); loi.add(4);
///     cucs.request_loi(0x07000101, loi, vsm::ControlledStationMode::RequestControl, {}, now_s);
///     cucs.upload_mission(0x07000101, mission, now_s);
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "vsm/codec.hpp"
#include "vsm/mission.hpp"
#include "vsm/transport.hpp"

namespace vsm {

/// CucsClient settings (slot table: name, type, unit, default).
/// | option               | type        | unit | default     | meaning                              |
/// |----------------------|-------------|------|-------------|--------------------------------------|
/// | cucs_id              | U4          |      | 0x0700FF01  | this CUCS's ID                       |
/// | vsm                  | Endpoint    |      | 127.0.0.1:4586 | where requests go until a vehicle answers (unicast, broadcast or group) |
/// | vsm_id               | U4          |      | 0xFFFFFFFF  | VSM ID put in #1 (broadcast = any)   |
/// | codec                | CodecConfig |      | defaults    | Ed 2.5 codec options                 |
/// | keepalive_interval_s | double      | s    | 1           | keep-alive period (0 = none)         |
/// | discovery_retry_interval_s | double | s   | 0.25        | discover() repeats its #1 this often until a Vehicle ID arrives ... |
/// | discovery_retry_for_s | double     | s    | 5           | ... for at most this long (0 = once) |
/// | transfer_retry_s     | double      | s    | 2           | a mission transfer without progress this long is tried again (> 0) |
/// | transfer_attempts    | int         |      | 5           | tries of one upload or download before it fails (>= 1) |
/// | upload_datagram_gap_s | double     | s    | 0.02        | the datagrams of one upload go this far apart (0: at once), so a link that reorders rarely delivers the Load before the items; the next is sent by poll() |
/// | verify_upload        | bool        |      | true        | an upload counts as complete only when a download gives the same mission back |
/// | vsm_numbers_frames   | bool        |      | true        | the VSM's Message Instance IDs count up by one per CUCS and message type, and each download datagram ends with its #900 (libvsm's Vsm does both): transfers are checked for lost, duplicated and reordered datagrams. false: accepted as they come (VehicleView::TransferOutcome::verified false). With detect_frame_numbering this is only the assumption until a vehicle's frames tell |
/// | detect_frame_numbering | bool      |      | true        | per VSM (source address), from its first 8 pairs of consecutive frames of one type (any vehicle): numbered when at least half step the Message Instance ID by exactly one, else (e.g. another Ed 2.5 VSM that sends 0, or one counter for all types) treated as vsm_numbers_frames false, upload not checked by download (VehicleView::frames_numbered) |
/// | session_timeout_s    | double      | s    | 5           | the VSM's session timeout (VsmConfig::cucs_timeout_s): a vehicle silent this long is shown as link lost, its session as ended (> 0) |
struct CucsClientConfig {
  std::uint32_t cucs_id{0x0700FF01u};
  Endpoint vsm{0x7F000001u, 4586};
  std::uint32_t vsm_id{kBroadcastId};
  CodecConfig codec;
  double keepalive_interval_s{1.0};
  double discovery_retry_interval_s{0.25};
  double discovery_retry_for_s{5.0};
  double session_timeout_s{5.0};
  double transfer_retry_s{2.0};
  int transfer_attempts{5};
  double upload_datagram_gap_s{0.02};
  bool verify_upload{true};
  bool vsm_numbers_frames{true};
  bool detect_frame_numbering{true};
};

/// How a mission transfer (upload or download) ended.
enum class TransferState : std::uint8_t {
  None,        ///< None requested.
  InProgress,  ///< Being tried (see TransferOutcome::attempts).
  Complete,    ///< Whole: every item, in order, once (verified unless vsm_numbers_frames is false).
  Failed       ///< Given up or refused: TransferOutcome::reason says why.
};
/// @return the enumerator name.
const char* to_string(TransferState s);

/// The outcome of the last upload or download of a vehicle.
struct TransferOutcome {
  TransferState state{TransferState::None};  ///< Where it stands.
  int attempts{0};        ///< Tries so far (each a full exchange).
  bool verified{false};   ///< Complete and checked (numbered frames; upload: downloaded back).
  std::string reason;     ///< Why it failed, or why the last try was repeated.
};

/// The link to a vehicle as the client sees it.
enum class LinkState : std::uint8_t {
  Unknown,  ///< Nothing heard from the vehicle yet.
  Up,       ///< Heard within CucsClientConfig::session_timeout_s.
  Lost      ///< Silent for longer: the VSM has (or will have) ended the session; data are stale.
};
/// @return the enumerator name.
const char* to_string(LinkState s);

/// Direction of the mission transfer a vehicle view is following.
enum class MissionTransfer : std::uint8_t { None, Uploading, Downloading };

/// What the client knows about one vehicle.
struct VehicleView {
  std::uint32_t vehicle_id{0};                      ///< Vehicle ID.
  Endpoint vsm;                                     ///< Address its messages come from.
  std::optional<VehicleId> identity;                ///< Last Vehicle ID (#20).
  std::optional<VsmAuthorisationResponse> authorisation;  ///< Last response (#21).
  std::map<MessageKind, Message> last;              ///< Last message of each kind received.
  std::map<MessageKind, std::uint64_t> counts;      ///< Messages received, by kind.
  std::vector<SubsystemStatusAlert> alerts;         ///< Every alert received, oldest first.
  std::vector<Message> field_configuration;         ///< #1300-#1303 received, in order.
  /// #1300-#1303 known lost: gaps in the VSM's per-CUCS Message Instance IDs of those types
  /// (vsm_numbers_frames), less the ones a late (reordered) frame filled. Does not see answers
  /// lost after the last one received.
  std::size_t field_configuration_missing{0};
  std::uint64_t field_configuration_duplicates{0};  ///< #1300-#1303 dropped as duplicates.
  std::vector<MessageAcknowledgement> acknowledgements;  ///< #1400 received, in order.
  MissionTransfer transfer{MissionTransfer::None};  ///< Transfer in progress.
  std::optional<MissionUploadDownloadStatus> mission_status;  ///< Last #900.
  /// Items received since the last download request, and the Mission ID of the Vehicle ID
  /// (#20) the VSM sends ahead of them.
  Mission downloaded;
  bool download_complete{false};  ///< The last download ended with #900 Complete.
  bool upload_complete{false};    ///< The last upload is complete (see upload_outcome).
  TransferOutcome upload_outcome;    ///< The last upload.
  TransferOutcome download_outcome;  ///< The last download (not the upload's check).
  double last_heard_s{-1.0};      ///< Time [s] (poll clock) of the last frame from it; < 0: never.
  LinkState link{LinkState::Unknown};  ///< Link state, updated by poll().
  std::uint64_t link_losses{0};   ///< Times the link went Up -> Lost.
  /// Whether this vehicle's VSM numbers its frames as libvsm does (see
  /// CucsClientConfig::detect_frame_numbering); empty until decided (or detection is off).
  std::optional<bool> frames_numbered;
  /// @return the age [s] of what was last heard at time now_s (infinity when nothing was).
  [[nodiscard]] double data_age_s(double now_s) const {
    return last_heard_s < 0.0 ? std::numeric_limits<double>::infinity() : now_s - last_heard_s;
  }
  /// @return the last message of type T, or null (valid until the next poll()).
  template <class T>
  [[nodiscard]] const T* get() const {
    for (const auto& [k, m] : last) {
      if (const T* p = std::get_if<T>(&m)) return p;
    }
    return nullptr;
  }
  /// @return messages of kind k received.
  [[nodiscard]] std::uint64_t count(MessageKind k) const {
    auto it = counts.find(k);
    return it == counts.end() ? 0 : it->second;
  }
};

/// The CUCS helper (see file comment).
class CucsClient {
 public:
  /// @param config settings.
  /// @param transport must outlive the client.
  /// @throws vsm::Error when config.codec is invalid or cucs_id is 0 or broadcast.
  CucsClient(const CucsClientConfig& config, Transport& transport);
  ~CucsClient();
  CucsClient(const CucsClient&) = delete;
  CucsClient& operator=(const CucsClient&) = delete;
  CucsClient(CucsClient&&) noexcept;
  CucsClient& operator=(CucsClient&&) noexcept;

  /// Broadcast discovery: #1 to Vehicle ID 0xFFFFFFFF; answers arrive as Vehicle ID (#20).
  void discover(double now_s);
  /// Request levels of interoperability (#1).
  /// @param vehicle_id the vehicle.
  /// @param levels e.g. {2, 4}.
  /// @param mode RequestControl, OverrideControl or Relinquish.
  /// @param stations payload stations (LOI 3).
  void request_loi(std::uint32_t vehicle_id, LoiSet levels, ControlledStationMode mode,
                   StationSet stations, double now_s);
  /// Send any message to a vehicle (header time now_s, our CUCS ID).
  /// @param ack_requested set the header's ack flag (meaningful in Ed 3 only).
  /// @return the encode outcome (nothing is sent unless ok()).
  EncodeResult send(std::uint32_t vehicle_id, const Message& message, double now_s,
                    bool ack_requested = false);
  /// Send several messages, packed into as few datagrams as fit 548 bytes, in order.
  /// @return the first failed encode, or Ok.
  EncodeResult send_all(std::uint32_t vehicle_id, const std::vector<Message>& messages,
                        double now_s);
  /// Upload a mission: #800 Cancel (which empties the VSM's incoming buffer), every item in
  /// order, then #800 Load Mission with its ID. The outcome is VehicleView::upload_outcome:
  /// Complete once the VSM answered #900 Complete and (verify_upload) a download gave the same
  /// mission back; an exchange without an answer within transfer_retry_s, a refusal that may
  /// come from a lost item, or a different mission back is tried again, up to
  /// transfer_attempts; a loiter type or mode the vehicle lacks (its NOT SUPPORTED alert) fails
  /// at once. Failed says why (the VSM's alert text when it sent one).
  EncodeResult upload_mission(std::uint32_t vehicle_id, const Mission& mission, double now_s);
  /// Request the current mission (#800 Download Mission); items collect in
  /// VehicleView::downloaded, which is set only when the download is whole
  /// (VehicleView::download_outcome Complete: the Vehicle ID with the Mission ID and every
  /// datagram up to #900 Complete, checked by their #900 instance IDs, duplicates dropped, order
  /// restored). A lost datagram or no answer within transfer_retry_s: requested again, up to
  /// transfer_attempts, then Failed with the reason.
  EncodeResult download_mission(std::uint32_t vehicle_id, double now_s);
  /// Request the items of one waypoint (#800 Download Single Waypoint).
  EncodeResult download_waypoint(std::uint32_t vehicle_id, std::uint16_t waypoint_number,
                                 double now_s);
  /// Field Configuration Request (#1200); answers collect in VehicleView::field_configuration.
  EncodeResult request_field_configuration(std::uint32_t vehicle_id,
                                           FieldConfigurationRequestType type, double now_s,
                                           std::uint32_t message = 0, std::uint8_t field = 0);
  /// Receive and track everything waiting; send keep-alives when due.
  /// @return datagrams received.
  std::size_t poll(double now_s);

  /// Called for every frame received for us (after tracking), on the poll() thread.
  void set_message_handler(std::function<void(const Header&, const Message&)> handler);
  /// @return the vehicle views, by vehicle ID.
  [[nodiscard]] const std::map<std::uint32_t, VehicleView>& vehicles() const;
  /// @return one vehicle's view, or null (valid until the next poll()).
  [[nodiscard]] const VehicleView* vehicle(std::uint32_t vehicle_id) const;
  /// Forget what was received for a vehicle (alerts, counts, field configuration, acks).
  void clear_received(std::uint32_t vehicle_id);
  /// @return true when the last #21 for this vehicle says we control it (LOI 4 or 5 granted)
  ///         and the link is not Lost (once the vehicle has been silent for
  ///         CucsClientConfig::session_timeout_s, the VSM has ended the session: the grant is
  ///         cleared and keep-alives stop until the next request_loi()).
  [[nodiscard]] bool in_control(std::uint32_t vehicle_id) const;
  /// @return the decode counters of received datagrams.
  [[nodiscard]] const DecodeStats& decode_stats() const;
  /// @return frames received that were addressed to another CUCS (ignored).
  [[nodiscard]] std::uint64_t frames_for_others() const;
  /// @return the configuration.
  [[nodiscard]] const CucsClientConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsm
