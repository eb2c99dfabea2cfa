// JSBSim <function> / <table> evaluator: the stack machine that runs a compiled Program, the
// fast forms of the plain products, and the public Function and Table accessors. The compiler
// is function_compiler.cpp, the batch of functions function_batch.cpp, the shared program
// form math/function_program.hpp.
//
// A function compiles to a Program: a vector of 16-byte nodes in post order, run by a small
// stack machine with a fixed-size stack on the C++ stack, plus one contiguous vector of doubles
// that holds every table's breakpoints and values. Operands push, operations pop their
// arguments and push one result; ifthen compiles to conditional jumps so only the branch taken
// runs.
#include "math/function.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "fdm/error.hpp"
#include "math/function_program.hpp"

namespace fdm::internal {

namespace function_program {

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

}  // namespace function_program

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

const std::vector<PropertyIndex>& Function::inputs() const {
  static const std::vector<PropertyIndex> kNone;
  return program_ ? program_->inputs : kNone;
}

std::size_t Function::size() const { return program_ ? program_->nodes.size() : 0; }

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

}  // namespace fdm::internal
