// Model::divergence_report: what went non-finite when a model diverged, and where it came from.
//
// Nothing here runs while the model steps: Model::step() only notices a non-finite state (as it
// always did). The report is built when asked for, from what the failing step left behind: the
// rigid state, the loads and the property values of that step. To name the origin it reads the
// aircraft's files again (the aircraft file, its <system file=> files and its engine and
// thruster files) and takes, among the properties with a non-finite value, the first one whose
// producer (a <function name=>, an FCS component's name or <output>, an engine file for
// propulsion/engine[i]/...) reads only finite properties: the one that turned finite inputs into
// a NaN or an infinity. Properties its producer reads that are themselves non-finite point
// further up the chain, so they are followed first.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "model/model_impl.hpp"
#include "xml/element.hpp"

namespace fdm {

namespace fs = std::filesystem;

namespace {

// An element of an aircraft file that writes a property, with the properties it reads.
struct Producer {
  std::string property;  // canonical
  std::string file;
  int line = 0;
  std::string what;      // "<function name=...>", "<pid name=...>" ...
  std::vector<std::string> inputs;  // canonical names read
};

bool looks_like_property(const std::string& s) {
  return !s.empty() && s.find('/') != std::string::npos && is_valid_property_name(s);
}

std::string strip_sign(std::string s) {
  while (!s.empty() && (s.front() == '-' || s.front() == ' ')) s.erase(s.begin());
  return s;
}

// The properties an element reads: <property>, <input>, <independentVar> texts and the
// property-like words of condition lines (<test>, <condition>).
void collect_inputs(const xml::Element& e, std::vector<std::string>& out) {
  for (xml::Element c = e.first_child(); c; c = c.next_sibling()) {
    const std::string n = c.name();
    if (n == "property" || n == "input" || n == "independentVar") {
      const std::string t = strip_sign(c.text());
      if (looks_like_property(t)) out.push_back(canonical_property_name(t));
    } else if (n == "test" || n == "condition") {
      std::istringstream words(c.text());
      for (std::string w; words >> w;) {
        w = strip_sign(w);
        if (looks_like_property(w)) out.push_back(canonical_property_name(w));
      }
    }
    collect_inputs(c, out);
  }
}

class ProducerIndex {
 public:
  explicit ProducerIndex(const AircraftDefinition& d) : root_(d.root_dir()), dir_(d.aircraft_dir()) {
    fs::path file = dir_ / (dir_.filename().string() + ".xml");
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return;
    read(file, 0);
  }

  const Producer* find(const std::string& property) const {
    auto it = by_property_.find(property);
    return it == by_property_.end() ? nullptr : &producers_[it->second];
  }
  const std::vector<std::string>& engine_files() const { return engine_files_; }

 private:
  void add(Producer p) {
    if (by_property_.count(p.property)) return;  // the first writer in file order
    by_property_[p.property] = producers_.size();
    producers_.push_back(std::move(p));
  }

  // The first existing file among `names` in the folders JSBSim looks in.
  fs::path locate(const std::string& name, std::initializer_list<fs::path> folders) const {
    std::error_code ec;
    for (const fs::path& f : folders) {
      for (const std::string& n : {name, name + ".xml"}) {
        if (fs::is_regular_file(f / n, ec)) return f / n;
      }
    }
    return {};
  }

  void read(const fs::path& file, int depth) {
    if (depth > 4) return;
    try {
      const xml::Document doc = xml::load_file(file);
      walk(doc.root(), depth, false);
    } catch (const Error&) {
      // a file the loader read once but cannot read now: no producers from it
    }
  }

  void walk(const xml::Element& e, int depth, bool in_channel) {
    for (xml::Element c = e.first_child(); c; c = c.next_sibling()) {
      const std::string n = c.name();
      if (n == "function" && c.has_attribute("name")) {
        Producer p{canonical_property_name(c.attribute("name")), c.file(), c.line(),
                   "<function name=\"" + c.attribute("name") + "\">", {}};
        collect_inputs(c, p.inputs);
        if (is_valid_property_name(p.property)) add(std::move(p));
        continue;
      }
      if (n == "system" && c.has_attribute("file")) {
        const fs::path f = locate(c.attribute("file"), {dir_ / "Systems", dir_, root_ / "systems"});
        if (!f.empty()) read(f, depth + 1);
      }
      if ((n == "engine" || n == "thruster") && c.has_attribute("file")) {
        const fs::path f = locate(c.attribute("file"), {root_ / "engine", dir_ / "Engines", dir_ / "engine", dir_});
        if (!f.empty() && n == "engine") engine_files_.push_back(f.string() + ":" + std::to_string(c.line()));
      }
      if (n == "channel") {
        walk(c, depth, true);
        continue;
      }
      if (in_channel && c.has_attribute("name")) {
        // An FCS component: it writes fcs/<name> (or its name when that is a path) and its <output>s.
        std::vector<std::string> inputs;
        collect_inputs(c, inputs);
        const std::string name = c.attribute("name");
        const std::string published = name.find('/') == std::string::npos ? "fcs/" + name : name;
        std::vector<std::string> outputs = {published};
        for (const xml::Element& o : c.children("output")) outputs.push_back(o.text());
        for (const std::string& out : outputs) {
          const std::string canon = canonical_property_name(out);
          if (!is_valid_property_name(canon)) continue;
          add(Producer{canon, c.file(), c.line(), "<" + n + " name=\"" + name + "\">", inputs});
        }
        continue;
      }
      walk(c, depth, in_channel);
    }
  }

  fs::path root_, dir_;
  std::vector<Producer> producers_;
  std::map<std::string, std::size_t> by_property_;
  std::vector<std::string> engine_files_;
};

const char* vector_state(const Eigen::Vector3d& v) { return v.allFinite() ? "finite" : "NOT FINITE"; }

}  // namespace

std::string Model::divergence_report() const {
  const internal::ModelImpl& m = *impl_;
  if (!m.diverged) return {};
  const PropertyCatalog& cat = catalog();
  std::ostringstream out;
  out << "the model diverged (non-finite state) in the step that ended at t = " << m.time_s << " s";

  // The non-finite properties, in catalog order.
  std::vector<PropertyIndex> bad;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) bad.push_back(static_cast<PropertyIndex>(i));
  }
  auto is_bad = [&](const std::string& name) {
    const PropertyIndex i = cat.find(name);
    return i != kNoProperty && static_cast<std::size_t>(i) < values_.size() &&
           !std::isfinite(values_[static_cast<std::size_t>(i)]);
  };

  // Follow the producers of the non-finite properties up to one whose inputs are all finite.
  const ProducerIndex producers(definition());
  std::string origin;
  for (const PropertyIndex start : bad) {
    std::string name = cat.name(start);
    const Producer* p = producers.find(name);
    if (!p) continue;
    for (int hops = 0; p && hops < 64; ++hops) {
      const auto upstream = std::find_if(p->inputs.begin(), p->inputs.end(), is_bad);
      if (upstream == p->inputs.end()) break;
      const Producer* q = producers.find(*upstream);
      if (!q) {  // a non-finite input nobody in the files writes: the model's own, or an engine's
        name = *upstream;
        p = nullptr;
        break;
      }
      name = q->property;
      p = q;
    }
    std::ostringstream o;
    if (p) {
      o << "first non-finite quantity: " << name << ", written by " << p->what << " at " << p->file << ":" << p->line
        << " from finite inputs";
    } else {
      o << "first non-finite quantity: " << name << " (computed by the model itself";
      if (name.rfind("propulsion/", 0) == 0 && !producers.engine_files().empty()) {
        o << ": an engine, from " << producers.engine_files().front();
        for (std::size_t k = 1; k < producers.engine_files().size(); ++k) o << ", " << producers.engine_files()[k];
      }
      o << ")";
    }
    origin = o.str();
    break;
  }
  if (origin.empty() && !bad.empty()) {
    // No file element writes any of them: name the first that the model computes.
    std::string name = cat.name(bad.front());
    std::ostringstream o;
    o << "first non-finite quantity: " << name << " (computed by the model itself";
    if (name.rfind("propulsion/", 0) == 0 && !producers.engine_files().empty()) {
      o << ": an engine, from " << producers.engine_files().front();
    }
    o << ")";
    origin = o.str();
  }
  if (!origin.empty()) out << "; " << origin;
  out << "; loads: force " << vector_state(m.loads.force_n) << ", moment " << vector_state(m.loads.moment_nm)
      << "; state: position " << vector_state(m.x.r_eci_m) << ", velocity " << vector_state(m.x.v_eci_m_s)
      << ", attitude " << (m.x.q_eci_from_body.coeffs().allFinite() ? "finite" : "NOT FINITE") << ", body rates "
      << vector_state(m.x.omega_body_rad_s);
  if (!bad.empty()) {
    out << "; " << bad.size() << " non-finite properties:";
    for (std::size_t k = 0; k < bad.size() && k < 8; ++k) out << (k ? ", " : " ") << cat.name(bad[k]);
    if (bad.size() > 8) out << " ...";
  }
  return out.str();
}

}  // namespace fdm
