# Tests of apps/common, the avsim <-> vsm glue (what avsim-vsm reports and how it maps
# commands): built only with the applications (the glue target lives in apps/).
if(NOT TARGET avsim_vsm_glue)
  return()
endif()
file(GLOB glue_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glue_tests ${glue_test_srcs})
target_link_libraries(glue_tests PRIVATE avsim_test_main avsim_vsm_glue avsim_warnings)
catch_discover_tests(glue_tests TEST_PREFIX "glue: " PROPERTIES LABELS glue SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
