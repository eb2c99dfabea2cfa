// A child process of the system tests (avsim-vsm under test): standard output to dir/vsm.out,
// standard error to dir/vsm.err, standard input from /dev/null; killed at the end if running.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace system_test {

struct Child {
  pid_t pid{-1};
  std::filesystem::path out;
  int status{-1};
  Child(const std::filesystem::path& exe, const std::vector<std::string>& args, const std::filesystem::path& dir)
      : out(dir / "vsm.out") {
    std::fflush(nullptr);
    pid = ::fork();
    if (pid == 0) {
      if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen((dir / "vsm.err").c_str(), "w", stderr) ||
          !std::freopen("/dev/null", "r", stdin)) {
        ::_exit(127);
      }
      std::vector<std::string> copy = args;
      std::string e = exe.string();
      std::vector<char*> argv{e.data()};
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(e.c_str(), argv.data());
      ::_exit(127);
    }
  }
  bool finished() {
    int st = 0;
    if (status >= 0) return true;
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return true;
    }
    return false;
  }
  void wait(double limit_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (!finished()) {
      if (std::chrono::steady_clock::now() > end) ::kill(pid, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~Child() {
    if (!finished()) {
      ::kill(pid, SIGKILL);
      wait(10);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
};

}  // namespace system_test
