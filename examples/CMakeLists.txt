# Examples of embedding avsim. Each is also a ctest test (label examples) that runs it briefly.
#  - ground_station_harness (C++): a test-harness loop against the C++ API.
#  - plugin_host (C): loads libavsim_c with dlopen() and steps a vehicle every frame.
# The top level adds this folder before it calls enable_testing(); enable it here so that the
# add_test() calls below reach ctest.
if(AVSIM_BUILD_TESTS)
  enable_testing()
endif()
add_executable(example_ground_station_harness ground_station_harness.cpp)
target_link_libraries(example_ground_station_harness PRIVATE avsim::avsim avsim_warnings)
add_test(NAME "examples: ground_station_harness"
         COMMAND example_ground_station_harness ${PROJECT_SOURCE_DIR}/data/scenarios/default.json 120)

if(TARGET avsim_c AND UNIX)
  add_executable(example_plugin_host plugin_host.c)
  # Only the header: the library itself is loaded at run time.
  target_include_directories(example_plugin_host PRIVATE ${PROJECT_SOURCE_DIR}/bindings/c/include)
  target_link_libraries(example_plugin_host PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(example_plugin_host PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_options(example_plugin_host PRIVATE -Wall -Wextra -pedantic)
  add_dependencies(example_plugin_host avsim_c)
  add_test(NAME "examples: plugin_host"
           COMMAND example_plugin_host $<TARGET_FILE:avsim_c> ${PROJECT_SOURCE_DIR}/data 500)
endif()

# Python examples (python/): run against the package built in bindings/python, with assertions on
# the numbers inside each script.
if(TARGET avsim_python_core)
  set(_py_pkg_env "PYTHONPATH=$<TARGET_FILE_DIR:avsim_python_core>/.." ${AVSIM_PYTHON_TEST_ENV})
  add_test(NAME "examples: python mission_engine_failure"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mission_engine_failure.py
                   --data ${PROJECT_SOURCE_DIR}/data
                   --out ${CMAKE_CURRENT_BINARY_DIR}/mission_engine_failure.png)
  set_tests_properties("examples: python mission_engine_failure" PROPERTIES
                       ENVIRONMENT "${_py_pkg_env}")
  if(TARGET avsim-vsm OR AVSIM_BUILD_APPS)
    add_test(NAME "examples: python cucs_session"
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/cucs_session.py
                     --avsim-vsm $<TARGET_FILE:avsim-vsm> --data ${PROJECT_SOURCE_DIR}/data)
    set_tests_properties("examples: python cucs_session" PROPERTIES
                         ENVIRONMENT "${_py_pkg_env}" TIMEOUT 120)
  endif()
endif()

get_property(_example_tests DIRECTORY PROPERTY TESTS)
if(_example_tests)
  set_tests_properties(${_example_tests} PROPERTIES LABELS examples)
endif()
