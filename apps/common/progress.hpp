/// @file
/// The progress line of the long-running applications (avsim-run, avsim-fdm): on a terminal
/// only (standard error is a tty), once a run has lasted more than `after_wall_s` of wall time,
/// one line rewritten in place at most four times a second:
///   "avsim-run: 41% t=492.0/1200.0 s, 3.1 s wall, x158 real time"
/// and erased when the run ends. Silent when standard error is not a terminal (pipes, files,
/// tests), or when the environment variable AVSIM_PROGRESS is 0; AVSIM_PROGRESS=1 forces it.
///
/// Example:
///   avsim_apps::Progress progress{"avsim-run", end_s};
///   while (world.time_s() < end_s) { world.step(); progress.update(world.time_s()); }
///   progress.finish();
#pragma once

#include <chrono>
#include <streambuf>
#include <string>

namespace avsim_apps {

/// A progress line on standard error. Not copyable.
class Progress {
 public:
  /// @param program the prefix ("avsim-run").
  /// @param total_s the simulated time the run ends at [s] (> 0 for a percentage).
  /// @param after_wall_s wall time [s] before the line first shows.
  Progress(std::string program, double total_s, double after_wall_s = 2.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Shows the line if it is due; cheap otherwise (a clock read every 256 calls).
  /// @param sim_s simulated time reached [s].
  void update(double sim_s) {
    if (enabled_ && (++calls_ & 0xFF) == 0) show(sim_s);
  }
  /// Erases the line (if shown). Called by the destructor too.
  void finish();
  /// @return true when the line may show (a terminal, or AVSIM_PROGRESS=1).
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  void show(double sim_s);
  std::string program_;
  double total_s_;
  double after_wall_s_;
  bool enabled_{false};
  bool shown_{false};
  unsigned calls_{0};
  std::chrono::steady_clock::time_point start_;
  double next_wall_s_{0.0};
};

/// While alive and `active`, std::cout writes to standard error, so that standard output carries
/// only the data an option named "-" writes to it (through C stdio's stdout, as vsm::PcapWriter
/// does). Status lines then appear on standard error.
class StatusToStderr {
 public:
  explicit StatusToStderr(bool active);
  ~StatusToStderr();
  StatusToStderr(const StatusToStderr&) = delete;
  StatusToStderr& operator=(const StatusToStderr&) = delete;

 private:
  std::streambuf* saved_{nullptr};
};

}  // namespace avsim_apps
