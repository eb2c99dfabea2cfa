// avsim::Terrain (flat or raster elevation, runways) and the runway data file.
#include "avsim/terrain.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "avsim/vehicle_config.hpp"
#include "fdm/earth.hpp"
#include "fdm/units.hpp"
#include "terrain_raster.hpp"

namespace avsim {

namespace {

using json = nlohmann::json;
constexpr double kDeg = fdm::units::kDegToRad;
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The point `distance_m` from (lat, lon) along true bearing `bearing_rad` (flat-earth offset:
// good to well under a metre over a runway's length).
void offset(double lat_rad, double lon_rad, double bearing_rad, double distance_m,
            double& lat_out, double& lon_out) {
  lat_out = lat_rad + distance_m * std::cos(bearing_rad) / fdm::meridian_radius_m(lat_rad);
  lon_out = lon_rad + distance_m * std::sin(bearing_rad) /
                          (fdm::prime_vertical_radius_m(lat_rad) * std::max(1e-6, std::cos(lat_rad)));
}

}  // namespace

std::string Runway::validate() const {
  const std::string who = "runway '" + name + "': ";
  if (name.empty()) return "runway: name must not be empty";
  if (!(std::abs(threshold_latitude_rad) <= kPi / 2)) {
    return who + "threshold_latitude_rad = " + num(threshold_latitude_rad) + " must be in [-pi/2, pi/2]";
  }
  if (!(std::abs(threshold_longitude_rad) <= kPi)) {
    return who + "threshold_longitude_rad = " + num(threshold_longitude_rad) + " must be in [-pi, pi]";
  }
  if (!(heading_rad >= 0.0 && heading_rad < 2.0 * kPi)) {
    return who + "heading_rad = " + num(heading_rad) + " must be in [0, 2 pi)";
  }
  if (!(length_m > 0.0 && length_m <= 10000.0)) {
    return who + "length_m = " + num(length_m) + " must be in (0, 10000]";
  }
  if (!(width_m > 0.0 && width_m <= 200.0)) return who + "width_m = " + num(width_m) + " must be in (0, 200]";
  if (!(elevation_m >= -500.0 && elevation_m <= 9000.0)) {
    return who + "elevation_m = " + num(elevation_m) + " must be in [-500, 9000]";
  }
  return {};
}

std::string TerrainOptions::validate() const {
  if (!(elevation_m >= -500.0 && elevation_m <= 9000.0)) {
    return "terrain: elevation_m = " + num(elevation_m) + " must be in [-500, 9000]";
  }
  if (!(offset_m >= -200.0 && offset_m <= 200.0)) {
    return "terrain: offset_m = " + num(offset_m) + " must be in [-200, 200]";
  }
  return {};
}

Terrain::Terrain() = default;
Terrain::Terrain(double elevation_m) {
  options_.elevation_m = elevation_m;
  if (const std::string err = options_.validate(); !err.empty()) throw Error(err);
}
Terrain::~Terrain() = default;
Terrain::Terrain(const Terrain&) = default;
Terrain& Terrain::operator=(const Terrain&) = default;
Terrain::Terrain(Terrain&&) noexcept = default;
Terrain& Terrain::operator=(Terrain&&) noexcept = default;

Terrain Terrain::load(const TerrainOptions& options) {
  if (const std::string err = options.validate(); !err.empty()) throw Error(err);
  Terrain t;
  t.options_ = options;
  if (!options.elevation_file.empty()) {
    t.raster_ = std::make_shared<const Raster>(read_elevation_raster(options.elevation_file));
  }
  return t;
}

bool Terrain::has_raster() const { return raster_ != nullptr; }
const TerrainOptions& Terrain::options() const { return options_; }

bool Terrain::covers(double latitude_rad, double longitude_rad) const {
  if (!raster_) return true;
  const Raster& r = *raster_;
  // Post centres span half a pixel inside the raster's edges.
  const double x = (longitude_rad / kDeg - r.lon0_deg) / r.dlon_deg - 0.5;
  const double y = (latitude_rad / kDeg - r.lat0_deg) / r.dlat_deg - 0.5;
  constexpr double kEdge = 1e-6;  // of a pixel: a point on the outer posts (rounding) is inside
  return x >= -kEdge && y >= -kEdge && x <= r.columns - 1 + kEdge && y <= r.rows - 1 + kEdge;
}

double Terrain::elevation_m(double latitude_rad, double longitude_rad) const {
  if (!raster_ || !covers(latitude_rad, longitude_rad)) return options_.elevation_m;
  const Raster& r = *raster_;
  const double x = std::clamp((longitude_rad / kDeg - r.lon0_deg) / r.dlon_deg - 0.5, 0.0,
                              static_cast<double>(r.columns - 1));
  const double y = std::clamp((latitude_rad / kDeg - r.lat0_deg) / r.dlat_deg - 0.5, 0.0,
                              static_cast<double>(r.rows - 1));
  const int i = std::min(static_cast<int>(x), r.columns - 2);
  const int j = std::min(static_cast<int>(y), r.rows - 2);
  const double fx = x - i, fy = y - j;
  auto at = [&](int c, int row) {
    return static_cast<double>(r.values[static_cast<std::size_t>(row) * r.columns + c]);
  };
  const double v = (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) +
                   (1 - fx) * fy * at(i, j + 1) + fx * fy * at(i + 1, j + 1);
  return std::isfinite(v) ? v + options_.offset_m : options_.elevation_m;  // no-data: flat
}

void Terrain::add_runway(const Runway& runway) {
  if (const std::string err = runway.validate(); !err.empty()) throw Error(err);
  if (find_runway(runway.name) != nullptr) {
    throw Error("runway '" + runway.name + "': the name is already used");
  }
  double lat_end = 0.0, lon_end = 0.0;
  offset(runway.threshold_latitude_rad, runway.threshold_longitude_rad, runway.heading_rad,
         runway.length_m, lat_end, lon_end);
  if (!covers(runway.threshold_latitude_rad, runway.threshold_longitude_rad) ||
      !covers(lat_end, lon_end)) {
    throw Error("runway '" + runway.name + "': threshold_latitude/longitude (" +
                num(runway.threshold_latitude_rad / kDeg) + ", " +
                num(runway.threshold_longitude_rad / kDeg) + " deg) with length_m " +
                num(runway.length_m) + " lies outside the terrain elevation file '" +
                options_.elevation_file.string() + "'");
  }
  runways_.push_back(runway);
}

const std::vector<Runway>& Terrain::runways() const { return runways_; }

const Runway* Terrain::find_runway(std::string_view name) const {
  for (const Runway& r : runways_) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::vector<Runway> load_runways(const std::filesystem::path& file) {
  const std::string who = file.string() + ": ";
  std::ifstream in(file);
  if (!in) throw Error(who + "cannot open the runway file");
  json doc;
  try {
    doc = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw Error(who + "JSON parse error at byte " + std::to_string(e.byte) + ": " + e.what());
  }
  if (!doc.is_object() || !doc.contains("runways") || !doc["runways"].is_array()) {
    throw Error(who + "needs an object with an array \"runways\"");
  }
  std::vector<Runway> out;
  const json& list = doc["runways"];
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& j = list[k];
    const std::string at = who + "runways[" + std::to_string(k) + "]";
    if (!j.is_object()) throw Error(at + " must be an object");
    Runway r;
    if (!j.contains("name") || !j["name"].is_string()) throw Error(at + ".name must be a string");
    r.name = j["name"].get<std::string>();
    const std::string where = at + " ('" + r.name + "')";
    auto number = [&](const json& o, const char* key, const std::string& path) {
      if (!o.contains(key) || !o[key].is_number()) throw Error(where + "." + path + " must be a number");
      return o[key].get<double>();
    };
    if (!j.contains("threshold") || !j["threshold"].is_object()) {
      throw Error(where + ".threshold must be an object with latitude_deg and longitude_deg");
    }
    r.threshold_latitude_rad = number(j["threshold"], "latitude_deg", "threshold.latitude_deg") * kDeg;
    r.threshold_longitude_rad = number(j["threshold"], "longitude_deg", "threshold.longitude_deg") * kDeg;
    r.heading_rad = number(j, "heading_deg", "heading_deg") * kDeg;
    r.length_m = number(j, "length_m", "length_m");
    r.width_m = number(j, "width_m", "width_m");
    r.elevation_m = number(j, "elevation_m", "elevation_m");
    if (const std::string err = r.validate(); !err.empty()) throw Error(who + err);
    out.push_back(r);
  }
  return out;
}

}  // namespace avsim
