cmake_minimum_required(VERSION 3.20)
project(Avsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Unmanned aircraft simulator and STANAG 4586 VSM")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AVSIM_BUILD_TESTS "Build the tests" ON)
option(AVSIM_BUILD_EXAMPLES "Build the examples" ON)
option(AVSIM_BUILD_APPS "Build the applications" ON)
option(AVSIM_BUILD_BENCH "Build the benchmarks" ON)
option(AVSIM_BUILD_C_API "Build the C ABI shared library" ON)
option(AVSIM_BUILD_PYTHON "Build the Python module" ON)
# scripts/ci's sanitizer stages: the libFuzzer targets of tests/fuzz linked to the libraries (which
# the caller compiles with -fsanitize=fuzzer-no-link,...), and extra environment entries for the
# tests that load the native module into Python (e.g. LD_PRELOAD of the ASan run time).
option(AVSIM_FUZZ "Build every libFuzzer target against the (instrumented) libraries; clang only" OFF)
set(AVSIM_PYTHON_TEST_ENV "" CACHE STRING "Extra NAME=VALUE environment entries for the Python tests")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(warnings)
include(avsim_add_library)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

if(AVSIM_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(libfdm)
add_subdirectory(libavsim)
add_subdirectory(libvsm)
add_subdirectory(libdis)
add_subdirectory(libvsm_adapter)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bindings/CMakeLists.txt")
  add_subdirectory(bindings)
endif()
if(AVSIM_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(AVSIM_BUILD_EXAMPLES AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt")
  add_subdirectory(examples)
endif()
if(AVSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AVSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Installable package: find_package(Avsim) gives avsim::fdm, avsim::avsim, avsim::vsm.
include(CMakePackageConfigHelpers)
install(EXPORT AvsimTargets NAMESPACE avsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avsim)
configure_package_config_file(cmake/AvsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/AvsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/AvsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/AvsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/AvsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Avsim)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/avsim)

# pkg-config files (relocatable: the prefix is found from the .pc file's own folder).
# avsim.pc: the C ABI; avsim-fdm.pc, avsim-sim.pc (libavsim), avsim-vsm.pc: the C++ libraries.
set(AVSIM_PC_GDAL_REQUIRES "")
if(AVSIM_HAVE_GDAL)
  set(AVSIM_PC_GDAL_REQUIRES ", gdal")  # the static libavsim links GDAL (terrain files)
endif()
file(RELATIVE_PATH AVSIM_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
set(_avsim_pc avsim-fdm avsim-sim avsim-vsm)
if(AVSIM_BUILD_C_API)
  list(APPEND _avsim_pc avsim)
endif()
foreach(_pc ${_avsim_pc})
  configure_file(cmake/pkgconfig/${_pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${_pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${_pc}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
