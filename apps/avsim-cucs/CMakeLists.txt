# avsim-cucs: console CUCS and test panel (docs/avsim-vsm.md).
find_package(CLI11 REQUIRED)
add_executable(avsim-cucs main.cpp)
target_link_libraries(avsim-cucs PRIVATE avsim::vsm_adapter avsim_cucs_console CLI11::CLI11 avsim_app_cli avsim_warnings)
install(TARGETS avsim-cucs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
