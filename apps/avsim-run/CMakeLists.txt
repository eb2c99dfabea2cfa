# avsim-run: flies a scenario file (data/scenarios/README.md) in batch and writes truth and
# reported (sensor) state per vehicle to a CSV file.
find_package(CLI11 REQUIRED)
add_executable(avsim-run main.cpp)
target_link_libraries(avsim-run PRIVATE avsim::avsim CLI11::CLI11 avsim_app_cli avsim_app_progress avsim_warnings)
install(TARGETS avsim-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
