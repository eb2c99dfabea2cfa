#include "jsbsim_reference.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace conformance {

std::optional<fs::path> reference_jsbsim() {
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM"); env && *env) {
    if (fs::is_regular_file(env)) return fs::path(env);
    WARN("AVSIM_REFERENCE_JSBSIM=" << env << " is not a file; looking in build/reference");
  }
  for (const fs::path& p : {test_paths::source_dir() / "build/reference/usr/games/JSBSim",
                            test_paths::binary_dir() / "reference/usr/games/JSBSim"}) {
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

// (built up with += : GCC 12 gives a false -Wrestrict warning for "'" + std::string&&)
std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

std::string tail_of(const fs::path& file, std::size_t chars) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return s.size() > chars ? s.substr(s.size() - chars) : s;
}

bool in_ci() { return test_paths::ci_run(); }

}  // namespace conformance
