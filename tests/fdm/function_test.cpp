// Tests for the JSBSim <function> / <table> compiler (libfdm/src/math/function_compiler.cpp, function.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"
#include "math/function.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

using fdm::internal::compile_function;
using fdm::internal::compile_table;
using fdm::internal::compile_value_or_property;
using fdm::internal::CompileOptions;
using fdm::internal::Function;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Holds the document so elements stay valid, a catalog and a value array.
struct Env {
  fdm::PropertyCatalog catalog;
  std::vector<double> values;
  fdm::xml::Document doc;

  Function compile(const std::string& xml, const CompileOptions& options = {}) {
    doc = fdm::xml::load_string(xml, "test.xml");
    Function f = compile_function(doc.root(), catalog, options);
    values.resize(catalog.size(), 0.0);
    return f;
  }
  void set(const std::string& name, double v) {
    const fdm::PropertyIndex i = catalog.intern(name);
    values.resize(catalog.size(), 0.0);
    values[static_cast<std::size_t>(i)] = v;
  }
  double eval(const Function& f, fdm::internal::Rng* rng = nullptr) {
    values.resize(catalog.size(), 0.0);
    return f.evaluate(values.data(), rng);
  }
};

// Compiles `xml` in a fresh environment and returns what it throws (empty if nothing).
std::string error_of(const std::string& xml, const CompileOptions& options = {}) {
  Env env;
  try {
    env.compile(xml, options);
  } catch (const fdm::XmlError& e) {
    return e.what();
  }
  return {};
}

std::string op_xml(const std::string& op, const std::vector<double>& args, bool as_properties) {
  std::string s = "<" + op + ">";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (as_properties) s += "<p>test/a" + std::to_string(i) + "</p>";
    else {
      std::ostringstream v;
      v.precision(17);
      v << args[i];
      s += "<v>" + v.str() + "</v>";
    }
  }
  return s + "</" + op + ">";
}

struct OpCase {
  const char* op;
  std::vector<double> args;
  double expected;
};

}  // namespace

TEST_CASE("every operation gives the JSBSim result, folded and at run time (rel 1e-12)",
          "[fdm][function]") {
  const std::vector<OpCase> cases = {
      {"sum", {1.5, 2.25, -0.5}, 3.25},
      {"sum", {4.0}, 4.0},
      {"difference", {10.0, 3.0, 2.5}, 4.5},
      {"product", {2.0, -3.0, 0.5}, -3.0},
      {"quotient", {7.0, 2.0}, 3.5},
      {"quotient", {1.0, 0.0}, HUGE_VAL},
      {"pow", {2.0, 10.0}, 1024.0},
      {"pow", {9.0, 0.5}, 3.0},
      {"sqrt", {6.25}, 2.5},
      {"abs", {-4.5}, 4.5},
      {"sin", {0.5}, std::sin(0.5)},
      {"cos", {0.5}, std::cos(0.5)},
      {"tan", {0.5}, std::tan(0.5)},
      {"asin", {0.5}, kPi / 6.0},
      {"acos", {0.5}, kPi / 3.0},
      {"asin", {1.5}, kPi / 2.0},  // clamped to the domain
      {"atan", {1.0}, kPi / 4.0},
      {"atan2", {1.0, -1.0}, 3.0 * kPi / 4.0},
      {"exp", {1.0}, std::exp(1.0)},
      {"log2", {8.0}, 3.0},
      {"ln", {std::exp(2.0)}, 2.0},
      {"log10", {1000.0}, 3.0},
      {"ln", {0.0}, -HUGE_VAL},  // JSBSim: -HUGE_VAL for x <= 0
      {"log10", {-1.0}, -HUGE_VAL},
      {"log2", {-8.0}, -HUGE_VAL},
      {"min", {3.0, -2.0, 5.0}, -2.0},
      {"max", {3.0, -2.0, 5.0}, 5.0},
      {"avg", {1.0, 2.0, 6.0}, 3.0},
      {"fraction", {3.75}, 0.75},
      {"fraction", {-3.75}, -0.75},
      {"integer", {3.75}, 3.0},
      {"integer", {-3.75}, -3.0},
      {"mod", {7.9, 3.2}, 1.0},
      {"mod", {-7.0, 3.0}, -1.0},
      {"mod", {5.0, 0.5}, 0.0},  // divisor's integer part 0: defined as 0
      {"fmod", {7.5, 2.0}, 1.5},
      {"roundmultiple", {7.4, 2.0}, 8.0},
      {"floor", {-1.5}, -2.0},
      {"ceil", {-1.5}, -1.0},
      {"sign", {-0.1}, -1.0},
      {"sign", {0.0}, 1.0},
      {"sign", {2.0}, 1.0},
      {"toradians", {180.0}, kPi},
      {"todegrees", {kPi / 2.0}, 90.0},
      {"lt", {1.0, 2.0}, 1.0},
      {"lt", {2.0, 2.0}, 0.0},
      {"le", {2.0, 2.0}, 1.0},
      {"le", {3.0, 2.0}, 0.0},
      {"gt", {3.0, 2.0}, 1.0},
      {"gt", {2.0, 2.0}, 0.0},
      {"ge", {2.0, 2.0}, 1.0},
      {"ge", {1.0, 2.0}, 0.0},
      {"eq", {2.0, 2.0}, 1.0},
      {"eq", {2.0, 2.5}, 0.0},
      {"nq", {2.0, 2.5}, 1.0},
      {"nq", {2.0, 2.0}, 0.0},
      {"and", {1.0, 2.0, -1.0}, 1.0},
      {"and", {1.0, 0.0, 1.0}, 0.0},
      {"or", {0.0, 0.0, 3.0}, 1.0},
      {"or", {0.0, 0.0}, 0.0},
      {"not", {0.0}, 1.0},
      {"not", {0.5}, 0.0},
      {"not", {1e-12}, 1.0},  // below 1e-9 reads as false, as in JSBSim
      {"and", {1.0, 1e-12}, 0.0},
      {"or", {1e-12, -1e-10}, 0.0},
      {"ifthen", {1e-12, 10.0, 20.0}, 20.0},
      {"ifthen", {-1.0, 10.0, 20.0}, 10.0},
      {"ifthen", {1.0, 10.0, 20.0}, 10.0},
      {"ifthen", {0.0, 10.0, 20.0}, 20.0},
      {"ifthen", {0.0, 10.0}, 0.0},  // no else: 0
      {"ifthen", {2.0, 10.0}, 10.0},
      {"switch", {0.0, 10.0, 20.0, 30.0}, 10.0},
      {"switch", {1.0, 10.0, 20.0, 30.0}, 20.0},
      {"switch", {1.6, 10.0, 20.0, 30.0}, 30.0},  // rounded to the nearest index
      {"switch", {7.0, 10.0, 20.0, 30.0}, 30.0},  // clamped to the last
      {"interpolate1d", {0.4, 0.0, 0.25, 0.8, 0.5, 0.9, 0.6}, 0.375},
      {"interpolate1d", {1.5, 0.0, 0.25, 0.8, 0.5, 0.9, 0.6}, 0.6},
      {"interpolate1d", {-1.0, 0.0, 0.25, 0.8, 0.5, 0.9, 0.6}, 0.25},
      {"interpolate1d", {0.85, 0.0, 0.25, 0.8, 0.5, 0.9, 0.6}, 0.55},
  };
  for (const OpCase& c : cases) {
    for (bool as_properties : {false, true}) {
      Env env;
      const std::string xml = op_xml(c.op, c.args, as_properties);
      INFO(xml);
      const Function f = env.compile(xml);
      for (std::size_t i = 0; i < c.args.size() && as_properties; ++i) {
        env.set("test/a" + std::to_string(i), c.args[i]);
      }
      CHECK(f.is_constant() == !as_properties);
      const double got = env.eval(f);
      if (std::isinf(c.expected)) {
        CHECK(got == c.expected);
      } else {
        CHECK(got == Approx(c.expected).epsilon(1e-12).margin(1e-15));
      }
    }
  }
}

TEST_CASE("constant sub-expressions are folded to one node", "[fdm][function]") {
  Env env;
  const Function f = env.compile(
      "<function><product><v>2</v><sum><v>1</v><v>3</v></sum><pi/></product></function>");
  CHECK(f.is_constant());
  CHECK(f.size() == 1);
  CHECK(env.eval(f) == Approx(8.0 * kPi).epsilon(1e-15));
  const Function g = env.compile(
      "<product><p>aero/qbar-psf</p><sum><v>1</v><v>3</v></sum></product>");
  CHECK_FALSE(g.is_constant());
  CHECK(g.size() == 2);  // property, then the folded constant multiplied into it
  env.set("aero/qbar-psf", 12.5);
  CHECK(env.eval(g) == 50.0);
}

TEST_CASE("properties: negation, '#' index, canonical names, inputs()", "[fdm][function]") {
  Env env;
  CompileOptions opt;
  opt.hash_index = 2;
  const Function f = env.compile(
      "<sum><p>-fcs/elevator-pos-rad</p><property> propulsion/engine[#]/thrust-lbs </property>"
      "<p>/aero/alpha-rad</p></sum>",
      opt);
  env.set("fcs/elevator-pos-rad", 0.25);
  env.set("propulsion/engine[2]/thrust-lbs", 100.0);
  env.set("aero/alpha-rad", 0.125);
  CHECK(env.eval(f) == Approx(100.0 - 0.25 + 0.125).epsilon(1e-15));
  REQUIRE(f.inputs().size() == 3);
  CHECK(f.inputs()[0] == fdm::index(fdm::CoreProperty::AeroAlphaRad));
  CHECK(env.catalog.find("propulsion/engine[2]/thrust-lbs") != fdm::kNoProperty);
  // engine[0] and engine are one node
  const Function g = env.compile("<p>propulsion/engine[0]/thrust-lbs</p>");
  env.set("propulsion/engine/thrust-lbs", 42.0);
  CHECK(env.eval(g) == 42.0);
}

TEST_CASE("function name declares an output property", "[fdm][function]") {
  Env env;
  const Function f = env.compile(
      "<function name=\"aero/coefficient/CLalpha\">\n"
      "  <description>lift due to alpha</description>\n"
      "  <product><p>aero/qbar-psf</p><p>aero/alpha-rad</p><v>5.2</v></product>\n"
      "</function>");
  REQUIRE(f.output() != fdm::kNoProperty);
  CHECK(env.catalog.name(f.output()) == "aero/coefficient/CLalpha");
  env.set("aero/qbar-psf", 10.0);
  env.set("aero/alpha-rad", 0.1);
  CHECK(env.eval(f) == Approx(5.2).epsilon(1e-14));
  CompileOptions opt;
  opt.hash_index = 1;
  const Function g =
      env.compile("<function name=\"propulsion/engine[#]/x\"><v>3</v></function>", opt);
  CHECK(env.catalog.name(g.output()) == "propulsion/engine[1]/x");
  CHECK(Function().output() == fdm::kNoProperty);
  CHECK(Function().evaluate(nullptr) == 0.0);
}

TEST_CASE("nested functions and operations evaluate as written", "[fdm][function]") {
  Env env;
  // CL = qbar * S * (CL0 + CLa * alpha) with a nested function wrapper and ifthen on a flag.
  const Function f = env.compile(R"(
<function name="aero/force/lift">
  <product>
    <p>aero/qbar-psf</p>
    <v>16.2</v>
    <function>
      <sum>
        <v>0.25</v>
        <product><v>4.8</v><p>aero/alpha-rad</p></product>
        <ifthen>
          <gt><p>fcs/flap-pos-deg</p><v>5</v></gt>
          <quotient><p>fcs/flap-pos-deg</p><v>100</v></quotient>
          <v>0</v>
        </ifthen>
      </sum>
    </function>
  </product>
</function>)");
  env.set("aero/qbar-psf", 50.0);
  env.set("aero/alpha-rad", 0.05);
  env.set("fcs/flap-pos-deg", 0.0);
  CHECK(env.eval(f) == Approx(50.0 * 16.2 * (0.25 + 4.8 * 0.05)).epsilon(1e-14));
  env.set("fcs/flap-pos-deg", 20.0);
  CHECK(env.eval(f) == Approx(50.0 * 16.2 * (0.25 + 4.8 * 0.05 + 0.2)).epsilon(1e-14));
}

TEST_CASE("ifthen evaluates only the branch taken", "[fdm][function]") {
  Env env;
  const Function f = env.compile("<ifthen><p>c</p><v>7</v><sum><random/><v>1</v></sum></ifthen>");
  fdm::internal::Rng rng;
  const auto state = rng.state;
  env.set("c", 1.0);
  CHECK(env.eval(f, &rng) == 7.0);
  CHECK(rng.state == state);  // the random branch did not run
  env.set("c", 0.0);
  const double v = env.eval(f, &rng);
  CHECK(rng.state != state);
  CHECK(v != 1.0);
  // A constant condition keeps one branch only.
  const Function g = env.compile("<ifthen><v>0</v><p>x</p><v>3</v></ifthen>");
  CHECK(g.is_constant());
  CHECK(env.eval(g) == 3.0);
}

TEST_CASE("random is gaussian(0,1), urandom uniform in [-1,1] (10000 draws, tol 0.05)",
          "[fdm][function]") {
  Env env;
  const Function r = env.compile("<random/>");
  const Function u = env.compile("<urandom/>");
  CHECK_FALSE(r.is_constant());
  CHECK_FALSE(u.is_constant());
  CHECK(env.eval(r) == 0.0);  // no generator
  fdm::internal::Rng rng;
  const int n = 10000;
  double sr = 0, srr = 0, su = 0, umin = 1, umax = -1;
  for (int i = 0; i < n; ++i) {
    const double a = env.eval(r, &rng);
    sr += a;
    srr += a * a;
    const double b = env.eval(u, &rng);
    su += b;
    umin = std::min(umin, b);
    umax = std::max(umax, b);
  }
  const double mean = sr / n;
  CHECK(std::abs(mean) < 0.05);
  CHECK(std::sqrt(srr / n - mean * mean) == Approx(1.0).margin(0.05));
  CHECK(std::abs(su / n) < 0.05);
  CHECK(umin >= -1.0);
  CHECK(umax <= 1.0);
  CHECK(umin < -0.99);
  CHECK(umax > 0.99);
  // Attributes shift and scale the distributions.
  const Function r2 = env.compile("<random seed=\"1234\" mean=\"5\" stddev=\"2\"/>");
  const Function u2 = env.compile("<urandom lower=\"10\" upper=\"12\"/>");
  double s2 = 0, s22 = 0, su2 = 0, u2min = 100, u2max = -100;
  for (int i = 0; i < n; ++i) {
    const double a = env.eval(r2, &rng);
    s2 += a;
    s22 += a * a;
    const double b = env.eval(u2, &rng);
    su2 += b;
    u2min = std::min(u2min, b);
    u2max = std::max(u2max, b);
  }
  const double mean2 = s2 / n;
  CHECK(mean2 == Approx(5.0).margin(0.1));
  CHECK(std::sqrt(s22 / n - mean2 * mean2) == Approx(2.0).margin(0.1));
  CHECK(su2 / n == Approx(11.0).margin(0.05));
  CHECK(u2min >= 10.0);
  CHECK(u2max <= 12.0);
}

TEST_CASE("1-D table: interior, breakpoints, clamped ends (rel 1e-14)", "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<table name="aero/coefficient/CD0">
    <independentVar lookup="row">aero/alpha-rad</independentVar>
    <tableData>
      -0.2   0.050
       0.0   0.020
       0.1   0.025
       0.3   0.090
    </tableData>
  </table>)");
  CHECK(env.catalog.name(f.output()) == "aero/coefficient/CD0");
  auto at = [&](double alpha) {
    env.set("aero/alpha-rad", alpha);
    return env.eval(f);
  };
  CHECK(at(-0.2) == 0.050);
  CHECK(at(0.0) == 0.020);
  CHECK(at(0.1) == 0.025);
  CHECK(at(0.3) == 0.090);
  CHECK(at(-0.1) == Approx(0.035).epsilon(1e-14));
  CHECK(at(0.2) == Approx(0.0575).epsilon(1e-14));
  CHECK(at(0.05) == Approx(0.0225).epsilon(1e-14));
  CHECK(at(-5.0) == 0.050);
  CHECK(at(5.0) == 0.090);
}

TEST_CASE("1-D table with many rows uses the binary search correctly", "[fdm][function][table]") {
  std::string xml = "<table><independentVar>x</independentVar><tableData>\n";
  for (int i = 0; i <= 40; ++i) {
    xml += std::to_string(i * 0.5) + " " + std::to_string(i * i) + "\n";  // y = (2x)^2 at nodes
  }
  xml += "</tableData></table>";
  Env env;
  const Function f = env.compile(xml);
  for (int i = 0; i < 40; ++i) {
    const double x = i * 0.5 + 0.125;  // quarter of the way into interval i
    env.set("x", x);
    const double expected = i * i + 0.25 * ((i + 1) * (i + 1) - i * i);
    CHECK(env.eval(f) == Approx(expected).epsilon(1e-13));
  }
  env.set("x", 20.0);
  CHECK(env.eval(f) == 1600.0);
  env.set("x", 99.0);
  CHECK(env.eval(f) == 1600.0);
}

TEST_CASE("2-D table: bilinear interior, breakpoints, clamped edges (rel 1e-14)",
          "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<function><table>
    <independentVar lookup="row">aero/alpha-rad</independentVar>
    <independentVar lookup="column">fcs/flap-pos-deg</independentVar>
    <tableData>
               0.0    10.0    30.0
      -0.1    -0.2    0.0     0.4
       0.0     0.2    0.5     0.9
       0.2     1.0    1.4     2.0
    </tableData>
  </table></function>)");
  auto at = [&](double alpha, double flap) {
    env.set("aero/alpha-rad", alpha);
    env.set("fcs/flap-pos-deg", flap);
    return env.eval(f);
  };
  CHECK(at(0.0, 10.0) == 0.5);
  CHECK(at(0.2, 30.0) == 2.0);
  CHECK(at(-0.1, 0.0) == -0.2);
  // row breakpoint, between columns
  CHECK(at(0.0, 20.0) == Approx(0.7).epsilon(1e-14));
  // column breakpoint, between rows
  CHECK(at(0.1, 10.0) == Approx(0.95).epsilon(1e-14));
  // interior: rows 0.0 and 0.2, columns 10 and 30, quarter and half way
  {
    const double lower = 0.5 + 0.25 * (0.9 - 0.5);
    const double upper = 1.4 + 0.25 * (2.0 - 1.4);
    CHECK(at(0.1, 15.0) == Approx(lower + 0.5 * (upper - lower)).epsilon(1e-14));
  }
  // clamped in each direction and both
  CHECK(at(-1.0, 10.0) == 0.0);
  CHECK(at(1.0, 10.0) == 1.4);
  CHECK(at(0.0, -50.0) == 0.2);
  CHECK(at(0.0, 90.0) == 0.9);
  CHECK(at(9.0, 90.0) == 2.0);
  CHECK(at(-9.0, -90.0) == -0.2);
  CHECK(at(0.1, 90.0) == Approx(1.45).epsilon(1e-14));
}

TEST_CASE("2-D table with a single column breakpoint", "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<table>
    <independentVar lookup="row">r</independentVar>
    <independentVar lookup="column">c</independentVar>
    <tableData>
           5
      0    1
      1    3
    </tableData></table>)");
  env.set("r", 0.5);
  env.set("c", -3.0);
  CHECK(env.eval(f) == Approx(2.0).epsilon(1e-15));
}

TEST_CASE("3-D table: interpolates between 2-D sub-tables, clamps (rel 1e-14)",
          "[fdm][function][table]") {
  Env env;
  // Sub-tables have different breakpoints, as JSBSim allows.
  const Function f = env.compile(R"(<table>
    <independentVar lookup="row">r</independentVar>
    <independentVar lookup="column">c</independentVar>
    <independentVar lookup="table">t</independentVar>
    <tableData breakPoint="0.0">
           0    1
      0    0    1
      1    2    3
    </tableData>
    <tableData breakPoint="10.0">
           0    2
      0   10   12
      2   14   16
    </tableData>
  </table>)");
  auto at = [&](double r, double c, double t) {
    env.set("r", r);
    env.set("c", c);
    env.set("t", t);
    return env.eval(f);
  };
  CHECK(at(1.0, 1.0, 0.0) == 3.0);
  CHECK(at(2.0, 2.0, 10.0) == 16.0);
  CHECK(at(2.0, 2.0, 50.0) == 16.0);
  CHECK(at(1.0, 1.0, -5.0) == 3.0);
  // r=0.5, c=0.5: first sub-table 1.5; second 10 + 0.25*4 + 0.25*2 = 11.5
  CHECK(at(0.5, 0.5, 0.0) == Approx(1.5).epsilon(1e-14));
  CHECK(at(0.5, 0.5, 10.0) == Approx(11.5).epsilon(1e-14));
  CHECK(at(0.5, 0.5, 2.5) == Approx(1.5 + 0.25 * 10.0).epsilon(1e-14));
  // clamped within the first sub-table (r=5 -> 1, c=5 -> 1) at t=5: (3 + sub2(1,2)=14) / 2
  CHECK(at(5.0, 5.0, 5.0) == Approx(0.5 * (3.0 + 16.0)).epsilon(1e-14));
}

TEST_CASE("3-D table accepts the breakpoint spelling of the attribute", "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<table>
    <independentVar lookup="row">r</independentVar>
    <independentVar lookup="column">c</independentVar>
    <independentVar lookup="table">t</independentVar>
    <tableData breakpoint="-1">
          0  1
      0   0  0
      1   0  0
    </tableData>
    <tableData breakpoint="1">
          0  1
      0   4  4
      1   4  8
    </tableData>
  </table>)");
  env.set("r", 1.0);
  env.set("c", 1.0);
  env.set("t", 0.5);
  CHECK(env.eval(f) == Approx(6.0).epsilon(1e-15));
}

TEST_CASE("tables read negated properties and sit inside functions", "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<product>
    <v>2</v>
    <table>
      <independentVar>-aero/beta-rad</independentVar>
      <tableData>
        -1  -10
         1   10
      </tableData>
    </table>
  </product>)");
  env.set("aero/beta-rad", 0.5);
  CHECK(env.eval(f) == Approx(-10.0).epsilon(1e-15));
}

TEST_CASE("compile_value_or_property: number, name, negated name, element", "[fdm][function]") {
  Env env;
  auto compile = [&](const std::string& xml) {
    env.doc = fdm::xml::load_string(xml, "test.xml");
    return compile_value_or_property(env.doc.root(), env.catalog);
  };
  const Function a = compile("<gain>-2.5</gain>");
  CHECK(a.is_constant());
  CHECK(env.eval(a) == -2.5);
  const Function b = compile("<gain> -fcs/aileron-cmd-norm </gain>");
  env.set("fcs/aileron-cmd-norm", 0.3);
  CHECK(env.eval(b) == -0.3);
  const Function c = compile("<max><product><v>2</v><p>fcs/aileron-cmd-norm</p></product></max>");
  CHECK(env.eval(c) == Approx(0.6).epsilon(1e-15));
  CHECK_THROWS_WITH(compile("<gain></gain>"), Contains("test.xml:1") && Contains("expected a number"));
  CHECK_THROWS_WITH(compile("<gain>bad name!</gain>"), Contains("test.xml:1"));
}

TEST_CASE("parse_property_ref and helpers", "[fdm][function]") {
  Env env;
  env.doc = fdm::xml::load_string("<x/>", "test.xml");
  const auto r = fdm::internal::parse_property_ref("-/fcs/x[0]/y", env.catalog, env.doc.root());
  CHECK(r.negate);
  CHECK(env.catalog.name(r.index) == "fcs/x/y");
  std::vector<double> v = env.catalog.make_values();
  v[static_cast<std::size_t>(r.index)] = 4.0;
  CHECK(r.read(v.data()) == -4.0);
  const Function k = fdm::internal::constant_function(1.25);
  CHECK(k.is_constant());
  CHECK(k.evaluate(v.data()) == 1.25);
  const Function p = fdm::internal::property_function(r.index, true);
  CHECK(p.evaluate(v.data()) == -4.0);
  CHECK_FALSE(p.is_constant());
  CHECK_THROWS_WITH(fdm::internal::parse_property_ref("engine[#]/x", env.catalog, env.doc.root()),
                    Contains("test.xml:1") && Contains("'#'"));
}

TEST_CASE("internal tables are looked up with caller-supplied arguments", "[fdm][function][table]") {
  auto doc = fdm::xml::load_string(R"(<table name="C_THRUST" type="internal">
    <tableData>
      0.0  0.08
      0.5  0.06
      1.0  0.00
    </tableData>
  </table>)", "prop.xml");
  const fdm::internal::Table t = fdm::internal::parse_table(doc.root());
  CHECK(t.dimension() == 1);
  CHECK(t(0.25) == Approx(0.07).epsilon(1e-14));
  CHECK(t(2.0) == 0.0);
  CHECK(t(-1.0) == 0.08);
  CHECK(t.row_min() == 0.0);
  CHECK(t.row_max() == 1.0);
  CHECK(fdm::internal::Table().lookup(1.0) == 0.0);
  auto doc2 = fdm::xml::load_string(R"(<table>
    <tableData>
           0.0   1.0
      0.0  1.0   2.0
      1.0  3.0   4.0
    </tableData></table>)", "prop.xml");
  const fdm::internal::Table t2 = fdm::internal::parse_table(doc2.root());
  CHECK(t2.dimension() == 2);
  CHECK(t2(0.5, 0.5) == Approx(2.5).epsilon(1e-15));
  // As a function, a table without independentVar is an error.
  fdm::PropertyCatalog cat;
  CHECK_THROWS_WITH(compile_table(doc.root(), cat), Contains("prop.xml:1") && Contains("independentVar"));
}

TEST_CASE("malformed functions throw XmlError naming file and line", "[fdm][function][errors]") {
  SECTION("unknown operation") {
    CHECK_THAT(error_of("<function>\n  <sum>\n    <frobnicate/>\n  </sum>\n</function>"),
               Contains("test.xml:3:") && Contains("unknown function operation <frobnicate>"));
  }
  SECTION("wrong argument counts") {
    CHECK_THAT(error_of("<sum/>"), Contains("test.xml:1:") && Contains("<sum> needs at least 1 argument, found 0"));
    CHECK_THAT(error_of("<function>\n<sin><v>1</v><v>2</v></sin></function>"),
               Contains("test.xml:2:") && Contains("<sin> needs 1 argument, found 2"));
    CHECK_THAT(error_of("<quotient><v>1</v></quotient>"),
               Contains("<quotient> needs 2 arguments, found 1"));
    CHECK_THAT(error_of("<ifthen><v>1</v></ifthen>"),
               Contains("test.xml:1:") && Contains("<ifthen> needs 2 or 3 arguments"));
    CHECK_THAT(error_of("<ifthen><v>1</v><v>1</v><v>1</v><v>1</v></ifthen>"),
               Contains("<ifthen> needs 2 or 3 arguments") && Contains("found 4"));
    CHECK_THAT(error_of("<random stddev=\"-1\"/>"), Contains("stddev must not be negative"));
    CHECK_THAT(error_of("<urandom lower=\"2\" upper=\"1\"/>"), Contains("must not exceed upper"));
    CHECK_THAT(error_of("<urandom lower=\"abc\"/>"),
               Contains("test.xml:1:") && Contains("expected a number, found 'abc'"));
    CHECK_THAT(error_of("<switch><v>1</v></switch>"), Contains("<switch> needs at least 2"));
    CHECK_THAT(error_of("<interpolate1d><v>1</v><v>0</v><v>1</v><v>2</v></interpolate1d>"),
               Contains("<interpolate1d> needs at least 5"));
    CHECK_THAT(error_of("<interpolate1d><v>1</v><v>0</v><v>1</v><v>2</v><v>3</v><v>4</v></interpolate1d>"),
               Contains("odd number"));
    CHECK_THAT(error_of("<random><v>1</v></random>"), Contains("<random> takes no arguments"));
    CHECK_THAT(error_of("<function><v>1</v><v>2</v></function>"),
               Contains("<function> needs exactly one operation, found 2"));
  }
  SECTION("expressions too deep for the fixed evaluation stack") {
    std::string deep;
    for (int i = 0; i < 300; ++i) deep += "<abs>";
    deep += "<v>1</v>";
    for (int i = 0; i < 300; ++i) deep += "</abs>";
    // TinyXML2 or the compiler refuses it; either way an XmlError naming the file and line.
    CHECK_THAT(error_of(deep), Contains("test.xml:1:") &&
                                   (Contains("nested more than") || Contains("too deep")));
    std::string wide = "<sum>";
    for (int i = 0; i < 300; ++i) wide += "<p>x</p>";
    wide += "</sum>";
    CHECK_THAT(error_of(wide), Contains("test.xml:1:") && Contains("expression too large"));
    // Wide but within the limit is fine, and folds nothing away.
    std::string ok = "<sum>";
    for (int i = 0; i < 200; ++i) ok += "<p>x</p>";
    ok += "</sum>";
    Env env;
    const Function f = env.compile(ok);
    env.set("x", 0.5);
    CHECK(env.eval(f) == 100.0);
  }
  SECTION("non-numeric values and bad text") {
    CHECK_THAT(error_of("<function>\n\n<sum><v>1</v><value>abc</value></sum></function>"),
               Contains("test.xml:3:") && Contains("expected a number, found 'abc'"));
    CHECK_THAT(error_of("<sum> 1 2 </sum>"), Contains("test.xml:1:") && Contains("not text '1 2'"));
    CHECK_THAT(error_of("<p></p>"), Contains("test.xml:1:") && Contains("expected a property name"));
    CHECK_THAT(error_of("<p>aero/bad name</p>"), Contains("not a valid property name"));
    CHECK_THAT(error_of("<function name=\"bad name\"><v>1</v></function>"),
               Contains("test.xml:1:") && Contains("not a valid property name"));
    CHECK_THAT(error_of("<p>propulsion/engine[#]/x</p>"), Contains("'#'"));
    CHECK_THAT(error_of("<interpolate1d><p>x</p><v>1</v><v>0</v><v>0.5</v><v>1</v></interpolate1d>"),
               Contains("breakpoints must be increasing"));
  }
  SECTION("malformed tables") {
    CHECK_THAT(error_of("<table><independentVar>x</independentVar><tableData>\n0 1\n0.5 2\n0.4 3\n"
                        "</tableData></table>"),
               Contains("test.xml:4:") && Contains("strictly increasing"));
    CHECK_THAT(error_of("<table><independentVar>x</independentVar><tableData>\n0 1\n0.5 2 7\n"
                        "</tableData></table>"),
               Contains("test.xml:3:") && Contains("needs 2 numbers"));
    CHECK_THAT(error_of("<table>\n<independentVar lookup=\"row\">x</independentVar>\n"
                        "<independentVar lookup=\"column\">y</independentVar>\n<tableData>\n"
                        "     0 1 2\n 0   1 2 3\n 1   4 5\n</tableData></table>"),
               Contains("test.xml:7:") && Contains("ragged row: expected 4 numbers"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">x</independentVar>"
                        "<independentVar lookup=\"column\">y</independentVar><tableData>\n"
                        "     0 2 1\n 0   1 2 3\n 1   4 5 6\n</tableData></table>"),
               Contains("test.xml:2:") && Contains("column breakpoints must be strictly increasing"));
    CHECK_THAT(error_of("<table><independentVar>x</independentVar><tableData>\n0 1\nzz 2\n"
                        "</tableData></table>"),
               Contains("test.xml:3:") && Contains("expected a number, found 'zz'"));
    CHECK_THAT(error_of("<table><independentVar>x</independentVar><tableData>\n</tableData></table>"),
               Contains("test.xml:1:") && Contains("holds no numbers"));
    CHECK_THAT(error_of("<table>\n<independentVar>x</independentVar></table>"),
               Contains("test.xml:1:") && Contains("needs a <tableData>"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">x</independentVar><tableData>\n"
                        "  0 1\n0 1 2\n1 3 4\n</tableData></table>"),
               Contains("test.xml:3:") && Contains("a 1-D table row needs 2 numbers"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"column\">x</independentVar><tableData>\n"
                        "  0 1\n0 1 2\n1 3 4\n</tableData></table>"),
               Contains("test.xml:1:") && Contains("needs an <independentVar lookup=\"row\">"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">x</independentVar>"
                        "<independentVar lookup=\"column\">y</independentVar><tableData>\n"
                        "0 1\n1 2\n</tableData></table>"),
               Contains("test.xml:3:") && Contains("ragged row: expected 3 numbers"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"diagonal\">x</independentVar>"
                        "<tableData>0 1</tableData></table>"),
               Contains("expected row, column or table"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">r</independentVar>"
                        "<independentVar lookup=\"column\">c</independentVar>"
                        "<independentVar lookup=\"table\">t</independentVar>\n"
                        "<tableData breakPoint=\"1\">\n  0 1\n0 1 2\n</tableData>\n"
                        "<tableData breakPoint=\"0\">\n  0 1\n0 1 2\n</tableData></table>"),
               Contains("test.xml:6:") && Contains("breakPoint values must be strictly increasing"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">r</independentVar>"
                        "<independentVar lookup=\"column\">c</independentVar>"
                        "<independentVar lookup=\"table\">t</independentVar>\n"
                        "<tableData breakPoint=\"1\">\n0 1\n1 2\n</tableData></table>"),
               Contains("test.xml:4:") && Contains("ragged row: expected 3 numbers"));
    CHECK_THAT(error_of("<table><independentVar lookup=\"row\">r</independentVar>"
                        "<independentVar lookup=\"column\">c</independentVar>"
                        "<independentVar lookup=\"table\">t</independentVar>\n"
                        "<tableData>\n  0 1\n0 1 2\n</tableData></table>"),
               Contains("test.xml:2:") && Contains("needs a breakPoint attribute"));
  }
}

TEST_CASE("JSBSim's documented 3-D table example (rel 1e-14)", "[fdm][function][table]") {
  Env env;
  const Function f = env.compile(R"(<table>
  <independentVar lookup="row">fcs/row-value</independentVar>
  <independentVar lookup="column">fcs/column-value</independentVar>
  <independentVar lookup="table">fcs/table-value</independentVar>
  <tableData breakPoint="-1.0">
           -1.0     1.0
    0.0     1.0000  2.0000
    1.0     3.0000  4.0000
  </tableData>
  <tableData breakPoint="0.0000">
            0.0     10.0
    2.0     1.0000  2.0000
    3.0     3.0000  4.0000
  </tableData>
  <tableData breakPoint="1.0">
           0.0     10.0     20.0
     2.0   1.0000   2.0000   3.0000
     3.0   4.0000   5.0000   6.0000
    10.0   7.0000   8.0000   9.0000
  </tableData>
</table>)");
  auto at = [&](double r, double c, double t) {
    env.set("fcs/row-value", r);
    env.set("fcs/column-value", c);
    env.set("fcs/table-value", t);
    return env.eval(f);
  };
  // Sub-table 0.0 at (2.5, 5) is 2.5, sub-table 1.0 there is 3.0.
  CHECK(at(2.5, 5.0, 0.5) == Approx(2.75).epsilon(1e-14));
  // Sub-table -1.0 clamps (2.5, 5) to its corner (1, 1) = 4.
  CHECK(at(2.5, 5.0, -0.5) == Approx(3.25).epsilon(1e-14));
  CHECK(at(10.0, 20.0, 1.0) == 9.0);
  CHECK(at(6.5, 15.0, 3.0) == Approx(0.5 * (5.5 + 8.5)).epsilon(1e-14));
}

TEST_CASE("inputs() lists each property read once, compile_table wants a table",
          "[fdm][function]") {
  Env env;
  const Function f = env.compile(
      "<sum><p>b/x</p><p>a/x</p><p>-b/x</p><product><p>a/x</p><v>2</v></product></sum>");
  REQUIRE(f.inputs().size() == 2);
  CHECK(env.catalog.name(f.inputs()[0]) == "b/x");  // interned first, lower index
  CHECK(env.catalog.name(f.inputs()[1]) == "a/x");
  env.set("a/x", 3.0);
  env.set("b/x", 5.0);
  CHECK(env.eval(f) == 5.0 + 3.0 - 5.0 + 6.0);
  fdm::PropertyCatalog cat;
  auto doc = fdm::xml::load_string("<sum><v>1</v></sum>", "x.xml");
  CHECK_THROWS_WITH(compile_table(doc.root(), cat), Contains("x.xml:1:") && Contains("expected a <table>"));
}

TEST_CASE("FunctionBatch gives the values, outputs and sums of evaluating each function in turn, "
          "bit for bit",
          "[fdm][function]") {
  fdm::PropertyCatalog catalog;
  fdm::internal::FunctionBatch batch;
  std::vector<Function> functions;
  std::vector<int> slots;
  std::vector<fdm::xml::Document> docs;
  const char* const sources[] = {
      // flat products: properties, a negated one, |property|, a table, trailing constants
      "<function name='aero/f1'><product><p>aero/qbar-psf</p><p>metrics/Sw-sqft</p>"
      "<p>-aero/beta-rad</p><v>0.35</v><v>1.7</v></product></function>",
      "<function name='aero/f2'><product><p>aero/qbar-psf</p><abs><p>aero/beta-rad</p></abs>"
      "<p>aero/f1</p><v>0.15</v></product></function>",
      "<function><product><p>aero/qbar-psf</p><p>metrics/Sw-sqft</p><table>"
      "<independentVar>aero/alpha-rad</independentVar><tableData>-0.2 -0.5\n0 0.3\n0.2 1.1\n0.4 0.9"
      "</tableData></table></product></function>",
      // a table first, then a constant in the middle of properties (not the flat shape)
      "<function><product><table><independentVar lookup='row'>aero/alpha-rad</independentVar>"
      "<independentVar lookup='column'>-aero/beta-rad</independentVar><tableData>"
      "  -0.1 0.1\n-0.2 1 2\n0.3 3 5</tableData></table><v>2.5</v><p>aero/f2</p></product></function>",
      // general: sum with a nested product, and a quotient
      "<function name='aero/f5'><sum><p>aero/f1</p><product><p>aero/alpha-rad</p><v>3</v></product>"
      "<quotient><p>aero/qbar-psf</p><p>metrics/Sw-sqft</p></quotient></sum></function>",
  };
  int k = 0;
  for (const char* src : sources) {
    docs.push_back(fdm::xml::load_string(src, "batch.xml"));
    functions.push_back(compile_function(docs.back().root(), catalog));
    slots.push_back(k % 3 == 2 ? -1 : k % 2);
    batch.add(functions.back(), slots.back());
    ++k;
  }
  batch.finish();
  REQUIRE(batch.size() == functions.size());
  std::vector<double> a = catalog.make_values();
  auto set = [&](const char* name, double v) { a[static_cast<std::size_t>(catalog.find(name))] = v; };
  set("aero/qbar-psf", 61.3);
  set("metrics/Sw-sqft", 21.52);
  set("aero/beta-rad", -0.0371);
  for (const double alpha : {-0.3, -0.05, 0.0, 0.123456, 0.25, 0.7}) {
    set("aero/alpha-rad", alpha);
    std::vector<double> b = a;
    double sums_a[2] = {0.0, 0.0}, sums_b[2] = {0.0, 0.0};
    for (std::size_t i = 0; i < functions.size(); ++i) {
      const double x = functions[i].evaluate(a.data());
      if (functions[i].output() != fdm::kNoProperty) a[static_cast<std::size_t>(functions[i].output())] = x;
      if (slots[i] >= 0) sums_a[slots[i]] += x;
    }
    batch.evaluate(b.data(), nullptr, sums_b);
    INFO("alpha " << alpha);
    CHECK(a == b);
    CHECK(sums_a[0] == sums_b[0]);
    CHECK(sums_a[1] == sums_b[1]);
    CHECK(sums_a[0] != 0.0);
  }
}

TEST_CASE("products and sums fold in argument order: same rounding as the n-ary operation",
          "[fdm][function]") {
  Env env;
  // 0.1 * 0.2 * 0.3 * 3: left to right, not regrouped; a negated factor keeps its place.
  const Function p = env.compile(
      "<product><p>a/x</p><p>-a/y</p><abs><p>a/z</p></abs><v>3</v></product>");
  const Function s = env.compile("<sum><p>a/x</p><product><p>a/y</p><v>7</v></product><p>-a/z</p></sum>");
  env.set("a/x", 0.1);
  env.set("a/y", 0.2);
  env.set("a/z", -0.3);
  const double x = 0.1, y = 0.2, z = -0.3;
  CHECK(env.eval(p) == ((x * -y) * std::fabs(z)) * 3.0);
  CHECK(env.eval(s) == (x + y * 7.0) + -z);
}

TEST_CASE("FunctionBatch: every flat product shape (0-5 factors, 0-3 constants, table, |x|, sign) "
          "equals the left-to-right product bit for bit",
          "[fdm][function]") {
  // The batch evaluates products of up to 4 factors and 2 constants by straight-line code per
  // shape, longer ones by loops: both must multiply in argument order.
  const double props[] = {61.3, 21.52, -0.0371, 0.123456789, 3.0 / 7.0, -1.0 / 3.0};
  const char* const names[] = {"t/p0", "t/p1", "t/p2", "t/p3", "t/p4", "t/p5"};
  const double consts[] = {0.35, 1.7, -0.0123};
  const double alpha = 0.0777;
  // The table's value at alpha, as lookup_1d computes it.
  const double table_value = -0.5 + (alpha - -0.2) / (0.1 - -0.2) * (0.3 - -0.5);
  int shapes = 0;
  for (int nf = 0; nf <= 5; ++nf) {
    for (int nc = 0; nc <= 3; ++nc) {
      for (int table = 0; table <= 1; ++table) {
        for (int abs_at = -1; abs_at < nf; ++abs_at) {      // which factor is |x| (-1: none)
          for (int neg_at = -1; neg_at < nf; ++neg_at) {    // which factor is negated (-1: none)
            if (neg_at >= 0 && neg_at == abs_at) continue;
            std::string xml = "<function name='t/out'><product><p>t/p0</p>";
            double expected = props[0];
            for (int k = 0; k < nf; ++k) {
              const std::string n = names[k + 1];
              double x = props[k + 1];
              if (k == abs_at) {
                xml += "<abs><p>" + n + "</p></abs>";
                x = std::fabs(x);
              } else if (k == neg_at) {
                xml += "<p>-" + n + "</p>";
                x = -x;
              } else {
                xml += "<p>" + n + "</p>";
              }
              expected *= x;
            }
            if (table) {
              xml += "<table><independentVar>t/alpha</independentVar><tableData>-0.2 -0.5\n"
                     "0.1 0.3\n0.4 0.9</tableData></table>";
              expected *= table_value;
            }
            for (int k = 0; k < nc; ++k) {
              std::ostringstream c;
              c.precision(17);
              c << consts[k];
              xml += "<v>" + c.str() + "</v>";
              expected *= consts[k];
            }
            xml += "</product></function>";
            fdm::PropertyCatalog catalog;
            const fdm::xml::Document doc = fdm::xml::load_string(xml, "shape.xml");
            const Function f = compile_function(doc.root(), catalog);
            fdm::internal::FunctionBatch batch;
            batch.add(f, 0);
            batch.finish();
            std::vector<double> v = catalog.make_values();
            for (int k = 0; k < 6; ++k) {
              const fdm::PropertyIndex i = catalog.find(names[k]);
              if (i != fdm::kNoProperty) v[static_cast<std::size_t>(i)] = props[k];
            }
            if (table) v[static_cast<std::size_t>(catalog.find("t/alpha"))] = alpha;
            double sum = 0.0;
            batch.evaluate(v.data(), nullptr, &sum);
            INFO(xml);
            CHECK(sum == expected);
            CHECK(v[static_cast<std::size_t>(f.output())] == expected);
            CHECK(f.evaluate(v.data()) == expected);
            ++shapes;
          }
        }
      }
    }
  }
  CHECK(shapes > 300);
}
