// FunctionBatch: many compiled functions planned together into one flat array of operations
// on a running value (prefix sharing, fused neighbours, kept 1-D table brackets), and its
// threaded evaluator (kernels/dispatch.hpp). The single function's evaluator is function.cpp.
#include "math/function.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "fdm/error.hpp"
#include "kernels/dispatch.hpp"
#include "math/function_program.hpp"

namespace fdm::internal {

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

}  // namespace fdm::internal
