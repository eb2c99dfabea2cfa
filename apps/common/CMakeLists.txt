# avsim_cucs_console: the console CUCS interpreter (avsim-cucs, and avsim-vsm's --console) over
# the vehicle adapter library (avsim::vsm_adapter, libvsm_adapter/).
add_library(avsim_cucs_console STATIC cucs_console.cpp)
target_include_directories(avsim_cucs_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avsim_cucs_console PUBLIC avsim::vsm_adapter PRIVATE avsim_warnings)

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

# avsim_app_progress: progress.hpp, the progress line on a terminal and "-" = standard output for
# data (status lines to stderr then). No dependencies (avsim-fdm links it statically).
add_library(avsim_app_progress STATIC progress.cpp)
target_include_directories(avsim_app_progress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avsim_app_progress PRIVATE avsim_warnings)
