// --version and --log-level / SPDLOG_LEVEL of avsim-vsm, avsim-cucs, avsim-run, avsim-replay:
// the version line on stdout with status 0, a bad level refused with status 2 naming it, and
// debug logs on stderr (never stdout).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "test_paths.hpp"
#include "vsm/version.hpp"

namespace fs = std::filesystem;

namespace {

fs::path app(const std::string& name) { return test_paths::binary_dir() / "apps" / name / name; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `env` `exe` `args` with stdout and stderr in files. @return the exit status.
int run(const std::string& env, const fs::path& exe, const std::string& args, const fs::path& out,
        const fs::path& err) {
  const std::string cmd = env + " '" + exe.string() + "' " + args + " > '" + out.string() + "' 2> '" +
                          err.string() + "' < /dev/null";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

TEST_CASE("the apps print their version and take --log-level / SPDLOG_LEVEL", "[system][apps]") {
  test_paths::ScratchDir dir{"avsim_cli"};
  const fs::path out = dir.path / "out", err = dir.path / "err";
  for (const std::string name : {"avsim-vsm", "avsim-cucs", "avsim-run", "avsim-replay"}) {
    INFO(name);
    if (!fs::exists(app(name))) FAIL("build the " << name << " target first (ctest builds it first)");
    CHECK(run("", app(name), "--version", out, err) == 0);
    CHECK(slurp(out) == name + " " + VSM_VERSION_STRING + "\n");
    const std::string args = name == "avsim-run" || name == "avsim-replay" ? "x.json --log-level=loud"
                                                                            : "--log-level=loud";
    CHECK(run("", app(name), args, out, err) == 2);
    CHECK(slurp(err).find("--log-level=loud: not a log level") != std::string::npos);
    const std::string env_args = name == "avsim-run" || name == "avsim-replay" ? "x.json" : "--wall-limit=1";
    CHECK(run("SPDLOG_LEVEL=chatty", app(name), env_args, out, err) == 2);
    CHECK(slurp(err).find("SPDLOG_LEVEL=chatty: not a log level") != std::string::npos);
  }
  // Debug logs of libavsim (the trim report of each vehicle) go to stderr, not stdout.
  const std::string scenario = (test_paths::source_dir() / "data" / "scenarios" / "default.json").string();
  const fs::path csv = dir.path / "run.csv";
  REQUIRE(run("", app("avsim-run"), "'" + scenario + "' --end=1 --log-level=debug --csv='" + csv.string() + "'",
              out, err) == 0);
  CHECK(slurp(err).find("trim") != std::string::npos);
  CHECK(slurp(out).find("trim") == std::string::npos);
  REQUIRE(run("SPDLOG_LEVEL=error", app("avsim-run"), "'" + scenario + "' --end=1", out, err) == 0);
  CHECK(slurp(err).find("trim") == std::string::npos);
}
