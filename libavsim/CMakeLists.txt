find_package(nlohmann_json 3 REQUIRED)
avsim_add_library(NAME avsim)
target_link_libraries(avsim PUBLIC avsim::fdm Eigen3::Eigen PRIVATE spdlog::spdlog
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only, private
# Terrain elevation files (GeoTIFF, DTED, ...) through GDAL when it is installed (Debian
# libgdal-dev, scripts/install-deps); without it avsim::Terrain is flat only.
find_package(GDAL QUIET)
if(GDAL_FOUND)
  target_link_libraries(avsim PRIVATE GDAL::GDAL)
  target_compile_definitions(avsim PRIVATE AVSIM_HAVE_GDAL=1)
  set(AVSIM_HAVE_GDAL ON CACHE INTERNAL "libavsim reads terrain files through GDAL")
else()
  set(AVSIM_HAVE_GDAL OFF CACHE INTERNAL "libavsim reads terrain files through GDAL")
endif()
