// fdm_speed: the speed figures of libfdm, printed (this is a benchmark, not a test).
//
//   (a) one aircraft, whole process: the same aircraft file and run script flown by avsim-fdm and
//       by the reference JSBSim binary, without output; median of interleaved runs; the ratio.
//   (b) many aircraft: N instances stepped in lock-step (one step each, round robin) against one
//       instance alone; steps per second of both and the ratio.
//   (c) memory per Model instance (heap, from mallinfo2, and resident set, from /proc/self/statm,
//       around creating M instances) and the load time of every aircraft under <root>/aircraft.
//
// Usage: fdm_speed [--only=a|b|c] [--root=DIR] [--script=FILE] [--jsbsim=PATH] ...  (--help)
#include <fcntl.h>
#include <sched.h>
#include <malloc.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"

extern char** environ;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct ProcessTime {
  double wall_s = 0.0;
  double cpu_s = 0.0;  // user + system time of the child
  int status = -1;
};

// Runs `argv` with stdout and stderr to /dev/null and times it.
ProcessTime time_process(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return {};
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  ProcessTime t;
  t.wall_s = seconds_since(t0);
  t.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  t.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return t;
}

std::string join(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

struct Options {
  std::string only;
  std::string root = std::string(FDM_SPEED_SOURCE_DIR) + "/data";
  std::string aircraft = "tactical_uav";
  std::string init = "cruise";
  std::string script = std::string(FDM_SPEED_SOURCE_DIR) + "/data/scripts/tactical_uav_hands_off_10min.xml";
  std::string avsim_fdm = FDM_SPEED_AVSIM_FDM;
  std::string jsbsim;
  int runs = 11;
  bool no_pin = false;  // (a): let the scheduler place each run instead of pinning both to one CPU
  int instances = 100;
  long steps = 200000;
  int repeats = 5;
  int memory_instances = 1000;
};

std::string find_jsbsim(const Options& o) {
  if (!o.jsbsim.empty()) return o.jsbsim;
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM")) return env;
  const fs::path in_build = fs::path(FDM_SPEED_SOURCE_DIR) / "build" / "reference" / "usr" / "games" / "JSBSim";
  std::error_code ec;
  if (fs::is_regular_file(in_build, ec)) return in_build.string();
  return {};
}

// ---- (a) whole process against the reference JSBSim ----------------------------------------
int bench_process(const Options& o) {
  std::printf("[a] one aircraft, whole process: %s\n", o.script.c_str());
  const std::string jsbsim = find_jsbsim(o);
  if (o.avsim_fdm.empty() || access(o.avsim_fdm.c_str(), X_OK) != 0) {
    std::printf("    skipped: avsim-fdm not found (give --avsim-fdm=PATH)\n");
    return 1;
  }
  if (jsbsim.empty() || access(jsbsim.c_str(), X_OK) != 0) {
    std::printf("    skipped: no reference JSBSim (give --jsbsim=PATH or set AVSIM_REFERENCE_JSBSIM; "
                "scripts/install-deps unpacks it into build/reference)\n");
    return 0;
  }
  const std::string root = fs::absolute(o.root).string();
  const std::string script = fs::absolute(o.script).string();
  const std::vector<std::string> ours = {o.avsim_fdm, "--root=" + root, "--script=" + script};
  const std::vector<std::string> theirs = {jsbsim, "--root=" + root, "--script=" + script};
  // One warm-up run each (file cache), checked for success.
  for (const auto* args : {&ours, &theirs}) {
    const ProcessTime t = time_process(*args);
    if (t.status != 0) {
      std::printf("    FAILED: '%s' exited with status %d\n", join(*args).c_str(), t.status);
      return 1;
    }
  }
  // Both programs run on the same CPU (the children inherit this process's affinity): on a
  // shared machine the two CPUs can differ in speed by a third for seconds at a time, and an
  // interleaved pair on one CPU then sees the same conditions.
  if (!o.no_pin) {
    const int cpu = sched_getcpu();
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (cpu >= 0 && sched_setaffinity(0, sizeof(set), &set) == 0) {
      std::printf("    both programs pinned to CPU %d (--no-pin: let the scheduler place them)\n", cpu);
    } else {
      std::printf("    not pinned (sched_setaffinity failed): runs go where the scheduler puts them\n");
    }
  }
  std::vector<double> wall_ours, wall_theirs, cpu_ours, cpu_theirs;
  for (int i = 0; i < o.runs; ++i) {
    // Interleaved, alternating which goes first.
    for (int k = 0; k < 2; ++k) {
      const bool ours_now = (k == 0) == (i % 2 == 0);
      const ProcessTime t = time_process(ours_now ? ours : theirs);
      if (t.status != 0) {
        std::printf("    FAILED: run %d of %s exited with status %d\n", i, ours_now ? "avsim-fdm" : "JSBSim", t.status);
        return 1;
      }
      (ours_now ? wall_ours : wall_theirs).push_back(t.wall_s);
      (ours_now ? cpu_ours : cpu_theirs).push_back(t.cpu_s);
    }
  }
  const double a = median(wall_ours), j = median(wall_theirs);
  const double ca = median(cpu_ours), cj = median(cpu_theirs);
  std::printf("    avsim-fdm   wall median %8.4f s (min %.4f, max %.4f), CPU median %.4f s\n", a,
              *std::min_element(wall_ours.begin(), wall_ours.end()),
              *std::max_element(wall_ours.begin(), wall_ours.end()), ca);
  std::printf("    JSBSim      wall median %8.4f s (min %.4f, max %.4f), CPU median %.4f s   %s\n", j,
              *std::min_element(wall_theirs.begin(), wall_theirs.end()),
              *std::max_element(wall_theirs.begin(), wall_theirs.end()), cj, jsbsim.c_str());
  std::printf("    ratio JSBSim / avsim-fdm = %.1f wall, %.1f CPU  over %d interleaved runs (goal: at least 10)\n",
              a > 0.0 ? j / a : 0.0, ca > 0.0 ? cj / ca : 0.0, o.runs);
  return 0;
}

// ---- (b) lock-step ---------------------------------------------------------------------------
fdm::Model make_prototype(const Options& o, const std::shared_ptr<const fdm::AircraftDefinition>& def) {
  fdm::Model m(def);
  const fs::path ic = def->aircraft_dir() / (o.init + ".xml");
  m.set_initial_conditions(fdm::load_initial_conditions(ic));
  try {
    m.trim(fdm::TrimMode::Longitudinal);
  } catch (const fdm::TrimError& e) {
    std::printf("    note: trim failed (%s); stepping untrimmed\n", e.what());
  }
  return m;
}

int bench_lockstep(const Options& o) {
  std::printf("[b] lock-step: %d instances of %s, one step each in turn, against one instance\n", o.instances,
              o.aircraft.c_str());
  const auto def = fdm::AircraftDefinition::load(o.root, o.aircraft);
  const fdm::Model prototype = make_prototype(o, def);
  const fdm::PropertyIndex elevator = prototype.find_property("fcs/elevator-cmd-norm");
  // A segment of flight that every measurement repeats from the trimmed state (keeps each flight
  // short and the same for both ways of stepping).
  const long segment = 6000;  // 50 s at 120 Hz
  const long rounds = std::max<long>(1, o.steps / o.instances);
  const long total_many = rounds * o.instances;

  std::vector<double> rate_one, rate_many;
  bool diverged = false;
  for (int r = 0; r < o.repeats; ++r) {
    {  // one instance
      double busy = 0.0;
      long done = 0;
      while (done < total_many) {
        fdm::Model m = prototype;
        const long n = std::min(segment, total_many - done);
        const auto t0 = Clock::now();
        for (long i = 0; i < n; ++i) m.step();
        busy += seconds_since(t0);
        done += n;
        diverged = diverged || m.diverged();
      }
      rate_one.push_back(static_cast<double>(done) / busy);
    }
    {  // many instances, each slightly different so they do not fly identical states
      double busy = 0.0;
      long done = 0;
      while (done < total_many) {
        std::vector<fdm::Model> fleet;
        fleet.reserve(static_cast<std::size_t>(o.instances));
        for (int k = 0; k < o.instances; ++k) {
          fleet.push_back(prototype);
          if (elevator != fdm::kNoProperty) {
            fleet.back().set_property(elevator, prototype.property(elevator) + 1e-4 * (k % 10));
          }
        }
        const long n_rounds = std::min(segment, (total_many - done) / o.instances);
        const auto t0 = Clock::now();
        for (long i = 0; i < n_rounds; ++i) {
          for (fdm::Model& m : fleet) m.step();
        }
        busy += seconds_since(t0);
        done += n_rounds * o.instances;
        for (const auto& m : fleet) diverged = diverged || m.diverged();
      }
      rate_many.push_back(static_cast<double>(done) / busy);
    }
  }
  const double one = median(rate_one), many = median(rate_many);
  std::printf("    1 instance     %10.0f steps/s   (%.3f us/step)\n", one, 1e6 / one);
  std::printf("    %d instances %10.0f steps/s in all   (%.3f us/step)\n", o.instances, many, 1e6 / many);
  std::printf("    ratio many / one = %.2f  (median of %d, %ld steps each; goal: at least 0.80)\n", many / one,
              o.repeats, total_many);
  if (diverged) std::printf("    WARNING: a model diverged during the run: the figures are not valid\n");
  return diverged ? 1 : 0;
}

// ---- (c) memory and load time ----------------------------------------------------------------
long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

int bench_memory(const Options& o) {
  std::printf("[c] memory per instance and load time\n");
  const auto def = fdm::AircraftDefinition::load(o.root, o.aircraft);
  const fs::path ic_file = def->aircraft_dir() / (o.init + ".xml");
  const fdm::InitialConditions ic = fdm::load_initial_conditions(ic_file);
  {
    std::vector<std::unique_ptr<fdm::Model>> fleet;
    fleet.reserve(static_cast<std::size_t>(o.memory_instances));
    malloc_trim(0);
    const auto heap0 = mallinfo2();
    const long rss0 = resident_bytes();
    for (int k = 0; k < o.memory_instances; ++k) {
      fleet.push_back(std::make_unique<fdm::Model>(def));
      fleet.back()->set_initial_conditions(ic);
      fleet.back()->step();  // touch everything a running instance uses
    }
    const auto heap1 = mallinfo2();
    const long rss1 = resident_bytes();
    const double n = static_cast<double>(o.memory_instances);
    std::printf("    %s: %.1f kB heap per instance (mallinfo2), %.1f kB resident (statm), over %d instances; "
                "%zu properties\n",
                o.aircraft.c_str(), static_cast<double>(heap1.uordblks - heap0.uordblks) / n / 1024.0,
                static_cast<double>(rss1 - rss0) / n / 1024.0, o.memory_instances, fleet.front()->catalog().size());
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(o.root) / "aircraft")) {
    if (e.is_directory() && fs::is_regular_file(e.path() / (e.path().filename().string() + ".xml"))) {
      names.push_back(e.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    std::vector<double> times;
    std::size_t heap = 0;
    try {
      for (int i = 0; i < 7; ++i) {
        const auto h0 = mallinfo2();
        const auto t0 = Clock::now();
        auto d = fdm::AircraftDefinition::load(o.root, name, fdm::LoadOptions{false});
        times.push_back(seconds_since(t0));
        heap = mallinfo2().uordblks - h0.uordblks;
      }
    } catch (const fdm::Error& e) {
      std::printf("    load %-24s FAILED: %s\n", name.c_str(), e.what());
      continue;
    }
    std::printf("    load %-24s first %7.3f ms, median %7.3f ms; definition %.1f kB heap (shared by all instances)\n",
                name.c_str(), times.front() * 1e3, median(times) * 1e3, static_cast<double>(heap) / 1024.0);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"fdm_speed: libfdm speed figures (see docs/avsim-fdm.md)", "fdm_speed"};
  app.add_option("--only", o.only, "run one part: a (process vs JSBSim), b (lock-step), c (memory, load)")
      ->check(CLI::IsMember({"a", "b", "c"}));
  app.add_option("--root", o.root, "JSBSim-style root with aircraft/, engine/, systems/");
  app.add_option("--aircraft", o.aircraft, "aircraft for (b) and (c)");
  app.add_option("--init", o.init, "init file (in the aircraft folder) for (b) and (c)");
  app.add_option("--script", o.script, "run script for (a), flown by both programs");
  app.add_option("--avsim-fdm", o.avsim_fdm, "the avsim-fdm binary");
  app.add_option("--jsbsim", o.jsbsim, "the reference JSBSim binary (default $AVSIM_REFERENCE_JSBSIM, then build/reference)");
  app.add_option("--runs", o.runs, "interleaved runs of each program in (a)")->check(CLI::PositiveNumber);
  app.add_flag("--no-pin", o.no_pin, "(a): do not pin both programs to the CPU the benchmark starts on");
  app.add_option("--instances", o.instances, "instances stepped in lock-step in (b)")->check(CLI::PositiveNumber);
  app.add_option("--steps", o.steps, "steps per measurement in (b)")->check(CLI::PositiveNumber);
  app.add_option("--repeats", o.repeats, "measurements in (b), the median is printed")->check(CLI::PositiveNumber);
  app.add_option("--memory-instances", o.memory_instances, "instances created in (c)")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fdm_speed: %s\n", e.what());
    return 2;
  }
  // The loader's warnings (unknown elements ...) would drown the figures; errors still show.
  fdm::set_log_level(fdm::LogLevel::Error);
  int status = 0;
  try {
    if (o.only.empty() || o.only == "a") status |= bench_process(o);
    if (o.only.empty() || o.only == "b") status |= bench_lockstep(o);
    if (o.only.empty() || o.only == "c") status |= bench_memory(o);
  } catch (const fdm::Error& e) {
    std::fprintf(stderr, "fdm_speed: %s\n", e.what());
    return 1;
  }
  return status;
}
