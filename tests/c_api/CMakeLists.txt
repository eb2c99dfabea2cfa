# Tests of the C ABI (bindings/c): header compile tests (C99 and C++), a C program flying a mission
# through the ABI, and misuse tests. All carry the label c_api.
if(NOT TARGET avsim_c)
  return()
endif()

set(_c_api_strict -Wall -Wextra -pedantic -Werror)
get_target_property(_c_api_inc avsim_c INTERFACE_INCLUDE_DIRECTORIES)

# The header must compile as strict C99: a build target (fails the build) and a ctest test that
# runs the C compiler on it (fails the test run).
add_library(c_api_header_c99 OBJECT header_c99.c header_cxx.cpp)
target_include_directories(c_api_header_c99 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../bindings/c/include)
set_target_properties(c_api_header_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_api_header_c99 PRIVATE ${_c_api_strict})
add_test(NAME "c_api: header compiles as C99 -pedantic -Werror"
         COMMAND ${CMAKE_C_COMPILER} -std=c99 ${_c_api_strict} -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/bindings/c/include ${CMAKE_CURRENT_SOURCE_DIR}/header_c99.c)
add_test(NAME "c_api: header compiles as C++ -pedantic -Werror"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 ${_c_api_strict} -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/bindings/c/include ${CMAKE_CURRENT_SOURCE_DIR}/header_cxx.cpp)

foreach(prog mission_flight misuse launch_flight follow_stores landing payload_track)
  add_executable(c_api_${prog} ${prog}.c)
  target_link_libraries(c_api_${prog} PRIVATE avsim_c m Threads::Threads)
  set_target_properties(c_api_${prog} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(c_api_${prog} PRIVATE ${_c_api_strict})
endforeach()
add_test(NAME "c_api: C program flies a mission through the ABI"
         COMMAND c_api_mission_flight ${PROJECT_SOURCE_DIR})
add_test(NAME "c_api: C program starts, launches and refuses a parked vehicle through the ABI"
         COMMAND c_api_launch_flight ${PROJECT_SOURCE_DIR})
add_test(NAME "c_api: C program lands through the ABI (wave-off, then a landing to a stop)"
         COMMAND c_api_landing ${PROJECT_SOURCE_DIR})
add_test(NAME "c_api: misuse returns errors and never crashes"
         COMMAND c_api_misuse ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME "c_api: follow the lead and stores through the ABI"
         COMMAND c_api_follow_stores ${PROJECT_SOURCE_DIR})
add_test(NAME "c_api: EO/IR payload tracks a player through the ABI"
         COMMAND c_api_payload_track ${PROJECT_SOURCE_DIR})
set_tests_properties(
  "c_api: header compiles as C99 -pedantic -Werror"
  "c_api: header compiles as C++ -pedantic -Werror"
  "c_api: C program flies a mission through the ABI"
  "c_api: C program lands through the ABI (wave-off, then a landing to a stop)"
  "c_api: misuse returns errors and never crashes"
  "c_api: C program starts, launches and refuses a parked vehicle through the ABI"
  "c_api: follow the lead and stores through the ABI"
  "c_api: EO/IR payload tracks a player through the ABI"
  PROPERTIES LABELS c_api)

# The C ABI's VSM against libvsm's CucsClient, and its DIS against a libdis Listener, over loopback
# UDP (C++, Catch2). Needs the VSM glue
# (built with the apps).
if(AVSIM_BUILD_APPS)
  add_executable(c_api_vsm_tests vsm_test.cpp flightgear_test.cpp dis_test.cpp)
  target_link_libraries(c_api_vsm_tests PRIVATE avsim_test_main avsim_c avsim::vsm avsim::dis avsim_warnings)
  catch_discover_tests(c_api_vsm_tests TEST_PREFIX "c_api: " PROPERTIES LABELS c_api SKIP_REGULAR_EXPRESSION "SKIPPED:"
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
