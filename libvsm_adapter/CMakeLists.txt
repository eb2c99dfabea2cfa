# vsm_adapter (avsim::vsm_adapter): joins libavsim and libvsm, which stay independent of each
# other: avsim_vsm::SimulatedVehicleAdapter (vsm::VehicleInterface over an avsim::SimulatedVehicle),
# the mission conversions both ways, mission files (JSON), the `vsm.codec` options and the DIS
# link of a World (avsim_vsm::DisLink over libdis). Used by
# avsim-vsm, avsim-cucs and the C ABI; exported and installed like the other libraries.
find_package(nlohmann_json 3 REQUIRED)
avsim_add_library(NAME vsm_adapter)
target_link_libraries(vsm_adapter PUBLIC avsim::avsim avsim::vsm avsim::dis
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
