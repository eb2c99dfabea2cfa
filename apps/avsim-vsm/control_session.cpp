// avsim-vsm's control commands carried out on the running simulation (control_session.hpp).
#include "control_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "avsim/failures.hpp"
#include "avsim/scenario.hpp"
#include "vsm/error.hpp"
#include "vsm/transport.hpp"

namespace avsim_vsm_app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

// Failure kinds in force on a vehicle: begun and not ended, from its failure log.
std::vector<std::string> active_failures(const avsim::SimulatedVehicle& v) {
  std::map<avsim::FailureKind, int> depth;
  for (const auto& e : v.failure_log()) depth[e.failure.kind] += e.begins ? 1 : -1;
  std::vector<std::string> out;
  for (const auto& [k, n] : depth) {
    if (n > 0) out.emplace_back(avsim::to_string(k));
  }
  return out;
}

}  // namespace

SimulationControl::SimulationControl(SimulationParts parts, double speed, double wall_s,
                                     double unix_s)
    : parts_(std::move(parts)), speed_(speed) {
  wind_from_rad_ = parts_.world->options().wind_from_rad;
  wind_speed_m_s_ = parts_.world->options().wind_speed_m_s;
  next_vehicle_id_ = parts_.vehicle_id_base;
  for (std::size_t i = 0; i < parts_.world->size(); ++i) attach(i, next_vehicle_id_++, unix_s);
  base_wall_s_ = wall_s;
  base_sim_s_ = parts_.world->time_s();
}

SimulationControl::~SimulationControl() {
  for (const auto& a : adapters_) parts_.core->remove_vehicle(a->vehicle_id());
  if (pcap_) {
    parts_.recorder->set_writer(nullptr);
    pcap_->flush();
  }
}

void SimulationControl::attach(std::size_t index, std::uint32_t vehicle_id, double unix_s) {
  auto a = std::make_unique<avsim_vsm::SimulatedVehicleAdapter>(parts_.world->vehicle(index),
                                                                vehicle_id, parts_.epoch_unix_s);
  a->attach_world(parts_.world);  // follow-the-lead and store alerts (#1100)
  parts_.core->add_vehicle(*a, parts_.vehicle_config);
  for (const auto& [cucs, at] : parts_.static_monitors) {
    parts_.core->add_static_monitor(vehicle_id, cucs, vsm::Endpoint::resolve(at), unix_s);
  }
  adapters_.insert(adapters_.begin() + static_cast<std::ptrdiff_t>(index), std::move(a));
  for (FlightGearTarget& t : flightgear_) {
    if (!t.output && t.vehicle == parts_.world->vehicle(index).id()) {
      t.output = std::make_unique<avsim::FlightGearOutput>(parts_.world->vehicle(index), t.options);
    }
  }
}

void SimulationControl::add_flightgear(const avsim::FlightGearOptions& options, std::string vehicle) {
  if (vehicle.empty()) {
    if (parts_.world->size() == 0) throw avsim::Error("--flightgear: the scenario has no vehicle");
    vehicle = parts_.world->vehicle(0).id();
  }
  const std::size_t i = index_of(vehicle);
  FlightGearTarget t;
  t.options = options;
  t.vehicle = vehicle;
  t.output = std::make_unique<avsim::FlightGearOutput>(parts_.world->vehicle(i), options);
  t.output->send_now();
  flightgear_.push_back(std::move(t));
}

std::uint64_t SimulationControl::flightgear_packets(std::size_t i) const {
  const FlightGearTarget& t = flightgear_.at(i);
  return t.sent_before + (t.output ? t.output->packets_sent() : 0);
}

void SimulationControl::detach(std::size_t index) {
  for (FlightGearTarget& t : flightgear_) {
    if (t.output && t.vehicle == parts_.world->vehicle(index).id()) {
      t.sent_before += t.output->packets_sent();
      t.output.reset();
    }
  }
  parts_.core->remove_vehicle(adapters_[index]->vehicle_id());
  adapters_.erase(adapters_.begin() + static_cast<std::ptrdiff_t>(index));
  parts_.world->remove_vehicle(index);
}

std::size_t SimulationControl::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < parts_.world->size(); ++i) {
    if (parts_.world->vehicle(i).id() == id) return i;
  }
  std::string known;
  for (std::size_t i = 0; i < parts_.world->size(); ++i) known += (i ? ", " : "") + parts_.world->vehicle(i).id();
  throw ControlError("no vehicle '" + id + "' (vehicles: " + (known.empty() ? "none" : known) + ")");
}

void SimulationControl::apply_wind(avsim::SimulatedVehicle& v) const {
  v.vehicle().model().wind().set_steady_wind_from(wind_from_rad_, wind_speed_m_s_);
}

void SimulationControl::step_frames(std::uint64_t n) {
  for (std::uint64_t i = 0; i < n; ++i) {
    parts_.world->step();
    for (auto& a : adapters_) a->update();
    for (FlightGearTarget& t : flightgear_) {
      if (t.output) (void)t.output->update();
    }
  }
}

void SimulationControl::rebase(double wall_s) {
  base_wall_s_ = wall_s;
  base_sim_s_ = parts_.world->time_s();
}

int SimulationControl::advance(double wall_s, double end_s, int max_steps) {
  if (paused_) return 0;
  const double step_s = parts_.world->options().step_s;
  const double target_s = base_sim_s_ + (wall_s - base_wall_s_) * speed_;
  int n = 0;
  for (; parts_.world->time_s() + 0.5 * step_s < target_s && n < max_steps; ++n) {
    if (end_s > 0.0 && parts_.world->time_s() >= end_s) break;
    step_frames(1);
  }
  return n;
}

double SimulationControl::next_step_wall_s() const {
  if (paused_) return std::numeric_limits<double>::infinity();
  const double step_s = parts_.world->options().step_s;
  return base_wall_s_ + (parts_.world->time_s() + 0.5 * step_s - base_sim_s_) / speed_;
}

void SimulationControl::start_recording(const std::string& path) {
  auto w = std::make_unique<vsm::PcapWriter>(path);  // throws naming the file
  (void)stop_recording();
  pcap_ = std::move(w);
  recorded_in0_ = parts_.recorder->recorded_in();
  recorded_out0_ = parts_.recorder->recorded_out();
  parts_.recorder->set_writer(pcap_.get());
}

std::string SimulationControl::stop_recording() {
  if (!pcap_) return {};
  parts_.recorder->set_writer(nullptr);
  pcap_->flush();
  std::ostringstream o;
  o << pcap_->packets() << " datagrams (in=" << parts_.recorder->recorded_in() - recorded_in0_
    << " out=" << parts_.recorder->recorded_out() - recorded_out0_ << ") to " << pcap_->path();
  pcap_.reset();
  return o.str();
}

std::string SimulationControl::status_json() const {
  nlohmann::json j;
  const avsim::World& w = *parts_.world;
  j["time_s"] = w.time_s();
  j["frames"] = w.step_count();
  j["step_s"] = w.options().step_s;
  j["paused"] = paused_;
  j["speed"] = speed_;
  j["wind"] = {{"from_deg", wind_from_rad_ / kDeg}, {"speed_m_s", wind_speed_m_s_}};
  j["recording"] = pcap_ ? nlohmann::json(pcap_->path()) : nlohmann::json(nullptr);
  j["cucs_sessions"] = parts_.core->session_count();
  nlohmann::json vs = nlohmann::json::array();
  for (std::size_t i = 0; i < w.size(); ++i) {
    const avsim::SimulatedVehicle& sv = w.vehicle(i);
    const auto& t = sv.vehicle().truth();
    vs.push_back({{"id", sv.id()},
                  {"vehicle_id", adapters_[i]->vehicle_id()},
                  {"time_s", sv.vehicle().time_s()},
                  {"latitude_deg", t.latitude_geod_rad / kDeg},
                  {"longitude_deg", t.longitude_rad / kDeg},
                  {"altitude_msl_m", t.altitude_msl_m},
                  {"true_airspeed_m_s", t.true_airspeed_m_s},
                  {"heading_deg", t.psi_rad / kDeg},
                  {"mode", avsim::to_string(sv.vehicle().mode())},
                  {"failures", active_failures(sv)}});
  }
  j["vehicles"] = vs;
  return j.dump();
}

std::string SimulationControl::handle_line(std::string_view line, double wall_s, double unix_s) {
  try {
    const std::optional<ControlCommand> c = parse_control_line(line);
    if (!c) return {};
    return execute(*c, wall_s, unix_s);
  } catch (const std::exception& e) {
    std::string m = e.what();
    std::replace(m.begin(), m.end(), '\n', ' ');
    return "error " + m;
  }
}

std::string SimulationControl::execute(const ControlCommand& c, double wall_s, double unix_s) {
  avsim::World& w = *parts_.world;
  auto at = [&] { return "t=" + fixed(w.time_s(), 2) + " s frame=" + std::to_string(w.step_count()); };
  switch (c.verb) {
    case ControlVerb::Help: return "ok " + control_help();
    case ControlVerb::Status: return "ok " + status_json();
    case ControlVerb::Pause:
      if (!paused_) {
        paused_ = true;
        parts_.core->set_fixed_time_stamp(unix_s);
      }
      return "ok paused at " + at();
    case ControlVerb::Resume:
      if (paused_) {
        paused_ = false;
        parts_.core->set_fixed_time_stamp(std::nullopt);
        rebase(wall_s);
      }
      return "ok running at " + at() + " speed x" + fixed(speed_, 3);
    case ControlVerb::Step: {
      if (!paused_) {
        paused_ = true;
        parts_.core->set_fixed_time_stamp(unix_s);
      }
      step_frames(c.frames);
      return "ok stepped " + std::to_string(c.frames) + " frame(s), paused at " + at();
    }
    case ControlVerb::Speed:
      if (!paused_) {
        const double target_s = base_sim_s_ + (wall_s - base_wall_s_) * speed_;
        base_wall_s_ = wall_s;
        base_sim_s_ = std::max(target_s, w.time_s() - 0.5 * w.options().step_s);
      }
      speed_ = c.value;
      return "ok speed x" + fixed(speed_, 3);
    case ControlVerb::Fail: {
      const auto kind = avsim::failure_kind_from_string(c.text);
      if (!kind) throw ControlError("fail: unknown failure kind '" + c.text + "' (engine_stop, engine_derate, gps_loss, ins_failure, air_data_failure, link_loss, electrical_failure, subsystem_fault)");
      avsim::SimulatedVehicle& v = w.vehicle(index_of(c.vehicle));
      avsim::ScheduledFailure f;
      f.kind = *kind;
      f.engine = c.engine;
      v.inject(f);
      return "ok " + c.vehicle + ": " + avsim::to_string(*kind) + " injected at " + at();
    }
    case ControlVerb::Clear: {
      const auto kind = avsim::failure_kind_from_string(c.text);
      if (!kind) throw ControlError("clear: unknown failure kind '" + c.text + "'");
      if (!avsim::is_recoverable(*kind)) {
        throw ControlError(std::string("clear: ") + avsim::to_string(*kind) + " is permanent (only gps_loss, ins_failure, air_data_failure, link_loss, subsystem_fault end)");
      }
      w.vehicle(index_of(c.vehicle)).recover(*kind);
      return "ok " + c.vehicle + ": " + avsim::to_string(*kind) + " cleared at " + at();
    }
    case ControlVerb::Wind:
      wind_from_rad_ = c.value * kDeg;
      wind_speed_m_s_ = c.wind_speed_m_s;
      for (std::size_t i = 0; i < w.size(); ++i) apply_wind(w.vehicle(i));
      return "ok wind from " + fixed(c.value, 1) + " deg at " + fixed(c.wind_speed_m_s, 1) + " m/s";
    case ControlVerb::Move: {
      // In place: the vehicle keeps its clock, mission, autopilot, failures and CUCS sessions.
      avsim::SimulatedVehicle& v = w.vehicle(index_of(c.vehicle));
      const double lat = c.latitude_deg * kDeg, lon = c.longitude_deg * kDeg;
      try {
        if (v.setup().terrain) v.vehicle().model().set_terrain_elevation_m(v.setup().terrain->elevation_m(lat, lon));
        v.vehicle().reposition(lat, lon, c.altitude_m,
                               c.heading_deg ? std::optional<double>(*c.heading_deg * kDeg) : std::nullopt);
      } catch (const std::exception& e) {
        throw ControlError(std::string("move: ") + e.what() + " (vehicle left where it was)");
      }
      return "ok " + c.vehicle + " moved to " + fixed(c.latitude_deg, 6) + " " + fixed(c.longitude_deg, 6) + " " +
             fixed(c.altitude_m, 1) + " m at " + at();
    }
    case ControlVerb::Add: {
      std::string entry = c.text;
      if (entry.empty() || entry[0] != '{') {
        nlohmann::json e = {{"id", c.vehicle},
                            {"aircraft", c.text},
                            {"initial",
                             {{"latitude_deg", c.latitude_deg},
                              {"longitude_deg", c.longitude_deg},
                              {"altitude_m", c.altitude_m},
                              {"airspeed_m_s", c.speed_m_s},
                              {"heading_deg", c.heading_deg.value_or(0.0)}}}};
        entry = e.dump();
      }
      avsim::Scenario sc = avsim::parse_scenario(R"({"name": "control", "vehicles": [)" + entry + "]}",
                                                 "control: add", parts_.data_dir);
      std::string ids;
      for (const avsim::VehicleSetup& setup : sc.vehicles) {
        if (w.find(setup.id)) throw ControlError("add: vehicle '" + setup.id + "' already exists");
      }
      for (const avsim::VehicleSetup& setup : sc.vehicles) {
        w.add_vehicle(setup);
        apply_wind(w.vehicle(w.size() - 1));
        attach(w.size() - 1, next_vehicle_id_++, unix_s);
        ids += (ids.empty() ? "" : ", ") + setup.id + " (vehicle ID " + std::to_string(adapters_.back()->vehicle_id()) + ")";
      }
      return "ok added " + ids + " at " + at();
    }
    case ControlVerb::Remove:
      detach(index_of(c.vehicle));
      return "ok removed " + c.vehicle + " at " + at();
    case ControlVerb::Record:
      start_recording(c.text);
      return "ok recording to " + c.text;
    case ControlVerb::RecordStop: {
      const std::string r = stop_recording();
      if (r.empty()) throw ControlError("record stop: no recording in progress");
      return "ok recorded " + r;
    }
    case ControlVerb::FlightGear: {
      add_flightgear(avsim::parse_flightgear_address(c.text), c.vehicle);
      return "ok sending " + flightgear_.back().vehicle + " to FlightGear at " + c.text + " (native-fdm, " +
             fixed(flightgear_.back().options.rate_hz, 0) + " Hz)";
    }
    case ControlVerb::Stop:
      stop_requested_ = true;
      return "ok stopping at " + at();
    case ControlVerb::Close: return "ok bye";
  }
  return "error unhandled command";
}

}  // namespace avsim_vsm_app
