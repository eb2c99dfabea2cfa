// JSBSim <function> / <table> compiler: parses the XML (operations, operands, tables) into a
// Program (math/function_program.hpp), folding sub-expressions whose operands are all constant
// at compile time; the evaluator is function.cpp.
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
#include "math/function_program.hpp"

namespace fdm::internal {

namespace {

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
