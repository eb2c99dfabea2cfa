#include "math/condition.hpp"


#include <algorithm>
#include <cctype>
#include <sstream>

#include "fdm/error.hpp"
#include "xml/document_impl.hpp"

namespace fdm::internal {

namespace {

std::string_view trim_view(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

[[noreturn]] void fail_at(const xml::Element& where, int line, const std::string& message) {
  throw XmlError(where.file(), line > 0 ? line : where.line(), message);
}

bool parse_comparison(std::string_view token, Comparison& out) {
  std::string t(token);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "==" || t == "eq") out = Comparison::Equal;
  else if (t == "!=" || t == "ne") out = Comparison::NotEqual;
  else if (t == ">" || t == "gt") out = Comparison::Greater;
  else if (t == ">=" || t == "ge") out = Comparison::GreaterEqual;
  else if (t == "<" || t == "lt") out = Comparison::Less;
  else if (t == "<=" || t == "le") out = Comparison::LessEqual;
  else return false;
  return true;
}

// Reads the logic= attribute: false for AND (the default), true for OR.
bool parse_logic(const xml::Element& element) {
  if (!element.has_attribute("logic")) return false;
  std::string logic = element.attribute("logic");
  for (char& c : logic) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (logic == "AND") return false;
  if (logic == "OR") return true;
  element.fail("unknown logic '" + element.attribute("logic") + "' in <" + element.name() +
               "> (expected AND or OR)");
}

Condition::Node make_leaf(std::string_view text, PropertyCatalog& catalog,
                          const xml::Element& where, int line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t b = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > b) tokens.push_back(text.substr(b, i - b));
  }
  if (tokens.size() != 3) {
    fail_at(where, line,
            "malformed condition '" + std::string(trim_view(text)) +
                "': expected 'property OPERATOR value' (operators == != > >= < <= eq ne gt ge lt le)");
  }
  Condition::Node node;
  if (!parse_comparison(tokens[1], node.op)) {
    fail_at(where, line,
            "unknown comparison operator '" + std::string(tokens[1]) + "' in condition '" +
                std::string(trim_view(text)) + "' (expected == != > >= < <= eq ne gt ge lt le)");
  }
  node.lhs = parse_operand(tokens[0], catalog, where, line);
  node.rhs = parse_operand(tokens[2], catalog, where, line);
  return node;
}

}  // namespace

Operand parse_operand(std::string_view text_in, PropertyCatalog& catalog, const xml::Element& where,
                      int line) {
  const std::string_view text = trim_view(text_in);
  if (text.empty()) fail_at(where, line, "expected a number or a property name, found nothing");
  if (auto n = xml::parse_number(text)) return constant_operand(*n);
  Operand o;
  std::string_view name = text;
  if (name.front() == '-') {
    o.negate = true;
    name.remove_prefix(1);
  }
  if (!is_valid_property_name(name)) {
    fail_at(where, line,
            "'" + std::string(text) + "' is neither a number nor a valid property name");
  }
  o.index = catalog.intern(name);
  return o;
}

Operand parse_operand_element(const xml::Element& element, PropertyCatalog& catalog) {
  if (element.first_child()) {
    element.fail("<" + element.name() +
                 "> must hold a number or a property name, not child elements");
  }
  const std::string t = element.text();
  if (t.empty()) element.fail("<" + element.name() + "> is empty: expected a number or a property name");
  if (t.find('\n') != std::string::npos) {
    element.fail("<" + element.name() + "> must hold one number or property name, found '" + t + "'");
  }
  return parse_operand(t, catalog, element);
}

const char* to_string(Comparison c) {
  switch (c) {
    case Comparison::Equal: return "==";
    case Comparison::NotEqual: return "!=";
    case Comparison::Greater: return ">";
    case Comparison::GreaterEqual: return ">=";
    case Comparison::Less: return "<";
    case Comparison::LessEqual: return "<=";
  }
  return "?";
}

std::size_t Condition::comparison_count() const {
  return static_cast<std::size_t>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) { return !n.is_group; }));
}

bool Condition::evaluate_tree(const double* values) const {
  if (nodes_.empty()) return true;
  return evaluate_node(0, values);
}

void Condition::plan() {
  single_ = nodes_.size() == 2 && nodes_[0].is_group && nodes_[0].child_count == 1 &&
            !nodes_[1].is_group;
  leaf_ = single_ ? nodes_[1] : Node{};
}

bool Condition::evaluate_node(std::uint32_t index, const double* values) const {
  const Node& n = nodes_[index];
  if (!n.is_group) return compare(n, values);
  // Comparisons have no side effects, so short-circuiting gives JSBSim's result. Leaves are
  // compared here, only nested groups recurse.
  for (std::uint32_t k = 0; k < n.child_count; ++k) {
    const std::uint32_t c = children_[n.first_child + k];
    const Node& child = nodes_[c];
    const bool r = child.is_group ? evaluate_node(c, values) : compare(child, values);
    if (n.is_or && r) return true;
    if (!n.is_or && !r) return false;
  }
  return !n.is_or;
}

namespace {

// Appends the group `element` (and everything below it) to `c`'s node list, returning its index.
struct ConditionBuilder {
  std::vector<Condition::Node>& nodes;
  std::vector<std::uint32_t>& children;
  PropertyCatalog& catalog;

  std::uint32_t build(const xml::Element& element) {
    const std::uint32_t self = static_cast<std::uint32_t>(nodes.size());
    Condition::Node group;
    group.is_group = true;
    group.is_or = parse_logic(element);
    nodes.push_back(group);

    std::vector<std::uint32_t> mine;
    const std::string name = element.name();
    const xml::Node* all_nodes = element.document()->nodes.data();
    for (std::int32_t i = element.raw()->first_child; i != xml::Node::kNone; i = all_nodes[i].next_sibling) {
      const xml::Node& child = all_nodes[i];
      if (child.kind == xml::Node::Kind::Text) {
        const std::string_view all = child.value;
        int line = child.line;  // the line of the text's first character
        std::size_t begin = 0;
        while (begin <= all.size()) {
          std::size_t end = all.find('\n', begin);
          if (end == std::string_view::npos) end = all.size();
          const std::string_view one = trim_view(all.substr(begin, end - begin));
          if (!one.empty()) {
            const std::uint32_t leaf = static_cast<std::uint32_t>(nodes.size());
            nodes.push_back(make_leaf(one, catalog, element, line));
            mine.push_back(leaf);
          }
          if (end == all.size()) break;
          begin = end + 1;
          ++line;
        }
      } else if (child.kind == xml::Node::Kind::Element) {
        xml::Element sub(element.document(), &child);
        if (sub.name() != name) {
          sub.fail("<" + sub.name() + "> inside <" + name + ">: a condition may only nest <" +
                   name + "> elements");
        }
        mine.push_back(build(sub));
      }
      // Comments and other nodes are ignored.
    }
    if (mine.empty()) element.fail("empty condition: <" + name + "> holds no comparison");
    nodes[self].first_child = static_cast<std::uint32_t>(children.size());
    nodes[self].child_count = static_cast<std::uint32_t>(mine.size());
    children.insert(children.end(), mine.begin(), mine.end());
    return self;
  }
};

}  // namespace

Condition compile_condition(const xml::Element& element, PropertyCatalog& catalog) {
  Condition c;
  ConditionBuilder builder{c.nodes_, c.children_, catalog};
  builder.build(element);
  c.plan();
  return c;
}

Condition compile_condition_line(std::string_view text, PropertyCatalog& catalog,
                                 const xml::Element& where, int line) {
  Condition c;
  Condition::Node group;
  group.is_group = true;
  group.first_child = 0;
  group.child_count = 1;
  c.nodes_.push_back(group);
  c.nodes_.push_back(make_leaf(text, catalog, where, line));
  c.children_.push_back(1);
  c.plan();
  return c;
}

}  // namespace fdm::internal
