// Private: the elevation raster behind avsim::Terrain (read by terrain_gdal.cpp).
#pragma once

#include <filesystem>
#include <vector>

#include "avsim/terrain.hpp"

namespace avsim {

/// A raster of elevation posts on a latitude/longitude grid (degrees), row 0 at the top.
struct Terrain::Raster {
  int columns{0}, rows{0};
  double lon0_deg{0.0}, lat0_deg{0.0};  // the top-left corner of post (0, 0)'s pixel
  double dlon_deg{1.0}, dlat_deg{-1.0};  // pixel size (dlat < 0: north up)
  std::vector<float> values;             // rows * columns, no-data as NaN
};

/// Reads band 1 of `file` (throws avsim::Error naming the file and why).
Terrain::Raster read_elevation_raster(const std::filesystem::path& file);

}  // namespace avsim
