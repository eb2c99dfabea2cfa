#include "xml/element.hpp"

#include "log_impl.hpp"
#include "xml/document_impl.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "fdm/error.hpp"
#include "load_settings.hpp"

namespace fdm::xml {

namespace {

std::string_view trim_view(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string trim(std::string_view s) { return std::string(trim_view(s)); }

bool same_name(std::string_view a, const char* b) {
  const std::size_t n = std::strlen(b);
  return a.size() == n && std::memcmp(a.data(), b, n) == 0;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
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
    add("FT4*SEC/SLUG", "valve", ft * ft * ft * ft / slug); add("M4*SEC/KG", "valve", 1.0);  // gas cell valves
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

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  std::string_view t = trim_view(text);
  if (t.empty()) return std::nullopt;
  // JSBSim takes a text as a number only if it is made of the characters of a decimal literal
  // (its is_number: "+-.0123456789Ee"); strtod alone would also take "nan", "inf" and hex
  // literals, which JSBSim reads as property names or rejects.
  if (t.find_first_not_of("+-.0123456789Ee") != std::string_view::npos) return std::nullopt;
  // from_chars reads what strtod reads (correctly rounded, the same double) without a copy and
  // without the locale; it takes no leading '+', so one is skipped (not a second sign).
  if (t[0] == '+') {
    t.remove_prefix(1);
    if (t.empty() || t[0] == '+' || t[0] == '-') return std::nullopt;
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  // strtod reports a subnormal result as a range error, which the loader has always refused.
  if (v != 0.0 && std::fabs(v) < std::numeric_limits<double>::min()) return std::nullopt;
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

std::string Element::name() const { return element_ ? std::string(element_->value) : std::string(); }

const std::string& Element::file() const {
  static const std::string none = "(no file)";
  return doc_ ? doc_->file : none;
}

int Element::line() const { return element_ ? element_->line : 0; }

namespace {

const Attribute* find_attribute(const DocumentData& doc, const Node* node, const char* name) {
  if (!node) return nullptr;
  const Attribute* a = doc.attributes.data() + node->attribute_begin;
  for (const Attribute* e = a + node->attribute_count; a != e; ++a) {
    if (same_name(a->name, name)) return a;
  }
  return nullptr;
}

}  // namespace

bool Element::has_attribute(const char* name) const {
  return element_ && find_attribute(*doc_, element_, name) != nullptr;
}

std::string Element::attribute(const char* name, std::string_view fallback) const {
  const Attribute* a = element_ ? find_attribute(*doc_, element_, name) : nullptr;
  return a ? trim(a->value) : std::string(fallback);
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
  if (!element_ || element_->text_count == 0) return {};
  const Node* nodes = doc_->nodes.data();
  if (element_->text_count == 1) return trim(nodes[element_->first_text].value);
  // Concatenate all text children (comments between text pieces are skipped).
  std::string out;
  for (std::int32_t i = element_->first_child; i != Node::kNone; i = nodes[i].next_sibling) {
    if (nodes[i].kind == Node::Kind::Text) out += nodes[i].value;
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
  if (!element_ || element_->parent == Node::kNone) return {};
  return Element(doc_, doc_->nodes.data() + element_->parent);
}

Element Element::first_child(const char* name) const {
  if (!element_) return {};
  const Node* nodes = doc_->nodes.data();
  for (std::int32_t i = element_->first_element; i != Node::kNone; i = nodes[i].next_element) {
    if (!name || same_name(nodes[i].value, name)) return Element(doc_, nodes + i);
  }
  return {};
}

Element Element::next_sibling(const char* name) const {
  if (!element_) return {};
  const Node* nodes = doc_->nodes.data();
  for (std::int32_t i = element_->next_element; i != Node::kNone; i = nodes[i].next_element) {
    if (!name || same_name(nodes[i].value, name)) return Element(doc_, nodes + i);
  }
  return {};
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
  return Element(data_, data_->nodes.data() + data_->root);
}

const std::string& Document::file() const { return data_->file; }

Document load_file(const std::filesystem::path& path) {
  auto data = std::make_shared<DocumentData>();
  data->file = path.string();
  std::FILE* f = std::fopen(data->file.c_str(), "rb");
  if (!f) throw XmlError(data->file, 0, "cannot open the file");
  char buffer[16384];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) data->source.append(buffer, got);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw XmlError(data->file, 0, "cannot read the file");
  expand_doctype(data->source, data->file);
  parse_document(*data);
  Document d;
  d.data_ = std::move(data);
  return d;
}

Document load_string(std::string_view text, const std::string& file_name) {
  auto data = std::make_shared<DocumentData>();
  data->file = file_name;
  data->source.assign(text);
  expand_doctype(data->source, file_name);
  parse_document(*data);
  Document d;
  d.data_ = std::move(data);
  return d;
}

}  // namespace fdm::xml
