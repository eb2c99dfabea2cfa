# vsm_flood: a loopback VSM under a flood of authorisation requests with fresh CUCS IDs; prints
# the amplification factor, the RSS growth and the controlling CUCS's telemetry rate.
add_executable(vsm_flood_bench vsm_flood_bench.cpp)
target_link_libraries(vsm_flood_bench PRIVATE avsim::vsm avsim_warnings)
