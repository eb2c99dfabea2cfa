// JSBSim run scripts: parsing (Script) and execution against one Model (ScriptRunner).
//
// Event semantics follow JSBSim's documented behaviour: each pass (once before every step) an
// event's condition is evaluated; on its first true pass the event is triggered, the values the
// properties have then are remembered and the targets computed (FG_DELTA adds to the remembered
// value; a <function> is evaluated at that moment). The actions start `delay` seconds later:
// FG_STEP writes the target once, FG_RAMP moves linearly from the remembered value over tc
// seconds, FG_EXP approaches it with time constant tc (and keeps writing, as JSBSim does). A
// notify is emitted once when the actions start. A persistent or continuous event re-arms when its
// condition turns false; a continuous event re-evaluates its functions and rewrites its targets
// on every pass while the condition holds.
#include "fdm/script.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "fdm/error.hpp"
#include "math/condition.hpp"
#include "math/function.hpp"
#include "output/output_impl.hpp"
#include "xml/element.hpp"

namespace fdm {

const char* to_string(ScriptAction a) {
  switch (a) {
    case ScriptAction::Step: return "FG_STEP";
    case ScriptAction::Ramp: return "FG_RAMP";
    case ScriptAction::Exponential: return "FG_EXP";
  }
  return "?";
}

const char* to_string(ScriptValueType t) {
  switch (t) {
    case ScriptValueType::Value: return "FG_VALUE";
    case ScriptValueType::Delta: return "FG_DELTA";
    case ScriptValueType::Bool: return "FG_BOOL";
  }
  return "?";
}

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// An <event>'s persistent= or continuous=: JSBSim takes the event as persistent (continuous) only
// when the attribute reads exactly "true"; any other value is false there. "false" is quiet; other
// values (TRUE, 1, yes ...) are read as JSBSim reads them, false, with a warning.
bool event_flag(const xml::Element& e, const char* name) {
  if (!e.has_attribute(name)) return false;
  const std::string v = e.attribute(name);
  if (v == "true") return true;
  if (v != "false") {
    e.warn("attribute " + std::string(name) + "=\"" + v + "\" of <" + e.name() +
           ">: JSBSim reads only \"true\" as true, so this event is not " + name);
  }
  return false;
}

bool bool_attribute(const xml::Element& e, const char* name, bool fallback) {
  if (!e.has_attribute(name)) return fallback;
  const std::string v = upper(e.attribute(name));
  if (v == "TRUE" || v == "1" || v == "YES") return true;
  if (v == "FALSE" || v == "0" || v == "NO") return false;
  e.fail("attribute '" + std::string(name) + "' of <" + e.name() + ">: expected true or false, found '" +
         e.attribute(name) + "'");
}

// A property name as the script writes it, checked and made canonical.
std::string checked_property_name(const std::string& text, const xml::Element& where) {
  if (text.empty()) where.fail("<" + where.name() + ">: expected a property name");
  if (!is_valid_property_name(text)) {
    where.fail("<" + where.name() + ">: '" + text + "' is not a valid property name");
  }
  return canonical_property_name(text);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Conditions: the one place that compiles an event's <condition>, with libfdm's shared condition
// compiler (the same one <switch> <test>s use).

namespace internal {
namespace {

using ScriptCondition = Condition;

ScriptCondition compile_script_condition(const xml::Element& element, PropertyCatalog& catalog) {
  return compile_condition(element, catalog);
}

}  // namespace
}  // namespace internal

// ---------------------------------------------------------------------------------------------
// Parsed script

namespace script_detail {

struct SetSpec {
  xml::Element element;
  std::string property;  // canonical
  double value = 0.0;
  xml::Element function;  // <function> child, or empty
  ScriptAction action = ScriptAction::Step;
  ScriptValueType type = ScriptValueType::Value;
  double tc_s = 0.0;
};

struct NotifyProperty {
  xml::Element element;
  std::string property;  // canonical
  std::string caption;
};

struct EventSpec {
  xml::Element element;
  std::string name;
  std::string description;
  bool persistent = false;
  bool continuous = false;
  double delay_s = 0.0;
  xml::Element condition;
  std::vector<SetSpec> sets;
  bool notify = false;
  std::string notify_description;
  std::vector<NotifyProperty> notify_properties;
};

struct PropertyDecl {
  xml::Element element;
  std::string name;  // canonical
  double value = 0.0;
  bool has_value = false;  // value= given (only then is an existing property overwritten)
  bool persistent = false; // persistent="true": keeps its value through a simulation/reset
};

}  // namespace script_detail

struct Script::Impl {
  xml::Document document;
  std::string file;
  std::string name;
  std::string description;
  std::string aircraft;
  std::string initialize;
  xml::Element use_element;
  double start_s = 0.0;
  double end_s = 0.0;
  double dt_s = ModelOptions{}.dt_s;
  bool has_dt = false;
  std::vector<script_detail::PropertyDecl> properties;
  std::vector<script_detail::EventSpec> events;
  std::vector<OutputDirective> outputs;  // <output> elements (written by an fdm::OutputRun)
};

namespace {

using namespace script_detail;

SetSpec parse_set(const xml::Element& e) {
  e.warn_unknown_children({"function", "description"});
  SetSpec s;
  s.element = e;
  s.property = checked_property_name(e.required_attribute("name"), e);
  s.function = e.first_child("function");
  if (!s.function) {
    if (!e.has_attribute("value")) e.fail("<set name=\"" + s.property + "\"> needs a value= attribute or a <function>");
    s.value = e.number_attribute("value", 0.0);
  } else if (e.has_attribute("value")) {
    e.warn("<set name=\"" + s.property + "\"> has both value= and a <function>: the function is used");
  }
  // type= and action= are matched as JSBSim's FGScript matches them: case-insensitively, on the
  // word they contain ("FG_DELTA", "delta", "Delta" are all the delta type; "ramp", "FG_RAMP" the
  // ramp), the type tested for delta, bool, value and the action for ramp, step, exp in that order.
  // Anything else is JSBSim's default (value, step), with a warning here.
  const std::string type = lower(e.attribute("type"));
  if (type.find("delta") != std::string::npos) s.type = ScriptValueType::Delta;
  else if (type.find("bool") != std::string::npos) s.type = ScriptValueType::Bool;
  else s.type = ScriptValueType::Value;
  if (!type.empty() && type.find("delta") == std::string::npos && type.find("bool") == std::string::npos &&
      type.find("value") == std::string::npos) {
    e.warn("<set> type '" + e.attribute("type") + "' is none of FG_VALUE, FG_DELTA, FG_BOOL: FG_VALUE, as JSBSim takes it");
  }
  const std::string action = lower(e.attribute("action"));
  if (action.find("ramp") != std::string::npos) s.action = ScriptAction::Ramp;
  else if (action.find("step") != std::string::npos) s.action = ScriptAction::Step;
  else if (action.find("exp") != std::string::npos) s.action = ScriptAction::Exponential;
  else s.action = ScriptAction::Step;
  if (!action.empty() && action.find("ramp") == std::string::npos && action.find("step") == std::string::npos &&
      action.find("exp") == std::string::npos) {
    e.warn("<set> action '" + e.attribute("action") + "' is none of FG_STEP, FG_RAMP, FG_EXP: FG_STEP, as JSBSim takes it");
  }
  // tc= defaults to 1 s, as in JSBSim (a ramp or exponential without it takes 1 s).
  s.tc_s = e.number_attribute("tc", 1.0);
  if (s.action != ScriptAction::Step && (!(s.tc_s > 0.0) || !std::isfinite(s.tc_s))) {
    e.fail("<set> tc must be a positive time (s), found '" + e.attribute("tc") + "'");
  }
  // FG_BOOL writes the value as FG_VALUE does, as in JSBSim (FGScript treats both alike).
  return s;
}

EventSpec parse_event(const xml::Element& e) {
  e.warn_unknown_children({"description", "condition", "set", "delay", "notify"});
  EventSpec ev;
  ev.element = e;
  ev.name = e.attribute("name");
  ev.persistent = event_flag(e, "persistent");
  ev.continuous = event_flag(e, "continuous");
  if (xml::Element d = e.first_child("description")) ev.description = d.text();
  const auto conditions = e.children("condition");
  if (conditions.empty()) e.fail("<event name=\"" + ev.name + "\"> needs a <condition>");
  if (conditions.size() > 1) conditions[1].fail("<event name=\"" + ev.name + "\"> has more than one <condition> (nest them inside one)");
  ev.condition = conditions.front();
  const auto delays = e.children("delay");
  if (delays.size() > 1) delays[1].fail("<event> has more than one <delay>");
  if (!delays.empty()) {
    ev.delay_s = delays.front().number("SEC");
    if (ev.delay_s < 0.0 || !std::isfinite(ev.delay_s)) delays.front().fail("<delay> must be zero or a positive time (s)");
  }
  for (const xml::Element& s : e.children("set")) ev.sets.push_back(parse_set(s));
  const auto notifies = e.children("notify");
  if (notifies.size() > 1) notifies[1].fail("<event> has more than one <notify>");
  if (!notifies.empty()) {
    const xml::Element& n = notifies.front();
    n.warn_unknown_children({"property", "description"});
    if (n.has_attribute("format") && upper(n.attribute("format")) != "TEXT") {
      n.warn("<notify format=\"" + n.attribute("format") + "\"> is not supported: notifying as text");
    }
    ev.notify = true;
    if (xml::Element d = n.first_child("description")) ev.notify_description = d.text();
    for (const xml::Element& p : n.children("property")) {
      NotifyProperty np;
      np.element = p;
      np.property = checked_property_name(p.text(), p);
      np.caption = p.attribute("caption", np.property);
      ev.notify_properties.push_back(std::move(np));
    }
  }
  return ev;
}

PropertyDecl parse_property_decl(const xml::Element& e) {
  e.warn_unknown_children({});
  PropertyDecl d;
  d.element = e;
  d.name = checked_property_name(e.text(), e);
  d.value = e.number_attribute("value", 0.0);
  d.has_value = e.has_attribute("value");
  d.persistent = bool_attribute(e, "persistent", false);
  return d;
}

std::shared_ptr<Script::Impl> parse_document(xml::Document document) {
  auto impl = std::make_shared<Script::Impl>();
  impl->document = document;
  impl->file = document.file();
  const xml::Element root = document.root();
  if (root.name() != "runscript") root.fail("expected a <runscript> script, found <" + root.name() + ">");
  impl->name = root.attribute("name");
  for (xml::Element c = root.first_child(); c; c = c.next_sibling()) {
    const std::string n = c.name();
    if (n == "description" || n == "use" || n == "run" || n == "property") continue;
    if (n == "output") {
      impl->outputs.push_back(internal::parse_output_directive(c, std::filesystem::path(impl->file).parent_path(), {}));
    } else if (n == "input") {
      c.warn("<input> in a script is not supported and is ignored");
    } else {
      c.warn("unknown element <" + n + "> in <runscript> ignored");
    }
  }
  if (xml::Element d = root.first_child("description")) impl->description = d.text();

  const auto uses = root.children("use");
  if (uses.empty()) root.fail("<runscript> needs a <use aircraft=\"...\"> element");
  if (uses.size() > 1) uses[1].fail("<runscript> has more than one <use>");
  impl->use_element = uses.front();
  impl->aircraft = uses.front().required_attribute("aircraft");
  if (impl->aircraft.empty()) uses.front().fail("<use> aircraft= is empty");
  impl->initialize = uses.front().attribute("initialize");

  const auto runs = root.children("run");
  if (runs.empty()) root.fail("<runscript> needs a <run start=\"0\" end=\"...\" dt=\"...\"> element");
  if (runs.size() > 1) runs[1].fail("<runscript> has more than one <run>");
  const xml::Element run = runs.front();
  run.warn_unknown_children({"property", "event", "description"});
  impl->start_s = run.number_attribute("start", 0.0);
  if (!run.has_attribute("end")) run.fail("<run> needs an end= attribute (s)");
  impl->end_s = run.number_attribute("end", 0.0);
  if (!(impl->end_s > 0.0) || !std::isfinite(impl->end_s)) run.fail("<run> end= must be a positive time (s), found '" + run.attribute("end") + "'");
  if (impl->start_s != 0.0) {
    run.warn("<run start=\"" + run.attribute("start") + "\">: the model always starts at time 0; start is ignored");
  }
  if (run.has_attribute("dt")) {
    impl->has_dt = true;
    impl->dt_s = run.number_attribute("dt", 0.0);
    if (!(impl->dt_s > 0.0) || !std::isfinite(impl->dt_s)) run.fail("<run> dt= must be a positive time (s), found '" + run.attribute("dt") + "'");
  }
  for (const xml::Element& p : root.children("property")) impl->properties.push_back(parse_property_decl(p));
  for (const xml::Element& p : run.children("property")) impl->properties.push_back(parse_property_decl(p));
  for (const xml::Element& e : run.children("event")) impl->events.push_back(parse_event(e));

  // Compile once against a scratch layout so that condition and function errors show at load.
  PropertyCatalog scratch;
  for (const auto& d : impl->properties) scratch.intern(d.name, d.value);
  for (const auto& ev : impl->events) {
    (void)internal::compile_script_condition(ev.condition, scratch);
    for (const auto& s : ev.sets) {
      if (s.function) (void)internal::compile_function(s.function, scratch);
    }
  }
  return impl;
}

}  // namespace

Script::Script(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
Script::~Script() = default;

Script Script::load_file(const std::filesystem::path& file) {
  return Script(parse_document(xml::load_file(file)));
}

Script Script::load_string(std::string_view text, const std::string& file_name) {
  return Script(parse_document(xml::load_string(text, file_name)));
}

const std::string& Script::file() const { return impl_->file; }
const std::string& Script::name() const { return impl_->name; }
const std::string& Script::description() const { return impl_->description; }
const std::string& Script::aircraft_name() const { return impl_->aircraft; }
const std::string& Script::initialize_name() const { return impl_->initialize; }
double Script::start_time_s() const { return impl_->start_s; }
double Script::end_time_s() const { return impl_->end_s; }
double Script::dt_s() const { return impl_->dt_s; }
bool Script::has_dt() const { return impl_->has_dt; }
std::size_t Script::event_count() const { return impl_->events.size(); }

const std::string& Script::event_name(std::size_t i) const {
  if (i >= impl_->events.size()) throw Error("Script::event_name: index " + std::to_string(i) + " out of range");
  return impl_->events[i].name;
}

std::filesystem::path Script::initial_conditions_file(const AircraftDefinition& definition) const {
  if (impl_->initialize.empty()) return {};
  std::string file = impl_->initialize;
  if (std::filesystem::path(file).extension() != ".xml") file += ".xml";
  return definition.aircraft_dir() / file;
}

Model Script::make_model(const std::filesystem::path& root_dir, ModelOptions options,
                         const LoadOptions& load) const {
  auto definition = AircraftDefinition::load(root_dir, impl_->aircraft, load);
  if (impl_->has_dt) options.dt_s = impl_->dt_s;
  Model model(definition, options);
  if (!impl_->initialize.empty()) {
    const std::filesystem::path ic = initial_conditions_file(*definition);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(ic, ec)) {
      impl_->use_element.fail("init file '" + impl_->initialize + "' not found: expected " + ic.string());
    }
    model.set_initial_conditions(load_initial_conditions(ic));
  }
  return model;
}

// ---------------------------------------------------------------------------------------------
// Runner

namespace {

struct BoundSet {
  const SetSpec* spec = nullptr;
  PropertyIndex target = kNoProperty;
  bool has_function = false;
  internal::Function function;
  double value = 0.0;      // what the set asks for (its value= or the function's result)
  double original = 0.0;   // the property's value when the event fired
  double target_value = 0.0;
  double span = 0.0;
  bool transiting = false;
};

struct BoundEvent {
  const EventSpec* spec = nullptr;
  internal::ScriptCondition condition;
  std::vector<BoundSet> sets;
  std::vector<PropertyIndex> notify_indices;
  bool triggered = false;
  bool notified = false;
  // Fired, neither persistent nor continuous, every action written and notified: such an event
  // can never act again (only a persistent or continuous event re-arms), so run_events() skips it
  // without evaluating its condition (which has no side effects).
  bool spent = false;
  double start_time_s = 0.0;
  int fire_count = 0;
};

}  // namespace

struct ScriptRunner::Impl {
  std::shared_ptr<const Script::Impl> script;
  Model* model = nullptr;
  std::vector<BoundEvent> events;
  std::size_t live_events = 0;  // events not yet spent: once none is left a step looks at none
  double end_s = 0.0;
  bool finished = false;
  NotifyHandler handler;
  PropertyIndex reset_index = kNoProperty;      // simulation/reset
  PropertyIndex terminate_index = kNoProperty;  // simulation/terminate
  int reset_count = 0;

  // JSBSim's FGFDMExec::ResetToInitialConditions as a script sees it (checked with the 2020.3
  // binary): the model is back at its initial conditions at time 0 (Model::set_property did
  // that), every event is re-armed and the script's own properties, except those declared
  // persistent="true", are back at their declared values. Called at the write, so that the
  // event's later sets and its notify see the state after the reset, as in JSBSim.
  void reset_script_state() {
    for (BoundEvent& e : events) {
      e.triggered = false;
      e.notified = false;
      e.spent = false;
    }
    live_events = events.size();
    for (const auto& d : script->properties) {
      if (d.persistent) continue;
      const PropertyIndex i = model->find_property(d.name);
      if (i != kNoProperty && i >= static_cast<PropertyIndex>(model->definition().catalog().size())) {
        model->set_property(i, d.value);
      }
    }
    ++reset_count;
  }

  void compute_target(BoundSet& s, const double* values) {
    if (s.has_function) s.value = s.function.evaluate(values, nullptr);
    s.target_value = s.spec->type == ScriptValueType::Delta ? s.original + s.value : s.value;
    s.span = s.target_value - s.original;
  }

  void write(const BoundEvent& ev, const BoundSet& s, double value) {
    try {
      model->set_property(s.target, value);
      if (s.target == reset_index) reset_script_state();
    } catch (const TrimError& e) {
      throw TrimError(s.spec->element.file() + ":" + std::to_string(s.spec->element.line()) + ": event \"" +
                      ev.spec->name + "\": setting " + s.spec->property + ": " + e.what());
    } catch (const Error& e) {
      throw Error(s.spec->element.file() + ":" + std::to_string(s.spec->element.line()) + ": event \"" +
                  ev.spec->name + "\": setting " + s.spec->property + ": " + e.what());
    }
  }

  // Evaluates every event that is not spent at time t (eps: the clock's rounding allowance).
  [[gnu::noinline]] void run_event_list(double t, double eps);

  void notify(std::size_t index, BoundEvent& ev, double time_s) {
    ev.notified = true;
    if (!handler) return;
    ScriptNotification n;
    n.time_s = time_s;
    n.event_index = static_cast<int>(index);
    n.event_name = ev.spec->name;
    // JSBSim echoes the notify's own <description> only (checked with the 2020.3 binary: an
    // event's <description> is not printed).
    n.description = ev.spec->notify_description;
    const auto& values = model->property_values();
    for (std::size_t i = 0; i < ev.notify_indices.size(); ++i) {
      const auto& p = ev.spec->notify_properties[i];
      n.values.push_back({p.property, p.caption, values[static_cast<std::size_t>(ev.notify_indices[i])]});
    }
    handler(n);
  }
};

ScriptRunner::ScriptRunner(const Script& script, Model& model) : impl_(std::make_unique<Impl>()) {
  const Script::Impl& s = script.impl();
  impl_->script = script.impl_;  // shared: the runner does not depend on the Script object
  impl_->model = &model;
  impl_->end_s = s.end_s;
  const Script::Impl& spec = *impl_->script;

  // Declared properties first, so the compiled parts find them.
  for (const auto& d : spec.properties) {
    const PropertyIndex existing = model.find_property(d.name);
    if (existing == kNoProperty) {
      model.add_property(d.name, d.value);
    } else if (d.has_value) {
      model.set_property(existing, d.value);
    }
  }

  // JSBSim flies every script with its own integrators: the four simulation/integrator/*
  // properties (2020.3's defaults, 1 3 1 4, unless the script's declarations named others)
  // are applied to the model (Model::set_property switches every state group on the write).
  if (const PropertyIndex ii = model.find_property("simulation/integrator/rate/rotational"); ii != kNoProperty) {
    model.set_property(ii, model.property(ii));
  }

  // Compile against a copy of the instance's layout, then add whatever the script introduced.
  PropertyCatalog catalog = model.catalog();
  const std::size_t known = catalog.size();
  auto resolve = [&](const std::string& name, const xml::Element& where) {
    const std::size_t before = catalog.size();
    const PropertyIndex i = catalog.intern(name);
    if (catalog.size() > before) {
      where.warn("property '" + name + "' is neither published by aircraft '" + model.definition().name() +
                 "' nor declared by the script: created on this instance");
    }
    return i;
  };
  for (const auto& ev : spec.events) {
    BoundEvent b;
    b.spec = &ev;
    const std::size_t before = catalog.size();
    b.condition = internal::compile_script_condition(ev.condition, catalog);
    for (std::size_t i = before; i < catalog.size(); ++i) {
      ev.condition.warn("condition reads property '" + catalog.name(static_cast<PropertyIndex>(i)) +
                        "', which is neither published by aircraft '" + model.definition().name() +
                        "' nor declared by the script: created on this instance (value 0)");
    }
    for (const auto& set : ev.sets) {
      BoundSet bs;
      bs.spec = &set;
      bs.target = resolve(set.property, set.element);
      bs.value = set.value;
      if (set.function) {
        const std::size_t fb = catalog.size();
        bs.function = internal::compile_function(set.function, catalog);
        bs.has_function = true;
        for (std::size_t i = fb; i < catalog.size(); ++i) {
          set.function.warn("function reads property '" + catalog.name(static_cast<PropertyIndex>(i)) +
                            "', which is neither published by the aircraft nor declared by the script: "
                            "created on this instance (value 0)");
        }
      }
      b.sets.push_back(std::move(bs));
    }
    // A notify reads its properties through Model::property_values() (outputs computed on
    // demand are brought up to date there), so an existing one is looked up without marking it
    // as read every step.
    for (const auto& np : ev.notify_properties) {
      const PropertyIndex known_index = catalog.find(np.property);
      b.notify_indices.push_back(known_index != kNoProperty ? known_index : resolve(np.property, np.element));
    }
    impl_->events.push_back(std::move(b));
  }
  impl_->live_events = impl_->events.size();
  impl_->reset_index = model.find_property("simulation/reset");
  impl_->terminate_index = model.find_property("simulation/terminate");
  // The outputs the script reads are computed in every step, so that the raw values the
  // events read (Model::property_data()) are current.
  for (PropertyIndex i = 0; i < index(CoreProperty::Count); ++i) {
    if (catalog.referenced(static_cast<CoreProperty>(i))) model.publish_every_step(i);
  }
  for (std::size_t i = known; i < catalog.size(); ++i) {
    const PropertyIndex pi = static_cast<PropertyIndex>(i);
    const PropertyIndex got = model.add_property(catalog.name(pi), catalog.default_value(pi));
    if (got != pi) {
      throw Error("ScriptRunner: property '" + catalog.name(pi) + "' was given index " + std::to_string(got) +
                  " by the model, expected " + std::to_string(pi) + " (script " + spec.file + ")");
    }
  }
}

ScriptRunner::~ScriptRunner() = default;
ScriptRunner::ScriptRunner(ScriptRunner&&) noexcept = default;
ScriptRunner& ScriptRunner::operator=(ScriptRunner&&) noexcept = default;

void ScriptRunner::set_notify_handler(NotifyHandler handler) { impl_->handler = std::move(handler); }

void ScriptRunner::set_notify_stream(std::ostream* out) {
  if (!out) {
    impl_->handler = nullptr;
    return;
  }
  impl_->handler = [out](const ScriptNotification& n) {
    // JSBSim's layout: "<name> (Event <i>) executed at time: <t>", then "    <caption> = <value>".
    char number[64];
    std::snprintf(number, sizeof number, "%f", n.time_s);
    std::string text = "\n" + n.event_name + " (Event " + std::to_string(n.event_index) + ") executed at time: " + number + "\n";
    if (!n.description.empty()) text += "    " + n.description + "\n";
    for (const auto& v : n.values) {
      std::snprintf(number, sizeof number, "%f", v.value);
      text += "    " + v.caption + " = " + number + "\n";
    }
    *out << text;
    out->flush();
  };
}

bool ScriptRunner::run_events() {
  Impl& r = *impl_;
  if (r.finished) return false;
  const double t = r.model->time_s();
  // The model's clock accumulates dt; allow for rounding so that a script ending at a multiple
  // of dt runs its last step.
  const double eps = 1e-9 * std::max(1.0, std::abs(r.end_s));
  // simulation/terminate written non-zero (by an event or from outside) ends the run after the
  // step that follows the pass that wrote it, as JSBSim's executive stops after that frame.
  if (t > r.end_s + eps || r.model->diverged() ||
      (r.terminate_index != kNoProperty && r.model->property_data()[static_cast<std::size_t>(r.terminate_index)] != 0.0)) {
    r.finished = true;
    return false;
  }
  if (r.live_events != 0) r.run_event_list(t, eps);
  return true;
}

void ScriptRunner::Impl::run_event_list(double t, double eps) {
  Impl& r = *this;
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    BoundEvent& ev = r.events[i];
    if (ev.spent) continue;
    const double* values = r.model->property_data();
    if (ev.condition.evaluate(values)) {
      if (!ev.triggered) {
        for (BoundSet& s : ev.sets) {
          s.original = values[static_cast<std::size_t>(s.target)];
          r.compute_target(s, values);
          s.transiting = true;
        }
        ev.start_time_s = t + ev.spec->delay_s;
        ev.triggered = true;
        ev.notified = false;
        ++ev.fire_count;
      } else if (ev.spec->continuous) {
        for (BoundSet& s : ev.sets) {
          if (s.has_function) r.compute_target(s, values);
        }
      }
    } else if (ev.triggered && (ev.spec->persistent || ev.spec->continuous)) {
      ev.triggered = false;
      ev.notified = false;
    }
    if (!ev.triggered || t < ev.start_time_s - eps) continue;
    const double elapsed = std::max(0.0, t - ev.start_time_s);
    for (BoundSet& s : ev.sets) {
      if (!s.transiting) continue;
      double v = s.target_value;
      switch (s.spec->action) {
        case ScriptAction::Step:
          if (!ev.spec->continuous) s.transiting = false;
          break;
        case ScriptAction::Ramp:
          if (elapsed < s.spec->tc_s) {
            v = s.original + s.span * (elapsed / s.spec->tc_s);
          } else if (!ev.spec->continuous) {
            s.transiting = false;
          }
          break;
        case ScriptAction::Exponential:
          v = s.original + s.span * (1.0 - std::exp(-elapsed / s.spec->tc_s));
          break;
      }
      r.write(ev, s, v);
    }
    if (ev.spec->notify && !ev.notified) r.notify(i, ev, t);
    if (ev.triggered && !ev.spec->persistent && !ev.spec->continuous &&
        std::none_of(ev.sets.begin(), ev.sets.end(), [](const BoundSet& s) { return s.transiting; })) {
      ev.spent = true;
      --r.live_events;
    }
  }
}

std::int64_t ScriptRunner::run_to_end(const std::function<void()>& after_step) {
  std::int64_t steps = 0;
  while (run_events()) {
    impl_->model->step();
    ++steps;
    if (after_step) after_step();
  }
  return steps;
}

bool ScriptRunner::finished() const { return impl_->finished; }

int ScriptRunner::reset_count() const { return impl_->reset_count; }

int ScriptRunner::fire_count(std::size_t i) const {
  if (i >= impl_->events.size()) throw Error("ScriptRunner::fire_count: event " + std::to_string(i) + " out of range");
  return impl_->events[i].fire_count;
}

double ScriptRunner::end_time_s() const { return impl_->end_s; }

void ScriptRunner::set_end_time_s(double end_time_s) {
  if (!(end_time_s > 0.0) || !std::isfinite(end_time_s)) {
    throw Error("ScriptRunner::set_end_time_s: end time must be positive, got " + std::to_string(end_time_s));
  }
  impl_->end_s = end_time_s;
}

// The parsed <output> elements, for fdm::OutputSet::from_script().
const std::vector<OutputDirective>& internal::script_output_directives(const Script& script) {
  return script.impl().outputs;
}

}  // namespace fdm
