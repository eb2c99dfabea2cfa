// The VSM core: the public Vsm API over Vsm::Impl (vsm_impl.hpp), whose parts live in
// vsm_sessions.cpp, vsm_transfers.cpp, vsm_commands.cpp and vsm_output.cpp.
#include "vsm/vsm.hpp"

#include "vsm_impl.hpp"

namespace vsm {

Vsm::Impl::Impl(const VsmConfig& c, Transport& t) : cfg(c), transport(&t) {
  std::string why;
  if (!cfg.is_valid(&why)) throw Error(why);
  codec = make_codec(cfg.edition, cfg.codec);
  drop_logged_s.fill(-1e300);
  refusal_logged_s.fill(-1e300);
  global_bucket.tokens = cfg.global_burst;
}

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
