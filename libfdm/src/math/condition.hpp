// Private to libfdm: JSBSim conditions (<test> in <switch> and <distributor>, <condition> in
// script <event>s) compiled to a small tree that reads property values by index.
//
// A condition element holds one comparison per text line, "property OP value-or-property", and
// optionally nested elements of the same name (a <test> nests <test>s, a <condition> nests
// <condition>s), combined by the element's logic="AND" (default) or logic="OR". OP is one of
// == != > < >= <= eq ne gt lt ge le (any case). Either side may be a number or a property name,
// a property optionally prefixed with '-' to read it negated.
//
//   <test logic="OR" value="1">
//     aero/qbar-psf gt 20
//     <test logic="AND">
//       gear/wow == 1
//       velocities/vc-kts lt -fcs/min-speed
//     </test>
//   </test>
//
//   fdm::PropertyCatalog catalog;
//   fdm::internal::Condition c = fdm::internal::compile_condition(element, catalog);
//   bool pass = c.evaluate(values.data());
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fdm/properties.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// A number, or a property read (negated when written "-name"). Trivially copyable.
struct Operand {
  PropertyIndex index = kNoProperty;  // kNoProperty: the operand is `constant`
  double constant = 0.0;
  bool negate = false;

  double read(const double* values) const {
    if (index == kNoProperty) return constant;
    return negate ? -values[index] : values[index];
  }
  bool is_constant() const { return index == kNoProperty; }
};

// An operand that is the number `value`.
inline Operand constant_operand(double value) {
  Operand o;
  o.constant = value;
  return o;
}

// Parses `text` (white space around it is ignored) as a number or as a property name with an
// optional leading '-'. Properties are interned into `catalog`. Throws fdm::XmlError at `where`
// (at `line` when given, else at the element's line) when the text is empty or neither a number
// nor a valid property path.
Operand parse_operand(std::string_view text, PropertyCatalog& catalog, const xml::Element& where,
                      int line = 0);

// Parses the text of `element` as an operand (see parse_operand). Throws if the element has child
// elements or no text.
Operand parse_operand_element(const xml::Element& element, PropertyCatalog& catalog);

enum class Comparison { Equal, NotEqual, Greater, GreaterEqual, Less, LessEqual };

// @return "==", "!=", ">", ">=", "<" or "<=".
const char* to_string(Comparison c);

// A compiled condition. Cheap to copy, immutable; evaluate() never allocates or throws.
class Condition {
 public:
  // An empty condition; evaluate() returns true.
  Condition() = default;

  // True when every comparison (AND) or any comparison (OR) of the root group holds, nested
  // groups evaluated recursively. Comparisons are on doubles, == and != exact as in JSBSim.
  bool evaluate(const double* values) const {
    if (single_) return compare(leaf_, values);  // one comparison: no call
    return evaluate_tree(values);
  }

  // True if the condition holds no comparison (default-constructed).
  bool empty() const { return nodes_.empty(); }

  // Number of comparisons (leaves) in the tree.
  std::size_t comparison_count() const;

  // Builder interface used by the compiler (and tests).
  struct Node {
    bool is_group = false;
    bool is_or = false;            // group: OR instead of AND
    Comparison op = Comparison::Equal;
    Operand lhs, rhs;              // leaf
    std::uint32_t first_child = 0; // group: index into children_
    std::uint32_t child_count = 0;
  };

  // The one comparison evaluate() makes when the condition is a single comparison (a group of
  // one, AND or OR), else nullptr. Valid as long as this condition.
  const Node* single_comparison() const { return single_ ? &leaf_ : nullptr; }

  // a OP b, as evaluate() compares (== and != exact; any comparison but != false with a NaN).
  static bool holds(Comparison op, double a, double b) {
    switch (op) {
      case Comparison::Equal: return a == b;
      case Comparison::NotEqual: return a != b;
      case Comparison::Greater: return a > b;
      case Comparison::GreaterEqual: return a >= b;
      case Comparison::Less: return a < b;
      case Comparison::LessEqual: return a <= b;
    }
    return false;
  }

 private:
  friend Condition compile_condition(const xml::Element&, PropertyCatalog&);
  friend Condition compile_condition_line(std::string_view, PropertyCatalog&, const xml::Element&,
                                          int);
  // One comparison leaf.
  static bool compare(const Node& n, const double* values) {
    return holds(n.op, n.lhs.read(values), n.rhs.read(values));
  }
  bool evaluate_tree(const double* values) const;
  bool evaluate_node(std::uint32_t node, const double* values) const;
  // Sets single_ and leaf_ when the tree is one group holding one comparison (AND or OR of one
  // comparison is that comparison).
  void plan();
  std::vector<Node> nodes_;                // nodes_[0] is the root
  std::vector<std::uint32_t> children_;    // child node indices of each group, contiguous
  bool single_ = false;
  Node leaf_;                              // the comparison, when single_
};

// Compiles a condition element (<test>, <condition>, or any element name: nested groups must have
// the same name as their parent, as JSBSim requires). Throws fdm::XmlError naming file and line of
// the offending text line or element: unknown logic, malformed comparison, unknown operator,
// foreign child element, empty condition.
Condition compile_condition(const xml::Element& element, PropertyCatalog& catalog);

// Compiles a single comparison line "property OP value". Errors are reported at `where`, at `line`
// when given.
Condition compile_condition_line(std::string_view text, PropertyCatalog& catalog,
                                 const xml::Element& where, int line = 0);

}  // namespace fdm::internal
