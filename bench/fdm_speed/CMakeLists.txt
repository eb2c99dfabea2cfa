# fdm_speed: libfdm's speed figures (issue "Speed"): whole-process time against the reference
# JSBSim, 100 instances in lock-step against one, memory per instance and load time.
# Run it through run_fdm_speed.sh (see docs/avsim-fdm.md).
find_package(CLI11 REQUIRED)
add_executable(fdm_speed fdm_speed.cpp)
target_link_libraries(fdm_speed PRIVATE avsim::fdm CLI11::CLI11 avsim_warnings)
set(_avsim_fdm_path "")
if(TARGET avsim-fdm)
  set(_avsim_fdm_path "$<TARGET_FILE:avsim-fdm>")
  add_dependencies(fdm_speed avsim-fdm)
endif()
target_compile_definitions(fdm_speed PRIVATE
  FDM_SPEED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FDM_SPEED_AVSIM_FDM="${_avsim_fdm_path}")
