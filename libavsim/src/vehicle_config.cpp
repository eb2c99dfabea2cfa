// VehicleConfig validation and the JSON vehicle data file.
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "avsim/json_text.hpp"
#include "avsim/vehicle_config.hpp"
#include "payload_json.hpp"

namespace avsim {

namespace {

// NaN (derive) or a finite value inside [lo, hi].
bool derivable_in(double v, double lo, double hi) {
  return std::isnan(v) || (std::isfinite(v) && v >= lo && v <= hi);
}

}  // namespace

std::string VehicleConfig::validate() const {
  std::ostringstream e;
  auto fail = [&](const char* slot, double v, const char* range) {
    if (e.tellp() == 0) e << "VehicleConfig '" << name << "': " << slot << " = " << v
                          << " (must be " << range << ")";
  };
  std::string fe = fdm.validate();
  if (!fe.empty()) return "VehicleConfig '" + name + "': fdm: " + fe;
  double fdm_rate = 1.0 / fdm.dt_s;
  if (!(std::isfinite(autopilot_rate_hz) && autopilot_rate_hz > 0.0 &&
        autopilot_rate_hz <= fdm_rate * (1.0 + 1e-9))) {
    fail("autopilot_rate_hz", autopilot_rate_hz, "in (0, FDM rate]");
  }
  if (trim_mode == fdm::TrimMode::Ground) fail("trim_mode", 3, "not Ground (in flight only)");
  const EnvelopeLimits& l = envelope;
  constexpr double d = fdm::units::kDegToRad;
  if (!(l.max_bank_rad > 1 * d && l.max_bank_rad <= 80 * d)) {
    fail("envelope.max_bank_rad", l.max_bank_rad, "in (1, 80] deg");
  }
  if (!(l.max_pitch_rad > 0 && l.max_pitch_rad <= 60 * d)) {
    fail("envelope.max_pitch_rad", l.max_pitch_rad, "in (0, 60] deg");
  }
  if (!(l.min_pitch_rad < 0 && l.min_pitch_rad >= -60 * d)) {
    fail("envelope.min_pitch_rad", l.min_pitch_rad, "in [-60, 0) deg");
  }
  if (!(l.max_load_factor > 1.05 && l.max_load_factor <= 15)) {
    fail("envelope.max_load_factor", l.max_load_factor, "in (1.05, 15]");
  }
  if (!derivable_in(l.stall_speed_eas_m_s, 1.0, 300.0)) {
    fail("envelope.stall_speed_eas_m_s", l.stall_speed_eas_m_s, "NaN or in [1, 300] m/s");
  }
  if (!(l.cl_max > 0.2 && l.cl_max < 5)) fail("envelope.cl_max", l.cl_max, "in (0.2, 5)");
  if (!(l.stall_margin >= 1.0 && l.stall_margin <= 2.0)) {
    fail("envelope.stall_margin", l.stall_margin, "in [1, 2]");
  }
  if (!derivable_in(l.max_speed_eas_m_s, 2.0, 500.0)) {
    fail("envelope.max_speed_eas_m_s", l.max_speed_eas_m_s, "NaN or in [2, 500] m/s");
  }
  if (!(l.max_roll_rate_rad_s > 0.01 && l.max_roll_rate_rad_s <= 10)) {
    fail("envelope.max_roll_rate_rad_s", l.max_roll_rate_rad_s, "in (0.01, 10] rad/s");
  }
  if (!derivable_in(l.max_climb_rate_m_s, 0.1, 100.0)) {
    fail("envelope.max_climb_rate_m_s", l.max_climb_rate_m_s, "NaN or in [0.1, 100] m/s");
  }
  if (!(l.max_sink_rate_m_s >= 0.1 && l.max_sink_rate_m_s <= 100)) {
    fail("envelope.max_sink_rate_m_s", l.max_sink_rate_m_s, "in [0.1, 100] m/s");
  }
  const AutopilotGains& g = gains;
  const std::pair<const char*, double> gain_slots[] = {
      {"gains.roll_angle_gain_1_s", g.roll_angle_gain_1_s},
      {"gains.roll_rate_gain_s", g.roll_rate_gain_s},
      {"gains.roll_integral_gain", g.roll_integral_gain},
      {"gains.pitch_angle_gain_1_s", g.pitch_angle_gain_1_s},
      {"gains.pitch_rate_gain_s", g.pitch_rate_gain_s},
      {"gains.pitch_integral_gain", g.pitch_integral_gain},
      {"gains.yaw_rate_gain_s", g.yaw_rate_gain_s},
      {"gains.sideslip_gain", g.sideslip_gain},
      {"gains.altitude_gain_1_s", g.altitude_gain_1_s},
      {"gains.speed_gain_1_s", g.speed_gain_1_s},
      {"gains.throttle_energy_gain_s_m", g.throttle_energy_gain_s_m},
      {"gains.throttle_integral_gain_1_m", g.throttle_integral_gain_1_m},
      {"gains.pitch_energy_gain", g.pitch_energy_gain},
      {"gains.pitch_energy_integral_1_s", g.pitch_energy_integral_1_s},
      {"gains.heading_gain_1_s", g.heading_gain_1_s},
      {"gains.gain_reference_qbar_pa", g.gain_reference_qbar_pa},
  };
  for (const auto& [slot, v] : gain_slots) {
    if (!derivable_in(v, 0.0, 1.0e6)) fail(slot, v, "NaN (derive) or finite and >= 0");
  }
  if (!(g.l1_period_s >= 2 && g.l1_period_s <= 100)) {
    fail("gains.l1_period_s", g.l1_period_s, "in [2, 100] s");
  }
  if (!(g.l1_damping >= 0.3 && g.l1_damping <= 1.5)) {
    fail("gains.l1_damping", g.l1_damping, "in [0.3, 1.5]");
  }
  if (!(std::isfinite(acceptance_radius_m) && acceptance_radius_m >= 0)) {
    fail("acceptance_radius_m", acceptance_radius_m, ">= 0 m");
  }
  if (!(std::isfinite(default_loiter_radius_m) && default_loiter_radius_m >= 0)) {
    fail("default_loiter_radius_m", default_loiter_radius_m, ">= 0 m");
  }
  const LaunchOptions& lo = launch;
  if (!derivable_in(lo.rotation_speed_eas_m_s, 1.0, 300.0)) {
    fail("launch.rotation_speed_eas_m_s", lo.rotation_speed_eas_m_s, "NaN or in [1, 300] m/s");
  }
  if (!derivable_in(lo.climb_speed_eas_m_s, 1.0, 300.0)) {
    fail("launch.climb_speed_eas_m_s", lo.climb_speed_eas_m_s, "NaN or in [1, 300] m/s");
  }
  if (!(lo.rotation_pitch_rad > 0.0 && lo.rotation_pitch_rad <= 25.0 * fdm::units::kDegToRad)) {
    fail("launch.rotation_pitch_rad", lo.rotation_pitch_rad, "in (0, 25 deg]");
  }
  if (!(lo.rotation_rate_rad_s > 0.0 && lo.rotation_rate_rad_s <= 20.0 * fdm::units::kDegToRad)) {
    fail("launch.rotation_rate_rad_s", lo.rotation_rate_rad_s, "in (0, 20 deg/s]");
  }
  if (!(lo.climb_altitude_agl_m >= 10.0 && lo.climb_altitude_agl_m <= 3000.0)) {
    fail("launch.climb_altitude_agl_m", lo.climb_altitude_agl_m, "in [10, 3000] m");
  }
  if (!(lo.takeoff_throttle > 0.0 && lo.takeoff_throttle <= 1.0)) {
    fail("launch.takeoff_throttle", lo.takeoff_throttle, "in (0, 1]");
  }
  if (!(lo.steering_gain >= 0.0 && lo.steering_gain <= 100.0)) {
    fail("launch.steering_gain", lo.steering_gain, "in [0, 100] per rad");
  }
  if (!(lo.centreline_gain_1_m >= 0.0 && lo.centreline_gain_1_m <= 1.0)) {
    fail("launch.centreline_gain_1_m", lo.centreline_gain_1_m, "in [0, 1] per m");
  }
  if (!(lo.catapult_pitch_rad >= 0.0 && lo.catapult_pitch_rad <= 30.0 * fdm::units::kDegToRad)) {
    fail("launch.catapult_pitch_rad", lo.catapult_pitch_rad, "in [0, 30 deg]");
  }
  if (lo.method == LaunchMethod::Catapult) {
    if (!(lo.catapult_speed_m_s > 0.0 && lo.catapult_speed_m_s <= 200.0)) {
      fail("launch.catapult_speed_m_s", lo.catapult_speed_m_s, "in (0, 200] m/s for a catapult");
    }
    if (!(lo.catapult_stroke_m > 0.0 && lo.catapult_stroke_m <= 500.0)) {
      fail("launch.catapult_stroke_m", lo.catapult_stroke_m, "in (0, 500] m for a catapult");
    }
  } else if (!(std::isfinite(lo.catapult_speed_m_s) && std::isfinite(lo.catapult_stroke_m))) {
    fail("launch.catapult_speed_m_s", lo.catapult_speed_m_s, "finite");
  }
  const EngineOutOptions& eo = engine_out;
  if (!derivable_in(eo.best_glide_speed_eas_m_s, 1.0, 300.0)) {
    fail("engine_out.best_glide_speed_eas_m_s", eo.best_glide_speed_eas_m_s,
         "NaN (derive) or in [1, 300] m/s");
  }
  if (std::isnan(eo.target_latitude_rad) != std::isnan(eo.target_longitude_rad)) {
    fail("engine_out.target_latitude_rad", eo.target_latitude_rad,
         "given together with engine_out.target_longitude_rad (both NaN: home)");
  }
  if (!derivable_in(eo.target_latitude_rad, -0.5 * fdm::units::kPi, 0.5 * fdm::units::kPi)) {
    fail("engine_out.target_latitude_rad", eo.target_latitude_rad, "NaN or in [-pi/2, pi/2] rad");
  }
  if (!derivable_in(eo.target_longitude_rad, -fdm::units::kPi, fdm::units::kPi)) {
    fail("engine_out.target_longitude_rad", eo.target_longitude_rad, "NaN or in [-pi, pi] rad");
  }
  if (!(std::isfinite(eo.circle_radius_m) && eo.circle_radius_m >= 0)) {
    fail("engine_out.circle_radius_m", eo.circle_radius_m, ">= 0 m");
  }
  if (!(eo.derate_detection_s >= 1.0 && eo.derate_detection_s <= 600.0)) {
    fail("engine_out.derate_detection_s", eo.derate_detection_s, "in [1, 600] s");
  }
  if (!(eo.derate_energy_rate_m_s > 0.0 && eo.derate_energy_rate_m_s <= 20.0)) {
    fail("engine_out.derate_energy_rate_m_s", eo.derate_energy_rate_m_s, "in (0, 20] m/s");
  }
  if (e.tellp() == 0) {
    const std::string rec = recovery.validate();
    if (!rec.empty()) e << "VehicleConfig '" << name << "': " << rec;
  }
  const std::pair<const char*, const std::string*> names[] = {
      {"controls.elevator", &controls.elevator}, {"controls.aileron", &controls.aileron},
      {"controls.rudder", &controls.rudder},     {"controls.throttle", &controls.throttle},
      {"controls.mixture", &controls.mixture},   {"controls.pitch_trim", &controls.pitch_trim}};
  for (const auto& [slot, n] : names) {
    if (!fdm::is_valid_property_name(*n) && e.tellp() == 0) {
      e << "VehicleConfig '" << name << "': " << slot << " = '" << *n
        << "' is not a valid property name";
    }
  }
  for (std::size_t i = 0; i < payloads.size() && e.tellp() == 0; ++i) {
    if (const std::string pe = payloads[i].validate(); !pe.empty()) {
      e << "VehicleConfig '" << name << "': payloads[" << i << "]: " << pe;
    }
    for (std::size_t j = 0; j < i && e.tellp() == 0; ++j) {
      if (payloads[j].station == payloads[i].station) {
        e << "VehicleConfig '" << name << "': payloads[" << i << "]: station "
          << payloads[i].station << " is used twice";
      }
    }
  }
  return e.str();
}

namespace {

using nlohmann::json;

// Reads the object `obj` into slots; unknown keys and wrong types throw naming file and key.
struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(file + ": key '" + key + "': " + what);
  }

  double number(const json& v, const std::string& key, double scale = 1.0) const {
    if (v.is_null()) return kDerive;
    if (!v.is_number()) fail(key, "must be a number or null, got " + v.dump());
    return v.get<double>() * scale;
  }

  void object(const json& obj, const std::string& prefix,
              const std::map<std::string, std::function<void(const json&, const std::string&)>>&
                  slots) const {
    if (!obj.is_object()) fail(prefix, "must be an object");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      auto s = slots.find(it.key());
      if (s == slots.end()) fail(key, "unknown key");
      s->second(it.value(), key);
    }
  }
};

}  // namespace

VehicleConfig load_vehicle_config(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open the vehicle data file");
  std::ostringstream text;
  text << in.rdbuf();
  check_json_text(text.str(), file.string());  // duplicate keys, binary files, numbers out of range
  json doc;
  try {
    doc = json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    throw Error(file.string() + ": JSON parse error: " + e.what());
  }
  VehicleConfig c;
  c.name = file.stem().string();
  Reader r{file.string()};
  constexpr double d = fdm::units::kDegToRad;
  auto num = [&](double& slot, double scale = 1.0) {
    return [&r, &slot, scale](const json& v, const std::string& k) {
      slot = r.number(v, k, scale);
    };
  };
  auto req = [&](double& slot, double scale = 1.0) {  // null not allowed
    return [&r, &slot, scale](const json& v, const std::string& k) {
      if (v.is_null()) r.fail(k, "must be a number (null is not allowed here)");
      slot = r.number(v, k, scale);
    };
  };
  EnvelopeLimits& l = c.envelope;
  AutopilotGains& g = c.gains;
  r.object(
      doc, "",
      {{"aircraft",
        [&](const json& v, const std::string& k) {
          if (!v.is_string()) r.fail(k, "must be a string");
        }},
       {"name",
        [&](const json& v, const std::string& k) {
          if (!v.is_string()) r.fail(k, "must be a string");
          c.name = v.get<std::string>();
        }},
       {"autopilot_rate_hz", req(c.autopilot_rate_hz)},
       {"fdm_rate_hz",
        [&](const json& v, const std::string& k) {
          double hz = r.number(v, k);
          if (!(hz >= 20.0 && hz <= 1000.0)) r.fail(k, "must be in [20, 1000] Hz");
          c.fdm.dt_s = 1.0 / hz;
        }},
       {"envelope",
        [&](const json& v, const std::string& k) {
          r.object(v, k,
                   {{"max_bank_deg", req(l.max_bank_rad, d)},
                    {"max_pitch_deg", req(l.max_pitch_rad, d)},
                    {"min_pitch_deg", req(l.min_pitch_rad, d)},
                    {"max_load_factor", req(l.max_load_factor)},
                    {"stall_speed_eas_m_s", num(l.stall_speed_eas_m_s)},
                    {"cl_max", req(l.cl_max)},
                    {"stall_margin", req(l.stall_margin)},
                    {"max_speed_eas_m_s", num(l.max_speed_eas_m_s)},
                    {"max_roll_rate_deg_s", req(l.max_roll_rate_rad_s, d)},
                    {"max_climb_rate_m_s", num(l.max_climb_rate_m_s)},
                    {"max_sink_rate_m_s", req(l.max_sink_rate_m_s)}});
        }},
       {"gains",
        [&](const json& v, const std::string& k) {
          r.object(v, k,
                   {{"roll_angle_gain_1_s", req(g.roll_angle_gain_1_s)},
                    {"roll_rate_gain_s", num(g.roll_rate_gain_s)},
                    {"roll_integral_gain", num(g.roll_integral_gain)},
                    {"pitch_angle_gain_1_s", req(g.pitch_angle_gain_1_s)},
                    {"pitch_rate_gain_s", num(g.pitch_rate_gain_s)},
                    {"pitch_integral_gain", num(g.pitch_integral_gain)},
                    {"yaw_rate_gain_s", num(g.yaw_rate_gain_s)},
                    {"sideslip_gain", num(g.sideslip_gain)},
                    {"altitude_gain_1_s", req(g.altitude_gain_1_s)},
                    {"speed_gain_1_s", req(g.speed_gain_1_s)},
                    {"throttle_energy_gain_s_m", num(g.throttle_energy_gain_s_m)},
                    {"throttle_integral_gain_1_m", num(g.throttle_integral_gain_1_m)},
                    {"pitch_energy_gain", req(g.pitch_energy_gain)},
                    {"pitch_energy_integral_1_s", req(g.pitch_energy_integral_1_s)},
                    {"heading_gain_1_s", req(g.heading_gain_1_s)},
                    {"l1_period_s", req(g.l1_period_s)},
                    {"l1_damping", req(g.l1_damping)},
                    {"gain_reference_qbar_pa", num(g.gain_reference_qbar_pa)}});
        }},
       {"navigation", [&](const json& v, const std::string& k) {
          r.object(v, k,
                   {{"acceptance_radius_m", req(c.acceptance_radius_m)},
                    {"default_loiter_radius_m", req(c.default_loiter_radius_m)}});
        }},
       {"payloads", [&](const json& v, const std::string& k) {
          c.payloads = internal::gimbal_configs_from_json(v, file.string(), k);
        }},
       {"engine_out", [&](const json& v, const std::string& k) {
          EngineOutOptions& eo = c.engine_out;
          auto flag = [&r](bool& slot) {
            return [&r, &slot](const json& x, const std::string& key) {
              if (!x.is_boolean()) r.fail(key, "must be true or false, got " + x.dump());
              slot = x.get<bool>();
            };
          };
          r.object(v, k,
                   {{"enabled", flag(eo.enabled)},
                    {"best_glide_speed_eas_m_s", num(eo.best_glide_speed_eas_m_s)},
                    {"steer_to_target", flag(eo.steer_to_target)},
                    {"target_latitude_deg", num(eo.target_latitude_rad, d)},
                    {"target_longitude_deg", num(eo.target_longitude_rad, d)},
                    {"circle_radius_m", req(eo.circle_radius_m)},
                    {"use_contingency_waypoint", flag(eo.use_contingency_waypoint)},
                    {"detect_derate", flag(eo.detect_derate)},
                    {"derate_detection_s", req(eo.derate_detection_s)},
                    {"derate_energy_rate_m_s", req(eo.derate_energy_rate_m_s)}});
        }},
       {"recovery", [&](const json& v, const std::string& k) {
          RecoveryOptions& ro = c.recovery;
          auto flag = [&r](bool& slot) {
            return [&r, &slot](const json& x, const std::string& key) {
              if (!x.is_boolean()) r.fail(key, "must be true or false, got " + x.dump());
              slot = x.get<bool>();
            };
          };
          r.object(v, k,
                   {{"glide_path_deg", req(ro.glide_path_rad, d)},
                    {"approach_height_m", req(ro.approach_height_m)},
                    {"aim_point_m", req(ro.aim_point_m)},
                    {"approach_speed_eas_m_s", num(ro.approach_speed_eas_m_s)},
                    {"flare_time_s", req(ro.flare_time_s)},
                    {"touchdown_sink_m_s", req(ro.touchdown_sink_m_s)},
                    {"gate_height_m", req(ro.gate_height_m)},
                    {"speed_tolerance_m_s", req(ro.speed_tolerance_m_s)},
                    {"path_tolerance_m", req(ro.path_tolerance_m)},
                    {"lateral_tolerance_m", req(ro.lateral_tolerance_m)},
                    {"long_landing_m", req(ro.long_landing_m)},
                    {"go_around_height_m", num(ro.go_around_height_m)},
                    {"max_go_arounds",
                     [&r, &ro](const json& x, const std::string& key) {
                       if (!x.is_number_integer()) r.fail(key, "must be an integer, got " + x.dump());
                       ro.max_go_arounds = x.get<int>();
                     }},
                    {"reenter_after_go_around", flag(ro.reenter_after_go_around)},
                    {"flap_property",
                     [&r, &ro](const json& x, const std::string& key) {
                       if (!x.is_string()) r.fail(key, "must be a string, got " + x.dump());
                       ro.flap_property = x.get<std::string>();
                     }},
                    {"approach_flap_norm", req(ro.approach_flap_norm)},
                    {"landing_flap_norm", req(ro.landing_flap_norm)},
                    {"idle_throttle_norm", req(ro.idle_throttle_norm)},
                    {"max_brake_norm", req(ro.max_brake_norm)},
                    {"nose_down_s", req(ro.nose_down_s)},
                    {"rollout_elevator_norm", req(ro.rollout_elevator_norm)},
                    {"steer_gain_1_m", req(ro.steer_gain_1_m)},
                    {"steer_heading_gain_1_rad", req(ro.steer_heading_gain_1_rad)},
                    {"stop_engine_on_stop", flag(ro.stop_engine_on_stop)},
                    {"decrab_height_m", req(ro.decrab_height_m)},
                    {"decrab_max_bank_deg", req(ro.decrab_max_bank_rad, d)}});
        }},
       {"launch", [&](const json& v, const std::string& k) {
          LaunchOptions& lo = c.launch;
          r.object(v, k,
                   {{"method",
                     [&](const json& x, const std::string& key) {
                       if (x == "runway") lo.method = LaunchMethod::Runway;
                       else if (x == "catapult") lo.method = LaunchMethod::Catapult;
                       else r.fail(key, "must be \"runway\" or \"catapult\", got " + x.dump());
                     }},
                    {"rotation_speed_eas_m_s", num(lo.rotation_speed_eas_m_s)},
                    {"rotation_pitch_deg", req(lo.rotation_pitch_rad, d)},
                    {"rotation_rate_deg_s", req(lo.rotation_rate_rad_s, d)},
                    {"climb_speed_eas_m_s", num(lo.climb_speed_eas_m_s)},
                    {"climb_altitude_agl_m", req(lo.climb_altitude_agl_m)},
                    {"takeoff_throttle", req(lo.takeoff_throttle)},
                    {"steering_gain", req(lo.steering_gain)},
                    {"centreline_gain_1_m", req(lo.centreline_gain_1_m)},
                    {"catapult_speed_m_s", req(lo.catapult_speed_m_s)},
                    {"catapult_stroke_m", req(lo.catapult_stroke_m)},
                    {"catapult_pitch_deg", req(lo.catapult_pitch_rad, d)}});
        }}});
  std::string err = c.validate();
  if (!err.empty()) throw Error(file.string() + ": " + err);
  return c;
}

}  // namespace avsim
