// Private to libfdm: JSBSim <function> and <table> compiled to a flat program that reads
// property values by index.
//
//   fdm::PropertyCatalog catalog;
//   auto f = fdm::internal::compile_function(element, catalog);   // <function name="...">
//   double v = f.evaluate(values.data());
//   if (f.output() != fdm::kNoProperty) values[f.output()] = v;
//
// Elements understood (JSBSim names and semantics):
//   operands   property/p (text is a property name; a leading '-' negates, '#' is replaced by
//              CompileOptions::hash_index), value/v (a number), pi, table/t, a nested function.
//   0 args     pi, random (gaussian; attributes mean= default 0, stddev= default 1), urandom
//              (uniform; lower= default -1, upper= default 1). seed= is accepted but unused: draws
//              come from the model instance's own seeded generator.
//   1 arg      sqrt, toradians, todegrees, exp, log2, ln, log10 (the logarithms of x <= 0 give
//              -HUGE_VAL as in JSBSim), abs, sign (-1 if x < 0 else 1), sin, cos, tan, asin, acos
//              (argument clamped to [-1, 1], where JSBSim would give NaN), atan, fraction,
//              integer (both from modf: remainder and trunc), floor, ceil, not.
//   2 args     quotient (x/0 gives +HUGE_VAL as JSBSim), pow, atan2 (atan2(first, second)), mod
//              (integer parts, remainder with the sign of the dividend; 0 when the divisor's
//              integer part is 0), fmod, roundmultiple (round(x/y)*y), lt, le, gt, ge, eq, nq.
//   >= 1 arg   sum, difference (first minus the rest), product, min, max, avg, and, or.
//   2-3 args   ifthen (condition, value if true, value if false, default 0; only the branch
//              taken is evaluated).
//   >= 2 args  switch (the first argument, rounded to the nearest integer and clamped to the
//              range, selects one of the others, 0-based).
//   >= 5 args  interpolate1d (x, then x0 y0 x1 y1 ...: linear, held at the ends).
// Logical results are 1 or 0; a logical input (and, or, not, ifthen) is false when its magnitude
// is below 1e-9 and true otherwise, as JSBSim reads them (JSBSim rejects magnitudes above 1 at
// run time; here they are true, since evaluation never fails). Not supported: JSBSim's
// rotation_* helpers for skydiver models, which its function documentation does not list.
// <description> children are ignored everywhere.
//
// Tables: 1-D (rows "key value"), 2-D (first line column breakpoints, then rows
// "rowkey v1 v2 ..."), 3-D (several <tableData breakPoint="x">, each a 2-D table, which may
// differ in breakpoints; the attribute may also be spelled breakpoint).
// <independentVar lookup="row|column|table"> (default row) names the property (or '-property')
// read for each dimension. Breakpoints must be strictly increasing. Lookups interpolate linearly
// in each dimension and are clamped at the ends (a NaN lookup value reads the first breakpoint).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// Options for compiling: the value '#' stands for in property names (engine/tank index of the
// file being loaded, -1: a '#' is an error).
struct CompileOptions {
  int hash_index = -1;
};

struct Program;  // implementation detail (function.cpp)

// A compiled expression. Cheap to copy (shares its immutable program); evaluation never throws
// and never allocates.
class Function {
 public:
  Function() = default;  // evaluates to 0
  Function(const Function&) = default;
  Function& operator=(const Function&) = default;
  Function(Function&&) noexcept = default;
  Function& operator=(Function&&) noexcept = default;
  // Evaluates the expression on an instance's property values: `values` must hold at least as
  // many entries as the catalog had properties when this function was compiled.
  // `rng` is used only by random/urandom (nullptr: they give 0).
  double evaluate(const double* values, Rng* rng = nullptr) const;
  // True if the expression reads no property and no random source.
  bool is_constant() const;
  // The property the function's name= attribute declares (kNoProperty if none): callers write
  // the value there after evaluating, so other functions can read it.
  PropertyIndex output() const { return output_; }
  // Properties the expression reads (sorted, unique): for dependency ordering by callers.
  const std::vector<PropertyIndex>& inputs() const;
  // Number of program nodes (0 for a default-constructed function); for tests and diagnostics.
  std::size_t size() const;

 private:
  friend Function compile_function(const xml::Element&, PropertyCatalog&, const CompileOptions&);
  friend Function compile_table(const xml::Element&, PropertyCatalog&, const CompileOptions&);
  friend Function constant_function(double);
  friend Function property_function(PropertyIndex, bool);
  friend Function compile_value_or_property(const xml::Element&, PropertyCatalog&,
                                            const CompileOptions&);
  friend class FunctionBatch;
  std::shared_ptr<const Program> program_;
  PropertyIndex output_ = kNoProperty;
};

// Functions evaluated together in one pass, in the order added (a definition's aerodynamic
// functions and terms): the common flat products run from one contiguous table without a call
// per function; any other function runs as Function::evaluate. Same values, bit for bit, as
// evaluating each Function in turn. Immutable after building; evaluation never allocates.
class FunctionBatch {
 public:
  // Appends `f`; after it is evaluated its value goes to f.output() (if any, before the next
  // function runs) and is added to sums[slot] (slot < 0: to no sum).
  void add(const Function& f, int slot = -1);
  std::size_t size() const { return entries_.size(); }
  // Evaluates every function in order on `values` (see Function::evaluate), writing outputs
  // and adding to `sums` (which must hold every slot given to add()).
  void evaluate(double* values, Rng* rng, double* sums) const;

 private:
  struct Entry {
    // 0: as `kind` says; else 1 + ((factors * 3 + constants) * 2 + table) * 2 + (kind == 2):
    // a flat entry with a property head, at most 4 factors (in f) and 2 constants (in c),
    // evaluated by straight-line code for that shape.
    std::uint8_t shape = 0;
    std::int32_t f[4] = {0, 0, 0, 0};
    double c[2] = {0.0, 0.0};
    std::uint8_t kind = 0;      // 0: flat, 1: general (functions_[general])
    std::uint8_t head = 0;      // flat: 0 constant, 1 property, 2 |property|, 3 table
    bool negative = false;
    std::int32_t head_a = 0;
    double head_constant = 0.0;
    std::int32_t first_factor = 0, factor_count = 0;
    std::int32_t first_constant = 0, constant_count = 0;
    std::int32_t table = -1;    // TableP header offset in *data
    const double* data = nullptr;  // the program's data (kept alive by functions_)
    std::int32_t general = -1;
    PropertyIndex output = kNoProperty;
    std::int32_t slot = -1;
  };
  std::vector<Entry> entries_;
  std::vector<std::int32_t> factors_;
  std::vector<double> constants_;
  std::vector<Function> functions_;  // every function added (keeps the programs alive)
};

// Compiles a <function> element (its one math child), or directly any math element (<sum>,
// <table>, <property>, <value> ...). Properties read are interned into `catalog` (forward
// references are fine). Throws XmlError naming file and line for an unknown operation, a wrong
// number of arguments, a malformed table.
Function compile_function(const xml::Element& element, PropertyCatalog& catalog,
                          const CompileOptions& options = {});

// Compiles a <table> element whose independentVars are properties. Its name= attribute, if any,
// becomes output().
Function compile_table(const xml::Element& element, PropertyCatalog& catalog,
                       const CompileOptions& options = {});

// A function that returns `value`.
Function constant_function(double value);

// A function that reads property `index` (negated if `negate`).
Function property_function(PropertyIndex index, bool negate = false);

// Parses a property reference as FCS inputs and functions write it: optional leading '-',
// '#' replaced by options.hash_index. Interns it and returns (index, negate). Throws at `where`.
struct PropertyRef {
  PropertyIndex index = kNoProperty;
  bool negate = false;
  double read(const double* values) const { return negate ? -values[index] : values[index]; }
};
PropertyRef parse_property_ref(const std::string& text, PropertyCatalog& catalog,
                               const xml::Element& where, const CompileOptions& options = {});

// Compiles the content of an element that holds either a number, a property name, or a math
// element (used for FCS parameters such as <gain>, <c1>, <clipto><min>): numbers become
// constants, names become property reads.
Function compile_value_or_property(const xml::Element& element, PropertyCatalog& catalog,
                                   const CompileOptions& options = {});

// A lookup table evaluated with arguments supplied by the caller: JSBSim's "internal" tables
// (propeller C_THRUST / C_POWER against advance ratio, engine tables) whose independent
// variables the code, not the file, provides. Cheap to copy; lookups never throw.
class Table {
 public:
  Table() = default;  // an empty table: every lookup gives 0
  // 1, 2 or 3 (0 for an empty table).
  int dimension() const { return dimension_; }
  // Interpolated value, clamped at the ends. Arguments past dimension() are ignored.
  double lookup(double row, double column = 0.0, double table = 0.0) const;
  double operator()(double row, double column = 0.0, double table = 0.0) const {
    return lookup(row, column, table);
  }
  // Breakpoint range of the row dimension (for callers that want to know the table's domain).
  double row_min() const;
  double row_max() const;

 private:
  friend Table parse_table(const xml::Element&);
  std::shared_ptr<const std::vector<double>> data_;
  int dimension_ = 0;
};

// Parses the <tableData> of a <table> element (any <independentVar> is ignored). Throws XmlError
// for malformed data: non-numbers, ragged rows, breakpoints not strictly increasing.
Table parse_table(const xml::Element& table_element);

}  // namespace fdm::internal
