// Flies one run script in avsim-fdm and in the reference JSBSim from the same files and compares
// the two trajectories: the machinery of the comparison tests (jsbsim_turbine_compare_test.cpp;
// the same method as jsbsim_compare_test.cpp's, see its header for the metrics).
//
//   auto jsbsim = conformance::reference_jsbsim();           // nullopt: skip (FAIL with CI=true)
//   conformance::Flight f = conformance::fly_both(*jsbsim, avsim_fdm, data_root, work_dir,
//                                                 "jet_target_drone_cruise", properties);
//   conformance::Metric m = conformance::compare(f.series(q, true), f.series(q, false), q);
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "jsbsim_reference.hpp"

namespace conformance {

// (reference_jsbsim(): jsbsim_reference.hpp)

// One compared quantity: a property, whether it is a heading (unwrapped), the floor of its
// scale (0: the scale is |value at the start|) and the tolerance (max error / scale).
struct Quantity {
  std::string label;
  std::string property;
  bool is_heading = false;
  double floor = 0.0;
  double tolerance = 0.1;
};

// A series by time, headings unwrapped; at() interpolates linearly (held at the ends).
struct Series {
  std::vector<double> t, x;
  double at(double time) const;
};

struct Metric {
  double error = 0.0;  // max |ours - JSBSim|
  double at_s = 0.0;
  double scale = 0.0;  // what the error is divided by
  double ratio() const;
};

// Max |ours - ref| over ref's times >= start_s, and the scale: max(excursion of ref from its
// value at start_s, q.floor), or |ref(start_s)| when q.floor is 0.
Metric compare(const Series& ref, const Series& ours, const Quantity& q, double start_s);

// Column `q.property` of `table` (or a column ending in "/<property>", as JSBSim writes
// /fdm/jsbsim/<name>) as a series by time, headings unwrapped, a row repeated at one time (written
// before and after a trim) replaced by the later one. Throws std::runtime_error naming `who` when
// the table has no such column.
Series series_of(const CsvTable& table, const Quantity& q, const std::string& who);

// Both programs' CSV outputs of one script (10 Hz).
struct Flight {
  CsvTable jsbsim, avsim;
  std::string error;  // non-empty: a program failed (what, with the tail of its log)
  Series series(const Quantity& q, bool reference) const;
};

// Runs `script` (data_root/scripts/<script>.xml) in both programs, logging `properties` at 10 Hz.
// JSBSim runs on a root of links to data_root's folders made in work_dir (it writes its output
// there).
Flight fly_both(const std::filesystem::path& jsbsim, const std::filesystem::path& avsim_fdm,
                const std::filesystem::path& data_root, const std::filesystem::path& work_dir,
                const std::string& script, const std::vector<std::string>& properties);

}  // namespace conformance
