find_package(nlohmann_json 3 REQUIRED)
avsim_add_library(NAME avsim)
target_link_libraries(avsim PUBLIC avsim::fdm Eigen3::Eigen PRIVATE spdlog::spdlog
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only, private
