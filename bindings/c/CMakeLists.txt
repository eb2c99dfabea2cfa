# libavsim_c: the C ABI (one C99 header, avsim/avsim.h) as a shared library for plugin hosts and
# other languages. It links the static, PIC libraries; only the AVSIM_API symbols are exported
# (-fvisibility=hidden for our code, --exclude-libs for the static libraries').

# The header's version macros must agree with project(VERSION).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/avsim/avsim.h _avsim_c_version_lines
     REGEX "^#define AVSIM_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "AVSIM_VERSION_${_part} ([0-9]+)" _m "${_avsim_c_version_lines}")
  if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION_${_part})
    message(FATAL_ERROR "bindings/c/include/avsim/avsim.h: AVSIM_VERSION_${_part} is "
                        "'${CMAKE_MATCH_1}' but the project version is ${PROJECT_VERSION}")
  endif()
endforeach()

add_library(avsim_c SHARED src/avsim_c.cpp)
add_library(avsim::c_api ALIAS avsim_c)
target_include_directories(avsim_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(avsim_c PRIVATE avsim::avsim avsim::fdm $<BUILD_INTERFACE:avsim_warnings>)
target_compile_definitions(avsim_c PRIVATE AVSIM_C_BUILDING)
# avsim_vsm_start/stop put a vehicle behind a VSM through the adapter library (avsim::vsm_adapter).
target_link_libraries(avsim_c PRIVATE avsim::vsm_adapter avsim::vsm)
target_compile_definitions(avsim_c PRIVATE AVSIM_C_HAVE_VSM)
set_target_properties(avsim_c PROPERTIES
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME c_api
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(avsim_c PRIVATE "LINKER:--exclude-libs,ALL")
  # Every symbol resolved at link time, except in sanitizer builds: clang links its sanitizer run
  # time into the executable, not into shared libraries, so their __asan_*/__tsan_* references
  # are resolved when the library is loaded.
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    target_link_options(avsim_c PRIVATE "LINKER:--no-undefined")
  endif()
endif()

install(TARGETS avsim_c EXPORT AvsimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/avsim/avsim.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/avsim)
