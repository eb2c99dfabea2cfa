# avsim-vsm: scenario vehicles behind a STANAG 4586 VSM over UDP (docs/avsim-vsm.md).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(avsim-vsm main.cpp control_protocol.cpp control_session.cpp control_channel.cpp)
target_link_libraries(avsim-vsm PRIVATE avsim::vsm_adapter avsim_cucs_console CLI11::CLI11 nlohmann_json::nlohmann_json
                      avsim_app_data avsim_app_cli avsim_app_progress avsim_warnings)
install(TARGETS avsim-vsm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
