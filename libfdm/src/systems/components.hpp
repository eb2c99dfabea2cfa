// Private to libfdm/systems: the FCS component classes and what loading them needs.
#pragma once

#include <Eigen/Core>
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

class Component {
 public:
  virtual ~Component() = default;
  virtual void run(const RunContext& ctx) const = 0;
  const std::string& name() const { return name_; }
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
