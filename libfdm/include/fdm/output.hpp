/// @file
/// JSBSim's output directives: `<output>` elements in aircraft files and run scripts, and the
/// separate directive files JSBSim's `--logdirectivefile` loads (root element `<output>`).
///
/// An OutputSet is the parsed, validated list of directives (plain data, cheap to copy). An
/// OutputRun binds a set to one Model: it resolves the property lists against the instance,
/// opens the files and sockets, and then, called once after every Model::step(), writes a
/// record every `rate` frames as JSBSim does (a frame count of `int(0.5 + 1 / (dt * rate))`,
/// the first record at the initial state before the first step).
///
/// Directive (JSBSim 2020.3's format):
///
/// | element / attribute          | meaning                                                      |
/// |------------------------------|--------------------------------------------------------------|
/// | `<output type=>`             | `CSV`, `TABULAR` (tab-separated), `SOCKET`, `FLIGHTGEAR`, `NONE` (case-insensitive); `TERMINAL` is accepted and writes nothing, as in JSBSim |
/// | `name=`                      | file name (CSV, TABULAR; relative to the root folder, `COUT` for standard output) or host name (SOCKET, FLIGHTGEAR) |
/// | `rate=`                      | records per simulated second (Hz), default 1; clamped to [0, 1000]; 0 disables the output |
/// | `port=`, `protocol=`         | SOCKET / FLIGHTGEAR: port (default 1138), `TCP` (default) or `UDP` |
/// | `precision=`                 | SOCKET: significant digits of the values (default 7)        |
/// | `file=`                      | the directive is in that file (relative to the aircraft / script folder, then the root) |
/// | `<property caption=>`        | one column, the property's value (the caption, else `/fdm/jsbsim/<name>`, heads it) |
/// | `<simulation>` ... `<propulsion>` | groups written when their text is `ON`: `simulation` (no columns), `aerosurfaces`, `rates`, `velocities`, `forces`, `moments`, `atmosphere`, `massprops`, `position`, `coefficients` (or `aerodynamics`), `fcs`, `ground_reactions`, `propulsion` |
///
/// The CSV/TABULAR writers give JSBSim's header and columns in JSBSim's order and number format
/// (a group's columns, then the property columns); SOCKET sends JSBSim's `<LABELS>` line and
/// then one comma-separated line per record; FLIGHTGEAR sends FlightGear's native-fdm packet
/// (FGNetFDM version 24, 408 bytes, network byte order) over UDP, so that FlightGear started
/// with `--native-fdm=socket,in,<rate>,,<port>,udp --fdm=external` shows the aircraft.
///
/// Errors: a malformed directive (unknown type, a rate or port that is not a number, an unknown
/// protocol, a missing file) throws fdm::XmlError naming file and line. A property the model does
/// not have is left out with a warning naming file and line (as JSBSim does); a file that cannot
/// be written or a socket that does not connect disables that output with a warning.
///
/// Cost: nothing per step without outputs; with outputs, a frame counter per step and the
/// columns' values on the frames that write (outputs the model defers, see
/// ModelOptions::outputs_on_demand, are computed only when a record needs them).
///
/// Example:
/// @code
///   fdm::Script script = fdm::Script::load_file("data/scripts/tactical_uav_cruise.xml");
///   fdm::Model model = script.make_model("data");
///   fdm::ScriptRunner runner(script, model);
///   fdm::OutputSet outputs = fdm::OutputSet::from_aircraft(model.definition());
///   outputs.append(fdm::OutputSet::from_script(script));
///   outputs.append(fdm::OutputSet::load_directive_file("my_outputs.xml"));  // as --logdirectivefile
///   fdm::OutputRun run(outputs, model, "data");   // files relative to the root, as JSBSim
///   run.write_initial();
///   while (runner.run_events()) { run.before_step(); model.step(); run.after_step(); }
/// @endcode
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fdm {

class AircraftDefinition;
class Model;
class Script;

/// Kinds of output.
enum class OutputType {
  Csv,         ///< comma-separated text file
  Tabular,     ///< tab-separated text file
  Socket,      ///< text lines over TCP or UDP
  FlightGear,  ///< FlightGear native-fdm packets (FGNetFDM v24) over UDP
  None,        ///< NONE or TERMINAL: nothing is written
};
/// @return the JSBSim name of a type, e.g. "CSV".
const char* to_string(OutputType t);

/// Transport of a SOCKET or FLIGHTGEAR output.
enum class OutputProtocol { Tcp, Udp };
/// @return "TCP" or "UDP".
const char* to_string(OutputProtocol p);

/// JSBSim's output groups (bits of OutputDirective::groups), in the order their columns appear.
enum OutputGroupBits : std::uint32_t {
  kOutputSimulation = 1u << 0,
  kOutputAerosurfaces = 1u << 1,
  kOutputRates = 1u << 2,
  kOutputVelocities = 1u << 3,
  kOutputForces = 1u << 4,
  kOutputMoments = 1u << 5,
  kOutputAtmosphere = 1u << 6,
  kOutputMassProps = 1u << 7,
  kOutputPosition = 1u << 8,
  kOutputCoefficients = 1u << 9,
  kOutputFcs = 1u << 10,
  kOutputGroundReactions = 1u << 11,
  kOutputPropulsion = 1u << 12,
};

/// One `<property>` of a directive.
struct OutputProperty {
  std::string name;     ///< the property name as written (trimmed)
  std::string caption;  ///< caption= attribute, may be empty
  int line{0};          ///< line of the element in `OutputDirective::file`
};

/// One parsed `<output>` element.
struct OutputDirective {
  OutputType type{OutputType::Csv};
  std::string name;                      ///< name= (file or host), may be empty
  double rate_hz{1.0};                   ///< rate= clamped to [0, 1000]; 0: disabled
  int port{1138};                        ///< port= (SOCKET, FLIGHTGEAR)
  OutputProtocol protocol{OutputProtocol::Tcp};  ///< protocol= (default TCP, as JSBSim, for both kinds)
  int precision{7};                      ///< precision= (SOCKET)
  std::uint32_t groups{0};               ///< OutputGroupBits of the groups that are ON
  std::vector<OutputProperty> properties;  ///< `<property>` elements in file order
  std::string file;                      ///< file the element is in
  int line{0};                           ///< line of the `<output>` element
};

/// A list of directives. Plain data; copies are independent.
class OutputSet {
 public:
  OutputSet() = default;

  /// Loads a directive file (root element `<output>`, as `--logdirectivefile` takes).
  /// @throws fdm::XmlError naming file and line (missing file, malformed XML, another root
  ///         element, a bad directive).
  static OutputSet load_directive_file(const std::filesystem::path& file);
  /// Parses directive text as if it were the file `file_name`.
  /// @throws fdm::XmlError as load_directive_file().
  static OutputSet load_directive_string(std::string_view text, const std::string& file_name);
  /// @return the `<output>` elements of the aircraft file (parsed when it loaded).
  static OutputSet from_aircraft(const AircraftDefinition& definition);
  /// @return the `<output>` elements of the run script (parsed when it loaded).
  static OutputSet from_script(const Script& script);

  /// Appends another set's directives after these.
  void append(const OutputSet& other);
  /// Appends one directive.
  void add(OutputDirective directive);
  /// @return the directives in order (JSBSim numbers them simulation/output[i] in this order).
  const std::vector<OutputDirective>& directives() const { return directives_; }
  /// @return true if there is no directive that writes anything.
  bool empty() const;

 private:
  std::vector<OutputDirective> directives_;
};

/// Writes an OutputSet's records for one Model. Holds a non-owning pointer to the model, which
/// must outlive the run and stay where it is. Thread-compatible, like Model.
class OutputRun {
 public:
  /// Binds `outputs` to `model`: resolves property names (unknown ones left out with a warning
  /// naming file and line), opens each file as `root_dir / name` (truncating it) and writes its
  /// header, connects each socket (sending SOCKET's label line).
  /// @param root_dir JSBSim's root folder: file names are relative to it, as in JSBSim.
  OutputRun(const OutputSet& outputs, const Model& model, const std::filesystem::path& root_dir);
  ~OutputRun();
  OutputRun(const OutputRun&) = delete;
  OutputRun& operator=(const OutputRun&) = delete;
  OutputRun(OutputRun&&) noexcept;
  OutputRun& operator=(OutputRun&&) noexcept;

  /// Writes the record of the initial state (JSBSim writes it when the initial conditions are
  /// applied) and restarts the frame count. Call it once before the first step.
  void write_initial();
  /// Counts one frame; writes a record from every output whose rate is due. Call it after each
  /// Model::step(). Never throws (a failed write disables that output with a warning).
  void after_step() {
    if (count_ != 0) after_step_slow();
  }
  /// Notices a reset: call it before each Model::step() (after a script's events). When the
  /// model's time went back since the last record (`simulation/reset`, new initial conditions),
  /// it does what JSBSim does on a reset with `simulation/reset` = 1: each file goes on in the
  /// next file of its numbered series (start_new_output()), the initial record is written and
  /// the frame count restarts. (JSBSim keeps one file for a reset mode without bit 1; the mode
  /// is not known after libfdm's reset, so every reset starts new files.)
  void before_step() {
    if (count_ != 0) before_step_slow();
  }
  /// Writes a record from every enabled output now, whatever the rate.
  void write_now();
  /// As JSBSim on a reset: closes each file and opens the next one of its name's numbered
  /// series (`out.csv` -> `out_0.csv`, then `out_1.csv` ...), writing the header again.
  void start_new_output();
  /// Flushes every file.
  void flush();

  /// @return the number of outputs that write (files open, sockets connected).
  std::size_t active_count() const;
  /// @return the file output `i` writes (empty for sockets), 0 <= i < directives().size().
  std::filesystem::path file_of(std::size_t i) const;

  struct Impl;

 private:
  void after_step_slow();
  void before_step_slow();
  std::unique_ptr<Impl> impl_;
  std::size_t count_{0};
};

}  // namespace fdm
