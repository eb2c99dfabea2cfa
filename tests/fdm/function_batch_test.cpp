// FunctionBatch's flat program (shared product prefixes, fused operations, shared table brackets)
// against evaluating each Function in turn: the same bits for every value, output and sum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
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
    batch.finish();  // planned after every add: the plan of one finish() at the end (checked below)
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

  // differences() over `trials` random fillings of `values` from `in` (any generator with next()).
  template <class Gen>
  int random_differences(std::vector<double>& values, Gen& in, int trials) const {
    int n = 0;
    for (int trial = 0; trial < trials; ++trial) {
      for (double& x : values) x = in.next();
      n += differences(values);
    }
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
    bad += set.random_differences(v, in, 3000);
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
  bad += set.random_differences(v, in, 2000);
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
  bad += set.random_differences(v, in, 3000);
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

TEST_CASE("FunctionBatch: 1-D tables looked up inline (uneven and crowded breakpoints, one and two "
          "rows, a -0 value), fused prefix-and-table operations, kept brackets read back in "
          "every form and paired functions equal evaluating each function in turn, bit for bit",
          "[fdm][function]") {
  Set set;
  auto table = [](const char* input, const std::string& rows) {
    return "<table><independentVar>" + std::string(input) + "</independentVar><tableData>" + rows +
           "</tableData></table>";
  };
  // uneven: 4 000 fine buckets; crowded: a gap of 1e-9 in a width of 3 (the buckets capped,
  // longer walks); twin: the breakpoints of uneven, other values (its bracket is reused)
  const std::string uneven_rows = "-1 0.5\n-0.999 0.25\n-0.5 -1.5\n0 0\n0.001 2\n0.002 2.5\n0.5 -3\n3 4";
  const std::string uneven = table("t/alpha", uneven_rows);
  const std::string twin = table("t/alpha", "-1 1\n-0.999 -2\n-0.5 3\n0 -4\n0.001 5\n0.002 -6\n0.5 7\n3 -8");
  const std::string crowded = table("t/beta", "0 1\n1e-9 2\n1 -3\n2 0.5\n3 1.5");
  const std::string one_row = table("t/beta", "0.5 7");
  const std::string two_rows = table("t/alpha", "0 1\n1 -1");
  // a -0 value: looked up as before (not inline), whatever the neighbours
  const std::string minus_zero = table("t/alpha", "-1 -0\n0 1\n1 2");
  // q*s*uneven: values[a] * values[b], saved, times the table (search, kept)
  set.add("<function name='t/f1'><product><p>t/q</p><p>t/s</p>" + uneven + "</product></function>", 0);
  // reg * twin (kept bracket)
  set.add("<function name='t/f2'><product><p>t/q</p><p>t/s</p>" + twin + "</product></function>", 0);
  // r*s saved, times twin (kept bracket), in one operation; r*s reused by f4
  set.add("<function name='t/f3'><product><p>t/r</p><p>t/s</p>" + twin + "</product></function>", 0);
  set.add("<function name='t/f4'><product><p>t/r</p><p>t/s</p><p>t/x</p><v>2</v></product></function>", 0);
  // q*s*w saved, times uneven (kept bracket); q*s*w reused by f6
  set.add("<function name='t/f5'><product><p>t/q</p><p>t/s</p><p>t/w</p>" + uneven + "</product></function>", 1);
  set.add("<function name='t/f6'><product><p>t/q</p><p>t/s</p><p>t/w</p><v>3</v></product></function>", 1);
  // a table alone (kept bracket), a table in the middle of a product (kept bracket), x * table
  set.add("<function name='t/f7'>" + twin + "</function>", 1);
  set.add("<function name='t/f8'><product><p>t/x</p>" + twin + "<p>t/w</p><v>0.5</v></product></function>", 2);
  set.add("<function name='t/f9'><product><p>t/w</p>" + crowded + "</product></function>", 2);
  set.add("<function name='t/f10'><product><p>t/q</p>" + one_row + "<p>t/x</p></product></function>", 2);
  set.add("<function name='t/f11'><product><p>t/q</p>" + two_rows + "</product></function>", 2);
  set.add("<function name='t/f12'><product><p>t/q</p><p>t/s</p>" + minus_zero + "</product></function>", 2);
  set.add("<function name='t/f13'>" + crowded + "</function>", -1);
  // pairs: reg*prop*c twice, reg*|prop|*c twice, reg*c twice (the first switching the sum),
  // then three in a row, and neighbours in different sums (not paired)
  set.add("<function name='t/p1'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>0.1</v></product></function>", 0);
  set.add("<function name='t/p2'><product><p>t/q</p><p>t/s</p><p>t/w</p><v>0.2</v></product></function>", 0);
  set.add("<function name='t/p3'><product><p>t/q</p><p>t/s</p><abs><p>t/x</p></abs><v>0.3</v></product></function>", 1);
  set.add("<function name='t/p4'><product><p>t/q</p><p>t/s</p><abs><p>t/p1</p></abs><v>0.4</v></product></function>", 1);
  set.add("<function name='t/p5'><product><p>t/q</p><p>t/s</p><v>0.5</v></product></function>", 2);
  set.add("<function name='t/p6'><product><p>t/r</p><p>t/s</p><v>0.6</v></product></function>", 2);
  set.add("<function name='t/p7'><product><p>t/q</p><p>t/s</p><v>0.7</v></product></function>", 2);
  set.add("<function name='t/p8'><product><p>t/q</p><p>t/s</p><p>t/p7</p><v>0.8</v></product></function>", 0);
  set.add("<function name='t/p9'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>0.9</v></product></function>", 1);
  // rewrites the tables' input: the lookups after it search again
  set.add("<function name='t/alpha'><sum><p>t/alpha</p><v>0.001</v></sum></function>", -1);
  set.add("<function name='t/f14'><product><p>t/q</p><p>t/s</p>" + twin + "</product></function>", 1);
  set.add("<function name='t/f15'><product><p>t/q</p><p>t/s</p>" + uneven + "</product></function>", 1);
  // q*s saved, then three pairs, then two: 11 functions in 7 operations and the end
  Set pairs;
  pairs.add("<function name='t/a'><product><p>t/q</p><p>t/s</p><v>0.5</v></product></function>", 0);
  pairs.add("<function name='t/b'><product><p>t/q</p><p>t/s</p><p>t/x</p><v>0.1</v></product></function>", 1);
  pairs.add("<function name='t/c'><product><p>t/q</p><p>t/s</p><p>t/w</p><v>0.2</v></product></function>", 1);
  pairs.add("<function name='t/d'><product><p>t/q</p><p>t/s</p><abs><p>t/x</p></abs><v>0.3</v></product></function>", 1);
  pairs.add("<function name='t/e'><product><p>t/q</p><p>t/s</p><abs><p>t/c</p></abs><v>0.4</v></product></function>", 1);
  pairs.add("<function name='t/f'><product><p>t/q</p><p>t/s</p><v>0.6</v></product></function>", 0);
  pairs.add("<function name='t/g'><product><p>t/q</p><p>t/s</p><v>0.7</v></product></function>", 0);
  // and two that save their prefix for the two after them: two more pairs
  pairs.add("<function name='t/h'><product><p>t/q</p><p>t/s</p><p>t/y</p><v>0.8</v></product></function>", 2);
  pairs.add("<function name='t/i'><product><p>t/q</p><p>t/s</p><p>t/z</p><v>0.9</v></product></function>", 2);
  pairs.add("<function name='t/j'><product><p>t/q</p><p>t/s</p><p>t/y</p><p>t/h</p><v>2</v></product></function>", 2);
  pairs.add("<function name='t/k'><product><p>t/q</p><p>t/s</p><p>t/z</p><p>t/j</p><v>3</v></product></function>", 2);
  CHECK(pairs.batch.operation_count() == 8);
  {
    std::vector<double> w = pairs.catalog.make_values();
    Inputs in;
    int bad = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      for (double& x : w) x = in.next();
      bad += pairs.differences(w);
    }
    CHECK(bad == 0);
  }

  std::vector<double> v = set.catalog.make_values();
  auto at = [&](const char* n) -> double& { return v[static_cast<std::size_t>(set.catalog.find(n))]; };
  // every breakpoint, its neighbouring doubles and points between, in and out of the ranges
  std::vector<double> probes;
  for (const double x : {-1.0, -0.999, -0.5, 0.0, 0.001, 0.002, 0.5, 3.0, 1e-9, 1.0, 2.0}) {
    probes.insert(probes.end(), {x, std::nextafter(x, -HUGE_VAL), std::nextafter(x, HUGE_VAL),
                                 x + 0.37e-3, x - 0.61e-3, -x});
  }
  probes.insert(probes.end(), {-7.0, 9.0, -0.0, 0.9995e-3, 2.9999999, 5e-10});
  int bad_probes = 0;
  for (const double alpha : probes) {
    for (const double beta : probes) {
      for (double& x : v) x = 1.0;
      at("t/q") = 61.3;
      at("t/s") = -21.52;
      at("t/r") = 0.75;
      at("t/x") = -0.0371;
      at("t/w") = 3.5;
      at("t/alpha") = alpha;
      at("t/beta") = beta;
      bad_probes += set.differences(v, true);
    }
  }
  CHECK(bad_probes == 0);
  // random inputs with 0, -0, NaN and infinities
  Inputs in;
  int bad = 0;
  bad += set.random_differences(v, in, 3000);
  CHECK(bad == 0);
  in.nan = false;
  int strict_bad = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    for (double& x : v) x = in.next();
    strict_bad += set.differences(v, true, {in.next(), -0.0, 1e300});
  }
  CHECK(strict_bad == 0);
}

TEST_CASE("FunctionBatch: a batch can be moved and keeps its values; adding functions one by one "
          "gives the same values as the finished batch at every stage", "[fdm][function]") {
  const auto file = test_paths::source_dir() / "data" / "aircraft" / "tactical_uav" / "tactical_uav.xml";
  const fdm::xml::Document doc = fdm::xml::load_file(file);
  Set set;
  int axis = 0;
  Inputs in;
  in.nan = false;
  for (const auto& ax : doc.root().child("aerodynamics").children("axis")) {
    for (const auto& f : ax.children("function")) {
      set.add(f, axis);
      // the batch so far equals the functions so far (planned incrementally)
      std::vector<double> v = set.catalog.make_values();
      for (double& x : v) x = in.next();
      CHECK(set.differences(v, true) == 0);
    }
    ++axis;
  }
  std::vector<double> v = set.catalog.make_values();
  for (double& x : v) x = in.next();
  std::vector<double> a = v, b = v;
  std::vector<double> sums_a(6, 0.0), sums_b(6, 0.0);
  set.batch.evaluate(a.data(), nullptr, sums_a.data());
  FunctionBatch moved = std::move(set.batch);
  moved.evaluate(b.data(), nullptr, sums_b.data());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(sums_a.data(), sums_b.data(), sums_a.size() * sizeof(double)) == 0);

  // The same functions added all at once and finished once: the same operations, registers and
  // bits as the batch finished after every add (outputs, sums, NaNs included).
  FunctionBatch once;
  for (std::size_t i = 0; i < set.functions.size(); ++i) once.add(set.functions[i], set.slots[i]);
  // unfinished: refused with a clear error, nothing written
  {
    std::vector<double> c = v;
    std::vector<double> sums_c(6, 0.0);
    CHECK_THROWS_WITH(once.evaluate(c.data(), nullptr, sums_c.data()),
                      Catch::Contains("not finished") && Catch::Contains("finish()"));
    CHECK(std::memcmp(c.data(), v.data(), v.size() * sizeof(double)) == 0);
    CHECK(sums_c == std::vector<double>(6, 0.0));
  }
  once.finish();
  once.finish();  // nothing added since: unchanged
  CHECK(once.size() == moved.size());
  CHECK(once.operation_count() == moved.operation_count());
  CHECK(once.register_count() == moved.register_count());
  int bad = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    for (double& x : v) x = in.next();
    if (trial % 3 == 0) {
      v[static_cast<std::size_t>(trial) % v.size()] = std::numeric_limits<double>::quiet_NaN();
    }
    std::vector<double> c = v, e = v;
    std::vector<double> sums_c(6, 0.0), sums_e(6, 0.0);
    moved.evaluate(c.data(), nullptr, sums_c.data());
    once.evaluate(e.data(), nullptr, sums_e.data());
    bad += std::memcmp(c.data(), e.data(), c.size() * sizeof(double)) != 0;
    bad += std::memcmp(sums_c.data(), sums_e.data(), sums_c.size() * sizeof(double)) != 0;
  }
  CHECK(bad == 0);
  // adding after finish(): unfinished again until the next finish(), which plans only the new one
  once.add(set.functions[0], 1);
  {
    std::vector<double> c = v;
    std::vector<double> sums_c(6, 0.0);
    CHECK_THROWS_AS(once.evaluate(c.data(), nullptr, sums_c.data()), std::logic_error);
  }
  once.finish();
  CHECK(once.size() == moved.size() + 1);
}
