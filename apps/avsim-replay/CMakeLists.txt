# avsim-replay: plays one side of a recorded session (pcap) to a live VSM or CUCS (docs/avsim-vsm.md).
find_package(CLI11 REQUIRED)
add_executable(avsim-replay main.cpp)
target_link_libraries(avsim-replay PRIVATE avsim::vsm CLI11::CLI11 avsim_app_cli avsim_app_progress avsim_warnings)
install(TARGETS avsim-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
