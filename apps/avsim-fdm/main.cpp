// avsim-fdm: flies a JSBSim-format aircraft with libfdm from the command line, in the spirit of
// JSBSim's standalone program, whose options it takes as JSBSim users type them (--script,
// --root, --aircraft, --initfile, --end, --property=NAME=VALUE, --realtime, --nice, --suspend,
// --catalog, --version, --simulation-rate, --nohighlight). See docs/avsim-fdm.md.
//
//   avsim-fdm --root=data --aircraft=tactical_uav --initfile=cruise --end=60
//             --property=simulation/do_simple_trim=0 --csv=out.csv --column=position/h-sl-ft --rate=10
//   avsim-fdm --root=data --script=scripts/tactical_uav_cruise.xml  (aircraft, init, end, dt from it)
//   avsim-fdm --summary                                           (default aircraft, 60 s, summary)
//
// Exit status: 0 success; 1 load or run error (XmlError lines read file:line: message; a failed
// trim in --summary also gives 1 after the run); 2 bad arguments.
#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "progress.hpp"
#include "data_dir.hpp"
#include "fdm/error.hpp"
#include "fdm/library.hpp"
#include "fdm/model.hpp"
#include "fdm/output.hpp"
#include "fdm/script.hpp"
#include "fdm/units.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunError = 1;
constexpr int kExitBadArguments = 2;

const char* const kDefaultAircraft = "tactical_uav";
const char* const kDefaultInitFile = "cruise";
constexpr double kDefaultSummaryEndS = 60.0;
// --planet=wgs84: libfdm's WGS-84 ellipsoid instead of the default (JSBSim 2020.3's sphere).
const char* const kPlanetWgs84Keyword = "wgs84";

// A bad command line: reported as one line, exit status 2.
struct UsageError {
  std::string message;
};

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int report(int status, const std::string& message) {
  std::cerr << "avsim-fdm: " << one_line(message) << "\n";
  return status;
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (!end || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

fs::path default_root(const char* /*argv0*/) {
  std::error_code ec;
  // JSBSim's default root is the current folder: a JSBSim tree (aircraft/ here) is used as it is;
  // else avsim's data (AVSIM_DATA_DIR, the installed share/avsim, or the build's source tree).
  if (fs::is_directory("aircraft", ec)) return ".";
  return avsim_apps::data_dir();
}

// The init file as JSBSim finds it: <aircraft folder>/<name>.xml (".xml" optional); a path that
// names an existing file is taken as it is.
fs::path resolve_init_file(const fs::path& aircraft_dir, const std::string& name) {
  std::error_code ec;
  fs::path in_dir = aircraft_dir / name;
  if (in_dir.extension() != ".xml") in_dir += ".xml";
  if (fs::is_regular_file(in_dir, ec)) return in_dir;
  if (fs::is_regular_file(name, ec)) return name;
  throw UsageError{"--initfile=" + name + ": no init file " + in_dir.string()};
}

struct Options {
  std::string root;
  std::string aircraft;
  std::string initfile;
  std::string script;
  std::string csv;
  std::string planet;
  // JSBSim's command line (see docs/avsim-fdm.md): --property=NAME=VALUE writes a value, as in
  // JSBSim; the CSV columns are --column=NAME (JSBSim has no such option).
  std::vector<std::string> columns;
  std::string positional_script;  // JSBSim's "JSBSim [script file name]" form
  std::string simulation_rate;    // --simulation-rate: < 1 a step length (s), else a rate (Hz)
  bool realtime = false;
  bool nice = false;
  bool suspend = false;
  bool catalog = false;
  bool version = false;
  bool nohighlight = false;

  double end_s = std::numeric_limits<double>::quiet_NaN();
  double dt_s = std::numeric_limits<double>::quiet_NaN();
  double rate_hz = 10.0;
  std::vector<std::string> sets;
  std::vector<std::string> properties;
  bool summary = false;
  std::vector<std::string> logdirectivefiles;  // (JSBSim output directives, see below)
};

struct Snapshot {
  double time_s, altitude_m, tas_m_s, cas_m_s, phi_deg, theta_deg, psi_deg, alpha_deg, fuel_kg;
  double lat_deg, lon_deg;
};

// A heading in [0, 360) degrees that does not print as 360.00.
double heading_deg(double psi_rad) {
  double h = std::fmod(psi_rad * fdm::units::kRadToDeg, 360.0);
  if (h < 0.0) h += 360.0;
  if (h >= 359.995) h -= 360.0;
  return h;
}

Snapshot snapshot(const fdm::Model& m) {
  const fdm::ModelState& s = m.state();
  using namespace fdm::units;
  return {s.time_s,
          s.altitude_msl_m,
          s.true_airspeed_m_s,
          s.calibrated_airspeed_m_s,
          s.phi_rad * kRadToDeg,
          s.theta_rad * kRadToDeg,
          heading_deg(s.psi_rad),
          s.alpha_rad * kRadToDeg,
          m.property(fdm::CoreProperty::PropulsionTotalFuelLbs) * kLbmToKg,
          s.latitude_geod_rad * kRadToDeg,
          s.longitude_rad * kRadToDeg};
}

void print_summary(const std::string& aircraft, const fs::path& init_file, const fdm::Model& model,
                   const std::string& trim_result, const Snapshot& a, const Snapshot& b,
                   double wall_s, std::int64_t steps) {
  std::printf("avsim-fdm: %s from %s, dt %.6g s (%.0f Hz), %lld steps\n", aircraft.c_str(),
              init_file.string().c_str(), model.options().dt_s, 1.0 / model.options().dt_s,
              static_cast<long long>(steps));
  std::printf("trim: %s\n", trim_result.c_str());
  std::printf("                         start          end\n");
  std::printf("  time (s)          %10.2f   %10.2f\n", a.time_s, b.time_s);
  std::printf("  altitude MSL (m)  %10.1f   %10.1f\n", a.altitude_m, b.altitude_m);
  std::printf("  true airspeed (m/s)%9.2f   %10.2f\n", a.tas_m_s, b.tas_m_s);
  std::printf("  calibrated (kt)   %10.2f   %10.2f\n", a.cas_m_s / fdm::units::kKtToMPerS,
              b.cas_m_s / fdm::units::kKtToMPerS);
  std::printf("  roll (deg)        %10.2f   %10.2f\n", a.phi_deg, b.phi_deg);
  std::printf("  pitch (deg)       %10.2f   %10.2f\n", a.theta_deg, b.theta_deg);
  std::printf("  heading (deg)     %10.2f   %10.2f\n", a.psi_deg, b.psi_deg);
  std::printf("  alpha (deg)       %10.2f   %10.2f\n", a.alpha_deg, b.alpha_deg);
  std::printf("  latitude (deg)    %10.5f   %10.5f\n", a.lat_deg, b.lat_deg);
  std::printf("  longitude (deg)   %10.5f   %10.5f\n", a.lon_deg, b.lon_deg);
  std::printf("  fuel (kg)         %10.3f   %10.3f\n", a.fuel_kg, b.fuel_kg);
  const double simulated = b.time_s - a.time_s;
  std::printf("wall time %.3f s for %.1f s simulated: real-time factor %.0f\n", wall_s, simulated,
              wall_s > 0.0 ? simulated / wall_s : 0.0);
  if (model.diverged()) std::printf("WARNING: the model diverged (non-finite state) and stopped\n");
}

int run(int argc, char** argv) {
  Options o;
  CLI::App app{"avsim-fdm: fly a JSBSim-format aircraft with libfdm", "avsim-fdm"};
  app.add_option("--column", o.columns, "property to write as a CSV column, in its JSBSim unit (repeatable)");
  app.add_option("--simulation-rate", o.simulation_rate,
                 "as JSBSim: below 1 the step length (s), else the step rate (Hz)");
  app.add_flag("--realtime", o.realtime, "as JSBSim: fly no faster than the wall clock");
  app.add_flag("--nice", o.nice, "as JSBSim: run at a lower CPU priority (nice 19)");
  app.add_flag("--suspend", o.suspend, "JSBSim's start-suspended flag: accepted; there is no input to resume from, so the run starts at once");
  app.add_flag("--catalog", o.catalog, "as JSBSim: print every property of the loaded aircraft (and script), then stop");
  app.add_flag("--version", o.version, "print the version and stop");
  app.add_flag("--nohighlight", o.nohighlight, "as JSBSim: plain console text (avsim-fdm never colours it)");
  app.add_option("script_file", o.positional_script, "a run script, as JSBSim's 'JSBSim [script file name]'");
  app.add_option("--root", o.root, "JSBSim-style root folder holding aircraft/, engine/, systems/");
  app.add_option("--aircraft", o.aircraft, "aircraft name: <root>/aircraft/NAME/NAME.xml");
  app.add_option("--initfile", o.initfile, "init file name, looked for in the aircraft folder (NAME.xml)");
  app.add_option("--end", o.end_s, "simulation end time (s)");
  app.add_option("--dt", o.dt_s, "step length (s); overrides the script's <run dt>");
  app.add_option("--script", o.script, "JSBSim run script");
  app.add_option("--planet", o.planet,
                 "planet file (root <planet>) overriding the aircraft's Earth model, or 'wgs84' for libfdm's "
                 "WGS-84 ellipsoid; without it an aircraft with no <planet> flies JSBSim 2020.3's Earth "
                 "(a sphere of the equatorial radius, as the reference JSBSim)");
  app.add_option("--set", o.sets, "PROPERTY=VALUE written before the run (repeatable)");
  app.add_option("--csv", o.csv, "CSV output file ('-': standard output); none: no output");
  app.add_option("--property", o.properties, "NAME=VALUE written before the run, as JSBSim's --property (repeatable)");
  app.add_option("--rate", o.rate_hz, "CSV rows per simulated second (Hz, default 10)");
  app.add_flag("--summary", o.summary, "print a short summary (default aircraft, cruise, 60 s, trimmed)");
  // --- JSBSim output directives (fdm/output.hpp) ---
  app.add_option("--logdirectivefile", o.logdirectivefiles,
                 "JSBSim output directive file (<output>), relative to --root as in JSBSim (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::ExtrasError& e) {
    return report(kExitBadArguments, std::string("unknown option or extra argument: ") + e.what() +
                                         " (avsim-fdm --help lists the options)");
  } catch (const CLI::ParseError& e) {
    return report(kExitBadArguments, e.what());
  }
  if (o.version) {
    std::cout << "avsim-fdm " << fdm::version_string()
              << " (libfdm; JSBSim-format aircraft and scripts, JSBSim's command line)\n"
              << "Earth: JSBSim 2020.3's (a sphere of the WGS-84 equatorial radius) unless the aircraft has a "
                 "<planet> or --planet is given (--planet=wgs84: the WGS-84 ellipsoid)\n";
    return kExitOk;
  }
  if (o.nice) (void)::setpriority(PRIO_PROCESS, 0, 19);
  if (o.suspend) {
    std::cerr << "avsim-fdm: warning: --suspend: avsim-fdm has no input to resume a suspended run from; "
                 "the run starts at once\n";
  }
  // --property=NAME=VALUE writes a value, as JSBSim's does; a bare --property=NAME used to select a
  // CSV column here, which is --column=NAME now.
  for (const std::string& p : o.properties) {
    if (p.find('=') == std::string::npos) {
      throw UsageError{"--property=" + p + ": expected NAME=VALUE (as in JSBSim, --property sets a value); " +
                       "to write " + p + " as a CSV column use --column=" + p};
    }
  }
  if (!o.positional_script.empty()) {
    if (!o.script.empty()) {
      throw UsageError{"two scripts: '" + o.positional_script + "' and --script=" + o.script + "; give one"};
    }
    o.script = o.positional_script;
  }
  if (!o.simulation_rate.empty()) {
    const auto r = parse_double(o.simulation_rate);
    if (!r || !(*r > 0.0)) {
      throw UsageError{"--simulation-rate=" + o.simulation_rate + ": expected a positive step length (s, below 1) "
                       "or rate (Hz)"};
    }
    if (app.count("--dt") > 0) throw UsageError{"--simulation-rate and --dt both set the step length; give one"};
    o.dt_s = *r < 1.0 ? *r : 1.0 / *r;
  }

  const bool end_given = app.count("--end") > 0;
  const bool dt_given = app.count("--dt") > 0 || !o.simulation_rate.empty();
  if (end_given && !(o.end_s > 0.0 && std::isfinite(o.end_s))) {
    throw UsageError{"--end=" + std::to_string(o.end_s) + ": the end time must be positive"};
  }
  if (dt_given && !(o.dt_s > 0.0 && std::isfinite(o.dt_s))) {
    throw UsageError{"--dt=" + std::to_string(o.dt_s) + ": the step length must be positive"};
  }
  if (!(o.rate_hz > 0.0 && std::isfinite(o.rate_hz))) {
    throw UsageError{"--rate=" + std::to_string(o.rate_hz) + ": the output rate must be positive"};
  }
  if (!o.columns.empty() && o.csv.empty()) {
    std::cerr << "avsim-fdm: warning: --column given without --csv: nothing is written\n";
  }

  std::error_code ec;
  const fs::path root = o.root.empty() ? default_root(argv[0]) : fs::path(o.root);
  if (!fs::is_directory(root, ec)) throw UsageError{"--root=" + root.string() + ": not a folder"};

  // The script as JSBSim finds it: a relative path is taken relative to --root (JSBSim's
  // GetFullPath); a relative path that exists only from the current folder is taken from there.
  std::optional<fdm::Script> script;
  if (!o.script.empty()) {
    fs::path script_path = o.script;
    if (script_path.is_relative() && fs::is_regular_file(root / script_path, ec)) script_path = root / script_path;
    if (!fs::is_regular_file(script_path, ec)) {
      throw UsageError{"--script=" + o.script + ": no such file (looked for " + (root / o.script).string() + " and " +
                       fs::absolute(o.script, ec).string() + ")"};
    }
    if (!std::ifstream(script_path)) throw UsageError{"--script=" + o.script + ": cannot read the file"};
    script = fdm::Script::load_file(script_path);
  }

  std::string aircraft = o.aircraft;
  if (aircraft.empty() && script) aircraft = script->aircraft_name();
  if (aircraft.empty() && o.summary) aircraft = kDefaultAircraft;
  if (aircraft.empty()) throw UsageError{"no aircraft: give --aircraft=NAME or --script=FILE"};
  const fs::path aircraft_file = root / "aircraft" / aircraft / (aircraft + ".xml");
  if (!fs::is_regular_file(aircraft_file, ec)) {
    throw UsageError{"--aircraft=" + aircraft + ": no aircraft file " + aircraft_file.string()};
  }

  std::string init_name = o.initfile;
  if (init_name.empty() && script) init_name = script->initialize_name();
  if (init_name.empty() && o.summary) init_name = kDefaultInitFile;
  std::optional<fs::path> init_file;
  if (!init_name.empty()) init_file = resolve_init_file(aircraft_file.parent_path(), init_name);

  double end_s = o.end_s;
  if (!end_given && script) end_s = script->end_time_s();
  if (!end_given && !script && o.summary) end_s = kDefaultSummaryEndS;
  if (!(end_s > 0.0) && o.catalog) end_s = 1.0;  // --catalog stops before flying
  if (!(end_s > 0.0)) throw UsageError{"no end time: give --end=SECONDS"};

  fdm::ModelOptions model_options;
  if (script && script->has_dt()) model_options.dt_s = script->dt_s();
  if (dt_given) model_options.dt_s = o.dt_s;
  if (o.rate_hz > 1.0 / model_options.dt_s * (1.0 + 1e-9)) {
    throw UsageError{"--rate=" + std::to_string(o.rate_hz) + ": more than one row per step (step rate " +
                     std::to_string(1.0 / model_options.dt_s) + " Hz)"};
  }

  // Parse --set and --property=NAME=VALUE before loading, so a malformed one fails fast.
  std::vector<std::pair<std::string, double>> sets;
  auto parse_sets = [&sets](const std::vector<std::string>& list, const char* option) {
    for (const std::string& s : list) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError{std::string(option) + "=" + s + ": expected PROPERTY=VALUE"};
      const auto value = parse_double(s.substr(eq + 1));
      if (!value) throw UsageError{std::string(option) + "=" + s + ": '" + s.substr(eq + 1) + "' is not a number"};
      sets.emplace_back(s.substr(0, eq), *value);
    }
  };
  parse_sets(o.sets, "--set");
  parse_sets(o.properties, "--property");

  // Load and initialise (errors here: exit 1).
  // The Earth: an aircraft without <planet> flies the reference JSBSim 2020.3's (libfdm's library
  // default is WGS-84); --planet=wgs84 selects the WGS-84 ellipsoid, --planet=FILE a planet file,
  // both over the aircraft's own <planet>.
  fdm::LoadOptions load_options;
  load_options.default_planet = fdm::BuiltinPlanet::Jsbsim2020;
  if (o.planet == kPlanetWgs84Keyword) {
    load_options.planet_override = fdm::BuiltinPlanet::Wgs84;
  } else if (!o.planet.empty()) {
    if (!std::filesystem::is_regular_file(o.planet, ec)) {
      throw UsageError{"--planet=" + o.planet + ": no such file"};
    }
    load_options.planet_file = o.planet;
  }
  auto definition = fdm::AircraftDefinition::load(root, aircraft, load_options);
  fdm::Model model(definition, model_options);
  bool ground_trim_requested = false;
  if (init_file) {
    const fdm::InitialConditions ic = fdm::load_initial_conditions(*init_file);
    model.set_initial_conditions(ic);
    ground_trim_requested = ic.ground_trim_requested;
  }

  std::optional<fdm::ScriptRunner> runner;
  if (script) {
    runner.emplace(*script, model);
    if (end_given) runner->set_end_time_s(end_s);
    runner->set_notify_stream(o.csv == "-" ? &std::cerr : &std::cout);
  }

  // JSBSim's standalone program trims on the ground after loading an init file with <trim>1
  // (its 2020.3 "Ground Trim"); a failure is reported and the run goes on, as there.
  if (ground_trim_requested) {
    try {
      model.trim(fdm::TrimMode::Ground);
    } catch (const fdm::TrimError& e) {
      std::cerr << "avsim-fdm: warning: the init file's <trim> (ground trim) failed: " << one_line(e.what()) << "\n";
    }
  }

  if (o.catalog) {
    // JSBSim's --catalog layout: a title, then one property a line (JSBSim also marks each R, W or
    // RW; libfdm's properties are all readable and writable, so no mark is printed).
    std::cout << "\n  Property Catalog for " << aircraft << "\n\n";
    for (const std::string& name : model.property_names()) std::cout << "    " << name << "\n";
    std::cout << std::flush;
    return kExitOk;
  }

  for (const auto& [name, value] : sets) {
    const fdm::PropertyIndex i = model.find_property(name);
    if (i == fdm::kNoProperty) throw UsageError{"--property=" + name + "=...: unknown property '" + name + "'"};
    model.set_property(i, value);
  }

  std::vector<fdm::PropertyIndex> columns;
  for (const std::string& name : o.columns) {
    const fdm::PropertyIndex i = model.find_property(name);
    if (i == fdm::kNoProperty) throw UsageError{"--column=" + name + ": unknown property"};
    columns.push_back(i);
  }

  // --- JSBSim output directives: the aircraft's and the script's <output> elements, then each
  // --logdirectivefile (found as JSBSim finds it: relative to --root, else as given) ---
  fdm::OutputSet output_set = fdm::OutputSet::from_aircraft(*definition);
  if (script) output_set.append(fdm::OutputSet::from_script(*script));
  for (const std::string& f : o.logdirectivefiles) {
    fs::path p = fs::path(f).is_absolute() ? fs::path(f) : root / f;
    if (!fs::is_regular_file(p, ec) && fs::is_regular_file(f, ec)) p = f;
    if (!fs::is_regular_file(p, ec)) throw UsageError{"--logdirectivefile=" + f + ": no such file " + p.string()};
    output_set.append(fdm::OutputSet::load_directive_file(p));
  }
  std::optional<fdm::OutputRun> outputs;
  if (!output_set.empty()) outputs.emplace(output_set, model, root);
  // --- end of output directives ---

  std::ofstream csv_file;
  std::ostream* csv = nullptr;
  if (o.csv == "-") {
    csv = &std::cout;
  } else if (!o.csv.empty()) {
    csv_file.open(o.csv, std::ios::out | std::ios::trunc);
    if (!csv_file) throw UsageError{"--csv=" + o.csv + ": cannot write the file"};
    csv = &csv_file;
  }

  std::string trim_result = "not requested";
  bool trim_failed = false;
  if (o.summary && !script) {
    try {
      model.trim(fdm::TrimMode::Full);
      trim_result = "converged (steady level flight, all axes)";
    } catch (const fdm::TrimError& e) {
      trim_result = std::string("FAILED: ") + one_line(e.what());
      trim_failed = true;
    }
  } else if (o.summary) {
    trim_result = "as the script sets it";
  }

  // Output rows at k / rate for k = 0 .. floor(end * rate).
  const double row_dt = 1.0 / o.rate_hz;
  const double tol = 1e-6 * model_options.dt_s;
  const auto last_row = static_cast<std::int64_t>(std::floor(end_s * o.rate_hz + 1e-9));
  std::int64_t next_row = 0;
  char buffer[64];
  auto write_header = [&] {
    *csv << "time";
    for (const std::string& n : o.columns) *csv << ',' << n;
    *csv << '\n';
  };
  auto write_row = [&] {
    const auto& values = model.property_values();
    std::snprintf(buffer, sizeof buffer, "%.10g", model.time_s());
    *csv << buffer;
    for (const fdm::PropertyIndex i : columns) {
      std::snprintf(buffer, sizeof buffer, "%.12g", values[static_cast<std::size_t>(i)]);
      *csv << ',' << buffer;
    }
    *csv << '\n';
  };
  auto maybe_write = [&] {
    if (!csv || next_row > last_row) return;
    const double t = model.time_s();
    if (t + tol < static_cast<double>(next_row) * row_dt) return;
    write_row();
    while (next_row <= last_row && static_cast<double>(next_row) * row_dt <= t + tol) ++next_row;
  };

  if (csv) write_header();
  const Snapshot start = snapshot(model);
  const auto wall_start = std::chrono::steady_clock::now();
  std::int64_t steps = 0;
  maybe_write();
  if (outputs) outputs->write_initial();
  // --realtime: after each step, wait until the wall clock has caught up with the model's time.
  double realtime_offset_s = 0.0;  // model time flown before the last simulation/reset
  auto pace = [&] {
    if (!o.realtime) return;
    std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                   std::chrono::duration<double>(realtime_offset_s + model.time_s())));
  };
  int resets_seen = 0;
  avsim_apps::Progress progress{"avsim-fdm", end_s};  // on a terminal, for runs over 2 s of wall time
  if (runner) {
    // The row at time 0 is the initial state (written above, as JSBSim's first row); each later
    // row is written after the event pass at its time, as JSBSim's executive writes its output
    // after the script in each frame: a row at the time of a trim shows the trimmed state (it
    // showed the state before the trim, the next row the trimmed one), a row at the time of a
    // control input the new command (the state answers from the next step on, in both).
    while (runner->run_events()) {
      if (runner->reset_count() != resets_seen) {
        // simulation/reset: the model is back at time 0; JSBSim starts a new output file there, the
        // CSV goes on with rows from time 0 again.
        resets_seen = runner->reset_count();
        next_row = 0;
        maybe_write();  // the row at time 0 of the new flight
        realtime_offset_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      } else if (steps > 0) {
        maybe_write();
      }
      if (outputs) outputs->before_step();  // (a reset starts JSBSim's next output file)
      model.step();
      ++steps;
      if (outputs) outputs->after_step();
      pace();
      progress.update(model.time_s());
    }
    maybe_write();  // the last step's row (no pass follows it)
  } else {
    const std::int64_t n = static_cast<std::int64_t>(std::llround(end_s / model_options.dt_s));
    const std::int64_t total = (static_cast<double>(n) * model_options.dt_s + tol >= end_s) ? n : n + 1;
    for (; steps < total && !model.diverged(); ++steps) {
      model.step();
      maybe_write();
      if (outputs) outputs->after_step();
      pace();
      progress.update(model.time_s());
    }
  }
  progress.finish();
  if (outputs) outputs->flush();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (csv) {
    csv->flush();
    if (!*csv) return report(kExitRunError, "--csv=" + o.csv + ": write failed");
  }
  if (o.summary) {
    print_summary(aircraft, init_file ? *init_file : fs::path("(no init file)"), model, trim_result, start,
                  snapshot(model), wall_s, steps);
  }
  if (model.diverged()) {
    return report(kExitRunError, model.divergence_report());
  }
  return trim_failed ? kExitRunError : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // libfdm's warnings (unknown elements ...) go to standard error (its default sink), never into
  // a CSV on standard output.
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    return report(kExitBadArguments, e.message);
  } catch (const fdm::XmlError& e) {
    return report(kExitRunError, e.what());
  } catch (const fdm::Error& e) {
    return report(kExitRunError, e.what());
  } catch (const std::exception& e) {
    return report(kExitRunError, std::string("error: ") + e.what());
  }
}
