/// @file
/// avsim_vsm::CucsConsole: the command interpreter of the console CUCS (avsim-cucs, and the demo
/// of avsim-vsm). Commands are text lines (the list is in docs/avsim-vsm.md and `help`); they
/// run one after the other, a command that waits (for an answer or a condition) holding the
/// queue until it is satisfied or its timeout passes. Non-blocking: feed lines with add_line(),
/// call poll(now) from the program's loop.
///
/// Each command prints one result line to the output stream: "OK <command> ..." or
/// "FAIL <command>: why". A command prefixed with '!' is expected to fail: it prints OK when
/// the plain command would fail (e.g. "!wait-mode fd 3" when a command must be refused).
///
///     vsm::UdpTransport udp{o};
///     avsim_vsm::CucsConsole console{options, udp, std::cout};
///     console.add_line("discover");
///     while (!console.done()) { console.poll(now_s()); sleep(10 ms); }
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "vsm/cucs_client.hpp"
#include "vsm/transport.hpp"

namespace avsim_vsm {

/// Console settings.
struct CucsConsoleOptions {
  vsm::CucsClientConfig client;      ///< CUCS ID, VSM address.
  double default_timeout_s{20.0};    ///< Timeout of a waiting command without one [s].
  bool stop_on_failure{false};       ///< After a FAIL, drop the remaining commands (scripts).
  double watch_interval_s{1.0};      ///< Period of `watch` lines [s].
};

/// The console (see file comment). Thread-compatible; one thread.
class CucsConsole {
 public:
  /// @param options settings.
  /// @param transport the CUCS's socket; must outlive the console.
  /// @param out where result lines go; must outlive the console.
  /// @throws vsm::Error from the client (bad CUCS ID).
  CucsConsole(const CucsConsoleOptions& options, vsm::Transport& transport, std::ostream& out);
  ~CucsConsole();
  CucsConsole(const CucsConsole&) = delete;
  CucsConsole& operator=(const CucsConsole&) = delete;

  /// Queue one command line (blank lines and lines starting with '#' are ignored).
  void add_line(const std::string& line);
  /// Receive, track, run queued commands, check waits.
  void poll(double now_s);
  /// @return true when no command is queued or running.
  [[nodiscard]] bool idle() const;
  /// @return true after `quit` (or a failure with stop_on_failure).
  [[nodiscard]] bool quit_requested() const;
  /// @return number of commands that failed.
  [[nodiscard]] int failures() const;
  /// Restart policy (docs/avsim-vsm.md, "avsim-cucs"): sends a Relinquish with no level to
  /// every vehicle that has granted this CUCS a level, so that the VSM ends the sessions and
  /// frees the CUCS ID's address binding; a rerun with the same CUCS ID is then heard at once.
  /// @param now_s Unix time [s].
  /// @return the number of vehicles released.
  int release_all(double now_s);
  /// @return the client (for status).
  [[nodiscard]] const vsm::CucsClient& client() const;
  /// @return one telemetry line for the selected vehicle ("no vehicle" when none).
  [[nodiscard]] std::string telemetry_line() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace avsim_vsm
