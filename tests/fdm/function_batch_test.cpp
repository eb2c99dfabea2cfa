// FunctionBatch's flat program (shared product prefixes, fused operations, shared table brackets)
// against evaluating each Function in turn: the same bits for every value, output and sum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "math/function.hpp"
#include "model/step_context.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

using fdm::internal::compile_function;
using fdm::internal::Function;
using fdm::internal::FunctionBatch;

namespace {

// The same bits. Unless `strict`, two NaNs count as the same: which of two NaN operands a
// multiplication returns depends on the order the compiler gives its operands, which C++ leaves
// open (with one NaN among the inputs the result is that NaN either way: compared strictly).
bool same_bits(double a, double b, bool strict) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (!strict && std::isnan(a) && std::isnan(b));
}

// Functions, their sum slots and the batch built from them, with the sequential reference.
struct Set {
  fdm::PropertyCatalog catalog;
  std::vector<fdm::xml::Document> docs;
  std::vector<Function> functions;
  std::vector<int> slots;
  FunctionBatch batch;
  int slot_count = 1;

  void add(const fdm::xml::Element& e, int slot) {
    functions.push_back(compile_function(e, catalog));
    slots.push_back(slot);
    batch.add(functions.back(), slot);
    slot_count = std::max(slot_count, slot + 1);
  }
  void add(const std::string& xml, int slot) {
    docs.push_back(fdm::xml::load_string(xml, "batch.xml"));
    add(docs.back().root(), slot);
  }

  // Runs both on `values` (each from its own copy); counts the values, outputs and sums whose
  // bits differ. Random functions draw from two generators with the same seed.
  // `initial`: the sums' values before (all 0 if empty).
  int differences(const std::vector<double>& values, bool strict = false,
                  const std::vector<double>& initial = {}) const {
    std::vector<double> a = values, b = values;
    std::vector<double> sums_a(static_cast<std::size_t>(slot_count), 0.0);
    for (std::size_t i = 0; i < initial.size() && i < sums_a.size(); ++i) sums_a[i] = initial[i];
    std::vector<double> sums_b = sums_a;
    fdm::internal::Rng rng_a, rng_b;
    for (std::size_t i = 0; i < functions.size(); ++i) {
      const double x = functions[i].evaluate(a.data(), &rng_a);
      if (functions[i].output() != fdm::kNoProperty) a[static_cast<std::size_t>(functions[i].output())] = x;
      if (slots[i] >= 0) sums_a[static_cast<std::size_t>(slots[i])] += x;
    }
    batch.evaluate(b.data(), &rng_b, sums_b.data());
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += same_bits(a[i], b[i], strict) ? 0 : 1;
    for (std::size_t i = 0; i < sums_a.size(); ++i) n += same_bits(sums_a[i], sums_b[i], false) ? 0 : 1;
    return n;
  }
};

// Deterministic pseudo-random inputs, with the awkward values mixed in.
struct Inputs {
  std::uint64_t state = 12345;
  bool nan = true;  // false: no NaN and no infinity (so that no NaN arises from 0 * inf)
  double next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    auto k = static_cast<int>((state >> 60) & 15);
    if (!nan && (k == 2 || k == 3 || k == 5)) k = 6;
    const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
    switch (k) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return std::numeric_limits<double>::quiet_NaN();
      case 3: return -std::numeric_limits<double>::quiet_NaN();
      case 4: return (u - 0.5) * 1e3;
      case 5: return u < 0.5 ? HUGE_VAL : -HUGE_VAL;
      default: return (u - 0.5) * 4.0;  // within and around the tables' ranges
    }
  }
};

}  // namespace

TEST_CASE("FunctionBatch on the shipped aircraft's aerodynamics equals evaluating each function "
          "in turn, bit for bit (values, outputs and axis sums, NaN and infinities included)",
          "[fdm][function]") {
  for (const char* name : {"tactical_uav", "light_aircraft", "small_electric_uav"}) {
    const auto file = test_paths::source_dir() / "data" / "aircraft" / name / (std::string(name) + ".xml");
    const fdm::xml::Document doc = fdm::xml::load_file(file);
    Set set;
    int axis = 0;
    std::size_t count = 0;
    for (const auto& ax : doc.root().child("aerodynamics").children("axis")) {
      for (const auto& f : ax.children("function")) {
        set.add(f, axis);
        ++count;
      }
      ++axis;
    }
    INFO(name);
    REQUIRE(count >= 20);
    // The prefixes qbar*S, qbar*S*b ... are kept: fewer operations than functions plus the end.
    CHECK(set.batch.register_count() >= 4);
    CHECK(set.batch.operation_count() <= count + 4);
    std::vector<double> v = set.catalog.make_values();
    Inputs in;
    int bad = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      for (double& x : v) x = in.next();
      bad += set.differences(v);
    }
    CHECK(bad == 0);
    // At most one NaN among the inputs (either sign), no infinities: every bit the same, NaNs
    // included (the axis sums may add a NaN to its negation, whose order C++ leaves open).
    in.nan = false;
    int strict_bad = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      for (double& x : v) x = in.next();
      if (trial % 2 == 0) {
        v[static_cast<std::size_t>(trial / 2) % v.size()] =
            trial % 4 == 0 ? std::numeric_limits<double>::quiet_NaN() : -std::numeric_limits<double>::quiet_NaN();
      }
      strict_bad += set.differences(v, true);
    }
    CHECK(strict_bad == 0);
  }
}

TEST_CASE("FunctionBatch: a prefix is not reused after a function of the batch wrote a property it "
          "reads; equal tables share a lookup, tables on a rewritten input do not",
          "[fdm][function]") {
  Set set;
  const std::string table_a =
      "<table><independentVar>t/alpha</independentVar><tableData>-0.2 -0.5\n0 0.3\n0.2 1.1\n"
      "0.4 0.9\n0.5 0.7\n0.6 0.6\n0.7 0.5\n0.8 0.45\n0.9 0.4\n1.0 0.3</tableData></table>";
  // same breakpoints, other values: shares the bracket of table_a
  const std::string table_b =
      "<table><independentVar>t/alpha</independentVar><tableData>-0.2 0.05\n0 0.02\n0.2 0.04\n"
      "0.4 0.1\n0.5 0.2\n0.6 0.3\n0.7 0.4\n0.8 0.5\n0.9 0.6\n1.0 0.7</tableData></table>";
  set.add("<function name='t/f1'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>0.5</v></product></function>", 0);
  set.add("<function name='t/f2'><product><p>t/q</p><p>t/s</p>" + table_a + "</product></function>", 0);
  set.add("<function name='t/f3'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>-2</v></product></function>", 1);
  // rewrites t/x, which the prefix q*s*x read, and then t/alpha, which table_a's bracket read
  set.add("<function name='t/x'><product><p>t/q</p><p>t/s</p><p>t/y</p></product></function>", -1);
  set.add("<function name='t/f5'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>3</v></product></function>", 1);
  set.add("<function name='t/f6'><product><p>t/q</p><p>t/s</p>" + table_b + "</product></function>", 2);
  set.add("<function name='t/alpha'><sum><p>t/alpha</p><v>0.25</v></sum></function>", -1);
  set.add("<function name='t/f8'><product><p>t/q</p>" + table_b + "<v>2</v></product></function>", 2);
  // rewrites t/q itself: everything after starts again
  set.add("<function name='t/q'><product><p>t/q</p><v>1.5</v></product></function>", -1);
  set.add("<function name='t/f10'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>0.5</v></product></function>", 0);
  // the same product as f10 in full, negated (the sign applied at the end)
  set.add("<function name='t/f11'><product><p>-t/q</p><p>t/s</p><p>t/x</p><v>0.5</v></product></function>", 0);
  // a general function with random draws in the middle keeps the generator's sequence
  set.add("<function name='t/f12'><sum><random/><p>t/f11</p></sum></function>", 1);
  set.add("<function name='t/f13'><product><p>t/q</p><p>t/s</p><abs><p>t/y</p></abs><v>0.1</v></product></function>", 1);
  set.add("<function name='t/f14'><v>4.5</v></function>", 2);
  CHECK(set.batch.register_count() >= 2);
  std::vector<double> v = set.catalog.make_values();
  auto at = [&](const char* n) -> double& { return v[static_cast<std::size_t>(set.catalog.find(n))]; };
  for (const double alpha : {-0.3, -0.2, -0.05, 0.0, 0.1234, 0.55, 0.75, 0.99, 1.0, 2.0}) {
    at("t/q") = 61.3;
    at("t/s") = 21.52;
    at("t/x") = -0.0371;
    at("t/y") = 0.0123;
    at("t/alpha") = alpha;
    INFO("alpha " << alpha);
    CHECK(set.differences(v) == 0);
  }
  Inputs in;
  int bad = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    for (double& x : v) x = in.next();
    bad += set.differences(v);
  }
  CHECK(bad == 0);
}

TEST_CASE("FunctionBatch: plain products that are not of the flat shape (a negated head, two "
          "tables, constants between factors) and single operands equal Function::evaluate",
          "[fdm][function]") {
  Set set;
  const std::string t1 =
      "<table><independentVar>t/alpha</independentVar><tableData>-0.2 -0.5\n0.1 0.3\n0.4 0.9"
      "</tableData></table>";
  const std::string t2 =
      "<table><independentVar lookup='row'>t/alpha</independentVar><independentVar "
      "lookup='column'>-t/beta</independentVar><tableData>  -0.1 0.1\n-0.2 1 2\n0.3 3 5"
      "</tableData></table>";
  set.add("<function name='t/g1'><product><p>-t/q</p><p>t/s</p>" + t1 + t2 + "</product></function>", 0);
  set.add("<function name='t/g2'><product><p>t/q</p><v>0.3</v><p>-t/s</p>" + t1 + "</product></function>", 0);
  set.add("<function name='t/g3'><product><p>-t/q</p><p>t/s</p>" + t1 + t2 + "<v>7</v></product></function>", 1);
  set.add("<function name='t/g4'><p>-t/beta</p></function>", 1);
  set.add("<function name='t/g5'>" + t2 + "</function>", 1);
  set.add("<function name='t/g6'><product><v>2</v><p>t/q</p><p>t/s</p></product></function>", 1);
  set.add("<function name='t/g7'><product><v>2</v><p>t/q</p><p>t/s</p><p>t/beta</p></product></function>", 0);
  set.add("<function><product>" + t2 + "<p>t/q</p></product></function>", 0);
  set.add("<function><product>" + t2 + "<p>t/s</p></product></function>", 0);
  std::vector<double> v = set.catalog.make_values();
  Inputs in;
  int bad = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    for (double& x : v) x = in.next();
    bad += set.differences(v);
  }
  CHECK(bad == 0);
  // an empty batch evaluates to nothing
  FunctionBatch empty;
  double sum = 1.25;
  empty.evaluate(v.data(), nullptr, &sum);
  CHECK(sum == 1.25);
  CHECK(empty.operation_count() == 1);
}

TEST_CASE("FunctionBatch: axis sums kept in a register across slots that interleave (0 1 0 2 1, "
          "functions without a slot or without an output between) equal sums[s] += x each time, "
          "from non-zero starting sums",
          "[fdm][function]") {
  Set set;
  const std::string t1 =
      "<table><independentVar>t/alpha</independentVar><tableData>-0.2 -0.5\n0.1 0.3\n0.4 0.9"
      "</tableData></table>";
  set.add("<function name='t/a'><product><p>t/q</p><p>t/s</p>" + t1 + "</product></function>", 0);
  set.add("<function name='t/b'><product><p>t/q</p><p>t/s</p><p>t/beta</p><v>0.3</v></product></function>", 1);
  set.add("<function name='t/c'><product><p>t/q</p><p>t/s</p><p>t/r</p><v>-2</v></product></function>", 0);
  // no slot: an output only, read by the next function
  set.add("<function name='t/d'><product><p>t/q</p><p>t/beta</p></product></function>", -1);
  set.add("<function name='t/e'><product><p>t/q</p><p>t/s</p><p>t/d</p><v>1.5</v></product></function>", 2);
  // no output: a sum only; then a general function (a sum of products)
  set.add("<function><product><p>t/q</p><p>t/s</p><abs><p>t/r</p></abs><v>0.7</v></product></function>", 1);
  set.add("<function name='t/f'><sum><p>t/q</p><product><p>t/s</p><v>3</v></product></sum></function>", 1);
  set.add("<function name='t/g'><product><p>t/q</p><p>t/s</p><p>t/alpha</p><v>0.1</v></product></function>", 2);
  set.add("<function name='t/h'><product><p>t/q</p><p>t/s</p><p>t/alpha</p><v>0.2</v></product></function>", 0);
  std::vector<double> v = set.catalog.make_values();
  Inputs in;
  in.nan = false;
  int bad = 0, strict_bad = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    for (double& x : v) x = in.next();
    // starting sums: zeros of either sign, large and ordinary values
    const std::vector<double> initial = {in.next() * 1e10, -0.0, trial % 2 ? 0.0 : -1e300};
    bad += set.differences(v, false, initial);
    strict_bad += set.differences(v, true, initial);
  }
  CHECK(bad == 0);
  CHECK(strict_bad == 0);
  // no sum at all: the sums are left untouched
  Set no_sums;
  no_sums.add("<function name='t/a'><product><p>t/q</p><p>t/s</p></product></function>", -1);
  std::vector<double> w = no_sums.catalog.make_values();
  w[0] = 3.0;
  w[1] = 5.0;
  double sum = -2.5;
  no_sums.batch.evaluate(w.data(), nullptr, &sum);
  CHECK(sum == -2.5);
  CHECK(no_sums.differences(w, true) == 0);
}
