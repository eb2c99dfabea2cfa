// See jsbsim_runner.hpp.
#include "jsbsim_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace conformance {

double Series::at(double time) const {
  if (t.empty()) return NAN;
  if (time <= t.front()) return x.front();
  if (time >= t.back()) return x.back();
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return x[i - 1] + f * (x[i] - x[i - 1]);
}

double Metric::ratio() const { return scale > 0 && std::isfinite(error) ? error / scale : INFINITY; }

Metric compare(const Series& ref, const Series& ours, const Quantity& q, double start_s) {
  Metric m;
  // a series that does not cover JSBSim's time span can never pass
  if (ref.t.empty() || ours.t.empty() || ours.t.back() < ref.t.back() - 1e-6) {
    m.error = INFINITY;
    m.at_s = ours.t.empty() ? 0.0 : ours.t.back();
    return m;
  }
  const double ref0 = ref.at(start_s);
  const double ours0 = ours.at(start_s);
  const double turn = q.is_heading ? 360.0 * std::round((ours0 - ref0) / 360.0) : 0.0;
  double excursion = 0.0;
  for (std::size_t i = 0; i < ref.t.size(); ++i) {
    if (ref.t[i] < start_s) continue;
    excursion = std::max(excursion, std::fabs(ref.x[i] - ref0));
    const double e = std::fabs(ours.at(ref.t[i]) - turn - ref.x[i]);
    if (!(e <= m.error)) {  // (a NaN is the largest error)
      m.error = std::isnan(e) ? INFINITY : e;
      m.at_s = ref.t[i];
    }
  }
  m.scale = q.floor > 0 ? std::max(excursion, q.floor) : std::fabs(ref0);
  return m;
}

namespace {

// Column whose name is `property` or ends in "/property" (JSBSim writes /fdm/jsbsim/<name>).
int find_column(const CsvTable& table, const std::string& property) {
  for (std::size_t i = 0; i < table.names.size(); ++i) {
    const std::string& n = table.names[i];
    if (n == property || (n.size() > property.size() &&
                          n.compare(n.size() - property.size(), property.size(), property) == 0 &&
                          n[n.size() - property.size() - 1] == '/')) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// (quoted(), tail_of(): jsbsim_reference.hpp)

}  // namespace

Series series_of(const CsvTable& table, const Quantity& q, const std::string& who) {
  const int c = find_column(table, q.property);
  if (c < 0) throw std::runtime_error(who + " output has no column " + q.property);
  Series s;
  double offset = 0.0;
  for (const auto& row : table.rows) {
    double v = row[static_cast<std::size_t>(c)];
    if (q.is_heading && !s.x.empty()) {
      v += offset;
      const double jump = v - s.x.back();
      if (jump > 180.0) offset -= 360.0, v -= 360.0;
      else if (jump < -180.0) offset += 360.0, v += 360.0;
    }
    // a row repeated at one time (written before and after a trim): the later one
    if (!s.t.empty() && row[0] <= s.t.back()) {
      s.x.back() = v;
      continue;
    }
    s.t.push_back(row[0]);
    s.x.push_back(v);
  }
  return s;
}

Series Flight::series(const Quantity& q, bool reference) const {
  return series_of(reference ? jsbsim : avsim, q, reference ? "JSBSim" : "avsim-fdm");
}

Flight fly_both(const fs::path& jsbsim, const fs::path& avsim_fdm, const fs::path& data_root,
                const fs::path& work_dir, const std::string& script,
                const std::vector<std::string>& properties) {
  Flight f;
  const fs::path root = work_dir / "root";
  if (!fs::exists(root)) {
    fs::create_directories(root);
    for (const char* sub : {"aircraft", "engine", "systems", "scripts"}) {
      if (fs::exists(data_root / sub)) fs::create_directory_symlink(data_root / sub, root / sub);
    }
  }
  const fs::path directive = work_dir / ("output_" + script + ".xml");
  {
    std::ofstream out(directive);
    out << "<?xml version=\"1.0\"?>\n<output name=\"jsbsim_" << script << ".csv\" type=\"CSV\" rate=\"10\">\n";
    for (const std::string& p : properties) out << "  <property> " << p << " </property>\n";
    out << "</output>\n";
  }
  const fs::path jsb_csv = root / ("jsbsim_" + script + ".csv");
  const fs::path jsb_log = work_dir / ("jsbsim_" + script + ".log");
  const std::string jsb_cmd = quoted(jsbsim) + " --root=" + quoted(root) + " --script=" +
                              quoted(root / "scripts" / (script + ".xml")) + " --logdirectivefile=" +
                              quoted(directive) + " > " + quoted(jsb_log) + " 2>&1";
  const int jrc = run_command(jsb_cmd);
  if (jrc != 0 || !fs::is_regular_file(jsb_csv)) {
    f.error = script + ": JSBSim failed (exit " + std::to_string(jrc) + "): " + jsb_cmd + "\n" + tail_of(jsb_log, 1500);
    return f;
  }
  const fs::path our_csv = work_dir / ("avsim_" + script + ".csv");
  const fs::path our_log = work_dir / ("avsim_" + script + ".log");
  std::string our_cmd = quoted(avsim_fdm) + " --root=" + quoted(data_root) + " --script=" +
                        quoted(data_root / "scripts" / (script + ".xml")) + " --rate=10 --csv=" + quoted(our_csv);
  for (const std::string& p : properties) our_cmd += " --column=" + p;
  our_cmd += " > " + quoted(our_log) + " 2>&1";
  const int orc = run_command(our_cmd);
  if (orc != 0 || !fs::is_regular_file(our_csv)) {
    f.error = script + ": avsim-fdm failed (exit " + std::to_string(orc) + "): " + our_cmd + "\n" + tail_of(our_log, 1500);
    return f;
  }
  f.jsbsim = read_csv(jsb_csv);
  f.avsim = read_csv(our_csv);
  return f;
}

}  // namespace conformance
