# cmake -P script of tests/install/CMakeLists.txt. Fails (message(FATAL_ERROR)) naming the step.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The export names only our targets and documented dependencies.
file(GLOB_RECURSE target_files ${prefix}/*/AvsimTargets*.cmake)
if(NOT target_files)
  message(FATAL_ERROR "no AvsimTargets*.cmake under ${prefix}")
endif()
foreach(f ${target_files})
  file(READ ${f} text)
  foreach(internal avsim_warnings avsim_vsm_glue nlohmann_json CLI11 "${BUILD_DIR}")
    string(FIND "${text}" "${internal}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names '${internal}' (internal or build-only)")
    endif()
  endforeach()
endforeach()
file(GLOB_RECURSE pc_dirs LIST_DIRECTORIES true ${prefix}/*/pkgconfig)
list(FILTER pc_dirs INCLUDE REGEX "pkgconfig$")
if(NOT pc_dirs)
  message(FATAL_ERROR "no pkgconfig folder under ${prefix}")
endif()
list(GET pc_dirs 0 pc_dir)
set(data ${prefix}/share/avsim)

# 1. C++ consumer: find_package(Avsim) with avsim::fdm, avsim::avsim, avsim::vsm, avsim::c_api.
run("configure the C++ consumer" ${CMAKE_COMMAND} -S ${TEST_SOURCE_DIR}/consumer_cxx -B ${WORK_DIR}/cxx
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
run("build the C++ consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/cxx -j2)
run("run the C++ consumer" ${WORK_DIR}/cxx/consumer_cxx ${data} ${WORK_DIR})
message(STATUS "${last_output}")
run("run the C consumer built with CMake" ${WORK_DIR}/cxx/consumer_c_cmake ${data})

# 2. C consumer: pkg-config avsim.
if(NOT PKG_CONFIG)
  message(FATAL_ERROR "pkg-config not found (scripts/install-deps installs it)")
endif()
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs avsim OUTPUT_VARIABLE flags
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs avsim failed (PKG_CONFIG_PATH=${pc_dir})")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run("compile the C consumer with pkg-config" ${C_COMPILER} -std=c99 -o ${WORK_DIR}/consumer_c
    ${TEST_SOURCE_DIR}/consumer_c/consumer.c ${flags} -lm)
execute_process(COMMAND ${PKG_CONFIG} --variable=libdir avsim OUTPUT_VARIABLE libdir
                OUTPUT_STRIP_TRAILING_WHITESPACE)
set(ENV{LD_LIBRARY_PATH} ${libdir})
run("run the C consumer" ${WORK_DIR}/consumer_c ${data})
message(STATUS "${last_output}")
unset(ENV{LD_LIBRARY_PATH})
foreach(pc avsim-fdm avsim-sim avsim-vsm)
  run("pkg-config ${pc}" ${PKG_CONFIG} --cflags --libs ${pc})
endforeach()

# 3. Installed executables find their data under <prefix>/share/avsim, never the source tree.
run("installed avsim-fdm, data found beside it" ${prefix}/bin/avsim-fdm --aircraft=tactical_uav
    --initfile=cruise --end=1)
file(RENAME ${data} ${WORK_DIR}/moved-data)
execute_process(COMMAND ${prefix}/bin/avsim-fdm --aircraft=tactical_uav --initfile=cruise --end=1
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET WORKING_DIRECTORY ${WORK_DIR})
if(rc EQUAL 0)
  message(FATAL_ERROR "the installed avsim-fdm flew without <prefix>/share/avsim: it read data "
                      "from elsewhere (the source tree?)")
endif()
set(ENV{AVSIM_DATA_DIR} ${WORK_DIR}/moved-data)
run("installed avsim-fdm with AVSIM_DATA_DIR" ${prefix}/bin/avsim-fdm --aircraft=tactical_uav
    --initfile=cruise --end=1)
run("installed avsim-vsm with AVSIM_DATA_DIR (default scenario)" ${prefix}/bin/avsim-vsm --end=1
    --speed=20 --port=0 --quiet)
unset(ENV{AVSIM_DATA_DIR})
message(STATUS "install test passed")
