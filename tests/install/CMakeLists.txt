# The installed package: `cmake --install` of this build into a temporary prefix, then two
# out-of-tree consumers built and run from there (C++ with find_package(Avsim), C with
# pkg-config avsim), and the installed avsim-fdm finding its data under <prefix>/share/avsim.
# Needs the whole tree built (cmake --install installs every target), as ./scripts/test does.
find_program(AVSIM_PKG_CONFIG pkg-config)
add_test(NAME "install: find_package(Avsim) and pkg-config consumers from a temporary prefix"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DTEST_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DPKG_CONFIG=${AVSIM_PKG_CONFIG}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties("install: find_package(Avsim) and pkg-config consumers from a temporary prefix"
  PROPERTIES LABELS install TIMEOUT 1200)
