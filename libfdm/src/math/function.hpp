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
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "fdm/properties.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// Options for compiling: the value '#' stands for in property names (engine/tank index of the
// file being loaded, -1: a '#' is an error).
struct CompileOptions {
  int hash_index = -1;
  // Non-empty: the name of the property a <function name=...> writes, instead of its name=
  // attribute (JSBSim renames a turbine's IdleThrust ... to propulsion/engine[#]/IdleThrust).
  std::string output_name;
};

struct Program;  // implementation detail (function_program.hpp)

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
// functions and terms). Same values, bit for bit, as evaluating each Function in turn, writing
// its output and adding it to its sum before the next one runs (where two different NaNs meet
// in one operation, which of them comes out is up to the compiler's operand order, here as
// there). Immutable after building; evaluation never allocates and never throws.
//
// How: every function that is a plain product (an operand followed by property, |property|,
// table and constant factors, as Function::evaluate multiplies them) becomes a list of terms;
// a product's value after its first k terms is the same double wherever those k terms are
// multiplied in the same order on the same values, so a prefix that an earlier function of the
// batch already computed (qbar * S, qbar * S * b ...) is reused from a register, as long as no
// function in between wrote a property the prefix reads. Each function then costs only its own
// trailing terms; the whole batch runs as one flat array of operations with immediate operands
// (fused forms for the common "register * property * constant -> output and sum" shape, and two
// such neighbours adding to the same sum as one operation). A 1-D table of a plain property is
// looked up inline from a record built when added (breakpoints, values and their differences,
// search buckets); one whose breakpoints equal (bit for bit) those of a table looked up earlier
// with the same unchanged input reuses that lookup's bracket (index and fraction: the same
// numbers the search would find again); the search itself starts from a bucket of breakpoints
// and walks to the one interval that holds the value, so it finds the same interval as before.
// Any other function runs as Function::evaluate; constant ones are evaluated once when added.
// add() only records a function; finish() plans the functions added since the last finish(),
// each on the state the ones before it left, and builds the operations once.
class FunctionBatch {
 public:
  FunctionBatch();  // empty: evaluates nothing
  // Move-only: the operations point into the batch's own table records.
  FunctionBatch(const FunctionBatch&) = delete;
  FunctionBatch& operator=(const FunctionBatch&) = delete;
  FunctionBatch(FunctionBatch&&) noexcept = default;
  FunctionBatch& operator=(FunctionBatch&&) noexcept = default;
  // Appends `f`; after it is evaluated its value goes to f.output() (if any, before the next
  // function runs) and is added to sums[slot] (slot < 0: to no sum).
  // Only records it: finish() plans the batch, once all functions are added.
  void add(const Function& f, int slot = -1);
  // Plans and builds the operations of every function added (the same plan, function by
  // function in the order added, however the adds and finishes interleave). Call it after the
  // last add() and before evaluate(); again after adding more.
  void finish();
  std::size_t size() const { return items_.size(); }
  // Evaluates every function in order on `values` (see Function::evaluate), writing outputs
  // and adding to `sums` (which must hold every slot given to add() and must not overlap
  // `values`). Throws std::logic_error, evaluating nothing, if add() was called since the last
  // finish().
  void evaluate(double* values, Rng* rng, double* sums) const;
  // Number of operations of the compiled batch (for tests and diagnostics).
  std::size_t operation_count() const { return ops_.size(); }
  // Number of prefix values kept in registers (for tests and diagnostics).
  int register_count() const { return registers_; }

  // One factor of a product: kind (see function_batch.cpp), a property index or table header offset,
  // a constant, and the table's program data.
  struct Term {
    std::uint8_t kind = 0;
    std::int32_t a = 0;
    double c = 0.0;
    const double* data = nullptr;
    std::int32_t table_id = -1;  // tables equal in content (and inputs) share an id
  };
  // One flat operation of the compiled batch (see function_batch.cpp).
  struct Instr {
    const void* l = nullptr;  // where evaluate() runs it (set by build() from code)
    std::uint8_t code = 0;
    std::uint16_t r = 0;  // register read
    std::int32_t a = 0;
    std::int32_t b = 0;
    std::int32_t d = 0;   // register written
    std::int32_t o = 0;   // output property
    std::int32_t s = 0;   // sum slot
    std::int32_t e = 0;   // a second register written; a 1-D table's record (see function_batch.cpp)
    std::int32_t p = 0;   // the sum slot whose running total is stored first (see function_batch.cpp)
    std::int32_t ti = 0;  // a 1-D table's input property
    std::int32_t tk = 0;  // a 1-D table's bracket slot
    union {
      double c;
      const double* t;
    };
    double c2 = 0.0;      // the second function's constant of a paired operation
    Instr() : c(0.0) {}
  };

 private:
  struct Item {
    std::vector<Term> terms;  // empty: a general or constant function
    bool negative = false;
    bool constant = false;
    double value = 0.0;      // constant functions
    std::int32_t general = -1;
    PropertyIndex output = kNoProperty;
    std::int32_t slot = -1;
  };
  // Load-time planning (see function_batch.cpp): a node of the trie of product prefixes, and what
  // each item takes from it.
  struct TrieNode {
    std::vector<PropertyIndex> reads;  // properties the prefix reads
    bool needed = false;               // a later product starts from it: kept in a register
    int reg = -1;                      // numbered as they become needed
    std::size_t item = 0;              // the item that computes it
  };
  struct Plan {
    int start = -1;            // node loaded from a register (-1: load the first term)
    std::size_t matched = 0;   // leading terms that are existing nodes
    std::vector<int> created;  // nodes of the terms after those
  };
  void plan_item(std::size_t index);  // plans items_[index], the items before it planned
  void build();      // emits the items not yet emitted and joins them into ops_
  std::int32_t table_id(const double* data, std::int32_t header);
  std::int32_t table1_record(const double* table);
  Instr item_op(const Term& t, bool mul);
  std::vector<Item> items_;
  std::vector<Plan> plans_;
  // Each item's fused operations, emitted once (again only when a node it computes becomes
  // needed, which adds a save); empty: to emit.
  std::vector<std::vector<Instr>> seqs_;
  std::vector<TrieNode> nodes_;
  std::map<std::tuple<int, int, std::int64_t>, int> children_;  // (parent, kind, key) -> node
  int needed_ = 0;
  std::vector<Instr> ops_ = std::vector<Instr>(1);  // an empty batch: just the end
  // Records of the 1-D tables looked up inline (breakpoints, values and differences, search
  // starts: see function_batch.cpp), by the table's data in its program (-1: not eligible).
  std::vector<double> t1data_;
  std::map<const double*, std::int32_t> t1records_;
  std::vector<Function> functions_;  // every function added (keeps the programs alive)
  std::vector<std::vector<double>> table_keys_;  // content of each distinct table (table_id)
  int registers_ = 0;
  std::size_t planned_ = 0;  // items planned by finish() so far
  // The axis sums run in a register: the slot loaded before the first operation and the one
  // stored at the end (-1: none).
  std::int32_t first_slot_ = -1;
  std::int32_t last_slot_ = -1;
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
