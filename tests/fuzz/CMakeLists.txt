# libFuzzer targets (clang only; with another compiler nothing is built here):
#   vsm_decode_fuzz     STANAG 4586 decoders, both editions (invariants in the source)
#   aircraft_xml_fuzz   the aircraft XML loader (fdm::AircraftDefinition::load_file)
#   scenario_json_fuzz  scenario JSON (avsim::parse_scenario)
#   mission_file_fuzz   mission files (avsim_vsm::parse_mission_json, then write/read back)
# Seed corpora: corpus/<target>/ (small files written for the project). scripts/ci runs each
# target for a bounded time (its fuzz stage).
#
# With -DAVSIM_FUZZ=ON (scripts/ci's build-asan/: the whole tree compiled with
# -fsanitize=address,undefined,fuzzer-no-link) every target links the instrumented libraries.
# Without it, a clang build gets vsm_decode_fuzz only, compiling libvsm's sources itself with
# coverage and sanitizers so that the ordinary avsim::vsm library stays uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "tests/fuzz: ${CMAKE_CXX_COMPILER_ID} is not clang, libFuzzer targets skipped")
  return()
endif()

if(AVSIM_FUZZ)
  foreach(pair "vsm_decode_fuzz=avsim::vsm" "aircraft_xml_fuzz=avsim::fdm"
               "scenario_json_fuzz=avsim::avsim" "mission_file_fuzz=avsim::vsm_adapter")
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 0 fuzz_target)
    list(GET parts 1 fuzz_lib)
    add_executable(${fuzz_target} ${fuzz_target}.cpp)
    target_compile_features(${fuzz_target} PRIVATE cxx_std_20)
    target_compile_options(${fuzz_target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${fuzz_target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${fuzz_target} PRIVATE ${fuzz_lib} avsim_warnings)
    target_compile_definitions(${fuzz_target} PRIVATE AVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  return()
endif()

find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
set(vsm_fuzz_libvsm ${CMAKE_CURRENT_SOURCE_DIR}/../../libvsm)
file(GLOB_RECURSE vsm_fuzz_lib_srcs CONFIGURE_DEPENDS ${vsm_fuzz_libvsm}/src/*.cpp)
add_executable(vsm_decode_fuzz vsm_decode_fuzz.cpp ${vsm_fuzz_lib_srcs})
target_include_directories(vsm_decode_fuzz PRIVATE
  $<TARGET_PROPERTY:vsm,INTERFACE_INCLUDE_DIRECTORIES> ${vsm_fuzz_libvsm}/src)
target_compile_features(vsm_decode_fuzz PRIVATE cxx_std_20)
target_compile_options(vsm_decode_fuzz PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
target_link_options(vsm_decode_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(vsm_decode_fuzz PRIVATE Threads::Threads spdlog::spdlog avsim_warnings)
