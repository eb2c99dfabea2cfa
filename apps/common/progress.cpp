// The applications' progress line and status redirection (progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace avsim_apps {

Progress::Progress(std::string program, double total_s, double after_wall_s)
    : program_(std::move(program)), total_s_(total_s), after_wall_s_(after_wall_s),
      start_(std::chrono::steady_clock::now()) {
  const char* env = std::getenv("AVSIM_PROGRESS");
  if (env && std::strcmp(env, "0") == 0) {
    enabled_ = false;
  } else if (env && std::strcmp(env, "1") == 0) {
    enabled_ = true;
  } else {
    enabled_ = ::isatty(STDERR_FILENO) == 1;
  }
  next_wall_s_ = after_wall_s_;
}

Progress::~Progress() { finish(); }

void Progress::show(double sim_s) {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (wall_s < next_wall_s_) return;
  next_wall_s_ = wall_s + 0.25;
  char line[160];
  if (total_s_ > 0.0) {
    const double pct = std::min(100.0, 100.0 * sim_s / total_s_);
    std::snprintf(line, sizeof line, "\r%s: %3.0f%% t=%.1f/%.1f s, %.1f s wall, x%.0f real time\033[K", program_.c_str(),
                  pct, sim_s, total_s_, wall_s, wall_s > 0.0 ? sim_s / wall_s : 0.0);
  } else {
    std::snprintf(line, sizeof line, "\r%s: t=%.1f s, %.1f s wall\033[K", program_.c_str(), sim_s, wall_s);
  }
  std::fputs(line, stderr);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::finish() {
  if (!shown_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  shown_ = false;
}

StatusToStderr::StatusToStderr(bool active) {
  if (active) {
    std::cout.flush();
    saved_ = std::cout.rdbuf(std::cerr.rdbuf());
  }
}

StatusToStderr::~StatusToStderr() {
  if (saved_) {
    std::cout.flush();
    std::cout.rdbuf(saved_);
  }
}

}  // namespace avsim_apps
