#include "reference_jsbsim.hpp"

#include <cstdlib>
#include <cstring>

#include "test_paths.hpp"

namespace conformance {

std::optional<std::filesystem::path> reference_jsbsim() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM"); env && *env) {
    if (fs::is_regular_file(env)) return fs::path(env);
  }
  for (const fs::path& p : {test_paths::source_dir() / "build/reference/usr/games/JSBSim",
                            test_paths::binary_dir() / "reference/usr/games/JSBSim"}) {
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}

std::string quoted(const std::filesystem::path& p) {
  std::string s = "'";  // (built up with += : GCC 12 gives a false -Wrestrict warning for "'" + std::string&&)
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace conformance
