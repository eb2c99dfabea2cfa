# avsim-cucs: console CUCS and test panel (docs/avsim-vsm.md).
find_package(CLI11 REQUIRED)
add_executable(avsim-cucs main.cpp line_input.cpp)
target_link_libraries(avsim-cucs PRIVATE avsim::vsm_adapter avsim_cucs_console CLI11::CLI11 avsim_app_cli avsim_warnings)
# Line editing and history on a terminal through GNU readline (Debian libreadline-dev,
# scripts/install-deps) when it is installed; without it stdin is read line by line.
find_path(AVSIM_READLINE_INCLUDE_DIR readline/readline.h)
find_library(AVSIM_READLINE_LIBRARY readline)
if(AVSIM_READLINE_INCLUDE_DIR AND AVSIM_READLINE_LIBRARY)
  target_include_directories(avsim-cucs PRIVATE ${AVSIM_READLINE_INCLUDE_DIR})
  target_link_libraries(avsim-cucs PRIVATE ${AVSIM_READLINE_LIBRARY})
  target_compile_definitions(avsim-cucs PRIVATE AVSIM_HAVE_READLINE=1)
endif()
install(TARGETS avsim-cucs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
