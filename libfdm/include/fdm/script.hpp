/// @file
/// JSBSim run scripts: load a `<runscript>` file and drive a Model with its events.
///
/// A Script is the parsed, validated file (immutable, cheap to copy: copies share the parse).
/// A ScriptRunner binds a Script to one Model: it declares the script's properties on that
/// instance, compiles the conditions and set values against the instance's property layout, and
/// then, called once before every Model::step() as JSBSim's executive does, fires the events whose
/// conditions hold.
///
/// Supported script elements (JSBSim's format):
///
/// | element / attribute                         | meaning                                           |
/// |---------------------------------------------|---------------------------------------------------|
/// | `<runscript name=>`                         | root element                                      |
/// | `<description>`                             | free text (root, event, notify)                   |
/// | `<use aircraft= initialize=>`               | aircraft name; init file `aircraft/<a>/<i>.xml`   |
/// | `<run start= end= dt=>`                     | times in s; dt overrides the model's step length  |
/// | `<property value= persistent=>name</property>` | declares a script property (Model::add_property); persistent="true" keeps its value through a simulation/reset |
/// | `<event name= persistent= continuous=>`     | persistent: re-arms when the condition turns false; continuous: applies its sets every pass while the condition holds (each true only for "true", as in JSBSim) |
/// | `<condition logic="AND|OR">`                | lines `prop op value-or-prop`; op is one of `== != > >= < <= eq ne gt ge lt le`; nested `<condition>` |
/// | `<delay>`                                   | s between the trigger and the actions             |
/// | `<set name= value= type= action= tc=>`      | type value (default), delta, bool; action step (default), ramp (linear over tc s), exp (time constant tc s); matched as JSBSim does, in any case, with or without FG_; tc defaults to 1 s; value may come from a child `<function>` |
/// | `<notify>` with `<property caption=>`       | reports time, event name, the notify's own `<description>` and the values |
///
/// `<output>` elements are JSBSim output directives (fdm::OutputSet::from_script(), fdm/output.hpp);
/// `<input>` is ignored with a warning; any other unknown element is warned about, naming its
/// file and line. A malformed script
/// throws fdm::XmlError naming file and line.
///
/// Setting `simulation/do_simple_trim` from an event goes through Model::set_property, which trims
/// as JSBSim does. Writing `simulation/reset` puts the model back at its initial conditions
/// (Model::set_property) and the runner re-arms every event and resets the script's non-persistent
/// properties, at the write (reset_count() counts them). `simulation/terminate` written non-zero
/// ends the run after the next step.
///
/// Example:
/// @code
///   fdm::Script script = fdm::Script::load_file("data/scripts/tactical_uav_cruise.xml");
///   fdm::Model model = script.make_model("data");  // aircraft, init file and dt from the script
///   fdm::ScriptRunner runner(script, model);
///   runner.set_notify_stream(&std::cout);
///   while (runner.run_events()) model.step();
/// @endcode
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fdm/model.hpp"

namespace fdm {

/// How a `<set>` reaches its new value.
enum class ScriptAction {
  Step,         ///< FG_STEP: at once
  Ramp,         ///< FG_RAMP: linearly over tc seconds
  Exponential,  ///< FG_EXP: first-order approach with time constant tc seconds
};
/// @return the JSBSim name of an action, e.g. "FG_RAMP".
const char* to_string(ScriptAction a);

/// How a `<set>`'s value combines with the property's value when the event fires.
enum class ScriptValueType {
  Value,  ///< FG_VALUE: the new value
  Delta,  ///< FG_DELTA: added to the value the property had when the event fired
  Bool,   ///< FG_BOOL: the new value, written as FG_VALUE writes it (as JSBSim does)
};
/// @return the JSBSim name of a value type, e.g. "FG_DELTA".
const char* to_string(ScriptValueType t);

/// One `<notify>` report, handed to a ScriptRunner's notify handler.
struct ScriptNotification {
  /// One reported property.
  struct Value {
    std::string property;  ///< canonical property name
    std::string caption;   ///< the caption= attribute, or the property name
    double value{0.0};     ///< value in the property's (JSBSim) unit
  };
  double time_s{0.0};           ///< simulation time of the report (s)
  int event_index{0};           ///< 0-based position of the event in the script
  std::string event_name;       ///< the event's name= attribute
  std::string description;      ///< the event's (or the notify's) description, may be empty
  std::vector<Value> values;    ///< the notify's properties, in file order
};

/// A parsed JSBSim run script. Immutable; copies share the parsed data.
class Script {
 public:
  /// Parses and validates a script file. Conditions and functions are compiled once against a
  /// scratch property layout so that their errors show here, with file and line.
  /// @throws fdm::XmlError naming file and line (missing file, malformed XML, missing `<use>`
  ///         or `<run>`, bad attribute values, bad conditions).
  static Script load_file(const std::filesystem::path& file);
  /// Parses script text as if it were the file `file_name`.
  /// @throws fdm::XmlError as load_file().
  static Script load_string(std::string_view text, const std::string& file_name);

  Script(const Script&) = default;
  Script& operator=(const Script&) = default;
  Script(Script&&) noexcept = default;
  Script& operator=(Script&&) noexcept = default;
  ~Script();

  /// @return the file the script came from (the name given to load_string()).
  const std::string& file() const;
  /// @return the name= attribute of `<runscript>`, may be empty.
  const std::string& name() const;
  /// @return the script's `<description>`, may be empty.
  const std::string& description() const;
  /// @return the aircraft named by `<use aircraft=>`.
  const std::string& aircraft_name() const;
  /// @return the init file named by `<use initialize=>` (without ".xml"), may be empty.
  const std::string& initialize_name() const;
  /// @return `<run start=>` (s), 0 when absent.
  double start_time_s() const;
  /// @return `<run end=>` (s).
  double end_time_s() const;
  /// @return `<run dt=>` (s), or ModelOptions{}.dt_s when absent.
  double dt_s() const;
  /// @return true if `<run>` had a dt= attribute.
  bool has_dt() const;
  /// @return the number of `<event>` elements.
  std::size_t event_count() const;
  /// @return the name of event `i` (0 <= i < event_count()).
  const std::string& event_name(std::size_t i) const;

  /// @return the init file the script names for `definition`:
  ///         `definition.aircraft_dir() / (initialize_name() + ".xml")`, empty when none is named.
  std::filesystem::path initial_conditions_file(const AircraftDefinition& definition) const;

  /// Loads the script's aircraft from `root_dir`, makes a Model whose dt_s is the script's
  /// `<run dt>` (when given; else `options.dt_s`) and applies the script's init file.
  /// @param root_dir JSBSim-style root (aircraft/, engine/, systems/).
  /// @param options instance options; dt_s is replaced by the script's dt when it has one.
  /// @param load how the aircraft is loaded (its Earth when it names none, for example).
  /// @return the ready model at time 0.
  /// @throws fdm::XmlError from loading the aircraft or init file, fdm::Error otherwise.
  Model make_model(const std::filesystem::path& root_dir, ModelOptions options = {},
                   const LoadOptions& load = {}) const;

  struct Impl;
  /// Internal; not part of the stable API.
  const Impl& impl() const { return *impl_; }

 private:
  friend class ScriptRunner;
  explicit Script(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

/// Drives one Model with a Script's events. Holds a non-owning pointer to the model, which must
/// outlive the runner and stay where it is (not be moved from); the script's data is shared, so
/// the Script object may go.
/// Thread-compatible, like Model.
class ScriptRunner {
 public:
  /// Called for each notify. Runs on the thread that calls run_events().
  using NotifyHandler = std::function<void(const ScriptNotification&)>;

  /// Binds `script` to `model`: `<property>` declarations are added to the instance (or, when
  /// the model already has the property and value= is given, set to it), and every condition, set
  /// and notify is resolved to property indices. A property the script reads or sets that is
  /// neither published by the aircraft nor declared by the script is created on the instance
  /// with a warning naming the script's file and line. The model then integrates with JSBSim's
  /// integrators, as JSBSim flies every script: those the script's `simulation/integrator/*`
  /// declarations name, else JSBSim 2020.3's defaults (rectangular Euler for the body rates and
  /// the attitude, Adams-Bashforth 2 for the velocity, 3 for the position), whatever
  /// ModelOptions::integrators the model was made with.
  /// @throws fdm::XmlError naming file and line if something does not compile against the model.
  ScriptRunner(const Script& script, Model& model);
  ~ScriptRunner();
  ScriptRunner(const ScriptRunner&) = delete;
  ScriptRunner& operator=(const ScriptRunner&) = delete;
  ScriptRunner(ScriptRunner&&) noexcept;
  ScriptRunner& operator=(ScriptRunner&&) noexcept;

  /// Sets the function each notify is reported to (replaces any stream set before).
  void set_notify_handler(NotifyHandler handler);
  /// Prints notifies to `out` in JSBSim's layout (`name (Event N) executed at time: T` then one
  /// `    caption = value` line per property, numbers as printf's %f). `out` is not owned and must outlive the runner;
  /// nullptr stops printing. Replaces any handler set before.
  void set_notify_stream(std::ostream* out);

  /// Evaluates every event at the model's current time and applies what is due. Call it once
  /// before each Model::step(), as JSBSim does.
  /// @return false (doing nothing) once the model's time is past the script's end time.
  /// @throws fdm::Error (fdm::TrimError for a failed trim) naming the event and property, if a
  ///         property write the model carries out as an action fails.
  bool run_events();

  /// Runs the whole script: `while (run_events()) model.step();`, calling `after_step` (if set)
  /// after every step.
  /// @return the number of steps taken.
  /// @throws as run_events().
  std::int64_t run_to_end(const std::function<void()>& after_step = {});

  /// @return true once run_events() has returned false.
  bool finished() const;
  /// @return how many times an event has written simulation/reset (the model went back to its
  ///         initial conditions at time 0, the events were re-armed); a caller writing output by
  ///         time restarts its schedule when this changes.
  int reset_count() const;
  /// @return how many times event `i` has fired (its actions started), 0 <= i < event count.
  int fire_count(std::size_t i) const;
  /// @return the script's end time (s); avsim-fdm may override it with set_end_time_s().
  double end_time_s() const;
  /// Overrides the script's end time (s).
  void set_end_time_s(double end_time_s);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdm
