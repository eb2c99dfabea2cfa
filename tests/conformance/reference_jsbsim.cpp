#include "reference_jsbsim.hpp"

#include <cstdlib>

#include "test_paths.hpp"

namespace conformance {

std::optional<std::filesystem::path> reference_jsbsim() {
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM"); env && *env && std::filesystem::is_regular_file(env)) {
    return std::filesystem::path(env);
  }
  for (const std::filesystem::path& p : {test_paths::source_dir() / "build/reference/usr/games/JSBSim",
                                         test_paths::binary_dir() / "reference/usr/games/JSBSim"}) {
    if (std::filesystem::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

}  // namespace conformance
