#include "compare_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace fs = std::filesystem;

namespace conformance::scripted {

std::optional<std::filesystem::path> reference_jsbsim() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("AVSIM_REFERENCE_JSBSIM"); env && *env) {
    if (fs::is_regular_file(env)) return fs::path(env);
  }
  for (const fs::path& p : {test_paths::source_dir() / "build/reference/usr/games/JSBSim",
                            test_paths::binary_dir() / "reference/usr/games/JSBSim"}) {
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}

std::string quoted(const std::filesystem::path& p) {
  std::string s = "'";  // (built up with += : GCC 12 gives a false -Wrestrict warning for "'" + std::string&&)
  s += p.string();
  s += '\'';
  return s;
}

namespace {

std::string tail_of(const fs::path& file, std::size_t chars) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return s.size() > chars ? s.substr(s.size() - chars) : s;
}

// Column whose name is `property` or ends in "/property".
int find_column(const CsvTable& t, const std::string& property) {
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    const std::string& n = t.names[i];
    if (n == property || (n.size() > property.size() + 1 &&
                          n.compare(n.size() - property.size(), property.size(), property) == 0 &&
                          n[n.size() - property.size() - 1] == '/')) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// avsim-fdm's option naming a CSV column: --column where the program has it (JSBSim's
// --property sets a value there), else --property. Asked of the program once.
std::string column_option(const fs::path& avsim_fdm) {
  static std::string cached_for, option;
  if (cached_for != avsim_fdm.string()) {
    cached_for = avsim_fdm.string();
    const fs::path help = fs::temp_directory_path() / ("avsim_fdm_help_" + std::to_string(::getpid()) + ".txt");
    run_command(quoted(avsim_fdm) + " --help > " + quoted(help) + " 2>&1");
    option = tail_of(help, 100000).find("--column") != std::string::npos ? "--column=" : "--property=";
    std::error_code ec;
    fs::remove(help, ec);
  }
  return option;
}

}  // namespace

double wrapped_deg(double deg) { return deg - 360.0 * std::floor((deg + 180.0) / 360.0); }

double Series::at(double time) const {
  if (t.empty()) return NAN;
  if (time <= t.front()) return x.front();
  if (time >= t.back()) return x.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return x[i - 1] + f * (x[i] - x[i - 1]);
}

Series series(const CsvTable& table, const std::string& property, const std::string& who, bool is_heading) {
  const int c = find_column(table, property);
  if (c < 0) throw std::runtime_error(who + " output has no column " + property);
  Series s;
  for (const auto& row : table.rows) {
    double v = row[static_cast<std::size_t>(c)];
    if (is_heading && !s.x.empty()) v = s.x.back() + wrapped_deg(v - s.x.back());
    if (!s.t.empty() && row[0] <= s.t.back()) {
      s.x.back() = v;
      continue;
    }
    s.t.push_back(row[0]);
    s.x.push_back(v);
  }
  return s;
}

CompareRoot::CompareRoot(const std::string& prefix, const std::string& aircraft) : dir_(prefix) {
  const fs::path data = test_paths::source_dir() / "data";
  for (const char* sub : {"engine", "systems"}) {
    if (fs::exists(data / sub)) fs::create_directory_symlink(data / sub, dir_.path / sub);
  }
  const fs::path out = dir_.path / "aircraft" / aircraft;
  fs::create_directories(out);
  for (const auto& f : fs::directory_iterator(data / "aircraft" / aircraft)) {
    if (f.is_directory()) fs::create_directory_symlink(f.path(), out / f.path().filename());
    else fs::create_symlink(f.path(), out / f.path().filename());
  }
}

void CompareRoot::add_aircraft_variant(const std::string& from, const std::string& name,
                                       const std::string& aircraft_text) const {
  const fs::path source = test_paths::source_dir() / "data" / "aircraft" / from;
  const fs::path out = dir_.path / "aircraft" / name;
  fs::create_directories(out);
  for (const auto& f : fs::directory_iterator(source)) {
    if (f.path().filename() == from + ".xml") continue;
    if (f.is_directory()) fs::create_directory_symlink(f.path(), out / f.path().filename());
    else fs::create_symlink(f.path(), out / f.path().filename());
  }
  write("aircraft/" + name + "/" + name + ".xml", aircraft_text);
}

std::pair<CsvTable, CsvTable> CompareRoot::fly(const fs::path& jsbsim, const fs::path& avsim_fdm, const std::string& name,
                                               const std::string& script_text,
                                               const std::vector<std::string>& properties, double rate_hz) const {
  const fs::path script = write("scripts/" + name + ".xml", script_text);
  std::ostringstream directive;
  directive << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << name << ".csv\" type=\"CSV\" rate=\"" << rate_hz
            << "\">\n";
  for (const std::string& p : properties) directive << "  <property> " << p << " </property>\n";
  directive << "</output>\n";
  const fs::path directive_file = write("directive_" + name + ".xml", directive.str());
  const fs::path jsb_log = path() / ("jsbsim_" + name + ".log");
  const fs::path jsb_csv = path() / ("jsbsim_" + name + ".csv");
  const std::string jsb_cmd = quoted(jsbsim) + " --root=" + quoted(path()) + " --script=" + quoted(script) +
                              " --logdirectivefile=" + quoted(directive_file) + " > " + quoted(jsb_log) + " 2>&1";
  if (run_command(jsb_cmd) != 0 || !fs::is_regular_file(jsb_csv)) {
    throw std::runtime_error("JSBSim failed: " + jsb_cmd + "\n" + tail_of(jsb_log, 1500));
  }
  const fs::path our_csv = path() / ("avsim_" + name + ".csv");
  const fs::path our_log = path() / ("avsim_" + name + ".log");
  std::ostringstream rate;
  rate << rate_hz;
  std::string our_cmd = quoted(avsim_fdm) + " --root=" + quoted(path()) + " --script=" + quoted(script) +
                        " --rate=" + rate.str() + " --csv=" + quoted(our_csv);
  const std::string column = column_option(avsim_fdm);
  for (const std::string& p : properties) our_cmd += " " + column + p;
  our_cmd += " > " + quoted(our_log) + " 2>&1";
  if (run_command(our_cmd) != 0 || !fs::is_regular_file(our_csv)) {
    throw std::runtime_error("avsim-fdm failed: " + our_cmd + "\n" + tail_of(our_log, 1500));
  }
  return {read_csv(jsb_csv), read_csv(our_csv)};
}

}  // namespace conformance::scripted
