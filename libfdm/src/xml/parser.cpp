// libfdm's XML 1.0 parser: builds DocumentData's flat node tree straight from the file's text.
//
// Written for what JSBSim-format files need and what XML 1.0 calls well-formed: elements,
// attributes, character data, comments, CDATA sections, processing instructions anywhere (an XML
// declaration only at the very start), character references, XML's five predefined entities and
// the internal entities of a DOCTYPE (expand_doctype). No validation, no external entities, no
// namespaces processing (a ':' is a name character). Every error names the file and the line.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>

#include "fdm/error.hpp"
#include "xml/document_impl.hpp"

namespace fdm::xml {

namespace {

int line_of(const std::string& text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1;
}

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

bool is_name_start(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || u == '_' || u == ':' || u >= 0x80;
}

bool is_name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return is_name_start(c) || (u >= '0' && u <= '9') || u == '-' || u == '.';
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Where the DOCTYPE declaration starts, looked for in the prolog only (XML 1.0 production 22:
// the XML declaration, then comments, processing instructions and white space, in any order,
// around at most one DOCTYPE, before the root element): a "<!DOCTYPE" inside a comment or after
// the root element is not one. npos when there is none.
std::size_t find_doctype(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string::npos) return std::string::npos;
    if (text.compare(lt, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", lt + 4);
      if (end == std::string::npos) return std::string::npos;
      i = end + 3;
    } else if (text.compare(lt, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", lt + 2);
      if (end == std::string::npos) return std::string::npos;
      i = end + 2;
    } else if (text.compare(lt, 9, "<!DOCTYPE") == 0) {
      return lt;
    } else {
      return std::string::npos;  // the root element (or something the parser reports)
    }
  }
  return std::string::npos;
}

// Appends code point `cp` to `out` as UTF-8.
void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

class Parser {
 public:
  explicit Parser(DocumentData& data) : d_(data), s_(data.source.data()), n_(data.source.size()) {}

  void run() {
    std::size_t p = 0;
    if (d_.source.compare(0, 3, "\xEF\xBB\xBF") == 0) p = 3;  // UTF-8 byte order mark
    start_ = p;
    // Prolog: comments, processing instructions and white space before the root element.
    for (;;) {
      while (p < n_ && is_space(s_[p])) ++p;
      if (p >= n_) throw XmlError(d_.file, 1, "no root element");
      if (s_[p] != '<') fail(p, "text before the root element");
      if (starts(p, "<!--")) {
        p = skip_comment(p);
      } else if (starts(p, "<?")) {
        p = skip_pi(p);
      } else if (starts(p, "<!DOCTYPE")) {
        fail(p, "a DOCTYPE declaration is only allowed once, before the root element");
      } else if (p + 1 < n_ && is_name_start(s_[p + 1])) {
        break;
      } else {
        fail(p, "'<' not starting a tag");
      }
    }
    d_.nodes.reserve(n_ / 24 + 8);
    d_.attributes.reserve(n_ / 64 + 8);
    p = parse_root(p);
    // Epilog: only comments, processing instructions and white space may follow.
    for (;;) {
      while (p < n_ && is_space(s_[p])) ++p;
      if (p >= n_) break;
      if (starts(p, "<!--")) {
        p = skip_comment(p);
      } else if (starts(p, "<?")) {
        p = skip_pi(p);
      } else {
        fail(p, "content after the root element (a document has exactly one root element)");
      }
    }
  }

 private:
  struct Open {
    std::int32_t node;
    std::int32_t last_child = Node::kNone;
    std::int32_t last_element = Node::kNone;
  };

  bool starts(std::size_t p, const char* lit) const {
    const std::size_t len = std::strlen(lit);
    return p + len <= n_ && std::memcmp(s_ + p, lit, len) == 0;
  }

  [[noreturn]] void fail(std::size_t p, const std::string& what) const {
    throw XmlError(d_.file, line_of(d_.source, p), "malformed XML: " + what);
  }

  // The line of position p; positions are asked for in increasing order.
  std::int32_t line_at(std::size_t p) {
    for (const char* c = s_ + line_pos_; (c = static_cast<const char*>(std::memchr(c, '\n', static_cast<std::size_t>(s_ + p - c)))) != nullptr; ++c) {
      ++line_;
    }
    line_pos_ = p;
    return line_;
  }

  std::size_t skip_comment(std::size_t p) const {
    const std::size_t end = d_.source.find("-->", p + 4);
    if (end == std::string::npos) fail(p, "unterminated comment '<!--'");
    return end + 3;
  }

  std::size_t skip_pi(std::size_t p) const {
    const std::size_t end = d_.source.find("?>", p + 2);
    if (end == std::string::npos) fail(p, "unterminated processing instruction '<?'");
    std::size_t name_end = p + 2;
    while (name_end < end && is_name_char(s_[name_end])) ++name_end;
    const std::string target = upper(std::string_view(s_ + p + 2, name_end - p - 2));
    if (target.empty()) fail(p, "processing instruction without a target name");
    if (target == "XML" && p != start_) {
      fail(p, "an XML declaration '<?xml ...?>' is only allowed at the very start of the file");
    }
    return end + 2;
  }

  std::size_t read_name(std::size_t p) const {
    while (p < n_ && is_name_char(s_[p])) ++p;
    return p;
  }

  // Decodes the references in s_[b, e) (and, for attributes, turns white space into spaces).
  // Returns a view of the source when nothing had to change.
  std::string_view decode(std::size_t b, std::size_t e, bool attribute) {
    bool plain = true;
    for (std::size_t i = b; i < e && plain; ++i) {
      const char c = s_[i];
      if (c == '&' || (attribute && (c == '\n' || c == '\t'))) plain = false;
    }
    if (plain) return std::string_view(s_ + b, e - b);
    std::string& out = d_.decoded.emplace_back();
    out.reserve(e - b);
    for (std::size_t i = b; i < e; ++i) {
      const char c = s_[i];
      if (c != '&') {
        out.push_back(attribute && (c == '\n' || c == '\t') ? ' ' : c);
        continue;
      }
      const std::size_t semi = d_.source.find(';', i);
      if (semi == std::string::npos || semi >= e) fail(i, "'&' not starting a reference (write &amp;)");
      const std::string_view ref(s_ + i + 1, semi - i - 1);
      if (!ref.empty() && ref[0] == '#') {
        const bool hex = ref.size() > 1 && ref[1] == 'x';
        const std::string_view digits = ref.substr(hex ? 2 : 1);
        unsigned long cp = 0;
        bool ok = !digits.empty() && digits.size() <= 8;
        for (char ch : digits) {
          if (!ok) break;
          if (ch >= '0' && ch <= '9') cp = cp * (hex ? 16 : 10) + static_cast<unsigned long>(ch - '0');
          else if (hex && ch >= 'a' && ch <= 'f') cp = cp * 16 + static_cast<unsigned long>(ch - 'a' + 10);
          else if (hex && ch >= 'A' && ch <= 'F') cp = cp * 16 + static_cast<unsigned long>(ch - 'A' + 10);
          else ok = false;
        }
        if (!ok || cp == 0 || cp > 0x10FFFF) fail(i, "bad character reference '&" + std::string(ref) + ";'");
        append_utf8(out, cp);
      } else if (ref == "lt") {
        out.push_back('<');
      } else if (ref == "gt") {
        out.push_back('>');
      } else if (ref == "amp") {
        out.push_back('&');
      } else if (ref == "apos") {
        out.push_back('\'');
      } else if (ref == "quot") {
        out.push_back('"');
      } else {
        bool name = !ref.empty() && is_name_start(ref[0]);
        for (char ch : ref) name = name && is_name_char(ch);
        if (!name) fail(i, "'&' not starting a reference (write &amp;)");
        throw XmlError(d_.file, line_of(d_.source, i),
                       "undeclared entity '&" + std::string(ref) + ";' (declare it in the DOCTYPE's internal subset)");
      }
      i = semi;
    }
    return out;
  }

  std::int32_t add_node(Node::Kind kind, std::string_view value, std::int32_t line) {
    const auto index = static_cast<std::int32_t>(d_.nodes.size());
    Node& node = d_.nodes.emplace_back();
    node.kind = kind;
    node.value = value;
    node.line = line;
    if (!stack_.empty()) {
      Open& top = stack_.back();
      Node& parent = d_.nodes[static_cast<std::size_t>(top.node)];
      node.parent = top.node;
      if (top.last_child == Node::kNone) parent.first_child = index;
      else d_.nodes[static_cast<std::size_t>(top.last_child)].next_sibling = index;
      top.last_child = index;
      if (kind == Node::Kind::Element) {
        if (top.last_element == Node::kNone) parent.first_element = index;
        else d_.nodes[static_cast<std::size_t>(top.last_element)].next_element = index;
        top.last_element = index;
      } else if (kind == Node::Kind::Text) {
        if (parent.text_count++ == 0) parent.first_text = index;
      }
    }
    return index;
  }

  // Reads the start tag at p ('<' followed by a name start). Returns the position after it;
  // `empty` says whether it was an empty-element tag.
  std::size_t start_tag(std::size_t p, bool& empty) {
    const std::size_t name_end = read_name(p + 1);
    const std::int32_t index = add_node(Node::Kind::Element, std::string_view(s_ + p + 1, name_end - p - 1), line_at(p));
    const auto attribute_begin = static_cast<std::int32_t>(d_.attributes.size());
    std::size_t q = name_end;
    for (;;) {
      const std::size_t before = q;
      while (q < n_ && is_space(s_[q])) ++q;
      if (q >= n_) fail(p, "unterminated start tag <" + std::string(d_.nodes[static_cast<std::size_t>(index)].value) + ">");
      if (s_[q] == '>') {
        empty = false;
        ++q;
        break;
      }
      if (s_[q] == '/' && q + 1 < n_ && s_[q + 1] == '>') {
        empty = true;
        q += 2;
        break;
      }
      if (q == before || !is_name_start(s_[q])) {
        fail(q, "unexpected '" + std::string(1, s_[q]) + "' in the start tag <" +
                    std::string(d_.nodes[static_cast<std::size_t>(index)].value) + ">");
      }
      const std::size_t attr_end = read_name(q);
      const std::string_view attr_name(s_ + q, attr_end - q);
      std::size_t r = attr_end;
      while (r < n_ && is_space(s_[r])) ++r;
      if (r >= n_ || s_[r] != '=') fail(r, "attribute '" + std::string(attr_name) + "' without '=' and a quoted value");
      ++r;
      while (r < n_ && is_space(s_[r])) ++r;
      if (r >= n_ || (s_[r] != '"' && s_[r] != '\'')) fail(r, "attribute '" + std::string(attr_name) + "': the value must be quoted");
      const char quote = s_[r];
      const char* close = static_cast<const char*>(std::memchr(s_ + r + 1, quote, n_ - r - 1));
      if (!close) fail(r, "attribute '" + std::string(attr_name) + "': unterminated value");
      const auto value_end = static_cast<std::size_t>(close - s_);
      if (std::memchr(s_ + r + 1, '<', value_end - r - 1)) fail(r, "attribute '" + std::string(attr_name) + "': '<' in a value (write &lt;)");
      for (std::int32_t a = attribute_begin; a < static_cast<std::int32_t>(d_.attributes.size()); ++a) {
        if (d_.attributes[static_cast<std::size_t>(a)].name == attr_name) fail(q, "attribute '" + std::string(attr_name) + "' given twice");
      }
      const std::string_view value = decode(r + 1, value_end, true);
      d_.attributes.push_back(Attribute{attr_name, value});
      q = value_end + 1;
    }
    Node& node = d_.nodes[static_cast<std::size_t>(index)];
    node.attribute_begin = attribute_begin;
    node.attribute_count = static_cast<std::int32_t>(d_.attributes.size()) - attribute_begin;
    if (!empty) stack_.push_back(Open{index});
    return q;
  }

  std::size_t parse_root(std::size_t p) {
    bool empty = false;
    p = start_tag(p, empty);
    d_.root = 0;
    if (empty) return p;
    while (!stack_.empty()) {
      // Character data up to the next markup.
      const char* lt = static_cast<const char*>(std::memchr(s_ + p, '<', n_ - p));
      const std::size_t text_end = lt ? static_cast<std::size_t>(lt - s_) : n_;
      if (text_end > p) {
        std::size_t first = p;
        while (first < text_end && is_space(s_[first])) ++first;
        if (first < text_end) add_node(Node::Kind::Text, decode(p, text_end, false), line_at(p));
      }
      if (!lt) {
        const Node& open = d_.nodes[static_cast<std::size_t>(stack_.back().node)];
        throw XmlError(d_.file, line_of(d_.source, n_),
                       "malformed XML: <" + std::string(open.value) + "> opened at line " + std::to_string(open.line) +
                           " is not closed");
      }
      p = text_end;
      if (p + 1 < n_ && s_[p + 1] == '/') {
        const std::size_t name_end = read_name(p + 2);
        const std::string_view name(s_ + p + 2, name_end - p - 2);
        std::size_t q = name_end;
        while (q < n_ && is_space(s_[q])) ++q;
        if (q >= n_ || s_[q] != '>') fail(p, "bad end tag </" + std::string(name) + ">");
        const Node& open = d_.nodes[static_cast<std::size_t>(stack_.back().node)];
        if (name != open.value) {
          fail(p, "</" + std::string(name) + "> closes <" + std::string(open.value) + "> opened at line " +
                      std::to_string(open.line));
        }
        stack_.pop_back();
        p = q + 1;
      } else if (starts(p, "<!--")) {
        const std::size_t end = skip_comment(p);
        add_node(Node::Kind::Comment, std::string_view(s_ + p + 4, end - 3 - p - 4), line_at(p));
        p = end;
      } else if (starts(p, "<![CDATA[")) {
        const std::size_t end = d_.source.find("]]>", p + 9);
        if (end == std::string::npos) fail(p, "unterminated CDATA section '<![CDATA['");
        add_node(Node::Kind::Text, std::string_view(s_ + p + 9, end - p - 9), line_at(p + 9));
        p = end + 3;
      } else if (starts(p, "<?")) {
        p = skip_pi(p);
      } else if (p + 1 < n_ && is_name_start(s_[p + 1])) {
        p = start_tag(p, empty);
      } else if (starts(p, "<!")) {
        fail(p, "unexpected '<!' markup inside an element");
      } else {
        fail(p, "'<' not starting a tag (write &lt;)");
      }
    }
    return p;
  }

  DocumentData& d_;
  const char* s_;
  std::size_t n_;
  std::size_t start_ = 0;
  std::size_t line_pos_ = 0;
  std::int32_t line_ = 1;
  std::vector<Open> stack_;
};

}  // namespace

bool expand_doctype(std::string& text, const std::string& file) {
  const std::size_t doctype = find_doctype(text);
  if (doctype == std::string::npos) return false;
  // Find the end of the DOCTYPE: '>' after the closing ']' of an internal subset, if any.
  std::size_t pos = doctype + 9;
  std::size_t subset_begin = std::string::npos, subset_end = std::string::npos;
  char quote = 0;
  for (; pos < text.size(); ++pos) {
    const char c = text[pos];
    // Comments in the internal subset may hold quotes or brackets: skip them whole.
    if (!quote && subset_begin != std::string::npos && text.compare(pos, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", pos + 4);
      if (end == std::string::npos) break;
      pos = end + 2;
      continue;
    }
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '[' && subset_begin == std::string::npos) subset_begin = pos + 1;
    else if (c == ']' && subset_begin != std::string::npos) subset_end = pos;
    else if (c == '>' && (subset_begin == std::string::npos || subset_end != std::string::npos)) break;
  }
  if (pos >= text.size()) throw XmlError(file, line_of(text, doctype), "unterminated <!DOCTYPE declaration");
  std::map<std::string, std::string> entities;
  if (subset_begin != std::string::npos) {
    std::string subset = text.substr(subset_begin, subset_end - subset_begin);
    // Blank out comments (keeping their newlines) so that an <!ENTITY inside one is not read.
    for (std::size_t c = subset.find("<!--"); c != std::string::npos; c = subset.find("<!--", c)) {
      std::size_t end = subset.find("-->", c + 4);
      end = end == std::string::npos ? subset.size() : end + 3;
      for (std::size_t k = c; k < end; ++k) {
        if (subset[k] != '\n') subset[k] = ' ';
      }
      c = end;
    }
    std::size_t p = 0;
    while ((p = subset.find("<!ENTITY", p)) != std::string::npos) {
      p += 8;
      while (p < subset.size() && std::isspace(static_cast<unsigned char>(subset[p]))) ++p;
      std::size_t name_begin = p;
      while (p < subset.size() && !std::isspace(static_cast<unsigned char>(subset[p]))) ++p;
      std::string name = subset.substr(name_begin, p - name_begin);
      while (p < subset.size() && std::isspace(static_cast<unsigned char>(subset[p]))) ++p;
      if (p >= subset.size() || (subset[p] != '"' && subset[p] != '\'')) {
        throw XmlError(file, line_of(text, subset_begin + p),
                       "entity '" + name + "': expected a quoted value (external entities are not supported)");
      }
      const char q = subset[p++];
      const std::size_t value_end = subset.find(q, p);
      if (value_end == std::string::npos) throw XmlError(file, 0, "entity '" + name + "': unterminated value");
      entities[name] = subset.substr(p, value_end - p);
      p = value_end + 1;
    }
  }
  const std::string decl = text.substr(doctype, pos + 1 - doctype);
  std::string out = text.substr(0, doctype);
  out.append(static_cast<std::size_t>(std::count(decl.begin(), decl.end(), '\n')), '\n');
  std::string rest = text.substr(pos + 1);
  // Substitute &name; for declared entities (values may refer to earlier entities: repeat a few times).
  for (int round = 0; round < 4 && !entities.empty(); ++round) {
    bool changed = false;
    std::string next;
    next.reserve(rest.size());
    for (std::size_t i = 0; i < rest.size(); ++i) {
      if (rest[i] == '&') {
        const std::size_t semi = rest.find(';', i);
        if (semi != std::string::npos && semi - i < 64) {
          auto it = entities.find(rest.substr(i + 1, semi - i - 1));
          if (it != entities.end()) {
            next += it->second;
            i = semi;
            changed = true;
            continue;
          }
        }
      }
      next.push_back(rest[i]);
    }
    rest.swap(next);
    if (!changed) break;
  }
  text = out + rest;
  return true;
}

void parse_document(DocumentData& data) {
  // XML 1.0 end-of-line handling: CR LF and a lone CR read as LF.
  if (data.source.find('\r') != std::string::npos) {
    std::string& s = data.source;
    std::size_t w = 0;
    for (std::size_t r = 0; r < s.size(); ++r) {
      if (s[r] == '\r') {
        s[w++] = '\n';
        if (r + 1 < s.size() && s[r + 1] == '\n') ++r;
      } else {
        s[w++] = s[r];
      }
    }
    s.resize(w);
  }
  Parser(data).run();
}

}  // namespace fdm::xml
