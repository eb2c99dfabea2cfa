// Tests of JSBSim conditions (math/condition.hpp).
#include <catch2/catch.hpp>

#include <limits>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"
#include "math/condition.hpp"
#include "xml/element.hpp"

using fdm::internal::compile_condition;
using fdm::internal::Condition;

namespace {

struct CondRig {
  fdm::PropertyCatalog catalog;
  fdm::xml::Document doc;
  Condition condition;
  std::vector<double> values;

  explicit CondRig(const std::string& xml) {
    doc = fdm::xml::load_string(xml, "cond.xml");
    condition = compile_condition(doc.root(), catalog);
    values = catalog.make_values();
  }
  double& operator[](const char* name) {
    const auto i = catalog.find(name);
    REQUIRE(i != fdm::kNoProperty);
    return values[static_cast<std::size_t>(i)];
  }
  bool eval() const { return condition.evaluate(values.data()); }
};

}  // namespace

TEST_CASE("condition: every comparison operator, words and symbols, any case", "[fdm][condition]") {
  struct Case {
    const char* op;
    bool at_less, at_equal, at_greater;  // a = 1, 2, 3 against b = 2
  };
  const Case cases[] = {
      {"==", false, true, false}, {"eq", false, true, false}, {"EQ", false, true, false},
      {"!=", true, false, true},  {"ne", true, false, true},  {"NE", true, false, true},
      {">", false, false, true},  {"gt", false, false, true}, {"GT", false, false, true},
      {">=", false, true, true},  {"ge", false, true, true},  {"GE", false, true, true},
      {"<", true, false, false},  {"lt", true, false, false}, {"LT", true, false, false},
      {"<=", true, true, false},  {"le", true, true, false},  {"LE", true, true, false},
  };
  for (const Case& c : cases) {
    INFO("operator " << c.op);
    // '<' and '>' must be escaped in XML text.
    std::string op = c.op;
    std::string escaped;
    for (char ch : op) {
      if (ch == '<') escaped += "&lt;";
      else if (ch == '>') escaped += "&gt;";
      else escaped += ch;
    }
    CondRig rig("<test>\n  test/a " + escaped + " test/b\n</test>");
    rig["test/b"] = 2.0;
    rig["test/a"] = 1.0;
    CHECK(rig.eval() == c.at_less);
    rig["test/a"] = 2.0;
    CHECK(rig.eval() == c.at_equal);
    rig["test/a"] = 3.0;
    CHECK(rig.eval() == c.at_greater);
  }
}

TEST_CASE("condition: AND is the default, OR and nested groups combine", "[fdm][condition]") {
  SECTION("AND over several lines") {
    CondRig rig("<test>\n  x/a gt 1\n  x/b lt 5.5\n</test>");
    rig["x/a"] = 2;
    rig["x/b"] = 5;
    CHECK(rig.eval());
    rig["x/b"] = 6;
    CHECK_FALSE(rig.eval());
    CHECK(rig.condition.comparison_count() == 2);
  }
  SECTION("OR with a nested AND group") {
    CondRig rig(
        "<condition logic=\"OR\">\n"
        "  x/a == 1\n"
        "  <condition logic=\"AND\">\n"
        "    x/b ge 10\n"
        "    x/c le -x/d\n"
        "  </condition>\n"
        "</condition>");
    rig["x/d"] = 3;  // x/c must be <= -3
    CHECK_FALSE(rig.eval());
    rig["x/a"] = 1;
    CHECK(rig.eval());
    rig["x/a"] = 0;
    rig["x/b"] = 10;
    rig["x/c"] = -2.9;
    CHECK_FALSE(rig.eval());
    rig["x/c"] = -3;
    CHECK(rig.eval());
    CHECK(rig.condition.comparison_count() == 3);
  }
  SECTION("number on the left, property on the right") {
    CondRig rig("<test logic=\"AND\"> 0.25 lt simulation/sim-time-sec </test>");
    CHECK_FALSE(rig.eval());
    rig["simulation/sim-time-sec"] = 0.3;
    CHECK(rig.eval());
  }
}

TEST_CASE("condition: a default Condition is empty and true", "[fdm][condition]") {
  Condition c;
  CHECK(c.empty());
  CHECK(c.evaluate(nullptr));
}

TEST_CASE("condition: single line compile", "[fdm][condition]") {
  fdm::PropertyCatalog catalog;
  auto doc = fdm::xml::load_string("<event/>", "line.xml");
  Condition c = fdm::internal::compile_condition_line("sim/t GE 2.5", catalog, doc.root());
  auto v = catalog.make_values();
  v[static_cast<std::size_t>(catalog.find("sim/t"))] = 2.5;
  CHECK(c.evaluate(v.data()));
  v[static_cast<std::size_t>(catalog.find("sim/t"))] = 2.4;
  CHECK_FALSE(c.evaluate(v.data()));
}

TEST_CASE("condition: malformed conditions throw XmlError naming file and line", "[fdm][condition]") {
  fdm::PropertyCatalog catalog;
  auto compile = [&](const std::string& xml) {
    auto doc = fdm::xml::load_string(xml, "bad.xml");
    return compile_condition(doc.root(), catalog);
  };
  SECTION("unknown operator, reported at the line of the comparison") {
    REQUIRE_THROWS_WITH(compile("<test>\n  x/a == 1\n  x/b =~ 2\n</test>"),
                        Catch::Contains("bad.xml:3:") && Catch::Contains("'=~'"));
  }
  SECTION("wrong number of tokens") {
    REQUIRE_THROWS_WITH(compile("<test>\n\n  x/a 1\n</test>"),
                        Catch::Contains("bad.xml:3:") && Catch::Contains("malformed condition"));
  }
  SECTION("unknown logic") {
    REQUIRE_THROWS_WITH(compile("<test logic=\"XOR\">x/a == 1</test>"),
                        Catch::Contains("bad.xml:1:") && Catch::Contains("XOR"));
  }
  SECTION("a nested element of another name") {
    REQUIRE_THROWS_WITH(compile("<test>\n x/a == 1\n <condition>x/b == 1</condition>\n</test>"),
                        Catch::Contains("bad.xml:3:") && Catch::Contains("<condition>"));
  }
  SECTION("empty") {
    REQUIRE_THROWS_WITH(compile("<test>\n</test>"), Catch::Contains("empty condition"));
  }
  SECTION("bad operand") {
    REQUIRE_THROWS_WITH(compile("<test>x/a == b$d</test>"),
                        Catch::Contains("bad.xml:1:") && Catch::Contains("b$d"));
  }
}

TEST_CASE("condition: one comparison (evaluated without the tree) agrees with the same comparison "
          "in a nested group, for NaN, signed zeros, infinities and constants",
          "[fdm][condition]") {
  const char* const ops[] = {"eq", "ne", "gt", "ge", "lt", "le"};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double samples[] = {-inf, -2.5, -0.0, 0.0, 1e-300, 2.5, inf, nan};
  for (const char* op : ops) {
    for (const char* logic : {"AND", "OR"}) {
      // The same comparison three ways: alone (the single-comparison form), alone with a negated
      // property against a constant, and nested one level down (the tree).
      CondRig single(std::string("<test logic=\"") + logic + "\">\n  s/a " + op + " s/b\n</test>");
      CondRig constant(std::string("<test logic=\"") + logic + "\">\n  -s/a " + op + " 0.0\n</test>");
      CondRig nested(std::string("<test logic=\"") + logic + "\">\n  <test>\n    s/a " + op +
                     " s/b\n  </test>\n</test>");
      CHECK(single.condition.comparison_count() == 1);
      CHECK(nested.condition.comparison_count() == 1);
      for (const double a : samples) {
        constant["s/a"] = a;
        const double na = -a;
        bool want_constant = false;
        const std::string o = op;
        if (o == "eq") want_constant = na == 0.0;
        if (o == "ne") want_constant = na != 0.0;
        if (o == "gt") want_constant = na > 0.0;
        if (o == "ge") want_constant = na >= 0.0;
        if (o == "lt") want_constant = na < 0.0;
        if (o == "le") want_constant = na <= 0.0;
        INFO(op << " " << logic << " a " << a);
        CHECK(constant.eval() == want_constant);
        for (const double b : samples) {
          single["s/a"] = a;
          single["s/b"] = b;
          nested["s/a"] = a;
          nested["s/b"] = b;
          bool want = false;
          if (o == "eq") want = a == b;
          if (o == "ne") want = a != b;
          if (o == "gt") want = a > b;
          if (o == "ge") want = a >= b;
          if (o == "lt") want = a < b;
          if (o == "le") want = a <= b;
          INFO("b " << b);
          CHECK(single.eval() == want);
          CHECK(nested.eval() == want);
        }
      }
    }
  }
}
