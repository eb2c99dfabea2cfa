// Finding the reference JSBSim binary for the comparison tests.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace conformance {

// The reference JSBSim: $AVSIM_REFERENCE_JSBSIM, else <source>/build/reference/usr/games/JSBSim,
// else <build>/reference/usr/games/JSBSim; nullopt when none is there.
std::optional<std::filesystem::path> reference_jsbsim();

// True when the environment says this is a CI run (CI=true): a test that needs the reference
// then fails instead of skipping.
bool running_in_ci();

}  // namespace conformance
