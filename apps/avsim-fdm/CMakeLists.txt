# avsim-fdm: the command-line runner of libfdm (JSBSim's standalone program, in our style).
find_package(CLI11 REQUIRED)
add_executable(avsim-fdm main.cpp)
# Default --root when none is given: apps/common/data_dir.hpp (AVSIM_DATA_DIR, <exe>/../share/avsim).
target_link_libraries(avsim-fdm PRIVATE avsim::fdm CLI11::CLI11 avsim_app_data avsim_app_progress avsim_warnings)
# Start-up: a short run is dominated by the dynamic loader resolving libstdc++'s symbols (1.7 M
# of 7.5 M instructions for a light aircraft and 0.01 s); linked statically there is nothing to
# resolve. libfdm needs no shared library of its own, so the whole program links statically.
option(AVSIM_FDM_STATIC "link avsim-fdm statically (faster start-up)" ON)
if(AVSIM_FDM_STATIC AND CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(avsim-fdm PRIVATE -static)
endif()
install(TARGETS avsim-fdm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# tests/apps/ runs this binary: build it before the apps_tests executable. The tests folder is
# configured after apps/, so the dependency is added once the whole project has been read.
function(avsim_fdm_add_test_dependency)
  if(TARGET apps_tests)
    add_dependencies(apps_tests avsim-fdm)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL avsim_fdm_add_test_dependency)
