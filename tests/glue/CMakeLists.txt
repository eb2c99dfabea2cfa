# Tests of the avsim <-> vsm adapter library (libvsm_adapter/: what avsim-vsm reports, how it maps
# commands, mission files).
file(GLOB glue_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glue_tests ${glue_test_srcs})
target_link_libraries(glue_tests PRIVATE avsim_test_main avsim::vsm_adapter avsim_warnings)
catch_discover_tests(glue_tests TEST_PREFIX "glue: " PROPERTIES LABELS glue SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
