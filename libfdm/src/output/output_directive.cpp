// Parsing of JSBSim's <output> directives (see fdm/output.hpp for the format).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/properties.hpp"
#include "model/definition_impl.hpp"
#include "output/output_impl.hpp"

namespace fdm {

const char* to_string(OutputType t) {
  switch (t) {
    case OutputType::Csv: return "CSV";
    case OutputType::Tabular: return "TABULAR";
    case OutputType::Socket: return "SOCKET";
    case OutputType::FlightGear: return "FLIGHTGEAR";
    case OutputType::None: return "NONE";
  }
  return "?";
}

const char* to_string(OutputProtocol p) { return p == OutputProtocol::Udp ? "UDP" : "TCP"; }

namespace internal {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

struct GroupName {
  const char* element;
  std::uint32_t bit;
};
constexpr GroupName kGroups[] = {
    {"simulation", kOutputSimulation}, {"aerosurfaces", kOutputAerosurfaces},
    {"rates", kOutputRates},           {"velocities", kOutputVelocities},
    {"forces", kOutputForces},         {"moments", kOutputMoments},
    {"atmosphere", kOutputAtmosphere}, {"massprops", kOutputMassProps},
    {"position", kOutputPosition},     {"coefficients", kOutputCoefficients},
    {"aerodynamics", kOutputCoefficients}, {"ground_reactions", kOutputGroundReactions},
    {"fcs", kOutputFcs},               {"propulsion", kOutputPropulsion},
};

// An integer attribute (port=, precision=): a number with no fraction, in [lo, hi].
int integer_attribute(const xml::Element& e, const char* name, int fallback, int lo, int hi) {
  if (!e.has_attribute(name)) return fallback;
  const std::string text = trimmed(e.attribute(name));
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end != '\0' || !std::isfinite(v) || v != std::floor(v) || v < lo || v > hi) {
    e.fail(std::string("<output> ") + name + "=\"" + text + "\" is not an integer in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// `e` is the <output> element whose children are read; its attributes are read from `a`, which
// is `e` itself or the element that included e's file with file= (whose attributes then override
// the file's, as JSBSim merges them).
OutputDirective parse_content(const xml::Element& e, const xml::Element& including) {
  auto src = [&](const char* name) -> const xml::Element& {
    return including && including.has_attribute(name) ? including : e;
  };
  OutputDirective d;
  d.file = e.file();
  d.line = e.line();
  d.name = src("name").attribute("name");
  const xml::Element& te = src("type");
  const std::string type = upper(trimmed(te.attribute("type")));
  if (type == "CSV") d.type = OutputType::Csv;
  else if (type == "TABULAR") d.type = OutputType::Tabular;
  else if (type == "SOCKET") d.type = OutputType::Socket;
  else if (type == "FLIGHTGEAR") d.type = OutputType::FlightGear;
  else if (type == "NONE" || type == "TERMINAL") d.type = OutputType::None;
  else if (type.empty()) te.fail("<output> needs a type= attribute (CSV, TABULAR, SOCKET, FLIGHTGEAR or NONE)");
  else te.fail("<output> type=\"" + te.attribute("type") + "\" is not a known output type (CSV, TABULAR, SOCKET, FLIGHTGEAR, NONE)");
  if (type == "TERMINAL") te.warn("<output type=\"TERMINAL\"> writes nothing (JSBSim does not implement it either)");

  if (const xml::Element& re = src("rate"); re.has_attribute("rate")) {
    const std::string text = trimmed(re.attribute("rate"));
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || !end || *end != '\0' || !std::isfinite(v)) {
      re.fail("<output> rate=\"" + text + "\" is not a number (records per second, Hz)");
    }
    if (v > 1000.0) re.warn("<output> rate=\"" + text + "\" is over 1000 Hz: 1000 Hz is used, as in JSBSim");
    if (v <= 0.0) re.warn("<output> rate=\"" + text + "\": the output is disabled, as in JSBSim");
    d.rate_hz = std::clamp(v, 0.0, 1000.0);
  }
  d.port = integer_attribute(src("port"), "port", 1138, 1, 65535);
  d.precision = integer_attribute(src("precision"), "precision", 7, 1, 30);
  if (const xml::Element& pe = src("protocol"); pe.has_attribute("protocol")) {
    const std::string p = upper(trimmed(pe.attribute("protocol")));
    if (p == "UDP") d.protocol = OutputProtocol::Udp;
    else if (p == "TCP" || p.empty()) d.protocol = OutputProtocol::Tcp;
    else pe.fail("<output> protocol=\"" + pe.attribute("protocol") + "\" is not TCP or UDP");
  }
  if ((d.type == OutputType::Csv || d.type == OutputType::Tabular) && trimmed(d.name).empty()) {
    // (JSBSim then fails to open the root folder as a file and writes nothing)
    src("name").warn(std::string("<output type=\"") + to_string(d.type) + "\"> has no name= (the file to write): it writes nothing");
    d.type = OutputType::None;
  }
  if ((d.type == OutputType::Socket || d.type == OutputType::FlightGear) && trimmed(d.name).empty()) {
    d.name = "localhost";
  }

  for (xml::Element c = e.first_child(); c; c = c.next_sibling()) {
    const std::string n = c.name();
    if (n == "property") {
      OutputProperty p;
      p.name = c.text();
      p.caption = c.attribute("caption");
      p.line = c.line();
      // (JSBSim warns and logs nothing for a property it cannot find; so does an OutputRun, and
      // a name that cannot be a property is warned about here, naming file and line)
      if (p.name.empty() || !is_valid_property_name(p.name)) {
        c.warn("<property> '" + p.name + "' in <output> is not a valid property name: it is not written");
        continue;
      }
      if (c.has_attribute("apply")) {
        c.warn("<property apply=\"" + c.attribute("apply") + "\"> in <output>: the template is not applied, the property is written as it is");
      }
      d.properties.push_back(std::move(p));
      continue;
    }
    const GroupName* g = nullptr;
    for (const GroupName& k : kGroups) {
      if (n == k.element) g = &k;
    }
    if (g) {
      const std::string v = upper(c.text());
      if (v == "ON") d.groups |= g->bit;
      else if (v != "OFF") c.warn("<" + n + "> in <output> is ON or OFF, not '" + c.text() + "': taken as OFF, as JSBSim does");
      continue;
    }
    if (n == "function") {
      c.warn("<function> in <output> is not supported: its column is not written");
      continue;
    }
    if (n == "documentation" || n == "description") continue;
    c.warn("unknown element <" + n + "> in <output> ignored");
  }
  return d;
}

}  // namespace

OutputDirective parse_output_directive(const xml::Element& element, const std::filesystem::path& base_dir,
                                       const std::filesystem::path& root_dir) {
  if (!element.has_attribute("file")) return parse_content(element, {});
  const std::string name = trimmed(element.attribute("file"));
  if (name.empty()) element.fail("<output file=\"\"> names no file");
  std::filesystem::path found;
  std::error_code ec;
  for (const std::filesystem::path& dir : {base_dir, root_dir, std::filesystem::path()}) {
    std::filesystem::path p = dir.empty() ? std::filesystem::path(name) : dir / name;
    if (p.extension() != ".xml" && !std::filesystem::is_regular_file(p, ec)) p += ".xml";
    if (std::filesystem::is_regular_file(p, ec)) {
      found = p;
      break;
    }
  }
  if (found.empty()) {
    element.fail("<output file=\"" + name + "\">: no such file in " + base_dir.string() +
                 (root_dir.empty() ? std::string() : " or " + root_dir.string()));
  }
  const xml::Document doc = xml::load_file(found);
  const xml::Element root = doc.root();
  if (root.name() != "output") root.fail("expected <output> as the root element of an output directive file, found <" + root.name() + ">");
  return parse_content(root, element);
}

const std::vector<OutputDirective>& aircraft_output_directives(const AircraftDefinition& definition) {
  return definition.impl().outputs;
}

}  // namespace internal

OutputSet OutputSet::load_directive_file(const std::filesystem::path& file) {
  const xml::Document doc = xml::load_file(file);
  const xml::Element root = doc.root();
  if (root.name() != "output") {
    root.fail("expected <output> as the root element of an output directive file, found <" + root.name() + ">");
  }
  OutputSet s;
  s.add(internal::parse_output_directive(root, file.parent_path(), {}));
  return s;
}

OutputSet OutputSet::load_directive_string(std::string_view text, const std::string& file_name) {
  const xml::Document doc = xml::load_string(text, file_name);
  const xml::Element root = doc.root();
  if (root.name() != "output") {
    root.fail("expected <output> as the root element of an output directive file, found <" + root.name() + ">");
  }
  OutputSet s;
  s.add(internal::parse_output_directive(root, std::filesystem::path(file_name).parent_path(), {}));
  return s;
}

OutputSet OutputSet::from_aircraft(const AircraftDefinition& definition) {
  OutputSet s;
  for (const OutputDirective& d : internal::aircraft_output_directives(definition)) s.add(d);
  return s;
}

OutputSet OutputSet::from_script(const Script& script) {
  OutputSet s;
  for (const OutputDirective& d : internal::script_output_directives(script)) s.add(d);
  return s;
}

void OutputSet::append(const OutputSet& other) {
  directives_.insert(directives_.end(), other.directives_.begin(), other.directives_.end());
}

void OutputSet::add(OutputDirective directive) { directives_.push_back(std::move(directive)); }

bool OutputSet::empty() const {
  return std::none_of(directives_.begin(), directives_.end(),
                      [](const OutputDirective& d) { return d.type != OutputType::None && d.rate_hz > 0.0; });
}

}  // namespace fdm
