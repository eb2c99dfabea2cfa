// What the comparisons with the reference JSBSim share: finding the binary, quoting paths for
// the shell, reading the end of a log.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace conformance {

// The reference JSBSim: $AVSIM_REFERENCE_JSBSIM, else build/reference/usr/games/JSBSim (as
// scripts/install-deps fetches it), else <build>/reference/usr/games/JSBSim; nullopt if none.
std::optional<std::filesystem::path> reference_jsbsim();

// `p` in single quotes, for a shell command line.
std::string quoted(const std::filesystem::path& p);

// The last `chars` characters of a text file (all of it when shorter).
std::string tail_of(const std::filesystem::path& file, std::size_t chars);

// True when the environment variable CI is "true": a test that cannot run its comparison then
// fails instead of skipping.
bool in_ci();

}  // namespace conformance
