// Private to libfdm/systems: the FCS component classes and what loading them needs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "math/condition.hpp"
#include "model/step_context.hpp"
#include "systems/systems.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// Hands out hidden per-instance state slots "systems/_state/<n>" (consecutive indices).
class StateAllocator {
 public:
  StateAllocator(PropertyCatalog& catalog, int& next) : catalog_(catalog), next_(next) {}
  // @return the index of the first of `count` consecutive new slots, each defaulting to `initial`.
  PropertyIndex allocate(int count, double initial = 0.0);

 private:
  PropertyCatalog& catalog_;
  int& next_;
};

// What a component sees when it runs.
struct RunContext {
  double* v = nullptr;   // property values
  double dt_s = 0.0;     // channel step: model dt times the channel's execrate (0: no time passes)
  bool trimming = false;
  Rng* rng = nullptr;
};

// What a component needs while it loads.
struct LoadContext {
  PropertyCatalog& catalog;
  StateAllocator& state;
  const SystemsOptions& options;
  int execrate = 1;
};

// Where a component's value goes. Surface positions also update their companions, as JSBSim's
// FGFCS setters do (-rad sets -deg and mag-, -deg sets -rad and mag-).
struct OutputTarget {
  enum class Kind { Plain, RadToDeg, DegToRad, Abs, AbsDegToRad };
  PropertyIndex index = kNoProperty;
  Kind kind = Kind::Plain;
};

// Adds `name` (canonical) and its surface companions to `targets`.
void add_output_targets(std::vector<OutputTarget>& targets, const std::string& name,
                        PropertyCatalog& catalog);

// JSBSim's property path for a component name: unchanged (canonicalised) if it holds '/',
// else "fcs/" + the name lower-cased with white space turned into '-'.
std::string component_property_path(const std::string& name);

class Component;

// One <test> of a <switch>: when `condition` holds, the switch's value is `value`.
struct SwitchTest {
  Condition condition;
  Operand value;
};

// A component of a common kind and shape as plain data, run by Systems' loop without a virtual
// call: the same arithmetic in the same order as the component's run() and finish(). The gains
// and the summer's bias are numbers here (a property gain or bias: Kind::Call).
struct FlatOp {
  enum class Kind : std::uint8_t {
    Call,               // any component: component->run()
    Summer1,            // k + in[0]                  (k: the bias)
    Summer2,            // k + in[0] + in[1]
    Summer3,            // k + in[0] + in[1] + in[2]
    Summer4,            // k + in[0] + in[1] + in[2] + in[3]
    PureGain,           // k * in[0]                  (k: the gain)
    ScaleZeroCentered,  // aerosurface_scale: 0 at 0, in[0] / a * b above, in[0] / c * d below
                        // (a, c non-zero), then times k
    ScaleLinear,        // aerosurface_scale: (a + (in[0] - b) / c * d) * k
    Switch,             // `fallback`, or the value of the first of `tests` that passes
    Channel,            // a channel's header (Systems): in[0] its execute= property or
                        // kNoProperty, in[1] its frame counter, k its execrate, count the
                        // number of ops that follow it (its components)
    ChannelEvery,       // the header of a channel with execrate 1 and no execute= (in[1]
                        // its frame counter, k = 1, count its ops): Channel's work without
                        // the execute= test and the dt * execrate product (dt * 1 is dt)
    EveryGroup,         // (Systems' row for timed steps) the header of up to kMaxInputs
                        // consecutive execrate-1 channels without execute=: in[0..counters)
                        // their frame counters, count the ops of all of them; when every
                        // counter is 1 (each channel runs, its counter stays 1) the ops
                        // follow, else op + jump: the same channels with a header each
    Jump,               // op + jump (the end of an EveryGroup's channels with headers)
    SwitchEqual,        // Switch with one test, one comparison of in[0] (a property read
    SwitchNotEqual,     // as it is) with the number k: `value` when in[0] == k (!=, >, >=,
    SwitchGreater,      // <, <=: the kind), else `fallback`
    SwitchGreaterEqual,
    SwitchLess,
    SwitchLessEqual,
    End,                // the end of Systems' row (no operands)
  };
  static constexpr int kMaxInputs = 4;
  Kind kind = Kind::Call;
  bool clip = false;         // then clip to [lo, hi] (constants, not cyclic), as Component::finish
  // A surface's -rad output: 1, also deg = x * rad-to-deg and mag = |x|; 2 (set by Systems
  // when this op is the only writer of the surface), the same stores and the surface sync's
  // work for it (rad, deg, last: the -rad, -deg and remembered pairs, deg == rad + 1).
  std::uint8_t rad_pair = 0;
  std::uint8_t counters = 0;                             // EveryGroup: in[0..counters)
  std::uint32_t count = 0;                               // Switch: tests; Channel: ops
  std::int32_t jump = 0;                                 // EveryGroup, Jump
  PropertyIndex rad = kNoProperty, last = kNoProperty;  // rad_pair 2
  PropertyIndex in[kMaxInputs] = {kNoProperty, kNoProperty, kNoProperty, kNoProperty};
  PropertyIndex out[2] = {kNoProperty, kNoProperty};  // plain targets (out[1] == out[0]: one)
  PropertyIndex deg = kNoProperty, mag = kNoProperty;  // rad_pair companions
  double k = 0.0;
  double lo = 0.0, hi = 0.0;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  Operand fallback;                                      // Switch: the <default>
  Operand value;                                         // Switch<comparison>: the test's value
  const SwitchTest* tests = nullptr;                     // Switch: owned by the component
  const Component* component = nullptr;                  // Call
  const void* code = nullptr;  // (Systems) where its row's loop runs this kind
  const void* tail = nullptr;  // (Systems) and where it clips and stores the value
};

class Component {
 public:
  virtual ~Component() = default;
  virtual void run(const RunContext& ctx) const = 0;
  // Fills `op` with this component as plain data when its kind and shape have a FlatOp form
  // (for Systems' loop); false: it must be run with run().
  virtual bool flatten(FlatOp& op) const { return false; }
  const std::string& name() const { return name_; }
  // The first property the component writes its value to (kNoProperty: none).
  PropertyIndex first_output() const { return targets_.empty() ? kNoProperty : targets_.front().index; }
  const std::string& type() const { return type_; }
  // Appends every property run() may write, hidden state slots aside: the targets and
  // other_writes_ (Systems skips the surface sync for surfaces no component writes).
  void add_writes(std::vector<PropertyIndex>& out) const {
    for (const OutputTarget& t : targets_) out.push_back(t.index);
    out.insert(out.end(), other_writes_.begin(), other_writes_.end());
  }

 protected:
  // Reads name=, <output>s, <clipto>, <delay>; checks children against `known` (the common ones
  // are added). `publish_name` false: no fcs/<name> property (distributor).
  Component(const xml::Element& element, LoadContext& ctx,
            std::initializer_list<std::string_view> known, bool publish_name = true);

  // Reads the <input>s: exactly `min_inputs`..`max_inputs` of them (max < 0: unbounded).
  std::vector<Operand> read_inputs(const xml::Element& element, PropertyCatalog& catalog,
                                   int min_inputs, int max_inputs) const;

  // Delay (JSBSim semantics), then clip, then write to every target.
  void finish(double value, const RunContext& ctx) const {
    if (delay_frames_ > 0) value = delay(value, ctx);  // (the tests here spare most
    if (simple_clip_) {                                //  components two calls)
      // clip() with constant bounds, not cyclic: the same comparisons, here.
      if (value <= clip_min_.constant) value = clip_min_.constant;
      else if (value >= clip_max_.constant) value = clip_max_.constant;
    } else if (clip_) {
      value = clip(value, ctx.v);
    }
    write(value, ctx.v);
  }
  double delay(double value, const RunContext& ctx) const;
  double clip(double value, const double* v) const;
  // Stores `value` in every plain target here; surface companions (-deg, mag-) out of line. The
  // targets are distinct properties, so the order of the stores does not matter.
  void write(double value, double* v) const {
    for (const PropertyIndex i : plain_targets_) v[i] = value;
    if (has_derived_) write_derived(value, v);
  }
  void write_derived(double value, double* v) const;
  // The common part of flatten(): the targets and the clipping into `op`. False when they have
  // no FlatOp form: a delay, a clip with property bounds or cyclic, no or more than two plain
  // targets, surface companions other than one -rad pair.
  bool flatten_outputs(FlatOp& op) const;
  // Sorts targets_ by kind into plain_targets_ and the to_* lists, and sets simple_clip_: the
  // constructor calls it, and a component that adds targets after it must call it again.
  void plan_writes();

  std::string name_;
  std::string type_;
  std::string base_path_;               // fcs/<name> (for malfunction/... properties)
  std::vector<OutputTarget> targets_;
  std::vector<PropertyIndex> plain_targets_;  // targets_ written as is
  std::vector<PropertyIndex> to_deg_, to_rad_, to_abs_, to_abs_rad_;  // the other kinds
  bool has_derived_ = false;                  // any to_* target
  bool rad_pair_ = false;                     // to_* is one to_deg_ and one to_abs_ (a -rad output)
  bool simple_clip_ = false;                  // clip_, not cyclic, constant bounds
  // Properties run() writes besides the targets and hidden state (a derived class that writes
  // any must list them here).
  std::vector<PropertyIndex> other_writes_;
  bool clip_ = false;
  bool cyclic_ = false;
  Operand clip_min_, clip_max_;
  int delay_frames_ = 0;
  PropertyIndex delay_state_ = kNoProperty;  // [index][buffer x delay_frames_]
};

// Reads an optional child operand (number or property); `fallback` when absent.
Operand optional_operand(const xml::Element& element, const char* child, double fallback,
                         PropertyCatalog& catalog);

// Builds the component for `element` (its tag is the type). Throws fdm::XmlError naming file and
// line for an unknown type.
std::shared_ptr<const Component> make_component(const xml::Element& element, LoadContext& ctx);

// Per-file factories.
std::shared_ptr<const Component> make_basic_component(const xml::Element& element,
                                                      LoadContext& ctx);    // or nullptr
std::shared_ptr<const Component> make_dynamic_component(const xml::Element& element,
                                                        LoadContext& ctx);  // or nullptr
// accelerometer, gyro, magnetometer (components_sensors.cpp).
std::shared_ptr<const Component> make_sensor_component(const xml::Element& element,
                                                       LoadContext& ctx);  // or nullptr

// The magnetometer's field model: the IGRF-13 (2020.0) centred tilted dipole at a geocentric
// latitude, longitude and radius, in the local geodetic north-east-down frame (nT).
Eigen::Vector3d dipole_field_ned_nt(double lat_gc_rad, double lat_geod_rad, double lon_rad,
                                    double radius_m);

}  // namespace fdm::internal
