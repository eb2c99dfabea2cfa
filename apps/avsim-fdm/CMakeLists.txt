# avsim-fdm: the command-line runner of libfdm (JSBSim's standalone program, in our style).
find_package(CLI11 REQUIRED)
add_executable(avsim-fdm main.cpp)
target_link_libraries(avsim-fdm PRIVATE avsim::fdm CLI11::CLI11 avsim_warnings)
# Default --root when none is given: the source tree's data/ (an installed copy is found next).
target_compile_definitions(avsim-fdm PRIVATE
  AVSIM_FDM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  AVSIM_FDM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/avsim")
install(TARGETS avsim-fdm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# tests/apps/ runs this binary: build it before the apps_tests executable. The tests folder is
# configured after apps/, so the dependency is added once the whole project has been read.
function(avsim_fdm_add_test_dependency)
  if(TARGET apps_tests)
    add_dependencies(apps_tests avsim-fdm)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL avsim_fdm_add_test_dependency)
