// JSBSim's Milspec (Dryden, MIL-F-8785C) turbulence switched on by a script
// (atmosphere/turb-type 3, turbulence/milspec/severity 4 "moderate", windspeed_at_20ft_AGL-fps
// 50) with a steady wind from the south-west, flown by avsim-fdm and the reference JSBSim from
// the same files: our light aircraft at 4000 ft at the equator, 300 s. The random sequences
// cannot be matched sample by sample, so the statistics of atmosphere/turb-{north,east,down}-fps
// over 20..300 s are compared (each program's aircraft wanders by a few hundred feet, in the
// curves' region above 2000 ft, where sigma is 10.3..10.6 ft/s):
//  - the standard deviation of each component within 30 % of JSBSim's, and within 30 % of
//    MIL-F-8785C's 10.5 ft/s;
//  - the correlation after 1 s within 0.1 of JSBSim's (0.81..0.86: L = 1750 ft at 177 ft/s gives
//    exp(-1 s / 9.9 s) = 0.90 for u, exp(-2 / 9.9) = 0.82 for v and w);
//  - atmosphere/psiw-rad = pi/4 in both (the wind blows towards the north-east), the mean of each
//    component within 8 ft/s of 0 and the roll-rate turbulence's deviation within 30 %.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "compare_run.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace scripted = conformance::scripted;

namespace {

const char* const kEquatorInit =
    "<?xml version=\"1.0\"?>\n<initialize name=\"turbulence_equator\" version=\"1.0\">\n"
    "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
    "  <altitude unit=\"FT\">4000.0</altitude>\n  <vt unit=\"KTS\">105.0</vt>\n"
    "  <psi unit=\"DEG\">0.0</psi>\n  <theta unit=\"DEG\">0.0</theta>\n  <phi unit=\"DEG\">0.0</phi>\n"
    "  <beta unit=\"DEG\">0.0</beta>\n  <gamma unit=\"DEG\">0.0</gamma>\n  <running>-1</running>\n"
    "</initialize>\n";

const char* const kScript =
    "<?xml version=\"1.0\"?>\n<runscript name=\"milspec turbulence\">\n"
    "  <use aircraft=\"light_aircraft\" initialize=\"turbulence_equator\"/>\n"
    "  <run start=\"0.0\" end=\"300.0\" dt=\"0.00833333333\">\n"
    "    <event name=\"Trim\">\n      <condition>simulation/sim-time-sec ge 0.0</condition>\n"
    "      <set name=\"fcs/mixture-cmd-norm\" value=\"1\"/>\n"
    "      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n    </event>\n"
    "    <event name=\"Turbulence\">\n      <condition>simulation/sim-time-sec ge 1.0</condition>\n"
    "      <set name=\"atmosphere/turb-type\" value=\"3\"/>\n"
    "      <set name=\"atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps\" value=\"50\"/>\n"
    "      <set name=\"atmosphere/turbulence/milspec/severity\" value=\"4\"/>\n"
    "      <set name=\"atmosphere/wind-north-fps\" value=\"10\"/>\n"
    "      <set name=\"atmosphere/wind-east-fps\" value=\"10\"/>\n    </event>\n"
    "  </run>\n</runscript>\n";

struct Stats {
  double mean = 0.0, sigma = 0.0, correlation_1s = 0.0;
};

Stats stats(const scripted::Series& s, double from_s) {
  std::vector<double> x;
  double dt = 0.0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < from_s) continue;
    if (x.size() == 1) dt = s.t[i] - s.t[i - 1];
    x.push_back(s.x[i]);
  }
  Stats out;
  if (x.size() < 100 || !(dt > 0.0)) return out;
  for (double v : x) out.mean += v;
  out.mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - out.mean) * (v - out.mean);
  var /= static_cast<double>(x.size());
  out.sigma = std::sqrt(var);
  const std::size_t lag = static_cast<std::size_t>(std::lround(1.0 / dt));
  double c = 0.0;
  for (std::size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - out.mean) * (x[i + lag] - out.mean);
  out.correlation_1s = c / static_cast<double>(x.size() - lag) / var;
  return out;
}

}  // namespace

TEST_CASE("Milspec turbulence switched on by a script: avsim-fdm's statistics agree with the reference "
          "JSBSim's and with MIL-F-8785C",
          "[conformance][jsbsim][turbulence]") {
  const auto jsbsim = scripted::reference_jsbsim();
  if (!jsbsim) {
    if (scripted::running_in_ci()) FAIL("CI=true and no reference JSBSim binary (AVSIM_REFERENCE_JSBSIM)");
    WARN("SKIPPED: no reference JSBSim binary (set AVSIM_REFERENCE_JSBSIM or run scripts/install-deps)");
    return;
  }
  const fs::path avsim_fdm = test_paths::binary_dir() / "apps/avsim-fdm/avsim-fdm";
  if (!fs::is_regular_file(avsim_fdm)) FAIL("avsim-fdm is not built: " << avsim_fdm.string());
  const scripted::CompareRoot root("avsim_turbulence_compare", "light_aircraft");
  root.write("aircraft/light_aircraft/turbulence_equator.xml", kEquatorInit);
  const std::vector<std::string> properties = {"atmosphere/turb-north-fps", "atmosphere/turb-east-fps",
                                               "atmosphere/turb-down-fps", "atmosphere/p-turb-rad_sec",
                                               "atmosphere/psiw-rad"};
  const auto [jsb, ours] = root.fly(*jsbsim, avsim_fdm, "milspec", kScript, properties, 40.0);
  std::ostringstream report;
  report << std::setprecision(4) << "Milspec turbulence statistics over 20..300 s (JSBSim / avsim-fdm):\n";
  for (std::size_t i = 0; i < 4; ++i) {
    const Stats j = stats(scripted::series(jsb, properties[i], "JSBSim"), 20.0);
    const Stats o = stats(scripted::series(ours, properties[i], "avsim-fdm"), 20.0);
    report << "  " << properties[i] << ": mean " << j.mean << " / " << o.mean << ", sigma " << j.sigma << " / "
           << o.sigma << ", correlation after 1 s " << j.correlation_1s << " / " << o.correlation_1s << "\n";
    INFO(properties[i] << ": JSBSim mean " << j.mean << " sigma " << j.sigma << " rho(1 s) " << j.correlation_1s
                       << "; ours mean " << o.mean << " sigma " << o.sigma << " rho(1 s) " << o.correlation_1s);
    REQUIRE(std::isfinite(o.sigma));
    REQUIRE(j.sigma > 0.0);
    CHECK(o.sigma == Approx(j.sigma).epsilon(0.30));
    if (i < 3) {
      CHECK(o.sigma == Approx(10.5).epsilon(0.30));
      CHECK(j.sigma == Approx(10.5).epsilon(0.30));
      CHECK(std::fabs(o.mean) < 8.0);
      CHECK(o.correlation_1s == Approx(j.correlation_1s).margin(0.1));
    }
  }
  CHECK(scripted::series(ours, "atmosphere/psiw-rad", "avsim-fdm").x.back() ==
        Approx(std::numbers::pi / 4).epsilon(1e-9));
  CHECK(scripted::series(jsb, "atmosphere/psiw-rad", "JSBSim").x.back() ==
        Approx(std::numbers::pi / 4).epsilon(1e-9));
  WARN(report.str());
}
