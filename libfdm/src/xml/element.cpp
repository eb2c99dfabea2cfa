#include "xml/element.hpp"

#include "log_impl.hpp"
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "fdm/error.hpp"
#include "load_settings.hpp"

namespace fdm::xml {

struct DocumentData {
  std::string file;
  tinyxml2::XMLDocument doc;
  mutable std::set<std::pair<int, std::string>> warned;  // (line, text) already logged
};

namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

int line_at(const std::string& text, std::size_t pos) {
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(pos, text.size())), '\n')) + 1;
}

// Where the DOCTYPE declaration starts, looked for in the prolog only (XML 1.0 production 22:
// the XML declaration, then comments, processing instructions and white space, in any order,
// around at most one DOCTYPE, before the root element): a "<!DOCTYPE" written inside a comment
// or after the root element is not one. npos when there is none.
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

// TinyXML2 reads every "<?...?>" as an XML declaration and refuses one that follows anything but
// another declaration, so a well-formed file with a processing instruction after a comment (such
// as JSBSim's <?xml-stylesheet ...?> below a licence block) would be "malformed". Processing
// instructions carry nothing a flight model reads: remove every one except the XML declaration at
// the very start, keeping the newlines they held so that line numbers stay those of the file.
// Comments and CDATA sections are skipped whole, as are quoted attribute values inside tags. A
// second XML declaration (target "xml" in any case, not at the start) is not well-formed XML and
// is refused, as JSBSim's parser refuses it.
std::string remove_processing_instructions(const std::string& text, const std::string& file) {
  std::size_t start = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) start = 3;  // UTF-8 byte order mark
  std::string out;
  std::size_t copied = 0;  // text[0, copied) is in out (only filled once a PI is removed)
  bool changed = false;
  std::size_t i = start;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) break;  // the parser reports the unterminated comment
      i = end + 3;
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      const std::size_t end = text.find("]]>", i + 9);
      if (end == std::string::npos) break;
      i = end + 3;
    } else if (text.compare(i, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", i + 2);
      if (end == std::string::npos) throw XmlError(file, line_at(text, i), "malformed XML: unterminated processing instruction '<?'");
      std::size_t name_end = i + 2;
      while (name_end < end && !std::isspace(static_cast<unsigned char>(text[name_end]))) ++name_end;
      const std::string target = upper(std::string_view(text).substr(i + 2, name_end - i - 2));
      if (target == "XML") {
        if (i == start) {  // the XML declaration: TinyXML2 reads it
          i = end + 2;
          continue;
        }
        throw XmlError(file, line_at(text, i),
                       "malformed XML: an XML declaration '<?xml ...?>' is only allowed at the very start of the file");
      }
      if (target.empty()) throw XmlError(file, line_at(text, i), "malformed XML: processing instruction without a target name");
      out.append(text, copied, i - copied);
      out.append(static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                                     text.begin() + static_cast<std::ptrdiff_t>(end), '\n')),
                 '\n');
      copied = end + 2;
      changed = true;
      i = end + 2;
    } else if (text.compare(i, 2, "<!") == 0) {
      i += 2;  // DOCTYPE (removed before this runs) or a declaration the parser judges
    } else {
      // A tag: skip to its '>' outside quoted attribute values (which may hold "<?").
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < text.size(); ++j) {
        const char c = text[j];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      i = j;
    }
  }
  if (!changed) return text;
  out.append(text, copied, std::string::npos);
  return out;
}

// Expands the internal entities that a DOCTYPE declares and removes the DOCTYPE, which TinyXML2
// would keep as an unknown node. Line structure is kept: the removed declaration is replaced by
// as many newlines as it held, so the line numbers TinyXML2 reports stay those of the file.
std::string expand_entities(const std::string& text, const std::string& file) {
  const std::size_t doctype = find_doctype(text);
  if (doctype == std::string::npos) return text;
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
  if (pos >= text.size()) {
    const int line = static_cast<int>(std::count(text.begin(), text.begin() + doctype, '\n')) + 1;
    throw XmlError(file, line, "unterminated <!DOCTYPE declaration");
  }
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
        const int line = static_cast<int>(std::count(text.begin(), text.begin() + subset_begin + p, '\n')) + 1;
        throw XmlError(file, line, "entity '" + name + "': expected a quoted value (external entities are not supported)");
      }
      const char q = subset[p++];
      const std::size_t value_end = subset.find(q, p);
      if (value_end == std::string::npos) {
        throw XmlError(file, 0, "entity '" + name + "': unterminated value");
      }
      entities[name] = subset.substr(p, value_end - p);
      p = value_end + 1;
    }
  }
  const std::string decl = text.substr(doctype, pos + 1 - doctype);
  std::string out = text.substr(0, doctype);
  out.append(static_cast<std::size_t>(std::count(decl.begin(), decl.end(), '\n')), '\n');
  std::string rest = text.substr(pos + 1);
  if (entities.empty()) return out + rest;
  // Substitute &name; for declared entities (values may refer to earlier entities: repeat a few times).
  for (int round = 0; round < 4; ++round) {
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
  return out + rest;
}


struct UnitInfo {
  const char* kind;
  double to_si;
};

const std::multimap<std::string, UnitInfo>& unit_table() {
  static const std::multimap<std::string, UnitInfo> table = [] {
    constexpr double ft = 0.3048, in = 0.0254, lbm = 0.45359237, g0 = 9.80665;
    constexpr double lbf = lbm * g0, slug = lbf / ft, hp = 745.69987158227022;
    std::multimap<std::string, UnitInfo> t;
    auto add = [&t](const char* name, const char* kind, double f) { t.emplace(name, UnitInfo{kind, f}); };
    add("FT", "length", ft); add("M", "length", 1.0); add("IN", "length", in);
    add("KM", "length", 1000.0); add("MM", "length", 0.001); add("NM", "length", 1852.0);
    add("FT2", "area", ft * ft); add("M2", "area", 1.0); add("IN2", "area", in * in);
    add("FT3", "volume", ft * ft * ft); add("M3", "volume", 1.0); add("IN3", "volume", in * in * in);
    add("CC", "volume", 1e-6); add("L", "volume", 1e-3); add("LTR", "volume", 1e-3);
    add("GAL", "volume", 3.785411784e-3);
    add("LBS", "mass", lbm); add("KG", "mass", 1.0); add("SLUG", "mass", slug); add("SLUGS", "mass", slug);
    add("LBS", "force", lbf); add("LBF", "force", lbf); add("N", "force", 1.0);
    add("SLUG*FT2", "inertia", slug * ft * ft); add("KG*M2", "inertia", 1.0);
    add("RAD", "angle", 1.0); add("DEG", "angle", 3.14159265358979323846 / 180.0);
    add("FT/SEC", "speed", ft); add("FT/S", "speed", ft); add("M/S", "speed", 1.0);
    add("M/SEC", "speed", 1.0); add("KTS", "speed", 1852.0 / 3600.0); add("KT", "speed", 1852.0 / 3600.0);
    add("KM/H", "speed", 1.0 / 3.6); add("MPH", "speed", 0.44704);
    add("FT/SEC2", "acceleration", ft); add("M/S2", "acceleration", 1.0);
    add("RAD/SEC", "rate", 1.0); add("DEG/SEC", "rate", 3.14159265358979323846 / 180.0);
    add("RPM", "rate", 2.0 * 3.14159265358979323846 / 60.0);
    add("LBS/FT", "spring", lbf / ft); add("N/M", "spring", 1.0);
    add("LBS/FT/SEC", "damping", lbf / ft); add("N/M/SEC", "damping", 1.0);
    add("LBS/FT2/SEC2", "damping2", lbf / (ft * ft)); add("N/M2/SEC2", "damping2", 1.0);
    add("WATTS", "power", 1.0); add("W", "power", 1.0); add("KW", "power", 1000.0); add("HP", "power", hp);
    add("PSF", "pressure", lbf / (ft * ft)); add("LBS/FT2", "pressure", lbf / (ft * ft));
    add("PSI", "pressure", lbf / (in * in)); add("INHG", "pressure", 3386.389); add("PA", "pressure", 1.0);
    add("HPA", "pressure", 100.0); add("MBAR", "pressure", 100.0); add("ATM", "pressure", 101325.0);
    add("LBS/SEC", "massflow", lbm); add("KG/SEC", "massflow", 1.0); add("LBS/MIN", "massflow", lbm / 60.0);
    add("KG/MIN", "massflow", 1.0 / 60.0); add("LBS/HR", "massflow", lbm / 3600.0); add("KG/HR", "massflow", 1.0 / 3600.0);
    add("LBS/HP*HR", "bsfc", lbm / (hp * 3600.0)); add("KG/KW*HR", "bsfc", 1.0 / 3.6e6);
    add("LBS/LBF/HR", "tsfc", 1.0 / (g0 * 3600.0)); add("1/SEC", "frequency", 1.0); add("HZ", "frequency", 1.0);
    add("SEC", "time", 1.0); add("S", "time", 1.0); add("MIN", "time", 60.0); add("HR", "time", 3600.0);
    add("FT*LBS", "energy", lbf * ft); add("J", "energy", 1.0);
    add("LBS*FT", "torque", lbf * ft); add("N*M", "torque", 1.0);
    add("LBS/GAL", "density", lbm / 3.785411784e-3); add("KG/L", "density", 1000.0);
    add("KG/M3", "density", 1.0); add("SLUG/FT3", "density", slug / (ft * ft * ft));
    add("LBS/HP/HR", "bsfc", lbm / (hp * 3600.0)); add("FT/MIN", "speed", ft / 60.0);
    add("FT3/SEC2", "gm", ft * ft * ft); add("M3/SEC2", "gm", 1.0); add("M3/S2", "gm", 1.0);  // <planet><GM>
    add("AH", "charge", 3600.0); add("V", "voltage", 1.0); add("OHM", "resistance", 1.0);
    return t;
  }();
  return table;
}

bool is_temperature(const std::string& u) {
  return u == "K" || u == "R" || u == "DEGC" || u == "DEGF" || u == "C" || u == "F" || u == "DEGK" || u == "DEGR";
}

double temperature_to_k(double v, const std::string& u) {
  if (u == "K" || u == "DEGK") return v;
  if (u == "R" || u == "DEGR") return v * 5.0 / 9.0;
  if (u == "DEGC" || u == "C") return v + 273.15;
  return (v + 459.67) * 5.0 / 9.0;  // DEGF
}

double temperature_from_k(double k, const std::string& u) {
  if (u == "K" || u == "DEGK") return k;
  if (u == "R" || u == "DEGR") return k * 9.0 / 5.0;
  if (u == "DEGC" || u == "C") return k - 273.15;
  return k * 9.0 / 5.0 - 459.67;  // DEGF
}

// TinyXML2 keeps an undeclared entity reference as literal text; an XML parser must reject it
// (JSBSim's does). Throws XmlError at the first "&name;" that is neither one of XML's five
// predefined entities nor a character reference, outside comments and CDATA sections.
void reject_undeclared_entities(const std::string& text, const std::string& file) {
  std::size_t i = 0;
  while ((i = text.find_first_of("<&", i)) != std::string::npos) {
    if (text[i] == '<') {
      const char* close = nullptr;
      if (text.compare(i, 4, "<!--") == 0) close = "-->";
      else if (text.compare(i, 9, "<![CDATA[") == 0) close = "]]>";
      if (!close) {
        ++i;
        continue;
      }
      const std::size_t end = text.find(close, i);
      if (end == std::string::npos) return;  // the parser reports the unterminated section
      i = end + 3;
      continue;
    }
    std::size_t j = i + 1;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' ||
                               text[j] == '-' || text[j] == '.' || text[j] == ':')) {
      ++j;
    }
    const std::string name = text.substr(i + 1, j - i - 1);
    const bool reference = j < text.size() && text[j] == ';' && !name.empty();
    if (reference && name != "lt" && name != "gt" && name != "amp" && name != "apos" && name != "quot") {
      const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(i), '\n')) + 1;
      throw XmlError(file, line, "undeclared entity '&" + name + ";' (declare it in the DOCTYPE's internal subset)");
    }
    i = j;
  }
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  // JSBSim takes a text as a number only if it is made of the characters of a decimal literal
  // (its is_number: "+-.0123456789Ee"); strtod alone would also take "nan", "inf" and hex
  // literals, which JSBSim reads as property names or rejects.
  if (t.find_first_not_of("+-.0123456789Ee") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool is_known_unit(std::string_view unit) {
  const std::string u = upper(trim(unit));
  return unit_table().count(u) > 0 || is_temperature(u);
}

double convert(double value, std::string_view from_in, std::string_view to_in, const Element& where) {
  const std::string from = upper(trim(from_in));
  const std::string to = upper(trim(to_in));
  if (from.empty() || to.empty() || from == to) {
    if (!from.empty() && !is_known_unit(from)) where.fail("unknown unit '" + std::string(from_in) + "'");
    return value;
  }
  if (is_temperature(from) || is_temperature(to)) {
    if (!(is_temperature(from) && is_temperature(to))) {
      where.fail("cannot convert '" + from + "' to '" + to + "'");
    }
    return temperature_from_k(temperature_to_k(value, from), to);
  }
  const auto& table = unit_table();
  auto [fb, fe] = table.equal_range(from);
  auto [tb, te] = table.equal_range(to);
  if (fb == fe) where.fail("unknown unit '" + std::string(from_in) + "'");
  if (tb == te) where.fail("unknown unit '" + std::string(to_in) + "' (internal)");
  for (auto f = fb; f != fe; ++f) {
    for (auto t = tb; t != te; ++t) {
      if (std::string_view(f->second.kind) == t->second.kind) return value * f->second.to_si / t->second.to_si;
    }
  }
  where.fail("unit '" + from + "' given where a unit convertible to '" + to + "' was expected");
}

std::string Element::name() const { return element_ ? element_->Name() : std::string(); }

const std::string& Element::file() const {
  static const std::string none = "(no file)";
  return doc_ ? doc_->file : none;
}

int Element::line() const { return element_ ? element_->GetLineNum() : 0; }

bool Element::has_attribute(const char* name) const {
  return element_ && element_->Attribute(name) != nullptr;
}

std::string Element::attribute(const char* name, std::string_view fallback) const {
  const char* v = element_ ? element_->Attribute(name) : nullptr;
  return v ? trim(v) : std::string(fallback);
}

std::string Element::required_attribute(const char* name) const {
  if (!has_attribute(name)) fail("<" + this->name() + "> needs the attribute '" + name + "'");
  return attribute(name);
}

double Element::number_attribute(const char* name, double fallback) const {
  if (!has_attribute(name)) return fallback;
  const std::string v = attribute(name);
  auto n = parse_number(v);
  if (!n) fail("attribute '" + std::string(name) + "' of <" + this->name() + ">: expected a number, found '" + v + "'");
  return *n;
}

std::string Element::text() const {
  if (!element_) return {};
  // Concatenate all text children (comments between text pieces are skipped).
  std::string out;
  for (const tinyxml2::XMLNode* n = element_->FirstChild(); n; n = n->NextSibling()) {
    if (const tinyxml2::XMLText* t = n->ToText()) out += t->Value();
  }
  return trim(out);
}

double Element::number() const {
  const std::string t = text();
  auto n = parse_number(t);
  if (!n) fail("<" + name() + ">: expected a number, found '" + t + "'");
  return *n;
}

double Element::number(std::string_view to_unit) const {
  return convert(number(), attribute("unit"), to_unit, *this);
}

std::vector<double> Element::numbers() const {
  std::vector<double> out;
  std::istringstream in(text());
  std::string word;
  while (in >> word) {
    auto n = parse_number(word);
    if (!n) fail("<" + name() + ">: expected numbers, found '" + word + "'");
    out.push_back(*n);
  }
  return out;
}

Element Element::parent() const {
  if (!element_ || !element_->Parent()) return {};
  const tinyxml2::XMLElement* p = element_->Parent()->ToElement();
  return p ? Element(doc_, p) : Element();
}

Element Element::first_child(const char* name) const {
  if (!element_) return {};
  const tinyxml2::XMLElement* c = element_->FirstChildElement(name);
  return c ? Element(doc_, c) : Element();
}

Element Element::next_sibling(const char* name) const {
  if (!element_) return {};
  const tinyxml2::XMLElement* c = element_->NextSiblingElement(name);
  return c ? Element(doc_, c) : Element();
}

std::vector<Element> Element::children(const char* name) const {
  std::vector<Element> out;
  for (Element c = first_child(name); c; c = c.next_sibling(name)) out.push_back(c);
  return out;
}

Element Element::required_child(const char* name) const {
  Element c = first_child(name);
  if (!c) fail("<" + this->name() + "> needs a <" + name + "> element");
  return c;
}

double Element::child_number(const char* name, std::string_view to_unit, double fallback) const {
  Element c = first_child(name);
  return c ? c.number(to_unit) : fallback;
}

double Element::required_child_number(const char* name, std::string_view to_unit) const {
  return required_child(name).number(to_unit);
}

std::optional<double> Element::optional_child_number(const char* name, std::string_view to_unit) const {
  Element c = first_child(name);
  if (!c) return std::nullopt;
  return c.number(to_unit);
}

Eigen::Vector3d Element::triplet(std::string_view to_unit, bool rpy) const {
  // JSBSim reads every triplet alike (FGXMLElement::FindElementTripletConvertTo): the first
  // component is <x> or else <roll>, the second <y> or <pitch>, the third <z> or <yaw>, so a
  // <location> written with <roll>... or an <orient> written with <x>... reads the same there.
  // `rpy` only says which naming is looked for first.
  const char* xyz[3] = {"x", "y", "z"};
  const char* angles[3] = {"roll", "pitch", "yaw"};
  const std::string unit = attribute("unit");
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool any = false;
  int missing[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const char* first = rpy ? angles[i] : xyz[i];
    const char* second = rpy ? xyz[i] : angles[i];
    Element c = first_child(first);
    if (!c) c = first_child(second);
    if (c) {
      v[i] = convert(c.number(), unit, to_unit, c);
      any = true;
    } else {
      missing[i] = 1;
    }
  }
  if (any) {
    // A partly written triplet (a misspelt or upper-case component name) would otherwise read 0
    // silently; JSBSim prints "Could not find an X triplet item" there too. An element with no
    // component at all (<location name="CG"/>) is the origin, as in JSBSim, without a warning.
    for (int i = 0; i < 3; ++i) {
      if (missing[i]) {
        warn("<" + name() + "> has no <" + xyz[i] + "> (or <" + angles[i] + ">): that component is 0");
      }
    }
    for (Element c = first_child(); c; c = c.next_sibling()) {
      const std::string n = c.name();
      bool known = n == "documentation" || n == "description";
      for (int i = 0; i < 3; ++i) known = known || n == xyz[i] || n == angles[i];
      if (!known) c.warn("unknown element <" + n + "> in <" + name() + "> ignored (a triplet has x y z or roll pitch yaw)");
    }
  }
  return v;
}

void Element::fail(const std::string& message) const { throw XmlError(file(), line(), message); }

void Element::warn(const std::string& message) const {
  if (doc_ && !doc_->warned.emplace(line(), message).second) return;
  internal::log(LogLevel::Warning, file() + ":" + std::to_string(line()) + ": " + message);
}

void Element::warn_unknown_children(std::initializer_list<std::string_view> known) const {
  if (!internal::load_settings().warn_unknown_elements) return;
  for (Element c = first_child(); c; c = c.next_sibling()) {
    const std::string n = c.name();
    if (std::find(known.begin(), known.end(), n) == known.end()) {
      c.warn("unknown element <" + n + "> in <" + name() + "> ignored");
    }
  }
}

Element Document::root() const {
  return Element(data_, data_->doc.RootElement());
}

const std::string& Document::file() const { return data_->file; }

Document load_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw XmlError(path.string(), 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path.string());
}

Document load_string(std::string_view text, const std::string& file_name) {
  auto data = std::make_shared<DocumentData>();
  data->file = file_name;
  const std::string expanded = remove_processing_instructions(expand_entities(std::string(text), file_name), file_name);
  reject_undeclared_entities(expanded, file_name);
  const tinyxml2::XMLError rc = data->doc.Parse(expanded.c_str(), expanded.size());
  if (rc != tinyxml2::XML_SUCCESS) {
    const char* detail = data->doc.ErrorStr();
    throw XmlError(file_name, data->doc.ErrorLineNum(),
                   std::string("malformed XML: ") + (detail ? detail : tinyxml2::XMLDocument::ErrorIDToName(rc)));
  }
  if (!data->doc.RootElement()) throw XmlError(file_name, 1, "no root element");
  Document d;
  d.data_ = std::move(data);
  return d;
}

}  // namespace fdm::xml
