// CucsClient: the CUCS side helper.
#include "vsm/cucs_client.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "log_impl.hpp"
#include "vsm/error.hpp"

namespace vsm {
namespace {
constexpr std::size_t kFrameBytes = 640;

std::optional<MissionItem> as_item(const Message& m) {
  std::optional<MissionItem> out;
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_constructible_v<MissionItem, T>) out = MissionItem{x};
      },
      m);
  return out;
}

// One download datagram's part for a vehicle: its items and its #900.
struct DatagramPart {
  std::vector<MissionItem> items;
  std::optional<MissionUploadDownloadStatus> status;
  std::uint32_t status_instance{0};
};

struct DownloadState {
  bool active{false};
  bool for_upload{false};  // the check of an upload
  MissionPlanMode mode{MissionPlanMode::DownloadMission};
  std::uint16_t waypoint{0};
  int attempts{0};
  double last_progress_s{0.0};
  std::uint32_t baseline900{0};  // highest #900 instance ID heard before the request
  std::uint32_t baseline20{0};
  bool got_id{false};
  FixedString<19> mission_id;
  bool complete_seen{false};
  std::uint32_t complete_instance{0};
  std::map<std::uint32_t, std::vector<MissionItem>> groups;  // by the #900 closing the datagram
  std::vector<MissionItem> loose;                             // items in datagrams without #900
  std::uint64_t stale{0}, duplicates{0};
  std::string last_reason;
};

struct UploadState {
  bool active{false};
  Mission mission;
  int attempts{0};
  double last_progress_s{0.0};
  std::uint32_t baseline900{0};
  std::size_t alerts_at_start{0};
  std::vector<std::vector<std::uint8_t>> paced;  // datagrams of this attempt still to send
  std::size_t next_paced{0};
  double next_send_s{0.0};
};

// Frame numbering detection for one VSM (one source address): the last instance ID per kind
// (a VSM numbers per CUCS and type, across its vehicles), steps of exactly one and others.
struct NumberingEvidence {
  std::map<MessageKind, std::uint32_t> last;
  int steps_by_one{0};
  int other_steps{0};
  std::optional<bool> numbered;
};

struct Tracker {
  std::map<MessageKind, std::uint32_t> field_last;            // highest instance ID per kind
  std::map<MessageKind, std::set<std::uint32_t>> field_missing;  // IDs skipped, not yet seen
  std::uint32_t highest900{0};
  std::uint32_t highest20{0};
  DownloadState dl;
  UploadState ul;
};
}  // namespace

struct CucsClient::Impl {
  CucsClientConfig cfg;
  Transport* transport;
  std::unique_ptr<Codec> codec;
  std::map<std::uint32_t, VehicleView> views;
  std::function<void(const Header&, const Message&)> handler;
  std::array<std::uint32_t, kMessageKindCount> instance{};
  std::uint64_t for_others{0};
  double next_keepalive_s{0.0};
  // Discovery is repeated until a Vehicle ID arrives (UDP may lose it, and a bounded VSM pays
  // its answers to a new CUCS from the bytes that CUCS sent).
  double discovery_until_s{-1.0};
  double next_discovery_s{0.0};
  std::uint64_t vehicle_ids_at_discovery{0};
  std::uint64_t vehicle_ids_seen{0};
  std::map<std::uint32_t, Tracker> trackers;
  std::map<std::uint32_t, DatagramPart> rx_parts;  // of the datagram being decoded, by vehicle
  Header rx_header;
  Message rx_message;

  void send_discovery(double now_s);
  double rx_now_s{0.0};

  std::map<std::uint64_t, NumberingEvidence> numbering;  // by source address:port
  static std::uint64_t source_key(const Endpoint& e) {
    return (static_cast<std::uint64_t>(e.address) << 16) | e.port;
  }

  // Whether the frames of this vehicle's VSM are numbered one by one per CUCS and type.
  bool numbered(std::uint32_t id) {
    if (!cfg.detect_frame_numbering) return cfg.vsm_numbers_frames;
    const auto v = views.find(id);
    if (v == views.end() || !v->second.frames_numbered) return cfg.vsm_numbers_frames;
    return *v->second.frames_numbered;
  }

  // Detection: decided from the first 8 pairs of consecutive frames of one kind from one VSM.
  static constexpr int kNumberingPairs = 8;
  void observe_numbering(VehicleView& v, const Endpoint& from, MessageKind k, std::uint32_t instance_id) {
    if (!cfg.detect_frame_numbering) return;
    NumberingEvidence& e = numbering[source_key(from)];
    if (!e.numbered) {
      auto [it, fresh] = e.last.try_emplace(k, instance_id);
      if (!fresh) {
        if (instance_id == it->second + 1) {
          ++e.steps_by_one;
        } else {
          ++e.other_steps;
        }
        it->second = instance_id;
        if (e.steps_by_one + e.other_steps >= kNumberingPairs) {
          e.numbered = 2 * e.steps_by_one >= kNumberingPairs;
          e.last.clear();
        }
      }
    }
    v.frames_numbered = e.numbered;
  }

  // ---- mission transfers ------------------------------------------------------------------
  void sync_view(VehicleView& v, const Tracker& t) {
    v.transfer = t.ul.active ? MissionTransfer::Uploading
                 : t.dl.active ? MissionTransfer::Downloading
                               : MissionTransfer::None;
  }

  void send_download_request(std::uint32_t id, Tracker& t, double now_s) {
    DownloadState& d = t.dl;
    ++d.attempts;
    d.last_progress_s = now_s;
    d.baseline900 = t.highest900;
    d.baseline20 = t.highest20;
    d.got_id = false;
    d.mission_id = FixedString<19>{};
    d.complete_seen = false;
    d.groups.clear();
    d.loose.clear();
    MissionUploadCommand c;
    c.mission_plan_mode = d.mode;
    c.waypoint_number = d.waypoint;
    (void)send_all(id, {c}, now_s, false);
  }

  void start_download(std::uint32_t id, MissionPlanMode mode, std::uint16_t wp, bool for_upload,
                      double now_s) {
    VehicleView& v = views[id];
    v.vehicle_id = id;
    Tracker& t = trackers[id];
    t.dl = DownloadState{};
    t.dl.active = true;
    t.dl.for_upload = for_upload;
    t.dl.mode = mode;
    t.dl.waypoint = wp;
    if (!for_upload) {
      v.download_complete = false;
      v.downloaded = Mission{};
      v.download_outcome = TransferOutcome{TransferState::InProgress, 0, false, {}};
    }
    send_download_request(id, t, now_s);
    if (!for_upload) v.download_outcome.attempts = t.dl.attempts;
    sync_view(v, t);
  }

  void download_done(std::uint32_t id, VehicleView& v, Tracker& t, bool ok, bool verified,
                     const std::string& reason, double now_s) {
    DownloadState d = std::move(t.dl);
    t.dl = DownloadState{};
    if (d.for_upload) {
      sync_view(v, t);
      upload_checked(id, v, t, ok, d, reason, now_s);
      return;
    }
    v.download_outcome.state = ok ? TransferState::Complete : TransferState::Failed;
    v.download_outcome.attempts = d.attempts;
    v.download_outcome.verified = ok && verified;
    v.download_outcome.reason = reason;
    v.download_complete = ok;
    if (ok) v.downloaded = assemble(d);
    sync_view(v, t);
  }

  static Mission assemble(const DownloadState& d) {
    Mission m;
    m.mission_id = d.mission_id;
    for (const auto& [k, items] : d.groups) m.items.insert(m.items.end(), items.begin(), items.end());
    m.items.insert(m.items.end(), d.loose.begin(), d.loose.end());
    return m;
  }

  void retry_download(std::uint32_t id, VehicleView& v, Tracker& t, const std::string& why,
                      double now_s) {
    if (t.dl.attempts >= cfg.transfer_attempts) {
      download_done(id, v, t, false, false,
                    why + " (after " + std::to_string(t.dl.attempts) + " attempts)", now_s);
      return;
    }
    t.dl.last_reason = why;
    if (!t.dl.for_upload) v.download_outcome.reason = why;
    send_download_request(id, t, now_s);
    if (!t.dl.for_upload) v.download_outcome.attempts = t.dl.attempts;
  }

  // Whole when the #900s from the first after the request to Complete are all there.
  void evaluate_download(std::uint32_t id, VehicleView& v, Tracker& t, double now_s) {
    DownloadState& d = t.dl;
    if (!d.complete_seen) return;
    if (!numbered(id)) {
      download_done(id, v, t, true, false, "not verified (the VSM does not number its frames)", now_s);
      return;
    }
    const std::uint32_t expected = d.complete_instance - d.baseline900;
    const bool all = d.groups.size() == expected && d.groups.begin()->first == d.baseline900 + 1;
    if (!all || !d.got_id) return;  // wait for the rest (or the retry timeout)
    if (!d.loose.empty()) {
      retry_download(id, v, t, "items outside the VSM's numbered datagrams", now_s);
      return;
    }
    download_done(id, v, t, true, true, {}, now_s);
  }

  void handle_download_part(std::uint32_t id, VehicleView& v, Tracker& t, DatagramPart& part,
                            double now_s) {
    DownloadState& d = t.dl;
    if (!part.status) {
      if (!part.items.empty()) {
        d.loose.insert(d.loose.end(), part.items.begin(), part.items.end());
        d.last_progress_s = now_s;
      }
      return;
    }
    const std::uint32_t k = part.status_instance;
    const bool by_number = numbered(id);
    if (by_number) {
      if (k <= d.baseline900) {  // a late copy from an earlier transfer
        ++d.stale;
        return;
      }
      if (d.groups.count(k) != 0) {  // a duplicate datagram
        ++d.duplicates;
        return;
      }
      d.groups[k] = std::move(part.items);
    } else {
      d.loose.insert(d.loose.end(), part.items.begin(), part.items.end());
    }
    d.last_progress_s = now_s;
    // The VSM refuses a download in its first answer; a later Aborted is another exchange's
    // (a late answer to an upload datagram) and only fills its place in the numbering.
    if (part.status->status == MissionTransferStatus::Aborted &&
        (!by_number || k == d.baseline900 + 1)) {
      // A single waypoint the VSM does not have is a refusal; the whole mission is never
      // refused to a session, so that Aborted is a late answer to another exchange: again.
      if (d.mode == MissionPlanMode::DownloadSingleWaypoint || !by_number) {
        download_done(id, v, t, false, false, "aborted by the VSM" + alert_reason(v, 0), now_s);
      } else {
        retry_download(id, v, t, "an Aborted (#900) in place of the download's first answer", now_s);
      }
      return;
    }
    if (part.status->status == MissionTransferStatus::Complete) {
      d.complete_seen = true;
      d.complete_instance = k;
    }
    evaluate_download(id, v, t, now_s);
  }

  // ": <text>" of the newest VSM-status alert since index `from`, or "".
  static std::string alert_reason(const VehicleView& v, std::size_t from) {
    for (std::size_t i = v.alerts.size(); i > from; --i) {
      const auto& a = v.alerts[i - 1];
      if (a.subsystem_id == SubsystemId::VsmStatus) return ": " + std::string(a.text.view());
    }
    return {};
  }

  void send_upload_attempt(std::uint32_t id, VehicleView& v, Tracker& t, double now_s) {
    UploadState& u = t.ul;
    ++u.attempts;
    u.last_progress_s = now_s;
    u.baseline900 = t.highest900;
    u.alerts_at_start = v.alerts.size();
    v.upload_outcome.attempts = u.attempts;
    std::vector<Message> ms;
    MissionUploadCommand cancel;  // empties the VSM's incoming buffer (a lost Load leaves items)
    cancel.mission_plan_mode = MissionPlanMode::CancelUploadDownload;
    // Without the numbering its Aborted answer cannot be told from a refusal: not sent then.
    if (numbered(id)) ms.emplace_back(cancel);
    for (const auto& item : u.mission.items) {
      std::visit([&](const auto& x) { ms.emplace_back(x); }, item);
    }
    MissionUploadCommand load;
    load.mission_id = u.mission.mission_id;
    load.mission_plan_mode = MissionPlanMode::LoadMission;
    ms.emplace_back(load);
    // The datagrams go upload_datagram_gap_s apart: a link that reorders (jitter) would
    // otherwise often deliver the Load's datagram before the first items.
    u.paced.clear();
    u.next_paced = 0;
    u.next_send_s = now_s + cfg.upload_datagram_gap_s;
    (void)send_all(id, ms, now_s, false, cfg.upload_datagram_gap_s > 0.0 ? &u.paced : nullptr);
  }

  void send_paced(double now_s) {
    for (auto& [id, t] : trackers) {
      UploadState& u = t.ul;
      if (!u.active || u.next_paced >= u.paced.size() || now_s < u.next_send_s) continue;
      (void)transport->send(u.paced[u.next_paced++], destination(id));
      u.next_send_s = now_s + cfg.upload_datagram_gap_s;
      u.last_progress_s = now_s;  // the retry timeout runs from the last datagram
    }
  }

  void upload_done(VehicleView& v, Tracker& t, bool ok, bool verified, const std::string& reason) {
    v.upload_outcome.state = ok ? TransferState::Complete : TransferState::Failed;
    v.upload_outcome.attempts = t.ul.attempts;
    v.upload_outcome.verified = verified;
    v.upload_outcome.reason = reason;
    v.upload_complete = ok;
    t.ul = UploadState{};
    sync_view(v, t);
  }

  void retry_upload(std::uint32_t id, VehicleView& v, Tracker& t, const std::string& why,
                    double now_s) {
    if (t.ul.attempts >= cfg.transfer_attempts) {
      upload_done(v, t, false, false,
                  why + " (after " + std::to_string(t.ul.attempts) + " attempts)");
      return;
    }
    v.upload_outcome.reason = why;
    send_upload_attempt(id, v, t, now_s);
  }

  void upload_checked(std::uint32_t id, VehicleView& v, Tracker& t, bool ok,
                      const DownloadState& d, const std::string& reason, double now_s) {
    if (!t.ul.active) return;
    if (!ok) {
      upload_done(v, t, false, false, "the VSM answered Complete but the mission could not be "
                                      "downloaded back to check it: " + reason);
      return;
    }
    const Mission back = assemble(d);
    const Mission& sent = t.ul.mission;
    std::string diff;
    if (back.items.size() != sent.items.size()) {
      diff = "the VSM holds " + std::to_string(back.items.size()) + " items, " +
             std::to_string(sent.items.size()) + " were sent";
    } else if (back.mission_id.view() != sent.mission_id.view()) {
      diff = "the VSM holds mission ID '" + std::string(back.mission_id.view()) + "'";
    } else {
      for (std::size_t i = 0; i < back.items.size() && diff.empty(); ++i) {
        if (!(back.items[i] == sent.items[i])) diff = "item " + std::to_string(i) + " differs";
      }
    }
    if (diff.empty()) {
      upload_done(v, t, true, true, {});
    } else {
      retry_upload(id, v, t, "checked by download: " + diff, now_s);
    }
  }

  void handle_upload_part(std::uint32_t id, VehicleView& v, Tracker& t, const DatagramPart& part,
                          double now_s) {
    UploadState& u = t.ul;
    if (!part.status) return;
    const std::uint32_t k = part.status_instance;
    const bool by_number = numbered(id);
    if (by_number && k <= u.baseline900) return;  // from an earlier exchange
    const auto st = part.status->status;
    if (st == MissionTransferStatus::InProgress) return;
    u.last_progress_s = now_s;
    if (st == MissionTransferStatus::Complete) {
      if (cfg.verify_upload && by_number) {
        start_download(id, MissionPlanMode::DownloadMission, 0, true, now_s);
      } else {
        upload_done(v, t, true, false, {});
      }
      return;
    }
    // Aborted: the first #900 after the request answers our Cancel.
    if (by_number && k == u.baseline900 + 1) return;
    const std::string why = "aborted by the VSM" + alert_reason(v, u.alerts_at_start);
    // Final when the reason cannot come from a lost frame: a loiter type or mode the vehicle
    // lacks, an item refused for itself, a full buffer. A refused plan may be one with a
    // lost item (the client validated the whole plan): tried again.
    if (why.find("NOT SUPPORTED") != std::string::npos ||
        why.find("ITEM REFUSED") != std::string::npos ||
        why.find("BUFFER FULL") != std::string::npos) {
      upload_done(v, t, false, false, why);
      return;
    }
    retry_upload(id, v, t, why, now_s);
  }

  // After each datagram: its download parts, then upload answers.
  void end_datagram(double now_s) {
    for (auto& [id, part] : rx_parts) {
      auto vit = views.find(id);
      if (vit == views.end()) continue;
      Tracker& t = trackers[id];
      // A datagram belongs to the download when one runs (also the check of an upload), else
      // to the upload; the highest #900 ID is the baseline of a request sent from here on.
      const bool downloading = t.dl.active;
      if (part.status) t.highest900 = std::max(t.highest900, part.status_instance);
      if (downloading) {
        handle_download_part(id, vit->second, t, part, now_s);
      } else if (t.ul.active) {
        handle_upload_part(id, vit->second, t, part, now_s);
      }
    }
    rx_parts.clear();
  }

  void transfer_timeouts(double now_s) {
    for (auto& [id, t] : trackers) {
      auto vit = views.find(id);
      if (vit == views.end()) continue;
      VehicleView& v = vit->second;
      char why[96];
      if (t.dl.active && now_s - t.dl.last_progress_s > cfg.transfer_retry_s) {
        std::snprintf(why, sizeof why, "no complete answer within %.1f s%s", cfg.transfer_retry_s,
                      t.dl.complete_seen ? " (a datagram before #900 Complete is missing)" : "");
        if (t.dl.complete_seen && !t.dl.got_id) {
          std::snprintf(why, sizeof why, "no Vehicle ID (#20) with the Mission ID");
        }
        retry_download(id, v, t, why, now_s);
      } else if (t.ul.active && !t.dl.active && now_s - t.ul.last_progress_s > cfg.transfer_retry_s) {
        std::snprintf(why, sizeof why, "no answer to Load within %.1f s", cfg.transfer_retry_s);
        const bool control = v.authorisation && v.link != LinkState::Lost &&
                             (v.authorisation->loi_granted.has(4) || v.authorisation->loi_granted.has(5));
        if (!control) {  // the VSM refuses an upload without control without a #900: no retry
          upload_done(v, t, false, false,
                      std::string(why) + "; this CUCS does not control the vehicle");
        } else {
          retry_upload(id, v, t, why, now_s);
        }
      }
    }
  }  // poll()'s time, for what is received in it

  // The VSM ends a session after its timeout of silence; when the vehicle has been silent that
  // long, so has the VSM (or the link): the session is over as far as this client can know.
  void update_links(double now_s) {
    for (auto& [id, v] : views) {
      if (v.link != LinkState::Up || now_s - v.last_heard_s <= cfg.session_timeout_s) continue;
      v.link = LinkState::Lost;
      ++v.link_losses;
      if (v.authorisation) {
        v.authorisation->loi_granted = LoiSet{};
        v.authorisation->controlled_station = StationSet{};
        v.authorisation->controlled_station_mode = ControlStatus::NotInControl;
      }
      Tracker& t = trackers[id];
      if (t.dl.active) download_done(id, v, t, false, false, "link lost", now_s);
      if (t.ul.active) upload_done(v, t, false, false, "link lost");
      internal::logger().warn("cucs: vehicle 0x{:08X} silent for {:.1f} s: link lost, session "
                              "ended", id, now_s - v.last_heard_s);
    }
  }

  Impl(const CucsClientConfig& c, Transport& t) : cfg(c), transport(&t) {
    if (cfg.cucs_id == 0 || cfg.cucs_id == kBroadcastId) {
      throw Error("CucsClientConfig: cucs_id must not be 0 or 0xFFFFFFFF");
    }
    if (!std::isfinite(cfg.session_timeout_s) || cfg.session_timeout_s <= 0.0) {
      throw Error("CucsClientConfig: session_timeout_s must be finite and > 0");
    }
    if (!std::isfinite(cfg.transfer_retry_s) || cfg.transfer_retry_s <= 0.0 ||
        cfg.transfer_attempts < 1 || !std::isfinite(cfg.upload_datagram_gap_s) ||
        cfg.upload_datagram_gap_s < 0.0 || cfg.upload_datagram_gap_s > 10.0) {
      throw Error("CucsClientConfig: transfer_retry_s must be finite and > 0, transfer_attempts "
                  ">= 1, upload_datagram_gap_s 0..10 s");
    }
    if (!std::isfinite(cfg.keepalive_interval_s) || cfg.keepalive_interval_s < 0.0 ||
        !std::isfinite(cfg.discovery_retry_interval_s) || cfg.discovery_retry_interval_s <= 0.0 ||
        !std::isfinite(cfg.discovery_retry_for_s) || cfg.discovery_retry_for_s < 0.0) {
      throw Error("CucsClientConfig: keepalive_interval_s and discovery_retry_for_s must be "
                  "finite and >= 0, discovery_retry_interval_s > 0");
    }
    codec = make_codec(Edition::Edition25, cfg.codec);
  }

  Endpoint destination(std::uint32_t vehicle_id) const {
    auto it = views.find(vehicle_id);
    if (it != views.end() && it->second.vsm.port != 0) return it->second.vsm;
    return cfg.vsm;
  }

  EncodeResult send_all(std::uint32_t vehicle_id, const std::vector<Message>& ms, double now_s,
                        bool ack, std::vector<std::vector<std::uint8_t>>* later = nullptr) {
    const Endpoint to = destination(vehicle_id);
    // later: every datagram after the first goes there instead of out (paced by the caller).
    bool sent_one = false;
    auto out = [&](const std::vector<std::uint8_t>& d) {
      if (later && sent_one) {
        later->push_back(d);
      } else {
        (void)transport->send(d, to);
      }
      sent_one = true;
    };
    std::vector<std::uint8_t> datagram;
    std::array<std::uint8_t, kFrameBytes> frame;
    EncodeResult first_error;
    for (const Message& m : ms) {
      Header h;
      h.time_s = now_s;
      h.vehicle_id = vehicle_id;
      h.cucs_id = cfg.cucs_id;
      h.ack_requested = ack;
      h.instance_id = ++instance[m.index()];
      const EncodeResult r = codec->encode(h, m, frame);
      if (!r.ok()) {
        if (first_error.ok()) first_error = r;
        continue;
      }
      if (datagram.size() + r.size > kMaxDatagramBytes) {
        out(datagram);
        datagram.clear();
      }
      datagram.insert(datagram.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(r.size));
    }
    if (!datagram.empty()) out(datagram);
    return first_error;
  }

  void track(const Header& h, const Message& m, const Endpoint& from) {
    if (h.cucs_id != cfg.cucs_id && h.cucs_id != kBroadcastId) {
      ++for_others;
      return;
    }
    VehicleView& v = views[h.vehicle_id];
    v.vehicle_id = h.vehicle_id;
    v.vsm = from;
    v.last_heard_s = rx_now_s;
    v.link = LinkState::Up;
    const MessageKind k = kind_of(m);
    v.last[k] = m;
    ++v.counts[k];
    observe_numbering(v, from, k, h.instance_id);
    switch (k) {
      case MessageKind::VehicleId: {
        ++vehicle_ids_seen;
        v.identity = std::get<VehicleId>(m);
        // A download starts with the vehicle's #20: its Mission ID names the mission sent.
        Tracker& t = trackers[h.vehicle_id];
        if (t.dl.active && (!numbered(h.vehicle_id) || h.instance_id > t.dl.baseline20)) {
          t.dl.got_id = true;
          t.dl.mission_id = v.identity->mission_id;
          t.dl.last_progress_s = rx_now_s;
        }
        t.highest20 = std::max(t.highest20, h.instance_id);
        break;
      }
      case MessageKind::VsmAuthorisationResponse:
        v.authorisation = std::get<VsmAuthorisationResponse>(m);
        break;
      case MessageKind::SubsystemStatusAlert:
        v.alerts.push_back(std::get<SubsystemStatusAlert>(m));
        break;
      case MessageKind::FieldConfigurationIntegerResponse:
      case MessageKind::FieldConfigurationDoubleResponse:
      case MessageKind::FieldConfigurationEnumeratedResponse:
      case MessageKind::FieldConfigurationCommand: {
        Tracker& t = trackers[h.vehicle_id];
        if (numbered(h.vehicle_id)) {
          std::uint32_t& last = t.field_last[k];
          auto& missing = t.field_missing[k];
          if (last != 0 && h.instance_id <= last) {
            if (missing.erase(h.instance_id) == 0) {  // neither new nor a late one: a copy
              ++v.field_configuration_duplicates;
              return;
            }
          } else {
            if (last != 0 && h.instance_id - last <= 4096) {
              for (std::uint32_t i = last + 1; i < h.instance_id; ++i) missing.insert(i);
            }
            last = h.instance_id;
          }
          std::size_t n = 0;
          for (const auto& [kind, ids] : t.field_missing) n += ids.size();
          v.field_configuration_missing = n;
        }
        v.field_configuration.push_back(m);
        break;
      }
      case MessageKind::MessageAcknowledgement:
        v.acknowledgements.push_back(std::get<MessageAcknowledgement>(m));
        break;
      case MessageKind::AvRoute:
      case MessageKind::PositionWaypoint:
      case MessageKind::LoiterWaypoint:
      case MessageKind::PayloadActionWaypoint:
      case MessageKind::AirframeActionWaypoint:
      case MessageKind::VehicleSpecificWaypoint:
        if (auto item = as_item(m)) rx_parts[h.vehicle_id].items.push_back(*item);
        break;
      case MessageKind::MissionUploadDownloadStatus: {
        const auto& s = std::get<MissionUploadDownloadStatus>(m);
        v.mission_status = s;
        DatagramPart& part = rx_parts[h.vehicle_id];
        part.status = s;
        part.status_instance = h.instance_id;
        break;
      }
      default: break;
    }
    if (handler) handler(h, m);
  }
};

CucsClient::CucsClient(const CucsClientConfig& config, Transport& transport)
    : impl_(std::make_unique<Impl>(config, transport)) {}
CucsClient::~CucsClient() = default;
CucsClient::CucsClient(CucsClient&&) noexcept = default;
CucsClient& CucsClient::operator=(CucsClient&&) noexcept = default;

void CucsClient::discover(double now_s) {
  impl_->discovery_until_s = now_s + impl_->cfg.discovery_retry_for_s;
  impl_->next_discovery_s = now_s + impl_->cfg.discovery_retry_interval_s;
  impl_->vehicle_ids_at_discovery = impl_->vehicle_ids_seen;
  impl_->send_discovery(now_s);
}

void CucsClient::Impl::send_discovery(double now_s) {
  CucsAuthorisationRequest r;
  r.vsm_id = kBroadcastId;
  r.controlled_station = StationSet::from_bits(kBroadcastId);
  r.controlled_station_mode = ControlledStationMode::Relinquish;
  Header h;
  h.time_s = now_s;
  h.vehicle_id = kBroadcastId;
  h.cucs_id = cfg.cucs_id;
  h.instance_id = ++instance[0];
  std::array<std::uint8_t, kFrameBytes> frame;
  const EncodeResult e = codec->encode(h, r, frame);
  if (e.ok()) (void)transport->send(std::span(frame.data(), e.size), cfg.vsm);
}

void CucsClient::request_loi(std::uint32_t vehicle_id, LoiSet levels, ControlledStationMode mode,
                             StationSet stations, double now_s) {
  CucsAuthorisationRequest r;
  r.vsm_id = impl_->cfg.vsm_id;
  r.requested_loi = levels;
  r.controlled_station = stations;
  r.controlled_station_mode = mode;
  auto it = impl_->views.find(vehicle_id);
  if (it != impl_->views.end() && it->second.identity) {
    r.vehicle_type = it->second.identity->vehicle_type;
    r.vehicle_subtype = it->second.identity->vehicle_subtype;
    if (r.vsm_id == kBroadcastId) r.vsm_id = it->second.identity->vsm_id;
  }
  (void)send(vehicle_id, r, now_s);
}

EncodeResult CucsClient::send(std::uint32_t vehicle_id, const Message& message, double now_s,
                              bool ack_requested) {
  return impl_->send_all(vehicle_id, {message}, now_s, ack_requested);
}

EncodeResult CucsClient::send_all(std::uint32_t vehicle_id, const std::vector<Message>& messages,
                                  double now_s) {
  return impl_->send_all(vehicle_id, messages, now_s, false);
}

EncodeResult CucsClient::upload_mission(std::uint32_t vehicle_id, const Mission& mission,
                                        double now_s) {
  // Encode everything first: a mission that does not fit the wire is not sent at all.
  std::array<std::uint8_t, kFrameBytes> frame;
  for (const auto& item : mission.items) {
    EncodeResult r;
    std::visit([&](const auto& x) { r = impl_->codec->encode(Header{}, Message{x}, frame); }, item);
    if (!r.ok()) return r;
  }
  VehicleView& v = impl_->views[vehicle_id];
  v.vehicle_id = vehicle_id;
  Tracker& t = impl_->trackers[vehicle_id];
  t.dl = DownloadState{};
  t.ul = UploadState{};
  t.ul.active = true;
  t.ul.mission = mission;
  v.upload_complete = false;
  v.upload_outcome = TransferOutcome{TransferState::InProgress, 0, false, {}};
  impl_->send_upload_attempt(vehicle_id, v, t, now_s);
  impl_->sync_view(v, t);
  return {};
}

EncodeResult CucsClient::download_mission(std::uint32_t vehicle_id, double now_s) {
  impl_->trackers[vehicle_id].ul = UploadState{};
  impl_->start_download(vehicle_id, MissionPlanMode::DownloadMission, 0, false, now_s);
  return {};
}

EncodeResult CucsClient::download_waypoint(std::uint32_t vehicle_id, std::uint16_t waypoint_number,
                                           double now_s) {
  impl_->trackers[vehicle_id].ul = UploadState{};
  impl_->start_download(vehicle_id, MissionPlanMode::DownloadSingleWaypoint, waypoint_number,
                        false, now_s);
  return {};
}

EncodeResult CucsClient::request_field_configuration(std::uint32_t vehicle_id,
                                                     FieldConfigurationRequestType type,
                                                     double now_s, std::uint32_t message,
                                                     std::uint8_t field) {
  FieldConfigurationRequest r;
  r.vsm_id = impl_->cfg.vsm_id;
  r.request_type = type;
  r.requested_message = message;
  r.requested_field = field;
  return send(vehicle_id, r, now_s);
}

std::size_t CucsClient::poll(double now_s) {
  Impl& d = *impl_;
  d.rx_now_s = now_s;
  const std::size_t n = d.transport->receive(
      [&](std::span<const std::uint8_t> bytes, const Endpoint& from) {
        d.codec->decode_datagram(bytes, d.rx_header, d.rx_message,
                                 [&](const FrameResult& r, const Header& h, const Message& m) {
                                   if (r.ok()) d.track(h, m, from);
                                 });
        d.end_datagram(now_s);
      },
      4096);
  d.send_paced(now_s);
  d.transfer_timeouts(now_s);
  d.update_links(now_s);
  if (d.discovery_until_s >= now_s && now_s >= d.next_discovery_s) {
    if (d.vehicle_ids_seen > d.vehicle_ids_at_discovery) {
      d.discovery_until_s = -1.0;  // answered
    } else {
      d.next_discovery_s = now_s + d.cfg.discovery_retry_interval_s;
      d.send_discovery(now_s);
    }
  }
  if (d.cfg.keepalive_interval_s > 0.0 && now_s >= d.next_keepalive_s) {
    d.next_keepalive_s = now_s + d.cfg.keepalive_interval_s;
    for (const auto& [id, v] : d.views) {
      if (!v.authorisation || v.authorisation->loi_granted.mask() == 0) continue;
      GenericInformationRequest keepalive;  // message 0: keep-alive, no answer
      keepalive.vsm_id = d.cfg.vsm_id;
      (void)d.send_all(id, {keepalive}, now_s, false);
    }
  }
  return n;
}

void CucsClient::set_message_handler(std::function<void(const Header&, const Message&)> handler) {
  impl_->handler = std::move(handler);
}

const std::map<std::uint32_t, VehicleView>& CucsClient::vehicles() const { return impl_->views; }

const VehicleView* CucsClient::vehicle(std::uint32_t vehicle_id) const {
  auto it = impl_->views.find(vehicle_id);
  return it == impl_->views.end() ? nullptr : &it->second;
}

void CucsClient::clear_received(std::uint32_t vehicle_id) {
  auto it = impl_->views.find(vehicle_id);
  if (it == impl_->views.end()) return;
  VehicleView& v = it->second;
  v.last.clear();
  v.counts.clear();
  v.alerts.clear();
  v.field_configuration.clear();
  v.field_configuration_missing = 0;
  v.field_configuration_duplicates = 0;
  impl_->trackers[vehicle_id].field_missing.clear();
  v.acknowledgements.clear();
}

const char* to_string(TransferState s) {
  switch (s) {
    case TransferState::None: return "None";
    case TransferState::InProgress: return "InProgress";
    case TransferState::Complete: return "Complete";
    case TransferState::Failed: return "Failed";
  }
  return "unnamed";
}

const char* to_string(LinkState s) {
  switch (s) {
    case LinkState::Unknown: return "Unknown";
    case LinkState::Up: return "Up";
    case LinkState::Lost: return "Lost";
  }
  return "unnamed";
}

bool CucsClient::in_control(std::uint32_t vehicle_id) const {
  const VehicleView* v = vehicle(vehicle_id);
  return v && v->authorisation && v->link != LinkState::Lost &&
         (v->authorisation->loi_granted.has(4) || v->authorisation->loi_granted.has(5));
}

const DecodeStats& CucsClient::decode_stats() const { return impl_->codec->stats(); }
std::uint64_t CucsClient::frames_for_others() const { return impl_->for_others; }
const CucsClientConfig& CucsClient::config() const { return impl_->cfg; }

}  // namespace vsm
