// avsim-cucs: a console CUCS and test panel for a STANAG 4586 VSM (avsim-vsm or any Ed 2.5 VSM).
// Commands come from --script=FILE (one per line) and/or --command, then stdin when interactive.
// Each prints "OK ..." or "FAIL ...". Exit status: 0 all commands passed, 1 a command failed or
// a limit was reached, 2 bad arguments. Manual: docs/avsim-vsm.md.
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "app_cli.hpp"
#include "avsim_vsm/codec_options.hpp"
#include "cucs_console.hpp"
#include "line_input.hpp"
#include "vsm/error.hpp"
#include "vsm/udp_transport.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string vsm_address{"127.0.0.1:4586"};
  std::string cucs_id_text{"0x0700FF01"};
  std::string listen{"127.0.0.1"};
  int port{0};
  std::string script;
  std::vector<std::string> commands;
  double timeout_s{20.0};
  double wall_limit_s{0.0};
  double session_timeout_s{5.0};
  bool no_frame_check{false};
  bool keep_going{false};
  bool interactive{false};
  std::string codec_json;

  CLI::App app{"avsim-cucs: console CUCS and test panel for a STANAG 4586 Ed 2.5 VSM"};
  app.add_option("--vsm", vsm_address, "VSM address HOST:PORT, a.b.c.d or a host name (default 127.0.0.1:4586)");
  app.add_option("--cucs-id", cucs_id_text, "this CUCS's ID (default 0x0700FF01)");
  app.add_option("--listen", listen, "local IPv4 address (default 127.0.0.1)");
  app.add_option("--port", port, "local UDP port (default 0: any)");
  app.add_option("--script", script, "file of commands, one per line ('#' comments)");
  app.add_option("-c,--command", commands, "a command (repeatable; after the script)");
  app.add_option("--timeout", timeout_s, "default timeout of waiting commands [s]");
  app.add_option("--wall-limit", wall_limit_s, "give up after this many seconds (0: none)");
  app.add_flag("--keep-going", keep_going, "go on after a failed script command");
  app.add_flag("--no-frame-check", no_frame_check,
               "the VSM does not number its frames per CUCS as libvsm does: accept mission "
               "transfers as they come (reported NOT verified). Not needed for another Ed 2.5 "
               "VSM: detected from its first frames");
  app.add_option("--session-timeout", session_timeout_s,
                 "the VSM's session timeout [s] (default 5): silence after which the link shows "
                 "as lost and control as ended");
  app.add_option("--codec", codec_json,
                 "codec options ([U] wire values) as a JSON object, e.g. "
                 "'{\"loi_bits\": \"LevelMinusTwo\"}' (docs/avsim-vsm.md)");
  app.add_flag("-i,--interactive", interactive,
               "read commands from stdin after the script (default when no script/command)");
  std::string log_level;  // --version, --log-level: apps/common/app_cli.hpp
  app.set_version_flag("--version", avsim_apps::version_line("avsim-cucs"));
  app.add_option("--log-level", log_level,
                 "trace, debug, info, warn, error, off (default: SPDLOG_LEVEL, else warn); logs go to stderr");
  try {
    app.parse(argc, argv);
    avsim_apps::setup_logging(log_level);
  } catch (const std::invalid_argument& e) {
    std::cerr << "avsim-cucs: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "avsim-cucs: " << e.what() << " (see --help)\n";
    return 2;
  }

  avsim_vsm::CucsConsoleOptions options;
  if (!codec_json.empty()) {
    try {
      options.client.codec = avsim_vsm::parse_codec_options(codec_json, "--codec");
    } catch (const std::exception& e) {
      std::cerr << "avsim-cucs: " << e.what() << "\n";
      return 2;
    }
  }
  try {
    if (vsm_address.find(':') == std::string::npos) throw vsm::Error("no port");
    options.client.vsm = vsm::Endpoint::resolve(vsm_address);
    if (options.client.vsm.port == 0) throw vsm::Error("port 0");
  } catch (const vsm::Error& e) {
    std::cerr << "avsim-cucs: --vsm '" << vsm_address << "' is not HOST:PORT (a.b.c.d or a host name, port 1..65535): "
              << e.what() << "\n";
    return 2;
  }
  try {
    std::size_t used = 0;
    const unsigned long id = std::stoul(cucs_id_text, &used, 0);
    if (used != cucs_id_text.size() || id == 0 || id >= 0xFFFFFFFFul) throw std::out_of_range("id");
    options.client.cucs_id = static_cast<std::uint32_t>(id);
  } catch (const std::exception&) {
    std::cerr << "avsim-cucs: --cucs-id '" << cucs_id_text << "' is not an ID in 1..0xFFFFFFFE\n";
    return 2;
  }
  if (port < 0 || port > 65535) {
    std::cerr << "avsim-cucs: --port " << port << " is not 0..65535\n";
    return 2;
  }
  if (!std::isfinite(session_timeout_s) || session_timeout_s < 0.1 || session_timeout_s > 3600.0) {
    std::cerr << "avsim-cucs: --session-timeout must be 0.1..3600 s\n";
    return 2;
  }
  options.client.session_timeout_s = session_timeout_s;
  // Default: detected per vehicle (CucsClientConfig::detect_frame_numbering), so another Ed 2.5
  // VSM works without flags; --no-frame-check forces "not numbered" from the first frame.
  if (no_frame_check) {
    options.client.vsm_numbers_frames = false;
    options.client.detect_frame_numbering = false;
    options.client.verify_upload = false;
  }
  if (!(timeout_s > 0.0) || wall_limit_s < 0.0) {
    std::cerr << "avsim-cucs: --timeout must be > 0 and --wall-limit >= 0\n";
    return 2;
  }
  std::vector<std::string> lines;
  if (!script.empty()) {
    std::ifstream in(script);
    if (!in) {
      std::cerr << "avsim-cucs: --script '" << script << "' cannot be read\n";
      return 2;
    }
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  lines.insert(lines.end(), commands.begin(), commands.end());
  if (lines.empty()) interactive = true;
  options.default_timeout_s = timeout_s;
  options.stop_on_failure = !interactive && !keep_going;

  try {
    vsm::UdpOptions uo;
    uo.bind_address = listen;
    uo.port = static_cast<std::uint16_t>(port);
    vsm::UdpTransport udp{uo};
    avsim_vsm::CucsConsole console{options, udp, std::cout};
    for (const auto& l : lines) console.add_line(l);

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    if (interactive) std::cout << "avsim-cucs: commands on stdin (help, quit)\n" << std::flush;
    const double start = unix_now_s();
    avsim_cucs::LineInput input{interactive};  // line editing and history on a terminal
    bool limit_hit = false;
    while (!g_stop && !console.quit_requested()) {
      const double now = unix_now_s();
      console.poll(now);
      if (console.idle() && !input.open()) break;
      if (wall_limit_s > 0.0 && now - start >= wall_limit_s) {
        limit_hit = true;
        std::cout << "FAIL wall limit of " << wall_limit_s << " s reached\n";
        break;
      }
      pollfd fds[2] = {{udp.native_handle(), POLLIN, 0}, {input.fd(), POLLIN, 0}};
      if (::poll(fds, 2, 10) > 0 && input.open() && (fds[1].revents & (POLLIN | POLLHUP))) {
        input.read([&](const std::string& line) { console.add_line(line); });
      }
    }
    // Restart policy: release every vehicle this CUCS holds a level of, so that a rerun with the
    // same CUCS ID (from a new port) is heard at once rather than dropped as a spoofed source.
    (void)console.release_all(unix_now_s());
    return (console.failures() > 0 || limit_hit) ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "avsim-cucs: " << e.what() << "\n";
    return 1;
  }
}
