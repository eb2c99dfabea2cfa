// Flying one of our aircraft from a script the test writes, in avsim-fdm and in the reference
// JSBSim, from the same files: a scratch JSBSim root (engine/ and systems/ links to data/,
// aircraft/<name>/ a folder of links to data/'s files, plus what the test adds), and the two
// programs' CSV outputs as time series. Used by the gust, turbulence and atmosphere-input
// comparisons (namespace conformance::scripted).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "csv_table.hpp"
#include "test_paths.hpp"

namespace conformance::scripted {

// $AVSIM_REFERENCE_JSBSIM, else <source>/build/reference/usr/games/JSBSim (as
// scripts/install-deps fetches it), else <build>/reference/usr/games/JSBSim; nullopt if none is a
// file.
std::optional<std::filesystem::path> reference_jsbsim();

// True when the environment says the tests run in CI (CI=true): a test that needs the reference
// binary then FAILs without it instead of reporting SKIPPED.
bool running_in_ci();

// '<path>' for a shell command line.
std::string quoted(const std::filesystem::path& p);

// `deg` wrapped into [-180, 180).
double wrapped_deg(double deg);

// A column by time (a repeated time keeps its later row), linear between rows.
struct Series {
  std::vector<double> t, x;
  double at(double time) const;
};

// Column `property` of `table` (JSBSim names its columns /fdm/jsbsim/<property>); a heading is
// unwrapped (no jump over 180 deg between rows). Throws std::runtime_error naming `who` if the
// column is missing.
Series series(const CsvTable& table, const std::string& property, const std::string& who, bool is_heading = false);

// A scratch JSBSim root for data/'s aircraft `aircraft`.
class CompareRoot {
 public:
  CompareRoot(const std::string& prefix, const std::string& aircraft);
  // Writes `text` to <root>/`relative` (e.g. "aircraft/light_aircraft/my_init.xml").
  std::filesystem::path write(const std::filesystem::path& relative, const std::string& text) const {
    return dir_.write(relative, text);
  }
  const std::filesystem::path& path() const { return dir_.path; }
  // Adds aircraft/`name`/: links to data/aircraft/`from`/'s files, but for `from`.xml, written as
  // `name`.xml with the text `aircraft_text`.
  void add_aircraft_variant(const std::string& from, const std::string& name, const std::string& aircraft_text) const;

  // Runs scripts/<name>.xml (written from `script_text`) in JSBSim (`jsbsim`) and avsim-fdm
  // (`avsim_fdm`), both writing `properties` at `rate_hz`. Returns {JSBSim's table, ours};
  // throws std::runtime_error with the command and the end of its log if a program fails.
  std::pair<CsvTable, CsvTable> fly(const std::filesystem::path& jsbsim, const std::filesystem::path& avsim_fdm,
                                    const std::string& name, const std::string& script_text,
                                    const std::vector<std::string>& properties, double rate_hz) const;

 private:
  test_paths::ScratchDir dir_;
};

}  // namespace conformance::scripted
