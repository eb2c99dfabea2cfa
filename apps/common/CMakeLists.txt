# avsim_vsm_glue: the small target joining libavsim and libvsm for the apps (the libraries stay
# independent of each other): vsm::VehicleInterface over avsim::SimulatedVehicle, mission
# conversions, mission files and the console CUCS interpreter.
find_package(nlohmann_json 3 REQUIRED)
add_library(avsim_vsm_glue STATIC
  avsim_vsm_glue.cpp
  codec_options.cpp
  cucs_console.cpp
  mission_file.cpp)
target_include_directories(avsim_vsm_glue PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avsim_vsm_glue PUBLIC avsim::avsim avsim::vsm
                      PRIVATE nlohmann_json::nlohmann_json avsim_warnings)
set_target_properties(avsim_vsm_glue PROPERTIES POSITION_INDEPENDENT_CODE ON)

# avsim_app_data: data_dir.hpp, where an application finds data/ (AVSIM_DATA_DIR, then
# <exe>/../share/avsim, then the source tree for executables in this build tree's apps/ only).
add_library(avsim_app_data INTERFACE)
target_include_directories(avsim_app_data INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(avsim_app_data INTERFACE
  AVSIM_APPS_BUILD_DIR="${PROJECT_BINARY_DIR}/apps"
  AVSIM_APPS_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# avsim_app_cli: --version and --log-level / SPDLOG_LEVEL (logs on stderr) for the applications.
add_library(avsim_app_cli STATIC app_cli.cpp)
target_include_directories(avsim_app_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avsim_app_cli PUBLIC avsim::vsm PRIVATE spdlog::spdlog avsim_warnings)
