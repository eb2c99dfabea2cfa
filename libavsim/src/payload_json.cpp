// Reading payload definitions and payload commands from JSON (vehicle data files, missions).
#include "payload_json.hpp"

#include <cmath>
#include <map>

#include "avsim/vehicle_config.hpp"  // avsim::Error

namespace avsim::internal {
namespace {

using json = nlohmann::json;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct In {
  const std::string& source;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw Error(source + ": key '" + path + "': " + what);
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "must be a number, got " + v.dump());
    return v.get<double>();
  }
  bool flag(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, "must be true or false, got " + v.dump());
    return v.get<bool>();
  }
  std::string text(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "must be a string, got " + v.dump());
    return v.get<std::string>();
  }
  // [a, b] pair of numbers.
  void pair(const json& v, const std::string& path, double& a, double& b, double scale) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(path, "must be a pair of numbers [a, b], got " + v.dump());
    }
    a = v[0].get<double>() * scale;
    b = v[1].get<double>() * scale;
  }
  template <class E>
  E choice(const json& v, const std::string& path, const std::map<std::string, E>& names) const {
    const std::string s = text(v, path);
    auto it = names.find(s);
    if (it == names.end()) {
      std::string list;
      for (const auto& [k, e] : names) list += (list.empty() ? "" : ", ") + k;
      fail(path, "unknown value '" + s + "' (one of " + list + ")");
    }
    return it->second;
  }
  void object(const json& obj, const std::string& path,
              const std::map<std::string, std::function<void(const json&, const std::string&)>>& slots) const {
    if (!obj.is_object()) fail(path, "must be an object");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string key = path + "." + it.key();
      auto s = slots.find(it.key());
      if (s == slots.end()) fail(key, "unknown key");
      s->second(it.value(), key);
    }
  }
};

const std::map<std::string, GimbalMode> kModes = {
    {"stowed", GimbalMode::Stowed},     {"off", GimbalMode::Off},
    {"caged", GimbalMode::Caged},       {"initialising", GimbalMode::Initialising},
    {"standby", GimbalMode::Standby},   {"active", GimbalMode::Active},
    {"calibrating", GimbalMode::Calibrating}};
const std::map<std::string, PointingMode> kPointing = {
    {"none", PointingMode::NoValue},          {"angle", PointingMode::AngleRelative},
    {"slew", PointingMode::SlewRelative},     {"slew_inertial", PointingMode::SlewInertial},
    {"stare", PointingMode::LatLonSlaved},    {"track", PointingMode::TargetSlaved}};
const std::map<std::string, ImageOutput> kOutputs = {
    {"none", ImageOutput::None}, {"eo", ImageOutput::Eo}, {"ir", ImageOutput::Ir}, {"both", ImageOutput::Both}};

template <class E>
std::string name_of(const std::map<std::string, E>& names, E e) {
  for (const auto& [k, v] : names) {
    if (v == e) return k;
  }
  return "?";
}

void camera(const In& in, const json& v, const std::string& path, CameraConfig& c) {
  if (v.is_null()) {
    c.present = false;
    return;
  }
  c.present = true;
  in.object(v, path,
            {{"hfov_deg", [&](const json& x, const std::string& k) { in.pair(x, k, c.min_hfov_rad, c.max_hfov_rad, kDeg); }},
             {"aspect", [&](const json& x, const std::string& k) { c.aspect = in.number(x, k); }},
             {"zoom_time_s", [&](const json& x, const std::string& k) { c.zoom_time_s = in.number(x, k); }},
             {"image_px", [&](const json& x, const std::string& k) {
                double w = 0, h = 0;
                in.pair(x, k, w, h, 1.0);
                if (!(w >= 1 && w <= 65535 && h >= 1 && h <= 65535)) in.fail(k, "must be in [1, 65535]");
                c.width_px = static_cast<int>(w);
                c.height_px = static_cast<int>(h);
              }}});
}

}  // namespace

std::vector<GimbalConfig> gimbal_configs_from_json(const json& array, const std::string& source,
                                                   const std::string& path) {
  In in{source};
  if (!array.is_array()) in.fail(path, "must be an array of payload objects");
  std::vector<GimbalConfig> out;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    GimbalConfig c;
    auto num = [&](double& slot, double scale = 1.0) {
      return [&in, &slot, scale](const json& x, const std::string& k) { slot = in.number(x, k) * scale; };
    };
    in.object(array[i], p,
              {{"station", [&](const json& x, const std::string& k) {
                  const double s = in.number(x, k);
                  if (!(s >= 1 && s <= 32 && s == std::floor(s))) in.fail(k, "must be an integer 1..32");
                  c.station = static_cast<int>(s);
                }},
               {"name", [&](const json& x, const std::string& k) { c.name = in.text(x, k); }},
               {"mount_body_m", [&](const json& x, const std::string& k) {
                  if (!x.is_array() || x.size() != 3) in.fail(k, "must be [x, y, z] in metres");
                  for (int j = 0; j < 3; ++j) c.mount_body_m[j] = in.number(x[static_cast<std::size_t>(j)], k);
                }},
               {"mount_roll_deg", num(c.mount_roll_rad, kDeg)},
               {"mount_pitch_deg", num(c.mount_pitch_rad, kDeg)},
               {"mount_yaw_deg", num(c.mount_yaw_rad, kDeg)},
               {"azimuth_deg", [&](const json& x, const std::string& k) { in.pair(x, k, c.min_azimuth_rad, c.max_azimuth_rad, kDeg); }},
               {"elevation_deg", [&](const json& x, const std::string& k) { in.pair(x, k, c.min_elevation_rad, c.max_elevation_rad, kDeg); }},
               {"max_rate_deg_s", num(c.max_rate_rad_s, kDeg)},
               {"max_acceleration_deg_s2", num(c.max_acceleration_rad_s2, kDeg)},
               {"servo_gain_1_s", num(c.servo_gain_1_s)},
               {"stow_deg", [&](const json& x, const std::string& k) { in.pair(x, k, c.stow_azimuth_rad, c.stow_elevation_rad, kDeg); }},
               {"cage_deg", [&](const json& x, const std::string& k) { in.pair(x, k, c.cage_azimuth_rad, c.cage_elevation_rad, kDeg); }},
               {"initial_mode", [&](const json& x, const std::string& k) { c.initial_mode = in.choice(x, k, kModes); }},
               {"initialise_s", num(c.initialise_s)},
               {"eo", [&](const json& x, const std::string& k) { camera(in, x, k, c.eo); }},
               {"ir", [&](const json& x, const std::string& k) { camera(in, x, k, c.ir); }},
               {"rangefinder", [&](const json& x, const std::string& k) { c.rangefinder = in.flag(x, k); }},
               {"rangefinder_m", [&](const json& x, const std::string& k) { in.pair(x, k, c.rangefinder_min_m, c.rangefinder_max_m, 1.0); }},
               {"max_image_range_m", num(c.max_image_range_m)},
               {"mask", [&](const json& x, const std::string& k) {
                  if (!x.is_array()) in.fail(k, "must be an array of sectors");
                  for (std::size_t j = 0; j < x.size(); ++j) {
                    MaskSector m;
                    in.object(x[j], k + "[" + std::to_string(j) + "]",
                              {{"azimuth_deg", [&](const json& y, const std::string& kk) { in.pair(y, kk, m.min_azimuth_rad, m.max_azimuth_rad, kDeg); }},
                               {"elevation_deg", [&](const json& y, const std::string& kk) { in.pair(y, kk, m.min_elevation_rad, m.max_elevation_rad, kDeg); }}});
                    c.mask.push_back(m);
                  }
                }}});
    if (const std::string e = c.validate(); !e.empty()) in.fail(p, e);
    for (const GimbalConfig& o : out) {
      if (o.station == c.station) in.fail(p + ".station", "station " + std::to_string(c.station) + " is used twice");
    }
    out.push_back(std::move(c));
  }
  return out;
}

PayloadCommand payload_command_from_json(
    const json& object, const std::string& source, const std::string& path,
    const std::function<void(const json&, const std::string&, double&, double&)>& position) {
  In in{source};
  PayloadCommand c;
  c.station = 0;
  auto deg = [&](double& slot) {
    return [&in, &slot](const json& x, const std::string& k) { slot = in.number(x, k) * kDeg; };
  };
  in.object(object, path,
            {{"station", [&](const json& x, const std::string& k) {
                const double s = in.number(x, k);
                if (!(s >= 1 && s <= 32 && s == std::floor(s))) in.fail(k, "must be an integer 1..32");
                c.station = static_cast<int>(s);
              }},
             {"mode", [&](const json& x, const std::string& k) { c.mode = in.choice(x, k, kModes); }},
             {"pointing", [&](const json& x, const std::string& k) { c.pointing = in.choice(x, k, kPointing); }},
             {"stare", [&](const json& x, const std::string& k) { position(x, k, c.latitude_rad, c.longitude_rad); }},
             {"altitude_m", [&](const json& x, const std::string& k) {
                c.altitude_m = x.is_null() ? std::numeric_limits<double>::quiet_NaN() : in.number(x, k);
              }},
             {"azimuth_deg", deg(c.azimuth_rad)},
             {"elevation_deg", deg(c.elevation_rad)},
             {"azimuth_rate_deg_s", deg(c.azimuth_rate_rad_s)},
             {"elevation_rate_deg_s", deg(c.elevation_rate_rad_s)},
             {"target", [&](const json& x, const std::string& k) { c.target_id = in.text(x, k); }},
             {"image_output", [&](const json& x, const std::string& k) { c.image_output = in.choice(x, k, kOutputs); }},
             {"eo_hfov_deg", deg(c.eo_hfov_rad)},
             {"ir_hfov_deg", deg(c.ir_hfov_rad)},
             {"laser", [&](const json& x, const std::string& k) { c.laser_firing = in.flag(x, k); }}});
  if (c.station == 0) in.fail(path + ".station", "is required (the payload station, 1..32)");
  if (c.pointing == PointingMode::LatLonSlaved && !std::isfinite(c.latitude_rad)) {
    in.fail(path + ".stare", "is required with pointing \"stare\"");
  }
  if (c.pointing == PointingMode::TargetSlaved && c.target_id.empty()) {
    in.fail(path + ".target", "is required with pointing \"track\"");
  }
  if (c.pointing == PointingMode::AngleRelative &&
      (!std::isfinite(c.azimuth_rad) || !std::isfinite(c.elevation_rad))) {
    in.fail(path, "pointing \"angle\" needs azimuth_deg and elevation_deg");
  }
  return c;
}

json payload_command_to_json(const PayloadCommand& c) {
  json j = json::object();
  j["station"] = c.station;
  if (c.mode) j["mode"] = name_of(kModes, *c.mode);
  if (c.pointing) j["pointing"] = name_of(kPointing, *c.pointing);
  if (std::isfinite(c.latitude_rad)) {
    j["stare"] = {{"latitude_deg", c.latitude_rad / kDeg}, {"longitude_deg", c.longitude_rad / kDeg}};
  }
  if (std::isfinite(c.altitude_m)) j["altitude_m"] = c.altitude_m;
  if (std::isfinite(c.azimuth_rad)) j["azimuth_deg"] = c.azimuth_rad / kDeg;
  if (std::isfinite(c.elevation_rad)) j["elevation_deg"] = c.elevation_rad / kDeg;
  if (c.azimuth_rate_rad_s != 0.0) j["azimuth_rate_deg_s"] = c.azimuth_rate_rad_s / kDeg;
  if (c.elevation_rate_rad_s != 0.0) j["elevation_rate_deg_s"] = c.elevation_rate_rad_s / kDeg;
  if (!c.target_id.empty()) j["target"] = c.target_id;
  if (c.image_output) j["image_output"] = name_of(kOutputs, *c.image_output);
  if (std::isfinite(c.eo_hfov_rad)) j["eo_hfov_deg"] = c.eo_hfov_rad / kDeg;
  if (std::isfinite(c.ir_hfov_rad)) j["ir_hfov_deg"] = c.ir_hfov_rad / kDeg;
  if (c.laser_firing) j["laser"] = *c.laser_firing;
  return j;
}

}  // namespace avsim::internal
