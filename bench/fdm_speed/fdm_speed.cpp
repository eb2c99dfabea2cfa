// fdm_speed: the speed figures of libfdm, printed (this is a benchmark, not a test).
//
//   (a) one aircraft, whole process: the same aircraft file and run script flown by avsim-fdm and
//       by the reference JSBSim binary, without output; median of interleaved runs; the ratio.
//   (b) many aircraft: N instances stepped in lock-step (one step each, round robin) against one
//       instance alone; steps per second of both and the ratio.
//   (c) memory per Model instance (heap, from mallinfo2, and resident set, from /proc/self/statm,
//       around creating M instances) and the load time of every aircraft under <root>/aircraft.
//   (d) (only with --only=d) every <root>/scripts/*.xml against JSBSim: a table of the speed
//       ratios, with the comparison's verdict per script when --verdicts=FILE gives them.
//   (a) flies, unless --script names one script, the 10 min tactical UAV, a turbine aircraft (jet
//       target drone), a ground roll (light aircraft take-off roll) and a short run (light
//       aircraft, load + 0.01 s).
//
// Usage: fdm_speed [--only=a|b|c|d] [--root=DIR] [--script=FILE] [--jsbsim=PATH] ...  (--help)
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
  std::string script_given;  // --script as given: only that script in (a)
  std::string jsbsim;
  std::string verdicts;  // (d): file of "<script stem> agree|differ" lines
  int runs = 11;
  int corpus_runs = 3;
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
struct ProcessComparison {
  bool ok = false;
  std::string failure;
  double wall_ours = 0.0, wall_theirs = 0.0, cpu_ours = 0.0, cpu_theirs = 0.0;
  double min_ours = 0.0, max_ours = 0.0, min_theirs = 0.0, max_theirs = 0.0;
};

// Whole-process times of avsim-fdm and JSBSim flying `script` from `root` (absolute paths):
// one warm-up run each, then `runs` interleaved pairs (alternating which goes first); medians.
ProcessComparison compare_process(const std::string& avsim_fdm, const std::string& jsbsim, const std::string& root,
                                  const std::string& script, int runs) {
  ProcessComparison c;
  const std::vector<std::string> ours = {avsim_fdm, "--root=" + root, "--script=" + script};
  const std::vector<std::string> theirs = {jsbsim, "--root=" + root, "--script=" + script};
  for (const auto* args : {&ours, &theirs}) {
    const ProcessTime t = time_process(*args);
    if (t.status != 0) {
      c.failure = "'" + join(*args) + "' exited with status " + std::to_string(t.status);
      return c;
    }
  }
  std::vector<double> wall_ours, wall_theirs, cpu_ours, cpu_theirs;
  for (int i = 0; i < runs; ++i) {
    for (int k = 0; k < 2; ++k) {
      const bool ours_now = (k == 0) == (i % 2 == 0);
      const ProcessTime t = time_process(ours_now ? ours : theirs);
      if (t.status != 0) {
        c.failure = "run " + std::to_string(i) + " of " + (ours_now ? "avsim-fdm" : "JSBSim") + " exited with status " +
                    std::to_string(t.status);
        return c;
      }
      (ours_now ? wall_ours : wall_theirs).push_back(t.wall_s);
      (ours_now ? cpu_ours : cpu_theirs).push_back(t.cpu_s);
    }
  }
  c.ok = true;
  c.wall_ours = median(wall_ours);
  c.wall_theirs = median(wall_theirs);
  c.cpu_ours = median(cpu_ours);
  c.cpu_theirs = median(cpu_theirs);
  c.min_ours = *std::min_element(wall_ours.begin(), wall_ours.end());
  c.max_ours = *std::max_element(wall_ours.begin(), wall_ours.end());
  c.min_theirs = *std::min_element(wall_theirs.begin(), wall_theirs.end());
  c.max_theirs = *std::max_element(wall_theirs.begin(), wall_theirs.end());
  return c;
}

double ratio(double theirs, double ours) { return ours > 0.0 ? theirs / ours : 0.0; }

// Both programs run on the same CPU (the children inherit this process's affinity): on a shared
// machine the two CPUs can differ in speed by a third for seconds at a time, and an interleaved
// pair on one CPU then sees the same conditions.
void pin_once(const Options& o) {
  static bool done = false;
  if (done || o.no_pin) return;
  done = true;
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

// A run script flying `aircraft` from `init` for `end_s` seconds, written under the system's
// temporary folder (the short-run case: load + 0.01 s).
std::string write_short_script(const std::string& aircraft, const std::string& init, double end_s) {
  const fs::path file = fs::temp_directory_path() / ("fdm_speed_short_" + aircraft + ".xml");
  std::ofstream out(file);
  out << "<?xml version=\"1.0\"?>\n<runscript name=\"fdm_speed short run\">\n  <use aircraft=\"" << aircraft
      << "\" initialize=\"" << init << "\"/>\n  <run start=\"0\" end=\"" << end_s
      << "\" dt=\"0.008333333333333333\"/>\n</runscript>\n";
  return file.string();
}

bool tools_present(const Options& o, const std::string& jsbsim) {
  if (o.avsim_fdm.empty() || access(o.avsim_fdm.c_str(), X_OK) != 0) {
    std::printf("    skipped: avsim-fdm not found (give --avsim-fdm=PATH)\n");
    return false;
  }
  if (jsbsim.empty() || access(jsbsim.c_str(), X_OK) != 0) {
    std::printf("    skipped: no reference JSBSim (give --jsbsim=PATH or set AVSIM_REFERENCE_JSBSIM; "
                "scripts/install-deps unpacks it into build/reference)\n");
    return false;
  }
  return true;
}

int bench_process(const Options& o) {
  std::printf("[a] whole process against the reference JSBSim (same files, no output)\n");
  const std::string jsbsim = find_jsbsim(o);
  if (!tools_present(o, jsbsim)) return o.avsim_fdm.empty() || access(o.avsim_fdm.c_str(), X_OK) != 0 ? 1 : 0;
  pin_once(o);
  const std::string root = fs::absolute(o.root).string();
  struct Case {
    const char* label;
    std::string script;
  };
  std::vector<Case> cases = {
      {o.script_given.empty() ? "tactical UAV, 10 min hands off" : "given script", fs::absolute(o.script).string()}};
  if (o.script_given.empty()) {
    const fs::path scripts = fs::path(root) / "scripts";
    cases.push_back({"turbine (jet target drone)", (scripts / "jet_target_drone_power_climb.xml").string()});
    cases.push_back({"ground roll (light aircraft)", (scripts / "light_aircraft_takeoff_roll.xml").string()});
    cases.push_back({"short run: load + 0.01 s", write_short_script("light_aircraft", "cruise", 0.01)});
  }
  int status = 0;
  for (const Case& k : cases) {
    std::printf("  %s: %s\n", k.label, k.script.c_str());
    const ProcessComparison c = compare_process(o.avsim_fdm, jsbsim, root, k.script, o.runs);
    if (!c.ok) {
      std::printf("    FAILED: %s\n", c.failure.c_str());
      status = 1;
      continue;
    }
    std::printf("    avsim-fdm   wall median %8.4f s (min %.4f, max %.4f), CPU median %.4f s\n", c.wall_ours, c.min_ours,
                c.max_ours, c.cpu_ours);
    std::printf("    JSBSim      wall median %8.4f s (min %.4f, max %.4f), CPU median %.4f s   %s\n", c.wall_theirs,
                c.min_theirs, c.max_theirs, c.cpu_theirs, jsbsim.c_str());
    std::printf("    ratio JSBSim / avsim-fdm = %.1f wall, %.1f CPU  over %d interleaved runs (goal: at least 10)\n",
                ratio(c.wall_theirs, c.wall_ours), ratio(c.cpu_theirs, c.cpu_ours), o.runs);
  }
  return status;
}

// ---- (d) the corpus of our own comparison scripts ----------------------------------------------
// Every <root>/scripts/*.xml flown by both programs: the speed ratio per script, and the
// comparison verdict (agree / differ) if a verdict file is given: lines "<script stem> agree" or
// "<script stem> differ", as the conformance comparison writes them (--verdicts=FILE).
int bench_corpus(const Options& o) {
  std::printf("[d] corpus: every script under %s/scripts, %d interleaved runs each\n", o.root.c_str(), o.corpus_runs);
  const std::string jsbsim = find_jsbsim(o);
  if (!tools_present(o, jsbsim)) return o.avsim_fdm.empty() || access(o.avsim_fdm.c_str(), X_OK) != 0 ? 1 : 0;
  pin_once(o);
  const std::string root = fs::absolute(o.root).string();
  std::vector<std::pair<std::string, std::string>> verdicts;
  if (!o.verdicts.empty()) {
    std::ifstream in(o.verdicts);
    if (!in) {
      std::printf("    cannot read the verdict file %s\n", o.verdicts.c_str());
      return 1;
    }
    std::string name, verdict;
    while (in >> name >> verdict) verdicts.emplace_back(name, verdict);
  }
  std::vector<fs::path> scripts;
  for (const auto& e : fs::directory_iterator(fs::path(root) / "scripts")) {
    if (e.path().extension() == ".xml") scripts.push_back(e.path());
  }
  std::sort(scripts.begin(), scripts.end());
  std::printf("    | script | verdict | avsim-fdm CPU (s) | JSBSim CPU (s) | ratio CPU | ratio wall |\n");
  std::printf("    |---|---|---:|---:|---:|---:|\n");
  std::vector<double> ratios;
  int status = 0;
  for (const fs::path& script : scripts) {
    const std::string stem = script.stem().string();
    std::string verdict = "n/a";
    for (const auto& v : verdicts) {
      if (v.first == stem) verdict = v.second;
    }
    const ProcessComparison c = compare_process(o.avsim_fdm, jsbsim, root, script.string(), o.corpus_runs);
    if (!c.ok) {
      std::printf("    | %s | %s | FAILED: %s | | | |\n", stem.c_str(), verdict.c_str(), c.failure.c_str());
      status = 1;
      continue;
    }
    ratios.push_back(ratio(c.cpu_theirs, c.cpu_ours));
    std::printf("    | %s | %s | %.4f | %.4f | %.1f | %.1f |\n", stem.c_str(), verdict.c_str(), c.cpu_ours, c.cpu_theirs,
                ratios.back(), ratio(c.wall_theirs, c.wall_ours));
    std::fflush(stdout);
  }
  if (!ratios.empty()) {
    std::printf("    %zu scripts: CPU ratio median %.1f, min %.1f, max %.1f\n", ratios.size(), median(ratios),
                *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
  }
  return status;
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
  app.add_option("--only", o.only, "run one part: a (process vs JSBSim), b (lock-step), c (memory, load), d (script corpus vs JSBSim)")
      ->check(CLI::IsMember({"a", "b", "c", "d"}));
  app.add_option("--root", o.root, "JSBSim-style root with aircraft/, engine/, systems/");
  app.add_option("--aircraft", o.aircraft, "aircraft for (b) and (c)");
  app.add_option("--init", o.init, "init file (in the aircraft folder) for (b) and (c)");
  app.add_option("--script", o.script_given, "run script for (a), flown by both programs (default: the 10 min "
                 "tactical UAV, then a turbine, a ground roll and a 0.01 s short run)");
  app.add_option("--verdicts", o.verdicts, "(d): file of '<script stem> agree|differ' lines from the comparison");
  app.add_option("--corpus-runs", o.corpus_runs, "interleaved runs per script in (d)")->check(CLI::PositiveNumber);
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
    if (!o.script_given.empty()) o.script = o.script_given;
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
    if (o.only == "d") status |= bench_corpus(o);
  } catch (const fdm::Error& e) {
    std::fprintf(stderr, "fdm_speed: %s\n", e.what());
    return 1;
  }
  return status;
}
