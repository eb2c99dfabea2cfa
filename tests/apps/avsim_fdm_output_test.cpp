// avsim-fdm honours JSBSim's output directives: --logdirectivefile (resolved against --root as
// JSBSim does), <output> in a run script, and a bad directive is exit status 1 naming file and
// line.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A root of links to data/ (aircraft, engine, systems) with its own scripts/ folder.
struct LinkedRoot {
  test_paths::ScratchDir dir{"avsim_fdm_output"};
  LinkedRoot() {
    const fs::path data = test_paths::source_dir() / "data";
    for (const char* sub : {"aircraft", "engine", "systems"}) {
      if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, dir.path / sub);
    }
  }
  Result run(const std::string& arguments) const {
    const fs::path err = dir.path / "stderr.txt";
    // (built with +=: GCC 12 warns falsely for "'" + std::string&&)
    std::string cmd = "'";
    cmd += (test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm").string();
    cmd += "' --root='";
    cmd += dir.path.string();
    cmd += "' ";
    cmd += arguments;
    cmd += " >/dev/null 2>'";
    cmd += err.string();
    cmd += "'";
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(err)};
  }
};

const char* const kScript = R"(<?xml version="1.0"?>
<runscript name="out">
  <use aircraft="tactical_uav" initialize="cruise"/>
  <output name="from_script.tab" type="TABULAR" rate="5">
    <property caption="Alt"> position/h-sl-ft </property>
  </output>
  <run start="0" end="1" dt="0.01"/>
</runscript>
)";

}  // namespace

TEST_CASE("avsim-fdm writes the outputs of --logdirectivefile and of the script's <output>, under --root",
          "[apps][avsim-fdm][output]") {
  LinkedRoot root;
  root.dir.write("scripts/out.xml", kScript);
  root.dir.write("logs/dir.xml",
                 "<?xml version=\"1.0\"?>\n<output name=\"/results/log.csv\" type=\"CSV\" rate=\"10\">\n"
                 "  <rates> ON </rates>\n  <property> velocities/vc-kts </property>\n</output>\n");
  fs::create_directories(root.dir.path / "results");
  const Result r = root.run("--script='" + (root.dir.path / "scripts/out.xml").string() + "' --logdirectivefile=logs/dir.xml");
  INFO(r.err);
  REQUIRE(r.status == 0);
  // the script's output, then the directive file's (an absolute name lands under the root, as in JSBSim)
  const auto tab = lines_of(root.dir.path / "from_script.tab");
  REQUIRE(tab.size() == 1 + 6);  // t = 0, 0.2 ... 1.0 s at dt 0.01 (every 20 frames)
  CHECK(tab[0] == "Time\tAlt");
  const auto csv = lines_of(root.dir.path / "results/log.csv");
  REQUIRE(csv.size() == 1 + 11);
  CHECK(csv[0] == "Time,P (deg/s),Q (deg/s),R (deg/s),P dot (deg/s^2),Q dot (deg/s^2),R dot (deg/s^2),"
                  "P_{inertial} (deg/s),Q_{inertial} (deg/s),R_{inertial} (deg/s),/fdm/jsbsim/velocities/vc-kts");
  CHECK(csv.back().rfind("1,", 0) == 0);
}

TEST_CASE("avsim-fdm: a bad directive is exit status 1 naming file and line; a missing file is status 2",
          "[apps][avsim-fdm][output]") {
  LinkedRoot root;
  root.dir.write("scripts/out.xml", kScript);
  const fs::path bad = root.dir.write("bad.xml", "<?xml version=\"1.0\"?>\n<output name=\"x.csv\" type=\"CSV\" rate=\"often\"/>\n");
  const std::string script = " --script='" + (root.dir.path / "scripts/out.xml").string() + "'";
  const Result r = root.run(script + " --logdirectivefile=bad.xml");
  CHECK(r.status == 1);
  CHECK(r.err == "avsim-fdm: " + bad.string() + ":2: <output> rate=\"often\" is not a number (records per second, Hz)\n");
  const Result m = root.run(script + " --logdirectivefile=none.xml");
  CHECK(m.status == 2);
  CHECK(m.err.find("--logdirectivefile=none.xml: no such file") != std::string::npos);
}
