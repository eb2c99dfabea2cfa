/// @file
/// Terrain and runways: the ground elevation under a vehicle and the runways of the area it
/// flies in.
///
/// Elevation: flat at TerrainOptions::elevation_m by default; from an elevation raster when
/// TerrainOptions::elevation_file names one (GeoTIFF, DTED or any raster GDAL reads, band 1,
/// in a geographic latitude/longitude coordinate system; libavsim built with GDAL, see
/// terrain_files_supported()). Between raster posts the elevation is interpolated bilinearly;
/// outside the raster, and at its no-data posts, it is the flat elevation_m. Elevations are in
/// the reference of avsim's altitudes (altitude_msl_m: height above the WGS-84 ellipsoid); a
/// raster of geoid heights (e.g. SRTM, DTED: EGM96) is shifted by TerrainOptions::offset_m
/// (the geoid height of the area) when given.
///
/// Runways: threshold position, heading, length, width and elevation, from a JSON data file
/// (load_runways(), format in data/runways/README.md) or the API. A runway that lies outside
/// the raster is refused (its elevation would not be the terrain's).
///
/// The flight model's own ground (where its landing gear touches) stays flat at the initial
/// conditions' terrain elevation (libfdm has one terrain elevation per model); a Terrain gives
/// a SimulatedVehicle its AGL altitude (the navigation solution's altitude_agl_m, reported in
/// STANAG #102) and its ground-contact check: flying into the terrain is a crash, reported as a
/// Mechanical subsystem failure (an alert), not a silent stop.
///
/// Example:
/// @code
///   avsim::TerrainOptions o;
///   o.elevation_m = 420.0;                       // flat, or:
///   o.elevation_file = "data/terrain/hill.asc";  // a raster
///   auto terrain = std::make_shared<avsim::Terrain>(avsim::Terrain::load(o));
///   for (const auto& r : avsim::load_runways("data/runways/example.json")) terrain->add_runway(r);
///   double h_m = terrain->elevation_m(lat_rad, lon_rad);
///   setup.terrain = terrain;  // VehicleSetup
/// @endcode
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace avsim {

/// One runway. Slots:
/// | name                     | type   | unit | default | valid                              |
/// |--------------------------|--------|------|---------|------------------------------------|
/// | name                     | string | -    | ""      | not empty, e.g. "09"               |
/// | threshold_latitude_rad   | double | rad  | 0       | [-pi/2, pi/2]                      |
/// | threshold_longitude_rad  | double | rad  | 0       | [-pi, pi]                          |
/// | heading_rad              | double | rad  | 0       | [0, 2 pi): true direction of take-off/landing from the threshold |
/// | length_m                 | double | m    | 0       | (0, 10000]                         |
/// | width_m                  | double | m    | 0       | (0, 200]                           |
/// | elevation_m              | double | m    | 0       | [-500, 9000]: of the threshold     |
struct Runway {
  std::string name;
  double threshold_latitude_rad{0.0};
  double threshold_longitude_rad{0.0};
  double heading_rad{0.0};
  double length_m{0.0};
  double width_m{0.0};
  double elevation_m{0.0};

  /// @return empty when valid, else a message naming the runway, the slot and its value.
  [[nodiscard]] std::string validate() const;
};

/// How the terrain is made. Slots:
/// | name           | type   | unit | default | meaning                                       |
/// |----------------|--------|------|---------|-----------------------------------------------|
/// | elevation_m    | double | m    | 0       | flat elevation (and outside the raster), [-500, 9000] |
/// | elevation_file | path   | -    | ""      | raster to read (empty: flat)                  |
/// | offset_m       | double | m    | 0       | added to every raster value (geoid height), [-200, 200] |
struct TerrainOptions {
  double elevation_m{0.0};
  std::filesystem::path elevation_file;
  double offset_m{0.0};

  /// @return empty when valid, else a message naming the slot and its value.
  [[nodiscard]] std::string validate() const;
};

/// @return whether elevation files can be read (libavsim was built with GDAL).
bool terrain_files_supported();

/// Ground elevation and runways (see the file comment). Copyable value type; share one between
/// vehicles with a shared_ptr<const Terrain>.
class Terrain {
 public:
  /// Flat at 0 m, no runways.
  Terrain();
  /// Flat at `elevation_m`.
  explicit Terrain(double elevation_m);
  ~Terrain();
  Terrain(const Terrain&);
  Terrain& operator=(const Terrain&);
  Terrain(Terrain&&) noexcept;
  Terrain& operator=(Terrain&&) noexcept;

  /// Builds the terrain of `options`, reading its elevation file.
  /// @throws avsim::Error for an invalid option, a file that cannot be read (naming it and why),
  ///         a raster that is not in latitude/longitude, or a build without GDAL.
  static Terrain load(const TerrainOptions& options);

  /// @return the ground elevation [m] at a position (rad); the flat elevation outside the raster.
  [[nodiscard]] double elevation_m(double latitude_rad, double longitude_rad) const;
  /// @return whether the raster covers the position (always true for flat terrain).
  [[nodiscard]] bool covers(double latitude_rad, double longitude_rad) const;
  /// @return whether an elevation raster is loaded.
  [[nodiscard]] bool has_raster() const;
  /// @return the options it was built from.
  [[nodiscard]] const TerrainOptions& options() const;

  /// Adds a runway.
  /// @throws avsim::Error naming the runway and slot when it is invalid, its name is taken, or
  ///         its threshold or far end lies outside the raster.
  void add_runway(const Runway& runway);
  /// @return the runways, in the order added.
  [[nodiscard]] const std::vector<Runway>& runways() const;
  /// @return the runway called `name`, or nullptr.
  [[nodiscard]] const Runway* find_runway(std::string_view name) const;

  struct Raster;

 private:
  TerrainOptions options_;
  std::shared_ptr<const Raster> raster_;  // immutable once loaded: copies share it
  std::vector<Runway> runways_;
};

/// Reads runways from a JSON file: `{ "runways": [ { "name": "09", "threshold": {
/// "latitude_deg": 47.0, "longitude_deg": 8.0 }, "heading_deg": 90, "length_m": 800,
/// "width_m": 20, "elevation_m": 420 }, ... ] }` (every key required; comments allowed).
/// @return the runways, each validated.
/// @throws avsim::Error naming the file, the runway (index and name) and the key.
std::vector<Runway> load_runways(const std::filesystem::path& file);

}  // namespace avsim
