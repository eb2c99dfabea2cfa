// Private to libfdm: the parsed form of one XML document (xml/parser.cpp builds it, xml/element.cpp
// reads it through fdm::xml::Element).
//
// The tree is a flat array of nodes linked by index; names and values are views into the
// document's own source text (or, when references had to be decoded, into `decoded`), so a
// document costs a handful of allocations however many elements it holds.
#pragma once

#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fdm::xml {

/// One node of the tree: an element, a piece of character data (text or a CDATA section), or a
/// comment (kept so that readers can count the lines it held). Processing instructions and the
/// DOCTYPE are not nodes.
struct Node {
  enum class Kind : std::uint8_t { Element, Text, Comment };
  static constexpr std::int32_t kNone = -1;

  Kind kind = Kind::Element;
  std::int32_t line = 0;  ///< 1-based line of the '<' of an element, of a text's first character
  std::string_view value;  ///< element name, or the text (references decoded), or the comment body
  std::int32_t parent = kNone;
  std::int32_t first_child = kNone;   ///< first child node of any kind
  std::int32_t next_sibling = kNone;  ///< next node of any kind
  std::int32_t first_element = kNone;  ///< first child element
  std::int32_t next_element = kNone;   ///< next sibling element
  std::int32_t attribute_begin = 0;    ///< index into DocumentData::attributes
  std::int32_t attribute_count = 0;
  std::int32_t text_count = 0;  ///< number of text children (elements only)
  std::int32_t first_text = kNone;  ///< first text child (elements only)
};

/// One attribute: name and value (references decoded, white space normalised as XML 1.0 says).
struct Attribute {
  std::string_view name;
  std::string_view value;
};

struct DocumentData {
  std::string file;
  std::string source;  ///< the file's text (after DOCTYPE entity expansion); nodes view into it
  std::deque<std::string> decoded;  ///< values that needed decoding (stable addresses)
  std::vector<Node> nodes;
  std::vector<Attribute> attributes;
  std::int32_t root = Node::kNone;
  mutable std::set<std::pair<int, std::string>> warned;  ///< (line, text) already logged
};

/// Parses `data.source` into data.nodes / data.attributes / data.root. Well-formed XML 1.0:
/// elements, attributes, text, comments, processing instructions anywhere (skipped; an XML
/// declaration only at the very start), CDATA sections, character references and XML's five
/// predefined entities. The DOCTYPE must have been removed (expand_doctype) before. Throws
/// fdm::XmlError naming data.file and the line ("malformed XML: ...", "undeclared entity ...").
void parse_document(DocumentData& data);

/// If the prolog of `text` holds a DOCTYPE declaration, reads the internal entities it declares,
/// replaces the declaration by as many newlines as it held (so line numbers stay those of the
/// file) and substitutes the declared entities' references in the rest. Returns true if it
/// changed `text`. Throws XmlError for an unterminated DOCTYPE or an external entity.
bool expand_doctype(std::string& text, const std::string& file);

}  // namespace fdm::xml
