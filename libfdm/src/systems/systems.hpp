// Private to libfdm: JSBSim's flight control / systems machinery (FGFCS, its channels and
// components) compiled for index-based, allocation-free stepping.
//
// One Systems object holds every <system>, <autopilot> and <flight_control> section of an
// aircraft, in the order they were loaded (JSBSim loads all <system>s, then <autopilot>, then
// <flight_control>; the caller loads them in that order). Each section's channels run in file
// order, each channel every `execrate`-th frame, its components in file order.
//
//   fdm::PropertyCatalog catalog;
//   fdm::internal::Systems systems(catalog);          // interns the standard fcs/ properties
//   systems.set_engine_count(1, catalog);             // fcs/throttle-cmd-norm ... per engine
//   systems.load(root.required_child("flight_control"), catalog);
//   std::vector<double> values = catalog.make_values();
//   fdm::internal::StepContext ctx{values.data(), 1.0 / 120, &rng, false};
//   systems.run(ctx);
//
// Supported components (JSBSim names): summer, pure_gain, scheduled_gain, aerosurface_scale,
// switch, pid, integrator, actuator, kinematic, lag_filter, lead_lag_filter, second_order_filter,
// washout_filter, deadband, fcs_function, sensor, accelerometer, gyro, magnetometer (the last three
// read the vehicle state: systems/components_sensors.cpp), waypoint_heading, waypoint_distance,
// angle, distributor. <function type="template"> declares a template (math/templates.hpp) in the
// active TemplateRegistry (an error when none is active). Common options: <input> (several for summer), <output> (several), <clipto> with
// <min>/<max> numbers or properties and type="cyclic", <delay> in seconds (default) or
// type="frames". A component's value goes to fcs/<name> (name lower-cased, spaces to '-'; a name
// holding '/' is used as the property path) and to every <output>.
//
// All per-instance state (filter memories, integrator sums, actuator positions, delay buffers,
// channel frame counters) lives in hidden properties "systems/_state/<n>" of the catalog, so a
// model instance is copied by copying its value array. Components are immutable after load.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "fdm/properties.hpp"
#include "math/function.hpp"
#include "model/step_context.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

class Component;  // defined in systems/components.hpp
struct FlatOp;    // defined in systems/components.hpp

// Load-time options.
struct SystemsOptions {
  // Step length used to turn <delay> times into frame counts (JSBSim does the same with the dt
  // known at load). Run-time filters use the actual dt.
  double nominal_dt_s = 1.0 / 120.0;
  // Runs summers, pure gains, aerosurface scales and switches of the common shapes (see
  // FlatOp in systems/components.hpp) as plain data in Systems' own loop, with the same
  // arithmetic as their run(); false: every component through its run() (for tests comparing
  // the two: the results are bit for bit the same).
  bool flat = true;
};

class Systems {
 public:
  // An empty set of systems; the standard FCS properties are interned by the first call of
  // set_engine_count() or load() (run() before either does nothing).
  Systems();
  // Interns JSBSim's standard FCS properties into `catalog` at once (fcs/aileron-cmd-norm ...,
  // fcs/elevator-pos-rad/-deg/-norm, fcs/mag-elevator-pos-rad ..., gear/gear-cmd-norm = 1,
  // gear/gear-pos-norm = 1, brakes, steering, simulation/channel-dt). Throws fdm::Error if
  // options.nominal_dt_s is not positive.
  explicit Systems(PropertyCatalog& catalog, const SystemsOptions& options = {});
  ~Systems();
  Systems(const Systems&);
  Systems& operator=(const Systems&);
  Systems(Systems&&) noexcept;
  Systems& operator=(Systems&&) noexcept;

  // Loads one <system>, <autopilot> or <flight_control> element: its <property> declarations
  // (defaults set in the catalog), <function>s (type="pre" or no type: run before the channels,
  // type="post": after), and <channel>s. `including` is the aircraft file's <system file="...">
  // element when `element` is the root of that file: its <property> declarations are applied
  // after the file's and override them, and channels it holds are loaded after the file's.
  // Throws fdm::XmlError naming file and line for an unknown component type, a missing or
  // malformed parameter, a bad property name.
  void load(const xml::Element& element, PropertyCatalog& catalog,
            const xml::Element& including = {});

  // Interns, for each engine i in [0, n), fcs/throttle-cmd-norm[i], fcs/throttle-pos-norm[i],
  // fcs/mixture-cmd-norm[i], fcs/mixture-pos-norm[i], fcs/advance-cmd-norm[i],
  // fcs/advance-pos-norm[i], fcs/feather-cmd-norm[i], fcs/feather-pos-norm[i]; run() copies
  // each cmd to its pos before the channels run (an FCS component writing a pos later wins).
  // Calling it again with a larger n adds engines. Throws fdm::Error if n < 0.
  void set_engine_count(int n, PropertyCatalog& catalog);

  // Runs pre-functions, the cmd->pos copies, every channel whose frame it is, post-functions,
  // and keeps the surface position triplets consistent (-deg from -rad, mag- from |rad|).
  // While ctx.trimming every channel runs every call and filters, integrators, actuators and
  // delays settle to their steady state for the present input instead of evolving.
  // Never allocates, never throws. With ctx.values null it runs nothing (plan_program() calls
  // it so to learn the code addresses of its row loop).
  void run(StepContext& ctx) const;

  // @return the number of engines set_engine_count() declared.
  int engine_count() const { return static_cast<int>(engines_.size()); }
  // @return the number of channels loaded.
  std::size_t channel_count() const { return channels_.size(); }
  // @return the number of components loaded (over all channels).
  std::size_t component_count() const;
  // @return the names of the channels, in run order.
  std::vector<std::string> channel_names() const;
  // One component as JSBSim's output group `fcs` lists it: its name= and the property its value
  // is written to (kNoProperty when it writes none).
  struct ComponentOutput {
    std::string name;
    PropertyIndex output = kNoProperty;
  };
  // @return every component of every channel, in load order (for fdm::OutputRun).
  std::vector<ComponentOutput> component_outputs() const;

  struct Channel;       // implementation detail
  struct SurfaceSet;    // implementation detail
 private:
  void load_properties(const xml::Element& element, PropertyCatalog& catalog, bool override);
  void load_functions(const xml::Element& element, PropertyCatalog& catalog);
  void load_channels(const xml::Element& element, PropertyCatalog& catalog);
  void publish_standard(PropertyCatalog& catalog);

  SystemsOptions options_;
  std::vector<std::shared_ptr<const Channel>> channels_;
  std::vector<Function> pre_functions_;
  std::vector<Function> post_functions_;
  struct EnginePair {
    PropertyIndex cmd, pos;
  };
  std::vector<std::vector<EnginePair>> engines_;  // per engine: throttle, mixture, advance, feather
  std::vector<EnginePair> engine_pairs_;          // engines_ in one row, in the same order
  // The channels as run() steps them, in one row: per channel a Channel (or ChannelEvery) header
  // followed by its components in file order, each as a FlatOp (plain data, or a call of its
  // run()), and a FlatOp::Kind::End op (none when no channel is loaded: then it is empty).
  // Rebuilt by plan_program() after every load().
  std::vector<FlatOp> program_;
  // The row run() steps when time passes and no trim runs. Flat mode: program_ with each run
  // of up to FlatOp::kMaxInputs consecutive execrate-1 channels without execute= behind one
  // EveryGroup header, the End op, then for each group the same channels with a header each,
  // ended by a Jump back (taken when a frame counter is not 1, which only an outside write of
  // the hidden counter makes). Otherwise a copy of program_.
  std::vector<FlatOp> timed_;
  void plan_program();
  void plan_timed();
  // Marks the FlatOps that are the only writer of a surface (rad_pair 2: they do the sync's work
  // for it) and returns those surfaces.
  std::vector<bool> plan_owned_surfaces(const std::vector<PropertyIndex>& written_by_all);
  struct Surface {
    PropertyIndex rad = kNoProperty, deg = kNoProperty, mag = kNoProperty;
    PropertyIndex last_rad = kNoProperty, last_deg = kNoProperty;  // hidden state
    bool paired = false;  // deg == rad + 1 (last_deg == last_rad + 1 always): compared as pairs
  };
  std::vector<Surface> surfaces_;
  // The surfaces whose -rad, -deg or mag- a component or function here writes, less those owned
  // by a rad_pair-2 FlatOp (owned_sync_): the only ones the sync after the channels can find
  // changed (the sync before them made the others consistent, the owners their own).
  std::vector<Surface> written_surfaces_;
  // Surfaces to sync, with plain index lists for the usual case of no -rad or -deg written.
  struct SyncSet {
    std::vector<Surface> surfaces;
    std::vector<PropertyIndex> with_mag;     // rad, last_rad, mag of each surface with a mag-
    std::vector<PropertyIndex> without_mag;  // rad, last_rad of each surface without
    bool paired = false;                     // every surface is paired (the lists are used)
    bool standard = false;  // paired, and as many surfaces with and without mag- as the standard set
  };
  SyncSet all_sync_;      // surfaces_
  SyncSet written_sync_;  // written_surfaces_
  SyncSet owned_sync_;    // the surfaces whose only writer is a rad_pair-2 FlatOp (flat mode)
  // The standard surfaces laid out as publish_standard() interns them into an empty stretch of
  // the catalog (per surface -rad, -deg, -norm, mag- if any, remembered -rad and -deg: constant
  // offsets from the first -rad, layout_base_), flat mode: the sync before the channels reads
  // them without index lists.
  bool standard_layout_ = false;
  PropertyIndex layout_base_ = kNoProperty;
  static SyncSet make_sync_set(const std::vector<Surface>& surfaces);
  // The whole sync of `set` (any surface changed, or not every surface paired): out of line,
  // run() first tries the usual case of nothing changed.
  [[gnu::noinline]] void sync_surfaces(const SyncSet& set, double* values) const;
  PropertyIndex channel_dt_ = kNoProperty;
  std::set<std::string> declared_;  // properties declared by <property> (load-time only)
  int next_state_ = 0;              // load-time: next hidden state number to try
  bool standard_published_ = false;
};

}  // namespace fdm::internal
