// Where the conformance tests find the reference JSBSim binary, and what they do without it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace conformance {

// $AVSIM_REFERENCE_JSBSIM, else <source>/build/reference/usr/games/JSBSim (as
// scripts/install-deps fetches it), else <build>/reference/usr/games/JSBSim; nullopt if none is a
// file.
std::optional<std::filesystem::path> reference_jsbsim();

// True when the environment says the tests run in CI (CI=true): a test that needs the reference
// binary then FAILs without it instead of reporting SKIPPED.
bool running_in_ci();

// '<path>' for a shell command line.
std::string quoted(const std::filesystem::path& p);

}  // namespace conformance
