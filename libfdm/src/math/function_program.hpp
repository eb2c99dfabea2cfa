#pragma once
// The compiled form of a JSBSim <function> / <table> (private to libfdm's math/): the Program a
// Function holds, its 16-byte nodes and operations, the table lookups on its data vector and
// the arithmetic of each operation. Shared by the compiler (function_compiler.cpp), the
// evaluator (function.cpp) and the batch (function_batch.cpp).
//
//   const Program& p = ...;                 // from compile_function()
//   double y = function_program::run(p, values, rng);

#include <cmath>
#include <cstdint>
#include <vector>

#include "math/function.hpp"

namespace fdm::internal {

namespace function_program {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxStack = 256;     // evaluation stack slots (doubles on the C++ stack)
constexpr int kMaxArguments = 65535;

enum class Op : std::uint8_t {
  // operands
  Const, Prop, NegProp, Random, URandom,
  // control flow: `a` is a relative jump (next node = this + a + 1); JumpIfZero pops a logical
  // value and jumps when it reads as false
  JumpIfZero, Jump,
  // one argument
  Sqrt, ToRadians, ToDegrees, Exp, Log2, Ln, Log10, Abs, Sign, Sin, Cos, Tan, Asin, Acos, Atan,
  Fraction, Integer, Floor, Ceil, Not,
  // two arguments
  Quotient, Pow, Atan2, Mod, Fmod, RoundMultiple, Lt, Le, Gt, Ge, Eq, Nq,
  // n arguments
  Sum, Difference, Product, Min, Max, Avg, And, Or, Switch, Interpolate1d,
  // table lookups: `a` is the table's offset in the data vector; 1-3 arguments
  Table,
  // accumulating operands: a <product> or <sum> compiles to its first argument followed, per
  // further argument, by one of these (an operand folded into the top of the stack) or by the
  // argument's own nodes and MulTop/AddTop; each folds into the running value in argument
  // order, as the n-ary operation would (same rounding)
  MulProp, MulNegProp, MulConst, AddProp, AddNegProp, AddConst,
  // |property a| (an <abs> of a plain property), pushed or folded into the top
  AbsProp, MulAbsProp, AddAbsProp,
  // a table whose independent variables are read here: `a` is the offset of a header
  // [dim, var0, neg0, var1, neg1, var2, neg2] followed by the table itself; pushed or folded
  TableP, MulTableP, AddTableP,
  // pops the top and folds it into the value below it
  MulTop, AddTop,
};

// True for the nodes that read property `a`.
constexpr bool reads_property(Op op) {
  return op == Op::Prop || op == Op::NegProp || op == Op::MulProp || op == Op::MulNegProp ||
         op == Op::AddProp || op == Op::AddNegProp || op == Op::AbsProp || op == Op::MulAbsProp ||
         op == Op::AddAbsProp;
}

// True for the nodes that look up a table with a header (TableP and its folded forms).
constexpr bool is_table_p(Op op) {
  return op == Op::TableP || op == Op::MulTableP || op == Op::AddTableP;
}
constexpr int kTableHeader = 7;  // [dim, var0, neg0, var1, neg1, var2, neg2]

struct Node {
  Op op = Op::Const;
  std::uint16_t argc = 0;  // arguments popped (n-ary operations, tables)
  std::int32_t a = 0;      // property index, jump offset, or offset in the data vector of a
                           // table or of random/urandom's two parameters
  double v = 0.0;          // constant value (Const)
};
static_assert(sizeof(Node) == 16, "program nodes should stay 16 bytes");

}  // namespace function_program
using namespace function_program;

struct Program {
  std::vector<Node> nodes;
  std::vector<double> data;  // table breakpoints and values, random/urandom parameters
  std::vector<PropertyIndex> inputs;
  bool constant = true;
  // True when the program is one operand followed only by MulProp/MulNegProp/MulConst nodes
  // (a <product> of plain operands, the most common aerodynamic coefficient): evaluated by a
  // tight loop instead of the stack machine, in the same order (same rounding).
  bool plain_product = false;
  // The flat form of most plain products, [head] [property factors] [one table]? [constants]:
  // head, times each factor in order (an index ~i reads |values[i]|), times the table, times each
  // constant in order, negated at the end if an odd number of factors were negated properties
  // (x * -y == -(x * y) exactly, so the sign can wait). Same value, bit for bit, as the nodes.
  bool flat = false;
  Op head = Op::Const;            // Const, Prop, AbsProp or TableP
  double head_constant = 0.0;
  std::int32_t head_a = 0;
  std::vector<std::int32_t> factors;
  std::int32_t table = -1;        // TableP header offset, -1: none
  std::vector<double> constants;
  bool negative = false;
};

namespace function_program {

// ---------------------------------------------------------------------------------------------
// Table lookups. Layout at offset o of the data vector:
//   1-D: [1, n, x[n], y[n]]
//   2-D: [2, nr, nc, rowkeys[nr], colkeys[nc], values[nr*nc] row-major]
//   3-D: [3, nt, breakpoints[nt], offsets[nt] of 2-D sub-tables in the same vector]

struct Bracket {
  int i;     // lower index
  double f;  // fraction towards i+1; 0 means exactly element i (i+1 not read)
};

[[gnu::always_inline]] inline Bracket bracket(const double* x, int n, double v) {
  if (!(v > x[0])) return {0, 0.0};  // below the range (or NaN): held at the first breakpoint
  if (v >= x[n - 1]) return {n - 1, 0.0};
  // x[0] < v < x[n-1], so n >= 2.
  int lo = 0;
  if (n <= 8) {
    while (x[lo + 1] <= v) ++lo;
  } else {
    // A guess that is right for evenly spaced breakpoints, then a walk to the one lo with
    // x[lo] <= v < x[lo+1] (breakpoints strictly increase): the same lo as a binary search,
    // found in fewer steps for the usual near-even tables.
    lo = static_cast<int>((v - x[0]) / (x[n - 1] - x[0]) * (n - 1));
    if (lo > n - 2) lo = n - 2;
    while (lo > 0 && v < x[lo]) --lo;
    while (x[lo + 1] <= v) ++lo;
  }
  return {lo, (v - x[lo]) / (x[lo + 1] - x[lo])};
}

inline double lerp_at(const double* y, Bracket b) {
  return b.f == 0.0 ? y[b.i] : y[b.i] + b.f * (y[b.i + 1] - y[b.i]);
}

inline double lookup_1d(const double* t, double row) {
  const int n = static_cast<int>(t[1]);
  const double* x = t + 2;
  return lerp_at(x + n, bracket(x, n, row));
}

inline double lookup_2d(const double* t, double row, double column) {
  const int nr = static_cast<int>(t[1]);
  const int nc = static_cast<int>(t[2]);
  const double* r = t + 3;
  const double* c = r + nr;
  const double* v = c + nc;
  const Bracket br = bracket(r, nr, row);
  const Bracket bc = bracket(c, nc, column);
  const double lower = lerp_at(v + static_cast<std::ptrdiff_t>(br.i) * nc, bc);
  if (br.f == 0.0) return lower;
  const double upper = lerp_at(v + static_cast<std::ptrdiff_t>(br.i + 1) * nc, bc);
  return lower + br.f * (upper - lower);
}

inline double lookup_3d(const double* base, const double* t, double row, double column,
                        double table) {
  const int nt = static_cast<int>(t[1]);
  const double* bp = t + 2;
  const double* offsets = bp + nt;
  const Bracket bt = bracket(bp, nt, table);
  const double lower = lookup_2d(base + static_cast<std::ptrdiff_t>(offsets[bt.i]), row, column);
  if (bt.f == 0.0) return lower;
  const double upper =
      lookup_2d(base + static_cast<std::ptrdiff_t>(offsets[bt.i + 1]), row, column);
  return lower + bt.f * (upper - lower);
}

inline double lookup(const double* base, std::int32_t offset, double row, double column,
                     double table) {
  const double* t = base + offset;
  switch (static_cast<int>(t[0])) {
    case 1: return lookup_1d(t, row);
    case 2: return lookup_2d(t, row, column);
    default: return lookup_3d(base, t, row, column, table);
  }
}

// A TableP lookup: reads the independent variables named in the header at `header`.
inline double lookup_p(const double* base, std::int32_t header, const double* values) {
  const double* h = base + header;
  auto var = [&](int d) {
    const double x = values[static_cast<std::ptrdiff_t>(h[1 + 2 * d])];
    return h[2 + 2 * d] != 0.0 ? -x : x;
  };
  const double* t = h + kTableHeader;
  switch (static_cast<int>(h[0])) {
    case 1: return lookup_1d(t, var(0));
    case 2: return lookup_2d(t, var(0), var(1));
    default: return lookup_3d(base, t, var(0), var(1), var(2));
  }
}

// ---------------------------------------------------------------------------------------------
// Operations on popped arguments.

inline double truth(bool b) { return b ? 1.0 : 0.0; }

// JSBSim reads a logical input as false when its magnitude is below 1e-9 (and as true
// otherwise; JSBSim rejects magnitudes above 1 at run time, which evaluation here cannot do).
constexpr double kFalseBelow = 1e-9;
inline bool is_true(double x) { return std::fabs(x) >= kFalseBelow; }

// Logarithms of non-positive numbers give -HUGE_VAL, as in JSBSim, rather than NaN.
inline double safe_log(double x) { return x > 0.0 ? std::log(x) : -HUGE_VAL; }
inline double safe_log2(double x) { return x > 0.0 ? std::log2(x) : -HUGE_VAL; }
inline double safe_log10(double x) { return x > 0.0 ? std::log10(x) : -HUGE_VAL; }

// (function.cpp)
double interpolate1d(const double* args, int argc);

[[gnu::always_inline]] inline double apply(const Node& n, const double* args, const double* data) {
  const int argc = n.argc;
  const double x = argc > 0 ? args[0] : 0.0;
  const double y = argc > 1 ? args[1] : 0.0;
  switch (n.op) {
    case Op::Sqrt: return std::sqrt(x);
    case Op::ToRadians: return x * (kPi / 180.0);
    case Op::ToDegrees: return x * (180.0 / kPi);
    case Op::Exp: return std::exp(x);
    case Op::Log2: return safe_log2(x);
    case Op::Ln: return safe_log(x);
    case Op::Log10: return safe_log10(x);
    case Op::Abs: return std::fabs(x);
    case Op::Sign: return x < 0.0 ? -1.0 : 1.0;
    case Op::Sin: return std::sin(x);
    case Op::Cos: return std::cos(x);
    case Op::Tan: return std::tan(x);
    case Op::Asin: return std::asin(std::clamp(x, -1.0, 1.0));
    case Op::Acos: return std::acos(std::clamp(x, -1.0, 1.0));
    case Op::Atan: return std::atan(x);
    case Op::Fraction: {
      double integral;
      return std::modf(x, &integral);
    }
    case Op::Integer: {
      double integral;
      std::modf(x, &integral);
      return integral;
    }
    case Op::Floor: return std::floor(x);
    case Op::Ceil: return std::ceil(x);
    case Op::Not: return truth(!is_true(x));
    case Op::Quotient: return y != 0.0 ? x / y : HUGE_VAL;
    case Op::Pow: return std::pow(x, y);
    case Op::Atan2: return std::atan2(x, y);
    case Op::Mod: {
      const double d = std::trunc(y);
      return d != 0.0 ? std::fmod(std::trunc(x), d) : 0.0;
    }
    case Op::Fmod: return std::fmod(x, y);
    case Op::RoundMultiple: return y != 0.0 ? std::round(x / y) * y : x;
    case Op::Lt: return truth(x < y);
    case Op::Le: return truth(x <= y);
    case Op::Gt: return truth(x > y);
    case Op::Ge: return truth(x >= y);
    case Op::Eq: return truth(x == y);
    case Op::Nq: return truth(x != y);
    case Op::Sum: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s += args[i];
      return s;
    }
    case Op::Difference: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s -= args[i];
      return s;
    }
    case Op::Product: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s *= args[i];
      return s;
    }
    case Op::Min: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s = std::min(s, args[i]);
      return s;
    }
    case Op::Max: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s = std::max(s, args[i]);
      return s;
    }
    case Op::Avg: {
      double s = args[0];
      for (int i = 1; i < argc; ++i) s += args[i];
      return s / argc;
    }
    case Op::And: {
      for (int i = 0; i < argc; ++i)
        if (!is_true(args[i])) return 0.0;
      return 1.0;
    }
    case Op::Or: {
      for (int i = 0; i < argc; ++i)
        if (is_true(args[i])) return 1.0;
      return 0.0;
    }
    case Op::Switch: {
      const int choices = argc - 1;
      const double sel = x + 0.5;
      int k = sel >= 0.0 && sel < static_cast<double>(choices) ? static_cast<int>(sel)
              : sel >= static_cast<double>(choices)             ? choices - 1
                                                                : 0;
      return args[1 + k];
    }
    case Op::Interpolate1d: return interpolate1d(args, argc);
    case Op::Table: return lookup(data, n.a, x, y, argc > 2 ? args[2] : 0.0);
    default: return 0.0;  // operands and jumps are handled by the caller
  }
}

// Runs the stack machine on the nodes of `p` (function.cpp).
double run(const Program& p, const double* values, Rng* rng);

}  // namespace function_program

}  // namespace fdm::internal
