# vsm_soak: avsim-vsm with 100 vehicles and 10 CUCS (libvsm's CucsClient) for a given time;
# RSS, CPU, telemetry loss and command latency percentiles at the start and at the end.
add_executable(vsm_soak_bench vsm_soak_bench.cpp)
target_link_libraries(vsm_soak_bench PRIVATE avsim::vsm avsim_warnings)
if(TARGET avsim-vsm)
  add_dependencies(vsm_soak_bench avsim-vsm)
  target_compile_definitions(vsm_soak_bench PRIVATE
    AVSIM_VSM_EXE="$<TARGET_FILE:avsim-vsm>" AVSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
