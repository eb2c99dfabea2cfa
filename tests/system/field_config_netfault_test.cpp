// Field configuration through a lossy link, end to end: avsim-vsm and avsim-cucs as separate
// processes, the userspace impairment proxy (udp_impairment_proxy.hpp) between them with 10 %
// loss, jitter, reorder and 5 % duplicates each way. avsim-cucs's `fields` command must either
// report the whole answer (the same counts as a CUCS on a clean link gets) or FAIL with its
// reason: never an OK with answers missing or doubled. The clean-link reference comes from a
// second avsim-cucs talking to the same avsim-vsm directly, first.
//
// The suite runs 6 `fields` rounds; AVSIM_FAULT_CYCLES=N runs N.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "test_paths.hpp"
#include "udp_impairment_proxy.hpp"

namespace fs = std::filesystem;

namespace {

fs::path app(const std::string& name) { return test_paths::binary_dir() / "apps" / name / name; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

const char* const kScenario = R"({
  "name": "field-config-netfault",
  "seed": 3,
  "step_s": 0.02,
  "vehicles": [ {
    "id": "uav-f",
    "aircraft": "tactical_uav",
    "config": "vehicles/tactical_uav.json",
    "initial": { "latitude_deg": 47.0, "longitude_deg": 8.0, "altitude_m": 1000,
                 "airspeed_m_s": 41.7, "heading_deg": 0 },
    "link_loss": "continue"
  } ],
  "vsm": { "cucs_timeout_s": 30 }
})";

avsim_test::Impairment lossy() {
  avsim_test::Impairment i;
  i.loss = 0.10;
  i.delay_s = 0.020;
  i.jitter_s = 0.010;
  i.reorder = 0.05;
  i.reorder_delay_s = 0.030;
  i.duplicate = 0.05;
  return i;
}

// The lines of `text` that report the `fields` command ("OK fields ..." / "FAIL fields ...").
std::vector<std::string> field_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("OK fields ", 0) == 0 || l.rfind("FAIL fields ", 0) == 0) lines.push_back(l);
  }
  return lines;
}

}  // namespace

TEST_CASE("field configuration through 10 % loss, jitter, reorder and duplicates: whole or failed loudly",
          "[system][netfault][apps]") {
  if (!fs::exists(app("avsim-vsm")) || !fs::exists(app("avsim-cucs"))) {
    FAIL("build the avsim-vsm and avsim-cucs targets first (ctest builds them first)");
  }
  int rounds = 6;
  if (const char* e = std::getenv("AVSIM_FAULT_CYCLES")) rounds = std::max(1, std::atoi(e));
  const fs::path dir = fs::temp_directory_path() / ("avsim_fields_netfault_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* sub : {"vsm", "direct", "lossy"}) fs::create_directories(dir / sub);
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      if (!std::getenv("AVSIM_KEEP_TEST_DIR")) fs::remove_all(d);
    }
  } cleanup{dir};
  write_text(dir / "scenario.json", kScenario);

  system_test::Child vsm(app("avsim-vsm"),
                         {(dir / "scenario.json").string(),
                          "--data=" + (test_paths::source_dir() / "data").string(),
                          "--listen=127.0.0.1", "--port=0", "--wall-limit=" + std::to_string(60 + 12 * rounds)},
                         dir / "vsm");
  std::string port;
  const std::regex listening("listening on 127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 3000 && port.empty() && !vsm.finished(); ++i) {
    std::smatch m;
    const std::string text = slurp(dir / "vsm" / "vsm.out");
    if (std::regex_search(text, m, listening)) port = m[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  INFO("avsim-vsm stderr: " << slurp(dir / "vsm" / "vsm.err"));
  REQUIRE(!port.empty());

  // The reference: the answers on a clean link (two identical rounds, see avsim-cucs `fields`).
  write_text(dir / "direct.txt", "discover\nauthorise 2 4\nexpect-control yes\nfields 4\nrelinquish 4\n");
  {
    system_test::Child direct(app("avsim-cucs"),
                              {"--vsm=127.0.0.1:" + port, "--cucs-id=0x0700FF02",
                               "--script=" + (dir / "direct.txt").string(), "--wall-limit=40"},
                              dir / "direct");
    direct.wait(50);
    INFO("clean-link CUCS:\n" << slurp(dir / "direct" / "vsm.out") << slurp(dir / "direct" / "vsm.err"));
    REQUIRE(direct.status == 0);
  }
  const auto ref_lines = field_lines(slurp(dir / "direct" / "vsm.out"));
  REQUIRE(ref_lines.size() == 1);
  std::smatch ref;
  const std::regex counts("^OK fields 4( [0-9.]+)?: (responses=[0-9]+ fields=[0-9]+) requests=[0-9]+ \\(confirmed\\)$");
  REQUIRE(std::regex_search(ref_lines[0], ref, counts));
  const std::string truth = ref[2];
  INFO("clean-link answer: " << truth);
  CHECK(truth != "responses=0 fields=0");

  // The lossy CUCS: goes on after a failed command, asks for control until granted.
  avsim_test::UdpImpairmentProxy proxy(vsm::Endpoint::parse("127.0.0.1:" + port), lossy(), lossy(), 1200);
  const vsm::Endpoint via = proxy.client_endpoint();
  std::string script = "discover 3\ndiscover 3\ndiscover 3\nacquire 2 4 30\n";
  for (int i = 0; i < rounds; ++i) script += "fields 4 30\n";
  script += "relinquish 4\n";
  write_text(dir / "lossy.txt", script);
  const std::string via_text = "127.0.0.1:" + std::to_string(via.port);
  system_test::Child lossy_cucs(app("avsim-cucs"),
                                {"--vsm=" + via_text, "--cucs-id=0x0700FF01", "--keep-going",
                                 "--script=" + (dir / "lossy.txt").string(),
                                 "--wall-limit=" + std::to_string(40 + 35 * rounds)},
                                dir / "lossy");
  lossy_cucs.wait(50 + 35 * rounds);
  const std::string out = slurp(dir / "lossy" / "vsm.out");
  const auto up = proxy.to_server_stats();
  const auto down = proxy.to_client_stats();
  INFO("lossy CUCS:\n" << out << slurp(dir / "lossy" / "vsm.err"));
  INFO("proxy up: lost " << up.lost << " dup " << up.duplicated << " of " << up.received
                         << "; down: lost " << down.lost << " dup " << down.duplicated
                         << " reordered " << down.reordered << " of " << down.received);
  REQUIRE(out.find("OK acquire 2 4 30: control=yes") != std::string::npos);
  const auto lines = field_lines(out);
  REQUIRE(lines.size() == static_cast<std::size_t>(rounds));  // every round reported
  int ok = 0, failed = 0, wrong = 0;
  for (const auto& l : lines) {
    std::smatch m;
    if (l.rfind("OK ", 0) == 0) {
      ++ok;
      if (!std::regex_search(l, m, counts) || m[2] != truth) {
        ++wrong;
        WARN("WRONG success (clean link: " << truth << "): " << l);
      }
    } else {
      ++failed;
      // Loud: the reason, with what was received ("... not whole after N requests: ...").
      CHECK(l.find(": ") != std::string::npos);
      CHECK((l.find("not whole") != std::string::npos || l.find("timeout") != std::string::npos));
    }
  }
  WARN(rounds << " rounds through the lossy link: " << ok << " whole, " << failed << " failed loudly");
  CHECK(wrong == 0);
  CHECK(ok + failed == rounds);
  CHECK(down.lost > 0);
  CHECK(up.lost + down.lost > 0);
  ::kill(vsm.pid, SIGTERM);
  vsm.wait(20);
  CHECK(vsm.status == 0);
}
