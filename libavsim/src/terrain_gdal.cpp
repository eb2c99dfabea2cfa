// Reading an elevation raster through GDAL (compiled with GDAL when CMake finds it; without it
// every file is refused with a clear error).
#include "terrain_raster.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "avsim/vehicle_config.hpp"

#ifdef AVSIM_HAVE_GDAL
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#endif

namespace avsim {

bool terrain_files_supported() {
#ifdef AVSIM_HAVE_GDAL
  return true;
#else
  return false;
#endif
}

#ifdef AVSIM_HAVE_GDAL
Terrain::Raster read_elevation_raster(const std::filesystem::path& file) {
  const std::string who = "terrain elevation file '" + file.string() + "': ";
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(file.string().c_str(), GA_ReadOnly));
  CPLPopErrorHandler();
  if (ds == nullptr) {
    throw Error(who + "cannot be read (" + (std::filesystem::exists(file)
                                                ? std::string(CPLGetLastErrorMsg())
                                                : std::string("no such file")) + ")");
  }
  struct Close {
    GDALDataset* d;
    ~Close() { GDALClose(d); }
  } close{ds};
  if (ds->GetRasterCount() < 1) throw Error(who + "has no raster band");
  double gt[6] = {0, 1, 0, 0, 0, -1};
  if (ds->GetGeoTransform(gt) != CE_None) throw Error(who + "has no geotransform (georeferencing)");
  if (gt[2] != 0.0 || gt[4] != 0.0) throw Error(who + "is rotated (a north-up grid is needed)");
  if (const OGRSpatialReference* srs = ds->GetSpatialRef(); srs != nullptr && !srs->IsEmpty() &&
                                                            !srs->IsGeographic()) {
    throw Error(who + "is in a projected coordinate system; a latitude/longitude (geographic) "
                      "raster is needed");
  }
  Terrain::Raster r;
  r.columns = ds->GetRasterXSize();
  r.rows = ds->GetRasterYSize();
  r.lon0_deg = gt[0];
  r.dlon_deg = gt[1];
  r.lat0_deg = gt[3];
  r.dlat_deg = gt[5];
  if (r.columns < 2 || r.rows < 2) throw Error(who + "needs at least 2 x 2 posts");
  if (!(std::abs(r.lat0_deg) <= 90.5 && std::abs(r.lon0_deg) <= 360.5 && r.dlon_deg > 0.0 &&
        r.dlat_deg != 0.0)) {
    throw Error(who + "has a geotransform that is not latitude/longitude in degrees");
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  r.values.resize(static_cast<std::size_t>(r.columns) * static_cast<std::size_t>(r.rows));
  if (band->RasterIO(GF_Read, 0, 0, r.columns, r.rows, r.values.data(), r.columns, r.rows,
                     GDT_Float32, 0, 0) != CE_None) {
    throw Error(who + "band 1 cannot be read (" + std::string(CPLGetLastErrorMsg()) + ")");
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  for (float& v : r.values) {
    if ((has_nodata && static_cast<double>(v) == static_cast<double>(static_cast<float>(nodata))) ||
        !std::isfinite(v)) {
      v = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return r;
}
#else
Terrain::Raster read_elevation_raster(const std::filesystem::path& file) {
  throw Error("terrain elevation file '" + file.string() +
              "': this libavsim was built without GDAL (install libgdal-dev, scripts/install-deps, "
              "and reconfigure)");
}
#endif

}  // namespace avsim
