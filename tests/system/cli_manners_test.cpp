// --version and --log-level / SPDLOG_LEVEL of avsim-vsm, avsim-cucs, avsim-run, avsim-replay:
// the version line on stdout with status 0, a bad level refused with status 2 naming it, and
// debug logs on stderr (never stdout); "-" as standard output for data, the progress line only
// on a terminal (AVSIM_PROGRESS=1 stands for one), host names where an address is.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "child_process.hpp"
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

TEST_CASE("'-' is standard output for data; the progress line shows on a terminal only",
          "[system][apps]") {
  test_paths::ScratchDir dir{"avsim_cli_dash"};
  const fs::path out = dir.path / "out", err = dir.path / "err";
  for (const std::string name : {"avsim-run", "avsim-fdm", "avsim-vsm"}) {
    if (!fs::exists(app(name))) FAIL("build the " << name << " target first (ctest builds it first)");
  }
  const std::string data = (test_paths::source_dir() / "data").string();
  const std::string scenario = data + "/scenarios/default.json";
  // avsim-run --csv=-: the rows on stdout (header + 3 s at 1 Hz), the summary on stderr.
  REQUIRE(run("", app("avsim-run"), "'" + scenario + "' --end=3 --csv=-", out, err) == 0);
  const std::string csv = slurp(out);
  CHECK(csv.rfind("time_s,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);  // header + rows at 0, 1, 2, 3 s
  CHECK(slurp(err).find("avsim-run: default: 1 vehicle(s), 3 s flown") != std::string::npos);
  // No terminal: no progress line, even for a run of several seconds of wall time.
  REQUIRE(run("", app("avsim-fdm"), "--root='" + data + "' --script=scripts/light_aircraft_cruise.xml --end=2.6 --realtime",
              out, err) == 0);
  CHECK(slurp(err).find("% t=") == std::string::npos);
  // AVSIM_PROGRESS=1 stands for a terminal: the line shows after 2 s and is erased at the end.
  REQUIRE(run("AVSIM_PROGRESS=1", app("avsim-fdm"),
              "--root='" + data + "' --script=scripts/light_aircraft_cruise.xml --end=2.6 --realtime", out, err) == 0);
  const std::string progress = slurp(err);
  CHECK(progress.find("\ravsim-fdm: ") != std::string::npos);
  CHECK(progress.find("% t=2.") != std::string::npos);
  CHECK(progress.find("/2.6 s,") != std::string::npos);
  CHECK(progress.find("\r\033[K") != std::string::npos);
  // avsim-vsm --record=-: a pcap on stdout (its magic number first), the status on stderr.
  REQUIRE(run("", app("avsim-vsm"), "'" + scenario + "' --port=0 --end=0.5 --speed=5 --record=-", out, err) == 0);
  const std::string pcap = slurp(out);
  REQUIRE(pcap.size() >= 24);
  CHECK(static_cast<unsigned char>(pcap[0]) == 0xD4);
  CHECK(static_cast<unsigned char>(pcap[3]) == 0xA1);
  CHECK(slurp(err).find("avsim-vsm: stopped at t=") != std::string::npos);
  CHECK(slurp(err).find("recorded 0 datagrams (in=0 out=0) to -") != std::string::npos);
}

TEST_CASE("host names are accepted where an address is", "[system][apps]") {
  test_paths::ScratchDir dir{"avsim_cli_host"};
  const fs::path out = dir.path / "out", err = dir.path / "err";
  // Nothing listens: avsim-cucs resolves localhost and reaches its wall limit (status 1), where
  // an unresolvable name is a usage error (status 2) naming it.
  CHECK(run("", app("avsim-cucs"), "--vsm=localhost:9 --command=discover --timeout=0.3 --wall-limit=1", out, err) == 1);
  CHECK(slurp(err).find("not HOST:PORT") == std::string::npos);
  CHECK(run("", app("avsim-cucs"), "--vsm=no-such-host.invalid:4586 --command=discover", out, err) == 2);
  CHECK(slurp(err).find("cannot resolve host 'no-such-host.invalid'") != std::string::npos);
  CHECK(run("", app("avsim-vsm"), "--listen=localhost --port=0 --end=0.2 --speed=5 --quiet", out, err) == 0);
  CHECK(slurp(out).find("listening on 127.0.0.1:") != std::string::npos);
}

TEST_CASE("avsim-cucs rerun with the same CUCS ID right after the previous run gets control",
          "[system][apps]") {
  test_paths::ScratchDir dir{"avsim_cli_rerun"};
  const std::string scenario = (test_paths::source_dir() / "data" / "scenarios" / "default.json").string();
  system_test::Child vsm(app("avsim-vsm"), {scenario, "--port=0", "--listen=127.0.0.1", "--wall-limit=40", "--quiet"},
                         dir.path);
  std::string port;
  for (int i = 0; i < 3000 && !vsm.finished() && port.empty(); ++i) {
    std::smatch m;
    const std::string text = slurp(vsm.out);
    if (std::regex_search(text, m, std::regex("listening on 127\\.0\\.0\\.1:([0-9]+)"))) port = m[1].str();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(!port.empty());
  const std::string cucs_args = "--vsm=127.0.0.1:" + port +
                                " --cucs-id=0x0700FF55 --timeout=5 -c discover -c 'authorise 2 4' -c status";
  const fs::path out = dir.path / "cucs.out", err = dir.path / "cucs.err";
  // Each run ends by relinquishing; the next one (a new source port, same CUCS ID) is heard at
  // once and granted control, three times within the VSM's 5 s CUCS timeout.
  for (int i = 0; i < 3; ++i) {
    const int status = run("", app("avsim-cucs"), cucs_args, out, err);
    INFO("run " << i << ": " << slurp(out) << slurp(err));
    CHECK(status == 0);
    CHECK(slurp(out).find("control=yes") != std::string::npos);
  }
  // The guard stays: while a session lives, the same ID from another address (127.0.0.2, also
  // loopback) is dropped.
  fs::create_directories(dir.path / "holder");
  system_test::Child holder(app("avsim-cucs"), {"--vsm=127.0.0.1:" + port, "--cucs-id=0x0700FF56", "--timeout=5",
                                                "-c", "discover", "-c", "authorise 2 4", "-c", "watch 4"},
                            dir.path / "holder");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  CHECK(run("", app("avsim-cucs"),
            "--vsm=127.0.0.1:" + port + " --listen=127.0.0.2 --cucs-id=0x0700FF56 --timeout=1.5 -c discover", out,
            err) == 1);
  holder.wait(20);
  CHECK(holder.status == 0);
}

TEST_CASE("avsim-cucs killed with SIGKILL: rerun from the same host gets control at once (restart "
          "policy); another address is still refused", "[system][apps]") {
  test_paths::ScratchDir dir{"avsim_cli_sigkill"};
  const std::string scenario = (test_paths::source_dir() / "data" / "scenarios" / "default.json").string();
  system_test::Child vsm(app("avsim-vsm"), {scenario, "--port=0", "--listen=127.0.0.1", "--wall-limit=60", "--quiet"},
                         dir.path);
  std::string port;
  for (int i = 0; i < 3000 && !vsm.finished() && port.empty(); ++i) {
    std::smatch m;
    const std::string text = slurp(vsm.out);
    if (std::regex_search(text, m, std::regex("listening on 127\\.0\\.0\\.1:([0-9]+)"))) port = m[1].str();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(!port.empty());
  const std::string vsm_at = "--vsm=127.0.0.1:" + port;
  // A CUCS takes control and holds it (watching) until it is killed: no release is sent.
  fs::create_directories(dir.path / "killed");
  system_test::Child killed(app("avsim-cucs"), {vsm_at, "--cucs-id=0x0700FF60", "--timeout=5", "-c", "discover", "-c",
                                                "authorise 2 4", "-c", "status", "-c", "watch 30"},
                            dir.path / "killed");
  bool in_control = false;
  for (int i = 0; i < 1000 && !killed.finished() && !in_control; ++i) {
    in_control = slurp(killed.out).find("control=yes") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  INFO("killed CUCS: " << slurp(killed.out) << slurp(dir.path / "killed" / "vsm.err"));
  REQUIRE(in_control);
  REQUIRE(::kill(killed.pid, SIGKILL) == 0);
  killed.wait(10);
  CHECK(killed.status == 128 + SIGKILL);
  // At once, the same CUCS ID from the same host (a new port): control within its 3 s timeout,
  // well before the VSM's 5 s session timeout would have freed the ID.
  const fs::path out = dir.path / "cucs.out", err = dir.path / "cucs.err";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = run("", app("avsim-cucs"),
                         vsm_at + " --cucs-id=0x0700FF60 --timeout=3 -c discover -c 'authorise 2 4' -c status", out, err);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO("rerun: " << slurp(out) << slurp(err));
  CHECK(status == 0);
  CHECK(slurp(out).find("control=yes") != std::string::npos);
  CHECK(took_s < 4.0);
  // Killed again while holding control, then the same ID from another address (127.0.0.2): not a
  // restart, refused while the dead session lives.
  fs::create_directories(dir.path / "killed2");
  system_test::Child killed2(app("avsim-cucs"), {vsm_at, "--cucs-id=0x0700FF60", "--timeout=5", "-c", "discover", "-c",
                                                 "authorise 2 4", "-c", "status", "-c", "watch 30"},
                             dir.path / "killed2");
  in_control = false;
  for (int i = 0; i < 1000 && !killed2.finished() && !in_control; ++i) {
    in_control = slurp(killed2.out).find("control=yes") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(in_control);
  REQUIRE(::kill(killed2.pid, SIGKILL) == 0);
  killed2.wait(10);
  CHECK(run("", app("avsim-cucs"), vsm_at + " --listen=127.0.0.2 --cucs-id=0x0700FF60 --timeout=1.5 -c discover", out,
            err) == 1);
}
