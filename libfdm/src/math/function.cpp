// JSBSim <function> / <table> compiler and evaluator.
//
// A function compiles to a Program: a vector of 16-byte nodes in post order, run by a small
// stack machine with a fixed-size stack on the C++ stack, plus one contiguous vector of doubles
// that holds every table's breakpoints and values. Operands push, operations pop their
// arguments and push one result; ifthen compiles to conditional jumps so only the branch taken
// runs. Sub-expressions whose operands are all constant are folded at compile time.
#include "kernels/dispatch.hpp"
#include "math/function.hpp"
#include "math/templates.hpp"

#include "xml/document_impl.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "fdm/error.hpp"

namespace fdm::internal {

namespace {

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

}  // namespace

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

namespace {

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

double interpolate1d(const double* args, int argc) {
  // args[0] is x; then pairs (x_k, y_k), k = 0 .. m-1.
  const double x = args[0];
  const int m = (argc - 1) / 2;
  const double* p = args + 1;
  if (!(x > p[0])) return p[1];
  if (x >= p[2 * (m - 1)]) return p[2 * (m - 1) + 1];
  int lo = 0, hi = m - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) >> 1;
    if (p[2 * mid] <= x) lo = mid;
    else hi = mid;
  }
  const double x0 = p[2 * lo], y0 = p[2 * lo + 1];
  const double x1 = p[2 * hi], y1 = p[2 * hi + 1];
  if (x1 == x0) return y1;
  return y0 + (x - x0) * (y1 - y0) / (x1 - x0);
}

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

double run(const Program& p, const double* values, Rng* rng) {
  double stack[kMaxStack];
  int sp = 0;
  const Node* nodes = p.nodes.data();
  const double* data = p.data.data();
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(p.nodes.size());
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const Node& n = nodes[i];
    switch (n.op) {
      case Op::Const: stack[sp++] = n.v; break;
      case Op::Prop: stack[sp++] = values[n.a]; break;
      case Op::NegProp: stack[sp++] = -values[n.a]; break;
      case Op::Random:  // mean + stddev * N(0, 1)
        stack[sp++] = rng ? data[n.a] + data[n.a + 1] * rng->gaussian() : 0.0;
        break;
      case Op::URandom:  // lower + (upper - lower) * U[0, 1)
        stack[sp++] = rng ? data[n.a] + (data[n.a + 1] - data[n.a]) * rng->uniform() : 0.0;
        break;
      case Op::JumpIfZero:
        if (!is_true(stack[--sp])) i += n.a;
        break;
      case Op::Jump: i += n.a; break;
      case Op::MulProp: stack[sp - 1] *= values[n.a]; break;
      case Op::MulNegProp: stack[sp - 1] *= -values[n.a]; break;
      case Op::MulConst: stack[sp - 1] *= n.v; break;
      case Op::AddProp: stack[sp - 1] += values[n.a]; break;
      case Op::AddNegProp: stack[sp - 1] += -values[n.a]; break;
      case Op::AddConst: stack[sp - 1] += n.v; break;
      case Op::AbsProp: stack[sp++] = std::fabs(values[n.a]); break;
      case Op::MulAbsProp: stack[sp - 1] *= std::fabs(values[n.a]); break;
      case Op::AddAbsProp: stack[sp - 1] += std::fabs(values[n.a]); break;
      case Op::TableP: stack[sp++] = lookup_p(data, n.a, values); break;
      case Op::MulTableP: stack[sp - 1] *= lookup_p(data, n.a, values); break;
      case Op::AddTableP: stack[sp - 1] += lookup_p(data, n.a, values); break;
      case Op::MulTop:
        --sp;
        stack[sp - 1] *= stack[sp];
        break;
      case Op::AddTop:
        --sp;
        stack[sp - 1] += stack[sp];
        break;
      default: {
        sp -= n.argc;
        stack[sp] = apply(n, stack + sp, data);
        ++sp;
      }
    }
  }
  return sp > 0 ? stack[0] : 0.0;
}

// ---------------------------------------------------------------------------------------------
// Table parsing.

struct DataLine {
  int line;
  std::vector<double> numbers;
};

// Splits a <tableData> into non-empty lines of numbers, each with its line in the file.
std::vector<DataLine> data_lines(const xml::Element& td) {
  // The text pieces put back on their own lines (comments between them dropped) so that line
  // numbers stay exact.
  std::string text;
  int text_line = td.line();  // the line that text's end is on
  const xml::Node* all_nodes = td.document()->nodes.data();
  for (std::int32_t i = td.raw()->first_child; i != xml::Node::kNone; i = all_nodes[i].next_sibling) {
    const xml::Node& n = all_nodes[i];
    if (n.kind == xml::Node::Kind::Text) {
      if (n.line > text_line) text.append(static_cast<std::size_t>(n.line - text_line), '\n');
      text_line = std::max(text_line, n.line) + static_cast<int>(std::count(n.value.begin(), n.value.end(), '\n'));
      text += n.value;
    } else if (n.kind == xml::Node::Kind::Element) {
      throw XmlError(td.file(), n.line, "unexpected element <" + std::string(n.value) + "> inside <tableData>");
    }
  }
  std::vector<DataLine> out;
  int line = td.line();
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view one_line = std::string_view(text).substr(pos, end - pos);
    DataLine dl{line, {}};
    for (std::size_t w = 0; w < one_line.size();) {
      while (w < one_line.size() && std::isspace(static_cast<unsigned char>(one_line[w]))) ++w;
      if (w == one_line.size()) break;
      std::size_t w_end = w;
      while (w_end < one_line.size() && !std::isspace(static_cast<unsigned char>(one_line[w_end]))) ++w_end;
      const std::string_view word = one_line.substr(w, w_end - w);
      w = w_end;
      auto v = xml::parse_number(word);
      if (!v) {
        throw XmlError(td.file(), line, "<tableData>: expected a number, found '" + std::string(word) + "'");
      }
      dl.numbers.push_back(*v);
    }
    if (!dl.numbers.empty()) out.push_back(std::move(dl));
    ++line;
    pos = end + 1;
  }
  return out;
}

std::string fmt_num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_increasing(const std::vector<double>& keys, const std::vector<int>& lines,
                        const std::string& file, const char* what) {
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (!(keys[i] > keys[i - 1])) {
      throw XmlError(file, lines[i],
                     std::string("<tableData>: ") + what + " must be strictly increasing: " +
                         fmt_num(keys[i]) + " follows " + fmt_num(keys[i - 1]));
    }
  }
}

// A parsed 1-D or 2-D table.
struct Grid {
  int dimension = 1;
  std::vector<double> rows, columns, values;  // values row-major (1-D: one per row)
};

// `expected`: 1 or 2 when the table's independentVars fix the layout, 0 to infer it (a first
// line one number shorter than the second starts a 2-D table).
Grid parse_grid(const xml::Element& td, int expected) {
  const std::vector<DataLine> lines = data_lines(td);
  if (lines.empty()) td.fail("<tableData> holds no numbers");
  Grid g;
  const std::string& file = td.file();
  const bool two_d =
      expected == 2 ||
      (expected == 0 && lines.size() >= 2 && lines[0].numbers.size() + 1 == lines[1].numbers.size());
  if (two_d && lines.size() < 2) {
    td.fail("<tableData>: a 2-D table needs a line of column breakpoints and at least one row");
  }
  std::vector<int> row_lines;
  if (!two_d) {
    for (const DataLine& l : lines) {
      if (l.numbers.size() != 2) {
        throw XmlError(file, l.line,
                       "<tableData>: a 1-D table row needs 2 numbers (key value), found " +
                           std::to_string(l.numbers.size()) +
                           " (a 2-D table starts with a line of column breakpoints, one fewer "
                           "than each following row)");
      }
      g.rows.push_back(l.numbers[0]);
      g.values.push_back(l.numbers[1]);
      row_lines.push_back(l.line);
    }
    require_increasing(g.rows, row_lines, file, "row breakpoints");
    return g;
  }
  g.dimension = 2;
  g.columns = lines[0].numbers;
  require_increasing(g.columns, std::vector<int>(g.columns.size(), lines[0].line), file,
                     "column breakpoints");
  const std::size_t nc = g.columns.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const DataLine& l = lines[i];
    if (l.numbers.size() != nc + 1) {
      throw XmlError(file, l.line,
                     "<tableData>: ragged row: expected " + std::to_string(nc + 1) +
                         " numbers (row key and " + std::to_string(nc) + " values), found " +
                         std::to_string(l.numbers.size()));
    }
    g.rows.push_back(l.numbers[0]);
    g.values.insert(g.values.end(), l.numbers.begin() + 1, l.numbers.end());
    row_lines.push_back(l.line);
  }
  require_increasing(g.rows, row_lines, file, "row breakpoints");
  return g;
}

void append_grid(std::vector<double>& data, const Grid& g) {
  if (g.dimension == 1) {
    data.push_back(1.0);
    data.push_back(static_cast<double>(g.rows.size()));
    data.insert(data.end(), g.rows.begin(), g.rows.end());
    data.insert(data.end(), g.values.begin(), g.values.end());
  } else {
    data.push_back(2.0);
    data.push_back(static_cast<double>(g.rows.size()));
    data.push_back(static_cast<double>(g.columns.size()));
    data.insert(data.end(), g.rows.begin(), g.rows.end());
    data.insert(data.end(), g.columns.begin(), g.columns.end());
    data.insert(data.end(), g.values.begin(), g.values.end());
  }
}

// Appends the table of a <table> element at the end of `data`; returns its dimension.
// `expected`: the dimension the independentVars imply (0: infer from the data).
int append_table(std::vector<double>& data, const xml::Element& table, int expected) {
  const std::vector<xml::Element> tds = table.children("tableData");
  if (tds.empty()) table.fail("<" + table.name() + "> needs a <tableData> element");
  // JSBSim's documentation spells the attribute both breakPoint and breakpoint.
  auto breakpoint_name = [](const xml::Element& td) {
    return td.has_attribute("breakPoint") ? "breakPoint" : "breakpoint";
  };
  bool any_breakpoint = false;
  for (const auto& td : tds) any_breakpoint = any_breakpoint || td.has_attribute(breakpoint_name(td));
  if (tds.size() == 1 && !any_breakpoint && expected != 3) {
    const Grid g = parse_grid(tds[0], expected);
    append_grid(data, g);
    return g.dimension;
  }
  // 3-D: one 2-D table per breakpoint of the third variable.
  std::vector<double> breakpoints;
  std::vector<int> lines;
  std::vector<Grid> grids;
  for (const auto& td : tds) {
    if (!td.has_attribute(breakpoint_name(td))) {
      td.fail("<tableData> of a 3-D table needs a breakPoint attribute");
    }
    breakpoints.push_back(td.number_attribute(breakpoint_name(td), 0.0));
    lines.push_back(td.line());
    grids.push_back(parse_grid(td, 2));
    if (grids.back().dimension != 2) {
      td.fail("<tableData breakPoint=...> of a 3-D table must hold a 2-D table (a line of column "
              "breakpoints, then rows of row key and values)");
    }
  }
  require_increasing(breakpoints, lines, table.file(), "breakPoint values");
  const std::size_t header = data.size();
  const std::size_t nt = grids.size();
  data.push_back(3.0);
  data.push_back(static_cast<double>(nt));
  data.insert(data.end(), breakpoints.begin(), breakpoints.end());
  data.resize(data.size() + nt, 0.0);
  for (std::size_t k = 0; k < nt; ++k) {
    data[header + 2 + nt + k] = static_cast<double>(data.size());
    append_grid(data, grids[k]);
  }
  return 3;
}

std::string substitute_hash(const std::string& text, const xml::Element& where,
                            const CompileOptions& options) {
  if (text.find('#') == std::string::npos) return text;
  if (options.hash_index < 0) {
    where.fail("property name '" + text +
               "' holds '#', which stands for an engine or tank index, but this file is not "
               "loaded for an indexed engine or tank");
  }
  std::string out;
  for (char c : text) {
    if (c == '#') out += std::to_string(options.hash_index);
    else out.push_back(c);
  }
  return out;
}

PropertyIndex intern_at(const std::string& name, PropertyCatalog& catalog,
                        const xml::Element& where) {
  if (name.empty()) where.fail("<" + where.name() + ">: empty property name");
  try {
    return catalog.intern(name);
  } catch (const XmlError&) {
    throw;
  } catch (const Error& e) {
    where.fail("<" + where.name() + ">: " + e.what());
  }
}

PropertyIndex intern_output(const xml::Element& e, PropertyCatalog& catalog,
                            const CompileOptions& options) {
  const std::string name =
      substitute_hash(options.output_name.empty() ? e.attribute("name") : options.output_name, e, options);
  if (!is_valid_property_name(name)) {
    e.fail("<" + e.name() + " name=\"" + name + "\">: not a valid property name");
  }
  return intern_at(name, catalog, e);
}

struct OpInfo {
  Op op;
  int min_args;
  int max_args;  // -1: any number
};

const std::unordered_map<std::string_view, OpInfo>& operations() {
  static const std::unordered_map<std::string_view, OpInfo> table = {
      {"sqrt", {Op::Sqrt, 1, 1}},          {"toradians", {Op::ToRadians, 1, 1}},
      {"todegrees", {Op::ToDegrees, 1, 1}}, {"exp", {Op::Exp, 1, 1}},
      {"log2", {Op::Log2, 1, 1}},          {"ln", {Op::Ln, 1, 1}},
      {"log10", {Op::Log10, 1, 1}},        {"abs", {Op::Abs, 1, 1}},
      {"sign", {Op::Sign, 1, 1}},          {"sin", {Op::Sin, 1, 1}},
      {"cos", {Op::Cos, 1, 1}},            {"tan", {Op::Tan, 1, 1}},
      {"asin", {Op::Asin, 1, 1}},          {"acos", {Op::Acos, 1, 1}},
      {"atan", {Op::Atan, 1, 1}},          {"fraction", {Op::Fraction, 1, 1}},
      {"integer", {Op::Integer, 1, 1}},    {"floor", {Op::Floor, 1, 1}},
      {"ceil", {Op::Ceil, 1, 1}},          {"not", {Op::Not, 1, 1}},
      {"quotient", {Op::Quotient, 2, 2}},  {"pow", {Op::Pow, 2, 2}},
      {"atan2", {Op::Atan2, 2, 2}},        {"mod", {Op::Mod, 2, 2}},
      {"fmod", {Op::Fmod, 2, 2}},          {"roundmultiple", {Op::RoundMultiple, 2, 2}},
      {"lt", {Op::Lt, 2, 2}},              {"le", {Op::Le, 2, 2}},
      {"gt", {Op::Gt, 2, 2}},              {"ge", {Op::Ge, 2, 2}},
      {"eq", {Op::Eq, 2, 2}},              {"nq", {Op::Nq, 2, 2}},
      {"sum", {Op::Sum, 1, -1}},           {"difference", {Op::Difference, 1, -1}},
      {"product", {Op::Product, 1, -1}},   {"min", {Op::Min, 1, -1}},
      {"max", {Op::Max, 1, -1}},           {"avg", {Op::Avg, 1, -1}},
      {"and", {Op::And, 1, -1}},           {"or", {Op::Or, 1, -1}},
      {"switch", {Op::Switch, 2, -1}},     {"interpolate1d", {Op::Interpolate1d, 5, -1}},
  };
  return table;
}

std::string count_text(int n) {
  return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

std::vector<xml::Element> arguments(const xml::Element& e) {
  std::vector<xml::Element> out;
  for (xml::Element c = e.first_child(); c; c = c.next_sibling()) {
    if (c.name() != "description") out.push_back(c);
  }
  return out;
}

// Fills the flat form of a plain product when its nodes have the flat shape (see Program).
void make_flat(Program& p) {
  const std::vector<Node>& nodes = p.nodes;
  Program f;
  const Node& h = nodes[0];
  switch (h.op) {
    case Op::Const: f.head = Op::Const; f.head_constant = h.v; break;
    case Op::Prop: f.head = Op::Prop; break;
    case Op::NegProp: f.head = Op::Prop; f.negative = true; break;
    case Op::AbsProp: f.head = Op::AbsProp; break;
    case Op::TableP: f.head = Op::TableP; break;
    default: return;
  }
  f.head_a = h.a;
  int stage = 0;  // 0: factors, 1: after the table, 2: constants
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    switch (n.op) {
      case Op::MulProp:
      case Op::MulNegProp:
      case Op::MulAbsProp:
        if (stage != 0) return;
        f.factors.push_back(n.op == Op::MulAbsProp ? ~n.a : n.a);
        if (n.op == Op::MulNegProp) f.negative = !f.negative;
        break;
      case Op::MulTableP:
        if (stage != 0) return;
        f.table = n.a;
        stage = 1;
        break;
      case Op::MulConst:
        stage = 2;
        f.constants.push_back(n.v);
        break;
      default: return;
    }
  }
  p.flat = true;
  p.head = f.head;
  p.head_constant = f.head_constant;
  p.head_a = f.head_a;
  p.factors = std::move(f.factors);
  p.table = f.table;
  p.constants = std::move(f.constants);
  p.negative = f.negative;
}

class Compiler {
 public:
  // `root`: the element the caller compiles, whose name= (if any) the caller publishes.
  Compiler(PropertyCatalog& catalog, const CompileOptions& options, const xml::Element& root)
      : catalog_(catalog),
        options_(options),
        program_(std::make_shared<Program>()),
        root_(root.raw()) {}

  // Compiles `e` at the end of the program; returns the stack slots it needs.
  int expression(const xml::Element& e) {
    if (++depth_ > kMaxStack) {
      e.fail("<" + e.name() + ">: operations nested more than " + std::to_string(kMaxStack) +
             " deep");
    }
    const int need = compile(e);
    --depth_;
    return need;
  }

  void emit_property(const PropertyRef& ref) {
    Node n;
    n.op = ref.negate ? Op::NegProp : Op::Prop;
    n.a = ref.index;
    program_->nodes.push_back(n);
    program_->inputs.push_back(ref.index);
    program_->constant = false;
  }

  void emit_constant(double v) {
    Node n;
    n.op = Op::Const;
    n.v = v;
    program_->nodes.push_back(n);
  }

  std::shared_ptr<const Program> finish(int need, const xml::Element& where) {
    if (need > kMaxStack) {
      where.fail("<" + where.name() + ">: expression too large (needs " + std::to_string(need) +
                 " evaluation stack slots, at most " + std::to_string(kMaxStack) + ")");
    }
    // Branches dropped by folding may have read properties: recount from the final program.
    auto& in = program_->inputs;
    in.clear();
    program_->constant = true;
    for (const Node& n : program_->nodes) {
      if (reads_property(n.op)) in.push_back(n.a);
      if (is_table_p(n.op)) {
        const double* h = program_->data.data() + n.a;
        for (int d = 0; d < static_cast<int>(h[0]); ++d) in.push_back(static_cast<PropertyIndex>(h[1 + 2 * d]));
      }
      if (reads_property(n.op) || is_table_p(n.op) || n.op == Op::Random || n.op == Op::URandom) {
        program_->constant = false;
      }
    }
    std::sort(in.begin(), in.end());
    in.erase(std::unique(in.begin(), in.end()), in.end());
    const auto& nodes = program_->nodes;
    const Op o0 = nodes.empty() ? Op::Const : nodes[0].op;
    bool product = nodes.size() >= 2 && (o0 == Op::Const || o0 == Op::Prop || o0 == Op::NegProp ||
                                         o0 == Op::AbsProp || o0 == Op::TableP);
    for (std::size_t i = 1; product && i < nodes.size(); ++i) {
      const Op o = nodes[i].op;
      product = o == Op::MulProp || o == Op::MulNegProp || o == Op::MulConst || o == Op::MulAbsProp ||
                o == Op::MulTableP;
    }
    program_->plain_product = product;
    if (product) make_flat(*program_);
    program_->nodes.shrink_to_fit();
    program_->data.shrink_to_fit();
    return program_;
  }

 private:
  std::vector<Node>& nodes() { return program_->nodes; }

  bool is_const_at(std::size_t i) const {
    return program_->nodes.size() == i + 1 && program_->nodes[i].op == Op::Const;
  }

  void no_arguments(const xml::Element& e) {
    if (!arguments(e).empty()) e.fail("<" + e.name() + "> takes no arguments");
  }

  int compile(const xml::Element& e) {
    const std::string name = e.name();
    if (name == "property" || name == "p") {
      no_arguments(e);
      if (e.has_attribute("apply")) return apply_template(e);
      emit_property(property_or_argument(e));
      return 1;
    }
    if (name == "value" || name == "v") {
      no_arguments(e);
      emit_constant(e.number());
      return 1;
    }
    if (name == "pi") {
      no_arguments(e);
      emit_constant(kPi);
      return 1;
    }
    if (name == "random" || name == "urandom") {
      // <random mean= stddev=/>, <urandom lower= upper=/>; seed= is accepted, but every model
      // instance draws from its own seeded generator (no global state), so it is not used.
      no_arguments(e);
      const bool gaussian = name == "random";
      const double p1 = e.number_attribute(gaussian ? "mean" : "lower", gaussian ? 0.0 : -1.0);
      const double p2 = e.number_attribute(gaussian ? "stddev" : "upper", 1.0);
      if (gaussian && p2 < 0.0) e.fail("<random>: stddev must not be negative, found " + fmt_num(p2));
      if (!gaussian && p2 < p1) {
        e.fail("<urandom>: lower (" + fmt_num(p1) + ") must not exceed upper (" + fmt_num(p2) + ")");
      }
      Node n;
      n.op = gaussian ? Op::Random : Op::URandom;
      n.a = static_cast<std::int32_t>(program_->data.size());
      program_->data.push_back(p1);
      program_->data.push_back(p2);
      nodes().push_back(n);
      program_->constant = false;
      return 1;
    }
    if (name == "table" || name == "t") {
      if (e.raw() != root_ && e.has_attribute("name")) {
        e.warn("the name of a table nested in a function is not published as a property");
      }
      return table(e);
    }
    if (name == "function") {
      if (e.raw() != root_ && e.has_attribute("name")) {
        e.warn("the name of a function nested in a function is not published as a property");
      }
      const auto args = arguments(e);
      if (args.size() != 1) {
        e.fail("<function> needs exactly one operation, found " + std::to_string(args.size()));
      }
      return expression(args[0]);
    }
    const std::string text = e.text();
    if (name == "ifthen") {
      const auto args = arguments(e);
      if (args.size() != 2 && args.size() != 3) {
        e.fail("<ifthen> needs 2 or 3 arguments (condition, value if true, value if false "
               "(default 0)), found " + std::to_string(args.size()));
      }
      if (!text.empty()) e.fail("<ifthen> takes elements as arguments, not text '" + text + "'");
      const std::size_t cs = nodes().size();
      const int need_c = expression(args[0]);
      if (is_const_at(cs)) {
        const bool take_then = is_true(nodes()[cs].v);
        nodes().pop_back();
        const std::size_t ts = nodes().size();
        const int need_t = expression(args[1]);
        const std::size_t es = nodes().size();
        const int need_e = else_branch(args);
        if (take_then) nodes().erase(nodes().begin() + static_cast<std::ptrdiff_t>(es), nodes().end());
        else nodes().erase(nodes().begin() + static_cast<std::ptrdiff_t>(ts),
                           nodes().begin() + static_cast<std::ptrdiff_t>(es));
        return std::max(need_t, need_e);
      }
      const std::size_t j = nodes().size();
      nodes().push_back(Node{Op::JumpIfZero, 0, 0, 0.0});
      const int need_t = expression(args[1]);
      const std::size_t k = nodes().size();
      nodes().push_back(Node{Op::Jump, 0, 0, 0.0});
      const int need_e = else_branch(args);
      nodes()[j].a = static_cast<std::int32_t>(k - j);
      nodes()[k].a = static_cast<std::int32_t>(nodes().size() - k - 1);
      return std::max({need_c, need_t, need_e});
    }
    const auto& ops = operations();
    const auto it = ops.find(name);
    if (it == ops.end()) {
      e.fail("unknown function operation <" + name + ">");
    }
    const OpInfo info = it->second;
    const auto args = arguments(e);
    const int argc = static_cast<int>(args.size());
    if (!text.empty()) {
      e.fail("<" + name + "> takes elements as arguments (<value>, <property>, ...), not text '" +
             text + "'");
    }
    if (argc < info.min_args || (info.max_args >= 0 && argc > info.max_args)) {
      const std::string expected =
          (info.max_args == info.min_args ? "" : "at least ") + count_text(info.min_args);
      e.fail("<" + name + "> needs " + expected + ", found " + std::to_string(argc));
    }
    if (argc > kMaxArguments) e.fail("<" + name + ">: too many arguments");
    if (info.op == Op::Interpolate1d && argc % 2 == 0) {
      e.fail("<interpolate1d> needs an odd number of arguments (the lookup value, then pairs of "
             "breakpoint and value), found " + count_text(argc));
    }
    const std::size_t first = nodes().size();
    int need = 1;
    std::vector<std::size_t> starts;  // first node of each argument
    starts.reserve(static_cast<std::size_t>(argc));
    for (int i = 0; i < argc; ++i) {
      starts.push_back(nodes().size());
      need = std::max(need, i + expression(args[static_cast<std::size_t>(i)]));
    }
    Node n;
    n.op = info.op;
    n.argc = static_cast<std::uint16_t>(argc);
    if (info.op == Op::Interpolate1d) check_constant_breakpoints(first, argc, args);
    // Fold when every argument compiled to one constant.
    if (nodes().size() - first == static_cast<std::size_t>(argc)) {
      bool all_const = true;
      for (std::size_t i = first; i < nodes().size(); ++i) all_const = all_const && nodes()[i].op == Op::Const;
      if (all_const) {
        std::vector<double> a;
        a.reserve(static_cast<std::size_t>(argc));
        for (std::size_t i = first; i < nodes().size(); ++i) a.push_back(nodes()[i].v);
        const double v = apply(n, a.data(), program_->data.data());
        nodes().resize(first);
        emit_constant(v);
        return need;
      }
    }
    // |plain property|: one node.
    if (info.op == Op::Abs && nodes().size() - first == 1 &&
        (nodes()[first].op == Op::Prop || nodes()[first].op == Op::NegProp)) {
      nodes()[first].op = Op::AbsProp;
      return need;
    }
    // A product or sum: fold each argument after the first into the running value, in argument
    // order (as the n-ary operation, same rounding): a one-node operand becomes its folding form
    // (MulProp, MulTableP ...), any other argument keeps its nodes followed by MulTop/AddTop.
    if (info.op == Op::Product || info.op == Op::Sum) {
      const bool mul = info.op == Op::Product;
      // From the back, so that inserting a MulTop/AddTop leaves earlier starts valid.
      for (int i = argc - 1; i >= 1; --i) {
        const std::size_t b = starts[static_cast<std::size_t>(i)];
        const std::size_t e = i + 1 < argc ? starts[static_cast<std::size_t>(i) + 1] : nodes().size();
        Node& a = nodes()[b];
        const Op o = a.op;
        if (e - b == 1 && (o == Op::Const || o == Op::Prop || o == Op::NegProp || o == Op::AbsProp ||
                           o == Op::TableP)) {
          a.op = o == Op::Const     ? (mul ? Op::MulConst : Op::AddConst)
                 : o == Op::Prop    ? (mul ? Op::MulProp : Op::AddProp)
                 : o == Op::NegProp ? (mul ? Op::MulNegProp : Op::AddNegProp)
                 : o == Op::AbsProp ? (mul ? Op::MulAbsProp : Op::AddAbsProp)
                                    : (mul ? Op::MulTableP : Op::AddTableP);
        } else {
          nodes().insert(nodes().begin() + static_cast<std::ptrdiff_t>(e),
                         Node{mul ? Op::MulTop : Op::AddTop, 0, 0, 0.0});
        }
      }
      return need;
    }
    nodes().push_back(n);
    return need;
  }

  // The third argument of an ifthen, or 0 when there are only two.
  int else_branch(const std::vector<xml::Element>& args) {
    if (args.size() > 2) return expression(args[2]);
    emit_constant(0.0);
    return 1;
  }

  // interpolate1d breakpoints that are constants must not decrease.
  void check_constant_breakpoints(std::size_t first, int argc, const std::vector<xml::Element>& args) {
    if (nodes().size() - first != static_cast<std::size_t>(argc)) return;  // not all single nodes
    double previous = -std::numeric_limits<double>::infinity();
    for (int k = 1; k < argc; k += 2) {
      const Node& n = nodes()[first + static_cast<std::size_t>(k)];
      if (n.op != Op::Const) continue;
      if (n.v < previous) {
        args[static_cast<std::size_t>(k)].fail(
            "<interpolate1d>: breakpoints must be increasing: " + fmt_num(n.v) + " follows " +
            fmt_num(previous));
      }
      previous = n.v;
    }
  }

  int table(const xml::Element& e) {
    PropertyRef vars[3];
    bool present[3] = {false, false, false};
    for (const auto& iv : e.children("independentVar")) {
      const std::string lookup = iv.attribute("lookup", "row");
      int d = lookup == "row" ? 0 : lookup == "column" ? 1 : lookup == "table" ? 2 : -1;
      if (d < 0) {
        iv.fail("<independentVar lookup=\"" + lookup + "\">: expected row, column or table");
      }
      if (present[d]) iv.fail("<table> has two <independentVar lookup=\"" + lookup + "\">");
      present[d] = true;
      vars[d] = parse_property_ref(iv.text(), catalog_, iv, options_);
    }
    e.warn_unknown_children({"independentVar", "tableData", "description"});
    // Header [dim, var0, neg0, var1, neg1, var2, neg2], then the table (see TableP).
    const std::int32_t header = static_cast<std::int32_t>(program_->data.size());
    program_->data.resize(program_->data.size() + kTableHeader, 0.0);
    const int expected = present[2] ? 3 : present[1] ? 2 : present[0] ? 1 : 0;
    const int dim = append_table(program_->data, e, expected);
    if (!present[0] && !present[1] && !present[2]) {
      e.fail("<table> has no <independentVar> (a table evaluated as a function reads its lookup "
             "values from properties)");
    }
    static const char* const kLookup[3] = {"row", "column", "table"};
    for (int d = 0; d < 3; ++d) {
      if (d < dim && !present[d]) {
        e.fail("a " + std::to_string(dim) + "-D <table> needs an <independentVar lookup=\"" +
               kLookup[d] + "\">");
      }
      if (d >= dim && present[d]) {
        e.fail("a " + std::to_string(dim) + "-D <table> cannot have an <independentVar lookup=\"" +
               kLookup[d] + "\">");
      }
    }
    double* h = program_->data.data() + header;
    h[0] = dim;
    for (int d = 0; d < dim; ++d) {
      h[1 + 2 * d] = static_cast<double>(vars[d].index);
      h[2 + 2 * d] = vars[d].negate ? 1.0 : 0.0;
    }
    program_->constant = false;
    Node n;
    n.op = Op::TableP;
    n.a = header;
    nodes().push_back(n);
    return 1;
  }

  // The text of <p> as a property, or (inside a template being instantiated) `#` as the
  // template's argument, optionally negated.
  PropertyRef property_or_argument(const xml::Element& e) {
    if (!template_args_.empty()) {
      std::string t = e.text();
      bool negate = false;
      if (!t.empty() && t.front() == '-') {
        negate = true;
        t.erase(0, 1);
        while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.erase(0, 1);
      }
      if (t == "#") {
        PropertyRef r = template_args_.back();
        if (negate) r.negate = !r.negate;
        return r;
      }
    }
    return parse_property_ref(e.text(), catalog_, e, options_);
  }

  // <property apply="template">argument</property>: the template's body compiled in place with
  // `#` bound to the argument (see math/templates.hpp).
  int apply_template(const xml::Element& e) {
    const std::string tname = e.attribute("apply");
    const TemplateRegistry* registry = current_templates();
    const xml::Element t = registry ? registry->find(tname) : xml::Element{};
    if (!t) {
      e.fail("<" + e.name() + " apply=\"" + tname + "\">: no template function named '" + tname +
             "' has been declared before this point (declare it with <function name=\"" + tname +
             "\" type=\"template\">)");
    }
    for (const xml::Node* active : active_templates_) {
      if (active == t.raw()) {
        e.fail("<" + e.name() + " apply=\"" + tname + "\">: template '" + tname +
               "' is applied inside itself (declared at " + t.file() + ":" + std::to_string(t.line()) + ")");
      }
    }
    xml::Element body;
    for (const xml::Element& c : arguments(t)) {
      if (c.name() != "documentation") {
        body = c;
        break;
      }
    }
    if (!body) t.fail("template function '" + tname + "' has no operation");
    const PropertyRef arg = property_or_argument(e);
    template_args_.push_back(arg);
    active_templates_.push_back(t.raw());
    const int need = expression(body);
    active_templates_.pop_back();
    template_args_.pop_back();
    return need;
  }

  PropertyCatalog& catalog_;
  const CompileOptions& options_;
  std::shared_ptr<Program> program_;
  const xml::Node* root_;
  int depth_ = 0;
  std::vector<PropertyRef> template_args_;                   // innermost last
  std::vector<const xml::Node*> active_templates_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public entry points.

double Function::evaluate(const double* values, Rng* rng) const {
  if (!program_) return 0.0;
  const Program& p = *program_;
  if (p.nodes.size() == 1 && p.nodes[0].op == Op::Const) return p.nodes[0].v;
  if (p.flat) {
    const double* data = p.data.data();
    double acc = p.head == Op::Prop      ? values[p.head_a]
                 : p.head == Op::Const   ? p.head_constant
                 : p.head == Op::AbsProp ? std::fabs(values[p.head_a])
                                         : lookup_p(data, p.head_a, values);
    for (const std::int32_t i : p.factors) acc *= i >= 0 ? values[i] : std::fabs(values[~i]);
    if (p.table >= 0) acc *= lookup_p(data, p.table, values);
    for (const double c : p.constants) acc *= c;
    return p.negative ? -acc : acc;
  }
  if (p.plain_product) {
    const Node* n = p.nodes.data();
    const Node* end = n + p.nodes.size();
    const double* data = p.data.data();
    double acc;
    switch (n->op) {
      case Op::Const: acc = n->v; break;
      case Op::Prop: acc = values[n->a]; break;
      case Op::NegProp: acc = -values[n->a]; break;
      case Op::AbsProp: acc = std::fabs(values[n->a]); break;
      default: acc = lookup_p(data, n->a, values); break;  // TableP
    }
    for (++n; n != end; ++n) {
      switch (n->op) {
        case Op::MulConst: acc *= n->v; break;
        case Op::MulProp: acc *= values[n->a]; break;
        case Op::MulNegProp: acc *= -values[n->a]; break;
        case Op::MulAbsProp: acc *= std::fabs(values[n->a]); break;
        default: acc *= lookup_p(data, n->a, values); break;  // MulTableP
      }
    }
    return acc;
  }
  return run(p, values, rng);
}

bool Function::is_constant() const { return !program_ || program_->constant; }

// ---------------------------------------------------------------------------------------------
// FunctionBatch: the functions compiled together into one flat array of operations on a running
// value x (see function.hpp for why it gives the same bits).

namespace {

// FunctionBatch::Term::kind: how a factor reads (as the plain product of Function::evaluate).
enum TermKind : std::uint8_t {
  kTermProp,   // values[a]
  kTermAbs,    // |values[a]|
  kTermNeg,    // -values[a]
  kTermConst,  // c
  kTermTable,  // lookup_p(data, a, values)
};

// FunctionBatch::Instr::code. x is the running value, reg[] the kept prefix values; operands:
// r a register read, a and b properties, d a register written, o the output property, s the sum
// slot, c a constant, t table data. T is a 1-D table looked up inline: its record at e, its
// input property ti, its bracket kept in slot tk (see table1_record and the bracket pass of
// build()). Each such code is followed by its twin (code + 1) that reuses the bracket kept in
// slot tk by an earlier lookup of the same breakpoints on the same, unchanged property.
enum Code : std::uint8_t {
  kEnd = 0,
  kLoadReg,             // x = reg[r]
  kLoadProp,            // x = values[a]
  kLoadAbs,             // x = |values[a]|
  kLoadNeg,             // x = -values[a]
  kLoadConst,           // x = c
  kLoadTable,           // x = lookup_p(t, a, values)
  kLoadTable1,          // x = T
  kLoadTable1R,
  kMulProp,             // x *= values[a]
  kMulAbs,              // x *= |values[a]|
  kMulNeg,              // x *= -values[a]
  kMulConst,            // x *= c
  kMulTable,            // x *= lookup_p(t, a, values)
  kMulTable1,           // x *= T
  kMulTable1R,
  kSave,                // reg[d] = x
  kNeg,                 // x = -x
  kOut,                 // values[o] = x
  kSum,                 // sums[s] += x
  kOutSum,              // values[o] = x; sums[s] += x
  kGeneral,             // x = functions_[b].evaluate(values, rng)
  // fused neighbours (the same operations in the same order)
  kRegProp,             // x = reg[r] * values[a]
  kRegAbs,              // x = reg[r] * |values[a]|
  kMulPropConst,        // x = x * values[a] * c
  kMulPropSave,         // x *= values[a]; reg[d] = x
  kRegPropSave,         // x = reg[r] * values[a]; reg[d] = x
  kPropPropSave,        // x = values[a] * values[b]; reg[d] = x
  kConstOutSum,         // x *= c; then as kOutSum
  kMulPropConstOutSum,  // x = x * values[a] * c; then as kOutSum
  kMulAbsConstOutSum,   // x = x * |values[a]| * c; then as kOutSum
  kRegPropConstOutSum,  // x = reg[r] * values[a] * c; then as kOutSum
  kRegAbsConstOutSum,   // x = reg[r] * |values[a]| * c; then as kOutSum
  kRegConstOutSum,      // x = reg[r] * c; then as kOutSum
  kMulTable1OutSum,     // x *= T; then as kOutSum
  kMulTable1OutSumR,
  kRegTable1OutSum,     // x = reg[r] * T; then as kOutSum
  kRegTable1OutSumR,
  kRegPropSavePropConstOutSum,  // x = reg[r] * values[a]; reg[d] = x; x = x * values[b] * c;
                                // then as kOutSum
  kMulPropSaveConstOutSum,      // x *= values[a]; reg[d] = x; x *= c; then as kOutSum
  kRegPropSaveConstOutSum,      // x = reg[r] * values[a]; reg[d] = x; x *= c; then as kOutSum
  kRegPropSavePropSaveConstOutSum,  // x = reg[r] * values[a]; reg[d] = x; x *= values[b];
                                    // reg[e] = x; x *= c; then as kOutSum
  kPropPropSaveTable1OutSum,    // x = values[a] * values[b]; reg[d] = x; x *= T; then as kOutSum
  kPropPropSaveTable1OutSumR,
  kRegPropSaveTable1OutSum,     // x = reg[r] * values[a]; reg[d] = x; x *= T; then as kOutSum
  kRegPropSaveTable1OutSumR,
  // two neighbouring functions adding to the same sum, the second from (d, b, c2, e) for
  // (r, a, c, o): kRegPropConstOutSum twice, and so on
  kRegPropConstOutSum2,
  kRegAbsConstOutSum2,
  kRegConstOutSum2,
  kRegPropSaveConstOutSum2,  // kRegPropSaveConstOutSum twice, the second from (ti, b, tk, c2, e)
                             // for (r, a, d, c, o)
  kCodeCount                    // number of codes (not an operation)
};

// The 1-D table operations that search (their twin, code + 1, reuses a kept bracket).
constexpr bool is_table1(std::uint8_t code) {
  return code == kLoadTable1 || code == kMulTable1 || code == kMulTable1OutSum ||
         code == kRegTable1OutSum || code == kPropPropSaveTable1OutSum ||
         code == kRegPropSaveTable1OutSum;
}
constexpr int kMaxBrackets = 16;

// The operations that add x to sums[s]. In the built batch each of them is either its code
// (the running total is sums[s]'s: add to it) or its code + kCodeCount (store the running
// total to sums[p], then start from sums[s]).
constexpr bool adds_to_sum(std::uint8_t code) {
  return code == kSum || code == kOutSum || (code >= kConstOutSum && code < kCodeCount);
}

// Fuses neighbours x, y by rule `rule` (0 .. kFuseRules-1, in priority order) into `out`.
constexpr int kFuseRules = 15;
bool fuse(const FunctionBatch::Instr& x, const FunctionBatch::Instr& y, int rule,
          FunctionBatch::Instr& out) {
  out = x;
  switch (rule) {
    case 0:
      if (x.code != kMulConst || y.code != kOutSum) return false;
      out.code = kConstOutSum;
      break;
    case 1:
      if (x.code != kMulTable1 || y.code != kOutSum) return false;
      out.code = kMulTable1OutSum;
      break;
    case 2:
      if ((x.code != kMulProp && x.code != kMulAbs) || y.code != kConstOutSum) return false;
      out.code = x.code == kMulProp ? kMulPropConstOutSum : kMulAbsConstOutSum;
      out.c = y.c;
      break;
    case 3:
      if (x.code != kLoadReg) return false;
      out = y;
      out.r = x.r;
      switch (y.code) {
        case kMulPropConstOutSum: out.code = kRegPropConstOutSum; break;
        case kMulAbsConstOutSum: out.code = kRegAbsConstOutSum; break;
        case kConstOutSum: out.code = kRegConstOutSum; break;
        case kMulTable1OutSum: out.code = kRegTable1OutSum; break;
        default: return false;
      }
      return true;
    case 4:
      if (x.code != kLoadReg || (y.code != kMulProp && y.code != kMulAbs)) return false;
      out = y;
      out.r = x.r;
      out.code = y.code == kMulProp ? kRegProp : kRegAbs;
      return true;
    case 5:
      if (x.code != kRegProp || y.code != kSave) return false;
      out.code = kRegPropSave;
      break;
    case 6:
      if (x.code != kMulProp || y.code != kSave) return false;
      out.code = kMulPropSave;
      break;
    case 7:
      if (x.code != kLoadProp || y.code != kMulPropSave) return false;
      out.code = kPropPropSave;
      out.b = y.a;
      out.d = y.d;
      return true;
    case 8:
      if (x.code != kMulProp || y.code != kMulConst) return false;
      out.code = kMulPropConst;
      out.c = y.c;
      return true;
    case 9:
      if (x.code != kRegPropSave || y.code != kMulPropConstOutSum) return false;
      out.code = kRegPropSavePropConstOutSum;
      out.b = y.a;
      out.c = y.c;
      break;
    case 10:
      if (x.code != kMulPropSave || y.code != kConstOutSum) return false;
      out.code = kMulPropSaveConstOutSum;
      out.c = y.c;
      break;
    case 11:
      if (x.code != kRegPropSave || y.code != kConstOutSum) return false;
      out.code = kRegPropSaveConstOutSum;
      out.c = y.c;
      break;
    case 12:
      if (x.code != kRegPropSave || y.code != kMulPropSaveConstOutSum) return false;
      out.code = kRegPropSavePropSaveConstOutSum;
      out.b = y.a;
      out.e = y.d;
      out.c = y.c;
      break;
    case 13:
    case 14:
      // x = values[a] * values[b] (or reg[r] * values[a]); reg[d] = x; then y's table lookup
      if (x.code != (rule == 13 ? kPropPropSave : kRegPropSave) || y.code != kMulTable1OutSum) {
        return false;
      }
      out.code = rule == 13 ? kPropPropSaveTable1OutSum : kRegPropSaveTable1OutSum;
      out.e = y.e;
      out.ti = y.ti;
      out.tk = y.tk;
      out.o = y.o;
      out.s = y.s;
      return true;
    default:
      return false;
  }
  // rules 0, 1, 2, 5, 6, 9-12: y brings its output and slot, or the register it saves
  out.o = y.o;
  out.s = y.s;
  if (y.code == kSave) out.d = y.d;
  return true;
}

constexpr int kMaxRegisters = 64;  // prefix values kept at once (doubles on the C++ stack)

// The content of the table with its header at `header` of `base` (header, then the 1-D or 2-D
// grids without the 3-D offsets, which depend on where the table sits in its program).
std::vector<double> table_key(const double* base, std::int32_t header) {
  const double* h = base + header;
  const int dim = static_cast<int>(h[0]);
  std::vector<double> k(h, h + 1 + 2 * dim);
  auto grid = [&](const double* g) {
    const auto nr = static_cast<std::size_t>(g[1]);
    const std::size_t len = g[0] == 1.0 ? 2 + 2 * nr
                                        : 3 + nr + static_cast<std::size_t>(g[2]) * (nr + 1);
    k.insert(k.end(), g, g + len);
  };
  const double* t = h + kTableHeader;
  if (dim == 3) {
    const auto nt = static_cast<std::size_t>(t[1]);
    k.insert(k.end(), t, t + 2 + nt);
    for (std::size_t j = 0; j < nt; ++j) grid(base + static_cast<std::ptrdiff_t>(t[2 + nt + j]));
  } else {
    grid(t);
  }
  return k;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The properties a term reads.
void term_reads(const FunctionBatch::Term& t, std::vector<PropertyIndex>& out) {
  if (t.kind == kTermConst) return;
  if (t.kind != kTermTable) {
    out.push_back(t.a);
    return;
  }
  const double* h = t.data + t.a;
  for (int d = 0; d < static_cast<int>(h[0]); ++d) {
    out.push_back(static_cast<PropertyIndex>(h[1 + 2 * d]));
  }
}

// The identity of a term for prefix sharing: kind and (property, constant bits or table id).
std::tuple<int, int, std::int64_t> term_key(int parent, const FunctionBatch::Term& t) {
  std::int64_t k = t.a;
  if (t.kind == kTermConst) std::memcpy(&k, &t.c, sizeof k);
  if (t.kind == kTermTable) k = t.table_id;
  return {parent, t.kind, k};
}

}  // namespace

std::int32_t FunctionBatch::table_id(const double* data, std::int32_t header) {
  std::vector<double> k = table_key(data, header);
  for (std::size_t i = 0; i < table_keys_.size(); ++i) {
    if (same_bits(table_keys_[i], k)) return static_cast<std::int32_t>(i);
  }
  table_keys_.push_back(std::move(k));
  return static_cast<std::int32_t>(table_keys_.size() - 1);
}

// A 1-D table's record in t1data_ (doubles; integers stored as the bits of an int64):
//   [0] x[n-1]   [1] search buckets per unit of x   [2] n - 1   [3] offset of yd   [4] offset
//   of the buckets (both from the record's start)   [5 .. 5+n) the breakpoints x
//   yd: n pairs (y[i], y[i+1] - y[i]), the last (y[n-1], 0)
//   buckets: nb + 1 interval indices, bucket k holding the last i <= n - 2 with x[i] at or below
//   x[0] + k * width / nb (any start gives the same bracket: the walks end at the one interval
//   x[lo] <= v < x[lo+1]; a near start saves steps: nb is chosen so that a bucket holds at most
//   one breakpoint where that takes at most 4096 buckets).
// The value at bracket (lo, f) is y[lo] + f * (y[lo+1] - y[lo]), the difference read from yd:
// the same double lerp_at computes when f != 0. When f == 0 (always +0: v >= x[lo] there, and
// the ends give +0) lerp_at gives y[lo], and y[lo] + 0 * d is y[lo] exactly when d is finite and
// y[lo] is not -0; tables where some y or difference is not finite, or some y is -0, are not
// given a record (-1) and are looked up as before (lookup_p). So are tables whose breakpoint
// width overflows.
std::int32_t FunctionBatch::table1_record(const double* table) {
  const auto found = t1records_.find(table);
  if (found != t1records_.end()) return found->second;
  const int n = static_cast<int>(table[1]);
  const double* x = table + 2;
  const double* y = x + n;
  bool ok = n >= 1;
  for (int i = 0; ok && i < n; ++i) {
    ok = std::isfinite(y[i]) && !(y[i] == 0.0 && std::signbit(y[i])) &&
         (i + 1 == n || std::isfinite(y[i + 1] - y[i]));
  }
  const double width = n >= 2 ? x[n - 1] - x[0] : 0.0;
  ok = ok && std::isfinite(width);
  std::int32_t id = -1;
  if (ok) {
    double gap = width;
    for (int i = 0; i + 1 < n; ++i) gap = std::min(gap, x[i + 1] - x[i]);
    int nb = 1;
    if (n >= 2) {
      const double want = std::ceil(width / gap);
      nb = std::max(4 * (n - 1), want < 4096.0 ? static_cast<int>(want) : 4096);
    }
    const double scale = width > 0.0 ? nb / width : 0.0;
    auto bits = [](std::int64_t k) {
      double d;
      std::memcpy(&d, &k, sizeof d);
      return d;
    };
    const std::size_t start = t1data_.size();
    const std::int64_t yd = 5 + n, bk = 5 + 3 * static_cast<std::int64_t>(n);
    t1data_.insert(t1data_.end(), {x[n - 1], std::isfinite(scale) ? scale : 0.0, bits(n - 1),
                                   bits(yd), bits(bk)});
    t1data_.insert(t1data_.end(), x, x + n);
    for (int i = 0; i < n; ++i) {
      t1data_.push_back(y[i]);
      t1data_.push_back(i + 1 < n ? y[i + 1] - y[i] : 0.0);
    }
    int lo = 0;  // the edges increase with k: each walk goes on from the last
    for (int k = 0; k <= nb; ++k) {
      const double edge = x[0] + width * k / nb;
      while (lo + 2 < n && x[lo + 1] <= edge) ++lo;
      t1data_.push_back(bits(lo));
    }
    id = static_cast<std::int32_t>(start);
  }
  t1records_[table] = id;
  return id;
}

// The operation that loads (mul == false) or multiplies by (mul == true) term `t`.
FunctionBatch::Instr FunctionBatch::item_op(const Term& t, bool mul) {
  Instr o;
  o.a = t.a;
  switch (t.kind) {
    case kTermProp: o.code = mul ? kMulProp : kLoadProp; break;
    case kTermAbs: o.code = mul ? kMulAbs : kLoadAbs; break;
    case kTermNeg: o.code = mul ? kMulNeg : kLoadNeg; break;
    case kTermConst: o.code = mul ? kMulConst : kLoadConst; o.c = t.c; break;
    default: {
      const double* h = t.data + t.a;
      const std::int32_t record =
          h[0] == 1.0 && h[2] == 0.0 ? table1_record(h + kTableHeader) : -1;
      if (record >= 0) {
        // A 1-D table of a plain property: inline, from its record.
        o.code = mul ? kMulTable1 : kLoadTable1;
        o.ti = static_cast<std::int32_t>(h[1]);
        o.e = record;
        o.a = 0;
      } else {
        o.code = mul ? kMulTable : kLoadTable;
        o.t = t.data;
      }
      break;
    }
  }
  return o;
}

FunctionBatch::FunctionBatch() = default;

void FunctionBatch::add(const Function& f, int slot) {
  functions_.push_back(f);
  Item item;
  item.output = f.output();
  item.slot = slot;
  const Program* p = f.program_.get();
  auto table_term = [&](std::int32_t header) {
    Term t;
    t.kind = kTermTable;
    t.a = header;
    t.data = p->data.data();
    t.table_id = table_id(t.data, header);
    return t;
  };
  auto prop_term = [](std::uint8_t kind, std::int32_t a) {
    Term t;
    t.kind = kind;
    t.a = a;
    return t;
  };
  auto const_term = [](double c) {
    Term t;
    t.kind = kTermConst;
    t.c = c;
    return t;
  };
  // Programs of one operand followed only by folded factors (as Function::evaluate's plain
  // product, or run() for a single operand).
  auto plain = [&] {
    for (std::size_t i = 0; i < p->nodes.size(); ++i) {
      const Op op = p->nodes[i].op;
      const bool ok = i == 0 ? (op == Op::Const || op == Op::Prop || op == Op::NegProp ||
                                op == Op::AbsProp || op == Op::TableP)
                             : (op == Op::MulConst || op == Op::MulProp || op == Op::MulNegProp ||
                                op == Op::MulAbsProp || op == Op::MulTableP);
      if (!ok) return false;
    }
    return !p->nodes.empty();
  };
  if (!p) {
    item.constant = true;  // evaluates to 0
  } else if (p->nodes.size() == 1 && p->nodes[0].op == Op::Const) {
    item.constant = true;
    item.value = p->nodes[0].v;
  } else if (p->flat) {
    // As Function::evaluate's flat form: head, factors, table, constants, then the sign.
    switch (p->head) {
      case Op::Const: item.terms.push_back(const_term(p->head_constant)); break;
      case Op::Prop: item.terms.push_back(prop_term(kTermProp, p->head_a)); break;
      case Op::AbsProp: item.terms.push_back(prop_term(kTermAbs, p->head_a)); break;
      default: item.terms.push_back(table_term(p->head_a)); break;
    }
    for (const std::int32_t i : p->factors) {
      item.terms.push_back(i >= 0 ? prop_term(kTermProp, i) : prop_term(kTermAbs, ~i));
    }
    if (p->table >= 0) item.terms.push_back(table_term(p->table));
    for (const double c : p->constants) item.terms.push_back(const_term(c));
    item.negative = p->negative;
  } else if (plain()) {
    for (const Node& n : p->nodes) {
      switch (n.op) {
        case Op::Const: case Op::MulConst: item.terms.push_back(const_term(n.v)); break;
        case Op::Prop: case Op::MulProp: item.terms.push_back(prop_term(kTermProp, n.a)); break;
        case Op::NegProp: case Op::MulNegProp: item.terms.push_back(prop_term(kTermNeg, n.a)); break;
        case Op::AbsProp: case Op::MulAbsProp: item.terms.push_back(prop_term(kTermAbs, n.a)); break;
        default: item.terms.push_back(table_term(n.a)); break;  // TableP, MulTableP
      }
    }
  } else if (p->constant) {
    // Reads no property and draws no random number: the same value every time.
    item.constant = true;
    item.value = f.evaluate(nullptr, nullptr);
  } else {
    item.general = static_cast<std::int32_t>(functions_.size() - 1);
  }
  items_.push_back(std::move(item));
  seqs_.emplace_back();
  // Unfinished until finish(): evaluate() refuses it (the code of its one operation, never
  // emitted by build(), goes to the refusal).
  ops_.assign(1, Instr{});
  ops_[0].code = kCodeCount + kLoadReg;
}

void FunctionBatch::finish() {
  if (planned_ == items_.size()) return;  // nothing added since the last finish()
  // Each item planned in the order added, on the state the items before it left (the same plan
  // as planning after every add()), then the operations built once.
  for (; planned_ < items_.size(); ++planned_) plan_item(planned_);
  build();
}

void FunctionBatch::plan_item(std::size_t index) {
  // Which prefix the new product can take from a register. A trie node is the product of a
  // sequence of terms from the start; it is findable (in children_) while no function since its
  // computation wrote a property it reads.
  const Item& item = items_[index];
  Plan plan;
  if (!item.terms.empty()) {
    int node = -1;
    std::size_t k = 0;
    for (; k < item.terms.size(); ++k) {
      const auto it = children_.find(term_key(node, item.terms[k]));
      if (it == children_.end()) break;
      node = it->second;
    }
    plan.matched = k;
    // From a register when that saves work: a prefix of two terms or more, or a table.
    if (node >= 0 && (k >= 2 || item.terms[0].kind == kTermTable)) {
      TrieNode& n = nodes_[static_cast<std::size_t>(node)];
      if (!n.needed && needed_ < kMaxRegisters) {
        n.needed = true;
        n.reg = needed_++;
        seqs_[n.item].clear();  // it saves the node now: emitted again
      }
      if (n.needed) plan.start = node;
    }
    for (; k < item.terms.size(); ++k) {
      TrieNode n;
      n.item = index;
      if (node >= 0) n.reads = nodes_[static_cast<std::size_t>(node)].reads;
      term_reads(item.terms[k], n.reads);
      nodes_.push_back(std::move(n));
      const int id = static_cast<int>(nodes_.size() - 1);
      children_[term_key(node, item.terms[k])] = id;
      plan.created.push_back(id);
      node = id;
    }
  }
  plans_.push_back(std::move(plan));
  // The function's output changes: prefixes that read it are no longer findable.
  if (item.output != kNoProperty) {
    for (auto it = children_.begin(); it != children_.end();) {
      const auto& r = nodes_[static_cast<std::size_t>(it->second)].reads;
      if (std::find(r.begin(), r.end(), item.output) != r.end()) it = children_.erase(it);
      else ++it;
    }
  }
}

void FunctionBatch::build() {
  std::vector<TrieNode>& nodes = nodes_;
  registers_ = needed_;

  // The operations, item by item, with the common neighbours fused (each item once, or again
  // when one of its nodes became needed since).
  ops_.clear();
  for (std::size_t i = 0; i < items_.size(); ++i) {
    std::vector<Instr>& seq = seqs_[i];
    if (!seq.empty()) {
      ops_.insert(ops_.end(), seq.begin(), seq.end());
      continue;
    }
    const Item& item = items_[i];
    const Plan& plan = plans_[i];
    if (item.general >= 0) {
      Instr o;
      o.code = kGeneral;
      o.b = item.general;
      seq.push_back(o);
    } else if (item.constant) {
      Instr o;
      o.code = kLoadConst;
      o.c = item.value;
      seq.push_back(o);
    } else {
      auto save = [&](std::size_t j) {
        if (j < plan.matched) return;
        const TrieNode& n = nodes[static_cast<std::size_t>(plan.created[j - plan.matched])];
        if (n.reg < 0) return;
        Instr o;
        o.code = kSave;
        o.d = n.reg;
        seq.push_back(o);
      };
      std::size_t j = 0;
      if (plan.start >= 0) {
        Instr o;
        o.code = kLoadReg;
        o.r = static_cast<std::uint16_t>(nodes[static_cast<std::size_t>(plan.start)].reg);
        seq.push_back(o);
        j = plan.matched;
      } else {
        seq.push_back(item_op(item.terms[0], false));
        save(0);
        j = 1;
      }
      for (; j < item.terms.size(); ++j) {
        seq.push_back(item_op(item.terms[j], true));
        save(j);
      }
      if (item.negative) {
        Instr o;
        o.code = kNeg;
        seq.push_back(o);
      }
    }
    const bool out = item.output != kNoProperty, sum = item.slot >= 0;
    if (out || sum) {
      Instr o;
      o.code = out && sum ? kOutSum : out ? kOut : kSum;
      o.o = item.output;
      o.s = item.slot;
      seq.push_back(o);
    }
    // Fuse neighbours, rules in priority order, until nothing changes.
    for (bool changed = true; changed;) {
      changed = false;
      for (int rule = 0; rule < kFuseRules; ++rule) {
        for (std::size_t k = 0; k + 1 < seq.size(); ++k) {
          Instr f;
          if (fuse(seq[k], seq[k + 1], rule, f)) {
            seq[k] = f;
            seq.erase(seq.begin() + static_cast<std::ptrdiff_t>(k) + 1);
            changed = true;
          }
        }
      }
    }
    ops_.insert(ops_.end(), seq.begin(), seq.end());
  }
  ops_.push_back(Instr{});  // kEnd

  // Brackets shared between 1-D tables of equal breakpoints (bit for bit) on the same,
  // unchanged property: the first lookup keeps its bracket in a slot (slot 0 is scratch), the
  // later ones become the twin code that reads it.
  struct Kept {
    std::int32_t record, ti;
    std::size_t producer;
    int slot;
  };
  auto breakpoints = [&](std::int32_t record, std::int64_t& n) {
    std::memcpy(&n, &t1data_[static_cast<std::size_t>(record) + 2], sizeof n);
    ++n;
    return t1data_.data() + record + 5;
  };
  std::vector<Kept> kept;
  int slots = 1;
  for (std::size_t k = 0; k < ops_.size(); ++k) {
    Instr& o = ops_[k];
    if (is_table1(o.code)) {
      o.tk = 0;
      std::int64_t n = 0;
      const double* x = breakpoints(o.e, n);
      auto it = std::find_if(kept.begin(), kept.end(), [&](const Kept& e) {
        std::int64_t m = 0;
        const double* y = breakpoints(e.record, m);
        return e.ti == o.ti && m == n &&
               std::memcmp(x, y, static_cast<std::size_t>(n) * sizeof(double)) == 0;
      });
      if (it == kept.end()) {
        kept.push_back(Kept{o.e, o.ti, k, -1});
      } else {
        if (it->slot < 0 && slots < kMaxBrackets) {
          it->slot = slots++;
          ops_[it->producer].tk = it->slot;
        }
        if (it->slot > 0) {
          o.tk = it->slot;
          o.code = static_cast<std::uint8_t>(o.code + 1);  // the twin that reuses the bracket
        }
      }
    }
    const bool writes = o.code == kOut || o.code == kOutSum || o.code >= kConstOutSum;
    if (writes) {
      kept.erase(std::remove_if(kept.begin(), kept.end(),
                                [&](const Kept& e) { return e.ti == o.o; }),
                 kept.end());
    }
  }

  // Neighbouring functions of the same simple shape adding to the same sum run as one
  // operation (the same arithmetic in the same order: the second reads values after the first
  // wrote its output).
  {
    std::size_t w = 0;
    for (std::size_t k = 0; k < ops_.size(); ++k) {
      Instr o = ops_[k];
      if (k + 1 < ops_.size()) {
        const Instr& y = ops_[k + 1];
        const bool pairable = o.code == kRegPropConstOutSum || o.code == kRegAbsConstOutSum ||
                              o.code == kRegConstOutSum || o.code == kRegPropSaveConstOutSum;
        if (pairable && y.code == o.code && y.s == o.s && o.code == kRegPropSaveConstOutSum) {
          o.code = kRegPropSaveConstOutSum2;
          o.ti = y.r;
          o.b = y.a;
          o.tk = y.d;
          o.c2 = y.c;
          o.e = y.o;
          ++k;
        } else if (pairable && y.code == o.code && y.s == o.s) {
          o.code = o.code == kRegPropConstOutSum   ? kRegPropConstOutSum2
                   : o.code == kRegAbsConstOutSum ? kRegAbsConstOutSum2
                                                   : kRegConstOutSum2;
          o.d = y.r;
          o.b = y.a;
          o.c2 = y.c;
          o.e = y.o;
          ++k;
        }
      }
      ops_[w++] = o;
    }
    ops_.resize(w);
  }

  // The axis sums: the running total of the current slot stays in a register while the
  // operations add to the same slot; an operation adding to another slot first stores the
  // total (in its p) and loads its own slot's. The additions are the same, in the same order,
  // as sums[s] += x each time (sums never overlap values, and nothing else reads them).
  first_slot_ = last_slot_ = -1;
  for (Instr& o : ops_) {
    if (!adds_to_sum(o.code)) continue;
    if (last_slot_ < 0) {
      first_slot_ = o.s;
    } else if (o.s != last_slot_) {
      o.p = last_slot_;
      o.code = static_cast<std::uint8_t>(o.code + kCodeCount);
    }
    last_slot_ = o.s;
  }

  // Where each operation runs (the labels of evaluate(), which it hands out to a batch whose
  // one operation is kEnd + kCodeCount), and the records of the 1-D tables.
  // (Portable dispatch: no addresses; evaluate() switches on the code.)
#if defined(AVSIM_FDM_THREADED_DISPATCH)
  static const void* const* const labels = [] {
    FunctionBatch request;  // not built: its one operation is the end
    request.ops_[0].code = kCodeCount;
    double out[1];
    request.evaluate(nullptr, nullptr, out);
    const void* const* table;
    std::memcpy(&table, out, sizeof table);
    return table;
  }();
#endif
  for (Instr& o : ops_) {
#if defined(AVSIM_FDM_THREADED_DISPATCH)
    o.l = labels[o.code];
#endif
    const std::uint8_t base = o.code >= kCodeCount ? o.code - kCodeCount : o.code;
    if (is_table1(base) || (base > 0 && is_table1(base - 1))) o.t = t1data_.data() + o.e;
  }
}

namespace {

[[noreturn, gnu::noinline, gnu::cold]] void refuse_unfinished(std::size_t functions) {
  throw std::logic_error("FunctionBatch::evaluate: the batch of " + std::to_string(functions) +
                         " functions was not finished (call finish() after the last add())");
}

// A 1-D table lookup from its record R (see table1_record) at v, keeping the bracket in slot k
// (bi, bf): bracket()'s interval and fraction, then the interpolation.
[[gnu::always_inline]] inline double table1_search(const double* R, double v, std::int64_t* bi,
                                                   double* bf, std::int32_t k) {
  const double* x = R + 5;
  std::int64_t lo, yd;
  double f = 0.0;
  if (!(v > x[0])) {
    lo = 0;  // below the range (or NaN): held at the first breakpoint
  } else if (v >= R[0]) {
    std::memcpy(&lo, R + 2, sizeof lo);  // n - 1: held at the last
  } else {
    // x[0] < v < x[n-1]: (v - x[0]) * scale is in [0, nb], the buckets' range.
    std::int64_t bk;
    std::memcpy(&bk, R + 4, sizeof bk);
    const auto b = static_cast<std::int64_t>((v - x[0]) * R[1]);
    std::memcpy(&lo, R + bk + b, sizeof lo);
    while (v < x[lo]) --lo;  // stops at 0 at the latest, as x[0] < v
    while (x[lo + 1] <= v) ++lo;  // stops at n - 2 at the latest, as v < x[n-1]
    f = (v - x[lo]) / (x[lo + 1] - x[lo]);
  }
  bi[k] = lo;
  bf[k] = f;
  std::memcpy(&yd, R + 3, sizeof yd);
  const double* p = R + yd + 2 * lo;
  return p[0] + f * p[1];
}

// The same lookup at the bracket kept in slot k by an earlier search of the same breakpoints.
[[gnu::always_inline]] inline double table1_reuse(const double* R, const std::int64_t* bi,
                                                  const double* bf, std::int32_t k) {
  std::int64_t yd;
  std::memcpy(&yd, R + 3, sizeof yd);
  const double* p = R + yd + 2 * bi[k];
  return p[0] + bf[k] * p[1];
}

}  // namespace

// Threaded dispatch: every operation ends with its own jump to the next one's code (GCC and
// Clang's labels as values), whose address build() stored in the operation: a load and an
// indirect jump instead of the switch loop's bounds test, table lookup and jump back; each
// operation's jump is predicted on its own, so a batch whose neighbours follow the same pattern
// every step dispatches without mispredictions. The first operation is reached by its code (so
// that a batch never built, whose one operation is the end, needs no address); code
// kEnd + kCodeCount, never built, writes the address of the label table (indexed by code) to
// the first 8 bytes of sums instead (build() asks for it once).
// Without threaded dispatch (kernels/dispatch.hpp) every jump goes through one switch on the
// code instead, to the same labels. The labels by code:
#define AVSIM_BATCH_LABELS(X) X(0, end) X(1, load_reg) X(2, load_prop) X(3, load_abs) \
  X(4, load_neg) X(5, load_const) X(6, load_table) X(7, load_table1) X(8, load_table1_r) \
  X(9, mul_prop) X(10, mul_abs) X(11, mul_neg) X(12, mul_const) X(13, mul_table) \
  X(14, mul_table1) X(15, mul_table1_r) X(16, save) X(17, neg) X(18, out) X(19, sum) \
  X(20, out_sum) X(21, general) X(22, reg_prop) X(23, reg_abs) X(24, mul_prop_const) \
  X(25, mul_prop_save) X(26, reg_prop_save) X(27, prop_prop_save) X(28, const_out_sum) \
  X(29, mul_prop_const_out_sum) X(30, mul_abs_const_out_sum) X(31, reg_prop_const_out_sum) \
  X(32, reg_abs_const_out_sum) X(33, reg_const_out_sum) X(34, mul_table1_out_sum) \
  X(35, mul_table1_out_sum_r) X(36, reg_table1_out_sum) X(37, reg_table1_out_sum_r) \
  X(38, reg_prop_save_prop_const_out_sum) X(39, mul_prop_save_const_out_sum) \
  X(40, reg_prop_save_const_out_sum) X(41, reg_prop_save_prop_save_const_out_sum) \
  X(42, prop_prop_save_table1_out_sum) X(43, prop_prop_save_table1_out_sum_r) \
  X(44, reg_prop_save_table1_out_sum) X(45, reg_prop_save_table1_out_sum_r) \
  X(46, reg_prop_const_out_sum2) X(47, reg_abs_const_out_sum2) X(48, reg_const_out_sum2) \
  X(49, reg_prop_save_const_out_sum2) X(50, label_request) X(51, unfinished) X(52, end) \
  X(53, end) X(54, end) X(55, end) X(56, end) X(57, end) X(58, end) X(59, end) X(60, end) \
  X(61, end) X(62, end) X(63, end) X(64, end) X(65, end) X(66, end) X(67, end) X(68, end) \
  X(69, sum_sw) X(70, out_sum_sw) X(71, end) X(72, end) X(73, end) X(74, end) X(75, end) \
  X(76, end) X(77, end) X(78, const_out_sum_sw) X(79, mul_prop_const_out_sum_sw) \
  X(80, mul_abs_const_out_sum_sw) X(81, reg_prop_const_out_sum_sw) \
  X(82, reg_abs_const_out_sum_sw) X(83, reg_const_out_sum_sw) X(84, mul_table1_out_sum_sw) \
  X(85, mul_table1_out_sum_r_sw) X(86, reg_table1_out_sum_sw) X(87, reg_table1_out_sum_r_sw) \
  X(88, reg_prop_save_prop_const_out_sum_sw) X(89, mul_prop_save_const_out_sum_sw) \
  X(90, reg_prop_save_const_out_sum_sw) X(91, reg_prop_save_prop_save_const_out_sum_sw) \
  X(92, prop_prop_save_table1_out_sum_sw) X(93, prop_prop_save_table1_out_sum_r_sw) \
  X(94, reg_prop_save_table1_out_sum_sw) X(95, reg_prop_save_table1_out_sum_r_sw) \
  X(96, reg_prop_const_out_sum2_sw) X(97, reg_abs_const_out_sum2_sw) \
  X(98, reg_const_out_sum2_sw) X(99, reg_prop_save_const_out_sum2_sw)
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
void FunctionBatch::evaluate(double* values, Rng* rng, double* sums) const {
  // kLabels[code]; the second half (from kCodeCount): the sum operations that switch slots (see
  // build()); the other entries of that half are never emitted.
#if defined(AVSIM_FDM_THREADED_DISPATCH)
  static const void* const kLabels[] = {AVSIM_BATCH_LABELS(AVSIM_FDM_LABEL_ADDRESS)};
  static_assert(sizeof kLabels / sizeof kLabels[0] == 2 * kCodeCount, "two labels per code");
  static_assert(sizeof(const void*) <= sizeof(double), "the label request");
#endif
  static_assert(kSum == 19 && kOutSum == 20 && kConstOutSum == 28 && kLoadTable1 == 7 &&
                    kMulTable1 == 14 && kMulTable1OutSum == 34 &&
                    kPropPropSaveTable1OutSum == 42 && kCodeCount == 50,
                "the table above");
  double reg[kMaxRegisters];
  std::int64_t bi[kMaxBrackets];
  double bf[kMaxBrackets];
  double x = 0.0;
  double acc = first_slot_ >= 0 ? sums[first_slot_] : 0.0;  // the current slot's total
  const Instr* o = ops_.data();
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#define AVSIM_NEXT  \
  ++o;              \
  goto* o->l;
#else
#define AVSIM_NEXT  \
  ++o;              \
  goto dispatch;
#endif
// An operation ending in "values[o] = x; sums[s] += x", in its two forms: the second stores
// the running total to sums[p], starts from sums[s] and continues as the first.
#define AVSIM_OUT_SUM(name, before, ...) \
  name##_sw:                             \
  sums[o->p] = acc;                      \
  acc = sums[o->s];                      \
  goto name;                             \
  name:                                  \
  before;                                \
  x = __VA_ARGS__;                       \
  values[o->o] = x;                      \
  acc += x;                              \
  AVSIM_NEXT
#define AVSIM_T1 table1_search(o->t, values[o->ti], bi, bf, o->tk)
#define AVSIM_T1R table1_reuse(o->t, bi, bf, o->tk)
// Two functions adding to the same sum: the first as AVSIM_OUT_SUM's, then the second.
#define AVSIM_OUT_SUM2(name, first, second) \
  name##_sw:                                \
  sums[o->p] = acc;                         \
  acc = sums[o->s];                         \
  goto name;                                \
  name:                                     \
  x = first;                                \
  values[o->o] = x;                         \
  acc += x;                                 \
  x = second;                               \
  values[o->e] = x;                         \
  acc += x;                                 \
  AVSIM_NEXT
#if defined(AVSIM_FDM_THREADED_DISPATCH)
  goto* kLabels[o->code];  // the first by its code: see build()
#else
dispatch:
  switch (o->code) {
    AVSIM_BATCH_LABELS(AVSIM_FDM_LABEL_CASE)
    default: goto end;  // (never: build() emits only the codes above)
  }
#endif
unfinished:
  refuse_unfinished(items_.size());
label_request: {
#if defined(AVSIM_FDM_THREADED_DISPATCH)
  const void* const* table = kLabels;
  std::memcpy(sums, &table, sizeof table);
#endif
  return;
}
load_reg: x = reg[o->r]; AVSIM_NEXT
load_prop: x = values[o->a]; AVSIM_NEXT
load_abs: x = std::fabs(values[o->a]); AVSIM_NEXT
load_neg: x = -values[o->a]; AVSIM_NEXT
load_const: x = o->c; AVSIM_NEXT
load_table: x = lookup_p(o->t, o->a, values); AVSIM_NEXT
load_table1: x = AVSIM_T1; AVSIM_NEXT
load_table1_r: x = AVSIM_T1R; AVSIM_NEXT
mul_prop: x *= values[o->a]; AVSIM_NEXT
mul_abs: x *= std::fabs(values[o->a]); AVSIM_NEXT
mul_neg: x *= -values[o->a]; AVSIM_NEXT
mul_const: x *= o->c; AVSIM_NEXT
mul_table: x *= lookup_p(o->t, o->a, values); AVSIM_NEXT
mul_table1: x *= AVSIM_T1; AVSIM_NEXT
mul_table1_r: x *= AVSIM_T1R; AVSIM_NEXT
save: reg[o->d] = x; AVSIM_NEXT
neg: x = -x; AVSIM_NEXT
out: values[o->o] = x; AVSIM_NEXT
sum_sw:
  sums[o->p] = acc;
  acc = sums[o->s];
  goto sum;
sum: acc += x; AVSIM_NEXT
AVSIM_OUT_SUM(out_sum, (void)0, x)
general: x = functions_[static_cast<std::size_t>(o->b)].evaluate(values, rng); AVSIM_NEXT
reg_prop: x = reg[o->r] * values[o->a]; AVSIM_NEXT
reg_abs: x = reg[o->r] * std::fabs(values[o->a]); AVSIM_NEXT
mul_prop_const: x = x * values[o->a] * o->c; AVSIM_NEXT
mul_prop_save:
  x *= values[o->a];
  reg[o->d] = x;
  AVSIM_NEXT
reg_prop_save:
  x = reg[o->r] * values[o->a];
  reg[o->d] = x;
  AVSIM_NEXT
prop_prop_save:
  x = values[o->a] * values[o->b];
  reg[o->d] = x;
  AVSIM_NEXT
AVSIM_OUT_SUM(const_out_sum, (void)0, x * o->c)
AVSIM_OUT_SUM(mul_prop_const_out_sum, (void)0, x * values[o->a] * o->c)
AVSIM_OUT_SUM(mul_abs_const_out_sum, (void)0, x * std::fabs(values[o->a]) * o->c)
AVSIM_OUT_SUM(reg_prop_const_out_sum, (void)0, reg[o->r] * values[o->a] * o->c)
AVSIM_OUT_SUM(reg_abs_const_out_sum, (void)0, reg[o->r] * std::fabs(values[o->a]) * o->c)
AVSIM_OUT_SUM(reg_const_out_sum, (void)0, reg[o->r] * o->c)
AVSIM_OUT_SUM(mul_table1_out_sum, (void)0, x * AVSIM_T1)
AVSIM_OUT_SUM(mul_table1_out_sum_r, (void)0, x * AVSIM_T1R)
AVSIM_OUT_SUM(reg_table1_out_sum, (void)0, reg[o->r] * AVSIM_T1)
AVSIM_OUT_SUM(reg_table1_out_sum_r, (void)0, reg[o->r] * AVSIM_T1R)
AVSIM_OUT_SUM(reg_prop_save_prop_const_out_sum,
              x = reg[o->r] * values[o->a]; reg[o->d] = x, x * values[o->b] * o->c)
AVSIM_OUT_SUM(mul_prop_save_const_out_sum, x *= values[o->a]; reg[o->d] = x, x * o->c)
AVSIM_OUT_SUM(reg_prop_save_const_out_sum,
              x = reg[o->r] * values[o->a]; reg[o->d] = x, x * o->c)
AVSIM_OUT_SUM(reg_prop_save_prop_save_const_out_sum,
              x = reg[o->r] * values[o->a]; reg[o->d] = x; x *= values[o->b]; reg[o->e] = x,
              x * o->c)
AVSIM_OUT_SUM(prop_prop_save_table1_out_sum,
              x = values[o->a] * values[o->b]; reg[o->d] = x, x * AVSIM_T1)
AVSIM_OUT_SUM(prop_prop_save_table1_out_sum_r,
              x = values[o->a] * values[o->b]; reg[o->d] = x, x * AVSIM_T1R)
AVSIM_OUT_SUM(reg_prop_save_table1_out_sum,
              x = reg[o->r] * values[o->a]; reg[o->d] = x, x * AVSIM_T1)
AVSIM_OUT_SUM(reg_prop_save_table1_out_sum_r,
              x = reg[o->r] * values[o->a]; reg[o->d] = x, x * AVSIM_T1R)
AVSIM_OUT_SUM2(reg_prop_const_out_sum2, reg[o->r] * values[o->a] * o->c,
               reg[o->d] * values[o->b] * o->c2)
AVSIM_OUT_SUM2(reg_abs_const_out_sum2, reg[o->r] * std::fabs(values[o->a]) * o->c,
               reg[o->d] * std::fabs(values[o->b]) * o->c2)
AVSIM_OUT_SUM2(reg_const_out_sum2, reg[o->r] * o->c, reg[o->d] * o->c2)
reg_prop_save_const_out_sum2_sw:
  sums[o->p] = acc;
  acc = sums[o->s];
  goto reg_prop_save_const_out_sum2;
reg_prop_save_const_out_sum2:
  x = reg[o->r] * values[o->a];
  reg[o->d] = x;
  x *= o->c;
  values[o->o] = x;
  acc += x;
  x = reg[o->ti] * values[o->b];
  reg[o->tk] = x;
  x *= o->c2;
  values[o->e] = x;
  acc += x;
  AVSIM_NEXT
#undef AVSIM_OUT_SUM2
#undef AVSIM_T1R
#undef AVSIM_T1
#undef AVSIM_OUT_SUM
#undef AVSIM_NEXT
end:
  if (last_slot_ >= 0) sums[last_slot_] = acc;
}
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#pragma GCC diagnostic pop
#endif
#undef AVSIM_BATCH_LABELS

const std::vector<PropertyIndex>& Function::inputs() const {
  static const std::vector<PropertyIndex> kNone;
  return program_ ? program_->inputs : kNone;
}

std::size_t Function::size() const { return program_ ? program_->nodes.size() : 0; }

Function compile_function(const xml::Element& element, PropertyCatalog& catalog,
                          const CompileOptions& options) {
  if (!element) throw Error("compile_function: no element");
  Function f;
  xml::Element body = element;
  const std::string name = element.name();
  if (name == "function") {
    const auto args = arguments(element);
    if (args.size() != 1) {
      element.fail("<function> needs exactly one operation, found " + std::to_string(args.size()));
    }
    body = args[0];
  }
  if ((name == "function" || name == "table" || name == "t") && element.has_attribute("name")) {
    f.output_ = intern_output(element, catalog, options);
  }
  Compiler c(catalog, options, element);
  const int need = c.expression(body);
  f.program_ = c.finish(need, element);
  return f;
}

Function compile_table(const xml::Element& element, PropertyCatalog& catalog,
                       const CompileOptions& options) {
  if (!element) throw Error("compile_table: no element");
  if (element.name() != "table" && element.name() != "t") {
    element.fail("expected a <table>, found <" + element.name() + ">");
  }
  return compile_function(element, catalog, options);
}

Function constant_function(double value) {
  auto p = std::make_shared<Program>();
  Node n;
  n.op = Op::Const;
  n.v = value;
  p->nodes.push_back(n);
  Function f;
  f.program_ = std::move(p);
  return f;
}

Function property_function(PropertyIndex index, bool negate) {
  if (index < 0) throw Error("property_function: invalid property index " + std::to_string(index));
  auto p = std::make_shared<Program>();
  Node n;
  n.op = negate ? Op::NegProp : Op::Prop;
  n.a = index;
  p->nodes.push_back(n);
  p->inputs.push_back(index);
  p->constant = false;
  Function f;
  f.program_ = std::move(p);
  return f;
}

PropertyRef parse_property_ref(const std::string& text, PropertyCatalog& catalog,
                               const xml::Element& where, const CompileOptions& options) {
  std::string_view s = text;
  auto trim = [](std::string_view& v) {
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
  };
  trim(s);
  PropertyRef ref;
  if (!s.empty() && s.front() == '-') {
    ref.negate = true;
    s.remove_prefix(1);
    trim(s);
  }
  if (s.empty()) where.fail("<" + where.name() + ">: expected a property name, found '" + text + "'");
  const std::string name = substitute_hash(std::string(s), where, options);
  if (!is_valid_property_name(name)) {
    where.fail("<" + where.name() + ">: '" + name + "' is not a valid property name");
  }
  ref.index = intern_at(name, catalog, where);
  return ref;
}

Function compile_value_or_property(const xml::Element& element, PropertyCatalog& catalog,
                                   const CompileOptions& options) {
  if (!element) throw Error("compile_value_or_property: no element");
  const auto args = arguments(element);
  if (!args.empty()) {
    if (args.size() != 1) {
      element.fail("<" + element.name() + "> needs one value, property or operation, found " +
                   std::to_string(args.size()) + " elements");
    }
    Compiler c(catalog, options, element);
    const int need = c.expression(args[0]);
    Function f;
    f.program_ = c.finish(need, element);
    return f;
  }
  const std::string text = element.text();
  if (text.empty()) {
    element.fail("<" + element.name() + ">: expected a number, a property name or a math element");
  }
  if (auto v = xml::parse_number(text)) return constant_function(*v);
  const PropertyRef ref = parse_property_ref(text, catalog, element, options);
  return property_function(ref.index, ref.negate);
}

double Table::lookup(double row, double column, double table) const {
  if (!data_) return 0.0;
  return internal::lookup(data_->data(), 0, row, column, table);
}

double Table::row_min() const {
  if (!data_) return 0.0;
  const double* base = data_->data();
  const double* t = dimension_ == 3 ? base + static_cast<std::ptrdiff_t>(base[2 + static_cast<int>(base[1])]) : base;
  return t[0] == 1.0 ? t[2] : t[3];
}

double Table::row_max() const {
  if (!data_) return 0.0;
  const double* base = data_->data();
  const double* t = dimension_ == 3 ? base + static_cast<std::ptrdiff_t>(base[2 + static_cast<int>(base[1])]) : base;
  const int n = static_cast<int>(t[1]);
  return t[0] == 1.0 ? t[2 + n - 1] : t[3 + n - 1];
}

Table parse_table(const xml::Element& table_element) {
  if (!table_element) throw Error("parse_table: no element");
  auto data = std::make_shared<std::vector<double>>();
  Table t;
  t.dimension_ = append_table(*data, table_element, 0);
  data->shrink_to_fit();
  t.data_ = std::move(data);
  return t;
}

}  // namespace fdm::internal
